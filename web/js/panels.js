// The left column: the trajectory panel, the two controller slots and the rig and
// sensor panel, all built from the wasm schemas. A base class of the App (app.js),
// whose state, runner and restart these builders use: every control validates its
// change with the wasm core first, so the state only ever holds a valid configuration.

import * as api from "../pkg/arclab.js";
import { el, paramList, selectRow } from "./controls.js";
import { displayUnit, fmtNum } from "./format.js";
import { CONTROLLERS, EFFECTS, EFFECT_ORDER, controllerLong, controllerShort, gainGroup, PROJECTION_GROUP } from "./labels.js";
import { clearMessage, clearMessages, setMessage } from "./messages.js";
import { PID_FAMILY, ruleBox } from "./pidrule.js";
import { SLOTS, chooseTrajectory, clone, controllerFor, getPath, setPath, slotConfig } from "./state.js";

const $ = (id) => document.getElementById(id);

// The core's explanation of an effect without its leading "Name: " (the panel shows the
// name above it).
function effectHelp(name) {
  try {
    const text = api.effectExplanation(name);
    const colon = text.indexOf(": ");
    const body = colon > 0 && colon < 40 ? text.slice(colon + 2) : text;
    return body.charAt(0).toUpperCase() + body.slice(1);
  } catch {
    return "";
  }
}

// Specs of the custom trajectories' fields, in the schema format of the wasm side.
const MM = { unit: "mm", factor: 1e3 };
const PTP_SPECS = [
  { key: "start_m", label: "start", unit: "m", display: MM, default: -0.2, min: -0.255, max: 0.255, help: "where each cycle starts" },
  { key: "distance_m", label: "distance", unit: "m", display: MM, default: 0.4, min: 1e-4, max: 0.51, log: true, help: "length of each move" },
  { key: "vmax_mps", label: "v max", unit: "m/s", default: 2, min: 1e-5, max: 3, log: true, help: "cruise speed" },
  { key: "amax_mps2", label: "a max", unit: "m/s²", default: 45, min: 1e-3, max: 100, log: true, help: "acceleration limit" },
  { key: "jmax_mps3", label: "j max", unit: "m/s³", default: 5000, min: 0.1, max: 1e6, log: true, help: "jerk limit (S-curve)" },
  { key: "dwell_s", label: "dwell", unit: "s", default: 0.4, min: 0, max: 5, help: "rest at each end" },
  { key: "cycles", label: "cycles", unit: "-", default: 2, min: 1, max: 20, integer: true, help: "back-and-forth cycles" },
];
const SINE_SPECS = [
  { key: "center_m", label: "centre", unit: "m", display: MM, default: 0, min: -0.255, max: 0.255, help: "centre position" },
  { key: "amplitude_m", label: "amplitude", unit: "m", display: MM, default: 0.05, min: 1e-5, max: 0.255, log: true, help: "amplitude" },
  { key: "freq_hz", label: "frequency", unit: "Hz", default: 1, min: 0.01, max: 50, log: true, help: "frequency" },
  { key: "cycles", label: "cycles", unit: "-", default: 3, min: 1, max: 50, integer: true, help: "periods" },
];
const HOLD_SPECS = [
  { key: "position_m", label: "position", unit: "m", display: MM, default: 0, min: -0.255, max: 0.255, help: "where the carriage rests" },
  { key: "duration_s", label: "duration", unit: "s", default: 14.6, min: 0.1, max: 60, log: true, help: "length of the run" },
];
const SHAPE_OPTIONS = [
  ["tanh", "tanh(v/ε)"],
  ["atan", "(2/π) atan(v/ε)"],
];
const SHAPE_EPS = { key: "shape.eps_mps", label: "ε Sf", unit: "m/s", default: 1e-4, min: 1e-7, max: 1e-2, log: true, help: "smoothing velocity of the sign shape" };

// Where to go to fix what a Rust message names.
export function hintFor(message, slot) {
  if (/stopped at t/.test(message)) return `Lower slot ${slot}'s gains (↺ restores the paper's values), then press Restart.`;
  if (/controller\./.test(message)) return `Change that gain in slot ${slot}'s panel, or press ↺ beside it.`;
  if (/sensor\./.test(message)) return "Change it in the Sensor part of the rig panel.";
  if (/rig\./.test(message)) return "Change it in the rig panel.";
  if (/trajectory|duration/.test(message)) return "Change the trajectory so it stays within the travel of ±255 mm.";
  return "";
}

export class Panels {
  // --- trajectory ----------------------------------------------------------------

