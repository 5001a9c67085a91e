"""The object of work said once and shared: places said after an ordered pair of senses, a place
said first across work spread over each place, and robots said as what is inspected."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused
from tests.language.test_order_relations import closed


@pytest.mark.parametrize(("text", "want"), [
    ("Heat then colour at every POI.", {T1: set(), V1: {T1}, T2: set(), V2: {T2}}),
    ("A thermal image then a photograph at each point of interest.", {T1: set(), V1: {T1}, T2: set(), V2: {T2}}),
    ("Run RGB then IR at each POI.", {V1: set(), T1: {V1}, V2: set(), T2: {V2}}),
    ("Thermally scan and then photograph POI 2.", {T2: set(), V2: {T2}}),
])
def test_places_after_an_ordered_pair_of_senses_are_the_places_of_both(text: str, want: dict[str, set[str]]) -> None:
    assert closed(read(text)) == want


def test_a_sense_before_a_comma_and_then_keeps_its_own_question_of_place() -> None:
    # ("Do a thermal scan, then photograph POI 2": which place the scan is for is not said)
    assert refused("Do a thermal scan, then photograph POI 2.")


@pytest.mark.parametrize(("text", "want"), [
    ("IR then RGB at each POI, POI 1 first.", {T1: set(), V1: {T1}, T2: {T1, V1}, V2: {T1, V1, T2}}),
    ("Photo and heat scan at each POI, POI 2 first.", {T2: set(), V2: set(), T1: {T2, V2}, V1: {T2, V2}}),
    ("Both sensors on each point of interest, with point 1 first.", {T1: set(), V1: set(), T2: {T1, V1}, V2: {T1, V1}}),
])
def test_a_place_said_first_orders_work_spread_over_each_place(text: str, want: dict[str, set[str]]) -> None:
    assert closed(read(text)) == want


def test_a_sense_first_at_each_place_stays_place_by_place() -> None:
    assert closed(read("Inspect every POI visually and thermally, the visual one first.")) == {V1: set(), T1: {V1}, V2: set(), T2: {V2}}


@pytest.mark.parametrize("text", [
    "Heat-scan both POIs. I'd also like to film the two robots.",
    "Photograph POI 1. Then photograph both dogs.",
    "Thermal check of POI 2, and take a video of Spot-RGB.",
    "Inspect the robots at POI 1.",
])
def test_a_robot_as_what_is_inspected_is_reported(text: str) -> None:
    assert refused(text)


def test_robots_that_do_the_work_are_no_object() -> None:
    assert read("Have both robots inspect POI 1.") == {V1: [], T1: []}
    assert read("Get the two robots to check POI 2 visually.") == {V2: []}


@pytest.mark.parametrize(("text", "want"), [
    ("RGB before IR at both points of interest.", {V1: set(), T1: {V1}, V2: set(), T2: {V2}}),
    ("IR ahead of RGB at POI 1 and POI 2.", {T1: set(), V1: {T1}, T2: set(), V2: {T2}}),
    ("On both POIs the thermal scan goes before the photo.", {T1: set(), V1: {T1}, T2: set(), V2: {T2}}),
])
def test_an_order_of_senses_said_at_several_places_holds_at_each(text: str, want: dict[str, set[str]]) -> None:
    assert closed(read(text)) == want


def test_an_order_after_the_work_of_everything_said_is_of_the_whole_set() -> None:
    text = "Both robots inspect both POIs, with the thermal robot starting only after the visual robot has finished everything."
    assert closed(read(text)) == {V1: set(), V2: set(), T1: {V1, V2}, T2: {V1, V2}}


@pytest.mark.parametrize(("text", "want"), [
    ("RGB POI 2 -> IR POI 2 -> RGB POI 1", {V2: set(), T2: {V2}, V1: {V2, T2}}),
    ("thermal poi_1 → visual poi_1", {T1: set(), V1: {T1}}),
])
def test_arrows_between_steps_of_work_order_them(text: str, want: dict[str, set[str]]) -> None:
    assert closed(read(text)) == want


def test_arrows_after_places_label_their_work() -> None:
    assert closed(read("POI 1 -> heat + photo\nPOI 2 -> photo")) == {T1: set(), V1: set(), V2: set()}


def test_everything_at_places_is_every_sense_there() -> None:
    assert read("Everything at POI 2, please.") == {V2: [], T2: []}
    assert refused("Everything at both POIs. Photograph POI 1 only.")


def test_them_after_a_causative_verb_is_the_robots() -> None:
    assert read("Walk both robots over to POI 2 and have them both do their inspections there.") == {V2: [], T2: []}


@pytest.mark.parametrize(("text", "want"), [
    ("A heat scan of POI 1, and on its completion a heat scan of POI 2.", {T1: set(), T2: {T1}}),
    ("Photograph POI 2; after their completion, photograph POI 1.", {V2: set(), V1: {V2}}),
])
def test_after_its_completion_orders_the_work_said_after_it(text: str, want: dict[str, set[str]]) -> None:
    assert closed(read(text)) == want


@pytest.mark.parametrize("text", [
    "Heat scans of both POIs in whatever order suits the planner.",
    "Only the colour camera this time, at POI 1 and POI 2.",
])
def test_words_of_the_occasion_and_of_a_free_order_add_nothing(text: str) -> None:
    assert read(text)


def test_a_wait_on_other_work_orders_it() -> None:
    assert closed(read("Photograph POI 1 and heat-scan POI 1; the photo waits on the heat scan.")) == {T1: set(), V1: {T1}}

