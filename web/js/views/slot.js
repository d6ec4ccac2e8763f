// @ts-check
// One controller slot's panel: the controller, its gains (sliders from the wasm schema)
// and, for PID, its tuning rule. Every edit goes through the store, checked by the core
// for this slot; the run follows the store's change (live tuning, or a rebuild). A slot
// past the first two (C) may be off: its panel then offers to turn it on, alone or with
// the paper's three controllers in A, B and C; on, its head has a button that turns it off.

import { el, paramList, selectRow } from "../controls.js";
import { displayUnit, fmtNum, tagList } from "../format.js";
import { CONTROLLERS, controllerLong, controllerShort, gainGroup, PROJECTION_GROUP } from "../labels.js";
import { clearMessage, clearMessages, setMessage } from "../messages.js";
import { cleanName, slotName, usedSpecs, usesGain } from "../naming.js";
import { PID_FAMILY, ruleBox } from "../pidrule.js";
import { MIN_SLOTS, SLOTS, THREE_CONTROLLERS, controllerFor, getPath, setPath, setSlotCount, setThreeControllers } from "../state.js";

/** @param {string} id */
const $ = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

export const SHAPE_OPTIONS = [
  ["tanh", "tanh(v/ε)"],
  ["atan", "(2/π) atan(v/ε)"],
];

/** @typedef {import("../types.js").PanelContext} PanelContext */
/** @typedef {import("../controls.js").ParamSpec} ParamSpec */

/** @type {Record<string, {short: string, long: string, help: string} | undefined>} */
const CONTROLLER_WORDS = CONTROLLERS;

export class SlotPanel {
  /** @param {PanelContext} ctx @param {number} i the slot's index (0: A, 1: B, 2: C) */
  constructor(ctx, i) {
    this.ctx = ctx;
    this.i = i;
    this.tag = SLOTS[i];
    /** @type {{el: HTMLElement, refresh: () => void} | null} the PID rule box, for a PID slot */
    this.rule = null;
    /** @type {import("../types.js").State | null} the state the name was worked out for */
    this.nameFor = null;
    this.nameText = "";
  }

  /** @returns {import("../types.js").ControllerConfig | undefined} undefined while the slot is off */
  get ctrl() {
    return this.ctx.store.state.ctrl[this.i];
  }

  // The name this slot goes by: typed, or from its controller and gains. Worked out once
  // per state (the store replaces the state object on every accepted edit).
  get name() {
    const { store, schemas, api } = this.ctx;
    if (!this.ctrl) return "";
    if (this.nameFor !== store.state) {
      this.nameFor = store.state;
      this.nameText = slotName(store.state, this.i, schemas.ctrl[this.ctrl.type], api);
    }
    return this.nameText;
  }

  // The name field's placeholder follows the gains (the typed name, if any, stays).
  refreshName() {
    const input = /** @type {HTMLInputElement | null} */ (document.getElementById(`name-${this.tag}`));
    const ctrl = this.ctrl;
    if (!input || !ctrl) return;
    const { store, schemas, api } = this.ctx;
    input.placeholder = slotName({ ...store.state, slotNames: [] }, this.i, schemas.ctrl[ctrl.type], api);
  }

  // A new controller type: its default gains (with what the run's preset sets).
  /** @param {string} type */
  setType(type) {
    const { api, store } = this.ctx;
    const i = this.i;
    const err = store.edit({ part: "controller", slot: i }, (d) => {
      d.ctrl[i] = controllerFor(d.traj, type, api);
    });
    if (err) setMessage(`gain:${i}:type`, `Slot ${this.tag}: ${controllerLong(type)} is refused: ${err}.`);
    else clearMessages(`gain:${i}:`);
  }

  resetGains() {
    const { api, store } = this.ctx;
    const i = this.i;
    store.edit({ part: "gains", slot: i }, (d) => {
      d.ctrl[i] = controllerFor(d.traj, d.ctrl[i].type, api);
    });
    clearMessages(`gain:${i}:`);
    this.build();
  }

  // Turns this slot (and those before it) on, or this slot (and those after it) off; the
  // focus goes to what the rebuilt panel offers next (its controller, or the way back on).
  /** @param {boolean} on */
  setOn(on) {
    const { api, store } = this.ctx;
    const { i, tag } = this;
    const err = store.edit({ part: "slots" }, (d) => setSlotCount(d, on ? i + 1 : i, api));
    this.slotsEdited(err, on ? `Slot ${tag} cannot be turned on` : `Slot ${tag} cannot be turned off`, on ? `ctrl-${tag}` : `slot-on-${tag}`);
  }

