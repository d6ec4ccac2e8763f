// @ts-check
// Messaging with the model page's worker (worker.js): every request carries an id and
// resolves with the worker's answer; progress messages name the phase; a worker that
// cannot load fails every request at once with one message.

/**
 * @param {{progress: (phase: string) => void, fatal: (text: string) => void}} handlers
 */
export function connect({ progress, fatal }) {
  const worker = new Worker(new URL("./worker.js", import.meta.url), { type: "module" });
  /** @type {Map<number, {ok: (result: any) => void, fail: (err: Error) => void}>} */
  const pending = new Map();
  let nextId = 1;
  worker.onmessage = (e) => {
    const m = e.data;
    const p = pending.get(m.id);
    if (!p) return;
    if (m.progress) {
      progress(m.progress);
      return;
    }
    pending.delete(m.id);
    m.ok ? p.ok(m.result) : p.fail(new Error(m.error));
  };
  worker.onerror = (e) => {
    e.preventDefault();
    fatal(`the worker failed: ${e.message || "could not load js/model/worker.js or the wasm package"}`);
  };
  return {
    // One request: `op` and its arguments; resolves with the worker's result.
    /** @param {string} op @param {object} [args] @returns {Promise<any>} the worker's answer (its shape: model/types.js) */
    ask(op, args = {}) {
      const id = nextId++;
      return new Promise((ok, fail) => {
        pending.set(id, { ok, fail });
        worker.postMessage({ id, op, ...args });
      });
    },
    // Fails every request still waiting (the worker is gone).
    /** @param {string} text */
    failAll(text) {
      for (const p of pending.values()) p.fail(new Error(text));
      pending.clear();
    },
  };
}
