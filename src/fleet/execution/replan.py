"""Replanning: the residual mission at "now", a warm-started solve, and a stability-aware choice.

Time is re-based: the residual mission's time 0 is the moment of the replan, so any back-end can
solve it unchanged (release_time stays 0; a start time `s` in the residual schedule means `now + s`
in the run). Finished work leaves the mission. Running work is a fact, not a plan: it stays in the
mission frozen on its robots as an assignment [0, remaining], re-timed from where the robots are
now (its remaining skills plus the drives between the places they still visit), done wherever the
robots are (no location, so no travel check against the old plan's times), and its robots start
the residual where that work will leave them. Idle robots start where they are now (a location
`@robot` is added at their current position when they are between places); offline robots are left out, and
tasks no online robot can do are reported impossible with the reason, together with everything
that depends on them. Windows shift with the origin; a deadline that can no longer be met is
dropped and reported.

Two candidates are compared on the paper's objective plus `stability` per task moved to another
robot: the current plan re-timed from now (same assignment and order), and `solve(...)` on the
residual mission with the current plan as `initial_schedule`, the same `stability` and the frozen
work. Back-ends that use the hint or the stability term get them; the comparison keeps the plan
stable even with a back-end that ignores both.
"""

from __future__ import annotations

import dataclasses
import heapq
import itertools
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from fleet.errors import FleetError
from fleet.execution.skills import SkillCall
from fleet.model.mission import FrozenDict, Mission, Task
from fleet.model.objective import evaluate
from fleet.model.schedule import Assignment, Result, Schedule
from fleet.schedulers import solve, solver_name
from fleet.verify import verify

MIN_DURATION = 1e-3  # a running task about to end still needs a positive duration in the model


@dataclass
class Residual:
    mission: Mission
    frozen: list[Assignment]
    initial: Schedule | None
    impossible: dict[str, str]
    now: float
    rescored: list[str] = field(default_factory=list)
    dropped_windows: list[str] = field(default_factory=list)


@dataclass
class Choice:
    assignments: list[Assignment]  # residual time (0 = now)
    source: str  # "kept" (re-timed current plan) or the solver's name
    score: float
    moved: list[str]
    result: Result | None
    message: str = ""