  setTrajectory(choice) {
    const next = clone(this.state);
    const presetNotes = chooseTrajectory(next, choice, api);
    try {
      api.validateConfig(JSON.stringify(slotConfig(next, 0)));
    } catch (err) {
      setMessage("traj", `Trajectory: ${err.message}. ${hintFor(err.message, "A")}`);
      $("trajectory").value = this.state.traj;
      return;
    }
    clearMessages("traj");
    this.state = next;
    this.persist();
    this.buildTrajectoryPanel();
    this.buildRigPanel(); // a paper run brings its own sensor
    // A preset may bring gains of its own (the excitation run's adaptation rates Γ).
    for (const { i, text } of presetNotes) {
      this.buildSlot(i);
      setMessage(`traj:gains:${i}`, `Slot ${SLOTS[i]} (${controllerShort(this.state.ctrl[i].type)}): ${text}`, "info");
    }
    this.restart();
  }

  buildTrajectoryPanel() {
    const panel = $("trajectory-panel");
    const s = this.state;
    const preset = this.presets.find((p) => p.name === s.traj);
    const body = [el("h2", { text: "Trajectory" })];
    if (preset) {
      body.push(
        el("p", { class: "traj-desc", id: "trajectory-desc", text: preset.description }),
        (() => {
          const custom = s.trajectory.type === "sine" ? ["custom-sine", "Edit as a custom sine"] : ["custom-trapezoid", "Edit as a custom trapezoid"];
          return el("button", {
            type: "button",
            class: "small",
            id: "edit-custom",
            text: custom[1],
            onclick: () => {
              $("trajectory").value = custom[0];
              this.setTrajectory(custom[0]);
            },
          });
        })(),
      );
    } else {
      const type = s.trajectory.type;
      const specs =
        type === "sine" ? SINE_SPECS : type === "hold" ? HOLD_SPECS : PTP_SPECS.filter((p) => type === "s-curve" || p.key !== "jmax_mps3");
      body.push(
        el("p", {
          class: "traj-desc",
          id: "trajectory-desc",
          text:
            type === "sine"
              ? "y_d = centre − A cos(2π f t): starts and ends at rest; the paper reports no figures for custom runs."
              : type === "hold"
                ? "The reference rests at one position: for the open-loop input steps (slot controller “Open-loop input steps”) or a regulation test."
                : `Back and forth, ${type === "s-curve" ? "jerk-limited" : "trapezoidal velocity"}; travel ±255 mm.`,
        }),
      );
      const list = paramList({
        idPrefix: "traj",
        specs,
        get: (key) => getPath(this.state.trajectory, key),
        commit: (spec, v) => {
          const trajectory = clone(this.state.trajectory);
          setPath(trajectory, spec.key, v);
          const err = this.validate({ ...this.state, trajectory });
          const key = `traj:${spec.key}`;
          if (err) {
            setMessage(key, `Trajectory, ${spec.label}: ${err}. ${hintFor(err, "A")}`);
            return err;
          }
          clearMessage(key);
          this.state.trajectory = trajectory;
          this.persist();
          this.scheduleRestart(false);
          return null;
        },
        report: (spec, text) => setMessage(`traj:${spec.key}`, text ? `Trajectory: ${text}` : null),
      });
      body.push(list.el);
    }
    panel.replaceChildren(...body);
  }

  // --- controller slots ----------------------------------------------------------

