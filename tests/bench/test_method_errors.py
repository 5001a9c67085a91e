"""Method errors: a run that raised, timed out or was cut at the budget says so in `error`, and
every output (episodes.csv, table.md, --json) carries it apart from plain failures."""

from __future__ import annotations

import csv
import dataclasses
import json

import pytest

from fleet.bench import methods
from fleet.bench.episodes import Budget
from fleet.bench.generate import generate_episode
from fleet.bench.methods import front_end, run_method
from fleet.bench.runner import markdown_table, run_bench, write_artifacts


def _ep():  # type: ignore[no-untyped-def]
    return generate_episode(0, 1, "constraint_free", 2).episode


@pytest.mark.parametrize("name", ["fleet", "decentralized", "centralized", "fleet-base"])
def test_a_small_action_budget_is_a_cut_not_a_plain_failure(name: str) -> None:
    ep = dataclasses.replace(_ep(), budget=Budget(1800.0, 1))
    out = run_method(name, ep, fe=front_end(ep))
    assert not out.success
    assert out.error.startswith("cut at budget:"), out.error


def test_a_short_time_budget_is_a_cut() -> None:
    ep = dataclasses.replace(_ep(), budget=Budget(3.0, 60))
    for name in ("fleet", "centralized"):
        out = run_method(name, ep, fe=front_end(ep))
        assert not out.success and out.error.startswith("cut at budget:"), (name, out.error)


def test_a_crash_is_raised_with_its_type(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import fleet.execution

    def boom(*a, **k):  # type: ignore[no-untyped-def]
        raise ZeroDivisionError("boom")

    monkeypatch.setattr(fleet.execution, "run_mission", boom)
    ep = _ep()
    out = run_method("fleet", ep, fe=front_end(ep))
    assert out.error == "raised: ZeroDivisionError: boom" and not out.success


def test_the_wall_clock_limit_stops_a_run(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr(methods, "WALL_LIMIT_S", 0.0)
    ep = _ep()
    out = run_method("fleet", ep, fe=front_end(ep))
    assert out.error.startswith("timed out:") and not out.success


def test_errors_have_their_own_column_everywhere(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    ep = _ep()
    cut = dataclasses.replace(ep, episode_id="cut", budget=Budget(1800.0, 1))
    res = run_bench([ep, cut], ("fleet", "centralized"))
    assert res.errors("fleet") == {"raised": 0, "timed out": 0, "cut at budget": 1}
    md = markdown_table(res)
    assert "| method errors |" in md.splitlines()[0]
    assert "| 1 (cut at budget 1) |" in md.splitlines()[2]
    paths = write_artifacts(res, tmp_path)
    rows = {(r["episode_id"], r["method"]): r for r in csv.DictReader(paths["csv"].open())}
    assert rows[("cut", "fleet")]["error"].startswith("cut at budget:") and rows[(ep.episode_id, "fleet")]["error"] == ""
    data = json.loads(json.dumps(res.to_json()))
    errs = {(e["episode_id"], e["method"]): e["error"] for e in data["episodes"]}
    assert errs[(ep.episode_id, "fleet")] is None and errs[("cut", "centralized")].startswith("cut at budget:")


def test_completion_time_and_idle_on_the_runs_every_method_solved() -> None:
    ep = _ep()
    cut = dataclasses.replace(ep, episode_id="cut", budget=Budget(1800.0, 1))
    res = run_bench([ep, cut], ("fleet", "centralized"))
    assert res.common() == [(ep.episode_id, 0)]
    for m in ("fleet", "centralized"):
        mine = next(o for o in res.outcomes if o.method == m and o.episode_id == ep.episode_id)
        assert res.efficiency(m) == {"n": 1, "completion_s": mine.sim_time_s, "idle_s": mine.idle_s}


def test_the_suite_table_reads_runs_back_from_their_csv(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from fleet.bench.runner import read_result, suite_table

    ep = _ep()
    cut = dataclasses.replace(ep, episode_id="cut", budget=Budget(1800.0, 1))
    res = run_bench([ep, cut], ("fleet", "centralized"))
    write_artifacts(res, tmp_path / "plain", "fleet bench partnr --n 2")
    back = read_result(tmp_path / "plain" / "episodes.csv")
    assert [o.row() for o in back.outcomes] == [o.row() for o in res.outcomes]
    table = suite_table(back, back)
    assert "| success under disturbances | method errors |" in table.splitlines()[0]
    assert "| 1 (cut at budget 1) / 1 (cut at budget 1) |" in table
    stamp = (tmp_path / "plain" / "stamp.txt").read_text()
    assert "commit " in stamp and "cores" in stamp and "`fleet bench partnr --n 2`" in stamp


def test_a_task_whose_object_an_offline_robot_holds_waits_for_that_robot() -> None:
    # fresh3-cf-0: agent_0 picks the toy bee by 6.5 s and places it at 19 s; offline from 10 s to
    # 70 s it holds the bee, which the human cannot take from its hands: the task waits for it.
    from fleet.bench.episodes import load_suite
    from fleet.execution.scenario import scenario_from_dict

    ep = next(e for e in load_suite("benchmarks/data/partnr_fresh3/episodes.jsonl") if e.episode_id == "fresh3-cf-0")
    plain = run_method("fleet", ep, fe=front_end(ep))
    pick = next(c for c in plain.trace if c.skill == "pick" and c.args["object"] == "toy_bee_0")
    place = next(c for c in plain.trace if c.skill == "place" and c.args["object"] == "toy_bee_0")
    assert pick.agent == "agent_0" and pick.t_end < 10.0 < place.t_end
    offline = scenario_from_dict({"disturbances": [{"at": 10, "kind": "robot_offline", "robot": "agent_0", "duration": 60}]})
    out = run_method("fleet", ep, fe=front_end(ep), scenario=offline)
    assert out.success and not out.error
    bee = [c for c in out.trace if c.skill == "place" and c.args["object"] == "toy_bee_0"]
    assert [c.agent for c in bee] == ["agent_0"] and bee[0].t_end > 70.0


def test_a_retried_task_goes_on_from_where_the_world_is() -> None:
    # "set every bowl and all the kettles inside the kitchen fridge" under the disturbance suite:
    # a failed close after the place, or after the pick, is retried without redoing the fetch
    # (which failed at once, "not at the cabinet", until the attempts or the budget ran out).
    from fleet.bench.generate import generate_suite
    from fleet.execution.scenario import load_scenario

    ep = next(g.episode for g in generate_suite(300, seed=0) if g.episode.episode_id == "gen-0-constraint_free-236")
    out = run_method("fleet-milp", ep, fe=front_end(ep), scenario=load_scenario("benchmarks/data/scenarios/partnr_rough.yaml"))
    assert out.success and not out.error, out.error
