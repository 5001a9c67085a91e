"""The frame reader for work at a team's own places (no world): inspections, trips and reports.

Each sentence is read for frames, wherever their parts stand: an action (a verb, "inspect", or a
noun, "a thermal reading"), a sense or an instrument ("thermally", "with the heat camera", "a
colour photo", "each robot's camera", a robot named by id or by what it carries), the places
(quantified, coordinated or referred back to: "both POIs", "every point of interest", "POI 2
only", "each one", "there"), a negation ("no visual characterization today"), and how frames are
ordered ("then", "before you ...", "after the thermal inspection", "once a POI has been
photographed", "the thermal one first", "no visual work may start until ..."). Capacity
statements (`constraints.read_capacity`) are cut out first.

The reading is a set of (sense, place) tasks with an order between them; a (sense, place) said
twice is one task. Every word a reader uses is marked (`words.Words`); a meaningful word left
unused is an unread span, so nothing is dropped in silence.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field, replace

from fleet.language.offline import aliases
from fleet.language.offline import places as placefind
from fleet.language.offline.constraints import AGREEMENT, REASON, read_capacity
from fleet.language.offline.senses import (
    ADVERB,
    SENSE_MODIFIERS,
    SENSE_NOUNS,
    SENSE_VERBS,
    Senses,
    op_kind,
    sense_of_word,
)
from fleet.language.offline.state import Op, ParseState
from fleet.language.offline.text import pretty
from fleet.language.offline.vocabulary import alternation, inspect_noun_forms, inspect_verb_forms
from fleet.language.offline.words import Words
from fleet.language.skills import canonical, robot_skills

# -- vocabulary ------------------------------------------------------------------------------------
_ACTION_VERBS = alternation(inspect_verb_forms())
_LIGHT_VERBS = (
    r"bring back|brings back|come back with|comes back with|return with|returns with|report back with|take|takes|took|taking|taken|get|gets|got|getting|gotten|do|does|did|doing|done|use|uses|used|using|point|points|pointed|pointing|"
    r"run|runs|ran|running|perform|performs|performed|performing|carry out|carries out|carried out|carrying out|conduct|conducts|conducted|"
    r"collect|collects|collected|collecting|gather|gathers|gathered|gathering|grab|grabs|grabbed|snap|snaps|snapped|shoot|shoots|shot|"
    r"record|records|recorded|recording|make|makes|made|acquire|acquires|acquired|obtain|obtains|obtained|produce|need|needs|needed|"
    r"want|wants|require|requires|required|have|has|had|send|sends|sent|let|give|gives|given|apply|applies|applied|put|complete|completes|completing|completed|finish|finishes|finishing|finished|"
    r"aim|aims|aimed|aiming|direct|directs|directed|directing|train|trains|trained|training|turn|turns|turned|bring|brings|deploy|deploys|"
    r"request|requests|requested|appreciate|love|welcome|employ|employs|employing|handle|handles|handled|handling|cover|covers|covering|"
    r"arrange|arranges|arranged|organi[sz]e|organi[sz]es|organi[sz]ed|schedule|schedules|scheduled|set up|sets up|line up|answer|answers|answered|answering|ask|asks|asked|"
    r"take care of|takes care of|look after|looks after|(?:is|are) responsible for|(?:is|are) in charge of|deal with|deals with"
)
_ACTION_NOUNS = alternation(inspect_noun_forms())
_GENERIC_ACTION = (
    r"(?:know|find out|see|learn) what(?:'s| is) (?:going on|happening|there)|needs? (?:some )?attention|needs? checking|"
    r"check (?:on|up on)|look into|take care of|have a look|attend to|deal with"
)
_NAV_VERBS = (r"go|goes|going|went|head|heads|heading|headed|navigate|navigates|drive|drives|walk|walks|visit|visits|visited|proceed|proceeds|"
              r"travel|travels|fly|flies|patrol|patrols|move|moves|approach|reach|return|returns|come back|go back|head back|drive back|send\s+\S+(?:\s+\S+)?\s+(?:to|back)")
_REPORT = (r"(?:write(?: up)?|writes|wrote|produce|compile|file|submit|prepare|draw up|put together|send|deliver|generate|provide|give|make|do)\s+"
           r"(?:(?:an?|the|one|a single|a separate|separate|a final|a short|a brief|a combined|a joint)\s+)?(?:\w+\s+)?(?:reports?|summary|summaries|write-ups?)"
           r"|report(?:s|ing)?(?: (?:on|the findings|the results|back))?|summari[sz]e(?: the (?:findings|results))?")
_NEGATION = (r"(?:don't|do not|dont|never|doesn't|does not|won't|will not|shan't)(?:\s+(?:bother(?:\s+with)?|do|take|get|perform|carry out|inspect|use|run|"
             r"need|needs|require|requires|want|worry about))?|(?:isn't|is not|aren't|are not)(?=\s+(?:needed|necessary|required|wanted)\b)|"
             r"(?:is|are)\s+(?:out of scope|outside (?:the|our)? ?scope|excluded|not part of (?:this|the (?:job|task|mission|plan))|off the (?:list|table))|"
             r"can be (?:skipped|ignored|left out|dropped)|no need (?:for|to)|neither(?:\s+of them)?|skip(?:ping)?|leave out|leaving out|omit(?:ting)?|forget(?: about)?|nothing|no|not|none")
_SEQ_HEAD = (r"(?:and\s+)?(?:only\s+)?(?:then|after that|(?:end|ends|finish|finishes|finish off|close|wrap up|conclude)\s+(?:up\s+)?with|follow(?:s|ed)?\s+(?:(?:it|this|that|them)\s+)?(?:up\s+)?with|after this|afterwards|afterward|next|finally|subsequently|later|thereafter|"
             r"followed by|only then|lastly|last of all|once (?:that's|that is|this is|it's|it is|they're|they are|those are|these are)\s+(?:done|finished|complete)|"
             r"when (?:that's|that is|this is|it's|it is|they're|they are)\s+(?:done|finished|complete)|(?:once|when) (?:done|finished|complete|completed|over))")
_ALL_SENSE_WORDS = sorted({w for ws in (*SENSE_MODIFIERS.values(), *SENSE_NOUNS.values(), *SENSE_VERBS.values()) for w in ws}, key=len, reverse=True)
_SENSE_ALT = "|".join(re.escape(w) for w in _ALL_SENSE_WORDS)
_MOD = r"(?:" + "|".join(re.escape(w) for t in SENSE_MODIFIERS.values() for w in t) + r")"
_NOUNS_SENSED = r"(?:" + "|".join(re.escape(w) for t in SENSE_NOUNS.values() for w in t) + r")"
_INSTRUMENT = (r"(?:cameras?|cams?|sensors?|imagers?|scanners?|thermometers?|pyrometers?|detectors?|devices?|instruments?|optics|lens(?:es)?|"
               r"payloads?|vlm|vision-language model|vision language model|vision model|model|spot|robot|drone|one|ones|unit|camera system|"
               r"camera head|rig|modules?|eyes?|systems?|suites?|packages?)(?:\s+(?:they|it|each|each robot|the robots?)\s+(?:carry|carries|has|have|holds?|brings?|is fitted with))?")

#: household words: an instruction with these is read by the household parser
HOUSEHOLD = re.compile(r"\b(?:(?:bring|put|place|carry|relocate|arrange|transfer|store|deliver|stow|fetch|shift|clean|wash|wipe|dust|rinse|"
                       r"scrub|fill|refill|move|take|set|get)\s+(?:the|a|an|my|this|that|these|those|all|every|both|some|it|them|\d+|two|three)\b"
                       r"(?!(?:\s+\w+)?\s+(?:robots?|spots?|agents?|points?|pois?|thermal|visual|photos?|pictures?|images?|readings?|scans?|looks?|"
                       r"inspections?|checks?|data|measurements?|snapshots?|infrared|ir|rgb|colou?r|heat|temperature)\b)"
                       r"|(?:turn|switch|power)\s+(?:\w+\s+)?(?:on|off))\b")


#: the skills of household work on objects
_OBJECT_SKILLS = frozenset({"pick", "place", "open", "close", "clean", "fill", "power_on", "power_off"})



#: items that only switch a frame's flag on: item kind -> Frame attribute
_FLAG_OF_ITEM = {"all": "all_senses", "neg": "negative", "same": "same", "action": "action", "first": "first",
                 "any": "any_", "in_order": "in_order", "respectively": "respectively", "only": "only", "pro": "pro"}


@dataclass
class Frame:
    sentence: int
    lo: int
    hi: int
    group: int  # frames joined by "and" in one clause share a group
    kind: str = "inspect"  # inspect | navigate | report | places (names places only)
    senses: list[str] = field(default_factory=list)
    all_senses: bool = False
    same: bool = False
    mentions: list[placefind.Mention] = field(default_factory=list)
    places: tuple[str, ...] = ()
    distributive: bool = False
    negative: bool = False
    agent: str | None = None
    step: int = 0
    any_: bool = False  # "any thermal work": every task of its senses
    first: bool = False  # "the thermal one first"
    action: bool = False
    scope: bool = False  # "At each POI, ...": gives its places to the sentence
    missing: list[str] = field(default_factory=list)  # senses said that no robot has
    bad_agent: str = ""
    text: str = ""  # the piece of the sentence it was read from
    in_order: bool = False  # "visually and thermally, in that order": its senses one after another
    respectively: bool = False  # "the IR and the RGB camera on POI 1 and POI 2 respectively": paired
    only: bool = False  # "only the first one", "thermal only": checked against the rest of the reading
    except_: bool = False  # "every POI except POI 1": takes out of the frames of its sentence before it
    stepless: bool = False  # a copy made by "the same at POI 2": ordered by the relations it copied only
    event: bool = False  # places said with an order of their own ("with POI 2 done last"): all the work there
    pro: bool = False  # "do it for the first": the senses of the action said last, even a negated one
    after_all: bool = False  # "once all of that is done, ...": after every task before it, never place by place


@dataclass
class Reading:
    frames: list[Frame] = field(default_factory=list)
    #: (frame before, frame after) by index
    relations: list[tuple[int, int]] = field(default_factory=list)
    capacity: str | None = None  # poi | location
    permitted: bool = False
    #: "in parallel", "at the same time" said of work (no order; at odds with a one-robot rule)
    parallel: list[str] = field(default_factory=list)
    #: (sentence, text of the span, why)
    unread: list[tuple[str, str]] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    #: sentences that open with an ordering word ("Then ...", "Before that, ...")
    headed: set[int] = field(default_factory=set)


def applies(instruction: str, st: ParseState) -> bool:
    """Read by frames: no world, and no household action a robot of the team could do ("take a
    photo" is an inspection for a team that cannot pick anything up)."""
    if st.scene is not None:
        return False
    handles = {c for r in st.team.robots for c in robot_skills(r.capabilities)} & _OBJECT_SKILLS
    return not handles or not HOUSEHOLD.search(instruction.lower())


# -- reading ---------------------------------------------------------------------------------------
@dataclass
class _Item:
    lo: int
    hi: int
    kind: str  # sense | missing | all | agent | place | neg | same | action | nav | report | first | any
    value: object = None


class _Reader:
    """Reads the sentences of one instruction into frames, each reader marking the words it used."""

    def __init__(self, st: ParseState) -> None:
        self.st = st
        self.team = st.team
        self.senses = Senses.of(st.team)
        self.reading = Reading()
        self.step = 0
        self.group = 0
        self.robot_names = self._robot_names()
        self._intro = False  # the sentence introduces places ("There are two POIs")
        self._pre_marks: list[tuple[int, int, str]] = []
        self._pre_neg: list[tuple[int, int]] = []
        self._no_start = False
        self._whole_marks: set[tuple[int, int]] = set()
        self._last_agent: str | None = None  # the robot named last, for "the other robot"
        self.aliases: dict[str, str] = {}  # names the instruction gave places ("poi_2 is the ice bucket")

    def _robot_names(self) -> list[tuple[str, str]]:
        """(pattern, robot id): ids as written ("spot_ir", "Spot-IR", "spot ir", "Spot A")."""
        out = []
        for r in self.team.robots:
            parts = [p for p in re.split(r"[_\-\s]+", r.id.lower()) if p]
            out.append((r"[-_ ]?".join(re.escape(p) for p in parts), r.id))
            out.append((re.escape(r.id.lower()), r.id))
        return sorted(out, key=lambda x: -len(x[0]))

    # a sentence -------------------------------------------------------------------------------------
    def sentence(self, k: int, text: str) -> None:
        w = Words.of(text)
        n = len(w)
        if n == 0:
            return
        aliases.define(w, self.team, self.aliases)
        self._labels(w)
        counted = self._count_label(w)
        if self.reading.permitted and re.fullmatch(AGREEMENT, w.joined()):
            w.use(0, n)  # "The robots may share a POI. That's no problem.": agrees with the permission before it
        for a, b, verdict, scope in read_capacity(w, 0, n):
            w.use(a, b)
            if verdict == "exclusive":
                self.reading.capacity = "location" if scope == "location" or self.reading.capacity == "location" else "poi"
            else:
                self.reading.permitted = True
            self._around_capacity(w, a, b)
        w.use_fillers()
        head = w.find(_SEQ_HEAD, 0, min(n, 8), free=True)
        if head and head[0][0] == 0:
            w.use(head[0][0], head[0][1])
            self.step += 1
            self.reading.headed.add(k)
        # "Visually inspect both POIs. Before that, thermally inspect them.": before the sentence before
        earlier = w.find(r"(?:but\s+)?(?:before|prior to|ahead of)\s+(?:that|this|doing that|doing so|doing this|all that|any of that)|but first", 0, min(n, 5), free=True)
        before_prev = bool(earlier) and earlier[0][0] == 0 and k > 0
        if before_prev:
            w.use(earlier[0][0], earlier[0][1])
            self.reading.headed.add(k)
        # "Leave POI 2 alone": a negation around its places
        for a, b, lm in w.find(r"(leave|leaving)\s+(?:\S+\s+){1,5}?(alone|untouched|be|out of (?:it|this|the plan))", free=True):
            w.use(a, a + 1)
            w.use(b - len(lm.group(2).split()), b)
            self._pre_neg.append((a, a + 1))
        items: list[_Item] = []
        # "..., and once that is finished, ...": an ordering the readers of "is finished" must leave whole
        self._pre_marks = []
        self._no_start = False
        items.extend(_Item(a, b, "neg") for a, b in self._pre_neg)
        self._pre_neg = []
        self._whole_marks = set()
        for a, b, m in w.find(r"(?:and\s+)?(?:only\s+)?(?:once|when|after)\s+(?:all\s+(?:of\s+)?)?(?:that|this|it|they|those|these|both|all|everything)"
                               r"(?:'s|\s+is|\s+are|\s+has been|\s+have been|\s+was|\s+were|\s+has|\s+have)?(?:\s+(?:all|both|each|fully|completely|entirely|totally))?"
                               r"\s+(?:done|finished|complete|completed|over|ready)",
                               free=True):
            w.use(a, b)
            self._pre_marks.append((a, b, "then"))
            if re.search(r"\b(?:all|both|everything|fully|completely|entirely|totally)\b", m.group(0)):
                self._whole_marks.add((a, b))  # "once all of that is finished": after the whole step, not place by place
        self._correlatives(w, items)
        self._agents(w, items)
        self._instruments(w, items)
        # "but do it for the first", "do that at POI 2 too": a pro-verb, the action said last (negated or not) at these places
        for a, b, _m in w.find(r"(?:(?:do|does|perform|repeat)\s+(?:it|that|this|so|one|them|those)|(?:take|get|grab|snap|shoot|make|run|capture|record|collect)\s+(?:one|some|them|those))"
                               r"(?=\s+(?:for|at|on|to|with|in|of)\b)", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "pro"))
        for mention in placefind.find(w, self.team, 0, n, self.aliases):
            w.use(mention.lo, mention.hi)
            if mention.kind == "ref" and mention.said in ("both", "all", "each") and re.match(
                    r"(?:" + _ACTION_VERBS + r")\b", w.joined(mention.hi, n)):
                continue  # "get the two robots to both characterise poi_2": the robots, not the places
            items.append(_Item(mention.lo, mention.hi, "place", mention))
        self._purpose(w, items)
        self._quantified(w, items)
        self._sense_words(w, items)
        self._negation(w, items)
        self._same(w, items)
        self._actions(w, items)
        first_frame = len(self.reading.frames)
        agents = sorted((it for it in items if it.kind == "agent"), key=lambda it: it.lo)
        self._last_agent = str(agents[-1].value) if agents else self._last_agent
        self._clauses(k, w, items)
        mine = self.reading.frames[first_frame:]
        self._sense_scope(mine)
        if counted is not None:
            read_things = sum(len(f.senses) or 1 for f in mine if f.kind in ("inspect", "report", "navigate") and not f.negative)
            if read_things != counted[1]:
                self.reading.unread.append((counted[0], f"{counted[1]} things were said, {read_things} read"))
        if before_prev:
            said_before = [i for i, f in enumerate(self.reading.frames[:first_frame]) if f.sentence == k - 1]
            for i in range(first_frame, len(self.reading.frames)):
                self.reading.relations.extend((i, j) for j in said_before
                                              if self.reading.frames[j].kind in ("inspect", "navigate") and not self.reading.frames[j].negative)
        prev = next((f for f in reversed(self.reading.frames[:first_frame]) if f.kind in ("inspect", "navigate") and not f.negative), None)
        related = any(a >= first_frame or b >= first_frame for a, b in self.reading.relations)
        if mine and prev is not None and not self._intro and not related and all(f.kind == "places" for f in mine):
            # "Thermally inspect POI 1. POI 2 as well.": the action before, at these places
            for f in mine:
                f.kind, f.senses, f.action, f.scope = prev.kind, list(prev.senses), True, False
        if self.reading.frames[first_frame:]:
            # "Do both at every POI in parallel": what the schedule does anyway unless a rule says otherwise
            for a, b, _m in w.find(r"(?:all\s+)?(?:in parallel|simultaneously|concurrently|at the same time|at once)"
                                   r"(?:\s+(?:is|are|would be|will be)\s+(?:fine|ok|okay|allowed|acceptable|no problem))?", free=True):
                w.use(a, b)
                self.reading.parallel.append(w.source(a, b))
        w.use_framing()
        for a, b in w.unread():
            self.reading.unread.append((w.source(a, b), self._why(w, a, b)))
        for f in self.reading.frames[first_frame:]:
            for s in f.missing:
                self.reading.unread.append((f.text, f"no robot of the team can do {_an(s)} {s} inspection"))
            for mnt in f.mentions:
                if mnt.kind == "unknown":
                    have = ", ".join(placefind.pois(self.team)) or "none"
                    self.reading.unread.append((mnt.said, f"the team has no such place (its points of interest: {have})"))

    def _sense_scope(self, mine: list[Frame]) -> None:
        """"Using the thermal imager, survey POI 1", "Inspect every POI apart from POI 2, visually and
        thermally": a piece that names only senses gives them to the sentence's work that names none."""
        scopes = [f for f in mine if (f.senses or f.all_senses) and not (f.mentions or f.action or f.negative or f.same or f.agent)
                  and f.kind == "inspect"]
        work = [f for f in mine if f not in scopes and f.kind == "inspect" and not f.senses and not f.all_senses and not f.negative
                and (f.action or f.mentions)]
        sensed = [f for f in mine if f not in scopes and f.kind == "inspect" and f.senses and not f.negative and (f.action or f.mentions)]
        instrument = len(scopes) == 1 and re.match(r"(?:using|with|via|through|by means of|employing)\b", scopes[0].text.lower()) is not None \
            and not scopes[0].first and not scopes[0].in_order
        if instrument and not work and sensed and set(scopes[0].senses) <= {s for f in sensed for s in f.senses} and not scopes[0].missing:
            # "Using the IR camera, thermally characterize both POIs": the instrument agrees with the work's own sense
            scopes[0].kind = "senses"
            return
        if len(scopes) != 1 or not work or any(g.group == scopes[0].group for g in work):
            return
        for f in work:
            f.senses, f.all_senses = list(scopes[0].senses), scopes[0].all_senses
            f.missing = f.missing + scopes[0].missing
        scopes[0].kind, scopes[0].missing = "senses", []

    def _labels(self, w: Words) -> None:
        """"Note:", "Important:", "Tasks:", "(1)", "There are": words that say nothing themselves."""
        self._intro = False
        for pattern in (r"(?:note|important|constraint|constraints|rule|rules|requirement|requirements|tasks|task list|to do|todo|plan|"
                        r"also note|please note|reminder|ps|nb|the job|job|mission|goal|the task|task|the tasks|the plan|the mission|the goal|"
                        r"objectives?|the objective|aim|deliverables?|request|scope)\s*:",
                        r"\(\s*\d+\s*\)|\d+\s*\)",
                        r"(?:there (?:are|is)|we (?:have|'ve got)|we've got|you have|here are)\b",
                        r"out there|over there|in the field|on site"):
            for a, b, _m in w.find(pattern, free=True):
                if w.tokens[a].isdigit() and a > 0 and w.tokens[a - 1] in (",", "-"):
                    continue  # "(12, 4)": coordinates, not a list number
                w.use(a, b)
                self._intro = self._intro or pattern.startswith("(?:there")

    def _count_label(self, w: Words) -> tuple[str, int] | None:
        """"Two things at each POI: ...": the number of things said, checked against what is read."""
        for a, b, m in w.find(r"(two|three|four|2|3|4)\s+(?:things|tasks|jobs|items|checks)(?=\s+(?:at|for|on|to do|to be done)\b|\s*:)", free=True):
            w.use(a, b)
            return w.source(a, b), {"two": 2, "three": 3, "four": 4}.get(m.group(1)) or int(m.group(1))
        return None

    def _around_capacity(self, w: Words, a: int, b: int) -> None:
        """A time phrase or a reason said in a clause of its own next to a capacity statement
        ("At any time, at most one robot ...", "The POIs are small, so only one robot fits")."""
        bounds = [i for i, t in enumerate(w.tokens) if t in (",", ";", ":", "-", "–", "—")]
        if b < len(w) and w.tokens[b] in (",", ";", "-", "–", "—"):
            # "..., otherwise they get in each other's way", "..., they won't collide": the rule's reason
            end = min([i for i in bounds if i > b] + [len(w)])
            if not any(w.used[b + 1:end]) and re.fullmatch(REASON, w.joined(b + 1, end)):
                w.use(b, end)
        before = max([i for i in bounds if i < a], default=-1)
        if before < 0:
            return
        prev_stop = max([i for i in bounds if i < before], default=-1)
        body = w.joined(prev_stop + 1, before)
        if re.fullmatch(r"(?:and\s+)?at (?:any|all) (?:given |one )?(?:time|times|moment|point)|at all times|always", body):
            w.use(prev_stop + 1, before + 1)
        elif w.tokens[a] == "so" and not self._has_content(w, prev_stop + 1, before):
            # the reason of the rule; the places it names are still what "them" refers to later
            keep = [(m.lo, m.hi) for m in placefind.find(w, self.team, prev_stop + 1, before, self.aliases)]
            for i in range(prev_stop + 1, before + 1):
                if not any(lo <= i < hi for lo, hi in keep):
                    w.use(i, i + 1)

    def _has_content(self, w: Words, lo: int, hi: int) -> bool:
        body = w.joined(lo, hi)
        return bool(re.search(r"\b(?:" + _ACTION_VERBS + "|" + _ACTION_NOUNS + r")\b", body)) or any(
            t in _ALL_SENSE_WORDS for t in w.tokens[lo:hi])

    # readers of the whole sentence ----------------------------------------------------------------
    def _correlatives(self, w: Words, items: list[_Item]) -> None:
        """"both a thermal and a visual ...", "both ways", "both visually and thermally": no place."""
        # "after both IR ones are done", "all the thermal inspections": every task of the sense
        # "only after every IR scan is in": the singular after "every" says the same
        for a, b, _m in w.find(r"(?:both|all(?: of)?(?: the)?|the two)(?=\s+(?:" + _MOD + r")\s+(?:ones|(?:" + _ACTION_NOUNS + r")s|tasks|jobs|images|photos|scans|readings)\b)"
                               r"|every(?: single)?(?=\s+(?:" + _MOD + r")\s+(?:one|" + _ACTION_NOUNS + r"|task|job|image|photo|scan|reading)\b)", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "any"))
        for a, b, _m in w.find(r"(?:in\s+)?(?:both|all|either|every|two|the two) ways?|(?:all|both|two|the two) (?:the )?(?:modalities|senses|sensors)|(?:a\s+)?full|in full|fully|thoroughly|completely", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "all"))
        # "both visually and thermally" pairs senses; "inspect both visually", with no second sense, means both places
        sense = r"(?:(?:a|an|the)\s+)?(?:" + _SENSE_ALT + r")"
        for a, b, _m in w.find(r"both(?=\s+" + sense + r"(?:\s+\S+){0,3}?\s+(?:and|&|plus|as well as|or)\s+" + sense + r")", free=True):
            w.use(a, b)
        # "in every modality the team has", "with each available sensor": every sense
        # "dual-modality characterization", "a multimodal inspection": every sense
        for a, b, _m in w.find(r"dual-modality|dual-modal|dual-mode|dual-sensor|multi-modal|multimodal|multi-modality|bimodal|bi-modal|cross-modal|two-sensor|multi-sensor", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "all"))
        for a, b, _m in w.find(r"(?:in|with|using|by|run|use)?\s*(?:every|each|all|all the|any)\s+(?:available\s+)?(?:sensing\s+|sensor\s+)?(?:modality|modalities|senses?|sensing modes?)"
                               r"(?:\s+(?:the team has|we have|you have|available|possible|there is|on hand))?", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "all"))
        for a, b, _m in w.find(r"(?:all|every|each)\s+(?:the\s+)?(?:available|possible)(?=\s+(?:" + _ACTION_NOUNS + r")\b)", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "all"))
        # "both characterizations", "all kinds of inspection": every sense
        for a, b, _m in w.find(r"(?:both|all|the two|two|all the)(?:\s+(?:kinds|types|sorts) of)?(?=\s+(?:" + _ACTION_NOUNS + r")\b)", free=True):
            nxt = w.tokens[b] if b < len(w) else ""
            if nxt.endswith("s") or w.tokens[b - 1] == "of":
                w.use(a, b)
                items.append(_Item(a, b, "all"))

    def _agents(self, w: Words, items: list[_Item]) -> None:
        for pat, rid in self.robot_names:
            for a, b, _m in w.find(r"(?:have|get|let|ask|tell|use|send|with|by|using)?\s*(?:" + pat + r")(?:\s*'s)?", free=True):
                w.use(a, b)
                items.append(_Item(a, b, "agent", rid))
        # "the IR Spot", "the RGB one", "the thermal robot"
        # ("a visual one" after "a thermal inspection" is an inspection: a robot is "the ... one")
        mods = r"((?:" + _MOD + r")(?:\s*(?:/|-|and)\s*" + _MOD + r")*)"
        for a, b, m in w.find(r"(?:have|get|let|by|with|using)?\s*(?:the\s+" + mods + r"\s+(?:spot|robot|one|unit|drone)|an?\s+" + mods
                              + r"\s+(?:spot|robot|unit|drone))(?:\s*'s)?(?:\s+(?:camera|sensor|imager))?", free=True):
            said = [s for s in self.senses.all if any(x in SENSE_MODIFIERS[s] for x in re.split(r"[\s/\-]+", m.group(1) or m.group(2)))]
            robots = [r for r, ss in self.senses.of_robot.items() if set(said) & set(ss)]
            w.use(a, b)
            items.extend(_Item(a, b, "sense", s) for s in said)
            if len(robots) == 1:
                items.append(_Item(a, b, "agent", robots[0]))
        # "the other robot", "with the other Spot": the robot of the team that is not the one named last
        for a, b, _m in w.find(r"(?:have|get|let|by|with|using)?\s*the other (?:robot|spot|unit|drone|rover)(?:\s*'s)?|the other one(?=\s+(?:should|must|will|can|could|may|"
                               r"has to|needs to|is to|shall|then|also|takes?|does|looks?|checks?|inspects?|scans?|photographs?|covers?))", free=True):
            named = [it for it in items if it.kind == "agent" and it.lo < a]
            ref = str(named[-1].value) if named else self._last_agent
            others = [r.id for r in self.team.robots if r.id != ref]
            if ref is not None and len(others) == 1:
                w.use(a, b)
                items.append(_Item(a, b, "agent", others[0]))
        # "the same robot should also check poi_1": the robot of the work said last, in its senses
        done = next((f for f in reversed(self.reading.frames) if f.kind == "inspect" and f.senses and not f.negative), None)
        for a, b, _m in w.find(r"(?:have|get|let|by|with|using)?\s*the same (?:robot|spot|unit|one)(?:\s*'s)?(?=\s+(?:should|must|will|can|could|may|"
                               r"has to|needs to|is to|shall|then|also|takes?|does|looks?|checks?|inspects?|scans?|photographs?|covers?|\w+s)\b)", free=True):
            if done is None:
                continue
            w.use(a, b)
            items.extend(_Item(a, b, "sense", sense) for sense in done.senses)
            if done.agent is not None:
                items.append(_Item(a, b, "agent", done.agent))
        for a, b, _m in w.find(r"(?:by|with|using|for)?\s*(?:both|all|each of the|the two|all the)\s+(?:robots|spots|units)|(?:each|every|either) (?:robot|spot)(?:\s*'s)?(?=\s+(?:camera|sensor|imager|payload)s?\b)", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "all"))
        for a, b, _m in w.find(r"(?:on|of|with|by)\s+(?:(?:one|the other|either)(?:\s+(?:one|spot|robot|unit))?|(?:each|the first|the second)\s+(?:spot|robot|unit))(?=\s*(?:,|$|and|\.))", free=True):
            w.use(a, b)  # "the IR camera on one Spot, the RGB camera on the other"

    def _instruments(self, w: Words, items: list[_Item]) -> None:
        ins = (r"(?:(?:with|using|via|through|by|on|from|point|points|pointing|use|uses|aim|aims|aiming|direct|train|employ|employing|deploy|deploying)\s+)?"
               r"(?:(?:the|a|an|its|their|his|her|each|both|every|all|all the|both the|each of the|the two|their two|each robot\s*'s|both robots|the robots|the robot\s*'s|whatever|whichever)\s+)?"
               r"(?:((?:" + _MOD + r")(?:\s*(?:/|-|and|&|or)\s*(?:the\s+)?" + _MOD + r")*)\s+)?" + _INSTRUMENT
               + r"(?:\s+(?:only|alone))?")
        for a, b, m in w.find(ins, free=True):
            text = m.group(0)
            mods = m.group(1)
            if a > 0 and w.tokens[a - 1] == "followed" and w.tokens[a] == "by":
                a += 1  # "a thermal inspection followed by a visual one": "followed by" is the connective
            last = text.split()[-1] if text.split() else ""
            head = text.split()[-2] if last in ("only", "alone") and len(text.split()) > 1 else last
            quantified = re.search(r"\b(?:each|both|every|all|two|whatever|whichever)\b", text) is not None
            if not mods and head in ("one", "ones", "spot", "robot", "drone", "unit", "model") and not quantified:
                continue
            w.use(a, b)
            if mods:
                for word in re.split(r"[\s/&\-]+", mods):
                    self._add_sense(items, a, b, word)
            elif head == "vlm" or "vision" in text:
                self._add_sense(items, a, b, "vlm")
            elif quantified:
                items.append(_Item(a, b, "all"))
            else:
                items.append(_Item(a, b, "action"))  # "with the camera": which one is not said
        for a, b, m in w.find(r"in\s+(?:the\s+)?(" + _MOD + r")(?:\s+(?:spectrum|light|band|range|mode))?", free=True):
            w.use(a, b)
            self._add_sense(items, a, b, m.group(1))

    def _purpose(self, w: Words, items: list[_Item]) -> None:
        """What to look for says no more than that it is an inspection ("for hot spots", "for gas leaks")."""
        for a, b, m in w.find(r"for\s+(?:any\s+|possible\s+|signs of\s+)?(" + _MOD + r"\s+)?(?:leaks?|hot ?spots?|damage|anomal(?:y|ies)|defects?|"
                              r"cracks?|faults?|problems?|issues?|corrosion|changes|intruders?|obstacles?|signatures?|readings?)", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "action"))
            if m.group(1):
                self._add_sense(items, a, b, m.group(1))

    def _quantified(self, w: Words, items: list[_Item]) -> None:
        """"every thermal task", "any visual characterization", "all thermal work": every task of
        the sense; "... must be finished", "... may start", "... is done": the words of an ordering."""
        for a, b, _m in w.find(r"(?:(?:(?:do|does|finish|finishes|complete|completes)\s+)?everything|all the work)(?=\s+(?:at|for|on|in)\b)", free=True):
            w.use(a, b)  # "Finish everything at POI 1": all the work there
        for a, b, _m in w.find(r"(?:start|starts|starting|begin|begins|beginning)\s+(?:with|at)(?=\s+\S)", free=True):
            w.use(a, b)  # "Start with POI 2", "begin with the thermal scans": that first
            items.append(_Item(a, b, "first"))
        for a, b, _m in w.find(r"(?:any|every|all(?: the)?|each)(?=\s+(?:of the\s+)?(?:" + _MOD + r"|" + _NOUNS_SENSED + r"))|any|"
                               r"the first(?=\s+(?:" + _MOD + r")\s+(?:" + _ACTION_NOUNS + r")\s+(?:\w+\s+)?(?:starts?|begins?|started|begun|starting|beginning)\b)", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "any"))
        for a, b, _m in w.find(r"(?:must|have|should|would|will|need|were|are|have been)\s+all(?=\s+(?:be|have|get|been|done|finished|completed?)\b)|"
                               r"(?:is|are) all (?:we|i|you) (?:need|want|require)|(?:is|are) all (?:that is|that's) (?:needed|required)", free=True):
            w.use(a, b)  # "must all be done", "is all we need"
        for a, b, _m in w.find(r"(?:(?:has|have|must|should|will|needs?|is|are|may|can|shall)\s+)?(?:to\s+)?(?:be\s+|have been\s+|has been\s+)?"
                               r"(?:done|finished|completed?|over|started|starts?|begins?|began|starting|beginning|happens?|takes? place|finish(?:es)?|comes?|goes?)", free=True):
            w.use(a, b)
        for a, b, _m in w.find(r"complete|finish|wrap up", free=True):
            w.use(a, b)
        for a, b, _m in w.find(r"in (?:that|this|the same|the given|the stated|the said|this very) (?:order|sequence)|in sequence|"
                               r"one after (?:the other|another)|one by one|one at a time in turn|consecutively|successively|sequentially", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "in_order"))
        for a, b, _m in w.find(r"respectively|in (?:the same|that) order respectively", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "respectively"))
        for a, b, _m in w.find(r"(?:is|are)\s+(?:the\s+)?only\s+(?:thing|task|job|work|inspection|check)s?(?:\s+(?:needed|required|wanted|to do|we need|i need|asked for))?", free=True):
            w.use(a, b)  # "Thermal characterization of poi_2 is the only thing needed"
            items.append(_Item(a, b, "only"))
        for a, b, _m in w.find(r"(?:only|solely|exclusively)(?!\s+(?:then|after|when|once|before|until|till|if|as soon|following|prior))|alone", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "only"))

    def _sense_words(self, w: Words, items: list[_Item]) -> None:
        # a modifier before a noun names the sense ("a thermal picture" is thermal, not a photo)
        compound = (r"((?:" + _MOD + r")(?:\s*(?:,|/|&|\+|and|or|plus|-)\s*(?:an?\s+|the\s+)?" + _MOD + r")*)\s+(?:heat\s+)?(?:" + _ACTION_NOUNS + "|" + _NOUNS_SENSED
                    + r"|signatures?|sensing|qa|imaging|maps?)")
        for a, b, m in w.find(compound, free=True):
            w.use(a, b)
            items.append(_Item(a, b, "action"))
            for word in re.split(r"[\s,/&+\-]+", m.group(1)):
                self._add_sense(items, a, b, word)
        for i, t in enumerate(w.tokens):
            if w.used[i]:
                continue
            for table in (SENSE_MODIFIERS, SENSE_NOUNS, SENSE_VERBS):
                if any(t in ws for ws in table.values()):
                    w.use(i, i + 1)
                    self._add_sense(items, i, i + 1, t, weak=table is not SENSE_MODIFIERS)
                    if table is not SENSE_MODIFIERS:
                        items.append(_Item(i, i + 1, "action"))
                    break
            if "_" in t and not w.used[i]:
                found = [s for s, c in self.senses.capability.items() if c.lower() == t]
                if found:
                    w.use(i, i + 1)
                    items.extend(_Item(i, i + 1, "sense", s) for s in found)
                    items.append(_Item(i, i + 1, "action"))

    def _add_sense(self, items: list[_Item], a: int, b: int, word: str, weak: bool = False) -> None:
        """A sense word; `weak` for a noun or verb that implies a sense ("photograph", "film"), which
        a sense said outright in the same frame overrides ("Film POI 1 thermally", "Snap thermal images")."""
        sense = sense_of_word(word.strip())
        if sense is None:
            return
        if sense not in self.senses.capability:
            items.append(_Item(a, b, "missing", sense))
        else:
            items.append(_Item(a, b, "wsense" if weak else "sense", sense))

    def _negation(self, w: Words, items: list[_Item]) -> None:
        body = w.joined()
        for a, b, m in w.find(_NEGATION, free=True):
            if m.group(0) == "not" and a > 0 and w.tokens[a - 1] == "but":
                continue  # "..., then scan POI 1 but not POI 2": an exception, read by the connective
            rest = w.tokens[b:]
            cut = next((k for k, t in enumerate(rest) if t in (";", ":")), len(rest))
            if any(t in ("until", "till") for t in rest[:cut]):
                # "Don't photograph POI 2 until it has been thermally inspected": only after it
                w.use(a, b)
                continue
            if any(t in ("before",) for t in rest[:cut]) and m.group(0).split()[0] in ("don't", "do", "dont", "never", "not", "no"):
                # "Do not photograph POI 2 before it has been thermally inspected": the other first
                w.use(a, b)
                self._no_start = True
                continue
            if m.group(0) in ("no", "not", "none", "nothing") and re.search(r"\b(?:may|can|should|must|is to|will)\s+(?:not\s+)?(?:start|begin|be started|take place)\b", body):
                w.use(a, b)  # "no thermal work may start until ...": an ordering, read by the connective
                items.append(_Item(a, b, "any"))
                self._no_start = True  # "No X may begin before Y is done": Y comes first
                continue
            w.use(a, b)
            items.append(_Item(a, b, "neg"))
            for c, d, _m in w.find(r"(?:is|are|be)?\s*(?:needed|necessary|required|wanted|this time|for now|at all|bother)", b, min(b + 8, len(w)), free=True):
                w.use(c, d)
            for c, d, _m in w.find(r"(?:is|are|be)?\s*(?:needed|necessary|required|wanted)", max(0, a - 8), a, free=True):
                w.use(c, d)

    def _same(self, w: Words, items: list[_Item]) -> None:
        for a, b, m in w.find(r"(?:do|repeat|and)?\s*(?:(?:in\s+)?the same way|the same(?: thing)?|likewise|the same again|similarly|ditto)"
                               r"(?:\s+(?:goes|holds|applies))?(?:\s+(?:for|with|at|on|to))?|"
                               r"(?:repeat|redo)(?:\s+(?:it|that|this|them|those|the same|this step|that step|the process|the procedure|the job|the whole thing))?"
                               r"(?:\s+(?:for|with|at|on))?|same (?:for|with|at|on)", free=True):
            if m.group(0).split()[0] in ("repeat", "redo") and len(m.group(0).split()) == 1:
                continue  # "repeat" alone says nothing of where
            w.use(a, b)
            items.append(_Item(a, b, "same"))

    def _actions(self, w: Words, items: list[_Item]) -> None:
        for a, b, _m in w.find(_GENERIC_ACTION, free=True):
            w.use(a, b)
            items.append(_Item(a, b, "action"))
        # "... are required for the report", "to be included in the final report": what the work is
        # for, not a report to write
        for a, b, _m in w.find(r"(?:for|in|into|towards?)\s+(?:the|a|an|our|my|your|its|their)\s+(?:\w+\s+)?(?:reports?|summary|write-up)", free=True):
            if w.tokens[a - 1:a] != ["write"] and any(it.kind in ("sense", "wsense", "action") for it in items):
                w.use(a, b)
        for a, b, _m in w.find(_REPORT, free=True):
            w.use(a, b)
            items.append(_Item(a, b, "report"))
            for c, d, _m2 in w.find(r"(?:on|for|about|per|of)?\s*(?:the\s+)?(?:findings|results|inspections?|observations|outcome)", b, min(b + 5, len(w)), free=True):
                w.use(c, d)
        for a, b, _m in w.find(r"(?:happens?|comes?|goes?|is done|are done|be done|should be done|done|go)?\s*first|firstly|to begin with|to start with|"
                               r"at first|beforehand", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "first"))
        for a, b, _m in w.find(_ACTION_VERBS + "|" + _ACTION_NOUNS, free=True):
            w.use(a, b)
            items.append(_Item(a, b, "action"))
        for a, b, _m in w.find(r"(?:" + _NAV_VERBS + r")(?:\s+(?:over|back|on|out))?(?:\s+(?:to|towards|toward|around|through|into|between))?", free=True):
            w.use(a, b)
            items.append(_Item(a, b, "nav"))
        for a, b, _m in w.find(r"(?:has been|have been|has|have|is|are|was|were|been|gets?|got)(?=\s+(?:\w+ed|\w+en|done|thermally|visually))", free=True):
            w.use(a, b)

    # clauses -------------------------------------------------------------------------------------
    def _clauses(self, k: int, w: Words, items: list[_Item]) -> None:
        """Split at punctuation and connectives, read a frame per piece, and relate the pieces. A
        connective's words are marked used only when the relation it says was made."""
        n = len(w)
        marks: list[tuple[int, int, str]] = [(i, i + 1, ",") for i, t in enumerate(w.tokens)
                                             if t in (",", ";", ":", "(", ")", "-", "–", "—") and not w.used[i]]
        marks.extend(self._pre_marks)
        connectives = (
            (_SEQ_HEAD, "then"),
            (r"second|secondly|third|thirdly|last|lastly", "then"),
            (r"(?:only\s+)?(?:before|prior to|ahead of)(?:\s+(?:you|we|they|starting|beginning|doing))?", "before"),
            (r"(?:only\s+)?(?:after|following|subsequent to)(?:\s+(?:you|we|they|doing))?|"
             r"(?:(?:should|must|will|shall|has to|have to|can|may|need to|needs to)\s+)?(?:follow|follows|come after|comes after|go after|goes after)", "after"),
            (r"(?:(?:should|must|will|shall|has to|have to|can|may|need to|needs to)\s+)?(?:precede|precedes|come before|comes before|go before|goes before)", "before"),
            (r"(?:(?:has|have|must|should|will|needs?) to\s+|must\s+|should\s+|will\s+|may\s+|can\s+)?(?:wait|waits|waiting)\s+(?:until|till|for)|until|till", "until"),
            (r"(?:only\s+)?(?:once|when|as soon as)", "once"),
            (r"except(?:\s+for)?|apart from|other than|but not|excluding|not including|save for|with the exception of|without", "except"),
            (r"and|plus|as well as|while|whilst|&|\+|along with|together with|and also|also|but", "and"),
        )
        for pattern, label in connectives:
            for a, b, _m in w.find(pattern, 0, n, free=True):
                if any(a < e and s < b for s, e, _l in marks):
                    continue
                marks.append((a, b, label))
        marks.sort()
        # pieces between marks: (lo, hi, label before, the mark's span)
        pieces: list[tuple[int, int, str, tuple[int, int]]] = []
        pos, label, span = 0, ",", (0, 0)
        for a, b, lab in marks:
            pieces.append((pos, a, label, span))
            pos, label, span = b, lab, (a, b)
        pieces.append((pos, n, label, span))
        # an "and" that does not start a new frame ("POI 1 and POI 2", "thermal and visual") joins
        groups: list[list[tuple[int, int, str, tuple[int, int]]]] = []
        for piece in pieces:
            lo, hi, lab, sp = piece
            if lab == "and":
                w.use(*sp)
            if lab == "and" and groups and len(groups[-1]) == 1 and groups[-1][0][2] != "and" and self._senses_only(items, *groups[-1][0][:2]) \
                    and not any(it.kind == "report" for it in items if lo <= it.lo < hi):
                groups[-1].append(piece)  # "Thermally and visually characterize all of them": the senses of one frame
                continue
            if lab == "and" and groups and not self._starts_frame(w, items, lo, hi, groups[-1][0][0], groups[-1][-1][1]):
                groups[-1].append(piece)
                continue
            groups.append([piece])
        here: list[tuple[int, str, tuple[int, int]]] = []  # (frame index, label before it, its mark)
        carry: tuple[str, tuple[int, int]] = (",", (0, 0))
        label_agent: str | None = None
        whole = False  # an empty "once all of that is done" piece before the next frame

        def agent_only(f: Frame) -> bool:
            return f.agent is not None and not (f.senses or f.mentions or f.action or f.negative or f.same or f.all_senses) and f.kind == "inspect"

        for gi, g in enumerate(groups):
            lo, hi, lab, sp = g[0][0], g[-1][1], g[0][2], g[0][3]
            mine = [it for it in items if lo <= it.lo < hi]
            frame = self._frame(k, w, lo, hi, mine)
            if frame is None:
                if lab in ("then", "before", "after", "until", "once"):
                    later = any(any(g2[0][0] <= it.lo < g2[-1][1] for it in items) for g2 in groups[gi + 1:])
                    postposed = here and lab == "then" and sp[0] == self.reading.frames[here[-1][0]].hi and (
                        w.tokens[sp[1]:sp[1] + 1] in ([], [","], [";"])) and re.fullmatch(r"second|secondly|third|next|last|afterwards?|later", w.joined(*sp))
                    if here and (not later or postposed) and lab == "then":
                        # "... and the visual inspection afterwards": the piece before comes later
                        self.step += 1
                        self.reading.frames[here[-1][0]].step = self.step
                        self.reading.frames[here[-1][0]].event = True
                        w.use(*sp)
                    elif later and lab in ("then", "once", "after") and (
                            not here or (lab != "then" and re.search(r"\b(?:done|finished|complete|completed|over|ready)$", w.joined(lo, hi)))):
                        # "Once finished, ...", "After that, ...": after the sentence before; "X, and
                        # once that is done, Y": a clause of nothing but "that is done" is the
                        # subordinate one, so Y is the later step, not the earlier
                        self.step += 1
                        w.use(*sp)
                        whole = whole or sp in self._whole_marks
                    else:
                        carry = (lab, sp)
                continue
            if carry[0] != ",":
                (lab, sp), carry = carry, (",", (0, 0))
            if frame.in_order and here and not (frame.senses or frame.mentions or frame.action):
                # ", in that order" is said of the clause before: of its frames when it has several
                # ("Thermally check POI 1 and visually check POI 2, in that order"), else of its senses
                # or places ("visually and thermally")
                said_with = self.reading.frames[here[-1][0]].group
                chain = [idx for idx, _lab, _sp in here if self.reading.frames[idx].kind == "inspect"]
                if len(chain) > 1:
                    self.reading.relations.extend(itertools.pairwise(chain))
                else:
                    for f in self.reading.frames:
                        f.in_order = f.in_order or f.group == said_with
                continue
            if agent_only(frame) and gi + 1 < len(groups) and (w.tokens[g[-1][1]:g[-1][1] + 1] == [":"] or (
                    gi == 0 and lo == 0 and w.tokens[g[-1][1]:g[-1][1] + 1] == [","])):
                # "Spot-IR: thermal survey of both POIs": the robot does what follows the colon;
                # "spot_ir, you take the same point": what follows the robot addressed
                label_agent = frame.agent
                continue
            places_only = frame.kind == "places"
            if label_agent is not None and frame.agent is None:
                frame.agent = label_agent
                if frame.kind == "places":
                    # "Spot-IR: POI 1 and POI 2": the robot's own inspection at those places
                    frame.kind, frame.action, frame.scope = "inspect", True, False
                    for a, b, _m in w.find(_LIGHT_VERBS, frame.lo, frame.hi, free=True):
                        w.use(a, b)
            ordered_next = gi + 1 < len(groups) and groups[gi + 1][0][2] in ("before", "after", "until", "then")
            if frame.kind == "places" and here and lab == "," and not frame.first and not ordered_next:
                # "Thermally and visually inspect POI 1, POI 2": a list of the places of the frame before
                prev = self.reading.frames[here[-1][0]]
                ends = [it.hi for it in items if it.kind == "place" and prev.lo <= it.lo < prev.hi]
                if ends and max(ends) == prev.hi and all(m.kind == "explicit" for m in frame.mentions):
                    prev.mentions.extend(frame.mentions)
                    prev.hi, prev.text = frame.hi, w.source(prev.lo, frame.hi)
                    w.use(*sp)
                    continue
            said_before = [g for g in self.reading.frames if g.kind == "inspect" and g.senses and not g.negative]
            if places_only and said_before and all(m.kind == "ref" for m in frame.mentions) \
                    and re.search(r"\b(?:has|have|had)(?: all| both)?(?: been)?$", frame.text.lower()):
                # "Once they have been, ...": the verb phrase is elided, the action said last on them
                frame.kind, frame.senses, frame.action, frame.scope = "inspect", list(said_before[-1].senses), True, False
                places_only = False
            elided_then = False
            if places_only and here and self.reading.frames[here[-1][0]].kind != "places" and (
                    lab in ("then", "before", "after", "until") or (lab == "and" and self.reading.frames[here[-1][0]].first)):
                # "check the bedroom and then the living room": the verb is elided ("POI 2 before
                # POI 1" relates two places, each all the work there)
                prev = self.reading.frames[here[-1][0]]
                frame.kind, frame.senses, frame.action, frame.scope = prev.kind, list(prev.senses), True, False
                frame.agent = frame.agent or prev.agent
                # the order is between the two places of this action only, not a step of the whole
                # instruction ("spot_rgb: POI 1 and then POI 2. spot_ir: POI 2 and then POI 1.")
                elided_then = lab == "then"
                lab = "after_local" if elided_then else lab
            if lab == "except":
                # "all POIs except POI 2": what follows is taken out of what was said before
                frame.negative = True
                frame.except_ = True
                frame.kind = "inspect" if frame.kind == "places" else frame.kind
                w.use(*sp)
            if lab != "and" or not here:
                self.group += 1
            frame.group = self.group
            if lab == "then":
                self.step += 1
                w.use(*sp)
                frame.after_all = sp in self._whole_marks
            frame.after_all, whole = frame.after_all or whole, False
            frame.step = self.step
            self.reading.frames.append(frame)
            if elided_then:
                self.reading.relations.append((here[-1][0], len(self.reading.frames) - 1))
                w.use(*sp)
            here.append((len(self.reading.frames) - 1, lab, sp))
        self._relate(w, here)

    @staticmethod
    def _senses_only(items: list[_Item], lo: int, hi: int) -> bool:
        mine = [it for it in items if lo <= it.lo < hi]
        return bool(mine) and all(it.kind in ("sense", "wsense", "missing") for it in mine)

    def _starts_frame(self, w: Words, items: list[_Item], lo: int, hi: int, plo: int, phi: int) -> bool:
        """Does the piece after an "and" start a frame of its own (an action, a sense, an agent, a
        report; a place with its own instrument only when the piece before has one too)?"""
        mine = [it for it in items if lo <= it.lo < hi]
        before = [it for it in items if plo <= it.lo < phi]
        kinds = {it.kind for it in mine}
        places_before = [it.hi for it in before if it.kind == "place"]
        if kinds == {"place"} and places_before and any(it.kind == "first" and it.lo >= max(places_before) for it in before):
            return True  # "POI 2 first and POI 1 second": the ordinal closes the frame before; the verb is elided
        if not kinds - {"place"}:
            return False
        first = min(mine, key=lambda it: it.lo)
        if first.kind == "place" and isinstance(first.value, placefind.Mention) and first.value.kind != "ref":
            # "Examine POI 1 and POI 2 with the IR camera": one frame; "Image POI 1 with the
            # thermal camera and POI 2 with the colour camera": two
            return any(it.kind in ("sense", "all", "agent", "missing") for it in before) and bool(kinds & {"sense", "all", "agent", "missing"})
        if kinds <= {"sense", "wsense", "missing"} and before and max(before, key=lambda it: it.hi).kind in ("sense", "wsense", "missing") \
                and max(before, key=lambda it: it.hi).hi >= max((it.hi for it in before), default=0):
            # "inspect POI 1 visually and thermally": senses after the senses that end the piece before
            return False
        if kinds <= {"sense", "wsense", "missing", "place"} and not any(it.kind in ("action", "nav", "report", "same", "neg") for it in before):
            # "thermal and visual inspections", "visually and thermally characterize": one frame is fine too
            return any(it.kind in ("sense", "wsense") for it in before)
        return True

    def _relate(self, w: Words, here: list[tuple[int, str, tuple[int, int]]]) -> None:
        """Relations the connectives between the frames of a sentence say."""
        rel = self.reading.relations
        for pos, (idx, lab, sp) in enumerate(here):
            if pos == 0:
                continue
            prev = here[pos - 1][0]
            if lab == "before" and not self._no_start:
                rel.append((prev, idx))
            elif lab == "before" or lab in ("after", "until"):
                rel.append((idx, prev))
            elif lab == "once" and pos + 1 < len(here) and here[pos + 1][1] != "and":
                rel.append((idx, here[pos + 1][0]))  # "..., and once both are done, visually inspect them"
            elif lab == "once":
                rel.append((idx, prev))
            else:
                continue
            w.use(*sp)
            self._whole_place(w, prev, idx)
        if here and len(here) > 1 and here[0][1] in ("once", "after", "before", "until"):
            first, second = here[0][0], here[1][0]
            # "Once a POI has been photographed, take ...", "Prior to any thermal imaging, take ..."
            rel.append((first, second) if here[0][1] in ("once", "after") else (second, first))
            w.use(*here[0][2])
            self._whole_place(w, first, second)

    def _whole_place(self, w: Words, *related: int) -> None:
        """"until all work at poi_1 is done", "before anything starts at poi_2", "nobody starts at
        poi_2 until ...": in an ordering, a place with a word for all its work is all the work there."""
        for i in related:
            f = self.reading.frames[i]
            if f.kind != "places" or not f.mentions:
                continue
            for a, b, _m in w.find(r"all(?:\s+of)?(?:\s+the)?(?:\s+(?:work|tasks?|jobs?))?|anything|everything|nobody|no one|no robot|neither robot|"
                                   r"(?:work|tasks?|jobs?)|(?:starts?|begins?|starting|beginning|happens?|goes on|takes place)(?:\s+(?:at|on|with))?|"
                                   r"(?:is|are|has been|have been|gets?)?\s*(?:done|finished|complete|completed|over)", f.lo, f.hi, free=True):
                w.use(a, b)

    # one frame ---------------------------------------------------------------------------------------
    def _frame(self, k: int, w: Words, lo: int, hi: int, mine: list[_Item]) -> Frame | None:
        if not mine:
            return None
        f = Frame(k, lo, hi, 0, text=w.source(lo, hi))
        strong = any(it.kind == "sense" for it in mine)
        for it in mine:
            if it.kind in _FLAG_OF_ITEM:
                setattr(f, _FLAG_OF_ITEM[it.kind], True)
            elif it.kind == "sense" or (it.kind == "wsense" and not strong):
                f.senses.append(str(it.value))
            elif it.kind == "missing":
                f.missing.append(str(it.value))
            elif it.kind == "agent":
                f.agent = str(it.value)
            elif it.kind == "place":
                f.mentions.append(it.value)  # type: ignore[arg-type]
                f.only = f.only or it.value.only  # type: ignore[attr-defined]
            elif it.kind == "nav":
                f.kind = "navigate" if f.kind == "inspect" else f.kind
            elif it.kind == "report":
                f.kind = "report"
        f.senses = list(dict.fromkeys(f.senses))
        if f.kind == "navigate" and (f.action or f.senses or f.all_senses):
            f.kind = "inspect"  # "send the robots to characterize ...": the trip is part of it
        if f.pro:
            f.same = True
        if f.action or f.senses or f.all_senses or f.same or f.negative or f.agent or f.kind != "inspect":
            for a, b, _m in w.find(_LIGHT_VERBS, lo, hi, free=True):
                w.use(a, b)
        elif f.mentions and not f.first:
            f.kind = "places"  # "At each point of interest, ...", "Both POIs: ...": places for the sentence
            f.scope = True
            # "Do poi_1 before poi_2", "finish POI 2", "move on to POI 1": all the work at a place
            for a, b, _m in w.find(r"do|does|doing|handle|handles|handling|tackle|tackles|finish|finishes|finishing|complete|completes|completing|"
                                   r"(?:start|starts|starting|begin|begins|beginning|work|working)\s+on|"
                                   r"(?:move|moving|moves|go|going|goes|proceed|proceeding)\s+on\s+to", lo, hi, free=True):
                w.use(a, b)
        if f.agent is not None and not self.senses.of_robot.get(f.agent) and f.kind == "inspect" and not f.senses:
            f.bad_agent = f"{f.agent} has no camera or sensor to inspect with"

        return f

    # reasons for an unread span ------------------------------------------------------------------------
    def _why(self, w: Words, a: int, b: int) -> str:
        toks = w.tokens[a:b]
        ids = [t for t in toks if re.fullmatch(r"[a-z]+[_-][a-z0-9]+", t) or re.fullmatch(r"[a-z]+\d+", t)]
        if ids:
            robots = ", ".join(r.id for r in self.team.robots)
            places = ", ".join(self.team.location_ids)
            return f"the team has no robot or place {ids[0]!r} (robots: {robots}; places: {places})"
        if any(t in ("only", "never", "no", "not", "single", "same", "together", "simultaneously") for t in toks):
            return "a constraint was not understood"
        if any(t in ("before", "after", "then", "first", "until", "once", "when", "while", "wait") for t in toks):
            return "an ordering was not understood"
        return "not understood"


