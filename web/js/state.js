// @ts-check
// The page's whole configuration as one plain object (trajectory, rig, sensor, the
// slots' controllers, speed) and how it travels: into a SimConfig per slot, into the URL
// hash (so a copied link reproduces the run) and into localStorage (so a reload
// resumes the last session).

import { CUSTOM_TRAJECTORIES as CUSTOM } from "./labels.js";

/** @typedef {typeof import("../pkg/arclab.js")} Api */
/** @typedef {import("./types.js").State} State */
/** @typedef {import("./types.js").SimConfig} SimConfig */
/** @typedef {import("./types.js").ControllerConfig} ControllerConfig */
/** @typedef {import("./types.js").Names} Names */

/** The custom trajectories by choice (labels.js). @type {Record<string, {type: string, label: string} | undefined>} */
const CUSTOM_TRAJECTORIES = CUSTOM;

export const SPEEDS = { realtime: "Real time", "10x": "10× real time", max: "As fast as possible" };
// The slots the page can run, by tag: A and B always, C when it is turned on (a third
// controller on the same rig and reference). A state's slots are its `ctrl` entries:
// `ctrl.length` of them, MIN_SLOTS to SLOTS.length.
export const SLOTS = ["A", "B", "C"];
export const MIN_SLOTS = 2;
// The controller a slot gets when it is turned on: slot C's is ARC with the LuGre
// observer, so A, B and C run the three controllers of the paper.
const ADDED_CONTROLLER = "arc-lugre";
const STORAGE_KEY = "arclab.session.v1";
const BAD_STORAGE_KEY = "arclab.session.v1.unreadable";

// The longest run the page starts, per slot: 1.2 million samples (240 s at 5 kHz), a
// record of 250 MB per slot (26 columns of f64), 750 MB for three: a browser tab stays
// responsive. The core's own limit (1 GB, crate::sim::MAX_SAMPLES) is for the CLI.
export const PAGE_MAX_SAMPLES = 1_200_000;
const RECORD_BYTES_PER_SAMPLE = 26 * 8;
// A link's state: at most this many characters of token, and of JSON once inflated.
const MAX_TOKEN_CHARS = 100_000;
const MAX_STATE_BYTES = 1_000_000;

// Checks one slot's SimConfig with the core, and against the page's run length; throws
// an Error whose message names the value to change.
/** @param {Api} wasm @param {SimConfig} cfg @returns {number} the run's samples */
export function checkConfig(wasm, cfg) {
  const n = wasm.sampleCount(JSON.stringify(cfg));
  if (n > PAGE_MAX_SAMPLES) {
    const rate = cfg.sensor?.sample_rate_hz ?? 5000;
    const seconds = n / rate;
    throw new Error(
      `this run is ${seconds.toPrecision(4)} s at ${rate} Hz, ${n.toLocaleString("en")} samples per slot (${((n * RECORD_BYTES_PER_SAMPLE) / 1e6).toFixed(0)} MB each); the page runs at most ${PAGE_MAX_SAMPLES.toLocaleString("en")} samples (${(PAGE_MAX_SAMPLES / rate).toPrecision(3)} s at ${rate} Hz) so the tab stays responsive: shorten the trajectory (fewer cycles, a higher v max) or lower sensor.sample_rate_hz; \`arclab simulate\` runs longer ones`,
    );
  }
  return n;
}
const VERSION = 1;

/** A deep copy of plain JSON data. @template T @param {T} v @returns {T} */
export const clone = (v) => JSON.parse(JSON.stringify(v));
/** @param {unknown} v @returns {v is Record<string, any>} */
const isObj = (v) => v !== null && typeof v === "object" && !Array.isArray(v);

// Dotted paths as the schemas give them: "gamma.3", "harmonics.0.amplitude".
/** @param {any} obj @param {string} key @returns {any} */
export function getPath(obj, key) {
  return key.split(".").reduce((/** @type {any} */ node, seg) => (node == null ? undefined : node[seg]), obj);
}

/** @param {any} obj @param {string} key @param {unknown} value */
export function setPath(obj, key, value) {
  const segs = key.split(".");
  let node = obj;
  for (const seg of segs.slice(0, -1)) node = node[seg];
  node[segs[segs.length - 1]] = value;
}

