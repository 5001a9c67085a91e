// fleet console. Everything that comes from a mission, an instruction or an LLM reply is put on the
// page with textContent (never as markup); plotly gets escaped labels (esc below).
// The server folds a run's events into rows (robots, tasks, bars, replans; fleet/web/console.py) and
// streams them as SSE `state` messages beside the raw events; this page only merges and draws them.
"use strict";

const SVGNS = "http://www.w3.org/2000/svg";
const STATE_WORDS = ["queued", "released", "running", "done", "failed", "retried", "impossible"];
const GREY = "#9e9e9e";

const S = {
  examples: null, uploads: {}, plan: null, colors: {}, mission: null, map: null,
  run: null, source: null, pending: [], lastRunOver: false,
  view: null, dirty: false, sort: { key: null, dir: 1 }, awaiting: [],
};

const $ = (id) => document.getElementById(id);

function el(tag, text, cls) {
  const node = document.createElement(tag);
  if (text !== undefined && text !== null) { node.textContent = String(text); }
  if (cls) { node.className = cls; }
  return node;
}

function svg(tag, attrs, text) {
  const node = document.createElementNS(SVGNS, tag);
  Object.keys(attrs || {}).forEach((k) => node.setAttribute(k, String(attrs[k])));
  if (text !== undefined) { node.textContent = String(text); }
  return node;
}

function clear(node) { while (node.firstChild) { node.removeChild(node.firstChild); } }

// Plotly renders some strings as HTML: escape ids before they reach a chart.
function esc(text) {
  return String(text).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
}

function fmt(x, digits) {
  return (x === null || x === undefined || Number.isNaN(Number(x))) ? "–" : Number(x).toFixed(digits === undefined ? 1 : digits);
}

function setStatus(text, isError) {
  const s = $("status");
  s.textContent = text || "";
  s.className = isError ? "error" : "";
}

class ApiError extends Error {
  constructor(message, status, body) { super(message); this.status = status; this.body = body || {}; }
}

async function api(method, path, body) {
  const opts = { method: method, headers: {}, credentials: "same-origin" };
  if (body !== undefined) {
    opts.headers["Content-Type"] = "application/json";
    opts.body = JSON.stringify(body);
  }
  const resp = await fetch(path, opts);
  let data = null;
  try { data = await resp.json(); } catch (e) { data = null; }
  if (!resp.ok) {
    throw new ApiError((data && data.error) || (resp.status + " " + resp.statusText), resp.status, data);
  }
  return data;
}

function option(select, value, label) {
  const o = el("option", label === undefined ? value : label);
  o.value = value;
  select.appendChild(o);
  return o;
}

function colorOf(robot) { return S.colors[robot] || "#555555"; }

function legend(node, robots) {
  clear(node);
  robots.forEach((r) => {
    const li = el("li");
    const sw = el("span", "", "swatch");
    sw.style.background = colorOf(r);
    li.appendChild(sw);
    li.appendChild(document.createTextNode(r));
    node.appendChild(li);
  });
}

// -- set-up -----------------------------------------------------------------------------------------
async function init() {
  wire();
  try {
    const data = await api("GET", "/api/examples");
    S.examples = data;
    const team = $("team");
    data.teams.forEach((t) => option(team, t.name, t.name + " — " + t.robots.map((r) => r.id).join(", ")));
    const world = $("world");
    option(world, "", "no world");
    data.worlds.forEach((w) => option(world, w.name, w.name + " — " + w.rooms.length + " rooms"));
    const ex = $("example");
    data.examples.forEach((e) => option(ex, e.name, e.name + " — " + e.robots.length + " robots, " + e.tasks + " tasks"));
    data.solvers.forEach((s) => option($("solver"), s));
    if (data.teams.find((t) => t.name === "teams/cross_modal.yaml")) { team.value = "teams/cross_modal.yaml"; }
    if (data.examples.find((e) => e.name === "cross_modal_pois.yaml")) { ex.value = "cross_modal_pois.yaml"; }
    fillSuggestions();
    setStatus("ready");
  } catch (err) {
    setStatus("could not load the examples: " + err.message, true);
  }
  STATE_WORDS.forEach((w) => option($("task-filter"), w));
  syncMode();
  syncDisturbanceForm();
  refreshHistory();
  await route();
  window.addEventListener("hashchange", route);
  requestAnimationFrame(frame);
  setInterval(() => { if (S.dirty) { S.dirty = false; render(); } }, 250);
}

function wire() {
  document.querySelectorAll("input[name=mode]").forEach((r) => r.addEventListener("change", syncMode));
  $("team").addEventListener("change", () => { dropUpload("team"); fillSuggestions(); });
  $("world").addEventListener("change", () => dropUpload("world"));
  $("example").addEventListener("change", () => dropUpload("mission"));
  ["team", "world", "mission"].forEach((k) => $(k + "-file").addEventListener("change", (ev) => onUpload(k, ev)));
  $("suggestion").addEventListener("change", () => {
    const v = $("suggestion").value;
    if (!v) { return; }
    const s = JSON.parse(v);
    $("instruction").value = s.instruction;
    if (s.world) { $("world").value = s.world; dropUpload("world"); }
  });
  $("plan").addEventListener("click", onPlan);
  $("run").addEventListener("click", onRun);
  $("stop").addEventListener("click", onStop);
  $("inject").addEventListener("click", onInject);
  $("d-kind").addEventListener("change", syncDisturbanceForm);
  $("task-filter").addEventListener("change", renderTasks);
  $("task-search").addEventListener("input", renderTasks);
  document.querySelectorAll("#tasks th[data-key] button").forEach((b) => b.addEventListener("click", () => {
    const key = b.parentElement.dataset.key;
    S.sort = { key: key, dir: S.sort.key === key ? -S.sort.dir : 1 };
    renderTasks();
  }));
  $("history-refresh").addEventListener("click", refreshHistory);
  $("compare").addEventListener("click", onCompare);
  $("gantt-png").addEventListener("click", () => downloadChart($("gantt"), "png"));
  $("gantt-svg").addEventListener("click", () => downloadChart($("gantt"), "svg"));
  $("map-svg").addEventListener("click", () => downloadMap("svg"));
  $("map-png").addEventListener("click", () => downloadMap("png"));
}

function syncMode() {
  const mission = $("mode-mission").checked;
  $("instruction-fields").hidden = mission;
  $("mission-fields").hidden = !mission;
}

function fillSuggestions() {
  const sel = $("suggestion");
  clear(sel);
  option(sel, "", "(choose one to fill in the instruction)");
  const team = S.examples && S.examples.teams.find((t) => t.name === $("team").value);
  (team ? team.suggestions : []).forEach((s) => {
    option(sel, JSON.stringify(s), s.instruction + (s.world ? "  [world " + s.world + "]" : ""));
  });
}

function dropUpload(kind) {
  delete S.uploads[kind];
  $(kind + "-file").value = "";
}

function onUpload(kind, ev) {
  const file = ev.target.files && ev.target.files[0];
  if (!file) { delete S.uploads[kind]; return; }
  const reader = new FileReader();
  reader.onload = () => { S.uploads[kind] = { name: file.name, text: String(reader.result) }; };
  reader.readAsText(file);
}

// -- routes: a URL per plan and per run ---------------------------------------------------------------
async function route() {
  const m = /^#(plan|run)=([0-9a-f]{12})$/.exec(location.hash);
  if (!m) { return; }
  if (m[1] === "plan" && (!S.plan || S.plan.plan_id !== m[2])) {
    try { showPlan(await api("GET", "/api/plans/" + m[2])); } catch (err) { setStatus(err.message, true); }
  } else if (m[1] === "run" && (!S.run || S.run.run_id !== m[2])) {
    await openRun(m[2], {});
  }
}

