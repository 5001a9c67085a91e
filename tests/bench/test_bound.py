"""The completion bound: no method's successful run finishes below it, and it is reached where
nothing can be shared (one move)."""

from __future__ import annotations

import dataclasses

import pytest

from fleet.bench.bound import completion_bound
from fleet.bench.episodes import load_suite
from fleet.bench.generate import generate_suite
from fleet.bench.methods import front_end, run_method

METHODS = ("fleet", "fleet-base", "decentralized", "centralized")


def _episode(suite: str, eid: str):  # type: ignore[no-untyped-def]
    return next(e for e in load_suite(f"benchmarks/data/{suite}/episodes.jsonl") if e.episode_id == eid)


def test_one_move_is_done_in_exactly_the_bound() -> None:
    four = _episode("partnr_final2", "final2-cf-14")  # four objects from the living room table to the kitchen table
    ep = dataclasses.replace(four, instruction="Move the apple from the living room table to the kitchen table.")
    fe = front_end(ep)
    assert fe.mission is not None and len(fe.mission.tasks) == 1
    bound = completion_bound(ep, fe.mission, fe.actions)
    assert bound > 0
    assert run_method("fleet", ep, fe=fe).sim_time_s == pytest.approx(bound)


def test_the_agents_share_the_work_of_many_moves() -> None:
    ep = _episode("partnr_final2", "final2-cf-14")
    fe = front_end(ep)
    assert fe.mission is not None and len(fe.mission.tasks) == 4
    one = dataclasses.replace(ep, instruction="Move the apple from the living room table to the kitchen table.")
    single = completion_bound(one, front_end(one).mission, front_end(one).actions)  # type: ignore[arg-type]
    bound = completion_bound(ep, fe.mission, fe.actions)
    # two agents, four moves: more than one move's time, less than four
    assert single < bound < 4 * single
    assert all(run_method(m, ep, fe=fe).sim_time_s >= bound - 1e-6 for m in METHODS)


def test_a_move_in_steps_starts_where_the_previous_step_put_the_object() -> None:
    # "First bring the toy airplane and toy pineapple to the living room. Then move them to the
    # dining room": the second moves fetch from the living room, not from the bedroom.
    ep = _episode("partnr_fresh3", "fresh3-tp-302")
    fe = front_end(ep)
    assert fe.mission is not None
    out = run_method("fleet", ep, fe=fe)
    assert out.success and out.sim_time_s >= completion_bound(ep, fe.mission, fe.actions) - 1e-6


def test_no_successful_run_of_any_method_finishes_below_the_bound() -> None:
    checked = 0
    for g in generate_suite(16, seed=3):
        fe = front_end(g.episode)
        if fe.mission is None:
            continue
        bound = completion_bound(g.episode, fe.mission, fe.actions)
        for m in METHODS:
            out = run_method(m, g.episode, fe=fe)
            if out.success:
                checked += 1
                assert out.sim_time_s >= bound - 1e-6, (g.episode.episode_id, m, out.sim_time_s, bound)
    assert checked >= 40


def test_three_moves_for_two_agents_need_two_moves_of_one_agent() -> None:
    four = _episode("partnr_final2", "final2-cf-14")
    one = dataclasses.replace(four, instruction="Move the apple from the living room table to the kitchen table.")
    three = dataclasses.replace(four, instruction="Move the apple, the candle holder and the spatula from the living "
                                                  "room table to the kitchen table.")
    single = completion_bound(one, front_end(one).mission, front_end(one).actions)  # type: ignore[arg-type]
    fe = front_end(three)
    assert fe.mission is not None and len(fe.mission.tasks) == 3
    bound = completion_bound(three, fe.mission, fe.actions)
    # shared out, three equal moves make 1.5 moves per agent; but one agent makes two of them
    assert bound == pytest.approx(2 * single)
    assert all(run_method(m, three, fe=fe).sim_time_s >= bound - 1e-6 for m in METHODS)
