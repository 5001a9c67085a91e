"""Noun phrases -> ids: objects (quantities, pronouns, groups), places (rooms, furniture, team
locations, "another", "the same one"), inspection targets and next-to references."""

from __future__ import annotations

import re

from fleet.language.offline.grounding import Place, same_room_class
from fleet.language.offline.lexicon import (
    ALL_WORDS,
    ANOTHER,
    DETERMINERS,
    NUMBERS,
    OBJECT_GROUPS,
    PRONOUNS,
    QUALIFIER_ROOMS,
    ROOMS,
    TOY_CLASSES,
    slug,
)
from fleet.language.offline.state import ParseState
from fleet.language.offline.text import NUM, ROOM_RE, clean_np, is_poi, looks_plural


def quantity(st: ParseState, np: str) -> tuple[str, int | None, bool, bool]:
    """-> (rest, number, all, another)."""
    np = clean_np(np)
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
        m = NUM.match(np)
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


def objects(st: ParseState, np: str, source: str | None) -> list[str] | None:
    """Object ids for a noun phrase (None: not an object phrase)."""
    raw = clean_np(np).lower()
    words, number, everything, _ = quantity(st, raw)
    if re.fullmatch(r"(?:all |all of )?(?:these|those|the|both) (?:objects|items|things)|everything|all of these|all of those|all these|all those", raw) or (
            words in ("objects", "items", "things") and re.search(r"\b(?:these|those|all)\b", raw)):
        moved = list(dict.fromkeys(op.obj for op in st.ops if op.obj))
        return moved or (list(st.last_objects) if st.last_objects else None)
    if raw == "both" or words == "both":
        # "move both": the object just handled and what it was put next to
        last_ref = next((op.next_to for op in reversed(st.ops) if op.kind == "move" and op.obj in st.last_objects and op.next_to), None)
        if len(st.last_objects) == 1 and last_ref and st.scene is not None and last_ref in st.scene.object_index:
            return [*st.last_objects, last_ref]
        return list(st.last_objects) if st.last_objects else None
    if words in PRONOUNS or raw in ("them all", "all of them", "both of them", "each of them", "them both", "it", "them", "they", "each one", "each", "all"):
        if raw in ("them all", "all of them", "all") and st.scene is not None:
            # "move all of them": what the last step put down and what it put them next to
            refs = [op.next_to for op in st.ops if op.kind == "move" and op.obj in st.last_objects
                    and op.next_to in st.scene.object_index]
            return list(dict.fromkeys([*st.last_objects, *(r for r in refs if r)])) or None
        return list(st.last_objects) if st.last_objects else None
    plural_items = bool(re.search(r"\s+(?:items|things|pieces)$", words)) or words.split()[-1:] == ["food"]
    words = re.sub(r"\s+(?:of them|items?|things|pieces)$", "", words)
    words = re.sub(r"^including\s+(?:the\s+|a\s+)?", "", words)
    if words in OBJECT_GROUPS and st.scene is not None:
        # "the dishes": every plate, bowl and cup (near the source when one is named)
        group = [o.id for o in st.scene.objects if o.cls in OBJECT_GROUPS[words]]
        if source is not None:
            group = [o for o in group if st.world.where.get(o) == source or st.world.room_of(o) == source] or group
        if group:
            return group
    cls = st.world.object_class(words)
    if cls is None and words in ("toys", "toy items") and st.scene is not None:
        toys = [o.id for o in st.scene.objects if o.cls.startswith("toy") or o.cls in TOY_CLASSES]
        if source is not None:
            toys = [o for o in toys if st.world.room_of(o) == st.world.room_of(source)] or toys
        return toys or None
    if cls is None:
        parts = words.split()
        for k in range(1, len(parts)):
            left, right = " ".join(parts[:k]), " ".join(parts[k:])
            if st.world.object_class(left) and st.world.object_class(right):
                a = objects(st, left, source) or []
                b = objects(st, right, source) or []
                return (a + b) or None
        return None
    # "the toy food items", "the toy food": every one of them (a mass noun in PARTNR's phrasing)
    singular_np = not everything and number is None and not looks_plural(words) and not plural_items
    if st.scene is None:
        n = number or (2 if everything and "both" in raw else 1)
        base = st.symbolic.get(cls, 0)
        st.symbolic[cls] = base + n
        ids = [f"{cls}_{base + k}" for k in range(n)]
        if everything and number is None and "both" not in raw:
            st.warnings.append(f"'{np.strip()}': no world given, planning one task for all of them")
        return ids
    cands = st.world.objects_of(cls)
    if source is not None:
        near = [o for o in cands if st.world.where.get(o) == source or st.world.room_of(o) == source
                or (st.world.room_of(o) == st.world.room_of(source) and source in st.scene.room_index)]
        if near:
            cands = near
    if not cands:
        return []
    if singular_np:
        fresh = [o for o in cands if o not in st.last_objects] or cands
        return fresh[:1]
    if number is not None:
        if number > len(cands):
            st.warnings.append(f"'{np.strip()}': the world has only {len(cands)} {cls}")
        return cands[:number]
    return cands