// -- plan -----------------------------------------------------------------------------------------------
const FIELD_SLOTS = [
  [/^instruction/, "instruction"], [/^(team|team_example)(\.|$)/, "team"], [/^(world|world_example)(\.|$)/, "world"],
  [/^(mission|example)(\.|$)/, "example"], [/^(solver|time_limit|seed)$/, "solver"],
];
const SLOT_INPUT = { instruction: "instruction", team: "team", world: "world", example: "example", solver: "solver" };

function clearFieldErrors() {
  ["instruction", "team", "world", "example", "solver", "plan"].forEach((k) => { clear($(k + "-error")); });
  Object.values(SLOT_INPUT).forEach((id) => $(id).removeAttribute("aria-invalid"));
}

function showFieldError(err) {
  const field = (err.body && err.body.field) || "";
  const hit = FIELD_SLOTS.find((p) => p[0].test(field));
  const slot = hit ? hit[1] : "plan";
  const box = $(slot + "-error");
  clear(box);
  box.appendChild(el("span", err.message));
  const b = err.body || {};
  // What an instruction's reading left over (today's 422 and the parser's structured refusal alike).
  const unread = b.unparsed || b.unread || b.not_understood;
  if (unread && unread.length) {
    box.appendChild(el("span", " Not understood: " + [].concat(unread).map((u) => typeof u === "string" ? "“" + u + "”" : JSON.stringify(u)).join("; ") + "."));
  }
  const understood = b.understood || b.tasks;
  if (understood && understood.length) {
    box.appendChild(el("span", " Understood: " + [].concat(understood).map((u) => typeof u === "string" ? u : (u.id || u.description || JSON.stringify(u))).join(", ") + "."));
  }
  const suggestion = b.suggestion || b.suggested || b.suggested_phrasing;
  if (suggestion) { box.appendChild(el("span", " Try: “" + suggestion + "”.")); }
  if (b.world_hint) { box.appendChild(el("span", " " + b.world_hint + ".", "hint")); }
  if (b.warnings && b.warnings.length) { box.appendChild(el("span", " (" + b.warnings.join("; ") + ")", "muted")); }
  if (SLOT_INPUT[slot]) {
    const input = $(SLOT_INPUT[slot]);
    input.setAttribute("aria-invalid", "true");
    input.focus();
  }
}

function planBody() {
  const body = { solver: $("solver").value || "auto" };
  const limit = $("time-limit").value.trim();
  if (limit !== "") { body.time_limit = Number(limit); }
  if ($("mode-mission").checked) {
    if (S.uploads.mission) { body.mission = S.uploads.mission.text; } else { body.example = $("example").value; }
    return body;
  }
  body.instruction = $("instruction").value;
  if (S.uploads.team) { body.team = S.uploads.team.text; } else { body.team_example = $("team").value; }
  if (S.uploads.world) { body.world = S.uploads.world.text; } else if ($("world").value) { body.world_example = $("world").value; }
  return body;
}

function clearPlan() {
  // The inputs changed or failed: nothing of the previous plan may stay on screen as if it held.
  S.plan = null;
  $("plan-out").hidden = true;
  if (!S.run || S.run.status !== "running") { $("ops").hidden = true; }
  clear($("warnings"));
}

async function onPlan() {
  clearFieldErrors();
  $("plan").disabled = true;
  setStatus("planning…");
  try {
    const plan = await api("POST", "/api/plan", planBody());
    showPlan(plan);
    setStatus("planned: " + plan.status_line);
  } catch (err) {
    clearPlan();
    showFieldError(err);
    setStatus("not planned: " + err.message, true);
  } finally {
    $("plan").disabled = false;
  }
}

function showPlan(plan) {
  closeStream();
  S.plan = plan;
  S.run = null;
  S.mission = plan.mission;
  S.colors = plan.robot_colors || {};
  S.map = plan.map;
  if (location.hash !== "#plan=" + plan.plan_id) { history.replaceState(null, "", "#plan=" + plan.plan_id); }
  $("plan-out").hidden = false;
  const s = plan.schedule;
  const verified = plan.verify && plan.verify.ok ? "verified" : "NOT verified";
  $("summary").textContent = plan.mission.name + ": " + plan.mission.robots.length + " robots, " +
    plan.mission.tasks.length + " tasks · " + s.solver + " · " + plan.status_line + " · " + verified;
  $("plan-message").textContent = s.message || "";
  $("objective").textContent = plan.objective_terms ? "objective = " + plan.objective_terms.text : "";
  $("plan-link").href = plan.urls.page;
  links($("plan-exports"), [["schedule.json", plan.urls["schedule.json"]], ["schedule.csv", plan.urls["schedule.csv"]],
    ["plan.json", plan.urls["plan.json"]], ["task_graph.svg", plan.artifacts["task_graph.svg"]],
    ["gantt.png", plan.artifacts["gantt.png"]], ["fitness.png", plan.artifacts["fitness.png"]]]);
  const warn = $("warnings");
  clear(warn);
  (plan.warnings || []).forEach((w) => warn.appendChild(el("li", w)));
  (plan.unparsed || []).forEach((u) => warn.appendChild(el("li", "not understood: “" + u + "”")));
  if (plan.world_hint) { warn.appendChild(el("li", plan.world_hint, "hint")); }
  const graph = plan.artifacts["task_graph.svg"];
  if (graph) { $("taskgraph").src = graph; }
  const robots = plan.mission.robots.map((r) => r.id);
  legend($("graph-legend"), robots);
  renderFitness(plan);
  renderAssignments(plan);
  S.pending = [];
  resetView(plan.mission, planRows(plan));
  $("ops").hidden = false;
  $("ops-what").textContent = "— plan " + plan.plan_id + " (not run yet)";
  $("run").disabled = false;
  $("stop").disabled = true;
  $("run-status").textContent = "";
  $("run-links").hidden = true;
  S.lastRunOver = false;
  syncDisturbanceForm();
  renderScenario();
}

function links(node, pairs) {
  clear(node);
  pairs.filter((p) => p[1]).forEach((p, i) => {
    if (i) { node.appendChild(document.createTextNode(" · ")); }
    const a = el("a", p[0]);
    a.href = p[1];
    a.setAttribute("download", "");
    node.appendChild(a);
  });
}

function renderFitness(plan) {
  const f = plan.fitness;
  const table = $("fitness");
  clear(table);
  const assigned = {};
  Object.keys(plan.assignments || {}).forEach((t) => plan.assignments[t].robots.forEach((r) => { assigned[r + "\u0000" + t] = true; }));
  const head = el("tr");
  head.appendChild(el("th", "robot \\ task", "corner"));
  f.tasks.forEach((t) => { const th = el("th", t, "task"); th.scope = "col"; head.appendChild(th); });
  table.appendChild(head);
  f.robots.forEach((r, i) => {
    const tr = el("tr");
    const th = el("th", r, "robot");
    th.scope = "row";
    tr.appendChild(th);
    f.matrix[i].forEach((v, j) => {
      const td = v === null ? el("td", "×", "infeasible") : el("td", fmt(v, 2));
      if (v === null) { td.title = r + " cannot do " + f.tasks[j]; }
      if (assigned[r + "\u0000" + f.tasks[j]]) { td.classList.add("assigned"); td.title = r + " does " + f.tasks[j]; }
      tr.appendChild(td);
    });
    table.appendChild(tr);
  });
}

function renderAssignments(plan) {
  const body = $("assignments").tBodies[0];
  clear(body);
  const notes = plan.assignments || {};
  (plan.schedule.assignments || []).forEach((a) => {
    const tr = el("tr");
    tr.dataset.task = a.task;
    tr.appendChild(el("td", a.task));
    tr.appendChild(robotCell(a.robot));
    tr.appendChild(el("td", fmt(a.start)));
    tr.appendChild(el("td", fmt(a.end)));
    const n = notes[a.task];
    tr.appendChild(el("td", n && n.fitness[a.robot] !== undefined ? fmt(n.fitness[a.robot], 2) : "×"));
    tr.appendChild(el("td", n ? n.note : ""));
    body.appendChild(tr);
  });
}

