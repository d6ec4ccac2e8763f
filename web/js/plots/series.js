// @ts-check
// What the lab's plots draw: the five plots (or, at a projector, one per estimate) and
// the series of each, named and coloured per slot, each with the source it is read
// from (a record column, the reference, an estimate's true value, a constant).

import { hat, symbolText } from "../format.js";

/** @typedef {import("../types.js").PlotSlot} PlotSlot */
/** @typedef {import("../types.js").SeriesName} SeriesName */

/**
 * A plot: id, titles, the unit of its y axis and the least span it shows.
 * @typedef {object} PlotDef
 * @property {string} id
 * @property {string} title
 * @property {string} sub
 * @property {string} unit
 * @property {number} minSpan
 * @property {boolean} [marks] the amplifier's saturation shaded on it
 * @property {boolean} [mini] one estimate of the projector's
 * @property {boolean} [last] the last of the projector's estimate plots
 * @property {string} [symbol] the estimate a mini plot shows
 */

/**
 * Where a series' values come from (record columns scaled by k into display units).
 * @typedef {{slot: number, col: string, k: number}
 *   | {ref: true, k: number}
 *   | {truth: number, index: number, k: number}
 *   | {constant: number}} Source
 */

/**
 * One drawn series.
 * @typedef {object} Series
 * @property {string} label
 * @property {string} unit
 * @property {Source} src
 * @property {string} color
 * @property {number} width
 * @property {number[]} [dash]
 * @property {boolean} [term] a controller term (folded at a projector)
 * @property {string} [symbol] a controller term's symbol ("ua", "I")
 * @property {boolean} [unfold] a term a lesson's "Look at" names: not folded at a projector
 * @property {import("./marks.js").Marker} [marker] the slot's marker shape, drawn along the trace
 * @property {string} [ink] the end label's text colour when not the page's ink (a slot's colour, >= 4.5:1)
 * @property {string} [end] the label at the trace's end (the slot's tag, "true m"; the legend names it in full)
 */

// Every line is at least 3:1 against the white plot (WCAG 2.1 1.4.11) and every colour
// used for text at least 4.5:1: A 6.0:1, B 6.1:1, C 5.4:1; the terms 4.2 to 7.6:1; the
// reference 3.6:1. Colour is never the only cue: each slot has its own dash and marker
// (SLOT_STYLE) and every trace a label at its end (marks.js).
export const COLORS = {
  // Terms are kin of their slot's colour but none close to it (the slot's u is drawn on
  // top in the slot's own colour), thinner and told apart by their dash.
  A: { main: "#1f5fc4", terms: ["#0f7c9c", "#5a4fd0", "#4f6d8a", "#2a7ab0"] },
  B: { main: "#a84300", terms: ["#b36b00", "#c2185b", "#6d4c41", "#7a6a00"] },
  // A third slot's (issue 19 plans one): green, 5.4:1 on white.
  C: { main: "#1e7a3c", terms: ["#2e8b57", "#1b5e20", "#558b2f", "#00796b"] },
  ref: "#7d8896",
  truth: "#1b2430",
};
/** @param {string} tag */
export const slotColors = (tag) => (tag === "B" ? COLORS.B : tag === "C" ? COLORS.C : COLORS.A);
// Each slot's line and marker, so the slots stay apart in greyscale: A solid with
// circles, B dashed with triangles, C dotted with squares.
/** @type {Record<string, {dash: number[], marker: import("./marks.js").Marker}>} */
export const SLOT_STYLE = {
  A: { dash: [], marker: "circle" },
  B: { dash: [7, 4], marker: "triangle" },
  C: { dash: [2, 3], marker: "square" },
};
/** The colour, dash and marker of a slot's traces. @param {string} tag */
export const slotStyle = (tag) => ({ color: slotColors(tag).main, ...(SLOT_STYLE[tag] ?? SLOT_STYLE.A) });
const TERM_DASH = [[], [9, 4], [2, 3], [12, 3, 2, 3]];

