"""Capacity constraints ("only one robot at a point of interest at a time"), cut out of a sentence
wherever they stand, and the capacity-1 resources they give."""

from __future__ import annotations

import itertools
import re

from fleet.language.offline.exclusivity import apart, read_exclusivity, reason
from fleet.language.offline.senses import SENSE_MODIFIERS
from fleet.language.offline.state import ParseState
from fleet.language.offline.text import is_poi
from fleet.language.offline.vocabulary import alternation, inspect_noun_forms, inspect_verb_forms
from fleet.language.offline.words import Words

#: "each POI gets one thermal pass" counts work, not robots: "one" followed by a sense or an inspection
_NOT_WORK = r"(?!\s+(?:" + "|".join(re.escape(w) for t in SENSE_MODIFIERS.values() for w in t) + "|" + alternation(inspect_noun_forms()) + r")\b)"
_PLACE_WORD = r"(point of interest|points of interest|poi|pois|point|points|location|locations|place|places|site|sites|room|rooms|target|targets|spot|spots)"
_AT_ONCE = r"(?:\s+(?:at (?:a|one|any|the same|once|any one|any given) time|at once|simultaneously|concurrently))?"
_LEAD = r"(?:(?:,|;|:)?\s*(?:and|but|with|while|so|making sure|ensuring|ensure|make sure|such that|provided|keeping|keep)?\s*(?:that\s+)?)"
#: capacity constraints (regex, rule): "poi" makes every point of interest a capacity-1 resource,
#: "location" every location, "auto" POIs when the team has any, else every location.
_CAPACITY: tuple[tuple[re.Pattern[str], str], ...] = tuple((re.compile(_LEAD + rx), rule) for rx, rule in (
    (r"\b(?:there (?:can|should|must|may|will) (?:only )?be |allow(?:ing)? |with |have )?(?:only|at most|just|no more than|a maximum of|max(?:imum)?)\s+(?:one|1|a single)\s+(?:robot|agent|spot|unit|machine)s?\s+"
     r"(?:(?:may|can|should|must|is allowed to|are allowed to|at a time) )?(?:be |work |operate |stand )?(?:allowed )?(?:at|per|in|on|inside) (?:a|each|any|the|one|every|any one|a given|any given|an?)\s+(?:single\s+)?"
     + _PLACE_WORD + _AT_ONCE + r"\b", "poi_or_loc"),
    (r"\b(?:(?:only|at most|just|max(?:imum)?|cap|capped at|limit|limited to)\s+)?(?:one|a single|1)\s+(?:robot|agent|spot)\s+(?:at a time\s+)?(?:per|at each|at a|at any|on each|in each|for each)\s+" + _PLACE_WORD + _AT_ONCE + r"\b", "poi_or_loc"),
    (r"\b(?:never|no|do not (?:put|send|have|let|allow)|don't (?:put|send|have|let|allow)|avoid(?: having)?|without)\s+(?:letting\s+|allowing\s+|having\s+|putting\s+|sending\s+)?(?:two|2|both|multiple|more than one)\s+(?:robots?|agents?|spots?)\s+"
     r"(?:(?:may|can|should|must|will|are allowed to|are|is|ever|to) )?(?:(?:be|go|work|operate|stand) (?:at|on|in|to|inside)|at|on|in|inside|occupy|share|visit|use)\s+(?:the same|one|a single|any single|a|one and the same)\s+" + _PLACE_WORD + _AT_ONCE + r"\b", "poi_or_loc"),
    (r"\b(?:the\s+)?(?:robots?|agents?|spots?) (?:must|should|may|can|will) (?:not|never) (?:share|occupy|be at) (?:a|the same|one)\s+" + _PLACE_WORD + _AT_ONCE + r"\b", "poi_or_loc"),
    (r"\b(?:each|every)\s+" + _PLACE_WORD + r"\s+(?:takes|holds|fits|serves|allows|admits) (?:only )?(?:one|a single) (?:robot|agent)(?: at a time)?\b", "poi_or_loc"),
    (r"\b(?:one (?:robot )?at a time|one after the other|single occupancy|singly)(?:\s+(?:at|per|on|in) (?:each|a|every|the)\s+" + _PLACE_WORD + r")?\b(?!\s+(?:please|each))", "auto"),
))


def extract_constraints(st: ParseState, text: str) -> str:
    """Cut capacity constraints ("only one robot at a point of interest at a time", "never two
    robots at the same point", "one at a time") out of a sentence, wherever they stand, and
    record them; the rest of the sentence is parsed as usual."""
    low = text.lower()
    for rx, rule in _CAPACITY:
        m = rx.search(low)
        if m is None:
            continue
        has_pois = any(is_poi(loc) for loc in st.team.location_ids)
        if rule == "auto" and not has_pois:
            continue  # "one at a time" in a household job: no resource to share
        by_place = re.search(r"\b(?:rooms?|locations?|places?|sites?)\b", m.group(0))
        st.capacity_rule = "location" if by_place and rule != "auto" else "poi"
        text = (text[: m.start()] + text[m.end():]).strip()
        text = re.sub(r"\s*,\s*(?=,|$)|^\s*,\s*", "", text)
        text = re.sub(r",\s*,", ",", text)
        low = text.lower()
    return text


def clause_constraint(st: ParseState, low: str) -> bool:
    m = re.match(
        r"^(?:there can be |there should be |allow )?only one (?:robot|agent|spot) (?:may be |can be |is allowed |should be )?(?:at|per|in|on) (?:a|each|any|the|one) "
        r"(point of interest|poi|location|place|site|room|target|spot)s?(?: at (?:a|one|any) time| at once| simultaneously)?$",
        low,
    ) or re.match(r"^one (?:robot|agent) (?:at a time )?(?:per|at each|at a) (point of interest|poi|location|place|site)(?: at a time)?$", low)
    if m:
        st.capacity_rule = "poi" if m.group(1) in ("point of interest", "poi", "target") else "location"
        return True
    return bool(re.match(r"^(?:do (?:them|this|these|it) )?(?:all )?(?:at the same time|simultaneously|in parallel)$", low))