function robotCell(robot) {
  const td = el("td");
  [].concat(robot || []).forEach((r, i) => {
    if (i) { td.appendChild(document.createTextNode(", ")); }
    const sw = el("span", "", "swatch");
    sw.style.background = colorOf(r);
    td.appendChild(sw);
    td.appendChild(document.createTextNode(r));
  });
  return td;
}

// -- the console's view of a run (or of a plan not yet run) --------------------------------------------
function planRows(plan) {
  const tasks = {};
  const by = {};
  (plan.schedule.assignments || []).forEach((a) => { (by[a.task] = by[a.task] || []).push(a); });
  plan.mission.tasks.forEach((t) => {
    const as = by[t.id] || [];
    const planned = as.length ? { robots: as.map((a) => a.robot), start: as[0].start, end: as[0].end } : null;
    tasks[t.id] = { id: t.id, state: "queued", robots: planned ? planned.robots : [], attempt: 0, start: null, end: null,
      eta: planned ? planned.end : null, location: t.location || null, uses: t.uses || [], planned: planned, reason: "" };
  });
  const robots = {};
  plan.mission.robots.forEach((r) => {
    const xy = r.start && plan.map.locations[r.start];
    robots[r.id] = { id: r.id, state: "idle", task: null, attempt: null, location: r.start || null, xy: xy || null,
      motion: null, errors: 0, last_error: null };
  });
  return { tasks: tasks, robots: robots };
}

function resetView(mission, rows) {
  S.view = { t: 0, wall: performance.now(), rate: 0, robots: rows.robots, tasks: rows.tasks, bars: {}, replans: [],
    resources: {}, notes: (S.plan && S.plan.assignments) || {}, over: false };
  S.mission = mission;
  clear($("events"));
  clear($("replans"));
  clear($("pois"));
  legend($("legend"), mission.robots.map((r) => r.id));
  fillDisturbanceForm(mission);
  drawMapBase();
  render();
}

function merge(delta) {
  const v = S.view;
  if (!v) { return; }
  if (delta.t !== undefined && delta.t !== null) { v.t = Math.max(v.t, delta.t); v.wall = performance.now(); }
  Object.keys(delta.robots || {}).forEach((r) => { v.robots[r] = delta.robots[r]; });
  Object.keys(delta.tasks || {}).forEach((t) => {
    const row = delta.tasks[t];
    v.tasks[t] = row;
    if (!S.mission.tasks.find((x) => x.id === t)) { S.mission.tasks.push({ id: t, location: row.location, uses: row.uses }); fillTaskOptions(); }
  });
  (delta.bars || []).forEach((b) => { v.bars[b.id] = b; });
  if (delta.resources) { v.resources = delta.resources; }
  if (delta.replan) { v.replans.push(delta.replan); addReplan(delta.replan, v.replans.length); }
  S.dirty = true;
}

// Simulated time now: the last state's time, advanced at the run's pace until the next one arrives.
function simNow() {
  const v = S.view;
  if (!v) { return 0; }
  if (v.over || !v.rate) { return v.t; }
  return v.t + Math.min(5, (performance.now() - v.wall) / 1000) * v.rate;
}

function positionOf(row, t) {
  const m = row.motion;
  if (m && m.from && m.to) {
    const span = (m.t1 || m.t0) - m.t0;
    const f = span > 0 ? Math.min(1, Math.max(0, (t - m.t0) / span)) : 1;
    return [m.from[0] + f * (m.to[0] - m.from[0]), m.from[1] + f * (m.to[1] - m.from[1])];
  }
  return row.xy;
}

function render() {
  if (!S.view) { return; }
  if (liveRun()) {
    S.runText = "running, t = " + fmt(S.view.t) + " s";
    $("run-status").textContent = "run " + S.run.run_id + ": " + S.runText;
  }
  renderRobots();
  renderTasks();
  renderPois();
  drawGantt();
  drawPaths();
}

// -- robot panel -------------------------------------------------------------------------------------
function renderRobots() {
  const body = $("robots").tBodies[0];
  clear(body);
  Object.values(S.view.robots).forEach((r) => {
    const tr = el("tr");
    tr.dataset.robot = r.id;
    tr.appendChild(robotCell(r.id));
    const st = el("td", r.state, "state state-" + r.state);
    st.dataset.state = r.state;
    tr.appendChild(st);
    tr.appendChild(el("td", r.task || "–"));
    tr.appendChild(el("td", r.location || (r.xy ? "(" + fmt(r.xy[0]) + ", " + fmt(r.xy[1]) + ") m" : "–")));
    tr.appendChild(el("td", r.attempt || "–"));
    const errs = el("td", r.errors ? r.errors + ": " + (r.last_error ? r.last_error.reason : "") : "0");
    if (r.errors) { errs.className = "bad"; }
    tr.appendChild(errs);
    tr.appendChild(el("td", transportText(r.transport), "transport"));
    body.appendChild(tr);
  });
}

// A VDA 5050 robot's own view of itself (its latest robot_state event); simulated robots have none.
function transportText(tp) {
  if (!tp) { return "in-process"; }
  const parts = ["connection " + (tp.connection || "unknown")];
  if (tp.last_node) { parts.push("last node " + tp.last_node); }
  if (tp.driving) { parts.push("driving"); }
  if (tp.action) { parts.push("action " + (typeof tp.action === "object" ? (tp.action.type || JSON.stringify(tp.action)) : tp.action) + (tp.action_status ? " " + tp.action_status : "")); }
  const errs = tp.errors || [];
  if (errs.length) { parts.push(errs.length + " error(s): " + errs.map((e) => typeof e === "object" ? (e.errorType || e.type || JSON.stringify(e)) : e).join(", ")); }
  return parts.join(" · ");
}

// -- task list ---------------------------------------------------------------------------------------
function renderTasks() {
  if (!S.view) { return; }
  const want = $("task-filter").value;
  const q = $("task-search").value.trim().toLowerCase();
  let rows = Object.values(S.view.tasks).filter((r) => (!want || r.state === want) &&
    (!q || r.id.toLowerCase().includes(q) || r.robots.join(" ").toLowerCase().includes(q)));
  const key = S.sort.key;
  if (key) {
    const val = (r) => key === "robots" ? r.robots.join(",") : (key === "state" ? STATE_WORDS.indexOf(r.state) : r[key]);
    rows = rows.slice().sort((a, b) => {
      const x = val(a), y = val(b);
      if (x === y) { return 0; }
      if (x === null || x === undefined) { return 1; }
      if (y === null || y === undefined) { return -1; }
      return (x < y ? -1 : 1) * S.sort.dir;
    });
  }
  document.querySelectorAll("#tasks th[data-key]").forEach((th) => {
    th.setAttribute("aria-sort", th.dataset.key === key ? (S.sort.dir > 0 ? "ascending" : "descending") : "none");
  });
  const body = $("tasks").tBodies[0];
  clear(body);
  rows.forEach((r) => {
    const tr = el("tr");
    tr.dataset.task = r.id;
    tr.appendChild(el("td", r.id));
    const st = el("td", r.state, "state state-" + r.state);
    st.dataset.state = r.state;
    tr.appendChild(st);
    tr.appendChild(robotCell(r.robots));
    tr.appendChild(el("td", r.attempt || "–"));
    tr.appendChild(el("td", fmt(r.start)));
    tr.appendChild(el("td", r.state === "done" ? fmt(r.end) : (r.eta === null ? "–" : "≈ " + fmt(r.eta))));
    tr.appendChild(el("td", r.location || "–"));
    const n = S.view.notes[r.id];
    tr.appendChild(el("td", r.reason || (n ? n.note : "")));
    body.appendChild(tr);
  });
}

