"""Advance wordings read by `fleet.language.offline.leapfrog` in forms and speech: settings written
as code ("seg_m=2"), quoted questions answered on the next line, a robot named twice side by side
("the right one (spot_b)"), the robots by their capitals together ("B & A"), a robot addressed
after its verb, the sailors' sides, the other robot said "next", who starts left to the robots or
the crew, "one robot per turn", how far as a bare number ("3 m hops, to nine"),
a single leg that is the whole way, each robot at its own time, and the words around the advance
that ask for nothing (hesitations, "report back when done", "what if we had them ...")."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_leapfrog_reading import TEAM, _alternating, _reading


@pytest.mark.parametrize(("text", "first", "seg", "per_robot"), [
    # settings as code or a form: "=" is a setting's colon, a key's unit suffix its length's unit
    ("advance(total_m=8, seg_m=2, alternating=yes, lead=spot_b)", "spot_b", 2, 4),
    ("Leapfrog drill. Range = 9 m, step = 3 m, leader = spot_a.", "spot_a", 3, 3),
    # a robot named twice side by side is one robot
    ("Advance 6 m in 3 m hops, alternating; the right one (spot_b) starts.", "spot_b", 3, 2),
    ("Leapfrog 8 m, 4 m per hop, and the left-lane robot, spot_a, always leads.", "spot_a", 4, 2),
    ("Leapfrog 8 m in 4 m hops, alternating; A (the left one) went first.", "spot_a", 4, 2),
    # both by their capitals, addressed; the opening "Right," is no robot
    ("Right, B & A, 2 m hops to 6 m, taking turns, B first.", "spot_b", 2, 3),
    ("B+A: 4 m hops, 8 m, alt, A first", "spot_a", 4, 2),
    # the robot addressed after its verb, the next one after "now"
    ("Move ahead, spot_b, 3 m. Now spot_a, 3 m. Keep alternating until each of you has covered 9 m.", "spot_b", 3, 3),
    # the sides as sailors say them
    ("Advance 6 m in 3 m bounds, taking turns, the port robot first.", "spot_a", 3, 2),
    ("Advance 6 m in 3 m bounds, taking turns, the starboard unit first.", "spot_b", 3, 2),
    # "alternate" with what alternates; one robot per turn; "first ..., after ..."
    ("Cover 8 m, 2 m legs; the robots alternate bounds; spot_a starts.", "spot_a", 2, 4),
    ("Advance 6 m in 2 m steps, one robot per turn, spot_b first.", "spot_b", 2, 3),
    ("Advance 8 m in 4 m hops. First the left robot goes, after the right robot, and so on.", "spot_a", 4, 2),
    # a single leg that is the whole way, each
    ("Advance to the end of the lane, a single 12 m bound each, taking turns, spot_b first.", "spot_b", 12, 1),
    ("Take turns to the end of the lane. One hop of 12 m. spot_a goes first.", "spot_a", 12, 1),
    # "one go" is no leg count when "one" is a robot going first
    ("Advance 6 m, 3 m per hop, one after the other, the right one go first.", "spot_b", 3, 2),
    # hesitations, a suggestion, a sign-off, a hedge
    ("uh, leapfrog 6 m, um, in 3 m hops, yeah, spot_a first.", "spot_a", 3, 2),
    ("What if we had them bound 8 m in 4 m hops, alternating, spot_b first?", "spot_b", 4, 2),
    ("Leapfrog 6 m in 2 m hops, spot_a first. Report back when done.", "spot_a", 2, 3),
    ("It could be nice to leapfrog 8 m in 4 m hops, spot_b leading.", "spot_b", 4, 2),
    ("Mobilize the robots down the row, 4 m hops to 8 m, alternating, spot_a first.", "spot_a", 4, 2),
    # the other robot said "next"; how far as a bare number at its clause's end, metres said before
    ("Right robot hops first, left robot next, 3 m hops, up to nine.", "spot_b", 3, 3),
])
def test_alternation_in_forms_and_speech(text: str, first: str, seg: float, per_robot: int) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, seg, per_robot)


@pytest.mark.parametrize("text", [
    # quoted questions and their replies
    "> Distance?\n8 m\n> Hop length?\n4 m each.\n> Take turns?\nYes.\n> Who starts?\nWhichever one is ready to go first can.",
    "Leapfrog 8 m in 4 m hops; whichever one you think should start.",
    "Leapfrog 8 m in 4 m hops, alternating, without worrying about who starts.",
    "Leapfrog 8 m in 4 m hops.\nLead robot: (unspecified)",
])
def test_who_starts_left_open(text: str) -> None:
    legs, chained = _reading(text)
    assert chained and legs == _alternating(legs[0][0], 4, 2)


@pytest.mark.parametrize("text", [
    "> How far should they go?\n9 m.\n> Leg length?\n3 m.\n> Turn taking?\nNo.",
    "Each robot walks 9 m in 3 m legs whenever it likes.",
    "Go to the end of the lane. Each robot moves when it wants, one 12 m step.",
])
def test_each_robot_at_its_own_time(text: str) -> None:
    legs, chained = _reading(text)
    assert not chained
    expected = _alternating("spot_a", 12, 1) if "12 m" in text else _alternating("spot_a", 3, 3)
    assert sorted(legs) == sorted(expected)


@pytest.mark.parametrize("text", [
    "spot_a hops one 4 m leg, then spot_b hops one 4 m leg.",  # one leg each, or one leg of a cycle?
    "Leapfrog 8 m; one single 4 m hop.",  # one leg, but not the whole way
    "Right, 4 m hops to 8 m, alternating.",  # the right robot, or the opening word? (a length after)
    "Advance 8 m in 4 m hops; Q and B start.",  # a capital that is no robot's
    "Alternating, spot_a first, three metres, to six.",  # "three metres" is how far, and so is "to six"
    "Advance 8 m in 4 m hops. First the right robot moves, after the left robot has stopped.",  # which is first?
])
def test_what_stays_unsettled_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, TEAM)
