// What a lecture at 1280x720 must see on the first screen (window.scrollTo(0, 0)) once a
// lesson has run: the claim (lesson-verdict), the tracking error plot, the figures table
// and the plots the lesson's "Look at" names (the lesson's own plot list, from the core:
// window.arclab.lessonData(id).plots). Shared by projector.test.mjs and projector-shots.mjs.

export const VIEW = { width: 1280, height: 720 };

/** @param {{x: number, y: number, width: number, height: number} | null} b */
export const insideView = (b) => Boolean(b) && b.width > 0 && b.height > 0 && b.x >= 0 && b.y >= 0 && b.x + b.width <= VIEW.width + 0.5 && b.y + b.height <= VIEW.height + 0.5;

// The boxes (rounded, in CSS px) of the first screen, and the names of those outside it.
export async function firstScreen(page) {
  await page.evaluate(() => window.scrollTo(0, 0));
  return page.evaluate((view) => {
    const id = document.body.dataset.lesson;
    const lesson = id ? window.arclab.lessonData(id) : null;
    /** @param {Element | null} e */
    const box = (e) => {
      if (!e) return null;
      const r = e.getBoundingClientRect();
      return { x: Math.round(r.x), y: Math.round(r.y), width: Math.round(r.width), height: Math.round(r.height) };
    };
    const boxes = {
      claim: box(document.querySelector("[data-testid='lesson-verdict']")),
      error: box(document.querySelector("#plot-error .plot-host")),
      figures: box(document.querySelector("[data-testid='metrics']")),
    };
    // Every plot of the lesson's list beyond the error plot: in projector mode the
    // estimates are one plot each (estimate-0, ...), all of them named by "estimate".
    // Of the estimates, those the "Look at" names by their symbol ("m̂", "D̂0": the plot's
    // title "Estimate m̂"), or all of them as "estimates", or none if it does not name them.
    for (const g of lesson?.plots ?? []) {
      if (g === "error") continue;
      let sections = [...document.querySelectorAll(".plot")].filter((s) => s.id === `plot-${g}` || s.id.startsWith(`plot-${g}-`));
      const symbol = (/** @type {Element} */ s) => (s.querySelector("h3")?.firstChild?.textContent ?? "").replace(/^Estimate /, "").trim();
      if (g === "estimate") {
        const named = sections.filter((s) => symbol(s) && lesson.look_at.includes(symbol(s)));
        sections = named.length ? named : /estimate/i.test(lesson.look_at) ? sections : [];
        if (!sections.length) continue; // the "Look at" does not name the estimates
      }
      if (!sections.length) boxes[g] = null;
      for (const s of sections) boxes[s.id.replace(/^plot-/, "")] = box(s.querySelector(".plot-host"));
    }
    // Clipped on the right: the figures table wider than the box that shows it.
    const table = document.querySelector("[data-testid='metrics']");
    const clip = table ? [...document.querySelectorAll(".figures, .plot")].filter((c) => c.contains(table)).some((c) => c.scrollWidth > c.clientWidth + 1) || table.getBoundingClientRect().right > view.width : true;
    return { boxes, clipped: clip, rootFont: parseFloat(getComputedStyle(document.documentElement).fontSize), scrollX: document.documentElement.scrollWidth > view.width };
  }, VIEW).then((m) => ({ ...m, outside: Object.entries(m.boxes).filter(([, b]) => !insideView(b)).map(([k]) => k) }));
}
