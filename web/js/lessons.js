// @ts-check
// Lessons: a list of buttons in the controls, and the card of the lesson in use above
// the plots. A lesson opens armed (body[data-lesson-state="armed"]): the card shows what
// to look at and the question, and asks the class to predict, with choices the core
// makes from the lesson's own claim (lessonsJson: `prediction`); nothing runs until
// Play. During the run ("running") the prediction is locked; after it ("revealed") the
// card shows the claim with its verdict, whether the prediction was right (the core's
// lessonOutcome on the two runs) and the explanation, folded until asked for. In an
// exercise that hides the figures the verdict quotes them, so it is held back
// ("withheld") until the student asks for it. The lessons, their setups, the choices
// and the verdicts come from the core (lessonsJson, lessonVerdict, lessonOutcome): this
// file never writes a number about a run.

import { el } from "./controls.js";
import { SummaryView } from "./summary.js";

/** @typedef {import("./types.js").Lesson} Lesson */
/** @typedef {import("./types.js").Verdict} Verdict */
/** @typedef {"armed" | "running" | "revealed" | "withheld"} LessonState */
/** `lessonCounterfactual` (crate::teach::lessons::CounterfactualVerdict). @typedef {{held: boolean, ratio: number | null, text: string}} Counterfactual */

export class LessonsView {
  // panel: the list's container; card: the lesson card; onPick(lesson): apply it (armed).
  /**
   * @param {HTMLElement} panel @param {HTMLElement} card
   * @param {Lesson[]} lessons the core's (lessonsJson)
   * @param {(lesson: Lesson) => void} onPick
   * @param {(() => Promise<import("./summary.js").LessonSummary>) | null} [summarise] the core's
   *   summary across every lesson (lessonSummary); without it, no summary button
   * @param {((id: string) => Counterfactual) | null} [counterfactual] the core's rerun of a
   *   lesson's own setup without its mechanism (lessonCounterfactual), shown in the Why
   */
  constructor(panel, card, lessons, onPick, summarise = null, counterfactual = null) {
    this.counterfactual = counterfactual;
    this.panel = panel;
    this.card = card;
    this.lessons = lessons;
    this.onPick = onPick;
    /** @type {SummaryView | null} the summary across every lesson, above the lesson card */
    this.summary = null;
    if (summarise) {
      const host = el("section", { id: "lesson-summary", class: "lesson-card lesson-summary", "data-testid": "lesson-summary", "aria-label": "summary across all lessons" });
      host.hidden = true;
      this.card.before(host);
      this.summary = new SummaryView(host, summarise);
    }
    /** @type {Lesson | null} */
    this.current = null;
    /** @type {LessonState | null} */
    this.state = null;
    /** @type {string | null} the class's prediction: a choice id of the lesson's prediction */
    this.predicted = null;
    /** the verdict quotes figures an exercise hides: held back until asked for */
    this.withhold = false;
    /** @type {{verdict: Verdict, outcome: string | null} | null} the last run's, kept while withheld */
    this.pending = null;
    this.renderList();
  }

  /** @param {string} id */
  byId(id) {
    return this.lessons.find((l) => l.id === id) ?? null;
  }

  renderList() {
    const items = this.lessons.map((l, k) =>
      el(
        "li",
        {},
        el("button", {
          type: "button",
          class: "lesson-btn",
          "data-testid": `lesson-${l.id}`,
          text: `${k + 1}. ${l.title}`,
          title: l.question,
          onclick: () => this.onPick(l),
        }),
      ),
    );
    this.panel.replaceChildren(
      el("h2", { text: "Lessons" }),
      el("p", {
        class: "note",
        text: "Each sets up both slots, the rig and the zoom, asks the class to predict, and runs on Play; after the run it checks its claim on the figures. Keys: N / P next / previous lesson.",
      }),
      el("ol", { class: "lesson-list" }, items),
      this.summary
        ? el("button", { type: "button", class: "small lesson-summary-open", "data-testid": "lesson-summary-open", text: "Summary across all lessons: who wins where", onclick: () => this.summary?.open() })
        : null,
      el(
        "p",
        { class: "lesson-sheets" },
        "To print: ",
        el("a", { href: "worksheet.html", "data-testid": "lesson-worksheet", text: "the worksheet (questions, room to predict)" }),
        " · ",
        el("a", { href: "worksheet.html?sheet=answers", "data-testid": "lesson-answer-sheet", text: "its answer sheet (for the lecturer)" }),
      ),
      el("a", { href: "model.html?lesson=mystery-found", class: "lesson-model-link", "data-testid": "lesson-mystery-found", text: "Then: model against measurement, a mystery rig found and fixed →" }),
    );
  }

