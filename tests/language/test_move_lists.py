"""Move lists in a house of two bedrooms: which room "another" means, what "to the chest of
drawers" puts the object on, lists and sentences that lost a comma or a full stop, the room a
next-to reference is in, sentences that say where things are, and objects no step handles."""

from __future__ import annotations

import pytest

from fleet.language import build_mission
from fleet.language.offline import mentions
from fleet.language.offline.state import Op, ParseState
from fleet.language.refusal import PartialReading
from fleet.model import load_team
from fleet.model.scene import load_scene
from tests.language.houses import DATA, TEAMS

TEAM = load_team(TEAMS / "household.yaml")
WORLD = load_scene(DATA / "two_bedrooms.yaml")


def _places(text: str) -> dict[str, tuple[str, str]]:
    p = build_mission(text, TEAM, WORLD)
    return {t: (a["args"]["target"], a["args"]["relation"]) for t, acts in p.actions.items() for a in acts
            if a["skill"] == "place"}


def test_another_room_is_not_the_room_the_object_is_in() -> None:
    # the bee is in bedroom_0 (on its chest of drawers); "another bedroom" is bedroom_1, where
    # the only piece of furniture is its chest of drawers
    assert _places("Take the toy bee from the chest of drawers to another bedroom.")["move_toy_bee_0"] == ("chest_of_drawers_1", "on")
    assert _places("Carry the vase to a different bedroom.")["move_vase_0"] == ("chest_of_drawers_1", "on")
    assert _places("Carry the vase to the bedroom.")["move_vase_0"][0] == "chest_of_drawers_1"  # it is in the other one


def test_to_a_chest_of_drawers_is_on_top_and_into_it_is_within() -> None:
    assert _places("Move the vase to the chest of drawers in the other bedroom.")["move_vase_0"] == ("chest_of_drawers_1", "on")
    assert _places("Move the vase into the chest of drawers in the other bedroom.")["move_vase_0"] == ("chest_of_drawers_1", "within")
    # a cabinet holds things inside: "to the cabinet" is within it
    assert _places("Bring the vase to the cabinet.")["move_vase_0"] == ("cabinet_0", "within")


def test_a_list_that_lost_a_comma_after_a_room_keeps_every_item() -> None:
    got = _places("The bowl should be on the table in the bedroom the teapot on the table in the bedroom, "
                  "and the candle on the chest of drawers.")
    assert set(got) == {"move_bowl_0", "move_teapot_0", "move_candle_0"}
    assert got["move_teapot_0"][0] == "table_0"


def test_an_object_no_step_handles_is_reported() -> None:
    # a reader that lost the teapot: only the bowl's move came out of the sentence
    st = ParseState.new(TEAM, WORLD)
    st.ops.append(Op("move", obj="bowl_0", target="table_0"))
    assert mentions.unhandled(st, "Put the bowl and the teapot on the bedroom table.") == ["teapot"]
    # a warning that names it (a no-op, a framing sentence) already says what became of it
    st.warnings.append("no-op: the teapot is already there")
    assert mentions.unhandled(st, "Put the bowl and the teapot on the bedroom table.") == []
    # a span reported whole is not reported again
    st.warnings.clear()
    st.unparsed.append("juggle the teapot")
    assert mentions.unhandled(st, "Put the bowl on the table and juggle the teapot.") == []


@pytest.mark.parametrize("text", [
    "Bring the bowl to the table where the teapot is.",
    "Put the candle on the table that has the vase.",
    "Move the bowl to the bedroom table next to the vase and the candle.",
    "Move the bowl to the bedroom. I'll wipe the table with the candle out of the way.",
])
def test_objects_that_describe_a_place_or_the_users_own_work_are_not_reported(text: str) -> None:
    p = build_mission(text, TEAM, WORLD)
    assert p.unparsed == ()


def test_a_sentence_that_lost_its_full_stop_before_a_capitalised_verb_is_two() -> None:
    p = build_mission("Move the bowl and the teapot to the bedroom table Place them next to each other.", TEAM, WORLD)
    nexts = {t: a["args"].get("next_to") for t, acts in p.actions.items() for a in acts if a["skill"] == "place"}
    assert p.unparsed == () and set(nexts) == {"move_bowl_0", "move_teapot_0"} and "bowl_0" in nexts.values()


def test_a_next_to_reference_is_taken_in_the_room_the_object_goes_to() -> None:
    # the hat is on the bedroom chair; the floor of the dining room is next to the dining chair
    p = build_mission("Place the hat on the floor in the dining room next to the chair.", TEAM, WORLD)
    assert p.actions["move_hat_0"][-1]["args"]["next_to"] == "chair_1"
    # a reference that names its room keeps it
    p = build_mission("Move the hat to the dining room, next to the chair in the bedroom.", TEAM, WORLD, allow_partial=True)
    assert all(a["args"].get("next_to") != "chair_1" for a in p.actions.get("move_hat_0", []))


def test_a_sentence_that_says_where_things_are_gives_them_their_objects() -> None:
    p = build_mission("Oops, the toy food got left on the hallway shelves. Can we move all of them to the cabinet?", TEAM, WORLD)
    assert p.unparsed == () and set(p.actions) == {"move_toy_food_0", "move_toy_food_1"}
    assert any(w.startswith("says where things are") for w in p.warnings)
    # not where the world has them: no description of the world, so it is not passed over
    with pytest.raises(PartialReading):
        build_mission("The toy food is on the bed. Move all of them to the cabinet.", TEAM, WORLD)


def test_make_sure_to_starts_a_clause_of_its_own() -> None:
    p = build_mission("Move the bowl and the teapot to the bedroom table and make sure to place them next to each other.", TEAM, WORLD)
    nexts = [a["args"].get("next_to") for acts in p.actions.values() for a in acts if a["skill"] == "place"]
    assert p.unparsed == () and any(nexts)


def test_an_exclamation_is_framing() -> None:
    p = build_mission("What a day! Move the bowl to the bedroom table.", TEAM, WORLD)
    assert p.unparsed == () and set(p.actions) == {"move_bowl_0"}


def test_the_things_on_a_place_are_what_is_there_now() -> None:
    p = build_mission("Move the items on the dining table to the bedroom table.", TEAM, WORLD)
    assert set(p.actions) == {"move_bowl_0", "move_teapot_0"}
    # "on it" with nothing to refer to is no summary of the job: it is reported
    with pytest.raises(PartialReading, match="on it"):
        build_mission("Move the items on it to the bedroom table.", TEAM, WORLD)


def test_clearing_a_place_is_framing_only_when_a_move_spells_it_out() -> None:
    p = build_mission("We should clear off the dining table before lunch. Move the things on it to the bedroom table.", TEAM, WORLD)
    assert p.unparsed == () and set(p.actions) == {"move_bowl_0", "move_teapot_0"}
    with pytest.raises(PartialReading, match="clear off the dining table"):
        build_mission("We should clear off the dining table before lunch. Move the hat to the bedroom.", TEAM, WORLD)


def test_deciding_where_to_put_an_object_is_framing_that_gives_it_its_object() -> None:
    p = build_mission("Let's figure out where to display the vase. First, put it on the dining table.", TEAM, WORLD)
    assert p.unparsed == () and p.actions["move_vase_0"][-1]["args"]["target"] == "table_1"
