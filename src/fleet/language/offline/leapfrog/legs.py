"""The legs of an advance as operations: one task per robot and segment, chained by alternation."""

from __future__ import annotations

from fleet.language.offline.leapfrog.robots import first_of
from fleet.language.offline.leapfrog.spec import Advance
from fleet.language.offline.state import Op, ParseState
from fleet.model import Robot


def emit(st: ParseState, spec: Advance) -> None:
    """The legs of the advance as operations (and the unread spans of its sentences)."""
    for span, why in spec.unread:
        st.unparsed.append(span)
        st.warnings.append(f"{why}: {span!r}")
    movers = [r for r in st.team.robots if "navigate" in _skills(r.capabilities)]
    span = spec.sentences[0] if spec.sentences else "the advance"
    # a robot said to go first, or after the other ("spot_b only moves once spot_a has stopped"),
    # orders the robots' legs: they take turns
    ordered = spec.first_said or bool(spec.not_first) or bool(spec.second)
    spec.alternate = spec.alternate or ((spec.implied or ordered) and not spec.independent)
    if spec.independent and ordered:
        st.unparsed.append(span)
        st.warnings.append(f"a robot is said to go first, but not to take turns: {span!r}")
        return
    if spec.independent and spec.alternate:
        st.unparsed.append(span)
        st.warnings.append(f"alternation was both asked for and ruled out: {span!r}")
        return
    if spec.only or spec.staying:
        # "Only spot_b: ...", "spot_a stays where it is": the others advance
        movers = [r for r in movers if (not spec.only or r.id in spec.only) and r.id not in spec.staying]
        if not movers or set(spec.only) & set(spec.staying):
            st.unparsed.append(span)
            st.warnings.append(f"which robots advance? {span!r}")
            return
        if spec.first is not None and spec.first not in {r.id for r in movers}:
            st.unparsed.append(span)
            st.warnings.append(f"{spec.first} is said to go first but not to advance: {span!r}")
            return
        spec.alternate = spec.alternate and len(movers) > 1
    starter, doubt = first_of(spec, [r.id for r in movers])
    if doubt is not None:
        st.unparsed.append(span)
        st.warnings.append(f"{doubt}: {span!r}")
        return
    if spec.segment_fraction is not None:
        # "each bound a quarter of the lane": that part of the whole lane, whatever part is advanced
        lane = lane_length(st, movers, 1e-3)
        if lane is None:
            st.unparsed.append(span)
            st.warnings.append(f"a segment was said as a part of the lane, but the team's locations span no lane: {span!r}")
            return
        seg = round(lane * spec.segment_fraction, 6)
        if spec.segment is not None and abs(spec.segment - seg) > 1e-6:
            st.unparsed.append(span)
            st.warnings.append(f"two segment lengths were said ({spec.segment:g} m and {seg:g} m): {span!r}")
            return
        spec.segment = seg
    if spec.fraction is not None:
        # "half the lane", "the full lane by thirds": the part of the lane, or the lane in that many legs
        lane = spec.total if spec.total is not None else lane_length(st, movers, 1e-3)
        if lane is None:
            st.unparsed.append(span)
            st.warnings.append(f"a part of the lane was said, but the team's locations span no lane: {span!r}")
            return
        spec.total = round(lane * spec.fraction, 6)
    if spec.legs is not None:
        if spec.legs % max(1, len(movers)):
            st.unparsed.append(span)
            st.warnings.append(f"{spec.legs} legs do not split evenly between {len(movers)} robots: {span!r}")
            return
        spec.count = spec.legs // max(1, len(movers))
    if spec.segment is not None and spec.count:
        legs = spec.segment * spec.count
        if spec.total is not None and abs(spec.total - legs) > 1e-6:
            st.unparsed.append(span)
            st.warnings.append(f"{spec.count} legs of {spec.segment:g} m are not {spec.total:g} m: {span!r}")
            return
        spec.total = legs
    if spec.segment is None and spec.count:
        # "in four bounds per robot": the distance (or the lane) in that many legs
        whole = spec.total if spec.total is not None else lane_length(st, movers, 1e-3)
        if whole is not None:
            spec.segment = round(whole / spec.count, 3)
    if spec.segment is None:
        st.unparsed.append(span)
        st.warnings.append(f"how long is each segment? say 'in 3 m segments': {span!r}")
        return
    if spec.last_stop is not None and spec.total is None and not spec.to_end:
        # "pausing at the 3, 6 and 9 m marks" says where they stop on the way, not where they end
        st.unparsed.append(span)
        st.warnings.append(f"how far: the last stop ({spec.last_stop:g} m) or the end of the lane? {span!r}")
        return
    total = spec.total
    if total is None:
        total = lane_length(st, movers, spec.segment)
        if total is None:
            st.unparsed.append(span)
            st.warnings.append(f"how far to advance? say 'advance 12 m' (the team's locations span no lane): {span!r}")
            return
    lane = lane_length(st, movers, 1e-3) if spec.to_end and spec.fraction is None else None
    if lane is not None and abs(lane - total) > 1e-2:
        st.unparsed.append(span)
        st.warnings.append(f"the whole lane ({lane:g} m) and {total:g} m were both said: {span!r}")
        return
    if spec.last_stop is not None and spec.last_stop > total + 1e-6:
        st.unparsed.append(span)
        st.warnings.append(f"a stop at {spec.last_stop:g} m is past the end of the advance ({total:g} m): {span!r}")
        return
    seg = spec.segment
    if seg <= 0 or total <= 0:
        st.unparsed.append(span)
        st.warnings.append("the distance and the segment must be positive")
        return
    st.new_group()
    if not movers:
        st.warnings.append("no robot can navigate; the advance has no eligible robot")
        movers = list(st.team.robots)
    if starter is not None:
        movers = sorted(movers, key=lambda r: r.id != starter)
    n = max(1, round(total / seg))
    if abs(n * seg - total) > 1e-6:
        st.warnings.append(f"{total:g} m is not a whole number of {seg:g} m segments; using {n}")
    coords = dict(st.team.locations)
    prev: int | None = None
    for k in range(1, n + 1):
        for r in movers:
            x0, y0 = coords.get(r.start or "", (0.0, 0.0))
            loc = f"{r.id}_seg_{k}"
            st.extra_locations[loc] = (x0 + k * seg, y0)
            op = Op("advance", target=loc, group=st.group, desc=f"{r.id} advances {seg:g} m to segment {k} and holds",
                    extra={"robot": r.id, "metres": seg})
            st.ops.append(op)
            idx = len(st.ops) - 1
            if spec.alternate and prev is not None:
                op.after.append(prev)
            elif not spec.alternate:
                # without alternation each robot still advances its own segments in order
                mine = [i for i, o in enumerate(st.ops[:-1]) if o.kind == "advance" and o.extra.get("robot") == r.id]
                if mine:
                    op.after.append(mine[-1])
            prev = idx


