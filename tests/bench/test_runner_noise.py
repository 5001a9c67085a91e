"""The runner with the LLM decision-error model: deterministic, shared decomposition, ε = 0 is the
plain run."""

from __future__ import annotations

import dataclasses

import pytest

from fleet.bench.generate import generate_suite
from fleet.bench.noise import NO_NOISE, Noise, parse_noise
from fleet.bench.runner import run_bench
from fleet.bench.tables import gap_table, read_only, run_sweep, sweep_table
from fleet.errors import InputError

METHODS = ("fleet", "fleet-base", "decentralized", "centralized")


@pytest.fixture(scope="module")
def suite():  # type: ignore[no-untyped-def]
    episodes = [g.episode for g in generate_suite(8, seed=0, n_agents=2)]
    # one instruction nobody can read, so the parser-read subset is a strict subset
    return [*episodes[:3], dataclasses.replace(episodes[3], instruction="Juggle the torches."), *episodes[4:]]


def _rows(res):  # type: ignore[no-untyped-def]
    return [o.row() | {"wall_s": 0} for o in res.outcomes]


def test_parse_decision_error() -> None:
    assert parse_noise("decision_error=0.1") == Noise(decision_error=0.1)
    assert parse_noise("drop_edge=0.1,decision_error=0.2").spec() == \
        "drop_edge=0.1,wrong_capability=0,duration_sigma=0,decision_error=0.2"
    with pytest.raises(InputError, match="decision_error must be in"):
        parse_noise("decision_error=1.5")


def test_decision_errors_deterministic_across_runs_and_workers(suite) -> None:  # type: ignore[no-untyped-def]
    noise = Noise(decision_error=0.2)
    a = run_bench(suite, METHODS, seeds=[1], noise=noise)
    b = run_bench(suite, METHODS, seeds=[1], noise=noise)
    c = run_bench(suite, METHODS, seeds=[1], noise=noise, workers=2)
    assert _rows(a) == _rows(b) == _rows(c)
    errs = [o for o in a.outcomes if o.decision_errors]
    assert errs  # at 0.2 some decisions go wrong
    # a different seed draws different errors
    d = run_bench(suite, METHODS, seeds=[2], noise=noise)
    assert [o.decision_errors for o in d.outcomes] != [o.decision_errors for o in a.outcomes]


def test_eps_zero_is_the_plain_run_and_the_decomposition_is_shared(suite) -> None:  # type: ignore[no-untyped-def]
    plain = run_bench(suite, METHODS, noise=NO_NOISE)
    zero = run_bench(suite, METHODS, noise=Noise(decision_error=0.0))
    assert _rows(plain) == _rows(zero)
    noisy = run_bench(suite, METHODS, noise=Noise(decision_error=0.5))
    by = {(o.episode_id, o.method): o for o in noisy.outcomes}
    for ep in suite:
        dec = {m: by[ep.episode_id, m].decision_errors.split("+")[0] for m in ("fleet-base", "centralized")}
        # fleet-base makes no LLM decision but the decomposition, which it shares with centralized
        assert by[ep.episode_id, "fleet-base"].decision_errors in ("", dec["centralized"])
        assert dec["fleet-base"] in ("", dec["centralized"])


def test_sweep_tables(suite) -> None:  # type: ignore[no-untyped-def]
    sw = run_sweep(suite[:4], ("fleet", "decentralized"), (0.0, 0.5))
    plain = run_bench(suite[:4], ("fleet", "decentralized"))
    assert sw[0.0].to_json() == plain.to_json()
    md = sweep_table(sw)
    assert md.splitlines()[2].startswith(f"| fleet | 0 | {plain.by_category('fleet')['constraint_free']['success']:.2f} |")
    assert md.splitlines()[0].endswith("| method errors |")
    assert all(line.endswith(f"| {sum(sw[0.0].errors('fleet').values())} |") for line in md.splitlines()[2:3])
    gap = gap_table(sw).splitlines()
    het = sw[0.5].by_category("fleet")["heterogeneous"]["success"] - \
        sw[0.5].by_category("decentralized")["heterogeneous"]["success"]
    assert gap[3].startswith(f"| 0.5 | {het:+.2f} |")
    read = read_only(sw[0.5])
    assert read.outcomes and all(not o.parse_issue for o in read.outcomes)
    assert len(read.outcomes) == sum(not o.parse_issue for o in sw[0.5].outcomes) < len(sw[0.5].outcomes)


def test_sweep_takes_only_the_swept_methods_of_a_given_plain_run(suite) -> None:  # type: ignore[no-untyped-def]
    plain = run_bench(suite[:2], ("fleet", "fleet-base", "decentralized"))
    sw = run_sweep(suite[:2], ("fleet", "decentralized"), (0.0, 0.5), given={0.0: plain})
    assert sw[0.0].methods == ("fleet", "decentralized")
    assert {o.method for o in sw[0.0].outcomes} == {"fleet", "decentralized"}
    assert [line.split(" | ")[0] for line in sweep_table(sw).splitlines()[2:]] == ["| fleet"] * 2 + ["| decentralized"] * 2
