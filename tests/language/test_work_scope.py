"""The scope of the work: senses coordinated in a list, work ruled out after it was asked for,
numbers of tasks, and a robot kept out of the job."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize("text", [
    "POI 1: heat + photo.",
    "POI 1: thermal and a photo.",
    "At POI 1, a temperature reading plus a picture.",
])
def test_a_sense_noun_coordinated_with_a_sense_word_is_work_of_its_own(text: str) -> None:
    assert read(text) == {V1: [], T1: []}


@pytest.mark.parametrize("text", [
    "Film POI 1 thermally.",
    "Snap thermal images of POI 1.",
])
def test_a_sense_said_outright_still_overrides_the_verbs_own(text: str) -> None:
    assert read(text) == {T1: []}


@pytest.mark.parametrize("text", [
    "Heat-scan both POIs; no POI needs a picture; photograph POI 2.",
    "Photograph POI 1. Do not photograph POI 1.",
    "Skip all thermal work. Heat-scan POI 2 and photograph POI 1.",
])
def test_work_asked_for_by_name_and_ruled_out_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Inspect POI 1 and POI 2 in both ways. No photo of POI 2.", {V1: [], T1: [], T2: []}),
    ("Thermally inspect both POIs and photograph both. Don't photograph POI 1.", {T1: [], T2: [], V2: []}),
])
def test_a_negation_taking_part_of_the_work_out_is_read(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Take exactly two photos of POI 1.",
    "I want two pictures of the second POI.",
])
def test_a_number_of_tasks_a_frame_cannot_hold_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Take two photos of the POIs.", {V1: [], V2: []}),
    ("Run two inspections of POI 2.", {V2: [], T2: []}),
])
def test_a_number_of_tasks_that_agrees_is_read(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Scan POI 1 and POI 2 with the FLIR. Leave the RGB unit at home.",
    "Spot-IR, check both POIs. Spot-RGB stays home today.",
    "Thermal scans of both POIs. Don't send the RGB robot.",
    "Thermal scans of both POIs. Do not use Spot-RGB.",
    "Inspect both POIs in both ways. Keep Spot-RGB at the base.",
    "Thermally check POI 1 and POI 2; the RGB dog can sit this one out.",
])
def test_a_robot_kept_out_of_the_job_is_no_work_in_its_senses_and_no_trip(text: str) -> None:
    assert read(text) == {T1: [], T2: []}


@pytest.mark.parametrize("text", [
    "Spot-RGB stays home today. Photograph POI 1.",
    "Leave the IR robot at home and heat-scan POI 2.",
])
def test_a_robot_kept_out_whose_work_is_asked_for_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("POI 1: heat scan and photo. POI 2: skip.", {T1: [], V1: []}),
    ("The near point: a photo. The far point - nothing.", {V1: []}),
    ("Photograph both POIs. POI 2: nothing.", {V1: []}),
])
def test_a_label_with_nothing_or_skip_after_it_is_no_work_there(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("I don't care about pictures of POI 1; I need the temperature of both POIs.", {T1: [], T2: []}),
    ("Heat-scan both POIs and photograph both. We do not care for a photo of POI 2.", {T1: [], T2: [], V1: []}),
])
def test_not_caring_about_work_takes_it_out(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Just one reading in total: a heat reading at POI 2.", {T2: []}),
    ("Two readings altogether: a photo of POI 1 and a heat scan of POI 2.", {V1: [], T2: []}),
])
def test_a_count_label_of_readings_is_checked_and_read(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_count_label_that_disagrees_is_refused() -> None:
    assert refused("Two readings in total: a photo of POI 1.")
