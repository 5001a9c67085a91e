"""Moves as the schedulers see them: the fetch is travel into the placement.

A household move runs as: drive to the object, pick it (opening and closing what it is in), carry
it to the destination, place it. The mission holds it as one task at its destination, so a
scheduler sees neither the drive to the object nor the carry, and a precedence between two moves
(the second placed next to the first) makes the second robot wait for the first placement before
it even sets off to fetch. Here a move whose fetch may run early is one of the planning view's
tasks at a place of its own ("fetch:TASK"): travel into it is the drive to the object and the
fetch skills (door-graph metres at the robot's speed), its duration the carry and the placement,
and travel out of it starts at the destination. Travel into a task may overlap waiting for its
predecessors, so the next object's fetch runs while the previous one is being placed (on the same
robot, after it); the carries and placements stay in order. The carry waits because PARTNR counts
a carried object as in its holder's room. The coordinator executes such a move the same way: the
robot fetches ahead (`Coordinator.fetch_ahead`), and the task itself is the carry and placement.

A move may fetch early when its calls are [navigate to the object, pick it (opening and closing
what it is in), navigate to the destination, ...] (an object fetched ahead may have to go back:
`Coordinator.put_back`) and it uses no resource (containers are held by windows,
`fleet.execution.containers`); nor may a task in no order with it handle any object it handles
(it is placed next to an object another step moves): the whole-task timing is then kept. Picking
it early must not undo or pre-empt an earlier step, so the fetch waits for the tasks before it
(transitively) that name its object or one they place it next to (`fetch_waits`), not for all its
predecessors: the next step of an object starts as soon as the previous one has placed it, where
that one put it (`sources`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from fleet.execution.household import HouseholdState
from fleet.execution.skills import SKILLS, work_seconds
from fleet.model.mission import FrozenDict, Mission

PREFIX = "fetch:"


def fetch_prefixes(mission: Mission, actions: Mapping[str, Sequence[Mapping[str, Any]]],
                   objects: Iterable[str] = ()) -> dict[str, int]:
    """task -> how many of its calls are the fetch (up to the drive to its destination), for the
    moves that may fetch before their predecessors are done. `objects`: the scene's object ids."""
    out: dict[str, int] = {}
    named = {tid: _named(calls) for tid, calls in actions.items() if tid in mission.task_index}
    objs = set(objects)
    for t in mission.tasks:
        calls = list(actions.get(t.id) or ())
        if t.uses or t.team_size != 1 or t.location is None or len(calls) < 3 or calls[0].get("skill") != "navigate":
            continue
        obj = calls[0].get("args", {}).get("target")
        k = next((i for i, c in enumerate(calls) if i > 0 and c.get("skill") == "navigate"), None)
        if k is None or calls[k].get("args", {}).get("target") != t.location:
            continue
        if not _plain_fetch(calls[1:k], obj):
            continue  # an object fetched ahead may have to go back where it was
        before = ancestors(mission, t.id)
        # an object it handles that a task in no order with it also handles: their timing matters
        ordered = before | _descendants(mission, t.id) | {t.id}
        mine = named.get(t.id, set()) & objs
        if any(named[u] & mine for u in named if u not in ordered):
            continue
        out[t.id] = k
    return out


def _plain_fetch(calls: Sequence[Mapping[str, Any]], obj: Any) -> bool:
    """The fetch is a pick of the object, or opening what it is in, the pick, and closing it again."""
    skills = [c.get("skill") for c in calls]
    args = [c.get("args") or {} for c in calls]
    if skills == ["pick"]:
        return args[0].get("object") == obj
    return skills == ["open", "pick", "close"] and args[1].get("object") == obj and args[0].get("target") == args[2].get("target")


