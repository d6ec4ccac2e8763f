// The printable worksheet (worksheet.html) is made from the core's lessons: a section per
// lesson with its setup, its question and its prediction's choices; the student sheet
// holds no claim, no Why and no figure (it does not even run the summary's worker); the
// answer sheet (worksheet.html?sheet=answers, linked from the lab's lessons panel, not
// from the student sheet) shows figures equal to what `arclab lesson --summary --csv`
// prints (to the sheet's printed digits); printed, both sheets lose their controls and
// are black on white. Screenshots (1600x1000) and PDFs land in tests/artifacts/.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync, spawnSync } from "node:child_process";
import { existsSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { LONG, artifacts, open, setup, waitDone, openFast } from "./helpers.mjs";
import { assertNoCodeNames } from "./words.mjs";

const ctx = setup();
const root = join(dirname(fileURLToPath(import.meta.url)), "../..");
const VIEW = { width: 1600, height: 1000 };

function cli() {
  const bin = process.env.ARCLAB_BIN ?? join(process.env.CARGO_TARGET_DIR ?? join(root, "target"), "release", "arclab");
  if (!existsSync(bin)) execFileSync("cargo", ["build", "--release", "--bin", "arclab"], { cwd: root, stdio: "inherit" });
  return bin;
}

// One CSV line into fields (quoted fields may hold commas and doubled quotes).
function fields(line) {
  const out = [];
  let cur = "";
  let quoted = false;
  for (let i = 0; i < line.length; i++) {
    const c = line[i];
    if (quoted) {
      if (c === '"' && line[i + 1] === '"') (cur += '"'), i++;
      else if (c === '"') quoted = false;
      else cur += c;
    } else if (c === '"') quoted = true;
    else if (c === ",") out.push(cur), (cur = "");
    else cur += c;
  }
  out.push(cur);
  return out;
}

// The CLI's summary: its CSV rows by lesson id, and its JSON (claims).
const summary = (() => {
  let cached = null;
  return () => {
    if (cached) return cached;
    const bin = cli();
    const csv = spawnSync(bin, ["lesson", "--summary", "--csv"], { encoding: "utf8", maxBuffer: 1 << 24 });
    assert.ok(csv.stdout.startsWith("id,"), `arclab lesson --summary --csv printed: ${csv.stdout.slice(0, 200)} ${csv.stderr}`);
    const [head, ...lines] = csv.stdout.trim().split("\n");
    const keys = fields(head);
    const rows = new Map(lines.map((l) => {
      const f = fields(l);
      const r = Object.fromEntries(keys.map((k, i) => [k, f[i]]));
      return [r.id, r];
    }));
    const json = JSON.parse(spawnSync(bin, ["lesson", "--summary", "--json"], { encoding: "utf8", maxBuffer: 1 << 24 }).stdout);
    cached = { rows, json };
    return cached;
  };
})();

// The core's lessons, read in the page from the wasm module itself (not from the sheet).
const coreLessons = (page) =>
  page.evaluate(async () => {
    const m = await import("./pkg/arclab.js");
    await m.default();
    return JSON.parse(m.lessonsJson());
  });

const um3 = (text) => `${Number(text).toFixed(3)} µm`;
const times = (text) => {
  const r = Number(text);
  return text === "inf" ? "∞" : r >= 10 ? `${r.toFixed(1)}x` : `${r.toFixed(2)}x`;
};

test("the student sheet: a section per lesson with its setup, question and choices, and no claim, Why or figure", async () => {
  const page = await open(ctx, "worksheet.html", { viewport: VIEW });
  await waitSheet(page);
  const lessons = await coreLessons(page);
  const { rows, json } = summary();
  assert.equal(lessons.length, rows.size, "the page's lessons are the CLI's");
  assert.ok(lessons.length >= 11, `${lessons.length} lessons`);
  for (const l of lessons) {
    const section = page.getByTestId(`sheet-lesson-${l.id}`);
    assert.equal(await section.count(), 1, `${l.id}: one section`);
    const text = await section.innerText();
    assert.ok(text.includes(l.title), `${l.id}: its title`);
    assert.ok(text.includes(l.question), `${l.id}: its question`);
    assert.ok(text.includes(l.prediction.question), `${l.id}: the prediction's question`);
    assert.ok(text.includes(l.setup.reference) && text.includes(l.setup.slots[0]) && text.includes(l.setup.slots[1]), `${l.id}: its setup in words`);
    const choices = await section.locator("[data-testid='sheet-choice']").evaluateAll((lis) => lis.map((li) => ({ id: li.dataset.choice, text: li.textContent, box: Boolean(li.querySelector(".box")) })));
    assert.deepEqual(choices, l.prediction.choices.map((c) => ({ id: c.id, text: c.text, box: true })), `${l.id}: every choice with a box to tick`);
    assert.equal(await section.locator(".blank").count(), 2, `${l.id}: room for a number per slot`);
    assert.ok((await section.locator(".write .line").count()) >= 2, `${l.id}: room for a reason`);
  }
  const all = await page.locator("body").innerText();
  assertNoCodeNames("the student sheet", all);
  for (const r of json.summary.rows) {
    assert.ok(!all.includes(r.claim), `the student sheet quotes ${r.id}'s claim`);
    const csv = rows.get(r.id);
    for (const k of ["a_um", "b_um", "a_without_um", "b_without_um"]) {
      if (csv[k]) assert.ok(!all.includes(Number(csv[k]).toFixed(3)), `the student sheet holds ${r.id}'s ${k} (${csv[k]})`);
    }
  }
  for (const l of lessons) assert.ok(!all.includes(l.why.slice(0, 60)), `the student sheet holds ${l.id}'s Why`);
  assert.ok(!/\bWhy:|Claim (held|failed)/.test(all), "no Why, no verdict on the student sheet");
  assert.equal(await page.locator("a[href*='answers']").count(), 0, "the student sheet does not link the answers");
  const worker = await page.evaluate(() => performance.getEntriesByType("resource").some((e) => e.name.includes("summary-worker")));
  assert.equal(worker, false, "the student sheet runs no lesson");
  await page.screenshot({ path: join(artifacts, "worksheet-student-1600.png") });
  await page.screenshot({ path: join(artifacts, "worksheet-student-1600-full.png"), fullPage: true });
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

async function waitSheet(page) {
  await page.waitForFunction(() => document.body.dataset.done === "1" || document.body.dataset.failed === "1", null, { timeout: LONG * 3 });
  assert.equal(await page.evaluate(() => document.body.dataset.failed ?? ""), "", await page.locator("#sheet").innerText());
}

test("the answer sheet: the CLI's figures, claims and the Why, per lesson", async () => {
  const page = await open(ctx, "worksheet.html?sheet=answers", { viewport: VIEW });
  await waitSheet(page);
  const lessons = await coreLessons(page);
  const { rows, json } = summary();
  const claims = new Map(json.summary.rows.map((r) => [r.id, r]));
  for (const l of lessons) {
    const r = rows.get(l.id);
    const section = page.getByTestId(`answer-lesson-${l.id}`);
    assert.equal(await section.count(), 1, `${l.id}: one section`);
    const cell = (suffix) => page.getByTestId(`answer-${l.id}-${suffix}`).textContent();
    assert.equal(await cell("a"), `${r.a}: ${um3(r.a_um)}`, `${l.id}: A's figure`);
    assert.equal(await cell("b"), `${r.b}: ${um3(r.b_um)}`, `${l.id}: B's figure`);
    assert.equal(await cell("ratio"), times(r.ratio_b_over_a), `${l.id}: B / A`);
    assert.ok((await cell("a-without")).endsWith(um3(r.a_without_um)), `${l.id}: A without the mechanism`);
    assert.ok((await cell("b-without")).endsWith(um3(r.b_without_um)), `${l.id}: B without the mechanism`);
    assert.equal(await cell("ratio-without"), times(r.ratio_without), `${l.id}: B / A without the mechanism`);
    const claim = await section.getByTestId("answer-claim").textContent();
    assert.equal(claim, `${r.claim_held === "true" ? "Claim held: " : "Claim failed: "}${claims.get(l.id).claim}`, `${l.id}: the claim`);
    assert.equal(await section.getByTestId("answer-why").textContent(), `Why: ${l.why}`, `${l.id}: the Why`);
    const outcome = claims.get(l.id).outcome;
    const k = l.prediction.choices.findIndex((c) => c.id === outcome);
    assert.ok(k >= 0, `${l.id}: the runs bear out one of the choices (${outcome})`);
    assert.ok((await section.getByTestId("answer-outcome").textContent()).includes(`choice ${k + 1}, “${l.prediction.choices[k].text}”`), `${l.id}: the right choice`);
  }
  assertNoCodeNames("the answer sheet", await page.locator("body").innerText());
  await page.screenshot({ path: join(artifacts, "worksheet-answers-1600.png") });
  await page.screenshot({ path: join(artifacts, "worksheet-answers-1600-full.png"), fullPage: true });
  assert.deepEqual(page.problems, []);
  await page.context().close();
});

test("printed, each sheet has no controls, is black on white and keeps each lesson on one page", async () => {
  for (const [path, name] of [["worksheet.html", "student"], ["worksheet.html?sheet=answers", "answers"]]) {
    const page = await open(ctx, path, { viewport: VIEW });
    await waitSheet(page);
    const screen = await page.evaluate(() => getComputedStyle(document.querySelector("[data-testid='sheet-controls']")).display);
    assert.notEqual(screen, "none", `${name}: the controls show on screen`);
    await page.emulateMedia({ media: "print" });
    const seen = await page.evaluate(() => {
      const css = (sel) => getComputedStyle(/** @type {Element} */ (document.querySelector(sel)));
      const visibleButtons = [...document.querySelectorAll("button, select, input")].filter((b) => b.getClientRects().length > 0).length;
      const lesson = css(".sheet-lesson");
      return {
        controls: css("[data-testid='sheet-controls']").display,
        visibleButtons,
        ink: css(".sheet-lesson").color,
        paper: css("body").backgroundColor,
        breakInside: lesson.breakInside,
        sheetBreak: css(".sheet").breakBefore,
      };
    });
    assert.deepEqual(seen, { controls: "none", visibleButtons: 0, ink: "rgb(0, 0, 0)", paper: "rgb(255, 255, 255)", breakInside: "avoid", sheetBreak: "page" }, name);
    await page.screenshot({ path: join(artifacts, `worksheet-${name}-print.png`) });
    await page.screenshot({ path: join(artifacts, `worksheet-${name}-print-full.png`), fullPage: true });
    await page.pdf({ path: join(artifacts, `worksheet-${name}.pdf`), format: "A4" });
    assert.deepEqual(page.problems, []);
    await page.context().close();
  }
});

test("the lab's lessons panel links the worksheet and, apart, its answer sheet", async () => {
  const page = await openFast(ctx, "", VIEW);
  await waitDone(page);
  assert.equal(await page.getByTestId("lesson-worksheet").getAttribute("href"), "worksheet.html");
  assert.equal(await page.getByTestId("lesson-answer-sheet").getAttribute("href"), "worksheet.html?sheet=answers");
  const near = await page.evaluate(() => {
    const a = document.querySelector("[data-testid='lesson-worksheet']");
    const s = document.querySelector("[data-testid='lesson-summary-open']");
    return a?.closest("section")?.id === s?.closest("section")?.id;
  });
  assert.equal(near, true, "the links sit in the lessons panel with the summary's button");
  assert.deepEqual(page.problems, []);
  await page.context().close();
});
