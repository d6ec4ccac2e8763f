//! # ARC Lab
//!
//! A simulated iron-core linear-motor stage with friction (Coulomb-viscous, Stribeck,
//! LuGre), cogging and force ripple, sampled through a quantised encoder and
//! controlled by PID or by Bin Yao's adaptive robust controllers, after B. Yao, C. Hu,
//! Q. Wang, "Precision motion control of linear motor drive systems for
//! micro/nano-positioning", MNC2007.
//!
//! ## Units and signs
//!
//! SI throughout; forces in **volts**, as in the paper: the model is normalised by the
//! motor's force gain, so `m = M/kf` is in V/(m/s^2) and a friction of 0.15 V is the
//! force the motor makes at 0.15 V. Field names carry their units (`pitch_m`,
//! `sample_rate_hz`, `k1_per_s`). The plant is `m x'' = u - f + D` with friction `f`
//! opposing motion; the tracking error is `e = x - yd`.
//!
//! ## Walkthrough
//!
//! ```
//! use arclab::presets::config_for;
//! use arclab::sim::simulate;
//!
//! // The paper's 2 m/s run under DCARC with the paper's gains.
//! let mut config = config_for("paper-high-speed", "dcarc")?;
//! config.duration_s = Some(0.3); // one move, to keep the doc-test quick
//! let (trace, metrics) = simulate(config)?;
//! assert_eq!(trace.len(), 1501);
//! assert!(metrics.max_error_m.unwrap() < 50e-6);
//! # Ok::<(), arclab::Error>(())
//! ```
//!
//! ## Map
//!
//! - [`plant`]: the stage and its force effects;
//! - [`sensor`]: sampling, quantisation, velocity estimate;
//! - [`trajectory`]: references and their phases;
//! - [`control`]: the controllers behind one trait;
//! - [`sim`]: the sampled-data loop and its record;
//! - [`metrics`]: the paper's figures; [`presets`]: the paper's runs;
//! - [`settings`]: `key=value` edits of a configuration.

#![warn(missing_docs)]

pub mod control;
pub mod convergence;
pub mod data;
pub mod decimate;
pub mod error;
pub mod feasibility;
pub mod identify;
pub mod lessons;
pub mod math;
pub mod measurement;
pub mod metrics;
pub mod plant;
pub mod presets;
pub mod schema;
pub mod sensor;
pub mod settings;
pub mod sim;
pub mod trajectory;

#[cfg(target_arch = "wasm32")]
pub mod wasm;
#[cfg(target_arch = "wasm32")]
pub mod wasm_model;

pub use error::{Error, Result};
