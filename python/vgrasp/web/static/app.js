// vgrasp serve: the page. Plain JavaScript, no build step, no external resources.
// Image-frame pixels everywhere: x right, y down, pixel centres at integer coordinates.
"use strict";

const COLOURS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd"]; // thumb, index, middle, ring
const CONTOUR = "#ffbf00";
const NAMES = ["thumb", "index", "middle", "ring"];
const SVGNS = "http://www.w3.org/2000/svg";
const $ = (id) => document.getElementById(id);

const state = {
  info: null,
  source: null,      // {kind: "object"|"camera"|"upload", name, camera, file, width, height, url}
  seed: null,        // [x, y] of the last click
  plan: null,        // the last /api/plan answer
  s: null,           // the contacts' s values shown (dragged or planned)
  cum: null,         // cumulative arc length of the contour (closed), for dragging
  drag: null,        // finger being dragged
  quality: { busy: false, pending: null },
  timings: [],       // click-to-drawing times (ms), read by the benchmark
  planSeq: 0,
};
window.vgraspState = state;

function el(name, attrs, parent) {
  const e = document.createElementNS(SVGNS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (parent) parent.appendChild(e);
  return e;
}

function setState(s) { document.body.dataset.state = s; }

function showError(msg) {
  const e = $("error");
  e.textContent = msg;
  e.hidden = !msg;
}

async function fetchJSON(url, opts) {
  const r = await fetch(url, opts);
  let body = null;
  try { body = await r.json(); } catch (_) { body = { error: `HTTP ${r.status}: the answer is not JSON` }; }
  if (!r.ok) throw new Error(body && body.error ? body.error : `HTTP ${r.status}`);
  return body;
}

// ---------------------------------------------------------------- start-up
async function init() {
  const info = await fetchJSON("/api/info");
  state.info = info;
  const sel = $("object-select");
  for (const name of Object.keys(info.objects)) {
    const o = document.createElement("option");
    o.value = name; o.textContent = name.replace("_", " ");
    sel.appendChild(o);
  }
  sel.value = "hexagon";
  const st = info.settings;
  $("set-random_seed").value = st.ga.random_seed;
  $("set-population").value = st.ga.population;
  $("set-generations").value = st.ga.generations;
  $("set-fingertip_fit").checked = !!st.quality.fingertip_fit;
  $("set-flood_tolerance").value = st.vision.flood_tolerance;
  $("set-force_limit").value = st.hand.force_limit;
  makeMarkers();
  sel.addEventListener("change", () => { $("file-input").value = ""; loadObject(); });
  $("camera-seed").addEventListener("change", () => { $("file-input").value = ""; loadObject(); });
  $("file-input").addEventListener("change", (ev) => { if (ev.target.files[0]) loadUpload(ev.target.files[0]); });
  const drop = $("drop");
  drop.addEventListener("dragover", (ev) => { ev.preventDefault(); drop.classList.add("over"); });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", (ev) => {
    ev.preventDefault(); drop.classList.remove("over");
    if (ev.dataTransfer.files[0]) loadUpload(ev.dataTransfer.files[0]);
  });
  const stage = $("stage");
  stage.addEventListener("click", onClick);
  stage.addEventListener("pointermove", onDragMove);
  stage.addEventListener("pointerup", onDragEnd);
  stage.addEventListener("pointercancel", onDragEnd);
  $("replan").addEventListener("click", () => { if (state.seed) plan(state.seed, performance.now()); });
  $("simulate").addEventListener("click", simulate);
  $("pb-slider").addEventListener("input", () => showFrame(+$("pb-slider").value));
  $("pb-play").addEventListener("click", togglePlay);
  await loadObject();
}

function makeMarkers() {
  const defs = $("markers");
  COLOURS.forEach((c, i) => {
    const m = el("marker", { id: `arrow${i}`, viewBox: "0 0 10 10", refX: "8", refY: "5", markerWidth: "5",
      markerHeight: "5", orient: "auto-start-reverse" }, defs);
    el("path", { d: "M0,0 L10,5 L0,10 z", fill: c, stroke: "white", "stroke-width": "1" }, m);
  });
}

