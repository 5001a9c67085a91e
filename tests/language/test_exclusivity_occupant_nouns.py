"""One of anything per place at a time is the one-robot rule, whatever the occupant is called; one piece
of work per place at a time is not."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import load_team
from tests.language.houses import TEAMS, four_task_resources

CROSS_TEAM = load_team(TEAMS / "cross_modal.yaml")
WORK = "Inspect POI 1 and POI 2 thermally and visually. "
EXCLUSIVE = {"poi_1": 1, "poi_2": 1}


@pytest.mark.parametrize("text", [
    "One technician per site at a time.",
    "Only one guest per location at once.",
    "A single crawler per POI at any one time.",
])
def test_one_occupant_per_place_at_a_time_is_the_rule(text: str) -> None:
    assert four_task_resources(WORK + text, CROSS_TEAM) == EXCLUSIVE


def test_one_piece_of_work_per_place_at_a_time_is_no_rule() -> None:
    with pytest.raises(PartialReading):
        build_mission(WORK + "One scan per site at a time.", CROSS_TEAM)
