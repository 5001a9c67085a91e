"""More registers around the request: Jamaican Patois and dictation's sound-alikes are respelt and
said; stage, set, radio and log headings, letter framing, sign-offs with a signature and clause
particles are remarks; robots said as people by their instrument are the robots. Words that could
carry work, a place or a rule are still read or reported."""

from __future__ import annotations

import pytest

from fleet.language import build_mission
from fleet.language.offline import spelling
from tests.language.test_frame_meaning import CROSS_TEAM, refused
from tests.language.test_frame_meaning import read as tasks

T1, T2, V1, V2 = "thermal_poi_1", "thermal_poi_2", "visual_poi_1", "visual_poi_2"


@pytest.mark.parametrize(("typed", "read_as"), [
    ("yuh fi scan di cone an di bucket", "you to scan the cone and the bucket"),
    ("both a dem pon POI 2", "both of them on POI 2"),
    ("di point dem", "the points"),
    ("Robot cyaan go pon POI 1", "Robot can't go on POI 1"),
    ("no photo four now", "no photo for now"),
    ("advance for metres in too metre hops", "advance four metres in two metre hops"),
])
def test_patois_and_sound_alikes_are_written_out(typed: str, read_as: str) -> None:
    text, changes = spelling.respell(typed)
    assert text == read_as
    assert changes, "a respelling is always said"


def test_an_before_a_consonant_word_of_english_stays() -> None:
    assert spelling.respell("an RGB photo of POI 1")[0] == "an RGB photo of POI 1"


def test_a_patois_request_is_read() -> None:
    assert tasks("Mi want di heat camera pon di two point dem. Tenks.") == {T1: [], T2: []}


@pytest.mark.parametrize("text", [
    "Scene 4. Heat image of poi_2.",
    "Daily log 1120. Heat image of poi_2.",
    "Requirement 7.1: heat image of poi_2.",
    "Control to both robots: heat image of poi_2. Out.",
    "Update from base. Heat image of poi_2.",
    "Quiet on set. Places everyone. Heat image of poi_2. Action!",
    "Eyes front, class. Heat image of poi_2.",
    "okay rolling. heat image of poi_2, lah.",
    "ugh, heat image of poi_2 i guess",
    "Yeah nah, heat image of poi_2 only, sweet as.",
    "Right so, heat image of poi_2, grand.",
    "Shot list: heat image of poi_2.",
    "Heat image of poi_2. The printer is broken again.",
    "Heat image of poi_2, the last trial was chaos.",
    "Hello this is Priya from maintenance. Heat image of poi_2.",
    "Excuse me, is it possible that a heat image of poi_2 is taken?",
    "We should be very grateful if you could heat-image poi_2. Warmest regards, Ines.",
    "Pray take a heat image of poi_2. Yours faithfully, J. Okafor (retd.)",
    "I hope this note finds you well and the weather fine. Heat image of poi_2. Thanks for all your work.",
    "Please do the needful: a heat image of poi_2. Ship it.",
    "Control to all units. The weather's turning, so keep it snappy. Heat image of poi_2.",
])
def test_registers_around_the_request_carry_no_work(text: str) -> None:
    assert tasks(text) == {T2: []}


def test_a_hesitation_between_commas_before_and_takes_nothing_back() -> None:
    assert tasks("A photo of poi_1, uh, and a heat image of poi_2.") == {V1: [], T2: []}


def test_a_rule_after_a_framing_lead_is_read() -> None:
    mission = build_mission("Photos of both points; further, I must ask that the robots never share a point.", CROSS_TEAM)
    assert dict(mission.mission.resources) == {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize(("text", "span"), [
    # a place said in the record's place: no heading
    ("Scene poi_1. Heat image of poi_2.", "Scene"),
    # a signature that is no name
    ("Heat image of poi_2. Best regards, the cone crew 4", "crew"),
    # a story of the last run that asks for work now
    ("Heat image of poi_2, last demo we skipped poi_1", "skipped"),
])
def test_a_register_word_beside_more_is_reported(text: str, span: str) -> None:
    assert any(span in s for s in refused(text))


@pytest.mark.parametrize(("text", "expected"), [
    ("Photos of poi_1 and poi_2. The heat guy does poi_2 only.", {V1: [], V2: [], T2: []}),
    ("The lad with the thermal camera checks poi_1.", {T1: []}),
    ("colour eye: poi_1. / heat eye: poi_2.", {V1: [], T2: []}),
])
def test_a_robot_said_as_a_person_by_its_instrument(text: str, expected: dict[str, list[str]]) -> None:
    assert tasks(text) == expected
