"""What a front-end hands on: the `Parsed` record, and the mission built from a JSON task graph.

Both front-ends (the offline parser and the LLM) produce the same JSON-shaped task list and turn
it into a Mission here, so neither imports the other.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from fleet.language.assemble import locations_for
from fleet.language.travel import door_layout
from fleet.model import FrozenDict, Mission, Task
from fleet.model.scene import Scene


@dataclass(frozen=True)
class Parsed:
    mission: Mission
    unparsed: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()
    usage: dict[str, Any] = field(default_factory=dict)
    #: the raw JSON-shaped task list ({"id", "description", "duration", "dependencies", ...})
    task_graph: tuple[dict[str, Any], ...] = ()
    #: task id -> skill calls in the episode trace vocabulary, to run the task deterministically
    actions: dict[str, list[dict[str, Any]]] = field(default_factory=dict)


def zero_usage() -> dict[str, Any]:
    return {"calls": 0, "prompt_tokens": 0, "completion_tokens": 0, "total_tokens": 0, "latency_s": 0.0, "cached": 0}


def mission_name(instruction: str) -> str:
    words = re.findall(r"[a-z0-9]+", instruction.lower())[:6]
    return "plan-" + ("-".join(words) or "empty")


def mission_from_graph(
    graph: list[dict[str, Any]],
    team: Mission,
    world: Scene | None,
    *,
    name: str,
    durations: dict[str, dict[str, float]] | None = None,
    extra_locations: dict[str, tuple[float, float]] | None = None,
    fitness: dict[str, dict[str, float]] | None = None,
    warnings: list[str] | None = None,
) -> Mission:
    locs = locations_for(team, world, extra_locations or {})
    travel = team.travel
    if world is not None and team.travel is None:
        # travel follows the world's doors (fleet.language.travel)
        used = {t["location"] for t in graph if t["location"]}
        locs, travel = door_layout(team, world, locs, used, warnings)
    resources = dict(team.resources)
    tasks = []
    for t in graph:
        for r in t["resources"]:
            resources.setdefault(r, 1)
        per = (durations or {}).get(t["id"])
        tasks.append(Task(
            id=t["id"],
            description=t["description"],
            duration=None if per else float(t["duration"]),
            durations=FrozenDict(per or {}),
            requires=frozenset(t["capabilities"]),
            location=t["location"],
            after=tuple(t["dependencies"]),
            uses=tuple(t["resources"]),
        ))
    locations = FrozenDict(locs) if team.travel is None else team.locations
    # a world's door layout may leave out team places; their descriptions go with them
    kept = set(locations) | {p for origin, row in (travel or {}).items() for p in (origin, *row)}
    base = team.replace(name=name, tasks=(), locations=locations, travel=travel, resources=FrozenDict(resources), fitness=None,
                        descriptions=FrozenDict({k: v for k, v in team.descriptions.items() if k in kept}))
    m = base.replace(tasks=tuple(tasks))
    if fitness is not None:
        m = m.replace(fitness=FrozenDict({r: FrozenDict(row) for r, row in fitness.items()}))
    return m
