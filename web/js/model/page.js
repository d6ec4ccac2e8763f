// The model page: load a measurement (file or mystery rig), fit the base model, show
// prediction against measurement and where it fails, rank the missing effects, add them
// one by one and watch the error fall. All the work runs in a module worker
// (worker.js, reached through client.js); this module holds the state and draws the
// motion views, the diagnosis and the ladder; steps.js draws the presliding experiment,
// lesson.js the lesson card. Hooks for tests: body[data-ready] counts the
// analyses drawn, body[data-busy] is "1" while the worker works, window.modelPage.

import { initMessages, setMessage } from "../messages.js";
import { C, Chart, sortedBy } from "./charts.js";
import { connect } from "./client.js";
import { $, fig, fmt, scale } from "./dom.js";
import { ModelLesson } from "./lesson.js";
import { renderSteps as drawSteps } from "./steps.js";

// The unit forces are in: the measurement's u (V for a plain file, N for `u [N]`).
let F = "V";
const mV = (v) => (Math.abs(v) >= 1 ? `${fmt(v)} ${F}` : `${fmt(v * 1e3)} m${F}`);
const blocks = (b) => `${b.improved}/${b.of}`;

// ---------------------------------------------------------------- messages and busy
// The lab's message area (messages.js), with one entry: what cannot be used, and why.
initMessages($("messages"));
function showMessage(text) {
  setMessage("model", text ? `Cannot use this: ${text}` : null);
}

let busyTimer = null;
function busy(text) {
  const b = $("busy");
  if (!text) {
    clearInterval(busyTimer);
    busyTimer = null;
    b.hidden = true;
    document.body.dataset.busy = "0";
    return;
  }
  $("busy-text").textContent = text;
  if (!busyTimer) {
    const t0 = performance.now();
    $("busy-time").textContent = "";
    busyTimer = setInterval(() => ($("busy-time").textContent = `${((performance.now() - t0) / 1000).toFixed(1)} s`), 200);
  }
  b.hidden = false;
  document.body.dataset.busy = "1";
}

// ---------------------------------------------------------------- worker (client.js)
const client = connect({ progress: busy, fatal: (text) => fatal(text) });
const ask = client.ask;
function fatal(text) {
  busy("");
  showMessage(`${text}. Build the page with \`bash scripts/build-web.sh\` (it writes web/pkg), serve web/ over http and reload.`);
  $("status").textContent = "stopped: the identification core is not available";
  document.body.dataset.failed = "1";
  client.failAll(text);
}

// ---------------------------------------------------------------- state
// The lesson of ?lesson=ID, if any (lesson.js).
let lesson = null;

const state = {
  info: null,
  effects: [],
  current: null, // page views of the current model
  previous: null, // {effects, views, detail} of the model before the last change
  rungs: new Map(), // "a,b" -> figures
  detail: null,
  windowS: 0.1,
};
const keyOf = (effects) => effects.join(",");
const modelName = (effects) => (effects.length ? `base + ${effects.join(" + ")}` : "base");

