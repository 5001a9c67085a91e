"""Ordinals over places said by description ("POI 1 first and the second point next"), a free order
said as a phrase of its own checked against the orders read, leave to go first, nominal
preconditions ("X is a prerequisite for Y") and quantified work at a place ("every task at POI 1")."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused

ALL1 = {V1: [], T1: [], V2: [T1, V1], T2: [T1, V1]}


@pytest.mark.parametrize(("text", "want"), [
    ("Take a photo at POI 2 first and at the first point afterwards.", {V2: [], V1: [V2]}),
    ("Heat-scan poi_1 first and the second point of interest last.", {T1: [], T2: [T1]}),
    ("Heat-scan POI 2 first and the first POI second.", {T2: [], T1: [T2]}),
    ("Heat-scan the first and second POIs.", {T1: [], T2: []}),
])
def test_an_ordinal_after_a_place_orders_it_beside_a_place_said_by_rank(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Heat-scan the two POIs and then take their photos, in whatever order.",
    "Take a photo of POI 2 and then POI 1 (in any order).",
    "Heat-scan both points, then photograph both; the sequence does not matter.",
    "Heat-scan POI 1 before photographing it, no ordering constraints.",
])
def test_a_free_order_beside_an_order_said_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize("text", [
    "Heat-scan and photograph both points in no particular order.",
    "Heat-scan and photograph the two POIs; the sequence does not matter.",
])
def test_a_free_order_alone_adds_none(text: str) -> None:
    assert read(text) == {T1: [], V1: [], T2: [], V2: []}


def test_a_free_order_of_the_rest_keeps_the_order_said() -> None:
    assert read("Heat-scan and photograph both POIs, the photo of POI 1 after the heat scan of POI 2; otherwise in any order.") \
        == {T1: [], V1: [T2], T2: [], V2: []}


@pytest.mark.parametrize("text", [
    "Heat-scan and photograph POI 2. The photo could start before the heat scan.",
    "Heat-scan and photograph POI 2. The heat scan is allowed to go ahead of the photo.",
    "Heat-scan and photograph POI 2. The heat scan may precede the photo.",
])
def test_leave_to_go_first_is_refused_not_read_as_an_order(text: str) -> None:
    assert any("before" in s or "ahead" in s or "precede" in s for s in refused(text))


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan and photograph POI 2. The heat scan is a prerequisite for the photo.", {T2: [], V2: [T2]}),
    ("Heat-scan and photograph POI 2. Finishing the photo is a precondition for the start of the heat scan.", {V2: [], T2: [V2]}),
    ("Photos of both POIs are prerequisites to the heat scans of both POIs.", {V1: [], V2: [], T1: [V1, V2], T2: [V1, V2]}),
])
def test_a_precondition_said_as_a_noun_orders_the_work(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_negated_precondition_is_refused() -> None:
    assert refused("Heat-scan and photograph POI 2. The heat scan is not a prerequisite for the photo.")


@pytest.mark.parametrize("text", [
    "Heat-scan and photograph both POIs. Each task at POI 1 has to be done before any job at POI 2 starts.",
    "Both sensors at both POIs; all checks at POI 1 come before every measurement at POI 2.",
])
def test_quantified_work_at_a_place_is_all_the_work_there(text: str) -> None:
    assert read(text) == ALL1


@pytest.mark.parametrize(("text", "want"), [
    # with no stop before it, the free order is said of the work just before it
    ("Photograph poi_1, then take both readings at poi_2 in either order.", {V1: [], V2: [V1], T2: [V1]}),
    ("spot_ir scans poi_2 and then poi_1; spot_rgb photographs both points in any order it likes.", {T2: [], T1: [T2], V1: [], V2: []}),
    # after a stop, all the work of its sentence, with no order among it
    ("Heat-scan POI 1 only once its photo is done. Also a heat scan of poi_2 and a photo of poi_2, in any order.",
     {V1: [], T1: [V1], T2: [], V2: []}),
])
def test_a_free_order_is_said_of_the_work_it_stands_by(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_free_order_checked_against_a_later_order_of_its_work() -> None:
    assert refused("Heat-scan both POIs, in any order. POI 2 first.")
    assert read("Heat-scan both POIs, in any order. Then photograph POI 1.") == {T1: [], T2: [], V1: [T1, T2]}


def test_a_reason_after_an_order_said_again_is_a_remark() -> None:
    text = "Photograph POI 2 and heat-scan it. The heat scan goes first; it must be in this order, since the camera robot is warm."
    assert read(text) == {T2: [], V2: [T2]}
    # a reason that names work or a place is not a remark
    assert refused("Photograph POI 2, then heat-scan it, in that order because POI 1 comes later.")
