// @ts-check
// The five live plots (uPlot), stacked on one time axis, composed of: what they draw
// (plots/series.js), where the data comes from (plots/sources.js: the core's per-pixel
// min/max decimation of the visible range, so a run of a million samples draws as
// sharply as a short one and zooming in re-decimates), the shared time window
// (plots/view.js), each plot's card and uPlot (plots/build.js) and the PNG export
// (plots/export.js). This module is the redraw loop: one setData per plot per frame,
// plots off screen skipped while a run grows, line widths adapted to dense traces.

import uPlot from "../vendor/uPlot.esm.js";
import { fmtNum, tagList } from "./format.js";
import { buildPlot } from "./plots/build.js";
import { labelGutter, labelsHeight } from "./plots/marks.js";
import { plotsPng } from "./plots/export.js";
import { DEFS, estimateChoices, group, hat, plotDefs, seriesFor, yLabel } from "./plots/series.js";
import { Sources, mergeJoin } from "./plots/sources.js";
import { TimeView } from "./plots/view.js";

export { COLORS } from "./plots/series.js";

/** @typedef {import("../pkg/arclab.js").Lab} Lab */
/** @typedef {import("./types.js").PlotSlot} PlotSlot */
/** @typedef {import("./types.js").SeriesName} SeriesName */
/** @typedef {import("./plots/build.js").Plot} Plot */
/** @typedef {import("./plots/series.js").PlotDef} PlotDef */
/** @typedef {import("./plots/series.js").Series} Series */
/** @typedef {import("./plots/sources.js").SaturationBand} SaturationBand */
/** @typedef {import("./plots/view.js").Window} Window */

const DENSE_TRAVEL = 12; // px of vertical stroke per px of width above which a trace is a band
// Projector mode: thicker lines and larger type.
const PROJECTOR_WIDTH = 1.7;

/**
 * @typedef {object} PlotsOptions
 * @property {() => (Lab | null)[]} getLabs the two slots' sessions
 * @property {() => void} [onFirstTrace] the first trace of a run is drawn
 * @property {(view: Window) => void} [onView] the shared time window changed (zoom, pan, reset, a new run)
 * @property {Record<string, HTMLElement>} [extras] {plotId: element} shown under that plot, kept across
 *   rebuilds (the estimates' convergence under the estimate plot)
 */

// A plot's text alternative, computed from what it draws: over the window, each shown
// trace's least and largest value and its last one (the decimation keeps every bucket's
// extremes, so they are the record's), and which traces are hidden.
/** @param {Plot} p @param {(number | null | undefined)[][]} data @param {number} x0 @param {number} x1 */
export function summarize(p, data, x0, x1) {
  const shown = [];
  const hidden = [];
  p.series.forEach((s, k) => {
    if (p.u.series[k + 1]?.show === false) {
      hidden.push(s.label);
      return;
    }
    let lo = Infinity;
    let hi = -Infinity;
    /** @type {number | null} */
    let last = null;
    for (const v of data[k + 1] ?? []) {
      if (typeof v !== "number" || !Number.isFinite(v)) continue;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
      last = v;
    }
    const unit = s.unit ? ` ${s.unit}` : "";
    shown.push(last === null ? `${s.label}: no data yet` : `${s.label} from ${fmtNum(lo, 3)} to ${fmtNum(hi, 3)}${unit}, last ${fmtNum(last, 3)}${unit}`);
  });
  return `${p.def.title} from t = ${fmtNum(x0, 3)} s to ${fmtNum(x1, 3)} s: ${shown.join("; ") || "no trace shown"}.${hidden.length ? ` Hidden: ${hidden.join(", ")}.` : ""}`;
}

