// The Revolve dashboard: plain JavaScript, no build step. Both pages poll /api/summary every
// two seconds and redraw what changed (the database's version says whether anything did).
// An online run's page (online.html) adds online.js, which uses the helpers here.
"use strict";

const POLL_MS = 2000;
const PAGE_ROWS = 100;  // a longer table is read a page at a time, ordered by the server
const state = {
  version: null, rows: [], total: null, sortKey: "fitness", sortDir: -1, measures: null,
  paged: false, offset: 0,
};

function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (key === "class") node.className = value;
    else if (key === "text") node.textContent = value;
    else node.setAttribute(key, value);
  }
  for (const child of children) node.append(child);
  return node;
}

async function getJSON(url) {
  const response = await fetch(url, { cache: "no-store" });
  if (!response.ok) throw new Error(`${url}: ${response.status} ${response.statusText}`);
  return response.json();
}

function fmt(value, digits = 5) {
  if (value === null || value === undefined) return "–";
  if (typeof value === "number") {
    if (Number.isInteger(value)) return String(value);
    return Math.abs(value) >= 1e4 || (Math.abs(value) < 1e-3 && value !== 0)
      ? value.toExponential(3) : value.toFixed(digits);
  }
  if (typeof value === "object") {  // e.g. a displacement vector
    return JSON.stringify(value, (k, v) => (typeof v === "number" ? Number(v.toPrecision(4)) : v));
  }
  return String(value);
}

function showHeader(summary) {
  document.getElementById("name").textContent = summary.name;
  const badge = document.getElementById("status");
  badge.textContent = summary.status;
  badge.className = `badge ${summary.status}`;
  const progress = document.getElementById("progress");
  if (progress) {
    const done = summary.generations.length;
    const planned = summary.planned_generations;
    progress.textContent = planned ? `generation ${Math.max(done - 1, 0)} of ${planned - 1}` : "";
  }
  const updated = document.getElementById("updated");
  if (updated) updated.textContent = `updated ${new Date().toLocaleTimeString()}`;
}

// --- the experiment page ------------------------------------------------------------------
function showCards(summary) {
  const cards = document.getElementById("cards");
  const best = summary.best;
  const last = summary.generations[summary.generations.length - 1];
  const statuses = Object.entries(summary.statuses).map(([k, v]) => `${v} ${k}`).join(", ");
  cards.replaceChildren(
    card("best fitness", best ? fmt(best.fitness) : "–", best ? `/individual/${best.id}` : null),
    card("generations", String(summary.generations.length)),
    card("individuals", String(summary.individuals), null, statuses),
    card("last generation mean", last ? fmt(last.mean) : "–"),
    card("database", summary.database),
  );
}

function card(label, value, href = null, note = "") {
  const body = el("b", { text: value });
  const node = el("div", { class: "card" }, body, el("span", { text: note ? `${label} · ${note}` : label }));
  if (href) {
    const link = el("a", { href }, node);
    return link;
  }
  return node;
}

function measureChoice(summary) {
  const box = document.getElementById("measure-choice");
  if (state.measures !== null) return;
  state.measures = new Set(summary.default_measures);
  for (const [key, label] of Object.entries(summary.measures)) {
    const input = el("input", { type: "checkbox", value: key });
    input.checked = state.measures.has(key);
    input.addEventListener("change", () => {
      if (input.checked) state.measures.add(key); else state.measures.delete(key);
      refreshMeasures();
    });
    box.append(el("label", {}, input, ` ${label}`));
  }
}

function refreshPlots() {
  document.getElementById("fitness-plot").src = `/plot/fitness.svg?v=${encodeURIComponent(state.version)}`;
  if (state.environments && state.environments.length) {
    document.getElementById("environments-panel").hidden = false;
    document.getElementById("environments-plot").src =
      `/plot/environments.svg?v=${encodeURIComponent(state.version)}`;
  }
  refreshMeasures();
}

// --- a MAP-Elites run's archive: a heatmap of its cells, each a link to its elite ----------
const VIRIDIS = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];

function viridis(t) {
  const x = Math.min(Math.max(t, 0), 1) * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(x), VIRIDIS.length - 2), f = x - i;
  const c = VIRIDIS[i].map((v, k) => Math.round(v + (VIRIDIS[i + 1][k] - v) * f));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

