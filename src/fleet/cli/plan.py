"""`fleet plan`: instruction + team (+ world) -> mission (task graph + fitness) -> schedule."""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
import yaml

from fleet.cli import app
from fleet.cli.output import DataTable, data_table, emit_json, err, out, print_result, print_table
from fleet.errors import InputError
from fleet.model import Result, load_team, mission_to_dict, save_mission
from fleet.model.scene import Scene, load_scene
from fleet.schedulers import solve as run_solver
from fleet.schedulers import solver_name
from fleet.verify import verify

if TYPE_CHECKING:  # the front-end is imported by the command that runs it, so `fleet solve` starts fast
    from fleet.language import Parsed, PartialReading


def write_plan_artifacts(out_dir: Path, parsed: Parsed, result: Result, world: Scene | None = None) -> list[Path]:
    """Write mission.yaml, schedule.json, fitness.csv, task_graph.json, actions.json (and world.yaml
    with a world) — a PLAN_DIR that `fleet run` executes — plus the pictures of `fleet.viz`."""
    from fleet.viz import write_artifacts

    out_dir.mkdir(parents=True, exist_ok=True)
    m = parsed.mission
    paths = [out_dir / "mission.yaml", out_dir / "schedule.json", out_dir / "fitness.csv", out_dir / "task_graph.json"]
    save_mission(m, paths[0])
    result.save(paths[1])
    with paths[2].open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["robot", *m.task_ids])
        for r in m.robots:
            w.writerow([r.id, *(f"{m.fitness_score(r.id, t):.4f}" for t in m.task_ids)])
    paths[3].write_text(json.dumps({
        "tasks": list(parsed.task_graph), "actions": parsed.actions, "unparsed": list(parsed.unparsed),
        "warnings": list(parsed.warnings), "usage": parsed.usage,
    }, indent=2) + "\n")
    paths.append(out_dir / "actions.json")
    paths[-1].write_text(json.dumps(parsed.actions, indent=2) + "\n")
    if world is not None:
        paths.append(out_dir / "world.yaml")
        paths[-1].write_text(yaml.safe_dump(world.to_dict(), sort_keys=False))
    paths.extend(write_artifacts(out_dir, parsed.mission, result))
    return paths


def graph_table(parsed: Parsed) -> DataTable:
    m = parsed.mission
    rows = []
    for task in m.tasks:
        d = f"{task.duration:.1f}" if task.duration is not None else ", ".join(f"{r} {v:.1f}" for r, v in task.durations.items())
        uses = ", ".join(f"{u} (capacity {m.resources[u]})" for u in task.uses)
        rows.append([task.id, ", ".join(sorted(task.requires)), task.location or "", ", ".join(task.after), uses, d])
    numeric = all(t.duration is not None for t in m.tasks)  # else per-robot durations: text
    columns = [("task", "text"), ("requires", "text"), ("location", "text"), ("after", "text"), ("resources", "text"),
               ("duration s", "number" if numeric else "text")]
    return data_table("task graph", columns, rows)


def fitness_tables(parsed: Parsed, robots_per_table: int = 6) -> list[DataTable]:
    """Fitness with a row per task (tasks outnumber robots); a large team is split over tables."""
    m = parsed.mission
    ids = list(m.robot_ids)
    groups = [ids[i:i + robots_per_table] for i in range(0, len(ids), robots_per_table)] or [[]]
    return [
        data_table("fitness" if len(groups) == 1 else f"fitness ({k + 1}/{len(groups)})",
                   [("task", "text"), *((r, "number") for r in group)],
                   [[tid, *(f"{m.fitness_score(r, tid):.2f}" for r in group)] for tid in m.task_ids])
        for k, group in enumerate(groups)
    ]


def print_plan_tables(parsed: Parsed) -> None:
    print_table(graph_table(parsed))
    for t in fitness_tables(parsed):
        print_table(t)


def verified_label(parsed: Parsed, ok: bool) -> str:
    """"verified" says against what: the whole instruction, or only what was understood."""
    if not ok:
        return "NOT verified: the schedule breaks the mission (fleet verify lists why)"
    if parsed.unparsed:
        return ("verified against what was understood only; not understood: "
                + "; ".join(repr(s) for s in parsed.unparsed))
    return "verified against the whole instruction"


