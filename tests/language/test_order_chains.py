"""Orders said of several pieces: a semicolon-joined run "in that order", a robot's own trips, a
whole set before work at either place, and a first at each place."""

from __future__ import annotations

import pytest

from fleet.language.offline.text import sentences
from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph POI 2; heat-scan POI 1; photograph POI 1, in this order.", {V2: [], T1: [V2], V1: [T1]}),
    ("Thermally inspect POI 1; visually inspect POI 2, in that order.", {T1: [], V2: [T1]}),
    ("Heat-scan POI 1; then photograph POI 2; heat-scan POI 2, in exactly that order.", {T1: [], V2: [T1], T2: [V2]}),
])
def test_in_that_order_after_semicolons_chains_the_pieces(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Photograph POI 2. Heat-scan POI 1, in that order.",
    "Heat-scan POI 1, in that order.",
])
def test_in_that_order_said_of_one_task_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Thermal and visual at both POIs. Spot-RGB should visit POI 2 first and then POI 1.",
     {T1: [], T2: [], V2: [], V1: [V2]}),
    ("Inspect both POIs with both robots. Spot-IR should head to POI 2 first and then to POI 1.",
     {V1: [], T2: [], V2: [], T1: [T2]}),
])
def test_a_robots_own_trips_order_its_own_work_only(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "The IR camera checks both POIs and so does the RGB camera. The IR camera must have finished both of its scans before the RGB camera starts on either.",
    "The thermal imager covers both POIs and the colour camera covers both POIs. The thermal imager has to complete both its scans before the colour camera starts on either POI.",
])
def test_both_of_its_scans_before_either_is_the_whole_set(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


def test_a_singular_it_still_goes_place_by_place() -> None:
    assert read("Thermally inspect each POI and photograph each POI. Once its thermal scan is done, photograph it.") == \
        {T1: [], T2: [], V1: [T1], V2: [T2]}


@pytest.mark.parametrize("text", [
    "Could the robots use their IR and RGB cameras on both POIs, with the thermal camera going first at each one?",
    "Use both cameras on both POIs, the thermal one first at each one.",
])
def test_first_at_each_one_is_place_by_place(text: str) -> None:
    assert read(text) == {T1: [], V1: [T1], T2: [], V2: [T2]}


def test_a_sense_in_an_ordering_is_work_not_an_instrument() -> None:
    assert read("Take IR and RGB at every POI, with the RGB before the IR at each one.") == {V1: [], T1: [V1], V2: [], T2: [V2]}


@pytest.mark.parametrize("text", [
    "Photograph each POI, but only upon completion of the heat scan at that POI.",
    "Heat-scan both POIs. The photo of each POI may start only on completion of the heat scan there.",
])
def test_upon_completion_of_is_after(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T1], V2: [T2]}


