"""`fleet bench trials`: the paper's two hardware trials in the simulator, fleet against the baselines."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from fleet.cli.bench import bench_app, invocation
from fleet.cli.output import emit_json, out
from fleet.errors import InputError


@bench_app.command("trials")
def trials_cmd(
    ctx: typer.Context,
    seeds: Annotated[int, typer.Option("--seeds", help="Seeds 0 .. N-1 per trial and method.")] = 20,
    scenario: Annotated[Path | None, typer.Option(
        "--scenario", help="Disturbance scenario (fleet-scenario/1) for every trial instead of the drawn ones.")] = None,
    disturbed: Annotated[bool, typer.Option(
        "--disturbed", help="Draw a delay, an offline robot and a skill failure per trial and seed.")] = False,
    methods: Annotated[str, typer.Option(
        "--methods", help="Comma-separated: fleet, fleet-milp, fleet-auction, decentralized, centralized.")] =
        "fleet,decentralized,centralized",
    trials: Annotated[str, typer.Option("--trials", help="Comma-separated: cross_modal, leapfrog.")] = "cross_modal,leapfrog",
    workers: Annotated[int, typer.Option("--workers", help="Parallel worker processes.")] = 1,
    out_dir: Annotated[Path, typer.Option("--out", help="Directory for runs.csv, table.md, trials.png.")] = Path("fleet-out/trials"),
    as_json: Annotated[bool, typer.Option("--json", help="Machine-readable output on stdout.")] = False,
) -> None:
    """The paper's hardware trials (cross-modal POIs, leapfrog) over many seeds: makespan, idle,
    minimum separation, handoff latency, single-server conflicts, replans, success."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from fleet.bench.trials import (
        METHODS,
        TRIALS,
        check_scenario,
        load_trials,
        markdown_table,
        run_trials,
        write_artifacts,
    )
    from fleet.cli.output import err
    from fleet.execution import load_scenario

    if seeds < 1 or workers < 1:
        raise InputError(f"--seeds and --workers must be >= 1, got {seeds} and {workers}", field="--seeds")
    if scenario is not None and disturbed:
        raise InputError("--scenario and --disturbed are alternatives; give one", field="--scenario")
    names = tuple(m.strip() for m in methods.split(",") if m.strip())
    which = tuple(t.strip() for t in trials.split(",") if t.strip())
    for m in names:
        if m not in METHODS:
            raise InputError(f"unknown method {m!r}; choose from {', '.join(METHODS)}", field="--methods")
    for t in which:
        if t not in TRIALS:
            raise InputError(f"unknown trial {t!r}; choose from {', '.join(TRIALS)}", field="--trials")
    scen = load_scenario(scenario) if scenario is not None else None
    if scen is not None:
        check_scenario(scen, load_trials(which))  # before anything runs
    with Progress(TextColumn("trials"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  console=err, transient=as_json) as bar:
        task = bar.add_task("runs", total=None)
        res = run_trials(which, names, seeds=range(seeds), disturbed=disturbed, scenario=scen, workers=workers,
                         progress=lambda k, n: bar.update(task, completed=k, total=n))
    paths = write_artifacts(res, out_dir, invocation(ctx))
    if as_json:
        emit_json(res.to_json())
        return
    out.print(markdown_table(res), markup=False, highlight=False, soft_wrap=True)
    out.print(f"{len(res.runs)} runs; wrote {', '.join(str(p) for p in paths.values())}", markup=False,
              highlight=False, soft_wrap=True)
