"""The offline front-end: a deterministic parser for controlled English.

Pipeline: sentences -> clauses (split at ordering words and at a new verb) -> one action frame per
clause (verb, objects, source, destination, next-to) -> grounded operations -> a task graph with
dependencies from ordering words ("first ... then ...") and from object continuity (a later step
on the same object waits for the earlier one). Every clause that yields nothing is returned as an
unparsed span; clauses recognised as framing ("Help me prepare a snack.") or as no-ops produce a
warning instead, so nothing is silently dropped.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field
from typing import Any

from fleet.language.offline.grounding import Place, World, room_phrases, same_room_class
from fleet.language.offline.lexicon import (
    ALL_WORDS,
    ANOTHER,
    CONTAINERS,
    DETERMINERS,
    FILLERS,
    FRAMING,
    NUMBERS,
    OBJECT_GROUPS,
    ORDER_AFTER,
    ORDER_FIRST,
    PHRASAL,
    POWER_VERBS,
    PRONOUNS,
    QUALIFIER_ROOMS,
    ROOMS,
    TOY_CLASSES,
    VERB_FORMS,
    VERBS,
    slug,
)
from fleet.language.offline.typos import CORRECTABLE_EXTRA, correct_typos
from fleet.model import Mission
from fleet.model.scene import Scene


@dataclass
class Op:
    """One grounded step: becomes one task."""

    kind: str  # move | clean | fill | power_on | power_off | open | close | inspect_visual | inspect_thermal | navigate | advance
    obj: str | None = None  # object id (move, fill, object states)
    target: str | None = None  # place id: destination, the thing acted on, or where to inspect/go
    relation: str = "on"  # move: on | within | floor
    next_to: str | None = None
    source: str | None = None
    group: int = 0
    desc: str = ""
    extra: dict[str, Any] = field(default_factory=dict)
    after: list[int] = field(default_factory=list)  # indexes of ops this one must follow


@dataclass
class ParseOutput:
    ops: list[Op]
    unparsed: list[str]
    warnings: list[str]
    #: resource id -> capacity, and which ops use which resource (by op index)
    resources: dict[str, int] = field(default_factory=dict)
    uses: dict[int, list[str]] = field(default_factory=dict)
    extra_locations: dict[str, tuple[float, float]] = field(default_factory=dict)


# ------------------------------------------------------------------------------------------------
# text helpers

_ROOM_RE = "|".join(re.escape(r) for r in room_phrases())
_VERB_ALT = "|".join(sorted((re.escape(f) for f in VERB_FORMS), key=len, reverse=True))
_NEXT = r"next to|close to|near to|near|beside|besides|by the side of|adjacent to|alongside"
_PREP = re.compile(
    r"\b(on top of|" + _NEXT + r"|in front of|out of|inside of|onto|into|inside|within|from|to|on|in|at|with|for|so that|so|by|under|behind)\b"
)
_BARRIER = re.compile(
    r"(?:,|;)?\s*\b(?:and then|after all (?:this|that)|after that|afterwards|afterward|then|finally|lastly|subsequently|(?<!the )next(?!\s+to))\b,?\s*"
)
_REPORT_NOUN = r"(?:make|do|write up|draw up|put together|prepare|produce|create|send|give|deliver|generate|file|submit|provide)\s+(?:an?\s+|the\s+|one\s+)?(?:\w+\s+)?(?:reports?|summary|summaries|write-ups?)\b"
_VERB_SPLIT = re.compile(r"(?:\s+(?=placing\b|arranging\b|setting\b)|,?\s*as well as\s+|,\s*(?:and\s+)?(?:also\s+)?|\s+and\s+(?:also\s+)?|\s+also\s+)(?=(?:(?:help me|please|could you|can you|let's|lets)\s+)?(?:" + _VERB_ALT + r")\b|" + _REPORT_NOUN
                         + r"|give (?:it|them|\w+ \w+) an? (?:\w+ )?(?:clean|wash|wipe|scrub|rinse)\b|(?:put|pour|add) (?:some )?water\b)")
_SPEAKER = re.compile(
    r"^(?:so that i can|so i can|so that we can|so we can|i'll|i will|i can|i'm going to|i am going to|we'll|we will|we can|you can|and|"
    r"(?:i|we|you)(?=\s+(?:" + "|".join(sorted(VERB_FORMS, key=len, reverse=True)) + r")\b))\s+"
)
_NUM = re.compile(r"^(\d+)\s+")
#: finite verbs that make a clause a statement ("Guests are coming"), not an order
_FINITE = frozenset({"is", "are", "was", "were", "will", "would", "have", "has", "had", "can", "could", "should", "must",
                     "weren't", "aren't", "isn't", "wasn't", "won't", "don't", "doesn't", "didn't", "am", "be"})

_PLACE_WORD = r"(point of interest|points of interest|poi|pois|point|points|location|locations|place|places|site|sites|room|rooms|target|targets|spot|spots)"
_AT_ONCE = r"(?:\s+(?:at (?:a|one|any|the same|once|any one|any given) time|at once|simultaneously|concurrently))?"
_LEAD = r"(?:(?:,|;|:)?\s*(?:and|but|with|while|so|making sure|ensuring|ensure|make sure|such that|provided|keeping|keep)?\s*(?:that\s+)?)"
#: capacity constraints (regex, rule): "poi" makes every point of interest a capacity-1 resource,
#: "location" every location, "auto" POIs when the team has any, else every location.
_CAPACITY: tuple[tuple[re.Pattern[str], str], ...] = tuple((re.compile(_LEAD + rx), rule) for rx, rule in (
    (r"\b(?:there (?:can|should|must|may|will) (?:only )?be |allow(?:ing)? |with |have )?(?:only|at most|just|no more than|a maximum of|max(?:imum)?)\s+(?:one|1|a single)\s+(?:robot|agent|spot|unit|machine)s?\s+"
     r"(?:(?:may|can|should|must|is allowed to|are allowed to|at a time) )?(?:be |work |operate |stand )?(?:allowed )?(?:at|per|in|on|inside) (?:a|each|any|the|one|every|any one|a given|any given|an?)\s+(?:single\s+)?"
     + _PLACE_WORD + _AT_ONCE + r"\b", "poi_or_loc"),
    (r"\b(?:(?:only|at most|just|max(?:imum)?)\s+)?(?:one|a single|1)\s+(?:robot|agent|spot)\s+(?:at a time\s+)?(?:per|at each|at a|at any|on each|in each|for each)\s+" + _PLACE_WORD + _AT_ONCE + r"\b", "poi_or_loc"),
    (r"\b(?:never|no|do not (?:put|send|have|let|allow)|don't (?:put|send|have|let|allow)|avoid(?: having)?|without)\s+(?:letting\s+|allowing\s+|having\s+|putting\s+|sending\s+)?(?:two|2|both|multiple|more than one)\s+(?:robots?|agents?|spots?)\s+"
     r"(?:(?:may|can|should|must|will|are allowed to|are|is|ever|to) )?(?:(?:be|go|work|operate|stand) (?:at|on|in|to|inside)|at|on|in|inside|occupy|share|visit|use)\s+(?:the same|one|a single|any single|a|one and the same)\s+" + _PLACE_WORD + _AT_ONCE + r"\b", "poi_or_loc"),
    (r"\b(?:the\s+)?(?:robots?|agents?|spots?) (?:must|should|may|can|will) (?:not|never) (?:share|occupy|be at) (?:a|the same|one)\s+" + _PLACE_WORD + _AT_ONCE + r"\b", "poi_or_loc"),
    (r"\b(?:each|every)\s+" + _PLACE_WORD + r"\s+(?:takes|holds|fits|serves|allows|admits) (?:only )?(?:one|a single) (?:robot|agent)(?: at a time)?\b", "poi_or_loc"),
    (r"\b(?:one (?:robot )?at a time|one after the other|single occupancy|singly)(?:\s+(?:at|per|on|in) (?:each|a|every|the)\s+" + _PLACE_WORD + r")?\b(?!\s+(?:please|each))", "auto"),
))
#: words that mean the two robots take turns (one holds while the other moves).
_ALTERNATE = re.compile(
    r"\b(?:while\s+|by\s+)?(?:alternating|alternate|alternately|alternatingly|taking turns|take turns|in turns|turn by turn|by turns|leap-?frog(?:ging|ged)?(?: fashion| style| each other)?|"
    r"(?:using |with |in )?(?:a )?bounding overwatch|one (?:robot )?(?:always )?(?:holds|holding|keeps|keeping|covers|covering|provides|providing|watching|watches|stays|staying|stands|standing)(?: overwatch| guard| watch| cover| still)?\s+(?:while|as|when) the other (?:one )?(?:moves|advances|bounds|goes)|"
    r"(?:each|one) (?:robot )?(?:covering|covers|overwatching|watching) the other|(?:one|each) after the other)"
    r"(?:\s+(?:between|among|for)\s+(?:the\s+)?(?:two\s+|both\s+)?(?:robots|spots|agents))?\b"
)
#: what may surround an advance besides the distance, segments and alternation.
_ADVANCE_FILLER = re.compile(
    r"\b(?:then|first|finally|please|help me|have|let|make|get|so|and|with|use|using|by|to|in|of|should|must|will|can|need to|needs to|have to|are to|shall|"
    r"advanc\w*|leap-?frog\w*|bound\w*|travers\w*|progress\w*|move\w*|go|goes|going|head\w*|drive|walk|push|forward|ahead|onwards?|"
    r"(?:both|the two|the|all|two|our|my)?\s*(?:robots?|spots?|agents?|team)(?: together)?|"
    r"(?:down|along|up|through|across|on|over|to)?\s*(?:the|a|this|that)?\s*(?:whole\s+|entire\s+|full\s+)?(?:lane|corridor|route|road|path|track|way|length|end)(?: of the (?:lane|corridor|route|path|track))?|"
    r"total|in total|overall|at a time|each|one (?:another|other))\b"
)


def _sentences(text: str) -> list[str]:
    parts = re.split(r"(?<=[.!?;])\s+|(?<=[.!?])$", text)
    out = []
    for p in parts:
        p = p.strip().rstrip(".!?;").strip()
        if p:
            out.append(p)
    return out


def _strip_prefix(s: str, words: tuple[str, ...]) -> tuple[str, str | None]:
    for w in sorted(words, key=len, reverse=True):
        if s == w or s.startswith(w + " ") or s.startswith(w + ","):
            return s[len(w):].lstrip(" ,"), w
    return s, None


def _clean_np(np: str) -> str:
    np = re.sub(r"[\"'()]", " ", np)
    np = re.sub(r"\s+of (?:water|juice|milk)\b", "", np)
    return re.sub(r"\s+", " ", np).strip(" ,.")


# ------------------------------------------------------------------------------------------------


class Parser:
    def __init__(self, team: Mission, scene: Scene | None) -> None:
        self.team = team
        self.world = World(team, scene)
        self.scene = scene
        self.ops: list[Op] = []
        self.unparsed: list[str] = []
        self.warnings: list[str] = []
        self.resources: dict[str, int] = {}
        self.uses: dict[int, list[str]] = {}
        self.extra_locations: dict[str, tuple[float, float]] = {}
        self.group = 0
        self.last_objects: list[str] = []
        self.pending: list[tuple[str, str | None]] = []  # (object id, source) awaiting a destination
        self.pending_clause = ""
        self.pending_groups: dict[str, int] = {}
        self.last_move_verb: str | None = None
        self.last_verb: str | None = None  # the last inspection or navigation verb, for elided verbs
        self._vocab: frozenset[str] | None = None
        self.own_deps_from: int | None = None
        self.last_place: Place | None = None
        self.clause_lets = False
        self.want_filled = False
        self.capacity_rule: str | None = None
        self.symbolic: dict[str, int] = {}
        self.used_places: set[str] = set()
        self.there_room: str | None = None
        self.refinements = 0

    # -- top level ------------------------------------------------------------------------------
    def parse(self, instruction: str) -> ParseOutput:
        text = re.sub(r"\s+", " ", instruction.replace("?", ".")).strip()
        follow_up: int | None = None  # the group a sentence's own follow-up step left behind
        for sentence in _sentences(text):
            start_group, start_ops = self.group, len(self.ops)
            unordered = not re.match(r"^(?:" + "|".join(re.escape(w) for w in (*ORDER_AFTER, *ORDER_FIRST)) + r")\b", sentence.lower())
            if follow_up is not None and unordered:
                # "Put the glass in the fridge and then fill it. Also, wipe the shelves.": the filling
                # only follows the glass; the shelves join the first step, not the follow-up
                top, self.group = self.group, follow_up
                self._sentence(sentence)
                if self.group == follow_up:
                    self.group = top
                    continue
                follow_up = None
                continue
            self._sentence(sentence)
            follow_up = None
            new = self.ops[start_ops:]
            last = [op for op in new if op.group == self.group]
            moved_before = {op.obj for op in self.ops if op.kind == "move" and op.group == self.group - 1}
            if self.group > start_group and last and all(
                    op.kind in ("clean", "fill", "power_on", "power_off") and op.obj in moved_before for op in last):
                follow_up = self.group - 1
        if self.pending:
            self.unparsed.append(self.pending_clause)
            self.warnings.append(f"no destination for: {self.pending_clause!r}")
        self._dedupe_states()
        self._apply_capacity()
        return ParseOutput(self.ops, self.unparsed, self.warnings, self.resources, self.uses, self.extra_locations)

    def read(self, text: str) -> list[Op]:
        """Parse one more piece of text against the current state (objects keep the places earlier
        text moved them to) and return the operations it adds; used to ground LLM task
        descriptions in a world."""
        start = len(self.ops)
        for sentence in _sentences(re.sub(r"\s+", " ", text.replace("?", ".")).strip()):
            self._sentence(sentence)
        return self.ops[start:]

    def _sentence(self, sentence: str) -> None:
        sentence = self._extract_constraints(sentence)
        if not sentence.strip(" ,;"):
            return
        # "Clear up the dining table by bringing the items to the kitchen": the gerund is the task,
        # and what is cleared is where its objects come from
        m = re.match(r"^(?:(?:please|help me|let's|can you|could you)\s+)?(?:clear|tidy|clean|empty|declutter|free)(?:\s+(?:up|off|out))?\s+"
                     r"(the .+?|my .+?)\s+by\s+(\w+ing)\s+(.+)$", sentence, flags=re.I)
        if m and VERBS.get(VERB_FORMS.get(m.group(2).lower(), "")) == "move":
            verb, what = VERB_FORMS[m.group(2).lower()], m.group(3)
            pp = re.match(r"^(.+?)\s+(to|into|onto|over to|in|on)\s+(.+)$", what)
            sentence = f"{verb} {pp.group(1)} from {m.group(1)} {pp.group(2)} {pp.group(3)}" if pp else f"{verb} {what}"
        # "..., while I clean the couch": a second clause at the same time
        parts = re.split(r",?\s+(?:while|as)\s+(?=(?:i|we|you)\s)", sentence, flags=re.I)
        if len(parts) > 1:
            for p in parts:
                self._sentence(p)
            return
        # "Move X so I can clean Y": Y comes after X
        parts = re.split(r",?\s+so (?:that )?(?=(?:i|we) (?:can|could|will|may)\s)", sentence, flags=re.I)
        if len(parts) > 1:
            # the purpose clause waits for the main clause by explicit edges, so later sentences
            # stay parallel to the main clause rather than queueing behind the purpose
            start = len(self.ops)
            self._sentence(parts[0])
            main_ops = list(range(start, len(self.ops)))
            for p in parts[1:]:
                first = len(self.ops)
                self._sentence(p)
                for k in range(first, len(self.ops)):
                    self.ops[k].after.extend(main_ops)
            return
        # "Do B, but first do A": A comes first
        m = re.match(r"^(.+?),?\s+but (?:first|before that|beforehand),?\s+(.+)$", sentence, flags=re.I)
        if m:
            self._sentence(m.group(2))
            self._new_group()
            self._sentence(m.group(1))
            return
        # "A before going to B" / "B after inspecting A": a gerund clause orders the two
        m = re.match(r"^(.+?),?\s+(before|after)\s+(?:(?:you|we|i)\s+)?(\w+ing|\w+)\b(.*)$", sentence, flags=re.I)
        if m and m.group(3).lower() in VERB_FORMS and m.group(4).strip(" ,"):
            other = VERB_FORMS[m.group(3).lower()] + m.group(4)
            early, late = (m.group(1), other) if m.group(2).lower() == "before" else (other, m.group(1))
            self._sentence(early)
            self._new_group()
            self._sentence(late)
            return
        # "Move the plates to the kitchen and I'll clean the table": the speaker's own clause
        parts = re.split(r",?\s+and\s+(?=(?:i'll|i will|we'll|we will|you'll|you will|i can|we can)\s)", sentence, flags=re.I)
        if len(parts) > 1:
            start = len(self.ops)
            self._sentence(parts[0])
            moved = range(start, len(self.ops))
            for p in parts[1:]:
                first = len(self.ops)
                self._sentence(p)
                for k in range(first, len(self.ops)):
                    # cleaning what the first clause clears waits for it ("... and I'll clean the table")
                    op = self.ops[k]
                    if op.kind == "clean" and op.obj is None:
                        op.after.extend(j for j in moved if self.ops[j].kind == "move" and self.ops[j].source == op.target)
            return
        # "Once I dust the shelves, arrange the books on them": the subordinate clause comes first
        m = re.match(r"^(?:once|after|when|as soon as|as)\s+((?:i|we|you)\s+.+?),\s*(.+)$", sentence, flags=re.I)
        if m:
            self._sentence(m.group(1))
            self._new_group()
            self._sentence(m.group(2))
            return
        sentence = re.sub(r"\s+(?:because|since|so that we|so we|in order to|to remind me)\b.*$", "", sentence, flags=re.I)
        m = re.search(r",?\s+while\s+(?:the|it|they|that|this)\b(?!\s+other\b)[^,]*$", sentence, flags=re.I)
        if m:
            # "... while the coffee brews": a circumstance, not a task
            self.warnings.append(f"ignored {m.group(0).strip(' ,')!r}")
            sentence = sentence[: m.start()]
        low = sentence.lower()
        if self._special(sentence, low):
            return
        if any(op.kind == "advance" for op in self.ops) and _ALTERNATE.search(low):
            left = _ADVANCE_FILLER.sub(" ", _ALTERNATE.sub(" ", low))
            if not re.sub(r"[\s,;:]+", "", left):
                # "...; the robots take turns": the advance said before becomes alternating
                self._alternate_advances()
                return
        # split at ordering words; a piece after one starts a new ordering group
        pieces: list[tuple[str, bool]] = []
        pos = 0
        barrier = False
        for m in _BARRIER.finditer(low):
            if m.start() > pos or pos == 0:
                pieces.append((sentence[pos:m.start()], barrier))
            barrier = True
            pos = m.end()
        pieces.append((sentence[pos:], barrier))
        for piece, is_barrier in pieces:
            if not piece.strip(" ,"):
                if is_barrier:
                    self.group += 1
                continue
            if is_barrier:
                self._new_group()
            sub = piece.lower()
            cuts = [0] + [m.start() for m in _VERB_SPLIT.finditer(sub)] + [len(sub)]
            for a, b in itertools.pairwise(cuts):
                clause = piece[a:b].strip(" ,")
                if clause:
                    self._clause(clause)

    def _dedupe_states(self) -> None:
        """One state change said twice ("Let's clean the shelves. ... clean the shelves") is one
        task: keep the later one when the first was a "let's ..." announcement, else the first."""
        drop: set[int] = set()
        for i, op in enumerate(self.ops):
            if op.kind in ("move", "advance", "navigate") or i in drop:
                continue
            for j in range(i + 1, len(self.ops)):
                o = self.ops[j]
                if o.kind == op.kind and o.target == op.target:
                    drop.add(i if op.extra.get("lets") else j)
                    break
                if o.obj == op.target and o.kind != "move":
                    break
        if not drop:
            return
        keep = [i for i in range(len(self.ops)) if i not in drop]
        new_index = {old: new for new, old in enumerate(keep)}
        ops = []
        for old in keep:
            op = self.ops[old]
            op.after = [new_index[a] for a in op.after if a in new_index]
            ops.append(op)
        self.ops = ops
        self.warnings.append(f"{len(drop)} repeated state change(s) merged")

    def _new_group(self) -> None:
        if any(op.group == self.group for op in self.ops) or self.group in getattr(self, "pending_groups", {}).values():
            self.group += 1

    # -- constraints anywhere in a sentence --------------------------------------------------------
    def _extract_constraints(self, sentence: str) -> str:
        """Cut capacity constraints ("only one robot at a point of interest at a time", "never two
        robots at the same point", "one at a time") out of a sentence, wherever they stand, and
        record them; the rest of the sentence is parsed as usual."""
        low = sentence.lower()
        for rx, rule in _CAPACITY:
            m = rx.search(low)
            if m is None:
                continue
            has_pois = any(_is_poi(loc) for loc in self.team.location_ids)
            if rule == "auto" and not has_pois:
                continue  # "one at a time" in a household job: no resource to share
            by_place = re.search(r"\b(?:rooms?|locations?|places?|sites?)\b", m.group(0))
            self.capacity_rule = "location" if by_place and rule != "auto" else "poi"
            sentence = (sentence[: m.start()] + sentence[m.end():]).strip()
            sentence = re.sub(r"\s*,\s*(?=,|$)|^\s*,\s*", "", sentence)
            sentence = re.sub(r",\s*,", ",", sentence)
            low = sentence.lower()
        return sentence

    # -- whole-sentence patterns ------------------------------------------------------------------
    def _special(self, sentence: str, low: str) -> bool:
        """Leap-frog: an advance verb plus a segment length ("in 3 m segments", "3 m at a time");
        the distance is given ("12 m") or is the lane the team's locations span."""
        low = re.sub(r"(\d)\s*-\s*(?=m\b|meters?\b|metres?\b)", r"\1 ", low)
        low = re.sub(r"\b(\d+(?:\.\d+)?)\s*(?:m|meters?|metres?)\b", r"\1 m", low)
        verb = re.search(r"\b(?:advanc\w*|leap-?frog\w*|bound\w*|travers\w*|progress\w*|(?:move|go|head|drive|walk|push)\w*\s+(?:forward|ahead|onwards?|down|up|along))\b", low)
        seg_m = re.search(r"\b(?:in\s+)?(?:steps\s+of\s+|segments\s+of\s+|legs\s+of\s+|bounds\s+of\s+)(\d+(?:\.\d+)?) m\b|"
                          r"\b(?:in\s+)?(\d+(?:\.\d+)?) m\s+(?:long\s+)?(?:segments?|steps?|legs?|bounds?|increments?|hops?|stages?|jumps?|chunks?)\b|"
                          r"\b(\d+(?:\.\d+)?) m\s+(?:at a time|per (?:leg|bound|segment|step|move|hop)|each(?: time)?)\b|"
                          r"\bevery (\d+(?:\.\d+)?) m\b", low)
        if not verb or not seg_m:
            return False
        seg = float(next(g for g in seg_m.groups() if g))
        rest = low[: seg_m.start()] + " " + low[seg_m.end():]
        tm = re.search(r"\b(?:a total of |for |over |by |another |an? )?(\d+(?:\.\d+)?) m\b(?:\s+(?:in total|total|overall|forward|ahead))?", rest)
        total: float | None = float(tm.group(1)) if tm else None
        if tm:
            rest = rest[: tm.start()] + " " + rest[tm.end():]
        alternate = False
        for am in list(_ALTERNATE.finditer(rest))[::-1]:
            alternate = True
            rest = rest[: am.start()] + " " + rest[am.end():]
        rest = _ADVANCE_FILLER.sub(" ", rest)
        rest = re.sub(r"[\s,;:]+", " ", rest).strip()
        if rest:
            self.unparsed.append(rest)
        movers = [r for r in self.team.robots if "navigate" in _skills(r.capabilities)]
        if total is None:
            total = self._lane_length(movers, seg)
            if total is None:
                self.unparsed.append(sentence)
                self.warnings.append(f"how far to advance? say 'advance 12 m' (the team's locations span no lane): {sentence!r}")
                return True
        if seg <= 0 or total <= 0:
            self.unparsed.append(sentence)
            return True
        self._new_group()
        if not movers:
            self.warnings.append("no robot can navigate; the advance has no eligible robot")
            movers = list(self.team.robots)
        n = max(1, round(total / seg))
        if abs(n * seg - total) > 1e-6:
            self.warnings.append(f"{total:g} m is not a whole number of {seg:g} m segments; using {n}")
        coords = dict(self.team.locations)
        prev: int | None = None
        for k in range(1, n + 1):
            for r in movers:
                x0, y0 = coords.get(r.start or "", (0.0, 0.0))
                loc = f"{r.id}_seg_{k}"
                self.extra_locations[loc] = (x0 + k * seg, y0)
                op = Op("advance", target=loc, group=self.group,
                        desc=f"{r.id} advances {seg:g} m to segment {k} and holds",
                        extra={"robot": r.id, "metres": seg})
                self.ops.append(op)
                idx = len(self.ops) - 1
                if alternate and prev is not None:
                    op.after.append(prev)
                elif not alternate:
                    # without alternation each robot still advances its own segments in order
                    mine = [i for i, o in enumerate(self.ops[:-1]) if o.kind == "advance" and o.extra.get("robot") == r.id]
                    if mine:
                        op.after.append(mine[-1])
                prev = idx
        return True

    def _alternate_advances(self) -> None:
        """Chain the advance legs (in their order: robot a, robot b, a, b ...) one after another."""
        legs = [i for i, op in enumerate(self.ops) if op.kind == "advance"]
        for k, i in enumerate(legs):
            self.ops[i].after = [j for j in self.ops[i].after if j not in legs] + ([legs[k - 1]] if k else [])

    def _lane_length(self, movers: list[Any], seg: float) -> float | None:
        """The lane the team's locations span: for each robot the farthest location from its start
        (other robots' starts do not count), the shortest of those, in whole segments."""
        starts = {r.start for r in self.team.robots}
        reach = []
        for r in movers:
            if r.start not in self.team.locations:
                return None
            x0, y0 = self.team.locations[r.start]
            far = [((x - x0) ** 2 + (y - y0) ** 2) ** 0.5 for k, (x, y) in self.team.locations.items() if k not in starts]
            if not far:
                return None
            reach.append(max(far))
        if not reach or min(reach) < seg:
            return None
        return seg * int(min(reach) / seg + 1e-6)

    # -- clause ----------------------------------------------------------------------------------
    def _clause(self, clause: str) -> None:
        """One clause, never silently dropped: a clause that changes nothing (no task, no change to
        an earlier one, nothing pending, no constraint, no warning) and is more than ordering
        words is an unparsed span."""
        before = self._signature()
        self._clause_typos(clause)
        if self._signature() == before and not _only_connectives(clause):
            self.unparsed.append(clause)
            self.warnings.append(f"no task understood in {clause!r}")

    def _signature(self) -> tuple[Any, ...]:
        return (tuple((o.kind, o.obj, o.target, o.relation, o.next_to, tuple(o.after)) for o in self.ops),
                len(self.unparsed), len(self.warnings), tuple(self.pending), self.pending_clause, self.capacity_rule,
                tuple(sorted(self.resources.items())), tuple(sorted((k, tuple(v)) for k, v in self.uses.items())),
                self.refinements, self.group)

    def _clause_typos(self, clause: str) -> None:
        """One clause; when it yields nothing, once more with misspelt words corrected ("Talke the
        toy" -> "take"), each correction reported as a warning."""
        n_ops, n_un, n_warn = len(self.ops), len(self.unparsed), len(self.warnings)
        self._clause_once(clause)
        if len(self.ops) > n_ops or len(self.unparsed) == n_un:
            return
        fixed, notes = correct_typos(clause, self._vocabulary())
        if not notes:
            return
        first_unparsed, first_warnings = self.unparsed[n_un:], self.warnings[n_warn:]
        saved = (list(self.pending), self.pending_clause, list(self.last_objects), dict(self.world.where))
        del self.unparsed[n_un:]
        del self.warnings[n_warn:]
        self._clause_once(fixed)
        understood = len(self.ops) > n_ops or self.pending != saved[0]
        if understood and len(self.unparsed) == n_un:
            self.warnings[n_warn:n_warn] = notes
            return
        # the corrected clause is no better: report the clause as written
        del self.ops[n_ops:]
        self.unparsed[n_un:] = first_unparsed
        self.warnings[n_warn:] = first_warnings
        self.pending, self.pending_clause, self.last_objects = saved[0], saved[1], saved[2]
        self.world.where.clear()
        self.world.where.update(saved[3])

    def _names_anything(self, low: str) -> bool:
        """Does the text hold a verb of the lexicon, or name an object, furniture, room or location?"""
        words = re.findall(r"[a-z][a-z'-]*", low)
        if any(w in VERB_FORMS for w in words):
            return True
        statement = bool(words) and (words[0] in ("i", "we", "you", "it", "it's", "they", "this", "that", "there", "there's", "guests", "everyone", "someone")
                                     or any(w in _FINITE for w in words[1:3]))
        if not statement:
            return True  # "empty it", "juggle three torches": an imperative with a verb we do not know

        text = " " + " ".join(words) + " "
        phrases = [*ROOMS, *self.world.furniture_phrases, *self.world.object_phrases,
                   *(loc.replace("_", " ") for loc in self.team.location_ids)]
        return any(f" {p} " in text for p in phrases) or bool(re.search(r"\b(?:poi|pois|point|points|robot|robots)\b", low))

    def _vocabulary(self) -> frozenset[str]:
        if self._vocab is None:
            words: set[str] = set(VERB_FORMS) | set(DETERMINERS) | set(PRONOUNS) | set(NUMBERS) | set(CORRECTABLE_EXTRA)
            for phrase in [*ROOMS, *self.world.furniture_phrases, *self.world.object_phrases, *self.team.location_ids]:
                words.update(re.split(r"[\s_]+", phrase))
            self._vocab = frozenset(w for w in words if w)
        return self._vocab

    def _clause_once(self, clause: str) -> None:
        self.own_deps_from = None
        self._clause_body(clause)
        if self.own_deps_from is not None:
            mine = {op.obj for op in self.ops[: self.own_deps_from] if op.obj}
            for op in self.ops[self.own_deps_from:]:
                if op.obj in mine:
                    op.extra["own_deps"] = True

    def _clause_body(self, clause: str) -> None:
        low = clause.lower().strip(" ,")
        self.clause_lets = low.startswith(("let's", "lets ", "let us"))
        orig = clause
        # ordering and framing openers
        while True:
            before = low
            low, _w = _strip_prefix(low, ORDER_FIRST)
            low, w2 = _strip_prefix(low, ORDER_AFTER)
            if w2:
                self._new_group()
            low, _ = _strip_prefix(low, ("also", "additionally", "in addition", "and", "lastly", "please", "now", "meanwhile", "as well as"))
            low, _w3 = _strip_prefix(low, ("at the same time", "simultaneously"))
            low, _ = _strip_prefix(low, FILLERS)
            m = _SPEAKER.match(low)
            if m:
                low = low[m.end():]
            m = re.match(r"^(?:once|when|after)\s+(?:that is |it is |it's |they are |they're |you are |you're |i am |i'm )?(?:done|finished|clean|there|cleaned|complete)\b,?\s*", low)
            if m:
                low = low[m.end():]
                self._new_group()
            if low == before:
                break
        low = low.strip(" ,")
        if not low:
            return
        # trailing ordering phrases: "... once it's there", "... when you are done"
        tail = re.search(r",?\s*\b(?:once|when|after)\s+(?:it's|it is|they're|they are|that's|that is|you're|you are|you've|i'm|i am)\s+(?:there|done|finished|clean|cleaned|moved|placed)\b.*$|,?\s*\b(?:once|when|after)\s+(?:its|clean|cleaned|done|cleaning|finished)\b.*$", low)
        if tail:
            low = low[: tail.start()]
            self._new_group()
            # "turn on the laptop once it's there": waits for the laptop, not for the whole step
            self.own_deps_from = len(self.ops) if re.search(r"\b(?:it's|it is|its)\s+there\b", tail.group(0)) else None
        low = re.sub(r",?\s*\b(?:one by one|one at a time please|as well(?! as)|too|for me|please|now|back|instead)\b", "", low).strip(" ,")
        if self._constraint(low):
            return
        # "a thermal and visual inspection of X", "take a look at X", "write up a report"
        m = re.match(r"^(?:(?:do|perform|carry out|conduct|run|make|get|take|complete|undertake|capture|collect|record)\s+)?(?:an?\s+|the\s+|both\s+)?((?:visual|thermal|infrared|ir|rgb)(?:\s*(?:and|,|/|&|plus)\s*(?:an?\s+)?(?:visual|thermal|infrared|ir|rgb))*)"
                     r"\s+(?:inspections?|checks?|scans?|surveys?|characteri[sz]ations?|analys[ie]s|assessments?|imaging|readings?|images?|pictures?|photos?|looks?|measurements?)\s+(?:of|at|on|for|from)\s+(.*)$", low)
        if m:
            modes = re.sub(r"\ban?\s+", "", m.group(1)).replace("visual", "visually").replace("thermal", "thermally")
            low = f"inspect {m.group(2)} {modes}"
        # "I need both POIs checked ...", "both POIs should be inspected ...": a passive inspection
        m = re.match(r"^(?:(?:i|we) (?:need|want|would like|'d like)\s+|have\s+|get\s+)?(.+?)\s+(?:(?:should|must|need to|needs to|has to|have to|to) be\s+)?"
                     r"(checked|inspected|scanned|examined|characteri[sz]ed|surveyed|imaged|assessed)\b(.*)$", low)
        if m and VERB_FORMS.get(low.split()[0]) is None:
            low = f"inspect {m.group(1)} {m.group(3)}".strip()
        for rx, verb_word in PHRASAL:
            low = re.sub(r"\s+", " ", re.sub(rx, verb_word + " ", low)).strip()
        # "visually and thermally characterize X": adverbs before the verb go after it
        m = re.match(r"^((?:visually|thermally|quickly|carefully)(?:\s*(?:and|,)\s*(?:visually|thermally))*)\s+(\S+)\s*(.*)$", low)
        if m and m.group(2) in VERB_FORMS:
            low = f"{m.group(2)} {m.group(3)} {m.group(1)}".strip()
        first = low.split()[0] if low.split() else ""
        verb = VERB_FORMS.get(first)
        if verb is None and re.search(r"\b(?:should|must|needs to|need to|has to|have to) (?:be|go|end up)\b", low):
            return self._move(re.sub(r"\s+(?:should|must|needs to|need to|has to|have to) (?:be|go|end up)\b", "", low), orig, clause_verb="put")
        if verb is None and re.search(r"\b(?:can|should|may|will)\s+(?:stay|remain)\b|\bas (?:they|it) (?:are|is)\b", low):
            self.warnings.append(f"no-op kept as is: {orig!r}")
            return
        m = re.match(r"^(they|it|them|these|those|both)\s+(?:can|could|should|must|need to|needs to|have to|has to|will)?\s*(?:all\s+|both\s+)?(?:be\s+)?"
                     r"(moved|brought|taken|put|placed|carried|returned|stored)\s+(.*)$", low)
        if verb is None and m:
            # passive: "They can all be moved to the entryway"
            return self._move(m.group(1) + " " + m.group(3), orig, clause_verb="move")
        low = re.sub(r"(?:,|\s)+(?:and|or)$", "", low)
        if verb is None and self.last_verb and self.last_verb != self.last_move_verb and re.match(r"^(?:the|a|an|my|all|both|each|every|poi|point|to)\b", low):
            # "check the bedroom and then the living room": the inspection or trip verb is elided
            verb_word = self.last_verb
            low = f"{verb_word} {low}"
            first, verb = verb_word, verb_word
        elif verb is None and self.last_move_verb and re.match(r"^(?:the|a|an|my|all|both|\d+|two|three|four)\b", low):
            # "first move the cable, then the figure, and finally the lamp to the table": the verb is elided
            return self._move(re.sub(r"(?:,|\s)+and$", "", low), orig, clause_verb=self.last_move_verb)
        if verb is None:
            m = re.match(r"^(.+?)\s+(?:should|must|needs to|need to|has to|have to)\s+(?:be|go|end up)\s+(.+)$", low)
            if m:
                return self._move(m.group(1) + " " + m.group(2), orig, clause_verb="put")
            if re.search(r"\b(?:can|should|may|will)\s+(?:stay|remain)\b|\bas (?:they|it) (?:are|is)\b", low) or first in ("leave", "keep"):
                self.warnings.append(f"no-op kept as is: {orig!r}")
                return
            m = re.match(r"^(?:i|we)(?:\s+(?:want|need|would like|wish)|\s*'d like)\s+(?!to\b)(.+)$", low)
            wished = _PREP.split(_relative_source(m.group(1)))[0] if m and _PREP.search(m.group(1)) else ""
            # (a list of objects is judged by its first item: "two phones and all of the cushions")
            if m and wished and (self._objects(wished, None) or self._objects(re.split(r"\s*(?:,|\band\b)\s*", wished)[0], None)):
                # "I want the kettle in a chest of drawers": a wish for where an object ends up
                return self._move(m.group(1), orig, clause_verb="put")
            if FRAMING.match(low) or re.match(r"^(?:i|we)\s+(?:want|need|would like)\b", low) or not self._names_anything(low):
                # "Guests are coming": no verb we know and nothing of the world or the team named
                self.warnings.append(f"framing sentence, no task: {orig!r}")
                return
            self.unparsed.append(orig)
            return
        rest = low[len(first):].strip()
        self.last_verb = verb if VERBS.get(verb) in ("inspect", "navigate") else None
        if verb in POWER_VERBS:
            # "turn on X", "switch X off", "power it down", "power up the laptop"
            m = re.match(r"^(on|off|up|down)\s+(.*)$", rest) or re.match(r"^(.*?)\s+(on|off|up|down)$", rest)
            if not m or (first != "power" and "on" not in (m.group(1), m.group(2)) and "off" not in (m.group(1), m.group(2))):
                self.unparsed.append(orig)
                return
            state, obj = (m.group(1), m.group(2)) if m.group(1) in ("on", "off", "up", "down") else (m.group(2), m.group(1))
            return self._state("power_on" if state in ("on", "up") else "power_off", obj, orig)
        kind = VERBS[verb]
        if kind == "move":
            if verb in ("set", "get", "keep") and re.match(r"^(?:up|ready)\b", rest):
                self.warnings.append(f"framing sentence, no task: {orig!r}")
                return
            if verb in ("organize", "arrange", "gather", "keep", "set") and self._objects(rest, None) is None:
                p = self._place(rest)
                if p is not None and p.kind in ("room", "location") and not p.floor:
                    # "Let's organize the living room": the job's frame, not a task
                    self.warnings.append(f"framing sentence, no task: {orig!r}")
                    return
            if verb == "leave":
                return self._leave(rest, orig)
            return self._move(rest, orig, clause_verb=verb)
        if kind == "clean":
            if rest.startswith("up ") or rest == "up":
                self.warnings.append(f"framing sentence, no task: {orig!r}")
                return
            return self._state("clean", rest, orig)
        if kind == "fill":
            return self._state("fill", rest, orig)
        if kind in ("open", "close"):
            return self._state(kind, rest, orig)
        if kind == "inspect":
            return self._inspect(rest, orig, low)
        if kind == "report":
            return self._report(rest, orig)
        if kind in ("navigate", "advance"):
            return self._navigate(rest, orig)
        self.unparsed.append(orig)

    # -- constraints --------------------------------------------------------------------------------
    def _constraint(self, low: str) -> bool:
        m = re.match(
            r"^(?:there can be |there should be |allow )?only one (?:robot|agent|spot) (?:may be |can be |is allowed |should be )?(?:at|per|in|on) (?:a|each|any|the|one) "
            r"(point of interest|poi|location|place|site|room|target|spot)s?(?: at (?:a|one|any) time| at once| simultaneously)?$",
            low,
        ) or re.match(r"^one (?:robot|agent) (?:at a time )?(?:per|at each|at a) (point of interest|poi|location|place|site)(?: at a time)?$", low)
        if m:
            self.capacity_rule = "poi" if m.group(1) in ("point of interest", "poi", "target") else "location"
            return True
        return bool(re.match(r"^(?:do (?:them|this|these|it) )?(?:all )?(?:at the same time|simultaneously|in parallel)$", low))

    def _apply_capacity(self) -> None:
        if self.capacity_rule is None:
            return
        for i, op in enumerate(self.ops):
            loc = op.target
            if loc is None or op.kind == "report":
                continue
            if self.capacity_rule == "poi" and not _is_poi(loc):
                continue
            self.resources[loc] = 1
            self.uses.setdefault(i, []).append(loc)

    # -- noun phrases -------------------------------------------------------------------------------
    def _quantity(self, np: str) -> tuple[str, int | None, bool, bool]:
        """-> (rest, number, all, another)."""
        np = _clean_np(np)
        number: int | None = None
        everything = False
        another = False
        changed = True
        while changed and np:
            changed = False
            for w in ALL_WORDS:
                if np == w or np.startswith(w + " "):
                    np = np[len(w):].strip()
                    everything = True
                    changed = True
            m = _NUM.match(np)
            if m:
                number = int(m.group(1))
                np = np[m.end():]
                changed = True
            for w, n in sorted(NUMBERS.items(), key=lambda kv: -len(kv[0])):
                if np.startswith(w + " "):
                    if w == "both":
                        everything = True
                    number = n if number is None else number
                    np = np[len(w):].strip()
                    changed = True
                    break
            head = np.split(" ", 1)[0] if np else ""
            if head in DETERMINERS:
                np = np[len(head):].strip()
                changed = True
            elif head in ANOTHER:
                another = True
                np = np[len(head):].strip()
                changed = True
        return np, number, everything, another

    def _objects(self, np: str, source: str | None) -> list[str] | None:
        """Object ids for a noun phrase (None: not an object phrase)."""
        raw = _clean_np(np).lower()
        words, number, everything, _ = self._quantity(raw)
        if re.fullmatch(r"(?:all |all of )?(?:these|those|the|both) (?:objects|items|things)|everything|all of these|all of those|all these|all those", raw) or (
                words in ("objects", "items", "things") and re.search(r"\b(?:these|those|all)\b", raw)):
            moved = list(dict.fromkeys(op.obj for op in self.ops if op.obj))
            return moved or (list(self.last_objects) if self.last_objects else None)
        if raw == "both" or words == "both":
            # "move both": the object just handled and what it was put next to
            last_ref = next((op.next_to for op in reversed(self.ops) if op.kind == "move" and op.obj in self.last_objects and op.next_to), None)
            if len(self.last_objects) == 1 and last_ref and self.scene is not None and last_ref in self.scene.object_index:
                return [*self.last_objects, last_ref]
            return list(self.last_objects) if self.last_objects else None
        if words in PRONOUNS or raw in ("them all", "all of them", "both of them", "each of them", "them both", "it", "them", "they", "each one", "each", "all"):
            if raw in ("them all", "all of them", "all") and self.scene is not None:
                # "move all of them": what the last step put down and what it put them next to
                refs = [op.next_to for op in self.ops if op.kind == "move" and op.obj in self.last_objects
                        and op.next_to in self.scene.object_index]
                return list(dict.fromkeys([*self.last_objects, *(r for r in refs if r)])) or None
            return list(self.last_objects) if self.last_objects else None
        plural_items = bool(re.search(r"\s+(?:items|things|pieces)$", words)) or words.split()[-1:] == ["food"]
        words = re.sub(r"\s+(?:of them|items?|things|pieces)$", "", words)
        words = re.sub(r"^including\s+(?:the\s+|a\s+)?", "", words)
        if words in OBJECT_GROUPS and self.scene is not None:
            # "the dishes": every plate, bowl and cup (near the source when one is named)
            group = [o.id for o in self.scene.objects if o.cls in OBJECT_GROUPS[words]]
            if source is not None:
                group = [o for o in group if self.world.where.get(o) == source or self.world.room_of(o) == source] or group
            if group:
                return group
        cls = self.world.object_class(words)
        if cls is None and words in ("toys", "toy items") and self.scene is not None:
            toys = [o.id for o in self.scene.objects if o.cls.startswith("toy") or o.cls in TOY_CLASSES]
            if source is not None:
                toys = [o for o in toys if self.world.room_of(o) == self.world.room_of(source)] or toys
            return toys or None
        if cls is None:
            parts = words.split()
            for k in range(1, len(parts)):
                left, right = " ".join(parts[:k]), " ".join(parts[k:])
                if self.world.object_class(left) and self.world.object_class(right):
                    a = self._objects(left, source) or []
                    b = self._objects(right, source) or []
                    return (a + b) or None
            return None
        # "the toy food items", "the toy food": every one of them (a mass noun in PARTNR's phrasing)
        singular_np = not everything and number is None and not _looks_plural(words) and not plural_items
        if self.scene is None:
            n = number or (2 if everything and "both" in raw else 1)
            base = self.symbolic.get(cls, 0)
            self.symbolic[cls] = base + n
            ids = [f"{cls}_{base + k}" for k in range(n)]
            if everything and number is None and "both" not in raw:
                self.warnings.append(f"'{np.strip()}': no world given, planning one task for all of them")
            return ids
        cands = self.world.objects_of(cls)
        if source is not None:
            near = [o for o in cands if self.world.where.get(o) == source or self.world.room_of(o) == source
                    or (self.world.room_of(o) == self.world.room_of(source) and source in self.scene.room_index)]
            if near:
                cands = near
        if not cands:
            return []
        if singular_np:
            fresh = [o for o in cands if o not in self.last_objects] or cands
            return fresh[:1]
        if number is not None:
            if number > len(cands):
                self.warnings.append(f"'{np.strip()}': the world has only {len(cands)} {cls}")
            return cands[:number]
        return cands

    def _place(self, np: str, *, exclude: set[str] | None = None, near_objects: list[str] | None = None) -> Place | None:
        """A room, furniture or team location for a place phrase."""
        raw = _clean_np(np).lower()
        words, _, _, another = self._quantity(raw)
        words = re.sub(r"^(?:kitchen's|room's)\s+", "", words)
        if words in ("them", "it", "there", "that", "those") and self.last_place:
            return self.last_place
        m = re.match(r"^(?:on |in )?(?:the |that )?(?:very )?same(?:\s+(.+?))?$", raw)
        if m and self.scene is not None:
            # "on the same one (too)", "the same couch": where the last move of this sentence went
            want = self.world.furniture_class(m.group(1)) if m.group(1) and m.group(1) not in ("one", "ones", "spot", "place") else None
            for op in reversed(self.ops):
                t = op.target or ""
                if op.kind == "move" and t in self.scene.furniture_index and (
                        want is None or self.scene.furniture_index[t].cls == want[0]):
                    return Place(t, "furniture")
        m = re.match(r"^(.*?)\s+(?:that |which )?(?:they|it) (?:were|was|used to be|started) (?:on|in)$", words)
        if m and self.scene is not None:
            fcls = self.world.furniture_class(m.group(1))
            origins = [op.source for op in self.ops if op.kind == "move" and op.obj in self.last_objects and op.source]
            for src in origins:
                if src in self.scene.furniture_index and (fcls is None or self.scene.furniture_index[src].cls == fcls[0]):
                    return Place(src, "furniture")
        room_cls: str | None = None
        other_room = False
        m = re.match(r"^(.*?)\s+(?:in|of|inside)\s+(?:the\s+|a\s+|my\s+)?(another\s+|other\s+|a different\s+|different\s+|a second\s+|second\s+)?(" + _ROOM_RE + r")$", words)
        if m:
            words, room_cls, other_room = m.group(1).strip(), ROOMS[m.group(3)], bool(m.group(2))
            w2, _, _, an2 = self._quantity(words)
            words, another = w2, another or an2
        # a room qualifier in front: "living room table", "kitchen counter"
        m = re.match(r"^(" + _ROOM_RE + r")(?:'s)?\s+(.+)$", words)
        if m and self.world.furniture_class(m.group(2)):
            room_cls, words = ROOMS[m.group(1)], m.group(2)
        if words in ROOMS:
            rooms = self.world.rooms_of_class(ROOMS[words])
            if not rooms:
                return None
            if another and len(rooms) > 1:
                rooms = [r for r in rooms if r not in (exclude or set())] or rooms
            elif len(rooms) > 1 and near_objects and self.scene is not None:
                # "take the book to the bedroom" in a house with two bedrooms, the book in one of
                # them: the other one (a move into the room it is already in would change nothing)
                rooms = [r for r in rooms if all(self.world.room_of(o) != r for o in near_objects)] or rooms
            elif another:
                self.warnings.append(f"'{np.strip()}': the world has only one {words}")
            kind = "room" if self.scene is not None else "location"
            return Place(rooms[0], kind)
        if words in self.team.location_ids or slug(words) in self.team.location_ids:
            return Place(words if words in self.team.location_ids else slug(words), "location")
        fc = self.world.furniture_class(words)
        if fc is None:
            return None
        cls, _qual = fc
        if cls == "floor":
            # "the floor" (of a room given, or of the current room of the objects)
            if room_cls:
                rooms = self.world.rooms_of_class(room_cls)
                return Place(rooms[0], "room", floor=True) if rooms else None
            return Place("", "room", floor=True)
        if self.scene is None:
            return None
        cands = self.world.furniture_of(cls, room_cls)
        if not cands:
            return None
        if room_cls is None and _qual in QUALIFIER_ROOMS:
            # "the dining table", "the bedside table": a table in that kind of room, when there is one
            cands = [c for c in cands if same_room_class(self.scene.room_index[self.scene.furniture_index[c].room].cls,
                                                         QUALIFIER_ROOMS[_qual])] or cands
        if room_cls is None and self.there_room is not None:
            # "place it on the chair there": in the room the object was just taken to
            cands = [c for c in cands if self.scene.furniture_index[c].room == self.there_room] or cands
        if other_room and self.scene is not None:
            # "the chair in another bedroom": not in the room the objects are in now
            rooms_now = {self.world.room_of(o) for o in (near_objects or self.last_objects)} | {self.world.room_of(x) for x in (exclude or set())}
            elsewhere = [c for c in cands if self.scene.furniture_index[c].room not in rooms_now]
            if elsewhere:
                return Place(elsewhere[0], "furniture")
            self.warnings.append(f"'{np.strip()}': the world has no other {room_cls} with a {cls}")
        if another or any(w in raw for w in ("another", "other", "new", "different")):
            used = set(exclude or set())
            if near_objects:
                used |= {self.world.where.get(o, "") for o in near_objects}
            rest = [c for c in cands if c not in used]
            if rest and room_cls is not None and near_objects:
                # "over to another chest of drawers in the bedroom", said of a thing in one of two
                # bedrooms: another one in that bedroom
                rooms_now = {self.world.room_of(o) for o in near_objects}
                rest = [c for c in rest if self.scene.furniture_index[c].room in rooms_now] or rest
            if rest:
                cands = rest
            else:
                self.warnings.append(f"'{np.strip()}': no other {cls} than {sorted(used & set(cands))}")
        elif near_objects:
            here = {self.world.where.get(o, "") for o in near_objects}
            moved = {op.obj for op in self.ops if op.kind == "move"}
            if all(o in moved for o in near_objects) and len(here) == 1 and next(iter(here)) in cands:
                # "the table" right after putting them on a table: that same table
                return Place(next(iter(here)), "furniture")
            away = [c for c in cands if c not in here]
            if away:
                cands = away
        return Place(cands[0], "furniture")

    # -- move -------------------------------------------------------------------------------------
    def _move(self, rest: str, orig: str, clause_verb: str) -> None:
        m = re.search(r"\s+(?:over )?there$", rest)
        if m and self.last_objects and _PREP.search(rest[: m.start()]):
            rest = rest[: m.start()]
            self.there_room = self.world.room_of(self.last_objects[0])
            try:
                return self._move(rest, orig, clause_verb)
            finally:
                self.there_room = None
        self.last_move_verb = clause_verb
        self.want_filled = bool(re.search(r"\bfilled\b", rest))
        rest = re.sub(r"\b(?:over|up|down|across|back|along|out) (?=to\b|into\b|onto\b|by\b|near\b|beside\b|next to\b|on\b|in\b|inside\b)", "", rest)
        rest = _relative_source(rest)
        rest = re.sub(r"\bclose by\b(?=\s+(?:the|a|an|my)\b)", "next to", rest)
        rest = re.sub(r"\b(?:close by|close to|near) each other\b", "next to each other", rest)
        rest = re.sub(r"\b(?:that|which) (?:has|have|holds|hold|contains|contain) ", " with ", rest)
        rest = re.sub(r"\bwhere (the [a-z ]+?) (?:is|are)\b", r" with \1", rest)
        rest = re.sub(r"\b(?:from )?(?:their|its|the) (?:current |original |respective )?(?:locations?|places?|spots?|positions?)\b", "", rest)
        rest = re.sub(r"\b(?:out of the way|away|neatly|nicely|together with|back)\b", " ", rest)
        rest = re.sub(r"\bin (?:a )?(?:grouped fashion|group|cluster|row)\b|\bgrouped(?: together)?\b|\bclustered\b", " next to each other ", rest)
        rest = re.sub(r"\b(?:next to|near|beside|close to) each other\b|\b(?:close by|nearby|together|side by side)\b(?=\s*(?:,|$|on\b|in\b|at\b))", " next to each other ", rest)
        rest = re.sub(r"\s+", " ", rest).strip(" ,")
        chunks = re.split(r"(,\s*(?:and\s+|as well as\s+)?|\s+and\s+|\s+as well as\s+|\s+along with\s+)", rest)
        pieces: list[str] = []
        bare_and: list[bool] = []  # the piece follows a plain "and" (no comma)
        for k in range(0, len(chunks), 2):
            if chunks[k].strip():
                pieces.append(chunks[k])
                bare_and.append(k > 0 and chunks[k - 1].strip() == "and")
        items: list[dict[str, Any]] = []
        problems: list[str] = []
        for piece_no, piece in enumerate(pieces):
            piece = piece.strip()
            spans = [(m.start(), m.end(), m.group(1)) for m in _PREP.finditer(piece)]
            head = piece[: spans[0][0]].strip() if spans else piece
            pps: list[tuple[str, str]] = []
            for k, (_s, e, prep) in enumerate(spans):
                end = spans[k + 1][0] if k + 1 < len(spans) else len(piece)
                pps.append((prep, piece[e:end].strip()))
            # "the table in the bedroom": an "in ROOM" right after a place belongs to that place
            merged: list[tuple[str, str]] = []
            for prep, np in pps:
                if merged and prep in ("in", "of") and re.match(r"^(?:the |a |my )?(?:another |other |a different |different |a second )?(" + _ROOM_RE + r")$", np) and merged[-1][0] not in ("next to",) \
                        and merged[-1][1] and not re.match(r"^(?:the |a |my )?(" + _ROOM_RE + r")$", merged[-1][1]):
                    merged[-1] = (merged[-1][0], merged[-1][1] + " in " + np)
                elif prep == "of" and merged:
                    merged[-1] = (merged[-1][0], merged[-1][1] + " of " + np)
                elif prep in ("with", "for", "so", "so that", "under", "behind", "by") and prep != "by":
                    if prep == "with" and merged and merged[-1][0] not in ("from",):
                        # "the couch with the cushions": pick the furniture holding those objects
                        merged[-1] = (merged[-1][0], merged[-1][1] + " |with " + np)
                    else:
                        self.warnings.append(f"ignored phrase {prep!r} {np!r} in {orig!r}")
                else:
                    merged.append((prep, np))
            if head and items and bare_and[piece_no] and items[-1].get("objs"):
                prev_pps = items[-1]["pps"]
                ref_k = next((k for k, (prep, np) in enumerate(prev_pps) if re.fullmatch(_NEXT, prep) and np.strip() not in ("each other", "one another")), None)
                has_dest = any(prep not in ("from", "out of") and not re.fullmatch(_NEXT, prep) for prep, _np in prev_pps)
                own_ref = any(re.fullmatch(_NEXT, prep) or prep in ("from", "out of") for prep, _np in merged)
                last_piece = piece_no == len(pieces) - 1
                if ref_k is not None and ref_k == len(prev_pps) - 1 and not own_ref and (
                        (not merged and (last_piece or not has_dest)) or (not has_dest and self._already_at(head, merged))):
                    # "next to the toy vehicle and candle (on the table)": a second reference, not an object to move
                    prep, np = prev_pps[ref_k]
                    prev_pps[ref_k] = (prep, np + " and " + head)
                    prev_pps.extend(merged)
                    continue
            if head:
                if head.startswith("next to each other") or head == "each other":
                    if items:
                        items[-1]["each_other"] = True
                    continue
                found = self._objects(head, None)
                generic = re.fullmatch(r"(?:all\s+)?(?:of\s+)?(?:these|those|the|all|my|some|everything|the rest of the)?\s*(?:objects|things|items|stuff|belongings|everything)(?: around)?|everything", head)
                src_np = next((np for prep, np in merged if prep in ("from", "out of")), None)
                if generic and src_np and self.scene is not None and not any(op.kind == "move" for op in self.ops):
                    # "move these objects from the kitchen counter to ...": what is on that counter
                    src = self._place(src_np)
                    if src is not None and src.kind in ("furniture", "room"):
                        found = [o.id for o in self.scene.objects
                                 if self.world.where.get(o.id) == src.id or (src.kind == "room" and self.world.room_of(o.id) == src.id)] or None
                if found is None:
                    # "the salt and pepper shakers": a continuation of a next-to list
                    if items and items[-1].get("next_np") and not merged:
                        items[-1]["next_np"] += " and " + head
                        continue
                    problems.append(head)
                    continue
                if not found:
                    problems.append(head)
                    continue
                items.append({"np": head, "objs": found, "pps": merged})
            elif items:
                items[-1]["pps"].extend(merged)
            else:
                items.append({"np": "", "objs": None, "pps": merged})
        for it in items:
            pps_it = it["pps"]
            has_from = any(prep in ("from", "out of") for prep, _np in pps_it)
            for idx, (prep, np) in enumerate(pps_it):
                if not has_from and it.get("objs") and prep in ("on", "in", "inside", "within", "on top of", "at") \
                        and any(p2 in ("to", "onto", "into") for p2, _ in pps_it[idx + 1:]):
                    # "shift the mug on the counter over to another counter": where it is now
                    prep = "from"
                if prep in ("next to", "near", "beside", "besides", "close to", "near to", "by the side of", "adjacent to", "alongside", "by"):
                    if np.strip() in ("each other", "one another"):
                        it["each_other"] = True
                    else:
                        it["next_np"] = np
                elif prep == "from" or prep == "out of":
                    it["from_np"] = np
                elif prep in ("to", "onto", "into", "on", "in", "inside", "within", "inside of", "on top of", "at", "in front of"):
                    if it.get("to_np") and prep == "in" and re.match(r"^(?:the |a |my )?(?:another |other |a different |different |a second )?(" + _ROOM_RE + r")$", np) \
                            and not re.match(r"^(?:the |a |my )?(" + _ROOM_RE + r")$", it["to_np"]) and " in " not in it["to_np"]:
                        # "on another chair next to the table in the living room": the room narrows the chair
                        it["to_np"] += " in " + np
                        continue
                    it["to_np"] = np
                    it["to_prep"] = prep
                    it["own_to"] = True
        if problems and all(re.fullmatch(r"(?:these|some|the|my|all|all the|all of the|those)?\s*(?:objects|things|items|stuff|belongings)(?: around)?", p) for p in problems) and not any(it.get("objs") for it in items):
            self.warnings.append(f"framing sentence, no task: {orig!r}")
            return
        if problems:
            self.unparsed.append(orig)
            self.warnings.append(f"unknown object(s) {', '.join(repr(p) for p in problems)} in {orig!r}")
            return
        # objects without their own phrases take the next item's (distributive), else the previous one's
        for key in ("from_np", "to_np", "to_prep", "next_np", "each_other"):
            for k, it in enumerate(items):
                if key in it or it["objs"] is None:
                    continue
                donors = [j for j in items[k + 1:] if key in j and j["objs"] is not None]
                if key in ("to_np", "to_prep") and it.get("next_np") and self._reference(it["next_np"]) in self.world.where:
                    # "placing the lamp next to the vase, and the ramekin on the coffee table": the
                    # lamp goes where the vase is; the table is the ramekin's own
                    continue
                if key in ("to_np", "from_np", "to_prep", "each_other") and donors:
                    it[key] = donors[0][key]
                    if key == "from_np":
                        it["donated_from"] = True
                elif key == "next_np" and donors and "to_np" not in it and "to_np" not in donors[0]:
                    it[key] = donors[0][key]  # "the basket and bottle next to the washing machine"
        items_real = [it for it in items if it["objs"] is not None]
        merged_items: list[dict[str, Any]] = []
        for it in items_real:
            prev = merged_items[-1] if merged_items else None
            if prev is not None and it.get("each_other") and prev.get("each_other") and it.get("to_np") == prev.get("to_np") \
                    and it.get("from_np") == prev.get("from_np"):
                prev["objs"] = prev["objs"] + it["objs"]
                prev["np"] = prev["np"] + " and " + it["np"]
            else:
                merged_items.append(dict(it))
        items_real = merged_items
        orphans = [it for it in items if it["objs"] is None]
        if not items_real:
            # "put them on the table": pronoun-less clause that only gives a place
            if self.pending or self.last_objects:
                them = [o for o, _ in self.pending] or list(self.last_objects)
                spec = orphans[0] if orphans else {}
                items_real = [{"np": "them", "objs": them, **{k: v for k, v in spec.items() if k not in ("np", "objs", "pps")}}]
                for prep, np in spec.get("pps", []):
                    if prep in ("next to", "near", "beside") and np.strip() in ("each other",):
                        items_real[0]["each_other"] = True
            else:
                self.unparsed.append(orig)
                return
        new_objects: list[str] = []
        pend_src = {o: s for o, s in self.pending}
        # items sharing a destination phrase go to one and the same place
        sharing: dict[str, list[str]] = {}
        for it in items_real:
            if it.get("to_np"):
                sharing.setdefault(it["to_np"], []).extend(it["objs"])
        resolved: dict[str, Place | None] = {}
        chain: dict[str, str] = {}
        for it in items_real:
            objs: list[str] = it["objs"]
            src_place = self._place(it["from_np"]) if it.get("from_np") else None
            if it.get("from_np") and src_place is None and self.scene is not None:
                self.unparsed.append(orig)
                self.warnings.append(f"unknown place {it['from_np']!r} in {orig!r}")
                return
            if src_place is not None and self.scene is not None and it["np"] not in ("them", "it"):
                at_src: list[str] = (self._objects_at(it["np"], self._objects(it["np"], None) or objs, it["from_np"], src_place)
                                     or self._objects(it["np"], src_place.id) or objs)
                _w, count, every, _a = self._quantity(it["np"])
                if not (it.get("donated_from") and ((count is not None and len(at_src) < count) or every)):
                    # "both jugs / all the mugs and the hat that is in the laundry room": the hat's
                    # source does not narrow "both" below two or "all" to some
                    objs = at_src
            if src_place is not None and src_place.kind == "furniture" and objs:
                # "the plant on the table in the living room": the table it is on, when two fit the phrase
                on_now = self.world.where.get(objs[0], "")
                if on_now != src_place.id and self._same_spot(on_now, src_place.id):
                    src_place = Place(on_now, "furniture")
            new_objects.extend(objs)
            if "to_np" not in it:
                if (it.get("each_other") or it.get("next_np")) and self._refine_next_to(objs, it, orig):
                    continue
                if it.get("next_np") and self.scene is not None:
                    # "place the hammers next to the basket": put them where the basket is
                    ref = self._reference(it["next_np"])
                    if ref is not None and ref in self.scene.furniture_index:
                        # next to a piece of furniture: on the floor beside it
                        spot: str | None = self.scene.furniture_index[ref].room
                    else:
                        spot = self.world.where.get(ref or "")
                    if ref is not None and spot:
                        kind = "room" if spot in self.scene.room_index else "furniture"
                        self._emit_moves(objs, Place(spot, kind, floor=kind == "room"), "on", ref, False,
                                         src_place.id if src_place else None, orig, pend_src)
                        continue
                last_move = next((op for op in reversed(self.ops) if op.kind == "move" and op.target), None)
                if it.get("each_other") and last_move is not None and self.scene is not None and not any(o in {op.obj for op in self.ops} for o in objs):
                    # "then place a candle and a towel next to each other": where the last thing went
                    kind = "room" if last_move.relation == "floor" else "furniture"
                    self.warnings.append(f"no destination in {orig!r}: using {last_move.target!r}, where the last object went")
                    self._emit_moves(objs, Place(last_move.target or "", kind, floor=kind == "room"), "on", None, True,
                                     src_place.id if src_place else None, orig, pend_src)
                    continue
                # "Take the cellphone from the table" ... a later clause says where
                self.pending.extend((o, src_place.id if src_place else pend_src.get(o)) for o in objs)
                self.pending_groups.update({o: self.group for o in objs})
                self.pending_clause = orig
                continue
            holder_np = it["to_np"].split("|with ", 1)[1] if "|with " in it["to_np"] else None
            it["to_np"] = it["to_np"].split(" |with ", 1)[0].split("|with ", 1)[0]
            key = it["to_np"]
            if re.search(r"\b(?:another|other|different|new)\b", key) and it.get("own_to") and sum(1 for x in items_real if x.get("own_to")) > 1:
                # "the cable on another table, the set on another table": other than each one's own
                key = f"{key}#{id(it)}"
                sharing[key] = objs
                resolved.setdefault(key, self._place(it["to_np"], exclude={src_place.id} if src_place else set(), near_objects=objs))
            if key not in resolved:
                resolved[key] = self._place(key, exclude={src_place.id} if src_place else set(), near_objects=sharing.get(key, objs))
            dest = resolved[key]
            if dest is None:
                self.unparsed.append(orig)
                self.warnings.append(f"unknown place {it['to_np']!r} in {orig!r}")
                return
            ref = None
            if it.get("next_np"):
                ref = self._reference(it["next_np"])
                if ref is None:
                    self.unparsed.append(orig)
                    self.warnings.append(f"unknown reference {it['next_np']!r} in {orig!r}")
                    return
                if ref in (self.scene.furniture_index if self.scene else {}) and dest.kind == "room" and not dest.floor \
                        and self.world.room_of(ref) == dest.id:
                    # "next to the chair in the living room": on the floor beside the chair
                    dest = Place(dest.id, "room", floor=True)
                # "on the table next to the lamp": the table the lamp is on, when it fits the phrase
                there = self.world.where.get(ref, "")
                if (dest.kind == "furniture" and self.scene is not None and there in self.scene.furniture_index
                        and there != dest.id and not re.search(r"\b(?:another|other|new|different)\b", it["to_np"])
                        and self.scene.furniture_index[there].cls == self.scene.furniture_index[dest.id].cls
                        and self.scene.furniture_index[there].room == self.scene.furniture_index[dest.id].room):
                    dest = Place(there, "furniture")
                elif (dest.kind == "furniture" and self.scene is not None and there in self.scene.furniture_index
                        and there != dest.id and re.search(r"\b(?:another|other)\b", it["to_np"])
                        and self.scene.furniture_index[there].cls == self.scene.furniture_index[dest.id].cls
                        and all(self.world.where.get(o) != there for o in objs)):
                    # "next to the mouse pad on the other table": "the other table" is the one the
                    # mouse pad is on (the object cannot be next to it anywhere else)
                    dest = Place(there, "furniture")
                ref_moves = [op for op in self.ops if op.kind == "move" and op.obj == ref]
                loose = bool(ref_moves) and ref_moves[-1].extra.get("room_only") and ref_moves[-1].group < self.group
                if (dest.kind == "furniture" and self.scene is not None and ref in self.scene.object_index
                        and (self.world.where.get(ref, "") != dest.id or loose) and it.get("own_to")
                        and not any(ref in x["objs"] for x in items_real)
                        and not any(op.kind == "move" and op.obj == ref and not op.extra.get("room_only") for op in self.ops)):
                    # "place the lamp next to the vase on the stool": the vase must be on the stool too
                    # (unless an earlier step put it on a piece of furniture on purpose)
                    self._emit_moves([ref], dest, it.get("to_prep", "on"), None, False, None, orig, pend_src)
                    new_objects.append(ref)
            if holder_np:
                holder = self._holder(holder_np, dest)
                if holder:
                    dest = holder
            waiting = [o for o, _ in self.pending if o not in objs and o not in {op.obj for op in self.ops}]
            if waiting and it["np"] not in ("them", "it"):
                # elided destination: earlier objects go where this one goes, each in its own step
                here = self.group
                for o in waiting:
                    self.group = self.pending_groups.get(o, here)
                    self._emit_moves([o], dest, it.get("to_prep", "on"), None, False,
                                     src_place.id if src_place else pend_src.get(o), orig, pend_src)
                self.group = here
                new_objects[:0] = waiting
            if self.want_filled and re.search(r"\bfilled\b", it["np"]):
                # "bring a filled water bottle": fill it first
                for o in objs:
                    self.ops.append(Op("fill", obj=o, target=o, group=self.group, desc=f"Fill {o}"))
            self._emit_moves(objs, dest, it.get("to_prep", "on"), ref, bool(it.get("each_other")),
                             src_place.id if src_place else None, orig, pend_src)
            if it.get("each_other") and objs:
                # "the hat from the dining room and the frame side by side on the table": one chain
                # across items that carry their own source phrases
                prev_obj = chain.get(it["to_np"])
                j = self._last_op_on(objs[0])
                op = self.ops[j] if j >= 0 else None
                if prev_obj is not None and op is not None and op.kind == "move" and op.next_to is None and op.obj != prev_obj:
                    op.next_to = prev_obj
                    op.desc = _move_desc(op.obj or "", op.target or "", op.relation, prev_obj)
                    k = self._last_op_on(prev_obj)
                    if k >= 0 and k != j and k not in op.after:
                        op.after.append(k)
                chain[it["to_np"]] = objs[-1]
        self.pending = [(o, s) for o, s in self.pending if o not in {op.obj for op in self.ops}]
        self.last_objects = list(dict.fromkeys(new_objects))

    def _leave(self, rest: str, orig: str) -> None:
        """"Leave X by the bed" is a move; "leave X as it is" or "leave the lamp on the table" where
        it already stands is a no-op (a warning, never a silent drop)."""
        if re.search(r"\bas (?:they|it) (?:are|is|were|was)\b|\b(?:alone|where (?:they|it) (?:are|is))\b", rest) or not _PREP.search(rest):
            self.warnings.append(f"no-op kept as is: {orig!r}")
            return
        n0, where0 = len(self.ops), dict(self.world.where)
        self._move(rest, orig, clause_verb="leave")
        new = self.ops[n0:]
        if new and all(op.kind == "move" and op.next_to is None and self._same_spot(where0.get(op.obj or "", ""), op.target or "") for op in new):
            del self.ops[n0:]
            self.world.where.clear()
            self.world.where.update(where0)
            self.warnings.append(f"no-op kept as is (already there): {orig!r}")

    def _same_spot(self, here: str, there: str) -> bool:
        """The same piece, or one of the same class in the same room (the phrase fits both)."""
        if here == there:
            return True
        idx = self.scene.furniture_index if self.scene is not None else {}
        return here in idx and there in idx and idx[here].cls == idx[there].cls and idx[here].room == idx[there].room

    def _already_at(self, head: str, pps: list[tuple[str, str]]) -> bool:
        """Is the object of `head` already on the place the phrases name (then it is a reference)?"""
        objs = self._objects(head, None)
        if not objs or self.scene is None:
            return False
        dest_np = next((np for prep, np in pps if prep not in ("from", "out of")), None)
        dest = self._place(dest_np) if dest_np else None
        if dest is None:
            return False
        here = self.world.where.get(objs[0], "")
        if dest.kind == "furniture":
            return here == dest.id
        return self.world.room_of(objs[0]) == dest.id

    def _objects_at(self, np: str, objs: list[str], place_np: str, place: Place) -> list[str] | None:
        """"The shoes in the chest of drawers" with shoes in three chests: a plural phrase keeps
        every object held by furniture that fits the place phrase, not only by the first one."""
        if self.scene is None or place.kind != "furniture" or len(objs) < 2:
            return None
        if re.search(r"\b(?:these|those|them|objects|items|things|everything)\b", np):
            return None  # "all these objects": the ones named before, wherever they are now
        _w, number, everything, _a = self._quantity(_clean_np(np).lower())
        if not (everything or _looks_plural(_w)) or number is not None:
            return None
        if re.search(r"\b(?:another|other|new|different|same)\b", place_np):
            return None
        cls = self.scene.furniture_index[place.id].cls
        m = re.search(r"\b(" + _ROOM_RE + r")\b", place_np.lower())
        rooms = set(self.world.rooms_of_class(ROOMS[m.group(1)])) if m else None
        holders = {f.id for f in self.scene.furniture if f.cls == cls and (rooms is None or f.room in rooms)}
        return [o for o in objs if self.world.where.get(o) in holders] or None

    def _holder(self, np: str, dest: Place) -> Place | None:
        objs = self._objects(np, None)
        if not objs or self.scene is None:
            return None
        cls = self.scene.furniture_index[dest.id].cls if dest.kind == "furniture" else None
        for o in objs:
            w = self.world.where.get(o)
            if w and w in self.scene.furniture_index and (cls is None or self.scene.furniture_index[w].cls == cls):
                return Place(w, "furniture")
        return None

    def _reference(self, np: str, near: list[str] | None = None) -> str | None:
        first = np.split(" and ")[0]
        objs = self._objects(first, None)
        if objs:
            return objs[0]
        m = re.match(r"^(.*?)\s+(?:in|on|from|inside) (.+)$", first)
        if m and self.scene is not None:
            # "beside the bowl in the bathroom": the bowl there
            where = self._place(m.group(2))
            objs = self._objects(m.group(1), where.id) if where is not None else None
            if objs:
                return objs[0]
        p = self._place(first)
        if p is None or p.kind != "furniture":
            return None
        moved = {op.obj for op in self.ops if op.kind == "move"}
        if near and near[0] in moved and self.scene is not None and not re.search(r"\b(?:in|of|inside)\b", first) \
                and not re.match(r"^(?:" + _ROOM_RE + r")\b", first.removeprefix("the ")):
            # "move it to the entryway and put it next to the shelves": the shelves in that room
            room = self.world.room_of(near[0])
            cls = self.scene.furniture_index[p.id].cls
            here = [f.id for f in self.scene.furniture if f.cls == cls and f.room == room]
            if here and p.id not in here:
                return here[0]
        return p.id

    def _refine_next_to(self, objs: list[str], it: dict[str, Any], orig: str) -> bool:
        """"Place them next to each other" after a move: constrain the moves just made."""
        earlier = [op for op in self.ops if op.kind == "move" and op.obj in objs]
        if not earlier:
            return False
        ref = self._reference(it["next_np"], objs) if it.get("next_np") else None
        last: dict[str, Op] = {}
        for op in earlier:
            last[op.obj] = op  # type: ignore[index]
        chain = [last[o] for o in objs if o in last]
        if ref is None and len({op.target for op in chain}) > 1:
            # "the cable on the table and the mat and the pineapple on the bedside table, placing
            # them next to each other": only things put on the same piece can be next to each other
            chain = [op for op in chain if op.target == chain[-1].target]
        if chain and all(op.group < self.group for op in chain) and self.scene is not None:
            # "First, bring the cups to the table. Then, place them next to the teapot": a later
            # step of its own, so the cups are placed again (next to it) after they arrived
            ops_before = len(self.ops)
            for k, op in enumerate(chain):
                link = ref if ref is not None else (chain[k - 1].obj if k > 0 else None)
                if link is None or link == op.obj:
                    continue
                new = Op("move", obj=op.obj, target=op.target, relation=op.relation, source=op.target,
                         group=self.group, desc=_move_desc(op.obj or "", op.target or "", op.relation, link),
                         next_to=link, extra={"room_only": False})
                self.ops.append(new)
            if len(self.ops) > ops_before:
                self.refinements += 1
                return True
        if ref is not None:
            for op in chain:
                if self.scene is not None and ref in self.scene.furniture_index and op.extra.get("room_only") \
                        and self.world.room_of(ref) == self.world.room_of(op.target or ""):
                    # "move it to the dining room and put it next to the chair": the floor beside the chair
                    op.target, op.relation, op.extra["room_only"] = self.scene.furniture_index[ref].room, "floor", False
                    self._update_where(op.obj or "", op.target)
                op.next_to = ref
                op.desc = _move_desc(op.obj or "", op.target or "", op.relation, ref)
        else:
            for a, b in itertools.pairwise(chain):
                b.next_to = a.obj
                b.desc = _move_desc(b.obj or "", b.target or "", b.relation, a.obj)
                ia = self.ops.index(a)
                if ia not in b.after:
                    b.after.append(ia)
        self.refinements += 1
        return True

    def _emit_moves(self, objs: list[str], dest: Place, prep: str, ref: str | None, each_other: bool,
                    source: str | None, orig: str, pend_src: dict[str, str | None]) -> None:
        prev_obj: str | None = None
        if ref is not None and ref in objs:
            self.warnings.append(f"{ref!r} cannot be placed next to itself in {orig!r}")
            ref = None
        for o in objs:
            target = dest.id
            relation = "on"
            if dest.floor:
                target = dest.id or (self.world.room_of(o) or "")
                relation = "floor"
            elif dest.kind == "room":
                # refinement: "move X to the bedroom and put it on the bedside table" is one move
                surface = self.world.surface_in(dest.id)
                if surface is None:
                    relation = "floor"
                else:
                    target = surface
            elif dest.kind == "furniture" and self.scene is not None:
                cls = self.scene.furniture_index[dest.id].cls
                relation = "within" if (cls in CONTAINERS or prep in ("in", "into", "inside", "within", "inside of")) and cls not in ("table", "counter", "couch", "bed", "chair", "shelves", "bench", "stool") else "on"
                if prep in ("on", "onto", "on top of"):
                    relation = "on"  # "on the chest of drawers": on top, though it also holds things inside
            # a refinement of a move in the same group: same object, and either the same place or a
            # piece of furniture in the room it was moved to ("... to the bedroom. Place it on the bed.")
            latest = [op for op in self.ops if op.kind == "move" and op.obj == o]
            same = [op for op in latest if op.group == self.group]
            if not same and latest and latest[-1].extra.get("room_only") and dest.kind == "furniture" and self.scene is not None \
                    and latest[-1].group < self.group and self.world.room_of(latest[-1].target or "") == self.world.room_of(target):
                # "First, bring the books to the bedroom. Then (dust them and) arrange them on the
                # chest of drawers": a later step of its own, after everything of the first step
                # (and after the dusting); the first trip ends on the floor, so it does not already
                # put them on the chest of drawers
                first = latest[-1]
                if first.target == target:
                    first.target, first.relation = self.world.room_of(first.target or "") or first.target, "floor"
                    first.desc = _move_desc(o, first.target or "", first.relation, first.next_to)
            elif not same and latest and latest[-1].target == target and (dest.kind == "furniture" or latest[-1].extra.get("room_only")):
                # moved there already in an earlier step: only the placement detail is new
                same = latest[-1:]
            if same and self.scene is not None and dest.kind in ("furniture", "room"):
                prev = same[-1]
                room_refine = dest.kind == "furniture" and prev.extra.get("room_only") and self.world.room_of(prev.target or "") == self.world.room_of(target)
                if dest.floor and prev.extra.get("room_only") and self.world.room_of(prev.target or "") == target:
                    # "... to the bedroom. Place it on the floor next to the bed": one move, to that floor
                    prev.relation, prev.extra["room_only"] = "floor", False
                    prev.target = target
                    room_refine = True
                if room_refine or prev.target == target or (dest.kind == "room" and self.world.room_of(prev.target or "") == dest.id):
                    if room_refine and not dest.floor:
                        prev.target, prev.relation, prev.extra["room_only"] = target, relation, False
                    link = ref or (prev_obj if each_other else None)
                    if link:
                        prev.next_to = link
                        if link == prev_obj and prev_obj is not None:
                            j = self._last_op_on(prev_obj)
                            if j not in prev.after and self.ops[j] is not prev:
                                prev.after.append(j)
                        else:
                            self._after_reference(prev, link)
                    prev.desc = _move_desc(o, prev.target or "", prev.relation, prev.next_to)
                    self.refinements += 1  # understood, even when it only confirms the place
                    self._update_where(o, prev.target or "")
                    prev_obj = o
                    continue
            op = Op("move", obj=o, target=target, relation=relation, source=source or pend_src.get(o) or self.world.where.get(o),
                    group=self.group, desc=_move_desc(o, target, relation, ref), next_to=ref,
                    extra={"room_only": dest.kind == "room"})
            if each_other and prev_obj is not None:
                op.next_to = prev_obj
                op.desc = _move_desc(o, target, relation, prev_obj)
            self.ops.append(op)
            if each_other and prev_obj is not None:
                op.after.append(self._last_op_on(prev_obj))
            self._update_where(o, target)
            prev_obj = o

    def _after_reference(self, op: Op, ref: str) -> None:
        """A refined move now goes next to an object whose own move comes later in the same step
        ("Move the lamp and the vase to the kitchen. Place the lamp next to the vase ..."): put the
        refined move after it, so the dependency on the reference can point forward."""
        i = self.ops.index(op)
        later = [j for j in range(i + 1, len(self.ops)) if self.ops[j].kind == "move" and self.ops[j].obj == ref
                 and self.ops[j].group == op.group]
        if not later or any(i in o.after for o in self.ops):
            return
        self.ops.pop(i)
        self.ops.append(op)
        last = len(self.ops) - 1
        for o in self.ops:
            o.after = [last if a == i else a - 1 if a > i else a for a in o.after]
        op.after = [a for a in op.after if a != last]

    def _last_op_on(self, obj: str) -> int:
        return max(i for i, op in enumerate(self.ops) if op.obj == obj)

    def _update_where(self, obj: str, place: str) -> None:
        if place:
            self.world.where[obj] = place
            if self.scene is not None and place in self.scene.furniture_index:
                self.last_place = Place(place, "furniture")

    # -- object states ------------------------------------------------------------------------------
    def _state(self, kind: str, rest: str, orig: str) -> None:
        tools: list[str] = []
        m = re.search(r"\s+(?:with|using)\s+(?!water\b|soap\b)(.*)$", rest)
        if m:
            tools = self._objects(m.group(1), None) or []
            rest = rest[: m.start()]
        rest = re.sub(r"^down\s+", "", rest)
        rest = re.sub(r"\s+(?:that|which) (?:is|are) (?:currently |now )?(?=(?:in|on|inside|at)\b)", " ", rest)
        rest = re.sub(r"\b(?:with water|with soap|under the (?:faucet|tap)|in the sink|at the sink|thoroughly|properly|up)\b", "", rest)
        targets: list[tuple[str, str]] = []  # (id, "object"|"furniture")
        for piece in [p for p in re.split(r",\s*(?:and\s+)?|\s+and\s+", rest) if p.strip()]:
            piece = piece.strip()
            head_np = re.sub(r"\s+(?:in|on|from) .*$", "", piece)
            objs = self._objects(head_np, None)
            if objs:
                src = re.search(r"\b(?:in|on|from) (.+)$", piece)
                if src and self.scene is not None:
                    p = self._place(src.group(1))
                    if p:
                        objs = self._objects_at(head_np, objs, src.group(1), p) or self._objects(head_np, p.id) or objs
                targets.extend((o, "object") for o in objs)
                continue
            p = self._place(piece)
            if p is not None and p.kind == "room" and kind == "clean":
                self.warnings.append(f"framing sentence, no task: {orig!r}")
                return
            if p is not None and p.kind == "furniture":
                last = re.sub(r"\s+(?:in|of) .*$", "", piece).split()[-1:]
                if self.scene is not None and last and last[0] != "shelves" and _looks_plural(last[0]) and re.match(r"^(?:all |both |the )", piece):
                    # "wipe down the counters": every counter of that room
                    f0 = self.scene.furniture_index[p.id]
                    targets.extend((f.id, "furniture") for f in self.scene.furniture if f.cls == f0.cls and f.room == f0.room)
                    continue
                targets.append((p.id, "furniture"))
                continue
            if p is not None and kind in ("open", "close") and p.kind == "location":
                targets.append((p.id, "furniture"))
                continue
            self.unparsed.append(orig)
            self.warnings.append(f"nothing to {kind.replace('_', ' ')} in {piece!r}")
            return
        if not targets:
            self.unparsed.append(orig)
            return
        flag = {"clean": "is_clean", "fill": "is_filled", "power_on": "is_powered_on", "power_off": "is_powered_on"}.get(kind)
        if flag and self.scene is not None and len(targets) > 1:
            # "I will wash them" after moving a plate, a cup and a candle: only what can be washed
            able = [(t, w) for t, w in targets if w != "object" or flag in self.scene.object_index[t].states]
            if able and len(able) < len(targets):
                self.warnings.append(f"{', '.join(t for t, _ in targets if (t, _) not in able)}: cannot be {kind.replace('_', ' ')}ed; left out")
                targets = able
        objs_here = []
        for tid, what in targets:
            verb = {"power_on": "Turn on", "power_off": "Turn off"}.get(kind, kind.capitalize())
            op = Op(kind, obj=tid if what == "object" else None, target=tid, group=self.group, desc=f"{verb} {tid}",
                    extra={"lets": self.clause_lets})
            # "clean the table with them": the tools must have been brought first
            op.after.extend(self._last_op_on(t) for t in tools if any(o.obj == t for o in self.ops))
            self.ops.append(op)
            if what == "furniture":
                self.last_place = Place(tid, "furniture")
            if what == "object":
                objs_here.append(tid)
        if objs_here:
            self.last_objects = objs_here

    # -- inspection and navigation ---------------------------------------------------------------
    def _inspect(self, rest: str, orig: str, low: str) -> None:
        modes = set()
        for word, mode in (("thermal", "inspect_thermal"), ("visual", "inspect_visual"), ("infrared", "inspect_thermal"), (r"ir\b", "inspect_thermal"),
                           (r"rgb\b", "inspect_visual"), ("optical", "inspect_visual"), (r"colou?r camera", "inspect_visual"), ("heat", "inspect_thermal")):
            if re.search(r"\b" + word, low):
                modes.add(mode)
        mod = r"(?:ir|rgb|infrared|thermal|visual|optical|colou?r|heat)"
        adverb = (r"(?:visually|thermally|visual|thermal|infrared|optically|(?:with |using )?(?:the |an? |their |its |both )?" + mod
                  + r"(?:\s*(?:and|,|/|&)\s*(?:an? |the )?" + mod + r")*(?: cameras?| sensors?| imagers?)|using .*|in (?:the )?(?:ir|infrared|visible)(?: spectrum)?)")
        rest = re.sub(r"(?:,\s*)?\b(?:both\s+)?" + adverb + r"(?:(?:\s*,\s*|\s+)(?:and|as well as|plus)?\s*" + adverb + r")*(?:\s+(?:as well|too))?(?=$|\s|,)", " ", rest)
        rest = re.sub(r"\b(?:for (?:hot ?spots|heat|damage|anomalies|defects|leaks)|carefully|closely|thoroughly|quickly|in turn)\b", " ", rest)
        rest = re.sub(r"(?:\s*,\s*|\s+)(?:and|plus)\s*$", "", rest.strip(" ,"))
        if not modes:
            modes = {"inspect_visual"}
        places = self._targets(rest.strip(" ,"))
        if not places:
            self.unparsed.append(orig)
            return
        for loc in places:
            for mode in sorted(modes, key=lambda m: 0 if m == "inspect_visual" else 1):
                word = "Visually" if mode == "inspect_visual" else "Thermally"
                self.ops.append(Op(mode, target=loc, group=self.group, desc=f"{word} characterize {_pretty(loc)}"))

    def _report(self, rest: str, orig: str) -> None:
        """"write a report for each point": one report per place, after the inspections there
        (an AND-dependency on exactly those); "write a report" alone waits for every inspection."""
        m = re.match(r"^(?:up\s+)?(?:an?|the|one|separate|final|short|brief|combined|joint|fused|\s)*\s*(?:reports?|summary|summaries|write-ups?|findings|results)?\s*(.*)$", rest.strip())
        tail = m.group(1).strip() if m else rest.strip()
        tail = re.sub(r"^per\s+", "each ", tail)
        tail = re.sub(r"^(?:on|for|about|of|at|from)\s+", "", tail)
        tail = re.sub(r"\s+(?:afterwards|afterward|after that|then|too|as well)$", "", tail)
        tail = re.sub(r"^(?:the\s+)?(?:findings|results|inspections?|observations)\s*(?:(?:for|of|at|on|from)\s+)?", "", tail)
        inspected = [i for i, op in enumerate(self.ops) if op.kind in ("inspect_visual", "inspect_thermal")]
        if not tail or re.fullmatch(r"(?:them|it|everything|all|all of them|what (?:was|you) (?:found|saw)|the mission)", tail):
            if tail in ("them", "all of them") and inspected:
                places = list(dict.fromkeys(self.ops[i].target for i in inspected if self.ops[i].target))
            else:
                self.ops.append(Op("report", target=None, group=self.group, desc="Write the report", after=list(inspected)))
                return
        else:
            if re.fullmatch(r"(?:each|every|both|all)(?: of them| one| place| location| point| poi| point of interest| site| target)?", tail) and inspected:
                places = list(dict.fromkeys(self.ops[i].target for i in inspected if self.ops[i].target))
            else:
                places = self._targets(tail)  # type: ignore[assignment]
        if not places:
            self.unparsed.append(orig)
            return
        for loc in places:
            mine = [i for i in inspected if self.ops[i].target == loc]
            self.ops.append(Op("report", target=loc, group=self.group, desc=f"Write the report for {_pretty(loc or '')}",
                               after=mine, extra={"own_deps": bool(mine)}))

    def _navigate(self, rest: str, orig: str) -> None:
        rest = re.sub(r"^(?:to|towards|around|through|over to|back to)\s+", "", rest.strip())
        places = self._targets(rest)
        if not places:
            self.unparsed.append(orig)
            return
        for loc in places:
            self.ops.append(Op("navigate", target=loc, group=self.group, desc=f"Go to {_pretty(loc)}"))

    def _targets(self, np: str) -> list[str]:
        """Places for inspection or navigation: team locations ("both points of interest", "poi 2")
        or world rooms and furniture."""
        np = _clean_np(np).lower()
        words, number, everything, _ = self._quantity(np)
        pois = [loc for loc in self.team.location_ids if _is_poi(loc)]
        words = re.sub(r"^(?:(?:of|the)\s+)+", "", words)
        if re.fullmatch(r"(?:points? of interest|pois?|inspection points?|targets?|points?|sites?|inspection sites?)", words) and pois:
            if everything or (number is not None and number >= len(pois)) or re.match(r"(?:points|pois|targets|sites|inspection points|inspection sites)\b", words):
                if number is not None and number != len(pois):
                    self.warnings.append(f"{np!r}: the team has {len(pois)} points of interest")
                return pois
            return pois[:1]
        m = re.fullmatch(r"(?:points? of interest|pois?|targets?|points?|sites?)\s*_?#?\s*(\d+(?:(?:\s*,\s*|\s+and\s+|\s*&\s*)\d+)*)", words)
        if m:
            out_p = []
            for num in re.findall(r"\d+", m.group(1)):
                loc = next((p for p in pois if re.sub(r"\D", "", p) == num), None)
                if loc is None:
                    return []
                out_p.append(loc)
            return out_p
        out: list[str] = []
        parts = [p.strip() for p in re.split(r",\s*(?:and\s+)?|\s+and\s+|\s+as well as\s+", np) if p.strip()]
        for part in parts:
            part = re.sub(r"^(?:to|towards|over to|on to|then)\s+", "", part)
            if len(parts) > 1:
                sub = self._targets(part)
                if sub:
                    out.extend(x for x in sub if x not in out)
                    continue
            if part in self.team.location_ids or slug(part) in self.team.location_ids:
                out.append(part if part in self.team.location_ids else slug(part))
                continue
            p = self._place(part)
            if p is None:
                return []
            out.append(p.id)
        return out


_CONNECTIVES = re.compile(
    r"\b(?:" + "|".join(re.escape(w) for w in sorted({*ORDER_FIRST, *ORDER_AFTER, *FILLERS, "also", "and", "please", "now", "then",
                                                       "as well as", "additionally", "in addition", "meanwhile", "but",
                                                       "at the same time", "simultaneously"}, key=len, reverse=True)) + r")\b")


def _only_connectives(clause: str) -> bool:
    """"To begin", "Please, then": ordering and politeness words only."""
    return not re.sub(r"[\s,;:.!]+", "", _CONNECTIVES.sub(" ", clause.lower()))


def _relative_source(text: str) -> str:
    """"the jug that is in the kitchen" -> "the jug from the kitchen": where the object is now."""
    return re.sub(r"\b(?:that|which) (?:is|are|was|were|sits?|lies?|stands?) (?:currently |now )?(?:on top of|inside of|inside|within|in|on|at)\s+", "from ", text)


def _is_poi(loc: str) -> bool:
    return bool(re.match(r"^(?:poi|point|target)", loc))


def _looks_plural(words: str) -> bool:
    last = words.split()[-1] if words.split() else ""
    return last.endswith("s") and not last.endswith(("ss", "us", "is")) and last not in ("glass", "scissors", "toy_fruits", "spectacles")


def _pretty(loc: str) -> str:
    m = re.fullmatch(r"poi_?(\d+)", loc)
    return f"point of interest {m.group(1)}" if m else loc


def _move_desc(obj: str, target: str, relation: str, ref: str | None) -> str:
    rel = {"on": "to", "within": "into", "floor": "to the floor of"}[relation]
    text = f"Move {obj} {rel} {target}"
    return text + (f" next to {ref}" if ref else "")


def _skills(capabilities: frozenset[str]) -> frozenset[str]:
    from fleet.language.skills import robot_skills

    return robot_skills(capabilities)


def parse(instruction: str, team: Mission, scene: Scene | None = None) -> ParseOutput:
    return Parser(team, scene).parse(instruction)
