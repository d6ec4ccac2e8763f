// @ts-check
// The data of the plots, read from the labs in wasm memory: every series is the core's
// per-pixel min/max decimation of the visible range (Lab.decimated for a record column,
// Lab.decimatedSeries for the reference and an estimate's true value), kept between
// redraws of one run and view so that a growing run costs only its new samples.

import { intervals } from "../saturation.js";
import { slotColors } from "./series.js";

/** @typedef {import("../../pkg/arclab.js").Lab} Lab */
/** @typedef {import("./series.js").Series} Series */
/** @typedef {import("./series.js").Source} Source */
/** @typedef {import("../types.js").PlotSlot} PlotSlot */
/** A decimated table: x values and y values (null: a gap). @typedef {[number[], (number | null)[]]} Table */
/** @typedef {{tag: string, color: string, intervals: number[][]}} SaturationBand */

/**
 * @typedef {object} ColumnCache a decimated record column, grown incrementally
 * @property {string} sig
 * @property {number} len
 * @property {number[]} xs
 * @property {number[]} ys
 * @property {number} tail index in xs where the last (growing) bucket starts
 * @property {number} tailBucket that bucket's number
 */
/** @typedef {{sig: string, table: Table}} RefCache */
/** @typedef {{sig: string, len: number, table: Table, at: number, cost: number}} TruthCache */

// Splits the core's `[x0..xn, y0..yn]` into a table scaled into display units, anything
// non-finite a gap, so a diverging run never puts NaN into a plot.
/** @param {Float64Array} d @param {number} k @returns {Table} */
function table(d, k) {
  const n = d.length >> 1;
  const xs = Array.from(d.subarray(0, n));
  const ys = new Array(n);
  for (let i = 0; i < n; i++) {
    const v = d[n + i] * k;
    ys[i] = Number.isFinite(v) ? v : null;
  }
  return [xs, ys];
}

// Aligns several sorted (x, y) tables on the union of their x values, as uPlot needs;
// gaps are `undefined` (bridged with spanGaps). Linear in the total length.
/** @param {Table[]} tables @returns {(number | null | undefined)[][]} */
export function mergeJoin(tables) {
  const k = tables.length;
  if (k === 0) return [[]];
  if (k === 1) return [tables[0][0], tables[0][1]];
  const idx = new Array(k).fill(0);
  /** @type {number[]} */
  const X = [];
  /** @type {(number | null | undefined)[][]} */
  const Ys = tables.map(() => /** @type {(number | null | undefined)[]} */ ([]));
  for (;;) {
    let x = Infinity;
    for (let j = 0; j < k; j++) {
      const xs = tables[j][0];
      if (idx[j] < xs.length && xs[idx[j]] < x) x = xs[idx[j]];
    }
    if (x === Infinity) break;
    X.push(x);
    for (let j = 0; j < k; j++) {
      const [xs, ys] = tables[j];
      if (idx[j] < xs.length && xs[idx[j]] === x) {
        Ys[j].push(ys[idx[j]]);
        idx[j]++;
      } else {
        Ys[j].push(undefined);
      }
    }
  }
  return [X, ...Ys];
}

export class Sources {
  constructor() {
    /** @type {Map<string, ColumnCache | RefCache | TruthCache>} decimated series of one run and view */
    this.cache = new Map();
  }

  clear() {
    this.cache.clear();
  }

  /**
   * The table of series `s` over [x0, x1] in `buckets` pixels. `refreshTruth` re-reads the
   * true values now (at the end of a run); between re-reads they hold their last value.
   * @param {Series} s @param {(Lab | null)[]} labs @param {number} x0 @param {number} x1
   * @param {number} buckets @param {boolean} refreshTruth @returns {Table}
   */
  fetch(s, labs, x0, x1, buckets, refreshTruth) {
    const { src } = s;
    if ("constant" in src) return [[x0, x1], [src.constant, src.constant]];
    const sig = `${x0}:${x1}:${buckets}`;
    if ("ref" in src) {
      // The reference never changes during a run: decimated once per view, from any lab.
      const lab = labs.find(Boolean);
      if (!lab) return [[], []];
      let c = /** @type {RefCache | undefined} */ (this.cache.get("ref"));
      if (!c || c.sig !== sig) {
        c = { sig, table: table(lab.decimatedSeries("yd", x0, x1, buckets), src.k) };
        this.cache.set("ref", c);
      }
      return c.table;
    }
    if ("truth" in src) {
      const lab = labs[src.truth];
      if (!lab || lab.len() === 0) return [[], []];
      const key = `truth:${src.truth}:${src.index}`;
      // The true values are computed over the whole record: re-read a few times a second
      // (less often when that is costly), and at the end of the run.
      let c = /** @type {TruthCache | undefined} */ (this.cache.get(key));
      const now = performance.now();
      const due = c && c.len !== lab.len() && (refreshTruth || now - c.at > Math.max(250, 20 * c.cost));
      if (!c || c.sig !== sig || due) {
        const len = lab.len();
        const t = table(lab.decimatedSeries(`truth${src.index}`, x0, x1, buckets), src.k);
        c = { sig, len, table: t, at: now, cost: performance.now() - now };
        this.cache.set(key, c);
      }
      const [xs, ys] = c.table;
      const tNow = (lab.len() - 1) * lab.samplePeriodS();
      if (c.len === lab.len() || !ys.length || tNow > x1) return c.table;
      // Between re-reads the truth holds its last value up to the newest sample.
      return [[...xs, tNow], [...ys, ys[ys.length - 1]]];
    }
    const lab = labs[src.slot];
    if (!lab || lab.len() === 0) return [[], []];
    return this.column(lab, src, x0, x1, buckets, sig);
  }

