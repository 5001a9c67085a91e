"""Dispatch, the replanning triggers, reassignment, frozen work, determinism."""

from __future__ import annotations

import math
from collections import Counter

import pytest

from fleet.bench.missions import inspection
from fleet.execution import run_mission, scenario_from_dict
from fleet.execution.runner import load_run
from fleet.model import Schedule, load_mission
from fleet.verify import verify
from tests.conftest import DATA, EXAMPLES

CROSS = EXAMPLES / "cross_modal_pois.yaml"
PATROL = DATA / "execution" / "patrol.yaml"


def _run(path, tmp_path, scenario=None, solver="greedy", seed=0, **kw):
    from fleet.execution import load_scenario

    mission = load_mission(path)
    if scenario is not None:
        scenario = scenario_from_dict(scenario) if isinstance(scenario, dict) else load_scenario(scenario)
    s = run_mission(mission, scenario=scenario, db=tmp_path / "r.db",
                    solver=solver, seed=seed, **kw)
    _, events, world = load_run(tmp_path / "r.db", s.run_id)
    plan = _kinds(events, "plan")[0]["data"]
    assert plan["verified"] and verify(mission, _plan_schedule(mission, events)).ok
    return mission, s.to_dict(), events, world


def _kinds(events, kind):
    return [e for e in events if e["kind"] == kind]


def _assert_consistent(events, world) -> None:
    """Each task done at most once; every replan's plan verified against its residual mission."""
    done = Counter(e["task"] for e in events if e["kind"] == "task_done")
    assert all(n == 1 for n in done.values())
    assert all(e["data"]["verified"] for e in _kinds(events, "replan"))
    # A task starts only after every predecessor is done.
    finished: dict[str, float] = {}
    for e in events:
        if e["kind"] == "task_done":
            finished[e["task"]] = e["t"]
        if e["kind"] == "task_started":
            for p in world.mission.task(e["task"]).after:
                assert p in finished and finished[p] <= e["t"] + 1e-9


@pytest.mark.parametrize("solver", ["greedy", "auto"])
def test_undisturbed_run_follows_the_plan_exactly(solver: str, tmp_path) -> None:
    mission, s, events, _ = _run(PATROL, tmp_path, solver=solver)
    assert s["success"] and s["tasks"] == {"done": 5, "failed": 0, "impossible": 0, "duplicates": 0, "total": 5}
    plan = Schedule.of(mission.name, [])
    assert verify(mission, _plan_schedule(mission, events)).ok
    for tid, p in s["planned"].items():
        a = s["actual"][tid]
        if solver == "greedy":  # greedy plans are left-shifted: execution meets them exactly
            assert (a["robots"], a["start"], a["end"]) == (p["robots"], pytest.approx(p["start"]), pytest.approx(p["end"]))
        else:  # an optimal plan may leave slack; event-driven release never starts later than planned
            assert a["robots"] == p["robots"] and a["start"] <= p["start"] + 1e-6
    assert s["makespan"] == pytest.approx(65.0)  # optimal here: i1 -> i3 -> report on one robot
    assert s["busy_s"]["c"] == pytest.approx(10.0 + 30.0)  # drive 10 m at 1 m/s, then 30 s thermal work
    assert plan.mission == mission.name


def _plan_schedule(mission, events) -> Schedule:
    from fleet.model import Assignment

    plan = _kinds(events, "plan")[0]["data"]["assignments"]
    by_task: dict[str, list] = {}
    for t, r, s, e in plan:
        by_task.setdefault(t, []).append(Assignment(t, r, s, e))
    return Schedule.of(mission.name, [a for v in by_task.values() for a in v])


def test_delay_shifts_the_chain_event_driven(tmp_path) -> None:
    # spot_a is held 20 s on its first 3 m drive; every later leap-frog segment waits for it.
    _, s, events, world = _run(EXAMPLES / "leapfrog.yaml", tmp_path, scenario=DATA / "execution" / "one_delay.yaml")
    assert s["makespan"] == pytest.approx(35.0 + 20.0)
    for tid, p in s["planned"].items():
        assert s["actual"][tid]["start"] == pytest.approx(p["start"] + 20.0)
    assert [r["trigger"] for r in s["replans"]] == ["delay"]
    assert s["replans"][0]["at"] == 1.0 and s["replans"][0]["moved"] == 0
    _assert_consistent(events, world)


