// Three controllers side by side (issue 19, item 6): slot C turned on runs a third
// controller on the same rig and reference, drawn in every plot (its own dash, marker and
// end label), with its own column of figures (the CLI's figures for the same config), its
// CSV, its lane on the stage; the link and the stored session carry it, a link without C
// opens two slots, turning it off gives the two-slot page back; an exercise locks or hides
// slot C like A and B, whatever control tries to change it.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { figures, open, openFast, runId, setup, typeValue, waitDone } from "./helpers.mjs";

const ctx = setup();
const root = join(dirname(fileURLToPath(import.meta.url)), "../..");
const FIGURES = ["max_error_m", "constant_velocity_error_m", "steady_stop_error_m", "rms_error_m", "rms_control_v", "max_control_v", "saturated_s"];

function cli() {
  const bin = process.env.ARCLAB_BIN ?? join(process.env.CARGO_TARGET_DIR ?? join(root, "target"), "release", "arclab");
  if (!existsSync(bin)) execFileSync("cargo", ["build", "--release", "--bin", "arclab"], { cwd: root, stdio: "inherit" });
  return bin;
}

// `arclab simulate --json` on one slot's configuration as the page ran it.
function simulate(config) {
  const file = join(mkdtempSync(join(tmpdir(), "arclab-three-")), "config.json");
  writeFileSync(file, JSON.stringify(config));
  return JSON.parse(execFileSync(cli(), ["simulate", "--config", file, "--json"], { cwd: root, encoding: "utf8" }));
}

const close = (a, b) => (a === null || b === null ? a === b : Math.abs(a - b) <= 1e-12 * Math.max(1e-9, Math.abs(b)));
const labels = (page, id) => page.evaluate((p) => window.arclab.plot(p).series.slice(1).map((s) => s.label), id);
const slotCount = (page) => page.evaluate(() => window.arclab.state().ctrl.length);

// Does `action` and waits for the run it starts.
async function andRun(page, action) {
  const n = await runId(page);
  await action();
  await waitDone(page, n);
}
// Turns on the three controllers; types a gain of slot C like a person (Enter).
const three = (page) => andRun(page, () => page.getByTestId("three-controllers").click());
const setC = (page, key, text) => andRun(page, () => typeValue(page, `gain-C-${key}`, text));

