// The stage drawn: both slots' carriages on the track at the reference plus the error
// magnified by the stated factor K (a 1-2-5 step); the caption states K; a finished run
// follows the plots' cursor.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { artifacts, open, setup, waitDone } from "./helpers.mjs";

const ctx = setup();

test("each carriage is drawn at y_d + K e with K stated, and follows the cursor after the run", async () => {
  const context = await ctx.browser.newContext({ viewport: { width: 1400, height: 1000 } });
  await context.addInitScript(() => localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" })));
  const page = await open(ctx, "", { context });
  await waitDone(page);
  const end = await page.evaluate(() => window.arclab.stage());
  assert.ok(end, "the stage has drawn");
  assert.deepEqual(end.slots.map((s) => s.tag), ["A", "B"]);
  assert.ok(/^[125]0*$/.test(String(end.k)), `K = ${end.k} is a 1-2-5 step`);
  assert.ok(end.k >= 100, `micrometre errors on a 0.5 m track need K >= 100, got ${end.k}`);
  for (const s of end.slots) {
    assert.ok(Math.abs(s.drawn - (s.yd + end.k * (s.x - s.yd))) <= 1e-12, `${s.tag}: drawn ${s.drawn}`);
  }
  const caption = await page.getByTestId("stage-caption").textContent();
  assert.match(caption, new RegExp(`${end.k.toLocaleString("en")} × e`));
  // The run's end time, and the slots' positions there, are the records'.
  const lastX = await page.evaluate(() => window.arclab.lengths());
  assert.ok(lastX[0] > 0);
  await page.locator("#plot-position").scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(artifacts, "stage-1400.png") });
  // Hover the error plot at a quarter of its width: the stage shows that time.
  const box = await page.locator("#plot-error .u-over").boundingBox();
  await page.mouse.move(box.x + box.width * 0.25, box.y + box.height / 2);
  await page.waitForFunction((t) => window.arclab.stage().t < t * 0.5, end.t);
  const hover = await page.evaluate(() => window.arclab.stage());
  const expected = await page.evaluate(() => {
    const u = window.arclab.plot("error");
    return u.posToVal(u.cursor.left, "x");
  });
  assert.ok(Math.abs(hover.t - expected) < 1e-9, `stage at ${hover.t}, cursor at ${expected}`);
  // One error across the page: zoomed in to single samples, the stage's e at the cursor
  // is the error plot legend's e there (e = x_meas − y_d), to the digit.
  await page.evaluate((t) => window.arclab.setView(t, t + 0.01), Math.max(0, hover.t - 0.005));
  await page.mouse.move(box.x + box.width * 0.5 + 1, box.y + box.height / 2);
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2);
  await page.waitForFunction(() => {
    const s = window.arclab.stage();
    const v = window.arclab.view();
    return s && s.t > v.x0 && s.t < v.x1;
  });
  const pair = await page.evaluate(() => {
    const u = window.arclab.plot("error");
    const stage = window.arclab.stage();
    return ["A", "B"].map((tag) => {
      const k = u.series.findIndex((s) => String(s.label ?? "").startsWith(`${tag} `) && String(s.label).endsWith(" e"));
      const legend = u.root.querySelectorAll(".u-legend .u-series")[k]?.querySelector(".u-value")?.textContent ?? "";
      const drawn = stage.slots.find((s) => s.tag === tag);
      return { tag, legend, stage: drawn ? drawn.label.replace(/^.*: e = /, "") : "", t: stage.t, tLegend: u.data[0][u.cursor.idx] };
    });
  });
  for (const p of pair) {
    assert.ok(Math.abs(p.t - p.tLegend) < 1e-4, `${p.tag}: the stage at t = ${p.t}, the legend at ${p.tLegend}`);
    assert.equal(p.stage, p.legend, `${p.tag}: the stage's e and the legend's e at t = ${p.t}`);
  }
  assert.deepEqual(page.problems, []);
});
