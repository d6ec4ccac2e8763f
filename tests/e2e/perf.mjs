// Benchmark of the page (not a test): run with `cd tests && node e2e/perf.mjs` after
// `bash scripts/build-web.sh`. Prints
//   - frames per second while both slots run paper-high-speed "as fast as possible"
//     (rAF frames from the first sample to the end, the first run after the page loads),
//     and time from navigation to the first drawn trace and to the end of the run
//     (median of a few page loads);
//   - frames per second when the finished run's full-length traces are decimated and
//     redrawn in every frame (both slots, all plots);
//   - frames per second near the end of a long run (a ~20 s custom trapezoid, about
//     100 000 samples per slot), where every redraw decimates the longest traces,
//     at "as fast as possible" and at 10x real time;
//   - the size of what the page ships, raw and gzip.
import { readdirSync, readFileSync, statSync } from "node:fs";
import { dirname, join, relative } from "node:path";
import { fileURLToPath } from "node:url";
import { gzipSync } from "node:zlib";
import { serve } from "./server.mjs";
import { launch } from "./browser.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const web = join(here, "../../web");
const REPEATS = Number(process.env.REPEATS ?? 3);
const TIMEOUT = 180_000;

// Records every animation frame with the samples run so far, from page start.
const PROBE = () => {
  window.__probe = [];
  const loop = (t) => {
    const lengths = window.arclab?.lengths?.() ?? [0, 0];
    window.__probe.push([t, lengths[0], lengths[1]]);
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
};

function fps(frames) {
  if (frames.length < 2) return { frames: frames.length, ms: 0, fps: NaN, worst: NaN };
  const ms = frames.at(-1)[0] - frames[0][0];
  let worst = 0;
  for (let i = 1; i < frames.length; i++) worst = Math.max(worst, frames[i][0] - frames[i - 1][0]);
  return { frames: frames.length - 1, ms, fps: ((frames.length - 1) / ms) * 1000, worst };
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

// Frames per second while every plot of both slots is decimated afresh and redrawn each
// frame from the full-length record (the cost of a frame of a finished run, or of zoom
// and pan), over `ms` of wall time in the warm page.
async function fullRedraws(page, ms) {
  return page.evaluate(
    (ms) =>
      new Promise((done) => {
        const frames = [];
        const loop = (t) => {
          frames.push(t);
          if (t - frames[0] >= ms) {
            let worst = 0;
            for (let i = 1; i < frames.length; i++) worst = Math.max(worst, frames[i] - frames[i - 1]);
            done({ frames: frames.length - 1, ms: t - frames[0], worst });
            return;
          }
          window.arclab.redrawFromScratch();
          requestAnimationFrame(loop);
        };
        requestAnimationFrame(loop);
      }),
    ms,
  );
}

async function runPage(browser, url, redrawMs = 0) {
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  await context.addInitScript(PROBE);
  const page = await context.newPage();
  const errors = [];
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.done === "1", null, { timeout: TIMEOUT });
  await page.waitForTimeout(100);
  const result = await page.evaluate(() => {
    const nav = performance.getEntriesByType("navigation")[0];
    const mark = (name) => performance.getEntriesByName(name)[0]?.startTime ?? NaN;
    return {
      probe: window.__probe,
      firstTrace: Number(document.body.dataset.firstTraceMs),
      wasmReady: mark("arclab:wasm-ready"),
      built: mark("arclab:page-built"),
      stats: window.arclab.frameStats(),
      total: window.arclab.configs().map((c) => c && c.trajectory),
      lengths: window.arclab.lengths(),
      domReady: nav ? nav.domContentLoadedEventEnd : NaN,
    };
  });
  result.redraw = redrawMs ? await fullRedraws(page, redrawMs) : null;
  await context.close();
  if (errors.length) throw new Error(`console errors: ${errors.join("; ")}`);
  return result;
}

// Frames from the first sample to the first frame where both slots are complete.
function runFrames(probe, total, fromFraction = 0) {
  const start = probe.findIndex((f) => f[1] > fromFraction * total || f[2] > fromFraction * total);
  const end = probe.findIndex((f) => f[1] >= total && f[2] >= total);
  return probe.slice(Math.max(0, start), end < 0 ? probe.length : end + 1);
}

// A link state with a custom trapezoid of about 20 s and the given speed, made by the
// page's own encoder (so the benchmark runs exactly what a shared link would).
async function longRunUrl(browser, base, speed) {
  const page = await browser.newPage();
  await page.goto(base);
  await page.waitForFunction(() => window.arclab !== undefined, null, { timeout: TIMEOUT });
  const hash = await page.evaluate(async (sp) => {
    const m = await import("./js/state.js");
    const s = window.arclab.state();
    s.traj = "custom-trapezoid";
    s.trajectory = { type: "trapezoid", start_m: -0.2, distance_m: 0.4, vmax_mps: 0.5, amax_mps2: 5, dwell_s: 0.5, cycles: 7 };
    s.speed = sp;
    return m.encodeState(s);
  }, speed);
  await page.close();
  return `${base}#s=${hash}`;
}

async function highSpeedUrl(browser, base) {
  const page = await browser.newPage();
  await page.goto(base);
  await page.waitForFunction(() => window.arclab !== undefined, null, { timeout: TIMEOUT });
  const hash = await page.evaluate(async () => {
    const m = await import("./js/state.js");
    const s = window.arclab.state();
    s.speed = "max";
    return m.encodeState(s);
  });
  await page.close();
  return `${base}#s=${hash}`;
}

function sizes() {
  const groups = [
    ["wasm (pkg/*.wasm)", "pkg", (f) => f.endsWith(".wasm")],
    ["wasm glue (pkg/*.js)", "pkg", (f) => f.endsWith(".js")],
    ["page JS (main.js, js/*.js)", ".", (f) => f === "main.js" || /^js\/[^/]+\.js$/.test(f)],
    ["model page JS (js/model/*.js)", ".", (f) => /^js\/model\/[^/]+\.js$/.test(f)],
    ["uPlot (vendor/*)", "vendor", () => true],
    ["HTML + CSS", ".", (f) => /^(index|model)\.html$|^(style|model)\.css$/.test(f)],
  ];
  const list = (dir) =>
    readdirSync(join(web, dir), { recursive: true })
      .map((f) => join(dir, String(f)))
      .filter((f) => statSync(join(web, f)).isFile())
      .map((f) => relative(".", f).replace(/\\/g, "/"));
  const rows = [];
  let raw = 0;
  let gz = 0;
  for (const [label, dir, keep] of groups) {
    let r = 0;
    let g = 0;
    for (const f of list(dir).filter(keep)) {
      const bytes = readFileSync(join(web, f));
      r += bytes.length;
      g += gzipSync(bytes, { level: 9 }).length;
    }
    rows.push([label, r, g]);
    raw += r;
    gz += g;
  }
  rows.push(["total", raw, gz]);
  return rows;
}

const kb = (n) => `${(n / 1024).toFixed(1)} KiB`;
const f1 = (x) => (Number.isFinite(x) ? x.toFixed(1) : "–");

function table(title, header, rows) {
  const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => String(r[i]).length)));
  const line = (r) => r.map((c, i) => (i === 0 ? String(c).padEnd(widths[i]) : String(c).padStart(widths[i]))).join("  ");
  console.log(`\n${title}`);
  console.log(line(header));
  console.log(widths.map((w) => "-".repeat(w)).join("  "));
  for (const r of rows) console.log(line(r));
}