function svgEl(tag, attrs = {}, text = "") {
  const node = document.createElementNS("http://www.w3.org/2000/svg", tag);
  for (const [key, value] of Object.entries(attrs)) node.setAttribute(key, String(value));
  if (text) node.textContent = text;
  return node;
}

function drawArchive(archive) {
  const svg = document.getElementById("archive-map");
  const columns = archive.edges[0].length - 1;
  const rows = archive.edges.length > 1 ? archive.edges[1].length - 1 : 1;
  const size = Math.max(6, Math.floor(440 / Math.max(columns, rows)));
  const left = 48, top = 8, bottom = 40;
  const width = left + columns * size + 10, height = top + rows * size + bottom;
  svg.setAttribute("viewBox", `0 0 ${width} ${height}`);
  svg.setAttribute("width", width);
  svg.setAttribute("height", height);
  const values = archive.cells.map((c) => c.fitness).filter((f) => f !== null);
  const low = Math.min(...values), high = Math.max(...values);
  const shown = [svgEl("rect", { x: left, y: top, width: columns * size, height: rows * size, fill: "#f1f3f6", stroke: "#d0d5dd" })];
  for (const cell of archive.cells) {
    const t = high > low && cell.fitness !== null ? (cell.fitness - low) / (high - low) : 1;
    const link = svgEl("a", { href: `/individual/${cell.id}`, class: "cell", "data-id": cell.id });
    link.append(
      svgEl("rect", {
        x: left + cell.column * size, y: top + (rows - 1 - cell.row) * size,
        width: size, height: size, fill: viridis(t), stroke: "#fff", "stroke-width": size > 8 ? 0.5 : 0,
      }),
      svgEl("title", {}, `elite #${cell.id} · fitness ${fmt(cell.fitness)}`),
    );
    shown.push(link);
  }
  const [x0, x1] = [archive.edges[0][0], archive.edges[0][columns]];
  shown.push(
    svgEl("text", { x: left, y: top + rows * size + 14, "font-size": 11 }, fmt(x0, 2)),
    svgEl("text", { x: left + columns * size, y: top + rows * size + 14, "font-size": 11, "text-anchor": "end" }, fmt(x1, 2)),
    svgEl("text", { x: left + columns * size / 2, y: top + rows * size + 32, "font-size": 12, "text-anchor": "middle" }, archive.labels[0]),
  );
  if (archive.edges.length > 1) {
    const [y0, y1] = [archive.edges[1][0], archive.edges[1][rows]];
    shown.push(
      svgEl("text", { x: left - 4, y: top + rows * size, "font-size": 11, "text-anchor": "end" }, fmt(y0, 2)),
      svgEl("text", { x: left - 4, y: top + 10, "font-size": 11, "text-anchor": "end" }, fmt(y1, 2)),
      svgEl("text", { x: 14, y: top + rows * size / 2, "font-size": 12, "text-anchor": "middle",
        transform: `rotate(-90 14 ${top + rows * size / 2})` }, archive.labels[1]),
    );
  }
  svg.replaceChildren(...shown);
}

async function refreshArchive() {
  const { archive } = await getJSON("/api/archive");
  if (!archive) return;
  document.getElementById("archive-panel").hidden = false;
  document.getElementById("archive-stats").textContent =
    `${archive.elites} of ${archive.total_cells} cells · coverage ${(100 * archive.coverage).toFixed(1)} % · QD-score ${fmt(archive.qd_score, 4)}` +
    (archive.exact ? "" : " · shown over the first two measures (each shown cell: the best elite in it)");
  drawArchive(archive);
  document.getElementById("qd-plot").src = `/plot/qd.svg?v=${encodeURIComponent(state.version)}`;
}

function refreshMeasures() {
  const chosen = [...state.measures].join(",");
  document.getElementById("measures-plot").src =
    `/plot/measures.svg?m=${encodeURIComponent(chosen)}&v=${encodeURIComponent(state.version)}`;
}

// missing values last either way, ties by id: the order the server's pages have too
function sortValue(row, key) {
  if (key === "parents") {  // by the first parent, then the second (none: first)
    return row.parents.length ? [row.parents[0], row.parents.length > 1 ? row.parents[1] : -1] : null;
  }
  return key.startsWith("env:") ? (row.environments || {})[key.slice(4)] : row[key];
}

