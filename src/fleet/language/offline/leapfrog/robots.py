"""The robots of an advance: robot ids as people write them, robots named by their profiles, and
which robots advance."""

from __future__ import annotations

import re

from fleet.language.offline.leapfrog.spec import Advance
from fleet.language.offline.state import ParseState
from fleet.language.offline.words import Words


def robot_patterns(st: ParseState) -> list[tuple[str, str]]:
    """(pattern, robot id) for robot ids as people write them ("spot_a", "Spot A", "spot-a")."""
    out = []
    for r in st.team.robots:
        parts = [p for p in re.split(r"[_\-\s]+", r.id.lower()) if p]
        out.append((r"[-_ ]?".join(re.escape(p) for p in parts), r.id))
        if len(parts) == 2 and len(parts[1]) <= 2:
            # "spot_a" is also "robot A", "unit A", "Spot A"
            out.append((r"(?:robot|unit|spot|agent|rover|dog)[-_ ]?" + re.escape(parts[1]), r.id))
    out.extend(_profile_patterns(st))
    return sorted(out, key=lambda x: -len(x[0]))


def _profile_patterns(st: ParseState) -> list[tuple[str, str]]:
    """(pattern, robot id) for a robot named by what only its profile says: "the left-lane robot",
    "the Spot in the right lane" (profiles "Spot quadruped, left lane" and "..., right lane")."""
    words = {r.id: re.findall(r"[a-z]{3,}", (r.profile or "").lower()) for r in st.team.robots}
    out = []
    for r in st.team.robots:
        mine = words[r.id]
        others = set().union(*(set(ws) for rid, ws in words.items() if rid != r.id)) if len(words) > 1 else set()
        for k, word in enumerate(mine):
            if word in others or any(word in ws for rid, ws in words.items() if rid != r.id):
                continue
            noun = mine[k + 1] if k + 1 < len(mine) and mine[k + 1] in others else None  # "left lane": the word it qualifies
            said = re.escape(word) + (r"(?:[-\s]+" + re.escape(noun) + r")?" if noun else "")
            head = r"(?:robot|spot|one|unit|quadruped|rover|dog)"
            out.append((r"(?:the\s+)?" + said + r"(?:\s+" + head + r")?", r.id))
            out.append((r"(?:the\s+)?" + head + r"\s+(?:in|on|of)\s+the\s+" + said, r.id))
    return out



def who_moves(st: ParseState, spec: Advance, w: Words, robots: list[tuple[str, str]]) -> bool:
    """"Only spot_b: ...", "just spot_a advances", "spot_a stays where it is", "spot_b doesn't move"."""
    found = False
    for pat, rid in robots:
        for a, b, _m in w.find(r"(?:only|just|solely)\s+(?:" + pat + r")(?=\s*(?::|,|$|advances?|moves?|goes|should|will|bounds?))", free=True):
            w.use(a, b)
            spec.only.append(rid)
            found = True
        for a, b, _m in w.find(r"(?:while\s+|and\s+)?(?:" + pat + r")\s+(?:(?:stays?|remains?|waits?|holds?)\s+(?:where it is|put|in place|at (?:its|the) start|behind|still|back|home)|"
                               r"(?:doesn't|does not|won't|will not|should not|shouldn't|must not|never)\s+(?:move|advance|go)|stays?|remains?)(?=\s*(?:,|;|$|\.))", free=True):
            w.use(a, b)
            spec.staying.append(rid)
            found = True
    return found
