// @ts-check
// A page's state store: one place that holds the state, checks every edit before it is
// taken, persists it and tells the views what changed. The views never write the state
// themselves: they call `edit`, which answers null (taken) or the reason it was refused.
// Both pages use it: the lab (labstore.js: checked by the wasm core, kept in local
// storage and the URL hash) and the model page (model/store.js: the measurement and the
// analyses, kept in memory). A change is {part, slot?}: what changed, named by the page.

/** @typedef {{part: string, slot?: number}} Change */

/** A deep copy of plain JSON data. @template T @param {T} v @returns {T} */
const clone = (v) => JSON.parse(JSON.stringify(v));

const PERSIST_DEBOUNCE_MS = 150;

/**
 * @template S
 * @typedef {object} StoreOptions
 * @property {(state: S, change: Change) => S} [draft] a copy of the state an edit may change
 *   (default: a deep copy)
 * @property {(candidate: S, change: Change) => string | null} [check] why a candidate is refused, or null
 * @property {(state: S) => Promise<string> | void} [persist] keeps the state (debounced after each edit)
 */

/** @template S */
export class Store {
  /** @param {S} state a valid state @param {StoreOptions<S>} [options] */
  constructor(state, { draft = clone, check = () => null, persist } = {}) {
    this.current = state;
    this.draft = draft;
    this.checker = check;
    this.persister = persist;
    /** @type {((change: Change, state: S) => void)[]} */
    this.listeners = [];
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.persistTimer = undefined;
    /** @type {(candidate: S) => string | null} parts held fixed (an exercise's locks): why a candidate is refused */
    this.guard = () => null;
  }

  get state() {
    return this.current;
  }

  // fn(change, state): called after every accepted edit.
  /** @param {(change: Change, state: S) => void} fn */
  subscribe(fn) {
    this.listeners.push(fn);
    return () => {
      this.listeners = this.listeners.filter((f) => f !== fn);
    };
  }

  // Applies `fn(draft)` to a copy of the state; when the check accepts the result, it
  // becomes the state, is persisted and announced as `change`. Returns null or the
  // reason it was refused (the state is then unchanged).
  /** @param {Change} change @param {(draft: S) => void} fn */
  edit(change, fn) {
    const draft = this.draft(this.current, change);
    fn(draft);
    const err = this.guard(draft) ?? this.checker(draft, change);
    if (err) return err;
    this.current = draft;
    this.persist();
    this.emit(change);
    return null;
  }

  // Replaces the whole state (a lesson, a reset) and announces `change`.
  /** @param {S} state @param {Change} [change] */
  replace(state, change = { part: "all" }) {
    const err = this.guard(state) ?? this.checker(state, change);
    if (err) return err;
    this.current = clone(state);
    this.persist();
    this.emit(change);
    return null;
  }

  /** @param {Change} change */
  emit(change) {
    for (const fn of this.listeners) fn(change, this.current);
  }

  persist() {
    if (!this.persister) return;
    clearTimeout(this.persistTimer);
    this.persistTimer = setTimeout(() => this.persistNow(), PERSIST_DEBOUNCE_MS);
  }

  // Keeps the state now; resolves to what the persister answers (the lab: the page's link).
  /** @returns {Promise<string>} */
  async persistNow() {
    clearTimeout(this.persistTimer);
    const answer = await this.persister?.(this.current);
    return typeof answer === "string" ? answer : "";
  }
}
