"""Iterated local search on (robot per task, task order), decoded by serial list scheduling.

CP-SAT spends its first tens of milliseconds setting up, even on ten-task missions. This search
works in pure Python on precomputed arrays and, in those milliseconds, usually closes most of the
gap between the greedy or auction schedule and what CP-SAT finds later; CP-SAT then starts from its
result. On missions too large for CP-SAT's model it is the whole search. A solution is a priority order of the tasks (always precedence-consistent) and a robot per
task; decoding places the tasks in that order, each at the earliest time its robot, its
predecessors, its window and its resources allow (the same rules as greedy), so every decoded
schedule is feasible unless a deadline is missed, and those are rejected. Moves take one task out
and re-insert it, on any eligible robot, before one of that robot's tasks within the range its
predecessors and successors allow; a local optimum is kicked with a few random moves from the best
solution, until the budget or the patience runs out.

Frozen work is laid down first and never moved; with a hint (`initial_schedule`) the stability
term counts every task moved to another robot, as CP-SAT's objective does. A team task keeps a
crew (its members start together and the task lasts as long as its slowest member, as in
`fleet.verify`); its moves change its place in the order or swap one member for another
eligible robot.
"""

from __future__ import annotations

import itertools
import random
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from fleet.model.mission import Mission
from fleet.model.schedule import Assignment, Schedule
from fleet.schedulers.base import SolveParams, penalised
from fleet.schedulers.insertion import Gaps, Geometry, gaps, rank
from fleet.schedulers.tables import tables
from fleet.schedulers.timeline import ResourceTimeline, lay_down

INF = float("inf")
#: kicks from the best solution without any improvement before the search gives up early
PATIENCE = 40
#: up to this many tasks every insertion place is tried; above, the SPOTS cheapest per robot
FULL_NEIGHBOURHOOD = 60
SPOTS = 3
#: a decode keeps its state every CHECKPOINT tasks, so that a move re-decodes only from the
#: checkpoint before the first position it changes
CHECKPOINT = 16
#: random moves per kick
KICK_MOVES = 3
#: from this many tasks on, a descent moves the tasks on a longest path to the places where an
#: estimate from heads and tails (insertion.py) says the path through them is shortest, and only
#: the RANKED best of those moves are decoded: a move costs a decode of the order's tail, and the
#: full neighbourhood has millions of them
LARGE = 400
RANKED = 24
#: when none of the RANKED best moves improves, the next (DEEPER - 1) * RANKED are tried before the
#: descent stops
DEEPER = 4
#: on large missions the caller hears of an improvement at most this often (seconds): building the
#: schedule for it costs as much as a few moves
REPORT_EVERY = 0.5


#: above this many places the distance matrix is not worth its memory (size limits: sizes.py)
MAX_PLACES = 6000


def applies(mission: Mission, params: SolveParams) -> bool:
    """Some task to move, a team for every team task, and a distance matrix that fits."""
    free = [t for t in mission.tasks if t.id not in params.frozen]
    if not free or len(mission.locations) > MAX_PLACES:
        return False
    return all(t.team_size <= len(mission.eligible_robots(t.id)) for t in free if t.team_size > 1)


