// What one slider event costs at the JS/wasm boundary: a gain edit during a run is
// checked and applied by one call to the core (the slot's running session retunes,
// the core's error for that controller refuses the edit), the controller crossing as a
// typed object; the other slot and the shared configuration are not sent, and no
// JSON text crosses. Measured by serving the page a counting wrapper of pkg/arclab.js
// (counting.mjs).
import { test } from "node:test";
import assert from "node:assert/strict";
import { countWasmCalls } from "./counting.mjs";
import { LONG, messages, open, runId, setup, typeValue, waitDone } from "./helpers.mjs";

const ctx = setup();

// The calls one event makes, synchronously (the debounced relabel and the next frame
// are not the event's): `act` runs in the page between emptying the record and reading it.
async function callsOf(page, act, arg) {
  return page.evaluate(
    ([src, a]) => {
      const calls = globalThis.__wasmCalls;
      calls.length = 0;
      // eslint-disable-next-line no-new-func
      new Function("a", src)(a);
      return calls.splice(0);
    },
    [`(${act})(a)`, arg],
  );
}

// Moves a slider as a hand does: one input event at a new position.
function slide({ testid, pos }) {
  const range = /** @type {HTMLInputElement} */ (document.querySelector(`[data-testid="${testid}"]`));
  range.value = String(pos);
  range.dispatchEvent(new Event("input", { bubbles: true }));
}

const summary = (calls) => ({
  calls: calls.map((c) => c.name),
  jsonCrossings: calls.reduce((n, c) => n + c.json.length, 0),
  jsonChars: calls.reduce((n, c) => n + c.json.reduce((s, k) => s + k, 0), 0),
  typed: calls.reduce((n, c) => n + c.typed, 0),
});

test("a k1 slider event on slot A during a run: one call that checks and retunes, no JSON", async () => {
  const context = await ctx.browser.newContext({ viewport: { width: 1400, height: 1000 } });
  await countWasmCalls(context);
  const page = await open(ctx, "", { context });
  await waitDone(page);
  // A 12 s paper run at real time, paused mid-run: the edit retunes a running session.
  const run = await runId(page);
  await page.selectOption("#trajectory", "paper-low-speed-1");
  await page.waitForFunction((n) => Number(document.body.dataset.run) > n && window.arclab.lengths()[0] > 500, run, {
    timeout: LONG,
  });
  await page.getByTestId("play").click(); // pause
  const before = await page.evaluate(() => window.arclab.configs()[0].controller.k1_per_s);
  const pos = await page.getByTestId("gain-A-k1_per_s-range").inputValue();

  const calls = await callsOf(page, slide, { testid: "gain-A-k1_per_s-range", pos: Number(pos) + 25 });
  const s = summary(calls);
  console.log(`k1 slider event on slot A during a run: ${JSON.stringify(s)}`);
  const after = await page.evaluate(() => window.arclab.configs()[0].controller.k1_per_s);
  assert.notEqual(after, before, "the running session took the new k1");
  assert.equal(after, (await page.evaluate(() => window.arclab.state())).ctrl[0].k1_per_s, "the session runs the state's k1");

  assert.equal(s.calls.filter((n) => n === "Lab.prototype.retune").length, 1, "one retune, of slot A");
  assert.equal(s.jsonCrossings, 0, `no JSON text crosses: ${JSON.stringify(calls)}`);
  // Nothing validates a whole configuration: the controller is checked where it is applied.
  for (const name of ["sampleCount", "validateConfig", "validateController", "new Lab"]) {
    assert.ok(!s.calls.includes(name), `${name} is not called by a gain edit: ${s.calls.join(", ")}`);
  }
  // The retune, and (slot B runs PID, matched to slot A's k1) the tuning rule for the new k1.
  assert.ok(s.calls.length <= 2, `at most two calls: ${s.calls.join(", ")}`);
  assert.ok(s.calls.every((n) => n === "Lab.prototype.retune" || n === "pidRule"), s.calls.join(", "));

  // A refused value: the same one call answers the core's error, the session keeps its gains.
  const refused = summary(
    await callsOf(
      page,
      ({ testid }) => {
        const num = /** @type {HTMLInputElement} */ (document.querySelector(`[data-testid="${testid}"]`));
        num.value = "0";
        num.dispatchEvent(new Event("change", { bubbles: true }));
      },
      { testid: "gain-A-k1_per_s" },
    ),
  );
  console.log(`refused k1 = 0 on slot A during a run: ${JSON.stringify(refused)}`);
  assert.deepEqual(refused.calls, ["Lab.prototype.retune"]);
  assert.equal(refused.jsonCrossings, 0);
  assert.match((await messages(page)).join("\n"), /Slot A.*k₁.*controller\.k1_per_s.*must be > 0/s);
  assert.equal(await page.evaluate(() => window.arclab.configs()[0].controller.k1_per_s), after);
  assert.deepEqual(page.problems, []);
  await context.close();
});

test("a gain edit after the run: the controller alone is checked, then the run replays", async () => {
  const context = await ctx.browser.newContext({ viewport: { width: 1400, height: 1000 } });
  await countWasmCalls(context);
  const page = await open(ctx, "", { context });
  await waitDone(page);
  const run = await runId(page);
  const s = summary(await callsOf(page, ({ testid }) => {
    const num = /** @type {HTMLInputElement} */ (document.querySelector(`[data-testid="${testid}"]`));
    num.value = "300";
    num.dispatchEvent(new Event("change", { bubbles: true }));
  }, { testid: "gain-B-kd_v_s_per_m" }));
  console.log(`kd edit on slot B after the run: ${JSON.stringify(s)}`);
  assert.deepEqual(s.calls, ["validateController"]);
  assert.equal(s.jsonCrossings, 0);
  await waitDone(page, run);
  assert.equal((await page.evaluate(() => window.arclab.configs()))[1].controller.kd_v_s_per_m, 300);
  await typeValue(page, "gain-B-kd_v_s_per_m", "-1");
  assert.match((await messages(page)).join("\n"), /Slot B.*kd.*controller\.kd_v_s_per_m/s);
  assert.deepEqual(page.problems, []);
  await context.close();
});