function loadImage(url) {
  return new Promise((resolve, reject) => {
    const img = new Image();
    img.onload = () => resolve(img);
    img.onerror = () => reject(new Error("the browser cannot show this image"));
    img.src = url;
  });
}

function setPicture(url, w, h) {
  const pic = $("picture");
  pic.setAttribute("href", url);
  pic.setAttribute("width", w);
  pic.setAttribute("height", h);
  $("stage").setAttribute("viewBox", `-0.5 -0.5 ${w} ${h}`);
  clearOverlay();
}

async function loadObject() {
  const name = $("object-select").value;
  const cam = $("camera-seed").value.trim();
  const url = `/api/objects/${encodeURIComponent(name)}.png` + (cam !== "" ? `?camera=${encodeURIComponent(cam)}` : "");
  setState("loading");
  try {
    const r = await fetch(url);
    if (!r.ok) { const b = await r.json(); throw new Error(b.error); }
    const blobUrl = URL.createObjectURL(await r.blob());
    const img = await loadImage(blobUrl);
    state.source = cam !== "" ? { kind: "camera", name, camera: cam } : { kind: "object", name };
    state.source.width = img.naturalWidth; state.source.height = img.naturalHeight;
    setPicture(blobUrl, img.naturalWidth, img.naturalHeight);
    $("source-label").textContent = cam !== "" ? `${name}, simulated camera (trial seed ${cam})` : `${name}, rendered`;
    showError("");
    setState("ready");
  } catch (e) { showError(e.message); setState("error"); }
}

async function loadUpload(file) {
  setState("loading");
  const url = URL.createObjectURL(file);
  let w = 640, h = 480, shown = true;
  try {
    const img = await loadImage(url);
    w = img.naturalWidth; h = img.naturalHeight;
  } catch (_) { shown = false; }
  state.source = { kind: "upload", file, name: file.name, width: w, height: h };
  setPicture(shown ? url : "", w, h);
  $("source-label").textContent = `upload: ${file.name} (${w}×${h})`;
  showError(shown ? "" : "the browser cannot show this file; click anyway to see what the server says");
  setState("ready");
}

// ---------------------------------------------------------------- planning
function toImage(ev) {
  const svg = $("stage");
  const p = svg.createSVGPoint();
  p.x = ev.clientX; p.y = ev.clientY;
  const q = p.matrixTransform(svg.getScreenCTM().inverse());
  return [q.x, q.y];
}

function onClick(ev) {
  if (state.justDragged) { state.justDragged = false; return; }
  if (ev.target.classList && ev.target.classList.contains("contact-hit")) return;
  const t0 = performance.now();
  const [x, y] = toImage(ev);
  plan([Math.round(x * 10) / 10, Math.round(y * 10) / 10], t0);
}

function settingsToml() {
  // Only what differs from the server's settings, so that an untouched page plans exactly as the server would.
  const st = state.info.settings;
  const ga = [], q = [], v = [], hand = [];
  const num = (id) => Number($(id).value);
  if ($("set-random_seed").value !== "" && num("set-random_seed") !== st.ga.random_seed) ga.push(`random_seed = ${Math.trunc(num("set-random_seed"))}`);
  if ($("set-population").value !== "" && num("set-population") !== st.ga.population) ga.push(`population = ${Math.trunc(num("set-population"))}`);
  if ($("set-generations").value !== "" && num("set-generations") !== st.ga.generations) ga.push(`generations = ${Math.trunc(num("set-generations"))}`);
  if ($("set-fingertip_fit").checked !== !!st.quality.fingertip_fit) q.push(`fingertip_fit = ${$("set-fingertip_fit").checked}`);
  if ($("set-flood_tolerance").value !== "" && num("set-flood_tolerance") !== st.vision.flood_tolerance) v.push(`flood_tolerance = ${Math.trunc(num("set-flood_tolerance"))}`);
  if ($("set-force_limit").value !== "" && num("set-force_limit") !== st.hand.force_limit) {
    const f = num("set-force_limit");
    hand.push(`force_limit = ${Number.isInteger(f) ? f.toFixed(1) : f}`);
  }
  let t = "";
  if (ga.length) t += "[ga]\n" + ga.join("\n") + "\n";
  if (q.length) t += "[quality]\n" + q.join("\n") + "\n";
  if (v.length) t += "[vision]\n" + v.join("\n") + "\n";
  if (hand.length) t += "[hand]\n" + hand.join("\n") + "\n";
  return t;
}