// Values of `over` replace those of `base`, recursively for objects; arrays of
// numbers are replaced whole. Keeps fields a shared link from an older page lacks.
/** @param {any} base @param {any} over @returns {any} */
function deepMerge(base, over) {
  if (!isObj(base) || !isObj(over)) return over === undefined ? base : over;
  const out = { ...base };
  for (const [k, v] of Object.entries(over)) out[k] = k in base ? deepMerge(base[k], v) : v;
  return out;
}

/** The paper's defaults. @param {Api} wasm @returns {State} */
export function defaultState(wasm) {
  /** @type {SimConfig} */
  const cfg = JSON.parse(wasm.defaultConfigJson("paper-high-speed", "dcarc"));
  return {
    v: VERSION,
    traj: "paper-high-speed",
    trajectory: cfg.trajectory,
    sensor: cfg.sensor,
    metrics: cfg.metrics,
    rig: cfg.rig,
    substeps: cfg.substeps,
    ctrl: [cfg.controller, JSON.parse(wasm.defaultControllerJson("pid"))],
    slotNames: ["", ""], // a name typed for a slot's variant ("" : named from its gains)
    speed: "realtime",
  };
}

// The SimConfig of slot i: the slots share everything but the controller.
/** @param {State} state @param {number} i @param {ControllerConfig} [controller] @returns {SimConfig} */
export function slotConfig(state, i, controller = state.ctrl[i]) {
  return {
    rig: state.rig,
    sensor: state.sensor,
    trajectory: state.trajectory,
    controller,
    substeps: state.substeps,
    duration_s: null,
    metrics: state.metrics,
  };
}

// The gains a preset sets for a controller type beyond its defaults, {key: value}
// (the excitation run's adaptation rates Γ); {} for a custom trajectory.
/** @param {string} choice @param {string} type @param {Api} wasm @returns {Record<string, unknown>} */
export function presetGains(choice, type, wasm) {
  if (CUSTOM_TRAJECTORIES[choice]) return {};
  try {
    const preset = JSON.parse(wasm.defaultConfigJson(choice, type)).controller;
    const plain = JSON.parse(wasm.defaultControllerJson(type));
    /** @type {Record<string, unknown>} */
    const out = {};
    for (const [k, v] of Object.entries(preset)) if (JSON.stringify(v) !== JSON.stringify(plain[k])) out[k] = v;
    return out;
  } catch {
    return {};
  }
}

// A controller's default gains on the run `choice`: the paper's, plus what the preset sets.
/** @param {string} choice @param {string} type @param {Api} wasm @returns {ControllerConfig} */
export function controllerFor(choice, type, wasm) {
  return { ...JSON.parse(wasm.defaultControllerJson(type)), ...clone(presetGains(choice, type, wasm)) };
}

// Turns the slots after the first `n` off, or turns slots on up to `n`, each with its
// default controller on this run (slot C: ARC-LuGre) and no typed name.
/** @param {State} state @param {number} n @param {Api} wasm */
export function setSlotCount(state, n, wasm) {
  const count = Math.min(SLOTS.length, Math.max(MIN_SLOTS, n));
  state.ctrl = state.ctrl.slice(0, count);
  while (state.ctrl.length < count) state.ctrl.push(controllerFor(state.traj, ADDED_CONTROLLER, wasm));
  state.slotNames = state.ctrl.map((_, i) => state.slotNames[i] ?? "");
}

// The paper's three controllers side by side: A PID, B DCARC, C ARC-LuGre, each with its
// default gains on this run (as when each is picked), the typed names cleared.
export const THREE_CONTROLLERS = ["pid", "dcarc", ADDED_CONTROLLER];
/** @param {State} state @param {Api} wasm */
export function setThreeControllers(state, wasm) {
  state.ctrl = THREE_CONTROLLERS.map((type) => controllerFor(state.traj, type, wasm));
  state.slotNames = state.ctrl.map(() => "");
}

/** @param {string} k */
const gainName = (k) => (k === "gamma" ? "the adaptation rates Γ" : k);
/** @param {unknown} v */
const showValue = (v) => (Array.isArray(v) ? `[${v.join(", ")}]` : String(v));

