// The online run's page (online.html): cards, fitness against births, the population over
// time, a top-down map of each run's arena at any logged moment, and the arena in 3D from
// that moment on. Plain JavaScript on dashboard.js's helpers (el, getJSON, fmt, card, the
// table); it polls /api/summary every two seconds as the experiment page does.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
const MAP_PX = 640;
const online = { summary: null, run: 0, live: true, map: null, pending: null, following: false };

function svg(tag, attrs = {}, ...children) {
  const node = document.createElementNS(SVG_NS, tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (key === "text") node.textContent = value;
    else node.setAttribute(key, String(value));
  }
  for (const child of children) node.append(child);
  return node;
}

function runInfo() {
  return online.summary ? online.summary.online.runs[online.run] : null;
}

// --- cards, plots and the table ------------------------------------------------------------
function showOnlineCards(summary) {
  const o = summary.online;
  const best = summary.best;
  document.getElementById("cards").replaceChildren(
    card("scheme", o.scheme),
    card("runs", String(o.repetitions)),
    card("births", String(o.births), null, o.birth_limit ? `up to ${o.birth_limit} a run` : ""),
    card("deaths", String(o.deaths)),
    card("living robots", String(o.living)),
    card("best fitness", best ? fmt(best.fitness) : "–", best ? `/individual/${best.id}` : null,
      best ? `robot ${best.id}` : ""),
  );
  const progress = document.getElementById("births-progress");
  const run = runInfo();
  progress.textContent = run && o.birth_limit ? `run ${run.run}: birth ${run.births} of ${o.birth_limit}` : "";
}

function refreshOnlinePlots() {
  const v = encodeURIComponent(state.version);
  document.getElementById("fitness-births-plot").src = `/plot/fitness_births.svg?v=${v}`;
  document.getElementById("population-plot").src = `/plot/population.svg?v=${v}`;
}

async function refreshRows(summary) {
  state.rows = await getJSON("/api/individuals");
  state.total = summary.individuals;
  state.lastMembers = new Set(state.rows.filter((r) => r.status === "alive").map((r) => r.id));
  showTable();
}

// --- the run selector and the time slider --------------------------------------------------
function setUpRuns(summary) {
  const select = document.getElementById("run");
  if (select.options.length) return;
  for (const run of summary.online.runs) select.append(el("option", { value: String(run.run), text: `run ${run.run}` }));
  document.getElementById("run-choice").hidden = summary.online.runs.length < 2;
  select.addEventListener("change", () => {
    online.run = Number(select.value);
    online.live = true;
    showOnlineCards(online.summary);  // the header names the run shown
    updateSlider();
    refreshMap();
  });
}

function updateSlider() {
  const run = runInfo();
  const slider = document.getElementById("time");
  slider.disabled = !run || run.first_log === null;
  if (slider.disabled) return;
  slider.min = String(run.first_log);
  slider.max = String(run.last_log);
  if (online.live) slider.value = String(run.last_log);
}

function setUpControls() {
  const slider = document.getElementById("time");
  slider.addEventListener("input", () => {
    online.live = false;
    clearTimeout(online.pending);
    online.pending = setTimeout(refreshMap, 120);  // while dragging: one request per pause
  });
  document.getElementById("live").addEventListener("click", () => {
    online.live = true;
    updateSlider();
    refreshMap();
  });
  document.getElementById("replay-3d").addEventListener("click", startArenaReplay);
}

// --- the map -------------------------------------------------------------------------------
async function refreshMap() {
  const run = runInfo();
  if (!run) return;
  const trail = online.summary.online.trail;
  let url = `/api/online/map?run=${run.run}&trail=${trail}`;
  if (!online.live) url += `&t=${encodeURIComponent(document.getElementById("time").value)}`;
  const map = await getJSON(url);
  if (map.run !== online.run) return;  // the run was changed meanwhile
  online.map = map;
  drawMap(map);
  showReplayButton();
}

// viridis, five stops: low fitness dark blue, high yellow
const RAMP = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];

function colour(value, low, high) {
  const u = high > low ? Math.min(1, Math.max(0, (value - low) / (high - low))) : 0.5;
  const at = u * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(at));
  const f = at - i;
  const rgb = RAMP[i].map((c, k) => Math.round(c + (RAMP[i + 1][k] - c) * f));
  return `rgb(${rgb.join(",")})`;
}

