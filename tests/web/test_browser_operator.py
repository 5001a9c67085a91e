"""The console as an operator uses it, in a real browser: plan, run, a robot goes offline, the
replan, stop, history (open, replay, compare) and export; then accessibility and the network."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import tests.web.test_browser as _shared
from fleet.model import mission_from_dict
from fleet.web.console import Console

# The real-browser fixtures (uvicorn on loopback, Debian's Chromium) and skip marks of test_browser.
browser, page, server, pytestmark = _shared.browser, _shared.page, _shared.server, _shared.pytestmark
plan_example, check_screenshot, only_loopback = _shared.plan_example, _shared.check_screenshot, _shared.only_loopback

ROBOT_XY = "() => Object.fromEntries([...document.querySelectorAll('#map-robots g.robot')].map(g => [g.dataset.robot, [g.dataset.x, g.dataset.y]]))"


def robot_state(page: Any, robot: str) -> str:
    return page.get_attribute(f"#robots tr[data-robot={robot}] td.state", "data-state")


def dom_task_states(page: Any) -> dict[str, str]:
    return dict(zip(page.locator("#tasks tbody tr").evaluate_all("rs => rs.map(r => r.dataset.task)"),
                    page.locator("#tasks tbody td.state").all_text_contents(), strict=True))


def api(page: Any, server: str, path: str) -> Any:
    resp = page.request.get(server + path)
    assert resp.ok, (path, resp.status)
    return resp


def test_plan_run_offline_replan_stop_history_export(page: Any, server: str, tmp_path: Path) -> None:
    plan_example(page, server, "tidy_house.yaml")
    page.fill("#speed", "25")
    assert page.inner_text("#inject").startswith("Add to the next run")
    page.click("#run")
    page.wait_for_function("() => document.getElementById('run-status').textContent.includes('running')")
    rid = page.evaluate("S.run.run_id")
    # Positions change during the run.
    page.wait_for_function("() => document.querySelectorAll('#robots td.state[data-state=travelling]').length > 0")
    # A skill failure on a task that is not running says when it will strike.
    queued = "stow_plates"  # waits for both washes: far from starting
    assert dom_task_states(page)[queued] == "queued"
    page.select_option("#d-kind", "skill_failure")
    page.select_option("#d-robot", "stretch")
    page.select_option("#d-task", queued)
    page.click("#inject")
    page.wait_for_function("() => document.getElementById('d-feedback').textContent.includes('is not running')")
    # The robots keep moving after the refused injection (waited for, not slept: a loaded machine is slow).
    first = page.evaluate(ROBOT_XY)
    page.wait_for_function(f"(first) => JSON.stringify(({ROBOT_XY})()) !== JSON.stringify(first)", arg=first, timeout=15000)
    # Take spot_arm offline: the panel shows it within a second of the event reaching the page.
    page.evaluate("""() => {
        window.__offline = {};
        S.source.addEventListener('message', (m) => { const e = JSON.parse(m.data);
            if (e.kind === 'robot_offline') { window.__offline.event = performance.now(); } });
        new MutationObserver(() => {
            const c = document.querySelector('#robots tr[data-robot=spot_arm] td.state');
            if (c && c.dataset.state === 'offline' && !window.__offline.shown) { window.__offline.shown = performance.now(); }
        }).observe(document.querySelector('#robots tbody'), {childList: true, subtree: true});
    }""")
    page.select_option("#d-kind", "robot_offline")
    page.select_option("#d-robot", "spot_arm")
    page.fill("#d-duration", "40")
    clicked = page.evaluate("performance.now()")
    page.click("#inject")
    page.wait_for_function("() => window.__offline.shown", timeout=3000)
    marks = page.evaluate("window.__offline")
    assert marks["shown"] - marks["event"] < 1000 and marks["shown"] - clicked < 1500, (marks, clicked)
    assert page.get_attribute("#map-robots g[data-robot=spot_arm]", "data-state") == "offline"
    # The replan diff lists the tasks moved to other robots (the replanner's own list).
    page.wait_for_function("() => S.view.replans.some(r => r.trigger === 'robot_offline')")
    state = api(page, server, f"/api/runs/{rid}/state").json()
    rp = next(r for r in state["replans"] if r["trigger"] == "robot_offline")
    assert rp["moved"], rp  # spot_arm's pick-and-place work goes to stretch
    item = f"#replans li[data-seq='{rp['seq']}']"
    page.click(f"{item} summary")
    shown = set(page.locator(f"{item} tr.moved").evaluate_all("rs => rs.map(r => r.dataset.task)"))
    assert shown == set(rp["moved"])
    page.wait_for_selector(f"{item} .chart .main-svg")  # the before/after Gantt
    # A past At is applied now, and the form says so; a skill failure on a task not running gets feedback.
    page.select_option("#d-kind", "delay")
    page.select_option("#d-robot", "stretch")
    page.fill("#d-duration", "3")
    page.fill("#d-at", "1")
    page.click("#inject")
    page.wait_for_function("() => document.getElementById('d-feedback').textContent.includes('applied now')")
    # Stop mid-run: the same words on the page and in the JSON; running work is drawn, not lost.
    page.wait_for_function("() => [...document.querySelectorAll('#tasks td.state')].filter(c => c.textContent === 'done').length >= 4",
                           timeout=30_000)
    page.click("#stop")
    page.wait_for_function("() => document.getElementById('run-status').textContent.includes('stopped')", timeout=20_000)
    info = api(page, server, f"/api/runs/{rid}").json()
    assert info["status"] == "stopped" and info["status_text"] in page.inner_text("#run-status")
    # The task list states match the event log.
    events = api(page, server, f"/api/runs/{rid}/export/events.json").json()
    folded = Console.fold(mission_from_dict(info["mission_doc"]), events)
    assert dom_task_states(page) == {t: folded.task_state(t) for t in folded.world.tasks}
    assert {"done"} < set(dom_task_states(page).values())  # stopped part-way: not everything done
    shot = tmp_path / "console-stopped.png"
    page.screenshot(path=str(shot), full_page=True)
    check_screenshot(shot)
    # After the run, a disturbance is not injected silently: it goes to the next run's scenario, visibly.
    assert "has ended" in page.inner_text("#d-mode") and page.inner_text("#inject").startswith("Add to the next run")
    page.click("#inject")
    assert "delay stretch" in page.inner_text("#scenario")
    # Export: events and tasks as CSV and JSON, the chart as PNG and SVG, the map as SVG.
    csv_text = api(page, server, f"/api/runs/{rid}/export/events.csv").text()
    assert csv_text.splitlines()[0] == "seq,t,kind,robot,task,data" and len(csv_text.splitlines()) == len(events) + 1
    tasks = api(page, server, f"/api/runs/{rid}/export/tasks.json").json()
    assert {t["id"]: t["state"] for t in tasks} == dom_task_states(page)
    for button, suffix in (("#gantt-png", ".png"), ("#gantt-svg", ".svg"), ("#map-svg", ".svg")):
        with page.expect_download() as dl:
            page.click(button)
        path = tmp_path / ("x" + suffix)
        dl.value.save_as(path)
        head = path.read_bytes()[:200]
        assert (head[:8] == b"\x89PNG\r\n\x1a\n") if suffix == ".png" else (b"<svg" in head), (button, head[:40])
    # A second run, as fast as possible, for the history.
    page.fill("#speed", "")
    page.click("#run")
    page.wait_for_function("() => document.getElementById('run-status').textContent.includes('finished')", timeout=40_000)
    rid2 = page.evaluate("S.run.run_id")
    # History: both runs, open one, replay one (events arrive paced), compare the two.
    page.click("#history-refresh")
    page.wait_for_selector(f"#history-table tr[data-run='{rid}']")
    assert "stopped" in page.inner_text(f"#history-table tr[data-run='{rid}']")
    page.fill("#replay-speed", "60")
    page.click(f"#history-table tr[data-run='{rid2}'] button:has-text('replay')")
    page.wait_for_function(f"() => document.getElementById('ops-what').textContent.includes('replay') && S.run.run_id === '{rid2}'")
    page.wait_for_function("() => document.querySelectorAll('#events li').length > 5")
    count = page.locator("#events li").count()
    xy = page.evaluate(ROBOT_XY)
    # paced, moving: more events and new positions arrive after the first ones
    page.wait_for_function(f"([count, xy]) => document.querySelectorAll('#events li').length > count"
                           f" && JSON.stringify(({ROBOT_XY})()) !== JSON.stringify(xy)", arg=[count, xy], timeout=15000)
    page.check(f"#history-table tr[data-run='{rid}'] input.pick")
    page.check(f"#history-table tr[data-run='{rid2}'] input.pick")
    page.click("#history-refresh")  # a refresh (also when a replay ends) keeps the ticks
    page.wait_for_function("() => document.querySelectorAll('#history-table input.pick:checked').length === 2")
    page.click("#compare")
    page.wait_for_selector("#compare-b .main-svg")
    table = page.inner_text("#compare-table")
    assert rid in table and rid2 in table and "stopped" in table and "finished" in table
    # The run's URL opens it from the store.
    page.goto(server + f"/#run={rid}")
    page.reload()
    page.wait_for_function(f"() => S.run && S.run.run_id === '{rid}' && S.view.over")
    assert "stopped" in page.inner_text("#run-status")
    only_loopback(page.requests)
    assert page.problems == []


def test_keyboard_and_labels(page: Any, server: str) -> None:
    from axe_playwright_python.sync_playwright import Axe

    _shared.wait_ready(page, server)
    page.check("#mode-mission")
    page.select_option("#example", "cross_modal_pois.yaml")
    page.select_option("#solver", "greedy")
    page.focus("#solver")
    page.keyboard.press("Tab")  # time limit
    page.keyboard.press("Tab")  # Plan
    assert page.evaluate("document.activeElement.id") == "plan"
    page.keyboard.press("Enter")
    page.wait_for_selector("#plan-out:not([hidden])")
    page.wait_for_selector("#gantt .main-svg")
    # Sorting the task list by keyboard.
    page.focus("#tasks th[data-key=eta] button")
    page.keyboard.press("Enter")
    assert page.get_attribute("#tasks th[data-key=eta]", "aria-sort") == "ascending"
    etas = [float(x.strip("≈ ")) for x in page.locator("#tasks tbody td:nth-child(6)").all_text_contents()]
    assert etas == sorted(etas)
    # Every control has a name; axe finds no violation of the rules that matter here.
    unnamed = page.evaluate("""() => [...document.querySelectorAll('input, select, textarea, button')]
        .filter(e => !e.closest('[hidden]'))
        .filter(e => !(e.labels && e.labels.length) && !e.getAttribute('aria-label') && !e.textContent.trim())
        .map(e => e.id || e.outerHTML.slice(0, 60))""")
    assert unnamed == []
    results = Axe().run(page, options={"runOnly": {"type": "tag", "values": ["wcag2a", "wcag2aa"]},
                                       "rules": {"color-contrast": {"enabled": False}}})
    violations = [(v["id"], [n["target"] for n in v["nodes"]][:3]) for v in results.response["violations"]
                  if not all(".js-plotly-plot" in json.dumps(n["target"]) or "plotly" in json.dumps(n["target"])
                             for n in v["nodes"])]
    assert violations == []
    assert page.problems == []


def test_fitness_labels_are_readable_and_the_disturbance_form_fits_each_kind(page: Any, server: str) -> None:
    plan_example(page, server, "tidy_house.yaml")
    for th in page.locator("#fitness th.robot").all():
        box = th.bounding_box()
        assert box["width"] > box["height"], (th.inner_text(), box)  # on one line, not a column of letters
    for th in page.locator("#fitness th.task").all():
        box = th.bounding_box()
        assert box["height"] > box["width"], (th.inner_text(), box)  # the id reads upwards, whole
    enabled = {}
    for kind in ("delay", "robot_offline", "robot_online", "skill_failure"):
        page.select_option("#d-kind", kind)
        enabled[kind] = [f for f in ("d-task", "d-factor", "d-duration") if page.locator(f"#{f}").is_enabled()]
    assert enabled == {"delay": ["d-factor", "d-duration"], "robot_offline": ["d-duration"], "robot_online": [],
                       "skill_failure": ["d-task"]}
    assert page.problems == []


def test_a_new_plan_clears_the_previous_run(page: Any, server: str) -> None:
    plan_example(page, server, "leapfrog.yaml")
    page.fill("#speed", "")
    page.click("#run")
    page.wait_for_function("() => document.getElementById('run-status').textContent.includes('finished')", timeout=40_000)
    assert page.locator("#events li").count() > 3
    page.select_option("#example", "cross_modal_pois.yaml")
    page.click("#plan")
    page.wait_for_function("() => document.getElementById('ops-what').textContent.includes('not run yet')")
    assert page.locator("#events li").count() == 0 and page.locator("#replans li").count() == 0
    assert page.inner_text("#run-status") == ""
    assert set(page.locator("#tasks tbody td.state").all_text_contents()) == {"queued"}
    assert page.is_enabled("#run")
    assert page.problems == []