// Picking a paper run brings its trajectory, sensor and figure settings (the rig and
// the controllers stay as they are, but for gains the preset itself sets, such as the
// excitation run's Γ; leaving that preset restores the defaults of those gains unless
// they were edited); a custom one starts from the current motion. Returns
// [{i, text}]: the slots whose gains the choice changed, in words.
/** @param {State} state @param {string} choice @param {Api} wasm @returns {{i: number, text: string}[]} */
export function chooseTrajectory(state, choice, wasm) {
  /** @type {{i: number, text: string}[]} */
  const notes = [];
  const prev = state.traj;
  state.ctrl.forEach((ctrl, i) => {
    const before = presetGains(prev, ctrl.type, wasm);
    const after = presetGains(choice, ctrl.type, wasm);
    const plain = JSON.parse(wasm.defaultControllerJson(ctrl.type));
    const changed = [];
    // Editing the same motion as a custom one keeps them.
    const keep = Boolean(CUSTOM_TRAJECTORIES[choice]);
    for (const [k, v] of Object.entries(before)) {
      if (keep || k in after || JSON.stringify(ctrl[k]) !== JSON.stringify(v)) continue;
      ctrl[k] = clone(plain[k]);
      changed.push(`${gainName(k)} back to the paper's ${showValue(plain[k])}`);
    }
    for (const [k, v] of Object.entries(after)) {
      if (JSON.stringify(ctrl[k]) === JSON.stringify(v)) continue;
      ctrl[k] = clone(v);
      changed.push(`${gainName(k)} = ${showValue(v)}`);
    }
    if (changed.length) notes.push({ i, text: `this run sets ${changed.join(", ")} (the preset's own gains).` });
  });
  const custom = CUSTOM_TRAJECTORIES[choice];
  if (!custom) {
    const cfg = JSON.parse(wasm.defaultConfigJson(choice, "pid"));
    state.traj = choice;
    state.trajectory = cfg.trajectory;
    state.sensor = cfg.sensor;
    state.metrics = cfg.metrics;
    return notes;
  }
  const cur = state.trajectory;
  const ptp = cur.type === "trapezoid" || cur.type === "s-curve";
  const base = ptp
    ? {
        start_m: cur.start_m,
        distance_m: cur.distance_m,
        vmax_mps: cur.vmax_mps,
        amax_mps2: cur.amax_mps2,
        dwell_s: cur.dwell_s,
        cycles: cur.cycles,
      }
    : { start_m: -0.2, distance_m: 0.4, vmax_mps: 2, amax_mps2: 45, dwell_s: 0.4, cycles: 2 };
  state.traj = choice;
  if (custom.type === "trapezoid") state.trajectory = { type: "trapezoid", ...base };
  else if (custom.type === "s-curve")
    state.trajectory = { type: "s-curve", ...base, jmax_mps3: cur.jmax_mps3 ?? 5000 };
  else if (custom.type === "hold")
    state.trajectory = cur.type === "hold" ? { ...cur } : { type: "hold", position_m: 0, duration_s: 14.6 };
  else
    state.trajectory =
      cur.type === "sine" ? { ...cur } : { type: "sine", center_m: 0, amplitude_m: 0.05, freq_hz: 1, cycles: 3 };
  return notes;
}

