"""`fleet bench partnr`: methods x episodes x seeds, in parallel, evaluated by PARTNR's rules.

Each (episode, seed) job parses the instruction once and runs every method on that parse, so all
methods see the same task graph and the same front-end noise. Jobs are independent and seeded, so
`workers` only changes the wall time, never a number.
"""

from __future__ import annotations

import csv
import multiprocessing as mp
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fleet.bench.bound import completion_bound
from fleet.bench.episodes import Episode
from fleet.bench.methods import METHODS, Outcome, check_available, front_end, run_method
from fleet.bench.noise import NO_NOISE, Noise
from fleet.execution.scenario import Scenario

#: The paper's table columns; "temporal" includes spatial-temporal, as in the paper.
PAPER_CATEGORIES = ("constraint_free", "heterogeneous", "temporal")
ALL_CATEGORIES = ("constraint_free", "spatial", "temporal", "heterogeneous")
#: How a method run can end in error (`Outcome.error` starts with one of them).
ERROR_KINDS = ("raised", "timed out", "cut at budget")


@dataclass(frozen=True)
class Job:
    episode: Episode
    seed: int
    methods: tuple[str, ...]
    frontend: str = "offline"
    noise: Noise = NO_NOISE
    scenario: Scenario | None = None
    llm: Any = None


def run_job(job: Job) -> list[Outcome]:
    fe = front_end(job.episode, job.frontend, job.llm, job.noise, job.seed)
    bound = completion_bound(job.episode, fe.mission, fe.actions) if fe.mission is not None else 0.0
    outs = []
    for m in job.methods:
        o = run_method(m, job.episode, seed=job.seed, fe=fe, noise=job.noise, scenario=job.scenario,
                       frontend=job.frontend, llm=job.llm)  # with the LLM front-end, decentralized plans by LLM too
        o.trace = []  # not shipped between processes
        o.bound_s = bound
        outs.append(o)
    return outs


