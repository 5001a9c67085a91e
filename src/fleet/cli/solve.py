"""`fleet solve`, `fleet verify` and `fleet schema`."""

from __future__ import annotations

import contextlib
import json
import math
import os
import time
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from fleet.cli import app, started_as_fleet
from fleet.cli.output import TABLE_ROWS, emit_json, err, out, print_result
from fleet.errors import InputError
from fleet.model import Mission, Progress, Schedule, load_mission, load_result, mission_json_schema, read_fjsp
from fleet.model.io import mission_from_dict, parse_text, read_text
from fleet.model.schema import ScheduleSpec
from fleet.schedulers import solve as run_solver
from fleet.schedulers import solver_name
from fleet.schedulers.sizes import check_document_size, check_file_size, check_fjsp_size, check_size, check_yaml_size
from fleet.schedulers.tables import tables
from fleet.verify import verify as check


class InputFormat(StrEnum):
    auto = "auto"
    mission = "mission"
    fjsp = "fjsp"


def read_problem(path: Path, fmt: InputFormat = InputFormat.auto, size_limit: bool = False) -> Mission:
    """The mission in a file; with `size_limit`, one beyond the sizes is refused before it is built."""
    if fmt is InputFormat.fjsp or (fmt is InputFormat.auto and path.suffix.lower() == ".fjs"):
        if size_limit:
            check_fjsp_size(path)
        return read_fjsp(path)
    if size_limit and path.suffix.lower() == ".json":
        # Counting at C speed first; the mission's reader checks (and reports) anything malformed.
        with contextlib.suppress(ValueError, RecursionError, OSError):
            check_document_size(json.loads(path.read_bytes()), str(path))
    if not size_limit or path.suffix.lower() == ".json":
        return load_mission(path)
    text = read_text(path)
    check_yaml_size(text, str(path))
    data = parse_text(text, str(path))
    check_document_size(data, str(path))
    return mission_from_dict(data, source=str(path))


def _progress(p: Progress) -> None:
    err.print(f"[dim]{p.time_s:7.3f} s  {p.solver:>12}  makespan {p.makespan:.2f}  objective {p.objective:.3f}[/dim]")


def command_started() -> float:
    """When the time limit of a command begins, as a time.perf_counter() value: the start of the
    process when fleet is the process (`fleet solve ...`: interpreter start-up and imports count),
    else (main() called in-process, as the tests do) now."""
    now = time.perf_counter()
    if not started_as_fleet():
        return now
    try:  # field 22 of /proc/self/stat: start time in clock ticks after boot
        ticks = int(Path("/proc/self/stat").read_text().rsplit(")", 1)[1].split()[19])
        uptime = float(Path("/proc/uptime").read_text().split()[0])
        age = uptime - ticks / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        return now
    return now - max(0.0, min(age, 60.0))


#: seconds kept back from the solver for printing and writing the schedule and for the interpreter's
#: exit (0.1-0.6 s with OR-Tools loaded): a fixed part, per table row (at most TABLE_ROWS; rich
#: prints a row in about 0.6 ms) and per assignment for the JSON
OUTPUT_S = 0.2
OUTPUT_S_PER_ROW = 1e-3
OUTPUT_S_PER_ASSIGNMENT = 5e-5
#: greedy's cost per (task, eligible robot) pair and verifying a schedule, measured on large
#: inspection missions (benchmarks/scripts/time_limit.py): the first schedule cannot come sooner
FIRST_S_PER_PAIR = 1e-5


def _schedule_option(path: Path | None) -> Schedule | None:
    return None if path is None else load_result(path).schedule


