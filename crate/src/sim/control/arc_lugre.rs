//! ARC with LuGre friction compensation and a projection-type friction-state observer
//! (paper eq. 20-24). The LuGre parameters are taken as known; `D0` is adapted and the
//! bristle state `z` is estimated.
//!
//! ```text
//! ua   = m x2eq' + [1 - sigma1|x2|/g] sigma0 z^ + (sigma1 + alpha2) x2 - D0^
//! us   = -ks1 p - ks2 p,        x2eq' = yd'' - k1 (x2 - yd')
//! D0^' = Proj(gammaD p)
//! z^'  = Proj_z( x2 - sigma0|x2| z^/g - gammaZ [1 - sigma1|x2|/g] p ),  |z^| <= (alpha0+alpha1)/sigma0
//! ```
//!
//! `x2` is the measured velocity. The paper did not run this controller: the raw
//! backward-difference velocity of the encoder was too noisy. Here the observer (and
//! the compensation) may use a low-pass filtered velocity (`velocity_cutoff_hz`), so
//! students can see what filtering buys and costs.
//!
//! The observer is integrated exactly over a sample with its inputs held: with
//! `a = sigma0|x2|/g` it is linear, `z^' = -a z^ + (x2 - gammaZ c p)`.

use serde::{Deserialize, Serialize};

use crate::error::{check_non_negative, check_positive, Result};
use crate::math::exp;
use crate::sim::control::projection::check_interval;
use crate::sim::control::{
    error_and_p, wrong_kind, ControlOutput, Controller, ControllerConfig, LoopContext,
};
use crate::sim::plant::LuGre;
use crate::sim::sensor::Measurement;
use crate::sim::trajectory::RefSample;

/// Gains of the LuGre-compensating ARC.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArcLugreGains {
    /// Bandwidth of `p = e' + k1 e` [1/s].
    pub k1_per_s: f64,
    /// Stabilising feedback [V/(m/s)].
    pub ks1_v_s_per_m: f64,
    /// Robust feedback [V/(m/s)].
    pub ks2_v_s_per_m: f64,
    /// Known mass [V/(m/s^2)].
    pub mass_v_s2_per_m: f64,
    /// Known LuGre parameters.
    pub lugre: LuGre,
    /// Adaptation rate of `D0^`.
    pub gamma_d: f64,
    /// Initial `D0^` \[V\].
    pub d0_initial_v: f64,
    /// Lower bound of `D0^` \[V\].
    pub d0_min_v: f64,
    /// Upper bound of `D0^` \[V\].
    pub d0_max_v: f64,
    /// Observer gain `gammaZ` (dimensionless).
    pub gamma_z: f64,
    /// Cut-off of the first-order low-pass on the velocity used by the observer and
    /// the compensation \[Hz\]; 0: raw backward difference.
    pub velocity_cutoff_hz: f64,
}

impl Default for ArcLugreGains {
    /// The DCARC's `k1` and `ks` split, the paper's identified mass and LuGre
    /// parameters, `gammaD = 2000` (DCARC's rate for `D0`), `gammaZ = 0.05` and a
    /// 200 Hz velocity filter (the paper gives neither: project choices).
    fn default() -> Self {
        ArcLugreGains {
            k1_per_s: 400.0,
            ks1_v_s_per_m: 200.0,
            ks2_v_s_per_m: 400.0,
            mass_v_s2_per_m: 0.12,
            lugre: LuGre::paper(),
            gamma_d: 2000.0,
            d0_initial_v: 0.0,
            d0_min_v: -1.0,
            d0_max_v: 1.0,
            gamma_z: 0.05,
            velocity_cutoff_hz: 200.0,
        }
    }
}

impl ArcLugreGains {
    /// Checks gains, bounds and the LuGre parameters.
    ///
    /// # Errors
    /// The first invalid value, named `controller.<gain>`.
    pub fn validate(&self, prefix: &str) -> Result<()> {
        check_positive(&format!("{prefix}k1_per_s"), self.k1_per_s)?;
        check_non_negative(&format!("{prefix}ks1_v_s_per_m"), self.ks1_v_s_per_m)?;
        check_non_negative(&format!("{prefix}ks2_v_s_per_m"), self.ks2_v_s_per_m)?;
        check_positive(&format!("{prefix}mass_v_s2_per_m"), self.mass_v_s2_per_m)?;
        self.lugre.validate(&format!("{prefix}lugre"))?;
        check_non_negative(&format!("{prefix}gamma_d"), self.gamma_d)?;
        check_non_negative(&format!("{prefix}gamma_z"), self.gamma_z)?;
        check_non_negative(&format!("{prefix}velocity_cutoff_hz"), self.velocity_cutoff_hz)?;
        check_interval(
            [&format!("{prefix}d0_min_v"), &format!("{prefix}d0_max_v"), &format!("{prefix}d0_initial_v")],
            self.d0_min_v,
            self.d0_max_v,
            self.d0_initial_v,
        )?;
        Ok(())
    }
}

