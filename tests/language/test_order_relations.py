"""Ordering as relations between work items wherever they are said, what ordering and reference
words point at, quantified targets, and words that carry no meaning in their place."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused, resources


@pytest.mark.parametrize(("text", "want"), [
    ("Scan POI 1 and POI 2 with IR and RGB. At each POI the IR goes before the RGB.",
     {T1: [], V1: [T1], T2: [], V2: [T2]}),
    ("Do POI 2 and then POI 1 with both cameras. At each POI the photo comes before the heat scan.",
     {V2: [], T2: [V2], V1: [T2, V2], T1: [T2, V1, V2]}),
    ("Image both POIs in colour and in infrared. For each POI the colour image must precede the infrared one.",
     {V1: [], T1: [V1], V2: [], T2: [V2]}),
])
def test_a_place_phrase_opening_a_sentence_is_said_of_all_of_it(text: str, want: dict[str, list[str]]) -> None:
    assert closed(read(text)) == closed(want)


@pytest.mark.parametrize("text", [
    "Do POI 1 and then POI 2 with IR and RGB. At POI 2 the IR goes before the RGB.",
    "Do POI 1 and then POI 2 with IR and RGB. Only one robot at a POI at a time.",
    "Handle POI 2, then POI 1 thermally.",
])
def test_an_order_of_a_place_where_nothing_is_asked_is_refused(text: str) -> None:
    assert any("POI" in span for span in refused(text))


@pytest.mark.parametrize("text", [
    "Do POI 1 and then POI 2 with IR and RGB. At each POI the IR goes before the RGB.",
    "Photograph POI 2. Heat-scan both POIs. At each POI, the heat scan goes before the photo.",
    "Take a thermal image of POI 1. Photograph both POIs. For each POI the thermal image must come first.",
])
def test_the_work_said_before_is_not_widened_in_silence_by_a_scope(text: str) -> None:
    assert refused(text)


def test_a_scope_over_the_places_the_work_was_said_at_is_read() -> None:
    assert read("Photograph both POIs and heat-scan both. At each POI the photo goes before the heat scan.") == {
        V1: [], T1: [V1], V2: [], T2: [V2]}


def closed(graph: dict[str, list[str]]) -> dict[str, set[str]]:
    """Each task's dependencies, transitively."""
    out = {k: set(v) for k, v in graph.items()}
    changed = True
    while changed:
        changed = False
        for deps in out.values():
            more = set().union(*(out.get(d, set()) for d in deps)) - deps if deps else set()
            if more:
                deps |= more
                changed = True
    return out


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph POI 1 and thermally scan POI 2; the scan of POI 2 must be finished before anything happens at POI 1.",
     {T2: [], V1: [T2]}),
    ("Take a heat image of POI 1 and photograph POI 2. Nothing may start at POI 2 until all the work at POI 1 is done.",
     {T1: [], V2: [T1]}),
])
def test_anything_at_a_place_in_an_order_is_the_work_asked_for_there(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Do everything at POI 2 with both cameras, then everything at POI 1.",
    "Get everything done at POI 2 using both sensors before starting anything at POI 1.",
])
def test_everything_ordered_against_everything_is_the_same_work_at_the_other_place(text: str) -> None:
    assert closed(read(text)) == {V2: set(), T2: set(), V1: {V2, T2}, T1: {V2, T2}}


@pytest.mark.parametrize("text", [
    "Thermally scan POI 1 before anything happens at POI 2.",
    "Thermally scan POI 1, then everything at POI 2.",
])
def test_anything_at_a_place_with_no_work_said_there_is_refused(text: str) -> None:
    assert refused(text)


def test_a_verb_of_doing_after_and_opens_a_frame_of_its_own() -> None:
    assert read("Photograph POI 1 and do everything at POI 2 with both cameras.") == {V1: [], V2: [], T2: []}
    assert read("Photograph POI 1 and run POI 2 with both cameras.") == {V1: [], V2: [], T2: []}


@pytest.mark.parametrize("text", [
    "Photograph both POIs; for safety reasons only one robot may be at a POI at a time.",
    "Photograph both POIs. To be on the safe side, never two robots at one POI.",
    "Photograph both POIs; because of the tight space a POI holds one robot at a time.",
])
def test_a_reason_said_before_a_rule_belongs_to_it(text: str) -> None:
    assert resources(text) == {"poi_1": 1, "poi_2": 1}


def test_a_reason_is_no_rule_of_its_own() -> None:
    assert refused("Photograph both POIs for safety reasons.")


@pytest.mark.parametrize("text", [
    "Heat-scan POI 2 before photographing POI 1. Heat-scan POI 1 and photograph POI 2 too, with no further ordering.",
    "Heat-scan POI 2 before photographing POI 1. Heat-scan POI 1 and photograph POI 2 too; no other sequencing constraints.",
])
def test_no_other_ordering_adds_none(text: str) -> None:
    assert read(text) == {T2: [], V1: [T2], T1: [], V2: []}


