// Projector mode at 1280x720 (?projector=1 or the Projector button): the header scrolls
// away with the page, the error plot and the figures table are both inside the first
// screen, lines are thicker, the controller's terms start folded with legends saying
// what they are, every estimate has its own plot with the projection's bounds drawn;
// switched off, the page is as before.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { artifacts, setup, waitDone, openFast } from "./helpers.mjs";
import { firstScreen, insideView } from "./projector-boxes.mjs";

const ctx = setup();
const VIEW = { width: 1280, height: 720 };

const fastPage = (path = "") => openFast(ctx, path, VIEW);

const inside = (box) => box && box.y >= 0 && box.x >= 0 && box.y + box.height <= VIEW.height && box.x + box.width <= VIEW.width;

test("at 1280x720 the projector mode shows the error plot and the figures on one screen", async () => {
  const page = await fastPage("?projector=1");
  await waitDone(page);
  await page.evaluate(() => window.scrollTo(0, 0));
  const plot = await page.locator("#plot-error .plot-host").boundingBox();
  const table = await page.getByTestId("metrics").boundingBox();
  assert.ok(inside(plot), `error plot ${JSON.stringify(plot)}`);
  assert.ok(inside(table), `figures table ${JSON.stringify(table)}`);
  assert.ok(plot.height >= 200, "the error plot is not a sliver");
  await page.screenshot({ path: join(artifacts, "projector-1280.png") });
  // The header scrolls away instead of covering the plots.
  assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector(".topbar")).position), "static");
  // Thicker lines, larger type.
  const widths = await page.evaluate(() => window.arclab.plot("error").series.slice(1).map((s) => s.width));
  // (A trace whose decimation is a dense band of quantisation chatter is a 1 px hairline
  // in both modes, for the rasteriser's sake: plots.js adaptWidths.)
  assert.ok(widths.some((w) => w >= 3) && widths.every((w) => w >= 3 || w <= 1), `line widths ${widths}`);
  assert.ok(await page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize)) >= 19);
  // The controller's terms are folded (hidden, a legend click shows them), named in words.
  const terms = await page.evaluate(() => window.arclab.plot("control").series.filter((s) => / \(/.test(s.label ?? "")).map((s) => [s.label, s.show]));
  for (const word of ["A uₐ (model compensation)", "A uₛ₁ (linear feedback)", "A uₛ₂ (robust term)", "B P (proportional)"]) {
    assert.ok(terms.some(([l]) => l === word), `${word} in ${JSON.stringify(terms)}`);
  }
  assert.ok(terms.every(([, show]) => show === false), "terms folded");
  assert.ok(await page.evaluate(() => window.arclab.plot("control").series.find((s) => s.label === "A DCARC u").show));
  // Every DCARC estimate at once, each with its projection bounds, from A's config.
  const est = await page.evaluate(() =>
    [0, 1, 2, 3].map((k) => {
      const u = window.arclab.plot(`estimate-${k}`);
      return u ? u.series.map((s) => s.label) : null;
    }),
  );
  const cfg = (await page.evaluate(() => window.arclab.state())).ctrl[0];
  est.forEach((labels, k) => {
    assert.ok(labels, `estimate plot ${k}`);
    assert.ok(labels.some((l) => / min \(projection\)$/.test(l)) && labels.some((l) => / max \(projection\)$/.test(l)), labels.join(", "));
  });
  const bound = await page.evaluate(() => {
    const u = window.arclab.plot("estimate-0");
    const i = u.series.findIndex((s) => / max \(projection\)$/.test(s.label ?? ""));
    return u.data[i].filter((v) => v !== null && v !== undefined)[0];
  });
  assert.equal(bound, cfg.theta_max[0]);
  assert.deepEqual(page.problems, []);
});

test("the Projector button switches the mode off and on, and the link says so", async () => {
  const page = await fastPage("");
  await waitDone(page);
  assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector(".topbar")).position), "sticky");
  assert.ok(await page.evaluate(() => Boolean(window.arclab.plot("estimate"))));
  await page.getByTestId("projector").click();
  await page.waitForFunction(() => document.documentElement.classList.contains("projector") && window.arclab.plot("estimate-0"));
  assert.match(page.url(), /projector=1/);
  assert.equal(await page.evaluate(() => document.querySelector("#figures").closest("#plot-error") !== null), true);
  await page.getByTestId("projector").click();
  await page.waitForFunction(() => !document.documentElement.classList.contains("projector") && window.arclab.plot("estimate"));
  assert.doesNotMatch(page.url(), /projector=1/);
  // The figures are back under the plots, outside every plot.
  assert.equal(await page.evaluate(() => document.querySelector("#figures").closest(".plot") === null && document.querySelector("#plots").nextElementSibling.id), "figures");
  assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector(".topbar")).position), "sticky");
  assert.deepEqual(page.problems, []);
});

