// Exercises to hand out: the lecturer's builder makes a link from the page's setup (a
// hidden payload change in the rig, the rig panel hidden, slot A locked, a question and
// its answer); the link opens that setup for a student with the rig panel hidden, slot A
// shown but not editable, the question on a card and the answer revealed on request.
// Through a lesson, the lesson runs and is judged; a broken exercise link says so and
// the page still runs.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, messages, open, setup, waitDone } from "./helpers.mjs";

const ctx = setup();

async function build(page, { hide = [], lock = [], question, answer }) {
  await page.getByTestId("exercise-builder").click();
  for (const k of hide) await page.getByTestId(`exercise-hide-${k}`).check();
  for (const k of lock) await page.getByTestId(`exercise-lock-${k}`).check();
  await page.getByTestId("exercise-question").fill(question);
  await page.getByTestId("exercise-answer").fill(answer);
  await page.getByTestId("exercise-make").click();
  await page.waitForFunction(() => document.querySelector("[data-testid=exercise-url]").value.includes("x="));
  return page.getByTestId("exercise-url").inputValue();
}

test("a built exercise hides the rig with its payload change, locks slot A and reveals the answer on request", async () => {
  const lecturer = await open(ctx);
  await waitDone(lecturer);
  const run = await lecturer.evaluate(() => Number(document.body.dataset.run));
  await lecturer.getByTestId("fx-payload").check();
  await waitDone(lecturer, run);
  const question = "Something changes on the rig during the run. What, and when? Use only the plots.";
  const answer = "The moving mass doubles (a payload) at t = 1 s: m̂ climbs, PID's error grows.";
  const url = await build(lecturer, { hide: ["rig"], lock: ["slot-A"], question, answer });
  assert.match(url, /[?&]x=/);
  assert.match(url, /#s=/);

  const student = await open(ctx, url.slice(ctx.url.length));
  await waitDone(student);
  assert.equal(await student.locator("#rig-panel").isVisible(), false, "the rig panel is hidden");
  assert.ok(await student.evaluate(() => window.arclab.state().rig.effects.some((e) => e.type === "payload")), "the payload change is in the run");
  assert.equal(await student.evaluate(() => document.getElementById("slot-A").inert), true, "slot A is locked");
  assert.equal(await student.locator("#slot-B").isVisible(), true);
  assert.equal(await student.evaluate(() => document.getElementById("slot-B").inert), false, "slot B can be tuned");
  assert.match(await student.getByTestId("exercise-question-text").textContent(), /What, and when\?/);
  assert.equal(await student.getByTestId("exercise-answer-text").isVisible(), false, "the answer waits");
  await student.getByTestId("exercise-reveal").click();
  assert.equal(await student.getByTestId("exercise-answer-text").isVisible(), true);
  assert.equal(await student.getByTestId("exercise-answer-text").textContent(), answer);
  assert.equal(await student.evaluate(() => document.getElementById("reset-all").disabled), true);
  assert.deepEqual(lecturer.problems, []);
  assert.deepEqual(student.problems, []);
});

test("an exercise through a lesson runs the lesson and judges it", async () => {
  const lecturer = await open(ctx, "?lesson=robust-vs-adaptive");
  await lecturer.waitForFunction(() => document.body.dataset.lessonClaim, null, { timeout: LONG * 2 });
  const url = await build(lecturer, { hide: ["figures"], question: "Which of the two keeps its error bounded under the disturbance?", answer: "DCARC" });
  assert.match(url, /lesson=robust-vs-adaptive/);
  const context = await ctx.browser.newContext();
  await context.addInitScript(() => localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" })));
  const student = await open(ctx, url.slice(ctx.url.length), { context });
  await student.waitForFunction(() => document.body.dataset.lesson === "robust-vs-adaptive" && document.body.dataset.lessonClaim, null, { timeout: LONG * 2 });
  assert.equal(await student.evaluate(() => document.body.dataset.lessonClaim), "held");
  assert.equal(await student.locator("#figures").isVisible(), false);
  assert.match(await student.getByTestId("exercise-question-text").textContent(), /bounded/);
  assert.deepEqual(student.problems, []);
});

test("a broken exercise link says what is wrong and the page still runs", async () => {
  for (const x of ["z.AAAA", "j.e30", "garbage!!", "j." + Buffer.from(JSON.stringify({ v: 1, hide: ["the-moon"], question: "q" })).toString("base64url")]) {
    const page = await open(ctx, `?x=${encodeURIComponent(x)}`);
    await waitDone(page);
    const texts = await messages(page);
    assert.ok(texts.some((t) => /exercise link could not be read/.test(t)), `${x}: ${texts.join(" | ")}`);
    assert.equal(await page.getByTestId("exercise-card").isVisible(), false);
    assert.ok((await page.evaluate(() => window.arclab.metrics()))[0].samples > 0, "the run ran");
    assert.deepEqual(page.problems, [], x);
    await page.context().close();
  }
});