def _run_scenario_file(path, tmp_path, scenario_path, **kw):
    from fleet.execution import load_scenario

    mission = load_mission(path)
    s = run_mission(mission, scenario=load_scenario(scenario_path), db=tmp_path / "r.db", solver="greedy", **kw)
    return s.to_dict()


def test_one_delay_file(tmp_path) -> None:
    s = _run_scenario_file(EXAMPLES / "leapfrog.yaml", tmp_path, DATA / "execution" / "one_delay.yaml")
    assert s["makespan"] == pytest.approx(55.0)


def test_skill_failure_is_retried_once_and_done_once(tmp_path) -> None:
    # At t=30 spot_ir is inspecting poi_2 (it started at 17.4 after a 20.9 m drive at 1.2 m/s).
    _, s, events, world = _run(CROSS, tmp_path, {"disturbances": [{"at": 30, "kind": "skill_failure", "robot": "spot_ir"}]})
    failed = _kinds(events, "task_failed")
    assert [(e["task"], e["t"], e["data"]["attempt"], e["data"]["final"]) for e in failed] == [("thermal_poi_2", 30.0, 1, False)]
    assert "injected skill failure" in failed[0]["data"]["reason"]
    assert s["success"] and s["tasks"]["done"] == 6 and s["tasks"]["duplicates"] == 0
    assert s["skill_failures"] == 1
    assert "skill_failure" in [r["trigger"] for r in s["replans"]]
    assert s["actual"]["thermal_poi_2"]["start"] >= 30.0  # the successful attempt began after the failure
    _assert_consistent(events, world)


def test_offline_mid_task_is_reassigned_to_a_capable_robot(tmp_path) -> None:
    # Robot a is inspecting p1 (10..30) when it drops out at 15; b takes i1 and i3 after i2.
    _, s, events, world = _run(PATROL, tmp_path, {"disturbances": [{"at": 15, "kind": "robot_offline", "robot": "a"}]})
    off = _kinds(events, "robot_offline")[0]
    assert off["data"]["interrupted"] == ["i1"] and off["data"]["position"] == [10.0, 0.0]
    assert s["success"] and s["tasks"]["done"] == 5 and s["tasks"]["impossible"] == 0
    assert s["actual"]["i1"]["robots"] == ["b"]
    assert s["actual"]["i1"]["start"] == pytest.approx(30.0 + math.sqrt(200))  # b drives p2 -> p1 after i2
    assert all(a["robot"] != "a" or a["end"] <= 15.0 for a in s["actual"].values())
    assert s["replans"][0]["trigger"] == "robot_offline" and s["replans"][0]["moved"] >= 2
    _assert_consistent(events, world)


def test_offline_without_capable_robot_is_impossible_with_reason(tmp_path) -> None:
    _, s, _, _ = _run(CROSS, tmp_path, {"disturbances": [{"at": 30, "kind": "robot_offline", "robot": "spot_ir"}]})
    assert s["success"]  # everything is done or reported impossible with a reason
    assert s["tasks"] == {"done": 2, "failed": 0, "impossible": 4, "duplicates": 0, "total": 6}
    why = s["impossible_tasks"]
    assert why["thermal_poi_1"] == "no capable robot online (needs thermal_qa; team of 1; capable but offline: spot_ir)"
    assert why["report_poi_1"] == "after task 'thermal_poi_1', which cannot be done"
    assert set(s["actual"]) == {"visual_poi_1", "visual_poi_2"}


def test_robot_back_online_revives_its_work(tmp_path) -> None:
    _, s, events, world = _run(CROSS, tmp_path, {"disturbances": [
        {"at": 30, "kind": "robot_offline", "robot": "spot_ir", "duration": 100}]})
    assert s["success"] and s["tasks"]["done"] == 6 and s["tasks"]["impossible"] == 0
    assert [r["trigger"] for r in s["replans"]][:2] == ["robot_offline", "robot_online"]
    assert _kinds(events, "robot_online")[0]["t"] == 130.0
    assert s["actual"]["thermal_poi_2"]["start"] >= 130.0
    _assert_consistent(events, world)


