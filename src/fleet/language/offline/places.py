"""Place mentions of a team's own locations: "POI 2", "point of interest 1", "points of interest 1
and 2", "the first POI", "both POIs", "each of the two points", "every point of interest", named
locations ("the kitchen", "a_4"), and references to places said before ("it", "them", "each one",
"there", "a POI").

A mention carries its quantifier: a distributive one ("each", "every", "it" after "each POI")
pairs an ordering place by place, a collective one ("both", "them", "POI 1 and POI 2") orders the
whole set.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from fleet.language.offline import descriptions
from fleet.language.offline.aliases import letters as alias_letters
from fleet.language.offline.aliases import pattern as alias_pattern
from fleet.language.offline.senses import SENSE_VERBS
from fleet.language.offline.vocabulary import inspect_verb_forms
from fleet.language.offline.words import Words
from fleet.model import Mission

#: nouns for the places inspections happen at
# (a film set's "marks", a chessboard's "squares", "the things out there": the places in the talk of a trade)
_NOUN = r"(?:points? of interest|pois?|inspection points?|points?|targets?|sites?|inspection sites?|waypoints?|marks?|stations?)"
_NOUN_PL = (r"(?:points of interest|pois|inspection points|points|targets|sites|inspection sites|locations|places|waypoints|objects(?: on display)?|"
            r"marks|squares|stations|things out there)")
#: words that single places out without naming one ("the two marked points", "both flagged POIs")
_PLACE_ADJ = r"(?:marked|flagged|designated|selected|chosen|tagged|labell?ed|numbered|specified|indicated|assigned|listed|given)"
_NUM_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10}
_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "last": -1, "1st": 1, "2nd": 2, "3rd": 3, "4th": 4,
             "5th": 5}
_NUM = r"(?:\d+|" + "|".join(_NUM_WORDS) + r")"
_NUMS = _NUM + r"(?:\s*(?:,|and|&|or)\s*" + _NUM + r")*"


@dataclass
class Mention:
    lo: int
    hi: int
    places: tuple[str, ...]
    #: explicit (named places), all (every POI of the team), ref (a place said before), other (the
    #: team's POIs not said before), unknown
    kind: str
    distributive: bool = False
    #: "POI 2 only", "just the first point"
    only: bool = False
    #: what an unknown mention named
    said: str = ""
    #: named by what stands there ("the cone", `descriptions`)
    described: bool = False
    #: why an unknown mention names no place, when it is not that the team has no such place
    why: str = ""


def pois(team: Mission) -> list[str]:
    """The team's points of interest, in the order of their numbers."""
    found = [loc for loc in team.location_ids if re.match(r"^(?:poi|point|target|site)", loc)]
    return sorted(found, key=lambda loc: (int(re.sub(r"\D", "", loc) or 0), loc))


def _poi_number(team: Mission, n: int) -> str | None:
    ps = pois(team)
    exact = [p for p in ps if re.sub(r"\D", "", p) == str(n)]
    return exact[0] if exact else None


def _only(said: str) -> bool:
    """"only POI 2", "POI 2 alone", "nothing but POI 2": a mention said as the only one."""
    return bool(re.match(r"(?:only|just|solely|exclusively|nothing|none)\b", said) or re.search(r"\b(?:only|alone|by itself|on its own|nothing else)$", said))


#: "(12, 4)", "(20, -6)": a place by its coordinates
_COORDS = r"\(\s*(-\s*)?(\d+(?:\.\d+)?)\s*,\s*(-\s*)?(\d+(?:\.\d+)?)\s*\)"
_NEAR = {"nearer": 1, "nearest": 1, "closer": 1, "closest": 1, "farther": -1, "farthest": -1, "further": -1, "furthest": -1}
_NEAR_WORD = "|".join(_NEAR)


def _at_coords(team: Mission, m: re.Match[str], g: int) -> str | None:
    """The team's location at the coordinates of groups g..g+3 of a match (None: no place there)."""
    x = float(m.group(g + 1)) * (-1 if m.group(g) else 1)
    y = float(m.group(g + 3)) * (-1 if m.group(g + 2) else 1)
    here = [loc for loc, (lx, ly) in team.locations.items() if abs(lx - x) < 1e-6 and abs(ly - y) < 1e-6]
    return here[0] if len(here) == 1 else None


def _by_distance(team: Mission, rank: int, ref: str | None) -> str | None:
    """The POI nearest (rank 1) or farthest (rank -1) from a location (default: where the robots
    start, when they all start at one place); None when that is not one place."""
    if ref is None:
        starts = {r.start for r in team.robots}
        if len(starts) != 1:
            return None
        ref = next(iter(starts))
    if ref is None or ref not in team.locations:
        return None
    rx, ry = team.locations[ref]
    dist = {p: ((team.locations[p][0] - rx) ** 2 + (team.locations[p][1] - ry) ** 2) ** 0.5
            for p in pois(team) if p != ref and p in team.locations}
    if len(dist) < 2:
        return None
    best = (min if rank == 1 else max)(dist.values())
    found = [p for p, d in dist.items() if d == best]
    return found[0] if len(found) == 1 else None


