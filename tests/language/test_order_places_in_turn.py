"""Places said in turn with the work said after them: "POI 2 first, then POI 1: both sensors at
each" orders all the work at each place, and "everything at <a place said by what is there>" is all
the work at that place only."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused

P2FIRST = {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}
P1FIRST = {V1: [], T1: [], V2: [T1, V1], T2: [T1, V1]}


@pytest.mark.parametrize(("text", "want"), [
    ("POI 2 first, then POI 1; thermal and visual at each.", P2FIRST),
    ("Start with the far one, and then the near one: a photo and a heat scan at each.", P2FIRST),
    ("The cone first, then the bucket. Photograph and heat-scan each of them.", P1FIRST),
    ("Nearer POI first, then the farther one: IR and RGB at each.", P1FIRST),
])
def test_places_first_then_with_the_work_said_after_them(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Photos and heat scans at both POIs. Everything at the bucket is done before anything at the cone.", P2FIRST),
    ("Photos and heat scans at both POIs; finish everything at the cone before starting on the bucket.", P1FIRST),
])
def test_everything_at_a_described_place_is_the_work_there_only(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Finish the bucket (IR and RGB) before you start on the cone.", P2FIRST),
    ("Complete POI 1 with both cameras before moving on to POI 2.", P1FIRST),
    ("Wrap up the near POI, thermal and visual, before beginning on the far one.", P1FIRST),
])
def test_a_place_started_on_after_another_is_finished_is_the_same_job(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_place_started_on_with_no_finish_said_is_still_asked_what() -> None:
    assert refused("The bucket gets both sensors; start on the cone afterwards.")


@pytest.mark.parametrize(("text", "want"), [
    ("Photo and heat scan, both POIs, the bucket first.", P2FIRST),
    ("IR + RGB, POI 1 and POI 2, POI 1 first.", P1FIRST),
])
def test_senses_then_places_then_a_place_first_in_fragments(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Do POI 1 completely first and then POI 2, with the heat scan before the photo at each of them.",
    "POI 1 entirely before POI 2, and heat scan before photo at each.",
])
def test_places_in_turn_with_an_order_of_senses_at_each(text: str) -> None:
    assert _before(read(text)) == _before({T1: [], V1: [T1], T2: [T1, V1], V2: [T1, T2, V1]})


def _before(deps: dict[str, list[str]]) -> dict[str, set[str]]:
    """task -> every task it waits for, directly or not"""
    out = {t: set(d) for t, d in deps.items()}
    changed = True
    while changed:
        changed = False
        for t in out:
            more = set().union(*(out[d] for d in out[t])) - out[t]
            if more:
                out[t] |= more
                changed = True
    return out


@pytest.mark.parametrize("text", [
    "Heat scan before photo at POI 1. Thermally scan POI 2 too.",
    "Thermally scan POI 2. The heat scan ahead of the photo at POI 1.",
])
def test_action_nouns_ordered_before_one_place_both_take_it(text: str) -> None:
    # never the thermal work said at another place in another sentence
    assert read(text) == {T1: [], V1: [T1], T2: []}


def test_a_clause_of_its_own_before_an_order_keeps_its_own_places() -> None:
    # "both IR checks are finished" is the work said before, not work at the place of the next clause
    text = "Heat-scan POI 1, heat-scan POI 2, and when both heat scans are done the camera robot photographs POI 2."
    assert read(text) == {T1: [], T2: [], V2: [T1, T2]}


@pytest.mark.parametrize("text", [
    "Heat scans and photos at both POIs. Heat scan before photo at POI 2 only.",
    "Heat scans and photos at both POIs; thermal ahead of visual only at POI 2.",
])
def test_only_after_an_ordered_pair_bounds_where_the_order_holds(text: str) -> None:
    assert read(text) == {T1: [], V1: [], T2: [], V2: [T2]}


def test_only_said_of_work_beside_more_work_is_still_refused() -> None:
    assert refused("Heat scans and photos at both POIs. Only POI 2 needs a photo.")


@pytest.mark.parametrize("text", [
    "Photograph POI 2 and then POI 1, while the heat robot scans POI 1.",
    "Photograph POI 2, then POI 1, whereas the IR robot just does POI 1.",
])
def test_a_while_clause_after_a_then_is_in_no_step_of_it(text: str) -> None:
    assert read(text) == {V2: [], V1: [V2], T1: []}


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan both, near one before far one.", {T1: [], T2: [T1]}),
    ("Photograph both POIs, far POI after near POI.", {V1: [], V2: [V1]}),
])
def test_near_and_far_without_an_article_beside_an_order_word(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want
