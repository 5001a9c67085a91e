"""Baseline dispatch policies, driving the same household semantics and skill durations as the
simulator (`fleet.execution.household.apply`, `fleet.execution.skills`), so times compare.

The coordinator executes a schedule and replans it; it cannot express "no shared plan" or "no
replanning", so these policies run in a small discrete-event loop of their own. All read the same
front-end output (tasks, their `after` edges and `requires`, and their skill calls).

- `decentralized` (PARTNR's decentralized two-agent baseline, each agent a ReAct-style planner):
  every agent has the same task list (it read the same instruction) and picks for itself, when
  idle, the first task in list order that it does not believe done, whose predecessors it believes
  done; it does not know the other agents' skills or current choices; after a failed precondition (the
object moved away meanwhile) it re-observes and retries, up to three attempts per task. Beliefs come from what it
  observes: its own completed tasks; tasks whose effect it sees in the room it stands in (the object
  on the task's destination, the flag set); a pick that fails because another agent holds the
  object ("someone is doing it": the task counts as done for ordering from then on). A call it has
  no skill for fails (the tool call errors) and it drops that task for itself. So it may attempt
  what it cannot do, duplicate work, and start a successor while the predecessor is still in hand.
  With `--frontend llm` an LLM makes each agent's pick instead of the rule (`llm_picker.py`:
  PARTNR's decentralized baseline is an LLM planner per agent); everything else stays the same.
- `centralized` (SMART-LLM): decompose (the front-end), then allocate every task in one pass to the
  capable agent with the fewest tasks so far (ties: team order; a task nobody can do goes to the
  agent with the most of its skills); each agent executes its list in order, starting a task once
  its predecessors have finished (SMART-LLM's generated script joins threads), with no timing
  optimisation and open loop: a failed task is not retried or reassigned, and the script carries on.
- `base` (the paper's "base", `fleet-base`): tasks dealt round-robin in list order over all agents,
  without the capability mask, fitness or timing optimisation; executed like `centralized`, except
  that a task that fails is handed to the next agent in team order (one retry per agent).

Partial observability (`decentralized`, as PARTNR's decentralized config: `world_model.partial_obs:
True`, `agent_asymmetry: True`; `planner.py::_partial_obs_update`): each agent starts knowing the
rooms and furniture and only the objects of the room it starts in; it learns the objects of a room
when a navigate or explore call of its own ends there (simplification: also objects inside closed
furniture), and the object of another agent's successful place / rearrange / fill / pour / power /
clean. With asymmetry the robot's world graph also takes the other agents' observations; the
human's only its own. An agent whose next task names an object it has not seen explores first:
the unexplored room whose kind the instruction names, else the nearest one (explore = travel +
15 s, one call); if every room is explored and the object is still unknown it drops the task.

Budget (PARTNR: a planner stops at `replanning_threshold` LLM calls, and a failed action costs a
planning cycle): every attempted call, failed or not, counts against `max_actions_per_agent`; an
agent at its budget stops. `BaselineResult.attempted` lists every attempt with its end time.

LLM decision errors (`DecisionErrors`, `--noise decision_error=ε`): `decentralized` makes one LLM
decision per agent step (each call it issues, PARTNR's planner re-plans after every skill
response). A wrong decision is, at random: wrong_object (the call names another object the agent
knows, or another piece of furniture), out_of_order (it abandons its task for one whose
predecessors it does not believe done), repeat_done (it redoes a task it believes done),
no_skill (it first issues a call of a skill it lacks, which fails; then goes on), early_done (it
outputs Done and stops). `centralized` makes one allocation decision per task; a wrong one gives
the task to another agent, drawn at random (it may lack the skill). The decomposition decision of
`centralized` and `base` is drawn in `fleet.bench.methods` (shared with fleet). An agent about to
pick while holding another object (after a wrong pick) first puts it down on the floor of its
room (a call, counted like any other).

Durations: navigate = scene distance / speed (as the simulator); the other calls of a task share
the task's duration for that agent in proportion to their fixed skill times (as the deterministic
agent does). A scenario's `failure_rate` and `duration_noise` apply, and of its timed disturbances
`robot_offline` (with a duration: the agent freezes for that long, its running call finishes that
much later; without one it stops for good) and `delay` (the call running then, or the next one,
takes `duration` longer or `factor` times as long); the others do not apply to these policies.
"""

