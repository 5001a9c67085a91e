"""The robots of an advance: robot ids as people write them, robots named by their profiles, and
which robots advance."""

from __future__ import annotations

import re

from fleet.language.offline.leapfrog.lexicon import SEG, TYPO_WORDS
from fleet.language.offline.leapfrog.spec import Advance
from fleet.language.offline.state import ParseState
from fleet.language.offline.words import Words


def robot_patterns(st: ParseState) -> list[tuple[str, str]]:
    """(pattern, robot id) for robot ids as people write them ("spot_a", "Spot A", "spot-a")."""
    out = []
    for r in st.team.robots:
        parts = [p for p in re.split(r"[_\-\s]+", r.id.lower()) if p]
        out.append((r"[-_ ]?".join(re.escape(p) for p in parts), r.id))
        if len(parts) == 2 and len(parts[1]) <= 2:
            # "spot_a" is also "robot A", "unit A", "Spot A"
            out.append((r"(?:the\s+)?(?:robot|unit|spot|agent|rover|dog)[-_ ]?" + re.escape(parts[1]), r.id))
        if len(parts) == 2 and parts[1] in _SPELLING:
            # ... and its letter in the spelling alphabet: "Spot Alpha", "Bravo"
            out.append((r"(?:(?:robot|unit|spot|agent|rover|dog)[-_ ]?)?" + _SPELLING[parts[1]], r.id))
    out.extend(_profile_patterns(st))
    return sorted(out, key=lambda x: -len(x[0]))


#: the letters as radio operators spell them
_SPELLING = {"a": "alpha", "b": "bravo", "c": "charlie", "d": "delta", "e": "echo", "f": "foxtrot", "g": "golf", "h": "hotel"}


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
            head = r"(?:robot|spot|one|unit|quadruped|rover|dog|side)"
            out.append((r"(?:the\s+)?" + said + r"(?:\s+" + head + r")?", r.id))
            out.append((r"(?:the\s+)?" + head + r"\s+(?:in|on|of)\s+the\s+" + said, r.id))
            out.append((r"(?:whoever|whichever(?:\s+" + head + r")?)\s+is\s+(?:in|on)\s+the\s+" + said, r.id))
    return out



def apposed(text: str, st: ParseState, robots: list[tuple[str, str]]) -> str:
    """`text` with a robot named twice side by side said once: "the left-lane robot, spot_a, goes
    first", "B (right lane) leads" (the second name only says again which robot the first is)."""
    letters = {rid: letter for letter, rid in id_letters(st).items()}
    for rid in {r for _p, r in robots}:
        names = [p for p, r in robots if r == rid] + ([r"(?-i:" + letters[rid].upper() + r")"] if rid in letters else [])
        name = r"(?:" + "|".join(names) + r")"
        text = re.sub(r"(?<![\w'])(" + name + r")\s*(?:,\s*" + name + r"\s*,|\(\s*" + name + r"\s*\))(?![\w'])", r"\1", text, flags=re.I)
    # the robot addressed after its verb: "Step forward, spot_a, 2 m" is "spot_a step forward 2 m"
    for rid in {r for _p, r in robots}:
        name = r"(?:" + "|".join(p for p, r in robots if r == rid) + r")"
        text = re.sub(r"(?<![\w'])((?:step|move|go|advance|hop|walk|bound)(?:\s+(?:forward|ahead|on|up))?)\s*,\s*(" + name + r")\s*,\s*(?=\d)",
                      r"\2 \1 ", text, flags=re.I)
    return text


def who_moves(st: ParseState, spec: Advance, w: Words, robots: list[tuple[str, str]]) -> bool:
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


def typo_vocabulary(st: ParseState) -> frozenset[str]:
    """The words a misspelt word of an advance may be: the advance's own words, the robot ids' parts
    and the robots' profile words."""
    words = set(TYPO_WORDS)
    for r in st.team.robots:
        words |= {p for p in re.split(r"[_\-\s]+", r.id.lower()) if p.isalpha()}
        words |= set(re.findall(r"[a-z]{3,}", (r.profile or "").lower()))
    return frozenset(words)


def id_letters(st: ParseState) -> dict[str, str]:
    """The capital letter a robot id ends in ("spot_b": "b"), for "B first", "A moves 3 m"."""
    return {r.id.lower().split("_")[-1]: r.id for r in st.team.robots if len(re.split(r"[_\-\s]+", r.id)) == 2
            and len(re.split(r"[_\-\s]+", r.id)[-1]) == 1}


