"""Greedy list scheduling by earliest finish time, with travel, windows, resources and teams.

At each step the (ready task, robot) pair that would finish first is placed at the end of that
robot's queue. Candidate finish times only grow as robots and resources fill up, so a heap with
lazy re-evaluation keeps this near O(n log n) per robot instead of rescanning every pair each step.
It is the fallback of last resort and the default warm start, so it never needs more than one pass.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Sequence
from dataclasses import dataclass

from fleet.model.mission import Mission
from fleet.model.schedule import Assignment, Progress, Result, Status
from fleet.schedulers.base import Clock, SolveParams, finish, notify
from fleet.schedulers.tables import tables
from fleet.schedulers.timeline import lay_down

INF = float("inf")


@dataclass
class _RobotState:
    free_at: float = 0.0
    location: str | None = None


class GreedyScheduler:
    name = "greedy"

    def solve(self, mission: Mission, params: SolveParams) -> Result:
        clock = Clock.of(params)
        placed, reason = list_schedule(mission, params)
        if reason:
            return finish(self.name, mission, Status.UNKNOWN, runtime_s=clock.elapsed, message=reason)
        result = finish(self.name, mission, Status.FEASIBLE, placed, runtime_s=clock.elapsed)
        if result.objective is not None and result.makespan is not None:
            notify(params, Progress(result.runtime_s, result.objective, result.makespan, solver=self.name))
        return result


def list_schedule(mission: Mission, params: SolveParams, deadline: float | None = None) -> tuple[list[Assignment], str]:
    """Place every task; returns the assignments, or an empty list and the reason it got stuck (or
    that time.perf_counter() passed `deadline`)."""
    # Frozen work is laid down first, in time order, so robots and resources start where it leaves them.
    frozen = lay_down(mission, params.frozen)
    robots = {r.id: _RobotState(frozen.free_at[r.id], frozen.here[r.id]) for r in mission.robots}
    timelines = frozen.timelines(mission)
    end: dict[str, float] = dict(frozen.end)
    out: list[Assignment] = list(frozen.assignments)

    order = {tid: i for i, tid in enumerate(mission.topological_order)}
    waiting = {t.id: sum(1 for p in t.after if p not in end) for t in mission.tasks if t.id not in end}
    heap: list[tuple[float, int, str, tuple[str, ...]]] = []
    tab = tables(mission)
    leg, durations, task_of = tab.travel, tab.durations, tab.task
    successors = dict(mission.successors)
    base: dict[str, float] = {}  # earliest start from predecessors, release and window: fixed once ready

    def evaluate(tid: str, team: Sequence[str]) -> tuple[float, float, list[tuple[str, float, str | None]]]:
        task = task_of[tid]
        ready = base[tid]
        legs = []
        loc = task.location
        for rid in team:
            st = robots[rid]
            travel = leg(rid, st.location, loc) if loc else 0.0
            if st.free_at + travel > ready:
                ready = st.free_at + travel
            legs.append((rid, travel, st.location if loc else None))
        row = durations[tid]
        d = row[team[0]] if len(team) == 1 else max(row[r] for r in team)
        # earliest() on one resource may push past another's free slot: iterate to a common start.
        # Each pass either stops or moves to a later interval end, of which there are finitely many.
        while task.uses:
            nxt = ready
            for res in task.uses:
                nxt = timelines[res].earliest(nxt, d)
            if nxt == ready:
                break
            ready = nxt
        return ready, ready + d, legs

    def finish_on(tid: str, rid: str) -> float:
        """evaluate(tid, (rid,))[1], without building the legs (most evaluations are of this kind)."""
        task = task_of[tid]
        if task.uses:
            return evaluate(tid, (rid,))[1]
        st = robots[rid]
        ready = base[tid]
        at = st.free_at + (leg(rid, st.location, task.location) if task.location else 0.0)
        return (at if at > ready else ready) + durations[tid][rid]

    def pick_team(tid: str) -> tuple[str, ...] | None:
        task = task_of[tid]
        if task.team_size == 1:
            return None
        ranked = sorted(
            tab.eligible[tid],
            key=lambda r: (
                robots[r].free_at + (leg(r, robots[r].location, task.location) if task.location else 0.0)
                + durations[tid][r],
                r,
            ),
        )
        return tuple(ranked[: task.team_size])

    def push(tid: str) -> None:
        task = task_of[tid]
        ready = params.release_time
        for p in task.after:
            if end[p] > ready:
                ready = end[p]
        if task.window is not None and task.window[0] > ready:
            ready = task.window[0]
        base[tid] = ready
        team = pick_team(tid)
        if team is not None:
            _, f, _ = evaluate(tid, team)
            heapq.heappush(heap, (f, order[tid], tid, team))
            return
        for rid in tab.eligible[tid]:
            heapq.heappush(heap, (finish_on(tid, rid), order[tid], tid, (rid,)))

    for tid, n in waiting.items():
        if n == 0:
            push(tid)
    remaining = set(waiting)
    pops = 0
    while heap:
        pops += 1
        if deadline is not None and pops % 256 == 0 and time.perf_counter() > deadline:
            return [], "greedy ran out of time"
        f, _, tid, team = heapq.heappop(heap)
        if tid not in remaining:
            continue
        task = task_of[tid]
        if task.team_size > 1:
            fresh_team = pick_team(tid)
            assert fresh_team is not None
            if fresh_team != team:
                _, f2, _ = evaluate(tid, fresh_team)
                heapq.heappush(heap, (f2, order[tid], tid, fresh_team))
                continue
        f2 = finish_on(tid, team[0]) if len(team) == 1 else evaluate(tid, team)[1]
        if f2 > f + 1e-9:
            heapq.heappush(heap, (f2, order[tid], tid, team))  # stale: state moved on since it was pushed
            continue
        s, f2, legs = evaluate(tid, team)
        if task.window is not None and f2 > task.window[1] + 1e-9:
            # Finishing times only grow, so this pair can never meet the deadline; drop it.
            if not any(entry[2] == tid for entry in heap):
                return [], f"greedy cannot finish task {tid!r} by its deadline {task.window[1]:g}"
            continue
        remaining.discard(tid)
        end[tid] = f2
        for rid, travel, origin in legs:
            out.append(Assignment(tid, rid, s, f2, origin, travel))
            robots[rid].free_at = f2
            if task.location is not None:
                robots[rid].location = task.location
        for res in task.uses:
            timelines[res].add(s, f2)
        for succ in successors[tid]:
            if succ in waiting:
                waiting[succ] -= 1
                if waiting[succ] == 0:
                    push(succ)
    if remaining:
        stuck = sorted(remaining, key=order.__getitem__)
        return [], f"greedy could not place {len(stuck)} task(s), first {stuck[0]!r}"
    return out, ""