def apply_capacity(st: ParseState) -> None:
    if st.capacity_rule is None:
        return
    for i, op in enumerate(st.ops):
        loc = op.target
        if loc is None or op.kind == "report":
            continue
        if st.capacity_rule == "poi" and not is_poi(loc):
            continue
        st.resources[loc] = 1
        st.uses.setdefault(i, []).append(loc)


# -- the frame reader's capacity statements: restriction or explicit permission -------------------
_ROBOT = r"(?:robots?|agents?|spots?|units?|machines?|drones?|dogs?|bots?|assets?|platforms?|vehicles?)"
_PLACE = (r"(?:points? of interests?|pois?|points?|locations?|places?|sites?|targets?|rooms?|it|there|"
          r"[a-z]+_\d+)")
_TIME = (r"(?:at (?:a|one|any|the same|any one|any given|a given) (?:time|moment|point)|at once|simultaneously|concurrently|"
         r"in parallel|together|at the same time|at any (?:given |one )?(?:time|moment|point)|ever|at a go)")
_NEG = r"(?:no|never|not|don't|dont|do not|doesn't|mustn't|must not|shouldn't|should not|cannot|can't|may not|won't|avoid|without|at no point|neither|nor)"
#: nouns of the rule itself: "no exclusivity needed", "no occupancy limits" permit sharing
_RULE_NOUN = (r"(?:exclusivity|exclusive access|exclusive use|exclusion|mutual exclusion|occupancy (?:limits?|constraints?|restrictions?|rules?|caps?)|"
              r"capacity (?:limits?|constraints?|restrictions?|rules?|caps?)|(?:one|single)[- ]robot (?:rules?|limits?|policy))")
#: nouns of what the rule forbids: "no simultaneous occupancy", "co-location is okay" permits it
_OVERLAP_NOUN = (r"(?:(?:simultaneous|concurrent|shared|joint|double|multiple|parallel|overlapping)\s+(?:occupancy|occupation|presence|use|access|visits?|"
                 r"inspections?|work|scans?|checks?|operations?|stays?)|"
                 r"co-?locations?|colocation|co-?occupancy|sharing|overlaps?|overlapping|doubling up|double occupancy|crowding|being together)")
#: what a rule is for, said next to it: "otherwise they get in each other's way", "they won't collide"
REASON = (r"(?:(?:otherwise|or else|or|because|since|as|so)\s+)?(?:they|the robots|the spots|robots)\s+(?:(?:will|would|could|might|may|can|'ll)\s+)?"
          r"(?:(?:not|never|won't|wouldn't|can't|cannot|couldn't|don't)\s+)?(?:collide|crash|bump into each other|get in (?:each other|one another) 's way|"
          r"get in the way|interfere(?: with each other)?|block each other|fit)|(?:won't|will not|wouldn't|can't|cannot)\s+(?:collide|interfere|crash)")
#: words that open a constraint inside a sentence ("..., making sure no two robots ...")
_LEAD_IN = (r"(?:(?:and|but|with|while|so|so that|such that|making sure|ensuring|ensure|make sure|keeping|keep it to|keep|"
            r"note|important|constraint|rule|please make sure|remember|provided|as long as|with the (?:additional )?(?:constraint|rule|condition) that)\s+)*")
