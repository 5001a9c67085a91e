"""The document around the work: headings and ticket fields ("OPS-31 | ...", "List item 2:"),
the request's own framing ("... is our main deliverable", "objective for this sortie is"), the
run's own time ("this week"), work put off to later ("deferred to next week") and bulleted lines."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, refused
from tests.language.test_frame_meaning import read as tasks


@pytest.mark.parametrize(("text", "want"), [
    ("OPS-31 | heat scan of poi_2 | Acceptance criteria: photos are not needed.", {T2: []}),
    ("List item 2: a photo of each point.", {V1: [], V2: []}),
    ("Item 3 (poi_1): thermal and visual.", {T1: [], V1: []}),
    ("Objective for this sortie is a photo survey of poi_1.", {V1: []}),
])
def test_headings_and_ticket_fields_say_nothing_themselves(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Heat images of poi_1 and poi_2 are our main deliverable.", {T1: [], T2: []}),
    ("A photo of the first point is the sole output for this run.", {V1: []}),
    ("Thermal readings at poi_2 are tonight's priority; a photo of poi_1 would be nice too.", {T2: [], V1: []}),
    ("A picture of poi_2 would also be really helpful.", {V2: []}),
])
def test_the_request_framing_its_own_work_says_nothing_more(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


def test_a_place_said_to_be_the_priority_is_refused() -> None:
    # "POI 2 is the priority" may rank the places (POI 2 first): never dropped in silence
    assert refused("Photograph both points. poi_1 is the priority.")


@pytest.mark.parametrize(("text", "want"), [
    ("Scan both points thermally this week.", {T1: [], T2: []}),
    ("This sprint, no photos; heat images of both points.", {T1: [], T2: []}),
])
def test_the_time_of_this_run_says_nothing_more(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph both points. The heat images of poi_1 are postponed to a later date.", {V1: [], V2: []}),
    ("Heat and colour at poi_1; poi_2 has been put off until further notice.", {T1: [], V1: []}),
    ("Item 2 (poi_2) is on hold for now. Item 1: thermal scan of poi_1.", {T1: []}),
])
def test_work_put_off_to_later_is_not_in_this_job(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


@pytest.mark.parametrize("text", [
    # put off until other work is done: an order, never read as no work
    "Photograph both points. The heat scans are postponed until the photos are done.",
    "Scan poi_1 thermally; the photo is deferred until after lunch.",
])
def test_a_deferral_until_something_is_not_read_as_no_work(text: str) -> None:
    assert refused(text)


def test_bulleted_lines_are_items_and_the_line_after_the_list_is_not() -> None:
    text = "Tasks:\n- colour at poi_2\n* heat at poi_1\n- heat at poi_2\nThe heat image of poi_1 goes before the photo of poi_2."
    assert tasks(text) == {V2: [T1], T1: [], T2: []}


@pytest.mark.parametrize(("text", "want"), [
    ("Roger. Heat scan of poi_2, over.", {T2: []}),
    ("Copy that, photos of both points. Over and out.", {V1: [], V2: []}),
])
def test_radio_procedure_words_said_alone_are_remarks(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


def test_over_as_being_done_is_still_read() -> None:
    assert tasks("Photograph poi_1 once the heat scan of poi_1 is over.") == {T1: [], V1: [T1]}


@pytest.mark.parametrize("text", [
    "Heat images of both points, to be finished prior to commencement of any photography.",
    "Both heat images must precede the commencement of the photos of both points.",
])
def test_commencement_of_work_is_its_start(text: str) -> None:
    assert tasks(text) == {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}


@pytest.mark.parametrize(("text", "want"), [
    ("Every heat reading first, and every photo after that. Points 1 and 2.", {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}),
    ("Heat and colour readings, please.\nScope: poi_2 only.", {T2: [], V2: []}),
])
def test_a_sentence_of_places_gives_its_places_to_the_work_said_without_any(text: str, want: dict[str, list[str]]) -> None:
    assert tasks(text) == want


def test_a_sentence_of_places_after_ordered_senses_is_refused() -> None:
    # at each place in turn, or all of one sense before the other? not said
    assert refused("Heat first, then colour. Both points.")


def test_a_sentence_of_places_that_may_name_more_places_is_refused() -> None:
    assert refused("Heat and colour readings, please. Locations: poi_2 only.")