@dataclass
class _Data:
    """The mission as integer-indexed arrays, so that one decode is a tight loop."""

    ids: list[str]
    robots: list[str]
    places: list[str]  # the places in use; index len(places) stands for "unknown"
    preds: list[list[int]]
    succs: list[list[int]]
    eligible: list[list[int]]
    dur: list[dict[int, float]]
    cost: list[dict[int, float]]
    loc: list[int]  # location index, -1 when the task has none
    # Travel from origin (place index; the last row is "unknown": 0) to target is
    # dist[origin][target] / speed[robot], as Mission.travel_time computes it (a table: speed 1).
    dist: list[list[float]]
    speed: list[float]
    size: list[int]  # team size per task
    uses: list[list[int]]
    capacity: list[int]
    lo: list[float]
    hi: list[float]
    alpha: float
    beta: float
    lam: float
    # Frozen work, laid down before the first decoded task (as greedy does): where each robot is
    # free and stands, whether it has worked, the latest end, the cost of the frozen assignments,
    # and the busy intervals on each resource.
    free0: list[float]
    here0: list[int]
    used0: list[bool]
    span0: float
    cost0: float
    busy0: list[list[tuple[float, float]]]
    # The stability term: the robots each task had in params.initial_schedule (empty: none); a
    # task counts as moved when one of them no longer does it.
    was: list[frozenset[int]]
    always_moved: int
    stability: float
    frozen: list[Assignment]
    # Crews of team tasks: robot[t] >= len(robots) stands for crews[robot[t] - len(robots)].
    crews: list[tuple[int, ...]] = field(default_factory=list)
    crew_code: dict[tuple[int, ...], int] = field(default_factory=dict)

    def code(self, crew: tuple[int, ...]) -> int:
        """The robot[] entry of a crew (its members sorted)."""
        crew = tuple(sorted(crew))
        got = self.crew_code.get(crew)
        if got is None:
            got = self.crew_code[crew] = len(self.robots) + len(self.crews)
            self.crews.append(crew)
        return got

    def members(self, r: int) -> tuple[int, ...]:
        return (r,) if r < len(self.robots) else self.crews[r - len(self.robots)]


def _distances(mission: Mission, places: list[str]) -> list[list[float]]:
    """Place-to-place distances (and a last row of zeros for "unknown"), vectorised: numpy's hypot
    may differ from Mission.distance's math.hypot in the last bit, far inside verify's 1e-5 s."""
    xy = np.array([mission.locations[p] for p in places], dtype=float).reshape(-1, 2)
    d = np.hypot(xy[None, :, 0] - xy[:, None, 0], xy[None, :, 1] - xy[:, None, 1])
    rows: list[list[float]] = d.tolist()
    rows.append([0.0] * len(places))
    return rows


def _data(mission: Mission, params: SolveParams) -> _Data:
    ids = [t for t in mission.topological_order if t not in params.frozen]
    index = {t: i for i, t in enumerate(ids)}
    robots = list(mission.robot_ids)
    rindex = {r: i for i, r in enumerate(robots)}
    # Only the places in use: a travel table need not cover the others (validate.py).
    places = sorted({t.location for t in mission.tasks if t.location} | {r.start for r in mission.robots if r.start})
    pindex = {p: i for i, p in enumerate(places)}
    origins: list[str | None] = [*places, None]
    if mission.travel is None:
        dist = _distances(mission, places)
        speed = [r.speed for r in mission.robots]
    else:  # a table does not depend on the robot
        dist = [[mission.travel_time(robots[0], o, t) for t in places] for o in origins]
        speed = [1.0] * len(robots)
    tab = tables(mission)
    resources = list(mission.resources)
    res_index = {r: i for i, r in enumerate(resources)}
    tasks = [mission.task(t) for t in ids]
    o = mission.objective
    laid = lay_down(mission, params.frozen)
    frozen, frozen_end = laid.assignments, laid.end
    worked = {a.robot for a in frozen}
    here0 = [len(places) if (h := laid.here[r]) is None else pindex[h] for r in robots]
    was: list[frozenset[int]] = [frozenset()] * len(ids)
    always_moved = 0  # hinted with an unknown robot: moved whoever does it
    if params.stability > 0 and params.initial_schedule is not None:
        before = params.initial_schedule.by_task()
        for i, tid in enumerate(ids):
            had = {a.robot for a in before.get(tid, [])}
            if had and had <= set(rindex):
                was[i] = frozenset(rindex[r] for r in had)
            elif had:
                always_moved += 1
    return _Data(
        ids=ids,
        robots=robots,
        places=places,
        preds=[[index[p] for p in t.after if p in index] for t in tasks],
        succs=[[index[s] for s in mission.successors[t.id] if s in index] for t in tasks],
        eligible=[[rindex[r] for r in tab.eligible[t.id]] for t in tasks],
        dur=[{rindex[r]: d for r, d in tab.durations[t.id].items()} for t in tasks],
        cost=[{rindex[r]: c for r, c in tab.costs[t.id].items()} for t in tasks],
        loc=[pindex[t.location] if t.location is not None else -1 for t in tasks],
        dist=dist,
        speed=speed,
        size=[t.team_size for t in tasks],
        uses=[[res_index[u] for u in t.uses] for t in tasks],
        capacity=[mission.resources[r] for r in resources],
        lo=[
            max([params.release_time, t.window[0] if t.window else 0.0, *(frozen_end[p] for p in t.after if p in frozen_end)])
            for t in tasks
        ],
        hi=[t.window[1] if t.window else INF for t in tasks],
        alpha=o.alpha,
        beta=o.beta,
        lam=o.lambda_,
        free0=[laid.free_at[r] for r in robots],
        here0=here0,
        used0=[r in worked for r in robots],
        span0=max((a.end for a in frozen), default=0.0),
        cost0=sum(mission.cost(a.robot, a.task) for a in frozen),
        busy0=[laid.busy[res] for res in resources],
        was=was,
        always_moved=always_moved,
        stability=params.stability if params.initial_schedule is not None else 0.0,
        frozen=frozen,
    )


