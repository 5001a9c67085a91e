"""`fleet solve`, `fleet verify` and `fleet schema` through the CLI entry point."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from fleet.cli import main
from fleet.model import load_mission, load_result
from fleet.verify import verify
from tests.conftest import DATA, EXAMPLES

POIS = EXAMPLES / "cross_modal_pois.yaml"
SCHEDULE_KEYS = {"format", "mission", "solver", "status", "objective", "makespan", "lower_bound", "gap",
                 "runtime_s", "fallback_from", "assignments"}


def test_solve_json_prints_only_the_schedule(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", str(POIS), "--json"]) == 0
    cap = capsys.readouterr()
    data = json.loads(cap.out)  # nothing but JSON on stdout
    assert set(data) >= SCHEDULE_KEYS
    assert (data["format"], data["mission"]) == ("fleet-schedule/1", "cross-modal-pois")
    # "auto" reports the back-end whose schedule it kept: CP-SAT improves on greedy's first incumbent here.
    assert data["solver"] == "cpsat" and data["status"] in ("optimal", "feasible")
    assert data["makespan"] == max(a["end"] for a in data["assignments"])
    assert sorted(a["task"] for a in data["assignments"]) == sorted(load_mission(POIS).task_ids)
    assert cap.err == ""  # --json turns the live progress off


def test_solve_writes_a_schedule_that_verifies(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run"
    assert main(["solve", str(POIS), "--out", str(out), "--solver", "greedy", "--time-limit", "5"]) == 0
    cap = capsys.readouterr()
    assert "spot_ir" in cap.out and "thermal_poi_1" in cap.out  # the schedule table
    assert "status feasible" in cap.out and f"wrote {out / 'schedule.json'}" in cap.out
    assert "greedy" in cap.err and "makespan" in cap.err  # progress goes to stderr
    result = load_result(out / "schedule.json")
    assert verify(load_mission(POIS), result).ok
    assert main(["verify", str(POIS), str(out / "schedule.json")]) == 0
    assert capsys.readouterr().out.startswith("valid: 6 assignments, makespan")


def test_solve_accepts_json_missions(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from fleet.model import save_mission

    path = tmp_path / "pois.json"
    save_mission(load_mission(POIS), path)
    assert main(["solve", str(path), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["mission"] == "cross-modal-pois"


@pytest.mark.parametrize(
    ("args", "piece"),
    [
        (["--solver", "quantum"], "unknown solver 'quantum'"),
        (["--time-limit", "0"], "--time-limit: must be a number of seconds > 0, got 0.0"),
        (["--time-limit", "-1"], "--time-limit: must be a number of seconds > 0, got -1.0"),
        (["--time-limit", "nan"], "--time-limit: must be a number of seconds > 0, got nan"),
        (["--time-limit", "inf"], "--time-limit: must be a number of seconds > 0, got inf"),
        (["--gap", "1.5"], "gap: gap must be in [0, 1)"),
        (["--threads", "0"], "threads: threads must be >= 1"),
    ],
)
def test_bad_solve_options_exit_2(args: list[str], piece: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", str(POIS), "-q", *args]) == 2
    err = capsys.readouterr().err
    assert piece in err and "Traceback" not in err and err.count("\n") == 1


def test_usage_errors_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["verify", str(POIS)]) == 2  # missing SCHEDULE argument
    assert main(["solve", str(POIS), "--time-limit", "soon"]) == 2
    assert main([]) in (0, 2)  # bare `fleet` shows help, never a traceback
    assert "Traceback" not in capsys.readouterr().err


def test_unschedulable_mission_exits_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "late.yaml"
    path.write_text("robots: [{id: r}]\ntasks:\n  - {id: slow, duration: 10, window: [0, 5]}\n")
    assert main(["solve", str(path), "--json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["status"] == "unknown" and data["assignments"] == []
    assert "slow" in data["message"] and "deadline 5" in data["message"]


def test_verify_json_report(capsys: pytest.CaptureFixture[str]) -> None:
    mission, sched = DATA / "verify" / "travel.yaml", DATA / "verify" / "travel_between.json"
    assert main(["verify", str(mission), str(sched), "--json"]) == 1
    cap = capsys.readouterr()
    report = json.loads(cap.out)
    assert report["valid"] is False
    assert report["violations"] == [{
        "kind": "travel",
        "message": "robot 'r' needs 8.000 s from task 'at_p' at 'p' to 'q' for task 'at_q', has 4.000 s idle",
        "tasks": ["at_p", "at_q"],
        "robots": ["r"],
    }]


def test_verify_notes_a_mission_name_mismatch_on_stderr(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    sched = json.loads((DATA / "verify" / "basic_valid.json").read_text())
    sched["mission"] = "[other]"
    path = tmp_path / "s.json"
    path.write_text(json.dumps(sched))
    assert main(["verify", str(DATA / "verify" / "basic.yaml"), str(path)]) == 0
    cap = capsys.readouterr()
    assert "schedule is for mission '[other]', checking against 'verify-basic'" in cap.err
    assert cap.out.startswith("valid: 6 assignments")


def test_verify_output_does_not_eat_ids_that_look_like_markup(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    mission = tmp_path / "m.yaml"
    mission.write_text("robots: [{id: bold}]\ntasks:\n  - {id: '[red]', duration: 2}\n  - {id: b, duration: 2}\n")
    sched = tmp_path / "s.json"
    sched.write_text(json.dumps({"assignments": [
        {"task": "[red]", "robot": "bold", "start": 0, "end": 2},
        {"task": "b", "robot": "bold", "start": 1, "end": 3},
    ]}))
    assert main(["verify", str(mission), str(sched)]) == 1
    out = capsys.readouterr().out
    assert "overlap     tasks=[red],b robots=bold  robot 'bold' runs '[red]' [0, 2] and 'b' [1, 3] at once" in out


def test_schedule_table_prints_ids_that_look_like_markup(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    mission = tmp_path / "m.yaml"
    mission.write_text("name: '[b]odd'\nrobots: [{id: '[bold]'}]\ntasks:\n  - {id: '[red]', duration: 2}\n")
    assert main(["solve", str(mission), "-q", "--solver", "greedy"]) == 0
    out = capsys.readouterr().out
    assert "[b]odd: greedy (feasible)" in out and "[bold]" in out and "[red]" in out