def fetch_waits(mission: Mission, actions: Mapping[str, Sequence[Mapping[str, Any]]],
                prefixes: Mapping[str, int], objects: Iterable[str]) -> dict[str, frozenset[str]]:
    """task -> the tasks before it (transitively) that name its object or an object those steps
    relate it to (placed next to each other: PARTNR may judge such a group together), or that
    leave a container its fetch opens in another state (open it without closing it, or close it):
    the fetch starts only once they are done. Steps that open and close the container again (they
    take something out or put something in) are not waited for: the container windows keep them
    apart. `objects`: the scene's object ids."""
    objs = set(objects)
    out: dict[str, frozenset[str]] = {}
    for tid, k in prefixes.items():
        calls = actions[tid]
        doors = {str(c["args"]["target"]) for c in calls[1:k] if c.get("skill") == "open"}
        before = ancestors(mission, tid)
        names = {a: _named(actions.get(a) or ()) for a in before}
        group = {str(calls[0]["args"]["target"])}
        grew = True
        while grew:  # the objects the earlier steps relate to it, transitively
            grew = False
            for n in names.values():
                if n & group and not (n & objs) <= group:
                    group |= n & objs
                    grew = True
        out[tid] = frozenset(a for a in before if names[a] & group or doors & _toggled(actions.get(a) or ()))
    return out


def _toggled(calls: Sequence[Mapping[str, Any]]) -> set[str]:
    """Containers whose opens and closes in these calls do not pair up (the state they leave differs)."""
    count: dict[str, int] = {}
    for c in calls:
        if c.get("skill") in ("open", "close"):
            t = str((c.get("args") or {}).get("target"))
            count[t] = count.get(t, 0) + (1 if c.get("skill") == "open" else -1)
    return {t for t, n in count.items() if n}


def sources(mission: Mission, actions: Mapping[str, Sequence[Mapping[str, Any]]], waits: Mapping[str, Iterable[str]],
            done: Iterable[str]) -> dict[str, str]:
    """task -> where the object its first call drives to will be when it gets there, for the tasks
    whose `waits` (earlier steps) move that object and are not all done: where the last of those
    places it."""
    finished = set(done)
    out: dict[str, str] = {}
    for tid, before in waits.items():
        obj = str(actions[tid][0]["args"]["target"])
        movers = [a for a in before if a not in finished and any(
            c.get("skill") == "place" and (c.get("args") or {}).get("object") == obj for c in actions.get(a) or ())]
        if not movers:
            continue
        last = next((a for a in movers if not (set(movers) - {a}) - ancestors(mission, a)), None)
        if last is None:
            continue
        place = [c for c in actions[last] if c.get("skill") == "place" and (c.get("args") or {}).get("object") == obj][-1]
        out[tid] = str(place["args"]["target"])
    return out


def _named(calls: Iterable[Mapping[str, Any]]) -> set[str]:
    return {str(v) for c in calls for v in (c.get("args") or {}).values() if isinstance(v, str)}


def _leg(scene: Any, mission: Mission, a: str, b: str) -> float:
    """Metres between two places: the household's door-graph distance, as the drives take it."""
    if a == b:
        return 0.0
    if (a in scene.room_index or a in scene.furniture_index) and (b in scene.room_index or b in scene.furniture_index):
        return float(scene.distance(a, b))
    return mission.distance(a, b) if a in mission.locations and b in mission.locations else 0.0


def _descendants(mission: Mission, tid: str) -> set[str]:
    seen: set[str] = set()
    stack = list(mission.successors[tid])
    while stack:
        s = stack.pop()
        if s not in seen:
            seen.add(s)
            stack.extend(mission.successors[s])
    return seen


def ancestors(mission: Mission, tid: str) -> set[str]:
    """The tasks a task waits for, transitively."""
    seen: set[str] = set()
    stack = list(mission.task(tid).after)
    while stack:
        p = stack.pop()
        if p not in seen:
            seen.add(p)
            stack.extend(mission.task(p).after)
    return seen


