"""The advance reader on moving at the same time, said with its subject, its leave and its negation
in any order ("they're not allowed to move simultaneously", "it's fine for both to move at once"),
as a noun ("no simultaneous movement"), and the manner put aside ("skip the turn-taking")."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_leapfrog_reading import TEAM, _alternating, _reading


@pytest.mark.parametrize(("text", "chained"), [
    # leave to move at once: each robot's legs a chain of their own
    ("Walk 12 m in 4 m legs; the spots are permitted to move in parallel.", False),
    ("Walk 12 m in 4 m legs; it is okay for the two robots to go concurrently.", False),
    ("Walk 12 m in 4 m legs; both may walk together.", False),
    ("Walk 12 m in 4 m legs; they're free to move whenever they like.", False),
    ("Walk 12 m in 4 m legs; concurrent motion is acceptable.", False),
    ("Walk 12 m in 4 m legs; neither spot waits on the other.", False),
    ("Walk 12 m in 4 m legs; dispense with the alternation.", False),
    ("Walk 12 m in 4 m legs; don't bother with turn-taking.", False),
    # the same denied: one at a time
    ("Walk 12 m in 4 m legs; the spots aren't allowed to move concurrently.", True),
    ("Walk 12 m in 4 m legs; never advance them both at the same time.", True),
    ("Walk 12 m in 4 m legs, without any parallel movement.", True),
    ("Walk 12 m in 4 m legs; at no time may the two be in motion together.", True),
    ("Walk 12 m in 4 m legs; one spot should stay always still.", True),
    # ... or denied after it
    ("Walk 12 m in 4 m legs; moving concurrently is prohibited.", True),
    ("Walk 12 m in 4 m legs; parallel motion isn't permitted.", True),
])
def test_moving_at_the_same_time(text: str, chained: bool) -> None:
    legs, linked = _reading(text)
    assert linked == chained
    assert sorted(legs) == sorted(_alternating("spot_a", 4, 3))


@pytest.mark.parametrize("text", [
    # the manner put aside, under a negation, asks for it: not read as independence
    "Walk 12 m in 4 m legs; don't forget about taking turns.",
    "Walk 12 m in 4 m legs; never skip the alternation.",
    # moving when the other stops is no leave to move at any time
    "Walk 12 m in 4 m legs; each moves whenever the other one stops.",
])
def test_negated_or_conditioned_leave_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, TEAM)
