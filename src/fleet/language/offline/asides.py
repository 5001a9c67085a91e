"""Asides: everyday words that say nothing a task graph could hold ("my boss asked", "sorry",
"lol", "the weather is lovely").

A run of words that no reader used is reported as not understood, so an unknown word refuses the
instruction. A run whose every meaningful word is an aside word is chit-chat instead: the reading
keeps it as a remark (reported, never refused). One word of any other kind in the run (a typo, an
abbreviation, a place, a number, an order or a rule word) leaves the whole run unread, and so
does an apology or a hesitation with read words after it in its sentence ("POI 1, sorry, POI 2"
takes POI 1 back), and so does a person or an organisation in a clause with read words ("my
nephew will photograph POI 1": the work is not the robots').

The words are in asides.txt beside this module, grouped by topic. None of them may bear on the
graph: no negation, number, order, time, space, sharing, permission, condition, place, direction,
physical thing, robot, sense, action or reference word (tests/language/test_asides.py holds the
list to the parser's vocabularies).
"""

from __future__ import annotations

import re
from functools import cache
from importlib import resources

from fleet.language.offline.vocabulary import noun_forms, verb_forms

_GROUP = re.compile(r"\[([a-z-]+) (nouns|verbs|words)\]")


@cache
def groups() -> dict[str, frozenset[str]]:
    """topic -> its words with their inflections, as asides.txt lists them."""
    text = resources.files("fleet.language.offline").joinpath("asides.txt").read_text(encoding="utf-8")
    out: dict[str, set[str]] = {}
    words: set[str] = set()
    kind = "words"
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        head = _GROUP.fullmatch(line)
        if head is not None:
            words, kind = out.setdefault(head.group(1), set()), head.group(2)
            continue
        for word in line.split():
            words |= noun_forms(word) if kind == "nouns" else verb_forms(word) if kind == "verbs" else {word}
    return {topic: frozenset(ws) for topic, ws in out.items()}


@cache
def aside_words() -> frozenset[str]:
    """Every aside word, in every form listed or inflected."""
    return frozenset(w for ws in groups().values() for w in ws)


def is_aside(token: str) -> bool:
    """Is the (lower-case) word one that bears on no task, place, order, rule, count or sense?"""
    return token in aside_words()


#: the topics whose words could be who does the work or who gets it ("my nephew will photograph
#: POI 1", "the press office takes the photos")
_AGENT_TOPICS = ("people", "people-plurals", "office")


def is_agent(token: str) -> bool:
    """Is the word a person or an organisation? It is an aside only in a clause with nothing read."""
    return any(token in groups()[topic] for topic in _AGENT_TOPICS)


#: the topics of words said between the words of a request that belong to none of them (laughter,
#: chat fillers, thanks): "a photo of the cold one lol", "cone only needs IR tho"
_INTERJECTION_TOPICS = ("chat", "courtesy")


def is_interjection(token: str) -> bool:
    """Is the word one that never belongs to the words beside it ("lol", "tho", "merci")?"""
    return any(token in groups()[topic] for topic in _INTERJECTION_TOPICS)


def is_slip(token: str) -> bool:
    """Is the word an apology or a hesitation, which can take back what was just said ("POI 1,
    sorry, POI 2")? It is an aside only where nothing read follows it in its sentence."""
    return token in groups()["slips"]


#: the slips that are only a pause for thought, no apology: with nothing read before them in their
#: sentence ("um, both thermal scans"), or before "and" ("oh and one dog per spot"), they take nothing back
_HESITATIONS = frozenset(["um", "umm", "uh", "uhh", "erm", "hmm", "hmmm", "hm", "eh", "ah", "ahh", "oh", "ohh"])


def is_hesitation(token: str) -> bool:
    """Is the word a pause for thought ("um", "uh", "oh"), not an apology ("sorry", "oops")?"""
    return token in _HESITATIONS
