""""then after that", "then afterwards": two words for one order, read as one "after that"."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2
from tests.language.test_frame_meaning import read as tasks


@pytest.mark.parametrize(("text", "graph"), [
    ("Heat-scan both points, then after that take photos of both.", {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}),
    ("Photo of poi_2 and then, after that, a heat scan of it.", {V2: [], T2: [V2]}),
    ("Check poi_1 with the IR camera, then afterwards photograph poi_1.", {T1: [], V1: [T1]}),
])
def test_then_after_that_is_one_order(text: str, graph: dict[str, list[str]]) -> None:
    assert tasks(text) == graph
