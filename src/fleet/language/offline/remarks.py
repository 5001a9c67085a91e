"""Remarks that carry no work: a clause of its own about the weather, the ground, a battery, the
urgency, a ticket number or a priority ("Weather fine, wind low, no rush", "Ticket #4471",
"Priority: low"). A clause is a remark only when every word of it is one of these: a topic the
domain gives no meaning (never a place, robot, sense, work, order, time or rule word) and its state.
Anything else in the clause (an unknown noun could be a place) leaves it to be reported."""

from __future__ import annotations

import itertools
import re

from fleet.language.offline.words import Words

_TOPIC = (r"(?:the\s+)?(?:weather|wind|winds|sky|skies|ground|terrain|floor|battery|batteries|battery level|charge|"
          r"visibility|lighting|conditions|forecast|comms|radio|signal|wifi|network|morale|coffee)")
_STATE = (r"(?:fine|good|ok|okay|low|calm|clear|dry|wet|damp|sunny|cloudy|overcast|windy|full|charged|normal|nominal|"
          r"moderate|great|nice|green|stable|strong|mild|decent|excellent|perfect|fair|light|weak|high)")
#: "weather fine", "Weather's fine", "the ground is dry", "battery ok", "sky clear"
_CONDITION = _TOPIC + r"(?:\s*'s|\s+is|\s+are|\s+looks?|\s+seems?)?(?:\s+(?:all|very|quite|pretty|fairly|mostly|looking))?\s+" + _STATE
#: "no rush", "take your time", "no hurry at all": no deadline (the schedule is as short as it can be anyway)
_URGENCY = (r"(?:there's\s+|there is\s+)?no\s+(?:rush|hurry|pressure|time pressure|deadline)(?:\s+(?:at all|today|on this))?|"
            r"take\s+(?:your|you're|ur)\s+time|whenever you are ready|whenever you're ready")
#: "Ticket #4471", "Ticket FLD-221", "Ref. 17", "Work order 88": the record the request is filed under
_RECORD = r"(?:ticket|ref|reference|work order|case|request)\s*(?:no\s*|#\s*)?(?:#\s*)?[a-z]*-?\d+[a-z0-9-]*"
#: "Priority: low", "priority normal": how the job ranks among others, nothing the schedule can use
_PRIORITY = r"priority\s*:?\s*(?:low|normal|medium|routine|standard)"
#: "For today the work is:", "Our job this morning is:", "The plan for today:": a heading that announces the job
_WHEN = r"(?:for today|today|this morning|this afternoon|tonight|now|for now|for this run|for this trial)"
_ANNOUNCE = (r"(?:" + _WHEN + r"\s*,?\s*)?(?:the|our|your|my)\s+(?:work|job|task|tasks|plan|mission|request|assignment|list)"
             r"(?:\s+" + _WHEN + r")?(?:\s+(?:is|are|will be|looks like|consists of))?\s*:")
#: who speaks: "Manager here", "This is the site lead speaking", "Safety officer says:", "As the operator, ..."
_ROLE = (r"(?:the\s+|your\s+|our\s+|a\s+|an\s+)?(?:safety\s+|site\s+|team\s+|field\s+|project\s+|mission\s+)?"
         r"(?:(?:base|ground|mission|ops)\s+)?(?:manager|supervisor|operator|pilot|lead|engineer|scientist|officer|control|base|ops|dispatch|"
         r"researcher|coordinator|chief|boss)")
_SPEAKER = r"(?:this is\s+)?" + _ROLE + r"\s+(?:here|speaking)"
_SAYS = r"(?:(?:the\s+)?" + _ROLE + r"\s+(?:says|said|reminds us|asks|wants us to know)(?:\s+that)?\s*:?|as\s+" + _ROLE + r"\s*,)"
#: "Notes: battery ok, sky clear": a heading of remarks only
_NOTES = r"(?:notes?|remarks?|conditions|status|comments?)\s*:"

_REMARK = re.compile(r"(?:" + "|".join((_CONDITION, _URGENCY, _RECORD, _SPEAKER)) + r")")
_BOUNDS = frozenset(",;:()-–—")


def use_remarks(w: Words) -> None:
    """Mark the clauses of a sentence that are remarks, when no reader used any of their words."""
    n = len(w)
    for a, b, _m in w.find(_PRIORITY, free=True):
        if (a == 0 or w.tokens[a - 1] in _BOUNDS) and (b == n or w.tokens[b] in _BOUNDS):
            w.use(a, b)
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
    # "Notes: battery ok, sky clear": the heading of a run of remarks to the sentence's end
    for a, b, _m in w.find(_NOTES, free=True):
        if b < n and all(w.used[b:]):
            w.use(a, b)
