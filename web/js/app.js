// @ts-check
// ARC Lab page, composed: the wasm core (pkg/arclab.js); the store (store.js: state.js's
// state, validated and persisted in one place); the runner (runner.js: a wasm session
// per slot); the plots, the stage and the figures; the panels (views/), the lessons and
// the exercise. Every control edits the store; the App follows the store's changes: a
// gain retunes the running slot, a controller rebuilds its slot, anything shared
// (or slot C turned on or off) restarts every slot (app/runs.js). The top bar, the exports, the projector mode, where the
// state starts from and the test hooks live in app/.

import init, * as wasm from "../pkg/arclab.js";
import { memoized } from "./core.js";
import { initLabels } from "./labels.js";
import { applyExercise, exerciseBuilder, exerciseGuard, lessonsBlocked, readExercise, sealHidden, sealsAny, unsealHidden } from "./exercise.js";
import { LessonsView } from "./lessons.js";
import { clearMessage, clearMessages, initMessages, setMessage } from "./messages.js";
import { Plots } from "./plots.js";
import { Runner } from "./runner.js";
import { StageView } from "./stage.js";
import { labStore } from "./labstore.js";
import { SLOTS, clearLocal, clone, defaultState, setOutgoing } from "./state.js";
import { RigPanel } from "./views/rig.js";
import { SlotPanel } from "./views/slot.js";
import { TrajectoryPanel } from "./views/trajectory.js";
import { summaryInWorker } from "./summary.js";
import { Exports } from "./app/exports.js";
import { Figures } from "./app/figures.js";
import { exposeHooks } from "./app/hooks.js";
import { projectorWanted, setProjector } from "./app/projector.js";
import { Runs } from "./app/runs.js";
import { restoreState } from "./app/session.js";
import { TopBar } from "./app/topbar.js";

/** @typedef {typeof import("../pkg/arclab.js")} Api */
/** @typedef {import("./types.js").State} State */
/** @typedef {import("./types.js").Names} Names */
/** @typedef {import("./types.js").Preset} Preset */
/** @typedef {import("./types.js").Lesson} Lesson */
/** @typedef {import("./store.js").Change} Change */

/** @param {string} id */
const $ = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

export class App {
  /** @param {Api} api the wasm module, its pure getters memoized (core.js) */
  constructor(api) {
    this.api = api;
    /** @type {Names} */
    this.names = JSON.parse(api.namesJson());
    /** @type {Preset[]} */
    this.presets = JSON.parse(api.presetsJson());
    this.schemas = { ctrl: /** @type {Record<string, any>} */ ({}), fx: /** @type {Record<string, any>} */ ({}), sensor: JSON.parse(api.sensorSchemaJson()) };
    for (const c of this.names.controllers) this.schemas.ctrl[c] = JSON.parse(api.controllerSchemaJson(c));
    for (const e of this.names.effects) this.schemas.fx[e] = JSON.parse(api.effectSchemaJson(e));
    this.paperRig = defaultState(api).rig;
    this.runs = new Runs(this);
    this.topBar = new TopBar(this);
    this.exports = new Exports(this);
    this.stage = new StageView();
    this.runner = new Runner(api, {
      onFrame: (done) => this.runs.onFrame(done),
      onSlotError: (i, msg, t) => this.runs.onSlotError(i, msg, t),
      onDone: () => this.runs.onDone(),
    });
    /** @type {Plots | undefined} */
    let plots;
    this.figures = new Figures({
      runner: this.runner,
      plots: () => plots,
      presets: this.presets,
      state: () => this.state,
      slotName: (i) => this.slotPanels[i].name,
    });
    this.plots = plots = new Plots($("plots"), {
      getLabs: () => this.runner.labs,
      onFirstTrace: () => this.runs.onFirstTrace(),
      onView: () => this.figures.schedule(),
      extras: { estimate: this.figures.convergence.el, position: this.stage.el },
    });
    /** @type {import("./store.js").Store<State>} set in start(), from the link, the last session or the defaults */
    this.store = /** @type {any} */ (null);
    /** @type {SlotPanel[]} */
    this.slotPanels = [];
    /** @type {LessonsView} */
    this.lessons = /** @type {any} */ (null);
    /** @type {import("./exercise.js").Exercise | null} */
    this.exercise = null;
  }

