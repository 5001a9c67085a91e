"""How the robots move relative to each other, besides the words of alternation (lexicon.ALTERNATE):
independence said outright, and either said as a labelled setting ("alternation: yes")."""

from __future__ import annotations

from fleet.language.offline.leapfrog.lexicon import SEG
from fleet.language.offline.leapfrog.spec import Advance
from fleet.language.offline.words import Words

#: the manner as a label: "alternation", "turn taking", "leapfrog", "take turns"
_MANNER = (r"(?:alternat(?:ion|e|ing|es)|turn[- ]?taking|tak(?:e|ing) turns|turns|leap[- ]?frog(?:ging)?|overwatch|bounding overwatch|"
           r"(?:sequential|one at a time|in turns)(?:\s+(?:moves|movement|motion))?)")
_YES = r"(?:yes|y|true|on|required|needed|necessary|mandatory|please|yes please|always)"
_NO = r"(?:no|n|false|off|none|not needed|not required|not necessary|unnecessary|never)"
#: "alternation: yes", "turn-taking = no" (a word of its own: "=" is no word); "no alternation
#: needed" is independence (`independence`), not a setting
SETTING = (r"(?<!\bno )(?<!\bnot )(?<!\bwithout )(?:(?:with\s+)?(?:the\s+)?)" + _MANNER + r"(?:(?:\s*(?::|-|\?)\s*|\s+is\s+)(?:(" + _YES + r")|" + _NO + r")|\s+(?:(yes)|no))"
           r"(?=\s*(?:,|;|\.|/|\(|-|$))")


#: a need denied: "they don't need to", "there's no need for either to", "no reason for them to", "neither has to"
_NEED_NOT = (r"(?:(?:there is|there's|with)\s+)?no\s+(?:need|reason|requirement|call|necessity)\s+(?:for\s+(?:either(?:\s+(?:one|robot|spot|of them))?|them|the robots|the spots|"
             r"the two|both|any of them|one|each(?:\s+(?:one|robot|spot))?)\s+)?to|"
             r"(?:(?:they|the robots|the spots|the two|robots|both|nobody|no robot|none of them|each(?:\s+(?:one|robot|spot))?)\s+)?"
             r"(?:don't|do not|doesn't|does not|needn't|need not|never|won't|will not|shouldn't|should not)(?:\s+(?:need to|have to|has to|needs to))?|"
             # "don't make them take turns": the robots need not, said of whoever would make them
             r"(?:don't|do not|no need to|never)\s+(?:make|have|force|get)\s+(?:them|the robots|the spots|the two|both)(?:\s+to)?|"
             r"neither(?:\s+(?:one|robot|spot|of them))?(?:\s+(?:needs to|need to|has to|have to|must|should|will|is required to))?")
#: what the robots need not do for each other: wait, coordinate, alternate
_WAIT = (r"(?:waits?(?:\s+(?:for|on)\s+(?:each other|one another|the other(?:\s+(?:one|robot|spot))?|them|it))?|"
         r"coordinates?(?:\s+(?:with\s+(?:each other|one another|the other(?:\s+(?:one|robot|spot))?)|their moves))?|synchroni[sz]e|sync(?:\s+up)?|alternate|take turns)")


#: a movement at the same time, denied, its subject, its leave, its verb: "they're not allowed to move simultaneously"
_NOT = (r"(?:never|not|don't|do not|can't|cannot|mustn't|must not|shouldn't|should not|may not|won't|will not|aren't|are not|'re not|no two(?:\s+(?:robots|spots))?|"
        r"at no (?:point|time|stage)(?:\s+(?:should|may|can|will|must|are|do))?)")
_SUBJ = r"(?:they|they're|both(?:\s+(?:robots|spots|of them))?|the robots|the spots|the two(?:\s+(?:robots|spots))?|robots)"
_MAY = r"(?:can|may|could|are free to|free to|are allowed to|allowed to|are permitted to|permitted to|should|will|get to|must|have to|need to|ought to|to)"
_GO = r"(?:move|go|advance|run|travel|drive|proceed|walk|moving|going|advancing|running|be moving|be in motion|be advancing)"
_OBJ = r"(?:both(?:\s+(?:robots|spots|of them))?|them(?:\s+both)?|the robots|the spots|the two)"
#: ... denied after it: "moving at the same time is forbidden", "simultaneous movement is not allowed"
_BANNED = (r"(?:is|are)\s+(?:not allowed|not permitted|forbidden|prohibited|banned|not ok|not okay|not acceptable|unacceptable|out|a no-go|not an option)|"
           r"(?:isn't|aren't)\s+(?:allowed|permitted|ok|okay|acceptable|an option)")
_SIM = r"(?:simultaneously|in parallel|concurrently|(?:at\s+)?the same time|same time|at once)"
#: the manner as a noun or gerund put aside: "don't bother alternating", "skip the turn-taking"
_PUT_ASIDE = (r"(?:don't|do not|no need to)\s+bother(?:\s+with)?|skip(?:ping)?|forget(?:\s+about)?|drop(?:ping)?|never mind|dispense with|do away with|leave out|ignore")
_MANNER_NOUN = r"(?:the\s+)?(?:alternating|alternation|taking turns|turn[- ]taking|leap-?frogging|leap-?frog|waiting(?:\s+for each other)?|coordinating|coordination)"


