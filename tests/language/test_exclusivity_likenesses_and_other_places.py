"""The one-robot rule and leave to share in further words: a place likened to what holds one at a
time, one occupant or one said alone with a place, the rule said with care or insistence, each
robot kept off the other's place or from where the other works, "the one spot" as the same spot,
"together on one", harm said as a habit, and the marks of a stage or squares of a board as places."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_exclusivity_words import CROSS_TEAM, EXCLUSIVE, _resources


@pytest.mark.parametrize(("text", "exclusive"), [
    ("Think of every point as a single-lane bridge: one occupant at a time.", True),
    ("Single-robot occupancy at every point.", True),
    ("One at a point.", True),
    ("Take care that each POI is attended by at most one robot at any moment.", True),
    ("We insist that no point be visited by two robots at the same time.", True),
    ("Keep the robots off each other's spots.", True),
    ("Never let one go where the other robot is working.", True),
    ("Don't have both robots landing on the one point together.", True),
    ("The robots go in turns at each POI, never together on one.", True),
    ("Never two machines on one site at once.", True),
    ("Only one robot per POI at a time; they have a habit of colliding.", True),
    ("Sharing a mark is fine.", False),
])
def test_rule_and_leave_in_further_words(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


def test_marks_after_a_quantifier_are_the_places() -> None:
    p = build_mission("Thermal and visual checks on both marks. Robots may share a mark.", CROSS_TEAM)
    assert p.unparsed == () and len(p.mission.tasks) == 4
    assert dict(p.mission.resources) == {}


def test_together_at_a_place_without_polarity_is_refused() -> None:
    with pytest.raises(PartialReading):
        build_mission("Inspect POI 1 and POI 2 thermally and visually. Together at POI 1.", CROSS_TEAM)
