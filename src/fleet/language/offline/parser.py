"""The offline front-end: a deterministic parser for controlled English.

Pipeline: sentences -> clauses in ordering steps (`ordering`) -> one action per clause (`actions`),
read by the reader of its kind (`moves`, `object_states`, `inspection`, `leapfrog`), with noun
phrases grounded by `phrases` and constraints cut out by `constraints` -> grounded operations ->
a task graph (`fleet.language.assemble`) with dependencies from ordering words ("first ...
then ...") and from object continuity (a later step on the same object waits for the earlier
one). Every clause that yields nothing is returned as an unparsed span; clauses recognised as
framing ("Help me prepare a snack.") or as no-ops produce a warning instead, so nothing is
silently dropped. All readers share one `ParseState`.
"""

from __future__ import annotations

import re

from fleet.language.offline import frames, leapfrog, mentions, spelling
from fleet.language.offline.constraints import apply_capacity
from fleet.language.offline.lexicon import ORDER_AFTER, ORDER_FIRST
from fleet.language.offline.object_states import dedupe_states
from fleet.language.offline.ordering import sentence
from fleet.language.offline.state import Op, ParseOutput, ParseState
from fleet.language.offline.text import HEADING, after_semicolon, list_lines, sentences, stop_labelled_lines
from fleet.model import Mission
from fleet.model.scene import Scene

_ORDERED = re.compile(r"^(?:" + "|".join(re.escape(w) for w in (*ORDER_AFTER, *ORDER_FIRST)) + r")\b")


#: other nouns for a robot of the team, read as "robot(s)" ("never have both bots on the same POI")
_ROBOT_NOUNS = {"bot": "robot", "bots": "robots", "rover": "robot", "rovers": "robots", "quadruped": "robot", "quadrupeds": "robots"}
_ROBOT_NOUN = re.compile(r"\b(" + "|".join(_ROBOT_NOUNS) + r")\b", re.I)
#: a person said of a robot by its instrument: "the thermal guy", "the colour lad", "your man with the heat
#: camera", "the lad on the right"; and an instrument said as an eye ("heat eye: cone, bucket")
_SENSE = r"(?:thermal|heat|ir|infrared|visual|rgb|colou?r|camera|photo)"
_PERSON_ROBOT = re.compile(r"\b(" + _SENSE + r")\s+(?:guy|lad|fella|fellow|chap)\b|\b(?:your man|the (other )?(?:guy|lad|fella|fellow|chap))(?=\s+(?:with\s+(?:the|its|his)|on\s+the\s+(?:left|right))\s+)", re.I)
_SENSE_EYE = re.compile(r"\b(" + _SENSE + r")[\s-]eye\b", re.I)
#: a Spot is a robot dog ("the IR dog", "never two dogs on one POI"); not in a world, where a dog may be a toy or a bowl's
_DOG = re.compile(r"\b(?:robot\s+|robo-?)?dog(s?)\b", re.I)


#: work said with a verb of its own: "hit the cone with thermal" (a check; not "hit the end of the lane"), "once IR has cleared it"
#: (finished there and left; not "cleared to the cone", a leave to go)
_HIT = re.compile(r"\bhit(s|ting)?\b(?=(?:\s+[\w'-]+){1,4}\s+with\b)", re.I)
_CLEARED = re.compile(r"\b(has|have|had)\s+cleared\b(?!\s+(?:to|for)\b)", re.I)
#: touching a place is working there: "before anyone touches POI 1" (before POI 1), "nobody touches the
#: bucket till ..." (no robot goes to it till ...)
_TOUCH_BEFORE = re.compile(r"\b(before|until|till)\s+(?:anyone|anybody|any robot|either robot|a robot)\s+touch(?:es)?\b", re.I)
_NOBODY_TOUCHES = re.compile(r"\b(?:nobody|no one|no-one)\s+touches\b", re.I)
#: a photo or a reading "taken" (made, recorded) before an order word is work done: "which should be
#: taken after its IR image" orders it as "be done after" does
_TAKEN = re.compile(r"\b(be|been|is|are|gets?)\s+(?:taken|captured|snapped|shot|recorded|acquired|performed|carried out|conducted)\b"
                    r"(?=\s+(?:only\s+)?(?:after|before|first|once|until|till)\b)", re.I)
#: a robot said unneeded, then told to stay put: "the heat robot isn't needed, it can stay home" says it once
_STAYS_HOME = re.compile(r"\b((?:isn't|is not|aren't|are not|not)\s+(?:needed|required|necessary|wanted))\s*,?\s*(?:(?:so|and)\s+)?(?:it|they)\s+"
                         r"(?:can|may|will|should)\s+(?:just\s+)?(?:stay|remain|rest|sit|wait)\s+(?:at\s+)?(?:home|put|behind|at base|base|docked|parked|idle)\b", re.I)
