"""Missions beyond the sizes `fleet solve` schedules within a time limit: one line naming the limit
and the option that lifts it, exit 2, before the mission is built (building 100 000 tasks alone
takes tens of seconds); bad time limits exit 2 too."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from fleet.cli import main
from fleet.cli import solve as cli_solve
from fleet.errors import InputError
from fleet.model import read_fjsp
from fleet.schedulers import solve
from tests.conftest import DATA, KACEM

ROBOTS_1000 = DATA / "schedulers" / "robots_1000.fjs"


def _refused(path: Path, what: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", str(path), "--time-limit", "5", "-q"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err and str(path) in err
    assert what in err and "at most 10000 tasks and 200 robots" in err and "--no-size-limit" in err


def _not_built(monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("the mission was built before its size was checked")

    for name in ("read_fjsp", "load_mission", "mission_from_dict"):
        monkeypatch.setattr(cli_solve, name, refuse)


def test_an_fjsp_file_of_100k_operations_is_refused_before_it_is_built(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "ops_100k.fjs"  # 1000 jobs of 100 operations on 5 machines (0.6 MB)
    jobs = ["100 " + " ".join(f"1 {1 + (o + j) % 5} {1 + o % 9}" for o in range(100)) for j in range(1000)]
    path.write_text("1000 5 1\n" + "\n".join(jobs) + "\n")
    _not_built(monkeypatch)
    _refused(path, "100000 tasks", capsys)


def test_a_json_mission_of_100k_tasks_is_refused_before_it_is_built(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "tasks_100k.json"  # 5 MB: below the file-size limit
    path.write_text(json.dumps({"name": "big", "robots": [{"id": "r", "capabilities": ["x"]}],
                                "tasks": [{"id": f"t{i}", "duration": 1, "requires": ["x"]} for i in range(100_000)]}))
    _not_built(monkeypatch)
    _refused(path, "100000 tasks", capsys)


@pytest.mark.parametrize("style", ["block", "flow"])
def test_a_yaml_mission_of_60k_tasks_is_refused_before_it_is_parsed(
    style: str, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # PyYAML would take about half a minute to read it; the id keys are counted first.
    path = tmp_path / f"tasks_60k_{style}.yaml"
    if style == "block":
        tasks = "".join(f"  - id: t{i}\n    duration: 1\n    requires: [x]\n" for i in range(60_000))
    else:
        tasks = "  [" + ", ".join(f"{{id: t{i}, duration: 1, requires: [x]}}" for i in range(60_000)) + "]\n"
    path.write_text("name: big\nrobots:\n  - {id: r, capabilities: [x]}\ntasks:\n" + tasks)

    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("the YAML was parsed before its size was checked")

    monkeypatch.setattr(cli_solve, "parse_text", refuse)
    _not_built(monkeypatch)
    assert main(["solve", str(path), "--time-limit", "5", "-q"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(path) in err and "60001 entries with an id" in err
    assert "at most 10000 tasks and 200 robots" in err and "--no-size-limit" in err


def test_a_yaml_mission_within_the_sizes_is_not_refused_by_the_id_count(tmp_path: Path) -> None:
    # Only keys that begin an entry are counted, not an "id:" inside a text.
    path = tmp_path / "ids_in_text.yaml"
    path.write_text("name: m\nrobots:\n  - {id: r, capabilities: [x]}\ntasks:\n"
                    + "".join(f"  - {{id: t{i}, duration: 1, requires: [x], description: 'see id: {i}'}}\n" for i in range(50)))
    assert main(["solve", str(path), "--time-limit", "5", "-q"]) == 0


def test_an_fjsp_file_of_1000_machines_is_refused_and_no_size_limit_schedules_it(
    capsys: pytest.CaptureFixture[str],
) -> None:
    _refused(ROBOTS_1000, "1000 robots", capsys)
    assert len(read_fjsp(ROBOTS_1000).robots) == 1000
    assert main(["solve", str(ROBOTS_1000), "--time-limit", "2", "--no-size-limit", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["status"] in ("optimal", "feasible") and len(data["assignments"]) == 6


def test_a_malformed_fjsp_file_is_left_to_the_parser(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bad.fjs"
    path.write_text("2 x\n")
    assert main(["solve", str(path), "-q"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "line 1" in err and "--no-size-limit" not in err


@pytest.mark.parametrize("limit", ["0", "-1", "nan", "inf"])
def test_a_time_limit_that_is_not_a_positive_number_exits_2(limit: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", str(KACEM / "Kacem1.fjs"), "--time-limit", limit, "-q"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--time-limit" in err and "Traceback" not in err


@pytest.mark.parametrize("limit", [0.0, -1.0, math.nan, math.inf])
def test_solve_refuses_a_time_limit_that_is_not_a_positive_number(limit: float) -> None:
    with pytest.raises(InputError, match="time"):
        solve(read_fjsp(KACEM / "Kacem1.fjs"), solver="cpsat", time_limit=limit)


def test_a_missing_fjsp_file_is_left_to_the_reader(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "missing.fjs"
    assert main(["solve", str(path), "-q"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no such file" in err and "Traceback" not in err
