"""The loader's rules (docs/formats.md), checked whenever a Mission is built.

Each failure raises InputError naming the file, the field and the ids involved.
"""

from __future__ import annotations

import math
from collections import Counter
from typing import TYPE_CHECKING

from fleet.errors import InputError
from fleet.text import lone_surrogate, magnitude, one_line

if TYPE_CHECKING:
    from fleet.model.mission import Mission


#: The supported range (docs/formats.md): every time a schedule of the mission can need is at
#: most MAX_SECONDS, every coordinate at most MAX_COORDINATE in size. Within it every back-end is
#: exact to well under the verifier's 1e-5 s: a double still resolves 1.5e-8 s at 1e8 s, CP-SAT's
#: integer ticks stay far from overflow, and CBC, whose tolerances first gave a wrong
#: "infeasible" near 7e8 s, keeps a margin of seven.
MAX_SECONDS = 1e8
MAX_COORDINATE = 1e8
#: More units than tasks change nothing; the cap keeps capacities inside CP-SAT's integers.
MAX_CAPACITY = 10**6
#: Objective weights are 0 or in this range: the objective of a schedule stays a finite number
#: and CP-SAT's integer weights (eq. 1 scaled) stay exact enough to order schedules.
MIN_WEIGHT, MAX_WEIGHT = 1e-6, 1e6


def _fail(mission: Mission, field: str, message: str) -> None:
    raise InputError(message, source=mission.source, field=field)


def find_cycle(successors: dict[str, list[str]]) -> list[str] | None:
    """One cycle of a directed graph as a closed list of nodes [a, b, ..., a], or None."""
    state: dict[str, int] = {}  # 1 = on the stack, 2 = finished
    for root in successors:
        if state.get(root):
            continue
        stack: list[tuple[str, int]] = [(root, 0)]
        path: list[str] = [root]
        state[root] = 1
        while stack:
            node, i = stack[-1]
            nexts = successors.get(node, [])
            if i < len(nexts):
                stack[-1] = (node, i + 1)
                nxt = nexts[i]
                if state.get(nxt) == 1:
                    return [*path[path.index(nxt):], nxt]
                if not state.get(nxt):
                    state[nxt] = 1
                    stack.append((nxt, 0))
                    path.append(nxt)
            else:
                state[node] = 2
                stack.pop()
                path.pop()
    return None


def _finite(x: float) -> bool:
    return isinstance(x, int | float) and math.isfinite(x)


