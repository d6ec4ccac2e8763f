// Every lesson runs from a fresh load through its link (?lesson=ID) and Play, and its claim holds
// on the page's own run (body[data-lesson-claim="held"]), with the verdict the core
// renders; an unknown lesson in a link says so. A screenshot of each lesson at 1280x720
// (a projector) lands in tests/artifacts/. The summary across all lessons (the core's
// lessonSummary: every lesson and its counterfactual) shows a row per lesson, downloads
// the core's CSV and prints alone.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { join } from "node:path";
import { LONG, artifacts, messages, open, playLesson, setup } from "./helpers.mjs";
import { axeViolations, describe } from "./axe.mjs";

const ctx = setup();

async function lessonIds() {
  const page = await open(ctx);
  await page.waitForFunction(() => window.arclab?.lessons, null, { timeout: LONG });
  const ids = await page.evaluate(() => window.arclab.lessons());
  await page.close();
  return ids;
}

test("every lesson's link runs it and its claim holds", async () => {
  const ids = await lessonIds();
  assert.ok(ids.length >= 11, `${ids.length} lessons`);
  assert.ok(ids.includes("low-speed-pid") && ids.includes("paper-low-speed-miss"), ids.join(", "));
  for (const id of ids) {
    const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 } });
    // As fast as possible, remembered by the session as a lecturer's choice would be.
    await context.addInitScript(() => {
      if (!localStorage.getItem("arclab.session.v1")) {
        localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" }));
      }
    });
    const page = await open(ctx, `?lesson=${id}`, { context });
    await playLesson(page, id);
    const claim = await page.evaluate(() => document.body.dataset.lessonClaim);
    const verdict = await page.getByTestId("lesson-verdict").textContent();
    assert.equal(claim, "held", `${id}: ${verdict}`);
    assert.match(verdict, /Claim held\./, id);
    assert.match(verdict, /µm/, `${id}: the verdict quotes the run's figures`);
    await page.screenshot({ path: join(artifacts, `lesson-${id}-1280.png`) });
    assert.deepEqual(page.problems, [], id);
    await context.close();
  }
});

test("a lesson button applies the lesson; an unknown lesson in a link is named", async () => {
  const page = await open(ctx, "?lesson=no-such-lesson");
  await page.waitForFunction(() => document.body.dataset.done === "1", null, { timeout: LONG });
  const shown = (await messages(page)).join("\n");
  assert.match(shown, /no lesson “no-such-lesson”/, shown);
  await page.selectOption("#speed", "max");
  await page.getByTestId("lesson-pid-vs-dcarc").click();
  await playLesson(page, "pid-vs-dcarc");
  assert.equal(await page.evaluate(() => document.body.dataset.lessonClaim), "held");
  const ctrl = await page.evaluate(() => window.arclab.state().ctrl.map((c) => c.type));
  assert.deepEqual(ctrl, ["dcarc", "pid"]);
  assert.match(page.url(), /lesson=pid-vs-dcarc/);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("the summary across all lessons: a row per lesson, the core's CSV, printed alone", async () => {
  const page = await open(ctx, "", { viewport: { width: 1280, height: 720 } });
  await page.waitForFunction(() => document.body.classList.contains("ready"), null, { timeout: LONG });
  const ids = await page.evaluate(() => window.arclab.lessons());
  // The 44 runs go in a worker: the page answers while they run (a 50 ms timer, started
  // before the click, never fires more than 250 ms late).
  await page.evaluate(() => {
    const w = /** @type {any} */ (window);
    w.summaryLag = 0;
    let last = performance.now();
    w.summaryTimer = setInterval(() => {
      const now = performance.now();
      w.summaryLag = Math.max(w.summaryLag, now - last - 50);
      last = now;
    }, 50);
  });
  await page.getByTestId("lesson-summary-open").click();
  await page.waitForFunction(() => document.querySelector("#lesson-summary")?.getAttribute("data-state") === "done", null, { timeout: LONG * 2 });
  const lag = await page.evaluate(() => {
    const w = /** @type {any} */ (window);
    clearInterval(w.summaryTimer);
    return w.summaryLag;
  });
  assert.ok(lag < 250, `the page stalled ${lag} ms while the summary ran`);
  const rows = await page.$$eval("[data-testid='lesson-summary-table'] tbody tr", (trs) => trs.map((t) => t.dataset.lesson));
  assert.deepEqual(rows, ids);
  const lines = await page.getByTestId("lesson-summary-lines").textContent();
  assert.match(lines, /PID wins 1 of \d+ lessons, by [\d.]+x: low-speed-pid\./, lines);
  assert.match(lines, new RegExp(`${ids.length} of ${ids.length} claims held; in ${ids.length} of ${ids.length} the gap closed`), lines);
  const failed = await page.$$eval("[data-testid='lesson-summary-table'] td.failed", (c) => c.length);
  assert.equal(failed, 0, "every claim held and every gap closed (or opened) as its lesson says");
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("lesson-summary-csv").click()]);
  const csv = await readFile(await download.path(), "utf8");
  const csvLines = csv.trim().split("\n");
  assert.match(csvLines[0], /^id,title,figure,a,b,a_um,b_um,ratio_b_over_a,winner,advantage,claim_held,without/);
  assert.deepEqual(csvLines.slice(1).map((l) => l.split(",")[0]), ids);
  assert.ok(csvLines.slice(1).every((l) => l.endsWith(",true")), csv);
  await page.screenshot({ path: join(artifacts, "lesson-summary-1280.png") });
  const violations = await axeViolations(page);
  assert.deepEqual(violations, [], describe(violations));
  // Printed: the summary alone (the controls and plots hidden).
  await page.evaluate(() => (document.body.dataset.print = "summary"));
  await page.emulateMedia({ media: "print" });
  const seen = await page.evaluate(() => ({
    summary: getComputedStyle(document.querySelector("[data-testid='lesson-summary-table']")).visibility,
    controls: getComputedStyle(document.querySelector("#controls")).visibility,
    button: getComputedStyle(document.querySelector("[data-testid='lesson-summary-csv']")).display,
  }));
  assert.deepEqual(seen, { summary: "visible", controls: "hidden", button: "none" });
  await page.screenshot({ path: join(artifacts, "lesson-summary-print.png"), fullPage: true });
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("the Why, opened, shows the lesson's counterfactual: low-speed-pid's gap closes without the bristle damping", async () => {
  const context = await ctx.browser.newContext({ viewport: { width: 1280, height: 720 } });
  await context.addInitScript(() => localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" })));
  const page = await open(ctx, "?lesson=low-speed-pid", { context });
  await playLesson(page, "low-speed-pid");
  assert.equal(await page.evaluate(() => document.body.dataset.lessonClaim), "held");
  assert.equal(await page.getByTestId("lesson-counterfactual").count(), 0, "not run before the Why opens");
  await page.locator(".lesson-why summary").click();
  const cf = page.getByTestId("lesson-counterfactual");
  await cf.waitFor({ timeout: LONG });
  const text = await cf.textContent();
  assert.match(text, /bristle damping/, text);
  assert.match(text, /PID: [\d.]+ µm, DCARC: [\d.]+ µm .*: the gap closes to within 1\.3x\./, text);
  assert.match(await cf.getAttribute("class"), /\bheld\b/);
  await page.screenshot({ path: join(artifacts, "lesson-low-speed-pid-why-1280.png") });
  assert.deepEqual(page.problems, []);
  await context.close();
});
