// Every lesson runs from a fresh load through its link (?lesson=ID) and Play, and its claim holds
// on the page's own run (body[data-lesson-claim="held"]), with the verdict the core
// renders; an unknown lesson in a link says so. A screenshot of each lesson at 1280x720
// (a projector) lands in tests/artifacts/.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { LONG, artifacts, messages, open, playLesson, setup } from "./helpers.mjs";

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
  assert.ok(ids.length >= 8, `${ids.length} lessons`);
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
