"""Mechanisms of the frame and leap-frog readers by meaning: places said by where they are or by a
name the instruction gives them, capacity rules said by their nouns, the framing of a request,
orders said of all the work at a place, robots referred back to, and where an advance ends."""

from __future__ import annotations

import itertools

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import load_team
from tests.language.houses import TEAMS

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
LEAP_TEAM = load_team(TEAMS / "leapfrog.yaml")
V1, T1, V2, T2 = "visual_poi_1", "thermal_poi_1", "visual_poi_2", "thermal_poi_2"


def read(text: str) -> dict[str, list[str]]:
    """task id -> sorted dependencies; nothing unread."""
    return {t["id"]: sorted(t["dependencies"]) for t in build_mission(text, CROSS_TEAM).task_graph}


def exclusive(text: str) -> bool:
    m = build_mission(text, CROSS_TEAM).mission
    return dict(m.resources) == {"poi_1": 1, "poi_2": 1} and all(t.uses == (t.location,) for t in m.tasks)


def refused(text: str, team=CROSS_TEAM) -> list[str]:  # type: ignore[no-untyped-def]
    with pytest.raises(PartialReading) as err:
        build_mission(text, team)
    return [u["text"] for u in err.value.unread]


# places said by where they are -------------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("Photograph the location at (20, -6).", {V2: []}),
    ("The POI at (12,4) gets a heat scan.", {T1: []}),
    ("Thermally scan poi_2 at (20, -6).", {T2: []}),
    ("Take a photo of the POI farthest from home.", {V2: []}),
    ("Scan the closer point of interest thermally.", {T1: []}),
    ("Thermal scans of both POIs, and a photo of whichever one is nearer to home.", {T1: [], T2: [], V1: []}),
])
def test_a_place_said_by_its_coordinates_or_its_distance(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Thermally scan poi_2 at (12, 4).",  # the coordinates are another place's
    "Photograph the point at (5, 5).",  # no place there
    "Photograph the POI nearest to poi_2.",  # one other POI: nothing to compare
])
def test_a_place_description_that_fits_no_one_place_is_refused(text: str) -> None:
    assert refused(text)


