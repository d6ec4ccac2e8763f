// @ts-check
// The figures of merit of every slot over the plots' window (the whole run, a zoom, a
// lesson's window) beside what the paper reports, and under the estimate plot whether
// each estimate converged: both computed by the core over the record (O(n)), so
// refreshed a few times a second during a run, at once on a zoom or at the end.

import { ConvergenceView } from "../convergence.js";
import { MetricsTable } from "../metrics.js";
import { SLOTS } from "../state.js";

/** @typedef {import("../runner.js").Runner} Runner */
/** @typedef {import("../plots.js").Plots} Plots */
/** @typedef {import("../types.js").Metrics} Metrics */
/** @typedef {import("../types.js").Preset} Preset */
/** @typedef {import("../types.js").State} State */
/** @typedef {import("../types.js").Convergence} Convergence */
/** @typedef {import("../../pkg/arclab.js").Lab} Lab */

/** The figures of a lab over `window` ([t0, t1], or null for the whole run). @param {Lab} lab @param {number[] | null} window @returns {Metrics} */
export function labMetrics(lab, window) {
  return window ? lab.metricsWindow(window[0], window[1]) : lab.metrics();
}

/** @param {Lab} lab @returns {Convergence[]} */
export const labConvergence = (lab) => lab.convergence();

/**
 * @typedef {object} FiguresContext
 * @property {Runner} runner
 * @property {() => Plots | undefined} plots
 * @property {Preset[]} presets
 * @property {() => State} state
 * @property {(i: number) => string} slotName
 */

export class Figures {
  /** @param {FiguresContext} ctx */
  constructor(ctx) {
    this.ctx = ctx;
    this.table = new MetricsTable(/** @type {HTMLElement} */ (document.getElementById("metrics")), document.getElementById("metrics-note"));
    this.convergence = new ConvergenceView();
    this.pending = false;
    // The largest error of the run so far [m]: the stage's magnification follows it.
    this.maxErrorM = 0;
    /** @type {{view: number[], window: [number, number]} | null} a lesson's zoom and the window its claim is judged over: the figures' window while the plots show that zoom */
    this.lessonWindow = null;
  }

  // The window the figures cover: the plots' zoom (a lesson's window is a zoom), or null
  // for the whole run.
  /** @returns {[number, number] | null} */
  window() {
    const plots = this.ctx.plots();
    const l = this.lessonWindow;
    if (l && plots && document.body.dataset.lesson !== undefined && Math.abs(plots.view.x0 - l.view[0]) < 1e-9 && Math.abs(plots.view.x1 - l.view[1]) < 1e-9) return l.window;
    if (!plots?.zoomed) return null;
    return [plots.view.x0, plots.view.x1];
  }

  // Zoom and pan move the figures with them, once per frame.
  schedule() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.render();
    });
  }

  render() {
    const { runner, presets, state, slotName } = this.ctx;
    const s = state();
    const preset = presets.find((p) => p.name === s.traj);
    const window = this.window();
    const slots = s.ctrl.map((ctrl, i) => {
      const tag = SLOTS[i];
      const lab = runner.labs[i];
      /** @type {Metrics | null} */
      let metrics = null;
      let status = "";
      if (lab) {
        metrics = lab.len() > 0 ? labMetrics(lab, window) : null;
        if (runner.errors[i]) status = "(stopped)";
        else if (!runner.ended[i]) status = lab.len() > 0 ? "(running)" : "(not started)";
      } else {
        status = "(not run)";
      }
      return { tag, name: slotName(i), metrics, status, openLoop: ctrl.type === "steps" };
    });
    this.table.render(slots, preset ? preset.reported : null, window, Boolean(window && window === this.lessonWindow?.window));
    for (const x of slots) {
      const m = x.metrics?.max_error_m;
      if (typeof m === "number" && Number.isFinite(m)) this.maxErrorM = Math.max(this.maxErrorM, m);
    }
    this.renderConvergence(slots.map((x) => x.metrics));
  }

  // Beside the estimate plot: did each estimate converge on the record so far (O(n) in
  // the core, refreshed with the figures).
  /** @param {(Metrics | null)[]} metrics */
  renderConvergence(metrics) {
    const { runner, slotName, state } = this.ctx;
    this.convergence.render(
      state().ctrl.map((_, i) => {
        const tag = SLOTS[i];
        const lab = runner.labs[i];
        const items = lab && lab.len() > 0 ? labConvergence(lab) : null;
        return {
          tag,
          short: slotName(i),
          items,
          running: Boolean(lab && !runner.ended[i]),
          saturatedS: metrics[i]?.saturated_s ?? 0,
        };
      }),
    );
  }
}
