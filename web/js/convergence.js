// @ts-check
// Under the parameter estimate plot: for each slot that adapts, whether each estimate
// converged on the run so far, and its adaptation time constant. The verdicts come from
// the core (Lab.convergence: persistent excitation decides); this only shows them.

import { el } from "./controls.js";
import { ESTIMATE_STATUS } from "./kinds.js";
import { hat, isNum, splitName } from "./format.js";
import { description } from "./labels.js";

// A time constant with sensible digits (ms below a second); one longer than any run
// (over 10^4 s: an estimate the run does not excite) is not printed as a number.
/** @param {Convergence} c @returns {string} */
export function tauText(c) {
  const t = c.time_constant_s;
  if (!isNum(t)) return "τ –";
  if (t >= 1e4) return c.status === ESTIMATE_STATUS.NOT_EXCITED ? "" : "τ > 3 h";
  if (t >= 100) return `τ ${t.toFixed(0)} s`;
  if (t >= 1) return `τ ${t.toFixed(1)} s`;
  return `τ ${(t * 1e3).toFixed(0)} ms`;
}


/** @typedef {import("./types.js").Convergence} Convergence */


const LEGEND =
  "converged: excited (the run lasts ≥ 3 τ) and steady over its last third · settling: excited, still moving · not excited: the run is short against τ, so the estimate stays near its start, right or wrong · not adapted: Γ = 0 · frozen by saturation: a tenth or more of its excitation came while the amplifier clipped u and adaptation was stopped, so it stopped, it did not converge. τ = kₛ/(Γ s), s the estimate's own share of the regressor's excitation.";

export class ConvergenceView {
  constructor() {
    this.el = el("div", { class: "convergence", "data-testid": "convergence", hidden: true });
  }

  /**
   * Each slot's estimates, as the core judged them (null: nothing recorded yet).
   * @param {{tag: string, short: string, items: Convergence[] | null, running: boolean, saturatedS: number}[]} slots
   */
  render(slots) {
    const shown = slots.filter((s) => s.items?.length);
    this.el.hidden = shown.length === 0;
    if (!shown.length) return;
    const rows = shown.map((s) =>
      el(
        "div",
        { class: `conv-row slot-${s.tag}` },
        el("span", { class: "conv-slot", text: `${s.tag} · ${s.short}${s.running ? " (so far)" : ""}` }),
        (s.items ?? []).map((c, k) => {
          const { symbol, unit } = splitName(c.name);
          const tau = tauText(c);
          // The core's message names the estimate by its key ("D0 [V]"): the page sets its symbol.
          const message = c.message.split(c.name).join(`${hat(symbol)}${unit ? ` [${unit}]` : ""}`);
          return el(
            "span",
            {
              class: `conv-item ${c.status}`,
              title: message,
              "data-testid": `conv-${s.tag}-${k}`,
              "data-status": c.status,
            },
            el("span", { class: "conv-name", text: hat(symbol) }),
            el("span", { class: "conv-status", text: c.status === ESTIMATE_STATUS.FROZEN ? "frozen by saturation" : c.status.replace(/-/g, " ") }),
            tau ? el("span", { class: "conv-tau", text: tau }) : null,
          );
        }),
      ),
    );
    // DCARC, AC and ARC-LuGre freeze adaptation while the amplifier clips u: an
    // estimate that "converged" then may only have stopped, short of the truth.
    // (A few samples at the limit freeze nothing that matters: the figures table and the
    // shaded marks still show them.)
    const matters = description().saturation_matters_s;
    const frozen = shown.filter((s) => s.saturatedS >= matters);
    const caveat = frozen.length
      ? el("p", {
          class: "conv-caveat",
          "data-testid": "conv-caveat",
          text: `Adaptation was frozen while the amplifier limited u (${frozen
            .map((s) => `${s.tag}: ${s.saturatedS.toFixed(3)} s`)
            .join(", ")}): an estimate whose excitation came then is marked frozen; compare each with its dashed true value.`,
        })
      : null;
    this.el.replaceChildren(
      el("h4", { class: "conv-head", text: "Did each estimate converge?" }),
      ...rows,
      ...(caveat ? [caveat] : []),
      el("p", { class: "note conv-legend", text: LEGEND }),
    );
  }
}
