// @ts-check
// Parameters in words: each fitted parameter's name, scale and unit (forces in the data's
// unit), and the sentences built from them (not physical here, the same force, where
// the residual is left).

import { fmt, typeset } from "./dom.js";
import { mV, store } from "./store.js";

/** @typedef {import("./types.js").Violation} Violation */
/** @typedef {import("./types.js").Collinear} Collinear */
/** @typedef {import("./types.js").Region} Region */

// the core's parameter name -> [label, unit ("F": the data's force unit), scale from SI]
/** @type {Record<string, [string, string, number]>} */
const PARAM = {
  mass: ["mass m", "M", 1],
  viscous: ["viscous B", "F s/m", 1],
  coulomb: ["Coulomb F_c", "F", 1],
  cogging_amplitude: ["amplitude", "F", 1],
  cogging_pitch: ["pitch", "mm", 1e3],
  ripple_pitch: ["pitch", "mm", 1e3],
  ripple_fraction: ["ripple", "%", 100],
  mass_ratio: ["mass ratio", "", 1],
  payload_time: ["at t", "s", 1],
  stribeck_velocity: ["Stribeck vₛ", "mm/s", 1e3],
  stribeck_excess: ["Stribeck excess", "F", 1],
  offset: ["offset", "F", 1],
  coulomb_asymmetry: ["asymmetry", "F", 1],
  coulomb_plus: ["F_c+", "F", 1],
  coulomb_minus: ["F_c−", "F", 1],
  viscous_plus: ["B+", "F s/m", 1],
  viscous_minus: ["B−", "F s/m", 1],
  stiffness: ["stiffness", "F/m", 1],
  spring_rest: ["rest at x", "mm", 1e3],
  stretch_start: ["stretch from x", "mm", 1e3],
  stretch_end: ["to", "mm", 1e3],
  stretch_edge: ["edges", "mm", 1e3],
  stretch_extra: ["extra friction", "F", 1],
  payload_time_earliest: ["between t", "s", 1],
  payload_time_latest: ["and", "s", 1],
  delay: ["delay", "ms", 1e3],
  sigma0: ["σ₀", "F/m", 1],
  sigma1: ["σ₁", "F/(m/s)", 1],
};

/**
 * A share (0..1) as a percentage with the digits that keep it off 100 % when it is not
 * all (the core's `percent_decimals` rule for the rule notes): 0.177 -> "17.7 %",
 * 0.9999735 -> "99.997 %", never "100 %" for less than all.
 * @param {number} f
 */
export function percent(f) {
  if (!Number.isFinite(f)) return "–";
  if (f >= 1 || f < 0.999) return `${fmt(100 * f, 3)} %`;
  for (let d = 1; d <= 6; d++) {
    const s = (100 * f).toFixed(d);
    if (s !== (100).toFixed(d)) return `${s} %`;
  }
  return `${(100 * f).toFixed(6)} %`;
}

/**
 * A value in `unit` with the prefix that keeps its mantissa between 1 and 1000 when the
 * unit is the data's force unit alone ("20.9 N", never "20900 mN"; "40 mV", "3.1 µN"),
 * a length under a metre in mm ("20.000 mm", not "0.02 m"); other units as they are.
 * @param {number} val @param {string} unit
 * @returns {[number, string]} the scaled value and its unit
 */
export function prefixed(val, unit) {
  // A length under a metre (a pitch, a stretch's end) in millimetres.
  if (unit === "m") return Math.abs(val) < 1 ? [val * 1e3, "mm"] : [val, unit];
  if (unit !== "V" && unit !== "N") return [val, unit];
  const a = Math.abs(val);
  if (a >= 1e3) return [val / 1e3, `k${unit}`];
  if (a >= 1 || a === 0 || !Number.isFinite(a)) return [val, unit];
  if (a >= 1e-3) return [val * 1e3, `m${unit}`];
  return [val * 1e6, `µ${unit}`];
}

// A page unit template in the data's force unit: "F" is the force, "M" a mass (force
// s²/m: kg when forces are in newtons).
/** @param {string} u */
const unitOf = (u) => (u === "M" ? (store.state.unit === "N" ? "kg" : `${store.state.unit} s²/m`) : u.replace("F", store.state.unit));

/**
 * The parameters in words: with the page's label and scale where it has one, else by the
 * core's name and the unit the core gives it (`units`: the diagnosis' param_units), so a
 * new effect's parameters show without a line here.
 * @param {Record<string, number>} params
 * @param {Record<string, string>} [units]
 */
