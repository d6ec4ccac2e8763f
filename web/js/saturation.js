// @ts-check
// Where the amplifier limited u, drawn on the error and control plots: the record's
// `saturated` column (1 where the command exceeded the limit), decimated per pixel like
// every trace, turned into time intervals and shaded in the slot's colour. Pure
// functions over the decimated data and a uPlot instance; plots.js calls them.

// Intervals [[t0, t1], ...] where a decimated 0/1 column is 1: one bucket of the view
// per pixel, so a single saturated sample still shows as a pixel-wide mark.
/** @param {number[]} xs @param {(number | null)[]} ys @param {number} x0 @param {number} x1 @param {number} buckets @returns {number[][]} */
export function intervals(xs, ys, x0, x1, buckets) {
  const width = (x1 - x0) / buckets;
  if (!(width > 0)) return [];
  const out = [];
  let open = null;
  for (let i = 0; i < xs.length; i++) {
    if (!(ys[i] > 0.5)) continue;
    const b = Math.floor((xs[i] - x0) / width);
    const a = x0 + b * width;
    if (open && a <= open[1] + 1e-12 * Math.abs(x1)) open[1] = Math.max(open[1], a + width);
    else {
      open = [a, a + width];
      out.push(open);
    }
  }
  return out;
}

const STRIP_PX = 7; // a solid strip per slot along the top of the plot area

/**
 * Draws the bands on a uPlot canvas (its draw hook): a light full-height shade per
 * interval and a solid strip per slot along the top, A above B.
 * bands: [{tag, color, intervals}]
 * @param {import("../vendor/uPlot.esm.js")} u @param {{tag: string, color: string, intervals: number[][]}[]} bands
 */
export function drawBands(u, bands) {
  if (!bands?.some((b) => b.intervals.length)) return;
  const { ctx } = u;
  const { left, top, width, height } = u.bbox;
  const dpr = window.devicePixelRatio || 1;
  const strip = STRIP_PX * dpr;
  ctx.save();
  ctx.beginPath();
  ctx.rect(left, top, width, height);
  ctx.clip();
  bands.forEach((b, row) => {
    for (const [t0, t1] of b.intervals) {
      const a = Math.max(left, u.valToPos(t0, "x", true));
      const c = Math.min(left + width, u.valToPos(t1, "x", true));
      if (c < left || a > left + width) continue;
      const w = Math.max(dpr, c - a);
      ctx.globalAlpha = 0.14;
      ctx.fillStyle = b.color;
      ctx.fillRect(a, top, w, height);
      ctx.globalAlpha = 0.9;
      ctx.fillRect(a, top + row * strip, w, strip);
    }
  });
  ctx.restore();
}
