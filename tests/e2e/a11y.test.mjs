// WCAG 2.1 A and AA (axe-core, every rule of those tags) on the pages at 1280x720, in
// the states a class sees: the lab after its default run, with three slots, in projector mode, with a
// lesson open and judged, with an exercise open (its answer revealed too), the
// worksheet and its answer sheet, and the model page after analysing a mystery rig.
// Any violation fails the test, printed with its rule, the element's selector and
// axe's fix.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, open, playLesson, setup, waitDone, openFast } from "./helpers.mjs";
import { axeViolations, count, describe } from "./axe.mjs";

const ctx = setup();
const VIEW = { width: 1280, height: 720 };

const fastPage = (path = "") => openFast(ctx, path, VIEW);

async function expectClean(page, what) {
  const v = await axeViolations(page);
  console.log(`axe ${what}: ${count(v)} violating node(s) in ${v.length} rule(s)`);
  assert.equal(v.length, 0, `${what}: WCAG 2.1 A/AA violations\n${describe(v)}`);
}

test("the lab after its default run has no WCAG 2.1 AA violation", async () => {
  const page = await fastPage("");
  await waitDone(page);
  await expectClean(page, "lab after the default run");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the lab in projector mode has no WCAG 2.1 AA violation", async () => {
  const page = await fastPage("?projector=1");
  await waitDone(page);
  await expectClean(page, "lab in projector mode");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the lab with three slots (slot C on), at the desk and in projector mode, has no WCAG 2.1 AA violation", async () => {
  const page = await fastPage("");
  await waitDone(page);
  await expectClean(page, "lab with slot C off (its panel offering it)");
  const n = await page.evaluate(() => Number(document.body.dataset.run));
  await page.getByTestId("three-controllers").click();
  await waitDone(page, n);
  assert.equal(await page.locator("[data-testid^='metric-C-']").count() > 0, true, "slot C's column");
  await expectClean(page, "lab with three slots");
  await page.evaluate(() => window.arclab.projector(true));
  await page.waitForFunction(() => window.arclab.plot("estimate-0"));
  await expectClean(page, "lab with three slots in projector mode");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the lab with a lesson armed, then judged, has no WCAG 2.1 AA violation", async () => {
  const page = await fastPage("?lesson=pid-vs-dcarc");
  await page.waitForFunction(() => document.body.dataset.lessonState === "armed", null, { timeout: LONG * 2 });
  await page.getByTestId("predict-a-far").check();
  await expectClean(page, "lab with a lesson armed (its prediction chosen)");
  await playLesson(page, "pid-vs-dcarc");
  await page.locator(".lesson-why summary").click();
  await expectClean(page, "lab with a lesson judged (its Why open)");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the lab with an exercise open (and its answer shown) has no WCAG 2.1 AA violation", async () => {
  const ex = { v: 1, hide: ["rig"], lock: ["slot-A"], question: "Which slot keeps its error inside 5 µm?", answer: "Slot A (DCARC)." };
  const page = await fastPage(`?x=j.${Buffer.from(JSON.stringify(ex)).toString("base64url")}`);
  await waitDone(page);
  assert.equal(await page.getByTestId("exercise-card").isVisible(), true, "the exercise card is open");
  await expectClean(page, "lab with an exercise");
  await page.getByTestId("exercise-reveal").click();
  await expectClean(page, "lab with an exercise's answer shown");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the worksheet and its answer sheet have no WCAG 2.1 AA violation", async () => {
  for (const [path, what] of [["worksheet.html", "the student sheet"], ["worksheet.html?sheet=answers", "the answer sheet"]]) {
    const page = await open(ctx, path, { viewport: VIEW });
    await page.waitForFunction(() => document.body.dataset.done === "1" || document.body.dataset.failed === "1", null, { timeout: LONG * 3 });
    assert.equal(await page.evaluate(() => document.body.dataset.done), "1", `${what} was made`);
    await expectClean(page, what);
    assert.deepEqual(page.problems, []);
    await page.context().close();
  }
});

