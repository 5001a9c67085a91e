"""The sentences of an advance instruction, read into an `Advance`."""

from __future__ import annotations

import re

from fleet.language.offline.leapfrog.legs import emit
from fleet.language.offline.leapfrog.lexicon import (
    ALTERNATE,
    COUNT,
    FILLER,
    FRACTIONS,
    LANE,
    LEN,
    NUM,
    PARTS,
    SEG,
    VERB,
    normal,
    num,
    segment_patterns,
)
from fleet.language.offline.leapfrog.robots import robot_patterns, who_moves
from fleet.language.offline.leapfrog.spec import Advance, said_total
from fleet.language.offline.state import ParseState
from fleet.language.offline.words import Words


def is_advance(instruction: str) -> bool:
    """Does the instruction ask for an advance (a segment length, or an advance verb with a lane)?"""
    w = Words.of(normal(instruction))
    segment = any(w.find(p) for p in segment_patterns())
    verb, lane, alternate = bool(w.find(VERB)), bool(w.find(LANE) or w.find(LEN)), bool(w.find(ALTERNATE))
    named = bool(w.find(r"leap-?frog\w*|bound\w*|advanc\w*|overwatch|alternat\w*"))
    if w.find(r"(?:advances|moves|goes|bounds|hops|steps)\s+" + LEN) and ((verb and (lane or alternate)) or len(w.find(LEN)) > 1):
        return True  # "spot_b moves 4 m, then spot_a moves 4 m; repeat until the end of the lane"
    return segment or (verb and (lane or alternate) and named) or (verb and lane and alternate)



