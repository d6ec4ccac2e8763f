// Screenshots of the class tools (issue 10), as a lecture would see them at a
// projector's 1280x720 and at 1600x1000: the figures over a zoomed window with the A/B
// ratio and the paper's bound marked, the projector mode, the per-controller gains,
// the exercise link, the stage drawing. `node e2e/class-shots.mjs` from tests/; PNGs in
// tests/artifacts/class-*.png.
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { launch } from "./browser.mjs";
import { artifacts, web } from "./helpers.mjs";
import { serve } from "./server.mjs";

const done = (page, n) =>
  page.waitForFunction((k) => document.body.dataset.done === "1" && Number(document.body.dataset.run) > k, n, { timeout: 180_000 });
const run = (page) => page.evaluate(() => Number(document.body.dataset.run ?? 0));
const only = process.argv[2] ?? "";

mkdirSync(artifacts, { recursive: true });
const server = await serve(web);
const browser = await launch();
const fast = async (w, h, path = "") => {
  const context = await browser.newContext({ viewport: { width: w, height: h } });
  await context.addInitScript(() => {
    if (!localStorage.getItem("arclab.session.v1")) localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" }));
  });
  const page = await context.newPage();
  await page.goto(server.url + path);
  return page;
};
const shot = (page, name) => page.screenshot({ path: join(artifacts, `class-${name}.png`) });

for (const [w, h] of [
  [1280, 720],
  [1600, 1000],
]) {
  if (!only || only === "figures") {
    const page = await fast(w, h);
    await done(page, 0);
    await page.evaluate(() => window.arclab.setView(1.0, 1.6));
    await page.waitForTimeout(300);
    await page.locator("#figures").scrollIntoViewIfNeeded();
    await shot(page, `figures-window-${w}`);
    const n = await run(page);
    await page.selectOption("#trajectory", "paper-low-speed-2");
    await done(page, n);
    await page.locator("#figures").scrollIntoViewIfNeeded();
    await shot(page, `figures-miss-${w}`);
    await page.context().close();
  }
  if (!only || only === "projector") {
    const page = await fast(w, h, "?projector=1");
    await done(page, 0);
    await page.evaluate(() => window.scrollTo(0, 0));
    await shot(page, `projector-${w}`);
    await page.locator("#plot-estimate-0").scrollIntoViewIfNeeded();
    await shot(page, `projector-estimates-${w}`);
    await page.context().close();
  }
  if (!only || only === "exercise") {
    const page = await fast(w, h);
    await done(page, 0);
    const n = await run(page);
    await page.getByTestId("fx-payload").check();
    await done(page, n);
    await page.getByTestId("exercise-builder").click();
    await page.getByTestId("exercise-hide-rig").check();
    await page.getByTestId("exercise-lock-slot-A").check();
    await page.getByTestId("exercise-question").fill("Something changes on the rig during the run. What, and when?");
    await page.getByTestId("exercise-answer").fill("The moving mass doubles at t = 1 s.");
    await page.getByTestId("exercise-make").click();
    await page.locator("#exercise-panel").scrollIntoViewIfNeeded();
    await shot(page, `exercise-builder-${w}`);
    const url = await page.getByTestId("exercise-url").inputValue();
    const student = await fast(w, h, url.slice(server.url.length));
    await done(student, 0);
    await student.getByTestId("exercise-reveal").click();
    await student.evaluate(() => window.scrollTo(0, 0));
    await shot(student, `exercise-student-${w}`);
    await student.context().close();
    await page.context().close();
  }
  if (!only || only === "slots") {
    const page = await fast(w, h);
    await done(page, 0);
    await page.selectOption("[data-testid=ctrl-B]", "ac");
    await page.waitForTimeout(500);
    await page.locator("#slot-B").scrollIntoViewIfNeeded();
    await shot(page, `slot-ac-${w}`);
    await page.context().close();
  }
}
await browser.close();
await server.close();
console.log(`screenshots in ${artifacts}`);
