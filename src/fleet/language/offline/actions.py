"""One clause -> its action: ordering and framing openers, passive and nominal forms, the verb
look-up, typo correction, and the dispatch to the readers of each kind of action. No clause is
silently dropped: one that changes nothing is an unparsed span."""

from __future__ import annotations

import re

from fleet.language.offline.constraints import clause_constraint
from fleet.language.offline.inspection import inspect, navigate, report
from fleet.language.offline.lexicon import (
    DETERMINERS,
    FILLERS,
    FRAMING,
    NUMBERS,
    ORDER_AFTER,
    ORDER_FIRST,
    PHRASAL,
    POWER_VERBS,
    PRONOUNS,
    ROOMS,
    VERB_FORMS,
    VERBS,
)
from fleet.language.offline.moves import leave, move
from fleet.language.offline.object_states import state_change
from fleet.language.offline.phrases import objects, place
from fleet.language.offline.state import ParseState
from fleet.language.offline.text import FINITE, PREP, SPEAKER, only_connectives, relative_source, strip_prefix
from fleet.language.offline.typos import CORRECTABLE_EXTRA, correct_typos


def clause(st: ParseState, text: str) -> None:
    """One clause, never silently dropped: a clause that changes nothing (no task, no change to
    an earlier one, nothing pending, no constraint, no warning) and is more than ordering
    words is an unparsed span."""
    before = st.signature()
    n_ops = len(st.ops)
    next_before = [op.next_to for op in st.ops]
    refined = st.refinements
    st.clause_text = ""
    clause_typos(st, text)
    if st.signature() == before and not only_connectives(text):
        st.unparsed.append(text)
        st.warnings.append(f"no task understood in {text!r}")
        return
    _audit(st, text, n_ops, next_before, st.refinements > refined)


#: words that change what a clause means and that the household readers use only in the
#: constructions they know; found anywhere else in a clause that gave tasks, they are reported
_NEGATION_CUE = re.compile(r"\b(?:not|never|no|without|avoid|except|unless)\b|n't\b")
_ORDER_CUE = re.compile(r"\b(?:before|after|then|until|till|once|whenever|afterwards?|subsequently|finally|lastly|firstly|beforehand|"
                        r"(?<!the )(?<!a )(?<!an )(?<!this )(?<!that )(?<!my )(?<!its )(?:first|last))\b")
_CAPACITY_CUE = re.compile(r"\b(?:only one|at a time|at once|simultaneously|concurrently|at the same (?:time|moment)|no two|one after the other|in parallel)\b")
_NEXT_CUE = re.compile(r"\b(?:next to|beside|besides|near|nearby(?=\s*(?:$|,|and\b|on\b|in\b|at\b))|close to|close by|adjacent|alongside|side by side|together|each other)\b")


def _audit(st: ParseState, text: str, n_ops: int, next_before: list[str | None], refined: bool) -> None:
    """A clause that gave tasks but holds a negation, an ordering or capacity word no reader
    used, or a next-to its moves do not carry, is reported (from that word to the clause's end)."""
    low = st.clause_text
    if not low:
        return
    gave = len(st.ops) > n_ops or any(op.next_to != nb for op, nb in zip(st.ops, next_before, strict=False)) or refined
    framing = bool(st.warnings) and st.warnings[-1].startswith(("framing sentence", "no-op kept")) and repr(text) in st.warnings[-1]
    if not gave and not framing:
        return
    found = []
    # a framing statement may deny or date things ("They weren't used", "after dinner"); a
    # placement or capacity said in one is a goal, though
    m = _NEGATION_CUE.search(low)
    if m and gave:
        found.append((m, "a negation was not understood"))
    m = _ORDER_CUE.search(low)
    if m and gave:
        found.append((m, "an ordering word was not understood"))
    m = _CAPACITY_CUE.search(low)
    if m:
        found.append((m, "a constraint was not understood"))
    m = _NEXT_CUE.search(low)
    placed_next = any(op.next_to and (i >= n_ops or op.next_to != next_before[i]) for i, op in enumerate(st.ops))
    confirmed = refined and any(op.next_to for op in st.ops)  # "placing them close by each other" said again
    if m and not (placed_next or confirmed):
        found.append((m, "a next-to was not understood"))
    if not found:
        return
    m, why = min(found, key=lambda f: f[0].start())
    at = text.lower().find(m.group(0))
    span = text[at:].strip(" ,") if at >= 0 else low[m.start():]
    st.unparsed.append(span)
    st.warnings.append(f"{why}: {span!r}")


