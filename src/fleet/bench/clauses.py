"""Clause builders of the episode generator: each draws a goal kind, records its goals and returns an
imperative clause; the joiners put the clauses of a category together into one instruction.

The phrasing is drawn from several templates per goal kind, joiner and ordering word, so that
the text is not one grammar a parser could mirror; the template ids used are kept in the
episode's `x_templates`.
"""

from __future__ import annotations

import random
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field
from typing import Any

from fleet.bench.houses import FAUCET_STATES, faucet_rooms, room_kind
from fleet.bench.phrasing import a_furn, noun, plural, room_word, sentence, the_furn
from fleet.model.scene import Scene, SceneObject

CATEGORIES = ("constraint_free", "spatial", "temporal", "heterogeneous")

# -- goals ------------------------------------------------------------------------------------


@dataclass
class Goal:
    """One thing to achieve; becomes one proposition (a next-to goal adds a second one)."""

    kind: str  # "place" | "room" | "state"
    objs: list[str]  # handles, any of
    number: int = 1
    relation: str = "on"  # place: "on" | "within"
    targets: list[str] = field(default_factory=list)  # furniture (place) or rooms (room)
    predicate: str = ""  # state goals: is_clean, is_filled, is_powered_on, is_powered_off
    next_to: str | None = None  # reference entity
    group: int = 0
    after: int | None = None  # multi-step: the earlier goal on the same object
    props: list[int] = field(default_factory=list)


class Rejected(Exception):
    """The draw cannot make a good episode (nothing suitable in this house); try another."""


@dataclass
class Draft:
    rng: random.Random
    scene: Scene
    goals: list[Goal] = field(default_factory=list)
    templates: list[str] = field(default_factory=list)
    used: set[str] = field(default_factory=set)  # objects already given a goal
    ties: list[tuple[str, list[int]]] = field(default_factory=list)  # (constraint type, goal indices)

    def room(self, room_id: str) -> str:
        """The room's word in the text. Where two rooms of the house share it ("the bedroom" with two
        bedrooms) the text would not say which one the ground truth means: draw another episode."""
        kind = room_kind(room_id)
        if sum(1 for r in self.scene.rooms if room_kind(r.id) == kind) > 1:
            raise Rejected(f"two rooms are called {room_word(room_id)!r}")
        return room_word(room_id)

    def pick(self, options: Sequence[tuple[str, str]]) -> str:
        tid, text = self.rng.choice(list(options))
        self.templates.append(tid)
        return text


def _where(scene: Scene, obj: SceneObject) -> tuple[str, str]:
    """(furniture id, room id) of an object's start."""
    if obj.relation == "floor":
        return obj.target, obj.target
    return obj.target, scene.furniture_index[obj.target].room


def _loc_phrases(d: Draft, obj: SceneObject, level: str) -> list[tuple[str, str]]:
    """Ways to say where an object is, at room or furniture precision."""
    furn, room = _where(d.scene, obj)
    r = d.room(room)
    if level == "room" or furn == room:
        return [("loc.from_room", f"from the {r}"), ("loc.in_room", f"that is in the {r}")]
    cls = d.scene.furniture_index[furn].cls
    rel = "in" if obj.relation == "within" else "on"
    return [
        ("loc.from_furn", f"from {the_furn(cls)} in the {r}"),
        ("loc.from_room_furn", f"from the {r} {noun(cls)}" if cls != "shelves" else f"from the {r} shelves"),
        ("loc.that_is", f"that is {rel} {the_furn(cls)} in the {r}"),
    ]


def _free_objects(d: Draft) -> list[SceneObject]:
    return [o for o in d.scene.objects if o.id not in d.used]