  buildSlot(i) {
    const tag = SLOTS[i];
    const panel = $(`slot-${tag}`);
    const ctrl = this.state.ctrl[i];
    const select = el(
      "select",
      { id: `ctrl-${tag}`, "data-testid": `ctrl-${tag}`, "aria-label": `Slot ${tag} controller` },
      this.names.controllers.map((c) => el("option", { value: c, text: controllerLong(c) })),
    );
    select.value = ctrl.type;
    select.addEventListener("change", () => {
      this.state.ctrl[i] = controllerFor(this.state.traj, select.value, api);
      clearMessages(`gain:${i}:`);
      this.persist();
      this.buildSlot(i);
      this.refreshRule(1 - i);
      this.restart({ keepView: true });
    });
    const resetAll = el("button", {
      type: "button",
      class: "small",
      id: `reset-gains-${tag}`,
      text: "↺ all",
      title: `Reset every gain of slot ${tag} to the paper's defaults`,
      onclick: () => {
        this.state.ctrl[i] = controllerFor(this.state.traj, this.state.ctrl[i].type, api);
        clearMessages(`gain:${i}:`);
        this.persist();
        this.buildSlot(i);
        this.refreshRule(1 - i);
        this.applyGains(i);
      },
    });
    const list = paramList({
      idPrefix: `gain-${tag}`,
      specs: this.schemas.ctrl[ctrl.type],
      get: (key) => getPath(this.state.ctrl[i], key),
      groupOf: gainGroup,
      foldedGroups: [PROJECTION_GROUP],
      commit: (spec, v) => this.commitGain(i, spec.key, v, spec),
      report: (spec, text) =>
        setMessage(`gain:${i}:${spec.key}`, text ? `Slot ${tag} (${controllerShort(ctrl.type)}), ${text}` : null),
    });
    const extras = [];
    this.ruleBoxes ??= [null, null];
    this.ruleBoxes[i] = PID_FAMILY.has(ctrl.type)
      ? ruleBox({ api, getState: () => this.state, i, onApply: (gains) => this.applyRule(i, gains) })
      : null;
    if (ctrl.shape) {
      extras.push(
        selectRow({
          id: `gain-${tag}-shape-type`,
          label: "Sf shape",
          options: SHAPE_OPTIONS,
          value: ctrl.shape.type,
          help: "the smooth sign function of the friction compensation",
          onChange: (v) => this.commitGain(i, "shape.type", v, { label: "Sf shape", unit: "" }),
        }).el,
      );
    }
    panel.replaceChildren(
      el(
        "div",
        { class: "slot-head" },
        el("h2", {}, el("span", { class: "slot-tag", text: tag }), el("span", { class: "sr", text: `Slot ${tag}` })),
        select,
        resetAll,
      ),
      el("p", { class: "help", text: CONTROLLERS[ctrl.type]?.help ?? "" }),
      ...(this.ruleBoxes[i] ? [this.ruleBoxes[i].el] : []),
      list.el,
      ...extras,
    );
  }

  // The rule box of slot i (if it runs PID) re-reads the other slot's k1 and ks.
  refreshRule(i) {
    this.ruleBoxes?.[i]?.refresh();
  }

  // "Auto-tune to the same bandwidth": the rule's kp, ki, kd for slot i, checked by the
  // core like any typed gain, then applied (live during a run, else a replay).
  applyRule(i, gains) {
    const ctrl = { ...clone(this.state.ctrl[i]), ...gains };
    try {
      api.validateConfig(JSON.stringify(slotConfig(this.state, i, ctrl)));
    } catch (err) {
      setMessage(`gain:${i}:rule`, `Slot ${SLOTS[i]}: the rule's gains are refused: ${err.message}.`);
      return;
    }
    clearMessages(`gain:${i}:`);
    this.state.ctrl[i] = ctrl;
    this.persist();
    this.buildSlot(i);
    this.applyGains(i);
  }

  commitGain(i, key, value, spec) {
    const tag = SLOTS[i];
    const ctrl = clone(this.state.ctrl[i]);
    setPath(ctrl, key, value);
    const msgKey = `gain:${i}:${key}`;
    try {
      api.validateConfig(JSON.stringify(slotConfig(this.state, i, ctrl)));
    } catch (err) {
      const unit = spec.unit ? displayUnit(spec.unit, spec.max ?? 1).unit : "";
      const def = spec.default !== undefined ? ` (the paper's default is ${fmtNum(spec.default)} ${spec.unit ?? ""})` : "";
      setMessage(
        msgKey,
        `Slot ${tag} (${controllerShort(ctrl.type)}), gain ${spec.label}${unit ? ` [${unit}]` : ""}: ${err.message}. Type a valid value or press ↺${def}; the run keeps the previous value.`,
      );
      return err.message;
    }
    clearMessage(msgKey);
    this.state.ctrl[i] = ctrl;
    this.persist();
    this.applyGains(i);
    this.refreshRule(i); // its own gains may now follow the rule, or not
    this.refreshRule(1 - i); // k1 or ks of this slot move the other slot's rule
    return null;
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

  // --- rig and sensor ------------------------------------------------------------

  buildRigPanel() {
    const panel = $("rig-panel");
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
    const setOpen = (o) => {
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
      title: "The paper's rig: m = 0.12, LuGre friction with velocity-dependent σ1, 10 V amplifier",
      onclick: () => {
        this.state.rig = clone(this.paperRig);
        clearMessages("rig:");
        this.persist();
        this.buildRigPanel();
        this.scheduleRestart(false);
      },
    });
    bodyEl.append(...this.rigStage(), ...this.rigEffects(), ...this.rigSensor());
    panel.replaceChildren(el("div", { class: "panel-head" }, el("h2", {}, toggle), reset), bodyEl);
    setOpen(open);
  }

  // Validates a candidate state for both slots; returns the Rust message or null.
  validate(candidate) {
    try {
      for (let i = 0; i < 2; i++) api.validateConfig(JSON.stringify(slotConfig(candidate, i)));
      return null;
    } catch (err) {
      return err.message;
    }
  }