def clause_typos(st: ParseState, text: str) -> None:
    """One clause; when it yields nothing, once more with misspelt words corrected ("Talke the
    toy" -> "take"), each correction reported as a warning."""
    n_ops, n_un, n_warn = len(st.ops), len(st.unparsed), len(st.warnings)
    clause_once(st, text)
    if len(st.ops) > n_ops or len(st.unparsed) == n_un:
        return
    fixed, notes = correct_typos(text, vocabulary(st))
    if not notes:
        return
    first_unparsed, first_warnings = st.unparsed[n_un:], st.warnings[n_warn:]
    saved = (list(st.pending), st.pending_clause, list(st.last_objects), dict(st.world.where))
    del st.unparsed[n_un:]
    del st.warnings[n_warn:]
    clause_once(st, fixed)
    understood = len(st.ops) > n_ops or st.pending != saved[0]
    if understood and len(st.unparsed) == n_un:
        st.warnings[n_warn:n_warn] = notes
        return
    # the corrected clause is no better: report the clause as written
    del st.ops[n_ops:]
    st.unparsed[n_un:] = first_unparsed
    st.warnings[n_warn:] = first_warnings
    st.pending, st.pending_clause, st.last_objects = saved[0], saved[1], saved[2]
    st.world.where.clear()
    st.world.where.update(saved[3])


def names_anything(st: ParseState, low: str) -> bool:
    """Does the text hold a verb of the lexicon, or name an object, furniture, room or location?"""
    words = re.findall(r"[a-z][a-z'-]*", low)
    if any(w in VERB_FORMS for w in words):
        return True
    # a statement, or an exclamation ("What a day!", "Phew")
    statement = bool(words) and (words[0] in ("i", "we", "you", "it", "it's", "they", "this", "that", "there", "there's", "guests", "everyone", "someone",
                                              "what", "how", "wow", "oh", "ugh", "phew", "thanks", "thank")
                                 or any(w in FINITE for w in words[1:3]))
    if not statement:
        return True  # "empty it", "juggle three torches": an imperative with a verb we do not know

    text = " " + " ".join(words) + " "
    phrases = [*ROOMS, *st.world.furniture_phrases, *st.world.object_phrases,
               *(loc.replace("_", " ") for loc in st.team.location_ids)]
    return any(f" {p} " in text for p in phrases) or bool(re.search(r"\b(?:poi|pois|point|points|robot|robots)\b", low))


def vocabulary(st: ParseState) -> frozenset[str]:
    if st.vocab is None:
        words: set[str] = set(VERB_FORMS) | set(DETERMINERS) | set(PRONOUNS) | set(NUMBERS) | set(CORRECTABLE_EXTRA)
        for phrase in [*ROOMS, *st.world.furniture_phrases, *st.world.object_phrases, *st.team.location_ids]:
            words.update(re.split(r"[\s_]+", phrase))
        st.vocab = frozenset(w for w in words if w)
    return st.vocab


def clause_once(st: ParseState, text: str) -> None:
    st.own_deps_from = None
    clause_body(st, text)
    if st.own_deps_from is not None:
        mine = {op.obj for op in st.ops[: st.own_deps_from] if op.obj}
        for op in st.ops[st.own_deps_from:]:
            if op.obj in mine:
                op.extra["own_deps"] = True


def clause_body(st: ParseState, text: str) -> None:
    orig = text
    low = _openers(st, text.lower().strip(" ,"))
    if not low:
        return
    if clause_constraint(st, low):
        return
    low = _normal_forms(low)
    first = low.split()[0] if low.split() else ""
    verb = VERB_FORMS.get(first)
    if verb is None and _verbless_early(st, low, orig):
        return
    low = re.sub(r"(?:,|\s)+(?:and|or)$", "", low)
    if verb is None:
        if st.last_verb and st.last_verb != st.last_move_verb and re.match(r"^(?:the|a|an|my|all|both|each|every|poi|point|to)\b", low):
            # "check the bedroom and then the living room": the inspection or trip verb is elided
            first = verb = st.last_verb
            low = f"{verb} {low}"
        else:
            return _verbless(st, low, orig, first)
    _dispatch(st, verb, first, low, orig)


