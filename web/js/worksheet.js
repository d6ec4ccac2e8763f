// @ts-check
// The printable worksheet, made from the core's lessons (lessonsJson): one section per
// lesson with its setup in words (the core's `setup`), what to look at, the question and
// the prediction's choices with a box to tick, room for a number and a reason.
//
// The answer sheet (worksheet.html?sheet=answers, its own link on the lab page, never on
// the student sheet) runs every lesson and its counterfactual in a worker (the core's
// lessonSummary, as `arclab lesson --summary`) and shows, per lesson, the choice the
// runs bear out, the claim and its verdict, the figures with and without the mechanism,
// and the Why. The student sheet does not compute the summary at all: no claim, no Why
// and no figure is in its page. Print style: worksheet.css (@media print).

import init, { lessonsJson } from "../pkg/arclab.js";
import { el } from "./controls.js";
import { summaryInWorker } from "./summary.js";

/** @typedef {import("./types.js").Lesson} Lesson */
/** @typedef {import("./summary.js").LessonSummary} LessonSummary */
/** @typedef {import("./summary.js").SummaryRow} SummaryRow */

/** µm with 3 decimals, as the lab's summary and the CLI print them. @param {number | null} m */
const um = (m) => (m === null ? "–" : `${(m * 1e6).toFixed(3)} µm`);
/** A ratio with 2 decimals (1 from 10 up). @param {number | null} r */
const times = (r) => (r === null ? "–" : !Number.isFinite(r) ? "∞" : r >= 10 ? `${r.toFixed(1)}x` : `${r.toFixed(2)}x`);

/** @param {string} text */
function status(text) {
  /** @type {HTMLElement} */ (document.getElementById("sheet-status")).textContent = text;
}

/** The setup in words (the core's). @param {Lesson} l */
function setupList(l) {
  const s = l.setup;
  const [a, b] = s.slots;
  /** @type {[string, string][]} */
  const rows = [
    ["Reference", s.reference],
    ["Sensor", s.sensor],
    ["Rig", s.rig.length ? s.rig.join("; ") : "the paper's stage, unchanged"],
    ["Slot A", a],
    ["Slot B", b],
  ];
  if (l.window_s) rows.push(["Judged", `between t = ${l.window_s[0]} s and ${l.window_s[1]} s`]);
  return el("dl", { class: "setup" }, rows.flatMap(([k, v]) => [el("dt", { text: k }), el("dd", { text: v })]));
}

/** Lines to write on. @param {number} n @param {string} label */
function lines(n, label) {
  return el("div", { class: "write", "aria-hidden": "true", "data-label": label }, Array.from({ length: n }, () => el("div", { class: "line" })));
}

/** One lesson's section of the student sheet. @param {Lesson} l @param {number} k */
function studentSection(l, k) {
  const [la, lb] = l.slots.map((s) => s.label);
  return el(
    "section",
    { class: "sheet-lesson", "data-testid": `sheet-lesson-${l.id}`, "aria-labelledby": `q-${l.id}` },
    el("h2", { id: `q-${l.id}`, text: `${k + 1}. ${l.title}` }),
    setupList(l),
    el("p", { class: "look" }, el("strong", { text: "Look at: " }), l.look_at),
    el("p", { class: "question", "data-testid": "sheet-question" }, el("strong", { text: "Question: " }), l.question),
    el("p", { class: "predict-q", "data-testid": "sheet-predict" }, el("strong", { text: "Predict: " }), l.prediction.question, " Tick one."),
    el(
      "ul",
      { class: "choices" },
      l.prediction.choices.map((c) =>
        el("li", { "data-testid": "sheet-choice", "data-choice": c.id }, el("span", { class: "box", "aria-hidden": "true" }), el("span", { text: c.text })),
      ),
    ),
    el(
      "p",
      { class: "numbers" },
      `Your numbers, ${l.setup.figure}: A (`, la, ") ", el("span", { class: "blank", "aria-hidden": "true" }), " µm, B (", lb, ") ",
      el("span", { class: "blank", "aria-hidden": "true" }), " µm",
    ),
    el("p", { class: "reason-label", text: "Your reason:" }),
    lines(3, "lines to write your reason on"),
  );
}