const server = await serve(web);
const browser = await launch();
try {
  const high = await highSpeedUrl(browser, server.url);
  const runs = [];
  for (let i = 0; i < REPEATS; i++) runs.push(await runPage(browser, high, 3000));
  const total = runs[0].lengths[0];
  const stats = runs.map((r) => ({
    ...fps(runFrames(r.probe, total)),
    first: r.firstTrace,
    wasm: r.wasmReady,
    built: r.built,
    done: runFrames(r.probe, total).at(-1)[0],
    perFrame: r.stats,
  }));
  const longRows = [];
  for (const speed of ["max", "10x"]) {
    const r = await runPage(browser, await longRunUrl(browser, server.url, speed));
    const n = r.lengths[0];
    const all = fps(runFrames(r.probe, n));
    const tail = fps(runFrames(r.probe, n, 0.75));
    const st = r.stats;
    longRows.push([
      `20 s trapezoid, ${speed === "max" ? "as fast as possible" : "10x real time"}`,
      n,
      all.frames,
      f1(all.fps),
      f1(tail.fps),
      f1(tail.worst),
      f1(st.advanceMs / st.frames),
      f1(st.drawMs / st.frames),
    ]);
  }

  table(
    `Paper-high-speed, both slots, as fast as possible (${total} samples per slot; median of ${REPEATS} loads)`,
    ["figure", "value"],
    [
      ["navigation -> wasm compiled and started", `${f1(median(stats.map((s) => s.wasm)))} ms`],
      ["navigation -> page built (controls, plots)", `${f1(median(stats.map((s) => s.built)))} ms`],
      ["navigation -> first drawn trace", `${f1(median(stats.map((s) => s.first)))} ms`],
      ["navigation -> both slots finished", `${f1(median(stats.map((s) => s.done)))} ms`],
      ["animation frames during the run", median(stats.map((s) => s.frames))],
      ["frames per second during the run", f1(median(stats.map((s) => s.fps)))],
      ["longest frame during the run", `${f1(median(stats.map((s) => s.worst)))} ms`],
      ["per frame: lab.advance (adaptive budget)", `${f1(median(stats.map((s) => s.perFrame.advanceMs / s.perFrame.frames)))} ms`],
      ["per frame: decimate + setData + figures", `${f1(median(stats.map((s) => s.perFrame.drawMs / s.perFrame.frames)))} ms`],
    ],
  );
  // Full-length traces redrawn every frame in the warm page, pooled over the loads.
  const rd = runs.map((r) => r.redraw);
  const frames = rd.reduce((a, w) => a + w.frames, 0);
  const ms = rd.reduce((a, w) => a + w.ms, 0);
  table(
    `Paper-high-speed finished, full-length traces of both slots decimated afresh and redrawn every frame (${rd.length} x 3 s)`,
    ["figure", "value"],
    [
      ["animation frames", frames],
      ["frames per second", f1((frames / ms) * 1000)],
      ["longest frame", `${f1(Math.max(...rd.map((w) => w.worst)))} ms`],
    ],
  );
  table("Long run (frames per second over the whole run and over its last quarter)", ["run", "samples/slot", "frames", "fps", "fps last 25 %", "worst frame ms (last 25 %)", "advance ms/frame", "redraw ms/frame"], longRows);
  table("Shipped files", ["what", "raw", "gzip -9"], sizes().map(([l, r, g]) => [l, kb(r), kb(g)]));
} finally {
  await browser.close();
  await server.close();
}
