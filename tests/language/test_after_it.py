"""', and after it <work>': after the work just said; "after it" before a verb is the place's work."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read


@pytest.mark.parametrize(("text", "want"), [
    ("A heat scan of POI 2, and after it a photo of POI 2.", {T2: [], V2: [T2]}),
    ("Photograph POI 1 and after it the heat scan.", {V1: [], T1: [V1]}),
    # "after it" before a verb is the work of the place said before
    ("Photograph POI 1 after it is heat-scanned.", {T1: [], V1: [T1]}),
])
def test_after_it_before_the_next_work_is_after_the_work_just_said(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want
