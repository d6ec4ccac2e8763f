// @ts-check
// The shapes of the data that crosses from the wasm core (serde's output of the Rust
// types named beside each: as typed objects through serde-wasm-bindgen, or as JSON text
// for the `*Json` descriptions), and of the lab page's own state. Types only: nothing
// here runs. The functions' and classes' signatures are pkg/arclab.d.ts, which
// wasm-bindgen writes; where it says `any` (a serde-wasm-bindgen object), the type named
// here is the one the Rust struct serializes to, written by hand beside it.

/**
 * A controller's configuration, `crate::control::ControllerConfig` (serde tag `type`):
 * gains in SI keys (`k1_per_s`, `gamma`, ...), the projection's bounds where it has them.
 * @typedef {{
 *   type: string,
 *   projection?: boolean,
 *   theta_min?: number[],
 *   theta_max?: number[],
 *   d0_min_v?: number,
 *   d0_max_v?: number,
 *   shape?: {type: string},
 *   [gain: string]: unknown,
 * }} ControllerConfig
 */

/** A trajectory, `crate::trajectory::TrajectoryConfig` (serde tag `type`). @typedef {{type: string, [key: string]: any}} TrajectoryConfig */
/** A rig: mass, effects, limits (`crate::plant::RigConfig`). @typedef {{effects: {type: string, [key: string]: any}[], [key: string]: any}} RigConfig */

/**
 * One slot's run, `crate::sim::SimConfig`.
 * @typedef {object} SimConfig
 * @property {RigConfig} rig
 * @property {{sample_rate_hz?: number, [key: string]: any}} sensor
 * @property {TrajectoryConfig} trajectory
 * @property {ControllerConfig} controller
 * @property {number} substeps
 * @property {number | null} [duration_s]
 * @property {object} metrics
 */

/**
 * The lab page's whole configuration (state.js): the slots share all but the controller.
 * @typedef {object} State
 * @property {number} v
 * @property {string} traj the trajectory's choice: a preset's name or `custom-<type>`
 * @property {TrajectoryConfig} trajectory
 * @property {SimConfig["sensor"]} sensor
 * @property {object} metrics
 * @property {RigConfig} rig
 * @property {number} substeps
 * @property {ControllerConfig[]} ctrl the slots' controllers: A and B, and C when it is on (state.js SLOTS)
 * @property {string[]} slotNames typed names ("": named from the gains)
 * @property {string} speed
 */

/** `namesJson`: what the core knows by name. @typedef {{controllers: string[], effects: string[], presets: string[]}} Names */
/** `presetsJson`: a paper or lab run and what the paper reports for it (null: nothing). @typedef {{name: string, reported: Record<string, number> | null, [key: string]: unknown}} Preset */

/**
 * `lessonsJson`: a lesson (crate::lessons).
 * @typedef {object} Lesson
 * @property {string} id
 * @property {string} title
 * @property {string} look_at what to look at, for the class
 * @property {string} question the question before Play
 * @property {string} preset
 * @property {{controller: string, sets: string[], label: string}[]} slots how each slot is set up and named
 * @property {SimConfig[]} configs slot A's and slot B's
 * @property {string[]} plots the plots it shows
 * @property {[number, number] | null} window_s the window its claim is judged over
 * @property {[number, number] | null} view_s the zoom it opens on: the window widened to show its run's events
 * @property {number[]} events_s the times of its run's events (a payload added, a disturbance step)
 * @property {string} why
 * @property {{mechanism: string, change: string}} counterfactual the mechanism the lesson isolates, and what its rerun without it changes
 * @property {{question: string, choices: {id: string, text: string}[]}} prediction what the class predicts before the run (crate::teach::predict)
 * @property {{reference: string, sensor: string, rig: string[], slots: [string, string], figure: string}} setup the setup in words (crate::teach::setup)
 */

/** `lessonVerdict`: whether a lesson's claim held (crate::teach::lessons::Verdict). @typedef {{held: boolean, claim: string, explanation: string}} Verdict */

/**
 * `Lab.metrics` / `Lab.metricsWindow`: the figures of merit (crate::sim::metrics::Metrics),
 * in SI; `null`: not defined by the run so far (no constant-speed part, no stop).
 * @typedef {{
 *   max_error_m: number | null,
 *   constant_velocity_error_m: number | null,
 *   constant_velocity_full_error_m: number | null,
 *   settled_error_m: number | null,
 *   steady_stop_error_m: number | null,
 *   rms_error_m: number | null,
 *   rms_control_v: number | null,
 *   max_control_v: number | null,
 *   max_applied_control_v: number | null,
 *   saturated_s: number,
 *   first_saturation_s: number | null,
 *   samples: number,
 *   [key: string]: number | null,
 * }} Metrics
 */

/**
 * `Lab.convergence`: one estimate's convergence (crate::sim::convergence::EstimateConvergence).
 * @typedef {{
 *   name: string,
 *   status: import("./kinds.js").EstimateStatus,
 *   time_constant_s: number | null,
 *   final_value: number,
 *   drift: number,
 *   message: string,
 * }} Convergence
 */

/**
 * `feasibility`: can the amplifier drive the reference (crate::sim::feasibility::Feasibility).
 * @typedef {{
 *   verdict: import("./kinds.js").FeasibilityVerdict,
 *   limit_v: number | null,
 *   peak_v: number,
 *   at_t_s: number,
 *   inertia_v: number,
 *   friction_v: number,
 *   other_v: number,
 *   accel_mps2: number,
 *   speed_mps: number,
 *   mass_v_s2_per_m: number,
 *   amax_fitting_mps2: number | null,
 *   message: string,
 * }} Feasibility
 */

/** `Lab.seriesNames`: the control terms and the estimates, each "symbol [unit]". @typedef {{terms: string[], estimates: string[]}} SeriesNames */

/** `pidRule`: PID's gains by its tuning rule, in the controller's keys, and the rule in words. @typedef {{gains: Record<string, number>, rule: string}} PidRule */

/** A series the core names with its unit, "m [V s^2/m]", split (format.js splitName). @typedef {{index: number, symbol: string, unit: string}} SeriesName */

/**
 * What the plots draw of one running slot.
 * @typedef {object} PlotSlot
 * @property {number} i the slot's index
 * @property {string} tag "A" or "B"
 * @property {string} short its name in the legends
 * @property {SeriesName[]} terms the controller's terms
 * @property {SeriesName[]} estimates its parameter estimates
 * @property {boolean} observer it estimates the friction state (ARC-LuGre)
 * @property {[number, number][] | null} bounds the projection's bounds of each estimate
 */

/**
 * The schemas of the editable values (`controllerSchemaJson`, `effectSchemaJson`,
 * `sensorSchemaJson`): one ParamSpec (controls.js) per value.
 * @typedef {{ctrl: Record<string, any>, fx: Record<string, any>, sensor: any}} Schemas
 */

/**
 * What the lab's panels (views/) are given.
 * @typedef {object} PanelContext
 * @property {typeof import("../pkg/arclab.js")} api
 * @property {import("./store.js").Store<State>} store
 * @property {Names} names
 * @property {Schemas} schemas
 * @property {Preset[]} presets
 * @property {RigConfig} paperRig
 * @property {(choice: string) => void} onChoose a trajectory picked in the panel
 */

export {};
