// @ts-check
// Form controls built from the wasm schemas: one row per value with a slider, a
// number field, its unit and a reset-to-default button showing the paper's value.
// The rows know nothing of the simulation: they call `commit(value)`, which returns
// an error message (shown under the row) or null.

import { displayUnit, fmtNum, parseNumber } from "./format.js";

const STEPS = 1000;

/**
 * An element with attributes (`class`, `text`, `on<event>` handlers, the rest as
 * attributes; false, null and undefined left out) and children.
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag @param {Record<string, any>} [attrs] @param {...(Node | string | null | undefined | (Node | string | null | undefined)[])} children
 * @returns {HTMLElementTagNameMap[K]}
 */
export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === "class") node.className = v;
    else if (k === "text") node.textContent = v;
    else if (k.startsWith("on")) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v === true ? "" : v);
  }
  for (const c of children.flat()) if (c !== null && c !== undefined) node.append(c);
  return node;
}

// Ids and test hooks from dotted keys: "gamma.3" -> "gamma-3".
/** @param {string} key */
export const keyId = (key) => key.replace(/[^A-Za-z0-9_-]/g, "-");

// Rounds a slider value to 3 significant digits, so dragging gives 412, not 412.3377.
/** @param {number} v */
function nice(v) {
  if (v === 0 || !Number.isFinite(v)) return v;
  const p = 10 ** (Math.floor(Math.log10(Math.abs(v))) - 2);
  return Math.round(v / p) * p;
}

/**
 * A value's description, from the wasm schemas (`controllerSchemaJson`, ...): its SI unit,
 * default and range; `display` overrides the unit shown.
 * @typedef {{key: string, label: string, unit: string, default: number, min: number, max: number,
 *   log?: boolean, help?: string, integer?: boolean, display?: {unit: string, factor: number}}} ParamSpec
 */

/**
 * One editable value.
 * commit(valueSI, {live}) -> error text or null (the caller also reports it).
 * report(text | null): a rejected text (not a number) for the page's message area.
 * @param {{id: string, spec: ParamSpec, value: number, commit: (v: number, opts: {live: boolean}) => string | null,
 *   report?: (text: string | null) => void}} row
 */
export function paramRow({ id, spec, value, commit, report }) {
  const shown = spec.display ?? displayUnit(spec.unit, spec.max);
  const f = shown.factor;
  const lo = spec.min * f;
  const hi = spec.max * f;
  const log = spec.log && lo > 0;
  /** @param {number} v */
  const toPos = (v) => {
    const x = log ? Math.log(v / lo) / Math.log(hi / lo) : (v - lo) / (hi - lo || 1);
    return Math.round(Math.min(1, Math.max(0, Number.isFinite(x) ? x : 0)) * STEPS);
  };
  /** @param {number} p */
  const fromPos = (p) => {
    const x = p / STEPS;
    const v = log ? lo * (hi / lo) ** x : lo + x * (hi - lo);
    return spec.integer ? Math.round(v) : nice(v);
  };
  const defShown = spec.default * f;
  const range = el("input", {
    type: "range",
    class: "p-range",
    min: 0,
    max: STEPS,
    step: 1,
    "aria-label": `${spec.label} slider`,
    "data-testid": `${id}-range`,
  });
  const num = el("input", {
    type: "text",
    class: "p-num",
    id: `${id}-num`,
    inputmode: "decimal",
    autocomplete: "off",
    spellcheck: "false",
    "data-testid": id,
    "aria-describedby": `${id}-msg`,
  });
  const msg = el("div", { class: "p-msg", id: `${id}-msg`, role: "alert", hidden: true });
  const reset = el("button", {
    type: "button",
    class: "p-reset",
    title: `Reset ${spec.label} to the default, ${fmtNum(defShown)} ${shown.unit}`,
    "aria-label": `Reset ${spec.label} to ${fmtNum(defShown)} ${shown.unit}`,
    "data-testid": `${id}-reset`,
    text: `↺ ${fmtNum(defShown, 4)}`,
  });
  const label = el("label", { class: "p-label", for: `${id}-num`, title: spec.help ?? "", text: spec.label });
  const unit = el("span", { class: "p-unit", text: shown.unit });
  const row = el("div", { class: "param", "data-key": spec.key, id }, label, range, num, unit, reset, msg);

  let current = value;
  /** @param {string | null} text */
  const showError = (text) => {
    msg.textContent = text ?? "";
    msg.hidden = !text;
    num.classList.toggle("invalid", Boolean(text));
    num.setAttribute("aria-invalid", text ? "true" : "false");
  };
  /** @param {number} v */
  const show = (v) => {
    current = v;
    num.value = fmtNum(v * f, 6);
    range.value = String(toPos(v * f));
    row.classList.toggle("modified", Math.abs(v - spec.default) > 1e-12 * Math.max(1, Math.abs(spec.default)));
  };
  /** @param {number} v @param {boolean} live */
  const tryCommit = (v, live) => {
    const err = commit(v, { live });
    showError(err);
    if (!err) show(v);
    return err;
  };

  // Text that is not a number never reaches the simulation; the row and the page's
  // message area both say what to type instead.
  /** @param {string} text */
  const reject = (text) => {
    showError(text);
    report?.(text);
  };
  num.addEventListener("change", () => {
    const typed = parseNumber(num.value);
    if (typed === null) {
      reject(`${spec.label}: “${num.value}” is not a number. Type a number in ${shown.unit}, or press ↺ for the default.`);
    } else if (spec.integer && !Number.isInteger(typed)) {
      reject(`${spec.label} must be a whole number, got ${num.value}.`);
    } else {
      tryCommit(typed / f, false);
    }
  });
  num.addEventListener("keydown", (e) => {
    if (e.key !== "Escape") return;
    show(current);
    showError(null);
    report?.(null);
  });
  range.addEventListener("input", () => {
    const v = fromPos(Number(range.value));
    num.value = fmtNum(v, 6);
    tryCommit(v / f, true);
  });
  reset.addEventListener("click", () => tryCommit(spec.default, false));

  show(value);
  return {
    el: row,
    /** @param {number} v */
    set: (v) => {
      show(v);
      showError(null);
    },
    showError,
    spec,
  };
}

