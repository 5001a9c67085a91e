"""The frame reader: an instruction's sentences read one by one (capacity rules, fillers, labels,
names given to places, then the items and clauses of each), then what the frames refer to."""

from __future__ import annotations

import itertools
import re

from fleet.language.offline import aliases, asides, descriptions, place_facts, spelling
from fleet.language.offline import places as placefind
from fleet.language.offline.constraints import AGREEMENT, REASON, read_capacity, rule_follow_ups
from fleet.language.offline.english import NEAR_DOMAIN_WORDS
from fleet.language.offline.exclusivity import reason, restated
from fleet.language.offline.frames.clauses import ClauseReader
from fleet.language.offline.frames.counts import every_task, one_each, read_counts, read_label, read_place_count
from fleet.language.offline.frames.items import ItemReaders
from fleet.language.offline.frames.labels import Labels
from fleet.language.offline.frames.lexicon import (
    ACTION_NOUNS,
    ACTION_VERBS,
    ALL_SENSE_WORDS,
    HOUSEHOLD,
    OBJECT_SKILLS,
    SEQ_HEAD,
)
from fleet.language.offline.frames.model import Frame, Item, Reading
from fleet.language.offline.frames.references import copy_same, parallel_whole_work, resolve_places, resolve_senses
from fleet.language.offline.frames.team_facts import read_team_facts
from fleet.language.offline.remarks import use_remarks, use_worded_reasons
from fleet.language.offline.senses import SENSE_VERBS, Senses
from fleet.language.offline.state import ParseState
from fleet.language.offline.text import HEADING
from fleet.language.offline.vocabulary import alternation, inspect_noun_forms
from fleet.language.offline.words import CONSTRAINT_WORDS, FUNCTION_WORDS, NO_VALUE, ORDER_NOT_MATTERING, Words
from fleet.language.skills import robot_skills


def applies(instruction: str, st: ParseState) -> bool:
    """Read by frames: no world, and no household action a robot of the team could do ("take a
    photo" is an inspection for a team that cannot pick anything up)."""
    if st.scene is not None:
        return False
    handles = {c for r in st.team.robots for c in robot_skills(r.capabilities)} & OBJECT_SKILLS
    return not handles or not HOUSEHOLD.search(instruction.lower())


#: a rule said of an ordinal with no noun ("the second needs to wait", "once the first is done") ...
_BARE_ORDINAL = re.compile(r"\b(?:the|a|any)\s+(?:first|second|other|next|later|latter|former|previous|earlier)\b(?:\s+one\b)?(?!\s+(?:robot|spot|unit|agent|dog)s?\b)"
                           # (a place is never said to leave: "once the first has left" is of robots)
                           r"(?!.*\b(?:left|leaves?|gone|exits?|exited|departed|vacated|moved on|out|clear)\b)")
#: ... unless the first of them is said to be a robot ("the first robot goes in, the second waits")
_ROBOT_FIRST = re.compile(r"\b(?:first|one)\s+(?:robot|spot|unit|agent|dog)s?\b")

#: a clause that only takes back what was said before ("no wait, ignore that", "it doesn't apply today")
_INTERJECTION = r"(?:oh|ah|um|no|wait|actually|sorry|hmm|on second thought)(?:\s+(?:oh|ah|um|no|wait|actually|sorry|hmm))*"
_TAKE_BACK = re.compile(r"(?:(?:oh|ah|um|no|wait|actually|sorry|hmm|on second thought|and)\s+)*(?:"
                        r"(?:ignore|disregard|scratch|forget(?: about)?|drop|never ?mind|strike|cancel)\s+(?:that|it|this|that one|"
                        r"(?:that|the|this) (?:rule|restriction|limit|constraint|bit|part|last (?:bit|part|one|sentence)))(?: rule| restriction)?"
                        r"(?: (?:today|for today|this time|for now))?|"
                        r"(?:(?:it|that|this|the rule|that rule)\s+)?(?:doesn't|doesnt|does not|won't|wont|will not|no longer)\s+(?:apply|applies|hold|holds)"
                        r"(?: (?:today|this time|now|here|anymore|any more|for this run))?|not (?:today|this time|now|for this run))")
#: the rule said by its noun before what it says ("the rule from last time about one robot per POI")
_RULE_ABOUT = (r"(?:(?:and|oh|so)\s+)*(?:the|that|our|your)\s+(?:usual\s+|old\s+)?(?:rule|restriction|limit|constraint)"
               r"(?:\s+(?:from|of)\s+(?:last time|before|yesterday|last week|the last run))?\s+(?:about|on|of|that says)")

#: a reference after senses that says only "at each of the places of the work" ("both sensors at each")
_EACH_OF_THEM = frozenset({"each", "each one", "each of them", "every one", "both", "both of them", "all of them", "them all", "them both"})


#: work named as a whole before the part of it wanted: "of the thermal readings, ...", "among the photos, ..."
_PARTITIVE = re.compile(r"(?:of|out of|among|amongst|from|as for|as to|regarding|concerning)\b")

