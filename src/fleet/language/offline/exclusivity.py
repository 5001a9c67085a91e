"""The exclusivity frame: a clause about several robots at one place at one time, read by its
concept and its polarity rather than by its sentence shape.

A clause names either the co-presence the rule is about (robots sharing a place, overlapping,
co-located, working side by side, "concurrent occupancy", "double occupancy") or the rule itself
(exclusive access, single occupancy, taking turns, waiting for each other or until the other has
left, staying apart, a restriction on sharing), as a verb or a noun, wherever it stands. Its
polarity says what is meant: co-presence forbidden ("don't overlap robots at a POI", "avoidance of
double occupancy", "none of the POIs shared by two robots", "concurrent occupancy: not allowed")
is the one-robot rule; co-presence allowed ("they may share a POI", "sharing allowed") and the rule
negated or not required ("no need for the robots to wait for each other", "no restriction on
sharing") are leave to share.

A clause is read only when every word of it is a word of the frame (the concept, its polarity,
robots, places, times, and words that carry nothing here); anything else leaves the clause to the
other readers, so a clause with work or an unknown word in it is never swallowed.
"""

from __future__ import annotations

import re

from fleet.language.offline.senses import SENSE_MODIFIERS
from fleet.language.offline.vocabulary import alternation, inspect_noun_forms
from fleet.language.offline.words import Words


def _split(text: str) -> list[str]:
    return text.split()


#: polarity phrases that hold a negation word but do not negate ("no problem", "doesn't matter"),
#: and indifference ("is irrelevant", "makes no difference", "I don't care if")
_PERMIT_UNITS = (r"no (?:problem|prob|probs|issue|harm|objection|worries)|not (?:a|an) (?:problem|issue)|nothing wrong|"
                 r"(?:don't|dont|do not|doesn't|doesnt|does not) (?:mind|matter)|(?:is|are) fine|(?:is|are) ok(?:ay)?|"
                 r"(?:is|are) (?:irrelevant|immaterial|unimportant|not important|of no (?:concern|importance))|"
                 r"(?:it )?(?:makes?|make) no difference|(?:it )?(?:doesn't|does not|won't|will not) make (?:a|any) difference|"
                 r"(?:i|we|i'm|we're)? ?(?:don't|do not|dont|am not|are not|'m not|'re not) (?:care|bothered|fussed)(?: about)?")
#: prohibitions: "not allowed", "forbidden", "off limits", "is a problem"
_FORBID_UNITS = (r"not (?:allowed|permitted|ok|okay|acceptable|an option|possible)|unacceptable|forbidden|prohibited|banned|"
                 r"disallowed|off limits|(?:isn't|aren't|is not|are not) (?:allowed|permitted|ok|okay|acceptable)|"
                 r"(?:is|are|would be|will be) (?:a|an) (?:problem|issue|no-go)|(?:is|are) a no go")
#: "no need for", "needn't", "not required": what follows is not asked for
_NOT_REQUIRED = (r"no need (?:for|to)|(?:there is|there's) no need (?:for|to)|needn't|need not|(?:don't|do not|doesn't|does not) (?:need|have) to|"
                 r"(?:is|are)?\s*(?:not|no longer) (?:required|necessary|needed|mandatory)|unnecessary|optional")

#: the rule itself, said as a noun or a verb ("exclusive access", "the other waits", "stay apart")
_RULE = (
    r"exclusiv(?:e|ely|ity)|mutual(?:ly)?[- ]exclus\w+|single[- ]occupancy|one[- ]at[- ]a[- ]time|one at a time|one by one|singly",
    r"(?:take|takes|taking|took|in|by) turns|turn[- ]taking",
    r"wait(?:s|ing)? (?:for )?(?:each other|one another|(?:its|their) turn)",
    r"wait(?:s|ing)? (?:until|till|for) (?:the other|the first|the previous|the earlier|the one before|it)(?: one| robot)?"
    r"(?: (?:has|is|to))? (?:left|leaves|leave|gone|finished|done|moved on|out|clear|departed|exited|vacated)(?: it| (?:the|that) (?:poi|point|place|spot))?"
    r"(?: before (?:going|moving|heading|getting|stepping) (?:there|in|in there|inside|to it))?",
    r"(?:the|a|any) (?:other|second|next|later)(?: one| robot)? (?:(?:has to|must|should|will|needs to|is to|shall) )?wait(?:s)?(?: (?:its|their) turn)?",
    # "a robot may only enter a POI once the other has left it"
    r"(?:once|after|when|until|till) (?:the other|the first|the previous|the earlier|the one before)(?: one| robot)? (?:has |is |'s )?"
    r"(?:left|gone|finished|done|moved on|out|departed|exited|vacated|clear)(?: it| there| (?:the|that) (?:poi|point|place|spot|site))?",
    r"to (?:itself|themselves)",
    r"(?:restrictions?|limits?|limitations?|constraints?|caps?|rules?|bans?|prohibitions?) (?:on|against|about)",
    # the rule as engineers say it: a lock or mutex per place, serialised access, deconfliction
    r"mutex(?:es)?|mutual exclusion|(?:poi|place|location|site) locks?|(?:a |an |one )?locks?(?= (?:per|on|for|at) )|lock(?:ed|ing)?(?= (?:the|a|each|every|that|this) )|locking|(?:be|being|get|stay|kept|are|is) locked|"
    r"seriali[sz](?:e|es|ed|ing|ation)(?: (?:of )?(?:the )?(?:access|use|visits?|occupancy))?|serial (?:access|use)|deconflict(?:ion|ed|ing|s)?",
)
#: the rule said by a compound or a capacity: "one-robot-per-POI", "capacity-1 resources", "a single-server resource"
_RULE_WORD = (r"(?:one|single|1)-(?:robot|agent|unit|spot|dog)s?-(?:per|at|on|in)-[a-z_0-9-]+(?: (?:rule|limit|policy|constraint|restriction))?|"
              r"(?:the |a |an )?(?:(?:one|single)-(?:robot|server|occupant|occupancy)|single (?:server|occupant)|capacity[- ](?:1|one)|unit[- ]capacity)"
              r"(?: (?:rule|limit|policy|constraint|restriction|resources?|servers?))?|(?:the |a |an )?(?:one|single) (?:robot|server) (?:rule|limit|policy|constraint|restriction)|"
              r"capacity (?:of )?(?:one|1)")
#: the rule no longer in force: "has been lifted", "was dropped", "no longer applies"
_LIFTED = (r"(?:has been|have been|was|were|is|are|got|'s been|been)?\s*(?:lifted|dropped|removed|waived|suspended|cancell?ed|relaxed|scrapped|abolished|revoked|off)|"
           r"(?:no longer|doesn't|doesnt|does not|won't|will not|don't|dont|do not) (?:applies|apply|hold|holds|stand|stands|matter)|(?:is |are )?(?:no longer|not) (?:in force|in effect|valid|active)")
