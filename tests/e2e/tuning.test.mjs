// Gains: a change in slot B's panel replays (or retunes) slot B and leaves slot A's
// figures alone; invalid gains are refused with a message naming the gain; live
// tuning applies during a run; a diverging run says so and what to change.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, figures, messages, open, runId, setup, typeValue, waitDone } from "./helpers.mjs";

const ctx = setup();

test("changing B's kd changes B's figures and not A's", async () => {
  const page = await open(ctx);
  await waitDone(page);
  const before = await figures(page);
  const run = await runId(page);
  await typeValue(page, "gain-B-kd_v_s_per_m", "300");
  await waitDone(page, run); // the finished run replays with the new gain
  const after = await figures(page);
  assert.deepEqual(after.A, before.A, "slot A unchanged");
  assert.notEqual(after.B.max_error_m, before.B.max_error_m, "slot B's max error changed");
  assert.notEqual(after.B.rms_error_m, before.B.rms_error_m, "slot B's RMS error changed");
  const cfg = await page.evaluate(() => window.arclab.configs());
  assert.equal(cfg[1].controller.kd_v_s_per_m, 300, "slot B runs with kd = 300");
  assert.equal(cfg[0].controller.type, "dcarc");
  assert.equal(await page.getByTestId("gain-B-kd_v_s_per_m").inputValue(), "300");

  // ↺ brings the paper's default back, and with it the first figures.
  const run2 = await runId(page);
  await page.getByTestId("gain-B-kd_v_s_per_m-reset").click();
  await waitDone(page, run2);
  assert.deepEqual(await figures(page), before);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("invalid gains are refused with a message naming the gain", async () => {
  const page = await open(ctx);
  await waitDone(page);
  const before = await figures(page);

  await typeValue(page, "gain-B-kp_v_per_m", "-5");
  let shown = (await messages(page)).join("\n");
  assert.match(shown, /Slot B/);
  assert.match(shown, /kp/);
  assert.match(shown, /controller\.kp_v_per_m/);
  assert.match(await page.textContent("#gain-B-kp_v_per_m-msg"), /must be >= 0/);

  await typeValue(page, "gain-A-k1_per_s", "0");
  shown = (await messages(page)).join("\n");
  assert.match(shown, /Slot A.*k₁.*controller\.k1_per_s.*must be > 0/s);

  await typeValue(page, "gain-A-ks2_v_s_per_m", "abc");
  shown = (await messages(page)).join("\n");
  assert.match(shown, /kₛ₂: “abc” is not a number/);

  // Nothing was applied: the state keeps the previous gains, the figures stay.
  const state = await page.evaluate(() => window.arclab.state());
  assert.equal(state.ctrl[1].kp_v_per_m, 240000);
  assert.equal(state.ctrl[0].k1_per_s, 400);
  assert.equal(state.ctrl[0].ks2_v_s_per_m, 400);
  assert.deepEqual(await figures(page), before);

  // A valid value clears that gain's message.
  await typeValue(page, "gain-B-kp_v_per_m", "240000");
  shown = (await messages(page)).join("\n");
  assert.doesNotMatch(shown, /kp/);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("live tuning: a gain changed during a real-time run applies at once", async () => {
  const page = await open(ctx);
  await waitDone(page);
  // A 12 s paper run at real time leaves ample time to pause mid-run on a busy machine.
  let run = await runId(page);
  await page.selectOption("#trajectory", "paper-low-speed-1");
  await page.waitForFunction((n) => Number(document.body.dataset.run) > n && window.arclab.lengths()[1] > 500, run, {
    timeout: LONG,
  });
  run = await runId(page);
  await page.getByTestId("play").click(); // pause mid-run
  const t0 = await page.evaluate(() => window.arclab.lengths()[1]);
  assert.ok(t0 < 60401, "paused before the end");
  await typeValue(page, "gain-B-ki_v_per_m_s", "0");
  const cfg = await page.evaluate(() => window.arclab.configs());
  assert.equal(cfg[1].controller.ki_v_per_m_s, 0, "retuned in place");
  assert.equal(await runId(page), run, "no restart: the run goes on from where it was");
  assert.equal(await page.evaluate(() => window.arclab.lengths()[1]), t0, "paused: no samples ran");
  await page.selectOption("#speed", "max");
  await page.getByTestId("play").click();
  await waitDone(page, run - 1);
  assert.equal(await runId(page), run, "the same run finished");
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("a diverging run stops with a message saying when, why and what to change", async () => {
  const page = await open(ctx);
  await waitDone(page);
  await page.selectOption("#speed", "max");
  let run = await runId(page);
  await typeValue(page, "gain-B-kp_v_per_m", "1e6");
  await waitDone(page, run);
  run = await runId(page);
  await typeValue(page, "gain-B-kd_v_s_per_m", "0");
  await waitDone(page, run);
  const shown = (await messages(page)).join("\n");
  assert.match(shown, /Slot B \(PID\) stopped: simulation stopped at t = [\d.]+ s/);
  assert.match(shown, /left the travel/);
  assert.match(shown, /Lower slot B's gains/);
  const f = await figures(page);
  assert.match(f.A.max_error_m, /^\d/, "slot A still ran to the end");
  const nan = await page.evaluate(() =>
    window.arclab.plots.some((u) => u.data.some((col) => col.some((v) => typeof v === "number" && !Number.isFinite(v)))),
  );
  assert.ok(!nan, "no NaN or infinity handed to a plot");
  assert.doesNotMatch(await page.textContent("#metrics"), /NaN|Infinity/);
  assert.deepEqual(page.problems, []);
  await page.close();
});
