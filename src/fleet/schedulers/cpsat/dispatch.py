"""A better warm start for job-shop-like missions: priority dispatching with restarts.

Greedy's earliest-finish rule schedules short operations first and leaves the long job chains for
the end, which on flexible job shops gives makespans twice the optimum (Brandimarte Mk10: 437 vs
197). Here a ready task is chosen by "most work remaining" (the longest chain of shortest
durations still ahead of it, plus its own) among those that can start earliest, and placed on the
robot that finishes it first; a few seeded restarts perturb the priorities and the best schedule
is kept. It only handles missions without travel, resources, windows, teams or frozen work (the
rest are left to greedy).
"""

from __future__ import annotations

import random

from fleet.model.mission import Mission
from fleet.model.schedule import Assignment
from fleet.schedulers.base import Clock, SolveParams
from fleet.schedulers.tables import tables


def applies(mission: Mission, params: SolveParams) -> bool:
    return not (
        params.frozen
        or mission.has_travel
        or any(t.uses or t.window is not None or t.team_size > 1 for t in mission.tasks)
    )


def _one_pass(mission: Mission, params: SolveParams, tail: dict[str, float], rng: random.Random, noise: float
              ) -> list[Assignment]:
    free = dict.fromkeys(mission.robot_ids, params.release_time)
    end: dict[str, float] = {}
    waiting = {t.id: len(t.after) for t in mission.tasks}
    ready = [t for t, n in waiting.items() if n == 0]
    weight = {t: tail[t] * (1.0 + rng.uniform(-noise, noise)) for t in tail}
    durations, task = tables(mission).durations, tables(mission).task
    out: list[Assignment] = []
    while ready:
        best: tuple[float, float, str, str, float] | None = None
        release = {tid: max([params.release_time, *(end[p] for p in task[tid].after)]) for tid in ready}
        for tid in ready:
            for r, d in durations[tid].items():
                s = max(release[tid], free[r])
                key = (s, -weight[tid], tid, r, s + d)
                if best is None or key < best:
                    best = key
        assert best is not None
        s, _, tid, r, f = best
        # Non-delay: among tasks startable at s, prefer most work remaining, then the earliest finish.
        options = []
        for cand in ready:
            for rr, d in durations[cand].items():
                st = max(release[cand], free[rr])
                if st <= s + 1e-9:
                    options.append((-weight[cand], st + d, cand, rr, st))
        _, f, tid, r, s = min(options)
        out.append(Assignment(tid, r, s, f))
        free[r] = f
        end[tid] = f
        ready.remove(tid)
        for succ in mission.successors[tid]:
            waiting[succ] -= 1
            if waiting[succ] == 0:
                ready.append(succ)
    return out


def dispatch(mission: Mission, params: SolveParams, clock: Clock, budget: float, restarts: int = 30
             ) -> list[Assignment] | None:
    """Best of a few dispatching passes within `budget` seconds, or None when it does not apply."""
    if not applies(mission, params) or not mission.tasks:
        return None
    tail: dict[str, float] = {}
    durations = tables(mission).durations
    for tid in reversed(mission.topological_order):
        own = min(durations[tid].values())
        tail[tid] = own + max([0.0, *(tail[s] for s in mission.successors[tid])])
    rng = random.Random(params.seed)
    best: list[Assignment] | None = None
    best_span = float("inf")
    stop = clock.elapsed + budget
    for k in range(restarts):
        placed = _one_pass(mission, params, tail, rng, 0.0 if k == 0 else 0.3)
        span = max((a.end for a in placed), default=0.0)
        if span < best_span:
            best, best_span = placed, span
        if clock.elapsed >= stop:
            break
    return best
