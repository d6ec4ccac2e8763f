// Plots and transport: a drag zooms every plot to the same range and re-decimates it
// (more detail, same pixel budget), a double-click returns to the whole run; Step runs
// exactly N samples; the trajectory picker redraws the reference before any sample;
// the rig panel collapses; a custom trajectory shows "–" for the paper.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, figures, open, runId, setup, typeValue, waitDone } from "./helpers.mjs";

const ctx = setup();

test("drag-zoom re-decimates every plot over the new range; double-click resets", async () => {
  const page = await open(ctx);
  await waitDone(page);
  const box = await page.locator("#plot-error .u-over").boundingBox();
  const y = box.y + box.height / 2;
  // The cursor is synced: hovering one plot puts it at the same time in all of them.
  await page.mouse.move(box.x + box.width * 0.5, y);
  const lefts = await page.evaluate(() => window.arclab.plots.map((u) => u.cursor.left));
  for (const l of lefts) assert.ok(Math.abs(l - lefts[0]) < 1, `synced cursor ${JSON.stringify(lefts)}`);
  assert.ok(lefts[0] > 0, "cursor over the plot");
  await page.mouse.move(box.x + box.width * 0.2, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.3, y, { steps: 5 });
  await page.mouse.up();
  // The view changes at once; the plots follow at the next animation frame.
  await page.waitForFunction(() => {
    const { x0, x1 } = window.arclab.view();
    return x1 - x0 < 0.5 && window.arclab.plots.every((u) => u.scales.x.min === x0 && u.scales.x.max === x1);
  });
  const zoomed = await page.evaluate(() => {
    const { x0, x1 } = window.arclab.view();
    return {
      x0,
      x1,
      plots: window.arclab.plots.map((u) => ({ min: u.scales.x.min, max: u.scales.x.max, first: u.data[0][1], last: u.data[0].at(-2), n: u.data[0].length })),
    };
  });
  assert.ok(zoomed.x0 > 0.4 && zoomed.x1 < 0.9, `zoomed to [${zoomed.x0}, ${zoomed.x1}] s`);
  for (const p of zoomed.plots) {
    assert.ok(Math.abs(p.min - zoomed.x0) < 1e-9 && Math.abs(p.max - zoomed.x1) < 1e-9, "every plot shares the range");
    assert.ok(p.first >= zoomed.x0 - 1e-3 && p.last <= zoomed.x1 + 1e-3, `data decimated over the visible range only: ${JSON.stringify(p)} ${JSON.stringify(zoomed.x0)}`);
    assert.ok(p.n > 50, "the range is filled with samples");
  }
  // Shift+drag pans by the dragged fraction of the range.
  await page.keyboard.down("Shift");
  await page.mouse.move(box.x + box.width * 0.6, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.4, y, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.up("Shift");
  const panned = await page.evaluate(() => window.arclab.view());
  assert.ok(panned.x0 > zoomed.x0 + 1e-3, `panned right: ${zoomed.x0} -> ${panned.x0}`);
  assert.ok(Math.abs(panned.x1 - panned.x0 - (zoomed.x1 - zoomed.x0)) < 1e-9, "same width");

  await page.mouse.dblclick(box.x + box.width / 2, y);
  await page.waitForFunction(() => window.arclab.view().x0 === 0 && window.arclab.view().x1 > 2.5);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("min/max decimation keeps the peaks, and the growing run's plots equal a fresh decimation", async () => {
  const page = await open(ctx);
  await waitDone(page);
  const r = await page.evaluate(() => {
    const u = window.arclab.plot("error");
    const peak = (i) => Math.max(...u.data[i].filter((v) => typeof v === "number").map(Math.abs));
    const snap = () => window.arclab.plots.map((p) => p.data.map((col) => Array.from(col)));
    const during = snap();
    window.arclab.redrawFromScratch();
    const fresh = snap();
    const differing = during.map((p, k) => {
      const a = new Set(p[0]);
      const b = new Set(fresh[k][0]);
      return [...a].filter((x) => !b.has(x)).length + [...b].filter((x) => !a.has(x)).length;
    });
    return { peaks: [peak(1), peak(2)], metrics: window.arclab.metrics().map((m) => m.max_error_m * 1e6), differing, width: u.bbox.width };
  });
  for (const i of [0, 1]) {
    assert.ok(r.peaks[i] >= r.metrics[i] * 0.999, `slot ${i}: plotted peak ${r.peaks[i]} um >= figure ${r.metrics[i]} um`);
  }
  for (const d of r.differing) assert.ok(d <= 6, `decimated while running = decimated at once (${d} points differ)`);
  await page.close();
});

// Pausing mid-run needs a run long enough not to end first on a busy machine: the 12 s
// paper low-speed run at real time.
async function pauseDuringLongRun(page) {
  await waitDone(page);
  const run = await runId(page);
  await page.selectOption("#trajectory", "paper-low-speed-1");
  await page.waitForFunction((n) => Number(document.body.dataset.run) > n && window.arclab.lengths()[0] > 0, run, {
    timeout: LONG,
  });
  await page.getByTestId("play").click();
  assert.match(await page.textContent("#status"), /paused/);
}

test("Step runs N samples of both slots; Play continues to the end", async () => {
  const page = await open(ctx);
  await pauseDuringLongRun(page);
  const [a0, b0] = await page.evaluate(() => window.arclab.lengths());
  assert.equal(a0, b0, "both slots advance together");
  await page.getByTestId("step-n").fill("250");
  await page.getByTestId("step").click();
  assert.deepEqual(await page.evaluate(() => window.arclab.lengths()), [a0 + 250, b0 + 250]);
  assert.match(await page.textContent("#status"), /paused/);
  const run = await runId(page);
  await page.selectOption("#speed", "max");
  await page.getByTestId("play").click();
  await waitDone(page, run - 1);
  assert.equal(await runId(page), run, "Play went on with the same run");
  assert.deepEqual(await page.evaluate(() => window.arclab.lengths()), [60401, 60401]);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("a custom trajectory draws its reference before the run and has no paper figures", async () => {
  const page = await open(ctx);
  await pauseDuringLongRun(page); // paused: changed settings rebuild the run and wait at t = 0
  let run = await runId(page);
  await page.selectOption("#trajectory", "custom-s-curve");
  await page.waitForFunction((n) => Number(document.body.dataset.run) > n, run);
  run = await runId(page);
  await typeValue(page, "traj-distance_m", "80");
  await page.waitForFunction((n) => Number(document.body.dataset.run) > n, run);
  assert.deepEqual(await page.evaluate(() => window.arclab.lengths()), [0, 0], "nothing has run yet");
  const ref = await page.evaluate(() => {
    const u = window.arclab.plot("position");
    const ys = u.data[1].filter((v) => typeof v === "number");
    return { n: ys.length, min: Math.min(...ys), max: Math.max(...ys), xmax: u.scales.x.max };
  });
  assert.ok(ref.n > 100, "reference drawn before the run");
  assert.ok(Math.abs(ref.min + 50) < 1e-6 && Math.abs(ref.max - 30) < 1e-6, `from -50 to +30 mm: ${ref.min}..${ref.max}`);
  assert.ok(ref.xmax > 1, "the x axis spans the whole run");
  const state = await page.evaluate(() => window.arclab.state());
  assert.equal(state.trajectory.type, "s-curve");
  assert.equal(state.trajectory.distance_m, 0.08);
  assert.equal(state.trajectory.vmax_mps, 0.02, "the custom motion starts from the paper run's");
  run = await runId(page);
  await page.selectOption("#speed", "max");
  await page.getByTestId("play").click();
  await waitDone(page, run - 1);
  const f = await figures(page);
  assert.equal(f.paper.max_error_m, "–");
  assert.match(f.A.max_error_m, /^\d/);
  // Out of travel: the message says so and the previous trajectory stays.
  await typeValue(page, "traj-distance_m", "600");
  assert.match(await page.textContent("#messages"), /outside the travel/);
  assert.equal((await page.evaluate(() => window.arclab.state())).trajectory.distance_m, 0.08);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("the rig panel collapses, and effects toggle into the rig", async () => {
  const page = await open(ctx);
  await waitDone(page);
  const toggle = page.getByTestId("rig-toggle");
  assert.equal(await toggle.getAttribute("aria-expanded"), "true");
  await toggle.click();
  assert.equal(await toggle.getAttribute("aria-expanded"), "false");
  assert.ok(await page.locator("#rig-body").isHidden());
  await toggle.click();
  assert.ok(await page.locator("#rig-body").isVisible());

  const run = await runId(page);
  await page.getByTestId("fx-payload").check();
  await page.selectOption("#fx-lugre-damping", "constant");
  await waitDone(page, run);
  const rig = (await page.evaluate(() => window.arclab.configs()))[0].rig;
  assert.deepEqual(
    rig.effects.map((e) => e.type),
    ["lugre", "payload"],
  );
  assert.deepEqual(rig.effects[0].damping, { type: "constant" });
  // The typical payload (x1.3 at t = 1 s, feasible on this run) steps the true m in the
  // estimate plot from 0.12 to 0.156.
  const truth = await page.evaluate(() => {
    const u = window.arclab.plot("estimate");
    const i = u.series.findIndex((s) => s.label === "true m");
    const ys = u.data[i].filter((v) => typeof v === "number");
    return [Math.min(...ys), Math.max(...ys)];
  });
  assert.ok(Math.abs(truth[0] - 0.12) < 1e-9 && Math.abs(truth[1] - 0.12 * 1.3) < 1e-9, `true m ${truth}`);
  assert.deepEqual(page.problems, []);
  await page.close();
});
