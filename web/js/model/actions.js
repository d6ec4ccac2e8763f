// @ts-check
// What the model page does, in order: load a measurement (a file, or a mystery rig run
// by the core), fit the base model, show it, add or remove an effect and refit, move the
// motion window. Each asks the worker (client.js) and edits the store (store.js); one
// job at a time, its failure shown in the message area.

import { charts } from "./chartset.js";
import { $, download, fmt, typeset } from "./dom.js";
import { drawDiagnosis, drawFigures, drawLadder } from "./diagnosis.js";
import { drawFit } from "./fit.js";
import { busy, showMessage } from "./status.js";
import { renderSteps } from "./steps.js";
import { keyOf, mV, modelName, store } from "./store.js";
import { drawWhere } from "./where.js";

/** @typedef {import("./types.js").Info} Info */
/** @typedef {import("./types.js").Views} Views */
/** @typedef {import("./types.js").Detail} Detail */
/** @typedef {import("./types.js").Rung} Rung */
/** @typedef {import("./lesson.js").ModelLesson} ModelLesson */
/** @typedef {(op: string, args?: object) => Promise<any>} Ask a request to the worker */

const DETAIL_BUCKETS = 1500;

// One section per task, so the page answers input between them.
const yieldToPage = () => new Promise((ok) => setTimeout(ok, 0));

/**
 * The unit selectors and the force per volt, as the worker's load takes them; a force per
 * volt that is not a number above 0 is refused here with the field named.
 * @returns {{u: string, x: string, gain: number | undefined, cutoff: number | undefined}}
 */
function unitsChosen() {
  const raw = /** @type {HTMLInputElement} */ ($("u-gain")).value.trim();
  const gain = raw === "" ? undefined : Number(raw);
  if (gain !== undefined && !(Number.isFinite(gain) && gain > 0)) throw new Error(`force per volt "${raw}" must be a number of N/V above 0, or empty`);
  const rawCut = /** @type {HTMLInputElement} */ ($("cutoff")).value.trim();
  const cutoff = rawCut === "" ? undefined : Number(rawCut);
  if (cutoff !== undefined && !(Number.isFinite(cutoff) && cutoff > 0)) throw new Error(`cut-off "${rawCut}" must be a number of Hz above 0, or empty for 50 Hz`);
  return { u: $("u-unit").value, x: $("x-unit").value, gain, cutoff };
}

export class ModelActions {
  /** @param {Ask} ask @param {() => ModelLesson | null} lesson */
  constructor(ask, lesson) {
    this.ask = ask;
    this.lesson = lesson;
    this.working = false;
    this.reloadPending = false;
    /** @param {string[]} effects */
    this.setModelFn = (effects) => this.setModel(effects);
  }

  // Runs one job at a time; its error is shown, the busy line cleared.
  /** @param {() => Promise<unknown>} job */
  async run(job) {
    if (this.working) return;
    this.working = true;
    try {
      await job();
    } catch (err) {
      showMessage(String(err?.message ?? err));
      $("status").textContent = "error: see the message";
    } finally {
      busy("");
      this.working = false;
    }
  }

  // The views of a model, and the ladder's rungs of its prefixes not fitted yet.
  /** @param {string[]} effects @returns {Promise<Views>} */
  async analyse(effects) {
    busy(`fitting ${modelName(effects)}`);
    /** @type {Views} */
    const views = await this.ask("analyse", { effects, window_s: store.state.windowS });
    const s = views.summary;
    this.setRung(effects, { heldout_rms_v: s.heldout_rms_v, residual_rms_v: s.residual_rms_v, fit_percent: s.force_fit_percent });
    for (let i = 0; i < effects.length; i++) {
      const pre = effects.slice(0, i);
      if (!store.state.rungs.has(keyOf(pre))) {
        /** @type {Rung} */
        const r = await this.ask("rung", { effects: pre });
        this.setRung(pre, { ...r, fit_percent: r.fit_percent });
      }
    }
    return views;
  }

  /** @param {string[]} effects @param {Rung} rung */
  setRung(effects, rung) {
    store.edit({ part: "rung" }, (d) => {
      d.rungs = new Map(d.rungs).set(keyOf(effects), rung);
    });
  }

  /** A new model, fitted and shown. @param {string[]} effects @param {{keepPrevious?: boolean}} [opts] */
  setModel(effects, { keepPrevious = false } = {}) {
    return this.run(async () => {
      const views = await this.analyse(effects);
      store.edit({ part: "analysis" }, (d) => {
        if (d.current && !keepPrevious) d.previous = { effects: d.effects, views: d.current, detail: null };
        d.effects = effects;
        d.current = views;
      });
      await this.render(views);
    });
  }

  /** @param {Views} views */
  async render(views) {
    for (const id of ["fit-panel", "diag-panel", "where-panel"]) $(id).hidden = false;
    drawFigures(this.setModelFn);
    drawFit();
    await yieldToPage();
    drawDiagnosis(this.setModelFn);
    drawLadder();
    await yieldToPage();
    drawWhere();
    await yieldToPage();
    await this.loadDetail();
    showMessage("");
    const { effects, rungs } = store.state;
    // The status line is the page's polite live region: it says the verdict too.
    const named = views.diagnosis.verdict;
    $("status").textContent = `${modelName(effects)}: analysed in ${fmt(views.analyse_ms / 1000, 2)} s in the worker; verdict: ${named == null ? "none" : `${named} is missing`}`;
    const base = rungs.get(keyOf([]));
    this.lesson()?.update(effects, views.diagnosis, base?.heldout_rms_v ?? views.diagnosis.fit.heldout_rms, mV);
    document.body.dataset.analyseMs = String(views.analyse_ms);
    document.body.dataset.ready = String(Number(document.body.dataset.ready) + 1);
  }