// ---------------------------------------------------------------- charts
const charts = {};
function makeCharts() {
  for (const id of ["charts-fit", "charts-motion", "charts-scatter", "charts-spectra", "charts-steps", "charts-corr"]) $(id).replaceChildren();
  const fit = $("charts-fit");
  charts.force = new Chart(fit, { id: "force", title: "Force: measured input and the model's prediction", x: "time [s]", y: `u [${F}]`, height: 230 });
  charts.resid = new Chart(fit, { id: "residual", title: "Force residual u − f_model(x, v, a)", x: "time [s]", y: `residual [m${F}]`, height: 210 });
  const mo = $("charts-motion");
  charts.motion = new Chart(mo, { id: "motion", title: "Motion: measured x and the model's x under the measured input", x: "time [s]", y: "x [mm]", height: 230 });
  charts.merr = new Chart(mo, { id: "motion-error", title: "Position error x − x_model", x: "time [s]", y: "error [µm]", height: 200 });
  const sc = $("charts-scatter");
  const sdef = (id, title, x) => new Chart(sc, { id, title, x, y: `residual [m${F}]`, scatter: true, height: 220 });
  charts.st = sdef("res-t", "Residual against time", "time [s]");
  charts.sx = sdef("res-x", "Residual against position", "x [mm]");
  charts.sv = sdef("res-v", "Residual against velocity", "v [m/s]");
  charts.sa = sdef("res-a", "Residual against acceleration", "a [m/s²]");
  const sp = $("charts-spectra");
  charts.px = new Chart(sp, { id: "spec-x", title: "Residual spectrum over position", x: "spatial frequency [cycles/m]", y: `amplitude [m${F}]`, logY: true, height: 230 });
  charts.pt = new Chart(sp, { id: "spec-t", title: "Residual spectrum over time", x: "frequency [Hz]", y: `amplitude [m${F}]`, logY: true, height: 230 });
  const stp = $("charts-steps");
  charts.stepsTime = new Chart(stp, { id: "steps-time", title: "The staircase: input and position over time", x: "time [s]", y: "u [mV], x − x(0) [µm]", height: 240 });
  charts.stepsCurve = new Chart(stp, { id: "steps-curve", title: "Settled displacement against input", x: "u [V]", y: "x − x₀ [µm]", height: 240 });
  const co = $("charts-corr");
  charts.acf = new Chart(co, { id: "acf", title: "Autocorrelation of the residual", x: "lag [s]", y: "correlation", height: 220 });
  charts.xcf = new Chart(co, { id: "xcf", title: "Cross-correlation residual vs input", x: "lag [s] (residual after input > 0)", y: "correlation", height: 220 });
}

const before = (label) => ({ label, color: C.before, dash: [7, 4], width: 1.4 });

function drawFit() {
  const v = state.current;
  const o = v.overview;
  const [um, up, r] = o.series;
  const prev = state.previous?.views?.overview;
  const same = prev && prev.t_s.length === o.t_s.length;
  const name = modelName(state.effects);
  const fdefs = [
    { label: "measured u (filtered)", color: C.meas, width: 1.2 },
    { label: `predicted u (${name})`, color: C.model, width: 1.4 },
  ];
  const fdata = [o.t_s, um, up];
  const rdefs = [{ label: `residual, ${name}`, color: C.model, width: 1.3 }];
  const rdata = [o.t_s, scale(r, 1e3)];
  if (same) {
    const pn = modelName(state.previous.effects);
    fdefs.push(before(`before: ${pn}`));
    fdata.push(prev.series[1]);
    rdefs.unshift(before(`before: ${pn}`));
    rdata.splice(1, 0, scale(prev.series[2], 1e3));
  }
  charts.force.set(fdefs, fdata);
  charts.resid.set(rdefs, rdata);
  charts.force.setSub(`whole run, min/max per pixel; the model fitted on the samples faster than 1 mm/s`);
  charts.resid.setSub(`RMS ${mV(v.summary.residual_rms_v)}, held out ${mV(v.summary.heldout_rms_v)}`);
}

function drawMotion() {
  const d = state.detail;
  if (!d) return;
  const [, , , xm, xs] = d.series;
  const name = modelName(state.effects);
  const defs = [
    { label: "measured x", color: C.meas, width: 2.2 },
    { label: `model x (${name})`, color: C.model, width: 1.4 },
  ];
  const data = [d.t_s, scale(xm, 1e3), scale(xs, 1e3)];
  const edefs = [{ label: `x − x_model (${name})`, color: C.model, width: 1.3 }];
  const edata = [d.t_s, xm.map((x, i) => (x - xs[i]) * 1e6)];
  const pd = state.previous?.detail;
  if (pd && pd.t_s.length === d.t_s.length) {
    const pn = modelName(state.previous.effects);
    defs.push(before(`before: ${pn}`));
    data.push(scale(pd.series[4], 1e3));
    edefs.unshift(before(`before: ${pn}`));
    edata.splice(1, 0, pd.series[3].map((x, i) => (x - pd.series[4][i]) * 1e6));
  }
  charts.motion.set(defs, data);
  charts.merr.set(edefs, edata);
  const w = state.windowS * 1e3;
  charts.motion.setSub(`the model restarts from the measured state every ${w} ms, so it cannot drift`);
  charts.merr.setSub(`RMS over the run ${fmt(state.current.summary.motion_error_rms_m * 1e6)} µm`);
}

