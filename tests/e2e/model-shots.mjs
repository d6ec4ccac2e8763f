// The model page as an engineer checks a model, at 1600x1000: a soft-loop bumpy-road
// record loaded, cogging added, the model saved and checked on a second record of the rig
// (the validation box), cogging added there too (intervals, the simulated closed-loop
// overlay before and after, the search ranges). `node
// e2e/model-shots.mjs` from tests/ (the CLI in target/release, or ARCLAB_BIN); PNGs
// tests/artifacts/model-shot-<n>.png, one per screen from the top.
import { spawnSync } from "node:child_process";
import { mkdirSync, mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { launch } from "./browser.mjs";
import { artifacts, web } from "./helpers.mjs";
import { serve } from "./server.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const bin = process.env.ARCLAB_BIN ?? join(here, "../../target/release/arclab");
const tmp = mkdtempSync(join(tmpdir(), "arclab-shots-"));
const soft = ["--set", "controller=pid", "--set", "controller.kp_v_per_m=1800", "--set", "controller.ki_v_per_m_s=27000", "--set", "controller.kd_v_s_per_m=30"];
const [a, b] = [join(tmp, "a.csv"), join(tmp, "b.csv")];
for (const [seed, out] of [["16", a], ["17", b]]) {
  const r = spawnSync(bin, ["mystery", "bumpy-road", "--seed", seed, ...soft, "--out", out], { encoding: "utf8" });
  if (r.status !== 0) throw new Error(`${bin} mystery failed: ${r.stderr}`);
}
mkdirSync(artifacts, { recursive: true });
const server = await serve(web);
const browser = await launch();
const page = await (await browser.newContext({ viewport: { width: 1600, height: 1000 }, acceptDownloads: true })).newPage();
const ready = (n) =>
  page.waitForFunction((k) => Number(document.body.dataset.ready) >= k && document.body.dataset.busy === "0", n, { timeout: 180_000 });
await page.goto(`${server.url}model.html`);
await page.waitForFunction(() => document.body.dataset.started === "1", null, { timeout: 180_000 });
await page.setInputFiles("[data-testid='csv-file']", a);
await ready(1);
await page.click("[data-testid='add-cogging']");
await ready(2);
const [download] = await Promise.all([page.waitForEvent("download"), page.click("[data-testid='save-model']")]);
const saved = join(tmp, "model.json");
await download.saveAs(saved);
await page.setInputFiles("[data-testid='csv-file']", b);
await ready(3);
await page.click("[data-testid='check-saved']");
await page.waitForSelector("[data-testid='validation']:not([hidden])", { timeout: 180_000 });
// And the ladder on this record: base, then + cogging (the overlays show both).
await page.click("[data-testid='add-cogging']");
await ready(4);
// Open the fitted parameters (their intervals) before shooting.
await page.evaluate(() => document.querySelectorAll("details").forEach((d) => (d.open = true)));
await page.waitForTimeout(300);
const height = await page.evaluate(() => document.documentElement.scrollHeight);
let n = 0;
for (let y = 0; y < height; y += 1000) {
  await page.evaluate((top) => window.scrollTo(0, top), y);
  await page.waitForTimeout(150);
  await page.screenshot({ path: join(artifacts, `model-shot-${n}.png`) });
  n += 1;
}
console.log(`${n} screens of model.html at 1600x1000 in ${artifacts}/model-shot-*.png`);
await browser.close();
server.close();
