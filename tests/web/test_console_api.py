"""The console's API over real runs: inputs, the folded state, history across a restart, exports,
and many viewers of one run."""

from __future__ import annotations

import http.client
import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import uvicorn
from fastapi.testclient import TestClient

from fleet.model import Result, load_mission
from fleet.verify import verify
from fleet.web import create_app
from fleet.web.console import Console
from tests.conftest import EXAMPLES
from tests.web.runs import run_ended
from tests.web.sse import sse, states


@pytest.fixture
def client(tmp_path: Path) -> Iterator[TestClient]:
    with TestClient(create_app(out_dir=tmp_path)) as c:
        yield c


def test_teams_worlds_and_missions_are_offered_separately(client: TestClient) -> None:
    data = client.get("/api/examples").json()
    assert "teams/cross_modal.yaml" in [t["name"] for t in data["teams"]]
    assert all(t["tasks"] == 0 for t in data["teams"])  # a team lists no tasks to ignore
    assert "worlds/house.yaml" in [w["name"] for w in data["worlds"]]
    household = next(t for t in data["teams"] if t["name"] == "teams/house_mixed.yaml")
    assert household["suggestions"][0]["world"] == "worlds/house.yaml"
    assert "cross_modal_pois.yaml" in [m["name"] for m in data["examples"]]


def test_a_household_instruction_with_a_world_plans_and_without_one_says_a_world_is_needed(client: TestClient) -> None:
    body = {"instruction": "Clean the dining room table", "team_example": "teams/household.yaml", "solver": "greedy"}
    r = client.post("/api/plan", json=body)
    assert r.status_code == 422 and r.json()["field"] == "instruction"
    assert "worlds/house.yaml" in r.json()["world_hint"] and r.json()["unparsed"]
    plan = client.post("/api/plan", json={**body, "world_example": "worlds/house.yaml"}).json()
    assert plan["mission"]["tasks"] and plan["verify"]["ok"]
    assert {r["id"] for r in plan["map"]["rooms"]} >= {"kitchen_0", "dining_room_0"} and plan["map"]["doors"]
    assert plan["robot_colors"] == {"robot": "#0072B2", "human": "#E69F00"}
    assert plan["urls"]["page"] == f"/#plan={plan['plan_id']}"
    again = client.get(f"/api/plans/{plan['plan_id']}").json()
    assert again["schedule"] == plan["schedule"]
    csv_text = client.get(plan["urls"]["schedule.csv"]).text
    assert csv_text.splitlines()[0].startswith("task,robot,start,end")
    assert client.post("/api/plan", json={"team_example": "teams/household.yaml"}).json()["field"] == "instruction"


def test_assignments_say_why_a_robot_with_lower_fitness_got_a_task(client: TestClient) -> None:
    plan = client.post("/api/plan", json={"example": "cross_modal_pois.yaml", "solver": "greedy"}).json()
    notes = plan["assignments"]
    assert notes["thermal_poi_1"]["note"] == "only capable robot"
    for tid, n in notes.items():
        best = max(n["fitness"].values())
        if n["fitness"][n["robots"][0]] < best:
            assert "fits better" in n["note"], (tid, n)
    assert plan["status_line"].startswith(f"status {plan['schedule']['status']}, makespan ")
    assert plan["objective_terms"]["value"] == pytest.approx(plan["schedule"]["objective"], abs=1e-3)


def test_the_run_executes_the_plan_shown_and_the_console_state_follows_the_log(client: TestClient) -> None:
    plan = client.post("/api/plan", json={"example": "tidy_house.yaml", "solver": "greedy"}).json()
    scenario = {"disturbances": [{"at": 20, "kind": "robot_offline", "robot": "spot_arm", "duration": 30}]}
    rid = client.post("/api/runs", json={"plan_id": plan["plan_id"], "scenario": scenario}).json()["run_id"]
    body = client.get(f"/api/runs/{rid}/events").text
    events = [r["data"] for r in sse(body) if r.get("event") is None]
    first_plan = next(e for e in events if e["kind"] == "plan")
    assert first_plan["data"]["solver"] == "given"  # not solved again: the plan on the page runs
    mission = load_mission(EXAMPLES / "tidy_house.yaml")
    folded = Console.fold(mission, events).snapshot()
    state = client.get(f"/api/runs/{rid}/state").json()
    assert {t: r["state"] for t, r in state["tasks"].items()} == {t: r["state"] for t, r in folded["tasks"].items()}
    # Merging the streamed rows, as the page does, gives the same.
    merged: dict[str, Any] = {}
    for delta in states(body):
        merged.update(delta["tasks"])
    assert {t: r["state"] for t, r in merged.items()} == {t: r["state"] for t, r in state["tasks"].items()}
    offline = [b for b in state["bars"] if b["kind"] == "offline"]
    assert offline == [{**offline[0], "robots": ["spot_arm"], "start": 20.0, "end": 50.0, "status": "offline"}]
    assert any(b["status"] == "interrupted" for b in state["bars"] if b["kind"] == "task")
    replan = next(r for r in state["replans"] if r["trigger"] == "robot_offline")
    assert [m["task"] for m in replan["robots_changed"]] == replan["moved"] and replan["moved"]
    assert all(m["from"] == ["spot_arm"] for m in replan["robots_changed"])
    assert "move_armchair" in replan["dropped"]  # a team task with spot_arm cannot be done meanwhile
    sched = {a["task"] for a in plan["schedule"]["assignments"]}
    assert verify(mission, Result.from_dict(plan["schedule"])).ok
    assert sched == set(state["tasks"])


