"""A later "only" that narrows work said before it: taken when what it leaves is plain, reported
when other work asked for beside it still stands; never both read in silence."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize(("text", "want"), [
    ("Take pictures of both points of interest. The second point only.", {V2: []}),
    ("Photograph POI 1 and POI 2. Just the first one, actually.", {V1: []}),
    ("Image both POIs with the IR and RGB cameras. POI 1 alone.", {V1: [], T1: []}),
    ("Characterise both POIs thermally and visually. Only the IR work.", {T1: [], T2: []}),
    ("Both sensors on both POIs. Actually, just the photos.", {V1: [], V2: []}),
    ("Heat-scan both POIs and photograph them. Thermal only, please.", {T1: [], T2: []}),
])
def test_a_later_sentence_of_only_narrows_the_work_said_before(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    # the same place list corrected inside one sentence: which one is meant is left to the speaker
    "Thermally scan POI 1 and POI 2 -- POI 1 only, my mistake.",
    # the narrowing leaves other work outside it standing: is it narrowed too?
    "Photograph both POIs and heat-scan POI 2. POI 1 only.",
    # said first, then work elsewhere: a contradiction
    "POI 1: photo only. Heat-scan both POIs.",
])
def test_an_only_contradicted_by_work_beside_it_is_reported(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    # an "only" of what the place needs, of the sense or of the verb, restricts no place
    ("Heat-scan and photograph POI 2. POI 1 only needs a thermal scan.", {T2: [], V2: [], T1: []}),
    ("Inspect POI 2 in both ways and POI 1 only visually.", {T2: [], V2: [], V1: []}),
    ("Thermally inspect POI 1 and POI 2 only.", {T1: [], T2: []}),
    ("Just photograph both POIs.", {V1: [], V2: []}),
    ("Photograph both POIs and heat-scan them. The thermal work may only start once the photos are done.",
     {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}),
])
def test_an_only_that_names_the_work_it_closes_is_read_as_said(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan and photograph both POIs. Scratch the photo at POI 1.", {T1: [], T2: [], V2: []}),
    ("Photograph both POIs and heat-scan them. Cancel the thermal work.", {V1: [], V2: []}),
    ("Both POIs, both sensors. Drop POI 2.", {V1: [], T1: []}),
    ("Take photos of POI 1 and POI 2. Never mind the second one.", {V1: []}),
    ("Never mind the thermal; photograph both POIs.", {V1: [], V2: []}),
])
def test_work_taken_back_by_a_later_verb_of_cancelling_is_taken_out(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_visit_said_with_drop_is_no_cancelling() -> None:
    # "drop by" is a trip: never read as the photo taken out
    assert "Drop" in refused("Drop by POI 1 and photograph it.")


@pytest.mark.parametrize("verb", ["Perform", "Run", "Execute", "Carry out"])
def test_a_verb_of_doing_the_work_said_before_adds_nothing(verb: str) -> None:
    text = f"The work is thermal and visual at both POIs. {verb} all of them."
    assert read(text) == {V1: [], T1: [], V2: [], T2: []}
    assert read(f"Heat-scan POI 1 and POI 2. {verb} them.") == {T1: [], T2: []}
