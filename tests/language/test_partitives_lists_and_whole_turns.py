"""Work named as a whole and then the part wanted ("of the heat scans, only the bucket's one"), a
"last" or "first" said after the work, orders against a list of work, a place's turn said whole
("the bucket first (entirely)") and place orders scoped to their sentence's work: each read right
or reported, never misread in silence."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, V1, V2, read, refused


@pytest.mark.parametrize(("text", "want"), [
    ("Take pictures of both points of interest. Of the heat scans, only the one at the ice bucket.", {V1: [], V2: [], T2: []}),
    ("Photograph the two POIs. Of the IR images, just the one of the cone.", {V1: [], T1: [], V2: []}),
    ("Heat-scan both POIs. Of the photos, only the one at poi_2.", {T1: [], V2: [], T2: []}),
    ("Thermally scan both POIs. As for photos, only the cone.", {V1: [], T1: [], T2: []}),
    ("Photograph both POIs. Thermal scans: only the one at the bucket.", {V1: [], V2: [], T2: []}),
    ("Photograph both POIs. Of the thermal readings, only the one at the far POI.", {V1: [], V2: [], T2: []}),
    ("Photograph both POIs. Of the thermal scans, we need just the one at the cone.", {V1: [], T1: [], V2: []}),
    ("Photograph the cone. Of the thermal readings, only the one at the bucket.", {V1: [], T2: []}),
    ("Photograph both POIs. Of the heat scans, skip the one at the cone.", {V1: [], V2: [], T2: []}),
    ("Photograph both POIs. Of the thermal readings, none at the bucket.", {V1: [], T1: [], V2: []}),
    ("Photograph both POIs. Of the thermal readings, only the one at the bucket, and do it after its photo.", {V1: [], V2: [], T2: [V2]}),
])
def test_a_part_of_work_named_as_a_whole_is_the_work_at_those_places(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Photograph every POI and heat-scan poi_2; the heat scan goes last.", {V1: [], V2: [], T2: [V1, V2]}),
    ("Use the IR camera on every POI, and the RGB camera on poi_2; the RGB goes last.", {T1: [], T2: [], V2: [T1, T2]}),
    ("Photograph each POI, and scan the bucket thermally; thermal last.", {V1: [], V2: [], T2: [V1, V2]}),
    ("Heat-scan both POIs and photograph the bucket. The photo comes last.", {T1: [], T2: [], V2: [T1, T2]}),
    ("Use the vision model on every POI, and the heat camera on the cone; the heat camera goes first.", {T1: [], V1: [T1], V2: [T1]}),
    ("Photograph both POIs and heat-scan the cone; save the heat scan for last.", {V1: [], V2: [], T1: [V1, V2]}),
    ("Keep the photo of poi_2 for last: it starts only after the heat scan of poi_1, the photo of poi_1 and the heat scan of poi_2 are done.",
     {T1: [], V1: [], T2: [], V2: [T1, T2, V1]}),
])
def test_last_or_first_said_after_the_work_is_before_or_after_all_of_it(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Inspect both POIs visually and thermally. The thermal at poi_2 begins only after the visual at poi_1, "
     "the thermal at poi_1 and the visual at poi_2 are complete.", {V1: [], T1: [], V2: [], T2: [T1, V1, V2]}),
    ("Photograph both POIs and heat-scan poi_1. The heat scan starts only once the photo at poi_1 and the photo at poi_2 are done.",
     {V1: [], V2: [], T1: [V1, V2]}),
    ("Inspect both POIs thermally and photograph poi_2. The photo waits until the thermal at poi_1 and the thermal at poi_2 are finished.",
     {T1: [], T2: [], V2: [T1, T2]}),
    ("Inspect both POIs visually and thermally. Before the visual at poi_1, the thermal at poi_1 and the thermal at poi_2 must be done.",
     {T1: [], T2: [], V2: [], V1: [T1, T2]}),
    ("Once the thermal at poi_1 and the thermal at poi_2 are done, photograph poi_1. Heat-scan both POIs.", {T1: [], T2: [], V1: [T1, T2]}),
    ("Visual goes last: it starts only after the heat scan of poi_1 and the heat scan of poi_2 are complete.",
     {T1: [], T2: [], V1: [T1, T2], V2: [T1, T2]}),
])
def test_every_item_of_a_listed_order_is_ordered(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize("text", [
    "Heat goes last: only after the photo and heat scan at poi_2 and the photo at poi_1 are done.",
    "Photograph and heat-scan both POIs. Thermal goes last: after the photo and the heat scan of the cone and the photo of the bucket.",
])
def test_work_said_to_wait_for_part_of_itself_is_reported(text: str) -> None:
    assert refused(text)


@pytest.mark.parametrize(("text", "want"), [
    ("Photos of the cone and the bucket, the bucket first (entirely).", {V2: [], V1: [V2]}),
    ("Photos of both POIs, cone first (completely).", {V1: [], V2: [V1]}),
    ("Thermal images of both POIs, bucket first (entirely), then the cone.", {T2: [], T1: [T2]}),
    ("Photograph poi_1 and poi_2, poi_2 first in its entirety.", {V2: [], V1: [V2]}),
    ("Photos of poi_1 and poi_2, poi_1 entirely last.", {V2: [], V1: [V2]}),
    ("Photograph and heat-scan both POIs, the bucket first (fully).", {V2: [], T2: [], V1: [T2, V2], T1: [T2, V2]}),
])
def test_a_turn_said_whole_is_the_work_asked_there_not_every_sense(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Heat-scan both POIs, cone first and then bucket. The photo is only needed at the cone, after the cone's thermal.",
     {T1: [], T2: [T1], V1: [T1]}),
    ("Heat-scan both POIs, bucket first and then cone. A photo only at the bucket, after its heat scan.", {T2: [], T1: [T2], V2: [T2]}),
    ("Thermal at both POIs, poi_1 first, then poi_2. Also photograph poi_1 after its thermal.", {T1: [], T2: [T1], V1: [T1]}),
    ("Photograph both POIs, cone first then bucket. Thermal is needed only at the bucket, after the bucket's photo.",
     {V1: [], V2: [V1], T2: [V2]}),
    ("Heat-scan both POIs, cone first and then bucket. Visual is only needed at the bucket, before the bucket's heat scan.",
     {T1: [], V2: [], T2: [T1, V2]}),
    # a place order said in a sentence of places only orders all the work there
    ("Photograph and heat-scan both POIs. Cone first, then bucket.", {V1: [], T1: [], V2: [T1, V1], T2: [T1, V1]}),
])
def test_a_place_order_beside_its_sentences_work_orders_that_work_only(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want
