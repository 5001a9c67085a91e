"""A sentence as words that readers consume: what no reader consumed is what was not understood.

Every reader of the frame parser marks the words it used. At the end, a run of unused words that
carries meaning (anything but articles, politeness and other function words) is reported as an
unread span, and a constraint word ("only", "never", "before", "at a time", "next to" ...) left
unused is always reported, so a clause can never be dropped in silence. A run whose meaningful
words are all everyday asides ("my boss asked", "sorry", "lol": `asides`) is kept apart as a remark.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from fleet.language.offline.asides import is_agent, is_aside, is_hesitation, is_interjection, is_slip
from fleet.language.offline.senses import SENSE_MODIFIERS, SENSE_NOUNS, SENSE_VERBS


def _split(text: str) -> list[str]:
    return text.split()


#: a word (ids such as poi_1 and spot-ir included), a number, or one punctuation mark
_TOKEN = re.compile(r"[a-z0-9]+(?:[_'’.-][a-z0-9]+)*|[,;:()+&/\-–—]")

#: sense words that are hyphenated compounds of their own ("visible-light", "heat-map")
_SENSE_WORDS = frozenset(w for table in (SENSE_MODIFIERS, SENSE_NOUNS, SENSE_VERBS) for ws in table.values() for w in ws)
_SENSE_HEADS = frozenset(w for ws in SENSE_MODIFIERS.values() for w in ws)

#: "'s" that is not a possessive
_CONTRACTIONS = frozenset(_split("it's that's let's what's there's here's he's she's who's where's how's one's"))

#: words that carry no task, place or constraint of their own: articles, prepositions, pronouns,
#: auxiliaries, politeness, hedges, discourse markers and manner adverbs ("basically", "carefully")
FUNCTION_WORDS = frozenset(_split("""
a an the this that these those of at on in within inside for with from by to into onto over around across through via using
and or plus as well too also additionally so and/or & + / , ; : ( ) - – — 's '
i we you me us our my your it's its it is are was were be been being am do does did done doing
should must can could would will shall may might need needs needed want wants wanted like 'd 'll
have has had having get gets got getting let lets let's make makes making sure ensure ensuring please kindly thanks thank
just now here out there today right away ok okay go ahead some any one's their his her
robot robots spot spots dog dogs bot bots team unit units you're we're i'm they're today i'd we'd you'd i'll we'll you'll let's
basically actually really simply mainly generally essentially honestly literally anyway anyhow well alright though however pls plz own u ur thx thnx ty
maybe perhaps probably possibly ideally hopefully preferably quickly carefully safely properly gently efficiently strictly
promptly asap soon cheers hi hello hey guys folks team's robot's yourself ourselves try always
you've we've i've they've appreciate love welcome grateful there's here's
quick brief short detailed close closer careful good proper fresh new decent clear high-resolution high-res
equipped fitted outfitted respective
u ur
"""))

#: the value of a form's field left empty ("n/a", "none", "nil", "-", "(not applicable)"), to the end of its clause
NO_VALUE = r"\(?\s*(?:n\s*/\s*a|none|nil|nothing|not applicable|-|–|—)\s*\)?(?=\s*(?:[,;.)]|$))"

#: "Order: doesn't matter", "Order irrelevant", "sequence of the sites immaterial": an order said not to
#: matter as a form's field or a note's clause, to the end of its clause (checked by the frame reader
#: against the orders said, as "in any order" is)
ORDER_NOT_MATTERING = (r"(?:the\s+)?(?:order|ordering|sequence|sequencing)(?:\s+of\s+(?:the\s+)?(?:pois|points(?: of interest)?|places|"
                       r"locations|sites|stations|tasks|inspections|visits|jobs|checks))?(?:\s*:|\s+is)?\s+(?:(?:doesn't|doesnt|does not|don't|dont|"
                       r"won't|wont|will not) matter|(?:not|of no) (?:important|importance|relevant)|unimportant|irrelevant|immaterial|up to you)"
                       r"(?=\s*(?:[,;.)]|$))")

#: phrases that say nothing about the tasks: closers ("that's all", "nothing else": the list said is
#: the whole job, which the reading already is), hedges and polite frames ("if you can", "go ahead
#: and", "don't forget to"), read before the negation reader so "nothing" is not a negation
FILLER_PHRASES = (
    r"(?:and\s+)?(?:that's|that is|this is)\s+(?:(?:literally|really|basically|honestly|just)\s+)?(?:all|it|everything|the (?:whole|entire|full) (?:job|task|list|thing|request))(?!\s+(?:done|finished|complete|completed|over|ready)\b)(?:\s+(?:for now|for today|i need|we need|thanks))?|"
    r"(?:and\s+|but\s+)?nothing (?:else|more|further|beyond that)(?:\s+(?:is needed|needed|required|is required|for now|today|"
    # "Nothing further expected.", "nothing else is instructed": a report's or an order's closer
    r"(?:is\s+)?(?:expected|instructed|planned|scheduled)))?|"
    r"(?:only|just)\s+(?:this|that|so)\s+much(?=\s*(?:[,;.:)]|$))|no more than that|(?:exactly|precisely)(?=\s+(?:one|two|three|four|1|2|3|4|a single|this|that|these|those|the same)\b)(?!\s+(?:this|that|the same)\s+(?:order|sequence)\b)|(?:and\s+)?(?:no|nothing) (?:other|further|more|additional|extra) (?:work|tasks?|jobs?|inspections?|checks?|scans?|readings?|measurements?)"
    r"(?:\s+(?:(?:is|are)\s+)?(?:needed|required|necessary|wanted|authorised|authorized|requested|instructed|expected|planned|scheduled)"
    # "no other inspections are within scope", "no other tasks are part of this mission": the list said is the whole job
    r"|\s+(?:is|are)\s+(?:within|in)\s+(?:the\s+)?scope|\s+(?:is|are)\s+(?:part of|included in)\s+(?:this|the|today's)\s+(?:mission|job|request|plan|run|work order|audit|trial|session))?"
    r"(?!(?:\s+\S+){0,3}\s+(?:at|for|on|in|of)\b)|"
    # "I don't care about anything else", "we don't need anything more": a closer, as "nothing else"
    r"(?:(?:i|we)\s+)?(?:don't|do not|dont)\s+(?:care about|need|want|mind about)\s+anything\s+(?:else|more|further)(?=\s*(?:[,;.:)]|$))|"
    r"(?:go ahead and|make sure to|be sure to|remember to|don't forget to|do not forget to|try to|please|would you mind|could you|can you|would you|"
    r"will you|(?:is|would|will)\s+it\s+(?:be\s+)?(?:possible|feasible)(?=\s+(?:for|to)\b)|"
    # a letter's courtesy: "I should be obliged if the robots would ...", "we'd be grateful if you could ..."
    r"(?:i|we)\s*(?:should|would|'d)\s+be\s+(?:(?:most|very|much|greatly|so)\s+)?(?:obliged|grateful|thankful)\s+if(?:\s+(?:you|the robots|they)\s+(?:would|could|can))?|i'd like you to|i want you to|we want you to|we'd like you to|i need you to|we need you to|"
    r"when you get a chance|at your convenience|as soon as possible|as quickly as possible|as usual|as planned|as always|"
    r"(?:with|bearing|keeping|having)\s+(?:that|this|these|those|all that|all this)\s+in mind|(?:i am\s+|we are\s+|i'm\s+|we're\s+)?requesting|alike|"
    # a calendar deadline of the whole request ("by end of day", "by COB"): the plan is made for now
    r"by (?:the\s+)?(?:end of (?:the\s+)?(?:day|shift|business|working day|work day)|eod|cob|close of (?:business|play))|"
    # ", per the lab's standard procedure": whose rule the order or the rule is, nothing more of it
    r"(?:as\s+)?(?:per|according to|in line with|in accordance with)\s+(?:the|our|your|their)\s+(?:[a-z]+\s+'s\s+)?(?:(?:standard|usual|normal|safety|own|house)\s+)?"
    r"(?:procedures?|protocols?|policy|policies|rules|sop|guidelines|practice)(?=\s*(?:[,;.:)!]|$))|"
    r"in addition(?!\s+to\b)|by the end(?:\s+of\s+(?:the|today\s*'s|this)\s+(?:run|day|mission|session|trial))?(?=\s*,?\s*(?:i|we)\s+(?:want|need|would like|'d like)\b)|(?:,\s*)?(?:how copy|do you copy|copy that|roger(?: that)?|over and out)(?=\s*(?:[,;]|$))|(?:re|regarding)\s*:?\s*(?:today\s*'s|tomorrow\s*'s|this|the|our|your)\s+(?:run|trial|session|mission|test|job|sortie)(?=\s*,)|(?:for (?:clarity|the record|reference)|to be clear|just to be clear|to avoid confusion)(?=\s*,)|"
    r"for me|for us|thank you|many thanks|if you would|i think|i guess|i believe|as discussed|as agreed|in the field|on site|"
    r"(?:would|will|'d)(?:\s+(?:also|really|equally|still))? be (?:(?:also|really|very|equally)\s+)?(?:great|nice|good|ideal|perfect|appreciated|helpful|lovely|awesome|handy)|"
    # "we only care about POI 2": caring about a place is needing it ("don't care about" is a negation)
    # (not "the only one we care about", read with its place or reported)
    r"(?:(?<=\bwe )|(?<=\bi )|(?<=\bonly )|(?<=\bjust )|(?<=\bmostly ))(?<!\bone we )(?<!\bone i )(?<!\bones we )(?<!\bthat we )(?<!\bthat i )(?:care|cares) about|"
    # "we'd like a run where Spot-IR covers both POIs": the run is the work said after it
    r"(?<=\blike )a (?:run|trial|test|session|demo) (?:where|in which)|"
    r"(?:what\s+)?(?:we're|we are|i'm|i am|we were)\s+after|(?:what\s+)?(?:we're|we are|i'm|i am|we were)\s+(?:looking|hoping|asking)\s+for|"
    # framing of the request itself: "The goal is ...", "What I need from the team: ...", "... is what's needed", "Completion of ..."
    r"(?:the|my|our)\s+(?:goal|objective|aim|task|job|mission|request|plan|idea|ask)\s+(?:here\s+|today\s+|for today\s+)?is(?:\s+to)?|"
    # "goal for this run = ...", "Objective of this sortie is": the request's own heading, at its start
    r"^(?:the\s+|my\s+|our\s+)?(?:goal|objective|aim|mission|request|deliverable|task)\s+(?:for|of)\s+(?:this|the|today's|today 's)\s+"
    r"(?:run|session|sortie|mission|trial|shift|day|week|test|outing|job)\s+(?:is|will be)(?:\s+to)?|"
    r"what (?:i|we) (?:need|want|would like|'d like|require)(?:\s+(?:from|of)\s+(?:the team|you|the robots|you all|them))?(?:\s+is)?|"
    r"(?:is|are)\s+(?:what's|what is)\s+(?:needed|wanted|required|asked for)|(?:is|are)\s+what\s+(?:i|we)\s+(?:need|want|require)|"
    r"(?:the\s+)?(?:completion|execution|performance|delivery|carrying out) of|"
    r"about what (?:it|they|the robots?) (?:sees?|finds?|observes?|notices?)(?:\s+there)?|"
    # a question as the work: "describe what's at poi_1", "ask it what it sees at ...", "how hot poi_2 is"
    r"what(?:'s| is)(?=\s+(?:at|on|in|there)\b)|what(?=\s+(?:it|they|the robots?|each robot)\s+(?:sees?|finds?|observes?|notices?|detects?)\b)|"
    r"how(?=\s+(?:hot|warm|cold|cool)\b)|"
    # an order said not to matter adds none
    r"\(\s*(?:in\s+)?(?:any|whatever|whichever|either) (?:order|sequence)\s*\)|"
    r"in (?:any|whatever|whichever|either|no particular|any particular) (?:order|sequence)(?:\s+whatsoever|\s+at all)?(?:\s+(?:it|they|you|we|he|she)\s+(?:likes?|wants?|prefers?|chooses?|sees? fit)|"
    r"\s+(?:suits|fits|works for|is best for|is easiest for|is convenient for) (?:the (?:scheduler|planner|robots|team|system)|you|them|it)|\s+(?:is|works) (?:best|easiest|fastest))?|"
    # "only the rgb cam this time": which run the request is for, nothing of the work
    r"(?:for\s+|in\s+|during\s+|under\s+)?this\s+(?:time|time round|time around|session|sortie|cycle|shift|round|week|sprint|morning|afternoon|evening|trial|outing|"
    # "... is not required for this ticket": the record the request is filed under
    r"ticket|work order|job|phase)(?=\s*(?:[,;:.)]|$))|"
    r"(?:and\s+)?(?:(?:for|among|between)\s+the\s+(?:others|rest|other tasks|remaining ones|remaining tasks)\s*,?\s*)?no (?:ordering|order|sequencing|sequence)(?:\s+(?:between|among|across|of)\s+(?:the\s+)?(?:pois|points(?: of interest)?|places|locations|sites|tasks|inspections|robots))?(?=\s*(?:,|;|:|\)|$|and\b|but\b))|"
    r"(?:there are\s+)?no (?:ordering|order|sequence|sequencing|timing) (?:constraints?|requirements?|preferences?|rules?)|"
    # "with no other ordering": no order beyond those said, which is all the reading has
    r"(?:with\s+|and\s+)?no (?:other|further|additional|extra|more) (?:ordering|order|sequencing|sequence|timing|precedence)(?:\s+(?:constraints?|requirements?|rules?|restrictions?))?"
    r"(?=\s*(?:,|;|:|\)|$|and\b|but\b))|"
    # "an inspection of POI 1, meaning both its temperature and its appearance", "i.e. both kinds at
    # both places": the work said again in full (a narrower restatement, "i.e. just the photo", stays unread)
    r"(?:meaning|i\.e|ie|that is|namely)(?:\s*,)?(?=\s+(?:both|all|every|each)\b)|"
    # "No precedence imposed beyond that": the same, said after the orders
    r"no (?:ordering|order|sequencing|sequence|precedence)\s+(?:is\s+)?(?:imposed|required|needed|wanted|asked for)\s+(?:beyond|besides|other than) (?:that|this|those|these)(?=\s*(?:[,;:.)]|$))|(?:and\s+|otherwise\s+|beyond that\s+|apart from that\s+)?no (?:other|further|additional|extra) (?:constraints?|rules?|requirements?|restrictions?)|"
    # "the rest can happen whenever": no order beyond those said
    r"(?:and\s+|but\s+)?the rest (?:can|may|could) (?:happen|go|be done|come|run) (?:whenever|in any order|at any time|any time|as (?:it|they) (?:likes?|wants?|pleases?))|"
    r"(?:otherwise|beyond that|apart from that|besides that|other than that)\s*,?\s*no (?:constraints?|rules?|restrictions?|requirements?)(?=\s*(?:,|;|\.|\)|$))|"
    r"(?:the\s+)?(?:order|sequence) (?:doesn't|doesnt|does not|won't|wont|will not) matter|(?:the\s+)?(?:order|sequence) is (?:not important|unimportant|up to you)|"
    + ORDER_NOT_MATTERING + "|"
    # "Notes: n/a", "AOB: none", "Remarks: nil": a form's field of notes left empty says nothing (a field
    # of work, "Thermal: none", is a negation read elsewhere)
    r"(?:(?:additional|other|further|extra|special)\s+)?(?:notes?|comments?|remarks?|aob|any other business|misc|miscellaneous|"
    r"special instructions)\s*:\s*" + NO_VALUE + r"|"
    r"(?:otherwise|apart from that|other than that|besides that|beyond that|aside from that|for the rest)(?=\s*,|\s+\w))"
)

#: words a label before a colon is made of ("Safety rule:", "Important note:")
_LABEL_WORDS = frozenset(_split("note notes important constraint constraints rule rules requirement requirements task tasks plan reminder "
                                "ps nb job mission goal also please objective objectives aim deliverable deliverables request scope"))

#: nouns of the request itself, which "itself" after them only stresses ("the job itself")
_SAID_AGAIN = frozenset(_split("job work task request mission plan"))

#: the words of a heading over a list of rules or notes ("## Rules", "Safety notes"), read as a sentence of their own
_HEADING_NOUNS = frozenset(_split("rules rule constraints notes note remarks comments reminders restrictions"))
_HEADING_WORDS = _HEADING_NOUNS | {"safety", "house", "general", "other"}

#: a conditional that adds nothing: "if you can", "if possible", "if that is faster", "where possible"
_HEDGE = (r"(?:if|when|where|whenever|wherever) (?:possible|feasible|practical|practicable|convenient|needed|necessary|you can|you could|"
          r"we can|you like|you want|you wish|you have time|time allows|time permits)|as (?:needed|required|necessary)|"
          # "if that works for everyone": courtesy, not a condition of the work
          r"if (?:that|this|it) (?:works|is ok|is okay|is fine|suits)(?: for (?:you|everyone|everybody|all|all of you|the team|you all))?")


#: words that always change what a sentence means: reported when no reader used them
#: "Sequence:", "Order:": a label that says an order (read by the order readers, never framing)
_ORDER_NOUNS = frozenset(_split("order ordering sequence sequencing precedence"))

CONSTRAINT_WORDS = frozenset(_split("""
not no never don't dont doesn't didn't won't can't cannot mustn't shouldn't nothing none without except skip avoid
only single alone exclusive exclusively separately
before after then first firstly second last lastly until till once while when wait waits finished finish finishes
complete completed next afterwards afterward later prior followed earlier
beside besides near next together simultaneously concurrently parallel same share shared turns alternate alternating
"""))


@dataclass
class Words:
    """The words of one sentence with their places in it, and which of them a reader has used."""

    text: str
    tokens: list[str] = field(default_factory=list)
    spans: list[tuple[int, int]] = field(default_factory=list)
    used: list[bool] = field(default_factory=list)
    #: the runs `unread` left out because every meaningful word of them is an aside (as said)
    asides: list[str] = field(default_factory=list)

    @classmethod
    def of(cls, text: str) -> Words:
        w = cls(text)
        for m in _TOKEN.finditer(text.lower()):
            tok = m.group(0).replace("’", "'")
            if tok.endswith("'s") and tok not in _CONTRACTIONS:
                # a possessive is its noun and "'s": "POI 2's scan", "Spot A's turn", "each robot's camera"
                w.tokens.extend((tok[:-2], "'s"))
                w.spans.extend(((m.start(), m.end() - 2), (m.end() - 2, m.end())))
                continue
            parts = tok.split("-")
            if len(parts) > 1 and tok not in _SENSE_WORDS and (parts[0] in _SENSE_HEADS or (parts[0] in _SENSE_WORDS and parts[1] == "and")) \
                    and all(p.isalpha() for p in parts):
                # "a heat-signature sweep", "the IR-camera", "a picture-and-temperature check": as if written apart
                pos = m.start()
                for p in parts:
                    w.tokens.append(p)
                    w.spans.append((pos, pos + len(p)))
                    pos += len(p) + 1
                continue
            w.tokens.append(tok)
            w.spans.append((m.start(), m.end()))
        w.used = [False] * len(w.tokens)
        return w

    def __len__(self) -> int:
        return len(self.tokens)

    def joined(self, lo: int = 0, hi: int | None = None) -> str:
        return " ".join(self.tokens[lo:hi])

    def use(self, lo: int, hi: int) -> None:
        for i in range(max(lo, 0), min(hi, len(self.tokens))):
            self.used[i] = True

    def source(self, lo: int, hi: int) -> str:
        """The sentence's own text of tokens lo..hi-1."""
        if lo >= hi:
            return ""
        return self.text[self.spans[lo][0]:self.spans[hi - 1][1]]

    def find(self, pattern: str, lo: int = 0, hi: int | None = None, *, free: bool = False) -> list[tuple[int, int, re.Match[str]]]:
        """Token ranges [a, b) where `pattern` matches whole words of tokens lo..hi-1 (with `free`,
        within each run of unused words only), left to right, not overlapping."""
        hi = len(self.tokens) if hi is None else hi
        if free:
            out: list[tuple[int, int, re.Match[str]]] = []
            i = lo
            while i < hi:
                if self.used[i]:
                    i += 1
                    continue
                j = i
                while j < hi and not self.used[j]:
                    j += 1
                out.extend(self.find(pattern, i, j))
                i = j
            return out
        starts: dict[int, int] = {}
        pos = 0
        parts = []
        for i in range(lo, hi):
            starts[pos] = i
            parts.append(self.tokens[i])
            pos += len(self.tokens[i]) + 1
        s = " ".join(parts)
        ends = {p + len(self.tokens[i]): i + 1 for p, i in starts.items()}
        found = []
        for m in re.finditer(r"(?<![\w'])(?:" + pattern + r")(?![\w'])", s):
            text = m.group(0)
            a = m.start() + len(text) - len(text.lstrip())
            b = m.end() - (len(text) - len(text.rstrip()))
            if a not in starts or b not in ends or b <= a:
                continue
            if any(not _on_words(m, g, starts, ends) for g in range(1, (m.re.groups or 0) + 1)):
                continue  # a part of the pattern matched inside a word ("the" + "ir" in "their")
            found.append((starts[a], ends[b], m))
        return found

    def use_fillers(self) -> None:
        """Mark the phrases that say nothing about the tasks (`FILLER_PHRASES`, hedges)."""
        for pattern in (FILLER_PHRASES, _HEDGE):
            for a, b, _m in self.find(pattern, free=True):
                self.use(a, b)

    def use_framing(self) -> None:
        """After every reader: a label before a colon ("Safety rule:", "Heads up:") and a conditional
        clause ("if that is faster", "if it helps") whose words no reader used and that hold no
        constraint word or number say nothing themselves."""
        n = len(self.tokens)
        if n and not any(self.used) and all(t in _HEADING_WORDS or not meaningful(t) for t in self.tokens) \
                and any(t in _HEADING_NOUNS for t in self.tokens):
            self.use(0, n)  # "## Rules", "Notes" on a line of its own: the heading of the lines under it
            return
        for i, t in enumerate(self.tokens):
            # "on POI 1 itself", "the job itself is just photos": the word said again for weight ("by
            # itself", "to itself" are read with a rule or an only)
            if t == "itself" and not self.used[i] and i > 0 and self.used[i - 1] and (
                    self.tokens[i - 1].isdigit() or re.fullmatch(r"[a-z]+_\d+", self.tokens[i - 1]) or self.tokens[i - 1] in _SAID_AGAIN):
                self.use(i, i + 1)
        colons = [i for i, t in enumerate(self.tokens) if t == ":"]
        if colons and colons[0] <= 3 and all((not self.used[i] or self.tokens[i] in _LABEL_WORDS) and self.tokens[i] not in CONSTRAINT_WORDS
                                             and self.tokens[i] not in _ORDER_NOUNS and not self.tokens[i].isdigit() for i in range(colons[0])):
            self.use(0, colons[0] + 1)
        for i, t in enumerate(self.tokens):
            if t != "if" or self.used[i]:
                continue
            j = i + 1
            while j < n and self.tokens[j] not in ",;:()" and not self.used[j]:
                j += 1
            body = self.tokens[i + 1:j]
            if 0 < len(body) <= 6 and not any(x in CONSTRAINT_WORDS or x[:1].isdigit() for x in body):
                self.use(i, j)

    def unread(self, lo: int = 0, hi: int | None = None) -> list[tuple[int, int]]:
        """Runs of unused words in lo..hi-1 that hold a meaningful word (punctuation and function
        words at either end trimmed); a run of asides only goes to `asides` instead."""
        hi = len(self.tokens) if hi is None else hi
        out: list[tuple[int, int]] = []
        i = lo
        while i < hi:
            if self.used[i] or not meaningful(self.tokens[i]):
                i += 1
                continue
            j = i
            while j < hi and not self.used[j] and self.tokens[j] not in ",;:()":
                j += 1
            out.append((i, j))
            i = j
        # runs that differ only by function words between them are one span
        merged: list[tuple[int, int]] = []
        for a, b in out:
            while b > a and not meaningful(self.tokens[b - 1]):
                b -= 1
            if merged and all(not meaningful(t) or False for t in self.tokens[merged[-1][1]:a]) and \
                    all(not self.used[k] for k in range(merged[-1][1], a)) and not any(t in ",;:" for t in self.tokens[merged[-1][1]:a]):
                merged[-1] = (merged[-1][0], b)
            else:
                merged.append((a, b))
        out = []
        for a, b in merged:
            # asides only, and not glued to a word a reader took ("nephew first", "the thermal kind":
            # the word may belong to what was read)
            # (laughter, chat fillers and thanks belong to no word beside them: "the cold one lol")
            interjection = all(is_interjection(t) or is_hesitation(t) for t in self.tokens[a:b] if meaningful(t)) and (
                not any(is_slip(t) for t in self.tokens[a:b]) or self._pause_only(a, b))
            glued = not interjection and ((a > 0 and self.used[a - 1] and meaningful(self.tokens[a - 1])) or (
                b < len(self.tokens) and self.used[b] and meaningful(self.tokens[b])) or self._after_constraint(a))
            # "POI 1, sorry, POI 2": an apology or a hesitation before more of the request may take back what it follows
            glued = glued or (any(is_slip(t) for t in self.tokens[a:b])
                              and any(u and meaningful(t) for t, u in zip(self.tokens[b:], self.used[b:], strict=True))
                              and not self._pause_only(a, b))
            # "my nephew will photograph POI 1": a person in a clause with read words may be who does the work
            glued = glued or (any(is_agent(t) for t in self.tokens[a:b]) and self._clause_read(a, b))
            if not glued and all(is_aside(t) for t in self.tokens[a:b] if meaningful(t)):
                if self.source(a, b) not in self.asides:
                    self.asides.append(self.source(a, b))
            else:
                out.append((a, b))
        return out


    def _pause_only(self, a: int, b: int) -> bool:
        """Are the slips of tokens a..b-1 pauses for thought that take nothing back: hesitations with
        nothing read before them in the sentence, or before "and" ("oh and ...")?"""
        if not all(is_hesitation(t) for t in self.tokens[a:b] if is_slip(t)):
            return False
        before = [t for t in self.tokens[max(a - 2, 0):a] if t != ","][-1:]
        return not any(u and meaningful(t) for t, u in zip(self.tokens[:a], self.used[:a], strict=True)) or \
            [t for t in self.tokens[b:b + 2] if t != ","][:1] in (["and"], ["also"], ["plus"]) or (  # ("the cone, eh, and the bucket")
                # "and, uh, no sharing", "in, um, two metre legs": after a word that needs more, nothing is finished to take back
                bool(before) and before[0] in _NEEDS_MORE)

    def _after_constraint(self, a: int) -> bool:
        """Is the nearest meaningful word before token a, past function words, a constraint word a
        reader took ("then the party", "only the boss")? It may have been said of the words at a."""
        k = a - 1
        while k >= 0 and not meaningful(self.tokens[k]) and self.tokens[k] not in ",;:()":
            k -= 1
        return k >= 0 and self.used[k] and self.tokens[k] in CONSTRAINT_WORDS

    def _clause_read(self, a: int, b: int) -> bool:
        """Does the clause around tokens a..b-1 (to the nearest , ; : or parenthesis) hold a used meaningful word?"""
        lo, hi = a, b
        while lo > 0 and self.tokens[lo - 1] not in ",;:()":
            lo -= 1
        while hi < len(self.tokens) and self.tokens[hi] not in ",;:()":
            hi += 1
        return any(self.used[k] and meaningful(self.tokens[k]) for k in range(lo, hi))


#: words that cannot end a phrase: a hesitation right after one takes nothing back
_NEEDS_MORE = frozenset(_split("and or but then so plus also in on at of to for with by from into the a an"))


def _on_words(m: re.Match[str], g: int, starts: dict[int, int], ends: dict[int, int]) -> bool:
    """Does group g of a match begin and end at word boundaries (blanks at its ends aside)?"""
    text = m.group(g)
    if not text or not text.strip():
        return True
    a = m.start(g) + len(text) - len(text.lstrip())
    b = m.end(g) - (len(text) - len(text.rstrip()))
    return a in starts and b in ends


def meaningful(token: str) -> bool:
    """Could the word change the task graph (anything but punctuation and function words)?"""
    if token in CONSTRAINT_WORDS:
        return True
    return token not in FUNCTION_WORDS and not re.fullmatch(r"[,;:()+&/\-–—.]", token)