def _referents(d: Draft, obj: SceneObject) -> tuple[str, list[SceneObject]]:
    """The least precise description level ("none", "room", "furniture") whose referents, all
    objects of obj's class matching it, are all still free; those referents."""
    furn, room = _where(d.scene, obj)
    fcls = d.scene.furniture_index[furn].cls if furn in d.scene.furniture_index else None
    same = [o for o in d.scene.objects if o.cls == obj.cls]
    levels = [
        ("none", same),
        ("room", [o for o in same if _where(d.scene, o)[1] == room]),
        ("furniture", [o for o in same if _where(d.scene, o)[1] == room
                       and (d.scene.furniture_index[_where(d.scene, o)[0]].cls if _where(d.scene, o)[0]
                            in d.scene.furniture_index else None) == fcls]),
    ]
    for level, group in levels:
        if all(o.id not in d.used for o in group):
            return level, group
    raise Rejected("cannot single out the object")


def _the(d: Draft, obj: SceneObject) -> str:
    """'the X' plus as much location as it takes to pick out exactly this object."""
    level, group = _referents(d, obj)
    if len(group) != 1:
        raise Rejected("not a single object")
    base = f"the {noun(obj.cls)}"
    if level == "none":
        if d.rng.random() < 0.5:
            d.templates.append("obj.the")
            return base
        level = d.rng.choice(("room", "furniture"))
    return base + " " + d.pick(_loc_phrases(d, obj, level))


def _object_np(d: Draft, obj: SceneObject, allow_multi: bool = True) -> tuple[str, list[SceneObject], str, int]:
    """A noun phrase for an unused object (or several of its class): (text, objects, mode, number).
    mode: "one" (the X), "any" (a X: any-of), "count" (n X), "all" (one goal per object)."""
    level, mates = _referents(d, obj)
    if len(mates) == 1:
        return _the(d, obj), mates, "one", 1
    if not allow_multi:
        raise Rejected("needs a single object")
    options: list[tuple[str, str, str, int]] = [
        ("obj.a", f"a {noun(obj.cls)}", "any", 1),
        ("obj.one_of", f"one of the {plural(obj.cls)}", "any", 1),
        ("obj.all", f"all the {plural(obj.cls)}", "all", len(mates)),
        ("obj.all_of", f"all of the {plural(obj.cls)}", "all", len(mates)),
        ("obj.both" if len(mates) == 2 else "obj.every", "both " + plural(obj.cls) if len(mates) == 2
         else f"every {noun(obj.cls)}", "all", len(mates)),
    ]
    if len(mates) >= 3:
        options.append(("obj.count", f"{_num(2, d.rng)} {plural(obj.cls)}", "count", 2))
    tid, text, mode, n = d.rng.choice(options)
    d.templates.append(tid)
    if level != "none":
        same_place = len({(m.relation, m.target) for m in mates}) == 1
        phr = _loc_phrases(d, obj, "furniture" if level == "furniture" and same_place else "room")
        if level == "furniture" and not same_place:
            # several pieces of one class in the room: name the class without "the"
            fcls = d.scene.furniture_index[obj.target].cls
            phr = [("loc.any_furn", f"from the {plural(fcls)} in the {d.room(_where(d.scene, obj)[1])}")]
        text += " " + d.pick([(t, x.replace("that is ", "that are ")) for t, x in phr])
    return text, mates, mode, n


def _num(n: int, rng: random.Random) -> str:
    return rng.choice([str(n), {2: "two", 3: "three"}.get(n, str(n))])


def _dest_furniture(d: Draft, avoid: Collection[str], avoid_rooms: Collection[str] = (),
                    classes: Sequence[str] | None = None) -> tuple[str, str, list[str]]:
    """A destination class and room; the goal accepts any furniture of that class in that room."""
    options = sorted({(f.cls, f.room) for f in d.scene.furniture
                      if f.id not in avoid and f.room not in avoid_rooms
                      and (classes is None or f.cls in classes) and f.cls not in ("washer_dryer", "oven")})
    if not options:
        raise Rejected("no destination")
    cls, room = d.rng.choice(options)
    handles = [f.id for f in d.scene.furniture if f.cls == cls and f.room == room and f.id not in avoid]
    return cls, room, handles


