"""Remarks that carry no work: a clause of its own about the weather, the ground, a battery, the
urgency, a ticket number or a priority ("Weather fine, wind low, no rush", "Ticket #4471",
"Priority: low"). A clause is a remark only when every word of it is one of these: a topic the
domain gives no meaning (never a place, robot, sense, work, order, time or rule word) and its state.
Anything else in the clause (an unknown noun could be a place) leaves it to be reported.

The user's own words around the request are remarks too, kept in the reading's remarks (so nothing
is hidden) rather than refused: a question that asks for information rather than work ("is it
normal that they make that noise?", "how long do they take?"), who speaks and why ("Reporter from
the local paper here", "I'm writing a piece on the trial", "for my video"), a salutation or a
sign-off, and the reason given with a rule or an order ("because the bucket sits on a ledge").
Each is a remark only when it holds nothing the domain reads: no place said by number or
quantifier, no order or rule word, no asking for work (`_carries_work`)."""

from __future__ import annotations

import functools
import itertools
import re

from fleet.language.offline.asides import groups
from fleet.language.offline.exclusivity import concept, leaning, reason, restated
from fleet.language.offline.senses import SENSE_MODIFIERS, SENSE_NOUNS
from fleet.language.offline.vocabulary import alternation, inspect_noun_forms, inspect_verb_forms
from fleet.language.offline.words import CONSTRAINT_WORDS, Words

_TOPIC = (r"(?:the\s+)?(?:weather|wind|winds|sky|skies|ground|terrain|floor|battery|batteries|battery level|charge|"
          r"visibility|lighting|conditions|forecast|comms|radio|signal|wifi|network|morale|coffee|coffee machine|kettle|printer|vending machine)")
_STATE = (r"(?:fine|good|ok|okay|low|calm|clear|dry|wet|damp|sunny|cloudy|overcast|windy|full|charged|normal|nominal|"
          r"moderate|great|nice|green|stable|strong|mild|decent|excellent|perfect|fair|light|weak|high|broken|broken again|turning)")
#: "weather fine", "Weather's fine", "the ground is dry", "battery ok", "sky clear", "the weather is supposed to be fine"
_CONDITION = (_TOPIC + r"(?:\s*'s|\s+is|\s+are|\s+looks?|\s+seems?)?(?:\s+(?:supposed|expected|forecast|meant|going|likely) to be)?"
              r"(?:\s+(?:all|very|quite|pretty|fairly|mostly|looking))?\s+" + _STATE)
#: "batteries at 90%", "battery 80 percent": a charge level, no length or count of the work (the tokens
#: drop "%", so only after the words of a battery)
_TENS = r"(?:twenty|thirty|forty|fifty|sixty|seventy|eighty|ninety)(?:[- ](?:one|two|three|four|five|six|seven|eight|nine))?|a hundred|one hundred|hundred"
_LEVEL = (r"(?:the\s+)?(?:battery|batteries|battery level|battery levels|charge)(?:\s+(?:is|are|at|level|levels|both))*\s+(?:at\s+)?(?:\d{1,3}|" + _TENS + r")"
          r"(?:\s+(?:percent|per cent))?")
#: a conditions' state said without its verb ("the batteries charged"), after a wish
_CONDITION_SAID = _TOPIC + r"\s+" + _STATE
#: "light winds", "clear skies", "dry ground": a state before its topic
_CONDITION_BEFORE = _STATE + r"\s+" + _TOPIC.replace("(?:the\\s+)?", "")
#: "it's raining outside", "so good thing they're indoors": the weather, where the run is set up
_WEATHER_NOW = (r"(?:it's|it is)\s+(?:raining|snowing|sunny|windy|cloudy|drizzling|pouring|hailing|freezing)(?:\s+(?:outside|out there|today|a bit|heavily|hard))?|"
                r"(?:so\s+)?(?:(?:it's|it is)\s+)?(?:a\s+)?good thing (?:they're|they are|we're|we are|the robots are|it's|it is) (?:indoors|inside|under cover|under a roof)|"
                r"(?:so\s+)?(?:we|i)(?:'ll|\s+will|\s+can|\s+are going to|'re going to|\s+plan to)?\s+set (?:up|things up|everything up)\s+(?:outdoors|outside|indoors|inside)")
#: "no rush", "take your time", "no hurry at all": no deadline (the schedule is as short as it can be anyway)
_URGENCY = (r"(?:there's\s+|there is\s+)?no\s+(?:rush|hurry|pressure|time pressure|deadline)(?:\s+(?:at all|today|on this))?|"
            r"take\s+(?:your|you're|ur)\s+time|whenever you are ready|whenever you're ready|"
            # "so keep it tight": a hurry without a deadline
            r"(?:so\s+)?keep it (?:tight|brief|snappy|quick)|"
            # "we've got ten minutes", "we only have an hour": the time at hand, no deadline of any task
            r"(?:(?:so|but|and)\s+)?(?:we've|we have|we)\s+(?:only\s+|just\s+)?(?:got|have)\s+(?:only\s+|just\s+)?(?:about\s+|around\s+|roughly\s+)?"
            r"(?:a|an|one|two|three|four|five|ten|fifteen|twenty|thirty|forty|forty-five|sixty|ninety|a few|a couple of|\d{1,3})\s+(?:minutes?|mins?|hours?|hrs?)"
            r"(?:\s+(?:left|tops|max|at most|or so))?")
#: "Ticket #4471", "Ticket FLD-221", "Ref. 17", "Work order 88": the record the request is filed under
#: and "Shift log 0340", "Scene 12", "Audit requirement 4.2": a log's, a script's or an audit's entry
_RECORD = (r"(?:ticket|ref|reference|work order|case|request|(?:shift |daily |ops )?log|log entry|scene|(?:audit )?requirement|clause|section)"
           r"\s*(?:no\s*|#\s*)?(?:#\s*)?[a-z]*-?\d+(?:\.\d+)*[a-z0-9-]*")
#: "FLT-212", "OPS-7": a record's id said as a clause of its own (never a place's or a leg's: "poi-2", "seg-3")
_RECORD_ID = r"(?!(?:pois?|points?|waypoints?|sites?|targets?|spots?|segments?|legs?|lanes?|locations?)-)[a-z]{2,6}-\d{1,6}"
#: "they're both important", "all equally urgent": the same weight for all of the work, nothing to order by
_EQUAL_WEIGHT = (r"(?:they're|they are|their|theyre|both are|both of them are|all are|all of them are|these are)\s+(?:both\s+|all\s+)?(?:equally\s+)?"
                 r"(?:important|urgent|high priority|a priority|priorities)|(?:both|all)\s+(?:equally\s+)?(?:important|urgent)")
#: "Priority: low", "priority normal": how the job ranks among others, nothing the schedule can use
_PRIORITY = r"priority\s*:?\s*(?:low|normal|medium|routine|standard)"
#: "For today the work is:", "Our job this morning is:", "The plan for today:": a heading that announces the job
_WHEN = r"(?:for today|today|this morning|this afternoon|tonight|now|for now|for this run|for this trial)"
_ANNOUNCE = (r"(?:" + _WHEN + r"\s*,?\s*)?(?:the|our|your|my)\s+(?:work|job|task|tasks|plan|mission|request|assignment|list)"
             r"(?:\s+" + _WHEN + r")?(?:\s+(?:is|are|will be|looks like|consists of))?\s*:")