function drawWhere() {
  const v = state.current;
  const s = v.scatter;
  const r = scale(s.residual_v, 1e3);
  // Samples at rest (stiction holds the stage; left out of the fit) in grey, and the
  // vertical scale set by the moving ones, so the fitted region is readable.
  const rm = r.map((v, i) => (s.moving[i] ? v : null));
  const rr = r.map((v, i) => (s.moving[i] ? null : v));
  const inFit = r.filter((_, i) => s.moving[i]).sort((a, b) => a - b);
  const q = (f) => inFit[Math.min(inFit.length - 1, Math.max(0, Math.round(f * (inFit.length - 1))))] ?? 0;
  const pad = Math.max(q(0.999) - q(0.001), 1e-6) * 0.15;
  const yRange = [q(0.001) - pad, q(0.999) + pad];
  const pts = [
    { label: "moving (fitted)", color: C.model, size: 3 },
    { label: "near rest (not fitted)", color: "#b8c0ca", size: 3 },
  ];
  charts.st.set(pts, [s.t_s, rm, rr], yRange);
  charts.sx.set(pts, sortedBy(scale(s.x_m, 1e3), rm, rr), yRange);
  charts.sv.set(pts, sortedBy(s.v_mps, rm, rr), yRange);
  charts.sa.set(pts, sortedBy(s.a_mps2, rm, rr), yRange);
  drawBands(state.current.diagnosis);
  const sp = v.spectra;
  const pos = [sp.position_both, sp.position_positive, sp.position_negative];
  const base = pos.find(Boolean);
  if (base) {
    const defs = [{ label: "both directions", color: C.model, width: 1.6 }];
    const data = [base.freq, scale(base.amplitude_v, 1e3).map((a) => Math.max(a, 1e-6))];
    [
      [sp.position_positive, "moving +x", C.pos],
      [sp.position_negative, "moving −x", C.neg],
    ].forEach(([p, label, color]) => {
      if (p && p.freq.length === base.freq.length) {
        defs.push({ label, color, width: 1.1 });
        data.push(scale(p.amplitude_v, 1e3).map((a) => Math.max(a, 1e-6)));
      }
    });
    charts.px.set(defs, data);
    const peak = base.peak_freq;
    charts.px.setSub(`residual averaged on a uniform position grid; largest at ${fmt(peak)} /m, a period of ${fmt(1e3 / peak)} mm`);
  }
  const ts = sp.time;
  charts.pt.set([{ label: "residual", color: C.model, width: 1.4 }], [ts.freq, scale(ts.amplitude_v, 1e3).map((a) => Math.max(a, 1e-6))]);
  charts.pt.setSub(`Welch, Hann windows; largest at ${fmt(ts.peak_freq)} Hz (the fit filter cuts at 50 Hz)`);
  const c = v.correlations;
  const band = (lags) => [lags.map(() => c.band), lags.map(() => -c.band)];
  const bdefs = [
    { label: "99 % band", color: C.band, dash: [5, 4], width: 1.2 },
    { label: "−99 % band", color: C.band, dash: [5, 4], width: 1.2 },
  ];
  charts.acf.set([{ label: "autocorrelation", color: C.model, width: 1.6 }, ...bdefs], [c.acf_lag_s, c.acf, ...band(c.acf_lag_s)]);
  charts.xcf.set([{ label: "residual vs input", color: C.resid, width: 1.6 }, ...bdefs], [c.xcf_lag_s, c.xcf, ...band(c.xcf_lag_s)]);
  const pct = (f) => `${fmt(100 * f, 2)} %`;
  charts.acf.setSub(`${c.samples} samples every ${fmt(c.step_s * 1e3)} ms; ${pct(c.acf_outside_fraction)} of lags outside ±${fmt(c.band, 2)} (white: about 1 %)`);
  charts.xcf.setSub(`${pct(c.xcf_outside_fraction)} of lags outside the band`);
  const ul = $("regions");
  ul.replaceChildren();
  const words = v.diagnosis.regions.length ? v.diagnosis.regions : ["nowhere in particular: the residual shows no region of its own"];
  for (const w of words) {
    const li = document.createElement("li");
    li.textContent = w;
    ul.append(li);
  }
}

