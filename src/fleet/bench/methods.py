"""The benchmark's methods: one episode, one seed -> an executed skill trace, evaluated by replay.

Every method reads the same front-end output (task graph + skill calls + fitness from
`fleet.language.build_mission`, with the same front-end noise), acts in the same household
semantics and is judged by replaying its executed trace (the successful skill calls with their
end times) through PARTNR's evaluator, so the evaluation does not depend on the method.

- `fleet*`: the closed-loop simulator (`fleet.execution.run_mission`) with a scheduler by name
  (looked up at run time: "auto", "milp", "auction"...) and the front-end's fitness or uniform.
- `fleet-base`, `centralized`, `decentralized`: dispatch policies in `fleet.bench.baselines`.

Budget: every attempted skill call, failed ones too, counts against the episode's
`max_actions_per_agent`, for every method alike (PARTNR: a failed action costs a planning cycle,
and a planner stops at `replanning_threshold` calls). The runner truncates each agent's attempts
at the budget (`within_budget`) and replays the successful calls among them; `fleet.bench.replay`
is unchanged (it then never reaches its own action limit).

Method errors (`Outcome.error`, its own column in every output): a run that raised ("raised: ..."),
that ran longer than `WALL_LIMIT_S` wall seconds ("timed out: ..."), or that was cut at the
episode's budget with work left ("cut at budget: ..."; attempts beyond `max_actions_per_agent`, or
calls still running at `max_sim_time_s`). Such a run also counts as a failure; the error says it
was the method, not the episode, that stopped it.

LLM decisions (`--noise decision_error=ε`, `fleet.bench.noise.DecisionErrors`), counted per method:
the decomposition is one decision for every method that decomposes (`fleet*`, `fleet-base`,
`centralized`; drawn once per (seed, episode), so they share it), the fitness matrix one more for
the `fleet` methods that use fitness; `centralized` adds one per allocation, `decentralized` one
per agent step (its agents do not decompose: they read the instruction at every step, so they get
the parse without the decomposition error). The formal schedulers, the simulator's executor and
`fleet-base`'s round-robin make no LLM decisions.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from fleet.bench.episodes import Episode
from fleet.bench.noise import (
    NO_NOISE,
    DecisionErrors,
    Noise,
    apply_noise,
    decompose_with_error,
    fitness_with_error,
    rng_for,
)
from fleet.bench.replay import Call, replay
from fleet.errors import FleetError, InputError
from fleet.execution.scenario import Scenario
from fleet.model import FrozenDict, Mission, Robot


@dataclass(frozen=True)
class Method:
    name: str
    kind: str  # "fleet" (simulator + scheduler) or a baseline policy name
    solver: str | None = None
    uniform_fitness: bool = False
    description: str = ""


METHODS: Mapping[str, Method] = {m.name: m for m in (
    Method("fleet", "fleet", "auto", False, "default allocator + front-end fitness, closed loop"),
    Method("fleet-milp", "fleet", "milp", False, "the paper's MILP + front-end fitness"),
    Method("fleet-auction", "fleet", "auction", False, "auction + front-end fitness"),
    Method("fleet-milp-uniform", "fleet", "milp", True, "MILP, uniform fitness (the paper's +MILP)"),
    Method("fleet-base", "base", None, True, "no scheduler: tasks dealt round-robin in list order (the paper's base)"),
    Method("decentralized", "decentralized", None, True, "PARTNR-style: each agent picks its own next subtask"),
    Method("centralized", "centralized", None, True, "SMART-LLM-style: one-pass allocation by skills, open loop"),
)}

DEFAULT_METHODS = tuple(METHODS)
WALL_LIMIT_S = 60.0  # wall seconds one method may take on one episode before it is stopped


class MethodUnavailable(FleetError):
    """A method whose scheduler back-end is not registered on this build."""

    exit_code = 2


def check_available(name: str) -> None:
    from fleet.schedulers import BACKENDS, available

    m = METHODS.get(name)
    if m is None:
        raise MethodUnavailable(f"unknown method {name!r}; choose from {', '.join(METHODS)}", field="--methods")
    if m.solver is not None and m.solver != "auto" and m.solver not in BACKENDS:
        raise MethodUnavailable(f"method {name!r} needs the {m.solver!r} scheduler, which is not registered "
                                f"(available: {', '.join(available())})", field="--methods")


@dataclass
class Outcome:
    episode_id: str
    method: str
    seed: int
    categories: tuple[str, ...]
    success: bool
    percent_complete: float
    sim_time_s: float
    replans: int = 0
    llm_calls: int = 0
    calls: int = 0  # executed skill calls (ok or not)
    failed_calls: int = 0
    over_budget: int = 0  # attempted calls beyond an agent's max_actions_per_agent (not applied)
    llm_decisions: int = 0  # emulated LLM decisions (see the module docstring)
    decision_errors: str = ""  # the kinds of the wrong ones, "+"-joined
    explored: int = 0
    makespan: float = 0.0
    idle_s: float = 0.0  # mean per agent over the run
    parse_issue: str = ""  # unparsed spans or a front-end error
    error: str = ""
    wall_s: float = 0.0
    bound_s: float = 0.0  # the episode's completion bound (fleet.bench.bound), the same for every method
    trace: list[Call] = field(default_factory=list)

    def row(self) -> dict[str, Any]:
        return {"episode_id": self.episode_id, "method": self.method, "seed": self.seed,
                "categories": "+".join(self.categories), "success": int(self.success),
                "percent_complete": round(self.percent_complete, 4), "sim_time_s": round(self.sim_time_s, 2),
                "makespan": round(self.makespan, 2), "idle_s": round(self.idle_s, 2), "replans": self.replans,
                "llm_calls": self.llm_calls, "calls": self.calls, "failed_calls": self.failed_calls,
                "over_budget": self.over_budget, "llm_decisions": self.llm_decisions,
                "decision_errors": self.decision_errors, "explored": self.explored,
                "parse_issue": self.parse_issue, "error": self.error, "wall_s": round(self.wall_s, 3),
                "bound_s": round(self.bound_s, 2)}


def team_of(episode: Episode) -> Mission:
    """The episode's agents as a team: capabilities are their skills, locations the scene's."""
    from fleet.language.offline.grounding import scene_coordinates

    profiles = {"robot": "robot with an arm: navigates, picks, places, opens and closes",
                "human": "human: can also clean, wash, fill with water and turn appliances on and off",
                "drone": "drone with an RGB camera: flies and inspects visually"}
    robots = tuple(Robot(a.id, a.skill_set - {"rearrange"}, 1.0, a.start, profiles.get(a.type, a.type))
                   for a in episode.agents)
    return Mission(f"team-{episode.episode_id}", robots, locations=FrozenDict(scene_coordinates(episode.scene)))


@dataclass
class FrontEnd:
    mission: Mission | None
    actions: dict[str, list[dict[str, Any]]]
    llm_calls: int = 0
    issue: str = ""
    noise_changes: list[str] = field(default_factory=list)
    # the decomposition (and fitness) after the front-end's LLM decision errors, if any
    decomposed: Mission | None = None
    decomposed_actions: dict[str, list[dict[str, Any]]] | None = None
    decomposition_error: str = ""
    fitness_error: str = ""

    def for_method(self, m: Method) -> tuple[Mission | None, dict[str, list[dict[str, Any]]]]:
        """What the method reads: decentralized agents the plain parse, the others the decomposition."""
        if m.kind == "decentralized" or self.decomposed is None:
            return self.mission, self.actions
        return self.decomposed, self.decomposed_actions or self.actions


def front_end(episode: Episode, frontend: str = "offline", llm: Any = None, noise: Noise = NO_NOISE,
              seed: int = 0) -> FrontEnd:
    """Parse the instruction once for all methods; a parser failure (bad input to the mission
    model) or a model whose replies stayed invalid is reported as the episode's issue, not raised;
    an endpoint failure (ExternalError) is raised, since it says nothing about the method."""
    from fleet.language import build_mission
    from fleet.language.llm import InvalidReply

    try:
        # an episode with an unread span is still run (and counted and listed as such)
        parsed = build_mission(episode.instruction, team_of(episode), episode.scene, frontend=frontend, llm=llm,
                               allow_partial=True)
    except (InputError, InvalidReply) as exc:
        return FrontEnd(None, {}, issue=f"front-end error: {exc}")
    issue = ("unparsed: " + " | ".join(parsed.unparsed)) if parsed.unparsed else ""
    mission = parsed.mission
    if not mission.tasks:
        return FrontEnd(None, {}, int(parsed.usage.get("calls", 0)), issue or "no tasks")
    mission, changes = apply_noise(mission, noise, rng_for(seed, episode.episode_id))
    fe = FrontEnd(mission, {k: list(v) for k, v in parsed.actions.items()}, int(parsed.usage.get("calls", 0)),
                  issue, changes)
    if noise.decision_error:
        rng = rng_for(seed, f"decomposition:{episode.episode_id}")
        errs = DecisionErrors(noise.decision_error, rng)
        objects = sorted(o.id for o in episode.scene.objects)
        fe.decomposed, fe.decomposed_actions, fe.decomposition_error = decompose_with_error(
            mission, fe.actions, errs.draw(), rng, objects)
        fe.decomposed, fe.fitness_error = fitness_with_error(fe.decomposed, errs.draw(), rng)
    return fe


def within_budget(attempted: Sequence[tuple[Call, bool]], max_actions: int) -> tuple[list[Call], int]:
    """The successful calls among each agent's first `max_actions` attempts (in completion
    order), and how many attempts were beyond the budget."""
    used: dict[str, int] = {}
    trace, over = [], 0
    for call, ok in attempted:
        k = used.get(call.agent, 0)
        if k >= max_actions:
            over += 1
            continue
        used[call.agent] = k + 1
        if ok:
            trace.append(call)
    return trace, over


def budget_cut(attempted: Sequence[tuple[Call, bool]], over: int, episode: Episode) -> str:
    """Why the episode's budget cut the run short ("" when it did not)."""
    if over:
        return f"cut at budget: {over} attempted calls beyond {episode.budget.max_actions_per_agent} per agent"
    late = sum(c.t_end > episode.budget.max_sim_time_s for c, _ in attempted)
    if late:
        return f"cut at budget: {late} calls ended after the {episode.budget.max_sim_time_s:g} s time budget"
    return ""