#: who speaks: "Manager here", "This is the site lead speaking", "Safety officer says:", "As the operator, ..."
_ROLE = (r"(?:the\s+|your\s+|our\s+|a\s+|an\s+)?(?:safety\s+|site\s+|team\s+|field\s+|project\s+|mission\s+)?"
         r"(?:(?:base|ground|mission|ops)\s+)?(?:manager|supervisor|operator|pilot|lead|engineer|scientist|officer|control|base|ops|dispatch|"
         r"researcher|coordinator|chief|boss|guy|fella)")
_SPEAKER = r"(?:this is\s+)?" + _ROLE + r"\s+(?:here|speaking)"
_SAYS = r"(?:(?:the\s+)?" + _ROLE + r"\s+(?:says|said|reminds us|asks|wants us to know)(?:\s+that)?\s*:?|as\s+" + _ROLE + r"\s*,)"


@functools.cache
def _person_says() -> str:
    """"my colleague says", "and our landlord told us that": a person of the asides passing a word on."""
    people = groups()["people"] | groups()["people-plurals"]
    # (one's colleague is no aside, "its colleague" may be the other robot: only "my colleague" here)
    mates = r"|(?<=my )(?:colleague|coworker|co-worker|workmate)s?|(?<=our )(?:colleague|coworker|co-worker|workmate)s?"
    return (r"(?:(?:also|and|but|plus|oh)\s+)?(?:my|our|the)\s+(?:" + alternation(set(people)) + mates + r")\s+"
            r"(?:says|said|reckons|mentioned|tells me|told me|tells us|told us|warned(?:\s+(?:me|us))?)(?:\s+that)?\s*:?")


#: "Notes: battery ok, sky clear": a heading of remarks only
_NOTES = r"(?:notes?|remarks?|conditions|status|comments?)\s*:"

#: "so no extra precautions are needed": what the conditions mean for the run (no work either way)
#: what the people around are asked to do: "Everyone stay behind the tape, please", "spectators keep clear of the barrier"
_BYSTANDERS = (r"(?:(?:and\s+)?(?:everyone|everybody|all (?:spectators|visitors|guests|staff)|spectators|visitors|guests|onlookers)\s+(?:please\s+)?"
               r"(?:stay|keep|remain|stand|wait)\s+(?:back\s+)?(?:behind|clear of|back from|away from|outside|off)\s+the\s+(?:safety\s+|yellow\s+)?(?:tape|barrier|barriers|rope|ropes|cordon|fence|line))(?:\s*,?\s*please)?")
_CAREFREE = (r"(?:so\s+)?no (?:extra|special|additional|particular) (?:precautions?|care|measures|preparations?)(?: (?:are|is))?(?: (?:needed|required|necessary))?"
             r"(?: (?:today|this time))?")
#: "this is base", "Base to units", "All units, this is command", "Command out": a radio call's who
#: speaks and to whom, and its end
_STATION = r"(?:base|command|control|dispatch|hq|headquarters|ops|ground|tower)"
_CALLER = (r"this is\s+(?:" + _ROLE + "|" + _STATION + r")|" + _STATION + r"\s+(?:to|calling)\s+(?:all\s+|both\s+)?(?:units|robots|teams|stations|callsigns|dogs|spots)|"
           r"(?:an\s+)?update from\s+(?:the\s+)?" + _STATION + "|"
           r"all\s+(?:units|stations|callsigns|robots)|" + _STATION + r"\s+(?:out|over|over and out|clear)")
#: radio procedure words said as a clause of their own: "Copy, ...", "..., over.", "Out."
_RADIO = r"(?:copy(?: that)?|roger(?: that)?|wilco|over|out|over and out|affirmative|acknowledged|ack|standing by|go ahead)"
_ONE_REMARK = r"(?:" + "|".join((_CONDITION, _CONDITION_BEFORE, _LEVEL, _WEATHER_NOW, _URGENCY, _RECORD, _RECORD_ID, _SPEAKER, _CALLER, _CAREFREE,
                                 _RADIO, _BYSTANDERS, _EQUAL_WEIGHT)) + r")"
#: a remark, or conditions said together ("the weather is fine and the floor is dry")
_REMARK = re.compile(r"(?:" + _CONDITION + r")(?:\s+and\s+(?:" + _CONDITION + r"))+|" + _ONE_REMARK)
_BOUNDS = frozenset(",;:()-–—")
#: a briefing's close: "Any questions? No? Good." (`parser._normal` keeps it one sentence)
_QUESTIONS_CLOSE = r"any (?:questions|doubts|queries)(?: , (?:no|none|nope))?(?: , (?:good|great|ok|okay|right))?"
#: a contract's party that does the work, before its "shall": "The Contractor shall inspect ...";
#: the work and its places are read
_PARTY = r"(?:the\s+)?(?:contractor|service provider|provider|supplier|vendor|licensee)(?=\s+shall\b)"
#: a contract's words of precedence before its clause: "Notwithstanding anything herein, ..."
_NOTWITHSTANDING = r"notwithstanding (?:anything|any other provision)(?: (?:herein|in this (?:order|agreement|contract|document)))?(?: to the contrary)?"


#: a radio roll call, the robots called by their sensor or name and asked to answer: "IR unit, RGB unit, copy."
_CALLED = r"(?:the\s+)?(?:thermal|heat|ir|infrared|visual|rgb|colou?r|optical|camera)\s+(?:unit|robot|spot|dog|team)"
_ROLL_ANSWER = r"(?:copy|do you copy|how copy|come in|radio check|respond)"


def _roll_call(w: Words, robot_names: tuple[str, ...]) -> bool:
    called = "(?:" + "|".join((_CALLED, *robot_names)) + ")"
    return re.fullmatch(called + r"(?:\s*,\s*(?:and\s+)?" + called + r")*\s*,\s*" + _ROLL_ANSWER, w.joined()) is not None


