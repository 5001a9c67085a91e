"""Leap-frog advances, read across the sentences of an instruction: a segment length ("in 3 m
segments", "3 m at a time", "each bound is 6 m", "one moves 2 m"), a distance ("12 m", "the 12 m
lane") or the lane the team's locations span, alternation ("alternating", "take turns", "one
holds overwatch while the other moves", "never move at the same time") and which robot goes
first ("spot_b going first", "Start with Spot A").

Each leg is a task of one robot at its segment's waypoint; alternation chains all legs
(a1 -> b1 -> a2 ...), otherwise each robot's legs form a chain of their own.
"""

from fleet.language.offline.leapfrog.reader import is_advance, read

__all__ = ["is_advance", "read"]
