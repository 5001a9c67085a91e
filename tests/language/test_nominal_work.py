"""Nominal ways of asking for the work ("recon", "the realisation of", "undergo", spectra, a
report made up of the work listed), instruments said by the place they are for, and "EO"."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read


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


def test_an_instrument_for_a_place_described_by_its_warmth() -> None:
    assert read("Use the thermal camera for the warm one and the RGB camera for the cold one.") == {T1: [], V2: []}


def test_eo_is_the_visible_light_camera() -> None:
    assert read("EO camera on POI 2 and IR on POI 1.") == {V2: [], T1: []}
