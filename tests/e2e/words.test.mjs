// Words a class reads: every lesson's text on the lab page, armed and after its run
// (the card, the claim, the Why and its counterfactual, the figures' note, the
// estimates' convergence line, the stage's caption), holds no code name ("m^",
// "Gamma_", "z^", "Af^", "_hat") and no number in exponent form ("3.49e9", "e+0"):
// symbols are typeset (m̂, Γ₄, ẑ, D̂₀, σ₁, kₛ) and numbers have sensible digits and units;
// and the same of every text the model page shows (below).
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, open, openFast, playLesson, setup } from "./helpers.mjs";
import { assertNoCodeNames } from "./words.mjs";

const ctx = setup();

test("every lesson's text on the lab page, armed and judged, has its symbols typeset and no exponent", async () => {
  const page = await openFast(ctx, "", { width: 1400, height: 1000 });
  await page.waitForFunction(() => window.arclab?.lessons, null, { timeout: LONG });
  const ids = await page.evaluate(() => window.arclab.lessons());
  await page.context().close();
  assert.ok(ids.length >= 11, `${ids.length} lessons`);
  for (const id of ids) {
    const p = await openFast(ctx, `?lesson=${id}`, { width: 1400, height: 1000 });
    await p.waitForFunction(() => document.body.dataset.lessonState === "armed", null, { timeout: LONG * 2 });
    assertNoCodeNames(`${id} armed`, await p.getByTestId("lesson-card").innerText());
    await playLesson(p, id);
    await p.locator(".lesson-why summary").click();
    await p.getByTestId("lesson-counterfactual").waitFor({ timeout: LONG * 2 });
    const texts = await p.evaluate(() =>
      ["lesson-card", "metrics-note", "convergence", "stage-caption"].map((k) => {
        const node = document.querySelector(`[data-testid='${k}']`) ?? document.getElementById(k);
        return [k, node ? /** @type {HTMLElement} */ (node).innerText + " " + [...node.querySelectorAll("[title]")].map((n) => n.getAttribute("title")).join(" ") : ""];
      }),
    );
    for (const [k, text] of texts) assertNoCodeNames(`${id}, ${k}`, text);
    // The plots' legends at the cursor and the stage's label at that instant.
    const box = await p.locator("#plot-error .u-over").boundingBox();
    await p.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2);
    const readings = await p.evaluate(() => [...document.querySelectorAll(".u-legend")].map((n) => n.textContent).join(" | ") + " | " + (document.querySelector(".stage canvas")?.getAttribute("aria-label") ?? ""));
    assertNoCodeNames(`${id}, the legends and the stage at the cursor`, readings);
    assert.deepEqual(p.problems, [], id);
    await p.context().close();
  }
});

// The model page's words: for every mystery rig of the teacher's picker, analysed and
// with its verdict added, every text the page shows (the record, the verdict, the
// candidates and where each was searched, the parameters, the floor line, the ladder,
// the closed loop, the charts' titles and legends, and the titles under the pointer);
// the presliding step experiment's panel; and the lesson box of the page's lesson.
const ready = (page, n) =>
  page.waitForFunction((k) => Number(document.body.dataset.ready) >= k && document.body.dataset.busy === "0", n, { timeout: LONG });
const shown = (page) =>
  page.evaluate(() => {
    const main = /** @type {HTMLElement} */ (document.querySelector("main") ?? document.body);
    const titles = [...main.querySelectorAll("[title]")].filter((n) => !n.closest("[hidden]")).map((n) => n.getAttribute("title"));
    return main.innerText + "\n" + titles.join("\n");
  });

test("the model page's text, for every mystery with its verdict added and for the step experiment, has its symbols typeset and no exponent", async () => {
  const page = await open(ctx, "model.html", { viewport: { width: 1500, height: 1000 } });
  await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: LONG });
  const rigs = await page.$$eval("[data-testid='mystery'] option", (os) => os.map((o) => o.value).filter((v) => v !== "drawn"));
  assert.ok(rigs.length >= 4, `${rigs.length} mysteries`);
  let n = 0;
  for (const rig of rigs) {
    await page.selectOption("[data-testid='mystery']", rig);
    await page.click("[data-testid='mystery-load']");
    await ready(page, ++n);
    assertNoCodeNames(`${rig}, analysed`, await shown(page));
    const verdict = await page.textContent("[data-testid='verdict-name']");
    if (verdict && (await page.getByTestId(`add-${verdict}`).count()) > 0) {
      await page.click(`[data-testid='add-${verdict}']`);
      await ready(page, ++n);
      assertNoCodeNames(`${rig} + ${verdict}`, await shown(page));
    }
  }
  // The presliding step experiment, on a rig with bristles.
  await page.selectOption("[data-testid='mystery']", "springy-start");
  await page.selectOption("[data-testid='experiment']", "steps");
  await page.click("[data-testid='mystery-load']");
  await ready(page, ++n);
  assert.ok(await page.isVisible("#steps-panel"), "the step experiment's panel");
  assertNoCodeNames("springy-start, steps", await shown(page));
  assert.deepEqual(page.problems, [], "no console errors");
  await page.context().close();

  const lesson = await open(ctx, "model.html?lesson=mystery-found", { viewport: { width: 1500, height: 1000 } });
  await ready(lesson, 1);
  assertNoCodeNames("the model page's lesson, pending", await shown(lesson));
  const verdict = await lesson.textContent("[data-testid='verdict-name']");
  await lesson.click(`[data-testid='add-${verdict}']`);
  await lesson.waitForFunction(() => document.body.dataset.lessonClaim, null, { timeout: LONG });
  assertNoCodeNames("the model page's lesson, judged", await shown(lesson));
  assert.deepEqual(lesson.problems, [], "no console errors");
  await lesson.context().close();
});

test("the check finds each code name and exponent it is for", () => {
  for (const bad of [
    "m^ climbs", "Af^ Sf(yd')", "z^ follows z", "Gamma_4", "z_hat", "τ 3.49e9 s", "1e+05 V", "-2.776e-11 µm",
    "D0 [V]", "D0_hat", "D^0", "the D̂0 integral", "sigma0 = 3e6", "Fc/sigma1", "alpha1", "σ1 damping", "α0 + α1",
    "Γ4", "k1 400 1/s", "ks 600 V s/m", "ks = ks1 + ks2", "us2 = −ks2 p", "exp(−|v/vs|)", "vd = vs / 4",
  ]) {
    assert.throws(() => assertNoCodeNames("sample", bad), /sample/, bad);
  }
  assertNoCodeNames("typeset", "m̂ climbs; Âf Sf(ẏd); ẑ follows z; Γ₄; τ 0.3 s; e = -0.1913 µm; the encoder");
  assertNoCodeNames("typeset", "D̂₀ [V]; σ₀ = 3.1 MV/m; Fc/σ₁; α₀ + α₁ exp(−|v/vₛ|); k₁ 400 1/s, kₛ = kₛ₁ + kₛ₂; uₛ₂ = −kₛ₂ p; PID vs DCARC; residual vs input; the ks1_v_s_per_m key");
});
