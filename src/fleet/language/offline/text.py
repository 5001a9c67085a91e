"""Text helpers shared by the readers: sentence splitting, prepositions, ordering barriers,
clause cuts at a new verb, and the wording of task descriptions."""

from __future__ import annotations

import re

from fleet.language.offline.grounding import room_phrases
from fleet.language.offline.lexicon import (
    FILLERS,
    ORDER_AFTER,
    ORDER_FIRST,
    VERB_FORMS,
    VERBS,
)

# text helpers

ROOM_RE = "|".join(re.escape(r) for r in room_phrases())
VERB_ALT = "|".join(sorted((re.escape(f) for f in VERB_FORMS), key=len, reverse=True))
NEXT = r"next to|close to|near to|near|beside|besides|by the side of|adjacent to|alongside"
PREP = re.compile(
    r"\b(on top of|" + NEXT + r"|in front of|out of|inside of|onto|into|inside|within|from|to|on|in|at|with|for|so that|so|by|under|behind)\b"
)
BARRIER = re.compile(
    r"(?:,|;)?\s*\b(?:and then|after all (?:this|that)|after that|afterwards|afterward|then|finally|lastly|subsequently|(?<!the )next(?!\s+to))\b,?\s*"
)
REPORT_NOUN = r"(?:make|do|write up|draw up|put together|prepare|produce|create|send|give|deliver|generate|file|submit|provide)\s+(?:an?\s+|the\s+|one\s+)?(?:\w+\s+)?(?:reports?|summary|summaries|write-ups?)\b"
VERB_SPLIT = re.compile(r"(?:\s+(?=placing\b|arranging\b|setting\b)|,?\s*as well as\s+|,\s*(?:and\s+)?(?:also\s+)?|\s+and\s+(?:also\s+)?|\s+also\s+)(?=(?:(?:help me|please|could you|can you|let's|lets|make sure to|make sure you|be sure to|remember to|don't forget to|do not forget to)\s+)?(?:" + VERB_ALT + r")\b|" + REPORT_NOUN
                         + r"|give (?:it|them|\w+ \w+) an? (?:\w+ )?(?:clean|wash|wipe|scrub|rinse)\b|(?:put|pour|add) (?:some )?water\b)")
SPEAKER = re.compile(
    r"^(?:so that i can|so i can|so that we can|so we can|i'll|i will|i can|i'm going to|i am going to|we'll|we will|we can|you can|and|"
    r"(?:i|we|you)(?=\s+(?:" + "|".join(sorted(VERB_FORMS, key=len, reverse=True)) + r")\b))\s+"
)
NUM = re.compile(r"^(\d+)\s+")
#: finite verbs that make a clause a statement ("Guests are coming"), not an order
FINITE = frozenset({"is", "are", "was", "were", "will", "would", "have", "has", "had", "can", "could", "should", "must",
                     "weren't", "aren't", "isn't", "wasn't", "won't", "don't", "doesn't", "didn't", "am", "be"})



#: "... to the kitchen counter Place them next to each other": a capitalised imperative right after
#: a lower-case word starts a sentence whose full stop was left out
_LOST_STOP = re.compile(r"(?<=[a-z]) (?=(?:" + "|".join(v.capitalize() for v in VERBS) + r") )")


def sentences(text: str) -> list[str]:
    return [p for p, _semi in _pieces(text)]


def after_semicolon(text: str) -> set[int]:
    """The indices (in `sentences(text)`) of the sentences a semicolon joins to the one before:
    "Heat-scan POI 2; photograph POI 1; ..., in that order" says its order of all of them."""
    return {k for k, (_p, semi) in enumerate(_pieces(text)) if semi and k > 0}


