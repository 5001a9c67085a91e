"""Teams, worlds and readers shared by the parser tests: the shipped example teams, a small
handwritten house spelled as the generated benchmark spells rooms, and PARTNR-style episodes
built from samplers."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from fleet.bench.episodes import Episode
from fleet.bench.methods import front_end, run_method, team_of
from fleet.bench.partnr_scenes import episode_from_annotation
from fleet.execution.household import TYPE_SKILLS, HouseholdState, apply
from fleet.language import Parsed, build_mission
from fleet.model import Mission, load_team, mission_from_dict
from fleet.model.scene import Scene, load_scene

ROOT = Path(__file__).parents[2]
TEAMS = ROOT / "examples" / "teams"
HOUSE = ROOT / "examples" / "worlds" / "house.yaml"
DATA = Path(__file__).parents[1] / "data" / "language"
PARTNR = ROOT / "benchmarks" / "data" / "partnr" / "instructions"
CROSS = "Visually and thermally characterize both points of interest; only one robot at a point of interest at a time."
LEAP = "Advance 12 m in 3 m segments, alternating between the two robots."

MOVE = ("pick", "place")
MOVE_OPEN = ("close", "open", "pick", "place")


def graph(p: Parsed) -> dict[str, tuple[Any, ...]]:
    """id -> (capabilities, location, dependencies, resources)."""
    return {t["id"]: (tuple(t["capabilities"]), t["location"], tuple(t["dependencies"]), tuple(t["resources"])) for t in p.task_graph}


def four_task_resources(text: str, team: Mission) -> dict[str, int]:
    """The capacity resources of an instruction read in full as the four cross-modal tasks."""
    p = build_mission(text, team)
    assert len(p.mission.tasks) == 4
    assert p.unparsed == ()
    return dict(p.mission.resources)


def without_tasks(name: str) -> Mission:
    d = yaml.safe_load((ROOT / "examples" / name).read_text())
    for key in ("tasks", "fitness"):
        d.pop(key, None)
    return mission_from_dict(d)


def team_named(name: str) -> tuple[Mission, Scene | None]:
    return {
        "cross": lambda: (load_team(TEAMS / "cross_modal.yaml"), None),
        "cross_pois": lambda: (without_tasks("cross_modal_pois.yaml"), None),
        "leap": lambda: (load_team(TEAMS / "leapfrog.yaml"), None),
        "leap_file": lambda: (without_tasks("leapfrog.yaml"), None),
        "tidy": lambda: (without_tasks("tidy_house.yaml"), None),
        "house": lambda: (load_team(TEAMS / "house_mixed.yaml"), load_scene(HOUSE)),
    }[name]()


# -- the generated benchmark's spelling ("entryway", "laundryroom") in a small handwritten house --
TEAM = load_team(DATA / "generated_team.yaml")
WORLD = load_scene(DATA / "generated_house.yaml")


def read(text: str) -> Parsed:
    return build_mission(text, TEAM, WORLD)


def tasks(p: Parsed) -> list[tuple[str, tuple[str, ...], tuple[str, ...]]]:
    """(description, dependencies, capabilities) per task, in order."""
    return [(t["description"], tuple(t["dependencies"]), tuple(t["capabilities"])) for t in p.task_graph]


def replay_ok(p: Parsed) -> HouseholdState:
    """Run every task's skill calls in dependency order as the human; each call must succeed."""
    st = HouseholdState.initial(WORLD, {"human": "kitchen_0"})
    for tid in p.mission.topological_order:
        for call in p.actions[tid]:
            out = apply(st, "human", call["skill"], call["args"], TYPE_SKILLS["human"])
            assert out.ok, (tid, call, out.reason)
    return st


# -- PARTNR-style episodes from samplers, evaluated as the benchmark does ---------------------------
def sampler(n: int, classes: list[str], furniture: list[str], rooms: list[str]) -> dict[str, Any]:
    return {"number": n, "object_classes": classes, "furniture_names": furniture, "allowed_regions": rooms}


def episode(text: str, samplers: list[dict[str, Any]], props: list[str], groups: Any = None,
            furniture: dict[str, str] | None = None, rooms: list[str] | None = None,
            category: str | None = None) -> Episode:
    entry = {"episode_id": "t", "instruction": text, "initial_state": samplers}
    ann: dict[str, Any] = {"id": "t", "file": "t.json", "episode": "t", "props": props,
                           "furniture": furniture or {}, "rooms": rooms or []}
    if groups is not None:
        ann["groups"] = groups
    # the category must follow from the evaluation, as in the dev set's build
    return episode_from_annotation({**ann, "category": category or "constraint_free"}, {"t.json": [entry]})


def episode_graph(ep: Episode) -> dict[str, tuple[str | None, tuple[str, ...]]]:
    """task id -> (location, sorted dependencies), nothing unparsed."""
    p = build_mission(ep.instruction, team_of(ep), ep.scene)
    assert p.unparsed == ()
    return {t["id"]: (t["location"], tuple(sorted(t["dependencies"]))) for t in p.task_graph}


def place_args(ep: Episode, task: str) -> dict[str, Any]:
    p = build_mission(ep.instruction, team_of(ep), ep.scene)
    return next(c["args"] for c in p.actions[task] if c["skill"] == "place")


def solved(ep: Episode) -> bool:
    return run_method("fleet", ep, fe=front_end(ep)).success