def place(st: ParseState, np: str, *, exclude: set[str] | None = None, near_objects: list[str] | None = None) -> Place | None:
    """A room, furniture or team location for a place phrase."""
    raw = clean_np(np).lower()
    words, _, _, another = quantity(st, raw)
    words = re.sub(r"^(?:kitchen's|room's)\s+", "", words)
    if words in ("them", "it", "there", "that", "those") and st.last_place:
        return st.last_place
    m = re.match(r"^(?:on |in )?(?:the |that )?(?:very )?same(?:\s+(.+?))?$", raw)
    if m and st.scene is not None:
        # "on the same one (too)", "the same couch": where the last move of this sentence went
        want = st.world.furniture_class(m.group(1)) if m.group(1) and m.group(1) not in ("one", "ones", "spot", "place") else None
        for op in reversed(st.ops):
            t = op.target or ""
            if op.kind == "move" and t in st.scene.furniture_index and (
                    want is None or st.scene.furniture_index[t].cls == want[0]):
                return Place(t, "furniture")
    m = re.match(r"^(.*?)\s+(?:that |which )?(?:they|it) (?:were|was|used to be|started) (?:on|in)$", words)
    if m and st.scene is not None:
        fcls = st.world.furniture_class(m.group(1))
        origins = [op.source for op in st.ops if op.kind == "move" and op.obj in st.last_objects and op.source]
        for src in origins:
            if src in st.scene.furniture_index and (fcls is None or st.scene.furniture_index[src].cls == fcls[0]):
                return Place(src, "furniture")
    room_cls: str | None = None
    other_room = False
    m = re.match(r"^(.*?)\s+(?:in|of|inside)\s+(?:the\s+|a\s+|my\s+)?(another\s+|other\s+|a different\s+|different\s+|a second\s+|second\s+)?(" + ROOM_RE + r")$", words)
    if m:
        words, room_cls, other_room = m.group(1).strip(), ROOMS[m.group(3)], bool(m.group(2))
        w2, _, _, an2 = quantity(st, words)
        words, another = w2, another or an2
    # a room qualifier in front: "living room table", "kitchen counter"
    m = re.match(r"^(" + ROOM_RE + r")(?:'s)?\s+(.+)$", words)
    if m and st.world.furniture_class(m.group(2)):
        room_cls, words = ROOMS[m.group(1)], m.group(2)
    if words in ROOMS:
        rooms = st.world.rooms_of_class(ROOMS[words])
        if not rooms:
            return None
        if another and len(rooms) > 1:
            # "to another bedroom": not the room the source, or the objects, are in now
            now_in = {st.world.room_of(x) or x for x in (exclude or set())} | {st.world.room_of(o) for o in near_objects or ()}
            rooms = [r for r in rooms if r not in now_in] or rooms
        elif len(rooms) > 1 and near_objects and st.scene is not None:
            # "take the book to the bedroom" in a house with two bedrooms, the book in one of
            # them: the other one (a move into the room it is already in would change nothing)
            rooms = [r for r in rooms if all(st.world.room_of(o) != r for o in near_objects)] or rooms
        elif another:
            st.warnings.append(f"'{np.strip()}': the world has only one {words}")
        kind = "room" if st.scene is not None else "location"
        return Place(rooms[0], kind)
    if words in st.team.location_ids or slug(words) in st.team.location_ids:
        return Place(words if words in st.team.location_ids else slug(words), "location")
    fc = st.world.furniture_class(words)
    if fc is None:
        return None
    cls, _qual = fc
    if cls == "floor":
        # "the floor" (of a room given, or of the current room of the objects)
        if room_cls:
            rooms = st.world.rooms_of_class(room_cls)
            return Place(rooms[0], "room", floor=True) if rooms else None
        return Place("", "room", floor=True)
    if st.scene is None:
        return None
    cands = st.world.furniture_of(cls, room_cls)
    if not cands:
        return None
    if room_cls is None and _qual in QUALIFIER_ROOMS:
        # "the dining table", "the bedside table": a table in that kind of room, when there is one
        cands = [c for c in cands if same_room_class(st.scene.room_index[st.scene.furniture_index[c].room].cls,
                                                     QUALIFIER_ROOMS[_qual])] or cands
    if room_cls is None and st.there_room is not None:
        # "place it on the chair there": in the room the object was just taken to
        cands = [c for c in cands if st.scene.furniture_index[c].room == st.there_room] or cands
    if other_room and st.scene is not None:
        # "the chair in another bedroom": not in the room the objects are in now
        rooms_now = {st.world.room_of(o) for o in (near_objects or st.last_objects)} | {st.world.room_of(x) for x in (exclude or set())}
        elsewhere = [c for c in cands if st.scene.furniture_index[c].room not in rooms_now]
        if elsewhere:
            return Place(elsewhere[0], "furniture")
        st.warnings.append(f"'{np.strip()}': the world has no other {room_cls} with a {cls}")
    if another or any(w in raw for w in ("another", "other", "new", "different")):
        used = set(exclude or set())
        if near_objects:
            used |= {st.world.where.get(o, "") for o in near_objects}
        rest = [c for c in cands if c not in used]
        if rest and room_cls is not None and near_objects:
            # "over to another chest of drawers in the bedroom", said of a thing in one of two
            # bedrooms: another one in that bedroom
            rooms_now = {st.world.room_of(o) for o in near_objects}
            rest = [c for c in rest if st.scene.furniture_index[c].room in rooms_now] or rest
        if rest:
            cands = rest
        else:
            st.warnings.append(f"'{np.strip()}': no other {cls} than {sorted(used & set(cands))}")
    elif near_objects:
        here = {st.world.where.get(o, "") for o in near_objects}
        moved = {op.obj for op in st.ops if op.kind == "move"}
        if all(o in moved for o in near_objects) and len(here) == 1 and next(iter(here)) in cands:
            # "the table" right after putting them on a table: that same table
            return Place(next(iter(here)), "furniture")
        away = [c for c in cands if c not in here]
        if away:
            cands = away
    return Place(cands[0], "furniture")


