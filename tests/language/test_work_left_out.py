"""Work left out said as a resting instrument, a place with nothing at it, or work not authorised,
planned or expected; and nominal ways of asking for the work itself."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize(("text", "want"), [
    # an instrument at rest: its sense's work left out
    ("Take a picture of POI 2. The thermal camera stays in the van today.", {V2: []}),
    ("Leave the colour camera parked and heat-scan both POIs.", {T1: [], T2: []}),
    ("Heat-scan the bucket; keep the RGB camera docked.", {T2: []}),
    # a place with no work at it
    ("Photograph POI 1 and heat-scan it. Nothing on 2.", {V1: [], T1: []}),
    ("Heat-scan POI 2. No work at POI 1 is permitted.", {T2: []}),
    ("Photograph the bucket. No activity planned at the cone.", {V2: []}),
    ("Heat-scan both POIs. Thermal work at POI 2 is explicitly excluded.", {T1: []}),
    ("Photograph POI 2 and heat-scan POI 1. Nobody inspects POI 1 with the RGB camera.", {V2: [], T1: []}),
    ("Heat-scan POI 1. POI 2, nothing.", {T1: []}),
    ("Photograph the ice bucket. The other one, nothing.", {V2: []}),
    ("Photograph POI 2 and heat-scan POI 1. Just those two, nothing more.", {V2: [], T1: []}),
])
def test_work_left_out_is_not_planned(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    # the instrument asked for and then put away: a contradiction
    "Photograph both POIs. Keep the visual camera parked.",
    # a bare figure that is no point of interest after a verb of work
    "Heat-scan POI 1 at 2.",
])
def test_a_contradiction_or_a_bare_figure_is_reported(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("We ask for the execution of a visual survey at both sites.", {V1: [], V2: []}),
    ("Scouting plan: thermal reconnaissance of POI 2.", {T2: []}),
    ("Both sites should undergo one heat scan and one photo each.", {T1: [], V1: [], T2: [], V2: []}),
    ("Record POI 1 in both the infrared and the visible spectrum.", {T1: [], V1: []}),
    ("A photo of both objects, please.", {V1: [], V2: []}),
    ("Heat-scan the farther of the two.", {T2: []}),
    ("Only the one job, mind you: a photo of POI 2.", {V2: []}),
    ("A status report is needed for both POIs: a photo and a heat reading of each.", {V1: [], T1: [], V2: [], T2: []}),
    ("Could we get a photo-and-heat check of the second point?", {V2: [], T2: []}),
])
def test_nominal_ways_of_asking_for_the_work(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_report_asked_for_a_place_is_still_a_report() -> None:
    assert set(read("A report is required for POI 2.")) == {"report_poi_2"}


def test_work_left_out_of_the_request_it_names() -> None:
    assert read("Photograph both POIs. Thermal imaging is not needed for this request.") == {V1: [], V2: []}
    assert read("Photograph POI 1. No work at POI 2 is authorised under this order.") == {V1: []}


def test_an_instrument_for_a_place_described_by_its_warmth() -> None:
    assert read("Use the thermal camera for the warm one and the RGB camera for the cold one.") == {T1: [], V2: []}


def test_a_later_only_beside_a_place_left_out_narrows_the_work() -> None:
    assert read("Heat-scan both POIs. Just POI 2, nothing at POI 1.") == {T2: []}


@pytest.mark.parametrize(("text", "want"), [
    ("A heat scan of POI 2, and after it a photo of POI 2.", {T2: [], V2: [T2]}),
    ("Photograph POI 1 and after it the heat scan.", {V1: [], T1: [V1]}),
    # "after it" before a verb is the work of the place said before
    ("Photograph POI 1 after it is heat-scanned.", {T1: [], V1: [T1]}),
])
def test_after_it_before_the_next_work_is_after_the_work_just_said(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_eo_is_the_visible_light_camera() -> None:
    assert read("EO camera on POI 2 and IR on POI 1.") == {V2: [], T1: []}