def _dest_phrase(d: Draft, cls: str, room: str, handles: list[str], rel: str, motion: bool = False) -> str:
    if motion:  # move/bring/take X ...
        preps = [("to", "onto"), ("onto", "onto")] if rel == "on" else [("into", "into"), ("inside", "inside")]
    else:  # put/place/set X ...
        preps = [("on", "on"), ("onto", "onto")] if rel == "on" else [("in", "in"), ("inside", "inside")]
    prep = d.pick([(f"rel.{rel}.{tid}", word) for tid, word in preps])
    art = the_furn(cls) if len(handles) == 1 else a_furn(cls)
    return prep + " " + d.pick([
        ("dest.furn_room", f"{art} in the {d.room(room)}"),
        ("dest.room_furn", f"{art.split(' ')[0]} {d.room(room)} {noun(cls)}" if cls != "shelves"
         else f"the {d.room(room)} shelves"),
    ])


def _rel_for(d: Draft, furniture_id: str) -> str:
    return "within" if d.scene.furniture_index[furniture_id].openable else "on"


def _objects_goals(d: Draft, mates: list[SceneObject], mode: str, number: int, **kw: Any) -> list[int]:
    """Goals for a mention: one goal (one/any/count) or one per object (all)."""
    idx = []
    if mode == "all":
        for o in mates:
            d.goals.append(Goal(objs=[o.id], **kw))
            idx.append(len(d.goals) - 1)
    else:
        d.goals.append(Goal(objs=[o.id for o in mates], number=number, **kw))
        idx.append(len(d.goals) - 1)
    d.used.update(o.id for o in mates)
    return idx


# -- clause builders: each adds goals and returns an imperative clause ------------------------


def _singles(d: Draft, relation: str | None = None) -> list[SceneObject]:
    """Free objects that a definite description can single out."""
    out = []
    for o in _free_objects(d):
        if relation is not None and o.relation != relation:
            continue
        try:
            _, group = _referents(d, o)
        except Rejected:
            continue
        if len(group) == 1:
            out.append(o)
    return out


def _consistent_rel(d: Draft, handles: Sequence[str]) -> str:
    rel = _rel_for(d, handles[0])
    if any(_rel_for(d, h) != rel for h in handles):
        raise Rejected("mixed relations")
    return rel


def clause_move(d: Draft, group: int = 0) -> str:
    """Move one mention (or two, joined) to furniture or a room."""
    free = _free_objects(d)
    if not free:
        raise Rejected("no objects left")
    first = d.rng.choice(free)
    _, src_room = _where(d.scene, first)
    text, mates, mode, number = _object_np(d, first)
    d.used.update(m.id for m in mates)
    names = [text]
    batch = [(mates, mode, number)]
    if d.rng.random() < 0.4:  # a second mention sharing the destination
        others = [o for o in _free_objects(d) if o.cls != first.cls and _where(d.scene, o)[1] == src_room]
        if others:
            t2, m2, mode2, n2 = _object_np(d, d.rng.choice(others))
            d.used.update(m.id for m in m2)
            names.append(t2)
            batch.append((m2, mode2, n2))
    objs_text = " and ".join(names)
    plural_obj = len(batch) > 1 or batch[0][1] in ("all", "count")
    pron = "them" if plural_obj else "it"
    if d.rng.random() < 0.35:
        room = d.rng.choice([r.id for r in d.scene.rooms if r.id != src_room
                             and all(_where(d.scene, m)[1] != r.id for b in batch for m in b[0])])
        for mates_i, mode_i, n_i in batch:
            _objects_goals(d, mates_i, mode_i, n_i, kind="room", targets=[room], group=group)
        r = d.room(room)
        return d.pick([
            ("move.room", f"move {objs_text} to the {r}"),
            ("take.room", f"take {objs_text} to the {r}"),
            ("bring.room", f"bring {objs_text} into the {r}"),
            ("carry.room", f"carry {objs_text} over to the {r}"),
            ("helpme.room", f"help me move {objs_text} to the {r}"),
            ("pickup.room", f"pick up {objs_text} and take {pron} to the {r}"),
        ])
    avoid = {m.target for b in batch for m in b[0]}
    cls, room, handles = _dest_furniture(d, avoid=avoid)
    rel = _consistent_rel(d, handles)
    for mates_i, mode_i, n_i in batch:
        _objects_goals(d, mates_i, mode_i, n_i, kind="place", relation=rel, targets=handles, group=group)
    options = [
        ("move.furn", lambda: f"move {objs_text} {_dest_phrase(d, cls, room, handles, rel, motion=True)}"),
        ("put.furn", lambda: f"put {objs_text} {_dest_phrase(d, cls, room, handles, rel)}"),
        ("place.furn", lambda: f"place {objs_text} {_dest_phrase(d, cls, room, handles, rel)}"),
        ("take.furn", lambda: f"take {objs_text} and put {pron} {_dest_phrase(d, cls, room, handles, rel)}"),
        ("relocate.furn", lambda: f"relocate {objs_text} {_dest_phrase(d, cls, room, handles, rel, motion=True)}"),
        ("helpme.furn", lambda: f"help me put {objs_text} {_dest_phrase(d, cls, room, handles, rel)}"),
        ("could.furn", lambda: f"could you set {objs_text} {_dest_phrase(d, cls, room, handles, rel)}"),
        ("want.furn", lambda: f"I want {objs_text} {_dest_phrase(d, cls, room, handles, rel)}"),
    ]
    tid, make = d.rng.choice(options)
    d.templates.append(tid)
    return make()


