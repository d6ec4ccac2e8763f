// @ts-check
// The summary across all lessons, computed off the page's thread: the core runs every
// lesson and its counterfactual (44 runs, seconds), so the page keeps answering while it
// does. One request, one answer: {ok, result} or {ok: false, error}.

import init, { lessonSummary } from "../pkg/arclab.js";

/** The worker's side of the channel (the page is type-checked against the DOM's types). */
const scope = /** @type {{postMessage(message: unknown): void, onmessage: ((e: MessageEvent) => void) | null}} */ (
  /** @type {unknown} */ (self)
);

const ready = init();
scope.onmessage = async () => {
  try {
    await ready;
    scope.postMessage({ ok: true, result: lessonSummary() });
  } catch (err) {
    scope.postMessage({ ok: false, error: String(/** @type {Error} */ (err)?.message ?? err) });
  }
};
