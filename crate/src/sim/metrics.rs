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
//! - `steady_stop_error_m`: max |e| over the last `steady_window_s` of every stop (the
//!   paper's "steady-state error when the system comes to a stop"): once the loop's slowest
//!   transient is over. DCARC's `D0^` picks up the holding force that `Af^ Sf(yd')` drops
//!   when `yd'` reaches 0 with the time constant `ks / Gamma_4` (0.3 s at the paper's
//!   gains), so 0.2 s after the stop it is still settling;
//! - `rms_error_m`: RMS of e over the whole run;
//! - `rms_control_v` and `max_control_v`: control effort, as commanded;
//!   `max_applied_control_v`: the largest input the amplifier gave (after its limit);
//! - `saturated_s`, `first_saturation_s`: how long, and from when, the command exceeded
//!   the amplifier's limit (the `saturated` column of the record).
//!
//! `e` is the measured tracking error, as in the paper's plots. Figures whose phase
//! does not occur (a sine has no constant-velocity part) are `None`.

use serde::{Deserialize, Serialize};

use crate::error::{check_non_negative, Result};
use crate::sim::trace::Trace;
use crate::sim::trajectory::Phase;

/// How the figures are computed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MetricsConfig {
    /// Time after the reference stops before the error counts as settled \[s\].
    pub settle_time_s: f64,
    /// Time after the constant-velocity part begins before its error counts \[s\].
    #[serde(default = "default_cruise_transient")]
    pub cruise_transient_s: f64,
    /// Length of the end of each stop over which the steady-state error counts \[s\].
    #[serde(default = "default_steady_window")]
    pub steady_window_s: f64,
}

fn default_steady_window() -> f64 {
    0.2
}

fn default_cruise_transient() -> f64 {
    0.02
}

impl Default for MetricsConfig {
    fn default() -> Self {
        MetricsConfig {
            settle_time_s: 0.1,
            cruise_transient_s: default_cruise_transient(),
            steady_window_s: default_steady_window(),
        }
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
        check_non_negative("metrics.steady_window_s", self.steady_window_s)?;
        Ok(())
    }
}