_WHO_STARTS = r"(?:starts?|begins?|commences?|goes first|go first|leads|moves first|move first|is first|comes first)"
_MODAL = r"(?:should|will|must|can|shall|is to|has to|gets to|ought to|needs to|is going to|would|may|to)"
_NOT = (r"(?:should not|shouldn't|must not|mustn't|does not|doesn't|do not|don't|won't|will not|may not|cannot|can't|is not|isn't|"
        r"shall not|is not to|isn't to|ought not to|never|not)")
#: the role of the robot that starts: "the first mover", "the lead", "the one to start"
_ROLE = (r"(?:the\s+|a\s+)?(?:first(?:\s+(?:mover|one|robot|spot|unit|to (?:go|move|start|bound|advance|leave)))?|lead(?:er)?|starter|opener|"
         r"one (?:to start|to go first|to move first|to lead|to begin|to kick off|who starts|that starts|who goes first|that goes first|who leads|"
         r"that leads|starting|going first|moving first|leading))")
#: what the robot that starts does: "leads off", "moves first", "takes the first bound", "is the first mover"
_STARTS = (r"(?:leads?|leading)(?:\s+(?:off|the way|out))?|(?:is\s+|goes\s+)?up first|(?:[a-z]+(?:s|ing)\s+(?:off\s+|out\s+|away\s+)?|go\s+|went\s+|moved\s+|led\s+|move\s+|make\s+|start\s+|begin\s+|advance\s+|step\s+|walk\s+|hop\s+|set\s+off\s+|sets\s+off\s+)?first|starts?(?:\s+(?:it\s+|things\s+)?off)?|starting(?:\s+(?:it\s+|things\s+)?off)?|"
           r"begins?|beginning|commences?|commencing|initiates?|initiating|at the front|at the head|go(?:es)? ahead first|kick(?:s|ing)? (?:off|things off|it off)|opens?(?:\s+up)?|opening|in front|up front|in the lead|on point|takes? point|"
           r"(?:takes?|taking|makes?|making|does|doing|gets?|getting|has|have|having) the (?:first|lead|opening|initial)(?:\s+(?:SEG|turn|move|go))?|"
           r"(?:is|as|being|be|will be|should be)\s+" + _ROLE)
#: what the robot that does not start is not: "start", "go first", "be the one to start", "take the first bound"
_STARTS_NOT = (r"(?:be\s+)?" + _ROLE + r"|start|begin|lead(?:\s+off)?|kick off|open|go first|move first|bound first|advance first|"
               r"(?:take|make|do|get|have) the (?:first|lead|opening|initial)(?:\s+(?:SEG|turn|move|go))?")
#: a robot said moving after it: "first is spot_a" is who starts, "first, spot_a advances 3 m" is a list of moves
_NOT_MOVING = r"(?!\s*(?:'s\s+)?(?:advances?|moves?|goes|go|bounds?|hops?|steps?|leaps?|jumps?|walks?|drives?|travels?|covers?|heads?|then)\b)"


#: who starts, as a question: "who starts", "which one goes first", "whichever robot leads", "the starting robot"
_WHO = (r"(?:who|which(?:\s+(?:one|robot|spot|unit))?|whichever(?:\s+(?:one|robot|spot|unit))?)(?:\s+of (?:them|the two|the robots))?(?:\s+(?:you|we)\s+(?:like|want|choose|prefer|pick))?")
_GOES_FIRST = (r"(?:(?:" + _MODAL + r"|gets to)\s+)?(?:starts?|begins?|commences?|leads?(?:\s+off)?|kicks? off|goes first|go first|goes ahead first|moves first|move first|"
               r"is first|be first|comes first|starting|going first|moving first|(?:takes?|makes?|gets?) the first (?:SEG|turn|move|go)|"
               r"(?:jumps?|hops?|leaps?|bounds?|steps?|advances?)\s+first)")
_STARTER = (r"(?:the\s+)?(?:(?:starting|lead|leading|first|opening|initial)\s+(?:robot|spot|unit|mover|one)|starter|leader|first mover|first move|first turn|start|"
            r"start(?:ing)? order|order of (?:start|starting|the robots)|first (?:SEG))")