// -- map ---------------------------------------------------------------------------------------------
function mapPoints() {
  const m = S.map || { locations: {}, rooms: [], furniture: [] };
  const pts = Object.values(m.locations);
  m.rooms.forEach((r) => pts.push(r.xy));
  return pts.filter((p) => p);
}

function drawMapBase() {
  const box = $("map");
  clear(box);
  const m = S.map;
  if (!m || m.travel_table) {
    box.appendChild(el("p", m && m.travel_table ? "This mission gives travel times, not coordinates: no map." : "", "muted"));
    return;
  }
  const pts = mapPoints();
  if (!pts.length) { box.appendChild(el("p", "No places with coordinates.", "muted")); return; }
  const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
  const pad = 2;
  const x0 = Math.min(...xs) - pad, x1 = Math.max(...xs) + pad, y0 = Math.min(...ys) - pad, y1 = Math.max(...ys) + pad;
  const w = Math.max(x1 - x0, 4), h = Math.max(y1 - y0, 4);
  const unit = Math.max(w, h) / 40;
  S.mapUnit = unit;
  S.mapFlip = y0 + y1; // y up: draw at flip - y
  const root = svg("svg", { viewBox: [x0, y0, w, h].join(" "), role: "img", "aria-labelledby": "map-title", id: "map-svg-root",
    preserveAspectRatio: "xMidYMid meet" });
  root.appendChild(svg("rect", { x: x0, y: y0, width: w, height: h, fill: "#fbfcfd" }));
  const Y = (y) => S.mapFlip - y;
  const rooms = {};
  m.rooms.forEach((r) => { rooms[r.id] = r.xy; });
  (m.doors || []).forEach((d) => {
    if (rooms[d[0]] && rooms[d[1]]) {
      root.appendChild(svg("line", { class: "door", x1: rooms[d[0]][0], y1: Y(rooms[d[0]][1]), x2: rooms[d[1]][0], y2: Y(rooms[d[1]][1]),
        "stroke-width": unit * 0.6 }));
    }
  });
  m.rooms.forEach((r) => {
    const g = svg("g", { class: "room", "data-id": r.id });
    g.appendChild(svg("rect", { x: r.xy[0] - unit * 4, y: Y(r.xy[1]) - unit * 3, width: unit * 8, height: unit * 6, rx: unit }));
    g.appendChild(svg("text", { x: r.xy[0], y: Y(r.xy[1]) - unit * 3.4, "font-size": unit * 1.4, "text-anchor": "middle" }, r.id));
    const furn = m.furniture.filter((f) => f.room === r.id && !f.xy);
    furn.forEach((f, i) => {
      const a = (2 * Math.PI * i) / Math.max(furn.length, 1);
      const fx = r.xy[0] + Math.cos(a) * unit * 2.4, fy = Y(r.xy[1]) + Math.sin(a) * unit * 1.8;
      const sq = svg("rect", { class: "furniture", x: fx - unit * 0.5, y: fy - unit * 0.5, width: unit, height: unit });
      sq.appendChild(svg("title", {}, f.id + " (" + f["class"] + ")"));
      g.appendChild(sq);
    });
    root.appendChild(g);
  });
  root.appendChild(svg("g", { id: "map-paths" }));
  const pois = {};
  (m.pois || []).forEach((p) => { if (p.location) { pois[p.location] = p; } });
  Object.keys(m.locations).forEach((id) => {
    if (rooms[id]) { return; }
    const xy = m.locations[id];
    const g = svg("g", { class: "place", "data-id": id });
    g.appendChild(svg("circle", { cx: xy[0], cy: Y(xy[1]), r: unit * 0.5 }));
    g.appendChild(svg("text", { x: xy[0] + unit * 0.8, y: Y(xy[1]) + unit * 1.6, "font-size": unit * 1.2 }, id));
    root.appendChild(g);
  });
  (m.pois || []).filter((p) => p.xy).forEach((p) => {
    const g = svg("g", { class: "poi", "data-id": p.id });
    g.appendChild(svg("circle", { cx: p.xy[0], cy: Y(p.xy[1]), r: unit * 1.6, "stroke-width": unit * 0.3 }));
    g.appendChild(svg("text", { class: "holder", x: p.xy[0], y: Y(p.xy[1]) - unit * 3.2, "font-size": unit * 1.1, "text-anchor": "middle" }, p.id + ": free"));
    root.appendChild(g);
  });
  const robots = svg("g", { id: "map-robots" });
  S.mission.robots.forEach((r) => {
    const g = svg("g", { class: "robot", "data-robot": r.id });
    g.appendChild(svg("circle", { r: unit * 1.1, fill: colorOf(r.id), "stroke-width": unit * 0.25 }));
    g.appendChild(svg("text", { x: unit * 1.4, y: -unit * 1.2, "font-size": unit * 1.3 }, r.id));
    g.appendChild(svg("title", {}, r.id));
    robots.appendChild(g);
  });
  root.appendChild(robots);
  box.appendChild(root);
  moveRobots();
}

function moveRobots() {
  if (!S.view || S.mapFlip === undefined) { return; }
  const t = simNow();
  document.querySelectorAll("#map-robots g.robot").forEach((g) => {
    const row = S.view.robots[g.dataset.robot];
    const p = row && positionOf(row, t);
    if (!p) { g.setAttribute("visibility", "hidden"); return; }
    g.setAttribute("visibility", "visible");
    g.setAttribute("transform", "translate(" + p[0].toFixed(3) + " " + (S.mapFlip - p[1]).toFixed(3) + ")");
    g.dataset.x = p[0].toFixed(3);
    g.dataset.y = p[1].toFixed(3);
    g.dataset.state = row.state;
    g.classList.toggle("offline", row.state === "offline");
  });
}

function drawPaths() {
  const layer = $("map-paths");
  if (!layer || !S.map) { return; }
  clear(layer);
  const t = simNow();
  const Y = (y) => S.mapFlip - y;
  Object.values(S.view.robots).forEach((r) => {
    const start = positionOf(r, t);
    if (!start) { return; }
    const next = Object.values(S.view.tasks).filter((x) => ["queued", "released", "retried", "running"].includes(x.state) &&
      x.planned && x.planned.robots.includes(r.id) && x.location && S.map.locations[x.location])
      .sort((a, b) => (a.state === "running" ? -1 : a.planned.start) - (b.state === "running" ? -1 : b.planned.start));
    if (!next.length) { return; }
    const pts = [start].concat(next.map((x) => S.map.locations[x.location]));
    layer.appendChild(svg("polyline", { class: "path", "data-robot": r.id, points: pts.map((p) => p[0] + "," + Y(p[1])).join(" "),
      stroke: colorOf(r.id), "stroke-width": S.mapUnit * 0.3, "stroke-dasharray": S.mapUnit + " " + S.mapUnit * 0.6 }));
  });
}

function renderPois() {
  const list = $("pois");
  clear(list);
  const res = S.view.resources || {};
  ((S.map && S.map.pois) || []).forEach((p) => {
    const holders = res[p.id] || [];
    const who = holders.length ? "held by " + holders.map((h) => h.robot + " (" + h.task + ")").join(", ") : "free";
    const li = el("li", p.id + " (capacity " + p.capacity + (p.location ? ", at " + p.location : "") + "): " + who);
    li.dataset.poi = p.id;
    li.dataset.holders = holders.map((h) => h.robot).join(" ");
    list.appendChild(li);
    const g = document.querySelector('#map g.poi[data-id="' + CSS.escape(p.id) + '"]');
    if (g) {
      g.querySelector("text.holder").textContent = p.id + ": " + (holders.length ? holders.map((h) => h.robot).join(", ") : "free");
      g.querySelector("circle").setAttribute("stroke", holders.length ? colorOf(holders[0].robot) : GREY);
      g.dataset.holders = holders.map((h) => h.robot).join(" ");
    }
  });
}