def build_residual(
    mission: Mission,
    *,
    now: float,
    states: Mapping[str, str],
    running: Mapping[str, tuple[tuple[str, ...], float]],  # task -> (robots, expected end)
    online: Iterable[str],
    positions: Mapping[str, tuple[str | None, tuple[float, float] | None]],  # robot -> (location, xy)
    planned: Mapping[str, tuple[tuple[str, ...], float, float]],
    affected: Iterable[str] = (),
    routes: Mapping[str, Sequence[str | None]] | None = None,
    pinned: Mapping[str, str] | None = None,
) -> Residual:
    """`routes`: per running task, where its current skill leaves the lead robot (None: where it
    is) and the places its later drives go to (`route_ahead`); without it, running work is taken
    to end at the task's location, as the dispatcher's agents do. `pinned`: unstarted tasks that
    one robot must do next (`pinned_by_hands`); they are frozen on it like running work."""
    online_ids = set(online)
    running = dict(running)
    busy = {r for members, _ in running.values() for r in members}
    impossible: dict[str, str] = {}
    for tid in mission.topological_order:  # one pinned task per idle robot, its predecessors done
        rid = (pinned or {}).get(tid)
        if rid is None or tid in running or states.get(tid) not in ("pending", "released"):
            continue
        if rid not in online_ids:  # its object is in an offline robot's hands: it waits for that robot
            impossible[tid] = f"no capable robot online (the object is held by {rid}, offline)"
        elif rid not in busy and mission.is_eligible(rid, tid) and mission.task(tid).team_size == 1 \
                and all(states.get(p) == "done" for p in mission.task(tid).after):
            running[tid] = ((rid,), now + mission.duration(tid, rid))
            busy.add(rid)
    unfinished = [tid for tid in mission.topological_order if states[tid] in ("pending", "released", "running")]
    for tid in unfinished:
        if tid in running or tid in impossible:
            continue
        task = mission.task(tid)
        bad = [p for p in task.after if p in impossible or states[p] in ("failed", "impossible")]
        if bad:
            impossible[tid] = f"after task {bad[0]!r}, which {'cannot be done' if bad[0] in impossible else 'is ' + states[bad[0]]}"
            continue
        eligible = [r for r in mission.eligible_robots(tid) if r in online_ids]
        if len(eligible) < task.team_size:
            offline = [r for r in mission.eligible_robots(tid) if r not in online_ids]
            needs = ", ".join(sorted(task.requires)) or "no capability"
            impossible[tid] = (
                f"no capable robot online (needs {needs}; team of {task.team_size}; "
                f"capable but offline: {', '.join(offline) or 'none'})"
            )
    keep = [tid for tid in unfinished if tid not in impossible]
    keep_set = set(keep)

    coords = mission.travel is None and bool(mission.locations)
    locations = dict(mission.locations)
    starts: dict[str, str | None] = {}
    for r in mission.robots:
        loc, xy = positions[r.id]
        starts[r.id] = loc
        if loc is None and coords and xy is not None:
            starts[r.id] = f"@{r.id}"
            locations[f"@{r.id}"] = xy
    # Running work re-timed from where its robots are: the rest of its skills (expected end) and
    # the drives still ahead; afterwards its robots are where the last of those drives goes.
    remaining: dict[str, float] = {}
    for tid, (members, end) in running.items():
        if tid not in keep_set:
            continue
        here = starts[members[0]]
        route = [here if p is None else p for p in (routes or {}).get(tid, [])]
        if not route and mission.task(tid).location is not None:
            route = [here, mission.task(tid).location]  # the agents' convention: work ends at its place
        stops = [p for p in route if p is not None and (p in locations or p in mission.location_ids)]
        extra = sum(_leg(mission, locations, members[0], a, b) for a, b in itertools.pairwise(stops))
        remaining[tid] = max(end - now, MIN_DURATION) + extra
        if stops:
            for rid in members:
                starts[rid] = stops[-1]
    robots = [dataclasses.replace(r, start=starts[r.id]) for r in mission.robots if r.id in online_ids]
    if not robots:
        # The whole team is offline: every open task is impossible above, and a mission needs a
        # robot, so the (empty) residual keeps the team as it is.
        robots = list(mission.robots)

    frozen: list[Assignment] = []
    tasks: list[Task] = []
    dropped: list[str] = []
    for tid in keep:
        t = mission.task(tid)
        after = tuple(p for p in t.after if p in keep_set)
        durations = FrozenDict({r: d for r, d in t.durations.items() if r in online_ids})
        duration = t.duration
        window = t.window
        location = t.location
        if tid in running:
            members, _ = running[tid]
            rem = remaining[tid]
            durations, duration, window, location = FrozenDict({r: rem for r in members}), None, None, None
            frozen.extend(Assignment(tid, r, 0.0, rem, None, 0.0) for r in members)
        elif window is not None:
            lo, hi = max(0.0, window[0] - now), window[1] - now
            shortest = min((durations.get(r, duration or 0.0) for r in online_ids if r in durations or duration), default=0.0)
            if hi < lo + shortest:
                window = None
                dropped.append(tid)
            else:
                window = (lo, hi)
        tasks.append(dataclasses.replace(t, after=after, durations=durations, duration=duration, window=window,
                                         location=location))

    fitness = None
    rescored = [tid for tid in affected if tid in keep_set]
    if mission.fitness is not None:
        rows: dict[str, dict[str, float]] = {}
        for r in robots:
            row = mission.fitness.get(r.id, FrozenDict())
            rows[r.id] = {tid: row[tid] for tid in keep if tid in row and tid not in rescored}
        fitness = FrozenDict({r: FrozenDict(row) for r, row in rows.items()})
    residual = mission.replace(
        robots=tuple(robots), tasks=tuple(tasks), locations=FrozenDict(locations), fitness=fitness, source=None
    )
    if fitness is not None and rescored:
        residual = rescore(residual, rescored)

    initial: list[Assignment] = list(frozen)
    for tid in keep:
        if tid in running or tid not in planned:
            continue
        members, s, e = planned[tid]
        if all(r in online_ids and residual.is_eligible(r, tid) for r in members) and len(members) == residual.task(tid).team_size:
            s0 = max(0.0, s - now)
            initial.extend(Assignment(tid, r, s0, s0 + (e - s), None, 0.0) for r in members)
    return Residual(residual, frozen, Schedule.of(residual.name, initial), impossible, now, rescored, dropped)


