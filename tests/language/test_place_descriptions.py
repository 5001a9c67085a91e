"""Places named by what stands at them (the team's `descriptions`), by how far they are from where
the robots start, and instruments said of every sense ("with both cameras"), "at each one"."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import FrozenDict, Mission, load_team
from tests.language.houses import TEAMS

CROSS = load_team(TEAMS / "cross_modal.yaml")  # poi_1: a heat pad under a traffic cone; poi_2: a bucket of ice
V1, T1, V2, T2 = "visual_poi_1", "thermal_poi_1", "visual_poi_2", "thermal_poi_2"


def read(text: str, team: Mission = CROSS) -> dict[str, list[str]]:
    """task id -> sorted dependencies; nothing unread."""
    return {t["id"]: sorted(t["dependencies"]) for t in build_mission(text, team).task_graph}


def refused(text: str, team: Mission = CROSS) -> list[tuple[str, str]]:
    with pytest.raises(PartialReading) as err:
        build_mission(text, team)
    return [(u["text"], u["why"]) for u in err.value.unread]


def described(**said: str) -> Mission:
    return CROSS.replace(descriptions=FrozenDict(said))


@pytest.mark.parametrize(("text", "want"), [
    ("Take a thermal reading of the traffic cone.", {T1: []}),
    ("Scan the pad thermally and photograph the ice.", {T1: [], V2: []}),
    ("Photograph the buckets.", {V2: []}),
    ("Both sensors at the cone/heat-pad point.", {V1: [], T1: []}),
    ("Visually check the cone point, then thermally check the ice-bucket location.", {V1: [], T2: [V1]}),
    ("Give the bucket full of ice a heat scan.", {T2: []}),
    ("Inspect the cone with the heat pad under it visually.", {V1: []}),
    ("Thermally survey the one with the ice in it.", {T2: []}),
    ("Heat pad spot: IR only. Bucket: RGB only.", {T1: [], V2: []}),
    ("Skip the bucket; check the cone with both sensors.", {V1: [], T1: []}),
    ("Do not take a photo of the cone; just scan it thermally.", {T1: []}),
    ("Check the heat of the pad.", {T1: []}),  # a sense word names a place only before a word of it
    ("Scan POI 2 for a hot spot.", {T2: []}),  # a hot spot to look for is no place
])
def test_a_place_is_named_by_the_words_of_what_stands_there(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Inspect the heated one thermally and the frozen one visually.", {T1: [], V2: []}),
    ("Look at the cold spot with the RGB camera.", {V2: []}),
    ("The warmer POI needs a photo, and the colder one needs a heat scan.", {V1: [], T2: []}),
    ("Photograph the hot target after the icy one has been scanned thermally.", {T2: [], V1: [T2]}),
    ("Photograph the warmer of the two and scan the chilly one thermally.", {V1: [], T2: []}),
    ("Photograph the colder of the two POIs.", {V2: []}),
    # no article, as in the English of many mother tongues
    ("Make photo of cold point, after that thermal of warm point.", {V2: [], T1: [V2]}),
    ("Warm site: heat camera only. Cold site nothing.", {T1: []}),
])
def test_a_place_is_named_by_how_warm_what_stands_there_is(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Thermal scan of the ice bucket (poi_2).", {T2: []}),
    ("Visual check of POI 1 (the cone).", {V1: []}),
    ("The warm one (the cone on the heat pad) gets a thermal check.", {T1: []}),
    ("Scan the cone at POI 1 thermally.", {T1: []}),
])
def test_an_appositive_that_agrees_is_one_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "span"), [
    ("Thermally scan the bucket (POI 1).", "the bucket (POI 1)"),
    ("Photograph POI 2 (the traffic cone).", "POI 2 (the traffic cone)"),
    ("Scan the cone at POI 2.", "the cone at POI 2"),
    ("Photograph the icy cone.", "the icy cone"),
])
def test_a_description_that_contradicts_or_fits_no_one_place_is_refused(text: str, span: str) -> None:
    assert span in [t for t, _why in refused(text)]


def test_a_word_two_places_share_and_a_warmth_no_description_says_are_refused() -> None:
    doors = described(poi_1="a red door", poi_2="a blue door")
    assert read("Photograph the red door.", doors) == {V1: []}
    assert ("the door", "it fits several places the team describes") in refused("Photograph the door.", doors)
    assert "the hot one" in [t for t, _w in refused("Photograph the hot one.", doors)]
    both_warm = described(poi_1="a space heater", poi_2="a stove")
    assert "the warm one" in [t for t, _w in refused("Photograph the warm one.", both_warm)]


def test_without_descriptions_the_objects_are_not_read() -> None:
    bare = CROSS.replace(descriptions=FrozenDict())
    assert any("cone" in t for t, _w in refused("Photograph the cone.", bare))
    assert any("cold" in t for t, _w in refused("Photograph the cold one.", bare))


# distance from where the robots start --------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("Scan the POI some 20 metres away thermally.", {T2: []}),
    ("Photograph the one 12 m out.", {V1: []}),
    ("Photograph the ~21 m one and thermally scan the 12.6m one.", {V2: [], T1: []}),
    ("Thermal scan of the point about 12.8 m from poi_2.", {T1: []}),
    ("Photograph the POI 13 m from POI 2.", {V1: []}),
    ("Photograph the 13-metre POI.", {V1: []}),
    ("Photograph the far POI (the one 21 m away).", {V2: []}),
    ("Photograph the one at about 21 m.", {V2: []}),
    ("Thermally inspect the near POI (12.6 m away).", {T1: []}),
    ("Scope: near POI, thermal only.", {T1: []}),
    ("Photograph the one roughly twenty metres out and the twelve-metre one.", {V2: [], V1: []}),
])
def test_a_place_is_named_by_its_distance(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_distance_that_fits_no_one_place_or_robots_that_start_apart_are_refused() -> None:
    assert "the POI about 16 m away" in [t for t, _w in refused("Photograph the POI about 16 m away.")]
    assert any("21 m" in t for t, _w in refused("Photograph the near POI (the 21 m one)."))
    assert "POI 1 (21 m out)" in [t for t, _w in refused("Photograph POI 1 (21 m out).")]
    apart = CROSS.replace(robots=(CROSS.robots[0], CROSS.robot("spot_rgb").__class__(
        "spot_rgb", CROSS.robot("spot_rgb").capabilities, 1.0, "poi_1", "RGB camera")))
    assert "the POI 13 m away" in [t for t, _w in refused("Photograph the POI 13 m away.", apart)]


# instruments of every sense, places one by one ----------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("Photograph POI 2 with both cameras.", {V2: [], T2: []}),
    ("Take pictures of POI 1 using both sensors.", {V1: [], T1: []}),
    ("Thermally and visually check POI 2 with both cameras.", {V2: [], T2: []}),
    ("Use the photo cam and the heat cam on POI 1.", {V1: [], T1: []}),
    ("Check POI 2 for heat and looks.", {V2: [], T2: []}),
])
def test_every_instrument_is_every_sense(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_one_sense_said_with_every_instrument_is_refused() -> None:
    assert refused("Visually check POI 1 with both sensors.")


@pytest.mark.parametrize(("text", "want"), [
    ("Thermal and visual at both POIs, the photo first at each one.", {V1: [], T1: [V1], V2: [], T2: [V2]}),
    ("Both sensors on POI 1 and POI 2, with the heat camera going first on each one.", {T1: [], V1: [T1], T2: [], V2: [T2]}),
    ("Both sensors at both POIs, IR first at each one of them.", {T1: [], V1: [T1], T2: [], V2: [T2]}),
    ("Both sensors at both POIs, with the RGB going first at every one.", {V1: [], T1: [V1], V2: [], T2: [V2]}),
])
def test_first_at_each_one_orders_the_work_place_by_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


# what the instruction says stands at a place -----------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("The first spot is next to the boiler and the second spot is beside the fridge. Photograph the boiler, "
     "then take a heat reading at the fridge.", {V1: [], T2: [V1]}),
    ("POI 2 sits right by the loading dock. Scan the loading dock thermally.", {T2: []}),
    ("The one near the gate, which is POI 1, needs a photo. Skip the gate spot thermally.", {V1: []}),
    ("POI 1 is beside the radiator. Thermally inspect the warm one.", {T1: []}),
    ("The cone at POI 1 stands on a heat pad. Photograph it.", {V1: []}),
    ("Thermally inspect POI 1. POI 2 is near the exit.", {T1: []}),  # a statement is no work
])
def test_a_statement_of_what_stands_at_a_place_names_it(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "span"), [
    ("POI 2 rests on the heat pad. Photograph it.", "POI 2 rests on the heat pad"),
    ("The one with the ice, which is POI 1, needs a photo.", "The one with the ice, which is POI 1"),
])
def test_a_statement_at_odds_with_the_team_descriptions_is_refused(text: str, span: str) -> None:
    assert span in [t for t, _why in refused(text)]


def test_both_of_your_robots_is_every_robot_and_either_of_them_is_not() -> None:
    assert read("I'd like both of your robots to look at POI 2.") == {V2: [], T2: []}
    assert refused("Either of the robots may check POI 2.")


@pytest.mark.parametrize("text", [
    "Give POI 1 a photo and POI 2 a heat scan.",
    "The cone needs a picture and the bucket an infrared scan.",
])
def test_a_gapped_verb_with_work_of_two_senses_is_refused_not_read_as_one(text: str) -> None:
    assert any("own verb" in why for _t, why in refused(text))


def test_a_sense_said_outright_still_overrides_the_verb_of_its_own_frame() -> None:
    assert read("Film POI 1 and POI 2 thermally.") == {T1: [], T2: []}
    assert read("Take a photo of POI 1 and a thermal scan of POI 2.") == {V1: [], T2: []}
    assert read("The cone needs a photograph, and the bucket a thermal scan.") == {V1: [], T2: []}


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph POI 2. POI 1 needs both.", {V2: [], V1: [], T1: []}),
    ("The bucket only needs a photo; the cone needs both.", {V2: [], V1: [], T1: []}),
    ("The cold one gets both, the warm one just a heat scan.", {V2: [], T2: [], T1: []}),
])
def test_both_after_a_place_that_needs_it_is_both_kinds_of_work(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_both_after_a_robot_is_not_both_kinds_of_work() -> None:
    assert refused("Photograph POI 1 and POI 2. Spot-IR gets both.")


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph POI 1 and nowhere else.", {V1: []}),
    ("Send the thermal robot to the one 21 m away, but nowhere else.", {T2: []}),
])
def test_nowhere_else_says_only_there(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph POI 1. The ice bucket is at POI 2.", {V1: []}),  # a statement is no work
    ("Thermally scan POI 2. The cone is at POI 1 and needs a photo.", {T2: [], V1: []}),
])
def test_a_described_thing_said_to_stand_at_its_place_is_a_statement(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_described_thing_said_to_stand_at_another_place_is_refused() -> None:
    assert "The cone is at POI 2" in [t for t, _w in refused("Photograph POI 1. The cone is at POI 2.")]


def test_a_place_said_by_where_it_is_from_another_is_refused_and_from_itself_is_one() -> None:
    assert "the cone next to the bucket" in [t for t, _w in refused("Photograph the cone next to the bucket.")]
    assert "POI 1 beside POI 2" in [t for t, _w in refused("Photograph POI 1 beside POI 2.")]
    assert read("Photograph the cone next to the heat pad.") == {V1: []}
    assert read("Photograph POI 1, next POI 2.") == {V1: [], V2: [V1]}  # "next" alone is an order


@pytest.mark.parametrize("text", [
    "poi_1 is the ice bucket. Photograph the ice bucket.",
    "poi_2 (the traffic cone) needs a photo.",
    "poi_1 = bucket of ice, poi_2 = cone. Photograph the cone.",
])
def test_a_name_the_instruction_gives_against_the_team_descriptions_is_refused(text: str) -> None:
    assert any("describes its places otherwise" in why for _t, why in refused(text))


def test_a_name_the_instruction_gives_that_agrees_or_is_new_is_read() -> None:
    assert read("poi_2 is the ice bucket. Photograph the ice bucket.") == {V2: []}
    assert read("poi_1 is the water tank. Photograph the water tank.") == {V1: []}