@dataclass
class _State:
    """What a decode carries from one task to the next, but the task times: a checkpoint."""

    free: list[float]
    used: list[bool]
    here: list[int]
    busy: list[list[tuple[float, float]]]
    cost: float
    span: float


@dataclass
class _Checkpoints:
    """The state before every CHECKPOINT-th position of one decode, and its task times: a decode
    of an order with the same first k tasks and robots resumes from the checkpoint before k, the
    times of those tasks being the same."""

    states: list[_State] = field(default_factory=list)
    end: list[float] = field(default_factory=list)
    start: list[float] = field(default_factory=list)


def _decode(
    d: _Data,
    order: Sequence[int],
    robot: Sequence[int],
    resume: tuple[int, _Checkpoints] | None = None,
    keep: _Checkpoints | None = None,
) -> tuple[float, list[float]] | None:
    """Objective (eq. 1 plus stability) and start times, or None when a deadline is missed.

    `resume` = (k, checkpoints of an order with the same first k tasks and robots) skips that
    prefix; `keep` (empty) collects the checkpoints of this decode."""
    if resume is None:
        k = 0
        free, used, here = list(d.free0), list(d.used0), list(d.here0)
        end, start = [0.0] * len(order), [0.0] * len(order)
        busy = d.busy0
        cost, span = d.cost0, d.span0
    else:
        first, cp = resume
        st = cp.states[first // CHECKPOINT]
        k = first // CHECKPOINT * CHECKPOINT
        free, used, here, end, start = list(st.free), list(st.used), list(st.here), list(cp.end), list(cp.start)
        busy = st.busy
        cost, span = st.cost, st.span
        if keep is not None:
            keep.states = cp.states[: k // CHECKPOINT]  # the prefix is the same: so are its checkpoints
    timelines = [ResourceTimeline(c, sorted(b)) for c, b in zip(d.capacity, busy, strict=True)]
    n_robots = len(d.robots)
    dist, speed, crews = d.dist, d.speed, d.crews
    lo, preds, loc, dur, uses, hi, costs = d.lo, d.preds, d.loc, d.dur, d.uses, d.hi, d.cost
    copied: list[list[tuple[float, float]]] = [list(tl.intervals) for tl in timelines] if keep is not None else []
    touched: set[int] = set()  # resources used since the last checkpoint: the others share its copy
    for pos in range(k, len(order)):
        if keep is not None and not pos % CHECKPOINT:
            for u in touched:
                copied[u] = list(timelines[u].intervals)
            touched.clear()
            keep.states.append(_State(list(free), list(used), list(here), list(copied), cost, span))
        t = order[pos]
        r = robot[t]
        ready = lo[t]
        for p in preds[t]:
            if end[p] > ready:
                ready = end[p]
        lt = loc[t]
        if r < n_robots:
            at = free[r]
            if lt >= 0:
                at += dist[here[r]][lt] / speed[r]
            if at > ready:
                ready = at
            length = dur[t][r]
        else:  # a crew starts together and works as long as its slowest member
            length = 0.0
            row = dur[t]
            for m in crews[r - n_robots]:
                at = free[m]
                if lt >= 0:
                    at += dist[here[m]][lt] / speed[m]
                if at > ready:
                    ready = at
                if row[m] > length:
                    length = row[m]
        shared = uses[t]
        if shared:
            while True:  # a common start for all the task's resources, as in greedy
                nxt = ready
                for u in shared:
                    nxt = timelines[u].earliest(nxt, length)
                if nxt == ready:
                    break
                ready = nxt
        finish = ready + length
        if finish > hi[t] + 1e-9:
            return None
        for u in shared:
            timelines[u].add(ready, finish)
            touched.add(u)
        start[t] = ready
        end[t] = finish
        if finish > span:
            span = finish
        if r < n_robots:
            free[r] = finish
            used[r] = True
            if lt >= 0:
                here[r] = lt
            cost += costs[t][r]
        else:
            for m in crews[r - n_robots]:
                free[m] = finish
                used[m] = True
                if lt >= 0:
                    here[m] = lt
                cost += costs[t][m]
    if keep is not None:
        keep.end, keep.start = end, start
    value = d.alpha * span + d.lam * cost
    if d.beta:
        value += d.beta * sum(f for f, u in zip(free, used, strict=True) if u)
    if d.stability:
        moved = sum(1 for t, w in enumerate(d.was) if w and not w <= set(d.members(robot[t])))
        value += d.stability * (d.always_moved + moved)
    return value, start


def _assignments(d: _Data, mission: Mission, order: Sequence[int], robot: Sequence[int], start: list[float]) -> list[Assignment]:
    """The decoded schedule as assignments (frozen work as given), with the legs as verify counts them."""
    here: list[str | None] = [d.places[i] if i < len(d.places) else None for i in d.here0]
    out: list[Assignment] = list(d.frozen)
    for t in order:
        crew = d.members(robot[t])
        tid = d.ids[t]
        task = mission.task(tid)
        end = start[t] + max(d.dur[t][m] for m in crew)
        for m in crew:
            rid = d.robots[m]
            leg = mission.travel_time(rid, here[m], task.location) if task.location else 0.0
            origin = here[m] if task.location else None
            out.append(Assignment(tid, rid, start[t], end, origin, leg))
            if task.location is not None:
                here[m] = task.location
    return out


def _insertion(d: _Data, g: Gaps, col: int, t: int, order: list[int], where: list[int]) -> int | None:
    """Where task t goes in the order without it for gap `col` of g (right after the gap's first
    task, or later if t's predecessors say so), or None when t's precedence no longer fits there."""
    j = where[t]
    before, after = int(g.prev_task[col]), int(g.next_task[col])
    first = 0 if before < 0 else where[before] + 1 - (where[before] > j)
    last = len(order) - 1 if after < 0 else where[after] - (where[after] > j)
    for p in d.preds[t]:
        first = max(first, where[p] + 1 - (where[p] > j))
    for s in d.succs[t]:
        last = min(last, where[s] - (where[s] > j))
    return first if first <= last else None


class _Search:
    def __init__(
        self, d: _Data, rng: random.Random, on_best: Callable[[list[int], list[int], float, list[float]], None]
    ) -> None:
        self.d, self.rng, self.on_best = d, rng, on_best
        self.best = INF
        # Large missions: only the SPOTS cheapest places (by travel detour) per robot and task.
        self.spots = SPOTS if len(d.ids) > FULL_NEIGHBOURHOOD else None
        self._geometry: Geometry | None = None  # the arrays of insertion.py, built on first use

    def moves(self, order: list[int], robot: list[int], t: int) -> list[tuple[int, int]]:
        """(robot, insertion index in the order without t) pairs for re-inserting task t."""
        d = self.d
        rest = [x for x in order if x != t]
        pos = {x: i for i, x in enumerate(rest)}
        lo = max((pos[p] + 1 for p in d.preds[t]), default=0)
        hi = min((pos[s] for s in d.succs[t]), default=len(rest))
        here = min(max(order.index(t), lo), hi)  # where t is now, for moves that only change its robot
        out: list[tuple[int, int]] = []
        if d.size[t] > 1:  # a crew: another place in the order, or one member swapped at its place
            crew = d.members(robot[t])
            places = {lo, hi, here, *(i for i in range(lo, hi) if robot[rest[i]] in crew)}
            if self.spots is not None and len(places) > 2 * self.spots:
                places = {lo, hi, here, *self.rng.sample(sorted(places), 2 * self.spots)}
            out.extend((robot[t], i) for i in sorted(places))
            for m in crew:
                for r in d.eligible[t]:
                    if r not in crew:
                        out.append((d.code((*(x for x in crew if x != m), r)), here))
            return out
        for r in d.eligible[t]:
            spots = {i for i in range(lo, hi) if robot[rest[i]] == r}
            spots.add(hi)
            if r != robot[t]:
                spots.add(here)
            if self.spots is not None and len(spots) > self.spots:
                spots = set(sorted(spots, key=lambda i: self.detour(rest, robot, r, t, i))[: self.spots])
            out.extend((r, i) for i in sorted(spots))
        return out

    def detour(self, rest: list[int], robot: list[int], r: int, t: int, i: int) -> float:
        """Extra travel for robot r if t is inserted before rest[i]: from the robot's place before
        that spot to t and on to the next task of r."""
        d = self.d
        lt = d.loc[t]
        if lt < 0:
            return 0.0
        here = d.here0[r]
        for j in range(i - 1, -1, -1):
            x = rest[j]
            if robot[x] == r and d.loc[x] >= 0:
                here = d.loc[x]
                break
        nxt = -1
        for j in range(i, len(rest)):
            x = rest[j]
            if robot[x] == r and d.loc[x] >= 0:
                nxt = d.loc[x]
                break
        leg = d.dist
        if nxt < 0:
            return leg[here][lt] / d.speed[r]
        return (leg[here][lt] + leg[lt][nxt] - leg[here][nxt]) / d.speed[r]

    def apply(self, order: list[int], robot: list[int], t: int, r: int, i: int) -> tuple[list[int], list[int]]:
        rest = [x for x in order if x != t]
        rest.insert(i, t)
        new_robot = list(robot)
        new_robot[t] = r
        return rest, new_robot

    def descend(self, order: list[int], robot: list[int], deadline: float) -> bool:
        """First-improvement descent over all re-insertions, tasks in random order, from a solution
        that misses no deadline (else False, and nothing is searched)."""
        d = self.d
        improved = True
        checkpoints = _Checkpoints()
        got = _decode(d, order, robot, keep=checkpoints)
        if got is None:
            return False
        value = got[0]
        while improved and time.perf_counter() < deadline:
            improved = False
            tasks = list(range(len(order)))
            self.rng.shuffle(tasks)
            for t in tasks:
                if time.perf_counter() >= deadline:
                    break
                j = order.index(t)
                for r, i in self.moves(order, robot, t):
                    cand_order, cand_robot = self.apply(order, robot, t, r, i)
                    # the first min(i, j) tasks are as in `order`
                    got = _decode(d, cand_order, cand_robot, resume=(min(i, j), checkpoints))
                    if got is not None and got[0] < value - 1e-9:
                        order, robot, value = cand_order, cand_robot, got[0]
                        checkpoints = _Checkpoints()
                        _decode(d, order, robot, keep=checkpoints)
                        improved = True
                        if value < self.best - 1e-9:
                            self.best = value
                            self.on_best(order, robot, value, got[1])
                        break
        return True

    def descend_large(self, order: list[int], robot: list[int], deadline: float) -> bool:
        """Descent for large missions: a task on a longest path of the decoded schedule moves to
        another place on any eligible robot's route (its own included). The RANKED moves with the
        shortest estimated longest path through the task (insertion.py) are decoded in that order
        and each that improves the objective is made, those after the first only on robots no move
        of the round has touched; a round without one tries the next ranks, a second ends the
        descent."""
        d = self.d
        n_robots = len(d.robots)
        geo = self.geometry()
        checkpoints = _Checkpoints()
        got = _decode(d, order, robot, keep=checkpoints)
        if got is None:
            return False
        value, start = got
        deep = False  # the last round's RANKED moves all failed: this one tries the next ones
        while time.perf_counter() < deadline:
            where = [0] * len(order)
            for i, x in enumerate(order):
                where[x] = i
            routes: list[list[int]] = [[] for _ in range(n_robots)]  # positions of each robot's tasks
            for i, x in enumerate(order):
                for m in d.members(robot[x]):
                    routes[m].append(i)
            end = [start[x] + max(d.dur[x][m] for m in d.members(robot[x])) for x in range(len(order))]
            tail = self._tails(order, robot, routes, start, end)
            span = max(end)
            pool = [x for x in range(len(order)) if start[x] + tail[x] >= span - 1e-6 and robot[x] < n_robots]
            lo, hi, ready, prec_tail = [], [], [], []
            for t in pool:
                j = where[t]
                lo.append(max((where[p] + 1 - (where[p] > j) for p in d.preds[t]), default=0))
                hi.append(min((where[s] - (where[s] > j) for s in d.succs[t]), default=len(order) - 1))
                ready.append(max([d.lo[t], *(end[p] for p in d.preds[t])]))
                prec_tail.append(max((tail[s] for s in d.succs[t]), default=0.0))
            g = gaps(geo, routes, order, d.here0, d.free0, end, tail)
            limit = RANKED * DEEPER if deep else RANKED
            ranked = rank(geo, g, pool, [where[t] for t in pool], lo, hi, ready, prec_tail, span, limit)
            if deep:
                ranked = ranked[RANKED:]  # the first RANKED were tried in the last round
            # Several moves per ranking: after the first, only those on robots no move has touched,
            # their places looked up again in the changed order (the estimate is older, the decode exact).
            touched: set[int] = set()
            for _, t, r, col in ranked:
                if time.perf_counter() >= deadline:
                    return True
                if t in touched or r in touched or robot[t] in touched:
                    continue
                if touched:
                    for k, x in enumerate(order):
                        where[x] = k
                j = where[t]
                at = _insertion(d, g, col, t, order, where)
                if at is None:
                    continue
                i = at
                cand_order = order[:j] + order[j + 1:]
                cand_order.insert(i, t)
                cand_robot = list(robot)
                cand_robot[t] = r
                kept = _Checkpoints()
                got = _decode(d, cand_order, cand_robot, resume=(min(i, j), checkpoints), keep=kept)
                if got is not None and got[0] < value - 1e-9:
                    touched.update((t, r, robot[t]))
                    order[:], robot[:] = cand_order, cand_robot
                    value, start = got
                    checkpoints = kept
                    if value < self.best - 1e-9:
                        self.best = value
                        self.on_best(list(order), list(robot), value, start)
            if not touched and deep:
                return True  # a local optimum of this neighbourhood
            deep = not touched
        return True

    def _tails(
        self, order: list[int], robot: list[int], routes: list[list[int]], start: list[float], end: list[float]
    ) -> list[float]:
        """Per task, the longest path from its start to the end of the decoded schedule, over its
        duration and then a precedence successor, the next task on a member's route (with the leg
        between two placed tasks) or the next task on one of its resources."""
        d = self.d
        n = len(order)
        after: list[list[tuple[int, float]]] = [[] for _ in range(n)]  # (next task, leg) per member
        for m, stops in enumerate(routes):
            for a, b in itertools.pairwise(stops):
                x, y = order[a], order[b]
                leg = d.dist[d.loc[x]][d.loc[y]] / d.speed[m] if d.loc[x] >= 0 <= d.loc[y] else 0.0
                after[x].append((y, leg))
        users: dict[int, list[int]] = {}
        for x in sorted(range(n), key=start.__getitem__):
            for u in d.uses[x]:
                users.setdefault(u, []).append(x)
        for line in users.values():
            for x, y in itertools.pairwise(line):
                after[x].append((y, 0.0))
        tail = [0.0] * n
        # Precedence and route arcs go forward in the order; a resource arc against it (a task
        # fitted into an earlier gap of the resource) finds its target's tail not yet computed,
        # which only weakens the estimate.
        for x in reversed(order):
            best = 0.0
            for s in d.succs[x]:
                if tail[s] > best:
                    best = tail[s]
            for y, leg in after[x]:
                if leg + tail[y] > best:
                    best = leg + tail[y]
            tail[x] = end[x] - start[x] + best
        return tail

    def geometry(self) -> Geometry:
        if self._geometry is None:
            d = self.d
            self._geometry = Geometry.of(d.dist, d.speed, d.dur, d.loc, len(d.robots))
        return self._geometry

    def kick(self, order: list[int], robot: list[int]) -> tuple[list[int], list[int]]:
        for _ in range(KICK_MOVES):
            t = self.rng.randrange(len(order))
            options = self.moves(order, robot, t)
            r, i = self.rng.choice(options)
            order, robot = self.apply(order, robot, t, r, i)
        return order, robot


def improve(
    mission: Mission,
    params: SolveParams,
    start: Sequence[Assignment],
    budget_s: float,
    on_improve: Callable[[list[Assignment], float], None] | None = None,
) -> tuple[list[Assignment], float] | None:
    """A better schedule than `start` (an assignment for every task that is not frozen; only its
    robots and the order of its start times are used) within budget_s, with its value (eq. 1 plus
    stability); None when the search found nothing better than `start` itself or its decoding."""
    deadline = time.perf_counter() + budget_s
    if not applies(mission, params):
        return None
    d = _data(mission, params)
    index = {t: i for i, t in enumerate(d.ids)}
    rindex = {r: i for i, r in enumerate(d.robots)}
    crews: dict[int, list[int]] = {}
    first: dict[int, float] = {}
    for a in start:
        if a.task in index:
            if a.robot not in rindex:
                return None
            crews.setdefault(index[a.task], []).append(rindex[a.robot])
            first[index[a.task]] = a.start
    if len(first) != len(d.ids) or any(
        len(set(crews[t])) != d.size[t] or any(r not in d.dur[t] for r in crews[t]) for t in first
    ):
        return None  # a start without some task, with the wrong crew, or on a robot that may not do it
    robot = [crews[t][0] if d.size[t] == 1 else d.code(tuple(crews[t])) for t in range(len(d.ids))]
    order = sorted(range(len(d.ids)), key=lambda t: (first[t], t))  # ids are topological: ties keep precedence
    got = _decode(d, order, robot)
    if got is None:
        return None
    best = (order, robot, got[0], got[1])

    told = [time.perf_counter() - REPORT_EVERY, got[0]]  # when the caller was last told, and of what

    def tell() -> None:
        if on_improve is not None and best[2] < told[1]:
            told[:] = [time.perf_counter(), best[2]]
            on_improve(_assignments(d, mission, best[0], best[1], best[3]), best[2])

    def on_best(order: list[int], robot: list[int], value: float, start: list[float]) -> None:
        nonlocal best
        best = (order, robot, value, start)
        if time.perf_counter() - told[0] >= (REPORT_EVERY if len(d.ids) >= LARGE else 0.0):
            tell()

    search = _Search(d, random.Random(params.seed), on_best)
    search.best = got[0]
    descend = search.descend_large if len(d.ids) >= LARGE else search.descend
    stale = 0
    while time.perf_counter() < deadline and stale < PATIENCE:
        before = best[2]
        if not descend(order, robot, deadline):  # the kick missed a deadline: from the best
            descend(list(best[0]), list(best[1]), deadline)
        stale = 0 if best[2] < before - 1e-9 else stale + 1
        order, robot = search.kick(best[0], best[1])
    tell()
    if best[2] >= min(got[0], penalised(mission, params, Schedule.of(mission.name, start))) - 1e-9:
        return None  # compared with `start` itself too: decoding it may already cost more
    return _assignments(d, mission, best[0], best[1], best[3]), best[2]


def hinted_start(mission: Mission, params: SolveParams) -> list[Assignment] | None:
    """The hint as a starting point: usable when it gives every task that is not frozen a crew of
    its size of eligible robots; its times only order the tasks, so a stale hint (the
    replanner's) will do."""
    if params.initial_schedule is None:
        return None
    by_task = params.initial_schedule.by_task()
    out = []
    for t in mission.tasks:
        if t.id in params.frozen:
            continue
        members = by_task.get(t.id, [])
        robots = {a.robot for a in members}
        if len(robots) != t.team_size or not all(mission.is_eligible(r, t.id) for r in robots):
            return None
        out.extend(members)
    return out
