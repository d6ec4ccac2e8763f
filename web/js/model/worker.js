// @ts-check
// The model page's worker: parsing, filtering, fitting and diagnosing run here, so a
// file of a million rows never freezes the page. One request at a time; every answer
// carries the request's id; progress messages name the phase.
//
// Requests: {id, op: "load", file | csv, name} · {id, op: "mystery", name | seed,
// experiment: "sweep" | "steps", load}
// · {id, op: "analyse", effects, window_s} · {id, op: "detail", effects, window_s, t0, t1,
// buckets} · {id, op: "rung", effects} · {id, op: "saved", effects, record} · {id, op:
// "labRig", effects, gain} · {id, op: "compare", json, source}.

import init, {
  ModelSession,
  drawnMysteryCsv,
  mysteryCsv,
  mysteryNamesJson,
  mysteryStepsCsv,
} from "../../pkg/arclab.js";

/**
 * A request (see the header).
 * @typedef {{id: number, op: string, file?: File, csv?: string, name?: string,
 *   units?: {u?: string, x?: string, gain?: number, cutoff?: number},
 *   seed?: number, experiment?: string, load?: boolean, label?: string, effects?: string[], window_s?: number,
 *   t0?: number, t1?: number, buckets?: number, record?: string, gain?: number, json?: string, source?: string}} Request
 */

/** The worker's side of the channel (the page is type-checked against the DOM's types). */
const scope = /** @type {{postMessage(message: unknown): void, onmessage: ((e: MessageEvent<Request>) => void) | null}} */ (
  /** @type {unknown} */ (self)
);

/** @type {ModelSession | null} */
let session = null;
const ready = init();

/** @param {number} id @param {string} phase */
const progress = (id, phase) => scope.postMessage({ id, progress: phase });

// The core reads at most 4 million samples; a file above 1 GB is refused before it is
// read into the tab (measurement::MAX_FILE_BYTES).
const MAX_FILE_BYTES = 1e9;

/** @param {number} id @param {string} text @param {string} name @param {{u?: string, x?: string, gain?: number, cutoff?: number}} [units] */
function load(id, text, name, units = {}) {
  progress(id, `parsing ${name} (${(text.length / 1e6).toFixed(1)} MB) and filtering`);
  const t = performance.now();
  const next = ModelSession.withUnits(text, units.u || undefined, units.x || undefined, undefined, units.gain, units.cutoff);
  if (next.isSteps()) {
    // A carriage at rest under input steps is the presliding experiment: read it as
    // one (the motion fits have nothing to fit). A failure keeps the loaded session.
    progress(id, "reading the input steps (presliding experiment)");
    let steps;
    try {
      steps = JSON.parse(next.stepsJson());
    } finally {
      next.free();
    }
    session?.free();
    session = null;
    return { kind: "steps", name, steps, load_ms: performance.now() - t };
  }
  session?.free();
  session = next;
  const info = JSON.parse(session.infoJson());
  return { kind: "motion", ...info, name, load_ms: performance.now() - t };
}

/** @param {Request} msg */
async function handle(msg) {
  const { id, op } = msg;
  await ready;
  switch (op) {
    case "names":
      return JSON.parse(mysteryNamesJson());
    case "load": {
      let text = msg.csv;
      if (msg.file) {
        if (msg.file.size > MAX_FILE_BYTES) {
          throw new Error(
            `${msg.file.name}: ${(msg.file.size / 1e9).toFixed(1)} GB; files above 1 GB are not read (4 million samples at most): cut the log to the moves of interest or decimate it`,
          );
        }
        progress(id, `reading ${msg.file.name} (${(msg.file.size / 1e6).toFixed(1)} MB)`);
        text = await msg.file.text();
      }
      return load(id, text, msg.name ?? msg.file?.name ?? "data", msg.units);
    }
    case "mystery": {
      progress(id, "running the mystery rig's experiment");
      const seed = msg.seed >>> 0;
      const csv =
        msg.experiment === "steps"
          ? mysteryStepsCsv(msg.name ?? "drawn", seed)
          : msg.name
            ? mysteryCsv(msg.name, seed)
            : drawnMysteryCsv(seed);
      /** @type {{csv: string, info?: ReturnType<typeof load>}} */
      const out = { csv };
      if (msg.load) out.info = load(id, csv, /** @type {string} */ (msg.label), msg.units);
      return out;
    }
    case "analyse": {
      if (!session) throw new Error("no measurement loaded");
      progress(id, `fitting the model and diagnosing ${msg.effects.length ? "base + " + msg.effects.join(" + ") : "the base model"}`);
      const t = performance.now();
      const json = session.analyse(JSON.stringify(msg.effects), msg.window_s);
      const views = JSON.parse(json);
      views.analyse_ms = performance.now() - t;
      return views;
    }
    case "detail": {
      if (!session) throw new Error("no measurement loaded");
      return JSON.parse(session.detail(JSON.stringify(msg.effects), msg.window_s, msg.t0, msg.t1, msg.buckets));
    }
    case "rung": {
      if (!session) throw new Error("no measurement loaded");
      progress(id, `fitting base + ${msg.effects.join(" + ")}`);
      return JSON.parse(session.rung(JSON.stringify(msg.effects)));
    }
    case "saved": {
      if (!session) throw new Error("no measurement loaded");
      return session.savedModelJson(JSON.stringify(msg.effects), msg.record ?? "");
    }
    case "labRig": {
      if (!session) throw new Error("no measurement loaded");
      return session.labRigJson(JSON.stringify(msg.effects), msg.gain);
    }
    case "compare": {
      if (!session) throw new Error("no measurement loaded");
      progress(id, "judging the saved model on this record (and refitting its effects for reference)");
      return JSON.parse(session.compareJson(msg.json ?? "", msg.source ?? "model file"));
    }
    default:
      throw new Error(`unknown request ${op}`);
  }
}

let queue = Promise.resolve();
scope.onmessage = (/** @type {MessageEvent<Request>} */ e) => {
  const msg = e.data;
  queue = queue.then(async () => {
    try {
      const result = await handle(msg);
      scope.postMessage({ id: msg.id, ok: true, result });
    } catch (err) {
      scope.postMessage({ id: msg.id, ok: false, error: String(err?.message ?? err) });
    }
  });
};
