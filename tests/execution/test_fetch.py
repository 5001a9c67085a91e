"""Moves whose fetch runs ahead of their predecessors (fleet.execution.fetch and the coordinator)."""

from __future__ import annotations

from dataclasses import replace as dataclass_replace
from pathlib import Path
from typing import Any

import pytest

from fleet.bench.episodes import load_suite
from fleet.bench.generate import generate_suite
from fleet.bench.methods import front_end, run_method
from fleet.bench.replay import replay
from fleet.execution import run_mission
from fleet.execution.fetch import PREFIX, fetch_prefixes, fetch_waits, plan_view, sources, split_seconds
from fleet.execution.household import HouseholdState
from fleet.model import Mission, Robot, Task
from fleet.schedulers import solve
from fleet.verify import verify

DEV = Path(__file__).resolve().parents[2] / "benchmarks" / "data" / "partnr_dev" / "episodes.jsonl"


def _move(obj: str, dest: str, next_to: str | None = None) -> list[dict[str, Any]]:
    place: dict[str, Any] = {"object": obj, "relation": "on", "target": dest}
    if next_to:
        place["next_to"] = next_to
    return [{"skill": "navigate", "args": {"target": obj}}, {"skill": "pick", "args": {"object": obj}},
            {"skill": "navigate", "args": {"target": dest}}, {"skill": "place", "args": place}]


def _chain() -> tuple[Mission, dict[str, list[dict[str, Any]]]]:
    robots = (Robot("r", frozenset({"pick", "place"}), 1.0, "k"), Robot("h", frozenset({"pick", "place"}), 1.0, "k"))
    tasks = (Task("a", duration=10.0, requires=frozenset({"pick", "place"}), location="t"),
             Task("b", duration=10.0, requires=frozenset({"pick", "place"}), location="t", after=("a",)),
             Task("c", duration=10.0, requires=frozenset({"pick", "place"}), location="s", after=("b",)))
    actions = {"a": _move("x", "t"), "b": _move("y", "t", next_to="x"), "c": _move("x", "s")}
    return Mission("chain", robots, tasks, locations={"k": (0.0, 0.0), "t": (5.0, 0.0), "s": (9.0, 0.0)}), actions


def test_a_move_fetches_ahead_once_the_earlier_steps_that_handle_its_object_are_done() -> None:
    m, actions = _chain()
    got = fetch_prefixes(m, actions, {"x", "y"})
    assert got == {"a": 2, "b": 2, "c": 2}
    # c moves x again: a placed it, and b put y next to it; b's fetch of y waits for nothing
    assert fetch_waits(m, actions, got, {"x", "y"}) == {"a": frozenset(), "b": frozenset(), "c": frozenset({"a", "b"})}
    # c's fetch starts where a puts x, until a is done
    assert sources(m, actions, fetch_waits(m, actions, got, {"x", "y"}), done=()) == {"c": "t"}
    assert sources(m, actions, fetch_waits(m, actions, got, {"x", "y"}), done=("a", "b")) == {}
    opened = {**actions, "b": [actions["b"][0], {"skill": "open", "args": {"target": "cab"}}, *actions["b"][1:]]}
    assert "b" not in fetch_prefixes(m, opened, {"x", "y"})  # it leaves the cabinet open: whole task
    shut = {**actions, "b": [actions["b"][0], {"skill": "open", "args": {"target": "cab"}}, actions["b"][1],
                             {"skill": "close", "args": {"target": "cab"}}, *actions["b"][2:]]}
    assert fetch_prefixes(m, shut, {"x", "y"})["b"] == 4  # out of a closed cabinet: open, pick, close


def test_a_fetch_waits_for_the_objects_placed_next_to_its_object_and_next_to_those() -> None:
    # x, then y next to x, then z next to y (PARTNR may judge the three together); then x again
    robots = (Robot("r", frozenset({"pick", "place"}), 1.0, "k"),)
    req = frozenset({"pick", "place"})
    tasks = (Task("a", duration=10.0, requires=req, location="t"),
             Task("b", duration=10.0, requires=req, location="t", after=("a",)),
             Task("d", duration=10.0, requires=req, location="t", after=("b",)),
             Task("w", duration=10.0, requires=req, location="t"),
             Task("c", duration=10.0, requires=req, location="s", after=("d", "w")))
    m = Mission("cluster", robots, tasks, locations={"k": (0.0, 0.0), "t": (5.0, 0.0), "s": (9.0, 0.0)})
    actions = {"a": _move("x", "t"), "b": _move("y", "t", next_to="x"), "d": _move("z", "t", next_to="y"),
               "w": _move("v", "t"), "c": _move("x", "s")}
    got = fetch_prefixes(m, actions, {"x", "y", "z", "v"})
    assert fetch_waits(m, actions, got, {"x", "y", "z", "v"})["c"] == {"a", "b", "d"}  # not w: it moves v alone


