// @ts-check
// PID's stated tuning rule beside its gains: the rule in the core's words
// (pidRule), the ARC loop it is matched to (the first other slot running an ARC
// controller: its k1 and its velocity gain by the core's law, ks = ks1 + ks2, or ks1
// alone for AC; the paper's DCARC gains when no other slot runs one), the gains the rule gives, whether the slot's
// gains follow it, and a button that applies it. Families and laws come from the core
// (describe(), read by labels.js).

import { el } from "./controls.js";
import { fmtNum, tagList } from "./format.js";
import { CONTROLLERS, controllerShort } from "./labels.js";
import { SLOTS, getPath } from "./state.js";

/** @typedef {import("./labels.js").Family} Family */

/**
 * The kinds of one family, as a set-like lookup over the core's description.
 * @param {Family} family
 * @returns {{ has(type: string): boolean }}
 */
const familyOf = (family) => ({ has: (type) => CONTROLLERS[type]?.family === family });

// Controllers with the ARC loop p = e' + k1 e, us = -ks p.
const ARC_FAMILY = familyOf("arc-family");
export const PID_FAMILY = familyOf("pid-family");
const RULE_KEYS = ["kp_v_per_m", "ki_v_per_m_s", "kd_v_s_per_m"];

/**
 * The ARC loop of a controller configuration: k1, its velocity gain by the core's law, and the law's words.
 * @param {any} ctrl an ARC-family controller configuration
 * @returns {{ k1: number, ks: number, ksText: string }}
 */
function arcLoop(ctrl) {
  const gain = CONTROLLERS[ctrl.type]?.velocity_gain;
  if (!gain) throw new Error(`${controllerShort(ctrl.type)} has no velocity gain`);
  const ks = gain.keys.reduce((sum, key) => sum + Number(getPath(ctrl, key)), 0);
  return { k1: ctrl.k1_per_s, ks, ksText: gain.text };
}

/**
 * The ARC loop slot i's PID is matched to: the first other slot's that runs an ARC
 * controller (of two slots: the other's), else the paper's DCARC gains.
 * @param {any} api the wasm bindings
 * @param {any} state the page state
 * @param {number} i
 * @returns {{ k1: number, ks: number, ksText: string, from: string }}
 */
export function ruleSource(api, state, i) {
  /** @type {any[]} */
  const ctrl = state.ctrl;
  const others = ctrl.map((_, k) => k).filter((k) => k !== i);
  const j = others.find((k) => ARC_FAMILY.has(ctrl[k].type));
  if (j !== undefined) {
    return { ...arcLoop(ctrl[j]), from: `slot ${SLOTS[j]}'s ${controllerShort(ctrl[j].type)}` };
  }
  const d = JSON.parse(api.defaultControllerJson("dcarc"));
  const none = others.length > 1 ? `slots ${tagList(others.map((k) => SLOTS[k]))} run no ARC controller` : `slot ${SLOTS[others[0]]} is not an ARC controller`;
  return { ...arcLoop(d), from: `the paper's ${controllerShort("dcarc")} gains (${none})` };
}

/**
 * The rule's gains for slot i, with its words: {source, gains, rule}.
 * @param {any} api the wasm bindings
 * @param {any} state the page state
 * @param {number} i
 * @returns {{ source: ReturnType<typeof ruleSource>, gains: Record<string, number>, rule: string }}
 */
export function ruleFor(api, state, i) {
  const source = ruleSource(api, state, i);
  /** @type {import("./types.js").PidRule} */
  const { gains, rule } = api.pidRule(source.k1, source.ks);
  return { source, gains, rule };
}

/** @param {number} a @param {number} b */
const same = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b));

/**
 * The rule box of slot i. getState() -> the page state; onApply(gains) sets the
 * slot's kp, ki, kd to the rule's. refresh() re-reads the other slots' loops.
 * @param {{ api: any, getState: () => any, i: number, onApply: (gains: Record<string, number>) => void }} opts
 * @returns {{ el: HTMLElement, refresh: () => void }}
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
  /** @type {ReturnType<typeof ruleFor> | null} */
  let current = null;
  const refresh = () => {
    const state = getState();
    try {
      current = ruleFor(api, state, i);
    } catch (err) {
      current = null;
      now.textContent = `The rule cannot be applied: ${err instanceof Error ? err.message : String(err)}.`;
      button.disabled = true;
      return;
    }
    const { source, gains, rule } = current;
    words.textContent = rule;
    const ctrl = state.ctrl[i];
    const follows = RULE_KEYS.every((k) => same(ctrl[k], gains[k]));
    now.replaceChildren(
      `From ${source.from}: k₁ = ${fmtNum(source.k1)} 1/s, ${source.ksText} = ${fmtNum(source.ks)} V s/m → `,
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
    const gains = current.gains;
    onApply(Object.fromEntries(RULE_KEYS.map((k) => [k, gains[k]])));
  });
  refresh();
  return { el: box, refresh };
}