// Every lesson (the list from the page: window.arclab.lessons()) opened by its link in
// projector mode at 1280x720: it waits armed, with no verdict, until Play; after the run,
// at the top of the page, its claim, the error plot and the figures are inside the first
// screen, the figures not clipped on the right, and each plot the lesson names starts on
// it (projector-boxes.mjs); the zoom holds the events of its run (the core's events_s)
// and the stage's factor is the same in two runs. A screenshot of each in tests/artifacts.
test("every lesson, by its link in projector mode at 1280x720: armed until Play, then claim, error plot, figures and its plots on the first screen", async () => {
  const probe = await fastPage("");
  await probe.waitForFunction(() => window.arclab?.lessons, null, { timeout: 90_000 });
  const ids = await probe.evaluate(() => window.arclab.lessons());
  await probe.context().close();
  assert.ok(ids.length >= 11, `${ids.length} lessons`);
  const report = {};
  for (const id of ids) {
    const page = await fastPage(`?lesson=${id}&projector=1`);
    await page.waitForFunction((lid) => document.body.dataset.lessonState === "armed" && document.body.dataset.lesson === lid, id, { timeout: 180_000 });
    // Armed: nothing run, no verdict, for as long as nobody presses Play.
    await page.waitForTimeout(1500);
    assert.equal(await page.evaluate(() => document.body.dataset.lessonState), "armed", id);
    assert.equal(await page.evaluate(() => document.body.dataset.lessonClaim ?? null), null, `${id}: no verdict before Play`);
    assert.doesNotMatch(await page.getByTestId("lesson-verdict").textContent(), /Claim (held|failed)/, id);
    assert.deepEqual(await page.evaluate(() => window.arclab.lengths()), [0, 0], `${id}: nothing ran`);
    assert.equal((await firstScreen(page)).clipped, false, `${id}: armed, the figures table is not cut off on the right`);
    // The class predicts (key 1); once the run starts the choices fold to that one.
    await page.locator("body").press("1");
    const choices = await page.locator(".lesson-choice").count();
    const chosen = await page.$$eval(".lesson-choice", (ls) => ls.filter((l) => l.querySelector("input")?.checked).map((l) => l.textContent.replace(/^\s*\d+\.\s*/, "").trim()));
    await page.getByTestId("play").click();
    // Running: of the choices, only the class's shows.
    await page.waitForFunction(() => document.body.dataset.lessonState !== "armed", null, { timeout: 60_000 });
    const running = await page.$$eval(".lesson-choice", (ls) => ls.filter((l) => l.getClientRects().length > 0).map((l) => l.querySelector("input")?.checked));
    await page.waitForFunction(() => document.body.dataset.lessonState === "revealed" && document.body.dataset.done === "1", null, { timeout: 180_000 });
    await page.waitForTimeout(200);
    assert.equal(await page.evaluate(() => document.body.dataset.lessonClaim), "held", id);
    // (A run that ends before the first look is "revealed" already: nothing folded to see.)
    assert.ok(choices >= 2 && chosen.length === 1, `${id}: one of ${choices} choices made`);
    if (running.length) assert.ok(running.length === 1 && running[0] === true, `${id}: running, only the chosen choice shows (${JSON.stringify(running)})`);
    // Revealed: the choices fold away and the verdict quotes the prediction.
    assert.equal(await page.$$eval(".lesson-choice", (ls) => ls.filter((l) => l.getClientRects().length > 0).length), 0, `${id}: choices folded`);
    assert.ok((await page.getByTestId("lesson-judged").textContent()).includes(chosen[0]), `${id}: the verdict quotes “${chosen[0]}”`);
    const m = await firstScreen(page);
    report[id] = m.boxes;
    for (const k of ["claim", "error", "figures"]) assert.ok(insideView(m.boxes[k]), `${id}: ${k} ${JSON.stringify(m.boxes[k])} inside 1280x720`);
    assert.ok(m.boxes.error.height >= 120, `${id}: the error plot is not a sliver (${m.boxes.error.height} px)`);
    assert.equal(m.clipped, false, `${id}: the figures table is not cut off on the right`);
    assert.equal(m.scrollX, false, `${id}: no sideways scrolling`);
    assert.ok(m.rootFont >= 19, `${id}: root font ${m.rootFont}`);
    // Each plot the lesson names (beyond the error plot) begins on the first screen, at
    // least 50 px of its drawing in view.
    for (const [k, b] of Object.entries(m.boxes)) {
      if (["claim", "error", "figures"].includes(k)) continue;
      assert.ok(b && b.x >= 0 && b.x + b.width <= VIEW.width && b.y >= 0 && b.y + 50 <= VIEW.height, `${id}: plot ${k} ${JSON.stringify(b)} starts on the first screen`);
    }
    // The zoom holds the run's events (a payload added, a disturbance step).
    const { lesson, view } = await page.evaluate((lid) => ({ lesson: window.arclab.lessonData(lid), view: window.arclab.view() }), id);
    for (const t of lesson.events_s) assert.ok(view.x0 < t && t < view.x1, `${id}: the event at ${t} s is inside the zoom ${view.x0}..${view.x1}`);
    await page.screenshot({ path: join(artifacts, `projector-lesson-${id}-1280.png`) });
    // The stage: labels of 16 px in projector mode, and the same factor in a second run.
    const stage1 = await page.evaluate(() => window.arclab.stage());
    assert.ok(stage1 && stage1.labelPx >= 16 && stage1.fixed, `${id}: the stage's labels ${stage1?.labelPx} px, its factor fixed for the lesson`);
    const k1 = stage1.k;
    await page.reload();
    await page.waitForFunction(() => document.body.dataset.lessonState === "armed", null, { timeout: 180_000 });
    await page.getByTestId("play").click();
    await page.waitForFunction(() => document.body.dataset.lessonState === "revealed" && document.body.dataset.done === "1", null, { timeout: 180_000 });
    const k2 = (await page.evaluate(() => window.arclab.stage()))?.k;
    assert.ok(k1 && k1 === k2, `${id}: the stage's factor ${k1} then ${k2}`);
    assert.deepEqual(page.problems, [], id);
    await page.context().close();
  }
  console.log(JSON.stringify(report));
});