#: a past run says nothing of this one: "last week's restriction"
_PAST = r"(?:last|previous|the other|earlier) (?:time|week|weekend|month|run|trial|session|year|visit|attempt)(?: 's)?|yesterday(?: 's)?|previously|before today"
#: the rule denied by its noun: "no constraints", "no occupancy rule", "without any limits" ("no
#: other constraints" is not this: it closes a list of rules)
_NO_RULE = (r"(?:no|without(?: any)?|there (?:is|are) no|there's no|ain't no|no such)(?: (?:occupancy|capacity|sharing|exclusivity|access|space|poi|location|place|point|site|single-occupancy|single occupancy|"
            r"one-robot|single-robot|exclusive|mutex|locking)){0,2}"
            r" (?:constraints?|limits?|limitations?|restrictions?|rules?|caps?|locks?|mutex(?:es)?)|without the (?:\S+ )?(?:constraint|limit|restriction|rule|cap)")
#: one robot said with a limiting word: "only one robot", "a single robot at a time", "one robot max"
_ROBOT_NOUN = r"(?:robots?|agents?|units?|spots?|dogs?|bots?|assets?|platforms?|vehicles?|machines?|occupants?)"
#: ("one of them" may be one of the places: "Only one of them, POI 1, needs a thermal check")
_LIMIT = (r"(?:only|just|at most|no more than|not more than|a maximum of|max(?:imum)?(?: of)?|never more than|"
          r"(?:never|don't|do not|not)(?: ever)? (?:have|let|send|put|allow|place|keep) more than)(?: ever)?"
          r"(?: (?:have|let|send|put|allow))? (?:one|a single|1|a lone)")
_ONE = (_LIMIT + r"(?: of (?:the|our|your) (?:two )?" + _ROBOT_NOUN + r"| " + _ROBOT_NOUN + r"(?: (?:only|alone|max|maximum|at most|tops))?)|"
        r"(?:one|a single|1|a lone) " + _ROBOT_NOUN + r" (?:only|alone|max|maximum|at most|tops)|(?:one|a single|1|a lone) " + _ROBOT_NOUN + r"(?= at a time| per )")
#: one robot said as a capacity number: "occupancy max 1", "cap 1 robot per POI", "capacity: one"
_CAP_ONE = (r"(?:(?:max(?:imum)?|max\.) )?(?:occupancy|capacity|cap|limit)(?: (?:limit|cap|max(?:imum)?|max\.))?(?: per (?:poi|point|place|site|location))?(?: (?:is|of|at|=|:|set to|limited to|capped at))? (?:max(?:imum)? |max\. )?(?:1|one)"
            r"(?: " + _ROBOT_NOUN + r")?|capped at (?:1|one)(?: " + _ROBOT_NOUN + r")?|max(?:imum)? (?:1|one) " + _ROBOT_NOUN + r"|(?:1|one) " + _ROBOT_NOUN + r" max(?:imum)?")
_CAP_LABEL = (r"(?:max(?:imum)? )?(?:(?:poi|point|place|site|location) )?(?:occupancy|capacity)(?: (?:limit|cap|max(?:imum)?))?(?: per (?:poi|point|place|site|location))?|"
              r"(?:occupancy |capacity )?(?:limit|cap)")
#: work and its words, never an occupant of a place ("one scan per POI at a time")
_WORK_NOUN = (r"(?:" + "|".join(re.escape(w) for t in SENSE_MODIFIERS.values() for w in t) + "|" + alternation(inspect_noun_forms())
              + r"|task|job|work|check|pass|look|visit|step|thing|image|picture|photo|scan|reading)s?\b")
#: a place said as a label, and one robot said alone after it ("Each POI: single robot")
_PLACE_LABEL = r"(?:(?:each|every|any|a|per|all)\s+)?(?:pois?|points?(?: of interest)?|places?|sites?|locations?)"
_ONE_ROBOT = r"(?:a |one )?(?:single|one|1|a single) " + _ROBOT_NOUN + r"(?: (?:only|max|maximum|at most|tops))?"
#: why a rule is said: a tight place or safety goes with the one-robot rule, room to spare with leave
#: to share ("for space reasons", "the points are tight", "there is plenty of room at each point")
_TIGHT = (r"for (?:space|safety|practical|physical|capacity|collision) reasons|for reasons of (?:space|safety)|for safety(?: reasons)?|to be safe|"
          # what stands at a place would suffer: "they are delicate", "for the protection of the objects"
          r"(?:the (?:objects?|items?|exhibits?|things|pieces?) )?(?:is|are|'s|it's|they're|'re) (?:so |very |quite |too |rather |really |a bit )?(?:delicate|fragile|breakable)|"
          r"for (?:the )?(?:protection|safety) of (?:the )?(?:objects?|items?|exhibits?|pieces?|things|equipment)|to protect (?:the )?(?:objects?|items?|exhibits?|pieces?|things)|"
          r"for (?:collision|crash) (?:avoidance|prevention|safety)|(?:tight|narrow|cramped|confined|limited|small) (?:space|spaces|spot|fit|quarters|areas?|room)|"
          r"to avoid (?:collisions?|crashes|interference|bumping)|(?:there is |there's )?(?:not enough|too little|limited|little|no) (?:room|space)|"
          r"(?:is|are|'s|it's|that's|they're|'re) (?:so |very |quite |too |pretty |rather |really |a bit |a little |kind of )?(?:small|tight|narrow|cramped|confined|tiny)")
_ROOMY = (r"(?:there is |there's |there are |with )?(?:plenty of|enough|lots of|ample|a lot of|loads of) (?:room|space)|"
          # nothing there to suffer: "it is not fragile", "they're sturdy"
          r"(?:the (?:objects?|items?|exhibits?|things|pieces?) )?(?:(?:is|are|'s|it's|they're|'re) (?:not|n't) |(?:isn't|aren't) )(?:very |particularly |so |too |that |at all )?(?:delicate|fragile|breakable)(?: at all)?|"
          r"(?:is|are|'s|it's|they're|'re) (?:quite |very |pretty |really )?(?:sturdy|robust|tough)|"
          # sharing for speed: "it'll save time", "if it's faster"
          r"(?:it|that|this|it'll|that'll|which)?\s*(?:will |would |'ll |'d |can |could )?(?:save|saves|saving) (?:us )?(?:some |a lot of |lots of |a bit of )?time|"
          r"(?:if )?(?:it's|it is|that's|that is|it'd be|it would be|it will be|it'll be) (?:faster|quicker)|"
          r"(?:is|are|'s|it's|they're|'re) (?:so |very |quite |pretty |rather |really )?(?:big|large|spacious|roomy|wide|big enough|large enough|wide enough)|"
          r"(?:it's|it is|this is|that's|that is) (?:a |an )?(?:(?:very|really|pretty|quite) )?(?:big|large|huge|spacious|roomy|wide|open) (?:room|space|area|hall|site|floor|place)|"
          # harm denied: "as there is no interference between the sensors"
          r"(?:there is |there's |there will be |there'd be |with )?no (?:risk of )?(?:interference|collisions?|crashes|clashes)(?: (?:between|among) (?:the )?(?:sensors|cameras|robots|two|them))?")