def clause_another(d: Draft, group: int = 0) -> str:
    """'Move the X from the table to another table (in the same room)'."""
    cands = []
    for o in _singles(d, "on") + _singles(d, "within"):
        f = d.scene.furniture_index[o.target]
        others = [g.id for g in d.scene.furniture if g.cls == f.cls and g.id != f.id]
        same_room = [g for g in others if d.scene.furniture_index[g].room == f.room]
        if others:
            cands.append((o, f, others, same_room))
    if not cands:
        raise Rejected("no 'another' furniture")
    o, f, others, same_room = d.rng.choice(sorted(cands, key=lambda c: c[0].id))
    in_room = bool(same_room) and d.rng.random() < 0.6
    targets = same_room if in_room else others
    rel = _consistent_rel(d, targets)
    d.goals.append(Goal("place", [o.id], relation=rel, targets=list(targets), group=group))
    d.used.add(o.id)
    where = f" in the {d.room(f.room)}" if in_room else ""
    other = "other shelves" if f.cls == "shelves" else f"another {noun(f.cls)}"
    prep = "on" if rel == "on" else "in"
    to = "to" if rel == "on" else "into"  # PARTNR's "to the chest of drawers" is on top of it
    src = f"{the_furn(f.cls)} in the {d.room(f.room)}"
    return d.pick([
        ("another.move", f"move the {noun(o.cls)} from {src} {to} {other}{where}"),
        ("another.put", f"put the {noun(o.cls)} that is {prep} {src} {prep} {other}{where}"),
        ("another.shift", f"shift the {noun(o.cls)} {prep} {src} over {to} {other}{where}"),
    ])


def clause_same(d: Draft, group: int = 0, different: bool = False) -> str:
    """Two single objects onto furniture of one class in one room: 'the same' or 'different' ones."""
    options = [(c, r) for c, r in sorted({(f.cls, f.room) for f in d.scene.furniture if not f.openable})
               if sum(1 for f in d.scene.furniture if f.cls == c and f.room == r) >= (2 if different else 1)]
    singles = _singles(d)
    if not options or len(singles) < 2:
        raise Rejected("no tie")
    cls, room = d.rng.choice(options)
    handles = [f.id for f in d.scene.furniture if f.cls == cls and f.room == room]
    a, b = d.rng.sample(singles, 2)
    if a.cls == b.cls or a.target in handles or b.target in handles:
        raise Rejected("unsuitable pair")
    na, nb = _the(d, a), _the(d, b)
    first = len(d.goals)
    d.goals.append(Goal("place", [a.id], targets=handles, group=group))
    d.goals.append(Goal("place", [b.id], targets=handles, group=group))
    d.used.update({a.id, b.id})
    r = d.room(room)
    if different:
        d.ties.append(("DifferentArgConstraint", [first, first + 1]))
        return d.pick([
            ("diff.put", f"put {na} and {nb} on different {plural(cls)} in the {r}"),
            ("diff.separate", f"place {na} and {nb} on separate {plural(cls)} in the {r}"),
            ("diff.each", f"set {na} on {a_furn(cls)} in the {r} and {nb} on a different one"),
        ])
    d.ties.append(("SameArgConstraint", [first, first + 1]))
    same_word = "shelves" if cls == "shelves" else noun(cls)
    return d.pick([
        ("same.and", f"put {na} on {a_furn(cls)} in the {r} and {nb} on the same {same_word}"),
        ("same.too", f"place {na} on {a_furn(cls)} in the {r}, and put {nb} on the same one too"),
        ("same.together", f"put {na} and {nb} together on {a_furn(cls)} in the {r}"),
    ])


