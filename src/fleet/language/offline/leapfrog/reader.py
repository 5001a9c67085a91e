"""The sentences of an advance instruction, read into an `Advance`."""

from __future__ import annotations

import copy
import re

from fleet.language.offline.asides import is_hesitation
from fleet.language.offline.leapfrog.amounts import counts, divided, landmarks, segment, segment_of_lane, stops
from fleet.language.offline.leapfrog.legs import emit
from fleet.language.offline.leapfrog.lexicon import (
    ALTERNATE,
    FILLER,
    LANE,
    LEN,
    MOVES,
    NUM_WORDS,
    ONE_GO,
    SEG,
    STOPS,
    VERB,
    normal,
    num,
    segment_patterns,
)
from fleet.language.offline.leapfrog.manner import SETTING, TOGETHER, independence, labelled
from fleet.language.offline.leapfrog.reasons import reasons
from fleet.language.offline.leapfrog.robots import (
    apposed,
    id_letters,
    read_first,
    robot_patterns,
    typo_vocabulary,
    who_moves,
)
from fleet.language.offline.leapfrog.spec import Advance, said_total
from fleet.language.offline.remarks import use_remarks
from fleet.language.offline.state import ParseState
from fleet.language.offline.typos import correct_word
from fleet.language.offline.words import CONSTRAINT_WORDS, Words


def is_advance(instruction: str) -> bool:
    """Does the instruction ask for an advance (a segment length, or an advance verb with a lane)?"""
    w = Words.of(normal(instruction))
    segment = any(w.find(p) for p in segment_patterns())
    verb, lane, alternate = bool(w.find(VERB)), bool(w.find(LANE) or w.find(LEN)), bool(w.find(ALTERNATE))
    named = bool(w.find(r"leap-?frog\w*|bound\w*|advanc\w*|overwatch|alternat\w*"))
    if (w.find(r"alternat\w*|leap-?frog\w*|overwatch") or w.find(SETTING) or w.find(TOGETHER)) and w.find(LEN):
        return True  # "Alternate: spot_a 3 m, spot_b 3 m, and so on"
    if w.find(r"(?:and\s+)?then\s+the other") and w.find(LEN) and verb:
        return True  # "move one robot 3 m, then the other 3 m, and repeat"
    if w.find(r"(?:advances?|moves?|go(?:es)?|bounds?|hops?|steps?)(?:\s+(?:forward|ahead|on|up))?\s+" + LEN) and ((verb and (lane or alternate)) or len(w.find(LEN)) > 1):
        return True  # "spot_b moves 4 m, then spot_a moves 4 m; repeat until the end of the lane"
    if verb and lane and w.find(ONE_GO):
        return True  # "spot_b goes to the end of the lane in one go, then spot_a does the same"
    return segment or (verb and (lane or alternate) and named) or (verb and lane and alternate)



#: sizes a segment may be said with besides its length
_SIZE = frozenset({"big", "large", "long", "small", "short", "little", "tiny", "huge", "giant", "medium", "moderate"})
#: how far said of each robot: "9 m per robot", "a total of 9 m for each spot"
_PER_ROBOT = r"\s+(?:per|for each|for every|by each)\s+(?:robot|spot|unit)"


