"""A trip or a place said before a colon or a dash labels every item of the list after it, up to the
end of its sentence or the next such label, and never the sentences after it: "Go to POI 1: a photo
and a heat scan"; work said after a trip in its sentence is done there."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize("text", [
    "Go to POI 1: a photo and a heat scan.",
    "Head to POI 1: heat scan, photo.",
    "Travel to POI 1 - photo and heat scan.",
    "Visit POI 1 — a heat scan and a colour picture.",
    "At POI 1: a photo and a heat scan.",
])
def test_every_conjunct_after_the_colon_is_at_the_place(text: str) -> None:
    assert read(text) == {V1: [], T1: []}


@pytest.mark.parametrize("text", [
    "Go to POI 2: a photo and a heat scan. Head to POI 1: a heat scan and a photo.",
    "Take a photo of POI 1. Drive to POI 2: heat scan and photo. Heat-scan POI 1 as well.",
    "Visit POI 2 - photo, heat scan. At POI 1 - heat scan, photo.",
])
def test_each_sentence_keeps_its_own_place(text: str) -> None:
    assert read(text) == {V1: [], T1: [], V2: [], T2: []}


@pytest.mark.parametrize("text", [
    "Photograph POI 1. Travel to POI 2: heat scan and photo.",
    "Heat-scan POI 1. Proceed to POI 2 - photo plus heat scan.",
])
def test_the_sense_said_in_the_sentence_before_does_not_pull_the_work_back(text: str) -> None:
    assert set(read(text)) == ({V1, T2, V2} if text.startswith("Photograph") else {T1, T2, V2})


def test_one_conjunct_after_the_colon() -> None:
    assert read("Go to POI 2: a heat scan. Go to POI 1: a photo.") == {T2: [], V1: []}


def test_a_conjunct_naming_its_own_place_keeps_it() -> None:
    assert read("Go to POI 1: a heat scan, and a photo of POI 2.") == {T1: [], V2: []}


def test_then_inside_each_sentence_orders_that_place_only() -> None:
    assert read("Head to POI 1: heat scan, then photo. Head to POI 2: photo, then heat scan.") == {
        T1: [], V1: [T1], V2: [], T2: [V2]}
    assert read("Go to POI 2: first a photo, then a heat scan. Go to POI 1: first a heat scan, then a photo.") == {
        V2: [], T2: [V2], T1: [], V1: [T1]}


def test_three_items_with_then_between() -> None:
    assert read("Proceed to POI 2: a photo, then a heat scan, then a heat scan of POI 1.") == {V2: [], T2: [V2], T1: [T2]}


def test_a_second_label_in_the_sentence_takes_over_from_the_first() -> None:
    assert read("Go to POI 2: a photo and a heat scan, then go to POI 1: a heat scan.") == {V2: [], T2: [], T1: [T2, V2]}
    assert read("POI 1 - photo, then POI 2 - heat scan and photo.") == {V1: [], T2: [V1], V2: [V1]}


def test_two_trips_in_turn_label_the_list_together() -> None:
    assert read("Visit POI 2 then POI 1: heat scan and photo.") == {T2: [], V2: [], T1: [T2, V2], V1: [T2, V2]}


def test_work_said_after_a_trip_is_done_there() -> None:
    assert read("Go to POI 2 and take a photo and a heat scan. Go to POI 1 and take a photo.") == {V2: [], T2: [], V1: []}
    assert read("Photograph POI 2. Visit POI 1 for a photo.") == {V2: [], V1: []}


def test_a_trip_label_to_an_unknown_place_is_refused() -> None:
    assert "POI 7" in refused("Go to POI 7: heat scan, then photo.")


def test_a_trip_label_to_an_unnamed_one_of_them_is_refused() -> None:
    assert refused("Head to one of them: heat scan and photo.")