// Turns whatever a link or storage held into a complete, valid state, or throws
// with the Rust message naming the offending field.
/** @param {unknown} raw @param {Api} wasm @returns {State} */
export function normalizeState(raw, wasm) {
  if (!isObj(raw)) throw new Error("the saved settings are not an object");
  /** @type {Names} */
  const names = JSON.parse(wasm.namesJson());
  const d = defaultState(wasm);
  const s = clone(d);
  const known = [...names.presets, ...Object.keys(CUSTOM_TRAJECTORIES)];
  if (typeof raw.traj === "string" && known.includes(raw.traj)) s.traj = raw.traj;
  if (isObj(raw.trajectory)) s.trajectory = /** @type {import("./types.js").TrajectoryConfig} */ (raw.trajectory);
  if (isObj(raw.sensor)) s.sensor = deepMerge(d.sensor, raw.sensor);
  if (isObj(raw.metrics)) s.metrics = deepMerge(d.metrics, raw.metrics);
  if (Number.isInteger(raw.substeps)) s.substeps = raw.substeps;
  if (isObj(raw.rig)) {
    s.rig = deepMerge(d.rig, { ...raw.rig, effects: d.rig.effects });
    if (Array.isArray(raw.rig.effects)) {
      s.rig.effects = raw.rig.effects
        .filter((e) => isObj(e) && names.effects.includes(e.type))
        .map((e) => {
          const merged = deepMerge(JSON.parse(wasm.typicalEffectJson(e.type)), e);
          if (isObj(e.damping)) merged.damping = e.damping; // a tagged enum: take it whole
          return merged;
        });
    }
  }
  // As many slots as the link had (an older link: two), MIN_SLOTS to SLOTS.length.
  if (Array.isArray(raw.ctrl)) {
    const n = Math.min(SLOTS.length, Math.max(MIN_SLOTS, raw.ctrl.length));
    s.ctrl = Array.from({ length: n }, (_, i) => {
      const c = raw.ctrl[i];
      if (!isObj(c) || !names.controllers.includes(c.type)) return d.ctrl[i] ?? controllerFor(s.traj, ADDED_CONTROLLER, wasm);
      return deepMerge(JSON.parse(wasm.defaultControllerJson(c.type)), c);
    });
  }
  if (typeof raw.speed === "string" && raw.speed in SPEEDS) s.speed = raw.speed;
  const typed = Array.isArray(raw.slotNames) ? raw.slotNames : [];
  s.slotNames = s.ctrl.map((_, i) => (typeof typed[i] === "string" ? typed[i].replace(/\s+/g, " ").trim().slice(0, 40) : ""));
  s.ctrl.forEach((_, i) => checkConfig(wasm, slotConfig(s, i)));
  return s;
}

// --- URL hash: "#s=z.<base64url of deflate-raw JSON>" (or "j." for plain JSON where
// CompressionStream is missing). Compressed, a full state is about 600 characters.

