// @ts-check
// One PNG of every shown plot, each with its title and a legend drawn from its series
// (the lecture's handout): the plots' canvases stacked on a white page.

import uPlot from "../../vendor/uPlot.esm.js";
import { INK } from "../plotstyle.js";

/** @typedef {import("./build.js").Plot} Plot */
/** @typedef {import("./series.js").Series & {x: number, row: number}} LegendItem */

/** @param {Plot[]} shown @param {string} heading @returns {Promise<Blob>} */
export function plotsPng(shown, heading) {
  const dpr = uPlot.pxRatio || 1;
  const canvases = shown.map((p) => /** @type {HTMLCanvasElement} */ (p.u.root.querySelector("canvas")));
  const pad = 16 * dpr;
  const width = Math.max(...canvases.map((c) => c.width), 600 * dpr) + 2 * pad;
  const probe = /** @type {CanvasRenderingContext2D} */ (document.createElement("canvas").getContext("2d"));
  probe.font = `${15 * dpr}px system-ui, sans-serif`;
  const legendRows = shown.map((p) => legendLayout(p, probe, width - 2 * pad, dpr));
  const titleH = 34 * dpr;
  const rowH = 24 * dpr;
  let height = 48 * dpr;
  shown.forEach((p, i) => {
    height += titleH + canvases[i].height + legendRows[i].rows * rowH + 10 * dpr;
  });
  const out = document.createElement("canvas");
  out.width = Math.round(width);
  out.height = Math.round(height + pad);
  const ctx = /** @type {CanvasRenderingContext2D} */ (out.getContext("2d"));
  ctx.fillStyle = "#ffffff";
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.fillStyle = INK;
  ctx.textBaseline = "middle";
  ctx.font = `600 ${20 * dpr}px system-ui, sans-serif`;
  ctx.fillText(heading, pad, 26 * dpr);
  let y = 48 * dpr;
  shown.forEach((p, i) => {
    ctx.fillStyle = INK;
    ctx.font = `600 ${17 * dpr}px system-ui, sans-serif`;
    ctx.fillText(`${p.def.title} — ${p.def.sub}`, pad, y + titleH / 2);
    y += titleH;
    ctx.drawImage(canvases[i], pad, y);
    y += canvases[i].height;
    ctx.font = `${15 * dpr}px system-ui, sans-serif`;
    for (const item of legendRows[i].items) {
      const ly = y + item.row * rowH + rowH / 2;
      ctx.strokeStyle = item.color;
      ctx.lineWidth = Math.max(2, item.width) * dpr;
      ctx.setLineDash((item.dash ?? []).map((d) => d * dpr));
      ctx.beginPath();
      ctx.moveTo(pad + item.x, ly);
      ctx.lineTo(pad + item.x + 26 * dpr, ly);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = INK;
      ctx.fillText(item.label, pad + item.x + 32 * dpr, ly);
    }
    y += legendRows[i].rows * rowH + 10 * dpr;
  });
  return new Promise((resolve, reject) =>
    out.toBlob((b) => (b ? resolve(b) : reject(new Error("the browser could not encode the PNG"))), "image/png"),
  );
}

// The legend of a plot laid out in rows of `maxWidth` (the series shown only).
/** @param {Plot} p @param {CanvasRenderingContext2D} ctx @param {number} maxWidth @param {number} dpr */
function legendLayout(p, ctx, maxWidth, dpr) {
  /** @type {LegendItem[]} */
  const items = [];
  let x = 0;
  let row = 0;
  p.series.forEach((s, i) => {
    if (!p.u.series[i + 1]?.show) return;
    const w = 32 * dpr + ctx.measureText(s.label).width + 22 * dpr;
    if (x + w > maxWidth && x > 0) {
      row++;
      x = 0;
    }
    items.push({ ...s, x, row });
    x += w;
  });
  return { items, rows: items.length ? row + 1 : 0 };
}
