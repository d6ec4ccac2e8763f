// The figures of merit follow the plots' window: zoomed, they are the figures of
// `arclab simulate --window t0,t1` on the page's own configuration (the CLI binary is
// run from the test); a lesson's window is the table's window; the A/B ratio column says
// which slot is how many times smaller; a figure above the paper's bound is marked
// exactly where the CLI says MISSED.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { existsSync, mkdtempSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { LONG, playLesson, setup, waitDone, openFast } from "./helpers.mjs";

const ctx = setup();
const root = join(dirname(fileURLToPath(import.meta.url)), "../..");
const FIGURES = ["max_error_m", "constant_velocity_error_m", "steady_stop_error_m", "settled_error_m", "rms_error_m", "rms_control_v", "max_control_v", "max_applied_control_v", "saturated_s"];

// The release CLI (scripts/test.sh's cargo test builds it); built here when missing.
function cli() {
  const bin = process.env.ARCLAB_BIN ?? join(process.env.CARGO_TARGET_DIR ?? join(root, "target"), "release", "arclab");
  if (!existsSync(bin)) execFileSync("cargo", ["build", "--release", "--bin", "arclab"], { cwd: root, stdio: "inherit" });
  return bin;
}

// `preset`: the paper run whose reported figures the CLI holds the run against.
function simulate(config, window, preset = null) {
  const dir = mkdtempSync(join(tmpdir(), "arclab-fig-"));
  const file = join(dir, "config.json");
  writeFileSync(file, JSON.stringify(config));
  const args = ["simulate", "--config", file, "--json", ...(preset ? ["--preset", preset] : [])];
  if (window) args.push("--window", `${window[0]},${window[1]}`);
  return JSON.parse(execFileSync(cli(), args, { cwd: root, encoding: "utf8" }));
}

const close = (a, b) => (a === null || b === null ? a === b : Math.abs(a - b) <= 1e-12 * Math.max(1e-9, Math.abs(b)));

const fastPage = (path = "") => openFast(ctx, path);

test("zoomed, the figures are arclab simulate --window's on the same configuration, with the A/B ratio", async () => {
  const page = await fastPage();
  await waitDone(page);
  await page.evaluate(() => window.arclab.setView(1.0, 1.6));
  await page.waitForFunction(() => /window t = 1\.000 s to 1\.600 s/.test(document.querySelector("[data-testid=metrics-window]").textContent), null, { timeout: LONG });
  const { window, metrics } = await page.evaluate(() => window.arclab.shownMetrics());
  assert.deepEqual(window, [1.0, 1.6]);
  const configs = await page.evaluate(() => window.arclab.configs());
  const whole = await page.evaluate(() => window.arclab.metrics());
  for (const i of [0, 1]) {
    const cli = simulate(configs[i], window);
    assert.equal(metrics[i].samples, cli.samples, `slot ${i} samples`);
    assert.ok(cli.samples < whole[i].samples / 4, "the window is a part of the run");
    for (const key of FIGURES) assert.ok(close(metrics[i][key], cli[key]), `slot ${i} ${key}: page ${metrics[i][key]}, CLI ${cli[key]}`);
  }
  // The table shows those figures, and the ratio of A's and B's.
  const cell = (id) => page.getByTestId(id).textContent();
  const rmsA = metrics[0].rms_error_m * 1e6;
  assert.equal(Number(await cell("metric-A-rms_error_m")), Number(rmsA.toFixed(rmsA >= 1 ? 2 : 3)));
  const [a, b] = [metrics[0].max_error_m, metrics[1].max_error_m];
  const r = Math.max(a, b) / Math.min(a, b);
  assert.equal(await cell("ratio-max_error_m"), `${a < b ? "A" : "B"} ${r.toPrecision(2)}× smaller`);
  // Full run: the table is the whole run's again.
  await page.click("#zoom-reset");
  await page.waitForFunction(() => document.querySelector("[data-testid=metrics-window]").textContent === "over the whole run", null, { timeout: LONG });
  const after = await page.evaluate(() => window.arclab.shownMetrics());
  assert.equal(after.window, null);
  assert.equal(after.metrics[0].samples, whole[0].samples);
  assert.deepEqual(page.problems, []);
});

test("a lesson's window is the table's window", async () => {
  const page = await fastPage("?lesson=payload-adaptation");
  await playLesson(page, "payload-adaptation");
  const { window } = await page.evaluate(() => window.arclab.shownMetrics());
  assert.deepEqual(window, [5.5, 11.0]);
  assert.match(await page.getByTestId("metrics-window").textContent(), /window t = 5\.500 s to 11\.000 s/);
  assert.deepEqual(page.problems, []);
});

test("a figure above the paper's bound is marked where the CLI says MISSED, and only there", async () => {
  const page = await fastPage();
  await waitDone(page);
  const run = await page.evaluate(() => Number(document.body.dataset.run));
  await page.selectOption("[data-testid=trajectory]", "paper-low-speed-2");
  await waitDone(page, run);
  const configs = await page.evaluate(() => window.arclab.configs());
  let misses = 0;
  for (const [i, tag] of [[0, "A"], [1, "B"]]) {
    const check = simulate(configs[i], null, "paper-low-speed-2").paper.check;
    for (const [key, mark] of Object.entries(check)) {
      const row = key;
      const missed = await page.getByTestId(`metric-${tag}-${row}`).evaluate((td) => td.dataset.miss === "1");
      assert.equal(missed, mark === "MISSED", `${tag} ${row}: CLI ${mark}`);
      if (missed) misses++;
    }
  }
  assert.ok(misses >= 1, "the simulated run misses the paper's 2 µm over the motion at 2 mm/s");
  assert.deepEqual(page.problems, []);
});
