// @ts-check
// Building one plot: its card (title, subtitle, fold button, the estimate picker, the
// saturation note, what goes under it) and its uPlot with the page's axes, legend,
// cursor and bindings: drag zooms, Shift+drag pans, double-click resets.

import uPlot from "../../vendor/uPlot.esm.js";
import { fmtNum, fmtReading, isNum } from "../format.js";
import { GRID, INK, font } from "../plotstyle.js";
import { drawBands } from "../saturation.js";
import { drawMarks } from "./marks.js";
import { group } from "./series.js";

/** @typedef {import("./series.js").PlotDef} PlotDef */
/** @typedef {import("./series.js").Series} Series */
/** @typedef {import("./sources.js").SaturationBand} SaturationBand */
/** @typedef {import("./view.js").TimeView} TimeView */

/**
 * A plot on the page.
 * @typedef {object} Plot
 * @property {PlotDef} def
 * @property {Series[]} series
 * @property {HTMLElement} section
 * @property {HTMLElement} host
 * @property {HTMLElement | null} satNote
 * @property {uPlot} u
 * @property {() => void} setFold
 * @property {HTMLElement} summary the plot's text alternative (what it shows, computed from its data)
 * @property {boolean} [stale] left out of date while off screen
 */

/**
 * What a plot needs of the plots it belongs to.
 * @typedef {object} PlotHost
 * @property {boolean} projector
 * @property {number} gutter CSS px right of every plot for the end labels (one for all, so the time axes align)
 * @property {TimeView} time
 * @property {Set<string>} collapsed
 * @property {Map<string, boolean>} hidden series label -> hidden, kept across rebuilds
 * @property {SaturationBand[]} saturation
 * @property {HTMLElement} root
 * @property {(def: PlotDef) => string} yLabel
 * @property {(def: PlotDef) => number} plotHeight
 * @property {(def: PlotDef) => HTMLElement | null} extraFor
 * @property {() => HTMLElement} estimatePicker
 * @property {() => boolean} hasObserver
 * @property {(g: string) => void} toggleFold
 * @property {(id: string) => void} redescribe a trace was shown or hidden: the summary follows
 */

const FONT = font(15);
const LABEL_FONT = font(15, 600);
const Y_AXIS_SIZE = 74; // one fixed width for every plot keeps their time axes aligned
const SYNC = uPlot.sync("arclab-time");

/** @param {number} v */
function tick(v) {
  return fmtNum(Math.abs(v) < 1e-12 ? 0 : v, 4);
}

/** @param {string} tag @param {string} [cls] @param {string} [text] */
function node(tag, cls, text) {
  const n = document.createElement(tag);
  if (cls) n.className = cls;
  if (text !== undefined) n.textContent = text;
  return n;
}

/** One plot's card and uPlot, appended to the host's root. @param {PlotHost} h @param {PlotDef} def @param {Series[]} series @returns {Plot} */
export function buildPlot(h, def, series) {
  const section = node("section", "plot");
  section.id = `plot-${def.id}`;
  section.dataset.plot = def.id;
  const head = node("div", "plot-head");
  const title = node("h3", undefined, def.title);
  title.id = `plot-title-${def.id}`;
  title.append(" ", node("span", "sub", def.sub));
  // The text alternative of the drawing: each trace's range over the window and its last
  // value (plots.js summarize), read by a screen reader through aria-describedby.
  const summary = node("p", "sr plot-summary", "");
  summary.id = `plot-summary-${def.id}`;
  summary.dataset.testid = `plot-summary-${def.id}`;
  head.append(title);
  if (def.id === "estimate") head.append(h.estimatePicker());
  /** @type {HTMLElement | null} */
  let satNote = null;
  if (def.marks) {
    satNote = node("span", "sat-note");
    satNote.dataset.testid = `sat-note-${def.id}`;
    satNote.hidden = true;
    head.append(satNote);
  }
  const extra = h.extraFor(def);
  if (def.mini) section.classList.add("mini");
  if (extra && def.id === "error" && h.projector) section.classList.add("with-side");
  if (def.id === "friction" && !h.hasObserver()) head.append(node("span", "note", "(ẑ only with ARC + LuGre)"));
  const fold = /** @type {HTMLButtonElement} */ (node("button", "fold"));
  fold.type = "button";
  fold.title = "Hide or show this plot";
  const host = node("div", "plot-host");
  section.append(head, summary, host);
  if (extra) section.append(extra);
  head.append(fold);
  h.root.append(section);
  const setFold = () => {
    const c = h.collapsed.has(group(def.id));
    section.classList.toggle("collapsed", c);
    fold.textContent = c ? "Show ▸" : "Hide ▾";
    fold.setAttribute("aria-expanded", String(!c));
  };
  fold.addEventListener("click", () => h.toggleFold(group(def.id)));
  setFold();
  const u = new uPlot(options(h, def, series), [[]], host);
  describePlot(u, def);
  return { def, series, section, host, satNote, u, setFold, summary };
}

