// @ts-check
// The figures table: the paper's figures of merit for each slot over the plots' window
// (the whole run, the zoomed window or a lesson's), how many times smaller one slot's
// figure is than the other's, and what the paper reports for the preset (its numbers
// are bounds read from its figures: "≤ 20 µm"); a figure above that bound is marked.

import { DASH, fmtFigure, isNum } from "./format.js";
import { el } from "./controls.js";
import { description } from "./labels.js";

// `paper`: the key of the preset's reported figure this row is held against. The
// paper's "at a stop" is the steady state, the end of each stop (steady_stop_error_m);
// the error from the settling time on (settled_error_m) still holds the settling tail.
const ROWS = [
  { key: "max_error_m", short: "max |e|, motion", label: "max |e| over the motion", unit: "µm", k: 1e6, paper: "max_error_m" },
  { key: "constant_velocity_error_m", short: "max |e|, cruise", label: "max |e| at constant speed", unit: "µm", k: 1e6, paper: "constant_velocity_error_m" },
  { key: "steady_stop_error_m", short: "|e| at a stop", label: "max |e| at a stop (steady state)", unit: "µm", k: 1e6, paper: "settled_error_m" },
  { key: "settled_error_m", short: "|e| settled", label: "max |e| once settled after a stop", unit: "µm", k: 1e6 },
  { key: "rms_error_m", short: "RMS e", label: "RMS e", unit: "µm", k: 1e6 },
  { key: "rms_control_v", short: "RMS u", label: "control effort, RMS u", unit: "V", k: 1 },
  { key: "max_control_v", short: "max |u|", label: "max |u| commanded", unit: "V", k: 1 },
  { key: "max_applied_control_v", short: "max |u| applied", label: "max |u| applied (after the amplifier)", unit: "V", k: 1 },
  { key: "saturated_s", short: "u at its limit", label: "time the amplifier limits u", unit: "s", k: 1, alert: true, noRatio: true },
];

const SLOT_TAGS = ["A", "B"];

/** @typedef {import("./types.js").Metrics} Metrics */
/** One slot's column: its tag, name, figures (null: none yet), status and whether it runs open loop. @typedef {{tag: string, name: string, metrics: Metrics | null, status: string, openLoop: boolean}} SlotFigures */

export class MetricsTable {
  /** @param {HTMLElement} table @param {HTMLElement | null} note */
  constructor(table, note) {
    this.table = table;
    this.note = note;
    this.cells = new Map();
    /** @type {HTMLElement[]} */
    this.heads = [];
    const head = el(
      "tr",
      {},
      el("th", { scope: "col", text: "figure" }),
      SLOT_TAGS.map((tag) => {
        const th = el("th", { scope: "col", class: `slot-${tag}`, "data-testid": `metrics-head-${tag}` });
        this.heads.push(th);
        return th;
      }),
      el("th", { scope: "col", class: "ratio", text: "A against B" }),
      el("th", { scope: "col", class: "paper", text: "paper reports" }),
    );
    const body = ROWS.map((row) =>
      el(
        "tr",
        { "data-row": row.key },
        el(
          "th",
          { scope: "row", title: row.label },
          el("span", { class: "long", text: `${row.label} ` }),
          el("span", { class: "short", text: `${row.short} ` }),
          el("span", { class: "unit", text: `[${row.unit}]` }),
        ),
        SLOT_TAGS.map((tag) => {
          const td = el("td", { class: `num slot-${tag}`, "data-testid": `metric-${tag}-${row.key}`, text: DASH });
          this.cells.set(`${tag}:${row.key}`, td);
          return td;
        }),
        (() => {
          const td = el("td", { class: "ratio", "data-testid": `ratio-${row.key}`, text: DASH });
          this.cells.set(`ratio:${row.key}`, td);
          return td;
        })(),
        (() => {
          const td = el("td", { class: "num paper", "data-testid": `metric-paper-${row.key}`, text: DASH });
          this.cells.set(`paper:${row.key}`, td);
          return td;
        })(),
      ),
    );
    this.caption = el("caption", { "data-testid": "metrics-window", text: "over the whole run" });
    table.replaceChildren(this.caption, el("thead", {}, head), el("tbody", {}, body));
  }

