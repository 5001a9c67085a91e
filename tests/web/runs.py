"""Waiting for a dashboard run through the API, for the web and robots tests."""

from __future__ import annotations

import time
from typing import Any

from fastapi.testclient import TestClient


def run_ended(client: TestClient, rid: str, timeout: float = 30.0, poll: float = 0.05) -> dict[str, Any]:
    """The run's info once its status is no longer `running`; AssertionError after `timeout` s."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        info = client.get(f"/api/runs/{rid}").json()
        if info["status"] != "running":
            return info
        time.sleep(poll)
    raise AssertionError(f"run {rid} did not end")
