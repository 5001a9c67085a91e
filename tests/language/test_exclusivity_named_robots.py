"""The one-robot-per-place rule said of the robots by name, by description or as "the former" and
"the latter": a robot at a place while the other is there, or entering a place the other occupies.
Each with its negated (the rule) and its permission (leave to share) form."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import load_team
from tests.language.houses import TEAMS, four_task_resources

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
WORK = "Check POI 1 and POI 2 with both the thermal and the visual camera. "
EXCLUSIVE = {"poi_1": 1, "poi_2": 1}


def _resources(text: str) -> dict[str, int]:
    return four_task_resources(WORK + text, CROSS_TEAM)


@pytest.mark.parametrize(("text", "exclusive"), [
    # the other robot said present by "while ... there"
    ("spot_rgb should never stand at a POI while spot_ir is there.", True),
    ("Spot IR can't be at a POI while Spot RGB is still there.", True),
    ("The infrared dog must not work at a POI whilst the colour dog is present.", True),
    ("spot_ir can be at a POI while spot_rgb is there.", False),
    ("The RGB robot is allowed to be at a site while the IR robot is already there.", False),
    # the place said as the one the other robot occupies
    ("Spot-RGB must not go to a POI that Spot-IR is occupying.", True),
    ("spot_ir should never enter a point occupied by spot_rgb.", True),
    ("spot_rgb may enter a POI which spot_ir occupies.", False),
    ("The thermal robot can go to a site where the visual robot is.", False),
])
def test_a_robot_at_a_place_the_other_holds(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


@pytest.mark.parametrize(("text", "exclusive"), [
    # the robots listed before, taken up as "the former" and "the latter"
    ("Use spot_ir and spot_rgb. The latter must not be at a POI while the former is there.", True),
    ("Use Spot-IR and Spot-RGB. The former can be at a point while the latter is there.", False),
])
def test_the_former_and_the_latter(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


@pytest.mark.parametrize("text", [
    # a robot asked to be there with the other is neither the rule nor leave: it is not read
    "spot_ir must be at the POI while spot_rgb is there.",
    "Spot-IR should wait at a POI while Spot-RGB is there.",
])
def test_a_robot_with_the_other_and_no_polarity_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + text, CROSS_TEAM)


@pytest.mark.parametrize(("text", "exclusive"), [
    # the rule with its reason after "because" or "since" and no comma: a harm goes with the rule
    ("Don't have them at the same POI at the same time because they would collide.", True),
    ("Please don't let them be at one POI together because they might knock the tripod over.", True),
    ("Do not have the dogs at one POI at the same time since they'd almost knock each other over.", True),
    # a thing at a place named in the reason is neither a slip nor a place the rule is said of
    ("Don't let them stand at one POI at the same time because they almost knocked the bucket over.", True),
])
def test_the_rule_with_its_reason_and_no_comma(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


def test_a_reason_against_the_rule_leaves_it_unread() -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + "Don't have them at the same POI at the same time because there's plenty of room.", CROSS_TEAM)
