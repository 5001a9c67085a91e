"""Per-task lookups computed once per solve for the list schedulers (greedy, auction).

`Mission.eligible_robots` filters the team on every call, `travel_time` recomputes a distance and
the mission's frozen mappings are slow to index; on 2000 tasks x 50 robots those calls dominate a
list scheduler's run. Distances are memoised per (origin, target) and divided by the robot's speed
as `Mission.travel_time` does, so the travel times are the same floats.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from fleet.model.mission import UNIFORM_FITNESS, Mission, Task


@dataclass
class Places:
    """The places of a mission by index, for the list schedulers' vectorised finish times: the
    tasks' places first (`targets` of them), then the robots' start places. `row(origin)` is the
    travel from origin to every place at speed 1 (coordinates: the distances of Tables.travel, to
    the bit, before the division by the robot's speed; a table: its seconds to the tasks' places,
    0 to the rest); rows are memoised."""

    mission: Mission
    names: list[str]
    index: dict[str, int]
    targets: int
    travel: Callable[[str, str | None, str | None], float]
    _rows: dict[str | None, np.ndarray] = field(default_factory=dict)

    @property
    def coordinates(self) -> bool:
        return self.mission.travel is None

    def row(self, origin: str | None) -> np.ndarray:
        got = self._rows.get(origin)
        if got is None:
            if origin is None or not self.names:
                got = np.zeros(len(self.names))
            elif self.coordinates:
                x0, y0 = self.mission.locations[origin]
                got = np.array([math.hypot(x - x0, y - y0) for x, y in (self.mission.locations[p] for p in self.names)])
            else:
                robot = self.mission.robots[0].id  # a table gives every robot the same seconds
                got = np.array([self.travel(robot, origin, p) for p in self.names[: self.targets]]
                               + [0.0] * (len(self.names) - self.targets))
            self._rows[origin] = got
        return got


@dataclass
class Tables:
    mission: Mission
    task: dict[str, Task]
    eligible: dict[str, tuple[str, ...]]
    durations: dict[str, dict[str, float]]  # task -> {eligible robot: seconds}
    speed: dict[str, float]
    _dist: dict[tuple[str, str], float] = field(default_factory=dict)
    _xy: dict[str, tuple[float, float]] = field(default_factory=dict)
    _costs: dict[str, dict[str, float]] | None = None
    _places: Places | None = None

    @property
    def places(self) -> Places:
        if self._places is None:
            m = self.mission
            names = sorted({t.location for t in m.tasks if t.location is not None})
            targets = len(names)
            names += sorted({r.start for r in m.robots if r.start is not None} - set(names))
            self._places = Places(m, names, {p: k for k, p in enumerate(names)}, targets, self.travel)
        return self._places

    @property
    def costs(self) -> dict[str, dict[str, float]]:
        """task -> {eligible robot: Mission.cost(robot, task)}, the same floats, computed once."""
        if self._costs is None:
            m, o = self.mission, self.mission.objective
            fitness = {r: dict(row) for r, row in m.fitness.items()} if m.fitness is not None else {}
            start = {r.id: r.start for r in m.robots}
            self._costs = {}
            for tid, robots in self.eligible.items():
                loc = self.task[tid].location
                row = self._costs[tid] = {}
                for r in robots:
                    f = fitness.get(r, {}).get(tid, UNIFORM_FITNESS) if m.fitness is not None else UNIFORM_FITNESS
                    travel = m.travel_time(r, start[r], loc) if o.tau else 0.0
                    row[r] = o.pair_cost(f, travel)
        return self._costs

    def travel(self, robot: str, origin: str | None, target: str | None) -> float:
        if origin is None or target is None or origin == target:
            return 0.0
        if self.mission.travel is not None:
            return self.mission.travel_time(robot, origin, target)
        key = (origin, target)
        d = self._dist.get(key)
        if d is None:
            (x0, y0), (x1, y1) = self._xy[origin], self._xy[target]
            d = self._dist[key] = math.hypot(x1 - x0, y1 - y0)
        return d / self.speed[robot]

    def team_duration(self, task: str, team: tuple[str, ...]) -> float:
        row = self.durations[task]
        return max(row[r] for r in team)


#: the tables of the last few missions (by identity): greedy, the auction, the local search and the
#: bounds of one solve share them
_CACHE: dict[int, tuple[weakref.ref[Mission], Tables]] = {}
_CACHE_SIZE = 4


def tables(mission: Mission) -> Tables:
    got = _CACHE.get(id(mission))
    if got is not None and got[0]() is mission:
        return got[1]
    robots = [(r.id, r.capabilities) for r in mission.robots]
    eligible: dict[str, tuple[str, ...]] = {}
    durations: dict[str, dict[str, float]] = {}
    for t in mission.tasks:
        own = dict(t.durations)
        # Mission.eligible_robots, without its per-call overhead: every capability and a duration
        ids = tuple(r for r, caps in robots if t.requires <= caps and (t.duration is not None or r in own))
        eligible[t.id] = ids
        durations[t.id] = {r: own.get(r, t.duration) for r in ids}  # type: ignore[misc]
    tab = Tables(mission, {t.id: t for t in mission.tasks}, eligible, durations,
                 {r.id: r.speed for r in mission.robots}, _xy=dict(mission.locations))
    if len(_CACHE) >= _CACHE_SIZE:
        _CACHE.pop(next(iter(_CACHE)))
    _CACHE[id(mission)] = (weakref.ref(mission), tab)
    return tab
