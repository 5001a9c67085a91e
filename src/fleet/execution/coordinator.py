"""The coordinator: dispatch, monitoring, replanning triggers, and the run's event stream.

The schedule fixes who does each task and in which order per robot, not wall-clock starts: a task
is released when its predecessors are done, and a robot starts it when it is at the head of the
robot's queue, the robot (and every team member) is there, and its resources are free. Idle robots
drive ahead to their next task's location. Everything that happens is an event: it updates the
world model at once and is written to the log when the simulated instant is complete, before the
commands of that instant are handed to the robots.

Replanning triggers: (i) a robot ran out of work while unstarted tasks it could do wait elsewhere
(`task_done`); (ii) a task overran its planned duration, or a reported delay, by more than the
threshold (`delay`); (iii) a skill failed (`skill_failure`); (iv) the thermal and visual readings
of one target disagree (`perception_contradiction`, which also adds re-inspection tasks); (v) a
new task (`new_task`); (vi) a robot went offline or came back (`robot_offline`, `robot_online`);
and newly reported obstacles (`obstacle`). At most one replan runs per simulated instant.

Resuming: a run is deterministic given its inputs and seed, so a resumed run re-executes from the
start against its own log: every regenerated event must match the logged one (kind, time, robot,
task), plans and agent decisions are taken from the log instead of being recomputed, and writing
resumes after the last logged event.
"""

from __future__ import annotations

import json
import math
import queue
import threading
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from fleet.errors import FleetError
from fleet.execution.agent import Agent, AgentPlan, DeterministicAgent
from fleet.execution.containers import DOOR_SKILLS, container_uses, without_containers
from fleet.execution.events import EventHook, EventStream, LogMismatch
from fleet.execution.fetch import ancestors, fetch_prefixes, fetch_waits, plan_view, sources
from fleet.execution.lanes import Motion, keep_right, length
from fleet.execution.replan import build_residual, choose, pinned_by_hands, route_ahead
from fleet.execution.scenario import Disturbance, Scenario, scenario_from_dict
from fleet.execution.simulator import DISTURBANCE, ONLINE, Simulator
from fleet.execution.skills import SKILLS, SkillCall, check, nominal_duration
from fleet.execution.world import EventLog, World, task_from_dict, task_to_dict
from fleet.model.mission import Mission
from fleet.model.scene import Scene
from fleet.model.schedule import Schedule
from fleet.robots.base import Work
from fleet.robots.inprocess import InProcessRobots
from fleet.schedulers import solve
from fleet.schedulers import solver_name as checked_solver
from fleet.verify import verify

#: how far short of a taken single-server place a robot waits for it (metres; a Spot is 1.1 m long)
HOLD_M = 2.5

__all__ = ["Coordinator", "EventHook", "Execution", "LogMismatch"]


@dataclass
class Execution:
    task: str
    robots: tuple[str, ...]
    calls: list[SkillCall]
    index: int = 0
    expected_end: float = 0.0

    @property
    def lead(self) -> str:
        return self.robots[0]


