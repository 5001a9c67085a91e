"""Words around the work that add none: a heading that names the job before its colon, a closer that
says the list is the whole job, whose procedure an order follows,
"the lot" for all the work, a Spot named sense first ("IR Spot"), and the verbs of a set and an
airfield ("roll the camera on", "taxi to")."""

from __future__ import annotations

import pytest

from fleet.language import build_mission
from tests.language.test_frame_meaning import CROSS_TEAM, T1, T2, V1, V2, read, refused


@pytest.mark.parametrize("text", [
    "Checks needed: a heat scan at POI 2 and photos of POI 1.",
    "Readings required: thermal at POI 2, visual at POI 1.",
    "Scope of the job: photograph POI 1 and heat-scan POI 2.",
    "Scope: a photo of POI 1 and a thermal scan of POI 2.",
])
def test_a_heading_that_names_the_job_before_its_colon_is_no_work_of_its_own(text: str) -> None:
    assert read(text) == {V1: [], T2: []}


def test_a_heading_with_nothing_after_its_colon_is_still_reported() -> None:
    assert refused("Checks needed:")


@pytest.mark.parametrize("text", [
    "Heat-scan POI 2. We don't need anything more.",
    "Heat-scan POI 2, I do not care about anything else.",
    "Heat-scan POI 2. No other checks are within scope.",
    "Heat-scan POI 2. No other work is part of this job.",
    "heat-scan poi 2 and thats all",
    "Heat-scan POI 2, that's really it.",
])
def test_a_closer_says_the_list_is_the_whole_job(text: str) -> None:
    assert read(text) == {T2: []}


def test_a_closer_about_other_work_at_a_place_is_not_passed_over() -> None:
    # ("no other checks ... at POI 1" says something of POI 1: not a closer)
    assert refused("Heat-scan POI 2. No other checks are within scope at POI 1 unless the cone fell.")


@pytest.mark.parametrize("text", [
    "Photograph POI 1, then heat-scan it, as per our safety protocol.",
    "Photograph POI 1, then heat-scan it, in line with the site's usual procedure.",
])
def test_whose_procedure_an_order_follows_adds_nothing_to_it(text: str) -> None:
    assert read(text) == {V1: [], T1: [V1]}


@pytest.mark.parametrize("text", [
    "Go on, do the lot: heat and picture at both POIs.",
    "Check the whole lot, thermal and visual at both POIs.",
])
def test_the_lot_is_all_the_work(text: str) -> None:
    assert read(text) == {V1: [], T1: [], V2: [], T2: []}


def test_a_spot_named_sense_first_is_that_robot() -> None:
    assert read("IR Spot, heat-scan POI 1. RGB Spot, stay at home.") == {T1: []}


@pytest.mark.parametrize("text", [
    "RGB Spot, taxi over to POI 2 and take a photo there.",
    "Roll the colour camera on POI 2.",
])
def test_a_verb_of_an_airfield_or_a_film_set(text: str) -> None:
    assert read(text) == {V2: []}


def test_a_beauty_shot_is_a_take_of_the_place() -> None:
    assert read("A colour beauty shot of POI 1, please.") == {V1: []}


@pytest.mark.parametrize("text", [
    "Check POI 1 by the eyes, please.",
    "We need eyes on POI 1.",
    "Inspect POI 1 by eye.",
])
def test_eyes_said_of_the_look_are_the_visual_work(text: str) -> None:
    assert read(text) == {V1: []}


@pytest.mark.parametrize("text", [
    "Check POI 1 with both robots' eyes.",
    "Check POI 1 by the eyes of both robots.",
])
def test_the_eyes_of_both_robots_are_every_sensor(text: str) -> None:
    assert read(text) == {V1: [], T1: []}


def test_a_word_passed_on_from_a_person_is_read_as_the_users_own() -> None:
    assert read("Heat-scan POI 2; and my coworker said that POI 1 needs a photo.") == {T2: [], V1: []}


def test_a_person_passed_on_inside_a_clause_stays_unread() -> None:
    assert refused("Heat-scan POI 2 while my coworker said nothing.")


@pytest.mark.parametrize(("text", "ok"), [
    ("Photograph both POIs. There are two POIs, and two robots.", True),
    ("Photograph both POIs. There are two POIs, and three robots.", False),
])
def test_robots_counted_after_the_places_of_a_statement_are_checked(text: str, ok: bool) -> None:
    if ok:
        assert read(text) == {V1: [], V2: []}
    else:
        assert refused(text) == ["and three robots"]


@pytest.mark.parametrize("text", [
    "We would be most grateful if the robots could photograph POI 1.",
    "I'd be obliged if you would photograph POI 1.",
])
def test_a_letters_courtesy_is_no_condition(text: str) -> None:
    assert read(text) == {V1: []}


def test_no_precedence_beyond_the_orders_said_adds_none() -> None:
    assert read("Photograph POI 1 before its heat scan. No order required beyond that.") == {V1: [], T1: [V1]}


@pytest.mark.parametrize("text", [
    "A check of POI 2, meaning both its heat and its looks.",
    "A check of POI 2, i.e. both heat and colour.",
])
def test_the_work_said_again_in_full_after_meaning(text: str) -> None:
    assert read(text) == {V2: [], T2: []}


def test_a_narrower_restatement_stays_unread() -> None:
    assert refused("Check POI 2, i.e. just a photo.")


def test_carry_that_out_does_the_work_said_before() -> None:
    assert read("Heat-scan POI 1. Can the team carry it out today?") == {T1: []}


def test_only_one_place_needs_anything_is_work_there() -> None:
    assert read("Just one of the POIs needs anything: POI 2, a photo.") == {V2: []}


def test_dont_go_messing_with_a_place_leaves_it_out() -> None:
    assert read("Heat-scan both POIs, but don't go messing around with POI 1.") == {T2: []}


def test_stations_are_the_places() -> None:
    assert read("Each station gets a photo, then a heat scan.") == {V1: [], V2: [], T1: [V1], T2: [V2]}


def test_a_place_left_open_before_a_rule_of_one_robot_at_a_time() -> None:
    reading = build_mission("Photograph both POIs. Whatever point it is, the robots must never be there together.", CROSS_TEAM)
    assert {t["id"] for t in reading.task_graph} == {V1, V2}
    assert dict(reading.mission.resources) == {"poi_1": 1, "poi_2": 1}
    assert refused("Photograph POI 1; whichever POI it is, photograph it.")


@pytest.mark.parametrize(("text", "want"), [
    ("All of POI 2, with both cameras.", {V2: [], T2: []}),
    ("All of POI 1 by heat, and POI 2 by colour.", {T1: [], V2: []}),
])
def test_all_of_a_place_is_the_work_there_its_senses_say(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_all_of_a_place_with_no_sense_is_asked() -> None:
    assert refused("All of POI 2.")
