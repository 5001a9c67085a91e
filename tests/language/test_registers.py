"""Registers of speech around the request: dialect words and dropped letters are respelt and said,
chat fillers, hesitations, radio calls, letter and contract framing are remarks, and the words that
could carry work or a rule are still read or reported."""

from __future__ import annotations

import pytest

from fleet.language import build_mission
from fleet.language.offline import dialect, spelling
from tests.language.test_frame_meaning import CROSS_TEAM, LEAP_TEAM, refused
from tests.language.test_frame_meaning import read as tasks

T1, T2, V1, V2 = "thermal_poi_1", "thermal_poi_2", "visual_poi_1", "visual_poi_2"


# -- dialect and dropped letters --------------------------------------------------------------------

@pytest.mark.parametrize(("typed", "read_as"), [
    ("gie POI 1 a heat scan", "give POI 1 a heat scan"),
    ("baith POIs wi' the heat camera", "both POIs with the heat camera"),
    ("a photie o' the bucket an' a'", "a photo of the bucket as well"),
    ("Y'all scan POI 2", "You scan POI 2"),
    ("keep lookin' at POI 1, no turn-takin'", "keep looking at POI 1, no turn-taking"),
    ("send 'em both", "send them both"),
])
def test_dialect_words_are_written_out(typed: str, read_as: str) -> None:
    text, changes = spelling.respell(typed)
    assert text == read_as
    assert changes, "a respelling is always said"


@pytest.mark.parametrize("typed", ["the cabin", "o'clock", "'cabin'", "an apple"])
def test_plain_words_and_quotes_stay_as_typed(typed: str) -> None:
    assert spelling.respell(typed)[0] == typed


def test_the_dialect_table_writes_out_to_plain_words() -> None:
    assert all(w.isalpha() and w != plain for w, plain in dialect.WORDS.items())


def test_a_scots_request_is_read_with_its_respellings_said() -> None:
    text = "Gie baith POIs a heat scan, an' tak a photie o' the bucket an' a'."
    assert tasks(text) == {T1: [], T2: [], V2: []}
    warnings = build_mission(text, CROSS_TEAM).warnings
    assert any("'baith' as 'both'" in w for w in warnings)


def test_a_southern_request_with_dropped_gs_is_read() -> None:
    assert tasks("Y'all go on and start lookin' at POI 2 with the heat camera, then the picture takin' there.") == {T2: [], V2: [T2]}


def test_a_dropped_g_in_an_advance_is_read() -> None:
    got = tasks("Leapfrog 'em four metres, two metres a hop, takin' turns, spot_b first.", LEAP_TEAM)
    assert sorted(got) == ["advance_spot_a_1", "advance_spot_a_2", "advance_spot_b_1", "advance_spot_b_2"]


# -- chat, hesitations and courtesy ----------------------------------------------------------------

@pytest.mark.parametrize("text", [
    "heat scan of POI 1 lol and one of POI 2",
    "POI 1 and POI 2 need heat scans tho",
    "Righto, heat scans of both POIs, ken.",
    "Heat scans at both POIs, cheers pal",
    "Heat scans at both POIs, mate.",
    "Heat scans at both POIs, danke. Gracias!",
    "uh heat scans at POI 1 and POI 2",
    "Heat scan at POI 1. Oh and one at POI 2 too.",
    "ok quick one, heat scans at both POIs, gotta run",
])
def test_fillers_and_thanks_carry_no_work(text: str) -> None:
    assert tasks(text) == {T1: [], T2: []}


def test_a_hesitation_after_read_words_may_take_them_back() -> None:
    assert any("erm" in s for s in refused("Heat scan at POI 1, erm, POI 2."))


def test_an_address_word_beside_work_is_never_a_remark() -> None:
    # "mate" could be the other robot: only a clause of its own is a word of address
    assert refused("Heat scan at POI 1 with its mate.")


# -- radio calls, letters, briefings and contracts ----------------------------------------------------

@pytest.mark.parametrize("text", [
    "Control to all units: heat scans at both POIs. Control out.",
    "All stations, this is base. Heat scans at both POIs. Over.",
    "Good day. Tasking: heat scans at both POIs.",
    "Please note the following: heat scans at both POIs. With many thanks, Jo",
    "Alright folks! Heat scans at both POIs. Let's go!",
    "Heat scans at both POIs. Any questions? No? Great.",
    "hey its sam, heat scans at both POIs pls",
    "Heat scans at both POIs. Visitors please stay behind the rope.",
    "Heat scans at both POIs. Clear skies, batteries at eighty percent.",
    "The client has requested heat scans at both POIs. Photos are not required for this work order.",
    "We would be most grateful for heat scans at both POIs.",
    "Morning all, a short briefing before we begin. Heat scans at both POIs.",
    "Hi team, many thanks for yesterday. Heat scans at both POIs.",
])
def test_framing_around_the_request_is_a_remark(text: str) -> None:
    assert tasks(text) == {T1: [], T2: []}


