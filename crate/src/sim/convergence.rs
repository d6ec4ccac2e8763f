//! Did the parameter estimates converge, and could they? Persistent excitation decides.
//!
//! Near the truth, with the `p` loop fast against the adaptation (`m p' = -ks p -
//! phi^T theta~`, so `p ~ -phi^T theta~ / ks`), the projection-free law
//! `theta^' = Gamma phi p` becomes `theta~' = -(Gamma / ks) phi phi^T theta~`: the
//! estimates converge at the rates of `Gamma R / ks`, `R = mean(phi phi^T)` over the run.
//! An estimate is excited as far as its regressor is not a combination of the others:
//! its share of `R` is the Schur complement `s_i = 1 / (R^-1)_ii` (0 when the regressor
//! is collinear with the others, as `-yd'` and `-Sf(yd')` nearly are on a trapezoid at one
//! speed), so its time constant is `tau_i = ks / (Gamma_i s_i)`.
//!
//! Each estimate of the run is then:
//! - **not excited** when the run lasts less than three `tau_i` (the estimate stays near
//!   where it started, right or wrong, whatever the run);
//! - **converged** when it is excited and moved by less than 2 % of its projection
//!   range over the last third of the run;
//! - **settling** otherwise;
//! - **frozen by saturation** when a tenth or more of its excitation came while the
//!   amplifier clipped the command (adaptation stops then): it stopped moving because it
//!   was not allowed to, not because it arrived.
//!
//! Computed from the record of the run: the regressor `phi_d = [-yd'', -yd', -Sf(yd'), 1]`
//! of DCARC (and DRC, AC), `[1]` (D0 alone) of ARC-LuGre.

use nalgebra::{DMatrix, SVD};
use serde::Serialize;

use crate::math::SignShape;
use crate::sim::control::ControllerConfig;
use crate::sim::run::{SimConfig, Trace};

/// The run must last this many time constants for an estimate to count as excited.
pub const EXCITED_TIME_CONSTANTS: f64 = 3.0;

/// Largest change over the last third of the run, as a fraction of the projection range,
/// for an excited estimate to count as converged.
pub const CONVERGED_DRIFT_OF_RANGE: f64 = 0.02;

/// What became of one estimate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum EstimateStatus {
    /// Excited, and it has stopped moving.
    Converged,
    /// Excited, still moving.
    Settling,
    /// The run does not excite it enough to converge.
    NotExcited,
    /// Its adaptation rate is zero (DRC), or the controller does not adapt it.
    NotAdapted,
    /// Excited, but a tenth or more of its excitation came while the amplifier clipped
    /// and adaptation was frozen: it stopped, it did not converge.
    Frozen,
}

impl EstimateStatus {
    /// The status in words, as the page shows it.
    pub fn label(&self) -> &'static str {
        match self {
            EstimateStatus::Converged => "converged",
            EstimateStatus::Settling => "settling",
            EstimateStatus::NotExcited => "not excited",
            EstimateStatus::NotAdapted => "not adapted",
            EstimateStatus::Frozen => "frozen by saturation",
        }
    }
}

/// One estimate's convergence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EstimateConvergence {
    /// Name with unit, as the controller names it.
    pub name: String,
    /// The status.
    pub status: EstimateStatus,
    /// Time constant of its adaptation on this run \[s\] (`None`: never converges).
    pub time_constant_s: Option<f64>,
    /// Its value at the end of the run.
    pub final_value: f64,
    /// Its change over the last third of the run.
    pub drift: f64,
    /// One sentence, computed from the run.
    pub message: String,
}

/// What the controller adapts: rates, projection ranges, `ks`, and the regressor's sign
/// shape (`None`: the regressor is `[1]`, D0 alone).
struct Law {
    gamma: Vec<f64>,
    range: Vec<f64>,
    ks: f64,
    shape: Option<SignShape>,
}

impl Law {
    /// `phi_d = [-yd'', -yd', -Sf(yd'), 1]` of DCARC, or `[1]` of ARC-LuGre, at sample `k`.
    fn regressor(&self, t: &Trace, k: usize) -> Vec<f64> {
        match self.shape {
            Some(sf) => vec![-t.ad_mps2[k], -t.vd_mps[k], -sf.eval(t.vd_mps[k]), 1.0],
            None => vec![1.0],
        }
    }
}

fn law(c: &ControllerConfig) -> Option<Law> {
    match c {
        ControllerConfig::Dcarc(g) | ControllerConfig::Ac(g) | ControllerConfig::Drc(g) => Some(Law {
            // DRC keeps theta^(0): nothing adapts.
            gamma: if matches!(c, ControllerConfig::Drc(_)) { vec![0.0; 4] } else { g.gamma.to_vec() },
            range: g.theta_max.iter().zip(g.theta_min).map(|(hi, lo)| hi - lo).collect(),
            ks: g.ks1_v_s_per_m + g.ks2_v_s_per_m,
            shape: Some(g.shape),
        }),
        ControllerConfig::ArcLugre(g) => Some(Law {
            gamma: vec![g.gamma_d],
            range: vec![g.d0_max_v - g.d0_min_v],
            ks: g.ks1_v_s_per_m + g.ks2_v_s_per_m,
            shape: None,
        }),
        _ => None,
    }
}