def executed_trace(events: Sequence[Mapping[str, Any]]) -> tuple[list[tuple[Call, bool]], int, int]:
    """Every skill_finished call (robot, skill, args, t) with its ok flag, plus counts of all and
    failed calls; generic `work` calls count as attempts but have no household effect."""
    calls, n, failed = [], 0, 0
    for e in events:
        if e["kind"] != "skill_finished":
            continue
        n += 1
        d = e["data"]
        ok = bool(d.get("ok"))
        failed += not ok
        skill = str(d.get("skill") or "work")
        args = {k: v for k, v in d.get("args", {}).items() if k != "seconds" or skill == "wait"}
        calls.append((Call(str(e["robot"]), skill, args, float(e["t"])), ok and skill != "work"))
    return calls, n, failed


def run_method(name: str, episode: Episode, *, seed: int = 0, fe: FrontEnd | None = None,
               frontend: str = "offline", llm: Any = None, noise: Noise = NO_NOISE,
               scenario: Scenario | None = None, time_limit: float = 2.0) -> Outcome:
    """Run one method on one episode and evaluate its executed trace with PARTNR's evaluator."""
    check_available(name)
    m = METHODS[name]
    t0 = time.perf_counter()
    fe = fe or front_end(episode, frontend, llm, noise, seed)
    out = Outcome(episode.episode_id, name, seed, episode.categories, False, 0.0, 0.0,
                  llm_calls=fe.llm_calls, parse_issue=fe.issue)
    attempted: list[tuple[Call, bool]] = []
    mission, actions = fe.for_method(m)
    if mission is not None:
        out.decision_errors = "+".join(e.split(":")[0] for e in (fe.decomposition_error, fe.fitness_error)
                                       if e and m.kind != "decentralized"
                                       and (e is fe.decomposition_error or not m.uniform_fitness))
        try:
            if m.kind == "fleet":
                attempted = _run_fleet(m, fe, mission, actions, episode, seed, scenario, time_limit, out)
                out.llm_decisions = 1 + (not m.uniform_fitness)  # decomposition (+ fitness)
            else:
                from fleet.bench.baselines import run_baseline

                errs = DecisionErrors(noise.decision_error, rng_for(seed, f"decisions:{name}:{episode.episode_id}"))
                picker = None
                if m.kind == "decentralized" and frontend == "llm" and llm is not None:
                    from fleet.bench.llm_picker import LLMPicker

                    picker = LLMPicker(llm)  # PARTNR's decentralized agents: an LLM plans every step
                res = run_baseline(m.kind, mission, actions, episode, seed=seed, scenario=scenario, errors=errs,
                                   picker=picker, wall_limit=WALL_LIMIT_S)
                if picker is not None:
                    out.llm_calls += picker.calls
                attempted = res.attempted
                out.error = res.cut
                out.calls, out.failed_calls, out.replans = res.calls, res.failed_calls, res.replans
                out.makespan, out.idle_s, out.explored = res.makespan, res.idle_s, res.explored
                own = "+".join(res.decision_errors)
                out.decision_errors = "+".join(x for x in (out.decision_errors, own) if x)
                out.llm_decisions = res.llm_decisions + (m.kind != "decentralized")  # + the decomposition
        except FleetError as exc:
            out.error = f"raised: {exc}"
        except Exception as exc:  # a crash of one method must not end the benchmark
            out.error = f"raised: {type(exc).__name__}: {exc}"
    trace, out.over_budget = within_budget(attempted, episode.budget.max_actions_per_agent)
    if not out.error:
        out.error = budget_cut(attempted, out.over_budget, episode)
    result = replay(episode, trace)
    out.success, out.percent_complete = result.success, result.percent_complete
    applied = [c.call.t_end for c in result.calls if not c.skipped]
    out.sim_time_s = min(max(applied, default=0.0), episode.budget.max_sim_time_s)
    out.trace = trace
    out.wall_s = time.perf_counter() - t0
    return out