def read_sentence(st: ParseState, spec: Advance, text: str, robots: list[tuple[str, str]]) -> bool:
    """Read one sentence of an advance instruction into `spec`; False when it says nothing about
    the advance (it is then read as usual)."""
    w = Words.of(apposed(normal(text), st, robots))
    use_remarks(w)
    moved_before = bool(spec.movers_said)
    cue = labelled(spec, w)
    cue = independence(spec, w) or cue
    cue = who_moves(st, spec, w, robots) or cue
    cue = segment_of_lane(spec, w) or cue
    cue = stops(spec, w) or cue
    cue = divided(spec, w) or cue
    cue = landmarks(st, spec, w) or cue
    cue = counts(spec, w) or cue
    # "a leapfrog advance of twelve meters": how far, not a segment
    for a, b, m in w.find(r"(?:(?:an?|the|one|total|whole|full|single)\s+|^)(?:leap-?frog\s+|bounding\s+|overwatch\s+|alternating\s+|one at a time\s+|turn-by-turn\s+|staggered\s+)?(?:advance|movement|run|traverse|trip|journey|push|maneuver|manoeuvre)\s+"
                          r"(?:of|over|covering)\s+" + LEN, free=True):
        said_total(spec, num(m.group(1)), w.source(a, b))
        spec.alternate = spec.alternate or bool(re.search(r"\b(?:leap-?frog|bounding|overwatch|alternating|one at a time|turn-by-turn|staggered)\b", w.joined(a, b)))
        w.use(a, b)
        cue = True
    # a length with a segment noun and its manner ("2 m leapfrog segments", "3 m alternating hops"),
    # before the manner is read as alternation on its own
    for a, b, m in w.find(r"(?:in\s+|using\s+|with\s+|by\s+)?" + LEN + r"\s+(?:((?:(?:equal|even|successive|consecutive|separate|individual|leap-?frog|overwatch|bounding|alternating|alternate)\s+)+)" + SEG
                          + r"|(leapfrogs))", free=True):
        segment(spec, num(m.group(1)), w.source(a, b))
        spec.alternate = spec.alternate or bool(re.search(r"leap|overwatch|bounding|alternat", m.group(2) or m.group(3)))
        w.use(a, b)
        cue = True
    # "leapfrog 2 m, up to 8 m": the leg, with how far said next to it (a bare "leapfrog 8 m" is how far)
    for a, b, m in w.find(r"leap-?frog(?:ging)?\s+" + LEN + r"(?=\s*,?\s*(?:up to|until|till|to|over|for)\s+" + LEN + r")", free=True):
        segment(spec, num(m.group(1)), w.source(a, b))
        spec.alternate = True
        w.use(a, b)
        cue = True
    # "alternately advance each robot 3 m", "in turn move them 2 m": the manner before the verb, the length each turn's
    for a, b, m in w.find(r"(?:alternately|in turns?|by turns)\s+(?:advance|move|bound|hop|step|walk|drive|send)\s+(?:each(?:\s+robot|\s+spot|\s+one)?\s+|them\s+|the robots\s+|the spots\s+|both(?:\s+robots|\s+spots)?\s+)?"
                          r"(?:forward\s+|ahead\s+|on\s+)?(?:by\s+)?" + LEN, free=True):
        segment(spec, num(m.group(1)), w.source(a, b))
        spec.alternate = True
        w.use(a, b)
        cue = True
    for a, b, m in w.find(STOPS, free=True):
        segment(spec, num(m.group(1) or m.group(2)), w.source(a, b))
        w.use(a, b)
        cue = True
    for a, b, m in w.find(ALTERNATE, free=True):
        w.use(a, b)
        spec.alternate = True
        cue = True
        if re.match(r"(?:then\s+)?(?:answer|respond|repl|match|mirror|echo|counter)", m.group(0).strip()):
            # "spot_a then answers each bound with one of its own": the robot that answers goes second
            for pat, rid in robots:
                subject = [x for x in w.find(r"(?:and\s+|then\s+)?(?:" + pat + r")(?:\s+then)?", max(0, a - 6), a, free=True) if x[1] == a]
                if subject:
                    w.use(subject[-1][0], a)
                    if rid not in spec.second:
                        spec.second.append(rid)
        said = next((g for g in m.groups() if g), None)  # "one advances 3 m while the other holds"
        if said is not None:
            segment(spec, num(said), w.source(a, b))
    # "move one robot 3 m, then the other 3 m": the legs of the two in turn, each said
    for a, b, m in w.find(r"(?:move|advance|send|bound|hop|walk|drive|step)\s+one(?:\s+(?:robot|spot|of them))?(?:\s+(?:forward|ahead|up|on))?\s+" + LEN
                          + r"\s*,?\s+(?:and\s+)?then\s+the other(?:\s+(?:one|robot|spot))?(?:\s+(?:forward|ahead|up|on))?(?:\s+" + LEN + r")?", free=True):
        for length in (m.group(1), m.group(2)):
            if length:
                segment(spec, num(length), w.source(a, b))
        spec.alternate = True
        w.use(a, b)
        cue = True
    # "Move 3 m, then the right robot 3 m": the leg of the robot said to start, the other's after "then"
    # (not "Move 6 m, then stop": the other robot is named after "then")
    others = "|".join([pat for pat, _rid in robots] + [r"the other"] + [letter + r"(?=\s+(?:" + LEN + "|" + MOVES + r"))" for letter in id_letters(st)])
    for a, b, m in w.find(r"(?<![\w'-])(?:move|advance|go|bound|hop|step)(?:\s+(?:forward|ahead|up|on))?\s+" + LEN
                          + r"(?=\s*,?\s*(?:and\s+)?then\s+(?:" + others + r")\b)", free=True):
        if a == 0 or w.tokens[a - 1] in (",", ";", ":"):
            segment(spec, num(m.group(1)), w.source(a, b))
            w.use(a, b)
            cue = True
    # a total said with a noun a segment could also be named by: "for a total advance of 8 m",
    # "until the team has advanced 12 m"
    for a, b, m in w.find(r"(?:for\s+|over\s+|with\s+)?(?:a\s+|the\s+)?total\s+(?:advance|distance|length|travel|progress|run)?\s*(?:of\s+)?" + LEN + r"(?:" + _PER_ROBOT + r")?"
                          + r"|(?:until|till)\s+(?:the\s+team|the\s+pair|(?:both|all|the two|the)\s+(?:robots|spots|units|of them)|both|the two|they|you|we|"
                          r"(?:each|both|all) of (?:you|them|us)|each(?:\s+(?:robot|spot|one|of them))?|you've|they've|we've|you're|they're|we're)"
                          r"(?:\s+(?:both|each|all))?\s+(?:(?:(?:has|have|had)\s+)?(?:advanced|covered|gone|moved|travell?ed|made|done)|"
                          r"(?:are|is|get|gets|reach|reaches)(?:\s+(?:both|each|all))?(?:\s+at)?|at|to)?\s*" + LEN + r"(?:\s+(?:down|along|up)\s+(?:the|their|its)\s+(?:lanes?|corridors?|routes?|paths?|tracks?)|\s+(?:along|down|in|forward|out)|"
                          r"\s+(?:from|past|beyond)\s+(?:its|their|the)\s+(?:start(?:ing)?(?:\s+(?:point|line|position|spot))?|origin))?"
                          # how far each robot goes: "9 m per robot", "total advance 9 m for each spot"
                          r"|" + LEN + _PER_ROBOT, free=True):
        said_total(spec, num(next(g for g in m.groups() if g)), w.source(a, b))
        w.use(a, b)
        cue = True
    # "over the first 9 m of the lane": how far, from where the robots start
    for a, b, m in w.find(r"(?:over|for|along|down|across|through)\s+the\s+first\s+" + LEN + r"(?:\s+of\s+(?:the\s+|their\s+|its\s+)?(?:lanes?|corridors?|routes?|paths?|tracks?))?", free=True):
        said_total(spec, num(m.group(1)), w.source(a, b))
        w.use(a, b)
        cue = True
    # how far as a bare length: "until 12 m", "up to 8 m", "stop at 8 m", "Distance: 12 m"
    for a, b, m in w.find(r"(?:until|till|up\s+to|as\s+far\s+as|and\s+stop\s+at|stopping\s+at|stop\s+at|(?:total\s+)?(?:distance|range|how far(?:\s+(?:should|do|does|will|must|can|are)\s+(?:they|the robots|the two|both|we|each(?:\s+robot)?)(?:\s+(?:go|advance|move|travel|get))?)?)\s*(?::|=|-)|"
                          # "length: 12 m", "lane length - 12 m" (not a segment's length)
                          r"(?<!segment )(?<!step )(?<!leg )(?<!bound )(?<!hop )(?<!stride )(?<!increment )(?<!jump )(?<!leap )(?<!move )(?<!stage )(?<!section )(?<!interval )(?:(?:total|lane|overall|advance)\s+)?length\s*(?::|-))\s*(?:the\s+)?" + LEN
                          + r"(?!\s+(?:mark|line|marker|point|waypoint|post|flag|stake)\b)", free=True):
        said_total(spec, num(m.group(1)), w.source(a, b))
        w.use(a, b)
        cue = True
    for pattern in segment_patterns():
        for a, b, m in w.find(pattern, free=True):
            segment(spec, num(next(g for g in m.groups() if g)), w.source(a, b))
            w.use(a, b)
            cue = True
    cue = read_first(st, spec, w, robots) or cue
    waited: list[tuple[int, int, str]] = []
    # "then wait for Spot B to bound 3 m": the robot waited for moves next (after
    # "spot_a must wait for spot_b to move first", which says who starts)
    for pat, rid in robots:
        for a, b, m in w.find(r"(?:and\s+)?(?:then\s+)?wait(?:s|ing)?\s+(?:for|on|until)\s+(?:" + pat + r")\s+(?:to\s+)?(?:bound|move|advance|go|hop|step|leap|has moved|has gone|moves|goes)"
                              r"(?:\s+(?:forward|ahead|up|on))?(?:\s+" + LEN + r")?", free=True):
            if m.group(1):
                segment(spec, num(m.group(1)), w.source(a, b))
            spec.alternate = True
            waited.append((a, b, rid))
            w.use(a, b)
            cue = True
    letters = id_letters(st)
    if len(letters) == 2:
        x, y = sorted(letters)
        # "the robots A and B", or the capitals alone ("Right, A and B, take turns")
        for a, b, m in w.find(r"(?:(?:the\s+)?(?:robots|spots|units)\s+)?(?:" + x + r"\s+(?:and|&)\s+" + y + "|" + y + r"\s+(?:and|&)\s+" + x + r")", free=True):
            if m.group(0)[:1] in (x, y) and not (w.source(a, a + 1).isupper() and w.source(b - 1, b).isupper()):
                continue
            w.use(a, b)
    # "spot_b holds while spot_a makes the first move", "spot_a covers, spot_b moves 4 m": the robot
    # said holding is the one that does not move first
    for pat, rid in robots:
        for a, b, m in w.find(r"(?:" + pat + r")\s+(?:holds?|waits?|stays?|covers?|stands?(?:\s+still)?|remains?(?:\s+still)?|keeps? watch|watches|overwatches|"
                              r"(?:provides?|gives?|keeps?|maintains?|holds?)\s+(?:overwatch|cover))(?:\s+(?:position|overwatch|still|put))?(\s+(?:while|as|whilst))?", free=True):
            if not m.group(1) and b < len(w.tokens) and w.tokens[b] not in (",", ";", "and", "then"):
                continue  # "spot_a covers 3 m" is a move
            w.use(a, b)
            spec.alternate = True
            if rid not in spec.second:
                spec.second.append(rid)
            cue = True
    # robots named moving one after the other, in the order said: "spot_a advances 3 m and holds, then spot_b ..."
    movers = []
    for pat, rid in robots:
        # ... or addressed: "spot_a, move up 4 m. Then spot_b, 4 m." (a bare "Spot A, 3 m" first says no move)
        for a, b, m in w.find(r"(?:then|and|now)\s+(?:" + pat + r")\s*,\s*" + LEN + r"(?=\s*(?:,|;|$|then\b))|(?:then|and)?\s*(?:" + pat + r")(?:(?:\s+(?:should|must|will|can|is to|has to|needs to|shall))?\s+(?:" + MOVES + r")(?:\s+(?:forward|ahead|on|up))?(?:\s+" + LEN
                              + r")?|\s*,\s*(?:move|go|advance|hop|bound|step)(?:\s+(?:forward|ahead|on|up))?\s+" + LEN
                              + r"|\s+(?:takes?|makes?|does|do)(?:\s+(?:a|an|one|its|the))?(?:\s+" + LEN + r")?(?:\s+" + SEG + r")?|\s+" + LEN + r"(?=\s*(?:,|;|$|then\b)))?(?:\s+and holds)?", free=True):
            movers.append((a, b, m, rid))
    # ... and by the capital letter its id ends in: "A moves 3 m, then B moves 3 m, then A again"
    for letter, rid in letters.items():
        for a, b, m in w.find(r"(?:then|and)?\s*" + letter + r"(?:\s+(?:advances?|moves?|goes|bounds?|hops?|steps?|does likewise|does the same|(?:pops|moseys|trundles)\s+(?:down|along|over|up))(?:\s+" + LEN
                              + r")?(?:\s+and holds)?|\s+again|\s+" + LEN + r"(?=\s*(?:,|;|$|then\b)))?", free=True):
            k = next((i for i in range(a, b) if w.tokens[i] == letter), None)
            if k is None:
                continue  # the letter inside a word ("thenb"): no robot
            # a bare capital is a robot only in a list of moves ("B then A", "B, A, B, A"), not an article
            listing = b > k + 1 or re.match(r"(?:then|and)\b", m.group(0).strip()) or (b < len(w.tokens) and w.tokens[b] in (",", "then")) \
                or (k > 0 and w.tokens[k - 1] in (",", ":", "then"))
            if w.text[w.spans[k][0]:w.spans[k][1]].isupper() and listing:
                movers.append((a, b, m, rid))
    movers.sort(key=lambda x: x[0])
    bare: list[tuple[int, int, str]] = []  # robots named with nothing read of what they do
    # one robot said once, however many of its patterns found it
    movers = [x for k, x in enumerate(movers) if all((y[0], y[1]) != (x[0], x[1]) for y in movers[:k])]
    # ... and by its letter inside its name ("B move 3 m" in "and Spot B move 3 m")
    movers = [x for x in movers if not any(y[3] == x[3] and y[0] <= x[0] and x[1] <= y[1] and (y[0], y[1]) != (x[0], x[1]) for y in movers)]
    # "spot_b, then spot_a, then spot_b, and so on": a bare name that a "then" name follows is the first of the list
    listed = {k for k in range(len(movers) - 1) if re.match(r"(?:and\s+)?then\b", movers[k + 1][2].group(0).strip())
              and all(t in (",", "and") for t in w.tokens[movers[k][1]:movers[k + 1][0]])}
    # "spot_b, spot_a, spot_b, spot_a": names listed by commas, of different robots in turn, are the
    # order of the moves (not when they address the robots before a colon: "Spot A, Spot B: ...")
    for k in range(len(movers) - 1):
        (_a0, b0, _m0, r0), (a1, b1, _m1, r1) = movers[k], movers[k + 1]
        if r0 != r1 and w.tokens[b0:a1] == [","] and not (b1 < len(w.tokens) and w.tokens[b1] == ":"):
            listed |= {k, k + 1}
            if k == 0 and movers[0][0] > 0 and w.tokens[movers[0][0] - 1] in ("order", "sequence"):
                w.use(movers[0][0] - 1, movers[0][0])  # "order B, A, B, A": the word that names the list
    for k, (a, b, m, rid) in enumerate(movers):
        length = next((g for g in m.groups() if g), None)
        if k > 0 and movers[k - 1][1] == a and re.match(r"and\b(?!\s+then\b)", m.group(0).strip()) and k - 1 not in listed \
                and bare and bare[-1][2] == movers[k - 1][3]:
            # "Robot A and robot B go forward 10 m": both robots move; the length is how far both go,
            # or a leg "at a time", read after
            w.use(a, next((i for i in range(a, b) if w.tokens[i][:1].isdigit() or w.tokens[i] in NUM_WORDS), b))
            spec.named.append(rid)
            continue
        w.use(a, b)
        if length is not None and not re.search(r"\b(?:" + MOVES + r"|takes?|makes?|does|do)\b", m.group(0)) and b < len(w.tokens) and w.tokens[b] not in (",", ";", "then"):
            # "spot_a 3 m, spot_b 3 m" is a list of moves; "the right Spot 12 m in 3 m bounds" is how far it goes
            said_total(spec, num(length), w.source(a, b))
            length = None
            spec.named.append(rid)
            continue
        if length is not None:
            segment(spec, num(length), w.source(a, b))
        moving = k in listed or length is not None or bool(re.search(r"\b(?:" + MOVES + r"|takes?|makes?|does|do)\b", m.group(0)))
        # "then spot_b" moves after what was said before; "spot_a and spot_b" (no verb) are only named together
        joined = k > 0 and movers[k - 1][1] == a and not re.search(r"\b(?:" + MOVES + r")\b", movers[k - 1][2].group(0))
        if not moving and re.match(r"(?:then|and)\b", m.group(0).strip()) and not (joined and m.group(0).strip().startswith("and")):
            moving = True
        if not moving:
            spec.named.append(rid)
            bare.append((a, b, rid))
            continue
        if spec.first is None and not spec.first_said and any(r != rid for r in spec.named):
            # "spot_a ..., and spot_b moves 3 m": a robot said before the first one moving, doing what is not read
            spec.unread.append((w.source(movers[0][0], b), "which robot goes first?"))
        said_first = a - 2 if a > 1 and w.tokens[a - 1] == "the" else a - 1  # "First the robot B goes ..."
        if not spec.movers_said and said_first >= 0 and w.tokens[said_first] in ("first", "firstly") and not w.used[said_first]:
            # "First Spot A moves 3 m, then Spot B ...": the robot that moves first in the list, said so
            if spec.first_said and spec.first != rid:
                spec.unread.append((w.source(said_first, b), f"two robots are said to go first ({spec.first} and {rid})"))
            w.use(said_first, a)
        if spec.first is None:
            spec.first = rid
        elif spec.first != rid or spec.movers_said:
            spec.alternate = spec.alternate or spec.first != rid or any(r != rid for r in spec.movers_said)
        spec.movers_said.append(rid)
        cue = True
    for a, b, rid in waited:
        # "wait for spot_b to move 3 m" said before any other robot is said moving: who waits, and who starts?
        if not spec.first_said and not moved_before and not any(x[0] < a and x[3] != rid for x in movers):
            spec.unread.append((w.source(a, b), "which robot goes first?"))
    # a sentence that names every robot may name them bare ("Spot Alpha, Spot Bravo: ..."); a robot
    # named alone with nothing read of it ("Lead: spot_b") is reported, not dropped
    said = {rid for pat, rid in robots if w.find(r"(?:" + pat + r")")}
    if bare and not said >= {r.id for r in st.team.robots}:
        for a, b, rid in bare:
            spec.unread.append((w.source(a, b), f"what is said of {rid} is not understood"))
    for a, b, _m in w.find(r"and holds?|(?:and\s+)?stops?|past (?:it|them|the other(?: one)?|each other|one another)", free=True):
        w.use(a, b)
    repeated = False
    # the repetition the legs already are: "and so on", "swap and repeat", "until both are at the end"
    for a, b, _m in w.find(r"(?:,\s*)?(?:and\s+)?(?:so on|so forth|etc|(?:they\s+)?(?:keep|keeps|kept|keeping)\s+doing\s+(?:that|this|it|so)|repeat(?:ing)?(?:\s+(?:it|that|this|the pattern|the cycle))?|keep going|carry on|continue|"
                           r"again|and again|over and over)(?:\s+(?:like that|like this|in the same way|the same way|the same))?"
                           r"(?:\s+(?:until|till|to)\s+(?:the end|the far end|you reach the end|they reach the end|both (?:are|get|have got) (?:at|to) the end|done))?|"
                           r"(?:until|till)\s+(?:you|they|both(?: robots| spots| units| platforms)?|each(?: robot| spot| unit| platform)?|the robots|the spots|the units|both of them|we|you've|they've|we've|you're|they're|we're)(?:\s+(?:both|all|each))?"
                           r"\s+(?:(?:(?:have|has|had)\s+(?:both\s+|all\s+)?)?(?:reached|got to|gotten to|arrived at|covered|advanced|moved|gone|travell?ed|done|hit|finished)|"
                           r"reach|reaches|get to|gets to|are at|is at|arrive at|arrives at|hit|hits|at|done)"
                           r"|(?:until|till|to)\s+the\s+end", free=True):
        w.use(a, b)
        repeated = True
        spec.to_end = spec.to_end or bool(re.search(r"\b(?:end|done)\b", w.joined(a, b)))
        cue = True
    for a, b, m in w.find(r"(?:(?:down|along|up|over|across|through|for|by)\s+)?(?:a total of\s+|the\s+(?:full\s+|whole\s+|entire\s+)?|another\s+)?" + LEN
                          + r"(?:\s+(?:in total|total|overall|forward|ahead|long))?(?:\s+(?:lane|corridor|route|path|track))?", free=True):
        said_total(spec, num(m.group(1)), w.source(a, b))
        w.use(a, b)
        cue = True
    # "24 m in total between the two robots", "together they cover 24 m": each robot's or all of theirs?
    if spec.total is not None:
        for a, b, _m in w.find(r"(?:in total\s+)?between (?:them|the two(?:\s+of them)?|both)(?:\s+(?:robots|spots))?|together|combined|jointly|collectively", free=True):
            spec.unread.append((w.source(a, b), "how far: each robot, or all of them together?"))
            w.use(a, b)
    for a, b, _m in w.find(LANE, free=True):
        w.use(a, b)
        # "to the end", "the full lane": the whole lane ("down the lane" is only where)
        spec.to_end = spec.to_end or bool(re.search(r"\b(?:end|ends|full|whole|entire|length|finish\w*|complet\w*|far|over|runs out)\b", w.joined(a, b)))
        cue = True
    if any(re.fullmatch(r"bound(?:s|ed|ing)?|leap-?frog\w*|overwatch\w*|alternat\w*", t) for t in w.tokens):
        # a bound is one robot moving while the other covers it, whichever reader read the word,
        # unless independence is said outright ("2 m bounds; no alternation needed")
        spec.implied = True
    verbs = w.find(VERB, free=True)
    for a, b, _m in verbs:
        w.use(a, b)
    if verbs:
        cue = True
    if not cue:
        return False
    spec.sentences.append(text.strip().rstrip(".!?;"))
    # a reason given for the advance ("because it has the better view") asks for nothing, unless it
    # holds a word that could (a number, a robot, a constraint word)
    for a, b, _m in w.find(r"(?:because|since|given that|seeing that|as it|as they)\s+[^,;:()]+", free=True):
        if not any(t in CONSTRAINT_WORDS or t[:1].isdigit() for t in w.tokens[a:b]) and not any(w.find(r"(?:" + pat + r")", a, b) for pat, _rid in robots):
            w.use(a, b)
    reasons(spec, w, robots)
    # "they don't need to take turns, but they should": a clause that leaves out what it asks
    for a, b, _m in w.find(r"(?:but|though|although|yet|and)\s+(?:they|it|both|the robots|the spots|the two|each|one)\s+(?:really\s+)?"
                           r"(?:should|must|will|may|could|might|do|does|can|have to|has to|ought to|need to|needs to)(?:\s+(?:not|anyway|still|though|too|as well))?(?=\s*(?:,|;|\.|$))", free=True):
        spec.unread.append((w.source(a, b), "what is left out of this clause is not understood"))
        w.use(a, b)
    for a, b, _m in w.find(FILLER, free=True):
        w.use(a, b)
    # a hesitation as a clause of its own (", uh, "): a pause here, since two lengths or robots said
    # around it are each read, and reported when they differ
    for k, t in enumerate(w.tokens):
        if is_hesitation(t) and not w.used[k] and (k == 0 or w.tokens[k - 1] == ",") and w.tokens[k + 1:k + 2] in ([","], []):
            w.use(k, k + 1)
    # a hedge on a length read ("about 3 metres per turn"): the length is still the one said
    for k, t in enumerate(w.tokens[:-1]):
        if t in ("about", "around", "roughly", "approximately", "approx", "circa", "some") and w.used[k + 1] and w.tokens[k + 1][:1].isdigit():
            w.use(k, k + 1)
    # a size said of a segment read ("big steps, like 6 m each time"): the length is the one said
    for k, t in enumerate(w.tokens[:-1]):
        if t in _SIZE and not w.used[k] and w.used[k + 1] and re.fullmatch(SEG, w.tokens[k + 1]) and spec.segment is not None:
            w.use(k, k + 1)
    # "moves one 3 m segment and stops, then ..., and so on": one leg of the cycle said repeated (without
    # the repetition "one" could be how many legs, and is left to be reported)
    for k, t in enumerate(w.tokens[:-3]):
        if repeated and t in ("one", "a") and not w.used[k] and w.used[k + 1] and w.tokens[k + 1][:1].isdigit() and re.fullmatch(SEG, w.tokens[k + 3]):
            w.use(k, k + 1)
    # "both" left over ("both go 12 m"): both robots advance anyway ("never both" is read as alternation)
    for k, t in enumerate(w.tokens):
        if t == "both" and not w.used[k] and not (k > 0 and w.tokens[k - 1] in CONSTRAINT_WORDS):
            w.use(k, k + 1)
    w.use_fillers()
    w.use_framing()
    for a, b in w.unread():
        spec.unread.append((w.source(a, b), "not understood in an advance"))
    st.warnings.extend(note for note in (f"a remark, no task: {said!r}" for said in w.asides) if note not in st.warnings)
    return True