function niceLength(metres) {
  const power = 10 ** Math.floor(Math.log10(metres));
  for (const step of [1, 2, 5, 10]) if (step * power >= metres) return step * power;
  return 10 * power;
}

function drawMap(map) {
  const box = document.getElementById("map");
  const clinic = map.clinic_diameter / 2;
  const xs = [-clinic, clinic], ys = [-clinic, clinic];
  for (const robot of map.robots) {
    for (const [x, y] of robot.trail) { xs.push(x); ys.push(y); }
  }
  const cx = (Math.min(...xs) + Math.max(...xs)) / 2;
  const cy = (Math.min(...ys) + Math.max(...ys)) / 2;
  const spread = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
  const half = Math.max(spread / 2 * 1.12 + 0.3, clinic + 0.5, 2.0);  // metres, at least 4 m across
  const scale = (MAP_PX / 2 - 10) / half;  // px per metre
  const px = (x) => MAP_PX / 2 + (x - cx) * scale;
  const py = (y) => MAP_PX / 2 - (y - cy) * scale;  // y up, as seen from above
  const fitness = map.robots.map((r) => r.fitness).filter((f) => f !== null);
  const low = Math.min(...fitness), high = Math.max(...fitness);
  const unit = niceLength(half / 2.5);
  const grid = [];
  for (let g = Math.ceil((cx - half) / unit) * unit; g <= cx + half; g += unit) {
    grid.push(svg("line", { x1: px(g), y1: 0, x2: px(g), y2: MAP_PX, class: "grid" }));
  }
  for (let g = Math.ceil((cy - half) / unit) * unit; g <= cy + half; g += unit) {
    grid.push(svg("line", { x1: 0, y1: py(g), x2: MAP_PX, y2: py(g), class: "grid" }));
  }
  const trails = map.robots.filter((r) => r.trail.length > 1).map((r) => svg("polyline", {
    class: "trail", "data-id": r.id, stroke: colour(r.fitness ?? low, low, high),
    points: r.trail.map(([x, y]) => `${px(x).toFixed(1)},${py(y).toFixed(1)}`).join(" "),
  }));
  const dots = map.robots.map((r) => svg("a", { href: `/individual/${r.id}`, class: "robot", "data-id": r.id },
    svg("circle", { cx: px(r.x), cy: py(r.y), r: 7, fill: colour(r.fitness ?? low, low, high) },
      svg("title", { text: `robot ${r.id}: fitness ${fmt(r.fitness)}, age ${fmt(r.age, 1)} s, at (${fmt(r.x, 2)}, ${fmt(r.y, 2)}) m` })),
    svg("text", { x: px(r.x) + 9, y: py(r.y) - 7, text: String(r.id) })));
  const bar = unit * scale;
  box.replaceChildren(
    svg("rect", { x: 0, y: 0, width: MAP_PX, height: MAP_PX, class: "ground" }),
    ...grid,
    svg("circle", { cx: px(0), cy: py(0), r: clinic * scale, class: "clinic" }),
    svg("text", { x: px(0), y: py(0) + clinic * scale + 14, class: "clinic-label", "text-anchor": "middle", text: "birth clinic" }),
    ...trails,
    ...dots,
    svg("line", { x1: 20, y1: MAP_PX - 20, x2: 20 + bar, y2: MAP_PX - 20, class: "scale" }),
    svg("text", { x: 20 + bar / 2, y: MAP_PX - 28, "text-anchor": "middle", class: "scale-label", text: `${unit} m` }),
    ...(map.time === null ? [svg("text", { x: MAP_PX / 2, y: MAP_PX / 2 - 40, "text-anchor": "middle", text: "no log yet" })] : []),
  );
  document.getElementById("map-legend").replaceChildren(
    el("span", { class: "swatch", style: `background:${colour(0, 0, 1)}` }), ` ${fitness.length ? fmt(low) : "–"} → `,
    el("span", { class: "swatch", style: `background:${colour(1, 0, 1)}` }), ` ${fitness.length ? fmt(high) : "–"}`);
  document.getElementById("trail-seconds").textContent = fmt(map.trail);
  const when = map.time === null ? "no log yet"
    : `run ${map.run} · t = ${fmt(map.time, 1)} s · ${map.robots.length} robots · ${map.births} births${map.latest ? " · latest" : ""}${online.live ? " (live)" : ""}`;
  document.getElementById("map-when").textContent = when;
  if (map.time !== null) {
    document.getElementById("time").value = String(map.time);
    box.dataset.time = String(map.time);
  }
  box.dataset.robots = String(map.robots.length);
  document.getElementById("live").disabled = online.live;
}

