// The lab without a mouse: one Tab pass reaches the top bar, then the controls, then the
// results (never back), each stop with a visible focus ring; then a walk with
// page.keyboard only (Tab, Shift+Tab, Enter, Space, arrows): show the controls of the
// projector mode, open a lesson, play it again, reveal its "Why", change a gain with the
// slider's arrow keys, hide a trace from its legend entry; an exercise's answer is
// revealed the same way. No page.click anywhere in this file.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, setup, waitDone, openFast } from "./helpers.mjs";

const ctx = setup();
const VIEW = { width: 1280, height: 720 };

const fastPage = (path = "") => openFast(ctx, path, VIEW);

// What has the focus: a description, the region it is in, and whether its ring shows.
const focused = (page) =>
  page.evaluate(() => {
    const a = document.activeElement;
    if (!a || a === document.body) return null;
    const regions = ["header.topbar", "#controls", ".results"];
    const region = regions.findIndex((sel) => a.closest(sel));
    const cs = getComputedStyle(a);
    const box = a.getBoundingClientRect();
    return {
      what: `${a.tagName.toLowerCase()}${a.id ? `#${a.id}` : ""}${a.dataset?.testid ? `[${a.dataset.testid}]` : ""} “${(a.getAttribute("aria-label") ?? a.textContent ?? "").trim().slice(0, 40)}”`,
      region,
      ring: cs.outlineStyle !== "none" && parseFloat(cs.outlineWidth) >= 2,
      visible: box.width > 0 && box.height > 0,
    };
  });

// Presses Tab (or Shift+Tab) until the focused element matches `selector`.
async function tabTo(page, selector, { back = false, max = 400 } = {}) {
  for (let i = 0; i < max; i++) {
    await page.keyboard.press(back ? "Shift+Tab" : "Tab");
    if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) return i + 1;
  }
  throw new Error(`${selector} not reached in ${max} ${back ? "Shift+Tab" : "Tab"} presses; last: ${JSON.stringify(await focused(page))}`);
}