@dataclass
class BenchResult:
    outcomes: list[Outcome]
    methods: tuple[str, ...]
    skipped: dict[str, str] = field(default_factory=dict)  # method -> why it did not run
    wall_s: float = 0.0
    plain: bool = True  # no scenario and no front-end noise: the completion bound holds

    def by_category(self, method: str) -> dict[str, dict[str, float]]:
        rows: dict[str, dict[str, float]] = {}
        for cat in ALL_CATEGORIES:
            sel = [o for o in self.outcomes if o.method == method and cat in o.categories]
            if sel:
                rows[cat] = {"n": len(sel), "success": sum(o.success for o in sel) / len(sel),
                             "percent_complete": sum(o.percent_complete for o in sel) / len(sel)}
        return rows

    def category_cells(self, method: str) -> list[str]:
        """The paper's category columns of a table row: `0.85 (n=26)`, or `-` without episodes."""
        bc = self.by_category(method)
        return [f"{bc[c]['success']:.2f} (n={int(bc[c]['n'])})" if c in bc else "-" for c in PAPER_CATEGORIES]

    def average(self, method: str, categories: Sequence[str] = PAPER_CATEGORIES) -> dict[str, float]:
        cats = [c for c in self.by_category(method).items() if c[0] in categories]
        if not cats:
            return {"success": 0.0, "percent_complete": 0.0}
        return {"success": sum(v["success"] for _, v in cats) / len(cats),
                "percent_complete": sum(v["percent_complete"] for _, v in cats) / len(cats)}

    def extras(self, method: str) -> dict[str, float]:
        sel = [o for o in self.outcomes if o.method == method]
        n = max(1, len(sel))
        ok = [o for o in sel if o.success]
        return {"sim_time_s": sum(o.sim_time_s for o in sel) / n, "replans": sum(o.replans for o in sel) / n,
                "llm_calls": sum(o.llm_calls for o in sel) / n, "failed_calls": sum(o.failed_calls for o in sel) / n,
                "makespan_success": sum(o.makespan for o in ok) / len(ok) if ok else 0.0,
                "idle_s": sum(o.idle_s for o in sel) / n,
                "llm_decisions": sum(o.llm_decisions for o in sel) / n,
                "decision_errors": sum(len(o.decision_errors.split("+")) for o in sel if o.decision_errors) / n,
                "over_budget": sum(o.over_budget for o in sel) / n}

    def common(self) -> list[tuple[str, int]]:
        """The (episode, seed) runs that every method solved: where time and idle compare."""
        solved: dict[tuple[str, int], set[str]] = {}
        for o in self.outcomes:
            runs = solved.setdefault((o.episode_id, o.seed), set())
            if o.success:
                runs.add(o.method)
        return [k for k, ms in solved.items() if ms >= set(self.methods)]

    def efficiency(self, method: str, common: Sequence[tuple[str, int]] | None = None) -> dict[str, float]:
        """Mean completion time (simulated seconds to the last applied call) and idle seconds per
        agent over the runs every method solved (`common`), and how many runs that is."""
        keys = set(self.common() if common is None else common)
        sel = [o for o in self.outcomes if o.method == method and (o.episode_id, o.seed) in keys]
        k = max(1, len(sel))
        return {"n": len(sel), "completion_s": sum(o.sim_time_s for o in sel) / k, "idle_s": sum(o.idle_s for o in sel) / k}

    def bound(self, common: Sequence[tuple[str, int]]) -> float:
        """The mean completion bound over the given runs: no method's mean on them can be lower."""
        per_run = {(o.episode_id, o.seed): o.bound_s for o in self.outcomes}
        return sum(per_run[k] for k in common) / max(1, len(common))

    def below_bound(self) -> list[Outcome]:
        """Successful runs that finished before the bound allows: the bound's assumption (every
        task of the decomposition is run) failed for them. Meaningless under duration noise."""
        return [o for o in self.outcomes if o.success and o.bound_s and o.sim_time_s < o.bound_s - 1e-6]

    def errors(self, method: str) -> dict[str, int]:
        """Method errors by kind: raised, timed out, cut at budget."""
        out = dict.fromkeys(ERROR_KINDS, 0)
        for o in self.outcomes:
            if o.method == method and o.error:
                out[next((k for k in ERROR_KINDS if o.error.startswith(k)), "raised")] += 1
        return out

    def to_json(self) -> dict[str, Any]:
        return {
            "methods": {m: {"by_category": {c: {"n": int(v["n"]), "success": v["success"],
                                                "percent_complete": v["percent_complete"]}
                                            for c, v in self.by_category(m).items()},
                            "average": self.average(m)} for m in self.methods},
            "episodes": [{"episode_id": o.episode_id, "method": o.method, "success": o.success,
                          "percent_complete": o.percent_complete, "sim_time_s": o.sim_time_s,
                          "bound_s": o.bound_s, "error": o.error or None}
                         for o in self.outcomes],
        }


def check_scenario(scenario: Scenario, episodes: Sequence[Episode]) -> None:
    """Every robot the scenario names must be an agent of every episode (InputError otherwise)."""
    for ep in episodes:
        scenario.check_robots((a.id for a in ep.agents), f"episode {ep.episode_id!r}")


