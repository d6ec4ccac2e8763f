// @ts-check
// The stage, drawn: the carriage of each slot on the magnet track (travel ±255 mm), the
// reference y_d as a dashed outline and the carriage at y_d + K (x − y_d), the tracking
// error magnified by a stated factor K (1-2-5 steps, chosen so the largest error of the
// run so far spans at most MAX_OFFSET_PX). During a run it shows the newest sample; a
// finished run follows the plots' cursor. The numbers come from the labs' records
// (lab.decimated over one sample), nothing is computed here but the drawing. Where the
// system asks for reduced motion (prefers-reduced-motion: reduce) the carriages do not
// move during a run: the stage is drawn once the run has ended (and at the plots'
// cursor, which the user moves); data-motion on the stage says which.

import { COLORS } from "./plots/series.js";
import { font } from "./plotstyle.js";
import { fmtReading } from "./format.js";

const TRAVEL_M = 0.255; // half the travel of the paper's stage
const MAGNET_PITCH_M = 0.03; // drawing only: the track's magnets, schematic
const MAX_OFFSET_PX = 36;
const HEIGHT = 132; // with two slots; each slot beyond adds a lane (draw: gap)
const CARRIAGE_PX = 46;
const STEPS = [1, 2, 5];
const REDUCED = typeof matchMedia === "function" ? matchMedia("(prefers-reduced-motion: reduce)") : null;

// The largest 1-2-5 factor K with K * err_m * px_per_m <= MAX_OFFSET_PX (null while
// there is no error to scale by).
/** @typedef {import("../pkg/arclab.js").Lab} Lab */

/** @param {number} errM @param {number} pxPerM */
export function magnification(errM, pxPerM) {
  if (!(errM > 0) || !(pxPerM > 0)) return null;
  let best = 1;
  for (let p = 0; p <= 7; p++) {
    for (const s of STEPS) {
      const k = s * 10 ** p;
      if (k * errM * pxPerM <= MAX_OFFSET_PX) best = k;
    }
  }
  return best;
}

// The value of a lab's column at time t: the recorded sample nearest t (as the plots'
// cursor and legend pick it).
/** @param {Lab} lab @param {string} col @param {number} t @param {number} ts @returns {number | null} */
function at(lab, col, t, ts) {
  const d = lab.decimated(col, t - 2 * ts, t + 2 * ts, 1);
  const n = d.length >> 1;
  let v = null;
  let best = Infinity;
  for (let i = 0; i < n; i++) {
    const gap = Math.abs(d[i] - t);
    if (gap < best) {
      best = gap;
      v = d[n + i];
    }
  }
  return Number.isFinite(v) ? v : null;
}

export class StageView {
  constructor() {
    this.el = document.createElement("div");
    this.el.className = "stage";
    this.el.dataset.testid = "stage";
    this.caption = document.createElement("p");
    this.caption.className = "stage-caption";
    this.caption.dataset.testid = "stage-caption";
    this.canvas = document.createElement("canvas");
    this.canvas.setAttribute("role", "img");
    this.el.append(this.caption, this.canvas);
    this.k = 1;
    /** @type {{k: number, why: string} | null} a lesson's fixed factor (fixFactor), else the run's */
    this.fixed = null;
    // Projector mode: labels of 16 px and more, the lanes apart to hold them.
    this.projector = false;
    /** @type {{t: number | null, k: number, slots: {tag: string, x: number, yd: number, drawn: number}[], labelPx: number, fixed: boolean} | null} for the tests */
    this.last = null;
    /** @type {{i: number, tag: string, short: string}[]} */
    this.slots = [];
    // Scrolled out of sight, the stage is not redrawn while a run grows.
    this.visible = true;
    this.el.dataset.motion = this.reducedMotion ? "reduced" : "full";
    REDUCED?.addEventListener("change", () => (this.el.dataset.motion = this.reducedMotion ? "reduced" : "full"));
    new IntersectionObserver((entries) => {
      for (const e of entries) this.visible = e.isIntersecting;
    }).observe(this.el);
  }

  // Reduced motion asked for: no carriage moves while a run grows.
  get reducedMotion() {
    return Boolean(REDUCED?.matches);
  }