def read_sentence(st: ParseState, spec: Advance, text: str, robots: list[tuple[str, str]]) -> bool:
    """Read one sentence of an advance instruction into `spec`; False when it says nothing about
    the advance (it is then read as usual)."""
    w = Words.of(normal(text))
    cue = _independence(spec, w)
    cue = who_moves(st, spec, w, robots) or cue
    cue = _landmarks(st, spec, w) or cue
    for a, b, m in w.find(r"in\s+" + NUM + r"\s+(?:equal\s+|alternating\s+|alternate\s+|successive\s+)?" + SEG + r"\s+(?:per|for each|each)\s+(?:robot|spot)|in\s+" + NUM + r"\s+equal\s+" + SEG, free=True):
        spec.count = int(num(m.group(1) or m.group(2)))  # "in four bounds per robot": the distance in four
        spec.alternate = spec.alternate or "alternat" in m.group(0)
        w.use(a, b)
        cue = True
    for a, b, m in w.find(ALTERNATE, free=True):
        w.use(a, b)
        spec.alternate = True
        cue = True
        said = next((g for g in m.groups() if g), None)  # "one advances 3 m while the other holds"
        if said is not None and spec.segment is None:
            spec.segment = num(said)
    # a count of legs: "each robot should make four 3 m bounds", "eight bounds in total, 3 m each"
    for a, b, m in w.find(COUNT + r"\s+(?:" + LEN + r"\s+)?" + SEG + r"(?:\s+(?:in total|total|overall|altogether))?", free=True):
        n, said = int(num(m.group(1))), w.source(a, b)
        if m.group(2):
            seg = num(m.group(2))
            if spec.segment is not None and spec.segment != seg:
                spec.unread.append((said, f"two segment lengths were said ({spec.segment:g} m and {seg:g} m)"))
            spec.segment = seg
        if re.search(r"\b(?:in total|total|overall|altogether)\b", w.text.lower()):
            spec.legs = n
        elif re.search(r"\b(?:each|every|per)\s+(?:robot|spot)\b|\bapiece\b", w.text.lower()):
            spec.count = n
        else:
            spec.unread.append((said, "how many legs: per robot or in total?"))
        w.use(a, b)
        cue = True
    # a total said with a noun a segment could also be named by: "for a total advance of 8 m",
    # "until the team has advanced 12 m"
    for a, b, m in w.find(r"(?:for\s+|over\s+|with\s+)?(?:a\s+|the\s+)?total\s+(?:advance|distance|length|travel|progress|run)?\s*(?:of\s+)?" + LEN
                          + r"|(?:until|till)\s+(?:the\s+team|the\s+pair|the\s+robots|both(?:\s+robots|\s+of\s+them)?|they|you|we|each(?:\s+robot)?|you've|they've|we've|you're|they're|we're)"
                          r"(?:\s+(?:both|each|all))?\s+(?:(?:(?:has|have|had)\s+)?(?:advanced|covered|gone|moved|travell?ed|made|done)|"
                          r"(?:are|is|get|gets|reach|reaches)(?:\s+(?:both|each|all))?(?:\s+at)?)?\s*" + LEN + r"(?:\s+(?:down|along|up)\s+(?:the|their|its)\s+(?:lanes?|corridors?|routes?|paths?|tracks?))?", free=True):
        said_total(spec, num(m.group(1) or m.group(2)), w.source(a, b))
        w.use(a, b)
        cue = True
    for pattern in segment_patterns():
        for a, b, m in w.find(pattern, free=True):
            seg = num(next(g for g in m.groups() if g))
            if spec.segment is not None and spec.segment != seg:
                # two segment lengths: never let the later one win in silence
                spec.unread.append((w.source(a, b), f"two segment lengths were said ({spec.segment:g} m and {seg:g} m)"))
            spec.segment = seg
            w.use(a, b)
            cue = True
    # who goes first, said outright ("Start with Spot B", "let robot B lead", "The first bound is Spot A's")
    for pat, rid in robots:
        for a, b, _m in w.find(r"(?:start(?:ing)?\s+with|begin(?:ning)?\s+with|led by|open(?:ing)?\s+with|the first (?:" + SEG + r"|turn|move|one|go) (?:is|goes to|belongs to|will be|should be)"
                              r")\s+(?:" + pat + r")(?:\s*'s)?|(?:" + pat + r")\s*,?\s*(?:you've got|you have|you get|you take|you make|gets|has|takes|makes) the (?:first|opening|initial)(?:\s+(?:" + SEG + r"|turn|move|go))?|"
                              r"(?:let\s+|have\s+)?(?:" + pat + r")\s+(?:(?:should|will|must|can|shall|is to|has to|gets to)\s+)?(?:leads?(?:\s+off)?|leading(?:\s+off)?|"
                              r"(?:[a-z]+(?:s|ing)\s+|go\s+|move\s+)?first|starts|starting|start|begins|begin|go(?:es)? ahead first|"
                              r"(?:takes?|taking|makes?|making|does|doing) the (?:first|lead|opening|initial)(?:\s+(?:" + SEG
                              + r"|turn|move|go))?|is first|leads off|opens|in front|up front)", free=True):
            if not spec.first_said:
                spec.first, spec.first_said = rid, True
            w.use(a, b)
            cue = True
    # "either robot can start", "no preference on who starts": no robot is asked to go first
    for a, b, _m in w.find(r"(?:either|any|whichever)(?:\s+(?:robot|spot|one|of them))?(?:\s+(?:you|we)\s+(?:like|want|choose|prefer|pick))?\s+(?:can|may|could|is free to)\s+(?:start|begin|lead|go first|move first)|"
                          r"(?:there is\s+|with\s+)?no preference (?:on|about|for|as to|regarding) (?:who|which (?:robot|one|spot)) (?:starts|goes first|leads|begins|moves first)|"
                          r"(?:it\s+)?(?:doesn't|does not) matter (?:who|which (?:robot|one|spot)) (?:starts|goes first|leads|begins|moves first)", free=True):
        w.use(a, b)
        cue = True
    # the robot said to go second: "with spot_b moving first and spot_a following"
    for pat, rid in robots:
        for a, b, _m in w.find(r"(?:and\s+)?(?:" + pat + r")\s+(?:following|follows|goes second|moves second|going second|moving second|second)", free=True):
            others = [r.id for r in st.team.robots if r.id != rid]
            if spec.first == rid or len(others) != 1:
                spec.unread.append((w.source(a, b), "which robot goes first?"))
            elif spec.first is None:
                spec.first = others[0]
            w.use(a, b)
            cue = True
    # "B first", "A leads": a robot by the capital letter its id ends in (a lower-case "a" is an article)
    letters = {r.id.lower().split("_")[-1]: r.id for r in st.team.robots if len(re.split(r"[_\-\s]+", r.id)) == 2
               and len(re.split(r"[_\-\s]+", r.id)[-1]) == 1}
    for a, b, m in w.find(r"([a-z])\s+(?:goes first|moves first|first|leads|leading|starts|begins)", free=True):
        said = w.text[w.spans[a][0]:w.spans[a][1]]
        if m.group(1) in letters and said.isupper() and not spec.first_said:
            spec.first, spec.first_said = letters[m.group(1)], True
            w.use(a, b)
            cue = True
    # "spot_b holds while spot_a makes the first move": one robot holding while the other moves
    for pat, _rid in robots:
        for a, b, _m in w.find(r"(?:" + pat + r")\s+(?:holds?|waits?|stays?|covers?|stands?(?:\s+still)?|remains?(?:\s+still)?|keeps? watch)(?:\s+(?:position|overwatch|still|put))?\s+(?:while|as|whilst)", free=True):
            w.use(a, b)
            spec.alternate = True
            cue = True
    # robots named moving one after the other, in the order said: "spot_a advances 3 m and holds, then spot_b ..."
    movers = []
    for pat, rid in robots:
        for a, b, m in w.find(r"(?:then|and)?\s*(?:" + pat + r")(?:\s+(?:advances?|moves?|goes|bounds?|hops?|steps?)(?:\s+(?:forward|ahead|on|up))?(?:\s+" + LEN
                              + r")?(?:\s+and holds)?)?", free=True):
            movers.append((a, b, m, rid))
    # ... and by the capital letter its id ends in: "A moves 3 m, then B moves 3 m, then A again"
    for letter, rid in letters.items():
        for a, b, m in w.find(r"(?:then|and)?\s*" + letter + r"(?:\s+(?:advances?|moves?|goes|bounds?|hops?|steps?)(?:\s+" + LEN
                              + r")?(?:\s+and holds)?|\s+again)", free=True):
            k = next(i for i in range(a, b) if w.tokens[i] == letter)
            if w.text[w.spans[k][0]:w.spans[k][1]].isupper():
                movers.append((a, b, m, rid))
    movers.sort(key=lambda x: x[0])
    # "spot_b, then spot_a, then spot_b, and so on": a bare name that a "then" name follows is the first of the list
    listed = {k for k in range(len(movers) - 1) if re.match(r"(?:and\s+)?then\b", movers[k + 1][2].group(0).strip())
              and all(t in (",", "and") for t in w.tokens[movers[k][1]:movers[k + 1][0]])}
    for k, (a, b, m, rid) in enumerate(movers):
        w.use(a, b)
        if m.group(1) and spec.segment is not None and num(m.group(1)) != spec.segment:
            spec.unread.append((w.source(a, b), f"two segment lengths were said ({spec.segment:g} m and {num(m.group(1)):g} m)"))
        if m.group(1) and spec.segment is None:
            spec.segment = num(m.group(1))
        if k in listed or m.group(0).strip() != m.group(0).strip().split()[0] or re.search(r"advances?|moves?|goes|bounds?|hops?|steps?", m.group(0)):
            if spec.first is None:
                spec.first = rid
            elif spec.first != rid or spec.movers_said:
                spec.alternate = spec.alternate or spec.first != rid or any(r != rid for r in spec.movers_said)
            spec.movers_said.append(rid)
            cue = True
    for a, b, _m in w.find(r"and holds?|(?:and\s+)?stops?|past (?:it|them|the other(?: one)?|each other|one another)", free=True):
        w.use(a, b)
    # the repetition the legs already are: "and so on", "swap and repeat", "until both are at the end"
    for a, b, _m in w.find(r"(?:,\s*)?(?:and\s+)?(?:so on|so forth|etc|repeat(?:ing)?(?:\s+(?:it|that|this|the pattern|the cycle))?|keep going|carry on|continue|"
                           r"again|and again|over and over)(?:\s+(?:like that|like this|in the same way|the same way))?"
                           r"(?:\s+(?:until|till|to)\s+(?:the end|the far end|you reach the end|they reach the end|both (?:are|get|have got) (?:at|to) the end|done))?|"
                           r"(?:until|till)\s+(?:you|they|both(?: robots)?|each(?: robot)?|the robots|both of them|we|you've|they've|we've|you have|they have)(?:\s+(?:both|all))?\s+(?:reach|reaches|get to|gets to|are at|is at|arrive at|"
                           r"hit|has covered|have covered|has advanced|have advanced|has moved|have moved|have gone|has gone|have travelled|have traveled|covered|advanced)"
                           r"|(?:until|till|to)\s+the\s+end", free=True):
        w.use(a, b)
        cue = True
    for a, b, m in w.find(r"(?:(?:down|along|up|over|across|through|for|by)\s+)?(?:a total of\s+|the\s+(?:full\s+|whole\s+|entire\s+)?|another\s+)?" + LEN
                          + r"(?:\s+(?:in total|total|overall|forward|ahead|long))?(?:\s+(?:lane|corridor|route|path|track))?", free=True):
        said_total(spec, num(m.group(1)), w.source(a, b))
        w.use(a, b)
        cue = True
    for a, b, _m in w.find(LANE, free=True):
        spec.lane = True
        w.use(a, b)
        cue = True
    if any(re.fullmatch(r"bound(?:s|ed|ing)?|bounding", t) for t in w.tokens) and not spec.independent:
        spec.alternate = True  # a bound is one robot moving while the other covers it
    verbs = w.find(VERB, free=True)
    for a, b, _m in verbs:
        w.use(a, b)
    if verbs:
        spec.said = True
        cue = True
    if not cue:
        return False
    spec.sentences.append(text.strip().rstrip(".!?;"))
    spec.said = spec.said or spec.segment is not None
    for a, b, _m in w.find(FILLER, free=True):
        w.use(a, b)
    w.use_fillers()
    w.use_framing()
    for a, b in w.unread():
        spec.unread.append((w.source(a, b), "not understood in an advance"))
    return True



