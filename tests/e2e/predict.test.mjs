// Predict, then see: a lesson opened by its link (or from the list) waits armed at t = 0
// with no verdict anywhere in the page, asks the class to predict with choices the core
// makes from the lesson's claim, runs only on Play, locks the prediction during the run
// and, after it, shows the verdict and whether the prediction was right (judged here
// again from the page's own figures), with the Why folded. The presenter's keys: N / P
// the next / previous lesson, 1-4 a choice, Space Play, W the Why.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { LONG, artifacts, open, setup } from "./helpers.mjs";

const ctx = setup();

async function page(path, { speed = "max", width = 1400, height = 1000 } = {}) {
  const context = await ctx.browser.newContext({ viewport: { width, height } });
  await context.addInitScript((s) => localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: s })), speed);
  return open(ctx, path, { context });
}

// Nothing of a verdict in the page: no claim words, no Why, no judged prediction.
async function assertNoVerdict(p, when) {
  const html = await p.content();
  assert.ok(!/Claim held|Claim failed|: held\.|: failed\./.test(html), `${when}: a verdict is in the page`);
  assert.equal(await p.locator(".lesson-why").count(), 0, `${when}: a Why is in the page`);
  assert.equal(await p.locator("[data-testid=lesson-judged]").count(), 0, `${when}: a judged prediction is in the page`);
  assert.equal(await p.evaluate(() => document.body.dataset.lessonClaim), undefined, when);
  assert.ok(!/Claim/.test(await p.getByTestId("announce").textContent()), `${when}: the live region`);
}

// The choice the figures of the table (over the lesson's window) bear out, computed here
// from the claim the lesson carries: the test's own reading of the bins.
async function expectedChoice(p, id) {
  return p.evaluate((lid) => {
    const l = window.arclab.lessonData(lid);
    const key = { "max-error": "max_error_m", "constant-speed-error": "constant_velocity_error_m", "steady-stop-error": "steady_stop_error_m", "rms-error": "rms_error_m" }[l.claim.figure];
    const [a, b] = window.arclab.shownMetrics().metrics.map((m) => m[key]);
    if (l.claim.kind === "a-within") return a <= l.claim.bound_m * (1 + 1e-9) ? "within" : "beyond";
    const r = b / a;
    const f = l.claim.factor;
    return r >= f ? "a-far" : r >= 1 ? "a-near" : r > 1 / f ? "b-near" : "b-far";
  }, id);
}

test("a lesson opened by its link waits armed: no run and no verdict in the page until Play and the run's end", async () => {
  const p = await page("?lesson=pid-vs-dcarc", { speed: "realtime" });
  await p.waitForFunction(() => document.body.dataset.lessonState === "armed", null, { timeout: LONG });
  // Longer than the old start (0.3 s) and verdict (~3 s) took.
  await p.waitForTimeout(4500);
  assert.equal(await p.evaluate(() => document.body.dataset.lessonState), "armed");
  assert.equal(await p.evaluate(() => document.body.dataset.done), "0");
  assert.match(await p.locator("#status").textContent(), /^t = 0\.000 s .* paused$/);
  await assertNoVerdict(p, "armed");
  const card = await p.getByTestId("lesson-card").textContent();
  assert.match(card, /Predict first: Which slot has the smaller max \|e\| over the motion, and by how much\?/);
  assert.match(card, /press Play/);
  const choices = await p.$$eval(".lesson-predict input", (els) => els.map((e) => e.value));
  assert.deepEqual(choices, ["a-far", "a-near", "b-near", "b-far"]);
  await p.screenshot({ path: join(artifacts, "predict-armed-1400.png") });
  // A wrong prediction on purpose: B (PID) by 3x or more.
  await p.getByTestId("predict-b-far").check();
  assert.equal(await p.evaluate(() => document.body.dataset.lessonPrediction), "b-far");
  await p.getByTestId("play").click();
  await p.waitForFunction(() => document.body.dataset.lessonState === "running", null, { timeout: LONG });
  await p.waitForFunction(() => window.arclab.lengths()[0] > 2000, null, { timeout: LONG });
  assert.equal(await p.evaluate(() => document.body.dataset.done), "0", "still running in real time");
  await assertNoVerdict(p, "running");
  assert.equal(await p.getByTestId("predict-a-far").isDisabled(), true, "the prediction is locked during the run");
  await p.selectOption("#speed", "max");
  await p.waitForFunction(() => document.body.dataset.lessonState === "revealed", null, { timeout: LONG * 2 });
  assert.equal(await p.evaluate(() => document.body.dataset.lessonClaim), "held");
  const outcome = await expectedChoice(p, "pid-vs-dcarc");
  const text = await p.$eval(`[data-testid=predict-${outcome}]`, (e) => e.parentElement.textContent.replace(/^\s*\d\.\s*/, ""));
  assert.notEqual(outcome, "b-far");
  assert.equal(await p.evaluate(() => document.body.dataset.predictionRight), "no");
  assert.equal(await p.getByTestId("lesson-judged").textContent(), `Your prediction, “B (PID), by 3x or more”, was wrong: the run gave “${text}”.`);
  assert.match(await p.getByTestId("lesson-verdict").textContent(), /Claim held\./);
  assert.equal(await p.evaluate(() => document.querySelector(".lesson-why").open), false, "the Why waits to be opened, outside projector mode too");
  assert.deepEqual(p.problems, []);
  await p.context().close();
});

