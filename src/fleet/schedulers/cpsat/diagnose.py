"""Say which constraint family makes a mission infeasible, where that can be told.

First cheap static checks (a window too short for the task, a deadline the predecessors make
unreachable), then re-solves of copies of the mission with one family removed each: if dropping
the deadlines makes it feasible, the deadlines are to blame.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

from fleet.model.mission import Mission, Task
from fleet.schedulers.base import Clock, SolveParams
from fleet.schedulers.bounds import earliest_finish, min_team_duration, ready_time

#: family -> how to remove it from (mission, params)
Relaxation = Callable[[Mission, SolveParams], tuple[Mission, SolveParams]]


def _tasks(m: Mission, f: Callable[[Task], Task]) -> Mission:
    return m.with_tasks(f(t) for t in m.tasks)


RELAXATIONS: dict[str, Relaxation] = {
    "window": lambda m, p: (_tasks(m, lambda t: dataclasses.replace(t, window=None)), p),
    "precedence": lambda m, p: (_tasks(m, lambda t: dataclasses.replace(t, after=())), p),
    "resource": lambda m, p: (_tasks(m, lambda t: dataclasses.replace(t, uses=())), p),
    "travel": lambda m, p: (_tasks(m, lambda t: dataclasses.replace(t, location=None)), p),
    "frozen/release": lambda m, p: (m, dataclasses.replace(p, frozen={}, release_time=0.0)),
}


def static_reason(mission: Mission, params: SolveParams) -> str:
    """A window too short for its task, or a deadline the predecessors make unreachable (the
    first such task in topological order); "" when neither."""
    finish = earliest_finish(mission, params)
    for tid in mission.topological_order:
        task = mission.task(tid)
        if params.frozen.get(tid) or task.window is None:
            continue
        d = min_team_duration(mission, tid)
        if task.window[0] + d > task.window[1] + 1e-9:
            return (
                f"window: task {tid!r} needs {d:g} s but its window [{task.window[0]:g}, {task.window[1]:g}] "
                f"is shorter"
            )
        if finish[tid] > task.window[1] + 1e-9:
            ready = ready_time(mission, params, tid, finish)
            chain = [p for p in task.after if finish[p] == ready]
            why = f"its predecessors end at {ready:g} at the earliest ({chain[0]!r})" if chain else (
                f"nothing may start before {ready:g}")
            return (
                f"window vs precedence: task {tid!r} cannot end by its deadline {task.window[1]:g}: {why}, "
                f"and it takes {d:g} s"
            )
    return ""


def diagnose(
    mission: Mission, params: SolveParams, clock: Clock, feasible: Callable[[Mission, SolveParams, float], bool | None]
) -> str:
    """A one-line reason; `feasible(mission, params, seconds)` re-solves a relaxed copy."""
    reason = static_reason(mission, params)
    if reason:
        return reason
    candidates = [name for name in RELAXATIONS if _applies(name, mission, params)]
    blamed: list[str] = []
    for i, name in enumerate(candidates):
        budget = clock.remaining / (len(candidates) - i + 1)
        if budget < 0.05:
            break
        m2, p2 = RELAXATIONS[name](mission, params)
        if feasible(m2, p2, budget):
            blamed.append(name)
    if blamed:
        return f"{' or '.join(blamed)}: the mission becomes feasible without its {' or '.join(blamed)} constraints"
    if candidates:
        return "no single constraint family is to blame: " + ", ".join(candidates) + " together conflict"
    return "the robots cannot fit the tasks"


def _applies(name: str, mission: Mission, params: SolveParams) -> bool:
    tasks = mission.tasks
    return {
        "window": any(t.window is not None for t in tasks),
        "precedence": any(t.after for t in tasks),
        "resource": any(t.uses for t in tasks),
        "travel": mission.has_travel,
        "frozen/release": bool(params.frozen) or params.release_time > 0,
    }[name]