function frame() {
  moveRobots();
  requestAnimationFrame(frame);
}

function downloadMap(format) {
  const node = $("map-svg-root");
  if (!node) { return; }
  const text = new XMLSerializer().serializeToString(node);
  const name = "map-" + ((S.run && S.run.run_id) || (S.plan && S.plan.plan_id) || "fleet");
  if (format === "svg") { saveBlob(new Blob([text], { type: "image/svg+xml" }), name + ".svg"); return; }
  const img = new Image();
  img.onload = () => {
    const c = document.createElement("canvas");
    c.width = 1200;
    c.height = Math.round(1200 * (node.viewBox.baseVal.height / node.viewBox.baseVal.width));
    c.getContext("2d").drawImage(img, 0, 0, c.width, c.height);
    c.toBlob((b) => saveBlob(b, name + ".png"), "image/png");
  };
  img.src = URL.createObjectURL(new Blob([text], { type: "image/svg+xml" }));
}

function saveBlob(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
}

function downloadChart(div, format) {
  if (!window.Plotly || !div.data) { return; }
  const name = "gantt-" + ((S.run && S.run.run_id) || (S.plan && S.plan.plan_id) || "fleet");
  window.Plotly.downloadImage(div, { format: format, filename: name, width: 1200, height: div.clientHeight || 500 });
}

// -- Gantt: planned against actual, one chart -------------------------------------------------------
const PATTERN = { failed: "/", interrupted: "x" };

function barTrace(name, robot, y, bars, opts) {
  return {
    type: "bar", orientation: "h", name: esc(name), legendgroup: esc(robot), showlegend: !!opts.legend,
    y: bars.map(() => y), base: bars.map((b) => b.start), x: bars.map((b) => Math.max(0.001, b.end - b.start)),
    width: opts.width, opacity: opts.opacity === undefined ? 1 : opts.opacity,
    text: bars.map((b) => opts.text === false ? "" : esc(b.label || "")), textposition: "inside", insidetextanchor: "middle", textangle: 0,
    marker: { color: opts.color, line: { color: opts.line || "#ffffff", width: 1 },
      pattern: { shape: bars.map((b) => PATTERN[b.status] || ""), fgcolor: "#222", size: 6 } },
    customdata: bars.map((b) => [esc(b.label || ""), esc(robot), fmt(b.start), fmt(b.end), esc(b.status || "")]),
    hovertemplate: "<b>%{customdata[0]}</b> (%{customdata[4]})<br>%{customdata[1]}: %{customdata[2]} s – %{customdata[3]} s<extra></extra>",
  };
}

function ganttFigure(robots, planned, actual, travel, offline, replans, now, title) {
  const data = [];
  const meta = { bars: {}, after: {} };
  robots.forEach((r, i) => {
    const c = colorOf(r);
    const p = planned.filter((b) => b.robot === r);
    data.push(barTrace(r, r, i - 0.2, p, { color: c, opacity: 0.35, width: 0.34, legend: true }));
    data.push(barTrace(r + " · travel", r, i + 0.2, travel.filter((b) => b.robot === r), { color: c, opacity: 0.45, width: 0.1, text: false }));
    data.push(barTrace(r + " · actual", r, i + 0.2, actual.filter((b) => b.robot === r), { color: c, width: 0.34 }));
    data.push(barTrace(r + " · offline", r, i, offline.filter((b) => b.robot === r), { color: GREY, opacity: 0.35, width: 0.8, text: false, line: GREY }));
    (actual.length ? actual : planned).filter((b) => b.robot === r).forEach((b) => {
      (meta.bars[esc(b.label)] = meta.bars[esc(b.label)] || []).push([i + (actual.length ? 0.2 : -0.2), b.start, b.end]);
    });
  });
  (S.mission ? S.mission.tasks : []).forEach((t) => { if (t.after && t.after.length) { meta.after[esc(t.id)] = t.after.map(esc); } });
  // Legend entries for what the shapes mean (colours are robots).
  [["plan (faint, upper)", "", 0.35], ["done / running (lower)", "", 1], ["failed attempt", "/", 1], ["interrupted", "x", 1], ["offline", ".", 0.35]].forEach((k) => {
    data.push({ type: "bar", orientation: "h", x: [null], y: [null], name: k[0], showlegend: true, opacity: k[2],
      marker: { color: k[0] === "offline" ? GREY : "#cfd8dc", pattern: { shape: k[1], fgcolor: "#222" } }, hoverinfo: "skip" });
  });
  const end = Math.max(1, now || 0, ...planned.map((b) => b.end), ...actual.map((b) => b.end));
  const shapes = [];
  const annotations = [];
  replans.forEach((rp, k) => {
    shapes.push({ type: "line", x0: rp.t, x1: rp.t, y0: 0, y1: 1, yref: "paper", line: { color: "#d62728", dash: "dash" } });
    annotations.push({ x: rp.t, y: 1, yref: "paper", yanchor: "bottom", yshift: 13 * (k % 3), showarrow: false, xanchor: "left",
      text: esc("replan " + (k + 1) + ": " + (rp.trigger || "")), font: { color: "#d62728", size: 11 } });
  });
  if (now) { shapes.push({ type: "line", x0: now, x1: now, y0: 0, y1: 1, yref: "paper", line: { color: "#37474f", width: 1 } }); }
  return {
    data: data,
    layout: {
      title: { text: esc(title), x: 0.01, font: { size: 14 } }, barmode: "overlay", plot_bgcolor: "#ffffff",
      height: 240 + 70 * Math.max(robots.length, 1), margin: { l: 110, r: 20, t: 70, b: 110 },
      legend: { orientation: "h", y: -0.12, yanchor: "top" }, uniformtext: { minsize: 9, mode: "hide" },
      xaxis: { title: { text: "time [s]" }, range: [0, end * 1.03], gridcolor: "#e5e5e5", zeroline: false },
      yaxis: { tickmode: "array", tickvals: robots.map((_, i) => i), ticktext: robots.map(esc), range: [robots.length - 0.5, -0.5] },
      shapes: shapes, annotations: annotations, meta: { fleet: meta },
    },
  };
}

function viewBars() {
  const v = S.view;
  const now = simNow();
  const planned = [], actual = [], travel = [], offline = [];
  Object.values(v.tasks).forEach((t) => {
    if (t.planned) { t.planned.robots.forEach((r) => planned.push({ robot: r, start: t.planned.start, end: t.planned.end, label: t.id, status: "planned" })); }
  });
  Object.values(v.bars).forEach((b) => {
    const end = b.end === null || b.end === undefined ? now : b.end;
    b.robots.forEach((r) => {
      const rec = { robot: r, start: b.start, end: Math.max(end, b.start), label: b.task || b.kind, status: b.status };
      if (b.kind === "task") { actual.push(rec); } else if (b.kind === "travel") { travel.push(rec); } else { offline.push(rec); }
    });
  });
  return { planned: planned, actual: actual, travel: travel, offline: offline, now: now };
}

function drawGantt() {
  if (!window.Plotly || !S.view) { return; }
  const b = viewBars();
  const robots = S.mission.robots.map((r) => r.id);
  const title = S.run ? "run " + S.run.run_id + ": " + (S.runText || S.run.status) : "plan " + (S.plan ? S.plan.plan_id : "") + " (not run yet)";
  const fig = ganttFigure(robots, b.planned, b.actual, b.travel, b.offline, S.view.replans, S.run && !S.view.over ? b.now : 0, title);
  window.Plotly.react($("gantt"), fig.data, fig.layout, { displaylogo: false, responsive: true });
  if (window.fleetGanttHover) { window.fleetGanttHover($("gantt")); }
}

