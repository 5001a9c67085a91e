"""PARTNR scenes from initial_state samplers, compact annotations, and the development set."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from fleet.bench.episodes import load_suite
from fleet.bench.evaluation import Tracker
from fleet.bench.oracle import oracle_trace
from fleet.bench.partnr_scenes import (
    episode_from_annotation,
    evaluation_from_lines,
    parse_proposition,
    scene_from_initial_state,
)
from fleet.bench.partnr_sets import build_set, default_instructions, stale_files
from fleet.bench.replay import replay
from fleet.errors import InputError
from tests.conftest import ROOT

DATA = ROOT / "benchmarks" / "data"
DEV = DATA / "partnr_dev"

ENTRY = {
    "episode_id": 7,
    "instruction": "Tidy up.",
    "initial_state": [
        {"number": 3, "object_classes": ["hammer", "c-clamp"], "furniture_names": ["table_0", "cabinet_3"],
         "allowed_regions": ["living_room_0"]},
        {"number": 2, "object_classes": ["lamp"], "furniture_names": ["table_1", "shelves_2"],
         "allowed_regions": ["laundryroom/mudroom_0", "bedroom_1"], "object_states": {"is_powered_on": True}},
        {"number": 1, "object_classes": ["shoe"], "furniture_names": ["floor"], "allowed_regions": ["hallway_0"]},
        {"name": "common sense", "number": "3", "excluded_object_classes": ["book"], "common_sense_object_classes": True,
         "location": "on", "furniture_names": [], "exclude_existing_objects": True},
    ],
}


def test_scene_from_samplers() -> None:
    scene = scene_from_initial_state(ENTRY, furniture={"bed_50": "bedroom_1"}, faucets=["table_0"])
    assert [r.id for r in scene.rooms] == ["living_room_0", "laundryroom_mudroom_0", "bedroom_1", "hallway_0"]
    rooms = {f.id: f.room for f in scene.furniture}
    assert rooms == {"table_0": "living_room_0", "cabinet_3": "living_room_0", "table_1": "laundryroom_mudroom_0",
                     "shelves_2": "bedroom_1", "bed_50": "bedroom_1"}
    f = scene.furniture_index
    assert f["cabinet_3"].openable and not f["table_0"].openable and f["table_0"].faucet
    o = scene.object_index
    # classes and furniture cycle in sampler order; ids count per class
    assert [(x.id, x.relation, x.target) for x in scene.objects[:6]] == [
        ("hammer_0", "on", "table_0"), ("c_clamp_0", "within", "cabinet_3"), ("hammer_1", "on", "table_0"),
        ("lamp_0", "on", "table_1"), ("lamp_1", "on", "shelves_2"), ("shoe_0", "floor", "hallway_0"),
    ]
    assert dict(o["lamp_0"].states) == {"is_powered_on": True}  # the sampler's state wins
    assert dict(o["shoe_0"].states) == {"is_clean": False}  # afforded, default dirty
    clutter = scene.objects[6:]
    assert len(clutter) == 3 and not any(x.cls == "book" for x in clutter)  # "3", book excluded


def test_scene_rejects_conflicting_annotations() -> None:
    with pytest.raises(InputError, match="table_0"):
        scene_from_initial_state(ENTRY, furniture={"table_0": "bedroom_1"})
    with pytest.raises(InputError, match="unknown entities: vase_9"):
        scene_from_initial_state(ENTRY, states={"vase_9": {"is_clean": True}})


def test_compact_lines() -> None:
    p = parse_proposition("on*2!same: cup_0 cup_1 cup_2 | table_5 table_6")
    assert p.function_name == "is_on_top"
    assert dict(p.args) == {"object_handles": ["cup_0", "cup_1", "cup_2"], "receptacle_handles": ["table_5", "table_6"],
                            "number": 2, "is_same_receptacle": True}
    assert parse_proposition("room: x | kitchen_0").args["room_ids"] == ["kitchen_0"]
    assert dict(parse_proposition("powered_off: lamp_0").args) == {"object_handles": ["lamp_0"], "number": 1}
    c = parse_proposition("cluster: a | b c | d")
    assert dict(c.args) == {"*args": [["a"], ["b", "c"], ["d"]], "number": [1, 1, 1], "l2_threshold": 0.5}
    for bad in ("under: a | b", "on: a", "clean: a | b", "cluster: a"):
        with pytest.raises(ValueError):
            parse_proposition(bad)


def test_automatic_dependencies_and_terminal_set() -> None:
    ev = evaluation_from_lines(
        ["on: a | t1", "on: b | t1", "next: a | b",  # group 0
         "on: a | t2", "room: c | r1", "floor: c", "dirty: d",  # group 1
         "clean: d"],  # group 2
        groups=[[0, 1, 2], [3, 4, 5, 6], [7]],
        same=[[0, 1]],
    )
    deps = {(d.proposition_indices, d.depends_on, d.relation_type, d.dependency_mode) for d in ev.dependencies}
    assert deps == {
        ((2,), (0, 1), "while_satisfied", "any"),  # (a) next-to while its placements hold
        ((3,), (0,), "after_satisfied", "any"),  # (b) second step of a's move
        ((5,), (4,), "while_satisfied", "any"),  # (c) on the floor of the room it must be in
        ((7,), (6,), "after_satisfied", "any"),  # (d) clean after the earlier 'dirty'
    }
    temporal, same, terminal = ev.constraints
    assert set(temporal.dag_edges) == {(a, b) for a in (0, 1, 2) for b in (3, 4, 5, 6)} | {(b, 7) for b in (3, 4, 5, 6)}
    assert same.type == "SameArgConstraint" and same.arg_names == ("receptacle_handles", "receptacle_handles")
    # 0 and 6 are earlier steps; 2 hangs on 0 by while_satisfied, so it goes too
    assert terminal.proposition_indices == (1, 3, 4, 5, 7)
    with pytest.raises(ValueError, match="cover each proposition once"):
        evaluation_from_lines(["on: a | t"], groups=[[0], [0]])


@pytest.mark.slow
@pytest.mark.parametrize("name", ["partnr_dev", "partnr_fresh", "partnr_fresh2", "partnr_fresh3", "partnr_final",
                                  "partnr_final2"])
def test_annotated_sets_are_up_to_date(name: str) -> None:
    """episodes.jsonl and the oracle traces are exactly what `fleet bench build-set` makes of the annotations."""
    built = build_set(DATA / name / "annotations.yaml", default_instructions())
    assert stale_files(built, DATA / name) == []


def test_dev_set_is_annotated_per_category() -> None:
    eps = load_suite(DEV / "episodes.jsonl")
    by_cat = Counter(e.extras["x_partnr"]["category"] for e in eps)
    assert all(by_cat[c] >= 12 for c in ("constraint_free", "spatial", "temporal", "heterogeneous")), by_cat
    for e in eps:
        assert e.extras["x_partnr"]["category"] in e.categories
        src = e.extras["x_partnr"]
        assert src["file"].startswith(("300_", "30_")) and "train" in src["file"]


def test_every_dev_episode_is_solvable_and_not_solved_at_the_start() -> None:
    for e in load_suite(DEV / "episodes.jsonl"):
        trace = oracle_trace(e)
        result = replay(e, trace)
        assert result.success, e.episode_id
        assert 0 not in result.tracker.satisfied_at, e.episode_id
        assert not replay(e, []).success


def test_annotation_errors_name_the_annotation(tmp_path: Path) -> None:
    templates = {"t.json": [ENTRY]}
    base = {"id": "dev-x", "file": "t.json", "episode": 7, "category": "constraint_free",
            "props": ["on: hammer_0 | table_1"]}
    ep = episode_from_annotation(base, templates)
    assert ep.episode_id == "dev-x" and ep.instruction == "Tidy up."
    with pytest.raises(InputError, match=r"dev-x.*unknown object handle 'mug_0'"):
        episode_from_annotation({**base, "props": ["on: mug_0 | table_1"]}, templates)
    with pytest.raises(InputError, match=r"dev-x.*annotated as spatial"):
        episode_from_annotation({**base, "category": "spatial"}, templates)
    with pytest.raises(InputError, match="no PARTNR entry '8'"):
        episode_from_annotation({**base, "episode": "8"}, templates)
    with pytest.raises(InputError, match="unknown annotation key 'colour'"):
        episode_from_annotation({**base, "colour": 1}, templates)


def test_the_partnr_kettle_semantics_on_a_dev_episode() -> None:
    # dev-he-5: cups go next to the kettle only after it is filled and on (temporal groups)
    (e,) = [x for x in load_suite(DEV / "episodes.jsonl") if x.episode_id == "dev-he-5"]
    t = Tracker(e.evaluation)
    assert len(t.evaluation.propositions) == 7
    assert set(e.evaluation.temporal_edges) == {(a, b) for a in (0, 1, 2) for b in (3, 4, 5, 6)}


def test_initial_furniture_state() -> None:
    entry = {**ENTRY, "initial_furniture_state": [
        {"name": "all tables are clean", "furniture_classes": ["table"], "object_states": {"is_clean": True}},
        {"name": "one shelf dirty", "furniture_classes": ["shelves"], "number": "1", "object_states": {"is_clean": False}},
    ]}
    f = scene_from_initial_state(entry, furniture={"bedside_table_50": "bedroom_1"}).furniture_index
    assert f["table_0"].states["is_clean"] and f["table_1"].states["is_clean"]
    assert f["bedside_table_50"].states["is_clean"]  # a bedside table is a table
    assert not f["cabinet_3"].states["is_clean"] and not f["shelves_2"].states["is_clean"]