  /** @param {LessonState | null} s */
  setState(s) {
    this.state = s;
    if (s) document.body.dataset.lessonState = s;
    else delete document.body.dataset.lessonState;
  }

  /** @returns {HTMLElement} */
  get verdictNode() {
    return /** @type {HTMLElement} */ (this.card.querySelector(".lesson-verdict"));
  }

  // A lesson was applied: its card, armed, with the question and the choices to predict.
  /** @param {Lesson} lesson */
  show(lesson) {
    this.current = lesson;
    this.predicted = null;
    this.pending = null;
    for (const b of /** @type {NodeListOf<HTMLElement>} */ (this.panel.querySelectorAll(".lesson-btn"))) {
      b.classList.toggle("active", b.dataset.testid === `lesson-${lesson.id}`);
    }
    delete document.body.dataset.lessonClaim;
    delete document.body.dataset.lessonPrediction;
    document.body.dataset.lesson = lesson.id;
    const [a, b] = lesson.slots.map((s) => s.label);
    const p = lesson.prediction;
    const choices = p.choices.map((c, k) =>
      el(
        "label",
        { class: "lesson-choice" },
        el("input", {
          type: "radio",
          name: "lesson-prediction",
          value: c.id,
          "data-testid": `predict-${c.id}`,
          onchange: () => this.choose(c.id),
        }),
        ` ${k + 1}. ${c.text}`,
      ),
    );
    this.card.hidden = false;
    this.card.replaceChildren(
      el(
        "div",
        { class: "lesson-head" },
        el("h2", { text: lesson.title }),
        el("span", { class: "lesson-slots", text: `A: ${a} · B: ${b}` }),
        el("button", { type: "button", class: "small", text: "Close lesson", onclick: () => this.close() }),
      ),
      el(
        "div",
        { class: "lesson-body" },
        el(
          "div",
          { class: "lesson-ask" },
          el("p", { class: "lesson-question" }, el("strong", { text: "Question: " }), lesson.question),
          el("p", {}, el("strong", { text: "Look at: " }), lesson.look_at),
        ),
        el(
          "div",
          { class: "lesson-side" },
          el(
            "fieldset",
            { class: "lesson-predict", "data-testid": "lesson-predict" },
            el("legend", { text: `Predict first: ${p.question}` }),
            choices,
          ),
          el("p", { class: "lesson-verdict pending", "data-testid": "lesson-verdict" }),
        ),
      ),
    );
    this.setState("armed");
    this.say("Predict (keys 1–" + p.choices.length + "), then press Play (Space): the run starts only then, and the verdict shows when it ends.");
  }

  // The pending line under the choices (no verdict in it).
  /** @param {string} text */
  say(text) {
    const node = this.verdictNode;
    node.className = "lesson-verdict pending";
    node.replaceChildren(text);
  }

  // The class's prediction, by its id (a radio, or the keys 1-4); locked once the run starts.
  /** @param {string} id */
  choose(id) {
    if (!this.current || this.state !== "armed") return;
    if (!this.current.prediction.choices.some((c) => c.id === id)) return;
    this.predicted = id;
    document.body.dataset.lessonPrediction = id;
    const radio = /** @type {HTMLInputElement | null} */ (this.card.querySelector(`input[value="${id}"]`));
    if (radio) radio.checked = true;
  }

  // The k-th choice (keys 1-4), 0-based.
  /** @param {number} k */
  chooseNth(k) {
    const c = this.current?.prediction.choices[k];
    if (c) this.choose(c.id);
  }

  // A run starts (Play, Step, a replay): the prediction is locked and the verdict waits.
  started() {
    if (!this.current) return;
    if (this.state === "running") return;
    for (const r of /** @type {NodeListOf<HTMLInputElement>} */ (this.card.querySelectorAll(".lesson-predict input"))) r.disabled = true;
    this.card.querySelector(".lesson-predict")?.classList.add("locked");
    this.pending = null;
    delete document.body.dataset.lessonClaim;
    this.setState("running");
    this.say(this.predicted ? "Running: the prediction is locked; the verdict shows when the run ends." : "Running, with no prediction recorded: the verdict shows when the run ends.");
  }

  // The run was rebuilt at t = 0: armed stays armed until Play; a judged lesson waits
  // for this new run's verdict.
  /** @param {boolean} play */
  restarted(play) {
    if (!this.current) return;
    if (this.state === "armed" && !play) return;
    this.started();
  }

