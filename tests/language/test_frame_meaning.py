"""The frame reader by meaning: what a clause says, wherever it stands and however it is worded,
and the guards that report a clause rather than read it wrong in silence."""

from __future__ import annotations

import itertools

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import load_team
from tests.language.houses import TEAMS

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
LEAP_TEAM = load_team(TEAMS / "leapfrog.yaml")
V1, T1, V2, T2 = "visual_poi_1", "thermal_poi_1", "visual_poi_2", "thermal_poi_2"


def read(text: str, team=CROSS_TEAM) -> dict[str, list[str]]:  # type: ignore[no-untyped-def]
    """task id -> sorted dependencies; nothing unread."""
    return {t["id"]: sorted(t["dependencies"]) for t in build_mission(text, team).task_graph}


def refused(text: str, team=CROSS_TEAM) -> list[str]:  # type: ignore[no-untyped-def]
    """The spans a refusal names (the test fails if the reading is accepted)."""
    with pytest.raises(PartialReading) as err:
        build_mission(text, team)
    return [u["text"] for u in err.value.unread]


@pytest.mark.parametrize("text", [
    "Take visual and thermal readings at both POIs, except that POI 2 needs no photo. Do all thermal work before any visual work.",
    "Inspect both POIs in both ways except for a photo of poi_2. Any thermal task comes before any visual task.",
])
def test_an_exception_stays_out_when_a_later_sentence_says_any_work_of_its_sense(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T1, T2]}


@pytest.mark.parametrize("text", [
    "Photograph POI 1 and POI 2, and once that is all finished, thermally inspect the two of them.",
    "Do a visual check of both POIs; when all of it is done, do a thermal check of both.",
])
def test_a_clause_of_only_that_is_done_makes_what_follows_the_later_step(text: str) -> None:
    assert read(text) == {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}


def test_once_all_of_that_is_done_orders_the_whole_step_not_place_by_place() -> None:
    text = "Thermally inspect each POI. Then, once all of that is complete, photograph them."
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}
    # without "all", "each ... them" still goes place by place
    assert read("Thermally inspect each POI, then photograph it.") == {T1: [], T2: [], V1: [T1], V2: [T2]}


@pytest.mark.parametrize("text", [
    "Both points of interest need a thermal and a visual characterization for the final report.",
    "Photos and thermal images of poi_1 and poi_2 are wanted for our report.",
])
def test_a_report_the_work_is_for_is_not_a_report_to_write(text: str) -> None:
    assert read(text) == {V1: [], T1: [], V2: [], T2: []}


@pytest.mark.parametrize("text", [
    "Thermally inspect POI 1 and POI 2. Skip the photo of POI 2, but do it for POI 1.",
    "Thermally inspect POI 1 and POI 2. No photo of POI 2, but take one at POI 1.",
    "Thermally inspect both POIs. Don't photograph the second one; do that at the first one though.",
])
def test_a_pro_verb_after_a_negation_repeats_the_negated_action_at_its_own_places(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: []}


def test_places_said_after_the_work_with_nothing_to_do_there_are_reported() -> None:
    # an apposition names no new place and is read
    assert read("Photograph the POIs, both of them.") == {V1: [], V2: []}
    assert refused("Photograph POI 1 visually. Skip POI 1 thermally, but POI 2 by all means.")


@pytest.mark.parametrize(("text", "want"), [
    ("spot_ir: thermally inspect poi_2 and then poi_1. spot_rgb: photograph poi_1 and then poi_2.",
     {T2: [], T1: [T2], V1: [], V2: [V1]}),
    ("Photograph POI 2 and then POI 1. Thermally inspect POI 1.", {V2: [], V1: [V2], T1: []}),
])
def test_an_elided_then_orders_the_places_of_its_own_action_only(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Take a thermal image of each POI and a photo of POI 2; the photo waits until both thermal images are done.",
    "Thermally inspect each POI, and photograph POI 2 after all the thermal inspections.",
])
def test_both_or_all_of_a_sense_is_every_task_of_it_not_place_by_place(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V2: [T1, T2]}


def test_an_enumerated_first_step_on_both_orders_a_later_each_as_a_whole() -> None:
    assert read("First, thermal images of both POIs; second, a photo of each.") == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}
    # without an enumeration, "followed by ... of each" goes place by place
    assert read("Thermally inspect both POIs, followed by a photo of each.") == {T1: [], T2: [], V1: [T1], V2: [T2]}