export class Plots {
  /** @param {HTMLElement} root @param {PlotsOptions} options */
  constructor(root, { getLabs, onFirstTrace, onView = () => {}, extras = {} }) {
    this.root = root;
    this.onView = onView;
    this.projector = false;
    /** px the lesson layout's other plots give up to fit the first screen (resize) */
    this.lessonShrink = 0;
    /** a token: the newest settleLesson runs, older ones stop */
    this.settling = 0;
    /** the lesson's "Look at" text (showOnly) */
    this.lookAt = "";
    this.extras = extras;
    this.getLabs = getLabs;
    this.onFirstTrace = onFirstTrace;
    /** @type {Plot[]} */
    this.plots = [];
    /** @type {PlotSlot[]} */
    this.slots = [];
    this.configured = false;
    this.signature = "";
    this.time = new TimeView((view) => {
      this.scheduleRedraw();
      this.onView(view);
    });
    this.sources = new Sources();
    /** @type {string | null} */
    this.estimate = null;
    /** draw the rig's true values beside the estimates (not when an exercise hides the rig) */
    this.showTruth = true;
    /** @type {SeriesName[]} */
    this.estimateChoices = [];
    this.redrawPending = false;
    this.firstTraceSeen = false;
    /** CSS px right of every plot for the traces' end labels: the widest label's. */
    this.gutter = 0;
    /** @type {Set<string>} */
    this.collapsed = new Set();
    /** @type {SaturationBand[]} [{tag, color, intervals}] of the view, for the shaded marks */
    this.saturation = [];
    /** @type {Map<string, boolean>} series label -> hidden, kept across rebuilds */
    this.hidden = new Map();
    // Plots scrolled out of the window are not redrawn while a run grows (their canvases
    // would be rasterised for nobody); they catch up when they scroll back in, and every
    // plot is brought up to date at the end of a run.
    /** @type {Set<string>} */
    this.offscreen = new Set();
    this.visibility = new IntersectionObserver((entries) => this.onVisibility(entries), { rootMargin: "120px 0px" });
    new ResizeObserver(() => this.resize()).observe(root);
  }

  get instances() {
    return this.plots.map((p) => p.u);
  }

  /** @param {string} id */
  byId(id) {
    return this.plots.find((p) => p.def.id === id)?.u ?? null;
  }

  // The decimated series kept between redraws (cleared to redraw from scratch).
  get cache() {
    return this.sources.cache;
  }

  get view() {
    return this.time.view;
  }

  get full() {
    return this.time.full;
  }

  get zoomed() {
    return this.time.zoomed;
  }

  /**
   * A run to draw (or the same run relabelled): the slots' names, terms and estimates,
   * the run's end; `keepView` keeps the zoom, `sameRecord` the decimated data (a relabel).
   * @param {{slots: PlotSlot[], endTime: number, keepView?: boolean, sameRecord?: boolean}} run
   */
  configure({ slots, endTime, keepView = false, sameRecord = false }) {
    this.slots = slots;
    this.configured = true;
    const choices = estimateChoices(slots);
    this.estimateChoices = choices;
    if (!choices.some((c) => c.symbol === this.estimate)) this.estimate = choices[0]?.symbol ?? null;
    if (this.time.setRun(endTime, keepView)) this.onView(this.time.view);
    if (!sameRecord) this.sources.clear();
    this.firstTraceSeen = false;
    /** @param {Series[]} list */
    const thick = (list) => (this.projector ? list.map((x) => ({ ...x, width: x.width * PROJECTOR_WIDTH })) : list);
    const specs = plotDefs(this.projector, choices, this.showTruth).map((def) => ({ def, series: this.unfoldNamed(thick(seriesFor(slots, def, this.estimate, this.showTruth))) }));
    const signature = JSON.stringify([this.projector, this.showTruth, this.lessonLookAt, specs.map((s) => [s.def.id, s.series.map((x) => x.label), this.estimate])]);
    if (signature !== this.signature) this.build(specs);
    this.signature = signature;
    this.update();
  }

  // The same run drawn again (projector mode, another estimate picked).
  reconfigure() {
    if (this.configured) this.configure({ slots: this.slots, endTime: this.full[1], keepView: true });
  }

  // Turns projector mode on or off: the plots are rebuilt with its widths and fonts.
  /** @param {boolean} on */
  setProjector(on) {
    if (this.projector === on) return;
    this.projector = on;
    this.signature = "";
    this.reconfigure();
  }

