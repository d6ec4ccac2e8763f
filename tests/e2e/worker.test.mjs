// The model page's worker messaging (web/js/model/worker.js and its caller in
// web/js/model/page.js), hand-written rather than a library (README, "Worker
// messaging"): requests sent at once are answered one at a time, in order, each answer
// and each progress message carrying its request's id; a failing request answers with
// its error and leaves the worker's session as it was; a worker that cannot load stops
// the page with a message instead of leaving it waiting.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, open, setup } from "./helpers.mjs";

const ctx = setup();

test("requests sent at once are answered in order, by id, with progress before each answer", async () => {
  const page = await open(ctx, "model.html");
  const msgs = await page.evaluate(async () => {
    const w = new Worker(new URL("js/model/worker.js", location.href), { type: "module" });
    const out = [];
    const all = new Promise((resolve) => {
      w.onmessage = (e) => {
        out.push(e.data);
        if (out.filter((m) => "ok" in m).length === 6) resolve();
      };
    });
    // Posted without waiting for any answer.
    w.postMessage({ id: 1, op: "analyse", effects: [], window_s: 0.1 });
    w.postMessage({ id: 2, op: "mystery", name: "uphill", seed: 1, experiment: "sweep", load: true, label: "uphill" });
    w.postMessage({ id: 3, op: "analyse", effects: [], window_s: 0.1 });
    w.postMessage({ id: 4, op: "load", csv: "t,u,x\n0,0.1,0\n2e-4,abc,1e-7\n", name: "bad.csv" });
    w.postMessage({ id: 5, op: "nonsense" });
    w.postMessage({ id: 6, op: "rung", effects: ["offset"] });
    await all;
    w.terminate();
    // Drop the bulky results; keep what the protocol says.
    return out.map((m) =>
      "ok" in m
        ? {
            id: m.id,
            ok: m.ok,
            error: m.error,
            csvHead: m.result?.csv?.split("\n").find((l) => !l.startsWith("#")),
            kind: m.result?.info?.kind,
            verdict: m.result?.diagnosis?.verdict,
            rung: m.result ? Object.keys(m.result).length > 0 : undefined,
          }
        : { id: m.id, progress: m.progress },
    );
  });
  const answers = msgs.filter((m) => "ok" in m);
  assert.deepEqual(answers.map((m) => m.id), [1, 2, 3, 4, 5, 6], "one answer per request, in order");
  const [a1, a2, a3, a4, a5, a6] = answers;
  assert.equal(a1.ok, false);
  assert.equal(a1.error, "no measurement loaded");
  assert.equal(a2.ok, true, a2.error);
  assert.equal(a2.csvHead, "t,u,x,yd");
  assert.equal(a2.kind, "motion");
  assert.equal(a3.ok, true, `the analyse queued behind the load sees its session: ${a3.error}`);
  assert.equal(a3.verdict, "offset");
  assert.equal(a4.ok, false);
  assert.match(a4.error, /line 3, column "u"/);
  assert.equal(a5.ok, false);
  assert.match(a5.error, /unknown request nonsense/);
  assert.equal(a6.ok, true, `a failed load keeps the loaded session: ${a6.error}`);
  assert.equal(a6.rung, true);
  // Every progress message names a request that is being worked on: after the answer
  // to the one before it, before its own answer.
  const at = (id) => msgs.findIndex((m) => m.id === id && "ok" in m);
  const progress = msgs.map((m, i) => [m, i]).filter(([m]) => "progress" in m);
  assert.ok(progress.some(([m]) => m.id === 2) && progress.some(([m]) => m.id === 3), "progress for the long requests");
  for (const [m, i] of progress) {
    assert.equal(typeof m.progress, "string");
    assert.ok(i < at(m.id) && (m.id === 1 || i > at(m.id - 1)), `progress of request ${m.id} at ${i} out of turn`);
  }
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("a worker that cannot load stops the page with a message", async () => {
  const context = await ctx.browser.newContext();
  await context.route(/js\/model\/worker\.js$/, (r) => r.fulfill({ status: 404, contentType: "text/plain", body: "gone" }));
  const page = await open(ctx, "model.html", { context });
  await page.waitForFunction(() => document.body.dataset.failed === "1", null, { timeout: LONG });
  const text = await page.textContent("body");
  assert.match(text, /the worker failed/);
  assert.match(text, /bash scripts\/build-web\.sh/);
  assert.notEqual(await page.evaluate(() => document.body.dataset.started), "1", "the page did not start");
  assert.equal(await page.evaluate(() => document.body.dataset.busy ?? "0"), "0", "not left busy");
  await context.close();
});
