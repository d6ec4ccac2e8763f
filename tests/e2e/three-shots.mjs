// Screenshots of three controllers side by side (issue 19, item 6) as a lecture would see
// them: PID, DCARC and ARC-LuGre on the paper's 2 m/s run at 1600x1000, and in projector
// mode at 1280x720 (claim, error plot and figures on the first screen). `node
// e2e/three-shots.mjs` from tests/; PNGs in tests/artifacts/ (or $SHOTS).
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { launch } from "./browser.mjs";
import { artifacts, web } from "./helpers.mjs";
import { serve } from "./server.mjs";

const out = process.env.SHOTS ?? artifacts;
const done = (page, n) =>
  page.waitForFunction((k) => document.body.dataset.done === "1" && Number(document.body.dataset.run) > k, n, { timeout: 180_000 });
const run = (page) => page.evaluate(() => Number(document.body.dataset.run ?? 0));

mkdirSync(out, { recursive: true });
const server = await serve(web);
const browser = await launch();
for (const [w, h, projector] of [
  [1600, 1000, false],
  [1280, 720, true],
]) {
  const context = await browser.newContext({ viewport: { width: w, height: h } });
  await context.addInitScript(() => localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" })));
  const page = await context.newPage();
  await page.goto(server.url);
  await done(page, 0);
  const tag = projector ? "projector" : "desk";
  if (!projector) await page.locator("#slot-C").screenshot({ path: join(out, `three-${tag}-${w}-slotC-off.png`) });
  const n = await run(page);
  await page.getByTestId("three-controllers").click();
  await done(page, n);
  if (projector) {
    const m = await run(page);
    await page.getByTestId("projector").click();
    await page.waitForTimeout(500);
    if ((await run(page)) > m) await done(page, m);
  }
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: join(out, `three-${tag}-${w}-top.png`) });
  await page.screenshot({ path: join(out, `three-${tag}-${w}-full.png`), fullPage: true });
  if (!projector) {
    await page.locator("#figures").scrollIntoViewIfNeeded();
    await page.screenshot({ path: join(out, `three-${tag}-${w}-figures.png`) });
    await page.getByTestId("stage").screenshot({ path: join(out, `three-${tag}-${w}-stage.png`) });
    await page.locator("#plot-control").screenshot({ path: join(out, `three-${tag}-${w}-control.png`) });
    await page.locator("#slot-C").scrollIntoViewIfNeeded();
    await page.screenshot({ path: join(out, `three-${tag}-${w}-slotC.png`) });
  }
  await context.close();
}
await browser.close();
await server.close();
console.log(`screenshots in ${out}`);
