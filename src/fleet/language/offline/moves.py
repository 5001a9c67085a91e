"""Moves: objects, their sources, destinations and next-to references; refinements of earlier
moves ("... and put it on the bed") and elided destinations."""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field
from typing import Any

from fleet.language.offline.grounding import Place
from fleet.language.offline.lexicon import CONTAINERS, TOPPED_CONTAINERS
from fleet.language.offline.phrases import (
    already_at,
    holder,
    objects,
    objects_at,
    place,
    quantity,
    reference,
    same_spot,
)
from fleet.language.offline.state import Op, ParseState
from fleet.language.offline.text import NEXT, PREP, ROOM_RE, looks_plural, move_desc, relative_source

_NEXT_PREPS = ("next to", "near", "beside", "besides", "close to", "near to", "by the side of", "adjacent to", "alongside", "by")
_TO_PREPS = ("to", "onto", "into", "on", "in", "inside", "within", "inside of", "on top of", "at", "in front of")
_ROOM_NP = r"^(?:the |a |my )?(?:another |other |a different |different |a second )?(" + ROOM_RE + r")$"
_PLAIN_ROOM_NP = r"^(?:the |a |my )?(" + ROOM_RE + r")$"


class _Abort(Exception):
    """A move clause names a place or reference the world lacks: the clause is unparsed."""


@dataclass
class _Clause:
    """What the items of one move clause share while they are placed."""

    orig: str
    items: list[dict[str, Any]]
    pend_src: dict[str, str | None]
    #: destination phrase -> every object going there (they go to one and the same place)
    sharing: dict[str, list[str]] = field(default_factory=dict)
    resolved: dict[str, Place | None] = field(default_factory=dict)
    #: destination phrase -> the last object of a "next to each other" chain there
    chain: dict[str, str] = field(default_factory=dict)
    new_objects: list[str] = field(default_factory=list)


def move(st: ParseState, rest: str, orig: str, clause_verb: str) -> None:
    """A move clause: "take the book and the cup from the table to the bedroom, next to the lamp"."""
    m = re.search(r"\s+(?:over )?there$", rest)
    if m and st.last_objects and PREP.search(rest[: m.start()]):
        rest = rest[: m.start()]
        st.there_room = st.world.room_of(st.last_objects[0])
        try:
            return move(st, rest, orig, clause_verb)
        finally:
            st.there_room = None
    if m and st.last_place is not None and not PREP.search(rest[: m.start()]):
        # "You can move the laptop there too": to the place just named
        rest = rest[: m.start()] + " to there"
    st.last_move_verb = clause_verb
    st.want_filled = bool(re.search(r"\bfilled\b", rest))
    read = _read_items(st, _normal(rest), orig)
    if read is None:
        return
    items, orphans = read
    if not items:
        # "put them on the table": pronoun-less clause that only gives a place
        if not (st.pending or st.last_objects):
            st.unparsed.append(orig)
            return
        them = [o for o, _ in st.pending] or list(st.last_objects)
        spec = orphans[0] if orphans else {}
        items = [{"np": "them", "objs": them, **{k: v for k, v in spec.items() if k not in ("np", "objs", "pps")}}]
        for prep, np in spec.get("pps", []):
            if prep in ("next to", "near", "beside") and np.strip() in ("each other",):
                items[0]["each_other"] = True
    mc = _Clause(orig, items, {o: s for o, s in st.pending})
    for it in items:
        if it.get("to_np"):
            mc.sharing.setdefault(it["to_np"], []).extend(it["objs"])
    try:
        for it in items:
            _place_item(st, mc, it)
    except _Abort:
        return
    st.pending = [(o, s) for o, s in st.pending if o not in {op.obj for op in st.ops}]
    st.last_objects = list(dict.fromkeys(mc.new_objects))
    if st.restated and set(st.last_objects) <= set(st.restated):
        st.last_objects = list(st.restated)  # "... then the animal, and finally the food. Place them ..."