  // slots: [{tag, name, metrics | null, status, openLoop}]; reported: the preset's
  // figures or null; window: [t0, t1] the figures cover, or null for the whole run.
  // An open-loop slot (input steps) tracks nothing: its e is the carriage's
  // displacement from the held reference, and the note says so.
  // `lesson`: the window is a lesson's, where its claim is judged, while the plots show
  // its zoom (wider: the event before the window in view).
  /** @param {SlotFigures[]} slots @param {Record<string, number> | null} reported @param {number[] | null} [window] @param {boolean} [lesson] */
  render(slots, reported, window = null, lesson = false) {
    const span = window ? `t = ${window[0].toFixed(3)} s to ${window[1].toFixed(3)} s` : "";
    this.caption.textContent = !window
      ? "over the whole run"
      : lesson
        ? `over the lesson's window ${span}, where its claim is judged`
        : `over the window ${span} (the plots' zoom; Full run for all of it)`;
    this.caption.classList.toggle("windowed", Boolean(window));
    slots.forEach((s, i) => {
      this.heads[i].replaceChildren(
        el("span", { class: "swatch", "aria-hidden": "true" }),
        ` ${s.tag} · ${s.name}`,
        ...(s.status ? [el("span", { class: "status", text: ` ${s.status}` })] : []),
      );
    });
    for (const row of ROWS) {
      const values = slots.map((s) => (s.metrics && isNum(s.metrics[row.key]) ? s.metrics[row.key] * row.k : null));
      slots.forEach((s, i) => {
        const td = this.cells.get(`${s.tag}:${row.key}`);
        td.textContent = fmtFigure(values[i]);
        // The smaller error (or effort) of the two is bold: the comparison at a glance.
        const other = values[1 - i];
        td.classList.toggle("best", isNum(values[i]) && isNum(other) && values[i] < other * 0.999);
        // Time at the limit is never a merit: any of it is flagged, in both slots.
        if (row.alert) td.classList.toggle("alert", isNum(values[i]) && values[i] > 0);
      });
      const bound = reported && row.paper && isNum(reported[row.paper]) ? reported[row.paper] * row.k : null;
      const paper = bound !== null ? `≤ ${+bound.toPrecision(3)}` : DASH;
      this.cells.get(`paper:${row.key}`).textContent = paper;
      // A figure above the paper's bound is marked (the bound holds over any window).
      slots.forEach((s, i) => {
        const td = this.cells.get(`${s.tag}:${row.key}`);
        const miss = bound !== null && isNum(values[i]) && values[i] > bound * (1 + 1e-9); // as `arclab simulate` marks MISSED
        td.classList.toggle("miss", miss);
        if (miss) td.dataset.miss = "1";
        else delete td.dataset.miss;
        td.title = miss ? `above the paper's bound, ${paper} ${row.unit}` : "";
      });
      this.cells.get(`ratio:${row.key}`).textContent = row.noRatio ? DASH : ratioText(values[0], values[1], slots);
    }
    const open = slots.filter((s) => s.openLoop).map((s) => s.tag);
    const openNote = open.length
      ? ` ${open.join(" and ")} ${open.length > 1 ? "run" : "runs"} open loop (input steps): e is the displacement from the held position, not a tracking error.`
      : "";
    this.note.textContent =
      (reported
        ? `Paper (DCARC on the real rig): ${reported.note}. Bold: the smaller of A and B; ✗: above the paper's bound.`
        : "The paper reports no figures for this run. Bold: the smaller of A and B.") + saturatedNote(slots) + openNote;
  }
}

// "A 9.1× smaller", "B 2.0× smaller" or "about equal" (within 5 %).
/** @param {unknown} a @param {unknown} b @param {{tag: string}[]} slots */
export function ratioText(a, b, slots) {
  if (!isNum(a) || !isNum(b) || a < 0 || b < 0) return DASH;
  if (a === 0 && b === 0) return "both 0";
  const [small, big, tag] = a <= b ? [a, b, slots[0].tag] : [b, a, slots[1].tag];
  if (small === 0) return `${tag} is 0`;
  const r = big / small;
  if (r < 1.05) return "about equal";
  return `${tag} ${r < 100 ? r.toPrecision(2) : r.toFixed(0)}× smaller`;
}

// While the amplifier limits u, the error figures measure the amplifier, not the
// controller: the note says so when a slot saturated for long enough to matter (the
// core's threshold, describe().saturation_matters_s; shorter clips are still shaded and
// counted in the table).
/** @param {SlotFigures[]} slots */
function saturatedNote(slots) {
  const matters = description().saturation_matters_s;
  const hit = slots.filter((s) => s.metrics && isNum(s.metrics.saturated_s) && s.metrics.saturated_s >= matters);
  if (!hit.length) return "";
  const parts = hit.map((s) => {
    const from = isNum(s.metrics.first_saturation_s) ? ` from t = ${s.metrics.first_saturation_s.toFixed(3)} s` : "";
    return `${s.tag} for ${s.metrics.saturated_s.toFixed(3)} s${from}`;
  });
  return ` The amplifier limited u for ${(matters * 1e3).toFixed(0)} ms or more (${parts.join("; ")}): shaded on the control and error plots; there the errors say what the amplifier allows, not what the controller can do.`;
}
