"""Solves for the API under a hard wall-clock budget, in worker processes killed when they run over.

A solver's time limit is its own promise; a request must not depend on it. A mission at the edge of
the numeric range can keep a back-end going far past its limit, and a thread cannot be stopped, so
a stuck solve would hold its request (and the server's shutdown) for ever. Solves therefore run in
worker processes (`python -m fleet.web.budget`, kept between requests so OR-Tools is imported once
per worker), and a request waits for its answer at most `budget` seconds; a worker that runs over is
killed and replaced. Jobs and answers travel pickled over a pair of pipes of their own (stdout stays
free for whatever a solver prints).
"""

from __future__ import annotations

import atexit
import contextlib
import os
import pickle
import select
import struct
import subprocess
import sys
import threading
import time
from typing import Any

from fleet import errors
from fleet.errors import FleetError
from fleet.model import Mission, Result

#: Seconds a solve may take beyond its own time limit (building the model, verifying, pickling).
GRACE_S = 10.0
MAX_WORKERS = 4
_HEADER = struct.Struct("!Q")


class BudgetExceeded(FleetError):
    """The solve ran past its budget and was killed (mapped to 504)."""


class Busy(FleetError):
    """Every worker is taken (mapped to 429)."""


# -- the worker side ---------------------------------------------------------------------------


def _solve_and_verify(mission: Mission, solver: str, time_limit: float, seed: int) -> tuple[Result, dict[str, Any]]:
    from fleet.schedulers import solve, solver_name
    from fleet.verify import verify

    result = solve(mission, solver=solver_name(solver), time_limit=time_limit, seed=seed)
    if not result.feasible:
        return result, {"ok": False, "violations": []}
    report = verify(mission, result)
    return result, {"ok": report.ok, **report.to_dict()}


def _read_exact(fd: int, n: int) -> bytes | None:
    chunks, got = [], 0
    while got < n:
        chunk = os.read(fd, n - got)
        if not chunk:
            return None
        chunks.append(chunk)
        got += len(chunk)
    return b"".join(chunks)


def _serve(jobs: int, answers: int) -> None:
    import fleet.schedulers  # noqa: F401  (imported before the first job, not during its budget)

    while True:
        head = _read_exact(jobs, _HEADER.size)
        if head is None:
            return  # the server closed the pipe: it is gone or done with us
        body = _read_exact(jobs, _HEADER.unpack(head)[0])
        if body is None:
            return
        try:
            outcome: tuple[str, Any] = ("ok", _solve_and_verify(*pickle.loads(body)))
        except FleetError as exc:
            # Sent as parts: a pickled FleetError would come back without its field and source.
            outcome = ("fleet", (type(exc).__name__, exc.bare, exc.source, exc.field))
        except Exception as exc:
            outcome = ("crash", f"{type(exc).__name__}: {exc}")
        data = pickle.dumps(outcome)
        os.write(answers, _HEADER.pack(len(data)))
        view = memoryview(data)
        while view:
            view = view[os.write(answers, view):]


# -- the server side ---------------------------------------------------------------------------


class _Worker:
    def __init__(self) -> None:
        jobs_r, self.jobs = os.pipe()
        self.answers, answers_w = os.pipe()
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "fleet.web.budget", str(jobs_r), str(answers_w)],
            pass_fds=(jobs_r, answers_w),
            stdin=subprocess.DEVNULL,
            env=env,
        )
        os.close(jobs_r)
        os.close(answers_w)

    def ask(self, payload: bytes, deadline: float) -> bytes | None:
        """The answer, None when the deadline passed first; EOFError when the worker died."""
        os.write(self.jobs, _HEADER.pack(len(payload)))
        view = memoryview(payload)
        while view:
            view = view[os.write(self.jobs, view):]
        buf = b""
        need = _HEADER.size
        header_done = False
        while True:
            while len(buf) < need:
                left = deadline - time.monotonic()
                if left <= 0 or not select.select([self.answers], [], [], left)[0]:
                    return None
                chunk = os.read(self.answers, max(need - len(buf), 65536))
                if not chunk:
                    raise EOFError
                buf += chunk
            if header_done:
                return buf[:need]
            need = _HEADER.unpack(buf[: _HEADER.size])[0]
            buf = buf[_HEADER.size:]
            header_done = True

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait()
        for fd in (self.jobs, self.answers):
            with contextlib.suppress(OSError):
                os.close(fd)


_idle: list[_Worker] = []
_busy: set[_Worker] = set()
_lock = threading.Lock()


def _take() -> _Worker:
    with _lock:
        while _idle:
            w = _idle.pop()
            if w.proc.poll() is None:
                _busy.add(w)
                return w
            w.kill()
        if len(_busy) >= MAX_WORKERS:
            raise Busy(f"{MAX_WORKERS} solves are running; try again in a moment", field="solver")
        w = _Worker()
        _busy.add(w)
        return w


def _give_back(w: _Worker, healthy: bool) -> None:
    with _lock:
        _busy.discard(w)
        if healthy:
            _idle.append(w)
    if not healthy:
        w.kill()


def _rebuild(name: str, message: str, source: str | None, field: str | None) -> FleetError:
    cls = getattr(errors, name, None)
    if not (isinstance(cls, type) and issubclass(cls, FleetError)):
        cls = FleetError
    return cls(message, source=source, field=field)


def solve_checked(mission: Mission, solver: str, time_limit: float, seed: int) -> tuple[Result, dict[str, Any]]:
    """Schedule and verify in a worker within time_limit + GRACE_S seconds of wall clock, or raise
    BudgetExceeded (the worker is killed). Raises Busy when MAX_WORKERS solves already run."""
    budget = time_limit + GRACE_S
    deadline = time.monotonic() + budget
    w = _take()
    healthy = False
    try:
        try:
            answer = w.ask(pickle.dumps((mission, solver, time_limit, seed)), deadline)
        except (EOFError, OSError):
            raise FleetError(f"the {solver} solve ended without an answer (its worker exited)") from None
        if answer is None:
            raise BudgetExceeded(
                f"the {solver} solve (time limit {time_limit:g} s) did not finish within {budget:g} s and was "
                "stopped; the mission may lie outside the range where the solvers keep their time limit "
                "(very long durations or distances)",
                field="time_limit",
            )
        healthy = True
        kind, value = pickle.loads(answer)
    finally:
        _give_back(w, healthy)
    if kind == "fleet":
        raise _rebuild(*value)
    if kind == "crash":
        raise RuntimeError(f"the {solver} solve crashed: {value}")
    return value  # type: ignore[no-any-return]


def warm_up() -> None:
    """Start one worker ahead of the first request (it imports the schedulers meanwhile)."""
    with _lock:
        if not _idle and not _busy:
            _idle.append(_Worker())


def kill_all() -> None:
    """Stop every worker (server shutdown): a request waiting on one answers at once."""
    with _lock:
        idle, busy = list(_idle), list(_busy)
        _idle.clear()
    for w in idle:
        w.kill()
    for w in busy:  # their requests see the pipe close and give the worker back themselves
        if w.proc.poll() is None:
            w.proc.kill()


atexit.register(kill_all)

if __name__ == "__main__":
    _serve(int(sys.argv[1]), int(sys.argv[2]))
