// @ts-check
// Exercises to hand out. A lecturer sets the page up (or opens a lesson), then builds a
// link in "Make an exercise": which panels the students do not see (the rig panel
// hidden while they tune gains, so a payload change in the rig is theirs to detect)
// and which they see but cannot change, a question and its answer. The link opens the
// same setup (the state in the hash, as Copy link does; the lesson in ?lesson=) with
// the exercise in ?x=, a compressed JSON token. The students' link carries no answer
// and what it hides only sealed (sealHidden): the lecturer's own link (made beside it)
// carries both, to reveal in class. What a
// locked or hidden part holds stays fixed whatever control tries to change it
// (exerciseGuard, in the store), and the lessons stay closed while any part a lesson
// would replace is held (lessonsBlocked).

import { el } from "./controls.js";
import { SLOTS, clone, decodeState, encodeState, sealValue, unsealValue } from "./state.js";

// The parts an exercise can hide or lock: [key, what the lecturer reads, element id]. A
// slot is one part ("slot-A", "slot-B", "slot-C"); slot C's holds whether it is on too.
/** @type {[string, string, string][]} */
export const PARTS = [
  ["trajectory", "Trajectory", "trajectory-panel"],
  ...SLOTS.map((tag) => /** @type {[string, string, string]} */ ([`slot-${tag}`, `Slot ${tag}`, `slot-${tag}`])),
  ["rig", "Rig and sensor", "rig-panel"],
  ["lessons", "Lessons list", "lessons-panel"],
  ["figures", "Figures table", "figures"],
];
const KEYS = new Set(PARTS.map(([k]) => k));
const MAX_TEXT = 2000;
const VERSION = 1;

/** An exercise: the parts hidden and locked, the question and its answer. @typedef {{v: number, hide: string[], lock: string[], question: string, answer: string}} Exercise */

/** @param {unknown} v */
const text = (v) => (typeof v === "string" ? v.slice(0, MAX_TEXT) : "");

// Checks what a link carried: an object with known parts and strings, else throws
// naming what is wrong (a hand-edited or truncated link).
/** @param {any} raw what a link carried @returns {Exercise} */
export function normalizeExercise(raw) {
  if (raw === null || typeof raw !== "object" || Array.isArray(raw)) throw new Error("the exercise is not an object");
  if (raw.v !== VERSION) throw new Error(`the exercise is version ${JSON.stringify(raw.v)}, this page reads version ${VERSION}`);
  /** @param {string} name @returns {string[]} */
  const parts = (name) => {
    /** @type {unknown} */
    const list = raw[name] ?? [];
    if (!Array.isArray(list)) throw new Error(`“${name}” is not a list`);
    const bad = list.filter((k) => !KEYS.has(k));
    if (bad.length) throw new Error(`unknown part${bad.length > 1 ? "s" : ""} in “${name}”: ${bad.map(String).join(", ")} (known: ${[...KEYS].join(", ")})`);
    return [...new Set(list)];
  };
  const out = { v: VERSION, hide: parts("hide"), lock: parts("lock"), question: text(raw.question), answer: text(raw.answer) };
  if (!out.question.trim()) throw new Error("the exercise has no question");
  return out;
}

// The parts of the page's state each exercise part holds: what a lock (or a hiding)
// keeps fixed, whatever control tries to change it (exercise.test.mjs tries each).
// A slot's part holds its controller and name (null while the slot is off).
/** @type {Record<string, (s: import("./types.js").State) => unknown>} */
const HOLDS = {
  trajectory: (s) => [s.traj, s.trajectory, s.metrics],
  ...Object.fromEntries(SLOTS.map((tag, i) => [`slot-${tag}`, (/** @type {import("./types.js").State} */ s) => [s.ctrl[i] ?? null, s.slotNames[i] ?? null]])),
  rig: (s) => [s.rig, s.sensor, s.substeps],
};

// The fields of the state a hidden part holds, as [key, index] (index: one slot's entry
// of a per-slot array): what the students' link, Copy link and saved session carry
// sealed while the part is hidden (state.js, sealValue).
/** @type {Record<string, [string, number | null][]>} */
const SEALED = {
  trajectory: [["traj", null], ["trajectory", null], ["metrics", null]],
  ...Object.fromEntries(SLOTS.map((tag, i) => [`slot-${tag}`, [["ctrl", i], ["slotNames", i]]])),
  rig: [["rig", null], ["sensor", null], ["substeps", null]],
};

// Whether an exercise hides a part whose values are sealed.
/** @param {Exercise | null} ex */
export function sealsAny(ex) {
  return Boolean(ex?.hide.some((k) => SEALED[k]));
}

