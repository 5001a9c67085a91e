"""What the speaker says the team is: "I have two robots, one with a thermal camera and one with a
normal camera", "There are two robots", "the infrared camera is on Spot-IR". Such a clause asks
for no work; it is read and used up when it agrees with the team file and reported when it does
not, so a wrong picture of the team is never passed over."""

from __future__ import annotations

import re

from fleet.language.offline.frames.lexicon import SENSE_ALT
from fleet.language.offline.senses import Senses, sense_of_word
from fleet.language.offline.words import Words
from fleet.model import Mission

_COUNT = {"one": 1, "two": 2, "three": 3, "four": 4, "1": 1, "2": 2, "3": 3, "4": 4, "both": 2, "the two": 2, "a pair of": 2}
_ROBOTS = r"(?:robots|spots|dogs|units|machines)"
_SENSED = r"((?:" + SENSE_ALT + r"|normal|regular|ordinary|plain)(?:\s*(?:/|-|and)\s*(?:" + SENSE_ALT + r"))*)"
_GEAR = r"(?:\s+(?:camera|cam|sensor|imager|vision model|model))?"
#: "one with a thermal camera and one with a normal camera", "one with IR, the other with RGB"
_EACH = (r"\s*(?:,|:|-)?\s*one\s+(?:with|has|carries|carrying)\s+(?:an?\s+|the\s+)?" + _SENSED + _GEAR
         + r"\s*(?:,|and|,\s*and)\s*(?:one|the other(?: one)?)\s+(?:with|has|carries|carrying)\s+(?:an?\s+|the\s+)?" + _SENSED + _GEAR)
_HAVE = (r"(?:(?:i|we)\s+(?:have|have got|got|are using|will be using|use)|(?:i've|we've|you've)\s+got|there\s+(?:are|'re)|you\s+have)\s+"
         r"(two|three|four|2|3|4|both|the two|a pair of)\s+" + _ROBOTS + r"(?:\s+(?:here|today|available|on the team|in the team))?")
#: "There are two places I think, and two robots": the robots said after the places of a statement
#: of what there is (only in a sentence that opens as one)
_AND_HAVE = (r"(?:and|plus)\s+(two|three|four|2|3|4|both|the two|a pair of)\s+" + _ROBOTS)
_STATEMENT = re.compile(r"(?:there are|there're|(?:i|we) have|(?:i|we) have got|(?:i|we)'ve got)\b")
#: a camera word that means the visual one when no sense is said ("a normal camera")
_PLAIN = frozenset({"normal", "regular", "ordinary", "plain"})


def _sense(said: str) -> str | None:
    words = re.split(r"[\s/-]+", said.strip())
    if any(w in _PLAIN for w in words):
        return "visual"
    found = {s for s in (sense_of_word(w) for w in words) if s is not None}
    return found.pop() if len(found) == 1 else None


def read_team_facts(w: Words, team: Mission, senses: Senses) -> list[tuple[str, str]]:
    """Use up the statements of the team in the sentence that agree with the team file; return the
    ones that do not, with why."""
    out: list[tuple[str, str]] = []
    # (the lead "we have" may be taken as the speaker's framing already: the rest has to be free)
    found = w.find(_HAVE + r"(?:" + _EACH + r")?")
    if _STATEMENT.match(w.joined()):
        found += [(a, b, m) for a, b, m in w.find(_AND_HAVE + r"(?:" + _EACH + r")?") if w.tokens[a - 1:a] == [","]]
    for a, b, m in found:
        count_at = a + len(re.split(r"\s+", m.group(0)[:m.start(1) - m.start(0)].strip()))
        if any(w.used[count_at:b]) or (a > 0 and w.tokens[a - 1] not in (",", ";", ":", "(", "and", "so", "ok", "okay")):
            continue  # "... before we have two robots ...": not a statement that opens its clause
        n = _COUNT[m.group(1)]
        said = w.source(a, b)
        if n != len(team.robots):
            out.append((said, f"{n} robots were said; the team has {len(team.robots)}"))
            w.use(a, b)
            continue
        if m.group(2) is not None:
            each = [_sense(m.group(2)), _sense(m.group(3))]
            owners = [[r for r, ss in senses.of_robot.items() if s in ss] for s in each]
            if None in each or any(len(o) != 1 for o in owners) or owners[0] == owners[1]:
                out.append((said, "the robots said are not the team's: say what each should do"))
                w.use(a, b)
                continue
        w.use(a, b)
    return out