// --- the 3D replay of an arena -------------------------------------------------------------
function replayTime() {
  // null: live, from the latest snapshot; else the log the map shows
  return online.live || !online.map ? null : online.map.time;
}

function showReplayButton() {
  const run = runInfo();
  const button = document.getElementById("replay-3d");
  const t = replayTime();
  let why = "";
  if (!run || !run.snapshots.count) why = "no snapshot kept yet: a 3D replay starts from one";
  else if (t !== null && t < run.snapshots.first - 1e-6) {
    why = `3D replays start at the first kept snapshot, t = ${fmt(run.snapshots.first, 1)} s`;
  }
  button.disabled = Boolean(why) || online.following;
  button.title = why || (t === null ? "the arena as last saved, going on" : `the arena from t = ${fmt(t, 1)} s on`);
  button.textContent = t === null ? "3D (live)" : `3D from t = ${fmt(t, 1)} s`;
  const label = document.getElementById("replay-state");
  if (label.dataset.kind !== "replay") label.textContent = why;  // a replay's state stays shown
}

async function startArenaReplay() {
  const run = runInfo();
  const t = replayTime();
  let url = `/api/online/replay?run=${run.run}`;
  if (t !== null) url += `&t=${encodeURIComponent(t)}`;
  document.getElementById("replay-3d").disabled = true;
  const response = await fetch(url, { method: "POST", headers: { "X-Revolve": "1" } });
  if (!response.ok) {
    const body = await response.json().catch(() => ({}));
    document.getElementById("replay-state").textContent = body.error || response.statusText;
    document.getElementById("replay-3d").disabled = false;
    return;
  }
  document.getElementById("replay-area").replaceChildren();
  followArenaReplay();
}

async function followArenaReplay() {
  online.following = true;
  const label = document.getElementById("replay-state");
  const area = document.getElementById("replay-area");
  let replay;
  try {
    replay = await getJSON("/api/replay");
  } catch (error) {
    label.textContent = error.message;
    setTimeout(followArenaReplay, POLL_MS);
    return;
  }
  document.body.dataset.replay = replay.state;
  if (replay.run === null) {  // replaced (an individual's replay) or stopped
    online.following = false;
    label.dataset.kind = "";
    area.replaceChildren();
    showReplayButton();
    return;
  }
  label.dataset.kind = "replay";
  if (replay.state === "viewer") {
    if (!area.querySelector("iframe")) {
      area.replaceChildren(el("iframe", { src: "/viewer/", title: `run ${replay.run} in 3D`, allow: "cross-origin-isolated" }));
      document.getElementById("replay-full").hidden = false;
    }
  } else if (replay.state === "video") {
    if (!area.querySelector("video")) {
      area.replaceChildren(el("video", { src: replay.video, controls: "", autoplay: "", muted: "", loop: "" }));
    }
  } else if (replay.state === "failed") {
    area.replaceChildren();
  }
  const busy = replay.state === "starting" || replay.state === "rendering";
  online.following = busy;
  showReplayButton();
  label.textContent = replay.message;
  setTimeout(followArenaReplay, POLL_MS);
}

// --- polling -------------------------------------------------------------------------------
async function pollOnline() {
  try {
    const summary = await getJSON("/api/summary");
    online.summary = summary;
    showHeader(summary);
    setUpRuns(summary);
    if (summary.version !== state.version) {
      state.version = summary.version;
      showOnlineCards(summary);
      refreshOnlinePlots();
      updateSlider();
      await Promise.all([refreshRows(summary), online.live || !online.map ? refreshMap() : null]);
      document.body.dataset.version = summary.version;
    }
  } catch (error) {
    document.getElementById("updated").textContent = `cannot reach the dashboard: ${error.message}`;
  }
  setTimeout(pollOnline, POLL_MS);
}

if (document.body.dataset.page === "online") {
  setUpTable();
  setUpControls();
  getJSON("/api/replay").then((replay) => { if (replay.run !== null && replay.state !== "idle") followArenaReplay(); }).catch(() => {});
  pollOnline();
}
