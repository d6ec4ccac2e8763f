// Exercises to hand out: the lecturer's builder makes a link from the page's setup (a
// hidden payload change in the rig, the rig panel hidden, slot A locked, a question and
// its answer); the link opens that setup for a student with the rig panel hidden, slot A
// shown but not editable and the question on a card, and carries no answer (the
// lecturer's own link does), and the hidden rig only sealed (not readable when decoded
// as the page decodes a link; the lecturer's link carries it). Each leak closed: no true values drawn with the rig
// hidden; a locked trajectory not changed by the top bar, a reload, the lesson list or
// the keys; through a lesson with the figures hidden, no claim, Why or figure until the
// student asks. A broken exercise link says so and the page still runs.
import { test } from "node:test";
import assert from "node:assert/strict";
import { inflateRawSync } from "node:zlib";
import { LONG, messages, open, playLesson, setup, waitDone } from "./helpers.mjs";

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

// Every text a link carries, decoded: the exercise token (?x=) and the state (#s=),
// inflated as the page does, so a test can look for an answer in them.
function linkTexts(url) {
  const u = new URL(url);
  const tokens = [u.searchParams.get("x"), new URLSearchParams(u.hash.slice(1)).get("s")].filter(Boolean);
  return tokens.map((t) => {
    const bytes = Buffer.from(t.slice(2), "base64url");
    return (t.startsWith("z.") ? inflateRawSync(bytes) : bytes).toString("utf8");
  });
}

// The tokens of a link decoded by the page's own decodeState (state.js), as JSON texts.
function pageDecoded(page, url) {
  const u = new URL(url);
  const tokens = [u.searchParams.get("x"), new URLSearchParams(u.hash.slice(1)).get("s")].filter(Boolean);
  return page.evaluate(async (ts) => {
    const m = await import("./js/state.js");
    return Promise.all(ts.map(async (t) => JSON.stringify(await m.decodeState(t))));
  }, tokens);
}

const FAST = { v: 1, speed: "max" };
async function fastContext() {
  const context = await ctx.browser.newContext({ viewport: { width: 1400, height: 1000 } });
  await context.addInitScript((s) => localStorage.getItem("arclab.session.v1") || localStorage.setItem("arclab.session.v1", JSON.stringify(s)), FAST);
  return context;
}

