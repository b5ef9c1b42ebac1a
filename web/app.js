// OrthoGait's page: builds the analysis request from the form, runs it (synchronously, or as a
// job with progress for the slow "ga" fit), shows field errors in plain words, and plots the
// response with Plotly (hover values, zoom, legend toggles and PNG export from its mode bar).
"use strict";

const $ = (id) => document.getElementById(id);
const JOINTS = ["ankle", "knee", "hip"];
const SEGMENTS = ["trunk", "thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"];
const FIELD_WORDS = {
  "subject.height_m": "Height",
  "subject.mass_kg": "Mass",
  "kinematics": "Kinematics file",
  "options.stiffness.k_min_nm_per_rad": "Stiffness from",
  "options.stiffness.k_max_nm_per_rad": "Stiffness to",
  "options.stiffness.rest_angle_deg": "Rest angle",
};
let lastResult = null;
let cancelJob = null;

function number(id) {
  const v = $(id).value.trim();
  return v === "" ? NaN : Number(v);
}

async function buildRequest() {
  const heightRaw = number("height");
  const height = $("height-unit").value === "cm" ? heightRaw / 100 : heightRaw;
  const stiffness = {
    k_min_nm_per_rad: number("k-min"),
    k_max_nm_per_rad: number("k-max"),
    side: $("side").value,
    engagement: $("engagement").value,
    rest_angle_deg: $("rest-optimize").checked ? "optimize" : number("rest-angle"),
  };
  const request = {
    subject: { height_m: height, mass_kg: number("mass") },
    options: { model: $("model").value, fit: { method: $("fit-method").value }, stiffness },
  };
  const file = $("kinematics-file").files[0];
  if (file) {
    const ext = file.name.split(".").pop().toLowerCase();
    request.kinematics = { format: ext === "csv" ? "csv" : "mot", text: await file.text() };
  }
  return request;
}

// Numbers the browser could not read (empty or not numeric) are refused here, next to the field,
// before anything is sent; the server checks everything again.
function localErrors(request) {
  const errors = [];
  const check = (v, field) => {
    if (typeof v === "number" && !Number.isFinite(v)) errors.push({ field, message: "please enter a number" });
  };
  check(request.subject.height_m, "subject.height_m");
  check(request.subject.mass_kg, "subject.mass_kg");
  check(request.options.stiffness.k_min_nm_per_rad, "options.stiffness.k_min_nm_per_rad");
  check(request.options.stiffness.k_max_nm_per_rad, "options.stiffness.k_max_nm_per_rad");
  check(request.options.stiffness.rest_angle_deg, "options.stiffness.rest_angle_deg");
  return errors;
}

function clearErrors() {
  document.querySelectorAll(".field-error").forEach((e) => { e.textContent = ""; });
}

// The server's message names the field by its JSON path; say it in words next to the field.
function showError(err) {
  const field = err.field || "";
  let target = null;
  document.querySelectorAll(".field-error[data-field]").forEach((e) => {
    const f = e.dataset.field;
    if (f && (field === f || field.startsWith(f + ".") || field.startsWith(f + "["))) target = e;
  });
  const words = FIELD_WORDS[field] || field;
  let message = (err.message || "").replace(/'[^']*'/g, words || "this value");
  if (field === "subject.height_m" && $("height-unit").value === "cm")
    message = message.replace(/between ([\d.]+) and ([\d.]+)/, (m, a, b) => `between ${a * 100} and ${b * 100} cm`);
  (target || $("form-error")).textContent = message.charAt(0).toUpperCase() + message.slice(1);
}

async function postJson(path, body) {
  const res = await fetch(path, {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body),
  });
  let payload = null;
  try { payload = await res.json(); } catch (e) { payload = { error: { message: `the server answered ${res.status}`, field: "" } }; }
  return { status: res.status, payload };
}

function setBusy(busy, withProgress) {
  $("analyse").disabled = busy;
  $("cancel").hidden = !(busy && withProgress);
  $("progress").hidden = !(busy && withProgress);
  if (!busy) $("progress").value = 0;
}

async function runJob(request) {
  const { status, payload } = await postJson("api/v1/jobs", request);
  if (status !== 202) return { status, payload };
  const id = payload.id;
  let stopped = false;
  cancelJob = async () => { stopped = true; await fetch(`api/v1/jobs/${id}`, { method: "DELETE" }); };
  while (true) {
    await new Promise((r) => setTimeout(r, 200));
    const res = await fetch(`api/v1/jobs/${id}`);
    const job = await res.json();
    $("progress").value = job.progress || 0;
    $("status").textContent = `Fitting… ${Math.round(100 * (job.progress || 0))} %`;
    if (job.status === "done") return { status: 200, payload: job.result };
    if (job.status === "failed") return { status: 422, payload: { error: job.error } };
    if (job.status === "cancelled" || stopped) return { status: 499, payload: null };
  }
}