async function plan(seed, t0) {
  const src = state.source;
  if (!src) return;
  state.seed = seed;
  const seq = ++state.planSeq;
  const fd = new FormData();
  if (src.kind === "upload") fd.append("image", src.file, src.name);
  else fd.append("object", src.name);
  if (src.kind === "camera") fd.append("camera", src.camera);
  fd.append("seed", `${seed[0]},${seed[1]}`);
  const toml = settingsToml();
  if (toml) fd.append("config", toml);
  setState("planning");
  let data;
  try {
    data = await fetchJSON("/api/plan", { method: "POST", body: fd });
  } catch (e) {
    if (seq !== state.planSeq) return;
    state.plan = null;
    clearOverlay();
    drawSeed(seed);
    showError(e.message);
    setState("error");
    return;
  }
  if (seq !== state.planSeq) return; // a later click won
  showError("");
  state.plan = data;
  state.s = data.grasp.s.slice();
  state.cum = arcLengths(data.object.contour);
  draw();
  showNumbers(data.grasp, data.feasible);
  showTiming(data.timing_ms);
  const blob = new Blob([JSON.stringify(data, null, 1)], { type: "application/json" });
  const a = $("download-json");
  a.href = URL.createObjectURL(blob); a.classList.remove("disabled");
  const b = $("download-png");
  b.href = `/api/plans/${data.plan_id}/figure.png`; b.classList.remove("disabled");
  $("replan").disabled = false;
  requestAnimationFrame(() => {
    const ms = performance.now() - t0;
    state.timings.push(ms);
    $("stage").dataset.planId = data.plan_id;
    $("stage").dataset.clickMs = ms.toFixed(1);
    setState("drawn");
  });
}

function fmt(x, d = 4) { return x === null || x === undefined ? "–" : Number(x).toFixed(d); }

function showNumbers(g, feasible) {
  $("q-value").textContent = fmt(g.quality);
  for (let i = 0; i < 5; i++) $(`g${i + 1}`).textContent = fmt(g.g[i]);
  const hasEps = g.epsilon !== undefined && g.epsilon !== null;
  $("epsilon-row").hidden = !hasEps;
  $("epsilon").textContent = hasEps ? fmt(g.epsilon) : "–";
  $("feasible").textContent = feasible ? "yes" : "no (Q = 0)";
  $("forces").textContent = g.forces.map((m) => fmt(m, 2)).join(" ");
}

function showTiming(t) {
  const tab = $("timing");
  tab.innerHTML = "";
  const rows = Object.entries(t || {});
  for (const [k, v] of rows) {
    const tr = document.createElement("tr");
    tr.innerHTML = `<th>${k === "server" ? "server (whole request)" : k} ms</th><td>${fmt(v, 2)}</td>`;
    tab.appendChild(tr);
  }
}

// ---------------------------------------------------------------- drawing
function clearOverlay() { $("overlay").innerHTML = ""; }

function drawSeed(seed) {
  const ov = $("overlay");
  el("circle", { cx: seed[0], cy: seed[1], r: 4, fill: "none", stroke: "#ff00ff", "stroke-width": 1.5,
    "vector-effect": "non-scaling-stroke", class: "seed" }, ov);
}

function pts(a) { return a.map((p) => `${p[0]},${p[1]}`).join(" "); }

