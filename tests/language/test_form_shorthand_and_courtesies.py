"""Shorthand of a chart or a form ("obs", "req'd"), the plural of a sense noun ("the thermals"), a
form's empty field ("Remarks: nil"), an order said not to matter as a field or a clause, and
courtesies said around the request ("Thanks a bunch", "Kindly confirm"): each is read, or kept as a
remark, and never hides work, an order or a rule said beside it."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_frame_meaning import CROSS_TEAM, T1, T2, V1, V2, refused
from tests.language.test_frame_meaning import read as tasks

ALL = {V1: [], T1: [], V2: [], T2: []}


def warnings(text: str) -> list[str]:
    return list(build_mission(text, CROSS_TEAM).warnings)


@pytest.mark.parametrize(("text", "graph"), [
    ("IR obs of poi_2, then colour obs of poi_1.", {T2: [], V1: [T2]}),
    ("Bed 2: thermal obs. Bed 1: none.", None),
    ("POI 1: visual obs reqd; POI 2: thermal obs req'd.", {V1: [], T2: []}),
    ("Thermal obs. of both POIs, no visual obs.", {T1: [], T2: []}),
])
def test_chart_shorthand_is_written_out(text: str, graph: dict[str, list[str]] | None) -> None:
    if graph is None:  # "Bed 2": no place the team knows; the shorthand never hides it
        assert refused(text)
        return
    assert tasks(text) == graph
    assert any("'obs" in w for w in warnings(text))


@pytest.mark.parametrize(("text", "graph"), [
    # a chart's "due": the work wanted
    ("poi_2: IR obs due first, then colour obs due.", {T2: [], V2: [T2]}),
    ("A heat reading of POI 1 is due, and POI 2 is due for a photo.", {T1: [], V2: []}),
])
def test_work_said_due_is_asked_for(text: str, graph: dict[str, list[str]]) -> None:
    assert tasks(text) == graph


def test_due_to_is_a_reason_not_work() -> None:
    assert any("due to" in s for s in refused("Heat readings of both POIs, due to the frost."))


@pytest.mark.parametrize(("text", "graph"), [
    ("All the thermals first, then the visuals.", {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}),
    ("The thermals at poi_2 only.", {T2: []}),
    ("Photos of both POIs once the thermals of both are in.", {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}),
])
def test_the_thermals_are_thermal_readings(text: str, graph: dict[str, list[str]]) -> None:
    assert tasks(text) == graph


@pytest.mark.parametrize("text", [
    "Heat images of both POIs, photos of both.\nNotes: n/a",
    "Heat images of both POIs, photos of both. Remarks: nil.",
    "Heat images of both POIs, photos of both. Special instructions: (none)",
    "Heat images of both POIs, photos of both; AOB: -",
    # an order said not to matter, as a field or as a clause of a note
    "Heat images of both POIs, photos of both. Order: doesn't matter.",
    "Heat images of both POIs, photos of both. Sequence irrelevant.",
    "Heat images of both POIs, photos of both. Ordering of the sites: immaterial.",
    "Heat images of both POIs, photos of both. Sequence: n/a",
])
def test_an_empty_field_or_an_order_said_not_to_matter_adds_nothing(text: str) -> None:
    mission = build_mission(text, CROSS_TEAM)
    assert {t["id"]: sorted(t["dependencies"]) for t in mission.task_graph} == ALL  # (a refusal raises)


@pytest.mark.parametrize(("text", "span"), [
    # the field's value says more than "none": the rest is read or reported, never dropped
    ("Heat images of both POIs. Notes: none at POI 2 please.", None),
    ("Heat images of both POIs. Notes: n/a for the cone, the bucket first.", "n/a for the cone"),
    # an order said not to matter somewhere: only where it is said
    ("Heat images of both POIs. Order irrelevant except at POI 2.", "irrelevant"),
])
def test_an_empty_field_with_more_after_it_is_not_empty(text: str, span: str | None) -> None:
    if span is None:
        assert tasks(text) == {T1: []}
    else:
        assert any(span in s for s in refused(text)), refused(text)


def test_a_field_of_work_left_empty_is_no_empty_note() -> None:
    assert any("none" in s for s in refused("Visual: both POIs. Thermal: none."))


def test_an_order_field_that_says_an_order_is_read() -> None:
    assert tasks("Heat images of both POIs. Order: POI 2 before POI 1.") == {T2: [], T1: [T2]}


@pytest.mark.parametrize("text", [
    # an order said not to matter beside an order asked for: which work is free is not clear
    "Heat images of POI 2, then of POI 1. Order irrelevant.",
    "Heat images of POI 2, then of POI 1. Sequence: n/a",
    "Heat images of POI 2, then of POI 1; the sequence of the sites doesn't matter.",
])
def test_an_order_said_not_to_matter_beside_an_order_is_reported(text: str) -> None:
    assert any("which work may go in any order" in w for w in _partial(text)), _partial(text)


def _partial(text: str) -> list[str]:
    with pytest.raises(PartialReading) as err:
        build_mission(text, CROSS_TEAM)
    return [str(err.value)]


@pytest.mark.parametrize(("text", "remark"), [
    ("Heat images of both POIs, photos of both. Thanks a bunch!", "Thanks a bunch"),
    ("Heat images of both POIs, photos of both. Thanks ever so much.", "Thanks ever so much"),
    ("Heat images of both POIs, photos of both. Namaste.", "Namaste"),
    ("Heat images of both POIs, photos of both. Shalom!", "Shalom"),
    ("Morning! Heat images of both POIs, photos of both.", "Morning"),
    ("Mornin', heat images of both POIs, photos of both.", "Mornin"),
    ("Heat images of both POIs, photos of both. Please revert when finished.", "Please revert when finished"),
    ("Heat images of both POIs, photos of both. Kindly acknowledge.", "Kindly acknowledge"),
    ("Heat images of both POIs, photos of both. Simple as that.", "Simple as that"),
    ("Heat images of both POIs, photos of both. Ta, I'm off to bed now.", "off to bed now"),
    # a hesitation right after a word that needs more has nothing before it to take back
    ("Heat images of both POIs and, um, photos of both.", "um"),
    ("Heat images of both POIs, photos of the, uh, of both.", "uh"),
])
def test_a_courtesy_is_a_remark(text: str, remark: str) -> None:
    mission = build_mission(text, CROSS_TEAM)
    assert {t["id"]: sorted(t["dependencies"]) for t in mission.task_graph} == ALL
    assert any("a remark, no task" in w and remark in w for w in mission.warnings), mission.warnings


@pytest.mark.parametrize(("text", "span"), [
    # "morning" past a sentence's opening is a time of the work, never a greeting
    ("Heat images of both POIs, photos of both, morning.", "morning"),
    # a reply asked with more in its clause may be work
    ("Heat images of both POIs. Please confirm the bucket is cold.", "confirm"),
    # a hesitation after a place said may take it back
    ("Heat images of poi_1, uh, poi_2.", "uh"),
])
def test_a_courtesy_beside_a_meaningful_word_is_reported(text: str, span: str) -> None:
    assert any(span in s for s in refused(text)), refused(text)


@pytest.mark.parametrize(("text", "graph"), [
    # a heading of rules or notes on a line of its own heads the lines under it
    ("Heat images of both POIs.\n## Rules\n- never two robots at one POI at a time", {T1: [], T2: []}),
    ("Heat images of both POIs\n### Safety notes ###\n- one robot per POI at a time", {T1: [], T2: []}),
    ("# To do\n- [ ] heat image of poi_1\n- [ ] heat image of poi_2\n# House rules\n- [x] one robot per POI at a time", {T1: [], T2: []}),
    # "itself" after a place or the job's own noun only stresses it
    ("The heat camera on poi_2 and the colour camera on POI 2 itself.", {T2: [], V2: []}),
    ("Heat images of both POIs. The job itself is no more than that.", {T1: [], T2: []}),
])
def test_a_heading_and_a_stressing_itself_add_nothing(text: str, graph: dict[str, list[str]]) -> None:
    mission = build_mission(text, CROSS_TEAM)
    assert tasks(text) == graph
    if "rules" in text.lower() or "notes" in text:
        assert dict(mission.mission.resources) == {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize(("text", "span"), [
    # a heading with more in its line is read or reported
    ("Heat images of both POIs.\nRules for POI 3", "3"),
    ("Heat images of both POIs.\nNo rules except POI 2 first", "POI 2 first"),
    # "itself" after a robot or a verb may be work of its own
    ("Heat images of both POIs, then the robot checks itself.", "itself"),
])
def test_a_heading_or_itself_beside_more_is_reported(text: str, span: str) -> None:
    assert any(span in s for s in refused(text)), refused(text)


@pytest.mark.parametrize("text", [
    "Heat images of both POIs. Co-location: not allowed (max 1 robot).",
    "Heat images of both POIs; never two robots at one POI (at most one unit per site at a time).",
])
def test_a_bound_of_one_said_again_after_the_rule_is_read_with_it(text: str) -> None:
    mission = build_mission(text, CROSS_TEAM)
    assert {t["id"]: sorted(t["dependencies"]) for t in mission.task_graph} == {T1: [], T2: []}
    assert dict(mission.mission.resources) == {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize(("text", "span"), [
    # a bound after leave to share, or a bound of more than one, says something else: reported
    ("Heat images of both POIs. Robots may share a POI (max 1 robot).", "max 1"),
    ("Heat images of both POIs; never two robots at one POI (max 2 robots).", "max 2"),
])
def test_a_bound_at_odds_with_the_rule_is_reported(text: str, span: str) -> None:
    assert any(span in s for s in refused(text)), refused(text)


@pytest.mark.parametrize(("text", "graph"), [
    ("Photograph poi_2 before the heat scan of poi_1. A heat scan of poi_2 too, whenever suits.", {V2: [], T1: [V2], T2: []}),
    ("Heat scan of poi_1; the photo of poi_1 can be done whenever it suits them.", {T1: [], V1: []}),
])
def test_work_said_to_go_whenever_it_suits_waits_for_nothing(text: str, graph: dict[str, list[str]]) -> None:
    assert tasks(text) == graph


def test_whenever_it_suits_beside_an_order_of_that_work_is_reported() -> None:
    assert any("whenever suits" in s for s in refused("Photograph POI 2 first, then POI 1. POI 1 whenever suits."))


@pytest.mark.parametrize("text", [
    "Heat images of both POIs, photos of both. No other checks are instructed.",
    "Heat images of both POIs, photos of both. Nothing further expected.",
    "Heat images of both POIs, photos of both; nothing else is scheduled.",
])
def test_a_closer_said_as_a_report_or_an_order_adds_nothing(text: str) -> None:
    mission = build_mission(text, CROSS_TEAM)
    assert {t["id"]: sorted(t["dependencies"]) for t in mission.task_graph} == ALL  # (a refusal raises)


def test_a_closer_with_a_place_after_it_is_reported() -> None:
    assert refused("Heat images of both POIs. No other checks are planned at POI 3.")