#: anchors of a restriction to one robot per place at a time
_RESTRICT = (
    # "occupancy of a POI is limited to one robot", "the capacity of each POI is one robot"
    r"(?:the\s+)?(?:occupancy|capacity)\s+(?:of|at|for|per)\s+(?:a|each|every|any|the|one)\s+(?:single\s+)?" + _PLACE
    + r"\s+(?:is|are)\s+(?:(?:limited|restricted|capped|confined|set)\s+to\s+)?(?:only\s+|just\s+)?(?:one|a single|1)\b",
    # "the two should never be at a target together": the robots said by their number alone
    r"(?:the two|the pair|both of them)\s+(?:(?:should|must|may|can|will|shall|are to|have to)\s+)?(?:not|never)\b(?=.*\b(?:together|same|share|sharing|simultaneous(?:ly)?|at once|concurrently)\b)",
    # "no POI sharing", "without location sharing"
    r"(?:no|avoid|avoiding|without|never)\s+(?:any\s+)?" + _PLACE + r"\s+(?:sharing|overlap|co-?location|doubling up)\b",
    # ("only one of the POIs matters", "only one of the two sites": one of the places, not one robot)
    r"(?:only|just|at most|no more than|not more than|never more than|a maximum of|maximum of|max|up to|a limit of|limit of|a cap of)\s+(?:one|1|a single|single)\b"
    r"(?!\s+of\s+(?:the|these|those|our|its|their|your)\s+(?:(?:two|2)\s+)?(?:pois?|points?|places?|sites?|locations?|targets?|objects?|stations?|areas?)\b)"
    r"(?!\s+of\s+(?:the|these|those|our|its|their|your)\s+(?!robots?\b|agents?\b|units?\b|dogs?\b|bots?\b|machines?\b|spots?\b|two\b)\S+)",
    r"(?:limit|limits|limiting|restrict|restricts|restricting|cap|caps|capping|confine|confining|keep|keeping)\s+(?:each|every|a|the|any|all)\s+" + _PLACE
    + r"\s+to\s+(?:only\s+|just\s+)?(?:one|a single|1)\b",
    r"(?:one|a single|single|1)\s+" + _ROBOT + r"\b",
    r"one at a time|single[- ]occupancy|singly|single[- ]server|exclusive(?:ly)?|mutual(?:ly)? exclus\w*|"
    r"(?:has|have|must|should|needs? to|is to)?\s*wait(?:s)?\s+(?:until|till|for)\s+the other(?:\s+one|\s+robot)?\s+(?:has\s+|is\s+)?(?:left|leaves|gone|exits?|exited|moved on|done|out|finished)\b|"
    r"to (?:itself|themselves|himself|herself)|(?:a|each|one) robot per\b",
    _NEG + r"\b(?:\s+\S+){0,6}?\s+(?:two|2|both|multiple|several|more than one|any two)\s+(?:of the\s+|of them\b|of our\s+)?(?:" + _ROBOT + r")?",
    r"(?:the\s+|our\s+)?(?:two\s+|both\s+)?(?:" + _ROBOT + r"|they)\s+(?:are|is|must|should|may|can|will|shall|are to|have to)?\s*"
    r"(?:not|never|avoid|refrain from|can't|cannot|mustn't|shouldn't|won't|couldn't|aren't|isn't)\b",
    _NEG + r"\s+(?:let|have|allow|put|send|make)?\s*(?:the\s+)?(?:two\s+)?(?:" + _ROBOT + r"|them)\s+(?:meet|overlap|collide|crowd|coincide|gather|share|"
    r"be together|work together|stand together|end up together)\b",
    r"(?:take|taking|takes|in) turns|wait for (?:each other|one another)|wait their turn|rather than (?:work|working) side by side|"
    r"(?:never|not|don't|no|avoid|avoiding|without) crowd(?:ing)?|(?:no|avoid|avoiding|without|never)\s+(?:ever\s+)?(?:any\s+)?(?:overlap|overlapping|sharing|doubling up)\b",
    r"(?:a|each|every|any|the|one)\s+" + _PLACE + r"\s+(?:(?:can|may|should|must|will|could)\s+)?(?:only\s+)?(?:ever\s+)?"
    r"(?:takes?|holds?|fits?|hosts?|serves?|allows?|admits?|accommodates?|have|has|be occupied by|is occupied by|gets?)\s+(?:only\s+|just\s+|at most\s+)?(?:one|a single|1)\b"
    + _NOT_WORK,
    r"only one (?:robot\s+)?fits",
    # "has room for one robot only", "treat each POI as a one-robot station", "single-robot zones"
    r"(?:room|space|capacity|place) for (?:only\s+|just\s+)?(?:one|a single|1)\b",
    r"(?:one|single|1)-(?:robot|agent|unit|occupancy|occupant|spot)\b|one-at-a-time",
    # "Don't put the robots on the same POI at the same time", "keep the robots from working at the same POI"
    _NEG + r"\s+(?:\S+\s+){0,2}?(?:the\s+|our\s+)?(?:two\s+|both\s+)?" + _ROBOT + r"(?=.*\b(?:same|together|share|sharing|simultaneous(?:ly)?|at once|concurrently|overlap)\b)",
    r"(?:keep|keeping|prevent|preventing|stop|stopping)\s+(?:the\s+|our\s+)?(?:two\s+|both\s+)?(?:" + _ROBOT + r"|them)\s+(?:from|apart|away from each other)\b",
    # "The POIs are too small for two robots", "a POI can't fit two robots"
    r"too (?:small|narrow|tight|cramped|little|confined)\s+(?:for|to (?:fit|hold|take|host))\s+(?:two|both|more than one|multiple|several|2)\b",
    r"(?:cannot|can't|won't|doesn't|don't|do not|does not) (?:fit|hold|take|host|accommodate) (?:two|both|more than one|multiple|several|2)\b",
    # "Keep the robots at different POIs", "No POI may be shared by the robots", "It's forbidden for both robots ..."
    r"(?:at|in|on|to)\s+(?:different|separate|distinct)\s+" + _PLACE + r"\b",
    r"(?:no|never a|not a single)\s+" + _PLACE + r"\s+(?:\S+\s+){0,3}?(?:shared|occupied|visited|used|entered|worked on)\b",
    r"(?:it's|it is|that's|that is)\s+(?:forbidden|prohibited|not allowed|not permitted|banned|unsafe|dangerous)\s+(?:for|to)\b",
    # "Make sure a POI is free before a robot goes there", "a robot must leave a POI before the other one enters it"
    r"(?:a|the|each|every|any|that)\s+" + _PLACE + r"\s+(?:(?:is|are|be|has to be|must be|should be|needs to be|is to be)\s+)(?:free|clear|empty|vacant|vacated|unoccupied)\b"
    r"(?=.*\b(?:before|until|till|when|once)\b.*\b(?:robot|agent|unit|spot|other|another|second|next)s?\b)",
    r"(?:leaves?|exits?|vacates?|clears?|frees? up)\s+(?:a|the|that|each|its|any)\s+" + _PLACE
    + r"\s+before\s+(?:the other|another|a second|the next|any other|a different)\b",
    # "a second robot may only enter a POI once the first has left"
    r"(?:a|the|any)\s+(?:second|other|next|another)\s+(?:robot|agent|unit|spot)\b(?=.*\b(?:once|after|until|till|when|before)\b.*\b(?:left|leaves|gone|finished|done|clear|out|departed|moved on)\b)",
    # "but not at the same POI simultaneously" (the robots said before)
    r"(?:but\s+)?(?:not|never)\s+(?:both\s+)?(?:at|on|in|to)\s+(?:the\s+)?same\s+" + _PLACE + r"\b(?=.*" + _TIME + r")",
    r"(?:two|both|multiple|several|more than one)\s+" + _ROBOT + r"\b(?=.*\b(?:forbidden|prohibited|banned|not allowed|not permitted|never allowed|not ok|not okay|not acceptable)\b)",
    # the rule said by its nouns: "no simultaneous occupancy of a POI", "with exclusive access to the POI", "One-robot-per-POI rule applies"
    r"(?:no|without|avoid|avoiding|never|prevent|preventing|forbid)\s+(?:any\s+)?" + _OVERLAP_NOUN + r"\b",
    r"(?:with|under|keep|keeping|give|giving|grant|granting|enforce|enforcing|apply|applying|observe|observing)?\s*(?:an?\s+|the\s+)?"
    r"(?:exclusive|sole|single-robot|one-robot)\s+(?:access|use|occupancy|occupation|presence)\b",
    r"(?:one|single|1)-(?:robot|agent|unit)s?-(?:per|at|on|in)-[a-z_0-9-]+(?:\s+(?:rule|limit|policy|constraint|restriction))?(?:\s+(?:applies|holds|is in force|in force|in effect))?",
    r"(?:don't|do not|never|no|avoid|without|not)\s+doubl(?:e|ing)\s+up\b",
    # "..., and not while the RGB robot is there": not at a place while another robot is
    r"(?:not|never)\s+while\s+(?:the\s+|a\s+|another\s+)?(?:\S+\s+){0,2}?(?:robot|spot|one|unit)\s+is\s+(?:there|at it|present|working there|at (?:that|the same) (?:poi|point|place|location))",
    r"(?:the\s+)?(?:other|second|another)\s+(?:robot|one|spot|unit)\s+(?:(?:has to|must|should|needs to|will|is to|shall)\s+)?(?:stay|stays|keep|keeps|remain|remains)\s+(?:away|out|clear)\b",
    # "..., with a mutex on each POI", "locking each POI": the rule as engineers say it, inside a sentence of work
    r"(?:with\s+)?(?:an?\s+|the\s+)?(?:mutex(?:es)?|locks?|mutual exclusion)\s+(?:on|per|for|at)\s+(?:each|every|a|the|any)\s+" + _PLACE + r"\b",
)
_PERMIT = (
    # "don't worry about the robots crowding each other", "the robots don't need to take turns"
    r"(?:don't|do not|no need to|needn't|need not|never mind)\s+(?:worry(?:ing)?\s+about\s+)?(?:the\s+|both\s+)?(?:" + _ROBOT + r"\s+|them\s+)?"
    r"(?:crowding|sharing|overlapping|meeting|bumping into|being together|doubling up|colliding)(?:\s+(?:each other|one another))?",
    r"(?:the\s+|both\s+|the two\s+)?(?:" + _ROBOT + r"|they)\s+(?:don't|do not|needn't|need not)\s+(?:need to\s+|have to\s+)?"
    r"(?:take turns|wait for (?:each other|one another)|keep apart|stay apart|alternate)",
    r"(?:it's|it is|that's|that is)\s+(?:fine|ok|okay|alright|all right|acceptable|allowed|no problem)\b",
    r"(?:two|both|multiple|several|more than one)\s+" + _ROBOT + r"\b(?=.*\b(?:fine|ok|okay|alright|acceptable|allowed|permitted|no problem)\b)",
    r"(?:both|the two|the|two|all|several|multiple)?\s*" + _ROBOT + r"\s+(?:may|can|could|are allowed to|are free to|are welcome to|are permitted to|may both|can both)\b",
    r"(?:there is |there's |without (?:any )?)?no (?:limit|restriction|constraint|cap|rule)s?\s+on\b|without (?:any )?(?:limit|restriction|constraint|cap|rule)s?\s+on\b",
    r"no need to (?:keep|hold) (?:them|the robots|the two|the spots|both) (?:apart|separate|separated|away from each other)|"
    r"(?:they|the robots|the spots) (?:don't|do not|needn't|need not) (?:have to |need to )?(?:be kept|stay|keep) apart",
    r"(?:there is |there's |it's |it is |that's )?(?:no (?:problem|issue|harm|objection)|nothing wrong|not a problem)\s+(?:with|in|if)\b",
    r"(?:any number of|as many)\s+" + _ROBOT,
    r"(?:feel free to|you may|you can|it's ok to|it is ok to|it's fine to|it is fine to|go ahead and)\s+(?:have|let|put|send|keep)\b",
    r"(?:it\s+)?(?:doesn't|does not|don't|do not|won't|will not) matter\s+(?:if|whether|when)\b|(?:i|we) (?:don't|do not) mind\s+(?:if|whether)?",
    r"(?:sharing|to share|doubling up on|double up on)\s+(?:a\s+|the\s+|one\s+|any\s+)?" + _PLACE + r"\s+(?:is|'s|would be|will be)\s+(?:fine|ok|okay|allowed|permitted|acceptable|no problem)\b",
    r"(?:overlapping|overlap|doubling up|crowding|being together)\s+(?:at|on|in)\s+(?:a\s+|the\s+|one\s+|any\s+)?" + _PLACE
    + r"\s+(?:is|'s|would be|will be)\s+(?:fine|ok|okay|allowed|permitted|acceptable|no problem)\b",
    # "No exclusivity needed at the POIs", "no occupancy limits", "Co-location at a POI is okay"
    r"(?:no|without(?:\s+any)?|there is no|there's no|don't need(?:\s+any)?|do not need(?:\s+any)?)\s+" + _RULE_NOUN + r"\b",
    _OVERLAP_NOUN + r"(?:\s+(?:at|on|in|of|by|for|between|among)\b(?:\s+\S+){1,4}?)?\s+(?:is|are|'s|would be|will be)\s+(?:fine|ok|okay|alright|allowed|permitted|acceptable|no problem)\b",
)