#: harm that co-presence would do: said with it ("they would block each other's view if they were at a
#: point together", "if they both go in at once they'll collide") it is the one-robot rule
_HARM = (r"(?:(?:will|would|could|might|may|can|'ll|'d)\s+)?(?:(?:risk|be at risk of)\s+)?(?:(?:nearly|almost)\s+)?(?:collid(?:e|es|ed|ing)|"
         # co-presence said to be awkward or bad: "it would be frightfully awkward if both ended up at one POI"
         r"be (?:\w+ly |rather |quite |very |so |a bit )?(?:awkward|bad|unfortunate|inconvenient|a nuisance|a pain|a mess|a disaster|trouble|unwise)|crash(?:es|ed|ing)?|bump(?:s|ed|ing)? into (?:each other|one another)|"
         r"get in (?:each other|one another) 's way|"
         r"get in the way|interfer(?:e|es|ed|ing)(?: with (?:each other|one another))?|knock(?:s|ed|ing)? (?:each other|one another|it|things|something|the \S+) (?:over|off)|"
         r"block(?:s|ed)? (?:each other|one another)(?: 's)?(?: (?:view|views|sight|line of sight|cameras?|sensors?|path))?)")
#: "stay apart", "keep them separate": apart in space, which says the one-robot rule only when a
#: clause glosses it ("should stay apart: never at the same POI at the same time")
_APART = r"apart(?! from)|separate|separated|away from each other|clear of each other|out of (?:each other|one another) ?'s way"
#: co-presence that needs no place said: the words name occupying a place ("double occupancy")
_PRESENCE = (r"concurrency|simultaneity|(?:simultaneous|concurrent|joint|shared|multiple|parallel|overlapping|double|two-robot) (?:occupancy|occupation|presence|visits?|stays?|access|use)|"
             r"co-?locations?|colocations?|co-?located|colocated|co-?locating|co-?presence|co-?occupancy|co-?occupation|double[- ]occupancy|side[- ]by[- ]side|"
             r"(?:next to|beside|alongside|near|close to|close by|nearby) (?:each other|one another)|shoulder to shoulder")
#: co-presence said by a verb or noun of its own ("share", "overlap", "double up")
_SHARE = (r"shar(?:e|es|ed|ing)|overlap(?:s|ped|ping)?|coincid(?:e|es|ed|ing)|crowd(?:s|ed|ing)?|crowdin'?|doubl(?:e|es|ed|ing) up|stack(?:s|ed|ing)?|"
          r"bunch(?:es|ed|ing)? up|cluster(?:s|ed|ing)?|pil(?:e|es|ed|ing) up|cram(?:s|med|ming)?|squeez(?:e|es|ed|ing)")
#: "two robots at one POI": co-presence said by the number of robots at one place (the place word
#: is left to be read as a place)
#: "no POI ever has both robots on it": a place said to hold several robots
_HOLDS_TWO = (r"(?:has|have|had|holds?|hosts?|sees?|gets?|takes?|fits?|accommodates?|houses?) (?:both|two|2|multiple|several|more than one|any two)"
              r"(?: of the| of our)? (?:robots?|agents?|units?|bots?|machines?|spots?|dogs?|drones?|assets?|of them)|"
              # "the area cannot accommodate two": a room's capacity, the robots understood
              r"(?:fit|fits|accommodate|accommodates|hold|holds|host|hosts|take|takes) (?:two|2|more than one|both)(?= *$| at | simultaneously| together| ,)")
_TWO_AT_ONE = (r"(?:two|both|multiple|several|more than one|any two)(?: of the| of our)? (?:robots?|agents?|units?|bots?|machines?|spots?|dogs?|drones?|assets?|pieces|of them)"
               r"(?: (?:may|can|could|are|be|being|is|ever|to be))? (?:at|in|on|inside) (?:the same|same|one|a single|one and the same)")
#: co-presence said only by time or sameness: read only with robots and a place said
_AT_ONCE = r"(?:at|in) (?:the )?same (?:time|moment|instant)|simultaneously|concurrently|at once|in parallel|at one and the same time|simultaneous|concurrent"
_TOGETHER = r"together|same"

_TIME = (r"at (?:a|one|any|any one|any given|a given|all|the) (?:time|times|moment|point(?! of interest))|at all times|all the time|ever|always|at any point in time|"
         r"at any stage|during (?:the|their) (?:inspections?|work|visits?)")
_PLACE = (r"(?:(?:the|a|an|each|every|any|all|both|that|this|either|any single|any one|a given|the two|any of the|all of the|all the)\s+)?"
          r"(?:(?:single|given|inspection)\s+)?(?:(?:(?:point-of-interest|poi|inspection|taped-off|marked|fenced|fenced-off|painted|floor|work|working|standing)\s+)?(?:areas?|zones?|cells?|squares?|boxes?|bays?|circles?|marks?)|points? of interests?|point-of-interests?|pois?|points?|locations?|places?|sites?|targets?|rooms?)"
          r"(?:\s+(?:\d+|one|two))?|per-(?:pois?|points?|places?|locations?|sites?)|[a-z]+_\d+|there|it")
#: a robot named by its sense or instrument: "the IR cam", "the RGB dog", "the thermal one"
#: (which robot does not matter to the frame: "the camera robot" is a robot at a place, whichever it is)
_INSTRUMENT = "camera|photo|picture|imaging|image|video|sensor"
_SENSED_ROBOT = (r"(?:(?:the|a|an|our|its)\s+)?(?:" + "|".join(re.escape(w) for t in SENSE_MODIFIERS.values() for w in t) + "|" + _INSTRUMENT + r")"
                 r"(?:[-\s/]+(?:" + "|".join(re.escape(w) for t in SENSE_MODIFIERS.values() for w in t) + r"))*"
                 r"[-\s]+(?:cams?|cameras?|robots?|spots?|dogs?|ones|one|units?|bots?|sensors?)")
