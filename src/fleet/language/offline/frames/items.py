"""The item readers of the frame reader: senses and instruments, robots, quantifiers and
correlatives, negations, "the same", actions, trips and reports, each read wherever it stands in
a sentence."""

from __future__ import annotations

import re

from fleet.language.offline import places as placefind
from fleet.language.offline.frames.lexicon import (
    ACTION_NOUNS,
    ACTION_VERBS,
    GENERIC_ACTION,
    INSTRUMENT,
    MOD,
    NAV_VERBS,
    NEGATION,
    NOUNS_SENSED,
    REPORT,
    SENSE_ALT,
)
from fleet.language.offline.frames.model import Item, ReaderState
from fleet.language.offline.senses import (
    SENSE_INSTRUMENTS,
    SENSE_MODIFIERS,
    SENSE_NOUNS,
    SENSE_QUALIFIERS,
    SENSE_VERBS,
    modifier_words,
    sense_of_instrument,
    sense_of_word,
)
from fleet.language.offline.words import Words

#: words of being done, and the intensifiers that say how done ("totally finished", "finish it completely")
_COMPLETION = r"done|finished|finish|finishes|finishing|complete|completed|completes|completing|over|wrapped up|through"
_INTENSIFIER = r"fully|completely|entirely|totally|wholly|thoroughly|100 ?%|all the way|one hundred percent"

#: what names an instrument's sense before it: a sense word, or what it takes ("the photo cam", "a video camera")
_MOD_OR_SHOT = r"(?:" + MOD + r"|photo|picture|video)"

#: the work one after another, as said; twice is said once ("strictly in this order, one after another")
_IN_ORDER = (r"(?:(?:strictly|exactly|precisely)\s+)?in (?:exactly\s+|precisely\s+)?(?:that|this|the same|the given|the stated|the said|this very) (?:order|sequence)|in sequence|"
             r"(?:(?:strictly|exactly)\s+)?one (?:task |job |check |thing |inspection )?after (?:the other|another)|one by one|one at a time in turn|consecutively|successively|sequentially")
#: the items of a list said before, as the subject of their order ("Steps strictly in that order")
_LIST_SAID = re.compile(r"(?:(?:all|the|these|those|all the|all of the)\s+)?(?:steps|items|lines|entries)(?:\s+(?:are|must be|should be|are to be|to be)(?:\s+(?:done|run|carried out|performed))?)?")
#: nouns of a kind of work ("both kinds", "the thermal type"), and what a kind may be of when it names
#: the instruments ("both kinds of camera")
_KINDS = r"kinds?|types?|sorts?|varieties|variety|flavou?rs?"
_KIND_INSTRUMENT = r"cameras?|cams?|sensors?|sensing|imaging|imagers?|instruments?|data|readings?"

#: a sense said after "once" ("once thermally", "once with heat", "once with the RGB camera")
_ONCE_SENSE = r"(?:(?:with|using|by|in)\s+(?:the\s+|a\s+|an\s+)?)?(?:" + MOD + r")\b(?:\s+(?:cameras?|cams?|sensors?|imagers?))?"

#: a robot kept out of the job: "leave/keep <robot> at home", "<robot> stays home", "don't send <robot>"
#: ("without <robot>" is left unread: it is said inside the clause of the work)
#: how long a robot is kept out: "today", "this shift", "for this evolution" (one outing, by any name)
_BENCH_WHEN = (r"(?:\s+(?:today|this time|for (?:now|today|this one)|(?:for\s+)?(?:this|the|today's)\s+(?:shift|game|round|run|session|evolution|sortie|exercise|outing|trial|mission|job|operation|op)))?")
_BENCH_BEFORE = r"(?:leave|leaving|keep|keeping|don't send|do not send|don't use|do not use|don't bring|do not bring|don't deploy|do not deploy)"
_BENCH_TAIL = (r"(?:at\s+home|home|behind|back|put|at\s+(?:the\s+)?(?:base|dock|station)|docked|parked|in\s+reserve|on\s+standby|idle|out(?:\s+of\s+(?:it|this|the\s+(?:job|plan|mission|run)))?|"
               r"(?:in|at)\s+(?:the|its|their)\s+(?:shed|garage|van|truck|depot|hangar|case|box|bag|locker|charger|kennel|store(?:room)?|lab))"
               + _BENCH_WHEN)
# ("Spot-IR, hold at home": the robot addressed, then told to stay)
_BENCH_AFTER = (r"(?:,\s*)?(?:(?:should|can|will|may|must|is to|gets to)\s+)?(?:stays?|staying|remains?|remaining|sits?|sitting|is staying|is sitting|rests?|resting|holds?|holding)\s+"
                r"(?:(?:this one|this|it|today's run)\s+)?" + _BENCH_TAIL + r"|(?:(?:is|stays|remains)\s+(?:benched|off|out|off duty|not (?:needed|coming|used|required))"
                r"|(?:isn't|won't be|will not be)\s+(?:needed|coming|used|required)(?:\s+at all)?)"
                + _BENCH_WHEN)


#: a place's turn said with how whole it is: "POI 2 entirely first", "bucket first (completely)", "last, in full"
_TURN = frozenset(("first", "last", "firstly", "lastly"))
_WHOLLY = re.compile(r"in full|fully|thoroughly|completely|entirely|in (?:its|their) entirety|in (?:its|their) totality")


def _wholly_in_turn(tokens: list[str], a: int, b: int) -> bool:
    """Is the intensifier at a..b said of a turn in an order (next to "first" or "last", brackets aside)?"""
    before = [t for t in tokens[max(0, a - 3):a] if t not in ("(", ")", ",", "-")][-1:]
    after = [t for t in tokens[b:b + 3] if t not in ("(", ")", ",", "-")][:1]
    return bool(set(before + after) & _TURN)


#: the start of the work said of what goes first: "start with", "begin at", "lead with", "kick off with"
_START_WITH = (r"(?:(?:start|starts|starting|begin|begins|beginning)(?:\s+off)?|(?:lead|leads|leading|kick|kicks|kicking)\s+off|lead|leads|leading|open|opens|opening)"
               r"\s+(?:with|at|from|by)")
#: what makes a start the start of the later work of an order ("before starting with POI 1")
_ORDERED_START = frozenset(("before", "after", "until", "till", "once", "when", "then", "prior", "following", "soon", "afterwards", "later", "next"))

#: words before "to start" that make it a verb of its own ("ready to start", "is to begin")
_TO_DO = frozenset(("is", "are", "was", "were", "be", "has", "have", "had", "need", "needs", "want", "wants", "ought", "going", "about", "supposed",
                    "allowed", "ready", "able", "due", "set", "scheduled", "permitted", "free", "cleared", "wait", "waits", "not", "never"))


def _starts_work(tokens: list[str], a: int, b: int) -> bool:
    """Does the start at a..b say what goes first? Not in a clause an ordering word opens ("before
    starting with POI 1": the later work), nor a robot's place to start from ("the robots start at
    POI 1"): "start at" is said of work as an imperative or a gerund only; "open" and "lead" only "with"."""
    cuts = [i for i in range(a) if tokens[i] in (",", ";", ":", "(", ".")]
    lo = (cuts[-1] if cuts else -1) + 1
    if _ORDERED_START & set(tokens[lo:a]):
        return False
    if len(cuts) > 0 and tokens[cuts[-1]] == "," and tokens[(cuts[-2] + 1 if len(cuts) > 1 else 0):][:1] in (["once"], ["when"], ["after"], ["until"]) \
            and not _ORDERED_START & set(tokens[(cuts[-2] + 1 if len(cuts) > 1 else 0) + 1:cuts[-1]]) - {"then"}:
        return False  # "once that is done, begin with POI 2": the later work of a fronted clause
    return tokens[b - 1] == "with" or not (tokens[a].startswith(("open", "lead")) or (
        tokens[a] in ("start", "starts", "begin", "begins") and tokens[a - 1:a] not in ([], [","], [";"], [":"], ["("], ["and"], ["so"], ["please"])))