function draw() {
  const d = state.plan;
  const ov = $("overlay");
  clearOverlay();
  const o = d.object;
  const ns = { "vector-effect": "non-scaling-stroke" };
  el("polygon", { points: pts(o.contour), fill: "none", stroke: CONTOUR, "stroke-width": 1.6, class: "contour", ...ns }, ov);
  const c = o.centroid;
  el("path", { d: `M${c[0] - 6},${c[1]} h12 M${c[0]},${c[1] - 6} v12`, stroke: CONTOUR, "stroke-width": 2,
    id: "centroid", "data-x": c[0], "data-y": c[1], ...ns }, ov);
  d.hand.fingers.forEach((f, i) => {
    const col = COLOURS[i];
    el("polygon", { points: pts(f.range_polygon), fill: "none", stroke: col, "stroke-width": 1, "stroke-dasharray": "5 4",
      opacity: 0.75, class: "range", ...ns }, ov);
    const r = f.range_centre;
    el("path", { d: `M${r[0] - 4},${r[1] - 4} l8,8 M${r[0] - 4},${r[1] + 4} l8,-8`, stroke: col, "stroke-width": 1.2,
      class: "range-centre", ...ns }, ov);
    el("circle", { cx: f.start[0], cy: f.start[1], r: 5, fill: col, stroke: "white", "stroke-width": 1,
      class: "start", "data-finger": i, ...ns }, ov);
  });
  const trajG = el("g", { id: "trajectories" }, ov);
  if (d.feasible) {
    d.trajectories.forEach((tr, i) => {
      if (!tr.length) return;
      const k = d.precontact_index[i];
      const col = COLOURS[i];
      el("polyline", { points: pts(tr.slice(0, k + 1)), fill: "none", stroke: col, "stroke-width": 1.4, class: "trajectory", ...ns }, trajG);
      el("polyline", { points: pts(tr.slice(k)), fill: "none", stroke: col, "stroke-width": 2.6, class: "approach", ...ns }, trajG);
      const tip = tr[tr.length - 1];
      el("circle", { cx: tip[0], cy: tip[1], r: d.hand.fingers[i].tip_radius, fill: "none", stroke: col,
        "stroke-width": 1.3, class: "tip", ...ns }, trajG);
    });
  }
  el("g", { id: "contacts" }, ov);
  drawContacts(d.grasp, d.feasible);
}

function maxRadius() {
  const d = state.plan, c = d.object.centroid;
  let m = 1;
  for (const p of d.object.contour) m = Math.max(m, Math.hypot(p[0] - c[0], p[1] - c[1]));
  return m;
}

function drawContacts(g, feasible) {
  const d = state.plan;
  const grp = $("contacts");
  grp.innerHTML = "";
  const ns = { "vector-effect": "non-scaling-stroke" };
  const c = d.object.centroid;
  const scale = 0.18 * maxRadius();
  g.contacts.forEach((p, i) => {
    const col = COLOURS[i];
    const n = g.inward_normals[i];
    el("line", { x1: p[0], y1: p[1], x2: p[0] + n[0] * scale * 0.8, y2: p[1] + n[1] * scale * 0.8, stroke: "white",
      "stroke-width": 1.2, "stroke-dasharray": "2 3", class: "normal", ...ns }, grp);
    if (feasible || g.forces_feasible) {
      let ux = c[0] - p[0], uy = c[1] - p[1];
      const L = Math.hypot(ux, uy) || 1;
      ux /= L; uy /= L;
      const len = scale * g.forces[i] * 1.6;
      el("line", { x1: p[0], y1: p[1], x2: p[0] + ux * len, y2: p[1] + uy * len, stroke: col, "stroke-width": 2.4,
        "marker-end": `url(#arrow${i})`, class: "force", "data-finger": i, ...ns }, grp);
    }
    el("circle", { cx: p[0], cy: p[1], r: 4, fill: col, stroke: "white", "stroke-width": 1, class: "contact",
      "data-finger": i, ...ns }, grp);
    const hit = el("circle", { cx: p[0], cy: p[1], r: 9, fill: "transparent", class: "contact-hit", "data-finger": i }, grp);
    hit.addEventListener("pointerdown", (ev) => onDragStart(ev, i));
  });
}

// ---------------------------------------------------------------- dragging a contact
function arcLengths(contour) {
  const cum = [0];
  for (let i = 1; i <= contour.length; i++) {
    const a = contour[i - 1], b = contour[i % contour.length];
    cum.push(cum[i - 1] + Math.hypot(b[0] - a[0], b[1] - a[1]));
  }
  return cum;
}