test("the model page after analysing a mystery rig has no WCAG 2.1 AA violation", async () => {
  const context = await ctx.browser.newContext({ viewport: VIEW });
  const page = await open(ctx, "model.html", { context });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  await expectClean(page, "model page before an analysis");
  await page.selectOption("[data-testid='mystery']", "bumpy-road");
  await page.click("[data-testid='mystery-load']");
  await page.waitForFunction(() => Number(document.body.dataset.ready) >= 1 && document.body.dataset.busy === "0", null, { timeout: LONG });
  await expectClean(page, "model page after a mystery's analysis");
  // Each chart drawn is an image named by its title, described by a summary of its data;
  // the status line (role=status) says the verdict.
  const charts = await page.evaluate(() =>
    [...document.querySelectorAll("figure.mplot")]
      .filter((f) => f.offsetParent !== null)
      .map((f) => {
        const img = f.querySelector(".u-wrap");
        return {
          id: f.dataset.testid,
          role: img?.getAttribute("role"),
          name: document.getElementById(img?.getAttribute("aria-labelledby") ?? "")?.textContent,
          title: f.querySelector("h3")?.textContent,
          desc: document.getElementById(img?.getAttribute("aria-describedby") ?? "")?.textContent ?? "",
        };
      }),
  );
  assert.ok(charts.length >= 4, `${charts.length} charts`);
  for (const c of charts) {
    assert.equal(c.role, "img", c.id);
    assert.equal(c.name, c.title, c.id);
    assert.match(c.desc, /from -?[\d.e-]+ to -?[\d.e-]+/, `${c.id}: ${c.desc}`);
  }
  const verdict = await page.textContent("[data-testid='verdict-name']");
  assert.match(await page.getByTestId("status").textContent(), new RegExp(`verdict: ${verdict} is missing`));
  assert.deepEqual(page.problems, []);
  await context.close();
});

