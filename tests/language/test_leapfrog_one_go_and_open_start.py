"""Advance wordings beside the core forms: who starts left to others ("is left to the crew",
"either unit may make the opening hop", "don't matter none"), the whole way in one go with the
other robot doing likewise after, the first robot's leg said by a bare verb before "then", the
roles said swapped ("and vice versa"), the verb left out of "each one alone", and "until both
units reach the end"."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_leapfrog_reading import TEAM, _alternating, _reading


@pytest.mark.parametrize("text", [
    "Leapfrog 8 m in 4 m hops; who moves first is left to the crew.",
    "Leapfrog 8 m in 4 m hops; which spot takes the first hop is up to the field team.",
    "Alternate 4 m hops over 8 m; either unit may make the opening hop.",
    "Leapfrog 8 m in 4 m hops. It don't matter none who starts.",
])
def test_who_starts_left_open(text: str) -> None:
    legs, chained = _reading(text)
    assert chained and legs == _alternating(legs[0][0], 4, 2)


@pytest.mark.parametrize(("text", "first"), [
    ("Spot B trundles down to the end of the lane in one go; once it's there, spot A does the same.", "spot_b"),
    ("First the robot A goes to the end of the lane in a single movement. After, the robot B does likewise.", "spot_a"),
    ("Robot B trundles down to the end of the lane in one go, and once it's there A does likewise.", "spot_b"),
])
def test_the_whole_way_in_one_go_then_the_other(text: str, first: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, 12, 1)


def test_one_go_each_without_waiting_is_independent() -> None:
    legs, chained = _reading("Send both robots 8 metres straight down their lanes, one go each, no waiting on the other.")
    assert not chained
    assert sorted(legs) == [("spot_a", 8), ("spot_b", 8)]


@pytest.mark.parametrize(("text", "first", "seg", "per_robot"), [
    # the first robot's leg said by a bare verb, the other's after "then", the cycle said again
    ("Right lane robot first. Advance 2 m, then left robot 2 m, then again the same, 4 m in total each.", "spot_b", 2, 2),
    # the roles said once and swapped
    ("Spot A moves first. Alternating 3 m legs to 9 m. Spot B holds while A moves, and vice versa.", "spot_a", 3, 3),
    ("Robot B goes first. Alternate 3 m hops until both units reach the end of the lane.", "spot_b", 3, 4),
    # each movement's length said with "being"
    ("spot_a shall move first; thereafter they alternate, each movement being 2 metres, until each robot has travelled 6 metres.", "spot_a", 2, 3),
])
def test_alternation_with_the_leg_said_by_the_move(text: str, first: str, seg: float, per_robot: int) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, seg, per_robot)


def test_each_one_alone_is_independence() -> None:
    legs, chained = _reading("The two robots go 6 m in 2 m steps, each one alone, without waiting for the other.")
    assert not chained
    assert sorted(legs) == sorted(_alternating("spot_a", 2, 3))


def test_left_said_of_a_choice_is_no_lane() -> None:
    # "left" here is the left lane's robot, not a choice left to someone
    legs, chained = _reading("Leapfrog 8 m in 4 m hops, the left robot first.")
    assert chained and legs == _alternating("spot_a", 4, 2)


def test_one_go_with_a_different_leg_is_refused() -> None:
    with pytest.raises(PartialReading):
        build_mission("Leapfrog 12 m in 3 m hops, in one go.", TEAM)


def test_a_bare_move_before_then_is_a_leg_only_before_the_other_robot() -> None:
    # "then stop" names no robot: 6 m could be how far, and nothing says the leg
    with pytest.raises(PartialReading):
        build_mission("Spot A first. Move 6 m, then stop.", TEAM)
