"""A lower bound on an episode's completion time, the same for every method.

How much faster than the best baseline any method could be depends on how close that baseline
already is to the fastest possible run. The bound answers that without solving anything: every
task of the front-end's decomposition has to be carried out once, by an agent that can, and takes
at least its in-task time on that agent; it starts with a drive from wherever that agent was (its
start, or where another task ended: any detour, such as exploring a room, only lengthens the
drive, since door-graph distances obey the triangle inequality); and the agents share the work.

- in-task time `c(t, a)`: the drives between the task's calls at the agent's speed plus the
  seconds its other calls take (`work_seconds`: the task's duration less those drives, never less
  than the calls' fixed skill times), as the simulator and the baselines time them;
- entry drive `e(t)`: the shortest drive into the task's first target from any agent's start or
  from the last target of any other task;
- bound, with `p(t) = min_a c(t, a) + e(t)` sorted from the largest: the larger of the total
  shared out, `sum_t p(t) / agents`, and, for every k >= 0, the k + 1 smallest of the k * agents
  + 1 largest tasks (some agent gets k + 1 of them: with k = 0 the longest task alone).

It ignores precedence, resources and the budget, so it is not tight; a method is judged against
it only where it is close. It assumes every task is run, which holds for every method's successful
runs (`fleet bench partnr` reports the runs below the bound, which should be none).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from typing import Any

from fleet.bench.episodes import Episode
from fleet.execution.household import HouseholdState
from fleet.execution.skills import SKILLS, work_seconds
from fleet.model import Mission


def completion_bound(episode: Episode, mission: Mission, actions: Mapping[str, Sequence[Mapping[str, Any]]]) -> float:
    """Seconds below which no method completes the episode's decomposition (module docstring)."""
    hh = HouseholdState.initial(episode.scene, {a.id: a.start for a in episode.agents})
    scene = hh.scene
    # An object may have been moved by another task first (a move in steps): it is where it
    # starts or where any other task places it, and the bound takes the nearest of these.
    placed: dict[str, dict[str, set[str]]] = {}  # object -> task -> where the task places it
    for tid, calls in actions.items():
        for c in calls:
            args = c.get("args", {})
            if c.get("skill") == "place" and isinstance(args.get("object"), str) and isinstance(args.get("target"), str):
                placed.setdefault(args["object"], {}).setdefault(tid, set()).add(args["target"])

    def places(target: Any, tid: str) -> frozenset[str]:
        t = str(target)
        found = {hh.place_of(t)}.union(*(at for other, at in placed.get(t, {}).items() if other != tid))
        return frozenset(p for p in found if p in scene.room_index or p in scene.furniture_index)

    def metres(a: frozenset[str], b: frozenset[str]) -> float:
        return min((scene.distance(x, y) for x in a for y in b), default=0.0)

    first: dict[str, frozenset[str]] = {}
    last: dict[str, frozenset[str]] = {}
    inner: dict[str, float] = {}
    for t in mission.tasks:
        drives = [places(c.get("args", {}).get("target"), t.id) for c in actions.get(t.id, ()) if c.get("skill") == "navigate"]
        if not drives and t.location is not None:
            drives = [places(t.location, t.id)]
        drives = [d for d in drives if d]
        first[t.id] = drives[0] if drives else frozenset()
        last[t.id] = drives[-1] if drives else frozenset()
        inner[t.id] = sum(metres(a, b) for a, b in itertools.pairwise(drives))
    starts = [places(a.start, "") for a in episode.agents]
    speed = max((r.speed for r in mission.robots), default=1.0)
    per_task = []
    for t in mission.tasks:
        calls = actions.get(t.id, ())
        fixed = sum(SKILLS[str(c["skill"])].time_s for c in calls if c.get("skill") != "navigate" and c.get("skill") in SKILLS)
        drive = {r.id: inner[t.id] / r.speed for r in mission.robots}
        best = min((drive[r] + work_seconds(mission.duration(t.id, r), drive[r], fixed)
                    for r in mission.eligible_robots(t.id)), default=0.0)
        froms = frozenset().union(*starts, *(last[s.id] for s in mission.tasks if s.id != t.id))
        entry = metres(froms, first[t.id]) / speed
        per_task.append(best + entry)
    agents = max(len(episode.agents), 1)
    p = sorted(per_task, reverse=True)
    pigeonhole = [sum(p[k * agents + 1 - (k + 1):k * agents + 1]) for k in range(len(p)) if k * agents + 1 <= len(p)]
    return max([sum(p) / agents, *pigeonhole], default=0.0)