def alternating_first(text: str) -> str:
    """The robot of the first leg of a strictly alternating advance."""
    graph = build_mission(text, LEAP_TEAM).task_graph
    for prev, nxt in itertools.pairwise(graph):
        assert nxt["dependencies"] == [prev["id"]]
    return str(graph[0]["id"]).removeprefix("advance_").rsplit("_", 1)[0]


@pytest.mark.parametrize(("text", "first"), [
    ("Alternate in 3 m segments down the lane, the robot in the right lane first.", "spot_b"),
    ("The left-lane Spot leads; leapfrog 12 m in 4 m hops.", "spot_a"),
    ("Leapfrog 12 m in 6 m bounds, starting with the right-lane one.", "spot_b"),
])
def test_a_robot_is_named_by_what_only_its_profile_says(text: str, first: str) -> None:
    assert alternating_first(text) == first


@pytest.mark.parametrize(("text", "first"), [
    ("spot_a, then spot_b, and so on: leapfrog 12 m in 3 m steps.", "spot_a"),
    ("Leapfrog 6 m: spot_b hops forward 3 m, then spot_a, then spot_b, then spot_a.", "spot_b"),
    ("Advance 12 m, 6 m per hop; spot_a waits while spot_b makes the opening move.", "spot_b"),
    ("Bounding overwatch, 4 m per bound, 12 m; spot_b advances first.", "spot_b"),
])
def test_who_goes_first_said_as_a_list_a_hold_or_any_verb_with_first(text: str, first: str) -> None:
    assert alternating_first(text) == first


@pytest.mark.parametrize("text", [
    "Leapfrog 12 m. Each step is 3 m. Either robot may start.",
    "Advance 12 m; step length 3 m; take turns; it doesn't matter who starts.",
    "Advance the lane in 3 m hops, one moving while the other waits.",
    "Advance 12 m in 3 m segments; while one robot moves, the other one holds still.",
    "Leapfrog both Spots down their lanes in 3 m hops, alternating.",
])
def test_segments_alternation_and_no_preference_said_other_ways(text: str) -> None:
    graph = build_mission(text, LEAP_TEAM).task_graph
    assert len(graph) == 8
    for prev, nxt in itertools.pairwise(graph):
        assert nxt["dependencies"] == [prev["id"]]


@pytest.mark.parametrize("text", [
    "Inspect both POIs visually and thermally, POI 2 before POI 1.",
    "Handle poi_2 before poi_1, photos and thermal images at each.",
    "Thermally and visually inspect both POIs. Start with POI 2 and finish it before moving on to POI 1.",
    "Photograph and thermally inspect the two POIs, with POI 1 done last.",
])
def test_an_order_said_of_whole_places_orders_all_the_work_there(text: str) -> None:
    graph = read(text)
    assert set(graph) == {V1, T1, V2, T2}
    assert set(graph[V1]) >= {V2, T2} and set(graph[T1]) >= {V2, T2}
    assert not set(graph[V2]) & {V1, T1} and not set(graph[T2]) & {V1, T1}


def test_a_postposed_ordinal_makes_its_frame_the_later_step() -> None:
    assert read("Photo first, thermal second, at each POI.") == {V1: [], T1: [V1], V2: [], T2: [V2]}


def test_an_elided_verb_phrase_after_a_plural_is_the_action_said_last_on_the_whole_set() -> None:
    text = "Both POIs must be inspected thermally. Once they have been, photograph each of them."
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


@pytest.mark.parametrize(("text", "want"), [
    ("Have spot_rgb photograph poi_1, then let the other robot inspect it thermally.", {V1: [], T1: [V1]}),
    ("spot_rgb takes pictures of both POIs. The other robot should check them thermally.", {V1: [], V2: [], T1: [], T2: []}),
])
def test_the_other_robot_is_the_one_not_named_last(text: str, want: dict[str, list[str]]) -> None:
    graph = build_mission(text, CROSS_TEAM).task_graph
    assert {t["id"]: sorted(t["dependencies"]) for t in graph} == want
    assert all(("thermal" in t["id"]) == (t["capabilities"] == ["thermal_qa"]) for t in graph)
    # no robot named before: the other than the one robot that can do the work said last
    assert read("Photograph poi_1. Then have the other robot inspect it thermally.") == {V1: [], T1: [V1]}
    with pytest.raises(PartialReading):
        build_mission("Go to poi_1. Then have the other robot inspect it thermally.", CROSS_TEAM)  # any robot can go


