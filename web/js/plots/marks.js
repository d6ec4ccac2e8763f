// @ts-check
// What tells the traces of a plot apart without colour (a washed-out projector, a student
// who tells red from green poorly, a greyscale print): each slot's marker shape drawn
// along its trace every MARK_SPACING_PX (circle A, triangle B, square C; a dense 1 px
// band of quantisation chatter shows them as well as a smooth line), and a label at each
// trace's end in the visible window ("A DCARC", "true m"), pushed apart where labels
// would overlap. Drawn on the plot's canvas in uPlot's draw hook, so the PNG export has
// them too.

import uPlot from "../../vendor/uPlot.esm.js";

/** @typedef {"circle" | "triangle" | "square" | "diamond"} Marker */
/**
 * What to draw for one series (index k of the list is uPlot series k + 1): its marker, its
 * end label, the line's colour (the label's border and leader) and the label text's
 * colour (`ink`, a colour of at least 4.5:1 on white; the page's ink when not given).
 * @typedef {{marker?: Marker, end?: string, color: string, ink?: string}} MarkSpec
 */

const MARK_SPACING_PX = 96;
const SHAPES = /** @type {Marker[]} */ (["circle", "triangle", "square", "diamond"]);
const FAMILY = "system-ui, -apple-system, 'Segoe UI', sans-serif";
const INK = "#1b2430"; // 15.6:1 on white

/** @param {CanvasRenderingContext2D} ctx @param {Marker} shape @param {number} x @param {number} y @param {number} r */
function shapePath(ctx, shape, x, y, r) {
  ctx.beginPath();
  if (shape === "circle") ctx.arc(x, y, r, 0, 2 * Math.PI);
  else if (shape === "square") ctx.rect(x - r * 0.9, y - r * 0.9, 1.8 * r, 1.8 * r);
  else if (shape === "triangle") {
    ctx.moveTo(x, y - 1.2 * r);
    ctx.lineTo(x + 1.1 * r, y + 0.8 * r);
    ctx.lineTo(x - 1.1 * r, y + 0.8 * r);
    ctx.closePath();
  } else {
    ctx.moveTo(x, y - 1.25 * r);
    ctx.lineTo(x + 1.05 * r, y);
    ctx.lineTo(x, y + 1.25 * r);
    ctx.lineTo(x - 1.05 * r, y);
    ctx.closePath();
  }
}

// The value of series i nearest to data index idx (the merged tables have gaps).
/** @param {(number | null | undefined)[]} ys @param {number} idx @returns {number} */
function nearest(ys, idx) {
  for (let d = 0; d < 24; d++) {
    for (const j of d ? [idx - d, idx + d] : [idx]) {
      const v = ys[j];
      if (j >= 0 && j < ys.length && typeof v === "number" && Number.isFinite(v)) return j;
    }
  }
  return -1;
}

/**
 * Draws the markers and the end labels of a plot's series.
 * @param {uPlot} u
 * @param {MarkSpec[]} specs one per drawn series (uPlot's series 1..n)
 * @param {boolean} projector larger marks and labels
 */
export function drawMarks(u, specs, projector) {
  const xs = /** @type {number[]} */ (u.data[0]);
  if (!xs || xs.length < 2) return;
  const ctx = u.ctx;
  const dpr = uPlot.pxRatio || 1;
  const { left, top, width, height } = u.bbox;
  const r = (projector ? 6.5 : 5) * dpr;
  const xMin = /** @type {number} */ (u.scales.x.min);
  const xMax = /** @type {number} */ (u.scales.x.max);
  ctx.save();
  ctx.setLineDash([]);
  ctx.beginPath();
  ctx.rect(left - r * 2, top - r * 2, width + r * 4, height + r * 4);
  ctx.clip();
  /** @type {{text: string, color: string, ink: string, x: number, y: number}[]} */
  const labels = [];
  /** @type {Record<string, number>} markers drawn per series label, for the tests */
  const drawn = {};
  specs.forEach((spec, k) => {
    const s = u.series[k + 1];
    const ys = /** @type {(number | null | undefined)[]} */ (u.data[k + 1]);
    if (!s || !s.show || !ys) return;
    if (spec.marker) {
      const slot = Math.max(0, SHAPES.indexOf(spec.marker));
      const spacing = MARK_SPACING_PX * dpr;
      ctx.lineWidth = 1.5 * dpr;
      ctx.strokeStyle = "#ffffff";
      ctx.fillStyle = spec.color;
      // Each shape at its own phase, so the slots' marks do not sit on each other.
      for (let px = left + spacing * (0.3 + slot / SHAPES.length); px < left + width - spacing * 0.3; px += spacing) {
        const j = nearest(ys, u.posToIdx(px / dpr - left / dpr));
        if (j < 0) continue;
        const x = u.valToPos(xs[j], "x", true);
        // Past the newest sample of a growing run there is no trace to mark.
        if (Math.abs(x - px) > spacing / 2) continue;
        const y = u.valToPos(/** @type {number} */ (ys[j]), /** @type {string} */ (s.scale ?? "y"), true);
        if (y < top - r || y > top + height + r) continue;
        shapePath(ctx, spec.marker, x, y, r);
        ctx.fill();
        ctx.stroke();
        const key = `${s.label ?? k}`;
        drawn[key] = (drawn[key] ?? 0) + 1;
      }
    }
    if (spec.end) {
      let j = -1;
      for (let i = xs.length - 1; i >= 0; i--) {
        const v = ys[i];
        if (xs[i] <= xMax && xs[i] >= xMin && typeof v === "number" && Number.isFinite(v)) {
          j = i;
          break;
        }
      }
      if (j >= 0) {
        labels.push({
          text: spec.end,
          color: spec.color,
          ink: spec.ink ?? INK,
          x: u.valToPos(xs[j], "x", true),
          y: u.valToPos(/** @type {number} */ (ys[j]), /** @type {string} */ (s.scale ?? "y"), true),
        });
      }
    }
  });
  ctx.restore();
  ctx.save();
  ctx.setLineDash([]);
  drawLabels(ctx, labels, { left, top, width, height, right: u.width * dpr }, dpr, projector);
  ctx.restore();
  // What was drawn, for the tests: the end labels (in order down the plot) and the markers.
  const said = JSON.stringify({ labels: labels.sort((a, b) => a.y - b.y).map((l) => l.text), markers: drawn });
  if (u.root.dataset.marks !== said) u.root.dataset.marks = said;
}

