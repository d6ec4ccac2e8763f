// @ts-check
// The statuses and verdicts the core's answers carry, named once for the page's
// modules: each value is the serde name of a Rust enum's variant, and each object lists
// every variant of its enum. The core lists them too (`describe().statuses`,
// crate::describe::Statuses); tests/e2e/kinds.test.mjs holds these objects to that
// list, so a variant renamed or added in Rust fails a test instead of a comparison
// silently going false in the page.

/** What became of an estimate: `Lab.convergence()[k].status` (crate::sim::convergence::EstimateStatus). */
export const ESTIMATE_STATUS = Object.freeze({
  CONVERGED: "converged",
  SETTLING: "settling",
  NOT_EXCITED: "not-excited",
  NOT_ADAPTED: "not-adapted",
  FROZEN: "frozen",
});

/** Can the amplifier drive a reference: `feasibility(config).verdict` (crate::sim::feasibility::FeasibilityVerdict). */
export const FEASIBILITY_VERDICT = Object.freeze({
  FEASIBLE: "feasible",
  MARGINAL: "marginal",
  INFEASIBLE: "infeasible",
  UNLIMITED: "unlimited",
});

/** How a diagnosis ends: the model page's `diagnosis.status` (crate::identify::diagnosis::diagnose::Status). */
export const DIAGNOSIS_STATUS = Object.freeze({
  NAMED: "named",
  AT_NOISE_FLOOR: "at-noise-floor",
  UNEXPLAINED: "unexplained",
});

/** @typedef {(typeof ESTIMATE_STATUS)[keyof typeof ESTIMATE_STATUS]} EstimateStatus */
/** @typedef {(typeof FEASIBILITY_VERDICT)[keyof typeof FEASIBILITY_VERDICT]} FeasibilityVerdict */
/** @typedef {(typeof DIAGNOSIS_STATUS)[keyof typeof DIAGNOSIS_STATUS]} DiagnosisStatus */
