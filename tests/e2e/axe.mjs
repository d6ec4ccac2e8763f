// axe-core (pinned in tests/package-lock.json) run inside a page: the script is read from
// tests/node_modules and injected with page.addScriptTag, so nothing is fetched from the
// network. Only the WCAG 2.1 A and AA rules run (no rule is switched off); the result is
// every violation with its rule id, the failing elements' selectors and axe's fix text.
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
export const AXE_PATH = require.resolve("axe-core/axe.min.js");
export const WCAG_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"];

// The violations of the page as it is now: [{id, impact, help, nodes: [{target, fix}]}].
export async function axeViolations(page) {
  if (!(await page.evaluate(() => typeof window.axe === "object"))) await page.addScriptTag({ path: AXE_PATH });
  return page.evaluate(async (tags) => {
    const r = await window.axe.run(document, { runOnly: { type: "tag", values: tags }, resultTypes: ["violations"] });
    return r.violations.map((v) => ({
      id: v.id,
      impact: v.impact,
      help: v.help,
      nodes: v.nodes.map((n) => ({ target: n.target.join(" "), fix: n.failureSummary })),
    }));
  }, WCAG_TAGS);
}

// One line per failing element: rule, selector, what axe says to fix.
export function describe(violations) {
  const lines = [];
  for (const v of violations) {
    for (const n of v.nodes) lines.push(`${v.id} (${v.impact}): ${n.target}\n    ${v.help}\n    ${String(n.fix).replace(/\n/g, "\n    ")}`);
  }
  return lines.join("\n");
}

export const count = (violations) => violations.reduce((s, v) => s + v.nodes.length, 0);
