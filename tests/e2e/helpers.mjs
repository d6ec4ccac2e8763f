// Shared set-up of the page tests: one static server for web/ and one headless Chromium
// per test file, pages that record console errors, and waits on the page's hooks
// (body[data-done], body[data-run], window.arclab).
import { before, after } from "node:test";
import { mkdirSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { serve } from "./server.mjs";
import { launch } from "./browser.mjs";

const here = dirname(fileURLToPath(import.meta.url));
export const web = join(here, "../../web");
export const artifacts = join(here, "../artifacts");

// A 2-core CI machine runs the wasm, uPlot and Chromium's compositor at once.
export const LONG = 90_000;

export function setup() {
  const ctx = { server: null, browser: null, url: "" };
  before(async () => {
    ctx.server = await serve(web);
    ctx.browser = await launch();
    ctx.url = ctx.server.url;
    mkdirSync(artifacts, { recursive: true });
  });
  after(async () => {
    await ctx.browser?.close();
    await ctx.server?.close();
  });
  return ctx;
}

// A fresh page (own context: no localStorage shared with other tests) whose console
// errors and uncaught exceptions land in `page.problems`.
export async function open(ctx, path = "", { viewport = { width: 1400, height: 1000 }, context } = {}) {
  const c = context ?? (await ctx.browser.newContext({ viewport, acceptDownloads: true }));
  const page = await c.newPage();
  page.problems = [];
  page.on("console", (m) => m.type() === "error" && page.problems.push(m.text()));
  page.on("pageerror", (e) => page.problems.push(String(e)));
  await page.goto(ctx.url + path);
  return page;
}

// As `open`, with the run speed set to "as fast as possible" unless the session already
// holds one (a fresh context: the page's saved session starts with it).
export async function openFast(ctx, path = "", viewport = { width: 1400, height: 1000 }) {
  const context = await ctx.browser.newContext({ viewport });
  await context.addInitScript(() => {
    if (!localStorage.getItem("arclab.session.v1")) localStorage.setItem("arclab.session.v1", JSON.stringify({ v: 1, speed: "max" }));
  });
  return open(ctx, path, { context });
}

export async function waitDone(page, afterRun = 0) {
  await page.waitForFunction(
    (n) => document.body.dataset.done === "1" && Number(document.body.dataset.run ?? 0) > n,
    afterRun,
    { timeout: LONG },
  );
}

export const runId = (page) => page.evaluate(() => Number(document.body.dataset.run ?? 0));

// The figures table as {A: {key: text}, B: {...}, paper: {...}} (and C: {...} with slot C on).
export function figures(page) {
  return page.$$eval("[data-testid^='metric-']", (cells) => {
    const out = { A: {}, B: {}, paper: {} };
    for (const c of cells) {
      const [, slot, key] = c.dataset.testid.match(/^metric-(A|B|C|paper)-(.*)$/);
      out[slot] ??= {};
      out[slot][key] = c.textContent;
    }
    return out;
  });
}

// Types into a parameter's number field and commits it like a person (Enter).
export async function typeValue(page, testid, text) {
  const input = page.getByTestId(testid);
  await input.fill(text);
  await input.press("Enter");
}

export const messages = (page) => page.$$eval("#messages .message", (els) => els.map((e) => e.textContent));

// A lesson opens armed (body[data-lesson-state="armed"], nothing run yet): press Play
// and wait for its verdict.
export async function playLesson(page, id) {
  await page.waitForFunction((lid) => document.body.dataset.lessonState === "armed" && (!lid || document.body.dataset.lesson === lid), id, { timeout: LONG * 2 });
  await page.getByTestId("play").click();
  await page.waitForFunction(() => document.body.dataset.lessonClaim || document.body.dataset.lessonState === "withheld", null, { timeout: LONG * 2 });
}