/** One lesson's section of the answer sheet. @param {Lesson} l @param {number} k @param {SummaryRow | undefined} r */
function answerSection(l, k, r) {
  const head = el("h2", { id: `a-${l.id}`, text: `${k + 1}. ${l.title}` });
  const section = el("section", { class: "sheet-lesson", "data-testid": `answer-lesson-${l.id}`, "aria-labelledby": `a-${l.id}` }, head);
  if (!r) {
    section.append(el("p", { text: "This lesson is missing from the core's summary." }));
    return section;
  }
  const choices = l.prediction.choices;
  const right = choices.findIndex((c) => c.id === r.outcome);
  const [wa, wb] = r.without_labels;
  const cell = (/** @type {string} */ testid, /** @type {string} */ text) => el("td", { "data-testid": testid, text });
  section.append(
    el(
      "p",
      { class: "outcome", "data-testid": "answer-outcome" },
      el("strong", { text: "The runs bear out: " }),
      right >= 0 ? `choice ${right + 1}, “${choices[right].text}”` : "none of the choices (a run lacks the figure)",
    ),
    el("p", { class: "claim", "data-testid": "answer-claim" }, el("strong", { text: r.held ? "Claim held: " : "Claim failed: " }), r.claim),
    el(
      "table",
      { class: "answer-figures" },
      el("caption", { text: `${r.figure}${l.window_s ? `, between t = ${l.window_s[0]} s and ${l.window_s[1]} s` : ""}` }),
      el("thead", {}, el("tr", {}, ["Run", "A", "B", "B / A"].map((t) => el("th", { scope: "col", text: t })))),
      el(
        "tbody",
        {},
        el(
          "tr",
          {},
          el("th", { scope: "row", text: "The lesson's setup" }),
          cell(`answer-${l.id}-a`, `${r.a}: ${um(r.a_m)}`),
          cell(`answer-${l.id}-b`, `${r.b}: ${um(r.b_m)}`),
          cell(`answer-${l.id}-ratio`, times(r.ratio)),
        ),
        el(
          "tr",
          {},
          el("th", { scope: "row", text: r.without.charAt(0).toUpperCase() + r.without.slice(1) }),
          cell(`answer-${l.id}-a-without`, `${wa}: ${um(r.a_without_m)}`),
          cell(`answer-${l.id}-b-without`, `${wb}: ${um(r.b_without_m)}`),
          cell(`answer-${l.id}-ratio-without`, times(r.ratio_without)),
        ),
      ),
    ),
    el("p", { class: "counterfactual", "data-testid": "answer-counterfactual" }, el("strong", { text: `Without the mechanism (${l.counterfactual.mechanism}): ` }), r.counterfactual),
    el("p", { class: "why", "data-testid": "answer-why" }, el("strong", { text: "Why: " }), l.why),
  );
  return section;
}

/** @param {Lesson[]} lessons */
function studentSheet(lessons) {
  document.title = "ARC Lab: worksheet";
  return [
    el(
      "div",
      { class: "sheet-head" },
      el("h1", { text: "ARC Lab worksheet: predict, then run" }),
      el("p", { class: "name" }, "Name ", el("span", { class: "blank wide", "aria-hidden": "true" }), " Date ", el("span", { class: "blank", "aria-hidden": "true" })),
      el("p", {
        class: "intro",
        text: `${lessons.length} lessons of the lab, each on one simulated linear-motor stage with two controllers (slot A and slot B) tracking the same reference. Before each run: tick the choice you expect, write the figure you expect for each slot and why. Then run the lesson in the lab (index.html?lesson=ID) and compare.`,
      }),
    ),
    ...lessons.map((l, k) => studentSection(l, k)),
  ];
}

/** @param {Lesson[]} lessons @param {LessonSummary} s */
function answerSheet(lessons, s) {
  document.title = "ARC Lab: worksheet, answer sheet";
  const byId = new Map(s.rows.map((r) => [r.id, r]));
  return [
    el(
      "div",
      { class: "sheet-head" },
      el("h1", { text: "ARC Lab worksheet: answer sheet" }),
      el(
        "p",
        { class: "intro" },
        "Every figure below is computed by the lab's core on this page, from the lessons' own runs and from each run again without the lesson's mechanism (the same figures as ",
        el("code", { text: "arclab lesson --summary --csv" }),
        "), in µm over each lesson's window.",
      ),
      el("ul", { class: "summary-lines", "data-testid": "answer-summary-lines" }, s.lines.map((t) => el("li", { text: t }))),
    ),
    ...lessons.map((l, k) => answerSection(l, k, byId.get(l.id))),
  ];
}

async function main() {
  const answers = new URLSearchParams(location.search).get("sheet") === "answers";
  document.body.dataset.sheet = answers ? "answers" : "student";
  /** @type {HTMLButtonElement} */ (document.getElementById("sheet-print")).addEventListener("click", () => window.print());
  const root = /** @type {HTMLElement} */ (document.getElementById("sheet"));
  try {
    await init();
    /** @type {Lesson[]} */
    const lessons = JSON.parse(lessonsJson());
    if (!answers) {
      root.replaceChildren(...studentSheet(lessons));
      status(`${lessons.length} lessons; the answers are on a separate sheet.`);
    } else {
      status(`Running ${lessons.length} lessons, each again without its mechanism…`);
      const s = await summaryInWorker();
      root.replaceChildren(...answerSheet(lessons, s));
      status(`${lessons.length} lessons run.`);
    }
    document.body.dataset.done = "1";
  } catch (err) {
    const text = `The worksheet could not be made: ${err instanceof Error ? err.message : String(err)}. Build the page with \`bash scripts/build-web.sh\`, serve web/ over http and reload.`;
    root.replaceChildren(el("p", { class: "error", role: "alert", text }));
    status("stopped");
    document.body.dataset.failed = "1";
  }
}

await main();
