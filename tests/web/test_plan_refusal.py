"""POST /api/plan refuses a partial reading by default: the error carries the understood tasks,
the unread spans with their places in the instruction and phrasings the parser reads;
allow_partial plans what was understood and the verify label says so."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from fleet.web import create_app

TEXT = "Visually and thermally characterize both POIs. Keep the robots from doubling up, ok?"


@pytest.fixture
def client(tmp_path: Path) -> Iterator[TestClient]:
    with TestClient(create_app(out_dir=tmp_path)) as c:
        yield c


def test_a_partial_reading_is_a_structured_error(client: TestClient) -> None:
    resp = client.post("/api/plan", json={"example": "cross_modal_pois.yaml", "instruction": TEXT})
    assert resp.status_code == 400
    body = resp.json()
    assert body["field"] == "instruction" and body["error"].startswith("instruction: not understood: ")
    refusal = body["refusal"]
    assert [t["id"] for t in refusal["understood"]] == ["visual_poi_1", "thermal_poi_1", "visual_poi_2", "thermal_poi_2"]
    assert refusal["unread"]
    for span in refusal["unread"]:
        assert TEXT[span["start"]:span["end"]] == span["text"] and span["why"]
    assert refusal["marked"].count("[[") == len(refusal["unread"])
    assert refusal["suggestions"] == ["Only one robot at a point of interest at a time."]


def test_allow_partial_plans_and_the_label_says_against_what(client: TestClient) -> None:
    resp = client.post("/api/plan", json={"example": "cross_modal_pois.yaml", "instruction": TEXT, "allow_partial": True})
    assert resp.status_code == 200, resp.text
    body = resp.json()
    assert body["verify"]["ok"] and body["verify"]["scope"] == "understood"
    assert body["verify"]["label"].startswith("verified against what was understood only; not understood: ")
    full = client.post("/api/plan", json={"example": "cross_modal_pois.yaml",
                                          "instruction": "Visually and thermally characterize both points of interest. "
                                                         "Only one robot may analyze a point of interest at a time."}).json()
    assert full["verify"]["label"] == "verified" and full["verify"]["scope"] == "instruction"
    assert len(full["mission"]["tasks"]) == 4