def _normal(rest: str) -> str:
    """Particles, relative clauses and wordings of "next to each other" in one spelling."""
    rest = re.sub(r"\b(?:over|up|down|across|back|along|out) (?=to\b|into\b|onto\b|by\b|near\b|beside\b|next to\b|on\b|in\b|inside\b)", "", rest)
    rest = relative_source(rest)
    rest = re.sub(r"\bclose by\b(?=\s+(?:the|a|an|my)\b)", "next to", rest)
    m = re.search(r"\b(?:close by|nearby)\b(?=\s*(?:$|on\b|in\b|at\b))", rest)
    if m and not re.search(r",|\band\b|\b(?:them|these|those|all|both|each)\b", rest) and not looks_plural(rest[: m.start()].strip()):
        # "place the ramekin close by on the same counter": one object, next to what was just put there
        rest = rest[: m.start()] + " next to them " + rest[m.end():]
    rest = re.sub(r"\b(?:close by|close to|near) each other\b", "next to each other", rest)
    rest = re.sub(r"\b(?:that|which) (?:has|have|holds|hold|contains|contain) ", " with ", rest)
    rest = re.sub(r"\bwhere (the [a-z ]+?) (?:is|are)\b", r" with \1", rest)
    rest = re.sub(r"\b(?:from )?(?:their|its|the) (?:current |original |respective )?(?:locations?|places?|spots?|positions?)\b", "", rest)
    rest = re.sub(r"\b(?:out of the way|away|neatly|nicely|together with|back)\b", " ", rest)
    rest = re.sub(r"\bin (?:a )?(?:grouped fashion|group|cluster|row)\b|\bgrouped(?: together)?\b|\bclustered\b", " next to each other ", rest)
    rest = re.sub(r"\b(?:next to|near|beside|close to) each other\b|\b(?:close by|nearby|together|side by side)\b(?=\s*(?:,|$|on\b|in\b|at\b))", " next to each other ", rest)
    return re.sub(r"\s+", " ", rest).strip(" ,")


def _read_items(st: ParseState, rest: str, orig: str) -> tuple[list[dict[str, Any]], list[dict[str, Any]]] | None:
    """The coordinated items of a move clause, each with its objects and its role phrases
    (`from_np`, `to_np`, `to_prep`, `next_np`, `each_other`) -> (items with objects, items that
    only give places); None when the clause is framing or names unknown objects (reported)."""
    # "on the table in the dining room the vase on ...": a room never takes a noun phrase right
    # after it, so a missing comma is restored there
    rest = re.sub(r"\b(" + ROOM_RE + r")\s+(?=(?:the|a|an|my)\s)", r"\1, ", rest)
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
        head, pps = _phrases(st, piece.strip(), orig)
        if head and items and bare_and[piece_no] and items[-1].get("objs") and _second_reference(
                st, items[-1]["pps"], head, pps, last_piece=piece_no == len(pieces) - 1):
            continue
        if head and items and items[-1]["pps"] and items[-1]["pps"][-1][0] in ("from", "out of") \
                and objects(st, head, None) is None and place(st, head) is not None:
            # "from the bedroom and kitchen to the living room": a second source
            prep, np = items[-1]["pps"][-1]
            items[-1]["pps"][-1] = (prep, np + " and " + head)
            items[-1]["pps"].extend(pps)
            continue
        if head:
            if head.startswith("next to each other") or head == "each other":
                if items:
                    items[-1]["each_other"] = True
                continue
            found = _head_objects(st, head, pps)
            if found is None and items and items[-1].get("next_np") and not pps:
                # "the salt and pepper shakers": a continuation of a next-to list
                items[-1]["next_np"] += " and " + head
                continue
            if not found:
                problems.append(head)
                continue
            items.append({"np": head, "objs": found, "pps": pps})
        elif items:
            items[-1]["pps"].extend(pps)
        else:
            items.append({"np": "", "objs": None, "pps": pps})
    for it in items:
        _roles(it)
    sourced = any(prep in ("from", "out of") for it in items for prep, _np in it["pps"]) or bool(re.search(r"\b(?:on|in) (?:it|them|there)\b", rest))
    if problems and not sourced and all(re.fullmatch(r"(?:these|some|the|my|all|all the|all of the|those)?\s*(?:objects|things|items|stuff|belongings)(?: around)?", p) for p in problems) and not any(it.get("objs") for it in items):
        st.warnings.append(f"framing sentence, no task: {orig!r}")
        return None
    if problems:
        st.unparsed.append(orig)
        st.warnings.append(f"unknown object(s) {', '.join(repr(p) for p in problems)} in {orig!r}")
        return None
    _share_phrases(st, items)
    return _join_chains([it for it in items if it["objs"] is not None]), [it for it in items if it["objs"] is None]