#: words a capacity statement may hold before its anchor ("a robot has to have a POI to itself")
_ALONG = re.compile(r"^(?:a|an|the|each|every|any|one|two|both|at|per|on|in|to|of|for|be|is|are|has|have|had|must|should|may|can|"
                    r"could|will|shall|ever|only|just|no|not|never|work|works|working|worked|stay|remain|occupy|occupied|share|shared|there|it|they|"
                    r"visited|used|served|entered|accessed|handled|inspected|analy[sz]ed|characteri[sz]ed|scanned|attended|by|as|treat|treated|"
                    r"consider|considered|regard|regarded|count|counted|i|we|insist|insists|that|"
                    r"robots?|agents?|units?|points?|interest|pois?|locations?|places?|sites?|targets?|rooms?|[a-z]+_\d+)$")


_LEAD_WORD = re.compile(r"^(?:with|while|whilst|so|keeping|keep|making|ensuring|ensure|but|though|although|and|such|provided|as|without|never|giving|give|granting|grant|letting)$")


#: leave to do what the rule asks, or its possibility ("they may take turns", "the robots can wait
#: for each other", "they may not take turns"): neither the rule nor leave to share, so it is left unread
_LEAVE_TO_RULE = re.compile(r"\b(?:(?:may|can|could|might)(?:\s+not)?|cannot|can't|are allowed to|are free to|are welcome to|are permitted to|is fine to|is ok to)\s+(?:also\s+|just\s+|both\s+)?"
                            r"(?:take turns|wait (?:for )?(?:each other|one another|their turn)|alternate|go one at a time|go one after the other|go one by one|go singly)\b")