// The width (CSS px) to keep right of a plot for its end labels.
/** @param {{end?: string}[]} specs @param {boolean} projector */
export function labelGutter(specs, projector) {
  const texts = specs.map((s) => s.end).filter(Boolean);
  if (!texts.length) return 0;
  const ctx = document.createElement("canvas").getContext("2d");
  if (!ctx) return 90;
  ctx.font = `600 ${projector ? 16 : 13}px ${FAMILY}`;
  return Math.ceil(Math.max(...texts.map((t) => ctx.measureText(/** @type {string} */ (t)).width)) + 8 + 10);
}

// The height (CSS px) the end labels of `count` traces take stacked: a plot shorter than
// that would push the top ones out of it (plots.js sizes each plot to hold its own).
/** @param {number} count @param {boolean} projector */
export const labelsHeight = (count, projector) => count * (projector ? 16 : 13) * 1.35;

// The end labels: just right of each trace's last point (in the gutter right of the plot
// once the trace reaches the window's end), boxed in white and framed in the line's colour
// (the text in the slot's colour or the page's ink, at least 4.5:1 on white), moved apart vertically where they would overlap,
// with a leader line to the point when moved.
/**
 * @param {CanvasRenderingContext2D} ctx @param {{text: string, color: string, ink: string, x: number, y: number}[]} labels
 * @param {{left: number, top: number, width: number, height: number, right: number}} box @param {number} dpr @param {boolean} projector
 */
function drawLabels(ctx, labels, box, dpr, projector) {
  if (!labels.length) return;
  const px = (projector ? 16 : 13) * dpr;
  ctx.font = `600 ${px}px ${FAMILY}`;
  ctx.textBaseline = "middle";
  const h = labelsHeight(1, projector) * dpr;
  const placed = labels
    .map((l) => ({ ...l, w: ctx.measureText(l.text).width + 8 * dpr, ly: l.y }))
    .sort((a, b) => a.y - b.y);
  // Push apart from the top, then back up from the bottom, inside the plot.
  const lo = box.top + h / 2;
  const hi = box.top + box.height - h / 2;
  for (let i = 0; i < placed.length; i++) {
    placed[i].ly = Math.min(hi, Math.max(lo, placed[i].ly, i ? placed[i - 1].ly + h : lo));
  }
  for (let i = placed.length - 2; i >= 0; i--) placed[i].ly = Math.min(placed[i].ly, placed[i + 1].ly - h);
  for (const l of placed) {
    const x0 = Math.max(box.left + 2 * dpr, Math.min(l.x + 5 * dpr, box.right - l.w - 2 * dpr));
    if (Math.abs(l.ly - l.y) > h * 0.4 || x0 - l.x > 8 * dpr) {
      ctx.strokeStyle = l.color;
      ctx.lineWidth = 1 * dpr;
      ctx.beginPath();
      ctx.moveTo(x0, l.ly);
      ctx.lineTo(l.x, l.y);
      ctx.stroke();
    }
    ctx.fillStyle = "rgba(255, 255, 255, 0.92)";
    ctx.fillRect(x0, l.ly - h / 2, l.w, h);
    ctx.strokeStyle = l.color;
    ctx.lineWidth = 1 * dpr;
    ctx.strokeRect(x0 + 0.5, l.ly - h / 2 + 0.5, l.w - 1, h - 1);
    ctx.fillStyle = l.ink;
    ctx.textAlign = "left";
    ctx.fillText(l.text, x0 + 4 * dpr, l.ly + 0.5 * dpr);
  }
}
