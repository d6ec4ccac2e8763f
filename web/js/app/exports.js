// @ts-check
// What leaves the page as a file: a slot's record as CSV (the measurement format the
// model page and `arclab diagnose` read) and every shown plot as one PNG.

import { el } from "../controls.js";
import { CUSTOM_TRAJECTORIES, PRESETS } from "../labels.js";
import { clearMessage, setMessage } from "../messages.js";
import { SLOTS } from "../state.js";

/** @typedef {import("../app.js").App} App */

/** @param {Blob} blob @param {string} name */
function download(blob, name) {
  const a = el("a", { href: URL.createObjectURL(blob), download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 30_000);
}

export class Exports {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
  }

  fileStem() {
    return this.app.state.traj.replace(/[^a-z0-9-]/gi, "");
  }

  /** @param {number} i */
  csv(i) {
    const { runner, state } = this.app;
    const lab = runner.labs[i];
    if (!lab || lab.len() === 0) {
      setMessage("export", `Slot ${SLOTS[i]} has no samples to export yet: press Play first.`);
      return;
    }
    clearMessage("export");
    const name = `arclab-${this.fileStem()}-${SLOTS[i]}-${state.ctrl[i].type}.csv`;
    download(new Blob([lab.csv()], { type: "text/csv" }), name);
  }

  async png() {
    const { state, slotPanels, runner, plots } = this.app;
    const label = /** @type {Record<string, string>} */ (PRESETS)[state.traj] ?? /** @type {Record<string, {label: string}>} */ (CUSTOM_TRAJECTORIES)[state.traj]?.label;
    const heading = `ARC Lab · ${label} · ${state.ctrl.map((_, i) => `${SLOTS[i]} ${slotPanels[i].name}`).join(" vs ")} · t = ${runner.time.toFixed(3)} s`;
    try {
      const blob = await plots.exportPng(heading);
      download(blob, `arclab-${this.fileStem()}-plots.png`);
      clearMessage("export");
    } catch (err) {
      setMessage("export", `The PNG could not be made: ${err.message}.`);
    }
  }
}