def use_remarks(w: Words, robot_names: tuple[str, ...] = ()) -> list[str]:
    """Mark the clauses of a sentence that are remarks, when no reader used any of their words;
    return the user's own words among them (`use_own_words`, `use_reasons`), which the reading reports."""
    n = len(w)
    for a, b, _m in w.find(_PRIORITY, free=True):
        if (a == 0 or w.tokens[a - 1] in _BOUNDS) and (b == n or w.tokens[b] in _BOUNDS):
            w.use(a, b)
    if re.fullmatch(_QUESTIONS_CLOSE, w.joined()) or (not any(w.used) and _roll_call(w, robot_names)):
        w.use(0, n)
        return [w.source(0, n)]
    for a, b, _m in w.find(_PARTY, free=True):
        if a == 0 or w.tokens[a - 1] in _BOUNDS:
            w.use(a, b)
    for a, b, _m in w.find(_NOTWITHSTANDING, free=True):
        if a == 0 and b < n and w.tokens[b] == ",":
            w.use(a, b + 1)
    cuts = [-1] + [i for i, t in enumerate(w.tokens) if t in _BOUNDS] + [n]
    remarks: list[tuple[int, int]] = []
    for lo, hi in itertools.pairwise(cuts):
        lo += 1
        if lo < hi and not any(w.used[lo:hi]) and _REMARK.fullmatch(w.joined(lo, hi)):
            remarks.append((lo, hi))
    for lo, hi in remarks:
        w.use(lo, hi)
        if hi < n and w.tokens[hi] in ",;":
            w.use(hi, hi + 1)
    for a, b, _m in w.find(_SAYS, free=True):
        if a == 0 and b < n:
            w.use(a, b)  # the attribution; what is said is read
    for a, b, _m in w.find(_ANNOUNCE, free=True):
        if a == 0:
            w.use(a, b)
    # "TICKET #4471 Request: ...": a record number before the label of the next line (lines are joined)
    for a, b, _m in w.find(_RECORD, free=True):
        if a == 0 and b + 1 < n and w.tokens[b + 1] == ":" and w.tokens[b].isalpha():
            w.use(a, b)
    # "Notes: battery ok, sky clear": the heading of a run of remarks to the sentence's end
    for a, b, _m in w.find(_NOTES, free=True):
        if b < n and all(w.used[b:]):
            w.use(a, b)
    own = use_own_words(w)  # (before a person's word passed on: "the organisers told me it's ..." may be who speaks)
    for a, b, _m in w.find(_person_says(), free=True):
        if (a == 0 or w.tokens[a - 1] in _BOUNDS) and b < n:
            w.use(a, b)  # "also my colleague says the robots shouldn't ...": passed on, and read as the user's own
    return own + use_reasons(w, robot_names) + use_past_story(w)


#: what opens a story of an earlier run: "last time", "yesterday", "in the previous trial"
_STORY_OPENS = re.compile(r"(?:(?:and|but|so)\s+)?(?:last time|the last time|the previous time|yesterday|last week|(?:(?:in|during|on) )?(?:the|our) (?:last|previous|first) "
                          r"(?:run|trial|session|test|attempt|demo|experiment)|last (?:run|trial|session|test|attempt|demo|experiment))\b")
#: a verb in the past: the story says what happened, never what to do
_PAST_VERB = re.compile(r"\b(?:was|were|had|did|fell|went|got|came|saw|took|made|ran|stood|sat|broke|caught|left|hit|\w{3,}ed)\b")
#: what a story may not hold: a request, a modal, a time of this run, a place by number or an order
_NOT_STORY = re.compile(r"\b(?:will|'ll|would|shall|can|could|may|might|must|should|let|let's|now|today|tonight|tomorrow|this time|next time|again|"
                        r"do|don't|please|then|before|after|first|second|last|next|earlier|later|until|once|"
                        # work left out then may be work asked for now ("last time they skipped POI 2")
                        r"skipped|omitted|missed|forgot|forgotten|left out|didn't|did not|never|no|not|only)\b")


def use_past_story(w: Words) -> list[str]:
    """A story of an earlier run, from its opening ("last time ...") to the end of its sentence: what
    happened then ("last time the RGB robot's shadow fell on the heat pad while the IR robot was reading
    it, which spoiled the data"), no request. Only when every verb of it is in the past and it holds no
    modal, request, time of this run, order word, or place by number (then it is read or reported)."""
    n = len(w)
    for lo in _clause_starts(w):
        m = _STORY_OPENS.match(w.joined(lo, n))
        if m is None or any(w.used[lo:n]):
            continue
        body = w.joined(lo, n)
        rest = body[m.end():]
        if _PAST_VERB.search(rest) is None or _NOT_STORY.search(rest) or _PLACE_SAID.search(rest) or _ASKING.search(rest) or _DECLINED.search(rest):
            return []
        if re.search(r"\b(?:is|are|am|'s|'re|goes|go|moves?|needs?|wants?|has|have|takes?|does|gets?)\b", rest):
            return []  # a verb of now: what is, not what was
        w.use(lo, n)
        return [w.source(lo, n)]
    return []


# -- the user's own words: questions, who speaks and why, greetings, reasons ----------------------

#: a place or robot said so that work could be at it: by id or number ("poi_2", "POI 2", "point #1",
#: "spot_a", "Spot-IR") or by a quantifier ("both POIs", "each spot")
_PLACE_SAID = re.compile(r"\b(?:[a-z]+[_-][a-z0-9]{1,3}|[a-z]+\d+|\d+(?:\.\d+)?|(?:both|each|every|all|either|neither)\s+(?:of\s+)?(?:the\s+|these\s+|those\s+)?"
                         r"(?:pois?|points?|spots?|sites?|targets?|locations?|places?))\b")
#: asking for work: need, want, obligation, possibility of work ("is a photo possible?")
_ASKING = re.compile(r"\b(?:need|needs|needed|want|wants|wanted|required|require|requires|necessary|possible|able|must|should|please|"
                     r"have to|has to|had to|got to|make sure|ensure|let's|lets)\b")
#: work declined ("isn't needed", "no thermal", "skip it")
_DECLINED = re.compile(r"\b(?:no|without|skip|skipping|except|omit|omitting|instead)\b|(?:not|n't|no longer)\s+(?:be\s+)?(?:needed|required|necessary|wanted)|"
                       r"(?:don't|do not|doesn't|does not|won't|will not)\s+(?:need|want|require|bother)")
#: going somewhere is work ("how long do they take to walk the lane?")
_GOING = re.compile(r"\b(?:second|third|start|starts|begin|begins|precede|precedes|follow|follows|turn|turns|go|goes|going|went|gone|move|moves|moving|moved|visit|visits|visiting|head|heads|heading|walk|walks|walking|"
                    r"advance|advances|advancing|drive|drives|driving|travel|travels|leap-?frog\w*|hop|hops|bound|bounds|return|returns|"
                    r"approach|approaches|navigate|navigates|come|comes|coming|proceed|proceeds)\b")
_INSPECTING = re.compile(r"\b(?:" + alternation(inspect_verb_forms()) + r")\b")
#: past runs are not an order ("last time", "last week's run")
_PAST = r"(?:last|previous|the other) (?:time|week|weekend|month|run|trial|session|year|visit|attempt)(?:\s*'s)?|yesterday(?:\s*'s)?"
#: the constraint words a remark may hold: a time clause of a question ("... when they stand up")
#: and the negations of a consequence ("so the heat doesn't spoil the reading")
_QUESTION_FREE = frozenset({"when", "while"})
_REASON_FREE = frozenset({"when", "while", "not", "never", "don't", "dont", "doesn't", "didn't", "won't", "can't", "cannot", "nothing",
                          "none", "mustn't", "shouldn't", "wouldn't", "isn't", "aren't", "hasn't", "haven't"})


def _carries_work(text: str, free: frozenset[str]) -> bool:
    """Could the words say work, a place for it, an order or a rule? (then they are never a remark)"""
    # ("the leapfrog demo" names a demo; "for the first time" is no order)
    text = re.sub(r"\b(?:" + _PAST + r"|next door|for the first time|leap-?frog (?:demo|thing|trial|procedure|test|experiment))\b", " ", text)
    toks = text.split()
    return (any(t in CONSTRAINT_WORDS and t not in free for t in toks) or _PLACE_SAID.search(text) is not None
            or _ASKING.search(text) is not None or _GOING.search(text) is not None)


