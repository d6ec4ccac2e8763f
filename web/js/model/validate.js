// @ts-check
// A model checked as an engineer checks one, and then used: saved with its values and
// standard errors (the core's `arclab fit --save` file), judged on another record with
// nothing refitted (the core's `arclab compare`, and in that record's own loop when it
// names its controller), and opened in the lab as the stage DCARC and PID run on. Every
// number shown is the core's, formatted; the sentences about the loop are the core's.

import { encodeState } from "../state.js";
import { $, download, fmt, typeset } from "./dom.js";
import { loopError, regionText } from "./params.js";
import { mV, modelName, store } from "./store.js";

/** @typedef {(op: string, args?: object) => Promise<any>} Ask */
/** @typedef {(job: () => Promise<unknown>) => Promise<void>} Run */

/**
 * A saved model judged on this record (crate::identify::session::Validation, with the
 * saved model's source and effects).
 * @typedef {object} Validation
 * @property {{samples: number, fit_percent: number, residual_rms: number, floor_rms: number, floor_ratio: number,
 *   shares: [string, number][], regions: import("./types.js").Region[]}} comparison
 * @property {number} refit_residual_rms
 * @property {[import("./types.js").LoopFigures, import("./types.js").LoopFigures] | null} closed_loop
 * @property {{file: string, samples: number, fit_percent: number, heldout_rms: number}} source
 * @property {string[]} effects
 */

/** The model saved last on this page: its JSON and the record it came from. @type {{json: string, name: string} | null} */
let saved = null;

/** The force per volt for the lab, or undefined when empty; refused when not a number above 0. */
function labGain() {
  const raw = /** @type {HTMLInputElement} */ ($("lab-gain")).value.trim();
  if (raw === "") return undefined;
  const g = Number(raw);
  if (!(Number.isFinite(g) && g > 0)) throw new Error(`force per volt for the lab "${raw}" must be a number above 0, or empty for a record in volts`);
  return g;
}

/** @param {Validation} v @returns {string[]} the result in sentences, from the core's numbers */
export function validationText(v) {
  const c = v.comparison;
  const above = 100 * (c.residual_rms / v.refit_residual_rms - 1);
  const lines = [
    `The model ${modelName(v.effects)} fitted on ${v.source.file || "another record"} (held-out residual ${mV(v.source.heldout_rms)} there).`,
    `On this record, nothing refitted: fit ${fmt(c.fit_percent, 4)} %, residual RMS ${mV(c.residual_rms)} on ${c.samples} samples, ${fmt(c.floor_ratio, 3)}× this record's noise floor (${mV(c.floor_rms)}).`,
    `The same effects refitted here leave ${mV(v.refit_residual_rms)}: the saved model's residual is ${fmt(Math.abs(above), 2)} % ${above >= 0 ? "above" : "below"} it.`,
  ];
  lines.push(c.regions.length ? `Where it fails: ${c.regions.map(regionText).join("; ")}.` : "Where it fails: nowhere in particular.");
  if (v.closed_loop) {
    const [mine, refit] = v.closed_loop;
    lines.push(`In this record's own loop (${mine.controller}, on its yd): the saved model against the measured position ${loopError(mine)} RMS; refitted here ${loopError(refit)}. ${typeset(mine.words)}`);
  }
  return lines;
}

/** @param {Validation} v */
function drawValidation(v) {
  const box = $("validation");
  box.hidden = false;
  box.replaceChildren(
    ...validationText(v).map((t) => {
      const p = document.createElement("p");
      p.textContent = t;
      return p;
    }),
  );
  box.dataset.floorRatio = String(v.comparison.floor_ratio);
  if (v.closed_loop) box.dataset.loopCounts = String(v.closed_loop[0].position_error_counts ?? "");
}

/**
 * Wires the model tools to the worker: save, check a saved model here, open in the lab.
 * @param {Ask} ask @param {Run} run
 */
export function wireModelTools(ask, run) {
  $("save-model").addEventListener("click", () =>
    run(async () => {
      const { effects, info } = store.state;
      if (!store.state.current) throw new Error("no model yet: load a measurement first");
      const name = info?.name ?? "record";
      const json = await ask("saved", { effects, record: name });
      saved = { json, name };
      download(json, `model-${name.replace(/\.[^.]*$/, "")}-${effects.join("-") || "base"}.json`, "application/json");
      /** @type {HTMLButtonElement} */ ($("check-saved")).disabled = false;
      $("status").textContent = `model ${modelName(effects)} saved; load another record and check it there`;
    }),
  );
  $("check-saved").addEventListener("click", () =>
    run(async () => {
      if (!saved) throw new Error("no model saved on this page yet: save one, or load a model file");
      drawValidation(await ask("compare", { json: saved.json, source: saved.name }));
    }),
  );
  const file = $("model-file");
  file.addEventListener("change", () => {
    const f = file.files?.[0];
    file.value = "";
    if (!f) return;
    run(async () => {
      const json = await f.text();
      saved = { json, name: f.name };
      /** @type {HTMLButtonElement} */ ($("check-saved")).disabled = false;
      drawValidation(await ask("compare", { json, source: f.name }));
    });
  });
  $("open-lab").addEventListener("click", () =>
    run(async () => {
      if (!store.state.current) throw new Error("no model yet: load a measurement first");
      const rig = JSON.parse(await ask("labRig", { effects: store.state.effects, gain: labGain() }));
      const url = new URL(`index.html#s=${await encodeState({ rig })}`, location.href).href;
      const a = /** @type {HTMLAnchorElement} */ (/** @type {unknown} */ ($("lab-link")));
      a.href = url;
      a.hidden = false;
      a.textContent = `the lab with ${modelName(store.state.effects)} as its stage (mass ${fmt(rig.mass_v_s2_per_m, 4)} V s²/m)`;
      window.open(url, "_blank", "noopener");
    }),
  );
}