class Reader(ItemReaders, ClauseReader):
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
        self._list_marks: list[tuple[int, int]] = []
        self.labels = Labels()  # the user's own labelled items ("Step 1:", "(ii)")
        self._no_start = False
        self._whole_marks: set[tuple[int, int]] = set()
        self._last_agent: str | None = None  # the robot named last, for "the other robot"
        self.joined: set[int] = set()  # sentences a semicolon joins to the one before
        self.aliases: dict[str, str] = {}
        self.rule_places: list[tuple[int, str, set[str]]] = []  # a rule's sentence, text and the places it names
        self.one_robot_said: list[str] = []  # reasons that say only one robot takes part
        self._said = ""  # the sentences read so far, lower-cased
        self._last_rule: tuple[int, str, str] | None = None  # the sentence, verdict and text of the rule read last
        self.alias_defs: list[tuple[int, str, list[str]]] = []  # (sentence, "poi_2 is the ice bucket", the name's keys)  # names the instruction gave places ("poi_2 is the ice bucket")

    def _robot_names(self) -> list[tuple[str, str]]:
        """(pattern, robot id): ids as written ("spot_ir", "Spot-IR", "spot ir", "Spot A")."""
        out = []
        for r in self.team.robots:
            parts = [p for p in re.split(r"[_\-\s]+", r.id.lower()) if p]
            out.append((r"[-_ ]?".join(re.escape(p) for p in parts), r.id))
            out.append((re.escape(r.id.lower()), r.id))
            if len(parts) == 2 and parts[0] in ("spot", "robot", "dog", "bot", "unit"):
                out.append((re.escape(parts[1]) + r"[-_ ]?" + re.escape(parts[0]), r.id))  # "RGB Spot", "IR-robot": the name turned round
        return sorted(out, key=lambda x: -len(x[0]))

    # a sentence -------------------------------------------------------------------------------------
    def sentence(self, k: int, text: str) -> None:
        try:
            self._sentence(k, text)
        finally:
            self._said = f"{self._said} {text.lower()}"

    def _sentence(self, k: int, text: str) -> None:
        w = Words.of(text)
        n = len(w)
        if n == 0:
            return
        for a, b, _m in w.find(_WORK_HEADING):
            if b < n:  # (the work said after it is read as said)
                w.use(a, b)
        had = set(self.aliases)
        self.alias_defs.extend((k, text, keys) for text, keys in aliases.define(w, self.team, self.aliases))
        told: set[str] = set()
        for name in sorted(set(self.aliases) - had, key=len, reverse=True):
            why = descriptions.contradiction(self.team, name, self.aliases[name])
            if why is not None and self.aliases[name] not in told:  # "poi_1 is the ice bucket": the team's bucket of ice is at poi_2
                told.add(self.aliases[name])
                self.reading.unread.append((name, why))
        stated, odd = place_facts.read(w, self.team, self.aliases)
        self.reading.unread.extend(odd)
        remarks = use_remarks(w, tuple(pat for pat, _rid in self.robot_names))
        self.reading.remarks.extend(remarks)
        self.reading.unread.extend((said, "a reason that names work: is that work asked for too?") for said in use_worded_reasons(w, tuple(pat for pat, _rid in self.robot_names)))
        # "since only one of them is involved anyway": a reason checked against the work at the end
        self.one_robot_said.extend(t for t in remarks if (again := restated(t.lower())) is not None and again[0] == "permitted")
        step_refs = self._step_refs(w)  # before the labels take "1 )" of "(after 1)" for a list mark
        label_defs, label_orders = self.labels.read(k, w)  # before the labels take "(ii)" of "with (ii) commencing" for a list mark
        self._no_order(w)  # before the labels take "there are"
        self._free_orders(w)  # before the free orders of the whole take "the order is free"
        for a, b, _m in w.find(_MAY_PRECEDE, free=True):
            # "the photo may start before the heat scan": leave to go first, which asks for no order and
            # forbids none; neither is said, so it is reported rather than read as an order
            w.use(a, b)
            self.reading.unread.append((w.source(a, b), "leave to go first is no order: say which must come first, or that the order is free"))
        for a, b, _m in w.find(_EACH_AFTER_PREVIOUS, free=True):
            if re.search(r"\b(?:order|sequence|one after (?:the other|another))\b", w.joined(0, a)):
                w.use(a, b)  # "Do them in this order, each one only after the previous is done": that order said again
        taken_back = self._taken_back(w)
        self._labels(w)
        after_before = self._after_sentence_before(w)
        self._said_not_planned(w)
        # "POI 2 is by the freezer": the place of a statement is no work of the action said before
        self._intro = self._intro or stated > 0
        counted = read_label(w)
        whole = read_counts(w, len(self.senses.all) * len(placefind.pois(self.team)))
        self.reading.unread.extend(read_place_count(w, self.team, self.aliases))
        self.reading.unread.extend(read_team_facts(w, self.team, self.senses))
        self.reading.counts.extend((c.said, c.n) for c in whole)
        if self.reading.permitted and re.fullmatch(AGREEMENT, w.joined()):
            w.use(0, n)  # "The robots may share a POI. That's no problem.": agrees with the permission before it
        ruled = False
        for a, b, verdict, scope in read_capacity(w, 0, n, tuple(pat for pat, _rid in self.robot_names)):
            # (a word of what stands at a place, "the cone", is the team's own word, not a slip)
            described = {t for text in self.team.descriptions.values() for t in re.findall(r"[a-z]+", text.lower())}
            slips = [t for t in w.tokens[a:b] if _unknown(t) and t not in described]
            if slips:
                # "Two robots may neer occupy a POI simultaneously": a word no reader knows may turn the
                # rule around, so the rule is reported, never read past it
                w.use(a, b)
                self.reading.unread.append((w.source(a, b), f"a rule with a word not understood: {slips[0]!r}"))
                continue
            if verdict == "exclusive" and _BARE_ORDINAL.search(w.joined(a, b)) and not self._robots_listed(f"{self._said} {w.joined()}") \
                    and not re.search(r"\b(?:robot|spot|unit|agent|dog|bot)s?\b", w.joined()):
                # "POI 1 first; the second needs to wait": the second may be the second place's work as
                # well as a second robot, so the rule is reported, never read either way
                w.use(a, b)
                self.reading.unread.append((w.source(a, b), "'the second' may be a robot or the work at the second place: say which"))
                continue
            # "waits until the first one has left": an ordinal "one" in a rule is a robot, not a place
            # (a place in the rule's reason is not what the rule is said of: "... because they knocked the cone over")
            reason_at = next((i for i in range(a, b) if w.tokens[i] in ("because", "since")), b)
            named = {p for m in placefind.find(w, self.team, a, reason_at, self.aliases) if m.kind == "explicit"
                     and not re.fullmatch(r"the (?:first|second|other|next|earlier|later)(?: one)?", w.joined(m.lo, m.hi)) for p in m.places}
            if named:
                self.rule_places.append((k, w.source(a, b), named))
            w.use(a, b)
            # "the rule from last time about one robot per POI": the rule said by its noun
            for c, _d, _m in w.find(_RULE_ABOUT, max(0, a - 8), a, free=True):
                if _d == a:
                    w.use(c, a)
            if taken_back is not None and b <= taken_back:
                # "Only one robot at a POI at a time - no wait, ignore that": the rule is taken back
                self.reading.warnings.append(f"a rule said and taken back, not applied: {w.source(a, b)!r}")
                taken_back = None
                continue
            if verdict == "exclusive":
                ruled = True
                self.reading.capacity = "location" if scope == "location" or self.reading.capacity == "location" else "poi"
            else:
                self.reading.permitted = True
            self._last_rule = (k, verdict, w.source(a, b))
            self._around_capacity(w, a, b, verdict)
        if ruled:
            for a, b, _m in w.find(_ANY_PLACE, free=True):
                w.use(a, b)  # "whichever POI it is, the two robots must never both be there": the rule holds at each
        if taken_back is not None:
            rule = self._last_rule
            if rule is not None and rule[0] == k - 1:
                # "One robot per POI. Actually, forget that.": the rule of the sentence before is taken back
                if rule[1] == "exclusive":
                    self.reading.capacity = None
                else:
                    self.reading.permitted = False
                self.reading.warnings.append(f"a rule said and taken back, not applied: {rule[2]!r}")
            else:
                self.reading.unread.append((w.source(taken_back, n), "a correction of what was said: say once what is meant"))
            self._last_rule = None
        self._reasons_of_the_rule(w)
        rule_follow_ups(w, bool(self.reading.capacity))
        # "begin only upon completion of the thermal inspection": a connective, read before the
        # fillers take "the completion of" ("I need the completion of a heat reading")
        completion = [(a, b, "after") for a, b, _m in w.find(r"(?:only\s+)?(?:(?:up)?on|after|following) (?:the\s+)?(?:completion|conclusion|end) of", free=True)]
        for a, b, _lab in completion:
            w.use(a, b)
        # "Visual inspection of POI 1, and after its completion, visual inspection of POI 2": after the
        # work just said, which the next clause follows
        for a, b, _m in w.find(r"(?:and\s+)?(?:only\s+)?(?:(?:up)?on|after|following)\s+(?:its|their|that|this|the)\s+(?:completion|conclusion)(?!\s+of\b)", free=True):
            if b < n:  # (the later work follows it)
                w.use(a, b)
                completion.append((a, b, "then"))
        for a, b, _m in w.find(r"(?:and\s+)?(?:the\s+)?only\s+(?:sequencing|ordering|order|timing|precedence)\s+(?:requirement|constraint|rule|condition)\s+"
                               r"(?:is|here is|we have is)(?:\s+that)?", free=True):
            w.use(a, b)  # "the only sequencing requirement is that X comes before Y": the order that follows, no other
        # "in any order", "the order doesn't matter": checked against the orders read among the work it
        # is said of ("for the rest, no order" is none beyond those said)
        free_said = []
        for a, b, m in w.find(_FREE_SAID, free=True):
            if m.group("between"):  # "no ordering between the POIs": free across the places
                self.reading.free_orders.append((w.source(a, b), "between", tuple(placefind.pois(self.team))))
                w.use(a, b)
            elif not re.search(_OF_THE_REST, w.joined(max(0, a - 6), a)):
                free_said.append((a, b))
        w.use_fillers()  # (which take these phrases too, and "otherwise" before them)
        for a, b, _m in w.find(_ANY_ORDER, free=True):
            w.use(a, b)
            self.reading.any_order.append(w.source(a, b))
        head = w.find(SEQ_HEAD, 0, min(n, 8), free=True)
        if head and head[0][0] == 0 and w.tokens[0] in ("once", "when") and w.tokens[head[0][1]:head[0][1] + 1] in (["at"], ["on"], ["for"]) \
                and "," in w.tokens[head[0][1]:head[0][1] + 8]:
            # "Once it's done at poi_2, ...": the work at that place, not all the work said before;
            # "once" is left to relate the place ("Once poi_2 is done, ...")
            w.use(1, head[0][1])
            head = []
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
        # "Leave POI 2 alone", "leave the bucket for tomorrow": a negation around its places
        for a, b, lm in w.find(r"(leave|leaving)\s+(?:\S+\s+){1,5}?(alone|untouched|be|out of (?:it|this|the plan)|"
                               r"for (?:tomorrow|later|another day|next time|next week|a later (?:date|visit|run|day)))", free=True):
            w.use(a, a + 1)
            w.use(b - len(lm.group(2).split()), b)
            if lm.group(2) in ("alone", "untouched") and w.tokens[b:b + 1] in (["until"], ["till"], ["before"]):
                continue  # "leave POI 1 alone until POI 2 is done": not yet, an ordering the connective reads
            self._pre_neg.append((a, a + 1))
        # "Keep the optical camera parked", "the heat camera can stay in the shed": an instrument left
        # idle, its sense not used (what it names is read by the instrument reader)
        for a, b, lm in w.find(r"(?:(keep|leave)\s+(?:the|your|that|this)\s+(?:\S+\s+){0,2}?(?:cameras?|cams?|sensors?|imagers?)|"
                               r"(?:cameras?|cams?|sensors?|imagers?)\s+(?:can|should|will|may|must|could)\s+(stay))\s+"
                               r"(?:parked|idle|at home|at base|in the (?:shed|garage|van|truck|case|box)|packed away|switched off|unused)"
                               # (not "parked at POI 1", "parked until the IR is done": a place or a time of it)
                               r"(?!\s+(?:at|on|in|by|near|beside|next|until|till|while|for|during|when|once)\b)", free=True):
            verb = lm.group(1) or lm.group(2)
            at = next(k for k in range(a, b) if w.tokens[k] == verb)
            tail = next(k for k in range(at + 1, b + 1) if k == b or w.tokens[k] in ("parked", "idle", "at", "in", "packed", "switched", "unused"))
            w.use(at, at + 1)
            w.use(tail, b)
            self._pre_neg.append((at, at + 1))
        items: list[Item] = []
        # "..., and once that is finished, ...": an ordering the readers of "is finished" must leave whole
        # (a step reference ends its item's clause, as the parenthesis it took did: "... (after 2) no thermal at POI 1")
        self._pre_marks = list(completion) + [(b, b, ",") for _a, b, _lab, _n in step_refs]
        self._no_start = False
        items.extend(Item(a, b, "neg") for a, b in self._pre_neg)
        self._pre_neg = []
        self._whole_marks = set()
        for a, b, m in w.find(r"(?:and\s+)?(?:only\s+)?(?:once|when|after)\s+(?:all\s+(?:of\s+)?)?(?:(?:that|this|it|they|those|these|both|all|everything)"
                               r"(?:'s|\s+is|\s+are|\s+has been|\s+have been|\s+was|\s+were|\s+has|\s+have)?|they're|it's|that's)(?:\s+(?:all|both|each|fully|completely|entirely|totally))?"
                               r"\s+(?:done|finished|complete|completed|over|ready)"
                               # "once it's done with both": the work said, at its places
                               r"(?:\s+(?:with|at)\s+(?:both(?:\s+of\s+them)?|them(?:\s+both|\s+all)?|all(?:\s+of\s+them)?|it|that|those|these|everything))?"
                               # ("once they're done there": the work at that place, which the connective reads)
                               r"(?!\s+(?:there|here)\b)",
                               free=True):
            w.use(a, b)
            self._pre_marks.append((a, b, "then"))
            if re.search(r"\b(?:all|both|everything|fully|completely|entirely|totally)\b", m.group(0)):
                self._whole_marks.add((a, b))  # "once all of that is finished": after the whole step, not place by place
        # "plus a single thermal check, that one at POI 2": "that one" after a comma is the work just
        # named, and the place said after it is that work's (never a place "that one" refers back to)
        for a, b, _m in w.find(r"(?:that|this)\s+one(?=\s+(?:at|on|of|for|in)\b)", free=True):
            if a >= 2 and w.tokens[a - 1] == "," and re.fullmatch(r"(?:" + ACTION_NOUNS + r")", w.tokens[a - 2]):
                w.use(a, b)
        for mention in placefind.find(w, self.team, 0, n, self.aliases):
            if mention.described:  # "the hot spot" is a place, not the thermal Spot; "full of ice" is no "full"
                w.use(mention.lo, mention.hi)
                items.append(Item(mention.lo, mention.hi, "place", mention))
        # "Leave the thermal imaging of poi_2 for last": the work said is done last, the verb adds none
        for a, b, _m in w.find(r"(?:leave|save|keep)(?=\s+(?:\S+\s+){1,8}?(?:for|till|until)\s+(?:the\s+)?(?:very\s+)?(?:last|end)\b)", free=True):
            w.use(a, b)
        self._correlatives(w, items)
        self._agents(w, items)
        self._only_needed(w, items)
        self._benched(w, items)
        self._instruments(w, items)
        # "but do it for the first", "do that at POI 2 too": a pro-verb, the action said last (negated or not) at these places;
        # "do them in this order" is not one: it orders the work said, it adds none
        for a, b, _m in w.find(r"(?:(?:do|does|perform|repeat)\s+(?:it|that|this|so|one|them|those)|(?:take|get|grab|snap|shoot|make|run|capture|record|collect)\s+(?:one|some|them|those))"
                               r"(?=\s+(?:for|at|on|to|with|in|of)\b)(?!\s+in\s+(?:\w+\s+){0,2}(?:order|sequence|turn)\b)", free=True):
            w.use(a, b)
            items.append(Item(a, b, "pro"))
        # "Run all of them.", "perform them all": a verb of doing whose object is the work said before
        # says what "do" says (the reference carries the work)
        for a, b, _m in w.find(r"(?:run|perform|execute|carry out|conduct|handle|get through)(?=\s+(?:them(?:\s+all)?|(?:all|each|every one) of (?:them|these|those)|all (?:four|4) of them)"
                               r"(?:\s*(?:[,.;!]|$)))", free=True):
            w.use(a, b)
        # "spot_rgb looks at them in the opposite order": the places of an order said before, reversed
        for a, b, _m in w.find(r"(?:in\s+)?(?:the\s+)?(?:opposite|reverse|reversed|inverse|inverted|backward|backwards)\s+(?:order|sequence)|"
                              r"(?:(?:the\s+)?other\s+way\s+(?:round|around)|in\s+reverse)", free=True):
            w.use(a, b)
            items.append(Item(a, b, "reverse"))
        # "the photo of POI 2 can happen whenever", ", whenever it likes": that work in no order
        for a, b, _m in w.find(_WHENEVER, free=True):
            w.use(a - 1 if a > 0 and w.tokens[a - 1] == "," else a, b)  # (the comma cuts it from the work it is said of)
            items.append(Item(a, b, "free"))
        self._sense_questions(w, items)
        self._both_kinds(w, items)
        for mention in placefind.find(w, self.team, 0, n, self.aliases):
            w.use(mention.lo, mention.hi)
            if mention.kind == "ref" and mention.said in ("both", "all", "each") and re.match(
                    r"(?:" + ACTION_VERBS + r")\b", w.joined(mention.hi, n)):
                continue  # "get the two robots to both characterise poi_2": the robots, not the places
            if mention.kind == "ref" and mention.lo > 0 and w.tokens[mention.lo - 1] in ("have", "has", "get", "let", "make", "ask", "tell") \
                    and re.fullmatch(r"them(?: both| all)?|both of them|all of them|the two of them", mention.said):
                continue  # "have them both do their thing there": the robots made to work, not places
            if mention.kind == "ref" and mention.said == "it" and mention.lo > 0 and w.tokens[mention.lo - 1] in ("have", "let", "make", "ask", "tell") \
                    and any(x.kind == "agent" for x in items) and re.match(r"(?:" + ACTION_VERBS + r")\b", w.joined(mention.hi, n)):
                continue  # "Only the visual robot is needed: have it describe both POIs": the robot said
            if mention.kind == "ref" and mention.said == "it" and mention.lo > 1 and w.tokens[mention.lo - 1] in ("let", "make", "have") \
                    and w.tokens[mention.lo - 2] == "," and re.search(r"(?:camera|sensor|imager|robot|spot|unit|dog|bot)$", w.joined(0, mention.lo - 2)) \
                    and re.match(r"(?:" + ACTION_VERBS + r")\b", re.sub(r"^(\w+) (?:only|just|solely)\b", r"\1", w.joined(mention.hi, n))):
                continue  # "The colour camera, let it look at POI 2": the instrument said before the comma
            if mention.kind == "ref" and mention.said in ("both", "all") and mention.lo > 0 and w.tokens[mention.lo - 1] in ("then", ",", "and") \
                    and w.tokens[mention.hi:mention.hi + 1] == ["to"]:
                continue  # "then both -> the far POI": the robots go, the place is said after the arrow
            items.append(Item(mention.lo, mention.hi, "place", mention))
        # "a photo of POI 1 and one of POI 2", "a heat reading off the cone, then one off the bucket": the
        # noun left out after "one" is the work said before it, as a pro-verb's
        for i in range(1, len(w) - 2):
            if w.tokens[i] == "one" and not w.used[i] and w.tokens[i - 1] in ("and", "then", ",", "plus", "&") \
                    and w.tokens[i + 1] in ("of", "at", "for", "on", "from", "off") and any(
                        it.kind == "place" and it.lo == i + 2 and it.value.kind in ("explicit", "all") for it in items):  # type: ignore[attr-defined]
                w.use(i, i + 1)
                items.append(Item(i, i + 1, "pro"))
        self._purpose(w, items)
        self._quantified(w, items)
        self._sense_words(w, items)
        self._negation(w, items)
        self._same(w, items)
        self._actions(w, items)
        # "a heat reading off the cone", "RGB stills off POI 2": what is taken off a place is taken at it;
        # "a visual question about each POI": asked of it (only between the work and its place: "take
        # POI 2 off the list" stays unread)
        for it in [it for it in items if it.kind == "place" and it.lo > 1]:
            if w.tokens[it.lo - 1] in ("off", "about", "regarding", "concerning") and not w.used[it.lo - 1] and any(
                    x.hi == it.lo - 1 and x.kind in ("action", "sense", "wsense", "pro") for x in items):
                w.use(it.lo - 1, it.lo)
        # "the two places marked on the map", "the POIs shown on the plan": where they are drawn, not more places
        for it in [it for it in items if it.kind == "place"]:
            for a, b, _m in w.find(r"(?:that are\s+|which are\s+)?(?:marked|shown|drawn|indicated|highlighted|pinned|flagged|labell?ed)\s+(?:on|in)\s+(?:the|your|our|my)\s+(?:map|plan|chart|site plan|floor plan|screen|sheet|diagram)",
                                   it.hi, min(len(w), it.hi + 8)):
                if a == it.hi and not w.used[a]:
                    w.use(a, b)
                    items[:] = [x for x in items if not (x.kind == "action" and a <= x.lo < b)]  # "map" is no mapping here
        first_frame = len(self.reading.frames)
        agents = sorted((it for it in items if it.kind == "agent"), key=lambda it: it.lo)
        self._last_agent = str(agents[-1].value) if agents else self._last_agent
        self._clauses(k, w, items)
        mine = self.reading.frames[first_frame:]
        self._relate_steps(w, first_frame, step_refs)
        self.labels.relate(w, self.reading, first_frame, label_defs, label_orders)
        if after_before is not None:
            self._follow_sentence_before(k, first_frame, after_before)
        self._sense_scope(w, mine)
        self._completes_sentence_before(k, first_frame)
        for f in mine:
            said = {s for g in mine if g.group == f.group for s in g.senses}
            if f.instruments and f.senses and said == set(f.senses) and said < set(self.senses.all):
                # "visually inspect POI 1 with both sensors": one sense, every instrument
                self.reading.unread.append((f.text, "one sense was said with every instrument: say which"))
        if counted is not None:
            read_things = sum(len(f.senses) or 1 for f in mine if f.kind in ("inspect", "report", "navigate") and not f.negative)
            if read_things != counted.n:
                self.reading.unread.append((counted.said, f"{counted.n} things were said, {read_things} read"))
        for f, g in itertools.pairwise(mine):
            if f.kind == "places" and g.kind == "inspect" and g.senses and not g.mentions and w.tokens[f.hi:g.lo] == [","] \
                    and re.fullmatch(r"everything (?:there|here)", f.text.lower()):
                # "the cone first, everything there, thermal and visual": the work after it says what "everything" is
                w.use(f.lo, f.lo + 1)
        for f, g in itertools.pairwise(mine):
            if f.kind == "places" and f.mentions and g.kind == "places" and w.tokens[f.hi:g.lo] == [":"] and g.hi == n \
                    and re.fullmatch(r"everything|all the work|the lot|the works|all checks|every check", g.text.lower()):
                # "POI 1: everything.": every sense at the places of the label
                g.kind, g.all_senses, g.action, g.scope, g.mentions = "inspect", True, True, False, list(f.mentions)
        for f in mine if all(g.kind == "places" for g in mine) else []:
            # (after other work in its sentence, "then everything at POI 2" may be that work: refused)
            if not f.negative and _EVERYTHING.search(f.text.lower()):
                # "everything at both POIs", "do all the work at POI 2": every sense at those places
                f.kind, f.all_senses, f.action, f.scope = "inspect", True, True, False
        if not any(f.kind in ("inspect", "navigate", "report") for f in mine):
            # "All four tasks.": a count with no work of its own is every sense at every place, or nothing
            every = next((e for c in whole if (e := every_task(self.team, self.senses, c, k, self.step, self.group)) is not None), None)
            if every is not None:
                self.group += 1
                self.reading.frames.append(every)
        if before_prev:
            said_before = [i for i, f in enumerate(self.reading.frames[:first_frame]) if f.sentence == k - 1]
            for i in range(first_frame, len(self.reading.frames)):
                self.reading.relations.extend((i, j) for j in said_before
                                              if self.reading.frames[j].kind in ("inspect", "navigate") and not self.reading.frames[j].negative)
        prev = next((f for f in reversed(self.reading.frames[:first_frame]) if f.kind in ("inspect", "navigate") and not f.negative), None)
        related = any(a >= first_frame or b >= first_frame for a, b in self.reading.relations)
        if mine and prev is not None and not self._intro and not related and _places_of_placeless(self.reading, first_frame, prev.sentence, k):
            mine = []  # "All the thermal readings first, then the visual ones. Both POIs.": the places of that work
        # ("Only POI 1, nothing at POI 2.": a place left out beside them is no work of its own)
        left_out = [f for f in mine if f.negative and f.mentions and not (f.senses or f.all_senses or f.action or f.agent)]
        placed = [f for f in mine if f not in left_out]
        if any(m in g.mentions for f in left_out for g in placed for m in f.mentions):
            placed = mine  # "POI 2, nothing.": the negation is of the place said beside it (clauses), not another
        if placed and prev is not None and not self._intro and not related and all(f.kind == "places" for f in placed):
            # "Thermally inspect POI 1. POI 2 as well.": the action before, at these places
            # (every sense of that sentence's work: "POI 1: thermal before visual. POI 2: both.")
            prev_senses = list(dict.fromkeys(x for g in self.reading.frames[:first_frame] if g.sentence == prev.sentence
                                             and g.kind == prev.kind and not g.negative for x in g.senses)) or list(prev.senses)
            mine = placed
            for f in mine:
                f.kind, f.senses, f.action, f.scope = prev.kind, list(prev_senses), True, False
            if len(mine) == 1 and prev.sentence == k - 1 and not (prev.mentions or prev.action or prev.same or prev.agent) and prev.senses:
                # "Thermal cam only. POI 1 only.": the senses said alone are the work at the places said next
                prev.mentions = list(mine[0].mentions)
        whole_sentence = w.find(_RUN_TOGETHER) if prev is not None else []
        related_here = any(a >= first_frame or b >= first_frame for a, b in (*self.reading.relations, *self.reading.then_pairs))
        if whole_sentence and whole_sentence[0][:2] == (0, n) and not related_here:
            # "They can run at the same time.", "Both may work simultaneously": a sentence of its own that
            # the work said may overlap in time, what the schedule does anyway unless a rule says otherwise
            # ("the same" in it is no copy of the work)
            del self.reading.frames[first_frame:]
            w.use(0, n)
            self.reading.parallel.append(w.source(0, n))
            self.reading.any_order.append(w.source(0, n))  # and no order between them: checked against the orders said
        elif self.reading.frames[first_frame:]:
            # "Do both at every POI in parallel": what the schedule does anyway unless a rule says otherwise
            for a, b, _m in w.find(r"(?:all\s+)?(?:in parallel|simultaneously|concurrently|at the same time|at once)"
                                   r"(?:\s+(?:is|are|would be|will be)\s+(?:fine|ok|okay|allowed|acceptable|no problem))?", free=True):
                w.use(a, b)
                self.reading.parallel.append(w.source(a, b))
        stops = (",", ";", ":", "(", "-", "–", "—")
        for a, b in free_said:
            mine = self.reading.frames[first_frame:]
            if a > 0 and w.tokens[a - 1] not in stops and w.tokens[a] != "(":
                # "inspect both POIs in whatever order it likes": the work said just before it
                piece = [f for f in mine if f.lo < a][-1:]
            else:
                # after a stop, the work of the piece it closes ("..., after that both checks at poi_1, in
                # either order")
                c = max((i for i in range(a - 1) if w.tokens[i] in stops), default=-1)
                piece = [f for f in mine if c < f.lo < a]
            # (a sentence of its own, "The order doesn't matter.": all the work said before it)
            self.reading.free_said.append((w.source(a, b), piece, mine or self.reading.frames[:first_frame]))
        self._again(w, first_frame)
        w.use_framing()
        for a, b in w.unread():
            self.reading.unread.append((w.source(a, b), self._why(w, a, b)))
        self.reading.remarks.extend(w.asides)  # chit-chat only ("my boss asked", "lol"): a remark
        for f in self.reading.frames[first_frame:]:
            for s in f.missing:
                self.reading.unread.append((f.text, f"no robot of the team can do {_an(s)} {s} inspection"))
            for mnt in f.mentions:
                if mnt.kind == "unknown" and mnt.why:
                    self.reading.unread.append((mnt.said, mnt.why))
                elif mnt.kind == "unknown":
                    have = ", ".join(placefind.pois(self.team)) or "none"
                    self.reading.unread.append((mnt.said, f"the team has no such place (its points of interest: {have})"))

    def _both_kinds(self, w: Words, items: list[Item]) -> None:
        """"POI 1 needs both", "the cone gets both": after a place, "both" with no noun is both
        kinds of work (every sense), not both places ("Spot-IR gets both" is left to the places)."""
        for a, b, _m in w.find(r"(?:needs?|gets?|requires?|wants?|deserves?|should get|must get)\s+both(?=\s*(?:$|[,;:)]|\s+(?:too|as well|please|and|but|then)\b))",
                               free=True):
            start = max([i for i in range(a) if w.tokens[i] in (",", ";", ":", "(")], default=-1) + 1
            said = [m for m in placefind.find(w, self.team, start, a, self.aliases) if m.kind in ("explicit", "all")] + [
                it for it in items if it.kind == "place" and start <= it.lo < a]
            if not said or any(it.kind == "agent" and start <= it.lo < a for it in items):
                continue
            w.use(b - 1, b)
            items.append(Item(b - 1, b, "all"))

    def _no_order(self, w: Words) -> None:
        """"apart from that there is no ordering", "there is no other ordering": no order but those said; "there are no ordering
        constraints between the tasks at all": a free order, checked against the orders read."""
        for a, b, m in w.find(r"(?:(?:and\s+)?(apart from that|otherwise|beyond that|other than that|besides that)\s*,?\s*)?there\s+(?:is|are|'s)\s+no\s+(other\s+|further\s+|additional\s+)?"
                              r"(?:ordering|order|sequencing|sequence)(?:\s+(?:constraints?|requirements?|rules?))?"
                              r"(?:\s+(?:between|among)\s+(?:the\s+)?(?:tasks|inspections|jobs|pois|points of interest))?(?:\s+at all)?", free=True):
            w.use(a, b)
            if not (m.group(1) or m.group(2)):  # "there is no other ordering": none but those said
                self.reading.any_order.append(w.source(a, b))

    def _free_orders(self, w: Words) -> None:
        """A free order said of a scope: among the work at places ("at POI 1 the order is free",
        "sensors in any order at each") or between places ("the order between the two points does
        not matter", "start at whichever POI you like"); checked against the orders read."""
        for a, b, m in w.find(_SCOPED_FREE, free=True):
            named = [p for mn in placefind.find(w, self.team, a, b, self.aliases) if mn.kind in ("explicit", "all") for p in mn.places]
            places = tuple(dict.fromkeys(named)) or tuple(placefind.pois(self.team))
            w.use(a, b)
            self.reading.free_orders.append((w.source(a, b), "between" if m.group("across") else "within", places))

    def _step_refs(self, w: Words) -> list[tuple[int, int, str, int]]:
        """"2) visual @ POI 2 (after 1)", "3) photo of POI 1, after step 2": an item of a numbered
        list said after (or before) another by its number: (lo, hi, "after" | "before", number)."""
        out = []
        for a, b, m in w.find(r"\(\s*(after|following|before)\s+(?:(?:step|item|task|no|number)\s+|#\s*)?(\d)(?:\s+(?:is\s+)?(?:done|finished|complete))?\s*\)|"
                              r"(after|following|before)\s+(?:step|item|task|number|#)\s*(\d)", free=True):
            if not re.search(r"(?:^|\s)\d\s*\)", w.joined(0, a)):
                continue  # no numbered list before it
            w.use(a, b)
            lab = m.group(1) or m.group(3)
            out.append((a, b, "before" if lab == "before" else "after", int(m.group(2) or m.group(4))))
        return out

    def _relate_steps(self, w: Words, first_frame: int, refs: list[tuple[int, int, str, int]]) -> None:
        """The relations `_step_refs` read, between the work of the numbered items."""
        marks = sorted(self._list_marks)
        number = {a: next((int(t) for t in w.tokens[a:b] if t.isdigit()), -1) for a, b in marks}

        def work(lo: int, hi: int) -> list[int]:
            return [i for i in range(first_frame, len(self.reading.frames)) if lo <= self.reading.frames[i].lo < hi
                    and self.reading.frames[i].kind == "inspect" and not self.reading.frames[i].negative]

        spans = {number[a]: (a, marks[j + 1][0] if j + 1 < len(marks) else len(w)) for j, (a, _b) in enumerate(marks)}
        for a, b, lab, n in refs:
            own = next((num for num, (lo, hi) in spans.items() if lo <= a < hi), None)
            mine, theirs = (work(*spans[own]) if own is not None else []), (work(*spans[n]) if n in spans else [])
            if not mine or not theirs or own == n:
                self.reading.unread.append((w.source(a, b), "which step? no numbered item of work has that number"))
                continue
            self.reading.relations.extend((x, y) if lab == "after" else (y, x) for x in theirs for y in mine)

    def _again(self, w: Words, first_frame: int) -> None:
        """"At the bucket, IR then RGB again": "again" beside work said in full at places where no
        work of its senses was asked before is "as before", no second task; said of work asked
        already (or beside a reference back) it is left unread."""
        mine = [f for f in self.reading.frames[first_frame:] if not f.negative]
        work = [f for f in mine if f.kind == "inspect" and f.senses]
        named = {p for f in mine for m in f.mentions if m.kind == "explicit" for p in m.places}
        if not work or not named or any(m.kind != "explicit" for f in mine for m in f.mentions):
            return
        earlier = self.reading.frames[:first_frame]
        if any(m.kind != "explicit" for g in earlier for m in g.mentions):
            return
        asked = {(x, p) for g in earlier if g.kind == "inspect" and not g.negative for x in g.senses for m in g.mentions for p in m.places}
        if {(x, p) for f in work for x in f.senses for p in named} & asked:
            return
        for a, b, _m in w.find(r"(?:once\s+)?again|once more", free=True):
            w.use(a, b)

    def _sense_scope(self, w: Words, mine: list[Frame]) -> None:
        """"Using the thermal imager, survey POI 1", "Inspect every POI apart from POI 2, visually and
        thermally": a piece that names only senses gives them to the sentence's work that names none."""
        fronted = r"(?:using|with|via|through|by means of|employing)\b"
        # ("Using only the infrared Spot, check ...": a robot said as the instrument is the work's robot too)
        related = {i for rel in (*self.reading.relations, *self.reading.then_pairs) for i in rel}
        ordered = {id(self.reading.frames[i]) for i in related}
        # ("POI 1 first, then POI 2, both sensors at each": "at each" is the places of that work, one by
        # one; "visual before thermal at each" is an order, not senses for the work)
        # ("Of the thermal readings, only the one at the bucket", "IR scans: just POI 2": work named as
        # a whole, then the part of it wanted: its senses are the places' work, not work of their own)
        partitive = [f for f in mine if f.action and (f.senses or f.all_senses) and not (f.mentions or f.negative or f.same or f.agent)
                     and (_PARTITIVE.match(f.text.lower()) or w.tokens[f.hi:f.hi + 1] == [":"])
                     and any(g.lo > f.lo and g.mentions and not (g.senses or g.all_senses) for g in mine)]
        for f in partitive:
            left_out = [g for g in mine if g.lo > f.lo and g.negative and g.mentions and not (g.senses or g.all_senses)]
            if left_out:
                # "Of the thermal readings, none at the bucket": the work said, but not of its senses at those places
                for g in left_out:
                    g.kind, g.senses, g.all_senses = "inspect", list(f.senses), f.all_senses
                return
        scopes = [f for f in mine if (f.senses or f.all_senses) and (not (f.action or f.negative or f.same) or f in partitive)
                  and (not f.mentions or (all(m.kind == "ref" and m.said in _EACH_OF_THEM for m in f.mentions)
                                          and id(f) not in ordered and not (f.first or f.in_order)))
                  and (not f.agent or re.match(fronted, f.text.lower())) and f.kind == "inspect"]
        work = [f for f in mine if f not in scopes and (f.kind == "inspect" or (f.kind == "places" and partitive))
                and not f.senses and not f.all_senses and not f.negative and (f.action or f.mentions)]
        sensed = [f for f in mine if f not in scopes and f.kind == "inspect" and f.senses and not f.negative and (f.action or f.mentions)]
        # ("..., with the RGB before the IR at each one": a sense in an ordering is work, not an instrument)
        instrument = len(scopes) == 1 and re.match(fronted, scopes[0].text.lower()) is not None \
            and not scopes[0].first and not scopes[0].in_order and not any(self.reading.frames[i] is scopes[0] for i in related)
        if instrument and not work and sensed and set(scopes[0].senses) <= {s for f in sensed for s in f.senses} and not scopes[0].missing:
            # "Using the IR camera, thermally characterize both POIs": the instrument agrees with the work's own sense
            scopes[0].kind = "senses"
            for f in sensed:
                f.agent = f.agent or scopes[0].agent
            return
        if len(scopes) != 1 or not work or any(g.group == scopes[0].group for g in work):
            return
        if all(f.first and not f.action for f in work) and any(g.kind == "places" for g in mine):
            return  # "IR and RGB, both POIs, POI 2 first": the senses are the places' work, the place first orders it
        if any(self.reading.frames[i] is scopes[0] for pair in (*self.reading.then_pairs, *self.reading.relations) for i in pair):
            # "Do IR then RGB at each POI, POI 2 first", "POI 1 first, then POI 2, with thermal before
            # visual at each": a sense in an order is work, never the others' sense
            return
        for f in work:
            f.kind, f.senses, f.all_senses = "inspect", list(scopes[0].senses), scopes[0].all_senses
            f.missing = f.missing + scopes[0].missing
            f.agent = f.agent or scopes[0].agent
        scopes[0].kind, scopes[0].missing = "senses", []

    def _robots_listed(self, said: str) -> bool:
        """Has the text said a first robot or named robots, which "the second" or "the latter" is one of?"""
        return bool(_ROBOT_FIRST.search(said)) or len({rid for pat, rid in self.robot_names if re.search(r"\b" + pat + r"\b", said)}) > 1 \
            or len(re.findall(r"\b(?:robot|spot|unit|agent|dog|bot)s?\b", said)) > 1

    def _taken_back(self, w: Words) -> int | None:
        """Where the clauses that only take back what was said before start ("ignore that", "scratch
        that, it doesn't apply today", "never mind that rule"), their words used; or None."""
        bounds = [-1] + [i for i, t in enumerate(w.tokens) if t in _CLAUSE_STOPS] + [len(w)]
        start, lead = None, None
        for c0, c1 in itertools.pairwise(bounds):
            if c0 + 1 >= c1:
                continue
            clause = w.joined(c0 + 1, c1)
            if any(w.used[c0 + 1:c1]):
                pass
            elif _TAKE_BACK.fullmatch(clause):
                start = (c0 + 1 if lead is None else lead) if start is None else start
                continue
            elif start is None and re.fullmatch(_INTERJECTION, clause):
                lead = c0 + 1 if lead is None else lead  # "..., no wait, ignore that"
                continue
            if start is not None:
                return None  # what follows says more: a correction, left to the readers of corrections
            lead = None
        if start is not None:
            w.use(start, len(w))
        return start

    def _after_sentence_before(self, w: Words) -> str | None:
        """"Visual survey of POI 2 is to follow it.", "The photo comes after that.": the sentence's
        work after that of the sentence before (its words used; the order is related once read)."""
        found = w.find(_FOLLOWS_IT, free=True)
        if not found or found[-1][1] != len(w) or found[-1][0] == 0 or any(w.used[: found[-1][0]]) \
                or re.search(r"\b(?:then|after|before|first|once|when|until|and|or|but|not|never)\b", w.joined(0, found[-1][0])):
            return None
        a, b, _m = found[-1]
        w.use(a, b)
        return w.source(a, b)

    def _follow_sentence_before(self, k: int, first_frame: int, said: str) -> None:
        frames = self.reading.frames
        mine = [i for i in range(first_frame, len(frames)) if frames[i].kind == "inspect" and not frames[i].negative]
        before = [i for i in range(first_frame) if frames[i].sentence == k - 1 and frames[i].kind == "inspect" and not frames[i].negative]
        if not mine or not before:
            self.reading.unread.append((said, "an order said of the work before, but no work was said before it"))
            return
        self.reading.relations.extend((x, y) for x in before for y in mine)

    def _completes_sentence_before(self, k: int, first_frame: int) -> None:
        """"POI 1 first, POI 2 second. Both sensors at each.": senses said alone (at most "at each")
        are those of the places the sentence before ordered with no work said; "All the IR work first,
        then all the RGB work. Both POIs, both sensors.": places said alone are those of the work the
        sentence before ordered with no places (the senses said with them add nothing new; the work
        must be said as wholes: after "Thermal first, then visual." at each place or all of one first?)."""
        frames = self.reading.frames
        mine, before = frames[first_frame:], [f for f in frames[:first_frame] if f.sentence == k - 1]
        if not mine or not before or any(f.negative or f.same or f.agent for f in (*mine, *before)) \
                or any(first_frame <= i for rel in (*self.reading.relations, *self.reading.then_pairs) for i in rel if mine[0].kind != "inspect"):
            return
        each = all(m.kind == "ref" and m.said in _EACH_OF_THEM for m in mine[0].mentions)
        senses_only = mine[0].kind == "inspect" and (mine[0].senses or mine[0].all_senses) and each \
            and all(f.kind == "places" for f in mine[1:])
        unsensed = all(f.kind in ("inspect", "places") and not (f.senses or f.all_senses) and f.mentions
                       and all(m.kind == "explicit" for m in f.mentions) for f in before)
        if senses_only and unsensed and len(before) > 1:
            for f in before:
                f.senses, f.all_senses = list(mine[0].senses), mine[0].all_senses
                f.kind, f.action, f.scope = "inspect", True, False
            mine[0].kind = "senses"
            return
        placed = [f for f in mine if f.kind == "places" and f.mentions and all(m.kind in ("explicit", "all") for m in f.mentions)]
        said = {x for f in before for x in f.senses}
        rest = [f for f in mine if f not in placed]
        if len(placed) == 1 and len(mine) <= 2 and all(f.kind == "inspect" and not f.action and not f.mentions and set(f.senses) <= said for f in rest) \
                and all(f.kind == "inspect" and f.senses and not f.mentions and f.any_ for f in before) and len(before) > 1 \
                and not any(first_frame <= i for rel in (*self.reading.relations, *self.reading.then_pairs) for i in rel):
            for f in before:
                f.mentions = list(placed[0].mentions)
            del frames[first_frame:]

    def _said_not_planned(self, w: Words) -> None:
        """What the plan cannot carry, reported and never read as something else: a robot as what is
        inspected ("I just want to film both robots": "spots" may be the places, so only a robot's
        name or a noun no place goes by), a number of robots to use ("Use one robot"; the work's
        senses say which robots it needs), and a correction of what was just said ("a heat image of
        POI 1, actually POI 2", "Correction: POI 2")."""
        names = "|".join(pat for pat, _rid in self.robot_names)
        for a, b, _m in w.find(_INSPECTED + r"(?:" + _ROBOT_NOUN + "|" + names + r")(?!\s+(?:to|'s)\b)", free=True):
            w.use(a, b)
            self.reading.unread.append((w.source(a, b), "a robot is what is inspected here: say which point of interest to inspect"))
        for a, b, _m in w.find(_ROBOTS_TO_USE, free=True):
            w.use(a, b)
            self.reading.unread.append((w.source(a, b), "a number of robots to use: the plan uses the robots the work needs"))
        n = len(w)
        for a, b, _m in w.find(_ONE_ROBOT_ALONE, free=True):
            # "Only one robot.", "Just one of the dogs, please.": said of no place or time, how many
            # robots to use (the rule is read only with its place or time: "only one robot per POI")
            # (not after a colon: "Each POI: one robot only" says its place before it)
            if (a == 0 or w.tokens[a - 1] in _CLAUSE_STOPS - {":"}) and (b == n or w.tokens[b] in _CLAUSE_STOPS):
                w.use(a, b)
                self.reading.unread.append((w.source(a, b), "a number of robots to use: the plan uses the robots the work needs"))
        for a, b, _m in w.find(_CORRECTION, free=True):
            w.use(a, b)
            self.reading.unread.append((w.source(a + 1, b), "a correction of what was said: say once what is meant"))
        for a, b, _m in w.find(_CORRECTION_LABEL, 0, min(len(w), 4), free=True):
            if a == 0:  # (what it corrects is not said; never a label that says nothing)
                w.use(a, b)
                self.reading.unread.append((w.source(a, b), "a correction of what was said: say once what is meant"))

    def _labels(self, w: Words) -> None:
        """"Note:", "Important:", "Tasks:", "(1)", "There are": words that say nothing themselves."""
        self._intro = False
        self._list_marks = []
        # "Order: visual @ POI 2 before thermal @ POI 2", "Only ordering rule: ...": the order said after it,
        # where an item starts ("order: any" says a free order, read with the other free orders)
        # ("Lab note, run 3:", "Trial 7:", "Field log:": a record's heading)
        for pattern in (HEADING + r"\s*:",
                        _ORDER_LABEL,
                        _ORDER_IS,
                        # "Sequence at each POI: RGB pass, then IR pass": the label word only; its places are the sentence's scope
                        r"(?:the\s+)?(?:order|ordering|sequence|sequencing)(?=\s+(?:at|for|on)\s+(?:each|every|both|all)\b[^:;,.]{0,30}:)",
                        r"(?:note|important|constraint|constraints|rule|rules|requirement|requirements|tasks|task list|checklist|check list|to do|todo|plan|"
                        r"also note|please note|reminder|ps|nb|the job|job|mission|goal|the task|task|the tasks|the plan|the mission|the goal|"
                        r"objectives?|the objective|aim|deliverables?|request|scope)\s*(?::|[—–]|-(?=\s))",
                        r"\(\s*(?:\d+|[a-h]|i|ii|iii|iv)\s*\)|\d+\s*\)|[a-h]\s*\)",
                        # "Checklist item 4:", "Item 5 (POI 2) ...": an item of the user's own list, named by what follows
                        r"(?:(?:checklist|check list|list|action|agenda|to-?do|work)\s+)?item\s*(?:no\s*|#\s*)?\d+\s*(?::|[—–]|-(?=\s)|(?=\())",
                        r"(?:there (?:are|is)|we (?:have|'ve got)|we've got|you have|here are)\b",
                        # "For today the work is:", "Today's tasks are -": a lead-in to the list after it
                        r"(?:(?:for\s+)?today\s+)?(?:the|our|today\s*'s|your)\s+(?:work|job|jobs|tasks?|plan)(?:\s+for\s+today)?\s+(?:is|are|will be)\s*(?::|[—–])",
                        r"(?<!things )out there|over there|in the field|on site"):
            for a, b, _m in w.find(pattern, free=True):
                if pattern is _ORDER_LABEL and a > 0 and w.tokens[a - 1] not in (",", ";", ":", "(", ")"):
                    continue  # "nothing fancy about sequencing - ...": not a label
                if pattern is _ORDER_IS and a > 0 and w.tokens[a - 1] not in (",", ";", ":", "(", ")", "and", "so"):
                    continue  # (where a clause starts)
                if pattern in (_ORDER_LABEL, _ORDER_IS) and re.match(r"\(?\s*\d+\s*\)", w.joined(b, b + 3)):
                    continue  # "Sequence: 1) ... 2) ...": items in turn, which is not read: left unread, never dropped
                if w.tokens[a].isdigit() and a > 0 and w.tokens[a - 1] in (",", "-", "poi", "point", "site", "target", "location", "no"):
                    continue  # "(12, 4)": coordinates, "(... at POI 2)": a place's number, not a list number
                if re.fullmatch(r"[a-h]", w.tokens[a]) and a > 0 and w.tokens[a - 1] not in (",", ";", ":", "."):
                    continue  # "b)" is a list letter only where an item starts ("..., b) photos of POI 2")
                w.use(a, b)
                self._intro = self._intro or pattern.startswith("(?:there")
                if pattern.startswith(r"\(\s*(?:\d"):
                    self._list_marks.append((a, b))  # "1) heat scan poi_2 2) photograph poi_2": each number starts an item

    def _around_capacity(self, w: Words, a: int, b: int, verdict: str) -> None:
        """A time phrase or a reason said in a clause of its own next to a capacity statement
        ("At any time, at most one robot ...", "The POIs are small, so only one robot fits")."""
        bounds = [i for i, t in enumerate(w.tokens) if t in (",", ";", ":", "-", "–", "—")]
        close = next((i for i in range(b + 1, len(w)) if w.tokens[i] == ")"), None) if w.tokens[b:b + 1] == ["("] else None
        if verdict == "exclusive" and close is not None and not any(w.used[b:close]) and re.fullmatch(_ONE_BOUND, w.joined(b + 1, close)):
            w.use(b, close + 1)  # "sharing not permitted (max 1 robot)": the rule's bound said again
        if b < len(w) and w.tokens[b] in (",", ";", "-", "–", "—"):
            # "..., otherwise they get in each other's way", "..., they won't collide": the rule's reason
            end = min([i for i in bounds if i > b] + [len(w)])
            if not any(w.used[b + 1:end]) and re.fullmatch(REASON, w.joined(b + 1, end)):
                w.use(b, end)
        before = max([i for i in bounds if i < a], default=-1)
        if re.fullmatch(_FRONTED_REASON, w.joined(before + 1, a)):
            w.use(before + 1, a)  # "for space reasons a POI can take only one robot": the rule's reason
        if before < 0:
            return
        prev_stop = max([i for i in bounds if i < before], default=-1)
        body = w.joined(prev_stop + 1, before)
        if re.fullmatch(r"(?:and\s+)?at (?:any|all) (?:given |one )?(?:time|times|moment|point)|at all times|always|" + _FRONTED_REASON, body):
            w.use(prev_stop + 1, before + 1)
        elif w.tokens[a] == "so" and not self._has_content(w, prev_stop + 1, before) and reason(body) in (None, verdict):
            # the reason of the rule; the places it names are still what "them" refers to later
            keep = [(m.lo, m.hi) for m in placefind.find(w, self.team, prev_stop + 1, before, self.aliases)]
            for i in range(prev_stop + 1, before + 1):
                if not any(lo <= i < hi for lo, hi in keep):
                    w.use(i, i + 1)

    def _reasons_of_the_rule(self, w: Words) -> None:
        """"Only one robot per POI. The reason is that the POIs are small.": a clause of room or harm
        that goes with the rule (or leave) read so far is its reason; at odds with it, it is left unread."""
        verdict = "exclusive" if self.reading.capacity else "permitted" if self.reading.permitted else None
        if verdict is None:
            return
        bounds = [-1] + [i for i, t in enumerate(w.tokens) if t in (",", ";", ":", "(", ")", "-", "–", "—")] + [len(w)]
        for lo, hi in itertools.pairwise(bounds):
            if lo + 1 < hi and not any(w.used[lo + 1:hi]) and reason(w.joined(lo + 1, hi), tuple(p for p, _r in self.robot_names)) == verdict:
                w.use(lo + 1, hi)
                self.reading.remarks.append(w.source(lo + 1, hi))

    def _has_content(self, w: Words, lo: int, hi: int) -> bool:
        body = w.joined(lo, hi)
        return bool(re.search(r"\b(?:" + ACTION_VERBS + "|" + ACTION_NOUNS + r")\b", body)) or any(
            t in ALL_SENSE_WORDS for t in w.tokens[lo:hi])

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