// s of the contour point nearest to (x, y): normalised arc length, as the core's alpha(s).
function nearestS(x, y) {
  const con = state.plan.object.contour, cum = state.cum, n = con.length, total = cum[n];
  let best = Infinity, bestS = 0;
  for (let i = 0; i < n; i++) {
    const a = con[i], b = con[(i + 1) % n];
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const L2 = dx * dx + dy * dy;
    let t = L2 > 0 ? ((x - a[0]) * dx + (y - a[1]) * dy) / L2 : 0;
    t = Math.max(0, Math.min(1, t));
    const px = a[0] + t * dx, py = a[1] + t * dy;
    const dist = (px - x) * (px - x) + (py - y) * (py - y);
    if (dist < best) { best = dist; bestS = (cum[i] + t * Math.sqrt(L2)) / total; }
  }
  return bestS % 1;
}

function onDragStart(ev, finger) {
  if (!state.plan) return;
  ev.preventDefault();
  ev.stopPropagation();
  state.drag = finger;
  $("stage").setPointerCapture(ev.pointerId);
  const t = $("trajectories");
  if (t) t.setAttribute("opacity", "0.25"); // the planned paths no longer match
}

function onDragMove(ev) {
  if (state.drag === null || !state.plan) return;
  const [x, y] = toImage(ev);
  state.s[state.drag] = nearestS(x, y);
  requestQuality(state.s.slice());
}

function onDragEnd(ev) {
  if (state.drag === null) return;
  state.drag = null;
  state.justDragged = true;
  setTimeout(() => { state.justDragged = false; }, 0);
  try { $("stage").releasePointerCapture(ev.pointerId); } catch (_) { /* already released */ }
}

async function requestQuality(s) {
  const q = state.quality;
  if (q.busy) { q.pending = s; return; }
  q.busy = true;
  const planId = state.plan.plan_id;
  try {
    const g = await fetchJSON("/api/quality", { method: "POST", headers: { "Content-Type": "application/json" },
      body: JSON.stringify({ plan_id: planId, s }) });
    if (state.plan && state.plan.plan_id === planId) {
      drawContacts(g, g.feasible);
      showNumbers(g, g.feasible);
      $("stage").dataset.qualitySeq = String((+$("stage").dataset.qualitySeq || 0) + 1);
    }
  } catch (e) { showError(e.message); }
  q.busy = false;
  if (q.pending) { const next = q.pending; q.pending = null; requestQuality(next); }
}

// ---------------------------------------------------------------- simulation and playback
const sim = { job: null, timer: null, frame: 0, playing: null };

async function simulate() {
  const name = $("object-select").value;
  const seed = Math.trunc(Number($("camera-seed").value || $("set-random_seed").value || 1));
  $("simulate").disabled = true;
  $("sim-progress").hidden = false;
  $("sim-result").textContent = "";
  $("playback").hidden = true;
  $("playback").dataset.ready = "0";
  try {
    const body = { object: name, random_seed: seed };
    const toml = settingsToml();
    if (toml) body.config = toml;
    const job = await fetchJSON("/api/simulate", { method: "POST", headers: { "Content-Type": "application/json" },
      body: JSON.stringify(body) });
    sim.job = job.id;
    poll();
  } catch (e) {
    $("sim-result").textContent = e.message;
    $("simulate").disabled = false;
    $("sim-progress").hidden = true;
  }
}

async function poll() {
  let job;
  try { job = await fetchJSON(`/api/jobs/${sim.job}`); } catch (e) {
    $("sim-result").textContent = e.message; $("simulate").disabled = false; return;
  }
  const t = job.progress.sim_time_s;
  $("sim-bar").value = Math.min(t, 13);
  $("sim-text").textContent = `${job.state}: ${t.toFixed(1)} s simulated (a trial is about 13 s)`;
  if (job.state === "queued" || job.state === "running") { setTimeout(poll, 150); return; }
  $("simulate").disabled = false;
  $("sim-progress").hidden = true;
  if (job.state === "failed") { $("sim-result").textContent = job.error; return; }
  const tr = job.trial;
  $("sim-result").textContent = `${tr.outcome.result}: lift ${fmt(tr.outcome.lift_height_mm, 1)} mm, ` +
    `${tr.timing.sim_s} s simulated in ${tr.timing.wall_s} s`;
  $("sim-result").dataset.result = tr.outcome.result;
  showPlayback(job);
}

