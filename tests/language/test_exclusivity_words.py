"""The one-robot-per-place rule in engineers', operators' and plain words: a lock or mutex per
place, serialised access, deconfliction, concurrency; a capacity said as a number; other nouns for
the robots; a place too small for two or big enough for both; and leave to share said of
co-presence alone or after a conjunction. Each with its negated and its permission form."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import load_team
from tests.language.houses import TEAMS, four_task_resources

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
WORK = "Inspect POI 1 and POI 2 thermally and visually. "


def _resources(text: str) -> dict[str, int]:
    return four_task_resources(WORK + text, CROSS_TEAM)


EXCLUSIVE = {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize(("text", "exclusive"), [
    # the rule as engineers say it, and the same words negated
    ("A mutex on every point of interest.", True),
    ("Put a lock on each POI.", True),
    ("Serialise the visits to each POI.", True),
    ("No concurrency at the points of interest.", True),
    ("Deconflict the robots at each POI.", True),
    ("No mutex needed.", False),
    ("Locking is not required.", False),
    ("No deconfliction.", False),
    ("Concurrency at a POI is fine.", False),
])
def test_the_rule_in_engineers_words(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


@pytest.mark.parametrize(("text", "exclusive"), [
    # a capacity of one said as a number, the robots by other nouns
    ("Max occupancy 1 per POI.", True),
    ("POI capacity is one robot.", True),
    ("Each point: cap of one unit.", True),
    ("One platform per site at a time.", True),
    ("Occupancy: max. 1 robot per POI.", True),  # the abbreviation's point ends no sentence
    ("No occupancy cap.", False),
])
def test_a_capacity_said_as_a_number(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


@pytest.mark.parametrize(("text", "exclusive"), [
    # a place too small for two, or big enough, as the reason or as the rule itself
    ("It's kind of cramped in there, one robot per POI.", True),
    ("The work area around each POI is tiny and can't fit two.", True),
    ("That's a spacious hall, they can be at a POI together.", False),
    ("Both units may occupy the same POI, as there's no risk of collisions.", False),
    # the number before a singular noun and the place without its article
    ("Two robot in same POI in same time is not allowed.", True),
    ("The POI can host two robot in same time, no problem.", False),
    ("They must not occupy the same POI simultaneously.", True),
])
def test_room_and_plain_grammar(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


@pytest.mark.parametrize(("text", "exclusive"), [
    # leave said of co-presence alone, and leave or the rule after a conjunction or a comma
    ("Being together is fine.", False),
    ("Any order is fine and the robots may share a POI.", False),
    ("Any order, but the robots must never share a POI.", True),
    ("The robots may work at the same time, even at the same POI.", False),
])
def test_leave_said_alone_or_after_a_conjunction(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


def test_a_clause_after_the_work_is_not_read_as_the_rule_with_its_places() -> None:
    p = build_mission("Thermally inspect POI 1 and POI 2 with no two robots sharing a POI at once.", CROSS_TEAM)
    assert len(p.mission.tasks) == 2 and dict(p.mission.resources) == EXCLUSIVE


@pytest.mark.parametrize("text", [
    "Occupancy max 2 per POI.",  # a capacity other than one is not this rule
    "Together is not fine.",  # forbidden co-presence with no place or robot said: unclear
    "It's a big room, but only one robot per POI.",  # the reason contradicts the rule
    "Both POIs lock.",  # a lock said of nothing the robots do
])
def test_what_the_frame_cannot_settle_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + text, CROSS_TEAM)


@pytest.mark.parametrize(("text", "exclusive"), [
    # the frame's own noun as the label of the rule or the leave after its colon
    ("Capacity: one robot per POI.", True),
    ("POI sharing: not allowed.", True),
    ("Co-location: fine.", False),
    # the condition and the wait till the first has left, with "before going there"
    ("If one robot is already at a POI, the other has to wait until it has left before going there.", True),
    # a rule denied by its compound noun, in the speaker's hall
    ("There is no single-occupancy restriction in this hall, so the robots may work at the same POI concurrently.", False),
])
def test_a_labelled_rule_a_condition_and_a_denied_compound(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


@pytest.mark.parametrize(("text", "exclusive"), [
    # room for two as leave, denied as the rule; the capacity's label before its number
    ("The POIs are big enough for both robots.", False),
    ("There isn't room for two robots at a POI.", True),
    ("Occupancy limit: one robot.", True),
    ("One robot per POI, max.", True),
    ("Never have more than a single robot at any POI.", True),
    # apart said of the places is the rule, and not needed is leave
    ("The robots must keep out of each other's way at the POIs.", True),
    ("No need to keep the robots apart at the POIs.", False),
    # entering only once the other has left
    ("A robot may only enter a POI once the other has left it.", True),
])
def test_room_for_two_a_labelled_capacity_and_apart_at_a_place(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


@pytest.mark.parametrize("text", [
    "There's room for both at each POI, but one robot per POI.",  # room for two and the rule at once
    "Keep the robots out of each other's way.",  # apart with no place: by how much?
])
def test_room_and_the_rule_together_or_apart_alone_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + text, CROSS_TEAM)


@pytest.mark.parametrize(("text", "exclusive"), [
    ("Access to each POI must be serialized.", True),
    ("The POIs don't need to be locked.", False),
    ("No locks.", False),
    ("Occupancy per POI: 1.", True),
    ("Both robots fit at a POI.", False),
    ("There's no space for both at a POI.", True),
    ("They can both be at the same POI, there's space.", False),
])
def test_locks_capacities_and_room_said_other_ways(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


def test_a_mutex_said_inside_the_sentence_of_work() -> None:
    p = build_mission("Inspect both POIs thermally and visually with a mutex on each POI.", CROSS_TEAM)
    assert len(p.mission.tasks) == 4 and p.unparsed == () and dict(p.mission.resources) == EXCLUSIVE


@pytest.mark.parametrize(("text", "exclusive"), [
    # the speaker's requirement, acceptance and reluctance
    ("We require exclusive access at each POI.", True),
    ("We don't require exclusive access.", False),
    ("I'm fine with them sharing a POI.", False),
    ("We'd rather not have two robots at a POI at once.", True),
    # the robots understood in a number before a place, and one with a time
    ("Two at a POI is fine.", False),
    ("Two at a POI is too many.", True),
    ("One per POI at a time.", True),
])
def test_the_speakers_stance_and_the_robots_understood(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


def test_one_per_place_without_a_time_is_not_the_rule() -> None:
    # "one per POI" may count the work ("do one per POI"): only with a time is it one robot
    assert _resources("Do one per POI.") == {}


@pytest.mark.parametrize(("text", "exclusive"), [
    ("No need to worry about them being at the same POI.", False),
    ("The heat robot and the camera robot can be at the same point.", False),  # robots named by instrument
    ("The photo robot and the thermal robot must never be at one POI together.", True),
    ("Each POI: single robot.", True),  # a place label and one robot after its colon
    ("The POIs are not shareable.", True),  # the leave in the adjective, denied
    ("POIs are sharable.", False),
])
def test_care_put_aside_robots_by_instrument_and_a_place_label(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


def test_care_asked_for_is_not_leave() -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + "Worry about them being at the same POI.", CROSS_TEAM)