// -- replans -----------------------------------------------------------------------------------------
function addReplan(rp, k) {
  const li = el("li");
  li.dataset.seq = rp.seq;
  const d = el("details");
  const moved = rp.robots_changed || [];
  const shifted = rp.time_changed || [];
  const sum = el("summary", "t = " + fmt(rp.t) + " s · " + (rp.trigger || "replan") +
    (rp.triggers && rp.triggers.length ? " (" + rp.triggers.map((x) => x[1] ? x[0] + " " + x[1] : x[0]).join(", ") + ")" : "") +
    " · " + fmt(rp.latency_s, 3) + " s · " + (rp.source || "") + (rp.verified === false ? " · NOT verified" : "") +
    " · " + moved.length + " to other robots, " + shifted.length + " in time" +
    (rp.dropped && rp.dropped.length ? ", " + rp.dropped.length + " dropped" : "") + (rp.added && rp.added.length ? ", " + rp.added.length + " added" : ""));
  d.appendChild(sum);
  const table = el("table", null, "diff");
  const head = el("tr");
  ["task", "change", "before", "after"].forEach((h) => { const th = el("th", h); th.scope = "col"; head.appendChild(th); });
  table.appendChild(head);
  moved.forEach((m) => {
    const tr = el("tr", null, "moved");
    tr.dataset.task = m.task;
    tr.appendChild(el("td", m.task));
    tr.appendChild(el("td", "to another robot"));
    tr.appendChild(el("td", m.from.join(", ")));
    tr.appendChild(el("td", m.to.join(", ")));
    table.appendChild(tr);
  });
  shifted.forEach((m) => {
    const tr = el("tr", null, "shifted");
    tr.dataset.task = m.task;
    tr.appendChild(el("td", m.task));
    tr.appendChild(el("td", (m.delta_s > 0 ? "+" : "") + fmt(m.delta_s) + " s"));
    tr.appendChild(el("td", "starts " + fmt(m.from) + " s"));
    tr.appendChild(el("td", "starts " + fmt(m.to) + " s"));
    table.appendChild(tr);
  });
  (rp.dropped || []).forEach((t) => {
    const tr = el("tr", null, "dropped");
    tr.dataset.task = t;
    tr.appendChild(el("td", t));
    tr.appendChild(el("td", "dropped"));
    tr.appendChild(el("td", "planned"));
    tr.appendChild(el("td", (rp.impossible && rp.impossible[t]) || "not in the new plan"));
    table.appendChild(tr);
  });
  (rp.added || []).forEach((t) => {
    const tr = el("tr", null, "added");
    tr.dataset.task = t;
    tr.appendChild(el("td", t));
    tr.appendChild(el("td", "added"));
    tr.appendChild(el("td", "–"));
    tr.appendChild(el("td", "planned"));
    table.appendChild(tr);
  });
  d.appendChild(table);
  if (rp.message) { d.appendChild(el("p", rp.message, "muted")); }
  const chart = el("div", null, "chart mini");
  d.appendChild(chart);
  d.addEventListener("toggle", () => { if (d.open) { drawReplanGantt(chart, rp, k); } });
  li.appendChild(d);
  $("replans").appendChild(li);
}

function drawReplanGantt(div, rp, k) {
  if (!window.Plotly) { return; }
  const robots = S.mission.robots.map((r) => r.id);
  const flat = (list, status) => [].concat(...list.map((a) => a.robots.map((r) => ({ robot: r, start: a.start, end: a.end, label: a.task, status: status }))));
  const fig = ganttFigure(robots, flat(rp.old || [], "planned"), flat(rp.new || [], "new"), [], [], [], 0,
    "replan " + k + " at t = " + fmt(rp.t) + " s: before (faint, upper) and after (lower)");
  window.Plotly.react(div, fig.data, fig.layout, { displaylogo: false, responsive: true });
}

// -- events in words ---------------------------------------------------------------------------------
function describeEvent(ev) {
  const d = ev.data || {};
  const who = ev.robot || "";
  const task = ev.task || "";
  switch (ev.kind) {
    case "run_started": return "run started: " + d.mission + ", " + d.robots + " robots, " + d.tasks + " tasks (seed " + d.seed + ")";
    case "plan": return "plan: " + (d.solver || "") + (d.verified === false ? " (NOT verified)" : "") + ", " + (d.assignments || []).length + " assignments";
    case "task_released": return task + " released (its predecessors are done)";
    case "task_started": return who + " started " + task + " (attempt " + (d.attempt || 1) + ")" + (d.robots && d.robots.length > 1 ? " with " + d.robots.join(", ") : "");
    case "skill_started": return who + " " + (d.skill === "navigate" ? "drives to " + ((d.args || {}).target || "?") + (d.ahead ? " (ahead of " + (task || "its next task") + ")" : "") : "starts " + d.skill + (task ? " for " + task : "")) + (d.end !== undefined ? ", expected until " + fmt(d.end) + " s" : "");
    case "skill_finished": return who + " " + (d.ok ? "finished " : "FAILED ") + d.skill + (d.reason && !d.ok ? ": " + d.reason : "") + (d.location ? " at " + d.location : "");
    case "detection": return who + " read " + d.target + " (" + d.modality + "): " + d.finding;
    case "task_done": return who + " finished " + task;
    case "task_failed": return who + " failed " + task + ": " + (d.reason || "") + (d.final ? " — given up" : " — will be retried");
    case "task_impossible": return task + " is impossible: " + (d.reason || "");
    case "delay": return who + " delayed by " + fmt(d.extra_s) + " s" + (task ? " on " + task : "");
    case "robot_offline": return who + " went offline" + ((d.interrupted || []).length ? ", interrupting " + d.interrupted.join(", ") : "") + (d.duration ? " for " + fmt(d.duration) + " s" : "");
    case "robot_online": return who + " is back online";
    case "new_task": return "new task " + task + ": " + (d.reason || "");
    case "perception_contradiction": return "readings of " + d.target + " disagree: " + JSON.stringify(d.readings || {});
    case "obstacle": return "obstacle at " + d.location + " (travel ×" + d.factor + ")";
    case "replan": return "replan after " + d.trigger + ": " + (d.source || "") + ", " + (d.moved || []).length + " task(s) to other robots, " + fmt(d.latency_s, 3) + " s";
    case "injected": return "disturbance applied at t = " + fmt(d.at) + " s: " + describe(d);
    case "injection_rejected": return "disturbance rejected: " + (d.reason || "");
    case "run_finished": return "run finished, makespan " + fmt(d.makespan) + " s";
    case "robot_state": return who + " reports " + transportText(d);
    case "order_rejected": return who + " rejected its order: " + (d.reason || "");
    default: return ev.kind + (who ? " " + who : "") + (task ? " " + task : "");
  }
}

function addEvent(ev) {
  const li = el("li", null, ev.kind);
  li.dataset.kind = ev.kind;
  const d = el("details");
  d.appendChild(el("summary", "t = " + fmt(ev.t) + " s · " + describeEvent(ev)));
  d.appendChild(el("pre", JSON.stringify(ev, null, 1)));
  li.appendChild(d);
  const list = $("events");
  list.prepend(li);
  while (list.children.length > 400) { list.removeChild(list.lastChild); }
  if (ev.kind === "injected" || ev.kind === "injection_rejected") { confirmInjection(ev); }
}

