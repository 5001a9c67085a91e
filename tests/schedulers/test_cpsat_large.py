"""Large missions (20 robots x 500 tasks): CP-SAT keeps its time limit and returns a verified
schedule no worse than greedy's. Timing targets are measured by the benchmark, not here."""

from __future__ import annotations

import dataclasses
import random

from fleet.model import FrozenDict, Mission, Objective, Robot, Task
from fleet.schedulers import solve
from fleet.verify import verify

CAPS = ("navigate", "manipulate", "inspect")


def large_mission(n_robots: int = 20, n_tasks: int = 500, seed: int = 0, travel: bool = True) -> Mission:
    """FLEET-style: capability masks, per-robot durations, 60 places in a 100 m square, a sparse
    precedence DAG and a few single-server points of interest."""
    rng = random.Random(seed)
    places = {f"p{k}": (rng.uniform(0, 100), rng.uniform(0, 100)) for k in range(60)}
    robots = [
        Robot(f"r{i}", frozenset(rng.sample(CAPS, rng.randint(1, 3))) | {CAPS[i % 3]},
              speed=rng.choice([0.8, 1.0, 1.5]), start=rng.choice(list(places)) if travel else None)
        for i in range(n_robots)
    ]
    tasks: list[Task] = []
    for j in range(n_tasks):
        cap = rng.choice(CAPS)
        after = tuple(sorted({f"t{rng.randrange(j)}" for _ in range(rng.choice([0, 0, 1, 2]))})) if j else ()
        able = [r.id for r in robots if cap in r.capabilities]
        tasks.append(
            Task(
                f"t{j}",
                durations=FrozenDict({r: float(rng.randint(5, 60)) for r in able}),
                requires=frozenset({cap}),
                location=rng.choice(list(places)) if travel else None,
                after=after,
                uses=(f"poi{rng.randrange(5)}",) if rng.random() < 0.1 else (),
            )
        )
    return Mission(
        f"large-{n_robots}x{n_tasks}-{seed}", tuple(robots), tuple(tasks),
        locations=FrozenDict(places) if travel else FrozenDict(),
        resources=FrozenDict({f"poi{k}": 1 for k in range(5)}),
        objective=Objective(alpha=1.0, beta=0.01, lambda_=0.1),
    )


def test_large_mission_returns_verified_schedule_no_worse_than_greedy() -> None:
    m = large_mission(n_robots=10, n_tasks=200, seed=3)
    greedy = solve(m, solver="greedy")
    res = solve(m, solver="cpsat", time_limit=3.0, threads=2)
    assert verify(m, res).ok
    assert greedy.objective is not None and res.objective is not None
    assert res.objective <= greedy.objective + 1e-9
    assert res.runtime_s < 3.0 + 1.0  # the limit is a promise; the margin absorbs a loaded 2-core machine
    assert res.message.startswith("large mission")


def test_cold_large_mission_is_re_routed_by_the_local_search_and_beats_both_heuristics() -> None:
    m = large_mission(n_robots=10, n_tasks=200, seed=1)
    greedy = solve(m, solver="greedy")
    auction = solve(m, solver="auction")
    seen = []
    res = solve(m, solver="cpsat", time_limit=2.0, threads=2, callbacks=[seen.append])
    assert verify(m, res).ok
    assert res.objective is not None and greedy.objective is not None and auction.objective is not None
    assert res.objective < min(greedy.objective, auction.objective) - 1e-6
    assert "local search took the" in res.message
    assert res.solver == res.extra["made_by"] == "local-search" and res.fallback_from == "cpsat"
    assert "local-search" in [p.solver for p in seen]
    # A hinted solve searches on from the hint and never hands back worse.
    again = solve(m, solver="cpsat", time_limit=1.5, threads=2, initial_schedule=res.schedule)
    assert verify(m, again).ok and again.objective is not None
    assert again.objective <= res.objective + 1e-6


def test_large_mission_with_a_team_task_gets_the_local_search() -> None:
    m = large_mission(n_robots=10, n_tasks=200, seed=2)
    shared = next(t for t in m.tasks if len(m.eligible_robots(t.id)) >= 2 and not t.uses)
    m = m.with_tasks([dataclasses.replace(t, team_size=2) if t is shared else t for t in m.tasks])
    greedy = solve(m, solver="greedy")
    res = solve(m, solver="cpsat", time_limit=1.5, threads=2)
    assert verify(m, res).ok and res.objective is not None and greedy.objective is not None
    assert res.objective <= greedy.objective + 1e-9
    assert "large mission" in res.message and "local" in res.message
    crew = {a.robot for a in res.schedule.by_task()[shared.id]}
    assert len(crew) == 2