def read_capacity(words: Words, lo: int, hi: int, robot_names: tuple[str, ...] = ()) -> list[tuple[int, int, str, str]]:
    """Capacity statements among words lo..hi-1 -> (start, end, "exclusive" | "permitted",
    "poi" | "location"): clauses wholly of the exclusivity frame (`exclusivity`), then anchored
    statements, each covering its clause from its first anchor (and the lead-in and the robot and
    place words before it) to the end of the clause."""
    stops = [i for i in range(lo, hi) if words.tokens[i] in (",", ";", ":", "(", ")", "-", "–", "—")]
    bounds = [lo - 1, *stops, hi]
    found = [(a, b, verdict, _scope(words.joined(a, b))) for a, b, verdict in read_exclusivity(words, lo, hi, robot_names)]
    for c0, c1 in itertools.pairwise(bounds):
        start, end = c0 + 1, c1
        if start >= end or any(a < end and start < b for a, b, _v, _s in found):
            continue
        best: tuple[int, str] | None = None
        for verdict, anchors in (("exclusive", _RESTRICT), ("permitted", _PERMIT)):
            for anchor in anchors:
                for a, _b, _m in words.find(_LEAD_IN + r"(?:" + anchor + r")", start, end, free=True):
                    if _holds(words.joined(a, end), verdict) and (best is None or a < best[0]):
                        best = (a, verdict)
                    break
        if best is None:
            continue
        a, verdict = best
        if verdict == "exclusive" and _LEAVE_TO_RULE.search(words.joined(start, end)):
            continue  # "the robots may take turns": leave to do what the rule asks, not the rule
        # the words before the anchor belong to the statement only when they all could
        # ("a robot has to have a point of interest to itself"), never a task's own places
        if a > start and not _LEAD_WORD.match(words.tokens[a]) and all(
                not words.used[i] and (_ALONG.match(words.tokens[i]) or _LEAD_WORD.match(words.tokens[i])) for i in range(start, a)):
            a = start
        found.append((a, end, verdict, _scope(words.joined(a, end))))
    found.sort()
    for k, (a, end, verdict, scope) in enumerate(found):
        # "Each POI: one robot max": the places the rule is about, said before its colon
        if a > lo and words.tokens[a - 1] == ":":
            c = max([i for i in stops if i < a - 1], default=lo - 1) + 1
            if re.fullmatch(r"(?:at\s+|for\s+|on\s+)?(?:each|every|any|all|a|per|the)?\s*(?:single\s+)?" + _PLACE_WORD, words.joined(c, a - 1)):
                found[k] = (c, end, verdict, scope)
            elif re.fullmatch(_RULE_LABEL, words.joined(c, a - 1)) and not any(words.used[c:a]):
                found[k] = (c, end, verdict, scope)  # "Occupancy: max one robot per POI", "Co-location: permitted"
            elif verdict == "exclusive" and apart(words.joined(c, a - 1), robot_names) and not any(words.used[c:a]):
                found[k] = (c, end, verdict, scope)  # "The robots should stay apart: never at the same POI at once"
    return _with_reasons(words, lo, hi, _rules_across_commas(words, lo, hi, _agreements(words, lo, hi, found)), robot_names)


def _with_reasons(words: Words, lo: int, hi: int, found: list[tuple[int, int, str, str]],
                  robot_names: tuple[str, ...]) -> list[tuple[int, int, str, str]]:
    """`found`, each with the reason said before it in its clause or in a clause of its own next to
    it ("for space reasons a POI can take only one robot", "there is plenty of room at each point,
    they can work side by side"), when the reason goes with its verdict."""
    stops = [i for i in range(lo, hi) if words.tokens[i] in (",", ";", ":", "-", "–", "—")]
    out = []
    for a, end, verdict, scope in found:
        c = max([i for i in stops if i < a], default=lo - 1) + 1
        if c < a and reason(_unused(words, c, a), robot_names) == verdict:
            a = c  # the reason in the rule's clause, before it
        before = max([i for i in stops if i < a], default=None)
        if before is not None and a == before + 1:
            c = max([i for i in stops if i < before], default=lo - 1) + 1
            if c < before and not any(x[0] < before and c < x[1] for x in found) and reason(_unused(words, c, before), robot_names) == verdict:
                a = c
        if end < hi and words.tokens[end] == "(" and ")" in words.tokens[end:hi]:
            close = words.tokens.index(")", end)
            if not any(x[0] < close and end < x[1] for x in found) and reason(_unused(words, end + 1, close), robot_names) == verdict:
                end = close + 1  # "one robot at a time (tight space)": the reason in parentheses
        after = min([i for i in stops if i >= end], default=None)
        if after is not None and after == end:
            e = min([i for i in stops if i > after], default=hi)
            if after + 1 < e and not any(x[0] < e and after + 1 < x[1] for x in found) and reason(_unused(words, after + 1, e), robot_names) == verdict:
                end = e
        out.append((a, end, verdict, scope))
    return out