def _phrases(st: ParseState, piece: str, orig: str) -> tuple[str, list[tuple[str, str]]]:
    """One coordinated piece -> (head noun phrase, its prepositional phrases)."""
    spans = [(m.start(), m.end(), m.group(1)) for m in PREP.finditer(piece)]
    head = piece[: spans[0][0]].strip() if spans else piece
    pps: list[tuple[str, str]] = []
    for k, (_s, e, prep) in enumerate(spans):
        end = spans[k + 1][0] if k + 1 < len(spans) else len(piece)
        pps.append((prep, piece[e:end].strip()))
    # "the table in the bedroom": an "in ROOM" right after a place belongs to that place
    merged: list[tuple[str, str]] = []
    for prep, np in pps:
        if merged and prep in ("in", "of") and re.match(_ROOM_NP, np) and merged[-1][0] not in ("next to",) \
                and merged[-1][1] and not re.match(_PLAIN_ROOM_NP, merged[-1][1]):
            merged[-1] = (merged[-1][0], merged[-1][1] + " in " + np)
        elif prep == "of" and merged:
            merged[-1] = (merged[-1][0], merged[-1][1] + " of " + np)
        elif prep in ("with", "for", "so", "so that", "under", "behind"):
            if prep == "with" and merged and merged[-1][0] not in ("from",):
                # "the couch with the cushions": pick the furniture holding those objects
                merged[-1] = (merged[-1][0], merged[-1][1] + " |with " + np)
            else:
                st.warnings.append(f"ignored phrase {prep!r} {np!r} in {orig!r}")
        else:
            merged.append((prep, np))
    return head, merged


def _second_reference(st: ParseState, prev_pps: list[tuple[str, str]], head: str, pps: list[tuple[str, str]], *,
                      last_piece: bool) -> bool:
    """"next to the toy vehicle and candle (on the table)": a second reference, not an object to
    move; joined to the previous item's next-to phrase."""
    ref_k = next((k for k, (prep, np) in enumerate(prev_pps) if re.fullmatch(NEXT, prep) and np.strip() not in ("each other", "one another")), None)
    has_dest = any(prep not in ("from", "out of") and not re.fullmatch(NEXT, prep) for prep, _np in prev_pps)
    own_ref = any(re.fullmatch(NEXT, prep) or prep in ("from", "out of") for prep, _np in pps)
    if ref_k is not None and ref_k == len(prev_pps) - 1 and not own_ref and (
            (not pps and (last_piece or not has_dest)) or (not has_dest and already_at(st, head, pps))):
        prep, np = prev_pps[ref_k]
        prev_pps[ref_k] = (prep, np + " and " + head)
        prev_pps.extend(pps)
        return True
    return False


def _head_objects(st: ParseState, head: str, pps: list[tuple[str, str]]) -> list[str] | None:
    found = objects(st, head, None)
    generic = re.fullmatch(r"(?:all\s+)?(?:of\s+)?(?:these|those|the|all|my|some|everything|the rest of the)?\s*(?:objects|things|items|stuff|belongings|everything)(?: around)?|everything", head)
    src_np = next((np for prep, np in pps if prep in ("from", "out of")), None)
    if src_np is None and pps and pps[0][0] in ("on", "in", "inside", "on top of", "at") \
            and any(prep in ("to", "onto", "into") for prep, _np in pps[1:]):
        src_np = pps[0][1]  # "move the items on the kitchen table to ...": where they are now
    if generic and src_np and st.scene is not None and not any(op.kind == "move" for op in st.ops):
        # "move these objects from the kitchen counter to ...": what is on that counter
        src = place(st, src_np)
        if src is not None and src.kind in ("furniture", "room"):
            found = [o.id for o in st.scene.objects
                     if st.world.where.get(o.id) == src.id or (src.kind == "room" and st.world.room_of(o.id) == src.id)] or None
    return found