#: moving at once as a label, the other way round: "simultaneous: yes" rules alternation out
TOGETHER = (r"(?<!\bno )(?<!\bnot )(?<!\bwithout )(?:simultaneous|simultaneity|concurrent|parallel|at the same time|same time)(?:\s+(?:moves|movement|motion|moving))?"
            r"(?:(?:\s*(?::|-|\?)\s*|\s+is\s+)(?:(" + _YES + r")|" + _NO + r")|\s+(?:(yes)|no))(?=\s*(?:,|;|\.|/|\(|-|$))")


def labelled(spec: Advance, w: Words) -> bool:
    """The manner said as a setting of a checklist: "alternation: yes", "turn taking = no",
    "leapfrog - yes"; "yes" asks for alternation, "no" rules it out."""
    found = False
    for a, b, m in w.find(SETTING, free=True):
        if m.group(1) or m.group(2):
            spec.alternate = True
        else:
            spec.independent = True
        w.use(a, b)
        found = True
    # "alternation: maybe", "turn taking: tbd": not settled
    for a, b, _m in w.find(r"(?:" + _MANNER + r"|simultaneous|concurrent|parallel)(?:\s+(?:moves|movement|motion|moving))?(?:\s*(?::|-|\?)\s*|\s+is\s+|\s+)"
                           r"(?:maybe|perhaps|possibly|probably|tbd|tbc|unsure|not sure|unknown|undecided|up to you|your call)(?=\s*(?:,|;|\.|/|\(|-|$))", free=True):
        spec.unread.append((w.source(a, b), "alternate or not?"))
        w.use(a, b)
        found = True
    for a, b, m in w.find(TOGETHER, free=True):
        if m.group(1) or m.group(2):
            spec.independent = True
        else:
            spec.alternate = True
        w.use(a, b)
        found = True
    return found


