"""The stamp of a results table: when, from which commit, on which machine, by which command."""

from __future__ import annotations

import datetime as dt
import os
import platform
import subprocess
from pathlib import Path


def commit(root: Path | None = None) -> str:
    """The checkout's short commit, with `+changes` when the tree differs from it; "unknown"
    outside a git checkout."""
    cwd = root or Path(__file__).resolve().parents[3]
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=cwd, capture_output=True, text=True,
                              timeout=10, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", "src"], cwd=cwd,
                               capture_output=True, text=True, timeout=10, check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head + ("+changes" if dirty else "")


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = " ".join(f"{x:.1f}" for x in os.getloadavg()) if hasattr(os, "getloadavg") else "n/a"
    return f"{platform.system()} {platform.machine()}, {os.cpu_count()} cores ({cpu}), load {load}"


def stamp_line(command: str, today: dt.date | None = None) -> str:
    """One line: `YYYY-MM-DD, commit abc1234, Linux x86_64, 2 cores (...), load ...: command`.
    The commit is that of the code that ran (src only: results files do not make it dirty)."""
    day = (today or dt.date.today()).isoformat()
    return f"{day}, commit {commit()}, {machine()}: `{command}`"


__all__ = ["commit", "machine", "stamp_line"]