@pytest.mark.parametrize(("text", "want"), [
    ("Thermally inspect poi_2, and photograph it once spot_ir has finished there.", {T2: [], V2: [T2]}),
    ("spot_ir inspects both POIs thermally and spot_rgb photographs POI 1, spot_rgb waiting until spot_ir is fully done.",
     {T1: [], T2: [], V1: [T1, T2]}),
])
def test_a_robot_said_in_an_ordering_stands_for_its_own_work(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Inspect both POIs thermally and visually; poi_2 is out of scope for the photos.",
    "Inspect both POIs thermally and visually. The photo of POI 2 can be skipped.",
])
def test_out_of_scope_and_can_be_skipped_are_negations(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: []}


def resources(text: str) -> dict[str, int]:
    return dict(build_mission(text, CROSS_TEAM).mission.resources)


@pytest.mark.parametrize("text", [
    "Inspect both POIs thermally and visually, with mutual exclusion at every POI.",
    "Inspect both POIs thermally and visually. At a POI, a robot must wait until the other robot has left.",
])
def test_restrictions_said_as_exclusion_or_waiting_for_the_other_to_leave(text: str) -> None:
    assert resources(text) == {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize("text", [
    "Inspect both POIs thermally and visually; no need to keep the robots apart.",
    "Inspect both POIs thermally and visually, without any limit on robots sharing a POI.",
    "Thermal inspection of both POIs first (simultaneously is fine), then photos of both.",
])
def test_permissions_said_other_ways_add_no_resource(text: str) -> None:
    assert resources(text) == {}


@pytest.mark.parametrize(("text", "want"), [
    ("plz photograph POI 1.", {V1: []}),
    ("A photo of poi_1 is the only task needed.", {V1: []}),
    ("Inspect POI 2 in every modality available.", {V2: [], T2: []}),
    ("Run all possible inspections at POI 1 and none at POI 2.", {V1: [], T1: []}),
    ("Each robot inspects POI 2 with its own camera.", {V2: [], T2: []}),
    ("spot_ir: inspect poi_2. spot_rgb: same POI, visually.", {T2: [], V2: []}),
    ("With the heat camera, thermally inspect POI 1.", {T1: []}),
    ("Inspect both POIs thermally. No sequencing constraints.", {T1: [], T2: []}),
])
def test_words_of_a_known_meaning_class_said_another_way(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_bare_sense_with_an_order_is_never_taken_for_an_instrument() -> None:
    text = "Thermally inspect both POIs and photograph both POIs, thermal first."
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


def test_a_postposed_first_and_second_on_places_orders_them() -> None:
    assert read("Photograph POI 2 first and POI 1 second.") == {V2: [], V1: [V2]}


def test_work_of_a_sense_ordered_before_any_place_is_said_is_every_task_of_it() -> None:
    text = "The photos have to wait until the thermal scans are done. Inspect both POIs thermally and visually."
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


@pytest.mark.parametrize("text", [
    "spot_ir should scan both POIs thermally; spot_rgb only at POI 1.",
    "spot_ir scans both POIs thermally and spot_rgb POI 1.",
])
def test_a_gapped_verb_gives_the_robot_the_work_said_before_in_its_own_sense(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: []}


@pytest.mark.parametrize(("text", "want"), [
    ("Thermally inspect POI 1 and POI 2 one after the other.", {T1: [], T2: [T1]}),
    ("Photograph both POIs one by one, POI 2 first.", {V2: [], V1: [V2]}),
])
def test_one_after_the_other_said_of_places_orders_them_in_turn(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_singular_it_for_one_place_does_not_pair_the_other_places_place_by_place() -> None:
    assert read("Photograph POI 1. Then thermally scan it and POI 2.") == {V1: [], T1: [V1], T2: [V1]}


@pytest.mark.parametrize(("text", "want"), [
    ("At POI 1, photograph first, then scan thermally. At POI 2, just a thermal scan.", {V1: [], T1: [V1], T2: []}),
    ("Photograph POI 1, then scan it thermally. Scan POI 2 thermally. Then photograph POI 2.",
     {V1: [], T1: [V1], T2: [], V2: [T1, T2]}),
])
def test_a_sentence_about_new_places_without_an_ordering_word_runs_beside_the_steps_before(
        text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_an_exception_after_then_takes_out_of_its_own_step_only() -> None:
    assert read("Photograph both POIs, then thermally scan POI 1 but not POI 2.") == {V1: [], V2: [], T1: [V1, V2]}
    assert read("Photograph both POIs, but not POI 1.") == {V2: []}


def test_everything_at_a_place_is_all_the_work_there() -> None:
    text = "Finish everything at POI 2 before starting on POI 1. Both need a photo and a thermal scan."
    assert read(text) == {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}


def test_places_for_the_sentence_that_no_work_takes_are_reported() -> None:
    assert "Both POIs" in refused("Both POIs, thermal only at POI 2.")
    # a place said first orders the work at the places said before it, which the senses take
    assert read("Both POIs, thermal only, POI 2 first.") == {T2: [], T1: [T2]}


def test_keep_each_place_to_one_robot_restricts() -> None:
    assert resources("Photograph both POIs, and keep every POI to a single robot.") == {"poi_1": 1, "poi_2": 1}


def test_one_pass_a_place_gets_counts_work_not_robots() -> None:
    assert read("Every site gets one visual scan.") == {V1: [], V2: []}
    assert resources("Every site gets one visual scan.") == {}
    assert resources("Photograph both POIs; each POI gets one robot at a time.") == {"poi_1": 1, "poi_2": 1}


def test_both_before_one_sense_alone_means_both_places() -> None:
    text = "Scan POI 2 thermally. Then check both visually."
    assert read(text) == {T2: [], V1: [T2], V2: [T2]}


def test_after_every_scan_of_a_sense_waits_for_all_of_them_not_only_those_of_the_sentence() -> None:
    text = "Thermally scan both POIs. At POI 2, take a photo, but only once every thermal scan is done."
    assert read(text) == {T1: [], T2: [], V2: [T1, T2]}


def test_an_arrow_before_places_sends_the_work_there() -> None:
    assert read("IR camera -> POI 1, photos -> POI 1 and POI 2") == {T1: [], V1: [], V2: []}


def test_both_before_a_verb_is_the_robots_not_the_places() -> None:
    assert read("Have spot_ir and spot_rgb both inspect POI 1.") == {T1: [], V1: []}


@pytest.mark.parametrize(("text", "graph"), [
    ("Have the heat robot and the camera robot both look at poi_1.", {V1: [], T1: []}),
    ("Check POI 2 with the infrared and with the cam.", {V2: [], T2: []}),
    ("Take an infrared image and a camera image of POI 2.", {V2: [], T2: []}),
    # a sense said outright qualifies the camera: the camera is the thermal one
    ("Thermally inspect POI 1 with the camera.", {T1: []}),
    # a robot's own camera is that robot's sense
    ("Inspect POI 1 with each robot's camera.", {V1: [], T1: []}),
])
def test_a_bare_camera_is_the_visual_sense_unless_its_frame_says_another(text: str, graph: dict[str, list[str]]) -> None:
    assert read(text) == graph


@pytest.mark.parametrize(("text", "span"), [
    ("Scan POI 1 thermally and with the sensor.", "with the sensor"),
    ("Take an IR reading and a scanner check at POI 2.", "a scanner check at POI 2"),
])
def test_an_instrument_of_no_sense_beside_a_sense_is_reported_not_merged(text: str, span: str) -> None:
    assert span in refused(text)


def test_once_it_is_done_at_a_place_waits_for_the_work_there_only() -> None:
    text = "Photograph POI 1 and POI 2. When that is finished at POI 1, inspect POI 1 thermally."
    assert read(text) == {V1: [], T1: [V1], V2: []}


@pytest.mark.parametrize("text", [
    "Do POI 2, then POI 1, thermally and visually.",
    "Handle poi_2 and then poi_1, both with IR and RGB.",
])
def test_a_then_between_places_orders_all_the_work_there(text: str) -> None:
    assert read(text) == {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}


def test_cameras_in_the_plural_are_every_robots_not_the_visual_sense() -> None:
    # "the cams" may be the thermal camera too: no sense of their own, so the work is refused
    assert refused("Inspect both POIs with the cams.") == ["point of interest 1, point of interest 2"]
    assert read("Check POI 1 with both cams.") == {V1: [], T1: []}
