"""Containers are held while they are open (fleet.execution.containers and the coordinator).

Two moves take their objects out of one closed cabinet. The front-end gives both the cabinet as a
capacity-1 resource; the planning view drops it and the coordinator keeps a window per robot from
its `open` to the end of its `close`, so both robots work in the open cabinet together and neither
closes it on the other's pick.
"""

from __future__ import annotations

from typing import Any

from fleet.execution import run_mission, scenario_from_dict
from fleet.execution.containers import container_uses, without_containers
from fleet.execution.household import HouseholdState, apply
from fleet.model import mission_from_dict
from fleet.model.scene import scene_from_dict
from fleet.schedulers import solve
from fleet.verify import verify

SCENE = {
    "rooms": [{"id": "kitchen_0", "xy": [0, 0]}, {"id": "living_room_0", "xy": [6, 0]}],
    "furniture": [
        {"id": "cabinet_0", "class": "cabinet", "room": "kitchen_0", "openable": True, "is_open": False},
        {"id": "table_0", "class": "table", "room": "living_room_0"},
    ],
    "objects": [{"id": "plate_0", "class": "plate", "within": "cabinet_0"},
                {"id": "bowl_0", "class": "bowl", "within": "cabinet_0"}],
}
CAPS = ["navigate", "pick", "place", "open", "close"]


def _out_of_cabinet(obj: str, linger: float = 0.0) -> list[dict[str, Any]]:
    inside = [{"skill": "wait", "args": {"seconds": linger}}] if linger else []
    return [{"skill": "navigate", "args": {"target": obj}}, {"skill": "open", "args": {"target": "cabinet_0"}}, *inside,
            {"skill": "pick", "args": {"object": obj}}, {"skill": "close", "args": {"target": "cabinet_0"}},
            {"skill": "navigate", "args": {"target": "table_0"}},
            {"skill": "place", "args": {"object": obj, "relation": "on", "target": "table_0"}}]


def _mission() -> Any:
    return mission_from_dict({
        "name": "two-from-one-cabinet",
        "robots": [{"id": "a", "capabilities": CAPS, "start": "kitchen_0"}, {"id": "b", "capabilities": CAPS, "start": "kitchen_0"}],
        "locations": {"kitchen_0": [0, 0], "living_room_0": [6, 0], "cabinet_0": [0, 0], "table_0": [6, 0]},
        "resources": {"cabinet_0": 1},
        "tasks": [
            {"id": "move_plate", "duration": 20, "requires": ["pick", "place", "open", "close"], "location": "table_0",
             "uses": ["cabinet_0"]},
            {"id": "move_bowl", "duration": 20, "requires": ["pick", "place", "open", "close"], "location": "table_0",
             "uses": ["cabinet_0"]},
        ],
    })


def _windows(events: list[dict[str, Any]]) -> dict[str, tuple[float, float, float]]:
    """robot -> (start of its open, start of its close, end of its close) of cabinet_0."""
    out: dict[str, list[float]] = {}
    for e in events:
        if e["kind"] not in ("skill_started", "skill_finished") or e["data"].get("args", {}).get("target") != "cabinet_0":
            continue
        w = out.setdefault(e["robot"], [])
        if (e["data"]["skill"] == "open" and e["kind"] == "skill_started") or e["data"]["skill"] == "close":
            w.append(e["t"])
    return {r: (w[0], w[1], w[2]) for r, w in out.items()}


def _replays(scene: Any, events: list[dict[str, Any]]) -> None:
    state = HouseholdState.initial(scene, {"a": "kitchen_0", "b": "kitchen_0"})
    for e in events:
        if e["kind"] == "skill_finished" and e["data"]["ok"] and e["data"]["skill"] not in ("work", "wait"):
            out = apply(state, e["robot"], e["data"]["skill"], e["data"]["args"])
            assert out.ok, (e["data"], out.reason)


