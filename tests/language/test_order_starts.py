"""Where the work starts, as an order: "start with", "begin at", "lead with", "kick off with", "open
with", "to begin", "for starters", "first up" put that work before the rest of the work they scope;
a start said inside an ordered clause is the later work, and a "first" that orders nothing is reported."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize("text", [
    "Thermally check POI 1 and POI 2, starting with POI 2.",
    "Scan the two POIs for heat, beginning at POI 2.",
    "Start with POI 2. Heat scans at POI 1 and POI 2.",
    "Heat scans at POI 1 and POI 2. Begin with POI 2.",
    "Heat scans at POI 1 and POI 2. We start off with POI 2.",
    "Heat scans at POI 1 and POI 2; lead with POI 2.",
    "Heat scans at POI 1 and POI 2. Kick off with POI 2.",
    "Heat scans at POI 1 and POI 2. Open with POI 2, please.",
    "Heat scans at POI 1 and POI 2, starting from POI 2.",
    "Heat scans at POI 1 and POI 2. Do POI 2 to begin.",
    "Heat scans at POI 1 and POI 2; POI 2 to start with.",
    "Heat scans at POI 1 and POI 2, POI 2 for starters.",
    "Heat scans at POI 1 and POI 2. First up: POI 2.",
])
def test_a_place_started_with_goes_before_the_rest(text: str) -> None:
    assert read(text) == {T2: [], T1: [T2]}


def test_a_start_with_a_place_orders_every_sense_there() -> None:
    assert read("Look at both POIs with both cameras, kicking off with POI 2.") == {
        V2: [], T2: [], V1: sorted([T2, V2]), T1: sorted([T2, V2])}


@pytest.mark.parametrize("text", [
    "Look at both POIs with both cameras. Begin with the heat scans.",
    "Look at both POIs with both cameras, starting with the thermal.",
])
def test_a_sense_started_with_goes_before_the_other_sense(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: sorted([T1, T2]), V2: sorted([T1, T2])}


def test_a_start_by_doing_work_puts_it_first() -> None:
    assert read("Look at both POIs with both cameras. Start by photographing POI 1.") == {
        V1: [], T1: [V1], V2: [V1], T2: [V1]}


@pytest.mark.parametrize("text", [
    "Do POI 1 with both cameras before starting with POI 2.",
    "Finish POI 1 with both cameras, and only then begin at POI 2.",
])
def test_a_start_in_an_ordered_clause_is_the_later_work(text: str) -> None:
    assert read(text) == {V1: [], T1: [], V2: sorted([T1, V1]), T2: sorted([T1, V1])}


def test_a_start_after_a_fronted_once_clause_is_the_later_work() -> None:
    assert read("Heat-scan POI 1 and, once that is over, begin with a photo of POI 2.") == {T1: [], V2: [T1]}


@pytest.mark.parametrize("text", [
    "Begin with POI 1 and heat-scan both POIs.",
    "POI 1 first and photograph both POIs.",
])
def test_a_first_inside_the_work_it_would_order_is_reported(text: str) -> None:
    assert refused(text)


def test_a_start_said_not_to_hold_is_reported() -> None:
    assert refused("Heat-scan both POIs, but don't start with POI 1.")


def test_a_start_heading_the_work_after_its_colon_is_a_label_of_places() -> None:
    assert read("Start with POI 1: photograph it and scan it for heat. Then the same at POI 2.") == {
        V1: [], T1: [], V2: sorted([T1, V1]), T2: sorted([T1, V1])}


def test_a_start_said_with_its_own_relation_is_that_relation() -> None:
    assert read("Look at both POIs with both cameras; begin with POI 2 and finish it before going to POI 1.") == {
        V2: [], T2: [], V1: sorted([T2, V2]), T1: sorted([T2, V2])}


@pytest.mark.parametrize("text", [
    "The robots start at POI 2. Photograph POI 1 and POI 2.",
    "Both robots start at POI 1. Heat-scan POI 1 and POI 2.",
    "Heat-scan both POIs. Spot-IR begins at POI 2.",
    "The dogs start from the cone; photograph the bucket.",
])
def test_where_the_robots_start_is_the_teams_and_is_reported(text: str) -> None:
    # no turn of the work ("start at" is said of work as an imperative), and no work there either
    assert any("start" in span or "begin" in span for span in refused(text))