#: a verb of inspecting before what it inspects ("film both robots")
_INSPECTED = (r"(?:" + ACTION_VERBS + "|" + "|".join(v for vs in SENSE_VERBS.values() for v in vs) + r")\s+"
              r"(?:(?:the|both|all|our|your|two|these|those|of|each|either|my)\s+){0,3}")
#: nouns for a robot that no place goes by (not "spots")
_ROBOT_NOUN = r"(?:robots?|dogs?|bots?|units?|machines?|drones?|agents?)"
#: "Use one robot", "with just one of the dogs" (not "one robot per POI", "one robot at a time": the rule)
_ROBOTS_TO_USE = (r"(?:use|using|employ|employing|deploy|deploying|send|sending|with)\s+(?:only\s+|just\s+)?"
                  r"(?:one|a single|a|1|single|one single)\s+(?:of\s+(?:the|our|your|my)\s+(?:\w+\s+)?)?(?:robots?|dogs?|bots?|units?|machines?|spots?)"
                  r"(?!\s+(?:per|at|in|for|on)\b)(?!(?:\s+[^\s,;:]+){0,6}\s+(?:at a time|at once|at any (?:one )?time|per|each|simultaneously)\b)")
#: "Only one robot.", "one robot only, please" as a clause of its own
_ONE_ROBOT_ALONE = (r"(?:(?:only|just)\s+(?:one|a single|1)\s+(?:of\s+(?:the|our|your|my)\s+(?:two\s+)?)?(?:robots?|dogs?|bots?|units?|machines?|spots?)|"
                    r"(?:one|a single|1)\s+(?:robot|dog|bot|unit|machine|spot)\s+(?:only|alone))(?:\s*,?\s*please)?")