/** @type {PlotDef[]} */
export const DEFS = [
  { id: "error", title: "Tracking error", sub: "e = x_meas − y_d (measured)", unit: "µm", minSpan: 0.5, marks: true },
  { id: "position", title: "Position and reference", sub: "true x against y_d", unit: "mm", minSpan: 0.01 },
  { id: "control", title: "Control input and its terms", sub: "u as commanded and the controller's voltage terms", unit: "V", minSpan: 0.1, marks: true },
  { id: "estimate", title: "Parameter estimate", sub: "θ̂ of each slot; dashed: the rig's true value", unit: "", minSpan: 0.01 },
  { id: "friction", title: "Friction state", sub: "bristle deflection z of each rig; dashed: observer ẑ", unit: "µm", minSpan: 0.5 },
];

export { hat };

// What each controller term is, for the legends (the core names them ua, us1, ...).
/** @type {Record<string, string>} */
const TERM_WORDS = {
  ua: "model compensation",
  us1: "linear feedback",
  us2: "robust term",
  P: "proportional",
  I: "integral",
  D: "derivative",
  FF: "feed-forward",
};
/** @param {string} tag @param {string} symbol */
const termLabel = (tag, symbol) => `${tag} ${symbolText(symbol)}${TERM_WORDS[symbol] ? ` (${TERM_WORDS[symbol]})` : ""}`;

// The plot ids a lesson or a fold names: the projector's estimate-k plots are "estimate".
/** @param {string} id */
export const group = (id) => (id.startsWith("estimate") ? "estimate" : id);

// The estimates the slots have, each symbol once (in slot order).
/** @param {PlotSlot[]} slots */
export function estimateChoices(slots) {
  /** @type {SeriesName[]} */
  const choices = [];
  for (const s of slots) for (const e of s.estimates) if (!choices.some((c) => c.symbol === e.symbol)) choices.push(e);
  return choices;
}

// The plots: in projector mode every estimate has a plot of its own (all at once,
// with the projection's bounds), else one estimate plot with a picker.
// Without the rig's true values (an exercise hiding the rig) the subtitles do not
// promise a dashed line.
/** @param {boolean} projector @param {SeriesName[]} choices @param {boolean} [truth] @returns {PlotDef[]} */
export function plotDefs(projector, choices, truth = true) {
  const defs = truth ? DEFS : DEFS.map((d) => (d.id === "estimate" ? { ...d, sub: "θ̂ of each slot (the rig's true values are hidden in this exercise)" } : d));
  if (!projector || !choices.length) return defs;
  /** @type {PlotDef[]} */
  const out = [];
  for (const d of defs) {
    if (d.id !== "estimate") out.push(d);
    else {
      choices.forEach((c, k) =>
        out.push({
          id: `estimate-${k}`,
          symbol: c.symbol,
          mini: true,
          last: k === choices.length - 1,
          title: `Estimate ${hat(c.symbol)}`,
          sub: truth ? "dashed: true value; dotted: projection bounds" : "dotted: projection bounds",
          unit: c.unit,
          minSpan: 1e-3,
        }),
      );
    }
  }
  return out;
}

/**
 * The series of plot `def` for the slots; `estimate` is the symbol the estimate plot
 * shows; `truth` false leaves out the rig's true values (an exercise hiding the rig).
 * @param {PlotSlot[]} slots @param {PlotDef} def @param {string | null} estimate @param {boolean} [truth]
 * @returns {Series[]}
 */
