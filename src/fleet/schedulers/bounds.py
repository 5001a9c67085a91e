"""Makespan lower bounds that hold for the true (continuous-time) mission, shared by the back-ends
(CP-SAT's bound and infeasibility diagnosis, the MILP's bound and infeasibility hint)."""

from __future__ import annotations

from fleet.model.mission import Mission
from fleet.schedulers.base import SolveParams


def min_team_duration(mission: Mission, tid: str) -> float:
    """The shortest a task can take: a team is at least as slow as its k-th fastest eligible robot."""
    durs = sorted(mission.duration(tid, r) for r in mission.eligible_robots(tid))
    return durs[min(mission.task(tid).team_size, len(durs)) - 1]


def ready_time(mission: Mission, params: SolveParams, tid: str, finish: dict[str, float]) -> float:
    """The earliest a task may start from its predecessors' earliest ends and the release time
    (its window's opening not included)."""
    return max([params.release_time, *(finish[p] for p in mission.task(tid).after)])


def earliest_finish(mission: Mission, params: SolveParams) -> dict[str, float]:
    """task -> its earliest end: frozen work as it is, every other task started as soon as its
    predecessors, the release time and its window allow, with its shortest (team) duration."""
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
        finish[tid] = ready + min_team_duration(mission, tid)
    return finish


def static_bound(mission: Mission, params: SolveParams) -> float:
    """max(critical path with the shortest durations, release + total work / robots)."""
    work = sum(
        mission.task(tid).team_size * min(mission.duration(tid, r) for r in mission.eligible_robots(tid))
        for tid in mission.topological_order if not params.frozen.get(tid)
    )
    load = params.release_time + work / len(mission.robots) if work else 0.0
    return max([load, *earliest_finish(mission, params).values()], default=0.0)
