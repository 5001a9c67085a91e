"""Misspellings and shorthand of the parser's own words, respelt once before any reader runs.

People type instructions on phones and in chat: "thermla", "insepct", "modalites", "sopt b";
"vis", "therm", "char.", "excl", "pt 2", "w/", "b4". Two rules, each reported to the user as a
warning naming the typed word and what it was read as:

1. A typo of a domain word (`targets`: senses, inspection verbs and nouns, constraint, order,
   permission, place, robot and leapfrog words) is corrected when exactly one of them, and no
   function word, is one edit away (Damerau-Levenshtein: a letter dropped, added, changed, or two
   neighbours swapped) and the typed word has 5+ letters; a 4-letter word only when two
   neighbouring letters are swapped ("sopt" -> "spot") or a letter was dropped ("nevr" ->
   "never"). Never a word the parser spells anywhere (`known_words`), a common English word
   (`english.NEAR_DOMAIN_WORDS`), a name of the team or the world, a number or an id.
2. Shorthand (`SHORTHAND`, `_NUMBERED`) of exactly one domain word is written out.

Two candidates at the same distance are never guessed between: the word stays as typed, and a
reader that cannot use it reports it unread, as before.
"""

from __future__ import annotations

import importlib
import pkgutil
import re
import types
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cache

from fleet.language.offline import dialect
from fleet.language.offline.english import NEAR_DOMAIN_WORDS
from fleet.language.offline.leapfrog.lexicon import TYPO_WORDS
from fleet.language.offline.lexicon import ORDER_AFTER, ORDER_FIRST, ROOMS
from fleet.language.offline.senses import SENSE_INSTRUMENTS, SENSE_MODIFIERS, SENSE_NOUNS, SENSE_VERBS
from fleet.language.offline.state import ParseState
from fleet.language.offline.vocabulary import inspect_noun_forms, inspect_verb_forms, noun_forms
from fleet.language.offline.words import CONSTRAINT_WORDS, FUNCTION_WORDS

#: shorthand -> the words it stands for; no key is a word the parser reads, and where one is also
#: an English word ("char", "temp", "cant") the domain's sense is the one said to robots
SHORTHAND: dict[str, str] = {
    # senses clipped in notes ("IR+vis survey", "therm+vis")
    "vis": "visual", "visu": "visual", "therm": "thermal", "thrm": "thermal", "thml": "thermal",
    "temp": "temperature", "temps": "temperatures", "img": "image", "imgs": "images", "vid": "video", "vids": "videos",
    "foto": "photo", "fotos": "photos",
    "tqa": "thermal qa",
    # inspection nouns clipped ("thermal char.", "visual insp of POI 1")
    "char": "characterisation", "chars": "characterisations", "charac": "characterisation", "charact": "characterisation",
    "insp": "inspection", "insps": "inspections", "inspec": "inspection", "meas": "measurement", "msmt": "measurement",
    "chk": "check", "chks": "checks",
    # a chart's and a log's "obs" ("thermal obs due", "visual obs at POI 1"), and "reqd" ("IR reqd")
    "obs": "observation", "reqd": "required",
    # places and robots ("both locs", "tgt 2")
    "pts": "points", "locs": "locations", "stn": "station", "stns": "stations", "tgt": "target", "tgts": "targets", "pnt": "point", "pnts": "points",
    "rbt": "robot", "rbts": "robots", "spt": "spot",
    # the one-robot-per-place rule ("excl per poi"; "mutex" is read by the rule itself)
    "excl": "exclusive", "simul": "simultaneously", "simult": "simultaneously",
    "concurr": "concurrently",
    # leapfrog ("2 m segs", "fwd")
    "segs": "segments", "fwd": "forward", "incr": "increment", "incrs": "increments", "dist": "distance",
    # order and connectives ("b4 the photo", "w/ the IR dog", "thru")
    "b4": "before", "bfr": "before", "aftr": "after", "thn": "then", "nxt": "next", "seq": "sequence",
    "w/": "with", "w/o": "without", "w/out": "without", "thru": "through",
    # a ticket's priority ("prio: high"), never "prior" (an order word) by a dropped letter
    "prio": "priority",
    # contractions typed without the apostrophe ("the other dog isnt needed"); "cant" and "wont" as
    # English words (a jargon, a habit) are not said to robots
    "isnt": "isn't", "arent": "aren't", "cant": "can't", "didnt": "didn't", "shouldnt": "shouldn't",
    "mustnt": "mustn't", "couldnt": "couldn't", "wouldnt": "wouldn't", "wasnt": "wasn't", "werent": "weren't",
    "hasnt": "hasn't", "havent": "haven't", "neednt": "needn't", "shant": "shan't",
    # ("thats all", "thats it": the closer of a list)
    "thats": "that's",
}
#: two neighbouring letters swapped in a reference word ("its fine if tehy overlap"): function words are
#: no targets of rule 1 (too many English words are one edit from one), so the common slips are listed;
#: none is an English word (checked against a word list)
SLIPS: dict[str, str] = {
    "teh": "the", "hte": "the", "tehy": "they", "thye": "they", "htey": "they", "tehm": "them", "thme": "them",
    "thier": "their", "theri": "their", "tehir": "their", "tehre": "there", "theer": "there", "thsee": "these", "tehse": "these",
    "thsoe": "those", "thoes": "those", "tohse": "those", "tihs": "this", "thsi": "this", "htis": "this", "taht": "that", "thta": "that",
    "htat": "that", "eahc": "each", "ecah": "each", "aech": "each", "btoh": "both", "boht": "both", "ohter": "other", "otehr": "other",
    "othre": "other", "ohters": "others", "otehrs": "others", "eihter": "either", "etiher": "either", "niether": "neither",
    "neihter": "neither",
}
#: a clipped word whose point is no full stop when a lower-case word, a number or a sign follows
#: ("thermal char. poi_1 + poi_2")
_POINTED = frozenset({"char", "charac", "charact", "insp", "inspec", "meas", "tgt", "pnt", "incr", "temp", "vis", "therm",
                      "excl", "simul", "simult", "concurr", "chk", "dist", "seq", "obs"})
