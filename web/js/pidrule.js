// PID's stated tuning rule beside its gains: the rule in the core's words
// (pidRuleJson), the ARC loop it is matched to (the other slot's k1 and ks = ks1 + ks2,
// or the paper's DCARC gains when that slot is not an ARC controller), the gains the
// rule gives, whether the slot's gains follow it, and a button that applies it.

import { el } from "./controls.js";
import { fmtNum } from "./format.js";
import { controllerShort } from "./labels.js";
import { SLOTS } from "./state.js";

// Controllers with the ARC loop p = e' + k1 e, us = -(ks1 + ks2) p.
const ARC_FAMILY = new Set(["dcarc", "arc-lugre", "drc", "ac"]);
export const PID_FAMILY = new Set(["pid", "pid-ff"]);
const RULE_KEYS = ["kp_v_per_m", "ki_v_per_m_s", "kd_v_s_per_m"];

// The ARC loop slot i's PID is matched to.
export function ruleSource(api, state, i) {
  const j = 1 - i;
  const other = state.ctrl[j];
  if (ARC_FAMILY.has(other.type)) {
    return {
      k1: other.k1_per_s,
      ks: other.ks1_v_s_per_m + other.ks2_v_s_per_m,
      from: `slot ${SLOTS[j]}'s ${controllerShort(other.type)}`,
    };
  }
  const d = JSON.parse(api.defaultControllerJson("dcarc"));
  return {
    k1: d.k1_per_s,
    ks: d.ks1_v_s_per_m + d.ks2_v_s_per_m,
    from: `the paper's DCARC gains (slot ${SLOTS[j]} is not an ARC controller)`,
  };
}

// The rule's gains for slot i, with its words: {source, gains, rule}.
export function ruleFor(api, state, i) {
  const source = ruleSource(api, state, i);
  const { gains, rule } = JSON.parse(api.pidRuleJson(source.k1, source.ks));
  return { source, gains, rule };
}

const same = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b));

/**
 * The rule box of slot i. getState() -> the page state; onApply(gains) sets the
 * slot's kp, ki, kd to the rule's. refresh() re-reads the other slot's loop.
 */
export function ruleBox({ api, getState, i, onApply }) {
  const tag = SLOTS[i];
  const words = el("p", { class: "rule-text", "data-testid": `pid-rule-${tag}` });
  const now = el("p", { class: "rule-now", "data-testid": `pid-rule-now-${tag}` });
  const button = el("button", {
    type: "button",
    class: "small",
    id: `autotune-${tag}`,
    "data-testid": `autotune-${tag}`,
    text: "Auto-tune to the same bandwidth",
  });
  const box = el(
    "div",
    { class: "rule" },
    el("h4", { class: "group", text: "Tuning rule: the ARC loop's bandwidth" }),
    words,
    now,
    button,
  );
  let current = null;
  const refresh = () => {
    const state = getState();
    try {
      current = ruleFor(api, state, i);
    } catch (err) {
      current = null;
      now.textContent = `The rule cannot be applied: ${err.message}.`;
      button.disabled = true;
      return;
    }
    const { source, gains, rule } = current;
    words.textContent = rule;
    const ctrl = state.ctrl[i];
    const follows = RULE_KEYS.every((k) => same(ctrl[k], gains[k]));
    now.replaceChildren(
      `From ${source.from}: k1 = ${fmtNum(source.k1)} 1/s, ks = ks1 + ks2 = ${fmtNum(source.ks)} V s/m → `,
      el("b", {
        text: `kp = ${fmtNum(gains.kp_v_per_m)} V/m, ki = ${fmtNum(gains.ki_v_per_m_s)} V/(m s), kd = ${fmtNum(gains.kd_v_s_per_m)} V s/m`,
      }),
      ". ",
      el("span", {
        class: follows ? "rule-ok" : "rule-off",
        "data-testid": `pid-rule-follows-${tag}`,
        text: follows ? "The gains follow the rule." : "The gains differ from the rule.",
      }),
    );
    button.disabled = follows;
    button.title = follows ? "The gains already follow the rule" : "Set kp, ki and kd to the rule's values";
  };
  button.addEventListener("click", () => {
    if (!current) return;
    onApply(Object.fromEntries(RULE_KEYS.map((k) => [k, current.gains[k]])));
  });
  refresh();
  return { el: box, refresh };
}
