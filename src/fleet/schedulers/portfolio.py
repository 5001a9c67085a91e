"""The anytime portfolio behind `solver="auto"`: the cheap heuristics first, then CP-SAT in the time left.

Greedy runs first, then the auction (each verified; each improvement is reported at once), so a
short time limit still returns the better of the two; CP-SAT starts from that schedule. Whichever
schedule is best by eq. 1 plus any stability penalty comes back, so `auto` never returns anything
worse than a heuristic it ran; `extra["heuristics"]` holds the objective of each heuristic that
finished and `extra["made_by"]` the method that made the returned schedule. Every returned
schedule has passed fleet.verify; a back-end whose schedule does not is dropped and the result
says so.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from fleet.errors import FleetError
from fleet.model.mission import Mission
from fleet.model.schedule import Progress, Result, Status
from fleet.schedulers.auction import OUT_OF_TIME, auction_schedule
from fleet.schedulers.base import Clock, SolveParams, finish, notify, penalised
from fleet.schedulers.bounds import lower_bound
from fleet.schedulers.cpsat.options import CpSatOptions
from fleet.schedulers.greedy import GreedyScheduler
from fleet.verify import verify

#: below this many seconds left after the heuristics, CP-SAT is not started
MIN_CPSAT_SECONDS = 0.02


class PortfolioScheduler:
    name = "auto"

    def __init__(self, **options: Any) -> None:
        self.options = options  # CP-SAT's (cpsat/options.py), checked now, used once the heuristics have run
        CpSatOptions.of(options)

    def solve(self, mission: Mission, params: SolveParams) -> Result:
        clock = Clock.of(params)
        notes: list[str] = []
        history: list[Progress] = []
        best: Result | None = None
        ran: dict[str, float] = {}  # heuristic -> objective (eq. 1 + stability) of its verified schedule

        def consider(res: Result) -> None:
            nonlocal best
            report = verify(mission, res)
            if not report.ok:
                notes.append(f"{res.solver} schedule dropped, it failed verification: {report.violations[0].message}")
                return
            score = ran[res.solver] = _score(mission, params, res)
            if best is None or score < _score(mission, params, best) - 1e-9:
                best = res
                assert res.objective is not None and res.makespan is not None
                p = Progress(clock.elapsed, res.objective, res.makespan, None, res.solver)
                history.append(p)
                notify(params, p)

        quiet = dataclasses.replace(params, callbacks=())
        greedy = GreedyScheduler().solve(mission, quiet)
        if greedy.feasible:
            consider(greedy)
        elif greedy.message:
            notes.append(f"greedy: {greedy.message}")
        if clock.remaining >= MIN_CPSAT_SECONDS:
            # The auction costs a few times greedy's pass and is often shorter (2-9% on large
            # generated missions): with the deadline at the limit, it runs before CP-SAT is loaded.
            placed, why = auction_schedule(mission, params, deadline=clock.start + params.time_limit)
            if placed:
                consider(finish("auction", mission, Status.FEASIBLE, placed, runtime_s=clock.elapsed))
            elif why == OUT_OF_TIME:
                notes.append(f"the auction ran out of time ({clock.elapsed:.2f} s)")
            elif why:
                notes.append(f"auction: {why}")

        cpsat: Result | None = None
        if clock.remaining >= MIN_CPSAT_SECONDS:

            def record(p: Progress) -> None:
                history.append(p)
                notify(params, p)

            try:
                # Loading OR-Tools takes a few tenths of a second: only now, with a schedule in hand.
                from fleet.schedulers.cpsat.solver import CpSatScheduler

                # CP-SAT counts on the portfolio's clock, so its progress times need no shift.
                sub = dataclasses.replace(params, callbacks=(record,), started=clock.start)
                cpsat = CpSatScheduler(**self.options).solve(
                    mission, sub, warm=best.schedule if best is not None else None,
                    warm_solver=best.solver if best is not None else "greedy", auction=False,
                )
            except FleetError:
                raise
            except Exception as exc:  # a solver bug must not cost the caller the heuristics' schedule
                notes.append(f"cpsat failed: {type(exc).__name__}: {exc}")
        else:
            notes.append(f"no time left for cpsat after the heuristics ({clock.elapsed:.3f} s)")

        heuristic = best  # the best heuristic schedule (greedy's or the auction's)
        if cpsat is not None:
            if cpsat.feasible:
                report = verify(mission, cpsat)
                if not report.ok:
                    notes.append(f"cpsat schedule dropped, it failed verification: {report.violations[0].message}")
                elif best is None or _score(mission, params, cpsat) <= _score(mission, params, best) + 1e-9:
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
        if best is heuristic:
            fallback = "cpsat"
            if cpsat is None or not cpsat.feasible:
                notes.insert(0, f"cpsat gave no schedule; the {best.solver} schedule is returned")
            else:
                notes.insert(0, f"cpsat did not improve on the {best.solver} schedule")
        made_by = best.extra.get("made_by", best.solver)
        # A proven optimum or lower bound from CP-SAT holds for the mission whichever schedule we keep.
        lower = best.lower_bound
        extra = {**best.extra, "made_by": made_by, "heuristics": ran}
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