  // The run finished: the claim with its verdict, the prediction judged and the
  // explanation (folded), from the core; returns what the live region says ("" while
  // withheld).
  /** @param {Verdict} v @param {string | null} outcome the choice the runs bear out @returns {string} */
  verdict(v, outcome) {
    if (!this.current) return "";
    this.pending = { verdict: v, outcome };
    if (this.withhold) {
      this.setState("withheld");
      const node = this.verdictNode;
      node.className = "lesson-verdict pending";
      node.replaceChildren(
        "The run has ended. In this exercise the figures are hidden, and the lesson's verdict quotes them: it is held back until you ask for it. ",
        el("button", { type: "button", class: "small", "data-testid": "lesson-unwithhold", text: "Show the lesson's verdict", onclick: () => this.unwithhold() }),
      );
      return "The run has ended; the lesson's verdict is held back in this exercise.";
    }
    return this.render(v, outcome);
  }

  // The student asked for the verdict an exercise held back.
  unwithhold() {
    if (!this.pending) return;
    this.withhold = false;
    this.render(this.pending.verdict, this.pending.outcome);
  }

  /** @param {Verdict} v @param {string | null} outcome @returns {string} */
  render(v, outcome) {
    const lesson = /** @type {Lesson} */ (this.current);
    document.body.dataset.lessonClaim = v.held ? "held" : "failed";
    const node = this.verdictNode;
    node.className = `lesson-verdict ${v.held ? "held" : "failed"}`;
    const text = (/** @type {string | null} */ id) => lesson.prediction.choices.find((c) => c.id === id)?.text ?? id;
    let judged = "";
    if (outcome === null) {
      judged = this.predicted ? `Your prediction, “${text(this.predicted)}”, cannot be judged: the runs lack the figure.` : "";
      delete document.body.dataset.predictionRight;
    } else if (this.predicted) {
      const right = this.predicted === outcome;
      document.body.dataset.predictionRight = right ? "yes" : "no";
      judged = right ? `Your prediction, “${text(this.predicted)}”, was right.` : `Your prediction, “${text(this.predicted)}”, was wrong: the run gave “${text(outcome)}”.`;
    } else {
      delete document.body.dataset.predictionRight;
      judged = `No prediction was recorded; the run gave “${text(outcome)}”.`;
    }
    const why = el("details", { class: "lesson-why" }, el("summary", { text: "Why (W)" }), v.explanation);
    why.open = false; // the class answers first; the lecturer opens it (click, Enter or W)
    // The counterfactual (the lesson's own setup rerun without its mechanism) is run by
    // the core the first time the Why opens: two more runs, not spent before they are asked for.
    const ask = this.counterfactual;
    if (ask) {
      const id = lesson.id;
      why.addEventListener("toggle", () => {
        if (!why.open || why.querySelector(".lesson-counterfactual")) return;
        let text = "";
        let held = false;
        try {
          const cf = ask(id);
          held = cf.held;
          text = `The lesson's own setup rerun by the core without its mechanism (${lesson.counterfactual.mechanism}): ${cf.text}`;
        } catch (e) {
          text = `The run without the lesson's mechanism failed: ${e instanceof Error ? e.message : String(e)}`;
        }
        why.append(el("p", { class: `lesson-counterfactual ${held ? "held" : "failed"}`, "data-testid": "lesson-counterfactual", text }));
      });
    }
    node.replaceChildren(
      el("strong", { text: v.held ? "Claim held. " : "Claim failed. " }),
      v.claim,
      judged ? el("p", { class: "lesson-judged", "data-testid": "lesson-judged", text: judged }) : null,
      why,
    );
    this.setState("revealed");
    return `Lesson “${lesson.title}”: ${v.held ? "Claim held." : "Claim failed."} ${v.claim} ${judged}`.trim();
  }

  // The presenter's reveal (W): opens or folds the Why once the run has been judged;
  // returns what happened, for the live region.
  toggleWhy() {
    const why = /** @type {HTMLDetailsElement | null} */ (this.card.querySelector(".lesson-why"));
    if (!this.current) return "";
    if (this.state !== "revealed" || !why) return "The Why shows after the run: press Play first.";
    why.open = !why.open;
    return why.open ? "Why: shown." : "Why: folded.";
  }

  close() {
    this.current = null;
    this.predicted = null;
    this.pending = null;
    this.card.hidden = true;
    this.setState(null);
    delete document.body.dataset.lesson;
    delete document.body.dataset.lessonClaim;
    delete document.body.dataset.lessonPrediction;
    delete document.body.dataset.predictionRight;
    for (const b of this.panel.querySelectorAll(".lesson-btn")) b.classList.remove("active");
    const url = new URL(location.href);
    url.searchParams.delete("lesson");
    history.replaceState(null, "", url);
  }
}
