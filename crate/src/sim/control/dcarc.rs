//! Desired-compensation adaptive robust control, DCARC (paper eq. 9-16), and the DRC
//! and AC neighbours built from the same parts.
//!
//! ```text
//! theta = [m, B, Af, D0]           model  m x'' = u - B x' - Af Sf(x') + D0 + D~
//! phi_d = [-yd'', -yd', -Sf(yd'), 1]       regressor on the DESIRED trajectory
//! u     = ua + us1 + us2,  ua = -phi_d^T theta^ = m^ yd'' + B^ yd' + Af^ Sf(yd') - D0^
//! us1   = -ks1 p,  us2 = -ks2 p,   p = e' + k1 e
//! theta^' = Proj(Gamma phi_d p)
//! ```
//!
//! Because the regressor uses the desired trajectory, the adaptation is not driven by
//! the noisy measured velocity, and `ua` is known in advance.
//!
//! - `dcarc`: the above, with projection (`projection: false` switches it off, to show
//!   the parameter drift it prevents).
//! - `drc`: no adaptation (`theta^ = theta^(0)` fixed), robust feedback `us1 + us2`.
//! - `ac`: adaptation without projection and without the robust term `us2`.
//!
//! Adaptation stops while the command exceeds the amplifier's limit (this project's
//! choice, standard practice for adaptive laws under input saturation; the paper's
//! runs never saturate): the law assumes the commanded input acts.

use nalgebra::Vector4;
use serde::{Deserialize, Serialize};

use crate::error::{check_finite, check_non_negative, check_positive, Result};
use crate::math::SignShape;
use crate::sim::control::projection::{check_bounds, project_step};
use crate::sim::control::{
    error_and_p, wrong_kind, ControlOutput, Controller, ControllerConfig, LoopContext,
};
use crate::sim::sensor::Measurement;
use crate::sim::trajectory::RefSample;

/// Names (with units) of the DCARC parameter estimates.
pub const THETA_NAMES: &[&str] = &["m [V s^2/m]", "B [V s/m]", "Af [V]", "D0 [V]"];

/// Gains and bounds of DCARC (also used by DRC and AC).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArcGains {
    /// Bandwidth of `p = e' + k1 e` [1/s].
    pub k1_per_s: f64,
    /// Stabilising feedback `us1 = -ks1 p` [V/(m/s)].
    pub ks1_v_s_per_m: f64,
    /// Robust feedback `us2 = -ks2 p` [V/(m/s)].
    pub ks2_v_s_per_m: f64,
    /// Adaptation rates `Gamma = diag(...)` for `[m, B, Af, D0]`.
    pub gamma: [f64; 4],
    /// Initial estimates `theta^(0)` of `[m, B, Af, D0]`.
    pub theta0: [f64; 4],
    /// Lower bounds of the projection.
    pub theta_min: [f64; 4],
    /// Upper bounds of the projection.
    pub theta_max: [f64; 4],
    /// Sign shape `Sf` applied to `yd'` in the regressor.
    pub shape: SignShape,
    /// Whether DCARC's adaptation is projected into `[theta_min, theta_max]` (eq. 16;
    /// the default, `true`). `false` lets the estimates leave their bounds, to show what
    /// the projection prevents (parameter drift); DRC and AC ignore it (DRC does not
    /// adapt, AC never projects).
    #[serde(default = "projection_on")]
    pub projection: bool,
}

fn projection_on() -> bool {
    true
}

impl Default for ArcGains {
    /// The paper's experimental gains: `k1 = 400`, `ks = ks1 + ks2 = 600`,
    /// `theta^(0) = [0.12, 0.16, 0.15, 0]`, `Gamma = diag(10, 10, 1, 2000)`. The split of
    /// `ks` (200 + 400) and the bounds are this project's choices: the paper gives
    /// neither. The bounds hold the identified values with wide margins, and `m` up to
    /// four times its nominal value (a heavy payload).
    fn default() -> Self {
        ArcGains {
            k1_per_s: 400.0,
            ks1_v_s_per_m: 200.0,
            ks2_v_s_per_m: 400.0,
            gamma: [10.0, 10.0, 1.0, 2000.0],
            theta0: [0.12, 0.16, 0.15, 0.0],
            theta_min: [0.05, 0.0, 0.0, -1.0],
            theta_max: [0.5, 0.5, 0.5, 1.0],
            shape: SignShape::Tanh { eps_mps: 1e-5 },
            projection: true,
        }
    }
}

impl ArcGains {
    /// Checks gains and bounds.
    ///
    /// # Errors
    /// A non-positive `k1`, a negative feedback gain or adaptation rate, any non-finite
    /// value, or bounds with `min > max` or not containing `theta0`; named
    /// `controller.<gain>`.
    pub fn validate(&self, prefix: &str) -> Result<()> {
        check_positive(&format!("{prefix}k1_per_s"), self.k1_per_s)?;
        check_non_negative(&format!("{prefix}ks1_v_s_per_m"), self.ks1_v_s_per_m)?;
        check_non_negative(&format!("{prefix}ks2_v_s_per_m"), self.ks2_v_s_per_m)?;
        for (i, g) in self.gamma.iter().enumerate() {
            check_non_negative(&format!("{prefix}gamma.{i} ({})", THETA_NAMES[i]), *g)?;
        }
        check_bounds(prefix, THETA_NAMES, &self.theta0, &self.theta_min, &self.theta_max)?;
        self.shape.validate(&format!("{prefix}shape"))?;
        check_finite(&format!("{prefix}k1_per_s"), self.k1_per_s)?;
        Ok(())
    }
}