def clause_next_to(d: Draft, group: int = 0) -> str:
    """Put an object next to another on that object's furniture, next to each other on a new
    furniture, or next to a piece of furniture."""
    style = d.rng.choice(("ref_object", "each_other", "furniture"))
    singles = _singles(d, "on")
    if style == "ref_object":
        # the reference is named by class and room only, so it must be its class's only one there
        refs = [r for r in singles if sum(1 for x in d.scene.objects if x.cls == r.cls
                                          and _where(d.scene, x)[1] == _where(d.scene, r)[1]) == 1]
        movers = [(o, r) for r in refs for o in singles
                  if o.id != r.id and o.target != r.target and o.cls != r.cls]
        if not movers:
            raise Rejected("no next-to pair")
        o, r = d.rng.choice(movers)
        furn = d.scene.furniture_index[r.target]
        no, nr = _the(d, o), f"the {noun(r.cls)}"
        d.goals.append(Goal("place", [o.id], targets=[furn.id], next_to=r.id, group=group))
        d.used.update({o.id, r.id})
        rw = d.room(furn.room)
        if sum(1 for f in d.scene.furniture if f.cls == furn.cls and f.room == furn.room) > 1:
            return d.pick([("next.beside", f"put {no} beside {nr} in the {rw}"),
                           ("next.near_ref", f"set {no} down near {nr} in the {rw}")])
        return d.pick([
            ("next.on", f"place {no} next to {nr} on {the_furn(furn.cls)} in the {rw}"),
            ("next.beside", f"put {no} beside {nr} in the {rw}"),
            ("next.near", f"move {no} to {the_furn(furn.cls)} in the {rw} and set it near {nr}"),
            ("next.by", f"bring {no} over by {nr} on the {rw} {noun(furn.cls)}"),
        ])
    if style == "each_other":
        if len(singles) < 2:
            raise Rejected("no pair")
        a, b = d.rng.sample(singles, 2)
        if a.cls == b.cls:
            raise Rejected("same class")
        cls, room, handles = _dest_furniture(d, avoid={a.target, b.target}, classes=("table", "counter", "shelves", "bench"))
        if len(handles) != 1 or sum(1 for f in d.scene.furniture if f.cls == cls and f.room == room) != 1:
            raise Rejected("ambiguous destination")
        na, nb = _the(d, a), _the(d, b)
        d.goals.append(Goal("place", [a.id], targets=handles, group=group))
        d.goals.append(Goal("place", [b.id], targets=handles, next_to=a.id, group=group))
        d.used.update({a.id, b.id})
        dest = f"{the_furn(cls)} in the {d.room(room)}"
        return d.pick([
            ("pair.each_other", f"move {na} and {nb} to {dest} and place them next to each other"),
            ("pair.side", f"put {na} and {nb} side by side on {dest}"),
            ("pair.together", f"bring {na} and {nb} to {dest}; they should be next to each other"),
        ])
    furns = [f for f in d.scene.furniture if not f.openable
             and sum(1 for g in d.scene.furniture if g.cls == f.cls and g.room == f.room) == 1]
    pairs = [(o, f) for o in singles for f in furns if d.scene.furniture_index[o.target].room != f.room]
    if not pairs:
        raise Rejected("no furniture ref")
    o, f = d.rng.choice(pairs)
    no = _the(d, o)
    d.goals.append(Goal("room", [o.id], targets=[f.room], next_to=f.id, group=group))
    d.used.add(o.id)
    return d.pick([
        ("nextf.move", f"move {no} to the {d.room(f.room)} and put it next to {the_furn(f.cls)}"),
        ("nextf.leave", f"leave {no} by {the_furn(f.cls)} in the {d.room(f.room)}"),
    ])