/** @param {Uint8Array} bytes */
function toB64url(bytes) {
  let bin = "";
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

/** @param {string} text */
function fromB64url(text) {
  const bin = atob(text.replace(/-/g, "+").replace(/_/g, "/"));
  return Uint8Array.from(bin, (c) => c.charCodeAt(0));
}

/** @param {BlobPart} bytes @param {CompressionStream | DecompressionStream} stream */
async function pipe(bytes, stream) {
  const out = new Response(new Blob([bytes]).stream().pipeThrough(stream));
  return new Uint8Array(await out.arrayBuffer());
}

/** A state (or an exercise) as a link's token. @param {unknown} state */
export async function encodeState(state) {
  const bytes = new TextEncoder().encode(JSON.stringify(state));
  if (typeof CompressionStream === "function") {
    return `z.${toB64url(await pipe(bytes, new CompressionStream("deflate-raw")))}`;
  }
  return `j.${toB64url(bytes)}`;
}

// Inflates at most `limit` bytes; a longer result (a link crafted to inflate to
// gigabytes) is refused before it is held.
/** @param {BlobPart} bytes @param {number} limit */
async function inflate(bytes, limit) {
  const reader = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate-raw")).getReader();
  const parts = [];
  let size = 0;
  for (;;) {
    let chunk;
    try {
      chunk = await reader.read();
    } catch {
      throw new Error("the compressed data is cut short or damaged (was the link copied whole?)");
    }
    if (chunk.done) break;
    size += chunk.value.length;
    if (size > limit) {
      await reader.cancel();
      throw new Error(`it inflates to more than ${limit / 1e6} MB, far more than a configuration`);
    }
    parts.push(chunk.value);
  }
  const out = new Uint8Array(size);
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

/** A link's state, as it was written (not yet normalized). @param {string} token @returns {Promise<unknown>} */
export async function decodeState(token) {
  if (token.length > MAX_TOKEN_CHARS) throw new Error(`it is ${token.length.toLocaleString("en")} characters long, more than the ${MAX_TOKEN_CHARS.toLocaleString("en")} a configuration takes`);
  const [kind, body] = [token.slice(0, 2), token.slice(2)];
  if (kind !== "z." && kind !== "j.") throw new Error(`unknown link format “${token.slice(0, 8)}”: a link made by this page starts #s=z. or #s=j.`);
  let bytes;
  try {
    bytes = fromB64url(body);
  } catch {
    throw new Error("it holds characters a link made by this page never has (edited by hand?)");
  }
  if (kind === "z.") bytes = await inflate(bytes, MAX_STATE_BYTES);
  else if (bytes.length > MAX_STATE_BYTES) throw new Error(`it holds more than ${MAX_STATE_BYTES / 1e6} MB, far more than a configuration`);
  let text;
  try {
    text = new TextDecoder("utf-8", { fatal: true }).decode(bytes);
  } catch {
    throw new Error("its content is not text (cut short or edited by hand?)");
  }
  try {
    return JSON.parse(text);
  } catch (err) {
    throw new Error(`its content is not valid JSON (${String(err.message).slice(0, 120)})`);
  }
}

// --- Sealing: what an exercise hides (the rig of a "what changed?" exercise) leaves the
// page sealed, not as readable JSON: in the students' link, in their Copy link and in
// their saved session. The seal is a keystream (xorshift32 from a random salt) over the
// JSON, so decoding a link as the page decodes a state (decodeState) shows no hidden
// value; the page unseals it only when the exercise that hides it is open
// (exercise.js, unsealHidden). It is a classroom seal, not encryption: a student who
// reads this code can undo it. The lecturer's own link carries the values plainly.

/** @param {number} salt @param {Uint8Array} bytes */
function xorStream(salt, bytes) {
  let x = salt >>> 0 || 0x9e3779b9;
  const out = new Uint8Array(bytes.length);
  for (let i = 0; i < bytes.length; i++) {
    x ^= x << 13;
    x >>>= 0;
    x ^= x >>> 17;
    x ^= x << 5;
    x >>>= 0;
    out[i] = bytes[i] ^ (x & 0xff);
  }
  return out;
}

/** Seals a value: "<salt, 8 hex digits>.<base64url>". @param {unknown} value */
export function sealValue(value) {
  const salt = crypto.getRandomValues(new Uint32Array(1))[0];
  return `${salt.toString(16).padStart(8, "0")}.${toB64url(xorStream(salt, new TextEncoder().encode(JSON.stringify(value))))}`;
}

/** What sealValue sealed; throws on a damaged seal. @param {string} text @returns {unknown} */
export function unsealValue(text) {
  const m = /^([0-9a-f]{8})\.([A-Za-z0-9_-]*)$/.exec(text);
  if (!m) throw new Error("the sealed part is damaged");
  const bytes = xorStream(parseInt(m[1], 16), fromB64url(m[2]));
  return JSON.parse(new TextDecoder("utf-8", { fatal: true }).decode(bytes));
}

/** @type {(state: State) => unknown} what leaves the page (link, storage) */
let outgoing = (state) => state;

// The state as it leaves the page (writeHash, saveLocal): an exercise sets this to seal
// what it hides (exercise.js, sealHidden).
/** @param {(state: State) => unknown} f */
export function setOutgoing(f) {
  outgoing = f;
}

/** @param {string} [hash] */
export function hashToken(hash = location.hash) {
  return new URLSearchParams(hash.replace(/^#/, "")).get("s");
}

/** @param {State} state @returns {Promise<string>} the page's link */
export async function writeHash(state) {
  const url = new URL(location.href);
  url.hash = `s=${await encodeState(outgoing(state))}`;
  history.replaceState(null, "", url);
  return url.href;
}

/** @param {State} state */
export function saveLocal(state) {
  try {
    localStorage.setItem(STORAGE_KEY, JSON.stringify(outgoing(state)));
  } catch {
    // storage full or disabled (private mode): the URL still carries the state
  }
}

/** @returns {unknown} the saved session, null (none) or undefined (not JSON) */
export function loadLocal() {
  try {
    const text = localStorage.getItem(STORAGE_KEY);
    return text ? JSON.parse(text) : null;
  } catch {
    return undefined; // there is a session, but it is not JSON
  }
}

// A saved session that cannot be used is kept aside (not deleted): the next save would
// overwrite it otherwise. Returns true when it was kept.
export function keepUnreadableLocal() {
  try {
    const text = localStorage.getItem(STORAGE_KEY);
    if (text) localStorage.setItem(BAD_STORAGE_KEY, text);
    return Boolean(text);
  } catch {
    return false;
  }
}

export function clearLocal() {
  try {
    localStorage.removeItem(STORAGE_KEY);
  } catch {
    // nothing to clear
  }
}
