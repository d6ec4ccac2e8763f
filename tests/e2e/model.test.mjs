// The model page end to end: a mystery rig's CSV (written by the native CLI) loaded
// through the file input shows the same verdict as `arclab diagnose FILE --json`;
// adding the verdict effect lowers the held-out residual in the ladder and removing it
// restores the base; a malformed CSV shows an error naming its line and column; no
// console errors. The screenshot lands in tests/artifacts/model.png.
import { test } from "node:test";
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { LONG, artifacts, open, setup } from "./helpers.mjs";

const ctx = setup();
const root = join(dirname(fileURLToPath(import.meta.url)), "../..");
// The release binary `cargo test --release` / `cargo build --release` leaves behind.
const bin = process.env.ARCLAB_BIN ?? join(process.env.CARGO_TARGET_DIR ?? join(root, "target"), "release", "arclab");
const tmp = mkdtempSync(join(tmpdir(), "arclab-model-"));

function cli(...args) {
  assert.ok(
    existsSync(bin),
    `the native CLI ${bin} is missing: build it with \`cargo build --release --bin arclab\` (scripts/test.sh does, through cargo test --release), or point ARCLAB_BIN at it`,
  );
  const r = spawnSync(bin, args, { encoding: "utf8", maxBuffer: 64 << 20 });
  assert.equal(r.status, 0, `arclab ${args.join(" ")} failed: ${r.stderr}`);
  return r.stdout;
}

const ready = (page, n) =>
  page.waitForFunction((k) => Number(document.body.dataset.ready) >= k && document.body.dataset.busy === "0", n, { timeout: LONG });
const rungs = (page) => page.$$eval("[data-testid^='rung-']", (els) => els.map((e) => Number(e.dataset.rms)));

