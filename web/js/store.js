// The page's state store: one place that holds the configuration, validates every edit
// with the wasm core before it is taken, persists it (local storage and the URL hash)
// and tells the panels and the run what changed. The panels never write the state
// themselves: they call `edit`, which answers null (taken) or the core's message.
//
// A change is {part, slot?}: part "gains" (a slot's gains: live tuning), "controller"
// (a slot's controller type: rebuilt), "trajectory", "rig", "sensor" (shared: both slots
// restart), "speed", "name" (a slot's typed name), or "all" (a lesson, a reset, a preset: everything is rebuilt).

import { checkConfig, clone, saveLocal, slotConfig, writeHash } from "./state.js";

const PERSIST_DEBOUNCE_MS = 150;

export class Store {
  // api: the wasm module; state: a valid state (normalizeState's output).
  constructor(api, state) {
    this.api = api;
    this.current = state;
    this.listeners = [];
    this.persistTimer = 0;
  }

  get state() {
    return this.current;
  }

  // fn(change, state): called after every accepted edit.
  subscribe(fn) {
    this.listeners.push(fn);
    return () => {
      this.listeners = this.listeners.filter((f) => f !== fn);
    };
  }

  // The core's message for a candidate state (both slots, or the given ones), or null.
  check(candidate, slots = [0, 1]) {
    try {
      for (const i of slots) checkConfig(this.api, slotConfig(candidate, i));
      return null;
    } catch (err) {
      return String(err?.message ?? err);
    }
  }

  // Applies `fn(draft)` to a copy of the state; when the core accepts the result, it
  // becomes the state, is persisted and announced as `change`. Returns null or the
  // core's message (the state is then unchanged). A gain edit is checked for its slot
  // only (the other slot's configuration did not change).
  edit(change, fn) {
    const draft = clone(this.current);
    fn(draft);
    const slots = change.part === "gains" || change.part === "controller" ? [change.slot] : [0, 1];
    // The speed and a slot's name are not part of any simulation: nothing to check.
    const err = change.part === "speed" || change.part === "name" ? null : this.check(draft, slots);
    if (err) return err;
    this.current = draft;
    this.persist();
    this.emit(change);
    return null;
  }

  // Replaces the whole state (already valid: a lesson, a reset) and announces "all".
  replace(state, change = { part: "all" }) {
    const err = this.check(state);
    if (err) return err;
    this.current = clone(state);
    this.persist();
    this.emit(change);
    return null;
  }

  emit(change) {
    for (const fn of this.listeners) fn(change, this.current);
  }

  persist() {
    clearTimeout(this.persistTimer);
    this.persistTimer = setTimeout(() => this.persistNow(), PERSIST_DEBOUNCE_MS);
  }

  // Writes local storage and the URL hash now; resolves to the page's link.
  async persistNow() {
    clearTimeout(this.persistTimer);
    saveLocal(this.current);
    return writeHash(this.current);
  }
}