def _openers(st: ParseState, low: str) -> str:
    """Strip ordering and framing openers ("First,", "Then please", "I'll") and a trailing
    ordering phrase ("... once it's there"), starting the ordering steps they say."""
    st.clause_lets = low.startswith(("let's", "lets ", "let us"))
    while True:
        before = low
        low, _w = strip_prefix(low, ORDER_FIRST)
        low, w2 = strip_prefix(low, ORDER_AFTER)
        if w2:
            st.new_group()
        low, _ = strip_prefix(low, ("also", "additionally", "in addition", "and", "lastly", "please", "now", "meanwhile", "as well as"))
        low, _w3 = strip_prefix(low, ("at the same time", "simultaneously"))
        low, _ = strip_prefix(low, FILLERS)
        m = SPEAKER.match(low)
        if m:
            low = low[m.end():]
        m = re.match(r"^(?:once|when|after)\s+(?:that is |it is |it's |they are |they're |you are |you're |i am |i'm )?(?:done|finished|clean|there|cleaned|complete)\b,?\s*", low)
        if m:
            low = low[m.end():]
            st.new_group()
        if low == before:
            break
    low = low.strip(" ,")
    if not low:
        return ""
    # trailing ordering phrases: "... once it's there", "... when you are done"
    tail = re.search(r",?\s*\b(?:once|when|after)\s+(?:it's|it is|they're|they are|that's|that is|you're|you are|you've|i'm|i am)\s+(?:there|done|finished|clean|cleaned|moved|placed)\b.*$|,?\s*\b(?:once|when|after)\s+(?:its|clean|cleaned|done|cleaning|finished)\b.*$", low)
    if tail:
        low = low[: tail.start()]
        st.new_group()
        # "turn on the laptop once it's there": waits for the laptop, not for the whole step
        st.own_deps_from = len(st.ops) if re.search(r"\b(?:it's|it is|its)\s+there\b", tail.group(0)) else None
    low = re.sub(r",?\s*\b(?:one by one|as well(?! as)|too|for me|please|now|back|instead)\b", "", low).strip(" ,")
    st.clause_text = low
    return low


def _normal_forms(low: str) -> str:
    """Nominal, passive and phrasal forms of a verb rewritten as "VERB object ..."."""
    # "a thermal and visual inspection of X", "take a look at X", "write up a report"
    m = re.match(r"^(?:(?:do|perform|carry out|conduct|run|make|get|take|complete|undertake|capture|collect|record)\s+)?(?:an?\s+|the\s+|both\s+)?((?:visual|thermal|infrared|ir|rgb)(?:\s*(?:and|,|/|&|plus)\s*(?:an?\s+)?(?:visual|thermal|infrared|ir|rgb))*)"
                 r"\s+(?:inspections?|checks?|scans?|surveys?|characteri[sz]ations?|analys[ie]s|assessments?|imaging|readings?|images?|pictures?|photos?|looks?|measurements?)\s+(?:of|at|on|for|from)\s+(.*)$", low)
    if m:
        modes = re.sub(r"\ban?\s+", "", m.group(1)).replace("visual", "visually").replace("thermal", "thermally")
        low = f"inspect {m.group(2)} {modes}"
    # "I need both POIs checked ...", "both POIs should be inspected ...": a passive inspection
    m = re.match(r"^(?:(?:i|we) (?:need|want|would like|'d like)\s+|have\s+|get\s+)?(.+?)\s+(?:(?:should|must|need to|needs to|has to|have to|to) be\s+)?"
                 r"(checked|inspected|scanned|examined|characteri[sz]ed|surveyed|imaged|assessed)\b(.*)$", low)
    if m and VERB_FORMS.get(low.split()[0]) is None:
        low = f"inspect {m.group(1)} {m.group(3)}".strip()
    for rx, verb_word in PHRASAL:
        low = re.sub(r"\s+", " ", re.sub(rx, verb_word + " ", low)).strip()
    # "visually and thermally characterize X": adverbs before the verb go after it
    m = re.match(r"^((?:visually|thermally|quickly|carefully)(?:\s*(?:and|,)\s*(?:visually|thermally))*)\s+(\S+)\s*(.*)$", low)
    if m and m.group(2) in VERB_FORMS:
        low = f"{m.group(2)} {m.group(3)} {m.group(1)}".strip()
    return low