  /** @param {IntersectionObserverEntry[]} entries */
  onVisibility(entries) {
    let stale = false;
    for (const e of entries) {
      const p = this.plots.find((q) => q.section === e.target);
      if (!p) continue;
      if (e.isIntersecting) {
        this.offscreen.delete(p.def.id);
        stale ||= Boolean(p.stale);
      } else {
        this.offscreen.add(p.def.id);
      }
    }
    if (stale) this.scheduleRedraw();
  }

  /** @param {{def: PlotDef, series: Series[]}[]} specs */
  build(specs) {
    for (const p of this.plots) p.u.destroy();
    this.visibility.disconnect();
    this.offscreen.clear();
    this.root.replaceChildren();
    this.plots = [];
    this.gutter = Math.max(0, ...specs.map((s) => labelGutter(s.series, this.projector)));
    for (const { def, series } of specs) {
      const p = buildPlot(this, def, series);
      this.plots.push(p);
      this.visibility.observe(p.section);
    }
    this.resize();
  }

  // The "Look at" of the lesson open ("" once it is closed).
  get lessonLookAt() {
    return document.body.dataset.lesson !== undefined ? this.lookAt : "";
  }

  // Projector mode folds the controller's terms; a lesson's "Look at" unfolds those it
  // names by their symbol ("PID's I against DCARC's ua"), or all of them when it names
  // "the control input's parts" (or terms) without a symbol.
  /** @param {Series[]} list @returns {Series[]} */
  unfoldNamed(list) {
    const text = this.lessonLookAt;
    if (!text) return list;
    /** @param {string} sym */
    const word = (sym) => new RegExp(`(^|[^\\p{L}\\p{N}_])${sym.replace(/[.*+?^${}()|[\]\\]/g, "\\$&")}($|[^\\p{L}\\p{N}_])`, "u").test(text);
    const terms = list.filter((x) => x.term && x.symbol);
    const named = terms.filter((x) => word(/** @type {string} */ (x.symbol)));
    const all = !named.length && /\b(parts|terms)\b/.test(text);
    return list.map((x) => (x.term && (all || named.includes(x)) ? { ...x, unfold: true } : x));
  }

  // --- what build.js asks of the plots ---------------------------------------------

  /** @param {PlotDef} def */
  yLabel(def) {
    return yLabel(def, this.estimateChoices, this.estimate);
  }

  // In projector mode the estimates' convergence goes under the last estimate plot.
  /** @param {PlotDef} def */
  extraFor(def) {
    return this.extras[def.mini ? (def.last ? "estimate" : "") : def.id] ?? null;
  }

  hasObserver() {
    return this.slots.some((s) => s.observer);
  }

  /** @param {string} id */
  redescribe(id) {
    const p = this.plots.find((q) => q.def.id === id);
    if (p) p.summary.textContent = summarize(p, /** @type {(number | null | undefined)[][]} */ (p.u.data), this.view.x0, this.view.x1);
  }

  /** @param {string} g */
  toggleFold(g) {
    if (this.collapsed.has(g)) this.collapsed.delete(g);
    else this.collapsed.add(g);
    for (const q of this.plots) q.setFold();
    this.resize();
    this.update();
  }

  estimatePicker() {
    const label = document.createElement("label");
    label.className = "inline-select";
    label.textContent = "show ";
    const select = document.createElement("select");
    select.id = "estimate-select";
    select.dataset.testid = "estimate-select";
    for (const c of this.estimateChoices) {
      const o = document.createElement("option");
      o.value = c.symbol;
      o.textContent = `${c.symbol} [${c.unit}]`;
      select.append(o);
    }
    if (this.estimateChoices.length === 0) {
      const o = document.createElement("option");
      o.textContent = "no estimates (PID)";
      select.append(o);
      select.disabled = true;
    }
    select.value = this.estimate ?? "";
    select.addEventListener("change", () => {
      this.estimate = select.value;
      this.reconfigure();
    });
    label.append(select);
    return label;
  }

