"""The verified skill set: schemas, preconditions, effects on the household, durations, agents."""

from __future__ import annotations

import pytest

from fleet.execution import run_mission
from fleet.execution.agent import DeterministicAgent
from fleet.execution.runner import load_run
from fleet.execution.skills import SKILLS, SkillCall, check, nominal_duration, validate_call
from fleet.execution.world import World
from fleet.model import load_mission
from fleet.model.scene import load_scene
from tests.conftest import DATA, EXAMPLES

D = DATA / "execution"
ISSUE_SKILLS = {"navigate", "pick", "place", "open", "close", "clean", "fill", "power_on", "power_off",
                "inspect_visual", "inspect_thermal", "wait"}


def test_the_issue_skill_set_with_strict_schemas() -> None:
    assert set(SKILLS) >= ISSUE_SKILLS
    for s in SKILLS.values():
        assert s.schema["type"] == "object" and s.schema["additionalProperties"] is False
        assert set(s.schema["required"]) <= set(s.schema["properties"])
    assert SKILLS["place"].schema["properties"]["relation"]["enum"] == ["on", "within"]


@pytest.mark.parametrize(
    ("call", "why"),
    [
        ({"skill": "fly", "args": {}}, "unknown skill 'fly'"),
        ({"skill": "pick", "args": {}}, "missing argument 'object'"),
        ({"skill": "pick", "args": {"object": "cup", "force": 3}}, "unknown argument 'force'"),
        ({"skill": "place", "args": {"object": "cup", "relation": "under", "target": "t"}}, "must be one of"),
        ({"skill": "wait", "args": {"seconds": -1}}, "must be >= 0"),
        ({"skill": "navigate", "args": {"target": 3}}, "must be string"),
        ({"skill": "pick", "args": {"object": "cup"}}, ""),
    ],
)
def test_argument_validation(call, why: str) -> None:
    got = validate_call(call)
    assert (got == "") if not why else (why in got)


def test_preconditions_capability_and_place() -> None:
    m = load_mission(EXAMPLES / "cross_modal_pois.yaml")
    w = World.initial(m)
    rgb, ir = m.robot("spot_rgb"), m.robot("spot_ir")
    out = check(SkillCall("inspect_thermal", {"target": "poi_1"}), rgb, w)
    assert not out and "spot_rgb lacks a capability for inspect_thermal" in out.reason
    out = check(SkillCall("inspect_thermal", {"target": "poi_1"}), ir, w)
    assert not out and out.reason == "inspect_thermal: spot_ir is not at 'poi_1'"
    w.robots["spot_ir"].location = "poi_1"
    assert check(SkillCall("inspect_thermal", {"target": "poi_1"}), ir, w)
    assert not check(SkillCall("navigate", {"target": "moon"}), ir, w)


def test_durations_travel_fixed_and_explicit() -> None:
    m = load_mission(EXAMPLES / "cross_modal_pois.yaml")
    w = World.initial(m)
    ir = m.robot("spot_ir")
    assert nominal_duration(SkillCall("navigate", {"target": "poi_1"}), ir, w) == pytest.approx((12**2 + 4**2) ** 0.5 / 1.2)
    assert nominal_duration(SkillCall("inspect_thermal", {"target": "poi_1"}), ir, w) == SKILLS["inspect_thermal"].time_s
    assert nominal_duration(SkillCall("inspect_thermal", {"target": "poi_1", "seconds": 7}), ir, w) == 7.0
    assert nominal_duration(SkillCall("pick", {"object": "x"}), ir, w, times={"pick": 2.5}) == 2.5


def test_household_preconditions() -> None:
    m = load_mission(D / "kitchen.yaml")
    scene = load_scene(D / "kitchen_scene.yaml")
    w = World.initial(m, scene)
    arm = m.robot("arm")
    out = check(SkillCall("pick", {"object": "kettle_0"}), arm, w)
    assert not out and "is not at 'table_1'" in out.reason
    w.household.agent_at["arm"] = "table_1"
    assert check(SkillCall("pick", {"object": "kettle_0"}), arm, w)
    assert w.household.holding["arm"] is None  # a check changes nothing
    w.household.holding["arm"] = "cup_0"
    assert "already holds" in check(SkillCall("pick", {"object": "kettle_0"}), arm, w).reason
    assert nominal_duration(SkillCall("navigate", {"target": "counter_0"}), arm, w) == pytest.approx(6.0 + 1.5)