#: "when it's done with its scan": done with its own work is done ("of POI 2" after it names other work, and stays)
_DONE_WITH_ITS = re.compile(r"\b(done|finished|through)\s+with\s+(?:its|their)\s+(?:own\s+)?(?:scan|reading|check|job|work|measurement|inspection|pass|part|bit|turn|photo|picture)s?\b"
                            r"(?!\s+(?:of|at|on|for)\b)", re.I)
#: "at the far one nothing is fixed": no order there
_NOTHING_FIXED = re.compile(r"\b(at\s+(?:the\s+)?[\w-]+(?:\s+[\w-]+){0,3}?)\s*,?\s+nothing\s+(?:is|'s)\s+(?:fixed|set|prescribed)\b", re.I)
#: "after the IR step at that POI": a sense's step or stage is its work there
_SENSE_STEP = re.compile(r"\b(" + _SENSE + r"|vlm|optical)\s+(?:step|stage)(s?)\b", re.I)


#: a recipe's yield said of the team: "Leapfrog, serves two robots." is the advance for two robots (the
#: number is checked as "for two robots" is)
_SERVES = re.compile(r"\bserves\s*:?\s+(?=(?:one|two|three|four|both|\d+)\s+(?:robots?|spots?|dogs?|units?)\b)", re.I)


#: punctuation said as a word (dictated text): "comma", "period", "full stop" (not "a period of", "the waiting period")
_SPOKEN_COMMA = re.compile(r"\s+comma\b\s*", re.I)
_SPOKEN_STOP = re.compile(r"(?<!\ba)(?<!\bthe)(?<!\bthis)(?<!\bthat)(?<!\beach)(?<!\btime)(?<!\bwaiting)(?<!\bany)"
                          r"\s+(?:period|full stop|new sentence)\b(?!\s+of\b)\s*", re.I)


#: "Any questions? No? Good.": a briefing's close, its answers kept in one sentence (`remarks`)
_QUESTIONS_CLOSE = re.compile(r"\b(any (?:questions|doubts|queries))\s*\?\s*(no|none|nope)\s*\?\s*(good|great|ok|okay|right)\b", re.I)


#: a bar between the fields of a ticket or table line
_FIELD_BAR = re.compile(r"\s+\|\s+")


def _normal(text: str, world: bool = True) -> str:
    # "Lab run 7:", "Lab note, run 3:", "Trial 2:": a record's heading says nothing of the job
    text = re.sub(r"^\s*" + HEADING + r"\s*:\s*", "", text, flags=re.I)
    # "In Phase 2 the team will ...": the phase of a plan the whole request belongs to, when no other phase is said
    if len(re.findall(r"\bphases?\b", text, re.I)) == 1:
        text = re.sub(r"^\s*(?:in|for|during)\s+phase\s+(?:\d+|[ivx]+|one|two|three|four)\s*,?\s+", "", text, flags=re.I)
    text = _SPOKEN_STOP.sub(". ", _SPOKEN_COMMA.sub(", ", stop_labelled_lines(text)))
    text = _QUESTIONS_CLOSE.sub(r"\1, \2, \3", text)
    # "FLT-212 | Inspection of POI 2 | Acceptance criterion: ...": the fields of a ticket line are sentences
    text = _FIELD_BAR.sub(". ", text)
    text = _PERSON_ROBOT.sub(lambda m: f"{m.group(1)} robot" if m.group(1) else f"the {m.group(2) or ''}robot", text)
    text = _SENSE_EYE.sub(r"\1 camera", text)
    text = _SERVES.sub("for ", text)
    text = _ROBOT_NOUN.sub(lambda m: _ROBOT_NOUNS[m.group(1).lower()], text)
    if not world:
        text = _DOG.sub(lambda m: "robot" + m.group(1), text)
        text = _HIT.sub(lambda m: "check" + {"s": "s", "ting": "ing"}.get(m.group(1) or "", ""), text)
        text = _TAKEN.sub(r"\1 done", _CLEARED.sub(r"\1 finished", text))
        text = _STAYS_HOME.sub(r"\1", text)
        text = _SENSE_STEP.sub(lambda m: m.group(1) + (" tasks" if m.group(2) else " work"), text)
        text = _NOTHING_FIXED.sub(r"\1 the order is free", _DONE_WITH_ITS.sub(r"\1", text))
        text = _NOBODY_TOUCHES.sub("no robot goes to", _TOUCH_BEFORE.sub(r"\1", text))
    # "by the eyes", "I need eyes on both marks": a look by eye (never "the eyes of both robots", "their eyes")
    text = re.sub((r"\b(by|need|needs|want|wants|get|put)\s+(?:the\s+)?eyes\b"
                  r"(?!\s+of\s+(?:the\s+|both\s+|each\s+|all\s+|every\s+|their\s+)?(?:robots?|spots?|dogs?|bots?|units?|them|both|each|all|every|two)\b)"), r"\1 the eye", text, flags=re.I)
    # "carry that out", "carry it out": do the work said before
    text = re.sub(r"\b(?:carry|carries|carried|carrying)\s+(it|that|this|them|those|these)\s+out\b", r"do \1", text, flags=re.I)
    # "only one of the sites needs anything": needs work (not "anything else", a closer)
    text = re.sub(r"\b(needs?|needed|requires?|required)\s+anything\b(?!\s+(?:else|more|further)\b)", r"\1 work", text, flags=re.I)
    # "do the lot", "check the whole lot": all the work (never "the lot of", "the parking lot")
    text = re.sub(r"\b(do|check|inspect|cover)\s+the\s+(?:whole\s+)?lot\b(?!\s+of\b)", r"\1 everything", text, flags=re.I)
    # "leapfrog-style", "bounding-fashion": the manner said as a compound, read as "in leapfrog fashion"
    text = re.sub(r"\b(?<!in )([A-Za-z]+)-(?:style|fashion)\b", r"in \1 fashion", text)
    return re.sub(r"\s+", " ", text.replace("?", ".")).strip()