_ROBOT = (r"(?:(?:the|our|both|the two|two|2|all|several|multiple|any two|both of the|both our|one|a|any|each|every|whichever|whatever)\s+)?"
          r"(?:robots?|agents?|units?|bots?|machines?|spots?|dogs?|drones?|assets?|platforms?|vehicles?)|each other|one another|both of them|the two|the pair|they're|they'll|they'd|they|them|both|two")
_NEG = (r"no|not|never|don't|dont|do not|doesn't|does not|isn't|aren't|wasn't|weren't|mustn't|must not|shouldn't|should not|cannot|can't|may not|won't|will not|"
        r"avoid|avoids|avoiding|avoidance of|prevent|preventing|prevention of|without|none of|none|neither|nor|at no (?:time|point)|forbid|refrain from")
_PERMIT = (r"may|can|could|allowed|allow|allows|permitted|permit|permits|acceptable|fine|ok|okay|alright|all right|free to|welcome to|"
           r"(?:is|are|'s) (?:fine|ok|okay|alright|allowed|permitted|acceptable)")
#: words that carry nothing in a clause of this frame: articles, prepositions, auxiliaries, lead-ins,
#: and the robots' coming and going ("whichever robot reaches a POI second waits ...")
_ALONG = frozenset(_split("""
a an the of at on in to by for with from into is are be been being was were 's it's that's this that these those its their whatsoever
and or but so also please just strictly simply really at all there here if when whenever while once as long whether
me us to me for me by me with me
max maximum tops whichever whoever reaches reach arrives arrive gets get comes come enters enter first second later other another next
each every all any same one let lets letting have having make making sure ensure ensuring keep keeping kept put allowing want wants
should must shall will would need needs needed required necessary do does work works working operate operating stand
standing stay staying present note rule safety important constraint ever access use visit visits occupy occupies occupied occupying
occupancy occupation presence about today now totally absolutely perfectly completely entirely fully quite
modeled modelled treated considered regarded seen defined represented resource resources server servers go goes going in space room around near by
has already there's require requires requiring we i you us accommodate accommodates accommodated fit fits host hosts usual standard customary normal including even
yes SITE attend attends attended visited landing land lands i.e ie e.g namely meaning between under stand stands stood sit sits sat sitting applies apply holds per treat treats model models enter enters entered entering
"""))


#: the words a leave said of co-presence alone may hold besides it ("being together is totally fine")
_BARE = frozenset(_split("is are be being also so just totally perfectly absolutely quite and ,"))


def _tag(s: str, pattern: str, tag: str) -> str:
    return re.sub(r"\s+", " ", re.sub(r"(?<![\w'-])(?:" + pattern + r")(?![\w'-])", f" {tag} ", s))


