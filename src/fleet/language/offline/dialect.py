"""Words of a regional or spoken register that stand for one plain word the parser reads: Scots
("gie the cauld bucket a scan", "baith", "tae the cone"), US Southern ("y'all", "ain't"), the
dropped final g of speech ("readin'", "takin' turns"), Jamaican Patois ("check di point dem wid di heat
camera"), Nigerian Pidgin ("dem fit share", "abeg"), the particles of Filipino English ("po",
"lang") and a few others ("have a squiz at"), and dictation's sound-alikes ("four now" for "for now").

`spelling.respell` writes them out before any reader runs and reports each as it reports a typo
("read 'baith' as 'both'"), so nothing is read past in silence. Only words that are no English word
of their own in an instruction to robots are listed; a word that could be one ("wee", "aye") is
left as typed and reported unread if no reader takes it.
"""

from __future__ import annotations

import re

#: dialect word -> the plain word(s) it stands for
WORDS: dict[str, str] = {
    # Scots
    "gie": "give", "gies": "give", "tak": "take", "taks": "takes", "tae": "to", "dae": "do", "baith": "both", "yin": "one",
    "wan": "one", "ane": "one", "twa": "two", "cauld": "cold", "photie": "photo", "photies": "photos", "oot": "out",
    "efter": "after", "frae": "from", "nae": "no", "dinnae": "don't", "cannae": "can't", "didnae": "didn't",
    "willnae": "won't", "awright": "alright",
    # US Southern and spoken English ("them dogs" is read as it is)
    "em": "them", "gotta": "got to", "mosey": "walk", "moseys": "walks",
    # Australian
    "squiz": "look",
    # Geordie ("gan an' scan it") and Cockney ("wiv the heat camera")
    "gan": "go", "gans": "goes", "wiv": "with",
    # Trinidadian ("check de bucket", "dey could share", "allyuh")
    "de": "the", "dey": "they", "allyuh": "you all",
    # Jamaican Patois
    "mi": "I", "yuh": "you", "fi": "to", "di": "the", "wid": "with", "pon": "on", "haffi": "have to", "cyaan": "can't",
    "tenks": "thanks", "dem": "them",
    # Filipino English: "po" marks respect and "naman" softens a request wherever they stand, as
    # "please" does ("advance 6 meters po"); "lang" is "only" ("one robot lang per POI"), "pero" "but"
    "po": "please", "naman": "please", "lang": "only", "pero": "but", "salamat": "thanks",
    # Nigerian Pidgin
    "abeg": "please", "wahala": "problem", "una": "you",
    # South African and Australian greetings
    "howzit": "hello", "lekker": "great",
}

#: forms with an apostrophe where a letter was left out, and phrases of a register or of dictation,
#: matched as written (case aside)
_APOSTROPHE: dict[str, str] = {
    "an' a'": "as well", "an'": "and", "o'": "of", "wi'": "with", "y'all": "you", "ain't no": "is no", "ain't": "isn't",
    "'em": "them",
    # Cockney's dropped h ("'ave a look", "the 'eat camera", "don't matter 'oo starts")
    "'ave": "have", "'eat": "heat", "'oo": "who",
    # a clipped word of a form or a note, its letters left out at the apostrophe ("thermal obs req'd")
    "req'd": "required",
    # Jamaican Patois: "an" for "and" only before "di" ("an RGB camera" is English); "a dem" is "of them";
    # "dem" after a noun makes its plural ("di two point dem")
    "an di": "and the", "a dem": "of them", "point dem": "points", "spot dem": "spots", "robot dem": "robots",
    "place dem": "places", "camera dem": "cameras",
    # Nigerian Pidgin: "fit" before a bare verb is "can" ("dem fit share one spot"); "fit" alone is
    # English ("only one robot fits at a point")
    "fit share": "can share", "fit stand": "can stand", "fit work": "can work", "fit go": "can go",
    "fit be": "can be", "fit wait": "can wait", "e no matter": "it does not matter", "g'day": "hello",
    # Filipino English: "paki-" before a verb asks for it ("pakicheck" is "please check")
    "pakicheck": "please check", "pakiscan": "please scan", "pakitake": "please take", "pakido": "please do",
    # dictation that wrote a word for one that sounds the same: "no thermal four now", "in too metre
    # steps", "for metres" (a count of metres is never "for")
    "four now": "for now", "too metre": "two metre", "too meter": "two meter", "too metres": "two metres",
    "too meters": "two meters", "for metres": "four metres", "for meters": "four meters",
}
#: "readin'", "lookin'", "turn-takin'": an -ing form with its g dropped (a word of 2+ letters before "in'")
_DROPPED_G = r"[A-Za-z]{2,}(?:-[A-Za-z]+)*in['’](?![\w'’])"

#: the apostrophe forms and the dropped g, for `spelling._WORD`
APOSTROPHE_PATTERN = "(?i:" + ("|".join(re.escape(k).replace("'", "['’]").replace(r"\ ", r"\s+") + r"(?![\w'’])"
                              for k in sorted(_APOSTROPHE, key=len, reverse=True)) + "|" + _DROPPED_G) + ")"


def written_out(typed: str) -> str | None:
    """The plain words for a dialect word or apostrophe form as typed (None: not one)."""
    low = re.sub(r"\s+", " ", typed.lower().replace("’", "'"))
    if low in WORDS:
        return WORDS[low]
    if low in _APOSTROPHE:
        return _APOSTROPHE[low]
    if re.fullmatch(_DROPPED_G, low):
        return low[:-1] + "g"
    return None
