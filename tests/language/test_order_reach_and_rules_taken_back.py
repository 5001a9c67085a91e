"""Guards against silent misreads of the cross-modal team's work: how far an order reaches (a
closing "afterwards" orders its own sentence, a fronted "after X," opens the clause after it, "but
not" takes out of its own clause), what a shared object or a bare noun refers to, an ordinal rule
that may be of places, and a rule taken back in the same message."""

from __future__ import annotations

import pytest

from fleet.language import build_mission
from tests.language.test_frame_meaning import CROSS_TEAM, T1, T2, V1, V2, read, refused, resources


@pytest.mark.parametrize(("text", "want"), [
    ("Thermal survey of POI 2. Visual survey of POI 2 after that. POI 1: visual only.", {T2: [], V2: [T2], V1: []}),
    ("Heat-scan POI 1. Photograph it afterwards. Heat-scan POI 2 as well.", {T1: [], V1: [T1], T2: []}),
    ("Heat-scan POI 1. Photograph POI 1 after that. Heat-scan POI 2 too.", {T1: [], V1: [T1], T2: []}),
    ("Photograph POI 2. Heat-scan it after that. Photograph POI 1 as well.", {V2: [], T2: [V2], V1: []}),
    ("Heat-scan POI 1. Photograph it afterwards. POI 2: heat scan only.", {T1: [], V1: [T1], T2: []}),
    ("Photograph POI 1. After that, heat-scan POI 1. POI 2: photo only.", {V1: [], T1: [V1], V2: []}),
    ("Heat-scan POI 2. Later, photograph POI 2. POI 1 needs a photo.", {T2: [], V2: [T2], V1: []}),
    # a sentence with a closing order of its own still follows, and a "Then" still follows the step
    ("Heat-scan POI 1. Photograph POI 1 afterwards. Heat-scan POI 2 after that.", {T1: [], V1: [T1], T2: [V1]}),
    ("Thermal survey of POI 2. Visual survey of POI 2 after that. Then photograph POI 1.", {T2: [], V2: [T2], V1: [V2]}),
])
def test_an_order_that_opens_a_sentence_step_leaves_new_places_after_it_beside_it(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph POI 2, and after scanning POI 1 thermally, photograph POI 1.", {V2: [], T1: [], V1: [T1]}),
    ("Photograph POI 2 and, after heat-scanning POI 1, photograph POI 1.", {V2: [], T1: [], V1: [T1]}),
    ("Heat-scan POI 1, but after photographing POI 2, heat-scan POI 2.", {T1: [], V2: [], T2: [V2]}),
    ("Heat-scan POI 2, and before photographing POI 1, heat-scan POI 1.", {T2: [], T1: [], V1: [T1]}),
    ("Photograph POI 1, and only after heat-scanning POI 2, photograph POI 2.", {V1: [], T2: [], V2: [T2]}),
    ("Photograph POI 2; after heat-scanning POI 1, photograph POI 1.", {V2: [], T1: [], V1: [T1]}),
    # a "then" before the fronted clause orders the clause it opens after the work before
    ("Heat-scan POI 2, then after scanning POI 1 thermally, photograph POI 1.", {T2: [], T1: [], V1: [T1, T2]}),
    ("Photograph POI 1, then, after heat-scanning POI 2, photograph POI 2.", {V1: [], T2: [], V2: [T2, V1]}),
    # with no comma, the imperative verb starts the clause the gerund clause is fronted in
    ("Heat-scan POI 1, and after photographing POI 1 heat-scan POI 2.", {T1: [], V1: [], T2: [V1]}),
    ("Photograph POI 2, and after taking a thermal image of POI 1 photograph POI 1.", {V2: [], T1: [], V1: [T1]}),
    # a postposed "after" still orders the clause it ends, and a gerund's noun object ends no clause
    ("Photograph POI 2, after scanning POI 1 thermally.", {T1: [], V2: [T1]}),
    ("Photograph POI 1 after taking a thermal image of it.", {T1: [], V1: [T1]}),
    # "before that" inside the sentence is before the clause said before it
    ("Photograph POI 1 and, before that, heat-scan POI 2.", {T2: [], V1: [T2]}),
    ("Heat-scan POI 1, and before that, photograph POI 2.", {V2: [], T1: [V2]}),
])
def test_a_connective_fronted_in_a_coordinated_clause_orders_that_clause(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_fronted_until_before_the_work_that_waits_is_reported() -> None:
    assert refused("Heat-scan POI 1, and until POI 2 is photographed, do not heat-scan POI 2.")


@pytest.mark.parametrize(("text", "want"), [
    ("Please finish everything at POI 2 and then go to POI 1. Photos and heat scans at both.",
     {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}),
    ("Go to POI 1. Photos and heat scans at both.", {V1: [], T1: [], V2: [], T2: []}),
    ("Go to POI 2. Heat scans and photos at both.", {V1: [], T1: [], V2: [], T2: []}),
    ("Finish everything at POI 2, then POI 1. Photos and heat scans at both.", {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}),
    ("Heat-scan POI 2. Photos and heat scans at both.", {V1: [], T1: [], V2: [], T2: []}),
])
def test_a_conjunct_shares_the_place_the_next_ones_reference_is_read_as(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Photograph POI 2. POI 1 gets a heat scan, after the photo.",
    "Photograph POI 2. POI 1 then gets a heat scan, after the photo.",
])
def test_work_named_by_its_noun_after_an_order_word_is_the_work_said_before(text: str) -> None:
    assert read(text) == {V2: [], T1: [V2]}


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan POI 1 but not POI 2, and photograph POI 2 but not POI 1.", {T1: [], V2: []}),
    ("Photograph POI 2 but not POI 1, and heat-scan POI 1 but not POI 2.", {V2: [], T1: []}),
    ("Heat-scan and photograph both POIs except the photo of the first.", {T1: [], T2: [], V2: []}),
])
def test_an_exception_takes_out_of_its_own_clause_only(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Heat-scan POI 1 first; the second needs to wait.",
    "Photograph POI 2 first; the next one can wait.",
    "Heat-scan POI 1 and POI 2; the next one waits until the first is finished.",
    "Do POI 1 thermally; the second POI visually, once the first is done.",
])
def test_a_rule_said_of_a_bare_ordinal_that_may_be_a_place_is_reported(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize("text", [
    "If a robot is at a POI, the other one has to wait. Photograph both POIs.",
    "Photograph and heat-scan both POIs; the first robot in goes first and the second robot waits.",
    "Heat-scan and photograph both POIs; a second robot may only enter once the first has left.",
])
def test_an_ordinal_rule_said_of_robots_is_still_the_rule(text: str) -> None:
    assert resources(text) == {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize("text", [
    "do poi 1 and poi 2 with the IR and the rgb. oh and the rule from last time about one robot per poi? ignore that, doesnt apply today",
    "Heat-scan and photograph both POIs. One robot per POI at a time. Forget that.",
    "Heat-scan and photograph both POIs. Only one robot at a POI at a time. Actually, ignore that.",
    "Heat-scan and photograph both POIs. Only one robot at a POI at a time. Never mind that rule.",
    "Heat-scan and photograph both POIs; the rule about one robot per POI? forget it, not today.",
    "Heat-scan and photograph both POIs. Only one robot at a POI at a time - no wait, ignore that.",
    "Heat-scan and photograph both POIs, one robot per POI; scratch that last bit.",
    "Heat-scan and photograph both POIs. One robot per POI at a time. Actually ignore that rule, it doesn't apply today.",
    "Heat-scan and photograph both POIs. One robot per POI. It no longer applies.",
])
def test_a_rule_taken_back_in_the_same_message_is_not_applied(text: str) -> None:
    parsed = build_mission(text, CROSS_TEAM)
    assert dict(parsed.mission.resources) == {}
    assert {t["id"] for t in parsed.task_graph} == {V1, T1, V2, T2}
    assert any("taken back" in w for w in parsed.warnings)


def test_leave_taken_back_leaves_no_leave() -> None:
    parsed = build_mission("Photograph both POIs. The robots can share a POI. Scratch that.", CROSS_TEAM)
    assert dict(parsed.mission.resources) == {} and any("taken back" in w for w in parsed.warnings)


@pytest.mark.parametrize("text", [
    # nothing to take back, or more said after it: a correction to say once
    "Photograph POI 1. Ignore that. Heat-scan POI 2.",
    "Photograph both POIs. One robot per POI. Ignore that, and heat-scan POI 1.",
    "Photograph and heat-scan both POIs. Only one robot at a POI at a time. Scratch that, they can share.",
])
def test_a_take_back_with_nothing_to_take_or_more_said_is_reported(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize("text", [
    "Photograph both POIs; the usual rule about one robot per POI applies.",
    "Photograph both POIs. Note the rule about one robot per POI.",
])
def test_a_rule_said_by_its_noun_is_still_the_rule(text: str) -> None:
    assert resources(text) == {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize(("text", "want"), [
    ("POI 1: everything. POI 2: photo.", {V1: [], T1: [], V2: []}),
    ("POI 2: everything. POI 1: heat scan.", {V2: [], T2: [], T1: []}),
])
def test_everything_after_a_label_is_every_sense_at_the_labels_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Photograph both POIs. POI 2: heat scan first.",
    "Both POIs: photos. POI 2 also: heat scan first.",
])
def test_first_under_a_label_of_one_place_is_first_there_only(text: str) -> None:
    assert read(text) == {V1: [], T2: [], V2: [T2]}


@pytest.mark.parametrize("text", [
    "Heat-scan both POIs. Forget it.",
    "Photograph POI 1. One robot per POI. Photograph POI 2. Ignore that.",
    "Heat-scan both POIs, then photograph POI 1. Scratch that.",
])
def test_a_take_back_after_work_is_reported_not_read_as_a_rule_taken_back(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan POI 1, and before that, photograph it.", {V1: [], T1: [V1]}),
    ("Photograph POI 2, and after that, heat-scan POI 1.", {V2: [], T1: [V2]}),
    ("Photograph POI 1 first. The second one needs a heat scan.", {V1: [], T2: [V1]}),
    ("Photograph both POIs; POI 2: everything.", {V1: [], V2: [], T2: []}),
])
def test_more_of_the_shapes_read_right(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want