/// The figures of one run.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Metrics {
    /// Max |e| over the motion \[m\].
    pub max_error_m: Option<f64>,
    /// Max |e| at constant velocity, after the cruise transient \[m\].
    pub constant_velocity_error_m: Option<f64>,
    /// Max |e| over the whole constant-velocity part \[m\].
    pub constant_velocity_full_error_m: Option<f64>,
    /// Max |e| once settled after a stop \[m\].
    pub settled_error_m: Option<f64>,
    /// Max |e| over the last `steady_window_s` of every stop \[m\].
    pub steady_stop_error_m: Option<f64>,
    /// RMS of e over the run \[m\].
    pub rms_error_m: Option<f64>,
    /// RMS of the control command \[V\].
    pub rms_control_v: Option<f64>,
    /// Max |u| as commanded \[V\].
    pub max_control_v: Option<f64>,
    /// Max |u| the amplifier applied \[V\].
    pub max_applied_control_v: Option<f64>,
    /// Time the command spent beyond the amplifier's limit \[s\].
    pub saturated_s: f64,
    /// First time the command exceeded the limit \[s\] (`None`: never).
    pub first_saturation_s: Option<f64>,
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
        let t0 = trace.t_s.get(start).copied().unwrap_or(f64::INFINITY);
        Self::compute_window(trace, cfg, t0, f64::INFINITY)
    }

    /// Computes the figures over the samples with `t0_s <= t <= t1_s` (a zoomed window,
    /// or "after the payload changed"). Phases are followed over the whole record, so a
    /// stop or a cruise that began before `t0_s` keeps its own start time.
    pub fn compute_window(trace: &Trace, cfg: &MetricsConfig, t0_s: f64, t1_s: f64) -> Metrics {
        let mut m = Metrics::default();
        let (mut se2, mut su2) = (0.0, 0.0);
        let dwell = Phase::Dwell.code();
        let cruise = Phase::Cruise.code();
        let n = trace.len();
        let ts = if n > 1 { trace.t_s[1] - trace.t_s[0] } else { 0.0 };
        let dwell_ends = dwell_end_times(trace);
        let mut stop_time: Option<f64> = None;
        let mut cruise_time: Option<f64> = None;
        let mut stop_index = 0usize;
        for k in 0..n {
            let ph = trace.phase[k];
            let t = trace.t_s[k];
            if ph == dwell {
                if stop_time.is_none() {
                    stop_time = Some(t);
                }
            } else if stop_time.take().is_some() {
                stop_index += 1;
            }
            if ph == cruise {
                if cruise_time.is_none() {
                    cruise_time = Some(t);
                }
            } else {
                cruise_time = None;
            }
            if t < t0_s || t > t1_s {
                continue;
            }
            let e = trace.e_m[k].abs();
            let u = trace.u_v[k];
            se2 += e * e;
            su2 += u * u;
            m.max_control_v = max_opt(m.max_control_v, u.abs());
            if let Some(ua) = trace.u_applied_v.get(k) {
                m.max_applied_control_v = max_opt(m.max_applied_control_v, ua.abs());
            }
            if trace.saturated.get(k).is_some_and(|s| *s > 0.5) {
                m.saturated_s += ts;
                m.first_saturation_s.get_or_insert(t);
            }
            if ph != dwell {
                m.max_error_m = max_opt(m.max_error_m, e);
            }
            if let Some(tc) = cruise_time {
                m.constant_velocity_full_error_m = max_opt(m.constant_velocity_full_error_m, e);
                if t - tc >= cfg.cruise_transient_s {
                    m.constant_velocity_error_m = max_opt(m.constant_velocity_error_m, e);
                }
            }
            if let Some(ts0) = stop_time {
                if t - ts0 >= cfg.settle_time_s {
                    m.settled_error_m = max_opt(m.settled_error_m, e);
                }
                let end = dwell_ends.get(stop_index).copied().unwrap_or(f64::INFINITY);
                // Only stops long enough to hold a settle time and a steady window.
                if end - ts0 >= cfg.settle_time_s + cfg.steady_window_s && end - t <= cfg.steady_window_s {
                    m.steady_stop_error_m = max_opt(m.steady_stop_error_m, e);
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

/// The time of the last sample of every stop (dwell), in order; a stop still running at
/// the end of the record ends at its last sample.
fn dwell_end_times(trace: &Trace) -> Vec<f64> {
    let dwell = Phase::Dwell.code();
    let mut ends = Vec::new();
    let mut in_dwell = false;
    for (k, ph) in trace.phase.iter().enumerate() {
        let d = *ph == dwell;
        if in_dwell && !d {
            ends.push(trace.t_s[k - 1]);
        }
        in_dwell = d;
    }
    if in_dwell {
        if let Some(t) = trace.t_s.last() {
            ends.push(*t);
        }
    }
    ends
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 1 kHz record: accelerate 0-0.1 s, cruise 0.1-0.3 s, decelerate 0.3-0.4 s,
    /// dwell 0.4-0.6 s; error 0.1 um everywhere except the marked samples.
    fn record() -> Trace {
        let mut t = Trace::default();
        for k in 0..600 {
            let ts = k as f64 * 1e-3;
            let phase = match k {
                0..=99 => Phase::Accel,
                100..=299 => Phase::Cruise,
                300..=399 => Phase::Decel,
                _ => Phase::Dwell,
            };
            let e = match k {
                50 => -5e-6,  // accelerating
                105 => 3e-6,  // cruise, inside the 20 ms transient
                200 => -1e-6, // cruise, after it
                450 => 2e-6,  // stopped, within the 0.1 s settle time
                550 => -4e-7, // settled
                _ => 1e-7,
            };
            t.t_s.push(ts);
            t.phase.push(phase.code());
            t.e_m.push(e);
            t.u_v.push(if k == 10 { -7.0 } else { 1.0 });
        }
        t
    }

    #[test]
    fn figures_follow_the_phases() {
        let m = Metrics::compute(&record(), &MetricsConfig::default());
        assert_eq!(m.max_error_m, Some(5e-6), "max over the motion");
        assert_eq!(m.constant_velocity_full_error_m, Some(3e-6), "whole cruise");
        assert_eq!(m.constant_velocity_error_m, Some(1e-6), "cruise after its transient");
        assert_eq!(m.settled_error_m, Some(4e-7), "stopped for 0.1 s");
        assert_eq!(m.max_control_v, Some(7.0));
        assert_eq!(m.samples, 600);
        let e2 = 595.0 * 1e-14 + 25e-12 + 9e-12 + 1e-12 + 4e-12 + 0.16e-12;
        let rms = (e2 / 600.0f64).sqrt();
        assert!((m.rms_error_m.expect("rms") - rms).abs() < 1e-15, "rms {:?} vs {rms}", m.rms_error_m);
        let u_rms = ((599.0 + 49.0) / 600.0f64).sqrt();
        assert!((m.rms_control_v.expect("effort") - u_rms).abs() < 1e-12);
    }

    #[test]
    fn absent_phases_give_none_and_start_skips_samples() {
        let mut t = record();
        t.phase.iter_mut().for_each(|p| *p = Phase::Moving.code());
        let m = Metrics::compute(&t, &MetricsConfig::default());
        assert_eq!((m.constant_velocity_error_m, m.settled_error_m), (None, None));
        assert_eq!(m.max_error_m, Some(5e-6));
        let late = Metrics::compute_from(&record(), &MetricsConfig::default(), 300);
        assert_eq!(late.samples, 300);
        assert_eq!(late.max_error_m, Some(1e-7), "only the deceleration moves after sample 300");
        assert_eq!(late.settled_error_m, Some(4e-7), "the stop began before `start` and still counts");
    }
}
