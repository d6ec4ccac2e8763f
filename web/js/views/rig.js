// @ts-check
// The rig and sensor panel: the stage's mass, amplifier and current loop, the forces on
// the carriage (each effect switched on or off, with its parameters) and the sensor.
// Every edit goes through the store (checked by the core for both slots); both slots
// then restart. It can be folded away (a lecturer's choice, kept in local storage).

import { el, paramList as untypedParamList, selectRow as untypedSelectRow } from "../controls.js";
import { hintFor } from "../hints.js";
import { EFFECTS, EFFECT_ORDER, effectDefault, effectPhysics } from "../labels.js";
import { clearMessage, clearMessages, setMessage } from "../messages.js";
import { clone, getPath, setPath } from "../state.js";
import { SHAPE_OPTIONS } from "./slot.js";

/** @param {string} id */
const $ = (id) => document.getElementById(id);

// controls.js is not type-checked yet: its options, with the optional ones marked.
/**
 * @typedef {object} ParamListOptions
 * @property {string} idPrefix
 * @property {any[]} specs
 * @property {(key: string) => any} get
 * @property {(spec: any, v: any) => any} commit
 * @property {(spec: any, text: string | null) => void} report
 */
/**
 * @typedef {object} SelectRowOptions
 * @property {string} id
 * @property {string} label
 * @property {string[][]} options
 * @property {string} value
 * @property {string} [help]
 * @property {(v: string) => any} onChange
 */
const paramList = /** @type {(o: ParamListOptions) => { el: HTMLElement }} */ (/** @type {unknown} */ (untypedParamList));
const selectRow = /** @type {(o: SelectRowOptions) => { el: HTMLElement }} */ (/** @type {unknown} */ (untypedSelectRow));

const SHAPE_EPS = { key: "shape.eps_mps", label: "ε Sf", unit: "m/s", default: 1e-4, min: 1e-7, max: 1e-2, log: true, help: "smoothing velocity of the sign shape" };

// The core's explanation of an effect (EffectKind::physics, from describe()) without its
// leading "Name: " (the panel shows the name above it).
/** @param {string} name @returns {string} */
function effectHelp(name) {
  const text = effectPhysics(name) ?? "";
  const colon = text.indexOf(": ");
  const body = colon > 0 && colon < 40 ? text.slice(colon + 2) : text;
  return body.charAt(0).toUpperCase() + body.slice(1);
}

/**
 * What the panel works with.
 * @typedef {object} RigContext
 * @property {any} api the wasm bindings
 * @property {any} store the page's store (state, edit)
 * @property {{ effects: string[] }} names
 * @property {{ fx: Record<string, any[]>, sensor: any[] }} schemas
 * @property {any} paperRig
 */

export class RigPanel {
  /** @param {RigContext} ctx */
  constructor(ctx) {
    this.ctx = ctx;
    /** An effect switched off keeps its parameters for the next tick. @type {Record<string, any>} */
    this.fxMemory = {};
  }

  get state() {
    return this.ctx.store.state;
  }

  get paperRig() {
    return this.ctx.paperRig;
  }

  build() {
    const panel = $("rig-panel");
    if (!panel) return;
    let open = true;
    try {
      open = localStorage.getItem("arclab.rigOpen") !== "0"; // a lecturer's choice, kept
    } catch {
      // storage disabled: open
    }
    const toggle = el("button", {
      type: "button",
      id: "rig-toggle",
      class: "panel-toggle",
      "aria-expanded": String(open),
      "aria-controls": "rig-body",
      "data-testid": "rig-toggle",
    });
    const bodyEl = el("div", { id: "rig-body", class: "rig-body" });
    const setOpen = (/** @type {boolean} */ o) => {
      bodyEl.hidden = !o;
      toggle.setAttribute("aria-expanded", String(o));
      toggle.textContent = o ? "Rig and sensor ▾" : "Rig and sensor ▸ (hidden)";
      panel.classList.toggle("collapsed", !o);
    };
    toggle.addEventListener("click", () => {
      const o = bodyEl.hidden;
      setOpen(o);
      try {
        localStorage.setItem("arclab.rigOpen", o ? "1" : "0");
      } catch {
        // not kept: storage disabled
      }
    });
    const reset = el("button", {
      type: "button",
      class: "small",
      id: "reset-rig",
      text: "↺ paper rig",
      title: "The paper's rig: m = 0.12, LuGre friction with velocity-dependent σ₁, 10 V amplifier",
      onclick: () => {
        this.ctx.store.edit({ part: "rig" }, (/** @type {any} */ d) => {
          d.rig = clone(this.paperRig);
        });
        clearMessages("rig:");
        this.build();
      },
    });
    bodyEl.append(...this.rigStage(), ...this.rigEffects(), ...this.rigSensor());
    panel.replaceChildren(el("div", { class: "panel-head" }, el("h2", {}, toggle), reset), bodyEl);
    setOpen(open);
  }

