"""The frame reader's words: actions (verbs, nouns, light verbs), trips, reports, negations,
ordering heads, sense words and instruments, and the household words that hand an instruction to the
household parser."""

from __future__ import annotations

import re

from fleet.language.offline.senses import SENSE_MODIFIERS, SENSE_NOUNS, SENSE_VERBS
from fleet.language.offline.vocabulary import alternation, inspect_noun_forms, inspect_verb_forms

ACTION_VERBS = alternation(inspect_verb_forms())
LIGHT_VERBS = (
    r"take care of|takes care of|taking care of|took care of|look after|looks after|deal with|deals with|"
    r"bring back|brings back|come back with|comes back with|return with|returns with|report back with|take|takes|took|taking|taken|get|gets|got|getting|gotten|do|does|did|doing|done|use|uses|used|using|point|points|pointed|pointing|"
    r"run|runs|ran|running|perform|performs|performed|performing|carry out|carries out|carried out|carrying out|conduct|conducts|conducted|"
    r"collect|collects|collected|collecting|gather|gathers|gathered|gathering|grab|grabs|grabbed|snap|snaps|snapped|shoot|shoots|shot|"
    r"record|records|recorded|recording|make|makes|made|acquire|acquires|acquired|obtain|obtains|obtained|produce|need|needs|needed|"
    r"want|wants|require|requires|required|have|has|had|send|sends|sent|let|give|gives|given|apply|applies|applied|put|complete|completes|completing|completed|finish|finishes|finishing|finished|"
    r"aim|aims|aimed|aiming|direct|directs|directed|directing|train|trains|trained|training|turn|turns|turned|bring|brings|deploy|deploys|"
    r"receive|receives|received|receiving|undergo|undergoes|undergoing|request|requests|requested|appreciate|love|welcome|employ|employs|employing|handle|handles|handled|handling|cover|covers|covering|"
    r"arrange|arranges|arranged|organi[sz]e|organi[sz]es|organi[sz]ed|schedule|schedules|scheduled|set up|sets up|line up|answer|answers|answered|answering|ask|asks|asked|"
    r"take care of|takes care of|look after|looks after|(?:is|are) responsible for|(?:is|are) in charge of|deal with|deals with|"
    # a film set's "roll the colour camera on both marks": run it there
    r"roll|rolls|rolled|rolling|"
    # a ward chart's "thermal obs due": the work wanted now ("due to" gives a reason)
    r"due(?!\s+to\b)"
)
ACTION_NOUNS = alternation(inspect_noun_forms())
GENERIC_ACTION = (
    r"what(?:'s| is) (?:there|going on|happening)|"
    r"(?:know|find out|see|learn) what(?:'s| is) (?:going on|happening|there)|needs? (?:some )?attention|needs? checking|"
    r"check (?:on|up on)|look into|take care of|have a look|attend to|deal with"
)
NAV_VERBS = (r"go|goes|going|went|head|heads|heading|headed|navigate|navigates|drive|drives|walk|walks|visit|visits|visited|proceed|proceeds|"
              r"travel|travels|fly|flies|patrol|patrols|move|moves|approach|reach|return|returns|taxi|taxis|taxiing|taxies|come back|go back|head back|drive back|send\s+\S+(?:\s+\S+)?\s+(?:to|back)")
REPORT = (r"(?:write(?: up)?|writes|wrote|produce|compile|file|submit|prepare|draw up|put together|send|deliver|generate|provide|give|make|do)\s+"
           r"(?:(?:an?|the|one|a single|a separate|separate|a final|a short|a brief|a combined|a joint)\s+)?(?:\w+\s+)?(?:reports?|summary|summaries|write-ups?)"
           r"|report(?:s|ing)?(?: (?:on|the findings|the results|back))?|summari[sz]e(?: the (?:findings|results))?")
