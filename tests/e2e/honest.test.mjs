// What a class sees is what the physics says (issue 8): the amplifier check before a
// run and the saturation marks during it, each estimate's convergence, and PID's stated
// tuning rule with its auto-tune button.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, figures, messages, open, runId, setup, typeValue, waitDone } from "./helpers.mjs";

const ctx = setup();

async function tickPayload(page) {
  const run = await runId(page);
  await page.getByTestId("fx-payload").check();
  await waitDone(page, run);
}

test("the rig panel's payload tick gives a feasible run, with no warning, that DCARC tracks better than PID", async () => {
  const page = await open(ctx);
  await waitDone(page);
  await page.selectOption("#speed", "max");
  await tickPayload(page);
  const rig = (await page.evaluate(() => window.arclab.configs()))[0].rig;
  assert.ok(rig.effects.some((e) => e.type === "payload"), "the payload acts");
  const checks = await page.evaluate(() => window.arclab.feasibility());
  assert.deepEqual(
    checks.map((c) => c.verdict),
    ["feasible", "feasible"],
  );
  const shown = (await messages(page)).join("\n");
  assert.doesNotMatch(shown, /Infeasible|Marginal|amplifier/i, shown);
  assert.equal(await page.locator("#messages .message.warn").count(), 0);
  const f = await figures(page);
  const [a, b] = [Number(f.A.max_error_m), Number(f.B.max_error_m)];
  assert.ok(a > 0 && a < b, `DCARC max |e| ${a} µm below PID's ${b} µm`);
  assert.ok(Number(f.A.rms_error_m) < Number(f.B.rms_error_m), "and its RMS error too");
  for (const slot of ["A", "B"]) {
    assert.ok(Number(f[slot].max_applied_control_v) <= 10, `${slot}: the amplifier gives at most 10 V`);
    assert.match(f[slot].saturated_s, /^\d+\.\d+$/, `${slot}: time saturated reported`);
  }
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("payload x2 warns before the run that it is infeasible, naming the peak in volts, and the run marks saturation", async () => {
  const page = await open(ctx);
  await waitDone(page);
  await page.selectOption("#speed", "max");
  await tickPayload(page);
  const run = await runId(page);
  await typeValue(page, "fx-payload-mass_ratio", "2");
  // The warning is there from the start of the run, not only after it.
  await page.waitForFunction((n) => Number(document.body.dataset.run) > n, run, { timeout: LONG });
  const warn = page.locator("#messages .message.warn");
  assert.equal(await warn.count(), 1, "one amplifier warning");
  const text = await warn.textContent();
  assert.match(text, /Infeasible: the reference needs (\d+\.\d+)\sV at t = [\d.]+ s/, text);
  const peak = Number(/needs (\d+\.\d+)\sV/.exec(text)[1]);
  assert.ok(peak > 11 && peak < 12.5, `peak ${peak} V (about 11.7 V)`);
  assert.match(text, /\d+\s% beyond the 10\sV amplifier/, text);
  assert.match(text, /u max/, "says what to change");
  await waitDone(page, run);

  // During the run: the control and error plots shade where the amplifier limited u.
  const bands = await page.evaluate(() => window.arclab.saturation());
  for (const b of bands) assert.ok(b.intervals.length > 0, `slot ${b.tag}: saturation marked`);
  assert.match(await page.getByTestId("sat-note-control").textContent(), /amplifier at its limit in slots A and B/);
  assert.ok(await page.getByTestId("sat-note-error").isVisible());
  const f = await figures(page);
  for (const slot of ["A", "B"]) {
    assert.ok(Number(f[slot].max_control_v) > 10, `${slot}: commanded |u| ${f[slot].max_control_v} V beyond the limit`);
    assert.equal(f[slot].max_applied_control_v, "10.0", `${slot}: applied |u| is the 10 V limit`);
    assert.ok(Number(f[slot].saturated_s) > 0.05, `${slot}: ${f[slot].saturated_s} s at the limit`);
  }
  assert.match(await page.textContent("#metrics-note"), /The amplifier limited u for 10 ms or more \(A for [\d.]+ s from t = /);
  assert.match(await page.getByTestId("conv-caveat").textContent(), /frozen while the amplifier limited u/);

  // Back to the typical x1.3: the warning goes, with the marks' reason.
  const run2 = await runId(page);
  await page.getByTestId("fx-payload-mass_ratio-reset").click();
  await waitDone(page, run2);
  assert.equal(await page.locator("#messages .message.warn").count(), 0);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("a clip shorter than the core's threshold is shaded but gets no banner; the threshold is said when one does", async () => {
  // The paper's 2 m/s run: PID touches the 10 V limit for a fraction of a millisecond.
  const page = await open(ctx);
  await waitDone(page);
  const matters = await page.evaluate(async () => (await import("./js/labels.js")).description().saturation_matters_s);
  assert.equal(matters, 0.01, "the core's threshold");
  const m = await page.evaluate(() => window.arclab.metrics());
  const clipped = m.map((x) => x.saturated_s);
  assert.ok(clipped.some((s) => s > 0) && clipped.every((s) => s < matters), `a short clip on this run: ${clipped}`);
  const note = await page.textContent("#metrics-note");
  assert.ok(!/amplifier limited u/.test(note), note);
  assert.equal(await page.getByTestId("conv-caveat").count(), 0, "no frozen-adaptation caveat for it");
  const bands = await page.evaluate(() => window.arclab.saturation());
  assert.ok(bands.some((b) => b.intervals.length > 0), "still shaded on the plots");
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("the excitation preset is offered and shows all four DCARC estimates converged", async () => {
  const page = await open(ctx);
  await waitDone(page);
  await page.selectOption("#speed", "max");
  const lab = await page.$$eval("#trajectory optgroup[label='Lab runs'] option", (os) => os.map((o) => o.value));
  assert.ok(lab.includes("excitation"), `lab runs: ${lab}`);
  const paper = await page.$$eval("#trajectory optgroup[label^='Paper'] option", (os) => os.map((o) => o.value));
  assert.ok(!paper.includes("excitation"), "not listed as a paper run");
  const run = await runId(page);
  await page.selectOption("#trajectory", "excitation");
  await waitDone(page, run);
  const gamma = (await page.evaluate(() => window.arclab.configs()))[0].controller.gamma;
  assert.deepEqual(gamma, [20, 2000, 2000, 2000], "the preset's adaptation rates reach slot A");
  assert.match((await messages(page)).join("\n"), /Slot A \(DCARC\): this run sets the adaptation rates Γ = \[20, 2000, 2000, 2000\]/);
  const items = page.locator("[data-testid^='conv-A-']");
  assert.equal(await items.count(), 4, "four estimates");
  for (let k = 0; k < 4; k++) {
    const item = page.getByTestId(`conv-A-${k}`);
    assert.equal(await item.getAttribute("data-status"), "converged", await item.getAttribute("title"));
    assert.match(await item.textContent(), /converged\s*τ [\d.]+ (m?s)/);
  }
  assert.equal(await page.locator("[data-testid^='conv-B-']").count(), 0, "PID estimates nothing");
  assert.match(await page.textContent("#metrics-note"), /The paper reports no figures for this run/);

  // On the paper's run, B and Af are not excited; leaving the preset restores Γ.
  const run2 = await runId(page);
  await page.selectOption("#trajectory", "paper-high-speed");
  await waitDone(page, run2);
  assert.deepEqual((await page.evaluate(() => window.arclab.configs()))[0].controller.gamma, [10, 10, 1, 2000]);
  const statuses = await page.$$eval("[data-testid^='conv-A-']", (els) => els.map((e) => e.dataset.status));
  assert.deepEqual(statuses, ["converged", "not-excited", "not-excited", "converged"]);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("PID's rule is stated beside its gains and auto-tune applies it after k1 or ks change", async () => {
  const page = await open(ctx);
  await waitDone(page);
  const rule = await page.evaluate(async () => {
    const m = await import("./pkg/arclab.js");
    return m.pidRule(400, 600);
  });
  const { rule: words } = rule;
  assert.equal(await page.getByTestId("pid-rule-B").textContent(), words, "the core's words, not retyped");
  assert.match(words, /kp = kₛ k₁, kd = kₛ/);
  assert.match(words, /nominal model \(m0, B0, Af0 = DCARC's initial estimates\)/);
  assert.match(await page.getByTestId("pid-rule-follows-B").textContent(), /follow the rule/);
  assert.ok(await page.getByTestId("autotune-B").isDisabled(), "nothing to tune at the defaults");

  // k1 and ks2 of slot A change: B's rule follows them, and the button applies it.
  await typeValue(page, "gain-A-k1_per_s", "500");
  await typeValue(page, "gain-A-ks2_v_s_per_m", "200");
  assert.match(await page.getByTestId("pid-rule-now-B").textContent(), /k₁ = 500 1\/s, kₛ = kₛ₁ \+ kₛ₂ = 400 V s\/m/);
  assert.match(await page.getByTestId("pid-rule-follows-B").textContent(), /differ from the rule/);
  await page.waitForFunction(() => document.body.dataset.done === "1", null, { timeout: LONG });
  const run = await runId(page);
  await page.getByTestId("autotune-B").click();
  await waitDone(page, run);
  const pid = (await page.evaluate(() => window.arclab.configs()))[1].controller;
  // kp = ks k1 = 2e5, kd = ks = 400, ki = kp k1 / 4 = 2.5e7.
  assert.equal(pid.kp_v_per_m, 200000);
  assert.equal(pid.kd_v_s_per_m, 400);
  assert.equal(pid.ki_v_per_m_s, 25000000);
  assert.equal(await page.getByTestId("gain-B-kp_v_per_m").inputValue(), "2e5");
  assert.match(await page.getByTestId("pid-rule-follows-B").textContent(), /follow the rule/);

  // With no ARC controller in A, the rule falls back on the paper's DCARC loop.
  const run2 = await runId(page);
  await page.selectOption("#ctrl-A", "pid-ff");
  await waitDone(page, run2);
  assert.match(await page.getByTestId("pid-rule-now-B").textContent(), /paper's DCARC gains \(slot A is not an ARC controller\): k₁ = 400/);
  assert.match(await page.getByTestId("pid-rule-now-A").textContent(), /slot B is not an ARC controller/);
  const run3 = await runId(page);
  await page.getByTestId("autotune-B").click();
  await waitDone(page, run3);
  assert.equal((await page.evaluate(() => window.arclab.configs()))[1].controller.kp_v_per_m, 240000);
  assert.deepEqual(page.problems, []);
  await page.close();
});
