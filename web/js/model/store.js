// @ts-check
// The model page's state, on the Store the lab page uses (../store.js): the measurement
// loaded, the effects of the model, the current and previous analyses, the ladder's
// rungs, the motion detail and the unit forces are in. Views read it and subscribe to
// its changes; the actions (actions.js) edit it. Kept in memory only (a measurement is
// the user's file, not a link). Changes: "load", "units", "analysis", "rung", "detail",
// "window".

import { Store } from "../store.js";
import { fmt } from "./dom.js";

/** @typedef {import("./types.js").ModelState} ModelState */

/** @returns {ModelState} */
export const emptyState = () => ({
  info: null,
  file: null,
  unit: "V",
  effects: [],
  current: null,
  previous: null,
  rungs: new Map(),
  detail: null,
  windowS: 0.1,
});

// Edits replace fields of a shallow copy: analyses are large and never edited in place.
/** @type {Store<ModelState>} */
export const store = new Store(emptyState(), { draft: (s) => ({ ...s }) });

/** @param {string[]} effects */
export const keyOf = (effects) => effects.join(",");
/** @param {string[]} effects */
export const modelName = (effects) => (effects.length ? `base + ${effects.join(" + ")}` : "base");
// A force in the data's unit, milli- below one.
/** @param {number} v */
export const mV = (v) => {
  const F = store.state.unit;
  return Math.abs(v) >= 1 ? `${fmt(v)} ${F}` : `${fmt(v * 1e3)} m${F}`;
};
/** @param {{improved: number, of: number}} b */
export const blocks = (b) => `${b.improved}/${b.of}`;
