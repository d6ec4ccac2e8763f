// @ts-check
// Saturation told before a run: the core's inverse-dynamics check (feasibility)
// on each slot's configuration. An infeasible or marginal reference gets a warning that
// names the peak input and how far it is from the amplifier's limit; a feasible one
// says nothing. No physics here: the numbers and the sentence come from the core.

import { FEASIBILITY_VERDICT } from "./kinds.js";
import { SLOTS } from "./state.js";

/** @typedef {typeof import("../pkg/arclab.js")} Api */
/** @typedef {import("./types.js").SimConfig} SimConfig */
/** @typedef {import("./types.js").Feasibility} Feasibility */

/** @type {ReadonlySet<string>} */
const WARN = new Set([FEASIBILITY_VERDICT.INFEASIBLE, FEASIBILITY_VERDICT.MARGINAL]);

// What to change, for a person at the page.
const ADVICE = "To fit: lower a max or v max (Edit as a custom trapezoid), the payload's m ratio, or raise u max (rig panel).";

/**
 * Checks every slot's configuration; returns {checks, notice}: `checks[i]` the core's
 * verdict for slot i (null when its configuration is rejected), `notice` the warning
 * text, or null when every slot is feasible.
 * @param {Api} api @param {SimConfig[]} configs @returns {{checks: (Feasibility | null)[], notice: string | null}}
 */
export function checkFeasibility(api, configs) {
  const checks = configs.map((cfg) => {
    try {
      return /** @type {Feasibility} */ (api.feasibility(JSON.stringify(cfg)));
    } catch {
      return null; // the run itself reports a bad configuration
    }
  });
  const warned = checks.map((c, i) => ({ c, tag: SLOTS[i] })).filter((w) => w.c && WARN.has(w.c.verdict));
  if (!warned.length) return { checks, notice: null };
  // The slots share rig and reference, so their checks agree: one sentence for all of
  // them (the slot is named only when they differ).
  const texts = [...new Set(warned.map(({ c }) => c.message))];
  const body =
    texts.length === 1 && warned.length === configs.length
      ? texts[0]
      : warned.map(({ c, tag }) => `Slot ${tag}: ${c.message}`).join(" ");
  // A number keeps its unit on its line ("17 %", "11.69 V").
  return { checks, notice: `${body} ${ADVICE}`.replace(/(\d) (%|V\b|m\/s)/g, "$1\u00a0$2") };
}