  // A new run: its slots ({i, tag, short}); the factor starts over. With reduced motion
  // the old drawing goes and the caption says when the stage is drawn.
  /** @param {{i: number, tag: string, short: string}[]} slots */
  reset(slots) {
    this.slots = slots;
    // Out of a lesson (closed), the run chooses its own factor again.
    if (document.body.dataset.lesson === undefined) this.fixed = null;
    this.k = this.fixed?.k ?? 0;
    if (this.reducedMotion) {
      this.last = null;
      this.canvas.getContext("2d")?.clearRect(0, 0, this.canvas.width, this.canvas.height);
      this.caption.textContent = "The stage is drawn when the run ends (reduced motion is on), then follows the plots' cursor.";
      this.canvas.setAttribute("aria-label", this.caption.textContent);
    } else {
      // A run waiting at t = 0 (a lesson armed) has drawn nothing yet: say so.
      this.canvas.setAttribute("aria-label", "The stage: drawn when the run starts (press Play).");
    }
  }

  // A lesson's factor, the same in every run of it: the largest 1-2-5 factor that draws
  // `scaleM` (the paper's bound on max |e| for the lesson's run) within MAX_OFFSET_PX;
  // null goes back to the run's own factor.
  /** @param {number | null} scaleM @param {string} [what] */
  fixFactor(scaleM, what = "") {
    const width = Math.max(300, Math.round(this.el.clientWidth || 600));
    const k = scaleM ? magnification(scaleM, (width - 48 - CARRIAGE_PX) / (2 * TRAVEL_M)) : null;
    this.fixed = k ? { k, why: `${what} ${(/** @type {number} */ (scaleM) * 1e6).toLocaleString("en")} µm drawn at most ${MAX_OFFSET_PX} px` } : null;
    this.k = this.fixed?.k ?? 0;
  }

