// Screenshots for issue 20 (accessibility), to look at: the lab after its default run at a
// projector's 1600x1000 and a laptop's 1280x720, in colour and in greyscale (CSS
// grayscale(1) on html: what a washed-out projector or a student who tells red from green
// poorly is left with), the projector mode, and a lesson with ARC + LuGre (three traces
// in the friction plot). The lab has two slots; a third slot's style (plots/series.js,
// SLOT_STYLE.C) is drawn by the page's own plot code on a synthetic three-slot chart.
// `node e2e/a11y-shots.mjs [prefix]` from tests/; PNGs in tests/artifacts/.
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { launch } from "./browser.mjs";
import { artifacts, web } from "./helpers.mjs";
import { serve } from "./server.mjs";

const prefix = process.argv[2] ?? "a11y";
const done = (page, n = 0) =>
  page.waitForFunction((k) => document.body.dataset.done === "1" && Number(document.body.dataset.run) > k, n, { timeout: 180_000 });
const grey = (page, on) => page.evaluate((g) => (document.documentElement.style.filter = g ? "grayscale(1)" : ""), on);

mkdirSync(artifacts, { recursive: true });
const server = await serve(web);
const browser = await launch();
async function fresh(path, w, h) {
  const context = await browser.newContext({ viewport: { width: w, height: h } });
  await context.addInitScript(() => localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" })));
  const page = await context.newPage();
  await page.goto(server.url + path);
  return page;
}
const shots = [];
async function shot(page, name) {
  const path = join(artifacts, `${prefix}-${name}.png`);
  await page.screenshot({ path });
  shots.push(path);
}

for (const [w, h] of [
  [1600, 1000],
  [1280, 720],
]) {
  const page = await fresh("", w, h);
  await done(page);
  await page.evaluate(() => window.scrollTo(0, 0));
  await shot(page, `lab-${w}`);
  await page.locator("#plot-error").scrollIntoViewIfNeeded();
  await shot(page, `lab-plots-${w}`);
  await page.locator("#plot-control").scrollIntoViewIfNeeded();
  await shot(page, `lab-control-${w}`);
  if (w === 1280) {
    await grey(page, true);
    await page.locator("#plot-error").scrollIntoViewIfNeeded();
    await shot(page, `grey-2slots-error-${w}`);
    await page.locator("#plot-control").scrollIntoViewIfNeeded();
    await shot(page, `grey-2slots-control-${w}`);
    await page.locator("#plot-estimate").scrollIntoViewIfNeeded();
    await shot(page, `grey-2slots-estimate-${w}`);
  }
  await page.context().close();
}

// Projector mode, colour and greyscale.
{
  const page = await fresh("?projector=1", 1280, 720);
  await done(page);
  await page.evaluate(() => window.scrollTo(0, 0));
  await shot(page, "projector-1280");
  await grey(page, true);
  await shot(page, "grey-projector-1280");
  await page.context().close();
}

// ARC + LuGre against DCARC: the friction plot draws z of A and B and A's observer ẑ.
{
  const page = await fresh("?lesson=low-speed-friction", 1280, 720);
  await page.waitForFunction(() => document.body.dataset.lessonClaim, null, { timeout: 180_000 }).catch(() => {});
  await page.locator("#plot-friction").scrollIntoViewIfNeeded().catch(() => {});
  await grey(page, true);
  await shot(page, "grey-lesson-friction-1280");
  await page.context().close();
}

// Three slots' styles, drawn by the page's own code (series.js SLOT_STYLE and the marks of
// plots/marks.js) on a synthetic chart, when the page has them.
{
  const page = await fresh("", 1280, 720);
  await done(page);
  const drawn = await page.evaluate(async () => {
    const series = await import("./js/plots/series.js");
    if (!series.SLOT_STYLE?.C) return false;
    const marks = await import("./js/plots/marks.js");
    const uPlot = (await import("./vendor/uPlot.esm.js")).default;
    const n = 600;
    const xs = Array.from({ length: n }, (_, i) => i / 100);
    const ys = ["A", "B", "C"].map((tag, k) => xs.map((x) => Math.sin(x * 1.3 + k * 0.9) * (3 - k * 0.6) + 0.4 * Math.sin(x * 9 + k)));
    const specs = ["A", "B", "C"].map((tag) => ({ tag, label: `${tag} slot ${tag} e`, ...series.slotStyle(tag) }));
    const host = document.createElement("section");
    host.className = "plot";
    host.id = "three-slot-demo";
    host.style.cssText = "position:fixed;left:0;top:0;z-index:99;background:#fff;width:1280px;height:720px;padding:20px";
    const h = document.createElement("h3");
    h.textContent = "Three slots' styles (synthetic data): A solid + circles, B dashed + triangles, C dotted + squares";
    host.append(h);
    document.body.append(host);
    new uPlot(
      {
        width: 1200,
        height: 560,
        scales: { x: { time: false } },
        padding: [null, marks.labelGutter(specs.map((s) => ({ end: s.tag })), false), null, null],
        series: [{}, ...specs.map((s) => ({ label: s.label, stroke: s.color, width: 2, dash: s.dash.length ? s.dash : undefined }))],
        hooks: { draw: [(u) => marks.drawMarks(u, specs.map((s) => ({ marker: s.marker, end: s.tag, color: s.color })), false)] },
      },
      [xs, ...ys],
      host,
    );
    return true;
  });
  if (drawn) {
    await page.waitForTimeout(200);
    await shot(page, "three-slot-styles-1280");
    await grey(page, true);
    await shot(page, "grey-3slots-styles-1280");
  }
  await page.context().close();
}

await browser.close();
await server.close();
console.log(shots.join("\n"));
