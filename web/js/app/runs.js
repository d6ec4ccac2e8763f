// @ts-check
// The run of every slot: rebuilt at t = 0 when anything shared changes (debounced while a
// value is being typed), retuned live when a slot's gains change, relabelled when a name
// changes; each animation frame redraws the plots, the stage and (a few times a second)
// the figures; the end of a run judges the lesson's claim.

import { announce } from "../announce.js";
import { checkFeasibility } from "../feasibility.js";
import { fmtFigure, splitName, tagList } from "../format.js";
import { hintFor } from "../hints.js";
import { controllerLong } from "../labels.js";
import { clearMessages, setMessage } from "../messages.js";
import { SLOTS, slotConfig } from "../state.js";

/** @typedef {import("../app.js").App} App */
/** @typedef {import("../types.js").ControllerConfig} ControllerConfig */
/** @typedef {import("../types.js").PlotSlot} PlotSlot */
/** @typedef {import("../types.js").Verdict} Verdict */

const RESTART_DEBOUNCE_MS = 250;
const METRICS_EVERY_MS = 120;
const RELABEL_AFTER_MS = 400;

// The projection's bounds [min, max] of each estimate of a controller config (in the
// order of its estimates), or null when it adapts nothing.
/** @param {ControllerConfig} ctrl @returns {[number, number][] | null} */
function projectionBounds(ctrl) {
  // DRC adapts nothing, AC has no projection; a switched-off projection has no bounds.
  if (ctrl.projection === false) return null;
  const { theta_min: lo, theta_max: hi } = ctrl;
  if (Array.isArray(lo) && Array.isArray(hi) && ctrl.type !== "drc" && ctrl.type !== "ac") {
    return lo.map((v, k) => [v, hi[k]]);
  }
  if (ctrl.type === "arc-lugre") return [[Number(ctrl.d0_min_v), Number(ctrl.d0_max_v)]];
  return null;
}

