"""The "auto" portfolio: greedy and the auction first, then CP-SAT; the best verified schedule comes back."""

from __future__ import annotations

import itertools
import time

import pytest

from fleet.bench.missions import generate
from fleet.model import FrozenDict, Task
from fleet.model.schedule import Progress, Status
from fleet.schedulers import available, get_scheduler, solve
from fleet.verify import verify
from tests.schedulers.test_cpsat import mission, travel_mission


def test_auto_is_the_default_and_listed_first() -> None:
    assert available()[0] == "auto" and "cpsat" in available()
    assert get_scheduler("auto").name == "auto"


def test_greedy_is_the_first_incumbent_and_cpsat_improves_it() -> None:
    # Earliest-finish greedy: a on r2 [0, 3], c on r1 [0, 5], then b on r2 [3, 9]; the optimum is b on r1,
    # a then c on r2: makespan 7.
    m = mission(
        [Task("a", durations=FrozenDict({"r1": 6.0, "r2": 3.0})), Task("b", durations=FrozenDict({"r1": 6.0, "r2": 6.0})),
         Task("c", durations=FrozenDict({"r1": 5.0, "r2": 4.0}))]
    )
    seen: list[Progress] = []
    greedy = solve(m, solver="greedy")
    res = solve(m, time_limit=5.0, threads=2, callbacks=[seen.append])
    assert verify(m, res).ok
    assert seen[0].solver == "greedy" and seen[0].makespan == greedy.makespan
    assert res.solver == "cpsat" and res.status is Status.OPTIMAL
    assert res.makespan == 7.0 and greedy.makespan == 9.0
    assert [p.solver for p in res.history] == [p.solver for p in seen]
    assert all(a.objective > b.objective for a, b in itertools.pairwise(seen))
    assert res.fallback_from is None


def test_time_limit_is_kept_and_greedy_stands_when_cpsat_cannot_start() -> None:
    m = travel_mission()
    t0 = time.perf_counter()
    res = solve(m, time_limit=0.001, threads=1)
    assert time.perf_counter() - t0 < 0.5
    assert verify(m, res).ok and res.feasible
    assert res.solver == "greedy" and res.fallback_from == "cpsat" and res.message


def test_infeasible_mission_reports_the_family() -> None:
    m = mission([Task("a", duration=4), Task("b", duration=1, after=("a",), window=(0, 3))])
    res = solve(m, time_limit=5.0, threads=2)
    assert res.status is Status.INFEASIBLE and "window" in res.message


@pytest.mark.parametrize(("robots", "tasks", "seed", "limit"), [(3, 12, 0, 2.0), (10, 100, 1, 1.0), (20, 500, 0, 0.5)])
def test_auto_is_never_worse_than_a_heuristic_it_ran(robots: int, tasks: int, seed: int, limit: float) -> None:
    m = generate(robots, tasks, seed, teams=0.05)
    res = solve(m, time_limit=limit, threads=1)
    assert verify(m, res).ok and res.objective is not None
    ran = res.extra["heuristics"]
    assert "greedy" in ran and res.extra["made_by"]
    assert all(res.objective <= value + 1e-9 for value in ran.values())
    # What the portfolio ran is what each heuristic alone makes (both are deterministic).
    for name in ran:
        alone = solve(m, solver=name, time_limit=60.0)
        assert verify(m, alone).ok and ran[name] == pytest.approx(alone.objective)


def test_auto_returns_the_auction_schedule_when_it_beats_greedy_and_nothing_improves_it() -> None:
    # 20 x 500 has no CP-SAT model (too large) and without a warm start no local search runs either:
    # the better heuristic's schedule itself must come back, named after it.
    m = generate(20, 500, 0, teams=0.05)
    greedy, auction = solve(m, solver="greedy"), solve(m, solver="auction", time_limit=60.0)
    assert verify(m, greedy).ok and verify(m, auction).ok
    assert auction.objective is not None and greedy.objective is not None and auction.objective < greedy.objective
    res = solve(m, time_limit=60.0, threads=1, warm_start=False)
    assert verify(m, res).ok
    assert res.objective == pytest.approx(auction.objective)
    assert res.solver == "auction" and res.extra["made_by"] == "auction" and res.fallback_from == "cpsat"
    assert res.history[-1].solver == "auction"
