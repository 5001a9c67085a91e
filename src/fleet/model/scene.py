"""A symbolic world (the `scene` of a `fleet-episode/1` file, docs/evaluation.md): rooms, doors, furniture, objects.

This is static data: where things start. The changing state (what is where now, who holds what)
lives in `fleet.execution.household`. The language front-end grounds instructions in a Scene; the
simulator and the benchmark execute on it.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

from fleet.errors import InputError
from fleet.model.mission import FrozenDict

#: Moving between two pieces of furniture inside one room costs this many metres (episode spec).
IN_ROOM_DISTANCE_M = 1.5

OBJECT_STATES = ("is_clean", "is_filled", "is_powered_on")
FURNITURE_STATES = ("is_clean", "is_filled", "is_powered_on")


@dataclass(frozen=True)
class Room:
    id: str
    xy: tuple[float, float]

    @property
    def cls(self) -> str:
        """`kitchen_0` -> `kitchen`: the room's kind, as PARTNR names regions."""
        head, _, tail = self.id.rpartition("_")
        return head if head and tail.isdigit() else self.id


@dataclass(frozen=True)
class Furniture:
    id: str
    cls: str
    room: str
    faucet: bool = False
    openable: bool = False
    is_open: bool = False
    states: FrozenDict[str, bool] = field(default_factory=FrozenDict)


@dataclass(frozen=True)
class SceneObject:
    id: str
    cls: str
    relation: str  # "on" | "within" | "floor"
    target: str  # furniture id, or a room id for "floor"
    states: FrozenDict[str, bool] = field(default_factory=FrozenDict)


@dataclass(frozen=True)
class Scene:
    rooms: tuple[Room, ...]
    furniture: tuple[Furniture, ...] = ()
    objects: tuple[SceneObject, ...] = ()
    doors: tuple[tuple[str, str], ...] | None = None  # None: every pair of rooms is connected
    source: str | None = field(default=None, compare=False)

    @cached_property
    def room_index(self) -> Mapping[str, Room]:
        return {r.id: r for r in self.rooms}

    @cached_property
    def furniture_index(self) -> Mapping[str, Furniture]:
        return {f.id: f for f in self.furniture}

    @cached_property
    def object_index(self) -> Mapping[str, SceneObject]:
        return {o.id: o for o in self.objects}

    def kind(self, entity: str) -> str:
        """'room', 'furniture' or 'object' for a known id; raises KeyError otherwise."""
        if entity in self.room_index:
            return "room"
        if entity in self.furniture_index:
            return "furniture"
        if entity in self.object_index:
            return "object"
        raise KeyError(entity)

    # -- travel ----------------------------------------------------------------------------
    @cached_property
    def room_distances(self) -> Mapping[str, Mapping[str, float]]:
        """Shortest path lengths between rooms along doors (Euclidean edges), all pairs."""
        adj: dict[str, list[tuple[str, float]]] = {r.id: [] for r in self.rooms}
        if self.doors is None:
            pairs = [(a.id, b.id) for i, a in enumerate(self.rooms) for b in self.rooms[i + 1 :]]
        else:
            pairs = list(self.doors)
        for a, b in pairs:
            d = math.dist(self.room_index[a].xy, self.room_index[b].xy)
            adj[a].append((b, d))
            adj[b].append((a, d))
        out: dict[str, dict[str, float]] = {}
        for src in adj:
            dist = {src: 0.0}
            heap = [(0.0, src)]
            while heap:
                d, u = heapq.heappop(heap)
                if d > dist[u]:
                    continue
                for v, w in adj[u]:
                    if d + w < dist.get(v, math.inf):
                        dist[v] = d + w
                        heapq.heappush(heap, (d + w, v))
            out[src] = dist
        return out

    def room_path_length(self, a: str, b: str) -> float:
        return self.room_distances[a].get(b, math.inf)

    def distance(self, a: str, b: str) -> float:
        """Metres between two places (room or furniture ids): door-graph distance between their
        rooms, plus the fixed in-room hop when either end is a piece of furniture."""
        if a == b:
            return 0.0
        ra, rb = self.place_room(a), self.place_room(b)
        d = self.room_path_length(ra, rb)
        if a in self.furniture_index or b in self.furniture_index:
            d += IN_ROOM_DISTANCE_M
        return d

    def place_room(self, place: str) -> str:
        """The room of a room or furniture id."""
        if place in self.room_index:
            return place
        return self.furniture_index[place].room

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"rooms": [{"id": r.id, "xy": list(r.xy)} for r in self.rooms]}
        if self.doors is not None:
            out["doors"] = [list(d) for d in self.doors]
        out["furniture"] = []
        for f in self.furniture:
            fd: dict[str, Any] = {"id": f.id, "class": f.cls, "room": f.room}
            if f.faucet:
                fd["faucet"] = True
            if f.openable:
                fd["openable"] = True
                fd["is_open"] = f.is_open
            if f.states:
                fd["states"] = dict(f.states)
            out["furniture"].append(fd)
        out["objects"] = []
        for o in self.objects:
            od: dict[str, Any] = {"id": o.id, "class": o.cls, o.relation: o.target}
            if o.states:
                od["states"] = dict(o.states)
            out["objects"].append(od)
        return out


