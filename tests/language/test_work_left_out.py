"""Work left out said as a resting instrument, a place with nothing at it, or work not authorised,
planned or expected, or left out of the request it names."""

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


def test_work_left_out_of_the_request_it_names() -> None:
    assert read("Photograph both POIs. Thermal imaging is not needed for this request.") == {V1: [], V2: []}
    assert read("Photograph POI 1. No work at POI 2 is authorised under this order.") == {V1: []}


def test_a_later_only_beside_a_place_left_out_narrows_the_work() -> None:
    assert read("Heat-scan both POIs. Just POI 2, nothing at POI 1.") == {T2: []}
