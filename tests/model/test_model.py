"""Mission model: file round trips, the JSON Schema, immutability, replace(), and the lookup helpers."""

from __future__ import annotations

import json
import math
import pickle
import re
from pathlib import Path
from typing import Any

import pytest
import yaml

from fleet.cli import main
from fleet.errors import InputError
from fleet.model import (
    Assignment,
    FrozenDict,
    Mission,
    Progress,
    Result,
    Robot,
    Schedule,
    Status,
    Task,
    dump_mission,
    evaluate,
    load_mission,
    load_result,
    mission_from_dict,
    mission_json_schema,
    mission_to_dict,
    save_mission,
)
from fleet.schedulers import solve
from tests.conftest import EXAMPLES

EXAMPLE_FILES = sorted(p.name for p in EXAMPLES.glob("*.yaml"))


def test_the_three_examples_exist() -> None:
    assert EXAMPLE_FILES == ["cross_modal_pois.yaml", "leapfrog.yaml", "tidy_house.yaml"]


# ---- round trips -------------------------------------------------------------------------------


@pytest.mark.parametrize("name", EXAMPLE_FILES)
@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_load_save_load_is_identity(name: str, suffix: str, tmp_path: Path) -> None:
    first = load_mission(EXAMPLES / name)
    path = tmp_path / f"copy{suffix}"
    save_mission(first, path)
    second = load_mission(path)
    assert second == first
    assert mission_to_dict(second) == mission_to_dict(first)
    # The saved text is the format's own: JSON parses as JSON, YAML carries the format tag.
    text = path.read_text()
    data = json.loads(text) if suffix == ".json" else yaml.safe_load(text)
    assert data["format"] == "fleet-mission/1"
    save_mission(second, tmp_path / f"again{suffix}")
    assert (tmp_path / f"again{suffix}").read_text() == text  # saving is deterministic


def test_round_trip_keeps_every_feature(tmp_path: Path) -> None:
    m = load_mission(EXAMPLES / "tidy_house.yaml")
    back = mission_from_dict(json.loads(dump_mission(m, "json")))
    assert back.task("move_armchair").team_size == 2
    assert back.task("check_bedroom_window").window == (0.0, 300.0)
    assert back.task("wash_plate_1").uses == ("sink",)
    assert back.task("stow_plates").after == ("wash_plate_1", "wash_plate_2", "open_cabinet")
    assert back.robot("drone").speed == 2.5 and back.robot("drone").start == "hallway"
    assert back.resources == {"sink": 1}
    pois = load_mission(EXAMPLES / "cross_modal_pois.yaml")
    assert mission_from_dict(json.loads(dump_mission(pois, "json"))).descriptions == {
        "poi_1": "a heat pad under a traffic cone", "poi_2": "a bucket of ice"}
    travel = Mission("t", (Robot("r", start="a"),), (Task("x", durations=FrozenDict({"r": 2.0}), location="b"),),
                     travel=FrozenDict({"a": FrozenDict({"b": 4.5})}))
    path = tmp_path / "travel.yaml"
    save_mission(travel, path)
    assert load_mission(path) == travel
    assert load_mission(path).travel_time("r", "b", "a") == 4.5


