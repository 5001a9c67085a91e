"""The fixed few-shot examples: each answer is a valid reply for its own team, and the prompts carry them."""

from __future__ import annotations

import json
from typing import Any

import pytest

from fleet.language.fewshot import decomposition_prompt, examples, fitness_prompt
from fleet.language.fitness import mask_and_normalize
from fleet.language.parsed import mission_from_graph
from fleet.language.spec import FitnessReply, TaskGraph, check_fitness, check_task_graph, team_schema
from fleet.model import FrozenDict, Mission, Robot
from fleet.schedulers import solve
from fleet.verify import verify

DECOMPOSITION = examples()["decomposition"]
FITNESS = examples()["fitness"]


def team_of(ex: dict[str, Any]) -> Mission:
    robots = tuple(Robot(id=r["id"], capabilities=frozenset(r["capabilities"]), start=r["start"], profile=r["profile"])
                   for r in ex["team"])
    return Mission(name="example", robots=robots, tasks=(),
                   locations=FrozenDict({k: tuple(v) for k, v in ex["locations"].items()}))


def test_the_examples_cover_both_hardware_trials_and_households() -> None:
    names = " ".join(ex["name"] for ex in DECOMPOSITION)
    assert "hardware trial 1" in names and "hardware trial 2" in names and "household" in names
    assert any("household" in ex["name"] for ex in FITNESS) and any("trial 1" in ex["name"] for ex in FITNESS)
    # together they show every part of the contract: order, exclusive resources, more than one task kind
    tasks = [t for ex in DECOMPOSITION for t in ex["answer"]["tasks"]]
    assert any(t["dependencies"] for t in tasks) and any(t["resources"] for t in tasks)
    assert len({c for t in tasks for c in t["capabilities"]}) >= 6


@pytest.mark.parametrize("ex", DECOMPOSITION, ids=lambda ex: ex["name"][:30])
def test_decomposition_example_round_trips_and_makes_a_verified_mission(ex: dict[str, Any]) -> None:
    graph = TaskGraph.model_validate(ex["answer"])
    assert graph.model_dump() == ex["answer"]  # nothing dropped or coerced
    team = team_of(ex)
    caps = sorted({c for r in team.robots for c in r.capabilities})
    assert check_task_graph(graph, caps, team.location_ids, team.location_ids,
                            robots=[r.capabilities for r in team.robots]) == []
    # the answer is also a reply structured output could produce: it fits the team's schema enums
    props = team_schema("decomposition", capabilities=caps, locations=team.location_ids,
                        resources=team.location_ids)["properties"]["tasks"]["items"]["properties"]
    for t in graph.tasks:
        assert set(t.capabilities) <= set(props["capabilities"]["items"]["enum"])
    m = mission_from_graph([t.model_dump() for t in graph.tasks], team, None, name="example")
    res = solve(m, solver="greedy", time_limit=5)
    assert verify(m, res).ok


@pytest.mark.parametrize("ex", FITNESS, ids=lambda ex: ex["name"][:30])
def test_fitness_example_round_trips_and_normalises(ex: dict[str, Any]) -> None:
    reply = FitnessReply.model_validate(ex["answer"])
    assert reply.model_dump() == ex["answer"]
    robots = [r["id"] for r in ex["robots"]]
    tasks = [t["id"] for t in ex["tasks"]]
    assert check_fitness(reply, robots, tasks) == []
    # a robot lacking a required capability is graded 0, as the prompt says
    caps = {r["id"]: set(r["capabilities"]) for r in ex["robots"]}
    for s in reply.scores:
        need = set(next(t["capabilities"] for t in ex["tasks"] if t["id"] == s.task))
        if not need <= caps[s.robot]:
            assert s.score == 0.0
    team = Mission(name="example", robots=tuple(Robot(id=r["id"], capabilities=frozenset(r["capabilities"]))
                                                for r in ex["robots"]),
                   tasks=(), locations=FrozenDict())
    graph = [{"id": t["id"], "description": t["description"], "duration": 10, "dependencies": [],
              "capabilities": t["capabilities"], "location": None, "resources": []} for t in ex["tasks"]]
    m = mission_from_graph(graph, team, None, name="example")
    raw: dict[str, dict[str, float]] = {}
    for s in reply.scores:
        raw.setdefault(s.robot, {})[s.task] = s.score
    fit = mask_and_normalize(raw, m)
    assert all(0.0 <= v <= 1.0 for row in fit.values() for v in row.values())


def test_prompts_carry_every_example_and_the_instruction_between_markers() -> None:
    text = decomposition_prompt(team="r (navigate)", locations=["home"], capabilities=["navigate"],
                                instruction="Go {home} now")
    for ex in DECOMPOSITION:
        assert ex["instruction"] in text
        for t in ex["answer"]["tasks"]:
            assert json.dumps(t) in text
    assert "<<<INSTRUCTION\nGo {home} now\nINSTRUCTION>>>" in text
    ftext = fitness_prompt(robots="r: \"x\" (navigate)", tasks="t \"go\" requires navigate", instruction="Go")
    for ex in FITNESS:
        for s in ex["answer"]["scores"]:
            assert json.dumps(s) in ftext
    # the reason is written before the score (grading, then the grade)
    assert ftext.index('"reason"') < ftext.index('"score"')


def test_the_decomposition_prompt_says_what_stands_at_a_described_place() -> None:
    text = decomposition_prompt(team="r (navigate)", locations=["home", "shed"], capabilities=["navigate"],
                                instruction="Go to the red door", descriptions={"shed": "a shed\nwith a red door"})
    assert "Locations: home, shed (a shed with a red door)\n" in text
    assert "Locations: home, shed\n" in decomposition_prompt(team="r (navigate)", locations=["home", "shed"],
                                                             capabilities=["navigate"], instruction="Go")
