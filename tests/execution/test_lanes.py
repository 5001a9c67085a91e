"""Keep-right passing (fleet.execution.lanes) and clearing a busy single-server place."""

from __future__ import annotations

import math
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fleet.execution import Disturbance, Scenario, run_mission
from fleet.execution.lanes import CLEARANCE_M, LANE_OFFSET_M, closest, keep_right, knots, length, point_at
from fleet.model import FrozenDict, Mission, Robot, Task
from fleet.schedulers import solve
from fleet.verify import verify


def _swap_mission() -> Mission:
    """Two robots that each have work where the other one stands: their drives meet head-on."""
    return Mission(
        "swap",
        (Robot("a", frozenset({"navigate", "thermal_qa"}), 1.0, "west"),
         Robot("b", frozenset({"navigate", "visual_qa"}), 1.0, "east")),
        (Task("at_east", duration=5.0, location="east", requires=frozenset({"thermal_qa"})),
         Task("at_west", duration=5.0, location="west", requires=frozenset({"visual_qa"}))),
        locations=FrozenDict({"west": (0.0, 0.0), "east": (20.0, 0.0)}),
    )


def test_a_lone_drive_stays_straight() -> None:
    assert keep_right((0.0, 0.0), (10.0, 0.0), 0.0, 10.0, []) == ((0.0, 0.0), (10.0, 0.0))


def test_a_head_on_drive_keeps_right_by_the_lane_offset() -> None:
    other = (0.0, 10.0, ((10.0, 0.0), (0.0, 0.0)))  # driving west on the same line
    path = keep_right((0.0, 0.0), (10.0, 0.0), 0.0, 10.0, [other])
    assert len(path) == 4 and path[0] == (0.0, 0.0) and path[-1] == (10.0, 0.0)
    assert all(p[1] == pytest.approx(-LANE_OFFSET_M) for p in path[1:-1])  # east-bound: right is south
    t1 = 10.0 * length(path) / 10.0
    assert closest((0.0, t1, path), other) >= LANE_OFFSET_M - 0.05


def test_a_drive_far_from_the_others_stays_straight() -> None:
    other = (0.0, 10.0, ((0.0, 5.0), (10.0, 5.0)))  # a parallel drive 5 m away
    assert len(keep_right((0.0, 0.0), (10.0, 0.0), 0.0, 10.0, [other])) == 2


@settings(max_examples=60, deadline=None)
@given(st.floats(0, 30), st.floats(-10, 10), st.floats(0, 30), st.floats(-10, 10), st.floats(0, 5))
def test_keep_right_never_passes_closer_than_the_straight_line(x0: float, y0: float, x1: float, y1: float,
                                                              lag: float) -> None:
    other = (lag, lag + 20.0, ((20.0, 0.0), (0.0, 0.0)))
    start, goal = (x0, y0), (x1, y1)
    d = math.dist(start, goal)
    path = keep_right(start, goal, 0.0, d, [other])
    assert path[0] == start and path[-1] == goal
    assert closest((0.0, length(path), path), other) >= min(closest((0.0, d, (start, goal)), other), CLEARANCE_M) - 1e-9


def test_knots_time_the_via_points_by_distance() -> None:
    path = ((0.0, 0.0), (3.0, 4.0), (6.0, 0.0))
    ks = knots((10.0, 20.0, path), 30.0)
    assert ks == [(20.0, 3.0, 4.0), (30.0, 6.0, 0.0)]
    assert point_at(path, 0.75) == pytest.approx((4.5, 2.0))


def test_robots_swapping_places_pass_each_other_at_the_lane_offset() -> None:
    m = _swap_mission()
    assert verify(m, solve(m, solver="greedy").schedule).ok
    events: list[dict[str, Any]] = []
    summary = run_mission(m, on_event=events.append)
    assert summary.success
    assert summary.min_separation_m is not None and summary.min_separation_m >= LANE_OFFSET_M - 0.05
    drives = [e for e in events if e["kind"] == "skill_started" and e["data"].get("skill") == "navigate"]
    assert sum(bool(e["data"].get("via_xy")) for e in drives) == 1  # the later of the two keeps right
    lane = next(e for e in drives if e["data"].get("via_xy"))
    # the detour is driven at the robot's speed: its nominal end includes the extra length
    path = (tuple(lane["data"]["from_xy"]), *map(tuple, lane["data"]["via_xy"]), tuple(lane["data"]["to_xy"]))
    assert lane["data"]["end"] == pytest.approx(lane["t"] + length(path), abs=1e-5)


def test_a_robot_back_online_at_a_busy_single_server_place_goes_to_its_work_elsewhere() -> None:
    from fleet.bench.trials import load_trials

    m = load_trials(["cross_modal"])["cross_modal"]
    plan = solve(m, solver="greedy")
    assert verify(m, plan.schedule).ok
    # spot_rgb loses its visual reading at poi_2 and is back while spot_ir reads poi_2
    sc = Scenario(name="back-at-busy-poi", disturbances=(Disturbance(40.0, "robot_offline", robot="spot_rgb",
                                                                     duration=55.0),))
    events: list[dict[str, Any]] = []
    summary = run_mission(m, scenario=sc, on_event=events.append)
    assert summary.success
    back = next(e["t"] for e in events if e["kind"] == "robot_online")
    busy = [e for e in events if e["kind"] == "task_started" and e.get("robot") == "spot_ir" and e["task"] == "thermal_poi_2"]
    assert busy and busy[0]["t"] < back  # the place is taken when it comes back
    first = next(e for e in events if e["t"] >= back and e["kind"] == "skill_started" and e.get("robot") == "spot_rgb")
    assert first["data"]["args"]["target"] == "poi_1"


def test_a_robot_waiting_for_a_taken_poi_waits_short_of_it_and_follows_in_closely() -> None:
    from fleet.bench.trial_baselines import conflicts
    from fleet.bench.trials import load_trials
    from fleet.execution.coordinator import HOLD_M

    m = load_trials(["cross_modal"])["cross_modal"]
    assert verify(m, solve(m, solver="greedy").schedule).ok
    # Spot-RGB's reading at POI 2 runs 30 s late, so Spot-IR is done at POI 1 first and must wait for POI 2
    sc = Scenario(name="late-at-poi-2", disturbances=(Disturbance(30.0, "delay", robot="spot_rgb", duration=30.0),))
    events: list[dict[str, Any]] = []
    summary = run_mission(m, scenario=sc, on_event=events.append)
    assert summary.success and conflicts(events, m) == 0
    hold = next(e for e in events if e["kind"] == "skill_started" and e["data"].get("hold_m"))
    assert hold["robot"] == "spot_ir" and hold["data"]["args"]["target"] == "poi_2"
    assert math.dist(hold["data"]["to_xy"], m.locations["poi_2"]) == pytest.approx(HOLD_M)
    left = next(e["t"] for e in events if e["kind"] == "skill_started" and e.get("robot") == "spot_rgb"
                and e["t"] > hold["t"] and e["data"].get("skill") == "navigate")
    arrived = next(e["t"] for e in events if e["kind"] == "task_started" and e["task"] == "thermal_poi_2")
    assert left <= arrived <= left + HOLD_M / m.robot("spot_ir").speed + 1e-6  # only the last metres after the place frees
