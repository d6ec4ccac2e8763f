// @ts-check
// Number formatting and display units. Every number the page shows goes through
// here, so a missing or non-finite value prints "–" instead of NaN.

export const DASH = "–";

/** @param {unknown} v @returns {v is number} */
export const isNum = (v) => typeof v === "number" && Number.isFinite(v);

// Compact, readable numbers for inputs and legends: 4 significant digits, exponent
// only for very large or very small magnitudes (2.4e5, 1e-7).
/** @param {unknown} v @param {number} [digits] */
export function fmtNum(v, digits = 4) {
  if (!isNum(v)) return DASH;
  if (v === 0) return "0";
  const a = Math.abs(v);
  if (a >= 1e5 || a < 1e-3) {
    const [m, e] = v.toExponential(digits - 1).split("e");
    return `${trimZeros(m)}e${Number(e)}`;
  }
  // toPrecision would print 2000 as "2.00e+3"; fixed decimals never use an exponent.
  const decimals = Math.max(0, digits - 1 - Math.floor(Math.log10(a)));
  return trimZeros(v.toFixed(decimals));
}

// A reading (a legend's value at the cursor, the stage's e): 4 significant digits and
// never an exponent; a value within 1e-7 of zero (float noise in the plot's unit: 1e-7 µm
// is 0.1 fm) reads 0, not -2.776e-11.
/** @param {unknown} v */
export function fmtReading(v) {
  if (!isNum(v)) return DASH;
  const a = Math.abs(v);
  if (a < 1e-7) return "0";
  if (a >= 1e5) return v.toFixed(0);
  const decimals = Math.min(7, Math.max(0, 3 - Math.floor(Math.log10(a))));
  return trimZeros(v.toFixed(decimals));
}

// A number a class reads in a sentence (the model page's values, its charts' ranges in
// words): `digits` significant digits and never an exponent: 0.000139, not 1.39e-4;
// 24000000, not 2.4e7.
/** @param {unknown} v @param {number} [digits] */
export function fmtPlain(v, digits = 3) {
  if (!isNum(v)) return DASH;
  if (v === 0) return "0";
  const r = Number(v.toPrecision(digits));
  const decimals = Math.min(20, Math.max(0, digits - 1 - Math.floor(Math.log10(Math.abs(r)))));
  return trimZeros(r.toFixed(decimals));
}

/** @param {string} s */
function trimZeros(s) {
  return s.includes(".") ? s.replace(/\.?0+$/, "") : s;
}

// Fixed decimals chosen by magnitude, for the metrics table (µm and V).
/** @param {unknown} v */
export function fmtFigure(v) {
  if (!isNum(v)) return DASH;
  const a = Math.abs(v);
  if (a >= 100) return v.toFixed(0);
  if (a >= 10) return v.toFixed(1);
  if (a >= 1) return v.toFixed(2);
  // A figure that is not zero never reads 0.000 (0.4 ms at the amplifier's limit is not
  // none): one significant digit, down to a millionth.
  if (a > 0 && a < 0.0005) return a < 1e-6 ? `${v < 0 ? "> −" : "< "}0.000001` : v.toFixed(-Math.floor(Math.log10(a)));
  return v.toFixed(3);
}

// Parses what a person typed: accepts "2.4e5", "0,5" and surrounding spaces.
/** @param {unknown} text @returns {number | null} */
export function parseNumber(text) {
  const t = String(text).trim().replace(",", ".");
  if (t === "" || !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

// The schemas give SI units; tiny lengths and speeds read better in µm, mm or mm/s.
// Returns the unit shown and the factor from SI to it.
/** @param {string} unit @param {number} max @returns {{unit: string, factor: number}} */
export function displayUnit(unit, max) {
  const m = Math.abs(max);
  if (unit === "m" && m > 0 && m <= 1e-5) return { unit: "µm", factor: 1e6 };
  if (unit === "m" && m > 0 && m <= 0.1) return { unit: "mm", factor: 1e3 };
  if (unit === "m/s" && m > 0 && m <= 0.1) return { unit: "mm/s", factor: 1e3 };
  return { unit: prettyUnit(unit), factor: 1 };
}

// "V s^2/m" -> "V s²/m"; "-" (dimensionless) -> "–".
/** @param {string} unit */
export function prettyUnit(unit) {
  if (unit === "-" || unit === "") return "–";
  return unit.replace(/\^2/g, "²").replace(/\^3/g, "³").replace(/\^-1/g, "⁻¹");
}

// Splits a series name with its unit, "m [V s^2/m]" -> {symbol: "m", unit: "V s²/m"}.
/** @param {string} name @returns {{symbol: string, unit: string}} */
export function splitName(name) {
  const m = /^(.*?)\s*\[(.*)\]\s*$/.exec(name);
  return m ? { symbol: m[1], unit: prettyUnit(m[2]) } : { symbol: name, unit: "" };
}

// The paper's symbols as a class reads them (the core names them in ASCII, "D0", "us1",
// "ks"): the index set below, D₀, uₛ₁, uₐ, kₛ; and an estimate's hat on its letter, D̂₀.
const SUBSCRIPT = "₀₁₂₃₄₅₆₇₈₉";
/** @param {string} symbol */
export const symbolText = (symbol) =>
  symbol.replace(/^([uk])([as])(?=\d|$)/, (_, x, i) => x + (i === "a" ? "ₐ" : "ₛ")).replace(/(?<=\p{L})\d+$/u, (d) => [...d].map((c) => SUBSCRIPT[Number(c)]).join(""));
/** @param {string} symbol */
export const hat = (symbol) => {
  const t = symbolText(symbol);
  return `${t[0]}\u0302${t.slice(1)}`;
};

// "A and B", "A, B and C": the tags of a list of slots in words.
/** @param {string[]} tags */
export const tagList = (tags) => (tags.length > 1 ? `${tags.slice(0, -1).join(", ")} and ${tags[tags.length - 1]}` : tags.join(""));
