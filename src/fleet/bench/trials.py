"""`fleet bench trials`: the paper's two hardware trials in the simulator, fleet against the baselines.

The trials are the shipped example missions `cross_modal_pois.yaml` (Spot-IR and Spot-RGB, two
points of interest that each need a thermal and a visual reading, one robot at a POI at a time)
and `leapfrog.yaml` (two robots advance down a lane in alternating 3 m segments). Every method
runs every trial over many seeds, with timing noise only or with disturbances:

- `fleet`: the closed-loop simulator (`fleet.execution.run_mission`) with its scheduler (`auto`;
  `fleet-milp`, `fleet-auction` pick the back-end), replanning on its triggers;
- `decentralized`, `centralized`: `fleet.bench.trial_baselines`.

Without a scenario a seed only draws timing noise (`NOMINAL_NOISE`). `disturbed=True` draws, per
trial and seed, a scenario of the same kinds as the PARTNR suite (`disturbances_for`); a scenario
file replaces both. All methods are measured from their event log by the same code: makespan,
idle time per robot, minimum separation and handoff latency from
`fleet.execution.summary.summarize`, conflicts (two robots at one single-server place at once)
from `trial_baselines.conflicts`, replans from the log.
"""

from __future__ import annotations

import csv
import multiprocessing as mp
import random
import statistics
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fleet.bench.trial_baselines import conflicts, run_trial_baseline
from fleet.errors import InputError
from fleet.execution.scenario import Disturbance, Scenario
from fleet.model.mission import Mission

TRIALS = {"cross_modal": "cross_modal_pois.yaml", "leapfrog": "leapfrog.yaml"}
METHODS = {"fleet": "auto", "fleet-milp": "milp", "fleet-auction": "auction", "decentralized": None, "centralized": None}
DEFAULT_METHODS = ("fleet", "decentralized", "centralized")
NOMINAL_NOISE = 0.1  # relative standard deviation of every duration, with or without disturbances
METRICS = ("makespan_s", "idle_s", "min_separation_m", "handoff_latency_s", "conflicts", "replans", "success")


def load_trials(names: Iterable[str] = TRIALS) -> dict[str, Mission]:
    from fleet.examples import example_path
    from fleet.model.io import load_mission

    out = {}
    for n in names:
        if n not in TRIALS:
            raise InputError(f"unknown trial {n!r}; choose from {', '.join(TRIALS)}", field="--trials")
        out[n] = load_mission(example_path(TRIALS[n]))
    return out


def horizon(mission: Mission) -> float:
    """The greedy plan's makespan: the time scale the drawn disturbances are placed on."""
    from fleet.schedulers import solve

    return max(1.0, solve(mission, solver="greedy").makespan or 0.0)


def disturbances_for(mission: Mission, seed: int) -> Scenario:
    """A seeded rough run, the same for every method: 20% timing noise, one robot delayed for
    15-35% of the horizon, one robot offline for 10-30% of it, and a skill failure (the work a robot
    is doing then fails, or its next work), each at a random time within the horizon."""
    rng = random.Random(f"trial-disturbances:{mission.name}:{seed}")
    h = horizon(mission)
    robots = list(mission.robot_ids)
    ds = [Disturbance(round(rng.uniform(0.1, 0.5) * h, 3), "delay", robot=rng.choice(robots),
                      duration=round(rng.uniform(0.15, 0.35) * h, 3)),
          Disturbance(round(rng.uniform(0.2, 0.6) * h, 3), "robot_offline", robot=rng.choice(robots),
                      duration=round(rng.uniform(0.1, 0.3) * h, 3))]
    ds.append(Disturbance(round(rng.uniform(0.05, 0.9) * h, 3), "skill_failure", robot=rng.choice(robots)))
    return Scenario(name=f"trial-rough-{seed}", duration_noise=0.2, disturbances=tuple(sorted(ds, key=lambda d: d.at)))


@dataclass
class TrialRun:
    trial: str
    method: str
    seed: int
    success: bool
    makespan_s: float
    idle_s: float
    min_separation_m: float | None
    handoff_latency_s: float | None
    conflicts: int
    replans: int
    error: str = ""
    events: list[dict[str, Any]] = field(default_factory=list, repr=False)

    def row(self) -> dict[str, Any]:
        return {"trial": self.trial, "method": self.method, "seed": self.seed, "success": int(self.success),
                "makespan_s": round(self.makespan_s, 3), "idle_s": round(self.idle_s, 3),
                "min_separation_m": "" if self.min_separation_m is None else round(self.min_separation_m, 3),
                "handoff_latency_s": "" if self.handoff_latency_s is None else round(self.handoff_latency_s, 3),
                "conflicts": self.conflicts, "replans": self.replans, "error": self.error}