@app.command()
def solve(
    mission: Annotated[Path, typer.Argument(help="mission file (YAML/JSON) or a standard instance")],
    solver: Annotated[str, typer.Option(help="auto, cpsat, milp, milp-highs, auction or greedy")] = "auto",
    time_limit: Annotated[float, typer.Option(help="seconds, including model building")] = 10.0,
    gap: Annotated[float, typer.Option(help="relative gap at which to stop, in [0, 1)")] = 0.0,
    threads: Annotated[int | None, typer.Option(help="solver threads (default: all cores)")] = None,
    seed: Annotated[int, typer.Option(help="random seed")] = 0,
    format: Annotated[InputFormat, typer.Option("--format", help="input format")] = InputFormat.auto,
    out_dir: Annotated[Path | None, typer.Option("--out", help="write schedule.json here")] = None,
    json_out: Annotated[bool, typer.Option("--json", help="print the schedule as JSON on stdout")] = False,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="no live progress")] = False,
    hint: Annotated[Path | None, typer.Option(help="a fleet-schedule/1 file to start from (must be feasible)")] = None,
    frozen: Annotated[
        Path | None, typer.Option(help="a fleet-schedule/1 file whose assignments are kept as they are")
    ] = None,
    size_limit: Annotated[
        bool, typer.Option("--size-limit/--no-size-limit", help="refuse missions beyond the sizes fleet schedules in time")
    ] = True,
) -> None:
    """Schedule a mission file (or an imported FJSP instance). The time limit counts from the start
    of the command: loading, solving and writing the result all fit in it."""
    started = command_started()
    if not (math.isfinite(time_limit) and time_limit > 0):  # NaN and infinity too: a limit is a promise
        raise InputError(f"must be a number of seconds > 0, got {time_limit!r}", field="--time-limit")
    if size_limit:
        check_file_size(mission)
    m = read_problem(mission, format, size_limit)
    initial = _schedule_option(hint)
    kept = _schedule_option(frozen)
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)  # before solving: an unusable --out fails fast
    callbacks = [] if (quiet or json_out) else [_progress]
    if size_limit:
        check_size(m, str(mission))
    assignments = sum(t.team_size for t in m.tasks)
    writing = OUTPUT_S + OUTPUT_S_PER_ASSIGNMENT * assignments + OUTPUT_S_PER_ROW * min(assignments, TABLE_ROWS)
    loaded = time.perf_counter() - started
    # The list schedulers' tables, built now, are the ones greedy then reuses (cached per mission).
    first = FIRST_S_PER_PAIR * sum(len(robots) for robots in tables(m).eligible.values())
    if loaded + first + writing >= time_limit and not quiet:
        err.print(f"note: loading took {loaded:.2f} s, a first schedule of {len(m.tasks)} tasks needs about "
                  f"{first:.2f} s and writing it about {writing:.2f} s: more than the {time_limit:g} s limit; the "
                  "first schedule found comes back, later than the limit", markup=False, highlight=False)
    try:
        result = run_solver(
            m, solver=solver_name(solver), time_limit=max(1e-3, time_limit - writing), gap=gap, threads=threads,
            seed=seed, callbacks=callbacks, initial_schedule=initial,
            frozen=kept.assignments if kept is not None else None, started=started,
        )
    except InputError as exc:
        # name the file the bad hint or frozen set came from
        where = {"initial_schedule": hint, "frozen": frozen}.get(exc.field or "")
        if where is not None and exc.source is None:
            raise InputError(exc.bare, source=str(where), field=exc.field) from None
        raise
    if out_dir is not None:
        result.save(out_dir / "schedule.json")
    if json_out:
        emit_json(result.to_dict())
    else:
        print_result(result)
        if out_dir is not None:
            out.print(f"wrote {out_dir / 'schedule.json'}", markup=False, highlight=False, soft_wrap=True)
    if not result.feasible:
        raise typer.Exit(1)


@app.command()
def verify(
    mission: Annotated[Path, typer.Argument(help="mission file or standard instance")],
    schedule: Annotated[Path, typer.Argument(help="a fleet-schedule/1 JSON file")],
    format: Annotated[InputFormat, typer.Option("--format", help="mission input format")] = InputFormat.auto,
    json_out: Annotated[bool, typer.Option("--json", help="print the report as JSON on stdout")] = False,
) -> None:
    """Check a schedule against a mission, independently of any solver. Exit 1 when invalid."""
    m = read_problem(mission, format)
    result = load_result(schedule)
    if result.schedule.mission and result.schedule.mission != m.name:
        err.print(
            f"note: schedule is for mission {result.schedule.mission!r}, checking against {m.name!r}",
            style="yellow", markup=False, highlight=False,
        )
    report = check(m, result)
    if json_out:
        emit_json(report.to_dict())
    elif report.ok:
        out.print(f"valid: {len(result.schedule.assignments)} assignments, makespan {result.schedule.makespan:.2f} s")
    else:
        out.print(f"[red]invalid[/red]: {len(report.violations)} violation(s)")
        for v in report.violations:
            # One line per violation, ids spelled out; ids and messages are data, not rich markup.
            ids = f"tasks={','.join(v.tasks) or '-'} robots={','.join(v.robots) or '-'}"
            out.print(f"  {v.kind:<11} {ids}  {v.message}", markup=False, highlight=False, soft_wrap=True)
    if not report.ok:
        raise typer.Exit(1)


SCHEMAS = {
    "mission": mission_json_schema,
    "schedule": lambda: ScheduleSpec.model_json_schema(),
}


@app.command()
def schema(
    name: Annotated[str, typer.Argument(help="which schema: " + ", ".join(SCHEMAS))] = "mission",
) -> None:
    """Print the JSON Schema of a file format."""
    if name not in SCHEMAS:
        raise InputError(f"unknown schema {name!r}; choose one of {', '.join(SCHEMAS)}", field="name")
    emit_json(SCHEMAS[name]())
