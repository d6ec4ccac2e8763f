// Screenshots of what issue 8 added, as a lecture would see them, at a projector's
// 1600x1000 and a laptop's 1280x720: the amplifier warning and the saturation marks
// (payload x2), each estimate's convergence (excitation preset), PID's rule beside its
// gains. `node e2e/shots.mjs` from tests/; PNGs in tests/artifacts/.
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { launch } from "./browser.mjs";
import { artifacts, web } from "./helpers.mjs";
import { serve } from "./server.mjs";

const done = (page, n) =>
  page.waitForFunction((k) => document.body.dataset.done === "1" && Number(document.body.dataset.run) > k, n, {
    timeout: 180_000,
  });
const run = (page) => page.evaluate(() => Number(document.body.dataset.run ?? 0));

mkdirSync(artifacts, { recursive: true });
const server = await serve(web);
const browser = await launch();
for (const [w, h] of [
  [1600, 1000],
  [1280, 720],
]) {
  const page = await browser.newPage({ viewport: { width: w, height: h } });
  await page.goto(server.url);
  await done(page, 0);
  await page.selectOption("#speed", "max");
  let n = await run(page);
  await page.getByTestId("fx-payload").check();
  await done(page, n);
  n = await run(page);
  await page.getByTestId("fx-payload-mass_ratio").fill("2");
  await page.getByTestId("fx-payload-mass_ratio").press("Enter");
  await done(page, n);
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: join(artifacts, `honest-x2-top-${w}.png`) });
  await page.locator("#plot-control").scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(artifacts, `honest-x2-control-${w}.png`) });
  await page.locator("#figures").scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(artifacts, `honest-x2-figures-${w}.png`) });
  await page.locator("#slot-B").scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(artifacts, `honest-pid-rule-${w}.png`) });
  n = await run(page);
  await page.selectOption("#trajectory", "excitation");
  await done(page, n);
  await page.locator("#plot-estimate").scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(artifacts, `honest-excitation-${w}.png`) });
  await page.close();
}
await browser.close();
await server.close();
console.log(`screenshots in ${artifacts}`);