  // Projector mode with a lesson's card open: the card is a column left of the plots
  // (style.css), and the plots share the first screen.
  get lessonLayout() {
    return this.projector && document.body.dataset.lesson !== undefined && !document.getElementById("lesson-card")?.hidden;
  }

  // The canvas heights of the lesson layout at 1280x720: the error plot's row (the figures
  // beside it) and the rows of the lesson's other plots (an estimate a quarter of a row,
  // any other plot a half) share the height of the window below the plots' top; a
  // plot's head and legend (measured) come off its row. {error, other} in px.
  // The plots the lesson layout fits on the first screen: every unfolded plot but the
  // estimates its "Look at" does not name (by their symbol, "m̂", "D̂₀", or all of them
  // as "estimates"); those come after the first screen (style.css: .aside).
  lessonOpen() {
    const open = this.plots.filter((p) => !this.collapsed.has(group(p.def.id)));
    const minis = open.filter((p) => p.def.mini && p.def.symbol);
    const bySymbol = minis.filter((p) => this.lookAt.includes(hat(/** @type {string} */ (p.def.symbol))));
    // Named by their symbols, those; as "estimates", all; not at all, none.
    const named = bySymbol.length ? bySymbol : /estimate/i.test(this.lookAt) ? minis : [];
    return open.filter((p) => !(p.def.mini && p.def.symbol) || named.includes(p));
  }

  lessonHeights() {
    const top = this.root.getBoundingClientRect().top + window.scrollY;
    const avail = window.innerHeight - top - 10;
    const open = this.lessonOpen();
    /** @param {Plot} p */
    const overhead = (p) => Math.max(40, p.section.offsetHeight - p.u.height);
    const err = open.find((p) => p.def.id === "error");
    const others = open.filter((p) => p !== err);
    const units = others.length * 2;
    const rows = Math.ceil(units / 4);
    // The error plot's head spans its card; beside the figures, its own legend is its overhead.
    const head = err ? /** @type {HTMLElement} */ (err.section.querySelector(".plot-head")).offsetHeight + 12 : 0;
    const legend = err ? Math.max(0, err.host.offsetHeight - err.u.height) : 0;
    const otherOver = Math.max(0, ...others.map(overhead));
    // The figures table beside the error plot, their note across under both (style.css).
    const side = document.getElementById("metrics")?.offsetHeight ?? 0;
    const note = document.getElementById("metrics-note")?.offsetHeight ?? 0;
    const gap = 6;
    // The error plot is as tall as the table beside it (35 % of the height at least, half
    // at most), the rest is the other rows'.
    const errRow = rows ? Math.min(Math.max(side, avail * 0.35 - head - note), avail * 0.5 - head - note) : avail - head - note;
    const error = Math.round(Math.min(420, Math.max(140, errRow - legend)));
    const other = rows ? Math.round(Math.min(300, Math.max(80, (avail - head - note - Math.max(side, error + legend) - rows * gap) / rows - otherOver))) : 200;
    return { error, other: Math.max(60, other - Math.ceil(this.lessonShrink / Math.max(1, rows))) };
  }

  /** @param {PlotDef | undefined} def */
  plotHeight(def) {
    if (this.lessonLayout && this.plots.length) {
      const h = this.lessonHeights();
      return def?.id === "error" ? h.error : h.other;
    }
    if (this.projector) {
      if (def?.id === "error") return Math.round(Math.min(420, Math.max(220, window.innerHeight - 330)));
      return def?.mini ? 190 : 240;
    }
    return Math.round(Math.min(250, Math.max(170, (window.innerHeight - 240) / 3.4)));
  }

