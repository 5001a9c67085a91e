"""Advance wordings the readers of `fleet.language.offline.leapfrog` take beside their core forms:
lanes with a modifier, the other robot's last leg by any segment noun, alternation between them,
the abbreviation "alt", independence of each robot's own legs, a part of the lane's length, the
first robot's leg said after "first", "leapfrog 2 m, up to 8 m", and what carries nothing here
(a size said with a length, "or anything", "it's fine", "I'd like to watch")."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_leapfrog_reading import TEAM, _alternating, _reading


@pytest.mark.parametrize(("text", "first", "seg", "per_robot"), [
    ("Advance 9 m down your respective lanes in 3 m bounds, taking turns, spot_a first.", "spot_a", 3, 3),
    ("Leapfrog 8 m in 4 m stages, spot_b first; a robot moves only after the other has finished its current stage.", "spot_b", 4, 2),
    ("Move 6 m in 2 m hops, alternating between the two of them, spot_b leading.", "spot_b", 2, 3),
    ("alt advance 8 m in 4 m hops, spot_a first", "spot_a", 4, 2),
    ("Bound over half the corridor's length in 3 m hops, alternating, spot_b first.", "spot_b", 3, 2),
    ("Small hops, about 2 meters each time, alternating, up to 6 m, spot_a first.", "spot_a", 2, 3),
    ("I'd love to watch them leapfrog 8 m in 4 m bounds, spot_b first.", "spot_b", 4, 2),
    # the first robot's leg said after "first", the other's after "then"
    ("Spot A goes first 3 m, then spot B 3 m, and so on to 9 m.", "spot_a", 3, 3),
    ("spot_b first, leapfrog 3 m, up to 9 m", "spot_b", 3, 3),
    # the manner before its verb, the other said following, and a cue kept up
    ("In turn move the robots 4 m until both reach 8 m, spot_b first.", "spot_b", 4, 2),
    ("Advance 8 m in 4 m moves, spot_a first, the other one following.", "spot_a", 4, 2),
    ("Advance 8 m in 4 m legs, spot_b leading; keep the robots alternating throughout.", "spot_b", 4, 2),
    ("Advance 8 m in 4 m legs; going together is not allowed; spot_b first.", "spot_b", 4, 2),
    # base forms of the verbs, and "only one of them ... at a time"
    ("Robots go 8 m with step 4 m, one advance and other hold, spot_a first.", "spot_a", 4, 2),
    ("Advance 8 m in 4 m hops; only one of the two moving at a time; spot_b first.", "spot_b", 4, 2),
    ("Leapfrog twice each, 4 m per hop, spot_a first.", "spot_a", 4, 2),
    ("Advance 8 m in 4 m bounds, spot_b first; one robot moves, the other holds.", "spot_b", 4, 2),
    ("Advance 8 m in 4 m bounds, starting with spot_a and alternating thereafter.", "spot_a", 4, 2),
    ("Move 8m in 4m steps, alternating, spot_b 1st.", "spot_b", 4, 2),
    ("Leapfrog until the corridor end, 4 m hops, spot_b first.", "spot_b", 4, 3),  # the 12 m lane
])
def test_alternation_said_many_ways(text: str, first: str, seg: float, per_robot: int) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, seg, per_robot)


@pytest.mark.parametrize("text", [
    "Leapfrog 8 m in 4 m hops. Who goes first, is irrelevant.",
    "Leapfrog 8 m in 4 m hops; the start is unimportant.",
    "Leapfrog 8 m in 4 m hops, with either robot first.",
])
def test_who_goes_first_said_not_to_matter(text: str) -> None:
    legs, chained = _reading(text)
    assert chained and legs == _alternating(legs[0][0], 4, 2)


@pytest.mark.parametrize("text", [
    "Each of them at its own pace, 3 m hops, 9 m.",
    "Advance 9 m in 3 m legs; every robot just covers its own legs in order.",
    "Advance 9 m in 3 m legs. No turn-taking is needed.",
    "They needn't wait for each other or anything; 3 m steps to 9 m.",
    "They may move at once, that's fine; 3 m steps for 9 m.",
    "Going together is okay; 3 m steps for 9 m.",
    "Advance 9 m in 3 m bounds; each robot goes on its own.",
    "Advance 9 m in 3 m bounds; synchronised movement is not required.",
])
def test_independence_and_what_carries_nothing(text: str) -> None:
    legs, chained = _reading(text)
    assert not chained
    assert sorted(legs) == sorted(_alternating("spot_a", 3, 3))


@pytest.mark.parametrize("text", [
    "Leapfrog 8 m.",  # the leg or how far?
    "Leapfrog the lane in big steps.",  # a size with no length
    "Advance 9 m in 3 m legs, taking turns; each robot completes its own legs in sequence.",  # alternation and independence
    "Advance 9 m in 3 m legs, alternating; moving together is fine.",  # the same
])
def test_what_does_not_settle_the_advance_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, TEAM)


@pytest.mark.parametrize(("text", "first"), [
    # the other robot by its letter alone after the first was named in full
    ("Leapfrog 8 m in 4 m hops; Spot B only moves once A has stopped.", "spot_a"),
    ("Advance 8 m in 4 m bounds, taking turns: Spot A waits for B each time.", "spot_b"),
])
def test_the_other_robot_by_its_letter_in_an_order_of_the_two(text: str, first: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, 4, 2)


def test_a_small_letter_after_the_first_robot_is_no_robot() -> None:
    with pytest.raises(PartialReading):
        build_mission("Leapfrog 8 m in 4 m hops; Spot B only moves once a robot has stopped.", TEAM)