// The stretches the diagnosis located, shaded on the residual plot of their axis:
// what is left above the noise floor (speed, direction, travel, time), and the
// stretch of raised friction when that is the verdict.
function drawBands(d) {
  const on = { st: [], sx: [], sv: [] };
  const far = 1e9;
  for (const r of d.unexplained ?? []) {
    if (r.axis === "time") on.st.push([r.from, r.to]);
    else if (r.axis === "position") on.sx.push([r.from * 1e3, r.to * 1e3]);
    else if (r.axis === "speed") on.sv.push([r.from, r.to], [-r.to, -r.from]);
    else if (r.axis === "direction") on.sv.push(r.to <= 0 ? [-far, 0] : [0, far]);
  }
  if (d.verdict === "position-friction") {
    const c = d.candidates.find((c) => c.effect === d.verdict);
    if (c?.params.start_m != null) on.sx.push([c.params.start_m * 1e3, c.params.end_m * 1e3]);
  }
  for (const [k, bands] of Object.entries(on)) charts[k].setBands(bands);
}

// ---------------------------------------------------------------- figures, candidates, ladder
const PARAM = {
  mass_v_s2_per_m: ["mass m", "F s²/m", 1],
  viscous_v_s_per_m: ["viscous B", "F s/m", 1],
  coulomb_v: ["Coulomb F_c", "F", 1],
  amplitude_v: ["amplitude", "mF", 1e3],
  pitch_m: ["pitch", "mm", 1e3],
  fraction: ["ripple", "%", 100],
  mass_ratio: ["mass ratio", "", 1],
  time_s: ["at t", "s", 1],
  vs_mps: ["Stribeck v_s", "mm/s", 1e3],
  alpha1_v: ["Stribeck excess", "mF", 1e3],
  offset_v: ["offset", "mF", 1e3],
  delta_v: ["asymmetry", "mF", 1e3],
  coulomb_plus_v: ["F_c+", "mF", 1e3],
  coulomb_minus_v: ["F_c−", "mF", 1e3],
  viscous_plus_v_s_per_m: ["B+", "F s/m", 1],
  viscous_minus_v_s_per_m: ["B−", "F s/m", 1],
  stiffness_v_per_m: ["stiffness", "F/m", 1],
  rest_m: ["rest at x", "mm", 1e3],
  start_m: ["stretch from x", "mm", 1e3],
  end_m: ["to", "mm", 1e3],
  extra_v: ["extra friction", "mF", 1e3],
  time_earliest_s: ["between t", "s", 1],
  time_latest_s: ["and", "s", 1],
  delay_s: ["delay", "ms", 1e3],
  sigma0_v_per_m: ["σ0", "F/m", 1],
  sigma1_v_s_per_m: ["σ1", "F/(m/s)", 1],
};
function paramText(params) {
  return Object.entries(params)
    .filter(([k]) => PARAM[k])
    .map(([k, val]) => {
      const [label, u, f] = PARAM[k];
      const unit = u.replace("F", F);
      return `${label} ${fmt(val * f)}${unit ? " " + unit : ""}`;
    })
    .join(", ");
}

function drawFigures() {
  const s = state.current.summary;
  const p = state.previous?.views?.summary;
  const was = (f) => (p ? `before ${f(p)}` : "");
  $("figs").replaceChildren(
    fig("force fit (NRMSE)", `${fmt(s.force_fit_percent, 4)} %`, was((q) => `${fmt(q.force_fit_percent, 4)} %`), "fig-force-fit"),
    fig("residual RMS", mV(s.residual_rms_v), was((q) => mV(q.residual_rms_v)), "fig-residual"),
    fig("held-out residual RMS", mV(s.heldout_rms_v), was((q) => mV(q.heldout_rms_v)), "fig-heldout"),
    fig(`motion fit (${s.window_s * 1e3} ms windows)`, `${fmt(s.motion_fit_percent, 4)} %`, was((q) => `${fmt(q.motion_fit_percent, 4)} %`), "fig-motion-fit"),
    fig("position error RMS", `${fmt(s.motion_error_rms_m * 1e6)} µm`, was((q) => `${fmt(q.motion_error_rms_m * 1e6)} µm`), "fig-motion-error"),
  );
  const chips = $("chips");
  chips.replaceChildren();
  for (const e of state.effects) {
    const c = document.createElement("span");
    c.className = "chip";
    c.dataset.testid = `chip-${e}`;
    c.textContent = `+ ${e}`;
    const x = document.createElement("button");
    x.type = "button";
    x.className = "chip-x";
    x.textContent = "×";
    x.title = `remove ${e} and refit`;
    x.dataset.testid = `remove-${e}`;
    x.addEventListener("click", () => setModel(state.effects.filter((f) => f !== e)));
    c.append(x);
    chips.append(c);
  }
  const t = $("params");
  t.replaceChildren();
  for (const [k, val] of Object.entries(s.params)) {
    const tr = document.createElement("tr");
    const a = document.createElement("th");
    a.textContent = k;
    const b = document.createElement("td");
    const unit = state.current.diagnosis.param_units?.[k] ?? "";
    b.textContent = `${fmt(val, 5)}${unit ? " " + unit : ""}`;
    b.dataset.unit = unit;
    tr.append(a, b);
    t.append(tr);
  }
}

