"""Printing for the CLI: rich tables for people, JSON on stdout for programs."""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Iterable, Sequence
from typing import Any

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from fleet.model.schedule import Result

out = Console()
err = Console(stderr=True)


def strict_json(data: Any) -> Any:
    """`data` with every non-finite float as null: JSON has no NaN or Infinity, and a program
    reading our stdout must not choke on Python's extension."""
    if isinstance(data, float):
        return data if math.isfinite(data) else None
    if isinstance(data, dict):
        return {k: strict_json(v) for k, v in data.items()}
    if isinstance(data, list | tuple):
        return [strict_json(v) for v in data]
    return data


def emit_json(data: Any) -> None:
    sys.stdout.write(json.dumps(strict_json(data), indent=2, allow_nan=False) + "\n")
    sys.stdout.flush()


#: Table borders and padding per column, and the narrowest a folding text column gets.
_COLUMN_FRAME = 3
_TEXT_MIN = 6


class DataTable(Table):
    needed_width: int = 0  # the narrowest rendering that keeps every number whole
    records: list[list[tuple[str, str]]]  # (column, cell) per row, for the layout without a grid


def data_table(title: str, columns: Sequence[tuple[str, str]], rows: Iterable[Sequence[str]]) -> DataTable:
    """A table whose "number" and "whole" columns (numbers right-aligned, ids left) are never cut
    or wrapped: they are as wide as their widest cell, while "text" columns fold onto more lines
    instead. Cells are plain text: ids are data, so an id like "[red]" is printed, not taken for
    rich markup."""
    rows = [list(r) for r in rows]
    table = DataTable(title=escape(title))
    widths = []
    for k, (name, kind) in enumerate(columns):
        cells = [r[k] for r in rows]
        if kind in ("number", "whole"):  # the header may wrap between its words, the cells never
            width = max([*map(len, name.split()), *map(len, cells)])
            table.add_column(escape(name), justify="right" if kind == "number" else "left", min_width=width,
                             max_width=width)
        else:
            width = min(max([len(name), *map(len, cells)]), _TEXT_MIN)
            table.add_column(escape(name), overflow="fold")
        widths.append(width)
    for r in rows:
        table.add_row(*(escape(c) for c in r))
    table.needed_width = sum(widths) + _COLUMN_FRAME * len(widths) + 1
    table.records = [[(name, c) for (name, _), c in zip(columns, r, strict=True)] for r in rows]
    return table


def print_table(table: Table) -> None:
    """Print at the terminal's width. A table whose numbers cannot all fit it whole is printed as
    one line of `column value` pairs per row instead, wrapped between the pairs' words."""
    if not isinstance(table, DataTable) or table.needed_width <= out.width:
        out.print(table)
        return
    out.print(table.title or "", markup=False, highlight=False)
    for record in table.records:
        out.print("  " + "; ".join(f"{name} {cell or '-'}" for name, cell in record), markup=False, highlight=False)


def schedule_table(result: Result, title: str | None = None) -> DataTable:
    rows = []
    for robot, items in sorted(result.schedule.by_robot().items()):
        for a in items:
            travel = (f"{a.travel_s:.1f}", a.travel_from or "") if a.travel_s > 0 else ("", "")
            rows.append([robot, a.task, f"{a.start:.1f}", f"{a.end:.1f}", *travel])
    columns = [("robot", "text"), ("task", "text"), ("start", "number"), ("end", "number"), ("travel s", "number"),
               ("from", "text")]
    return data_table(title or f"{result.schedule.mission}: {result.solver} ({result.status})", columns, rows)


def summary_line(result: Result) -> str:
    """Status, makespan and objective, each with the lower bound it has and the gap to it; then
    what the objective counts (eq. 1, its terms and units) and the solver's message. The status is
    what was proven: "optimal" refers to the objective, so the makespan may still show a gap."""
    parts = [f"status {result.status}"]
    if result.makespan is not None:
        text = f"makespan {result.makespan:.2f} s"
        if result.lower_bound is not None:
            text += f" (lower bound {result.lower_bound:.2f} s"
            text += f", gap {100 * result.gap:.1f}%)" if result.gap is not None else ")"
        parts.append(text)
    if result.objective is not None:
        text = f"objective {result.objective:.3f}"
        bound = result.extra.get("objective_bound")
        if isinstance(bound, int | float):
            bound = min(float(bound), result.objective)
            gap = 0.0 if result.objective <= 0 else (result.objective - bound) / result.objective
            text += f" (lower bound {bound:.3f}, gap {100 * gap:.2f}%)"
        parts.append(text)
    parts.append(f"{result.runtime_s:.3f} s")
    made_by = result.extra.get("made_by")
    maker = made_by if isinstance(made_by, str) and made_by else result.solver
    if result.fallback_from:
        parts.append(f"made by {maker} (fallback from {result.fallback_from})")
    elif maker != result.solver:
        parts.append(f"made by {maker} ({result.solver})")
    lines = ["; ".join(parts)]
    terms = result.extra.get("objective_terms")
    if isinstance(terms, dict):
        lines.append(
            f"objective (eq. 1) = {terms['alpha']:g} x makespan {terms['makespan_s']:.2f} s"
            f" + {terms['beta']:g} x sum of the robots' last end times {terms['completion_sum_s']:.2f} s"
            f" + {terms['lambda']:g} x assignment cost {terms['assignment_cost']:.3f}"
        )
    if result.message:
        lines.append(result.message)
    return "\n".join(lines)


#: above this many assignments the terminal gets one row per robot instead of one per assignment
#: (a 2,000-row table takes a second to print and nobody reads it); --json and --out have them all
TABLE_ROWS = 200


def robot_table(result: Result) -> Table:
    table = Table(title=escape(f"{result.schedule.mission}: {result.solver} ({result.status}), "
                               f"{len(result.schedule.assignments)} assignments, one row per robot"))
    for col in ("robot", "tasks", "first start", "last end", "working s", "travelling s"):
        table.add_column(col, justify="left" if col == "robot" else "right")
    for robot, items in sorted(result.schedule.by_robot().items()):
        table.add_row(escape(robot), str(len(items)), f"{min(a.start for a in items):.1f}",
                      f"{max(a.end for a in items):.1f}", f"{sum(a.end - a.start for a in items):.1f}",
                      f"{sum(a.travel_s for a in items):.1f}")
    return table


def print_result(result: Result) -> None:
    if len(result.schedule.assignments) > TABLE_ROWS:
        out.print(robot_table(result))
        out.print("every assignment: --json or --out", markup=False, highlight=False)
    elif result.schedule.assignments:
        print_table(schedule_table(result))
    out.print(summary_line(result), markup=False, highlight=False)
