// @ts-check
// The top bar: the trajectory and speed pickers, the transport (Play/Pause, Step,
// Restart, with Space and R on the keyboard), share and export, the page's switches,
// and the status line (time reached, running or paused). The presenter's keys: N / P
// the next / previous lesson (opened armed), 1-4 a prediction, Space Play, W the Why.

import { announce } from "../announce.js";
import { el } from "../controls.js";
import { CUSTOM_TRAJECTORIES, PRESETS } from "../labels.js";
import { clearMessage, setMessage } from "../messages.js";
import { SLOTS, SPEEDS } from "../state.js";
import { setControlsHidden, setProjector } from "./projector.js";

/** @typedef {import("../app.js").App} App */
/** @typedef {import("../types.js").Preset} Preset */

/** @param {string} id */
const $ = (id) => /** @type {HTMLElement} */ (document.getElementById(id));
/** @param {string} id */
const input = (id) => /** @type {HTMLInputElement} */ (document.getElementById(id));

// Inline icons: the fonts of a lecture-room PC may lack the media-control glyphs.
const ICON = {
  play: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M4 2.5v11l9-5.5z"/></svg>',
  pause: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M3.5 2.5h3v11h-3zM9.5 2.5h3v11h-3z"/></svg>',
  step: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M3 2.5v11l7-5.5zM11 2.5h2.5v11H11z"/></svg>',
  restart:
    '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M8 2.5a5.5 5.5 0 1 1-5.3 4H1l2.6-3 2.6 3H4.3A4 4 0 1 0 8 4z"/></svg>',
};