def same_spot(st: ParseState, here: str, there: str) -> bool:
    """The same piece, or one of the same class in the same room (the phrase fits both)."""
    if here == there:
        return True
    idx = st.scene.furniture_index if st.scene is not None else {}
    return here in idx and there in idx and idx[here].cls == idx[there].cls and idx[here].room == idx[there].room


def already_at(st: ParseState, head: str, pps: list[tuple[str, str]]) -> bool:
    """Is the object of `head` already on the place the phrases name (then it is a reference)?"""
    objs = objects(st, head, None)
    if not objs or st.scene is None:
        return False
    dest_np = next((np for prep, np in pps if prep not in ("from", "out of")), None)
    dest = place(st, dest_np) if dest_np else None
    if dest is None:
        return False
    here = st.world.where.get(objs[0], "")
    if dest.kind == "furniture":
        return here == dest.id
    return st.world.room_of(objs[0]) == dest.id


def objects_at(st: ParseState, np: str, objs: list[str], place_np: str, at: Place) -> list[str] | None:
    """"The shoes in the chest of drawers" with shoes in three chests: a plural phrase keeps
    every object held by furniture that fits the place phrase, not only by the first one."""
    if st.scene is None or at.kind != "furniture" or len(objs) < 2:
        return None
    if re.search(r"\b(?:these|those|them|objects|items|things|everything)\b", np):
        return None  # "all these objects": the ones named before, wherever they are now
    _w, number, everything, _a = quantity(st, clean_np(np).lower())
    if not (everything or looks_plural(_w)) or number is not None:
        return None
    if re.search(r"\b(?:another|other|new|different|same)\b", place_np):
        return None
    cls = st.scene.furniture_index[at.id].cls
    m = re.search(r"\b(" + ROOM_RE + r")\b", place_np.lower())
    rooms = set(st.world.rooms_of_class(ROOMS[m.group(1)])) if m else None
    holders = {f.id for f in st.scene.furniture if f.cls == cls and (rooms is None or f.room in rooms)}
    return [o for o in objs if st.world.where.get(o) in holders] or None