def test_the_planning_view_drops_the_container_and_every_plan_verifies() -> None:
    mission = _mission()
    actions = {"move_plate": _out_of_cabinet("plate_0"), "move_bowl": _out_of_cabinet("bowl_0")}
    assert container_uses(mission.task("move_plate").uses, actions["move_plate"]) == {"cabinet_0"}
    view = without_containers(mission, actions)
    assert all(not t.uses for t in view.tasks)
    for solver in ("greedy", "cpsat", "milp"):
        result = solve(view, solver=solver, time_limit=2.0)
        assert verify(view, result.schedule).ok
        assert len({a.robot for a in result.schedule.assignments}) == 2  # in parallel, not one after the other
    # a task that opens nothing keeps its resources
    assert without_containers(mission, {}) is mission


def test_two_robots_take_things_out_of_one_cabinet_together() -> None:
    scene = scene_from_dict(SCENE)
    mission = _mission()
    actions = {"move_plate": _out_of_cabinet("plate_0"), "move_bowl": _out_of_cabinet("bowl_0")}
    events: list[dict[str, Any]] = []
    summary = run_mission(mission, world=scene, actions=actions, solver="greedy", on_event=events.append)
    assert summary.success
    assert all(e["data"]["verified"] for e in events if e["kind"] in ("plan", "replan"))
    started = {e["task"]: e["t"] for e in events if e["kind"] == "task_started"}
    done = {e["task"]: e["t"] for e in events if e["kind"] == "task_done"}
    assert max(started.values()) < min(done.values())  # the moves overlap: the cabinet is not held whole
    windows = _windows(events)
    assert set(windows) == {"a", "b"}
    (a0, a1, _), (b0, b1, _) = windows["a"], windows["b"]
    assert a0 < b1 and b0 < a1 and a1 == b1  # open together, and they close together
    _replays(scene, events)


def test_a_close_waits_for_the_other_robot_still_working_in_the_cabinet() -> None:
    scene = scene_from_dict(SCENE)
    mission = _mission()
    # one robot lingers 6 s in the open cabinet before its pick: the other's close must wait for it
    actions = {"move_plate": _out_of_cabinet("plate_0", linger=6.0), "move_bowl": _out_of_cabinet("bowl_0")}
    scenario = scenario_from_dict({"skill_times": {"pick": 1, "place": 1, "open": 1, "close": 1}})
    events: list[dict[str, Any]] = []
    summary = run_mission(mission, world=scene, actions=actions, scenario=scenario, solver="greedy", on_event=events.append)
    assert summary.success
    windows = _windows(events)
    picks = {e["data"]["args"]["object"]: e["t"] for e in events if e["kind"] == "skill_finished" and e["data"]["skill"] == "pick"}
    closes = [w[1] for w in windows.values()]
    assert min(closes) >= picks["plate_0"] and closes[0] == closes[1]
    assert all(e["data"]["ok"] for e in events if e["kind"] == "skill_finished")
    _replays(scene, events)


def test_an_open_waits_while_another_robot_closes_the_cabinet() -> None:
    scene = scene_from_dict(SCENE)
    mission = _mission()
    # the bowl's robot arrives while the plate's robot is closing: it opens only after that close
    bowl = _out_of_cabinet("bowl_0")
    late = [bowl[0], {"skill": "wait", "args": {"seconds": 5.0}}, *bowl[1:]]
    actions = {"move_plate": _out_of_cabinet("plate_0"), "move_bowl": late}
    scenario = scenario_from_dict({"skill_times": {"pick": 1, "place": 1, "open": 1, "close": 3}})
    events: list[dict[str, Any]] = []
    summary = run_mission(mission, world=scene, actions=actions, scenario=scenario, solver="greedy", on_event=events.append)
    assert summary.success
    windows = sorted(_windows(events).values())
    (_, first_close, first_end), (second_open, _, _) = windows
    ready = next(e["t"] for e in events if e["kind"] == "skill_finished" and e["data"]["skill"] == "wait")
    assert first_close < ready < first_end  # it was ready to open while the cabinet was being closed ...
    assert second_open == first_end  # ... and opened it as soon as the close was done
    _replays(scene, events)