// -- runs ----------------------------------------------------------------------------------------------
async function onRun() {
  if (!S.plan) { return; }
  const body = { plan_id: S.plan.plan_id, seed: Number($("seed").value || 0) };
  const speed = $("speed").value.trim();
  if (speed !== "") { body.speed = Number(speed); }
  if (S.pending.length) { body.scenario = { disturbances: S.pending.slice() }; }
  $("run").disabled = true;
  try {
    const run = await api("POST", "/api/runs", body);
    S.pending = [];
    renderScenario();
    await openRun(run.run_id, { live: true });
  } catch (err) {
    $("run").disabled = false;
    $("d-feedback").textContent = err.body && String(err.body.field || "").startsWith("disturbances") ? "scenario: " + err.message : "";
    setStatus("the run did not start: " + err.message, true);
  }
}

async function onStop() {
  if (!S.run) { return; }
  try { await api("POST", "/api/runs/" + encodeURIComponent(S.run.run_id) + "/stop"); } catch (err) { setStatus(err.message, true); }
}

function closeStream() {
  if (S.source) { S.source.close(); S.source = null; }
}

async function openRun(runId, opts) {
  closeStream();
  let info;
  try { info = await api("GET", "/api/runs/" + encodeURIComponent(runId)); } catch (err) { setStatus(err.message, true); return; }
  S.run = info;
  S.runText = info.status_text;
  S.colors = info.robot_colors || {};
  S.map = info.map;
  const mission = info.mission_doc;
  if (!S.plan || S.plan.plan_id !== info.plan_id) { S.plan = null; $("plan-out").hidden = true; }
  if (location.hash !== "#run=" + runId) { history.replaceState(null, "", "#run=" + runId); }
  const base = S.plan && S.plan.plan_id === info.plan_id ? planRows(S.plan) : emptyRows(mission, info.map);
  resetView(JSON.parse(JSON.stringify(mission)), base);
  const replay = opts.replay ? Number(opts.replay) : null;
  S.view.rate = replay || (info.status === "running" ? (info.speed || 0) : 0);
  $("ops").hidden = false;
  $("ops-what").textContent = "— run " + runId + (replay ? " (replay at " + replay + "×)" : "") + (info.stored ? " (from the store)" : "");
  $("run-links").hidden = false;
  $("run-link").href = info.urls.page;
  links($("run-exports"), ["events.json", "events.csv", "tasks.json", "tasks.csv", "summary.json"].map((n) => [n, info.urls[n]])
    .concat([["run_gantt.png", (info.artifacts || {})["run_gantt.png"]]]));
  const live = info.status === "running";
  $("stop").disabled = !live;
  $("run").disabled = live || !S.plan;
  $("run-status").textContent = "run " + runId + ": " + info.status_text;
  S.lastRunOver = !live;
  syncDisturbanceForm();
  const source = new EventSource(info.urls.events + (replay ? "?replay=" + replay : ""));
  S.source = source;
  source.addEventListener("state", (msg) => { try { merge(JSON.parse(msg.data)); } catch (e) { /* a row we cannot read */ } });
  source.onmessage = (msg) => {
    let ev;
    try { ev = JSON.parse(msg.data); } catch (e) { return; }
    addEvent(ev);
  };
  source.addEventListener("end", (msg) => {
    source.close();
    if (S.source === source) { S.source = null; }
    finishRun(runId, JSON.parse(msg.data), replay);
  });
  setStatus(live ? "running" : (replay ? "replaying run " + runId : "run " + runId + ": " + info.status_text));
}

function emptyRows(mission, map) {
  return planRows({ mission: mission, map: map, schedule: { assignments: [] } });
}

async function finishRun(runId, end, replay) {
  if (!S.run || S.run.run_id !== runId) { return; }
  S.view.over = true;
  try {
    const info = await api("GET", "/api/runs/" + encodeURIComponent(runId));
    S.run = info;
    S.runText = info.status_text;
    let text = "run " + runId + ": " + info.status_text;
    const s = info.summary;
    if (s) {
      text += " · " + (s.replans ? s.replans.length : 0) + " replan(s)";
      text += " · closest approach between robots " + separation(s, info.mission_doc);
    }
    $("run-status").textContent = text;
    links($("run-exports"), ["events.json", "events.csv", "tasks.json", "tasks.csv", "summary.json"].map((n) => [n, info.urls[n]])
      .concat([["run_gantt.png", (info.artifacts || {})["run_gantt.png"]]]));
    setStatus(replay ? "replay of " + runId + " done" : "run " + info.status_text, info.status === "failed");
  } catch (err) {
    setStatus(err.message, true);
  }
  $("stop").disabled = true;
  $("run").disabled = !S.plan;
  S.lastRunOver = true;
  syncDisturbanceForm();
  S.dirty = true;
  refreshHistory();
}

// 0 m between robots that start at the same place says nothing about collisions: say what it means.
function separation(summary, mission) {
  const d = summary.min_separation_m;
  if (d === null || d === undefined) { return "– (positions unknown)"; }
  const starts = mission.robots.map((r) => r.start).filter((x) => x);
  const shared = starts.length !== new Set(starts).size;
  if (d < 1e-6 && shared) { return "– (robots share a start location; 0 m there is no collision)"; }
  return fmt(d, 2) + " m";
}

// -- disturbances ------------------------------------------------------------------------------------
const KIND_FIELDS = { delay: ["d-factor", "d-duration"], robot_offline: ["d-duration"], robot_online: [], skill_failure: ["d-task"] };

function liveRun() { return S.run && S.run.status === "running" && S.view && !S.view.over; }

function syncDisturbanceForm() {
  const used = KIND_FIELDS[$("d-kind").value] || [];
  ["d-task", "d-factor", "d-duration"].forEach((id) => { $(id).disabled = used.indexOf(id) < 0; });
  const live = liveRun();
  $("inject").textContent = live ? "Inject into run " + S.run.run_id : "Add to the next run's scenario";
  $("d-legend").textContent = live ? "Disturbance (injected into the running run)" : "Disturbance (for the next run)";
  let mode = live ? "The run is live: a disturbance strikes now, or at its At time if that is still ahead." :
    "No run is live: a disturbance goes into the scenario of the next run you start with Run.";
  if (!live && S.lastRunOver) { mode = "The last run has ended; nothing is injected into it. " + mode; }
  if (!live && !S.plan) { mode += " Plan (or open a plan) to run again."; }
  $("d-mode").textContent = mode;
}

function fillDisturbanceForm(mission) {
  const robot = $("d-robot");
  clear(robot);
  mission.robots.forEach((r) => option(robot, r.id));
  fillTaskOptions();
}

function fillTaskOptions() {
  const task = $("d-task");
  const keep = task.value;
  clear(task);
  option(task, "", "(its current or next task)");
  S.mission.tasks.forEach((t) => option(task, t.id));
  task.value = keep;
}

function disturbanceFromForm() {
  const d = { kind: $("d-kind").value, robot: $("d-robot").value };
  const used = KIND_FIELDS[d.kind] || [];
  const num = (id) => { const v = $(id).value.trim(); return v === "" ? null : Number(v); };
  if (used.indexOf("d-task") >= 0 && $("d-task").value) { d.task = $("d-task").value; }
  if (used.indexOf("d-factor") >= 0 && num("d-factor") !== null) { d.factor = num("d-factor"); }
  if (used.indexOf("d-duration") >= 0 && num("d-duration") !== null) { d.duration = num("d-duration"); }
  if (d.kind === "delay" && d.factor !== undefined && d.duration !== undefined) { delete d.factor; }
  if (num("d-at") !== null) { d.at = num("d-at"); }
  return d;
}

function describe(d) {
  let text = d.kind.replace("_", " ") + " " + d.robot;
  if (d.task) { text += " on " + d.task; }
  if (d.factor !== undefined && d.factor !== null) { text += " ×" + d.factor; }
  if (d.duration !== undefined && d.duration !== null) { text += " for " + d.duration + " s"; }
  return text;
}

