"""A visit said not to happen ("don't go to POI 2", "do not visit the bucket") and a place said to be
out of the plan ("the bucket's not in the plan") take the work at that place out, as a negated
inspection does ("nothing at POI 2"); neither asks for a visit of its own, so each contradicts only
work asked for there by name."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, V1, refused
from tests.language.test_frame_meaning import read as tasks


@pytest.mark.parametrize(("text", "graph"), [
    ("Heat scan of poi_1. Do not visit poi_2.", {T1: []}),
    ("Both sensors at poi_1, and don't visit poi_2 at all.", {T1: [], V1: []}),
    ("Photograph the cone. Never go to the bucket.", {V1: []}),
    # a list with the place in it: the place left out, as "nothing at poi_2" leaves it
    ("Heat scans of poi_1 and poi_2; don't go to poi_2.", {T1: []}),
    # out of the plan, the list or the schedule
    ("Heat scan of the cone. The bucket's not in the plan.", {T1: []}),
    ("Both cameras on poi_1; poi_2 isn't on today's list.", {T1: [], V1: []}),
    ("Heat scans of both POIs; POI 2 is not included in the schedule.", {T1: []}),
])
def test_a_visit_ruled_out_leaves_the_other_work(text: str, graph: dict[str, list[str]]) -> None:
    assert tasks(text) == graph


def test_work_asked_by_name_at_a_place_not_to_be_visited_is_reported() -> None:
    assert any("Heat scan of POI 2" in s for s in refused("Heat scan of POI 2. Do not visit POI 2.")), refused(
        "Heat scan of POI 2. Do not visit POI 2.")