#: a record's label said as a sentence of its own: "Ticket LF-07", "Job #12", "Work order 3"
_HEADING = r"(?:ticket|job|task|work order|order|request|ref|reference|mission|op|operation|run|trial|test|drill|exercise)\s*(?:no\.?|#|:)?\s*[a-z]*[-_]?\d+[a-z0-9-]*"


#: a sign-off asking to hear when the advance is done: "Report when set", "call back once in position"
_REPORT_BACK = (r"(?:and\s+|then\s+)?(?:please\s+)?(?:report|call|radio|signal|shout|check in|let me know)(?:\s+(?:back|in|me))?\s+(?:when|once|as soon as)\s+(?:you're\s+|you are\s+|they're\s+|they are\s+)?"
                r"(?:set|done|ready|complete|finished|in position|there|at the end|through)")


def _respelled(text: str, words: set[str], vocabulary: frozenset[str]) -> tuple[str, list[str]]:
    """`text` with each of `words` that is one edit from a word of `vocabulary` replaced by it."""
    notes: list[str] = []

    def fix(m: re.Match[str]) -> str:
        new = correct_word(m.group(0).lower(), vocabulary) if m.group(0).lower() in words else None
        if new is None:
            return m.group(0)
        notes.append(f"read {m.group(0)!r} as {new!r}")
        return new

    return re.sub(r"[A-Za-z]+", fix, text), notes


