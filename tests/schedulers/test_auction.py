"""Auction allocator: epsilon-optimal rounds, tie-breaking, and verified schedules on random missions."""

from __future__ import annotations

import itertools
import random

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fleet.bench.missions import generate
from fleet.model.mission import FrozenDict, Mission, Objective, Robot, Task
from fleet.model.schedule import Status
from fleet.schedulers import solve
from fleet.schedulers.auction import assign
from fleet.verify import verify
from tests.strategies import missions


def _brute_force(cost: list[list[float | None]]) -> float:
    """Cheapest assignment of every bidder (rows) to distinct objects (columns), by enumeration."""
    n, m = len(cost), len(cost[0])
    best = float("inf")
    for perm in itertools.permutations(range(m), n):
        if all(cost[i][j] is not None for i, j in enumerate(perm)):
            best = min(best, sum(cost[i][j] for i, j in enumerate(perm)))  # type: ignore[misc]
    return best


@pytest.mark.parametrize("seed", range(25))
def test_forward_auction_is_epsilon_optimal(seed: int) -> None:
    rng = random.Random(seed)
    n, m = rng.randint(1, 4), rng.randint(4, 6)
    cost = [[round(rng.uniform(0, 20), 2) for _ in range(m)] for _ in range(n)]
    options = {f"b{i}": sorted((cost[i][j], 0.0, f"o{j}") for j in range(m)) for i in range(n)}
    eps = 0.01
    won = assign(options, eps)
    assert len(won) == n and len(set(won.values())) == n  # everyone served, no object twice
    total = sum(cost[int(b[1:])][int(o[1:])] for b, o in won.items())
    assert total <= _brute_force(cost) + n * eps + 1e-9


def test_priced_out_bidder_stays_out_instead_of_looping() -> None:
    # Two bidders want the single object they are both eligible for; one must give up.
    options = {"b0": [(1.0, 1.0, "o0")], "b1": [(2.0, 2.0, "o0")]}
    won = assign(options, 0.01)
    assert won == {"b0": "o0"}


def test_equal_bids_go_to_the_lower_robot_id() -> None:
    m = Mission("tie", (Robot("r2"), Robot("r1")), (Task("a", duration=2.0),))
    res = solve(m, solver="auction")
    assert res.schedule.robot_of() == {"a": "r1"}


def test_round_assigns_each_robot_its_best_task() -> None:
    # Two robots, two ready tasks: the assignment, not each robot's greedy first choice, decides.
    m = Mission(
        "rounds",
        (Robot("r1"), Robot("r2")),
        (Task("a", durations=FrozenDict({"r1": 1.0, "r2": 10.0})), Task("b", durations=FrozenDict({"r1": 2.0, "r2": 3.0}))),
        objective=Objective(lambda_=0.0),
    )
    res = solve(m, solver="auction")
    assert verify(m, res).ok
    assert res.schedule.robot_of() == {"a": "r1", "b": "r2"}
    assert res.makespan == 3.0


def test_large_mission_verifies() -> None:
    m = generate(20, 500, seed=0)
    res = solve(m, solver="auction", time_limit=10.0)
    assert res.status is Status.FEASIBLE
    assert verify(m, res).ok


def test_unreachable_deadline_reports_why() -> None:
    m = Mission("late", (Robot("r1"),), (Task("a", duration=5.0), Task("b", duration=5.0, window=(0.0, 6.0), after=("a",))))
    res = solve(m, solver="auction")
    assert res.status is Status.UNKNOWN and "deadline" in res.message and "'b'" in res.message


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(missions(max_tasks=9, objectives=True), st.sampled_from([0.0, 3.5]))
def test_random_missions_verify(mission: Mission, release_time: float) -> None:
    res = solve(mission, solver="auction", release_time=release_time)
    assert res.status is Status.FEASIBLE, res.message
    report = verify(mission, res)
    assert report.ok, report.violations
    assert all(a.start >= release_time - 1e-9 for a in res.schedule.assignments)


@pytest.mark.timeout(60)
@pytest.mark.parametrize("duration", [2.5e7, 5e7])
def test_bidding_ends_when_equal_bids_are_too_large_for_a_tiny_price_step(duration: float) -> None:
    # Two robots bidding the same 5e7 s for two tasks (together the largest supported horizon): a
    # fixed 1e-9 price step is below the floats' resolution there (7.5e-9), so prices never moved.
    robots = (Robot("a", frozenset({"x"})), Robot("b", frozenset({"x"})))
    m = Mission("huge", robots, (Task("t1", duration=duration, requires=frozenset({"x"})),
                                 Task("t2", duration=duration, requires=frozenset({"x"}))))
    res = solve(m, solver="auction", time_limit=0.5)
    assert res.status is Status.FEASIBLE and {a.robot for a in res.schedule.assignments} == {"a", "b"}


def test_out_of_time_auction_returns_greedy_schedule() -> None:
    import time

    m = generate(5, 30, seed=0)
    res = solve(m, solver="auction", time_limit=0.5, started=time.perf_counter() - 10.0)
    assert res.solver == "greedy" and res.fallback_from == "auction" and "ran out of time" in res.message
    assert verify(m, res).ok
