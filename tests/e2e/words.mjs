// What a class must not read in the pages' text: code names for symbols and numbers in
// exponent form (words.test.mjs, worksheet.test.mjs).
import assert from "node:assert/strict";

// What a class must not read, with why.
export const CODE_NAMES = [
  [/m\^/, "m^ (m̂)"],
  [/Af\^/, "Af^ (Âf)"],
  [/z\^/, "z^ (ẑ)"],
  [/Gamma_/, "Gamma_ (Γ)"],
  [/_hat\b/, "_hat"],
  [/\d(\.\d+)?e[+-]?\d/, "a number in exponent form (3.49e9)"],
  [/e\+0/, "e+0"],
];

/** @param {string} what @param {string} text */
export function assertNoCodeNames(what, text) {
  for (const [re, name] of CODE_NAMES) {
    const m = re.exec(text);
    assert.equal(m, null, `${what}: ${name} in “…${m ? text.slice(Math.max(0, m.index - 60), m.index + 40) : ""}…”`);
  }
}