function drawDiagnosis() {
  const d = state.current.diagnosis;
  const box = $("verdict");
  box.replaceChildren();
  box.dataset.verdict = d.verdict ?? "none";
  box.dataset.status = d.status;
  const h = document.createElement("div");
  h.className = "verdict-main";
  const best = d.candidates.find((c) => c.effect === d.verdict);
  const floor = document.createElement("p");
  floor.dataset.testid = "noise-floor";
  const q = d.floor.quantum_m != null ? `, encoder quantum ${fmt(d.floor.quantum_m * 1e6, 3)} µm` : "";
  floor.textContent = `Noise floor (measured from this record: position noise ${fmt(d.floor.position_noise_m * 1e6, 3)} µm${q}, carried through the same filtered derivatives): ${mV(d.floor.force_rms_v)}; the held-out residual ${mV(d.fit.heldout_rms)} is ${fmt(d.floor.ratio, 3)}× the floor, ${fmt(100 * d.floor.blocks_at_floor, 3)} % of the held-out blocks within it.`;
  if (d.verdict == null) {
    h.innerHTML = `Verdict: <strong data-testid="verdict-name">none</strong>`;
    const p = document.createElement("p");
    p.textContent = d.status === "at-noise-floor"
      ? `No physical effect of the catalogue removes at least 10 % of the held-out residual power on most folds, and ${modelName(state.effects)} explains this measurement down to the noise floor.`
      : `No physical effect of the catalogue explains what is left, yet the residual stands well above the noise floor: something the catalogue does not hold is left.`;
    box.append(h, p, floor);
    if (d.unexplained.length) {
      const ul = document.createElement("ul");
      ul.dataset.testid = "unexplained";
      for (const r of d.unexplained) {
        const li = document.createElement("li");
        li.textContent = regionText(r);
        ul.append(li);
      }
      box.append(ul);
    }
  } else {
    h.innerHTML = `Verdict: <strong data-testid="verdict-name"></strong> is missing`;
    h.querySelector("strong").textContent = d.verdict;
    const p = document.createElement("p");
    p.textContent = `${best.explanation} Adding it removes ${fmt(100 * best.explained_fraction, 3)} % of the held-out residual power (better on ${blocks(best.blocks_improved)} folds).`;
    box.append(h, p, floor);
  }
  const notes = [...d.fit.violations.map((v) => `Not physical here: ${violationText(v)}.`), ...d.fit.collinear.map((k) => `${collinearText(k)}.`)];
  if (notes.length) {
    const p = document.createElement("p");
    p.className = "constraint-notes";
    p.dataset.testid = "model-notes";
    p.textContent = `The model ${modelName(state.effects)}: ${notes.join(" ")}`;
    box.append(p);
  }
  const amb = $("ambiguity");
  amb.hidden = !d.ambiguity;
  amb.textContent = d.ambiguity ? `Ambiguous: ${d.ambiguity}` : "";
  const t = $("cands");
  t.replaceChildren();
  const head = document.createElement("tr");
  for (const c of ["effect", "residual after", "explained", "held-out folds", "parameters", "why", ""]) {
    const th = document.createElement("th");
    th.textContent = c;
    head.append(th);
  }
  t.append(head);
  for (const c of d.candidates) {
    const tr = document.createElement("tr");
    tr.dataset.testid = `cand-${c.effect}`;
    if (c.effect === d.verdict) tr.className = "is-verdict";
    // The candidate's own parameters: those of the effects already in the model left out.
    const own = Object.fromEntries(Object.entries(c.params).filter(([k]) => !(k in state.current.summary.params)));
    if (!c.physical) tr.classList.add("not-physical");
    let why = c.physical ? c.explanation : `Not physical here: ${c.violations.map(violationText).join("; ")}. ${c.explanation}`;
    if (c.collinear.length) why = `${c.collinear.map(collinearText).join("; ")}. ${why}`;
    const cells = [c.effect, mV(c.residual_rms_after), `${fmt(100 * c.explained_fraction, 3)} %`, blocks(c.blocks_improved), paramText(own), why];
    cells.forEach((text, i) => {
      const td = document.createElement("td");
      td.textContent = text;
      if (i === 5) td.className = "why";
      if (i === 0) td.className = "eff";
      tr.append(td);
    });
    const td = document.createElement("td");
    const b = document.createElement("button");
    b.type = "button";
    b.textContent = `Add ${c.effect}`;
    b.dataset.testid = `add-${c.effect}`;
    if (c.effect === d.verdict) b.className = "primary";
    b.addEventListener("click", () => setModel([...state.effects, c.effect]));
    td.append(b);
    tr.append(td);
    t.append(tr);
  }
  $("untested").textContent = d.untested.length ? `Not tested: ${d.untested.join("; ")}.` : "";
}

