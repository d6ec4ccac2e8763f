// Every controller in a slot, every effect of the rig, the sine and the low-speed runs:
// each runs to the end with no console error, no NaN in a plot or in the table.
import { test } from "node:test";
import assert from "node:assert/strict";
import { figures, open, runId, setup, waitDone } from "./helpers.mjs";

const ctx = setup();

async function clean(page, what) {
  const bad = await page.evaluate(() =>
    window.arclab.plots.flatMap((u) =>
      u.data.some((col) => col.some((v) => typeof v === "number" && !Number.isFinite(v))) ? [u.root.className] : [],
    ),
  );
  assert.deepEqual(bad, [], `${what}: no NaN or infinity in a plot`);
  const text = await page.textContent("#metrics");
  assert.doesNotMatch(text, /NaN|Infinity|undefined|null/, `${what}: table`);
  const f = await figures(page);
  for (const slot of ["A", "B"]) {
    for (const [k, v] of Object.entries(f[slot])) assert.match(v, /^(\d+(\.\d+)?|–)$/, `${what}: ${slot} ${k} = "${v}"`);
    assert.match(f[slot].max_error_m, /^\d/, `${what}: slot ${slot} has a max error`);
  }
}

test("every controller runs in slot B, drawing its terms and estimates", async () => {
  const page = await open(ctx);
  await waitDone(page);
  await page.selectOption("#speed", "max");
  const names = await page.$$eval("#ctrl-B option", (os) => os.map((o) => o.value));
  assert.deepEqual(names.sort(), ["ac", "arc-lugre", "dcarc", "drc", "pid", "pid-ff", "steps"]);
  for (const name of names) {
    const run = await runId(page);
    await page.selectOption("#ctrl-B", name);
    await waitDone(page, run);
    await clean(page, name);
    const gains = await page.$$eval("#slot-B .param input.p-num", (els) => els.length);
    assert.ok(gains >= (name === "steps" ? 4 : 5), `${name}: ${gains} gains editable`);
    if (name === "arc-lugre") {
      const zhat = await page.evaluate(() => {
        const u = window.arclab.plot("friction");
        const i = u.series.findIndex((s) => s.label === "B ẑ");
        return i > 0 ? u.data[i].filter((v) => typeof v === "number").length : 0;
      });
      assert.ok(zhat > 100, "the observer's ẑ is drawn against z");
    }
  }
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("the presliding experiment: open-loop steps on a carriage at rest settle at z = u/σ0", async () => {
  const page = await open(ctx);
  await waitDone(page);
  await page.selectOption("#speed", "max");
  let run = await runId(page);
  await page.selectOption("#trajectory", "custom-hold");
  await waitDone(page, run);
  run = await runId(page);
  await page.selectOption("#ctrl-B", "steps");
  await waitDone(page, run);
  const z = await page.evaluate(() => {
    const u = window.arclab.plot("friction");
    const i = u.series.findIndex((s) => s.label.startsWith("B "));
    const ys = u.data[i].filter((v) => typeof v === "number");
    return { max: Math.max(...ys), min: Math.min(...ys) };
  });
  // The top step, 0.16 V on the paper's sigma0 = 7000 V/m: 22.9 um of bristle deflection,
  // both ways; A (DCARC) holds the carriage still.
  assert.ok(Math.abs(z.max - 0.16 / 7000 * 1e6) < 1.5, `z peaks at ${z.max} um`);
  assert.ok(Math.abs(z.min + 0.16 / 7000 * 1e6) < 1.5, `z troughs at ${z.min} um`);
  const f = await figures(page);
  assert.equal(f.B.max_error_m, "–", "no motion in the reference: no figure over the motion");
  const note = await page.textContent("#metrics-note");
  assert.match(note, /B runs open loop \(input steps\): e is the displacement/, note);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("every effect of the rig runs, and so do the sine and a low-speed paper run", async () => {
  const page = await open(ctx);
  await waitDone(page);
  await page.selectOption("#speed", "max");
  const effects = await page.$$eval("[data-testid^='fx-']", (els) =>
    els.filter((e) => e.type === "checkbox" && !e.checked).map((e) => e.dataset.testid),
  );
  // Every effect of the core besides LuGre, the three of real stages among them.
  assert.ok(effects.length >= 13, `${effects.length} effects besides LuGre`);
  for (const fx of ["fx-viscous-asymmetry", "fx-spring", "fx-position-friction"]) assert.ok(effects.includes(fx), fx);
  for (const id of effects) {
    const run = await runId(page);
    await page.getByTestId(id).check();
    await waitDone(page, run);
    await clean(page, id);
  }
  const rig = (await page.evaluate(() => window.arclab.configs()))[0].rig;
  assert.equal(rig.effects.length, effects.length + 1, "all effects at once");
  for (const traj of ["custom-sine", "paper-low-speed-3-avg4"]) {
    const run = await runId(page);
    await page.selectOption("#trajectory", traj);
    await waitDone(page, run);
    await clean(page, traj);
  }
  const f = await figures(page);
  assert.equal(f.paper.max_error_m, "≤ 2");
  assert.deepEqual(page.problems, []);
  await page.close();
});
