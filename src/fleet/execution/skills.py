"""The verified skill set: what a robot may be told to do, checked before it is done.

Each skill has a JSON Schema for its arguments (argument names follow the episode trace format),
the capabilities that allow it, preconditions (capability, place, and for household scenes what
is held, faucets and open furniture, via `fleet.execution.household`), effects (applied by the
world model when the skill finishes), a duration (travel from distance and speed; otherwise a
fixed, configurable time, or an explicit `seconds`) and an outcome (ok, or failed with a reason).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from fleet.execution.household import Outcome
from fleet.execution.household import apply as household_apply
from fleet.model.mission import Robot

if TYPE_CHECKING:
    from fleet.execution.world import World

_ID = {"type": "string", "minLength": 1}
_SECONDS = {"type": "number", "minimum": 0}


def _schema(required: Mapping[str, Any], optional: Mapping[str, Any] | None = None) -> dict[str, Any]:
    props = {**required, **(optional or {})}
    return {"type": "object", "properties": props, "required": list(required), "additionalProperties": False}


@dataclass(frozen=True)
class Skill:
    name: str
    description: str
    schema: dict[str, Any]
    capabilities: frozenset[str] = frozenset()  # the robot needs one of these; empty: any robot
    time_s: float = 0.0  # fixed duration unless `seconds` is given (navigate: travel time)
    perception: str | None = None  # modality of the reading it produces


def _skill(name: str, description: str, required: Mapping[str, Any], optional: Mapping[str, Any] | None = None,
           caps: tuple[str, ...] = (), time_s: float = 0.0, perception: str | None = None) -> Skill:
    opt = {"seconds": _SECONDS, **(optional or {})} if name not in ("navigate", "wait") else (optional or {})
    return Skill(name, description, _schema(required, opt), frozenset(caps), time_s, perception)


SKILLS: dict[str, Skill] = {
    s.name: s
    for s in (
        _skill("navigate", "Drive to a location, room, piece of furniture or object.", {"target": _ID}),
        _skill("explore", "Search a room.", {"room": _ID}, time_s=15.0),
        _skill("pick", "Pick up an object within reach (hands must be empty).", {"object": _ID}, caps=("pick", "manipulate"), time_s=5.0),
        _skill("place", "Put the held object on or within furniture, optionally next to something.",
               {"object": _ID, "relation": {"type": "string", "enum": ["on", "within"]}, "target": _ID},
               {"next_to": {"type": ["string", "null"]}}, caps=("place", "manipulate"), time_s=5.0),
        _skill("open", "Open furniture (a cabinet, a fridge).", {"target": _ID}, caps=("open", "manipulate"), time_s=3.0),
        _skill("close", "Close furniture.", {"target": _ID}, caps=("open", "close", "manipulate"), time_s=3.0),
        _skill("clean", "Clean an object (needs a faucet in the room) or furniture.", {"target": _ID}, caps=("clean",), time_s=20.0),
        _skill("fill", "Fill an object with water at a faucet.", {"object": _ID}, caps=("fill",), time_s=10.0),
        _skill("power_on", "Switch an appliance on.", {"target": _ID}, caps=("power", "power_on"), time_s=2.0),
        _skill("power_off", "Switch an appliance off.", {"target": _ID}, caps=("power", "power_off"), time_s=2.0),
        _skill("pour", "Pour the held object's contents into another object.", {"object": _ID, "target": _ID},
               caps=("pour", "fill"), time_s=5.0),
        _skill("inspect_visual", "Look at a target with the RGB camera / VLM and report a finding.", {"target": _ID},
               caps=("visual_qa", "inspect_visual"), time_s=10.0, perception="visual"),
        _skill("inspect_thermal", "Look at a target with the infrared camera and report a finding.", {"target": _ID},
               caps=("thermal_qa", "inspect_thermal"), time_s=10.0, perception="thermal"),
        _skill("wait", "Wait for a number of seconds.", {"seconds": _SECONDS}),
        _skill("work", "Do the task's generic work at the current place for `seconds`.", {}, time_s=1.0),
    )
}


@dataclass(frozen=True)
class SkillCall:
    skill: str
    args: Mapping[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"skill": self.skill, "args": dict(self.args)}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> SkillCall:
        return cls(str(d["skill"]), dict(d.get("args") or {}))


def validate_args(schema: Mapping[str, Any], args: Any) -> str:
    """Check arguments against the small JSON Schema subset the skills use; '' when valid."""
    if not isinstance(args, Mapping):
        return f"arguments must be an object, got {type(args).__name__}"
    props: Mapping[str, Any] = schema.get("properties", {})
    for name in schema.get("required", []):
        if name not in args:
            return f"missing argument {name!r}"
    for name, value in args.items():
        if name not in props:
            if schema.get("additionalProperties", True) is False:
                return f"unknown argument {name!r}"
            continue
        why = _check_value(props[name], value)
        if why:
            return f"argument {name!r} {why}"
    return ""


def _check_value(spec: Mapping[str, Any], value: Any) -> str:
    types = spec.get("type")
    allowed = types if isinstance(types, list) else [types]
    ok = False
    for ty in allowed:
        if (ty == "string" and isinstance(value, str)) or (ty == "null" and value is None) or (
            ty == "number" and isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
        ):
            ok = True
    if not ok:
        return f"must be {' or '.join(str(t) for t in allowed)}, got {value!r}"
    if isinstance(value, str) and len(value) < spec.get("minLength", 0):
        return "must not be empty"
    if "enum" in spec and value not in spec["enum"]:
        return f"must be one of {spec['enum']}, got {value!r}"
    if isinstance(value, int | float) and "minimum" in spec and value < spec["minimum"]:
        return f"must be >= {spec['minimum']}, got {value!r}"
    return ""


def validate_call(call: Any) -> str:
    """Shape check of one call, {"skill": name, "args": {...}}; '' when valid."""
    if isinstance(call, Mapping):
        if set(call) - {"skill", "args"}:
            return f"unknown key {sorted(set(call) - {'skill', 'args'})[0]!r}"
        name, args = call.get("skill"), call.get("args", {})
    elif isinstance(call, SkillCall):
        name, args = call.skill, call.args
    else:
        return "a skill call must be an object with skill and args"
    if name not in SKILLS:
        return f"unknown skill {name!r}"
    return validate_args(SKILLS[name].schema, args)


def capable(robot: Robot, skill: str) -> bool:
    caps = SKILLS[skill].capabilities
    return not caps or bool(caps & robot.capabilities)


def check(call: SkillCall, robot: Robot, world: World) -> Outcome:
    """Preconditions of a call for this robot in the current world; nothing is changed."""
    why = validate_call(call)
    if why:
        return Outcome(False, why)
    if not capable(robot, call.skill):
        return Outcome(False, f"{robot.id} lacks a capability for {call.skill} (one of {sorted(SKILLS[call.skill].capabilities)})")
    rs = world.robots[robot.id]
    target = call.args.get("target")
    mission = world.mission
    if call.skill == "navigate":
        if target in mission.locations or target in mission.location_ids:
            return Outcome(True)
        if world.household is not None and _in_scene(world, target):
            return Outcome(True)
        return Outcome(False, f"navigate: unknown target {target!r}")
    if isinstance(target, str) and target in mission.location_ids and not _in_scene(world, target):
        if rs.location != target:
            return Outcome(False, f"{call.skill}: {robot.id} is not at {target!r}")
        return Outcome(True)
    if world.household is not None and call.skill not in ("work", "wait"):
        trial = world.household.snapshot()
        return household_apply(trial, robot.id, call.skill, call.args)
    return Outcome(True)


def _in_scene(world: World, target: Any) -> bool:
    hh = world.household
    if hh is None or not isinstance(target, str):
        return False
    sc = hh.scene
    return target in sc.room_index or target in sc.furniture_index or target in sc.object_index


def nominal_duration(call: SkillCall, robot: Robot, world: World, times: Mapping[str, float] | None = None) -> float:
    """Seconds the call takes without noise: travel for navigate, else `seconds` or the skill's time."""
    if call.skill == "navigate":
        target = call.args["target"]
        rs = world.robots[robot.id]
        mission = world.mission
        hh = world.household
        if hh is not None and robot.id in hh.agent_at and isinstance(target, str) and (
                target in hh.scene.room_index or target in hh.scene.furniture_index or target in hh.scene.object_index):
            # The household knows where the robot really is (also after a drive to an object,
            # which is no mission location): the same door-graph distance for every executor.
            return hh.scene.distance(hh.agent_at[robot.id], hh.place_of(target)) / robot.speed
        if target in mission.location_ids:
            if rs.location is not None:
                return mission.travel_time(robot.id, rs.location, target)
            here, there = rs.xy, world.xy_of(target)
            if here is not None and there is not None:
                return math.hypot(there[0] - here[0], there[1] - here[1]) / robot.speed
            return 0.0
        return 0.0
    if "seconds" in call.args:
        return float(call.args["seconds"])
    times = world.skill_times if times is None else times
    if times and call.skill in times:
        return float(times[call.skill])
    return SKILLS[call.skill].time_s


def work_seconds(duration: float, drive_s: float, fixed: float) -> float:
    """Seconds a task's non-drive calls share. The mission's duration includes the drives inside
    the task (a move's carry: the schedulers would not see it otherwise), and those drives take
    their own travel time when run, so the calls get the rest; never less than their fixed times
    (capped at the duration), when a drive turned out longer than the duration allowed for."""
    return max(duration - drive_s, min(duration, fixed))


def tool_definitions(names: frozenset[str] | None = None) -> list[dict[str, Any]]:
    """The skills as OpenAI tool definitions (function name = skill name)."""
    return [
        {"type": "function", "function": {"name": s.name, "description": s.description, "parameters": s.schema}}
        for s in SKILLS.values()
        if names is None or s.name in names
    ]