// A parameter's name for the text (the JSON key when the page has no label for it).
const paramName = (key) => PARAM[key]?.[0] ?? key;

// A value with the page's scale and unit for its parameter (the data's force unit).
function paramValue(key, val) {
  const p = PARAM[key];
  if (!p) return fmt(val, 4);
  const unit = p[1].replace("F", F);
  return `${fmt(val * p[2], 4)}${unit ? " " + unit : ""}`;
}

function violationText(v) {
  return `${paramName(v.param)} = ${paramValue(v.param, v.value)} is outside ${v.range} (${v.meaning})${v.projected ? ", held at the bound" : ""}`;
}

function collinearText(k) {
  return `${k.params.map(paramName).join(" and ")} are the same force on this data (${paramName(k.dropped)} held at zero)`;
}

function regionText(r) {
  const share = `${fmt(100 * r.power_share, 3)} % of the residual power in ${fmt(100 * r.sample_share, 3)} % of the moving samples (${mV(r.rms_v)} RMS)`;
  switch (r.axis) {
    case "speed": return `speeds ${fmt(r.from * 1e3, 3)} to ${Number.isFinite(r.to) ? fmt(r.to * 1e3, 3) : "∞"} mm/s: ${share}`;
    case "direction": return `moving in ${r.to <= 0 ? "-x" : "+x"}: ${share}`;
    case "position": return `x from ${fmt(r.from * 1e3, 4)} to ${fmt(r.to * 1e3, 4)} mm: ${share}`;
    default: return `t from ${fmt(r.from, 4)} to ${fmt(r.to, 4)} s: ${share}`;
  }
}

function drawLadder() {
  const host = $("ladder");
  host.replaceChildren();
  const rows = [];
  for (let i = 0; i <= state.effects.length; i++) {
    const eff = state.effects.slice(0, i);
    rows.push({ label: i === 0 ? "base" : `+ ${state.effects[i - 1]}`, full: modelName(eff), r: state.rungs.get(keyOf(eff)) });
  }
  const max = Math.max(...rows.map((r) => r.r?.heldout_rms_v ?? 0), 1e-12);
  rows.forEach((row, i) => {
    const d = document.createElement("div");
    d.className = "rung";
    d.dataset.testid = `rung-${i}`;
    d.dataset.rms = String(row.r?.heldout_rms_v ?? "");
    const l = document.createElement("span");
    l.className = "rung-label";
    l.textContent = row.label;
    l.title = row.full;
    const track = document.createElement("span");
    track.className = "rung-track";
    const bar = document.createElement("span");
    bar.className = "rung-bar";
    bar.style.width = `${(100 * (row.r?.heldout_rms_v ?? 0)) / max}%`;
    track.append(bar);
    const v = document.createElement("span");
    v.className = "rung-value";
    v.textContent = row.r ? `${mV(row.r.heldout_rms_v)} · fit ${fmt(row.r.fit_percent, 4)} %` : "–";
    d.append(l, track, v);
    host.append(d);
  });
  const axis = document.createElement("div");
  axis.className = "rung-axis note";
  axis.textContent = `held-out residual RMS [m${F}] of each model version (bars to scale), and its force fit`;
  host.append(axis);
}