_WHICH = r"(?:" + _WHO + r"\s+" + _GOES_FIRST + r"|" + _STARTER + r")"
#: what leaves it open, said before it: "I don't care", "nobody minds", "it doesn't matter", "no preference on", "you pick"
_OPEN_BEFORE = (r"(?:(?:i|we|you|they)\s+)?(?:really\s+|honestly\s+)?(?:don't|do not|doesn't|does not|won't|wouldn't)\s+(?:really\s+|much\s+)?(?:care|mind)(?:\s+(?:about|on|as to))?|"
                r"(?:nobody|no one|no-one)\s+(?:really\s+)?(?:cares|minds)(?:\s+(?:about|on))?|"
                # "it doesn't matter", "don't matter none" (the double negative of speech is no second negation)
                r"(?:it\s+)?(?:doesn't|does not|don't|won't|will not|wouldn't)\s+(?:really\s+)?matter(?:\s+(?:none|at all|much|one bit))?|"
                r"(?:it\s+)?makes no difference|no matter|regardless of|(?:without|not)\s+(?:caring|minding|worrying|fussing)(?:\s+(?:about|over|as to))?|"
                r"(?:there is\s+|there's\s+|with\s+|(?:i|we)\s+have\s+)?no\s+(?:preference|constraint|requirement|rule|restriction)s?(?:\s+(?:on|about|for|as to|regarding|over|of))?|"
                r"(?:you|we|they)\s+(?:can\s+|may\s+|could\s+)?(?:pick|choose|decide|select)|(?:i'm|i am|we're|we are)\s+(?:not (?:fussed|bothered|picky)|easy|indifferent|flexible)(?:\s+(?:about|on|as to))?|"
                r"(?:it's\s+|it is\s+)?(?:up to you|your call|your choice)")
#: ... or after it: "whichever robot starts is fine", "starting robot unconstrained", "who goes first: either"
_OPEN_AFTER = (r"(?:\s*(?::|=|-)\s*(?:\(\s*)?|(?:\s+,)?\s+(?:is|can be|may be|will be|is left)\s+|\s+)(?:(?:totally|entirely|completely|really|quite)\s+)?"
               r"(?:fine|ok|okay|alright|all right|free|open|flexible|up to you|your call|your choice|unconstrained|unspecified|not specified|not fixed|arbitrary|"
               r"not important|unimportant|irrelevant|not relevant|of no importance|not a concern|no concern|(?:doesn't|does not|won't) matter|"
               r"either way|any|either|either one|any robot|whichever|no preference|you choose|your pick|"
               # "is left to the operators": the people running the trial choose, the instruction asks for no robot
               r"(?:up\s+)?to\s+(?:you|the\s+(?:operators?|crew|team|field team|controllers?|handlers?|people on site)))(?=\s*(?:,|;|\.|\)|$))")
_OPEN_START = (# "begin with whichever is ready": the one the run finds ready, no robot asked for
               r"(?:start(?:ing)?|begin(?:ning)?)\s+with\s+whichever(?:\s+(?:one|robot|spot))?\s+is\s+(?:ready|free|available)(?:\s+first)?|"
               r"(?:" + _OPEN_BEFORE + r")\s+" + _WHICH + r"|" + _WHICH + _OPEN_AFTER + r"|"
               # "who will start, you decide": the question, then who answers it
               + _WHICH + r"\s*[,:;-]?\s*(?:you|the crew|the operators?)\s+(?:decide|choose|pick|can decide|can choose|can pick)(?=\s*(?:,|;|\.|$))|"
               r"(?:either|any|whichever)(?:\s+(?:robot|spot|one|of them|of the two|platform|unit))?(?:\s+(?:you|we)\s+(?:like|want|choose|prefer|pick))?\s+"
               r"(?:can|may|could|is free to|is allowed to|gets to)\s+(?:start|begin|lead|go first|move first|be first|kick off|(?:take|make|have|do) the (?:first|opening) (?:SEG|turn|move|go))|"
               r"(?:start(?:ing)?|begin(?:ning)?)\s+(?:with\s+)?(?:whichever|either|any)(?:\s+(?:robot|one|spot|of them))?(?:\s+(?:you|we)\s+(?:like|want|prefer|choose|pick))?|"
               r"(?:whichever|either|any)(?:\s+(?:robot|spot|one|of them))?\s+(?:" + _WHO_STARTS + r")(?=\s*$)|either (?:way|one) is fine|"
               # "whichever one wants to go first can", "whichever you reckon should start": the choice left to the robots or the crew
               r"whichever(?:\s+(?:one|robot|spot|unit))?(?:\s+(?:you|we)\s+[a-z]+)?\s+(?:wants to|likes to|is ready to|should|can|may)\s+"
               r"(?:go|move|start|lead|begin)(?:\s+first)?(?:\s+(?:can|may|is fine|does))?(?=\s*(?:,|;|$))|"
               # "with whichever robot first"
               r"(?:with\s+)?(?:whichever|either|any)(?:\s+(?:robot|one|spot|of them))?\s+(?:first|starting|leading|in front)(?=\s*(?:,|;|$))|"
               # "it's fine if either one starts", "it's OK for either robot to go first"
               r"(?:it's|it is|that's|that is)\s+(?:fine|ok|okay|alright|all right)\s+(?:if|for)\s+(?:either|any|whichever)(?:\s+(?:one|robot|spot|of them))?\s+(?:to\s+)?"
               r"(?:starts?|begin|begins|leads?|goes first|go first|moves first|move first|kicks? off)")


