// Screenshots of a lesson as the class sees it, armed (predicting), running and revealed,
// at 1600x1000 and at a projector's 1280x720 (?projector=1), and of an exercise through
// a lesson with the figures hidden after its run (the verdict held back). `node
// e2e/lesson-shots.mjs [lesson-id]` from tests/; PNGs in tests/artifacts/lesson-ui-*.png.
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { launch } from "./browser.mjs";
import { artifacts, web } from "./helpers.mjs";
import { serve } from "./server.mjs";

const id = process.argv[2] ?? "pid-vs-dcarc";
mkdirSync(artifacts, { recursive: true });
const server = await serve(web);
const browser = await launch();
const state = (page, s) => page.waitForFunction((x) => document.body.dataset.lessonState === x, s, { timeout: 180_000 });

async function shots(w, h, projector) {
  const context = await browser.newContext({ viewport: { width: w, height: h } });
  await context.addInitScript(() => localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "realtime" })));
  const page = await context.newPage();
  await page.goto(`${server.url}?lesson=${id}${projector ? "&projector=1" : ""}`);
  await state(page, "armed");
  await page.waitForTimeout(800);
  const tag = `${w}${projector ? "-proj" : ""}`;
  await page.screenshot({ path: join(artifacts, `lesson-ui-armed-${tag}.png`) });
  await page.locator("body").press("1");
  await page.locator("body").press(" ");
  await page.waitForFunction(() => window.arclab.lengths()[0] > 5000, null, { timeout: 180_000 });
  await page.screenshot({ path: join(artifacts, `lesson-ui-running-${tag}.png`) });
  await page.selectOption("#speed", "max");
  await state(page, "revealed");
  await page.screenshot({ path: join(artifacts, `lesson-ui-revealed-${tag}.png`) });
  await context.close();
}

await shots(1600, 1000, false);
await shots(1280, 720, true);

// An exercise through the lesson with the figures hidden: after the run, no verdict.
const ex = { v: 1, hide: ["figures"], lock: [], question: "Which slot has the smaller error, and why?" };
const context = await browser.newContext({ viewport: { width: 1600, height: 1000 } });
await context.addInitScript(() => localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" })));
const page = await context.newPage();
await page.goto(`${server.url}?lesson=${id}&x=j.${Buffer.from(JSON.stringify(ex)).toString("base64url")}`);
await state(page, "armed");
await page.getByTestId("play").click();
await state(page, "withheld");
await page.screenshot({ path: join(artifacts, "lesson-ui-exercise-withheld-1600.png") });
await browser.close();
await server.close();
console.log("lesson-ui-*.png in", artifacts);
