"""A calendar deadline of the whole request ("by end of day", "by COB") says nothing about the
tasks; a deadline tied to work ("by the time POI 1 is done") is not one of them."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize(("text", "want"), [
    ("By end of day we need a heat scan of both POIs.", {T1: [], T2: []}),
    ("Photograph POI 2 by COB, and heat-scan it.", {V2: [], T2: []}),
    ("What we want by the end of the working day: photos of POI 1, then POI 2.", {V1: [], V2: [V1]}),
])
def test_a_calendar_deadline_is_no_part_of_the_work(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


def test_a_deadline_tied_to_other_work_is_not_dropped() -> None:
    assert refused("Photograph POI 1 by the time the heat scan of POI 2 begins.")