  /**
   * Applies `edit` to a copy of the rig (or sensor) through the store.
   * @param {"rig" | "sensor"} part
   * @param {string} msgKey
   * @param {string} label
   * @param {(target: any) => void} edit
   * @returns {string | null} the error, if refused
   */
  commitShared(part, msgKey, label, edit) {
    const err = this.ctx.store.edit({ part }, (/** @type {any} */ d) => edit(d[part]));
    if (err) {
      setMessage(msgKey, `${label}: ${err}. ${hintFor(err, "A")}`);
      return err;
    }
    clearMessage(msgKey);
    return null;
  }

  rigStage() {
    const stage = [
      { key: "mass_v_s2_per_m", label: "m", unit: "V s^2/m", default: this.paperRig.mass_v_s2_per_m, min: 0.02, max: 1, log: true, help: "moving mass over force gain, m = M/kf" },
      { key: "saturation_v", label: "u max", unit: "V", default: this.paperRig.saturation_v ?? 10, min: 1, max: 50, help: "amplifier limit |u| ≤ u max" },
      { key: "current_lag_s", label: "τ i", unit: "s", display: { unit: "ms", factor: 1e3 }, default: this.paperRig.current_lag_s ?? 0, min: 0, max: 0.005, help: "current-loop lag: the force follows u through a first-order lag (0: none)" },
    ];
    const list = paramList({
      idPrefix: "rig",
      specs: stage,
      get: (key) => this.state.rig[key] ?? (key === "current_lag_s" ? 0 : null),
      commit: (spec, v) =>
        this.commitShared("rig", `rig:${spec.key}`, `Rig, ${spec.label}`, (/** @type {any} */ rig) => {
          // No lag is `null` in the Rust config (Option), shown as 0 here.
          rig[spec.key] = spec.key === "current_lag_s" && v === 0 ? null : v;
        }),
      report: (spec, text) => setMessage(`rig:${spec.key}`, text ? `Rig: ${text}` : null),
    });
    return [el("h3", { text: "Stage" }), list.el];
  }

  rigEffects() {
    const order = [...EFFECT_ORDER.filter((/** @type {any} */ e) => this.ctx.names.effects.includes(e)), ...this.ctx.names.effects.filter((/** @type {any} */ e) => !EFFECT_ORDER.includes(e))];
    // Active forces in full (help, parameters); the others as a compact list of toggles.
    const active = [];
    const inactive = [];
    for (const name of order) {
      const current = () => this.state.rig.effects.find((/** @type {any} */ e) => e.type === name);
      const on = Boolean(current());
      const memory = () => current() ?? this.fxMemory[name] ?? JSON.parse(this.ctx.api.typicalEffectJson(name));
      const box = el("div", { class: `effect${on ? " on" : ""}`, "data-effect": name, id: `fx-${name}` });
      const check = el("input", { type: "checkbox", id: `fx-${name}-on`, "data-testid": `fx-${name}` });
      check.checked = on;
      check.addEventListener("change", () => {
        const err = this.commitShared("rig", `rig:${name}`, EFFECTS[name]?.name ?? name, (/** @type {any} */ rig) => {
          if (check.checked) rig.effects.push(clone(memory()));
          else {
            this.fxMemory[name] = clone(current());
            rig.effects = rig.effects.filter((/** @type {any} */ e) => e.type !== name);
          }
        });
        if (err) check.checked = !check.checked;
        this.build();
      });
      const head = el(
        "div",
        { class: "effect-head", title: on ? null : effectHelp(name) },
        check,
        el("label", { for: `fx-${name}-on`, text: EFFECTS[name]?.name ?? name }),
      );
      box.append(head);
      if (!on) {
        inactive.push(box);
        continue;
      }
      box.append(el("p", { class: "help", text: effectHelp(name) }));
      this.effectParams(box, name, current);
      active.push(box);
    }
    return [
      el("h3", { text: "Forces on the carriage" }),
      ...(active.length ? active : [el("p", { class: "help", text: "No force acts: an ideal double integrator." })]),
      el("h4", { class: "group", text: "Add a force (tick to include it)" }),
      el("div", { class: "effect-grid" }, inactive),
    ];
  }

