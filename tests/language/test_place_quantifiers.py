"""Places said by a quantifier: a count of one beside the place it names ("a single POI, poi_2"),
and a negated place ("neither POI", "no point of interest") that is every POI under the negation;
and the words around a list of work that carry nothing: letter labels and a lead-in."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import load_team
from tests.language.houses import TEAMS

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")


def _tasks(text: str) -> set[tuple[str, str]]:
    p = build_mission(text, CROSS_TEAM)
    return {(next(iter(t.requires)), t.location) for t in p.mission.tasks}


@pytest.mark.parametrize("text", [
    "Photograph and heat-scan one point of interest, poi_2.",
    "Check a single site: POI 2, in both modalities.",
    "Survey just one POI, poi_2, thermally and visually.",
])
def test_a_count_of_one_beside_its_place_names_that_place(text: str) -> None:
    assert _tasks(text) == {("thermal_qa", "poi_2"), ("visual_qa", "poi_2")}


def test_a_count_of_one_beside_two_places_is_refused() -> None:
    with pytest.raises(PartialReading):
        build_mission("Survey a single POI, poi_1 and poi_2, thermally.", CROSS_TEAM)


@pytest.mark.parametrize("text", [
    "Neither point of interest needs photos. Scan both thermally.",
    "Scan both POIs thermally. No POI needs a visual check.",
    "Heat scans at both points; no point needs pictures.",
])
def test_a_negated_place_is_every_place_under_the_negation(text: str) -> None:
    assert _tasks(text) == {("thermal_qa", "poi_1"), ("thermal_qa", "poi_2")}


@pytest.mark.parametrize(("text", "want"), [
    ("(a) heat scan poi_2 (b) photograph poi_1", {("thermal_qa", "poi_2"), ("visual_qa", "poi_1")}),
    ("Tasks: a) photograph poi_1, b) photograph poi_2, c) heat scan poi_2.",
     {("visual_qa", "poi_1"), ("visual_qa", "poi_2"), ("thermal_qa", "poi_2")}),
])
def test_letters_label_the_items_of_a_list_and_never_name_a_place(text: str, want: set[tuple[str, str]]) -> None:
    assert _tasks(text) == want


@pytest.mark.parametrize("text", [
    "For today the job is: photos of poi_1 and a heat scan of poi_2.",
    "Today's tasks are — photos of poi_1, a heat scan of poi_2.",
])
def test_a_lead_in_to_the_list_carries_nothing(text: str) -> None:
    assert _tasks(text) == {("visual_qa", "poi_1"), ("thermal_qa", "poi_2")}
