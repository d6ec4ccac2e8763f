// @ts-check
// The wasm module as the lab page uses it: the same functions (pkg/arclab.d.ts), with the
// core's pure descriptions (defaults, presets, schemas, names, PID's rule) memoized by
// their arguments, so a slider event does not ask the core again for what it already
// said (the slot's name and the PID rule box read the defaults on every edit). A typed
// answer (pidRule's object) is frozen, as every caller shares it.

/** @typedef {typeof import("../pkg/arclab.js")} Api */

// The functions whose answer depends on their (small) arguments only.
const PURE = /** @type {const} */ ([
  "lessonsJson",
  "presetsJson",
  "defaultConfigJson",
  "defaultControllerJson",
  "typicalEffectJson",
  "effectExplanation",
  "namesJson",
  "controllerSchemaJson",
  "effectSchemaJson",
  "sensorSchemaJson",
  "pidRule",
]);

/** Freezes an object and everything in it. @param {unknown} v */
function deepFreeze(v) {
  if (v === null || typeof v !== "object" || Object.isFrozen(v)) return v;
  for (const x of Object.values(v)) deepFreeze(x);
  return Object.freeze(v);
}

/**
 * Caches `f` by its arguments (strings and numbers); a throw is not cached.
 * @template {(...args: any[]) => unknown} F
 * @param {F} f @returns {F}
 */
function memo(f) {
  /** @type {Map<string, unknown>} */
  const seen = new Map();
  return /** @type {F} */ (
    (...args) => {
      const key = args.map(String).join("\u0000");
      let v = seen.get(key);
      if (v === undefined) {
        v = deepFreeze(f(...args));
        seen.set(key, v);
      }
      return v;
    }
  );
}

/** The module with its pure functions memoized. @param {Api} api @returns {Api} */
export function memoized(api) {
  /** @type {Record<string, unknown>} */
  const out = { ...api };
  for (const name of PURE) out[name] = memo(api[name]);
  return /** @type {Api} */ (/** @type {unknown} */ (out));
}
