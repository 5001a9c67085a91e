""""The second spot" after a place preposition or an inspection verb is a point of interest by rank
(elsewhere "the second Spot" may be a robot); a numbered list under "Steps:" or "Procedure:" is
done in turn, and an item that says its own order ("Once both are done, ...") keeps it; a list of
"Tasks:" names work in no order."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan both spots and take a photo at just the second spot.", {T1: [], T2: [], V2: []}),
    ("Photograph the first spot.", {V1: []}),
    ("Scan the first spot with the IR camera, and photograph the second spot.", {T1: [], V2: []}),
])
def test_a_spot_by_rank_is_a_place(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("head", ["Steps:", "Procedure:", "Running order:"])
def test_numbered_steps_are_done_in_turn(head: str) -> None:
    text = f"{head}\n1. photo of POI 2\n2. heat scan of POI 2\n3. photo of POI 1"
    assert read(text) == {V2: [], T2: [V2], V1: [T2]}


def test_a_step_that_says_its_own_order_keeps_it() -> None:
    text = "Procedure:\n1. heat scans at POI 1 and POI 2.\n2. Once both heat scans are done, photos at POI 1 and POI 2."
    assert read(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


def test_a_list_of_tasks_has_no_order() -> None:
    assert read("Tasks:\n1. photo of POI 2\n2. heat scan of POI 1") == {V2: [], T1: []}