def _verbless_early(st: ParseState, low: str, orig: str) -> bool:
    """A clause without a leading verb that still says where things go ("X should be on Y"),
    that they stay, or a passive move ("They can all be moved to ..."): True when read."""
    if re.search(r"\b(?:should|must|needs to|need to|has to|have to) (?:be|go|end up)\b", low):
        move(st, re.sub(r"\s+(?:should|must|needs to|need to|has to|have to) (?:be|go|end up)\b", "", low), orig, clause_verb="put")
        return True
    if re.search(r"\b(?:can|should|may|will)\s+(?:stay|remain)\b|\bas (?:they|it) (?:are|is)\b", low):
        st.warnings.append(f"no-op kept as is: {orig!r}")
        return True
    m = re.match(r"^(they|it|them|these|those|both)\s+(?:can|could|should|must|need to|needs to|have to|has to|will)?\s*(?:all\s+|both\s+)?(?:be\s+)?"
                 r"(moved|brought|taken|put|placed|carried|returned|stored)\s+(.*)$", low)
    if m:
        # passive: "They can all be moved to the entryway"
        move(st, m.group(1) + " " + m.group(3), orig, clause_verb="move")
        return True
    return False


def _verbless(st: ParseState, low: str, orig: str, first: str) -> None:
    """A clause with no verb of the lexicon: an elided move verb, a wish for where things end
    up, a framing statement (a warning) or an unparsed span."""
    if st.last_move_verb and re.match(r"^(?:the|a|an|my|all|both|\d+|two|three|four)\b", low):
        # "first move the cable, then the figure, and finally the lamp to the table": the verb is elided
        return move(st, re.sub(r"(?:,|\s)+and$", "", low), orig, clause_verb=st.last_move_verb)
    m = re.match(r"^(.+?)\s+(?:should|must|needs to|need to|has to|have to)\s+(?:be|go|end up)\s+(.+)$", low)
    if m:
        return move(st, m.group(1) + " " + m.group(2), orig, clause_verb="put")
    if re.search(r"\b(?:can|should|may|will)\s+(?:stay|remain)\b|\bas (?:they|it) (?:are|is)\b", low) or first in ("leave", "keep"):
        st.warnings.append(f"no-op kept as is: {orig!r}")
        return
    m = re.match(r"^(?:i|we)(?:\s+(?:want|need|would like|wish)|\s*'d like)\s+(?!to\b)(.+)$", low)
    wished = PREP.split(relative_source(m.group(1)))[0] if m and PREP.search(m.group(1)) else ""
    # (a list of objects is judged by its first item: "two phones and all of the cushions")
    if m and wished and (objects(st, wished, None) or objects(st, re.split(r"\s*(?:,|\band\b)\s*", wished)[0], None)):
        # "I want the kettle in a chest of drawers": a wish for where an object ends up
        return move(st, m.group(1), orig, clause_verb="put")
    if _where_things_are(st, low, orig) or _clear_place(st, low, orig) or _where_to_put(st, low, orig):
        return
    if FRAMING.match(low) or re.match(r"^(?:i|we)\s+(?:want|need|would like)\b", low) or not names_anything(st, low):
        # "Guests are coming": no verb we know and nothing of the world or the team named
        st.warnings.append(f"framing sentence, no task: {orig!r}")
        return
    st.unparsed.append(orig)


_WHERE_THINGS_ARE = re.compile(
    r"^(?:(?:oops|so|well|hey|okay|ok|note|fyi|by the way|look)\s*[,!:]?\s+)?(?P<np>.+?)\s+"
    r"(?:got|was|were|has been|have been|is|are|ended up|sits|sit|lies|lie)\s+(?:all\s+)?"
    r"(?:put|placed|left|moved|dropped|set|stored|kept|sitting|lying|standing|scattered|piled)?\s*"
    r"(?P<prep>on top of|on|in|inside|at)\s+(?P<place>.+)$")