  /** @returns {State} */
  get state() {
    return this.store.state;
  }

  async start() {
    const api = this.api;
    // A gain edit retunes the running slot as its check (one call to the core).
    // An exercise that hides a part: what it hides leaves the page sealed (the hash,
    // Copy link, the saved session) and is unsealed only with the exercise open.
    const exercise = await peekExercise();
    if (sealsAny(exercise)) setOutgoing((s) => sealHidden(/** @type {import("./exercise.js").Exercise} */ (exercise), s));
    const restored = await restoreState(api, (raw) => unsealHidden(exercise, raw));
    this.store = labStore(api, restored, (i, ctrl) => this.runner.retune(i, ctrl));
    this.store.subscribe((change) => this.onChange(change));

    const ctx = {
      api,
      store: this.store,
      names: this.names,
      schemas: this.schemas,
      presets: this.presets,
      paperRig: this.paperRig,
      /** @param {string} choice */
      onChoose: (choice) => this.setTrajectory(choice),
    };
    this.trajectoryPanel = new TrajectoryPanel(ctx);
    this.slotPanels = SLOTS.map((_, i) => new SlotPanel(ctx, i));
    this.rigPanel = new RigPanel(ctx);

    this.topBar.build();
    this.buildPanels();
    this.setProjector(projectorWanted());
    this.lessons = new LessonsView(
      $("lessons-panel"),
      $("lesson-card"),
      JSON.parse(api.lessonsJson()),
      (/** @type {Lesson} */ l) => this.pickLesson(l),
      () => summaryInWorker(),
      (id) => api.lessonCounterfactual(id),
    );
    exerciseBuilder($("exercise-panel"), {
      getLesson: () => this.lessons.current?.id ?? null,
      getStateUrl: () => this.store.persistNow(),
      getState: () => this.state,
    });
    await this.openExercise();
    this.topBar.bindKeys();
    exposeHooks(this);
    document.body.classList.add("ready");
    performance.mark("arclab:page-built");
    // `?lesson=ID` opens a lesson (a lecturer's link); an unknown id says so.
    const id = new URLSearchParams(location.search).get("lesson");
    const lesson = id ? this.lessons.byId(id) : null;
    if (id && !lesson) {
      setMessage(
        "lesson",
        `There is no lesson “${id}” (the link may be from another version). The lessons: ${this.lessons.lessons.map((/** @type {Lesson} */ l) => l.id).join(", ")}.`,
      );
    }
    if (lesson) this.applyLesson(lesson);
    else this.runs.restart();
    // From here an exercise's locked and hidden parts stay as it set them up, whatever
    // control (a panel, the top bar, the lesson list, a key) tries to change them.
    if (this.exercise) this.store.guard = exerciseGuard(this.exercise, this.state);
  }

  /** @param {boolean} on */
  setProjector(on) {
    this.stage.projector = on;
    setProjector(this.plots, on);
  }

  buildPanels() {
    this.trajectoryPanel?.build();
    for (const p of this.slotPanels) p.build();
    this.rigPanel?.build();
    this.topBar.showSlots();
  }