def _heads_or_relates(tokens: list[str], b: int) -> bool:
    """"Start with POI 2: ...": a heading of the work after it; "start with POI 2 and finish it before
    POI 1": the order the relation says (both read as places, as "Do POI 2 before POI 1" is)."""
    end = next((i for i in range(b, len(tokens)) if tokens[i] in (",", ";", ".", ":")), len(tokens))
    return tokens[end:end + 1] == [":"] or bool({"before", "until", "till", "prior"} & set(tokens[b:]))


class ItemReaders(ReaderState):
    """Readers of a whole sentence: each finds its words, marks them used and adds items."""

    def _correlatives(self, w: Words, items: list[Item]) -> None:
        """"both a thermal and a visual ...", "both ways", "both visually and thermally": no place."""
        # "after both IR ones are done", "all the thermal inspections": every task of the sense
        # "only after every IR scan is in": the singular after "every" says the same
        for a, b, _m in w.find(r"(?:both|all(?: of)?(?: the)?|the two)(?=\s+(?:" + MOD + r")\s+(?:ones|(?:" + ACTION_NOUNS + r")s|tasks|jobs|images|photos|scans|readings)\b)"
                               r"|every(?: single)?(?=\s+(?:" + MOD + r")\s+(?:one|" + ACTION_NOUNS + r"|task|job|image|photo|scan|reading)\b)", free=True):
            w.use(a, b)
            items.append(Item(a, b, "any"))
            if w.joined(a, b) in ("both", "the two"):
                items.append(Item(a, b, "count", 2))  # "both visual checks": two of them, checked against the places read
        # "once the entire infrared survey is complete": every task of the sense, as one whole
        for a, b, _m in w.find(r"(?:the\s+)?(?:entire|whole)(?=\s+(?:" + MOD + r")\s+(?:" + ACTION_NOUNS + r"|work|jobs?|tasks?|pass|passes|round|sweep|side|part)\b)", free=True):
            w.use(a, b)
            items.append(Item(a, b, "any"))
        # "the entire POI 2 job", "the whole job at POI 1": all of that work, which the job's words say already
        for a, b, _m in w.find(r"(?:entire|whole)(?=\s+(?:\S+\s+){0,3}?(?:job|jobs|work|visit|task list|mission)\b)", free=True):
            w.use(a, b)
        # "until POI 2 is totally finished", "finish POI 1 completely": how finished, not every sense
        for a, b, _m in w.find(r"(?:" + _INTENSIFIER + r"|all)(?=\s+(?:" + _COMPLETION + r")\b)", free=True):
            w.use(a, b)
        for a, b, _m in w.find(_INTENSIFIER, free=True):
            back = list(reversed(w.tokens[max(0, a - 4):a]))
            cut = next((k for k, t in enumerate(back) if t in (",", ";", ":", "and", "then")), len(back))
            if any(re.fullmatch(_COMPLETION, t) for t in back[:cut]):
                w.use(a, b)  # "finishing POI 2 fully"
        for a, b, _m in w.find(r"(?:in\s+)?(?:both|all|either|every|two|the two) ways?|(?:all|both|two|the two|each of)(?: of)?(?: the| our| its| their| your| the team 's| the robots ')?(?: two)? (?:sensing |sensor |imaging )?"
                               r"(?:modalities|modality|senses|sensors|modes|sensing modes|sensor modes|channels|spectra|spectrums)|(?:a\s+)?full|in full|fully|thoroughly|completely|entirely|in (?:its|their) entirety|in (?:its|their) totality", free=True):
            w.use(a, b)
            if _WHOLLY.fullmatch(w.joined(a, b)) and _wholly_in_turn(w.tokens, a, b):
                continue  # "the bucket first (entirely)": the place's work done whole before the next, not every sense
            # "with both sensors" names every instrument, as "with both cameras" does
            items.append(Item(a, b, "all", "instrument" if w.tokens[b - 1] in ("sensors", "modalities", "senses") else None))
        # "both kinds", "both types of camera", "all sorts of sensors": every sense, as "both modalities"
        # ("of" anything else, "both kinds of robot", is left unread; "kinds of inspection" is read below)
        for a, b, _m in w.find(r"(?:(?:of|in)\s+)?(?:both|all|all the|the two|either|every)\s+(?:" + _KINDS + r")(?:\s+of\s+(" + _KIND_INSTRUMENT + r"))?"
                               r"(?!\s+of\b)", free=True):
            if w.tokens[b:b + 1] == ["of"]:
                continue  # (past the end of a free run too)
            w.use(a, b)
            items.append(Item(a, b, "all", "instrument" if _m.group(1) else None))
        # "the thermal kind", "the visual type": the work of that sense, as "the thermal one"
        # ("the heat stuff", "the photo thing", "the visible spectrum": the vaguest nouns of work, and a band of light)
        for a, b, m in w.find(r"(" + _MOD_OR_SHOT + r")\s+(?:" + _KINDS + r"|stuff|thing|things|spectrum|spectra|band|waveband)(?!\s+of\b)", free=True):
            if w.tokens[b:b + 1] == ["of"]:
                continue
            w.use(a, b)
            items.append(Item(a, b, "action"))
            self._add_sense(items, a, b, m.group(1))
        # "whatever kind of inspection it is capable of", "the one kind of analysis it can do", "each in
        # its own way": each robot's own sense, as "its own sensor" is
        for a, b, _m in w.find(r"(?:(?:whatever|whichever|the|the one|the only|its|their)\s+(?:own\s+)?(?:" + _KINDS + r")\s+of\s+(?:" + ACTION_NOUNS + r")"
                               r"|(?:whatever|whichever)\s+(?:" + ACTION_NOUNS + r"))\s+(?:it|they|each(?: one)?)\s+(?:is|are|'s|'re)?\s*"
                               r"(?:capable of|able to (?:do|perform|carry out)|equipped (?:for|to do)|can (?:do|perform|manage|carry out)|can)(?:\s+(?:doing|performing))?"
                               r"|(?:each\s+)?in\s+(?:its|their)\s+own\s+(?:way|manner|fashion)", free=True):
            w.use(a, b)
            items.append(Item(a, b, "action"))
        # "with everything we have", "using all you've got": every instrument of the team
        # ("we have" may be taken as framing already: only "with everything" has to be free)
        for a, b, _m in w.find(r"(?:with|using)\s+(?:everything|all|whatever)\s+(?:(?:that\s+)?(?:we|you|they|the team|the robots)\s+(?:have|has|'ve got|have got|got|carry|bring)|available|on hand)"):
            if any(w.used[a:a + 2]):
                continue
            w.use(a, b)
            items.append(Item(a, b, "all", "instrument"))
        # "both visually and thermally", "both its temperature and its appearance" pair senses; "inspect
        # both visually", with no second sense, means both places
        sense = r"(?:(?:a|an|the|its|their)\s+)?(?:" + SENSE_ALT + r"|looks)"
        for a, b, _m in w.find(r"both(?=\s+" + sense + r"(?:\s+\S+){0,3}?\s+(?:and|&|plus|as well as|or)\s+" + sense + r")", free=True):
            w.use(a, b)
        # "heat and looks", "its looks": the noun "looks" is how a place looks (the verb, "looks at", is an action)
        if "visual" in self.senses.capability:
            for a, b, _m in w.find(r"looks(?!\s+(?:at|like|into|over|around|for|as)\b)", free=True):
                if w.tokens[a - 1:a] not in (["and"], ["&"], ["+"], ["its"], ["their"], ["both"]):
                    continue
                w.use(a, b)
                items.append(Item(a, b, "sense", "visual"))
        # "in every modality the team has", "with each available sensor": every sense
        # "dual-modality characterization", "a multimodal inspection": every sense
        for a, b, _m in w.find(r"dual-modality|dual-modal|dual-mode|dual-sensor|multi-modal|multimodal|multi-modality|bimodal|bi-modal|cross-modal|two-sensor|multi-sensor|"
                               r"dual(?=\s+(?:" + ACTION_NOUNS + r")\b)", free=True):
            w.use(a, b)
            items.append(Item(a, b, "all"))
        for a, b, _m in w.find(r"(?:in|with|using|by|run|use)?\s*(?:every|each|all|all the|any)\s+(?:available\s+)?(?:sensing\s+|sensor\s+)?(?:modality|modalities|senses?|sensing modes?)"
                               r"(?:\s+(?:the team has|we have|you have|available|possible|there is|on hand))?", free=True):
            w.use(a, b)
            items.append(Item(a, b, "all"))
        for a, b, _m in w.find(r"(?:all|every|each)\s+(?:the\s+)?(?:available|possible)(?=\s+(?:" + ACTION_NOUNS + r")\b)", free=True):
            w.use(a, b)
            items.append(Item(a, b, "all"))
        # "two visual checks", "a couple of thermal readings": that many tasks of the sense said, checked
        # against the tasks the frame reads
        for a, b, m in w.find(r"(two|three|four|2|3|4|a couple of|a pair of)(?=\s+(?:" + MOD + r")\s+(?:(?:" + ACTION_NOUNS + r")s|" + NOUNS_SENSED + r")\b)", free=True):
            if w.tokens[a - 1:a] in (["the"], ["same"], ["these"], ["those"], ["all"]):
                continue  # "the two thermal scans": the work said (`_correlatives` above), not a new count
            w.use(a, b)
            items.append(Item(a, b, "count", {"two": 2, "three": 3, "four": 4, "a couple of": 2, "a pair of": 2}.get(m.group(1)) or int(m.group(1))))
        # "a single photo of POI 1", "just one heat scan": one task, checked against the tasks the frame reads
        for a, b, _m in w.find(r"(?:(?:just|only)\s+)?(?:a|one)\s+single|(?:just|only|exactly)\s+one(?=\s+(?:(?:" + MOD + r")\s+)?(?:" + ACTION_NOUNS + "|" + NOUNS_SENSED + r")\b)",
                               free=True):
            if not re.match(r"(?:(?:" + MOD + r")\s+)?(?:" + ACTION_NOUNS + "|" + NOUNS_SENSED + r")\b", w.joined(b, min(len(w), b + 3))):
                continue  # (the noun may stand past the end of the free run)
            w.use(a, b)
            items.append(Item(a, b, "count", 1))
        # "both characterizations", "all kinds of inspection": every sense
        for a, b, _m in w.find(r"(?:both|all|the two|two|all the)(?:\s+(?:kinds|types|sorts) of)?(?=\s+(?:" + ACTION_NOUNS + r")\b)", free=True):
            nxt = w.tokens[b] if b < len(w) else ""
            if w.tokens[a - 1:a] == ["same"]:
                continue  # "the same two checks for POI 2": a copy of the work said (`_same`), not every sense
            if nxt.endswith("s") or w.tokens[b - 1] == "of":
                w.use(a, b)
                items.append(Item(a, b, "all"))
                if w.tokens[b - 1] == "two":
                    # "two photos of POI 1": a number of tasks, checked against the tasks the frame reads
                    items.append(Item(a, b, "count", 2))
                if w.joined(max(0, a - 2), a).split()[-1:] in (["after"], ["before"], ["until"], ["till"], ["once"], ["following"]) or \
                        w.joined(max(0, a - 2), a) == "prior to":
                    items.append(Item(a, b, "any"))  # "after the two inspections": the work said, not new work

        # "both sensors each time", "IR and RGB every time": at each of the places, which the work's places say
        for it in [it for it in items if it.kind == "all"]:
            if w.joined(it.hi, it.hi + 2) in ("each time", "every time") and w.tokens[it.hi + 2:it.hi + 3] in ([], [","], [";"], [")"]):
                w.use(it.hi, it.hi + 2)

    def _agents(self, w: Words, items: list[Item]) -> None:
        for pat, rid in self.robot_names:
            for a, b, _m in w.find(r"(?:have|get|let|ask|tell|use|send|dispatch|deploy|assign|station|bring|route|with|by|using)?\s*(?:" + pat + r")(?:\s*'s)?", free=True):
                w.use(a, b)
                items.append(Item(a, b, "agent", rid))
        # "the IR Spot", "the RGB one", "the thermal robot"
        # ("a visual one" after "a thermal inspection" is an inspection: a robot is "the ... one")
        # "the camera robot": an instrument that names a sense on its own (senses.SENSE_INSTRUMENTS)
        bare = "|".join(w for ws in SENSE_INSTRUMENTS.values() for w in ws)
        mods = r"((?:" + MOD + r")(?:\s*(?:/|-|and)\s*" + MOD + r")*|" + bare + r")"
        for a, b, m in w.find(r"(?:have|get|let|by|with|using)?\s*(?:only\s+|just\s+|solely\s+)?(?:the\s+" + mods + r"\s+(?:spot|robot|one|unit|drone|dog|bot)|an?\s+" + mods
                              + r"\s+(?:spot|robot|unit|drone|dog|bot))(?:\s*'s)?(?:\s+(?:camera|sensor|imager))?", free=True):
            said = [s for s in self.senses.all if any(x in SENSE_MODIFIERS[s] or sense_of_instrument(x) == s
                                                      for x in modifier_words(m.group(1) or m.group(2)))]
            robots = [r for r, ss in self.senses.of_robot.items() if set(said) & set(ss)]
            w.use(a, b)
            items.extend(Item(a, b, "sense", s) for s in said)
            if len(robots) == 1:
                items.append(Item(a, b, "agent", robots[0]))
        # "the robot with infrared", "the dog with the colour camera", "the one carrying the thermal imager"
        having = (r"(?:have|get|let|by|with|using)?\s*the\s+(?:robot|spot|one|unit|dog|bot)\s+(?:with|carrying|having|(?:that|which)\s+(?:has|carries)|"
                  r"(?:equipped|fitted|outfitted)\s+with)\s+(?:an?\s+|the\s+|its\s+)?(" + mods + r")(?:\s+(?:camera|cam|sensor|imager|vision|sensing|imaging|model|language model|vision model))?")
        for a, b, m in w.find(having, free=True):
            said = [s for s in self.senses.all if any(x in SENSE_MODIFIERS[s] or sense_of_instrument(x) == s
                                                      for x in modifier_words(m.group(1) or m.group(2)))]
            robots = [r for r, ss in self.senses.of_robot.items() if set(said) & set(ss)]
            if len(robots) == 1:
                w.use(a, b)
                items.extend(Item(a, b, "sense", s) for s in said)
                items.append(Item(a, b, "agent", robots[0]))
        # "the robot that can't see heat", "the one without the thermal camera": the robot lacking the sense said
        lacking = (r"(?:have|get|let|by|with|using)?\s*the\s+(?:robot|spot|one|unit|dog|bot)\s+(?:(?:that|which)\s+)?(?:(?:can't|cannot|can not|doesn't|does not|isn't able to)\s+"
                   r"(?:see|sees|sense|detect|measure|do|read|image|pick up|have|carry)|without|lacking|with no|(?:that|which)\s+(?:has|carries)\s+no)\s+(?:an?\s+|the\s+|any\s+)?"
                   r"((?:" + SENSE_ALT + r")(?:\s*(?:/|-|and|or)\s*(?:" + SENSE_ALT + r"))*)(?:\s+(?:camera|sensor|imager|vision|sensing|imaging))?")
        for a, b, m in w.find(lacking, free=True):
            lacked = {x for x in (sense_of_word(t) for t in re.split(r"[\s/-]+", m.group(1))) if x is not None}
            without = [r for r, ss in self.senses.of_robot.items() if lacked and not lacked & set(ss)]
            if len(without) == 1:
                w.use(a, b)
                items.append(Item(a, b, "agent", without[0]))
        # "the other robot", "with the other Spot": the robot of the team that is not the one named last
        # ("its partner", "its teammate": the other robot of a team of two, named by the one said before)
        for a, b, _m in w.find(r"(?:have|get|let|by|with|using)?\s*(?:the other (?:robot|spot|unit|drone|rover|dog|bot)|(?:its|his|her) (?:partner|teammate|colleague|buddy|companion|counterpart|twin))(?:\s*'s)?|the other one(?=\s+(?:should|must|will|can|could|may|"
                               r"has to|needs to|is to|shall|then|also|takes?|does|looks?|checks?|inspects?|scans?|photographs?|covers?))", free=True):
            named = [it for it in items if it.kind == "agent" and it.lo < a]
            ref = str(named[-1].value) if named else self._last_agent
            if ref is None:
                # "Thermally inspect both POIs, and have the other robot do the same visually": other
                # than the one robot that can do the work said last (in this sentence, or before)
                said_here = self._senses_said(w, a)
                done = next((f for f in reversed(self.reading.frames) if f.kind == "inspect" and f.senses and not f.negative), None)
                wanted = said_here or (set(done.senses) if done is not None else set())
                doers = [r for r, ss in self.senses.of_robot.items() if wanted and wanted <= set(ss)]
                ref = doers[0] if len(doers) == 1 else None
            others = [r.id for r in self.team.robots if r.id != ref]
            if ref is not None and len(others) == 1:
                w.use(a, b)
                items.append(Item(a, b, "agent", others[0]))
        # "the same robot should also check poi_1": the robot of the work said last, in its senses
        done = next((f for f in reversed(self.reading.frames) if f.kind == "inspect" and f.senses and not f.negative), None)
        for a, b, _m in w.find(r"(?:have|get|let|by|with|using)?\s*the same (?:robot|spot|unit|one)(?:\s*'s)?(?=\s+(?:should|must|will|can|could|may|"
                               r"has to|needs to|is to|shall|then|also|takes?|does|looks?|checks?|inspects?|scans?|photographs?|covers?|\w+s)\b)", free=True):
            here = [it for it in items if it.kind == "agent" and it.hi <= a]
            spoken = self._senses_said(w, a)
            owners = [r for r, ss in self.senses.of_robot.items() if spoken and spoken <= set(ss)]
            agent: str | None = str(here[-1].value) if here else (owners[0] if len(owners) == 1 else None)
            if agent is not None:
                # "RGB camera robot look at point 1, and after that the same robot ...": the robot said
                # earlier in this sentence (by name or by its sense), whose frame is not made yet
                senses = [x for x in self.senses.of_robot.get(agent, ()) if x in spoken] or list(self.senses.of_robot.get(agent, ()))
            else:
                doers = [r for r, ss in self.senses.of_robot.items() if done is not None and set(done.senses) <= set(ss)]
                agent = done.agent if done is not None and done.agent is not None else (doers[0] if len(doers) == 1 else None)
                if done is None or agent is None:
                    continue  # which robot? the work said last was not one robot's
                senses = list(done.senses)
            w.use(a, b)
            items.extend(Item(a, b, "sense", sense) for sense in senses)
            items.append(Item(a, b, "agent", agent))
        for a, b, _m in w.find(r"(?:by|with|using|for)?\s*(?:both|all|each)\s+of\s+(?:the|your|our|my|these|those|the two)\s+(?:robots|spots|units|dogs|bots)|"
                               r"(?:by|with|using|for)?\s*(?:both|all|each of the|the two|all the)\s+(?:robots|spots|units|dogs|bots)|(?:each|every|either) (?:robot|spot|dog)(?:\s*'s)?(?=\s+(?:camera|sensor|imager|payload|eye)s?\b)", free=True):
            if w.tokens[b - 1] == "spots" and placefind.spots_are_places(w, a):
                continue  # "to both spots", "photograph both spots": the places
            w.use(a, b)
            items.append(Item(a, b, "all"))
        # "before anyone does any visual work": the later side of an order waits whoever does it
        for a, b, _m in w.find(r"(?:before|until|till)\s+(?:anyone|anybody|any robot|either robot)", free=True):
            w.use(a + 1, b)
        for a, b, _m in w.find(r"(?:on|with|by)\s+(?:(?:one|the other|either)(?:\s+(?:one|spot|robot|unit))?|(?:each|the first|the second)\s+(?:spot|robot|unit))(?=\s*(?:,|$|and|\.))", free=True):
            if self._other_place(w, a, b):
                continue
            if w.tokens[a + 1:a + 3] == ["the", "other"] and not self._robot_counted(w, a):
                # "photo on the cone, and heat on the other one": with no robot counted out before, the
                # other place (read with the places, or reported), never a robot read past in silence
                continue
            w.use(a, b)  # "the IR camera on one Spot, the RGB camera on the other"

    def _other_place(self, w: Words, a: int, b: int) -> bool:
        """"Thermal on the warm one. Visual on the other one.": after work at one place, with no robot
        counted out ("on one Spot"), "on the other (one)" is the other place, and so is "don't bother
        with the other one"."""
        on = w.tokens[a] == "on" or (w.tokens[a] == "with" and a > 0 and w.tokens[a - 1] in ("bother", "deal", "worry"))
        if not on or w.tokens[a + 1:a + 3] != ["the", "other"] or b - a > 4:
            return False
        if self._robot_counted(w, a):
            return False
        for f in reversed(self.reading.frames):
            if f.mentions and all(m.kind == "ref" and m.said in ("it", "its", "there") for m in f.mentions):
                continue  # "take its picture": the place said before it
            if f.mentions:
                return len({p for m in f.mentions for p in m.places}) == 1 and all(m.kind == "explicit" or m.said in ("it", "its", "there") for m in f.mentions)
        return False

    def _robot_counted(self, w: Words, a: int) -> bool:
        """A robot counted out before word `a` ("on one Spot", "a robot", "the first unit"), so that
        "the other" after it is the other robot."""
        said = " ".join([f.text.lower() for f in self.reading.frames] + [w.joined(0, a)])
        return re.search(r"\b(?:one|a|each|either|first)\s+(?:spot|robot|unit|dog|bot)\b", said) is not None

    def _only_needed(self, w: Words, items: list[Item]) -> None:
        """"Only the visual robot is needed: have it ...", "just Spot-RGB is required:": the robot that
        does the work after the colon (work another robot's senses need is refused there)."""
        for it in [it for it in items if it.kind == "agent"]:
            said_only = w.tokens[it.lo] in ("only", "just") or (it.lo > 0 and w.tokens[it.lo - 1] in ("only", "just") and not w.used[it.lo - 1])
            if not said_only:
                continue
            tail = [(a, b) for a, b, _m in w.find(r"(?:is|will be)\s+(?:needed|required|enough|necessary|used)(?:\s+(?:today|here|for this(?: one)?))?(?=\s*:)",
                                                    it.hi, min(len(w), it.hi + 6), free=True) if a == it.hi]
            if tail:
                w.use(it.lo - 1 if w.tokens[it.lo] not in ("only", "just") else it.lo, it.lo)
                w.use(*tail[0])

    def _benched(self, w: Words, items: list[Item]) -> None:
        """"Leave the RGB unit at home", "Spot-IR stays home today", "the IR dog sits this one out",
        "don't send Spot-RGB": a robot kept out of the job is no work in its senses (when no other
        robot of the team has them); its "home" is not a place to work at."""
        for it in [it for it in items if it.kind == "agent"]:
            rid = str(it.value)
            before = [(a, b) for a, b, _m in w.find(_BENCH_BEFORE, max(0, it.lo - 4), it.lo, free=True) if b == it.lo]
            if not before and w.tokens[it.lo] in ("use", "send"):
                # "don't use Spot-RGB": the robot's reader took the verb
                before = [(a, b) for a, b, _m in w.find(r"don't|do not", max(0, it.lo - 2), it.lo, free=True) if b == it.lo]
            after = [(a, b) for a, b, _m in w.find(_BENCH_AFTER, it.hi, len(w), free=True) if a == it.hi]
            tail = [(a, b) for a, b, _m in w.find(_BENCH_TAIL, it.hi, len(w), free=True) if a == it.hi] if before else []
            if not (after or (before and (tail or w.tokens[before[0][0]] in ("don't", "do")))):
                continue
            spans = before + after + tail
            for a, b in spans:
                w.use(a, b)
            lo = min(a for a, _b in spans)
            own = set(self.senses.of_robot.get(rid, ()))
            shared = {s for r, ss in self.senses.of_robot.items() if r != rid for s in ss}
            if not own or own & shared:
                self.reading.unread.append((w.source(lo, max(b for _a, b in spans)), f"{rid} kept out, but its work can be done by another robot: "
                                            "say which inspections to leave out"))
            items.append(Item(lo, lo + 1, "neg"))
            items.extend(Item(it.lo, it.hi, "sense", sense) for sense in sorted(own - shared) if not any(
                x.kind == "sense" and x.value == sense and x.lo == it.lo for x in items))

    def _instruments(self, w: Words, items: list[Item]) -> None:
        ins = (r"(?:(?:with|using|via|through|by|on|from|point|points|pointing|use|uses|aim|aims|aiming|direct|train|employ|employing|deploy|deploying)\s+)?"
               r"(?:(?:the|a|an|its|their|his|her|each|both|every|all|all the|both the|each of the|the two|their two|each robot\s*'s|both robots|the robots|the robot\s*'s|whatever|whichever)\s+)?"
               r"(?:((?:" + _MOD_OR_SHOT + r")(?:\s*(?:/|-|and|&|or)\s*(?:the\s+)?" + _MOD_OR_SHOT + r")*)\s+)?" + INSTRUMENT
               + r"(?:\s+(?:only|alone))?")
        for a, b, m in w.find(ins, free=True):
            text = m.group(0)
            mods = m.group(1)
            if a > 0 and w.tokens[a - 1] == "followed" and w.tokens[a] == "by":
                a += 1  # "a thermal inspection followed by a visual one": "followed by" is the connective
            last = text.split()[-1] if text.split() else ""
            head = text.split()[-2] if last in ("only", "alone") and len(text.split()) > 1 else last
            # "with whatever sensor they carry": every robot's own; "whatever camera it has" says no more than "a camera"
            quantified = re.search(r"\b(?:each|both|every|all|two)\b|\btheir\s+(?:own\s+)?\w+s\b", text) is not None or (
                re.search(r"\b(?:whatever|whichever)\b", text) is not None and re.search(r"\b(?:they|robots|each)\b", text) is not None)
            if re.search(r"\b(?:whatever|whichever)\b", text) and not quantified:
                continue
            if not mods and head in ("one", "ones", "spot", "robot", "drone", "unit", "model") and not quantified:
                continue
            if not mods and head == "spots" and (w.tokens[a - 1:a] in (["at"], ["to"], ["in"], ["of"]) or w.tokens[a] == "on"):
                continue  # "at both spots", "on both spots": the places (places.find), not the Spot robots
            if not mods and head in ("one", "ones") and w.tokens[a] not in ("with", "using", "via", "through", "by", "use", "employ", "employing"):
                continue  # "first at each one", "on each one": the places said, one by one (places.find)
            w.use(a, b)
            owned = re.search(r"'s\b|\b(?:its|their|his|her|own)\b", text) is not None or w.tokens[a - 1:a] in (["'s"], ["its"], ["their"], ["own"])
            if mods:
                for word in modifier_words(mods):
                    self._add_sense(items, a, b, word)
                # "keep the optical camera parked", "the heat camera can stay in the shed": that sense's
                # work left out, as for a robot kept at home
                rest = [(c, d) for c, d, _m in w.find(_BENCH_AFTER, b, len(w), free=True) if c == b]
                lead = [(c, d) for c, d, _m in w.find(r"(?:leave|leaving|keep|keeping)(?:\s+(?:the|your|that|this))?", max(0, a - 3), a + 1, free=True)
                        if d in (a, a + 1) and c < a + 1]
                tail = [(c, d) for c, d, _m in w.find(_BENCH_TAIL, b, len(w), free=True) if c == b] if lead else []
                if rest or (lead and tail):
                    for c, d in rest + lead + tail:
                        w.use(c, d)
                    items.append(Item(min(c for c, _d in rest + lead + tail + [(a, b)]), a + 1, "neg"))
            elif head == "vlm" or "vision" in text:
                self._add_sense(items, a, b, "vlm")
            elif not quantified and not owned and (bare := sense_of_instrument(head)) is not None and bare in self.senses.capability:
                # "with the camera": a camera sees, unless the frame says its sense ("thermally, with the camera")
                items.append(Item(a, b, "isense", bare))
            elif quantified:
                items.append(Item(a, b, "all", "instrument"))
            elif owned:
                items.append(Item(a, b, "action"))  # "Spot-IR's camera", "its own sensor": the robot's own sense
            else:
                # "with the sensor": which one is not said; never merged in silence (clauses._frame, tasks)
                items.extend((Item(a, b, "action"), Item(a, b, "tool")))
        # "in the thermal band", "in both the thermal and the visible spectrum"
        for a, b, m in w.find(r"in\s+(?:both\s+)?(?:the\s+)?(" + MOD + r"(?:\s*(?:and|&|,)\s*(?:the\s+)?" + MOD + r")*)"
                              r"(?:\s+(?:spectrum|spectra|light|bands?|ranges?|modes?|wavelengths?|domains?))?", free=True):
            w.use(a, b)
            for word in modifier_words(m.group(1)):
                self._add_sense(items, a, b, word)
        for a, b, _m in w.find(r"spectrum|spectra|bands|wavelengths", free=True):
            if a > 0 and sense_of_word(w.tokens[a - 1]) is not None:
                w.use(a, b)  # "both the thermal and the visible spectrum": the sense words say it (read by the correlative)

    def _purpose(self, w: Words, items: list[Item]) -> None:
        """What to look for says no more than that it is an inspection ("for hot spots", "for gas leaks");
        "off" after a reading and before its place is where it is taken ("a heat reading off POI 1")."""
        starts = {it.lo for it in items if it.kind == "place"}
        for i in range(1, len(w) - 1):
            if w.tokens[i] == "off" and not w.used[i] and i + 1 in starts and re.fullmatch(
                    r"(?:" + ACTION_NOUNS + "|" + NOUNS_SENSED + "|" + MOD + r"|one|ones)", w.tokens[i - 1]):
                w.use(i, i + 1)
        for a, b, m in w.find(r"for\s+(?:any\s+|possible\s+|signs of\s+)?(" + MOD + r"\s+)?(?:leaks?|hot ?spots?|damage|anomal(?:y|ies)|defects?|"
                              r"cracks?|faults?|problems?|issues?|corrosion|changes|intruders?|obstacles?|signatures?|readings?)", free=True):
            w.use(a, b)
            items.append(Item(a, b, "action"))
            if m.group(1):
                self._add_sense(items, a, b, m.group(1))

    def _quantified(self, w: Words, items: list[Item]) -> None:
        """"every thermal task", "any visual characterization", "all thermal work": every task of
        the sense; "... must be finished", "... may start", "... is done": the words of an ordering."""
        for i in range(len(w) - 2):
            # "All of POI 1 (both sensors)": the work there, as its senses say (with none said it is asked which)
            if w.tokens[i:i + 2] == ["all", "of"] and not any(w.used[i:i + 2]) and any(
                    it.kind == "place" and it.lo == i + 2 and it.value.kind == "explicit" for it in items):  # type: ignore[attr-defined]
                w.use(i, i + 2)
        for a, b, _m in w.find(r"(?:(?:(?:do|does|finish|finishes|complete|completes|get|gets)\s+)?everything(?:\s+(?:done|finished|completed?))?|all the work|"
                               r"(?:every|each|any|all(?:\s+of)?(?:\s+the)?)\s+(?:single\s+)?(?:inspections?|tasks?|jobs?|checks?|measurements?|pieces? of work|work|bits? of work))"
                               r"(?=\s+(?:at|for|on|in)\b)", free=True):
            # "Finish everything at POI 1", "every inspection at POI 1 before any task at POI 2": all the work there
            w.use(a, b)
        # "visit each POI once", "use each sensor exactly once", "once thermally and once visually": how
        # often, which a task said once is anyway (not the connective "once X is done"; "once there" is
        # on arrival, left to it)
        for a, b, _m in w.find(r"(?:(?:exactly|only|just|precisely)\s+)?(?:once|one time)(?:\s+(?:each|apiece|only|and only once))?"
                               r"(?=\s*(?:[,;.:)]|$)|\s+(?:and|plus|but|then|per|in total|overall|altogether)\b)"
                               r"|once(?=\s+" + _ONCE_SENSE + r"\s*(?:and|,|plus)\s+once\b)|(?<=\band )once(?=\s+" + _ONCE_SENSE + r"\s*(?:[,;.:)]|$))", free=True):
            after = w.joined(b, len(w))  # (a run of free words ends where a read word starts: look past it)
            if not re.match(r"(?:$|[,;.:)]|(?:and|plus|but|then|per|in total|overall|altogether)\b|" + _ONCE_SENSE + ")", after) or a == 0 \
                    or (w.tokens[a - 1] in ("and", ",", ";", ":", "(", "but") and not re.match(_ONCE_SENSE, after)):
                continue  # "..., once and for all", a clause-initial "once", "once POI 1 is done": not how often
            w.use(a, b)
        # "Start with POI 2", "beginning with the thermal scans", "kick off with the photos": that first
        # (a free run ends at a place read already: what follows is looked for in the whole sentence)
        for a, b, _m in w.find(_START_WITH, free=True):
            if b == len(w) or w.tokens[b] in (",", ";", ".", ":", ")") or not _starts_work(w.tokens, a, b) or _heads_or_relates(w.tokens, b):
                continue
            w.use(a, b)
            items.append(Item(a, b, "first"))
        # "Do POI 2 to begin.", "the photos to start with", "POI 2 for starters": that first, said at the
        # end of its clause ("POI 2 is to begin once ...", "ready to start" are not)
        for a, b, _m in w.find(r"to\s+(?:start|begin)(?:\s+(?:with|off))?|for\s+(?:a\s+)?starters?|first\s+(?:up|thing|off)", free=True):
            if (b < len(w) and w.tokens[b] not in (",", ";", ".", ":", ")", "!")) or not _starts_work(w.tokens, a, b) \
                    or w.tokens[a - 1:a] in ([t] for t in _TO_DO):
                continue
            w.use(a, b)
            items.append(Item(a, b, "first"))
        for a, b, _m in w.find(r"(?:any|every|all(?: the)?|each)(?=\s+(?:of the\s+)?(?:" + MOD + r"|" + NOUNS_SENSED + r"))|any|"
                               r"the first(?=\s+(?:" + MOD + r")\s+(?:" + ACTION_NOUNS + r")\s+(?:\w+\s+)?(?:starts?|begins?|started|begun|starting|beginning)\b)", free=True):
            w.use(a, b)
            items.append(Item(a, b, "any"))
        for a, b, _m in w.find(r"(?:must|have|should|would|will|need|were|are|have been)\s+all(?=\s+(?:be|have|get|been|done|finished|completed?)\b)|"
                               r"(?:is|are) all (?:we|i|you) (?:need|want|require)|(?:is|are) all (?:that is|that's) (?:needed|required)", free=True):
            w.use(a, b)  # "must all be done", "is all we need"
        # (never the "to" of "prior to starting", the connective's)
        for a, b, _m in w.find(r"(?<!prior )(?<!subsequent )(?:(?:has|have|must|should|will|needs?|is|are|may|can|shall)\s+)?(?:to\s+)?(?:be\s+|have been\s+|has been\s+)?"
                               r"(?:done|finished|completed?|over|wrapped up|started|starts?|begins?|began|starting|beginning|happens?|takes? place|finish(?:es)?|comes?|goes?|"
                               r"commences?|commenced)", free=True):
            w.use(a, b)
        for a, b, _m in w.find(r"(?:the\s+)?(?:commencement|onset)(?=\s+of\b)", free=True):
            w.use(a, b)  # "prior to commencement of any visual imaging": the start, said formally
        for a, b, _m in w.find(r"complete|finish|wrap up", free=True):
            w.use(a, b)
        for a, b, _m in w.find(f"(?:{_IN_ORDER})(?:\\s*,?\\s*(?:and\\s+)?(?:{_IN_ORDER}))?", free=True):
            w.use(a, b)
            if a and _LIST_SAID.fullmatch(w.joined(0, a)):
                w.use(0, a)  # "Steps strictly in that order.": the items of the list said before, their order
            items.append(Item(a, b, "in_order"))
        for a, b, _m in w.find(r"respectively|in (?:the same|that) order respectively", free=True):
            w.use(a, b)
            items.append(Item(a, b, "respectively"))
        for a, b, _m in w.find(r"(?:is|are)\s+(?:the\s+)?only\s+(?:thing|task|job|work|inspection|check)s?(?:\s+(?:needed|required|wanted|to do|we need|i need|asked for))?", free=True):
            w.use(a, b)  # "Thermal characterization of poi_2 is the only thing needed"
            items.append(Item(a, b, "only"))
        # "... is today's priority", "... is the only deliverable for this sortie": the request's framing
        # of the work said before it in its clause ("POI 2 is the priority" may rank places: left unread)
        for a, b, m in w.find(r"(?:is|are)\s+(?:today\s*'s|tonight\s*'s|this run\s*'s|the|our|my)\s+(?:(only|sole|one|single|main|top|first|key|biggest)\s+)?"
                              r"(?:priority|priorities|deliverables?|goal|objective|aim|focus|outcome|output|ask)"
                              r"(?:\s+(?:for|of)\s+(?:this|the|today\s*'s)\s+(?:run|session|sortie|mission|trial|shift|day|week|job|test|outing))?"
                              r"(?:\s+(?:today|for today|this time|here))?(?=\s*(?:[,;.:)]|$))", free=True):
            start = max([i for i in range(a) if w.tokens[i] in (",", ";", ":", "(")], default=-1) + 1
            work = any(it.kind in ("action", "sense", "wsense", "all") and start <= it.lo < a for it in items) or bool(
                w.find(r"\b(?:" + ACTION_NOUNS + "|" + NOUNS_SENSED + r")\b", start, a))
            end = next((i for i in range(b, len(w)) if w.tokens[i] in (",", ";", ".", ":", ")")), len(w))
            if not work or not all(w.used[b:end]):
                continue  # (past the end of the free run: only words read already, "for this sortie")
            w.use(a, b)
            if m.group(1) in ("only", "sole", "one", "single"):
                items.append(Item(a, b, "only"))
        for a, b, _m in w.find(r"(?:is|are)\s+(?:the\s+)?only\s+(?:one|place|point|poi|location|spot)s?\s+(?:that\s+)?(?:we|i)\s+(?:care about|need|want|are interested in|'re interested in|am interested in|'m interested in)"
                               # "the bucket is the one we care about": the one singled out, without "only"
                               r"|(?:is|are)\s+the\s+(?:one|place|point|poi|location|spot)s?\s+(?:that\s+)?(?:we|i)\s+(?:really\s+)?(?:care about|are interested in|'re interested in|am interested in|'m interested in)(?=\s*(?:[,;.:)]|$))"
                               r"|(?:is|are)\s+(?:the\s+)?only\s+(?:one|place|point|poi|location|spot)s?\s+that\s+matters?", free=True):
            if any(f.kind in ("inspect", "navigate") and not f.negative for f in self.reading.frames):
                continue  # after work said elsewhere it may take some back: left unread
            w.use(a, b)  # "the second of the two points is the only one we care about": that place only
            items.append(Item(a, b, "only"))
        for a, b, _m in w.find(r"(?:only|solely|exclusively)(?!\s+(?:then|after|when|once|before|until|till|if|as soon|following|prior))|alone|"
                               r"(?:and\s+|but\s+)?(?:nowhere|no ?where|no place) else", free=True):
            w.use(a, b)
            items.append(Item(a, b, "only"))
        # "Just the photos.", "actually, just thermal": a "just" opening a sentence or a correction says
        # "only" of senses ("just photograph both POIs", "...; just thermal and visual" are softeners)
        for a, b, _m in w.find(r"just(?=\s+(?:the\s+)?(?:" + MOD + "|" + NOUNS_SENSED + r")(?:\s+(?:work|ones?|part|side|stuff|tasks?|jobs?|inspections?|checks?))?"
                               r"\s*(?:[,.;!)]|$|(?:please|actually|for now|today|then)\b))", free=True):
            back = [t for t in w.tokens[max(0, a - 2):a] if t != ","]
            if a == 0 or (back and back[-1] in ("actually", "no", "rather", "instead", "sorry")):
                w.use(a, b)
                items.append(Item(a, b, "only"))

    def _sense_questions(self, w: Words, items: list[Item]) -> None:
        """A question as the work: "how hot POI 2 is", "how hot things are at both places" (thermal, by
        "hot"), "what POI 1 looks like", "how they look" (visual), with "tell us", "let us know" or
        "find out" before it; the places between are left to the place reader ("they" among them)."""
        n = len(w)
        for i in range(n):
            if w.tokens[i] not in ("how", "what"):
                continue
            stop = next((k for k in range(i + 1, min(n, i + 9)) if w.tokens[k] in ",;:()"), min(n, i + 9))
            if re.search(r"\b(?:report|reports|reporting|summari[sz]e|summari[sz]es|write|writes|document|documents)\b", w.joined(max(0, i - 4), i)):
                continue  # "report how the POIs look": a report, or the look? left unread
            if w.tokens[i] == "how" and i + 1 < n and w.tokens[i + 1] in ("hot", "warm", "cold", "cool"):
                verb = next((k for k in range(i + 2, stop) if w.tokens[k] in ("is", "are", "gets", "get", "runs", "run")), None)
                if verb is None:
                    continue
                w.use(i, i + 2)
                w.use(verb, verb + 1)
                items.append(Item(i, i + 2, "action"))
                self._add_sense(items, i, i + 2, "thermal")
                for k in range(i + 2, verb):
                    if w.tokens[k] in ("and", "&", "+"):
                        w.use(k, k + 1)  # "how hot POI 1 and POI 2 are": one question of both places
                if w.tokens[i + 2] in ("things", "everything", "stuff") and not w.used[i + 2]:
                    w.use(i + 2, i + 3)  # "how hot things are at both places": the places say where
            else:
                look = next((k for k in range(i + 1, stop) if w.tokens[k] in ("look", "looks", "appear", "appears")), None)
                if look is None or any(w.used[i:look + 1]) or (w.tokens[i] == "what" and w.tokens[look + 1:look + 2] != ["like"]):
                    continue
                end = look + 2 if w.tokens[look + 1:look + 2] == ["like"] else look + 1
                w.use(i, i + 1)
                w.use(look, end)
                for k in range(i + 1, look):
                    if w.tokens[k] in ("and", "&", "+"):
                        w.use(k, k + 1)  # "what POI 1 and POI 2 look like": one question of both places
                items.append(Item(look, end, "action"))
                self._add_sense(items, look, end, "visual")
            lead = [(a, b) for a, b, _m in w.find(r"(?:tell|tells|show|shows)\s+(?:us|me|the team)|let\s+(?:us|me)\s+know|find out|finds out", max(0, i - 4), i, free=True)
                    if b == i or all(w.used[b:i])]
            for a, b in lead[-1:]:
                w.use(a, b)
                items.append(Item(a, b, "action"))

    def _sense_words(self, w: Words, items: list[Item]) -> None:
        # "the surface temperature": the part of the reading said goes with the sense word
        for a, b, _m in w.find(r"(?:" + "|".join(SENSE_QUALIFIERS) + r")(?=\s+(?:" + SENSE_ALT + r")\b)", free=True):
            w.use(a, b)
        # a modifier before a noun names the sense ("a thermal picture" is thermal, not a photo)
        compound = (r"((?:" + MOD + r")(?:\s*(?:,|/|&|\+|and|or|plus|-)\s*(?:an?\s+|the\s+)?" + MOD + r")*)\s+(?:heat\s+)?(?:" + ACTION_NOUNS + "|" + NOUNS_SENSED
                    + r"|signatures?|sensing|qa|imaging|maps?)")
        for a, b, m in w.find(compound, free=True):
            w.use(a, b)
            items.append(Item(a, b, "action"))
            for word in modifier_words(m.group(1)):
                self._add_sense(items, a, b, word)
        for i, t in enumerate(w.tokens):
            if w.used[i]:
                continue
            for table in (SENSE_MODIFIERS, SENSE_NOUNS, SENSE_VERBS):
                if any(t in ws for ws in table.values()):
                    w.use(i, i + 1)
                    self._add_sense(items, i, i + 1, t, weak=table is not SENSE_MODIFIERS)
                    if table is not SENSE_MODIFIERS:
                        items.append(Item(i, i + 1, "action"))
                    break
            if "_" in t and not w.used[i]:
                found = [s for s, c in self.senses.capability.items() if c.lower() == t]
                if found:
                    w.use(i, i + 1)
                    items.extend(Item(i, i + 1, "sense", s) for s in found)
                    items.append(Item(i, i + 1, "action"))

    def _senses_said(self, w: Words, a: int) -> set[str]:
        """The team's senses a word before token `a` of the sentence names."""
        return {x for x in (sense_of_word(t) for t in w.tokens[:a]) if x is not None and x in self.senses.capability}

    def _add_sense(self, items: list[Item], a: int, b: int, word: str, weak: bool = False) -> None:
        """A sense word; `weak` for a noun or verb that implies a sense ("photograph", "film"), which
        a sense said outright in the same frame overrides ("Film POI 1 thermally", "Snap thermal images")."""
        sense = sense_of_word(word.strip())
        if sense is None:
            return
        if sense not in self.senses.capability:
            items.append(Item(a, b, "missing", sense))
        else:
            items.append(Item(a, b, "wsense" if weak else "sense", sense))

    def _negation(self, w: Words, items: list[Item]) -> None:
        body = w.joined()
        for a, b, m in w.find(NEGATION, free=True):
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
                items.append(Item(a, b, "any"))
                self._no_start = True  # "No X may begin before Y is done": Y comes first
                continue
            w.use(a, b)
            items.append(Item(a, b, "neg"))
            for c, d, _m in w.find(r"(?:is|are|be)?\s*(?:needed|necessary|required|wanted|this time|for now|at all|bother)", b, min(b + 8, len(w)), free=True):
                w.use(c, d)
                # "... is not required for this ticket": the request it is left out of
                self._left_out_of(w, d)
            if m.group(0) in ("no", "nothing", "none"):
                # "no work at POI 2 is authorised", "no activity expected at the cone": none asked for
                for c, d, _m in w.find(r"(?:is|are|will be)?\s*(?:authori[sz]ed|permitted|planned|expected|scheduled|foreseen|called for|asked for|requested)"
                                       r"(?=\s*(?:[,;.:)!]|$)|\s+(?:at|on|for|in|under|today|this)\b)",
                                       b, min(b + 8, len(w)), free=True):
                    w.use(c, d)
                    self._left_out_of(w, d)
            for c, d, _m in w.find(r"(?:is|are|be)?\s*(?:needed|necessary|required|wanted)", max(0, a - 8), a, free=True):
                w.use(c, d)

    @staticmethod
    def _left_out_of(w: Words, at: int) -> None:
        """"... is not required for this ticket", "... authorised under this order": the request
        the work is left out of, said right after the negated work."""
        for a, b, _m in w.find(r"(?:for|on|under|in)\s+(?:this|the|today's)\s+(?:ticket|order|work order|request|job|run|phase|visit)(?=\s*(?:[,;.:)!]|$))",
                               at, min(at + 5, len(w)), free=True):
            if a == at:
                w.use(a, b)

    def _same(self, w: Words, items: list[Item]) -> None:
        # ("then do the cone, same way", "the other one - same, but ...": "same" with no article, said as a clause)
        for a, b, m in w.find(r"(?:do|repeat|and)?\s*(?:(?:in\s+)?(?:the\s+)?same way|the same(?: thing)?|likewise|the same again|similarly|ditto|"
                               r"(?<=[,;:(\-–—] )same(?=\s*(?:[,;:()]|$)))"
                               r"(?:\s+(?:goes|holds|applies))?(?:\s+(?:for|with|at|on|to))?|"
                               r"(?:repeat|redo)(?:\s+(?:it|that|this|them|those|the same|this step|that step|the process|the procedure|the job|the whole thing))?"
                               r"(?:\s+(?:for|with|at|on))?|same (?:for|with|at|on)|same(?=\s+(?:two|three|four|2|3|4)\s+(?:checks|inspections|tasks|things|jobs|steps|readings|scans|looks)\b)|(?<=[-–—:] )same(?= [,;.]| but\b|$)|same (?:thing|again|deal|story|drill|routine|way)(?:\s+(?:goes|holds|applies))?(?:\s+(?:for|with|at|on|to))?", free=True):
            if m.group(0).split()[0] in ("repeat", "redo") and len(m.group(0).split()) == 1:
                continue  # "repeat" alone says nothing of where
            w.use(a, b)
            items.append(Item(a, b, "same"))
            if w.tokens[b - 1] == "same":
                # "the same two checks for POI 2": how many tasks the copy has, checked once it is made
                for c, d, mm in w.find(r"(two|three|four|2|3|4)\s+(?:checks|inspections|tasks|things|jobs|steps|readings|scans|looks)(?:\s+(?:for|at|on|with|to))?", b, min(len(w), b + 4), free=True):
                    if c == b:
                        w.use(c, d)
                        items.append(Item(c, d, "count", {"two": 2, "three": 3, "four": 4}.get(mm.group(1)) or int(mm.group(1))))

    def _actions(self, w: Words, items: list[Item]) -> None:
        for a, b, _m in w.find(GENERIC_ACTION, free=True):
            w.use(a, b)
            items.append(Item(a, b, "action"))
        for i in range(len(w) - 1):
            if not w.used[i] and w.tokens[i] in ("what's", "whats") and w.tokens[i + 1] == "there":
                w.use(i, i + 1)  # "ask the vision model what's there" ("there" is the place, read already)
                items.append(Item(i, i + 1, "action"))
        # "... are required for the report", "to be included in the final report": what the work is
        # for, not a report to write
        for a, b, _m in w.find(r"(?:for|in|into|towards?)\s+(?:the|a|an|our|my|your|its|their)\s+(?:\w+\s+)?(?:reports?|summary|write-up)", free=True):
            if w.tokens[a - 1:a] != ["write"] and any(it.kind in ("sense", "wsense", "isense", "action") for it in items):
                w.use(a, b)
        # "A condition report is required for both POIs: a photo and a heat scan of each": the report is
        # what the work listed after the colon makes up, not a report to write
        for a, b, _m in w.find(r"(?:an?|the|one)\s+(?:\w+\s+)?reports?\s+(?:is|are)\s+(?:required|needed|wanted|requested|due|expected)\s+(?:for|on|of)", free=True):
            colon = next((k for k in range(b, len(w)) if w.tokens[k] == ":"), None)
            if colon is not None and re.search(r"\b(?:" + ACTION_NOUNS + r")\b", w.joined(colon + 1, len(w))):
                w.use(a, b)
        for a, b, _m in w.find(REPORT, free=True):
            w.use(a, b)
            items.append(Item(a, b, "report"))
            for c, d, _m2 in w.find(r"(?:on|for|about|per|of)?\s*(?:the\s+)?(?:findings|results|inspections?|observations|outcome)", b, min(b + 5, len(w)), free=True):
                w.use(c, d)
        # ("POI 2 first overall": first of all the work, which a "first" is unless a place scopes it)
        for a, b, _m in w.find(r"(?:(?:happens?|comes?|goes?|is done|are done|be done|should be done|done|go)?\s*first|firstly|to begin with|to start with|"
                               r"at first|beforehand)(?:\s+(?:overall|of all|across the board|in the whole (?:plan|run|job)))?", free=True):
            w.use(a, b)
            items.append(Item(a, b, "first"))
        # "the realisation of a thermal analysis", "the execution of a visual survey": the work itself
        for a, b, _m in w.find(r"(?:the\s+)?(?:reali[sz]ation|execution|performance|performing|undertaking|conducting|carrying out)\s+of", free=True):
            if re.match(r"(?:an?|the|some|one)\s+(?:\S+\s+){0,2}?(?:" + ACTION_NOUNS + r")\b", w.joined(b, min(len(w), b + 5))):
                w.use(a, b)
        for a, b, _m in w.find(ACTION_VERBS + "|" + ACTION_NOUNS, free=True):
            w.use(a, b)
            items.append(Item(a, b, "action"))
        for a, b, _m in w.find(r"(?:" + NAV_VERBS + r")(?:\s+(?:over|back|on|out))?(?:\s+(?:to|towards|toward|around|through|into|between))?", free=True):
            w.use(a, b)
            items.append(Item(a, b, "nav"))
        for a, b, _m in w.find(r"(?:has been|have been|has|have|is|are|was|were|been|gets?|got)(?=\s+(?:\w+ed|\w+en|done|thermally|visually))", free=True):
            w.use(a, b)