test("one Tab pass: top bar, controls, results in that order, every stop with a focus ring", async () => {
  const page = await fastPage("");
  await waitDone(page);
  const stops = [];
  for (let i = 0; i < 600; i++) {
    await page.keyboard.press("Tab");
    const f = await focused(page);
    if (!f) break; // past the last control: back to the document
    if (stops.length && stops[0].what === f.what && i > 5) break;
    stops.push(f);
  }
  assert.ok(stops.length > 60, `${stops.length} stops`);
  const regions = stops.map((s) => s.region);
  assert.ok(regions.every((r) => r >= 0), `every stop is in the top bar, the controls or the results: ${stops.filter((s) => s.region < 0).map((s) => s.what)}`);
  for (let i = 1; i < regions.length; i++) {
    assert.ok(regions[i] >= regions[i - 1], `focus went back from region ${regions[i - 1]} to ${regions[i]} at ${stops[i].what}`);
  }
  assert.deepEqual([...new Set(regions)], [0, 1, 2], "the pass visits the top bar, the controls and the results");
  const noRing = stops.filter((s) => !s.ring || !s.visible);
  assert.deepEqual(noRing, [], "every stop shows a focus ring");
  // The plots' legend entries are stops too (a trace hidden from the keyboard).
  assert.ok(stops.some((s) => /^th\b/.test(s.what) && /A DCARC e/.test(s.what)), "the error plot's legend entry is reachable");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("keyboard only: open a lesson, play it, reveal its Why, change a gain, hide a trace", async () => {
  const page = await fastPage("?projector=1");
  await waitDone(page);
  // The projector mode puts the controls away; its button brings them back.
  await tabTo(page, "#toggle-controls");
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => !document.body.classList.contains("controls-hidden"));
  await tabTo(page, "[data-testid='lesson-pid-vs-dcarc']");
  await page.keyboard.press("Enter");
  // The lesson waits armed at t = 0 until Play: back up to the transport.
  await page.waitForFunction(() => document.body.dataset.lesson === "pid-vs-dcarc" && document.body.dataset.lessonState === "armed", null, { timeout: LONG * 2 });
  assert.equal(await page.evaluate(() => document.body.dataset.done), "0", "nothing ran yet");
  await tabTo(page, "#play", { back: true });
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => document.body.dataset.lessonClaim === "held" && document.body.dataset.done === "1", null, { timeout: LONG * 2 });
  // The verdict is said through the live region, with this run's figures.
  await page.waitForFunction(() => /Claim held\./.test(document.getElementById("announce").textContent), null, { timeout: LONG });
  const said = await page.getByTestId("announce").textContent();
  assert.match(said, /Run finished at t = \d+\.\d{3} s\. Max \|e\| over the motion: A DCARC [\d.]+ µm, B PID [\d.]+ µm\./, said);
  const fig = await page.getByTestId("metric-A-max_error_m").textContent();
  assert.ok(said.includes(`A DCARC ${fig.trim()} µm`), `the live region quotes the table's ${fig}: ${said}`);
  // In projector mode the Why is folded: the keyboard opens it.
  assert.equal(await page.evaluate(() => document.querySelector(".lesson-why").open), false);
  const judged = await page.evaluate(() => Number(document.body.dataset.run));
  await tabTo(page, ".lesson-why summary");
  await page.keyboard.press("Enter");
  assert.equal(await page.evaluate(() => document.querySelector(".lesson-why").open), true, "Enter opens the Why");
  await page.keyboard.press("Space");
  assert.equal(await page.evaluate(() => document.querySelector(".lesson-why").open), false, "Space folds it again (and does not pause)");
  await page.keyboard.press("Space");
  assert.equal(await page.evaluate(() => document.querySelector(".lesson-why").open), true);
  assert.ok(await page.locator(".lesson-why").evaluate((d) => d.textContent.length > 40), "the explanation is shown");
  assert.equal(await page.evaluate(() => Number(document.body.dataset.run)), judged, "Space on the fold did not replay the run");
  // Change slot A's k1 with the slider's arrow keys.
  const k1 = (await page.evaluate(() => window.arclab.state())).ctrl[0].k1_per_s;
  const before = await page.evaluate(() => Number(document.body.dataset.run));
  await tabTo(page, "[data-testid='gain-A-k1_per_s-range']", { back: true });
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  const k1After = (await page.evaluate(() => window.arclab.state())).ctrl[0].k1_per_s;
  assert.ok(k1After > k1, `k1 went from ${k1} to ${k1After}`);
  assert.equal(await page.getByTestId("gain-A-k1_per_s").inputValue(), String(k1After));
  await waitDone(page, before); // the finished run is replayed with the new gain
  // Hide B's error trace from its legend entry.
  await tabTo(page, "#plot-error .u-legend .u-series:nth-child(3) th");
  await page.keyboard.press("Enter");
  assert.equal(await page.evaluate(() => window.arclab.plot("error").series[2].show), false, "Enter hid the trace");
  assert.equal(await page.evaluate(() => document.activeElement.getAttribute("aria-pressed")), "false");
  assert.match(await page.getByTestId("plot-summary-error").textContent(), /Hidden: B PID e\./);
  await page.keyboard.press("Space");
  assert.equal(await page.evaluate(() => window.arclab.plot("error").series[2].show), true, "Space showed it again");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("keyboard only: an exercise's answer is revealed with Enter", async () => {
  const ex = { v: 1, hide: ["rig"], lock: ["slot-A"], question: "Which slot keeps its error inside 5 µm?", answer: "Slot A (DCARC)." };
  const page = await fastPage(`?x=j.${Buffer.from(JSON.stringify(ex)).toString("base64url")}`);
  await waitDone(page);
  // Slot A is locked (inert) and the rig hidden: a whole Tab pass from the top never lands in
  // them, and does reach slot B's gains and the answer's fold.
  const inside = { A: 0, rig: 0, B: 0 };
  for (let i = 0; i < 400; i++) {
    await page.keyboard.press("Tab");
    const where = await page.evaluate(() => {
      const a = document.activeElement;
      if (!a || a === document.body) return "out";
      return a.closest("#slot-A") ? "A" : a.closest("#rig-panel") ? "rig" : a.closest("#slot-B") ? "B" : "";
    });
    if (where === "out") break;
    if (where) inside[where]++;
  }
  assert.equal(inside.A, 0, "locked slot A");
  assert.equal(inside.rig, 0, "hidden rig");
  assert.ok(inside.B > 10, `slot B's controls reached: ${inside.B}`);
  assert.equal(await page.getByTestId("exercise-answer-text").isVisible(), false);
  await tabTo(page, "[data-testid='exercise-reveal']");
  await page.keyboard.press("Enter");
  assert.equal(await page.getByTestId("exercise-answer-text").isVisible(), true, "the answer is shown");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});
