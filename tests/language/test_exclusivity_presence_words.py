"""Co-presence said by a point with an article ("overlap at a point" is a place, not a time), by
occupying a place at once, by being near each other, and denied by "without ever": each read as the
one-robot rule when forbidden and as leave to share when allowed."""

from __future__ import annotations

import pytest

from fleet.language import PartialReading, build_mission
from tests.language.test_exclusivity_words import CROSS_TEAM, EXCLUSIVE, _resources


@pytest.mark.parametrize(("text", "exclusive"), [
    # a point with an article is where they overlap
    ("Make sure the two dogs never overlap at a point.", True),
    ("The robots should not overlap at a point.", True),
    ("It is fine if the dogs overlap at a point.", False),
    ("The two robots are allowed to overlap at a point.", False),
    # a place occupied at once
    ("The dogs never occupying a point at the same time.", True),
    ("The robots occupying a POI at the same time is fine.", False),
    # near each other
    ("The robots mustn't ever be near one another.", True),
    ("The robots must not be close to each other at a POI.", True),
    ("Robots close to each other is fine.", False),
    ("The robots may work near each other, no problem.", False),
    # sharing denied by "without ever"
    ("Each robot may visit a point, without ever sharing it.", True),
])
def test_co_presence_in_other_words(text: str, exclusive: bool) -> None:
    assert _resources(text) == (EXCLUSIVE if exclusive else {})


@pytest.mark.parametrize("text", [
    # co-presence said with no polarity at all is not a rule
    "The robots overlap at a point.",
])
def test_co_presence_without_polarity_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission("Inspect POI 1 and POI 2 thermally and visually. " + text, CROSS_TEAM)