from __future__ import annotations

import heapq
import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from fleet.bench.episodes import Episode
from fleet.bench.llm_picker import PickView
from fleet.bench.noise import DecisionErrors, rng_for
from fleet.bench.replay import Call
from fleet.errors import InputError
from fleet.execution.household import HouseholdState, apply
from fleet.execution.scenario import Scenario
from fleet.execution.skills import SKILLS, work_seconds
from fleet.model import Mission

DECENTRALIZED_ATTEMPTS = 3  # a decentralized agent retries a task whose precondition failed, then gives up
EXPLORE = "__explore__"  # the pseudo-task of an exploring agent
ASIDE_FAIL_S = 1.0  # a call the agent has no skill for is rejected at once
EFFECT_SKILLS = frozenset({"place", "rearrange", "fill", "pour", "power_on", "power_off", "clean"})
POLL_S = 5.0  # an agent with nothing it may start looks again after this long
MAX_STEPS = 20000  # decision steps of the loop before it is cut (a livelock guard)
WORK_SKILLS = frozenset({"pick", "place", "open", "close", "clean", "fill", "power_on", "power_off", "pour",
                         "inspect_visual", "inspect_thermal"})


@dataclass
class BaselineResult:
    trace: list[Call]
    calls: int = 0
    failed_calls: int = 0
    replans: int = 0
    makespan: float = 0.0
    idle_s: float = 0.0
    attempts: list[tuple[str, str, str, bool, str]] = field(default_factory=list)  # agent, task, skill, ok, reason
    attempted: list[tuple[Call, bool]] = field(default_factory=list)  # every call with its end time, ok or not
    llm_decisions: int = 0
    decision_errors: list[str] = field(default_factory=list)
    explored: int = 0  # explore calls issued under partial observability
    cut: str = ""  # why the loop stopped with work left: the time or action budget, or the wall-clock limit


@dataclass
class _Agent:
    id: str
    skills: frozenset[str]
    task: str | None = None
    calls: list[dict[str, Any]] = field(default_factory=list)
    used: int = 0
    busy: float = 0.0
    stopped: bool = False
    believed_done: set[str] = field(default_factory=set)
    dropped: set[str] = field(default_factory=set)
    queue: list[str] = field(default_factory=list)
    type: str = "robot"
    known: set[str] = field(default_factory=set)  # objects in its world graph (partial observability)
    picks: int = 0  # LLM planning decisions (with an LLM picker)
    explored: set[str] = field(default_factory=set)  # rooms it has seen


