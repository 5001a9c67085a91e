"""Switches of the CP-SAT back-end. `fleet.schedulers.solve(..., **options)` passes them through
(`solve(m, solver="cpsat", cuts=False)`), and benchmarks/scripts/fjsp_tune.py compares settings
with them; the defaults are what measured best (docs/cpsat.md)."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from fleet.errors import InputError
from fleet.schedulers.base import SolveParams

if TYPE_CHECKING:  # OR-Tools is loaded only when CP-SAT runs (the portfolio may not get that far)
    from ortools.sat.python import cp_model


@dataclass(frozen=True)
class CpSatOptions:
    #: CP-SAT parameters set on every solve on top of OR-Tools' defaults (e.g. {"num_workers": 8})
    search: Mapping[str, Any] = field(default_factory=dict)
    #: head/tail load cuts on missions of at most CUT_TASKS tasks (constraints.py)
    cuts: bool = True
    #: all tasks as one cumulative over the team (a redundant constraint; slows FJSP search)
    global_cumulative: bool = False
    #: start from the best heuristic schedule (greedy, auction, local search, dispatching); off, CP-SAT
    #: starts cold and only the fallback uses greedy
    warm_start: bool = True
    #: pure-makespan job shops of at least this many operations get the job-shop phase (shop.py)
    #: after a full search for shop_first_share of the time; None: one full search throughout
    shop_min_tasks: int | None = 120
    shop_first_share: float = 0.15
    #: in the job-shop phase, the tabu search (tabu.py) runs beside CP-SAT; on every pure-makespan
    #: job shop it first improves the dispatching hint for tabu_first_share of the time (at most 1 s)
    tabu: bool = True
    tabu_first_share: float = 0.05
    #: in the job-shop phase, CP-SAT runs its neighbourhood search alone (use_lns_only); False: its
    #: full search, which can still prove the optimum
    shop_lns: bool = True

    @classmethod
    def of(cls, options: Mapping[str, Any]) -> CpSatOptions:
        """From keyword options, naming an unknown one or a wrong type."""
        known = {f.name: f for f in dataclasses.fields(cls)}
        for key, value in options.items():
            if key not in known:
                raise InputError(f"unknown cpsat option {key!r}; known: {', '.join(known)}", field=key)
            if key == "search":
                if not isinstance(value, Mapping):
                    raise InputError(f"must be a mapping of CP-SAT parameters, got {value!r}", field=key)
                from ortools.sat import sat_parameters_pb2

                fields = sat_parameters_pb2.SatParameters.DESCRIPTOR.fields_by_name
                for name in value:
                    if name not in fields:
                        raise InputError(f"unknown CP-SAT parameter {name!r}", field=key)
            if key in ("cuts", "global_cumulative", "warm_start", "tabu", "shop_lns") and not isinstance(value, bool):
                raise InputError(f"must be true or false, got {value!r}", field=key)
        for key in ("shop_first_share", "tabu_first_share"):
            share = options.get(key, getattr(cls, key))
            if not (isinstance(share, int | float) and 0.0 <= share <= 1.0):
                raise InputError(f"must be in [0, 1], got {share!r}", field=key)
        return cls(**options)


def configure(solver: cp_model.CpSolver, params: SolveParams, options: CpSatOptions, seconds: float) -> None:
    """The caps of `params` and the extra parameters of `options` on one CP-SAT solve."""
    solver.parameters.max_time_in_seconds = max(0.01, seconds)
    solver.parameters.relative_gap_limit = params.gap
    solver.parameters.num_workers = params.effective_threads
    solver.parameters.random_seed = params.seed
    for key, value in options.search.items():
        setattr(solver.parameters, key, value)
