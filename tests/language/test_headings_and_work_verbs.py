"""Headings, announcements and chatter around a request that carry no work (a document's name as a
sentence, "Nothing fancy:", a radio roll call, the time at hand, the rules announced before they are
said), and work said with verbs of its own ("hit it with", "has cleared it", "be taken after",
"touches", "done with its scan", "care about"). Words that could carry work stay read or reported."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import read as tasks
from tests.language.test_frame_meaning import refused
from tests.language.test_leapfrog_reading import _alternating, _reading

T1, T2, V1, V2 = "thermal_poi_1", "thermal_poi_2", "visual_poi_1", "visual_poi_2"


@pytest.mark.parametrize("text", [
    "Safety briefing. Thermal scan of poi_2.",
    "Run sheet for this afternoon. Thermal scan of poi_2.",
    "Nothing fancy: a thermal scan of poi_2.",
    "Just a short one for today: thermal scan of poi_2.",
    "Please note the steps: thermal scan of poi_2.",
    "New users, a thermal scan of poi_2 please.",
    "Thermal unit, visual unit, do you copy? A thermal scan of poi_2.",
    "We have about twenty minutes. A thermal scan of poi_2.",
    "So, we've only got an hour - a thermal scan of poi_2.",
    "There is one rule, and here is why: never two robots at a point. Thermal scan of poi_2.",
    "A thermal scan of poi_2 and a photo of it; they're both important.",
    "During phase 3, the robots take a heat image of poi_2.",
])
def test_headings_and_chatter_carry_no_work(text: str) -> None:
    assert set(tasks(text)) - {V2} == {T2}


def test_the_rule_announced_is_still_read() -> None:
    graph = tasks("There are two rules: thermal before visual at poi_1, and never two robots at a point. Both sensors at poi_1.")
    assert graph == {T1: [], V1: [T1]}


@pytest.mark.parametrize(("text", "span"), [
    # a heading that names a place is no heading
    ("Checklist for poi_1. Thermal scan of poi_2.", "Checklist"),
    # phases in turn are an order (read by their labels, or reported)
    ("In phase 1, thermal at poi_1. In phase 2, a photo of poi_2.", "phase 1"),
    # the time of an event, not the time at hand
    ("The visitors come at four. Thermal scan of poi_2.", "four"),
])
def test_a_heading_or_time_with_more_in_it_is_reported(text: str, span: str) -> None:
    assert any(span.lower() in s.lower() for s in refused(text))


def test_a_robot_letter_that_is_no_word_counts_in_lower_case() -> None:
    assert _reading("leapfrog 6 m in 3 m hops, b goes first") == (_alternating("spot_b", 3, 2), True)


def test_a_recipe_yield_of_the_team_is_the_advance_for_it() -> None:
    assert _reading("Leapfrog, serves two robots. 6 m in 3 m hops, spot_a first.") == (_alternating("spot_a", 3, 2), True)


def test_a_leapfrog_announced_by_radio_is_read() -> None:
    assert _reading("Stand by for leapfrog. 8 m in 4 m bounds, spot_b first.") == (_alternating("spot_b", 4, 2), True)


@pytest.mark.parametrize(("text", "expected"), [
    ("Hit poi_2 with the thermal camera, then the visual one.", {T2: [], V2: [T2]}),
    ("Thermal at poi_1. The visual robot goes there once the thermal robot has cleared it.", {T1: [], V1: [T1]}),
    ("poi_2 gets a thermal scan and a photo, which must be taken only after the scan.", {T2: [], V2: [T2]}),
    # (the work said before "before" is the later place's too, as in "both sensors at poi_1 before poi_2")
    ("Both sensors at poi_1 before anybody touches poi_2.", {T1: [], V1: [], T2: [T1, V1], V2: [T1, V1]}),
    ("Thermal at poi_1 and a photo of poi_2; no one touches poi_2 until poi_1 is done.", {T1: [], V2: [T1]}),
    ("The thermal robot scans poi_2. When it is finished with its reading, the visual robot photographs poi_2.", {T2: [], V2: [T2]}),
    ("Thermal of poi_1 and poi_2, and a photo of poi_2 once the thermal stage there is over.", {T1: [], T2: [], V2: [T2]}),
    ("Thermal of poi_1 and poi_2; the photo of poi_2 comes only after the thermal step at poi_2.", {T1: [], T2: [], V2: [T2]}),
    ("Both sensors at both points; at poi_1 thermal first, at poi_2 nothing is fixed.",
     {T1: [], V1: [T1], T2: [], V2: []}),
])
def test_work_said_with_verbs_of_its_own(text: str, expected: dict[str, list[str]]) -> None:
    assert tasks(text) == expected


@pytest.mark.parametrize(("text", "expected"), [
    ("We only care about poi_1 this time. Thermal then visual.", {T1: [], V1: [T1]}),
    ("poi_2 is the one I care about. A photo of it, please.", {V2: []}),
    ("A photo of poi_1 and a photo of poi_2. The heat robot isn't needed, it can stay at home.", {V1: [], V2: []}),
    ("Thermal of poi_1, after that visual of poi_1. Just this much.", {T1: [], V1: [T1]}),
])
def test_what_the_speaker_cares_about_is_the_work(text: str, expected: dict[str, list[str]]) -> None:
    assert tasks(text) == expected