def validate_mission(m: Mission) -> None:
    if not m.robots:
        _fail(m, "robots", "a mission needs at least one robot")
    for kind, ids in (("robots", [r.id for r in m.robots]), ("tasks", [t.id for t in m.tasks])):
        dup = [i for i, n in Counter(ids).items() if n > 1]
        if dup:
            _fail(m, kind, f"duplicate id {dup[0]!r}")
        for i in ids:
            if not isinstance(i, str) or not i:
                _fail(m, kind, f"ids must be non-empty strings, got {i!r}")
            _check_id(m, kind, i)
    for kind, keys in (("locations", list(m.locations)), ("resources", list(m.resources))):
        for i in keys:
            if isinstance(i, str):
                _check_id(m, kind, i)

    _validate_places(m)
    locations = set(m.location_ids)
    robot_ids = set(m.robot_ids)
    task_ids = set(m.task_ids)

    for lid, text in m.descriptions.items():
        if lid not in locations:
            _fail(m, f"descriptions[{lid}]", f"unknown location {lid!r}")
        if not isinstance(text, str) or not text.strip():
            _fail(m, f"descriptions[{lid}]", f"must be a non-empty text, got {text!r}")

    for r in m.robots:
        if not _finite(r.speed) or r.speed <= 0:
            _fail(m, f"robots[{r.id}].speed", f"must be a positive number, got {r.speed!r}")
        if r.start is not None and r.start not in locations:
            _fail(m, f"robots[{r.id}].start", f"unknown location {r.start!r}")

    _validate_travel_range(m)

    for res, cap in m.resources.items():
        if not isinstance(cap, int) or isinstance(cap, bool) or cap < 1:
            _fail(m, f"resources[{res}]", f"capacity must be a whole number >= 1, got {cap!r}")
        if cap > MAX_CAPACITY:
            _fail(m, f"resources[{res}]", f"capacity {magnitude(cap)} is above the supported {MAX_CAPACITY:,} "
                  "(leave the task's `uses` out for no limit)")

    capabilities = set().union(*(r.capabilities for r in m.robots))
    for t in m.tasks:
        where = f"tasks[{t.id}]"
        if t.duration is None and not t.durations:
            _fail(m, f"{where}.duration", "a task needs a duration or per-robot durations")
        if t.duration is not None:
            _check_duration(m, f"{where}.duration", t.duration)
        for rid, d in t.durations.items():
            if rid not in robot_ids:
                _fail(m, f"{where}.durations", f"unknown robot {rid!r}")
            _check_duration(m, f"{where}.durations.{rid}", d)
        for p in t.after:
            if p not in task_ids:
                _fail(m, f"{where}.after", f"unknown task {p!r}")
            if p == t.id:
                _fail(m, f"{where}.after", f"task {t.id!r} cannot come after itself")
        if len(set(t.after)) != len(t.after):
            _fail(m, f"{where}.after", "lists a task twice")
        if t.location is not None and t.location not in locations:
            _fail(m, f"{where}.location", f"unknown location {t.location!r}")
        for u in t.uses:
            if u not in m.resources:
                _fail(m, f"{where}.uses", f"unknown resource {u!r}")
        if t.window is not None:
            lo, hi = t.window
            if not (_finite(lo) and _finite(hi)):
                _fail(m, f"{where}.window", f"must be two finite numbers, got {list(t.window)!r}")
            if lo < 0:
                _fail(m, f"{where}.window", f"release {lo} is negative")
            if hi < lo:
                _fail(m, f"{where}.window", f"closes at {hi} before it opens at {lo}")
            if hi > MAX_SECONDS:
                _fail(m, f"{where}.window", f"closes at {magnitude(hi)} s, after the supported horizon of {magnitude(MAX_SECONDS)} s "
                      "(leave the deadline far but inside it, or give no window)")
        if not isinstance(t.team_size, int) or t.team_size < 1:
            _fail(m, f"{where}.team_size", f"must be a whole number >= 1, got {t.team_size!r}")
        missing = sorted(t.requires - capabilities)
        if missing:
            names = ", ".join(repr(c) for c in missing)
            _fail(m, f"{where}.requires", f"no robot has capability {names}" if len(missing) == 1
                  else f"no robot has capabilities {names}")
        eligible = m.eligible_robots(t.id)
        if not eligible:
            _fail(
                m,
                f"{where}.requires",
                f"no robot has all of {sorted(t.requires)} and a duration for this task"
                + (f" (durations are given for {sorted(t.durations)} only)" if t.durations else ""),
            )
        if len(eligible) < t.team_size:
            _fail(
                m,
                f"{where}.team_size",
                f"needs {magnitude(t.team_size)} robots at once but only {len(eligible)} are eligible: {list(eligible)}",
            )

    _validate_horizon(m)

    cycle = find_cycle({t.id: list(m.successors[t.id]) for t in m.tasks})
    if cycle:
        _fail(m, "tasks.after", "precedence cycle: " + " -> ".join(cycle))

    if m.fitness is not None:
        for rid, row in m.fitness.items():
            if rid not in robot_ids:
                _fail(m, "fitness", f"unknown robot {rid!r}")
            for tid, score in row.items():
                if tid not in task_ids:
                    _fail(m, f"fitness.{rid}", f"unknown task {tid!r}")
                if not _finite(score) or not 0.0 <= score <= 1.0:
                    _fail(m, f"fitness.{rid}.{tid}", f"must be a number in [0, 1], got {score!r}")

    o = m.objective
    for name in ("alpha", "beta", "lambda_", "gamma", "tau"):
        v = getattr(o, name)
        if not _finite(v) or v < 0:
            _fail(m, f"objective.{name.rstrip('_')}", f"must be a finite number >= 0, got {v!r}")
        if v and not MIN_WEIGHT <= v <= MAX_WEIGHT:
            _fail(m, f"objective.{name.rstrip('_')}", f"must be 0 or between {magnitude(MIN_WEIGHT)} and "
                  f"{magnitude(MAX_WEIGHT)}, got {magnitude(v)}")


