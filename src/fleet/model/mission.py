"""Problem data: the team, places, resources and task graph of one mission.

Everything here is immutable once built (frozen dataclasses, read-only mappings); a change is
``mission.replace(...)``, which builds and validates a new mission. No solver and no LLM is imported.
"""

from __future__ import annotations

import dataclasses
import heapq
import math
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, TypeVar

K = TypeVar("K")
V = TypeVar("V")

#: Fitness score used for every eligible (robot, task) pair when a mission gives none.
UNIFORM_FITNESS = 1.0


class FrozenDict(Mapping[K, V]):
    """A read-only, picklable mapping (MappingProxyType does not pickle, and the benchmark
    ships missions to worker processes)."""

    __slots__ = ("_data", "_hash")

    def __init__(self, data: Mapping[K, V] | Iterable[tuple[K, V]] = ()) -> None:
        self._data: dict[K, V] = dict(data)
        self._hash: int | None = None

    def __getitem__(self, key: K) -> V:
        return self._data[key]

    def __iter__(self) -> Iterator[K]:
        return iter(self._data)

    def __len__(self) -> int:
        return len(self._data)

    def __repr__(self) -> str:
        return f"FrozenDict({self._data!r})"

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Mapping):
            return dict(self._data) == dict(other)
        return NotImplemented

    def __hash__(self) -> int:
        if self._hash is None:
            self._hash = hash(frozenset(self._data.items()))
        return self._hash

    def __reduce__(self) -> tuple[Any, ...]:
        return (FrozenDict, (self._data,))


def _freeze_mapping(value: Any, inner: bool = False) -> Any:
    """Plain dicts given by a caller become FrozenDicts (one level deeper for tables)."""
    if isinstance(value, Mapping) and not isinstance(value, FrozenDict):
        value = FrozenDict(value)
    if inner and isinstance(value, FrozenDict) and any(
        isinstance(v, Mapping) and not isinstance(v, FrozenDict) for v in value.values()
    ):
        value = FrozenDict({k: _freeze_mapping(v) for k, v in value.items()})
    return value


def _set(obj: object, name: str, value: Any) -> None:
    object.__setattr__(obj, name, value)  # only in __post_init__, before anyone holds the object


@dataclass(frozen=True)
class Robot:
    id: str
    capabilities: frozenset[str] = frozenset()
    speed: float = 1.0  # m/s; scales coordinate travel, not explicit travel tables
    start: str | None = None  # location id; None means "already wherever its first task is"
    profile: str = ""  # free text for the fitness prompt
    vda5050: Mapping[str, Any] | None = field(default=None, compare=False)  # VDA 5050 entry (schema.VdaRobotSpec), as a dict

    def __post_init__(self) -> None:
        if isinstance(self.capabilities, list | set | tuple):
            _set(self, "capabilities", frozenset(self.capabilities))


@dataclass(frozen=True)
class Task:
    id: str
    description: str = ""
    duration: float | None = None  # seconds on any eligible robot
    durations: FrozenDict[str, float] = field(default_factory=FrozenDict)  # per-robot overrides
    requires: frozenset[str] = frozenset()
    location: str | None = None
    after: tuple[str, ...] = ()
    window: tuple[float, float] | None = None  # (release, deadline) on start and end
    uses: tuple[str, ...] = ()
    team_size: int = 1

    def __post_init__(self) -> None:
        # Callers building tasks in code may pass lists and dicts; keep the object immutable anyway.
        _set(self, "durations", _freeze_mapping(self.durations))
        if isinstance(self.requires, list | set | tuple):
            _set(self, "requires", frozenset(self.requires))
        for name in ("after", "uses", "window"):
            if isinstance(getattr(self, name), list):
                _set(self, name, tuple(getattr(self, name)))