#: "about 12.6 m", "~21 metres", "the 21-metre": a distance said of a place
_APPROX = r"(?:(?:about|around|roughly|approximately|approx|some|nearly|almost|circa|just over|just under|a little over|a bit over)\s+)?"
_TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50}
_UNITS = {**{k: v for k, v in _NUM_WORDS.items()}, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15,
          "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19}
#: a number of metres in figures or words ("12.6 m", "21-metre", "twenty-one metres")
_AMOUNT = (r"(?:\d+(?:\.\d+)?|(?:" + "|".join(_TENS) + r")(?:[- ](?:" + "|".join(list(_NUM_WORDS)[:9]) + r"))?|"
           + "|".join(sorted(_UNITS, key=len, reverse=True)) + r")")
_METRES = _AMOUNT + r"\s*-?\s*(?:m|metres?|meters?|mtrs?)"
#: how far off a said distance may be from the place's own (a said distance is rounded)
DISTANCE_TOLERANCE = 0.15


def _starts(team: Mission) -> str | None:
    """The one location every robot starts at (None: they start apart, or nowhere said)."""
    starts = {r.start for r in team.robots}
    return next(iter(starts)) if len(starts) == 1 else None


def _at_distance(team: Mission, metres: float, ref: str | None) -> str | None:
    """The POI whose straight-line distance from `ref` (default: where the robots start) is the one
    said, within DISTANCE_TOLERANCE; None when no POI or several are that far."""
    ref = ref or _starts(team)
    if ref is None or ref not in team.locations or metres <= 0:
        return None
    near = [p for p in pois(team) if p != ref and p in team.locations
            and abs(team.distance(ref, p) - metres) <= DISTANCE_TOLERANCE * metres]
    return near[0] if len(near) == 1 else None


#: verbs whose object is what is inspected: "photograph both spots" names places, never the robots
_INSPECTING_VERBS = inspect_verb_forms() | {v for vs in SENSE_VERBS.values() for v in vs}


def spots_are_places(words: Words, a: int) -> bool:
    """Are "both spots" at token a the places (after a preposition of place or an inspection verb),
    not the Spot robots ("both spots should scan POI 1")?"""
    return a > 0 and (words.tokens[a - 1] in ("at", "on", "of", "in", "to") or words.tokens[a - 1] in _INSPECTING_VERBS)


def _metres(said: str) -> float:
    """"12.6" -> 12.6, "twenty-one" -> 21."""
    if said[0].isdigit():
        return float(said)
    parts = re.split(r"[- ]", said)
    return float(sum(_TENS.get(p, _UNITS.get(p, 0)) for p in parts))


def _by_metres(words: Words, team: Mission, lo: int, hi: int, add: Callable[[int, int, Mention], None]) -> None:
    """Places said by how far they are: "the one 12.6 m out", "the ~21 m one", "the POI about 13
    metres away", "the point that's roughly 21 m from home" (from where the robots start unless a
    place is said)."""
    ids = "|".join(re.escape(loc) for loc in sorted(team.location_ids, key=len, reverse=True)) or "(?!)"
    noun = r"(?:" + _NOUN + r"|one|location|place|spot)"
    away = (r"(?:\s+(?:out|away|off|from\s+(?:the\s+)?(" + ids + r"|(?:poi|point of interest)\s*#?\s*\d+|start|starting point|base|"
            r"where (?:the robots|they) start)))?")
    pattern = (r"(?:the|a)\s+" + noun + r"\s+(?:(?:that's|that is|which is|that lies|that sits|lying|sitting|located|situated)\s+)?(?:at\s+)?" + _APPROX + _METRES + away
               + r"|(?:the|a)\s+" + _APPROX + _METRES + r"(?:\s+(?:out|away))?\s+" + noun + r"(?!\s*(?:\d|#))"
               # "poi_1 (12.6 m away)": the distance said beside a place (`_appositives` checks they agree)
               + r"|(?<=\(\s)" + _APPROX + _METRES + away + r"(?=\s*\))")
    for a, b, m in words.find(pattern, lo, hi, free=True):
        # (the number is read from the text: "12.6m" and "21-metre" are one word each)
        metres = _metres(re.findall(r"(" + _AMOUNT + r")\s*-?\s*(?:m|metres?|meters?|mtrs?)\b", m.group(0))[-1])
        said = m.group(1)
        if said and said not in team.location_ids and re.match(r"(?:poi|point of interest)\s*#?\s*\d", said):
            said = _poi_number(team, int(re.sub(r"\D", "", said)))  # "from POI 1"
            if said is None:
                add(a, b, Mention(a, b, (), "unknown", said=words.source(a, b)))
                continue
        loc = _at_distance(team, metres, said if said in team.location_ids else None)
        if loc is None:
            where = said if said in team.location_ids else "where the robots start"
            add(a, b, Mention(a, b, (), "unknown", said=words.source(a, b), described=True,
                              why=f"no one point of interest is about {metres:g} m from {where}"))
        else:
            add(a, b, Mention(a, b, (loc,), "explicit", said=words.source(a, b), described=True))


def _described(words: Words, team: Mission, lo: int, hi: int, add: Callable[[int, int, Mention], None]) -> None:
    """Places said by where they are: "the point at (12, 4)", "poi_1 at (12, 4)" (checked), "the
    POI closest to home", "the nearer POI", "the farther one", "whichever of the two is farther
    from home" (from where the robots start when no place is said)."""
    noun = r"(?:the\s+)?(?:" + _NOUN + r"|one|location|place)"
    ids = "|".join(re.escape(loc) for loc in sorted(team.location_ids, key=len, reverse=True)) or "(?!)"
    for a, b, m in words.find(r"(?:(" + ids + r")|" + noun + r")?\s*(?:(?:located|positioned|situated)\s+)?(?:at|@)?\s*" + _COORDS, lo, hi, free=True):
        loc = _at_coords(team, m, 2)
        named = m.group(1)
        if loc is None or (named and named != loc):
            add(a, b, Mention(a, b, (), "unknown", said=words.source(a, b)))
        else:
            add(a, b, Mention(a, b, (loc,), "explicit"))
    ref = (r"(?:\s+(?:away\s+)?(?:(?:to|from)\s+)?(?:the\s+)?(" + ids + r"|start|starting point|start point|robots|base|"
           r"where (?:the robots|they|both robots|the team) (?:start|begin|are)|their start(?:ing point)?))?")
    # "the far POI", "the near one", "the close one", a heading's "near POI" (never the preposition
    # "near POI 1"); "Thermal Spot to near POI": after "to" it is no preposition either
    for a, b, m in words.find(r"(?:the\s+)?(far|near|close|distant|faraway|far-away)\s+(?:" + _NOUN + r"|one)(?!\s*(?:\d|#|no\b|number))", lo, hi, free=True):
        if words.tokens[a] != "the" and words.tokens[a - 1:a] not in ([], [","], [":"], [";"], ["("], ["then"], ["and"], ["-"], ["to"],
                                                                   ["before"], ["after"], ["until"], ["till"]):
            continue  # "near POIs" after a verb is the preposition; "Scope: near POI, then far POI" names one
        if words.tokens[a] != "the" and m.group(1) == "close":
            continue  # "close POIs": only "the close one" names a place
        loc = _by_distance(team, 1 if m.group(1) in ("near", "close") else -1, None)
        add(a, b, Mention(a, b, (loc,), "explicit") if loc is not None else Mention(a, b, (), "unknown", said=words.source(a, b)))
    for a, b, m in words.find(r"(?:the|whichever)\s+(?:" + _NOUN + r"|one)\s+(?:that\s+is\s+|that's\s+|which\s+is\s+|is\s+)?(?:the\s+)?(" + _NEAR_WORD + r")" + ref
                              + r"|(?:the\s+)?(" + _NEAR_WORD + r")\s+(?:" + _NOUN + r"|one)" + ref
                              + r"|whichever(?:\s+of\s+(?:the\s+two|them|the\s+" + _NOUN_PL + r"|these|those))?\s+(?:is|lies|sits)\s+(" + _NEAR_WORD + r")" + ref
                              # "the nearer of the two", "the farthest of our points"
                              + r"|the\s+(" + _NEAR_WORD + r")\s+of\s+(?:the\s+two|them|them both|these|those|(?:the|our|your)\s+(?:two\s+)?" + _NOUN_PL + r")" + ref,
                              lo, hi, free=True):
        word = m.group(1) or m.group(3) or m.group(5) or m.group(7)
        place = m.group(2) or m.group(4) or m.group(6) or m.group(8)
        place = place if place in team.location_ids else None
        loc = _by_distance(team, _NEAR[word], place)
        if loc is None:
            add(a, b, Mention(a, b, (), "unknown", said=words.source(a, b)))
        else:
            add(a, b, Mention(a, b, (loc,), "explicit"))


def rank_of(said: str) -> int | None:
    """The rank a reference picks among the places said last ("the latter" -1, "the first" 1), or None."""
    if said in ("the latter", "the former"):
        return -1 if said == "the latter" else 1
    m = re.fullmatch(r"the (\w+)", said)
    return _ORDINALS.get(m.group(1)) if m else None


def _num(tok: str) -> int:
    return int(tok) if tok.isdigit() else _NUM_WORDS[tok]


#: words before which "anywhere" and "either" are every place: a negation, or the earlier side of an
#: order ("before the thermal work anywhere": before all of it)
_UNIVERSAL = frozenset({"no", "not", "never", "nothing", "none", "don't", "dont", "doesn't", "isn't", "aren't", "without",
                        "neither", "nor", "before", "until", "till", "prior"})


def find(words: Words, team: Mission, lo: int = 0, hi: int | None = None, aliases: dict[str, str] | None = None) -> list[Mention]:
    """Place mentions among the unused words lo..hi-1, left to right (`aliases`: names the
    instruction gave places, `aliases.define`)."""
    hi = len(words) if hi is None else hi
    ps = pois(team)
    out: list[Mention] = []
    taken = [False] * len(words)

    def add(a: int, b: int, m: Mention) -> None:
        if any(taken[a:b]):
            return
        for k in range(a, b):
            taken[k] = True
        out.append(m)

    _described(words, team, lo, hi, add)
    # "at both spots", "on both marks", "to the two spots": after a preposition of place "spots" (and
    # the marks of a stage, the squares of a board) are the places, not the Spot robots (read with the described places, before the robots' readers take "both spots")
    for a, b, m in words.find(r"(?:at|on|to|of|across|around|between)\s+((?:both|all)(?:\s+(?:of\s+)?(?:the|these|those))?|the two|each of the two|"
                              r"(?:them|these|those) two|every one of the)\s+(?:spots|marks|squares)\b", lo, hi, free=True):
        quant = m.group(1)
        if ps and (len(ps) == 2 or quant.startswith(("all", "each", "every"))):
            add(a + 1, b, Mention(a + 1, b, tuple(ps), "all", distributive=quant.startswith(("each", "every")), described=True))
    _by_metres(words, team, lo, hi, add)
    named = alias_pattern(aliases or {})
    if named is not None:
        for a, b, m in words.find(named, lo, hi, free=True):
            name = re.sub(r"\s+", " ", m.group(1))
            add(a, b, Mention(a, b, ((aliases or {})[name],), "explicit", said=name))
    for a, b, name in alias_letters(words, aliases or {}, lo, hi):
        add(a, b, Mention(a, b, ((aliases or {})[name],), "explicit", said=name))
    lex = descriptions.Lexicon.of(team, aliases)
    for ph in descriptions.phrases(words, lo, hi, lex):
        if ph.why:
            add(ph.lo, ph.hi, Mention(ph.lo, ph.hi, (), "unknown", said=words.source(ph.lo, ph.hi), described=True, why=ph.why))
            continue
        place = next(iter(ph.places))
        # a name the instruction gave the place is used when its words name it
        name = next((k for k, v in (aliases or {}).items() if v == place and set(k.split()) & set(words.tokens[ph.lo:ph.hi])), "")
        add(ph.lo, ph.hi, Mention(ph.lo, ph.hi, (place,), "explicit", said=name or words.source(ph.lo, ph.hi), described=True))
    pre = r"(?:(?:only|just|solely|exclusively|nothing but|nothing except|none but)\s+)?"
    ords = "|".join(_ORDINALS)
    post = r"(?:\s+(?:only(?!\s+(?:after|before|when|once|if|until|till|then|as soon|following|prior))|alone|by itself|on its own|and nothing else))?"
    # "POI 1", "points of interest 1 and 2", "POIs 1, 2", "poi_2", "point of interest two"
    for a, b, m in words.find(pre + r"(?:the\s+)?" + _NOUN + r"\s*(?:#\s*|(?:number|no|nr|num)\s+)?(" + _NUMS + r")" + post, lo, hi, free=True):
        said = re.findall(_NUM, m.group(1))
        if said[0].isdigit() and any(not t.isdigit() for t in said[1:]):
            # "Thermal at POI 1, one photo at POI 2": a number word after a figure counts what follows
            b = next(i for i in range(a, b) if words.tokens[i] == said[0]) + 1
            said = said[:1]
        nums = [_num(t) for t in said]
        locs = [_poi_number(team, n) for n in nums]
        only = _only(words.joined(a, b))
        if all(locs):
            add(a, b, Mention(a, b, tuple(loc for loc in locs if loc), "explicit", only=only))
        else:
            add(a, b, Mention(a, b, (), "unknown", said=words.source(a, b)))
    for a, b, m in words.find(pre + r"([a-z][a-z0-9]*_\d+|(?:poi|point|site|target)-?\d+)" + post, lo, hi, free=True):
        tok = m.group(1)
        loc = tok if tok in team.location_ids else (_poi_number(team, int(re.sub(r"\D", "", tok))) if re.match(r"(?:poi|point|site|target)-?\d+$", tok) else None)
        if loc is not None:
            add(a, b, Mention(a, b, (loc,), "explicit", only=_only(m.group(0))))
        elif re.match(r"^(?:poi|point|target|site)", tok):
            add(a, b, Mention(a, b, (), "unknown", said=words.source(a, b)))
    # "nothing at 2", "no work on 1": a bare figure after a negation of work is the point of interest
    # of that number (a figure elsewhere may be a time or a count)
    for _a, b, m in words.find(r"(?:nothing|none|no work|no inspections?)\s+(?:at|on|for)\s+(\d)(?=\s*(?:[,;.:)!]|$))", lo, hi, free=True):
        loc = _poi_number(team, int(m.group(1)))
        if loc is not None:
            add(b - 1, b, Mention(b - 1, b, (loc,), "explicit"))
    # "a single POI, poi_1", "one point of interest (POI 2)": a count of one said beside the one
    # place it names; beside several ("one POI, poi_1 and poi_2") it is left unread
    sing = r"(?:points? of interest|poi|inspection point|point|target|site|inspection site|waypoint|location|place)"
    for a, b, _m in words.find(r"(?:(?:only|just|exactly)\s+)?(?:one|a single|a lone|1)\s+" + sing + r"(?=\s*[,:(])", lo, hi, free=True):
        single = next((m for m in out if m.lo == b + 1 and m.kind == "explicit" and len(m.places) == 1), None)
        after = words.tokens[single.hi:single.hi + 2] if single is not None else []
        if single is not None and not (after[:1] in (["and"], ["or"], ["&"]) or (after[:1] == [","] and any(
                m.lo == single.hi + 1 for m in out))):
            add(a, b, Mention(a, b, single.places, "explicit", only=_only(words.joined(a, b))))
    # "only one of the POIs (POI 2)", "one of the two points, poi_1,": the one place named beside it;
    # with none named (or several) it is no place, reported ("one of the two points checked" is not both)
    for a, b, _m in words.find(r"(?:(?:only|just)\s+)?one\s+of\s+(?:the|our|these|those|your)\s+(?:two\s+|2\s+)?(?:pois|points(?: of interest)?|places|sites|targets|locations)",
                               lo, hi, free=True):
        if words.tokens[a - 1:a] in (["any"], ["each"], ["every"], ["no"], ["at"]) and words.tokens[a] == "one":
            continue  # "at any one of the POIs": each of them, left to the readers of the rule
        # the place may follow what is said of it: "only one of the two sites needs work: the bucket"
        gap = next((k for k in range(b, min(b + 6, hi)) if words.tokens[k] in ("(", ",", ":", "-", "–", "—")), b)
        if any(t in ("and", "or", "but", ";", ".", "!", "?") for t in words.tokens[b:gap]) or any(b <= m.lo < gap for m in out):
            gap = b
        single = next((m for m in out if m.lo == gap + 1 and words.tokens[gap] in ("(", ",", ":", "-", "–", "—") and m.kind == "explicit"
                       and len(m.places) == 1), None)
        rank = re.match(r"[(,:–—-]\s*the\s+(" + ords + r")(?:\s+one)?(?=\s*(?:[,;:)]|$))", words.joined(gap, hi))
        if single is None and rank is not None and ps and _ORDINALS[rank.group(1)] <= len(ps):
            # "one of the two points checked, the first one, ...": the one picked by its rank
            k = _ORDINALS[rank.group(1)]
            size = len(rank.group(0).split()) - (1 if rank.group(0).split()[0] in "(,:–—-" else 0)
            single = Mention(gap + 1, gap + 1 + size, (ps[k - 1] if k > 0 else ps[-1],), "explicit")
            add(single.lo, single.hi, single)
        after = words.tokens[single.hi:single.hi + 2] if single is not None else []
        if single is not None and not (after[:1] in (["and"], ["or"], ["&"]) or any(m.lo == single.hi + 1 for m in out)):
            # "only one of the POIs matters": what is said of it is only that it is the one
            end = b + 1 if words.tokens[b:b + 1] in (["matters"], ["counts"]) else b
            add(a, end, Mention(a, end, single.places, "explicit", only=_only(words.joined(a, b)), described=single.described))
        else:
            add(a, b, Mention(a, b, (), "unknown", said=words.source(a, b), why="which one? name the point of interest"))
    # "neither POI needs a visual check", "no point gets a thermal scan": every POI, under the
    # negation said before it (the negation word is left to the work's reader)
    for a, b, _m in words.find(r"(?:neither|no)\s+(?:single\s+)?" + sing + r"(?!\s*(?:\d|_|one\b|two\b))", lo, hi, free=True):
        if ps and words.tokens[a + 1] != "single":
            add(a + 1, b, Mention(a + 1, b, tuple(ps), "all", distributive=True))
    # "Of our two points of interest, only the first ...": the team's places said ahead, one picked by rank
    for a, b, m in words.find(r"of\s+(?:the|our|your)\s+(?:(" + _NUM + r")\s+)?" + _NOUN_PL + r"\s*,\s*(?:(?:only|just)\s+)?the\s+(" + ords + r")(?:\s+one)?\b",
                              lo, hi, free=True):
        k = _ORDINALS[m.group(2)]
        total = _num(m.group(1)) if m.group(1) else len(ps)
        if a == lo and ps and total == len(ps) and (k == -1 or k <= len(ps)):
            add(a, b, Mention(a, b, (ps[k - 1] if k > 0 else ps[-1],), "explicit", only=bool(re.search(r",\s*(?:only|just)\b", m.group(0)))))
    # "the second of the two points", "the first of our two POIs": the team's points of interest, by rank
    for a, b, m in words.find(r"(?:the\s+)?(" + ords + r")\s+(?:one\s+)?of\s+(?:the|our|your)\s+(?:(" + _NUM + r")\s+)?" + _NOUN_PL, lo, hi, free=True):
        k = _ORDINALS[m.group(1)]
        total = _num(m.group(2)) if m.group(2) else len(ps)
        if ps and total == len(ps) and (k == -1 or k <= len(ps)):
            add(a, b, Mention(a, b, (ps[k - 1] if k > 0 else ps[-1],), "explicit"))
        else:
            add(a, b, Mention(a, b, (), "unknown", said=words.source(a, b)))
    # "the first of those", "the second of them": one of the places said last, by its rank
    for a, b, m in words.find(r"(?:the\s+)?(" + ords + r")\s+(?:one\s+)?of\s+(?:those|these|them|the two|the pair|the " + _NOUN_PL + r")", lo, hi, free=True):
        add(a, b, Mention(a, b, (), "ref", said="the " + m.group(1)))
    # "the first and the second point of interest", "the first and second POIs"
    for a, b, m in words.find(r"(?:the\s+)?((?:" + ords + r")(?:\s*(?:,|and|or|&)\s*(?:the\s+)?(?:" + ords + r"))+)\s+" + _NOUN + post, lo, hi, free=True):
        if a > lo and taken[a - 1] and not m.group(0).startswith("the"):
            continue  # "POI 1 first and the second point second": the first ordinal orders the place before it
        ks = [_ORDINALS[t] for t in re.findall(ords, m.group(1))]
        if ps and all(k == -1 or k <= len(ps) for k in ks):
            add(a, b, Mention(a, b, tuple(dict.fromkeys(ps[k - 1] if k > 0 else ps[-1] for k in ks)), "explicit", only=_only(m.group(0))))
        else:
            add(a, b, Mention(a, b, (), "unknown", said=words.source(a, b)))
    # "the first point of interest", "the second POI", "only the second point of interest"
    for a, b, m in words.find(pre + r"(?:the\s+)?(" + "|".join(_ORDINALS) + r")\s+(?:one\b|" + _NOUN + r")" + post, lo, hi, free=True):
        k = _ORDINALS[m.group(1)]
        if ps and (k == -1 or k <= len(ps)):
            add(a, b, Mention(a, b, (ps[k - 1] if k > 0 else ps[-1],), "explicit", only=_only(m.group(0))))
        else:
            add(a, b, Mention(a, b, (), "unknown", said=words.source(a, b)))
    # "at just the second spot", "photograph the first spot": a spot by rank is a place where it is
    # the object of a place preposition or of an inspection (elsewhere "the second Spot" is a robot)
    for a, b, m in words.find(pre + r"the\s+(" + ords + r")\s+spot(?![\w'])" + post, lo, hi, free=True):
        k = _ORDINALS[m.group(1)]
        if spots_are_places(words, a) and ps and (k == -1 or k <= len(ps)):
            add(a, b, Mention(a, b, (ps[k - 1] if k > 0 else ps[-1],), "explicit", only=_only(m.group(0))))
    # "the second point of interest but not the first": the noun said once for both
    # ("the second needs a heat scan": the place that gets the work, not the second step)
    tail = (r"(?=$|\s+(?:[,;:)]|(?:and|but|only|too|also|alone|either|then|as well|visually|thermally)(?![\w'])|"
            r"(?:needs|requires|gets|deserves|wants|should get|must get|will get|only needs|just needs)\s+(?:an?|one|only|just|some|both|its)\b))")
    for a, b, m in words.find(pre + r"the\s+(" + "|".join(_ORDINALS) + r")" + post + tail, lo, hi, free=True):
        k = _ORDINALS[m.group(1)]
        if ps and (k == -1 or k <= len(ps)):
            add(a, b, Mention(a, b, (ps[k - 1] if k > 0 else ps[-1],), "explicit", only=_only(m.group(0))))
    # "one report per point", "per POI": every one of them, one by one
    for a, b, _m in words.find(r"per\s+" + _NOUN, lo, hi, free=True):
        if ps:
            add(a, b, Mention(a, b, tuple(ps), "all", distributive=True))
    # "the other POI", "the remaining point of interest": the ones not said before
    for a, b, _m in words.find(r"(?:the\s+)?(?:other|remaining|rest of the)\s+(?:" + _NOUN + r"|one)", lo, hi, free=True):
        add(a, b, Mention(a, b, (), "other"))
    # "..., visual characterization of the other": the noun said before is left out
    for a, b, _m in words.find(r"(?:of|at|on|for|to)\s+the other(?=$|\s*[,;:)]|\s+(?:and|too|as well|visually|thermally|then)(?![\w']))", lo, hi, free=True):
        add(a + 1, b, Mention(a + 1, b, (), "other"))
    # "these POIs", "those points": places said before
    for a, b, _m in words.find(r"(?:these|those|the same)\s+" + _NOUN_PL, lo, hi, free=True):
        add(a, b, Mention(a, b, (), "ref"))
    # "each of the two POIs", "both points of interest", "all (of the) POIs", "every point", "the two points"
    count = r"(?:" + "|".join(_NUM_WORDS) + r"|\d+)"
    adj = r"(?:" + _PLACE_ADJ + r"\s+)?"
    coll = (r"(?:the\s+)?pair of\s+" + _NOUN_PL + r"|(?:the\s+)?(?:whole|entire|full|complete)\s+(?:set|list|lot)\s+of\s+(?:the\s+)?" + _NOUN_PL + r"|(?:each and every|every single|each single|each|every|any|all|both|either)(?:\s+of)?(?:\s+(?:the|our|these|those))?(?:\s+" + count + r")?\s+" + adj + _NOUN
            # "each of the two locations", "all the places": the team's points of interest (a number said is checked)
            + r"|(?:each|every|any|all|both|either)\s+(?:of\s+)?(?:the|our|these|those)\s+(?:" + count + r"\s+)?" + adj + r"(?:locations|places)"
            + r"|(?:the|our|these|those|all)\s+(?:" + count + r"\s+)?" + adj + _NOUN_PL
            + r"|" + count + r"\s+" + adj + _NOUN_PL)
    # "to both spots", "at both the spots": after a preposition of place, a Spot robot's name is the places
    coll += r"|(?:both|all the|the two|both the|both of the)\s+spots"
    for a, b, m in words.find(r"(?:at|for|on|of|in|to)?\s*(?:" + coll + r")", lo, hi, free=True):
        text = m.group(0)
        text_q = re.sub(r"^(?:at|for|on|of|in|to)\s+", "", text)
        aa = a + (1 if text_q != text else 0)
        if text_q.endswith("spots") and not spots_are_places(words, aa):
            continue  # "both spots should scan POI 1": the Spot robots; "photograph both spots": the places
        n_said = next((_num(t) for t in text_q.split() if t in _NUM_WORDS or t.isdigit()), None)
        if not ps:
            if re.search(r"locations|places", text_q) and team.location_ids:
                add(aa, b, Mention(aa, b, tuple(team.location_ids), "all", distributive=bool(re.match(r"(?:each|every|any)\b", text_q))))
            continue
        if n_said is not None and n_said != len(ps) and (not text_q.startswith(("each", "every", "all")) or re.search(r"(?:locations|places)$", text_q)):
            add(aa, b, Mention(aa, b, (), "unknown", said=words.source(aa, b)))
            continue
        if re.match(r"(?:the\s+)?(?:both|pair)", text_q) and len(ps) != 2:
            add(aa, b, Mention(aa, b, (), "unknown", said=words.source(aa, b)))
            continue
        distributive = bool(re.match(r"(?:each|every|any|either)\b", text_q))
        # "the whole set of POIs (there are two)": a count said aside, kept with the places when the
        # team has that many (else it is left unread)
        aside = re.match(r"\(\s*there\s+(?:are|'re)\s+(" + _NUM + r")(?:\s+of\s+them)?\s*\)", words.joined(b, min(hi, b + 7)))
        if aside and _num(aside.group(1)) == len(ps):
            b += len(aside.group(0).split())
        add(aa, b, Mention(aa, b, tuple(ps), "all", distributive=distributive))
    # "everywhere", "at every location": every POI (not "everything at the bucket", whose place was read
    # first, nor "everything there")
    for a, b, _m in words.find(r"everywhere|everything(?!(?:\s+(?:done|finished|completed?|needed|required|asked for))?\s+(?:at|for|on|in|there|here)(?:\s|$))|all over|at (?:every|each) (?:place|location|spot|stop)|at all (?:places|locations|of them)", lo, hi, free=True):
        if ps:
            # "first at every location", "at each location": each place in turn, as "at each POI"
            add(a, b, Mention(a, b, tuple(ps), "all", distributive=re.match(r"at (?:every|each) ", words.joined(a, b)) is not None))
    # "no thermal work is needed anywhere", "before the thermal work anywhere": under a negation or
    # on the later side of "before"/"until", "anywhere" and "either" are every POI (said positively
    # they may be any one of them, which is left unread)
    for a, b, m in words.find(r"anywhere|at any (?:of the )?(?:pois|points(?: of interest)?|places|locations|sites)|at any (?:poi|place|location|site)|"
                              r"(?:(?:of|at|on|for) )?either(?=$|\s*[,;:.)]|\s+(?:begins?|starts?|is|are|has|have|gets?|can|may|must|comes?)\b)",
                              lo, hi, free=True):
        a += 1 if m.group(0).endswith(" either") else 0  # the preposition is the frame's
        if ps and any(t in _UNIVERSAL for t in words.tokens[lo:a]):
            add(a, b, Mention(a, b, tuple(ps), "all"))
    # "Neither POI needs a photo", "no point of interest gets a thermal pass": a negated singular
    # is every POI (the negation word is left to the reader of negation)
    for a, b, _m in words.find(r"(?:neither|no)\s+(?:single\s+)?(?:poi|point of interest|point|place|site|target|location)(?!\s*(?:\d|[a-z]\b))", lo, hi, free=True):
        if ps:
            add(a + 1, b, Mention(a + 1, b, tuple(ps), "all"))
    # named locations of the team ("the kitchen", "home", "a_4", "living room")
    for loc in sorted(team.location_ids, key=len, reverse=True):
        phrase = re.escape(loc.replace("_", " "))
        for a, b, _m in words.find(r"(?:the\s+)?(?:" + phrase + r"|" + re.escape(loc) + r")", lo, hi, free=True):
            add(a, b, Mention(a, b, (loc,), "explicit"))
    # "A photo of POI 1, and after it a heat scan": "after it" is "after that", the work just said, no place
    for k in range(max(lo + 1, 1), hi - 1):
        if words.tokens[k] == "it" and words.tokens[k - 1] == "after" and words.tokens[k - 2:k - 1] in ([","], ["and"]) \
                and words.tokens[k + 1] in ("the", "a", "an", "its"):
            taken[k] = True
    # references: "it", "them", "each one", "each of them", "both of them", "both", "each", "there", "its", "a POI"
    # ("it" and "they" before a verb are the robots: "after it inspects POI 1")
    # ... unless the verb is passive: "after it has been thermally characterized", "once they have been"
    passive = r"\s+(?:(?:has|have|had)\s+been|(?:is|are|was|were|gets?|got)\s+(?:\w+ly\s+)?(?:\w+ed|done|taken|seen|shot|finished|complete))\b"
    subject = r"(?:(?=" + passive + r")|(?!\s+(?:is|are|was|were|has|have|had|will|would|can|could|should|must|may|does|did|\w+s)\b))"
    for a, b, m in words.find(r"the latter|the former|(?:each|every) (?:single )?one(?:\s+of\s+(?:them|these|those)(?!\s+(?:" + _NOUN_PL + r"))\b)?|(?:each|both|all|the two|the pair|either)\s+of\s+(?:them|these|those|the two)"
                              # ("each of the two sensors" counts instruments, not places)
                              r"(?!\s+(?:sensors?|cameras?|robots?|modalities|senses|instruments|dogs|bots|units|machines|spots|platforms|payloads)\b)|them all|them both|"
                              r"them|they" + subject + r"|it" + subject
                              + r"|its|their|each(?!\s+of\s+(?:the|our|your)\s+(?:two\s+)?(?:sensors?|cameras?|robots?|modalities|senses|instruments|dogs|bots|units|machines|spots|platforms)\b)(?!\s+(?:other|(?:single\s+)?(?:tasks?|jobs?|inspections?|checks?|measurements?|pieces? of work|bits? of work|work)\s+(?:at|for|on|in)\b))|both|there|which|"
                              r"(?:(?:that|this|the)\s+)?(?:very\s+)?same\s+(?:" + _NOUN + r"|one|spot|place|location)|"
                              r"(?:a|any|that|this|the same)\s+" + _NOUN + r"|(?:that|this)\s+one\s+(?:place|location)\b|(?:that|this)\s+one(?!\s+(?:robot|spot|unit|drone)\b)", lo, hi, free=True):
        t = m.group(0)
        # a singular reference to places said together is bound place by place ("the visual
        # inspection waits until the thermal inspection of that POI is done")
        singular = t in ("it", "its", "each", "which", "that one", "this one", "that one place", "this one place") or t.startswith(("each of", "either of", "each one", "every one", "each single", "every single")) \
            or re.match(r"(?:a|any|that|this|the same)\s", t) is not None \
            or "same" in t
        add(a, b, Mention(a, b, (), "ref", distributive=singular, said=t))
    # a plural noun alone ("the POIs", "points of interest") is every POI
    for a, b, _m in words.find(_NOUN_PL, lo, hi, free=True):
        if ps:
            add(a, b, Mention(a, b, tuple(ps), "all"))
    return _appositives(words, sorted(out, key=lambda x: x.lo))


#: where a thing is from another ("the cone next to the bucket")
_BESIDE = frozenset({"next to", "beside", "near", "behind", "in front of", "opposite", "close to", "right next to", "nearby"})
#: what joins a place to another name of it after a comma ("the cone, i.e. POI 1")
_WHICH = frozenset({"i.e", "ie", "which is", "that is", "which 's", "that 's", "aka", "namely", "a.k.a"})


def _appositives(words: Words, found: list[Mention]) -> list[Mention]:
    """A place named by what stands there and by its id, side by side: "the bucket of ice (POI 2)",
    "POI 1 (the cone)", "the warm one (heat pad under the cone)", "the cone at POI 1" are one
    mention when they agree and refused when they do not ("the bucket (POI 1)")."""
    out: list[Mention] = []
    k = 0
    toks = words.tokens
    while k < len(found):
        m = found[k]
        nxt = found[k + 1] if k + 1 < len(found) else None
        skip = 0
        if nxt is not None and nxt.kind == "ref" and nxt.said == "which" and k + 2 < len(found) and toks[m.hi:m.hi + 1] == [","] \
                and nxt.lo == m.hi + 1 and toks[nxt.hi:nxt.hi + 1] in (["is"], ["'s"]) and found[k + 2].lo == nxt.hi + 1:
            nxt, skip = found[k + 2], 1  # "the cone, which is POI 1": "which" is the cone itself
        paren = nxt is not None and toks[m.hi:m.hi + 1] == ["("] and nxt.lo == m.hi + 1 and toks[nxt.hi:nxt.hi + 1] == [")"]
        at = nxt is not None and m.described and toks[m.hi:m.hi + 1] == ["at"] and nxt.lo == m.hi + 1 and not nxt.described
        # "the one with the ice, i.e. POI 2", "the cone, which is POI 1"
        which = nxt is not None and toks[m.hi:m.hi + 1] == [","] and " ".join(toks[m.hi + 1:nxt.lo]) in _WHICH
        # "the cone next to the heat pad": one place; "POI 1 next to POI 2", "the cone beside the bucket" is
        # where one place is from another, which no task says
        beside = nxt is not None and " ".join(toks[m.hi:nxt.lo]) in _BESIDE and m.kind == nxt.kind == "explicit"
        if nxt is not None and beside and set(m.places) != set(nxt.places):
            out.append(Mention(m.lo, nxt.hi, (), "unknown", said=words.source(m.lo, nxt.hi), described=True,
                               why="a place said by where it is from another place is not understood"))
            k += 2 + skip
            continue
        if nxt is None or not (m.described or nxt.described) or not (paren or at or which or beside) or m.kind not in ("explicit", "unknown") \
                or nxt.kind not in ("explicit", "unknown"):
            out.append(m)
            k += 1
            continue
        hi = nxt.hi + (1 if paren else 0)
        said = words.source(m.lo, hi)
        if m.kind == "unknown" or nxt.kind == "unknown":
            why = m.why or nxt.why
            out.append(Mention(m.lo, hi, (), "unknown", said=said, described=True, why=why))
        elif set(m.places) != set(nxt.places):
            out.append(Mention(m.lo, hi, (), "unknown", said=said, described=True,
                               why=f"the two names are of different places ({', '.join(m.places)}; {', '.join(nxt.places)})"))
        else:
            named = m if not m.described else nxt
            out.append(Mention(m.lo, hi, m.places, "explicit", distributive=named.distributive, only=m.only or nxt.only,
                               said=m.said if m.described else nxt.said, described=True))
        k += 2 + skip
    return out
