"""Numbered lists one item a line ("1. ...") and a "Sequence:" heading over them, and the words of a
free order said of a scope or of the rest ("within a POI the order doesn't matter", "for the others
no order", "the schedule is unconstrained")."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused

P1FIRST = {V1: [], T1: [], V2: [T1, V1], T2: [T1, V1]}


def test_numbered_lines_are_items_and_do_not_order_them() -> None:
    assert read("Tasks:\n1. photograph POI 2\n2. heat-scan POI 1") == {V2: [], T1: []}


def test_numbered_lines_with_an_order_word_in_an_item_keep_it() -> None:
    text = "1. Heat-scan POI 1 and POI 2.\n2. Once both thermal scans are done, photograph both POIs."
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


@pytest.mark.parametrize("text", [
    "Sequence:\n1. IR and RGB at POI 1\n2. IR and RGB at POI 2",
    "In this order:\n1) POI 1 with both cameras\n2) POI 2 with both cameras\nAt a POI the sequence does not matter.",
    "Order:\n- POI 1, IR and RGB\n- POI 2, IR and RGB",
])
def test_a_sequence_heading_over_numbered_lines_orders_the_items(text: str) -> None:
    assert read(text) == P1FIRST


def test_a_sequence_label_with_items_on_one_line_is_refused_not_dropped() -> None:
    assert "Sequence" in refused("Sequence: 1) IR and RGB at POI 1 2) IR and RGB at POI 2")


@pytest.mark.parametrize("text", [
    "Both cameras at both POIs, POI 1 first. Within each POI, the order is free.",
    "Both cameras at both POIs, POI 1 before POI 2, the checks in any order at each.",
])
def test_a_free_order_within_each_place_beside_an_order_of_places(text: str) -> None:
    assert read(text) == P1FIRST


def test_a_free_order_within_a_place_is_refused_when_an_order_there_is_said() -> None:
    assert refused("Heat scan, then photo, at each POI. Within a POI the order doesn't matter.")


@pytest.mark.parametrize("text", [
    "Heat-scan and photograph both POIs. The photo of POI 2 comes after the heat scan of POI 1; for the rest, no order.",
    "Heat-scan and photograph both POIs. The photo of POI 2 comes after the heat scan of POI 1. Among the others no ordering.",
])
def test_no_order_for_the_others_adds_none(text: str) -> None:
    assert read(text) == {T1: [], V1: [], T2: [], V2: [T1]}


def test_an_unconstrained_schedule_is_a_free_order() -> None:
    assert read("Heat-scan and photograph both POIs; the timing is unconstrained.") == {T1: [], V1: [], T2: [], V2: []}
    assert refused("Heat-scan and photograph both POIs, POI 2 first; the schedule is unconstrained.")


def test_within_each_place_is_at_each_place() -> None:
    assert read("Photos and heat scans at both POIs, the photo first within each POI.") == {V1: [], T1: [V1], V2: [], T2: [V2]}


@pytest.mark.parametrize("text", [
    "Order of operations: heat scan of POI 2, then photo of POI 2.",
    "Run order - POI 2 heat scan, then POI 2 photo.",
])
def test_an_order_label_with_a_qualifier_labels_the_order_after_it(text: str) -> None:
    assert read(text) == {T2: [], V2: [T2]}


P2FIRST = {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}


@pytest.mark.parametrize("text", [
    "Photos and heat scans at both POIs. The order is: POI 2 first, then POI 1.",
    "Photos and heat scans at both POIs. The sequence should be the bucket, then the cone.",
    "Photos and heat scans at both POIs; the order we want is POI 2 before POI 1.",
])
def test_the_order_is_labels_the_order_said_after_it(text: str) -> None:
    assert read(text) == P2FIRST


@pytest.mark.parametrize("text", [
    "Photos and heat scans at both POIs; the order is left to the scheduler.",
    "Photos and heat scans at both POIs, and the sequence of the points is up to the planner.",
])
def test_an_order_left_to_the_scheduler_is_free(text: str) -> None:
    assert read(text) == {V1: [], T1: [], V2: [], T2: []}


@pytest.mark.parametrize("text", [
    "Photos and heat scans at both POIs, POI 2 first; the order is left to the scheduler.",
    "Photos and heat scans at both POIs. The order is important.",
])
def test_an_order_left_free_beside_an_order_or_said_to_matter_is_refused(text: str) -> None:
    assert refused(text)


def test_a_bullet_ends_at_its_line() -> None:
    # the line after the last bullet is a sentence of its own, not part of that item's work
    text = "- photo of POI 1\n- heat scan of POI 2\n- photo of POI 2\nThe photo of POI 1 comes before the heat scan of POI 2."
    assert read(text) == {V1: [], V2: [], T2: [V1]}
    assert read("Plan:\n- photo of POI 1\n- then heat scan of POI 1") == {V1: [], T1: [V1]}