@dataclass(frozen=True)
class Objective:
    """Weights of the paper's eq. 1: alpha*C_max + beta*sum(C_i) + lambda*sum(c_ij x_ij),
    with c_ij = 1/(1 + gamma*f_ij) + tau*travel_ij."""

    alpha: float = 1.0
    beta: float = 0.01
    lambda_: float = 0.1
    gamma: float = 1.0
    tau: float = 0.0

    def pair_cost(self, fitness: float, travel: float) -> float:
        """c_ij from the pair's fitness f_ij and its travel from the robot's start."""
        return 1.0 / (1.0 + self.gamma * fitness) + self.tau * travel


@dataclass(frozen=True)
class Mission:
    name: str
    robots: tuple[Robot, ...]
    tasks: tuple[Task, ...] = ()
    locations: FrozenDict[str, tuple[float, float]] = field(default_factory=FrozenDict)
    travel: FrozenDict[str, FrozenDict[str, float]] | None = None  # explicit seconds, from -> to
    resources: FrozenDict[str, int] = field(default_factory=FrozenDict)
    #: location id -> what stands there ("a bucket of ice"), free text for the language front-ends
    descriptions: FrozenDict[str, str] = field(default_factory=FrozenDict)
    fitness: FrozenDict[str, FrozenDict[str, float]] | None = None
    objective: Objective = field(default_factory=Objective)
    source: str | None = field(default=None, compare=False)  # file it came from, for messages

    def __post_init__(self) -> None:
        from fleet.model.validate import validate_mission

        for name in ("robots", "tasks"):
            if isinstance(getattr(self, name), list):
                _set(self, name, tuple(getattr(self, name)))
        _set(self, "locations", _freeze_mapping(self.locations))
        _set(self, "resources", _freeze_mapping(self.resources))
        _set(self, "descriptions", _freeze_mapping(self.descriptions))
        _set(self, "travel", _freeze_mapping(self.travel, inner=True))
        _set(self, "fitness", _freeze_mapping(self.fitness, inner=True))
        if isinstance(self.locations, FrozenDict) and any(isinstance(v, list) for v in self.locations.values()):
            _set(self, "locations", FrozenDict({k: tuple(v) for k, v in self.locations.items()}))
        validate_mission(self)

    # -- construction ---------------------------------------------------------------------
    def replace(self, **changes: Any) -> Mission:
        """A new, validated mission with some fields changed (the replanning entry point)."""
        return dataclasses.replace(self, **changes)

    def with_tasks(self, tasks: Iterable[Task]) -> Mission:
        """Replace the tasks; fitness entries of tasks that are gone are dropped with them."""
        new = tuple(tasks)
        if self.fitness is None:
            return self.replace(tasks=new)
        ids = {t.id for t in new}
        fitness = FrozenDict({r: FrozenDict({t: f for t, f in row.items() if t in ids}) for r, row in self.fitness.items()})
        return self.replace(tasks=new, fitness=fitness)

    # -- lookups --------------------------------------------------------------------------
    @cached_property
    def robot_index(self) -> Mapping[str, Robot]:
        return FrozenDict((r.id, r) for r in self.robots)

    @cached_property
    def task_index(self) -> Mapping[str, Task]:
        return FrozenDict((t.id, t) for t in self.tasks)

    def robot(self, robot_id: str) -> Robot:
        return self.robot_index[robot_id]

    def task(self, task_id: str) -> Task:
        return self.task_index[task_id]

    @property
    def robot_ids(self) -> tuple[str, ...]:
        return tuple(r.id for r in self.robots)

    @property
    def task_ids(self) -> tuple[str, ...]:
        return tuple(t.id for t in self.tasks)

    @property
    def location_ids(self) -> tuple[str, ...]:
        ids = dict.fromkeys(self.locations)
        for origin, row in (self.travel or {}).items():
            ids.update(dict.fromkeys([origin, *row]))
        return tuple(ids)

    # -- eligibility and durations ----------------------------------------------------------
    def capable(self, robot: Robot, task: Task) -> bool:
        return task.requires <= robot.capabilities

    def is_eligible(self, robot_id: str, task_id: str) -> bool:
        return robot_id in self.eligible_sets[task_id]

    @cached_property
    def eligible_sets(self) -> Mapping[str, frozenset[str]]:
        return FrozenDict((t.id, frozenset(self.eligible_robots(t.id))) for t in self.tasks)

    def eligible_robots(self, task_id: str) -> tuple[str, ...]:
        """Robots that have every required capability and a duration for the task."""
        task = self.task_index[task_id]
        return tuple(
            r.id
            for r in self.robots
            if self.capable(r, task) and (task.duration is not None or r.id in task.durations)
        )

    def duration(self, task_id: str, robot_id: str) -> float:
        task = self.task_index[task_id]
        if robot_id in task.durations:
            return task.durations[robot_id]
        if task.duration is None:
            raise KeyError(f"task {task_id!r} has no duration for robot {robot_id!r}")
        return task.duration

    def team_duration(self, task_id: str, robot_ids: Iterable[str]) -> float:
        """A team task lasts as long as its slowest member; every member is busy throughout."""
        return max(self.duration(task_id, r) for r in robot_ids)

    # -- travel -----------------------------------------------------------------------------
    def travel_time(self, robot_id: str, origin: str | None, target: str | None) -> float:
        """Seconds for a robot to go from one location to another (0 when either is unknown)."""
        if origin is None or target is None or origin == target:
            return 0.0
        if self.travel is not None:
            return self._travel_table(origin, target)
        return self.distance(origin, target) / self.robot_index[robot_id].speed

    def distance(self, origin: str, target: str) -> float:
        (x0, y0), (x1, y1) = self.locations[origin], self.locations[target]
        return math.hypot(x1 - x0, y1 - y0)

    def _travel_table(self, origin: str, target: str) -> float:
        assert self.travel is not None
        row = self.travel.get(origin)
        if row is not None and target in row:
            return row[target]
        back = self.travel.get(target)
        if back is not None and origin in back:
            return back[origin]  # tables may give one direction only; travel is then symmetric
        raise KeyError(f"no travel time from {origin!r} to {target!r}")

    # -- fitness and cost ---------------------------------------------------------------------
    def fitness_score(self, robot_id: str, task_id: str) -> float:
        if not self.is_eligible(robot_id, task_id):
            return 0.0
        if self.fitness is None:
            return UNIFORM_FITNESS
        return self.fitness.get(robot_id, FrozenDict()).get(task_id, UNIFORM_FITNESS)

    def cost(self, robot_id: str, task_id: str) -> float:
        """c_ij of eq. 1: 1/(1 + gamma f_ij) + tau * travel from the robot's start."""
        travel = self.travel_time(robot_id, self.robot_index[robot_id].start, self.task_index[task_id].location)
        return self.objective.pair_cost(self.fitness_score(robot_id, task_id), travel)

    # -- graph ---------------------------------------------------------------------------------
    @cached_property
    def successors(self) -> Mapping[str, tuple[str, ...]]:
        succ: dict[str, list[str]] = {t.id: [] for t in self.tasks}
        for t in self.tasks:
            for p in t.after:
                succ[p].append(t.id)
        return FrozenDict((k, tuple(v)) for k, v in succ.items())

    @cached_property
    def topological_order(self) -> tuple[str, ...]:
        """Tasks in a precedence-respecting order, stable with respect to file order."""
        indeg = {t.id: len(t.after) for t in self.tasks}
        ready = [t.id for t in self.tasks if indeg[t.id] == 0]
        order: list[str] = []
        position = {t.id: i for i, t in enumerate(self.tasks)}
        heap = [(position[t], t) for t in ready]
        heapq.heapify(heap)
        while heap:
            _, tid = heapq.heappop(heap)
            order.append(tid)
            for s in self.successors[tid]:
                indeg[s] -= 1
                if indeg[s] == 0:
                    heapq.heappush(heap, (position[s], s))
        return tuple(order)

    @property
    def has_travel(self) -> bool:
        return any(t.location is not None for t in self.tasks) and (
            bool(self.locations) or self.travel is not None
        )
