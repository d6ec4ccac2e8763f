// ARC Lab page: wires the wasm core (pkg/arclab.js) to the controls, the two
// simulation slots, the plots and the figures table. The store (store.js) holds the
// state, the single source of truth: every control edits it through the store, and the
// App follows: a gain retunes a running lab (live tuning), anything else restarts.

import init, * as api from "../pkg/arclab.js";
import { el } from "./controls.js";
import { ConvergenceView } from "./convergence.js";
import { checkFeasibility } from "./feasibility.js";
import { splitName } from "./format.js";
import { CUSTOM_TRAJECTORIES, PRESETS, controllerLong } from "./labels.js";
import { applyExercise, exerciseBuilder, readExercise } from "./exercise.js";
import { LessonsView } from "./lessons.js";
import { clearMessage, clearMessages, initMessages, messageTexts, setMessage } from "./messages.js";
import { MetricsTable } from "./metrics.js";
import { hintFor } from "./hints.js";
import { Plots } from "./plots.js";
import { Runner } from "./runner.js";
import { StageView } from "./stage.js";
import { Store } from "./store.js";
import {
  SLOTS,
  SPEEDS,
  clearLocal,
  clone,
  decodeState,
  defaultState,
  hashToken,
  keepUnreadableLocal,
  loadLocal,
  normalizeState,
  slotConfig,
} from "./state.js";
import { RigPanel } from "./views/rig.js";
import { SlotPanel } from "./views/slot.js";
import { TrajectoryPanel } from "./views/trajectory.js";

const $ = (id) => document.getElementById(id);
const RESTART_DEBOUNCE_MS = 250;
const METRICS_EVERY_MS = 120;

// Inline icons: the fonts of a lecture-room PC may lack the media-control glyphs.
const ICON = {
  play: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M4 2.5v11l9-5.5z"/></svg>',
  pause: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M3.5 2.5h3v11h-3zM9.5 2.5h3v11h-3z"/></svg>',
  step: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M3 2.5v11l7-5.5zM11 2.5h2.5v11H11z"/></svg>',
  restart:
    '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M8 2.5a5.5 5.5 0 1 1-5.3 4H1l2.6-3 2.6 3H4.3A4 4 0 1 0 8 4z"/></svg>',
};

// The projection's bounds [min, max] of each estimate of a controller config (in the
// order of its estimates), or null when it adapts nothing.
function projectionBounds(ctrl) {
  // DRC adapts nothing, AC has no projection; a switched-off projection has no bounds.
  if (ctrl.projection === false) return null;
  if (Array.isArray(ctrl.theta_min) && Array.isArray(ctrl.theta_max) && ctrl.type !== "drc" && ctrl.type !== "ac") {
    return ctrl.theta_min.map((lo, k) => [lo, ctrl.theta_max[k]]);
  }
  if (ctrl.type === "arc-lugre") return [[ctrl.d0_min_v, ctrl.d0_max_v]];
  return null;
}

const PROJECTOR_KEY = "arclab.projector";

