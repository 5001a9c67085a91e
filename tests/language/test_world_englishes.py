"""Particles and words of Filipino English and Nigerian Pidgin, and greetings of South African and
Australian English, are written out as the plain words they stand for, and each change is said."""

from __future__ import annotations

import pytest

from fleet.language.offline import spelling
from tests.language.test_frame_meaning import read as tasks

T1, T2, V1, V2 = "thermal_poi_1", "thermal_poi_2", "visual_poi_1", "visual_poi_2"


@pytest.mark.parametrize(("typed", "read_as"), [
    ("scan the bucket po", "scan the bucket please"),
    ("only the thermal lang", "only the thermal only"),
    ("Pero po, no photo", "But please, no photo"),
    ("pakiscan naman the cone", "please scan please the cone"),
    ("abeg, dem fit share one spot, no wahala", "please, them can share one spot, no problem"),
    ("e no matter", "it does not matter"),
    ("G'day mate", "Hello mate"),
    # Geordie, Cockney's dropped h and Trinidadian
    ("gan an' photograph it wiv the RGB", "go and photograph it with the RGB"),
    ("'ave the 'eat camera on it, don't matter 'oo", "have the heat camera on it, don't matter who"),
    ("dey can check de cone, allyuh", "they can check the cone, you all"),
])
def test_the_words_are_written_out_and_said(typed: str, read_as: str) -> None:
    text, changes = spelling.respell(typed)
    assert text == read_as
    assert changes


@pytest.mark.parametrize("english", ["it fits", "one robot fits at a time", "the pot of ice", "a poem", "the ave of oaks", "a gang"])
def test_english_words_that_look_alike_stay(english: str) -> None:
    assert spelling.respell(english)[0] == english


def test_a_filipino_english_request_is_read_with_its_particles() -> None:
    assert tasks("Hello po! Pakicheck po the cone with the heat camera lang, then photograph it po. Salamat!") == {
        T1: [], V1: [T1]}


def test_pidgin_permission_to_share_is_read() -> None:
    assert tasks("Abeg, scan the two points with the heat camera. The robots fit stand for one point together, no wahala.") == {
        T1: [], T2: []}


@pytest.mark.parametrize("text", [
    "Karibu! Photograph POI 1. Asante sana.",
    "Salaam. Photograph POI 1, please. JazakAllah.",
    "Photograph POI 1, ta.",
])
def test_greetings_and_thanks_of_other_englishes_are_remarks(text: str) -> None:
    assert tasks(text) == {V1: []}


def test_a_geordie_and_a_cockney_request_are_read() -> None:
    assert tasks("Gan an' check the cone wi' the heat camera, then 'ave a photo of it took wiv the normal one.") == {T1: [], V1: [T1]}
    assert tasks("The 'eat camera on de bucket first, then de picture of it.") == {T2: [], V2: [T2]}