// The state as it leaves the page during an exercise: each hidden part's fields taken
// out (a slot's entry left null) and carried in `sealed`, not readable as JSON.
/** @param {Exercise} ex @param {import("./types.js").State} state @returns {any} */
export function sealHidden(ex, state) {
  const parts = ex.hide.filter((k) => SEALED[k]);
  if (!parts.length) return state;
  /** @type {any} */
  const out = clone(state);
  /** @type {Record<string, unknown>} */
  const kept = {};
  for (const part of parts) {
    for (const [key, i] of SEALED[part]) {
      const name = i === null ? key : `${key}.${i}`;
      if (i === null) {
        kept[name] = out[key];
        delete out[key];
      } else if (Array.isArray(out[key]) && i < out[key].length) {
        // (a slot that is off has no entry: nothing to seal)
        kept[name] = out[key][i];
        out[key][i] = null;
      }
    }
  }
  out.sealed = sealValue({ parts, values: kept });
  return out;
}

// A state read from a link or the saved session, its sealed parts put back when the
// open exercise hides them (else dropped: the page's defaults stand in, so a sealed
// link opened without its exercise shows nothing of what the exercise hid). Returns
// the state and whether something sealed was dropped.
/** @param {Exercise | null} ex @param {any} raw @returns {{raw: any, dropped: boolean}} */
export function unsealHidden(ex, raw) {
  if (raw === null || typeof raw !== "object" || typeof raw.sealed !== "string") return { raw, dropped: false };
  const { sealed, ...rest } = raw;
  /** @type {any} */
  let inner;
  try {
    inner = unsealValue(sealed);
  } catch {
    return { raw: rest, dropped: true };
  }
  const parts = Array.isArray(inner?.parts) ? inner.parts : [];
  if (!ex || !parts.every((/** @type {string} */ k) => ex.hide.includes(k))) return { raw: rest, dropped: true };
  for (const [name, value] of Object.entries(inner.values ?? {})) {
    const [key, i] = name.split(".");
    if (i === undefined) rest[key] = value;
    else if (Array.isArray(rest[key])) rest[key][Number(i)] = value;
  }
  return { raw: rest, dropped: false };
}

// A guard for the store (store.js `guard`): refuses any state whose locked or hidden
// parts differ from `state`'s, naming the part.
/** @param {Exercise} ex @param {import("./types.js").State} state @returns {(candidate: import("./types.js").State) => string | null} */
export function exerciseGuard(ex, state) {
  const held = PARTS.filter(([k]) => HOLDS[k] && (ex.lock.includes(k) || ex.hide.includes(k))).map(([k, words]) => ({
    words,
    get: HOLDS[k],
    was: JSON.stringify(HOLDS[k](state)),
  }));
  return (candidate) => {
    const moved = held.find((h) => JSON.stringify(h.get(candidate)) !== h.was);
    return moved ? `${moved.words} is locked in this exercise` : null;
  };
}

// Whether an exercise keeps the lessons closed: the list hidden or locked, or a part a
// lesson replaces (trajectory, slots, rig) hidden or locked.
/** @param {Exercise} ex */
export function lessonsBlocked(ex) {
  return ["lessons", ...Object.keys(HOLDS)].some((k) => ex.hide.includes(k) || ex.lock.includes(k));
}

/** @param {string} token */
export async function readExercise(token) {
  return normalizeExercise(await decodeState(token));
}

// The students' side: the card with the question and the answer to reveal, the hidden
// and locked parts.
/** @param {Exercise} ex @param {HTMLElement} card */
export function applyExercise(ex, card) {
  const blocked = lessonsBlocked(ex);
  for (const [key, , id] of PARTS) {
    const node = document.getElementById(id);
    if (!node) continue;
    const hidden = ex.hide.includes(key);
    node.hidden = hidden;
    node.dataset.exerciseHidden = hidden ? "1" : "";
    const locked = !hidden && (ex.lock.includes(key) || (key === "lessons" && blocked));
    node.inert = locked;
    node.classList.toggle("locked", locked);
  }
  document.body.dataset.exercise = "1";
  const hiddenWords = PARTS.filter(([k]) => ex.hide.includes(k)).map(([, w]) => w);
  const lockedWords = PARTS.filter(([k]) => (ex.lock.includes(k) || (k === "lessons" && blocked)) && !ex.hide.includes(k)).map(([, w]) => w);
  const notes = [];
  if (hiddenWords.length) notes.push(`hidden: ${hiddenWords.join(", ")}`);
  if (lockedWords.length) notes.push(`locked: ${lockedWords.join(", ")}`);
  card.hidden = false;
  card.replaceChildren(
    el("div", { class: "lesson-head" }, el("h2", { text: "Exercise" }), notes.length ? el("span", { class: "lesson-slots", text: `(${notes.join("; ")})` }) : null),
    el("p", { class: "lesson-question", "data-testid": "exercise-question-text" }, el("strong", { text: "Question: " }), ex.question),
    ex.answer.trim()
      ? el(
          "details",
          { class: "exercise-answer" },
          el("summary", { "data-testid": "exercise-reveal", text: "Show the answer" }),
          el("p", { "data-testid": "exercise-answer-text", text: ex.answer }),
        )
      : el("p", { class: "note", "data-testid": "exercise-no-answer", text: "The answer is not in this link: your lecturer has it." }),
  );
}

