"""Why the robots take turns, when the instruction says so: "The floor tracking system can only
follow one moving robot at a time, so they have to take turns", "To keep one robot stationary as an
anchor for the other, the two must alternate", "so that the stationary robot can film the moving
one". A reason asks for nothing the alternation does not already ask for; it is passed over only
when alternation is asked for elsewhere and the reason restates it (one robot moving at a time, one
stationary), and never when it holds a number, a robot or a negation (a reason that could change
the reading is reported)."""

from __future__ import annotations

import re

from fleet.language.offline.leapfrog.spec import Advance
from fleet.language.offline.words import Words

#: the words that begin a reason, anywhere in a clause ("take turns so that ...") ...
_LEADS = re.compile(r"(?:so that|so as to|in order to|in order that|because|since|given that|seeing that|to keep|to let|to allow|to make sure|to ensure|"
                    r"to avoid|the (?:reason|point|idea|purpose)\b|for (?:that|this) reason)\b")
#: ... or only at its start ("as only one can be tracked", "that way")
_OPENS = re.compile(r"(?:as|(?:and\s+)?that way|this way)\b")
#: a clause that follows a reason, by its first words: "..., so they have to take turns"
_FOLLOWS = re.compile(r"(?:so(?! that\b| as\b)|which is why|that's why|that is why|hence|therefore|thus)\b")
#: what restates alternation: one robot moving at a time, the other still
_RESTATES = re.compile(r"\bone (?:\w+ ){0,4}at a (?:time|go)\b|\bonly one (?:\w+ ){0,3}(?:moving|moves|in motion)\b|\bstationary\b|\bstands? still\b|"
                       r"\bkeeps? watch\b|\boverwatch\b|\banchor\b|\bthe moving one\b|\bwhile the other(?: one| robot)? (?:moves|is moving|advances|goes)\b")
_NEGATION = frozenset({"not", "no", "never", "neither", "nor", "without", "cannot", "none", "nothing"})
_BOUNDS = frozenset(",;:()")


def reasons(spec: Advance, w: Words, robots: list[tuple[str, str]]) -> None:
    """Pass over the clauses of `w` that give the reason for an alternation asked for elsewhere."""
    if not (spec.alternate or spec.implied) or spec.independent:
        return
    clauses, lo = [], 0
    for k, t in enumerate([*w.tokens, ","]):
        if t in _BOUNDS:
            if k > lo:
                clauses.append((lo, k))
            lo = k + 1
    for i, (lo, b) in enumerate(clauses):
        after = w.joined(*clauses[i + 1]) if i + 1 < len(clauses) else ""
        if _FOLLOWS.match(after) or _OPENS.match(w.joined(lo, b)):
            a: int | None = lo
        else:
            a = next((k for k in range(lo, b) if _LEADS.match(w.joined(k, b))), None)
        if a is None:
            continue
        text = w.joined(a, b)
        if not _RESTATES.search(text) or all(w.used[a:b]):
            continue
        tokens = w.tokens[a:b]
        if any(t[:1].isdigit() or t in _NEGATION or t.endswith("n't") for t in tokens) or any(w.find(r"(?:" + pat + r")", a, b) for pat, _rid in robots):
            continue
        w.use(a, b)