def split_seconds(calls: Sequence[Mapping[str, Any]], k: int, duration: float, times: Mapping[str, float],
                  drive_s: float = 0.0) -> tuple[float, float]:
    """(the seconds a task's first k calls take, the seconds all its non-drive calls take): the
    agents split the duration, less the drives inside the task, over the non-drive calls by their
    fixed times (`fit_durations`)."""
    def fixed(c: Mapping[str, Any]) -> float:
        args = c.get("args") or {}
        if "seconds" in args:
            return float(args["seconds"])
        name = str(c.get("skill"))
        return float(times.get(name, SKILLS[name].time_s if name in SKILLS else 0.0))

    work = [(i, fixed(c)) for i, c in enumerate(calls) if c.get("skill") != "navigate"]
    total = sum(f for _, f in work)
    if total <= 0:
        return 0.0, 0.0
    pool = work_seconds(duration, drive_s, total)
    return pool * sum(f for i, f in work if i < k) / total, pool


def plan_view(mission: Mission, actions: Mapping[str, Sequence[Mapping[str, Any]]], prefixes: Mapping[str, int],
              hh: HouseholdState | None, times: Mapping[str, float], places: Iterable[str] = (),
              holders: Mapping[str, str] | None = None, moved: Mapping[str, str] | None = None) -> Mission:
    """The mission the schedulers see (module docstring). `places`: more locations the robots may
    be at (their current ones, for a replan); `holders`: task -> the robot that has fetched (or is
    fetching) its object, the only robot it can go to; `moved`: task -> where an earlier step will
    have put its object (`sources`). The mission itself when there is nothing to
    change (no household, no such move, or robots of different speeds: travel tables are per team)."""
    live = [t for t in mission.tasks if t.id in prefixes]
    speeds = {r.speed for r in mission.robots}
    if hh is None or not live or len(speeds) != 1:
        return mission
    speed = speeds.pop()
    scene = hh.scene
    holders = holders or {}
    real = sorted({*(t.location for t in mission.tasks if t.location), *(r.start for r in mission.robots if r.start),
                   *places} & set(mission.location_ids))
    # per view place: where a robot arrives from (the object's place) and where it ends (the destination)
    fetch: dict[str, tuple[str, float, str]] = {}  # view place -> (source, fetch seconds, destination)
    tasks = []
    for t in mission.tasks:
        if t.id not in prefixes:
            tasks.append(t)
            continue
        calls = actions[t.id]
        obj = str(calls[0]["args"]["target"])
        held = obj in hh.placement and hh.placement[obj].relation == "held" and t.id not in (moved or {})
        own: dict[str, float] = dict(t.durations) or {r: float(t.duration or 0.0) for r in mission.eligible_robots(t.id)}
        durations = {r: float(d) for r, d in own.items() if t.id not in holders or r == holders[t.id]}
        place = PREFIX + t.id
        assert t.location is not None
        src = (moved or {}).get(t.id) or hh.place_of(obj)  # a held object is where its holder waits
        carry = _leg(scene, mission, src, t.location) / speed
        split = {r: split_seconds(calls, prefixes[t.id], d, times, carry) for r, d in durations.items()}
        fetch[place] = (src, 0.0 if held else max((f for f, _ in split.values()), default=0.0), t.location)
        tasks.append(dataclasses.replace(t, location=place, duration=None, durations=FrozenDict(
            {r: round(work - f + carry, 6) for r, (f, work) in split.items()})))

    locations = dict(mission.locations)
    for p, (_, _, dest) in fetch.items():
        locations[p] = mission.locations[dest]

    def leg(a: str, b: str) -> float:
        return _leg(scene, mission, a, b) / speed

    def end(p: str) -> str:
        return fetch[p][2] if p in fetch else p

    travel: dict[str, dict[str, float]] = {}
    for a in [*real, *fetch]:
        row: dict[str, float] = {}
        for b in real:
            if b != a:
                row[b] = round(leg(end(a), b), 6)
        for b, (src, secs, _) in fetch.items():
            if b != a:
                row[b] = round(leg(end(a), src) + secs, 6)
        travel[a] = row
    return mission.replace(tasks=tuple(tasks), locations=FrozenDict(locations),
                           travel=FrozenDict({a: FrozenDict(r) for a, r in travel.items()}), source=None)
