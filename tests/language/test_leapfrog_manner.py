"""The advance reader on how the robots move relative to each other and who starts: who starts
left open in many wordings, the manner as a checklist setting, independence said through a need
denied, and the wordings of the repetition and of a numbered list of moves."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_leapfrog_reading import TEAM, _alternating, _reading


@pytest.mark.parametrize("text", [
    "Bound 12 m in 4 m hops; we really don't care who goes first.",
    "Bound 12 m in 4 m hops. Nobody minds which robot leads.",
    "Bound 12 m in 4 m hops; it won't matter which of them starts.",
    "Bound 12 m in 4 m hops, whichever one begins is okay.",
    "Bound 12 m in 4 m hops. Lead robot: any.",
    "Bound 12 m in 4 m hops; the first mover is unspecified.",
    "Bound 12 m in 4 m hops; no constraint on who moves first.",
    "Bound 12 m in 4 m hops, either one is allowed to kick off.",
    "Bound 12 m in 4 m hops; I'm not fussed about which one goes first.",
])
def test_who_starts_left_open(text: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(legs[0][0], 4, 3)


@pytest.mark.parametrize("text", [
    # caring, or its mattering, is no leave to start with either
    "Bound 12 m in 4 m hops; we do care who goes first.",
    "Bound 12 m in 4 m hops; it matters which of them starts.",
    "Bound 12 m in 4 m hops; who goes first is important.",
    # the manner said both ways
    "Leapfrog 12 m in 4 m hops. Taking turns: no.",
    # waiting for each other: one at a time, or regrouping at each stop?
    "Go 12 m in 4 m legs; the robots should wait for one another.",
    # a number that is not a step of a list
    "Leapfrog 12 m in 4 m hops. 3",
])
def test_what_is_not_settled_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, TEAM)


@pytest.mark.parametrize(("text", "chained"), [
    ("Distance: 12 m. Step: 4 m. Alternation: yes.", True),
    ("Distance: 12 m / hop: 4 m / turn-taking = yes / first mover: spot_a", True),
    ("Whole lane, 4 m bounds? No. Ok: 4 m segments to the end, leapfrog: no.", None),
    ("- distance: full length\n- hop: 4 m\n- take turns: no", False),
    ("Lane: whole length (12 m). Segment: 4 m. Alternate: off.", False),
])
def test_manner_as_a_setting(text: str, chained: bool | None) -> None:
    if chained is None:
        with pytest.raises(PartialReading):
            build_mission(text, TEAM)
        return
    legs, linked = _reading(text)
    assert linked == chained
    assert sorted(legs) == sorted(_alternating("spot_a", 4, 3))


@pytest.mark.parametrize("text", [
    "Advance 12 m in 4 m steps; the robots don't have to coordinate.",
    "Advance 12 m in 4 m steps; there is no reason for them to wait for each other.",
    "Advance 12 m in 4 m steps. Neither robot has to wait on the other.",
    "Advance 12 m in 4 m steps, at whatever pace they like.",
    "Advance 12 m in 4 m steps; no coordination required.",
    "Advance 12 m in 4 m steps, no alternation neded, the spots can simply move.",
    "Advance 12 m in 4 m steps; they may go together.",
])
def test_independence_said_as_a_need_denied(text: str) -> None:
    legs, chained = _reading(text)
    assert not chained
    assert sorted(legs) == sorted(_alternating("spot_a", 4, 3))


@pytest.mark.parametrize("text", [
    "Advance 12 m in 4 m steps; they must never move together.",
    "Advance 12 m in 4 m steps, each after other.",
    "Leap frog down the corridor, 4 m per hop.",
    "spot_a hops 4 m, then spot_b hops 4 m, and so on till theyve both hit the end of the lane.",
    "Leapfrog in 4 m hops until both spots have reached the end.",
    "1. spot_a moves 4 m.\n2. spot_b moves 4 m.\n3. Keep alternating until they're at the end.",
])
def test_alternation_said_other_ways(text: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating("spot_a", 4, 3)


@pytest.mark.parametrize("text", [
    "Hop 12 m in 4 m legs; only one of the two is in motion at any given instant.",
    "Hop 12 m in 4 m legs, in an alternating rhythm.",
    "Hop 12 m in 4 m legs; every robot waits for the other to finish before it moves.",
    "A one-at-a-time advance of 12 m, 4 m per leg.",
    "Hop to the end, 4 m legs: one goes, then the other.",
    "It is fine for any robot to kick off; hop 12 m in 4 m legs, taking turns.",
])
def test_alternation_and_open_start_in_more_wordings(text: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(legs[0][0], 4, 3)


@pytest.mark.parametrize("text", [
    "Hop 12 m in 4 m legs; turn-taking is not required.",
    "Hop 12 m in 4 m legs; leapfrogging is unnecessary.",
    "Hop 12 m in 4 m legs, with no need for alternation.",
    "Hop 12 m in 4 m legs, moving abreast.",
])
def test_alternation_denied_after_its_noun(text: str) -> None:
    legs, chained = _reading(text)
    assert not chained
    assert sorted(legs) == sorted(_alternating("spot_a", 4, 3))


@pytest.mark.parametrize(("text", "first"), [
    # robots addressed, a comma after the name
    ("spot_b, hop 4 m. Then spot_a, 4 m. Keep alternating till you are both at 12 m.", "spot_b"),
    ("spot_a, go 4 m; spot_b, go 4 m; and so on to the end.", "spot_a"),
    # how far as a coordinate along the lane
    ("spot_b leads. Alternate 4 m hops all the way to x = 12.", "spot_b"),
])
def test_addressed_moves_and_coordinates(text: str, first: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, 4, 3)


def test_coordinate_behind_the_start_is_refused() -> None:
    with pytest.raises(PartialReading):
        build_mission("Leapfrog in 4 m hops until x = -8.", TEAM)


@pytest.mark.parametrize(("text", "chained"), [
    # moving at once as a setting: its "yes" rules alternation out
    ("Concurrent movement: yes. Hop: 4 m. Distance: 12 m.", False),
    ("Same time - no / hop: 4 m / distance: 12 m", True),
    # how far as a length label, not a leg's length
    ("Leapfrog. Lane length: 12 m. Stride length: 4 m.", True),
    ("Mode: leapfrog | length: 12 m | hop: 4 m", True),
])
def test_settings_of_a_form(text: str, chained: bool) -> None:
    legs, linked = _reading(text)
    assert linked == chained
    assert sorted(legs) == sorted(_alternating("spot_a", 4, 3))


@pytest.mark.parametrize("text", [
    # a clause that leaves out what it asks for
    "Hop 12 m in 4 m legs; they needn't alternate, but they must.",
    "Hop 12 m in 4 m legs; they can go simultaneously, though they might not.",
    # the manner left unsettled
    "Hop 12 m in 4 m legs; turn-taking: perhaps.",
    "Hop 12 m in 4 m legs; simultaneous movement - undecided.",
])
def test_unsettled_manner_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, TEAM)


@pytest.mark.parametrize("text", [
    "The robots should play leapfrog down the lane, 4 m a hop.",
    "Do the leapfrog routine over 12 m, 4 m per hop.",
    "Run the leapfrog demonstration: 4 m hops to the far end.",
])
def test_the_trial_named_as_a_thing(text: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating("spot_a", 4, 3)


@pytest.mark.parametrize(("text", "first"), [
    # the side a robot is on, started from or not
    ("Hop 12 m in 4 m legs by turns; begin on the left.", "spot_a"),
    ("Hop 12 m in 4 m legs by turns, left side first.", "spot_a"),
    ("Hop 12 m in 4 m legs by turns; do not start from the left lane.", "spot_b"),
])
def test_who_starts_by_the_side(text: str, first: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, 4, 3)


@pytest.mark.parametrize("text", [
    "As agreed, hop 12 m in 4 m legs, each leg made only while the other spot is at rest.",
    "Hop 12 m in 4 m legs by turns, starting with whichever robot is available.",
])
def test_framing_and_conditions_of_each_leg(text: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(legs[0][0], 4, 3)


def test_a_heading_of_settings() -> None:
    legs, chained = _reading("Drill parameters: distance 12 m; hop: 4 m; turn taking: yes.")
    assert chained
    assert legs == _alternating("spot_a", 4, 3)
