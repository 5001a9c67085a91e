"""Two robots at one cabinet: a close never lands on another robot's placement.

Robot a opens a cabinet and places a fork into it; meanwhile robot b wants to close the cabinet.
The tasks share no resource, so only the coordinator's container windows
(`fleet.execution.containers`) keep them apart: b's close waits until a's window ends. Every
successful household skill in the log replays in order on the initial state.
"""

from __future__ import annotations

from fleet.execution import run_mission, scenario_from_dict
from fleet.execution.household import HouseholdState, apply
from fleet.model import mission_from_dict
from fleet.model.scene import scene_from_dict

SCENE = {
    "rooms": [{"id": "kitchen_0", "xy": [0, 0]}],
    "furniture": [
        {"id": "counter_0", "class": "counter", "room": "kitchen_0"},
        {"id": "cabinet_0", "class": "cabinet", "room": "kitchen_0", "openable": True, "is_open": False},
    ],
    "objects": [{"id": "fork_0", "class": "fork", "on": "counter_0"}],
}
CAPS = ["navigate", "pick", "place", "open", "close"]
MISSION = {
    "name": "cabinet-race",
    "robots": [{"id": "a", "capabilities": CAPS, "start": "kitchen_0"}, {"id": "b", "capabilities": CAPS, "start": "kitchen_0"}],
    "locations": {"kitchen_0": [0, 0]},
    "tasks": [
        {"id": "stow_fork", "durations": {"a": 20}, "requires": ["pick", "place", "open"]},
        {"id": "shut_cabinet", "durations": {"b": 8}, "requires": ["close"]},
    ],
}
ACTIONS = {
    "stow_fork": [
        {"skill": "navigate", "args": {"target": "fork_0"}},
        {"skill": "pick", "args": {"object": "fork_0"}},
        {"skill": "navigate", "args": {"target": "cabinet_0"}},
        {"skill": "open", "args": {"target": "cabinet_0"}},
        {"skill": "place", "args": {"object": "fork_0", "relation": "within", "target": "cabinet_0"}},
    ],
    "shut_cabinet": [
        {"skill": "navigate", "args": {"target": "cabinet_0"}},
        {"skill": "wait", "args": {"seconds": 6}},
        {"skill": "close", "args": {"target": "cabinet_0"}},
    ],
}


def test_a_close_waits_for_a_placement_into_the_open_cabinet_and_the_log_replays() -> None:
    scene = scene_from_dict(SCENE)
    mission = mission_from_dict(MISSION)
    # place takes 10 s: a opens the cabinet at ~5.5 s and places until ~15.5 s; b would close it at ~8.5 s
    scenario = scenario_from_dict({"skill_times": {"place": 10, "pick": 1, "open": 1, "close": 1}, "max_attempts": 1})
    events: list[dict] = []
    run_mission(mission, world=scene, actions=ACTIONS, scenario=scenario, solver="greedy", on_event=events.append)
    finished = [e for e in events if e["kind"] == "skill_finished"]
    place = next(e for e in finished if e["data"]["skill"] == "place")
    close = next(e for e in events if e["kind"] == "skill_started" and e["data"]["skill"] == "close")
    assert place["data"]["ok"] and close["t"] >= place["t"]
    assert all(e["data"]["ok"] for e in finished)
    # Every skill the log reports as done replays, in order, on the initial state.
    state = HouseholdState.initial(scene, {"a": "kitchen_0", "b": "kitchen_0"})
    for e in finished:
        if e["data"]["ok"] and e["data"]["skill"] not in ("work",):
            out = apply(state, e["robot"], e["data"]["skill"], e["data"]["args"])
            assert out.ok, (e["data"], out.reason)