#: a question that opens a clause: a wh-word with its verb, or a verb before its subject
_LEAD = r"(?:(?:and|also|oh|so|but|btw|by the way|one more thing|quick question|just curious|out of curiosity|oh and|and also|ps)\s*,?\s*)*(?:roughly\s+|approximately\s+|just\s+)?"
_SUBJECT = (r"(?:it|they|that|this|there|these|those|he|she|someone|somebody|anyone|anybody|you|i|we|the\s+\S+|these\s+\S+|those\s+\S+|"
            r"your\s+\S+|our\s+\S+|its\s+\S+|their\s+\S+)")
_WH = (r"(?:what|what's|whats|where|where's|why|who|who's|how)\s+(?:is|are|was|were|do|does|did|will|would|can|could|should|has|have|'s|kind|sort|type|time)\b|"
       r"(?:what's|whats|where's|who's|how's)\b|how\s+(?:long|far|much|many|big|loud|fast|often|heavy|old|tall|wide|noisy|accurate|precise|reliable|safe|quiet)\b")
_YES_NO = r"(?:is|are|was|were|isn't|aren't|has|have|does|did)\s+" + _SUBJECT + r"|do\s+(?:they|you|we|i|someone|anyone)\b"
#: "can I stand behind the line?", "could someone tell me ...?": a question of the speaker, or for telling
_ASK_SPEAKER = (r"(?:can|could|may|might|should|shall|will|would)\s+(?:i|we)\b|"
                r"(?:can|could|will|would)\s+(?:you|someone|somebody|anyone|anybody)\s+(?:\S+\s+)?(?:tell|let me know|let us know|explain|confirm)\b")
_QUESTION = re.compile(_LEAD + r"(?:" + _WH + "|" + _YES_NO + "|" + _ASK_SPEAKER + r")")
#: "how long do they normally take", "how does the leapfrog thing work", "tell me afterwards": what it asks
#: about, or when to answer, is no work of its own
_ASKED_ABOUT = re.compile(r"(?:tell|let)\s+(?:me|us)(?:\s+know)?\s+(?:afterwards|afterward|later|at the end|after the run)\b|"
                          r"how\s+long\s+(?:do|does|will|would|did|should)\s+(?:\S+\s+){1,3}?(?:normally\s+|usually\s+|typically\s+|roughly\s+)?take\b|"
                          r"how\s+(?:does|do|will|would)\s+(?:the\s+)?(?:\S+\s+){1,3}?(?:work|operate|function)\b")


#: "have the other robot ...", "get both dogs to ...": a robot made to do something
_CAUSATIVE = re.compile(_LEAD + r"(?:have|has|get|let|make)\s+(?:the|a|an|one|both|each|either|our|your)\s+(?:\S+\s+)?"
                        r"(?:robots?|dogs?|units?|bots?|spots?|machines?|one|ones)\b")


def _question(w: Words, lo: int, n: int) -> int | None:
    """The end of an information question opening at lo (it runs to the end of its sentence), or None."""
    m = _QUESTION.match(w.joined(lo, n))
    if m is None or any(w.used[lo:n]):
        return None
    body = w.joined(lo, n)
    if _CAUSATIVE.match(body):
        return None  # "and have the other robot scan it thermally": a request, not "have they ...?"
    speaker = re.match(_LEAD + r"(?:can|could|may|might|should|shall|will|would)\s+(?:i|we)\b", body) is not None
    about = _ASKED_ABOUT.search(body)
    rest = body[:about.start()] + " " + body[about.end():] if about else body
    # "... somewhere we can look at them": the speaker looking is no work of the robots; "the logs",
    # "these scans": after a determiner the word is a noun, what the question is about
    rest = re.sub(r"\b(?:(?:i|we)\s+(?:(?:can|could|may|might|will|would)\s+)?|(?:the|these|those|my|our|your|its|their|any|some)\s+)(?:"
                  + _INSPECTING.pattern + ")", " ", rest)
    if _carries_work(rest, _QUESTION_FREE) or (not speaker and _INSPECTING.search(rest)):
        return None
    return n


#: who speaks and what they do: "Reporter from the local paper here", "I'm writing a piece on the trial"
_WHO = (r"(?:reporter|journalist|writer|student|students|visitor|visitors|roboticist|roboticists|researcher|researchers|engineer|engineers|"
        r"scientist|scientists|photographer|filmmaker|blogger|teacher|intern|interns|technician|tech|volunteer|guest|parent|"
        r"manager|supervisor|operator|lead|officer|user|newbie|beginner|colleague|colleagues|neighbour|neighbor)")
_FROM = r"(?:\s+(?:from|at|of|with|in)\s+(?:the|a|an|our|your|this)?\s*(?:\S+\s+){0,3}?\S+)?"
_IDENTITY = (r"(?:(?:hi|hello|hey)\s*,?\s*)?(?:i'm|i am|we're|we are|this is)\s+(?:the|a|an|your|one of the|just a|just the)\s+(?:\S+\s+)?" + _WHO + _FROM + "|"
             r"(?:(?:the|a|an|your)\s+)?(?:\S+\s+)?" + _WHO + _FROM + r"\s+here|"
             r"(?:i'm|i am|we're|we are)\s+(?:new to this(?: system| tool| site)?|new here|new|a beginner|not an expert)|"
             # "hey its dave", "hi, it's Priya here": a greeting with the speaker's name
             r"(?:hi|hello|hey)\s*,?\s*(?:it's|its|it is)\s+(?!(?:me\b|us\b))[a-z]+(?:\s+here)?|"
             # "hi this is Dale from facilities"
             r"(?:hi|hello|hey)\s*,?\s*this is\s+[a-z]+(?:\s+from\s+(?:the\s+)?[a-z]+)?(?:\s+here)?")
_WORK_OF_MINE = (r"(?:piece|article|story|report|lab report|video|film|documentary|paper|thesis|project|school project|blog post|post|feature|"
                 r"study|review|assignment|class|course|talk|presentation|demo|newsletter|podcast|vlog|channel|record|records)")
_DOING = (r"(?:i'm|i am|we're|we are|i was|we were)\s+(?:currently\s+|just\s+|now\s+)?(?:writing|filming|making|doing|working on|preparing|putting together|"
          r"recording|planning|trying out|testing out|checking out|trying)\s+(?:a|an|the|my|our|some|your)\s+(?:\S+\s+){0,2}?" + _WORK_OF_MINE + r"(?:\s+(?:on|about|for|of)\s+(?:the|this|your|our|a)?\s*(?:\S+\s+){0,2}?\S+)?")
#: "We're benchmarking your VLM against our own", "we're evaluating your planner": why they ask
_STUDYING = (r"(?:i'm|i am|we're|we are)\s+(?:currently\s+|just\s+|here\s+)?(?:(?:trying|hoping|looking|here)\s+to\s+)?(?:benchmarking|evaluating|testing|comparing|"
             r"assessing|studying|trialling|trialing|reviewing|benchmark|evaluate|test|compare|assess|study)\s+"
             r"(?:your|the|our)\s+(?:\S+\s+){0,2}?(?:planner|system|software|robots|team|scheduler|stack|pipeline|setup|vlm|model|approach|method)"
             r"(?:\s+(?:against|with|to|versus|vs)\s+(?:our|my|the|a)\s+(?:own|\S+(?:\s+\S+)?))?|"
             r"(?:i'm|i am|we're|we are)\s+(?:trying|hoping|looking|here)\s+to\s+(?:compare|see|understand|learn|find out)\s+(?:what|how)\s+(?:\S+\s+){1,6}?"
             r"(?:with|and|against|to|versus|vs)\s+(?:what|how)\s+(?:\S+\s+){1,6}?(?:sees?|does|do|shows?|measures?|finds?|records?)")