/// The LuGre-compensating ARC controller.
#[derive(Debug, Clone)]
pub struct ArcLugre {
    gains: ArcLugreGains,
    ctx: LoopContext,
    alpha: f64,
    v_filtered_mps: f64,
    d0: [f64; 1],
    z_hat_m: f64,
}

impl ArcLugre {
    /// A controller with `z^ = 0` and `D0^ = d0_initial_v`.
    pub fn new(gains: ArcLugreGains, ctx: LoopContext) -> Self {
        let mut c =
            ArcLugre { gains, ctx, alpha: 0.0, v_filtered_mps: 0.0, d0: [gains.d0_initial_v], z_hat_m: 0.0 };
        c.alpha = c.filter_pole();
        c
    }

    fn filter_pole(&self) -> f64 {
        crate::math::lowpass_pole(self.gains.velocity_cutoff_hz, self.ctx.sample_period_s)
    }
}

const TERMS: &[&str] = &["ua [V]", "us1 [V]", "us2 [V]", "p [m/s]"];
const ESTIMATES: &[&str] = &["D0 [V]"];

impl Controller for ArcLugre {
    fn name(&self) -> &'static str {
        "arc-lugre"
    }

    fn term_names(&self) -> &'static [&'static str] {
        TERMS
    }

    fn estimate_names(&self) -> &'static [&'static str] {
        ESTIMATES
    }

    fn estimates(&self) -> &[f64] {
        &self.d0
    }

    fn z_estimate(&self) -> Option<f64> {
        Some(self.z_hat_m)
    }

    fn update(&mut self, meas: &Measurement, r: &RefSample) -> ControlOutput {
        let g = &self.gains;
        let l = &g.lugre;
        let ts = self.ctx.sample_period_s;
        let (_, de, p) = error_and_p(meas, r, g.k1_per_s);
        self.v_filtered_mps = self.alpha * self.v_filtered_mps + (1.0 - self.alpha) * meas.v_mps;
        let x2 = self.v_filtered_mps;
        let gv = l.g(x2);
        let s1 = l.sigma1(x2);
        let c = 1.0 - s1 * x2.abs() / gv;
        let x2eq_dot = r.ad_mps2 - g.k1_per_s * de;
        let ua = g.mass_v_s2_per_m * x2eq_dot
            + c * l.sigma0_v_per_m * self.z_hat_m
            + (s1 + l.alpha2_v_s_per_m) * x2
            - self.d0[0];
        let us1 = -g.ks1_v_s_per_m * p;
        let us2 = -g.ks2_v_s_per_m * p;
        // D0^' = Proj(gammaD p), discrete: step and clamp; frozen while the amplifier
        // clips the command (see `LoopContext::saturates`).
        let d0 = self.d0[0] + ts * g.gamma_d * p;
        if d0.is_finite() && !self.ctx.saturates(ua + us1 + us2) {
            self.d0[0] = d0.clamp(g.d0_min_v, g.d0_max_v);
        }
        // Observer: exact solution of z' = -a z + b over one sample, then projection.
        let a = l.sigma0_v_per_m * x2.abs() / gv;
        let b = x2 - g.gamma_z * c * p;
        let z = if a > 0.0 {
            let z_eq = b / a;
            z_eq + (self.z_hat_m - z_eq) * exp(-a * ts)
        } else {
            self.z_hat_m + ts * b
        };
        let bound = l.z_bound_m();
        if z.is_finite() {
            self.z_hat_m = z.clamp(-bound, bound);
        }
        ControlOutput { u_v: ua + us1 + us2, terms: [ua, us1, us2, p] }
    }

    fn retune(&mut self, config: &ControllerConfig) -> Result<()> {
        config.validate()?;
        let ControllerConfig::ArcLugre(g) = config else {
            return Err(wrong_kind("arc-lugre", config));
        };
        self.gains = *g;
        self.alpha = self.filter_pole();
        self.d0[0] = self.d0[0].clamp(g.d0_min_v, g.d0_max_v);
        let bound = g.lugre.z_bound_m();
        self.z_hat_m = self.z_hat_m.clamp(-bound, bound);
        Ok(())
    }
}
