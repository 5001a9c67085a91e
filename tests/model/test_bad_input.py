"""Every rejection of the loader, through the CLI: exit 2, one line naming file, field and id, no traceback."""

from __future__ import annotations

import pytest

from fleet.cli import main
from fleet.errors import InputError
from fleet.model import load_mission, load_team
from tests.conftest import DATA

MODEL = DATA / "model"

# file -> pieces the one-line message must contain (besides the file name)
CASES: dict[str, tuple[str, ...]] = {
    "does_not_exist.yaml": ("no such file",),
    "malformed_yaml.yaml": ("malformed YAML", "line 5"),
    "malformed_json.json": ("malformed JSON", "line 3"),
    "duplicate_key.yaml": ("malformed YAML", "line 7", "duplicate key 'duration'", "id 't'"),
    "duplicate_key.json": ("malformed JSON", "duplicate key 'duration'", "id 't'"),
    "not_a_mapping.yaml": ("expected a mapping",),
    "empty.yaml": ("empty",),
    "wrong_format.yaml": ("format:", "fleet-mission/2"),
    "wrong_type_duration.yaml": ("tasks[t].duration:", "valid number", "'forty'"),
    "wrong_type_quoted_number.yaml": ("tasks[t].duration:", "valid number", "'40'"),
    "wrong_type_team_size.yaml": ("tasks[t].team_size:", "valid integer", "1.5"),
    "wrong_type_capabilities.yaml": ("robots[r1].capabilities:", "valid list"),
    "wrong_type_speed_bool.yaml": ("robots[r1].speed:", "valid number", "True"),
    "unknown_field_task.yaml": ("tasks[t].colour:", "unknown field"),
    "unknown_field_top.yaml": ("deadline:", "unknown field"),
    "unknown_after.yaml": ("tasks[t].after:", "unknown task 'ghost'"),
    "unknown_location.yaml": ("tasks[t].location:", "unknown location 'attic'"),
    "unknown_uses.yaml": ("tasks[t].uses:", "unknown resource 'crane'"),
    "unknown_start.yaml": ("robots[r1].start:", "unknown location 'garage'"),
    "descriptions_unknown_location.yaml": ("descriptions[barn]:", "unknown location 'barn'"),
    "descriptions_not_text.yaml": ("descriptions.shed:", "valid string"),
    "descriptions_empty.yaml": ("descriptions[shed]:", "non-empty text"),
    "unknown_fitness_robot.yaml": ("fitness:", "unknown robot 'r9'"),
    "unknown_fitness_task.yaml": ("fitness.r1:", "unknown task 'ghost'"),
    "unknown_durations_robot.yaml": ("tasks[t].durations:", "unknown robot 'r7'"),
    "duplicate_task_id.yaml": ("tasks:", "duplicate id 't'"),
    "duplicate_robot_id.yaml": ("robots:", "duplicate id 'r1'"),
    "cycle.yaml": ("tasks.after:", "precedence cycle: a -> b -> c -> a"),
    "self_after.yaml": ("tasks[a].after:", "'a' cannot come after itself"),
    "impossible_capability.yaml": ("tasks[fly_over].requires:", "no robot has capability 'fly'"),
    "no_robot_has_all.yaml": ("tasks[pick_and_fill].requires:", "'fill', 'pick'"),
    "durations_exclude_capable.yaml": ("tasks[grab].requires:", "durations are given for ['r2'] only"),
    "zero_duration.yaml": ("tasks[t].duration:", "positive", "0.0"),
    "negative_duration.yaml": ("tasks[t].duration:", "positive", "-4.0"),
    "zero_per_robot_duration.yaml": ("tasks[t].durations.r2:", "positive"),
    "no_duration.yaml": ("tasks[t].duration:", "needs a duration"),
    "window_reversed.yaml": ("tasks[t].window:", "closes at 20.0 before it opens at 50.0"),
    "fitness_above_one.yaml": ("fitness.r1.t:", "[0, 1]", "1.5"),
    "fitness_negative.yaml": ("fitness.r1.t:", "[0, 1]", "-0.1"),
    "team_too_large.yaml": ("tasks[sofa].team_size:", "needs 3 robots", "only 2 are eligible", "'r1', 'r2'"),
    "travel_missing_pair.yaml": ("travel:", "no travel time between 'barn' and 'shed'"),
    "zero_speed.yaml": ("robots[r1].speed:", "positive"),
    "speed_too_small.yaml": ("robots[r1].speed:", "1e-320 m/s is too slow", "longer than a float can hold"),
    "places_overflow.yaml": ("locations[a]:", "outside the supported +-1e8 m"),
    "durations_overflow.yaml": ("tasks[t1].duration:", "1.7e308 s is above the supported 1e8 s"),
    # the supported range (docs/formats.md): beyond it time arithmetic loses precision
    "duration_beyond_range.yaml": ("tasks[big].duration:", "1e17 s is above the supported 1e8 s"),
    "horizon_beyond_range.yaml": ("tasks:", "up to 1.2e8 s", "horizon of 1e8 s"),
    "window_beyond_range.yaml": ("tasks[t].window:", "closes at 1e12 s"),
    "coordinate_beyond_range.yaml": ("locations[far]:", "outside the supported +-1e8 m"),
    "leg_beyond_range.yaml": ("robots[r1].speed:", "would take 1e10 s"),
    "travel_beyond_range.yaml": ("travel.a.b:", "1e12 s is above the supported 1e8 s"),
    "capacity_beyond_range.yaml": ("resources[dock]:", "a 21-digit number", "1,000,000"),
    "objective_weight_beyond_range.yaml": ("objective.beta:", "between 1e-6 and 1e6", "1.7e308"),
    # documents the parsers or the printer would choke on
    "id_with_newline.json": ("tasks:", "control characters", r"'a\nb'"),
    "lone_surrogate.json": ("tasks[t].description:", "lone surrogate"),
    "nesting_3000_deep.yaml": ("malformed YAML", "nested more than 64 levels"),
    "nesting_3000_deep.json": ("malformed JSON", "nested more than 64 levels"),
    "integer_5000_digits.yaml": ("malformed YAML", "line 4", "5000 digits"),
    "integer_5000_digits.json": ("malformed JSON", "5000 digits"),
    "complex_key.yaml": ("malformed YAML", "line 4", "a key must be a plain value, not a sequence"),
    "sexagesimal.yaml": ("tasks[t].duration:", "'1:30'", "not as a base-60 number"),
    "alias_bomb.yaml": ("robots[r].capabilities[0]:", "valid string", "..."),
    "zero_capacity.yaml": ("resources[jig]:", ">= 1", "0"),
    "no_robots.yaml": ("robots:", "at least one robot"),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_mission_file_exits_2_with_one_line(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    path = MODEL / name
    assert main(["solve", str(path), "-q"]) == 2
    cap = capsys.readouterr()
    assert cap.out == ""
    message = cap.err.rstrip("\n")
    assert "\n" not in message, message
    assert "Traceback" not in message
    assert message.startswith(f"error: {path}: "), message
    for piece in CASES[name]:
        assert piece in message, (piece, message)


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_mission_file_raises_input_error(name: str) -> None:
    with pytest.raises(InputError) as info:
        load_mission(MODEL / name)
    assert info.value.exit_code == 2
    assert info.value.source == str(MODEL / name)


def test_every_bad_file_is_covered() -> None:
    """A file added to tests/data/model without a case here would test nothing."""
    on_disk = {p.name for p in MODEL.iterdir()} - {"valid_small.yaml", "team_with_tasks.yaml"}
    assert on_disk == set(CASES) - {"does_not_exist.yaml"}


def test_the_base_of_the_bad_files_is_valid() -> None:
    m = load_mission(MODEL / "valid_small.yaml")
    assert m.task_ids == ("cut", "check")
    assert m.eligible_robots("check") == ("r2",)


def test_bad_mission_through_verify_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    path = MODEL / "cycle.yaml"
    assert main(["verify", str(path), str(DATA / "verify" / "basic_valid.json")]) == 2
    assert "precedence cycle" in capsys.readouterr().err


def test_team_file_must_not_define_tasks() -> None:
    with pytest.raises(InputError, match=r"team_with_tasks\.yaml: tasks: a team file must not define tasks"):
        load_team(MODEL / "team_with_tasks.yaml")


def test_directory_is_not_a_mission(tmp_path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", str(tmp_path), "-q"]) == 2
    assert "is a directory" in capsys.readouterr().err


def test_undecodable_file_exits_2(tmp_path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "latin1.yaml"
    path.write_bytes(b"name: caf\xe9\n")
    assert main(["solve", str(path), "-q"]) == 2
    assert f"error: {path}: cannot read" in capsys.readouterr().err