test("PID, DCARC and ARC-LuGre side by side: three traces told apart without colour, three columns of the CLI's figures", async () => {
  const page = await openFast(ctx);
  await waitDone(page);
  // Off (as the page opens): two slots, slot C's panel only offers to turn it on.
  assert.equal(await slotCount(page), 2);
  assert.equal(await page.getByTestId("ctrl-C").count(), 0);
  assert.equal(await page.getByTestId("csv-C").isVisible(), false);
  assert.equal((await labels(page, "error")).length, 2);
  assert.equal(await page.locator("[data-testid^='metric-C-']").count(), 0);
  await three(page);
  const state = await page.evaluate(() => window.arclab.state());
  assert.deepEqual(state.ctrl.map((c) => c.type), ["pid", "dcarc", "arc-lugre"]);
  assert.equal(await page.getByTestId("ctrl-C").inputValue(), "arc-lugre");
  assert.equal(await page.getByTestId("csv-C").isVisible(), true);
  // The error plot: a trace per slot, each with its own dash and marker and its tag at its end.
  const series = await page.evaluate(() => window.arclab.plot("error").series.slice(1).map((s) => ({ label: s.label, dash: JSON.stringify(s.dash ?? []), stroke: typeof s.stroke === "function" ? s.stroke() : s.stroke })));
  assert.deepEqual(series.map((s) => s.label), ["A PID e", "B DCARC e", "C ARC-LuGre e"]);
  assert.equal(new Set(series.map((s) => s.dash)).size, 3, `three dashes: ${series.map((s) => s.dash)}`);
  assert.equal(new Set(series.map((s) => s.stroke)).size, 3, "three colours");
  const data = await page.evaluate(() => window.arclab.plot("error").data.slice(1).map((col) => col.filter((v) => v != null).length));
  assert.ok(data.every((n) => n > 100), `every trace has data: ${data}`);
  // Control input and the observer's ẑ of slot C.
  assert.ok((await labels(page, "control")).includes("C ARC-LuGre u"));
  assert.ok((await labels(page, "friction")).includes("C ẑ"));
  // The stage: a lane per slot.
  assert.deepEqual((await page.evaluate(() => window.arclab.stage())).slots.map((s) => s.tag), ["A", "B", "C"]);
  // The figures: each slot's are the CLI's on the page's own configuration, and the table shows them.
  const configs = await page.evaluate(() => window.arclab.configs());
  const metrics = await page.evaluate(() => window.arclab.metrics());
  assert.equal(configs.length, 3);
  const table = await figures(page);
  for (const [i, tag] of ["A", "B", "C"].entries()) {
    const ran = simulate(configs[i]);
    assert.equal(metrics[i].samples, ran.samples, `slot ${tag} samples`);
    for (const key of FIGURES) assert.ok(close(metrics[i][key], ran[key]), `slot ${tag} ${key}: page ${metrics[i][key]}, CLI ${ran[key]}`);
    const shown = Number(table[tag].max_error_m);
    const want = ran.max_error_m * 1e6;
    assert.ok(Math.abs(shown - want) <= 0.006 * want, `slot ${tag}'s max |e| cell ${shown} against the CLI's ${want} µm`);
  }
  // PID's error is far larger than either ARC's; the smallest is bold, and the ratio names the next.
  assert.ok(metrics[0].max_error_m > 3 * Math.max(metrics[1].max_error_m, metrics[2].max_error_m));
  const best = await page.$$eval("[data-row='max_error_m'] td.best", (tds) => tds.map((td) => td.dataset.testid));
  const smallest = ["A", "B", "C"][metrics.map((m) => m.max_error_m).indexOf(Math.min(...metrics.map((m) => m.max_error_m)))];
  assert.ok(best.length <= 1 && (best.length === 0 || best[0] === `metric-${smallest}-max_error_m`), `bold: ${best}`);
  assert.match(await page.getByTestId("metrics-head-C").textContent(), /C · ARC-LuGre/);
  assert.match(await page.locator("#metrics-note").textContent(), /smallest of A, B and C/);
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the link and the stored session carry slot C; a link without it opens two slots; off gives the two-slot page back", async () => {
  const page = await openFast(ctx);
  await waitDone(page);
  const twoUrl = await page.evaluate(() => window.arclab.shareUrl());
  await three(page);
  // C's gains edited, so the link carries more than the defaults.
  await setC(page, "k1_per_s", "300");
  const url = await page.evaluate(() => window.arclab.shareUrl());
  const before = await page.evaluate(() => ({ state: window.arclab.state(), metrics: window.arclab.metrics() }));
  assert.equal(before.state.ctrl[2].k1_per_s, 300);
  // The link, opened in a fresh browser (no stored session).
  const other = await open(ctx, url.slice(ctx.url.length));
  await waitDone(other);
  const opened = await other.evaluate(() => ({ state: window.arclab.state(), metrics: window.arclab.metrics() }));
  assert.deepEqual(opened.state.ctrl, before.state.ctrl);
  assert.equal(opened.metrics[2].max_error_m, before.metrics[2].max_error_m);
  assert.equal((await labels(other, "error")).length, 3);
  await other.context().close();
  // The stored session: a reload without the hash comes back with C.
  await page.goto(ctx.url);
  await waitDone(page);
  assert.deepEqual((await page.evaluate(() => window.arclab.state())).ctrl, before.state.ctrl);
  // A link from before slot C (two controllers) opens two slots.
  const old = await open(ctx, twoUrl.slice(ctx.url.length));
  await waitDone(old);
  assert.equal(await slotCount(old), 2);
  assert.equal(await old.getByTestId("slot-on-C").isVisible(), true);
  assert.deepEqual(old.problems, []);
  await old.context().close();
  // Off: two slots, two traces, two columns, no CSV C, and the link says so.
  await andRun(page, () => page.getByTestId("slot-off-C").click());
  assert.equal(await slotCount(page), 2);
  assert.deepEqual(await labels(page, "error"), ["A PID e", "B DCARC e"]);
  assert.equal(await page.locator("[data-testid^='metric-C-']").count(), 0);
  assert.equal(await page.locator("[data-testid^='metrics-head-']").count(), 2);
  assert.equal(await page.getByTestId("csv-C").isVisible(), false);
  assert.match(await page.locator("#metrics thead").textContent(), /A against B/);
  assert.equal((await page.evaluate(() => window.arclab.stage())).slots.length, 2);
  assert.equal(await page.evaluate(() => document.activeElement?.dataset.testid), "slot-on-C", "the focus is on the way back on");
  const offUrl = await page.evaluate(() => window.arclab.shareUrl());
  const reopened = await open(ctx, offUrl.slice(ctx.url.length));
  await waitDone(reopened);
  assert.equal(await slotCount(reopened), 2);
  await reopened.context().close();
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("slot C exports its record as CSV, and the PNG and the live region name all three", async () => {
  const page = await openFast(ctx);
  await waitDone(page);
  await three(page);
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("csv-C").click()]);
  assert.equal(download.suggestedFilename(), "arclab-paper-high-speed-C-arc-lugre.csv");
  const text = readFileSync(await download.path(), "utf8");
  assert.match(text, /^# arclab page export, controller arc-lugre/);
  const lines = text.trim().split("\n").filter((l) => !l.startsWith("#"));
  assert.equal(lines.length, 1 + (await page.evaluate(() => window.arclab.lengths()[2])));
  const [png] = await Promise.all([page.waitForEvent("download"), page.getByTestId("png").click()]);
  assert.ok(readFileSync(await png.path()).length > 20_000);
  const said = await page.getByTestId("announce").textContent();
  assert.match(said, /A PID [\d.]+ µm, B DCARC [\d.]+ µm, C ARC-LuGre [\d.]+ µm/, said);
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

// An exercise link on the lecturer's current setup.
async function exerciseUrl(lecturer, ex) {
  const url = new URL(await lecturer.evaluate(() => window.arclab.shareUrl()));
  url.searchParams.set("x", "j." + Buffer.from(JSON.stringify({ v: 1, question: "Which of the three copes?", ...ex })).toString("base64url"));
  return url.href.slice(ctx.url.length);
}

// Every control that edits slot `tag` (its controller, a gain, its name, ↺ all, on/off,
// the three controllers), fired as a script would (a locked panel is inert to the mouse).
async function tryEverySlotControl(page, tag) {
  await page.evaluate((t) => {
    const fire = (id, type, value) => {
      const node = document.getElementById(id) ?? document.querySelector(`[data-testid='${id}']`);
      if (!node) return;
      if (value !== undefined) node.value = value;
      if (type === "click") node.click();
      else node.dispatchEvent(new Event(type, { bubbles: true }));
    };
    fire(`ctrl-${t}`, "change", "drc");
    fire(`name-${t}`, "change", "renamed");
    fire(`reset-gains-${t}`, "click");
    fire(`slot-off-${t}`, "click");
    fire(`slot-on-${t}`, "click");
    fire("three-controllers", "click");
  }, tag);
  const num = page.getByTestId(`gain-${tag}-k1_per_s`);
  if (await num.count()) await num.evaluate((n) => {
    n.value = "123";
    n.dispatchEvent(new Event("change", { bubbles: true }));
    n.dispatchEvent(new KeyboardEvent("keydown", { key: "Enter", bubbles: true }));
  });
  await page.waitForTimeout(300);
}

test("an exercise locks or hides slot C like A and B: no control changes a held slot, C on or off", async () => {
  const lecturer = await openFast(ctx);
  await waitDone(lecturer);
  await three(lecturer);
  // The lecturer's k1 of C, to tell it from the defaults.
  await setC(lecturer, "k1_per_s", "250");
  const base = await lecturer.evaluate(() => window.arclab.state());
  for (const [k, tag] of ["A", "B", "C"].entries()) {
    const page = await open(ctx, await exerciseUrl(lecturer, { lock: [`slot-${tag}`] }), { context: lecturer.context() });
    await waitDone(page);
    assert.equal(await page.evaluate((t) => document.getElementById(`slot-${t}`).inert, tag), true, `slot ${tag} is locked`);
    await tryEverySlotControl(page, tag);
    const after = await page.evaluate(() => window.arclab.state());
    assert.deepEqual([after.ctrl[k], after.slotNames[k]], [base.ctrl[k], base.slotNames[k]], `slot ${tag} as the exercise set it`);
    assert.equal(after.ctrl.length, 3, `slot ${tag} locked: C stays on`);
    assert.match(await page.getByTestId("exercise-card").textContent(), new RegExp(`locked: Slot ${tag}`));
    assert.deepEqual(page.problems, [], tag);
    await page.close();
  }
  // Slot C locked while it is off: it cannot be turned on, by its button or the three controllers.
  const two = await openFast(ctx);
  await waitDone(two);
  const off = await open(ctx, await exerciseUrl(two, { lock: ["slot-C"] }), { context: two.context() });
  await waitDone(off);
  await tryEverySlotControl(off, "C");
  assert.equal(await slotCount(off), 2, "C stays off");
  await off.close();
  await two.context().close();
  // Slot C hidden: its panel is not shown, its controller leaves the students' link
  // sealed, and the students' page still runs it.
  const ex = { hide: ["slot-C"] };
  const studentPath = await exerciseUrl(lecturer, ex);
  const hash = new URL(ctx.url + studentPath).hash;
  const student = await open(ctx, studentPath);
  await waitDone(student);
  assert.equal(await student.locator("#slot-C").isVisible(), false);
  assert.equal(await student.getByTestId("csv-C").isVisible(), true, "C's run is shown, only its panel is hidden");
  const got = await student.evaluate(() => window.arclab.state());
  assert.equal(got.ctrl[2].k1_per_s, 250, "the lecturer's slot C, unsealed in the exercise");
  // What the students' page writes back to its link: C's controller sealed.
  const sealed = await student.evaluate(async () => {
    const url = await window.arclab.shareUrl();
    return new URL(url).hash;
  });
  assert.ok(hash.length > 0 && sealed.length > 0);
  const token = new URLSearchParams(sealed.slice(1)).get("s");
  const raw = await student.evaluate(async (t) => (await import("./js/state.js")).decodeState(t), token);
  assert.equal(raw.ctrl.length, 3);
  assert.equal(raw.ctrl[2], null, "slot C's controller is not readable in the link");
  assert.equal(typeof raw.sealed, "string");
  assert.deepEqual(student.problems, []);
  await student.context().close();
  await lecturer.context().close();
});

test("with slot C on, the projector layout still has the error plot and the whole figures table on the first screen", async () => {
  const VIEW = { width: 1280, height: 720 };
  const page = await openFast(ctx, "?projector=1", VIEW);
  await waitDone(page);
  // The controls are put away at a projector: slot C comes through the lecturer's link.
  await page.evaluate(() => document.getElementById("toggle-controls").click());
  await three(page);
  await page.evaluate(() => document.getElementById("toggle-controls").click());
  await page.waitForTimeout(300);
  await page.evaluate(() => window.scrollTo(0, 0));
  const inside = (box) => box && box.y >= 0 && box.x >= 0 && box.y + box.height <= VIEW.height && box.x + box.width <= VIEW.width;
  const plot = await page.locator("#plot-error .plot-host").boundingBox();
  assert.ok(inside(plot), `error plot ${JSON.stringify(plot)}`);
  assert.ok(plot.height >= 200, "the error plot is not a sliver");
  for (const id of ["metrics", "metric-C-max_error_m", "metric-paper-max_error_m", "metrics-head-C"]) {
    const box = await page.getByTestId(id).boundingBox();
    assert.ok(inside(box), `${id} ${JSON.stringify(box)}`);
  }
  // Nothing of the table is cut off by its card.
  const clipped = await page.evaluate(() => {
    const t = document.getElementById("metrics");
    return t.scrollWidth > t.parentElement.clientWidth + 1;
  });
  assert.equal(clipped, false);
  assert.deepEqual(page.problems, []);
  await page.context().close();
});
