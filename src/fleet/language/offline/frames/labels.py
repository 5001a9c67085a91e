"""Labelled items of the user's own list and what is said of them by label: "Step 1: ... Step 2:
...", "Objective one: ... Objective two: ..., only after objective one", "(a) ...; (b) .... Item (a)
shall be completed prior to item (b)", "(i) ... and (ii) ..., with (ii) commencing only after (i) is
complete". Steps are in turn; other labels order nothing unless an order is said of them."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from fleet.language.offline.frames.model import Frame, Reading
from fleet.language.offline.words import Words

#: nouns that name an item of a list by its label
_NOUN = r"(?:step|objective|item|task|part|stage|phase|goal|cue)"
_NUMBERS = {"one": "1", "two": "2", "three": "3", "four": "4", "five": "5", "six": "6", "first": "1", "second": "2", "third": "3", "fourth": "4"}
_KEY = r"(\d|one|two|three|four|five|six|first|second|third|fourth|[a-h]|i|ii|iii|iv|v|vi)(?![\w'])"
#: "Step 1:", "Objective two -": a labelled item where a piece starts
_DEFINITION = re.compile(r"(" + _NOUN + r")\s+" + _KEY + r"\s*(?::|-|–|—)")
#: "item (2)", "objective one", "(ii)": an item referred to by its label
_REFERENCE = re.compile(r"(?:(" + _NOUN + r")\s+)?(?:\(\s*" + _KEY + r"\s*\)|" + _KEY + r")")
#: the connective of an order said of labelled items, and what "before" it means
_BEFORE = re.compile(r"(?:only\s+)?(?:before|prior to|ahead of|precedes?|preceding|comes? before)")
#: ("not before cue 1 is complete" is after it: the "not" is read with its connective, never left out)
_AFTER = re.compile(r"(?:only\s+)?(?:after|following|once|when|subsequent to|follows?|comes? after)|not\s+(?:before|prior to|ahead of|until|till)")
#: words between a label and the connective of its order ("item (2) must happen after ...")
_LINK = frozenset(["must", "shall", "should", "will", "is", "are", "to", "has", "have", "needs", "need", "can", "may", "only", "be", "been",
                   "get", "gets", "happen", "happens", "take", "takes", "place", "done", "completed", "finished", "complete", "carried",
                   "out", "performed", "start", "starts", "begin", "begins", "commence", "commences", "commencing", "starting",
                   "beginning", "come", "comes", "go", "goes"])  # (never "not": "item (2) must not start after item (1)")
#: a label said done after the connective ("after (i) is complete at both POIs")
_DONE = re.compile(r"(?:(?:is|are|has been|have been|was|were)\s+(?:fully\s+|entirely\s+|completely\s+)?(?:done|finished|complete|completed|over))?"
                   r"(?:\s*(?:at|on|for)\s+(?:both|all|each|every)\s+(?:of\s+the\s+)?(?:pois?|points?(?:\s+of\s+interest)?|sites?|places?|locations?|spots?))?")


def _key(word: str) -> str:
    return _NUMBERS.get(word, word)


@dataclass
class Definition:
    key: str
    noun: str  # "step", "objective", "" for a bare "(a)"
    sentence: int
    lo: int
    hi: int = 0  # where its item ends in its sentence (set once the sentence's labels are known)


@dataclass
class Order:
    lo: int
    hi: int
    earlier: str  # the key of the item that comes first ("" for the item the order stands in)
    later: str


@dataclass
class Labels:
    """The labelled items read so far and the frames of their work."""

    defined: dict[str, Definition] = field(default_factory=dict)
    work: dict[str, list[int]] = field(default_factory=dict)
    _last_step: str | None = None

    def read(self, k: int, w: Words) -> tuple[list[Definition], list[Order]]:
        """The sentence's labelled items and the orders said by label, their words marked used
        (a bare "(a)" is left to the list marks, which cut the sentence at it)."""
        defs: list[Definition] = []
        refs: list[tuple[int, int, str]] = []
        starts = {0} | {i + 1 for i, t in enumerate(w.tokens) if t in (",", ";", ":", ".", "(", "and")}
        i = 0
        while i < len(w):
            m = _DEFINITION.match(w.joined(i)) if i in starts and not w.used[i] else None
            if m and _key(m.group(2)) not in self.defined:
                b = i + len(Words.of(m.group(0)).tokens)
                w.use(i, b)
                defs.append(Definition(_key(m.group(2)), m.group(1), k, i))
                self.defined[defs[-1].key] = defs[-1]
                i = b
                continue
            m = _REFERENCE.match(w.joined(i)) if not w.used[i] else None
            if m and (m.group(1) or w.tokens[i] == "("):
                key = _key(m.group(2) or m.group(3))
                b = i + len(Words.of(m.group(0)).tokens)
                if key in self.defined:
                    refs.append((i, b, key))
                elif w.tokens[i] == "(" and (i in starts or (i > 0 and w.tokens[i - 1] in ("will", "to", "need", "needs", "must", "shall", "should"))):
                    defs.append(Definition(key, "", k, i))  # "(i) acquire ...": the list mark reads it
                    self.defined[key] = defs[-1]
                i = b
                continue
            i += 1
        for j, d in enumerate(defs):
            d.hi = defs[j + 1].lo if j + 1 < len(defs) else len(w)
        return defs, self._orders(k, w, defs, refs)

    def _orders(self, k: int, w: Words, defs: list[Definition], refs: list[tuple[int, int, str]]) -> list[Order]:
        out: list[Order] = []
        for a, b, key in refs:
            # the connective just before the label, its longest reading ("only after", "prior to")
            j = next((j for j in range(max(0, a - 4), a) if _BEFORE.fullmatch(w.joined(j, a)) or _AFTER.fullmatch(w.joined(j, a))), a)
            said = w.joined(j, a)
            if j == a:
                continue
            end = b + len(Words.of(m.group(0)).tokens) if (m := _DONE.match(w.joined(b))) and m.group(0) else b
            before = bool(_BEFORE.fullmatch(said))
            # the other side: a label earlier in the clause with only words of doing between ("item (2)
            # must happen after item (1)"), else the item the order stands in
            other = next(((oa, okey) for oa, ob, okey in refs if ob <= j and all(t in _LINK for t in w.tokens[ob:j])), None)
            if other is not None:
                lo = other[0] - 1 if other[0] > 0 and w.tokens[other[0] - 1] == "with" else other[0]
                w.use(lo, end)
                out.append(Order(lo, end, key if not before else other[1], other[1] if not before else key))
                continue
            own = next((d.key for d in defs if d.lo <= j < d.hi), "")
            w.use(j, end)
            out.append(Order(j, end, key if not before else own, own if not before else key))
        return out

    def relate(self, w: Words, reading: Reading, first_frame: int, defs: list[Definition], orders: list[Order]) -> None:
        """The work of the sentence's items, steps in turn, and the orders said by label."""
        frames = reading.frames

        def work(f: Frame) -> bool:
            return f.kind == "inspect" and not f.negative

        for d in defs:
            self.work[d.key] = [i for i in range(first_frame, len(frames)) if d.lo <= frames[i].lo < d.hi and work(frames[i])]
            if d.noun == "step":
                # "Step 1: ... Step 2: ...": each step after the one before it
                if self._last_step is not None:
                    reading.relations.extend((x, y) for x in self.work[self._last_step] for y in self.work[d.key])
                self._last_step = d.key
        for o in orders:
            earlier, later = self.work.get(o.earlier, []), self.work.get(o.later, [])
            if not earlier or not later or o.earlier == o.later:
                why = "which item? no labelled item of work goes by that label" if o.earlier and o.later else \
                    "an order said of a labelled item, but of what? say which item comes first"
                reading.unread.append((w.source(o.lo, o.hi), why))
                continue
            reading.relations.extend((x, y) for x in earlier for y in later)