class _Loop:
    def __init__(self, kind: str, mission: Mission, actions: Mapping[str, Sequence[Mapping[str, Any]]],
                 episode: Episode, seed: int, scenario: Scenario | None, partial_obs: bool = True,
                 errors: DecisionErrors | None = None, picker: Callable[[PickView], str] | None = None,
                 wall_limit: float = math.inf) -> None:
        self.kind, self.mission, self.episode = kind, mission, episode
        self.deadline = time.perf_counter() + wall_limit
        self.actions = {t.id: [dict(c) for c in actions.get(t.id, [])] for t in mission.tasks}
        self.order = [t.id for t in mission.tasks]
        self.after = {t.id: tuple(t.after) for t in mission.tasks}
        self.scenario = scenario or Scenario()
        self.rng = rng_for(seed, f"baseline:{kind}:{episode.episode_id}")
        self.state = HouseholdState.initial(episode.scene, {a.id: a.start for a in episode.agents})
        self.agents = {a.id: _Agent(a.id, a.skill_set, type=a.type) for a in episode.agents}
        self.errors = errors
        self.picker = picker if kind == "decentralized" else None
        self.now = 0.0
        self.partial_obs = partial_obs and kind == "decentralized"
        self.team_skills = frozenset().union(*(a.skills for a in self.agents.values())) - {"rearrange", "wait"}
        self.instruction = episode.instruction.lower()
        if self.partial_obs:
            for ag in self.agents.values():
                self._learn_room(ag, self.state.scene.place_room(self.state.agent_at[ag.id]))
        else:
            for ag in self.agents.values():
                ag.known = set(self.state.placement)
        self.finished: set[str] = set()  # tasks whose calls all succeeded (ground truth, for centralized joins)
        self.ended: set[str] = set()  # tasks finished or given up (open loop: the script carries on)
        self.result = BaselineResult([])
        self.tried: dict[str, set[str]] = {}
        self.used_disturbances: set[int] = set()
        self.drive_s: dict[tuple[str, str], float] = {}  # (agent, task) -> seconds of the drives inside the task

    # -- durations -------------------------------------------------------------------------
    def _duration(self, agent: str, task: str, call: Mapping[str, Any]) -> float:
        skill, args = call["skill"], call.get("args", {})
        if call.get("_aside"):  # an erroneous or put-down call outside the task's calls
            d = SKILLS[skill].time_s if skill in SKILLS and skill in self.agents[agent].skills else ASIDE_FAIL_S
        elif skill == "explore":
            st = self.state
            try:
                d = st.scene.distance(st.agent_at[agent], args["room"]) / 1.0 + SKILLS["explore"].time_s
            except (KeyError, InputError, TypeError, ValueError):
                d = SKILLS["explore"].time_s
        elif skill == "navigate":
            target = args.get("target")
            st = self.state
            try:
                d = st.scene.distance(st.agent_at[agent], st.place_of(target)) / 1.0
            except (KeyError, InputError, TypeError, ValueError):
                d = 0.0
        else:
            calls = self.actions.get(task, [])
            work = [c["skill"] for c in calls if c["skill"] != "navigate"]
            total_fixed = sum(SKILLS[s].time_s for s in work if s in SKILLS) or 1.0
            try:
                task_s = self.mission.duration(task, agent)
            except (KeyError, InputError, ValueError):
                task_s = total_fixed
            if (agent, task) not in self.drive_s:  # measured when the task's first call runs, as the agents do
                targets = [str(c.get("args", {}).get("target")) for c in calls if c["skill"] == "navigate"]
                self.drive_s[agent, task] = self.state.inner_drive_m(targets) / 1.0
            pool = work_seconds(task_s, self.drive_s[agent, task], total_fixed)
            d = pool * (SKILLS[skill].time_s if skill in SKILLS else 0.0) / total_fixed
            if skill == "wait" and "seconds" in args:
                d = float(args["seconds"])
        if self.scenario.duration_noise and not call.get("_aside"):
            d *= max(0.2, self.rng.gauss(1.0, self.scenario.duration_noise))
        return d

    def _disturbed(self, agent: str, start: float, dur: float) -> float:
        """The call's duration after the scenario's offline windows and delays that hit it."""
        for k, d in enumerate(self.scenario.disturbances):
            if d.robot != agent or k in self.used_disturbances:
                continue
            if d.kind == "delay" and d.at < start + dur:
                self.used_disturbances.add(k)
                dur = dur + d.duration if d.duration is not None else dur * (d.factor or 1.0)
            elif d.kind == "robot_offline" and d.at < start + dur:
                self.used_disturbances.add(k)
                if d.duration is None:
                    return math.inf
                dur += d.duration if d.at >= start else max(0.0, d.at + d.duration - start)
        return dur

    # -- policies --------------------------------------------------------------------------
    def _allocate(self) -> None:
        ids = list(self.agents)
        if self.kind == "centralized":
            count = dict.fromkeys(ids, 0)
            for tid in self.order:
                req = self.mission.task_index[tid].requires
                capable = [a for a in ids if req <= self.agents[a].skills]
                if not capable:  # the LLM still names someone: the agent with most of the skills
                    capable = [max(ids, key=lambda a: len(req & self.agents[a].skills))]
                best = min(capable, key=lambda a: count[a])
                if self.errors is not None and self.errors.draw(("no_skill",)):
                    others = [a for a in ids if a != best]  # a wrong allocation: another agent
                    if others:
                        best = others[self.errors.rng.randrange(len(others))]
                count[best] += 1
                self.agents[best].queue.append(tid)
        elif self.kind == "base":
            for k, tid in enumerate(self.order):
                self.agents[ids[k % len(ids)]].queue.append(tid)

    def _observe(self, ag: _Agent) -> None:
        """What the agent sees in its room: tasks whose effect is in place."""
        st = self.state
        room = st.scene.place_room(st.agent_at[ag.id])
        for tid in self.order:
            if tid in ag.believed_done:
                continue
            calls = self.actions[tid]
            effects = [c for c in calls if c["skill"] in ("place", "clean", "fill", "power_on", "power_off")]
            if not effects:
                continue
            seen = True
            for c in effects:
                a = c.get("args", {})
                obj = a.get("object", a.get("target"))
                if not isinstance(obj, str) or (obj not in st.placement and obj not in st.scene.furniture_index):
                    seen = False
                    break
                try:
                    if st.room_of(obj) != room:
                        seen = False
                        break
                except (KeyError, InputError):
                    seen = False
                    break
                if c["skill"] == "place":
                    rel = st.relation_of(obj)
                    want = ("floor" if a.get("target") in st.scene.room_index else a.get("relation", "on"), a.get("target"))
                    if rel != want:
                        seen = False
                        break
                else:
                    flag = {"clean": ("is_clean", True), "fill": ("is_filled", True),
                            "power_on": ("is_powered_on", True), "power_off": ("is_powered_on", False)}[c["skill"]]
                    if st.flag(obj, flag[0]) != flag[1]:
                        seen = False
                        break
            if seen:
                ag.believed_done.add(tid)

    def _next_task(self, ag: _Agent) -> str | bool | None:
        """A task to start, None to wait and look again, False when the agent has nothing left."""
        if self.kind == "decentralized":
            self._observe(ag)
            open_tasks = [t for t in self.order if t not in ag.believed_done and t not in ag.dropped]
            if not open_tasks:
                return False
            if self.picker is not None:
                return self._llm_pick(ag)
            for tid in open_tasks:
                if all(p in ag.believed_done or p in ag.dropped for p in self.after[tid]):
                    return tid
            return None
        if not ag.queue:
            return False
        head = ag.queue[0]
        if all(p in self.ended for p in self.after[head]):
            ag.queue.pop(0)
            return head
        return None

    def _llm_pick(self, ag: _Agent) -> str | bool | None:
        """The agent's LLM chooses its next subtask; each choice is a planning cycle of its budget."""
        assert self.picker is not None
        if ag.picks >= self.episode.budget.max_actions_per_agent:
            return False  # PARTNR: a planner stops at its replanning threshold
        ag.picks += 1
        view = PickView(
            self.episode.instruction, ag.id, sorted(ag.skills),
            [{"id": t.id, "description": t.description, "needs": sorted(t.requires), "after": list(t.after),
              "believed_done": t.id in ag.believed_done or t.id in ag.dropped} for t in self.mission.tasks],
            sorted(ag.known), self.now,
        )
        choice = self.picker(view)
        if choice == "done":
            return False
        if choice == "wait" or choice not in self.actions:
            return None
        return choice

    def _task_ended(self, ag: _Agent, tid: str, ok: bool, skill: str, reason: str) -> None:
        if tid == EXPLORE:
            return
        if self.kind == "decentralized":
            if ok:
                ag.believed_done.add(tid)
                self.finished.add(tid)
            elif "is held by" in reason:
                ag.believed_done.add(tid)  # someone else has it in hand: assume they finish it
            elif "has no skill" in reason:
                ag.dropped.add(tid)
            else:
                self._observe(ag)
                fails = self.tried.setdefault(f"{ag.id}:{tid}", set())
                fails.add(str(len(fails)))
                if tid not in ag.believed_done and len(fails) >= DECENTRALIZED_ATTEMPTS:
                    ag.dropped.add(tid)  # it tried again and again and could not: move on
            return
        if ok:
            self.finished.add(tid)
            self.ended.add(tid)
            return
        if self.kind == "base":
            self.tried.setdefault(tid, set()).add(ag.id)
            ids = list(self.agents)
            nxt = [a for a in ids[ids.index(ag.id) + 1:] + ids[: ids.index(ag.id)] if a not in self.tried[tid]]
            if nxt and not self.agents[nxt[0]].stopped:
                self.agents[nxt[0]].queue.insert(0, tid)
                self.result.replans += 1
                return
        self.ended.add(tid)

    # -- partial observability -------------------------------------------------------------
    def _learn_room(self, ag: _Agent, room: str) -> None:
        st = self.state
        seen = {o for o in st.placement if st.room_of(o) == room}
        ag.explored.add(room)
        ag.known |= seen
        if ag.type != "robot":  # agent asymmetry: the robot's world graph takes the others' observations too
            for other in self.agents.values():
                if other.type == "robot":
                    other.known |= seen

    def _objects_of(self, tid: str) -> set[str]:
        return {v for c in self.actions.get(tid, []) for v in c.get("args", {}).values()
                if isinstance(v, str) and v in self.state.placement}

    def _explore_call(self, ag: _Agent) -> dict[str, Any] | None:
        """Explore the unexplored room the instruction names (by kind), else the nearest one."""
        st = self.state
        rooms = [r.id for r in st.scene.rooms if r.id not in ag.explored]
        if not rooms:
            return None

        def named(r: str) -> bool:
            return st.scene.room_index[r].cls.replace("_", " ") in self.instruction

        def dist(r: str) -> float:
            try:
                return st.scene.distance(st.agent_at[ag.id], r)
            except (KeyError, InputError, ValueError):
                return math.inf

        best = min(rooms, key=lambda r: (not named(r), dist(r), r))
        return {"skill": "explore", "args": {"room": best}}

    def _after_call(self, ag: _Agent, call: Mapping[str, Any], ok: bool) -> None:
        if not ok:
            return
        skill, args = call["skill"], call.get("args", {})
        st = self.state
        if self.partial_obs and skill in ("navigate", "explore"):
            self._learn_room(ag, st.scene.place_room(st.agent_at[ag.id]))
        if skill in EFFECT_SKILLS:
            obj = args.get("object", args.get("target"))
            if isinstance(obj, str) and obj in st.placement:
                for other in self.agents.values():
                    other.known.add(obj)

    # -- LLM decision errors ---------------------------------------------------------------
    def _decide(self, ag: _Agent, call: dict[str, Any]) -> dict[str, Any] | None:
        """The call the agent's LLM actually issues (None: it declared Done)."""
        if self.errors is None or self.kind != "decentralized":
            return call
        kind = self.errors.draw()
        rng = self.errors.rng
        if kind is None:
            return call
        if kind == "early_done":
            return None
        if kind == "no_skill":
            lacking = sorted(self.team_skills - ag.skills)
            if not lacking:
                return call
            ag.calls.insert(0, call)
            arg = next(iter(call.get("args", {}).values()), None)
            return {"skill": lacking[rng.randrange(len(lacking))], "args": {"target": arg, "object": arg},
                    "_aside": True}
        if kind == "wrong_object":
            args = dict(call.get("args", {}))
            for k, v in args.items():
                if not isinstance(v, str):
                    continue
                if v in self.state.placement:
                    pool = sorted(ag.known - {v})
                elif v in self.state.scene.furniture_index:
                    pool = sorted(f for f in self.state.scene.furniture_index if f != v)
                else:
                    continue
                if pool:
                    args[k] = pool[rng.randrange(len(pool))]
                    return {**call, "args": args}
            return call
        # out_of_order / repeat_done: it switches to another task
        if kind == "out_of_order":
            pool = [t for t in self.order if t not in ag.believed_done and t not in ag.dropped and t != ag.task
                    and not all(p in ag.believed_done for p in self.after[t])]
        else:
            pool = [t for t in self.order if t in ag.believed_done and self.actions[t]]
        if not pool:
            return call
        tid = pool[rng.randrange(len(pool))]
        ag.task, ag.calls = tid, [dict(c) for c in self.actions[tid]]
        return ag.calls.pop(0)

    def _putdown(self, ag: _Agent, call: dict[str, Any]) -> dict[str, Any]:
        """Before a pick with full hands (after a wrong pick), the held object goes to the floor."""
        held = self.state.holding.get(ag.id)
        if call["skill"] != "pick" or not held or held == call.get("args", {}).get("object"):
            return call
        ag.calls.insert(0, call)
        room = self.state.scene.place_room(self.state.agent_at[ag.id])
        return {"skill": "place", "args": {"object": held, "relation": "on", "target": room}, "_aside": True}

    # -- the loop --------------------------------------------------------------------------
    def run(self) -> BaselineResult:
        self._allocate()
        budget = self.episode.budget
        heap: list[tuple[float, int, str]] = [(0.0, k, a) for k, a in enumerate(self.agents)]
        heapq.heapify(heap)
        pending: dict[str, tuple[dict[str, Any], float] | None] = dict.fromkeys(self.agents)
        idx = {a: k for k, a in enumerate(self.agents)}
        t_last = 0.0
        guard = 0
        res_cut = ""
        while heap:
            guard += 1
            if guard > MAX_STEPS:
                res_cut = f"cut at budget: {MAX_STEPS} decision steps"
                break
            if guard % 256 == 0 and time.perf_counter() > self.deadline:
                res_cut = "timed out: the wall-clock limit"
                break
            t, _, aid = heapq.heappop(heap)
            if t > budget.max_sim_time_s:
                if self._work_left():
                    res_cut = f"cut at budget: work left at the {budget.max_sim_time_s:g} s time budget"
                break
            ag = self.agents[aid]
            done = pending[aid]
            if done is not None:
                call, _dur = done
                pending[aid] = None
                ok, reason = self._finish_call(ag, call, t)
                self._after_call(ag, call, ok)
                t_last = max(t_last, t)
                assert ag.task is not None
                if call.get("_aside"):
                    pass  # an erroneous or put-down call: the agent goes on with its task
                elif not ok:
                    self._task_ended(ag, ag.task, False, call["skill"], reason)
                    ag.task, ag.calls = None, []
                elif not ag.calls:
                    self._task_ended(ag, ag.task, True, call["skill"], "")
                    ag.task = None
            if ag.task is None:
                self.now = t
                if ag.used >= budget.max_actions_per_agent:
                    ag.stopped = True
                    continue
                nxt = self._next_task(ag)
                if nxt is False:
                    if self.kind == "decentralized" or all(q.stopped or (not q.queue and q.task is None) for q in self.agents.values()):
                        ag.stopped = True
                        if self.kind != "decentralized":
                            continue
                        continue
                    heapq.heappush(heap, (t + POLL_S, idx[aid], aid))  # base: a failed task may still come back
                    continue
                if nxt is None:
                    if self._stalled():
                        ag.stopped = True
                        continue
                    heapq.heappush(heap, (t + POLL_S, idx[aid], aid))
                    continue
                assert isinstance(nxt, str)
                if self.partial_obs and not self._objects_of(nxt) <= ag.known:
                    explore = self._explore_call(ag)
                    if explore is None:  # everything explored, the object is nowhere it has seen
                        ag.dropped.add(nxt)
                        heapq.heappush(heap, (t, idx[aid], aid))
                        continue
                    self.result.explored += 1
                    ag.task, ag.calls = EXPLORE, [explore]
                else:
                    ag.task, ag.calls = nxt, [dict(c) for c in self.actions[nxt]]
                if not ag.calls:
                    self._task_ended(ag, nxt, True, "", "")
                    ag.task = None
                    heapq.heappush(heap, (t, idx[aid], aid))
                    continue
            if ag.used >= budget.max_actions_per_agent:  # every attempt counts, failed ones too
                ag.stopped = True
                continue
            if not ag.calls:  # an error switched it to a task without calls
                ag.task = None
                heapq.heappush(heap, (t, idx[aid], aid))
                continue
            decided = self._decide(ag, ag.calls.pop(0))
            if decided is None:  # Done[] too early
                ag.stopped = True
                continue
            call = self._putdown(ag, decided)
            dur = self._disturbed(aid, t, self._duration(aid, ag.task, call))
            if math.isinf(dur):  # offline for good
                ag.stopped = True
                continue
            ag.busy += dur
            ag.used += 1
            pending[aid] = (call, dur)
            heapq.heappush(heap, (t + dur, idx[aid], aid))
        res = self.result
        at_budget = [a.id for a in self.agents.values() if a.used >= budget.max_actions_per_agent]
        if not res_cut and at_budget and self._work_left():
            res_cut = f"cut at budget: {', '.join(at_budget)} used {budget.max_actions_per_agent} actions with work left"
        res.cut = res_cut
        if self.errors is not None:
            res.llm_decisions, res.decision_errors = self.errors.decisions, list(self.errors.errors)
        if self.picker is not None:
            res.llm_decisions = sum(a.picks for a in self.agents.values())  # real LLM decisions, not emulated
        res.makespan = t_last
        res.idle_s = sum(max(0.0, t_last - a.busy) for a in self.agents.values()) / max(1, len(self.agents))
        return res

    def _work_left(self) -> bool:
        """Some task is neither finished nor given up (by everyone, for the decentralized agents)."""
        if self.kind == "decentralized":
            return any(t not in self.finished and not all(t in a.believed_done or t in a.dropped
                                                           for a in self.agents.values()) for t in self.order)
        return any(t not in self.ended for t in self.order)

    def _stalled(self) -> bool:
        """Everyone is waiting and nobody is working: waiting longer cannot help."""
        return all(a.task is None for a in self.agents.values()) and not any(
            self._could_start(a) for a in self.agents.values() if not a.stopped)

    def _could_start(self, ag: _Agent) -> bool:
        if self.kind == "decentralized":
            return False
        return bool(ag.queue) and all(p in self.ended for p in self.after[ag.queue[0]])

    def _finish_call(self, ag: _Agent, call: Mapping[str, Any], t: float) -> tuple[bool, str]:
        skill, args = call["skill"], dict(call.get("args", {}))
        self.result.calls += 1
        if skill in WORK_SKILLS and self.scenario.failure_rate and self.rng.random() < self.scenario.failure_rate:
            ok, reason = False, f"{skill} failed (scenario failure rate)"
        else:
            out = apply(self.state, ag.id, skill, args, ag.skills)
            ok, reason = out.ok, out.reason
        self.result.attempts.append((ag.id, ag.task or "", skill, ok, reason))
        self.result.attempted.append((Call(ag.id, skill, {k: v for k, v in args.items() if v is not None}, t), ok))
        if ok:
            self.result.trace.append(Call(ag.id, skill, {k: v for k, v in args.items() if v is not None}, t))
        else:
            self.result.failed_calls += 1
        return ok, reason


def run_baseline(kind: str, mission: Mission, actions: Mapping[str, Sequence[Mapping[str, Any]]], episode: Episode,
                 *, seed: int = 0, scenario: Scenario | None = None, partial_obs: bool = True,
                 errors: DecisionErrors | None = None,
                 picker: Callable[[PickView], str] | None = None, wall_limit: float = math.inf) -> BaselineResult:
    """`partial_obs` applies to `decentralized` only; `errors` draws its LLM decisions (the
    decentralized agents' steps, the centralized allocations); None makes no decision errors.
    `picker` (decentralized only, e.g. `llm_picker.LLMPicker`) chooses each agent's next subtask
    instead of the rule (first open subtask whose predecessors it believes done). A run that stops
    with work left (time or action budget, step guard, `wall_limit` seconds) says why in `cut`."""
    if kind not in ("decentralized", "centralized", "base"):
        raise InputError(f"unknown baseline {kind!r}", field="method")
    return _Loop(kind, mission, actions, episode, seed, scenario, partial_obs, errors, picker, wall_limit).run()


__all__ = ["BaselineResult", "run_baseline"]