  // A plot's width: the column's; half of it for the projector's estimate plots; beside
  // the figures table (projector mode), the error plot's share of the row.
  /** @param {Plot} p */
  plotWidth(p) {
    // Inside the card's padding and border (was: the root's width, so the right 9 px of
    // every plot, its last samples and tick label, were cut off by the card).
    const cs = getComputedStyle(p.section);
    const inset = ["paddingLeft", "paddingRight", "borderLeftWidth", "borderRightWidth"].reduce((s, k) => s + (parseFloat(cs[/** @type {any} */ (k)]) || 0), 0);
    const full = this.root.clientWidth - 2 - Math.ceil(inset);
    // The lesson layout's grid (style.css) gives each plot its cell: the canvas fills it.
    if (this.lessonLayout && !p.section.classList.contains("with-side")) return Math.max(160, p.section.clientWidth - Math.ceil(inset));
    if (p.def.mini) return Math.max(280, Math.floor(full / 2) - 12);
    if (p.section.classList.contains("with-side")) return Math.max(300, Math.floor(full * (this.lessonLayout ? 0.42 : 0.56)) - 14);
    return Math.max(300, full);
  }

  resize() {
    // The lesson layout measures the heads, legends and figures it shares the screen
    // with, which move as the plots are resized (uPlot lays out after a microtask):
    // settleLesson measures again on the next frames and takes what still overflows off
    // the rows of the lesson's other plots.
    this.lessonShrink = 0;
    const lesson = this.lessonLayout;
    // A lesson's one other plot takes the whole row under the error plot; the others a
    // half each; the estimates its "Look at" does not name go after them.
    const open = lesson ? this.lessonOpen() : [];
    const others = open.filter((p) => p.def.id !== "error");
    for (const p of this.plots) {
      p.section.classList.toggle("wide", lesson && others.length === 1 && others[0] === p);
      p.section.classList.toggle("aside", lesson && !this.collapsed.has(group(p.def.id)) && !open.includes(p));
    }
    this.sizePass();
    if (lesson) this.settleLesson(0);
    this.scheduleRedraw();
  }

  // The canvas height that holds the end labels of a plot's shown traces stacked (three
  // slots' controller terms: a dozen) above its axes.
  /** @param {Plot} p */
  labelRoom(p) {
    const shown = p.series.filter((x, k) => x.end && p.u.series[k + 1]?.show !== false).length;
    const axes = p.u.bbox.height ? p.u.height - p.u.bbox.height / (uPlot.pxRatio || 1) : 60;
    return Math.ceil(labelsHeight(shown, this.projector) + axes);
  }

  sizePass() {
    for (const p of this.plots) {
      if (this.collapsed.has(group(p.def.id))) continue;
      const width = this.plotWidth(p);
      const height = this.lessonLayout ? this.plotHeight(p.def) : Math.max(this.plotHeight(p.def), this.labelRoom(p));
      if (p.u.width !== width || p.u.height !== height) p.u.setSize({ width, height });
    }
  }

  /** @param {number} n the passes so far */
  settleLesson(n) {
    const token = (this.settling = (this.settling ?? 0) + 1);
    requestAnimationFrame(() => {
      if (token !== this.settling || !this.lessonLayout) return;
      this.sizePass(); // with the heads and legends as they are now laid out
      requestAnimationFrame(() => {
        if (token !== this.settling) return;
        const hosts = this.lessonOpen().map((p) => p.host.getBoundingClientRect().bottom + window.scrollY);
        const over = Math.max(0, ...hosts) - (window.innerHeight - 4);
        if (over <= 0.5 || n >= 5) return;
        this.lessonShrink += Math.ceil(over);
        this.sizePass();
        this.scheduleRedraw();
        this.settleLesson(n + 1);
      });
    });
  }

  // A lesson shows its plots and folds the others (each can be unfolded again); its
  // "Look at" text says which estimates the lesson layout puts first (lessonOpen).
  /** @param {string[]} ids @param {string} [lookAt] */
  showOnly(ids, lookAt = this.lookAt) {
    this.lookAt = lookAt;
    this.collapsed = new Set(DEFS.map((d) => d.id).filter((id) => !ids.includes(id)));
    for (const p of this.plots) p.setFold();
    this.resize();
    this.update();
  }

  // --- the shared view (plots/view.js) ---------------------------------------------

  /** @param {number} x0 @param {number} x1 */
  setView(x0, x1) {
    this.time.set(x0, x1);
  }

  resetView() {
    this.time.reset();
  }

  /** @param {number} factor */
  zoomBy(factor) {
    this.time.zoomBy(factor);
  }

