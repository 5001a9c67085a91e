"""Counts of the whole job ("all four checks", "(2 POIs x 2 sensors)", "those two only"): checked
against the work read and refused when they disagree; said with no work of their own, every sense
at every point of interest when that is the number said."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, refused
from tests.language.test_frame_meaning import read as tasks

EVERY = {V1: [], T1: [], V2: [], T2: []}


@pytest.mark.parametrize("text", [
    "Please run all 4 scans.",
    "We need all four measurements today.",
    "The four checks (two points by two modalities).",
    "Everything: 2 points x 2 cameras.",
])
def test_a_count_alone_is_every_sense_at_every_place(text: str) -> None:
    assert tasks(text) == EVERY


def test_a_count_alone_keeps_the_order_said_after_it() -> None:
    assert tasks("Run all four scans. Photograph poi_2 only after its heat image.") == {V1: [], T1: [], T2: [], V2: [T2]}


def test_a_parenthesis_after_the_count_is_its_list() -> None:
    assert tasks("The four measurements (heat and colour at poi_1 and at poi_2).") == EVERY
    assert tasks("These two checks (a heat image of POI 2 and a photo of POI 2).") == {T2: [], V2: []}


@pytest.mark.parametrize("text", [
    "All three scans.",  # two senses at two places are four, not three
    "Please run all 4 scans (heat images of POI 1 and POI 2).",
    "The four checks (two points by two modalities). Skip the photo of POI 2.",
    "Heat image of poi_1, photo of poi_2 -- those three only.",
    "Everything: 3 points x 2 cameras.",
])
def test_a_count_that_disagrees_is_refused(text: str) -> None:
    assert refused(text)


def test_those_two_only_counts_the_work_said_before() -> None:
    assert tasks("Heat image of poi_1, photo of poi_2 -- just those two.") == {T1: [], V2: []}
    assert tasks("Heat image of poi_1 and photo of poi_2; only these two.") == {T1: [], V2: []}


def test_a_number_of_a_place_in_a_parenthesis_is_no_list_number() -> None:
    assert tasks("Heat images (at POI 1 and at POI 2)") == {T1: [], T2: []}


@pytest.mark.parametrize(("text", "want"), [
    ("Take heat images of just one point, poi_2, please.", {T2: []}),
    ("Photograph exactly two places (poi_1 and poi_2).", {V1: [], V2: []}),
])
def test_a_count_of_places_with_their_names_reads_as_those_places(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


def test_a_count_of_places_that_disagrees_with_their_names_is_refused() -> None:
    assert refused("Take heat images of just one point, poi_1 and poi_2.")
    assert refused("Photograph two places (poi_2).")


@pytest.mark.parametrize("text", [
    "Neither point needs a heat image; photograph both.",
    "No point of interest gets a thermal pass. Photos of both, please.",
])
def test_a_negated_singular_place_is_every_place_left_out(text: str) -> None:
    assert tasks(text) == {V1: [], V2: []}


def test_a_negated_singular_place_against_work_said_there_is_refused() -> None:
    assert refused("Photograph both points. Neither point needs a photo.")


@pytest.mark.parametrize(("text", "want"), [
    # a number word after a POI's figure counts the work that follows, it names no second POI
    ("Thermal at POI 1, one photo at POI 2.", {T1: [], V2: []}),
    ("Both sensors at POI 1, one photo at POI 2.", {V1: [], T1: [], V2: []}),
    ("Photograph POI 2, one heat scan of POI 1 too.", {V2: [], T1: []}),
])
def test_a_number_word_after_a_poi_figure_is_no_poi(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph POIs 1 and 2.", {V1: [], V2: []}),
    ("Heat-scan points of interest one and two.", {T1: [], T2: []}),
])
def test_lists_of_poi_numbers_still_read(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("All four readings: heat and colour at poi_1, heat and colour at poi_2.", EVERY),
    ("Two points, two modalities, four checks altogether.", EVERY),
    ("Three readings in total: heat at both points and a photo of poi_1.", {T1: [], T2: [], V1: []}),
    ("A single photo of poi_2.", {V2: []}),
    ("Just one heat scan, at poi_1.", {T1: []}),
    ("One task only: a photo of poi_1.", {V1: []}),
])
def test_a_count_of_the_whole_job_or_of_one_task_that_agrees_is_read(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize("text", [
    "Four scans in total: heat at both points.",
    "All four readings: heat at poi_1 and poi_2.",
    "A single photo of both points.",
    "Take just one thermal image of every point.",
])
def test_a_count_of_the_whole_job_or_of_one_task_that_disagrees_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Three heat images (one per point) would be too many; two heat images, one at each site.", None),
    ("Two photos, one per point of interest.", {V1: [], V2: []}),
    ("A couple of heat readings (one at each of the two sites) and a pair of visual checks, one for each POI.", EVERY),
    ("Two thermal readings, one at each site.", {T1: [], T2: []}),
])
def test_work_spread_one_at_each_place_is_counted_over_all_of_them(text: str, want: dict[str, list[str]] | None) -> None:
    if want is None:
        assert refused(text)
    else:
        assert tasks(text) == want


@pytest.mark.parametrize("text", [
    "Three heat scans, one per point.",  # three said, two points
    "Two photos, one per POI at a time.",  # a rule's words after it: not a spread
])
def test_a_spread_that_disagrees_or_is_a_rule_is_not_read_as_a_spread(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize("text", [
    "each point x each sensor",
    "All POIs times all modalities, please.",
    "2 points x 2 cameras = 4 checks.",
])
def test_a_product_of_every_place_and_sense_is_every_task(text: str) -> None:
    assert tasks(text) == EVERY


@pytest.mark.parametrize("text", [
    "2 points x 2 cameras = 3 checks.",
    "Photograph both points, every POI x every modality.",
])
def test_a_product_that_disagrees_with_the_work_is_refused(text: str) -> None:
    assert refused(text)
