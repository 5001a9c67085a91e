"""An "or" between two places or two senses of the work asks for one of them, and the reading cannot
choose: it is reported, never read as "and". Under a negation an "or" is both ("don't photograph POI
1 or POI 2")."""

from __future__ import annotations

import pytest

from tests.language.test_frame_meaning import T1, T2, read, refused


@pytest.mark.parametrize("text", [
    "Thermally inspect POI 1 or POI 2.",
    "Take a photo at the cone or the ice bucket.",
    "Use the IR or the RGB camera at POI 1.",
    "Heat-scan POI 1, and photograph POI 2 or POI 1.",
    "Go to POI 1 or POI 2 and take a heat scan there.",
    "Photograph POI 2 or POI 1, whichever is closer.",
])
def test_a_choice_is_reported(text: str) -> None:
    assert any(" or " in span for span in refused(text))


@pytest.mark.parametrize(("text", "want"), [
    ("Don't photograph POI 1 or POI 2. Heat-scan both.", {T1: [], T2: []}),
    ("Never take a photo at the cone or the ice bucket; thermal scans of both.", {T1: [], T2: []}),
])
def test_or_under_a_negation_is_both(text: str, want: dict[str, list[str]]) -> None:
    assert read(text) == want