def test_result_json_round_trip(tmp_path: Path) -> None:
    m = load_mission(EXAMPLES / "cross_modal_pois.yaml")
    result = solve(m, solver="greedy")
    rich = Result(
        solver=result.solver, status=result.status, schedule=result.schedule, objective=result.objective,
        makespan=result.makespan, lower_bound=50.0, gap=0.25, runtime_s=0.5, fallback_from="milp",
        message="milp found nothing", history=(Progress(0.1, 140.0, 130.0, 50.0, "greedy"),),
        extra={"nodes": 12},
    )
    path = tmp_path / "schedule.json"
    rich.save(path)
    back = load_result(path)
    assert back.to_dict() == rich.to_dict()
    assert back.status is Status.FEASIBLE
    for got, want in zip(back.schedule.assignments, rich.schedule.assignments, strict=True):
        assert (got.task, got.robot, got.travel_from) == (want.task, want.robot, want.travel_from)
        assert (got.start, got.end, got.travel_s) == pytest.approx((want.start, want.end, want.travel_s), abs=1e-6)
    again = tmp_path / "again.json"
    back.save(again)
    assert load_result(again) == back and again.read_text() == path.read_text()  # stable after one trip
    assert back.history == rich.history and dict(back.extra) == {"nodes": 12}
    assert (back.fallback_from, back.message, back.lower_bound, back.gap) == ("milp", "milp found nothing", 50.0, 0.25)
    data = json.loads(path.read_text())
    assert data["format"] == "fleet-schedule/1" and data["mission"] == "cross-modal-pois"
    assert set(data["assignments"][0]) == {"task", "robot", "start", "end", "travel_from", "travel_s"}
    assert evaluate(m, back.schedule) == pytest.approx(rich.objective)


def test_schedule_views() -> None:
    s = Schedule.of("m", [Assignment("b", "r1", 5, 6), Assignment("a", "r1", 0, 2), Assignment("t", "r2", 1, 3),
                          Assignment("t", "r3", 1, 3)])
    assert [a.task for a in s.assignments] == ["a", "t", "t", "b"]
    assert s.makespan == 6
    assert [a.task for a in s.by_robot()["r1"]] == ["a", "b"]
    assert [a.robot for a in s.by_task()["t"]] == ["r2", "r3"]
    assert s.robot_of() == {"a": "r1", "t": "r2", "b": "r1"}
    assert Schedule("m").makespan == 0.0


# ---- JSON Schema ----------------------------------------------------------------------------------


def check(schema: dict[str, Any], value: Any, root: dict[str, Any], path: str = "$") -> list[str]:
    """A small JSON Schema validator for the keywords pydantic emits (type, properties, required,
    additionalProperties, items, prefixItems, min/maxItems, anyOf, const, enum, minLength, ranges, $ref)."""
    if "$ref" in schema:
        name = schema["$ref"].removeprefix("#/$defs/")
        return check(root["$defs"][name], value, root, path)
    if "anyOf" in schema:
        options = [check(s, value, root, path) for s in schema["anyOf"]]
        return [] if any(not o for o in options) else [f"{path}: matches no alternative"]
    errors: list[str] = []
    kind = schema.get("type")
    types = {"object": dict, "array": list, "string": str, "null": type(None), "boolean": bool}
    if kind == "number":
        if not isinstance(value, int | float) or isinstance(value, bool):
            return [f"{path}: not a number"]
    elif kind == "integer":
        if not isinstance(value, int) or isinstance(value, bool):
            return [f"{path}: not an integer"]
    elif kind is not None and not isinstance(value, types[kind]):
        return [f"{path}: not a {kind}"]
    if "const" in schema and value != schema["const"]:
        errors.append(f"{path}: not {schema['const']!r}")
    if "enum" in schema and value not in schema["enum"]:
        errors.append(f"{path}: not one of {schema['enum']}")
    if isinstance(value, str) and len(value) < schema.get("minLength", 0):
        errors.append(f"{path}: too short")
    if isinstance(value, int | float) and not isinstance(value, bool):
        if "minimum" in schema and value < schema["minimum"]:
            errors.append(f"{path}: below minimum")
        if "maximum" in schema and value > schema["maximum"]:
            errors.append(f"{path}: above maximum")
        if "exclusiveMinimum" in schema and value <= schema["exclusiveMinimum"]:
            errors.append(f"{path}: not above exclusiveMinimum")
    if isinstance(value, dict):
        props = schema.get("properties", {})
        errors += [f"{path}: missing {k}" for k in schema.get("required", []) if k not in value]
        for k, v in value.items():
            if k in props:
                errors += check(props[k], v, root, f"{path}.{k}")
            elif schema.get("additionalProperties") is False:
                errors.append(f"{path}: unknown property {k}")
            elif isinstance(schema.get("additionalProperties"), dict):
                errors += check(schema["additionalProperties"], v, root, f"{path}.{k}")
    if isinstance(value, list):
        if len(value) < schema.get("minItems", 0) or len(value) > schema.get("maxItems", math.inf):
            errors.append(f"{path}: wrong length")
        prefix = schema.get("prefixItems", [])
        for i, v in enumerate(value):
            sub = prefix[i] if i < len(prefix) else schema.get("items")
            if sub is not None:
                errors += check(sub, v, root, f"{path}[{i}]")
    return errors


