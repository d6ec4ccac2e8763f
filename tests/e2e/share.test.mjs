// Keep and share: the link from "Copy link" reproduces configuration and figures in a
// new page; a reload without a link restores the last session from localStorage; the
// traces export as CSV (one file per slot) and the plots as one PNG.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { figures, messages, open, runId, setup, typeValue, waitDone } from "./helpers.mjs";

const ctx = setup();

async function customise(page) {
  await waitDone(page);
  await page.selectOption("#speed", "max");
  let run = await runId(page);
  await page.selectOption("#trajectory", "paper-low-speed-1");
  await waitDone(page, run);
  run = await runId(page);
  await page.selectOption("#ctrl-A", "arc-lugre");
  await waitDone(page, run);
  run = await runId(page);
  await typeValue(page, "gain-B-kd_v_s_per_m", "450");
  await waitDone(page, run);
  run = await runId(page);
  await page.getByTestId("fx-cogging").check();
  await waitDone(page, run);
}

test("a link copied from the page restores the same configuration and figures", async () => {
  const page = await open(ctx);
  await customise(page);
  await page.getByTestId("share").click();
  await page.waitForFunction(() => document.getElementById("share-url").value !== "");
  const url = await page.getByTestId("share-url").inputValue();
  assert.match(url, /#s=[zj]\.[A-Za-z0-9_-]+$/, "state in the hash as base64url");
  assert.ok(url.length < 2000, `compact link (${url.length} characters)`);
  assert.equal(url, page.url(), "the address bar carries the same state");
  const state = await page.evaluate(() => window.arclab.state());
  const configs = await page.evaluate(() => window.arclab.configs());
  const figs = await figures(page);

  const other = await open(ctx, url.slice(ctx.url.length));
  await waitDone(other);
  assert.deepEqual(await other.evaluate(() => window.arclab.state()), state, "same state");
  assert.deepEqual(await other.evaluate(() => window.arclab.configs()), configs, "same SimConfigs");
  assert.deepEqual(await figures(other), figs, "same figures");
  assert.equal(await other.$eval("#trajectory", (s) => s.value), "paper-low-speed-1");
  assert.equal(await other.$eval("#ctrl-A", (s) => s.value), "arc-lugre");
  assert.equal(await other.$eval("#speed", (s) => s.value), "max");
  assert.equal(await other.getByTestId("gain-B-kd_v_s_per_m").inputValue(), "450");
  assert.ok(await other.getByTestId("fx-cogging").isChecked());
  assert.deepEqual(page.problems, []);
  assert.deepEqual(other.problems, []);
  await page.close();
  await other.close();
});

test("a broken link says so and falls back to the paper's defaults", async () => {
  const page = await open(ctx, "#s=z.not-a-valid-state");
  await waitDone(page);
  const shown = (await messages(page)).join("\n");
  assert.match(shown, /link's configuration could not be used/);
  const state = await page.evaluate(() => window.arclab.state());
  assert.equal(state.ctrl[0].type, "dcarc");
  assert.equal(state.ctrl[1].type, "pid");
  await page.close();
});

test("without a link, the last session comes back from localStorage", async () => {
  const context = await ctx.browser.newContext({ viewport: { width: 1400, height: 1000 } });
  const page = await open(ctx, "", { context });
  await waitDone(page);
  const run = await runId(page);
  await typeValue(page, "gain-A-k1_per_s", "300");
  await waitDone(page, run);
  await page.waitForFunction(() => localStorage.getItem("arclab.session.v1")?.includes('"k1_per_s":300'));
  const figs = await figures(page);
  const again = await open(ctx, "", { context }); // same browser profile, no hash
  await waitDone(again);
  assert.equal((await again.evaluate(() => window.arclab.state())).ctrl[0].k1_per_s, 300);
  assert.deepEqual(await figures(again), figs);
  await context.close();
});

test("traces export as CSV per slot and the plots as one PNG", async () => {
  const page = await open(ctx);
  await waitDone(page);
  for (const [slot, type] of [
    ["A", "dcarc"],
    ["B", "pid"],
  ]) {
    const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId(`csv-${slot}`).click()]);
    assert.equal(download.suggestedFilename(), `arclab-paper-high-speed-${slot}-${type}.csv`);
    const text = await readFile(await download.path(), "utf8");
    assert.match(text, new RegExp(`^# arclab page export, controller ${type}`));
    const lines = text.trim().split("\n").filter((l) => !l.startsWith("#"));
    assert.match(lines[0], /^t,u,x,/);
    assert.equal(lines.length, 1 + 12889, "header and every sample");
  }
  const [png] = await Promise.all([page.waitForEvent("download"), page.getByTestId("png").click()]);
  assert.equal(png.suggestedFilename(), "arclab-paper-high-speed-plots.png");
  const bytes = await readFile(await png.path());
  assert.deepEqual([...bytes.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], "PNG signature");
  assert.ok(bytes.length > 20_000, `a picture with content (${bytes.length} bytes)`);
  assert.deepEqual(page.problems, []);
  await page.close();
});
