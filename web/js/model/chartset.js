// @ts-check
// The model page's charts, one set: built once, and again when the unit forces are in
// changes (their axes name it). Views draw into them; window.modelPage.charts for tests.

import { Chart } from "./charts.js";
import { $ } from "./dom.js";
import { modelProjectorWanted } from "./projector.js";

/**
 * @typedef {object} ChartSet
 * @property {Chart} force @property {Chart} resid @property {Chart} motion @property {Chart} merr @property {Chart} loop
 * @property {Chart} st @property {Chart} sx @property {Chart} sv @property {Chart} sa
 * @property {Chart} px @property {Chart} pt @property {Chart} stepsTime @property {Chart} stepsCurve
 * @property {Chart} acf @property {Chart} xcf
 */

/** @type {ChartSet} filled by makeCharts */
export const charts = /** @type {ChartSet} */ ({});

/** @param {string} F the unit of force */
export function makeCharts(F) {
  for (const id of ["charts-fit", "charts-motion", "charts-scatter", "charts-spectra", "charts-steps", "charts-corr"]) $(id).replaceChildren();
  const fit = $("charts-fit");
  // In projector mode the fit's two charts share the first screen with the verdict.
  const short = modelProjectorWanted();
  charts.force = new Chart(fit, { id: "force", title: "Force: measured input and the model's prediction", x: "time [s]", y: `u [${F}]`, height: short ? 175 : 230 });
  charts.resid = new Chart(fit, { id: "residual", title: "Force residual u − f_model(x, v, a)", x: "time [s]", y: `residual [m${F}]`, height: short ? 160 : 210 });
  const mo = $("charts-motion");
  charts.motion = new Chart(mo, { id: "motion", title: "Motion: measured x and the model's x under the measured input", x: "time [s]", y: "x [mm]", height: 230 });
  charts.merr = new Chart(mo, { id: "motion-error", title: "Position error x − x_model", x: "time [s]", y: "error [µm]", height: 200 });
  charts.loop = new Chart(mo, { id: "closed-loop", title: "Closed loop: x − x_model with the model in the record's own loop", x: "time [s]", y: "error [µm]", height: 200 });
  const sc = $("charts-scatter");
  /** @param {string} id @param {string} title @param {string} x */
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