def run_one(trial: str, mission: Mission, method: str, seed: int, scenario: Scenario) -> TrialRun:
    from fleet.execution import run_mission
    from fleet.execution.summary import summarize
    from fleet.execution.world import World

    events: list[dict[str, Any]] = []
    error = ""
    solver = METHODS[method]
    if solver is not None:
        summary = run_mission(mission, scenario=scenario, seed=seed, solver=solver, on_event=events.append)
    else:
        events, error = run_trial_baseline(method, mission, scenario, seed)
        summary = summarize(f"{method}-{seed}", events, World.fold(events, mission))
    done = summary.tasks.get("done", 0)
    success = done == len(mission.tasks) and summary.tasks.get("duplicates", 0) == 0 and not error
    idle = statistics.fmean(summary.idle_s.values()) if summary.idle_s else 0.0
    return TrialRun(trial, method, seed, success, summary.makespan, idle, summary.min_separation_m,
                    summary.handoff_latency_s, conflicts(events, mission), len(summary.replans), error, events)


@dataclass
class TrialsResult:
    runs: list[TrialRun]
    trials: tuple[str, ...]
    methods: tuple[str, ...]
    seeds: tuple[int, ...]
    condition: str  # "timing noise", "disturbances" or the scenario file

    def of(self, trial: str, method: str) -> list[TrialRun]:
        return [r for r in self.runs if r.trial == trial and r.method == method]

    def aggregate(self, trial: str, method: str) -> dict[str, Any]:
        """Medians over seeds (time metrics over the seeds that succeeded), conflicts summed over
        all seeds, success as the fraction of seeds."""
        runs = self.of(trial, method)
        ok = [r for r in runs if r.success]

        def med(vals: Sequence[float | None]) -> float | None:
            xs = [v for v in vals if v is not None]
            return None if not xs else round(float(statistics.median(xs)), 3)

        return {"makespan_s": med([r.makespan_s for r in ok]), "idle_s": med([r.idle_s for r in ok]),
                "min_separation_m": med([r.min_separation_m for r in runs]),
                "handoff_latency_s": med([r.handoff_latency_s for r in ok]),
                "conflicts": sum(r.conflicts for r in runs), "replans": med([r.replans for r in runs]),
                "success": round(len(ok) / len(runs), 3) if runs else 0.0}

    def to_json(self) -> dict[str, Any]:
        return {"trials": {t: {m: self.aggregate(t, m) for m in self.methods} for t in self.trials}}

    def seeds_with_conflicts(self, trial: str, method: str) -> int:
        return sum(r.conflicts > 0 for r in self.of(trial, method))

    def errors(self, trial: str, method: str) -> int:
        return sum(bool(r.error) for r in self.of(trial, method))


def check_scenario(scenario: Scenario, missions: dict[str, Mission]) -> None:
    """A scenario file must fit every trial it runs on (robots, tasks, locations)."""
    for name, mission in missions.items():
        try:
            scenario.check(mission)
        except InputError as exc:
            raise InputError(f"{exc.bare} (trial {name})", source=exc.source, field=exc.field) from None


def run_trials(trials: Sequence[str] = tuple(TRIALS), methods: Sequence[str] = DEFAULT_METHODS, *,
               seeds: Sequence[int] = tuple(range(20)), disturbed: bool = False, scenario: Scenario | None = None,
               workers: int = 1, progress: Callable[[int, int], None] | None = None) -> TrialsResult:
    for m in methods:
        if m not in METHODS:
            raise InputError(f"unknown method {m!r}; choose from {', '.join(METHODS)}", field="--methods")
    missions = load_trials(trials)
    if scenario is not None:
        check_scenario(scenario, missions)
    condition = scenario.source or scenario.name if scenario is not None else ("disturbances" if disturbed else "timing noise")
    jobs = [(name, missions[name], seed, scenario, disturbed, tuple(methods)) for name in missions for seed in seeds]
    runs: list[TrialRun] = []
    total = len(jobs) * len(methods)
    if workers > 1 and len(jobs) > 1:
        with mp.get_context("fork").Pool(workers) as pool:
            for batch in pool.imap(_job, jobs):
                runs += batch
                if progress:
                    progress(len(runs), total)
    else:
        for job in jobs:
            runs += _job(job)
            if progress:
                progress(len(runs), total)
    return TrialsResult(runs, tuple(missions), tuple(methods), tuple(seeds), condition)


