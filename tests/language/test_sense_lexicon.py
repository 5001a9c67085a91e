"""Sense words by concept: heat (temperature, warmth, IR) and appearance (looks, eyes, a vision
model), as modifiers, nouns and verbs; the part of a reading said ("the skin temperature"); a
"dual" inspection; senses in apposition to every sense; hyphenated sense words kept whole."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.language.offline.senses import modifier_words
from fleet.model import load_team
from tests.language.houses import TEAMS

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
V1, T1, V2, T2 = "visual_poi_1", "thermal_poi_1", "visual_poi_2", "thermal_poi_2"


def tasks(text: str) -> set[str]:
    return {t["id"] for t in build_mission(text, CROSS_TEAM).task_graph}


@pytest.mark.parametrize(("text", "want"), [
    ("Record the appearance of POI 1 and the warmth of POI 2.", {V1, T2}),
    ("Temperature and appearance for both POIs.", {T1, T2, V1, V2}),
    ("An eyes-on check of POI 2, please.", {V2}),
    ("A heat check and a camera-based check of POI 1.", {T1, V1}),
    ("Eyeball POI 1 for me.", {V1}),
    ("Send the VQA camera to POI 2.", {V2}),
    ("Take the skin temperature of POI 1 with the infrared camera.", {T1}),
    ("Record the outer appearance of POI 2.", {V2}),
    ("A dual check of POI 1 (thermal plus visual).", {T1, V1}),
    ("Using both of the team's modalities, thermal and colour, inspect POI 2.", {T2, V2}),
    ("With both modality, examine POI 1.", {T1, V1}),
    # quantifiers: "exactly" before a number, "anywhere" under a negation
    ("POI 2 gets precisely one thermal scan.", {T2}),
    ("Photograph both POIs; thermal imaging is not wanted anywhere.", {V1, V2}),
    ("Only one task: a photo of POI 2.", {V2}),
    ("A thermal scan of the complete set of POIs.", {T1, T2}),
    ("Photograph the points of interest (there are two of them).", {V1, V2}),
    ("Photograph POI 1, and that's the entire job.", {V1}),
    # a question as the work: how hot (thermal), what it looks like (visual), of the places between
    ("Let us know how warm POI 1 is.", {T1}),
    ("Show me what POI 1 and POI 2 look like, and have the IR robot check them too.", {V1, V2, T1, T2}),
    ("Photograph POI 2 and find out how hot it gets.", {V2, T2}),
    ("The RGB robot should find out how the two POIs look.", {V1, V2}),
])
def test_sense_words_by_concept(text: str, want: set[str]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize("text", [
    "Inspect the surface of POI 1.",  # a surface with no sense said: which sensor?
    "Dual POI 1 and POI 2.",  # "dual" names no work of its own
    "Take thermal images anywhere.",  # any one place, or all of them?
    "Tell us how POI 1 is doing.",  # a question of no sense
    "Report how POI 1 looks.",  # a report of it, or a look at it?
    "Just one thing: a photo and a thermal scan of POI 2.",  # one thing said, two read
    "Photograph the POIs (there are three).",  # the team has two
])
def test_a_qualifier_without_its_sense_word_is_not_read(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, CROSS_TEAM)


def test_hyphenated_sense_words_stay_whole() -> None:
    assert modifier_words("eyes-on") == ["eyes-on"]
    assert modifier_words("IR/visible-light".lower()) == ["ir", "visible-light"]
    assert modifier_words("thermal-rgb") == ["thermal", "rgb"]


@pytest.mark.parametrize(("text", "want"), [
    ("could u take the IR camera to POI 2", {T2}),
    ("pls send ur colour cam to POI 1 and ur heat cam to POI 1 too", {V1, T1}),
])
def test_chat_spellings_of_you_carry_nothing(text: str, want: set[str]) -> None:
    assert tasks(text) == want
