//! PID with filtered derivative and anti-windup, optionally with fixed model
//! feed-forward (`pid-ff`).
//!
//! ```text
//! u = -(kp e + ki integral(e) + kd e'_f) + ff,   ff = m0 yd'' + B0 yd' + Af0 Sf(yd')
//! ```
//!
//! `e'_f` is the error rate (sensor velocity minus `yd'`) through a first-order low-pass.
//! Anti-windup: the integrator is frozen while the command is saturated and the error
//! would push it further into saturation (conditional integration), and the integral
//! term is clamped to `integral_limit_v`.

use serde::{Deserialize, Serialize};

use crate::error::{check_non_negative, Result};
use crate::math::SignShape;
use crate::sim::control::{
    error_and_p, wrong_kind, ControlOutput, Controller, ControllerConfig, LoopContext,
};
use crate::sim::sensor::Measurement;
use crate::sim::trajectory::RefSample;

/// PID gains.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PidGains {
    /// Proportional gain [V/m].
    pub kp_v_per_m: f64,
    /// Integral gain [V/(m s)].
    pub ki_v_per_m_s: f64,
    /// Derivative gain [V/(m/s)].
    pub kd_v_s_per_m: f64,
    /// Cut-off of the derivative's first-order low-pass \[Hz\]; 0: unfiltered.
    pub derivative_cutoff_hz: f64,
    /// Largest magnitude of the integral term \[V\].
    pub integral_limit_v: f64,
}

impl Default for PidGains {
    /// The rule's gains ([`PidGains::same_bandwidth`]) for the paper's ARC loop,
    /// `k1 = 400 1/s`, `ks = 600 V/(m/s)`: `kp = 240000 V/m`, `kd = 600 V/(m/s)`,
    /// `ki = 2.4e7 V/(m s)`, derivative filtered at 2 kHz.
    fn default() -> Self {
        PidGains::same_bandwidth(400.0, 600.0)
    }
}

/// Where the rule puts PID's integral zero, as a fraction of the error bandwidth `k1`.
pub const PID_INTEGRAL_CORNER_OF_K1: f64 = 0.25;

/// The rule behind PID's default gains, in words (shown on the page beside the gains).
pub const PID_RULE: &str = "PID gets the ARC loop's own feedback: uₛ = −kₛ p with p = e' + k₁ e is the PD law kp = kₛ k₁, kd = kₛ (same closed-loop bandwidth: e falls with k₁, p with kₛ/m); the integral adds a zero at k₁/4 (ki = kp k₁/4), a quarter of the error bandwidth, so it removes steady errors without eating the phase margin. PID + FF adds the nominal model (m0, B0, Af0 = DCARC's initial estimates) as fixed feed-forward.";

impl PidGains {
    /// The stated rule ([`PID_RULE`]): the PD part of the ARC loop with error bandwidth
    /// `k1_per_s` and feedback gain `ks_v_s_per_m` (`kp = ks k1`, `kd = ks`), an integral
    /// zero at `k1/4` (`ki = kp k1 / 4`), the derivative filtered at 2 kHz and the
    /// integral term limited to 5 V.
    pub fn same_bandwidth(k1_per_s: f64, ks_v_s_per_m: f64) -> PidGains {
        let kp = ks_v_s_per_m * k1_per_s;
        PidGains {
            kp_v_per_m: kp,
            ki_v_per_m_s: kp * k1_per_s * PID_INTEGRAL_CORNER_OF_K1,
            kd_v_s_per_m: ks_v_s_per_m,
            derivative_cutoff_hz: 2000.0,
            integral_limit_v: 5.0,
        }
    }

    /// Checks the gains.
    ///
    /// # Errors
    /// A negative or non-finite gain, named `controller.<gain>`.
    pub fn validate(&self, prefix: &str) -> Result<()> {
        check_non_negative(&format!("{prefix}kp_v_per_m"), self.kp_v_per_m)?;
        check_non_negative(&format!("{prefix}ki_v_per_m_s"), self.ki_v_per_m_s)?;
        check_non_negative(&format!("{prefix}kd_v_s_per_m"), self.kd_v_s_per_m)?;
        check_non_negative(&format!("{prefix}derivative_cutoff_hz"), self.derivative_cutoff_hz)?;
        check_non_negative(&format!("{prefix}integral_limit_v"), self.integral_limit_v)?;
        Ok(())
    }
}

/// PID plus a fixed feed-forward from nominal model parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PidFfGains {
    /// The feedback part.
    #[serde(flatten)]
    pub pid: PidGains,
    /// Nominal mass for the feed-forward [V/(m/s^2)].
    pub ff_mass_v_s2_per_m: f64,
    /// Nominal viscous coefficient [V/(m/s)].
    pub ff_viscous_v_s_per_m: f64,
    /// Nominal Coulomb level \[V\].
    pub ff_coulomb_v: f64,
    /// Sign shape used on `yd'`.
    pub shape: SignShape,
}

