"""`fleet serve --transport`: a run started from the dashboard commands VDA 5050 vehicle processes,
and the console's robot rows carry what the vehicles report (connection, last node, action)."""

from __future__ import annotations

from collections import Counter

from fastapi.testclient import TestClient

from fleet.cli import main
from fleet.model import load_mission
from fleet.web import create_app
from tests.conftest import EXAMPLES
from tests.robots.conftest import SPEED, VehicleProcess, finished, needs_mosquitto
from tests.web.runs import run_ended

CROSS = EXAMPLES / "cross_modal_pois.yaml"
pytestmark = needs_mosquitto


def test_a_dashboard_run_commands_the_vehicles(broker, vehicles, tmp_path) -> None:
    for rid in ("spot_ir", "spot_rgb"):
        vehicles.append(VehicleProcess(broker.url, CROSS, rid))
    for v in vehicles:
        assert v.wait_for(lambda x: x.get("event") == "connected"), f"vehicle {v.robot} did not connect"
    transport = {"url": broker.url, "manufacturer": "fleet", "vda_version": "2.1.0"}
    with TestClient(create_app(out_dir=tmp_path, transport=transport)) as client:
        run = client.post("/api/runs", json={"example": "cross_modal_pois.yaml", "solver": "greedy", "speed": SPEED})
        assert run.status_code == 202, run.text
        info = run_ended(client, run.json()["run_id"], timeout=240.0, poll=0.2)
        assert info["status"] == "finished", info
        robots = client.get(f"/api/runs/{run.json()['run_id']}/state").json()["robots"]
    # the work was done by the vehicle processes, each task once
    assert Counter(t for v in vehicles for t in finished(v.lines)) == Counter(t.id for t in load_mission(CROSS).tasks)
    for rid in ("spot_ir", "spot_rgb"):
        assert robots[rid]["transport"]["connection"] == "ONLINE", robots[rid]


def test_serve_refuses_a_bad_transport(capsys) -> None:
    assert main(["serve", "--transport", "http://nowhere", "--port", "0"]) == 2
    assert "transport" in capsys.readouterr().err
    assert main(["serve", "--transport", "mqtt://127.0.0.1:1883", "--vda-version", "1.1", "--port", "0"]) == 2