function compare(x, y) {
  if (Array.isArray(x)) {
    for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) return x[i] < y[i] ? -1 : 1;
    return 0;
  }
  return x === y ? 0 : (x < y ? -1 : 1);
}

function sortedRows() {
  let rows = state.rows;
  if (document.getElementById("survivors-only").checked && state.lastMembers) {
    rows = rows.filter((r) => state.lastMembers.has(r.id));
  }
  const key = state.sortKey;
  return [...rows].sort((a, b) => {
    const x = sortValue(a, key), y = sortValue(b, key);
    if (x === null || x === undefined) return (y === null || y === undefined) ? a.id - b.id : 1;
    if (y === null || y === undefined) return -1;
    return compare(x, y) * state.sortDir || a.id - b.id;
  });
}

// the table while it fits in a page: every row, sorted and filtered here at once; a longer
// one: the page asked for, in the order asked for, ordered and filtered by the server
async function loadTable() {
  const survivors = state.paged && document.getElementById("survivors-only").checked;
  const order = state.sortDir < 0 ? "desc" : "asc";
  const page = await getJSON(`/api/table?sort=${encodeURIComponent(state.sortKey)}&order=${order}`
    + `&offset=${state.paged ? state.offset : 0}&limit=${PAGE_ROWS}${survivors ? "&survivors=1" : ""}`);
  state.rows = page.rows;
  state.total = page.total;
  state.offset = page.offset;
  showTable();
}

function turnPage(step) {
  state.offset = Math.max(0, state.offset + step * PAGE_ROWS);
  loadTable();
}

function showTable() {
  const body = document.querySelector("#individuals tbody");
  const rows = state.paged ? state.rows : sortedRows();
  body.replaceChildren(...rows.map((row) => {
    const tr = el("tr", { "data-id": String(row.id) },
      el("td", {}, el("img", { class: "thumb", loading: "lazy", alt: `body of ${row.id}`, src: `/body/${row.id}.png` })),
      el("td", { class: "num", text: String(row.id) }),
      el("td", { class: "num", text: String(row.generation) }),
      el("td", { class: "num", text: fmt(row.fitness) }),
      ...(state.environments || []).map((e) => el("td", { class: "num", text: fmt((row.environments || {})[e]) })),
      el("td", { class: `status-${row.status}`, text: row.status === "dead" && row.message ? `dead (${row.message})` : row.status }),
      el("td", { class: "num", text: fmt(row.size) }),
      el("td", { class: "num", text: fmt(row.hinges) }),
      el("td", { text: row.parents.join(", ") || "–" }),
      el("td", {}, row.status === "rejected" ? "" : el("a", {
        class: "play", href: `/individual/${row.id}?replay`, title: `replay ${row.id} in 3D`,
        "aria-label": `replay ${row.id} in 3D`, text: "▶",
      })),
    );
    tr.addEventListener("click", (event) => {
      if (!event.target.closest("a")) window.location.href = `/individual/${row.id}`;
    });
    return tr;
  }));
  const pager = document.getElementById("pager");
  if (pager) pager.hidden = !state.paged;
  if (state.paged) {
    const first = rows.length ? state.offset + 1 : 0;
    document.getElementById("count").textContent = `(${first}–${state.offset + rows.length} of ${state.total})`;
    document.getElementById("previous").disabled = state.offset === 0;
    document.getElementById("next").disabled = state.offset + rows.length >= state.total;
  } else {
    document.getElementById("count").textContent = `(${rows.length} of ${state.total ?? state.rows.length})`;
  }
  for (const th of document.querySelectorAll("#individuals th")) {
    th.classList.toggle("asc", th.dataset.key === state.sortKey && state.sortDir > 0);
    th.classList.toggle("desc", th.dataset.key === state.sortKey && state.sortDir < 0);
  }
}

