"""The README's worked example runs as written: plan the paper's trial, verify it, run it."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from fleet.cli import main
from fleet.cli.demo import DEMO_INSTRUCTION
from fleet.model import load_mission

ROOT = Path(__file__).parents[2]


def commands() -> list[list[str]]:
    text = (ROOT / "README.md").read_text()
    section = text.split("## A worked example", 1)[1].split("\n## ", 1)[0]
    lines = re.sub(r"\\\n\s*", " ", section).splitlines()
    return [shlex.split(line.split("$ fleet ", 1)[1]) for line in lines if line.startswith("$ fleet ")]


def test_the_worked_example_runs_as_written(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    cmds = commands()
    assert [c[0] for c in cmds] == ["plan", "verify", "run"]
    assert cmds[0][1] == DEMO_INSTRUCTION  # the paper's own wording, as `fleet demo` plans it
    monkeypatch.chdir(ROOT)
    for cmd in cmds:
        args = [str(tmp_path / a) if a.startswith("fleet-out/") else a for a in cmd]
        assert main(args) == 0, args
    m = load_mission(tmp_path / "fleet-out" / "pois" / "mission.yaml")
    assert sorted(t.id for t in m.tasks) == ["thermal_poi_1", "thermal_poi_2", "visual_poi_1", "visual_poi_2"]
    assert all(t.uses == (t.location,) for t in m.tasks) and dict(m.resources) == {"poi_1": 1, "poi_2": 1}