  /** @param {number} fraction */
  panBy(fraction) {
    this.time.panBy(fraction);
  }

  // --- the redraw loop -------------------------------------------------------------

  // Coalesces zoom, pan and resize into one redraw per frame.
  scheduleRedraw() {
    if (this.redrawPending) return;
    this.redrawPending = true;
    requestAnimationFrame(() => {
      this.redrawPending = false;
      this.update();
    });
  }

  // Re-decimates every shown plot over the view and hands the result to uPlot.
  // `refreshTruth` forces the truth columns to be re-read (at the end of a run);
  // `onscreenOnly` (the frames of a growing run) leaves plots outside the window stale.
  update({ refreshTruth = true, onscreenOnly = false } = {}) {
    const labs = this.getLabs();
    const { x0, x1 } = this.view;
    let drew = false;
    let marked = false;
    for (const p of this.plots) {
      if (this.collapsed.has(group(p.def.id))) continue;
      p.stale = onscreenOnly && this.offscreen.has(p.def.id);
      if (p.stale) continue;
      const buckets = Math.max(64, Math.round(p.u.bbox.width || p.host.clientWidth));
      if (p.def.marks && !marked) {
        this.saturation = this.sources.saturation(this.slots, labs, x0, x1, buckets);
        marked = true;
      }
      if (p.satNote) this.showSaturationNote(p.satNote);
      const tables = p.series.map((s) => this.sources.fetch(s, labs, x0, x1, buckets, refreshTruth));
      const data = mergeJoin(tables);
      this.adaptWidths(p, tables, buckets);
      p.u.setData(/** @type {uPlot.AlignedData} */ (data));
      if (!onscreenOnly) p.summary.textContent = summarize(p, data, x0, x1);
      if (p.def.id !== "position" && data[0].length > 1) drew = true;
    }
    if (drew && !this.firstTraceSeen) {
      this.firstTraceSeen = true;
      this.onFirstTrace?.();
    }
  }

  /** @param {HTMLElement} node */
  showSaturationNote(node) {
    const hit = this.saturation.filter((b) => b.intervals.length);
    node.hidden = hit.length === 0;
    node.textContent = hit.length
      ? `shaded: the amplifier at its limit in slot${hit.length > 1 ? "s" : ""} ${tagList(hit.map((b) => b.tag))} (for how long: the figures table)`
      : "";
  }

  // A trace whose min/max decimation zig-zags over many times the plot's height per
  // pixel (quantisation chatter, noise) reads as a filled band at any line width; it is
  // stroked as a 1 px hairline, which software rasterisers draw several times faster
  // than wide anti-aliased strokes. Smooth traces keep their width.
  /** @param {Plot} p @param {import("./plots/sources.js").Table[]} tables @param {number} widthPx */
  adaptWidths(p, tables, widthPx) {
    let lo = Infinity;
    let hi = -Infinity;
    for (const [, ys] of tables) {
      for (const v of ys) {
        if (v === null) continue;
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
    }
    const range = hi - lo;
    const heightPx = p.u.bbox.height || p.u.height;
    tables.forEach(([, ys], i) => {
      let travel = 0;
      /** @type {number | null} */
      let prev = null;
      for (const v of ys) {
        if (v === null) continue;
        if (prev !== null) travel += Math.abs(v - prev);
        prev = v;
      }
      const dense = range > 0 && (travel / range) * heightPx > DENSE_TRAVEL * widthPx;
      const series = p.u.series[i + 1];
      if (series) series.width = dense ? 1 / (uPlot.pxRatio || 1) : p.series[i].width;
    });
  }

  // One PNG of every shown plot with its title and a legend drawn from the series.
  /** @param {string} heading */
  async exportPng(heading) {
    // Plots left stale off screen during a run are brought up to date (uPlot draws in a
    // microtask, done before this function goes on).
    if (this.plots.some((p) => p.stale)) {
      this.update({ refreshTruth: false });
      await Promise.resolve();
    }
    return plotsPng(this.plots.filter((p) => !this.collapsed.has(group(p.def.id))), heading);
  }
}