def _run_fleet(m: Method, fe: FrontEnd, mission: Mission, actions: Mapping[str, Sequence[Mapping[str, Any]]],
               episode: Episode, seed: int, scenario: Scenario | None, time_limit: float,
               out: Outcome) -> list[tuple[Call, bool]]:
    from fleet.execution import run_mission

    assert m.solver is not None
    mission = mission.replace(fitness=None) if m.uniform_fitness else mission
    events: list[dict[str, Any]] = []
    stop = threading.Event()
    timer = threading.Timer(WALL_LIMIT_S, stop.set)
    timer.start()
    try:
        summary = run_mission(mission, scenario=scenario, seed=seed, solver=m.solver, time_limit=time_limit,
                              actions={k: [dict(c) for c in v] for k, v in actions.items()}, world=episode.scene,
                              on_event=events.append, stop=stop)
    finally:
        timer.cancel()
    if not summary.finished:
        out.error = f"timed out: stopped after {WALL_LIMIT_S:g} s wall"
    trace, out.calls, out.failed_calls = executed_trace(events)
    out.replans = len(summary.replans)
    out.makespan = summary.makespan
    out.idle_s = sum(summary.idle_s.values()) / max(1, len(summary.idle_s))
    return trace


Runner = Callable[..., Outcome]