#: a person, by the aside lists' nouns for people ("my nephew", "our landlady")
_PERSON = r"(?:" + "|".join(sorted((re.escape(x) for topic in ("people", "people-plurals") for x in groups()[topic]), key=len, reverse=True)) + r")"
#: what someone else said, before what they said (which is read): "my neighbour says", "I was told"
_TOLD = (r"(?:(?:my|our|the|a)\s+(?:\S+\s+)?(?:" + _PERSON + r"|partner|friend|colleague|colleagues|"
         r"organisers|organizers|organiser|organizer|press office|staff|guide|host|hosts|team lead)\s+"
         r"(?:says|said|told me|tells me|told us|tells us|mentioned|reckons|thinks|claims)|"
         r"(?:(?:the|our|a|this)\s+)?(?:customer|client|requester|requestor)\s+(?:requests|has requested|asks for|has asked for|would like)|"
         r"(?:i|we)\s+(?:was|were|have been|'ve been|am|are)\s+told|i'm told|(?:i|we)\s+(?:read|heard|hear|have heard|'ve heard)|i've heard|i've read)(?:\s+that)?")
#: who watches, before what they want to see the robots do (which is read): "my kid wants to see",
#: "she just wants to watch"
_WATCHER = (r"(?:(?:my|our|the)\s+(?:\S+\s+)?" + _PERSON + r"|she|he|i|we)\s+(?:just\s+|really\s+|only\s+|so\s+)?"
            r"(?:wants|want|would like|'d like|would love|'d love|is hoping|hopes|is dying|can't wait)\s+to\s+(?:see|watch)")
#: why the speaker asks, said of the request itself: "which is kind of why I'm asking", "for my video"
_WHY = (r"(?:which|that|this)\s*(?:'s|is)\s+(?:kind of\s+|sort of\s+|partly\s+|exactly\s+|precisely\s+|really\s+|also\s+)?why\s+(?:i|we)\s*(?:'m|am|are|'re)?\s*"
        r"(?:asking|ask|requesting|writing|here)")
_WHY_ASKING = _WHY + r"|for\s+(?:my|our|a|the)\s+(?:\S+\s+)?" + _WORK_OF_MINE
#: work left to another day: "we'll do it next sprint"
_LATER = (r"(?:but\s+|and\s+)?(?:we'll|we will|i'll|i will|we can|let's)\s+(?:do|handle|cover|look at|get to|deal with)\s+(?:it|that|this|them|those|the rest)\s+"
          r"(?:in\s+)?(?:the\s+)?(?:next|another|a later|some other|a future)\s+(?:sprint|week|time|day|run|month|session|trial|round)")
#: talk about the request itself: "the press office said I could send a request directly"
_META = (r"(?:and\s+)?(?:i|we)\s+(?:could|can|may|should|might)\s+(?:send|make|submit|file|put in|post)\s+(?:a|this|the|my|our)\s+(?:request|ticket|job)s?"
         r"(?:\s+(?:directly|here|to you|this way|straight to you))?|(?:so\s+)?sorry if this (?:isn't|is not) the right (?:format|place|way)|"
         r"is it (?:ok|okay|alright|fine) to (?:just )?ask (?:for it|like this|this way)(?: like this)?|"
         # courtesy said as a condition: "if it's not too much trouble", "if you don't mind"
         r"if (?:it's|it is|that's|that is) not too much (?:trouble|bother|to ask)|if you (?:don't|do not) mind|if (?:that's|that is) (?:ok|okay|alright|all right)")
#: greetings and sign-offs: "Dear robotics team,", "thank you so much!!", "Best regards, Henrik"
_ADDRESSEES = (r"(?:team|all|everyone|everybody|folks|colleagues|guys|there|friends|sir|madam|operators|crew|staff|units|people|lads|(?:new\s+)?users|"
               r"you all|ladies and gentlemen|class)")
_GREETING = (r"excuse me|(?:good\s+)?mornin'|(?:dear|hi|hello|hey|greetings|good morning|good afternoon|good evening|good day)(?:\s+(?:\S+\s+){0,2}?" + _ADDRESSEES + r")?|"
             # "Alright team!", "Listen up, everyone.", "Heads up, folks": a call for attention
             r"(?:alright|all right|right|okay|ok|morning|afternoon|evening)\s+" + _ADDRESSEES + r"|(?:(?:alright|all right|right|okay|ok)\s+)?(?:listen up|listen in|listen|(?:now\s+)?watch(?: this| closely)?|heads up|gather round|"
             r"eyes on me|eyes up here|eyes front)(?:\s+" + _ADDRESSEES + r")?|"
             # a stage's or a set's calls: "Places please.", "Quiet on set!", "Action!", "ok recording."
             r"places(?:\s+please|\s+everyone)?|quiet(?:\s+on set|\s+please)(?:\s+please)?|(?:and\s+)?action|(?:ok|okay|right)\s+(?:we're\s+)?(?:recording|rolling)|" + _ADDRESSEES.replace("there|", "").replace("all|", ""))
#: "Morning!", "Mornin, all": a greeting only where a sentence opens (elsewhere a time of the work)
_MORNING = r"mornin[g']?"
_THANKS = (r"(?:and\s+)?(?:thank you|thanks|many thanks|thx|ty|with (?:many |warm |best |grateful )?thanks)(?:\s+(?:so|very)\s+much|\s+a lot|\s+a million|\s+a bunch|\s+heaps|\s+ever so(?:\s+much)?|\s+in advance|\s+again|\s+all)*|much appreciated|"
           # "cheers pal", "thanks mate": thanks with a word of address (never a robot's "mate" elsewhere)
           r"(?:cheers|thanks|ta)\s+(?:mate|pal|buddy|bud|love|guys|folks|all|everyone)|"
           # "thanks for last week": thanks for what was done before, no work of this run
           r"(?:thanks|thank you|many thanks)\s+for\s+(?:last (?:week|time|month)|yesterday|the other day|your help|all your help|everything)|"
           r"(?:with\s+)?(?:(?:best|kind|warm|warmest|kindest)\s+)?regards|best wishes|cheers|all the best|sincerely|yours(?:\s+sincerely|\s+truly|\s+faithfully)?|"
           r"have a (?:good|nice|great) (?:day|one)|"
           # "thank you for your hard work", "I hope this finds you well and the batteries charged"
           r"(?:thanks|thank you|many thanks)\s+for\s+(?:all\s+)?(?:your|the)\s+(?:hard\s+)?work|"
           r"(?:i\s+)?hope (?:this|my|the)(?: (?:note|message|email|letter))? finds you (?:well|in good health)(?:\s+and\s+" + _CONDITION_SAID + ")?")
