"""What is said around the one-robot rule: how firm it is ("treat that as a hard rule, not a
preference"), that the work is done inside it ("Within that rule, ..."), a restatement marker ("In
other words, ..."), the speaker's wish ("I'd prefer they not share"), the robots said by their
cameras ("never both cameras at one POI"), leave to work at different places after it ("though they
may work at different POIs in parallel"), and a reason after it that states what stands at a place
("because the cone sits on a narrow ledge")."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import load_team
from tests.language.houses import TEAMS

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
WORK = "Thermally and visually check POI 1 and POI 2. "
EXCLUSIVE = {"poi_1": 1, "poi_2": 1}


def _resources(text: str) -> dict[str, int]:
    p = build_mission(text, CROSS_TEAM)
    assert len(p.mission.tasks) == 4
    return dict(p.mission.resources)


@pytest.mark.parametrize("text", [
    WORK + "Robots never share a point. Consider this a hard requirement, not a wish.",
    WORK + "Keep one robot per POI at a time, and please regard that as strict rather than a suggestion.",
    WORK + "Two robots at one POI are not allowed. This is non-negotiable.",
    WORK + "No two robots at a POI together; no exceptions.",
    "Never two Spots at one point at a time. Under that constraint, " + WORK,
    "One robot per POI at any moment. Subject to that, " + WORK,
    WORK + "Only one robot may stand at a POI. In other words, the second one waits till the first has left.",
    WORK + "One robot per POI at a time. To be clear, no sharing of a point.",
])
def test_firmness_scope_and_restatement_keep_the_rule(text: str) -> None:
    assert _resources(text) == EXCLUSIVE


@pytest.mark.parametrize("text", [
    # said soft, the rule is not one the plan can hold as it is said
    WORK + "Robots never share a point. Treat it as a preference only.",
    WORK + "Robots never share a point. Take that as a wish rather than a rule.",
    # firmness with no rule said before it is of nothing
    WORK + "Treat that as a hard rule, not a preference.",
    "Within that restriction, " + WORK,
])
def test_a_soft_rule_or_firmness_of_nothing_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, CROSS_TEAM)


@pytest.mark.parametrize(("text", "exclusive"), [
    (WORK + "I'd much prefer that the dogs never overlap at a POI.", True),
    (WORK + "We would prefer the robots not to be at one POI at the same time.", True),
    (WORK + "I want the two Spots kept apart at the inspection points.", True),
    (WORK + "I don't want the robots sharing a point of interest.", True),
    (WORK + "The robots needn't be kept apart at the POIs.", False),
])
def test_a_wish_takes_the_polarity_of_what_is_wished(text: str, exclusive: bool) -> None:
    assert (_resources(text) == EXCLUSIVE) is exclusive


@pytest.mark.parametrize("text", [
    WORK + "I'd prefer the robots share a POI.",
    WORK + "I want the dogs to share a point.",
])
def test_a_wish_to_share_gives_no_leave(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, CROSS_TEAM)


@pytest.mark.parametrize(("text", "exclusive"), [
    (WORK + "Never both cameras at the same point at once.", True),
    (WORK + "The two sensors must not share a POI.", True),
    (WORK + "Both cameras may work at the same POI at the same time.", False),
    (WORK + "No two robots at a POI at the same moment.", True),
])
def test_the_robots_said_by_their_cameras(text: str, exclusive: bool) -> None:
    assert (_resources(text) == EXCLUSIVE) is exclusive


@pytest.mark.parametrize("text", [
    WORK + "The robots can't be at the same POI at once, though they can work at different POIs simultaneously.",
    WORK + "Never two robots at a point, although they may be at separate points in parallel.",
])
def test_leave_at_different_places_after_the_rule_keeps_it(text: str) -> None:
    assert _resources(text) == EXCLUSIVE


def test_leave_at_one_place_after_the_rule_is_refused() -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + "Never two robots at a point, though they may share POI 2.", CROSS_TEAM)


@pytest.mark.parametrize("text", [
    WORK + "Only one robot at a POI at a time, because the cone sits on a narrow ledge.",
    WORK + "Never two dogs at a point, since the bucket stands on a wobbly shelf and two of them would knock it over.",
])
def test_a_reason_that_says_what_stands_at_a_place(text: str) -> None:
    assert _resources(text) == EXCLUSIVE


def test_a_reason_with_a_place_by_number_is_still_reported() -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + "Only one robot at a POI at a time, because POI 2 sits on a narrow ledge.", CROSS_TEAM)


@pytest.mark.parametrize("text", [
    WORK + "No two robots at a point at once, because the site plan assumes one robot per zone.",
    WORK + "Never let the Spots share a POI, as our safety case is written for a single machine per area.",
    WORK + "The robots must not overlap at a point, as the other dog's heat would spoil the reading.",
])
def test_a_reason_that_says_the_rule_again(text: str) -> None:
    assert _resources(text) == EXCLUSIVE


def test_a_reason_for_leave_that_says_the_rule_is_refused() -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + "The robots may share a POI, because our insurance assumes one robot per zone.", CROSS_TEAM)


@pytest.mark.parametrize("text", [
    "Take heat images of both POIs. The dogs needn't stay apart, since just one of them is taking part anyway.",
    "Photograph POI 1 and POI 2. The robots may share a point, as only one robot is working today.",
])
def test_a_reason_that_makes_leave_moot(text: str) -> None:
    p = build_mission(text, CROSS_TEAM)
    assert len(p.mission.tasks) == 2 and not p.mission.resources


@pytest.mark.parametrize("text", [
    # both senses asked for: both robots take part, so the reason is wrong
    WORK + "No need to keep the robots apart, since only one of them is involved anyway.",
    # a reason that says only one robot works is no reason for the rule
    "Take heat images of both POIs. Never two robots at a point, since only one of them is involved anyway.",
])
def test_a_reason_of_one_robot_at_odds_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, CROSS_TEAM)


@pytest.mark.parametrize("text", [
    "Take heat images of both POIs. Only one robot.",
    WORK + "Just one of the dogs, please.",
    WORK + "One robot only.",
])
def test_one_robot_said_of_no_place_or_time_is_a_count_reported(text: str) -> None:
    with pytest.raises(PartialReading, match="a number of robots to use"):
        build_mission(text, CROSS_TEAM)


@pytest.mark.parametrize("text", [
    WORK + "Only one robot per point.",
    WORK + "Just one robot at a time.",
    WORK + "Each POI: one robot only.",
])
def test_one_robot_with_its_place_or_time_is_the_rule(text: str) -> None:
    assert _resources(text) == EXCLUSIVE


@pytest.mark.parametrize("text", [
    WORK + "No two robots at a point at once, as in the original experiment.",
    WORK + "One robot per POI at a time, just like in the paper's trial.",
])
def test_the_rule_as_the_trial_had_it(text: str) -> None:
    assert _resources(text) == EXCLUSIVE


@pytest.mark.parametrize("text", [
    # "as in the trial" is no reason after leave, nor after nothing
    WORK + "The robots may share a point, as in the original experiment.",
    WORK + "As in the published trial.",
])
def test_the_trial_said_with_leave_or_alone_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, CROSS_TEAM)


@pytest.mark.parametrize(("text", "tasks"), [
    ("Is it possible for both Spots to check POI 1 visually and thermally?", 2),
    ("Would it be feasible to take a heat image of POI 2?", 1),
])
def test_a_request_asked_as_whether_it_is_possible(text: str, tasks: int) -> None:
    assert len(build_mission(text, CROSS_TEAM).mission.tasks) == tasks