export function seriesFor(slots, def, estimate, truth = true) {
  const id = def.id;
  /** @type {Series[]} */
  const out = [];
  /** @param {PlotSlot} s @param {string} col @param {number} k @param {Partial<Series> & {label: string, unit: string}} extra @returns {Series} */
  const lab = (s, col, k, extra) => {
    const st = slotStyle(s.tag);
    return { src: { slot: s.i, col, k }, color: st.color, dash: st.dash, marker: st.marker, end: s.tag, ink: st.color, width: 2, ...extra };
  };
  // One estimate of every slot that has it, and the rig's true value (from the first).
  /** @param {string | null} symbol */
  const estimates = (symbol) => {
    /** @type {{slot: number, index: number, unit: string} | null} */
    let truthFrom = null;
    /** @type {[number, number] | null} */
    let bounds = null;
    for (const s of slots) {
      const e = s.estimates.find((x) => x.symbol === symbol);
      if (!e) continue;
      out.push(lab(s, `est${e.index}`, 1, { label: `${s.tag} ${s.short} ${hat(e.symbol)}`, unit: e.unit }));
      truthFrom ??= { slot: s.i, index: e.index, unit: e.unit };
      bounds ??= s.bounds?.[e.index] ?? null;
    }
    if (truthFrom && truth) {
      out.push({
        label: `true ${symbolText(symbol)}`,
        unit: truthFrom.unit,
        src: { truth: truthFrom.slot, index: truthFrom.index, k: 1 },
        color: COLORS.truth,
        width: 2,
        dash: [12, 6],
        end: `true ${symbolText(symbol)}`,
      });
    }
    return { truthFrom, bounds };
  };
  if (id === "error") {
    for (const s of slots) out.push(lab(s, "e", 1e6, { label: `${s.tag} ${s.short} e`, unit: "µm" }));
  } else if (id === "position") {
    out.push({ label: "y_d reference", unit: "mm", src: { ref: true, k: 1e3 }, color: COLORS.ref, width: 7, end: "y_d" });
    for (const s of slots) out.push(lab(s, "x", 1e3, { label: `${s.tag} ${s.short} x`, unit: "mm", width: 1.75 }));
  } else if (id === "control") {
    // The terms first, so both inputs u are drawn on top of them.
    for (const s of slots) {
      s.terms
        .filter((t) => t.unit === "V")
        .forEach((t, j) =>
          out.push(
            lab(s, `term${t.index}`, 1, {
              label: termLabel(s.tag, t.symbol),
              term: true,
              symbol: t.symbol,
              unit: "V",
              color: slotColors(s.tag).terms[j % 4],
              width: 1.3,
              dash: TERM_DASH[j % 4],
              marker: undefined,
              ink: undefined,
              end: `${s.tag} ${symbolText(t.symbol)}`,
            }),
          ),
        );
    }
    for (const s of slots) out.push(lab(s, "u", 1, { label: `${s.tag} ${s.short} u`, unit: "V", width: 2.25 }));
  } else if (id === "estimate") {
    estimates(estimate);
  } else if (def.mini) {
    // One estimate of both slots, its true value and the projection's bounds.
    const symbol = def.symbol ?? "";
    const { truthFrom, bounds } = estimates(symbol);
    if (bounds && truthFrom) {
      for (const [word, v] of /** @type {[string, number][]} */ ([["min", bounds[0]], ["max", bounds[1]]])) {
        out.push({ label: `${hat(symbol)} ${word} (projection)`, unit: truthFrom.unit, src: { constant: v }, color: "#6b7684", width: 1.5, dash: [2, 4], end: word });
      }
    }
  } else if (id === "friction") {
    for (const s of slots) out.push(lab(s, "z", 1e6, { label: `${s.tag} ${s.short} z`, unit: "µm" }));
    for (const s of slots) {
      if (s.observer) out.push(lab(s, "z_hat", 1e6, { label: `${s.tag} ẑ`, unit: "µm", dash: [12, 4, 2, 4], marker: "diamond", end: `${s.tag} ẑ`, width: 2.25 }));
    }
  }
  return out;
}

/** The y axis label of a plot. @param {PlotDef} def @param {SeriesName[]} choices @param {string | null} estimate */
export function yLabel(def, choices, estimate) {
  if (def.mini) return `${hat(def.symbol ?? "")} [${def.unit}]`;
  if (def.id === "estimate") {
    const e = choices.find((c) => c.symbol === estimate);
    return e ? `${hat(estimate ?? "")} [${e.unit}]` : "θ̂ (none)";
  }
  /** @type {Record<string, string>} */
  const sym = { error: "e", position: "x, y_d", control: "u", friction: "z" };
  return `${sym[def.id]} [${def.unit}]`;
}