_CLAUSE_STOPS = frozenset(",;:()-–—")
#: ", actually POI 2", "- no wait, the second", ", or rather a photo"
_CORRECTION = r"(?:,|-|–|—|;|\()\s+(?:no\s+)?(?:actually|wait|correction|scratch that|make that|or rather)(?=\s+[a-z0-9])"
#: "Correction: POI 2." opening a sentence
_CORRECTION_LABEL = (r"(?:correction|corrections|update|edit|amendment|revision|erratum|change of plans?|scratch that|ignore (?:that|the above))"
                     r"(?=\s+(?::|-|–|—|,))")


#: "Order:", "Only ordering rule:", "Job order -": a label of the order said after it
#: "The order is: POI 2 first, then POI 1", "the sequence should be ...": the order said after it
_ORDER_IS = (r"(?:the\s+)?(?:order|sequence|ordering|sequencing)(?:\s+of\s+(?:work|the work|tasks|the tasks|things|events))?\s+"
             r"(?:is|should be|will be|must be|has to be|needs to be|i want is|we want is|i'd like is|we'd like is)(?:\s*:)?"
             r"(?!\s*(?:any|free|open|flexible|optional|none|whatever|either|not|unimportant|irrelevant|immaterial|of no|up to|left|unconstrained|important)\b)(?=\s+\S)")