def _an(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"


# -- resolving the frames into tasks --------------------------------------------------------------
def _resolve_places(r: _Reader) -> None:
    frames = r.reading.frames
    last: tuple[tuple[str, ...], bool] | None = None  # the places said last, and whether distributively
    scope: dict[int, tuple[tuple[str, ...], bool]] = {}
    taken: set[int] = set()  # sentences whose scope a frame took
    for f in frames:
        # "Thermal first, then visual, for each point of interest": places said for the whole
        # sentence hold for its frames before them too
        named = [m for m in f.mentions if m.kind in ("explicit", "all")]
        if f.scope and named and len(named) == len(f.mentions) and not f.event:
            # several place pieces in one sentence ("POI 2 before POI 1, ..."): their union
            before = scope.get(f.sentence, ((), False))
            ps = tuple(dict.fromkeys(before[0] + tuple(p for m in named for p in m.places)))
            scope[f.sentence] = (ps, (before[1] or any(m.distributive for m in named)) and len(ps) > 1)
    for i, f in enumerate(frames):
        explicit = [m for m in f.mentions if m.kind in ("explicit", "all")]
        refs = [m for m in f.mentions if m.kind == "ref"]
        places: list[str] = []
        distributive = False
        for m in explicit:
            places.extend(m.places)
            distributive = distributive or m.distributive
        for m in refs:
            if explicit and m.said in ("it", "its", "them", "they", "there") and any(e.hi <= m.lo for e in explicit):
                continue  # "Start with POI 2 and finish it": the place said just before in the same frame
            if re.search(r"\b(?:one|either|any|some)\s+of\s+" + re.escape(m.said) + r"\b", f.text.lower()):
                # "only one of them, POI 1": the place said beside it picks which one; alone it is a question
                if not explicit and (f.text, "which one? name the point of interest") not in r.reading.unread:
                    r.reading.unread.append((f.text, "which one? name the point of interest"))
                continue
            rank = placefind.rank_of(m.said)
            if rank is not None:
                # "the latter", "the first of those": by its rank among the places said last, when several were said
                if last is not None and len(last[0]) > 1 and rank <= len(last[0]):
                    places.append(last[0][rank - 1] if rank > 0 else last[0][-1])
                else:
                    r.reading.unread.append((m.said, "which place? several must be said before"))
            elif re.fullmatch(r"both|them both|(?:both|the two|the pair) of (?:them|these|those)", m.said) and (last is None or len(last[0]) != 2) and len(placefind.pois(r.team)) == 2:
                places.extend(placefind.pois(r.team))  # "Only the first POI needs a scan; both need pictures"
            elif last is not None:
                places.extend(last[0])
                # a singular "it" for one place says nothing of how the others pair ("scan it and POI 1")
                distributive = distributive or (m.distributive and len(last[0]) > 1)
            elif r.reading.capacity is not None and re.fullmatch(r"them|them all|each one|(?:all|both|each|the two) of (?:them|these|those)", m.said):
                # "Every POI has room for one robot only. Characterize all of them.": the places of the rule
                places.extend(placefind.pois(r.team))
                distributive = distributive or m.distributive
        others = [m for m in f.mentions if m.kind == "other"]
        if others and last is not None:
            places.extend(p for p in placefind.pois(r.team) if p not in last[0])
            refs = refs + others
        if explicit or refs:
            f.places = tuple(dict.fromkeys(places))
            f.distributive = distributive and len(f.places) > 1
            if f.scope and not f.event:
                before = scope.get(f.sentence, ((), False))
                if not set(f.places) <= set(before[0]):
                    ps = tuple(dict.fromkeys(before[0] + f.places)) if any(g.scope and g.sentence == f.sentence for g in frames[:i]) else f.places
                    scope[f.sentence] = (ps, f.distributive and len(ps) > 1)
            if f.places:
                prev = frames[i - 1] if i else None
                if f.kind == "places" and prev is not None and prev.kind == "places" and prev.sentence == f.sentence and last is not None:
                    last = (tuple(dict.fromkeys(last[0] + f.places)), last[1])  # "Do POI 1 before POI 2, both ways at each"
                else:
                    last = (f.places, f.distributive)
            continue
        if f.kind in ("places", "report", "senses") or _agent_event(r, i):
            continue  # a report with no place is one report on everything; a robot's event all its work
        # no place said: the next frame of the same clause (a shared object: "Photograph and
        # thermally inspect the two POIs"), the sentence's scope, or the last places
        nxt = next((g for g in frames[i + 1:] if g.group == f.group and g.sentence == f.sentence and g.mentions), None)
        shared = [m for m in nxt.mentions if m.kind in ("explicit", "all")] if nxt is not None and not f.same else []
        if shared:
            f.places = tuple(dict.fromkeys(p for m in shared for p in m.places))
            f.distributive = any(m.distributive for m in shared) and len(f.places) > 1
            continue
        if f.any_ and any(i in rel for rel in r.reading.relations):
            continue  # "POI 1 also: RGB, but only after every IR scan is in": every IR scan, not those of the sentence's places
        if f.sentence in scope:
            f.places, f.distributive = scope[f.sentence]
            taken.add(f.sentence)
            continue
        if nxt is not None and not f.same:
            ex = [m for m in nxt.mentions if m.kind in ("explicit", "all")]
            if ex:
                f.places = tuple(dict.fromkeys(p for m in ex for p in m.places))
                f.distributive = any(m.distributive for m in ex) and len(f.places) > 1
                continue
            if last is not None:
                f.places, f.distributive = last
                continue
        if f.any_:
            continue  # every task of its senses, wherever they are
        earlier = [g for g in frames[:i] if g.places and g.kind == "inspect" and not g.negative and set(g.senses) & set(f.senses)]
        if f.senses and earlier and not f.same:
            # "the visual inspection", "the thermal one": the tasks of that sense said before
            f.places = tuple(dict.fromkeys(p for g in earlier for p in g.places))
            f.distributive = any(g.distributive for g in earlier) and len(f.places) > 1
            continue
        if last is not None:
            f.places, f.distributive = last
        elif f.senses and f.kind == "inspect" and not f.negative and any(i in rel for rel in r.reading.relations):
            # "The visual inspections must wait until both thermal inspections are done. Inspect
            # both POIs ...": work of a sense said in an order before any place, every task of it
            f.any_ = True
    for i, f in enumerate(frames):
        said = {p for g in frames if g is not f and g.sentence == f.sentence and g.kind in ("inspect", "navigate", "report") for p in g.places}
        used = f.event or f.first or any(i in rel for rel in r.reading.relations)
        if f.kind == "places" and f.sentence not in taken and said and not set(f.places) <= said and not used \
                and not any(g.kind in ("inspect", "navigate", "report") and not g.mentions for g in frames[i + 1:] if g.sentence != f.sentence):
            # places said after the work of their sentence, with nothing to do there: no frame took
            # them, so what they are for was not understood (an apposition, "the POIs, both of
            # them", names no new place)
            r.reading.unread.append((f.text, "what should be done there was not understood"))


def _agent_event(r: _Reader, i: int) -> bool:
    """Is frame i a robot said in an ordering with nothing it does ("until spot_ir is done")?"""
    f = r.reading.frames[i]
    return f.agent is not None and not f.senses and not f.action and not f.negative and f.kind in ("inspect", "places") \
        and any(i in rel for rel in r.reading.relations)


def _resolve_senses(r: _Reader) -> None:
    frames = r.reading.frames
    for i, f in enumerate(frames):
        if f.kind != "inspect":
            continue
        if _agent_event(r, i):
            # "once spot_ir is done there", "with spot_rgb waiting until spot_ir is completely
            # done": a robot said in an ordering stands for its own work (there, or all of it),
            # work said elsewhere, so it makes no step of its own
            f.senses, f.all_senses, f.action, f.stepless = list(r.senses.of_robot.get(f.agent or "", ())), False, True, True
            f.any_ = not f.places
            f.kind = "inspect"
            continue
        if f.all_senses and not f.senses:
            f.senses = list(r.senses.all)
        if not f.senses and f.same:
            prev_group = next((g.group for g in reversed(frames[:i]) if g.kind == "inspect" and g.senses and (f.pro or not g.negative)), None)
            f.senses = list(dict.fromkeys(s for g in frames[:i] if g.group == prev_group for s in g.senses))
            if f.same and not f.mentions and not any(g.sentence == f.sentence and g.places for g in frames[:i]):
                # "Then head to POI 2 and do the same" keeps the place of its own sentence
                f.places = tuple(dict.fromkeys(p for g in frames[:i] if g.group == prev_group for p in g.places))
        mates = [g for g in frames if g.group == f.group and g is not f]
        acting = f.action or any(g.action for g in mates)
        if not f.senses and f.agent is not None and acting:
            # "Use spot_ir and spot_rgb to inspect both POIs": what the named robot senses
            f.senses = list(r.senses.of_robot.get(f.agent, ()))
        alone = all(g is f for g in frames if g.sentence == f.sentence)  # a fragment: "...; Spot-IR only at POI 2."
        gapped = next((g for g in reversed(frames[:i]) if (g.sentence == f.sentence or (alone and g.sentence == f.sentence - 1))
                       and g.agent not in (None, f.agent) and g.kind == "inspect"
                       and g.senses and not g.negative), None)
        if f.agent is not None and not (acting or f.senses or f.all_senses) and f.kind in ("inspect", "places") and f.mentions and gapped is not None:
            # "Spot-RGB should take pictures at both POIs; Spot-IR only at POI 2": the verb is
            # gapped; the robot does that work, in its own sense when it cannot do the same
            own = r.senses.of_robot.get(f.agent, ())
            f.senses = [x for x in gapped.senses if x in own] or list(own)
            f.kind, f.action, f.scope = "inspect", True, False
        elif f.agent is not None and not (acting or f.senses or f.all_senses) and f.kind in ("inspect", "places"):
            # "Send spot_ir home": a trip of one named robot; the plan could give it to another
            f.bad_agent = f"what {f.agent} should do there is not understood (a trip of one named robot cannot be planned)"
        if f.agent is not None and f.senses:
            lacking = [s for s in f.senses if s not in r.senses.of_robot.get(f.agent, ())]
            if lacking:
                f.bad_agent = f"{f.agent} cannot inspect {' or '.join(lacking)}ly"


def _copy_same(r: _Reader) -> None:
    """"Thermal reading at POI 1, then a visual check there; same at POI 2": "the same" at other
    places repeats all the work said last at one place, with the order said among it."""
    frames = r.reading.frames
    out: list[Frame] = []
    index: dict[int, list[int]] = {}
    relations = list(r.reading.relations)
    for i, f in enumerate(frames):
        index[i] = [len(out)]
        out.append(f)
        if not (f.same and not f.pro and f.kind == "inspect" and not f.negative and not f.senses and not f.all_senses and f.places):
            continue
        work = [j for j in range(i) if frames[j].kind == "inspect" and not frames[j].negative and not frames[j].same and frames[j].places]
        if not work:
            continue
        here = frames[work[-1]].places
        sources: list[int] = []
        for j in reversed(work):
            if frames[j].places != here:
                break
            sources.insert(0, j)
        if len(sources) < 2 or set(here) & set(f.places):
            continue
        stepless = f.step <= max(frames[j].step for j in sources)
        groups: dict[int, int] = {}
        copies: list[int] = []
        for k, j in enumerate(sources):
            src = frames[j]
            if src.group not in groups:
                r.group += 1
                groups[src.group] = r.group
            g = f if k == 0 else replace(f, mentions=list(f.mentions))
            g.senses, g.all_senses, g.in_order, g.same = list(src.senses), src.all_senses, src.in_order, False
            g.group, g.stepless = groups[src.group], stepless
            if k:
                out.append(g)
            copies.append(len(out) - 1)
        index[i] = copies
        at = dict(zip(sources, copies, strict=True))
        for a, b in r.reading.relations:
            if a in at and b in at:
                relations.append((-1 - at[a], -1 - at[b]))  # already in the new numbering
        for a, b in itertools.combinations(sources, 2):
            if frames[a].step < frames[b].step:
                relations.append((-1 - at[a], -1 - at[b]))
    if len(out) == len(frames):
        return
    r.reading.frames = out
    r.reading.relations = [(-1 - a if a < 0 else index[a][0], -1 - b if b < 0 else index[b][0]) for a, b in relations]


#: "thermal cam -> poi_2": an arrow before places sends the work there (before work it may be an order, left as said)
_ARROW_TO_PLACE = re.compile(r"\s*(?:->|=>|\u2192|\u21d2)\s*(?=(?:pois?|points?|locations?|sites?|targets?|both|all|every|each|[a-z]+[_ ]?\d+)\b)", re.I)


#: "poi_1 = cone on the heat pad": a name given to a place
_EQUALS = re.compile(r"\s*=\s*")


def read(st: ParseState, texts: list[str]) -> Reading:
    """The frames of the sentences of an instruction."""
    r = _Reader(st)
    for k, text in enumerate(texts):
        r.sentence(k, _EQUALS.sub(" is ", _ARROW_TO_PLACE.sub(" to ", text)))
    _resolve_places(r)
    _copy_same(r)
    _resolve_senses(r)
    for f in r.reading.frames:
        if f.bad_agent:
            r.reading.unread.append((f.text, f.bad_agent))
    return r.reading


def emit(st: ParseState, reading: Reading) -> None:
    """The reading's tasks as operations, in an order every edge points forward in."""
    frames = reading.frames
    senses = Senses.of(st.team)
    tasks: list[tuple[str, str]] = []  # (sense | "navigate", place)
    of_frame: dict[int, list[tuple[str, str]]] = {}
    for i, f in enumerate(frames):
        if f.respectively and not len(f.senses) == len(f.places) > 1:
            # "Use the IR camera and the RGB camera on POI 1 and POI 2 respectively": one frame per place
            mates = [g for g in frames[:i + 1] if g.sentence == f.sentence and g.group == f.group and g.kind == "inspect"
                     and not g.negative and g.places == f.places]
            if len(mates) == len(f.places) > 1 and all(len(g.senses) == 1 for g in mates):
                for g, p in zip(mates, f.places, strict=True):
                    g.places, g.respectively = (p,), False
    for i, f in enumerate(frames):
        if f.kind == "inspect" and not f.negative:
            if f.any_ and not f.places:
                continue  # every task of its senses: read once the negations took theirs out
            if f.respectively and len(f.senses) == len(f.places) > 1:
                mine = list(zip(f.senses, f.places, strict=True))  # the first sense at the first place ...
            else:
                mine = [(s, p) for p in f.places for s in f.senses]
                if f.respectively:
                    reading.unread.append((f.text, "'respectively' pairs lists of the same length"))
            of_frame[i] = mine
            tasks.extend(t for t in mine if t not in tasks)
        elif f.kind == "navigate":
            of_frame[i] = [("navigate", p) for p in f.places]
            tasks.extend(t for t in of_frame[i] if t not in tasks)
    # negations take tasks out; an exception only out of the frames of its sentence before it
    for i, f in enumerate(frames):
        if not f.negative:
            continue
        if not (f.senses or f.all_senses or f.mentions or f.action or f.same):
            # "but never at night": a negation of nothing the reader knows takes nothing out
            reading.unread.append((f.text, "a constraint was not understood"))
            continue
        ss = set(f.senses) or {t[0] for t in tasks}
        ps = set(f.places) or {t[1] for t in tasks}
        if f.except_:
            # "Photograph both POIs, then thermally scan POI 1 but not POI 2": out of its own step only
            for j in of_frame:
                if j < i and frames[j].sentence == f.sentence and frames[j].step == f.step:
                    of_frame[j] = [t for t in of_frame[j] if not (t[0] in ss and t[1] in ps)]
            still = {t for j in of_frame for t in of_frame[j] if not frames[j].negative}
            tasks = [t for t in tasks if t in still]
            continue
        tasks = [t for t in tasks if not (t[0] in ss and t[1] in ps)]
    # "any visual work" said before the work: every task of the sense, once all are known and negations
    # took theirs out (a later "any visual work" brings back nothing excepted); when
    # there is none, the work is asked for at the places of the sentence ("Prior to any thermal
    # imaging, take photos of both POIs")
    for i, f in enumerate(frames):
        if f.kind == "inspect" and f.any_ and not f.places and not f.negative:
            of_frame[i] = [t for t in tasks if t[0] in f.senses]
            if not of_frame[i]:
                here = tuple(dict.fromkeys(p for g in frames if g.sentence == f.sentence and g is not f for p in g.places))
                of_frame[i] = [(s, p) for p in here for s in f.senses]
                f.places = here
                tasks.extend(t for t in of_frame[i] if t not in tasks)
    # a trip to a place that is inspected is part of the inspection
    inspected = {p for s, p in tasks if s != "navigate"}
    tasks = [t for t in tasks if not (t[0] == "navigate" and t[1] in inspected)]
    keep = set(tasks)
    for i in of_frame:
        of_frame[i] = [t for t in of_frame[i] if t in keep]
    # an inspection whose sense was not said: said elsewhere for the same place, or the team's one sense
    unsaid = [i for i, f in enumerate(frames) if f.kind == "inspect" and not f.senses and not f.negative and f.places and not f.any_
              and not f.missing and not f.bad_agent]
    for i in unsaid:
        f = frames[i]
        covered = all(any(t[1] == p and t[0] != "navigate" for t in tasks) for p in f.places)
        if covered:
            of_frame[i] = [t for t in tasks if t[1] in f.places and t[0] != "navigate"]
            continue
        if len(senses.all) == 1:
            new = [(senses.all[0], p) for p in f.places]
            of_frame[i] = new
            tasks.extend(t for t in new if t not in tasks)
        else:
            reading.unread.append((", ".join(pretty(p) for p in f.places),
                                   "which inspection? say visually, thermally or both" if set(senses.all) >= {"visual", "thermal"} else
                                   f"which inspection? the team can inspect {', '.join(senses.all) or 'nothing'}"))
    for f in frames:
        if f.missing or f.bad_agent or any(m.kind == "unknown" for m in f.mentions):
            continue  # reported already
        if f.kind in ("inspect", "navigate") and not f.negative and not f.places and not f.any_ and (f.senses or f.action or f.kind == "navigate"):
            reading.unread.append((f.text, "where? no place was named (say the points of interest, e.g. 'both POIs')"))
    _check_only(reading, frames, tasks, of_frame)
    if reading.capacity is not None:
        reading.unread.extend((p, "at odds with one robot at a place at a time") for p in reading.parallel)
    keep = set(tasks)
    # the order: relations and steps
    edges: set[tuple[tuple[str, str], tuple[str, str]]] = set()

    def relate(a: int, b: int, restated: frozenset[tuple[str, str]] | None = None, phase: bool = False) -> int:
        """Every task of frame a before every task of frame b (place by place when either side is
        distributive); with `restated` (the tasks frames of b's step or later name), a task said
        again later keeps its later place in the order ("Inspect both POIs. Do the thermal ones
        first, then all the visual inspections."). Returns how many pairs it ordered."""
        fa, fb = frames[a], frames[b]
        ta, tb = of_frame.get(a, []), of_frame.get(b, [])
        # "Thermal inspection of both POIs first, then a visual inspection of each", "First, X of
        # both; second, Y of each": a "first" on the whole earlier step orders step by step; a
        # backward "each" only spreads the later work
        enumerated = any(g.step == fa.step and re.search(r"\bfirst(?:ly)?\b", g.text.lower()) for g in frames)
        # "Once they have been, look at each of them": a plural "they" done is the whole set done
        plural_done = bool(fa.mentions) and all(m.kind == "ref" and not m.distributive for m in fa.mentions)
        later = fb.distributive and not (not fa.distributive and ((phase and enumerated) or plural_done) and all(m.kind == "ref" for m in fb.mentions))
        distributive = (fa.distributive or later) and not (fa.any_ or fb.any_ or fb.after_all)
        made = 0
        for x in ta:
            for y in tb:
                if x == y or (distributive and x[1] != y[1]) or (restated is not None and x in restated):
                    continue
                edges.add((x, y))
                made += 1
        return made

    # a place said alone (or a trip to an inspected place) in an ordering is all the work there:
    # "POI 1 before POI 2", "Do poi_1 before poi_2", "finish it before moving on to POI 1"
    for i in {x for rel in reading.relations for x in rel} | {i for i, f in enumerate(frames) if f.event}:
        f = frames[i]
        if f.kind in ("places", "navigate") and f.places and not of_frame.get(i) and not f.negative:
            of_frame[i] = [t for t in tasks if t[1] in f.places and t[0] != "navigate"]
            f.stepless = not f.event  # ordered by what it is said before or after, not by the step it stands in
    _parallel_sentences(reading, of_frame)
    for a, b in reading.relations:
        if not of_frame.get(a) or not of_frame.get(b):
            # an order said of work that is not asked for (or was taken out) would be lost
            said = frames[a] if not of_frame.get(a) else frames[b]
            reading.unread.append((said.text, "an ordering was said of work that is not asked for"))
            continue
        if not relate(a, b):
            reading.unread.append((frames[b].text, "the ordering relates no two different tasks"))
    task_frames = [i for i in of_frame if of_frame[i]]
    # "afterwards" at the end of a piece, and "then": a new step
    steps = {i: f.step for i, f in enumerate(frames)}
    by_step: dict[int, list[int]] = {}
    for i in task_frames:
        if not frames[i].stepless:
            by_step.setdefault(steps[i], []).append(i)
    ordered = sorted(by_step)
    for s0, s1 in itertools.pairwise(ordered):
        later = frozenset(t for s in ordered if s >= s1 for j in by_step[s] for t in of_frame[j])
        made = 0
        for a in by_step[s0]:
            for b in by_step[s1]:
                made += relate(a, b, restated=later, phase=True)
        if not made:
            reading.unread.append((frames[by_step[s1][0]].text, "the ordering relates no two different tasks"))
    # "visually and thermally, in that order": each sense after the one said before it, place by place
    for grp in dict.fromkeys(f.group for f in frames if f.in_order):
        members = [f for f in frames if f.group == grp and f.kind == "inspect" and not f.negative]
        order_said = list(dict.fromkeys(sense for f in members for sense in f.senses))
        for first, then in itertools.pairwise(order_said):
            for p in dict.fromkeys(p for f in members for p in f.places):
                if (first, p) in keep and (then, p) in keep:
                    edges.add(((first, p), (then, p)))
        if len(order_said) == 1:
            # "thermal checks of both POIs, one after the other(, POI 2 first)": its places in turn
            places = list(dict.fromkeys(p for f in members for p in f.places))
            firsts = [p for g in frames if g.first and g.sentence == members[0].sentence for p in g.places if p in places] if members else []
            places = list(dict.fromkeys(firsts + places))
            for p0, p1 in itertools.pairwise(places):
                if (order_said[0], p0) in keep and (order_said[0], p1) in keep:
                    edges.add(((order_said[0], p0), (order_said[0], p1)))
    # "the thermal one first": before every other task of the sentence (or of the instruction)
    for i, f in enumerate(frames):
        if not f.first or i not in of_frame:
            continue
        others = [j for j in task_frames if j != i and frames[j].sentence == f.sentence and set(of_frame[j]) - set(of_frame[i])]
        others = others or [j for j in task_frames if j != i and set(of_frame[j]) - set(of_frame[i])]
        for j in others:
            relate(i, j)
    edges = {(x, y) for x, y in edges if x in keep and y in keep}
    # place by place, visual before thermal (then any other sense), as far as the order allows
    place_rank = {p: k for k, p in enumerate(dict.fromkeys(p for _s, p in tasks))}
    sense_rank = {"visual": 0, "thermal": 1, "navigate": 3}
    tasks = sorted(tasks, key=lambda t: (place_rank[t[1]], sense_rank.get(t[0], 2)))
    order = _topological(tasks, edges)
    if order is None:
        reading.unread.append(("the order", "the order asked for has a cycle"))
        order = tasks
        edges = set()
    index = {t: k for k, t in enumerate(order)}
    base = len(st.ops)
    for s, p in order:
        after = sorted(base + index[x] for x, y in edges if y == (s, p))
        if s == "navigate":
            st.ops.append(Op("navigate", target=p, group=st.group, desc=f"Go to {pretty(p)}", after=after))
            continue
        extra: dict[str, object] = {}
        kind = op_kind(s)
        if canonical(senses.capability[s]) != kind:
            # a capability no skill synonym names ("flir_cam"): the task requires it by its own name
            kind = "inspect"
            extra["skills"] = (senses.capability[s],)
            extra["prefix"] = s
        word = ADVERB.get(s, s.capitalize() + " inspection of")
        desc = f"{word} characterize {pretty(p)}" if s in ADVERB else f"{word} {pretty(p)}"
        st.ops.append(Op(kind, target=p, group=st.group, desc=desc, after=after, extra=extra))
    _reports(st, reading, base)
    if reading.capacity is not None:
        st.capacity_rule = reading.capacity
    if len(st.ops) == base and not reading.unread and frames:
        reading.unread.append((frames[-1].text, "no task is asked for"))


def _parallel_sentences(reading: Reading, of_frame: dict[int, list[tuple[str, str]]]) -> None:
    """"POI 1: photo, then heat scan. POI 2: heat scan only.": a sentence that opens with no
    ordering word, after a sentence with steps of its own, about places none said before, is
    work beside those steps, not after their last one; a later "Then ..." still follows it."""
    frames = reading.frames
    for k in sorted({f.sentence for f in frames}):
        mine = [i for i, f in enumerate(frames) if f.sentence == k and of_frame.get(i)]
        before = [i for i, f in enumerate(frames) if f.sentence == k - 1 and of_frame.get(i)]
        if not mine or not before or k in reading.headed or any(i in rel for rel in reading.relations for i in mine):
            continue
        if len({frames[i].step for i in before}) < 2 or len({frames[i].step for i in mine}) != 1:
            continue
        said = {t[1] for j, f in enumerate(frames) if f.sentence < k for t in of_frame.get(j, [])}
        if said & {t[1] for i in mine for t in of_frame[i]}:
            continue
        step = frames[mine[0]].step
        for i in mine:
            frames[i].stepless = True
            reading.relations.extend((i, j) for j, g in enumerate(frames) if g.sentence > k and g.step > step and of_frame.get(j)
                                     and not g.stepless)


def _check_only(reading: Reading, frames: list[Frame], tasks: list[tuple[str, str]],
                of_frame: dict[int, list[tuple[str, str]]]) -> None:
    """"only" says a frame's tasks are all there is of its senses (at other places) or of its
    places (in other senses): "visually inspect only the first one", "POI 2: thermal only". A
    reading is taken when one of the two holds for what the rest of the instruction asks; when the
    rest asks for more either way ("Inspect both POIs thermally and visually. Only POI 2 needs a
    visual inspection."), the "only" is reported, never dropped."""
    work = [t for t in tasks if t[0] != "navigate"]
    for i, f in enumerate(frames):
        if not f.only or f.negative or f.kind != "inspect" or not f.places:
            continue
        mine = set(of_frame.get(i, []))
        ss = {s for s, _p in mine} or set(f.senses)
        other_places = [t for t in work if t not in mine and t[0] in ss and t[1] not in f.places]
        other_senses = [t for t in work if t not in mine and t[1] in f.places and t[0] not in ss]
        if other_places and other_senses:
            reading.unread.append((f.text, "'only' is contradicted by other tasks asked for: "
                                   + ", ".join(f"{s} at {pretty(p)}" for s, p in other_places + other_senses)))


def _reports(st: ParseState, reading: Reading, base: int) -> None:
    inspected = [i for i in range(base, len(st.ops)) if st.ops[i].kind in ("inspect_visual", "inspect_thermal", "inspect")]
    for f in reading.frames:
        if f.kind != "report":
            continue
        if not f.places:
            st.ops.append(Op("report", target=None, group=st.group, desc="Write the report", after=list(inspected)))
            continue
        for p in f.places:
            mine = [i for i in inspected if st.ops[i].target == p]
            st.ops.append(Op("report", target=p, group=st.group, desc=f"Write the report for {pretty(p)}", after=mine,
                             extra={"own_deps": bool(mine)}))


def _topological(tasks: list[tuple[str, str]], edges: set[tuple[tuple[str, str], tuple[str, str]]]) -> list[tuple[str, str]] | None:
    left = list(tasks)
    out: list[tuple[str, str]] = []
    while left:
        ready = [t for t in left if not any(y == t and x in left for x, y in edges)]
        if not ready:
            return None
        out.append(ready[0])
        left.remove(ready[0])
    return out