// a run with environments: a column of fitness per environment after the (consolidated) one
function environmentColumns(summary) {
  if (state.environments !== undefined) return;
  state.environments = summary.environments || [];
  const after = document.querySelector('#individuals th[data-key="fitness"]');
  if (state.environments.length) after.textContent = `fitness (${summary.front})`;
  for (const e of [...state.environments].reverse()) {
    const th = el("th", { "data-key": `env:${e}`, text: e, title: `fitness in ${e}` });
    th.addEventListener("click", () => {
      state.sortDir = state.sortKey === th.dataset.key ? -state.sortDir : -1;
      state.sortKey = th.dataset.key;
      reorder();
    });
    after.after(th);
  }
}

// a new order or filter: sorted here, or (a paged table) the first page of it from the server
function reorder() {
  if (!state.paged) { showTable(); return; }
  state.offset = 0;
  loadTable();
}

function setUpTable() {
  for (const th of document.querySelectorAll("#individuals th:not(.nosort)")) {
    th.addEventListener("click", () => {
      const key = th.dataset.key;
      state.sortDir = state.sortKey === key ? -state.sortDir : (key === "fitness" ? -1 : 1);
      state.sortKey = key;
      reorder();
    });
  }
  document.getElementById("survivors-only").addEventListener("change", reorder);
  const previous = document.getElementById("previous");
  if (previous) {
    previous.addEventListener("click", () => turnPage(-1));
    document.getElementById("next").addEventListener("click", () => turnPage(1));
  }
}

async function pollExperiment() {
  try {
    const summary = await getJSON("/api/summary");
    showHeader(summary);
    measureChoice(summary);
    environmentColumns(summary);
    if (summary.version !== state.version) {
      state.version = summary.version;
      showCards(summary);
      const last = summary.generations[summary.generations.length - 1];
      state.lastMembers = last ? new Set(last.members) : null;
      state.paged = summary.individuals > PAGE_ROWS;
      await loadTable();
      refreshPlots();
      if (summary.algorithm === "map_elites") await refreshArchive();
      document.body.dataset.version = summary.version;
    }
  } catch (error) {
    document.getElementById("updated").textContent = `cannot reach the dashboard: ${error.message}`;
  }
  setTimeout(pollExperiment, POLL_MS);
}

// --- an individual's page -----------------------------------------------------------------
function individualId() {
  return Number(window.location.pathname.split("/").filter(Boolean).pop());
}

function keyValues(table, values) {
  table.replaceChildren(...Object.entries(values).map(([k, v]) =>
    el("tr", {}, el("td", { text: k }), el("td", { class: "num", text: fmt(v) }))));
}

function showAncestry(individual) {
  const box = document.getElementById("ancestry");
  const byGeneration = new Map();
  for (const a of individual.ancestry) {
    if (!byGeneration.has(a.generation)) byGeneration.set(a.generation, []);
    byGeneration.get(a.generation).push(a);
  }
  const generations = [...byGeneration.keys()].sort((x, y) => y - x);
  const word = individual.life ? "birth" : "generation";  // an online robot's is its birth's number
  box.replaceChildren(...generations.map((g) => el("div", { class: "generation", "data-generation": String(g) },
    el("span", { text: `${word} ${g}` }),
    ...byGeneration.get(g).map((a) => {
      const chip = el("a", { class: a.id === individual.id ? "chip self" : "chip", href: `/individual/${a.id}`, "data-id": String(a.id) },
        `#${a.id} `, el("small", { text: `${fmt(a.fitness, 4)}${a.parents.length ? " ← " + a.parents.join(", ") : ""}` }));
      return chip;
    }))));
}

