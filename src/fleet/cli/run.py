"""`fleet run`: closed-loop execution in the simulator, every event persisted, resumable."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from fleet.cli import app
from fleet.cli.output import DataTable, data_table, emit_json, err, out, print_table
from fleet.errors import InputError
from fleet.model import Mission, load_mission, load_result
from fleet.model.io import read_document
from fleet.model.scene import Scene, load_scene
from fleet.model.schedule import Schedule
from fleet.verify import verify

if TYPE_CHECKING:  # the execution layer is imported by the commands that run, so `fleet solve` starts fast
    from fleet.execution import RunSummary

DEFAULT_DB = Path("fleet-out/runs.db")


def read_target(path: Path) -> tuple[Mission, Schedule | None, dict[str, list[dict[str, Any]]], Scene | None]:
    """A mission file, or a PLAN_DIR from `fleet plan`: mission.yaml, schedule.json, and optionally
    actions.json (task -> skill calls) and world.yaml (the scene)."""
    if not path.exists():
        raise InputError("no such file or directory", source=str(path))
    if not path.is_dir():
        return load_mission(path), None, {}, None
    mission_file = next((path / n for n in ("mission.yaml", "mission.yml", "mission.json") if (path / n).is_file()), None)
    if mission_file is None:
        raise InputError("a plan directory needs mission.yaml", source=str(path))
    mission = load_mission(mission_file)
    schedule = None
    if (path / "schedule.json").is_file():
        result = load_result(path / "schedule.json")
        schedule = result.schedule if result.schedule.assignments else None
        report = verify(mission, schedule) if schedule is not None else None
        if report is not None and not report.ok:
            more = f" (and {len(report.violations) - 1} more; see fleet verify)" if len(report.violations) > 1 else ""
            raise InputError(f"not a valid plan for {mission_file.name}: {report.violations[0].message}{more}",
                             source=str(path / "schedule.json"))
    actions: dict[str, list[dict[str, Any]]] = {}
    if (path / "actions.json").is_file():
        from fleet.execution.runner import check_actions

        raw = read_document(path / "actions.json")
        if not isinstance(raw, dict):
            raise InputError("must map task ids to lists of skill calls", source=str(path / "actions.json"))
        actions = raw
        check_actions(mission, actions, source=str(path / "actions.json"))
    scene = None
    for n in ("world.yaml", "world.json"):
        if (path / n).is_file():
            scene = load_scene(path / n)
    return mission, schedule, actions, scene


def summary_table(s: RunSummary) -> DataTable:
    rows = []
    for tid in sorted(set(s.planned) | set(s.actual), key=lambda t: (s.planned.get(t, {}).get("start") or 0.0, t)):
        p, a = s.planned.get(tid), s.actual.get(tid)
        rows.append([
            tid,
            ",".join(p["robots"]) if p else "-", f"{p['start']:.1f}" if p else "-", f"{p['end']:.1f}" if p else "-",
            ",".join(a["robots"]) if a else s.impossible.get(tid, "not done"),
            f"{a['start']:.1f}" if a else "-", f"{a['end']:.1f}" if a else "-",
        ])
    # Task ids stay whole (re-inspection ids are long); the robot columns fold.
    columns = [("task", "whole"), ("planned robot", "text"), ("planned start", "number"), ("planned end", "number"),
               ("actual robot", "text"), ("actual start", "number"), ("actual end", "number")]
    return data_table(f"run {s.run_id}: planned vs actual", columns, rows)


def print_summary(s: RunSummary) -> None:
    print_table(summary_table(s))
    for r in s.replans:
        out.print(f"replan at {r['at']:.1f} s ({r['trigger']}): {r['source']}, {r['moved']} moved, {1000 * r['latency_s']:.1f} ms")
    for tid, why in s.impossible.items():
        out.print(f"[yellow]impossible[/yellow] {tid}: {why}")
    for rid, changes in s.connections.items():
        out.print(f"robot {rid}: " + ", ".join(f"{c} at {t:.1f} s" for t, c in changes))
    t = s.tasks
    out.print(
        f"{'[green]success[/green]' if s.success else '[red]not complete[/red]'}: {t['done']} done, {t['failed']} failed, "
        f"{t['impossible']} impossible, {t['duplicates']} duplicates; makespan {s.makespan:.1f} s; "
        f"{len(s.replans)} replans; {s.events} events"
    )
    out.print(separation_line(s), markup=False, highlight=False)


def separation_line(s: RunSummary) -> str:
    """`min_separation_m` in words; null is not a distance, so it is said why there is none."""
    if s.min_separation_m is None:
        return ("min separation: none measured (no two robots were away from a shared start at the same time, "
                "or their positions are unknown)")
    return f"min separation {s.min_separation_m:.2f} m"


@app.command()
def run(
    target: Annotated[list[str] | None, typer.Argument(help="MISSION file or PLAN_DIR; with --resume, optionally RUN_ID",
                                                       metavar="MISSION|PLAN_DIR [RUN_ID]", show_default=False)] = None,
    scenario: Annotated[Path | None, typer.Option("--scenario", help="fleet-scenario/1 file of disturbances")] = None,
    seed: Annotated[int, typer.Option(help="random seed of the simulation")] = 0,
    db: Annotated[Path, typer.Option("--db", help="SQLite run database")] = DEFAULT_DB,
    resume: Annotated[bool, typer.Option("--resume", help="continue RUN_ID, or the latest unfinished run")] = False,
    speed: Annotated[float | None, typer.Option(help="pace simulated time at X times wall-clock")] = None,
    solver: Annotated[str, typer.Option(help="allocator for the plan and every replan")] = "auto",
    time_limit: Annotated[float, typer.Option(help="seconds per solve")] = 2.0,
    agent: Annotated[str, typer.Option(help="deterministic or llm (FLEET_LLM_BASE_URL, FLEET_LLM_MODEL)")] = "deterministic",
    out_dir: Annotated[Path | None, typer.Option("--out", help="write summary.json and events.jsonl here")] = None,
    json_out: Annotated[bool, typer.Option("--json", help="print the run summary as JSON on stdout")] = False,
    transport: Annotated[str | None, typer.Option("--transport", help="mqtt://HOST:PORT: drive VDA 5050 vehicles behind this broker")] = None,
    manufacturer: Annotated[str, typer.Option(help="VDA 5050 manufacturer of the vehicles (with --transport)")] = "fleet",
    vda_version: Annotated[str, typer.Option("--vda-version", help="VDA 5050 version: 2.1.0 or 2.0.0 (with --transport)")] = "2.1.0",
) -> None:
    """Execute a mission closed-loop, in the simulator or on VDA 5050 vehicles (--transport), with
    disturbances and replanning."""
    from fleet.execution import load_scenario, resume_run, run_mission
    from fleet.execution.runner import find_run

    args = list(target or [])
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)  # before the run: an unusable --out fails fast
    watch = _watch if speed is not None and not json_out else None
    if resume:
        run_id = None
        if args and not Path(args[-1]).exists():
            run_id = args.pop()
        if len(args) > 1:
            raise InputError("give at most MISSION and RUN_ID", field="target")
        rid, name = find_run(db, run_id)
        if args:
            mission, *_ = read_target(Path(args[0]))
            if mission.name != name:
                raise InputError(f"run {rid} is of mission {name!r}, not {mission.name!r}", source=args[0])
        summary = resume_run(db, rid, speed=speed, agent=None if agent == "deterministic" else agent, on_event=watch)
    else:
        if len(args) != 1:
            raise InputError("give one MISSION file or PLAN_DIR", field="target")
        mission, schedule, actions, scene = read_target(Path(args[0]))
        scen = load_scenario(scenario) if scenario is not None else None
        if scen is not None:
            scen.check(mission)
        db.parent.mkdir(parents=True, exist_ok=True)
        if transport is not None and (actions or scene is not None or agent != "deterministic"):
            raise InputError("--transport runs whole tasks on the vehicles: no actions.json, world.yaml or --agent llm",
                             field="transport")
        summary = run_mission(mission, scenario=scen, seed=seed, db=db, speed=speed, solver=solver,
                              time_limit=time_limit, actions=actions, world=scene, schedule=schedule, agent=agent,
                              on_event=watch, transport=transport, manufacturer=manufacturer, vda_version=vda_version)
    if out_dir is not None:
        write_artifacts(out_dir, db, summary)
    if json_out:
        emit_json(summary.to_dict())
    else:
        print_summary(summary)
    if not summary.success:
        raise typer.Exit(1)


QUIET_KINDS = frozenset({"skill_started", "skill_finished", "task_released", "message", "robot_state"})


def _watch(ev: dict[str, Any]) -> None:
    """Live lines on stderr for a paced run (the summary still goes to stdout at the end)."""
    if ev["kind"] in QUIET_KINDS:
        return
    who = " ".join(x for x in (ev.get("robot"), ev.get("task")) if x)
    extra = ""
    if ev["kind"] == "replan":
        extra = f" ({ev['data'].get('trigger')}: {ev['data'].get('source')}, {len(ev['data'].get('moved') or [])} moved)"
    elif ev["kind"] in ("task_failed", "task_impossible"):
        extra = f" ({ev['data'].get('reason')})"
    elif ev["kind"] == "stale_report":
        extra = f" ({ev['data'].get('why')})"
    err.print(f"[dim]{ev['t']:9.1f} s[/dim]  {ev['kind']:<24} {who}{extra}")


def write_artifacts(out_dir: Path, db: Path, summary: RunSummary) -> None:
    """summary.json, events.jsonl and the planned-against-actual Gantt (run_gantt.html/png)."""
    from fleet.execution import EventLog, load_run
    from fleet.viz.gantt import write_run_gantt

    out_dir.mkdir(parents=True, exist_ok=True)
    run = summary.to_dict()
    (out_dir / "summary.json").write_text(json.dumps(run, indent=2) + "\n")
    with EventLog(db) as log, (out_dir / "events.jsonl").open("w") as fh:
        for ev in log.events(summary.run_id):
            fh.write(json.dumps(ev) + "\n")
    mission, _, _ = load_run(db, summary.run_id)  # the run's own mission, also after a resume
    write_run_gantt(mission, run, out_dir)
