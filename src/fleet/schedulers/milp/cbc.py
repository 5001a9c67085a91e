"""The paper's MILP on CBC, through PuLP and the CBC binary bundled in its wheel.

PuLP reports status "Optimal" for a CBC run stopped by its time limit with an incumbent
(coin-or/pulp#711); ``prob.sol_status`` tells a proven optimum (LpSolutionOptimal) from an
incumbent (LpSolutionIntegerFeasible). CBC runs as a subprocess, so incumbents and the final bound
come from its log (``logPath``), each with the time CBC found it. The log is tailed while CBC runs,
but CBC's output is block-buffered, so on small runs the callbacks fire only when it exits
(their ``time_s`` is still CBC's own time of the find).
"""

from __future__ import annotations

import contextlib
import re
import tempfile
import threading
import time
import warnings
from pathlib import Path

import pulp

from fleet.schedulers.base import BuildTimeout, Clock, SolveParams
from fleet.schedulers.milp.driver import Backend, MilpBackend, RawSolution, Report
from fleet.schedulers.milp.formulation import INF, Formulation

#: Seconds kept back from CBC's timeLimit for reading the answer and the forward pass.
RESERVE_S = 0.15
#: PuLP writes the model as MPS and CBC reads it back before its clock starts (nonzeros per second,
#: measured on the project machine), and CBC overruns its limit by up to about a tenth.
MPS_RATE = 250_000.0
OVERRUN = 0.8

_INCUMBENT = re.compile(r"Integer solution of (\S+) found.*?\(([\d.]+) seconds\)")
_BOUND = re.compile(r"^Lower bound:\s+(\S+)", re.M)
_RESULT = re.compile(r"^Result - (.*)$", re.M)


class MilpScheduler(MilpBackend):
    """``milp``: eq. 1-8 on CBC."""

    name = "milp"

    def engine(self) -> Backend:
        return solve_cbc


def to_pulp(f: Formulation, clock: Clock, budget_s: float) -> tuple[pulp.LpProblem, list[pulp.LpVariable]]:
    prob = pulp.LpProblem("fleet_milp", pulp.LpMinimize)
    cols = []
    # PuLP 3 attaches variables through the problem; older PuLP constructs them directly.
    make = getattr(prob, "add_variable", None) or pulp.LpVariable
    for i in range(f.n_cols):
        lo = None if f.lb[i] == -INF else f.lb[i]
        hi = None if f.ub[i] == INF else f.ub[i]
        cat = pulp.LpBinary if f.integer[i] and lo == 0.0 and hi == 1.0 else (pulp.LpInteger if f.integer[i] else pulp.LpContinuous)
        cols.append(make(f"v{i}", lo, hi, cat))  # short names: task ids may hold any characters
    prob += pulp.LpAffineExpression([(cols[i], c) for i, c in enumerate(f.cost) if c != 0.0])
    for n, (idx, coef, lo, hi) in enumerate(f.rows):
        if n % 5000 == 0 and clock.elapsed > budget_s:
            raise BuildTimeout(f"handing the model to PuLP took more than {budget_s:.2f} s ({n} of {len(f.rows)} rows)")
        expr = pulp.LpAffineExpression(list(zip((cols[i] for i in idx), coef, strict=True)))
        if lo == hi:
            prob += pulp.LpConstraint(expr, pulp.LpConstraintEQ, f"r{n}", lo)
        else:
            if lo != -INF:
                prob += pulp.LpConstraint(expr, pulp.LpConstraintGE, f"r{n}", lo)
            if hi != INF:
                prob += pulp.LpConstraint(expr, pulp.LpConstraintLE, f"r{n}u" if lo != -INF else f"r{n}", hi)
    return prob, cols