// The lecturer's side: the builder panel. getLesson() gives the open lesson's id or null;
// getStateUrl() resolves to the page's link with its state (Copy link's).
/**
 * @param {HTMLElement} panel
 * @param {{getLesson: () => string | null, getStateUrl: () => Promise<string>, getState: () => import("./types.js").State}} hooks
 */
export function exerciseBuilder(panel, { getLesson, getStateUrl, getState }) {
  /** @type {Record<string, {hide: HTMLInputElement, lock: HTMLInputElement}>} */
  const checks = {};
  const grid = el(
    "div",
    { class: "exercise-grid" },
    el("span", { class: "head", text: "" }),
    el("span", { class: "head", text: "hide" }),
    el("span", { class: "head", text: "lock" }),
    PARTS.flatMap(([key, words]) => {
      const hide = el("input", { type: "checkbox", "data-testid": `exercise-hide-${key}`, "aria-label": `hide ${words}` });
      const lock = el("input", { type: "checkbox", "data-testid": `exercise-lock-${key}`, "aria-label": `lock ${words}` });
      checks[key] = { hide, lock };
      return [el("span", { text: words }), hide, lock];
    }),
  );
  const question = el("textarea", { rows: 3, maxlength: MAX_TEXT, "data-testid": "exercise-question", placeholder: "What should the students find out?" });
  const answer = el("textarea", { rows: 3, maxlength: MAX_TEXT, "data-testid": "exercise-answer", placeholder: "The answer they reveal after trying" });
  const withLesson = el("input", { type: "checkbox", "data-testid": "exercise-with-lesson", checked: true });
  const out = el("input", { readonly: true, "data-testid": "exercise-url", class: "exercise-url", "aria-label": "the students' link (no answer in it)" });
  const keyOut = el("input", { readonly: true, "data-testid": "exercise-answer-url", class: "exercise-url", "aria-label": "your link, with the answer and the hidden values" });
  const keyLabel = el("p", { class: "note", text: "Your link, with the answer and what the exercise hides (keep it; do not hand it out):" });
  const note = el("p", { class: "note", "aria-live": "polite" });
  const make = el("button", {
    type: "button",
    "data-testid": "exercise-make",
    text: "Make the link",
    onclick: async () => {
      const ex = {
        v: VERSION,
        hide: PARTS.map(([k]) => k).filter((k) => checks[k].hide.checked),
        lock: PARTS.map(([k]) => k).filter((k) => checks[k].lock.checked),
        question: question.value.trim(),
        answer: answer.value.trim(),
      };
      try {
        normalizeExercise(ex);
      } catch (err) {
        note.textContent = `No link yet: ${err.message}. Type the question first.`;
        return;
      }
      const url = new URL(await getStateUrl());
      const lesson = getLesson();
      if (lesson && withLesson.checked) url.searchParams.set("lesson", lesson);
      else url.searchParams.delete("lesson");
      url.searchParams.delete("projector");
      // The students' link carries no answer (a compressed token is readable by anyone
      // who decodes it); the answer travels only in the lecturer's own link. A lesson's
      // verdict needs no answer in any link: the page computes it from the run.
      // What the exercise hides leaves in the students' link sealed (sealHidden); the
      // lecturer's link carries it plainly.
      const keyUrl = new URL(url);
      url.searchParams.set("x", await encodeState({ ...ex, answer: "" }));
      if (sealsAny(ex)) url.hash = `s=${await encodeState(sealHidden(ex, getState()))}`;
      out.value = url.href;
      out.hidden = false;
      const keyed = Boolean(ex.answer) || sealsAny(ex);
      if (keyed) {
        keyUrl.searchParams.set("x", await encodeState(ex));
        keyOut.value = keyUrl.href;
      }
      keyOut.hidden = !keyed;
      keyLabel.hidden = !keyed;
      out.select();
      const sealedWords = sealsAny(ex) ? " What it hides is sealed in it, not readable." : "";
      note.textContent = `The students' link opens this setup${lesson && withLesson.checked ? ` through the lesson “${lesson}”` : ""} with the question and without the answer; select it and copy (Ctrl+C).${sealedWords}${keyed ? ` Your link below opens the same exercise${ex.answer ? " with the answer to reveal" : ""}, the hidden values readable in it.` : ""}`;
    },
  });
  out.hidden = true;
  keyOut.hidden = true;
  keyLabel.hidden = true;
  panel.replaceChildren(
    el(
      "details",
      { class: "exercise-builder" },
      el("summary", { "data-testid": "exercise-builder", text: "Make an exercise (a link to hand out)" }),
      el("p", { class: "note", text: "Set the page up first (or open a lesson): the link carries this setup. Hidden parts are not shown; locked ones are shown but cannot be changed." }),
      grid,
      el("label", { class: "exercise-field" }, "Question", question),
      el("label", { class: "exercise-field" }, "Answer (in your link only, not the students')", answer),
      el("label", { class: "exercise-check" }, withLesson, " open through the current lesson, if one is open"),
      make,
      out,
      keyLabel,
      keyOut,
      note,
    ),
  );
}
