// The figures table's numbers (web/js/format.js, a pure module, tested without a
// browser): a figure that is not zero never reads as zero, and none is in exponent form.
import { test } from "node:test";
import assert from "node:assert/strict";
import { fmtFigure } from "../../web/js/format.js";

test("a figure that is not zero never reads 0.000, and no figure has an exponent", () => {
  // 0.4 ms at the amplifier's limit beside a banner that says the limit was hit.
  assert.equal(fmtFigure(0.0004), "0.0004");
  assert.equal(fmtFigure(0.000042), "0.00004");
  assert.equal(fmtFigure(3e-8), "< 0.000001");
  assert.equal(fmtFigure(0), "0.000");
  assert.equal(fmtFigure(0.0005), "0.001");
  assert.equal(fmtFigure(0.181), "0.181");
  assert.equal(fmtFigure(17.54), "17.5");
  assert.equal(fmtFigure(Number.NaN), "–");
  for (const v of [1e-12, 2.5e-7, 0.00031, 1234.5, 9.99e5]) assert.doesNotMatch(fmtFigure(v), /e/i, String(v));
});