_STATE_VERBS = {
    "is_clean": [("clean", "clean {x}"), ("wash", "wash {x}"), ("tidy", "give {x} a good clean"), ("rinse", "rinse {x}")],
    "is_clean_f": [("wipe", "wipe down {x}"), ("clean", "clean {x}"), ("dust", "dust {x}")],
    "is_filled": [("fill", "fill {x} with water"), ("fillup", "fill {x} up"), ("water", "put some water in {x}")],
    "is_powered_on": [("on", "turn {x} on"), ("switch_on", "switch on {x}"), ("power_on", "power {x} on")],
    "is_powered_off": [("off", "turn {x} off"), ("switch_off", "switch off {x}"), ("power_off", "power {x} down")],
}
_SPEAKER = {  # the human says it will do it; the proposition is the same
    "is_clean": "I'll wash {x}", "is_clean_f": "I can wipe {x}", "is_filled": "I'll fill {x}",
    "is_powered_on": "I'll turn on {x}", "is_powered_off": "I'll switch off {x}",
}
_STATE_GOAL = {("is_clean", False): "is_clean", ("is_filled", False): "is_filled",
               ("is_powered_on", False): "is_powered_on", ("is_powered_on", True): "is_powered_off"}


def _state_text(d: Draft, predicate: str, x: str, furniture: bool = False, speaker: bool = False) -> str:
    key = "is_clean_f" if furniture and predicate == "is_clean" else predicate
    if speaker:
        d.templates.append(f"speaker.{key}")
        return _SPEAKER[key].format(x=x)
    # "switch on it" is not English: particle-first forms only take a noun phrase
    forms = [(v, t) for v, t in _STATE_VERBS[key] if not (x == "it" and t.split(" ")[1] in ("on", "off"))]
    return d.pick([(f"state.{v}", t.format(x=x)) for v, t in forms])


def clause_state(d: Draft, group: int = 0, allow_then: bool = True) -> tuple[str, bool]:
    """An object-state goal, alone or after a move of the same object. Returns (clause, whether
    it put the state change in a later temporal group)."""
    faucets = faucet_rooms(d.scene)
    style = d.rng.choice(("in_place", "move_then", "furniture", "move_then"))
    if style == "furniture":
        fcands = [f for f in d.scene.furniture if "is_clean" in f.states and not f.states["is_clean"]
                  and f.id not in d.used and sum(1 for g in d.scene.furniture if g.cls == f.cls and g.room == f.room) == 1]
        if not fcands:
            raise Rejected("no dirty furniture")
        f = d.rng.choice(fcands)
        d.goals.append(Goal("state", [f.id], predicate="is_clean", group=group))
        d.used.add(f.id)
        return _state_text(d, "is_clean", f"{the_furn(f.cls)} in the {d.room(f.room)}", furniture=True,
                           speaker=d.rng.random() < 0.2), False
    cands: list[tuple[SceneObject, str, str]] = []
    for o in _singles(d):
        for flag, val in sorted(o.states.items()):
            pred = _STATE_GOAL.get((flag, val))
            if pred:
                cands.append((o, pred, flag))
    if not cands:
        raise Rejected("no object with a state to change")
    o, pred, flag = d.rng.choice(cands)
    _, room = _where(d.scene, o)
    if style == "in_place":
        if flag in FAUCET_STATES and room not in faucets:
            raise Rejected("no faucet where it is")
        name = _the(d, o)
        d.goals.append(Goal("state", [o.id], predicate=pred, group=group))
        d.used.add(o.id)
        return _state_text(d, pred, name, speaker=d.rng.random() < 0.15), False
    # move it first, then change its state; water and washing need a faucet at the destination
    avoid_rooms = {room}
    if flag in FAUCET_STATES:
        avoid_rooms |= {r.id for r in d.scene.rooms if r.id not in faucets}
    cls, droom, handles = _dest_furniture(d, avoid={o.target}, avoid_rooms=avoid_rooms)
    rel = _consistent_rel(d, handles)
    name = _the(d, o)
    ordered = allow_then and d.rng.random() < 0.5
    d.goals.append(Goal("place", [o.id], relation=rel, targets=handles, group=group))
    d.goals.append(Goal("state", [o.id], predicate=pred, group=group + (1 if ordered else 0)))
    d.used.add(o.id)
    move = d.pick([("mv.put", f"put {name} {_dest_phrase(d, cls, droom, handles, rel)}"),
                   ("mv.bring", f"bring {name} {_dest_phrase(d, cls, droom, handles, rel, motion=True)}")])
    verb = _state_text(d, pred, "it")
    if ordered:
        join = d.pick([("then.comma", ", then "), ("then.and", " and then "), ("then.after", "; after that, "),
                       ("then.once", ". Once it is there, ")])
    else:
        join = d.pick([("and", " and "), ("and.also", " and also ")])
    return move + join + verb, ordered


