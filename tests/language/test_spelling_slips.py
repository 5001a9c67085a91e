"""Reference words typed with two neighbouring letters swapped ("tehy", "btoh") are respelt from a
short table; a word the parser spells or an English word near a domain word is never one of them."""

from __future__ import annotations

import pytest

from fleet.language import build_mission
from fleet.language.offline.english import NEAR_DOMAIN_WORDS
from fleet.language.offline.spelling import SLIPS, _swaps, known_words, respell
from tests.language.test_exclusivity_words import CROSS_TEAM, EXCLUSIVE


def test_each_slip_is_its_word_with_two_letters_swapped() -> None:
    for typed, meant in SLIPS.items():
        assert meant in _swaps(typed), typed
        assert typed not in known_words() and typed not in NEAR_DOMAIN_WORDS, typed


@pytest.mark.parametrize(("text", "exclusive"), [
    ("Inspect both POIs thermally and visually. It's ok if tehy overlap at a POI.", False),
    ("Inspect both POIs thermally and visually, but thye may never share a point.", True),
    ("Inspect both POIs thermally and visually; teh robots must not overlap at a POI.", True),
    ("Inspect both POIs thermally and visually. Boht robots at a POI at once is fine.", False),
])
def test_slips_of_reference_words_are_read(text: str, exclusive: bool) -> None:
    p = build_mission(text, CROSS_TEAM)
    assert p.unparsed == ()
    assert dict(p.mission.resources) == (EXCLUSIVE if exclusive else {})
    assert any(w.startswith("read '") for w in p.warnings)


@pytest.mark.parametrize("text", ["the robots share theirs", "they are there with these and those"])
def test_words_spelt_right_are_left_alone(text: str) -> None:
    assert respell(text) == (text, [])