#: a sentence that takes back what an earlier one said: "Correction: spot_b begins"
_CORRECTION = r"^(?:correction|i mean|scratch that|actually|rather)\s*[:,;-]?"


def read_first(st: ParseState, spec: Advance, w: Words, robots: list[tuple[str, str]]) -> bool:
    """Which robot starts (`_read_first`); a sentence that opens with a correction and names a
    robot to start replaces the robot an earlier sentence named."""
    marker = w.find(_CORRECTION, free=True)
    if not marker or not spec.first_said:
        return _read_first(st, spec, w, robots)
    earlier = (spec.first, spec.first_said)
    spec.first, spec.first_said = None, False
    found = _read_first(st, spec, w, robots)
    if spec.first_said:
        w.use(marker[0][0], marker[0][1])
        st.warnings.append(f"{spec.first} goes first, as corrected (not {earlier[0]})")
    else:
        spec.first, spec.first_said = earlier
    return found


def _read_first(st: ParseState, spec: Advance, w: Words, robots: list[tuple[str, str]]) -> bool:
    """Which robot starts, said outright: "Start with Spot B", "let robot B lead off", "The first
    bound is Spot A's", "first mover spot_b", "spot_b should not be the one to start" (the other
    one), "the robot in the left lane goes first", "spot_a going second", "B first"; and "either
    robot can start" (none)."""
    found = False
    seg = SEG
    starts, starts_not = _STARTS.replace("SEG", seg), _STARTS_NOT.replace("SEG", seg)
    named = [(pat, rid, False) for pat, rid in robots] + [(letter, rid, True) for letter, rid in id_letters(st).items()]
    for pat, rid, letter in named:
        p = r"(?:" + pat + r")"
        for a, b, _m in w.find(r"(?:let\s+|have\s+)?" + p + r"\s*,?\s*(?:(?:should|must|will|can|may|shall|is)\s+)?" + _NOT + r"\s+(?:(?:allowed|permitted|supposed|meant)\s+to\s+)?(?:" + starts_not + r")|"
                               # "spot_b first, not spot_a", "not spot_a but spot_b"
                               r"(?<=,\s)not\s+" + p + r"(?=\s*(?:,|;|$))|^not\s+" + p + r"(?=\s+but\b)|(?<=\s)not\s+" + p + r"(?=\s+but\b)|"
                               r"without\s+" + p + r"\s+(?:going|moving|bounding|starting|leading)(?:\s+first)?|"
                               r"(?:don't|do not|never|not)\s+(?:(?:start(?:ing)?|begin(?:ning)?|open(?:ing)?|kick(?:ing)? off|lead(?:ing)? off)\s+(?:with|from|on|in)\s+" + p + r"|(?:let|have)\s+" + p + r"\s+(?:" + starts_not + r"))|"
                               r"(?:the\s+)?first(?:\s+(?:" + seg + r"|turn|move|mover|one|robot|go))?\s+(?:is not|isn't|should not be|shouldn't be|must not be|won't be)\s+" + p + r"(?:\s*'s)?",
                               free=True):
            if letter and not _capital(w, a, b, pat):
                continue
            if rid not in spec.not_first:
                spec.not_first.append(rid)
            w.use(a, b)
            found = True
    # one robot before or after the other: "robot B should go before robot A", "spot_b goes after spot_a"
    for pat, rid, letter in named:
        for pat2, rid2, letter2 in named:
            if rid2 == rid:
                continue
            # ... and "spot_b must wait for spot_a to move first", "spot_b only moves after spot_a has moved"
            for a, b, m in w.find(r"(?:" + pat + r")\s+(?:only\s+)?(?:" + _MODAL + r"\s+)?(?:only\s+)?(?:(?:goes|go|going|moves?|moving|bounds?|bounding|hops?|hopping|steps?|stepping|advances?|advancing|starts?|starting|leaves?|leaving|is|comes?|coming)\s+)?(?:(?:each time|every time|always|only)\s+)?"
                                  r"(before|ahead of|in front of|after|behind|waits?\s+for|waiting\s+for|wait\s+for|(?:once|when|as soon as)(?=\s+(?:" + pat2 + r")\s+(?:has|have)\b))\s+(?:" + pat2 + r")"
                                  r"(?:\s+(?:has\s+|to\s+)?(?:moved|gone|bounded|advanced|started|stopped|finished|arrived|move|go|bound|advance|start|hop|hopped))?(?:\s+(?:first|each time|every time|always|does))?|"
                                  # "after spot_b moves, spot_a moves": the one said after "after" leads
                                  r"(?:only\s+)?(after|once|when)\s+(?:" + pat2 + r")\s+(?:has\s+)?(?:moved|moves|gone|goes|bounded|bounds|advanced|advances|hopped|hops|stopped|stops|finished)"
                                  r"(?:\s+(?:its|a)\s+(?:" + SEG + r"|turn|move))?\s*,\s*(?:" + pat + r")\s+(?:" + _MODAL + r"\s+)?(?:moves?|goes|go|advances?|bounds?|hops?|steps?|follows?)", free=True):
                # (the other robot's letter anywhere after the first's: "Spot B only starts once A has arrived")
                if (letter and not _capital(w, a, a + 2, pat)) or (letter2 and not _capital(w, a + 1, b, pat2)):
                    continue
                lead = rid if m.group(1) in ("before", "ahead of", "in front of") else rid2
                if m.group(2) and (letter or letter2):
                    continue  # a capital letter in a fronted clause is left to the letters' own readers
                if spec.first_said and spec.first != lead:
                    spec.unread.append((w.source(a, b), f"two robots are said to go first ({spec.first} and {lead})"))
                spec.first, spec.first_said = lead, True
                w.use(a, b)
                found = True
    # what the robot does first ("spot_b moves first"), before "first" is read as a role ("first: spot_a")
    said_as = (lambda p: r"(?:with\s+)?" + p + r"\s*,?\s*(?:you've got|you have|you get|you take|you make) the (?:first|opening|initial|lead)(?:\s+(?:" + seg + r"|turn|move|go))?|"
               r"(?:let\s+|letting\s+|have\s+|having\s+|with\s+)?" + p + r"(?:\s*,\s*(?:you're|you are|you))?\s+(?:" + _MODAL + r"\s+)?(?:always\s+)?(?:" + starts + r")|" + p + r"\s+as\s+" + _ROLE,
               lambda p: r"(?:start(?:ing)?|begin(?:ning)?|open(?:ing)?|kick(?:ing)?\s+off|lead(?:ing)?\s+off)\s+(?:with|from|on|in)\s+" + p + r"(?:\s*'s)?|led by\s+" + p + r"|"
               # "start robot A", "first go robot B": the preposition or the order of words left out
               r"(?:start|begin|first go|first move|first goes|first moves)\s+" + p + r"(?=\s*(?:,|;|$))|"
               r"(?:the\s+)?(?:first|opening|initial)(?:\s+(?:" + seg + r"|turn|move|mover|one|robot|spot|unit|go|up|off))?(?:\s+to\s+(?:go|move|start|bound|advance|leave))?"
               r"\s*(?:(?:is|goes to|belongs to|will be|should be|must be|shall be|being|is for|is by|for|by|:|=)\s*)?" + p + r"(?:\s*'s)?" + _NOT_MOVING + r"|"
               # "Lead: spot_b", "the starter is Spot A", "Leader = B"
               r"(?:the\s+)?(?:lead(?:er)?|starter|opener|starting|opening|leading)(?:\s+(?:robot|spot|unit|mover|one))?\s*(?::|=|-|is|will be|should be)\s*" + p + _NOT_MOVING)
    for form in said_as:
        for pat, rid, letter in named:
            for a, b, _m in w.find(form(r"(?:" + pat + r")"), free=True):
                if letter and not _capital(w, a, b, pat):
                    continue
                if spec.first_said and spec.first != rid:
                    spec.unread.append((w.source(a, b), f"two robots are said to go first ({spec.first} and {rid})"))
                spec.first, spec.first_said = rid, True
                w.use(a, b)
                found = True
    # "spot_a does the odd bounds, spot_b the even ones": the odd ones are the first robot's
    for pat, rid, letter in named:
        for a, b, m in w.find(r"(?:" + pat + r")\s+(?:(?:does|takes|makes|gets|has|is|moves on|goes on)\s+)?(?:the\s+|all\s+)?(odd|even)(?:-numbered)?\s+(?:ones|" + seg + r"|turns|moves|legs)", free=True):
            if letter and not _capital(w, a, b, pat):
                continue
            if m.group(1) == "odd":
                if spec.first_said and spec.first != rid:
                    spec.unread.append((w.source(a, b), f"two robots are said to go first ({spec.first} and {rid})"))
                spec.first, spec.first_said = rid, True
            elif rid not in spec.second:
                spec.second.append(rid)
            spec.alternate = True
            w.use(a, b)
            found = True
    # the bounds numbered: "Bound 1: spot_a", "the second hop goes to spot_b"
    for pat, rid, letter in named:
        for a, b, m in w.find(r"(?:the\s+)?(?:(?:" + seg + r"|turn|move)\s+(?:no\.?\s*|number\s+|#\s*)?(1|one|2|two)|(first|second)\s+(?:" + seg + r"|turn|move))"
                              r"\s*(?::|=|-|goes to|is for|is by|is|by|for|belongs to)\s*(?:" + pat + r")(?:\s*'s)?" + _NOT_MOVING, free=True):
            if letter and not _capital(w, a, b, pat):
                continue
            if (m.group(1) or m.group(2)) in ("1", "one", "first"):
                if spec.first_said and spec.first != rid:
                    spec.unread.append((w.source(a, b), f"two robots are said to go first ({spec.first} and {rid})"))
                spec.first, spec.first_said = rid, True
            elif rid not in spec.second:
                spec.second.append(rid)
            w.use(a, b)
            found = True
    # "either robot can start", "I don't care who starts", "starting robot: any": no robot is asked to go first
    for a, b, _m in w.find(_OPEN_START.replace("SEG", seg), free=True):
        w.use(a, b)
        found = True
    # "Who goes first, is irrelevant": the question before a comma, its indifference a clause a
    # reader of remarks already took
    which = _WHICH.replace("SEG", seg)
    for a, b, _m in w.find(which, free=True):
        end = next((i for i in range(b + 1, len(w.tokens)) if w.tokens[i] in (",", ";")), len(w.tokens))
        if w.tokens[b:b + 1] == [","] and all(w.used[b + 1:end]) and re.fullmatch(_OPEN_AFTER, " " + w.joined(b + 1, end)):
            w.use(a, b + 1)
            found = True
    # the robot said to go second: "with spot_b moving first and spot_a following"
    for pat, rid, letter in named:
        for a, b, _m in w.find(r"(?:and\s+)?(?:" + pat + r")(?:\s*,\s*you)?\s+(?:(?:" + _MODAL + r")\s+)?(?:following|follows|follow|goes second|go second|moves second|going second|moving second|second|is second|goes next|moves next|next(?=\s*(?:,|;|$))|last|goes last|moves last|is last)", free=True):
            if letter and not _capital(w, a, b, pat):
                continue
            if rid not in spec.second:
                spec.second.append(rid)
            w.use(a, b)
            found = True
    return found


