// @ts-check
// The model page's lesson (model.html?lesson=mystery-found): a mystery rig, its name
// hidden, loaded at once; the class reads the residual plots and says which effect is
// missing; the student adds the diagnosis's verdict; the claim "adding it explains the
// record down to the noise floor" is then judged on the core's own diagnosis (its
// status and the floor it measured from this record), never on text typed here.
// After each analysis the body carries data-lesson="mystery-found" and, once the
// verdict is in the model, data-lesson-claim="held" or "failed".

import { DIAGNOSIS_STATUS } from "../kinds.js";

export const MODEL_LESSON = {
  id: "mystery-found",
  title: "Model against measurement: a mystery rig found and fixed",
  seed: 7,
  question:
    "The base model (inertia + viscous + Coulomb) fails on this rig. Which physical effect is missing, and where in the residual plots do you see it?",
  lookAt: "The residual against position, velocity and time, and its spectrum over position.",
};

/** @param {string} tag @param {Record<string, string>} [attrs] @param {...(Node | string)} kids */
const el = (tag, attrs = {}, ...kids) => {
  const n = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "text") n.textContent = v;
    else n.setAttribute(k, v);
  }
  n.append(...kids);
  return n;
};

export class ModelLesson {
  // The lesson named in the URL, or null (an unknown id is said on the card).
  /** @param {HTMLElement} card */
  static fromUrl(card) {
    const id = new URLSearchParams(location.search).get("lesson");
    if (id == null) return null;
    return new ModelLesson(card, id);
  }

  /** @param {HTMLElement} card @param {string} id */
  constructor(card, id) {
    this.card = card;
    this.known = id === MODEL_LESSON.id;
    this.firstVerdict = undefined;
    card.hidden = false;
    if (!this.known) {
      card.replaceChildren(el("p", { text: `Unknown lesson "${id.slice(0, 40)}": the model page has "${MODEL_LESSON.id}".` }));
      return;
    }
    document.body.dataset.lesson = MODEL_LESSON.id;
    // Polite live region: a screen reader hears the verdict when an added effect changes it.
    this.verdictNode = el("p", { class: "lesson-verdict pending", "data-testid": "lesson-verdict", role: "status", "aria-live": "polite", text: "Loading the mystery rig…" });
    card.replaceChildren(
      el("div", { class: "lesson-head" }, el("h2", { text: MODEL_LESSON.title })),
      el(
        "div",
        { class: "lesson-body" },
        el(
          "div",
          {},
          el("p", { class: "lesson-question" }, el("strong", { text: "Question: " }), MODEL_LESSON.question),
          el("p", {}, el("strong", { text: "Look at: " }), MODEL_LESSON.lookAt),
        ),
        this.verdictNode,
      ),
    );
  }

  // The mystery the lesson loads: drawn from its seed, so the name stays hidden.
  get mystery() {
    return this.known ? { seed: MODEL_LESSON.seed } : null;
  }

  // After each analysis: `effects` in the model, `d` the core's diagnosis, `baseRms`
  // the base model's held-out RMS, `force` formats a force in the data's unit.
  /**
   * @param {string[]} effects @param {import("./types.js").Diagnosis} d @param {number} baseRms
   * @param {(v: number) => string} force
   */
  update(effects, d, baseRms, force) {
    if (!this.known) return;
    if (!effects.length) {
      this.firstVerdict = d.verdict;
      delete document.body.dataset.lessonClaim;
      this.verdictNode.className = "lesson-verdict pending";
      this.verdictNode.textContent = `The base model leaves a held-out residual of ${force(d.fit.heldout_rms)}, ${d.floor.ratio.toPrecision(3)}× the noise floor measured from this record. Answer the question, then add the effect the diagnosis names and see whether the rest is noise.`;
      return;
    }
    if (this.firstVerdict == null || !effects.includes(this.firstVerdict)) {
      delete document.body.dataset.lessonClaim;
      this.verdictNode.className = "lesson-verdict pending";
      this.verdictNode.textContent = `${effects.join(" + ")} is not the effect the diagnosis named first: add that one and see what is left.`;
      return;
    }
    const held = d.verdict == null && d.status === DIAGNOSIS_STATUS.AT_NOISE_FLOOR;
    document.body.dataset.lessonClaim = held ? "held" : "failed";
    this.verdictNode.className = `lesson-verdict ${held ? "held" : "failed"}`;
    this.verdictNode.replaceChildren(
      el("strong", { text: held ? "Claim held. " : "Claim failed. " }),
      held
        ? `Adding ${this.firstVerdict} explains the record down to its noise floor. `
        : `Adding ${this.firstVerdict} does not explain the record down to its noise floor. `,
      `The held-out residual went from ${force(baseRms)} to ${force(d.fit.heldout_rms)}, ${d.floor.ratio.toPrecision(3)}× the floor (${force(d.floor.force_rms_v)}); `,
      d.verdict == null ? "no other effect of the catalogue is named." : `the diagnosis still names ${d.verdict}.`,
    );
  }
}