# names the instruction gives places ------------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("poi_1 is the water tank. Take a thermal image of the water tank.", {T1: []}),
    ("poi_2 (the red valve by the door) needs a photo; the valve also needs a thermal scan.", {V2: [], T2: []}),
    ("The old boiler is poi_1. Photograph the boiler, then scan it thermally.", {V1: [], T1: [V1]}),
    ("poi_1 = pump housing, poi_2 = pressure valve. Heat scan of the valve.", {T2: []}),
])
def test_a_name_given_to_a_place_names_it_later(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_name_no_place_was_given_is_refused() -> None:
    assert "pump" in " ".join(refused("poi_1 is the water tank. Photograph the pump."))


def test_the_first_of_those_is_by_rank_among_the_places_said() -> None:
    text = "We have poi_1 and poi_2: photograph the second of them and thermally scan the first of them."
    assert read(text) == {V2: [], T1: []}
    # a place said alone in between, in another sentence: which list is meant is not clear
    assert refused("We have poi_1 and poi_2. Photograph the second of them. Thermally scan the first of them.")


# capacity rules by their nouns -----------------------------------------------------------------------
@pytest.mark.parametrize(("text", "excl"), [
    ("Inspect both POIs visually and thermally; no concurrent occupancy of any POI.", True),
    ("Photos and heat scans of both POIs, with exclusive use of a POI by the robot working there.", True),
    ("Thermal and visual at both POIs. One-robot-per-site rule in force.", True),
    ("Thermal and visual at both POIs; please don't double up on a POI.", True),
    ("Thermal and visual at both POIs, one robot per POI at a time, or else they could collide.", True),
    ("Inspect both POIs visually and thermally. No capacity limits at the POIs.", False),
    ("Inspect both POIs visually and thermally; no exclusivity required.", False),
    ("Inspect both POIs visually and thermally; co-location of the robots is fine.", False),
])
def test_capacity_rules_said_by_their_nouns(text: str, excl: bool) -> None:
    assert read(text) == {V1: [], T1: [], V2: [], T2: []}
    assert exclusive(text) is excl
    if not excl:
        assert not build_mission(text, CROSS_TEAM).mission.resources


@pytest.mark.parametrize(("text", "want"), [
    ("Our goal is to photograph both POIs.", {V1: [], V2: []}),
    ("What we need from you: a heat scan of poi_2.", {T2: []}),
    ("A thermal check of poi_1 is what's needed.", {T1: []}),
    ("Objective: visual coverage of poi_2.", {V2: []}),
    ("Inspect poi_1 with whatever sensors the robots carry.", {V1: [], T1: []}),
    ("A multimodal inspection of poi_2, please.", {V2: [], T2: []}),
])
def test_the_framing_of_a_request_and_more_words_for_the_work(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


# orders of all the work at a place; robots referred back to ---------------------------------------
@pytest.mark.parametrize("text", [
    "Inspect both POIs thermally and visually; no robot starts at poi_1 until all the work at poi_2 is finished.",
    "Inspect both POIs thermally and visually, with everything at poi_2 done before anything starts at poi_1.",
    "Inspect both POIs thermally and visually, finishing poi_2 fully before starting poi_1.",
])
def test_an_order_said_of_all_the_work_at_a_place(text: str) -> None:
    assert read(text) == {T2: [], V2: [], T1: [T2, V2], V1: [T2, V2]}


def test_the_same_robot_and_the_other_one_are_robots_said_before() -> None:
    assert read("Photograph poi_1. Then the same robot should check poi_2.") == {V1: [], V2: [V1]}
    assert read("Send the IR robot to poi_1. The other one should look at that same place too.") == {T1: [], V1: []}
    assert read("spot_ir, scan poi_2. spot_rgb, you take poi_1.") == {T2: [], V1: []}


# where an advance ends -------------------------------------------------------------------------------
def legs(text: str) -> list[dict[str, object]]:
    return build_mission(text, LEAP_TEAM).task_graph


def chained(graph: list[dict[str, object]]) -> bool:
    return all(nxt["dependencies"] == [prev["id"]] for prev, nxt in itertools.pairwise(graph))


@pytest.mark.parametrize(("text", "n"), [
    ("Leapfrog 3 m at a time up to the 9 m mark, spot_a first.", 6),
    ("Alternate in 2 m bounds until you're 4 m down the lane; spot_b leads.", 4),
    ("Leapfrog to the a_4/b_4 line in 4 m bounds, spot_a first.", 6),
    ("Leapfrog half the lane in 3 m bounds, spot_b first.", 4),
    ("Cover the whole lane by quarters, taking turns, spot_a first.", 8),
])
def test_where_an_advance_ends_said_as_a_place_or_a_part_of_the_lane(text: str, n: int) -> None:
    graph = legs(text)
    assert len(graph) == n and chained(graph)
    metres = {t["id"]: t for t in graph}
    assert len(metres) == n


def test_independence_said_outright_leaves_each_robot_its_own_chain() -> None:
    graph = legs("Advance 6 m in 3 m segments, independently, without waiting for each other.")
    deps = {t["id"]: t["dependencies"] for t in graph}
    assert deps == {"advance_spot_a_1": [], "advance_spot_b_1": [], "advance_spot_a_2": ["advance_spot_a_1"],
                    "advance_spot_b_2": ["advance_spot_b_1"]}


def test_which_robots_advance() -> None:
    graph = legs("Only spot_a: advance 6 m in 2 m steps. spot_b stays put.")
    assert [t["id"] for t in graph] == ["advance_spot_a_1", "advance_spot_a_2", "advance_spot_a_3"] and chained(graph)


@pytest.mark.parametrize("text", [
    "Leapfrog 12 m in 3 m bounds, taking turns, with no alternation.",  # both said
    "Only spot_a: leapfrog 6 m in 3 m bounds, spot_b first.",  # the first robot does not advance
])
def test_an_advance_said_two_ways_is_refused(text: str) -> None:
    assert refused(text, LEAP_TEAM)


# orders said not to matter, robots as instruments, "the other robot" by the work -----------------
@pytest.mark.parametrize(("text", "want"), [
    ("spot_rgb should photograph both POIs in whatever order it prefers.", {V1: [], V2: []}),
    ("No ordering between the points, but at poi_1 the heat scan comes before the photo. Inspect both POIs both ways.",
     {T1: [], V1: [T1], T2: [], V2: []}),
    ("Photograph poi_2 only after the heat scan of poi_1 is done. Also a heat scan of poi_2 and a photo of poi_1.",
     {T1: [], V2: [T1], T2: [], V1: []}),
    ("Using only the RGB robot, take pictures of poi_1 and poi_2.", {V1: [], V2: []}),
    ("Have the robots check poi_2 with their sensors.", {V2: [], T2: []}),
    ("Scan poi_1 and ask the vision model what's there.", {V1: []}),
    ("Both POIs need attention: spot_ir takes care of them thermally, spot_rgb takes care of them visually.",
     {T1: [], T2: [], V1: [], V2: []}),
])
def test_more_ways_to_say_the_order_the_robot_and_the_work(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_robot_said_as_the_instrument_must_be_able_to_do_the_work() -> None:
    assert refused("Using only the infrared Spot, photograph poi_1.")


@pytest.mark.parametrize(("text", "excl"), [
    ("spot_rgb: photograph both POIs. spot_ir: heat scan of poi_2, but not while the other robot is there.", True),
    ("Both ways at both POIs; apart from that, no ordering and no occupancy limits.", False),
])
def test_a_rule_said_by_time_or_after_a_lead_in(text: str, excl: bool) -> None:
    m = build_mission(text, CROSS_TEAM).mission
    assert bool(m.resources) is excl


@pytest.mark.parametrize("text", [
    "poi_1 is the priority. Inspect both POIs thermally.",  # a judgement, not a name
    "poi_1 is the water tank. Photograph poi_2.",  # a name never used again
])
def test_a_place_name_that_may_mean_something_else_is_refused(text: str) -> None:
    assert refused(text)


def test_the_other_robot_as_the_subject_before_then() -> None:
    assert read("Heat scans of both POIs; the other robot should then do the same visually.") == {
        T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


def test_the_same_robot_is_refused_when_the_work_said_last_was_not_one_robots() -> None:
    assert read("Inspect poi_1 thermally. The same robot should then check poi_2.") == {T1: [], T2: [T1]}
    assert refused("Inspect poi_1 thermally and visually. The same robot should then check poi_2.")


def test_a_place_by_distance_from_a_place_said_without_to() -> None:
    assert read("Photograph the POI nearest home.") == {V1: []}
    assert read("Photograph the far POI.") == {V2: []}
    assert refused("Inspect poi_2 with whatever camera it has.")  # which camera is not said


@pytest.mark.parametrize(("text", "want"), [
    ("Use both cameras (infrared and colour) on poi_2.", {V2: [], T2: []}),
    ("The two inspections (a heat scan and a photo of poi_1).", {T1: [], V1: []}),
    ("Thermally inspect both POIs. Photograph poi_2 only once both inspections are done.", {T1: [], T2: [], V2: [T1, T2]}),
])
def test_a_parenthesis_of_senses_a_count_of_the_job_and_the_work_said_before(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_count_of_the_job_that_differs_from_the_reading_is_reported() -> None:
    assert refused("All three inspections (infrared and colour at poi_1).")


def test_a_clause_asking_for_work_at_places_is_no_permission() -> None:
    # "<robots> can <verb> ..." reads like "the robots may share a POI", but names work and places
    assert read("Thermally scan poi_2. The RGB Spot can photograph both POIs after that.") == {T2: [], V1: [T2], V2: [T2]}
    assert refused("Thermally scan poi_2. Both robots can inspect poi_1 at the same time.")
    # a permission that names no place of its own is still one
    assert not build_mission("Both robots can inspect at the same POI at the same time; check both POIs thermally.",
                             CROSS_TEAM).mission.resources


@pytest.mark.parametrize("text", [
    "Only one robot at poi_2 at a time; inspect both POIs both ways.",  # a rule for one place of two worked at
    "No exclusivity at poi_1, but only one robot at poi_2 at a time; inspect both POIs both ways.",
])
def test_a_rule_for_some_places_only_is_refused(text: str) -> None:
    assert refused(text)


def test_a_rule_naming_every_place_worked_at_holds() -> None:
    m = build_mission("Photograph poi_2 and scan it thermally; never both robots at poi_2 together.", CROSS_TEAM).mission
    assert dict(m.resources) == {"poi_2": 1}


def test_after_those_is_after_the_work_said_before() -> None:
    assert read("Infrared shots of both POIs, and after those, colour shots of them.") == {
        T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


def test_the_other_at_the_end_of_a_piece_is_the_other_place() -> None:
    assert read("Thermal characterization of poi_2, visual characterization of the other.") == {T2: [], V1: []}
    assert read("Heat scan of the POI that is farther from home, a photo of the other.") == {T2: [], V1: []}


def test_each_number_of_a_list_starts_an_item() -> None:
    assert read("1) heat scan poi_2 2) photograph poi_2 afterwards") == {T2: [], V2: [T2]}
