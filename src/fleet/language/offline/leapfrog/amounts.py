"""How much an advance covers: its segment length, how many legs, how far and where it ends."""

from __future__ import annotations

import re

from fleet.language.offline.leapfrog.lexicon import (
    COUNT,
    FRACTIONS,
    IN_ALL,
    LEN,
    MOVES,
    NUM,
    ONE_GO,
    PARTS,
    PER_ROBOT,
    SEG,
    SEG_MOD,
    UNIT,
    num,
)
from fleet.language.offline.leapfrog.spec import Advance, said_total
from fleet.language.offline.state import ParseState
from fleet.language.offline.words import Words


def segment(spec: Advance, seg: float, span: str) -> None:
    if spec.segment is not None and spec.segment != seg:
        # two segment lengths: never let the later one win in silence
        spec.unread.append((span, f"two segment lengths were said ({spec.segment:g} m and {seg:g} m)"))
    spec.segment = seg


def legs(spec: Advance, n: int, qualifier: str | None, w: Words, said: str) -> None:
    """`n` legs, each robot's or all of theirs: by the qualifier said with the count, or else by the
    sentence ("each robot should make four bounds"; "between them" said elsewhere is where the
    robots alternate, not a total); neither or both is reported."""
    text = w.text.lower()
    per = bool(re.fullmatch(PER_ROBOT, qualifier or "")) or (qualifier is None and bool(
        re.search(r"\b(?:each|every|per)\s+(?:robot|spot|one|of them)\b|\bapiece\b|^(?:each|both)\s+(?:should|must|will|makes?|does|do|takes?)\b", text)))
    whole = bool(re.fullmatch(IN_ALL, qualifier or "")) or (qualifier is None and bool(
        re.search(r"\b(?:in total|total|overall|altogether|in all|all told|combined)\b", text)))
    # a single leg that is the whole way ("to the end of the lane. One step of 12 m."): one leg in all
    # would leave a robot behind, so it is each robot's
    whole_way = spec.to_end or (spec.total is not None and spec.segment is not None and abs(spec.total - spec.segment) < 1e-6)
    if n == 1 and not per and not whole and whole_way:
        spec.count = 1
    elif per == whole:
        spec.unread.append((said, "how many legs: per robot or in total?"))
    elif whole:
        spec.legs = n
    else:
        spec.count = n


