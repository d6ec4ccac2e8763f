// @ts-check
// The figures table: the paper's figures of merit for each slot over the plots' window
// (the whole run, the zoomed window or a lesson's), how many times smaller the smallest
// figure is than the next one (of two slots: than the other's), and what the paper reports for the preset (its numbers
// are bounds read from its figures: "≤ 20 µm"); a figure above that bound is marked.

import { DASH, fmtFigure, isNum, tagList } from "./format.js";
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
    this.tags = "";
    this.caption = el("caption", { "data-testid": "metrics-window", text: "over the whole run" });
    this.build(["A", "B"]);
  }

  // The table's rows and a column per slot (its cells kept by "tag:key"): built again
  // when slot C is turned on or off.
  /** @param {string[]} tags */
  build(tags) {
    this.tags = tags.join();
    this.cells.clear();
    this.heads = [];
    const head = el(
      "tr",
      {},
      el("th", { scope: "col", text: "figure" }),
      tags.map((tag) => {
        const th = el("th", { scope: "col", class: `slot-${tag}`, "data-testid": `metrics-head-${tag}` });
        this.heads.push(th);
        return th;
      }),
      el("th", { scope: "col", class: "ratio", text: tags.length === 2 ? `${tags[0]} against ${tags[1]}` : "smallest against the next" }),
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
        [...tags, "ratio", "paper"].map((tag) => {
          const td = el("td", {
            class: tag === "ratio" ? "ratio" : `num ${tag === "paper" ? "paper" : `slot-${tag}`}`,
            "data-testid": tag === "ratio" ? `ratio-${row.key}` : `metric-${tag}-${row.key}`,
            text: DASH,
          });
          this.cells.set(`${tag}:${row.key}`, td);
          return td;
        }),
      ),
    );
    this.table.classList.toggle("three", tags.length > 2);
    this.table.replaceChildren(this.caption, el("thead", {}, head), el("tbody", {}, body));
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
    const tags = slots.map((s) => s.tag);
    if (tags.join() !== this.tags) this.build(tags);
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
        // The smallest error (or effort) of the slots is bold: the comparison at a glance.
        const others = values.filter((_, k) => k !== i);
        td.classList.toggle("best", isNum(values[i]) && others.every((o) => isNum(o) && values[i] < o * 0.999));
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
      this.cells.get(`ratio:${row.key}`).textContent = row.noRatio ? DASH : ratioText(values, slots);
    }
    const open = slots.filter((s) => s.openLoop).map((s) => s.tag);
    const openNote = open.length
      ? ` ${tagList(open)} ${open.length > 1 ? "run" : "runs"} open loop (input steps): e is the displacement from the held position, not a tracking error.`
      : "";
    const bold = `Bold: the ${tags.length === 2 ? "smaller" : "smallest"} of ${tagList(tags)}`;
    this.note.textContent =
      (reported
        ? `Paper (DCARC on the real rig): ${reported.note}. ${bold}; ✗: above the paper's bound.`
        : `The paper reports no figures for this run. ${bold}.`) + saturatedNote(slots) + openNote;
  }
}

// The smallest figure against the next one: of two slots "A 9.1× smaller", "B 2.0×
// smaller" or "about equal" (within 5 %); of three, the next one is named ("C 2.0×
// smaller than A", "C and A about equal", "all about equal" within 5 %). A dash when a slot has no figure.
/** @param {unknown[]} values one per slot @param {{tag: string}[]} slots */
export function ratioText(values, slots) {
  if (!values.every((v) => isNum(v) && v >= 0)) return DASH;
  const nums = /** @type {number[]} */ (values);
  const [k0, k1] = nums.map((_, k) => k).sort((p, q) => nums[p] - nums[q]);
  const [small, big, tag] = [nums[k0], nums[k1], slots[k0].tag];
  const than = nums.length > 2 ? slots[k1].tag : "";
  if (small === 0 && big === 0) return than ? `${tag} and ${than} both 0` : "both 0";
  if (small === 0) return `${tag} is 0`;
  if (than && Math.max(...nums) / small < 1.05) return "all about equal";
  const r = big / small;
  if (r < 1.05) return than ? `${tag} and ${than} about equal` : "about equal";
  return `${tag} ${r < 100 ? r.toPrecision(2) : r.toFixed(0)}× smaller${than ? ` than ${than}` : ""}`;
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