def _tags(text: str, robot_names: tuple[str, ...]) -> list[str]:
    """The clause with the frame's words replaced by their tags (RULE, PRESENCE, SHARE, TOGETHER,
    NEG, PERM, NOTREQ, PLACE, ROBOT, TIME); the other words are left as they are."""
    s = " " + text + " "
    s = _tag(s, _PERMIT_UNITS, "PERM")
    # "no need to worry about them being at the same POI": the care about co-presence put aside is leave
    s = _tag(s, r"(?:don't|do not|no need to|needn't|need not|never mind|not to) (?:worry(?:ing)?|bother(?:ing)?|fuss(?:ing)?) (?:about|with|over)", "PERM")
    s = _tag(s, r"(?:i'm|i am|we're|we are|they're|they are) (?:fine|ok|okay|alright|happy|good|comfortable) with", "PERM")  # "I'm fine with them sharing"
    s = _tag(s, r"(?:i'd|we'd|i would|we would) rather not|(?:is|are) (?:one )?too many", "NEG")  # "we'd rather not have two robots at a POI"
    # "I would prefer the robots not to share a POI": the speaker's wish takes the polarity of what is
    # wished (a wish to share gives no leave: "I'd prefer they share" is left unread)
    s = _tag(s, r"(?:i'd|we'd|i would|we would|i|we) (?:much |really |strongly )?prefer(?: (?:it|that))?(?: if)?", "")
    s = _tag(s, _FORBID_UNITS, "NEG")
    # "if they like": leave to do what was said
    s = _tag(s, r"(?:if|whenever|as) (?:they|you|it) (?:like|likes|want|wants|wish|please|pleases)", "PERM")
    # "nothing herein restricts sharing": what would forbid it denied, which is leave
    s = _tag(s, r"nothing (?:herein |here |in this \w+ )?(?:restricts|prevents|forbids|prohibits|limits|stops|rules out)", "PERM")
    s = _tag(s, r"notwithstanding (?:anything|any other \w+)(?: (?:herein|here|in this \w+|to the contrary|else))*|end(?:s|ed|ing)? up", "")
    # "nobody shares a spot": no robot does it
    s = _tag(s, r"nobody|no-one|no one(?! (?:of|robot|unit|dog|spot|bot|asset|platform|at a time|per)\b)", "NEG ROBOT")
    # "..., so do avoid that": the co-presence said before it, avoided
    s = _tag(s, r"(?:so |and )?(?:do |please )?(?:avoid|prevent) (?:that|this|it)(?: please)?", "AVOID")
    s = _tag(s, _NOT_REQUIRED, "NOTREQ")
    # "may not": a prohibition or only a possibility; with the rule ("they may not take turns") unclear
    s = _tag(s, r"(?:may|might) not", "MAYNOT")
    for name in robot_names:
        s = _tag(s, name, "ROBOT")
    s = _tag(s, r"(?:the|one|our|my) reason (?:for (?:this|that|it|the rule) )?is(?: that)?|(?:this|that) is because|(?:which is|that's) because", "because")
    # the speaker's place and insistence: "my garage is tiny", "I have to insist that", "there's a rule that"
    s = _tag(s, r"(?:my|our|the|this|that) (?:garage|workshop|shed|lab|hall|room|space|yard|basement|house|flat|apartment|office|site|venue|test area|arena)", "SITE")
    s = _tag(s, r"(?:(?:i|we) (?:have to |must |need to |'d like to |would like to |really )?)?insist(?: on it)?(?: that)?|(?:tak(?:e|es|ing)|tak(?:e|es|ing) great) care(?: that| to)?|(?:(?:there's|there is|we have) (?:a|the) |the |a )rule (?:is )?that", "")
    s = _tag(s, r"from a (?:safety|practical) (?:standpoint|point of view|perspective)", "TIGHT")
    s = _tag(s, _PAST + r"|(?:for )?(?:this|that) (?:time|run|trial|session|mission|test)|for (?:now|today|the day)|today|tonight", "")
    s = _tag(s, r"in (?:our|my|the|their) (?:lab|model|setup|set-up|simulation|formulation|system|planner|world)", "")
    s = re.sub(r"(?<![\w'-])(?:poi|point|place|location|site)-(occupancy|capacity)\b", r"PLACE \1", s)  # "the point-occupancy limit"
    s = _tag(s, _RULE_WORD, "RULE")
    # a place likened to what holds one at a time: "treat each POI like a single-aircraft stand"
    s = _tag(s, r"(?:treat|treats|think of|regard|consider)( (?:the |each |every |a |any )?(?:pois?|points?|places?|sites?|locations?|spots?|marks?)) (?:like|as) (?:a |an )?single-[a-z]+(?: [a-z]+)?", r"\1 RULE")
    # "single-unit occupancy": the occupancy of one robot, said by a compound
    s = _tag(s, r"single-(?:unit|robot|agent|machine|dog|spot|vehicle) (?:occupancy|occupation|use|access)", "RULE")
    # "keep the dogs off each other's marks": each robot's place kept from the other
    s = _tag(s, r"(?:keep|keeps|keeping|kept|stay|stays|staying) (?:(?:the|both|our|the two) (?:robots|dogs|spots|units|machines) |them |they )?off (?:each other|one another) ?'s "
                r"(?:marks?|spots?|places?|pois?|points?|squares?|sites?|locations?|turf|patch(?:es)?)", "ROBOT APART PLACE")
    # "go where the other one is working": a place said by the other robot at it
    s = _tag(s, r"(?:go|goes|be|enter|enters|come|comes|step|steps) (?:to )?where (?:the other|the first|another)(?: one| robot| dog| spot)? (?:is|'s)(?: (?:working|busy|inspecting|at work|still))?", "go PLACE TOGETHER ROBOT")
    # "landing on the one spot together": "the one" place is the same place
    s = _tag(s, r"(?:at|on|in|to) the one (?:spot|place|point|poi|site|location|mark)s?", "at TOGETHER PLACE")
    s = _tag(s, r"(?:follow|obey|respect|observe|enforce|apply|keep to|stick to)(?:s|ing|ed)?(?= (?:the |a |our |this |that )?RULE)", "")  # "follow the one-robot rule"
    s = _tag(s, r"something (?:about|to do with)", "because")  # "..., something about the cameras interfering": a reason, hedged
    s = _tag(s, _LIFTED, "NOTREQ")
    # "skip the single-server constraint", "drop the rule": the rule not asked for
    s = _tag(s, r"(?:skip|drop|ignore|lift|waive|remove|relax|disable|forget(?: about)?|turn off|switch off)(?= (?:the |that |this |any )?RULE)", "NOTREQ")
    s = _tag(s, r"(?:have|has|had) (?:a|this) (?:way|habit|tendency) of", "")  # "they have a way of colliding": a habit of harm
    s = _tag(s, _HARM, "HARM")
    s = _tag(s, r"(?:(?:only\s+)?(?:big|large|wide|roomy|spacious) enough|(?:only\s+)?(?:room|space) enough) for (?:only |just )?(?:one|a single|1)(?: of (?:them|the robots|the two))?"
           r"(?: (?:robot|dog|spot|unit))?", "ONE")
    # "the POIs are big enough for both robots", "there isn't room for two at a POI": a place's room for
    # two is leave to share, and denied it is the rule
    s = _tag(s, r"(?:(?:big|large|wide|roomy|spacious) enough|(?:room|space)(?: enough)?) (?:for|to (?:fit|hold|take|host)) (?:both|two|2|more than one|several)"
               r"(?: of (?:them|the robots|the two))?(?: " + _ROBOT_NOUN + r")?|"
               # "both robots fit at a POI", "two dogs can fit in a POI"
               r"(?:both|two|2)(?: of them| " + _ROBOT_NOUN + r")? (?:(?:can|could|will|would) )?fit(?= (?:at|in|on|into|inside) )", "PERM SHARE")
    s = _tag(s, r"(?:there is|there's|there will be) (?:room|space)(?: enough)?(?= *$| ,)", "ROOMY")  # "..., there's space"
    s = _tag(s, _TIGHT, "TIGHT")
    s = _tag(s, _ROOMY, "ROOMY")
    s = _tag(s, _NO_RULE, "NEG RULE")
    s = _tag(s, _CAP_ONE, "ONE")
    s = _tag(s, _ONE, "ONE")
    for rx in _RULE:
        s = _tag(s, rx, "RULE")
    # "may only enter a POI once the other has left": the modal with "only" restricts to the rule, it gives no leave
    s = _tag(s, r"(?:(?:may|can|could|should|must|is to|are to) )?only(?= \w+(?: \w+){0,3} RULE)", "")
    s = _tag(s, _SENSED_ROBOT, "ROBOT")
    # "never both cameras at the same POI": each robot carries one, so the cameras together are the robots
    s = _tag(s, r"(?:both|the two|two|2|both of the|the|our|the|either|neither) (?:cameras|cams|sensors|instruments|sensor platforms)", "ROBOT")
    s = _tag(s, _APART, "APART")
    s = _tag(s, _PRESENCE, "PRESENCE")
    s = _tag(s, _AT_ONCE, "TOGETHER")
    s = _tag(s, _TWO_AT_ONE, "SHARE")
    s = _tag(s, r"(?<=SHARE )spots?", "PLACE")  # "both dogs on one spot": the place after the number of robots at it
    s = _tag(s, r"(?:shareable|sharable|co-?locatable)", "PERM SHARE")  # "POIs are (not) shareable": the leave in the adjective
    # "two at a POI is fine": the robots understood in the number before a place
    s = _tag(s, r"(?:two|both)(?= (?:at|in|on) (?:a|one|the same|same|a single) (?:poi|point|place|site|location|spot)s?(?![\w'-]))", "SHARE")
    # "one per POI at a time": one with a time is one robot (not "one per POI", which may count work)
    s = _tag(s, r"(?:only )?(?:one|1)(?= per \S+ (?:at (?:a|any|one|any one|any given) (?:time|moment)|at once|simultaneously|concurrently))", "ONE")
    # "one visitor per site at a time": whatever the occupant is called, one of it per place at a time is
    # the rule (never work: "one photo per POI at a time" counts photos)
    s = _tag(s, r"(?:only )?(?:one|1|a single) (?!" + _WORK_NOUN + r")[a-z]+(?= per (?:pois?|points?(?: of interest)?|places?|sites?|locations?) "
                r"(?:at (?:a|any|one|any one|any given) (?:time|moment)|at once|simultaneously|concurrently))", "ONE")
    # "one at a place": the count of robots said by "one" alone with a place
    s = _tag(s, r"^ (?:only )?(?:one|1)(?= (?:at|in|on) (?:a|each|any|every) (?:poi|point|place|site|location|mark)s? *$)", "ONE")
    s = _tag(s, r"occup(?:y|ies|ied|ying)(?= (?:the )?same )", "SHARE")  # "never occupying the same POI": co-presence by its verb
    s = _tag(s, _HOLDS_TWO, "SHARE ROBOT")
    # "they don't overlap at a point": a point said with an article is a place ("at any point" stays a time)
    s = _tag(s, r"(?:at|on|in) a point(?! of interest| in time)", "at PLACE")
    s = _tag(s, _TIME, "TIME")
    # "at the same spot", "at a given spot": a spot said as where a robot is is a place, not a Spot
    s = _tag(s, r"(?:at|on|in|to) (?:the )?same spots?", "at TOGETHER PLACE")
    s = _tag(s, r"(?:at|on|in|to) (?:a|each|any|one|a given|any given|every|that|this|the) spots?", "at PLACE")
    # "nobody shares a spot": what is shared is a place, not a Spot
    s = _tag(s, r"(share|shares|shared|sharing) (?:a|the|one|any|each|their|that|the same|same) spots?", r"\1 PLACE")
    # "occupied by more than one robot": co-presence said by the number of occupants
    s = _tag(s, r"(?:occupied|used|held|taken|visited|shared) by more than one " + _ROBOT_NOUN, "SHARE ROBOT")
    # "both robots may approach the bucket together": a robot approaches a place (the place word
    # another reader takes)
    s = _tag(s, r"approach(?:es|ed|ing)?", "PLACE")
    # "never together on one": the place said by "one" after the robots together
    s = _tag(s, r"(?<=together )(?:on|at|in) one(?= *$| ,)", "at PLACE")
    s = _tag(s, _PLACE, "PLACE")
    s = _tag(s, _ROBOT, "ROBOT")
    # "the former must never be at a POI while the latter is there": the robots listed before (which
    # is which does not matter to the rule; said of places, the clause holds no co-presence)
    s = _tag(s, r"the (?:former|latter)", "ROBOT")
    # "never at a POI while Spot-RGB is there", "a POI that the other robot occupies": a robot at a
    # place with another robot said there is co-presence, whichever robots are named
    # (not "if" or "when": "if one robot is already at a POI, the other waits" is a rule's condition)
    for conj in ("while", "whilst", "as long as"):
        s = _tag(s, conj + r" ROBOT (?:is|'s|are|remains|stays)(?: still| already)? (?:(?:at|in|on|inside|working at|working in|working) )?(?:PLACE|present|inside)",
                 conj + " TOGETHER ROBOT")
    s = _tag(s, r"PLACE (?:that|which|where) ROBOT (?:(?:already|currently|still) )?(?:occupies|is occupying|is using|uses|is (?:at|in|on|inside)(?: PLACE)?|is)", "PLACE TOGETHER ROBOT")
    s = _tag(s, r"PLACE (?:(?:already|currently|still) )?(?:occupied|held|taken|in use) by ROBOT", "PLACE TOGETHER ROBOT")
    # "keep the robots from sharing", "stop them from overlapping": a negation of what follows
    s = _tag(s, r"(?:keep|keeps|keeping|kept|stop|stops|stopping|prevent|prevents|preventing|discourage|bar) (?:ROBOT )?from", "NEG ROBOT")
    s = _tag(s, r"(?:bunch(?:es|ed|ing)?|pil(?:e|es|ed|ing)|doubl(?:e|es|ed|ing)) ROBOT up", "SHARE ROBOT")  # "bunch the dogs up"
    s = _tag(s, _SHARE, "SHARE")
    # "never occupying it at the same time": a place held at once by the robots is co-presence by its verb
    s = _tag(s, r"occup(?:y|ies|ied|ying)(?= (?:at )?PLACE TOGETHER)", "SHARE")
    s = _tag(s, _TOGETHER, "TOGETHER")
    s = _tag(s, _NEG, "NEG")
    s = _tag(s, _PERMIT, "PERM")
    s = _tag(s, r"let|lets|letting", "LET")  # leave to share ("let the robots share"), not to take turns
    return s.split()


