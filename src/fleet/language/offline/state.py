"""The parse state: one dataclass that every reader of the offline parser reads and updates.

Operations (`Op`) are the grounded steps the readers emit, one per task; the state also keeps what
later clauses refer back to (the objects just handled, moves still waiting for a destination, the
last place and verb) and what the parse reports (unparsed spans, warnings, resources).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from fleet.language.offline.grounding import Grounding, Place
from fleet.model import Mission
from fleet.model.scene import Scene


@dataclass
class Op:
    """One grounded step: becomes one task."""

    kind: str  # move | clean | fill | power_on | power_off | open | close | inspect_visual | inspect_thermal | navigate | advance | report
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


@dataclass
class ParseState:
    team: Mission
    scene: Scene | None
    world: Grounding
    ops: list[Op] = field(default_factory=list)
    unparsed: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    resources: dict[str, int] = field(default_factory=dict)
    uses: dict[int, list[str]] = field(default_factory=dict)
    extra_locations: dict[str, tuple[float, float]] = field(default_factory=dict)
    #: the ordering step new operations join (every op of a step waits for the previous step)
    group: int = 0
    #: the objects the last clause handled ("it", "them", "both")
    last_objects: list[str] = field(default_factory=list)
    #: (object id, source) taken without a destination yet, the clause that took them, their steps
    pending: list[tuple[str, str | None]] = field(default_factory=list)
    pending_clause: str = ""
    pending_groups: dict[str, int] = field(default_factory=dict)
    #: the last move verb and the last inspection or navigation verb, for elided verbs
    last_move_verb: str | None = None
    last_verb: str | None = None
    #: ops from this index on wait only for their own object ("... once it's there")
    own_deps_from: int | None = None
    #: the last piece of furniture acted on or put on ("on them", "there")
    last_place: Place | None = None
    #: the clause is a "let's ..." announcement (a later repetition wins)
    clause_lets: bool = False
    #: the move names "a filled X" (fill it first)
    want_filled: bool = False
    #: "poi" or "location": which places the capacity-1 rule applies to
    capacity_rule: str | None = None
    #: symbolic object counts per class, without a world
    symbolic: dict[str, int] = field(default_factory=dict)
    #: the room "there" means in "place it on the chair there"
    there_room: str | None = None
    #: earlier moves a clause refined (a refinement is understood, though it adds no task)
    refinements: int = 0
    #: the words the typo corrector knows (built on first use)
    vocab: frozenset[str] | None = None
    #: the clause the readers read, after its ordering and framing openers (for the word audit)
    clause_text: str = ""
    #: objects whose earlier moves this sentence restates in its own order
    restated: list[str] = field(default_factory=list)
    #: places a framing sentence says to clear ("We should clear off the kitchen table"), with
    #: that sentence: a later move must take things from there, or the sentence is unread
    cleared: list[tuple[str, str]] = field(default_factory=list)

    @classmethod
    def new(cls, team: Mission, scene: Scene | None) -> ParseState:
        return cls(team, scene, Grounding(team, scene))

    def new_group(self) -> None:
        """Start a new ordering step, unless the current one is still empty."""
        if any(op.group == self.group for op in self.ops) or self.group in self.pending_groups.values():
            self.group += 1

    def signature(self) -> tuple[Any, ...]:
        """Everything a clause can change: a clause that leaves it as it was understood nothing."""
        return (tuple((o.kind, o.obj, o.target, o.relation, o.next_to, tuple(o.after)) for o in self.ops),
                len(self.unparsed), len(self.warnings), tuple(self.pending), self.pending_clause, self.capacity_rule,
                tuple(sorted(self.resources.items())), tuple(sorted((k, tuple(v)) for k, v in self.uses.items())),
                self.refinements, self.group)

    def last_op_on(self, obj: str) -> int:
        return max(i for i, op in enumerate(self.ops) if op.obj == obj)

    def update_where(self, obj: str, place: str) -> None:
        if place:
            self.world.where[obj] = place
            if self.scene is not None and place in self.scene.furniture_index:
                self.last_place = Place(place, "furniture")

    def output(self) -> ParseOutput:
        return ParseOutput(self.ops, self.unparsed, self.warnings, self.resources, self.uses, self.extra_locations)