def counts(spec: Advance, w: Words) -> bool:
    """How many legs: "in four bounds per robot", "four bounds each", "three equal bounds per robot",
    "split the lane into three segments" (each robot's lane in three), "eight hops in total",
    "each robot makes two 6 m bounds"; a count said neither per robot nor in all is reported."""
    found = False
    # the lane divided: "split the lane into three (equal) segments", "in three equal bounds"
    for a, b, m in w.find(r"(?:split(?:ting)?|divid(?:e|ing)|break(?:ing)?|cut(?:ting)?|chop(?:ping)?)\s+(?:up\s+)?(?:the\s+|each\s+|their\s+|its\s+)?(?:" + LEN
                          + r"\s+)?(?:(?:lanes?|corridors?|routes?|paths?|tracks?|course|distance|advance|run)\s+)?(?:up\s+)?into\s+" + COUNT + r"\s+" + SEG_MOD + SEG
                          + r"(?:\s+(" + PER_ROBOT + r"|" + IN_ALL + r"))?|in\s+" + NUM + r"\s+(?:equal|even|equal-length|equally sized)\s+" + SEG, free=True):
        if m.group(1):
            said_total(spec, num(m.group(1)), w.source(a, b))
        n = int(num(m.group(2) or m.group(4)))
        if m.group(3) and re.fullmatch(IN_ALL, m.group(3)):
            spec.legs = n
        else:
            spec.count = n
        w.use(a, b)
        found = True
    for a, b, m in w.find(r"(?:in\s+)?" + COUNT + r"\s+" + SEG_MOD + r"(?:" + LEN + r"\s+)?" + SEG_MOD + SEG + r"(?:\s+(?:of|at|of length|each of)\s+" + LEN + r"(?:\s+each)?)?"
                          r"(?:\s+(" + PER_ROBOT + r"|" + IN_ALL + r")(?!\s+(?:of\s+|being\s+|is\s+)?" + NUM + r"\s+" + UNIT + r"))?", free=True):
        n, said = int(num(m.group(1))), w.source(a, b)
        for length in (m.group(2), m.group(3)):
            if length:
                segment(spec, num(length), said)
        spec.alternate = spec.alternate or bool(re.search(r"\balternat|\bleap-?frog|\boverwatch", m.group(0)))
        legs(spec, n, m.group(4), w, said)
        w.use(a, b)
        found = True
    for a, b, m in w.find(r"(?:" + MOVES + r"|bounding|hopping|moving|advancing|leaping|jumping|stepping|going|move|advance|bound|hop|leap|jump|step|go|leap-?frog(?:s|ging)?)(?:\s+(?:forward|ahead|on))?\s+"
                          r"(once(?!\s+(?:the|it|they|its|both|each|all|that|this|spot\w*|robot\w*|unit\w*|a|an|we|you|he|she|[a-z])\b)|twice|thrice|" + COUNT + r"\s+times)(?:\s+(" + PER_ROBOT + r"|" + IN_ALL + r"))?", free=True):
        legs(spec, {"once": 1, "twice": 2, "thrice": 3}.get(m.group(1)) or int(num(m.group(2))), m.group(3), w, w.source(a, b))
        spec.alternate = spec.alternate or m.group(0).startswith("leap")  # "leapfrog three times each"
        w.use(a, b)
        found = True
    # a single leg said: "one 4 m run", "a single 12 m bound", "in one hop each" ("one 3 m bound at a time"
    # is the manner; with the cycle said repeated, "one 3 m segment ... and so on" is one leg of the cycle)
    cycle = re.search(r"\b(?:so on|so forth|etc|repeat\w*|again|keep going|carry on|over and over|(?:keep|keeps|kept|keeping) doing)\b", w.text.lower())
    for a, b, m in w.find(r"(?:in\s+)?(?:(?:just|only)\s+)?(?:one|a single|single)\s+" + SEG_MOD + r"(?:" + LEN + r"\s+" + SEG_MOD + SEG
                          # (without a length the noun is singular: "one advances 3 m" is a robot moving)
                          + r"|(?![a-z-]*s\b)" + SEG + r")"
                          + r"(?:\s+(?:of|at|of length)\s+" + LEN + r")?(?:\s+(" + PER_ROBOT + r"|" + IN_ALL + r"))?(?!\s+(?:at a time|ahead|behind|apart|after|of|more)\b)"
                          # "one advance and other hold": one robot against the other, not a leg
                          r"(?!\s*,?\s*(?:and|while|whilst|as|then)?\s*(?:the\s+)?other\b)", free=True):
        if cycle and not re.match(r"(?:in\s+)?(?:(?:just|only)\s+)?(?:a\s+)?single\b", m.group(0)):
            continue
        said = w.source(a, b)
        for length in (m.group(1), m.group(2)):
            if length:
                segment(spec, num(length), said)
        legs(spec, 1, m.group(3), w, said)
        w.use(a, b)
        found = True
    for a, b, _m in w.find(r"(?:in|with)\s+(?:one|a single|a)\s+(?:go|push|run|stretch|move|bound|hop|leg|dash|sprint)\s+(?:each|apiece|per robot|for each(?:\s+robot)?)", free=True):
        spec.count = 1
        w.use(a, b)
        found = True
    # "in one go", "in a single movement": each robot's whole way in one leg (how many legs all of
    # them make is not what one go says)
    for a, b, _m in w.find(ONE_GO, free=True):
        spec.count = 1
        w.use(a, b)
        found = True
    return found


def divided(spec: Advance, w: Words) -> bool:
    """How far, said before the legs it is made of: "advance 9 m each in 3 m moves", "a 6 m advance
    in 2 m segments", "each Spot advances 8 m in two 4 m legs" (the first length is not a leg's)."""
    found = False
    legs_of = r"(?=\s+(?:in|using|with|by|as)\s+(?:" + NUM + r"\s+" + UNIT + r"|" + COUNT + r"\s+" + SEG_MOD + r"(?:" + LEN + r"\s+)?" + SEG_MOD + SEG + r")\b)"
    for a, b, m in w.find(r"(?:(?:the|a|an|their|its)\s+)?(?:(?:full|whole|entire)\s+)?" + LEN + r"(?:\s+(?:each|apiece|per robot|for each(?:\s+robot)?))?(?:\s+(?:leap-?frog\s+|bounding\s+|alternating\s+)?(?:advance|run|traverse|trip|push|movement))?"
                          r"(?:\s+(?:forward|ahead|down|along|up)(?:\s+(?:the|their|its)\s+(?:lanes?|corridors?|routes?|paths?|tracks?))?)?" + legs_of, free=True):
        said_total(spec, num(m.group(1)), w.source(a, b))
        w.use(a, b)
        found = True
    return found


