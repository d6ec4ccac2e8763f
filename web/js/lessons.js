// @ts-check
// Lessons: a list of buttons in the controls, and the card of the lesson in use above
// the plots (what to look at, the question for the class before Play, and after the
// run the claim with its verdict and the explanation). The lessons, their setups and
// the verdicts come from the core (lessonsJson, lessonVerdict): this file never
// writes a number about a run.

import { el } from "./controls.js";

export class LessonsView {
  // panel: the list's container; card: the lesson card; onPick(lesson): apply and run.
  /**
   * @param {HTMLElement} panel @param {HTMLElement} card
   * @param {import("./types.js").Lesson[]} lessons the core's (lessonsJson)
   * @param {(lesson: import("./types.js").Lesson) => void} onPick
   */
  constructor(panel, card, lessons, onPick) {
    this.panel = panel;
    this.card = card;
    this.lessons = lessons;
    this.onPick = onPick;
    this.current = null;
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
      el("p", { class: "note", text: "Each sets up both slots, the rig and the zoom, asks a question, and after the run checks its claim on the figures." }),
      el("ol", { class: "lesson-list" }, items),
      el("a", { href: "model.html?lesson=mystery-found", class: "lesson-model-link", "data-testid": "lesson-mystery-found", text: "Then: model against measurement, a mystery rig found and fixed →" }),
    );
  }

  // A lesson was applied: show its card with the question; the verdict comes later.
  /** @param {import("./types.js").Lesson} lesson */
  show(lesson) {
    this.current = lesson;
    for (const b of /** @type {NodeListOf<HTMLElement>} */ (this.panel.querySelectorAll(".lesson-btn"))) {
      b.classList.toggle("active", b.dataset.testid === `lesson-${lesson.id}`);
    }
    delete document.body.dataset.lessonClaim;
    document.body.dataset.lesson = lesson.id;
    const [a, b] = lesson.slots.map((s) => s.label);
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
        el("p", { class: "lesson-verdict pending", "data-testid": "lesson-verdict", text: "The run decides: press Play, or wait for the run to finish." }),
      ),
    );
  }

  // The run finished: the claim with its verdict and the explanation, from the core;
  // returns what the live region says ("Lesson …: Claim held. …").
  /** @param {import("./types.js").Verdict} v @returns {string} */
  verdict(v) {
    if (!this.current) return "";
    document.body.dataset.lessonClaim = v.held ? "held" : "failed";
    const node = this.card.querySelector(".lesson-verdict");
    node.className = `lesson-verdict ${v.held ? "held" : "failed"}`;
    // The why folds away on a projector (the error plot and the figures need the
    // screen); the class opens it when the question has been answered.
    const why = el("details", { class: "lesson-why" }, el("summary", { text: "Why" }), v.explanation);
    why.open = !document.documentElement.classList.contains("projector");
    node.replaceChildren(el("strong", { text: v.held ? "Claim held. " : "Claim failed. " }), v.claim, why);
    return `Lesson “${this.current.title}”: ${v.held ? "Claim held." : "Claim failed."} ${v.claim}`;
  }

  close() {
    this.current = null;
    this.card.hidden = true;
    delete document.body.dataset.lesson;
    delete document.body.dataset.lessonClaim;
    for (const b of this.panel.querySelectorAll(".lesson-btn")) b.classList.remove("active");
    const url = new URL(location.href);
    url.searchParams.delete("lesson");
    history.replaceState(null, "", url);
  }
}