def _enumerators(sentences: list[str]) -> set[int]:
    """The sentences that only number the steps of a list ("1. Spot B moves 4 m. 2. Spot A moves
    4 m."): bare numbers 1, 2, 3 ... in turn, each before a sentence of its own."""
    bare = [k for k, s in enumerate(sentences) if re.fullmatch(r"\(?\d{1,2}[.)]?", s.strip())]
    numbers = [int(re.sub(r"\D", "", sentences[k])) for k in bare]
    steps = all(k + 1 < len(sentences) and k + 1 not in bare for k in bare)
    return set(bare) if len(bare) > 1 and numbers == list(range(1, len(bare) + 1)) and steps else set()


def _answered(instruction: str, sentences: list[str]) -> list[str]:
    """A quoted question and the reply after it as one labelled setting: "> How far?" then "4 m."
    is "How far: 4 m" (the reply alone says nothing of what it answers)."""
    if not re.search(r"(?m)^\s*>", instruction):
        return sentences
    # a reply with no stop of its own runs into the next quoted line: "8 m > Segments"
    sentences = [part for s in sentences for part in re.split(r"\s+(?=>\s)", s)]
    out: list[str] = []
    k = 0
    while k < len(sentences):
        s = sentences[k].strip()
        reply = sentences[k + 1].strip() if k + 1 < len(sentences) else ""
        if s.startswith(">") and reply and not reply.startswith(">"):
            out.append(s.lstrip("> ").rstrip(".?") + ": " + reply)
            k += 2
            continue
        out.append(sentences[k])
        k += 1
    return out