@pytest.mark.parametrize("text", [
    "Heat-scan both POIs, and photograph both once the entire thermal survey is complete.",
    "Heat-scan POI 1 and POI 2; photograph both after the whole infrared pass is finished.",
    "Heat-scan POI 1 and POI 2; when these checks are done, photograph them.",
    "Heat-scan both POIs first, then, once both of those scans are over, photograph them.",
    "Heat scans of both POIs first; photos of both only on completion of that survey.",
])
def test_the_whole_of_the_work_said_before_orders_the_set(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


@pytest.mark.parametrize(("text", "want"), [
    ("Both sensors at both POIs, with the heat scan at each POI preceding the photo there.", {T1: [], V1: [T1], T2: [], V2: [T2]}),
    ("Both sensors at both POIs, with POI 2 fully wrapped up before POI 1 starts.", {T2: [], V2: [], T1: [T2, V2], V1: [T2, V2]}),
])
def test_preceding_and_wrapped_up_order_the_work(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan both POIs and photograph both; the only ordering constraint is that the photo of POI 1 comes before the heat scan of POI 1.",
     {V1: [], T1: [V1], T2: [], V2: []}),
    ("Heat scans and photos at both POIs, in any order; no sequencing is needed.", {T1: [], V1: [], T2: [], V2: []}),
    ("There's nothing special about the ordering: photograph and heat-scan POI 1 and POI 2.", {T1: [], V1: [], T2: [], V2: []}),
])
def test_an_order_said_to_be_the_only_one_or_none(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_no_sequencing_beside_an_order_said_is_refused() -> None:
    assert refused("Heat-scan POI 1 before photographing it; no sequencing needed.")


@pytest.mark.parametrize("text", [
    "At POI 1 the heat scan goes first and the photo afterwards; same thing at POI 2.",
    "At POI 1, heat scan then photo. Same deal for POI 2.",
    "At POI 1, thermal then visual. The same two checks for POI 2.",
])
def test_the_same_at_another_place_carries_the_order(text: str) -> None:
    assert read(text) == {T1: [], V1: [T1], T2: [], V2: [T2]}


def test_the_same_number_of_checks_that_disagrees_is_refused() -> None:
    assert refused("At POI 1, heat scan then photo. The same three checks for POI 2.")


@pytest.mark.parametrize(("text", "want"), [
    ("Tasks:\n1) heat scan of POI 1\n2) photo of POI 1 (after 1)\n3) photo of POI 2 (after 2)", {T1: [], V1: [T1], V2: [V1]}),
    ("1) photo of POI 1 2) heat scan of POI 1 (before 1) 3) photo of POI 2 (after step 2)", {T1: [], V1: [T1], V2: [T1]}),
    ("1) heat scan of POI 2\n2) photo of POI 2 (after 1)\nno photo of POI 1.", {T2: [], V2: [T2]}),
])
def test_numbered_items_said_after_one_another_by_number(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "1) photo of POI 1 2) heat scan of POI 1 (after 3)",
    "1) photo of POI 1 2) heat scan of POI 1 (after 2)",
])
def test_a_step_number_with_no_such_item_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize("text", [
    "The RGB robot goes out and photographs both POIs, and once it's done with both, the IR robot heads out and heat-scans both POIs.",
    "The RGB robot photographs POI 1 and POI 2, and when it is finished with them, the IR robot takes heat readings at both.",
])
def test_stages_told_by_robot_follow_one_another(text: str) -> None:
    assert read(text) == {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}


@pytest.mark.parametrize("text", [
    "Photograph both POIs and heat-scan POI 2. The heat scan of POI 1 should be the very last thing.",
    "Photograph POI 1 and POI 2, heat-scan POI 2, and heat-scan POI 1 last of all.",
    "Photograph both POIs and heat-scan POI 2; the heat scan of POI 1 is the last step.",
])
def test_the_last_thing_comes_after_all_the_work_before(text: str) -> None:
    assert read(text) == {V1: [], V2: [], T2: [], T1: [T2, V1, V2]}


def test_both_checks_read_at_one_place_are_refused() -> None:
    assert refused("The heat scan of POI 1 comes last: both visual checks and the heat scan at POI 2 first, then POI 1.")


