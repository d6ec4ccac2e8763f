// @ts-check
// The lab page's store: the Store (store.js) over the page's state (state.js), every edit
// validated by the wasm core for what it touches, persisted to local storage and the
// URL hash. A gain edit is checked by one call, on the slot's controller alone: during a
// run the slot's session retunes (the core checks the controller where it applies it),
// otherwise the core validates the controller (validateController); the other slot and
// the shared parts did not change and are not sent.
//
// A lab change is {part, slot?}: part "gains" (a slot's gains: live tuning), "controller"
// (a slot's controller type: rebuilt), "trajectory", "rig", "sensor" (shared: every slot
// restarts), "slots" (slot C turned on or off, or the three controllers set: every slot
// rebuilt), "preset", "speed", "name" (a slot's typed name), or "all" (a lesson, a reset:
// everything is rebuilt).

import { checkConfig, clone, saveLocal, slotConfig, writeHash } from "./state.js";
import { Store } from "./store.js";

/** @typedef {typeof import("../pkg/arclab.js")} Api */
/** @typedef {import("./types.js").State} State */
/** @typedef {import("./store.js").Change} Change */
/** @typedef {import("./types.js").ControllerConfig} ControllerConfig */
/**
 * Applies a slot's new controller to its running session, throwing the core's message
 * when it is refused; false when no run is in progress (runner.js Runner.retune).
 * @typedef {(slot: number, controller: ControllerConfig) => boolean} Retune
 */

// The slots a lab change touches in `state`: a slot's gains or controller are its own,
// the rest is shared by every slot.
/** @param {Change} change @param {State} state */
const slotsOf = (change, state) =>
  (change.part === "gains" || change.part === "controller") && change.slot !== undefined ? [change.slot] : state.ctrl.map((_, i) => i);

/** The message of a caught error. @param {any} err @returns {string} */
const messageOf = (err) => String(err?.message ?? err);

// The core's message for a candidate lab state (the given slots, else all of them), or null.
/** @param {Api} api @param {State} candidate @param {number[]} [slots] */
export function checkSlots(api, candidate, slots = candidate.ctrl.map((_, i) => i)) {
  try {
    for (const i of slots) checkConfig(api, slotConfig(candidate, i));
    return null;
  } catch (err) {
    return messageOf(err);
  }
}

// The core's message for slot i's new gains, or null: retuned into the running session
// (checked there, in the same call), or validated alone when nothing runs.
/** @param {Api} api @param {ControllerConfig} controller @param {number} i @param {Retune} retune @param {number} sampleRateHz the loop's */
export function checkGains(api, controller, i, retune, sampleRateHz) {
  try {
    if (!retune(i, controller)) api.validateController(controller, sampleRateHz);
    return null;
  } catch (err) {
    return messageOf(err);
  }
}

/**
 * The lab page's store: every edit validated by the wasm core for what it touches (a
 * gain edit: its slot's controller only, checked by the retune that applies it during a
 * run; a controller type: its slot's configuration; the speed and a slot's name are
 * part of no simulation), persisted to local storage and the URL hash. A slot's gains
 * or controller are copied alone for the edit (they are all it changes); anything else
 * copies the whole state.
 * @param {Api} api @param {State} state @param {Retune} retune live tuning of a running slot
 * @returns {Store<State>}
 */
export function labStore(api, state, retune) {
  return new Store(state, {
    draft: (s, change) =>
      slotsOf(change, s).length === 1 ? { ...s, ctrl: s.ctrl.map((c, k) => (k === change.slot ? clone(c) : c)) } : clone(s),
    check: (candidate, change) => {
      if (change.part === "speed" || change.part === "name") return null;
      if (change.part === "gains" && change.slot !== undefined) return checkGains(api, candidate.ctrl[change.slot], change.slot, retune, candidate.sensor.sample_rate_hz ?? NaN);
      return checkSlots(api, candidate, slotsOf(change, candidate));
    },
    persist: (s) => {
      saveLocal(s);
      return writeHash(s);
    },
  });
}
