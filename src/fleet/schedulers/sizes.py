"""The mission sizes `fleet solve` promises a schedule for within its time limit.

Beyond them the heuristics that give the first schedule (greedy, the auction) and the local
search's tables grow past what a time limit of seconds can hold (the scaling curve in docs/cpsat.md,
`benchmarks/scripts/scaling.py`); `fleet solve --no-size-limit` tries anyway, and the Python API does not check.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from fleet.errors import InputError
from fleet.model.mission import Mission

MAX_TASKS = 10_000
MAX_ROBOTS = 200
#: a mission file above this size is refused before it is parsed (a JSON mission of MAX_TASKS
#: tasks takes about 14 MB; parsing a YAML one takes seconds per thousand tasks)
MAX_FILE_BYTES = 16_000_000
#: a key `id` where a mapping entry begins, in block or flow style: each robot and task has one
_ID_KEY = re.compile(r"""(?:^[ \t]*(?:-[ \t]+)*|[{,][ \t]*)["']?id["']?[ \t]*:""", re.M)


def check_size(mission: Mission, source: str | None = None) -> None:
    """InputError naming the limit and the option that lifts it, for a mission beyond it."""
    check_counts(len(mission.tasks), len(mission.robots), source)


def check_document_size(data: Any, source: str | None = None) -> None:
    """check_size on a parsed mission document, before the Mission is built (building and checking
    100 000 tasks takes tens of seconds); anything malformed is left to the mission's own checks."""
    if isinstance(data, dict):
        tasks, robots = data.get("tasks"), data.get("robots")
        check_counts(len(tasks) if isinstance(tasks, list) else 0, len(robots) if isinstance(robots, list) else 0,
                     source)


def check_yaml_size(text: str, source: str | None = None) -> None:
    """check_counts before a YAML mission is parsed (PyYAML reads a few thousand tasks a second, so
    a file far beyond the sizes would take minutes to refuse): its `id` keys bound its robots and
    tasks from above."""
    ids = sum(1 for _ in _ID_KEY.finditer(text))
    if ids > MAX_TASKS + MAX_ROBOTS:
        raise InputError(
            f"{ids} entries with an id is more than fleet schedules within a time limit (at most {MAX_TASKS} "
            f"tasks and {MAX_ROBOTS} robots); --no-size-limit lifts the limit",
            source=source, field="tasks",
        )


def check_fjsp_size(path: Path) -> None:
    """check_size on an FJSP file from its header and each job's operation count, before parsing it."""
    try:
        lines = [ln.split() for ln in path.read_text(errors="replace").splitlines() if ln.split()]
        machines = int(lines[0][1])
        operations = sum(int(toks[0]) for toks in lines[1:])
    except (OSError, IndexError, ValueError):
        return  # the reader names what is wrong (a missing file, a malformed line)
    check_counts(operations, machines, str(path))


def check_counts(n: int, r: int, source: str | None = None) -> None:
    if n <= MAX_TASKS and r <= MAX_ROBOTS:
        return
    what = f"{n} tasks" if n > MAX_TASKS else f"{r} robots"
    raise InputError(
        f"{what} is more than fleet schedules within a time limit (at most {MAX_TASKS} tasks and "
        f"{MAX_ROBOTS} robots); --no-size-limit lifts the limit",
        source=source, field="tasks" if n > MAX_TASKS else "robots",
    )


def check_file_size(path: Path) -> None:
    """InputError for a mission file too large to read within a time limit, before reading it."""
    size = path.stat().st_size if path.is_file() else 0
    if size > MAX_FILE_BYTES:
        raise InputError(
            f"{size / 1e6:.0f} MB is more than fleet reads and schedules within a time limit (at most "
            f"{MAX_FILE_BYTES / 1e6:.0f} MB, {MAX_TASKS} tasks and {MAX_ROBOTS} robots); --no-size-limit lifts the limit",
            source=str(path),
        )
