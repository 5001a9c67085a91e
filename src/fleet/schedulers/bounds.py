"""Makespan lower bounds that hold for the true (continuous-time) mission, shared by the back-ends
(CP-SAT's bound and infeasibility diagnosis, the MILP's bound and infeasibility hint).

`lower_bound` is what a Result reports when no solver proved more. It is the largest of:

- the critical path: every task starts after its predecessors end (shortest durations), after the
  release time and its window opens, and not before the fastest eligible robot can travel to its
  place from its start;
- per-capability load: the tasks only a group of robots can do (the robots eligible for some task)
  need their work (team tasks: size x the size-th fastest duration) plus one arrival at each of
  their places (from the nearest other place or robot start, at the group's top speed) from the
  group, between the release time and the end of the shortest tail after them.

Travel between places is a large part of a plan when tasks are spread out, and this bound counts
only one nearest-neighbour arrival per place, so on such missions it stays well below the best
schedules: read the gap as an upper limit on how far from optimal a schedule is.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

from fleet.model.mission import Mission
from fleet.schedulers.base import SolveParams
from fleet.schedulers.tables import tables

#: at most this many robot groups (distinct eligible sets) are tried for the load bound
MAX_GROUPS = 64


def min_team_duration(mission: Mission, tid: str) -> float:
    """The shortest a task can take: a team is at least as slow as its k-th fastest eligible robot."""
    durs = sorted(tables(mission).durations[tid].values())
    return durs[min(mission.task(tid).team_size, len(durs)) - 1]


def ready_time(mission: Mission, params: SolveParams, tid: str, finish: dict[str, float]) -> float:
    """The earliest a task may start from its predecessors' earliest ends and the release time
    (its window's opening not included)."""
    return max([params.release_time, *(finish[p] for p in mission.task(tid).after)])


def earliest_times(
    mission: Mission, params: SolveParams, arrival: Mapping[str, float] | None = None
) -> tuple[dict[str, float], dict[str, float]]:
    """task -> its earliest start and its earliest end: frozen work as it is (an end, no start),
    every other task started as soon as its predecessors, the release time, its window and (when
    given) `arrival[task]` allow, with its shortest (team) duration."""
    start: dict[str, float] = {}
    finish: dict[str, float] = {}
    for tid in mission.topological_order:
        frozen = params.frozen.get(tid)
        if frozen:
            finish[tid] = max(a.end for a in frozen)
            continue
        window = mission.task(tid).window
        ready = ready_time(mission, params, tid, finish)
        if window is not None:
            ready = max(ready, window[0])
        if arrival is not None and tid in arrival:
            ready = max(ready, arrival[tid])
        start[tid] = ready
        finish[tid] = ready + min_team_duration(mission, tid)
    return start, finish


def earliest_finish(mission: Mission, params: SolveParams) -> dict[str, float]:
    """task -> its earliest end (`earliest_times`)."""
    return earliest_times(mission, params)[1]


def static_bound(mission: Mission, params: SolveParams) -> float:
    """max(critical path with the shortest durations, release + total work / robots)."""
    work = sum(
        mission.task(tid).team_size * min(mission.duration(tid, r) for r in mission.eligible_robots(tid))
        for tid in mission.topological_order if not params.frozen.get(tid)
    )
    load = params.release_time + work / len(mission.robots) if work else 0.0
    return max([load, *earliest_finish(mission, params).values()], default=0.0)


def _nearest(mission: Mission, places: list[str], origins: Iterable[str]) -> dict[str, float]:
    """place -> distance (or table travel time) to the nearest origin other than itself."""
    pool = list(dict.fromkeys(origins))
    if mission.travel is not None:
        first = mission.robot_ids[0]
        return {p: min((mission.travel_time(first, o, p) for o in pool if o != p), default=0.0) for p in places}
    import numpy as np

    if not pool or not places:
        return dict.fromkeys(places, 0.0)
    a = np.array([mission.locations[o] for o in pool], dtype=float)
    b = np.array([mission.locations[p] for p in places], dtype=float)
    out: dict[str, float] = {}
    for lo in range(0, len(places), 512):  # blocks of 512 places keep the distance matrix small
        d = np.hypot(b[lo:lo + 512, None, 0] - a[None, :, 0], b[lo:lo + 512, None, 1] - a[None, :, 1])
        d[d == 0.0] = np.inf  # the place itself
        near = d.min(axis=1)
        out.update((p, float(x) if math.isfinite(x) else 0.0) for p, x in zip(places[lo:lo + 512], near, strict=True))
    return out


def lower_bound(mission: Mission, params: SolveParams | None = None) -> float:
    """A makespan lower bound for the true mission (module docstring); 0 without tasks."""
    params = params or SolveParams()
    task = dict(mission.task_index)
    free = [t for t in mission.topological_order if not params.frozen.get(t)]
    if not free:
        return max((a.end for ms in params.frozen.values() for a in ms), default=0.0)
    tab = tables(mission)
    eligible = {t: frozenset(tab.eligible[t]) for t in free}
    shortest = {t: min_team_duration(mission, t) for t in free}
    travel = mission.has_travel and not params.frozen  # frozen work moves robots: starts say nothing
    start_of = {r.id: r.start for r in mission.robots}
    # Critical path with arrival from the robots' starts.
    arrival = {
        tid: params.release_time + min(tab.travel(r, start_of[r], loc) for r in eligible[tid])
        for tid in free if travel and (loc := task[tid].location) is not None
    }
    head, finish = earliest_times(mission, params, arrival)
    best = max(finish.values(), default=0.0)
    tail: dict[str, float] = {}
    for tid in reversed(mission.topological_order):
        tail[tid] = max([0.0, *(tail[s] + shortest[s] for s in mission.successors[tid] if s in shortest)])
    # Per-capability load, with one arrival per place.
    groups = sorted(set(eligible.values()) | {frozenset(mission.robot_ids)}, key=len)
    if len(groups) > MAX_GROUPS:
        groups = [*groups[: MAX_GROUPS - 1], frozenset(mission.robot_ids)]
    if travel:  # the nearest other place or start, over all of them: a group's own pool is smaller
        places_all = sorted({loc for t in free if (loc := task[t].location) is not None})
        nearest = _nearest(mission, places_all, [*places_all, *(s for s in start_of.values() if s is not None)])
    for group in groups:
        tasks = [t for t in free if eligible[t] <= group]
        if not tasks:
            continue
        work = sum(task[t].team_size * shortest[t] for t in tasks)
        arrivals = 0.0
        if travel:
            places = sorted({loc for t in tasks if (loc := task[t].location) is not None})
            starts = {s for r in group if (s := start_of[r]) is not None}
            top = 1.0 if mission.travel is not None else max(mission.robot(r).speed for r in group)
            arrivals = sum(0.0 if p in starts else nearest[p] / top for p in places)
        after = min(tail[t] for t in tasks)
        best = max(best, params.release_time + (work + arrivals) / len(group) + after,
                   min(head[t] for t in tasks) + work / len(group) + after)
    return best if math.isfinite(best) else 0.0


def makespan_from_objective(mission: Mission, params: SolveParams, bound: float) -> float:
    """A makespan bound from a lower bound on eq. 1 (+ stability): every schedule has
    eq. 1 <= (alpha + beta * robots) * C_max + lambda * sum of each task's dearest crew cost, and
    the stability term is at most its weight per hinted task."""
    o = mission.objective
    per_time = o.alpha + o.beta * len(mission.robots)
    if per_time <= 0:
        return 0.0
    dearest = sum(
        mission.task(t).team_size * max(mission.cost(r, t) for r in mission.eligible_robots(t))
        for t in mission.task_ids if not params.frozen.get(t)
    )
    moved = params.stability * len(params.initial_schedule.by_task()) if params.initial_schedule else 0.0
    return max(0.0, (bound - o.lambda_ * dearest - moved) / per_time)
