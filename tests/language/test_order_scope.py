"""The scope of what a clause says: an order said inside a sentence, after a "but", or at one place
holds there only; and words of the same meaning class read alike (robot nouns, inspection nouns,
instruments, capacity nouns, permissions, lanes said to move at the same time)."""

from __future__ import annotations

import pytest

from fleet.language import build_mission
from tests.language.test_frame_meaning import LEAP_TEAM, T1, T2, V1, V2, read, refused, resources


@pytest.mark.parametrize("text", [
    "Scan POI 1 thermally, but POI 2 needs a photo and then a thermal scan.",
    "POI 1 only needs the heat camera, whereas POI 2 needs an RGB picture and then an IR image.",
])
def test_a_then_after_but_orders_its_own_clause(text: str) -> None:
    assert read(text) == {T1: [], V2: [], T2: [V2]}


def test_a_then_inside_a_sentence_leaves_earlier_sentences_unordered() -> None:
    assert read("Thermally inspect both POIs. Photograph POI 1, then photograph POI 2.") == {T1: [], T2: [], V1: [], V2: [V1]}


def test_a_then_at_the_start_of_a_sentence_still_follows_the_sentence_before() -> None:
    assert read("Thermally inspect both POIs. Then photograph both.") == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


def test_a_place_left_out_of_an_order_is_the_place_of_its_partner() -> None:
    # not the thermal work asked for at POI 1 in the sentence before
    assert read("Thermally scan POI 1. POI 2 needs a photo and then a thermal scan.") == {T1: [], V2: [], T2: [V2]}
    assert read("Thermally and visually inspect both POIs. At POI 2 take the photo before the thermal one.") == {
        V1: [], T1: [], V2: [], T2: [V2]}


@pytest.mark.parametrize("text", [
    "Thermally and visually inspect both POIs. At POI 2 do the thermal scan first.",
    "Photograph and heat-scan both POIs; at poi_2, the IR scan goes first.",
])
def test_first_at_one_place_is_first_there_only(text: str) -> None:
    assert read(text) == {V1: [], T1: [], T2: [], V2: [T2]}


def test_first_at_each_place_is_still_distributive() -> None:
    assert read("At each POI, do the thermal scan first and the photo afterwards.") == {T1: [], V1: [T1], T2: [], V2: [T2]}