def stops(spec: Advance, w: Words) -> bool:
    """The legs said by where the robots stop on the way: "pausing at the 3, 6 and 9 m marks",
    "halting at 4 m and 8 m": evenly spaced from the start, each stop a leg's end."""
    found = False
    one = NUM + r"(?:\s+" + UNIT + r")?"
    for a, b, _m in w.find(r"(?:(?:stopp(?:ing)?|stops?|paus(?:e|es|ing)|halt(?:s|ing)?|hold(?:s|ing)?|wait(?:s|ing)?|(?:taking|take|takes) a (?:break|breather|rest))\s+)"
                          r"(?:at|on)\s+(?:the\s+)?" + one + r"(?:\s*,\s*" + one + r")*(?:\s*,?\s+(?:and|&)\s+|\s*,\s*)" + LEN
                          + r"(?:\s+(?:marks?|lines?|markers?|points?|waypoints?|posts?|flags?))?", free=True):
        said = [num(x) for x in re.findall(NUM, w.joined(a, b))]
        seg = said[0]
        if seg <= 0 or any(abs(x - seg * (k + 1)) > 1e-6 for k, x in enumerate(said)):
            spec.unread.append((w.source(a, b), "the stops are not evenly spaced from the start"))
        else:
            segment(spec, seg, w.source(a, b))
            spec.last_stop = said[-1]
        w.use(a, b)
        found = True
    return found


def segment_fraction(spec: Advance, fraction: float, span: str) -> None:
    if spec.segment_fraction is not None and spec.segment_fraction != fraction:
        spec.unread.append((span, "two segment lengths were said"))
    spec.segment_fraction = fraction


def segment_of_lane(spec: Advance, w: Words) -> bool:
    """A segment said as a part of the lane: "each bound being a quarter of the lane", "bounds of a
    third of the lane", "a quarter of the lane per hop"."""
    found = False
    part = r"(" + "|".join(sorted(FRACTIONS, key=len, reverse=True)) + r")"
    lane = r"(?:of\s+)?(?:the\s+|its\s+|their\s+|each\s+)?(?:(?:full|whole|entire)\s+)?(?:lanes?|corridors?|routes?|paths?|tracks?|course)(?:\s+length)?"
    # "in half-lane bounds", "third-of-the-lane hops"
    for a, b, m in w.find(r"(?:in\s+|with\s+|using\s+)?((?:half|third|quarter)(?:-lane|-of-the-lane|\s+lane))\s+" + SEG_MOD + SEG, free=True):
        segment_fraction(spec, {"half": 0.5, "third": 1 / 3, "quarter": 0.25}[re.split(r"[-\s]", m.group(1))[0]], w.source(a, b))
        w.use(a, b)
        found = True
    # (a bare noun needs its link: "advance half the lane" is how far, not a segment)
    link = r"(?:being|is|are|of|=|:|will be|should be|must be|equal to|equals|covering|covers|spanning|spans|worth)"
    for a, b, m in w.find(r"(?:(?:(?:each|every|per|a|one|the)\s+)" + SEG + r"\s+(?:" + link + r"\s+)?|" + SEG + r"\s+" + link + r"\s+)"
                          + part + r"\s+" + lane + r"(?:\s+(?:each|apiece|long))?|" + part + r"\s+" + lane + r"\s+(?:per|each|a|every|at a)\s+(?:" + SEG + r"|time|turn|go|move)", free=True):
        segment_fraction(spec, FRACTIONS[m.group(1) or m.group(2)], w.source(a, b))
        w.use(a, b)
        found = True
    return found