test("a mystery CSV shows the native verdict; adding it lowers the ladder; removing it restores the base", async () => {
  const file = join(tmp, "mystery-a.csv");
  cli("mystery", "bumpy-road", "--seed", "2", "--out", file);
  const native = JSON.parse(cli("diagnose", file, "--json"));
  assert.ok(native.verdict != null, "the mystery hides an effect");

  const page = await open(ctx, "model.html", { viewport: { width: 1500, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", file);
  await ready(page, 1);
  assert.equal(await page.textContent("[data-testid='verdict-name']"), native.verdict, "same verdict as the CLI");
  const first = await page.$eval("[data-testid='candidates'] tr[data-testid^='cand-']", (tr) => tr.dataset.testid.slice(5));
  assert.equal(first, native.candidates[0].effect, "same best candidate as the CLI");
  // Each searched candidate says where it was searched on this record, in the CLI's words.
  for (const c of native.candidates.filter((c) => c.searched_over)) {
    assert.equal(await page.textContent(`[data-testid='searched-${c.effect}']`), `searched: ${c.searched_over.text}`, c.effect);
  }
  const cog = native.candidates.find((c) => c.effect === "cogging");
  assert.ok(cog?.searched_over?.from_record && cog.searched_over.lo > 0 && cog.searched_over.hi > cog.searched_over.lo, "cogging's pitch range from the record");
  const shownRms = await page.textContent("[data-testid='fig-heldout']");
  assert.match(shownRms, new RegExp(`${Number((native.fit.heldout_rms * 1e3).toPrecision(3))} mV`), "same held-out RMS");
  const info = await page.textContent("[data-testid='info']");
  assert.match(info, /samples/);
  const [base] = await rungs(page);
  assert.ok(Math.abs(base - native.fit.heldout_rms) < 1e-9 * Math.max(1, base), `base rung ${base} vs native ${native.fit.heldout_rms}`);

  await page.screenshot({ path: join(artifacts, "model-base.png"), fullPage: true });
  await page.click(`[data-testid='add-${native.verdict}']`);
  await ready(page, 2);
  const after = await rungs(page);
  assert.equal(after.length, 2, "the ladder has base and + the effect");
  assert.ok(after[1] < 0.5 * after[0], `adding ${native.verdict} lowers the held-out residual: ${after[0]} -> ${after[1]}`);
  assert.ok(await page.isVisible(`[data-testid='chip-${native.verdict}']`));
  // Before/after overlays are drawn, and nothing in any chart is NaN.
  const labels = await page.evaluate(() => window.modelPage.charts.resid.u.series.map((s) => s.label));
  assert.ok(labels.some((l) => /^before: base/.test(l)), `residual overlay: ${labels}`);
  const bad = await page.evaluate(() =>
    Object.entries(window.modelPage.charts).flatMap(([k, c]) =>
      c.u?.data.some((col) => col.some((v) => v !== null && !Number.isFinite(v))) ? [k] : [],
    ),
  );
  assert.deepEqual(bad, [], "no NaN or infinity in a chart");
  await page.screenshot({ path: join(artifacts, "model.png"), fullPage: true });

  await page.click(`[data-testid='remove-${native.verdict}']`);
  await ready(page, 3);
  assert.deepEqual(await rungs(page), [after[0]], "back to the base model");
  assert.equal(await page.textContent("[data-testid='verdict-name']"), native.verdict);
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("a malformed CSV shows an error naming its line and column, and the page keeps working", async () => {
  const file = join(tmp, "bad.csv");
  writeFileSync(file, "# a comment\nt,u,x\n0,0.1,0\n2e-4,abc,1e-7\n");
  const page = await open(ctx, "model.html");
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", file);
  const err = page.getByTestId("error");
  await err.waitFor({ timeout: LONG });
  const text = await err.textContent();
  assert.match(text, /line 4, column "u"/, text);
  assert.match(text, /abc/);
  assert.equal(await page.evaluate(() => document.body.dataset.busy), "0", "not left busy");
  // Teacher mode: a mystery drawn from a seed downloads as t,u,x,yd without its name.
  await page.fill("[data-testid='seed']", "7");
  const [dl] = await Promise.all([page.waitForEvent("download", { timeout: LONG }), page.click("[data-testid='mystery-download']")]);
  assert.match(dl.suggestedFilename(), /^mystery-7-[a-z0-9]+\.csv$/);
  const csv = readFileSync(await dl.path(), "utf8");
  assert.match(csv, /^t,u,x,yd$/m);
  const names = await page.$$eval("[data-testid='mystery'] option", (os) => os.map((o) => o.value).filter((v) => v !== "drawn"));
  for (const n of names) assert.ok(!csv.includes(n), `the file does not name the rig (${n})`);
  // A mystery rig still loads afterwards (teacher mode, straight into the analysis).
  await page.selectOption("[data-testid='mystery']", "uphill");
  await page.click("[data-testid='mystery-load']");
  await ready(page, 1);
  assert.equal(await page.textContent("[data-testid='verdict-name']"), "offset");
  assert.equal(await page.getByTestId("error").count(), 0, "the error is cleared");
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("a presliding step experiment is read as the paper's Fig. 2, with the CLI's sigma0", async () => {
  const file = join(tmp, "steps.csv");
  cli("mystery", "springy-start", "--seed", "3", "--experiment", "steps", "--out", file);
  const native = JSON.parse(cli("steps", file, "--json"));
  assert.equal(native.verdict, "presliding");
  const page = await open(ctx, "model.html", { viewport: { width: 1500, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", file);
  await ready(page, 1);
  assert.equal(await page.textContent("[data-testid='steps-verdict-name']"), "presliding");
  const shown = await page.textContent("[data-testid='fig-sigma0']");
  assert.match(shown, new RegExp(`${Number(native.sigma0_v_per_m.toPrecision(4))} V/m`), `${shown} vs ${native.sigma0_v_per_m}`);
  assert.ok(await page.isHidden("#fit-panel"), "no motion fit for a record at rest");
  const levels = await page.$$eval("[data-testid='steps-levels'] tr", (rows) => rows.length - 1);
  assert.equal(levels, native.levels.length, "every level in the table");
  await page.screenshot({ path: join(artifacts, "model-steps.png"), fullPage: true });
  // The same rig without bristles, from the teacher's picker: it creeps.
  await page.selectOption("[data-testid='mystery']", "honest-rig");
  await page.selectOption("[data-testid='experiment']", "steps");
  await page.click("[data-testid='mystery-load']");
  await ready(page, 2);
  assert.equal(await page.textContent("[data-testid='steps-verdict-name']"), "creep");
  // And back to a motion experiment: the fit panels return.
  await page.selectOption("[data-testid='experiment']", "sweep");
  await page.click("[data-testid='mystery-load']");
  await ready(page, 3);
  assert.ok(await page.isVisible("#fit-panel") && (await page.isHidden("#steps-panel")));
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("a file whose header says u [N] shows forces in newtons in the CLI text, its JSON and the page", async () => {
  const volts = join(tmp, "mystery-n-volts.csv");
  cli("mystery", "uphill", "--seed", "3", "--out", volts);
  // The same numbers, the input labelled as a force in newtons.
  const text = readFileSync(volts, "utf8").replace(/^t,u,x/m, "t,u [N],x");
  assert.ok(text.includes("t,u [N],x"), "the header was relabelled");
  const file = join(tmp, "mystery-n.csv");
  writeFileSync(file, text);
  const words = cli("diagnose", file);
  assert.match(words, /forces in newtons/);
  assert.match(words, /\n  mass\s+\S+ \+- \S+ kg\n/, words);
  assert.match(words, /noise floor: [-0-9.]+ m?N /, words);
  assert.doesNotMatch(words, /\d mV|\d V\b/, "no volts anywhere");
  const native = JSON.parse(cli("diagnose", file, "--json"));
  assert.equal(native.force_unit, "N");
  assert.equal(native.param_units.mass, "kg", "N s^2/m is a kilogram");
  assert.equal(native.fit.force_unit, "N");

  const page = await open(ctx, "model.html", { viewport: { width: 1500, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", file);
  await ready(page, 1);
  assert.match(await page.textContent("[data-testid='fig-heldout']"), /\d m?N\b/, "held-out RMS in (m)N");
  const ylabel = await page.evaluate(() => window.modelPage.charts.resid.u.axes[1].label);
  assert.equal(ylabel, "residual [mN]");
  const units = await page.$$eval("#params td", (tds) => tds.map((t) => t.dataset.unit));
  assert.ok(units.includes("kg"), `the mass in kg: ${units}`);
  const body = await page.textContent("main");
  assert.doesNotMatch(body, /\d mV\b/, "no millivolts on the page");
  await page.screenshot({ path: join(artifacts, "model-newtons.png"), fullPage: true });
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("a header without units takes the page's unit selectors, as the CLI's --u-unit and --x-unit", async () => {
  const volts = join(tmp, "mystery-plain.csv");
  cli("mystery", "uphill", "--seed", "4", "--out", volts);
  // x and yd written in millimetres under a plain header: the selector says so.
  const lines = readFileSync(volts, "utf8").split("\n");
  const mm = lines
    .map((l) => {
      if (l.startsWith("#") || l.startsWith("t,") || !l.trim()) return l;
      const f = l.split(",");
      return [f[0], f[1], ...f.slice(2).map((v) => String(Number(v) * 1000))].join(",");
    })
    .join("\n");
  const file = join(tmp, "mystery-plain-mm.csv");
  writeFileSync(file, mm);
  const words = cli("diagnose", file, "--u-unit", "N", "--x-unit", "mm");
  assert.match(words, /forces in newtons/);
  const page = await open(ctx, "model.html", { viewport: { width: 1500, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  // Read as metres first: the page says what the data looks like.
  await page.setInputFiles("[data-testid='csv-file']", file);
  await page.waitForFunction(() => /millimetres/.test(document.querySelector("#messages").textContent), null, { timeout: LONG });
  await page.selectOption("[data-testid='u-unit']", "N");
  await page.selectOption("[data-testid='x-unit']", "mm");
  await ready(page, 1);
  assert.match(await page.textContent("[data-testid='fig-heldout']"), /\d m?N\b/, "held-out RMS in (m)N");
  const units = await page.$$eval("#params td", (tds) => tds.map((t) => t.dataset.unit));
  assert.ok(units.includes("kg"), `the mass in kg: ${units}`);
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("the located stretch of raised friction is shaded on the residual against position", async () => {
  const file = join(tmp, "stretch.csv");
  cli("mystery", "honest-rig", "--seed", "3", "--set", "rig.position-friction.extra_v=0.06", "--out", file);
  const native = JSON.parse(cli("diagnose", file, "--json"));
  assert.equal(native.verdict, "position-friction");
  const c = native.candidates.find((c) => c.effect === native.verdict);
  const page = await open(ctx, "model.html", { viewport: { width: 1500, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", file);
  await ready(page, 1);
  const bands = JSON.parse(await page.evaluate(() => window.modelPage.charts.sx.card.dataset.bands));
  assert.equal(bands.length, 1, `one band: ${JSON.stringify(bands)}`);
  assert.ok(Math.abs(bands[0][0] - c.params.stretch_start * 1e3) < 1e-9 && Math.abs(bands[0][1] - c.params.stretch_end * 1e3) < 1e-9, JSON.stringify(bands));
  assert.ok(bands[0][0] > -5 && bands[0][1] < 45, "the typical 0..40 mm stretch, in mm on the plot");
  await page.locator("[data-testid='chart-res-x']").screenshot({ path: join(artifacts, "model-band.png") });
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("the model page's lesson: a hidden mystery rig found, its verdict added, the claim judged on the core's floor", async () => {
  const page = await open(ctx, "model.html?lesson=mystery-found", { viewport: { width: 1280, height: 720 } });
  await ready(page, 1);
  assert.equal(await page.evaluate(() => document.body.dataset.lesson), "mystery-found");
  assert.equal(await page.evaluate(() => document.body.dataset.lessonClaim), undefined, "nothing judged before the student acts");
  const pending = await page.getByTestId("lesson-verdict").textContent();
  assert.match(pending, /× the noise floor/, pending);
  const verdict = await page.textContent("[data-testid='verdict-name']");
  assert.notEqual(verdict, "none", "the mystery hides an effect");
  await page.click(`[data-testid='add-${verdict}']`);
  await page.waitForFunction(() => document.body.dataset.lessonClaim, null, { timeout: LONG });
  const text = await page.getByTestId("lesson-verdict").textContent();
  assert.equal(await page.evaluate(() => document.body.dataset.lessonClaim), "held", text);
  assert.match(text, /Claim held\..*× the floor/, text);
  // The claim is the core's: the diagnosis box says the same.
  assert.equal(await page.getAttribute("#verdict", "data-status"), "at-noise-floor");
  // Parameters are named in words on the page, not by their JSON keys.
  const main = await page.textContent("main");
  assert.doesNotMatch(main, /\b[a-z0-9]+_(v|v_per_m|v_s_per_m|v_s2_per_m|mps)\b/, "a JSON key on the page");
  await page.evaluate(() => scrollTo(0, 0));
  await page.screenshot({ path: join(artifacts, "lesson-mystery-found-1280.png") });
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("a record with position spikes: the page names them as defects of the record, as the CLI does, and keeps the rig's verdict", async () => {
  const clean = join(tmp, "spikes-clean.csv");
  cli("mystery", "bumpy-road", "--seed", "4", "--out", clean);
  // Three single-sample 2 mm read errors of the encoder, in the middle of the motion.
  const lines = readFileSync(clean, "utf8").split("\n");
  const rows = lines.map((l, i) => [l, i]).filter(([l]) => /^[-0-9]/.test(l));
  for (const frac of [0.3, 0.5, 0.7]) {
    const [line, i] = rows[Math.floor(frac * rows.length)];
    const cells = line.split(",");
    cells[2] = String(Number(cells[2]) + 2e-3);
    lines[i] = cells.join(",");
  }
  const file = join(tmp, "spikes.csv");
  writeFileSync(file, lines.join("\n"));
  const native = JSON.parse(cli("diagnose", file, "--json"));
  assert.deepEqual(native.record.defects.map((d) => d.kind), ["spike", "spike", "spike"], "the CLI finds the three spikes");
  assert.equal(native.verdict, "cogging", "the rig's own verdict");

  const page = await open(ctx, "model.html", { viewport: { width: 1500, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", file);
  await ready(page, 1);
  assert.equal(await page.textContent("[data-testid='verdict-name']"), native.verdict);
  const shown = await page.$$eval("[data-testid='record-defects'] li", (els) => els.map((e) => e.textContent));
  assert.deepEqual(shown, native.record.words, "the page shows the core's words for each defect");
  assert.match(shown[0], /position spike at t = .* x leaves the motion by 2\.000 mm for 1 sample/);
  assert.match(shown[shown.length - 1], /left out of every fit: \d+\.\d % of the samples/);
  await page.screenshot({ path: join(artifacts, "model-record-defects.png") });
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("adding the second of two forces the record cannot tell apart warns, and the cogging is still found as the CLI finds it", async () => {
  const file = join(tmp, "mystery-pair.csv");
  cli("mystery", "bumpy-road", "--seed", "3", "--out", file);
  const model = join(tmp, "pair.json");
  writeFileSync(model, JSON.stringify(["asymmetry", "offset"]));
  const native = JSON.parse(cli("diagnose", file, "--model", model, "--json"));
  assert.equal(native.verdict, "cogging");
  const page = await open(ctx, "model.html", { viewport: { width: 1500, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", file);
  await ready(page, 1);
  await page.click("[data-testid='add-asymmetry']");
  await ready(page, 2);
  assert.equal(await page.getByTestId("model-warning").count(), 0, "one of the pair alone: no warning");
  await page.click("[data-testid='add-offset']");
  await ready(page, 3);
  const warning = await page.textContent("[data-testid='model-warning']");
  assert.match(warning, /You added offset, but on this record .*same force on this data/, warning);
  assert.equal(await page.textContent("[data-testid='verdict-name']"), native.verdict, "the CLI's verdict with the same model");
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("the model's parameters show the CLI's 95 % intervals", async () => {
  const file = join(tmp, "mystery-interval.csv");
  cli("mystery", "honest-rig", "--seed", "6", "--out", file);
  const native = JSON.parse(cli("fit", file, "--json"));
  const half = native.fit.interval_95.mass;
  assert.ok(half > 0 && half < 1e-3 * native.fit.params.mass, `the CLI's mass interval ${half}`);
  const page = await open(ctx, "model.html", { viewport: { width: 1500, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", file);
  await ready(page, 1);
  const cell = await page.$$eval("#params tr", (rows) => {
    const r = rows.find((tr) => tr.querySelector("th")?.textContent === "mass");
    const td = r?.querySelector("td");
    return td ? { text: td.textContent, interval: Number(td.dataset.interval) } : null;
  });
  assert.ok(cell, "a mass row");
  assert.ok(Math.abs(cell.interval - half) <= 1e-12 * half + 1e-15, `page ${cell.interval} against CLI ${half}`);
  assert.match(cell.text, /^0\.\d+ ± 0\.0+\d{2} /, cell.text);
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("a record that names its controller shows the model in its own loop: the base misses the motion, the hidden effect closes it, as the CLI says", async () => {
  const file = join(tmp, "mystery-loop.csv");
  // A soft PID loop (about 20 Hz), under which a 60 mV cogging moves the stage by tens of um.
  cli("mystery", "bumpy-road", "--seed", "13", "--set", "controller=pid", "--set", "controller.kp_v_per_m=1800",
    "--set", "controller.ki_v_per_m_s=27000", "--set", "controller.kd_v_s_per_m=30", "--out", file);
  const native = JSON.parse(cli("fit", file, "--effects", "cogging", "--closed-loop", "record", "--json"));
  const [base, withCogging] = native.closed_loop.rungs;
  const page = await open(ctx, "model.html", { viewport: { width: 1600, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", file);
  await ready(page, 1);
  const shown = async () => page.textContent("[data-testid='fig-loop-error']");
  const counts = (text) => Number(/\(([\d.]+) counts\)/.exec(text)?.[1]);
  const first = await shown();
  assert.ok(Math.abs(counts(first) - base.position_error_counts) < 0.01 * base.position_error_counts, `page ${first} against the CLI's ${base.position_error_counts} counts`);
  assert.ok(await page.isVisible("[data-testid='chart-closed-loop']"));
  assert.match(await page.textContent("[data-testid='chart-closed-loop'] .sub"), /misses the measured position by/);
  await page.click("[data-testid='add-cogging']");
  await ready(page, 2);
  const second = await shown();
  assert.ok(Math.abs(counts(second) - withCogging.position_error_counts) < 0.05, `page ${second} against the CLI's ${withCogging.position_error_counts}`);
  assert.ok(counts(second) < 2 && counts(first) > 10, `${first} -> ${second}`);
  const sub = await page.textContent("[data-testid='chart-closed-loop'] .sub");
  assert.match(sub, /follows the measured position within 2 counts RMS/, sub);
  assert.match(sub, /before \(base\)/, sub);
  await page.screenshot({ path: join(artifacts, "model-closed-loop.png"), fullPage: true });
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("under the lab's stiff default loop the page says the motion cannot judge the base model", async () => {
  const file = join(tmp, "mystery-stiff.csv");
  cli("mystery", "bumpy-road", "--seed", "14", "--out", file);
  const page = await open(ctx, "model.html", { viewport: { width: 1500, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", file);
  await ready(page, 1);
  const sub = await page.textContent("[data-testid='chart-closed-loop'] .sub");
  assert.match(sub, /^pid-ff on the record's yd/, sub);
  assert.match(sub, /the motion cannot judge this model; the force residual does/, sub);
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});

test("a model saved on one record is checked on a second record of the rig and on another rig, as the CLI's compare, and opened in the lab as its stage", async () => {
  const soft = ["--set", "controller=pid", "--set", "controller.kp_v_per_m=1800", "--set", "controller.ki_v_per_m_s=27000", "--set", "controller.kd_v_s_per_m=30"];
  const [a, b, other] = [join(tmp, "val-a.csv"), join(tmp, "val-b.csv"), join(tmp, "val-other.csv")];
  cli("mystery", "bumpy-road", "--seed", "16", ...soft, "--out", a);
  cli("mystery", "bumpy-road", "--seed", "17", ...soft, "--out", b);
  cli("mystery", "uneven-push", "--seed", "17", ...soft, "--out", other);
  const page = await open(ctx, "model.html", { viewport: { width: 1600, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await page.setInputFiles("[data-testid='csv-file']", a);
  await ready(page, 1);
  await page.click("[data-testid='add-cogging']");
  await ready(page, 2);
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("[data-testid='save-model']")]);
  const saved = join(tmp, "val-model.json");
  await download.saveAs(saved);
  const model = JSON.parse(readFileSync(saved, "utf8"));
  assert.equal(model.format, "arclab-model/1");
  assert.deepEqual(model.effects.map((e) => e.type), ["cogging"]);
  // The CLI judges the page's file as it judges its own.
  const native = JSON.parse(cli("compare", b, "--model", saved, "--json"));

  await page.setInputFiles("[data-testid='csv-file']", b);
  await ready(page, 3);
  await page.click("[data-testid='check-saved']");
  await page.waitForSelector("[data-testid='validation']:not([hidden])", { timeout: LONG });
  const ratio = Number(await page.getAttribute("[data-testid='validation']", "data-floor-ratio"));
  assert.ok(Math.abs(ratio - native.comparison.floor_ratio) < 1e-9 * native.comparison.floor_ratio, `page ${ratio} against the CLI's ${native.comparison.floor_ratio}`);
  assert.ok(ratio < 1.3, `the same rig: ${ratio}x the floor`);
  let text = await page.textContent("[data-testid='validation']");
  assert.match(text, /In this record's own loop \(pid, on its yd\)/, text);
  assert.match(text, /It follows the measured position within 2 counts RMS/, text);
  assert.ok(Number(await page.getAttribute("[data-testid='validation']", "data-loop-counts")) < 2);
  await page.screenshot({ path: join(artifacts, "model-validation.png"), fullPage: false });

  await page.setInputFiles("[data-testid='csv-file']", other);
  await ready(page, 4);
  await page.setInputFiles("[data-testid='model-file']", saved);
  await page.waitForFunction(() => Number(document.querySelector("[data-testid='validation']")?.dataset.floorRatio) > 10, null, { timeout: LONG });
  text = await page.textContent("[data-testid='validation']");
  assert.match(text, /Where it fails: /, text);
  assert.match(text, /It misses the measured position by/, text);

  // The fitted stage in the lab: its mass is the model's, in the lab's volts.
  await page.setInputFiles("[data-testid='csv-file']", a);
  await ready(page, 5);
  await page.click("[data-testid='add-cogging']");
  await ready(page, 6);
  const [lab] = await Promise.all([page.context().waitForEvent("page"), page.click("[data-testid='open-lab']")]);
  await lab.waitForFunction(() => window.arclab?.state, null, { timeout: LONG });
  const rig = await lab.evaluate(() => window.arclab.state().rig);
  assert.ok(Math.abs(rig.mass_v_s2_per_m - model.params.mass) < 1e-9, `lab mass ${rig.mass_v_s2_per_m} against the model's ${model.params.mass}`);
  assert.ok(rig.effects.some((e) => e.type === "cogging"), JSON.stringify(rig.effects.map((e) => e.type)));
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();
});
