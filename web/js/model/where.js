// @ts-check
// Where the model fails: the residual against time, position, velocity and acceleration
// (the stretches the diagnosis located shaded), its spectra over position and time, its
// autocorrelation and cross-correlation with the input, and the regions in words.

import { C, sortedBy } from "./charts.js";
import { charts } from "./chartset.js";
import { $, fmt, scale } from "./dom.js";
import { store } from "./store.js";

/** @typedef {import("./types.js").Diagnosis} Diagnosis */
/** @typedef {import("./types.js").Spectrum} Spectrum */

export function drawWhere() {
  const v = store.state.current;
  if (!v) return;
  const s = v.scatter;
  const r = scale(s.residual_v, 1e3);
  // Samples at rest (stiction holds the stage; left out of the fit) in grey, and the
  // vertical scale set by the moving ones, so the fitted region is readable.
  const rm = r.map((v, i) => (s.moving[i] ? v : null));
  const rr = r.map((v, i) => (s.moving[i] ? null : v));
  const inFit = r.filter((_, i) => s.moving[i]).sort((a, b) => a - b);
  /** @param {number} f */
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
  drawBands(v.diagnosis);
  const sp = v.spectra;
  const pos = [sp.position_both, sp.position_positive, sp.position_negative];
  const base = pos.find(Boolean);
  if (base) {
    const defs = [{ label: "both directions", color: C.model, width: 1.6 }];
    const data = [base.freq, scale(base.amplitude_v, 1e3).map((a) => Math.max(a, 1e-6))];
    /** @type {[Spectrum | null, string, string][]} */
    const sides = [
      [sp.position_positive, "moving +x", C.pos],
      [sp.position_negative, "moving −x", C.neg],
    ];
    sides.forEach(([p, label, color]) => {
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
  /** @param {number[]} lags */
  const band = (lags) => [lags.map(() => c.band), lags.map(() => -c.band)];
  const bdefs = [
    { label: "99 % band", color: C.band, dash: [5, 4], width: 1.2 },
    { label: "−99 % band", color: C.band, dash: [5, 4], width: 1.2 },
  ];
  charts.acf.set([{ label: "autocorrelation", color: C.model, width: 1.6 }, ...bdefs], [c.acf_lag_s, c.acf, ...band(c.acf_lag_s)]);
  charts.xcf.set([{ label: "residual vs input", color: C.resid, width: 1.6 }, ...bdefs], [c.xcf_lag_s, c.xcf, ...band(c.xcf_lag_s)]);
  /** @param {number} f */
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
// stretch of raised (or lowered: the sign of its fitted extra friction) friction when
// that is the verdict. The words beside the plots are the core's (diagnosis.regions),
// computed on the same fitted samples the grey/blue points separate.
/** @param {Diagnosis} d */
function drawBands(d) {
  /** @type {{st: number[][], sx: number[][], sv: number[][]}} */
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
    if (c?.params.stretch_start != null) on.sx.push([c.params.stretch_start * 1e3, c.params.stretch_end * 1e3]);
  }
  charts.st.setBands(on.st);
  charts.sx.setBands(on.sx);
  charts.sv.setBands(on.sv);
}