def test_deterministic_agent_derives_calls_from_the_task() -> None:
    m = load_mission(EXAMPLES / "cross_modal_pois.yaml")
    w = World.initial(m)
    agent = DeterministicAgent()
    plan = agent.plan(m.task("thermal_poi_1"), m.robot("spot_ir"), w, 40.0)
    assert [c.to_dict() for c in plan.calls] == [
        {"skill": "navigate", "args": {"target": "poi_1"}},
        {"skill": "inspect_thermal", "args": {"target": "poi_1", "seconds": 40.0}},
    ]
    assert [c.to_dict() for c in agent.plan(m.task("report_poi_1"), m.robot("spot_rgb"), w, 5.0).calls] == [
        {"skill": "work", "args": {"seconds": 5.0}}]
    given = [{"skill": "navigate", "args": {"target": "poi_1"}}, {"skill": "wait", "args": {"seconds": 1}},
             {"skill": "inspect_visual", "args": {"target": "poi_1"}}]
    calls = agent.plan(m.task("visual_poi_1"), m.robot("spot_rgb"), w, 30.0, given).calls
    assert [c.skill for c in calls] == ["navigate", "wait", "inspect_visual"]
    assert sum(c.args["seconds"] for c in calls[1:]) == pytest.approx(30.0)  # skill times split the task's duration


def test_front_end_actions_change_the_household(tmp_path) -> None:
    import json

    actions = json.loads((D / "plan_dir" / "actions.json").read_text())
    s = run_mission(load_mission(D / "kitchen.yaml"), actions=actions, world=load_scene(D / "kitchen_scene.yaml"),
                    db=tmp_path / "r.db", solver="greedy")
    assert s.success
    _, events, world = load_run(tmp_path / "r.db", s.run_id)
    assert events[1]["kind"] == "plan" and events[1]["data"]["verified"]  # fleet.verify on the greedy plan
    hh = world.household
    assert (hh.placement["kettle_0"].relation, hh.placement["kettle_0"].target) == ("on", "counter_0")
    assert hh.object_states["kettle_0"]["is_filled"] is True
    assert (hh.placement["cup_0"].relation, hh.placement["cup_0"].target) == ("within", "cabinet_2")
    assert hh.is_open["cabinet_2"] is True and hh.holding["arm"] is None


def test_failed_precondition_fails_the_task_with_the_reason(tmp_path) -> None:
    import json

    actions = json.loads((D / "plan_dir" / "actions.json").read_text())
    actions["stow_cup"] = [c for c in actions["stow_cup"] if c["skill"] != "open"]  # the cabinet stays closed
    from fleet.execution import scenario_from_dict

    s = run_mission(load_mission(D / "kitchen.yaml"), actions=actions, world=load_scene(D / "kitchen_scene.yaml"),
                    db=tmp_path / "r.db", solver="greedy", scenario=scenario_from_dict({"max_attempts": 2})).to_dict()
    assert not s["success"]
    assert s["tasks"] == {"done": 2, "failed": 1, "impossible": 0, "duplicates": 0, "total": 3}
    _, events, _ = load_run(tmp_path / "r.db", s["run_id"])
    fails = [e for e in events if e["kind"] == "task_failed"]
    assert [e["data"]["attempt"] for e in fails] == [1, 2] and fails[-1]["data"]["final"]
    assert "place: precondition failed: place: 'cabinet_2' is closed" in fails[0]["data"]["reason"]


def test_configured_skill_times_split_the_task(tmp_path) -> None:
    import json

    from fleet.execution import scenario_from_dict

    actions = json.loads((D / "plan_dir" / "actions.json").read_text())
    scen = scenario_from_dict({"skill_times": {"pick": 1, "place": 3}})
    s = run_mission(load_mission(D / "kitchen.yaml"), actions=actions, world=load_scene(D / "kitchen_scene.yaml"),
                    db=tmp_path / "r.db", solver="greedy", scenario=scen)
    _, events, _ = load_run(tmp_path / "r.db", s.run_id)
    started = [e["data"] for e in events if e["kind"] == "skill_started" and e["task"] == "fetch_kettle"]
    work = [w for w in started if w["skill"] in ("pick", "place")]
    carry = load_scene(D / "kitchen_scene.yaml").distance("table_1", "counter_0")  # robot speed 1 m/s
    assert 0 < carry < 20
    # the task's 20 s hold the carry from the table to the counter; pick and place share the rest 1:3
    assert [(w["skill"], w["args"]["seconds"]) for w in work] == [("pick", pytest.approx((20 - carry) / 4)),
                                                                  ("place", pytest.approx(3 * (20 - carry) / 4))]
