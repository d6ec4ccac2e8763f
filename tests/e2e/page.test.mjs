// The built page, served statically, runs a paper preset through wasm and fills the
// figures table, with no console errors; a bad configuration shows its message.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { serve } from "./server.mjs";
import { launch } from "./browser.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const web = join(here, "../../web");
const artifacts = join(here, "../artifacts");
let server, browser;

before(async () => {
  server = await serve(web);
  browser = await launch();
  mkdirSync(artifacts, { recursive: true });
});

after(async () => {
  await browser?.close();
  await server?.close();
});

test("default run draws and fills the figures table without console errors", async () => {
  const page = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  const problems = [];
  page.on("console", (m) => m.type() === "error" && problems.push(m.text()));
  page.on("pageerror", (e) => problems.push(String(e)));
  await page.goto(server.url);
  await page.waitForSelector("body[data-done='1']", { timeout: 60_000 });
  const cells = await page.$$eval("#metrics tbody tr", (rows) =>
    rows.map((r) => [...r.querySelectorAll("td")].map((td) => td.textContent)),
  );
  assert.equal(cells.length, 4);
  const maxUm = Number(cells[0][1]);
  assert.ok(maxUm > 0 && maxUm < 20, `max |e| ${cells[0][1]} um`);
  assert.equal(cells[0][2], "20.000", "the paper's figure is printed beside ours");
  const inked = await page.$eval("#plot", (c) => {
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i + 2] > 150 && d[i] < 60) n++;
    return n;
  });
  assert.ok(inked > 500, `error trace drawn (${inked} blue pixels)`);
  await page.screenshot({ path: join(artifacts, "page.png"), fullPage: true });
  assert.deepEqual(problems, []);
  await page.close();
});

test("an invalid configuration raises an error naming the field", async () => {
  const page = await browser.newPage();
  await page.goto(server.url);
  await page.waitForSelector("body[data-done='1']", { timeout: 60_000 });
  const message = await page.evaluate(async () => {
    const m = await import("./pkg/arclab.js");
    const cfg = JSON.parse(m.defaultConfigJson("paper-high-speed", "pid"));
    cfg.sensor.sample_rate_hz = -1;
    try {
      new m.Lab(JSON.stringify(cfg));
      return "accepted";
    } catch (e) {
      return e.message;
    }
  });
  assert.match(message, /sensor\.sample_rate_hz/);
  await page.close();
});