_ORDER_LABEL = (r"(?:the\s+)?(?:only\s+)?(?:(?:job|work|task|field|run|mission|visit|inspection|execution)\s+)?(?:order|ordering|sequence|sequencing|precedence)"
                r"(?:\s+of\s+(?:ops|operations|work|tasks|jobs|events|visits|play))?(?:\s+(?:rules?|constraints?|requirements?))?\s*(?::|[—–]|-(?=\s))"
                r"(?!\s*(?:any|free|open|flexible|optional|none|whatever|either|doesn't|doesnt|does not|don't|dont|not|n\s*/\s*a|nil|irrelevant|immaterial|unimportant)\b)")


#: "each one only after the previous is done": each piece of work after the one said before it
_EACH_AFTER_PREVIOUS = (r",?\s*each(?: one)? (?:only )?(?:after|once|when) the (?:previous|last|one before|preceding)(?: one)?"
                        r"(?: (?:is|has been|was|are) (?:done|finished|complete|completed|over))?")


#: a free order with its scope (see `Reader._free_orders`): "across" names a free order between places
_LEFT_TO = r"(?:left\s+(?:up\s+)?to|up\s+to)\s+(?:you|us|them|(?:the\s+)?(?:scheduler|planner|robots|system|team|operator|optimizer|optimiser))"
#: "at your discretion", "at operator discretion": the order is left to whoever runs the work
_AT_DISCRETION = r"at\s+(?:the\s+)?(?:your|their|our|(?:operator|scheduler|planner|team|robots?)(?:\s*'s|s\s*')?)\s+discretion"
_FREE = r"(?:is\s+(?:free|open|flexible|up to you|not important|unimportant|" + _LEFT_TO + r")|(?:does not|doesn't|do not|don't)\s+matter|can be anything)"
_PLACE_WORDS = r"(?:pois?|points?(?: of interest)?|places?|spots?|sites?|locations?|targets?)"
_SCOPED_FREE = (r"(?:at|for|on|within|inside)\s+(?:\S+\s+){1,4}?,?\s*(?:the\s+)?(?:order|sequence)\s+" + _FREE + r"|"
                r"(?:the\s+)?(?:order|sequence)\s+(?:at|for|on|within)\s+(?:\S+\s+){1,4}?" + _FREE + r"|"
                # ("sensors in any order at each": the work of the senses, not an instrument of none)
                r"(?:(?:the\s+)?(?:two\s+|both\s+)?(?:sensors|modalities|cameras|checks|measurements|readings|inspections|tasks)\s+)?"
                r"(?:in\s+)?(?:any|either|whatever)\s+order\s+at\s+each(?:\s+(?:one|" + _PLACE_WORDS + r"))?|"
                r"at\s+each(?:\s+(?:one|" + _PLACE_WORDS + r"))?\s*,?\s+in\s+(?:any|either|whatever)\s+order|"
                r"(?P<across>(?:the\s+)?(?:order|sequence)\s+(?:between|among|across|of)\s+(?:the\s+)?(?:two\s+|both\s+)?" + _PLACE_WORDS + r"\s+" + _FREE + r"|"
                r"(?:start|begin)\s+(?:at|with)\s+(?:whichever|either|any)\s+(?:one|" + _PLACE_WORDS + r")(?:\s+(?:you like|you want|you prefer|first))?)")


