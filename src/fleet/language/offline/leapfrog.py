"""Leap-frog advances, read across the sentences of an instruction: a segment length ("in 3 m
segments", "3 m at a time", "each bound is 6 m", "one moves 2 m"), a distance ("12 m", "the 12 m
lane") or the lane the team's locations span, alternation ("alternating", "take turns", "one
holds overwatch while the other moves", "never move at the same time") and which robot goes
first ("spot_b going first", "Start with Spot A").

Each leg is a task of one robot at its segment's waypoint; alternation chains all legs
(a1 -> b1 -> a2 ...), otherwise each robot's legs form a chain of their own.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from fleet.language.offline.state import Op, ParseState
from fleet.language.offline.words import Words
from fleet.model import Robot

_NUM_WORDS = {"half a dozen": 6, "a dozen": 12, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
              "eleven": 11, "twelve": 12, "fifteen": 15, "sixteen": 16, "eighteen": 18, "twenty": 20, "thirty": 30}
_NUM = r"(\d+(?:\.\d+)?|" + "|".join(_NUM_WORDS) + r")"
#: a count of legs ("four bounds"); "one" is left out: "one moves 2 m" is a robot
_COUNT = r"(\d+|" + "|".join(k for k in _NUM_WORDS if k != "one") + r")"
_UNIT = r"(?:m|meters?|metres?)"
_LEN = _NUM + r"\s+" + _UNIT
_SEG = (r"(?:segments?|steps?|legs?|bounds?|increments?|hops?|stages?|jumps?|chunks?|stretches?|sections?|moves?|advances?|strides?|"
        r"dashes|rushes|sprints?|pieces?|portions?|intervals?|spans?|lengths?|bursts?|runs?)")
_VERB = (r"advanc\w*|leap-?frog\w*|bound(?:s|ed|ing)?|travers\w*|progress\w*|(?:push|hop|step|creep|inch)(?:es|s|ed|ped|ping|ing)?\s+(?:forward|ahead|on|onwards?)|"
         r"mov(?:e|es|ed|ing)\s+(?:forward|ahead|onwards?|down|along|up)|go(?:es)?\s+(?:forward|ahead|down|along)|head(?:s)?\s+(?:down|forward)|"
         r"cover(?:s|ed|ing)?|get(?:s)?\s+(?:\S+\s+){0,3}?to|mov(?:e|es|ed|ing)|walk\w*|drive\w*|"
         r"(?:press|push|edge|inch|creep|crawl|roll|march|proceed|continue|travel|leap|jump|hop|step|go|head|take|bring|send|lead|guide)\w*"
         r"(?:\s+(?:on|forward|ahead|onwards?|along|down|up))?|(?:make|makes|making|work|works|working)\s+(?:your|their|its|our) way")
_LANE = (r"(?:down|along|up|through|across|over|to|toward|towards|for|on|until|till|reach(?:ing|es)?)?\s*(?:the\s+)?(?:lane|corridor|route|path|track|course)\s*'s\s+(?:far\s+)?(?:end|length)|"
         r"(?:down|along|up|through|across|over|to|toward|towards|for|on)?\s*(?:the\s+|their\s+|its\s+|our\s+|both\s+)?(?:far\s+)?(?:(?:full|whole|entire)\s+)?(?:length of the\s+|end of the\s+)?"
         r"(?:lanes?|corridors?|routes?|paths?|tracks?|course|range)|(?:to|until)\s+(?:the\s+)?(?:far\s+)?end(?:\s+of the\s+(?:lane|corridor|route|path|track))?|"
         r"the (?:full\s+|whole\s+)?length(?:\s+of the\s+(?:lane|corridor|route|path|track))?|"
         r"until (?:both|they) reach the end(?:\s+of the\s+(?:lane|corridor))?|(?:at|to|until|reach|reaches)?\s*the (?:far\s+)?end(?:\s+of\s+(?:the|it))?|"
         r"(?:all\s+|the\s+)?(?:whole|entire|full) way(?:\s+(?:down|along|to the end of)\s+the\s+(?:lane|corridor|route|path|track))?")
_ALTERNATE = (
    # "one 4 m segment at a time", "while Spot A covers" (the other robot by its name)
    r"one\s+(?:" + _LEN + r"\s+)?" + _SEG + r"\s+at a time|"
    r"(?:while|as|whilst)\s+(?:spot|robot)\s*[-_]?\s*[a-z0-9]\w*\s+(?:holds?|waits?|covers?|stays?|stands?|remains?|watches|keeps? watch)"
    r"(?:\s+(?:overwatch|still|put|stationary|in place|position|guard|watch))?|"
    r"(?:while\s+|by\s+|in\s+)?(?:strictly\s+|always\s+)?(?:alternat\w*(?:\s+with\s+the\s+other(?:\s+one|\s+robot)?)?(?:\s+(?:who|which (?:robot|spot|one))\s+(?:moves|goes|leads|advances|bounds)(?:\s+(?:first|next))?)?|(?:take|taking|takes|in) (?:it\s+)?(?:in\s+)?turns?|turn by turn|by turns|turn and turn about|turn about|"
    r"(?:in\s+)?leap-?frog\w*(?:\s+(?:each other|one another|fashion|style|maneuver|manoeuvre|pattern|formation|movement))?|(?:only\s+)?one (?:robot |spot )?(?:(?:moving|moves|advancing|going|bounding|in motion)\s+)?at a time|"
    r"(?:each|every|one) (?:robot|spot)\s+in turn\s+(?:advances?|moves?|goes|bounds?|steps?|hops?)(?:\s+" + _LEN + r")?|"
    r"(?:(?:the\s+)?(?:robots|spots|they)\s+(?:advance|move|go|bound|step|hop)\s+" + _LEN + r"\s+)?(?:each\s+)?(?:in turns?|by turns|alternately|in alternation)|"
    r"one (?:moving|moves|advancing|advances|going|goes|bounding|bounds)\s+(?:and|while|as)\s+(?:one|the other)(?:\s+one)?\s+"
    r"(?:holding|holds|waiting|waits|covering|covers|watching|watches|staying|stays|standing|stands|resting|rests)(?:\s+(?:still|put|overwatch|guard))?|"
    r"(?:using\s+|with\s+|in\s+)?(?:a\s+)?bounding overwatch|(?:and\s+|then\s+)?(?:they\s+)?(?:swap\w*|switch\w*|trad(?:e|es|ed|ing)|exchang\w*|rotat\w*)"
    r"(?:\s+(?:off|over|round|around))?(?:\s+(?:(?:the\s+)?(?:lead|leader|leaders|front|point)|roles|places|positions|over))?(?:\s+(?:between|among)\s+(?:the\s+)?(?:two\s+)?(?:robots|spots|them))?"
    r"(?:\s+(?:robots|spots))?(?:\s+(?:each|every|per|after each|after every|at each|at every)\s+(?:time|turn|" + _SEG + r"))?|trading off|keep alternating(?: like that)?|"
    r"one (?:robot )?(?:always )?(?:holds?|holding|keeps?|keeping|covers?|covering|provides?|providing|watch(?:es|ing)?|stays?|staying|stands?|standing|waits?|waiting)"
    r"(?:\s+(?:overwatch|guard|watch|cover|still|position|in place|put|back|behind|stationary))?\s+(?:while|as|when)\s+the other(?:\s+one)?\s+(?:moves?|advances?|bounds?|goes)"
    r"(?:\s+" + _LEN + r")?(?:\s+(?:forward|ahead|on))?|"
    r"(?:one|each) (?:robot )?(?:moving|moves?|advances?|advancing|bounds?|bounding|goes|going)(?:\s+" + _LEN + r")?\s+(?:while|as)\s+the other(?:\s+one)?\s+"
    r"(?:holds?|holding|covers?|covering|waits?|waiting|stays?|staying|stands?|standing|remains?|keeps?)(?:\s+(?:overwatch|still|put|stationary|in place|position|guard|watch))?|"
    r"(?:and\s+)?never (?:move\s+|moving\s+|go\s+|going\s+)?(?:together|at once|simultaneously)|"
    r"while (?:one|the one|one robot|one spot) (?:moves?|advances?|bounds?|goes)\s*,?\s*the other(?:\s+one)?\s+"
    r"(?:holds?|waits?|covers?|stays?|stands?|remains?|watches)(?:\s+(?:overwatch|still|put|stationary|in place|position|guard|watch))?|"
    r"(?:while|as|whilst)\s+the other(?:\s+one|\s+robot|\s+spot)?\s+(?:holds?|waits?|covers?|stays?|stands?|remains?|watches|keeps? watch)"
    r"(?:\s+(?:overwatch|still|put|stationary|in place|position|guard|watch))?|"
    r"(?:with\s+)?(?:each|one) (?:robot )?(?:always\s+)?(?:covering|covers|overwatching|watching|guards|guarding|protects|protecting) (?:while\s+|for\s+)?the other(?:\s+(?:one|moves|advances))?|(?:one|each) after the other|"
    r"(?:each|every) robot waiting for the other to finish its (?:segment|leg|bound|move|step) before moving|"
    r"(?:and\s+)?(?:a|each|one|every) (?:robot|spot) (?:only\s+)?(?:moves?|advances?|goes|bounds?|starts?)(?:\s+only)?\s+(?:once|after|when)\s+the other(?:\s+one|\s+robot)?\s+"
    r"(?:has\s+)?(?:finished|completed|ended|is done with|done with|stopped)(?:\s+(?:its|their|his|her))?(?:\s+(?:last|previous|own))?(?:\s+(?:move|segment|leg|bound|step|hop|turn))?|"
    r"each waits for the other(?:\s*'s)? (?:segment|leg|bound|move|step) to finish|(?:they\s+)?never move at the same time|"
    r"(?:so that\s+|with\s+)?one (?:of them\s+|robot\s+|spot\s+)?(?:is\s+|stays\s+|remains\s+)?always (?:stationary|still|holding|in place|static|halted|stopped|at rest)|"
    r"(?:then|and)\s+the other(?:\s+one)?\s+(?:moves?|advances?|goes|bounds?|pass(?:es)?|overtakes?|leapfrogs?|(?:leaps|jumps|moves|goes) past)"
    r"(?:\s+(?:it|them|the first(?:\s+one)?))?(?:\s+by)?(?:\s+" + _LEN + r")?|stops)"
    r"(?:\s+(?:between|among|for)\s+(?:the\s+)?(?:two\s+|both\s+)?(?:robots|spots|agents))?"
)
_FILLER = (r"(?:the two of them|both of them|please|perform|do|carry out|conduct|execute|run|make|use|using|we need to|need to|needs to|have to|has to|should|must|will|can|shall|are to|let|make|have|get|then|and|so|with|by|"
           r"(?:both|the two|the|all|two|our|my|these|those)?\s*(?:robots?|spots?|agents?|team|them|they)(?:\s+together)?|forward|ahead|onwards?|"
           r"total|in total|overall|like that|each other|one another|each|the|a|an|of|in|at|to|it|its|is|are|be|like|(?:the\s+)?pair|duo|both of them|"
           r"along|on|onwards?|all|way|over|up|down|by|for|between|among|amongst|(?:a\s+)?(?:total\s+)?distance(?:\s+of)?|long|time|each time|every time|"
           r"down ?range|downrange|movements?|the two of them|(?:after that|after this|then)(?=\s+(?:you|they|the|both|spot|robot))|"
           r"in (?:its|their|his|her) own lanes?|(?:its|their) own lanes?)")


@dataclass
class Advance:
    """What the instruction said about an advance so far."""

    segment: float | None = None
    total: float | None = None
    lane: bool = False
    alternate: bool = False
    first: str | None = None
    first_said: bool = False  # said outright, not taken from who was named moving first
    movers_said: list[str] = field(default_factory=list)
    said: bool = False  # an advance verb or a segment was read
    count: int | None = None  # "in four bounds per robot": how many legs each robot makes
    legs: int | None = None  # "eight bounds in total": how many legs all robots make together
    independent: bool = False  # "no alternation", "without waiting for the other": said outright
    fraction: float | None = None  # "half the lane", "by thirds" (with the count): the part of the lane
    staying: list[str] = field(default_factory=list)  # robots said not to move ("spot_a stays where it is")
    only: list[str] = field(default_factory=list)  # "Only spot_b: ...": the robots that advance
    unread: list[tuple[str, str]] = field(default_factory=list)
    #: the sentences that said it (the span to report when something is missing)
    sentences: list[str] = field(default_factory=list)


def _num(text: str) -> float:
    return float(text) if re.match(r"\d", text) else float(_NUM_WORDS[text])


def _centimetres(m: re.Match[str]) -> str:
    return f"{float(m.group(1)) / 100:g} m"


def _normal(text: str) -> str:
    # centimetres as metres: "300 cm per bound" is 3 m
    text = re.sub(r"\b(\d+(?:\.\d+)?)\s*-?\s*(?:cm|centimet(?:er|re)s?)\b", _centimetres, text, flags=re.I)
    text = re.sub(r"(\d)(m|meters?|metres?)\b", r"\1 \2", text, flags=re.I)
    return re.sub(r"\b(\d+|" + "|".join(_NUM_WORDS) + r")\s*-\s*(m|meters?|metres?)\b", r"\1 \2", text, flags=re.I)


def is_advance(instruction: str) -> bool:
    """Does the instruction ask for an advance (a segment length, or an advance verb with a lane)?"""
    w = Words.of(_normal(instruction))
    segment = any(w.find(p) for p in _segment_patterns())
    verb, lane, alternate = bool(w.find(_VERB)), bool(w.find(_LANE) or w.find(_LEN)), bool(w.find(_ALTERNATE))
    named = bool(w.find(r"leap-?frog\w*|bound\w*|advanc\w*|overwatch|alternat\w*"))
    if w.find(r"(?:advances|moves|goes|bounds|hops|steps)\s+" + _LEN) and ((verb and (lane or alternate)) or len(w.find(_LEN)) > 1):
        return True  # "spot_b moves 4 m, then spot_a moves 4 m; repeat until the end of the lane"
    return segment or (verb and (lane or alternate) and named) or (verb and lane and alternate)


def _segment_patterns() -> tuple[str, ...]:
    return (
        _LEN + r"\s+(?:each|every|per|a)\s+turn",
        r"(?:in\s+)?(?:" + _SEG + r")\s+of\s+" + _LEN,
        r"(?:in\s+)?" + _LEN + r"\s+(?:long\s+)?" + _SEG,
        _LEN + r"\s+(?:each|every|per|a|for each)\s+" + _SEG,
        _LEN + r"\s+(?:at a time|per\s+(?:" + _SEG + r"|move|robot|turn)|(?:each|apiece)(?:\s+time|\s+(?:per|a|each|every)\s+(?:" + _SEG + r"|move|turn))?|a go)",
        r"every\s+" + _LEN,
        r"(?:bound|hop|leap|jump|step)(?:s|ed|ing)?\s+(?:forward\s+|ahead\s+|on\s+)?by\s+" + _LEN,
        r"(?:each|every)\s+" + _SEG + r"\s+(?:(?:is|being|of|will be|should be)\s+)?" + _LEN + r"(?:\s+long)?",
        r"(?:the\s+)?" + _SEG + r"\s+(?:are|is|will be|should be|must be)\s+" + _LEN + r"(?:\s+(?:long|each|apiece))?",
        r"(?:the\s+)?(?:segment|step|leg|bound|hop)\s+(?:length|size)\s*(?:of|is|=|:)?\s*" + _LEN,
        _LEN + r"\s+(?:segment|step|leg|bound|hop)\s+(?:length|size)",
        r"(?:one|each|it|the other(?:\s+one)?)\s+(?:robot\s+)?(?:advances?|moves?|goes|bounds?|steps?|hops?)\s+" + _LEN,
        _LEN + r"\s+(?:each|every|per|a|for each)\s+" + _SEG,
        r"(?:alternating|switching|swapping|trading off|changing)(?:\s+(?:the\s+)?(?:robots?|spots?|the lead|leader|roles))?\s+every\s+" + _LEN,
    )


def read_sentence(st: ParseState, spec: Advance, text: str, robots: list[tuple[str, str]]) -> bool:
    """Read one sentence of an advance instruction into `spec`; False when it says nothing about
    the advance (it is then read as usual)."""
    w = Words.of(_normal(text))
    cue = _independence(spec, w)
    cue = _who_moves(st, spec, w, robots) or cue
    cue = _landmarks(st, spec, w) or cue
    for a, b, m in w.find(r"in\s+" + _NUM + r"\s+(?:equal\s+|alternating\s+|alternate\s+|successive\s+)?" + _SEG + r"\s+(?:per|for each|each)\s+(?:robot|spot)|in\s+" + _NUM + r"\s+equal\s+" + _SEG, free=True):
        spec.count = int(_num(m.group(1) or m.group(2)))  # "in four bounds per robot": the distance in four
        spec.alternate = spec.alternate or "alternat" in m.group(0)
        w.use(a, b)
        cue = True
    for a, b, m in w.find(_ALTERNATE, free=True):
        w.use(a, b)
        spec.alternate = True
        cue = True
        said = next((g for g in m.groups() if g), None)  # "one advances 3 m while the other holds"
        if said is not None and spec.segment is None:
            spec.segment = _num(said)
    # a count of legs: "each robot should make four 3 m bounds", "eight bounds in total, 3 m each"
    for a, b, m in w.find(_COUNT + r"\s+(?:" + _LEN + r"\s+)?" + _SEG + r"(?:\s+(?:in total|total|overall|altogether))?", free=True):
        n, said = int(_num(m.group(1))), w.source(a, b)
        if m.group(2):
            seg = _num(m.group(2))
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
    for a, b, m in w.find(r"(?:for\s+|over\s+|with\s+)?(?:a\s+|the\s+)?total\s+(?:advance|distance|length|travel|progress|run)?\s*(?:of\s+)?" + _LEN
                          + r"|(?:until|till)\s+(?:the\s+team|the\s+pair|the\s+robots|both(?:\s+robots|\s+of\s+them)?|they|you|we|each(?:\s+robot)?|you've|they've|we've|you're|they're|we're)"
                          r"(?:\s+(?:both|each|all))?\s+(?:(?:(?:has|have|had)\s+)?(?:advanced|covered|gone|moved|travell?ed|made|done)|"
                          r"(?:are|is|get|gets|reach|reaches)(?:\s+(?:both|each|all))?(?:\s+at)?)?\s*" + _LEN + r"(?:\s+(?:down|along|up)\s+(?:the|their|its)\s+(?:lanes?|corridors?|routes?|paths?|tracks?))?", free=True):
        _said_total(spec, _num(m.group(1) or m.group(2)), w.source(a, b))
        w.use(a, b)
        cue = True
    for pattern in _segment_patterns():
        for a, b, m in w.find(pattern, free=True):
            seg = _num(next(g for g in m.groups() if g))
            if spec.segment is not None and spec.segment != seg:
                # two segment lengths: never let the later one win in silence
                spec.unread.append((w.source(a, b), f"two segment lengths were said ({spec.segment:g} m and {seg:g} m)"))
            spec.segment = seg
            w.use(a, b)
            cue = True
    # who goes first, said outright ("Start with Spot B", "let robot B lead", "The first bound is Spot A's")
    for pat, rid in robots:
        for a, b, _m in w.find(r"(?:start(?:ing)?\s+with|begin(?:ning)?\s+with|led by|open(?:ing)?\s+with|the first (?:" + _SEG + r"|turn|move|one|go) (?:is|goes to|belongs to|will be|should be)"
                              r")\s+(?:" + pat + r")(?:\s*'s)?|(?:" + pat + r")\s*,?\s*(?:you've got|you have|you get|you take|you make|gets|has|takes|makes) the (?:first|opening|initial)(?:\s+(?:" + _SEG + r"|turn|move|go))?|"
                              r"(?:let\s+|have\s+)?(?:" + pat + r")\s+(?:(?:should|will|must|can|shall|is to|has to|gets to)\s+)?(?:leads?(?:\s+off)?|leading(?:\s+off)?|"
                              r"(?:[a-z]+(?:s|ing)\s+|go\s+|move\s+)?first|starts|starting|start|begins|begin|go(?:es)? ahead first|"
                              r"(?:takes?|taking|makes?|making|does|doing) the (?:first|lead|opening|initial)(?:\s+(?:" + _SEG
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
        for a, b, m in w.find(r"(?:then|and)?\s*(?:" + pat + r")(?:\s+(?:advances?|moves?|goes|bounds?|hops?|steps?)(?:\s+(?:forward|ahead|on|up))?(?:\s+" + _LEN
                              + r")?(?:\s+and holds)?)?", free=True):
            movers.append((a, b, m, rid))
    # ... and by the capital letter its id ends in: "A moves 3 m, then B moves 3 m, then A again"
    for letter, rid in letters.items():
        for a, b, m in w.find(r"(?:then|and)?\s*" + letter + r"(?:\s+(?:advances?|moves?|goes|bounds?|hops?|steps?)(?:\s+" + _LEN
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
        if m.group(1) and spec.segment is not None and _num(m.group(1)) != spec.segment:
            spec.unread.append((w.source(a, b), f"two segment lengths were said ({spec.segment:g} m and {_num(m.group(1)):g} m)"))
        if m.group(1) and spec.segment is None:
            spec.segment = _num(m.group(1))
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
    for a, b, m in w.find(r"(?:(?:down|along|up|over|across|through|for|by)\s+)?(?:a total of\s+|the\s+(?:full\s+|whole\s+|entire\s+)?|another\s+)?" + _LEN
                          + r"(?:\s+(?:in total|total|overall|forward|ahead|long))?(?:\s+(?:lane|corridor|route|path|track))?", free=True):
        _said_total(spec, _num(m.group(1)), w.source(a, b))
        w.use(a, b)
        cue = True
    for a, b, _m in w.find(_LANE, free=True):
        spec.lane = True
        w.use(a, b)
        cue = True
    if any(re.fullmatch(r"bound(?:s|ed|ing)?|bounding", t) for t in w.tokens) and not spec.independent:
        spec.alternate = True  # a bound is one robot moving while the other covers it
    verbs = w.find(_VERB, free=True)
    for a, b, _m in verbs:
        w.use(a, b)
    if verbs:
        spec.said = True
        cue = True
    if not cue:
        return False
    spec.sentences.append(text.strip().rstrip(".!?;"))
    spec.said = spec.said or spec.segment is not None
    for a, b, _m in w.find(_FILLER, free=True):
        w.use(a, b)
    w.use_fillers()
    w.use_framing()
    for a, b in w.unread():
        spec.unread.append((w.source(a, b), "not understood in an advance"))
    return True


#: "by thirds", "in halves": the lane in that many legs per robot; "half the lane": that part of it
_PARTS = {"halves": 2, "thirds": 3, "quarters": 4, "fourths": 4, "fifths": 5, "sixths": 6}
_FRACTIONS = {"half": 0.5, "a half": 0.5, "a third": 1 / 3, "one third": 1 / 3, "a quarter": 0.25, "one quarter": 0.25,
              "two thirds": 2 / 3, "three quarters": 0.75}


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


def _who_moves(st: ParseState, spec: Advance, w: Words, robots: list[tuple[str, str]]) -> bool:
    """"Only spot_b: ...", "just spot_a advances", "spot_a stays where it is", "spot_b doesn't move"."""
    found = False
    for pat, rid in robots:
        for a, b, _m in w.find(r"(?:only|just|solely)\s+(?:" + pat + r")(?=\s*(?::|,|$|advances?|moves?|goes|should|will|bounds?))", free=True):
            w.use(a, b)
            spec.only.append(rid)
            found = True
        for a, b, _m in w.find(r"(?:while\s+|and\s+)?(?:" + pat + r")\s+(?:(?:stays?|remains?|waits?|holds?)\s+(?:where it is|put|in place|at (?:its|the) start|behind|still|back|home)|"
                               r"(?:doesn't|does not|won't|will not|should not|shouldn't|must not|never)\s+(?:move|advance|go)|stays?|remains?)(?=\s*(?:,|;|$|\.))", free=True):
            w.use(a, b)
            spec.staying.append(rid)
            found = True
    return found


def _landmarks(st: ParseState, spec: Advance, w: Words) -> bool:
    """Where the advance ends, said as a place: "the 6 m mark", "the 8 m line", "the a_4/b_4 line",
    "half the lane", and the lane in parts: "by thirds"."""
    found = False
    for a, b, m in w.find(r"(?:(?:up\s+)?to|until|till|reach(?:es|ing)?|at)?\s*(?:they\s+reach\s+|you\s+reach\s+)?(?:the\s+)?" + _LEN
                          + r"\s+(?:mark|line|marker|point|waypoint|post|flag|stake)", free=True):
        _said_total(spec, _num(m.group(1)), w.source(a, b))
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
                _said_total(spec, next(iter(reach)), w.source(a, b))
            else:
                spec.unread.append((w.source(a, b), "how far is that from where the robots start?"))
            w.use(a, b)
            found = True
    for a, b, m in w.find(r"(?:in|by)\s+(" + "|".join(_PARTS) + r")", free=True):
        spec.count = _PARTS[m.group(1)]
        spec.fraction = spec.fraction if spec.fraction is not None else 1.0
        w.use(a, b)
        found = True
    for a, b, m in w.find(r"(?:for\s+|down\s+|along\s+|over\s+)?(" + "|".join(sorted(_FRACTIONS, key=len, reverse=True)) + r")\s+(?:of\s+)?(?:the\s+)?(?:way\s+(?:down\s+)?(?:the\s+)?)?"
                          r"(?:lanes?|corridors?|routes?|paths?|tracks?|distance)", free=True):
        if spec.fraction not in (None, 1.0):
            spec.unread.append((w.source(a, b), "two parts of the lane were said"))
        spec.fraction = _FRACTIONS[m.group(1)]
        w.use(a, b)
        found = True
    return found


def _said_total(spec: Advance, total: float, span: str) -> None:
    if spec.total is not None and spec.total != total:
        spec.unread.append((span, f"two distances were said ({spec.total:g} m and {total:g} m)"))
    spec.total = total


def emit(st: ParseState, spec: Advance) -> None:
    """The legs of the advance as operations (and the unread spans of its sentences)."""
    for span, why in spec.unread:
        st.unparsed.append(span)
        st.warnings.append(f"{why}: {span!r}")
    movers = [r for r in st.team.robots if "navigate" in _skills(r.capabilities)]
    span = spec.sentences[0] if spec.sentences else "the advance"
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
    total = spec.total
    if total is None:
        total = lane_length(st, movers, spec.segment)
        if total is None:
            st.unparsed.append(span)
            st.warnings.append(f"how far to advance? say 'advance 12 m' (the team's locations span no lane): {span!r}")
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
    if spec.first is not None:
        movers = sorted(movers, key=lambda r: r.id != spec.first)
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


def robot_patterns(st: ParseState) -> list[tuple[str, str]]:
    """(pattern, robot id) for robot ids as people write them ("spot_a", "Spot A", "spot-a")."""
    out = []
    for r in st.team.robots:
        parts = [p for p in re.split(r"[_\-\s]+", r.id.lower()) if p]
        out.append((r"[-_ ]?".join(re.escape(p) for p in parts), r.id))
        if len(parts) == 2 and len(parts[1]) <= 2:
            # "spot_a" is also "robot A", "unit A", "Spot A"
            out.append((r"(?:robot|unit|spot|agent|rover|dog)[-_ ]?" + re.escape(parts[1]), r.id))
    out.extend(_profile_patterns(st))
    return sorted(out, key=lambda x: -len(x[0]))


def _profile_patterns(st: ParseState) -> list[tuple[str, str]]:
    """(pattern, robot id) for a robot named by what only its profile says: "the left-lane robot",
    "the Spot in the right lane" (profiles "Spot quadruped, left lane" and "..., right lane")."""
    words = {r.id: re.findall(r"[a-z]{3,}", (r.profile or "").lower()) for r in st.team.robots}
    out = []
    for r in st.team.robots:
        mine = words[r.id]
        others = set().union(*(set(ws) for rid, ws in words.items() if rid != r.id)) if len(words) > 1 else set()
        for k, word in enumerate(mine):
            if word in others or any(word in ws for rid, ws in words.items() if rid != r.id):
                continue
            noun = mine[k + 1] if k + 1 < len(mine) and mine[k + 1] in others else None  # "left lane": the word it qualifies
            said = re.escape(word) + (r"(?:[-\s]+" + re.escape(noun) + r")?" if noun else "")
            head = r"(?:robot|spot|one|unit|quadruped|rover|dog)"
            out.append((r"(?:the\s+)?" + said + r"(?:\s+" + head + r")?", r.id))
            out.append((r"(?:the\s+)?" + head + r"\s+(?:in|on|of)\s+the\s+" + said, r.id))
    return out


def read(st: ParseState, instruction: str, sentences: list[str]) -> list[str]:
    """Read the advance of an instruction; returns the sentences that said nothing about it."""
    spec = Advance()
    rest = [s for s in sentences if not read_sentence(st, spec, s, robot_patterns(st))]
    emit(st, spec)
    return rest


def _skills(capabilities: frozenset[str]) -> frozenset[str]:
    from fleet.language.skills import robot_skills

    return robot_skills(capabilities)