function download(blob, name) {
  const a = el("a", { href: URL.createObjectURL(blob), download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 30_000);
}

// The page, composed: the store (state.js's state, validated and persisted in one
// place), the runner (both wasm sessions), the plots, the figures and the panels
// (views/). Panels edit the store; the App follows the store's changes: a gain retunes
// the running slot, a controller rebuilds its slot, anything shared restarts both.
class App {
  constructor() {
    this.runId = 0;
    this.restartTimer = 0;
    this.lastMetrics = 0;
    this.metricsCost = 0;
    this.firstTraceMs = null;
    this.holdPaused = false; // the lecturer paused: rebuilt runs wait at t = 0 for Play
  }

  get state() {
    return this.store.state;
  }

  async start() {
    initMessages($("messages"));
    this.names = JSON.parse(api.namesJson());
    this.presets = JSON.parse(api.presetsJson());
    this.schemas = { ctrl: {}, fx: {}, sensor: JSON.parse(api.sensorSchemaJson()) };
    for (const c of this.names.controllers) this.schemas.ctrl[c] = JSON.parse(api.controllerSchemaJson(c));
    for (const e of this.names.effects) this.schemas.fx[e] = JSON.parse(api.effectSchemaJson(e));
    this.paperRig = defaultState(api).rig;
    this.store = new Store(api, await this.restoreState());
    this.store.subscribe((change) => this.onChange(change));

    this.metrics = new MetricsTable($("metrics"), $("metrics-note"));
    this.convergence = new ConvergenceView();
    this.stage = new StageView();
    this.stageErrorM = 0;
    this.feasibility = [null, null];
    this.runner = new Runner(api, {
      onFrame: (done) => this.onFrame(done),
      onSlotError: (i, msg, t) => this.onSlotError(i, msg, t),
      onDone: () => this.onDone(),
    });
    this.plots = new Plots($("plots"), {
      getLabs: () => this.runner.labs,
      onFirstTrace: () => this.onFirstTrace(),
      onView: () => this.scheduleMetrics(),
      extras: { estimate: this.convergence.el, position: this.stage.el },
    });

    const ctx = {
      api,
      store: this.store,
      names: this.names,
      schemas: this.schemas,
      presets: this.presets,
      paperRig: this.paperRig,
      onChoose: (choice) => this.setTrajectory(choice),
    };
    this.trajectoryPanel = new TrajectoryPanel(ctx);
    this.slotPanels = SLOTS.map((_, i) => new SlotPanel(ctx, i));
    this.rigPanel = new RigPanel(ctx);

    this.buildTopBar();
    this.buildPanels();
    this.setProjector(this.projectorWanted());
    this.lessons = new LessonsView($("lessons-panel"), $("lesson-card"), JSON.parse(api.lessonsJson()), (l) =>
      this.applyLesson(l),
    );
    exerciseBuilder($("exercise-panel"), {
      getLesson: () => this.lessons.current?.id ?? null,
      getStateUrl: () => this.store.persistNow(),
    });
    await this.openExercise();
    this.bindKeys();
    this.exposeHooks();
    document.body.classList.add("ready");
    performance.mark("arclab:page-built");
    // `?lesson=ID` opens a lesson (a lecturer's link); an unknown id says so.
    const id = new URLSearchParams(location.search).get("lesson");
    const lesson = id ? this.lessons.byId(id) : null;
    if (id && !lesson) {
      setMessage(
        "lesson",
        `There is no lesson “${id}” (the link may be from another version). The lessons: ${this.lessons.lessons.map((l) => l.id).join(", ")}.`,
      );
    }
    if (lesson) this.applyLesson(lesson);
    else this.restart();
  }

  // Projector mode: `?projector=1` (or 0) in the link, else the lecturer's last choice.
  projectorWanted() {
    const flag = new URLSearchParams(location.search).get("projector");
    if (flag !== null) return flag === "1" || flag === "true";
    try {
      return localStorage.getItem(PROJECTOR_KEY) === "1";
    } catch {
      return false;
    }
  }

  // At a projector (1280x720): a compact header that scrolls away, the figures beside
  // the error plot, thicker lines and larger type, the controller's terms folded, every
  // estimate in its own plot with the projection's bounds, the controls put away.
  setProjector(on) {
    const root = document.documentElement;
    const was = root.classList.contains("projector");
    root.classList.toggle("projector", on);
    const button = $("projector");
    button.setAttribute("aria-pressed", String(on));
    button.textContent = on ? "Projector: on" : "Projector";
    try {
      localStorage.setItem(PROJECTOR_KEY, on ? "1" : "0");
    } catch {
      // not kept: storage disabled
    }
    if (on !== was) this.setControlsHidden(on);
    const figures = $("figures");
    if (on) this.plots.extras.error = figures;
    else {
      delete this.plots.extras.error;
      $("plots").after(figures);
    }
    this.plots.setProjector(on);
    const url = new URL(location.href);
    if (on) url.searchParams.set("projector", "1");
    else url.searchParams.delete("projector");
    history.replaceState(null, "", url);
  }

  setControlsHidden(hidden) {
    document.body.classList.toggle("controls-hidden", hidden);
    $("toggle-controls").setAttribute("aria-pressed", String(hidden));
    $("toggle-controls").textContent = hidden ? "Show controls" : "Hide controls";
    this.plots?.resize();
  }

  buildPanels() {
    this.trajectoryPanel.build();
    for (const p of this.slotPanels) p.build();
    this.rigPanel.build();
  }

  // What an accepted edit means for the run and the other panels.
  onChange(change) {
    switch (change.part) {
      case "gains":
        this.applyGains(change.slot);
        this.slotPanels[change.slot].refreshName();
        this.scheduleRelabel();
        // k1 or ks of one slot move the other slot's rule; its own gains may now follow it.
        for (const p of this.slotPanels) p.refreshRule();
        break;
      case "controller":
        this.slotPanels[change.slot].build();
        this.slotPanels[1 - change.slot].refreshRule();
        this.restart({ keepView: true });
        break;
      case "trajectory":
      case "rig":
      case "sensor":
        this.scheduleRestart(false);
        break;
      case "preset":
        this.trajectoryPanel.build();
        this.rigPanel.build(); // a paper run brings its own sensor
        break;
      case "name":
        this.relabel();
        break;
      case "speed":
        this.runner.setSpeed(this.state.speed);
        this.updateStatus();
        break;
      case "all":
        $("trajectory").value = this.state.traj;
        $("speed").value = this.state.speed;
        this.buildPanels();
        break;
      default:
        break;
    }
  }

  setTrajectory(choice) {
    const notes = this.trajectoryPanel.choose(choice);
    if (!notes) return;
    // A preset may bring gains of its own (the excitation run's adaptation rates Γ).
    for (const { i, text } of notes) {
      this.slotPanels[i].build();
      setMessage(`traj:gains:${i}`, `Slot ${SLOTS[i]} (${this.slotPanels[i].name}): ${text}`, "info");
    }
    this.restart();
  }

  // Live tuning while a run is in progress; after the end, a replay with the new gains.
  applyGains(i) {
    if (this.runner.finished()) {
      this.scheduleRestart(true);
      return;
    }
    try {
      this.runner.retune(i, this.state.ctrl[i]);
    } catch (err) {
      setMessage(`gain:${i}:retune`, `Slot ${SLOTS[i]}: ${err.message}. ${hintFor(err.message, SLOTS[i])}`);
    }
  }

  // A lesson replaces the whole setup (trajectory, rig, sensor, both controllers), folds
  // the plots it does not use, zooms on its window and runs; the verdict follows the run.
  applyLesson(lesson) {
    const [a, b] = lesson.configs;
    const preset = JSON.parse(api.defaultConfigJson(lesson.preset, "pid"));
    // Key order differs between serde's structs and its maps: compare sorted.
    const canon = (o) => JSON.stringify(o, Object.keys(o).sort());
    const same = canon(preset.trajectory) === canon(a.trajectory);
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
    this.restart({ play: true });
    this.plots.showOnly(lesson.plots);
    if (lesson.window_s) this.plots.setView(lesson.window_s[0], lesson.window_s[1]);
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
    applyExercise(this.exercise, $("exercise-card"));
    if (this.exercise.hide.length || this.exercise.lock.length) {
      $("reset-all").disabled = true;
      $("reset-all").title = "Not during an exercise: open the page without the exercise link to reset";
    }
  }

  // A link's state first, else the last session, else the paper's defaults. A link that
  // cannot be used (cut short, edited by hand, from another version, too long a run)
  // says why and the page carries on with the last session, which stays in local
  // storage: a bad link never costs work. An unreadable saved session is kept aside.
  async restoreState() {
    const token = hashToken();
    if (token) {
      try {
        return normalizeState(await decodeState(token), api);
      } catch (err) {
        const why = String(err?.message ?? err).slice(0, 400);
        const fallback = this.lastSession();
        setMessage(
          "link",
          `This link's configuration could not be used: ${why}. ${
            fallback ? "The page carries on with your last session instead" : "The page starts from the paper's defaults instead"
          }; ask for the link again if you need it.`,
        );
        return fallback ?? defaultState(api);
      }
    }
    return this.lastSession() ?? defaultState(api);
  }

  // The last session from local storage, or null (none, or unusable: then kept aside
  // under another key and said so).
  lastSession() {
    const saved = loadLocal();
    if (saved === null) return null;
    try {
      if (saved === undefined) throw new Error("it is not JSON");
      return normalizeState(saved, api);
    } catch (err) {
      const kept = keepUnreadableLocal();
      setMessage(
        "session",
        `Your last session could not be restored (${String(err?.message ?? err).slice(0, 300)})${kept ? "; it is kept in local storage as arclab.session.v1.unreadable" : ""}. The page starts from the paper's defaults.`,
        "warn",
      );
      return null;
    }
  }

  // --- top bar -------------------------------------------------------------------

  buildTopBar() {
    const traj = $("trajectory");
    const option = (p) => el("option", { value: p.name, text: PRESETS[p.name] ?? p.name });
    traj.replaceChildren(
      el("optgroup", { label: "Paper runs (sec. 5)" }, this.presets.filter((p) => p.reported).map(option)),
      el("optgroup", { label: "Lab runs" }, this.presets.filter((p) => !p.reported).map(option)),
      el(
        "optgroup",
        { label: "Custom" },
        Object.entries(CUSTOM_TRAJECTORIES).map(([v, c]) => el("option", { value: v, text: c.label })),
      ),
    );
    traj.value = this.state.traj;
    traj.addEventListener("change", () => this.setTrajectory(traj.value));

    const speed = $("speed");
    speed.replaceChildren(...Object.entries(SPEEDS).map(([v, t]) => el("option", { value: v, text: t })));
    speed.value = this.state.speed;
    speed.addEventListener("change", () => {
      this.store.edit({ part: "speed" }, (d) => {
        d.speed = speed.value;
      });
    });

    $("play").addEventListener("click", () => this.togglePlay());
    $("step").innerHTML = `${ICON.step}<span>Step</span>`;
    $("step").addEventListener("click", () => this.step());
    $("restart").innerHTML = `${ICON.restart}<span>Restart</span>`;
    $("restart").addEventListener("click", () => this.restart({ keepView: true, play: true }));
    $("share").addEventListener("click", () => this.share());
    SLOTS.forEach((tag, i) => $(`csv-${tag}`).addEventListener("click", () => this.exportCsv(i)));
    $("png").addEventListener("click", () => this.exportPng());
    $("reset-all").addEventListener("click", () => this.resetAll());
    $("toggle-controls").addEventListener("click", () => this.setControlsHidden(!document.body.classList.contains("controls-hidden")));
    $("projector").addEventListener("click", () => this.setProjector(!document.documentElement.classList.contains("projector")));
    $("zoom-reset").addEventListener("click", () => this.plots.resetView());
    $("zoom-out").addEventListener("click", () => this.plots.zoomBy(2));
    $("zoom-in").addEventListener("click", () => this.plots.zoomBy(0.5));
    $("pan-left").addEventListener("click", () => this.plots.panBy(-0.25));
    $("pan-right").addEventListener("click", () => this.plots.panBy(0.25));
    this.updatePlayButton();
  }

  updatePlayButton() {
    const playing = this.runner.playing;
    const b = $("play");
    b.innerHTML = playing ? `${ICON.pause}<span>Pause</span>` : `${ICON.play}<span>Play</span>`;
    b.setAttribute("aria-pressed", String(playing));
    b.title = playing ? "Pause both slots (Space)" : "Play both slots (Space)";
  }

  updateStatus() {
    const t = this.runner.time;
    const end = this.runner.endTime;
    const what = this.runner.finished()
      ? "finished"
      : this.runner.playing
        ? `running, ${SPEEDS[this.state.speed].toLowerCase()}`
        : "paused";
    $("status").textContent = `t = ${t.toFixed(3)} s of ${end.toFixed(3)} s · ${what}`;
  }

  // --- running -------------------------------------------------------------------

  scheduleRestart(keepView) {
    clearTimeout(this.restartTimer);
    this.restartTimer = setTimeout(() => this.restart({ keepView }), RESTART_DEBOUNCE_MS);
  }

  // Rebuilds both labs at t = 0 and draws the reference; plays unless the lecturer paused.
  restart({ keepView = false, play = !this.holdPaused } = {}) {
    if (play) this.holdPaused = false;
    clearTimeout(this.restartTimer);
    this.runId++;
    document.body.dataset.done = "0";
    document.body.dataset.run = String(this.runId);
    clearMessages("run:");
    const configs = SLOTS.map((_, i) => slotConfig(this.state, i));
    // Before the run: can the amplifier drive this reference at all? Said, never hidden.
    const { checks, notice } = checkFeasibility(api, configs);
    this.feasibility = checks;
    if (notice) setMessage("run:feasibility", notice, "warn");
    this.runner.load(configs);
    const first = this.runner.labs.find(Boolean);
    const reference = first ? { t: first.referenceColumn("t"), yd: first.referenceColumn("yd") } : null;
    this.plots.configure({ slots: this.plotSlots(), endTime: this.runner.endTime, reference, keepView });
    this.stageErrorM = 0;
    this.stage.reset(this.plotSlots());
    this.lastMetrics = 0;
    this.renderMetrics();
    this.runner.setSpeed(this.state.speed);
    if (!first) this.onDone();
    else if (play) this.runner.play();
    this.updatePlayButton();
    this.updateStatus();
  }

  // What the plots draw of each slot that runs: its name, terms, estimates and bounds.
  plotSlots() {
    const slots = [];
    this.runner.labs.forEach((lab, i) => {
      if (!lab) return;
      const names = JSON.parse(lab.seriesNamesJson());
      slots.push({
        i,
        tag: SLOTS[i],
        short: this.slotPanels[i].name,
        terms: names.terms.map((n, index) => ({ index, ...splitName(n) })),
        estimates: names.estimates.map((n, index) => ({ index, ...splitName(n) })),
        observer: this.state.ctrl[i].type === "arc-lugre",
        bounds: projectionBounds(this.state.ctrl[i]),
      });
    });
    return slots;
  }

  // A slot's name changed (typed, or its gains): the legends and the table follow,
  // without restarting the run.
  relabel() {
    clearTimeout(this.relabelTimer);
    if (!this.runner.labs.some(Boolean)) return;
    this.plots.configure({ slots: this.plotSlots(), endTime: this.runner.endTime, reference: this.plots.reference, keepView: true });
    this.stage.slots = this.plotSlots();
    this.renderMetrics();
  }

  // Gains move under a slider: relabel once the hand stops.
  scheduleRelabel() {
    clearTimeout(this.relabelTimer);
    this.relabelTimer = setTimeout(() => this.relabel(), 400);
  }

  onFrame(done) {
    this.plots.update({ refreshTruth: done, onscreenOnly: !done });
    if (done || this.stage.visible) this.stage.draw(this.runner.labs, null, this.stageErrorM);
    // The figures are computed over the whole record (O(n)): refreshed a few times a
    // second, less often when a long record makes them costly.
    const now = performance.now();
    if (done || now - this.lastMetrics > Math.max(METRICS_EVERY_MS, 20 * this.metricsCost)) {
      this.renderMetrics();
      this.metricsCost = performance.now() - now;
      this.lastMetrics = performance.now();
    }
    this.updateStatus();
  }

  onDone() {
    if (!this.runner.finished()) return;
    this.judgeLesson();
    this.renderMetrics();
    this.stage.draw(this.runner.labs, null, this.stageErrorM);
    this.updatePlayButton();
    this.updateStatus();
    document.body.dataset.done = "1";
  }

  // The lesson's claim, judged by the core on both finished runs.
  judgeLesson() {
    const lesson = this.lessons?.current;
    const [a, b] = this.runner.labs;
    if (!lesson) return;
    if (!a || !b || this.runner.errors.some(Boolean)) {
      this.lessons.verdict({ held: false, claim: "A slot did not run to the end, so the claim cannot be judged.", explanation: lesson.why });
      return;
    }
    try {
      this.lessons.verdict(JSON.parse(api.lessonVerdictJson(lesson.id, a, b)));
    } catch (err) {
      this.lessons.verdict({ held: false, claim: `The claim could not be judged: ${err.message}.`, explanation: lesson.why });
    }
  }

  onFirstTrace() {
    if (this.firstTraceMs !== null) return;
    this.firstTraceMs = performance.now();
    performance.mark("arclab:first-trace");
    document.body.dataset.firstTraceMs = this.firstTraceMs.toFixed(1);
  }

  onSlotError(i, msg, t) {
    const tag = SLOTS[i];
    const who = `Slot ${tag} (${controllerLong(this.state.ctrl[i].type)})`;
    setMessage(
      `run:${i}`,
      t === null ? `${who} cannot start: ${msg}. ${hintFor(msg, tag)}` : `${who} stopped: ${msg}. ${hintFor(msg, tag)}`,
    );
  }

  // The window the figures cover: the plots' zoom (a lesson's window is a zoom), or null
  // for the whole run.
  figureWindow() {
    if (!this.plots?.zoomed) return null;
    return [this.plots.view.x0, this.plots.view.x1];
  }

  // Zoom and pan move the figures with them, once per frame.
  scheduleMetrics() {
    if (this.metricsPending || !this.runner) return;
    this.metricsPending = true;
    requestAnimationFrame(() => {
      this.metricsPending = false;
      this.renderMetrics();
    });
  }

  renderMetrics() {
    const preset = this.presets.find((p) => p.name === this.state.traj);
    const window = this.figureWindow();
    const slots = SLOTS.map((tag, i) => {
      const lab = this.runner.labs[i];
      let metrics = null;
      let status = "";
      if (lab) {
        metrics = lab.len() > 0 ? JSON.parse(window ? lab.metricsWindowJson(window[0], window[1]) : lab.metricsJson()) : null;
        if (this.runner.errors[i]) status = "(stopped)";
        else if (!lab.finished()) status = "(running)";
      } else {
        status = "(not run)";
      }
      const type = this.state.ctrl[i].type;
      return { tag, name: this.slotPanels[i].name, metrics, status, openLoop: type === "steps" };
    });
    this.metrics.render(slots, preset ? preset.reported : null, window);
    for (const s of slots) if (s.metrics && Number.isFinite(s.metrics.max_error_m)) this.stageErrorM = Math.max(this.stageErrorM, s.metrics.max_error_m);
    this.renderConvergence(slots.map((s) => s.metrics));
  }

  // Beside the estimate plot: did each estimate converge on the record so far (O(n) in
  // the core, refreshed with the figures).
  renderConvergence(metrics) {
    this.convergence.render(
      SLOTS.map((tag, i) => {
        const lab = this.runner.labs[i];
        const items = lab && lab.len() > 0 ? JSON.parse(lab.convergenceJson()) : null;
        return {
          tag,
          short: this.slotPanels[i].name,
          items,
          running: Boolean(lab && !lab.finished()),
          saturatedS: metrics[i]?.saturated_s ?? 0,
        };
      }),
    );
  }

  togglePlay() {
    if (this.runner.playing) {
      this.runner.pause();
      this.holdPaused = true;
    } else if (this.runner.finished()) {
      this.restart({ keepView: true, play: true });
    } else {
      this.holdPaused = false;
      this.runner.play();
    }
    this.updatePlayButton();
    this.updateStatus();
  }

  step() {
    const n = Number($("step-n").value);
    if (!Number.isInteger(n) || n < 1) {
      setMessage("step", `Step: “${$("step-n").value}” is not a whole number of samples. Type 1 or more.`);
      return;
    }
    clearMessage("step");
    if (this.runner.finished()) return;
    this.holdPaused = true;
    this.runner.step(n);
    this.updatePlayButton();
  }

  // A finished run's stage follows the plots' cursor (they share it); off the plots,
  // the end of the run.
  stageAtCursor(leave = false) {
    if (!this.runner.finished()) return;
    let t = null;
    if (!leave) {
      for (const u of this.plots.instances) {
        if (u.cursor.left >= 0) {
          t = u.posToVal(u.cursor.left, "x");
          break;
        }
      }
    }
    this.stage.draw(this.runner.labs, Number.isFinite(t) ? t : null, this.stageErrorM);
  }

  bindKeys() {
    $("plots").addEventListener("mousemove", () => this.stageAtCursor());
    $("plots").addEventListener("mouseleave", () => this.stageAtCursor(true));
    // Another shared link pasted into this tab: load its configuration. (The page's own
    // hash updates use history.replaceState, which fires no hashchange.)
    window.addEventListener("hashchange", () => location.reload());
    document.addEventListener("keydown", (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      const t = e.target;
      if (t instanceof HTMLInputElement || t instanceof HTMLSelectElement || t instanceof HTMLTextAreaElement) return;
      if (e.key === " " && !(t instanceof HTMLButtonElement)) {
        e.preventDefault();
        this.togglePlay();
      } else if (e.key === "r" || e.key === "R") {
        this.restart({ keepView: true, play: true });
      }
    });
  }

  // --- keep and share ------------------------------------------------------------

  async share() {
    const url = await this.store.persistNow();
    const input = $("share-url");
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
    this.store.replace(defaultState(api));
    this.restart();
  }

  fileStem() {
    return this.state.traj.replace(/[^a-z0-9-]/gi, "");
  }

  exportCsv(i) {
    const lab = this.runner.labs[i];
    if (!lab || lab.len() === 0) {
      setMessage("export", `Slot ${SLOTS[i]} has no samples to export yet: press Play first.`);
      return;
    }
    clearMessage("export");
    const name = `arclab-${this.fileStem()}-${SLOTS[i]}-${this.state.ctrl[i].type}.csv`;
    download(new Blob([lab.csv()], { type: "text/csv" }), name);
  }

  async exportPng() {
    const heading = `ARC Lab · ${PRESETS[this.state.traj] ?? CUSTOM_TRAJECTORIES[this.state.traj]?.label} · A ${this.slotPanels[0].name} vs B ${
      this.slotPanels[1].name
    } · t = ${this.runner.time.toFixed(3)} s`;
    try {
      const blob = await this.plots.exportPng(heading);
      download(blob, `arclab-${this.fileStem()}-plots.png`);
      clearMessage("export");
    } catch (err) {
      setMessage("export", `The PNG could not be made: ${err.message}.`);
    }
  }

  // Stable hooks for the end-to-end tests and the benchmark.
  exposeHooks() {
    const app = this;
    window.arclab = {
      get plots() {
        return app.plots.instances;
      },
      plot: (id) => app.plots.byId(id),
      state: () => clone(app.store.state),
      configs: () => app.runner.labs.map((l) => (l ? JSON.parse(l.configJson()) : null)),
      metrics: () => app.runner.labs.map((l) => (l ? JSON.parse(l.metricsJson()) : null)),
      // The figures the table shows (over its window) and that window ([t0, t1] or null).
      shownMetrics: () => {
        const w = app.figureWindow();
        return { window: w, metrics: app.runner.labs.map((l) => (l ? JSON.parse(w ? l.metricsWindowJson(w[0], w[1]) : l.metricsJson()) : null)) };
      },
      feasibility: () => clone(app.feasibility),
      lessons: () => app.lessons.lessons.map((l) => l.id),
      convergence: () => app.runner.labs.map((l) => (l ? JSON.parse(l.convergenceJson()) : null)),
      saturation: () => clone(app.plots.saturation),
      lengths: () => app.runner.labs.map((l) => (l ? l.len() : 0)),
      messages: () => messageTexts(),
      view: () => ({ ...app.plots.view }),
      setView: (a, b) => app.plots.setView(a, b),
      projector: (on) => app.setProjector(Boolean(on)),
      stage: () => (app.stage.last ? clone(app.stage.last) : null),
      shareUrl: () => app.store.persistNow(),
      frames: () => app.runner.frames,
      frameStats: () => ({ ...app.runner.stats }),
      redrawFromScratch: () => {
        app.plots.cache.clear();
        app.plots.update();
      },
    };
  }
}

// Loads the wasm core, then builds the page; main.js shows any failure in the page.
export async function start() {
  await init();
  (await import("./labels.js")).initLabels(api); // the core describes its controllers and presets
  performance.mark("arclab:wasm-ready");
  await new App().start();
}