def parse(instruction: str, team: Mission, scene: Scene | None = None) -> ParseOutput:
    st = ParseState.new(team, scene)
    # typos and shorthand of the parser's words are respelt first, and said; spans stay as typed
    respelt_text, respelt = spelling.respell(instruction, spelling.names(st))
    out = _parse(st, respelt_text)
    out.unparsed[:] = [spelling.as_typed(span, respelt, instruction) for span in out.unparsed]
    out.warnings[:] = [r.warning() for r in respelt] + [spelling.quoted_as_typed(w, respelt, instruction) for w in out.warnings]
    return out


def _parse(st: ParseState, instruction: str) -> ParseOutput:
    scene = st.scene
    # (an advance reads its numbered steps itself)
    normal = _normal(instruction if leapfrog.is_advance(instruction) else list_lines(instruction), world=scene is not None)
    texts = sentences(normal)
    joined = after_semicolon(normal)
    if leapfrog.is_advance(instruction):
        split = list(texts)
        texts = leapfrog.read(st, instruction, texts)
        joined = joined if texts == split else set()
    if frames.applies(instruction, st):
        reading = frames.read(st, texts, joined)
        frames.emit(st, reading)
        st.warnings.extend(f"a remark, no task: {span!r}" for span in reading.remarks)
        st.warnings.extend(reading.warnings)
        for span, why in reading.unread:
            st.unparsed.append(span)
            st.warnings.append(f"{why}: {span!r}")
        apply_capacity(st)
        return st.output()
    follow_up: int | None = None  # the group a sentence's own follow-up step left behind
    for text in texts:
        start_group, start_ops = st.group, len(st.ops)
        if follow_up is not None and not _ORDERED.match(text.lower()):
            # "Put the glass in the fridge and then fill it. Also, wipe the shelves.": the filling
            # only follows the glass; the shelves join the first step, not the follow-up
            top, st.group = st.group, follow_up
            sentence(st, text)
            if st.group == follow_up:
                st.group = top
                continue
            follow_up = None
            continue
        sentence(st, text)
        follow_up = None
        last = [op for op in st.ops[start_ops:] if op.group == st.group]
        moved_before = {op.obj for op in st.ops if op.kind == "move" and op.group == st.group - 1}
        if st.group > start_group and last and all(
                op.kind in ("clean", "fill", "power_on", "power_off") and op.obj in moved_before for op in last):
            follow_up = st.group - 1
    if st.pending:
        st.unparsed.append(st.pending_clause)
        st.warnings.append(f"no destination for: {st.pending_clause!r}")
    for place_id, said in st.cleared:
        if not any(op.kind == "move" and op.source == place_id for op in st.ops):
            st.unparsed.append(said)  # no move spells out what clearing it means
    for phrase in mentions.unhandled(st, instruction):
        st.unparsed.append(phrase)
        st.warnings.append(f"no step handles {phrase!r}")
    dedupe_states(st)
    apply_capacity(st)
    return st.output()


def read(st: ParseState, text: str) -> list[Op]:
    """Parse one more piece of text against the current state (objects keep the places earlier
    text moved them to) and return the operations it adds; used to ground LLM task
    descriptions in a world."""
    start = len(st.ops)
    for s in sentences(_normal(text)):
        sentence(st, s)
    return st.ops[start:]
