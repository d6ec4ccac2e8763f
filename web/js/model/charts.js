// @ts-check
// uPlot charts of the model page, styled like the lab's plots: a card with a title, a
// subtitle saying what is drawn, axes labelled with their units, legible fonts.

import uPlot from "../../vendor/uPlot.esm.js";
import { fmtPlain } from "../format.js";
import { GRID, INK, font } from "../plotstyle.js";

export const C = {
  meas: "#1b2430",
  model: "#1f5fc4",
  before: "#d35400",
  resid: "#b3261e",
  band: "#6b7785",
  pos: "#1f8a4c",
  neg: "#8e44ad",
};
const FONT = font(14);
const LABEL_FONT = font(14, 600);

/** @param {string} label @param {Partial<uPlot.Axis>} [extra] @returns {uPlot.Axis} */
function axis(label, extra = {}) {
  return {
    label,
    stroke: INK,
    font: FONT,
    labelFont: LABEL_FONT,
    labelSize: 22,
    grid: { stroke: GRID, width: 1 },
    ticks: { stroke: GRID, width: 1 },
    ...extra,
  };
}

/**
 * A chart: its id, titles, the axes' labels with their units, dots or lines, a log y axis.
 * @typedef {{id: string, title: string, sub?: string, x: string, y: string, scatter?: boolean, logY?: boolean,
 *   height?: number, hooks?: uPlot.Hooks.Arrays}} ChartDef
 */
/**
 * One series of a chart (dots when `scatter`, else a line).
 * @typedef {{label: string, color: string, dash?: number[], width?: number, scatter?: boolean, size?: number, spanGaps?: boolean}} SeriesDef
 */

// A chart card in `host`.
export class Chart {
  /** @param {HTMLElement} host @param {ChartDef} def */
  constructor(host, def) {
    this.def = def;
    const card = document.createElement("figure");
    card.className = "plot mplot";
    card.dataset.testid = `chart-${def.id}`;
    const head = document.createElement("figcaption");
    head.className = "plot-head";
    const h = document.createElement("h3");
    h.id = `chart-title-${def.id}`;
    h.textContent = def.title;
    this.subEl = document.createElement("span");
    this.subEl.className = "sub";
    this.subEl.textContent = def.sub ?? "";
    head.append(h, this.subEl);
    this.plotHost = document.createElement("div");
    this.plotHost.className = "plot-host";
    // The drawing's text alternative, computed from its data in set().
    this.summary = document.createElement("p");
    this.summary.className = "sr";
    this.summary.id = `chart-summary-${def.id}`;
    this.summary.dataset.testid = `chart-summary-${def.id}`;
    card.append(head, this.summary, this.plotHost);
    host.append(card);
    this.card = card;
    /** @type {uPlot | null} */
    this.u = null;
    /** @type {number[] | undefined} a fixed vertical scale */
    this.yRange = undefined;
    /** @type {number[][]} */
    this.bands = [];
    this.key = "";
  }

  /** @param {string} text */
  setSub(text) {
    this.subEl.textContent = text;
  }

  width() {
    return Math.max(320, this.plotHost.clientWidth || this.card.clientWidth - 20);
  }

  /** @param {SeriesDef[]} seriesDefs */
  build(seriesDefs) {
    const d = this.def;
    const series = [
      { label: d.x },
      ...seriesDefs.map((s) => {
        const dots = s.scatter ?? d.scatter; // a series may differ from its chart
        return {
          label: s.label,
          stroke: s.color,
          width: s.width ?? (dots ? 1 : 1.6),
          dash: s.dash,
          paths: dots ? () => /** @type {null} */ (null) : undefined,
          points: dots ? { show: true, size: s.size ?? 3, stroke: s.color, fill: s.color, width: 0 } : { show: false },
          spanGaps: s.spanGaps ?? false,
        };
      }),
    ];
    const opts = {
      width: this.width(),
      height: d.height ?? 250,
      pxAlign: 0,
      legend: { show: true, live: false },
      cursor: { drag: { x: !d.scatter, y: false }, points: { show: false } },
      scales: {
        x: { time: false },
        y: d.logY ? { distr: 3 } : { auto: true, range: (/** @type {uPlot} */ u, /** @type {number} */ lo, /** @type {number} */ hi) => /** @type {uPlot.Range.MinMax} */ (this.yRange ? this.yRange : uPlot.rangeNum(lo, hi, 0.1, true)) },
      },
      axes: [
        axis(d.x),
        axis(d.y, {
          size: 70,
          values: d.logY ? (/** @type {uPlot} */ u, /** @type {number[]} */ splits) => splits.map((v) => (v == null ? "" : v >= 1 ? String(v) : Number(v.toPrecision(1)).toString())) : undefined,
        }),
      ],
      series,
      hooks: { ...(d.hooks ?? {}), draw: [...(d.hooks?.draw ?? []), (/** @type {uPlot} */ u) => this.drawBands(u)] },
    };
    this.u?.destroy();
    /** @type {uPlot.AlignedData} */
    const empty = [[], ...seriesDefs.map(() => /** @type {number[]} */ ([]))];
    this.u = new uPlot(/** @type {uPlot.Options} */ (opts), empty, this.plotHost);
    const wrap = this.u.root.querySelector(".u-wrap");
    wrap?.setAttribute("role", "img");
    wrap?.setAttribute("aria-labelledby", `chart-title-${d.id}`);
    wrap?.setAttribute("aria-describedby", `chart-summary-${d.id}`);
    this.key = seriesDefs.map((s) => s.label).join("|");
  }