@pytest.mark.parametrize("text", [
    "Photograph and heat-scan both POIs, either order.",
    "Photograph and heat-scan both POIs; whatever order works.",
    "Photograph and heat-scan both POIs (order: any).",
])
def test_an_order_said_to_be_free_adds_none(text: str) -> None:
    assert read(text) == {V1: [], T1: [], V2: [], T2: []}


@pytest.mark.parametrize("text", [
    "Photograph POI 1 before heat-scanning it. POI 2: both, either order.",
    "Photograph POI 1, then heat-scan POI 2; any order is fine.",
])
def test_a_free_order_beside_an_order_said_is_refused(text: str) -> None:
    assert any("order" in span for span in refused(text))


@pytest.mark.parametrize("text", [
    "Thermally scan both POIs; leave POI 1 alone until POI 2 is totally finished.",
    "Thermally scan both POIs; POI 1 may start only once POI 2 is entirely done.",
    "Thermally scan both POIs, finishing POI 2 fully before POI 1.",
])
def test_how_finished_says_no_sense(text: str) -> None:
    # "totally", "entirely", "fully" say how done the work is, never that every sense is wanted
    assert read(text) == {T2: [], T1: [T2]}


def test_a_manner_of_the_work_itself_is_still_every_sense() -> None:
    assert read("Inspect POI 2 thoroughly.") == {V2: [], T2: []}


def test_a_place_said_done_is_all_the_work_there_not_the_work_before_it() -> None:
    text = "Take a heat scan and a photo of each POI. The photo of POI 2 has to wait until POI 1 is done."
    assert read(text) == {T1: [], V1: [], T2: [], V2: [T1, V1]}


@pytest.mark.parametrize("text", [
    "Photograph POI 2 and POI 1. Do not begin the latter until the former is totally done.",
    "Photograph POI 2 and POI 1; the latter may only start once the former is finished.",
])
def test_the_former_and_the_latter_in_one_sentence_share_their_list(text: str) -> None:
    assert read(text) == {V2: [], V1: [V2]}


@pytest.mark.parametrize(("text", "want"), [
    ("Spot-RGB should photograph both POIs. Spot-IR should too.", {V1: [], V2: [], T1: [], T2: []}),
    ("spot_ir inspects POI 2, and so does spot_rgb.", {T2: [], V2: []}),
    ("Have Spot-IR characterise POI 1. Spot-RGB as well.", {T1: [], V1: []}),
])
def test_a_robot_with_its_verb_left_out_does_the_same_work_in_its_own_sense(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Heat-scan each POI. Photograph it too, but only after that one has been heat-scanned.",
    "Heat-scan each POI. After that one is scanned, photograph it.",
    "Heat-scan both POIs; photograph each of them once that point has been scanned.",
])
def test_that_one_is_bound_place_by_place(text: str) -> None:
    assert read(text) == {T1: [], V1: [T1], T2: [], V2: [T2]}


def test_after_that_alone_is_still_the_sentence_before() -> None:
    assert read("Heat-scan both POIs. After that, photograph them.") == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


@pytest.mark.parametrize("text", [
    "Photograph both POIs first and heat-scan them after.",
    "Photographs of both POIs first, heat scans of both after.",
    "The photos of both POIs must be all done before any heat scan; heat-scan both POIs after.",
])
def test_after_at_the_end_of_its_piece_is_afterwards(text: str) -> None:
    assert read(text) == {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}


@pytest.mark.parametrize("text", [
    "At both POIs, first the photo, then the heat scan.",
    "For both points of interest, photo first, heat scan second.",
    "Photograph and heat-scan both POIs. At each POI the photo goes first, the heat scan after.",
    "Both cameras at both POIs. At each POI the photo goes first, then the heat scan.",
])
def test_an_order_said_at_both_places_is_said_at_each(text: str) -> None:
    assert read(text) == {V1: [], T1: [V1], V2: [], T2: [V2]}