test("each plot is an image named by its title and described by a summary computed from the run", async () => {
  const page = await fastPage("");
  await waitDone(page);
  const plots = await page.evaluate(() =>
    [...document.querySelectorAll("#plots > .plot")].map((s) => {
      const img = s.querySelector(".u-wrap");
      const name = (img?.getAttribute("aria-labelledby") ?? "").split(" ").map((id) => document.getElementById(id)?.textContent ?? "").join(" ");
      const desc = (img?.getAttribute("aria-describedby") ?? "").split(" ").map((id) => document.getElementById(id)?.textContent ?? "").join(" ");
      return { id: s.id, role: img?.getAttribute("role"), name, desc, title: s.querySelector("h3")?.textContent ?? "" };
    }),
  );
  assert.ok(plots.length >= 5, `${plots.length} plots`);
  for (const p of plots) {
    assert.equal(p.role, "img", p.id);
    assert.equal(p.name, p.title, `${p.id} is named by its title`);
    assert.ok(p.desc.length > 40, `${p.id} has a summary: ${p.desc}`);
  }
  // The error plot's summary quotes the extremes of what it draws (the decimation keeps
  // every bucket's min and max): computed from the data, not fixed words.
  const expected = async () =>
    page.evaluate(async () => {
      const { fmtNum } = await import("./js/format.js");
      const u = window.arclab.plot("error");
      return u.series.slice(1).map((s, k) => {
        const ys = u.data[k + 1].filter((v) => typeof v === "number" && Number.isFinite(v));
        return `${s.label} from ${fmtNum(Math.min(...ys), 3)} to ${fmtNum(Math.max(...ys), 3)} µm`;
      });
    });
  const summary = () => page.getByTestId("plot-summary-error").textContent();
  const first = await summary();
  for (const part of await expected()) assert.ok(first.includes(part), `“${part}” in “${first}”`);
  // Another run, another summary.
  const run = await page.evaluate(() => Number(document.body.dataset.run));
  await page.getByTestId("gain-A-k1_per_s").fill("100");
  await page.getByTestId("gain-A-k1_per_s").press("Enter");
  await waitDone(page, run);
  await page.waitForFunction((old) => document.querySelector("[data-testid='plot-summary-error']").textContent !== old, first);
  const second = await summary();
  for (const part of await expected()) assert.ok(second.includes(part), `“${part}” in “${second}”`);
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("the end of a run is said through the polite live region with its figures; the ticking status line is not live", async () => {
  const page = await fastPage("");
  await waitDone(page);
  const region = page.getByTestId("announce");
  assert.equal(await region.getAttribute("aria-live"), "polite");
  assert.equal(await region.getAttribute("role"), "status");
  assert.equal(await page.evaluate(() => document.getElementById("status").closest("[aria-live]:not([aria-live='off'])")), null, "the status line is not announced every frame");
  await page.waitForFunction(() => /Run finished/.test(document.getElementById("announce").textContent), null, { timeout: LONG });
  const said = await region.textContent();
  for (const slot of ["A", "B"]) {
    const fig = (await page.getByTestId(`metric-${slot}-max_error_m`).textContent()).trim();
    assert.ok(new RegExp(`${slot} \\w+ ${fig.replace(".", "\\.")} µm`).test(said), `slot ${slot}'s ${fig} µm in “${said}”`);
  }
  assert.match(said, new RegExp(`t = ${(await page.evaluate(() => window.arclab.lengths()[0] - 1) * 0.0002).toFixed(3)} s`));
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

// The stage is drawn while a run grows, unless the system asks for reduced motion: then
// only the finished run is drawn. Real-time speed, a window tall enough to see the stage.
async function stageMidRun(reducedMotion) {
  const context = await ctx.browser.newContext({ viewport: { width: 1400, height: 2000 }, reducedMotion });
  const page = await open(ctx, "", { context });
  await page.waitForFunction(() => document.body.dataset.done === "0" && window.arclab?.lengths()[0] > 1500, null, { timeout: LONG });
  const mid = await page.evaluate(() => ({ stage: window.arclab.stage(), done: document.body.dataset.done, motion: document.querySelector("[data-testid='stage']").dataset.motion, caption: document.querySelector("[data-testid='stage-caption']").textContent }));
  await waitDone(page);
  const end = await page.evaluate(() => window.arclab.stage());
  const t = await page.evaluate(() => (window.arclab.lengths()[0] - 1) * 0.0002);
  assert.deepEqual(page.problems, []);
  await context.close();
  return { mid, end, t };
}

test("with prefers-reduced-motion the stage does not move during a run and draws its end", async () => {
  const reduced = await stageMidRun("reduce");
  assert.equal(reduced.mid.done, "0", "sampled during the run");
  assert.equal(reduced.mid.motion, "reduced");
  assert.equal(reduced.mid.stage, null, `nothing drawn mid-run: ${JSON.stringify(reduced.mid.stage)}`);
  assert.match(reduced.mid.caption, /drawn when the run ends/);
  assert.ok(reduced.end && Math.abs(reduced.end.t - reduced.t) < 1e-6, `the end drawn: ${JSON.stringify(reduced.end)} at ${reduced.t}`);
  const full = await stageMidRun("no-preference");
  assert.equal(full.mid.motion, "full");
  assert.ok(full.mid.stage && full.mid.stage.t > 0 && full.mid.stage.t < full.t, `without the preference the stage moves: ${JSON.stringify(full.mid.stage)}`);
});

test("the slots' traces differ in dash and marker, not colour alone, and each is labelled at its end", async () => {
  for (const path of ["", "?projector=1"]) {
    const page = await fastPage(path);
    await waitDone(page);
    const error = await page.evaluate(() => {
      const u = window.arclab.plot("error");
      return { dash: u.series.slice(1).map((s) => JSON.stringify(s.dash ?? [])), marks: JSON.parse(u.root.dataset.marks ?? "{}") };
    });
    assert.notEqual(error.dash[0], error.dash[1], `${path}: A and B have different dashes: ${error.dash}`);
    assert.deepEqual([...error.marks.labels].sort(), ["A", "B"], `${path}: end labels ${JSON.stringify(error.marks)}`);
    for (const label of ["A DCARC e", "B PID e"]) assert.ok(error.marks.markers[label] >= 4, `${path}: markers along ${label}: ${JSON.stringify(error.marks.markers)}`);
    // Every shown trace of every plot has its end label.
    const plots = await page.evaluate(() =>
      window.arclab.plots.map((u) => ({ cls: u.root.className, shown: u.series.slice(1).filter((s) => s.show).length, labels: JSON.parse(u.root.dataset.marks ?? '{"labels":[]}').labels })),
    );
    for (const p of plots) assert.equal(p.labels.length, p.shown, `${path}: ${p.cls}: ${p.labels.join(", ")} for ${p.shown} traces`);
    // The time axes stay aligned: every full-width plot has the same plotting area (the
    // projector's error plot beside the figures and its estimate minis are narrower by design).
    const widths = await page.evaluate(() => window.arclab.plots.filter((u) => !u.root.closest(".mini, .with-side")).map((u) => Math.round(u.bbox.width)));
    assert.equal(new Set(widths).size, 1, `${path}: plotting widths ${widths}`);
    assert.deepEqual(page.problems, []);
    await page.context().close();
  }
});