// The model page in projector mode: larger type, and once a mystery rig is analysed its
// verdict, the fit's figures, the ladder and the force fit's two charts on the first screen.
test("the model page's projector mode: the verdict, the figures, the ladder and the fit's charts on the first screen at 1280x720", async () => {
  const page = await fastPage("model.html?projector=1");
  await page.waitForFunction(() => document.querySelector("#mystery option[value='bumpy-road']"), null, { timeout: 90_000 });
  assert.ok(await page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize)) >= 19);
  await page.selectOption("#mystery", "bumpy-road");
  await page.click("[data-testid='mystery-load']");
  await page.waitForFunction(() => Number(document.body.dataset.ready) >= 1 && document.body.dataset.busy === "0", null, { timeout: 120_000 });
  await page.waitForTimeout(300);
  await page.evaluate(() => window.scrollTo(0, 0));
  const boxes = await page.evaluate(() =>
    Object.fromEntries(
      ["[data-testid='verdict']", "[data-testid='figs']", "[data-testid='ladder']", "#charts-fit .mplot:nth-child(1) .u-wrap", "#charts-fit .mplot:nth-child(2) .u-wrap"].map((q) => {
        const r = document.querySelector(q)?.getBoundingClientRect();
        return [q, r ? { x: r.x, y: r.y, width: r.width, height: r.height } : null];
      }),
    ),
  );
  for (const [q, b] of Object.entries(boxes)) assert.ok(insideView(b), `${q} ${JSON.stringify(b)} inside 1280x720`);
  assert.match(await page.getByTestId("verdict").textContent(), /cogging/);
  // The charts take the first screen's width (made while it was hidden, resized when shown).
  assert.ok(boxes["#charts-fit .mplot:nth-child(1) .u-wrap"].width > 500, "the force chart is not a stamp");
  await page.screenshot({ path: join(artifacts, "projector-model-1280.png") });
  assert.deepEqual(page.problems, []);
});
