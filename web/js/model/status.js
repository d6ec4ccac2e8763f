// @ts-check
// What the model page says about its work: the message area (messages.js: what cannot
// be used, and why) and the busy line while the worker works (its phase and how long).

import { setMessage } from "../messages.js";
import { $ } from "./dom.js";

/** @param {string} text what cannot be used ("" clears it) */
export function showMessage(text) {
  setMessage("model", text ? `Cannot use this: ${text}` : null);
}

/** @type {ReturnType<typeof setInterval> | null} */
let busyTimer = null;

/** The worker's phase ("" when it is done). @param {string} text */
export function busy(text) {
  const b = $("busy");
  if (!text) {
    if (busyTimer) clearInterval(busyTimer);
    busyTimer = null;
    b.hidden = true;
    document.body.dataset.busy = "0";
    return;
  }
  $("busy-text").textContent = text;
  if (!busyTimer) {
    const t0 = performance.now();
    $("busy-time").textContent = "";
    busyTimer = setInterval(() => ($("busy-time").textContent = `${((performance.now() - t0) / 1000).toFixed(1)} s`), 200);
  }
  b.hidden = false;
  document.body.dataset.busy = "1";
}
