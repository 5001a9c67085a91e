"""Re-insertions of the tasks on a longest path into robots' routes, ranked in one vectorised pass.

The large-mission descent (local_search.py) moves a task that holds the makespan up. Trying a move
costs a decode of the order's tail (milliseconds at 2 000 tasks), so the moves are first ranked
by an estimate from heads and tails, as for job shops (Dauzere-Peres and Paulli 1997): the decoded
start times are the heads; a task's tail is the longest path from its start to the end of the
schedule over the arcs of the decoded schedule (precedence, the next task on each member's route
with the leg to it, the next user of each resource). Putting task t into the gap of robot r
between its tasks u and v gives t the end max(ready(t), end(u) + leg(u, t)) + duration(t, r), and
the longest path through t is that end plus the larger of t's precedence tail and leg(t, v) +
tail(v). The estimate ignores what the removal of t frees up and the resources; the decode that
follows is exact.

Positions are indices in the priority order; a gap of robot r between its tasks at positions a < b
takes the task at the first index after a that its predecessors allow, provided that is no later
than b and than its successors allow.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

INF = float("inf")


@dataclass(frozen=True)
class Geometry:
    """What the estimate needs, as arrays: dist[origin, target] over the places plus one "unknown"
    place (last row and column zero), each robot's speed, and duration[task, robot] (inf where the
    robot may not do the task)."""

    dist: np.ndarray
    speed: np.ndarray
    duration: np.ndarray
    loc: np.ndarray  # place index per task; the unknown place when it has none
    located: np.ndarray  # bool per task

    @classmethod
    def of(
        cls, dist: Sequence[Sequence[float]], speed: Sequence[float], dur: Sequence[dict[int, float]], loc: Sequence[int],
        n_robots: int,
    ) -> Geometry:
        n_places = len(dist[0]) if dist else 0
        full = np.zeros((n_places + 1, n_places + 1))
        full[:, :n_places] = np.asarray(dist, dtype=float).reshape(len(dist), n_places)
        duration = np.full((len(dur), n_robots), INF)
        for t, row in enumerate(dur):
            for r, value in row.items():
                duration[t, r] = value
        where = np.asarray(loc, dtype=np.int64)
        return cls(full, np.asarray(speed, dtype=float), duration, np.where(where < 0, n_places, where), where >= 0)


@dataclass(frozen=True)
class Gaps:
    """Every gap of every robot's route in the current order."""

    robot: np.ndarray
    prev_loc: np.ndarray  # the robot's place before the gap (its start place for the first gap)
    next_loc: np.ndarray  # the place of the task after it (the unknown place after the last)
    prev_pos: np.ndarray  # order index of the task before the gap, -1 for the first
    next_pos: np.ndarray  # order index of the task after it, len(order) after the last
    prev_task: np.ndarray  # the task before the gap, -1 for the first
    next_task: np.ndarray  # the task after it, -1 after the last
    prev_end: np.ndarray  # when the task before the gap ends (when the robot is free, for the first)
    next_tail: np.ndarray  # the tail of the task after the gap (0 after the last)
    located_next: np.ndarray  # bool: the task after the gap has a place (legs to it count)