/// Which member of the family a [`Dcarc`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArcMode {
    /// Adaptation with projection plus robust feedback.
    Dcarc,
    /// Robust feedback only, fixed parameters.
    Drc,
    /// Adaptation only: no projection, no `us2`.
    Ac,
}

/// The DCARC controller (or DRC / AC, by [`ArcMode`]).
#[derive(Debug, Clone)]
pub struct Dcarc {
    gains: ArcGains,
    mode: ArcMode,
    ctx: LoopContext,
    theta: Vector4<f64>,
    theta_out: [f64; 4],
}

impl Dcarc {
    /// A controller starting from `theta^(0)`.
    pub fn new(gains: ArcGains, mode: ArcMode, ctx: LoopContext) -> Self {
        Dcarc { gains, mode, ctx, theta: Vector4::from(gains.theta0), theta_out: gains.theta0 }
    }

    /// The regressor `phi_d = [-yd'', -yd', -Sf(yd'), 1]`.
    #[inline]
    pub fn regressor(&self, r: &RefSample) -> Vector4<f64> {
        Vector4::new(-r.ad_mps2, -r.vd_mps, -self.gains.shape.eval(r.vd_mps), 1.0)
    }
}

const ARC_TERMS: &[&str] = &["ua [V]", "us1 [V]", "us2 [V]", "p [m/s]"];

impl Controller for Dcarc {
    fn name(&self) -> &'static str {
        match self.mode {
            ArcMode::Dcarc => "dcarc",
            ArcMode::Drc => "drc",
            ArcMode::Ac => "ac",
        }
    }

    fn term_names(&self) -> &'static [&'static str] {
        ARC_TERMS
    }

    fn estimate_names(&self) -> &'static [&'static str] {
        THETA_NAMES
    }

    fn estimates(&self) -> &[f64] {
        &self.theta_out
    }

    fn update(&mut self, meas: &Measurement, r: &RefSample) -> ControlOutput {
        let g = &self.gains;
        let (_, _, p) = error_and_p(meas, r, g.k1_per_s);
        let phi = self.regressor(r);
        let ua = -phi.dot(&self.theta);
        let us1 = -g.ks1_v_s_per_m * p;
        let us2 = if self.mode == ArcMode::Ac { 0.0 } else { -g.ks2_v_s_per_m * p };
        // Adapt after computing u, so the command at sample k uses theta^(k). While the
        // amplifier clips u the law's premise (the commanded u acts) fails: p then grows
        // from the missing input, not from a parameter error, and the estimates would
        // wind up (m^ to its bound on an infeasible payload run). Adaptation is frozen
        // then, as an integrator's anti-windup is.
        let u = ua + us1 + us2;
        let tau = Vector4::from(g.gamma).component_mul(&phi) * p;
        let mode = if self.ctx.saturates(u) { ArcMode::Drc } else { self.mode };
        match mode {
            ArcMode::Dcarc if g.projection => {
                let (lo, hi) = (Vector4::from(g.theta_min), Vector4::from(g.theta_max));
                project_step(&mut self.theta, &tau, self.ctx.sample_period_s, &lo, &hi);
            }
            ArcMode::Dcarc | ArcMode::Ac => {
                let next = self.theta + tau * self.ctx.sample_period_s;
                if next.iter().all(|x| x.is_finite()) {
                    self.theta = next;
                }
            }
            ArcMode::Drc => {}
        }
        self.theta_out = [self.theta[0], self.theta[1], self.theta[2], self.theta[3]];
        ControlOutput { u_v: u, terms: [ua, us1, us2, p] }
    }

    fn retune(&mut self, config: &ControllerConfig) -> Result<()> {
        config.validate()?;
        let g = match (config, self.mode) {
            (ControllerConfig::Dcarc(g), ArcMode::Dcarc)
            | (ControllerConfig::Drc(g), ArcMode::Drc)
            | (ControllerConfig::Ac(g), ArcMode::Ac) => *g,
            (other, _) => return Err(wrong_kind(self.name(), other)),
        };
        self.gains = g;
        if self.mode == ArcMode::Dcarc && g.projection {
            // Keep the estimates, but inside the new bounds.
            for i in 0..4 {
                self.theta[i] = self.theta[i].clamp(g.theta_min[i], g.theta_max[i]);
            }
        }
        if self.mode == ArcMode::Drc {
            self.theta = Vector4::from(g.theta0);
        }
        self.theta_out = [self.theta[0], self.theta[1], self.theta[2], self.theta[3]];
        Ok(())
    }
}
