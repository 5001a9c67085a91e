"""Words around the work that add none: a heading that names the job before its colon, a closer that
says the list is the whole job, whose procedure an order follows,
"the lot" for all the work, a Spot named sense first ("IR Spot"), and the verbs of a set and an
airfield ("roll the camera on", "taxi to")."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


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