#: work said to go at any time: "can happen whenever", "may be done at any time", "whenever it likes"
_WHENEVER = (r"(?:(?:can|may|could|should)\s+(?:happen|be done|go|run|take place|come|be taken|be made|start|be scheduled|be fitted in|slot in)"
             r"\s+(?:whenever|at any time|any time|anytime)|whenever)"
             r"(?:\s+(?:it|they|you|he|she|the scheduler|the planner)\s+(?:likes?|wants?|pleases?|prefers?|chooses?|sees? fit)"
             # "whenever suits", "whenever it suits them", "whenever's convenient"
             r"|\s+(?:(?:it|that)\s+)?suits(?:\s+(?:you|them|it|the robots|the team))?|\s*(?:'s|is)\s+(?:convenient|easiest|best))?"
             r"(?=\s*(?:[,;:.)]|$)|\s+(?:and|but)\b)")

#: leave to go before ("may start before", "can go ahead of", "is allowed to come before"); "may only start
#: before" asks for that order and is left to the order readers
_MAY_PRECEDE = (r"(?:may|can|could|might|is allowed to|are allowed to|is free to|are free to|is permitted to|are permitted to)\s+"
                r"(?:(?:(?:start|begin|go|come|happen|run|be done|take place|be taken|be made)\s+)?(?:before|ahead of|prior to|earlier than)|precede)")


#: an order said to be free as a phrase of its own ("in any order", "in no particular order", "the
#: order doesn't matter", "no ordering constraints"); `_OF_THE_REST` before it limits it to the rest
_FREE_SAID = (r"\(\s*(?:in\s+)?(?:any|whatever|whichever|either) (?:order|sequence)\s*\)|"
              r"in (?:any|whatever|whichever|either|no particular|any particular) (?:order|sequence)(?:\s+whatsoever|\s+at all)?|"
              r"no (?:ordering|order|sequencing|sequence)(?:\s+(?:between|among|across|of)\s+(?:the\s+)?(?:(?P<between>pois|points(?: of interest)?|places|locations|sites)|tasks|inspections))?"
              r"(?=\s*(?:,|;|:|\)|$|and\b|but\b))|"
              r"(?:there are\s+)?no (?:ordering|order|sequence|sequencing|timing) (?:constraints?|requirements?|preferences?|rules?)|"
              r"(?:the\s+)?(?:order|sequence) (?:doesn't|doesnt|does not|won't|wont|will not) matter|(?:the\s+)?(?:order|sequence) is (?:not important|unimportant|up to you)|"
              + ORDER_NOT_MATTERING)