def test_a_fetch_waits_for_an_earlier_step_that_leaves_its_container_in_another_state() -> None:
    m, actions = _chain()
    cab = [{"skill": "open", "args": {"target": "cab"}}, {"skill": "pick", "args": {"object": "x"}},
           {"skill": "close", "args": {"target": "cab"}}]
    from_cab = {**actions, "c": [actions["c"][0], *cab, *actions["c"][2:]]}
    lone = m.with_tasks([Task("b", duration=5.0, requires=frozenset({"pick"}), location="k"),
                         dataclass_replace(m.tasks[2], after=("b",))])
    for closes, waited in (([{"skill": "open", "args": {"target": "cab"}}, {"skill": "close", "args": {"target": "cab"}}], set()),
                           ([{"skill": "close", "args": {"target": "cab"}}], {"b"})):
        acts = {"b": [{"skill": "navigate", "args": {"target": "cab"}}, *closes], "c": from_cab["c"]}
        got = fetch_prefixes(lone, acts, {"x"})
        assert got == {"c": 4} and fetch_waits(lone, acts, got, {"x"})["c"] == waited


def test_a_move_whose_object_an_unordered_step_handles_keeps_its_whole_task() -> None:
    m, actions = _chain()
    loose = m.with_tasks([*m.tasks[:2], Task("d", duration=5.0, requires=frozenset({"pick", "place"}), location="s")])
    got = fetch_prefixes(loose, {**actions, "d": _move("y", "s")}, {"x", "y"})
    assert "b" not in got and "a" in got  # d moves y in no order with b, which places y


def test_the_fetch_share_follows_the_skill_times() -> None:
    calls = _move("x", "t")
    assert split_seconds(calls, 2, 10.0, {"pick": 3.0, "place": 1.0}) == pytest.approx((7.5, 10.0))
    # the carry inside the duration is driven, so the calls share the rest ...
    assert split_seconds(calls, 2, 10.0, {"pick": 3.0, "place": 1.0}, drive_s=6.0) == pytest.approx((3.0, 4.0))
    # ... but never less than their fixed times
    assert split_seconds(calls, 2, 10.0, {"pick": 3.0, "place": 1.0}, drive_s=9.0) == pytest.approx((3.0, 4.0))


def _episode_with_chain() -> Any:
    for g in generate_suite(40, seed=0):
        fe = front_end(g.episode)
        if fe.mission is None:
            continue
        prefixes = fetch_prefixes(fe.mission, fe.actions, g.episode.scene.object_index)
        if sum(bool(fe.mission.task(t).after) for t in prefixes) >= 2:
            return g.episode, fe, prefixes
    raise AssertionError("no generated episode with a chain of moves that fetch ahead")


def test_the_planning_view_has_the_fetch_as_travel_and_the_carry_in_the_task() -> None:
    ep, fe, prefixes = _episode_with_chain()
    hh = HouseholdState.initial(ep.scene)
    view = plan_view(fe.mission, fe.actions, prefixes, hh, {})
    for tid in prefixes:
        t, real = view.task(tid), fe.mission.task(tid)
        assert t.location == PREFIX + tid and view.locations[t.location] == fe.mission.locations[real.location]
        obj = fe.actions[tid][0]["args"]["target"]
        src = hh.place_of(obj)
        for r in view.robots:
            carry = ep.scene.distance(src, real.location) if src != real.location else 0.0
            share, work = split_seconds(fe.actions[tid], 2, fe.mission.duration(tid, r.id), {}, carry)
            assert view.duration(tid, r.id) == pytest.approx(work - share + carry, abs=1e-5)
            start = r.start
            into = (ep.scene.distance(start, src) if start != src else 0.0) + share
            assert view.travel_time(r.id, start, t.location) == pytest.approx(into, abs=1e-5)
    result = solve(view, solver="greedy")
    assert verify(view, result.schedule).ok