  // Draws the slots' carriages at time t (the newest sample when t is null).
  /** @param {(Lab | null)[]} labs @param {number | null} [t] @param {number} [maxErrorM] */
  draw(labs, t = null, maxErrorM = 0) {
    const width = Math.max(300, Math.round(this.el.clientWidth || 600));
    const big = this.projector;
    // A lane per slot, `gap` apart: two slots fill the height, a third adds a lane.
    const gap = big ? 66 : 52;
    const lanes = this.slots.map((_, row) => (big ? 48 : 34) + row * gap);
    const HEIGHT_PX = (big ? 176 : HEIGHT) + Math.max(0, this.slots.length - 2) * gap;
    const small = big ? 16 : 12;
    const dpr = window.devicePixelRatio || 1;
    if (this.canvas.width !== Math.round(width * dpr) || this.canvas.height !== Math.round(HEIGHT_PX * dpr)) {
      this.canvas.width = Math.round(width * dpr);
      this.canvas.height = Math.round(HEIGHT_PX * dpr);
      this.canvas.style.width = `${width}px`;
      this.canvas.style.height = `${HEIGHT_PX}px`;
    }
    const pad = 24;
    const pxPerM = (width - 2 * pad - CARRIAGE_PX) / (2 * TRAVEL_M);
    const k = this.fixed ? this.fixed.k : magnification(maxErrorM, pxPerM);
    // The factor only shrinks during a run (a growing error), so it does not flicker; a
    // lesson's is fixed, the same in every run of it.
    if (this.fixed) this.k = this.fixed.k;
    else if (k !== null) this.k = this.k === 0 ? k : Math.min(this.k, k);
    const K = this.k || 1;
    /** @param {number} m */
    const X = (m) => pad + CARRIAGE_PX / 2 + (m + TRAVEL_M) * pxPerM;
    const ctx = this.canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, width, HEIGHT_PX);
    // The track: base, magnets, the travel's ends and a scale.
    ctx.fillStyle = "#d9dee5";
    ctx.fillRect(X(-TRAVEL_M) - CARRIAGE_PX / 2, 22, 2 * TRAVEL_M * pxPerM + CARRIAGE_PX, HEIGHT_PX - 44);
    for (let m = -TRAVEL_M, j = 0; m < TRAVEL_M; m += MAGNET_PITCH_M, j++) {
      ctx.fillStyle = j % 2 ? "#b7c0cc" : "#c9d0d9";
      ctx.fillRect(X(m), 22, MAGNET_PITCH_M * pxPerM, HEIGHT_PX - 44);
    }
    ctx.fillStyle = "#4d5a6a";
    ctx.font = font(small);
    ctx.textAlign = "center";
    for (const mm of [-200, -100, 0, 100, 200]) {
      ctx.fillRect(X(mm / 1000) - 0.5, HEIGHT_PX - 22, 1, 5);
      ctx.fillText(`${mm} mm`, X(mm / 1000), HEIGHT_PX - 5);
    }
    /** @type {{tag: string, x: number, yd: number, drawn: number, e: number, label: string}[]} */
    const shown = [];
    /** @type {string[]} */
    const said = [];
    let time = t;
    this.slots.forEach((s, row) => {
      const lab = labs[s.i];
      if (!lab || lab.len() === 0) return;
      const ts = lab.samplePeriodS();
      const tt = time ?? (lab.len() - 1) * ts;
      time ??= tt;
      // One error across the page: e = x_meas − y_d, the error plot's and the figures'
      // (the measured position; the true error differs by the encoder's quantisation).
      const e = at(lab, "e", tt, ts);
      const yd = at(lab, "yd", tt, ts);
      if (e === null || yd === null) return;
      const x = yd + e;
      const drawn = yd + K * (x - yd);
      const y = lanes[row];
      const color = /** @type {Record<string, {main: string} | undefined>} */ (/** @type {unknown} */ (COLORS))[s.tag]?.main ?? "#333";
      // The reference: where the carriage should be.
      ctx.setLineDash([5, 4]);
      ctx.strokeStyle = "#16202c";
      ctx.lineWidth = 1.5;
      ctx.strokeRect(X(yd) - CARRIAGE_PX / 2, y - 11, CARRIAGE_PX, 22);
      ctx.setLineDash([]);
      // The carriage, its error magnified K times.
      ctx.fillStyle = color;
      ctx.globalAlpha = 0.85;
      ctx.fillRect(X(drawn) - CARRIAGE_PX / 2, y - 9, CARRIAGE_PX, 18);
      ctx.globalAlpha = 1;
      ctx.fillStyle = "#fff";
      ctx.font = font(small, 700);
      ctx.fillText(s.tag, X(drawn), y + 4);
      ctx.fillStyle = color;
      ctx.textAlign = "left";
      ctx.font = font(small, 600);
      const label = `${s.tag} ${s.short}: e = ${fmtReading(e * 1e6)} µm`;
      const lw = ctx.measureText(label).width;
      const lx = Math.min(width - pad - lw, Math.max(pad, X(drawn) + CARRIAGE_PX / 2 + 6));
      // On a white box: the slot's colour is 6:1 on white, under 4.5:1 on the magnets.
      ctx.fillStyle = "rgba(255, 255, 255, 0.92)";
      ctx.fillRect(lx - 3, y - (big ? 32 : 25), lw + 6, big ? 21 : 16);
      ctx.fillStyle = color;
      ctx.fillText(label, lx, y - (big ? 16 : 13));
      said.push(label);
      ctx.textAlign = "center";
      shown.push({ tag: s.tag, x, yd, drawn, e, label });
    });
    this.last = time === null ? null : { t: time, k: K, slots: shown, labelPx: small, fixed: Boolean(this.fixed) };
    this.caption.textContent =
      time === null
        ? "The stage: press Play."
        : `The stage at t = ${time.toFixed(3)} s: each carriage at y_d + ${K.toLocaleString("en")} × e, e = x_meas − y_d as on the error plot (the error drawn ${K.toLocaleString(
            "en",
          )} times larger${this.fixed ? `, fixed for this lesson: ${this.fixed.why}` : ""}); dashed: where the reference is. ${t === null ? "" : "(At the plots' cursor.)"}`;
    this.canvas.setAttribute("aria-label", [this.caption.textContent, ...said].join(" "));
  }
}
