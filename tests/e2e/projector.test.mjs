// Projector mode at 1280x720 (?projector=1 or the Projector button): the header scrolls
// away with the page, the error plot and the figures table are both inside the first
// screen, lines are thicker, the controller's terms start folded with legends saying
// what they are, every estimate has its own plot with the projection's bounds drawn;
// switched off, the page is as before.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { artifacts, setup, waitDone, openFast } from "./helpers.mjs";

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
  for (const word of ["A ua (model compensation)", "A us1 (linear feedback)", "A us2 (robust term)", "B P (proportional)"]) {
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
