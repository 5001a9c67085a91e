"""`fleet bench replay`: run PARTNR's evaluator on an episode and an action trace."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from fleet.cli.bench import bench_app, invocation
from fleet.cli.output import emit_json, out
from fleet.errors import InputError


@bench_app.command("replay")
def replay_cmd(
    episode: Annotated[Path, typer.Argument(help="Episode file (fleet-episode/1; a suite needs --id).")],
    trace: Annotated[Path, typer.Argument(help="JSON Lines of {agent, skill, args, t_end}.")],
    episode_id: Annotated[str | None, typer.Option("--id", help="Episode id inside a suite.")] = None,
    quirk: Annotated[list[str] | None, typer.Option(
        "--quirk", help="Switch on a PARTNR code quirk: last-pair, string-as-set, unroll-dependency-counter.")] = None,
    merge_same_instant: Annotated[bool, typer.Option(
        "--merge-same-instant", help="Evaluate once after all calls with the same t_end.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Machine-readable output on stdout.")] = False,
) -> None:
    """Apply each call of TRACE to EPISODE, evaluate after every call, report per proposition."""
    # The benchmark's modules are imported by its commands, so the rest of the CLI starts fast.
    from fleet.bench.episodes import load_episode
    from fleet.bench.evaluation import Quirks
    from fleet.bench.replay import load_trace, replay

    try:
        quirks = Quirks.of(quirk or [])
    except ValueError as exc:
        raise InputError(str(exc), field="--quirk") from None
    ep = load_episode(episode, episode_id)
    calls = load_trace(trace)
    result = replay(ep, calls, quirks, merge_same_instant=merge_same_instant, source=str(trace))
    if as_json:
        emit_json(result.to_dict())
        return
    failed = [c for c in result.calls if not c.ok]
    out.print(f"episode {ep.episode_id}: {len(result.calls)} calls, {len(failed)} failed or skipped")
    for c in failed:
        out.print(f"  t={c.call.t_end:g} {c.call.label()}: {c.reason}", markup=False, highlight=False)
    out.print("propositions:")
    for row in result.tracker.report():
        args = ", ".join(_short(k, v) for k, v in row["args"].items() if k != "l2_threshold")
        first = "never satisfied" if row["first_satisfied_at"] is None else f"first satisfied t={row['first_satisfied_at']:g}"
        parts = [f"  [{row['index']}] {row['function_name']}({args})", first,
                 "satisfied now" if row["satisfied_now"] else "not satisfied now"]
        if row["invalidated_by_all"]:
            parts.append("invalidated by " + ", ".join(row["invalidated_by_all"]))
        if row["undone_by"] is not None:
            parts.append(f"last undone t={row['undone_at']:g} by {row['undone_by']}")
        out.print("; ".join(parts), markup=False, highlight=False, soft_wrap=True)
    out.print(f"percent complete {result.percent_complete:.3f}, success {'yes' if result.success else 'no'}")


def _short(key: str, value: object) -> str:
    """`a|b` for an any-of list of handles; groups of is_clustered as `[a|b] [c]`."""
    if isinstance(value, list) and value and all(isinstance(v, list) for v in value):
        return " ".join("[" + "|".join(map(str, g)) + "]" for g in value)
    if isinstance(value, list):
        return "|".join(map(str, value))
    return f"{key}={value}"


@bench_app.command("partnr")
def partnr_cmd(
    ctx: typer.Context,
    episodes: Annotated[Path | None, typer.Option("--episodes", help="Suite file (fleet-episode/1); default: generate --n.")] = None,
    n: Annotated[int, typer.Option("--n", help="Generated episodes when --episodes is absent.")] = 40,
    agents: Annotated[int, typer.Option("--agents", help="Agents per generated episode: 2 or 3.")] = 2,
    methods: Annotated[str, typer.Option("--methods", help="Comma-separated methods.")] =
        "fleet,fleet-milp,fleet-auction,fleet-milp-uniform,fleet-base,decentralized,centralized",
    seed: Annotated[int, typer.Option("--seed", help="Seed of generation, noise and simulation.")] = 0,
    seeds: Annotated[int, typer.Option("--seeds", help="Run seeds seed .. seed+K-1 per episode.")] = 1,
    workers: Annotated[int, typer.Option("--workers", help="Parallel worker processes.")] = 1,
    frontend: Annotated[str, typer.Option("--frontend", help="offline or llm (FLEET_LLM_BASE_URL, FLEET_LLM_API_KEY, FLEET_LLM_MODEL).")] = "offline",
    llm_timeout: Annotated[float, typer.Option("--llm-timeout", help="Seconds one LLM request may take.")] = 60.0,
    llm_budget: Annotated[float, typer.Option("--llm-budget", help="Seconds the LLM requests of one episode may take together.")] = 300.0,
    noise: Annotated[str | None, typer.Option("--noise", help="e.g. drop_edge=0.1,wrong_capability=0.1,duration_sigma=0.3")] = None,
    scenario: Annotated[Path | None, typer.Option("--scenario", help="Disturbance scenario (fleet-scenario/1).")] = None,
    out_dir: Annotated[Path, typer.Option("--out", help="Directory for episodes.csv, table.md, success.png.")] = Path("fleet-out/partnr"),
    as_json: Annotated[bool, typer.Option("--json", help="Machine-readable output on stdout.")] = False,
) -> None:
    """PARTNR-style benchmark: success and percent complete by category and method."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from fleet.bench.episodes import load_suite
    from fleet.bench.methods import METHODS
    from fleet.bench.noise import parse_noise
    from fleet.bench.runner import bound_note, check_scenario, markdown_table, run_bench, unread_note, write_artifacts
    from fleet.cli.output import err
    from fleet.execution import load_scenario

    names = tuple(m.strip() for m in methods.split(",") if m.strip())
    for m in names:
        if m not in METHODS:
            raise InputError(f"unknown method {m!r}; choose from {', '.join(METHODS)}", field="--methods")
    if frontend not in ("offline", "llm"):
        raise InputError(f"unknown front-end {frontend!r}; choose offline or llm", field="--frontend")
    if agents not in (2, 3):
        raise InputError(f"--agents must be 2 or 3, got {agents}", field="--agents")
    if n < 1 or workers < 1 or seeds < 1:
        raise InputError("--n, --workers and --seeds must be >= 1", field="--n")
    llm = None
    if frontend == "llm":
        from fleet.language import LLMConfig

        llm = LLMConfig.from_env(timeout=llm_timeout, budget_s=llm_budget)
    nz = parse_noise(noise)
    scen = load_scenario(scenario) if scenario is not None else None
    if episodes is not None:
        suite = load_suite(episodes)
    else:
        from fleet.bench.generate import generate_suite

        suite = [g.episode for g in generate_suite(n, seed=seed, n_agents=agents)]
    if scen is not None:
        check_scenario(scen, suite)  # before the first episode runs
    with Progress(TextColumn("partnr"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  console=err, transient=as_json) as bar:
        task = bar.add_task("jobs", total=len(suite) * seeds)
        res = run_bench(suite, names, seeds=range(seed, seed + seeds), workers=workers, frontend=frontend,
                        noise=nz, scenario=scen, llm=llm, progress=lambda k, _t: bar.update(task, completed=k))
    paths = write_artifacts(res, out_dir, invocation(ctx))
    if as_json:
        emit_json(res.to_json())
        return
    for m, why in res.skipped.items():
        err.print(f"skipped {m}: {why}", markup=False, highlight=False)
    out.print(markdown_table(res), markup=False, highlight=False, soft_wrap=True)
    for m in res.methods:
        bc = res.by_category(m)
        cells = ", ".join(f"{c} {v['success']:.2f}/{v['percent_complete']:.2f}" for c, v in bc.items())
        out.print(f"{m}: success/percent complete {cells}", markup=False, highlight=False, soft_wrap=True)
    out.print(unread_note(res) + bound_note(res), markup=False, highlight=False, soft_wrap=True)
    out.print(f"{len(res.outcomes)} runs in {res.wall_s:.1f} s; wrote {', '.join(str(p) for p in paths.values())}",
              markup=False, highlight=False, soft_wrap=True)


@bench_app.command("build-set")
def build_set_cmd(
    annotations: Annotated[Path, typer.Argument(help="Compact annotations (YAML list), e.g. benchmarks/data/partnr_dev/annotations.yaml.")],
    instructions: Annotated[Path | None, typer.Option(
        "--instructions", help="Folder of PARTNR's instruction templates (default: the repository's copy).")] = None,
    out_dir: Annotated[Path | None, typer.Option("--out", help="Folder for episodes.jsonl and traces/ (default: beside ANNOTATIONS).")] = None,
    check: Annotated[bool, typer.Option("--check", help="Only check that the files are up to date (exit 1 if not).")] = False,
) -> None:
    """Build an annotated PARTNR set: every episode solved by the oracle, its trace kept for replay."""
    from fleet.bench.partnr_sets import build_set, stale_files, write_set

    built = build_set(annotations, instructions)
    target = out_dir or annotations.parent
    if check:
        stale = stale_files(built, target)
        for p in stale:
            out.print(f"out of date: {p}", markup=False, highlight=False)
        if stale:
            raise typer.Exit(1)
        out.print(f"{target / 'episodes.jsonl'} is up to date ({len(built.traces)} episodes)", markup=False, highlight=False)
        return
    write_set(built, target)
    out.print(f"wrote {target / 'episodes.jsonl'} ({len(built.traces)} episodes)", markup=False, highlight=False)