def test_a_contract_party_does_the_work_and_a_defined_term_names_its_place() -> None:
    text = ('Notwithstanding anything in this agreement, the Supplier shall photograph POI 1 (the "Premises"). '
            "The Supplier shall thereafter scan the Premises thermally. No other work is authorized.")
    assert tasks(text) == {V1: [], T1: [V1]}


def test_a_term_in_a_parenthesis_without_quotes_is_no_definition_of_a_place_noun() -> None:
    assert refused("Photograph POI 1 (the site). Then scan the site thermally.")


def test_a_reason_of_harm_goes_with_the_one_robot_rule() -> None:
    mission = build_mission("One robot at a POI at a time; they are fragile. Heat scans at both POIs.", CROSS_TEAM)
    assert dict(mission.mission.resources) == {"poi_1": 1, "poi_2": 1}


def test_nothing_to_harm_goes_with_leave_to_share_not_with_the_rule() -> None:
    assert tasks("The robots may share a POI; it isn't fragile. Heat scans at both POIs.") == {T1: [], T2: []}
    assert refused("One robot at a POI at a time; they are not delicate. Heat scans at both POIs.")


# -- references and instruments ----------------------------------------------------------------------

def test_spots_after_a_preposition_are_the_places() -> None:
    assert tasks("Heat camera and RGB camera to both spots.") == {T1: [], T2: [], V1: [], V2: []}


def test_spots_after_an_inspection_verb_are_the_places() -> None:
    assert tasks("The RGB robot photographs both spots.") == {V1: [], V2: []}


def test_listen_as_a_clause_of_its_own_calls_for_attention() -> None:
    assert tasks("Right, listen - heat scans at both POIs.") == {T1: [], T2: []}
    assert any("Listen" in s for s in refused("Listen at both POIs."))


def test_spots_as_the_subject_are_the_robots() -> None:
    assert tasks("Both spots should photograph POI 2.") == {V2: []}


def test_an_electro_optical_camera_is_visual() -> None:
    assert tasks("EO imagery of POI 2, then the electro-optical camera at POI 1.") == {V2: [], V1: [V2]}


def test_the_latter_of_two_places_said_apart() -> None:
    assert tasks("Scan the cone thermally, and then scan the bucket thermally. The latter also needs a photo.") == {
        T1: [], T2: [T1], V2: []}


def test_the_latter_of_one_place_is_a_question() -> None:
    assert any("latter" in s for s in refused("Scan the cone thermally. The latter also needs a photo."))


def test_a_possessive_of_the_warm_one() -> None:
    assert tasks("The bucket needs a heat scan. The cone needs a photo. Do the warm one's photo first.") == {V1: [], T2: [V1]}


def test_an_instrument_for_a_place_said_by_its_warmth() -> None:
    assert tasks("Use the thermal camera for the warm one and the RGB camera for the cold one.") == {T1: [], V2: []}


def test_the_heat_stuff_is_the_thermal_work() -> None:
    assert tasks("Photos of both POIs. No need for the heat stuff.") == {V1: [], V2: []}


def test_same_said_as_a_clause_copies_the_work() -> None:
    assert tasks("Photograph POI 2, then scan it thermally. Then POI 1, same way.") == {V2: [], T2: [V2], V1: [T2], T1: [V1]}


def test_a_place_first_in_a_sentence_about_one_robot_orders_that_robots_work() -> None:
    text = "The thermal robot checks both POIs, POI 2 first. The RGB robot photographs POI 2."
    assert tasks(text) == {T2: [], T1: [T2], V2: []}


def test_at_every_place_is_each_place_in_turn() -> None:
    assert tasks("Photos and heat scans at both POIs, the photo first at every location.") == {V1: [], T1: [V1], V2: [], T2: [V2]}


def test_a_call_to_watch_and_an_outlook_heading_carry_no_advance() -> None:
    got = tasks("Now watch, everyone: spot_a moves two metres, then spot_b two metres, taking turns, four metres in all.", LEAP_TEAM)
    assert sorted(got) == ["advance_spot_a_1", "advance_spot_a_2", "advance_spot_b_1", "advance_spot_b_2"]
    got = tasks("Movement outlook: both robots advancing on their own to 4 m in 2 m steps, no alternation. Clear skies.", LEAP_TEAM)
    assert got["advance_spot_a_2"] == ["advance_spot_a_1"] and got["advance_spot_b_1"] == []


def test_an_instrument_kept_idle_is_its_sense_left_out() -> None:
    assert tasks("Both cameras on POI 2. Keep the thermal camera switched off.") == {V2: []}
    assert tasks("Photograph and heat-scan POI 1; the RGB camera can stay in the van.") == {T1: []}


def test_an_instrument_kept_at_a_place_or_until_a_time_is_reported() -> None:
    assert refused("Both cameras on POI 2. Keep the RGB camera parked until the thermal scan is done.")
