// Every lesson at a projector's 1280x720 (?lesson=ID&projector=1), armed and after its run,
// with the boxes of its claim, error plot, figures and Look-at plots printed: `node
// e2e/projector-shots.mjs [lesson-id ...]` from tests/; PNGs in
// tests/artifacts/projector-<id>-{armed,revealed}.png, and the model page's projector mode
// in projector-model.png. The lesson list comes from the page (window.arclab.lessons()).
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { launch } from "./browser.mjs";
import { artifacts, web } from "./helpers.mjs";
import { serve } from "./server.mjs";
import { firstScreen, VIEW } from "./projector-boxes.mjs";

mkdirSync(artifacts, { recursive: true });
const server = await serve(web);
const browser = await launch();
const context = await browser.newContext({ viewport: VIEW });
await context.addInitScript(() => localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" })));
let ids = process.argv.slice(2);
if (!ids.length) {
  const page = await context.newPage();
  await page.goto(server.url);
  await page.waitForFunction(() => window.arclab?.lessons, null, { timeout: 90_000 });
  ids = await page.evaluate(() => window.arclab.lessons());
  await page.close();
}
for (const id of ids) {
  const page = await context.newPage();
  await page.goto(`${server.url}?lesson=${id}&projector=1`);
  await page.waitForFunction(() => document.body.dataset.lessonState === "armed", null, { timeout: 180_000 });
  await page.waitForTimeout(300);
  await page.screenshot({ path: join(artifacts, `projector-${id}-armed.png`) });
  await page.getByTestId("play").click();
  await page.waitForFunction(() => document.body.dataset.lessonState === "revealed" && document.body.dataset.done === "1", null, { timeout: 180_000 });
  await page.waitForTimeout(300);
  const m = await firstScreen(page);
  console.log(id, JSON.stringify(m));
  await page.screenshot({ path: join(artifacts, `projector-${id}-revealed.png`) });
  await page.close();
}
const page = await context.newPage();
await page.goto(`${server.url}model.html?projector=1`);
await page.waitForTimeout(1500);
await page.screenshot({ path: join(artifacts, "projector-model.png") });
await browser.close();
await server.close();
console.log("projector-*.png in", artifacts);
