"""The advance reader on the moves of the robots said one by one: with a modal ("Spot B must
advance 4 m"), a leading "first", the two said as "one" and "the other", a robot waited for, a
list by capital letters with their lengths, and the end of the lane said as a clause."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_leapfrog_reading import TEAM, _alternating, _reading


@pytest.mark.parametrize(("text", "first"), [
    ("spot_b has to hop 4 m, then spot_a hops 4 m, until the corridor ends.", "spot_b"),
    ("Firstly spot_b moves 4 m, then spot_a moves 4 m, and they keep doing so to the end.", "spot_b"),
    ("Spot A shall step 4 m, then wait for Spot B to step 4 m, repeating till the lane is over.", "spot_a"),
    ("We'll alternate: B 4 m, A 4 m, B 4 m, A 4 m, until 12 m.", "spot_b"),
])
def test_moves_said_one_by_one(text: str, first: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, 4, 3)


@pytest.mark.parametrize("text", [
    "Advance one robot 4 m and then the other 4 m; repeat to 12 m.",
    "Send one spot forward 4 m, then the other, and repeat until the end of the lane.",
    "Legs of 4 m to the end; only one spot hops at once.",
    "Is it possible to have them take turns, 4 m at a time, to the far end?",
])
def test_one_and_the_other_in_turn(text: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(legs[0][0], 4, 3)


@pytest.mark.parametrize("text", [
    # one robot said first, another moving first in the list
    "spot_a first. First spot_b moves 4 m, then spot_a moves 4 m, to the end.",
    # a robot waited for before any is said moving: which one starts?
    "Wait for spot_b to hop 4 m, then spot_a hops 4 m, to the end.",
    # the two legs said with different lengths
    "Move one robot 4 m, then the other 3 m, and repeat to 12 m.",
])
def test_moves_that_contradict_are_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, TEAM)


@pytest.mark.parametrize(("text", "first"), [
    # base forms of the verb, the noun and its length without a verb or colon
    ("Robot B go 4 meter, then robot A go 4 meter, like this until 12 meter.", "spot_b"),
    ("Robots make leapfrog 12 meter, stride 4 meter, robot A make first.", "spot_a"),
    ("Robots move by turn, every leg 4 meter, total 12 meter, start robot B.", "spot_b"),
    ("Each robot walk 4 meter and wait other robot, repeat until 12 meter.", None),
    ("Make the leapfrog with legs of 4 meter until the corridor finish.", None),
    # both robots said as the subject: a move of both, not one after the other
    ("Robot A and robot B advance 12 m in 4 m hops, taking turns.", None),
    ("Spot A and Spot B walk 4 m at a time, by turns, to the end.", None),
])
def test_simple_grammar_and_coordinated_subjects(text: str, first: str | None) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first or legs[0][0], 4, 3)


def test_a_leg_of_each_robot_after_a_coordinated_subject_is_independent() -> None:
    legs, chained = _reading("Spot A and Spot B: no alternation, both walk 12 m with 4 m strides.")
    assert not chained
    assert sorted(legs) == sorted(_alternating("spot_a", 4, 3))


@pytest.mark.parametrize(("text", "first"), [
    # one robot moving after the other said has stopped, fronted or not
    ("Hop to 12 m in 4 m legs; once spot_a has stopped, spot_b hops.", "spot_a"),
    ("Hop to 12 m in 4 m legs; spot_b only moves once spot_a has finished.", "spot_a"),
    ("Hop to 12 m in 4 m legs; after spot_b hops, spot_a follows.", "spot_b"),
    # a hedge after a length
    ("Leapfrog 12 m, 4 m or thereabouts per hop, spot_b first.", "spot_b"),
])
def test_who_starts_by_what_the_other_waits_for(text: str, first: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, 4, 3)


def test_moving_once_a_robot_has_stopped_is_no_count() -> None:
    with pytest.raises(PartialReading):
        build_mission("Hop to 12 m in 4 m legs; A moves once B has stopped, B moves once A has stopped.", TEAM)


@pytest.mark.parametrize(("text", "first"), [
    # who starts, said with no word of alternation, orders the legs
    ("Walk 12 m in 4 m legs; spot_b goes first.", "spot_b"),
    ("Walk 12 m in 4 m legs; spot_a moves after spot_b.", "spot_b"),
])
def test_who_starts_orders_the_legs(text: str, first: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, 4, 3)


def test_who_starts_with_independence_is_refused() -> None:
    with pytest.raises(PartialReading):
        build_mission("Walk 12 m in 4 m legs; spot_b first, no alternation.", TEAM)


def test_one_leg_of_a_repeated_cycle() -> None:
    legs, chained = _reading("The right-lane robot hops one 4 m leg and stops, then the left-lane robot hops one 4 m leg, and so on to 12 m.")
    assert chained
    assert legs == _alternating("spot_b", 4, 3)


def test_one_leg_not_repeated_is_refused() -> None:
    # without the repetition, "one" could be how many legs each robot makes
    with pytest.raises(PartialReading):
        build_mission("The right-lane robot hops one 4 m leg, then the left-lane robot hops one 4 m leg.", TEAM)
