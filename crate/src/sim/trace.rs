//! The record of a run: one entry per sample in every column, named for the page, the
//! CLI and the figures ([`Trace::column`]).

use crate::error::{Error, Result};
use crate::sim::control::MAX_TERMS;

/// The record of a run, one entry per sample in every column.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trace {
    /// Sample time \[s\].
    pub t_s: Vec<f64>,
    /// Reference position \[m\].
    pub yd_m: Vec<f64>,
    /// Reference velocity [m/s].
    pub vd_mps: Vec<f64>,
    /// Reference acceleration [m/s^2].
    pub ad_mps2: Vec<f64>,
    /// Trajectory phase code (see [`crate::sim::trajectory::Phase::code`]).
    pub phase: Vec<f64>,
    /// True position \[m\].
    pub x_m: Vec<f64>,
    /// True velocity [m/s].
    pub v_mps: Vec<f64>,
    /// Measured position \[m\].
    pub x_meas_m: Vec<f64>,
    /// Estimated velocity the controller used [m/s].
    pub v_meas_mps: Vec<f64>,
    /// Tracking error as measured, `x_meas - yd` \[m\] (what the paper plots).
    pub e_m: Vec<f64>,
    /// True tracking error `x - yd` \[m\].
    pub e_true_m: Vec<f64>,
    /// Control command \[V\] (before saturation).
    pub u_v: Vec<f64>,
    /// Input the motor applied over the last sub-step before the sample, after the
    /// saturation and the current loop \[V\]: where it differs from `u_v`, the amplifier
    /// clipped or the current lagged.
    pub u_applied_v: Vec<f64>,
    /// 1 where the command exceeded the amplifier's limit (the amplifier clipped it), else 0.
    pub saturated: Vec<f64>,
    /// Control terms, named by `term_names`.
    pub terms: [Vec<f64>; MAX_TERMS],
    /// Parameter estimates, named by `estimate_names`.
    pub estimates: Vec<Vec<f64>>,
    /// LuGre bristle deflection of the rig \[m\] (0 without LuGre).
    pub z_m: Vec<f64>,
    /// Friction-state estimate \[m\] (0 for controllers without an observer).
    pub z_hat_m: Vec<f64>,
    /// Friction force `f` over the last sub-step before the sample \[V\].
    pub friction_v: Vec<f64>,
    /// Other forces `D` over the last sub-step before the sample \[V\].
    pub disturbance_v: Vec<f64>,
    /// Names of `terms` with units.
    pub term_names: Vec<String>,
    /// Names of `estimates` with units.
    pub estimate_names: Vec<String>,
}

impl Trace {
    pub(crate) fn with_capacity(n: usize, terms: &[&str], estimates: &[&str]) -> Self {
        let col = || Vec::with_capacity(n);
        Trace {
            t_s: col(),
            yd_m: col(),
            vd_mps: col(),
            ad_mps2: col(),
            phase: col(),
            x_m: col(),
            v_mps: col(),
            x_meas_m: col(),
            v_meas_mps: col(),
            e_m: col(),
            e_true_m: col(),
            u_v: col(),
            u_applied_v: col(),
            saturated: col(),
            terms: [col(), col(), col(), col()],
            estimates: estimates.iter().map(|_| col()).collect(),
            z_m: col(),
            z_hat_m: col(),
            friction_v: col(),
            disturbance_v: col(),
            term_names: terms.iter().map(|s| s.to_string()).collect(),
            estimate_names: estimates.iter().map(|s| s.to_string()).collect(),
        }
    }

    /// Number of samples recorded.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// True when nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// The columns of a trace by name: `t`, `yd`, `vd`, `ad`, `phase`, `x`, `v`, `x_meas`,
    /// `v_meas`, `e`, `e_true`, `u`, `u_applied`, `saturated`, `term0`..`term3`, `est0`..`est3`, `z`, `z_hat`,
    /// `friction`, `disturbance`.
    ///
    /// # Errors
    /// An unknown name.
    pub fn column(&self, name: &str) -> Result<&[f64]> {
        let t = self;
        let col = match name {
            "t" => &t.t_s,
            "yd" => &t.yd_m,
            "vd" => &t.vd_mps,
            "ad" => &t.ad_mps2,
            "phase" => &t.phase,
            "x" => &t.x_m,
            "v" => &t.v_mps,
            "x_meas" => &t.x_meas_m,
            "v_meas" => &t.v_meas_mps,
            "e" => &t.e_m,
            "e_true" => &t.e_true_m,
            "u" => &t.u_v,
            "u_applied" => &t.u_applied_v,
            "saturated" => &t.saturated,
            "term0" => &t.terms[0],
            "term1" => &t.terms[1],
            "term2" => &t.terms[2],
            "term3" => &t.terms[3],
            "z" => &t.z_m,
            "z_hat" => &t.z_hat_m,
            "friction" => &t.friction_v,
            "disturbance" => &t.disturbance_v,
            other => {
                let idx = other.strip_prefix("est").and_then(|s| s.parse::<usize>().ok());
                match idx.and_then(|i| t.estimates.get(i)) {
                    Some(c) => c,
                    None => {
                        return Err(Error::unknown(
                            "column",
                            other,
                            &[
                                "t",
                                "yd",
                                "vd",
                                "ad",
                                "phase",
                                "x",
                                "v",
                                "x_meas",
                                "v_meas",
                                "e",
                                "e_true",
                                "u",
                                "u_applied",
                                "saturated",
                                "term0",
                                "term1",
                                "term2",
                                "term3",
                                "est0..est3",
                                "z",
                                "z_hat",
                                "friction",
                                "disturbance",
                            ],
                        ))
                    }
                }
            }
        };
        Ok(col.as_slice())
    }
}
