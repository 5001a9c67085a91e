"""`fleet demo`: the whole pipeline, offline, on the paper's cross-modal inspection trial.

Instruction + team -> offline language front-end (task graph + fitness) -> schedule -> closed-loop
execution with one delay and one perception contradiction (which adds re-inspection tasks and a
replan) -> artifacts: mission, schedule, fitness, task graph, Gantt (planned and actual), run log.
With `--transport mqtt` the run goes over VDA 5050 instead: a local Mosquitto, one simulated vehicle
process per robot (`fleet robot`), and the coordinator as their master control.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from fleet.cli import app
from fleet.cli.output import emit_json, out, print_result
from fleet.cli.plan import print_plan_tables, show_refusal, verified_label, write_plan_artifacts
from fleet.cli.run import print_summary, write_artifacts
from fleet.errors import InputError
from fleet.examples import example_path
from fleet.model import load_team
from fleet.model.schedule import Result
from fleet.schedulers import solve as run_solver
from fleet.verify import verify

if TYPE_CHECKING:  # the front-end and the execution layer are imported when the demo runs
    from fleet.execution import RunSummary, Scenario

#: the paper's own wording of the trial
DEMO_INSTRUCTION = (
    "Visually and thermally characterize both points of interest. Only one robot may analyze a point of interest at a time."
)
DEMO_TEAM = "teams/cross_modal.yaml"
DEMO_SCENARIO = "scenarios/cross_modal_demo.yaml"


@app.command()
def demo(
    out_dir: Annotated[Path, typer.Option("--out", help="where to write the artifacts")] = Path("fleet-out/demo"),
    json_out: Annotated[bool, typer.Option("--json", help="print the schedule and the run summary as JSON")] = False,
    seed: Annotated[int, typer.Option(help="random seed of the simulated run")] = 0,
    transport: Annotated[str | None, typer.Option(
        "--transport", help="mqtt: run over VDA 5050 with a local broker and one vehicle process per robot "
                            "(or mqtt://HOST:PORT: that broker)")] = None,
    speed: Annotated[float, typer.Option(help="with --transport: run time = wall time x X")] = 20.0,
) -> None:
    """Plan the cross-modal inspection trial from its instruction, execute it with disturbances and
    replanning, and write the artifacts."""
    if transport is not None and transport != "mqtt" and not transport.startswith(("mqtt://", "mqtts://")):
        raise InputError(f"expected mqtt (a local broker) or mqtt://HOST:PORT, got {transport!r}", field="transport")
    if not speed > 0:
        raise InputError(f"must be > 0, got {speed!r}", field="speed")
    from fleet.execution import load_scenario, run_mission
    from fleet.language import PartialReading, build_mission

    try:
        parsed = build_mission(DEMO_INSTRUCTION, load_team(example_path(DEMO_TEAM)))
    except PartialReading as exc:
        show_refusal(exc, json_out)
        raise
    mission = parsed.mission
    scenario = load_scenario(example_path(DEMO_SCENARIO))
    scenario.check(mission)
    result = run_solver(mission, time_limit=10.0)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = write_plan_artifacts(out_dir, parsed, result)
    (out_dir / "scenario.yaml").write_text(example_path(DEMO_SCENARIO).read_text())
    db = out_dir / "run.db"
    for stale in (db, db.with_name("run.db-wal"), db.with_name("run.db-shm")):
        stale.unlink(missing_ok=True)  # one demo run per artifact directory
    left_out: list[str] = []
    if transport is None:
        summary = run_mission(mission, scenario=scenario, seed=seed, db=db, schedule=result, actions=parsed.actions)
    else:
        summary, left_out = _over_mqtt(transport, out_dir, scenario, seed, speed, db, result)
    write_artifacts(out_dir, db, summary)
    if json_out:
        emit_json({"schedule": result.to_dict(), "run": summary.to_dict(), "artifacts": str(out_dir)})
        return
    out.print(f"[bold]instruction[/bold]: {DEMO_INSTRUCTION}")
    print_plan_tables(parsed)
    print_result(result)
    out.print(verified_label(parsed, result.feasible and verify(mission, result).ok), markup=False, highlight=False)
    if transport is None:
        out.print(f"[bold]execution[/bold] with {len(scenario.disturbances)} disturbances ({scenario.name})")
    else:
        out.print(f"[bold]execution over VDA 5050[/bold] ({transport}, one vehicle process per robot, x{speed:g}) with "
                  f"{len(scenario.disturbances) - len(left_out)} disturbances ({scenario.name}); "
                  + (f"left out, as they happen on the robots themselves: {', '.join(left_out)}" if left_out else ""))
    print_summary(summary)
    names = sorted({p.name for p in written} | {"scenario.yaml", "run.db", "events.jsonl", "summary.json",
                                                 "run_gantt.html", "run_gantt.png"} | ({"vehicles/"} if transport else set()))
    out.print(f"artifacts in {out_dir}/: {' '.join(names)}")


def _over_mqtt(transport: str, out_dir: Path, scenario: Scenario, seed: int, speed: float, db: Path,
               result: Result) -> tuple[RunSummary, list[str]]:
    """The demo's run over VDA 5050: a broker (a local Mosquitto for `mqtt`), one `fleet robot`
    process per robot (their logs in OUT/vehicles/), the coordinator as master control. The
    scenario's delays happen on the robots themselves, so they are left out; its noise and
    failure rate go to the vehicles."""
    from fleet.execution import run_mission
    from fleet.execution.remote import REMOTE_KINDS
    from fleet.model import load_mission
    from fleet.robots.vda5050.broker import LocalBroker
    from fleet.robots.vda5050.local import LocalVehicles

    mission = load_mission(out_dir / "mission.yaml")
    keep = tuple(d for d in scenario.disturbances if d.kind in REMOTE_KINDS)
    left_out = [f"{d.kind} at {d.at:g} s" for d in scenario.disturbances if d.kind not in REMOTE_KINDS]
    remote = dataclasses.replace(scenario, disturbances=keep)
    broker = LocalBroker() if transport == "mqtt" else None
    url = broker.start().url if broker is not None else transport
    try:
        with LocalVehicles(url, out_dir / "mission.yaml", mission.robot_ids, out_dir / "vehicles", seed=seed,
                           speed=speed, noise=scenario.duration_noise, failure_rate=scenario.failure_rate):
            summary = run_mission(mission, scenario=remote, seed=seed, db=db, schedule=result, transport=url, speed=speed)
    finally:
        if broker is not None:
            broker.stop()
    return summary, left_out
