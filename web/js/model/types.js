// @ts-check
// The shapes of the model page's data: what the worker answers (worker.js, from the
// core's ModelSession JSON: `infoJson`, `analyse`, `detail`, `rung`, `stepsJson`) and
// the page's state (store.js). Types only: nothing here runs.

/**
 * A loaded measurement (`ModelSession.infoJson`, plus the worker's name and timing).
 * @typedef {object} Info
 * @property {"motion" | "steps"} kind
 * @property {string} name
 * @property {number} samples
 * @property {number} duration_s
 * @property {number} sample_rate_hz
 * @property {number} range_m
 * @property {boolean} [has_yd]
 * @property {boolean} [has_v]
 * @property {string[]} comments
 * @property {number} load_ms
 * @property {string} [force_unit] "V" for a plain file, "N" for `u [N]`
 * @property {StepsRead} [steps] a presliding step experiment, read
 */

/**
 * A presliding step experiment read by the core (`ModelSession.stepsJson`).
 * @typedef {object} StepsRead
 * @property {number} samples
 * @property {number} duration_s
 * @property {number} sample_rate_hz
 * @property {number} range_m
 * @property {string[]} comments
 * @property {StepsReport} report
 * @property {{t_s: number[], series: number[][]}} trace
 */

/**
 * @typedef {object} StepsReport
 * @property {string} verdict
 * @property {string} summary
 * @property {number | null} sigma0_v_per_m
 * @property {number | null} friction_level_v
 * @property {number} noise_m
 * @property {(number | null)[]} breakaway_v
 * @property {{t0_s: number, u_v: number, displacement_m: number, late_motion_m: number, settled: boolean}[]} levels
 */

/** A range of a residual the diagnosis located. @typedef {{axis: string, from: number, to: number, power_share: number, sample_share: number, rms_v: number}} Region */
/** A fitted value outside its physical range. @typedef {{param: string, value: number, range: string, meaning: string, projected: boolean}} Violation */
/**
 * Two forces nearly equal on the data (crate::identify::model::design::NearEqual): forces in V.
 * @typedef {{correlation: number, together: number[], sum_rms: number, each_rms: number, kept_alone_rms: number, dropped_alone_rms: number}} NearEqual
 */
/**
 * Parameters that are (nearly) the same force on the data; `effects`: the model's effects they belong to.
 * @typedef {{params: string[], dropped: string, effects: string[], near: NearEqual | null}} Collinear
 */

/**
 * A catalogue effect tried against the residual.
 * @typedef {object} Candidate
 * @property {string} effect
 * @property {number} residual_rms_after
 * @property {number} explained_fraction
 * @property {{improved: number, of: number}} blocks_improved
 * @property {Record<string, number>} params
 * @property {boolean} physical
 * @property {Violation[]} violations
 * @property {Collinear[]} collinear
 * @property {string} explanation
 * @property {{param: string, lo: number, hi: number, unit: string, from_record: boolean, text: string} | null} [searched_over] where its searched value was looked for on this record
 */

/**
 * Which effect is missing (crate::identify diagnosis).
 * @typedef {object} Diagnosis
 * @property {string | null} verdict
 * @property {import("../kinds.js").DiagnosisStatus} status how it ends (kinds.js DIAGNOSIS_STATUS)
 * @property {Candidate[]} candidates
 * @property {string[]} untested
 * @property {Region[]} unexplained
 * @property {string[]} regions
 * @property {string | null} ambiguity
 * @property {string[]} [rule_notes] how the rule chose the verdict where the sorted table does not show it
 * @property {{cutoff_hz: number, position_noise_m: number, quantum_m: number | null, force_rms_v: number, ratio: number, blocks_at_floor: number, beyond_rms_v: number}} floor the noise floor at the filter's cut-off; beyond_rms_v: the held-out residual beyond it
 * @property {{heldout_rms: number, violations: Violation[], collinear: Collinear[], interval_95?: Record<string, number>, correlated?: {params: string[], correlation: number, separate_by: string}[]}} fit the model's fit (interval_95: each fitted parameter's 95 % half-width)
 * @property {Record<string, string>} [param_units]
 * @property {Record<string, string>} [param_labels]
 * @property {RecordQuality} [record] the record's defects, left out of every fit
 */

/**
 * The record's defects (crate/src/identify/data/quality.rs Quality).
 * @typedef {object} RecordQuality
 * @property {{kind: string, start_s: number, end_s: number, size: number, samples: number, stretches: number}[]} defects
 * @property {number} excluded_fraction of the fitted samples
 * @property {string[]} words each defect, and what was left out, in words
 */

/** A spectrum. @typedef {{freq: number[], amplitude_v: number[], peak_freq: number}} Spectrum */

/**
 * The views of one model over the measurement (`ModelSession.analyse`).
 * @typedef {object} Views
 * @property {{t_s: number[], series: number[][]}} overview measured u, predicted u, residual
 * @property {{residual_rms_v: number, heldout_rms_v: number, force_fit_percent: number, motion_fit_percent: number,
 *   motion_error_rms_m: number, window_s: number, params: Record<string, number>, closed_loop?: LoopFigures | null}} summary
 * @property {{t_s: number[], x_m: number[], v_mps: number[], a_mps2: number[], residual_v: number[], moving: boolean[]}} scatter
 * @property {{position_both: Spectrum | null, position_positive: Spectrum | null, position_negative: Spectrum | null, time: Spectrum}} spectra
 * @property {{acf_lag_s: number[], acf: number[], xcf_lag_s: number[], xcf: number[], band: number, samples: number, step_s: number,
 *   acf_outside_fraction: number, xcf_outside_fraction: number}} correlations
 * @property {Diagnosis} diagnosis
 * @property {{t_s: number[], series: number[][]} | null} [loop_overview] measured x minus the model's x in the record's loop [m]
 * @property {number} analyse_ms
 */

/**
 * The model run in the record's own closed loop (crate::identify::views::closed_loop::LoopFigures).
 * @typedef {object} LoopFigures
 * @property {string} controller
 * @property {number} position_error_rms_m
 * @property {number | null} position_error_counts
 * @property {number} position_error_max_m
 * @property {number} tracking_rms_measured_m
 * @property {number} tracking_rms_simulated_m
 * @property {number} quantum_m
 * @property {[number, string] | null} stopped
 * @property {string} words what the figures say, computed by the core
 */

/** The motion of a window (`ModelSession.detail`): series [.., .., .., x measured, x simulated]. @typedef {{t_s: number[], series: number[][]}} Detail */
/** One rung of the ladder. @typedef {{heldout_rms_v: number, residual_rms_v: number, fit_percent: number}} Rung */

/**
 * The model page's state (store.js).
 * @typedef {object} ModelState
 * @property {Info | null} info the measurement loaded
 * @property {File | null} file the last file loaded (a change of units reads it again)
 * @property {string} unit the unit forces are in: the measurement's u (V, or N for `u [N]`)
 * @property {string[]} effects the model's effects beyond the base
 * @property {Views | null} current the views of the current model
 * @property {{effects: string[], views: Views, detail: Detail | null} | null} previous the model before the last change
 * @property {Map<string, Rung>} rungs "a,b" -> the figures of base + a + b
 * @property {Detail | null} detail the motion of the chosen window
 * @property {number} windowS the motion's restart window [s]
 */

export {};