def show_refusal(exc: PartialReading, json_out: bool) -> None:
    """With --json, the refusal as JSON on stdout (what was understood, the unread spans,
    suggestions); `fleet.cli.main` prints the error line and the same for people on stderr."""
    if json_out:
        emit_json({"error": str(exc), **exc.details()})


@app.command()
def plan(
    instruction: Annotated[str, typer.Argument(help="the mission in words")],
    team: Annotated[Path, typer.Option("--team", help="TEAM file: a mission without tasks")],
    world: Annotated[Path | None, typer.Option("--world", help="WORLD file: a scene (rooms, furniture, objects)")] = None,
    frontend: Annotated[str, typer.Option(help="offline or llm")] = "offline",
    solver: Annotated[str, typer.Option(help="scheduler back-end")] = "auto",
    time_limit: Annotated[float, typer.Option(help="solver seconds")] = 10.0,
    out_dir: Annotated[Path, typer.Option("--out", help="artifact directory")] = Path("fleet-out/plan"),
    allow_partial: Annotated[bool, typer.Option("--allow-partial", help="plan what was understood when a span is not (default: refuse, exit 2)")] = False,
    base_url: Annotated[str | None, typer.Option("--base-url", help="OpenAI-compatible endpoint (FLEET_LLM_BASE_URL)")] = None,
    api_key: Annotated[str | None, typer.Option("--api-key", help="API key (FLEET_LLM_API_KEY)")] = None,
    model: Annotated[str | None, typer.Option("--model", help="model name (FLEET_LLM_MODEL)")] = None,
    cache: Annotated[Path | None, typer.Option("--cache", help="directory for the LLM response cache")] = None,
    llm_timeout: Annotated[float, typer.Option("--llm-timeout", help="seconds one LLM request may take")] = 60.0,
    llm_budget: Annotated[float, typer.Option("--llm-budget", help="seconds all LLM requests may take together")] = 300.0,
    llm_max_tokens: Annotated[int | None, typer.Option("--llm-max-tokens", help="cap on the tokens of one LLM reply")] = None,
    json_out: Annotated[bool, typer.Option("--json", help="print {mission, schedule, unparsed, warnings, usage}")] = False,
) -> None:
    """Plan an instruction for a team: task graph, fitness, schedule and artifacts."""
    from fleet.language import LLMConfig, PartialReading, build_mission

    if frontend not in ("offline", "llm"):
        raise InputError(f"unknown frontend {frontend!r}; choose offline or llm", field="--frontend")
    team_m = load_team(team)
    scene: Scene | None = load_scene(world) if world is not None else None
    llm = None
    if frontend == "llm":
        llm = LLMConfig.from_env(base_url=base_url, api_key=api_key, model=model, cache_dir=str(cache) if cache else None,
                                 timeout=llm_timeout, budget_s=llm_budget, max_tokens=llm_max_tokens)
    try:
        parsed = build_mission(instruction, team_m, scene, frontend=frontend, llm=llm, allow_partial=allow_partial)
    except PartialReading as exc:
        show_refusal(exc, json_out)
        raise
    if not parsed.mission.tasks:
        raise InputError("no task could be read from the instruction"
                         + (f"; not understood: {'; '.join(parsed.unparsed)}" if parsed.unparsed else ""), field="instruction")
    result = run_solver(parsed.mission, solver=solver_name(solver), time_limit=time_limit)
    write_plan_artifacts(out_dir, parsed, result, scene)
    if json_out:
        data: dict[str, Any] = {"mission": mission_to_dict(parsed.mission), "schedule": result.to_dict(),
                                "unparsed": list(parsed.unparsed), "warnings": list(parsed.warnings), "usage": parsed.usage,
                                "verified": verified_label(parsed, result.feasible and verify(parsed.mission, result).ok)}
        emit_json(data)
    else:
        print_plan_tables(parsed)
        print_result(result)
        if result.feasible:
            out.print(verified_label(parsed, verify(parsed.mission, result).ok), markup=False, highlight=False)
        for s in parsed.unparsed:
            err.print(f"not understood (planned without it): {s}", markup=False, highlight=False)
        for w in parsed.warnings:
            err.print(f"[dim]warning: {w}[/dim]")
        out.print(f"artifacts in {out_dir}/")
    if not result.feasible:
        raise typer.Exit(1)
