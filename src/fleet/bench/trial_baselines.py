"""The baselines of the hardware trials, on a mission: no global schedule, or no timing model.

Both run in a small discrete-event loop over the mission's robots and tasks with the simulator's
physics (straight-line drives at the robot's speed, a task's work takes its duration, the same
noise model and fault kinds), and write their run as the coordinator's events, so that
`fleet.execution.summary.summarize` measures them exactly as it measures `fleet`.

- `decentralized` (PARTNR's decentralized baseline, each robot its own planner): a robot with
  nothing to do picks, from the shared world state, the nearest task it can do that is released
  (its predecessors are done), not done and not being worked on, preferring one whose place nobody
  is working at; it cannot see what the other robot has chosen until that robot starts working. At a single-server place that another robot
  is working at it picks another such task whose place is free, and waits there if there is none.
  A failed task goes back to the pool (retried by whoever picks it), up to `max_attempts` failures.
- `centralized` (SMART-LLM): one up-front allocation in list order, each task to the capable robot
  with the fewest tasks so far (ties in team order); each robot runs its list in order and starts
  a task (its drive included) once its predecessors have ended, as the generated script's thread
  joins do; no timing model and open loop, so a failed task is not retried and the script carries on.

Both obey the single-server rule where they work: a robot does not start work at a place whose
resource is in use, it waits there. The faults are the simulator's: a robot that goes offline
stops where it is; work it was doing is lost (the task is open again, and a centralized robot runs
it again when it is back), a drive goes on from where it stopped; a delay makes the running (or
next) call longer; a skill failure ends the running work (or fails the next one). Nothing is
replanned.
"""

from __future__ import annotations

import heapq
import math
import random
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from fleet.errors import InputError
from fleet.execution.scenario import Disturbance, Scenario
from fleet.model.mission import Mission

KINDS = ("decentralized", "centralized")
MAX_EVENTS = 100_000  # a livelock guard; a run that reaches it is cut


@dataclass
class _Call:
    skill: str  # "navigate" or "work"
    task: str
    end: float
    token: int
    target: str | None = None
    ok: bool = True
    started: float = 0.0


@dataclass
class _Robot:
    id: str
    speed: float
    location: str | None
    xy: tuple[float, float] | None
    online: bool = True
    task: str | None = None  # the task it is on (driving to it, waiting at it or working)
    call: _Call | None = None
    paused: tuple[_Call, float] | None = None  # (call, remaining seconds) while offline
    queue: list[str] = field(default_factory=list)  # centralized: its allocated list
    pending_delay: float = 0.0
    pending_factor: float = 1.0
    pending_failure: bool = False