def _job(job: tuple[str, Mission, int, Scenario | None, bool, tuple[str, ...]]) -> list[TrialRun]:
    """One trial and seed, every method on the same drawn scenario."""
    name, mission, seed, scenario, disturbed, methods = job
    sc = scenario or (disturbances_for(mission, seed) if disturbed else Scenario(duration_noise=NOMINAL_NOISE))
    out = []
    for m in methods:
        run = run_one(name, mission, m, seed, sc)
        run.events = []  # not shipped between processes
        out.append(run)
    return out


# -- artifacts ---------------------------------------------------------------------------------

def _fmt(v: Any, unit: str = "") -> str:
    if v is None:
        return "-"
    return f"{v:.1f}{unit}" if isinstance(v, float) else str(v)


def markdown_table(res: TrialsResult) -> str:
    lines = [f"Seeds {res.seeds[0]}-{res.seeds[-1]} ({len(res.seeds)}), {res.condition}; medians over seeds (time "
             "metrics over the seeds that succeeded), conflicts summed over seeds.", "",
             "| trial | method | success | makespan s | idle s per robot | min separation m | handoff latency s "
             "| conflicts (seeds with any) | replans | method errors |", "|" + "---|" * 10]
    for t in res.trials:
        for m in res.methods:
            a = res.aggregate(t, m)
            lines.append(f"| {t} | {m} | {a['success']:.2f} | {_fmt(a['makespan_s'])} | {_fmt(a['idle_s'])} | "
                         f"{_fmt(a['min_separation_m'])} | {_fmt(a['handoff_latency_s'])} | "
                         f"{a['conflicts']} ({res.seeds_with_conflicts(t, m)}) | {_fmt(a['replans'])} | "
                         f"{res.errors(t, m)} |")
    return "\n".join(lines) + "\n"


def write_artifacts(res: TrialsResult, out: Path, command: str | None = None) -> dict[str, Path]:
    """runs.csv, table.md, trials.png and, with the command that ran, stamp.txt."""
    out.mkdir(parents=True, exist_ok=True)
    paths = {"csv": out / "runs.csv", "md": out / "table.md", "png": out / "trials.png"}
    if command is not None:
        from fleet.bench.stamp import stamp_line

        paths["stamp"] = out / "stamp.txt"
        paths["stamp"].write_text(stamp_line(command) + "\n")
    rows = [r.row() for r in res.runs]
    with paths["csv"].open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]) if rows else ["trial"])
        w.writeheader()
        w.writerows(rows)
    paths["md"].write_text(markdown_table(res))
    plot(res, paths["png"])
    return paths


def plot(res: TrialsResult, path: Path) -> None:
    """Per trial: makespan and minimum separation over seeds (one dot per seed, the median as a
    bar), and conflicts summed over seeds."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cols = (("makespan_s", "makespan s (successful seeds)"), ("min_separation_m", "min separation m"),
            ("conflicts", "conflicts at single-server places"))
    fig, axes = plt.subplots(len(res.trials), len(cols), figsize=(10, 3.0 * len(res.trials)), squeeze=False)
    for i, t in enumerate(res.trials):
        for j, (key, label) in enumerate(cols):
            ax = axes[i][j]
            for k, m in enumerate(res.methods):
                runs = res.of(t, m)
                if key == "conflicts":
                    ax.bar(k, sum(r.conflicts for r in runs), color=f"C{k}")
                    continue
                vals = [getattr(r, key) for r in runs if getattr(r, key) is not None and (key != "makespan_s" or r.success)]
                if vals:
                    ax.bar(k, statistics.median(vals), color=f"C{k}", alpha=0.35)
                    ax.scatter([k + (n % 7 - 3) * 0.04 for n in range(len(vals))], vals, s=8, color=f"C{k}")
            ax.set_xticks(range(len(res.methods)), res.methods, fontsize=8)
            ax.set_title(f"{t}: {label}", fontsize=9)
    fig.suptitle(f"paper's hardware trials in simulation, {len(res.seeds)} seeds, {res.condition}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


__all__ = ["DEFAULT_METHODS", "METHODS", "METRICS", "TRIALS", "TrialRun", "TrialsResult", "disturbances_for",
           "load_trials", "markdown_table", "run_one", "run_trials", "write_artifacts"]
