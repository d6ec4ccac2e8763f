// @ts-check
// The simulation sessions (one per slot: A, B and C when it is on) and the transport:
// every lab advances by the same number of samples in each animation frame, so they
// stay on one time axis.
// Real time: the samples of the elapsed wall time; 10x: ten times that; as fast as
// possible: as many as fit in a time budget per frame, then one redraw. That budget
// adapts so the whole frame (simulation, redraw, the browser's raster) keeps to about
// 60 frames per second: what the redraw leaves of a 16.7 ms frame goes to simulation.

const TARGET_FRAME_MS = 1000 / 60;
const MIN_BUDGET_MS = 2; // the simulation always moves on, however slow the redraw
const MAX_BUDGET_MS = 12;
const MAX_CHUNK = 500; // samples per advance call in "max" mode: keeps the budget check fine-grained
const MAX_WALL_STEP_S = 0.1; // a hidden tab's long pause does not become one giant step

/** @typedef {typeof import("../pkg/arclab.js")} Api */
/** @typedef {import("../pkg/arclab.js").Lab} Lab */
/** @typedef {import("./types.js").SimConfig} SimConfig */
/** @typedef {import("./types.js").ControllerConfig} ControllerConfig */

/**
 * What the runner tells the page.
 * @typedef {object} RunnerEvents
 * @property {(done: boolean) => void} onFrame samples ran: redraw (done: the run ended)
 * @property {(i: number, message: string, t: number | null) => void} onSlotError slot i stopped (t null: it could not start)
 * @property {() => void} onDone every slot finished
 */

export class Runner {
  /** @param {Api} wasm @param {RunnerEvents} events */
  constructor(wasm, { onFrame, onSlotError, onDone }) {
    this.wasm = wasm;
    this.onFrame = onFrame;
    this.onSlotError = onSlotError;
    this.onDone = onDone;
    /** @type {(Lab | null)[]} one per slot of the run loaded */
    this.labs = [];
    /** @type {(string | null)[]} */
    this.errors = [];
    // Whether each lab has finished (its end, or an error), as of its last advance: read
    // without asking the core (a gain edit asks whether the run goes on).
    /** @type {boolean[]} */
    this.ended = [];
    this.playing = false;
    this.speed = "realtime";
    this.acc = 0;
    /** @type {number | null} */
    this.last = null;
    this.raf = 0;
    this.frames = 0;
    this.stats = { frames: 0, advanceMs: 0, drawMs: 0, maxDrawMs: 0 }; // read by the benchmark
    this.budgetMs = 8; // simulation time per frame in "max" mode, adapted in tick()
    this.tick = this.tick.bind(this);
  }

  // Builds a session per SimConfig (one per slot); a slot whose config is rejected stays
  // empty and reports why, the others still run.
  /** @param {SimConfig[]} configs */
  load(configs) {
    this.stop();
    this.free();
    this.errors = configs.map(() => null);
    configs.forEach((cfg, i) => {
      try {
        const lab = new this.wasm.Lab(JSON.stringify(cfg));
        this.labs[i] = lab;
        this.errors[i] = null;
        this.ended[i] = lab.finished();
      } catch (err) {
        this.labs[i] = null;
        this.ended[i] = true;
        this.errors[i] = String(err?.message ?? err);
        this.onSlotError(i, this.errors[i], null);
      }
    });
    this.acc = 0;
    this.frames = 0;
    this.stats = { frames: 0, advanceMs: 0, drawMs: 0, maxDrawMs: 0 };
  }

  free() {
    for (const lab of this.labs) lab?.free();
    this.labs = [];
    this.ended = [];
  }

  get samplePeriod() {
    const lab = this.labs.find(Boolean);
    return lab ? lab.samplePeriodS() : 2e-4;
  }

  // The run's end time [s], from the longest slot.
  get endTime() {
    let t = 0;
    for (const lab of this.labs) if (lab) t = Math.max(t, (lab.totalSamples() - 1) * lab.samplePeriodS());
    return t > 0 ? t : 1;
  }

  get time() {
    let t = 0;
    for (const lab of this.labs) if (lab) t = Math.max(t, Math.max(0, lab.len() - 1) * lab.samplePeriodS());
    return t;
  }

  finished() {
    return this.ended.every(Boolean);
  }

  // Runs `n` more samples on every unfinished lab; a diverging lab keeps its record
  // up to the failure and reports the Rust message (it says when and why).
  /** @param {number} n */
  advance(n) {
    if (n <= 0) return;
    this.labs.forEach((lab, i) => {
      if (!lab || this.ended[i]) return;
      try {
        lab.advance(n);
      } catch (err) {
        this.errors[i] = String(err?.message ?? err);
        this.onSlotError(i, this.errors[i], lab.timeS());
      }
      this.ended[i] = lab.finished();
    });
  }

  /** @param {string} speed */
  setSpeed(speed) {
    this.speed = speed;
    this.acc = 0;
  }

  play() {
    if (this.finished()) return;
    this.playing = true;
    this.last = null;
    cancelAnimationFrame(this.raf);
    this.raf = requestAnimationFrame(this.tick);
  }

  pause() {
    this.playing = false;
    cancelAnimationFrame(this.raf);
  }

  stop() {
    this.pause();
  }

  /** @param {number} n */
  step(n) {
    this.pause();
    this.advance(n);
    this.onFrame(true);
    if (this.finished()) this.onDone();
  }

  // Live tuning: new gains for one slot's session while the run goes on, keeping its
  // state. One call to the core checks the controller and applies it; a refused one
  // throws the core's message and changes nothing. False when there is no run to tune
  // (the slot did not start, or every slot finished: the edit replays the run).
  /** @param {number} i @param {ControllerConfig} controller @returns {boolean} */
  retune(i, controller) {
    const lab = this.labs[i];
    if (!lab || this.finished()) return false;
    lab.retune(controller);
    return true;
  }

  /** @param {number} now */
  tick(now) {
    if (!this.playing) return;
    const frameMs = this.last === null ? null : now - this.last;
    const dt = frameMs === null ? 1 / 60 : Math.min(frameMs / 1000, MAX_WALL_STEP_S);
    this.last = now;
    const t0 = performance.now();
    if (this.speed === "max") {
      // Frame-rate feedback: a frame longer than the target (by the raster, or the
      // redraw) takes the excess off the next budget, a shorter one gives it back.
      if (frameMs !== null && frameMs < 250) {
        this.budgetMs = Math.min(MAX_BUDGET_MS, Math.max(MIN_BUDGET_MS, this.budgetMs + 0.5 * (TARGET_FRAME_MS + 1 - frameMs)));
      }
      while (!this.finished() && performance.now() - t0 < this.budgetMs) this.advance(MAX_CHUNK);
    } else {
      this.acc += (dt * (this.speed === "10x" ? 10 : 1)) / this.samplePeriod;
      const n = Math.floor(this.acc);
      this.acc -= n;
      this.advance(n);
    }
    this.frames++;
    const done = this.finished();
    const t1 = performance.now();
    this.onFrame(done);
    const t2 = performance.now();
    this.stats.frames++;
    this.stats.advanceMs += t1 - t0;
    this.stats.drawMs += t2 - t1;
    this.stats.maxDrawMs = Math.max(this.stats.maxDrawMs, t2 - t1);
    if (done) {
      this.playing = false;
      this.onDone();
    } else {
      this.raf = requestAnimationFrame(this.tick);
    }
  }
}
