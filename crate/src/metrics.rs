//! The paper's figures of merit, computed from a record.
//!
//! - `max_error_m`: max |e| while the reference moves (accelerating, cruising,
//!   decelerating);
//! - `constant_velocity_error_m`: max |e| during the constant-velocity part, once
//!   `cruise_transient_s` has passed since it began. With a backward-difference velocity
//!   the estimate lags by half a sample, so during acceleration `a` the loop holds an
//!   error of about `a Ts / (2 k1)` (11 um at 45 m/s^2, 5 kHz, k1 = 400); it decays with
//!   `1/k1` once the cruise starts. `constant_velocity_full_error_m` keeps that decay in;
//! - `settled_error_m`: max |e| at a stop, once `settle_time_s` has passed since the
//!   reference stopped;
//! - `rms_error_m`: RMS of e over the whole run;
//! - `rms_control_v` and `max_control_v`: control effort.
//!
//! `e` is the measured tracking error, as in the paper's plots. Figures whose phase
//! does not occur (a sine has no constant-velocity part) are `None`.

use serde::{Deserialize, Serialize};

use crate::error::{check_non_negative, Result};
use crate::sim::Trace;
use crate::trajectory::Phase;

/// How the figures are computed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MetricsConfig {
    /// Time after the reference stops before the error counts as settled [s].
    pub settle_time_s: f64,
    /// Time after the constant-velocity part begins before its error counts [s].
    #[serde(default = "default_cruise_transient")]
    pub cruise_transient_s: f64,
}

fn default_cruise_transient() -> f64 {
    0.02
}

impl Default for MetricsConfig {
    fn default() -> Self {
        MetricsConfig { settle_time_s: 0.1, cruise_transient_s: default_cruise_transient() }
    }
}

impl MetricsConfig {
    /// Checks the settings.
    ///
    /// # Errors
    /// A negative or non-finite settle time.
    pub fn validate(&self) -> Result<()> {
        check_non_negative("metrics.settle_time_s", self.settle_time_s)?;
        check_non_negative("metrics.cruise_transient_s", self.cruise_transient_s)?;
        Ok(())
    }
}

/// The figures of one run.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Metrics {
    /// Max |e| over the motion [m].
    pub max_error_m: Option<f64>,
    /// Max |e| at constant velocity, after the cruise transient [m].
    pub constant_velocity_error_m: Option<f64>,
    /// Max |e| over the whole constant-velocity part [m].
    pub constant_velocity_full_error_m: Option<f64>,
    /// Max |e| once settled after a stop [m].
    pub settled_error_m: Option<f64>,
    /// RMS of e over the run [m].
    pub rms_error_m: Option<f64>,
    /// RMS of the control command [V].
    pub rms_control_v: Option<f64>,
    /// Max |u| [V].
    pub max_control_v: Option<f64>,
    /// Samples the figures were computed from.
    pub samples: usize,
}

fn max_opt(acc: Option<f64>, v: f64) -> Option<f64> {
    Some(acc.map_or(v, |a| a.max(v)))
}

impl Metrics {
    /// Computes the figures of `trace` (all of it, or what has been run so far).
    pub fn compute(trace: &Trace, cfg: &MetricsConfig) -> Metrics {
        Self::compute_from(trace, cfg, 0)
    }

    /// Computes the figures from sample `start` on (for example the last half of a run).
    pub fn compute_from(trace: &Trace, cfg: &MetricsConfig, start: usize) -> Metrics {
        let mut m = Metrics::default();
        let (mut se2, mut su2) = (0.0, 0.0);
        let dwell = Phase::Dwell.code();
        let cruise = Phase::Cruise.code();
        let mut stop_time: Option<f64> = None;
        let mut cruise_time: Option<f64> = None;
        let n = trace.len();
        for k in 0..n {
            let ph = trace.phase[k];
            let t = trace.t_s[k];
            if ph == dwell {
                if stop_time.is_none() {
                    stop_time = Some(t);
                }
            } else {
                stop_time = None;
            }
            if ph == cruise {
                if cruise_time.is_none() {
                    cruise_time = Some(t);
                }
            } else {
                cruise_time = None;
            }
            if k < start {
                continue;
            }
            let e = trace.e_m[k].abs();
            let u = trace.u_v[k];
            se2 += e * e;
            su2 += u * u;
            m.max_control_v = max_opt(m.max_control_v, u.abs());
            if ph != dwell {
                m.max_error_m = max_opt(m.max_error_m, e);
            }
            if let Some(tc) = cruise_time {
                m.constant_velocity_full_error_m = max_opt(m.constant_velocity_full_error_m, e);
                if t - tc >= cfg.cruise_transient_s {
                    m.constant_velocity_error_m = max_opt(m.constant_velocity_error_m, e);
                }
            }
            if let Some(ts) = stop_time {
                if t - ts >= cfg.settle_time_s {
                    m.settled_error_m = max_opt(m.settled_error_m, e);
                }
            }
            m.samples += 1;
        }
        if m.samples > 0 {
            m.rms_error_m = Some((se2 / m.samples as f64).sqrt());
            m.rms_control_v = Some((su2 / m.samples as f64).sqrt());
        }
        m
    }
}
