// Words a class reads: every lesson's text on the lab page, armed and after its run
// (the card, the claim, the Why and its counterfactual, the figures' note, the
// estimates' convergence line, the stage's caption), holds no code name ("m^",
// "Gamma_", "z^", "Af^", "_hat") and no number in exponent form ("3.49e9", "e+0"):
// symbols are typeset (m̂, Γ₄, ẑ) and numbers have sensible digits and units.
import { test } from "node:test";
import assert from "node:assert/strict";
import { LONG, playLesson, setup, openFast } from "./helpers.mjs";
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

test("the check finds each code name and exponent it is for", () => {
  for (const bad of ["m^ climbs", "Af^ Sf(yd')", "z^ follows z", "Gamma_4", "z_hat", "τ 3.49e9 s", "1e+05 V", "-2.776e-11 µm"]) {
    assert.throws(() => assertNoCodeNames("sample", bad), /sample/, bad);
  }
  assertNoCodeNames("typeset", "m̂ climbs; Âf Sf(ẏd); ẑ follows z; Γ₄; τ 0.3 s; e = -0.1913 µm; the encoder");
});