def test_a_robot_dog_is_a_robot_without_a_world() -> None:
    assert read("Have the IR dog heat-scan both POIs, then the camera dog photographs them.") == {
        T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}
    assert resources("Photograph both POIs; never two robot dogs on one POI.") == {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize("text", [
    "Photograph and heat-scan both POIs. Before the camera robot photographs either POI, the IR robot must have scanned both.",
    "Photograph and heat-scan both POIs; the heat scans of both must be done before a photo is taken at any POI.",
])
def test_work_at_either_or_any_place_waits_for_the_whole_set(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


def test_anyone_starting_on_a_place_is_all_the_work_there() -> None:
    assert closed(read("Photograph and heat-scan POI 2 fully before anybody starts on POI 1.")) == {
        V2: set(), T2: set(), V1: {V2, T2}, T1: {V2, T2}}
    assert read("Photograph POI 1 and heat-scan POI 2; nobody starts at POI 1 until POI 2 is done.") == {T2: [], V1: [T2]}


@pytest.mark.parametrize("text", [
    "All four inspections. Heat-scan POI 1 before photographing it; beyond that, no constraints.",
    "Please do all four checks. Heat-scan POI 1 before photographing it; the rest may happen in any order.",
])
def test_a_sentence_of_only_the_count_of_the_whole_job_asks_for_it(text: str) -> None:
    assert read(text) == {T1: [], V1: [T1], V2: [], T2: []}


def test_a_count_that_is_not_the_whole_job_is_refused() -> None:
    assert refused("All three checks. Photograph POI 1.")


def test_strictly_one_task_after_the_other_chains_what_was_said() -> None:
    text = "POI 2: photo, then heat scan. Then POI 1: photo, then heat scan. Strictly in that order, one task after the other."
    assert closed(read(text)) == {V2: set(), T2: {V2}, V1: {V2, T2}, T1: {V2, T2, V1}}


def test_verbs_sharing_an_object_are_all_ordered_by_the_connective_after_them() -> None:
    assert read("Photograph and heat-scan POI 2 before photographing POI 1.") == {V2: [], T2: [], V1: [T2, V2]}
    # with an object of its own, only the last clause is ordered
    assert read("Photograph POI 1 and heat-scan POI 2 after photographing POI 2.") == {V1: [], V2: [], T2: [V2]}


@pytest.mark.parametrize("text", [
    "Heat-scan both POIs, and afterwards, only when both heat scans are done, photograph them.",
    "Heat-scan both POIs, then, once both thermal scans are finished, photograph both.",
])
def test_a_subordinate_clause_after_then_relates_to_the_clause_after_it(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


def test_punctuation_said_as_a_word_is_punctuation() -> None:
    assert read("photograph both POIs comma then heat-scan them full stop only one robot at a POI at a time") == {
        V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}
    # "a period of" is no full stop: nothing the reader knows, so refused
    assert refused("Photograph both POIs for a period of two minutes.")


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan both POIs. When the two heat scans are finished photograph POI 1.",
     {T1: [], T2: [], V1: [T1, T2]}),
    ("Scan POI 1 and POI 2 thermally, and once both thermal scans have been completed the camera robot shoots POI 2.",
     {T1: [], T2: [], V2: [T1, T2]}),
    ("Photograph POI 2. After the photo is done take a thermal image of POI 2.",
     {V2: [], T2: [V2]}),
])
def test_a_leading_once_clause_ends_at_its_completion_word_without_a_comma(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_negated_main_clause_after_a_once_clause_is_not_read_as_work() -> None:
    assert refused("Heat-scan both POIs. When the two heat scans are done never photograph POI 1.")


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan POI 2, photograph POI 2, heat-scan POI 1. Do them in this order.",
     {T2: [], V2: [T2], T1: [V2]}),
    ("Photograph POI 1; thermally scan POI 2. Please do them in that order.",
     {V1: [], T2: [V1]}),
    ("Photograph POI 2 and POI 1. Do them in that order.",
     {V2: [], V1: [V2]}),
    ("Photograph POI 1. Heat-scan POI 1. Do them in this order.",
     {V1: [], T1: [V1]}),
])
def test_do_them_in_this_order_orders_the_work_said_before(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Heat-scan POI 2 with IR. Do them all in this order.",
    "Photograph POI 1. Do them in this order.",
])
def test_an_order_of_fewer_than_two_tasks_said_before_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize("text", [
    "Heat-scan POI 2, then photograph POI 1, and heat-scan POI 1. Do them in exactly this order.",
    "Heat-scan POI 2, photograph POI 1, heat-scan POI 1, precisely in that order.",
])
def test_an_order_said_exactly_is_the_order_said(text: str) -> None:
    assert closed(read(text)) == {T2: set(), V1: {T2}, T1: {T2, V1}}


def test_exactly_before_a_count_is_still_a_count() -> None:
    assert read("Take exactly one photo of POI 1.") == {V1: []}


@pytest.mark.parametrize(("text", "want"), [
    # each robot has one sense here, so "each robot's" order pairs a sense with itself
    ("Thermal and visual at both POIs. Each robot should do the farther POI before the nearer one.",
     {T2: [], T1: [T2], V2: [], V1: [V2]}),
    ("Inspect both POIs with IR and RGB; every robot visits POI 1 before POI 2.",
     {T1: [], T2: [T1], V1: [], V2: [V1]}),
])
def test_an_order_said_for_each_robot_holds_within_each_robots_own_work(text: str, want: dict[str, list[str]]) -> None:
    assert closed(read(text)) == closed(want)
