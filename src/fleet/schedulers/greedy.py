"""Greedy list scheduling by earliest finish time, with travel, windows, resources and teams.

At each step the (ready task, robot) pair that would finish first is placed at the end of that
robot's queue. A robot's candidates change only when the robot moves on, so each robot keeps its
ready single-robot tasks in arrays and recomputes their finish times in one vectorised pass when
it is placed, instead of re-evaluating pair by pair: with hundreds of ready tasks per robot a
pairwise heap re-evaluates each of them after every placement. Finish times ignoring resources
are lower bounds, so tasks that use a resource are evaluated exactly only when they could win.
Team tasks, which depend on several robots, stay in a heap with lazy re-evaluation.
It is the fallback of last resort and the default warm start, so it never needs more than one pass.
"""

from __future__ import annotations

import heapq
import math
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from fleet.model.mission import Mission
from fleet.model.schedule import Assignment, Progress, Result, Status
from fleet.schedulers.base import Clock, SolveParams, finish, notify
from fleet.schedulers.tables import Tables, tables
from fleet.schedulers.timeline import lay_down

INF = float("inf")
#: a candidate: (finish, topological index, task, team); tuples compare as the selection rule
Candidate = tuple[float, int, str, tuple[str, ...]]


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


class _Pool:
    """The ready single-robot tasks one robot may do. Lists are the record (a dead slot has base
    inf); numpy copies of them are brought up to date only when a robot has many candidates."""

    #: up to this many live candidates a plain loop is faster than the arrays' per-call overhead
    SMALL = 32

    def __init__(self) -> None:
        self.base: list[float] = []
        self.dur: list[float] = []
        self.x: list[float] = []  # nan where the task has no location
        self.y: list[float] = []
        self.order: list[int] = []
        self.tids: list[str] = []
        self.located: list[str | None] = []
        self.slot: dict[str, int] = {}
        self.alive = 0
        self.unlocated = 0  # slots, live or dead, without a location (their travel is 0, not nan)
        self._synced = 0
        self._arr = np.empty((0, 5))  # base, dur, x, y, order

    def __len__(self) -> int:
        return len(self.base)

    def add(self, tid: str, base: float, dur: float, loc: str | None, xy: tuple[float, float] | None, order: int) -> None:
        if len(self.base) >= 2 * self.alive + 16:
            self._compact()
        self.slot[tid] = len(self.base)
        self.base.append(base)
        self.dur.append(dur)
        x, y = xy if xy is not None else (math.nan, math.nan)
        self.x.append(x)
        self.y.append(y)
        self.order.append(order)
        self.tids.append(tid)
        self.located.append(loc)
        self.alive += 1
        self.unlocated += loc is None

    def remove(self, tid: str) -> bool:
        i = self.slot.pop(tid, None)
        if i is None:
            return False
        self.base[i] = INF
        if i < self._synced:
            self._arr[i, 0] = INF
        self.alive -= 1
        return True

    def _compact(self) -> None:
        keep = [i for i, b in enumerate(self.base) if b != INF]
        for name in ("base", "dur", "x", "y", "order", "tids", "located"):
            col = getattr(self, name)
            setattr(self, name, [col[i] for i in keep])
        self.slot = {tid: j for j, tid in enumerate(self.tids)}
        self.unlocated = sum(loc is None for loc in self.located)
        self._synced = 0

    def arrays(self) -> np.ndarray:
        n = len(self.base)
        if self._synced < n:
            if len(self._arr) < n or self._synced == 0:
                grown = np.empty((max(2 * n, 64), 5))
                grown[: self._synced] = self._arr[: self._synced]
                self._arr = grown
            k = self._synced
            self._arr[k:n] = np.column_stack(
                (self.base[k:], self.dur[k:], self.x[k:], self.y[k:], self.order[k:])
            )
            self._synced = n
        return self._arr[:n]

    def bounds(self, tab: Tables, rid: str, st: _RobotState) -> np.ndarray:
        """Each slot's finish on this robot ignoring resources (inf for dead slots), vectorised."""
        a = self.arrays()
        if st.location is None:
            travel = np.zeros(len(a))
        elif tab.mission.travel is not None:
            travel = np.fromiter((tab.travel(rid, st.location, loc) for loc in self.located), float, len(a))
        else:
            x0, y0 = tab._xy[st.location]
            travel = np.hypot(a[:, 2] - x0, a[:, 3] - y0) / tab.speed[rid]
            if self.unlocated:
                travel[np.isnan(travel)] = 0.0
        return np.maximum(st.free_at + travel, a[:, 0]) + a[:, 1]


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
    tab = tables(mission)
    leg, durations, task_of = tab.travel, tab.durations, tab.task
    successors = dict(mission.successors)
    base: dict[str, float] = {}  # earliest start from predecessors, release and window: fixed once ready
    pools = {r.id: _Pool() for r in mission.robots}
    best: dict[str, Candidate | None] = {r.id: None for r in mission.robots}  # valid unless dirty
    dirty: set[str] = set()
    heap: list[Candidate] = []  # team tasks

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

    def candidate(tid: str, rid: str, bound: float) -> Candidate:
        """The pair's candidate, from its resource-free finish `bound` (exact without resources)."""
        f = evaluate(tid, (rid,))[1] if task_of[tid].uses else bound
        return (f, order[tid], tid, (rid,))

    def refresh(rid: str) -> None:
        """Recompute a robot's least candidate. Bounds ignore resources, so a task using one is
        evaluated exactly, in bound order, only while its bound could still beat the best so far."""
        pool = pools[rid]
        best[rid] = None
        if not pool.alive:
            return
        st = robots[rid]
        ranked: Iterable[tuple[float, int, int]]
        if pool.alive <= _Pool.SMALL:
            rows = []
            for j, b0 in enumerate(pool.base):
                if b0 != INF:
                    loc = pool.located[j]
                    at = st.free_at + (leg(rid, st.location, loc) if loc else 0.0)
                    rows.append(((at if at > b0 else b0) + pool.dur[j], pool.order[j], j))
            first = min(rows)
            if not task_of[pool.tids[first[2]]].uses:
                best[rid] = (first[0], first[1], pool.tids[first[2]], (rid,))
                return
            ranked = sorted(rows)
        else:
            bounds = pool.bounds(tab, rid, st)
            orders = pool.arrays()[:, 4]
            top = float(bounds.min())
            ties = np.flatnonzero(bounds == top)
            i = int(ties[np.argmin(orders[ties])])
            if not task_of[pool.tids[i]].uses:
                best[rid] = (top, pool.order[i], pool.tids[i], (rid,))
                return
            ranked = ((float(bounds[j]), pool.order[j], int(j)) for j in np.lexsort((orders, bounds)))
        got: Candidate | None = None
        for b, o, j in ranked:
            if b == INF or (got is not None and (b, o) >= got[:2]):
                break
            c = candidate(pool.tids[j], rid, b)
            if got is None or c < got:
                got = c
        best[rid] = got

    def pick_team(tid: str) -> tuple[str, ...]:
        task = task_of[tid]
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
        if task.team_size > 1:
            team = pick_team(tid)
            heapq.heappush(heap, (evaluate(tid, team)[1], order[tid], tid, team))
            return
        loc = task.location
        xy = tab._xy.get(loc) if loc is not None else None  # no coordinates with a travel table
        for rid in tab.eligible[tid]:
            d = durations[tid][rid]
            pools[rid].add(tid, ready, d, loc, xy, order[tid])
            if rid in dirty:
                continue
            st = robots[rid]
            at = st.free_at + (leg(rid, st.location, loc) if loc else 0.0)
            c = candidate(tid, rid, (at if at > ready else ready) + d)
            cur = best[rid]
            if cur is None or c < cur:
                best[rid] = c

    def team_top() -> Candidate | None:
        """The heap's least team candidate, re-evaluated until its entry is current."""
        while heap:
            f, o, tid, team = heap[0]
            if tid not in remaining:
                heapq.heappop(heap)
                continue
            fresh = pick_team(tid)
            f2 = evaluate(tid, fresh)[1]
            if fresh != team or f2 > f + 1e-9:
                heapq.heapreplace(heap, (f2, o, tid, fresh))
                continue
            return heap[0]
        return None

    remaining = set(waiting)
    for tid, n in waiting.items():
        if n == 0:
            push(tid)
    steps = 0
    while remaining:
        steps += 1
        if deadline is not None and steps % 64 == 0 and time.perf_counter() > deadline:
            return [], "greedy ran out of time"
        for rid in dirty:
            refresh(rid)
        dirty.clear()
        pick = team_top()
        for cand in best.values():
            if cand is not None and (pick is None or cand < pick):
                pick = cand
        if pick is None:
            break
        _, _, tid, team = pick
        task = task_of[tid]
        s, f2, legs = evaluate(tid, team)
        if task.window is not None and f2 > task.window[1] + 1e-9:
            # Finishing times only grow, so this pair can never meet the deadline; drop it.
            if len(team) > 1:
                return [], f"greedy cannot finish task {tid!r} by its deadline {task.window[1]:g}"
            pools[team[0]].remove(tid)
            dirty.add(team[0])
            if not any(tid in p.slot for p in pools.values()):
                return [], f"greedy cannot finish task {tid!r} by its deadline {task.window[1]:g}"
            continue
        if len(team) > 1:
            heapq.heappop(heap)
        remaining.discard(tid)
        end[tid] = f2
        for rid, travel, origin in legs:
            out.append(Assignment(tid, rid, s, f2, origin, travel))
            robots[rid].free_at = f2
            if task.location is not None:
                robots[rid].location = task.location
            dirty.add(rid)
        for rid in tab.eligible[tid]:
            if pools[rid].remove(tid):
                cur = best[rid]
                if cur is not None and cur[2] == tid:
                    dirty.add(rid)
        for res in task.uses:
            timelines[res].add(s, f2)
        if task.uses:
            # A robot's best that uses one of these resources may now start later.
            used = set(task.uses)
            for rid, cur in best.items():
                if cur is not None and used.intersection(task_of[cur[2]].uses):
                    dirty.add(rid)
        for succ in successors[tid]:
            if succ in waiting:
                waiting[succ] -= 1
                if waiting[succ] == 0:
                    push(succ)
    if remaining:
        stuck = sorted(remaining, key=order.__getitem__)
        return [], f"greedy could not place {len(stuck)} task(s), first {stuck[0]!r}"
    return out, ""
