// @ts-check
// Small DOM and number helpers shared by the model page's views.

import { fmtPlain } from "../format.js";

/** The page's element `id` (typed for the inputs the page reads). @param {string} id */
export const $ = (id) => /** @type {HTMLElement & HTMLInputElement & HTMLSelectElement} */ (document.getElementById(id));
/** @param {number} v @param {number} [d] significant digits, never in exponent form */
export const fmt = (v, d = 3) => fmtPlain(v, d);
/** @param {number[]} a @param {number} k */
export const scale = (a, k) => a.map((v) => v * k);

// One figure of merit: label, value and an optional note (the value before the last change).
/** @param {string} label @param {string} value @param {string} note @param {string} testid */
export function fig(label, value, note, testid) {
  const d = document.createElement("div");
  d.className = "fig";
  d.dataset.testid = testid;
  const l = document.createElement("span");
  l.className = "fig-label";
  l.textContent = label;
  const v = document.createElement("span");
  v.className = "fig-value";
  v.textContent = value;
  d.append(l, v);
  if (note) {
    const n = document.createElement("span");
    n.className = "fig-note";
    n.textContent = note;
    d.append(n);
  }
  return d;
}

/**
 * Offers `text` as a file download named `name`.
 * @param {string} text @param {string} name @param {string} [type] its MIME type
 */
export function download(text, name, type = "text/csv") {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

/**
 * The core's words for the terminal are plain ASCII ("sigma0", "k1", "um", "R^2"); the
 * page sets their symbols (σ₀, k₁, µm, R²). Machine keys (`sigma0_v_per_m`) are left alone.
 * @param {string} text
 */
export const typeset = (text) =>
  text
    .replace(/\bsigma([01])\b/g, (_, i) => `σ${"₀₁"[i]}`)
    .replace(/\balpha([01])\b/g, (_, i) => `α${"₀₁"[i]}`)
    .replace(/\bk1\b/g, "k₁")
    .replace(/\bks\b/g, "kₛ")
    .replace(/ um\b/g, " µm")
    .replace(/R\^2/g, "R²");
