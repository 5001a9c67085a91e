"""Quantifiers over places: "only one of the sites ...: the cone" picks that place (and is no
one-robot rule), "Of our two POIs, only the second ..." picks by rank."""

from __future__ import annotations

import pytest

from fleet.language import build_mission
from tests.language.test_frame_meaning import CROSS_TEAM, T1, T2, V1, V2, read, refused


@pytest.mark.parametrize(("text", "want"), [
    ("Just one of our two sites needs attention today: the cone. Heat-scan it and photograph it.", {T1: [], V1: []}),
    ("Only one of the points matters - POI 2. Photograph it.", {V2: []}),
    ("Only one of the POIs counts (POI 1): a thermal scan there.", {T1: []}),
    # the one picked by its rank, said after it
    ("We want just one of the sites photographed, the second one, nothing more.", {V2: []}),
    ("Only one of the POIs needs a heat scan: the first.", {T1: []}),
])
def test_one_of_the_places_named_after_what_is_said_of_it_is_that_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_one_of_the_places_is_no_rule_of_one_robot_per_place() -> None:
    p = build_mission("Only one of the two sites needs work: the bucket. Thermal and visual there.", CROSS_TEAM)
    assert len(p.mission.tasks) == 2
    assert not dict(p.mission.resources)


@pytest.mark.parametrize("text", [
    "Only one of the two sites needs work today. Photograph it.",
    "Only one of the points needs a photo, the third one.",
])
def test_one_of_the_places_with_none_named_is_asked_about(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Of the two POIs, only the second gets a photo.", {V2: []}),
    ("Of our two sites, just the first one will be heat-scanned, nothing more.", {T1: []}),
    ("Of the points of interest, only the last needs thermal and visual work.", {T2: [], V2: []}),
])
def test_a_place_picked_by_rank_from_the_places_said_ahead(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # after a preposition of place, "spots" are the places (not the Spot robots)
    ("Take a heat reading at both spots.", {T1: [], T2: []}),
    ("Both cameras on the two spots.", {T1: [], V1: [], T2: [], V2: []}),
])
def test_spots_after_a_preposition_of_place_are_the_places(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want



def test_a_dash_set_apart_by_spaces_ends_a_description() -> None:
    # "the bucket - cone first": two pieces, never one place described by both words
    assert "point of interest 1" in refused("Photograph the bucket - cone first, though.")
    assert read("Photograph the ice-bucket.") == {V2: []}


@pytest.mark.parametrize(("text", "want"), [
    # "both its X and its Y" pairs the senses; it is no "both" of places
    ("Check the bucket: both its temperature and its appearance.", {T2: [], V2: []}),
    ("Look over POI 1, both its heat and its looks.", {T1: [], V1: []}),
])
def test_both_before_a_pair_of_senses_with_its_is_no_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # "each of the two sensors" counts instruments: every sense, no place
    ("Each of the two sensors should be used once, at the first point.", {T1: [], V1: []}),
    ("Use each of our sensors on POI 2.", {T2: [], V2: []}),
])
def test_each_of_the_instruments_is_every_sense(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_each_of_the_two_alone_is_still_the_places() -> None:
    assert set(read("Photograph POI 1 and POI 2, then heat-scan each of the two.")) == {V1, V2, T1, T2}


@pytest.mark.parametrize(("text", "want"), [
    # a bare ordinal that gets work is the place of that rank, not a step of a sequence
    ("Take a photo of POI 2; the first needs a heat scan.", {V2: [], T1: []}),
    ("Of the two POIs, only the second needs a photo; the first just needs a heat scan.", {V2: [], T1: []}),
])
def test_a_bare_ordinal_that_gets_work_is_a_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want