#: the name of a document or a list that heads a request: "Pre-task checklist for today's robot run",
#: "Demo steps", "Mission brief", "Cue sheet for tonight"
_HEAD_NAME = (r"(?:(?:pre-task|today 's|tonight 's|the|our|my|a|this|robot|demo|run|test|trial|quick|short|final|full|mission|safety|task|job|"
              r"experimental|inspection|operations|work)\s+)*"
              r"(?:checklist|steps|demo steps|procedure|protocol|summary|deliverables|instructions|run sheet|running list|run list|cue sheet|shot list|call sheet|brief|briefing|details|overview|outline|setup|set-up|request|"
              # "Movement outlook:", as a forecast is headed
              r"movement outlook|outlook)"
              r"(?:\s+(?:for|of)\s+(?:(?:today 's|the|this|our|my|a)\s+)?(?:\S+\s+){0,2}?(?:run|trial|test|demo|session|mission|job|day|procedure|phase|stage|sprint|"
              r"week|ticket|order|project)|\s+for\s+(?:today|tonight|tomorrow|this morning|this afternoon|this evening))?")
#: a heading before a colon: "Pre-task checklist for today's robot run:", "Demo steps:", "Quick one:",
#: "The way I picture it:", "The story of the run as I'd like it:", "the plan for my project:"
_HEADING = (r"(?:(?:ok|okay|so|ok so|okay so|right)\s*,?\s+)?(?:just\s+)?(?:a\s+)?(?:quick|small|simple|short) (?:one|question|request|thing|ask)"
            r"(?:\s+(?:today|for today|this time|now))?\s*:|"
            # "And the big one: only one robot ...": the weight of the rule after it
            r"(?:and\s+)?the (?:big|main|important|key|crucial|golden) (?:one|thing|rule)\s*:(?=\s*(?:only|never|no|nobody|at most|one (?:robot|unit|dog|spot))\b)|"
            # "Nothing elaborate:", "Nothing fancy:": how simple the request is, said before it
            r"nothing (?:elaborate|fancy|complicated|special|too complicated|too fancy)\s*:|"
            r"(?:a |one )?(?:note|word|reminder)(?: for (?:the )?(?:\S+ ){0,2}?\S+)?(?: on| about)? why (?:we have|there's|there is|we use|we need) (?:this|that|the|a) (?:constraint|rule|restriction)\s*:|"
            r"(?:(?:ok|okay|so|ok so|okay so|right)\s*,?\s+)?(?:the|my|our) (?:story|way|picture|idea|version|plan)(?: (?:of|for) (?:the|this|today 's|my|our) (?:run|trial|day|demo|project|"
            + _WORK_OF_MINE + r"))?(?:(?: as)? (?:i|we)(?: (?:picture|see|imagine|want|would like|envision|envisage)|\s*'d like)(?: it)?)?\s*:|"
            + _HEAD_NAME + r"\s*:|"
            # "Kindly note the following:", "please note the procedure:", "Tasking:", "Task for robots:"
            r"(?:(?:kindly|please)\s+)?note the (?:following|procedure|steps|instructions|rules|points below)\s*:|tasking\s*:|(?:the\s+)?tasks?\s+for\s+(?:the\s+)?(?:robots|team|units|today)\s*:")
#: a heading that is a sentence of its own, with no colon: "Mission brief.", "Cue sheet for tonight."
_TITLE = re.compile(_HEAD_NAME)


#: the request framed as what the speaker wants to see: "what I'd love to see is", "today's goal is",
#: "Our group would like a repeat of your cross-modal run:"
_I_WANT = r"(?:\s+(?:just|only|really))?(?:\s+(?:want|wants|need|hope|hopes)|\s*'d (?:like|love|want)|\s+would (?:like|love|want))"
_FRAMING = (r"(?:one|i|we)\s+(?:would|'d)\s+be\s+(?:rather|most|very|so|ever so|really|truly)?\s*(?:grateful|obliged|thankful)\s+for|"
            # "Standby leapfrog.", "Stand by for the advance": a radio call that announces what follows
            r"stand(?:-|\s+)?by(?:\s+for)?(?=\s+(?:the\s+|a\s+)?(?:leap-?frog|advance|bounding|run|mission|inspection)\b)|"
            # "I would be most grateful if you would kindly ...", "Pray ...": the request follows
            r"(?:one|i|we)\s+(?:would|should|'d)\s+be\s+(?:rather|most|very|so|ever so|really|truly|much)?\s*(?:grateful|obliged|thankful)\s+if\s+you\s+"
            r"(?:would|could|will|can)(?:\s+kindly|\s+please)?|pray|is it possible (?:that|for you to)|"
            r"what (?:i|we)" + _I_WANT + r"(?: to (?:see|get|have))?(?: done)?(?: (?:today|here))?(?: is)?|"
            r"(?:today|tonight|tomorrow|this morning|this afternoon) 's (?:goal|task|job|plan|mission|aim|objective|request|demo|demonstration|run|trial|session|test|exercise)"
            r"(?: is| will be)(?: to)?|"
            # "the second trial is the leapfrog": which of the paper's trials, not an order of the work
            r"(?:the|this|that|today 's|tomorrow 's) (?:(?:first|second|other|next|main|big|last) )?(?:trial|experiment|demo|demonstration|exercise) (?:is|will be)(?= (?:the|a) )|"
            r"(?:the|my|our) (?:main |top |biggest )?priority (?:is|will be)|(?:we|i) (?:also |would also |'d also |would |'d |must |have to )?(?:ask|like to ask|request) (?:for|that)|"
            r"(?:(?:our|my|the) \S+|we|i)" + _I_WANT + r"\s+(?:a repeat of|a rerun of|a re-run of|to repeat|to reproduce|"
            r"to redo|to rerun|to replicate)\s+(?:your|the|that|this)\s+(?:\S+\s+){0,2}?(?:run|experiment|trial|demo|test|mission|study)(?: with a twist)?(?=\s*:|$)")
#: when the run is, said before the request: "For tomorrow's session", "For Thursday,"
_DAY = r"(?:today|tomorrow|tonight|monday|tuesday|wednesday|thursday|friday|saturday|sunday|this afternoon|this morning)"
_WHEN_RUN = r"(?:for|on)\s+" + _DAY + r"(?:\s*'s\s+(?:session|run|trial|demo|test|visit|job|mission))?"
#: who speaks or why, before the request they join with "and" or "so": "we're evaluating your planner and would like ..."
_OWN_LEAD = _IDENTITY + "|" + _DOING + "|" + _STUDYING


#: a word of address as a clause of its own: "..., mate.", "..., folks!"
_VOCATIVE = r"(?:mate|pal|buddy|bud|folks|guys|everyone|everybody|y'all|you all|team|lads|chief|boss|class|people)"
#: the speaker's own frame of the request, as a clause of its own: "ok quick one", "note to self",
#: "note for the robot guys" (dictated), "gotta run", "and do the needful", "ya hear?", "Go.", "Let's go!"
_HESITATE = r"(?:(?:um+|uh+|erm|oh|ok|okay|so|right)\s*,?\s+)*"
_FRAME = (_HESITATE + r"(?:just\s+)?(?:a\s+)?(?:quick|small|simple) (?:one|question|request|thing|ask)|"
          # "Yeah nah, ...": a spoken opener that answers nothing asked (what it leads is read)
          r"yeah nah|nah yeah|yeah no|(?:right|ok|okay|alright) so|further|furthermore|"
          + _HESITATE + r"(?:a\s+)?(?:quick\s+)?note (?:to self|for (?:the\s+)?(?:\S+\s+){0,2}?(?:guys|team|robots|operators|crew|folks|people|lads|techs))")
