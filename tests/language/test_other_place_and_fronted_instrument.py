"""'On the other (one)' after work at one place is the other place; "the colour camera, let it
look at ...": the "it" after a fronted instrument is the instrument, not a place."""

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
])
def test_on_the_other_after_one_place_is_the_other_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Each POI, let it be scanned by the heat camera. The colour camera, let it look only at POI 2.", {T1: [], T2: [], V2: []}),
    ("The IR camera, have it scan POI 1 only.", {T1: []}),
])
def test_it_after_a_fronted_instrument_is_the_instrument(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want
