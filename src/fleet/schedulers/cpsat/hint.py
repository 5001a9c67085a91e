"""Turn a schedule (the greedy one, or the caller's) into a complete CP-SAT hint on the grid.

The schedule's times are in seconds and its durations exact; on the grid durations are rounded up,
so the times are recomputed: tasks are re-timed as early as possible in the schedule's own order
(same robots, same sequence per robot and per resource), which keeps the hint feasible whenever the
schedule was.
"""

from __future__ import annotations

import itertools
from collections import defaultdict

from fleet.model.mission import Mission
from fleet.model.schedule import Schedule
from fleet.schedulers.base import SolveParams
from fleet.schedulers.cpsat.grid import Grid
from fleet.schedulers.cpsat.variables import Variables


def grid_times(
    m: Mission, g: Grid, params: SolveParams, schedule: Schedule
) -> dict[str, tuple[int, tuple[str, ...]]] | None:
    """task -> (start tick, robots) re-timed on the grid, or None when the schedule is partial."""
    by_task = schedule.by_task()
    if set(by_task) != set(m.task_ids):
        return None
    order = {tid: i for i, tid in enumerate(m.topological_order)}
    tasks = sorted(by_task, key=lambda t: (min(a.start for a in by_task[t]), order[t]))
    end: dict[str, int] = {}
    out: dict[str, tuple[int, tuple[str, ...]]] = {}
    free: dict[str, int] = defaultdict(int)
    where: dict[str, str | None] = {r.id: r.start for r in m.robots}
    res_ends: dict[str, list[int]] = defaultdict(list)
    release = g.up(params.release_time)
    for tid in tasks:
        robots = tuple(sorted(a.robot for a in by_task[tid]))
        if any(r not in g.seconds_of[tid] for r in robots) and tid not in params.frozen:
            return None
        frozen = params.frozen.get(tid)
        task = m.task(tid)
        if frozen:
            s, e = g.down(min(a.start for a in frozen)), g.up(max(a.end for a in frozen))
        else:
            s = max(release, g.up(task.window[0])) if task.window is not None else release
            s = max([s, *(end[p] for p in task.after)])
            for r in robots:
                travel = g.travel(r, where[r], task.location) if task.location else 0
                s = max(s, free[r] + travel)
            for res in task.uses:
                ends = sorted(res_ends[res])
                cap = m.resources[res]
                if len(ends) >= cap:
                    s = max(s, ends[-cap])
            e = s + max(g.duration(tid, r) for r in robots)
        end[tid] = e
        out[tid] = (s, robots)
        for r in robots:
            free[r] = max(free[r], e)
            if m.task(tid).location is not None:
                where[r] = m.task(tid).location
        for res in m.task(tid).uses:
            res_ends[res].append(e)
    return out


def add_hint(v: Variables, schedule: Schedule) -> bool:
    """Hint every decision variable from the schedule; False when it could only be hinted in part."""
    model = v.model
    times = grid_times(v.mission, v.grid, v.params, schedule)
    if times is None:
        for tid, members in schedule.by_task().items():
            tv = v.tasks.get(tid)
            if tv is None or tv.frozen:
                continue
            chosen = {a.robot for a in members}
            for r in tv.choices:
                model.add_hint(tv.presence[r], r in chosen)
        return False
    ends: dict[str, int] = {}
    for tid, (s, robots) in times.items():
        tv = v.tasks[tid]
        e = s + max(tv.durations[r] for r in robots)
        ends[tid] = e
        if tv.frozen:
            continue
        model.add_hint(tv.start, s)
        model.add_hint(tv.end, e)
        if tv.size is not None:
            model.add_hint(tv.size, e - s)
        for r in tv.choices:
            model.add_hint(tv.presence[r], r in robots)
    assert v.makespan is not None
    model.add_hint(v.makespan, max(ends.values(), default=0))
    for r, c in v.completion.items():
        model.add_hint(c, max((ends[t] for t, (_, rs) in times.items() if r in rs), default=0))
    for r, arcs in v.arcs.items():
        index = {tid: k for k, tid in enumerate(v.nodes[r], start=1)}
        seq = sorted((t for t, (_, rs) in times.items() if r in rs), key=lambda t: times[t][0])
        used = set()
        if not seq:
            used.add((0, 0))
        else:
            path = [0, *(index[t] for t in seq), 0]
            used.update(itertools.pairwise(path))
        for (a, b), lit in arcs.items():
            if a == b and a != 0:
                continue  # self loops are the negated presence literals, hinted above
            model.add_hint(lit, (a, b) in used)
    return True
