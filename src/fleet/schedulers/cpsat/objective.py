"""The paper's eq. 1 on the grid: alpha*C_max + beta*sum C_i + lambda*sum c_ij x_ij (+ stability).

Scaling. Time variables are ticks (1/scale s), so the true weights per tick are alpha/scale and
beta/scale; c_ij and the stability penalty are per assignment. Every weight w is turned into the
integer round(w * Q) with Q = 10^k, the smallest power of ten that gives the smallest non-zero
weight at least RESOLUTION units, and the integer weights are then divided by their gcd (pure
makespan, as in FJSP, becomes plain "minimise makespan"). Each integer weight is within
0.5/RESOLUTION of its true relative value, so any two solutions whose eq. 1 values differ by more
than that relative amount are ordered the same way as by the true objective; Result.objective is
always eq. 1 evaluated exactly on the emitted schedule.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from fleet.schedulers.cpsat.variables import Variables

RESOLUTION = 10**4


@dataclass(frozen=True)
class Scaled:
    makespan_weight: int  # integer weight of C_max (ticks) in the model objective
    pure_makespan: bool  # the model objective is makespan_weight * C_max and nothing else
    per_unit: float = 1.0  # model objective units per unit of eq. 1 (+ stability) on the grid

    def eq1_bound(self, model_bound: float) -> float:
        """A lower bound on eq. 1 (+ stability) on the grid from a bound on the model objective:
        each integer weight is at most 0.5 above its true value times per_unit, i.e. at most a
        fraction 0.5 / RESOLUTION of it."""
        return model_bound / self.per_unit * (1.0 - 0.5 / RESOLUTION)


def add_objective(v: Variables) -> Scaled:
    m, g, params = v.mission, v.grid, v.params
    o = m.objective
    assert v.makespan is not None
    terms: list[tuple[float, object]] = []
    if o.alpha:
        terms.append((o.alpha / g.scale, v.makespan))
    if o.beta:
        terms.extend((o.beta / g.scale, c) for c in v.completion.values())
    if o.lambda_:
        for tid, tv in v.tasks.items():
            for r, lit in tv.presence.items():
                if not tv.frozen:
                    terms.append((o.lambda_ * m.cost(r, tid), lit))
    if params.stability > 0 and params.initial_schedule is not None:
        before = params.initial_schedule.by_task()
        for tid, members in before.items():
            old = v.tasks.get(tid)
            if old is None or old.frozen:
                continue
            moved = v.model.new_bool_var(f"moved_{tid}")
            for a in members:
                was = old.presence.get(a.robot)
                if was is None:
                    v.model.add(moved == 1)
                else:
                    v.model.add_implication(was.Not(), moved)
            terms.append((params.stability, moved))
    terms = [(w, x) for w, x in terms if w > 0]
    if not terms:
        terms = [(1.0, v.makespan)]
    smallest = min(w for w, _ in terms)
    q = 10 ** max(0, math.ceil(math.log10(RESOLUTION / smallest)))
    ints = [(round(w * q), x) for w, x in terms]
    div = math.gcd(*(w for w, _ in ints))
    ints = [(w // div, x) for w, x in ints]
    v.model.minimize(sum(w * x for w, x in ints))  # type: ignore[misc]
    mk_weight = sum(w for w, x in ints if x is v.makespan)
    pure = all(x is v.makespan for _, x in ints)
    return Scaled(mk_weight, pure, q / div)