def clause_multi_step(d: Draft, group: int) -> tuple[str, str]:
    """Two clauses moving one object twice (groups `group`, `group + 1`)."""
    singles = _singles(d)
    if not singles:
        raise Rejected("no object")
    o = d.rng.choice(singles)
    src_furn, src_room = _where(d.scene, o)
    name = _the(d, o)
    d.used.add(o.id)
    if d.rng.random() < 0.5:
        room = d.rng.choice([r.id for r in d.scene.rooms if r.id != src_room])
        d.goals.append(Goal("room", [o.id], targets=[room], group=group))
        one = d.pick([("ms.take", f"take {name} to the {d.room(room)}"),
                      ("ms.bring", f"bring {name} into the {d.room(room)}")])
        first_idx = len(d.goals) - 1
        # "then put it on the X" without naming a room means a piece of furniture in that room
        here = sorted({f.cls for f in d.scene.furniture if f.room == room and f.cls not in ("washer_dryer", "oven")})
        if not here:
            raise Rejected("empty room")
        cls2 = d.rng.choice(here)
        handles2 = [f.id for f in d.scene.furniture if f.cls == cls2 and f.room == room]
        rel2 = _consistent_rel(d, handles2)
        d.goals.append(Goal("place", [o.id], relation=rel2, targets=handles2, group=group + 1, after=first_idx))
        spot = the_furn(cls2) if len(handles2) == 1 else a_furn(cls2)
        prep = "on" if rel2 == "on" else "in"
        two = d.pick([("ms2.put", f"put it {prep} {spot}"), ("ms2.place", f"place it {prep} {spot} there")])
        return one, two
    cls, room, handles = _dest_furniture(d, avoid={src_furn})
    rel = _consistent_rel(d, handles)
    d.goals.append(Goal("place", [o.id], relation=rel, targets=handles, group=group))
    first_idx = len(d.goals) - 1
    one = d.pick([("ms.move", f"move {name} {_dest_phrase(d, cls, room, handles, rel, motion=True)}"),
                  ("ms.put", f"put {name} {_dest_phrase(d, cls, room, handles, rel)}")])
    cls2, room2, handles2 = _dest_furniture(d, avoid={src_furn, *handles})
    rel2 = _consistent_rel(d, handles2)
    d.goals.append(Goal("place", [o.id], relation=rel2, targets=handles2, group=group + 1, after=first_idx))
    two = d.pick([("ms2.move", f"move it {_dest_phrase(d, cls2, room2, handles2, rel2, motion=True)}"),
                  ("ms2.relocate", f"relocate it {_dest_phrase(d, cls2, room2, handles2, rel2, motion=True)}"),
                  ("ms2.put", f"put it {_dest_phrase(d, cls2, room2, handles2, rel2)} instead")])
    return one, two



