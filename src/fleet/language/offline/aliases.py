"""Names given to a team's places in the instruction: "poi_2 is the ice bucket", "poi_1 (the cone
over the heat pad)", "the cone on the heat pad is POI 1". The definition is read and used up; later
"the ice bucket", "the cone" or "the bucket" name that place (`places.find`)."""

from __future__ import annotations

import itertools
import re

from fleet.language.offline.senses import sense_of_word
from fleet.language.offline.vocabulary import inspect_noun_forms, inspect_verb_forms
from fleet.language.offline.words import CONSTRAINT_WORDS, FUNCTION_WORDS, Words
from fleet.model import Mission


def _split(text: str) -> list[str]:
    return text.split()


_ARTICLE = r"(?:the|a|an|our|that)"
#: prepositions that end the head of a noun phrase ("the cone | over the heat pad")
_PREPOSITIONS = frozenset(_split("over on in at by near under beside behind above below with of next inside"))
_NOT_NAMES = frozenset(_split("point points interest poi pois location locations place places site sites "
                              "target targets robot robots spot spots one ones same other thing things"))
_WORK = inspect_noun_forms() | inspect_verb_forms()
#: words that rank or judge a place rather than name it ("poi_1 is the priority")
_JUDGING = frozenset(_split("priority priorities important urgent main key critical focus start end goal hottest coldest closest nearest "
                            "farthest furthest biggest largest smallest best worst highest lowest"))


def _name_words(tokens: list[str]) -> bool:
    """Could these words name a thing at a place: a head with no action, sense, constraint or place
    word ("the ice bucket"), and what it is by ("over the heat pad") any plain words? A lone letter
    is a list's label ("poi_2 (b) photograph poi_1"), not a name."""
    cut = next((k for k, t in enumerate(tokens) if t in _PREPOSITIONS), len(tokens))
    head = [t for t in tokens[:cut] if t not in ("the", "a", "an")]
    # (a single letter or a roman numeral, "poi_1 (b) ...", "poi_1 (ii) ...", is a list's label, not a name)
    return bool(head) and len(tokens) <= 7 and all(
        t.isalpha() and len(t) > 1 and not re.fullmatch(r"[ivx]+", t) and t not in CONSTRAINT_WORDS and t not in _NOT_NAMES and t not in _WORK and t not in _JUDGING and sense_of_word(t) is None
        and t not in FUNCTION_WORDS for t in head) and all(t.isalpha() and t not in CONSTRAINT_WORDS for t in tokens[cut:])


def keys(phrase: list[str]) -> list[str]:
    """What the name may later be said as: all of it, its head ("cone" of "cone over the heat pad")
    and the head's last word ("bucket" of "ice bucket")."""
    phrase = [t for t in phrase if t not in ("the", "a", "an")]
    cut = next((k for k, t in enumerate(phrase) if t in _PREPOSITIONS), len(phrase))
    head = phrase[:cut]
    return list(dict.fromkeys(x for x in (" ".join(phrase), " ".join(head), head[-1] if head else "") if x))