def _pieces(text: str) -> list[tuple[str, bool]]:
    """The sentences, each with whether a semicolon ended the one before it."""
    # "POI no. 2", "No. 1": the abbreviation's point ends no sentence
    text = re.sub(r"\b(no|nr|num|nos)\.\s*(?=\d)", r"\1 ", text, flags=re.I)
    # "occupancy: max. one robot", "approx. 3 m": a bound's abbreviation before its number ends no sentence
    text = re.sub(r"\b(max|min|approx|ca)\.\s*(?=\d|one\b|a single\b)", r"\1 ", text, flags=re.I)
    # "i.e. let them share", "e.g. the cone", "Dr. Okafor": an abbreviation's point ends no sentence
    text = re.sub(r"\b(i\.e|e\.g|viz|dr|mr|mrs|ms|prof)\.(?=\s)", r"\1", text, flags=re.I)
    # "Yours faithfully, H. Pemberton (ret.)": a signature's initial ends no sentence
    text = re.sub(r"(?<=, )([A-Z])\.\s+(?=[A-Z][a-z]+(?:\s*\([^)]*\))?\s*$)", r"\1 ", text)
    text = _LOST_STOP.sub(". ", text)
    text = _AND_AFTER.sub("and afterwards", text)
    text = _THEN_AFTER_THAT.sub("", text)
    text = _AND_WORK_AFTER_IT.sub(r"and then \1", text)
    text = _BOTH_OF_THOSE_DONE.sub("both", text)
    text = _split_labels(text)
    text = _join_requests(text)
    parts = re.split(r"(?<=[.!?;])\s+|(?<=[.!?])$", text)
    out: list[tuple[str, bool]] = []
    semi = False
    for part in parts:
        ends_semi = part.rstrip().endswith(";")
        clauses = [p for p in _place_order_clauses(_same_pattern(part.strip().rstrip(".!?;").strip())) if p]
        out.extend((p, semi and k == 0) for k, p in enumerate(clauses))
        if clauses:
            semi = ends_semi
    return out


#: "At POI 1 the visual is first, at POI 2 the thermal is first", "At POI 1 heat then photo, at POI 2
#: only the photo": clauses, each with its own fronted place, joined by a comma after an order;
#: each is said of its place alone, as two sentences are
_FRONTED = r"(?:at|for|on|in)\s"
_ORDER_WORD = re.compile(r"\b(?:first|before|after|then|afterwards|second|last|precedes?|follows?)\b", re.I)
_PLACE_ORDER_JOIN = re.compile(r",\s+(?:and\s+|but\s+|while\s+|whereas\s+)?(?=" + _FRONTED + r")", re.I)


#: "visual checks: poi1 then poi2<newline>thermal checks: ...": a line that opens with a label of its
#: own (or a place before an arrow: "POI 2 -> photo") is a sentence of its own, though the line
#: before ends with no stop
_LABELLED_LINE = re.compile(r"(?<=[\w)])[ \t]*\n+\s*(?=[A-Za-z][\w +&/-]{0,40}(?::|\s*(?:->|=>|\u2192|\u21d2)))")


#: "[ ] visual @ POI 2 [ ] thermal @ POI 2": the boxes of a checklist, each before an item of its own
_CHECKBOX = re.compile(r"\s*\[\s*[xX\u2713\u2714]?\s*\]\s*")


#: "1. Finish POI 2" at the start of a line: an item number, written as "1)" (which ends no sentence)
_NUMBERED_LINE = re.compile(r"^([ \t]*)(\d{1,2})\.(?=[ \t]+\S)", re.M)


#: a numbered line's end, where no stop ends it
_NUMBERED_LINE_END = re.compile(r"^([ \t]*\d{1,2}\.[ \t]+[^\n]*?[^\s.;:!?,])[ \t]*$(?=\n)", re.M)


#: "1. Visual, POI 2. 2. Thermal, POI 2.": item numbers inside a line, each after a sentence's end
_NUMBERED_INLINE = re.compile(r"(?:^|(?<=[.!?;]))([ \t]*)(\d{1,2})\.(?=[ \t]+[A-Za-z])")


def _inline_items(text: str) -> str:
    """Item numbers said in a line, read as "1)" as at the start of a line, when they count 1, 2, 3, ...
    (a lone "2." after "POI 2." may be the place's number repeated, or nothing of a list)."""
    found = list(_NUMBERED_INLINE.finditer(text))
    if len(found) < 2 or [int(m.group(2)) for m in found] != list(range(1, len(found) + 1)):
        return text
    return _NUMBERED_INLINE.sub(r"\1\2)", text)