async function analyse(event) {
  event.preventDefault();
  clearErrors();
  const request = await buildRequest();
  const local = localErrors(request);
  if (local.length) { local.forEach(showError); return; }
  const asJob = request.options.fit.method === "ga";
  setBusy(true, asJob);
  $("status").textContent = asJob ? "Queued…" : "Analysing…";
  try {
    const { status, payload } = asJob ? await runJob(request) : await postJson("api/v1/analyses", request);
    if (status === 499) { $("status").textContent = "Cancelled."; return; }
    if (status !== 200) {
      showError(payload && payload.error ? payload.error : { message: `the server answered ${status}`, field: "" });
      $("status").textContent = "";
      return;
    }
    lastResult = payload;
    render(payload);
    $("status").textContent = "Done.";
  } catch (e) {
    showError({ message: "the server could not be reached", field: "" });
    $("status").textContent = "";
  } finally {
    cancelJob = null;
    setBusy(false, false);
  }
}

const plotConfig = { responsive: true, displaylogo: false, toImageButtonOptions: { format: "png", scale: 2 } };

function doubleSupportShapes(r, yref) {
  return r.phases.filter((p) => p.name === "double_support").map((p) => ({
    type: "rect", xref: "x", yref, x0: p.start_pct, x1: p.end_pct, y0: 0, y1: 1,
    fillcolor: "rgba(120,120,120,0.15)", line: { width: 0 }, layer: "below",
  }));
}

function renderMoments(r) {
  const x = r.percent_gait_cycle;
  const traces = [];
  JOINTS.forEach((joint, i) => {
    const axis = i === 0 ? "" : String(i + 1);
    const add = (y, name, style, visible) => traces.push({
      x, y, name: `${joint} ${name}`, xaxis: `x${axis}`, yaxis: `y${axis}`, mode: "lines",
      line: style, visible: visible === false ? "legendonly" : true, legendgroup: name,
    });
    if (r.moments.fitted_nm_per_kg) add(r.moments.fitted_nm_per_kg[`${joint}_r`], "fitted (right)", { color: "#1f5fa8" });
    add(r.moments.inverse_dynamics_nm_per_kg[`${joint}_r`], "inverse dynamics (right)", { color: "#e07b00", dash: "dot" });
    add(r.moments.inverse_dynamics_nm_per_kg[`${joint}_l`], "inverse dynamics (left)", { color: "#999" }, false);
    if (r.reference) add(r.reference.moments_nm_per_kg[`${joint}_r`], "Winter measured (right)", { color: "#2a9d3a", width: 3 });
  });
  const layout = {
    grid: { rows: 3, columns: 1, pattern: "independent" }, margin: { t: 20, r: 10 },
    xaxis3: { title: { text: "% gait cycle" } },
    yaxis: { title: { text: "ankle" } }, yaxis2: { title: { text: "knee" } },
    yaxis3: { title: { text: "hip" } }, legend: { orientation: "h", y: -0.15 },
  };
  Plotly.newPlot("plot-moments", traces, layout, plotConfig);
}

function renderGrf(r) {
  const x = r.percent_gait_cycle;
  const traces = [];
  [["fy_bw", "", "vertical"], ["fx_bw", "2", "horizontal"]].forEach(([c, axis, label]) => {
    const add = (y, name, color, extra) => traces.push(Object.assign({
      x, y, name: `${label} ${name}`, xaxis: `x${axis}`, yaxis: `y${axis}`, mode: "lines", line: { color }, legendgroup: name,
    }, extra || {}));
    add(r.grf.right[c], "right foot", "#1f5fa8");
    add(r.grf.left[c], "left foot", "#d62728");
    add(r.grf.total[c], "total", "#555", { line: { color: "#555", dash: "dot" }, visible: "legendonly" });
    if (r.reference) add(r.reference.grf_right_bw[c.replace("_bw", "")], "Winter measured right", "#2a9d3a", { line: { color: "#2a9d3a", width: 3 } });
  });
  const layout = {
    grid: { rows: 2, columns: 1, pattern: "independent" }, margin: { t: 20, r: 10 },
    shapes: doubleSupportShapes(r, "y domain").concat(doubleSupportShapes(r, "y2 domain").map((s) => Object.assign(s, { xref: "x2" }))),
    xaxis2: { title: { text: "% gait cycle" } }, yaxis: { title: { text: "vertical (BW)" } },
    yaxis2: { title: { text: "horizontal (BW)" } }, legend: { orientation: "h", y: -0.2 },
  };
  Plotly.newPlot("plot-grf", traces, layout, plotConfig);
}

