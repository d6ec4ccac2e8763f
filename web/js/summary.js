// @ts-check
// The summary across every lesson: the core runs each lesson and its counterfactual
// (the same runs with the lesson's mechanism removed) and sums them up
// (`lessonSummary`, as `arclab lesson --summary`): who wins which lesson and by how much,
// which are even, and whether every claim held and every gap closed (or opened) as its
// lesson says. This view shows the core's rows and sentences, downloads the core's CSV
// and prints the table alone (body[data-print="summary"], style.css @media print); it
// writes no number of its own, only the core's, formatted.

import { el } from "./controls.js";

/**
 * One lesson's row (crate::teach::summary::Row; lengths in metres).
 * @typedef {object} SummaryRow
 * @property {string} id
 * @property {string} title
 * @property {string} figure
 * @property {string} a
 * @property {string} b
 * @property {number | null} a_m
 * @property {number | null} b_m
 * @property {number | null} ratio
 * @property {string | null} winner
 * @property {number | null} advantage
 * @property {boolean} held
 * @property {string} claim
 * @property {string | null} outcome the prediction choice the runs bear out (crate::teach::predict::outcome)
 * @property {string} without
 * @property {[string, string]} without_labels
 * @property {number | null} a_without_m
 * @property {number | null} b_without_m
 * @property {number | null} ratio_without
 * @property {boolean} counterfactual_held
 * @property {string} counterfactual
 */

/**
 * `lessonSummary` (crate::teach::summary::Summary, with its lines and CSV).
 * @typedef {{rows: SummaryRow[], tallies: {label: string, lessons: string[], advantage_range: [number, number]}[], even: string[], lines: string[], csv: string, even_within: number}} LessonSummary
 */

/** µm with 3 decimals, as the CLI's summary prints them. @param {number | null} m */
const um = (m) => (m === null ? "–" : (m * 1e6).toFixed(3));
/** A ratio, "9.09x". @param {number | null} r */
const times = (r) => (r === null ? "–" : !Number.isFinite(r) ? "∞" : r >= 10 ? `${r.toFixed(1)}x` : `${r.toFixed(2)}x`);

/** @param {string} text @param {string} name */
function download(text, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type: "text/csv" }));
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

export class SummaryView {
  /**
   * @param {HTMLElement} host where the summary shows (created hidden)
   * @param {() => Promise<LessonSummary>} compute the core's summary (runs every lesson: seconds, in a worker)
   */
  constructor(host, compute) {
    this.host = host;
    this.compute = compute;
    /** @type {LessonSummary | null} */
    this.summary = null;
  }

  // Shows the summary, computing it first (once per page: the lessons do not change).
  open() {
    this.host.hidden = false;
    if (this.summary) {
      this.render(this.summary);
      return;
    }
    this.host.dataset.state = "computing";
    this.host.replaceChildren(el("h2", { text: "Summary across all lessons" }), el("p", { class: "note", text: "Running every lesson, and each again without its mechanism…" }));
    // The core runs the lessons in a worker: the page keeps answering meanwhile.
    this.compute().then(
      (s) => {
        this.summary = s;
        if (!this.host.hidden) this.render(s);
      },
      (e) => {
        this.host.dataset.state = "error";
        this.host.replaceChildren(el("h2", { text: "Summary across all lessons" }), el("p", { class: "note", text: `The summary could not be computed: ${e instanceof Error ? e.message : String(e)}` }));
      },
    );
  }

  close() {
    this.host.hidden = true;
  }

  /** @param {LessonSummary} s */
  render(s) {
    const head = el(
      "tr",
      {},
      ["Lesson", "Figure", "A", "B", "Winner", "Claim", "Without the mechanism", "A", "B", "Gap"].map((t) => el("th", { scope: "col", text: t })),
    );
    const rows = s.rows.map((r) =>
      el(
        "tr",
        { "data-lesson": r.id },
        el("th", { scope: "row" }, el("a", { href: `?lesson=${r.id}`, text: r.title })),
        el("td", { text: r.figure }),
        el("td", { text: `${r.a}: ${um(r.a_m)} µm` }),
        el("td", { text: `${r.b}: ${um(r.b_m)} µm` }),
        el("td", { class: "winner", text: r.winner ? `${r.winner}, ${times(r.advantage)}` : `even (${times(r.advantage)})` }),
        el("td", { class: r.held ? "held" : "failed", text: r.held ? "held" : "failed" }),
        el("td", { text: r.without }),
        el("td", { text: `${r.without_labels[0]}: ${um(r.a_without_m)} µm` }),
        el("td", { text: `${r.without_labels[1]}: ${um(r.b_without_m)} µm` }),
        el("td", { class: r.counterfactual_held ? "held" : "failed", title: r.counterfactual, text: `${times(r.ratio_without)}, ${r.counterfactual_held ? "held" : "failed"}` }),
      ),
    );
    this.host.dataset.state = "done";
    this.host.replaceChildren(
      el(
        "div",
        { class: "summary-head" },
        el("h2", { text: "Summary across all lessons" }),
        el("button", { type: "button", class: "small", "data-testid": "lesson-summary-csv", text: "Download CSV", onclick: () => download(s.csv, "arclab-lesson-summary.csv") }),
        el("button", { type: "button", class: "small", "data-testid": "lesson-summary-print", text: "Print", onclick: () => this.print() }),
        el("button", { type: "button", class: "small", text: "Close", onclick: () => this.close() }),
      ),
      el("ul", { class: "summary-lines", "data-testid": "lesson-summary-lines" }, s.lines.map((l) => el("li", { text: l }))),
      el(
        "div",
        { class: "summary-scroll" },
        el("table", { class: "summary-table", "data-testid": "lesson-summary-table" }, el("thead", {}, head), el("tbody", {}, rows)),
      ),
      el("p", { class: "note", text: `Figures in µm over each lesson's window; “Winner” is the slot whose figure is smaller by the factor shown (closer than ${s.even_within}x, the lesson is even). “Without the mechanism” reruns both slots with the lesson's mechanism removed; the gap is B / A there. The same table: arclab lesson --summary --csv.` }),
    );
  }

  // Prints the summary alone (style.css @media print hides the rest while this is set).
  print() {
    document.body.dataset.print = "summary";
    const done = () => {
      delete document.body.dataset.print;
      window.removeEventListener("afterprint", done);
    };
    window.addEventListener("afterprint", done);
    window.print();
  }
}

/**
 * The core's summary (`lessonSummary`) computed in a module worker (summary-worker.js),
 * so the 44 runs do not freeze the page.
 * @returns {Promise<LessonSummary>}
 */
export function summaryInWorker() {
  return new Promise((resolve, reject) => {
    const w = new Worker(new URL("./summary-worker.js", import.meta.url), { type: "module" });
    w.onmessage = (e) => {
      w.terminate();
      if (e.data?.ok) resolve(e.data.result);
      else reject(new Error(e.data?.error ?? "the summary's worker failed"));
    };
    w.onerror = (e) => {
      w.terminate();
      reject(new Error(e.message || "the summary's worker could not start"));
    };
    w.postMessage({});
  });
}
