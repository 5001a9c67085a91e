"""Places named by what stands at them: the team file's `descriptions` ("poi_1: a heat pad under a
traffic cone") and the names the instruction gives places (`aliases`) make a lexicon of words, and
a noun phrase made of those words names the one place all of them describe: "the cone", "the
traffic cone", "the ice-bucket spot", "the heat-pad/cone spot", "the bucket of ice", "the cone
with the heat pad", "the one with the ice". How warm what stands there is names it too: "the hot
one", "the cold spot" (a small lexicon links temperature adjectives to description words). A
phrase whose words describe no one place ("the ice cone", a word two places share) is refused.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from fleet.language.offline.senses import sense_of_word
from fleet.language.offline.words import CONSTRAINT_WORDS, FUNCTION_WORDS, Words
from fleet.model import Mission


def _split(text: str) -> frozenset[str]:
    return frozenset(text.split())


#: description words of warm and of cold things, and the adjectives that pick a place by them
_WARM_THINGS = _split("heat heated heater heating warm warmer hot radiator stove oven boiler fire flame kettle")
_COLD_THINGS = _split("ice icy iced cold cool cooler freezer frozen fridge refrigerator snow chilled chiller")
WARMTH = {**dict.fromkeys(_split("hot hotter hottest warm warmer warmest heated toasty"), "warm"),
          **dict.fromkeys(_split("cold colder coldest cool cooler coolest icy frozen chilled iced chilly freezing"), "cold")}
#: nouns a phrase of description words may end in ("the cone spot", "the ice-bucket point")
PLACE_NOUNS = _split("spot spots point points location locations place places site sites target targets poi pois area areas "
                     "zone zones station stations position one side corner")
#: what joins the parts of one description ("the bucket of ice", "the cone with the heat pad")
_JOINS = _split("of with under over on beneath below above atop in inside beside containing holding full")
#: what a place noun is said to have ("the one with the ice", "the spot w/ the cone")
_HAVING = _split("with containing holding having")
_DETERMINERS = _split("the a an that this our your")
#: "the hot one", never "a hot spot" (a thermal anomaly to look for)
_DEFINITE = _split("the that this")
_ONE_PLACE = _split("spot point location place site target poi area zone station one side")
#: the nouns a warmth word names a place with when no article is said ("warm point", "cold site")
_BARE_PLACE = _split("point poi location place site station position")
#: words of a description that never name it ("point", "robot")
_GENERIC = PLACE_NOUNS | _split("interest thing things object objects robot robots")


def stem(word: str) -> str:
    """The singular of a plural noun ("cones" -> "cone", "boxes" -> "box"); other words as they are."""
    if len(word) > 4 and word.endswith("ies"):
        return word[:-3] + "y"
    if len(word) > 4 and word.endswith("es") and word[:-2].endswith(("sh", "ch", "x", "ss")):
        return word[:-2]
    if len(word) > 3 and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word


def _content(text: str) -> list[str]:
    """The words of a description that can name it: no article, preposition or generic noun."""
    out = []
    for tok in re.findall(r"[a-z]+", text.lower()):
        if tok in FUNCTION_WORDS or tok in _JOINS or tok in _GENERIC or tok in CONSTRAINT_WORDS or len(tok) < 3:
            continue
        out.append(stem(tok))
    return out


@dataclass
class Lexicon:
    """Description word -> the places it describes; a word that names a sense ("heat") only names
    a place beside another description word ("the heat pad", never "heat" alone)."""

    places: dict[str, set[str]] = field(default_factory=dict)
    warmth: dict[str, set[str]] = field(default_factory=dict)

    @classmethod
    def of(cls, team: Mission, aliases: dict[str, str] | None = None) -> Lexicon:
        lex = cls()
        said = [(loc, text) for loc, text in team.descriptions.items()] + [(loc, name) for name, loc in (aliases or {}).items()]
        for loc, text in said:
            for word in _content(text):
                lex.places.setdefault(word, set()).add(loc)
                if word in _WARM_THINGS or word in _COLD_THINGS:
                    lex.warmth.setdefault("warm" if word in _WARM_THINGS else "cold", set()).add(loc)
        return lex

    def __bool__(self) -> bool:
        return bool(self.places)

    def word(self, token: str) -> set[str] | None:
        """The places a token describes ("ice-bucket": those both its parts describe), or None."""
        parts = token.split("-")
        found = [self.places.get(stem(p)) for p in parts]
        if not all(found):
            return None
        return set.intersection(*(f for f in found if f is not None))

    def strong(self, token: str) -> bool:
        """Can the word name a place on its own (no sense word, "heat")?"""
        return any(sense_of_word(p) is None and p not in WARMTH for p in token.split("-"))


@dataclass
class Phrase:
    lo: int
    hi: int
    places: set[str]
    #: why it names no one place ("" when it does)
    why: str = ""


def _run(words: Words, i: int, hi: int, lex: Lexicon) -> tuple[int, list[set[str]], bool]:
    """Description words from token i on, joined by hyphens, slashes and "of"/"with"/"under" ...:
    (end, the places of each word, any of them strong)."""
    toks = words.tokens
    found: list[set[str]] = []
    strong = False
    j = i
    while j < hi:
        t = toks[j]
        got = lex.word(t)
        if got is None and t in WARMTH and lex.warmth.get(WARMTH[t]) is not None:
            got = set(lex.warmth[WARMTH[t]])
        named = lex.word(t) is not None and lex.strong(t)
        if got is not None and not named and (j + 1 >= hi or lex.word(toks[j + 1]) is None):
            break  # a sense or warmth word only modifies the word after it ("the heat pad", not "the heat of the pad")
        if got is not None:
            found.append(got)
            strong = strong or named
            j += 1
            continue
        # ("the bucket - cone stuff": a dash set apart by spaces ends the description)
        spaced = t == "-" and (words.spans[j][0] > words.spans[j - 1][1] or words.spans[j + 1][0] > words.spans[j][1]) if j + 1 < hi else False
        if found and t in ("/", "-") and j + 1 < hi and lex.word(toks[j + 1]) is not None and not spaced:
            j += 1
            continue
        if found and (t in _JOINS or (t == "w" and toks[j + 1:j + 2] == ["/"])):
            k = j + (2 if t == "w" else 1)
            if k < hi and toks[k] == "of" and t == "full":
                k += 1
            if k < hi and toks[k] in _DETERMINERS:
                k += 1
            if k < hi and lex.word(toks[k]) is not None:
                j = k
                continue
        break
    return j, found, strong


def phrases(words: Words, lo: int, hi: int, lex: Lexicon) -> list[Phrase]:
    """Noun phrases of description words among the unused words lo..hi-1, left to right."""
    out: list[Phrase] = []
    if not lex:
        return out
    toks = words.tokens
    i = lo
    while i < hi:
        if words.used[i]:
            i += 1
            continue
        det = toks[i] in _DETERMINERS
        j = i + 1 if det else i
        if det and j < hi and toks[j] in PLACE_NOUNS and j + 1 < hi and (toks[j + 1] in _HAVING or toks[j + 1:j + 3] == ["w", "/"]):
            # "the one with the ice", "the spot w/ the heat pad under the cone"
            k = j + (3 if toks[j + 1] == "w" else 2)
            k += 1 if k < hi and toks[k] in _DETERMINERS else 0
            end, found, strong = _run(words, k, hi, lex)
            if found and strong and not any(words.used[i:end]):
                out.append(_phrase(words, i, end, found))
                i = end
                continue
        rel = _relative(words, i, hi, lex)
        if rel is not None:
            out.append(rel)
            i = rel.hi
            continue
        two = re.match(r"of (?:the two (?:pois|points|spots|places|sites|targets|ones)|the two|them|both|the pair)(?: of interest)?\b", words.joined(j + 1, hi))
        # ("the warm one's scan": "one's" is one word, the possessive of "the warm one")
        if toks[i] in _DEFINITE and j + 1 < hi and toks[j] in WARMTH and (toks[j + 1] in _ONE_PLACE or toks[j + 1] == "one's" or two) and not any(words.used[i:j + 2]) \
                and (toks[i - 1:i] != ["for"] or toks[i - 2:i - 1] in (["camera"], ["cam"], ["sensor"], ["imager"], ["scanner"])):
            # ("looking for the cold spot" is what to look for; "the IR camera for the cold one" is where)
            # "the hot one", "the cold spot", "the warmer POI", "the colder of the two"
            end = j + 1 + (len(two.group(0).split()) if two and toks[j + 1] not in _ONE_PLACE and toks[j + 1] != "one's" else 1)
            end += 2 if toks[end:end + 2] == ["of", "interest"] and toks[end - 1] == "point" else 0
            out.append(_warmth(words, i, end, toks[j], lex))
            i = end
            continue
        if not det and toks[i] in WARMTH and i + 1 < hi and toks[i + 1] in _BARE_PLACE and not any(words.used[i:i + 2]) \
                and (i == 0 or toks[i - 1] not in _DETERMINERS) and not re.fullmatch(r"\d+|one|two|[a-z]", toks[i + 2] if i + 2 < hi else ""):
            # "thermal of warm point", "cold point: photo only": the article an English of another
            # mother tongue leaves out (never "spot": "look for hot spots" is what to look for; nor
            # before a number: "how hot POI 2 gets")
            end = i + 2 + (2 if toks[i + 1] == "point" and toks[i + 2:i + 4] == ["of", "interest"] else 0)
            out.append(_warmth(words, i, end, toks[i], lex))
            i = end
            continue
        end, found, strong = _run(words, j, hi, lex)
        if found and strong and not any(words.used[i:end]):
            if end < hi and toks[end] in PLACE_NOUNS and not words.used[end]:
                end += 1  # "the cone spot", "the ice-bucket point"
            elif end + 1 < hi and toks[end] in _JOINS and toks[end + 1] in ("it", "them") and not any(words.used[end:end + 2]):
                end += 2  # "the cone with the heat pad under it"
            out.append(_phrase(words, i, end, found))
            i = end
            continue
        i += 1
    return out


#: "the one that's warm", "whichever of them has the ice in it": a place picked by a relative clause
_RELATIVE_HEAD = re.compile(r"(?:the (?:one|spot|point|place|site|poi|location)|whichever(?: one| of them| of the two(?: pois| points| places| sites)?)?) "
                            r"(?:that|which|where)? ?('s|is|has|holds|contains|has got|'s got|got)(?: got)? ")


def _relative(words: Words, i: int, hi: int, lex: Lexicon) -> Phrase | None:
    m = _RELATIVE_HEAD.match(words.joined(i, hi) + " ")
    if m is None:
        return None
    k = i + len(m.group(0).split())
    if k >= hi or any(words.used[i:k]):
        return None
    toks = words.tokens
    being = m.group(1) in ("'s", "is") and not m.group(0).rstrip().endswith("got")
    if being and toks[k] in WARMTH:
        # "the one that's warm": how warm it is
        return _warmth(words, i, k + 1, toks[k], lex)
    if being:
        return None  # "the one that's done": not what stands there
    k += 1 if toks[k] in _DETERMINERS else 0
    end, found, strong = _run(words, k, hi, lex)
    if not (found and strong) or any(words.used[k:end]):
        return None
    if toks[end:end + 2] in (["in", "it"], ["on", "it"], ["under", "it"], ["inside", "it"]) and not any(words.used[end:end + 2]):
        end += 2  # "whichever of them has the ice in it"
    return _phrase(words, i, end, found)


def _phrase(words: Words, lo: int, hi: int, found: list[set[str]]) -> Phrase:
    return _named(words, lo, hi, set.intersection(*found))


def _warmth(words: Words, lo: int, hi: int, word: str, lex: Lexicon) -> Phrase:
    """The phrase lo..hi that picks a place by how warm it is (`word`: "hot", "colder" ...)."""
    return _named(words, lo, hi, set(lex.warmth.get(WARMTH[word], set())))


def _named(words: Words, lo: int, hi: int, places: set[str]) -> Phrase:
    """The phrase lo..hi naming `places`, with why it names no one place when it does not."""
    return Phrase(lo, hi, places, "" if len(places) == 1 else _why(words, lo, hi, len(places) > 1))


def _why(words: Words, lo: int, hi: int, several: bool) -> str:
    if several:
        return "it fits several places the team describes"
    return "it fits no one place the team describes"


def contradiction(team: Mission, name: str, loc: str) -> str | None:
    """Why a name the instruction gives `loc` contradicts what the team file says stands there
    ("poi_1 is the ice bucket" when the bucket of ice is at poi_2), or None."""
    lex = Lexicon.of(team)
    known = [w for w in _content(name) if w in lex.places]
    if not known or loc in set.intersection(*(lex.places[w] for w in known)):
        return None
    said = "; ".join(f"{p}: {t!r}" for p, t in team.descriptions.items())
    return f"the team describes its places otherwise ({said})"