  // The paper's three controllers side by side: A PID, B DCARC, C ARC-LuGre.
  setThree() {
    const { api, store } = this.ctx;
    const err = store.edit({ part: "slots" }, (d) => setThreeControllers(d, api));
    this.slotsEdited(err, "The three controllers cannot be set", `ctrl-${this.tag}`);
  }

  /** @param {string | null} err @param {string} what @param {string} focus the id focused after the edit */
  slotsEdited(err, what, focus) {
    if (err) {
      setMessage(`slots:${this.i}`, `${what}: ${err}.`);
      return;
    }
    clearMessages(`slots:`);
    document.getElementById(focus)?.focus();
  }

  // The slot's tag in its head: a coloured disc, "Slot A" to a screen reader.
  tagHead() {
    const { tag } = this;
    return el("h2", {}, el("span", { class: "slot-tag", text: tag }), el("span", { class: "sr", text: `Slot ${tag}` }));
  }

  // An off slot's panel: its tag, a button that turns it on and one that sets the
  // paper's three controllers.
  buildOff() {
    const { tag } = this;
    const three = THREE_CONTROLLERS.map((type, k) => `${SLOTS[k]} ${controllerShort(type)}`).join(", ");
    $(`slot-${tag}`).replaceChildren(
      el(
        "div",
        { class: "slot-head" },
        this.tagHead(),
        el("button", {
          type: "button",
          id: `slot-on-${tag}`,
          "data-testid": `slot-on-${tag}`,
          text: "+ third controller",
          title: `Run a third controller in slot ${tag} on the same rig and reference (${controllerShort(THREE_CONTROLLERS[this.i])} to start with)`,
          onclick: () => this.setOn(true),
        }),
        el("button", {
          type: "button",
          id: `three-controllers-${tag}`,
          "data-testid": "three-controllers",
          text: "PID, DCARC, ARC-LuGre",
          title: `The paper's three controllers side by side: ${three}, each with its default gains`,
          onclick: () => this.setThree(),
        }),
      ),
      el("p", { class: "help", text: `Off: only ${tagList(SLOTS.slice(0, this.i))} run. A third slot draws a third controller on the same rig and reference, in every plot and the figures table.` }),
    );
  }

  build() {
    const { names, schemas, store, api } = this.ctx;
    const { i, tag } = this;
    const panel = $(`slot-${tag}`);
    const ctrl = this.ctrl;
    panel.classList.toggle("off", !ctrl);
    if (!ctrl) {
      this.rule = null;
      this.buildOff();
      return;
    }
    const select = el(
      "select",
      { id: `ctrl-${tag}`, "data-testid": `ctrl-${tag}`, "aria-label": `Slot ${tag} controller` },
      names.controllers.map((c) => el("option", { value: c, text: controllerLong(c) })),
    );
    select.value = ctrl.type;
    select.addEventListener("change", () => this.setType(select.value));
    const resetAll = el("button", {
      type: "button",
      class: "small",
      id: `reset-gains-${tag}`,
      text: "↺ all",
      title: `Reset every gain of slot ${tag} to the paper's defaults`,
      onclick: () => this.resetGains(),
    });
    const list = paramList({
      idPrefix: `gain-${tag}`,
      // Only the gains this controller's law uses (the core's list: AC has no us2, DRC
      // does not adapt).
      specs: usedSpecs(ctrl.type, schemas.ctrl[ctrl.type]),
      get: (key) => getPath(store.state.ctrl[i], key),
      groupOf: gainGroup,
      foldedGroups: [PROJECTION_GROUP],
      commit: (spec, v) => this.commitGain(spec.key, v, spec),
      report: (spec, text) => setMessage(`gain:${i}:${spec.key}`, text ? `Slot ${tag} (${this.name}), ${text}` : null),
    });
    const extras = [];
    this.rule = PID_FAMILY.has(ctrl.type) ? ruleBox({ api, getState: () => store.state, i, onApply: (/** @type {Record<string, number>} */ gains) => this.applyRule(gains) }) : null;
    if (typeof ctrl.projection === "boolean" && usesGain(ctrl.type, "projection")) {
      // The projection switch (eq. 16): off, the estimates may leave their bounds.
      const box = el("input", { type: "checkbox", id: `gain-${tag}-projection`, "data-testid": `gain-${tag}-projection` });
      box.checked = ctrl.projection;
      box.addEventListener("change", () => {
        const err = this.commitGain("projection", box.checked, { label: "projection", unit: "" });
        if (err) box.checked = !box.checked;
      });
      extras.push(
        el(
          "div",
          { class: "param check-row", title: "Off: the adaptation is not projected, the estimates may leave their bounds (parameter drift)" },
          box,
          el("label", { for: `gain-${tag}-projection`, text: "projection: keep θ̂ within its bounds (eq. 16)" }),
        ),
      );
    }
    if (ctrl.shape) {
      extras.push(
        selectRow({
          id: `gain-${tag}-shape-type`,
          label: "Sf shape",
          options: SHAPE_OPTIONS,
          value: ctrl.shape.type,
          help: "the smooth sign function of the friction compensation",
          onChange: (v) => this.commitGain("shape.type", v, { label: "Sf shape", unit: "" }),
        }).el,
      );
    }
    panel.replaceChildren(
      el(
        "div",
        { class: "slot-head" },
        this.tagHead(),
        select,
        resetAll,
        ...(i >= MIN_SLOTS
          ? [
              el("button", {
                type: "button",
                class: "small",
                id: `slot-off-${tag}`,
                "data-testid": `slot-off-${tag}`,
                text: "✕ off",
                "aria-label": `Turn slot ${tag} off`,
                title: `Turn slot ${tag} off: ${tagList(SLOTS.slice(0, i))} run on`,
                onclick: () => this.setOn(false),
              }),
            ]
          : []),
      ),
      el("p", { class: "help", text: CONTROLLER_WORDS[ctrl.type]?.help ?? "" }),
      this.nameRow(),
      ...(this.rule ? [this.rule.el] : []),
      list.el,
      ...extras,
    );
  }