#: abbreviations the parser reads as they are, whose point is no full stop either ("max. one robot
#: per POI", "approx. 21 m out")
_POINT_ONLY = frozenset({"max", "min", "approx", "incl", "excl"})
#: shorthand of two words, written out only where the one meant stands: "excl per poi" is
#: exclusive, "all POIs excl. poi_2" is excluding (left as typed)
_ONLY_BEFORE = {"excl": re.compile(r"\s*(?:per|at|on|for|in|rule|constraint)\b|\s*[,;:)]|\s*$")}
#: a place noun clipped before its number ("pt 2", "PT2", "pnt. 1"; "poi2" is read as it is)
_NUMBERED = re.compile(r"(?<![\w-])(pts?|pnts?|tgts?)\.?\s*(\d+)(?![\w.-])", re.I)
_PLACE_OF = {"pt": "point", "pts": "points", "pnt": "point", "pnts": "points", "tgt": "target", "tgts": "targets"}

#: place, robot and work nouns the frame readers match in patterns, not in a table
_DOMAIN_NOUNS = ("point", "interest", "location", "place", "site", "target", "waypoint", "robot", "sensor", "camera",
                 "modality", "mode", "sense", "channel", "exclusivity", "occupancy", "rule", "constraint", "order",
                 "sequence", "inspection", "characterization", "visit", "lane", "segment", "increment")
_DOMAIN_WORDS = ("exclusive", "exclusively", "simultaneously", "concurrently", "together", "alternately", "respectively",
                 "thermal", "visual", "thermally", "visually", "before", "after", "afterwards", "then", "first", "second",
                 "finally", "lastly", "both", "each", "every", "others", "other", "except", "without", "between",
                 # permission and prohibition ("robots are alowed to share"), need and quantity
                 "allowed", "permitted", "forbidden", "prohibited", "sharing", "occupy", "occupied", "occupying",
                 "simultaneous", "concurrent", "overlap", "overlapping", "required", "necessary", "needed", "optional",
                 "excluding", "including", "either", "neither", "instead", "separate", "sequence", "sequential",
                 "sequentially", "ordering", "whichever", "anything", "everything", "everywhere", "anywhere")


@dataclass(frozen=True)
class Respelling:
    """One word respelt: as typed, what it is read as, and where it was in the text."""

    typed: str
    read_as: str
    start: int
    end: int

    def warning(self) -> str:
        return f"read {self.typed!r} as {self.read_as!r}"


@cache
def targets() -> frozenset[str]:
    """The domain words a typo is corrected to."""
    out: set[str] = set(inspect_verb_forms()) | set(inspect_noun_forms()) | set(CONSTRAINT_WORDS) | set(TYPO_WORDS) | set(_DOMAIN_WORDS)
    for table in (SENSE_MODIFIERS, SENSE_NOUNS, SENSE_VERBS, SENSE_INSTRUMENTS):
        for words in table.values():
            out.update(words)
    for noun in _DOMAIN_NOUNS:
        out |= noun_forms(noun)
    out.update(w for phrase in (*ORDER_FIRST, *ORDER_AFTER) for w in phrase.split())
    return frozenset(w for w in out if re.fullmatch(r"[a-z]{4,}", w))


