"""The advance reader on the reason given for taking turns: passed over when alternation is asked
for and the reason only restates it, reported when it could change the reading."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_leapfrog_reading import TEAM, _alternating, _reading


@pytest.mark.parametrize("text", [
    # the reason before the request, and after it
    "Our motion-capture rig sees one walking robot at a time, so please leapfrog to the end in 4 m hops.",
    "Leapfrog to the end in 4 m hops, because the lidar mapper can only register one moving unit at a time.",
    # a purpose: one robot kept still, an anchor, a watcher
    "Take turns down the lane in 4 m bounds so that one of them is always stationary.",
    "In order to keep a fixed anchor for the survey, alternate 4 m hops to the end of the lane.",
    "Leapfrog the lane in 4 m hops. The idea is that the stationary one keeps watch while the other moves.",
])
def test_reason_for_alternating_is_passed_over(text: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(legs[0][0], 4, 3)


@pytest.mark.parametrize("text", [
    # a negation, a number or a robot in the reason
    "Leapfrog to the end in 4 m hops, because the mapper cannot see one robot at a time.",
    "Leapfrog to the end in 4 m hops so that one robot is stationary for 10 seconds.",
    "Leapfrog to the end in 4 m hops so that spot_b is the stationary one.",
    # a reason for alternating where independence is asked for
    "Go to the end in 4 m hops at their own pace, so that one of them stays stationary.",
])
def test_reason_that_could_change_the_reading_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, TEAM)


@pytest.mark.parametrize("text", [
    # what the robot that stands does besides standing
    "Leapfrog to the end of the lane in 4 m hops: one advances while the other stands still and observes.",
    "Go down the lane in 4 m bounds, one moving while the other holds position and keeps watch.",
])
def test_the_standing_robot_may_watch_too(text: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(legs[0][0], 4, 3)


def test_a_second_thing_the_standing_robot_does_that_is_no_standing_is_refused() -> None:
    with pytest.raises(PartialReading):
        build_mission("Leapfrog to the end of the lane in 4 m hops: one advances while the other stands still and scans.", TEAM)