  // The parameters of an active effect, plus its variants (LuGre's σ1 and g(v) forms,
  // the sign shape of the static friction effects).
  /**
   * @param {HTMLElement} box
   * @param {string} name
   * @param {() => any} current
   */
  effectParams(box, name, current) {
    const fx = current();
    /** @type {(key: string, v: any) => (rig: any) => void} */
    const edit = (key, v) => (rig) => setPath(rig.effects.find((/** @type {any} */ e) => e.type === name), key, v);
    const specs = [...this.ctx.schemas.fx[name]];
    if (fx.shape) specs.push(SHAPE_EPS);
    const constant = name === "lugre" && fx.damping?.type === "constant";
    const list = paramList({
      idPrefix: `fx-${name}`,
      specs: specs.filter((s) => !(constant && s.key === "damping.vd_mps")),
      get: (key) => getPath(current(), key),
      commit: (spec, v) =>
        this.commitShared("rig", `rig:${name}:${spec.key}`, `${EFFECTS[name]?.name ?? name}, ${spec.label}`, edit(spec.key, v)),
      report: (spec, text) => setMessage(`rig:${name}:${spec.key}`, text ? `${EFFECTS[name]?.name ?? name}: ${text}` : null),
    });
    if (name === "lugre") {
      box.append(
        selectRow({
          id: "fx-lugre-damping",
          label: "σ₁ form",
          options: [
            ["velocity-dependent", "σ₁(v) = σ₁ exp(−(v/vd)²)"],
            ["constant", "constant σ₁ (original LuGre)"],
          ],
          value: fx.damping?.type ?? "velocity-dependent",
          help: "constant σ₁ = 1176 gives tens of volts at every high-speed reversal",
          onChange: (v) => {
            this.commitShared("rig", "rig:lugre:damping", "LuGre σ₁ damping", (/** @type {any} */ rig) => {
              const e = rig.effects.find((/** @type {any} */ x) => x.type === "lugre");
              if (e.damping?.vd_mps !== undefined) this.fxMemory.lugreVd = e.damping.vd_mps;
              // Back to sigma1(v): the velocity scale it had, else the core's (LuGre::paper).
              e.damping = v === "constant" ? { type: "constant" } : { type: v, vd_mps: this.fxMemory.lugreVd ?? effectDefault("lugre", "damping.vd_mps") };
            });
            this.build();
          },
        }).el,
        selectRow({
          id: "fx-lugre-stribeck",
          label: "g(v) form",
          options: [
            ["exponential", "α₀ + α₁ exp(−|v/vₛ|), eq. 27"],
            ["gaussian", "α₀ + α₁ exp(−(v/vₛ)²), eq. 8"],
          ],
          value: fx.stribeck ?? "exponential",
          onChange: (v) =>
            this.commitShared("rig", "rig:lugre:stribeck", "LuGre Stribeck form", (/** @type {any} */ rig) => {
              rig.effects.find((/** @type {any} */ x) => x.type === "lugre").stribeck = v;
            }),
        }).el,
      );
    }
    if (fx.shape) {
      box.append(
        selectRow({
          id: `fx-${name}-shape`,
          label: "Sf shape",
          options: SHAPE_OPTIONS,
          value: fx.shape.type,
          onChange: (v) =>
            this.commitShared("rig", `rig:${name}:shape`, `${EFFECTS[name]?.name ?? name}, Sf shape`, edit("shape.type", v)),
        }).el,
      );
    }
    box.append(list.el);
  }

  rigSensor() {
    const specs = this.ctx.schemas.sensor;
    const list = paramList({
      idPrefix: "sensor",
      specs,
      get: (key) => this.state.sensor[key],
      commit: (spec, v) =>
        this.commitShared("sensor", `sensor:${spec.key}`, `Sensor, ${spec.label}`, (/** @type {any} */ sensor) => {
          sensor[spec.key] = v;
        }),
      report: (spec, text) => setMessage(`sensor:${spec.key}`, text ? `Sensor: ${text}` : null),
    });
    const quick = (/** @type {string} */ label, /** @type {number} */ res) =>
      el("button", {
        type: "button",
        class: "small",
        text: label,
        onclick: () => {
          this.commitShared("sensor", "sensor:resolution_m", "Sensor", (/** @type {any} */ sensor) => {
            sensor.resolution_m = res;
          });
          this.build();
        },
      });
    const rate = selectRow({
      id: "sensor-error-rate",
      label: "e' from",
      options: [
        ["error-difference", "Δe/Ts, error difference (lag cancels)"],
        ["velocity-minus-reference", "v_meas − ẏ_d (half-sample lag)"],
      ],
      value: this.state.sensor.error_rate,
      help: "how the controllers form the error rate e'",
      onChange: (v) =>
        this.commitShared("sensor", "sensor:error_rate", "Sensor, error rate", (/** @type {any} */ sensor) => {
          sensor.error_rate = v;
        }),
    });
    return [
      el("h3", { text: "Sensor" }),
      el("div", { class: "quick" }, el("span", { text: "resolution:" }), quick("encoder 0.5 µm", 5e-7), quick("laser 20 nm", 2e-8)),
      list.el,
      rate.el,
    ];
  }
}