def concept(text: str, robot_names: tuple[str, ...]) -> bool:
    """Does the clause name the rule or co-presence?"""
    return bool({"RULE", "ONE", "PRESENCE", "SHARE", "TOGETHER"} & set(_tags(text, robot_names)))


def apart(text: str, robot_names: tuple[str, ...] = ()) -> bool:
    """Is the clause wholly "the robots stay apart" (read only with the gloss said next to it)?"""
    tags = _tags(text, robot_names)
    return "APART" in tags and all(t in _ALONG or t in ("APART", "ROBOT", "PLACE", "TIME") for t in tags)


def _runs_on(text: str, robot_names: tuple[str, ...]) -> bool:
    """Is the clause a polarity or a condition that a clause of the frame next to it runs on to
    ("...: not allowed", "if one robot is there, ...")? A list of places is not."""
    if re.fullmatch(r"(?:ok|okay|alright|all right|right|yes|agreed)", text):
        return False  # "Keep the robots from doubling up, ok?": a tag question, not leave
    if re.fullmatch(r"(?:max|maximum|at most|tops|only|max \.)", text):
        return True  # "One robot per POI, max": the bound of the number said before
    tags = _tags(text, robot_names)
    if {"if", "when", "whenever", "while", "once"} & set(tags) or not tags or tags == ["AVOID"]:
        return True  # (no tags: a lead-in that holds nothing, "Notwithstanding anything herein, ...")
    # ("the RGB dog isn't needed, and robots may share a POI": a clause with a subject of its own says
    # its own thing; a polarity that runs on is said alone: "not allowed", "that's fine")
    alone = len(text.split()) <= 3 or re.match(r"(?:not|never|no|isn't|is not|that's|that is|this is|it's|it is|which is)\b", text) is not None
    return alone and bool({"NEG", "PERM", "NOTREQ"} & set(tags))