test("a built exercise hides the rig with its payload change, locks slot A; the students' link has no answer, the lecturer's reveals it", async () => {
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
  // The answer is not in the students' link, in any form (the token decoded and inflated).
  for (const text of linkTexts(url)) assert.ok(!text.includes(answer), `the students' link carries the answer: ${text.slice(0, 200)}`);
  assert.ok(linkTexts(url).some((t) => t.includes("What, and when?")), "the question is in it");
  const keyUrl = await lecturer.getByTestId("exercise-answer-url").inputValue();
  assert.ok(linkTexts(keyUrl).some((t) => t.includes(answer)), "the lecturer's link has the answer");
  // The hidden rig is not readable in the students' link either: decoded as the page
  // decodes a state (its own decodeState), no payload change and none of its values;
  // the lecturer's link carries them.
  const payload = await lecturer.evaluate(() => window.arclab.state().rig.effects.find((e) => e.type === "payload"));
  assert.ok(payload, "the lecturer's rig has the payload change");
  const readable = (texts) => texts.filter((t) => t.includes('"payload"') || t.includes(`"mass_ratio":${payload.mass_ratio}`) || t.includes(`"time_s":${payload.time_s}`));
  assert.deepEqual(readable(linkTexts(url)), [], "the students' link carries the hidden rig readable");
  assert.deepEqual(readable(await pageDecoded(lecturer, url)), [], "the page's own decodeState reads the hidden rig from the students' link");
  assert.equal(readable(linkTexts(keyUrl)).length, 1, "the lecturer's link carries the rig");

  const student = await open(ctx, url.slice(ctx.url.length));
  await waitDone(student);
  assert.equal(await student.locator("#rig-panel").isVisible(), false, "the rig panel is hidden");
  assert.ok(await student.evaluate(() => window.arclab.state().rig.effects.some((e) => e.type === "payload")), "the payload change is in the run");
  assert.equal(await student.evaluate(() => document.getElementById("slot-A").inert), true, "slot A is locked");
  assert.equal(await student.locator("#slot-B").isVisible(), true);
  assert.equal(await student.evaluate(() => document.getElementById("slot-B").inert), false, "slot B can be tuned");
  assert.match(await student.getByTestId("exercise-question-text").textContent(), /What, and when\?/);
  assert.equal(await student.getByTestId("exercise-reveal").count(), 0, "nothing to reveal in the students' link");
  const html = await student.content();
  assert.ok(!html.includes(answer), "the answer is nowhere in the students' page");
  assert.match(await student.getByTestId("exercise-no-answer").textContent(), /lecturer has it/);
  assert.equal(await student.evaluate(() => document.getElementById("reset-all").disabled), true);
  // What leaves the student's page keeps the rig sealed: Copy link and the saved session.
  const shared = await student.evaluate(() => window.arclab.shareUrl());
  assert.deepEqual(readable(linkTexts(shared)), [], "the student's Copy link carries the hidden rig readable");
  assert.deepEqual(readable([await student.evaluate(() => localStorage.getItem("arclab.session.v1") ?? "")]), [], "the student's saved session holds the rig readable");
  // The students' state without its exercise: the sealed rig is not opened.
  const bare = new URL(url);
  bare.searchParams.delete("x");
  const unsealed = await open(ctx, bare.href.slice(ctx.url.length));
  await waitDone(unsealed);
  assert.equal(await unsealed.evaluate(() => window.arclab.state().rig.effects.some((e) => e.type === "payload")), false, "without the exercise the sealed rig stays sealed");
  assert.ok((await messages(unsealed)).some((m) => /sealed/.test(m)), "and the page says so");
  await unsealed.context().close();

  const key = await open(ctx, keyUrl.slice(ctx.url.length));
  await waitDone(key);
  assert.equal(await key.getByTestId("exercise-answer-text").isVisible(), false, "the answer waits");
  await key.getByTestId("exercise-reveal").click();
  assert.equal(await key.getByTestId("exercise-answer-text").textContent(), answer);
  assert.deepEqual(lecturer.problems, []);
  assert.deepEqual(student.problems, []);
  assert.deepEqual(key.problems, []);
});