NEGATION = (r"never mind|(?:don't|do not|dont|never|doesn't|does not|won't|will not|shan't)(?:\s+(?:(?:go\s+)?mess(?:ing)?(?:\s+(?:around|about))?\s+with|bother(?:\s+with)?|do|take|get|perform|carry out|inspect|use|run|"
             r"need|needs|require|requires|want|worry about|care about|care for))?|(?:isn't|is not|aren't|are not)(?=\s+(?:needed|necessary|required|wanted)\b)|"
             # ("the bucket's not in the plan", "POI 2 isn't on today's list": kept out of the job)
             r"(?:is|are|'s)\s+(?:(?:expressly|explicitly|specifically|hereby|strictly)\s+)?(?:out of scope|outside (?:the|our)? ?scope|excluded|"
             r"not (?:part of|in|on|included in) (?:this|the (?:job|task|mission|plan|list|schedule|brief)|today\s*'s (?:job|plan|list|schedule))|off the (?:list|table))|"
             r"(?:isn't|aren't)\s+(?:part of|in|on|included in) (?:this|the (?:job|task|mission|plan|list|schedule|brief)|today\s*'s (?:job|plan|list|schedule))|"
             # "POI 2 is deferred to next week", "the photos are on hold for now": not in this job (a deferral
             # "until" some work is done is an order, left to the connective)
             r"(?:is|are|will be|can be|gets?|has been|have been)\s+(?:deferred|postponed|put off|pushed back|held over|on hold|moved|shifted|rescheduled)"
             r"(?:\s+(?:to|until|till|for)\s+(?:next|another|a later|later|the next|a future)\s+(?:week|day|time|run|sprint|session|month|visit|trial|shift|round|date|sortie))?"
             r"(?:\s+(?:for now|for later|for another day|until later|till later|until further notice))?(?=\s*(?:[,;.:)]|$))|"
             # a place kept out of the job: "the bucket stays untouched this shift", "POI 1 is closed", "no entry to POI 2"
             r"(?:(?:stays?|remains?|is left|are left|goes|go)\s+(?:untouched|alone)|(?:is|are)\s+(?:closed|off[- ]limits|out of bounds)|no (?:entry|access|going)\s+(?:to|into|at))"
             r"(?:\s+(?:today|for now|(?:for\s+)?(?:this|today's)\s+(?:game|shift|round|run|session|time|evolution|trial|sortie|exercise)))?|"
             r"can be (?:skipped|ignored|left out|dropped)|no need (?:for|to)|neither(?:\s+of them)?|skip(?:ping)?|leave out|leaving out|omit(?:ting)?|forget(?: about)?|"
             # work taken back: "scratch the thermal", "cancel the photo", "drop the photos" ("drop by" is a visit)
             # "nobody touches the cone with RGB": no robot does that work there
             r"(?:nobody|no one|no-one)\s+(?:touches|visits|goes (?:to|near)|approaches|inspects|looks at|works (?:on|at))|"
             r"scratch|cancel|ditch|drop(?!\s+(?:by|in|off|over|round)\b)|nothing|no|not|none")
SEQ_HEAD = (r"(?:and\s+)?(?:only\s+)?(?:then|after that(?!\s+(?:one|same|pois?|points?|places?|locations?|sites?|targets?)\b)|after (?:those|these|them|which)(?:\s+(?:are|have been|were)\s+(?:done|finished|complete|taken))?|after it(?!\s+(?:is|has|was|gets|got|'s|are|have|had|been|will|can|may|must|should|finishes|ends|completes|leaves)\b)|after all (?:of )?(?:that|this|those|these)|(?:end|ends|finish|finishes|finish off|close|wrap up|conclude)\s+(?:up\s+)?with|follow(?:s|ed)?\s+(?:(?:it|this|that|them)\s+)?(?:up\s+)?with|after this|afterwards|afterward|next|finally|subsequently|later|thereafter|"
             r"followed by|only then|lastly|last of all|once (?:that's|that is|this is|it's|it is|they're|they are|those are|these are)\s+(?:done|finished|complete)|"
             r"when (?:that's|that is|this is|it's|it is|they're|they are)\s+(?:done|finished|complete)|(?:once|when) (?:done|finished|complete|completed|over))")
ALL_SENSE_WORDS = sorted({w for ws in (*SENSE_MODIFIERS.values(), *SENSE_NOUNS.values(), *SENSE_VERBS.values()) for w in ws}, key=len, reverse=True)
SENSE_ALT = "|".join(re.escape(w) for w in ALL_SENSE_WORDS)
MOD = r"(?:" + "|".join(re.escape(w) for t in SENSE_MODIFIERS.values() for w in t) + r")"
NOUNS_SENSED = r"(?:" + "|".join(re.escape(w) for t in SENSE_NOUNS.values() for w in t) + r")"
INSTRUMENT = (r"(?:cameras?|cams?|sensors?|imagers?|scanners?|thermometers?|pyrometers?|detectors?|devices?|instruments?|optics|lens(?:es)?|"
               r"payloads?|vlm|vision-language model|vision language model|vision model|model|spot|robot|drone|one|ones|unit|camera system|"
               r"camera head|rig|modules?|eyes?|systems?|suites?|packages?|pipelines?|stacks?|setups?|kits?|tools?|gear|equipment|hardware|channels?|feeds?)(?:\s+(?:they|it|each|each robot|the robots?)\s+(?:carry|carries|has|have|holds?|brings?|is fitted with))?")

#: household words: an instruction with these is read by the household parser
HOUSEHOLD = re.compile(r"\b(?:(?:bring|put|place|carry|relocate|arrange|transfer|store|deliver|stow|fetch|shift|clean|wash|wipe|dust|rinse|"
                       r"scrub|fill|refill|move|take|set|get)\s+(?:the|a|an|my|this|that|these|those|all|every|both|some|it|them|\d+|two|three)\b"
                       r"(?!(?:\s+\w+)?\s+(?:robots?|spots?|agents?|points?|pois?|thermal|visual|photos?|pictures?|images?|readings?|scans?|looks?|"
                       r"inspections?|checks?|data|measurements?|snapshots?|infrared|ir|rgb|colou?r|heat|temperature)\b)"
                       r"|(?:turn|switch|power)\s+(?:\w+\s+)?(?:on|off))\b")


#: the skills of household work on objects
OBJECT_SKILLS = frozenset({"pick", "place", "open", "close", "clean", "fill", "power_on", "power_off"})