def _schema_from_cli(capsys: pytest.CaptureFixture[str]) -> dict[str, Any]:
    assert main(["schema", "mission"]) == 0
    schema: dict[str, Any] = json.loads(capsys.readouterr().out)
    return schema


def test_schema_properties_match_the_file_format(capsys: pytest.CaptureFixture[str]) -> None:
    schema = _schema_from_cli(capsys)
    assert schema == mission_json_schema()
    assert schema["title"] == "fleet-mission/1"
    assert set(schema["properties"]) == {
        "format", "name", "robots", "locations", "travel", "resources", "descriptions", "tasks", "fitness", "objective"
    }
    assert schema["required"] == ["robots"]
    defs = schema["$defs"]
    assert set(defs["RobotSpec"]["properties"]) == {"id", "capabilities", "speed", "start", "profile", "vda5050"}
    assert set(defs["TaskSpec"]["properties"]) == {
        "id", "description", "duration", "durations", "requires", "location", "after", "window", "uses", "team_size"
    }
    assert set(defs["ObjectiveSpec"]["properties"]) == {"alpha", "beta", "lambda", "gamma", "tau"}
    for name in ("RobotSpec", "TaskSpec", "ObjectiveSpec"):
        assert defs[name]["additionalProperties"] is False and schema["additionalProperties"] is False
    assert defs["TaskSpec"]["properties"]["team_size"] == {
        "default": 1, "description": "robots needed at once, same start", "minimum": 1, "title": "Team Size",
        "type": "integer",
    }


