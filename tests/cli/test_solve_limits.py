"""`fleet solve` keeps its time limit from the start of the command and refuses sizes it cannot
schedule in time, naming the limit and the option that lifts it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from fleet.cli import main
from fleet.cli.output import summary_line
from fleet.model import load_mission
from fleet.schedulers import solve
from fleet.verify import verify
from tests.conftest import DATA, EXAMPLES

POIS = EXAMPLES / "cross_modal_pois.yaml"
TOO_MANY = DATA / "solve" / "too_many_robots.yaml"


def test_a_mission_beyond_the_size_limit_exits_2_naming_the_limit_and_the_option(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["solve", str(TOO_MANY), "-q"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert str(TOO_MANY) in err and "robots" in err and "at most 10000 tasks and 200 robots" in err
    assert "--no-size-limit" in err


def test_no_size_limit_schedules_it_anyway(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", str(TOO_MANY), "--time-limit", "2", "--no-size-limit", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["status"] in ("optimal", "feasible") and len(data["assignments"]) == 1


def test_the_limit_counts_what_came_before_the_solver() -> None:
    # A caller that spent the whole limit before solve() (loading, say) gets greedy's schedule at once.
    import time

    m = load_mission(POIS)
    res = solve(m, solver="auto", time_limit=1.0, started=time.perf_counter() - 5.0)
    assert res.feasible and verify(m, res).ok
    assert res.solver == "greedy" and res.fallback_from == "cpsat"
    assert res.runtime_s >= 5.0  # counted from `started`
    assert "no time left for cpsat" in res.message


def test_summary_says_what_is_proven_and_what_the_objective_counts() -> None:
    m = load_mission(POIS)
    res = solve(m, solver="cpsat", time_limit=5.0, threads=2)
    text = summary_line(res)
    first, terms = text.splitlines()[:2]
    assert first.startswith(f"status {res.status}; makespan {res.makespan:.2f} s (lower bound ")
    assert f"objective {res.objective:.3f}" in first
    assert terms.startswith("objective (eq. 1) = 1 x makespan") and "assignment cost" in terms
    bound = res.extra.get("objective_bound")
    if res.status.value == "optimal":
        # proven: the objective's bound is within the rounding the message states, never a 30% "gap"
        assert bound is not None and res.objective is not None and res.objective - bound <= 0.01 * res.objective
        assert "gap 0." in first.split("objective")[1]


def test_a_file_too_large_to_read_in_time_is_refused_before_parsing(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from fleet.schedulers import sizes

    monkeypatch.setattr(sizes, "MAX_FILE_BYTES", 100)  # the example is a few kB
    assert main(["solve", str(POIS), "-q"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(POIS) in err and "--no-size-limit" in err and "MB" in err


def test_a_limit_too_short_for_the_first_schedule_is_said_before_solving(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # 3 000 tasks x 8 robots: greedy alone needs more than 0.05 s, so the note comes first and the
    # schedule still comes back, verified.
    from fleet.bench.missions import inspection
    from fleet.model.io import mission_to_dict

    path = tmp_path / "inspection_3000.json"
    path.write_text(json.dumps(mission_to_dict(inspection(3000, 8))))
    assert main(["solve", str(path), "--time-limit", "0.05", "--json"]) == 0
    captured = capsys.readouterr()
    assert "a first schedule of 3000 tasks needs about" in captured.err
    assert "later than the limit" in captured.err
    data = json.loads(captured.out)
    assert data["solver"] == "greedy" and len(data["assignments"]) == 3000