def _roles(it: dict[str, Any]) -> None:
    """An item's prepositional phrases -> its source, destination and next-to reference."""
    pps_it = it["pps"]
    has_from = any(prep in ("from", "out of") for prep, _np in pps_it)
    for idx, (prep, np) in enumerate(pps_it):
        if not has_from and it.get("objs") and prep in ("on", "in", "inside", "within", "on top of", "at") \
                and any(p2 in ("to", "onto", "into") for p2, _ in pps_it[idx + 1:]):
            # "shift the mug on the counter over to another counter": where it is now
            prep = "from"
        if prep in _NEXT_PREPS:
            if np.strip() in ("each other", "one another"):
                it["each_other"] = True
            else:
                it["next_np"] = np
        elif prep in ("from", "out of"):
            it["from_np"] = np
        elif prep in _TO_PREPS:
            if it.get("to_np") and prep == "in" and re.match(_ROOM_NP, np) \
                    and not re.match(_PLAIN_ROOM_NP, it["to_np"]) and " in " not in it["to_np"]:
                # "on another chair next to the table in the living room": the room narrows the chair
                it["to_np"] += " in " + np
                continue
            it["to_np"] = np
            it["to_prep"] = prep
            it["own_to"] = True


def _share_phrases(st: ParseState, items: list[dict[str, Any]]) -> None:
    """Objects without their own phrases take the next item's (distributive), else the previous one's."""
    for key in ("from_np", "to_np", "to_prep", "next_np", "each_other"):
        for k, it in enumerate(items):
            if key in it or it["objs"] is None:
                continue
            donors = [j for j in items[k + 1:] if key in j and j["objs"] is not None]
            if key in ("to_np", "to_prep") and it.get("next_np") and reference(st, it["next_np"]) in st.world.where:
                # "placing the lamp next to the vase, and the ramekin on the coffee table": the
                # lamp goes where the vase is; the table is the ramekin's own
                continue
            if key in ("to_np", "from_np", "to_prep", "each_other") and donors:
                it[key] = donors[0][key]
                if key == "from_np":
                    it["donated_from"] = True
            elif key == "next_np" and donors and "to_np" not in it and "to_np" not in donors[0]:
                it[key] = donors[0][key]  # "the basket and bottle next to the washing machine"