def independence(spec: Advance, w: Words) -> bool:
    """"no alternation", "independently (of each other)", "without waiting for the other", "they
    don't need to wait for one another": each robot's legs a chain of their own, said outright."""
    found = False
    for a, b, _m in w.find(r"(?:with\s+)?(?:no|without(?:\s+any)?|not)\s+(?:alternat\w*|taking turns|turn[- ]taking|leap-?frog\w*|coordination|coordinating|synchroni[sz]\w*|waiting)"
                           r"(?:\s+(?:(?:(?:is|are)\s+)?(?:needed|required|necessary|wanted|expected)|between them|(?:for|on) (?:each other|one another|the other(?:\s+one|\s+robot)?)))?|"
                           # "each robot simply completes its own segments in sequence": each chain its own
                           r"(?:each|every|either)(?:\s+(?:robot|spot|one|of them))?\s+(?:simply\s+|just\s+|only\s+)?(?:completes?|does|runs?|makes?|takes?|works? through|goes through|moves? through|follows?|covers?)\s+"
                           r"(?:its|their|his|her)\s+own\s+(?:" + SEG + r")(?:\s+(?:in sequence|in order|one after another|one after the other|sequentially|in turn))?|"
                           r"independent(?:ly)?(?:\s+(?:of\s+(?:each other|one another|the other(?:\s+one)?)))?|(?:in\s+)?(?:an?\s+)?independent(?:\s+(?:advance|fashion|manner))?|"
                           r"(?:without|with no)\s+(?:any\s+)?(?:waiting|coordination)(?:\s+(?:for|on|between|with)\s+(?:each other|one another|the other(?:\s+one|\s+robot)?|them))?|"
                           # "they don't need to coordinate", "no reason for either to wait on the other", "neither needs to wait"
                           r"(?:" + _NEED_NOT + r")\s+" + _WAIT + r"|"
                           # "each robot goes on its own", "both move by themselves": each chain its own
                           r"(?:each|every|both|either)(?:\s+(?:robot|spot|one|of them))?\s+(?:goes|go|moves?|advances?|runs?|drives?|walks?|travels?|proceeds?)\s+"
                           r"(?:on\s+(?:its|their)\s+own|by\s+(?:itself|themselves)|alone|solo)(?!\s+[a-z])|"
                           # ... the verb left out: "each one alone", "each robot on its own"
                           r"(?:each|every)(?:\s+(?:robot|spot|one|of them))?\s+(?:on\s+(?:its|their)\s+own|by\s+(?:itself|themselves)|alone|solo)(?=\s*(?:,|;|\.|$))|"
                           # "whenever it's ready", "when it wants": each robot's own time ("they" may be the team's start)
                           r"(?:whenever|when|as soon as)\s+(?:it's|it is|it)\s+(?:ready|wants(?:\s+to)?|likes|pleases|feels like it|chooses)(?=\s*(?:,|;|\.|$))|"
                           # "each at its own pace", "any pace", "separately", "not in turns"
                           r"(?:each(?:\s+(?:one|robot|spot|of them))?\s+|both\s+|every\s+(?:robot|spot)\s+)?(?:(?:at|in|on)\s+)?(?:its|their|his|her)\s+own\s+(?:pace|speed|rate|rhythm|tempo|time|schedule|timing|clock)|"
                           r"(?:at\s+|in\s+)?(?:any|whatever)\s+(?:pace|speed|rhythm|tempo)(?:\s+(?:they|it)\s+(?:like|likes|want|wants))?|"
                           r"(?:they|the robots|the spots|both|the two)\s+(?:can|may|are free to)\s+(?:just|simply)\s+(?:go|move|advance|drive|walk)(?=\s*(?:,|;|\.|$))|"
                           # "taking turns isn't needed", "alternation is optional", "no need for turns"
                           r"(?:alternat\w*|taking turns|turn[- ]taking|leap-?frog\w*|coordination|waiting|synchroni[sz]\w*(?:\s+(?:movement|motion|moves|moving))?)\s+(?:is\s+|are\s+)?(?:(?:not|n't|isn't|aren't)\s+(?:needed|required|necessary|wanted|mandatory|important)|unnecessary|optional|not a requirement)|"
                           r"(?:(?:there is|there's|with)\s+)?no\s+(?:need|requirement|call)\s+for\s+(?:turns|turn[- ]taking|alternat\w*|taking turns|waiting|coordination|leap-?frog\w*)|"
                           r"(?:(?:move|go|advance|moving|going|advancing)\s+)?abreast|"
                           # ... never after a negation: "don't forget about taking turns" asks for them
                           r"(?<!n't )(?<!not )(?<!never )(?:" + _PUT_ASIDE + r")\s+" + _MANNER_NOUN + r"|"
                           r"separately|individually|uncoordinated|unsynchroni[sz]ed|(?:not|never)\s+(?:in|by)\s+turns?|(?:with\s+)?no\s+turns|without\s+turns", free=True):
        w.use(a, b)
        spec.independent = True
        found = True
    # "they can move simultaneously", "it's fine for both to move at once", "simultaneous movement is
    # fine": each lane on its own, unless negated ("never move both at once", "they're not allowed to
    # move simultaneously", "no simultaneous movement" are alternation)
    for a, b, m in w.find(r"(?:(" + _NOT + r")\s+)?(?:(?:it's|it is|that's)\s+(?:fine|ok|okay|alright|all right)\s+for\s+)?(?:" + _SUBJ + r"\s+)?(?:(" + _NOT + r")\s+)?"
                          r"(?:" + _MAY + r"\s+)?(?:(" + _NOT + r")\s+)?(?:(?:both|all)\s+)?(?:" + _GO + r"\s+)?(?:" + _OBJ + r"\s+)?(?:" + _SIM + r")(?:\s+(" + _BANNED + r"))?|"
                          r"(?:(" + _NOT + r")\s+)?(?:" + _SUBJ + r"\s+)?(?:(" + _NOT + r")\s+)?(?:" + _MAY + r"\s+)?(?:(" + _NOT + r")\s+)?(?:(?:both|all)\s+)?"
                          + _GO + r"\s+(?:" + _OBJ + r"\s+)?(?:together|in lockstep|side by side|whenever(?:\s+(?:they|it)\s+(?:like|likes|want|wants|please|pleases))?(?=\s*(?:,|;|\.|$))|freely)"
                          # "moving together is fine", "going together is not allowed"
                          r"(?:\s+(?:is|are|'s)\s+(?:fine|ok|okay|alright|allowed|permitted|acceptable)|\s+(" + _BANNED + r"))?|"
                          r"(?:(no|without(?:\s+any)?|never any|not any)\s+)?(?:simultaneous|concurrent|parallel)\s+(?:movement|motion|moves|moving|advance|advancing|bounds)"
                          r"(?:\s+(?:is|are)\s+(?:fine|ok|okay|allowed|permitted|acceptable)|\s+(" + _BANNED + r"))?|"
                          r"no need to (?:alternate|take turns|wait for (?:each other|one another|the other))", free=True):
        if "one" in w.tokens[max(0, a - 3):a]:
            continue  # "only one robot bounds at once" is alternation (lexicon.ALTERNATE)
        w.use(a, b)
        found = True
        if any(m.groups()):
            spec.alternate = True  # "they must not move at the same time": one at a time
            continue
        spec.independent = True
    # "they must wait for each other": one at a time, or both moving and regrouping at each stop?
    for a, b, _m in w.find(r"(?:(?:they|the robots|the spots|the two|both)\s+)?(?:(?:must|should|will|have to|need to|are to|ought to)\s+)?(?:always\s+)?"
                           r"wait\s+(?:for|on)\s+(?:each other|one another)", free=True):
        spec.unread.append((w.source(a, b), "waiting for each other: one at a time, or together from stop to stop?"))
        w.use(a, b)
        found = True
    return found
