// @ts-check
// Which gains a controller uses, and the name of a slot's variant.
//
// DCARC's config (ArcGains) is shared by DRC and AC, but each uses part of it: which
// keys a law ignores is the core's list (ControllerKind::unused_gains, read through
// labels.js from describe()); their sliders are hidden, since they would change nothing
// (crate/tests/controller_laws.rs checks that they change nothing).
//
// A slot's name: the name typed for it, else the controller's short name with what
// differs from its defaults on this run ("DCARC, Γ ×10"), so two slots running one
// controller are told apart in the legends and the table.

import { fmtNum } from "./format.js";
import { CONTROLLERS, controllerShort } from "./labels.js";
import { controllerFor, getPath } from "./state.js";

/** @typedef {import("./labels.js").ParamSpec} ParamSpec */

/**
 * Whether the law of controller `type` uses the value at `key` of its configuration.
 * @param {string} type
 * @param {string} key
 * @returns {boolean}
 */
export function usesGain(type, key) {
  return !(CONTROLLERS[type]?.unused ?? []).includes(key);
}

/**
 * The schema rows of the gains `type` uses.
 * @template {{ key: string }} S
 * @param {string} type
 * @param {S[]} specs
 * @returns {S[]}
 */
export function usedSpecs(type, specs) {
  return specs.filter((s) => usesGain(type, s.key));
}

const MAX_NAME = 40;

/**
 * A typed name, trimmed and cut to a legend's length ("" for none).
 * @param {unknown} text
 * @returns {string}
 */
export function cleanName(text) {
  return typeof text === "string" ? text.replace(/\s+/g, " ").trim().slice(0, MAX_NAME) : "";
}

/** @param {number} a @param {number} b */
const differs = (a, b) => Math.abs(a - b) > 1e-12 * Math.max(1, Math.abs(b));

/**
 * The differences of slot i's gains from its controller's defaults on this run, in words.
 * @param {any} state the page state
 * @param {number} i
 * @param {ParamSpec[] | undefined} specs
 * @param {any} api the wasm bindings
 * @returns {string[]}
 */
export function variantWords(state, i, specs, api) {
  const ctrl = state.ctrl[i];
  let base;
  try {
    base = controllerFor(state.traj, ctrl.type, api);
  } catch {
    return [];
  }
  const words = [];
  const used = usedSpecs(ctrl.type, specs ?? []);
  // The adaptation rates read as one factor when they are all scaled alike.
  if (Array.isArray(ctrl.gamma) && Array.isArray(base.gamma) && used.some((s) => s.key.startsWith("gamma."))) {
    const ratios = ctrl.gamma.map((/** @type {number} */ g, /** @type {number} */ k) => (base.gamma[k] ? g / base.gamma[k] : NaN));
    if (ratios.some((/** @type {number} */ r, /** @type {number} */ k) => differs(ctrl.gamma[k], base.gamma[k]))) {
      const same = ratios.every((/** @type {number} */ r) => Number.isFinite(r) && !differs(r, ratios[0]));
      words.push(same ? `Γ ×${fmtNum(ratios[0], 3)}` : "Γ changed");
    }
  }
  for (const spec of used) {
    if (spec.key.startsWith("gamma.")) continue;
    const v = getPath(ctrl, spec.key);
    const d = getPath(base, spec.key);
    if (typeof v === "number" && typeof d === "number" && differs(v, d)) words.push(`${spec.label} ${fmtNum(v, 3)}`);
  }
  if (ctrl.shape && base.shape && ctrl.shape.type !== base.shape.type) words.push(`Sf ${ctrl.shape.type}`);
  if (usesGain(ctrl.type, "projection") && ctrl.projection === false && base.projection !== false) words.push("no projection");
  return words;
}

/**
 * The name slot i goes by in the legends, the table and the messages.
 * @param {any} state the page state
 * @param {number} i
 * @param {ParamSpec[] | undefined} specs
 * @param {any} api the wasm bindings
 * @returns {string}
 */
export function slotName(state, i, specs, api) {
  const typed = cleanName(state.slotNames?.[i]);
  if (typed) return typed;
  const short = controllerShort(state.ctrl[i].type);
  const words = variantWords(state, i, specs, api);
  if (!words.length) return short;
  return words.length > 2 ? `${short}, ${words.length} gains changed` : `${short}, ${words.join(", ")}`;
}
