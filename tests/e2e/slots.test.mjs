// Controls that do something: each controller shows only the gains it uses (AC: no ks2
// and no projection bounds; DRC: no adaptation rates and no bounds), and a slot's
// variant is named ("DCARC, Γ ×10", or a typed name) in the legends and the table, so
// two slots running one controller are told apart.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, open, setup, typeValue, waitDone } from "./helpers.mjs";

const ctx = setup();

const rows = (page, tag) => page.$$eval(`#slot-${tag} .param[data-key]`, (els) => els.map((e) => e.dataset.key));

test("each controller shows the gains it uses, and only those", async () => {
  const page = await open(ctx);
  await waitDone(page);
  const dcarc = await rows(page, "A");
  for (const key of ["ks2_v_s_per_m", "gamma.0", "theta_min.0", "theta_max.3"]) assert.ok(dcarc.includes(key), `DCARC shows ${key}`);
  const pick = async (type) => {
    await page.selectOption("[data-testid=ctrl-B]", type);
    await page.waitForFunction((t) => document.querySelector("[data-testid=ctrl-B]").value === t, type);
    return rows(page, "B");
  };
  const ac = await pick("ac");
  assert.ok(!ac.includes("ks2_v_s_per_m"), "AC has no robust term us2");
  assert.ok(!ac.some((k) => k.startsWith("theta_min.") || k.startsWith("theta_max.")), "AC has no projection");
  assert.ok(ac.includes("ks1_v_s_per_m") && ac.includes("gamma.0") && ac.includes("theta0.0"), ac.join(" "));
  const drc = await pick("drc");
  assert.ok(!drc.some((k) => k.startsWith("gamma.")), "DRC does not adapt");
  assert.ok(!drc.some((k) => k.startsWith("theta_min.")), "DRC has no projection");
  assert.ok(drc.includes("ks2_v_s_per_m") && drc.includes("theta0.0"), drc.join(" "));
  assert.equal(await page.getByTestId("gain-B-projection").count(), 0, "DRC has no projection switch");
  assert.equal(await page.getByTestId("gain-A-projection").isChecked(), true, "DCARC projects by default");
  const pid = await pick("pid");
  assert.ok(!pid.some((k) => /^(k1|ks|gamma|theta)/.test(k)), `PID shows no ARC gain: ${pid.join(" ")}`);
  assert.deepEqual(page.problems, []);
});

test("two DCARC slots are told apart: Γ ×10 names itself, and a typed name wins", async () => {
  const page = await open(ctx);
  await waitDone(page);
  let run = await page.evaluate(() => Number(document.body.dataset.run));
  await page.selectOption("[data-testid=ctrl-B]", "dcarc");
  await waitDone(page, run);
  for (const k of [0, 1, 2, 3]) {
    const v = await page.evaluate((i) => window.arclab.state().ctrl[1].gamma[i], k);
    await typeValue(page, `gain-B-gamma-${k}`, String(v * 10));
  }
  const legend = () => page.evaluate(() => window.arclab.plot("error").series.map((s) => s.label));
  await page.waitForFunction(() => window.arclab.plot("error").series.some((s) => s.label === "B DCARC, Γ ×10 e"), null, { timeout: LONG });
  assert.ok((await legend()).includes("A DCARC e"), (await legend()).join(", "));
  assert.match(await page.getByTestId("metrics-head-B").textContent(), /B · DCARC, Γ ×10/);
  assert.match(await page.getByTestId("metrics-head-A").textContent(), /A · DCARC\s*$|A · DCARC \(/);
  // A typed name replaces it, survives a reload (it is part of the session and the link).
  await page.getByTestId("name-B").fill("fast adaptation");
  await page.getByTestId("name-B").press("Enter");
  await page.waitForFunction(() => window.arclab.plot("error").series.some((s) => s.label === "B fast adaptation e"), null, { timeout: LONG });
  assert.match(await page.getByTestId("metrics-head-B").textContent(), /fast adaptation/);
  const url = await page.evaluate(() => window.arclab.shareUrl());
  const again = await open(ctx, url.slice(ctx.url.length));
  await waitDone(again);
  assert.ok((await again.evaluate(() => window.arclab.plot("error").series.map((s) => s.label))).includes("B fast adaptation e"));
  assert.equal(await again.getByTestId("name-B").inputValue(), "fast adaptation");
  assert.deepEqual(page.problems, []);
  assert.deepEqual(again.problems, []);
});

test("the projection switch turns DCARC's projection off, and the slot says so", async () => {
  const page = await open(ctx);
  await waitDone(page);
  await page.getByTestId("gain-A-projection").uncheck();
  await page.waitForFunction(() => window.arclab.state().ctrl[0].projection === false);
  await page.waitForFunction(() => window.arclab.plot("error").series.some((s) => s.label === "A DCARC, no projection e"), null, { timeout: LONG });
  // The run in progress or the replay uses it (the lab's own configuration).
  await page.waitForFunction(() => window.arclab.configs()[0].controller.projection === false, null, { timeout: LONG });
  assert.deepEqual(page.problems, []);
});
