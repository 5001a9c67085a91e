"""Requests that used to get a 500 or hang (issue 12): each is now a 4xx naming the field, or a
bounded answer."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from fleet.web import budget, create_app
from tests.conftest import DATA, EXAMPLES

LEAPFROG = (EXAMPLES / "leapfrog.yaml").read_text()


@pytest.fixture
def client(tmp_path: Path) -> Iterator[TestClient]:
    with TestClient(create_app(out_dir=tmp_path), raise_server_exceptions=False) as c:
        yield c


def test_a_3000_character_example_name_is_a_404_not_an_oserror(client: TestClient) -> None:
    r = client.get("/api/examples/" + "a" * 3000)
    assert r.status_code == 404 and r.json()["field"] == "name"
    assert len(r.json()["error"]) < 1000


def test_a_lone_surrogate_robot_id_is_a_400_naming_it(client: TestClient) -> None:
    doc = client.get("/api/examples/leapfrog.yaml").json()
    doc["robots"][0]["id"] = "\ud800"
    body = json.dumps({"mission": doc, "solver": "greedy"})  # JSON's "\ud800" escape, as a client sends it
    r = client.post("/api/solve", content=body, headers={"content-type": "application/json"})
    assert r.status_code == 400, r.text
    assert r.json()["field"] == "mission.robots[0].id" and "surrogate" in r.json()["error"]


def test_a_lone_surrogate_in_an_instruction_or_a_yaml_text_is_a_400(client: TestClient) -> None:
    for body, field in (({"instruction": "inspect \udce9", "team_example": "teams/leapfrog.yaml"}, "instruction"),
                        ({"mission": LEAPFROG.replace("name: leapfrog", "name: \ud800")}, "mission")):
        r = client.post("/api/plan", content=json.dumps(body), headers={"content-type": "application/json"})
        assert r.status_code == 400 and r.json()["field"] == field, r.text


@pytest.mark.parametrize(
    ("raw", "words"),
    [
        (b'{"example": ', "malformed JSON"),
        (b"\xff\xfe", "malformed JSON"),
        (b'{"mission": ' + b"[" * 5000 + b"]" * 5000 + b"}", "nested too deeply"),
        (b'{"seed": ' + b"9" * 5000 + b"}", "more than 4300 digits"),
    ],
)
def test_a_malformed_json_body_is_the_documented_422_naming_body(client: TestClient, raw: bytes, words: str) -> None:
    r = client.post("/api/solve", content=raw, headers={"content-type": "application/json"})
    assert r.status_code == 422 and r.json()["field"] == "body" and words in r.json()["error"], r.text


@pytest.mark.parametrize(
    ("name", "words"),
    [("complex_key.yaml", "a key must be a plain value"), ("deep_nesting.yaml", "nested more than"), ("long_integer.yaml", "digits")],
)
def test_a_mission_text_the_parser_trips_over_is_a_400_naming_mission(client: TestClient, name: str, words: str) -> None:
    r = client.post("/api/solve", json={"mission": (DATA / "web" / name).read_text()})
    assert r.status_code == 400 and r.json()["field"] == "mission" and words in r.json()["error"], r.text


def test_a_solve_past_its_budget_is_stopped_and_the_worker_replaced(client: TestClient, monkeypatch) -> None:
    monkeypatch.setattr(budget, "GRACE_S", -1.999)  # a budget of 1 ms for a 2 s time limit: no solve fits
    started = time.monotonic()
    r = client.post("/api/solve", json={"example": "tidy_house.yaml", "solver": "cpsat", "time_limit": 2})
    assert r.status_code == 504 and r.json()["field"] == "time_limit", r.text
    assert time.monotonic() - started < 5
    assert not budget._busy  # the worker that ran over was killed, not left running
    monkeypatch.setattr(budget, "GRACE_S", 10.0)
    assert client.post("/api/solve", json={"example": "leapfrog.yaml", "solver": "greedy"}).status_code == 200


def test_shutdown_stops_a_solve_in_flight(tmp_path: Path) -> None:
    import threading

    app = create_app(out_dir=tmp_path)
    answers: list[int] = []
    with TestClient(app, raise_server_exceptions=False) as c:
        worker = threading.Thread(target=lambda: answers.append(
            c.post("/api/solve", json={"example": "tidy_house.yaml", "solver": "cpsat", "time_limit": 30}).status_code))
        worker.start()
        deadline = time.monotonic() + 10
        while not budget._busy and time.monotonic() < deadline:
            time.sleep(0.02)
        started = time.monotonic()
        budget.kill_all()  # what the app's shutdown does first
        worker.join(10)
    assert not worker.is_alive() and time.monotonic() - started < 5
    assert answers and answers[0] >= 400


def test_query_token_is_the_same_on_every_route(tmp_path: Path) -> None:
    with TestClient(create_app(token="s3cret", out_dir=tmp_path)) as c:
        for path in ("/", "/api/examples", "/static/app.js", "/docs", "/api/runs"):
            r = c.get(path + "?token=s3cret&x=1", follow_redirects=False)
            assert r.status_code == 303, path
            assert r.headers["location"] == path + "?x=1"  # the token leaves the URL
            assert "HttpOnly" in r.headers["set-cookie"]
            c.cookies.clear()
            assert c.get(path + "?token=wrong", follow_redirects=False).status_code == 401, path
        assert c.post("/api/solve?token=s3cret", json={"example": "leapfrog.yaml"}).status_code == 401

    from fleet.web.security import Guard

    sent: list[dict] = []

    async def receive() -> dict:
        return {"type": "http.request", "body": b""}

    async def send(message: dict) -> None:
        sent.append(message)

    import asyncio

    scope = {"type": "http", "method": "GET", "path": "//evil.example/x", "query_string": b"token=s3cret", "headers": []}
    asyncio.run(Guard(lambda *a: None, token="s3cret")(scope, receive, send))  # type: ignore[arg-type]
    location = dict(sent[0]["headers"])[b"location"]
    assert location == b"/evil.example/x"  # a path on this server, never `//host`
