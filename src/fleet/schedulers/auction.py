"""Auction allocator (the paper's pluggable alternative and the MILP's fallback).

Rounds over the ready tasks (every predecessor already assigned): each robot's bid for a ready task
costs lambda * c_ij (eq. 1's assignment cost) plus the earliest time the robot could finish it at the
end of its queue (travel, windows, resources and predecessors included). Each round solves the
assignment of robots to ready tasks with Bertsekas' forward auction, epsilon-optimal (the smaller
side bids: robots for tasks, or tasks for robots when fewer tasks are ready); the winners are
committed in order of earliest finish, then robot id, and the next round starts with the tasks that
became ready. Equal bids: a bidder prefers the option with the earlier finish, then the lower id,
and bidders enter in id order, so a task that robots value equally goes to the earlier finisher,
then the lower robot id (epsilon-optimality allows the auction to settle a tie either way only
when two robots contend for two tasks at once).

Team tasks (team_size k) are not auctioned: when ready they take the k robots that would finish them
first (ties by robot id), before the round's single-robot auction.

The bids on tasks without resources are computed as arrays (the same floats as one at a time), and
each bidder keeps only its k best options (k bidders): at 50 robots x 2 000 tasks a round prices
thousands of pairs.
"""

from __future__ import annotations

import math
import time
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from fleet.model.mission import Mission
from fleet.model.schedule import Assignment, Result, Status
from fleet.schedulers.base import Clock, SolveParams, finish
from fleet.schedulers.tables import tables
from fleet.schedulers.timeline import lay_down

INF = float("inf")
OUT_OF_TIME = "the auction ran out of time"


@dataclass
class _Robot:
    free_at: float
    here: str | None
    idle: float = 0.0  # idle time since the last located task; it pays for the next leg (fleet.verify)


class AuctionScheduler:
    name = "auction"

    def __init__(self, epsilon: float | None = None) -> None:
        self.epsilon = epsilon  # None: a fixed fraction of each round's bid spread

    def solve(self, mission: Mission, params: SolveParams) -> Result:
        clock = Clock.of(params)
        placed, reason = auction_schedule(mission, params, self.epsilon, deadline=clock.start + params.time_limit)
        if reason == OUT_OF_TIME:
            # A schedule within the limit beats none: greedy's one pass is the quicker heuristic.
            from fleet.schedulers.greedy import list_schedule

            placed, why = list_schedule(mission, params)
            if not why:
                return finish("greedy", mission, Status.FEASIBLE, placed, runtime_s=clock.elapsed,
                              fallback_from=self.name, message=f"{reason}; greedy's schedule instead")
            reason = f"{reason}; {why}"
        if reason:
            return finish(self.name, mission, Status.UNKNOWN, runtime_s=clock.elapsed, message=reason)
        return finish(self.name, mission, Status.FEASIBLE, placed, runtime_s=clock.elapsed)


def assign(options: dict[str, list[tuple[float, float, str]]], eps: float) -> dict[str, str]:
    """Bertsekas forward auction (Gauss-Seidel). options: bidder -> [(cost, finish, object)] sorted by
    (cost, finish, object id). Returns bidder -> object; the total cost is within len(options)*eps of
    the optimum. Each bidder also has a private 'stay out' option, worse than any real one, so that a
    bidder priced out of every object (possible when eligibility is sparse) ends the auction."""
    price: dict[str, float] = {}
    owner: dict[str, str] = {}
    worst = max((o[-1][0] for o in options.values() if o), default=0.0)
    best = min((o[0][0] for o in options.values() if o), default=0.0)
    # Staying out is worth less than every real option, by a margin on the bids' own scale: a
    # fixed margin would take margin / eps rounds of price war when the bids tie (eps tiny).
    stay_out = -(worst + (worst - best) + max(worst - best, eps))
    queue = deque(sorted(options))
    won: dict[str, str] = {}
    while queue:
        b = queue.popleft()
        first_v, first_o, second_v = -INF, "", stay_out
        for cost, _, obj in options[b]:
            v = -cost - price.get(obj, 0.0)
            if v > first_v:
                if first_o:
                    second_v = max(second_v, first_v)
                first_v, first_o = v, obj
            elif v > second_v:
                second_v = v
        if not first_o or first_v < stay_out:
            continue  # priced out: stays unassigned this round
        price[first_o] = price.get(first_o, 0.0) + (first_v - second_v) + eps
        prev = owner.get(first_o)
        owner[first_o] = b
        won[b] = first_o
        if prev is not None:
            del won[prev]
            queue.append(prev)
    return won