test("with the rig hidden the estimate plots draw no true value (the payload's step is the answer)", async () => {
  const ex = { v: 1, hide: ["rig"], lock: [], question: "What changes during the run?" };
  const token = "j." + Buffer.from(JSON.stringify(ex)).toString("base64url");
  for (const projector of ["0", "1"]) {
    const page = await open(ctx, `?projector=${projector}`);
    await waitDone(page);
    const labels = (p = page) => p.evaluate(() => window.arclab.plots.flatMap((u) => u.series.map((s) => String(s.label ?? ""))));
    assert.ok((await labels()).some((l) => /^true /.test(l)), `projector=${projector}: without an exercise the true values are drawn`);
    const url = new URL(await page.evaluate(() => window.arclab.shareUrl()));
    url.searchParams.set("x", token);
    await page.context().close();
    const student = await open(ctx, url.href.slice(ctx.url.length));
    await waitDone(student);
    const shown = await labels(student);
    assert.deepEqual(shown.filter((l) => /^true /.test(l)), [], `projector=${projector}: ${shown.join(", ")}`);
    const subs = await student.$$eval("span.sub", (els) => els.map((e) => e.textContent).join(" | "));
    assert.ok(!/dashed: (the rig's )?true value/.test(subs), subs);
    assert.deepEqual(student.problems, []);
    await student.context().close();
  }
});

test("a locked trajectory stays locked in the top bar, through a reload, the lesson list and the keys", async () => {
  const ex = { v: 1, hide: [], lock: ["trajectory", "slot-A"], question: "Tune slot B to match A." };
  const context = await fastContext();
  const lecturer = await open(ctx, "", { context });
  await waitDone(lecturer);
  const url = new URL(await lecturer.evaluate(() => window.arclab.shareUrl()));
  url.searchParams.set("x", "j." + Buffer.from(JSON.stringify(ex)).toString("base64url"));
  const page = await open(ctx, url.href.slice(ctx.url.length), { context });
  await waitDone(page);
  const before = await page.evaluate(() => window.arclab.state());
  // The top bar's trajectory menu: disabled; its change event (as a script or an old
  // page would send) is refused by the store.
  assert.equal(await page.evaluate(() => document.getElementById("trajectory").disabled), true, "the menu is locked");
  await page.evaluate(() => {
    const s = document.getElementById("trajectory");
    s.value = "paper-low-speed-2";
    s.dispatchEvent(new Event("change"));
  });
  await page.waitForTimeout(400);
  assert.equal((await page.evaluate(() => window.arclab.state())).traj, before.traj, "the trajectory did not change");
  assert.equal(await page.evaluate(() => document.getElementById("trajectory").value), before.traj, "the menu shows it back");
  // The lesson list: locked (a lesson would replace the locked parts), and a click that
  // gets through anyway (a script) and the presenter's N key open nothing.
  assert.equal(await page.evaluate(() => document.getElementById("lessons-panel").inert), true, "the lesson list is locked");
  await page.evaluate(() => document.querySelector("[data-testid='lesson-low-speed-friction']").click());
  await page.locator("body").press("n");
  await page.waitForTimeout(400);
  const after = await page.evaluate(() => window.arclab.state());
  assert.equal(await page.evaluate(() => document.body.dataset.lesson), undefined, "no lesson opened");
  assert.deepEqual([after.traj, after.ctrl[0]], [before.traj, before.ctrl[0]], "trajectory and slot A as the exercise set them");
  assert.match(await page.getByTestId("exercise-card").textContent(), /locked: Trajectory, Slot A, Lessons list/);
  // A reload keeps them (the stored session and the link hold the exercise's setup).
  await page.reload();
  await waitDone(page);
  const reloaded = await page.evaluate(() => window.arclab.state());
  assert.deepEqual([reloaded.traj, reloaded.ctrl[0]], [before.traj, before.ctrl[0]]);
  assert.deepEqual(page.problems, []);
  await context.close();
});

test("an exercise through a lesson with the figures hidden shows no claim, no Why and no figure until asked", async () => {
  const lecturer = await open(ctx, "?lesson=robust-vs-adaptive");
  await lecturer.waitForFunction(() => document.body.dataset.lessonState === "armed", null, { timeout: LONG * 2 });
  const url = await build(lecturer, { hide: ["figures"], question: "Which of the two keeps its error bounded under the disturbance?", answer: "DCARC" });
  assert.match(url, /lesson=robust-vs-adaptive/);
  const student = await open(ctx, url.slice(ctx.url.length), { context: await fastContext() });
  await playLesson(student, "robust-vs-adaptive");
  await student.waitForFunction(() => document.body.dataset.done === "1", null, { timeout: LONG });
  assert.equal(await student.evaluate(() => document.body.dataset.lessonState), "withheld");
  assert.equal(await student.locator("#figures").isVisible(), false);
  const html = await student.content();
  assert.ok(!/Claim held|Claim failed/.test(html), "no claim verdict in the page");
  assert.equal(await student.locator(".lesson-why").count(), 0, "no Why");
  assert.ok(!/µm/.test(await student.getByTestId("lesson-card").textContent()), "no figure on the lesson card");
  assert.ok(!/µm/.test(await student.getByTestId("announce").textContent()), "none said in the live region");
  assert.equal(await student.evaluate(() => document.body.dataset.lessonClaim), undefined);
  assert.match(await student.getByTestId("exercise-question-text").textContent(), /bounded/);
  // Asked for, the lesson's verdict is computed from the run (no answer in the link).
  await student.getByTestId("lesson-unwithhold").click();
  assert.equal(await student.evaluate(() => document.body.dataset.lessonClaim), "held");
  assert.match(await student.getByTestId("lesson-verdict").textContent(), /Claim held\..*µm/s);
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