  // What an accepted edit means for the run and the other panels.
  /** @param {Change} change */
  onChange(change) {
    const { runs } = this;
    switch (change.part) {
      case "gains": {
        const i = /** @type {number} */ (change.slot);
        runs.applyGains();
        this.slotPanels[i].refreshName();
        runs.scheduleRelabel();
        // k1 or ks of one slot move the other slots' rules; its own gains may now follow one.
        for (const p of this.slotPanels) p.refreshRule();
        break;
      }
      case "controller": {
        const i = /** @type {number} */ (change.slot);
        this.slotPanels[i].build();
        for (const p of this.slotPanels) if (p.i !== i) p.refreshRule();
        runs.restart({ keepView: true });
        break;
      }
      case "slots": {
        // Slot C on or off (or the three controllers set): the panels, the top bar's
        // exports and the run follow; an off slot's messages go.
        this.buildPanels();
        SLOTS.forEach((_, i) => {
          if (i < this.state.ctrl.length) return;
          for (const prefix of [`gain:${i}:`, `run:${i}`, `traj:gains:${i}`]) clearMessages(prefix);
        });
        runs.restart({ keepView: true });
        break;
      }
      case "trajectory":
      case "rig":
      case "sensor":
        runs.scheduleRestart(false);
        break;
      case "preset":
        this.trajectoryPanel?.build();
        this.rigPanel?.build(); // a paper run brings its own sensor
        break;
      case "name":
        runs.relabel();
        break;
      case "speed":
        this.runner.setSpeed(this.state.speed);
        this.topBar.updateStatus();
        break;
      case "all":
        /** @type {HTMLSelectElement} */ ($("trajectory")).value = this.state.traj;
        /** @type {HTMLSelectElement} */ ($("speed")).value = this.state.speed;
        this.buildPanels();
        break;
      default:
        break;
    }
  }

  /** @param {string} choice */
  setTrajectory(choice) {
    const notes = this.trajectoryPanel?.choose(choice);
    if (!notes) return;
    // A preset may bring gains of its own (the excitation run's adaptation rates Γ).
    for (const { i, text } of notes) {
      this.slotPanels[i].build();
      setMessage(`traj:gains:${i}`, `Slot ${SLOTS[i]} (${this.slotPanels[i].name}): ${text}`, "info");
    }
    this.runs.restart();
  }

  // Whether the lecturer's controls may open another lesson: not in an exercise that
  // hides or locks a part a lesson would replace (exercise.js, lessonsBlocked).
  lessonsOpen() {
    return !(this.exercise && lessonsBlocked(this.exercise));
  }

  // A lesson picked from the list (or by N / P): refused while an exercise holds the setup.
  /** @param {Lesson} lesson */
  pickLesson(lesson) {
    if (!this.lessonsOpen()) {
      setMessage("lesson", "This exercise holds the setup: no other lesson can be opened during it.", "info");
      return;
    }
    this.applyLesson(lesson);
  }

  // The presenter's N / P: the next or previous lesson in the list (the first or last
  // when none is open).
  /** @param {number} step +1 or -1 */
  stepLesson(step) {
    const list = this.lessons.lessons;
    const k = this.lessons.current ? list.indexOf(this.lessons.current) : step > 0 ? -1 : list.length;
    const next = list[k + step];
    if (next) this.pickLesson(next);
  }