def test_new_task_does_not_disturb_frozen_work(tmp_path) -> None:
    _, base, _, _ = _run(CROSS, tmp_path / "a")
    spec = {"id": "extra", "duration": 10, "requires": ["visual_qa"], "location": "poi_2"}
    _, s, events, world = _run(CROSS, tmp_path / "b", {"disturbances": [{"at": 50, "kind": "new_task", "task_spec": spec}]})
    assert s["success"] and s["actual"]["extra"]["robots"] == ["spot_rgb"]
    assert s["actual"]["extra"]["start"] >= 50.0
    for tid, a in base["actual"].items():
        if a["start"] <= 50.0:  # finished or running when the task arrived: untouched
            assert s["actual"][tid] == a
    rp = [r for r in s["replans"] if r["trigger"] == "new_task"]
    assert len(rp) == 1 and rp[0]["at"] == 50.0
    _assert_consistent(events, world)


def test_perception_contradiction_adds_reinspections_before_the_report(tmp_path) -> None:
    _, s, events, world = _run(CROSS, tmp_path, {"disturbances": [{"at": 5, "kind": "perception_contradiction", "location": "poi_1"}]})
    pc = _kinds(events, "perception_contradiction")
    assert len(pc) == 1 and pc[0]["data"]["target"] == "poi_1"
    assert sorted(pc[0]["data"]["readings"].values()) == ["anomaly", "nominal"]
    new = sorted(e["task"] for e in _kinds(events, "new_task"))
    assert new == ["thermal_poi_1_recheck2", "visual_poi_1_recheck1"] or new == ["thermal_poi_1_recheck1", "visual_poi_1_recheck2"]
    assert s["success"] and s["tasks"]["done"] == 8
    report = s["actual"]["report_poi_1"]["start"]
    assert all(report >= s["actual"][t]["end"] - 1e-9 for t in new)
    assert "perception_contradiction" in [r["trigger"] for r in s["replans"]]
    # The re-inspections agree, so there is no second contradiction.
    last = {e["data"]["modality"]: e["data"]["finding"] for e in _kinds(events, "detection") if e["data"]["target"] == "poi_1"}
    assert last == {"thermal": "nominal", "visual": "nominal"}
    _assert_consistent(events, world)


def _big_mission(n_tasks: int, n_robots: int, seed: int):
    return inspection(n_tasks, n_robots, seed=seed)


def test_twenty_percent_failures_still_complete(tmp_path) -> None:
    mission = _big_mission(30, 4, seed=1)
    s = run_mission(mission, scenario=scenario_from_dict({"failure_rate": 0.2, "max_attempts": 6, "duration_noise": 0.1}),
                    db=tmp_path / "r.db", solver="greedy", seed=7).to_dict()
    _, events, world = load_run(tmp_path / "r.db", s["run_id"])
    assert s["success"] and s["tasks"]["done"] == 30 and s["tasks"]["duplicates"] == 0
    assert s["skill_failures"] == len(_kinds(events, "task_failed")) >= 3  # ~20% of 30+ work skills
    assert all(r["verified"] for r in (e["data"] for e in _kinds(events, "replan")))
    _assert_consistent(events, world)


def test_same_seed_same_run_and_seed_matters(tmp_path) -> None:
    scen = {"failure_rate": 0.1, "duration_noise": 0.2, "disturbances": [{"at": 20, "kind": "delay", "robot": "b", "duration": 15}]}

    def strip(events):
        return [(e["seq"], e["t"], e["kind"], e["robot"], e["task"],
                 {k: v for k, v in e["data"].items() if k != "latency_s"}) for e in events]

    runs = [strip(_run(PATROL, tmp_path / str(i), scen, seed=seed)[2]) for i, seed in enumerate((5, 5, 6))]
    assert runs[0] == runs[1]
    assert runs[0] != runs[2]


def test_reoptimize_policy_controls_the_solver(tmp_path) -> None:
    scen = {"disturbances": [{"at": 15, "kind": "robot_offline", "robot": "a"}]}
    for mode, solved in (("never", False), ("always", True)):
        _, s, events, _ = _run(PATROL, tmp_path / mode, {**scen, "reoptimize": mode})
        first = _kinds(events, "replan")[0]["data"]
        assert first["reoptimized"] is solved
        assert first["source"] in (("greedy", "repair", "kept") if solved else ("repair", "kept"))
        assert s["success"] and s["actual"]["i1"]["robots"] == ["b"]