_SIGN_OFF = (r"(?:(?:ok|okay|right|anyway|anyways)\s*,?\s+)?(?:i\s+)?(?:got to|have to|must|gotta)\s+(?:run|dash|fly)|ttyl|cya|see ya|"
             r"(?:and\s+)?(?:please\s+|kindly\s+)?do the needful|ship it|sweet as|grand|lovely|"
             r"mind(?: you)?|(?:you|ya)\s+hear(?:\s+me)?|(?:go|let's go|move it|off you go|go go go|chop chop)|"
             # "Kindly revert once done", "Please confirm": a reply asked of the reader of the message, no work
             r"(?:please|kindly)\s+(?:revert|confirm|acknowledge|reply|respond)(?:\s+(?:back|asap|(?:once|when)\s+(?:done|finished|complete|completed)))?|"
             # "Simple as.", "Cheers, off to lunch": a closer, the speaker leaving
             r"simple as(?: that)?|(?:(?:i'm|i am|we're|we are)\s+)?off to (?:lunch|bed|the pub|a meeting|my meeting|the shops)(?:\s+now)?")

#: a briefing that announces itself: "quick safety brief before we start" (its "before" orders no work)
_BRIEF = (r"(?:(?:a|our|the)\s+)?(?:(?:quick|short|brief|little)\s+)?(?:safety\s+)?(?:brief|briefing|rundown|reminder)\s+before\s+(?:we|you|they)\s+"
          r"(?:start|begin|get going|kick off|get started)")

#: the rules announced before they are said: "There are two constraints, and here is why:" (each is read where it is said)
_RULES_AHEAD = (r"there (?:are|is)\s+(?:(?:just|only)\s+)?(?:a|one|two|three|four|a few|a couple of|some)\s+(?:(?:simple|important|strict|hard)\s+)?"
                r"(?:constraints?|rules?|conditions?|requirements?|restrictions?)|(?:and\s+)?here(?:'s| is)\s+why")

#: what may open a clause of the user's own words: "and", "so", "I think"
_SO = r"(?:(?:and|but|so|ok so|okay so|right so|ah sure|i think|i guess|i believe|honestly)\s+)?"


def _clause_starts(w: Words) -> list[int]:
    n = len(w)
    return [0] + [i + 1 for i, t in enumerate(w.tokens) if t in _BOUNDS and i + 1 < n]


#: a name that signs the message: "Henrik", "H Pemberton (ret.)", "Dr Ana Costa"
_SIGNATURE = re.compile(r"(?:[A-Z][a-z]*\.?\s*){1,4}(?:\(\s*[A-Za-z]{2,5}\s*\.?\s*\)\s*)?")


def use_own_words(w: Words) -> list[str]:
    """Mark the user's own words around the request (`use_remarks`' second half) and return them."""
    n = len(w)
    out: list[tuple[int, int]] = []
    if n and not any(w.used) and _TITLE.fullmatch(w.joined()) and not _carries_work(w.joined(), frozenset()):
        w.use(0, n)  # "Mission brief.": a heading as a sentence of its own
        return [w.source(0, n)]
    ends = [i for i, t in enumerate(w.tokens) if t in _BOUNDS] + [n]
    for lo in _clause_starts(w):
        if w.used[lo]:
            continue
        end = _question(w, lo, n)
        if end is not None:
            out.append((lo, end))
            w.use(lo, end)
            break
        hi = min(e for e in ends if e > lo)
        clause = w.joined(lo, hi)
        for pattern, check in ((_IDENTITY, True), (_DOING, True), (_STUDYING, False), (_WHY_ASKING, True), (_GREETING, True), (_THANKS, True),
                               (_LATER, False), (_META, True), (_FRAMING, False), (_WHEN_RUN, True),
                               (_VOCATIVE, True), (_FRAME, True), (_SIGN_OFF, False), (_MORNING, True), (_BRIEF, False), (_RULES_AHEAD, False)):
            if pattern is _SIGN_OFF and w.tokens[hi:hi + 1] == [":"] and w.tokens[hi - 1] in ("mind", "you"):
                continue  # "the one job, mind you: ...": an aside inside a heading, read with it
            if pattern is _MORNING and lo > 0:
                continue
            if re.fullmatch(_SO + r"(?:" + pattern + ")", clause) and not any(w.used[lo:hi]) and not (check and _carries_work(clause, frozenset())):
                out.append((lo, hi))
                w.use(lo, hi)
                break
        else:
            # "the organisers told me today's goal is ...", "I was told they may not share": the words
            # said are read; "For my video I need ...": what it is for
            # a lead may follow another ("the organisers told me today's goal is ...")
            start, led = lo, True
            while led:
                led = False
                for pattern in (_TOLD, _WATCHER, _WHY_ASKING, _FRAMING, _OWN_LEAD, _WHEN_RUN):
                    m = w.find(_SO + r"(?:" + pattern + ")", start, hi, free=True)
                    if m and m[0][0] == start and m[0][1] < hi and (pattern != _OWN_LEAD or w.tokens[m[0][1]] in ("and", "so", "but")):
                        out.append((start, m[0][1]))
                        w.use(start, m[0][1])
                        start, led = m[0][1], True
                        if re.fullmatch(_META, w.joined(start, hi)):  # "the press office said I could send a request directly"
                            out.append((start, hi))
                            w.use(start, hi)
                            led = False
                        break

    # "..., which is kind of why I'm asking", "..., if it's not too much trouble, ...": said of the request
    for a, b, _m in w.find(_META, free=True):
        if (a == 0 or w.tokens[a - 1] in _BOUNDS) and (b == n or w.tokens[b] in _BOUNDS):
            out.append((a, b))
            w.use(a, b)
    for a, b, _m in w.find(_WHY, free=True):
        if b == n or w.tokens[b] in _BOUNDS:
            out.append((a, b))
            w.use(a, b)
    for a, b, _m in w.find(_HEADING, free=True):
        # at the start, or after a greeting ("Hi all, just a quick one: ...")
        if (a == 0 or (w.tokens[a - 1] in _BOUNDS and all(u or t in _BOUNDS for t, u in zip(w.tokens[:a], w.used[:a], strict=True)))) \
                and not _carries_work(re.sub(r"^(?:please|kindly|nothing)\s+", "", w.joined(a, b)), frozenset()):  # ("Please note the following:", "Nothing fancy:")
            out.append((a, b))
            w.use(a, b)
    # "Best, Tom": a sign-off of one word with a name, as a line of its own
    if n in (3, 4) and w.tokens[0] == "best" and w.tokens[1] == "," and not any(w.used) and all(t.isalpha() for t in w.tokens[2:]):
        out.append((0, n))
        w.use(0, n)
    # "Best regards, Henrik": a name after the sign-off that ends the message
    for k, (a, b) in enumerate(out):
        if b < n and w.tokens[b] == "," and re.fullmatch(_THANKS, w.joined(a, b)) and _SIGNATURE.fullmatch(w.source(b + 1, n)):
            out[k] = (a, n)
            w.use(a, n)
    return [w.source(a, b) for a, b in sorted(out)]