  // The intervals of the view where each slot's amplifier limited u (cached and
  // incremental like any decimated column).
  /** @param {PlotSlot[]} slots @param {(Lab | null)[]} labs @param {number} x0 @param {number} x1 @param {number} buckets @returns {SaturationBand[]} */
  saturation(slots, labs, x0, x1, buckets) {
    const sig = `${x0}:${x1}:${buckets}`;
    /** @type {SaturationBand[]} */
    const out = [];
    for (const s of slots) {
      const lab = labs[s.i];
      if (!lab || lab.len() === 0) continue;
      const [xs, ys] = this.column(lab, { slot: s.i, col: "saturated", k: 1 }, x0, x1, buckets, sig);
      out.push({ tag: s.tag, color: slotColors(s.tag).main, intervals: intervals(xs, ys, x0, x1, buckets) });
    }
    return out;
  }

  // lab.decimated over the view, one bucket per plot pixel. While a run grows inside an
  // unchanged view, only the buckets from the last (incomplete) one on are decimated
  // again, with the same bucket boundaries, and replace the tail of the kept result:
  // a redraw then costs the new samples, not the whole record.
  /**
   * @param {Lab} lab @param {{slot: number, col: string, k: number}} src @param {number} x0 @param {number} x1
   * @param {number} buckets @param {string} sig @returns {[number[], number[]]}
   */
  column(lab, src, x0, x1, buckets, sig) {
    const key = `${src.slot}:${src.col}`;
    const len = lab.len();
    let c = /** @type {ColumnCache | undefined} */ (this.cache.get(key));
    const width = (x1 - x0) / buckets;
    const incremental = Boolean(c && c.sig === sig && len >= c.len && c.xs.length > 0 && x0 <= 0);
    if (c && incremental && len === c.len) return [c.xs, c.ys];
    let from = x0;
    let keep = 0;
    if (c && incremental) {
      keep = c.tail;
      from = x0 + c.tailBucket * width;
    } else {
      c = { sig, len: 0, xs: [], ys: [], tail: 0, tailBucket: 0 };
      this.cache.set(key, c);
    }
    const cc = c;
    const t1 = incremental ? Math.min(x1, from + (Math.ceil((lab.timeS() - from) / width) + 1) * width) : x1;
    const n1 = incremental ? Math.max(1, Math.round((t1 - from) / width)) : buckets;
    const d = lab.decimated(src.col, from, t1, n1);
    const n = d.length >> 1;
    cc.xs.length = keep;
    cc.ys.length = keep;
    // Rust returns short ranges sample by sample; kept buckets must hold at most their
    // min and max, as a decimation of the whole record would.
    let bucket = Number.NaN; // never equal: the sample left of the range has bucket -1
    let iMin = -1;
    let iMax = -1;
    const flush = () => {
      if (iMin < 0) return;
      const a = Math.min(iMin, iMax);
      const b = Math.max(iMin, iMax);
      cc.xs.push(d[a]);
      cc.ys.push(d[n + a] * src.k);
      if (b !== a) {
        cc.xs.push(d[b]);
        cc.ys.push(d[n + b] * src.k);
      }
    };
    for (let i = 0; i < n; i++) {
      const x = d[i];
      if (incremental && x < from) continue; // the one sample before the range Rust adds
      const v = d[n + i];
      if (!Number.isFinite(v)) continue; // a diverging run: a gap, never NaN in a plot
      const b = Math.floor((x - x0) / width);
      if (b !== bucket) {
        flush();
        bucket = b;
        iMin = i;
        iMax = i;
      } else {
        if (v < d[n + iMin]) iMin = i;
        if (v > d[n + iMax]) iMax = i;
      }
    }
    flush();
    cc.len = len;
    // Where the last, still growing, bucket starts in the kept arrays.
    const last = cc.xs.length ? cc.xs[cc.xs.length - 1] : x0;
    cc.tailBucket = Math.max(0, Math.floor((last - x0) / width));
    const edge = x0 + cc.tailBucket * width;
    let i = cc.xs.length;
    while (i > 0 && cc.xs[i - 1] >= edge) i--;
    cc.tail = i;
    return [cc.xs, cc.ys];
  }
}
