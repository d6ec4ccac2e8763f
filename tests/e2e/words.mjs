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
  [/\bD0\b|D\^0|D0_hat/, "D0 (D̂₀)"],
  [/\bsigma\d\b/, "sigma0, sigma1 (σ₀, σ₁)"],
  [/\balpha\d\b/, "alpha0, alpha1 (α₀, α₁)"],
  [/\bk[12]\b/, "k1 (k₁)"],
  [/\bks\d?\b/, "ks, ks1, ks2 (kₛ, kₛ₁, kₛ₂)"],
  [/\bus\d\b/, "us1, us2 (uₛ₁, uₛ₂)"],
  [/[\/(=]\s*vs\b|\bvs\s*[\/)=]/, "vs, the Stribeck velocity (vₛ)"],
  // Half typeset: a Greek letter or a hatted symbol with its index in plain digits.
  [/[σαΓθ]\d|\u0302\d/, "σ0, D̂0, Γ4 (σ₀, D̂₀, Γ₄)"],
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