// A labelled select; options are [value, text] pairs.
/**
 * @param {{id: string, label: string, options: string[][], value: string, onChange: (value: string) => unknown, help?: string}} row
 */
export function selectRow({ id, label, options, value, onChange, help }) {
  const select = el(
    "select",
    { id, "data-testid": id, title: help },
    options.map(([v, t]) => el("option", { value: v, text: t })),
  );
  select.value = value;
  select.addEventListener("change", () => onChange(select.value));
  return { el: el("div", { class: "param select-row" }, el("label", { for: id, text: label }), select), select };
}

/**
 * Rows for a list of specs over one object; grouped under headings by `groupOf`.
 * get(key) -> SI value; commit(spec, value, opts) -> error or null; report(spec, text).
 * @param {{idPrefix: string, specs: ParamSpec[], get: (key: string) => any,
 *   commit: (spec: ParamSpec, v: number, opts: {live: boolean}) => string | null,
 *   report?: (spec: ParamSpec, text: string | null) => void, groupOf?: (key: string) => string, foldedGroups?: string[]}} list
 */
export function paramList({ idPrefix, specs, get, commit, report, groupOf, foldedGroups = [] }) {
  const box = el("div", { class: "params" });
  const rows = new Map();
  let group = null;
  let fold = null; // the rows of a folded group, shown by a click on its heading
  // Rows of one group together, groups in the order they first appear.
  if (groupOf) {
    const order = [...new Set(specs.map((s) => groupOf(s.key)))];
    specs = [...specs].sort((a, b) => order.indexOf(groupOf(a.key)) - order.indexOf(groupOf(b.key)));
  }
  for (const spec of specs) {
    if (groupOf) {
      const g = groupOf(spec.key);
      if (g !== group) {
        group = g;
        if (foldedGroups.includes(g)) {
          /** @type {HTMLElement[]} */
          const rowsOf = [];
          const head = el("button", { type: "button", class: "group fold-group", "aria-expanded": "false", text: `${g} ▸` });
          head.addEventListener("click", () => {
            const open = head.getAttribute("aria-expanded") !== "true";
            head.setAttribute("aria-expanded", String(open));
            head.textContent = `${g} ${open ? "▾" : "▸"}`;
            for (const r of rowsOf) r.hidden = !open;
          });
          box.append(head);
          fold = rowsOf;
        } else {
          fold = null;
          box.append(el("h4", { class: "group", text: g }));
        }
      }
    }
    const row = paramRow({
      id: `${idPrefix}-${keyId(spec.key)}`,
      spec,
      value: get(spec.key),
      commit: (v, opts) => commit(spec, v, opts),
      report: (text) => report?.(spec, text),
    });
    rows.set(spec.key, row);
    if (fold) {
      row.el.hidden = true;
      fold.push(row.el);
    }
    box.append(row.el);
  }
  return {
    el: box,
    rows,
    refresh() {
      for (const [key, row] of rows) row.set(get(key));
    },
  };
}