async function onInject() {
  const d = disturbanceFromForm();
  const box = $("d-feedback");
  clear(box);
  if (liveRun()) {
    try {
      const r = await api("POST", "/api/runs/" + encodeURIComponent(S.run.run_id) + "/disturbances", d);
      box.appendChild(el("p", "sent: " + describe(d) + (d.at !== undefined ? " at t = " + d.at + " s" : " now") + " (its last event was at t = " + fmt(r.now) + " s)"));
      (r.notes || []).forEach((n) => box.appendChild(el("p", n, "hint")));
      S.awaiting.push({ kind: d.kind, robot: d.robot, at: d.at });
      setStatus("injected: " + describe(d));
    } catch (err) {
      box.appendChild(el("p", (err.status === 409 ? "The run has ended; nothing was injected. " : "") + err.message, "error"));
      setStatus(err.message, true);
      if (err.status === 409) { S.view.over = true; S.lastRunOver = true; syncDisturbanceForm(); }
    }
    return;
  }
  if (d.at === undefined) { d.at = 0; }
  S.pending.push(d);
  renderScenario();
  box.appendChild(el("p", "added to the next run's scenario: " + describe(d) + " at t = " + d.at + " s"));
}

function confirmInjection(ev) {
  const d = ev.data || {};
  const i = S.awaiting.findIndex((a) => a.kind === d.kind && a.robot === d.robot);
  if (i < 0) { return; }
  const asked = S.awaiting[i];
  S.awaiting.splice(i, 1);
  const box = $("d-feedback");
  if (ev.kind === "injection_rejected") { box.appendChild(el("p", "rejected by the run: " + (d.reason || ""), "error")); return; }
  let text = "applied at t = " + fmt(d.at) + " s";
  if (asked.at !== undefined && Math.abs(asked.at - d.at) > 1e-6) { text += " (At " + asked.at + " s had passed: applied now)"; }
  box.appendChild(el("p", text + ": " + describe(d)));
}

function renderScenario() {
  const list = $("scenario");
  clear(list);
  if (!S.pending.length) { list.appendChild(el("li", "(empty: the next run has no disturbances)", "muted")); return; }
  S.pending.forEach((d, i) => {
    const li = el("li", "t = " + d.at + " s: " + describe(d) + " ");
    const b = el("button", "remove", "link");
    b.type = "button";
    b.setAttribute("aria-label", "remove " + describe(d) + " from the next run's scenario");
    b.addEventListener("click", () => { S.pending.splice(i, 1); renderScenario(); });
    li.appendChild(b);
    list.appendChild(li);
  });
}

// -- history, replay, compare ------------------------------------------------------------------------
async function refreshHistory() {
  let data;
  try { data = await api("GET", "/api/runs"); } catch (err) { return; }
  const body = $("history-table").tBodies[0];
  const ticked = new Set(picked());  // a refresh (a run ended, another began) keeps the operator's ticks
  clear(body);
  data.runs.forEach((r) => {
    const tr = el("tr");
    tr.dataset.run = r.run_id;
    const tick = el("td");
    const box = el("input");
    box.type = "checkbox";
    box.className = "pick";
    box.value = r.run_id;
    box.checked = ticked.has(r.run_id);
    box.setAttribute("aria-label", "compare run " + r.run_id);
    box.addEventListener("change", syncCompare);
    tick.appendChild(box);
    tr.appendChild(tick);
    tr.appendChild(el("td", r.run_id));
    tr.appendChild(el("td", r.mission || "–"));
    tr.appendChild(el("td", r.started ? new Date(r.started * 1000).toLocaleString() : "–"));
    tr.appendChild(el("td", r.status_text, "status-" + r.status));
    tr.appendChild(el("td", r.replans === null || r.replans === undefined ? "–" : r.replans));
    const open = el("td");
    const a = el("button", "open", "secondary");
    a.type = "button";
    a.setAttribute("aria-label", "open run " + r.run_id);
    a.addEventListener("click", () => openRun(r.run_id, {}));
    const rep = el("button", "replay", "secondary");
    rep.type = "button";
    rep.setAttribute("aria-label", "replay run " + r.run_id);
    rep.addEventListener("click", () => openRun(r.run_id, { replay: $("replay-speed").value || 20 }));
    open.appendChild(a);
    open.appendChild(document.createTextNode(" "));
    open.appendChild(rep);
    tr.appendChild(open);
    body.appendChild(tr);
  });
  syncCompare();
}

function picked() { return Array.from(document.querySelectorAll("#history-table input.pick:checked")).map((b) => b.value); }

function syncCompare() { $("compare").disabled = picked().length !== 2; }

async function onCompare() {
  const ids = picked();
  if (ids.length !== 2) { return; }
  let runs;
  try {
    runs = await Promise.all(ids.map(async (id) => ({ info: await api("GET", "/api/runs/" + id), state: await api("GET", "/api/runs/" + id + "/state") })));
  } catch (err) { setStatus(err.message, true); return; }
  $("compare-out").hidden = false;
  const table = $("compare-table");
  clear(table);
  const head = el("tr");
  head.appendChild(el("th", ""));
  ids.forEach((id) => { const th = el("th", "run " + id); th.scope = "col"; head.appendChild(th); });
  table.appendChild(head);
  const row = (label, f) => {
    const tr = el("tr");
    const th = el("th", label);
    th.scope = "row";
    tr.appendChild(th);
    runs.forEach((r) => tr.appendChild(el("td", f(r))));
    table.appendChild(tr);
  };
  const sm = (r) => r.info.summary || {};
  row("mission", (r) => r.info.mission);
  row("status", (r) => r.info.status_text);
  row("makespan [s]", (r) => fmt(sm(r).makespan));
  row("tasks done / total", (r) => sm(r).tasks ? sm(r).tasks.done + " / " + sm(r).tasks.total : "–");
  row("failed, impossible", (r) => sm(r).tasks ? sm(r).tasks.failed + ", " + sm(r).tasks.impossible : "–");
  row("replans", (r) => (sm(r).replans || []).length);
  row("skill failures", (r) => sm(r).skill_failures === undefined ? "–" : sm(r).skill_failures);
  row("busy [s] per robot", (r) => Object.keys(sm(r).busy_s || {}).map((k) => k + " " + fmt(sm(r).busy_s[k])).join(", "));
  row("scenario", (r) => r.info.scenario ? (r.info.scenario.disturbances || []).map((d) => "t=" + d.at + " " + describe(d)).join("; ") : "none");
  const end = Math.max(...runs.map((r) => Math.max(1, ...r.state.bars.map((b) => b.end || 0))));
  ["compare-a", "compare-b"].forEach((div, i) => {
    const r = runs[i];
    const keep = S.colors;
    S.colors = r.info.robot_colors || {};
    const robots = r.info.mission_doc.robots.map((x) => x.id);
    const bars = { actual: [], travel: [], offline: [] };
    r.state.bars.forEach((b) => b.robots.forEach((rb) => {
      const rec = { robot: rb, start: b.start, end: b.end === null ? b.start : b.end, label: b.task || b.kind, status: b.status };
      (b.kind === "task" ? bars.actual : b.kind === "travel" ? bars.travel : bars.offline).push(rec);
    }));
    const planned = [];
    Object.values(r.state.tasks).forEach((t) => { if (t.planned) { t.planned.robots.forEach((rb) => planned.push({ robot: rb, start: t.planned.start, end: t.planned.end, label: t.id })); } });
    const fig = ganttFigure(robots, planned, bars.actual, bars.travel, bars.offline, r.state.replans, 0, "run " + r.info.run_id + ": " + r.info.status_text);
    fig.layout.xaxis.range = [0, end * 1.03];
    if (window.Plotly) { window.Plotly.react($(div), fig.data, fig.layout, { displaylogo: false, responsive: true }); }
    S.colors = keep;
  });
}

document.addEventListener("DOMContentLoaded", init);