def clause_verdict(text: str, robot_names: tuple[str, ...] = ()) -> str | None:
    """"exclusive" (one robot per place at a time), "permitted" (robots may share a place), or
    None when the clause is not wholly a statement of this frame."""
    tags = _tags(text, robot_names)
    if any(t not in _ALONG and not t.isupper() and t not in ",;:-–—" for t in tags):
        return None  # a word of something else: the clause is left to the other readers
    verdict = _polarity(tags)
    if verdict == "exclusive" and "ONE" in tags and not {"PLACE", "TIME", "TOGETHER", "PRESENCE", "SHARE", "RULE"} & set(tags) \
            and not re.search(r"\b(?:occupancy|occupied|capacity|cap|limit|per|fits?|room|space|enough)\b", text):
        return None  # "Only one robot.": how many robots to use, not one robot per place (said of no place or time)
    harmless = "HARM" in tags and "NEG" in tags and verdict == "permitted"  # "they won't collide if they share"
    if ("TIGHT" in tags and verdict != "exclusive") or ("ROOMY" in tags and verdict != "permitted") or (
            "HARM" in tags and verdict != "exclusive" and not harmless):
        return None  # "the POIs are tight, they can share": the reason contradicts the rule
    return verdict


def _polarity(tags: list[str]) -> str | None:
    # "it would be awkward if ..., so avoid that": the avoidance says the harm again; said alone of
    # co-presence it is its negation
    tags = [t for t in tags if t != "AVOID"] if "HARM" in tags else ["NEG" if t == "AVOID" else t for t in tags]
    n = {t: tags.count(t) for t in ("RULE", "ONE", "PRESENCE", "SHARE", "TOGETHER", "NEG", "PERM", "NOTREQ", "PLACE", "ROBOT")}
    if n["ONE"]:
        # "only one robot may be at a POI at a time", "the occupation of a point by one robot only"
        return "exclusive" if not (n["NEG"] or n["NOTREQ"] or n["SHARE"] or n["PRESENCE"]) else None
    if n["RULE"]:
        if n["PRESENCE"] and not re.search(r"RULE (?:PLACE )?(?:ROBOT )?(?:PRESENCE|SHARE)", " ".join(tags)):
            return None  # the rule and co-presence side by side, not "a restriction on sharing": unclear
        if "NEG" in tags[tags.index("RULE"):]:
            return None  # a negation after the rule is not of the rule ("take turns, never ...")
        if "MAYNOT" in tags:
            return None
        neg = n["NEG"] + n["NOTREQ"]
        if neg == 1:
            return "permitted"  # "no need to wait for each other", "no restriction on sharing"
        if neg == 0 and not n["PERM"]:
            return "exclusive"  # "exclusive access", "the other waits"
        return None
    if "APART" in tags and n["PLACE"] and not (n["PERM"] or n["SHARE"] or n["PRESENCE"] or n["TOGETHER"] or "MAYNOT" in tags):
        # "keep out of each other's way at the POIs": apart at a place is the rule; not needed, leave
        neg = n["NEG"] + n["NOTREQ"]
        return "exclusive" if neg == 0 else "permitted" if neg == 1 else None
    tags = ["NEG" if t == "MAYNOT" else t for t in tags]  # "two robots may not share a POI": forbidden
    n["NEG"] = tags.count("NEG")
    if n["NOTREQ"] or n["NEG"] > 1:
        return None
    strong = n["PRESENCE"] or n["SHARE"]
    if "HARM" in tags:
        # "they would block each other's view if they were at a point together": co-presence said
        # to do harm is the one-robot rule; harm denied of sharing is leave to share
        if not (strong or (n["TOGETHER"] and n["ROBOT"])) or n["NOTREQ"]:
            return None
        if n["NEG"] == 1 and strong and not n["PERM"]:
            return "permitted"  # "the robots won't collide if they share a POI": no harm in sharing
        return "exclusive" if not (n["NEG"] or n["PERM"] or "LET" in tags) else None
    if not strong and n["TOGETHER"] and n["PERM"] and not n["NEG"] and {t for t in tags if t.isupper()} <= {"TOGETHER", "PERM", "ROBOT"} \
            and {t for t in tags if not t.isupper()} <= _BARE:
        return "permitted"  # "together is fine", "both dogs together is ok": leave said of co-presence alone (not "they can work in parallel")
    # ("never together on one": the robots understood in being together, denied at a place)
    if not strong and not (n["TOGETHER"] and n["PLACE"] and (n["ROBOT"] or (n["NEG"] == 1 and not n["PERM"]))):
        return None
    if n["NEG"] == 1:
        # co-presence forbidden: the one-robot rule, when it is said of a place (sharing or
        # overlap alone may be of time or of data)
        return "exclusive" if n["PLACE"] or n["PRESENCE"] else None
    return "permitted" if n["PERM"] or "LET" in tags else None


def reason(text: str, robot_names: tuple[str, ...] = ()) -> str | None:
    """The verdict a clause that only gives a reason goes with ("the points are tight" the
    one-robot rule, "there is plenty of room" leave to share), or None."""
    tags = _tags(text, robot_names)
    if any(t not in _ALONG and t not in ("TIGHT", "ROOMY", "HARM", "PLACE", "ROBOT", "TIME", "PRESENCE", "SHARE", "because", "since", "as", "given",
                                         "run", "runs", "always", "usually", "often", "normally",
                                                    "otherwise", "or", "else") for t in tags):
        return None
    kinds = {"TIGHT": "exclusive", "HARM": "exclusive", "ROOMY": "permitted"}
    said = {kinds[t] for t in tags if t in kinds}
    if not said and {"PRESENCE", "SHARE"} & set(tags) and "NEG" not in tags:
        said = {"permitted"}  # "in our lab they run shoulder to shoulder all the time": co-presence as habit, a reason for leave
    return said.pop() if len(said) == 1 else None


#: a reason that says the rule again: "because our risk assessment assumes a single machine per cell"
_ONE_PER_PLACE = (r"(?:a single|one|only one|just one|one single|a lone)\s+(?:robot|machine|unit|dog|spot|agent|bot|vehicle|platform)s?\s+"
                  r"(?:per|in each|at each|for each|in any|at any|in a|at a|to a|to each)\s+(?:cell|poi|point|place|site|area|zone|location|square|box|bay|spot|target)s?"
                  r"(?:\s+at (?:a|any|one) (?:time|moment))?")
#: a reason that makes leave to share moot: "since only one of them is involved anyway"
_ONE_AT_ALL = (r"(?:only|just)\s+(?:one|a single)\s+(?:of (?:them|the two|the robots|the dogs|the spots|our robots)|robot|dog|spot|unit|machine)\s+"
               r"(?:is|will be|gets|'s)\s+(?:involved|in use|used|deployed|working|taking part|participating|active|running|on duty|out|going out|in the field)"
               r"(?:\s+(?:anyway|anyhow|here|today|this time|in this run|for this))?")