@cache
def known_words() -> frozenset[str]:
    """Every word a string of the parser spells (its tables, patterns and messages, not its
    docstrings, which quote typos as examples): a word the parser reads anywhere is never respelt."""
    out: set[str] = set(FUNCTION_WORDS)
    package = importlib.import_module(__package__ or "fleet.language.offline")
    for info in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
        if info.name.rsplit(".", 1)[-1] not in ("spelling", "english", "dialect"):
            module = importlib.import_module(info.name)
            for text in _strings(module, module.__name__, set(), set()):
                out.update(re.findall(r"[a-z]+", text.lower()))
    return frozenset(out)


def _strings(obj: object, module: str, seen: set[int], docs: set[str]) -> Iterator[str]:
    """The strings a module's tables, patterns and code hold, its docstrings (`docs`) left out."""
    if id(obj) in seen:
        return
    seen.add(id(obj))
    if isinstance(obj, (types.ModuleType, type, types.FunctionType)) and isinstance(obj.__doc__, str):
        docs.add(obj.__doc__)
    if isinstance(obj, str):
        if obj not in docs:
            yield obj
    elif isinstance(obj, re.Pattern):
        yield obj.pattern
    elif isinstance(obj, (tuple, list, set, frozenset)):
        for item in obj:
            yield from _strings(item, module, seen, docs)
    elif isinstance(obj, dict):
        for key, value in obj.items():
            yield from _strings(key, module, seen, docs)
            yield from _strings(value, module, seen, docs)
    elif isinstance(obj, types.CodeType):
        for const in obj.co_consts:
            yield from _strings(const, module, seen, docs)
    elif isinstance(obj, types.FunctionType) and obj.__module__ == module:
        yield from _strings(obj.__code__, module, seen, docs)
    elif isinstance(obj, type) and obj.__module__ == module:
        for value in vars(obj).values():
            yield from _strings(value.__func__ if isinstance(value, (staticmethod, classmethod)) else value, module, seen, docs)
    elif isinstance(obj, types.ModuleType) and obj.__name__ == module:
        for name, value in vars(obj).items():
            if not name.startswith("__"):
                yield from _strings(value, module, seen, docs)


_LETTERS = "abcdefghijklmnopqrstuvwxyz"


def _swaps(word: str) -> set[str]:
    """`word` with two neighbouring letters swapped."""
    return {word[:i] + word[i + 1] + word[i] + word[i + 2:] for i in range(len(word) - 1)}


def _inserts(word: str) -> set[str]:
    """`word` with one letter added: what it is when a letter was dropped ("nevr" for "never")."""
    return {word[:i] + c + word[i:] for i in range(len(word) + 1) for c in _LETTERS}


def one_edit(word: str) -> set[str]:
    """Every string one Damerau-Levenshtein edit from `word` (a letter dropped, added or changed, or
    two neighbours swapped)."""
    splits = [(word[:i], word[i:]) for i in range(len(word) + 1)]
    out = {a + b[1:] for a, b in splits if b} | _swaps(word)
    out |= {a + c + b[1:] for a, b in splits if b for c in _LETTERS}
    out |= {a + c + b for a, b in splits for c in _LETTERS}
    out.discard(word)
    return out


def correction(word: str, names: frozenset[str] = frozenset()) -> str | None:
    """The one domain word a typed lower-case `word` is a typo of (None: no such word, or two)."""
    if (not word.isalpha() or len(word) < 4 or word in targets() or word in names or word in NEAR_DOMAIN_WORDS
            or word in known_words() or word in SHORTHAND):
        return None
    edits = one_edit(word)
    # a function word is a candidate too: "sould" is "should" or "could" as much as "sound"
    found = ((_swaps(word) | _inserts(word) if len(word) == 4 else edits) & targets()) | (edits & _FUNCTION - targets())
    if len(found) > 1 and _one_family(found):
        # "thermaly": "thermal" or "thermally", one word in two forms; the form that ends as typed
        found = {f for f in found if f[-2:] == word[-2:]}
    return found.pop() if len(found) == 1 and not found <= _FUNCTION - targets() else None


#: function words, the other words a typo may be of (those that are domain words aside: "spot", "robot")
_FUNCTION = frozenset(w for w in FUNCTION_WORDS if w.isalpha() and len(w) >= 3)


def _one_family(words: set[str]) -> bool:
    """Are the words forms of one word (the shortest begins each of the others)?"""
    stem = min(words, key=len)
    return all(w.startswith(stem) for w in words)


def _cased(typed: str, new: str) -> str:
    return new.capitalize() if typed[:1].isupper() and not typed.isupper() else new