def test_live_injection_is_logged_and_replayed_on_resume(tmp_path) -> None:
    import queue
    import threading

    from fleet.execution import Disturbance, resume_run

    mission = load_mission(PATROL)

    def run(db, stop_after=None):
        inbox: queue.Queue = queue.Queue()
        stop = threading.Event()
        seen: list[dict] = []

        def hook(ev: dict) -> None:
            seen.append(ev)
            if ev["kind"] == "task_done" and ev["task"] == "i2":  # b finished i2: now take a offline
                inbox.put(Disturbance(0.0, "robot_offline", robot="a"))
                inbox.put(Disturbance(0.0, "robot_offline", robot="nobody"))
            if stop_after is not None and len(seen) >= stop_after:
                stop.set()

        return run_mission(mission, db=db, solver="greedy", on_event=hook, inbox=inbox, stop=stop)

    whole = run(tmp_path / "a.db")
    _, events, _ = load_run(tmp_path / "a.db", whole.run_id)
    inj = _kinds(events, "injected")
    assert len(inj) == 1 and inj[0]["t"] == 30.0 and inj[0]["data"]["robot"] == "a"
    assert "unknown robot 'nobody'" in _kinds(events, "injection_rejected")[0]["data"]["reason"]
    assert _kinds(events, "robot_offline")[0]["t"] == 30.0
    assert whole.success and whole.actual["i3"]["robots"] == ["b"]
    # Stop just after the injection, resume without the hook: the log carries the injection.
    part = run(tmp_path / "b.db", stop_after=inj[0]["seq"] + 3)
    assert not part.finished
    resumed = resume_run(tmp_path / "b.db")
    _, again, _ = load_run(tmp_path / "b.db", resumed.run_id)
    strip = [(e["seq"], e["t"], e["kind"], e["robot"], e["task"]) for e in events]
    assert [(e["seq"], e["t"], e["kind"], e["robot"], e["task"]) for e in again] == strip


def test_paced_run_takes_injections_between_instants(tmp_path) -> None:
    import queue
    import threading
    import time

    from fleet.execution import Disturbance

    inbox: queue.Queue = queue.Queue()
    out: dict = {}
    working = threading.Event()

    def hook(ev: dict) -> None:
        if ev["kind"] == "task_started" and ev["task"] == "t1":
            working.set()  # c works on t1 from 10 to 40; the next instant is 30 s of simulated time away

    t = threading.Thread(target=lambda: out.update(s=run_mission(load_mission(PATROL), db=tmp_path / "r.db",
                                                                 solver="greedy", speed=100.0, inbox=inbox,
                                                                 on_event=hook)))
    t0 = time.perf_counter()
    t.start()
    assert working.wait(timeout=20)
    time.sleep(0.02)
    inbox.put(Disturbance(0.0, "delay", robot="c", duration=30))
    t.join(timeout=20)
    assert not t.is_alive()
    s = out["s"]
    _, events, _ = load_run(tmp_path / "r.db", s.run_id)
    inj = _kinds(events, "injected")
    assert len(inj) == 1 and 10.0 < inj[0]["t"] < 40.0  # taken while the paced clock ran, c still on t1
    assert s.actual["t1"]["end"] == pytest.approx(40.0 + 30.0)
    assert time.perf_counter() - t0 >= (s.makespan / 100.0) * 0.9  # paced, not as fast as possible


def test_a_place_is_single_server_only_if_every_task_there_uses_the_resource() -> None:
    # Only `long` uses the shelf; the short tasks at the same table do not, so the table is no
    # single-server place: `long` starts beside them, and a robot back online at the table
    # neither makes room nor shuttles between the table and its start while waiting.
    from collections import Counter

    mission = load_mission(DATA / "execution" / "shared_table.yaml")
    offline = scenario_from_dict({"format": "fleet-scenario/1",
                                  "disturbances": [{"at": 12, "kind": "robot_offline", "robot": "a", "duration": 10}]})
    for scenario, makespan in ((None, 70.0), (offline, 80.0)):
        events: list[dict] = []
        s = run_mission(mission, scenario=scenario, solver="auto", on_event=events.append)
        assert s.success and s.makespan == pytest.approx(makespan)
        started = {e["task"]: (e["robot"], e["t"]) for e in events if e["kind"] == "task_started"}
        assert started["long"] == ("b", pytest.approx(10.0))
        drives = Counter(e["robot"] for e in events if e["kind"] == "skill_started" and e["data"].get("ahead"))
        assert max(drives.values()) == 1
