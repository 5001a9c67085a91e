"""Orders said by the user's own labels ("Step 2:", "objective one", "item (b)", "(ii)"), fronted
"before" clauses of places, work carried over by "the same" said before the work again, and
orders after a parenthesis of every instrument."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize(("text", "want"), [
    ("Step 1: photograph the far POI. Step 2: heat-scan the far POI. Step 3: photograph the near POI.",
     {V2: [], T2: [V2], V1: [T2]}),
    ("Step one - thermal scan of POI 1; step two - visual check of POI 2.", {T1: [], V2: [T1]}),
])
def test_steps_are_in_turn(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Objective one: photograph POI 2. Objective two: thermal scan of POI 2, after objective one.", {V2: [], T2: [V2]}),
    ("We need (a) a heat scan of POI 1 and (b) a photo of POI 1. Item (b) is to start only after item (a).", {T1: [], V1: [T1]}),
    ("We need (a) a heat scan of POI 1 and (b) a photo of POI 1. Item (a) must be done before item (b).", {T1: [], V1: [T1]}),
    ("The robots will (i) photograph both POIs and (ii) heat-scan POI 2, with (ii) starting only after (i) is done at both POIs.",
     {V1: [], V2: [], T2: [V1, V2]}),
    ("Tasks: (1) a photo of POI 1, (2) a heat scan of POI 2. Item (2) has to come after item (1).", {V1: [], T2: [V1]}),
])
def test_an_order_said_by_label(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_labels_alone_order_nothing() -> None:
    assert read("Objective one: photograph POI 2. Objective two: thermal scan of POI 1.") == {V2: [], T1: []}


def test_an_order_by_a_label_no_item_has_is_refused() -> None:
    assert refused("Objective one: photograph POI 2. Objective two: thermal scan of POI 2, after objective three.")


@pytest.mark.parametrize("text", [
    "Heat scans and photos at both POIs. Before anything at POI 2, finish all the work at POI 1.",
    "Prior to starting on POI 2, finish POI 1. Heat scans and photos at both POIs.",
])
def test_a_fronted_before_clause_of_places(text: str) -> None:
    got = read(text)
    assert got[V2] == got[T2] == [T1, V1] and got[T1] == got[V1] == []


@pytest.mark.parametrize("text", [
    "Take a photo of POI 1 and after, a heat scan of POI 1.",
    "Photograph POI 1 and after, thermally scan it.",
])
def test_and_after_then_a_comma_is_afterwards(text: str) -> None:
    assert read(text) == {V1: [], T1: [V1]}


@pytest.mark.parametrize("text", [
    "begin at POI 1 (both cameras), POI 2 after (both cameras)",
    "handle the near POI first (both sensors), then the far one",
])
def test_a_parenthesis_of_every_instrument(text: str) -> None:
    assert read(text) == {V1: [], T1: [], V2: [T1, V1], T2: [T1, V1]}


@pytest.mark.parametrize("text", [
    "At POI 2 do the photo, then the heat scan. Same thing at POI 1: photo, then heat scan.",
    "At POI 2 do the photo, then the heat scan. Same at POI 1 - photo, then heat scan.",
])
def test_the_same_before_the_work_said_again_is_a_label(text: str) -> None:
    assert read(text) == {V2: [], T2: [V2], V1: [], T1: [V1]}


def test_a_place_then_a_bare_same() -> None:
    assert read("POI 2 - photo and heat scan. POI 1 - same, but only once POI 2's finished.") == \
        {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}


def test_the_same_way_after_a_place() -> None:
    assert read("Photograph POI 1, then heat-scan it. Next do POI 2, same way (photo then heat scan).") == \
        {V1: [], T1: [V1], V2: [T1], T2: [V2]}


def test_an_elided_place_first_orders_its_sentences_work_only() -> None:
    assert read("The heat robot should scan both POIs, POI 2 first. The colour robot photographs POI 2.") == \
        {T2: [], T1: [T2], V2: []}


def test_each_of_them_after_one_place_is_both() -> None:
    assert read("We want POI 1 done first, both cameras, then POI 2, both cameras. At each of them the heat scan goes before the photo.") == \
        {T1: [], V1: [T1], T2: [V1], V2: [T2]}


def test_everything_there_then_its_work_and_the_same_two_things() -> None:
    assert read("POI 2 first, everything there, photo and heat scan, then POI 1, same two things.") == \
        {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}


def test_then_said_twice_is_one_step() -> None:
    assert read("Heat-scan POI 2 and then, only after that, photograph it.") == {T2: [], V2: [T2]}


def test_a_first_at_each_of_two_places() -> None:
    assert read("Photos and heat scans of both POIs: the photo first at POI 2, the heat scan first at POI 1.") == \
        {V2: [], T2: [V2], T1: [], V1: [T1]}


def test_a_negated_order_by_label_is_not_read_as_the_order() -> None:
    assert refused("We need (a) a heat scan of POI 1 and (b) a photo of POI 1. Item (b) must not start after item (a).")


@pytest.mark.parametrize("text", [
    "Please finish everything at POI 2 and after go to POI 1. Photos and heat scans at both POIs.",
    "Photos and heat scans at both POIs. Do POI 2 and after move on to POI 1.",
])
def test_after_before_an_imperative_is_afterwards(text: str) -> None:
    got = read(text)
    assert got[V1] == got[T1] == [T2, V2] and got[V2] == got[T2] == []


def test_after_before_a_gerund_stays_a_preposition() -> None:
    assert read("Photograph POI 1 and after scanning it thermally, photograph POI 2.") == {T1: [], V1: [], V2: [T1]}


def test_the_same_with_its_work_in_a_parenthesis() -> None:
    assert read("Heat-scan POI 2, then photograph it, and after all of that the same happens at POI 1 (heat scan first, then photo).") == \
        {T2: [], V2: [T2], T1: [V2], V1: [T1]}


def test_it_after_a_robots_clause_at_the_same_place_is_the_other_robot() -> None:
    assert read("The IR robot should scan POI 1, and then the colour robot should photograph POI 1 after it.") == {T1: [], V1: [T1]}