  // "Name": what the legends and the table call this slot; empty, the gains name it.
  nameRow() {
    const { tag, i } = this;
    const input = el("input", {
      id: `name-${tag}`,
      "data-testid": `name-${tag}`,
      class: "slot-name",
      maxlength: 40,
      autocomplete: "off",
      "aria-label": `Slot ${tag}'s name in the legends and the table`,
      title: "What the legends and the figures table call this slot (empty: named from its gains)",
    });
    input.value = cleanName(this.ctx.store.state.slotNames?.[i]);
    input.addEventListener("change", () => {
      const text = cleanName(input.value);
      input.value = text;
      this.ctx.store.edit({ part: "name", slot: i }, (d) => {
        d.slotNames = [...(d.slotNames ?? [])];
        d.slotNames[i] = text;
      });
    });
    const row = el("label", { class: "param name-row" }, el("span", { text: "name" }), input);
    queueMicrotask(() => this.refreshName());
    return row;
  }

  // The rule box (if this slot runs PID) re-reads the other slot's k1 and ks.
  refreshRule() {
    this.rule?.refresh();
  }

  // "Auto-tune to the same bandwidth": the rule's kp, ki, kd, checked like typed gains.
  /** @param {Record<string, number>} gains */
  applyRule(gains) {
    const i = this.i;
    const err = this.ctx.store.edit({ part: "gains", slot: i }, (d) => {
      d.ctrl[i] = { ...d.ctrl[i], ...gains };
    });
    if (err) {
      setMessage(`gain:${i}:rule`, `Slot ${this.tag}: the rule's gains are refused: ${err}.`);
      return;
    }
    clearMessages(`gain:${i}:`);
    this.build();
  }

  /** @param {string} key @param {unknown} value @param {{label: string, unit?: string, max?: number, default?: number}} spec */
  commitGain(key, value, spec) {
    const { i, tag } = this;
    const msgKey = `gain:${i}:${key}`;
    const err = this.ctx.store.edit({ part: "gains", slot: i }, (d) => setPath(d.ctrl[i], key, value));
    if (err) {
      const unit = spec.unit ? displayUnit(spec.unit, spec.max ?? 1).unit : "";
      const def = spec.default !== undefined ? ` (the paper's default is ${fmtNum(spec.default)} ${spec.unit ?? ""})` : "";
      setMessage(
        msgKey,
        `Slot ${tag} (${this.name}), gain ${spec.label}${unit ? ` [${unit}]` : ""}: ${err}. Type a valid value or press ↺${def}; the run keeps the previous value.`,
      );
      return err;
    }
    clearMessage(msgKey);
    return null;
  }
}
