// The built page, served statically, runs the default paper run in both slots (A =
// DCARC, B = PID), draws every plot, fills the figures table beside the paper's
// numbers, with no console errors; a bad configuration shows its message naming the
// field; a page whose wasm cannot load says so instead of staying blank.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { LONG, artifacts, figures, messages, open, setup, typeValue, waitDone } from "./helpers.mjs";

const ctx = setup();

test("default run draws every plot and fills the figures for both slots, without console errors", async () => {
  const page = await open(ctx);
  // Mid-run: the reference is drawn over the whole time axis before the traces reach it.
  await page.waitForFunction(() => window.arclab?.lengths()[0] > 0, null, { timeout: LONG });
  await page.screenshot({ path: join(artifacts, "page-running.png") });
  await waitDone(page);

  const plots = await page.evaluate(() =>
    window.arclab.plots.map((u) => ({
      cls: u.root.className,
      series: u.series.slice(1).map((s, i) => ({
        label: s.label,
        finite: u.data[i + 1].filter((v) => typeof v === "number" && Number.isFinite(v)).length,
        nan: u.data[i + 1].some((v) => typeof v === "number" && Number.isNaN(v)),
      })),
      points: u.data[0].length,
      xmax: u.scales.x.max,
    })),
  );
  assert.equal(plots.length, 5, "five plots");
  for (const p of plots) {
    assert.ok(p.points > 50, `${p.cls}: ${p.points} points`);
    assert.ok(p.points <= 6 * 1400, `${p.cls}: decimated to the plot's pixels (${p.points} points)`);
    assert.ok(p.series.some((s) => s.finite > 50), `${p.cls}: a non-empty series`);
    for (const s of p.series) assert.ok(!s.nan, `${p.cls} ${s.label}: no NaN`);
    assert.ok(Math.abs(p.xmax - 2.5776) < 1e-3, `${p.cls}: shared x axis to the end of the run (${p.xmax})`);
  }
  const byClass = (c) => plots.find((p) => p.cls.includes(c)).series;
  for (const label of ["A DCARC e", "B PID e"]) {
    assert.ok(byClass("uplot-error").find((s) => s.label === label)?.finite > 100, `${label} drawn`);
  }
  assert.ok(byClass("uplot-estimate").find((s) => s.label === "true m")?.finite > 1, "true m drawn");

  const f = await figures(page);
  for (const slot of ["A", "B"]) {
    for (const [key, text] of Object.entries(f[slot])) {
      assert.match(text, /^\d+(\.\d+)?$/, `${slot} ${key} is a number: "${text}"`);
    }
  }
  const maxA = Number(f.A.max_error_m);
  const maxB = Number(f.B.max_error_m);
  assert.ok(maxA > 0 && maxA < 20, `DCARC max |e| ${maxA} um within the paper's 20 um`);
  assert.ok(maxB > maxA, `PID (${maxB} um) errs more than DCARC (${maxA} um)`);
  assert.equal(f.paper.max_error_m, "≤ 20", "the paper's figure is printed beside ours");
  assert.equal(f.paper.constant_velocity_error_m, "≤ 5");
  assert.equal(f.paper.rms_error_m, "–");

  await page.evaluate(() => window.scrollTo(0, 0)); // the sticky top bar belongs at the top
  await page.screenshot({ path: join(artifacts, "page.png"), fullPage: true });
  assert.deepEqual(page.problems, []);
  assert.deepEqual(await messages(page), []);
  await page.close();
});

test("an invalid configuration raises an error naming the field, in the API and in the page", async () => {
  const page = await open(ctx);
  await waitDone(page);
  const message = await page.evaluate(async () => {
    const m = await import("./pkg/arclab.js");
    const cfg = JSON.parse(m.defaultConfigJson("paper-high-speed", "pid"));
    cfg.sensor.sample_rate_hz = -1;
    try {
      new m.Lab(JSON.stringify(cfg));
      return "accepted";
    } catch (e) {
      return e.message;
    }
  });
  assert.match(message, /sensor\.sample_rate_hz/);

  // The same mistake typed into the rig panel: the page says which field and keeps running.
  await typeValue(page, "sensor-sample_rate_hz", "-1");
  const shown = await messages(page);
  assert.ok(
    shown.some((t) => /sensor\.sample_rate_hz/.test(t) && /fs/.test(t)),
    `message names the field: ${JSON.stringify(shown)}`,
  );
  assert.equal(await page.getByTestId("sensor-sample_rate_hz").getAttribute("aria-invalid"), "true");
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("a page whose WebAssembly cannot load shows what to do instead of a blank page", async () => {
  const c = await ctx.browser.newContext();
  await c.route("**/arclab_bg.wasm", (route) => route.abort());
  const page = await open(ctx, "", { context: c });
  await page.waitForSelector("body[data-failed='1']", { timeout: LONG });
  const text = await page.textContent("#messages");
  assert.match(text, /WebAssembly/);
  assert.match(text, /build-web\.sh/);
  await c.close();
});