  // data: [x, y1, y2, ...] with seriesDefs matching.
  // yRange: [min, max] to fix the vertical scale, or nothing for auto.
  /** @param {SeriesDef[]} seriesDefs @param {(number | null | undefined)[][]} data @param {number[]} [yRange] */
  set(seriesDefs, data, yRange) {
    const key = seriesDefs.map((s) => s.label).join("|");
    if (!this.u || key !== this.key) this.build(seriesDefs);
    this.yRange = yRange;
    // A value the core left out (NaN: a sample a defect of the record spoils) is a gap.
    const gaps = data.map((col, i) => (i === 0 ? col : col.map((v) => (v == null || Number.isFinite(v) ? v : null))));
    this.u?.setData(/** @type {uPlot.AlignedData} */ (gaps), true);
    this.summary.textContent = summarize(this.def, seriesDefs, gaps);
  }

  // Shaded stretches of the x axis ([from, to] in data units): where the diagnosis
  // located what is left. Kept across data updates; card[data-bands] for tests.
  /** @param {number[][]} bands */
  setBands(bands) {
    this.bands = bands;
    this.card.dataset.bands = JSON.stringify(bands);
    this.u?.redraw(false, false);
  }

  /** @param {uPlot} u */
  drawBands(u) {
    if (!this.bands?.length) return;
    const { left, top, width, height } = u.bbox;
    const ctx = u.ctx;
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, top, width, height);
    ctx.clip();
    ctx.fillStyle = "rgba(214, 120, 0, 0.16)";
    ctx.strokeStyle = "rgba(214, 120, 0, 0.7)";
    for (const [a, b] of this.bands) {
      const x0 = u.valToPos(a, "x", true);
      const x1 = u.valToPos(b, "x", true);
      ctx.fillRect(Math.min(x0, x1), top, Math.abs(x1 - x0), height);
      ctx.strokeRect(Math.min(x0, x1), top, Math.abs(x1 - x0), height);
    }
    ctx.restore();
  }

  resize() {
    if (this.u) this.u.setSize({ width: this.width(), height: this.def.height ?? 250 });
  }
}

// What a chart shows, in words: the x range, and each series' least and largest value.
/** @param {ChartDef} def @param {SeriesDef[]} seriesDefs @param {(number | null | undefined)[][]} data */
function summarize(def, seriesDefs, data) {
  /** @param {(number | null | undefined)[] | undefined} vs */
  const range = (vs) => {
    let lo = Infinity;
    let hi = -Infinity;
    for (const v of vs ?? []) {
      if (typeof v !== "number" || !Number.isFinite(v)) continue;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    return lo <= hi ? `from ${fmtPlain(lo, 3)} to ${fmtPlain(hi, 3)}` : "no data";
  };
  const parts = seriesDefs.map((s, k) => `${s.label} ${range(data[k + 1])}`);
  return `${def.title}: ${def.x} ${range(data[0])}; ${def.y}: ${parts.join("; ")}.`;
}

// Sorts the pairs (x[i], ys[j][i]) by x, as uPlot wants its x ascending.
/** @param {number[]} x @param {...(number | null)[]} ys @returns {(number | null)[][]} */
export function sortedBy(x, ...ys) {
  const idx = x.map((_, i) => i).sort((a, b) => x[a] - x[b]);
  return [idx.map((i) => x[i]), ...ys.map((y) => idx.map((i) => y[i]))];
}