  // The motion window the inputs choose: [from, to] within the record.
  detailRange() {
    const current = store.state.current;
    if (!current) return [0, 0];
    const ts = current.overview.t_s;
    const t0 = ts[0];
    const t1 = ts[ts.length - 1];
    const span = Number($("span").value) || t1 - t0;
    const from = t0 + Number($("from").value) * Math.max(0, t1 - t0 - span);
    $("from-out").textContent = `${fmt(from, 3)} s`;
    return [from, Math.min(t1, from + span)];
  }

  // The motion of the current model (and the previous one) over the window.
  async loadDetail() {
    const [a, b] = this.detailRange();
    const { effects, previous, windowS } = store.state;
    /** @param {string[]} eff @returns {Promise<Detail>} */
    const detail = (eff) => this.ask("detail", { effects: eff, window_s: windowS, t0: a, t1: b, buckets: DETAIL_BUCKETS });
    const mine = await detail(effects);
    const theirs = previous ? await detail(previous.effects) : null;
    store.edit({ part: "detail" }, (d) => {
      d.detail = mine;
      if (d.previous) d.previous = { ...d.previous, detail: theirs };
    });
  }

  /** @param {Info} info */
  showInfo(info) {
    const unit = info.force_unit ?? "V";
    if (unit !== store.state.unit) {
      store.edit({ part: "units" }, (d) => {
        d.unit = unit;
      });
    }
    // The previous file's defects do not belong to this one (its analysis redraws them).
    const rec = $("record-defects");
    rec.hidden = true;
    rec.replaceChildren();
    const el = $("info");
    el.replaceChildren();
    const h = document.createElement("strong");
    h.textContent = info.name;
    const p = document.createElement("span");
    p.className = "note";
    p.textContent = `${info.samples.toLocaleString("en")} samples, ${fmt(info.duration_s, 4)} s at ${fmt(info.sample_rate_hz, 4)} Hz, travel ${fmt(info.range_m * 1e3)} mm${info.has_yd ? ", with yd" : ""}${info.has_v ? ", with v" : ""}; loaded in ${fmt(info.load_ms / 1000, 2)} s. ${info.comments.length ? "“" + typeset(info.comments.join(" · ")) + "”" : ""}`;
    el.append(h, p);
    document.body.dataset.loadMs = String(info.load_ms);
  }

  // A measurement loaded: a step experiment is read as one; a motion is fitted from the base.
  /** @param {Info} info */
  async loaded(info) {
    if (info.kind === "steps" && info.steps) {
      const { samples, duration_s, sample_rate_hz, range_m, comments } = info.steps;
      this.showInfo({ ...info, samples, duration_s, sample_rate_hz, range_m, comments });
      store.edit({ part: "load" }, (d) => {
        d.info = info;
        d.current = null;
      });
      renderSteps(info, charts);
      return;
    }
    $("steps-panel").hidden = true;
    store.edit({ part: "load" }, (d) => {
      d.info = info;
      d.rungs = new Map();
      d.previous = null;
      d.current = null;
      d.effects = [];
    });
    this.showInfo(info);
    const views = await this.analyse([]);
    store.edit({ part: "analysis" }, (d) => {
      d.current = views;
    });
    await this.render(views);
  }

  // A change of the unit selectors reads the last file again, once the load under way
  // (if any) is done, so the page always ends with the units the selectors show.
  reloadWithUnits() {
    const file = store.state.file;
    if (!file) return;
    if (this.working) {
      this.reloadPending = true;
      return;
    }
    this.loadFile(file).then(() => {
      if (this.reloadPending) {
        this.reloadPending = false;
        this.reloadWithUnits();
      }
    });
  }

  /** @param {File} file */
  loadFile(file) {
    store.edit({ part: "file" }, (d) => {
      d.file = file;
    });
    return this.run(async () => {
      showMessage("");
      busy(`reading ${file.name}`);
      const info = await this.ask("load", { file, units: unitsChosen() });
      await this.loaded(info);
    });
  }

  // The mystery rig the inputs choose (or one drawn from the seed, its name hidden).
  mysteryArgs() {
    const n = Number($("seed").value);
    if (!Number.isInteger(n) || n < 0 || n > 4294967295) throw new Error(`seed "${$("seed").value}" must be a whole number from 0 to 4294967295`);
    const seed = n;
    const name = $("mystery").value;
    const experiment = $("experiment").value;
    const what = experiment === "steps" ? ", input steps" : "";
    return name === "drawn"
      ? { seed, experiment, label: `mystery drawn from seed ${seed}${what}` }
      : { name, seed, experiment, label: `mystery rig “${name}”, seed ${seed}${what}` };
  }

  loadMystery() {
    return this.run(async () => {
      showMessage("");
      const args = this.mysteryArgs();
      // The lab's own record: its units are known; the cut-off field applies.
      const out = await this.ask("mystery", { ...args, load: true, units: { cutoff: unitsChosen().cutoff } });
      await this.loaded(out.info);
    });
  }

  downloadMystery() {
    return this.run(async () => {
      const args = this.mysteryArgs();
      const out = await this.ask("mystery", args);
      download(out.csv, `mystery-${args.seed}-${Math.random().toString(36).slice(2, 7)}.csv`);
      $("status").textContent = "mystery measurement downloaded (t, u, x, yd only)";
    });
  }

  // A new motion window: the model refitted with it, the previous model kept.
  /** @param {number} windowS */
  setWindow(windowS) {
    store.edit({ part: "window" }, (d) => {
      d.windowS = windowS;
    });
    if (store.state.current) this.setModel(store.state.effects, { keepPrevious: true });
  }
}

