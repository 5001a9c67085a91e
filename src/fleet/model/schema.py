"""The on-disk shape of `fleet-mission/1` as pydantic models: parsing, type errors and JSON Schema.

These models only describe the file; the rules that relate fields to each other (unknown ids,
cycles, eligibility) live in `validate.py` and run when the Mission is built.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

MISSION_FORMAT = "fleet-mission/1"
SCHEDULE_FORMAT = "fleet-schedule/1"

# Strict scalars: a quoted "40" or a YAML `yes` is a typo, not a duration; ints still count as numbers.
Number = Annotated[float, Field(strict=True, allow_inf_nan=False)]
# Ranges are checked by validate.py (with messages that name ids); the schema states them for
# other tools without making pydantic reject them first with a vaguer message.
Positive = Annotated[float, Field(strict=True, allow_inf_nan=False, json_schema_extra={"exclusiveMinimum": 0})]
Time = Annotated[float, Field(strict=True, allow_inf_nan=False, json_schema_extra={"minimum": 0})]
Score = Annotated[float, Field(strict=True, allow_inf_nan=False, json_schema_extra={"minimum": 0, "maximum": 1})]
Weight = Annotated[float, Field(strict=True, allow_inf_nan=False, json_schema_extra={"minimum": 0})]
AtLeastOne = Annotated[int, Field(strict=True, json_schema_extra={"minimum": 1})]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


class VdaActionSpec(_Strict):
    type: str = Field(min_length=1, description="the vehicle's actionType")
    parameters: dict[str, str | Number | bool] = Field(
        default_factory=dict, description="actionParameters; the text {duration}, {task} or {location} is filled in per task")


class VdaRobotSpec(_Strict):
    """How the robot is reached over VDA 5050 (fleet.robots.vda5050)."""

    serial_number: str | None = Field(default=None, pattern=r"^[A-Za-z0-9_.:-]+$", description="default: the robot id")
    manufacturer: str | None = Field(default=None, description="default: the run's --manufacturer")
    map: str = Field(default="fleet", min_length=1, description="mapId of the node positions (metres)")
    actions: dict[str, VdaActionSpec] = Field(default_factory=dict, description="skill -> the vehicle's action")


class RobotSpec(_Strict):
    id: str = Field(min_length=1)
    capabilities: list[str] = Field(default_factory=list)
    speed: Positive = Field(default=1.0, description="m/s, scales coordinate travel")
    start: str | None = Field(default=None, description="a location id")
    profile: str = Field(default="", description="free text, used by the LLM fitness prompt")
    vda5050: VdaRobotSpec | None = None


class TaskSpec(_Strict):
    id: str = Field(min_length=1)
    description: str = ""
    duration: Positive | None = Field(default=None, description="seconds on any eligible robot")
    durations: dict[str, Positive] = Field(default_factory=dict, description="per-robot seconds")
    requires: list[str] = Field(default_factory=list, description="capabilities, all needed")
    location: str | None = None
    after: list[str] = Field(default_factory=list, description="tasks that must finish first")
    window: tuple[Time, Time] | None = Field(default=None, description="[release, deadline]")
    uses: list[str] = Field(default_factory=list, description="resources held while running")
    team_size: AtLeastOne = Field(default=1, description="robots needed at once, same start")


class ObjectiveSpec(_Strict):
    alpha: Weight = 1.0
    beta: Weight = 0.01
    lambda_: Weight = Field(default=0.1, alias="lambda")
    gamma: Weight = 1.0
    tau: Weight = 0.0


class MissionSpec(_Strict):
    format: Literal["fleet-mission/1"] = "fleet-mission/1"
    name: str = "mission"
    robots: list[RobotSpec]
    locations: dict[str, tuple[Number, Number]] = Field(default_factory=dict)
    travel: dict[str, dict[str, Time]] | None = None
    resources: dict[str, AtLeastOne | None] = Field(
        default_factory=dict, description="id -> units usable at once; null means the default, 1"
    )
    descriptions: dict[str, str] = Field(
        default_factory=dict, description="location id -> what stands there (free text the language front-ends read)")
    tasks: list[TaskSpec] = Field(default_factory=list)
    fitness: dict[str, dict[str, Score]] | None = None
    objective: ObjectiveSpec = Field(default_factory=ObjectiveSpec)


class AssignmentSpec(_Strict):
    task: str
    robot: str
    start: Number
    end: Number
    travel_from: str | None = None
    travel_s: Number = 0.0


class ScheduleSpec(BaseModel):
    # Extra keys are kept out of the way rather than refused: results carry solver metadata.
    model_config = ConfigDict(extra="allow")

    format: Literal["fleet-schedule/1"] = "fleet-schedule/1"
    mission: str = ""
    solver: str = ""
    status: Literal["optimal", "feasible", "infeasible", "unknown", "error"] = "feasible"
    objective: Number | None = None
    makespan: Number | None = None
    lower_bound: Number | None = None
    gap: Number | None = None
    runtime_s: Number = 0.0
    fallback_from: str | None = None
    assignments: list[AssignmentSpec] = Field(default_factory=list)
