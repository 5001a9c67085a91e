"""Clauses of a sentence: pieces cut at punctuation and connectives, an "and" that joins or
starts a frame, one frame per piece, and the relations ("before", "until", "once") the
connectives between them say."""

from __future__ import annotations

import itertools
import re
from collections.abc import Callable

from fleet.language.offline import places as placefind
from fleet.language.offline.frames.lexicon import (
    ACTION_NOUNS,
    ACTION_VERBS,
    ALL_SENSE_WORDS,
    LIGHT_VERBS,
    MOD,
    NAV_VERBS,
    SENSE_ALT,
    SEQ_HEAD,
)
from fleet.language.offline.frames.model import FLAG_OF_ITEM, Frame, Item, ReaderState
from fleet.language.offline.words import Words

#: words for all the work at a place ("before anything starts at poi_2", "until all work at poi_1 is done")
WHOLE_WORK = re.compile(r"\b(?:(?:any|all)(?: of)?(?: the)? (?:work|tasks?|jobs?)|anything|everything|anyone|anybody|nobody|no one)\b")


#: a place said done ("until POI 1 is completely done"): all the work there, not the work before it repeated
_DONE = re.compile(r"(?:\b(?:is|are|has been|have been|gets?|got|was|were)|\w+'(?:re|s))\s+(?:\w+\s+)?(?:done|finished|complete|completed|over)\b")

#: a wait said not to be needed
_NO_WAIT = (r"(?:doesn't|does not|don't|do not|didn't|did not|won't|will not|needn't|need not|needs not|not|never|no need(?:\s+for\s+\S+(?:\s+\S+)?)?\s+to|without)"
            r"\s+(?:(?:have|has|need|needs|got)\s+to\s+)?(?:wait|waits|waiting)(?:\s+(?:until|till|for))?")

#: work said done or delivered ("both IR readings are in", "the photos are finished")
_DONE_OR_IN = re.compile(r"\b(?:is|are|has been|have been|was|were)\s+(?:\w+\s+)?(?:done|finished|complete|completed|over|in|taken|available|ready)$")

#: references to all the work said before ("do them in this order")
_THE_WORK_SAID = frozenset(["them", "them all", "all of them", "each of them", "all of these", "all of those"])

#: the work said before, said over in a word of its own ("once that's wrapped", "when it is all sorted"): the
#: subordinate clause (the word, unknown to the reader, is still reported)
_SAID_WORK_OVER = re.compile(r"(?:that|this|it|they|those|these|all that|all of that)\s*(?:'s|'re|is|are|has been|have been|was|were|gets|get)(?:\s+all)?\s+[a-z]+(?:\s+up)?")

#: work referred back to by a demonstrative ("both of those looks", "these checks")
_THOSE_WORK = re.compile(r"\b(?:(?:those|these)\s+(?:two\s+)?(?:looks|checks|inspections|surveys|scans|jobs|tasks|ones|passes|rounds|sweeps)|"
                         r"(?:that|this)\s+(?:look|check|inspection|survey|scan|job|task|pass|round|sweep|work))\b")

#: words after a completion word that still belong to its clause ("once it is done at POI 1")
_CLAUSE_TAILS = frozenset(["at", "on", "in", "for", "with", "by", "from", "there", "here", "everywhere", "first", "too", "as", "both", "already", "and", "or"])


#: place adverbs that end a clause said done ("once they're done there ...")
_PLACE_ADVERBS = frozenset(["there", "here", "everywhere"])
#: an auxiliary before its subject opens the main clause after an "only when" clause ("... do they go over")
_INVERTED = frozenset(["do", "does", "can", "may", "should", "will", "shall", "must", "are", "is"])

#: verbs of doing that open a clause of their own after "and" ("... and do POI 2 with both cameras")
_DOING = frozenset(["do", "does", "run", "runs", "perform", "performs", "conduct", "conducts", "carry", "carries", "take", "takes", "get", "gets", "use", "uses", "handle", "handles", "cover", "covers"])


#: a conjunct with a predicate of its own is a clause ("..., and the photo of POI 2 can go whenever"); a
#: plural "are done" closes the whole list
_OWN_PREDICATE = re.compile(r"\b(?:can|may|must|should|will|would|could|might|is|has|needs?|goes|comes|happens|waits)\b")
_LIST_DONE = re.compile(r"\s+(?:(?:must|should|will|shall|need to|have to)\s+)?(?:be|are|have been|were)\s+(?:all\s+)?(?:done|complete|completed|finished|over)$")
#: a conjunct that is a noun phrase, not a clause of its own: "the visual at poi_2", "its heat scan",
#: "heat scan at poi_2" (not "heat-scan poi_2")
_NOUN_PHRASE = re.compile(r"(?:and\s+)?(?:(?:the|its|their|both|all)\b|(?:" + MOD + r")(?<!ly)\s)")

