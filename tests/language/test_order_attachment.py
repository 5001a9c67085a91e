"""An order word attached to what it orders: the two sides named by sense, robot (name, role or
pronoun), noun or place, said by a label, a connective or a reference to an order said before, and
its scope (each place, overall); free and negated orders stay free."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading
from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused
from tests.language.test_order_relations import closed


@pytest.mark.parametrize(("text", "want"), [
    ("Visual and thermal: POI 2, then POI 1.", {V2: set(), T2: set(), V1: {V2, T2}, T1: {V2, T2}}),
    ("IR and RGB: POI 1 and then POI 2.", {V1: set(), T1: set(), V2: {V1, T1}, T2: {V1, T1}}),
    ("Both sensors: POI 2 first, then POI 1.", {V2: set(), T2: set(), V1: {V2, T2}, T1: {V2, T2}}),
])
def test_a_label_of_senses_before_places_in_turn_orders_the_places(text: str, want: dict[str, set[str]]) -> None:
    assert closed(read(text)) == want


def test_a_label_of_senses_before_places_with_a_free_order_orders_nothing() -> None:
    assert read("Visual and thermal: POI 1 and POI 2, in any order.") == {V1: [], T1: [], V2: [], T2: []}


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan both POIs, and after both of those, photograph POI 2.", {T1: [], T2: [], V2: [T1, T2]}),
    ("Photograph POI 1 and POI 2, then (after both photos are in) heat-scan POI 1.", {V1: [], V2: [], T1: [V1, V2]}),
    ("Thermal at both points; after those are finished, a photo of point 1.", {T1: [], T2: [], V1: [T1, T2]}),
])
def test_an_after_clause_of_work_said_already_is_the_condition_of_the_next_clause(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_an_after_clause_of_work_said_already_before_a_negation_is_reported() -> None:
    assert refused("Heat-scan both POIs, and after both of those, no photos.")


@pytest.mark.parametrize(("text", "want"), [
    ("Both POIs get heat and visual. At each POI spot_rgb goes first, spot_ir after it.", {V1: [], T1: [V1], V2: [], T2: [V2]}),
    ("Inspect both POIs with both robots: spot_ir goes first at each POI and spot_rgb after it.", {T1: [], V1: [T1], T2: [], V2: [T2]}),
    ("Heat camera on POI 2 and the colour camera on POI 1, the heat one first and the colour one only once it is done.", {T2: [], V1: [T2]}),
    ("Colour camera on POI 2 and the heat camera on POI 1, the colour one first and the heat one only after it has finished.", {V2: [], T1: [V2]}),
])
def test_a_pronoun_in_an_ordering_is_the_work_said_before_its_clause(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("A heat reading and a photo survey of both POIs, with the survey preceding the reading at each POI.", {V1: [], T1: [V1], V2: [], T2: [V2]}),
    ("Thermal measurements and visual documentation at POI 1 and POI 2; the measurements come before the documentation at each point.",
     {T1: [], V1: [T1], T2: [], V2: [T2]}),
])
def test_a_definite_noun_in_an_ordering_is_the_work_said_by_that_noun(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_noun_every_work_was_said_by_names_no_sense() -> None:
    # "the inspection" names both kinds of work, so the order is between places, not senses
    text = "A thermal inspection and a visual inspection of both POIs, with the inspection at POI 2 preceding the inspection at POI 1."
    assert closed(read(text)) == {V2: set(), T2: set(), V1: {V2, T2}, T1: {V2, T2}}


@pytest.mark.parametrize(("text", "want"), [
    ("photos: poi2 then poi1\nheat scans: poi1 then poi2", {V2: [], V1: [V2], T1: [], T2: [T1]}),
    ("Heat scans: POI 2 only\nPhotos: POI 1, then POI 2", {T2: [], V1: [], V2: [V1]}),
])
def test_a_line_that_opens_with_a_label_is_a_sentence_of_its_own(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_each_box_of_a_checklist_is_an_item_of_its_own() -> None:
    # one list of senses and places would ask for the heat scan at POI 2 as well
    assert read("[ ] heat scan @ POI 1\n[ ] photo @ POI 2\n[x] photo @ POI 1") == {T1: [], V2: [], V1: []}


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan both POIs and photograph POI 1. Order: photo @ POI 1 before heat scan @ POI 1.", {V1: [], T1: [V1], T2: []}),
    ("Photograph and heat-scan both POIs. Sequencing rule - POI 2 before POI 1.", None),
    ("Thermal and visual at both POIs. The only ordering rule: the photo of POI 1 waits for the heat scan of POI 2.",
     {T1: [], V1: [T2], T2: [], V2: []}),
])
def test_an_order_label_heads_the_order_said_after_it(text: str, want: dict[str, list[str]] | None) -> None:
    got = read(text)
    if want is None:
        assert closed(got) == {V2: set(), T2: set(), V1: {V2, T2}, T1: {V2, T2}}
    else:
        assert got == want


@pytest.mark.parametrize("text", [
    "Photograph and heat-scan both POIs. Order: any.",
    "Photograph and heat-scan both POIs. Order: free.",
])
def test_an_order_label_of_a_free_order_orders_nothing(text: str) -> None:
    assert read(text) == {V1: [], T1: [], V2: [], T2: []}


def test_an_order_word_inside_a_sentence_is_no_label() -> None:
    assert read("Nothing special about the sequencing - photograph both POIs.") == {V1: [], V2: []}


@pytest.mark.parametrize(("text", "want"), [
    ("spot_rgb photographs POI 1, then POI 2, and spot_ir heat-scans them in the opposite order.", {V1: [], V2: [V1], T2: [], T1: [T2]}),
    ("spot_ir looks at POI 2 and then POI 1. spot_rgb looks at them the other way round.", {T2: [], T1: [T2], V1: [], V2: [V1]}),
    ("Heat-scan POI 1 before POI 2, and photograph them in reverse.", {T1: [], T2: [T1], V2: [], V1: [V2]}),
])
def test_the_opposite_order_reverses_the_places_of_the_order_said_before(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_the_opposite_order_with_no_order_said_is_reported() -> None:
    assert refused("Photograph both POIs in the reverse order.")


@pytest.mark.parametrize("text", [
    "Both robots inspect both POIs; spot_ir waits at each POI until spot_rgb has finished there.",
    "Both robots inspect both POIs. Have spot_ir wait at each one until spot_rgb is done there.",
])
def test_a_robot_waiting_at_each_place_until_the_other_is_done_there(text: str) -> None:
    assert read(text) == {V1: [], T1: [V1], V2: [], T2: [V2]}


@pytest.mark.parametrize("text", [
    "Both robots inspect both POIs; there is no need for spot_ir to wait for spot_rgb.",
    "Both robots inspect both POIs. spot_ir doesn't have to wait until spot_rgb is done.",
    "Both robots inspect both POIs, and spot_rgb does not need to wait for spot_ir at POI 1.",
    "Both robots inspect both POIs; spot_ir never waits until spot_rgb is finished.",
])
def test_no_need_to_wait_is_never_an_order(text: str) -> None:
    try:
        got = read(text)
    except PartialReading:
        return  # reported: never read as an order
    assert all(not deps for deps in got.values())


@pytest.mark.parametrize(("text", "want"), [
    ("Both sensors at both POIs, and POI 1 first overall.", {V1: set(), T1: set(), V2: {V1, T1}, T2: {V1, T1}}),
    ("Photograph and heat-scan both POIs, with POI 2 first overall.", {V2: set(), T2: set(), V1: {V2, T2}, T1: {V2, T2}}),
])
def test_first_overall_is_first_of_all_the_work(text: str, want: dict[str, set[str]]) -> None:
    assert closed(read(text)) == want


@pytest.mark.parametrize("text", [
    "The heat robot does both POIs, and only after that the photo robot starts on its two POIs.",
    "The thermal robot scans both POIs; after that the visual robot photographs its two POIs.",
])
def test_a_robots_own_places_are_the_set_not_place_by_place(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


def test_each_one_after_the_previous_says_the_order_again() -> None:
    text = "Photograph POI 2, heat-scan POI 2, photograph POI 1. Do them in this order, each one only once the previous one is done."
    assert read(text) == {V2: [], T2: [V2], V1: [T2]}


def test_each_one_after_the_previous_with_no_order_said_is_reported() -> None:
    assert refused("Photograph POI 2 and heat-scan POI 2. Each one only after the previous is done.")


@pytest.mark.parametrize("text", [
    "Both robots photograph and heat-scan POI 2, and only when they're done there do they move on to POI 1 and do the same.",
    "Both robots inspect POI 2 in both ways first, and only when they're both finished there do they head to POI 1 and do the same thing.",
    "Photograph and heat-scan POI 2, then go to POI 1 and do the same.",
])
def test_only_when_done_there_do_they_go_on_orders_the_places(text: str) -> None:
    assert closed(read(text)) == {V2: set(), T2: set(), V1: {V2, T2}, T1: {V2, T2}}


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph both POIs; once they're both done, heat-scan them.", {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}),
    ("Photograph both POIs, and once they're done, heat-scan each of them.", {V1: [], V2: [], T1: [V1], T2: [V2]}),
])
def test_once_theyre_done_is_the_work_said_before(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("POI 2, then POI 1: photo and heat scan at each.", {V2: set(), T2: set(), V1: {V2, T2}, T1: {V2, T2}}),
    ("POI 1 and then POI 2: heat scan and photo at each.", {V1: set(), T1: set(), V2: {V1, T1}, T2: {V1, T1}}),
])
def test_places_in_turn_as_the_label_of_the_work_after_a_colon(text: str, want: dict[str, set[str]]) -> None:
    # the work after the colon is not a step after the first place: no order inside a place
    assert closed(read(text)) == want


@pytest.mark.parametrize("text", [
    "Both robots inspect both POIs; nothing starts at POI 1 until both are finished at POI 2.",
    "Both robots inspect both POIs, and nobody touches POI 1 until both have finished at POI 2.",
])
def test_both_of_the_robots_said_done_at_a_place_is_the_work_there(text: str) -> None:
    assert closed(read(text)) == {V2: set(), T2: set(), V1: {V2, T2}, T1: {V2, T2}}


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph and heat-scan both POIs. At POI 1 thermal before visual; at POI 2 the order does not matter.", {T1: [], V1: [T1], T2: [], V2: []}),
    ("At each POI the heat scan must come before the photo; the order between the two POIs is up to you.", {T1: [], V1: [T1], T2: [], V2: [T2]}),
    ("Sequence at each POI: photo, then heat scan. Begin with whichever POI you like.", {V1: [], T1: [V1], V2: [], T2: [V2]}),
    ("Photograph and heat-scan both POIs, in any order at each, POI 2 done before POI 1.",
     {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}),
])
def test_a_free_order_of_a_scope_leaves_the_rest_ordered(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Photograph and heat-scan both POIs, thermal first at each; at POI 1 the order is free.",
    "Heat-scan POI 1 before POI 2 and photograph both; the order between the POIs doesn't matter.",
])
def test_a_free_order_of_a_scope_at_odds_with_an_order_read_is_reported(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("At both POIs: heat scan, then photo.", {T1: [], V1: [T1], T2: [], V2: [T2]}),
    ("For each POI, photo then heat scan.", {V1: [], T1: [V1], V2: [], T2: [V2]}),
])
def test_places_heading_the_work_are_no_step_of_a_then(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Inspect both POIs both ways; don't photograph POI 1 first.",
    "Photograph and heat-scan both POIs. POI 2 should not go first.",
    "Heat-scan both POIs and photograph them, but never do the thermal one at POI 1 first.",
])
def test_a_negated_first_is_reported_never_read_as_no_work(text: str) -> None:
    assert refused(text)


def test_a_negation_beside_a_first_still_takes_its_work_out() -> None:
    assert read("Photograph POI 1 first, and don't heat-scan POI 2.") == {V1: []}