@pytest.mark.parametrize("text", [
    "Thermally inspect both POIs, and never have both bots at the same POI.",
    "Thermally inspect both POIs; the two rovers may never share a POI.",
    "Thermally inspect both POIs. Occupancy of each POI is restricted to one robot.",
    "Thermally inspect both POIs; the capacity of a POI is a single robot.",
    "Thermal scans of both POIs; no location sharing.",
    "Thermally inspect both POIs, and the two must never be at a POI together.",
])
def test_capacity_said_by_other_nouns(text: str) -> None:
    assert resources(text) == {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize("text", [
    "Thermally and visually inspect both POIs. Concurrent checks at the same POI are fine.",
    "Thermally and visually inspect both POIs, and don't worry about the robots meeting at a POI.",
    "Thermally and visually inspect both POIs; the spots don't need to wait for each other.",
])
def test_permission_said_by_other_words(text: str) -> None:
    assert resources(text) == {}
    assert read(text) == {V1: [], T1: [], V2: [], T2: []}


@pytest.mark.parametrize("text", [
    "Give me a thermal readout of both POIs.",
    "POI 1 and POI 2 get the infrared treatment.",
    "Collection of infrared data at both POIs.",
    "Run the FLIR kit over both POIs.",
    "Lab note, trial 2: thermal scan of both POIs.",
    "Goal — a thermal scan of both POIs.",
    "Thermally scan poi_2 and poi_1 (either order).",
    "Get the IR-equipped robot to scan both POIs.",
])
def test_words_of_a_known_class(text: str) -> None:
    assert read(text) == {T1: [], T2: []}


def test_both_modes_is_every_sense() -> None:
    assert read("Inspect both POIs in both modes.") == {V1: [], T1: [], V2: [], T2: []}


@pytest.mark.parametrize("text", [
    "Both robots advance 12 m in 4 m segments; they may move simultaneously.",
    "Advance both Spots 12 m in 4 m legs, going at the same time, no need to alternate.",
])
def test_lanes_said_to_move_together_do_not_alternate(text: str) -> None:
    graph = build_mission(text, LEAP_TEAM).task_graph
    assert len(graph) == 6
    # each robot's legs in a chain of its own: the first leg of each waits for nothing
    assert sum(1 for t in graph if not t["dependencies"]) == 2


def test_never_at_the_same_time_still_alternates() -> None:
    graph = build_mission("Both robots advance 12 m in 4 m segments; they never move at the same time.", LEAP_TEAM).task_graph
    assert sum(1 for t in graph if not t["dependencies"]) == 1



@pytest.mark.parametrize("verb", ["touching", "entering", "heading to"])
def test_starting_on_a_place_said_by_other_verbs(verb: str) -> None:
    text = f"Thermally and visually inspect POI 2 before {verb} POI 1, which needs both sensors too."
    assert read(text) == {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}


def test_work_needed_at_a_place_with_nothing_read_there_is_refused() -> None:
    assert "which needs both too" in refused("Thermally and visually inspect POI 2 before heading to POI 1, which needs both too.")


def test_a_manner_said_as_a_compound() -> None:
    graph = build_mission("Advance both robots down the lane leapfrog-style, 4 m per segment, spot_a first.", LEAP_TEAM).task_graph
    assert sum(1 for t in graph if not t["dependencies"]) == 1


@pytest.mark.parametrize("text", [
    "Thermal and visual work at both POIs; POI 2 first.",
    "Both POIs, both cameras; the farther POI first.",
    "Characterize both POIs visually and thermally, POI 2 first in its entirety.",
])
def test_a_place_first_comes_before_the_rest_not_before_itself(text: str) -> None:
    assert read(text) == {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}


def test_waypoints_are_places() -> None:
    assert read("Thermally scan the waypoints poi_1 and poi_2.") == {T1: [], T2: []}


@pytest.mark.parametrize("text", [
    "Advance both robots 12 m, one 4 m leg at a time.",
    "Bounding overwatch, 4 m bounds: spot_a bounds first while spot_b covers.",
    "Trial 4: leapfrog down the 12 m lane in 4 m segments, spot_a first.",
])
def test_alternation_said_other_ways(text: str) -> None:
    graph = build_mission(text, LEAP_TEAM).task_graph
    assert len(graph) == 6
    assert sum(1 for t in graph if not t["dependencies"]) == 1


def test_a_heading_before_the_job_says_nothing() -> None:
    assert read("Field log, attempt 2: thermal scan of both POIs.") == {T1: [], T2: []}


def test_a_place_left_out_after_its_partner_in_an_order_is_the_partners_place() -> None:
    text = "Scan POI 1 and POI 2 thermally and visually; at POI 1 thermal must come after visual."
    assert read(text) == {V1: [], T1: [V1], V2: [], T2: []}


@pytest.mark.parametrize(("text", "expected"), [
    ("Have the RGB robot describe what is at poi_1.", {V1: []}),
    ("Ask the thermal robot how hot POI 2 gets.", {T2: []}),
    ("Ask the VLM robot what it observes at POI 1 and POI 2.", {V1: [], V2: []}),
])
def test_a_question_as_the_work(text: str, expected: dict[str, list[str]]) -> None:
    assert read(text) == expected


def test_a_robot_said_first_is_its_own_work_first() -> None:
    assert read("Thermal and visual checks at both POIs; spot_ir goes first at each POI.") == {T1: [], V1: [T1], T2: [], V2: [T2]}
    # a robot whose work was not asked for does nothing first: refused, not added
    assert "spot_rgb first at each POI" in refused("Thermal at both POIs; spot_rgb first at each POI.")


def test_no_other_work_closes_the_list() -> None:
    assert read("Thermally inspect POI 1 before photographing POI 2. No further checks are required.") == {T1: [], V2: [T1]}
    # with a place after it, it is not the closing phrase: refused rather than read as work there
    assert refused("Thermally inspect POI 1. No further inspections are needed at POI 2.")


def test_last_at_one_place_is_last_there_only() -> None:
    assert read("Thermal and visual at both POIs. At POI 1, thermal comes last.") == {V1: [], T1: [V1], V2: [], T2: []}
    assert read("Thermal and visual at both POIs, thermal last.") == {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}


def test_places_alone_repeat_every_sense_of_the_sentence_before() -> None:
    assert read("First POI: thermal before visual. Second POI: both.") == {T1: [], V1: [T1], V2: [], T2: []}
    assert read("Photograph POI 1 and thermally scan it. POI 2 too.") == {V1: [], T1: [], V2: [], T2: []}


def test_any_order_is_a_filler_only_in_its_own_parenthesis() -> None:
    assert refused("First POI: thermal before visual. Second POI: both, any order.")


def test_a_then_ends_at_a_comma_and_a_new_clause() -> None:
    assert read("Inspect POI 1 thermally and then visually, and inspect POI 2 thermally.") == {T1: [], V1: [T1], T2: []}
    # without the comma the object is shared: the photo is of POI 2
    assert read("Thermally inspect POI 1, then photograph and thermally inspect POI 2.") == {T1: [], V2: [T1], T2: [T1]}