def _leg(mission: Mission, locations: Mapping[str, tuple[float, float]], robot: str, a: str, b: str) -> float:
    """Travel seconds between two places, `@robot` positions included; 0 when the mission cannot tell."""
    if a == b:
        return 0.0
    if mission.travel is None and a in locations and b in locations:
        (x0, y0), (x1, y1) = locations[a], locations[b]
        return math.hypot(x1 - x0, y1 - y0) / mission.robot(robot).speed
    try:
        return mission.travel_time(robot, a, b)
    except KeyError:
        return 0.0


def pinned_by_hands(holding: Mapping[str, str | None], actions: Mapping[str, Sequence[Mapping[str, Any]]],
                    states: Mapping[str, str]) -> dict[str, str]:
    """Unstarted tasks whose object a robot already holds (it picked it, then the task was cut
    short): only that robot can carry on, and it must, before anything else."""
    held = {obj: rid for rid, obj in holding.items() if obj}
    out: dict[str, str] = {}
    for tid, calls in actions.items():
        if states.get(tid) not in ("pending", "released"):
            continue
        obj = next((c.get("args", {}).get("object") for c in calls if c.get("skill") == "pick"), None)
        if obj in held:
            out[tid] = held[obj]
    return out


def route_ahead(calls: Sequence[SkillCall], index: int) -> list[str | None]:
    """For a task running skill `calls[index]`: where that skill leaves the robot (its target if it
    is a drive, None for "where it is") and the targets of the drives after it."""
    current = calls[index] if index < len(calls) else None
    first = str(current.args["target"]) if current is not None and current.skill == "navigate" else None
    return [first, *(str(c.args["target"]) for c in calls[index + 1:] if c.skill == "navigate")]


def rescore(mission: Mission, tasks: Iterable[str]) -> Mission:
    """Fitness for the affected tasks only: 1 for robots that can do them, 0 otherwise (the
    capability mask; an LLM re-score would replace exactly these cells)."""
    assert mission.fitness is not None
    rows = {r: dict(row) for r, row in mission.fitness.items()}
    for tid in tasks:
        for r in mission.robots:
            rows.setdefault(r.id, {})[tid] = 1.0 if mission.is_eligible(r.id, tid) else 0.0
    return mission.replace(fitness=FrozenDict({r: FrozenDict(row) for r, row in rows.items()}))


def retime(res: Residual, planned: Mapping[str, tuple[tuple[str, ...], float, float]],
           skip: frozenset[str] | set[str] = frozenset()) -> list[Assignment] | None:
    """The current plan (same robots, same order) re-timed from now; None when it no longer fits
    (a task without an online robot, a new task, a broken team). Tasks are placed in planned-start
    order among those whose predecessors are placed; `skip` leaves tasks (and edges to them) out."""
    m = res.mission
    free = {r.id: 0.0 for r in m.robots}
    loc = {r.id: r.start for r in m.robots}
    end: dict[str, float] = {}
    busy: dict[str, list[float]] = {u: [] for u in m.resources}
    out = list(res.frozen)
    frozen_ids = set()
    for a in res.frozen:
        frozen_ids.add(a.task)
        free[a.robot] = max(free[a.robot], a.end)
        loc[a.robot] = m.task(a.task).location or loc[a.robot]
        end[a.task] = a.end
    for tid in frozen_ids:
        for u in m.task(tid).uses:
            heapq.heappush(busy[u], end[tid])
    topo = {tid: i for i, tid in enumerate(m.topological_order)}
    todo = [t.id for t in m.tasks if t.id not in frozen_ids and t.id not in skip]
    if any(t not in planned for t in todo):
        return None
    waiting = {t: sum(1 for p in m.task(t).after if p not in frozen_ids and p not in skip) for t in todo}
    ready_heap = [(planned[t][1], topo[t], t) for t in todo if waiting[t] == 0]
    heapq.heapify(ready_heap)
    placed = 0
    while ready_heap:
        _, _, tid = heapq.heappop(ready_heap)
        placed += 1
        task = m.task(tid)
        members = planned[tid][0]
        if len(members) != task.team_size or any(r not in free or not m.is_eligible(r, tid) for r in members):
            return None
        ready = max([0.0, *(end[p] for p in task.after if p in end)])
        if task.window is not None:
            ready = max(ready, task.window[0])
        legs = []
        for r in members:
            travel = m.travel_time(r, loc[r], task.location) if task.location else 0.0
            ready = max(ready, free[r] + travel)
            legs.append((r, travel, loc[r] if task.location else None))
        d = m.team_duration(tid, members)
        for _ in range(2):
            for u in task.uses:
                h = busy[u]
                while h and h[0] <= ready:
                    heapq.heappop(h)
                if len(h) >= m.resources[u]:
                    ready = max(ready, heapq.nsmallest(len(h) - m.resources[u] + 1, h)[-1])
        for u in task.uses:
            heapq.heappush(busy[u], ready + d)
        end[tid] = ready + d
        for r, travel, origin in legs:
            out.append(Assignment(tid, r, ready, ready + d, origin, travel))
            free[r] = ready + d
            if task.location:
                loc[r] = task.location
        for succ in m.successors[tid]:
            if succ in waiting:
                waiting[succ] -= 1
                if waiting[succ] == 0:
                    heapq.heappush(ready_heap, (planned[succ][1], topo[succ], succ))
    return out if placed == len(todo) else None