#: the words a clause's subject opens with, after a reason's "as"
_SUBJECTS = frozenset({"the", "it", "it's", "they", "they're", "there", "there's", "we", "we're", "our", "this", "that", "its", "their", "a", "an",
                       "i", "i'm", "you", "my", "your", "both", "each", "every", "one", "these", "those", "only"})
#: what opens a reason or a consequence said with a rule or an order
_BECAUSE = frozenset({"because", "since", "cause", "cos", "so", "otherwise"})
#: a reason that says what a robot cannot do may mean less work: never a remark
_UNABLE = re.compile(r"\b(?:broken|unavailable|offline|dead|flat|missing|faulty|fails|failed|failing|down|disabled)\b|"
                     r"(?:not|n't)\s+(?:working|available|functioning|charged)|out of (?:order|service|battery)")
#: a verb of doing work in a consequence ("so the IR robot does the near one") makes it a request
_DOES_WORK = re.compile(r"\b(?:do|does|did|doing|handle|handles|handling|cover|covers|covering|take|takes|taking|get|gets|getting|grab|grabs|"
                        r"snap|snaps|shoot|shoots|run|runs|perform|performs|use|uses|using|visit|visits)\b")
_NOUN_SAID = re.compile(r"\b(?:the|these|those|my|our|your|its|their|any|some|a|an)\s+(?:" + _INSPECTING.pattern + ")")


def _with_rule_or_order(w: Words, lo: int, hi: int, robot_names: tuple[str, ...]) -> bool:
    """Does the clause lo..hi-1 say a rule or an order (what a reason after it explains)?"""
    text = w.joined(lo, hi)
    return any(t in CONSTRAINT_WORDS for t in w.tokens[lo:hi]) or concept(text, robot_names) or re.search(r"\b(?:at a time|at once|per|in (?:that|this|the same|the given|the stated) (?:order|sequence))\b", text) is not None


def use_reasons(w: Words, robot_names: tuple[str, ...] = ()) -> list[str]:
    """Mark the reasons said after a rule or an order ("one robot at a time, because the bucket sits
    on a narrow ledge", "(..., otherwise the IR number means nothing)", "IR first, so the other dog's
    heat doesn't spoil the reading") and return them. A reason runs from its opening word to the end
    of its clause, and is one only when it holds no work, place, robot, order or rule word. A reason of room
    or harm the exclusivity frame reads itself (`reason`), checking it goes with the rule."""
    n = len(w)
    out: list[tuple[int, int]] = []
    bounds = [i for i, t in enumerate(w.tokens) if t in _BOUNDS]
    for i, t in enumerate(w.tokens):
        # ", as the other robot's heat would spoil the reading": "as" opens a reason only after a stop
        # and before the subject of its clause (not "as in the trial", "as well", "as before")
        as_reason = t == "as" and i > 0 and w.tokens[i - 1] in ",;(" and w.tokens[i + 1:i + 2] != [] and w.tokens[i + 1] in _SUBJECTS
        if (t not in _BECAUSE and not as_reason) or w.used[i] or i == 0:
            continue
        end = next((j for j in range(i + 1, n) if w.tokens[j] in ",;:()"), n)
        start = max([b for b in bounds if b < i], default=-1) + 1
        if start == i and start > 0:  # "..., because ...": the clause before the comma
            start = max([b for b in bounds if b < i - 1], default=-1) + 1
        body = w.joined(i, end)
        # words used already inside it are a statement of what stands at a place ("because the bucket
        # sits on a narrow ledge"): the remarks are read before any work, so nothing else is used yet
        if end == i + 1 or w.used[i] or any(re.search(r"\b(?:" + name + r")\b", body) for name in robot_names):
            continue
        again = restated(body)
        if again is None and not _with_rule_or_order(w, start, i, robot_names):
            continue
        if again is not None:
            # "because our risk assessment assumes a single machine per cell", "since only one of them is
            # involved anyway": the rule (or the leave) said before, said again; the rest holds nothing
            rest = body[:again[1][0]] + " " + body[again[1][1]:]
            if again[0] == leaning(w.joined(start, i), robot_names) and not (
                    _carries_work(rest, frozenset()) or _DECLINED.search(rest) or _DOES_WORK.search(rest) or _INSPECTING.search(rest)):
                out.append((i, end))
                w.use(i, end)
            continue
        if _carries_work(body, _REASON_FREE) or _DECLINED.search(body) or _UNABLE.search(body) or _DOES_WORK.search(body) \
                or _INSPECTING.search(_NOUN_SAID.sub(" ", body)):
            continue  # "so the VLM can describe it": work asked for, not a reason
        if reason(body, robot_names) is not None:
            continue  # "..., because the points are tight": read with the rule it must agree with
        out.append((i, end))
        w.use(i, end)
    return [w.source(a, b) for a, b in out]


#: a sense or an inspection named ("the VLM needs the IR results", "the photos need the heat data"); not the
#: words that name work only beside one of those ("only one robot", "the other side", "the data")
_GENERIC_WORK = frozenset({"one", "ones", "work", "part", "side", "half", "data", "info", "job", "jobs", "task", "tasks", "pass", "look",
                           "view", "read", "see", "saw", "seen", "sees", "test", "map", "maps", "log", "logs", "film", "exam"})
_WORK_NAMED = re.compile(r"\b(?:" + "|".join(re.escape(x) for x in sorted(
    {x for t in (*SENSE_MODIFIERS.values(), *SENSE_NOUNS.values()) for x in t} | set(inspect_noun_forms()) | set(inspect_verb_forms()), key=len, reverse=True)
    if x not in _GENERIC_WORK) + r")\b")


def use_worded_reasons(w: Words, robot_names: tuple[str, ...] = ()) -> list[str]:
    """Mark the reasons ("because ...") said after an order or a rule that still name work ("ALL thermal
    before ANY visual because the VLM needs the IR results") and return them: reported, never read as
    work of the request, nor taken as a remark (left after `use_reasons`, which takes those that hold none)."""
    n = len(w)
    out: list[str] = []
    bounds = [i for i, t in enumerate(w.tokens) if t in _BOUNDS]
    for i, t in enumerate(w.tokens):
        if t not in ("because", "cause", "cos") or w.used[i] or i == 0:
            continue
        end = next((j for j in range(i + 1, n) if w.tokens[j] in ",;:()"), n)
        start = max([b for b in bounds if b < i], default=-1) + 1
        if start == i and start > 0:
            start = max([b for b in bounds if b < i - 1], default=-1) + 1
        if end == i + 1 or any(w.used[i:end]) or not _with_rule_or_order(w, start, i, robot_names):
            continue
        body = w.joined(i, end)
        if not _WORK_NAMED.search(body) or restated(body) is not None or reason(body, robot_names) is not None or concept(body, robot_names):
            continue  # no work in it, or a rule's reason the exclusivity frame reads
        out.append(w.source(i, end))
        w.use(i, end)
    return out