def test_history_outlives_the_server_and_replays(tmp_path: Path) -> None:
    with TestClient(create_app(out_dir=tmp_path)) as c:
        rid = c.post("/api/runs", json={"example": "leapfrog.yaml", "solver": "greedy"}).json()["run_id"]
        info = run_ended(c, rid)
        before = c.get(f"/api/runs/{rid}/state").json()
        events_csv = c.get(f"/api/runs/{rid}/export/events.csv").text
    assert info["status"] == "finished" and info["status_text"].startswith("finished: succeeded")
    assert (tmp_path / "runs" / rid / "events.db").is_file()
    with TestClient(create_app(out_dir=tmp_path)) as c:  # a new server on the same --out
        listed = c.get("/api/runs").json()["runs"]
        assert [r["run_id"] for r in listed] == [rid] and listed[0]["status_text"] == info["status_text"]
        stored = c.get(f"/api/runs/{rid}").json()
        assert stored["stored"] and stored["summary"]["success"]
        assert c.get(f"/api/runs/{rid}/state").json() == before
        assert c.get(f"/api/runs/{rid}/export/events.csv").text == events_csv
        started = time.monotonic()
        replayed = sse(c.get(f"/api/runs/{rid}/events?replay=100").text)
        assert time.monotonic() - started > 0.2  # paced: 35 simulated seconds at 100x
        assert replayed[-1]["event"] == "end" and len(replayed) - 1 == len(events_csv.splitlines()) - 1
        assert c.post(f"/api/runs/{rid}/disturbances", json={"kind": "robot_online", "robot": "spot_a"}).status_code == 409


@pytest.fixture
def live_server(tmp_path: Path) -> Iterator[tuple[str, int, Any]]:
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    app = create_app(out_dir=tmp_path)
    srv = uvicorn.Server(uvicorn.Config(app, log_level="warning", lifespan="on"))
    thread = threading.Thread(target=srv.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    while not srv.started:
        time.sleep(0.05)
    yield "127.0.0.1", port, app
    srv.should_exit = True
    thread.join(15)
    sock.close()


def _post(host: str, port: int, path: str, body: str) -> Any:
    import json

    conn = http.client.HTTPConnection(host, port, timeout=30)
    conn.request("POST", path, body, {"Content-Type": "application/json"})
    data = json.loads(conn.getresponse().read())
    conn.close()
    return data


def test_fifty_viewers_get_the_same_stream_and_dropped_ones_leave_nothing(live_server: tuple[str, int, Any]) -> None:
    host, port, app = live_server
    run = _post(host, port, "/api/runs", '{"example": "leapfrog.yaml", "speed": 10, "solver": "greedy"}')
    rid = run["run_id"]
    bodies: list[str] = [""] * 50
    dropped: list[socket.socket] = []

    def watch(i: int) -> None:
        conn = http.client.HTTPConnection(host, port, timeout=60)
        conn.request("GET", f"/api/runs/{rid}/events")
        bodies[i] = conn.getresponse().read().decode()
        conn.close()

    viewers = [threading.Thread(target=watch, args=(i,)) for i in range(50)]
    for t in viewers:
        t.start()
    for _ in range(20):  # viewers that go away mid-run
        s = socket.create_connection((host, port))
        s.sendall(f"GET /api/runs/{rid}/events HTTP/1.1\r\nHost: {host}\r\n\r\n".encode())
        s.recv(256)
        dropped.append(s)
    the_run = app.state.runs.get(rid)
    deadline = time.monotonic() + 10
    while the_run.viewers < 70 and time.monotonic() < deadline:
        time.sleep(0.02)
    assert the_run.viewers == 70
    for s in dropped:
        s.close()
    for t in viewers:
        t.join(60)
    assert the_run.status == "finished" and the_run.summary["success"]
    streams = [[r["data"] for r in sse(b) if r.get("event") is None] for b in bodies]
    assert all(s == the_run.events for s in streams)  # everyone got every event, in order
    deadline = time.monotonic() + 5
    while the_run.viewers and time.monotonic() < deadline:
        time.sleep(0.05)
    assert the_run.viewers == 0  # the dropped streams ended and let go of the run
