"""Places said in other words: "on the other (one)" after work at one place, "marks", "the things
out there", "whichever has the ice", places and robots left out; "it" after a fronted instrument."""

from __future__ import annotations

import pytest

from fleet.language import build_mission
from fleet.model import load_team
from tests.language.houses import TEAMS

CROSS = load_team(TEAMS / "cross_modal.yaml")  # poi_1: a heat pad under a traffic cone; poi_2: a bucket of ice
V1, T1, V2, T2 = "visual_poi_1", "thermal_poi_1", "visual_poi_2", "thermal_poi_2"


def read(text: str) -> dict[str, list[str]]:
    return {t["id"]: sorted(t["dependencies"]) for t in build_mission(text, CROSS).task_graph}


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph the cone. Heat scan on the other.", {V1: [], T2: []}),
    ("IR on POI 2. RGB on the other one.", {T2: [], V1: []}),
    ("Heat check on the cold one; photo on the other one.", {T2: [], V1: []}),
    # in the same sentence, after a comma or "and": no robot was counted out, so the other place
    ("Heat check on the cold one, photo on the other one.", {T2: [], V1: []}),
    ("colour cam on POI 2 and the infrared on the other one please", {V2: [], T1: []}),
])
def test_on_the_other_after_one_place_is_the_other_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Each POI, let it be scanned by the heat camera. The colour camera, let it look only at POI 2.", {T1: [], T2: [], V2: []}),
    ("The IR camera, have it scan POI 1 only.", {T1: []}),
])
def test_it_after_a_fronted_instrument_is_the_instrument(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph POI 2. Don't bother with the other one.", {V2: []}),
    ("Photograph the two things out there.", {V1: [], V2: []}),
    ("Thermal at each mark, one robot per mark.", {T1: [], T2: []}),
    ("Photograph both squares.", {V1: [], V2: []}),
    ("Two sites: the cone and the bucket. The former gets a photo; the latter gets a heat scan.", {V1: [], T2: []}),
])
def test_places_said_in_other_words(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph POI 1. The ice bucket stays untouched this game.", {V1: []}),
    ("Photograph POI 1; leave POI 2 for later.", {V1: []}),
    ("Both cameras on POI 2. POI 1 is off limits.", {V2: [], T2: []}),
    ("Photograph POI 1 thermally and visually. No entry to POI 2 this shift.", {V1: [], T1: []}),
    ("Scan both POIs thermally; Spot-RGB stays home this shift.", {T1: [], T2: []}),
    ("Photograph POI 1. Spot-IR, hold at home.", {V1: []}),
])
def test_work_and_robots_left_out(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Scan the one that is cold thermally.", {T2: []}),
    ("Photograph the one that's got the cone.", {V1: []}),
    ("Heat scan at POI 1 and POI 2; photograph whichever of them holds the ice, only that one.", {T1: [], T2: [], V2: []}),
])
def test_a_place_picked_by_a_relative_clause(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want