def _join_chains(items: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Neighbouring items going "next to each other" to one place from one source are one chain."""
    out: list[dict[str, Any]] = []
    for it in items:
        prev = out[-1] if out else None
        if prev is not None and it.get("each_other") and prev.get("each_other") and it.get("to_np") == prev.get("to_np") \
                and it.get("from_np") == prev.get("from_np"):
            prev["objs"] = prev["objs"] + it["objs"]
            prev["np"] = prev["np"] + " and " + it["np"]
        else:
            out.append(dict(it))
    return out


def _abort(st: ParseState, orig: str, why: str) -> _Abort:
    st.unparsed.append(orig)
    st.warnings.append(f"{why} in {orig!r}")
    return _Abort()


def _place_item(st: ParseState, mc: _Clause, it: dict[str, Any]) -> None:
    """Emit the moves of one item: where its objects are, where they go, what they go next to."""
    objs, src_place = _at_source(st, mc, it)
    mc.new_objects.extend(objs)
    source = src_place.id if src_place else None
    if "to_np" not in it:
        _without_destination(st, mc, it, objs, src_place)
        return
    holder_np = it["to_np"].split("|with ", 1)[1] if "|with " in it["to_np"] else None
    it["to_np"] = it["to_np"].split(" |with ", 1)[0].split("|with ", 1)[0]
    dest = _destination(st, mc, it, objs, src_place)
    ref = None
    if it.get("next_np"):
        ref = reference(st, it["next_np"], room=st.world.room_of(dest.id))
        if ref is None:
            raise _abort(st, mc.orig, f"unknown reference {it['next_np']!r}")
        dest = _next_to_destination(st, mc, it, objs, dest, ref)
    if holder_np:
        held = holder(st, holder_np, dest)
        if held:
            dest = held
    waiting = [o for o, _ in st.pending if o not in objs and o not in {op.obj for op in st.ops}]
    if waiting and it["np"] not in ("them", "it"):
        # elided destination: earlier objects go where this one goes, each in its own step
        here = st.group
        for o in waiting:
            st.group = st.pending_groups.get(o, here)
            emit_moves(st, [o], dest, it.get("to_prep", "on"), None, False, source or mc.pend_src.get(o), mc.orig, mc.pend_src)
        st.group = here
        mc.new_objects[:0] = waiting
    if st.want_filled and re.search(r"\bfilled\b", it["np"]):
        # "bring a filled water bottle": fill it first
        for o in objs:
            st.ops.append(Op("fill", obj=o, target=o, group=st.group, desc=f"Fill {o}"))
    emit_moves(st, objs, dest, it.get("to_prep", "on"), ref, bool(it.get("each_other")), source, mc.orig, mc.pend_src)
    if it.get("each_other") and objs:
        _chain_across_items(st, mc, it, objs)


def _at_source(st: ParseState, mc: _Clause, it: dict[str, Any]) -> tuple[list[str], Place | None]:
    """The item's objects narrowed to its source phrase, and the source place."""
    objs: list[str] = it["objs"]
    if it.get("from_np") and " and " in it["from_np"]:
        # several sources: the objects are wherever they are among them
        parts = [place(st, part) for part in it["from_np"].split(" and ")]
        if all(parts):
            return objs, None
    src_place = place(st, it["from_np"]) if it.get("from_np") else None
    if it.get("from_np") and src_place is None and st.scene is not None:
        raise _abort(st, mc.orig, f"unknown place {it['from_np']!r}")
    if src_place is not None and st.scene is not None and it["np"] not in ("them", "it"):
        at_src: list[str] = (objects_at(st, it["np"], objects(st, it["np"], None) or objs, it["from_np"], src_place)
                             or objects(st, it["np"], src_place.id) or objs)
        _w, count, every, _a = quantity(st, it["np"])
        if not (it.get("donated_from") and ((count is not None and len(at_src) < count) or every)):
            # "both jugs / all the mugs and the hat that is in the laundry room": the hat's
            # source does not narrow "both" below two or "all" to some
            objs = at_src
    if src_place is not None and src_place.kind == "furniture" and objs:
        # "the plant on the table in the living room": the table it is on, when two fit the phrase
        on_now = st.world.where.get(objs[0], "")
        if on_now != src_place.id and same_spot(st, on_now, src_place.id):
            src_place = Place(on_now, "furniture")
    return objs, src_place


def _without_destination(st: ParseState, mc: _Clause, it: dict[str, Any], objs: list[str], src_place: Place | None) -> None:
    """An item with no destination: a next-to refinement, next to a reference where it is, where
    the last object went, or pending until a later clause says where."""
    source = src_place.id if src_place else None
    if (it.get("each_other") or it.get("next_np")) and refine_next_to(st, objs, it, mc.orig):
        return
    if it.get("next_np") and st.scene is not None:
        # "place the hammers next to the basket": put them where the basket is
        ref = reference(st, it["next_np"])
        if ref is not None and ref in st.scene.furniture_index:
            # next to a piece of furniture: on the floor beside it
            spot: str | None = st.scene.furniture_index[ref].room
        else:
            spot = st.world.where.get(ref or "")
        if ref is not None and spot:
            kind = "room" if spot in st.scene.room_index else "furniture"
            emit_moves(st, objs, Place(spot, kind, floor=kind == "room"), "on", ref, False, source, mc.orig, mc.pend_src)
            return
    last_move = next((op for op in reversed(st.ops) if op.kind == "move" and op.target), None)
    if it.get("each_other") and last_move is not None and st.scene is not None and not any(o in {op.obj for op in st.ops} for o in objs):
        # "then place a candle and a towel next to each other": where the last thing went
        kind = "room" if last_move.relation == "floor" else "furniture"
        st.warnings.append(f"no destination in {mc.orig!r}: using {last_move.target!r}, where the last object went")
        emit_moves(st, objs, Place(last_move.target or "", kind, floor=kind == "room"), "on", None, True, source, mc.orig, mc.pend_src)
        return
    moved = {op.obj: op for op in st.ops if op.kind == "move"}
    if objs and not st.pending and all(o in moved and moved[o].group <= st.group for o in objs) and not it.get("from_np"):
        # "Help me move the toys to the table. First, move the vehicle, then the animal ...": the
        # moves said before, now in the order this sentence gives
        for o in objs:
            moved[o].group = st.group
        st.restated.extend(o for o in objs if o not in st.restated)
        st.refinements += 1
        return
    # "Take the cellphone from the table" ... a later clause says where
    st.pending.extend((o, source or mc.pend_src.get(o)) for o in objs)
    st.pending_groups.update({o: st.group for o in objs})
    st.pending_clause = mc.orig


def _destination(st: ParseState, mc: _Clause, it: dict[str, Any], objs: list[str], src_place: Place | None) -> Place:
    key = it["to_np"]
    exclude = {src_place.id} if src_place else set()
    if re.search(r"\b(?:another|other|different|new)\b", key) and it.get("own_to") and sum(1 for x in mc.items if x.get("own_to")) > 1:
        # "the cable on another table, the set on another table": other than each one's own
        key = f"{key}#{id(it)}"
        mc.sharing[key] = objs
        mc.resolved.setdefault(key, place(st, it["to_np"], exclude=exclude, near_objects=objs))
    if key not in mc.resolved:
        mc.resolved[key] = place(st, key, exclude=exclude, near_objects=mc.sharing.get(key, objs))
    dest = mc.resolved[key]
    if dest is None:
        raise _abort(st, mc.orig, f"unknown place {it['to_np']!r}")
    return dest


def _next_to_destination(st: ParseState, mc: _Clause, it: dict[str, Any], objs: list[str], dest: Place, ref: str) -> Place:
    """The destination as the reference narrows it; a reference that must come along first is moved."""
    if ref in (st.scene.furniture_index if st.scene else {}) and dest.kind == "room" and not dest.floor \
            and st.world.room_of(ref) == dest.id:
        # "next to the chair in the living room": on the floor beside the chair
        dest = Place(dest.id, "room", floor=True)
    # "on the table next to the lamp": the table the lamp is on, when it fits the phrase
    there = st.world.where.get(ref, "")
    if (dest.kind == "furniture" and st.scene is not None and there in st.scene.furniture_index
            and there != dest.id and not re.search(r"\b(?:another|other|new|different)\b", it["to_np"])
            and st.scene.furniture_index[there].cls == st.scene.furniture_index[dest.id].cls
            and st.scene.furniture_index[there].room == st.scene.furniture_index[dest.id].room):
        dest = Place(there, "furniture")
    elif (dest.kind == "furniture" and st.scene is not None and there in st.scene.furniture_index
            and there != dest.id and re.search(r"\b(?:another|other)\b", it["to_np"])
            and st.scene.furniture_index[there].cls == st.scene.furniture_index[dest.id].cls
            and all(st.world.where.get(o) != there for o in objs)):
        # "next to the mouse pad on the other table": "the other table" is the one the
        # mouse pad is on (the object cannot be next to it anywhere else)
        dest = Place(there, "furniture")
    ref_moves = [op for op in st.ops if op.kind == "move" and op.obj == ref]
    loose = bool(ref_moves) and ref_moves[-1].extra.get("room_only") and ref_moves[-1].group < st.group
    if (dest.kind == "furniture" and st.scene is not None and ref in st.scene.object_index
            and (st.world.where.get(ref, "") != dest.id or loose) and it.get("own_to")
            and not any(ref in x["objs"] for x in mc.items)
            and not any(op.kind == "move" and op.obj == ref and not op.extra.get("room_only") for op in st.ops)):
        # "place the lamp next to the vase on the stool": the vase must be on the stool too
        # (unless an earlier step put it on a piece of furniture on purpose)
        emit_moves(st, [ref], dest, it.get("to_prep", "on"), None, False, None, mc.orig, mc.pend_src)
        mc.new_objects.append(ref)
    return dest


def _chain_across_items(st: ParseState, mc: _Clause, it: dict[str, Any], objs: list[str]) -> None:
    """"the hat from the dining room and the frame side by side on the table": one chain across
    items that carry their own source phrases."""
    prev_obj = mc.chain.get(it["to_np"])
    j = st.last_op_on(objs[0])
    op = st.ops[j] if j >= 0 else None
    if prev_obj is not None and op is not None and op.kind == "move" and op.next_to is None and op.obj != prev_obj:
        op.next_to = prev_obj
        op.desc = move_desc(op.obj or "", op.target or "", op.relation, prev_obj)
        k = st.last_op_on(prev_obj)
        if k >= 0 and k != j and k not in op.after:
            op.after.append(k)
    mc.chain[it["to_np"]] = objs[-1]


def leave(st: ParseState, rest: str, orig: str) -> None:
    """"Leave X by the bed" is a move; "leave X as it is" or "leave the lamp on the table" where
    it already stands is a no-op (a warning, never a silent drop)."""
    if re.search(r"\bas (?:they|it) (?:are|is|were|was)\b|\b(?:alone|where (?:they|it) (?:are|is))\b", rest) or not PREP.search(rest):
        st.warnings.append(f"no-op kept as is: {orig!r}")
        return
    n0, where0 = len(st.ops), dict(st.world.where)
    move(st, rest, orig, clause_verb="leave")
    new = st.ops[n0:]
    if new and all(op.kind == "move" and op.next_to is None and same_spot(st, where0.get(op.obj or "", ""), op.target or "") for op in new):
        del st.ops[n0:]
        st.world.where.clear()
        st.world.where.update(where0)
        st.warnings.append(f"no-op kept as is (already there): {orig!r}")


def refine_next_to(st: ParseState, objs: list[str], it: dict[str, Any], orig: str) -> bool:
    """"Place them next to each other" after a move: constrain the moves just made."""
    earlier = [op for op in st.ops if op.kind == "move" and op.obj in objs]
    if not earlier:
        return False
    ref = reference(st, it["next_np"], objs) if it.get("next_np") else None
    last: dict[str, Op] = {}
    for op in earlier:
        last[op.obj] = op  # type: ignore[index]
    chain = [last[o] for o in objs if o in last]
    if ref is None and len({op.target for op in chain}) > 1:
        # "the cable on the table and the mat and the pineapple on the bedside table, placing
        # them next to each other": only things put on the same piece can be next to each other
        chain = [op for op in chain if op.target == chain[-1].target]
    if chain and all(op.group < st.group for op in chain) and st.scene is not None:
        # "First, bring the cups to the table. Then, place them next to the teapot": a later
        # step of its own, so the cups are placed again (next to it) after they arrived
        ops_before = len(st.ops)
        for k, op in enumerate(chain):
            link = ref if ref is not None else (chain[k - 1].obj if k > 0 else None)
            if link is None or link == op.obj:
                continue
            new = Op("move", obj=op.obj, target=op.target, relation=op.relation, source=op.target,
                     group=st.group, desc=move_desc(op.obj or "", op.target or "", op.relation, link),
                     next_to=link, extra={"room_only": False})
            st.ops.append(new)
        if len(st.ops) > ops_before:
            st.refinements += 1
            return True
    if ref is not None:
        for op in chain:
            if st.scene is not None and ref in st.scene.furniture_index and op.extra.get("room_only") \
                    and st.world.room_of(ref) == st.world.room_of(op.target or ""):
                # "move it to the dining room and put it next to the chair": the floor beside the chair
                op.target, op.relation, op.extra["room_only"] = st.scene.furniture_index[ref].room, "floor", False
                st.update_where(op.obj or "", op.target)
            op.next_to = ref
            op.desc = move_desc(op.obj or "", op.target or "", op.relation, ref)
            # "Keep the cup by the laptop" when the laptop's own move comes later: after it
            after_reference(st, op, ref)
    else:
        for a, b in itertools.pairwise(chain):
            b.next_to = a.obj
            b.desc = move_desc(b.obj or "", b.target or "", b.relation, a.obj)
            ia = st.ops.index(a)
            if ia not in b.after:
                b.after.append(ia)
    st.refinements += 1
    return True


def emit_moves(st: ParseState, objs: list[str], dest: Place, prep: str, ref: str | None, each_other: bool,
                source: str | None, orig: str, pend_src: dict[str, str | None]) -> None:
    prev_obj: str | None = None
    if ref is not None and ref in objs:
        st.warnings.append(f"{ref!r} cannot be placed next to itself in {orig!r}")
        ref = None
    for o in objs:
        target = dest.id
        relation = "on"
        if dest.floor:
            target = dest.id or (st.world.room_of(o) or "")
            relation = "floor"
        elif dest.kind == "room":
            # refinement: "move X to the bedroom and put it on the bedside table" is one move
            surface = st.world.surface_in(dest.id)
            if surface is None:
                relation = "floor"
            else:
                target = surface
        elif dest.kind == "furniture" and st.scene is not None:
            cls = st.scene.furniture_index[dest.id].cls
            inward = prep in ("in", "into", "inside", "within", "inside of")
            relation = "within" if ((cls in CONTAINERS and cls not in TOPPED_CONTAINERS) or inward) \
                and cls not in ("table", "counter", "couch", "bed", "chair", "shelves", "bench", "stool") else "on"
            if prep in ("on", "onto", "on top of"):
                relation = "on"  # "on the chest of drawers": on top, though it also holds things inside
        # a refinement of a move in the same group: same object, and either the same place or a
        # piece of furniture in the room it was moved to ("... to the bedroom. Place it on the bed.")
        latest = [op for op in st.ops if op.kind == "move" and op.obj == o]
        same = [op for op in latest if op.group == st.group]
        if not same and latest and latest[-1].extra.get("room_only") and dest.kind == "furniture" and st.scene is not None \
                and latest[-1].group < st.group and st.world.room_of(latest[-1].target or "") == st.world.room_of(target):
            # "First, bring the books to the bedroom. Then (dust them and) arrange them on the
            # chest of drawers": a later step of its own, after everything of the first step
            # (and after the dusting); the first trip ends on the floor, so it does not already
            # put them on the chest of drawers
            first = latest[-1]
            if first.target == target:
                first.target, first.relation = st.world.room_of(first.target or "") or first.target, "floor"
                first.desc = move_desc(o, first.target or "", first.relation, first.next_to)
        elif not same and latest and latest[-1].target == target and (dest.kind == "furniture" or latest[-1].extra.get("room_only")):
            # moved there already in an earlier step: only the placement detail is new
            same = latest[-1:]
        if same and st.scene is not None and dest.kind in ("furniture", "room"):
            prev = same[-1]
            room_refine = dest.kind == "furniture" and prev.extra.get("room_only") and st.world.room_of(prev.target or "") == st.world.room_of(target)
            if dest.floor and prev.extra.get("room_only") and st.world.room_of(prev.target or "") == target:
                # "... to the bedroom. Place it on the floor next to the bed": one move, to that floor
                prev.relation, prev.extra["room_only"] = "floor", False
                prev.target = target
                room_refine = True
            if room_refine or prev.target == target or (dest.kind == "room" and st.world.room_of(prev.target or "") == dest.id):
                if room_refine and not dest.floor:
                    prev.target, prev.relation, prev.extra["room_only"] = target, relation, False
                link = ref or (prev_obj if each_other else None)
                if link:
                    prev.next_to = link
                    if link == prev_obj and prev_obj is not None:
                        j = st.last_op_on(prev_obj)
                        if j not in prev.after and st.ops[j] is not prev:
                            prev.after.append(j)
                    else:
                        after_reference(st, prev, link)
                prev.desc = move_desc(o, prev.target or "", prev.relation, prev.next_to)
                st.refinements += 1  # understood, even when it only confirms the place
                st.update_where(o, prev.target or "")
                prev_obj = o
                continue
        op = Op("move", obj=o, target=target, relation=relation, source=source or pend_src.get(o) or st.world.where.get(o),
                group=st.group, desc=move_desc(o, target, relation, ref), next_to=ref,
                extra={"room_only": dest.kind == "room"})
        if each_other and prev_obj is not None:
            op.next_to = prev_obj
            op.desc = move_desc(o, target, relation, prev_obj)
        st.ops.append(op)
        if each_other and prev_obj is not None:
            op.after.append(st.last_op_on(prev_obj))
        st.update_where(o, target)
        prev_obj = o


def after_reference(st: ParseState, op: Op, ref: str) -> None:
    """A refined move now goes next to an object whose own move comes later in the same step
    ("Move the lamp and the vase to the kitchen. Place the lamp next to the vase ..."): put the
    refined move after it, so the dependency on the reference can point forward."""
    i = st.ops.index(op)
    later = [j for j in range(i + 1, len(st.ops)) if st.ops[j].kind == "move" and st.ops[j].obj == ref
             and st.ops[j].group == op.group]
    if not later or any(i in o.after for o in st.ops):
        return
    st.ops.pop(i)
    st.ops.append(op)
    last = len(st.ops) - 1
    for o in st.ops:
        o.after = [last if a == i else a - 1 if a > i else a for a in o.after]
    op.after = [a for a in op.after if a != last]
