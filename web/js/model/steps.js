// @ts-check
// The presliding step experiment (Fig. 2 of the paper) on the model page: no motion to
// fit, a staircase to read. The report is the core's (steps_json, as `arclab steps`).

import { C } from "./charts.js";
import { $, fig, fmt, scale, typeset } from "./dom.js";

/** @param {import("./types.js").Info} info @param {import("./chartset.js").ChartSet} charts */
export function renderSteps(info, charts) {
  for (const id of ["fit-panel", "diag-panel", "where-panel"]) $(id).hidden = true;
  $("steps-panel").hidden = false;
  const { report: r, trace } = /** @type {import("./types.js").StepsRead} */ (info.steps);
  const box = $("steps-verdict");
  box.replaceChildren();
  box.dataset.verdict = r.verdict;
  const h = document.createElement("div");
  h.className = "verdict-main";
  h.innerHTML = `Reading: <strong data-testid="steps-verdict-name"></strong>`;
  h.querySelector("strong").textContent = r.verdict;
  const p = document.createElement("p");
  // The core writes plain ASCII (for the terminal); the page sets the symbols.
  const text = typeset(r.summary);
  p.textContent = text.charAt(0).toUpperCase() + text.slice(1);
  box.append(h, p);
  /** @param {number | null} b */
  const brk = (b) => (b == null ? "none in range" : `${fmt(b, 3)} V`);
  $("steps-figs").replaceChildren(
    fig("bristle stiffness σ₀", r.sigma0_v_per_m == null ? "–" : `${fmt(r.sigma0_v_per_m, 4)} V/m`, "initial slope of the curve", "fig-sigma0"),
    fig("friction level g", r.friction_level_v == null ? "–" : `${fmt(r.friction_level_v, 3)} V`, "where the curve bends to", "fig-friction-level"),
    fig("noise at rest", `${fmt(r.noise_m * 1e9, 2)} nm`, "per sample", "fig-noise"),
    fig("break-away +x / −x", `${brk(r.breakaway_v[0])} / ${brk(r.breakaway_v[1])}`, "first level that did not settle", "fig-breakaway"),
  );
  // Over time: u in mV and x in µm share one axis (both are small numbers).
  const x0 = trace.series[1][0] ?? 0;
  charts.stepsTime.set(
    [
      { label: "u [mV]", color: C.before },
      { label: "x − x(0) [µm]", color: C.meas },
    ],
    [trace.t_s, scale(trace.series[0], 1e3), trace.series[1].map((x) => (x - x0) * 1e6)],
  );
  // Settled levels against the fitted virgin curve x = -(g/σ0) ln(1 - |u|/g) sgn u.
  const lv = r.levels.filter((l) => l.u_v !== 0);
  const us = lv.map((l) => l.u_v);
  const umax = Math.max(...us.map(Math.abs), 1e-6);
  const grid = Array.from({ length: 121 }, (_, i) => -umax + (2 * umax * i) / 120);
  /** @param {number} u */
  const curve = (u) => {
    if (r.sigma0_v_per_m == null) return null;
    const g = r.friction_level_v;
    const x = g == null ? u / r.sigma0_v_per_m : (-(g / r.sigma0_v_per_m) * Math.log1p(-Math.abs(u) / g)) * Math.sign(u);
    return x * 1e6;
  };
  const pts = [...us, ...grid].map((u, i) => [u, i < us.length ? i : -1]).sort((a, b) => a[0] - b[0]);
  const settledY = pts.map(([, i]) => (i >= 0 && lv[i].settled ? lv[i].displacement_m * 1e6 : null));
  const movingY = pts.map(([, i]) => (i >= 0 && !lv[i].settled ? lv[i].displacement_m * 1e6 : null));
  const curveY = pts.map(([u, i]) => (i < 0 ? curve(u) : null));
  charts.stepsCurve.set(
    [
      { label: "settled level", color: C.model, scatter: true, size: 9 },
      { label: "did not settle", color: C.resid, scatter: true, size: 9 },
      { label: r.sigma0_v_per_m == null ? "no curve fitted" : "fitted presliding curve", color: C.meas, width: 1.6, spanGaps: true },
    ],
    [pts.map(([u]) => u), settledY, movingY, curveY],
  );
  const t = $("steps-levels");
  t.replaceChildren();
  /** @param {string[]} cells @param {string} [tag] */
  const row = (cells, tag = "td") => {
    const tr = document.createElement("tr");
    for (const c of cells) {
      const td = document.createElement(tag);
      td.textContent = c;
      tr.append(td);
    }
    return tr;
  };
  t.append(row(["from t [s]", "u [V]", "x − x₀ [µm]", "still moving over the last half [µm]", "settled"], "th"));
  for (const l of r.levels) {
    t.append(row([fmt(l.t0_s, 4), fmt(l.u_v, 3), fmt(l.displacement_m * 1e6, 4), fmt(l.late_motion_m * 1e6, 3), l.settled ? "yes" : "no"]));
  }
  $("status").textContent = `presliding step experiment read: ${r.verdict}`;
  document.body.dataset.ready = String(Number(document.body.dataset.ready) + 1);
}