@pytest.mark.parametrize("text", [
    "both robots -> POI 1 first (heat + photo), then both -> POI 2 (heat + photo)",
    "both robots -> the first POI first (photo and heat scan), then both -> the second POI (photo and heat scan)",
])
def test_arrows_to_places_are_steps_with_the_work_in_parentheses(text: str) -> None:
    assert read(text) == {V1: [], T1: [], V2: [T1, V1], T2: [T1, V1]}


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan and photograph both POIs. Photograph POI 2 only after the heat scan of POI 1 is done; otherwise there is no ordering.",
     {V1: [], T1: [], V2: [T1], T2: []}),
    ("There are no ordering constraints between the inspections at all: heat scans and photos of both POIs.",
     {V1: [], T1: [], V2: [], T2: []}),
])
def test_there_is_no_ordering_beyond_or_at_all(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_there_is_no_ordering_beside_an_order_said_is_refused() -> None:
    assert refused("Photograph POI 1 before heat-scanning it. There are no ordering constraints between the tasks.")


@pytest.mark.parametrize(("text", "want"), [
    ("Sequence: POI 2 (photo, then heat scan), then POI 1 (photo, then heat scan).", {V2: [], T2: [V2], V1: [T2], T1: [V1]}),
    ("POI 1 (heat scan then photo), then POI 2 (heat scan).", {T1: [], V1: [T1], T2: [V1]}),
])
def test_places_in_turn_each_with_its_work_in_parentheses(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_parenthesis_after_a_place_that_is_no_work_is_not_a_step() -> None:
    # the team describes a cone at POI 1 and a bucket at POI 2: the parentheses only agree
    assert read("Photograph POI 1 (the cone), then POI 2 (the bucket).") == {V1: [], V2: [V1]}
    assert refused("Photograph POI 1 (the ladder), then POI 2 (the shed).")


@pytest.mark.parametrize(("text", "want"), [
    # each clause has its own fronted place and its own order: said of that place alone
    ("Both sensors at both POIs. At POI 1 the photo comes first, at POI 2 the heat scan comes first.", {V1: [], T1: [V1], T2: [], V2: [T2]}),
    ("Both sensors at both POIs. At POI 2 thermal goes first, and at POI 1 visual goes first.", {T2: [], V2: [T2], V1: [], T1: [V1]}),
    ("Both sensors at both POIs. For POI 1 visual before thermal, for POI 2 thermal before visual.", {V1: [], T1: [V1], T2: [], V2: [T2]}),
])
def test_comma_joined_clauses_with_their_own_place_order_each_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_later_place_after_an_order_is_not_ordered_after_it() -> None:
    # the order is said at POI 1; the photo at POI 2 is a clause of its own
    assert read("At POI 1 do the heat scan first and then the photo, at POI 2 just a photo.") == {T1: [], V1: [T1], V2: []}
    # without a fronted place the "then" still orders the whole sentence
    assert read("Do the heat scan at POI 1 first, then photograph POI 1 and POI 2.") == {T1: [], V1: [T1], V2: [T1]}


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan POI 2 and after POI 1.", {T2: [], T1: [T2]}),
    ("Thermal at POI 1 and after at POI 2.", {T1: [], T2: [T1]}),
    ("Photograph the far POI and after the near one.", {V2: [], V1: [V2]}),
])
def test_and_after_with_only_a_place_behind_it_is_afterwards(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_and_after_a_clause_keeps_its_clause() -> None:
    # "after POI 1 is done" is a clause of its own, not "afterwards POI 1"
    assert sentences("Scan POI 2 and after POI 1 is done, photograph it.") == ["Scan POI 2 and after POI 1 is done, photograph it"]
    assert sentences("Scan POI 2 and after that POI 1.") == ["Scan POI 2 and after that POI 1"]
    assert read("Photograph POI 2 after POI 1.") == {V1: [], V2: [V1]}


@pytest.mark.parametrize(("text", "want"), [
    # "the same robot" is the robot said earlier in the same sentence, by name or by its sense
    ("Spot-IR scans POI 2. Spot-RGB photographs POI 1, and after that the same robot photographs POI 2.", {T2: [], V1: [], V2: [V1]}),
    ("Scan POI 2 thermally. Photograph POI 1, and after that the same robot checks POI 2.", {T2: [], V1: [], V2: [V1]}),
    ("Photograph POI 2. Heat-scan POI 1, and then the same robot checks POI 2.", {V2: [], T1: [], T2: [T1]}),
])
def test_the_same_robot_is_the_robot_of_its_own_sentence(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    # the label's sense is the work its places order; another label's work at those places is not ordered
    ("Thermal: POI 1 and then POI 2. Visual: POI 2.", {T1: [], T2: [T1], V2: []}),
    ("Heat camera - POI 2, then POI 1. Photos - POI 1.", {T2: [], T1: [T2], V1: []}),
    ("Spot IR: POI 1 first, after that POI 2. Spot RGB: POI 1 only.", {T1: [], T2: [T1], V1: []}),
])
def test_a_labels_place_order_orders_the_labels_work_only(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_place_order_with_no_label_orders_all_the_work_there() -> None:
    assert read("Do POI 1 and then POI 2, each with IR and RGB.") == {V1: [], T1: [], V2: [T1, V1], T2: [T1, V1]}
