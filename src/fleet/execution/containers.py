"""Containers held while they are open, not for a whole task.

The front-end gives a household task that opens or closes furniture that furniture as a capacity-1
resource (`fleet.language.assemble`), so a plan never has two agents shut a cabinet on each
other's pick or placement. Holding it for the whole task also serialises the carries and
placements that happen far from the cabinet. The coordinator instead keeps a window per container
and robot, from the start of its `open` to the end of its `close`: robots may open a container
that is open for someone else and work in it together; a `close` waits until every other robot
in a window of that container has reached its own close; an `open` waits while a close of it is
running. The planning view drops these resources, so the schedulers see the moves in parallel.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from typing import Any

from fleet.model.mission import Mission

DOOR_SKILLS = ("open", "close")


def container_uses(task_uses: Sequence[str], calls: Sequence[Mapping[str, Any]]) -> frozenset[str]:
    """The resources of a task that are containers its calls open or close (held by windows)."""
    doors = {str((c.get("args") or {}).get("target")) for c in calls if c.get("skill") in DOOR_SKILLS}
    return frozenset(u for u in task_uses if u in doors)


def without_containers(mission: Mission, actions: Mapping[str, Sequence[Mapping[str, Any]]]) -> Mission:
    """The mission with the container resources of its tasks dropped (the coordinator holds them
    as windows around the open ... close calls). The mission itself when there are none."""
    tasks = []
    changed = False
    for t in mission.tasks:
        drop = container_uses(t.uses, actions.get(t.id) or ())
        if drop:
            changed = True
            t = dataclasses.replace(t, uses=tuple(u for u in t.uses if u not in drop))
        tasks.append(t)
    return mission.replace(tasks=tuple(tasks)) if changed else mission