@dataclass
class Coordinator:
    mission: Mission
    log: EventLog
    run_id: str
    scenario: Scenario = field(default_factory=Scenario)
    seed: int = 0
    solver: str = "auto"
    time_limit: float = 2.0
    agent: Agent = field(default_factory=DeterministicAgent)
    actions: Mapping[str, Sequence[Mapping[str, Any]]] = field(default_factory=dict)
    scene: Scene | None = None
    schedule: Schedule | None = None
    on_event: EventHook | None = None
    stop: threading.Event | None = None
    speed: float | None = None
    replay: Sequence[Mapping[str, Any]] = ()
    inbox: queue.Queue[Disturbance | Mapping[str, Any]] | None = None  # live disturbances, handled between instants

    def __post_init__(self) -> None:
        self.world = World.initial(self.mission, self.scene)
        self.world.skill_times = dict(self.scenario.skill_times)
        self.sim = Simulator(self.seed, self.scenario.failure_rate, self.scenario.duration_noise)
        self.robots = InProcessRobots(self.sim)
        self.events = EventStream(self.log, self.run_id, self.world, self.clock, self.replay, self.on_event)
        self.execs: dict[str, Execution] = {}
        self.robot_exec: dict[str, str] = {}
        self.moving: dict[str, str] = {}  # robot -> location it is driving to ahead of its next task
        self.holds: dict[str, tuple[float, float]] = {}  # robots driving to a point short of a taken place (moving too)
        self.res_used: dict[str, int] = dict.fromkeys(self.mission.resources, 0)
        self.res_wait: dict[str, set[str]] = {}
        self.place_wait: set[str] = set()  # robots holding back from a taken single-server place
        # containers are held by windows around their open ... close calls (fleet.execution.containers)
        self.windows: dict[str, set[str]] = {}  # container -> robots between their open and the end of their close
        self.closing: dict[str, set[str]] = {}  # container -> robots whose close has started
        self.gated: dict[str, tuple[str, Execution]] = {}  # robot -> (container, execution) waiting at an open or close
        self.wake: set[str] = set()  # containers whose gated robots may go on
        uses_at: dict[str, set[str | None]] = {}
        for t in self.mission.tasks:
            for u in self.uses(t.id):
                uses_at.setdefault(u, set()).add(t.location)
        # A resource is a place's single server only if every task at the place uses it (a POI);
        # a container that tasks placing things there use (a drawer they fetch from) is not.
        self.place_of = {u: loc for u, locs in uses_at.items() if len(locs) == 1 and None not in locs
                         for loc in locs if all(u in self.uses(t.id) for t in self.mission.tasks if t.location == loc)}
        self.waiting_preds: dict[str, int] = {}
        self.triggers: list[tuple[str, str]] = []
        self.reported: dict[str, float] = {}  # task -> delay seconds reported while it ran
        self.contradict: set[str] = set()
        self.recheck_n = 0
        self.dirty: set[str] = set()
        self.stopped = False
        # moves that fetch ahead (fleet.execution.fetch); robots doing so; moves that must not any more
        hh = self.world.household
        plain = without_containers(self.mission, self.actions)
        self.prefixes = fetch_prefixes(plain, self.actions, hh.scene.object_index) if hh is not None else {}
        # move -> the earlier steps its fetch waits for
        self.waits = fetch_waits(plain, self.actions, self.prefixes, hh.scene.object_index if hh is not None else ())
        self.fetching: dict[str, Execution] = {}
        self.no_ahead: set[str] = set()
        self.fetched_from: dict[str, tuple[str, str]] = {}  # task -> where its object was (relation, target)
        self.putting_back: dict[str, str] = {}  # robot -> the task whose object it is putting back
        self.put_failures: dict[str, int] = {}  # task -> failed attempts to put its object back

    def uses(self, tid: str) -> tuple[str, ...]:
        """The resources a task holds from start to end: its uses less the containers it opens or closes."""
        t = self.world.mission.task(tid)
        drop = container_uses(t.uses, self.actions.get(tid) or ())
        return tuple(u for u in t.uses if u not in drop)

    # -- events -------------------------------------------------------------------------------
    def clock(self) -> float:
        return self.sim.now

    @property
    def replaying(self) -> bool:
        return self.events.replaying

    def emit(self, kind: str, robot: str | None = None, task: str | None = None, data: dict[str, Any] | None = None) -> dict[str, Any]:
        return self.events.emit(kind, robot, task, data)

    def command(self, fn: Callable[[], None]) -> None:
        self.events.command(fn)

    def flush(self) -> None:
        self.events.flush()

    # -- the run ------------------------------------------------------------------------------
    def run(self) -> World:
        m = self.mission
        self.emit("run_started", data={"mission": m.name, "robots": len(m.robots), "tasks": len(m.tasks),
                                       "seed": self.seed, "solver": self.solver, "agent": self.agent.name})
        self.initial_plan()
        for task in m.tasks:
            self.waiting_preds[task.id] = len(task.after)
            if not task.after:
                self.emit("task_released", task=task.id)
        self.sim.schedule_all(self.scenario.disturbances)
        self.dirty.update(m.robot_ids)
        self.settle()
        self.flush()
        wall0, sim0 = time.perf_counter(), 0.0
        paced = False
        while True:
            if self.stop is not None and self.stop.is_set():
                self.stopped = True
                break
            self.take_injections()
            t_next = self.sim.peek_live_time()
            if t_next is None:
                break
            if self.speed and not self.replaying:
                if not paced:
                    wall0, sim0, paced = time.perf_counter(), self.sim.now, True
                if self.pace(wall0, sim0, t_next):
                    continue  # something was injected meanwhile: handle it at the current time first
                if self.stopped:
                    break
            nxt = self.sim.pop_instant()
            if nxt is None:
                break
            for kind, payload in nxt[1]:
                getattr(self, f"_sim_{kind}")(payload)
            self.settle()
            self.flush()
        if not self.stopped:
            self.finish()
        return self.world

    def pace(self, wall0: float, sim0: float, t_next: float) -> bool:
        """Sleep until t_next in paced time; True when an injection arrived first (the clock then
        stands at the simulated time that has passed)."""
        assert self.speed
        while True:
            wait = wall0 + (t_next - sim0) / self.speed - time.perf_counter()
            if wait <= 0:
                return False
            if self.inbox is not None and not self.inbox.empty():
                # Rounded as the log stores it, so a resumed run stands at exactly the same time.
                self.sim.now = round(min(t_next, sim0 + (time.perf_counter() - wall0) * self.speed), 6)
                return True
            slice_s = min(wait, 0.05) if self.inbox is not None else wait
            if self.stop is not None:
                if self.stop.wait(slice_s):
                    self.stopped = True
                    return False
            else:
                time.sleep(slice_s)

    def take_injections(self) -> None:
        """Disturbances sent while the run is live (e.g. from the dashboard) are events too, so a
        resumed run meets them at the same point of its log."""
        if self.replaying:
            while (logged := self.events.peek()) is not None and logged["kind"] in ("injected", "injection_rejected"):
                self.sim.now = max(self.sim.now, float(logged["t"]))
                if logged["kind"] == "injected":
                    self.inject(scenario_from_dict({"disturbances": [logged["data"]]}).disturbances[0])
                else:
                    self.emit("injection_rejected", data=dict(logged["data"]))
                    self.flush()
            return
        while self.inbox is not None and not self.inbox.empty():
            item = self.inbox.get_nowait()
            # A Disturbance (Python callers) or its dict form (the dashboard); no `at`, or one that
            # has passed, means now; a later `at` is kept and the disturbance strikes then.
            raw = item.to_dict() if isinstance(item, Disturbance) else dict(item)
            at = raw.get("at")
            if at is None or (isinstance(at, int | float) and not isinstance(at, bool) and at < self.sim.now):
                raw["at"] = round(self.sim.now, 6)
            try:
                d = scenario_from_dict({"disturbances": [raw]}).disturbances[0]
                Scenario(disturbances=(d,)).check(self.world.mission)
            except FleetError as exc:
                self.emit("injection_rejected", data={**json.loads(json.dumps(raw, default=str)), "reason": str(exc)})
                self.flush()
                continue
            self.inject(d)

    def inject(self, d: Disturbance) -> None:
        self.emit("injected", data=d.to_dict())
        if d.at > self.sim.now + 1e-9:
            self.sim.push(d.at, DISTURBANCE, "late", d)  # replayed the same way on resume
        else:
            self.disturb(d)
            self.settle()
        self.flush()

    def settle(self) -> None:
        """End of an instant: one replan for all triggers, then start whatever can start."""
        while self.triggers or self.dirty or self.wake:
            if self.triggers:
                self.replan()
            woken, self.wake = self.wake, set()
            for rid in sorted(r for r, (c, _) in self.gated.items() if c in woken):
                ex = self.gated.pop(rid)[1]
                if self.fetching.get(rid) is ex:
                    self.next_fetch(rid)
                else:
                    self.next_call(ex)
            for rid in sorted(self.dirty):
                self.dirty.discard(rid)
                self.advance(rid)

    def finish(self) -> None:
        for tid, ts in self.world.tasks.items():
            if ts.state in ("pending", "released"):
                self.emit("task_impossible", task=tid, data={"reason": "not started when the run ended (no robot could take it)"})
        self.emit("run_finished", data={"makespan": self.makespan()})
        self.flush()
        self.log.set_status(self.run_id, "finished")

    def makespan(self) -> float:
        ends = [ts.end for ts in self.world.tasks.values() if ts.end is not None and ts.state == "done"]
        return round(max(ends, default=0.0), 6)

    # -- plans -------------------------------------------------------------------------------
    def initial_plan(self) -> None:
        if self.replaying:
            self.emit("plan")
            return
        started = time.perf_counter()
        if self.schedule is not None:
            assignments, solver_name, message = list(self.schedule.assignments), "given", "schedule given with the mission"
        else:
            view = self.view(self.mission)
            result = solve(view, solver=checked_solver(self.solver), time_limit=self.time_limit, seed=self.seed)
            if not result.feasible:
                result = solve(view, solver="greedy", time_limit=self.time_limit, seed=self.seed)
            if not result.feasible:
                raise FleetError(f"no initial plan: {result.message}")
            assignments, solver_name, message = list(result.schedule.assignments), result.solver, result.message
        latency = time.perf_counter() - started
        self.emit("plan", data={
            "solver": solver_name, "message": message, "latency_s": round(latency, 6),
            "verified": verify(self.view(self.mission), Schedule.of(self.mission.name, assignments)).ok,
            "assignments": [[a.task, a.robot, round(a.start, 6), round(a.end, 6)] for a in assignments],
        })

    def view(self, mission: Mission, places: Sequence[str] = ()) -> Mission:
        """The mission as the schedulers see it: moves that fetch ahead with their fetch as travel."""
        w = self.world
        if w.household is None:
            return mission
        mission = without_containers(mission, self.actions)
        if not self.prefixes:
            return mission
        live = {t: k for t, k in self.prefixes.items() if t not in self.no_ahead and t in mission.task_index}
        holders = {ex.task: r for r, ex in self.fetching.items()}
        for rid, obj in w.household.holding.items():
            for t in live:
                if obj and self.actions[t][0].get("args", {}).get("target") == obj:
                    holders.setdefault(t, rid)
        return plan_view(mission, self.actions, live, w.household, w.skill_times, places, holders, self.moved(live))

    def moved(self, tasks: Iterable[str]) -> dict[str, str]:
        """task -> where an earlier step not yet done will put the object it goes to first (a move's
        fetch starts there; another task, say switching the object on, is done there)."""
        w = self.world
        done = [t for t, ts in w.tasks.items() if ts.state == "done"]
        before = {t: self.waits[t] if t in self.prefixes else ancestors(w.mission, t) for t in tasks
                  if (self.actions.get(t) or [{}])[0].get("skill") == "navigate"}
        return sources(w.mission, self.actions, before, done)

    def planned(self) -> dict[str, tuple[tuple[str, ...], float, float]]:
        return {tid: ts.planned for tid, ts in self.world.tasks.items() if ts.planned is not None}

    def replan(self) -> None:
        triggers, self.triggers = self.triggers, []
        trigger = triggers[0][0]
        if self.replaying:
            ev = self.emit("replan")
            self._after_replan(ev["data"])
            return
        started = time.perf_counter()
        w, now = self.world, self.sim.now
        running = {tid: (ex.robots, ex.expected_end) for tid, ex in self.execs.items()}
        routes = {tid: route_ahead(ex.calls, ex.index) for tid, ex in self.execs.items()}
        # A robot on its way is where it is now; with a travel table (no coordinates), at its destination.
        table = w.mission.travel is not None
        positions = {rid: ((self.moving[rid] if table else None) if rid in self.moving else rs.location, rs.position(now))
                     for rid, rs in w.robots.items()}
        for rid in w.robots:
            home = self.yield_target(rid)
            if home is not None:  # it has to clear the place: plan it from where it waits (yield_place)
                positions[rid] = (home, w.xy_of(home))
        # Tasks given up only for want of an online robot are reconsidered at every replan.
        revive = [tid for tid, ts in w.tasks.items() if ts.state == "impossible" and _for_want_of_robot(ts.reason)]
        states = {tid: ("pending" if tid in revive else ts.state) for tid, ts in w.tasks.items()}
        affected = [d for kind, d in triggers if kind in ("new_task", "perception_contradiction")]
        planned = self.planned()
        res = build_residual(
            self.view(w.mission, [p for p, _ in positions.values() if p is not None]), now=now, states=states, running=running, online=[r for r, rs in w.robots.items() if rs.online],
            positions=positions, planned=planned, affected=[tid for d in affected for tid in d.split(",") if tid],
            routes=routes, pinned=pinned_by_hands(w.household.holding, self.actions, states) if w.household else None,
        )
        reoptimize = any(self.scenario.reoptimizes(kind, len(res.mission.tasks)) for kind, _ in triggers)
        choice = choose(res, planned, solver=self.solver, time_limit=self.time_limit, seed=self.seed,
                        stability=self.scenario.stability, reoptimize=reoptimize)
        latency = time.perf_counter() - started
        verified = choice.source == "none" or verify(res.mission, Schedule.of(res.mission.name, choice.assignments)).ok
        revived = [tid for tid in revive if tid not in res.impossible]
        data = {
            "trigger": trigger,
            "triggers": [list(x) for x in triggers],
            "latency_s": round(latency, 6),
            "source": choice.source,
            "reoptimized": reoptimize,
            "verified": verified,
            "score": None if choice.score == float("inf") else round(choice.score, 6),
            "moved": choice.moved,
            "message": choice.message,
            "rescored": res.rescored,
            "dropped_windows": res.dropped_windows,
            "impossible": {k: v for k, v in res.impossible.items() if states[k] != "impossible" or k in revive},
            "revived": revived,
            "assignments": [[a.task, a.robot, round(a.start + now, 6), round(a.end + now, 6)] for a in choice.assignments]
            if choice.source != "none" else [[t, r, s, e] for t, (rs, s, e) in planned.items() for r in rs],
        }
        ev = self.emit("replan", data=data)
        self._after_replan(ev["data"])

    def _after_replan(self, data: Mapping[str, Any]) -> None:
        for tid in data.get("impossible") or {}:
            self.execs.pop(tid, None)
        for tid in data.get("revived") or []:
            if all(self.world.tasks[p].state == "done" for p in self.world.mission.task(tid).after):
                self.emit("task_released", task=tid)
        self.dirty.update(r for r, rs in self.world.robots.items() if rs.online)

    # -- dispatch ------------------------------------------------------------------------------
    def head(self, rid: str) -> str | None:
        q = self.world.queues.get(rid, [])
        while q and self.world.tasks[q[0]].state not in ("pending", "released"):
            q.pop(0)
        return q[0] if q else None

    def idle(self, rid: str) -> bool:
        rs = self.world.robots[rid]
        return rs.online and rid not in self.robot_exec and rid not in self.moving and rid not in self.fetching

    def advance(self, rid: str) -> None:
        if not self.idle(rid):
            return
        tid = self.head(rid)
        if tid is None:
            return
        w = self.world
        task = w.mission.task(tid)
        rs = w.robots[rid]
        if self.fetch_ahead(rid, tid) or self.put_back(rid, tid):
            return
        if tid in self.prefixes and w.tasks[tid].state != "released" and w.household is not None \
                and w.household.holding.get(rid) == self.actions[tid][0].get("args", {}).get("target"):
            return  # fetched: it carries the object over once the task is released (a carried object is in the room)
        start = self.start_place(tid)
        if start is not None and rs.location != start:
            if start == task.location and self.place_taken(rid, task):
                self.hold(rid, tid, start)
                return  # woken when the place's resource is released or a robot moves or comes back
            self.make_room(rid, start)
            self.drive(rid, tid, start)
            return
        if start is not None:
            if self.yield_place(rid, start):
                return
            self.make_room(rid, start)  # it is here for a task: robots with nothing more to do here leave
        ts = w.tasks[tid]
        if ts.state != "released":
            return
        team = ts.planned[0] if ts.planned else (rid,)
        for r in team:
            if not self.idle(r) or self.head(r) != tid or (start is not None and w.robots[r].location != start):
                return
        for u in self.uses(tid):
            if self.res_used[u] >= w.mission.resources[u]:
                self.res_wait.setdefault(u, set()).update(team)
                return
        self.start_task(tid, tuple(team))

    def fetch_ahead(self, rid: str, tid: str) -> bool:
        """A move that fetches ahead (fleet.execution.fetch) starts with the fetch as soon as it is
        the robot's next task, its predecessors done or not: the drive to the object and the fetch
        skills. The task itself (the carry and the placement) starts there once it is released:
        a carried object already counts as in the destination's room."""
        w = self.world
        hh = w.household
        k = self.prefixes.get(tid)
        if k is None or hh is None or tid in self.no_ahead or w.tasks[tid].state not in ("pending", "released"):
            return False
        if any(w.tasks[a].state != "done" for a in self.waits.get(tid, ())):
            return False  # an earlier step still handles its object: the robot waits where that leaves it
        obj = self.actions[tid][0].get("args", {}).get("target")
        opens = {c.get("args", {}).get("target") for c in self.actions[tid][1:k] if c.get("skill") == "open"}
        if hh.holding.get(rid) is not None or not isinstance(obj, str) or hh.placement.get(obj) is None \
                or not (hh.placement[obj].relation in ("on", "floor")
                        or (hh.placement[obj].relation == "within" and hh.placement[obj].target in opens)):
            return False  # hands full, or the object held or inside something the fetch does not open (it could not go back)
        self.fetched_from[tid] = (hh.placement[obj].relation, hh.placement[obj].target)
        robot = w.mission.robot(rid)
        plan = self.agent.plan(w.mission.task(tid), robot, w, w.mission.duration(tid, rid), self.actions[tid])
        calls = plan.calls[:k]
        if not calls or calls[0].skill != "navigate":
            return False
        self.fetching[rid] = Execution(tid, (rid,), list(calls))
        self.next_fetch(rid)
        return True

    def put_back(self, rid: str, tid: str) -> bool:
        """A robot that holds an object it fetched ahead for another task than its next one (a
        replan gave it other work first, say for a robot gone offline) puts it back where it was,
        so its hands are free; that move then runs whole."""
        w = self.world
        hh = w.household
        held = hh.holding.get(rid) if hh is not None else None
        if held is None:
            return False
        mine = next((t for t in self.prefixes if t != tid and t in self.fetched_from
                     and self.actions[t][0].get("args", {}).get("target") == held), None)
        if mine is None or (self.actions.get(tid) or [{}])[0].get("args", {}).get("target") == held:
            return False
        relation, target = self.fetched_from[mine]  # kept until the object is back: a failed put-back is retried
        self.no_ahead.add(mine)
        self.putting_back[rid] = mine
        call = SkillCall("place", {"object": held, "relation": "on" if relation == "floor" else relation, "target": target})
        calls = [call]
        if relation == "within" and w.household is not None and target in w.household.is_open:
            calls = [SkillCall("open", {"target": target}), call, SkillCall("close", {"target": target})]
        self.fetching[rid] = Execution(mine, (rid,), calls)
        self.next_fetch(rid)
        return True

    def next_fetch(self, rid: str) -> None:
        w = self.world
        ex = self.fetching[rid]
        if ex.index >= len(ex.calls):
            del self.fetching[rid]
            if rid in self.putting_back:
                self.fetched_from.pop(self.putting_back.pop(rid), None)
            self.dirty.add(rid)
            return
        call = ex.calls[ex.index]
        if call.skill in DOOR_SKILLS and self.gate(ex, str(call.args.get("target"))):
            return
        robot = w.mission.robot(rid)
        outcome = check(call, robot, w)
        if not outcome:
            self.emit("skill_finished", robot=rid, task=ex.task, data={
                "skill": call.skill, "args": dict(call.args), "ok": False, "reason": f"precondition failed: {outcome.reason}",
                "robots": [rid], "ahead": True})
            self.stop_fetch(rid)
            return
        nominal = nominal_duration(call, robot, w)
        target = self._fetch_place(call)
        data: dict[str, Any] = {"skill": call.skill, "args": dict(call.args), "robots": [rid], "ahead": True}
        if target is not None:
            nominal = self._route(rid, target, nominal, data)
        data["end"] = round(self.sim.now + nominal, 6)
        ex.expected_end = self.sim.now + nominal
        self.emit("skill_started", robot=rid, task=ex.task, data=data)
        work = Work(ex.task, call.skill, target, None, nominal, fallible=call.skill != "navigate")
        self.command(lambda: self._start_skill(rid, work))

    def _fetch_place(self, call: SkillCall) -> str | None:
        """The mission location a fetch's drive goes to: its target, or the place of the object it drives to."""
        w = self.world
        if call.skill != "navigate":
            return None
        target = str(call.args.get("target"))
        if target not in w.mission.location_ids and w.household is not None and target in w.household.placement:
            target = w.household.place_of(target)
        return target if target in w.mission.location_ids else None

    def stop_fetch(self, rid: str) -> None:
        """A fetch ahead that failed: the move runs whole when it starts (and replans see it so)."""
        ex = self.fetching.pop(rid)
        self.leave_all(rid)
        if rid in self.putting_back:
            mine = self.putting_back.pop(rid)
            self.put_failures[mine] = self.put_failures.get(mine, 0) + 1
            if self.put_failures[mine] >= self.scenario.max_attempts:
                self.fetched_from.pop(mine, None)  # given up: the robot keeps it
        self.no_ahead.add(ex.task)
        self.dirty.add(rid)
        self.triggers.append(("skill_failure", ex.task))

    def start_place(self, tid: str) -> str | None:
        """Where a task begins: its location, or, when its calls begin with a drive elsewhere (pick
        at A, place at the task's location B), the place of that drive's target."""
        w = self.world
        task = w.mission.task(tid)
        calls = self.actions.get(tid) or ()
        if not calls or calls[0].get("skill") != "navigate":
            return task.location
        ahead = self.moved([tid]).get(tid)
        if ahead in w.mission.location_ids:
            return ahead  # where an earlier step will put the object
        target = calls[0].get("args", {}).get("target")
        hh = w.household
        if hh is not None and isinstance(target, str) and target in hh.placement and hh.placement[target].relation == "held":
            return task.location  # in someone's hands: nowhere to go ahead to
        place = hh.place_of(target) if hh is not None and isinstance(target, str) else target
        return place if place in w.mission.location_ids else task.location

    def place_taken(self, rid: str, task: Any) -> bool:
        """A single-server place (a resource that the tasks at one location, and only they, all use) is taken while
        as many other robots as it has units work at it, drive to it, or stand at it about to start
        a task there: a robot then waits where it is rather than crowd the place. A robot that is
        offline there does not hold it (its outage may never end)."""
        w = self.world
        loc = task.location
        for u in self.uses(task.id):
            if self.place_of.get(u) != loc:
                continue
            there = 0
            for r, rs in w.robots.items():
                if r == rid:
                    continue
                if r in self.moving:
                    there += self.moving[r] == loc
                elif r in self.robot_exec:
                    there += w.mission.task(self.robot_exec[r]).location == loc
                elif rs.online and rs.location == loc:
                    nxt = self.head(r)
                    there += nxt is not None and w.mission.task(nxt).location == loc
            if max(there, self.res_used[u]) >= w.mission.resources[u]:
                self.res_wait.setdefault(u, set()).add(rid)
                self.place_wait.add(rid)
                return True
        return False

    def yield_place(self, rid: str, loc: str) -> bool:
        """A robot standing at a single-server place that another robot works at or drives to (it
        came back online there, and the place was free while it was offline) waits at its start
        instead, and comes back when the place is free."""
        if self.world.robots[rid].location != loc:
            return False
        home = self.yield_target(rid)
        if home is None:
            return False
        self.drive(rid, self.head(rid), home)
        return True

    def yield_target(self, rid: str) -> str | None:
        """The start an idle robot standing at a single-server place must clear it to (another
        robot works at the place or drives to it), or None."""
        w = self.world
        loc = w.robots[rid].location
        if not self.idle(rid) or loc is None or loc not in self.place_of.values():
            return None
        busy = any(r != rid and w.mission.task(t).location == loc for r, t in self.robot_exec.items()) \
            or any(r != rid and target == loc for r, target in self.moving.items())
        home = w.mission.robot(rid).start
        if not busy or home is None or home == loc or home not in w.mission.location_ids or home in self.place_of.values():
            return None
        return home

    def make_room(self, rid: str, loc: str) -> None:
        """Robots parked at a single-server place with nothing more to do there drive back to
        their start when another robot heads for the place or is there for a task, so it is not
        crowded."""
        w = self.world
        if loc not in self.place_of.values():
            return
        for r, rs in w.robots.items():
            if r == rid or not self.idle(r) or rs.location != loc:
                continue
            nxt = self.head(r)
            home = w.mission.robot(r).start
            if (nxt is None or w.mission.task(nxt).location is None) and home is not None and home != loc \
                    and home in w.mission.location_ids and home not in self.place_of.values():
                self.drive(r, nxt, home)

    def hold(self, rid: str, tid: str, place: str) -> None:
        """A robot that waits for a taken single-server place drives up to HOLD_M short of it, on
        its way there, and waits at that point (off the place, so not in conflict with the robot at
        it). Only on open sites: in a household a robot is always at a room, furniture or object."""
        w = self.world
        here, there = w.robots[rid].position(self.sim.now), w.xy_of(place)
        if w.household is not None or here is None or there is None:
            return
        d = math.dist(here, there)
        if d <= HOLD_M + 1e-6:
            return
        f = HOLD_M / d
        point = (there[0] + f * (here[0] - there[0]), there[1] + f * (here[1] - there[1]))
        nominal = (d - HOLD_M) / w.mission.robot(rid).speed
        self.moving[rid] = place
        self.holds[rid] = point
        data: dict[str, Any] = {"skill": "navigate", "args": {"target": place}, "ahead": True, "hold_m": HOLD_M}
        nominal = self._route(rid, point, nominal, data)
        self.emit("skill_started", robot=rid, task=tid, data=data)
        self.command(lambda: self._start_skill(rid, Work(None, "navigate", place, None, nominal, fallible=False)))

    def drive(self, rid: str, tid: str | None, target: str) -> None:
        w = self.world
        self.dirty.update(self.place_wait)  # a robot leaving may free a place another one waits for
        self.place_wait.clear()
        robot = w.mission.robot(rid)
        call = SkillCall("navigate", {"target": target})
        nominal = nominal_duration(call, robot, w)
        self.moving[rid] = target
        data: dict[str, Any] = {"skill": "navigate", "args": dict(call.args), "ahead": True}
        nominal = self._route(rid, target, nominal, data)
        self.emit("skill_started", robot=rid, task=tid, data=data)
        self.command(lambda: self._start_skill(rid, Work(None, "navigate", target, None, nominal, fallible=False)))

    def _route(self, rid: str, target: str | tuple[float, float], nominal: float, data: dict[str, Any]) -> float:
        """Fill a drive's from/to (and keep-right via points, `fleet.execution.lanes`) into its
        skill_started data; the drive's duration, longer by the detour's share. `target`: a
        location or a point."""
        w = self.world
        now = self.sim.now
        start, goal = w.robots[rid].position(now), (w.xy_of(target) if isinstance(target, str) else target)
        data["from_xy"], data["to_xy"] = start, goal
        if start is not None and goal is not None and nominal > 0 and w.household is None:  # open sites: households drive by doors
            others: list[Motion] = []
            for r, rs in w.robots.items():
                if r != rid and rs.motion is not None:
                    others.append(rs.motion)
                elif r != rid and rs.xy is not None:
                    others.append((now, math.inf, (rs.xy, rs.xy)))  # standing (or offline) where it is
            path = keep_right(start, goal, now, nominal, others)
            if len(path) > 2:
                data["via_xy"] = [list(p) for p in path[1:-1]]
                nominal *= length(path) / length((start, goal))
        data["end"] = round(now + nominal, 6)
        return nominal

    def _start_skill(self, rid: str, work: Work) -> None:
        self.robots.dispatch(rid, [work], 1)

    def start_task(self, tid: str, team: tuple[str, ...]) -> None:
        w = self.world
        task = w.mission.task(tid)
        for u in self.uses(tid):
            self.res_used[u] += 1
        duration = w.mission.team_duration(tid, team)
        if self.replaying:
            ev = self.emit("task_started", robot=team[0], task=tid)
            calls = [SkillCall.from_dict(c) for c in ev["data"]["calls"]]
        else:
            plan: AgentPlan = self.agent.plan(task, w.mission.robot(team[0]), w, duration, self.actions.get(tid))
            calls = plan.calls
            self.emit("task_started", robot=team[0], task=tid, data={"robots": list(team), "attempt": w.tasks[tid].attempts + 1,
                                                                    **plan.to_dict()})
        # The robot is already there: the leading drive is a no-op.
        start = self.start_place(tid)
        calls = [c for i, c in enumerate(calls) if not (i == 0 and c.skill == "navigate" and c.args.get("target") in (task.location, start)
                                                         and w.robots[team[0]].location == start)]
        ex = Execution(tid, team, calls)
        self.execs[tid] = ex
        for r in team:
            self.robot_exec[r] = tid
        self.next_call(ex)

    def next_call(self, ex: Execution) -> None:
        w = self.world
        if ex.index >= len(ex.calls):
            self.complete(ex)
            return
        call = ex.calls[ex.index]
        if w.household is not None and call.skill in DOOR_SKILLS and self.gate(ex, str(call.args.get("target"))):
            return
        robot = w.mission.robot(ex.lead)
        outcome = check(call, robot, w)
        if not outcome:
            self.emit("skill_finished", robot=ex.lead, task=ex.task, data={
                "skill": call.skill, "args": dict(call.args), "ok": False, "reason": f"precondition failed: {outcome.reason}",
                "robots": list(ex.robots)})
            self.fail(ex, f"{call.skill}: precondition failed: {outcome.reason}")
            return
        nominal = nominal_duration(call, robot, w)
        rest = sum(nominal_duration(c, robot, w) for c in ex.calls[ex.index + 1:] if c.skill != "navigate")
        target = call.args.get("target") if call.skill == "navigate" else None
        data: dict[str, Any] = {"skill": call.skill, "args": dict(call.args), "robots": list(ex.robots)}
        if target is not None and target in w.mission.location_ids:
            nominal = self._route(ex.lead, target, nominal, data)
            self.dirty.update(self.place_wait)
            self.place_wait.clear()
        data["end"] = round(self.sim.now + nominal, 6)
        ex.expected_end = self.sim.now + nominal + rest
        self.emit("skill_started", robot=ex.lead, task=ex.task, data=data)
        work = Work(ex.task, call.skill, target, None, nominal, fallible=call.skill != "navigate")
        self.command(lambda: self._start_skill(ex.lead, work))

    def complete(self, ex: Execution) -> None:
        w = self.world
        self._release(ex)
        self.emit("task_done", robot=ex.lead, task=ex.task, data={"robots": list(ex.robots)})
        ts = w.tasks[ex.task]
        if ts.planned is not None and ts.start is not None:
            # Delays already reported (and replanned for) while it ran do not count twice.
            overrun = (ts.end or 0.0) - ts.start - (ts.planned[2] - ts.planned[1]) - self.reported.pop(ex.task, 0.0)
            if overrun > self.scenario.delay_threshold:
                self.triggers.append(("delay", ex.task))
        for s in w.mission.successors[ex.task]:
            if w.tasks[s].state == "pending" and all(w.tasks[p].state == "done" for p in w.mission.task(s).after):
                self.emit("task_released", task=s)
                planned_s = w.tasks[s].planned
                if planned_s is not None:
                    self.dirty.update(planned_s[0])
        for r, q in w.queues.items():
            if q and ex.task in self.waits.get(q[0], ()):
                self.dirty.add(r)  # its next move may fetch now
        for r in ex.robots:
            if self.head(r) is None and self.could_help(r):
                self.triggers.append(("task_done", ex.task))
                break

    def could_help(self, rid: str) -> bool:
        """Cheap test for trigger (i): unstarted work this idle robot could do waits in another queue."""
        w = self.world
        for other, q in w.queues.items():
            if other == rid or not w.robots[other].online:
                continue
            for tid in q[1:] if other in self.moving else q:  # a robot on its way keeps its next task
                if w.tasks[tid].state in ("pending", "released") and w.mission.is_eligible(rid, tid) \
                        and w.mission.task(tid).team_size == 1:
                    return True
        return False

    def fail(self, ex: Execution, reason: str) -> None:
        w = self.world
        self._release(ex)
        attempts = w.tasks[ex.task].attempts
        # Only failed skills count: a start cut short by a robot going offline is not a failure.
        final = w.tasks[ex.task].failures + 1 >= self.scenario.max_attempts
        self.emit("task_failed", robot=ex.lead, task=ex.task, data={
            "reason": reason, "attempt": attempts, "final": final, "robots": list(ex.robots)})
        if final:
            self._cascade(ex.task)
        self.triggers.append(("skill_failure", ex.task))

    def _cascade(self, tid: str) -> None:
        w = self.world
        stack = list(w.mission.successors[tid])
        while stack:
            s = stack.pop()
            if w.tasks[s].state in ("pending", "released"):
                self.emit("task_impossible", task=s, data={"reason": f"after task {tid!r}, which failed"})
                stack.extend(w.mission.successors[s])

    def _release(self, ex: Execution) -> None:
        self.execs.pop(ex.task, None)
        for r in ex.robots:
            if self.robot_exec.get(r) == ex.task:
                del self.robot_exec[r]
            self.dirty.add(r)
        for u in self.uses(ex.task):
            self.res_used[u] -= 1
            self.dirty.update(self.res_wait.pop(u, set()))
        for r in ex.robots:
            self.leave_all(r)

    def leave_all(self, rid: str) -> None:
        """The robot's work ended (done, failed, interrupted): it waits at no gate and holds no window."""
        self.gated.pop(rid, None)
        for c, inside in self.windows.items():
            if rid in inside:
                self.leave(rid, c)

    def gate(self, ex: Execution, container: str) -> bool:
        """True when the robot must wait before its open or close of `container` (it is woken
        when that changes). An open joins the container's windows unless a close of it is running; a
        close waits until every other robot in a window of it is at its own close."""
        rid, call = ex.lead, ex.calls[ex.index]
        inside = self.windows.setdefault(container, set())
        closing = self.closing.setdefault(container, set())
        if call.skill == "open":
            if closing - {rid}:
                self.gated[rid] = (container, ex)
                return True
            inside.add(rid)
            return False
        # Robots that wait at a gate (at their own close, or at another container: the windows can
        # never wait in a cycle) are not waited for.
        if inside - closing - set(self.gated) - {rid}:
            self.gated[rid] = (container, ex)
            return True
        inside.add(rid)
        closing.add(rid)
        self.wake.add(container)  # robots gated at their close of it go on together
        return False

    def leave(self, rid: str, container: str) -> None:
        """The robot's window of the container ends (its close finished, or its task ended)."""
        self.windows.get(container, set()).discard(rid)
        self.closing.get(container, set()).discard(rid)
        self.wake.add(container)

    # -- what the robots report ------------------------------------------------------------
    def _sim_skill_end(self, payload: tuple[str, int]) -> None:
        rid, _ = payload
        report = self.robots.finish(rid, self.robot_exec.get(rid))
        w = self.world
        if rid in self.moving:
            target = self.moving.pop(rid)
            point = self.holds.pop(rid, None)
            self.emit("skill_finished", robot=rid, task=self.head(rid), data={
                "skill": "navigate", "args": {"target": target}, "ok": True,
                "location": None if point is not None else target, "to_xy": point or w.xy_of(target)})
            self.dirty.add(rid)
            nxt = self.head(rid)
            planned_n = None if nxt is None else w.tasks[nxt].planned
            if planned_n is not None:
                self.dirty.update(planned_n[0])
            return
        if rid in self.fetching:
            self._fetch_skill_end(rid, report.kind == "done", str(report.data.get("reason", "")))
            return
        tid = self.robot_exec.get(rid)
        if tid is None:
            return
        ex = self.execs[tid]
        call = ex.calls[ex.index]
        ok, reason = report.kind == "done", str(report.data.get("reason", ""))
        if ok and w.household is not None and call.skill not in ("navigate", "work", "wait"):
            # Preconditions were checked when the skill started; another robot may have changed the
            # world since (closed the cabinet this robot is placing into). The effect lands only if
            # they still hold, otherwise the skill fails and the task is retried or reassigned.
            again = check(call, w.mission.robot(rid), w)
            if not again.ok:
                ok, reason = False, f"the world changed during the skill: {again.reason}"
        data: dict[str, Any] = {"skill": call.skill, "args": dict(call.args), "ok": ok, "reason": reason,
                                "robots": list(ex.robots)}
        target = str(call.args.get("target"))
        if call.skill == "navigate" and report.kind == "done" and target in w.mission.location_ids:
            data["location"], data["to_xy"] = target, w.xy_of(target)
        self.emit("skill_finished", robot=rid, task=tid, data=data)
        if call.skill == "close" and w.household is not None:
            self.leave(rid, target)
        if not ok:
            self.fail(ex, f"{call.skill}: {reason}")
            return
        modality = SKILLS[call.skill].perception
        if modality is not None:
            self.reading(rid, tid, str(target), modality)
        ex.index += 1
        self.next_call(ex)

    def _fetch_skill_end(self, rid: str, ok: bool, reason: str) -> None:
        w = self.world
        ex = self.fetching[rid]
        call = ex.calls[ex.index]
        if ok and w.household is not None and call.skill not in ("navigate", "work", "wait"):
            again = check(call, w.mission.robot(rid), w)
            if not again.ok:
                ok, reason = False, f"the world changed during the skill: {again.reason}"
        data: dict[str, Any] = {"skill": call.skill, "args": dict(call.args), "ok": ok, "reason": reason,
                                "robots": [rid], "ahead": True}
        place = self._fetch_place(call)
        if place is not None and ok:  # the robot is at the object's place now (a mission location)
            data["location"], data["to_xy"] = place, w.xy_of(place)
        self.emit("skill_finished", robot=rid, task=ex.task, data=data)
        if call.skill == "close":
            self.leave(rid, str(call.args.get("target")))
        if not ok:
            self.stop_fetch(rid)
            return
        ex.index += 1
        self.next_fetch(rid)

    def reading(self, rid: str, tid: str, target: str, modality: str) -> None:
        finding = "nominal"
        if target in self.contradict and self.world.detections.get(target):
            others = set(self.world.detections[target].values())
            finding = "anomaly" if "nominal" in others else "nominal"
            self.contradict.discard(target)
        self.emit("detection", robot=rid, task=tid, data={"target": target, "modality": modality, "finding": finding})
        readings = self.world.detections.get(target, {})
        if len(set(readings.values())) > 1:
            self.contradiction(target, current=tid)

    def contradiction(self, target: str, current: str | None = None) -> None:
        w = self.world
        readings = dict(w.detections.get(target, {}))
        self.emit("perception_contradiction", data={"target": target, "readings": readings})
        new_ids: list[str] = []
        for t in list(w.mission.tasks):
            if (t.location == target or t.id == target) and (w.tasks[t.id].state == "done" or t.id == current) and \
                    any(SKILLS[s].perception for s in _perception_skills(t)):
                self.recheck_n += 1
                spec = task_to_dict(t)
                spec.update(id=f"{t.id}_recheck{self.recheck_n}", description=f"Re-inspect: {t.description or t.id}",
                            after=[])
                before = [s for s in w.mission.successors[t.id] if w.tasks[s].state in ("pending", "released")]
                self.emit("new_task", task=spec["id"], data={"task": spec, "before": before,
                                                            "reason": f"perception contradiction at {target}"})
                self._new_task(spec["id"])
                new_ids.append(spec["id"])
        self.triggers.append(("perception_contradiction", ",".join(new_ids)))

    def _new_task(self, tid: str) -> None:
        w = self.world
        self.waiting_preds[tid] = len(w.mission.task(tid).after)
        if all(w.tasks[p].state == "done" for p in w.mission.task(tid).after):
            self.emit("task_released", task=tid)

    def _sim_online(self, rid: str) -> None:
        self.disturb(Disturbance(self.sim.now, "robot_online", robot=rid))

    def _sim_disturbance(self, index: int) -> None:
        self.disturb(self.scenario.disturbances[index])

    def _sim_late(self, d: Disturbance) -> None:
        self.disturb(d)  # injected live with a later `at`

    def disturb(self, d: Disturbance) -> None:
        getattr(self, f"_disturb_{d.kind}")(d)

    def _disturb_delay(self, d: Disturbance) -> None:
        assert d.robot is not None
        rid = d.robot
        if rid in self.sim.active:
            extra = d.duration if d.duration is not None else self.sim.remaining(rid) * ((d.factor or 1.0) - 1.0)
            self.sim.delay(rid, extra)
        elif d.duration is not None:
            extra = d.duration
            self.sim.pending_delay[rid] = self.sim.pending_delay.get(rid, 0.0) + extra
        else:
            extra = 0.0
            self.robots.pending_factor[rid] = d.factor or 1.0
        tid = self.robot_exec.get(rid)
        if tid is not None:
            self.execs[tid].expected_end += extra
            self.reported[tid] = self.reported.get(tid, 0.0) + extra
        self.emit("delay", robot=rid, task=tid, data={"extra_s": round(extra, 6), "factor": d.factor, "duration": d.duration})
        if extra > self.scenario.delay_threshold:
            self.triggers.append(("delay", tid or ""))

    def _disturb_skill_failure(self, d: Disturbance) -> None:
        assert d.robot is not None
        current = self.robot_exec.get(d.robot)
        if current is not None and d.task in (None, current) and self.execs[current].lead == d.robot:
            self.sim.fail(d.robot, "injected skill failure")
        elif d.task is not None:
            self.robots.fail_on_task[d.task] = "injected skill failure"
        else:  # driving or idle: its next task skill fails
            self.sim.pending_failure[d.robot] = "injected skill failure"

    def _disturb_robot_offline(self, d: Disturbance) -> None:
        assert d.robot is not None
        if self.robot_offline(d.robot, {"duration": d.duration}) and d.duration is not None:
            self.sim.push(self.sim.now + d.duration, ONLINE, "online", d.robot)

    def robot_offline(self, rid: str, data: dict[str, Any]) -> bool:
        """The robot stops where it is; its running task is interrupted. False when it already was offline."""
        w = self.world
        if not w.robots[rid].online:
            return False
        interrupted = []
        tid = self.robot_exec.get(rid)
        if tid is not None:
            ex = self.execs[tid]
            self.robots.cancel(ex.lead)
            self._release(ex)
            interrupted.append(tid)
        if rid in self.moving:
            self.robots.cancel(rid)
            del self.moving[rid]
            self.holds.pop(rid, None)
        if rid in self.fetching:
            self.robots.cancel(rid)
            del self.fetching[rid]
            self.putting_back.pop(rid, None)  # it still holds the object: the put-back runs again when it is back
            self.leave_all(rid)
        self.emit("robot_offline", robot=rid, data={"interrupted": interrupted, "position": w.robots[rid].position(self.clock()),
                                                   **data})
        self.triggers.append(("robot_offline", rid))
        return True

    def _disturb_robot_online(self, d: Disturbance) -> None:
        assert d.robot is not None
        self.robot_online(d.robot, {})

    def robot_online(self, rid: str, data: dict[str, Any]) -> bool:
        if self.world.robots[rid].online:
            return False
        self.emit("robot_online", robot=rid, data=data)
        self.triggers.append(("robot_online", rid))
        return True

    def _disturb_new_task(self, d: Disturbance) -> None:
        assert d.task_spec is not None
        spec = dict(d.task_spec)
        if d.location is not None:
            spec.setdefault("location", d.location)
        task = task_from_dict(spec)
        self.emit("new_task", task=task.id, data={"task": task_to_dict(task), "before": [], "reason": "new task reported"})
        self._new_task(task.id)
        self.triggers.append(("new_task", task.id))

    def _disturb_perception_contradiction(self, d: Disturbance) -> None:
        w = self.world
        target = d.location
        if target is None and d.task is not None:
            target = w.mission.task(d.task).location or d.task
        assert target is not None
        readings = w.detections.get(target, {})
        if len(readings) >= 2:
            first = sorted(readings)[0]
            self.emit("detection", data={"target": target, "modality": first,
                                         "finding": "anomaly" if readings[first] == "nominal" else "nominal"})
            self.contradiction(target)
        else:
            self.contradict.add(target)

    def _disturb_obstacle(self, d: Disturbance) -> None:
        assert d.location is not None
        factor = d.factor or 2.0
        until = self.sim.now + d.duration if d.duration is not None else float("inf")
        self.sim.obstacles[d.location] = (factor, until)
        slowed = []
        for rid, target in self.moving.items():
            if target == d.location:
                self.sim.delay(rid, self.sim.remaining(rid) * (factor - 1.0))
                slowed.append(rid)
        self.emit("obstacle", data={"location": d.location, "factor": factor,
                                    "until": None if until == float("inf") else round(until, 6), "slowed": slowed})
        self.triggers.append(("obstacle", d.location))


def _for_want_of_robot(reason: str) -> bool:
    return reason.startswith("no capable robot online") or (reason.startswith("after task") and reason.endswith("cannot be done"))


def _perception_skills(task: Any) -> list[str]:
    from fleet.execution.agent import PERCEPTION

    return [PERCEPTION[c] for c in task.requires if c in PERCEPTION]

