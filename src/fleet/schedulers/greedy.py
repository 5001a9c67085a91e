"""Greedy list scheduling by earliest finish time, with travel, windows, resources and teams.

At each step the (ready task, robot) pair that would finish first is placed at the end of that
robot's queue. The plain tasks' finish times sit in a numpy matrix (a robot's column is re-timed
when it takes a task); the others' only grow as robots and resources fill up, so a heap with lazy
re-evaluation holds them. It is the fallback of last resort and the first schedule of "auto", so it
never needs more than one pass (0.3-0.5 s at 50 robots x 2 000 tasks).
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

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
    that time.perf_counter() passed `deadline`).

    The plain tasks (one robot, no resource, no window) keep their finish time on every robot in
    one matrix, updated a robot's column at a time with numpy when that robot takes a task (the
    same floats as the scalar rule); the others (teams, resources, windows) go through a heap with
    lazy re-evaluation. Each step takes the smaller of the matrix's minimum and the heap's top,
    ties by topological order, then robot id, as one heap of all pairs would."""
    # Frozen work is laid down first, in time order, so robots and resources start where it leaves them.
    frozen = lay_down(mission, params.frozen)
    robots = {r.id: _RobotState(frozen.free_at[r.id], frozen.here[r.id]) for r in mission.robots}
    timelines = frozen.timelines(mission)
    end: dict[str, float] = dict(frozen.end)
    out: list[Assignment] = list(frozen.assignments)

    topo = mission.topological_order
    order = {tid: i for i, tid in enumerate(topo)}
    waiting = {t.id: sum(1 for p in t.after if p not in end) for t in mission.tasks if t.id not in end}
    heap: list[tuple[float, int, str, tuple[str, ...]]] = []
    tab = tables(mission)
    leg, durations, task_of = tab.travel, tab.durations, tab.task
    successors = dict(mission.successors)
    base: dict[str, float] = {}  # earliest start from predecessors, release and window: fixed once ready

    # The matrix: rows in topological order, columns in robot-id order (the heap's tie-break).
    cols = sorted(robots)
    col_of = {r: c for c, r in enumerate(cols)}
    plain = [(t := task_of[tid]).team_size == 1 and not t.uses and t.window is None for tid in topo]
    n = len(topo)
    dur = np.full((n, len(cols)), INF)
    for i, tid in enumerate(topo):  # rows of tasks that are not plain stay out of `ends` by ready_base
        for r, d in durations[tid].items():
            dur[i, col_of[r]] = d
    places = tab.places
    place_of, coords = places.index, places.coordinates
    loc_index = np.array([place_of.get(task_of[tid].location or "", 0) for tid in topo], dtype=np.int64)
    located = np.array([task_of[tid].location is not None for tid in topo], dtype=bool)
    speeds = np.array([tab.speed[r] for r in cols])
    free = np.array([robots[r].free_at for r in cols])  # robots[r].free_at per column
    at_place = np.array([-1 if (p := robots[r].location) is None else place_of[p] for r in cols])
    travel_row = places.row

    ready_base = np.full(n, INF)  # base per row while the task waits in the matrix, else inf
    ends = np.full((n, len(cols)), INF)  # finish time of each waiting plain task on each robot

    def update_column(rid: str) -> None:
        c = col_of[rid]
        st = robots[rid]
        if places.names:
            at = travel_row(st.location)[loc_index]
            if coords:
                at = at / tab.speed[rid]
            at = np.where(located, st.free_at + at, st.free_at)
        else:
            at = np.full(n, st.free_at)
        ends[:, c] = np.maximum(at, ready_base) + dur[:, c]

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

    def legs_to(place: str) -> np.ndarray:
        """Travel of every robot (column) from where it is to `place` (coordinates; hypot is
        symmetric to the bit, so the row from the place serves)."""
        return np.where(at_place >= 0, travel_row(place)[at_place] / speeds, 0.0)

    def pick_team(tid: str) -> tuple[str, ...] | None:
        task = task_of[tid]
        if task.team_size == 1:
            return None
        if coords:  # the k robots that would finish it first alone, ties by id (the columns' order)
            i = order[tid]
            alone = (free + legs_to(task.location) if task.location else free) + dur[i]
            ranked_cols = np.argsort(alone, kind="stable")[: task.team_size]
            return tuple(cols[c] for c in ranked_cols.tolist() if alone[c] < INF)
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
        i = order[tid]
        if plain[i]:
            ready_base[i] = ready
            if task.location is None:
                ends[i] = np.maximum(free, ready) + dur[i]
            elif coords:
                ends[i] = np.maximum(free + legs_to(task.location), ready) + dur[i]
            else:
                for rid in tab.eligible[tid]:
                    st = robots[rid]
                    at = st.free_at + leg(rid, st.location, task.location)
                    ends[i, col_of[rid]] = (at if at > ready else ready) + durations[tid][rid]
            return
        team = pick_team(tid)
        if team is not None:
            _, f, _ = evaluate(tid, team)
            heapq.heappush(heap, (f, i, tid, team))
            return
        for rid in tab.eligible[tid]:
            heapq.heappush(heap, (evaluate(tid, (rid,))[1], i, tid, (rid,)))

    remaining = set(waiting)
    for tid in topo:
        if tid in waiting and waiting[tid] == 0:
            push(tid)
    steps = 0
    while remaining:
        steps += 1
        if deadline is not None and steps % 64 == 0 and time.perf_counter() > deadline:
            return [], "greedy ran out of time"
        i, c = divmod(int(ends.argmin()), len(cols))
        best = (float(ends[i, c]), i, topo[i], (cols[c],))  # a matrix entry is always current
        chosen: tuple[str, tuple[str, ...]] | None = None
        # Heap entries that sort before it are popped and checked, as in one heap of all pairs.
        while heap and (best[0] == INF or heap[0] < best):
            f, k, tid, team = heapq.heappop(heap)
            if tid not in remaining:
                continue
            task = task_of[tid]
            if task.team_size > 1:
                fresh_team = pick_team(tid)
                assert fresh_team is not None
                if fresh_team != team:
                    heapq.heappush(heap, (evaluate(tid, fresh_team)[1], k, tid, fresh_team))
                    continue
            f2 = evaluate(tid, team)[1]
            if f2 > f + 1e-9:
                heapq.heappush(heap, (f2, k, tid, team))  # stale: state moved on since it was pushed
                continue
            if task.window is not None and f2 > task.window[1] + 1e-9:
                # Finishing times only grow, so this pair can never meet the deadline; drop it.
                if not any(entry[2] == tid for entry in heap):
                    return [], f"greedy cannot finish task {tid!r} by its deadline {task.window[1]:g}"
                continue
            chosen = (tid, team)
            break
        if chosen is None:
            if best[0] == INF:
                break
            chosen = (topo[i], (cols[c],))
            ends[i, :] = INF
            ready_base[i] = INF
        tid, team = chosen
        s, f2, legs = evaluate(tid, team)
        task = task_of[tid]
        remaining.discard(tid)
        end[tid] = f2
        for rid, travel, origin in legs:
            out.append(Assignment(tid, rid, s, f2, origin, travel))
            robots[rid].free_at = free[col_of[rid]] = f2
            if task.location is not None:
                robots[rid].location = task.location
                at_place[col_of[rid]] = place_of[task.location]
            update_column(rid)
        for res in task.uses:
            timelines[res].add(s, f2)
        for succ in successors[tid]:
            if succ in waiting:
                waiting[succ] -= 1
                if waiting[succ] == 0:
                    push(succ)
    if remaining:
        stuck_tasks = sorted(remaining, key=order.__getitem__)
        return [], f"greedy could not place {len(stuck_tasks)} task(s), first {stuck_tasks[0]!r}"
    return out, ""