async function showIndividual() {
  const id = individualId();
  document.getElementById("individual-id").textContent = String(id);
  const [summary, individual] = await Promise.all([getJSON("/api/summary"), getJSON(`/api/individual/${id}`)]);
  showHeader(summary);
  document.title = `${summary.name} · individual ${id}`;
  const first = individual.survived[0], last = individual.survived[individual.survived.length - 1];
  const survived = first === undefined ? "none"
    : first === last ? `generation ${first}` : `generations ${first}–${last}`;
  const life = individual.life;  // an online robot's life in its arena
  document.getElementById("facts").replaceChildren(
    card(life ? "best fitness of its life" : individual.environments ? "consolidated fitness" : "fitness", fmt(individual.fitness)),
    ...Object.entries(individual.environments || {}).map(([e, f]) => card(`fitness in ${e}`, fmt(f))),
    card("status", individual.status, null, individual.message),
    ...(life ? [
      card("born", `birth ${life.birth}, t = ${fmt(life.born, 1)} s`, null, `run ${life.run}, robot ${life.robot}`),
      card("death", life.died === null ? "still alive" : `t = ${fmt(life.died, 1)} s`, null, life.cause || ""),
    ] : [
      card("born in generation", String(individual.generation)),
      card("survived", survived),
    ]),
    card("parents", individual.parents.join(", ") || "–"),
    card("children", individual.children.join(", ") || "–"),
    ...(life ? [] : [card("evaluation", `${fmt(individual.seconds, 2)} s`)]),
  );
  document.getElementById("body").src = `/body/${id}.png`;
  document.getElementById("brain").src = `/brain/${id}.png`;
  keyValues(document.getElementById("morphology"), individual.morphology);
  keyValues(document.getElementById("behaviour"), individual.behaviour);
  document.getElementById("phenotype").textContent = individual.phenotype;
  showAncestry(individual);
  showPath(individual);
  const button = document.getElementById("replay");
  if (individual.status === "rejected") {
    button.disabled = true;
    document.getElementById("replay-state").textContent = "never simulated: its parts intersect";
  }
  button.addEventListener("click", () => startReplay(id));
  const current = summary.replay;
  if (current.individual === id && current.state !== "idle") followReplay(id);
  else if (new URLSearchParams(window.location.search).has("replay") && !button.disabled) {
    startReplay(id);  // the table's ▶: replay at once
  }
}

// its path seen from above over the experiment's terrain: simulated again, so it takes a moment
async function showPath(individual) {
  const panel = document.getElementById("path-panel");
  if (individual.life || individual.status === "rejected") {  // an online robot: see the map
    panel.hidden = true;
    return;
  }
  getJSON("/api/terrain").then((ground) => {
    document.getElementById("ground").textContent = `on ${ground.label}`;
  }).catch(() => {});
  const note = document.getElementById("path-state");
  const response = await fetch(`/plot/trajectory/${individual.id}.svg`);
  if (!response.ok) {
    const body = await response.json().catch(() => ({}));
    note.textContent = body.error || response.statusText;
    return;
  }
  const image = document.getElementById("path");
  image.src = URL.createObjectURL(await response.blob());
  image.hidden = false;
  note.textContent = "";
  panel.dataset.shown = "1";
}

async function startReplay(id) {
  document.getElementById("replay").disabled = true;
  const response = await fetch(`/api/replay/${id}`, { method: "POST", headers: { "X-Revolve": "1" } });
  if (!response.ok) {
    const body = await response.json().catch(() => ({}));
    document.getElementById("replay-state").textContent = body.error || response.statusText;
    document.getElementById("replay").disabled = false;
    return;
  }
  followReplay(id);
}

async function followReplay(id) {
  const label = document.getElementById("replay-state");
  const area = document.getElementById("replay-area");
  const replay = await getJSON("/api/replay");
  label.textContent = replay.message;
  document.body.dataset.replay = replay.state;
  if (replay.individual !== id) { document.getElementById("replay").disabled = false; return; }
  if (replay.state === "viewer") {
    if (!area.querySelector("iframe")) {
      area.replaceChildren(el("iframe", { src: "/viewer/", title: `replay of ${id}`, allow: "cross-origin-isolated" }));
      document.getElementById("replay-full").hidden = false;
    }
  } else if (replay.state === "video") {
    if (!area.querySelector("video")) {
      area.replaceChildren(el("video", { src: replay.video, controls: "", autoplay: "", muted: "", loop: "" }));
    }
  } else if (replay.state === "failed") {
    area.replaceChildren();
    document.getElementById("replay").disabled = false;
    return;
  }
  document.getElementById("replay").disabled = replay.state === "starting" || replay.state === "rendering";
  setTimeout(() => followReplay(id), POLL_MS);
}

if (document.body.dataset.page === "experiment") {
  setUpTable();
  pollExperiment();
} else if (document.body.dataset.page === "individual") {
  showIndividual().catch((error) => {
    document.getElementById("facts").replaceChildren(el("p", { text: String(error.message) }));
  });
}