def _independence(spec: Advance, w: Words) -> bool:
    """"no alternation", "independently (of each other)", "without waiting for the other", "they
    don't need to wait for one another": each robot's legs a chain of their own, said outright."""
    found = False
    for a, b, _m in w.find(r"(?:with\s+)?(?:no|without(?:\s+any)?|not)\s+(?:alternat\w*|taking turns|turn-taking|leap-?frog\w*)|"
                           r"independent(?:ly)?(?:\s+(?:of\s+(?:each other|one another|the other(?:\s+one)?)))?|(?:in\s+)?(?:an?\s+)?independent(?:\s+(?:advance|fashion|manner))?|"
                           r"(?:without|with no)\s+(?:any\s+)?(?:waiting|coordination)(?:\s+(?:for|on|between|with)\s+(?:each other|one another|the other(?:\s+one|\s+robot)?|them))?|"
                           r"(?:they|the robots|the spots|robots|neither)?\s*(?:don't|do not|needn't|need not|never|doesn't|does not|won't)\s+(?:need to\s+|have to\s+)?"
                           r"wait\s+(?:for|on)\s+(?:each other|one another|the other(?:\s+one|\s+robot)?)", free=True):
        w.use(a, b)
        spec.independent = True
        found = True
    # "they can move simultaneously", "moving at the same time", "no need to alternate": each lane
    # on its own, unless negated ("never move at the same time" is alternation)
    for a, b, m in w.find(r"(?:(never|not|don't|do not|can't|cannot|mustn't|must not|shouldn't|should not|may not|won't|no two)\s+)?"
                          r"(?:(?:they|both|both robots|both spots|the robots|the spots|the two)\s+)?(?:(?:can|may|could|are free to|are allowed to|should|will|get to)\s+)?"
                          r"(?:(?:move|go|advance|run|travel|drive|proceed|moving|going|advancing)\s+)?"
                          r"(?:simultaneously|in parallel|concurrently|at the same time|at once)|no need to (?:alternate|take turns|wait for (?:each other|one another|the other))", free=True):
        if m.group(1):
            continue
        w.use(a, b)
        spec.independent = True
        found = True
    return found