def _check_id(m: Mission, kind: str, i: str) -> None:
    """Ids are printed in tables, messages and files: one line of valid Unicode."""
    if one_line(i) != i:
        _fail(m, kind, f"ids must not contain control characters (a newline, a tab), got {i!r}")
    if lone_surrogate(i) is not None:
        _fail(m, kind, f"ids must be valid Unicode, got {i!r} (a lone surrogate)")


def _check_duration(m: Mission, field: str, d: float) -> None:
    if not _finite(d) or d <= 0:
        _fail(m, field, f"must be a positive number of seconds, got {d!r}")
    if d > MAX_SECONDS:
        _fail(m, field, f"{magnitude(d)} s is above the supported {magnitude(MAX_SECONDS)} s")


def longest_leg(m: Mission) -> float:
    """An upper bound on any travel time of the mission, in seconds (0 without places)."""
    if m.travel is not None:
        return max((s for row in m.travel.values() for s in row.values()), default=0.0)
    if not m.locations:
        return 0.0
    xs = [float(xy[0]) for xy in m.locations.values()]
    ys = [float(xy[1]) for xy in m.locations.values()]
    return math.hypot(max(xs) - min(xs), max(ys) - min(ys)) / min(r.speed for r in m.robots)


def _validate_travel_range(m: Mission) -> None:
    """No travel time may exceed MAX_SECONDS: finite coordinates can still be too far apart for a
    speed that is too small (and distance / speed can overflow a float)."""
    if m.travel is not None or not m.locations:
        return
    xs = [float(xy[0]) for xy in m.locations.values()]
    ys = [float(xy[1]) for xy in m.locations.values()]
    span = math.hypot(max(xs) - min(xs), max(ys) - min(ys))
    for r in m.robots:
        leg = span / r.speed
        if not _finite(leg) or leg > MAX_SECONDS:
            took = f"{magnitude(leg)} s" if _finite(leg) else "longer than a float can hold"
            _fail(m, f"robots[{r.id}].speed", f"{r.speed!r} m/s is too slow: crossing the {magnitude(span)} m the places "
                  f"span would take {took}, above the supported {magnitude(MAX_SECONDS)} s")


def _validate_horizon(m: Mission) -> None:
    """Done one after another, with the longest leg before each, after the latest release, the
    tasks must still end inside MAX_SECONDS (each value alone being in range is not enough)."""
    serial = sum(max([*t.durations.values(), *([t.duration] if t.duration is not None else [])]) for t in m.tasks)
    located = sum(1 for t in m.tasks if t.location is not None)
    release = max((t.window[0] for t in m.tasks if t.window is not None), default=0.0)
    span = release + serial + located * longest_leg(m)
    if span > MAX_SECONDS:
        _fail(m, "tasks", f"the tasks can need up to {magnitude(span)} s (all of them one after another, with the longest "
              f"leg before each, after the latest release), above the supported horizon of {magnitude(MAX_SECONDS)} s")


def _validate_places(m: Mission) -> None:
    for lid, xy in m.locations.items():
        if len(xy) != 2 or not all(_finite(c) for c in xy):
            _fail(m, f"locations[{lid}]", f"must be [x, y] with finite numbers, got {list(xy)!r}")
        if any(abs(c) > MAX_COORDINATE for c in xy):
            _fail(m, f"locations[{lid}]", f"{list(xy)!r} lies outside the supported +-{magnitude(MAX_COORDINATE)} m")
    if m.travel is None:
        return
    for a, row in m.travel.items():
        for b, s in row.items():
            if not _finite(s) or s < 0:
                _fail(m, f"travel.{a}.{b}", f"must be a number of seconds >= 0, got {s!r}")
            if s > MAX_SECONDS:
                _fail(m, f"travel.{a}.{b}", f"{magnitude(s)} s is above the supported {magnitude(MAX_SECONDS)} s")
    used = {t.location for t in m.tasks if t.location} | {r.start for r in m.robots if r.start}
    used_sorted = sorted(x for x in used if x is not None)
    for i, a in enumerate(used_sorted):
        for b in used_sorted[i + 1 :]:
            if b not in m.travel.get(a, {}) and a not in m.travel.get(b, {}):
                _fail(m, "travel", f"no travel time between {a!r} and {b!r}")
