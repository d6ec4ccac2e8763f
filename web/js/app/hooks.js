// @ts-check
// Stable hooks for the end-to-end tests and the benchmark (window.arclab): read-only
// views of the store, the runs, the plots and the messages, and a few actions.

import { messageTexts } from "../messages.js";
import { clone } from "../state.js";
import { labConvergence, labMetrics } from "./figures.js";

/** @typedef {import("../app.js").App} App */

/** @param {App} app */
export function exposeHooks(app) {
  const labs = () => app.runner.labs;
  /** @type {any} */ (window).arclab = {
    get plots() {
      return app.plots.instances;
    },
    /** @param {string} id */
    plot: (id) => app.plots.byId(id),
    state: () => clone(app.store.state),
    configs: () => labs().map((l) => (l ? l.config() : null)),
    metrics: () => labs().map((l) => (l ? labMetrics(l, null) : null)),
    // The figures the table shows (over its window) and that window ([t0, t1] or null).
    shownMetrics: () => {
      const w = app.figures.window();
      return { window: w, metrics: labs().map((l) => (l ? labMetrics(l, w) : null)) };
    },
    feasibility: () => clone(app.runs.feasibility),
    lessons: () => app.lessons.lessons.map((/** @type {import("../types.js").Lesson} */ l) => l.id),
    /** @param {string} id the lesson as the core describes it (its claim, its prediction) */
    lessonData: (id) => clone(app.lessons.byId(id)),
    convergence: () => labs().map((l) => (l ? labConvergence(l) : null)),
    saturation: () => clone(app.plots.saturation),
    lengths: () => labs().map((l) => (l ? l.len() : 0)),
    messages: () => messageTexts(),
    view: () => ({ ...app.plots.view }),
    /** @param {number} a @param {number} b */
    setView: (a, b) => app.plots.setView(a, b),
    /** @param {unknown} on */
    projector: (on) => app.setProjector(Boolean(on)),
    stage: () => (app.stage.last ? clone(app.stage.last) : null),
    shareUrl: () => app.store.persistNow(),
    frames: () => app.runner.frames,
    frameStats: () => ({ ...app.runner.stats }),
    redrawFromScratch: () => {
      app.plots.cache.clear();
      app.plots.update();
    },
  };
}