def read(st: ParseState, instruction: str, sentences: list[str]) -> list[str]:
    """Read the advance of an instruction; returns the sentences that said nothing about it."""
    spec = Advance()
    robots = robot_patterns(st)
    rest = []
    sentences = _answered(instruction, sentences)
    marks = _enumerators(sentences)
    for k, s in enumerate(sentences):
        if k in marks:
            continue
        if re.fullmatch(_HEADING, s.strip(), flags=re.I):
            st.warnings.append(f"a heading says nothing of the advance: {s!r}")
            continue
        if re.fullmatch(_REPORT_BACK, s.strip(), flags=re.I):
            st.warnings.append(f"a remark, no task: {s!r}")
            continue
        before = copy.deepcopy(spec)
        if not read_sentence(st, spec, s, robots):
            rest.append(s)
            continue
        if len(spec.unread) > len(before.unread):
            # a misspelt word of an unread span ("sopt b first"): read the sentence again with the
            # word it is one edit from, and keep that reading when it reads more
            unread = {x for span, _why in spec.unread[len(before.unread):] for x in re.findall(r"[a-z]+", span.lower())}
            fixed, notes = _respelled(s, unread, typo_vocabulary(st))
            trial = copy.deepcopy(before)
            if notes and read_sentence(st, trial, fixed, robots) and len(trial.unread) < len(spec.unread):
                spec = trial
                st.warnings.extend(notes)
    emit(st, spec)
    return rest