class TrialLoop:
    def __init__(self, kind: str, mission: Mission, scenario: Scenario | None = None, seed: int = 0) -> None:
        if kind not in KINDS:
            raise InputError(f"unknown trial baseline {kind!r}; choose from {', '.join(KINDS)}", field="method")
        self.kind, self.m = kind, mission
        self.sc = scenario or Scenario()
        self.rng = random.Random(seed)
        self.now = 0.0
        self.seq = 0
        self.heap: list[tuple[float, int, str, Any]] = []
        self.events: list[dict[str, Any]] = []
        self.robots = {r.id: _Robot(r.id, r.speed, r.start, self._xy(r.start)) for r in mission.robots}
        self.state = {t.id: "pending" for t in mission.tasks}
        self.worker: dict[str, str] = {}  # running task -> robot
        self.failures = dict.fromkeys(self.state, 0)
        self.res_used = dict.fromkeys(mission.resources, 0)
        self.cut = ""

    # -- events --------------------------------------------------------------------------------
    def emit(self, kind: str, robot: str | None = None, task: str | None = None, **data: Any) -> None:
        self.seq += 1
        self.events.append({"seq": self.seq, "t": round(self.now, 6), "kind": kind, "robot": robot, "task": task,
                            "data": data})

    def push(self, t: float, kind: str, payload: Any) -> None:
        self.seq += 1
        heapq.heappush(self.heap, (t, self.seq, kind, payload))

    def _xy(self, loc: str | None) -> tuple[float, float] | None:
        xy = self.m.locations.get(loc) if loc is not None else None
        return None if xy is None else (float(xy[0]), float(xy[1]))

    def _position(self, r: _Robot) -> tuple[float, float] | None:
        c = r.call
        if c is None or c.skill != "navigate" or r.xy is None:
            return r.xy
        to = self._xy(c.target)
        if to is None or c.end <= c.started:
            return r.xy
        f = min(1.0, max(0.0, (self.now - c.started) / (c.end - c.started)))
        return (r.xy[0] + f * (to[0] - r.xy[0]), r.xy[1] + f * (to[1] - r.xy[1]))

    # -- the run ---------------------------------------------------------------------------------
    def run(self) -> list[dict[str, Any]]:
        self.emit("run_started", mission=self.m.name, robots=len(self.m.robots), tasks=len(self.m.tasks),
                  solver=self.kind)
        if self.kind == "centralized":
            self._allocate()
        for t in self.m.tasks:
            if not t.after:
                self._release(t.id)
        for k, d in enumerate(self.sc.disturbances):
            self.push(d.at, "disturbance", k)
        self._settle()
        n = 0
        while self.heap:
            n += 1
            if n > MAX_EVENTS:
                self.cut = f"cut at budget: {MAX_EVENTS} events"
                break
            at, _, kind, payload = heapq.heappop(self.heap)
            self.now = max(self.now, at)
            if kind == "call_end":
                rid, token = payload
                r = self.robots[rid]
                if r.call is not None and r.call.token == token:
                    self._call_end(r)
            elif kind == "disturbance":
                self._disturb(self.sc.disturbances[payload])
            elif kind == "online":
                self._online(self.robots[payload])
            self._settle()
        for tid, st in self.state.items():
            if st != "done":
                self.emit("task_impossible", task=tid, reason=f"not done when the run ended ({st})")
        self.emit("run_finished", makespan=max((e["t"] for e in self.events if e["kind"] == "task_done"), default=0.0))
        return self.events

    def _release(self, tid: str) -> None:
        if self.state[tid] == "pending":
            self.state[tid] = "released"
            self.emit("task_released", task=tid)

    def _allocate(self) -> None:
        count = dict.fromkeys(self.robots, 0)
        for t in self.m.tasks:
            capable = list(self.m.eligible_robots(t.id))
            if not capable:
                continue  # nobody can: it stays undone
            best = min(capable, key=lambda r: count[r])
            count[best] += 1
            self.robots[best].queue.append(t.id)

    # -- decisions ---------------------------------------------------------------------------------
    def _settle(self) -> None:
        """Let every idle online robot decide, in team order, until nobody changes anything."""
        changed = True
        while changed:
            changed = False
            for r in self.robots.values():
                if r.online and r.call is None and r.paused is None and self._decide(r):
                    changed = True

    def _decide(self, r: _Robot) -> bool:
        if r.task is not None:  # arrived (or waiting) at its task's place
            return self._try_start(r)
        tid = self._choose(r)
        if tid is None:
            return False
        r.task = tid
        loc = self.m.task(tid).location
        if loc is not None and loc != r.location:
            self._drive(r, loc)
            return True
        return self._try_start(r) or True

    def _choose(self, r: _Robot, exclude: frozenset[str] = frozenset()) -> str | None:
        if self.kind == "centralized":
            if r.queue and all(self.state[p] in ("done", "failed") for p in self.m.task(r.queue[0]).after):
                return r.queue.pop(0)
            return None
        open_ = [t.id for t in self.m.tasks if self.state[t.id] == "released" and t.id not in exclude
                 and self.m.is_eligible(r.id, t.id)]
        if not open_:
            return None
        order = {t: k for k, t in enumerate(open_)}
        return min(open_, key=lambda t: (self._busy(t), self._travel(r, self.m.task(t).location), order[t]))

    def _travel(self, r: _Robot, loc: str | None) -> float:
        there = self._xy(loc)
        if there is None or r.xy is None:
            return 0.0
        return math.hypot(there[0] - r.xy[0], there[1] - r.xy[1]) / r.speed

    def _busy(self, tid: str) -> bool:
        return any(self.res_used[u] >= self.m.resources[u] for u in self.m.task(tid).uses)

    def _try_start(self, r: _Robot) -> bool:
        tid = r.task
        assert tid is not None
        if self.state[tid] != "released":  # someone else did it or is doing it
            r.task = None
            return True
        if self._busy(tid):
            if self.kind == "decentralized":
                other = self._choose(r, exclude=frozenset({tid}))
                if other is not None and not self._busy(other):
                    r.task = None
                    self.robots[r.id].task = other
                    loc = self.m.task(other).location
                    if loc is not None and loc != r.location:
                        self._drive(r, loc)
                    return True
            return False  # it waits here until the place is free
        self._start_work(r, tid)
        return True

    # -- calls -----------------------------------------------------------------------------------
    def _duration(self, r: _Robot, nominal: float) -> float:
        noise = self.rng.gauss(0.0, self.sc.duration_noise) if self.sc.duration_noise > 0 else 0.0
        d = nominal * max(0.2, 1.0 + noise)
        d = d * r.pending_factor + r.pending_delay
        r.pending_factor, r.pending_delay = 1.0, 0.0
        return d

    def _drive(self, r: _Robot, loc: str, seconds: float | None = None) -> None:
        d = self._duration(r, self._travel(r, loc)) if seconds is None else seconds
        self.seq += 1
        r.call = _Call("navigate", r.task or "", self.now + d, self.seq, loc, started=self.now)
        self.emit("skill_started", r.id, r.task, skill="navigate", args={"target": loc}, robots=[r.id],
                  end=round(self.now + d, 6), from_xy=r.xy, to_xy=self._xy(loc))
        self.push(self.now + d, "call_end", (r.id, r.call.token))

    def _start_work(self, r: _Robot, tid: str) -> None:
        self.state[tid] = "running"
        self.worker[tid] = r.id
        for u in self.m.task(tid).uses:
            self.res_used[u] += 1
        self.emit("task_started", r.id, tid, robots=[r.id], attempt=self.failures[tid] + 1)
        d = self._duration(r, self.m.duration(tid, r.id))
        ok = not (self.sc.failure_rate and self.rng.random() < self.sc.failure_rate) and not r.pending_failure
        r.pending_failure = False
        self.seq += 1
        r.call = _Call("work", tid, self.now + d, self.seq, ok=ok, started=self.now)
        self.emit("skill_started", r.id, tid, skill="work", args={"seconds": round(d, 6)}, robots=[r.id],
                  end=round(self.now + d, 6))
        self.push(self.now + d, "call_end", (r.id, r.call.token))

    def _stop_work(self, r: _Robot) -> str:
        """The robot stops its task's work (it went offline): the task is open again."""
        c = r.call
        assert c is not None and c.skill == "work"
        r.call = None
        for u in self.m.task(c.task).uses:
            self.res_used[u] -= 1
        del self.worker[c.task]
        self.state[c.task] = "released"
        if self.kind == "centralized":
            r.queue.insert(0, c.task)  # its script runs the interrupted subtask again
        r.task = None
        return c.task

    def _call_end(self, r: _Robot) -> None:
        c = r.call
        assert c is not None
        r.call = None
        if c.skill == "navigate":
            r.location, r.xy = c.target, self._xy(c.target)
            self.emit("skill_finished", r.id, r.task, skill="navigate", args={"target": c.target}, ok=True,
                      location=c.target, to_xy=r.xy, robots=[r.id])
            return
        tid = c.task
        for u in self.m.task(tid).uses:
            self.res_used[u] -= 1
        del self.worker[tid]
        r.task = None
        self.emit("skill_finished", r.id, tid, skill="work", args={}, ok=c.ok,
                  reason="" if c.ok else "simulated skill failure", robots=[r.id])
        if c.ok:
            self.state[tid] = "done"
            self.emit("task_done", r.id, tid, robots=[r.id])
            for s in self.m.successors[tid]:
                if all(self.state[p] == "done" for p in self.m.task(s).after):
                    self._release(s)
            return
        self.failures[tid] += 1
        final = self.kind == "centralized" or self.failures[tid] >= self.sc.max_attempts
        self.state[tid] = "failed" if final else "released"
        self.emit("task_failed", r.id, tid, reason="work: simulated skill failure", final=final, robots=[r.id])

    # -- disturbances ------------------------------------------------------------------------------
    def _disturb(self, d: Disturbance) -> None:
        if d.robot is None or d.robot not in self.robots:
            return  # the kinds without a robot (new tasks, contradictions, obstacles) do not apply here
        r = self.robots[d.robot]
        if d.kind == "delay":
            if r.call is not None:
                extra = d.duration if d.duration is not None else (r.call.end - self.now) * ((d.factor or 1.0) - 1.0)
                self._extend(r, extra)
            elif d.duration is not None:
                r.pending_delay += d.duration
            else:
                r.pending_factor *= d.factor or 1.0
            self.emit("delay", r.id, r.task, extra_s=d.duration, factor=d.factor, duration=d.duration)
        elif d.kind == "robot_offline" and r.online:
            r.online = False
            pos = self._position(r)
            interrupted = []
            if r.call is not None and r.call.skill == "work":
                interrupted.append(self._stop_work(r))
            elif r.call is not None:
                c, r.call = r.call, None
                r.paused = (c, max(0.0, c.end - self.now))
                r.xy, r.location = pos, None
            self.emit("robot_offline", r.id, interrupted=interrupted, position=pos, duration=d.duration)
            if d.duration is not None:
                self.push(self.now + d.duration, "online", r.id)
        elif d.kind == "robot_online":
            self._online(r)
        elif d.kind == "skill_failure":
            if r.call is not None and r.call.skill == "work" and d.task in (None, r.call.task):
                self.seq += 1
                r.call.token, r.call.end, r.call.ok = self.seq, self.now, False
                self.push(self.now, "call_end", (r.id, r.call.token))
            else:
                r.pending_failure = True  # its next work fails

    def _extend(self, r: _Robot, extra: float) -> None:
        c = r.call
        assert c is not None
        self.seq += 1
        c.token, c.end = self.seq, c.end + extra
        self.push(c.end, "call_end", (r.id, c.token))

    def _online(self, r: _Robot) -> None:
        if r.online:
            return
        r.online = True
        self.emit("robot_online", r.id)
        if r.paused is not None:  # it was driving: it drives on from where it stopped
            c, rest = r.paused
            r.paused = None
            assert c.target is not None
            self._drive(r, c.target, seconds=rest)