#: "Sequence:" (or "Order:", "In this order:", "Steps:", "Procedure:") on a line of its own, over numbered or
#: bulleted lines: the items in turn (a list of "Tasks:" names work, in no order)
_SEQ_HEADING = (r"(?:the\s+)?(?:sequence|order|steps(?: in order)?|procedure|(?:run|running) order|(?:(?:do|please do|carry out|perform)\s+(?:these|them|the work|the following|it all)\s+)?"
                r"in (?:this|the following) order)(?:\s*,?\s*please)?")
_ORDERED_LIST = re.compile(r"^[ \t]*" + _SEQ_HEADING + r"[ \t]*:[ \t]*\n"
                           r"((?:[ \t]*(?:\d{1,2}[.)]|[-*•])[ \t]+[^\n]*\S[^\n]*(?:\n|$))+)", re.I | re.M)
_ITEM = re.compile(r"^[ \t]*(?:\d{1,2}[.)]|[-*•])[ \t]+(.*?)[ \t.;]*$")
#: an item that says its own order ("then ...", "once both are done, ...") is given no other
_THEN_ALREADY = re.compile(r"(?:then|next|after that|afterwards|finally|lastly|once|after|when|as soon as|following)\b", re.I)


#: "In this order, please: 1. X. 2. Y.": the same heading in a line, over items numbered 1, 2, ... in that line
_ORDERED_INLINE = re.compile(r"(?:^|(?<=[.!?]\s))[ \t]*" + _SEQ_HEADING + r"[ \t]*:[ \t]*(?=1[.)][ \t]+\S)([^\n]*)", re.I | re.M)
_INLINE_NUMBER = re.compile(r"(?:^|(?<=[.!?;,]\s)|(?<=[.!?;,]))[ \t]*(\d{1,2})[.)][ \t]+")


def _inline_in_turn(m: re.Match[str]) -> str:
    found = list(_INLINE_NUMBER.finditer(m.group(1)))
    if len(found) < 2 or [int(n.group(1)) for n in found] != list(range(1, len(found) + 1)):
        return m.group(0)
    ends = [n.start() for n in found[1:]] + [len(m.group(1))]
    items = [m.group(1)[n.end():e].strip(" \t.;,") for n, e in zip(found, ends, strict=True)]
    # the last item ends at its sentence's end; what follows it is no item ("... 3. Y. Thanks.")
    last = re.match(r"(.*?[^.!?;])[.!?;]\s+(\S.*)$", items[-1])
    rest = ""
    if last:
        items[-1], rest = last.group(1), " " + last.group(2)
    said = [item if k == 0 or _THEN_ALREADY.match(item) else "Then " + item for k, item in enumerate(items)]
    return " ".join(f"{item}." for item in said) + rest


def _in_turn(m: re.Match[str]) -> str:
    items = [im.group(1) for line in m.group(1).splitlines() if (im := _ITEM.match(line))]
    said = [item if k == 0 or _THEN_ALREADY.match(item) else "Then " + item for k, item in enumerate(items)]
    return "".join(f"{item}.\n" for item in said)


#: "- RGB at POI 2" on a line of its own: a bullet, which ends at the end of its line
_BULLET_LINE = re.compile(r"^([ \t]*[-*•][ \t]+[^\n]*?[^\s.;:!?,])[ \t]*$(?=\n)", re.M)


def list_lines(text: str) -> str:
    """Items of a list one a line as the parser reads them: a numbered item ("1. ...") as "1) ...",
    under "Sequence:" on a line of its own each item after the one before ("X. Then Y."), and a
    bullet ("- ...") ending at its line (the line after it is not part of it)."""
    text = _inline_items(_ORDERED_INLINE.sub(_inline_in_turn, _ORDERED_LIST.sub(_in_turn, text)))
    if len(_NUMBERED_LINE.findall(text)) > 1:
        # each numbered line ends at its line, as a bullet does ("1. thermal - cone" is not one list with the next line)
        text = _NUMBERED_LINE_END.sub(r"\1.", text)
    return _BULLET_LINE.sub(r"\1.", _NUMBERED_LINE.sub(r"\1\2)", text))