// ---------------------------------------------------------------- actions
function detailRange() {
  const info = state.info;
  const t0 = state.current.overview.t_s[0];
  const t1 = state.current.overview.t_s[state.current.overview.t_s.length - 1];
  const span = Number($("span").value) || t1 - t0;
  const from = t0 + Number($("from").value) * Math.max(0, t1 - t0 - span);
  $("from-out").textContent = `${fmt(from, 3)} s`;
  return [from, Math.min(t1, from + span), info];
}

async function loadDetail() {
  const [a, b] = detailRange();
  state.detail = await ask("detail", { effects: state.effects, window_s: state.windowS, t0: a, t1: b, buckets: 1500 });
  if (state.previous) {
    state.previous.detail = await ask("detail", { effects: state.previous.effects, window_s: state.windowS, t0: a, t1: b, buckets: 1500 });
  }
  drawMotion();
}

let working = false;
async function run(job) {
  if (working) return;
  working = true;
  try {
    await job();
  } catch (err) {
    showMessage(String(err?.message ?? err));
    $("status").textContent = "error: see the message";
  } finally {
    busy("");
    working = false;
  }
}

async function analyse(effects) {
  busy(`fitting ${modelName(effects)}`);
  const views = await ask("analyse", { effects, window_s: state.windowS });
  const s = views.summary;
  state.rungs.set(keyOf(effects), { heldout_rms_v: s.heldout_rms_v, residual_rms_v: s.residual_rms_v, fit_percent: s.force_fit_percent });
  for (let i = 0; i < effects.length; i++) {
    const pre = effects.slice(0, i);
    if (!state.rungs.has(keyOf(pre))) {
      const r = await ask("rung", { effects: pre });
      state.rungs.set(keyOf(pre), { ...r, fit_percent: r.fit_percent });
    }
  }
  return views;
}

function setModel(effects, { keepPrevious = false } = {}) {
  return run(async () => {
    const views = await analyse(effects);
    if (state.current && !keepPrevious) state.previous = { effects: state.effects, views: state.current, detail: null };
    state.effects = effects;
    state.current = views;
    await render(views);
  });
}

async function render(views) {
  for (const id of ["fit-panel", "diag-panel", "where-panel"]) $(id).hidden = false;
  // One section per task, so the page answers input between them.
  const yieldToPage = () => new Promise((ok) => setTimeout(ok, 0));
  drawFigures();
  drawFit();
  await yieldToPage();
  drawDiagnosis();
  drawLadder();
  await yieldToPage();
  drawWhere();
  await yieldToPage();
  await loadDetail();
  showMessage("");
  $("status").textContent = `${modelName(state.effects)}: analysed in ${fmt(views.analyse_ms / 1000, 2)} s in the worker`;
  const base = state.rungs.get(keyOf([]));
  lesson?.update(state.effects, views.diagnosis, base?.heldout_rms_v ?? views.diagnosis.fit.heldout_rms, mV);
  document.body.dataset.analyseMs = String(views.analyse_ms);
  document.body.dataset.ready = String(Number(document.body.dataset.ready) + 1);
}

function showInfo(info) {
  const unit = info.force_unit ?? "V";
  if (unit !== F) {
    F = unit;
    makeCharts();
  }
  const el = $("info");
  el.replaceChildren();
  const h = document.createElement("strong");
  h.textContent = info.name;
  const p = document.createElement("span");
  p.className = "note";
  p.textContent = `${info.samples.toLocaleString("en")} samples, ${fmt(info.duration_s, 4)} s at ${fmt(info.sample_rate_hz, 4)} Hz, travel ${fmt(info.range_m * 1e3)} mm${info.has_yd ? ", with yd" : ""}${info.has_v ? ", with v" : ""}; loaded in ${fmt(info.load_ms / 1000, 2)} s. ${info.comments.length ? "“" + info.comments.join(" · ") + "”" : ""}`;
  el.append(h, p);
  document.body.dataset.loadMs = String(info.load_ms);
}