  // A lesson replaces the whole setup (trajectory, rig, sensor, the controllers: two
  // slots, slot C off), folds
  // the plots it does not use and zooms on its window, then waits armed at t = 0: the
  // class predicts, the run starts on Play, the verdict follows the run.
  /** @param {Lesson} lesson */
  applyLesson(lesson) {
    const [a, b] = lesson.configs;
    const preset = JSON.parse(this.api.defaultConfigJson(lesson.preset, "pid"));
    // Key order differs between serde's structs and its maps: compare sorted.
    /** @param {object} o */
    const canon = (o) => JSON.stringify(o, Object.keys(o).sort());
    const same = canon(preset.trajectory) === canon(a.trajectory);
    /** @type {State} */
    const next = {
      ...clone(this.state),
      traj: same ? lesson.preset : `custom-${a.trajectory.type}`,
      trajectory: clone(a.trajectory),
      sensor: clone(a.sensor),
      metrics: clone(a.metrics),
      rig: clone(a.rig),
      substeps: a.substeps,
      ctrl: [clone(a.controller), clone(b.controller)],
      slotNames: ["", ""],
    };
    const err = this.store.replace(next);
    if (err) {
      setMessage("lesson", `The lesson “${lesson.title}” could not be set up: ${err}.`);
      return;
    }
    const url = new URL(location.href);
    url.searchParams.set("lesson", lesson.id);
    history.replaceState(null, "", url);
    clearMessage("lesson");
    this.lessons.show(lesson);
    // The stage's magnification is the lesson's, the same in every run: drawn so that the
    // paper's bound on max |e| for the lesson's preset fits its lane (else the run's own).
    const bound = this.presets.find((p) => p.name === lesson.preset)?.reported?.max_error_m ?? null;
    this.stage.fixFactor(bound, "the paper's max |e| bound of");
    this.plots.lookAt = lesson.look_at; // before the run is built: the terms it names are drawn
    this.runs.holdPaused = true; // edits while armed rebuild the run, which still waits for Play
    this.runs.restart({ play: false });
    this.plots.showOnly(lesson.plots, lesson.look_at);
    // The zoom shows the run's events (the mass step, the disturbance step); while it is
    // the lesson's, the figures are those of the window the claim is judged over.
    const view = lesson.view_s ?? lesson.window_s;
    this.figures.lessonWindow = view && lesson.window_s ? { view, window: lesson.window_s } : null;
    if (view) this.plots.setView(view[0], view[1]);
  }

  // `?x=TOKEN`: an exercise handed out (exercise.js); a link that cannot be read says so
  // and the page runs without it.
  async openExercise() {
    const token = new URLSearchParams(location.search).get("x");
    if (!token) return;
    try {
      this.exercise = await readExercise(token);
    } catch (err) {
      setMessage(
        "exercise",
        `This exercise link could not be read (${String(err?.message ?? err).slice(0, 200)}); it may be cut short or from another version. The page runs without the exercise: ask for the link again.`,
      );
      return;
    }
    const exercise = this.exercise;
    applyExercise(exercise, $("exercise-card"));
    // Hidden parts leave no trace: no true values drawn with the rig hidden, no verdict
    // (it quotes the figures) with the figures hidden until the student asks.
    this.plots.showTruth = !exercise.hide.includes("rig");
    this.lessons.withhold = exercise.hide.includes("figures");
    // A locked or hidden trajectory is locked in the top bar too.
    if (exercise.hide.includes("trajectory") || exercise.lock.includes("trajectory")) {
      const traj = /** @type {HTMLSelectElement} */ ($("trajectory"));
      traj.disabled = true;
      traj.title = "Locked in this exercise";
    }
    if (exercise.hide.length || exercise.lock.length) {
      const reset = /** @type {HTMLButtonElement} */ ($("reset-all"));
      reset.disabled = true;
      reset.title = "Not during an exercise: open the page without the exercise link to reset";
    }
  }

  // --- keep and share ------------------------------------------------------------

  async share() {
    const url = await this.store.persistNow();
    const input = /** @type {HTMLInputElement} */ ($("share-url"));
    input.value = url;
    $("share-box").hidden = false;
    input.focus();
    input.select();
    let note = "Select the link and copy it (Ctrl+C).";
    try {
      await navigator.clipboard.writeText(url);
      note = "Copied to the clipboard.";
    } catch {
      // no clipboard permission (e.g. over plain http): the selected field remains
    }
    $("share-note").textContent = note;
  }

  resetAll() {
    clearLocal();
    clearMessages("");
    this.store.replace(defaultState(this.api));
    this.runs.restart();
  }
}

// The exercise in `?x=`, read quietly (openExercise says what is wrong with a bad one),
// or null.
async function peekExercise() {
  const token = new URLSearchParams(location.search).get("x");
  if (!token) return null;
  try {
    return await readExercise(token);
  } catch {
    return null;
  }
}

// Loads the wasm core, then builds the page; main.js shows any failure in the page.
export async function start() {
  await init();
  initLabels(wasm); // the core describes its controllers, presets and effects
  performance.mark("arclab:wasm-ready");
  initMessages($("messages"));
  await new App(memoized(wasm)).start();
}
