"""The anytime portfolio behind `solver="auto"`: greedy at once, then CP-SAT in the time left.

Greedy's schedule is reported as the first incumbent and handed to CP-SAT as its warm start;
whichever schedule is better (by eq. 1 plus any stability penalty) comes back. Every returned
schedule has passed fleet.verify; a back-end whose schedule does not is dropped and the result
says so.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from fleet.errors import FleetError
from fleet.model.mission import Mission
from fleet.model.schedule import Progress, Result, Status
from fleet.schedulers.base import Clock, SolveParams, notify, penalised
from fleet.schedulers.bounds import lower_bound
from fleet.schedulers.cpsat.options import CpSatOptions
from fleet.schedulers.greedy import GreedyScheduler
from fleet.verify import verify

#: below this many seconds left after greedy, CP-SAT is not started
MIN_CPSAT_SECONDS = 0.02


class PortfolioScheduler:
    name = "auto"

    def __init__(self, **options: Any) -> None:
        self.options = options  # CP-SAT's (cpsat/options.py), checked now, used once greedy has run
        CpSatOptions.of(options)

    def solve(self, mission: Mission, params: SolveParams) -> Result:
        clock = Clock.of(params)
        notes: list[str] = []
        history: list[Progress] = []
        best: Result | None = None

        greedy = GreedyScheduler().solve(mission, dataclasses.replace(params, callbacks=()))
        if greedy.feasible:
            report = verify(mission, greedy)
            if report.ok:
                best = greedy
                assert greedy.objective is not None and greedy.makespan is not None
                first = Progress(clock.elapsed, greedy.objective, greedy.makespan, None, "greedy")
                history.append(first)
                notify(params, first)
            else:
                notes.append(f"greedy schedule dropped, it failed verification: {report.violations[0].message}")
        elif greedy.message:
            notes.append(f"greedy: {greedy.message}")

        cpsat: Result | None = None
        left = clock.remaining
        if left >= MIN_CPSAT_SECONDS:

            def record(p: Progress) -> None:
                history.append(p)
                notify(params, p)

            try:
                # Loading OR-Tools takes a few tenths of a second: only now, with greedy's schedule in hand.
                from fleet.schedulers.cpsat.solver import CpSatScheduler

                # CP-SAT counts on the portfolio's clock, so its progress times need no shift.
                sub = dataclasses.replace(params, callbacks=(record,), started=clock.start)
                cpsat = CpSatScheduler(**self.options).solve(mission, sub, warm=best.schedule if best is not None else None)
            except FleetError:
                raise
            except Exception as exc:  # a solver bug must not cost the caller the greedy schedule
                notes.append(f"cpsat failed: {type(exc).__name__}: {exc}")
        else:
            notes.append(f"no time left for cpsat after greedy ({clock.elapsed:.3f} s)")

        if cpsat is not None:
            if cpsat.feasible:
                report = verify(mission, cpsat)
                if not report.ok:
                    notes.append(f"cpsat schedule dropped, it failed verification: {report.violations[0].message}")
                elif best is None or _score(mission, params, cpsat) <= _score(mission, params, best):
                    best = cpsat
            if cpsat.message:
                notes.append(f"{cpsat.solver}: {cpsat.message}")

        if best is None:
            status = cpsat.status if cpsat is not None and cpsat.status is Status.INFEASIBLE else Status.UNKNOWN
            message = (cpsat.message if cpsat is not None and cpsat.message else "; ".join(notes)) or "no schedule found"
            return Result(
                self.name, status, greedy.schedule, runtime_s=clock.elapsed, message=message, history=tuple(history),
            )
        fallback = None
        if best.solver != "cpsat":
            fallback = "cpsat"
            if best is not greedy:  # CP-SAT's own fallback: its warm start (auction or local search)
                notes.insert(0, f"cpsat found nothing better than its {best.solver} warm start")
            elif cpsat is None or not cpsat.feasible:
                notes.insert(0, "cpsat gave no schedule; greedy's is returned")
            else:
                notes.insert(0, "cpsat did not improve on greedy")
        # A proven optimum or lower bound from CP-SAT holds for the mission whichever schedule we keep.
        lower = best.lower_bound
        extra = dict(best.extra)
        if cpsat is not None and cpsat.lower_bound is not None:
            lower = max(lower or 0.0, cpsat.lower_bound)
        if cpsat is not None and "objective_bound" in cpsat.extra:
            extra["objective_bound"] = max(extra.get("objective_bound", 0.0), cpsat.extra["objective_bound"])
        if lower is None and clock.remaining > 0:  # CP-SAT did not run: the static bound is still worth a look
            lower = lower_bound(mission, params)
        gap = None
        if lower is not None and best.makespan is not None:
            lower = min(lower, best.makespan)
            gap = 0.0 if best.makespan <= 0 else (best.makespan - lower) / best.makespan
        return dataclasses.replace(
            best,
            solver=best.solver,
            runtime_s=clock.elapsed,
            lower_bound=lower,
            gap=gap,
            fallback_from=fallback or best.fallback_from,
            message="; ".join(dict.fromkeys(notes)),
            history=tuple(history),
            extra=extra,
        )


def _score(mission: Mission, params: SolveParams, result: Result) -> float:
    return penalised(mission, params, result.schedule)
