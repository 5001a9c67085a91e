"""Counts of the whole job: "All four inspections (...)", "Two things at each POI:", "(2 POIs x 2
sensors)", "... -- those two only". A count is checked against the work read and refused when it
disagrees; a count said with no work of its own ("All four tasks.", "Do all four checks.") is every
sense of the team at every point of interest, when that is exactly the number said."""

from __future__ import annotations

import re
from dataclasses import dataclass

from fleet.language.offline import places as placefind
from fleet.language.offline.frames.lexicon import ACTION_NOUNS, NOUNS_SENSED
from fleet.language.offline.frames.model import Frame
from fleet.language.offline.senses import Senses
from fleet.language.offline.words import Words
from fleet.model import Mission

_NUMBERS = {"both": 2, "one": 1, "a single": 1, "single": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "twice": 2}
_N = r"(one|two|three|four|five|six|[1-6])"
_WORK = (r"(?:inspections|tasks|jobs|checks|scans|readings|characteri[sz]ations|measurements|captures|observations|"
         r"pieces of work|work items|things|items)")
#: "all four inspections", "the four tasks", "these four checks"
_HEADING = r"(?:all|the|these|those)\s+" + _N + r"\s+" + _WORK
#: "two things at each POI:", "just one thing:", "a single task:" (the number of things then said)
_LABEL = (r"(two|three|four|2|3|4)\s+(?:things|tasks|jobs|items|checks|readings|inspections|scans|measurements|photos|pictures|images|looks)"
          r"(?:\s+(?:in total|total|altogether|overall|in all))?(?=\s+(?:at|for|on|to do|to be done)\b|\s*:)|"
          # ("just the one task, really:": "the one" after "just" is the count)
          r"(?:(?:just|only)\s+the\s+|just\s+|only\s+|exactly\s+)?(one|a single|1)\s+(?:thing|task|job|item|check|reading|inspection|scan|measurement|photo|picture|image|look)"
          r"(?:\s+(?:in total|total|altogether|overall|in all))?(?:\s+only)?(?:\s*,\s*(?:really|then|though|mind you))?(?=\s*:)|"
          # "looked at twice: once thermally and once visually": the number of readings then said
          r"(twice)(?=\s*:)")
_ONE_WORK = r"(?:inspection|task|job|check|scan|reading|characteri[sz]ation|measurement|capture|observation|piece of work|work item|thing|item)"
#: "four readings in total", "4 tasks altogether", "just one reading in total": a count of the whole job said with its word of totality
_TOTAL = (r"(?:(?:all|the|these|those|just|only|exactly)\s+)?(?:" + _N + r"\s+" + _WORK + r"|(one|a single|1)\s+" + _ONE_WORK + r")"
          r"\s+(?:in total|total|altogether|overall|in all)")
#: "2 POIs x 2 sensors", "two points by two modalities": places times senses
_PLACES = r"(?:pois?|points?(?: of interest)?|places|sites|locations|targets)"
_SENSES = r"(?:sensors?|modalities|senses|cameras|cams|modes)"
_PRODUCT = (_N + r"\s*" + _PLACES + r"\s*(?:x|×|\*|times|by)\s*" + _N + r"\s*" + _SENSES
            # "2 POIs x 2 sensors = 4 tasks" (read with "is"): the product said too
            + r"(?:\s*(?:is|are|makes?|gives?|equals?|=)\s*" + _N + r"\s+" + _WORK + r")?")
#: "every POI x every modality": every sense at every point of interest, whatever their number
_EVERY_PRODUCT = (r"(?:every|each|all(?: the)?)\s+" + _PLACES + r"\s*(?:x|×|\*|times|by)\s*(?:every|each|all(?: the)?)\s+"
                  r"(?:modality|modalities|senses?|sensors?|cameras?|modes?)")
#: "those two only", "only these two", "just those two", "these two and nothing else": the work said before, counted
_THOSE = (r"(?:(?:only|just)\s+)?(?:those|these|the)\s+" + _N + r"(?:\s+(?:only|alone)|\s+and nothing (?:else|more))?")