def moved_tasks(assignments: Iterable[Assignment], planned: Mapping[str, tuple[tuple[str, ...], float, float]]) -> list[str]:
    robots: dict[str, set[str]] = {}
    for a in assignments:
        robots.setdefault(a.task, set()).add(a.robot)
    return sorted(t for t, rs in robots.items() if t in planned and rs != set(planned[t][0]))


def repair(res: Residual, planned: Mapping[str, tuple[tuple[str, ...], float, float]],
           max_moves: int | None = None) -> list[Assignment] | None:
    """Auction repair of the current plan: tasks without a usable assignment (new tasks, work of
    offline robots) go, in precedence order, to the eligible robot that would finish them first if
    appended to its queue; then the last unstarted task of the robot that finishes last moves to
    whichever robot would finish it earlier, while that helps. Bids are computed on the re-timed
    plan, so one repair costs a few passes over the plan, not a solve."""
    m = res.mission
    frozen_ids = {a.task for a in res.frozen}
    keep: dict[str, tuple[tuple[str, ...], float, float]] = {}
    orphans: list[str] = []
    for t in m.topological_order:
        if t in frozen_ids:
            continue
        p = planned.get(t)
        task = m.task(t)
        if p is not None and len(p[0]) == task.team_size and all(r in m.robot_index and m.is_eligible(r, t) for r in p[0]):
            keep[t] = p
        else:
            orphans.append(t)
    timed = retime(res, keep, skip=set(orphans))
    if timed is None:
        return None
    end = {a.task: a.end for a in timed}
    free = {r.id: 0.0 for r in m.robots}
    loc = {r.id: r.start for r in m.robots}
    last_start = {r.id: -1.0 for r in m.robots}
    for a in sorted(timed, key=lambda a: a.end):
        free[a.robot] = a.end
        last_start[a.robot] = max(last_start[a.robot], a.start)
        loc[a.robot] = m.task(a.task).location or loc[a.robot]
    order = {t: (p[0], p[1], p[2]) for t, p in keep.items()}
    for a in timed:
        if a.task in order:
            order[a.task] = (order[a.task][0], a.start, a.end)

    def bid(t: str, robots: Iterable[str]) -> tuple[float, float, tuple[str, ...]]:
        task = m.task(t)
        ready = max([0.0, *(end[p] for p in task.after if p in end)])
        team = []
        for r in sorted(robots, key=lambda r: (free[r] + (m.travel_time(r, loc[r], task.location) if task.location else 0.0), r)):
            team.append(r)
            if len(team) == task.team_size:
                break
        start = max([ready, *(free[r] + (m.travel_time(r, loc[r], task.location) if task.location else 0.0) for r in team)])
        return start + m.team_duration(t, team), start, tuple(team)

    for t in orphans:
        eligible = m.eligible_robots(t)
        if m.task(t).team_size == 1:
            best = min((bid(t, (r,)) for r in eligible), key=lambda b: (b[0], b[2]))
        else:
            best = bid(t, eligible)
        finish, start, team = best
        order[t] = (team, max(start, *(last_start[r] + 1e-9 for r in team)), finish)
        end[t] = finish
        for r in team:
            free[r], last_start[r] = finish, order[t][1]
            loc[r] = m.task(t).location or loc[r]
    for _ in range(max_moves if max_moves is not None else 2 * len(m.robots)):
        late = max(free, key=lambda r: (free[r], r))
        tail = [t for t, (rs, _, _) in order.items() if rs == (late,) and m.task(t).team_size == 1]
        if not tail:
            break
        t = max(tail, key=lambda t: order[t][1])
        if m.successors[t] and any(s in order for s in m.successors[t]):
            break
        others = [r for r in m.eligible_robots(t) if r != late]
        if not others:
            break
        finish, start, team = min((bid(t, (r,)) for r in others), key=lambda b: (b[0], b[2]))
        if finish >= order[t][2] - 1e-6:
            break
        prev = [e for x, (rs, _, e) in order.items() if rs == (late,) and x != t]
        free[late] = max(prev, default=0.0)
        order[t] = (team, max(start, last_start[team[0]] + 1e-9), finish)
        free[team[0]], last_start[team[0]] = finish, order[t][1]
        loc[team[0]] = m.task(t).location or loc[team[0]]
    return retime(res, order)