def run_bench(episodes: Sequence[Episode], methods: Sequence[str], *, seeds: Iterable[int] = (0,),
              workers: int = 1, frontend: str = "offline", noise: Noise = NO_NOISE,
              scenario: Scenario | None = None, llm: Any = None,
              progress: Callable[[int, int], None] | None = None) -> BenchResult:
    """Methods whose back-end is missing are skipped with the reason (`skipped`). A scenario that
    names a robot some episode lacks is refused before any episode runs."""
    if scenario is not None:
        check_scenario(scenario, episodes)
    runnable, skipped = [], {}
    for m in methods:
        try:
            check_available(m)
            runnable.append(m)
        except Exception as exc:
            if m not in METHODS:
                raise
            skipped[m] = str(exc)
    jobs = [Job(ep, s, tuple(runnable), frontend, noise, scenario, llm) for s in seeds for ep in episodes]
    t0 = time.perf_counter()
    results: list[list[Outcome]] = []
    if workers > 1 and len(jobs) > 1:
        with mp.get_context("fork").Pool(workers) as pool:
            for k, r in enumerate(pool.imap(run_job, jobs, chunksize=max(1, len(jobs) // (workers * 8)))):
                results.append(r)
                if progress:
                    progress(k + 1, len(jobs))
    else:
        for k, job in enumerate(jobs):
            results.append(run_job(job))
            if progress:
                progress(k + 1, len(jobs))
    outcomes = [o for r in results for o in r]
    return BenchResult(outcomes, tuple(runnable), skipped, time.perf_counter() - t0,
                       plain=scenario is None and noise == NO_NOISE)


# -- artifacts ----------------------------------------------------------------------------------

PAPER_NAMES = {"fleet": "FLEET (ours, auto + fitness)", "fleet-milp": "+MILP+LLM fitness",
               "fleet-auction": "+auction+LLM fitness", "fleet-milp-uniform": "+MILP",
               "fleet-base": "base", "decentralized": "PARTNR (decentralized)", "centralized": "SMART-LLM (centralized)"}


def read_result(path: Path) -> BenchResult:
    """A run back from its episodes.csv (methods in the order they appear)."""
    with path.open(newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    outcomes = [Outcome(r["episode_id"], r["method"], int(r["seed"]), tuple(c for c in r["categories"].split("+") if c),
                        r["success"] == "1", float(r["percent_complete"]), float(r["sim_time_s"]),
                        replans=int(r["replans"]), llm_calls=int(r["llm_calls"]), calls=int(r["calls"]),
                        failed_calls=int(r["failed_calls"]), over_budget=int(r.get("over_budget") or 0),
                        llm_decisions=int(r.get("llm_decisions") or 0), decision_errors=r.get("decision_errors", ""),
                        makespan=float(r["makespan"]), idle_s=float(r["idle_s"]), parse_issue=r["parse_issue"],
                        error=r["error"], wall_s=float(r["wall_s"]), bound_s=float(r.get("bound_s") or 0.0))
                for r in rows]
    return BenchResult(outcomes, tuple(dict.fromkeys(o.method for o in outcomes)))


def suite_table(plain: BenchResult, disturbed: BenchResult | None = None) -> str:
    """One suite's table: success (the paper's macro-average and its columns), completion time
    and idle on the runs every method solved, success under the disturbance suite, method errors."""
    common = plain.common()
    head = ("| method | success (average) | constraint-free | heterogeneous | temporal (+ spatial) "
            f"| completion s (n={len(common)} solved by all) | idle s per agent (same runs) "
            "| success under disturbances | method errors |")
    lines = [head, "|" + "---|" * 9]
    for m in plain.methods:
        cells = plain.category_cells(m)
        eff = plain.efficiency(m, common)
        errors = error_cell(plain.errors(m))
        rough = "-"
        if disturbed is not None and m in disturbed.methods:
            rough = f"{disturbed.average(m)['success']:.2f}"
            errors += f" / {error_cell(disturbed.errors(m))}"
        lines.append(f"| {m} | **{plain.average(m)['success']:.2f}** | " + " | ".join(cells)
                     + (f" | {eff['completion_s']:.1f} | {eff['idle_s']:.1f}" if common else " | - | -")
                     + f" | {rough} | {errors} |")
    if common:
        lines.append(f"| lower bound (fleet.bench.bound) | | | | | {plain.bound(common):.1f} | | | |")
    return "\n".join(lines) + "\n"


def error_cell(counts: dict[str, int]) -> str:
    """`0`, or the total with its kinds: `3 (raised 1, cut at budget 2)`."""
    total = sum(counts.values())
    kinds = ", ".join(f"{k} {v}" for k, v in counts.items() if v)
    return f"{total} ({kinds})" if total else "0"


def markdown_table(res: BenchResult) -> str:
    """Success by category, then completion time and idle time on the runs every method solved,
    then method errors, replans and LLM use."""
    common = res.common()
    head = ("| method | constraint-free | heterogeneous | temporal (+ spatial) | average | % complete (avg) "
            f"| completion s (n={len(common)} solved by all) | idle s per agent (same) | method errors | replans "
            "| LLM calls | LLM decisions (emulated) | wrong decisions |")
    lines = [head, "|" + "---|" * 13]
    for m in res.methods:
        cells = res.category_cells(m)
        avg = res.average(m)
        ex = res.extras(m)
        eff = res.efficiency(m, common)
        time_cells = f"{eff['completion_s']:.1f} | {eff['idle_s']:.1f}" if common else "- | -"
        lines.append(f"| {m} | " + " | ".join(cells) + f" | **{avg['success']:.2f}** | {avg['percent_complete']:.2f} | "
                     f"{time_cells} | {error_cell(res.errors(m))} | {ex['replans']:.2f} | {ex['llm_calls']:.2f} | "
                     f"{ex['llm_decisions']:.1f} | {ex['decision_errors']:.2f} |")
    for m, why in res.skipped.items():
        lines.append(f"| {m} | skipped: {why} |" + " |" * 11)
    if common and res.plain:
        lines.append(f"| lower bound (fleet.bench.bound) | | | | | | {res.bound(common):.1f} |" + " |" * 6)
    return "\n".join(lines) + "\n"


def unread_episodes(res: BenchResult) -> dict[str, str]:
    """Episodes whose instruction had a span the front-end did not read (they are still run) ->
    the spans."""
    return {o.episode_id: o.parse_issue for o in res.outcomes if o.parse_issue}


def bound_note(res: BenchResult) -> str:
    """Runs that finished below the completion bound (there should be none)."""
    low = res.below_bound() if res.plain else []
    if not low:
        return ""
    return (f"{len(low)} successful runs finished below the completion bound (a task of the decomposition was "
            "not needed): " + ", ".join(f"{o.episode_id} {o.method}" for o in low[:10]) + "\n")


def unread_note(res: BenchResult) -> str:
    unread = unread_episodes(res)
    if not unread:
        return "Every instruction was read in full.\n"
    lines = [f"{len(unread)} of {len({o.episode_id for o in res.outcomes})} episodes had a span the front-end did not read "
             "(run on what was understood):", ""]
    lines += [f"- {eid}: {issue}" for eid, issue in sorted(unread.items())]
    return "\n".join(lines) + "\n"


def write_artifacts(res: BenchResult, out: Path, command: str | None = None) -> dict[str, Path]:
    """episodes.csv, table.md, success.png and, with the command that ran, stamp.txt (date,
    commit, machine, command: `fleet.bench.stamp`)."""
    out.mkdir(parents=True, exist_ok=True)
    paths = {"csv": out / "episodes.csv", "md": out / "table.md", "png": out / "success.png"}
    if command is not None:
        from fleet.bench.stamp import stamp_line

        paths["stamp"] = out / "stamp.txt"
        paths["stamp"].write_text(stamp_line(command) + f", {res.wall_s:.0f} s wall\n")
    rows = [o.row() for o in res.outcomes]
    with paths["csv"].open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]) if rows else ["episode_id"])
        w.writeheader()
        w.writerows(rows)
    paths["md"].write_text(markdown_table(res) + "\n" + unread_note(res) + bound_note(res))
    _plot(res, paths["png"])
    return paths


def _plot(res: BenchResult, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cols = [*PAPER_CATEGORIES, "average"]
    fig, ax = plt.subplots(figsize=(8, 3.5))
    width = 0.8 / max(1, len(res.methods))
    for k, m in enumerate(res.methods):
        bc = res.by_category(m)
        vals = [bc[c]["success"] if c in bc else 0.0 for c in PAPER_CATEGORIES] + [res.average(m)["success"]]
        ax.bar([i + k * width for i in range(len(cols))], vals, width, label=m)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(cols))], [c.replace("_", "-") for c in cols])
    ax.set_ylabel("success rate")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)