#: a word (or "w/", "w/o", "w/out", "b4"; a possessive's noun), with the point after it when a lower-case word,
#: a number, a sign or "POI" follows; or "w/" glued to its noun ("w/IR")
#: (a dialect form or phrase first: "an di" is one, before "an" is a word of its own)
_WORD = re.compile(r"(?<![\w'’-])(?:(" + dialect.APOSTROPHE_PATTERN + r")|([wW]/)(?!o\b|out\b)(?=[A-Za-z])|([A-Za-z]+(?:/(?:o|out)?)?|[bB]4)"
                   r"(\.(?=\s*(?:[a-z0-9_+&,;(]|POIs?\b|$)))?(?![\w-])(?!['’](?!s\b)))")


def respell(text: str, names: frozenset[str] = frozenset()) -> tuple[str, list[Respelling]]:
    """`text` with shorthand written out and typos corrected, and each change (spans in `text`).
    `names`: the team's and the world's own words (robot ids, object names), never respelt."""
    found: list[Respelling] = []

    def numbered(m: re.Match[str]) -> str:
        new = f"{_PLACE_OF[m.group(1).lower()]} {m.group(2)}"
        found.append(Respelling(m.group(0), new, m.start(), m.end()))
        return new

    # the place numbers first, on the text as typed; then the words, each change's span mapped back
    numbered_text = _NUMBERED.sub(numbered, text)
    first = list(found)
    found.clear()

    def word(m: re.Match[str]) -> str:
        if m.group(2):  # "w/IR"
            found.append(Respelling(m.group(2), "with", m.start(), m.end()))
            return "with "
        if m.group(1):  # "readin'", "y'all", "an' a'", "an di": a dialect form with an apostrophe, or a phrase
            found.append(Respelling(m.group(1), dialect.written_out(m.group(1)) or m.group(1), m.start(), m.end()))
            return _cased(m.group(1), found[-1].read_as)
        typed, point = m.group(3), m.group(4) or ""
        low = typed.lower()
        if low in names:
            return m.group(0)
        new = SHORTHAND.get(low) or SLIPS.get(low) or dialect.WORDS.get(low)
        if new is not None and (low not in _ONLY_BEFORE or _ONLY_BEFORE[low].match(numbered_text, m.end())):
            if point and low in _POINTED:  # "char." is "characterisation", no full stop
                typed, point = m.group(0), ""
        else:
            new = correction(low, names)
        if new is None:
            return typed if point and low in _POINT_ONLY else m.group(0)
        found.append(Respelling(typed, new, m.start(), m.start() + len(typed)))
        return _cased(typed, new) + point

    out = _WORD.sub(word, numbered_text)
    return out, sorted(first + [_back(r, first) for r in found], key=lambda r: r.start)


def _back(r: Respelling, first: list[Respelling]) -> Respelling:
    """A change found in the text after the place numbers were written out, with its span in `text`."""
    shift = 0
    for f in sorted(first, key=lambda f: f.start):
        if f.start + shift >= r.start:
            break
        shift += len(f.read_as) - (f.end - f.start)
    return Respelling(r.typed, r.read_as, r.start - shift, r.end - shift)


def as_typed(span: str, changes: list[Respelling], typed: str) -> str:
    """A span of the respelt text as the user typed it in `typed` ("visual characterisation" ->
    "vis char"); a span the user typed as it is stays as it is."""
    if not changes or span.lower() in typed.lower():
        return span
    out = span
    for r in changes:
        out = re.sub(r"(?<![\w'])" + re.escape(r.read_as) + r"(?![\w'])", r.typed.rstrip("."), out, flags=re.I)
        if out.lower() in typed.lower():
            break
    return out


_QUOTED = re.compile(r"'(?:[^'\\]|\\.)*'|\"(?:[^\"\\]|\\.)*\"")


def quoted_as_typed(message: str, changes: list[Respelling], typed: str) -> str:
    """A message with each span it quotes as the user typed it."""
    if not changes:
        return message
    return _QUOTED.sub(lambda m: m.group(0)[0] + as_typed(m.group(0)[1:-1], changes, typed) + m.group(0)[-1], message)


def names(st: ParseState) -> frozenset[str]:
    """The words of the team's and the world's own names (robot ids and profiles, location ids,
    object, furniture and room names): a user's name for a thing is never respelt."""
    phrases = [*ROOMS, *st.world.furniture_phrases, *st.world.object_phrases, *st.team.location_ids]
    phrases += [r.id for r in st.team.robots] + [r.profile for r in st.team.robots]
    if st.scene is not None:
        phrases += [o.id for o in st.scene.objects] + [f.id for f in st.scene.furniture]
    return frozenset(w for p in phrases for w in re.split(r"[^a-z]+", p.lower()) if w)