_OF_THE_REST = r"\b(?:others|rest|remaining|otherwise|apart from that|beyond that|besides that|other than that|aside from that)\b(?!.*[;:])"


#: an order said to be free, outside "in any order" ("..., any order, ...", "either order is fine", "order: any")
_ANY_ORDER = (r"(?:(?:any|either|whatever|whichever)\s+(?:order|sequence)(?:\s+whatsoever)?|"
              # "either one first", "whichever first": either may go first (never "whichever is nearer first", a rule)
              r"(?:either|whichever)(?:\s+(?:one|of them|of the two))?\s+(?:first|(?:can|may|could)\s+go\s+first|goes\s+first)|"
              # "the schedule is unconstrained", "the order is left to the scheduler": no order at all
              r"(?:the\s+)?(?:schedule|timing|sequencing|ordering|order|sequence)\s+(?:is\s+)?(?:unconstrained|" + _LEFT_TO + r"|" + _AT_DISCRETION + r")|"
              r"(?:the\s+)?(?:schedule|timing|sequencing|ordering)\s+is\s+(?:free|open|flexible)|"
              # "no sequencing needed", "nothing fancy about sequencing"
              r"no (?:sequencing|ordering|order|sequence)\s+(?:is\s+)?(?:needed|required|necessary|wanted)|"
              r"(?:there(?:'s| is)\s+)?nothing (?:fancy|special|particular|complicated|tricky) (?:about|regarding|with|on) (?:the\s+)?(?:sequencing|ordering|order|sequence)|(?:the\s+)?(?:order|sequence)\s*(?::\s*(?:any|free|open|flexible|optional|whatever|" + NO_VALUE + r")|(?:is\s+)?(?:free|open|flexible|optional))|"
              r"no (?:particular|specific|set|fixed|required) (?:order|sequence))(?:\s+(?:is|are|would be|will do|works)(?:\s+(?:fine|ok|okay|good|acceptable|allowed))?)?")


#: a bound of one robot said again after a rule of one robot at a place ("(max 1 robot)", "(at most one unit per POI)")
_ONE_BOUND = (r"(?:max|maximum|max\.|at most|no more than|only|just)\s+(?:1|one|a single)(?:\s+(?:robot|unit|dog|spot|bot|machine|agent)s?)?"
              r"(?:\s+(?:per|at a|at each|at any one|on a|on each)\s+(?:poi|point(?: of interest)?|site|place|spot|location))?(?:\s+at (?:a|any one|any) time)?")


#: a reason said before a rule in its own clause ("for space reasons", "to be safe", "because of the tight space")
_FRONTED_REASON = (r"(?:(?:and|but|so)\s+)?(?:for (?:\w+\s+)?(?:reasons?|safety)|for safety's sake|to (?:be safe|stay safe|be on the safe side|avoid (?:any\s+)?"
                   r"(?:collisions?|crashes|interference))|(?:because of|due to|owing to|given) (?:the\s+)?(?:\w+\s+)?(?:space|safety|room|collisions?|reasons?))")


def _unknown(token: str) -> bool:
    """A word one slip from a constraint or function word ("neer": never or need) that no table of the
    parser spells, no aside and no common word near a domain word: it may have been either."""
    return token.isalpha() and len(token) > 2 and token not in spelling.known_words() and not asides.is_aside(token) \
        and token not in NEAR_DOMAIN_WORDS and bool(spelling.one_edit(token) & (CONSTRAINT_WORDS | FUNCTION_WORDS))