def _landmarks(st: ParseState, spec: Advance, w: Words) -> bool:
    """Where the advance ends, said as a place: "the 6 m mark", "the 8 m line", "the a_4/b_4 line",
    "half the lane", and the lane in parts: "by thirds"."""
    found = False
    for a, b, m in w.find(r"(?:(?:up\s+)?to|until|till|reach(?:es|ing)?|at)?\s*(?:they\s+reach\s+|you\s+reach\s+)?(?:the\s+)?" + LEN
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
    for a, b, m in w.find(r"(?:in|by)\s+(" + "|".join(PARTS) + r")", free=True):
        spec.count = PARTS[m.group(1)]
        spec.fraction = spec.fraction if spec.fraction is not None else 1.0
        w.use(a, b)
        found = True
    for a, b, m in w.find(r"(?:for\s+|down\s+|along\s+|over\s+)?(" + "|".join(sorted(FRACTIONS, key=len, reverse=True)) + r")\s+(?:of\s+)?(?:the\s+)?(?:way\s+(?:down\s+)?(?:the\s+)?)?"
                          r"(?:lanes?|corridors?|routes?|paths?|tracks?|distance)", free=True):
        if spec.fraction not in (None, 1.0):
            spec.unread.append((w.source(a, b), "two parts of the lane were said"))
        spec.fraction = FRACTIONS[m.group(1)]
        w.use(a, b)
        found = True
    return found



def read(st: ParseState, instruction: str, sentences: list[str]) -> list[str]:
    """Read the advance of an instruction; returns the sentences that said nothing about it."""
    spec = Advance()
    rest = [s for s in sentences if not read_sentence(st, spec, s, robot_patterns(st))]
    emit(st, spec)
    return rest