  // Applies `edit` to a copy of the rig (or sensor), validates, then restarts both slots.
  commitShared(part, msgKey, label, edit) {
    const next = clone(this.state[part]);
    edit(next);
    const err = this.validate({ ...this.state, [part]: next });
    if (err) {
      setMessage(msgKey, `${label}: ${err}. ${hintFor(err, "A")}`);
      return err;
    }
    clearMessage(msgKey);
    this.state[part] = next;
    this.persist();
    this.scheduleRestart(false);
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
        this.commitShared("rig", `rig:${spec.key}`, `Rig, ${spec.label}`, (rig) => {
          // No lag is `null` in the Rust config (Option), shown as 0 here.
          rig[spec.key] = spec.key === "current_lag_s" && v === 0 ? null : v;
        }),
      report: (spec, text) => setMessage(`rig:${spec.key}`, text ? `Rig: ${text}` : null),
    });
    return [el("h3", { text: "Stage" }), list.el];
  }

  rigEffects() {
    const order = [...EFFECT_ORDER.filter((e) => this.names.effects.includes(e)), ...this.names.effects.filter((e) => !EFFECT_ORDER.includes(e))];
    // Active forces in full (help, parameters); the others as a compact list of toggles.
    const active = [];
    const inactive = [];
    for (const name of order) {
      const current = () => this.state.rig.effects.find((e) => e.type === name);
      const on = Boolean(current());
      const memory = () => current() ?? this.fxMemory[name] ?? JSON.parse(api.typicalEffectJson(name));
      const box = el("div", { class: `effect${on ? " on" : ""}`, "data-effect": name, id: `fx-${name}` });
      const check = el("input", { type: "checkbox", id: `fx-${name}-on`, "data-testid": `fx-${name}` });
      check.checked = on;
      check.addEventListener("change", () => {
        const err = this.commitShared("rig", `rig:${name}`, EFFECTS[name]?.name ?? name, (rig) => {
          if (check.checked) rig.effects.push(clone(memory()));
          else {
            this.fxMemory[name] = clone(current());
            rig.effects = rig.effects.filter((e) => e.type !== name);
          }
        });
        if (err) check.checked = !check.checked;
        this.buildRigPanel();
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
  effectParams(box, name, current) {
    const fx = current();
    const edit = (key, v) => (rig) => setPath(rig.effects.find((e) => e.type === name), key, v);
    const specs = [...this.schemas.fx[name]];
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
          label: "σ1 form",
          options: [
            ["velocity-dependent", "σ1(v) = σ1 exp(−(v/vd)²)"],
            ["constant", "constant σ1 (original LuGre)"],
          ],
          value: fx.damping?.type ?? "velocity-dependent",
          help: "constant σ1 = 1176 gives tens of volts at every high-speed reversal",
          onChange: (v) => {
            this.commitShared("rig", "rig:lugre:damping", "LuGre σ1 damping", (rig) => {
              const e = rig.effects.find((x) => x.type === "lugre");
              if (e.damping?.vd_mps !== undefined) this.fxMemory.lugreVd = e.damping.vd_mps;
              e.damping = v === "constant" ? { type: "constant" } : { type: v, vd_mps: this.fxMemory.lugreVd ?? 0.0022 };
            });
            this.buildRigPanel();
          },
        }).el,
        selectRow({
          id: "fx-lugre-stribeck",
          label: "g(v) form",
          options: [
            ["exponential", "α0 + α1 exp(−|v/vs|), eq. 27"],
            ["gaussian", "α0 + α1 exp(−(v/vs)²), eq. 8"],
          ],
          value: fx.stribeck ?? "exponential",
          onChange: (v) =>
            this.commitShared("rig", "rig:lugre:stribeck", "LuGre Stribeck form", (rig) => {
              rig.effects.find((x) => x.type === "lugre").stribeck = v;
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
    const specs = this.schemas.sensor;
    const list = paramList({
      idPrefix: "sensor",
      specs,
      get: (key) => this.state.sensor[key],
      commit: (spec, v) =>
        this.commitShared("sensor", `sensor:${spec.key}`, `Sensor, ${spec.label}`, (sensor) => {
          sensor[spec.key] = v;
        }),
      report: (spec, text) => setMessage(`sensor:${spec.key}`, text ? `Sensor: ${text}` : null),
    });
    const quick = (label, res) =>
      el("button", {
        type: "button",
        class: "small",
        text: label,
        onclick: () => {
          this.commitShared("sensor", "sensor:resolution_m", "Sensor", (sensor) => {
            sensor.resolution_m = res;
          });
          this.buildRigPanel();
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
        this.commitShared("sensor", "sensor:error_rate", "Sensor, error rate", (sensor) => {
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
