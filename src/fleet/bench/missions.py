"""Seeded generator of FLEET-style missions, and the named instance suites of `fleet bench solvers`.

A generated mission looks like the paper's: a heterogeneous team (legged inspectors, mobile
manipulators, drones) with capability masks, per-robot durations, a precedence DAG of short
subtask chains, tasks at places the robots travel between, and single-server POIs (capacity-1
resources: one robot at a time at an inspection point). Every task has at least one eligible
robot. The same (robots, tasks, seed) always gives the same mission.
"""

from __future__ import annotations

import json
import random
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from fleet.errors import InputError
from fleet.model.fjsp import read_fjsp
from fleet.model.mission import FrozenDict, Mission, Objective, Robot, Task

#: Robot kinds and what they can do; a mission mixes them.
KINDS: dict[str, frozenset[str]] = {
    "spot": frozenset({"navigate", "inspect_rgb", "inspect_ir"}),
    "manipulator": frozenset({"navigate", "manipulate"}),
    "drone": frozenset({"fly", "inspect_rgb"}),
    "rover": frozenset({"navigate", "inspect_rgb", "manipulate"}),
}
AREA_M = 40.0  # side of the square site, metres


def generate(
    n_robots: int, n_tasks: int, seed: int = 0, *, travel: bool = True, teams: float = 0.0, name: str | None = None
) -> Mission:
    """One mission with n_robots (1-50) and n_tasks (1-2000), deterministic per seed. `teams` is the
    share of tasks that need two robots together (drawn from their own random stream, so the rest
    of the mission is the same for every `teams`)."""
    if not 1 <= n_robots <= 50 or not 1 <= n_tasks <= 2000:
        raise InputError(f"robots must be in 1..50 and tasks in 1..2000, got {n_robots} x {n_tasks}", field="size")
    if not 0.0 <= teams <= 1.0:
        raise InputError(f"the share of team tasks must be in [0, 1], got {teams!r}", field="teams")
    rng = random.Random(f"fleet-missions/{n_robots}x{n_tasks}/{seed}")
    team_rng = random.Random(f"fleet-missions/{n_robots}x{n_tasks}/{seed}/teams")
    kinds = sorted(KINDS)
    n_loc = max(3, n_tasks // 3)
    locations = {f"p{i}": (round(rng.uniform(0, AREA_M), 1), round(rng.uniform(0, AREA_M), 1)) for i in range(n_loc)}
    locations["depot"] = (0.0, 0.0)
    robots = []
    for i in range(n_robots):
        kind = kinds[i % len(kinds)] if i < len(kinds) else rng.choice(kinds)
        robots.append(
            Robot(f"r{i}", KINDS[kind], speed=round(rng.uniform(0.8, 1.6), 2), start="depot", profile=kind)
        )
    # POIs: a tenth of the places are single-server inspection points.
    pois = {f"p{i}": f"poi{i}" for i in range(0, n_loc, 10)}
    tasks = []
    fitness: dict[str, dict[str, float]] = {r.id: {} for r in robots}
    for j in range(n_tasks):
        owner = rng.choice(robots)  # whose capabilities the task draws on: guarantees an eligible robot
        skill = rng.choice(sorted(owner.capabilities))
        requires = frozenset({skill})
        capable = [r for r in robots if requires <= r.capabilities]
        base = rng.randint(5, 40)
        durations = {r.id: round(base * rng.uniform(0.8, 1.5), 1) for r in capable}
        after: list[str] = []
        if j > 0 and rng.random() < 0.6:
            lo = max(0, j - 8)
            after = sorted({f"t{rng.randrange(lo, j)}" for _ in range(rng.choice((1, 1, 2)))})
        loc = f"p{rng.randrange(n_loc)}"
        uses = (pois[loc],) if loc in pois else ()
        team = 2 if teams and team_rng.random() < teams and len(capable) >= 2 else 1
        tasks.append(
            Task(
                f"t{j}",
                description=f"{skill} at {loc}" + (" (two robots)" if team > 1 else ""),
                durations=FrozenDict(durations),
                requires=requires,
                location=loc if travel else None,
                after=tuple(after),
                uses=uses,
                team_size=team,
            )
        )
        for r in capable:
            fitness[r.id][f"t{j}"] = round(rng.random(), 2)
    used = {u for t in tasks for u in t.uses}
    return Mission(
        name=name or f"gen-{n_robots}x{n_tasks}-s{seed}",
        robots=tuple(robots),
        tasks=tuple(tasks),
        locations=FrozenDict(locations),
        resources=FrozenDict({res: 1 for res in sorted(used)}),
        fitness=FrozenDict({r: FrozenDict(row) for r, row in fitness.items()}),
        objective=Objective(),
    )


#: Generated suites: (robots, tasks) sizes, one mission per size and seed.
SUITES: dict[str, tuple[tuple[int, int], ...]] = {
    "tiny": ((2, 8), (3, 8)),
    "small": ((2, 8), (3, 10), (3, 15), (4, 20), (5, 30)),
    "medium": ((5, 50), (10, 100), (10, 200)),
    "large": ((20, 500),),
}
FILE_SUITES = ("fjsp",)


@dataclass(frozen=True)
class Instance:
    name: str
    mission: Mission
    best_known: float | None = None  # for standard instances with a published optimum


#: Published optimal makespans of the Kacem instances.
KACEM_OPT = {"Kacem1": 11.0, "Kacem2": 11.0, "Kacem3": 7.0, "Kacem4": 11.0}


def _best_known(path: Path) -> float | None:
    """The best known makespan of an FJSP file: its folder's best_known.json, or Kacem's optimum."""
    table = path.parent / "best_known.json"
    if table.is_file():
        got = json.loads(table.read_text()).get(path.stem)
        if isinstance(got, int | float):
            return float(got)
    return KACEM_OPT.get(path.stem)


def repo_root() -> Path:
    return Path(__file__).resolve().parents[3]


def fjsp_dirs() -> list[Path]:
    """Where FJSP files are looked for: benchmarks/data/fjsp/ (Brandimarte, Barnes, Kacem 1-4) in a checkout."""
    data = repo_root() / "benchmarks" / "data" / "fjsp"
    return [data] if data.is_dir() else []


def suite_names() -> list[str]:
    return [*SUITES, *FILE_SUITES]


def instances(suite: str, seeds: int = 1) -> Iterator[Instance]:
    if suite in SUITES:
        for n_robots, n_tasks in SUITES[suite]:
            for seed in range(seeds):
                m = generate(n_robots, n_tasks, seed)
                yield Instance(m.name, m)
        return
    if suite == "fjsp":
        seen = set()
        for d in fjsp_dirs():
            for path in sorted(d.rglob("*.fjs")):
                if path.stem in seen:
                    continue
                seen.add(path.stem)
                yield Instance(path.stem, read_fjsp(path), _best_known(path))
        return
    raise InputError(f"unknown suite {suite!r}; choose one of {', '.join(suite_names())}", field="suite")


_INSPECTORS = (frozenset({"navigate", "visual_qa"}), frozenset({"navigate", "thermal_qa"}),
               frozenset({"navigate", "visual_qa", "thermal_qa"}))


def inspection(n_tasks: int, n_robots: int, seed: int = 0, site_m: float = 100.0) -> Mission:
    """A large inspection mission for the execution benchmarks and tests.

    Robots of three kinds (visual, thermal, both) on a square site; tasks are inspections at random
    points, a third of them in short precedence chains, and one report per ten inspections. Every
    task has at least one eligible robot by construction.
    """
    rng = random.Random(seed)
    n_points = max(4, n_tasks // 3)
    locations = {"depot": (0.0, 0.0)}
    for i in range(n_points):
        locations[f"p{i}"] = (round(rng.uniform(0, site_m), 1), round(rng.uniform(0, site_m), 1))
    robots = tuple(
        Robot(f"r{i}", _INSPECTORS[i % 3], speed=round(rng.uniform(0.8, 1.6), 2), start="depot") for i in range(n_robots)
    )
    tasks: list[Task] = []
    inspections: list[str] = []
    for j in range(n_tasks):
        if j % 10 == 9 and inspections:
            tasks.append(Task(f"t{j}", "report", duration=float(rng.randint(5, 15)),
                              after=tuple(rng.sample(inspections[-9:], k=min(3, len(inspections[-9:]))))))
            continue
        cap = rng.choice(("visual_qa", "thermal_qa"))
        after = (inspections[-1],) if inspections and rng.random() < 0.3 else ()
        tasks.append(Task(f"t{j}", f"{cap} at a point", duration=float(rng.randint(20, 90)),
                          requires=frozenset({cap}), location=f"p{rng.randrange(n_points)}", after=after))
        inspections.append(f"t{j}")
    return Mission(f"gen-{n_tasks}x{n_robots}-s{seed}", robots, tuple(tasks), locations=FrozenDict(locations))
