"""Solver comparison: every solver on every instance, same caps, one process, every schedule verified.

The paper's MILP on CBC (`milp`) is the baseline: per instance, each solver's makespan and runtime
are divided by milp's, and the time each solver's incumbent first reached milp's final makespan is
read from its progress history (a solver that reports no progress reached it, if at all, when it
returned).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

from fleet.bench.missions import Instance
from fleet.errors import InputError
from fleet.model.schedule import Progress, Result
from fleet.schedulers import available, get_scheduler, solve, solver_name
from fleet.verify import verify

BASELINE = "milp"
TOL = 1e-6
#: "Reached milp's makespan" allows this relative slack: CP-SAT works on a 1 ms grid and rounds every
#: travel leg up, so the same plan can come out a few milliseconds longer than the MILP's.
REACH_RTOL = 1e-4


@dataclass
class Record:
    instance: str
    robots: int
    tasks: int
    solver: str
    status: str
    makespan: float | None
    lower_bound: float | None
    gap: float | None
    runtime_s: float
    objective: float | None
    verified: bool
    violations: list[str] = field(default_factory=list)
    fallback_from: str | None = None
    message: str = ""
    best_known: float | None = None
    time_to_baseline_s: float | None = None  # first time the incumbent was <= milp's final makespan
    makespan_ratio: float | None = None  # makespan / milp's makespan
    runtime_ratio: float | None = None  # runtime / milp's runtime
    speedup_to_baseline: float | None = None  # milp's time-to-its-final-makespan / this solver's

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class Report:
    suite: str
    time_limit: float
    threads: int | None
    solvers: list[str]
    skipped: dict[str, str]
    records: list[Record]

    @property
    def failures(self) -> list[Record]:
        return [r for r in self.records if not r.verified]

    def summary(self) -> dict[str, dict[str, float | int | None]]:
        out: dict[str, dict[str, float | int | None]] = {}
        for s in self.solvers:
            rs = [r for r in self.records if r.solver == s]
            ratios = [r.makespan_ratio for r in rs if r.makespan_ratio is not None]
            speed = [r.speedup_to_baseline for r in rs if r.speedup_to_baseline is not None]
            out[s] = {
                "instances": len(rs),
                "verified": sum(r.verified for r in rs),
                "optimal": sum(r.status == "optimal" for r in rs),
                "fallbacks": sum(r.fallback_from is not None for r in rs),
                "median_makespan_ratio": _median(ratios),
                "worst_makespan_ratio": max(ratios) if ratios else None,
                "better_than_milp": sum(x < 1 - TOL for x in ratios),
                "worse_than_milp": sum(x > 1 + TOL for x in ratios),
                "median_runtime_s": _median([r.runtime_s for r in rs]),
                "max_runtime_s": max((r.runtime_s for r in rs), default=None),
                "median_speedup_to_milp": _median(speed),
                "reached_milp": sum(r.time_to_baseline_s is not None for r in rs),
            }
        return out

    def to_dict(self) -> dict[str, Any]:
        return {
            "suite": self.suite,
            "time_limit": self.time_limit,
            "threads": self.threads,
            "solvers": self.solvers,
            "skipped": self.skipped,
            "records": [r.to_dict() for r in self.records],
            "summary": self.summary(),
            "verification_failures": len(self.failures),
        }


def _median(xs: Sequence[float]) -> float | None:
    return statistics.median(xs) if xs else None


def time_to_reach(result: Result, target: float, live: Sequence[Progress]) -> float | None:
    """When the solver's incumbent first had makespan <= target: its history, else the live callbacks,
    else its return time if the final schedule meets the target (within REACH_RTOL)."""
    for p in result.history or live:
        if p.makespan == p.makespan and p.makespan <= target * (1 + REACH_RTOL) + TOL:  # NaN-safe
            return p.time_s
    if result.makespan is not None and result.makespan <= target * (1 + REACH_RTOL) + TOL:
        return result.runtime_s
    return None


def split_solvers(names: Iterable[str]) -> tuple[list[str], dict[str, str]]:
    """Registered solvers in the given order, and a note for each one that is not (yet) registered."""
    have = set(available())
    run, skipped = [], {}
    for n in names:
        n = n.strip()
        if not n:
            continue
        if n in have:
            if n not in run:
                run.append(n)
        else:
            skipped[n] = f"not registered in this build (available: {', '.join(sorted(have))})"
    if not run:
        raise InputError(f"none of the requested solvers is available ({', '.join(skipped)})", field="solvers")
    return run, skipped


def run_benchmark(
    suite: str,
    instances: Iterable[Instance],
    solvers: Sequence[str],
    time_limit: float,
    threads: int | None = None,
    seed: int = 0,
    skipped: dict[str, str] | None = None,
    on_record: Any = None,
) -> Report:
    # The baseline runs first on each instance, so every other solver can be timed against its makespan.
    order = sorted(solvers, key=lambda s: s != BASELINE)
    # Load every back-end (OR-Tools, PuLP, HiGHS) before the first timing: a solve's limit counts the
    # import, which a comparison of solvers should not charge to whichever runs first.
    for s in order:
        get_scheduler(s)
    if "auto" in order:
        import fleet.schedulers.cpsat.solver  # noqa: F401  (the portfolio loads it lazily)
    records: list[Record] = []
    for inst in instances:
        m = inst.mission
        base: Record | None = None
        base_ttt: float | None = None
        for s in order:
            live: list[Progress] = []
            t0 = time.perf_counter()

            def cb(p: Progress, live: list[Progress] = live, t0: float = t0) -> None:
                live.append(Progress(time.perf_counter() - t0, p.objective, p.makespan, p.lower_bound, p.solver))

            res = solve(m, solver=solver_name(s), time_limit=time_limit, threads=threads, seed=seed, callbacks=[cb])
            rep = verify(m, res) if res.schedule.assignments else None
            ok = rep is not None and rep.ok
            rec = Record(
                instance=inst.name,
                robots=len(m.robots),
                tasks=len(m.tasks),
                solver=s,
                status=str(res.status),
                makespan=res.makespan,
                lower_bound=res.lower_bound,
                gap=res.gap,
                runtime_s=res.runtime_s,
                objective=res.objective,
                verified=ok,
                violations=[v.message for v in rep.violations] if rep is not None else ["no schedule returned"],
                fallback_from=res.fallback_from,
                message=res.message,
                best_known=inst.best_known,
            )
            if s == BASELINE:
                base = rec
                if res.makespan is not None:
                    base_ttt = time_to_reach(res, res.makespan, live)
                    rec.time_to_baseline_s = base_ttt
            elif base is not None and base.makespan is not None:
                rec.time_to_baseline_s = time_to_reach(res, base.makespan, live)
            if base is not None and base.makespan and rec.makespan is not None:
                rec.makespan_ratio = rec.makespan / base.makespan
            if base is not None and base.runtime_s > 0:
                rec.runtime_ratio = rec.runtime_s / base.runtime_s
            if base_ttt is not None and rec.time_to_baseline_s:
                rec.speedup_to_baseline = base_ttt / rec.time_to_baseline_s
            records.append(rec)
            if on_record is not None:
                on_record(rec)
    return Report(suite, time_limit, threads, list(order), dict(skipped or {}), records)


def markdown(report: Report) -> str:
    """The per-instance table and the per-solver summary as Markdown."""
    lines = [
        "| instance | robots x tasks | solver | status | makespan | bound | gap | runtime s | vs milp | t to milp's makespan s |",
        "|---|---|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in report.records:
        status = r.status + (f" (fallback from {r.fallback_from})" if r.fallback_from else "")
        if not r.verified:
            status += " **INVALID**"
        lines.append(
            f"| {r.instance} | {r.robots} x {r.tasks} | {r.solver} | {status} | {_f(r.makespan)} | {_f(r.lower_bound)} | "
            f"{_pct(r.gap)} | {r.runtime_s:.3f} | {_f(r.makespan_ratio, 3)} | {_f(r.time_to_baseline_s, 3)} |"
        )
    lines += [
        "",
        "| solver | instances | verified | optimal | fallbacks | median makespan / milp | worst | better / worse than milp "
        "| median runtime s | max runtime s | median speed-up to milp's makespan |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for s, row in report.summary().items():
        lines.append(
            f"| {s} | {row['instances']} | {row['verified']} | {row['optimal']} | {row['fallbacks']} | "
            f"{_f(row['median_makespan_ratio'], 3)} | {_f(row['worst_makespan_ratio'], 3)} | "
            f"{row['better_than_milp']} / {row['worse_than_milp']} | {_f(row['median_runtime_s'], 3)} | "
            f"{_f(row['max_runtime_s'], 3)} | {_f(row['median_speedup_to_milp'], 1)} |"
        )
    if report.skipped:
        lines += ["", *(f"- skipped `{s}`: {why}" for s, why in report.skipped.items())]
    return "\n".join(lines) + "\n"


def _f(x: float | int | None, digits: int = 1) -> str:
    return "-" if x is None else f"{x:.{digits}f}"


def _pct(x: float | None) -> str:
    return "-" if x is None else f"{100 * x:.1f}%"