def auction_schedule(
    mission: Mission, params: SolveParams, epsilon: float | None = None, deadline: float | None = None
) -> tuple[list[Assignment], str]:
    """Place every task; returns the assignments, or an empty list and the reason it got stuck (or
    that time.perf_counter() passed `deadline`)."""
    lam = mission.objective.lambda_
    frozen = lay_down(mission, params.frozen)  # robots and resources start where the frozen work leaves them
    robots = {r.id: _Robot(frozen.free_at[r.id], frozen.here[r.id]) for r in mission.robots}
    busy = frozen.timelines(mission)
    end: dict[str, float] = dict(frozen.end)
    out: list[Assignment] = list(frozen.assignments)
    topo = {tid: i for i, tid in enumerate(mission.topological_order)}
    tab = tables(mission)
    leg, durations, task_of, eligible = tab.travel, tab.durations, tab.task, tab.eligible
    successors = dict(mission.successors)

    costs = tab.costs if lam else None

    def bid_cost(rid: str, tid: str) -> float:
        return lam * costs[tid][rid] if costs is not None else 0.0

    ready_at: dict[str, float] = {}
    waiting = {t.id: sum(1 for p in t.after if p not in end) for t in mission.tasks if t.id not in end}
    ready: set[str] = set()

    def make_ready(tid: str) -> None:
        task = task_of[tid]
        t = params.release_time
        if task.window is not None:
            t = max(t, task.window[0])
        for p in task.after:
            t = max(t, end[p])
        ready_at[tid] = t
        ready.add(tid)

    for tid, n in waiting.items():
        if n == 0:
            make_ready(tid)

    def timing(tid: str, team: Sequence[str]) -> tuple[float, float, list[tuple[str, float, str | None]]]:
        task = task_of[tid]
        start = ready_at[tid]
        legs = []
        for rid in team:
            st = robots[rid]
            if task.location is not None:
                t_leg = leg(rid, st.here, task.location)
                start = max(start, st.free_at + max(0.0, t_leg - st.idle))
                legs.append((rid, t_leg, st.here))
            else:
                start = max(start, st.free_at)
                legs.append((rid, 0.0, None))
        d = tab.team_duration(tid, tuple(team)) if len(team) > 1 else durations[tid][team[0]]
        if task.uses:
            for _ in range(4 * len(task.uses) + 1):  # settle on a start that fits every resource
                nxt = start
                for res in task.uses:
                    nxt = busy[res].earliest(nxt, d)
                if nxt == start:
                    break
                start = nxt
        return start, start + d, legs

    # A robot's (or resource's) version goes up whenever it takes a task; a finish time computed at
    # the same versions is still current, so each round re-times only what the last one changed.
    version = dict.fromkeys(robots, 0)
    res_version = dict.fromkeys(busy, 0)
    finish_cache: dict[tuple[str, str], tuple[int, float]] = {}

    def finish_on(tid: str, rid: str) -> float:
        stamp = version[rid]
        for res in task_of[tid].uses:
            stamp += res_version[res]
        got = finish_cache.get((tid, rid))
        if got is not None and got[0] == stamp:
            return got[1]
        f = timing(tid, (rid,))[1]
        finish_cache[(tid, rid)] = (stamp, f)
        return f

    def commit(tid: str, start: float, fin: float, legs: list[tuple[str, float, str | None]]) -> None:
        task = task_of[tid]
        for rid, t_leg, origin in legs:
            version[rid] += 1
            st = robots[rid]
            if task.location is not None:
                st.here, st.idle = task.location, 0.0
            else:
                st.idle += max(0.0, start - st.free_at)
            st.free_at = fin
            out.append(Assignment(tid, rid, start, fin, origin, t_leg))
        for res in task.uses:
            busy[res].add(start, fin)
            res_version[res] += 1
        end[tid] = fin
        ready.discard(tid)
        for succ in successors[tid]:
            if succ in waiting:
                waiting[succ] -= 1
                if waiting[succ] == 0:
                    make_ready(succ)

    # Tasks without resources are bid on as arrays: rows in topological order, columns per robot.
    cols = list(robots)
    row_of = {tid: i for i, tid in enumerate(mission.topological_order)}
    n = len(row_of)
    places = tab.places
    dur_of = np.full((n, len(cols)), INF)
    cost_of = np.zeros((n, len(cols)))
    for tid, i in row_of.items():
        for c, rid in enumerate(cols):
            if rid in durations[tid]:
                dur_of[i, c] = durations[tid][rid]
                if lam:
                    cost_of[i, c] = costs[tid][rid]  # type: ignore[index]
    loc_of = np.array([places.index.get(task_of[tid].location or "", 0) for tid in row_of], dtype=np.int64)
    located = np.array([task_of[tid].location is not None for tid in row_of], dtype=bool)
    name_rank = np.empty(n, dtype=np.int64)  # each task's place in id order (sorted() breaks ties by id)
    for k, tid in enumerate(sorted(row_of)):
        name_rank[row_of[tid]] = k
    latest = np.array([INF if (w := task_of[tid].window) is None else w[1] for tid in row_of])
    speeds = np.array([tab.speed[r] for r in cols])

    def plain_finish(rows: np.ndarray) -> np.ndarray:
        """timing()'s finish of each task (rows) on each robot (columns), inf where not eligible."""
        free = np.array([robots[r].free_at for r in cols])
        idle = np.array([robots[r].idle for r in cols])
        ready = np.array([ready_at[mission.topological_order[i]] for i in rows.tolist()])[:, None]
        legs = np.stack([places.row(robots[r].here) for r in cols], axis=1)[loc_of[rows]] if places.names else 0.0
        if places.coordinates:
            legs = legs / speeds
        start = np.where(located[rows][:, None], np.maximum(ready, free + np.maximum(0.0, legs - idle)),
                         np.maximum(ready, free))
        return start + dur_of[rows]

    def deadline_ok(tid: str, fin: float) -> bool:
        w = task_of[tid].window
        return w is None or fin <= w[1] + 1e-9

    rounds = 0
    while ready:
        rounds += 1
        if rounds > 10 * len(mission.tasks) + 10:
            return [], "auction did not converge"  # cannot happen: every round commits a task
        if deadline is not None and time.perf_counter() > deadline:
            return [], OUT_OF_TIME
        current = sorted(ready, key=topo.__getitem__)
        singles = []
        for tid in current:
            task = task_of[tid]
            if task.team_size == 1:
                singles.append(tid)
                continue
            solo_finish = {r: finish_on(tid, r) for r in eligible[tid]}
            ranked = sorted(solo_finish, key=lambda r: (solo_finish[r], r))
            team = tuple(ranked[: task.team_size])
            s, f, legs = timing(tid, team)
            if not deadline_ok(tid, f):
                return [], f"auction cannot finish team task {tid!r} by its deadline {task.window[1]:g}"  # type: ignore[index]
            commit(tid, s, f, legs)
        if not singles:
            continue

        # Bids as (cost, finish, other side's id); tasks with resources one by one, the rest as arrays.
        by_robot: dict[str, list[tuple[float, float, str]]] = {}
        by_task: dict[str, list[tuple[float, float, str]]] = {}
        for tid in singles:
            if not task_of[tid].uses:
                continue
            for rid in eligible[tid]:
                f = finish_on(tid, rid)
                if not deadline_ok(tid, f):
                    continue
                bid = bid_cost(rid, tid) + f
                by_robot.setdefault(rid, []).append((bid, f, tid))
                by_task.setdefault(tid, []).append((bid, f, rid))
        plain = [tid for tid in singles if not task_of[tid].uses]
        rows = np.array([row_of[tid] for tid in plain], dtype=np.int64)
        finish = plain_finish(rows)  # the same floats as timing()
        cost = finish + lam * cost_of[rows] if lam else finish
        ok = (finish < INF) & (finish <= latest[rows][:, None] + 1e-9)  # eligible and in time
        has_task, has_robot = ok.any(axis=1), ok.any(axis=0)
        stuck = [t for k, t in enumerate(plain) if not has_task[k]] + [
            t for t in singles if task_of[t].uses and t not in by_task]
        if stuck:
            stuck.sort(key=topo.__getitem__)
            w = task_of[stuck[0]].window
            return [], f"auction cannot finish task {stuck[0]!r} by its deadline {w[1]:g}" if w else f"auction cannot place {stuck[0]!r}"
        # The smaller side bids, so that every bidder can be served; K best options suffice per bidder.
        bidding_robots = {cols[c] for c in np.flatnonzero(has_robot).tolist()} | set(by_robot)
        robots_bid = len(bidding_robots) <= len(plain) + len(by_task)
        options: dict[str, list[tuple[float, float, str]]] = {}
        if robots_bid:
            k = len(bidding_robots)
            for c, rid in enumerate(cols):
                if rid not in bidding_robots:
                    continue
                at = np.flatnonzero(ok[:, c])
                if len(at) > k:  # the k best by (cost, finish, task id), as sorted() orders them
                    at = at[np.lexsort((name_rank[rows[at]], finish[at, c], cost[at, c]))[:k]]
                mine = [(cost[i, c], finish[i, c], plain[i]) for i in at.tolist()]
                options[rid] = sorted(mine + by_robot.get(rid, []))[:k]
        else:
            k = len(plain) + len(by_task)
            for i, tid in enumerate(plain):
                at = np.flatnonzero(ok[i])
                options[tid] = sorted((cost[i, c], finish[i, c], cols[c]) for c in at.tolist())[:k]
            for tid, opts in by_task.items():
                options[tid] = sorted(opts)[:k]
        options = {b: [(float(v), float(f), o) for v, f, o in opts] for b, opts in options.items()}
        spread = max(o[-1][0] for o in options.values()) - min(o[0][0] for o in options.values())
        # A price step below the bids' resolution would never move a price: at large magnitudes
        # (1e16 s tasks) a fixed tiny epsilon makes the bidding run on forever.
        resolution = 64 * math.ulp(max(abs(o[-1][0]) for o in options.values()))
        eps = max(epsilon if epsilon is not None else spread / (20.0 * k), 1e-9, resolution)
        won = assign(options, eps)
        pairs = [(r, t) for r, t in won.items()] if robots_bid else [(r, t) for t, r in won.items()]
        staged = sorted(((finish_on(t, r), r, t) for r, t in pairs))
        committed = 0
        for _, rid, tid in staged:
            s, f, legs = timing(tid, (rid,))  # again: an earlier winner may hold a shared resource now
            if deadline_ok(tid, f) or committed == 0:
                if not deadline_ok(tid, f):
                    return [], f"auction cannot finish task {tid!r} by its deadline"
                commit(tid, s, f, legs)
                committed += 1
    left = [t for t, n in waiting.items() if t not in end]
    if left:
        return [], f"auction could not place {len(left)} task(s), first {left[0]!r}"
    return out, ""