// A screen reader meets the drawing as one image named by the plot's title and described
// by its summary; the legend's entries are buttons that show or hide their trace, by keyboard too.
/** @param {uPlot} u @param {PlotDef} def */
function describePlot(u, def) {
  const wrap = /** @type {HTMLElement | null} */ (u.root.querySelector(".u-wrap"));
  if (wrap) {
    wrap.setAttribute("role", "img");
    wrap.setAttribute("aria-labelledby", `plot-title-${def.id}`);
    wrap.setAttribute("aria-describedby", `plot-summary-${def.id}`);
  }
  const rows = /** @type {HTMLElement[]} */ ([...u.root.querySelectorAll(".u-legend .u-series")]);
  rows.forEach((row, i) => {
    if (i === 0) return; // the time column: no trace
    const cell = /** @type {HTMLElement | null} */ (row.querySelector("th"));
    if (!cell) return;
    cell.tabIndex = 0;
    cell.setAttribute("role", "button");
    cell.setAttribute("aria-pressed", String(u.series[i].show !== false));
    cell.title = "Show or hide this trace (Enter or Space)";
    cell.addEventListener("keydown", (e) => {
      if (e.key !== "Enter" && e.key !== " ") return;
      e.preventDefault();
      e.stopPropagation();
      u.setSeries(i, { show: !u.series[i].show });
    });
  });
}

/** Marks each legend button pressed or not as its trace is shown. @param {uPlot} u */
function syncLegend(u) {
  const rows = /** @type {HTMLElement[]} */ ([...u.root.querySelectorAll(".u-legend .u-series")]);
  rows.forEach((row, i) => {
    if (i > 0) row.querySelector("th")?.setAttribute("aria-pressed", String(u.series[i]?.show !== false));
  });
}

/** @param {PlotHost} h @param {PlotDef} def @param {Series[]} series @returns {uPlot.Options} */
function options(h, def, series) {
  const projector = h.projector;
  const axisFont = projector ? font(19) : FONT;
  const axisCommon = { stroke: INK, font: axisFont, grid: { stroke: GRID, width: 1 }, ticks: { stroke: GRID, width: 1 } };
  return {
    width: Math.max(300, h.root.clientWidth - 2),
    height: h.plotHeight(def),
    class: `uplot-${def.id}`,
    // Room right of the plot for the traces' end labels (marks.js), the same in every
    // plot so that their time axes stay aligned.
    padding: [null, h.gutter || null, null, null],
    legend: { show: true, live: true },
    cursor: {
      sync: { key: SYNC.key, setSeries: false },
      drag: { x: true, y: false, setScale: false },
      points: { size: 7 },
      bind: {
        mousedown: (u, targ, handler) => (e) => {
          if (e.button !== 0 || e.target !== targ) return null;
          if (e.shiftKey) {
            h.time.startPan(e, u.bbox.width / uPlot.pxRatio);
            return null;
          }
          return handler(e);
        },
        dblclick: (u, targ) => (e) => {
          if (e.target === targ) h.time.reset();
          return null;
        },
      },
    },
    scales: {
      x: { time: false, auto: false, range: () => [h.time.view.x0, h.time.view.x1] },
      y: {
        range: (u, min, max) => {
          if (!isNum(min) || !isNum(max)) return [-1, 1];
          let lo = min;
          let hi = max;
          if (hi - lo < def.minSpan) {
            const c = (lo + hi) / 2;
            lo = c - def.minSpan / 2;
            hi = c + def.minSpan / 2;
          }
          const pad = (hi - lo) * 0.08;
          return [lo - pad, hi + pad];
        },
      },
    },
    axes: [
      { ...axisCommon, size: projector ? 40 : 34, space: projector ? 75 : 50, values: (u, splits) => splits.map((v) => `${tick(v)} s`) },
      {
        ...axisCommon,
        label: h.yLabel(def),
        labelFont: projector ? font(19, 600) : LABEL_FONT,
        labelSize: projector ? 28 : 24,
        labelGap: 0,
        size: Y_AXIS_SIZE,
        values: (u, splits) => splits.map(tick),
      },
    ],
    series: [
      { label: "t", value: (u, v) => (isNum(v) ? `${v.toFixed(4)} s` : "–") },
      ...series.map((s) => ({
        label: s.label,
        stroke: s.color,
        width: s.width,
        dash: s.dash?.length ? s.dash : undefined,
        spanGaps: true,
        // Projector mode folds the controller's terms away (a legend click shows them).
        show: !(h.hidden.get(s.label) ?? (projector && s.term && !s.unfold)),
        points: { show: false },
        /** @param {uPlot} u @param {number | null} v */
        value: (u, v) => (isNum(v) ? `${fmtReading(v)} ${s.unit}` : "–"),
      })),
    ],
    hooks: {
      setSelect: [
        (u) => {
          const { left, width } = u.select;
          if (width > 3) h.time.set(u.posToVal(left, "x"), u.posToVal(left + width, "x"));
          u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
        },
      ],
      draw: [
        ...(def.marks ? [(/** @type {uPlot} */ u) => drawBands(u, h.saturation)] : []),
        (/** @type {uPlot} */ u) => drawMarks(u, series, projector),
      ],
      setSeries: [
        (u, i) => {
          if (i != null && u.series[i]) h.hidden.set(String(u.series[i].label), !u.series[i].show);
          syncLegend(u);
          h.redescribe(def.id);
        },
      ],
    },
    plugins: [],
  };
}
