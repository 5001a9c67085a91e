"""What an instruction said about an advance, gathered across its sentences."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Advance:
    """What the instruction said about an advance so far."""

    segment: float | None = None
    total: float | None = None
    alternate: bool = False
    implied: bool = False  # a word of the manner ("bounds", "leapfrog") read by a reader of something else
    first: str | None = None
    first_said: bool = False  # said outright, not taken from who was named moving first
    movers_said: list[str] = field(default_factory=list)
    named: list[str] = field(default_factory=list)  # robots named with no move read, in the order said
    not_first: list[str] = field(default_factory=list)  # "spot_b should not be the one to start"
    second: list[str] = field(default_factory=list)  # "spot_a going second"
    count: int | None = None  # "in four bounds per robot": how many legs each robot makes
    legs: int | None = None  # "eight bounds in total": how many legs all robots make together
    to_end: bool = False  # "to the end of the lane", "the full lane": the whole lane
    independent: bool = False  # "no alternation", "without waiting for the other": said outright
    segment_fraction: float | None = None  # "each bound a quarter of the lane"
    fraction: float | None = None  # "half the lane", "by thirds" (with the count): the part of the lane
    staying: list[str] = field(default_factory=list)  # robots said not to move ("spot_a stays where it is")
    only: list[str] = field(default_factory=list)  # "Only spot_b: ...": the robots that advance
    last_stop: float | None = None  # "pausing at the 3, 6 and 9 m marks": the last stop said on the way
    unread: list[tuple[str, str]] = field(default_factory=list)
    #: the sentences that said it (the span to report when something is missing)
    sentences: list[str] = field(default_factory=list)


def said_total(spec: Advance, total: float, span: str) -> None:
    if spec.total is not None and spec.total != total:
        spec.unread.append((span, f"two distances were said ({spec.total:g} m and {total:g} m)"))
    spec.total = total