function renderStiffness(r) {
  const s = r.stiffness;
  const [lo, hi] = s.within_1pct_k_nm_per_rad;
  const traces = [
    { x: s.curve.k_nm_per_rad, y: s.curve.j_nm_s, name: "J(K)", mode: "lines", line: { color: "#1f5fa8", width: 3 } },
    { x: [s.recommended_k_nm_per_rad], y: [s.j_min_nm_s], name: "minimum", mode: "markers",
      marker: { size: 12, color: "#d62728" } },
  ];
  const layout = {
    margin: { t: 20, r: 10 }, xaxis: { title: { text: "ankle stiffness K (N·m/rad)" } },
    yaxis: { title: { text: "J = Σ ∫|M| dt (N·m·s)" } },
    shapes: [{ type: "rect", xref: "x", yref: "paper", x0: lo, x1: hi, y0: 0, y1: 1,
               fillcolor: "rgba(31,95,168,0.12)", line: { width: 0 }, layer: "below" }],
    annotations: [{ x: s.recommended_k_nm_per_rad, y: s.j_min_nm_s, text: `K = ${s.recommended_k_nm_per_rad.toFixed(1)}`,
                    showarrow: true, arrowhead: 2, ay: -40 }],
    legend: { orientation: "h", y: -0.2 },
  };
  Plotly.newPlot("plot-stiffness", traces, layout, plotConfig);
}

function renderTracking(r) {
  const x = r.percent_gait_cycle;
  const traces = [];
  const colors = ["#555", "#1f5fa8", "#2a9d3a", "#e07b00", "#9467bd", "#8c564b", "#d62728"];
  SEGMENTS.forEach((seg, i) => {
    traces.push({ x, y: r.kinematics.reference[seg], name: `${seg} reference`, mode: "lines",
                  line: { color: colors[i], width: 4 }, opacity: 0.4, legendgroup: seg });
    if (r.kinematics.simulated)
      traces.push({ x, y: r.kinematics.simulated[seg], name: `${seg} simulated`, mode: "lines",
                    line: { color: colors[i], dash: "dot" }, legendgroup: seg });
  });
  const layout = { margin: { t: 20, r: 10 }, xaxis: { title: { text: "% gait cycle" } },
                   yaxis: { title: { text: "segment angle (degrees)" } }, legend: { orientation: "h", y: -0.2 } };
  Plotly.newPlot("plot-tracking", traces, layout, plotConfig);
}

function render(r) {
  $("results").hidden = false;
  const s = r.stiffness;
  $("recommended-k").textContent = s.recommended_k_nm_per_rad.toFixed(1);
  $("recommended-k-deg").textContent = s.recommended_k_nm_per_deg.toFixed(3);
  const [lo, hi] = s.within_1pct_k_nm_per_rad;
  $("recommended-detail").textContent =
    `Effort J falls from ${s.j_without_orthosis_nm_s.toFixed(1)} to ${s.j_min_nm_s.toFixed(1)} N·m·s ` +
    `(${s.reduction_pct.toFixed(1)} % less) and stays within 1 % of its minimum for K from ` +
    `${lo.toFixed(1)} to ${hi.toFixed(1)} N·m/rad. Rest angle ${s.rest_angle_deg.toFixed(1)}°, ` +
    (s.ankle_angle_offset_deg !== 0 ? "in Winter's published ankle angle." : "in your ankle angle.") +
    (r.fit && r.fit.deadline_hit ? " The moment fit hit the server's time limit and is not shown." : "");
  renderMoments(r);
  renderGrf(r);
  renderStiffness(r);
  renderTracking(r);
}

function download(name, type, text) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 0);
}

// One row per sample of the cycle.
function toCsv(r) {
  const cols = [["percent_gait_cycle", r.percent_gait_cycle], ["time_s", r.time_s]];
  for (const side of ["r", "l"]) for (const j of JOINTS) {
    cols.push([`${j}_${side}_inverse_dynamics_nm_per_kg`, r.moments.inverse_dynamics_nm_per_kg[`${j}_${side}`]]);
    if (r.moments.fitted_nm_per_kg) cols.push([`${j}_${side}_fitted_nm_per_kg`, r.moments.fitted_nm_per_kg[`${j}_${side}`]]);
  }
  for (const foot of ["right", "left"]) for (const c of ["fx_bw", "fy_bw"]) cols.push([`grf_${foot}_${c}`, r.grf[foot][c]]);
  const rows = [cols.map((c) => c[0]).join(",")];
  for (let i = 0; i < r.percent_gait_cycle.length; ++i)
    rows.push(cols.map((c) => (c[1][i] === null || c[1][i] === undefined ? "" : c[1][i])).join(","));
  return rows.join("\n") + "\n";
}

document.addEventListener("DOMContentLoaded", () => {
  $("analysis-form").addEventListener("submit", analyse);
  $("cancel").addEventListener("click", () => { if (cancelJob) cancelJob(); });
  $("rest-optimize").addEventListener("change", () => { $("rest-angle").disabled = $("rest-optimize").checked; });
  $("download-json").addEventListener("click", () => lastResult && download("orthogait.json", "application/json", JSON.stringify(lastResult, null, 1)));
  $("download-csv").addEventListener("click", () => lastResult && download("orthogait.csv", "text/csv", toCsv(lastResult)));
});