#: "Do all four checks", "we need all four tasks": the job said as a whole
_DO = frozenset(["do", "perform", "run", "complete", "finish", "carry", "out", "get", "we", "need", "i", "want", "please", "so", "then", "just"])


#: "a single point of interest, poi_1, ...", "two POIs (poi_1 and poi_2)": a count of places named beside it
_PLACE_COUNT = (r"(?:(?:just|only|exactly)\s+)?(a single|one|two|both|1|2)\s+(?:points? of interest|pois?|places?|points?|sites?|targets?|locations?)"
                r"(?=\s*[,(:])")


@dataclass
class Count:
    said: str  # the words that count
    n: int
    whole: bool  # "all four ...": the whole job, which may stand for every sense at every place


def _number(word: str) -> int:
    return _NUMBERS.get(word) or int(word)


def read_counts(w: Words, every: int) -> list[Count]:
    """The counts a sentence says, their words marked used (checked later against the work read;
    `every`: the team's senses times its points of interest, what "every POI x every modality" counts)."""
    n = len(w)
    out: list[Count] = []
    for a, b, m in w.find(_HEADING, free=True):
        opens = w.tokens[b:b + 1] in (["("], [":"])
        lead = all(w.used[i] or w.tokens[i] in _DO for i in range(a))
        if not (lead or opens):
            continue  # a heading of the job, not "after the two inspections"
        w.use(0 if lead else a, b)
        if w.tokens[b:b + 1] == ["("]:
            close = next((i for i in range(b + 1, n) if w.tokens[i] == ")"), None)
            if close is not None:
                # "All four inspections (IR and RGB at POI 1 and POI 2)": the parenthesis is its list
                w.use(b, b + 1)
                w.use(close, close + 1)
        out.append(Count(w.source(a, b), _number(m.group(1)), w.tokens[a] == "all"))
    for a, b, m in w.find(_TOTAL, free=True):
        w.use(a, b)
        out.append(Count(w.source(a, b), _number(m.group(1) or m.group(2)), True))
    for a, b, m in w.find(_PRODUCT, free=True):
        lo, hi = a, b
        if a > 0 and w.tokens[a - 1] == "(" and w.tokens[b:b + 1] == [")"]:
            lo, hi = a - 1, b + 1
        w.use(lo, hi)
        out.append(Count(w.source(a, b), _number(m.group(1)) * _number(m.group(2)), True))
        if m.group(3):
            out.append(Count(w.source(a, b), _number(m.group(3)), True))
    for a, b, _m in w.find(_EVERY_PRODUCT, free=True):
        w.use(a, b)
        out.append(Count(w.source(a, b), every, True))
    for a, b, m in w.find(_THOSE, free=True):
        # said after the work, as a clause of its own: "..., those two only"
        # or opening a sentence of its own that closes the list: "Those two only, nothing else."
        closing = bool(re.fullmatch(r"[,;]\s*(?:and\s+)?nothing (?:else|more)", w.joined(b, n)) and re.search(r"\b(?:only|just|alone)\b", m.group(0)))
        if (a > 0 and w.tokens[a - 1] in (",", ";", ":", "-", "–", "—") and (b == n or w.tokens[b] in (",", ";"))) or (a == 0 and (b == n or closing)):
            w.use(a, b)
            out.append(Count(w.source(a, b), _number(m.group(1)), False))
    return out