def landmarks(st: ParseState, spec: Advance, w: Words) -> bool:
    """Where the advance ends, said as a place: "the 6 m mark", "the 8 m line", "the a_4/b_4 line",
    "half the lane", and the lane in parts: "by thirds"."""
    found = False
    for a, b, m in w.find(r"(?:(?:up\s+)?to|until|till|as far as|reach(?:es|ing)?|(?:finish(?:ing)?|end(?:ing)?|stop(?:ping)?|halt(?:ing)?)\s+at|at)?\s*(?:(?:they|you|we|both|both robots|both spots|the robots|the spots|the two|each|each robot)\s+"
                          r"(?:(?:have|has)\s+)?(?:reach(?:es|ed)?|get to|gets to|got to|arrive at|arrives at|arrived at|are at|is at|hit|hits)\s+)?(?:the\s+)?" + LEN
                          + r"\s+(?:mark|line|marker|point|waypoint|post|flag|stake)", free=True):
        said_total(spec, num(m.group(1)), w.source(a, b))
        w.use(a, b)
        found = True
    ids = "|".join(re.escape(loc) for loc in sorted(st.team.location_ids, key=len, reverse=True))
    if ids:
        for a, b, m in w.find(r"(?:(?:up\s+)?to|until|till|reach(?:es|ing)?)?\s*(?:the\s+)?((?:" + ids + r")(?:\s*(?:/|and|&|-)\s*(?:" + ids + r"))*)"
                              r"(?:\s+(?:line|mark|markers?|points?|waypoints?|level))?", free=True):
            starts = [st.team.locations[r.start] for r in st.team.robots if r.start is not None and r.start in st.team.locations]
            said = re.findall(ids, m.group(1))
            reach = {round(min(((st.team.locations[x][0] - x0) ** 2 + (st.team.locations[x][1] - y0) ** 2) ** 0.5 for x0, y0 in starts), 6)
                     for x in said if starts}
            if len(reach) == 1 and min(reach) > 0:
                said_total(spec, next(iter(reach)), w.source(a, b))
            else:
                spec.unread.append((w.source(a, b), "how far is that from where the robots start?"))
            w.use(a, b)
            found = True
    # "all the way to x = 12": a coordinate along the lane, from where the robots start
    for a, b, m in w.find(r"(?:(?:all|the whole) the way\s+|all the way\s+)?(?:(?:up\s+)?to|until|till|as far as|reach(?:es|ing)?)\s+(?:the\s+)?(?:position\s+|coordinate\s+)?x\s+" + NUM
                          + r"(?:\s+" + UNIT + r")?", free=True):
        x0s = {st.team.locations[r.start][0] for r in st.team.robots if r.start is not None and r.start in st.team.locations}
        along = any(xy[0] not in x0s for xy in st.team.locations.values())
        if len(x0s) == 1 and along and num(m.group(1)) > min(x0s):
            said_total(spec, num(m.group(1)) - min(x0s), w.source(a, b))
        else:
            spec.unread.append((w.source(a, b), "how far is that from where the robots start?"))
        w.use(a, b)
        found = True
    for a, b, m in w.find(r"(?:in|by)\s+(" + "|".join(PARTS) + r")", free=True):
        spec.count = PARTS[m.group(1)]
        spec.fraction = spec.fraction if spec.fraction is not None else 1.0
        w.use(a, b)
        found = True
    for a, b, m in w.find(r"(?:for\s+|down\s+|along\s+|over\s+)?(?:the\s+first\s+)?(" + "|".join(sorted(FRACTIONS, key=len, reverse=True)) + r")\s+(?:of\s+)?(?:the\s+)?(?:way\s+(?:down\s+)?(?:the\s+)?)?"
                          # "half the lane's length", "a third of the length of the corridor"
                          r"(?:(?:length|extent)\s+of\s+(?:the\s+|their\s+|its\s+)?)?(?:lanes?|corridors?|routes?|paths?|tracks?|distance)(?:\s*'s\s+(?:length|extent)|\s+length)?", free=True):
        if spec.fraction not in (None, 1.0):
            spec.unread.append((w.source(a, b), "two parts of the lane were said"))
        spec.fraction = FRACTIONS[m.group(1)]
        w.use(a, b)
        found = True
    # "until the middle of the lane", "halfway down the lane", "to the midpoint": half of it
    for a, b, _m in w.find(r"(?:(?:up\s+)?to|until|till|as far as|reach(?:es|ing)?)?\s*(?:the\s+)?(?:middle|midpoint|mid-point|halfway point|half-way point|centre|center|half-way mark|halfway mark)"
                           r"(?:\s+of\s+(?:the\s+|their\s+|its\s+)?(?:lanes?|corridors?|routes?|paths?|tracks?|course))?|"
                           r"(?:half-?way|half way)(?:\s+(?:down|along|up|through|across|into))?(?:\s+(?:the\s+|their\s+|its\s+)?(?:lanes?|corridors?|routes?|paths?|tracks?|course))?", free=True):
        if spec.fraction not in (None, 1.0, 0.5):
            spec.unread.append((w.source(a, b), "two parts of the lane were said"))
        spec.fraction = 0.5
        w.use(a, b)
        found = True
    return found
