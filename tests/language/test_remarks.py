"""Remarks that carry no work (the weather, a battery, the urgency, a ticket, a priority) are left
out of the reading; a clause that names anything the domain gives meaning to is still read or
reported."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_frame_meaning import CROSS_TEAM, LEAP_TEAM, refused
from tests.language.test_frame_meaning import read as tasks


@pytest.mark.parametrize("text", [
    "Take a heat image of poi_1 and of poi_2. Skies are clear, battery is full, take your time.",
    "Case 88-B: heat images of both points. Ground looks wet; there is no hurry.",
    "Heat images of both points, please. Priority: routine. Ref 2291.",
    "thx, heat images of both points. Comms good, wind calm.",
])
def test_a_remark_of_its_own_clause_is_no_work(text: str) -> None:
    assert tasks(text) == {"thermal_poi_1": [], "thermal_poi_2": []}


def test_a_remark_beside_a_rule_leaves_the_rule() -> None:
    text = "No hurry, but two robots may never share a point. Heat and colour images of poi_2."
    mission = build_mission(text, CROSS_TEAM)
    assert dict(mission.mission.resources) == {"poi_2": 1}, "the one-robot rule was dropped"


@pytest.mark.parametrize(("text", "span"), [
    # a place said with the remark: the remark is no longer a clause of its own
    ("Heat images of both points, no hurry at poi_2.", "hurry"),
    # an unknown noun could be a place: never a remark
    ("Heat images of both points. The red crate is fine.", "red crate is fine"),
    ("Heat images of both points. Wind low near poi_1.", "Wind low"),
])
def test_a_clause_with_more_than_a_remark_is_reported(text: str, span: str) -> None:
    assert any(span in s for s in refused(text))


def test_chat_spellings_are_courtesy() -> None:
    assert tasks("could u get heat images of both points pls") == {"thermal_poi_1": [], "thermal_poi_2": []}
    assert tasks("u must not photograph poi_1 or poi_2; heat images of both points") == {"thermal_poi_1": [], "thermal_poi_2": []}


@pytest.mark.parametrize("text", [
    "Our task this afternoon is: heat images of both points.",
    "Now, the plan: heat images of both points.",
])
def test_a_heading_that_announces_the_job_says_nothing(text: str) -> None:
    assert tasks(text) == {"thermal_poi_1": [], "thermal_poi_2": []}


def test_a_remark_in_an_advance_carries_no_work() -> None:
    plain = build_mission("Leapfrog the two robots to 8 m, 4 m per bound.", LEAP_TEAM).task_graph
    assert build_mission("Leapfrog the two robots to 8 m, 4 m per bound. Skies are clear, no hurry.", LEAP_TEAM).task_graph == plain
    assert build_mission("Leapfrog the two robots to 8 m, 4 m per bound, ground is dry, no hurry.", LEAP_TEAM).task_graph == plain
    with pytest.raises(PartialReading):
        build_mission("Leapfrog the two robots to 8 m, 4 m per bound. Terrain is fine past 6 m.", LEAP_TEAM)


@pytest.mark.parametrize("text", [
    "Supervisor here. Heat images of both points.",
    "This is base control speaking; heat images of both points.",
    "As the field engineer, I need heat images of both points.",
])
def test_who_speaks_says_nothing_of_the_job(text: str) -> None:
    assert tasks(text) == {"thermal_poi_1": [], "thermal_poi_2": []}


def test_what_a_speaker_says_is_still_read() -> None:
    text = "Our safety officer said: a POI holds one robot at a time. Heat and colour images of poi_1."
    assert dict(build_mission(text, CROSS_TEAM).mission.resources) == {"poi_1": 1}
    assert any("Operator" in s for s in refused("Heat images of both points. Operator here at POI 2."))


@pytest.mark.parametrize("text", [
    "Two items: (a) heat image of poi_1, (b) photo of poi_2.",
    "(a) heat image of poi_1 (b) photograph poi_2",
    "(i) heat image of poi_1 (ii) photo of poi_2",
])
def test_a_letter_in_parentheses_is_a_list_label(text: str) -> None:
    assert tasks(text) == {"thermal_poi_1": [], "visual_poi_2": []}


HEAT_BOTH = {"thermal_poi_1": [], "thermal_poi_2": []}


def remarks(text: str) -> list[str]:
    """The remarks a reading reports (the reading must be accepted)."""
    return [w for w in build_mission(text, CROSS_TEAM).warnings if w.startswith("a remark")]


@pytest.mark.parametrize("question", [
    "Do they usually get this hot?",
    "By the way, how far away is the charging dock?",
    "What's the top speed of these things?",
    "And how long will it all take, roughly?",
    "Is the floor in there slippery?",
    "could you let me know later how warm it was in the hall?",
    "May I take pictures from behind the rope?",
    "Are the logs kept anywhere we can look at them?",
])
def test_a_question_for_information_is_a_remark_not_work(question: str) -> None:
    text = "Take heat images of both points. " + question
    assert tasks(text) == HEAT_BOTH
    assert len(remarks(text)) == 1


@pytest.mark.parametrize(("text", "want"), [
    # a request put as a question stays a request
    ("Could the infrared robot look at poi_2?", {"thermal_poi_2": []}),
    ("Can you get heat images of both points?", HEAT_BOTH),
])
def test_a_request_put_as_a_question_is_read_as_the_request(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want
    assert remarks(text) == []


@pytest.mark.parametrize(("text", "span"), [
    # a question that holds an order, a rule, a place by number or asking for work is never dropped
    ("Take heat images of both points. Is the first one done before the other?", "before"),
    ("Take heat images of both points. Are they allowed to stand together?", "together"),
    ("Take heat images of both points. How long do they take to walk to poi_2?", "How long"),
])
def test_a_question_that_could_change_the_work_is_reported(text: str, span: str) -> None:
    assert any(span in s for s in refused(text))


@pytest.mark.parametrize("text", [
    "Technician from the workshop downstairs here, heat images of both points please.",
    "Hello, I'm a student from the robotics club; heat images of both points.",
    "We are making a short film about the project, so heat images of both points.",
    "We're evaluating your scheduler, heat images of both points.",
    "For our newsletter: heat images of both points.",
    "Dear team, heat images of both points. Many thanks again!",
    "Heat images of both points. Kind regards, Ana Lima",
    "Run sheet for this test: heat images of both points.",
])
def test_who_speaks_and_why_is_a_remark(text: str) -> None:
    assert tasks(text) == HEAT_BOTH
    assert remarks(text)


def test_what_someone_was_told_is_still_read() -> None:
    text = "Heat and colour images of poi_1. My colleague told me the robots must never share a point."
    assert dict(build_mission(text, CROSS_TEAM).mission.resources) == {"poi_1": 1}
    assert any("told" in r for r in remarks(text))
    # what was said can still be unread: it is reported, not hidden behind the attribution
    assert any("purple" in s for s in refused("Heat images of both points. I heard the purple one is slow."))


def test_background_that_names_work_or_places_is_not_a_remark() -> None:
    assert any("writing" in s for s in refused("I'm writing a report on POI 2. Heat images of both points."))


@pytest.mark.parametrize("text", [
    "Heat images of both points, one robot per POI at a time, because the floor there is slippery and they might slide into each other.",
    "Photograph poi_1 and then take a heat image of it, so the other robot's warmth doesn't spoil the picture.",
    "Heat image of poi_1 before its photo, otherwise the comparison means nothing.",
])
def test_a_reason_given_with_a_rule_or_an_order_is_a_remark(text: str) -> None:
    build_mission(text, CROSS_TEAM)  # accepted
    assert any(r.startswith(("a remark, no task: 'because", "a remark, no task: 'so", "a remark, no task: \"so", "a remark, no task: 'otherwise"))
               for r in remarks(text))


@pytest.mark.parametrize(("text", "span"), [
    # a reason that asks for work, names a place, an order, or what a robot cannot do is never a remark
    ("Heat images of both points, one robot at a time, so the infrared robot does the near one.", "does"),
    ("Photograph poi_1 and then take a heat image of it, because poi_2 is done already.", "because"),
    ("Heat images of both points, one robot at a time, because the thermal camera is broken.", "broken"),
    ("Photograph poi_1 and then heat-image it, since the colour robot goes second.", "second"),
    # a reason without a rule or an order to go with
    ("Heat images of both points, because the owner likes them.", "owner"),
])
def test_a_reason_that_could_change_the_work_is_never_a_remark(text: str, span: str) -> None:
    try:
        said = remarks(text)
    except PartialReading:
        return  # reported
    assert not any(span in r for r in said)


@pytest.mark.parametrize("text", [
    # framing of the request and talk about the request itself
    "Hello, I'm a visitor from the museum, my guide said I can submit a request here, so what we'd like to see is heat images of both points.",
    "We'd like a rerun of your demo: heat images of both points.",
    "Okay so the idea for our newsletter: heat images of both points.",
    "Hi folks, a quick question: heat images of both points.",
    "Heat images of both points. Colour images are out of scope, we'll do those next week.",
    "Heat images of both points, which is exactly why we're here.",
])
def test_framing_of_the_request_is_a_remark(text: str) -> None:
    assert tasks(text) == HEAT_BOTH
    assert remarks(text)


def test_a_reason_that_names_a_robot_is_never_a_remark() -> None:
    assert any("since" in s for s in refused("Leapfrog 12 m in 4 m hops, spot_b first since spot_a is heavier.", LEAP_TEAM))


@pytest.mark.parametrize("text", [
    "For Friday's demo we need heat images of both points, if that's okay.",
    "Heat images of both points, if you don't mind. Many thanks, Prof. Ng",
    "We would also ask for heat images of both points.",
])
def test_when_the_run_is_and_courtesy_are_remarks(text: str) -> None:
    assert tasks(text) == HEAT_BOTH
    assert remarks(text)


def test_conditions_said_together_are_remarks() -> None:
    assert tasks("Heat images of both points. The ground is wet and the wind is strong, so no special precautions are needed.") == HEAT_BOTH
    # the team's bucket of ice makes "the ice" a place; what is said of it is still no remark
    assert any("thin" in s for s in refused("Heat images of both points. The ground is wet and the ice is thin."))


def test_a_lead_may_follow_another() -> None:
    text = "I'm making a film about the lab, and my boss said tonight's job is heat images of both points."
    assert tasks(text) == HEAT_BOTH
    assert len(remarks(text)) == 3


HEAT = {"thermal_poi_1": [], "thermal_poi_2": []}


@pytest.mark.parametrize("text", [
    # a charge level (the number belongs to the battery), the weather forecast, where the run is set up
    "Battery at 75%, comms good. Heat images of both points.",
    "Heat images of both points. The forecast is expected to be dry, so we'll set up outside.",
    "It's snowing out there, good thing we're indoors. Heat images of both points.",
    # a radio call, a one-word sign-off with a name
    "This is control. Heat images of both points.",
    "Heat images of both points.\n\nBest, Ana",
    # what the run is, and who watches or who said so
    "Tomorrow's session is a heat survey of both points.",
    "My niece says we need heat images of both points.",
    "My grandson would love to watch the robots take heat images of both points.",
])
def test_the_user_s_own_words_around_the_request(text: str) -> None:
    assert tasks(text) == HEAT


@pytest.mark.parametrize(("text", "span"), [
    # a number after a topic that is no battery is never a remark
    ("Heat images of both points. Wind at 20.", "Wind at 20"),
    # a number of the work beside the battery keeps the clause unread
    ("Heat images of both points, battery at 90 at poi_2.", "battery"),
    # a person who does the work is no watcher
    ("My nephew will photograph POI 1. Heat images of both points.", "nephew"),
])
def test_words_around_the_request_that_could_mean_something_are_reported(text: str, span: str) -> None:
    assert any(span in s for s in refused(text))


@pytest.mark.parametrize("text", [
    "My kid wants to see the robots take turns down the lane, 4 m per turn, spot_a first.",
    "The first demo is the leapfrog: 4 m hops to the end of the lane, spot_a first.",
])
def test_who_watches_the_advance_or_which_trial_it_is(text: str) -> None:
    assert build_mission(text, LEAP_TEAM).task_graph == build_mission(
        "Take turns down the lane, 4 m per turn, spot_a first.", LEAP_TEAM).task_graph


@pytest.mark.parametrize("text", [
    "Yesterday the two dogs bumped into each other at the heat pad, which ruined the readings. Heat images of both points.",
    "Heat images of both points. In the previous trial the colour robot's shadow fell on the cone while the other one was measuring.",
])
def test_a_story_of_an_earlier_run_is_no_work(text: str) -> None:
    assert tasks(text) == HEAT


@pytest.mark.parametrize(("text", "span"), [
    # work left out then, an order then, or a request in the story: never a remark
    ("Heat images of both points. Last time they skipped poi_2.", "skipped"),
    ("Heat images of both points. Last time the IR robot went first.", "first"),
    ("Heat images of both points. Last time the robots collided, so please keep them apart.", "keep them apart"),
    # a story in the present tense is not of the past
    ("Heat images of both points. Last time is when the robots share a point.", "share"),
])
def test_a_story_that_could_bear_on_this_run_is_reported(text: str, span: str) -> None:
    assert any(span in s for s in refused(text))
