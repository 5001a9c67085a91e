"""The frame reader for work at a team's own places: an action as a verb or a noun, senses and
instruments mapped to the team's capabilities, quantified, coordinated and referred places,
negation, capacity rules and permissions, and ordering, wherever they stand in a sentence."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import load_team
from fleet.schedulers import solve
from fleet.verify import verify
from tests.language.houses import DATA, TEAMS

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
LEAP_TEAM = load_team(TEAMS / "leapfrog.yaml")
V1, T1, V2, T2 = "visual_poi_1", "thermal_poi_1", "visual_poi_2", "thermal_poi_2"
FOUR = {V1: [], T1: [], V2: [], T2: []}


def read(text: str, team=CROSS_TEAM) -> dict[str, list[str]]:  # type: ignore[no-untyped-def]
    """task id -> sorted dependencies; nothing unread."""
    return {t["id"]: sorted(t["dependencies"]) for t in build_mission(text, team).task_graph}


def exclusive(text: str) -> bool:
    p = build_mission(text, CROSS_TEAM)
    return dict(p.mission.resources) == {"poi_1": 1, "poi_2": 1} and all(t.uses == (t.location,) for t in p.mission.tasks)


@pytest.mark.parametrize(("text", "want"), [
    # nominalisations, instruments, sense nouns
    ("Take a thermal image and a colour photo of POI 1 and POI 2.", FOUR),
    ("Get thermal and visual readings at both points of interest.", FOUR),
    ("Inspect every point of interest with each camera.", FOUR),
    ("Image POI 1 with the heat camera and POI 2 with the RGB camera.", {T1: [], V2: []}),
    ("Have spot_ir take thermal readings at both POIs while spot_rgb takes colour photos of them.", FOUR),
    # quantifiers, coordination and reference
    ("Thermally characterize POI 2 only.", {T2: []}),
    ("I need a thermal and a visual check of each one of the two points of interest.", FOUR),
    ("Inspect POI 1 thermally and visually. Do the same for POI 2.", FOUR),
    ("There are two POIs. Take a thermal picture of each one, and a normal photo too.", FOUR),
    ("Inspect POI 1 visually. Inspect the other POI thermally.", {V1: [], T2: []}),
    # negation
    ("Inspect POI 1 and POI 2 thermally. Don't bother with a visual inspection.", {T1: [], T2: []}),
    ("Visually inspect both POIs, except POI 1.", {V2: []}),
    # ordering: place by place ("it" after "each"), or all of one sense before the other
    ("Thermally characterize each point of interest before you visually characterize it.", {T1: [], V1: [T1], T2: [], V2: [T2]}),
    ("Characterize both points of interest visually and thermally. All thermal work must be finished before any visual "
     "work starts.", {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}),
    ("Get a color photo of both POIs. Once a POI has been photographed, take a thermal reading of it.",
     {V1: [], T1: [V1], V2: [], T2: [V2]}),
    ("At POI 1, first inspect thermally, then inspect visually.", {T1: [], V1: [T1]}),
    ("Prior to any thermal imaging, take photos of both points of interest.", {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}),
    # "not ... until" and "no ... before" say an order, not a negation
    ("Do not begin the visual inspection of POI 2 until POI 2 has been thermally inspected.", {T2: [], V2: [T2]}),
    ("Don't photograph POI 1 before it has been thermally inspected.", {T1: [], V1: [T1]}),
    ("Inspect both POIs visually and thermally. Start no visual task before the thermal ones are complete.",
     {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}),
    ("Visually inspect both POIs. Before that, thermally inspect both POIs.", {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}),
    ("Take a photo of POI 1 once the thermal scan of POI 1 is done, and thermally scan POI 1.", {T1: [], V1: [T1]}),
    ("Inspect POI 1 visually and thermally; the visual inspection has to come last.", {T1: [], V1: [T1]}),
    # negation and exceptions said other ways
    ("Photograph POI 1 and POI 2 without any thermal inspection.", {V1: [], V2: []}),
    ("POI 2 doesn't need a visual inspection; thermally inspect it, and inspect POI 1 visually and thermally.", {T1: [], V1: [], T2: []}),
    ("Leave POI 2 alone; inspect POI 1 thermally and visually.", {T1: [], V1: []}),
    ("Thermally inspect POI 1 as well as POI 2, but visually inspect neither.", {T1: [], T2: []}),
    # places and references said other ways
    ("Thermally inspect the second point of interest but not the first.", {T2: []}),
    ("Thermally inspect POI 1 and POI 2, and photograph the latter.", {T1: [], T2: [], V2: []}),
    ("Perform a heat-signature sweep of POI 2. Repeat for POI 1.", {T2: [], T1: []}),
    ("Spot-IR: POI 1 and POI 2. Spot-RGB: POI 2.", {T1: [], T2: [], V2: []}),
    # "the same" at another place repeats all the work said at the last place, with its order
    ("Photograph POI 2, then thermally scan it. Do likewise at POI 1.", {V2: [], T2: [V2], V1: [], T1: [V1]}),
    ("Scan POI 1 thermally. Take a photo of it as well. The same for POI 2.", FOUR),
    # a passive "it" is the place, not a robot
    ("Photograph POI 2 once it has been thermally scanned.", {T2: [], V2: [T2]}),
    # a partitive "one of them" takes the place said beside it
    ("Scan both POIs thermally. Just one of them, POI 2, also needs a photo.", {T1: [], T2: [], V2: []}),
    # "first" on a whole step orders step by step; a backward "each" alone orders place by place
    ("Photos of both POIs first, then a thermal scan of each.", {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}),
    # framing that says nothing about the work
    ("Requesting a photo of POI 1 and of POI 2 alike.", {V1: [], V2: []}),
    ("Photograph both POIs, then a thermal scan of each.", {V1: [], V2: [], T1: [V1], T2: [V2]}),
    # "either" or "any" on the later side of an ordering is any place, after all the earlier work
    ("Inspect both POIs with both sensors. The IR robot has to finish both points before the RGB robot visits any POI.",
     {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}),
])
def test_frames(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "excl"), [
    ("Visually and thermally inspect both POIs. No two robots at one POI simultaneously.", True),
    ("Characterize both points of interest visually and thermally. A POI can only take one robot at a time, so the robots "
     "will have to wait for each other.", True),
    ("Visually and thermally characterize POI 1 and POI 2, keeping each point of interest to a single robot at a time.", True),
    ("Inspect both POIs visually and thermally. Robots should avoid being at the same point of interest at the same time.", True),
    ("Visually and thermally inspect both POIs. The robots may work at the same POI at the same time.", False),
    ("Characterize both POIs thermally and visually. Two robots at the same POI is fine.", False),
    ("Inspect both POIs thermally and visually. A robot must leave a POI before the other one enters it.", True),
    ("Inspect both POIs thermally and visually. Make sure a POI is free before a robot goes there.", True),
    ("Thermally and visually inspect both POIs. Each POI: one robot max.", True),
    ("Photographically and thermally check both POIs. Limit each POI to one robot at a time.", True),
    ("Inspect both POIs thermally and visually. The robots can work at the same POI at once; that's no problem.", False),
    ("Thermally and visually inspect both POIs. Overlapping at a POI is fine.", False),
    ("Thermally and visually inspect both POIs. There is no problem with both robots at one POI.", False),
    ("Thermally and visually inspect both POIs, avoiding any overlapping of the robots at a POI.", True),
    ("Thermally and visually inspect both POIs. No doubling up of robots at a POI, please.", True),
    ("Bearing that in mind, thermally and visually inspect both POIs. Avoid crowding at the POIs.", True),
])
def test_capacity_rules_and_permissions(text: str, excl: bool) -> None:
    p = build_mission(text, CROSS_TEAM)
    assert len(p.mission.tasks) == 4
    assert exclusive(text) is excl
    if not excl:
        assert not p.mission.resources


def test_the_papers_own_instruction_gives_four_tasks_one_robot_per_poi_at_a_time() -> None:
    text = ("Visually and thermally characterize both points of interest. Only one robot may analyze a point of interest "
            "at a time.")
    p = build_mission(text, CROSS_TEAM)
    assert p.unparsed == ()
    assert read(text) == FOUR and exclusive(text)
    m = p.mission
    res = solve(m, solver="auto", time_limit=5)
    assert verify(m, res).ok
    at = {a.task: a for a in res.schedule.assignments}
    for poi in ("poi_1", "poi_2"):
        a, b = at[f"visual_{poi}"], at[f"thermal_{poi}"]
        assert a.end <= b.start or b.end <= a.start  # never both robots at one point of interest


def test_senses_come_from_capability_names_and_profiles() -> None:
    # flir_cam, payload_a and mic_array are no skill synonyms: "flir" and "mic" say what they sense,
    # and owl's profile ("colour camera") says what payload_a does
    team = load_team(DATA / "sensor_team.yaml")
    p = build_mission("Take a heat reading and a colour photo of both sites, and listen at site 2.", team)
    got = {t["id"]: (t["capabilities"], p.mission.eligible_robots(t["id"])) for t in p.task_graph}
    assert got == {"visual_site_1": (["payload_a"], ("owl",)), "thermal_site_1": (["flir_cam"], ("hawk",)),
                   "visual_site_2": (["payload_a"], ("owl",)), "thermal_site_2": (["flir_cam"], ("hawk",)),
                   "acoustic_site_2": (["mic_array"], ("bat",))}
    assert verify(p.mission, solve(p.mission, solver="greedy", time_limit=5)).ok


@pytest.mark.parametrize(("name", "span", "why"), [
    ("unknown_robot.txt", "spot_c", "the team has no robot or place 'spot_c'"),
    ("unknown_place.txt", "POI 3", "the team has no such place"),
    ("unknown_capability.txt", "Check POI 1 for gas leaks with the gas sensor", "no robot of the team can do a gas inspection"),
    ("robot_lacks_the_sense.txt", "Have spot_rgb take thermal readings at POI 1", "spot_rgb cannot inspect thermally"),
])
def test_what_the_team_lacks_is_refused(name: str, span: str, why: str) -> None:
    text = (DATA / "instructions" / name).read_text()
    with pytest.raises(PartialReading) as ei:
        build_mission(text, CROSS_TEAM)
    assert ei.value.exit_code == 2
    assert any(u["text"] == span and why in u["why"] for u in ei.value.unread), ei.value.unread


@pytest.mark.parametrize("text", [
    "Inspect both POIs thermally, but never at night.",
    "Visually inspect POI 1 before lunch.",
    "Thermally inspect both points of interest, keeping the robots apart.",
    "Three things: thermally inspect POI 1, photograph POI 2.",
    "Thermally inspect POI 1. Then photograph the latter.",
    "Scan both POIs thermally. One of them needs a photo as well.",
])
def test_a_constraint_or_ordering_word_is_never_dropped(text: str) -> None:
    with pytest.raises(PartialReading) as ei:
        build_mission(text, CROSS_TEAM)
    assert ei.value.unread and ei.value.understood


def test_a_refusal_suggests_a_phrasing_it_reads() -> None:
    text = "Visually and thermally characterize both POIs. Keep the robots from doubling up, ok?"
    with pytest.raises(PartialReading) as ei:
        build_mission(text, CROSS_TEAM)
    assert ei.value.suggestions == ["Only one robot at a point of interest at a time."]
    assert build_mission(text.split(".")[0] + ". " + ei.value.suggestions[0], CROSS_TEAM).unparsed == ()


@pytest.mark.parametrize(("text", "first"), [
    ("Bound down the lane in 4 m bounds, the robots taking turns, starting with spot_b.", "spot_b"),
    ("Leapfrog the full 12 meters. Each bound is 6 meters, and the robots alternate, Spot A first.", "spot_a"),
    ("We need to get both Spots to the far end of the lane (12 m). Alternate them: one moves 2 m, stops, then the other "
     "moves 2 m. Spot B starts.", "spot_b"),
    ("spot_b moves 4 m, then spot_a moves 4 m; repeat until the end of the lane.", "spot_b"),
    ("Advance 12 m; the robots move 6 m in turn, Spot B first.", "spot_b"),
    ("Advance 12-metre distance in 4-metre bounds, robots alternating, B first.", "spot_b"),
    ("Advance 12 m in four bounds per robot, alternating, spot_a first.", "spot_a"),
    ("Leapfrog 12 m, 300 cm per bound, Spot A first.", "spot_a"),
    # alternation and totals said other ways
    ("Leapfrog 12 m in 6 m bounds, the robots never moving together, spot_b first.", "spot_b"),
    ("Strictly alternating, move the Spots 4 m per bound over 12 m; Spot A leads.", "spot_a"),
    ("Only one robot moves at a time: 3 m per turn until the pair is 12 m down the lane. Spot B starts.", "spot_b"),
    ("Hop forward by 6 m, alternating the robots, until they have covered 12 m, spot_a first.", "spot_a"),
    ("Each robot advances 4 m while the other holds, for a total of 12 m; spot_b first.", "spot_b"),
    ("Run a leapfrog manoeuvre over 12 m with 6 m segments, spot_a first.", "spot_a"),
    # counted legs, per robot or in total, and the robot said to go second
    ("Each robot makes two 6 m bounds, alternating, spot_b first.", "spot_b"),
    ("Six hops in total, 4 m apiece, taking turns, Spot A first.", "spot_a"),
    ("Leapfrog 12 m in 3 m bounds with spot_a going second.", "spot_b"),
    ("Take turns, 6 m every turn, down the lane; spot_a leads.", "spot_a"),
    # robots by the capital letter their ids end in
    ("B moves 6 m, then A moves 6 m, then B again, and so on, until both have gone 12 m.", "spot_b"),
])
def test_leapfrog_across_sentences(text: str, first: str) -> None:
    p = build_mission(text, LEAP_TEAM)
    legs = [t["id"] for t in p.task_graph]
    assert legs[0].startswith(f"advance_{first}_1")
    for prev, nxt in zip(p.task_graph, p.task_graph[1:], strict=False):
        assert nxt["dependencies"] == [prev["id"]]  # strictly alternating
    assert all(t["location"] == t["id"].replace("advance_", "").rsplit("_", 1)[0] + "_seg_" + t["id"].rsplit("_", 1)[1]
               for t in p.task_graph)


@pytest.mark.parametrize(("text", "legs"), [
    ("Leapfrog the robots in 3 m bounds for a total distance of 6 m.", 4),
    ("Alternate the Spots, 2 m per hop, until the pair has advanced 4 m.", 4),
    ("Take turns in 4 m segments until both have covered 8 m.", 4),
])
def test_leapfrog_totals_said_with_a_segment_noun(text: str, legs: int) -> None:
    assert len(build_mission(text, LEAP_TEAM).task_graph) == legs


@pytest.mark.parametrize("text", [
    "Leapfrog in 3 m bounds, 4 m per bound, over 12 m.",
    "Advance 12 m in 3 m segments, alternating, for a total of 9 m.",
    "Leapfrog in four 3 m bounds, alternating, spot_a first.",
    "Each robot makes two 3 m bounds over 12 m, alternating.",
    "spot_a moves 3 m, then spot_b moves 4 m, alternating over 12 m.",
])
def test_two_lengths_for_one_thing_are_reported_not_overwritten(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, LEAP_TEAM)