def _unused(words: Words, lo: int, hi: int) -> str:
    """The words lo..hi-1 that no reader used ("there is" of "there is plenty of room" is an intro's)."""
    return " ".join(t for t, used in zip(words.tokens[lo:hi], words.used[lo:hi], strict=True) if not used)


def _scope(body: str) -> str:
    """The places a rule is about: every location when it says rooms or locations, else the POIs."""
    return "location" if re.search(r"\b(?:rooms?|locations?|places?)\b", body) else "poi"


#: the frame's own nouns as the label of a rule or a leave said after its colon
_RULE_LABEL = (r"(?:(?:poi|point|place|location|site)\s+)?(?:occupancy|capacity|exclusivity|concurrency|sharing|co-?location|co-?presence|access|deconfliction|"
               r"(?:occupancy\s+|capacity\s+|sharing\s+)?(?:rule|constraint|limit|restriction)s?)")


#: a clause that keeps the rule said before it: "please enforce that here too", "please keep that rule",
#: "which is fine by me" (after a rule the agreement is with the rule)
KEEP_RULE = (r"(?:and\s+)?(?:please\s+)?(?:enforce|keep|apply|respect|observe|follow|honou?r|keep to|stick to|stick with|maintain)\s+(?:that|this|it|the same|that rule|this rule|"
             r"the rule|that constraint|this constraint|the constraint|that restriction|the restriction)(?:\s+(?:rule|constraint|restriction|limit))?(?:\s+(?:here|today|again))?"
             r"(?:\s+(?:too|as well|also|please))?(?:\s+please)?|"
             r"(?:and\s+)?(?:that's|that is|which is|it's|it is|this is)\s+(?:fine|ok|okay|alright|all right|understood|no problem|not a problem)(?:\s+(?:with me|by me|for me|with us|by us))?|"
             # "..., as in the published trial": the rule as the paper's trial had it
             r"(?:just\s+|exactly\s+)?(?:as|like) (?:in|on|during|for) (?:the|your|our) (?:(?:published|original|paper 's|real|actual|reference|earlier|first) )?"
             r"(?:trial|trials|experiment|experiments|paper|study|run|demo|setup|set-up|hardware trial)|(?:just\s+)?as (?:published|in the paper)|"
             # "..., within that restriction, ...": the work said inside the rule said before
             r"(?:within|under|with|respecting|observing|given|subject to)\s+(?:that|this|the|these|those)\s+(?:restrictions?|rules?|constraints?|limits?|conditions?)")
#: how firm the rule said before it is, said firm: "please treat that as a firm rule rather than a
#: preference", "this is a hard constraint", "no exceptions" (said soft, "take it as a preference", it
#: is left unread: the plan holds hard rules only)
_FIRM = r"(?:firm|hard|strict|absolute|binding|mandatory|fixed|rigid|non-negotiable|inviolable|real|must-have)"
_SOFT = (r"(?:a |an |just a |merely a |only a |some )?(?:preference|wish|suggestion|guideline|nice-to-have|soft (?:rule|constraint|requirement)|"
         r"(?:mere )?request)")
FIRM_RULE = (r"(?:and\s+)?(?:please\s+)?(?:(?:treat|take|consider|regard|see|view|handle|count)\s+(?:that|this|it|the rule|that rule|this rule|the constraint|that constraint)"
             r"(?:\s+as)?|(?:that|this|it)\s*(?:'s|is)|(?:that|this|it)\s+(?:has to|must|should|needs to)\s+be\s+(?:treated|taken|considered|regarded)\s+as)"
             r"\s+(?:a |an )?(?:(?:very|really|completely|totally)\s+)?" + _FIRM + r"(?:\s+(?:rule|requirement|constraint|limit|restriction|must))?"
             r"(?:\s*,?\s*(?:rather than|and not|not|instead of|never)\s+" + _SOFT + r")?|"
             r"(?:(?:this|that|it) is\s+)?(?:non-negotiable|not negotiable|not optional)|no exceptions?(?:\s+(?:allowed|permitted|whatsoever))?|"
             r"(?:that's|that is|this is|it's|it is) (?:not|no) " + _SOFT + r"|(?:(?:and|but)\s+)?(?:not|never|rather than|instead of)\s+" + _SOFT)
#: words that only say that what follows restates what was said ("Put differently, ...", "In other words, ...")
RESTATING = (r"(?:or\s+)?(?:put differently|put another way|to put it (?:differently|another way)|said differently|said another way|in other words|"
             r"to be (?:clear|precise|explicit)|to spell it out|to rephrase)\s*[,:]?")
#: the work said to be done inside the rule said before ("Within that rule, ...", "Subject to that, ...")
WITHIN_RULE = (r"(?:but\s+|and\s+)?(?:within|under|with|respecting|observing|given|subject to|keeping to|sticking to)\s+(?:that|this|the|these|those)"
               r"(?:\s+(?:one-robot|single-robot|same|occupancy|safety|sharing|exclusivity))?\s+(?:restrictions?|rules?|constraints?|limits?|conditions?|limitations?)"
               r"(?:\s+(?:in place|in mind|in force))?|(?:but\s+|and\s+)?subject to (?:that|this)")
