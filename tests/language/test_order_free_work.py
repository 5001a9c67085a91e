"""Work said free of order: "can happen whenever" (that work waits for nothing, other work may wait
for it) and "there is no other ordering" (no order but those said)."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize("text", [
    "Heat-scan and photograph both POIs. Both heat scans come before the photo of POI 1; the photo of POI 2 may be done at any time.",
    "Heat-scan and photograph both POIs. Both heat scans come before the photo of POI 1, and the photo of POI 2 can go whenever.",
    "Heat-scan and photograph both POIs. Both heat scans come before the photo of POI 1; the photo of POI 2 can happen whenever it likes.",
])
def test_work_said_to_go_whenever_waits_for_nothing(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: []}


def test_work_said_to_go_whenever_may_still_come_before_other_work() -> None:
    text = "Photos and heat scans at both POIs. The photos can happen whenever, but both heat scans wait until the photo of POI 2 is done."
    assert read(text) == {V1: [], V2: [], T1: [V2], T2: [V2]}


@pytest.mark.parametrize("text", [
    "Photos and heat scans at both POIs. The photos can be done at any time, but only after the heat scan of POI 1.",
    "Photograph both POIs whenever, and thermally scan POI 1; the photos come after that scan.",
])
def test_an_order_into_work_said_to_go_whenever_is_refused(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize("text", [
    "Heat-scan and photograph both POIs. The heat scan of POI 2 comes before the photo of POI 1; there is no other ordering.",
    "Heat-scan and photograph both POIs. The heat scan of POI 2 comes before the photo of POI 1. There's no further sequencing.",
])
def test_no_other_ordering_is_none_but_those_said(text: str) -> None:
    assert read(text) == {T1: [], T2: [], V1: [T2], V2: []}


def test_no_ordering_with_an_order_said_is_still_refused() -> None:
    assert refused("Heat-scan and photograph both POIs, POI 2 first; there is no ordering.")
