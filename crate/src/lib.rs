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
//! The examples below run as doc tests (`cargo test --release --doc`); `cargo doc
//! --open` shows them with the rest of the reference.
//!
//! ### Simulate a paper run
//!
//! A preset is one of the paper's runs (trajectory, sensor, the figures it reports);
//! [`teach::presets::config_for`] pairs it with a controller by name, with the paper's gains.
//! [`sim::run::simulate`] runs the sampled-data loop and returns the record and the
//! paper's figures ([`sim::metrics::Metrics`]).
//!
//! ```
//! use arclab::teach::presets::{config_for, preset};
//! use arclab::sim::run::simulate;
//!
//! // The paper's 2 m/s run under DCARC (eq. 14-16), one move to keep the doc-test quick.
//! let mut config = config_for("paper-high-speed", "dcarc")?;
//! config.duration_s = Some(0.3);
//! let (trace, metrics) = simulate(config)?;
//! assert_eq!(trace.len(), 1501); // 0.3 s at 5 kHz, both ends
//! let max_error_m = metrics.max_error_m.expect("the run moves");
//! let paper = preset("paper-high-speed")?.reported.expect("one of the paper's runs");
//! assert!(max_error_m < paper.max_error_m); // 20 um
//!
//! // The same run under PID with the same feedback (kp = ks k1, kd = ks) and no model.
//! let mut pid = config_for("paper-high-speed", "pid")?;
//! pid.duration_s = Some(0.3);
//! let (_, pid_metrics) = simulate(pid)?;
//! assert!(pid_metrics.max_error_m.expect("moves") > max_error_m);
//! # Ok::<(), arclab::Error>(())
//! ```
//!
//! ### Fit a measurement
//!
//! A measurement is CSV with columns `t` \[s\], `u` \[V\], `x` \[m\]
//! ([`identify::data::measurement::parse_csv`]; the CSV a run exports is one). The identification fits
//! `u = m a + B v + Af Sf(v)` by least squares on filtered signals
//! ([`identify::prepare_measurement`], [`identify::fit_effects`]) and
//! [`identify::diagnose()`] tries every effect of the catalogue the model lacks, as
//! `arclab diagnose` does. Here the measurement comes from a simulated rig with cogging
//! added (period 30 mm, by its dotted path as `--set` does: [`sim::settings::apply_set`]);
//! its true mass is the paper's 0.12 V s^2/m.
//!
//! ```
//! use arclab::identify::{diagnose, fit_effects, prepare_measurement, IdentifyConfig};
//! use arclab::identify::data::measurement::parse_csv;
//! use arclab::{sim::export::write_trace_csv, teach::presets::config_for};
//!
//! let mut config = config_for("paper-high-speed", "pid-ff")?;
//! config.trajectory = arclab::sim::trajectory::TrajectoryConfig::Sweep {
//!     start_m: -0.05, amplitude_m: 0.05, f_start_hz: 0.15, f_end_hz: 3.0, sweep_s: 8.0, dwell_s: 0.5,
//! };
//! arclab::sim::settings::apply_set(&mut config, "rig.cogging.pitch_m=0.03")?;
//! let (trace, _) = arclab::sim::run::simulate(config)?;
//! let mut csv = Vec::new();
//! write_trace_csv(&trace, &[], &mut csv)?;
//!
//! // From here on only the CSV is known.
//! let m = parse_csv(std::str::from_utf8(&csv).expect("utf-8"))?;
//! let id = IdentifyConfig::default();
//! let signals = prepare_measurement(&m, &id)?;
//! let (model, fit) = fit_effects(&signals, &[], &id)?; // inertia + viscous + Coulomb
//! let mass = fit.params[&arclab::identify::Param::MASS];
//! assert!((mass - 0.12).abs() < 0.006, "mass {mass}");
//!
//! let diagnosis = diagnose(&signals, &model, id.folds)?;
//! assert_eq!(diagnosis.verdict, Some(arclab::identify::EffectKind::Cogging));
//! let cogging = &diagnosis.candidates[0];
//! assert!(cogging.explained_fraction > 0.9); // of the held-out residual power
//! assert!((cogging.params[&arclab::identify::Param(&arclab::effects::cogging::PITCH)] - 0.03).abs() < 0.5e-3);
//! assert!((cogging.params[&arclab::identify::Param(&arclab::effects::cogging::AMPLITUDE)] - 0.08).abs() < 0.008); // the typical instance
//! # Ok::<(), arclab::Error>(())
//! ```
//!
//! ## Map
//!
//! - [`sim`]: the simulator: the stage ([`sim::plant`]: mass, effects, amplifier, its
//!   integrator), the encoder ([`sim::sensor`]), references ([`sim::trajectory`]), the
//!   controllers behind one trait ([`sim::control`]), the sampled-data loop
//!   ([`sim::run`]) and its record ([`sim::trace`]), the paper's figures
//!   ([`sim::metrics`]), `key=value` edits ([`sim::settings`]);
//! - [`effects`]: the force effects, one file each, and the one list of them;
//! - [`identify`]: model against measurement: the measurement and its checks
//!   ([`identify::data`]), the fitted model ([`identify::model`]), which effect is
//!   missing ([`identify::diagnosis`]), separating experiments
//!   ([`identify::experiments`]), the model page's views ([`identify::views`]), and the
//!   pipeline that owns them ([`identify::session`]);
//! - [`teach`]: the paper's runs as presets, lessons, mystery rigs;
//! - [`describe`](mod@describe): the core's description for the pages; [`bindings`]: the wasm
//!   bindings, one per page.

#![warn(missing_docs)]

pub mod bindings;
pub mod decimate;
pub mod describe;
pub mod effects;
pub mod error;
pub mod identify;
pub mod math;
pub mod sim;
pub mod teach;

pub use error::{Error, Result};