#: a clause that only agrees with the permission said before it ("that's fine", "no problem")
AGREEMENT = (r"(?:and\s+)?(?:that's|that is|which is|it's|it is|this is)\s+(?:fine|ok|okay|alright|all right|allowed|acceptable|no problem|not a problem)"
             r"(?:\s+(?:too|as well|with me|by me))?|no problem|no worries")


def rule_follow_ups(words: Words, rule_said: bool) -> None:
    """Mark the clauses of a sentence that only say how firm the rule said before is ("Treat that as
    a hard rule, not a preference."), that the work is done inside it ("Within that rule, ...") or
    that what follows restates what was said ("Put differently, ..."; what follows is read as usual)."""
    n = len(words)
    m = words.find(RESTATING, 0, min(n, 6), free=True)
    if m and m[0][0] == 0 and m[0][1] < n:
        words.use(0, m[0][1])
    if not rule_said:
        return
    bounds = [-1] + [i for i, t in enumerate(words.tokens) if t in (",", ";", ":", "(", ")", "-", "–", "—")] + [n]
    for c0, c1 in itertools.pairwise(bounds):
        if c0 + 1 < c1 and not any(words.used[c0 + 1:c1]) and re.fullmatch(FIRM_RULE + "|" + KEEP_RULE + "|" + WITHIN_RULE, words.joined(c0 + 1, c1)):
            words.use(c0 + 1, c1)


def _agreements(words: Words, lo: int, hi: int, found: list[tuple[int, int, str, str]]) -> list[tuple[int, int, str, str]]:
    """`found` and the clauses that agree with its last permission."""
    stops = [i for i in range(lo, hi) if words.tokens[i] in (",", ";", ":", "(", ")", "-", "–", "—")]
    bounds = [lo - 1, *stops, hi]
    found = list(found)
    for c0, c1 in itertools.pairwise(bounds):
        # "Robots can share POIs, that's fine": a clause that only agrees with the permission before it
        if found and found[-1][2] == "permitted" and found[-1][1] <= c0 and not any(words.used[c0 + 1:c1]) and re.fullmatch(
                AGREEMENT, words.joined(c0 + 1, c1)):
            found.append((c0 + 1, c1, "permitted", found[-1][3]))
        # "they may never share a point, which is fine by me, please keep that rule": agreeing with the rule
        elif found and found[-1][2] == "exclusive" and found[-1][1] <= c0 and not any(words.used[c0 + 1:c1]) and re.fullmatch(
                KEEP_RULE + "|" + FIRM_RULE, words.joined(c0 + 1, c1)):
            found.append((c0 + 1, c1, "exclusive", found[-1][3]))
    return found


def _rules_across_commas(words: Words, lo: int, hi: int, found: list[tuple[int, int, str, str]]) -> list[tuple[int, int, str, str]]:
    """`found` and the rules said across commas."""
    # "one POI, one robot(, at any moment)": a rule said across commas
    for a, b, _m in words.find(r"(?:one|a single|1)\s+" + _PLACE + r"\s*,\s*(?:one|a single|1)\s+" + _ROBOT
                               + r"(?:\s*,\s*(?:" + _TIME + r"|at (?:any|all) (?:given |one )?(?:time|times|moment|point)|at all times|always))?|"
                               r"(?:one|a single|1)\s+" + _ROBOT + r"\s*,\s*(?:one|a single|1)\s+" + _PLACE, lo, hi, free=True):
        if not any(x[0] < b and a < x[1] for x in found):
            found.append((a, b, "exclusive", "location" if re.search(r"\b(?:rooms?|locations?|places?)\b", words.joined(a, b)) else "poi"))
    return found


#: words that ask for work of their own (inspection verbs and nouns, senses), beyond "work" in general
_GENERIC_WORK = frozenset({"work", "works", "task", "tasks", "job", "jobs", "one", "ones", "side", "sides", "part", "parts", "aspect",
                           "aspects", "half", "halves", "portion", "portions", "data", "info", "information", "view", "views"})
_WORK_SAID = re.compile(r"\b(?:" + alternation((inspect_verb_forms() | inspect_noun_forms()) - _GENERIC_WORK) + "|"
                        + "|".join(re.escape(w) for t in SENSE_MODIFIERS.values() for w in t) + r")\b")


_NAMED_PLACE = re.compile(r"\b(?:[a-z]+_\d+|(?:pois?|points? of interest|points?|sites?|targets?)\s*(?:\d+|one|two)|"
                          r"(?:both|every|each|all|all the|all of the|the two)\s+(?:pois?|points?|sites?|targets?|locations?))\b")