def restated(text: str) -> tuple[str, tuple[int, int]] | None:
    """The verdict a reason says again and where in `text` it says it ("exclusive" for one robot per
    place, "permitted" for only one robot working at all), or None."""
    for verdict, pattern in (("exclusive", _ONE_PER_PLACE), ("permitted", _ONE_AT_ALL)):
        m = re.search(r"(?<![\w'-])(?:" + pattern + r")(?![\w'-])", text)
        if m is not None:
            return verdict, m.span()
    return None


def leaning(text: str, robot_names: tuple[str, ...] = ()) -> str | None:
    """Which way a clause of the frame said with other words leans: "permitted" when it gives leave or
    lifts the rule, "exclusive" when it names the rule or co-presence without either, else None."""
    verdict = clause_verdict(text, robot_names)
    if verdict is not None:
        return verdict
    tags = set(_tags(text, robot_names))
    leave, neg = tags & {"PERM", "NOTREQ", "LET"}, "NEG" in tags
    if leave and not neg:
        return "permitted" if "ROBOT" in tags else None  # "no need to keep the robots apart"
    if "NOTREQ" in tags:
        return None
    return "exclusive" if concept(text, robot_names) else None  # "never let the Spots share a POI"


def read_exclusivity(words: Words, lo: int, hi: int, robot_names: tuple[str, ...] = ()) -> list[tuple[int, int, str]]:
    """Clauses of words lo..hi-1 that are wholly statements of the exclusivity frame -> (start, end,
    verdict). A clause may run on over one stop to its polarity or its condition ("Concurrent
    occupancy of a POI: not allowed", "if one robot is there, the other waits")."""
    # (a slash with space around it divides the items of a list: "IR + RGB at each / sharing: allowed")
    stops = [i for i in range(lo, hi) if words.tokens[i] in (",", ";", ":", "(", ")", "-", "–", "—") or (
        words.tokens[i] == "/" and 0 < i < len(words) - 1 and words.spans[i - 1][1] < words.spans[i][0] < words.spans[i][1] < words.spans[i + 1][0])]
    clauses = [(a + 1, b) for a, b in zip([lo - 1, *stops], [*stops, hi], strict=True) if a + 1 < b]
    out: list[tuple[int, int, str]] = []
    k = 0
    while k < len(clauses):
        a, b = clauses[k]
        while a < b and words.used[a]:
            a += 1  # "I was told they may not share a POI": the clause after its attribution
        if a == b:
            k += 1
            continue
        if any(words.used[a:b]):
            # "Both dogs on site together is fine": a word another reader took ("on site") carries
            # nothing of the frame; the clause is read from the words left
            rest = " ".join(t for t, used in zip(words.tokens[a:b], words.used[a:b], strict=True) if not used)
            verdict = clause_verdict(rest, robot_names) if rest else None
            if verdict is not None:
                out.append((a, b, verdict))
            k += 1
            continue
        alone = clause_verdict(words.joined(a, b), robot_names)
        if k + 1 < len(clauses) and words.tokens[b] != "(" and not any(words.used[b:clauses[k + 1][1]]):
            a2, b2 = clauses[k + 1]
            # one of the two says no co-presence or rule of its own: its polarity or condition
            first, second = words.joined(a, b), words.joined(a2, b2)
            joined = clause_verdict(words.joined(a, b2), robot_names) if (
                (concept(first, robot_names) and not concept(second, robot_names) and _runs_on(second, robot_names))
                or (concept(second, robot_names) and not concept(first, robot_names) and _runs_on(first, robot_names))
                # "they can work in parallel, including at the same POI": the place said after the leave
                or (alone is None and words.tokens[a2] in ("including", "even"))
                # "Occupancy limit: one robot": the capacity's label, its number after the colon
                or (words.tokens[b] == ":" and re.fullmatch(_CAP_LABEL, first) is not None)) else None
            if joined is None and words.tokens[b] == ":" and re.fullmatch(_PLACE_LABEL, first) and re.fullmatch(_ONE_ROBOT, second):
                joined = "exclusive"  # "Each POI: single robot"
            if joined is not None:
                out.append((a, b2, joined))
                k += 2
                continue
        if alone is None and (verdict := _with_because(words, a, b, robot_names)) is not None:
            out.append((a, b, verdict))  # "don't put them at one POI at once because they'd collide"
        elif alone is not None:
            out.append((a, b, alone))
        else:
            # "Order doesn't matter and they can share": a clause of the frame after a conjunction,
            # the words before it left to the other readers (not when they say the frame themselves:
            # "taking turns so they're never together"; nor a place: "POI 1 and POI 2 with no two robots ...")
            for j in range(a + 1, b - 1):
                if words.tokens[j] not in ("and", "but", "so", "also") or concept(words.joined(a, j), robot_names):
                    continue
                rest = words.joined(j + 1, b)
                first = _tags(rest, robot_names)[0]
                if first.isupper() and first != "PLACE" and (verdict := clause_verdict(rest, robot_names)) is not None:
                    out.append((j, b, verdict))
                    break
        k += 1
    return [_run_on_places(words, clauses, a, b, verdict, robot_names) for a, b, verdict in out]


#: "..., and in point 2 also": the statement before said again of other places
_ALSO = r"(?:and )?(?:(?:in|at|on|for) )?PLACE(?: (?:and|or) PLACE)* (?:also|too|as well)|(?:and )?also (?:(?:in|at|on|for) )?PLACE(?: (?:and|or) PLACE)*"


def _run_on_places(words: Words, clauses: list[tuple[int, int]], a: int, b: int, verdict: str,
                   robot_names: tuple[str, ...]) -> tuple[int, int, str]:
    """A statement read over a..b, run on over the clauses after it that only say it of other places
    ("Two robots together is allowed in point 1, and in point 2 also"), and then over leave said
    again ("..., no problem")."""
    said_again = False
    for a2, b2 in clauses:
        if a2 <= b or any(words.used[a2:b2]):
            continue
        if a2 != b + 1:
            break
        tags = " ".join(_tags(words.joined(a2, b2), robot_names))
        if not said_again and re.fullmatch(_ALSO, tags):
            said_again, b = True, b2
        elif said_again and verdict == "permitted" and re.fullmatch(r"(?:and )?PERM", tags):
            b = b2
        else:
            break
    return a, b, verdict


def _with_because(words: Words, a: int, b: int, robot_names: tuple[str, ...]) -> str | None:
    """The verdict of a clause of the frame with its reason after "because" or "since" and no comma,
    when the reason goes with the verdict ("... at the same time because they might collide")."""
    for j in range(a + 1, b - 1):
        if words.tokens[j] in ("because", "since", "cause", "'cause"):
            verdict = clause_verdict(words.joined(a, j), robot_names)
            return verdict if verdict is not None and reason(words.joined(j, b), robot_names) == verdict else None
    return None