@pytest.mark.parametrize("name", EXAMPLE_FILES)
def test_every_example_validates_against_the_schema(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    schema = _schema_from_cli(capsys)
    raw = yaml.safe_load((EXAMPLES / name).read_text())
    assert check(schema, raw, schema) == []
    assert check(schema, mission_to_dict(load_mission(EXAMPLES / name)), schema) == []


@pytest.mark.parametrize(
    ("change", "error"),
    [
        (lambda d: d["tasks"][0].update(colour="red"), "unknown property colour"),
        (lambda d: d["tasks"][0].update(duration=0), "duration: matches no alternative"),
        (lambda d: d["tasks"][0].update(window=[1, 2, 3]), "window: matches no alternative"),
        (lambda d: d.update(fitness={"spot_ir": {"thermal_poi_1": 2}}), "fitness: matches no alternative"),
        (lambda d: d["robots"][0].pop("id"), "missing id"),
        (lambda d: d.update(format="fleet-mission/2"), "format: not 'fleet-mission/1'"),
    ],
)
def test_the_schema_rejects_what_the_loader_rejects(change: Any, error: str, capsys: pytest.CaptureFixture[str]) -> None:
    schema = _schema_from_cli(capsys)
    raw = yaml.safe_load((EXAMPLES / "cross_modal_pois.yaml").read_text())
    change(raw)
    assert any(error in e for e in check(schema, raw, schema)), check(schema, raw, schema)
    with pytest.raises(InputError):
        mission_from_dict(raw)


def test_schedule_schema_command(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["schema", "schedule"]) == 0
    schema = json.loads(capsys.readouterr().out)
    assert {"format", "mission", "solver", "status", "assignments", "makespan", "lower_bound", "gap"} <= set(
        schema["properties"]
    )
    assert main(["schema", "nonsense"]) == 2
    assert "unknown schema 'nonsense'" in capsys.readouterr().err


# ---- immutability and replace ---------------------------------------------------------------------


@pytest.fixture
def pois() -> Mission:
    return load_mission(EXAMPLES / "cross_modal_pois.yaml")


def test_mission_and_its_parts_cannot_be_changed(pois: Mission) -> None:
    with pytest.raises(AttributeError):
        pois.name = "other"  # type: ignore[misc]
    with pytest.raises(AttributeError):
        pois.tasks[0].duration = 1.0  # type: ignore[misc]
    with pytest.raises(AttributeError):
        pois.robots[0].speed = 9.0  # type: ignore[misc]
    with pytest.raises(TypeError):
        pois.resources["poi_1"] = 5  # type: ignore[index]
    with pytest.raises(TypeError):
        pois.locations["home"] = (1.0, 1.0)  # type: ignore[index]
    assert pois.fitness is not None
    with pytest.raises(TypeError):
        pois.fitness["spot_ir"]["thermal_poi_1"] = 0.0  # type: ignore[index]
    with pytest.raises(TypeError):
        pois.task_index["x"] = pois.tasks[0]  # type: ignore[index]
    with pytest.raises(TypeError):
        pois.successors["thermal_poi_1"] = ()  # type: ignore[index]
    with pytest.raises(AttributeError):
        pois.tasks.append(pois.tasks[0])  # type: ignore[attr-defined]
    with pytest.raises(AttributeError):
        pois.robots[0].capabilities.add("fly")  # type: ignore[attr-defined]


def test_containers_given_in_code_are_frozen_too() -> None:
    durations = {"r": 3.0}
    t = Task("t", durations=durations, requires=["a"], after=[], uses=[])  # type: ignore[arg-type]
    m = Mission("m", [Robot("r", capabilities=["a"])], [t], resources={"x": 1})  # type: ignore[arg-type]
    durations["r"] = 99.0  # the caller's dict is not the mission's
    assert m.duration("t", "r") == 3.0
    assert isinstance(m.tasks, tuple) and isinstance(m.resources, FrozenDict)
    assert m.robot("r").capabilities == frozenset({"a"}) and m.task("t").requires == frozenset({"a"})
    assert hash(m) == hash(pickle.loads(pickle.dumps(m)))


def test_replace_builds_a_new_validated_mission(pois: Mission) -> None:
    shorter = pois.replace(name="short", tasks=pois.tasks[:4], fitness=None)
    assert shorter.task_ids == ("thermal_poi_1", "visual_poi_1", "thermal_poi_2", "visual_poi_2")
    assert pois.name == "cross-modal-pois" and len(pois.tasks) == 6  # the original is untouched
    a, b = Task("a", duration=1, after=("b",)), Task("b", duration=1, after=("a",))
    with pytest.raises(InputError, match=re.escape("precedence cycle: a -> b -> a")):
        pois.replace(tasks=(a, b), fitness=None)
    with pytest.raises(InputError, match=re.escape("fitness.spot_ir: unknown task 'report_poi_1'")):
        pois.replace(tasks=pois.tasks[:4])  # fitness still names the dropped reports
    # with_tasks drops the fitness of tasks that are gone (the replanning case) and keeps the rest.
    kept = pois.with_tasks(pois.tasks[:4])
    assert kept.fitness is not None and set(kept.fitness["spot_ir"]) == set(kept.task_ids)
    assert kept.fitness_score("spot_ir", "thermal_poi_1") == 1.0
    with pytest.raises(InputError, match=re.escape("tasks[x].requires: no robot has capability 'fly'")):
        pois.with_tasks([Task("x", duration=1, requires=frozenset({"fly"}))])


def test_replace_keeps_the_source_for_messages(tmp_path: Path) -> None:
    path = tmp_path / "m.yaml"
    save_mission(load_mission(EXAMPLES / "leapfrog.yaml"), path)
    m = load_mission(path)
    with pytest.raises(InputError, match=re.escape(f"{path}: robots[spot_a].speed")):
        m.replace(robots=(Robot("spot_a", speed=-1.0, start="a_0"), m.robots[1]))


# ---- helpers ---------------------------------------------------------------------------------------


def test_eligibility_durations_travel_and_cost(pois: Mission) -> None:
    assert pois.eligible_robots("thermal_poi_1") == ("spot_ir",)
    assert pois.eligible_robots("report_poi_1") == ("spot_ir", "spot_rgb")
    assert pois.is_eligible("spot_rgb", "visual_poi_2") and not pois.is_eligible("spot_ir", "visual_poi_2")
    assert pois.duration("thermal_poi_1", "spot_ir") == 40.0
    assert pois.travel_time("spot_ir", "home", "poi_1") == pytest.approx(math.hypot(12, 4) / 1.2)
    assert pois.travel_time("spot_rgb", "poi_1", "poi_2") == pytest.approx(math.hypot(8, 10))
    assert pois.travel_time("spot_rgb", None, "poi_2") == 0.0
    assert pois.fitness_score("spot_ir", "visual_poi_1") == 0.0  # not eligible
    assert pois.fitness_score("spot_ir", "report_poi_1") == 0.5
    assert pois.cost("spot_rgb", "report_poi_1") == pytest.approx(1 / (1 + 1.0))
    assert pois.topological_order[-2:] == ("report_poi_1", "report_poi_2")
    assert pois.successors["visual_poi_2"] == ("report_poi_2",)


def test_per_robot_durations_restrict_and_teams_take_the_slowest() -> None:
    m = Mission("m", (Robot("a"), Robot("b"), Robot("c")),
                (Task("t", durations=FrozenDict({"a": 2.0, "b": 5.0})), Task("u", duration=3.0,
                                                                             durations=FrozenDict({"c": 1.0}))))
    assert m.eligible_robots("t") == ("a", "b")
    assert m.team_duration("t", ["a", "b"]) == 5.0
    assert (m.duration("u", "a"), m.duration("u", "c")) == (3.0, 1.0)
    assert m.fitness_score("a", "t") == 1.0  # uniform when no fitness is given
    with pytest.raises(KeyError):
        m.duration("t", "c")


def test_resource_capacity_defaults_to_one() -> None:
    m = mission_from_dict(yaml.safe_load("robots: [{id: r}]\nresources: {dock: null, bay: 2}\n"
                                         "tasks: [{id: t, duration: 1, uses: [dock]}]\n"))
    assert m.resources == {"dock": 1, "bay": 2}
    assert mission_to_dict(m)["resources"] == {"dock": 1, "bay": 2}


def test_defaults_of_an_almost_empty_mission() -> None:
    m = mission_from_dict({"robots": [{"id": "r"}], "tasks": [{"id": "t", "duration": 2}]})
    assert (m.name, m.robot("r").speed, m.robot("r").start, m.robot("r").capabilities) == ("mission", 1.0, None, frozenset())
    assert (m.task("t").team_size, m.task("t").after, m.task("t").window, m.fitness) == (1, (), None, None)
    o = m.objective
    assert (o.alpha, o.beta, o.lambda_, o.gamma, o.tau) == (1.0, 0.01, 0.1, 1.0, 0.0)


def test_result_extra_cannot_override_format_fields() -> None:
    r = Result("greedy", Status.FEASIBLE, Schedule("m"), extra={"status": "optimal", "nodes": 3})
    d = r.to_dict()
    assert (d["status"], d["nodes"]) == ("feasible", 3)