def _join_free(d: Draft, clauses: list[str]) -> str:
    """Clauses without an order."""
    if len(clauses) == 1:
        return sentence(clauses[0])
    styles = [("join.sentences", "s"), ("join.also", "a")]
    if not any(" and " in c or ";" in c or "." in c or c.startswith(("could you", "I ")) for c in clauses):
        styles += [("join.and", "n"), ("join.aswell", "w")]
    style = d.pick(styles)
    if style == "s":
        return " ".join(sentence(c) for c in clauses)
    if style == "a":
        return sentence(clauses[0]) + " " + " ".join(sentence("also, " + c) for c in clauses[1:])
    if style == "w":
        return sentence(", ".join(clauses[:-1]) + ", as well as " + clauses[-1].replace("help me ", "", 1))
    return sentence(", ".join(clauses[:-1]) + (", and " if len(clauses) > 2 else " and ") + clauses[-1])


def _join_ordered(d: Draft, groups: list[str]) -> str:
    """One clause per temporal group, in order, with ordering words."""
    if len(groups) == 2:
        a, b = groups
        options = [
            ("ord.first_then", f"{sentence('first, ' + a)} {sentence('then, ' + b)}"),
            ("ord.after_that", f"{sentence(a)} {sentence('after that, ' + b)}"),
            ("ord.and_then", sentence(f"{a}, and then {b}")),
            ("ord.next", f"{sentence('to start, ' + a)} {sentence('next, ' + b)}"),
            ("ord.once", f"{sentence(a)} {sentence('once that is done, ' + b)}"),
            ("ord.afterwards", sentence(f"{a}; afterwards, {b}")),
        ]
        if " it " not in f" {b} ":  # "put it there, but first ..." would name the object too late
            options.append(("ord.but_first", sentence(f"{b}, but first {a}")))
        return d.pick(options)
    head = d.pick([("ord3.first", "first, "), ("ord3.begin", "to begin, "), ("ord3.none", "")])
    mids = [d.pick([("ord3.then", "then, "), ("ord3.next", "next, "), ("ord3.after", "after that, ")]) for _ in groups[1:-1]]
    tail = d.pick([("ord3.finally", "finally, "), ("ord3.lastly", "lastly, "), ("ord3.last", "last of all, ")])
    parts = [sentence(head + groups[0])] + [sentence(m + g) for m, g in zip(mids, groups[1:-1], strict=True)]
    return " ".join([*parts, sentence(tail + groups[-1])])


PREFIXES = [("pre.none", ""), ("pre.none2", ""), ("pre.please", "Please, "), ("pre.lets", "Let's tidy up. "),
           ("pre.help", "I need a hand. "), ("pre.guests", "Guests are coming. ")]


def draft_instruction(d: Draft, category: str) -> str:
    rng = d.rng
    if category == "constraint_free":
        builders = [clause_move, clause_move, clause_move, clause_another, clause_same,
                    lambda dr, g=0: clause_same(dr, g, different=True)]
        n = rng.choice((1, 2, 2, 3))
        clauses = [rng.choice(builders)(d) for _ in range(n)]
        return _join_free(d, clauses)
    if category == "spatial":
        clauses = [clause_next_to(d)]
        if rng.random() < 0.5:
            clauses.append(rng.choice([clause_move, clause_next_to])(d))
        rng.shuffle(clauses)
        return _join_free(d, clauses)
    if category == "temporal":
        if rng.random() < 0.4:
            one, two = clause_multi_step(d, 0)
            groups = [one, two]
            if rng.random() < 0.4:
                groups.append(clause_move(d, 2))
        else:
            n = rng.choice((2, 2, 3))
            groups = [rng.choice([clause_move, clause_move, clause_another])(d, g) for g in range(n)]
        return _join_ordered(d, groups)
    if category == "heterogeneous":
        text, ordered = clause_state(d, 0)
        clauses = [text]
        if rng.random() < 0.6:
            other = rng.choice([clause_move, clause_move, lambda dr, g=0: clause_state(dr, g, allow_then=False)[0]])(d, 0)
            clauses.append(other)
            rng.shuffle(clauses)
        if ordered:  # the clause already carries "then"; other goals share its first group
            return _join_free(d, clauses)
        return _join_free(d, clauses)
    raise ValueError(f"unknown category {category!r}")


