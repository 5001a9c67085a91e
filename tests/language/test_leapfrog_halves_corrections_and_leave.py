"""Advance wordings: lengths said with "and a half", "a metre" or a bare number beside metres said
elsewhere, the robot named with an article ("the robot B"), a later sentence correcting who
starts, who starts left to the listener ("you decide"), independence said as not making the
robots take turns, and the manner said with a modal or an adverb ("will keep alternating",
"mutually alternating")."""

from __future__ import annotations

import pytest

from tests.language.test_leapfrog_reading import _alternating, _reading


@pytest.mark.parametrize(("text", "first", "seg", "per_robot"), [
    ("Leapfrog 7 m, three and a half metres per hop, spot_b first.", "spot_b", 3.5, 2),
    ("Alternate over 2 metres, a meter per move, B then A.", "spot_b", 1, 2),
    ("Both robots cover 6 metres, 1.5 at a time, alternating, spot_a first.", "spot_a", 1.5, 4),
    ("Take turns in 4 m hops down the whole 8, spot_b first.", "spot_b", 4, 2),
])
def test_lengths_said_loosely(text: str, first: str, seg: float, per_robot: int) -> None:
    legs, chained = _reading(text)
    assert chained and legs == _alternating(first, seg, per_robot)


@pytest.mark.parametrize(("text", "first"), [
    ("Leapfrog 8 m in 4 m bounds, starting with the robot B.", "spot_b"),
    ("Leapfrog 8 m in 4 m bounds, mutually alternating. The unit B leads.", "spot_b"),
    ("Go 8 m alternately in 4 m stages, the left robot having the first turn.", "spot_a"),
    ("Leapfrog 8 m in 4 m hops, spot_a goes first. Correction: spot_b goes first.", "spot_b"),
    ("Leapfrog 8 m in 4 m hops, spot_a goes first. Scratch that, spot_b starts.", "spot_b"),
    ("The right robot moves 4 m, then the left robot moves 4 m, and they should keep alternating like that until both have gone 8 m.", "spot_b"),
])
def test_who_starts(text: str, first: str) -> None:
    legs, chained = _reading(text)
    assert chained and legs == _alternating(first, 4, 2)


def test_who_starts_left_to_the_listener() -> None:
    legs, chained = _reading("Alternate 4 m hops over 8 m. Who goes first, you choose.")
    assert chained and legs == _alternating(legs[0][0], 4, 2)


@pytest.mark.parametrize("text", [
    "Do not make them alternate. Walk both 8 m in 4 m goes.",
    "Send both straight to the end of the lane in one go each, no waiting on the other.",
])
def test_not_made_to_take_turns(text: str) -> None:
    _legs, chained = _reading(text)
    assert not chained