#: "## Rules" on a line of its own: a heading of the lines under it, a sentence of its own (the line
#: before it ends there too)
_MARKDOWN_HEADING = re.compile(r"(?:(?<=[^\s.;:!?])([ \t]*\n)|^)[ \t]*#{1,6}[ \t]+([^\n#]*?[^\s.;:!?#])[ \t]*#*[ \t]*$", re.M)


#: "- RGB at POI 1", "* IR at POI 2", "• both at POI 2": a line of a bulleted list
_BULLET_MARK = re.compile(r"^[ \t]*[-*\u2022\u2013][ \t]+(?=\S)", re.M)


def stop_labelled_lines(text: str) -> str:
    """A stop before each line that opens with a label and before each box of a checklist (the
    lines and the items are read as sentences, not as one list of senses and places); in a
    bulleted list, at the end of every line (the line after the list is no item of it)."""
    text = _MARKDOWN_HEADING.sub(lambda m: (".\n" if m.group(1) else "") + m.group(2) + ".", text)
    if len(_CHECKBOX.findall(text)) > 1:
        # (a box's item number says no more than the box: "[ ] 2. photo - cone")
        text = _CHECKBOX.sub(". ", re.sub(r"(" + _CHECKBOX.pattern + r")\d{1,2}[.)][ \t]+", r"\1", text))
    # "(do them in this order)" on a line of its own: a sentence of its own, not part of the line above
    text = re.sub(r"(?<=[\w)])[ \t]*\n\s*(?=\([^()\n]*\)[ \t]*(?:\n|$))", ". ", text)
    if len(_BULLET_MARK.findall(text)) > 1:
        text = re.sub(r"(?<![.;:!?])[ \t]*\n\s*", ". ", _BULLET_MARK.sub("", text.strip()))
    return _LABELLED_LINE.sub(". ", text)


#: "scan POI 2 and after POI 1": "and after" with only a short name behind it, no clause, is "and
#: afterwards" ("and after POI 1 is done, ..." and "and after both of those, ..." keep their clause)
_AND_AFTER = re.compile(r"\band after(?=(?:\s+(?!(?:is|are|was|were|has|have|had|gets?|got|been|done|finished|complete|completed|"
                        r"that|this|which|it|its|their|they|them|you|we|both|those|these|all|each|either)\b)[\w-]+){1,3}\s*(?:[.,;!?)]|$))", re.I)


#: "then after that", "then afterwards": two words for the one order, read as the second says it
_THEN_AFTER_THAT = re.compile(r"\bthen\s*,?\s+(?=(?:after (?:that|this)|afterwards?)\b)", re.I)


#: "once both of those are done": the two said before, as "once both are done" says them
#: "colour camera: POI 1, heat camera: POI 2", "IR: cone / RGB: bucket": a second label after a comma or a
#: spaced slash, in a sentence already labelled, opens a part of its own (read together, each label's
#: places ran into the other's)
_NEXT_LABEL = re.compile(r"(?<=\w)\s*(?:,|\s/)\s+(?=[A-Za-z][\w+&-]*(?:\s+[\w+&-]+){0,2}\s*:\s)")


#: "thermal at POI 1 / visual at POI 2": a spaced slash between two requests, each with its own place,
#: joins them as a comma does ("IR / RGB at both POIs" and "POI 1 / POI 2" stay lists)
_CLAUSE_SLASH = re.compile(r"(?<=\w)\s+/\s+(?=[A-Za-z][\w-]*\s+(?:at|on|of|for|to)\s)")
_PLACED = re.compile(r"\b(?:at|on|of|for|to)\s+[\w-]+(?:\s+[\w-]+)?$")


def _join_requests(text: str) -> str:
    def join(m: re.Match[str]) -> str:
        before = re.split(r"[.!?;,:\n]", text[:m.start()])[-1]
        return ", " if _PLACED.search(before) else m.group(0)
    return _CLAUSE_SLASH.sub(join, text)


def _split_labels(text: str) -> str:
    def part(m: re.Match[str]) -> str:
        before = re.split(r"[.!?;\n]", text[:m.start()])[-1]
        return ". " if ":" in before else m.group(0)
    return _NEXT_LABEL.sub(part, text)