def _capital(w: Words, a: int, b: int, letter: str) -> bool:
    """Is the robot's letter in tokens a..b-1 written as a capital ("B first"; "a first move" is an article)?
    A letter that is no word of its own counts in lower case too as the subject of a move ("b goes
    first"; "stop b first" is left unread)."""
    return any(w.tokens[k] == letter and (w.source(k, k + 1).isupper() or (
        letter not in ("a", "i", "o") and w.tokens[k + 1:k + 2] in (["goes"], ["moves"], ["starts"], ["leads"], ["advances"], ["bounds"], ["hops"])))
        for k in range(a, b))


def first_of(spec: Advance, robots: list[str]) -> tuple[str | None, str | None]:
    """The robot that starts, from what was said of it (`robots`: the robots that advance), and why
    none can be chosen when what was said does not settle it."""
    first = spec.first
    ruled_out = set(spec.not_first) | set(spec.second)
    if first is not None and first in ruled_out:
        return None, f"{first} is said to go first and not to"
    if ruled_out and (first is None or not spec.first_said):
        left = [r for r in robots if r not in ruled_out]
        if len(left) != 1:
            return None, "which robot goes first?"
        if first is not None and first != left[0]:
            return None, f"{first} is said to go first and not to"
        first = left[0]
    return first, None