export class Runs {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.runId = 0;
    this.restartTimer = 0;
    this.relabelTimer = 0;
    this.lastMetrics = 0;
    this.metricsCost = 0;
    /** @type {number | null} */
    this.firstTraceMs = null;
    this.holdPaused = false; // the lecturer paused: rebuilt runs wait at t = 0 for Play
    /** @type {unknown[]} */
    this.feasibility = [];
  }

  /** @param {boolean} keepView */
  scheduleRestart(keepView) {
    clearTimeout(this.restartTimer);
    this.restartTimer = setTimeout(() => this.restart({ keepView }), RESTART_DEBOUNCE_MS);
  }

  // Rebuilds every slot's lab at t = 0 and draws the reference; plays unless the lecturer paused.
  restart({ keepView = false, play = !this.holdPaused } = {}) {
    const { api, runner, plots, stage, figures, topBar } = this.app;
    if (play) this.holdPaused = false;
    clearTimeout(this.restartTimer);
    this.runId++;
    document.body.dataset.done = "0";
    document.body.dataset.run = String(this.runId);
    clearMessages("run:");
    const configs = this.app.state.ctrl.map((_, i) => slotConfig(this.app.state, i));
    // Before the run: can the amplifier drive this reference at all? Said, never hidden.
    const { checks, notice } = checkFeasibility(api, configs);
    this.feasibility = checks;
    if (notice) setMessage("run:feasibility", notice, "warn");
    runner.load(configs);
    const first = runner.labs.find(Boolean);
    const slots = this.plotSlots();
    plots.configure({ slots, endTime: runner.endTime, keepView });
    figures.maxErrorM = 0;
    stage.reset(slots);
    this.lastMetrics = 0;
    figures.render();
    runner.setSpeed(this.app.state.speed);
    // A lesson opened waits armed for Play; a judged one waits for this run's verdict.
    this.app.lessons?.restarted(play && Boolean(first));
    if (!first) this.onDone();
    else if (play) runner.play();
    topBar.updatePlayButton();
    topBar.updateStatus();
  }

  // What the plots draw of each slot that runs: its name, terms, estimates and bounds.
  /** @returns {PlotSlot[]} */
  plotSlots() {
    const { runner, slotPanels } = this.app;
    const ctrl = this.app.state.ctrl;
    /** @type {PlotSlot[]} */
    const slots = [];
    runner.labs.forEach((lab, i) => {
      if (!lab) return;
      /** @type {import("../types.js").SeriesNames} */
      const names = lab.seriesNames();
      slots.push({
        i,
        tag: SLOTS[i],
        short: slotPanels[i].name,
        terms: names.terms.map((n, index) => ({ index, ...splitName(n) })),
        estimates: names.estimates.map((n, index) => ({ index, ...splitName(n) })),
        observer: ctrl[i].type === "arc-lugre",
        bounds: projectionBounds(ctrl[i]),
      });
    });
    return slots;
  }

  // A slot's name changed (typed, or its gains): the legends and the table follow,
  // without restarting the run.
  relabel() {
    clearTimeout(this.relabelTimer);
    const { runner, plots, stage, figures } = this.app;
    if (!runner.labs.some(Boolean)) return;
    const slots = this.plotSlots();
    plots.configure({ slots, endTime: runner.endTime, keepView: true, sameRecord: true });
    stage.slots = slots;
    figures.render();
  }

  // Gains move under a slider: relabel once the hand stops.
  scheduleRelabel() {
    clearTimeout(this.relabelTimer);
    this.relabelTimer = setTimeout(() => this.relabel(), RELABEL_AFTER_MS);
  }

  // New gains were taken: during a run the store's check retuned the slot's session
  // (labstore.js: checking them there is applying them); after the end, a replay with
  // the new gains.
  applyGains() {
    if (this.app.runner.finished()) this.scheduleRestart(true);
  }

  /** @param {boolean} done */
  onFrame(done) {
    const { runner, plots, stage, figures, topBar } = this.app;
    plots.update({ refreshTruth: done, onscreenOnly: !done });
    // The stage moves with the run, unless reduced motion is asked for (drawn at the end).
    if (done || (stage.visible && !stage.reducedMotion)) stage.draw(runner.labs, null, figures.maxErrorM);
    // The figures are computed over the whole record (O(n)): refreshed a few times a
    // second, less often when a long record makes them costly.
    const now = performance.now();
    if (done || now - this.lastMetrics > Math.max(METRICS_EVERY_MS, 20 * this.metricsCost)) {
      figures.render();
      this.metricsCost = performance.now() - now;
      this.lastMetrics = performance.now();
    }
    topBar.updateStatus();
  }

  onDone() {
    const { runner, stage, figures, topBar } = this.app;
    if (!runner.finished()) return;
    const verdict = this.judgeLesson();
    announce([this.doneText(), verdict].filter(Boolean).join(" "));
    figures.render();
    // The lesson layout shares the screen with heads and figures the run's end has changed
    // (a saturation note, the figures' own height).
    if (this.app.plots.lessonLayout) this.app.plots.resize();
    stage.draw(runner.labs, null, figures.maxErrorM);
    topBar.updatePlayButton();
    topBar.updateStatus();
    document.body.dataset.done = "1";
  }

  // What a screen reader is told when a run ends: its end and each slot's largest error
  // over the motion, from the core's figures of this run (not when an exercise hides the
  // figures).
  doneText() {
    const { runner, slotPanels } = this.app;
    const hidden = this.app.exercise?.hide.includes("figures") ?? false;
    const parts = runner.labs.map((lab, i) => {
      if (!lab) return null;
      const m = /** @type {import("../types.js").Metrics} */ (lab.metrics());
      const e = m.max_error_m;
      return `${SLOTS[i]} ${slotPanels[i].name} ${e === null ? "no figure" : `${fmtFigure(e * 1e6)} µm`}`;
    });
    const shown = parts.filter(Boolean);
    const failed = runner.errors.map((e, i) => (e ? SLOTS[i] : null)).filter(Boolean);
    return `Run finished at t = ${runner.time.toFixed(3)} s.${shown.length && !hidden ? ` Max |e| over the motion: ${shown.join(", ")}.` : ""}${
      failed.length ? ` Slot ${tagList(/** @type {string[]} */ (failed))} stopped early: see the message.` : ""
    }`;
  }

  // The lesson's claim, judged by the core on both finished runs, and which prediction
  // they bear out; returns the words the card shows (for the live region), "" without a
  // lesson.
  judgeLesson() {
    const { lessons, runner, api } = this.app;
    const lesson = lessons?.current;
    const [a, b] = runner.labs;
    if (!lesson) return "";
    if (!a || !b || runner.errors.some(Boolean)) {
      return lessons.verdict({ held: false, claim: "A slot did not run to the end, so the claim cannot be judged.", explanation: lesson.why }, null);
    }
    try {
      const verdict = /** @type {Verdict} */ (api.lessonVerdict(lesson.id, a, b));
      return lessons.verdict(verdict, api.lessonOutcome(lesson.id, a, b) ?? null);
    } catch (err) {
      return lessons.verdict({ held: false, claim: `The claim could not be judged: ${err.message}.`, explanation: lesson.why }, null);
    }
  }

  onFirstTrace() {
    if (this.firstTraceMs !== null) return;
    this.firstTraceMs = performance.now();
    performance.mark("arclab:first-trace");
    document.body.dataset.firstTraceMs = this.firstTraceMs.toFixed(1);
  }

  /** @param {number} i @param {string} msg @param {number | null} t */
  onSlotError(i, msg, t) {
    const tag = SLOTS[i];
    const who = `Slot ${tag} (${controllerLong(this.app.state.ctrl[i].type)})`;
    setMessage(
      `run:${i}`,
      t === null ? `${who} cannot start: ${msg}. ${hintFor(msg, tag)}` : `${who} stopped: ${msg}. ${hintFor(msg, tag)}`,
    );
  }

  // A finished run's stage follows the plots' cursor (they share it); off the plots,
  // the end of the run.
  stageAtCursor(leave = false) {
    const { runner, plots, stage, figures } = this.app;
    if (!runner.finished()) return;
    let t = null;
    if (!leave) {
      for (const u of plots.instances) {
        if (u.cursor.left != null && u.cursor.left >= 0) {
          t = u.posToVal(u.cursor.left, "x");
          break;
        }
      }
    }
    stage.draw(runner.labs, Number.isFinite(t) ? t : null, figures.maxErrorM);
  }
}
