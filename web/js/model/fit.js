// @ts-check
// Prediction against measurement: the force the model predicts over the measured input
// and its residual (the whole run), and the motion the model makes under the measured
// input over the chosen window, each beside the model before the last change.

import { C } from "./charts.js";
import { charts } from "./chartset.js";
import { fmt, scale, typeset } from "./dom.js";
import { loopError } from "./params.js";
import { mV, modelName, store } from "./store.js";

/** @param {string} label */
const before = (label) => ({ label, color: C.before, dash: [7, 4], width: 1.4 });

export function drawFit() {
  const { current: v, previous, effects } = store.state;
  if (!v) return;
  const o = v.overview;
  const [um, up, r] = o.series;
  const prev = previous?.views?.overview;
  const name = modelName(effects);
  const fdefs = [
    { label: "measured u (filtered)", color: C.meas, width: 1.2 },
    { label: `predicted u (${name})`, color: C.model, width: 1.4 },
  ];
  const fdata = [o.t_s, um, up];
  const rdefs = [{ label: `residual, ${name}`, color: C.model, width: 1.3 }];
  const rdata = [o.t_s, scale(r, 1e3)];
  if (previous && prev && prev.t_s.length === o.t_s.length) {
    const pn = modelName(previous.effects);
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

export function drawMotion() {
  const { detail: d, current, previous, effects, windowS } = store.state;
  if (!d || !current) return;
  const [, , , xm, xs] = d.series;
  const name = modelName(effects);
  const defs = [
    { label: "measured x", color: C.meas, width: 2.2 },
    { label: `model x (${name})`, color: C.model, width: 1.4 },
  ];
  const data = [d.t_s, scale(xm, 1e3), scale(xs, 1e3)];
  const edefs = [{ label: `x − x_model (${name})`, color: C.model, width: 1.3 }];
  const edata = [d.t_s, xm.map((x, i) => (x - xs[i]) * 1e6)];
  const pd = previous?.detail;
  if (previous && pd && pd.t_s.length === d.t_s.length) {
    const pn = modelName(previous.effects);
    defs.push(before(`before: ${pn}`));
    data.push(scale(pd.series[4], 1e3));
    edefs.unshift(before(`before: ${pn}`));
    edata.splice(1, 0, pd.series[3].map((x, i) => (x - pd.series[4][i]) * 1e6));
  }
  charts.motion.set(defs, data);
  charts.merr.set(edefs, edata);
  const w = windowS * 1e3;
  charts.motion.setSub(`the model restarts from the measured state every ${w} ms, so it cannot drift`);
  charts.merr.setSub(`RMS over the run ${fmt(current.summary.motion_error_rms_m * 1e6)} µm`);
  drawLoop();
}

// The model in the record's own loop (the controller the record names, on its yd), over
// the whole run, beside the model before: the position error a motion engineer reads.
function drawLoop() {
  const { current, previous, effects } = store.state;
  if (!current) return;
  const o = current.loop_overview;
  const f = current.summary.closed_loop;
  charts.loop.card.hidden = !o || !f;
  if (!o || !f) return;
  const name = modelName(effects);
  const defs = [{ label: `x − x_model (${name}), closed loop`, color: C.model, width: 1.3 }];
  const data = [o.t_s, scale(o.series[0], 1e6)];
  const po = previous?.views?.loop_overview;
  const pf = previous?.views?.summary.closed_loop;
  if (previous && po && pf && po.t_s.length === o.t_s.length) {
    defs.unshift(before(`before: ${modelName(previous.effects)}`));
    data.splice(1, 0, scale(po.series[0], 1e6));
  }
  charts.loop.set(defs, data);
  const was = previous && pf ? `; before (${modelName(previous.effects)}) ${loopError(pf)}` : "";
  charts.loop.setSub(`${f.controller} on the record's yd, whole run, no restart: RMS ${loopError(f)}${was}. ${typeset(f.words)}`);
}