def test_the_next_objects_fetch_overlaps_the_previous_placement() -> None:
    ep, fe, _ = _episode_with_chain()
    events: list[dict[str, Any]] = []
    summary = run_mission(fe.mission, actions={k: [dict(c) for c in v] for k, v in fe.actions.items()},
                          world=ep.scene, on_event=events.append)
    assert summary.success
    plan = next(e for e in events if e["kind"] == "plan")
    assert plan["data"]["verified"]
    ahead = [e for e in events if e["kind"] == "skill_finished" and e["data"].get("ahead") and e["data"]["skill"] == "pick"]
    done = {e["task"]: e["t"] for e in events if e["kind"] == "task_done"}
    early = [e for e in ahead if any(done[p] > e["t"] for p in fe.mission.task(e["task"]).after)]
    assert early  # some object was picked before its predecessor's placement was done
    assert run_method("fleet", ep, fe=fe).success and replay(ep, run_method("fleet", ep, fe=fe).trace).success


def test_a_robot_given_other_work_first_puts_an_object_it_fetched_ahead_back() -> None:
    from fleet.execution import Disturbance, Scenario

    # the first generated chain episode; one agent drops out for good early, so the other one,
    # holding the object it fetched ahead, must first do the work it was waiting for
    ep, fe, _ = _episode_with_chain()
    for rob in (a.id for a in ep.agents):
        for at in range(1, 30, 2):
            events: list[dict[str, Any]] = []
            sc = Scenario(name="gone", disturbances=(Disturbance(float(at), "robot_offline", robot=rob, duration=500.0),))
            summary = run_mission(fe.mission, actions={k: [dict(c) for c in v] for k, v in fe.actions.items()},
                                  world=ep.scene, on_event=events.append, scenario=sc)
            back = [e for e in events if e["kind"] == "skill_finished" and e["data"].get("ahead") and e["data"]["skill"] == "place"]
            if back:
                assert back[0]["data"]["ok"] and summary.success
                assert all(e["data"]["verified"] for e in events if e["kind"] in ("plan", "replan"))
                picked = next(e for e in events if e["kind"] == "skill_finished" and e["data"]["skill"] == "pick"
                              and e["data"]["args"]["object"] == back[0]["data"]["args"]["object"])
                assert picked["t"] <= back[0]["t"] and picked["robot"] == back[0]["robot"]
                return
    raise AssertionError("no drop-out made a robot put an object back")


def _episode_with_partial_wait() -> Any:
    """An annotated episode with a move whose fetch waits for only some of the steps before it."""
    from fleet.execution.containers import without_containers

    for ep in load_suite(DEV):
        fe = front_end(ep)
        if fe.mission is None:
            continue
        plain = without_containers(fe.mission, fe.actions)
        prefixes = fetch_prefixes(plain, fe.actions, ep.scene.object_index)
        waits = fetch_waits(plain, fe.actions, prefixes, ep.scene.object_index)
        if any(waits[t] and len(waits[t]) < len(_ancestors_of(plain, t)) for t in prefixes):
            return ep, fe, waits
    raise AssertionError("no annotated episode with a fetch that waits for part of its predecessors")


def _ancestors_of(m: Mission, tid: str) -> set[str]:
    out: set[str] = set()
    stack = list(m.task(tid).after)
    while stack:
        p = stack.pop()
        if p not in out:
            out.add(p)
            stack.extend(m.task(p).after)
    return out


def test_the_next_step_of_an_object_fetches_it_where_the_previous_step_put_it() -> None:
    ep, fe, waits = _episode_with_partial_wait()
    events: list[dict[str, Any]] = []
    summary = run_mission(fe.mission, actions={k: [dict(c) for c in v] for k, v in fe.actions.items()},
                          world=ep.scene, on_event=events.append)
    assert summary.success
    assert all(e["data"]["verified"] for e in events if e["kind"] in ("plan", "replan"))
    done = {e["task"]: e["t"] for e in events if e["kind"] == "task_done"}
    ahead = [e for e in events if e["kind"] == "skill_started" and e["data"].get("ahead") and e["data"]["skill"] == "pick"]
    for e in ahead:  # never before a step that handles its object (or a container it opens) is done
        assert all(done[a] <= e["t"] for a in waits[e["task"]])
    # ... but before a predecessor that does not handle it is done
    assert any(done[p] > e["t"] for e in ahead for p in fe.mission.task(e["task"]).after if p not in waits[e["task"]])
    # PARTNR's evaluator (replay) accepts the run: the instruction's order holds
    out = run_method("fleet", ep, fe=fe)
    assert out.success and replay(ep, out.trace).success


