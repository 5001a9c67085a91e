"""Typos and shorthand of the parser's own words are respelt before any reader runs, each said in a
warning; a word the parser, English or the team's names already have is never touched, and two
candidates are never guessed between."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from fleet.language.offline import spelling
from fleet.language.offline.english import NEAR_DOMAIN_WORDS
from fleet.language.offline.state import ParseState
from fleet.language.offline.words import FUNCTION_WORDS
from fleet.model.scene import load_scene
from tests.language.houses import HOUSE, TEAMS
from tests.language.test_frame_meaning import CROSS_TEAM, LEAP_TEAM, T1, T2, V1, V2, refused
from tests.language.test_frame_meaning import read as tasks

ALL = {V1: [], T1: [], V2: [], T2: []}


def warnings(text: str, team=CROSS_TEAM) -> list[str]:  # type: ignore[no-untyped-def]
    return list(build_mission(text, team).warnings)


@pytest.mark.parametrize(("text", "graph", "said"), [
    # a letter swapped, dropped, doubled or changed, in senses, actions, places and rules
    ("Thremal and visaul inspection of every POI.", ALL, ["'Thremal' as 'thermal'", "'visaul' as 'visual'"]),
    ("Insepct both POIs thermaly and visualy.", ALL, ["'Insepct' as 'inspect'", "'thermaly' as 'thermally'"]),
    ("Photogrpah poi_1 once the heat scan of it is done.", {T1: [], V1: [T1]}, ["'Photogrpah' as 'photograph'"]),
    ("Both POIs in all modalites; no two robots at one POI simultaneusly.", ALL,
     ["'modalites' as 'modalities'", "'simultaneusly' as 'simultaneously'"]),
    ("Heat scan of poi_2 exclusivly.", {T2: []}, ["'exclusivly' as 'exclusively'"]),
    ("Thermal scans of both POIs, the fisrt one aftre the second.", {T2: [], T1: [T2]}, ["'fisrt' as 'first'", "'aftre' as 'after'"]),
])
def test_a_typo_of_a_domain_word_is_read_and_said(text: str, graph: dict[str, list[str]], said: list[str]) -> None:
    assert tasks(text) == graph
    got = warnings(text)
    for s in said:
        assert f"read {s}" in got


@pytest.mark.parametrize(("text", "graph"), [
    ("vis + therm @ pt 1 and pt 2", ALL),
    ("therm insp of pts 1 and 2 b4 any vis insp", {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}),
    ("IR pic of PT2 w/ the IR dog, nothing at pt 1", {T2: []}),
    ("thermal char. poi_1 + poi_2", {T1: [], T2: []}),
    ("temp reading at poi_2", {T2: []}),
    ("tqa at poi_1, no vis anywhere", {T1: []}),
    ("chk both pts w/ IR thn a foto of pt 1", {T1: [], T2: [], V1: [T1, T2]}),
    ("Insp. POI 1 w/ IR, nxt a vis chk of POI 2", {T1: [], V2: [T1]}),
])
def test_shorthand_of_a_domain_word_is_written_out(text: str, graph: dict[str, list[str]]) -> None:
    assert tasks(text) == graph
    assert any(w.startswith("read ") for w in warnings(text))


@pytest.mark.parametrize(("text", "exclusive"), [
    ("IR and RGB at both POIs, excl per poi", True),
    ("IR and RGB at both POIs; mutex", True),
    ("IR and RGB at both POIs, no mutex", False),
    ("Heat scans of both POIs; the RGB dog isnt needed, and robots may share a POI", False),
    # a typo of a permission or a prohibition keeps its polarity
    ("Heat scans of both POIs; robots are alowed to share a POI", False),
    ("Heat scans of both POIs; two robots at one POI are forbiden", True),
    ("Heat scans of both POIs, no overlaping at a POI", True),
    # a 4-letter word with a letter dropped: "nevr" is "never", the rule stays a prohibition
    ("Heat scans of both POIs; two robots may nevr share a POI", True),
    ("Heat scans of both POIs; evry POI takes one robot at a time", True),
])
def test_shorthand_of_a_rule_keeps_its_polarity(text: str, exclusive: bool) -> None:
    mission = build_mission(text, CROSS_TEAM).mission
    assert bool(mission.resources) is exclusive


@pytest.mark.parametrize(("text", "graph"), [
    ("IR and RGB at both POIs, max. one robot per POI", ALL),
    ("heat scan of the point approx. 21 m out", {T2: []}),
])
def test_the_point_of_an_abbreviation_is_no_full_stop(text: str, graph: dict[str, list[str]]) -> None:
    assert tasks(text) == graph
    assert "." not in spelling.respell(text)[0]


def test_excl_before_a_place_is_excluding_and_stays_as_typed() -> None:
    """"all POIs excl. poi_2" says excluding, not exclusive: left as typed, and so reported."""
    text, changes = spelling.respell("IR and RGB at all POIs excl. poi_2")
    assert "excl" in text and not changes
    assert "excl" in refused("IR and RGB at all POIs excl. poi_2")


def test_leapfrog_words_and_robot_names() -> None:
    got = build_mission("Leapfrog 12 m in 4 m segs, sopt b goes first", LEAP_TEAM)
    assert [t["id"] for t in got.task_graph][:2] == ["advance_spot_b_1", "advance_spot_a_1"]
    assert "read 'sopt' as 'spot'" in got.warnings
    got = build_mission("Advnace 12 m in 3 m incrs, altenating, Spot A leads", LEAP_TEAM)
    assert len(got.task_graph) == 8 and got.task_graph[0]["id"] == "advance_spot_a_1"


@pytest.mark.parametrize(("typed", "candidates"), [
    ("nything", {"anything", "nothing"}),  # a negation or its opposite: never guessed
    ("bside", {"beside", "side"}),
    ("ounds", {"bounds", "sounds"}),
    # a function word is the other candidate: "need" or "never", "should" or "sound", "been" or "begin"
    ("neer", {"never"}),
    ("sould", {"sound"}),
    ("bein", {"begin"}),
])
def test_two_candidates_are_never_guessed_between(typed: str, candidates: set[str]) -> None:
    assert candidates <= spelling.targets()
    assert candidates <= spelling.one_edit(typed) and len(candidates | (spelling.one_edit(typed) & FUNCTION_WORDS)) > 1
    assert spelling.correction(typed) is None


def test_chat_shorthand_is_not_read_as_a_near_domain_word() -> None:
    """"prio" (a ticket's priority) is one letter from "prior", an order word: the table says what it is."""
    assert spelling.respell("prio: high")[0] == "priority: high"
    assert spelling.correction("prio") is None  # the table, not a guess, reads it


def test_an_ambiguous_typo_stays_refused() -> None:
    assert "nything" in refused("Heat scans of both POIs, but do nything at POI 2")


@pytest.mark.parametrize("word", ["sport", "insect", "white", "plates", "alteration", "evacuation", "print", "senior",
                                  "root", "fist", "dept", "pint", "cones"])
def test_a_common_english_word_is_never_respelt(word: str) -> None:
    assert word in NEAR_DOMAIN_WORDS
    assert spelling.correction(word) is None


def test_words_the_parser_spells_are_never_respelt() -> None:
    known = spelling.known_words() | spelling.targets()
    assert {"scans", "poi", "thermo", "dont", "pls", "vqa", "pic"} <= known
    assert "talke" not in known, "a typo a docstring quotes as an example is no known word"
    assert all(spelling.correction(w) is None for w in known)
    # every shorthand is of a word no table of the parser has yet
    assert not set(spelling.SHORTHAND) & known


@pytest.mark.parametrize("text", [
    "poi_1 spot_ir LF-07 12 m 3rd thermla-imaging POI2",  # ids, numbers, hyphenated compounds
    "Go to the sofa and thx",
    "no visual at poi_1",
])
def test_ids_numbers_and_read_words_are_left_alone(text: str) -> None:
    assert spelling.respell(text) == (text, [])


def test_names_of_the_team_and_world_are_never_respelt() -> None:
    assert spelling.correction("sweap") == "sweep"
    assert spelling.respell("bring the sweap here", frozenset({"sweap"})) == ("bring the sweap here", [])
    scene = load_scene(HOUSE)
    from fleet.model import load_team

    st = ParseState.new(load_team(TEAMS / "house_mixed.yaml"), scene)
    names = spelling.names(st)
    for o in scene.objects:
        assert set(o.cls.split("_")) <= names


def test_a_span_reported_unread_is_quoted_as_typed() -> None:
    typed = "Heat scans of both POIs; the gizmo wobbles simultaneusly"
    with pytest.raises(PartialReading) as err:
        build_mission(typed, CROSS_TEAM)
    spans = [u["text"] for u in err.value.unread]
    assert spans and all(s in typed for s in spans)
    changes = spelling.respell("vis char. of pt 2")[1]
    assert spelling.as_typed("visual characterisation", changes, "vis char. of pt 2") == "vis char"
    assert spelling.quoted_as_typed("not understood: 'point 2'", changes, "vis char. of pt 2") == "not understood: 'pt 2'"


@pytest.mark.parametrize(("typed", "respelt"), [
    ("photo of both POIs w/RGB dog, w/o the IR dog", "photo of both POIs with RGB dog, without the IR dog"),
    ("heat scans w/out the RGB robot", "heat scans without the RGB robot"),
    ("the robto's camera", "the robot's camera"),
    ("and/or the IR/RGB, either/or", "and/or the IR/RGB, either/or"),
])
def test_glued_and_possessive_forms(typed: str, respelt: str) -> None:
    assert spelling.respell(typed)[0] == respelt


def test_each_change_keeps_its_span_in_the_text_as_typed() -> None:
    typed = "therm of pt2 b4 vis"
    _text, changes = spelling.respell(typed)
    assert [(typed[r.start:r.end], r.read_as) for r in changes] == [
        ("therm", "thermal"), ("pt2", "point 2"), ("b4", "before"), ("vis", "visual")]