test("a lesson from the list waits armed too, and a right prediction is called right", async () => {
  const p = await page("");
  await p.waitForFunction(() => document.body.dataset.done === "1", null, { timeout: LONG });
  await p.getByTestId("lesson-disturbance-rejection").click();
  await p.waitForFunction(() => document.body.dataset.lessonState === "armed", null, { timeout: LONG });
  await p.waitForTimeout(1500);
  assert.equal(await p.evaluate(() => document.body.dataset.done), "0", "nothing ran");
  await assertNoVerdict(p, "armed from the list");
  // The claim says A is at least 3x smaller: predict that, and the table's figures
  // after the run must bear it out for the page to call it right.
  await p.getByTestId("predict-a-far").check();
  await p.getByTestId("play").click();
  await p.waitForFunction(() => document.body.dataset.lessonState === "revealed", null, { timeout: LONG * 2 });
  const outcome = await expectedChoice(p, "disturbance-rejection");
  assert.equal(await p.evaluate(() => document.body.dataset.predictionRight), outcome === "a-far" ? "yes" : "no");
  assert.equal(outcome, "a-far", "the claim held, so A is 3x smaller or more");
  assert.match(await p.getByTestId("lesson-judged").textContent(), /^Your prediction, “A \(DCARC\), by 3x or more”, was right\.$/);
  assert.deepEqual(p.problems, []);
  await p.context().close();
});

test("presenter keys: N and P step through the lessons armed, 1-4 predict, Space plays, W reveals the Why", async () => {
  const p = await page("", { width: 1280, height: 720 });
  await p.waitForFunction(() => document.body.dataset.done === "1", null, { timeout: LONG });
  const ids = await p.evaluate(() => window.arclab.lessons());
  await p.locator("body").press("n");
  await p.waitForFunction((id) => document.body.dataset.lesson === id && document.body.dataset.lessonState === "armed", ids[0], { timeout: LONG });
  await p.locator("body").press("n");
  await p.waitForFunction((id) => document.body.dataset.lesson === id && document.body.dataset.lessonState === "armed", ids[1], { timeout: LONG });
  await p.locator("body").press("p");
  await p.waitForFunction((id) => document.body.dataset.lesson === id && document.body.dataset.lessonState === "armed", ids[0], { timeout: LONG });
  assert.match(p.url(), new RegExp(`lesson=${ids[0]}`));
  await p.locator("body").press("2");
  assert.equal(await p.evaluate(() => document.body.dataset.lessonPrediction), "a-near");
  assert.equal(await p.getByTestId("predict-a-near").isChecked(), true);
  await p.locator("body").press("w"); // nothing to reveal yet
  await assertNoVerdict(p, "W before the run");
  await p.locator("body").press(" ");
  await p.waitForFunction(() => document.body.dataset.lessonState === "revealed", null, { timeout: LONG * 2 });
  await p.locator("body").press("3"); // after the run a key does not change the prediction
  assert.equal(await p.evaluate(() => document.body.dataset.lessonPrediction), "a-near");
  assert.equal(await p.evaluate(() => document.querySelector(".lesson-why").open), false);
  await p.locator("body").press("w");
  assert.equal(await p.evaluate(() => document.querySelector(".lesson-why").open), true, "W opens the Why");
  await p.screenshot({ path: join(artifacts, "predict-revealed-1280.png") });
  await p.locator("body").press("w");
  assert.equal(await p.evaluate(() => document.querySelector(".lesson-why").open), false, "W folds it again");
  assert.match(await p.locator(".plot-tools .hint").textContent(), /N \/ P: next \/ previous lesson.*W: the lesson’s Why/);
  assert.deepEqual(p.problems, []);
  await p.context().close();
});
