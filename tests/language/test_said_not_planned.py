"""What an instruction says that the plan cannot carry is reported, never read as something else:
a correction of what was just said, and a number of robots to use."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize("text", [
    "Photograph POI 2, actually POI 1.",
    "Heat scan of the first POI - no wait, the second.",
    "Thermal at POI 1; correction: POI 2.",
    "A photo of POI 1, or rather a thermal image.",
    "Photograph both POIs (make that POI 1 only).",
])
def test_a_correction_is_reported(text: str) -> None:
    assert refused(text)


def test_actually_as_an_intensifier_is_read() -> None:
    assert read("I actually need a thermal scan of POI 2.") == {T2: []}
    assert read("Photograph POI 1, actually.") == {V1: []}


@pytest.mark.parametrize("text", [
    "Inspect both POIs visually and thermally. Use one robot.",
    "Heat-scan POI 1 and POI 2 using just one of the dogs.",
    "Photograph the two POIs with a single unit.",
    "Send only one robot to photograph POI 1.",
])
def test_a_number_of_robots_to_use_is_reported(text: str) -> None:
    assert refused(text)


def test_one_robot_per_place_is_still_the_rule() -> None:
    got = read("Photograph and heat-scan both POIs with one robot per POI.")
    assert got == {V1: [], T1: [], V2: [], T2: []}


@pytest.mark.parametrize("text", [
    "Photograph both POIs. The robots may neer occupy a POI simultaneously.",
    "Photograph both POIs. Two robots shoud neer share a POI.",
])
def test_a_rule_with_a_slip_of_its_polarity_is_reported(text: str) -> None:
    # "neer" may be "never" or "need": the rule is reported, never read past the slip
    assert refused(text)


def test_a_robot_made_to_work_is_a_request_not_a_question() -> None:
    assert refused("Photograph POI 1, and have the other robot frobnicate it thermally.")
    assert read("Photograph POI 1, and have the other robot scan it thermally.") == {V1: [], T1: []}