export class TopBar {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
  }

  build() {
    const app = this.app;
    const traj = /** @type {HTMLSelectElement} */ ($("trajectory"));
    /** @param {Preset} p */
    const option = (p) => el("option", { value: p.name, text: /** @type {Record<string, string>} */ (PRESETS)[p.name] ?? p.name });
    traj.replaceChildren(
      el("optgroup", { label: "Paper runs (sec. 5)" }, app.presets.filter((p) => p.reported).map(option)),
      el("optgroup", { label: "Lab runs" }, app.presets.filter((p) => !p.reported).map(option)),
      el(
        "optgroup",
        { label: "Custom" },
        Object.entries(CUSTOM_TRAJECTORIES).map(([v, c]) => el("option", { value: v, text: c.label })),
      ),
    );
    traj.value = app.state.traj;
    traj.addEventListener("change", () => app.setTrajectory(traj.value));

    const speed = /** @type {HTMLSelectElement} */ ($("speed"));
    speed.replaceChildren(...Object.entries(SPEEDS).map(([v, t]) => el("option", { value: v, text: t })));
    speed.value = app.state.speed;
    speed.addEventListener("change", () => {
      app.store.edit({ part: "speed" }, (d) => {
        d.speed = speed.value;
      });
    });

    const { runs, plots } = app;
    $("play").addEventListener("click", () => this.togglePlay());
    $("step").innerHTML = `${ICON.step}<span>Step</span>`;
    $("step").addEventListener("click", () => this.step());
    $("restart").innerHTML = `${ICON.restart}<span>Restart</span>`;
    $("restart").addEventListener("click", () => runs.restart({ keepView: true, play: true }));
    $("share").addEventListener("click", () => app.share());
    SLOTS.forEach((tag, i) => $(`csv-${tag}`).addEventListener("click", () => app.exports.csv(i)));
    $("png").addEventListener("click", () => app.exports.png());
    $("reset-all").addEventListener("click", () => app.resetAll());
    $("toggle-controls").addEventListener("click", () => setControlsHidden(plots, !document.body.classList.contains("controls-hidden")));
    $("projector").addEventListener("click", () => setProjector(plots, !document.documentElement.classList.contains("projector")));
    $("zoom-reset").addEventListener("click", () => plots.resetView());
    $("zoom-out").addEventListener("click", () => plots.zoomBy(2));
    $("zoom-in").addEventListener("click", () => plots.zoomBy(0.5));
    $("pan-left").addEventListener("click", () => plots.panBy(-0.25));
    $("pan-right").addEventListener("click", () => plots.panBy(0.25));
    this.updatePlayButton();
  }

  // A slot's CSV button while the slot is on (slot C's is hidden while C is off).
  showSlots() {
    SLOTS.forEach((tag, i) => {
      $(`csv-${tag}`).hidden = i >= this.app.state.ctrl.length;
    });
    this.updatePlayButton();
  }

  updatePlayButton() {
    const playing = this.app.runner.playing;
    const b = $("play");
    b.innerHTML = playing ? `${ICON.pause}<span>Pause</span>` : `${ICON.play}<span>Play</span>`;
    b.setAttribute("aria-pressed", String(playing));
    const slots = this.app.state?.ctrl.length === 3 ? "all three slots" : "both slots";
    b.title = playing ? `Pause ${slots} (Space)` : `Play ${slots} (Space)`;
  }

  updateStatus() {
    const { runner, state } = this.app;
    const t = runner.time;
    const end = runner.endTime;
    const what = runner.finished()
      ? "finished"
      : runner.playing
        ? `running, ${SPEEDS[/** @type {keyof typeof SPEEDS} */ (state.speed)].toLowerCase()}`
        : "paused";
    $("status").textContent = `t = ${t.toFixed(3)} s of ${end.toFixed(3)} s · ${what}`;
  }

  togglePlay() {
    const { runner, runs } = this.app;
    if (runner.playing) {
      runner.pause();
      runs.holdPaused = true;
      announce(`Paused at t = ${runner.time.toFixed(3)} s of ${runner.endTime.toFixed(3)} s.`);
    } else if (runner.finished()) {
      runs.restart({ keepView: true, play: true });
      announce("Playing again from t = 0.");
    } else {
      runs.holdPaused = false;
      this.app.lessons?.started();
      runner.play();
      announce(`Playing from t = ${runner.time.toFixed(3)} s.`);
    }
    this.updatePlayButton();
    this.updateStatus();
  }

  step() {
    const { runner, runs } = this.app;
    const field = input("step-n");
    const n = Number(field.value);
    if (!Number.isInteger(n) || n < 1) {
      setMessage("step", `Step: “${field.value}” is not a whole number of samples. Type 1 or more.`);
      return;
    }
    clearMessage("step");
    if (runner.finished()) return;
    runs.holdPaused = true;
    this.app.lessons?.started();
    runner.step(n);
    this.updatePlayButton();
  }

  bindKeys() {
    const { runs } = this.app;
    $("plots").addEventListener("mousemove", () => runs.stageAtCursor());
    $("plots").addEventListener("mouseleave", () => runs.stageAtCursor(true));
    // Another shared link pasted into this tab: load its configuration. (The page's own
    // hash updates use history.replaceState, which fires no hashchange.)
    window.addEventListener("hashchange", () => location.reload());
    document.addEventListener("keydown", (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      const t = e.target;
      if (t instanceof HTMLInputElement || t instanceof HTMLSelectElement || t instanceof HTMLTextAreaElement) return;
      // Space on anything the keyboard operates (a button, a "Why" or "Show the answer"
      // fold, a link, a legend entry) is that control's, not Play's.
      const operable = t instanceof Element && t.closest("button, summary, a[href], [role='button'], [contenteditable='true']");
      if (e.key === " " && !operable) {
        e.preventDefault();
        this.togglePlay();
      } else if (e.key === "r" || e.key === "R") {
        runs.restart({ keepView: true, play: true });
      } else if (e.key === "n" || e.key === "N" || e.key === "p" || e.key === "P") {
        // The presenter's keys: the next or previous lesson, opened armed.
        this.app.stepLesson(e.key.toLowerCase() === "n" ? 1 : -1);
      } else if (e.key === "w" || e.key === "W") {
        const said = this.app.lessons?.toggleWhy();
        if (said) announce(said);
      } else if (/^[1-9]$/.test(e.key) && this.app.lessons?.state === "armed") {
        this.app.lessons.chooseNth(Number(e.key) - 1);
      }
    });
  }
}
