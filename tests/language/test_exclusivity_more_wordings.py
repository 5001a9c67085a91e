"""The one-robot rule and leave to share in more wordings: harm said as awkwardness with "so avoid
that", "nobody" as the robots denied, a place occupied "by more than one robot", a place after the
number of robots at it ("both dogs on one spot"), a robot approaching a place, "between the robots",
"nothing herein restricts", a rule denied with "ain't no", "if they like", a legal lead-in that
holds nothing, reasons of fragility, and a leave said again of the other places ("and in POI 2
also")."""

from __future__ import annotations

import pytest

from fleet.language import build_mission
from fleet.model import load_team
from tests.language.houses import TEAMS, four_task_resources

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
WORK = "Inspect POI 1 and POI 2 thermally and visually. "
EXCLUSIVE = {"poi_1": 1, "poi_2": 1}


def _resources(text: str) -> dict[str, int]:
    return four_task_resources(WORK + text, CROSS_TEAM)


@pytest.mark.parametrize("text", [
    "It would be rather unfortunate if the two robots ended up at one POI at once, so please avoid that.",
    "Two robots at the same point at the same time: avoid that.",
    "Nobody shares a point of interest.",
    "No one doubles up at a POI.",
    "No POI may be occupied by more than one robot at a time.",
    "Don't put both dogs on one spot.",
    "Notwithstanding anything to the contrary, no POI shall be shared by the robots.",
    "Only one robot at a POI at a time; the objects are fragile.",
    "For the protection of the exhibits, only one robot at a point at any time.",
])
def test_the_rule(text: str) -> None:
    assert _resources(text) == EXCLUSIVE


@pytest.mark.parametrize("text", [
    "Sharing points of interest between the robots is fine.",
    "The robots may approach a POI together.",
    "Nothing in this request restricts concurrent occupancy of a POI.",
    "There ain't no rule about sharing, the dogs can be at the same spot if they like.",
    "They may share a POI, no prob.",
    "The two robots together is allowed at POI 1, and at POI 2 too, no problem.",
    "The robots may share a POI; the objects are not fragile.",
])
def test_leave_to_share(text: str) -> None:
    assert _resources(text) == {}


def test_leave_said_of_one_place_only_is_reported() -> None:
    p = build_mission(WORK + "The two robots together is allowed at POI 1.", CROSS_TEAM, allow_partial=True)
    assert p.unparsed


def test_a_fragile_reason_against_leave_is_not_taken() -> None:
    p = build_mission(WORK + "The robots may share a POI; the objects are fragile.", CROSS_TEAM, allow_partial=True)
    assert p.unparsed


def test_there_after_a_rule_is_the_place_it_named() -> None:
    # the one place named by the leave said before, with no work said before it
    p = build_mission("Both Spots can approach the ice bucket at the same time. Check it thermally and visually.", CROSS_TEAM)
    assert sorted(t.location for t in p.mission.tasks) == ["poi_2", "poi_2"]
    assert dict(p.mission.resources) == {}


def test_there_before_the_rule_is_not_its_place() -> None:
    p = build_mission("Get a heat scan there. Only one robot at POI 2 at a time.", CROSS_TEAM, allow_partial=True)
    assert p.unparsed
