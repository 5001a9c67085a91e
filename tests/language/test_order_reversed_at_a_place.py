"""An order among the work at one place said again at another place: "at POI 2 the other way round"
reverses it there, and "At POI 2, X first, then Y" after other sentences is that place's order only."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize("text", [
    "At the first POI, the photo goes before the heat scan. At the second POI the other way round.",
    "Photograph POI 1 and then heat-scan it; for POI 2 it is the reverse order.",
    "At POI 1 take the picture first, then the thermal image; POI 2 is the other way around.",
])
def test_the_other_way_round_at_another_place_reverses_the_order_there(text: str) -> None:
    assert read(text) == {V1: [], T1: [V1], T2: [], V2: [T2]}


def test_the_reversed_order_may_be_said_again_after_a_colon() -> None:
    text = "At POI 1 the heat scan comes before the photo. At POI 2 it goes the other way round: photo first, then heat scan."
    assert read(text) == {T1: [], V1: [T1], V2: [], T2: [V2]}


@pytest.mark.parametrize("text", [
    # the order said after the colon is not the reverse
    "At POI 1 the heat scan comes before the photo. At POI 2 it goes the other way round: heat scan first.",
    # no order among the work said before
    "Heat-scan and photograph both POIs. At POI 2 the other way round.",
])
def test_a_reversal_with_no_order_to_reverse_or_contradicted_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize("text", [
    "Heat-scan POI 1, then photograph it. At POI 2, photo first, then heat scan.",
    "Heat-scan POI 1, then photograph it. At POI 2 a photo first and then a heat scan.",
])
def test_first_then_under_one_place_in_front_orders_that_place_only(text: str) -> None:
    assert read(text) == {T1: [], V1: [T1], V2: [], T2: [V2]}


def test_again_beside_the_same_order_at_a_new_place_is_as_before() -> None:
    text = "At POI 1 a heat scan, then a photo. At POI 2 a heat scan, then a photo again."
    assert read(text) == {T1: [], V1: [T1], T2: [], V2: [T2]}


@pytest.mark.parametrize("text", [
    "Photograph POI 1. Then photograph POI 1 again.",  # a second photo, which one task cannot carry
    "Photograph POI 1. Photograph it once more.",
])
def test_again_of_work_asked_already_is_refused(text: str) -> None:
    assert refused(text)
