"""The advance reader on how far and how long a leg is, said in wordings of their own: how far said
before the legs it is made of, the stops on the way, a segment as a hyphenated part of the lane,
a hedged length and the lane by another name."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_leapfrog_reading import TEAM, _alternating, _reading


@pytest.mark.parametrize(("text", "seg", "per_robot"), [
    # how far, then the legs it is made of
    ("Take turns: go 12 m apiece in 4 m hops.", 4, 3),
    ("Leapfrog, 8 m per robot using 2 m bounds.", 2, 4),
    ("A leapfrog 9 m run in 3 m legs.", 3, 3),
    ("Each robot covers 12 m with three 4 m hops, alternating.", 4, 3),
    ("Alternate: 6 m each by 3 m leapfrogs.", 3, 2),
    # the stops on the way, evenly spaced
    ("Take turns to the far end, halting at the 4, 8 m marks and so on.", 4, 3),
    ("Go to the end of the lane in turns, pausing at the 3 m, 6 m and 9 m lines.", 3, 4),
    # a segment as a part of the lane, written as one word
    ("Leapfrog the corridor in third-lane hops.", 4, 3),
    # a hedged length, the lane by another name
    ("Leapfrog down the aisle, roughly 6 m per turn.", 6, 2),
    ("Take turns along the whole hallway, around 4 m each time.", 4, 3),
])
def test_amounts_said_in_other_ways(text: str, seg: float, per_robot: int) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(legs[0][0], seg, per_robot)


def test_stops_on_the_way_with_independence() -> None:
    legs, chained = _reading("Both robots walk to the end of the lane, stopping at the 4 and 8 m marks; they needn't take turns.")
    assert not chained
    assert sorted(legs) == sorted(_alternating("spot_a", 4, 3))


@pytest.mark.parametrize("text", [
    # stops not evenly spaced, or past the end, or no end said
    "Leapfrog to the end, stopping at the 4 and 6 m marks.",
    "Leapfrog 6 m, pausing at the 3, 6 and 9 m marks.",
    "Leapfrog, pausing at the 3, 6 and 9 m marks.",
    # how far and a leg that does not divide it the same way
    "Leapfrog 9 m each in 4 m hops, three hops each.",
])
def test_amounts_that_do_not_settle_the_advance_are_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, TEAM)


def test_unit_said_once_for_distance_and_legs() -> None:
    legs, chained = _reading("Twelve metres in hops of four, leapfrogging.")
    assert chained
    assert legs == _alternating("spot_a", 4, 3)


@pytest.mark.parametrize(("text", "seg", "per_robot"), [
    # how far said of each robot, and from its start
    ("Take turns in 2 m legs, 8 m for each robot.", 2, 4),
    ("Take turns in 2 m legs; a total of 8 m per spot.", 2, 4),
    ("Take turns in 2 m legs until each is 8 m past its starting point.", 2, 4),
    # the far end of the lane said with its owner, a marker reached as far as
    ("Hop down the corridor to their far end in turns, 4 m a hop.", 4, 3),
    ("Hop in 2 m legs by turns as far as the 8 m post.", 2, 4),
])
def test_how_far_said_of_each_robot(text: str, seg: float, per_robot: int) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating("spot_a", seg, per_robot)


@pytest.mark.parametrize(("text", "seg", "per_robot"), [
    ("Take turns over the first half of the corridor, 2 m a leg.", 2, 3),
    ("Take turns along two-thirds of the lane in 2 m legs.", 2, 4),
])
def test_part_of_the_lane_in_other_words(text: str, seg: float, per_robot: int) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating("spot_a", seg, per_robot)
