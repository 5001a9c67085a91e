"""Keep-right passing: drives are straight lines unless one would pass another robot too closely.

The simulator's robots drive straight from place to place. Two robots that swap places (each
heading for where the other is) would then meet head-on on one line. The rule a fleet operator
gives such robots is "keep right": when a robot starts a drive that would come within
`CLEARANCE_M` of another robot, it shifts `LANE_OFFSET_M` to the right of its
direction of travel for the middle of the drive (ramping out over at most `RAMP_M` and back in
before the goal), if that keeps it farther from the other robot. Standing and offline robots are
obstacles too (a stopped robot is still there). The detour's extra length is
driven at the robot's speed, so it costs its real time.

A path is a tuple of points (from, via..., to); a robot's motion is (t0, t1, path), covered at a
constant speed between t0 and t1.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from itertools import pairwise

Point = tuple[float, float]
Path = tuple[Point, ...]
Motion = tuple[float, float, Path]

CLEARANCE_M = 1.0  # closer than this to another robot (driving, standing or offline), a drive keeps right
LANE_OFFSET_M = 1.0  # how far right of the straight line the later robot passes
RAMP_M = 3.0  # longest stretch over which it moves out to the lane (and back in)
_SAMPLES = 64  # time samples when checking two drives against each other
_GAIN_M = 0.05  # the lane must pass at least this much farther than the straight line


def length(path: Sequence[Point]) -> float:
    return sum(math.dist(a, b) for a, b in pairwise(path))


def point_at(path: Sequence[Point], f: float) -> Point:
    """The point a fraction f (0..1) of the path's length along it."""
    total = length(path)
    if total <= 0.0 or f <= 0.0:
        return path[0]
    left = min(1.0, f) * total
    for a, b in pairwise(path):
        seg = math.dist(a, b)
        if left <= seg and seg > 0.0:
            g = left / seg
            return (a[0] + g * (b[0] - a[0]), a[1] + g * (b[1] - a[1]))
        left -= seg
    return path[-1]


def position(motion: Motion, t: float) -> Point:
    t0, t1, path = motion
    if t1 <= t0:
        return path[-1]
    return point_at(path, (t - t0) / (t1 - t0))


def knots(motion: Motion, t_end: float) -> list[tuple[float, float, float]]:
    """(t, x, y) at the path's via points and its end, when it is covered from t0 to t_end."""
    t0, _, path = motion
    total = length(path)
    out, done = [], 0.0
    for a, b in pairwise(path):
        done += math.dist(a, b)
        f = done / total if total > 0 else 1.0
        out.append((t0 + f * (t_end - t0), b[0], b[1]))
    return out


def closest(a: Motion, b: Motion) -> float:
    """Smallest distance between two moving robots while both drives are in progress (inf if
    they do not overlap in time)."""
    lo, hi = max(a[0], b[0]), min(a[1], b[1])
    if hi < lo:
        return math.inf
    times = [lo + (hi - lo) * k / _SAMPLES for k in range(_SAMPLES + 1)]
    return min(math.dist(position(a, t), position(b, t)) for t in times)


def keep_right(start: Point, goal: Point, t0: float, duration: float, others: Iterable[Motion]) -> Path:
    """The path of a drive from `start` to `goal` starting at t0 that would take `duration`
    seconds straight: the straight line, or the keep-right lane when the straight line comes
    within CLEARANCE_M of another robot (its drive in progress, or where it stands) and the lane
    passes it at a larger distance."""
    straight: Path = (start, goal)
    others = list(others)
    d = math.dist(start, goal)
    if d <= 0.0 or not others:
        return straight

    def worst(path: Path) -> float:
        t1 = t0 + duration * (length(path) / d)
        return min(closest((t0, t1, path), o) for o in others)

    near = worst(straight)
    if near >= CLEARANCE_M:
        return straight
    ux, uy = (goal[0] - start[0]) / d, (goal[1] - start[1]) / d
    rx, ry = uy, -ux  # right of the direction of travel
    ramp = min(RAMP_M, d / 4)
    lane: Path = (start,
                  (start[0] + ramp * ux + LANE_OFFSET_M * rx, start[1] + ramp * uy + LANE_OFFSET_M * ry),
                  (goal[0] - ramp * ux + LANE_OFFSET_M * rx, goal[1] - ramp * uy + LANE_OFFSET_M * ry),
                  goal)
    return lane if worst(lane) > near + _GAIN_M else straight  # a robot at the goal itself is no reason