def lane_length(st: ParseState, movers: list[Robot], seg: float) -> float | None:
    """The lane the team's locations span: for each robot the farthest location from its start
    (other robots' starts do not count), the shortest of those, in whole segments."""
    starts = {r.start for r in st.team.robots}
    where = {r.start: st.team.locations[r.start] for r in st.team.robots if r.start is not None and r.start in st.team.locations}

    def dist(a: tuple[float, float], b: tuple[float, float]) -> float:
        return float(((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5)

    reach = []
    for r in movers:
        if r.start is None or r.start not in st.team.locations:
            return None
        x0, y0 = st.team.locations[r.start]
        ends = {k: xy for k, xy in st.team.locations.items() if k not in starts}
        # a robot's own lane: the locations nearer its start than any other robot's ("a_4" is spot_a's, not "b_4")
        own = {k: xy for k, xy in ends.items() if all(dist(xy, (x0, y0)) < dist(xy, o) for s0, o in where.items() if s0 != r.start)}
        far = [dist(xy, (x0, y0)) for xy in (own or ends).values()]
        if not far:
            return None
        reach.append(max(far))
    if not reach or min(reach) < seg:
        return None
    return seg * int(min(reach) / seg + 1e-6)



def _skills(capabilities: frozenset[str]) -> frozenset[str]:
    from fleet.language.skills import robot_skills

    return robot_skills(capabilities)