function showPlayback(job) {
  sim.pb = job.playback; sim.trial = job.trial; sim.id = job.id;
  const n = sim.pb.frame_t_s.length;
  $("pb-slider").max = Math.max(0, n - 1);
  $("pb-slider").value = 0;
  const phases = sim.trial.phases;
  const end = Math.max(...sim.pb.force_t_s, ...phases.map((p) => p.end_s), 1e-6);
  sim.end = end;
  const tl = $("pb-timeline"); tl.innerHTML = "";
  const list = $("pb-phases"); list.innerHTML = "";
  phases.forEach((p, i) => {
    const seg = document.createElement("div");
    seg.className = p.ok ? "ok" : "fail";
    seg.style.width = `${(100 * (p.end_s - p.start_s)) / end}%`;
    seg.title = `${p.name}: ${p.message}`;
    tl.appendChild(seg);
    const li = document.createElement("li");
    li.dataset.index = i;
    li.textContent = `${p.name} ${p.ok ? "ok" : "FAILED"} (${(p.end_s - p.start_s).toFixed(2)} s): ${p.message}`;
    list.appendChild(li);
  });
  drawForces();
  $("playback").hidden = false;
  showFrame(0);
  $("playback").dataset.ready = "1";
  $("playback").dataset.frames = String(n);
}

function drawForces() {
  const svg = $("pb-forces"); svg.innerHTML = "";
  const t = sim.pb.force_t_s, f = sim.pb.touch_n;
  let fmax = 0.1;
  for (const row of f) for (const v of row) fmax = Math.max(fmax, v);
  const W = 600, H = 160, X = (x) => (x / sim.end) * W, Y = (y) => H - 4 - (y / fmax) * (H - 14);
  for (let i = 0; i < 4; i++) {
    const p = t.map((x, k) => `${X(x).toFixed(1)},${Y(f[k][i]).toFixed(1)}`).join(" ");
    el("polyline", { points: p, fill: "none", stroke: COLOURS[i], "stroke-width": 1.5, class: "force-line",
      "vector-effect": "non-scaling-stroke" }, svg);
  }
  el("text", { x: 4, y: 12, "font-size": 11, fill: "#555" }, svg).textContent = `max ${fmax.toFixed(2)} N`;
  el("line", { id: "pb-cursor", x1: 0, x2: 0, y1: 0, y2: H, stroke: "#000", "stroke-width": 1,
    "vector-effect": "non-scaling-stroke" }, svg);
}

function showFrame(k) {
  if (!sim.pb || !sim.pb.frame_t_s.length) return;
  sim.frame = k;
  const t = sim.pb.frame_t_s[k];
  $("pb-frame").src = `/api/jobs/${sim.id}/frames/${k}.png`;
  $("pb-slider").value = k;
  const cur = sim.trial.phases.findIndex((p) => t >= p.start_s && t < p.end_s);
  $("pb-time").textContent = `t = ${t.toFixed(2)} s` + (cur >= 0 ? `  ${sim.trial.phases[cur].name}` : "");
  for (const li of $("pb-phases").children) li.classList.toggle("current", +li.dataset.index === cur);
  const x = (t / sim.end) * 600;
  const c = $("pb-cursor");
  if (c) { c.setAttribute("x1", x); c.setAttribute("x2", x); }
}

function togglePlay() {
  if (sim.playing) { clearInterval(sim.playing); sim.playing = null; $("pb-play").textContent = "Play"; return; }
  $("pb-play").textContent = "Pause";
  const n = sim.pb.frame_t_s.length;
  if (sim.frame >= n - 1) sim.frame = 0;
  sim.playing = setInterval(() => {
    if (sim.frame >= n - 1) { togglePlay(); return; }
    showFrame(sim.frame + 1);
  }, 1000 * sim.pb.frame_period_s);
}

init().catch((e) => { showError(e.message); setState("error"); });
