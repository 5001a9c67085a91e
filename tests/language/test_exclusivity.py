"""The exclusivity frame: co-presence of robots at a place (sharing, overlap, co-location, side by
side) or the rule against it (exclusive access, waiting, taking turns), as a verb or a noun, read
with its polarity: forbidden is the one-robot rule, allowed or not required is leave to share."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.language.offline.exclusivity import clause_verdict
from fleet.model import load_team
from tests.language.houses import TEAMS

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
WORK = "Inspect POI 1 and POI 2 thermally and visually. "


def _exclusive(text: str) -> bool:
    p = build_mission(WORK + text, CROSS_TEAM)
    assert len(p.mission.tasks) == 4
    return dict(p.mission.resources) == {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize("text", [
    # co-presence forbidden, as a noun
    "Joint occupancy of any point of interest is prohibited.",
    "Overlapping presence at a POI: forbidden.",
    "We want no co-location of the robots at a POI.",
    "Prevention of double occupancy at each POI, please.",
    # co-presence forbidden, as a verb
    "The two robots mustn't share a point of interest.",
    "Never let the Spots overlap at a POI.",
    "Don't have the robots standing side by side at a point.",
    "None of the points may be shared by the robots at once.",
    "Stop the robots from sharing a POI.",
    # the rule itself, said by what the robots do
    "If a robot is already at a POI, the other one has to wait.",
    "The robot that arrives second waits till the first has left the POI.",
    "Exclusive use of a POI for each robot, please.",
    "The robots take turns at the points of interest.",
    # "apart" with a gloss of what it means
    "Spot-IR and Spot-RGB are to stay apart: no two robots at one POI at a time.",
    # one robot said with a limiting word, as a noun phrase; robots named by their sensor; other verbs of crowding
    "Occupancy of each point by a single robot only.",
    "The thermal camera and the colour camera may never be at one POI together.",
    "Please don't bunch the dogs up at a point of interest.",
    # a reason said with the rule, in its clause or next to it
    "Since the POIs are cramped, at most one robot at a POI at a time.",
    "To be safe, never two robots at the same point at once.",
    # a place said to hold several robots, denied
    "No point of interest should ever have both robots on it.",
])
def test_co_presence_forbidden_is_the_one_robot_rule(text: str) -> None:
    assert _exclusive(text)


@pytest.mark.parametrize("text", [
    # co-presence allowed, as a noun and as a verb
    "Concurrent presence of the robots at a point is fine.",
    "Co-location at the POIs: permitted.",
    "They are allowed to share a point of interest.",
    "The robots can overlap at a POI.",
    "Sharing is ok.",
    "It's no problem if they share a POI.",
    # the rule negated or not required
    "The robots needn't wait for each other.",
    "There's no need for the robots to take turns at a POI.",
    "No limit on sharing the points of interest.",
    "Exclusive access is not required.",
    # the rule denied by its noun, robots called dogs, and room to spare as the reason
    "No occupancy limits.",
    "Both dogs at one point at the same time is acceptable.",
    "The POIs are roomy, so the robots can be there together.",
    "Whether the dogs coincide at a point doesnt matter.",
    "A POI can hold two robots.",
    "Robots can share POIs, the order doesnt matter.",
])
def test_co_presence_allowed_or_the_rule_not_required_is_leave_to_share(text: str) -> None:
    assert not _exclusive(text)
    assert not build_mission(WORK + text, CROSS_TEAM).mission.resources


@pytest.mark.parametrize("text", [
    "The robots should share the load.",  # a word of something else
    "Keep the robots apart.",  # apart by how much?
    "Keep the robots from doubling up, ok?",  # a tag question is not leave
    "The POIs are tiny, so the robots may share them.",  # the reason contradicts the leave
    "There is lots of space at each POI, only one robot at a POI at a time.",  # and here the rule
])
def test_an_unclear_statement_of_the_frame_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + text, CROSS_TEAM)


@pytest.mark.parametrize(("clause", "verdict"), [
    ("two robots may not occupy the same poi at once", "exclusive"),
    ("two robots at one poi is fine", "permitted"),
    ("they can share it", "permitted"),
    ("the robots should stay apart , never at the same poi", "exclusive"),  # read by "never at the same poi"
    ("the robots take turns , never at the same poi", None),  # the negation is not of the rule
    ("the robots must not work at the same time", None),  # no place: not a rule of one robot per place
    ("no overlap", None),  # of time, of data, of places?
    ("the robots may take turns", None),  # leave to do what the rule asks
    ("inspect poi 1 and poi 2 at the same time", None),  # work: left to the other readers
    ("the robots share a poi", None),  # a statement of fact, neither asked nor allowed
    ("it is not a problem if they overlap at a poi", "permitted"),
    ("it is not fine if they overlap at a poi", "exclusive"),
])
def test_a_clause_is_read_by_concept_and_polarity(clause: str, verdict: str | None) -> None:
    assert clause_verdict(clause) == verdict


@pytest.mark.parametrize("text", [
    "The two robots must not run at the same time.",  # a rule of time: no place, no co-presence
    "The dogs should never work simultaneously.",
    "The robots may take turns at each POI.",  # leave to do what the rule asks
    "They can alternate at the points of interest.",
    "They might not take turns.",  # a possibility, or a ban on the rule: unclear
    "The robots could wait for each other.",
])
def test_a_time_alone_or_leave_to_keep_the_rule_is_not_read_as_a_rule(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + text, CROSS_TEAM)


@pytest.mark.parametrize("text", [
    "The two robots must not be together at the same time.",  # co-presence said: the rule
    "A point can only be handled by one robot at a time.",  # one robot with a time: the rule
    "The robots must take turns at each POI.",  # the rule asked for
    "Two robots may not share a POI.",  # "may not" of co-presence: forbidden
])
def test_the_rule_with_a_place_co_presence_or_one_robot_is_still_read(text: str) -> None:
    assert _exclusive(text)


@pytest.mark.parametrize(("text", "exclusive"), [
    # indifference is leave to share; "is a problem" forbids
    ("If the dogs coincide at a point, that is irrelevant.", False),
    ("It makes no difference whether they overlap at a POI.", False),
    ("We don't care if the robots share a point of interest.", False),
    ("Two robots on one POI at once would be a problem.", True),
    ("Overlapping at a POI is an issue.", True),
    # co-presence said as "next to each other", allowed and forbidden
    ("With plenty of space at each POI, the robots may stand next to each other.", False),
    ("Never have the dogs working alongside each other at a POI.", True),
    # an intensifier of a denied rule carries nothing
    ("No restrictions whatsoever.", False),
])
def test_indifference_and_problem_polarities(text: str, exclusive: bool) -> None:
    assert _exclusive(text) is exclusive
    if not exclusive:
        assert not build_mission(WORK + text, CROSS_TEAM).mission.resources


@pytest.mark.parametrize("text", [
    # the rule said by a compound or as a capacity of one ("a resource of capacity one")
    "Treat every POI as a unit-capacity resource.",
    "Each point of interest is a single-server station, please respect that.",
    # harm that co-presence would do is the rule, said as its reason ("if ... together, they'd ...")
    "If both dogs stood at a point together they would bump into each other.",
    "The robots would get in each other's way if they shared a POI.",
    "The area around each POI is only wide enough for one robot.",
    # the rule agreed with or kept after it is said, and said after an attribution
    "Only one robot per POI at a time, that's fine by me, please stick to that rule.",
    "I heard the robots must not share a point, please keep to that.",
    # a spot said as where the robots are is a place
    "They must never be at the same spot at once.",
    # a reason in parentheses after the rule
    "One robot per POI at a time (cramped quarters).",
])
def test_the_rule_said_by_capacity_harm_or_agreement(text: str) -> None:
    assert _exclusive(text)


@pytest.mark.parametrize("text", [
    # the rule lifted, or said of another run
    "Yesterday's single-robot rule no longer applies.",
    "The one-robot-per-POI restriction was dropped for this run.",
    "There is no rule about sharing this time.",
    "Skip the single-server constraint, i.e. let the dogs share a point.",
    # leave to share with a reason of speed or room ("the zones are large")
    "The robots may be at one POI simultaneously, it'll save time.",
    "Sharing a point is absolutely fine, the zones are large.",
    "Let the robots share a POI.",
    # harm denied of co-presence
    "The robots won't collide if they share a POI.",
])
def test_the_rule_lifted_or_leave_with_its_reason(text: str) -> None:
    assert not build_mission(WORK + text, CROSS_TEAM).mission.resources


@pytest.mark.parametrize("text", [
    # a reason at odds with the verdict is reported, not read
    "Sharing a point is fine, the zones are cramped.",
    "Only one robot per POI, it'll save time.",
    # "one of the POIs" is a quantifier over places, not one robot
    "Only one of the POIs is urgent.",
])
def test_a_reason_at_odds_or_a_quantifier_over_places_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + text, CROSS_TEAM)


@pytest.mark.parametrize("text", [
    # the reason in a sentence of its own after the rule, and the speaker's own place as the reason
    "Never two robots at one POI. The reason is that the points are narrow.",
    "Our workshop is cramped, so please just ever send one of the robots to a point at a time.",
    # insistence and "there's a rule that" lead into the rule
    "From a practical standpoint we must insist that no two robots are ever inside the same zone.",
    "There is a rule that the robots can't both be at the same spot at once.",
])
def test_the_rule_with_its_reason_or_lead_in(text: str) -> None:
    assert _exclusive(text)


def test_a_reason_sentence_at_odds_with_the_rule_is_refused() -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + "Never two robots at one POI. The reason is that the points are roomy.", CROSS_TEAM)


def test_co_presence_as_habit_is_a_reason_for_leave_only() -> None:
    assert not build_mission(WORK + "Sharing is allowed, in my lab they work side by side all the time.", CROSS_TEAM).mission.resources
    with pytest.raises(PartialReading):
        build_mission(WORK + "Never two robots at one POI, in my lab they work side by side all the time.", CROSS_TEAM)
