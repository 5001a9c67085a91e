"""Orders said of a sense as a whole: "any", "either", "anywhere" and "anyone" on the later side of
"before" or "until" are every place and every robot, and a sense quantified as a whole with no place
said anywhere is its work at every point of interest."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused

VALL = {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}
TALL = {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


@pytest.mark.parametrize("text", [
    "Photograph both POIs before thermally scanning either.",
    "Both points of interest get a photo, and no heat scan of either may start until both photos are taken.",
    "The photos of the two POIs come before the thermal images of either.",
    "Visually check both POIs and thermally check both; the visual checks have to be done before the thermal work anywhere.",
    "Heat scans and photos at both POIs, the photos finished before any heat scan at any place.",
])
def test_either_and_anywhere_after_before_are_every_place(text: str) -> None:
    assert read(text) == VALL


@pytest.mark.parametrize("text", [
    "Photograph both POIs. Then thermally scan either.",
    "Photograph both POIs and thermally scan anywhere.",
])
def test_either_and_anywhere_said_positively_stay_unread(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize("text", [
    "Thermal and visual at both POIs; the heat scan of POI 2 must be over before anyone photographs either POI.",
    "Thermal and visual at both POIs; the heat scan of POI 2 is done before anybody takes any photo anywhere.",
])
def test_anyone_on_the_later_side_of_an_order_is_whoever_does_the_work(text: str) -> None:
    assert read(text) == {T2: [], T1: [], V1: [T2], V2: [T2]}


@pytest.mark.parametrize(("text", "want"), [
    ("every thermal job first, and the visual ones after", TALL),
    ("All the photos before any heat scan.", VALL),
    ("No heat imaging until all visual work is done; one robot per point at a time.", VALL),
])
def test_a_whole_sense_ordered_with_no_place_said_is_every_point(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "thermal first, then visual",  # no quantifier: which places is not said
    "Photograph it, then do all the thermal work.",
])
def test_work_with_no_place_and_no_whole_sense_is_still_asked_where(text: str) -> None:
    assert refused(text)