def holder(st: ParseState, np: str, dest: Place) -> Place | None:
    objs = objects(st, np, None)
    if not objs or st.scene is None:
        return None
    cls = st.scene.furniture_index[dest.id].cls if dest.kind == "furniture" else None
    for o in objs:
        w = st.world.where.get(o)
        if w and w in st.scene.furniture_index and (cls is None or st.scene.furniture_index[w].cls == cls):
            return Place(w, "furniture")
    return None


def reference(st: ParseState, np: str, near: list[str] | None = None, room: str | None = None) -> str | None:
    """The object or furniture a next-to phrase names; `room`: where the object goes, so a piece
    of furniture is taken there when the phrase names no room of its own (next to is near)."""
    first = np.split(" and ")[0]
    objs = objects(st, first, None)
    if objs:
        return objs[0]
    m = re.match(r"^(.*?)\s+(?:in|on|from|inside) (.+)$", first)
    if m and st.scene is not None:
        # "beside the bowl in the bathroom": the bowl there
        where = place(st, m.group(2))
        objs = objects(st, m.group(1), where.id) if where is not None else None
        if objs:
            return objs[0]
    p = place(st, first)
    if p is None or p.kind != "furniture":
        return None
    moved = {op.obj for op in st.ops if op.kind == "move"}
    if near and near[0] in moved and room is None:
        room = st.world.room_of(near[0])  # "move it to the entryway and put it next to the shelves"
    if room is not None and st.scene is not None and not re.search(r"\b(?:in|of|inside)\b", first) \
            and not re.match(r"^(?:" + ROOM_RE + r")\b", first.removeprefix("the ")):
        # the shelves in that room
        cls = st.scene.furniture_index[p.id].cls
        here = [f.id for f in st.scene.furniture if f.cls == cls and f.room == room]
        if here and p.id not in here:
            return here[0]
    return p.id


def targets(st: ParseState, np: str) -> list[str]:
    """Places for inspection or navigation: team locations ("both points of interest", "poi 2")
    or world rooms and furniture."""
    np = clean_np(np).lower()
    words, number, everything, _ = quantity(st, np)
    pois = [loc for loc in st.team.location_ids if is_poi(loc)]
    words = re.sub(r"^(?:(?:of|the)\s+)+", "", words)
    if re.fullmatch(r"(?:points? of interest|pois?|inspection points?|targets?|points?|sites?|inspection sites?)", words) and pois:
        if everything or (number is not None and number >= len(pois)) or re.match(r"(?:points|pois|targets|sites|inspection points|inspection sites)\b", words):
            if number is not None and number != len(pois):
                st.warnings.append(f"{np!r}: the team has {len(pois)} points of interest")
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
            sub = targets(st, part)
            if sub:
                out.extend(x for x in sub if x not in out)
                continue
        if part in st.team.location_ids or slug(part) in st.team.location_ids:
            out.append(part if part in st.team.location_ids else slug(part))
            continue
        p = place(st, part)
        if p is None:
            return []
        out.append(p.id)
    return out