class _LogTail(threading.Thread):
    """Reads CBC's log while it runs and reports each incumbent (CBC's clock, objective)."""

    def __init__(self, path: Path, report: Report, offset: float) -> None:
        super().__init__(daemon=True)
        self.path, self.report, self.offset = path, report, offset
        self.best = INF
        self.stop = threading.Event()
        self.text = ""

    def run(self) -> None:
        pos = 0
        while True:
            done = self.stop.is_set()
            pos = self._read(pos)
            if done:
                return
            self.stop.wait(0.05)

    def _read(self, pos: int) -> int:
        try:
            with self.path.open("r", errors="replace") as fh:
                fh.seek(pos)
                chunk = fh.read()
        except FileNotFoundError:
            return pos
        # Only whole lines: a line still being written is read again next time.
        cut = chunk.rfind("\n") + 1
        self.text += chunk[:cut]
        for m in _INCUMBENT.finditer(chunk[:cut]):
            obj, t = float(m.group(1)), float(m.group(2))
            if obj < self.best - 1e-9:
                self.best = obj
                self.report(self.offset + t, obj)
        return pos + len(chunk[:cut].encode("utf-8", errors="replace")) if cut else pos


def _cbc_command(params: SolveParams, limit: float, warm: bool, log: Path) -> pulp.LpSolver:
    return pulp.PULP_CBC_CMD(
        msg=False,
        timeLimit=limit,
        gapRel=params.gap if params.gap > 0 else None,
        threads=params.effective_threads,
        presolve=True,
        cuts=True,
        warmStart=warm,
        logPath=str(log),
        keepFiles=False,
        options=[f"randomCbcSeed {params.seed + 1}", f"randomSeed {params.seed + 1}"],
    )


def solve_cbc(
    f: Formulation, params: SolveParams, clock: Clock, warm: dict[int, float] | None, report: Report
) -> RawSolution:
    t_begin = time.perf_counter()
    prob, cols = to_pulp(f, clock, params.time_limit * 0.8)
    if warm is not None:
        for i, v in warm.items():
            cols[i].setInitialValue(v)
    limit = (clock.remaining - RESERVE_S - f.nnz / MPS_RATE) * OVERRUN
    if limit <= 0.01:
        return RawSolution(message="no time left for CBC after building the model")
    with tempfile.TemporaryDirectory(prefix="fleet-cbc-") as tmp:
        log = Path(tmp) / "cbc.log"
        with warnings.catch_warnings():
            # PuLP 3 deprecates PULP_CBC_CMD in favour of a separately installed CBC; the bundled
            # binary is the one this project uses on purpose.
            warnings.simplefilter("ignore", DeprecationWarning)
            cmd = _cbc_command(params, limit, warm is not None, log)
        tail = _LogTail(log, report, time.perf_counter() - t_begin)  # CBC's clock starts about here
        try:
            tail.start()
            prob.solve(cmd)
        except pulp.PulpSolverError as exc:
            return RawSolution(message=f"CBC failed: {exc}")
        finally:
            tail.stop.set()
            tail.join(timeout=2.0)
        text = tail.text or (log.read_text(errors="replace") if log.exists() else "")

    result_line = (m.group(1).strip() if (m := _RESULT.search(text)) else pulp.LpStatus.get(prob.status, "?"))
    sol = prob.sol_status
    if sol == pulp.LpSolutionInfeasible or prob.status == pulp.LpStatusInfeasible:
        return RawSolution(infeasible=True, message=f"CBC: {result_line}")
    if sol not in (pulp.LpSolutionOptimal, pulp.LpSolutionIntegerFeasible):
        return RawSolution(message=f"CBC: {result_line}")
    values = [c.varValue if c.varValue is not None else 0.0 for c in cols]
    objective = sum(c * values[i] for i, c in enumerate(f.cost))
    optimal = sol == pulp.LpSolutionOptimal and params.gap == 0
    bound: float | None = objective if optimal else None
    if sol == pulp.LpSolutionOptimal and params.gap > 0:
        bound = objective - params.gap * abs(objective)  # stopped at gapRel: CBC's gap is relative to |objective|
    if (m := _BOUND.search(text)) is not None:
        with contextlib.suppress(ValueError):
            bound = float(m.group(1))
    if optimal:
        message = ""
    elif sol == pulp.LpSolutionOptimal:
        message = f"CBC: stopped within the requested relative gap {params.gap:g}"
    else:
        message = f"CBC: {result_line} (incumbent, not proven optimal)"
    return RawSolution(values, objective, bound, optimal, False, message)
