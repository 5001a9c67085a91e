"""Ordering as relations between work items wherever they are said, what ordering and reference
words point at, quantified targets, and words that carry no meaning in their place."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize(("text", "want"), [
    ("Scan POI 1 and POI 2 with IR and RGB. At each POI the IR goes before the RGB.",
     {T1: [], V1: [T1], T2: [], V2: [T2]}),
    ("Do POI 2 and then POI 1 with both cameras. At each POI the photo comes before the heat scan.",
     {V2: [], T2: [V2], V1: [T2, V2], T1: [T2, V1, V2]}),
    ("Image both POIs in colour and in infrared. For each POI the colour image must precede the infrared one.",
     {V1: [], T1: [V1], V2: [], T2: [V2]}),
])
def test_a_place_phrase_opening_a_sentence_is_said_of_all_of_it(text: str, want: dict[str, list[str]]) -> None:
    assert closed(read(text)) == closed(want)


@pytest.mark.parametrize("text", [
    "Do POI 1 and then POI 2 with IR and RGB. At POI 2 the IR goes before the RGB.",
    "Do POI 1 and then POI 2 with IR and RGB. Only one robot at a POI at a time.",
    "Handle POI 2, then POI 1 thermally.",
])
def test_an_order_of_a_place_where_nothing_is_asked_is_refused(text: str) -> None:
    assert any("POI" in span for span in refused(text))


@pytest.mark.parametrize("text", [
    "Do POI 1 and then POI 2 with IR and RGB. At each POI the IR goes before the RGB.",
    "Photograph POI 2. Heat-scan both POIs. At each POI, the heat scan goes before the photo.",
    "Take a thermal image of POI 1. Photograph both POIs. For each POI the thermal image must come first.",
])
def test_the_work_said_before_is_not_widened_in_silence_by_a_scope(text: str) -> None:
    assert refused(text)


def test_a_scope_over_the_places_the_work_was_said_at_is_read() -> None:
    assert read("Photograph both POIs and heat-scan both. At each POI the photo goes before the heat scan.") == {
        V1: [], T1: [V1], V2: [], T2: [V2]}


def closed(graph: dict[str, list[str]]) -> dict[str, set[str]]:
    """Each task's dependencies, transitively."""
    out = {k: set(v) for k, v in graph.items()}
    changed = True
    while changed:
        changed = False
        for deps in out.values():
            more = set().union(*(out.get(d, set()) for d in deps)) - deps if deps else set()
            if more:
                deps |= more
                changed = True
    return out
