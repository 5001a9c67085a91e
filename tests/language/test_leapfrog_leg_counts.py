"""The advance reader checks a count of legs said with "one" or "a single" against the legs it reads:
"one 6 m hop" to the end of a 12 m lane is two different things, and is refused, never read as
two hops."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_leapfrog_reading import TEAM, _alternating, _reading


@pytest.mark.parametrize(("text", "seg"), [
    ("Each spot does one 12 m run down its lane, taking turns.", 12),
    ("Take turns: each robot makes a single 12 m bound.", 12),
    ("In turns, a single 6 m hop for each robot.", 6),
    ("Each robot advances in one hop apiece to the end of the corridor, alternating.", 12),
    ("Alternating, each spot makes just one leg of 6 m.", 6),
])
def test_a_single_leg_is_one_leg(text: str, seg: float) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating("spot_a", seg, 1)


@pytest.mark.parametrize("text", [
    # one leg said, but the lane's end is farther than that leg
    "Each spot does one 6 m run to the far end of its lane, alternating.",
    "Each robot makes a single 3 m hop to the end of the corridor.",
    "Every robot takes one 4 m run of 4 m to the end of the lane, in turns.",
    # one leg said, and how far is farther
    "Take turns: each robot advances 12 m in one 4 m leg.",
    # one leg between two robots cannot be split between them
    "They make a single 12 m run between them, taking turns.",
    # a count said with a length that does not reach the lane's end
    "Leapfrog to the end of the lane in 4 m hops, two hops each.",
])
def test_a_count_that_disagrees_with_the_legs_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, TEAM)


@pytest.mark.parametrize(("text", "seg", "per_robot"), [
    # "one" a robot, not a count of legs
    ("Alternate: one advances 4 m, then the other advances 4 m, up to the end of the lane.", 4, 3),
    # "one ... at a time" is the manner
    ("Leapfrog down the lane in 3 m hops, one hop at a time.", 3, 4),
    # one leg of a cycle said repeated
    ("Spot A moves one 4 m leg and holds, then Spot B moves one 4 m leg, and so on to the end.", 4, 3),
])
def test_one_that_is_not_a_count(text: str, seg: float, per_robot: int) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating("spot_a", seg, per_robot)