class ClauseReader(ReaderState):
    """Cuts a sentence into pieces, reads a frame per piece and relates the pieces."""

    def _clauses(self, k: int, w: Words, items: list[Item]) -> None:
        """Split at punctuation and connectives, read a frame per piece, and relate the pieces. A
        connective's words are marked used only when the relation it says was made."""
        n = len(w)
        # "both sensors (IR and RGB) used on both POIs": a parenthesis of senses only cuts nothing
        # ("(both cams)": every instrument is every sense)
        sensed = {k for it in items if it.kind in ("sense", "wsense", "isense", "missing", "all") for k in range(it.lo, it.hi)}
        inner: set[int] = set()
        for i, t in enumerate(w.tokens):
            j = next((k for k in range(i + 1, n) if w.tokens[k] == ")"), None) if t == "(" else None
            if j is not None and j > i + 1 and all(k in sensed or w.tokens[k] in ("and", "+", "/", ",", "&", "or") for k in range(i + 1, j)):
                inner |= {i, j} | {k for k in range(i + 1, j) if w.tokens[k] == ","}
                w.use(i, i + 1)
                w.use(j, j + 1)
        # "using both of our modalities, infrared and RGB, inspect ...": senses in apposition to every
        # sense cut nothing either
        every = {it.hi for it in items if it.kind == "all"}
        for i, t in enumerate(w.tokens):
            j = next((k for k in range(i + 1, n) if w.tokens[k] in (",", ";", ":")), None) if t == "," and i in every else None
            if j is not None and w.tokens[j] == "," and j > i + 1 and all(k in sensed or w.tokens[k] in ("and", "+", "/", "&") for k in range(i + 1, j)):
                inner |= {i, j}
                w.use(i, i + 1)
                w.use(j, j + 1)
        marks: list[tuple[int, int, str]] = [(i, i + 1, ",") for i, t in enumerate(w.tokens)
                                             if t in (",", ";", ":", "(", ")", "-", "–", "—") and not w.used[i] and i not in inner]
        marks.extend(self._pre_marks)
        # "spot_ir doesn't have to wait until ...", "no need for it to wait for ...": no order, never the
        # order the "until" would say; its words are left unread (reported), not related
        marks.extend((a, b, ",") for a, b, _m in w.find(_NO_WAIT))
        marks.extend((a, b, ",") for a, b in self._list_marks if a > 0 and not any(a < e and s < b for s, e, _l in marks))
        connectives = (
            (SEQ_HEAD, "then"),
            # "... should be the very last thing": last of all the work said
            (r"second|secondly|third|thirdly|(?:the\s+)?(?:very\s+)?last(?:\s+(?:thing|step|task|job|one)(?:\s+(?:of all|to do|to be done|on the list))?|\s+of all)?|lastly", "then"),
            (r"(?:only\s+)?(?:before|prior to|ahead of)(?:\s+(?:you|we|they|starting|beginning|doing))?", "before"),
            (r"(?:only\s+)?(?:after|following|subsequent to)(?:\s+(?:you|we|they|doing))?|"
             r"(?:(?:should|must|will|shall|has to|have to|can|may|need to|needs to|is to|are to)\s+)?(?:follow|follows|come after|comes after|go after|goes after)", "after"),
            (r"(?:(?:should|must|will|shall|has to|have to|can|may|need to|needs to|is to|are to)\s+)?(?:precede|precedes|preceding|come before|comes before|coming before|go before|goes before|going before)", "before"),
            # "X is a precondition for (the start of) Y", "X are prerequisites to Y": X before Y
            (r"(?:is|are|(?:must|should|will|shall)\s+be)\s+(?:(?:a|an|the)\s+)?(?:(?:necessary|hard|strict|firm)\s+)?(?:precondition|prerequisite|pre-requisite|requirement|"
             r"condition|must)s?\s+(?:for|of|to|before)(?:\s+(?:the\s+)?(?:start|beginning|starting|commencement)\s+of)?", "before"),
            (r"(?:(?:has|have|must|should|will|needs?) to\s+|must\s+|should\s+|will\s+|may\s+|can\s+)?(?:wait|waits|waiting)\s+(?:until|till|for|on)|until|till", "until"),
            (r"(?:only\s+)?(?:once|when|as soon as)", "once"),
            (r"except(?:\s+for)?|apart from|other than|but not|excluding|not including|save for|with the exception of|without", "except"),
            (r"and|plus|as well as|while|whilst|whereas|&|\+|along with|together with|and also|also|but", "and"),
        )
        for pattern, label in connectives:
            for a, b, _m in w.find(pattern, 0, n, free=True):
                if any(a < e and s < b for s, e, _l in marks):
                    continue
                # "..., thermal at both POIs after": "after" at the end of its piece is "afterwards"
                nxt = b
                if b in inner and w.tokens[b] == "(":  # "poi 1 after (both cams)": past the parenthesis of senses
                    nxt = next(j for j in range(b + 1, n) if w.tokens[j] == ")") + 1
                trailing = label == "after" and w.tokens[nxt:nxt + 1] in ([], [","], [";"], [")"]) and a > 0 and w.tokens[a - 1] not in (",", ";", ":")
                start = max((i for i in range(a) if w.tokens[i] in (",", ";")), default=-1) + 1
                if trailing and nxt != b and start > 0:
                    # "X (both cams), POI 1 after (both cams)": the clause the "after" ends is the later one
                    w.use(a, b)
                    marks.append((start, start, "then"))
                    continue
                # "finish POI 2 and after go to POI 1": "after" before an imperative is "afterwards"
                verb_after = label == "after" and a > 0 and w.tokens[a - 1] in ("and", ",") and b < n and not w.tokens[b].endswith("ing") \
                    and re.match(r"(?:" + NAV_VERBS + "|" + ACTION_VERBS + r"|do|take|make)\b", w.joined(b, n)) is not None
                trailing = trailing or verb_after
                if trailing and w.tokens[a - 1] == "and" and (w.tokens[b:b + 1] == [","] or verb_after):
                    a -= 1  # "X and after, Y" is "X and afterwards, Y"
                marks.append((a, b, "then" if trailing else label))
        marks.extend(self._done_ends(w, marks))
        marks.extend(self._gerund_ends(w, marks))
        marks.sort()
        twice = [(m1, m2) for m1, m2, m3 in zip(marks, marks[1:], marks[2:], strict=False)
                 if m1[2] == m3[2] == "then" and m2[2] == "," and m1[1] == m2[0] and m2[1] == m3[0] and w.tokens[m2[0]] == ","]
        for m1, m2 in twice:
            # "and then, only after that, ...": one step said twice
            w.use(m1[0], m2[1])
            marks = [m for m in marks if m not in (m1, m2)]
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
        subject_agent: str | None = None
        subject_senses: list[str] = []
        whole = False  # an empty "once all of that is done" piece before the next frame
        local_then: list[int] = []  # the frames of the sentence before a "then" inside it
        clause_start = 0  # where in `here` the clause after a "but" starts

        def agent_only(f: Frame) -> bool:
            # ("Only the visual robot is needed: ...": the senses a robot is named by are its own)
            return f.agent is not None and not (f.mentions or f.action or f.negative or f.same or f.all_senses) and f.kind == "inspect" \
                and set(f.senses) <= set(self.senses.of_robot.get(f.agent, ()))

        # "Spot-IR and Spot-RGB, please inspect ...": robots addressed together at the start of the
        # sentence do the work after the comma, each in its own senses
        addressed = self._addressed(w, items, groups)
        label_team: list[str] = []
        for gi, g in enumerate(groups):
            lo, hi, lab, sp = g[0][0], g[-1][1], g[0][2], g[0][3]
            mine = [it for it in items if lo <= it.lo < hi]
            if gi < len(addressed):
                label_team.append(addressed[gi])
                continue
            frame = self._frame(k, w, lo, hi, mine)
            if frame is None:
                if lab in ("then", "before", "after", "until", "once"):
                    later = any(any(g2[0][0] <= it.lo < g2[-1][1] for it in items) for g2 in groups[gi + 1:])
                    postposed = here and lab == "then" and sp[0] == self.reading.frames[here[-1][0]].hi and (
                        w.tokens[sp[1]:sp[1] + 1] in ([], [","], [";"], [":"])) and re.fullmatch(r"second|secondly|third|next|(?:the\s+)?(?:very\s+)?last(?:\s+\w+(?:\s+\w+)?)?|afterwards?|later|"
                                                                       r"(?:(?:should|must|will|can|may|has to|have to)\s+)?(?:(?:comes?|goes?|follows?)\s+)?after", w.joined(*sp))
                    opening = self.reading.frames[here[0][0]].text.lower() if here else ""
                    ex = [m for m in self.reading.frames[here[0][0]].mentions if m.kind == "explicit"] if here else []
                    if here and (not later or postposed) and lab == "then" and re.match(r"(?:at|for|on|in)\b", opening) \
                            and len(ex) == 1 and len(ex[0].places) == 1 and not ex[0].distributive:
                        # "At POI 1, thermal comes last": last among the work at that place
                        self.reading.frames[here[-1][0]].last_here = True
                        w.use(*sp)
                    elif here and (not later or postposed) and lab == "then":
                        # "... and the visual inspection afterwards": the piece before comes later
                        self.step += 1
                        self.reading.frames[here[-1][0]].step = self.step
                        self.reading.frames[here[-1][0]].event = True
                        self.reading.tailed.add(k)
                        # "..., and the thermal goes last": after all the work before it, not place by place
                        self.reading.frames[here[-1][0]].after_all = re.search(r"\blast\b", w.joined(*sp)) is not None
                        w.use(*sp)
                    elif later and lab in ("then", "once", "after") and (
                            not here or (lab != "then" and (re.search(r"\b(?:done|finished|complete|completed|over|ready)$", w.joined(lo, hi))
                                                            or _SAID_WORK_OVER.fullmatch(w.joined(lo, hi))))):
                        # "Once finished, ...", "After that, ...": after the sentence before; "X, and
                        # once that is done, Y": a clause of nothing but "that is done" is the
                        # subordinate one, so Y is the later step, not the earlier
                        self.step += 1
                        w.use(*sp)
                        whole = whole or sp in self._whole_marks
                    elif lab == "before" and here and re.fullmatch(r"(?:that|this|doing (?:so|that|this)|it)", w.joined(lo, hi)):
                        # "Photograph POI 1 and, before that, heat-scan POI 2": before the clause said
                        # before, so the work after it is what that clause comes after
                        w.use(lo, hi)
                        carry = ("after", sp)
                    else:
                        carry = (lab, sp)
                continue
            if carry[0] == "then" and lab in ("once", "after", "before", "until") and gi + 1 < len(groups):
                pass  # "and afterwards, only when X is done, Y": X relates to Y, and Y is the later step
            elif carry[0] != ",":
                (lab, sp), carry = carry, (",", (0, 0))
            alone = all(not any(g2[0][0] <= it.lo < g2[-1][1] for it in items) for g2 in groups if g2 is not g)
            if frame.in_order and not here and alone and not (frame.senses or frame.all_senses or frame.negative or frame.action) \
                    and all(m.kind == "ref" and m.said in _THE_WORK_SAID for m in frame.mentions):
                # "Do them in exactly this order.", "In that order." as a sentence of its own: the work
                # said before, in the order it was said; it adds no work
                chain = [idx for idx, f in enumerate(self.reading.frames) if f.sentence < k and f.kind == "inspect" and not f.negative]
                frames = self.reading.frames
                if any(frames[i].first or frames[i].last_here for i in chain):
                    # "The heat scan goes first; it must be in this order": the order said, said again (the work
                    # in the order it was said would undo it)
                    frame.in_order = False
                    continue
                if len(chain) > 1:
                    self.reading.relations.extend(itertools.pairwise(chain))
                    frame.in_order = False  # said of the work before, as relations
                    continue
                said = self.reading.frames[chain[0]] if chain else None
                if said is None or (len(said.senses) < 2 and sum(len(m.places) for m in said.mentions) < 2 and not said.all_senses):
                    self.reading.unread.append((frame.text, "an order was said of less than two tasks said before"))
                    continue
            if frame.in_order and here and not (frame.senses or frame.mentions or frame.action):
                # ", in that order" is said of the clause before: of its frames when it has several
                # ("Thermally check POI 1 and visually check POI 2, in that order"), else of its senses
                # or places ("visually and thermally")
                said_with = self.reading.frames[here[-1][0]].group
                chain = [idx for idx, _lab, _sp in here if self.reading.frames[idx].kind == "inspect"]
                said = self.reading.frames[here[-1][0]]
                one_task = len(chain) == 1 and len(said.senses) < 2 and not said.all_senses and not said.negative \
                    and len(said.mentions) == 1 and said.mentions[0].kind == "explicit" and len(said.mentions[0].places) == 1
                run = k
                while run in self.joined:
                    run -= 1
                if one_task and run < k:
                    # "Heat-scan POI 2; photograph POI 1; heat-scan POI 1, in that order": the pieces a
                    # semicolon joins are the sentence the order is said of
                    chain = [idx for idx, f in enumerate(self.reading.frames) if run <= f.sentence < k and f.kind == "inspect"
                             and not f.negative] + chain
                    self.reading.relations.extend(itertools.pairwise(chain))
                elif one_task:
                    self.reading.unread.append((w.source(frame.lo, frame.hi), "an order was said of one task: which tasks does it order?"))
                elif len(chain) > 1:
                    self.reading.relations.extend(itertools.pairwise(chain))
                else:
                    for f in self.reading.frames:
                        f.in_order = f.in_order or f.group == said_with
                continue
            if agent_only(frame) and gi + 1 < len(groups) and (w.tokens[g[-1][1]:g[-1][1] + 1] == [":"] or (
                    gi == 0 and lo == 0 and w.tokens[g[-1][1]:g[-1][1] + 1] == [","] and (not frame.senses or self._addressed_by_description(w, lo, hi)))):
                # "Spot-IR: thermal survey of both POIs": the robot does what follows the colon;
                # "spot_ir, you take the same point": what follows the robot addressed
                label_agent = frame.agent
                continue
            subject = frame.agent is not None and frame.kind == "inspect" and not (frame.mentions or frame.action or frame.negative or frame.same)
            # (a "then" with nothing after it is the robot's own "afterwards": "the visual one only after it has finished")
            said_after = gi + 1 < len(groups) and any(groups[gi + 1][0][0] <= it.lo < groups[gi + 1][-1][1] for it in items)
            if subject and said_after and groups[gi + 1][0][2] == "then" and groups[gi + 1][0][3][0] == hi:
                # "the other robot should then do the same", "the same robot should then check poi_2": the
                # robot (and the senses it was said by) is the subject of what follows "then"
                subject_agent, subject_senses = frame.agent, list(frame.senses)
                continue
            places_only = frame.kind == "places"
            if here and frame.negative and not (frame.senses or frame.all_senses or frame.mentions or frame.action or frame.same or frame.agent) \
                    and self.reading.frames[here[-1][0]].kind == "places" and (w.tokens[frame.lo - 1:frame.lo] in ([":"], ["-"], ["–"], ["—"]) or (
                        w.tokens[frame.lo - 1:frame.lo] == [","] and frame.hi == len(w) and self.reading.frames[here[-1][0]].lo == 0)):
                # "Point of interest #2: skip", "the further point: nothing", "Other one, nothing.": no work at
                # the place of the label (a comma only between a sentence's place and its closing negation)
                frame.mentions = list(self.reading.frames[here[-1][0]].mentions)
            # (the frame an "after" relates this one to is not what it refers to: "X only on completion of that survey")
            partner = here[-1][0] if here and lab in ("after", "before", "until") else -1
            said_last = next((g for j, g in reversed(list(enumerate(self.reading.frames))) if g.kind == "inspect" and g.senses and not g.negative
                              and g.sentence >= k - 1 and j != partner), None)
            if frame.kind == "inspect" and not (frame.senses or frame.all_senses or frame.negative) and said_last is not None \
                    and _THOSE_WORK.search(frame.text.lower()):
                # "..., and once both of those looks are finished, ...": the work said before, in its senses
                frame.senses = list(said_last.senses)
            if subject_agent is not None and frame.agent is None:
                frame.agent, subject_agent = subject_agent, None
                frame.senses = frame.senses or subject_senses
            if label_team and frame.agent is None and frame.kind in ("inspect", "places"):
                if not (frame.senses or frame.all_senses or frame.negative):
                    frame.senses = [x for x in self.senses.all if any(x in self.senses.of_robot.get(r, ()) for r in label_team)]
                if frame.kind == "places":
                    frame.kind, frame.action, frame.scope = "inspect", True, False
            if label_agent is not None and frame.agent is None:
                frame.agent = label_agent
                if frame.kind == "places":
                    # "Spot-IR: POI 1 and POI 2": the robot's own inspection at those places
                    frame.kind, frame.action, frame.scope = "inspect", True, False
                    for a, b, _m in w.find(LIGHT_VERBS, frame.lo, frame.hi, free=True):
                        w.use(a, b)
            ordered_next = gi + 1 < len(groups) and groups[gi + 1][0][2] in ("before", "after", "until", "then")
            fronted_order = len(here) == 1 and here[0][1] in ("once", "after", "before", "until")
            if frame.kind == "places" and here and lab == "," and not frame.first and not ordered_next and not fronted_order:
                # "Thermally and visually inspect POI 1, POI 2": a list of the places of the frame before
                # (not after a fronted ordering clause: "Before POI 1, POI 2" relates the two)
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
            if places_only and len(here) > 1 and lab in ("after", "before", "until", "once") and self._subject_pronoun(frame, here[-1][0]):
                # "spot ir goes first at each poi, spot rgb after it": the pronoun is the work said
                # before the clause it is in (a robot, or "the thermal one"), not that clause's place
                said = self.reading.frames[here[-2][0]]
                frame.kind, frame.senses, frame.agent, frame.action, frame.scope = said.kind, list(said.senses), said.agent, True, False
                frame.mentions, frame.all_senses = list(said.mentions), said.all_senses
                places_only = False
            elided_then = False
            # ("a photo, then POI 2: a heat scan": a label of its own after work, no elided verb)
            ahead = self.reading.frames[here[-1][0]] if here else None
            label_after_work = frame.heads and ahead is not None and (
                ahead.kind == "navigate" or bool(ahead.senses or ahead.all_senses))
            if places_only and here and self.reading.frames[here[-1][0]].kind != "places" and not WHOLE_WORK.search(frame.text.lower()) \
                    and not (frame.restated or label_after_work) \
                    and not _DONE.search(frame.text.lower()) and (
                    lab in ("then", "before", "after", "until") or (lab == "and" and self.reading.frames[here[-1][0]].first)):
                # "check the bedroom and then the living room": the verb is elided ("POI 2 before
                # POI 1" relates two places, each all the work there)
                prev = self.reading.frames[here[-1][0]]
                frame.kind, frame.senses, frame.action, frame.scope = prev.kind, list(prev.senses), True, False
                frame.all_senses = frame.all_senses or (prev.all_senses and prev.instruments)  # "the far POI first (both cams), then the near one"
                frame.agent = frame.agent or prev.agent
                # the order is between the two places of this action only, not a step of the whole
                # instruction ("spot_rgb: POI 1 and then POI 2. spot_ir: POI 2 and then POI 1.")
                elided_then = lab == "then"
                lab = "after_local" if elided_then else lab
            trip = self.reading.frames[here[-1][0]] if here else None
            if frame.heads and trip is not None and lab in ("then", "and", ",") and trip.kind == "navigate" and trip.mentions \
                    and all(m.kind in ("explicit", "all") for m in trip.mentions) and not (trip.negative or trip.agent or trip.first):
                # "Visit POI 1 then POI 2: a photo and a heat scan": the trip is the first part of the label
                trip.kind, trip.scope = "places", True
            if lab == "except":
                # "all POIs except POI 2": what follows is taken out of what was said before
                frame.negative = True
                frame.except_ = True
                frame.kind = "inspect" if frame.kind == "places" else frame.kind
                w.use(*sp)
            if lab != "and" or not here:
                self.group += 1
            frame.group = self.group
            idx = len(self.reading.frames)
            gap = w.tokens[self.reading.frames[here[-1][0]].hi:frame.lo + 1] if here else []
            if {"but", "whereas", "while", "whilst"} & set(gap):
                clause_start = len(here)  # "X at poi_1, but poi_2 needs A and then B": a clause of its own
            if {"whereas", "while", "whilst"} & set(gap):
                local_then = []  # "A first and then B, while the other robot does C": C is in no step of that "then"
            tasked = [j for j, _lab, _sp in here[clause_start:] if self.reading.frames[j].kind in ("inspect", "navigate", "places")
                      and not self.reading.frames[j].negative and not self._scope_label(w, j)]
            # "At POI 2, visual first, then thermal": under one place said in front, a "first ... then" is that place's order only
            fronted = bool(here) and self._one_place_front(here[0][0])
            if lab == "then" and tasked and (fronted or not any(self.reading.frames[j].first for j in tasked)) \
                    and sp not in {(a, b) for a, b, _l in self._pre_marks} and not frame.negative:
                # "poi_2 needs a thermal and then a visual inspection", "Visually inspect POI 1, then
                # POI 2 thermally": a "then" inside a sentence orders the work of that sentence only,
                # not what earlier sentences asked for
                local_then = tasked
                w.use(*sp)
            elif lab == "then":
                self.step += 1
                w.use(*sp)
                frame.after_all = sp in self._whole_marks
                local_then = []
            if local_then and lab == "and" and here and self.reading.frames[here[-1][0]].closed:
                local_then = []  # "..., and inspect POI 2 thermally": a clause of its own, after a comma
            if local_then and lab == "," and w.tokens[sp[0]:sp[1]] == [":"]:
                local_then = []  # "POI 2, then POI 1: photo and heat scan at each": the work the places in turn are a label of
            if local_then and lab in ("then", "and"):
                self.reading.then_pairs.extend((j, idx) for j in local_then)
            frame.after_all, whole = frame.after_all or whole, False
            frame.step = self.step
            self.reading.frames.append(frame)
            if elided_then:
                self.reading.relations.append((here[-1][0], len(self.reading.frames) - 1))
                w.use(*sp)
            if frame.kind == "places" and local_then and lab == "then":
                self._whole_place(w, idx)  # "..., and only then start on anything at POI 1"
            here.append((len(self.reading.frames) - 1, lab, sp))
        self._relate(w, here)

    @staticmethod
    def _done_ends(w: Words, marks: list[tuple[int, int, str]]) -> list[tuple[int, int, str]]:
        """"when both IR checks are finished the RGB robot checks POI 2": a leading "once"/"after"
        clause ends at its word of completion even with no comma after it."""
        out: list[tuple[int, int, str]] = []
        for a, b, lab in marks:
            if lab not in ("once", "after") or (a > 0 and w.tokens[a - 1] not in (",", ";", ":", "and", ".")):
                continue
            end = min((s for s, _e, _l in marks if s >= b), default=len(w))
            done = w.find(_DONE.pattern, b, end)
            # "... is finished at POI 1, ...": a phrase after the completion word is still its clause's
            k = done[0][1] if done else end
            while k < end and w.tokens[k] in _PLACE_ADVERBS and k + 1 < end and w.tokens[k + 1] in _INVERTED:
                k += 1  # "only when they're both done there do they go over to ...": the place adverb is the clause's
            if done and k < end and w.tokens[k] not in _CLAUSE_TAILS:
                out.append((k, k, ","))
        return out

    @staticmethod
    def _gerund_ends(w: Words, marks: list[tuple[int, int, str]]) -> list[tuple[int, int, str]]:
        """"..., and after photographing POI 1 heat-scan POI 2": a clause of a connective and a gerund
        ends where an imperative verb starts the clause it is fronted in, even with no comma."""
        out: list[tuple[int, int, str]] = []
        for _a, b, lab in marks:
            if lab not in ("once", "after", "before", "until") or b >= len(w) or not w.tokens[b].endswith("ing"):
                continue
            end = min((s for s, _e, _l in marks if s >= b), default=len(w))
            for k in range(b + 2, end):
                if w.tokens[k].endswith(("ing", "ed")) or not re.match(r"(?:" + ACTION_VERBS + r")\b", w.joined(k, end)):
                    continue
                while k > b + 2 and re.fullmatch(MOD, w.tokens[k - 1]):
                    k -= 1  # "heat scan POI 2": the verb's sense word starts the clause
                # (only after the gerund's place: "after taking a thermal image of it" holds a noun "image")
                if re.fullmatch(r"\d+|it|them|both|pois?|there|[a-z]+_\d+", w.tokens[k - 1]):
                    out.append((k, k, ","))
                    break
        return out

    @staticmethod
    def _coordinated(w: Words, it: Item, mine: list[Item]) -> bool:
        """Is a conjunction between the instrument `it` and every sense said outright in its frame?"""
        return ClauseReader._beside_senses(w, it, mine, lambda between: bool({"and", "&", "+", "plus", "or", ",", "/"} & between))

    @staticmethod
    def _listed_with_senses(w: Words, it: Item, mine: list[Item]) -> bool:
        """Is the sense noun `it` a conjunct next to every sense said outright ("heat + photo",
        "photo and heat scan")? Not when other words stand between ("Film POI 1 and POI 2 thermally")."""
        return ClauseReader._beside_senses(w, it, mine, lambda between: bool(between) and between <= {"and", "&", "+", "plus", ",", "/", "a", "an", "the"}
                                           and bool(between - {"a", "an", "the"}))

    @staticmethod
    def _beside_senses(w: Words, it: Item, mine: list[Item], joins: Callable[[set[str]], bool]) -> bool:
        """Do the words between `it` and each sense said outright in its frame pass `joins`?"""
        return all(joins(set(w.tokens[s.hi:it.lo] if s.hi <= it.lo else w.tokens[it.hi:s.lo])) for s in mine if s.kind == "sense")

    @staticmethod
    def _addressed_by_description(w: Words, lo: int, hi: int) -> bool:
        """"The dog with infrared, send him to ...": a robot named by what it carries, then a comma
        ("The visual one, too" is the visual work again)."""
        return any(t in ("with", "carrying", "equipped", "fitted", "having", "without", "lacking") for t in w.tokens[lo:hi])

    def _addressed(self, w: Words, items: list[Item], groups: list[list[tuple[int, int, str, tuple[int, int]]]]) -> list[str]:
        """The robots of "Spot-IR and Spot-RGB, please ...": two or more pieces from the start of the
        sentence joined by "and", each only a robot (and the senses it is named by), then a comma
        and more; [] otherwise."""
        agents: list[str] = []
        for gi, g in enumerate(groups):
            lo, hi, lab = g[0][0], g[-1][1], g[0][2]
            mine = [it for it in items if lo <= it.lo < hi]
            robots = [str(it.value) for it in mine if it.kind == "agent"]
            if (gi == 0) != (lab != "and") or len(robots) != 1 or not all(it.kind in ("agent", "sense") for it in mine) or (gi == 0 and lo != 0) \
                    or not {str(it.value) for it in mine if it.kind == "sense"} <= set(self.senses.of_robot.get(robots[0], ())):
                return []
            agents.append(robots[0])
            if w.tokens[hi:hi + 1] == [","]:
                return agents if len(agents) > 1 and gi + 1 < len(groups) else []
        return []

    @staticmethod
    def _senses_only(items: list[Item], lo: int, hi: int) -> bool:
        mine = [it for it in items if lo <= it.lo < hi]
        return bool(mine) and all(it.kind in ("sense", "wsense", "isense", "missing") for it in mine)

    def _starts_frame(self, w: Words, items: list[Item], lo: int, hi: int, plo: int, phi: int) -> bool:
        """Does the piece after an "and" start a frame of its own (an action, a sense, an agent, a
        report; a place with its own instrument only when the piece before has one too)?"""
        mine = [it for it in items if lo <= it.lo < hi]
        before = [it for it in items if plo <= it.lo < phi]
        # "(heat + photo)": a sense noun is its own action, not a verb that opens a frame
        # ("heat scan" is a noun too; "thermally scan" is a verb)
        nouns = {(it.lo, it.hi) for it in mine if it.kind == "wsense" or (it.kind == "sense" and it.hi - it.lo > 1 and not w.tokens[it.lo].endswith("ly"))}
        kinds = {it.kind for it in mine if not (it.kind == "action" and (it.lo, it.hi) in nouns)}
        places_before = [it.hi for it in before if it.kind == "place"]
        if kinds == {"place"} and places_before and any(it.kind == "first" and it.lo >= max(places_before) for it in before):
            return True  # "POI 2 first and POI 1 second": the ordinal closes the frame before; the verb is elided
        if not kinds - {"place"}:
            return False
        first = min(mine, key=lambda it: it.lo)
        if w.tokens[lo] in _DOING and kinds & {"sense", "wsense", "isense", "all", "missing"}:
            return True  # "Photograph POI 1 and do everything at POI 2 with both cameras": a verb of its own
        if first.kind == "place" and isinstance(first.value, placefind.Mention) and first.value.kind != "ref":
            # "Examine POI 1 and POI 2 with the IR camera": one frame; "Image POI 1 with the
            # thermal camera and POI 2 with the colour camera": two
            return any(it.kind in ("sense", "all", "agent", "missing") for it in before) and bool(kinds & {"sense", "all", "agent", "missing"})
        if kinds <= {"sense", "wsense", "isense", "missing"} and before and max(before, key=lambda it: it.hi).kind in ("sense", "wsense", "isense", "missing") \
                and max(before, key=lambda it: it.hi).hi >= max((it.hi for it in before), default=0):
            # "inspect POI 1 visually and thermally": senses after the senses that end the piece before
            return False
        if kinds <= {"sense", "wsense", "isense", "missing", "place"} and not any(it.kind in ("action", "nav", "report", "same", "neg") for it in before):
            # "thermal and visual inspections", "visually and thermally characterize": one frame is fine too
            return any(it.kind in ("sense", "wsense", "isense") for it in before)
        return True

    def _relate(self, w: Words, here: list[tuple[int, str, tuple[int, int]]]) -> None:
        """Relations the connectives between the frames of a sentence say."""
        rel = self.reading.relations
        for pos, (idx, lab, sp) in enumerate(here):
            if pos == 0:
                continue
            prev = here[pos - 1][0]
            # "Photograph and heat-scan POI 2 before ...": the verbs that share the object said before
            # ("Photograph POI 1 and heat-scan POI 2 after ..." orders its last clause only)
            group = self.reading.frames[prev].group
            mates = [j for j, _lab, _sp in here[:pos] if self.reading.frames[j].group == group and self.reading.frames[j].kind == "inspect"
                     and not self.reading.frames[j].negative and not self.reading.frames[j].mentions
                     and not self.reading.frames[j].free_time] if lab in ("before", "after", "until") else []  # (work said to go whenever waits for nothing)
            earlier = [j for j in mates if j != prev] + [prev]
            condition = (lab == "once" or (lab == "after" and self._said_again(idx))) and pos + 1 < len(here) and here[pos + 1][1] != "and"
            if lab == "until" and self._fronted_in_clause(w, here, pos):
                # "..., and until POI 2 is photographed, do not scan it": the wait is the next clause's,
                # whose work may be asked for or not; reported, never read as the clause before waiting
                self.reading.unread.append((w.source(sp[0], self.reading.frames[idx].hi), "an 'until' said before the work that waits: say 'X only after Y'"))
                w.use(*sp)
                continue
            if lab in ("after", "before") and self._fronted_in_clause(w, here, pos):
                # "Photograph POI 2, and after scanning POI 1, photograph POI 1": the "after" clause is
                # fronted in the clause it opens, so it relates to the work after its comma, not before
                nxt = here[pos + 1][0]
                rel.append((idx, nxt) if lab == "after" else (nxt, idx))
            elif condition:
                # "..., and once both are done, visually inspect them", "IR at both POIs, and after
                # both of those, RGB at POI 1": the clause of work said already is the next one's condition
                rel.append((idx, here[pos + 1][0]))
            elif lab == "before" and not self._no_start:
                rel.extend((j, x) for x in self._listed_with(here, pos) for j in earlier)
            elif lab == "before" or lab in ("after", "until"):
                rel.extend((x, j) for x in self._listed_with(here, pos) for j in earlier)
                if lab == "until":
                    # "have it wait at each one until spot_ir is done there": the waiting is the relation's
                    for a, b, _m in w.find(r"(?:(?:has|have|must|should|will|needs?) to\s+|must\s+|should\s+|will\s+|may\s+|can\s+)?(?:wait|waits|waiting)",
                                           self.reading.frames[prev].lo, self.reading.frames[prev].hi, free=True):
                        w.use(a, b)
            elif lab == "once":
                rel.extend((x, prev) for x in self._listed_with(here, pos))
            else:
                continue
            w.use(*sp)
            self._whole_place(w, prev, idx)
        if here and len(here) > 1 and here[0][1] in ("once", "after", "before", "until"):
            # "Once a POI has been photographed, take ...", "Prior to any thermal imaging, take ..."
            # ("Once the thermal at POI 1 and the thermal at POI 2 are done, ...": a list ends at the comma)
            fronted = self._listed_with(here, 0, commas=False)
            first, second = here[0][0], here[min(len(fronted), len(here) - 1)][0]
            main = self._listed_with(here, len(fronted)) if len(fronted) < len(here) else [second]
            rel.extend((x, y) if here[0][1] in ("once", "after") else (y, x) for x in fronted for y in main if x != y)
            w.use(*here[0][2])
            self._whole_place(w, first, second)

    def _fronted_in_clause(self, w: Words, here: list[tuple[int, str, tuple[int, int]]], pos: int) -> bool:
        """Does the connective of here[pos] open a new clause ("..., and after X, Y"), its piece closed
        by a comma before the work of the next piece?"""
        _idx, _lab, sp = here[pos]
        if pos + 1 >= len(here) or sp[0] == 0 or w.tokens[sp[0] - 1] not in ("and", ",", ";", "but", "then"):
            return False
        nxt, nlab, nsp = here[pos + 1]
        # (a "then" before the connective is carried to the piece after its comma: "..., then after X, Y")
        closed = (nlab == "," and w.tokens[nsp[0]:nsp[1]] in ([","], [])) or (nlab == "then" and "then" in w.tokens[max(0, sp[0] - 2):sp[0]])
        return closed and self.reading.frames[nxt].kind in ("inspect", "navigate")

    def _listed_with(self, here: list[tuple[int, str, tuple[int, int]]], pos: int, commas: bool = True) -> list[int]:
        """The frame after an order word and the noun phrases "and" lists with it in its clause
        ("only after the visual at poi_1 and the visual at poi_2 are complete": both are before)."""
        out, listed = [here[pos][0]], 1
        for idx, lab, _sp in here[pos + 1:]:
            f = self.reading.frames[idx]
            if lab not in (("and", ",") if commas else ("and",)) or f.negative or f.free_time or f.kind != "inspect" \
                    or not _NOUN_PHRASE.match(f.text.lower()) or _OWN_PREDICATE.search(_LIST_DONE.sub("", f.text.lower())):
                break
            out.append(idx)
            if lab == "and":
                listed = len(out)  # ("A, B and C": a comma lists only when an "and" closes the list)
        return out[:listed]

    def _one_place_front(self, i: int) -> bool:
        """Is frame i one place said in front of its sentence ("At POI 2, ...", "At POI 2 do it ...",
        "POI 2: ...", "Visit POI 2: ...")?"""
        f = self.reading.frames[i]
        named = [m for m in f.mentions if m.kind == "explicit"]
        one = len(named) == 1 and len(named[0].places) == 1 and not named[0].distributive
        return one and (f.heads or (f.sentence > 0 and re.match(r"(?:at|for|on|in)\s", f.text.lower()) is not None and named[0].lo == f.lo + 1))

    def _scope_label(self, w: Words, i: int) -> bool:
        """Is frame i places that head the sentence's work ("At both POIs: heat scan, then photo",
        "For each POI, photo then heat scan"), not work a "then" orders?"""
        f = self.reading.frames[i]
        return f.kind == "places" and f.scope and (w.tokens[f.hi:f.hi + 1] == [":"] or (
            f.lo == 0 and f.closed and re.match(r"(?:at|for|on|in)\s", f.text.lower()) is not None))

    def _subject_pronoun(self, f: Frame, prev: int) -> bool:
        """Is frame f only a pronoun ("it", "him", "her") after a clause that names no place of its
        own ("spot rgb after it"), so that it refers to the work said before that clause?"""
        p = self.reading.frames[prev]

        def named(g: Frame) -> set[str]:
            return {x for m in g.mentions if m.kind in ("explicit", "all") for x in m.places}

        # ("the heat robot checks point 2, then the camera robot checks point 2 after it": "it" is not
        # the place both clauses name, but the other robot)
        before = self.reading.frames[prev - 1] if prev > 0 else None
        other_robot = before is not None and before.sentence == p.sentence and bool(named(p)) and named(p) == named(before) \
            and p.agent is not None and before.agent not in (None, p.agent)
        return bool(f.mentions) and all(m.kind == "ref" and m.said in ("it", "him", "her") for m in f.mentions) \
            and f.text.lower() in ("it", "him", "her") and p.kind == "inspect" and not p.negative \
            and (not named(p) or other_robot) and (p.agent is not None or bool(p.senses))

    def _said_again(self, i: int) -> bool:
        """Does frame i only refer back to work said before ("both of those", "the IR readings are
        in"): no place of its own named, no new action?"""
        f = self.reading.frames[i]
        return f.kind == "inspect" and not f.negative and not f.agent and all(m.kind == "ref" for m in f.mentions) \
            and (bool(f.mentions) or bool(_DONE_OR_IN.search(f.text.lower())))

    def _whole_place(self, w: Words, *related: int) -> None:
        """"until all work at poi_1 is done", "before anything starts at poi_2", "nobody starts at
        poi_2 until ...": in an ordering, a place with a word for all its work is all the work there."""
        for i in related:
            f = self.reading.frames[i]
            if not f.mentions or not (f.kind == "places" or (f.kind == "inspect" and f.action and not f.senses and not f.all_senses)):
                continue
            if f.kind == "inspect" and not f.negative and not f.agent and WHOLE_WORK.search(f.text.lower()):
                # "before any work starts at poi_2": the work there, whatever it is
                f.kind, f.action, f.any_ = "places", False, False
            for a, b, _m in w.find(r"all(?:\s+of)?(?:\s+the)?(?:\s+(?:work|tasks?|jobs?))?|anything|everything|nobody|no one|no robot|neither robot|anyone|anybody|any robot|either robot|"
                                   r"(?:work|tasks?|jobs?)|(?:starts?|begins?|starting|beginning|happens?|goes on|takes place)(?:\s+(?:at|on|with))?|"
                                   r"(?:is|are|has been|have been|gets?)?\s*(?:done|finished|complete|completed|over)", f.lo, f.hi, free=True):
                w.use(a, b)

    @staticmethod
    def _gapped_senses(w: Words, mine: list[Item]) -> bool:
        """A place, then work of one sense implied by its noun ("a photo"), then "and" and another
        place with a sense said outright ("POI 2 a heat scan")."""
        places = [it for it in mine if it.kind == "place"]
        for weak in (it for it in mine if it.kind == "wsense"):
            if not any(p.hi <= weak.lo for p in places):
                continue
            for t in range(weak.hi, len(w)):
                if w.tokens[t] not in ("and", ",", ";", "while", "but"):
                    continue
                later = [p for p in places if p.lo > t]
                if later and any(it.kind == "sense" and it.value != weak.value and it.lo > later[0].lo for it in mine):
                    return True
        return False

    @staticmethod
    def _work_follows(w: Words, lo: int) -> bool:
        """Work is named in the rest of the sentence (a sense or an action noun)."""
        return re.search(r"\b(?:" + SENSE_ALT + "|" + ACTION_NOUNS + r")\b", w.joined(lo)) is not None

    # one frame ---------------------------------------------------------------------------------------
    def _frame(self, k: int, w: Words, lo: int, hi: int, mine: list[Item]) -> Frame | None:
        if not mine:
            return None
        f = Frame(k, lo, hi, 0, text=w.source(lo, hi), closed=w.tokens[hi:hi + 1] in ([","], [";"], [":"]))
        strong = any(it.kind == "sense" for it in mine)
        for it in mine:
            if it.kind == "tool" and strong and self._coordinated(w, it, mine):
                # "thermally and with the sensor": work of its own, in a sense not said
                self.reading.unread.append((w.source(it.lo, it.hi), "which sensor? say thermal or visual"))
            if it.kind in FLAG_OF_ITEM:
                setattr(f, FLAG_OF_ITEM[it.kind], True)
            elif it.kind == "sense" or (it.kind == "wsense" and (not strong or self._listed_with_senses(w, it, mine))):
                # "Film POI 1 thermally": the sense said outright overrides the verb's; "heat + photo": both
                f.senses.append(str(it.value))
            elif it.kind == "isense" and (not strong or self._coordinated(w, it, mine)):
                # "thermally, with the camera": the camera is the thermal one; "with the thermal and
                # with the camera": work of its own
                f.senses.append(str(it.value))
            elif it.kind == "missing":
                f.missing.append(str(it.value))
            elif it.kind == "count":
                f.count = int(str(it.value))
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
        if strong and self._gapped_senses(w, mine):
            # "Give POI 1 a photo and POI 2 a heat scan": two works with the verb said once; the
            # outright sense must not override the other place's photo in silence
            self.reading.unread.append((f.text, "each place has work of its own sense: say each with its own verb"))
        if any(it.kind == "all" and it.value == "instrument" for it in mine):
            # "photograph them with both cameras": every camera's sense, the verb's own is one of them;
            # "visually, with both cameras" says one sense and two instruments
            f.instruments = True
            if not strong:
                f.senses = []
        if f.kind == "navigate" and (f.action or f.senses or f.all_senses):
            f.kind = "inspect"  # "send the robots to characterize ...": the trip is part of it
        if f.pro:
            f.same = True
        if f.same and f.mentions and not (f.senses or f.all_senses or f.negative or f.agent) and w.tokens[hi:hi + 1] in ([":"], ["-"], ["–"], ["—"], ["("]) \
                and any(t in ALL_SENSE_WORDS for t in w.tokens[hi + 1:]):
            # "Same deal at the bucket: visual, then thermal": the work after the colon is what is the
            # same, said again in full; the "same" is its label of places
            f.same, f.action, f.kind, f.scope, f.restated = False, False, "places", True, True
        if f.kind == "navigate" and f.mentions and all(m.kind in ("explicit", "all") for m in f.mentions) \
                and not (f.negative or f.agent or f.first or f.same) \
                and w.tokens[hi:hi + 1] in ([":"], ["-"], ["–"], ["—"]) and self._work_follows(w, hi + 1):
            # "Visit POI 1: a heat scan, then a photo": the trip names the places of the work listed
            # after it, for every item of the list, as "At POI 1:" does
            f.kind, f.scope, f.heads = "places", True, True
        if f.action or f.senses or f.all_senses or f.same or f.negative or f.agent or f.kind != "inspect":
            for a, b, _m in w.find(LIGHT_VERBS, lo, hi, free=True):
                w.use(a, b)
        elif f.mentions and not f.first:
            f.kind = "places"  # "At each point of interest, ...", "Both POIs: ...": places for the sentence
            f.scope = True
            f.heads = w.tokens[hi:hi + 1] in ([":"], ["-"], ["–"], ["—"]) and self._work_follows(w, hi + 1) \
                and all(m.kind in ("explicit", "all") for m in f.mentions)
            # "Do poi_1 before poi_2", "finish POI 2", "move on to POI 1": all the work at a place
            for a, b, _m in w.find(r"do|does|doing|handle|handles|handling|tackle|tackles|finish|finishes|finishing|complete|completes|completing|"
                                   r"(?:start|starts|starting|begin|begins|beginning|work|working)\s+on|"
                                   r"(?:move|moving|moves|go|going|goes|proceed|proceeding)\s+on\s+to|"
                                   # "before touching the farther one", "before entering POI 2": starting the work there
                                   r"touch|touches|touching|enter|enters|entering|approach|approaches|approaching|get\s+to|getting\s+to|"
                                   r"(?:move|moving|moves|go|going|goes|head|heading|heads)\s+(?:over\s+)?to", lo, hi, free=True):
                w.use(a, b)
        if f.agent is not None and not self.senses.of_robot.get(f.agent) and f.kind == "inspect" and not f.senses:
            f.bad_agent = f"{f.agent} has no camera or sensor to inspect with"

        return f