def _err(source: str | None, field: str, message: str) -> InputError:
    return InputError(message, source=source, field=field)


def scene_from_dict(data: Any, source: str | None = None, where: str = "scene") -> Scene:
    """Parse and check a scene object; errors name the field and the offending id."""
    if not isinstance(data, dict):
        raise _err(source, where, f"expected an object, got {type(data).__name__}")
    unknown = set(data) - {"rooms", "doors", "furniture", "objects"}
    if unknown:
        raise _err(source, f"{where}.{sorted(unknown)[0]}", "unknown field")
    rooms_raw = data.get("rooms")
    if not isinstance(rooms_raw, list) or not rooms_raw:
        raise _err(source, f"{where}.rooms", "a scene needs a non-empty list of rooms")
    rooms: list[Room] = []
    for i, r in enumerate(rooms_raw):
        if not isinstance(r, dict) or not isinstance(r.get("id"), str) or not r.get("id"):
            raise _err(source, f"{where}.rooms[{i}]", "each room needs a string id")
        extra = set(r) - {"id", "xy"}
        if extra:
            raise _err(source, f"{where}.rooms[{r['id']}].{sorted(extra)[0]}", "unknown field")
        xy = r.get("xy")
        if (
            not isinstance(xy, list | tuple)
            or len(xy) != 2
            or not all(isinstance(c, int | float) and not isinstance(c, bool) and math.isfinite(c) for c in xy)
        ):
            raise _err(source, f"{where}.rooms[{r['id']}].xy", f"must be [x, y] in metres, got {xy!r}")
        rooms.append(Room(r["id"], (float(xy[0]), float(xy[1]))))
    ids: dict[str, str] = {}

    def claim(ident: Any, field: str) -> str:
        if not isinstance(ident, str) or not ident:
            raise _err(source, field, f"ids must be non-empty strings, got {ident!r}")
        if ident in ids:
            raise _err(source, field, f"duplicate id {ident!r} (already a {ids[ident]})")
        ids[ident] = field.split(".")[1].split("[")[0]
        return ident

    for r in rooms:
        claim(r.id, f"{where}.rooms[{r.id}]")
    room_ids = {r.id for r in rooms}

    doors: tuple[tuple[str, str], ...] | None = None
    if "doors" in data:
        raw_doors = data["doors"]
        if not isinstance(raw_doors, list):
            raise _err(source, f"{where}.doors", "must be a list of [room, room] pairs")
        out_doors = []
        for i, d in enumerate(raw_doors):
            if not isinstance(d, list | tuple) or len(d) != 2:
                raise _err(source, f"{where}.doors[{i}]", f"must be a [room, room] pair, got {d!r}")
            for rid in d:
                if rid not in room_ids:
                    raise _err(source, f"{where}.doors[{i}]", f"unknown room {rid!r}")
            out_doors.append((str(d[0]), str(d[1])))
        doors = tuple(out_doors)

    furniture: list[Furniture] = []
    for i, f in enumerate(_list(data, "furniture", source, where)):
        fid = f.get("id") if isinstance(f, dict) else None
        field = f"{where}.furniture[{fid if isinstance(fid, str) else i}]"
        if not isinstance(f, dict):
            raise _err(source, field, "each piece of furniture must be an object")
        extra = set(f) - {"id", "class", "room", "faucet", "openable", "is_open", "states"}
        if extra:
            raise _err(source, f"{field}.{sorted(extra)[0]}", "unknown field")
        claim(fid, field)
        if not isinstance(f.get("class"), str):
            raise _err(source, f"{field}.class", "a string class is required")
        if f.get("room") not in room_ids:
            raise _err(source, f"{field}.room", f"unknown room {f.get('room')!r}")
        for flag in ("faucet", "openable", "is_open"):
            if flag in f and not isinstance(f[flag], bool):
                raise _err(source, f"{field}.{flag}", f"must be true or false, got {f[flag]!r}")
        if f.get("is_open") and not f.get("openable"):
            raise _err(source, f"{field}.is_open", "only openable furniture can be open")
        furniture.append(
            Furniture(
                fid,  # type: ignore[arg-type]
                f["class"],
                f["room"],
                bool(f.get("faucet", False)),
                bool(f.get("openable", False)),
                bool(f.get("is_open", False)),
                _states(f.get("states", {}), FURNITURE_STATES, f"{field}.states", source),
            )
        )
    furniture_ids = {f.id for f in furniture}

    objects: list[SceneObject] = []
    for i, o in enumerate(_list(data, "objects", source, where)):
        oid = o.get("id") if isinstance(o, dict) else None
        field = f"{where}.objects[{oid if isinstance(oid, str) else i}]"
        if not isinstance(o, dict):
            raise _err(source, field, "each object must be an object")
        extra = set(o) - {"id", "class", "on", "within", "floor", "states"}
        if extra:
            raise _err(source, f"{field}.{sorted(extra)[0]}", "unknown field")
        claim(oid, field)
        if not isinstance(o.get("class"), str):
            raise _err(source, f"{field}.class", "a string class is required")
        placed = [k for k in ("on", "within", "floor") if k in o]
        if len(placed) != 1:
            raise _err(source, field, "an object needs exactly one of on, within or floor")
        rel = placed[0]
        target = o[rel]
        if rel == "floor":
            if target not in room_ids:
                raise _err(source, f"{field}.floor", f"unknown room {target!r}")
        elif target not in furniture_ids:
            raise _err(source, f"{field}.{rel}", f"unknown furniture {target!r}")
        objects.append(
            SceneObject(oid, o["class"], rel, target, _states(o.get("states", {}), OBJECT_STATES, f"{field}.states", source))  # type: ignore[arg-type]
        )
    return Scene(tuple(rooms), tuple(furniture), tuple(objects), doors, source)


def _list(data: dict[str, Any], key: str, source: str | None, where: str) -> list[Any]:
    value = data.get(key, [])
    if not isinstance(value, list):
        raise _err(source, f"{where}.{key}", "must be a list")
    return value


def _states(raw: Any, allowed: tuple[str, ...], field: str, source: str | None) -> FrozenDict[str, bool]:
    if not isinstance(raw, dict):
        raise _err(source, field, "must be an object of state flags")
    for k, v in raw.items():
        if k not in allowed:
            raise _err(source, f"{field}.{k}", f"unknown state; known: {', '.join(allowed)}")
        if not isinstance(v, bool):
            raise _err(source, f"{field}.{k}", f"must be true or false, got {v!r}")
    return FrozenDict(raw)


def load_scene(path: str | Path) -> Scene:
    """A WORLD file: the scene object on its own (YAML or JSON)."""
    from fleet.model.io import read_document

    return scene_from_dict(read_document(path), source=str(path))