def read_place_count(w: Words, team: Mission, aliases: dict[str, str]) -> list[tuple[str, str]]:
    """"Inspect a single point of interest, poi_1, with both sensors": a count of places with the
    places named beside it reads as those places, when they are as many as said; when they are not,
    the disagreement is returned to be reported."""
    n = len(w)
    out: list[tuple[str, str]] = []
    for a, b, m in w.find(_PLACE_COUNT, free=True):
        close = {",": ",", "(": ")", ":": ","}[w.tokens[b]]
        end = next((i for i in range(b + 1, n) if w.tokens[i] in (close, ";", ")")), n)
        named = [mn for mn in placefind.find(w, team, b + 1, end, aliases)]
        gaps = set(range(b + 1, end)) - {i for mn in named for i in range(mn.lo, mn.hi)}
        if not named or any(mn.kind != "explicit" for mn in named) or any(w.tokens[i] not in ("and", ",", "&") for i in gaps):
            continue
        said, have = _number(m.group(1)), len({p for mn in named for p in mn.places})
        if have != said:
            out.append((w.source(a, end), f"{said} said, {have} named"))
            continue
        w.use(a, b + 1)  # the count and its bound; the names are read as places
        if end < n and w.tokens[end] in (close, ")"):
            w.use(end, end + 1)
    return out


def read_label(w: Words) -> Count | None:
    """"Two things at each POI: ...", "just one thing: ...": the number of things the sentence then
    says, checked against what it reads."""
    for a, b, m in w.find(_LABEL, free=True):
        if w.tokens[a - 1:a] == ["same"]:
            continue  # "the same two checks for POI 2": the number of the work copied (items._same)
        if ":" not in w.tokens[b:]:
            continue  # "Two photos at both POIs": a number of the work said (`items`), not a label of what follows
        if w.tokens[a - 1:a] in (["all"], ["the"], ["these"], ["those"]) or re.search(r"\b(?:total|altogether|overall|in all)$", w.joined(a, b)):
            continue  # "All four readings: ...", "four readings in total: ...": the whole job (`read_counts`), not a count per place
        w.use(a, b)
        return Count(w.source(a, b), _number(m.group(1) or m.group(2) or m.group(3)), False)
    return None


def every_task(team: Mission, senses: Senses, count: Count, sentence: int, step: int, group: int) -> Frame | None:
    """"All four tasks." with no work in its sentence: every sense at every point of interest, when
    the team's senses times its points of interest are the number said (else nothing: the count is
    checked against the work read and refused)."""
    pois = placefind.pois(team)
    if not count.whole or not pois or count.n != len(senses.all) * len(pois):
        return None
    every = placefind.Mention(0, 0, tuple(pois), "all", distributive=True)
    return Frame(sentence=sentence, lo=0, hi=0, group=group, kind="inspect", all_senses=True, mentions=[every],
                 action=True, step=step, text=count.said)


def check(counts: list[tuple[str, int]], work: int) -> list[tuple[str, str]]:
    """The counts that disagree with the number of tasks read."""
    return [(said, f"{n} were said, {work} read") for said, n in counts if n != work]



#: "two photos (one per POI)", "a couple of heat readings, one at each POI": work said with how it
#: spreads over the places (one at each; never before a rule's "at a time")
_ONE_EACH = re.compile(r"\b(?P<noun>[a-z][\w-]*s)\s*(?:,|\()\s*one\s+(?:per|at each|for each|at every|in each|on each)\s+(?:of\s+the\s+(?:two\s+)?)?"
                       r"(?P<place>pois?|points? of interest|points?|sites?|locations?|places?|spots?|targets?)\s*\)?"
                       r"(?=\s*(?:[,;.]|$|plus\b|and\b|but\b))(?!.{0,12}\b(?:at a time|at once|simultaneously|at any time)\b)", re.I)
_WORK_NOUN = re.compile(r"(?:" + ACTION_NOUNS + "|" + NOUNS_SENSED + r")", re.I)


def _plural(place: str) -> str:
    place = place.lower()
    if place.startswith("point") and "interest" in place:
        return "points of interest"
    return place if place.endswith("s") else place + "s"


def one_each(text: str) -> str:
    """"Two photos (one per POI)" is read as "Two photos at all the POIs": the count is checked
    against the work read at those places, one task at each."""
    def spread(m: re.Match[str]) -> str:
        if not _WORK_NOUN.fullmatch(m.group("noun")):
            return m.group(0)
        return f"{m.group('noun')} at all the {_plural(m.group('place'))}"
    return _ONE_EACH.sub(spread, text)