def _where_things_are(st: ParseState, low: str, orig: str) -> bool:
    """"Oops, the toy food got put on the shelf in the laundry room": where things are, as the
    world has them, is no task; it gives a later "them" its objects."""
    m = _WHERE_THINGS_ARE.match(low)
    if not m or st.scene is None:
        return False
    objs = objects(st, m.group("np"), None)
    where = place(st, m.group("place"))
    if not objs or where is None:
        return False
    here = [o for o in objs if where.id in (st.world.where.get(o), st.world.room_of(o))]
    if len(here) != len(objs):
        return False  # not where the world has them: a goal or a mistake, not a description
    kind = st.scene.object_index[here[0]].cls
    st.last_objects = [o.id for o in st.scene.objects if o.cls == kind and where.id in (st.world.where.get(o.id), st.world.room_of(o.id))] \
        if len({st.scene.object_index[o].cls for o in here}) == 1 else here
    st.warnings.append(f"says where things are, no task: {orig!r}")
    return True


_CLEAR = re.compile(r"^(?:(?:we|you|i) (?:should|need to|must|have to|want to|will|'ll|could)\s+|let's\s+|let us\s+)?"
                    r"(?:clear|empty|declutter)(?: off| up| out)?\s+(?P<place>(?:the|my|our) .+?)"
                    r"(?:\s+(?:to|for|so|before|because|since)\b.*)?$")


def _clear_place(st: ParseState, low: str, orig: str) -> bool:
    """"We should clear off the kitchen table to get ready": the job in a word, which the
    following moves spell out ("Move the items on it to ..."); "it" is that place now."""
    m = _CLEAR.match(low)
    where = place(st, m.group("place")) if m else None
    if where is None or where.kind != "furniture":
        return False
    st.last_place = where
    st.cleared.append((where.id, orig))
    st.warnings.append(f"framing sentence, no task: {orig!r}")
    return True


_WHERE_TO_PUT = re.compile(r"^(?:(?:we|i) (?:need to|want to|should|have to|must)\s+)?(?:figure out|decide|work out|find out|think about|choose|pick)\s+"
                          r"(?:where|on which \w+|which \w+)\s+to\s+(?:put|place|display|keep|store|set|show)\s+(?P<np>.+)$")


def _where_to_put(st: ParseState, low: str, orig: str) -> bool:
    """"Let's figure out where to display my plant": the job is said by the sentences after it;
    this one gives their "it" its object."""
    m = _WHERE_TO_PUT.match(low)
    objs = objects(st, m.group("np"), None) if m else None
    if not objs:
        return False
    st.last_objects = list(objs)
    st.warnings.append(f"framing sentence, no task: {orig!r}")
    return True


def _dispatch(st: ParseState, verb: str, first: str, low: str, orig: str) -> None:
    """The verb's kind picks the reader of the rest of the clause."""
    rest = low[len(first):].strip()
    st.last_verb = verb if VERBS.get(verb) in ("inspect", "navigate") else None
    if verb in POWER_VERBS:
        # "turn on X", "switch X off", "power it down", "power up the laptop"
        m = re.match(r"^(on|off|up|down)\s+(.*)$", rest) or re.match(r"^(.*?)\s+(on|off|up|down)$", rest)
        if not m or (first != "power" and "on" not in (m.group(1), m.group(2)) and "off" not in (m.group(1), m.group(2))):
            st.unparsed.append(orig)
            return
        state, obj = (m.group(1), m.group(2)) if m.group(1) in ("on", "off", "up", "down") else (m.group(2), m.group(1))
        return state_change(st, "power_on" if state in ("on", "up") else "power_off", obj, orig)
    kind = VERBS[verb]
    if kind == "move":
        if verb in ("set", "get", "keep") and re.match(r"^(?:up|ready)\b", rest):
            st.warnings.append(f"framing sentence, no task: {orig!r}")
            return
        if verb in ("organize", "arrange", "gather", "keep", "set") and objects(st, rest, None) is None:
            p = place(st, rest)
            if p is not None and p.kind in ("room", "location") and not p.floor:
                # "Let's organize the living room": the job's frame, not a task
                st.warnings.append(f"framing sentence, no task: {orig!r}")
                return
        if verb == "leave":
            return leave(st, rest, orig)
        return move(st, rest, orig, clause_verb=verb)
    if kind == "clean":
        if rest.startswith("up ") or rest == "up":
            st.warnings.append(f"framing sentence, no task: {orig!r}")
            return
        return state_change(st, "clean", rest, orig)
    if kind in ("fill", "open", "close"):
        return state_change(st, kind, rest, orig)
    if kind == "inspect":
        return inspect(st, rest, orig, low)
    if kind == "report":
        return report(st, rest, orig)
    if kind in ("navigate", "advance"):
        return navigate(st, rest, orig)
    st.unparsed.append(orig)