export function paramText(params, units = {}) {
  const F = store.state.unit;
  return Object.entries(params)
    .map(([k, val]) => {
      const p = PARAM[k];
      if (!p) {
        const unit = units[k] ?? "";
        return `${k.replace(/_/g, " ")} ${fmt(val)}${unit ? " " + unit : ""}`;
      }
      const [label, u, f] = p;
      const [v, unit] = prefixed(val * f, unitOf(u));
      return `${label} ${fmt(v)}${unit ? " " + unit : ""}`;
    })
    .join(", ");
}

// A parameter's name for the text (the JSON key when the page has no label for it).
/** @param {string} key */
const paramName = (key) => PARAM[key]?.[0] ?? key;

// A value with the page's scale and unit for its parameter (the data's force unit).
/** @param {string} key @param {number} val */
function paramValue(key, val) {
  const p = PARAM[key];
  if (!p) return fmt(val, 4);
  const [v, unit] = prefixed(val * p[2], unitOf(p[1]));
  return `${fmt(v, 4)}${unit ? " " + unit : ""}`;
}

/** @param {Violation} v */
export function violationText(v) {
  return `${paramName(v.param)} = ${paramValue(v.param, v.value)} is outside ${typeset(v.range)} (${typeset(v.meaning)})${v.projected ? ", held at the bound" : ""}`;
}

/** @param {Collinear} k */
export function collinearText(k) {
  const names = k.params.map(paramName).join(" and ");
  const n = k.near;
  if (!n) return `${names} are the same force on this data (${paramName(k.dropped)} held at zero)`;
  const together = k.params.map((p, i) => `${paramName(p)} ${paramValue(p, n.together[i])}`).join(", ");
  const kept = k.params.find((p) => p !== k.dropped) ?? k.params[0];
  return `${names} are nearly the same force on this data (their estimates correlate at ${n.correlation.toFixed(4)}; fitted together ${together}: forces of ${mV(n.each_rms)} RMS that sum to ${mV(n.sum_rms)}), so ${paramName(k.dropped)} is held at zero: ${paramName(kept)} alone leaves ${mV(n.kept_alone_rms)}, ${paramName(k.dropped)} alone ${mV(n.dropped_alone_rms)}`;
}

// A located region in words, as the core's Region::describe_in says it: its shares are of
// the fitted (moving) samples, the ones the fits use (near-rest samples and those a record
// defect spoils are left out).
/** @param {Region} r */
export function regionText(r) {
  const share = `${fmt(100 * r.power_share, 3)} % of the residual power in ${fmt(100 * r.sample_share, 3)} % of the fitted (moving) samples (${mV(r.rms_v)} RMS)`;
  switch (r.axis) {
    case "speed": return `speeds ${fmt(r.from * 1e3, 3)} to ${Number.isFinite(r.to) ? fmt(r.to * 1e3, 3) : "∞"} mm/s: ${share}`;
    case "direction": return `moving in ${r.to <= 0 ? "-x" : "+x"}: ${share}`;
    case "position": return `x from ${fmt(r.from * 1e3, 4)} to ${fmt(r.to * 1e3, 4)} mm: ${share}`;
    default: return `t from ${fmt(r.from, 4)} to ${fmt(r.to, 4)} s: ${share}`;
  }
}

/**
 * A value and the half-width of its 95 % interval, both to the decimal place of the
 * half-width's second significant digit (the core's `report::with_interval` rule for the
 * CLI): `0.1999983 ± 0.0000018`.
 * @param {number} v @param {number} h
 */
export function withInterval(v, h) {
  const place = Math.floor(Math.log10(Math.abs(h))) - 1;
  if (place < -12 || place > 6) return `${v.toExponential(3)} ± ${h.toExponential(1)}`;
  const d = Math.max(0, -place);
  return `${v.toFixed(d)} ± ${h.toFixed(d)}`;
}

/**
 * Two fitted parameters the record separates only barely (the core's `Correlated`).
 * @param {{params: string[], correlation: number, separate_by: string}} c
 */
export function correlatedText(c) {
  return `${c.params.map(paramName).join(" and ")} are nearly the same force on this record (their estimates correlate at ${c.correlation.toFixed(3)}): each one's interval is wide along the other; ${typeset(c.separate_by)} would separate them`;
}

/**
 * A closed-loop position error in µm, and in encoder counts when the record shows them.
 * @param {import("./types.js").LoopFigures} f
 */
export function loopError(f) {
  return `${fmt(f.position_error_rms_m * 1e6)} µm${f.position_error_counts != null ? ` (${fmt(f.position_error_counts, 3)} counts)` : ""}`;
}
