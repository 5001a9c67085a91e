"""Each benchmark method on tiny generated episodes (2 and 3 agents), evaluated by replay."""

from __future__ import annotations

import dataclasses

import pytest

from fleet.bench.baselines import run_baseline
from fleet.bench.generate import generate_episode
from fleet.bench.methods import MethodUnavailable, check_available, front_end, run_method
from fleet.bench.replay import replay
from fleet.execution.scenario import Scenario
from fleet.schedulers import BACKENDS


def _ep(category: str, i: int, n_agents: int = 2):  # type: ignore[no-untyped-def]
    ep = generate_episode(0, i, category, n_agents).episode
    fe = front_end(ep)
    assert fe.mission is not None and not fe.issue, ep.instruction  # the offline parser reads these
    return ep, fe


def test_decentralized_tries_what_it_cannot_do_and_centralized_does_not() -> None:
    ep, fe = _ep("heterogeneous", 0)  # "Dust the shelves in the office and clean the toy airplane."
    kinds = {a.id: a.type for a in ep.agents}
    dec = run_baseline("decentralized", fe.mission, fe.actions, ep)  # type: ignore[arg-type]
    impossible = [a for a in dec.attempts if "has no skill" in a[4]]
    assert impossible and {kinds[a[0]] for a in impossible} == {"robot"}
    assert {a[2] for a in impossible} == {"clean"}
    cen = run_baseline("centralized", fe.mission, fe.actions, ep)  # type: ignore[arg-type]
    assert cen.failed_calls == 0 and cen.replans == 0
    assert {kinds[a[0]] for a in cen.attempts if a[2] == "clean"} == {"human"}
    # both finish the job in the end; the decentralized one wasted time on the robot's attempts
    for res in (dec, cen):
        assert replay(ep, res.trace).success


def test_three_agents_fleet_succeeds_where_the_baselines_do_not() -> None:
    ep, fe = _ep("heterogeneous", 4, n_agents=3)
    assert len(ep.agents) == 3
    got = {m: run_method(m, ep, fe=fe) for m in ("fleet", "decentralized")}
    assert got["fleet"].success and got["fleet"].percent_complete == 1.0
    # with full observability the decentralized agents turn the kettle off before it is on the bed
    full = run_baseline("decentralized", fe.mission, fe.actions, ep, partial_obs=False)  # type: ignore[arg-type]
    assert replay(ep, full.trace).percent_complete == 0.75
    assert not got["decentralized"].success
    # the cushion and the pitcher both go into the chest of drawers: the open-loop allocations of
    # centralized and fleet-base put two agents at it at once, and one closes it on the other's
    # placement; fleet holds an opened container as a resource
    ep, fe = _ep("temporal", 12, n_agents=3)
    got = {m: run_method(m, ep, fe=fe) for m in ("fleet", "centralized", "fleet-base")}
    assert got["fleet"].success and not got["centralized"].success and not got["fleet-base"].success


def test_fleet_respects_temporal_order() -> None:
    ep, fe = _ep("temporal", 14)
    assert fe.mission is not None and any(t.after for t in fe.mission.tasks)
    o = run_method("fleet", ep, fe=fe)
    assert o.success and o.error == ""
    # the same run with every precedence edge dropped by the noise model is no longer guaranteed
    # in order: the trace places objects in the order the tasks were scheduled
    ends = {}
    for c in o.trace:
        if c.skill == "place":
            ends.setdefault(c.args["object"], c.t_end)
    firsts = {t.id: t for t in fe.mission.tasks}
    for t in fe.mission.tasks:
        for p in t.after:
            obj_t = next(c["args"]["object"] for c in fe.actions[t.id] if c["skill"] == "place")
            obj_p = next(c["args"]["object"] for c in fe.actions[p] if c["skill"] == "place")
            if obj_t != obj_p:
                assert ends[obj_p] < ends[obj_t], (firsts[p].id, t.id)


def test_centralized_is_open_loop_and_base_hands_failures_on() -> None:
    ep, fe = _ep("constraint_free", 2)
    always_fail = Scenario(failure_rate=1.0)  # every work skill fails (the file reader caps it below 1)
    cen = run_baseline("centralized", fe.mission, fe.actions, ep, scenario=always_fail)  # type: ignore[arg-type]
    tasks = [a[1] for a in cen.attempts if not a[3]]
    assert cen.replans == 0 and sorted(tasks) == sorted({t.id for t in fe.mission.tasks})  # each tried once  # type: ignore[union-attr]
    base = run_baseline("base", fe.mission, fe.actions, ep, scenario=always_fail)  # type: ignore[arg-type]
    per_task = {t: {a[0] for a in base.attempts if a[1] == t} for t in tasks}
    assert all(len(agents) == len(ep.agents) for agents in per_task.values())  # every agent got one try
    assert base.replans == len(tasks) * (len(ep.agents) - 1)


def test_unregistered_scheduler_fails_loudly() -> None:
    if "milp" in BACKENDS:
        check_available("fleet-milp")
        return
    with pytest.raises(MethodUnavailable, match="needs the 'milp' scheduler"):
        run_method("fleet-milp", generate_episode(0, 0, "constraint_free", 2).episode)


def test_parser_failure_counts_as_a_failure_of_every_method() -> None:
    ep = generate_episode(0, 0, "constraint_free", 2).episode
    ep = dataclasses.replace(ep, instruction="Juggle the torches.")  # nothing the parser can read
    fe = front_end(ep)
    assert fe.issue
    for m in ("fleet", "decentralized", "centralized", "fleet-base"):
        o = run_method(m, ep, fe=fe)
        assert not o.success and o.parse_issue == fe.issue


def test_baselines_meet_offline_windows_and_delays() -> None:
    from fleet.execution.scenario import Disturbance

    ep, fe = _ep("constraint_free", 2)  # four moves: both agents get two
    calm = run_baseline("centralized", fe.mission, fe.actions, ep)  # type: ignore[arg-type]
    first = {a: next(c.t_end for c in calm.trace if c.agent == a) for a in ("agent_0", "agent_1")}
    rough = Scenario(disturbances=(Disturbance(0.0, "robot_offline", robot="agent_0", duration=100.0),
                                   Disturbance(0.0, "delay", robot="agent_1", duration=7.0)))
    hit = run_baseline("centralized", fe.mission, fe.actions, ep, scenario=rough)  # type: ignore[arg-type]
    got = {a: next(c.t_end for c in hit.trace if c.agent == a) for a in ("agent_0", "agent_1")}
    assert got["agent_0"] == pytest.approx(first["agent_0"] + 100.0)
    assert got["agent_1"] == pytest.approx(first["agent_1"] + 7.0)
    assert replay(ep, hit.trace).success


def test_methods_find_their_scheduler_by_name_at_run_time(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    # stand-in registrations (greedy under the other names) for the back-ends of the other branch:
    # the methods need no change once the real ones are registered
    for name in ("milp", "auction"):
        monkeypatch.setitem(BACKENDS, name, BACKENDS["greedy"])
    ep, fe = _ep("temporal", 14)
    ref = run_method("fleet", ep, fe=fe)
    for m in ("fleet-milp", "fleet-auction", "fleet-milp-uniform"):
        check_available(m)
        o = run_method(m, ep, fe=fe)
        assert o.error == "" and o.success == ref.success and o.percent_complete == ref.percent_complete
    # both names resolve to the same registered back-end: same scheduler, same fitness, same seed
    assert run_method("fleet-milp", ep, fe=fe).trace == run_method("fleet-auction", ep, fe=fe).trace
