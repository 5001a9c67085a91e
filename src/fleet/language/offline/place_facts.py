"""What an instruction says stands at a place: "the first spot is by the water heater", "POI 2 is
next to the freezer", "the one by the door, which is POI 1", "the cone at POI 1 is sitting on a heat
pad". A statement with words the team's descriptions do not use names the place by them for the
rest of the instruction (`aliases`: "the water heater", "the heater", and "the warm one" through
`descriptions`); one in the team's own words is checked against them, and a statement that
contradicts them ("POI 2 sits on the heat pad") is refused.
"""

from __future__ import annotations

import itertools
import re

from fleet.language.offline import aliases as names
from fleet.language.offline import descriptions
from fleet.language.offline import places as placefind
from fleet.language.offline.words import Words
from fleet.model import Mission

#: how a thing is said to be at a place ("is by", "sits on", "is right next to")
_BE = r"(?:is|sits|stands|rests|lies|is sitting|is standing|is resting|is lying|is placed|is located|is set up|has been (?:placed|set up))"
_WHERE = (r"(?:(?:right|just|directly)\s+)?(?:by|near|next to|beside|behind|under|underneath|beneath|in front of|on|on top of|over|above|below|"
          r"at|in|inside|close to|round|around|against)")
_DET = r"(?:(?:the|a|an|our|my|that|some)\s+)"
#: the words of what stands there, up to the end of the clause
_THING = r"([a-z][a-z-]*(?:\s+[a-z][a-z-]*){0,3}?)(?=\s*(?:$|[,;:)(]|\s(?:and|but|which|so|while|i\.e)\b))"
_ORDINALS = {"first": 1, "second": 2, "third": 3, "1st": 1, "2nd": 2, "3rd": 3, "last": -1}
#: "the first spot": a place by its rank, with the nouns of talk ("spot", "place") that `places` leaves to robots
_RANKED = r"the\s+(" + "|".join(_ORDINALS) + r")\s+(?:spot|place|location|point|poi|one)"
#: "..., which is POI 1", "... (POI 1)", "..., i.e. POI 1": what a place is, said after it
_WHICH = r"(?:,\s*(?:(?:which|that)\s+(?:is|'s)|i\.e|aka)?|\()\s*$"


def read(words: Words, team: Mission, aliases: dict[str, str]) -> tuple[int, list[tuple[str, str]]]:
    """Read the statements of a sentence, marking their words and binding the names they give
    (`aliases`); returns how many were read and (span, why) of those at odds with the team's
    descriptions. The place a statement is about stays to be read ("POI 2 is by the freezer")."""
    n = len(words)
    ps = placefind.pois(team)
    bad: list[tuple[str, str]] = []
    count = 0
    lex = descriptions.Lexicon.of(team)
    found = placefind.find(words, team, 0, n, aliases)
    subjects = [(m.lo, m.hi, m.places[0]) for m in found if m.kind == "explicit" and len(m.places) == 1]
    for one, other in itertools.pairwise(found):
        # "the cone is at POI 1", "the ice bucket sits in poi_2": a thing the team describes, said to stand at a place
        stands = re.fullmatch(_BE + r"(?:\s+(?:right\s+)?(?:at|in|by|on))?", words.joined(one.hi, other.lo))
        if stands is None or not (one.described or other.described) or one.kind != "explicit" or other.kind != "explicit":
            continue
        if set(one.places) != set(other.places):
            bad.append((words.source(one.lo, other.hi), f"the two names are of different places ({', '.join(one.places)}; {', '.join(other.places)})"))
        words.use(one.hi, other.lo)
        count += 1
    for a, b, m in words.find(_RANKED, free=True):
        k = _ORDINALS[m.group(1)]
        if ps and (k == -1 or k <= len(ps)):
            subjects.append((a, b, ps[k - 1] if k > 0 else ps[-1]))
    for lo, hi, loc in sorted(subjects):
        rest = " " + words.joined(hi, n)
        said = re.match(r"\s+" + _BE + r"\s+" + _WHERE + r"\s+" + _DET + r"?" + _THING, rest)
        before = re.search(r"the\s+(?:one|spot|place|location|point)\s+" + _WHERE + r"\s+" + _DET + r"?([a-z][a-z-]*(?:\s+[a-z][a-z-]*){0,3}?)\s*" + _WHICH,
                           words.joined(max(0, lo - 12), lo))
        if said is not None:
            end = hi + len(said.group(0).split())
            thing = said.group(1).split()
            start = lo if words.joined(lo, hi).startswith("the ") and re.match(_RANKED, words.joined(lo, hi)) else hi
        elif before is not None:
            thing = before.group(1).split()
            start, end = lo - len(before.group(0).split()), lo  # the place named stays to be read
        else:
            continue
        if any(words.used[start:end]) or end <= start:
            continue
        known = [w for w in thing if lex.word(w) is not None]
        if not known and not names._name_words(thing):
            continue  # "POI 2 is at the end": no thing that stands there
        if known:
            # in the team's own words: what the team file says stands there, or a contradiction
            fits = set.intersection(*(lex.word(w) or set() for w in known))
            if fits != {loc}:
                bad.append((words.source(min(lo, start), max(hi, end)), f"the team describes {loc} otherwise ({team.descriptions.get(loc, 'no description')!r})"))
        else:
            for key in names.keys(thing):
                aliases.setdefault(key, loc)
        words.use(start, end)
        count += 1
    return count, bad
