"""Robots and instruments named by what they carry or by their place in what was said, and a
robot sent to points of interest with nothing said to do there (the frame reader)."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import load_team
from tests.language.houses import TEAMS

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
V1, T1, V2, T2 = "visual_poi_1", "thermal_poi_1", "visual_poi_2", "thermal_poi_2"


def read(text: str) -> dict[str, list[str]]:
    """task id -> sorted dependencies; nothing unread."""
    return {t["id"]: sorted(t["dependencies"]) for t in build_mission(text, CROSS_TEAM).task_graph}


def refused(text: str) -> list[str]:
    with pytest.raises(PartialReading) as err:
        build_mission(text, CROSS_TEAM)
    return [u["text"] for u in err.value.unread]


# a robot sent to points of interest ------------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("Dispatch spot_rgb to POI 2.", {V2: []}),
    ("spot_ir -> POI 2, POI 1", {T1: [], T2: []}),
    ("Spot-RGB heads over to the ice bucket and Spot-IR to the cone.", {V2: [], T1: []}),
    ("Put Spot-IR on the nearer POI.", {T1: []}),
    ("Spot-IR to POI 1, then Spot-RGB to POI 1.", {T1: [], V1: [T1]}),
])
def test_a_robot_sent_to_a_point_of_interest_does_its_own_work_there(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Send spot_ir home.",  # home is no point of interest: a trip another robot could make
    "Spot-RGB should head back to base.",
])
def test_a_robot_sent_anywhere_else_is_still_refused(text: str) -> None:
    assert refused(text)


def test_a_robot_kept_away_from_a_point_is_no_work_there() -> None:
    assert read("Photograph both POIs, but don't send spot_rgb to POI 1.") == {V2: []}


# a robot by the sense it lacks, or kept out --------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("The robot that cannot see colour should check POI 2.", {T2: []}),
    ("Have the one without the infrared camera look at POI 1.", {V1: []}),
    ("The robot with no thermal sensor photographs both POIs.", {V1: [], V2: []}),
])
def test_a_robot_named_by_the_sense_it_lacks_is_the_other_one(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_robot_named_by_the_sense_it_lacks_cannot_do_that_sense() -> None:
    assert refused("The robot that can't see heat should scan POI 1 thermally.")


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan POI 1 and POI 2; the other robot isn't needed.", {T1: [], T2: []}),
    ("Photograph POI 2. Spot-IR won't be needed.", {V2: []}),
])
def test_a_robot_said_not_to_be_needed_does_no_work(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_robot_not_needed_whose_work_is_asked_for_is_refused() -> None:
    assert refused("Photograph POI 2. Spot-RGB isn't needed.")


# the work's noun left out, and what a reading is taken off ------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("Take a thermal image of POI 2 and one of POI 1.", {T2: [], T1: []}),
    ("A photo at the cone, then one at the bucket.", {V1: [], V2: [V1]}),
    ("Grab RGB stills off POI 2.", {V2: []}),
    ("Get temperature readings off both POIs.", {T1: [], T2: []}),
])
def test_an_elided_noun_and_a_reading_taken_off_a_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Take the thermal scan of POI 2 off the list.",  # "off the list" takes work away: never read as work at POI 2
    "Photograph POI 1 and take POI 2 off.",
])
def test_off_that_is_not_a_reading_taken_at_a_place_is_refused(text: str) -> None:
    assert refused(text)


# places by where they are ---------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("IR Spot to far POI, RGB Spot to near POI.", {T2: [], V1: []}),
    ("Photograph the close one, then the distant one.", {V1: [], V2: [V1]}),
    ("Scan the POI that is nearer to where the robots start thermally.", {T1: []}),
    ("Photograph the point that's farther away from where the robots start.", {V2: []}),
    ("Thermally scan POI 1. Only that one place.", {T1: []}),
])
def test_a_place_said_by_how_far_it_is(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


# senses said after places, and "in addition" ----------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("POI 2 first, then POI 1, both sensors each time.", {T2: [], V2: [], T1: [T2, V2], V1: [T2, V2]}),
    ("POI 2 first, then POI 1, IR and RGB at each.", {T2: [], V2: [], T1: [T2, V2], V1: [T2, V2]}),
    ("Photograph POI 1. In addition, scan POI 2 thermally.", {V1: [], T2: []}),
    ("Photograph POI 1; additionally a heat scan of POI 2.", {V1: [], T2: []}),
])
def test_senses_after_the_places_and_additions(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_an_order_of_senses_at_each_place_is_not_a_sense_for_the_work() -> None:
    # refused or read with its order, never as both senses at each place with no order between them
    try:
        got = read("POI 1 first, then POI 2, thermal before visual at each.")
    except PartialReading:
        return
    assert T1 in got[V1] and T2 in got[V2]


# robots named by what they carry, addressed, or the only one needed -----------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("The unit carrying the infrared imager, send it to POI 1.", {T1: []}),
    ("The robot fitted with the colour camera should go to the ice bucket.", {V2: []}),
    ("Spot-RGB and Spot-IR, please check POI 2.", {V2: [], T2: []}),
    ("spot_ir and spot_rgb, take photos of POI 1.", {V1: []}),
    ("Just Spot-RGB is required: have it describe POI 1.", {V1: []}),
    ("Survey the cone and the bucket with everything we have.", {V1: [], T1: [], V2: [], T2: []}),
    ("Spot-RGB takes POI 2 and its teammate takes POI 1.", {V2: [], T1: []}),
])
def test_robots_by_what_they_carry_addressed_or_the_only_one_needed(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Only the thermal robot is needed: have it photograph POI 1.",  # that robot has no colour camera
    "The robot with the infrared camera, send it to POI 1 to take a photo.",
])
def test_a_robot_named_for_work_it_cannot_do_is_refused(text: str) -> None:
    assert refused(text)


# places called by a letter or a word the instruction gives -------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ('Let\'s call POI 2 "X" and POI 1 "Y". X: visual only. Y: thermal then visual.', {V2: [], T1: [], V1: [T1]}),
    ("We'll call poi_1 point K. Photograph point K, then heat-scan K.", {V1: [], T1: [V1]}),
    ("Let me refer to poi_2 as delta. Thermal scan of delta, please.", {T2: []}),
])
def test_a_place_called_by_a_name_the_instruction_gives(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Let's call poi_1 A. A thermal scan of POI 2, please.",  # the article "A" is no name: the name is never used
    "Call poi_7 B. Photograph B.",  # no such place
])
def test_a_letter_name_never_used_or_of_no_place_is_refused(text: str) -> None:
    assert refused(text)


# a place by its rank among the team's, the only one that matters, and a sentence of overlap in time ----------
@pytest.mark.parametrize(("text", "want"), [
    ("The first of the two POIs is the only one we care about. Photograph it.", {V1: []}),
    ("Re: the trial, heat-scan the second of our two points.", {T2: []}),
    ("Photograph POI 2 and heat-scan POI 1. Both may work simultaneously.", {V2: [], T1: []}),
])
def test_a_place_by_its_rank_the_only_one_that_matters_and_overlap_in_time(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Photograph the third of the two POIs.",  # no third
    "Photograph both POIs. POI 1 is the only one we care about.",  # takes back work said: which?
    "Photograph POI 1, then heat-scan POI 2. The robots can work at the same time.",  # an order was said
    "Photograph POI 1 and heat-scan POI 2. They can work simultaneously. Only one robot per POI at a time.",
])
def test_a_rank_of_no_place_an_only_after_work_or_overlap_against_an_order_is_refused(text: str) -> None:
    assert refused(text)


# what is asked about a place, where the places are drawn, and radio sign-offs --------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("Have the vision model answer a visual question regarding POI 2.", {V2: []}),
    ("Heat-scan the two points shown on the site plan.", {T1: [], T2: []}),
    ("Photograph POI 1 and heat-scan POI 2, do you copy.", {V1: [], T2: []}),
])
def test_a_question_about_a_place_places_on_a_map_and_radio_words(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_place_drawn_on_a_map_is_no_work_without_a_verb() -> None:
    assert refused("The POIs marked on the map.")


# what the speaker says the team is ------------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("We've got two robots, one with an RGB camera and one with an infrared camera. Photograph POI 1.", {V1: []}),
    ("There are two robots: one has a regular camera, the other has a heat camera. Heat-scan POI 2.", {T2: []}),
    ("By the end of the day we want a photo of POI 2.", {V2: []}),
])
def test_a_statement_of_the_team_that_agrees_with_it_is_read(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "We have three robots. Photograph POI 1.",  # the team has two
    "I have two robots, one with a thermal camera and one with an infrared camera. Photograph POI 1.",  # both thermal
])
def test_a_statement_of_the_team_that_disagrees_with_it_is_refused(text: str) -> None:
    assert refused(text)


# a sentence that completes the ordered work of the sentence before ------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("The bucket first, the cone second. Both sensors at each.", {T2: [], V2: [], T1: [T2, V2], V1: [T2, V2]}),
    ("POI 2 first, then POI 1. Heat scans.", {T2: [], T1: [T2]}),
    ("All the visual work first, then all the thermal. Both POIs.", {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}),
    ("RGB cam only. POI 2 only.", {V2: []}),
])
def test_a_sentence_of_senses_or_places_completes_the_ordered_work_before(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "POI 2 first, then POI 1. Photograph POI 2.",  # new work of its own, not the senses of the places before
    "Visual first, then thermal. Both POIs, with a heat scan of POI 1 too.",
    "Visual first, then thermal. Both POIs.",  # at each place in turn, or all of one sense first? not said
])
def test_a_sentence_with_work_of_its_own_does_not_complete_the_one_before(text: str) -> None:
    assert refused(text)