def test_a_robot_waits_where_an_earlier_step_will_put_the_object_it_works_on() -> None:
    from fleet.model import mission_from_dict
    from fleet.model.scene import scene_from_dict

    scene = scene_from_dict({
        "rooms": [{"id": "kitchen_0", "xy": [0, 0]}, {"id": "living_room_0", "xy": [8, 0]}, {"id": "bedroom_0", "xy": [4, 6]}],
        "furniture": [{"id": "counter_0", "class": "counter", "room": "kitchen_0"},
                      {"id": "shelves_0", "class": "shelves", "room": "living_room_0"}],
        "objects": [{"id": "toaster_0", "class": "toaster", "on": "counter_0", "states": {"is_powered_on": False}}],
    })
    mission = mission_from_dict({
        "name": "move-then-switch-on",
        "robots": [{"id": "mover", "capabilities": ["navigate", "pick", "place"], "start": "kitchen_0"},
                   {"id": "switcher", "capabilities": ["navigate", "power_on"], "start": "bedroom_0"}],
        "locations": {"kitchen_0": [0, 0], "living_room_0": [8, 0], "bedroom_0": [4, 6], "counter_0": [0, 0], "shelves_0": [8, 0]},
        "tasks": [{"id": "move", "duration": 20, "requires": ["pick", "place"], "location": "shelves_0"},
                  {"id": "switch_on", "duration": 3, "requires": ["power_on"], "location": "shelves_0", "after": ["move"]}],
    })
    actions = {"move": _move("toaster_0", "shelves_0"),
               "switch_on": [{"skill": "navigate", "args": {"target": "toaster_0"}}, {"skill": "power_on", "args": {"target": "toaster_0"}}]}
    events: list[dict[str, Any]] = []
    summary = run_mission(mission, world=scene, actions=actions, solver="greedy", on_event=events.append)
    assert summary.success
    assert all(e["data"]["verified"] for e in events if e["kind"] in ("plan", "replan"))
    drives = [e["data"]["args"]["target"] for e in events if e["kind"] == "skill_started" and e["robot"] == "switcher"
              and e["data"]["skill"] == "navigate"]
    assert drives[0] == "shelves_0"  # where the toaster will be, not the counter it stands on now
    done = {e["task"]: e["t"] for e in events if e["kind"] == "task_done"}
    switched = next(e["t"] for e in events if e["kind"] == "skill_started" and e["data"]["skill"] == "power_on")
    assert switched == done["move"]  # it was there already


def test_a_put_back_that_fails_does_not_leave_the_object_in_hand() -> None:
    from fleet.execution import Disturbance, Scenario

    ep, fe, _ = _episode_with_chain()
    acts = {k: [dict(c) for c in v] for k, v in fe.actions.items()}
    for rob in (a.id for a in ep.agents):
        for at in range(1, 30, 2):
            gone = Disturbance(float(at), "robot_offline", robot=rob, duration=500.0)
            events: list[dict[str, Any]] = []
            run_mission(fe.mission, actions=acts, world=ep.scene, on_event=events.append,
                        scenario=Scenario(name="gone", disturbances=(gone,)))
            start = next((e for e in events if e["kind"] == "skill_started" and e["data"].get("ahead")
                          and e["data"]["skill"] == "place"), None)
            if start is None:
                continue
            # the same run, with the put-back's place failing once (a failure of the robot's next work skill)
            fails = Disturbance(start["t"] - 1e-3, "skill_failure", robot=start["robot"])
            events = []
            summary = run_mission(fe.mission, actions=acts, world=ep.scene, on_event=events.append,
                                  scenario=Scenario(name="gone", disturbances=(gone, fails)))
            back = [e for e in events if e["kind"] == "skill_finished" and e["data"].get("ahead") and e["data"]["skill"] == "place"]
            assert not back[0]["data"]["ok"]
            # the object is put back on a later try, or the replan has the robot carry it on for its own move
            obj = back[0]["data"]["args"]["object"]
            assert any(e["data"]["ok"] for e in events if e["kind"] == "skill_finished" and e["data"]["skill"] == "place"
                       and e["data"]["args"]["object"] == obj and e["t"] > back[0]["t"])
            assert summary.success
            assert all(e["data"]["verified"] for e in events if e["kind"] in ("plan", "replan"))
            return
    raise AssertionError("no drop-out made a robot put an object back")