def _solve(m: Mission, res: Residual, *, solver: str, time_limit: float, seed: int, stability: float,
           hint: bool) -> Result | str:
    """A solve of the residual, or the reason it could not run."""
    try:
        return solve(m, solver=solver_name(solver), time_limit=time_limit, seed=seed, initial_schedule=res.initial if hint else None,
                     frozen=res.frozen, stability=stability, strict_hint=False)  # the plan re-based to now: an order
    except FleetError as exc:
        return str(exc)


def choose(
    res: Residual,
    planned: Mapping[str, tuple[tuple[str, ...], float, float]],
    *,
    solver: str,
    time_limit: float,
    seed: int,
    stability: float,
    reoptimize: bool = True,
) -> Choice:
    """Candidates: the current plan re-timed, its auction repair, and (when `reoptimize`) a solve
    of the residual mission warm-started from the current plan. The best on objective plus
    `stability` per moved task wins; ties keep the current plan."""
    m = res.mission
    candidates: list[Choice] = []
    if not m.tasks:
        return Choice([], "kept", 0.0, [], None, "nothing left to plan")
    kept = retime(res, planned)
    if kept is not None and verify(m, Schedule.of(m.name, kept)).ok:
        candidates.append(Choice(kept, "kept", evaluate(m, Schedule.of(m.name, kept)), [], None))
    fixed = repair(res, planned)
    if fixed is not None and fixed != kept and verify(m, Schedule.of(m.name, fixed)).ok:
        moved = moved_tasks(fixed, planned)
        candidates.append(Choice(fixed, "repair", evaluate(m, Schedule.of(m.name, fixed)) + stability * len(moved), moved, None))
    message = ""
    if reoptimize or not candidates:
        # A replan may fail to improve the plan, never abort the run: a back-end that refuses the
        # residual (or fails) leaves the candidates above, then greedy, then the current plan.
        result = _solve(m, res, solver=solver, time_limit=time_limit, seed=seed, stability=stability, hint=True)
        message = result.message if isinstance(result, Result) else result
        if not (isinstance(result, Result) and result.feasible) and solver != "greedy":
            result = _solve(m, res, solver="greedy", time_limit=time_limit, seed=seed, stability=0.0, hint=False)
            message = f"{solver} found no plan ({message}); greedy used"
        if isinstance(result, Result) and result.feasible:
            new = list(result.schedule.assignments)
            moved = moved_tasks(new, planned)
            candidates.append(Choice(new, result.solver, evaluate(m, result.schedule) + stability * len(moved), moved,
                                     result, message))
    if not candidates:
        return Choice([], "none", float("inf"), [], None, message or "no feasible plan")
    rank = {"kept": 0, "repair": 1}
    return min(candidates, key=lambda c: (c.score, rank.get(c.source, 2)))