def gaps(
    geo: Geometry, routes: Sequence[Sequence[int]], order: Sequence[int], here0: Sequence[int],
    free0: Sequence[float], end: Sequence[float], tail: Sequence[float],
) -> Gaps:
    """`routes[r]`: the order indices of robot r's tasks (crews' members included), ascending;
    `end` and `tail` per task."""
    unknown = geo.dist.shape[0] - 1
    robot, prev_loc, next_loc, prev_pos, next_pos, prev_end, next_tail = [], [], [], [], [], [], []
    prev_task, next_task = [], []
    loc, located = geo.loc, geo.located
    n = len(order)
    for r, stops in enumerate(routes):
        here, before, free = here0[r], -1, free0[r]
        for p in stops:
            t = order[p]
            robot.append(r)
            prev_loc.append(here)
            next_loc.append(loc[t] if located[t] else unknown)
            prev_pos.append(before)
            next_pos.append(p)
            prev_end.append(free)
            next_tail.append(tail[t])
            prev_task.append(order[before] if before >= 0 else -1)
            next_task.append(t)
            if located[t]:
                here = loc[t]
            before, free = p, end[t]
        robot.append(r)
        prev_loc.append(here)
        next_loc.append(unknown)
        prev_pos.append(before)
        next_pos.append(n)
        prev_end.append(free)
        next_tail.append(0.0)
        prev_task.append(order[before] if before >= 0 else -1)
        next_task.append(-1)
    nl = np.asarray(next_loc, dtype=np.int64)
    return Gaps(np.asarray(robot, dtype=np.int64), np.asarray(prev_loc, dtype=np.int64), nl,
                np.asarray(prev_pos, dtype=np.int64), np.asarray(next_pos, dtype=np.int64),
                np.asarray(prev_task, dtype=np.int64), np.asarray(next_task, dtype=np.int64), np.asarray(prev_end, dtype=float), np.asarray(next_tail, dtype=float), nl != unknown)


def rank(
    geo: Geometry,
    g: Gaps,
    tasks: Sequence[int],
    where: Sequence[int],
    lo: Sequence[int],
    hi: Sequence[int],
    ready: Sequence[float],
    prec_tail: Sequence[float],
    makespan: float,
    limit: int,
) -> list[tuple[float, int, int, int]]:
    """Up to `limit` moves (estimate, task, robot, gap index in g),
    best first, one per (task, robot): each task of `tasks` (at order index where[k], insertable at
    indices lo[k]..hi[k] of the order without it, ready at ready[k] by its predecessors, with the
    precedence tail prec_tail[k]) into a gap of an eligible robot, its own included. Only moves
    whose estimated longest path through the task is below `makespan` are kept."""
    if not tasks:
        return []
    t = np.asarray(tasks, dtype=np.int64)
    j = np.asarray(where, dtype=np.int64)[:, None]
    lt = geo.loc[t][:, None]
    dist, speed = geo.dist, geo.speed[g.robot][None, :]
    located = geo.located[t][:, None]
    arrive = g.prev_end[None, :] + np.where(located, dist[g.prev_loc[None, :], lt], 0.0) / speed
    end = np.maximum(arrive, np.asarray(ready, dtype=float)[:, None]) + geo.duration[t][:, g.robot]
    onward = np.where(located & g.located_next[None, :], dist[lt, g.next_loc[None, :]], 0.0) / speed + g.next_tail[None, :]
    estimate = end + np.maximum(onward, np.asarray(prec_tail, dtype=float)[:, None])
    # Indices in the order without the task: those after it move one down.
    prev_adj = g.prev_pos[None, :] - (g.prev_pos[None, :] > j)
    next_adj = g.next_pos[None, :] - (g.next_pos[None, :] > j)
    first = np.maximum(prev_adj + 1, np.asarray(lo, dtype=np.int64)[:, None])
    last = np.minimum(next_adj, np.asarray(hi, dtype=np.int64)[:, None])
    beside = (g.prev_pos[None, :] == j) | (g.next_pos[None, :] == j)  # the gaps next to the task: no move
    ok = (first <= last) & ~beside & (estimate < makespan - 1e-9)
    estimate = np.where(ok, estimate, INF)
    flat = estimate.ravel()
    k = min(limit * 4, flat.size)
    pick = np.argpartition(flat, k - 1)[:k] if k < flat.size else np.arange(flat.size)
    pick = pick[np.argsort(flat[pick], kind="stable")]
    out: list[tuple[float, int, int, int]] = []
    seen: set[tuple[int, int]] = set()
    n_gaps = len(g.robot)
    for f in pick.tolist():
        value = flat[f]
        if value == INF:
            break
        row, col = divmod(f, n_gaps)
        key = (row, int(g.robot[col]))
        if key in seen:
            continue  # the robot's best gap for this task came first
        seen.add(key)
        out.append((float(value), int(t[row]), key[1], col))
        if len(out) >= limit:
            break
    return out