_BOTH_OF_THOSE_DONE = re.compile(r"\bboth of (?:those|these|them)(?=\s+(?:are|were|have|had|get|got)\b)", re.I)
#: "do the photo first and the heat scan after it": the work after "and" is the later, as "and then ..." says
_AND_WORK_AFTER_IT = re.compile(r"\band\s+((?:the|a|an)\s+[\w-]+(?:\s+[\w-]+)?)\s+after\s+(?:it|that)(?=\s*(?:[.,;!?]|$))", re.I)


#: "Same pattern at POI 2: thermal, then visual.": the pattern is said again in full after the colon
_SAME_PATTERN = re.compile(r"(?:the\s+)?same\s+(?:pattern|procedure|drill|routine|deal|thing|again)\s+(?=(?:at|for|on)\s+[^:,.]{1,30}:\s*\S)", re.I)


def _same_pattern(sentence: str) -> str:
    """The work said after the colon, when it says its own order (else "the same" may carry an order
    of the work before that the words after the colon leave out, and it stays to be reported)."""
    m = _SAME_PATTERN.match(sentence)
    if not m or not _ORDER_WORD.search(sentence[sentence.index(":", m.end()):]):
        return sentence
    return sentence[m.end():]


def _place_order_clauses(sentence: str) -> list[str]:
    pieces = _PLACE_ORDER_JOIN.split(sentence)
    if len(pieces) > 1 and re.match(_FRONTED, sentence, re.I) and _ORDER_WORD.search(pieces[0]):
        return [p.rstrip(" ,") for p in pieces]
    return [sentence]


def strip_prefix(s: str, words: tuple[str, ...]) -> tuple[str, str | None]:
    for w in sorted(words, key=len, reverse=True):
        if s == w or s.startswith(w + " ") or s.startswith(w + ","):
            return s[len(w):].lstrip(" ,"), w
    return s, None


def clean_np(np: str) -> str:
    np = re.sub(r"[\"'()]", " ", np)
    np = re.sub(r"\s+of (?:water|juice|milk)\b", "", np)
    return re.sub(r"\s+", " ", np).strip(" ,.")


# ------------------------------------------------------------------------------------------------



CONNECTIVES = re.compile(
    r"\b(?:" + "|".join(re.escape(w) for w in sorted({*ORDER_FIRST, *ORDER_AFTER, *FILLERS, "also", "and", "please", "now", "then",
                                                       "as well as", "additionally", "in addition", "meanwhile", "but",
                                                       "at the same time", "simultaneously"}, key=len, reverse=True)) + r")\b")


def only_connectives(clause: str) -> bool:
    """"To begin", "Please, then": ordering and politeness words only."""
    return not re.sub(r"[\s,;:.!]+", "", CONNECTIVES.sub(" ", clause.lower()))


def relative_source(text: str) -> str:
    """"the jug that is in the kitchen" -> "the jug from the kitchen": where the object is now."""
    return re.sub(r"\b(?:that|which) (?:is|are|was|were|sits?|lies?|stands?) (?:currently |now )?(?:on top of|inside of|inside|within|in|on|at)\s+", "from ", text)


def is_poi(loc: str) -> bool:
    return bool(re.match(r"^(?:poi|point|target)", loc))


def looks_plural(words: str) -> bool:
    last = words.split()[-1] if words.split() else ""
    return last.endswith("s") and not last.endswith(("ss", "us", "is")) and last not in ("glass", "scissors", "toy_fruits", "spectacles")


def pretty(loc: str) -> str:
    m = re.fullmatch(r"poi_?(\d+)", loc)
    return f"point of interest {m.group(1)}" if m else loc


def move_desc(obj: str, target: str, relation: str, ref: str | None) -> str:
    rel = {"on": "to", "within": "into", "floor": "to the floor of"}[relation]
    text = f"Move {obj} {rel} {target}"
    return text + (f" next to {ref}" if ref else "")


#: a record's heading: "Lab run 7", "Lab note, run 3", "Trial 2", "Field log" (said before a colon)
HEADING = (r"(?:(?:(?:lab|field|test|trial)\s+(?:notes?|log|entry|record)|lab|field)(?:\s*,?\s*(?:run|trial|test|attempt)\s+(?:no\.?\s*)?\d+)?|"
           r"(?:run|trial|test|attempt)\s+(?:no\.?\s*)?\d+)")
