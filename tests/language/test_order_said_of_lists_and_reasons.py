"""Orders said of a numbered list (a heading in the line, a closing line in parentheses, the phrase said
twice), an order that orders nothing, "first X, after Y", a fronted "In POI 2,", a subordinate clause of
work said over in a word of its own, and a reason that names work."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_frame_meaning import CROSS_TEAM, T1, T2, V1, V2, read, refused


def understood(text: str) -> tuple[dict[str, list[str]], list[str]]:
    """What a refused reading understood (task id -> sorted dependencies), and the spans it names."""
    with pytest.raises(PartialReading) as err:
        build_mission(text, CROSS_TEAM)
    return {t["id"]: sorted(t["after"]) for t in err.value.understood}, [u["text"] for u in err.value.unread]


@pytest.mark.parametrize("text", [
    "In the following order: 1) heat scan at POI 2, 2) photo at POI 2, 3) photo at POI 1.",
    "Order: 1. Heat-scan POI 2. 2. Photograph POI 2. 3. Photograph POI 1.",
    "Do these in this order, please: 1. heat scan at POI 2. 2. photo at POI 2. 3. photo at POI 1.",
])
def test_a_heading_in_the_line_orders_its_numbered_items(text: str) -> None:
    assert read(text) == {T2: [], V2: [T2], V1: [V2]}


def test_the_items_after_a_list_in_a_line_are_no_items() -> None:
    assert read("Sequence: 1. photo at POI 1. 2. heat scan at POI 1. Thanks!") == {V1: [], T1: [V1]}


def test_numbered_lines_each_end_at_their_line() -> None:
    # one list of senses and places would be all four tasks
    assert read("1. heat scan - POI 2\n2. photo - POI 1") == {T2: [], V1: []}


@pytest.mark.parametrize("closing", [
    "(in this order)",
    "(strictly in that order, one after the other)",
])
def test_a_closing_line_in_parentheses_orders_the_lines_above(closing: str) -> None:
    text = f"[ ] 1. photo - POI 2\n[ ] 2. heat scan - POI 2\n[ ] 3. photo - POI 1\n{closing}"
    assert read(text) == {V2: [], T2: [V2], V1: [T2]}


@pytest.mark.parametrize("text", [
    "Photo of POI 2. Heat scan of POI 1. In that order, one after another.",
    "Photo of POI 2. Heat scan of POI 1. One after the other, and in this order.",
])
def test_an_order_said_twice_is_said_once(text: str) -> None:
    assert read(text) == {V2: [], T1: [V2]}


@pytest.mark.parametrize("text", [
    "Photo of POI 2. Heat scan of POI 1. Do it in that order.",
    "In that order, please: photo of POI 2, and heat scan of POI 1.",
    "Visually and thermally, in that order, check POI 2.",
])
def test_an_order_that_orders_no_two_tasks_is_reported(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize("text", [
    "At POI 2 first the heat scan, after the photo.",
    "POI 1: first photograph it, and after heat-scan it.",
])
def test_after_said_after_first_is_then(text: str) -> None:
    got = read(text)
    assert len(got) == 2
    first = next(t for t, deps in got.items() if not deps)
    assert first in ((T2,) if "POI 2" in text else (V1,))


def test_after_with_its_own_clause_after_first_keeps_its_clause() -> None:
    # "after X is done" still says X goes before; with "first" it is a contradiction, reported
    assert refused("Photograph POI 2 first, after the heat scan of POI 2 is done.")


def test_in_a_place_fronted_orders_the_work_there_only() -> None:
    text = "Photo at POI 1, then heat scan at POI 1. In POI 2, the same: first photo, then heat scan."
    assert read(text) == {V1: [], T1: [V1], V2: [], T2: [V2]}


@pytest.mark.parametrize("text", [
    "Heat scan of POI 2, and only once that's sorted, the photo of POI 2.",
    "Heat scan of POI 2 and, when it is squared away, a photo of POI 2.",
])
def test_work_said_over_in_an_unknown_word_is_the_earlier_step(text: str) -> None:
    # the word is still reported; the order is not read backwards
    graph, spans = understood(text)
    assert graph == {T2: [], V2: [T2]}
    assert spans


def test_a_reason_that_names_work_is_reported_not_read_as_work() -> None:
    graph, spans = understood("Thermal at both POIs, all thermal before any visual because the photos need the IR data. Visual at both POIs.")
    assert graph == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}
    assert spans == ["because the photos need the IR data"]


def test_the_first_one_is_a_place_not_work_said_first() -> None:
    text = "Heat-scan both POIs. The visual robot photographs the first one only, after the thermal robot finishes there."
    assert read(text) == {T1: [], T2: [], V1: [T1]}


def test_a_reason_of_the_rule_that_names_no_work_is_still_the_rules() -> None:
    got = read("Photograph and heat-scan POI 2. One robot at a POI at a time, because the spaces are cramped.")
    assert got == {V2: [], T2: []}


@pytest.mark.parametrize(("text", "want"), [
    ("At POI 1 take a photo and a heat scan, the heat scan before.", {T1: [], V1: [T1]}),
    ("At POI 1 take a photo and a heat scan, the photo before.", {V1: [], T1: [V1]}),
])
def test_work_named_before_with_nothing_after_it_goes_first(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_as_before_names_no_work_and_stays_reported() -> None:
    assert refused("Photograph POI 2 and heat-scan it as before.")


@pytest.mark.parametrize("text", [
    "Heat-scan POI 2 and photograph POI 1, either one first.",
    "Heat-scan POI 2. Photograph POI 1. Whichever goes first.",
])
def test_either_one_first_is_any_order(text: str) -> None:
    assert read(text) == {T2: [], V1: []}


def test_either_one_first_beside_an_order_is_reported() -> None:
    assert refused("Heat-scan POI 2, then photograph POI 1. Either one first.")


def test_same_without_its_article_after_a_light_verb_is_the_same_work() -> None:
    assert read("Photograph POI 1 and heat-scan it. After, go to POI 2, do same.") == {
        V1: [], T1: [], V2: [T1, V1], T2: [T1, V1]}


@pytest.mark.parametrize("text", [
    "Heat-scan POI 2 first, then photograph it. Same rule at POI 1.",
    "Heat-scan POI 2 first, then photograph it. The same sequence for POI 1.",
])
def test_the_same_rule_at_a_place_is_the_work_and_its_order_there(text: str) -> None:
    assert read(text) == {T2: [], V2: [T2], T1: [], V1: [T1]}
