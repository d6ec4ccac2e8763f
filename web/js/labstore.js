// @ts-check
// The lab page's store: the Store (store.js) over the page's state (state.js), every edit
// validated by the wasm core for the slots it touches, persisted to local storage and
// the URL hash.
//
// A lab change is {part, slot?}: part "gains" (a slot's gains: live tuning), "controller"
// (a slot's controller type: rebuilt), "trajectory", "rig", "sensor" (shared: both slots
// restart), "preset", "speed", "name" (a slot's typed name), or "all" (a lesson, a reset:
// everything is rebuilt).

import { checkConfig, clone, saveLocal, slotConfig, writeHash } from "./state.js";
import { Store } from "./store.js";

/** @typedef {typeof import("../pkg/arclab.js")} Api */
/** @typedef {import("./types.js").State} State */
/** @typedef {import("./store.js").Change} Change */

// The slots a lab change touches: a slot's gains or controller are its own, the rest is shared.
/** @param {Change} change */
const slotsOf = (change) =>
  (change.part === "gains" || change.part === "controller") && change.slot !== undefined ? [change.slot] : [0, 1];

// The core's message for a candidate lab state (the given slots), or null.
/** @param {Api} api @param {State} candidate @param {number[]} slots */
export function checkSlots(api, candidate, slots = [0, 1]) {
  try {
    for (const i of slots) checkConfig(api, slotConfig(candidate, i));
    return null;
  } catch (err) {
    return String(err?.message ?? err);
  }
}

/**
 * The lab page's store: every edit validated by the wasm core for the slots it touches
 * (a gain edit: its slot only, the other slot's configuration did not change; the
 * speed and a slot's name are part of no simulation), persisted to local storage and
 * the URL hash. A slot's gains or controller are copied alone for the edit (they are
 * all it changes); anything else copies the whole state.
 * @param {Api} api @param {State} state @returns {Store<State>}
 */
export function labStore(api, state) {
  return new Store(state, {
    draft: (s, change) =>
      slotsOf(change).length === 1 ? { ...s, ctrl: s.ctrl.map((c, k) => (k === change.slot ? clone(c) : c)) } : clone(s),
    check: (candidate, change) =>
      change.part === "speed" || change.part === "name" ? null : checkSlots(api, candidate, slotsOf(change)),
    persist: (s) => {
      saveLocal(s);
      return writeHash(s);
    },
  });
}
