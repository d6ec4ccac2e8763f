// Bad input on the lab page ends in a message on the page, never a frozen tab, a NaN in
// a plot or lost work: links cut short, edited by hand, from another version, too long
// or inflating to gigabytes, a saved session that is not JSON, absurd typed values and a
// run too long for a tab. After a bad link the last session carries on and stays in
// local storage.
import { test } from "node:test";
import assert from "node:assert/strict";
import { deflateRawSync } from "node:zlib";
import { LONG, messages, open, setup, typeValue, waitDone } from "./helpers.mjs";

const ctx = setup();
const KEY = "arclab.session.v1";
const b64 = (buf) => Buffer.from(buf).toString("base64url");
const j = (obj) => `j.${b64(JSON.stringify(obj))}`;
const z = (text) => `z.${b64(deflateRawSync(Buffer.from(text)))}`;

// A page with a saved session (slot B runs DRC, as fast as possible), opened at `path`.
async function withSession(path) {
  const context = await ctx.browser.newContext({ viewport: { width: 1400, height: 1000 } });
  await context.addInitScript((key) => {
    if (!sessionStorage.getItem("seeded")) {
      sessionStorage.setItem("seeded", "1");
      localStorage.setItem(key, JSON.stringify({ v: 1, speed: "max", ctrl: [{ type: "dcarc" }, { type: "drc" }] }));
    }
  }, KEY);
  return open(ctx, path, { context });
}

// No plot holds a NaN or an infinity.
const plotsFinite = (page) =>
  page.evaluate(() => window.arclab.plots.every((u) => u.data.slice(1).every((col) => col.every((v) => v === null || v === undefined || Number.isFinite(v)))));

test("bad links say why, and the last session carries on and stays saved", async () => {
  const page0 = await open(ctx);
  await waitDone(page0);
  const good = (await page0.evaluate(() => window.arclab.shareUrl())).split("#s=")[1];
  await page0.context().close();
  const cases = {
    "cut short": good.slice(0, Math.floor(good.length / 2)),
    garbage: "z.%%%not-base64%%%",
    "unknown format": "q.abc",
    "not JSON": `j.${b64("{not json")}`,
    "hand-edited, a gain out of range": j({ v: 1, ctrl: [{ type: "dcarc", k1_per_s: -400 }, { type: "pid" }] }),
    "hand-edited, a string for a number": j({ v: 1, ctrl: [{ type: "dcarc", k1_per_s: "fast" }, { type: "pid" }] }),
    "a run too long for a tab": j({ v: 1, traj: "custom-trapezoid", trajectory: { type: "trapezoid", start_m: -0.2, distance_m: 0.4, vmax_mps: 0.001, amax_mps2: 1, dwell_s: 0, cycles: 20 } }),
    "too long": `j.${"A".repeat(150_000)}`,
    "inflates to 50 MB": z(" ".repeat(50_000_000)),
  };
  for (const [what, token] of Object.entries(cases)) {
    const t0 = Date.now();
    const page = await withSession(`#s=${token}`);
    await waitDone(page);
    assert.ok(Date.now() - t0 < LONG, `${what}: answered`);
    const shown = (await messages(page)).join("\n");
    assert.match(shown, /link's configuration could not be used: .+ The page carries on with your last session/s, `${what}: ${shown}`);
    const state = await page.evaluate(() => window.arclab.state());
    assert.equal(state.ctrl[1].type, "drc", `${what}: the last session (B = DRC) carries on`);
    const saved = await page.evaluate((key) => JSON.parse(localStorage.getItem(key)), KEY);
    assert.equal(saved.ctrl[1].type, "drc", `${what}: the session stays in local storage`);
    assert.ok((await page.evaluate(() => window.arclab.metrics()))[0].samples > 0, `${what}: the run ran`);
    assert.ok(await plotsFinite(page), `${what}: no NaN in a plot`);
    assert.deepEqual(page.problems, [], what);
    await page.context().close();
  }
});

test("a link from an older version (fields missing) loads what it has, without a message", async () => {
  const page = await open(ctx, `#s=${j({ traj: "paper-low-speed-1", ctrl: [{ type: "arc-lugre" }] })}`);
  await waitDone(page);
  const state = await page.evaluate(() => window.arclab.state());
  assert.equal(state.traj, "paper-low-speed-1");
  assert.equal(state.ctrl[0].type, "arc-lugre");
  assert.equal(state.ctrl[1].type, "pid", "the missing slot B takes the default");
  assert.deepEqual(await messages(page), []);
  assert.deepEqual(page.problems, []);
});

test("a saved session that is not JSON is kept aside, said, and the page starts", async () => {
  const context = await ctx.browser.newContext();
  await context.addInitScript((key) => {
    if (!sessionStorage.getItem("seeded")) {
      sessionStorage.setItem("seeded", "1");
      localStorage.setItem(key, "{this is not json");
    }
  }, KEY);
  const page = await open(ctx, "", { context });
  await waitDone(page);
  assert.match((await messages(page)).join("\n"), /last session could not be restored .*kept in local storage as arclab.session.v1.unreadable/);
  assert.equal(await page.evaluate(() => localStorage.getItem("arclab.session.v1.unreadable")), "{this is not json");
  assert.deepEqual(page.problems, []);
});

test("absurd typed values end in a message, and the run stays finite", async () => {
  const page = await withSession("");
  await waitDone(page);
  // A gain far beyond reason (an error pole no 5 kHz loop follows): refused with a message; no NaN drawn.
  let run = await page.evaluate(() => Number(document.body.dataset.run));
  await typeValue(page, "gain-A-k1_per_s", "1e300");
  await page.waitForFunction(() => document.querySelectorAll("#messages .message").length > 0, null, { timeout: LONG });
  await waitDone(page, run - 1);
  assert.ok(await plotsFinite(page), "no NaN in a plot after a diverging gain");
  // A run too long for the tab: refused before it starts, naming the length and the fix.
  await page.selectOption("[data-testid=trajectory]", "custom-trapezoid");
  await waitDone(page, run);
  run = await page.evaluate(() => Number(document.body.dataset.run));
  // 3.2 mm/s: 4 moves of 0.4 m, about 500 s, within the core's 1 GB but not the page's limit.
  await typeValue(page, "traj-vmax_mps", "0.0032");
  await page.waitForFunction(() => [...document.querySelectorAll("#messages .message")].some((m) => /the page runs at most/.test(m.textContent)), null, { timeout: LONG });
  assert.ok((await page.evaluate(() => window.arclab.state().trajectory.vmax_mps)) > 0.0032, "the refused value is not taken");
  // 20 µm/s: beyond the core's own 1 GB limit, which names the length.
  await typeValue(page, "traj-vmax_mps", "0.00002");
  await page.waitForFunction(() => [...document.querySelectorAll("#messages .message")].some((m) => /GB; at most/.test(m.textContent)), null, { timeout: LONG });
  // A sample rate of 1 GHz typed into the sensor: refused the same way.
  await typeValue(page, "sensor-sample_rate_hz", "1e9");
  await page.waitForFunction(() => [...document.querySelectorAll("#messages .message")].some((m) => /sensor\.sample_rate_hz/.test(m.textContent)), null, { timeout: LONG });
  assert.notEqual(await page.evaluate(() => window.arclab.state().sensor.sample_rate_hz), 1e9);
  // The page still answers: a restart runs to the end.
  await page.getByTestId("restart").click();
  await waitDone(page, run);
  assert.deepEqual(page.problems, []);
});
