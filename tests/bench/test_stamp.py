"""The stamp of a results folder names the command as a user types it."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from fleet.cli import app


@pytest.mark.parametrize("prog", ["fleet", "python -m fleet"])
def test_the_stamp_writes_fleet_whatever_the_program_was_called(prog: str, tmp_path: Path) -> None:
    out = tmp_path / "trials"
    res = CliRunner().invoke(app, ["bench", "trials", "--seeds", "1", "--trials", "leapfrog", "--methods",
                                   "centralized", "--out", str(out)], prog_name=prog)
    assert res.exit_code == 0, res.output
    stamp = (out / "stamp.txt").read_text()
    assert f"`fleet bench trials --seeds 1 --methods centralized --trials leapfrog --out {out}`" in stamp
    assert "-m fleet" not in stamp
