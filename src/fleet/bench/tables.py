"""The decision-error sweep: the same episodes and methods at several ε (`decision_error`), and
how success and the gap between two methods depend on it.

Every ε is a separate `run_bench` with `Noise(decision_error=ε)` on top of the given front-end
noise; the draws are seeded per (seed, episode, method), so a sweep is deterministic and a row at
ε = 0 equals the plain run. ε is an emulation parameter, not an error rate measured from an LLM.
"""

from __future__ import annotations

import csv
import dataclasses
from collections.abc import Callable, Sequence
from pathlib import Path

from fleet.bench.episodes import Episode
from fleet.bench.noise import NO_NOISE, Noise
from fleet.bench.runner import ALL_CATEGORIES, PAPER_CATEGORIES, BenchResult, run_bench

SWEEP_EPS = (0.0, 0.05, 0.1, 0.2)
#: The methods the sweep runs, one per kind of LLM decisions: fleet's other back-ends make the same
#: decisions as `fleet`, the uniform-fitness MILP those of `fleet-base`, and their rows repeat them.
SWEEP_METHODS = ("fleet", "fleet-base", "decentralized", "centralized")


def run_sweep(episodes: Sequence[Episode], methods: Sequence[str], eps: Sequence[float] = SWEEP_EPS, *,
              seeds: Sequence[int] = (0,), workers: int = 1, noise: Noise = NO_NOISE,
              progress: Callable[[float, int, int], None] | None = None,
              given: dict[float, BenchResult] | None = None) -> dict[float, BenchResult]:
    """`given`: results already run at some ε (the plain run is ε = 0), used instead of a rerun."""
    out: dict[float, BenchResult] = {}
    for e in eps:
        if given and e in given:  # only the swept methods of it
            g = given[e]
            out[e] = BenchResult([o for o in g.outcomes if o.method in methods], tuple(m for m in g.methods if m in methods),
                                 dict(g.skipped), g.wall_s)
            continue
        cb = (lambda k, n, e=e: progress(e, k, n)) if progress else None
        out[e] = run_bench(episodes, methods, seeds=seeds, workers=workers,
                           noise=dataclasses.replace(noise, decision_error=e), progress=cb)
    return out


def _cell(res: BenchResult, method: str, cat: str) -> float | None:
    if cat == "average":
        return res.average(method)["success"]
    bc = res.by_category(method)
    return bc[cat]["success"] if cat in bc else None


def sweep_table(sweep: dict[float, BenchResult]) -> str:
    """Success per category and the macro-average, one row per (method, ε), with the method errors."""
    first = next(iter(sweep.values()))
    cats = [*PAPER_CATEGORIES, "spatial"]
    head = "| method | ε | " + " | ".join(c.replace("_", "-") for c in cats) + " | average | LLM decisions | wrong decisions | method errors |"
    lines = [head, "|" + "---|" * (len(cats) + 6)]
    for m in first.methods:
        for e, res in sweep.items():
            vals = [_cell(res, m, c) for c in cats]
            ex = res.extras(m)
            lines.append(f"| {m} | {e:g} | " + " | ".join("-" if v is None else f"{v:.2f}" for v in vals)
                         + f" | **{res.average(m)['success']:.2f}** | {ex['llm_decisions']:.1f} | {ex['decision_errors']:.2f} | "
                         f"{sum(res.errors(m).values())} |")
    return "\n".join(lines) + "\n"


def gap_table(sweep: dict[float, BenchResult], a: str = "fleet", b: str = "decentralized",
              cats: Sequence[str] = ("heterogeneous", "temporal", "average")) -> str:
    """Success of `a` minus success of `b` per ε (positive: `a` better)."""
    lines = ["| ε | " + " | ".join(f"{a} − {b}: {c.replace('_', '-')}" for c in cats) + " |",
             "|" + "---|" * (len(cats) + 1)]
    for e, res in sweep.items():
        cells = []
        for c in cats:
            va, vb = _cell(res, a, c), _cell(res, b, c)
            cells.append("-" if va is None or vb is None else f"{va - vb:+.2f}")
        lines.append(f"| {e:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def read_only(res: BenchResult) -> BenchResult:
    """The same run restricted to the episodes the front-end read without unparsed text."""
    return BenchResult([o for o in res.outcomes if not o.parse_issue], res.methods, dict(res.skipped), res.wall_s)


def average_table(sweep: dict[float, BenchResult]) -> str:
    """Macro-average success per method (columns) and ε (rows)."""
    methods = next(iter(sweep.values())).methods
    lines = ["| ε | " + " | ".join(methods) + " |", "|" + "---|" * (len(methods) + 1)]
    for e, res in sweep.items():
        lines.append(f"| {e:g} | " + " | ".join(f"{res.average(m)['success']:.2f}" for m in methods) + " |")
    return "\n".join(lines) + "\n"


def write_sweep(sweep: dict[float, BenchResult], out: Path) -> dict[str, Path]:
    """sweep.csv (one row per ε x method x category) and sweep.md (both tables)."""
    out.mkdir(parents=True, exist_ok=True)
    paths = {"csv": out / "sweep.csv", "md": out / "sweep.md"}
    with paths["csv"].open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["eps", "method", "category", "n", "success", "percent_complete", "method_errors"])
        for e, res in sweep.items():
            for m in res.methods:
                errs = sum(res.errors(m).values())
                for c, v in res.by_category(m).items():
                    w.writerow([e, m, c, int(v["n"]), round(v["success"], 4), round(v["percent_complete"], 4), errs])
                avg = res.average(m)
                w.writerow([e, m, "average", "", round(avg["success"], 4), round(avg["percent_complete"], 4), errs])
    read = {e: read_only(r) for e, r in sweep.items()}
    n_read = len({o.episode_id for o in next(iter(read.values())).outcomes})
    paths["md"].write_text(sweep_table(sweep) + "\n" + gap_table(sweep) + "\n"
                           + gap_table(sweep, "fleet", "centralized") + "\n"
                           + f"On the {n_read} episodes the front-end read without unparsed text:\n\n"
                           + gap_table(read) + "\n" + gap_table(read, "fleet", "centralized") + "\n"
                           + average_table(read))
    return paths


__all__ = ["ALL_CATEGORIES", "SWEEP_EPS", "average_table", "gap_table", "read_only", "run_sweep", "sweep_table",
           "write_sweep"]
