// The page's names for the core's statuses and verdicts (web/js/kinds.js) are the
// core's serde names: each frozen object lists exactly the variants the core lists in
// `describe().statuses` (crate::describe::Statuses), so a variant renamed, added or
// removed in Rust fails here rather than leaving a page comparison silently false.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { web } from "./helpers.mjs";

test("kinds.js names every status and verdict of the core, by its serde name", async () => {
  const core = await import(join(web, "pkg/arclab.js"));
  core.initSync({ module: readFileSync(join(web, "pkg/arclab_bg.wasm")) });
  const kinds = await import(join(web, "js/kinds.js"));
  const { statuses } = core.describe();
  const pairs = {
    convergence: kinds.ESTIMATE_STATUS,
    feasibility: kinds.FEASIBILITY_VERDICT,
    diagnosis: kinds.DIAGNOSIS_STATUS,
  };
  assert.deepEqual(Object.keys(statuses).sort(), Object.keys(pairs).sort(), "one JS object per list of the core");
  for (const [list, names] of Object.entries(pairs)) {
    assert.ok(Object.isFrozen(names), `${list} is frozen`);
    assert.deepEqual(Object.values(names), statuses[list], `${list}: the core's variants, in its order`);
  }
});