def run_trial_baseline(kind: str, mission: Mission, scenario: Scenario | None = None,
                       seed: int = 0) -> tuple[list[dict[str, Any]], str]:
    """The run's events (the coordinator's vocabulary) and why it was cut ("" if it was not)."""
    loop = TrialLoop(kind, mission, scenario, seed)
    return loop.run(), loop.cut


def presence(events: list[dict[str, Any]] | list[Mapping[str, Any]], mission: Mission,
             end: float | None = None) -> dict[str, list[tuple[str, float, float]]]:
    """Per robot, (location, from, to) for every stay at a mission location while the robot is
    online: from the start, a drive's end there or its return online, until its next drive starts,
    it goes offline or the run ends."""
    t_end = end if end is not None else max((float(e["t"]) for e in events), default=0.0)
    here: dict[str, tuple[str, float] | None] = {r.id: (r.start, 0.0) if r.start else None for r in mission.robots}
    parked: dict[str, str | None] = {}  # robot -> where it stands while offline
    out: dict[str, list[tuple[str, float, float]]] = {r.id: [] for r in mission.robots}

    woke: set[str] = set()  # robots whose current stay began with their return online

    def leave(rid: str, t: float) -> str | None:
        stay = here[rid]
        if stay is not None and not (rid in woke and t - stay[1] <= 1e-6):  # woke up and drove off at once
            out[rid].append((stay[0], stay[1], t))
        here[rid] = None
        woke.discard(rid)
        return None if stay is None else stay[0]

    for e in events:
        rid, data, t = e.get("robot"), e.get("data") or {}, float(e["t"])
        if rid not in here:
            continue
        kind = e["kind"]
        if kind == "skill_started" and data.get("skill") == "navigate":
            stay = here[rid]
            if stay is not None and data.get("args", {}).get("target") != stay[0]:
                leave(rid, t)
        elif (kind == "skill_finished" and data.get("skill") == "navigate" and data.get("ok")
              and data.get("location") and here[rid] is None and rid not in parked):
            here[rid] = (str(data["location"]), t)
        elif kind == "robot_offline":
            parked[rid] = leave(rid, t)
        elif kind == "robot_online" and rid in parked:
            loc = parked.pop(rid)
            if loc is not None:
                here[rid] = (loc, t)
                woke.add(rid)
    for rid in here:
        leave(rid, t_end)
    return out


