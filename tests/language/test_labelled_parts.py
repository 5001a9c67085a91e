"""A second label after a comma or a spaced slash opens a part of its own: each label keeps its places."""

import pytest

from fleet.bench.missions import repo_root
from fleet.language import build_mission
from fleet.model import load_team

TEAM = load_team(str(repo_root() / "examples" / "teams" / "cross_modal.yaml"))


def _tasks(text: str) -> set[tuple[str, str]]:
    m = build_mission(text, TEAM).mission
    return {(next(iter(t.requires - {"navigate"})), str(t.location)) for t in m.tasks}


@pytest.mark.parametrize("text", [
    "colour camera: poi_1, heat camera: poi_2",
    "Colour camera: POI 1 / heat camera: POI 2",
    "RGB: the first point, IR: the second point.",
])
def test_each_label_keeps_its_places(text: str) -> None:
    assert _tasks(text) == {("visual_qa", "poi_1"), ("thermal_qa", "poi_2")}


def test_a_comma_inside_one_label_still_lists_its_places() -> None:
    assert _tasks("thermal: POI 1, POI 2") == {("thermal_qa", "poi_1"), ("thermal_qa", "poi_2")}


@pytest.mark.parametrize(("text", "want"), [
    ("thermal at poi 1 / visual at poi 2", {("thermal_qa", "poi_1"), ("visual_qa", "poi_2")}),
    ("heat scan of the cone / photo of the bucket", {("thermal_qa", "poi_1"), ("visual_qa", "poi_2")}),
    # a slash inside one request still lists: senses, or places
    ("IR / RGB at both POIs", {(s, p) for s in ("thermal_qa", "visual_qa") for p in ("poi_1", "poi_2")}),
    ("thermal at POI 1 / POI 2", {("thermal_qa", "poi_1"), ("thermal_qa", "poi_2")}),
])
def test_a_spaced_slash_between_two_placed_requests_joins_them(text: str, want: set[tuple[str, str]]) -> None:
    assert _tasks(text) == want