async function loaded(info) {
  if (info.kind === "steps") {
    const { samples, duration_s, sample_rate_hz, range_m, comments } = info.steps;
    showInfo({ ...info, samples, duration_s, sample_rate_hz, range_m, comments });
    state.info = info;
    state.current = null;
    drawSteps(info, charts);
    return;
  }
  $("steps-panel").hidden = true;
  state.info = info;
  state.rungs.clear();
  state.previous = null;
  state.current = null;
  state.effects = [];
  showInfo(info);
  const views = await analyse([]);
  state.current = views;
  await render(views);
}

// The last file loaded: a change of the unit selectors reads it again, once the load
// under way (if any) is done, so the page always ends with the units the selectors show.
let lastFile = null;
let reloadPending = false;

function reloadWithUnits() {
  if (!lastFile) return;
  if (working) {
    reloadPending = true;
    return;
  }
  loadFile(lastFile).then(() => {
    if (reloadPending) {
      reloadPending = false;
      reloadWithUnits();
    }
  });
}

function loadFile(file) {
  lastFile = file;
  return run(async () => {
    showMessage("");
    busy(`reading ${file.name}`);
    const info = await ask("load", { file, units: { u: $("u-unit").value, x: $("x-unit").value } });
    await loaded(info);
  });
}

function mysterySeed() {
  const n = Number($("seed").value);
  if (!Number.isInteger(n) || n < 0 || n > 4294967295) throw new Error(`seed "${$("seed").value}" must be a whole number from 0 to 4294967295`);
  return n;
}

function mysteryArgs() {
  const seed = mysterySeed();
  const name = $("mystery").value;
  const experiment = $("experiment").value;
  const what = experiment === "steps" ? ", input steps" : "";
  return name === "drawn"
    ? { seed, experiment, label: `mystery drawn from seed ${seed}${what}` }
    : { name, seed, experiment, label: `mystery rig “${name}”, seed ${seed}${what}` };
}

function download(text, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type: "text/csv" }));
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

async function start() {
  makeCharts();
  for (const id of ["u-unit", "x-unit"]) $(id).addEventListener("change", reloadWithUnits);
  $("file").addEventListener("change", (e) => {
    const f = e.target.files?.[0];
    if (f) loadFile(f);
    e.target.value = "";
  });
  const drop = $("drop");
  drop.addEventListener("dragover", (e) => {
    e.preventDefault();
    drop.classList.add("over");
  });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", (e) => {
    e.preventDefault();
    drop.classList.remove("over");
    const f = e.dataTransfer?.files?.[0];
    if (f) loadFile(f);
  });
  $("mystery-load").addEventListener("click", () =>
    run(async () => {
      showMessage("");
      const args = mysteryArgs();
      const out = await ask("mystery", { ...args, load: true });
      await loaded(out.info);
    }),
  );
  $("mystery-download").addEventListener("click", () =>
    run(async () => {
      const args = mysteryArgs();
      const out = await ask("mystery", args);
      download(out.csv, `mystery-${args.seed}-${Math.random().toString(36).slice(2, 7)}.csv`);
      $("status").textContent = "mystery measurement downloaded (t, u, x, yd only)";
    }),
  );
  $("window").addEventListener("change", () => {
    state.windowS = Number($("window").value);
    if (state.current) setModel(state.effects, { keepPrevious: true });
  });
  const redetail = () => state.current && run(loadDetail);
  $("span").addEventListener("change", redetail);
  $("from").addEventListener("change", redetail);
  $("from").addEventListener("input", () => state.current && detailRange());
  let rt = null;
  addEventListener("resize", () => {
    clearTimeout(rt);
    rt = setTimeout(() => Object.values(charts).forEach((c) => c.resize()), 150);
  });
  const names = await ask("names");
  const sel = $("mystery");
  const drawn = new Option("drawn from the seed (hidden)", "drawn");
  sel.append(drawn, ...names.map((n) => new Option(n, n)));
  $("status").textContent = "ready: load a CSV or pick a mystery rig";
  document.body.dataset.started = "1";
  window.modelPage = { state, ask, charts };
  lesson = ModelLesson.fromUrl($("model-lesson"));
  if (lesson?.mystery) {
    sel.value = "drawn";
    $("seed").value = String(lesson.mystery.seed);
    $("experiment").value = "sweep";
    $("mystery-load").click();
  }
}

start().catch((err) => fatal(String(err?.message ?? err)));