def single_server_places(mission: Mission) -> frozenset[str]:
    """Locations of tasks that use a resource of capacity 1: one robot at a time."""
    return frozenset(t.location for t in mission.tasks
                     if t.location is not None and any(mission.resources.get(u) == 1 for u in t.uses))


def conflicts(events: list[dict[str, Any]] | list[Mapping[str, Any]], mission: Mission) -> int:
    """Times two online robots stood at one single-server place at once (each overlapping pair of
    stays); a robot that is offline there is an obstacle, not a robot using the place."""
    places = single_server_places(mission)
    stays = [(rid, loc, a, b) for rid, ss in presence(events, mission).items() for loc, a, b in ss if loc in places]
    n = 0
    for i, (r1, l1, a1, b1) in enumerate(stays):
        for r2, l2, a2, b2 in stays[i + 1:]:
            if r1 != r2 and l1 == l2 and _overlap((a1, b1), (a2, b2)):
                n += 1
    return n


def _overlap(x: tuple[float, float], y: tuple[float, float], eps: float = 1e-6) -> bool:
    """Two stays overlap for a while, or one is a visit in passing strictly inside the other (a
    robot that arrives and leaves at once while the other is there); stays that only touch (one
    leaves as the other arrives) do not."""
    if min(x[1], y[1]) - max(x[0], y[0]) > eps:
        return True
    return any(b[1] - b[0] <= eps and a[0] + eps < b[0] and b[1] < a[1] - eps for a, b in ((x, y), (y, x)))


__all__ = ["KINDS", "TrialLoop", "conflicts", "presence", "run_trial_baseline", "single_server_places"]