def _holds(body: str, verdict: str) -> bool:
    """Does a clause from an anchor on say a capacity rule (or a permission)?"""
    has_place = re.search(r"\b" + _PLACE + r"\b", body) is not None
    has_time = re.search(_TIME, body) is not None
    robots = re.search(r"\b(?:" + _ROBOT + r"|both|two|they|them|one|any number|as many)\b", body) is not None
    core = re.sub(r"^(?:(?:and|but|so|while|with)\s+)+", "", body)  # the clause without its lead-in
    if verdict == "exclusive":
        if re.match(r"(?:there is |there's |it's |it is |that's )?(?:no (?:problem|issue|harm|objection)|nothing wrong|not a problem)\b", body):
            return False  # "There is no problem with both robots at one POI": a permission
        if re.match(r"(?:no|without(?: any)?|there is no|there's no|don't need(?: any)?|do not need(?: any)?) " + _RULE_NOUN + r"\b", core):
            return False  # "no exclusivity needed": a permission
        if re.search(r"\b" + _OVERLAP_NOUN + r"\b(?:\s+\S+){0,5}\s+(?:is|are|'s) (?:fine|ok|okay|alright|allowed|permitted|acceptable|no problem)\b", core):
            return False
        if re.match(r"(?:no|without|avoid|avoiding|never|prevent|preventing|forbid) (?:any )?" + _OVERLAP_NOUN + r"\b|(?:with |under |keep |keeping |give |giving |grant |granting |enforce |enforcing |apply |applying |observe |observing )?"
                    r"(?:an? |the )?(?:exclusive|sole|single-robot|one-robot) (?:access|use|occupancy|occupation|presence)\b|(?:one|single|1)-(?:robot|agent|unit)s?-(?:per|at|on|in)-|"
                    r"(?:don't|do not|never|no|avoid|without|not) doubl(?:e|ing) up\b|(?:the )?(?:other|second|another) (?:robot|one|spot|unit) .*\b(?:stay|stays|keep|keeps|remain|remains) (?:away|out|clear)\b", core):
            return True
        if re.match(r"(?:the )?(?:occupancy|capacity) (?:of|at|for|per) |(?:no|avoid|avoiding|without|never) (?:any )?" + _PLACE
                    + r" (?:sharing|overlap|co-?location|doubling up)\b", core):
            return True
        turns = re.search(r"turns|wait for|mutex|\blocks?\b|mutual exclusion|wait their|wait(?:s)? (?:until|till) the other|mutual(?:ly)? exclus|side by side|crowd|to itself|to themselves|single[- ]server|exclusive|occupancy|"
                          r"one at a time|one after|one by one|fits|\bper\b|(?:one|single|1)-(?:robot|agent|unit|occupan|spot)|one-at-a-time|"
                          r"(?:room|space|capacity|place) for|\b(?:second|other|next|another) (?:robot|agent|unit|spot)\b|^(?:but )?(?:not|never) |"
                          r"^too \w+ (?:for|to)|^(?:cannot|can't|won't|doesn't|don't|do not|does not) (?:fit|hold|take|host|accommodate)|"
                          r"^(?:at|in|on|to) (?:different|separate|distinct) |^(?:no|never a|not a single) \w+ .*(?:shared|occupied|visited|used|entered|worked)|"
                          r"^(?:it's|it is|that's|that is) (?:forbidden|prohibited|not allowed|not permitted|banned|unsafe|dangerous)|"
                          r"^(?:limit|limits|limiting|restrict|restricts|restricting|cap|caps|capping|confine|confining|keep|keeping) \w+ \S+ to (?:only |just )?(?:one|a single|1)\b|"
                          r"^(?:limit|limits|limiting|restrict|restricts|restricting|cap|caps|capping|confine|confining) |^(?:a )?(?:limit|cap) of |"
                          r"^(?:leaves?|exits?|vacates?|clears?|frees? up) .*\bbefore\b|^(?:one|1|a single) \w+ (?:max|maximum|tops|at most)\b|^\w+ \S+ (?:\w+ ){0,3}(?:free|clear|empty|vacant|vacated|unoccupied)\b", body)
        # the robots denied a time alone ("the robots must not work at the same time") is a rule of
        # time, not of one robot per place: it is one only with a place, co-presence or one robot said
        if not has_place and re.search(r"\b(?:not|never|cannot|can't|mustn't|shouldn't|won't|don't|doesn't)\b", body) and not re.search(
                r"\b(?:together|same(?! (?:time|moment))|share|sharing|overlap\w*|meet|side by side|crowd\w*|each other|one another|one|single|1)\b", body):
            return bool(turns)
        return bool(turns or ((has_place or has_time) and robots))
    if re.match(r"(?:there is |there's |it's |it is |that's )?(?:no (?:problem|issue|harm|objection)|nothing wrong|not a problem)\s+(?:with|in|if)\b", body):
        return True
    if _WORK_SAID.search(core) and _NAMED_PLACE.search(core):
        # "Both robots can inspect poi_1 at the same time", "the RGB Spot can photograph both POIs after
        # that": work asked for at places said, not only leave to share one
        return False
    if re.match(r"(?:no|without(?: any)?|there is no|there's no|don't need(?: any)?|do not need(?: any)?) " + _RULE_NOUN + r"\b|" + _OVERLAP_NOUN
                + r"\b(?:\s+\S+){0,5}\s+(?:is|are|'s|would be|will be) (?:fine|ok|okay|alright|allowed|permitted|acceptable|no problem)\b", core):
        return True
    if re.match(r"(?:don't|do not|no need to|needn't|need not|never mind) (?:worry(?:ing)? about )?(?:\S+ ){0,2}(?:crowding|sharing|overlapping|meeting|bumping|being|doubling|colliding)\b", core):
        return True
    if re.match(r"(?:sharing|to share|doubling up|double up|overlapping|overlap|crowding|being together)\b|(?:there is |there's )?no (?:limit|restriction|constraint|cap|rule)s?\b"
                r"|without (?:any )?(?:limit|restriction|constraint|cap|rule)s?\b|no need to (?:keep|hold)\b|(?:they|the robots|the spots) (?:don't|do not|needn't|need not)\b", body):
        return True
    body = re.sub(r"\b(?:doesn't|does not|don't|do not|won't|will not) (?:matter|mind)\b", "", body)
    negated = re.search(r"\b(?:not|never|n't|cannot)\b", body) and not re.search(r"\bno (?:limit|restriction|constraint|cap|rule)", body)
    same = re.search(r"\b(?:same|together|simultaneously|at the same time|share|sharing|both|how many|as many|any number|overlap|overlapping|"
                     r"coexist|meet|at once)\b", body)
    return bool(not negated and same and robots)
