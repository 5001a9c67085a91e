"""Work referred back by "that one" after a comma: the place said after it is that work's."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read


@pytest.mark.parametrize(("text", "want"), [
    ("Take photos of both POIs and one heat reading, that one at the first POI.", {V1: [], V2: [], T1: []}),
    ("A thermal check of POI 1 plus a photo, this one of POI 2.", {T1: [], V2: []}),
    ("Heat-scan both POIs plus one picture, that one for POI 2.", {T1: [], T2: [], V2: []}),
])
def test_that_one_after_a_comma_is_the_work_just_named(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want
