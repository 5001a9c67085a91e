"""`fleet bench partnr`: determinism per seed, workers, the --json shape, artifacts, bad input."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from fleet.bench.generate import generate_suite
from fleet.bench.runner import markdown_table, run_bench, unread_note, write_artifacts
from fleet.cli import main

DATA = Path(__file__).parents[1] / "data" / "bench2"
METHODS = ("fleet", "fleet-base", "decentralized", "centralized")


@pytest.fixture(scope="module")
def suite():  # type: ignore[no-untyped-def]
    return [g.episode for g in generate_suite(12, seed=0, n_agents=2)]


def test_deterministic_per_seed_and_across_workers(suite) -> None:  # type: ignore[no-untyped-def]
    a = run_bench(suite, METHODS, seeds=[1], workers=1).to_json()
    b = run_bench(suite, METHODS, seeds=[1], workers=1).to_json()
    c = run_bench(suite, METHODS, seeds=[1], workers=2).to_json()
    assert a == b == c
    assert len(a["episodes"]) == len(suite) * len(METHODS)


def test_macro_average_and_categories(suite) -> None:  # type: ignore[no-untyped-def]
    res = run_bench(suite, METHODS)
    for m in METHODS:
        bc = res.by_category(m)
        assert {c: v["n"] for c, v in bc.items()} == {"constraint_free": 3, "spatial": 3, "temporal": 4, "heterogeneous": 3}
        # the paper's average: over constraint-free, heterogeneous and temporal, not over episodes
        want = sum(bc[c]["success"] for c in ("constraint_free", "heterogeneous", "temporal")) / 3
        assert res.average(m)["success"] == pytest.approx(want)
        sel = [o for o in res.outcomes if o.method == m and "temporal" in o.categories]
        assert bc["temporal"]["success"] == pytest.approx(sum(o.success for o in sel) / len(sel))


def test_json_shape_through_the_cli(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    rc = main(["bench", "partnr", "--n", "8", "--methods", "fleet,decentralized,fleet-milp", "--seed", "0",
               "--out", str(tmp_path / "o"), "--json"])
    assert rc == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) == {"methods", "episodes"}
    from fleet.schedulers import BACKENDS

    expect = {"fleet", "decentralized"} | ({"fleet-milp"} if "milp" in BACKENDS else set())
    assert set(data["methods"]) == expect
    for m in data["methods"].values():
        assert set(m) == {"by_category", "average"} and set(m["average"]) == {"success", "percent_complete"}
        for cat in m["by_category"].values():
            assert set(cat) == {"n", "success", "percent_complete"}
    assert len(data["episodes"]) == 8 * len(expect)
    assert set(data["episodes"][0]) == {"episode_id", "method", "success", "percent_complete", "sim_time_s",
                                        "bound_s", "error"}
    assert all(e["error"] is None for e in data["episodes"])
    # the bound is the episode's, the same for every method, and no successful run is below it
    bounds: dict[str, set[float]] = {}
    for e in data["episodes"]:
        bounds.setdefault(e["episode_id"], set()).add(e["bound_s"])
        assert not e["success"] or e["sim_time_s"] >= e["bound_s"] - 1e-6
    assert all(len(b) == 1 and min(b) > 0 for b in bounds.values())
    rows = list(csv.DictReader((tmp_path / "o" / "episodes.csv").open()))
    assert len(rows) == 8 * len(expect)
    assert (tmp_path / "o" / "success.png").read_bytes()[:4] == b"\x89PNG"
    table = (tmp_path / "o" / "table.md").read_text()
    assert table.startswith("| method | constraint-free | heterogeneous | temporal (+ spatial) | average |")
    if "milp" not in BACKENDS:
        assert "| fleet-milp | skipped: " in table


def test_dev_episodes_file(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    rc = main(["bench", "partnr", "--episodes", "benchmarks/data/partnr_dev/episodes.jsonl", "--methods", "centralized",
               "--out", str(tmp_path), "--json"])
    assert rc == 0
    data = json.loads(capsys.readouterr().out)
    assert {c: v["n"] for c, v in data["methods"]["centralized"]["by_category"].items()} == {
        "constraint_free": 13, "spatial": 25, "temporal": 17, "heterogeneous": 14}


@pytest.mark.parametrize("args, message", [
    (["--methods", "fleet,nope"], "unknown method 'nope'"),
    (["--noise", "drop_edge=7"], "drop_edge must be in [0, 1]"),
    (["--agents", "4"], "--agents must be 2 or 3"),
    (["--frontend", "gpt"], "unknown front-end 'gpt'"),
    (["--scenario", str(DATA / "bad_noise_scenario.yaml")], "failure_rate"),
    (["--episodes", str(DATA / "missing.jsonl")], "missing.jsonl"),
])
def test_bad_input_exits_2(tmp_path, capsys, args, message) -> None:  # type: ignore[no-untyped-def]
    rc = main(["bench", "partnr", "--n", "2", "--out", str(tmp_path), *args])
    assert rc == 2
    assert message in capsys.readouterr().err


def test_table_layout(suite, tmp_path) -> None:  # type: ignore[no-untyped-def]
    res = run_bench(suite[:4], ("centralized",))
    paths = write_artifacts(res, tmp_path)
    md = markdown_table(res)
    assert paths["md"].read_text() == md + "\n" + unread_note(res)
    line = md.splitlines()[2]
    bc = res.by_category("centralized")
    assert line.startswith(f"| centralized | {bc['constraint_free']['success']:.2f} (n=1) | "
                           f"{bc['heterogeneous']['success']:.2f} (n=1) | {bc['temporal']['success']:.2f} (n=1) |")


def test_llm_front_end_needs_its_endpoint(tmp_path, capsys, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    for var in ("FLEET_LLM_BASE_URL", "FLEET_LLM_API_KEY", "FLEET_LLM_MODEL"):
        monkeypatch.delenv(var, raising=False)
    rc = main(["bench", "partnr", "--n", "2", "--frontend", "llm", "--out", str(tmp_path)])
    assert rc == 2
    assert "FLEET_LLM_" in capsys.readouterr().err
    assert not (tmp_path / "episodes.csv").exists()  # nothing ran


def test_endpoint_failure_aborts_the_run(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    from fleet.language import LLMConfig
    from tests.fakellm import FakeLLM

    ep = generate_suite(1, seed=0)[0].episode
    with FakeLLM([("status", 503)] * 4) as fake:
        cfg = LLMConfig(fake.base_url, "sk-test", "fake-model", timeout=5, max_retries=2, backoff_s=0.01)  # type: ignore[call-arg]
        from fleet.errors import ExternalError

        with pytest.raises(ExternalError):
            run_bench([ep], ("centralized",), frontend="llm", llm=cfg)


def test_llm_front_end_calls_are_counted() -> None:
    from fleet.language import LLMConfig
    from tests.fakellm import FakeLLM

    ep = [g.episode for g in generate_suite(4, seed=0)][3]  # heterogeneous: "... clean the toy airplane"
    furn = ep.scene.furniture[0].id
    graph = {"tasks": [{"id": "tidy", "description": "tidy up", "duration": 20, "dependencies": [],
                        "capabilities": ["pick", "place"], "location": furn, "resources": []}]}
    fit = {"scores": [{"robot": a.id, "task": "tidy", "score": 0.5, "reason": "-"} for a in ep.agents]}
    with FakeLLM([("json", graph), ("json", fit)]) as fake:
        cfg = LLMConfig(fake.base_url, "sk-test", "fake-model", timeout=5, max_retries=2, backoff_s=0.01)  # type: ignore[call-arg]
        res = run_bench([ep], ("fleet",), frontend="llm", llm=cfg)
        assert len(fake.requests) == 2
    (o,) = res.outcomes
    assert o.llm_calls == 2 and o.error == ""
    assert res.extras("fleet")["llm_calls"] == 2.0
    assert not o.success  # a task without household skill calls changes nothing (documented limit)


def test_run_bench_refuses_a_scenario_naming_robots_an_episode_lacks() -> None:
    from fleet.errors import InputError
    from fleet.execution import scenario_from_dict

    suite = [g.episode for g in generate_suite(1, seed=0, n_agents=2)]
    scen = scenario_from_dict({"disturbances": [{"at": 5, "kind": "robot_offline", "robot": "agent_7"}]}, source="s.yaml")
    with pytest.raises(InputError, match=r"s\.yaml: disturbances\[0\]\.robot: unknown robot 'agent_7' \(episode '.*' has agent_0, agent_1\)"):
        run_bench(suite, ["fleet"], scenario=scen)


def test_plain_tables_give_the_completion_bound_and_disturbed_ones_do_not(suite) -> None:  # type: ignore[no-untyped-def]
    from fleet.bench.runner import suite_table
    from fleet.execution.scenario import scenario_from_dict

    plain = run_bench(suite[:6], ("fleet", "decentralized"))
    rough = run_bench(suite[:6], ("fleet", "decentralized"), scenario=scenario_from_dict({"duration_noise": 0.3}))
    common = plain.common()
    assert common and not plain.below_bound()
    bound = plain.bound(common)
    assert 0 < bound <= min(plain.efficiency(m, common)["completion_s"] for m in plain.methods)
    row = next(line for line in markdown_table(plain).splitlines() if line.startswith("| lower bound"))
    assert row.split("|")[7].strip() == f"{bound:.1f}"  # the completion column
    assert "lower bound" not in markdown_table(rough)  # noisy durations may beat it
    row = next(line for line in suite_table(plain, rough).splitlines() if line.startswith("| lower bound"))
    assert row.split("|")[6].strip() == f"{bound:.1f}"