def define(words: Words, team: Mission, aliases: dict[str, str]) -> list[tuple[str, list[str]]]:
    """Read the definitions of a sentence into `aliases` (name -> location), marking their words;
    returns the clauses that only give a name ("poi_2 is the ice bucket") with the name's keys, which
    say nothing unless the name is used later."""
    ids = "|".join(re.escape(loc) for loc in sorted(team.location_ids, key=len, reverse=True))
    if not ids:
        return []
    out: list[tuple[str, list[str]]] = []
    stops = [i for i, t in enumerate(words.tokens) if t in (",", ";", ":")]
    bounds = [-1, *stops, len(words)]
    for c0, c1 in itertools.pairwise(bounds):
        body = words.joined(c0 + 1, c1)
        m = re.fullmatch(r"(?:and\s+)?(" + ids + r")\s+(?:is|=)\s+" + _ARTICLE + r"?\s*(.+)", body) or \
            re.fullmatch(r"(?:and\s+)?" + _ARTICLE + r"\s+(.+?)\s+is\s+(" + ids + r")", body)
        if m is None:
            continue
        loc, name = (m.group(1), m.group(2)) if m.group(1) in team.location_ids else (m.group(2), m.group(1))
        if _name_words(name.split()):
            for key in keys(name.split()):
                aliases.setdefault(key, loc)
            out.append((words.source(c0 + 1, c1), keys(name.split())))
            words.use(c0 + 1, c1 + (1 if c1 < len(words) and words.tokens[c1] == "," else 0))
    # "let's call poi_1 'A' and poi_2 'B'", "let me call poi_2 point A", "we'll refer to POI 1 as alpha"
    one = r"(" + ids + r"|(?:poi|point of interest|point)\s*#?\s*\d+)\s+(?:as\s+)?(?:(?:point|poi|location|site|spot)\s+)?([a-z]+)"
    for a, b, m in words.find(r"(?:(?:let's|let us|let me|i'll|we'll|i will|we will|we|i)\s+)?(?:call|name|label|refer to)\s+" + one
                              + r"(?:\s*(?:,|and)\s*(?:\s*and\s+)?" + one + r")*", free=True):
        given = re.findall(one, m.group(0))
        places = [(_place_of(team, loc), name) for loc, name in given]
        if not all(loc is not None and (len(name) == 1 or _name_words([name])) for loc, name in places):
            continue
        for loc, name in places:
            aliases.setdefault(name, str(loc))
        words.use(a, b)
        out.append((words.source(a, b), [name for _loc, name in places]))
    # 'POI 2 (the "Site")', 'poi_1 (hereinafter "Location A")': a term defined in quotes, as a contract
    # defines it, names the place before it even when it is a place noun
    for a, b, m in words.find(r"(" + ids + r"|(?:poi|point of interest|point)\s*#?\s*\d+)\s+\(\s*(?:hereinafter\s+|referred to as\s+)?(?:the\s+)?"
                              r"([a-z]+(?:\s+[a-z]+)?)\s*\)", free=True):
        loc = _place_of(team, m.group(1))
        name = m.group(2)
        quoted = re.search(r"[\"“”]\s*" + re.escape(words.source(b - 2, b - 1)) + r"\s*[\"“”]", words.source(a, b), re.I)
        if loc is None or quoted is None or not all(t.isalpha() and t not in CONSTRAINT_WORDS and t not in FUNCTION_WORDS and t not in _WORK
                                                    and sense_of_word(t) is None for t in name.split()):
            continue
        aliases.setdefault(name, loc)
        words.use(words.tokens.index("(", a), b)
        out.append((words.source(a, b), [name]))
    # "poi_1 (the cone over the heat pad)": the parenthesis names the place before it
    for a, b, m in words.find(r"(" + ids + r")\s+\(\s*(?:" + _ARTICLE + r"\s+)?([a-z ]+?)\s*\)", free=True):
        name = m.group(2).split()
        if _name_words(name):
            for key in keys(name):
                aliases.setdefault(key, m.group(1))
            words.use(a + 1, b)
    return out


def _place_of(team: Mission, said: str) -> str | None:
    """A location id as said in a definition: "poi_1", "POI 1", "point of interest 2"."""
    if said in team.location_ids:
        return said
    n = re.sub(r"\D", "", said)
    found = [loc for loc in team.location_ids if re.match(r"^(?:poi|point|target|site)", loc) and re.sub(r"\D", "", loc) == n]
    return found[0] if len(found) == 1 else None


#: where a letter a place was called by stands for it: "A: thermal only", "at B", "A's photo", "point A"
_LETTER_BEFORE = frozenset(_split("at of for to on off from point poi location site spot and , ; : ( then before after"))
_LETTER_AFTER = frozenset(_split("'s : , ; ) and or first then last before after only too"))


def letters(words: Words, aliases: dict[str, str], lo: int, hi: int) -> list[tuple[int, int, str]]:
    """The letters the instruction called places by, where they stand for them: written as a
    capital, after a preposition or a place noun or before a colon, never the article "A"."""
    out: list[tuple[int, int, str]] = []
    for i in range(lo, hi):
        tok = words.tokens[i]
        if len(tok) != 1 or tok not in aliases or words.used[i] or words.source(i, i + 1) != tok.upper():
            continue
        before = words.tokens[i - 1] if i > 0 else ""
        after = words.tokens[i + 1] if i + 1 < len(words) else ""
        if after in _LETTER_AFTER or after == "" or before in _LETTER_BEFORE - {"", "and"}:
            start = i - 1 if before in ("point", "poi", "location", "site", "spot") and not words.used[i - 1] else i
            out.append((start, i + 1, tok))
    return out


def pattern(aliases: dict[str, str]) -> str | None:
    """A regex of the names, longest first, after a determiner ("the ice bucket", "that cone");
    a letter ("A") is found by `letters`."""
    if not any(len(k) > 1 for k in aliases):
        return None
    names = "|".join(re.escape(k).replace(r"\ ", r"\s+") for k in sorted(aliases, key=len, reverse=True) if len(k) > 1)
    return r"(?:the|that|this|our)\s+(" + names + r")"
