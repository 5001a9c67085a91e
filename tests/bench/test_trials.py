"""`fleet bench trials`: the --json shape, the baselines' policies, conflict counting, bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from fleet.bench.trial_baselines import conflicts, presence, run_trial_baseline, single_server_places
from fleet.bench.trials import TrialsResult, disturbances_for, load_trials, run_one, run_trials, write_artifacts
from fleet.cli import main
from fleet.execution.scenario import Scenario, load_scenario
from fleet.execution.summary import summarize
from fleet.execution.world import World

DATA = Path(__file__).parents[1] / "data" / "bench2"
KEYS = {"makespan_s", "idle_s", "min_separation_m", "handoff_latency_s", "conflicts", "replans", "success"}


@pytest.fixture(scope="module")
def missions():  # type: ignore[no-untyped-def]
    return load_trials()


def test_json_shape_through_the_cli(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    rc = main(["bench", "trials", "--seeds", "2", "--out", str(tmp_path), "--json"])
    assert rc == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) == {"trials"} and set(data["trials"]) == {"cross_modal", "leapfrog"}
    for per_method in data["trials"].values():
        assert set(per_method) == {"fleet", "decentralized", "centralized"}
        for metrics in per_method.values():
            assert set(metrics) == KEYS
            assert isinstance(metrics["conflicts"], int) and 0.0 <= metrics["success"] <= 1.0
    assert (tmp_path / "trials.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "runs.csv").read_text().count("\n") == 1 + 2 * 3 * 2


def test_conflicts_are_summed_and_the_rest_are_medians(missions) -> None:  # type: ignore[no-untyped-def]
    res = run_trials(["cross_modal"], ["centralized"], seeds=[0, 1, 2])
    runs = res.of("cross_modal", "centralized")
    agg = res.aggregate("cross_modal", "centralized")
    assert agg["conflicts"] == sum(r.conflicts for r in runs)
    assert agg["makespan_s"] == pytest.approx(sorted(r.makespan_s for r in runs)[1], abs=1e-3)


def test_the_centralized_script_sends_both_robots_to_poi_1_first(missions) -> None:  # type: ignore[no-untyped-def]
    m = missions["cross_modal"]
    events, cut = run_trial_baseline("centralized", m)
    assert not cut
    stays = presence(events, m)
    first = {r: next(loc for loc, _, _ in ss if loc.startswith("poi")) for r, ss in stays.items()}
    assert first == {"spot_ir": "poi_1", "spot_rgb": "poi_1"}  # list order, no timing model
    assert conflicts(events, m) == 2  # one robot waits at each POI while the other works there
    starts = {e["task"]: e["t"] for e in events if e["kind"] == "task_started"}
    ends = {e["task"]: e["t"] for e in events if e["kind"] == "task_done"}
    assert starts["visual_poi_1"] == pytest.approx(ends["thermal_poi_1"])  # the single-server rule holds


def test_the_decentralized_robot_moves_on_from_a_busy_poi(missions) -> None:  # type: ignore[no-untyped-def]
    m = missions["cross_modal"]
    events, _ = run_trial_baseline("decentralized", m)
    summary = summarize("d", events, World.fold(events, m))
    assert summary.tasks["done"] == len(m.tasks) and summary.tasks["duplicates"] == 0
    # both head for the nearer POI; the one that arrives second turns to the other POI at once
    rgb = [loc for loc, _, _ in presence(events, m)["spot_rgb"]]
    assert rgb[:3] == ["home", "poi_1", "poi_2"]
    assert conflicts(events, m) == 1


def test_fleet_does_not_crowd_a_poi_where_a_robot_stopped(missions) -> None:  # type: ignore[no-untyped-def]
    m = missions["cross_modal"]
    sc = load_scenario(DATA / "trials_cross_modal_offline.yaml")
    fleet = run_one("cross_modal", m, "fleet", 0, sc)
    assert fleet.success and fleet.conflicts == 0
    dec = run_one("cross_modal", m, "decentralized", 0, sc)
    assert dec.success


def test_a_robot_back_online_at_a_poi_makes_way_for_the_robot_driving_there(missions) -> None:  # type: ignore[no-untyped-def]
    # Spot-IR set off for POI 2 while Spot-RGB was offline there; Spot-RGB, back online before
    # Spot-IR arrives, used to restart its reading, and Spot-IR arrived at a taken POI. Now it
    # clears POI 2, planned from where it would wait, and goes to its reading at POI 1 first.
    m = missions["cross_modal"]
    run = run_one("cross_modal", m, "fleet", 0, load_scenario(DATA / "trials_cross_modal_back_online.yaml"))
    assert run.success and run.conflicts == 0
    rgb = [(loc, a) for loc, a, _ in presence(run.events, m)["spot_rgb"]]
    assert rgb[:3] == [("home", 0.0), ("poi_2", pytest.approx(20.9, abs=0.1)), ("poi_1", pytest.approx(82.8, abs=0.1))]


def test_disturbances_are_drawn_per_seed_and_shared_by_the_methods(missions) -> None:  # type: ignore[no-untyped-def]
    m = missions["cross_modal"]
    a, b = disturbances_for(m, 3), disturbances_for(m, 3)
    assert a == b and a != disturbances_for(m, 4)
    assert sorted(d.kind for d in a.disturbances) == ["delay", "robot_offline", "skill_failure"]
    a.check(m)
    res = run_trials(["cross_modal"], ["fleet", "centralized"], seeds=[3], disturbed=True)
    assert res.condition == "disturbances" and len(res.runs) == 2


def test_runs_are_deterministic_per_seed(missions, tmp_path) -> None:  # type: ignore[no-untyped-def]
    one = run_trials(["leapfrog"], seeds=[5], disturbed=True)
    two = run_trials(["leapfrog"], seeds=[5], disturbed=True)
    assert [r.row() for r in one.runs] == [r.row() for r in two.runs]
    paths = write_artifacts(one, tmp_path)
    assert "| leapfrog | fleet |" in paths["md"].read_text()


def test_the_leapfrog_segments_keep_their_order(missions) -> None:  # type: ignore[no-untyped-def]
    m = missions["leapfrog"]
    for kind in ("decentralized", "centralized"):
        events, _ = run_trial_baseline(kind, m, Scenario(duration_noise=0.1), seed=1)
        order = [e["task"] for e in events if e["kind"] == "task_done"]
        assert order == [t.id for t in m.tasks], kind


def test_single_server_places_come_from_the_resources(missions) -> None:  # type: ignore[no-untyped-def]
    assert single_server_places(missions["cross_modal"]) == {"poi_1", "poi_2"}
    assert single_server_places(missions["leapfrog"]) == frozenset()


@pytest.mark.parametrize("args, message", [
    (["--methods", "fleet,nope"], "unknown method 'nope'"),
    (["--trials", "moon"], "unknown trial 'moon'"),
    (["--seeds", "0"], "--seeds and --workers must be >= 1"),
    (["--scenario", str(DATA / "trials_unknown_robot.yaml")], "unknown robot 'spot_x'"),
    (["--scenario", str(DATA / "bad_noise_scenario.yaml")], "failure_rate"),
    (["--scenario", str(DATA / "trials_cross_modal_offline.yaml"), "--disturbed"], "alternatives"),
])
def test_bad_input_exits_2(tmp_path, capsys, args, message) -> None:  # type: ignore[no-untyped-def]
    rc = main(["bench", "trials", "--seeds", "1", "--out", str(tmp_path), *args])
    assert rc == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1, err


def test_a_scenario_names_the_trial_it_does_not_fit(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    rc = main(["bench", "trials", "--seeds", "1", "--trials", "leapfrog", "--out", str(tmp_path),
               "--scenario", str(DATA / "trials_cross_modal_offline.yaml")])
    assert rc == 2
    assert "trial leapfrog" in capsys.readouterr().err
    assert isinstance(TrialsResult, type)


def test_workers_change_only_the_wall_time() -> None:
    one = run_trials(["cross_modal"], seeds=[0, 1, 2], disturbed=True, workers=1)
    two = run_trials(["cross_modal"], seeds=[0, 1, 2], disturbed=True, workers=2)
    assert [r.row() for r in one.runs] == [r.row() for r in two.runs]


def test_fleet_passes_the_other_spot_at_a_distance_where_decentralized_meets_it(missions) -> None:  # type: ignore[no-untyped-def]
    # the Spots swap POIs: fleet's later drive keeps right of the other one (fleet.execution.lanes)
    res = run_trials(["cross_modal"], ["fleet", "decentralized"], seeds=range(5))
    seps = {m: [r.min_separation_m or 0.0 for r in res.runs if r.method == m] for m in ("fleet", "decentralized")}
    assert min(seps["fleet"]) > 0.0 and sorted(seps["fleet"])[2] >= 0.95  # noise can move the pass onto a ramp
    assert res.aggregate("cross_modal", "fleet")["min_separation_m"] > res.aggregate("cross_modal", "decentralized")["min_separation_m"] == 0.0
    assert all(r.conflicts == 0 for r in res.runs if r.method == "fleet")