/// The share of `R` that belongs to regressor `i` alone: `1 / (R^-1)_ii`, through the
/// pseudo-inverse so collinear regressors give 0 instead of a failure.
fn schur_shares(r: &DMatrix<f64>) -> Vec<f64> {
    let n = r.nrows();
    let scale = (0..n).map(|i| r[(i, i)]).fold(0.0, f64::max);
    if scale <= 0.0 {
        return vec![0.0; n];
    }
    let svd = SVD::new(r.clone(), true, true);
    let Ok(pinv) = svd.pseudo_inverse(1e-9 * scale) else {
        return vec![0.0; n];
    };
    (0..n)
        .map(|i| {
            let d = pinv[(i, i)];
            if d > 0.0 && d.is_finite() {
                (1.0 / d).min(r[(i, i)])
            } else {
                0.0
            }
        })
        .collect()
}

/// Assesses every estimate of a run (empty for controllers that adapt nothing).
pub fn assess(trace: &Trace, config: &SimConfig) -> Vec<EstimateConvergence> {
    let Some(law) = law(&config.controller) else {
        return Vec::new();
    };
    let n = trace.len();
    let dim = law.gamma.len();
    if n < 3 || trace.estimates.len() != dim {
        return Vec::new();
    }
    let mut r = DMatrix::<f64>::zeros(dim, dim);
    // The excitation each regressor had while adaptation was frozen (see
    // `LoopContext::saturates`): it counts for nothing in `r`.
    let mut lost = vec![0.0; dim];
    for k in 0..n {
        let phi = law.regressor(trace, k);
        if trace.saturated.get(k).is_some_and(|s| *s > 0.5) {
            for i in 0..dim {
                lost[i] += phi[i] * phi[i];
            }
            continue;
        }
        for i in 0..dim {
            for j in 0..dim {
                r[(i, j)] += phi[i] * phi[j];
            }
        }
    }
    let lost_share: Vec<f64> = (0..dim)
        .map(|i| {
            let total = r[(i, i)] + lost[i];
            if total > 0.0 {
                lost[i] / total
            } else {
                0.0
            }
        })
        .collect();
    // A rate per second of the run: saturated samples add nothing.
    r /= n as f64;
    let shares = schur_shares(&r);
    let duration = trace.t_s[n - 1] - trace.t_s[0];
    let third = n - n / 3;
    (0..dim)
        .map(|i| {
            let col = &trace.estimates[i];
            let final_value = col[n - 1];
            let drift = final_value - col[third.min(n - 1)];
            let name = trace.estimate_names.get(i).cloned().unwrap_or_default();
            let rate = law.gamma[i] * shares[i] / law.ks;
            let tau = (rate > 0.0).then_some(1.0 / rate);
            let status = if law.gamma[i] <= 0.0 {
                EstimateStatus::NotAdapted
            } else {
                match tau {
                    Some(t) if duration >= EXCITED_TIME_CONSTANTS * t => {
                        if lost_share[i] >= 0.1 {
                            EstimateStatus::Frozen
                        } else if drift.abs() <= CONVERGED_DRIFT_OF_RANGE * law.range[i] {
                            EstimateStatus::Converged
                        } else {
                            EstimateStatus::Settling
                        }
                    }
                    _ => EstimateStatus::NotExcited,
                }
            };
            let message = match (status, tau) {
                (EstimateStatus::NotAdapted, _) => format!("{name}: not adapted (its rate is 0)"),
                (EstimateStatus::Frozen, _) => format!(
                    "{name}: frozen by saturation at {final_value:.4}: {:.0} % of its excitation came while the amplifier clipped and adaptation was stopped; it did not converge",
                    lost_share[i] * 100.0
                ),
                (EstimateStatus::NotExcited, Some(t)) => format!(
                    "{name}: not excited: this run gives it a time constant of {} against a {duration:.2} s run; it stays near its start ({final_value:.4})",
                    seconds(t)
                ),
                (EstimateStatus::NotExcited, None) => format!(
                    "{name}: not excited: its regressor is a combination of the others on this run; it stays near its start ({final_value:.4})"
                ),
                (s, Some(t)) => format!(
                    "{name}: {} at {final_value:.4} (time constant {} on this run, {:.0} of them; moved {} of its projection range over the last third)",
                    s.label(),
                    seconds(t),
                    duration / t,
                    percent(drift, law.range[i])
                ),
                (s, None) => format!("{name}: {}", s.label()),
            };
            EstimateConvergence { name, status, time_constant_s: tau, final_value, drift, message }
        })
        .collect()
}

/// A time constant in words: ms below a second, whole seconds from 100 s, and "over 3 h"
/// beyond 10^4 s (an estimate no run of a lecture's length excites; never 3.49e9 s).
fn seconds(t: f64) -> String {
    if t >= 1e4 {
        "over 3 h".to_string()
    } else if t >= 100.0 {
        format!("{t:.0} s")
    } else if t >= 1.0 {
        format!("{t:.1} s")
    } else {
        format!("{:.0} ms", t * 1e3)
    }
}

/// A change as a signed percentage of a range, with sensible digits ("+0.012 %").
fn percent(change: f64, range: f64) -> String {
    if range <= 0.0 {
        return "an unknown share".to_string();
    }
    let p = change / range * 100.0;
    let digits = if p.abs() >= 10.0 {
        1
    } else if p.abs() >= 0.1 {
        2
    } else {
        4
    };
    format!("{p:+.digits$} %").replace('-', "−")
}
