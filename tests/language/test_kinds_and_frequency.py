"""Kinds of work ("both kinds", "the heat type", "whatever sort of check it can do"), how often
("visit each point once", "twice: once per sense") and "one of the points" said without which."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, refused
from tests.language.test_frame_meaning import read as tasks

EVERY = {V1: [], T1: [], V2: [], T2: []}


@pytest.mark.parametrize("text", [
    "Look at poi_1 and poi_2, both types please.",
    "At both points, all sorts of readings.",
    "Characterise the two points of interest with both kinds of sensor.",
    "Every kind at every point.",
])
def test_both_kinds_is_every_sense(text: str) -> None:
    assert tasks(text) == EVERY


@pytest.mark.parametrize(("text", "want"), [
    ("For poi_2 I want the infrared type and the colour type.", {T2: [], V2: []}),
    ("poi_1: only the heat kind.", {T1: []}),
    ("Skip the photo sort at poi_1; scan both points thermally.", {T1: [], T2: []}),
])
def test_a_sense_before_kind_is_that_sense_of_work(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize("text", [
    "Send both robots to each point; each does whatever sort of check it is able to do.",
    "Every robot goes to both points and does the one type of scan it can.",
    "The two robots should survey both points, each in their own way.",
])
def test_each_robot_doing_its_own_kind_is_every_sense(text: str) -> None:
    assert tasks(text) == EVERY


def test_one_robot_doing_its_own_kind_is_its_sense() -> None:
    assert tasks("spot_rgb should carry out whichever inspection it can at poi_2.") == {V2: []}


@pytest.mark.parametrize("text", [
    "Inspect poi_1 with both kinds of robot.",  # kinds of robots are not senses
    "Photograph poi_2, the cheap kind of camera.",
])
def test_kinds_of_anything_else_are_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Each robot goes to each point once and uses its own camera.", EVERY),
    ("Use every sensor exactly once, at poi_1.", {V1: [], T1: []}),
    ("poi_2 should be checked twice: once with heat and once visually.", {T2: [], V2: []}),
    ("Visit each point once, then take heat images of them.", {T1: [], T2: []}),
])
def test_how_often_is_read_when_each_task_is_said_once(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


def test_once_as_a_connective_still_orders() -> None:
    assert tasks("Photograph poi_2 only once poi_1 has been thermally scanned.") == {T1: [], V2: [T1]}
    assert tasks("Scan poi_1 thermally and, once done, photograph it.") == {T1: [], V1: [T1]}


@pytest.mark.parametrize("text", [
    "Photograph poi_1 twice.",  # two photos of one place: the plan holds one
    "poi_2 should be checked twice: once with heat.",  # two said, one read
])
def test_a_count_of_times_the_reading_cannot_hold_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Just one of the points (poi_2) needs heat and colour readings.", {T2: [], V2: []}),
    ("Photograph one of our sites, poi_1, please.", {V1: []}),
])
def test_one_of_the_points_with_its_name_is_that_point(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize("text", [
    "Take heat images of one of the two points.",
    "I want one of the POIs photographed, not both.",
    "One of the sites (poi_1 or poi_2) needs a photo.",
])
def test_one_of_the_points_without_which_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Take heat images of the two flagged points.", {T1: [], T2: []}),
    ("Photograph each of the designated POIs.", {V1: [], V2: []}),
    ("Heat and colour at each of the two locations.", EVERY),
    ("Could the robots scan all the places thermally?", {T1: [], T2: []}),
])
def test_places_said_by_a_quantifier_with_a_word_that_singles_them_out(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize("text", [
    "Photograph each of the three locations.",  # the team has two points of interest
    "Take heat images of the two noisy points.",  # an unknown word about the places
])
def test_places_said_by_a_quantifier_that_do_not_fit_are_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("I need a temperature reading off poi_2.", {T2: []}),
    ("Grab colour images off both points.", {V1: [], V2: []}),
    ("Read the heat off the first point, no photos.", {T1: []}),
])
def test_a_reading_taken_off_a_place_is_taken_at_it(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize("text", [
    "Switch off the photos at poi_2.",  # not a reading's place
    "Photograph poi_1 and cross poi_2 off the list.",
])
def test_off_that_is_no_place_of_a_reading_is_refused(text: str) -> None:
    assert refused(text)
