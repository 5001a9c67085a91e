"""Item numbers inside one line ("1. ... 2. ..."), an order of the work said as a sentence of its own
("In that order.", "The steps in exactly this order."), and an order left to someone's discretion."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


def test_inline_item_numbers_are_items_and_order_nothing() -> None:
    assert read("1. Photo at POI 1. 2. Heat scan at POI 2.") == {V1: [], T2: []}


@pytest.mark.parametrize("text", [
    "1. Heat scan, POI 1. 2. Photo, POI 1. 3. Photo, POI 2. The steps in exactly this order.",
    "1) Heat scan, POI 1. 2) Photo, POI 1. 3) Photo, POI 2. In that order.",
    "Heat scan, POI 1. Photo, POI 1. Photo, POI 2. Items to be done in this order.",
])
def test_an_order_said_alone_chains_the_work_said_before(text: str) -> None:
    assert read(text) == {T1: [], V1: [T1], V2: [V1]}


def test_inline_numbers_out_of_count_are_not_items() -> None:
    # "2." after "POI 2." that counts nothing is no item number: still reported, not dropped
    assert refused("Photograph POI 2. 2. Heat scan POI 1.")


@pytest.mark.parametrize("text", [
    "Heat-scan and photograph POI 1, order at your discretion.",
    "Heat-scan and photograph POI 1. Sequence at operator discretion.",
])
def test_an_order_at_discretion_is_free(text: str) -> None:
    assert read(text) == {T1: [], V1: []}


def test_an_order_at_discretion_beside_an_order_said_is_refused() -> None:
    assert refused("Heat-scan POI 1, then photograph it. Sequence at your discretion.")


@pytest.mark.parametrize("text", [
    "Photograph POI 1. The heat scan of POI 1 is to follow it. POI 2: heat scan only.",
    "Photograph POI 1. A heat scan of the same point comes after that. POI 2: heat scan only.",
    "Photograph POI 1. Heat scan of POI 1 must follow it. Heat-scan POI 2 too.",
])
def test_work_said_to_follow_it_comes_after_the_sentence_before(text: str) -> None:
    assert read(text) == {V1: [], T1: [V1], T2: []}


def test_work_said_to_follow_it_with_nothing_before_is_refused() -> None:
    assert "is to follow it" in refused("The heat scan of POI 1 is to follow it. Photograph POI 1.")


@pytest.mark.parametrize("text", [
    "At both points, take the heat scan first and the photo after it.",
    "Heat-scan POI 1 and POI 2 first, and the photos after that.",
])
def test_work_after_and_said_after_it_is_the_later(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T1, T2] if "POI 1 and" in text else [T1], V2: [T1, T2] if "POI 1 and" in text else [T2]}


def test_the_same_pattern_said_again_after_a_colon_is_read_as_said() -> None:
    text = "Photograph POI 2, then heat-scan it. Same procedure for POI 1: photo, then heat scan."
    assert read(text) == {V2: [], T2: [V2], V1: [], T1: [V1]}


def test_the_same_pattern_with_no_order_after_the_colon_is_refused() -> None:
    assert "Same procedure" in refused("Photograph POI 2, then heat-scan it. Same procedure for POI 1: photo, heat scan.")


@pytest.mark.parametrize("text", [
    "Heat-scan POI 1 and POI 2. When both of these are finished, photograph both of them.",
    "Heat-scan POI 1 and POI 2; once both of them have been done, photos at both POIs.",
])
def test_both_of_those_done_is_the_two_said_before(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


@pytest.mark.parametrize("text", [
    "Cue 1: photo at POI 1. Cue 2: heat scan at POI 1, not before cue 1 is done.",
    "Step 1: photo at POI 1. Step 2: heat scan at POI 1, not before step 1.",
])
def test_not_before_a_labelled_item_is_after_it(text: str) -> None:
    assert read(text) == {V1: [], T1: [V1]}
