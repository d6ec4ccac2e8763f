// @ts-check
// Human names for what the bindings identify by key. Controllers and presets describe
// themselves: their names, helps, families, gains and rules come from the core's one
// `describe()` call, read once at start by initLabels(api) before anything renders. Only
// the effects' titles and the custom trajectories still live here (the effects are being
// redesigned to describe themselves too).

/**
 * One editable value (crate/src/sim/schema.rs ParamSpec).
 * @typedef {object} ParamSpec
 * @property {string} key dotted path in the object (`gamma.3`)
 * @property {string} label
 * @property {string} unit
 * @property {number} default
 * @property {number} min
 * @property {number} max
 * @property {boolean} log
 * @property {boolean} integer
 * @property {string} help
 * @property {string | null} group the heading it is listed under (controller gains)
 */

/** @typedef {ParamSpec & { used: boolean }} GainSpec a controller gain, used or not by its law */

/**
 * The gain on the velocity error: the keys that add up to it and the law in words.
 * @typedef {object} VelocityGain
 * @property {string} symbol
 * @property {string[]} keys
 * @property {string} text
 */

/** @typedef {"pid-family" | "arc-family" | "open-loop"} Family */

/**
 * One controller kind (crate/src/describe.rs ControllerDescription).
 * @typedef {object} ControllerInfo
 * @property {string} kind
 * @property {string} short
 * @property {string} long
 * @property {string} help
 * @property {Family} family
 * @property {GainSpec[]} gains
 * @property {string[]} unused keys of its configuration its law ignores
 * @property {VelocityGain | null} velocity_gain
 * @property {string | null} tuning_rule
 */

/**
 * @typedef {object} Reported
 * @property {number} max_error_m
 * @property {number} constant_velocity_error_m
 * @property {number} settled_error_m
 * @property {string} note
 */

/**
 * @typedef {object} PresetInfo
 * @property {string} name
 * @property {string} label
 * @property {string} description
 * @property {Reported | null} reported
 */

/**
 * @typedef {object} EffectInfo
 * @property {string} name
 * @property {string} title
 * @property {"friction" | "force" | "inertia" | "input"} role
 * @property {boolean} candidate
 * @property {string} physics
 * @property {ParamSpec[]} params
 */

/**
 * What `describe()` returns (crate/src/describe.rs Description).
 * @typedef {object} Description
 * @property {ControllerInfo[]} controllers
 * @property {PresetInfo[]} presets
 * @property {ParamSpec[]} sensor
 * @property {EffectInfo[]} effects
 * @property {number} saturation_matters_s saturation shorter than this in a run is not worth a note [s]
 */

/** The controllers by kind, filled by initLabels. @type {Record<string, ControllerInfo>} */
export const CONTROLLERS = {};

/** The presets' menu titles by name, filled by initLabels. @type {Record<string, string>} */
export const PRESETS = {};

/** The heading of each controller gain by key, filled by initLabels. @type {Map<string, string>} */
const GROUPS = new Map();

/** @type {Description | null} */
let described = null;

/**
 * Reads the core's description once; call it after the wasm module is initialised and
 * before anything renders.
 * @param {{ describe(): Description }} api the wasm bindings
 * @returns {Description}
 */
export function initLabels(api) {
  const d = api.describe();
  for (const c of d.controllers) {
    CONTROLLERS[c.kind] = c;
    for (const g of c.gains) if (g.group) GROUPS.set(g.key, g.group);
  }
  for (const p of d.presets) PRESETS[p.name] = p.label;
  EFFECT_ORDER.length = 0;
  for (const e of d.effects) {
    EFFECTS[e.name] = { name: e.title };
    EFFECT_ORDER.push(e.name);
  }
  if (![...GROUPS.values()].includes(PROJECTION_GROUP)) throw new Error(`labels: the core has no gain group "${PROJECTION_GROUP}"`);
  described = d;
  return d;
}

/**
 * The core's description (after initLabels).
 * @returns {Description}
 */
export function description() {
  if (!described) throw new Error("labels: initLabels(api) has not run");
  return described;
}

/** @param {string} type @returns {string} */
export const controllerShort = (type) => CONTROLLERS[type]?.short ?? type;
/** @param {string} type @returns {string} */
export const controllerLong = (type) => CONTROLLERS[type]?.long ?? type;

/**
 * The core's default of an effect's parameter (`effectDefault("lugre", "damping.vd_mps")`).
 * @param {string} effect
 * @param {string} key
 * @returns {number | undefined}
 */
export function effectDefault(effect, key) {
  return described?.effects.find((e) => e.name === effect)?.params.find((p) => p.key === key)?.default;
}

/**
 * The core's physics of an effect in words (`undefined` before initLabels or for an
 * unknown name).
 * @param {string} effect
 * @returns {string | undefined}
 */
export function effectPhysics(effect) {
  return described?.effects.find((e) => e.name === effect)?.physics;
}

// The effects' names on the page and the rig panel's order: the core's list
// (crate/src/effects/mod.rs), filled by initLabels; their physics (the help under each
// name) comes from the core too, the same sentences the identification uses.
/** @type {Record<string, { name: string }>} */
export const EFFECTS = {};

/** @type {string[]} */
export const EFFECT_ORDER = [];

/** @type {Record<string, { type: string, label: string }>} */
export const CUSTOM_TRAJECTORIES = {
  "custom-trapezoid": { type: "trapezoid", label: "Custom trapezoid" },
  "custom-s-curve": { type: "s-curve", label: "Custom S-curve (jerk-limited)" },
  "custom-sine": { type: "sine", label: "Custom sine" },
  "custom-hold": { type: "hold", label: "Hold at rest (for open-loop steps)" },
};

// The projection's bounds are rarely changed in class: shown folded (the core's heading
// of them; initLabels checks that it has it).
export const PROJECTION_GROUP = "Projection bounds";

/**
 * The heading a controller gain is listed under, from the core's schema.
 * @param {string} key
 * @returns {string}
 */
export function gainGroup(key) {
  return GROUPS.get(key) ?? "Feedback";
}
