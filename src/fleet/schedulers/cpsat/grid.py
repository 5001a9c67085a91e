"""The integer time grid CP-SAT works on.

Every time is measured in ticks of 1/scale seconds. Durations and travel times are rounded UP, so a
grid solution re-emitted with true durations (start from the grid, end = start + true duration)
only gets shorter and still satisfies precedence, travel, overlap and capacity; releases are
rounded up and deadlines down for the same reason. When all mission data lies on the grid the
model is exact and CP-SAT's optimum is the true optimum.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field

from fleet.model.mission import Mission
from fleet.schedulers.base import SolveParams

#: Largest grid horizon we accept; CP-SAT propagates fine far beyond, but coarser is faster.
MAX_TICKS = 10**8
SCALES = (1, 10, 100, 1000)


def duration_table(mission: Mission) -> dict[str, dict[str, float]]:
    """task -> {eligible robot: seconds}, in robot order; computed once per solve."""
    return {t.id: {r: mission.duration(t.id, r) for r in mission.eligible_robots(t.id)} for t in mission.tasks}


def _on_grid(values: Iterable[float], scale: int) -> bool:
    return all(abs(v * scale - round(v * scale)) <= 1e-9 * max(1.0, abs(v * scale)) for v in values)


@dataclass
class Grid:
    mission: Mission
    scale: int
    exact: bool  # every duration, travel time, window and frozen time is a whole number of ticks
    horizon: int  # ticks; no schedule we look for ends later
    seconds_of: dict[str, dict[str, float]]  # duration_table(mission)
    _travel: dict[tuple[float, str | None, str | None], int] = field(default_factory=dict)

    def up(self, seconds: float) -> int:
        return math.ceil(seconds * self.scale - 1e-9)

    def down(self, seconds: float) -> int:
        return math.floor(seconds * self.scale + 1e-9)

    def seconds(self, ticks: int) -> float:
        return ticks / self.scale

    def duration(self, task_id: str, robot_id: str) -> int:
        return self.up(self.seconds_of[task_id][robot_id])

    def eligible(self, task_id: str) -> tuple[str, ...]:
        return tuple(self.seconds_of[task_id])

    def travel(self, robot_id: str, origin: str | None, target: str | None) -> int:
        """Travel ticks, rounded up; cached per (speed, origin, target)."""
        if origin is None or target is None or origin == target:
            return 0
        speed = 1.0 if self.mission.travel is not None else self.mission.robot(robot_id).speed
        key = (speed, origin, target)
        got = self._travel.get(key)
        if got is None:
            got = self._travel[key] = self.up(self.mission.travel_time(robot_id, origin, target))
        return got


def _max_travel(mission: Mission) -> float:
    if not mission.has_travel:
        return 0.0
    if mission.travel is not None:
        return max((v for row in mission.travel.values() for v in row.values()), default=0.0)
    xs = [p[0] for p in mission.locations.values()]
    ys = [p[1] for p in mission.locations.values()]
    diag = math.hypot(max(xs) - min(xs), max(ys) - min(ys)) if xs else 0.0
    return diag / min(r.speed for r in mission.robots)


def make_grid(mission: Mission, params: SolveParams) -> Grid:
    """Pick the coarsest scale that puts all data on the grid, else 1000 ticks/s (coarser if huge).
    The horizon is long enough for any schedule worth having."""
    table = duration_table(mission)
    values: list[float] = [params.release_time]
    for t in mission.tasks:
        values.extend(table[t.id].values())
        if t.window is not None:
            values.extend(t.window)
    for members in params.frozen.values():
        for a in members:
            values.extend((a.start, a.end))
    travel_exact = not mission.has_travel or (
        mission.travel is not None
        and all(float(v).is_integer() or _on_grid([v], 1000) for row in mission.travel.values() for v in row.values())
    )
    if mission.travel is not None and mission.has_travel:
        values.extend(v for row in mission.travel.values() for v in row.values())
    longest = max((d for row in table.values() for d in row.values()), default=0.0)
    latest = max([params.release_time, *(t.window[1] for t in mission.tasks if t.window is not None)])
    frozen_end = max((a.end for ms in params.frozen.values() for a in ms), default=0.0)
    horizon_s = (
        max(latest, frozen_end, params.release_time)
        + sum(max(row.values()) for row in table.values())
        + (len(mission.tasks) + 1) * _max_travel(mission)
        + longest
        + 1.0
    )
    chosen, exact = 0, False
    if travel_exact:
        for s in SCALES:
            if horizon_s * s > MAX_TICKS:
                break
            if _on_grid(values, s):
                chosen, exact = s, True
                break
    if not chosen:
        chosen = SCALES[-1]
        while chosen > 1 and horizon_s * chosen > MAX_TICKS:
            chosen //= 10
    return Grid(mission, chosen, exact, math.ceil(horizon_s * chosen) + 1, table)