impl Default for PidFfGains {
    /// The DCARC's initial estimates `theta^(0) = [0.12, 0.16, 0.15]` as fixed
    /// feed-forward.
    fn default() -> Self {
        PidFfGains {
            pid: PidGains::default(),
            ff_mass_v_s2_per_m: 0.12,
            ff_viscous_v_s_per_m: 0.16,
            ff_coulomb_v: 0.15,
            shape: SignShape::Tanh { eps_mps: 1e-5 },
        }
    }
}

impl PidFfGains {
    /// Checks the gains.
    ///
    /// # Errors
    /// A negative or non-finite gain, named `controller.<gain>`.
    pub fn validate(&self, prefix: &str) -> Result<()> {
        self.pid.validate(prefix)?;
        check_non_negative(&format!("{prefix}ff_mass_v_s2_per_m"), self.ff_mass_v_s2_per_m)?;
        check_non_negative(&format!("{prefix}ff_viscous_v_s_per_m"), self.ff_viscous_v_s_per_m)?;
        check_non_negative(&format!("{prefix}ff_coulomb_v"), self.ff_coulomb_v)?;
        self.shape.validate(&format!("{prefix}shape"))
    }
}

/// A PID controller (with feed-forward when built as `pid-ff`).
#[derive(Debug, Clone)]
pub struct Pid {
    gains: PidGains,
    ff: Option<PidFfGains>,
    ctx: LoopContext,
    alpha: f64,
    integral_m_s: f64,
    de_filtered_mps: f64,
    last_u_v: f64,
}

impl Pid {
    /// A PID at rest (integrator empty).
    pub fn new(gains: PidGains, ff: Option<PidFfGains>, ctx: LoopContext) -> Self {
        let mut pid =
            Pid { gains, ff, ctx, alpha: 0.0, integral_m_s: 0.0, de_filtered_mps: 0.0, last_u_v: 0.0 };
        pid.alpha = pid.filter_pole();
        pid
    }

    fn filter_pole(&self) -> f64 {
        crate::math::lowpass_pole(self.gains.derivative_cutoff_hz, self.ctx.sample_period_s)
    }
}

const PID_TERMS: &[&str] = &["P [V]", "I [V]", "D [V]"];
const PID_FF_TERMS: &[&str] = &["P [V]", "I [V]", "D [V]", "FF [V]"];

impl Controller for Pid {
    fn name(&self) -> &'static str {
        if self.ff.is_some() {
            "pid-ff"
        } else {
            "pid"
        }
    }

    fn term_names(&self) -> &'static [&'static str] {
        if self.ff.is_some() {
            PID_FF_TERMS
        } else {
            PID_TERMS
        }
    }

    fn estimate_names(&self) -> &'static [&'static str] {
        &[]
    }

    fn estimates(&self) -> &[f64] {
        &[]
    }

    fn update(&mut self, meas: &Measurement, r: &RefSample) -> ControlOutput {
        let g = self.gains;
        let (e, de, _) = error_and_p(meas, r, 0.0);
        self.de_filtered_mps = self.alpha * self.de_filtered_mps + (1.0 - self.alpha) * de;
        // Conditional integration: do not wind up while the amplifier is saturated and
        // the error pushes the command further into saturation.
        let saturated =
            self.ctx.saturation_v.is_some_and(|s| self.last_u_v.abs() >= s && (-e * self.last_u_v) > 0.0);
        if !saturated {
            self.integral_m_s += e * self.ctx.sample_period_s;
        }
        if g.ki_v_per_m_s > 0.0 {
            let lim = g.integral_limit_v / g.ki_v_per_m_s;
            self.integral_m_s = self.integral_m_s.clamp(-lim, lim);
        }
        let p = -g.kp_v_per_m * e;
        let i = -g.ki_v_per_m_s * self.integral_m_s;
        let d = -g.kd_v_s_per_m * self.de_filtered_mps;
        let ff = match &self.ff {
            Some(f) => {
                f.ff_mass_v_s2_per_m * r.ad_mps2
                    + f.ff_viscous_v_s_per_m * r.vd_mps
                    + f.ff_coulomb_v * f.shape.eval(r.vd_mps)
            }
            None => 0.0,
        };
        let u = p + i + d + ff;
        self.last_u_v = u;
        ControlOutput { u_v: u, terms: [p, i, d, ff] }
    }

    fn retune(&mut self, config: &ControllerConfig) -> Result<()> {
        config.validate()?;
        match (config, self.ff.is_some()) {
            (ControllerConfig::Pid(g), false) => self.gains = *g,
            (ControllerConfig::PidFf(g), true) => {
                self.gains = g.pid;
                self.ff = Some(*g);
            }
            (other, _) => return Err(wrong_kind(self.name(), other)),
        }
        self.alpha = self.filter_pole();
        Ok(())
    }
}