def _an(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"


#: "... is to follow it", "... comes after that" closing a sentence: after the work of the sentence before
_FOLLOWS_IT = (r"(?:(?:is to|are to|must|should|will|shall|has to|have to|needs to|need to)\s+)?"
               r"(?:follows?|comes? after|goes? after|happens? after|(?:be\s+)?done after)\s+(?:it|that|this|them|those|these)")


#: "thermal cam -> poi_2": an arrow before places sends the work there (before work it may be an order, left as said)
_ARROW_TO_PLACE = re.compile(r"\s*(?:->|=>|\u2192|\u21d2)\s*(?=(?:pois?|points?|locations?|sites?|targets?|both|all|every|each|[a-z]+[_ ]?\d+|"
                             r"the\s+(?:\w+\s+)?(?:pois?|points?(?: of interest)?|locations?|sites?|targets?|spots?))\b)", re.I)

#: a sentence that the work said may overlap in time: "They can run at the same time", "the two may work in parallel"
_RUN_TOGETHER = (r"(?:and\s+|but\s+)?(?:they|both|both of them|the two|the two of them|the robots|both robots|the two robots|these|those)\s+(?:can|may|could|are free to|are allowed to|are welcome to)\s+"
                 r"(?:run|work|go|operate|happen|proceed|be done)\s+(?:at the same time|simultaneously|in parallel|concurrently|at once)(?:\s*,?\s*(?:that's|that is)\s+(?:fine|ok|okay))?")
#: a heading that names the job before the colon of its list ("Measurements required:", "Checks
#: needed:", "Scope of work:", "Scope of this audit:"): the work is what follows it
_WORK_HEADING = (r"^(?:(?:the\s+)?(?:work|tasks|jobs|inspections|measurements|checks|scans|readings|observations|captures)"
                 r"\s+(?:required|needed|requested|wanted|to do|to be done|to perform)|scope(?:\s+of\s+(?:the\s+|this\s+|today's\s+)?"
                 r"(?:work|job|audit|request|task|mission|survey|inspection|visit|run|trial|session))?)\s*:")

#: a place left open before a rule of one robot at a time ("whichever POI it is, ..."): the rule is of every place
_ANY_PLACE = (r"(?:and\s+)?(?:whichever|whatever|no matter which|regardless of which)\s+(?:poi|point(?: of interest)?|place|site|spot|location)"
              r"(?:\s+it\s+is|\s+they\s+are\s+at|\s+it\s+may be)?(?=\s*,)")

#: the whole of the work, said of places ("everything at both POIs")
_EVERYTHING = re.compile(r"^(?:(?:please|just|then|and)\s+)*(?:do\s+|perform\s+|run\s+)?(?:everything|all (?:the )?(?:work|tasks|jobs|inspections|checks))"
                         r"(?=\s+(?:at|on|for|in)\b)(?!.*\b(?:is|are|was|were|has|have|be|been|gets?|done|finished|complete|completed|over)\b)")

#: "IR POI 1 -> RGB POI 1 -> IR POI 2": an arrow between steps of work (not before a place) is "then"
_ARROW_THEN = re.compile(r"\s*(?:->|=>|\u2192|\u21d2)\s*")


#: a place alone before an arrow labels what follows it ("first point of interest -> IR + VLM")
_PLACE_ONLY = re.compile(r"(?:the\s+)?(?:(?:first|second|near|nearer|nearest|far|farther|farthest|further|closer|closest|hot|cold|warm|other|last)\s+)?"
                         r"(?:pois?|points? of interest|points?|locations?|sites?|targets?|spots?)(?:\s*[#_-]?\s*\d+)?|poi_?\d+", re.I)


def _arrows_then(text: str) -> str:
    """Arrows between steps of work are "then"; arrows after places ("first point of interest -> IR
    + VLM") label the work at each, as said."""
    arrows = list(_ARROW_THEN.finditer(text))
    if not arrows or _PLACE_ONLY.fullmatch(re.split(r"[\n,;:]", text[:arrows[0].start()])[-1].strip()):
        return text
    return _ARROW_THEN.sub(", then ", text)


#: "Item 5 (POI 2) is deferred": an item of the user's list with what it is in parentheses, read as "Item 5: POI 2 ..."
_ITEM_NAMED = re.compile(r"^\s*((?:(?:checklist|check list|list|action|agenda|to-?do|work)\s+)?item\s*(?:no\.?\s*|#\s*)?\d+)\s*\(([^()]{1,40})\)", re.I)

#: a robot's position at the start said as a fact ("Both robots start at POI 1", "Spot-IR begins at POI 2")
_START_POSITION = re.compile(r"\b(?:robots?|spots?|dogs?|units?|both|they|spot[-_ ]?(?:ir|rgb|[ab]))\s+(?:start|starts|begin|begins|are starting|is starting)"
                             r"\s+(?:at|from)\b[^,;.]*", re.I)
#: an "or" between two things the work names: a choice (not "or so", "or rather", "whether or not",
#: "more or less", "a photo or two")
_CHOICE = re.compile(r"(?<!\bwhether )(?<!\bmore )(?<!\bless )\bor\b(?!\s+(?:so|else|rather|not|two|three|less|more|thereabouts)\b)", re.I)
#: "after the warm one's done": "is done" (an "'s" before a word of completion is no possessive)
_DONE_CONTRACTED = re.compile(r"\b(\w+)['’]s\s+(done|finished|complete|completed|over)\b", re.I)

#: "first thermal, after visual": after work said first, a bare "after" opening the next piece is
#: "then" (the work said first cannot wait for it); "after it is done", "after which" keep their clause
_FIRST_AFTER = re.compile(r"((?<!\bthe )(?<!\ba )\bfirst\b(?!\s+(?:one|ones|point|poi|place|site|spot|target|location|of)\b)[^,;:.]*,\s*(?:and\s+)?)after(?=\s+(?!(?:that|this|it|which|they|them|those|these|both|all|each|every)\b)[^,;:]*$)", re.I)
_FIRST_AFTER_CLAUSE = re.compile(r"\b(?:is|are|was|were|has|have|had|been|done|finish|finishes|finished|ends?|ended|completes?|completed?|over|leaves?|left|gets?)\b", re.I)


#: "..., the photo before": work named alone at the end, with "before" and nothing it is before, goes first
#: (as "the photo after" goes last); "as before", "the day before" name no work
_WORK_BEFORE = re.compile(r"(,\s*(?:the|its|a|an)\s+(?:" + "|".join(re.escape(x) for x in ALL_SENSE_WORDS) + r"|"
                          + alternation(inspect_noun_forms()) + r")(?:\s+(?:one|work|scan|check|reading|inspection|photo|picture|image))?)\s+before\s*$", re.I)


#: "make same", "do same": the article dropped, as non-native speakers often do
_BARE_SAME = re.compile(r"\b(do|does|make|makes|repeat|repeats)\s+same\b(?!\s+(?:time|moment|place|poi|point|spot|site)\b)", re.I)
#: "Same rule at POI 2", "the same order for POI 1": the work and its order said before, at that place
#: (with a colon the work said after it is what is meant, read by `text`)
_SAME_RULE_AT = re.compile(r"^(?:the\s+)?same\s+(?:rule|order|sequence|procedure|drill|routine)\s+(?=(?:at|for|on|in)\s)(?![^:]*:)", re.I)


def _first_after(text: str) -> str:
    m = _FIRST_AFTER.search(text)
    if m is None or _FIRST_AFTER_CLAUSE.search(text[m.end():]):
        return text
    return text[:m.start()] + m.group(1) + "then" + text[m.end():]


#: "poi_1 = cone on the heat pad": a name given to a place
_EQUALS = re.compile(r"\s*=\s*")


#: "POI 1 (thermal, then visual), then POI 2 (...)": places in turn, each with its work in parentheses
_PLACE_STEP = r"((?:the\s+)?(?:\w+\s+)?(?:poi|point(?: of interest)?|site|target|location)(?:[\s_#-]*\d+)?)\s*\(([^()]*)\)"
_PLACE_STEPS = re.compile(r"(?:([^():]+):\s*)?" + _PLACE_STEP + r"(?:\s*,?\s*(?:and\s+)?then\s+" + _PLACE_STEP + r")+", re.I)


def _place_steps(texts: list[str], joined: set[int]) -> tuple[list[str], set[int]]:
    """"Sequence: POI 1 (thermal, then visual), then POI 2 (thermal, then visual)": each place with
    its parenthesis is a step of its own, read as "POI 1: thermal, then visual. Then POI 2: ..."."""
    out: list[str] = []
    out_joined: set[int] = set()
    for k, text in enumerate(texts):
        if k in joined:
            out_joined.add(len(out))
        m = _PLACE_STEPS.fullmatch(text.strip())
        if m is None:
            out.append(text)
            continue
        if m.group(1) and not re.fullmatch(r"(?:the\s+)?(?:sequence|order|plan|procedure|steps|route)", m.group(1).strip(), re.I):
            out.append(text)  # a lead-in that may say more than "Sequence:": read as written
            continue
        steps = re.findall(_PLACE_STEP, text.strip()[m.start(2) if m.group(1) else 0:], re.I)
        out.extend(f"{'Then ' if n else ''}{place.strip()}: {work.strip()}" for n, (place, work) in enumerate(steps))
    return out, out_joined


def _places_of_placeless(reading: Reading, first: int, before: int, k: int) -> bool:
    """A sentence of places only ("Both POIs.", "Scope: POI 1 and POI 2") right after a sentence
    whose work names no place at all gives that work its places (and is no work of its own)."""
    mine, said = reading.frames[first:], [f for f in reading.frames[:first] if f.sentence == before]
    work = [f for f in said if f.kind in ("inspect", "navigate")]
    if before != k - 1 or not work or any(f.mentions or f.negative or f.places for f in said) or any(f.kind != "places" or f.negative for f in mine) \
            or any(a >= first or b >= first for a, b in reading.then_pairs):
        return False
    mentions = [m for f in mine for m in f.mentions]
    if not mentions or any(m.kind not in ("explicit", "all") for m in mentions) or len({m.kind for m in mentions}) > 1 \
            or any(f.only for f in mine) != any(m.only for m in mentions):
        return False  # ("Locations: poi_2 only": the label's noun may be read as every location too)
    ids = {i for i, f in enumerate(reading.frames[:first]) if f.sentence == before}
    ordered = any(a in ids or b in ids for a, b in (*reading.relations, *reading.then_pairs)) or len({f.step for f in work}) > 1
    if ordered and not all(f.any_ for f in work):
        return False  # "Thermal first, then visual. At both POIs.": at each place, or all of one before the other? left unread
    for f in work:
        f.mentions = list(mentions)
        f.only = f.only or any(m.only for m in mentions)
    del reading.frames[first:]
    return True


def _first_as_relations(reading: Reading) -> None:
    """"At POI 2 the visual goes first and the thermal afterwards; same thing at POI 1": a "first"
    among the work of a sentence at one place is said as relations, so that "the same" at another
    place, which copies relations, carries it too."""
    frames = reading.frames
    for i, f in enumerate(frames):
        if not f.first or f.negative or f.kind != "inspect" or len(f.places) != 1:
            continue
        later = [g for g in frames[i + 1:] if g.same and not g.negative and g.sentence > f.sentence]
        mates = [j for j, g in enumerate(frames) if j != i and g.sentence == f.sentence and g.kind == "inspect" and not g.negative
                 and g.places == f.places and set(g.senses) - set(f.senses)]
        if later and mates:
            reading.relations.extend((i, j) for j in mates)
            f.first = False


def _reversed_orders(reading: Reading) -> None:
    """"spot_ir looks at POI 2 and then POI 1, and spot_rgb at them in the opposite order": the frame
    is its work at the places of the order said last between frames of one place each, in that
    order reversed; with no such order it is reported."""
    frames = reading.frames
    for i, f in enumerate(frames):
        if not f.reverse:
            continue
        pairs = [(a, b) for a, b in (*reading.relations, *reading.then_pairs) if a < i and b < i
                 and len(frames[a].places) == len(frames[b].places) == 1 and frames[a].places != frames[b].places]
        own = tuple(p for m in f.mentions if m.kind == "explicit" for p in m.places)
        if not pairs and not f.negative and own:
            # "At POI 1 the photo, then the heat scan; at POI 2 the other way round": the work at its own
            # places, in the order said among the work at another place reversed (`tasks.emit`)
            f.kind, f.places, f.reverse, f.reverse_senses = "inspect", own, False, True
            f.senses = f.senses or list(dict.fromkeys(s for g in frames[:i] if g.kind == "inspect" and not g.negative
                                                      and not set(g.places) & set(own) for s in g.senses))
            continue
        if not pairs or f.negative:
            reading.unread.append((f.text, "which order? say the places in turn"))
            continue
        last = frames[pairs[-1][0]].sentence
        seq = list(dict.fromkeys(p for a, b in pairs if frames[a].sentence == last for p in (*frames[a].places, *frames[b].places)))
        f.places = tuple(reversed(seq))
        f.distributive = False


def _free_said_checked(reading: Reading) -> None:
    """"in any order" said of some work is refused when an order among that work's tasks is read too
    ("Photograph POI 1 then POI 2, in any order"; "Photograph both POIs, in any order. POI 2 first."):
    a relation, a step or a "first" between frames that share its tasks."""
    frames = reading.frames

    def tasks(f: Frame) -> set[tuple[str, str]]:
        return {(s, p) for s in (f.senses or ["*"]) for p in f.places}

    def meets(x: set[tuple[str, str]], y: set[tuple[str, str]]) -> bool:
        return any((p == q and "*" in (s, t)) or (s, p) == (t, q) for s, p in x for t, q in y)

    for span, piece, whole in reading.free_said:
        # the piece it closes when that holds more than one task ("..., then both checks at poi_1, in
        # either order"); else all the work of its sentence ("Photograph POI 1, then POI 2, in any order")
        said = piece if len({t for f in piece for t in tasks(f)}) > 1 else whole
        scope = {(s, p) for f in said for s, p in tasks(f)}
        near = [i for i, f in enumerate(frames) if not f.negative and meets(tasks(f), scope)]
        pairs = {(a, b) for a, b in (*reading.relations, *reading.then_pairs) if a in near and b in near}
        ordered = any(tasks(frames[a]) != tasks(frames[b]) for a, b in pairs) \
            or len({frames[i].step for i in near}) > 1 \
            or any(frames[i].first or frames[i].in_order or frames[i].last_here or frames[i].event for i in near)
        if ordered or not said:
            reading.unread.append((span, "an order was asked for too: which work may go in any order?"))


def read(st: ParseState, texts: list[str], joined: set[int] | None = None) -> Reading:
    """The frames of the sentences of an instruction (`joined`: the sentences a semicolon joins to
    the one before)."""
    r = Reader(st)
    texts, r.joined = _place_steps(texts, joined or set())
    for k, text in enumerate(texts):
        text = _DONE_CONTRACTED.sub(r"\1 is \2", text)
        r.sentence(k, one_each(_first_after(_SAME_RULE_AT.sub("the same ", _BARE_SAME.sub(r"\1 the same", _WORK_BEFORE.sub(r"\1 first", _ITEM_NAMED.sub(r"\1: \2", _EQUALS.sub(" is ", _arrows_then(_ARROW_TO_PLACE.sub(" to ", text))))))))))
    resolve_places(r)
    _reversed_orders(r.reading)
    _first_as_relations(r.reading)
    copy_same(r)
    resolve_senses(r)
    parallel_whole_work(r)
    for f in r.reading.frames:
        if f.bad_agent:
            r.reading.unread.append((f.text, f.bad_agent))
    worked = {p for f in r.reading.frames if f.kind in ("inspect", "navigate") and not f.negative for p in f.places}
    for _k, text, said in r.rule_places:
        if not worked <= said:
            # "only one robot at poi_2 at a time" with work at poi_1 too: a rule (or leave) for some
            # places only, which the one rule for every point of interest cannot carry
            r.reading.unread.append((text, "a rule said of some places only: the rule holds for every point of interest "
                                     "(say 'only one robot at a point of interest at a time')"))
    senses = {x for f in r.reading.frames if f.kind == "inspect" and not f.negative for x in f.senses}
    if len(senses) > 1 or any(f.all_senses and not f.negative for f in r.reading.frames):
        # the work asks for more than one sense: more than one robot of a team with one sense each
        for text in r.one_robot_said:
            r.reading.remarks.remove(text)
            r.reading.unread.append((text, "only one robot is said to take part, but the work asks for more than one kind"))
    frames = r.reading.frames
    if r.reading.any_order and (r.reading.relations or r.reading.then_pairs or len({f.step for f in frames}) > 1
                                or any(f.first or f.in_order or f.last_here or f.event for f in frames)):
        # "Second POI: both, any order" after an order said: which work the freedom is for is not clear
        r.reading.unread.extend((text, "an order was asked for too: which work may go in any order?") for text in r.reading.any_order)
    _free_said_checked(r.reading)
    if r.reading.capacity is not None and r.reading.permitted:
        r.reading.unread.append(("the rule", "both a one-robot rule and leave to share a place were said"))
    for text in texts:
        start = _START_POSITION.search(text)
        # (not an order: "before either robot starts at POI 1", "no robot starts at POI 1 until ...")
        if start is not None and not re.search(r"\b(?:before|until|till|after|once|when|while|as soon as|no|not|never|neither|nor)\s+(?:\S+\s+)?$",
                                               text[:start.start()], re.I) \
                and not re.search(r"\b(?:until|till|before|after|once|unless|when)\b", start.group(0), re.I):
            # "Both robots start at POI 1": where the robots stand at the start is the team file's, and
            # read as work it would be work invented at that place
            r.reading.unread.append((start.group(0), "where the robots start is set by the team, not by the instruction"))
    for f in r.reading.frames:
        if f.kind in ("inspect", "navigate") and not f.negative and (len(f.places) > 1 or len(f.senses) > 1) \
                and _CHOICE.search(f.text):
            # "Thermally inspect POI 1 or POI 2", "the IR or the RGB camera": one of them, and which one
            # is not said (an "or" under a negation is both: "don't photograph POI 1 or POI 2")
            r.reading.unread.append((f.text, "'or' offers a choice the reading cannot make: say which, or 'and' for both"))
    named = {m.said for f in r.reading.frames for m in f.mentions if m.kind == "explicit"}
    legends = {k for k, _text, keys in r.alias_defs if set(keys) & named}
    for k, text, keys in r.alias_defs:
        if not set(keys) & named and k not in legends:
            # "poi_1 is the ice bucket" with no use of the name may have meant something else (a list
            # of names of which one is used is a legend)
            r.reading.unread.append((text, "a name given to a place that is not used again"))
    return r.reading
