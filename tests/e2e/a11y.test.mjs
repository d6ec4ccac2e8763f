// WCAG 2.1 A and AA (axe-core, every rule of those tags) on both pages at 1280x720, in
// the states a class sees: the lab after its default run, in projector mode, with a
// lesson open and judged, with an exercise open (its answer revealed too), and the model
// page after analysing a mystery rig. Any violation fails the test, printed with its
// rule, the element's selector and axe's fix.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, open, setup, waitDone } from "./helpers.mjs";
import { axeViolations, count, describe } from "./axe.mjs";

const ctx = setup();
const VIEW = { width: 1280, height: 720 };

async function fastPage(path) {
  const context = await ctx.browser.newContext({ viewport: VIEW });
  await context.addInitScript(() => {
    if (!localStorage.getItem("arclab.session.v1")) localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" }));
  });
  return open(ctx, path, { context });
}

async function expectClean(page, what) {
  const v = await axeViolations(page);
  console.log(`axe ${what}: ${count(v)} violating node(s) in ${v.length} rule(s)`);
  assert.equal(v.length, 0, `${what}: WCAG 2.1 A/AA violations\n${describe(v)}`);
}

test("the lab after its default run has no WCAG 2.1 AA violation", async () => {
  const page = await fastPage("");
  await waitDone(page);
  await expectClean(page, "lab after the default run");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the lab in projector mode has no WCAG 2.1 AA violation", async () => {
  const page = await fastPage("?projector=1");
  await waitDone(page);
  await expectClean(page, "lab in projector mode");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the lab with a lesson open and judged has no WCAG 2.1 AA violation", async () => {
  const page = await fastPage("?lesson=pid-vs-dcarc");
  await page.waitForFunction(() => document.body.dataset.lesson === "pid-vs-dcarc" && document.body.dataset.lessonClaim, null, { timeout: LONG * 2 });
  await expectClean(page, "lab with a lesson");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the lab with an exercise open (and its answer shown) has no WCAG 2.1 AA violation", async () => {
  const ex = { v: 1, hide: ["rig"], lock: ["slot-A"], question: "Which slot keeps its error inside 5 µm?", answer: "Slot A (DCARC)." };
  const page = await fastPage(`?x=j.${Buffer.from(JSON.stringify(ex)).toString("base64url")}`);
  await waitDone(page);
  assert.equal(await page.getByTestId("exercise-card").isVisible(), true, "the exercise card is open");
  await expectClean(page, "lab with an exercise");
  await page.getByTestId("exercise-reveal").click();
  await expectClean(page, "lab with an exercise's answer shown");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the model page after analysing a mystery rig has no WCAG 2.1 AA violation", async () => {
  const context = await ctx.browser.newContext({ viewport: VIEW });
  const page = await open(ctx, "model.html", { context });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await expectClean(page, "model page before an analysis");
  await page.selectOption("[data-testid='mystery']", "bumpy-road");
  await page.click("[data-testid='mystery-load']");
  await page.waitForFunction(() => Number(document.body.dataset.ready) >= 1 && document.body.dataset.busy === "0", null, { timeout: LONG });
  await expectClean(page, "model page after a mystery's analysis");
  assert.deepEqual(page.problems, []);
  await context.close();
});
