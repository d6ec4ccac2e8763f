// Measures the model page on large files: `node e2e/model-perf.mjs [ROWS...]` (from
// tests/). Writes a measurement of ROWS samples by tiling a mystery rig's run (the CLI
// in target/release), loads it through the file input and reports the worker's parse
// time, the analysis time (fit + diagnose + views) and whether the page stayed
// responsive (the longest main-thread frame gap while the worker worked).
import { spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { serve } from "./server.mjs";
import { launch } from "./browser.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const bin = process.env.ARCLAB_BIN ?? join(here, "../../target/release/arclab");
const tmp = mkdtempSync(join(tmpdir(), "arclab-perf-"));
const base = join(tmp, "base.csv");
const r = spawnSync(bin, ["mystery", "bumpy-road", "--out", base], { encoding: "utf8" });
if (r.status !== 0) throw new Error(`${bin} mystery failed: ${r.stderr}`);
const rows = readFileSync(base, "utf8").split("\n").filter((l) => l && !l.startsWith("#")).slice(1).map((l) => l.split(","));
const dt = Number(rows[1][0]) - Number(rows[0][0]);

function tiled(n) {
  const out = ["t,u,x,yd"];
  for (let k = 0; k < n; k++) {
    const [, u, x, yd] = rows[k % rows.length];
    out.push(`${(k * dt).toExponential(12)},${u},${x},${yd}`);
  }
  return out.join("\n") + "\n";
}

const server = await serve(join(here, "../../web"));
const browser = await launch();
for (const n of (process.argv.slice(2).length ? process.argv.slice(2) : ["100000", "1000000"]).map(Number)) {
  const file = join(tmp, `m${n}.csv`);
  writeFileSync(file, tiled(n));
  const page = await browser.newPage({ viewport: { width: 1500, height: 1000 } });
  await page.goto(server.url + "model.html");
  await page.waitForFunction(() => document.body.dataset.started === "1");
  await page.evaluate(() => {
    window.maxGap = 0;
    let last = performance.now();
    const tick = (t) => {
      window.maxGap = Math.max(window.maxGap, t - last);
      last = t;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const t0 = Date.now();
  await page.setInputFiles("[data-testid='csv-file']", file);
  await page.waitForFunction(() => document.body.dataset.ready === "1" || document.querySelector("[data-testid=error]"), null, { timeout: 600_000 });
  const m = await page.evaluate(() => ({ load_ms: Number(document.body.dataset.loadMs), analyse_ms: Number(document.body.dataset.analyseMs), max_frame_gap_ms: window.maxGap, error: document.querySelector("[data-testid=error]")?.textContent }));
  console.log(JSON.stringify({ rows: n, mb: Math.round(readFileSync(file).length / 1e5) / 10, total_ms: Date.now() - t0, ...m }));
  await page.close();
}
await browser.close();
await server.close();
