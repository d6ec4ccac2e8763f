//! The LuGre dynamic friction model (Canudas de Wit et al. 1995; paper eq. 6-8, 27).
//!
//! ```text
//! f  = sigma0 z + sigma1(v) z' + alpha2 v
//! z' = v - sigma0 |v| z / g(v)
//! g(v) = alpha0 + alpha1 exp(-|v/vs|)        (first-order Stribeck, eq. 27)
//!      = alpha0 + alpha1 exp(-(v/vs)^2)      (Gaussian Stribeck, eq. 8)
//! ```
//!
//! `z` \[m\] is the mean bristle deflection. In steady sliding `z = sgn(v) g(v)/sigma0`
//! and `f = g(v) sgn(v) + alpha2 v`; at rest under a small force `u` the bristles act as
//! a spring, `z ~ u/sigma0`.
//!
//! **Integration.** The bristle equation is stiff while sliding (`sigma0|v|/g ~ 1e5 1/s`
//! at 2 m/s). With `v` held over a step `h` it is linear in `z`, and [`LuGre::step_z`]
//! uses its exact solution `z+ = z_ss + (z - z_ss) exp(-a h)`, `a = sigma0|v|/g(v)`.
//! This is stable for any `h` and keeps `|z| <= (alpha0+alpha1)/sigma0` (property P1).

use serde::{Deserialize, Serialize};

use crate::error::{check_non_negative, check_positive, Result};
use crate::math::exp_neg;

/// Shape of the Stribeck curve `g(v)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StribeckForm {
    /// `alpha1 exp(-|v/vs|)` (eq. 27): the form that fitted the paper's rig best.
    #[default]
    Exponential,
    /// `alpha1 exp(-(v/vs)^2)` (eq. 8).
    Gaussian,
}

impl StribeckForm {
    /// The Stribeck decay factor at velocity `v` for Stribeck velocity `vs` (in (0, 1]).
    #[inline]
    pub fn decay(self, v_mps: f64, vs_mps: f64) -> f64 {
        self.decay_ratio(v_mps / vs_mps)
    }

    /// The Stribeck decay factor for the velocity ratio `r = v/vs`.
    #[inline]
    pub fn decay_ratio(self, r: f64) -> f64 {
        match self {
            StribeckForm::Exponential => exp_neg(r.abs()),
            StribeckForm::Gaussian => exp_neg(r * r),
        }
    }
}

/// How the bristle damping `sigma1` depends on velocity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
pub enum BristleDamping {
    /// `sigma1` constant: the original model. With the identified `sigma1 = 1176` it
    /// produces tens of volts at every high-speed velocity reversal (see PAPER.md).
    Constant,
    /// `sigma1(v) = sigma1 exp(-(v/vd)^2)`: damping only in presliding.
    VelocityDependent {
        /// Velocity scale of the damping [m/s], of the order of `vs`.
        vd_mps: f64,
    },
}

/// Reciprocals of LuGre parameters (see [`LuGre::inverse`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LuGreInverse {
    /// `1/vs` [s/m].
    pub inv_vs: f64,
    /// `1/vd` [s/m] (0 for constant damping).
    pub inv_vd: f64,
    /// `1/sigma0` [m/V].
    pub inv_sigma0: f64,
}

/// Parameters of the LuGre model. Forces are in volts (normalised by the force gain).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LuGre {
    /// Coulomb friction level `alpha0` \[V\].
    pub alpha0_v: f64,
    /// Stiction excess over Coulomb `alpha1` \[V\].
    pub alpha1_v: f64,
    /// Stribeck velocity `vs` [m/s].
    pub vs_mps: f64,
    /// Stribeck curve shape.
    #[serde(default)]
    pub stribeck: StribeckForm,
    /// Bristle stiffness `sigma0` [V/m].
    pub sigma0_v_per_m: f64,
    /// Bristle damping `sigma1` at zero velocity [V/(m/s)].
    pub sigma1_v_s_per_m: f64,
    /// Velocity dependence of the bristle damping.
    pub damping: BristleDamping,
    /// Viscous friction `alpha2` [V/(m/s)].
    pub alpha2_v_s_per_m: f64,
}

impl LuGre {
    /// The paper's identified parameters (sec. 4), with velocity-dependent damping
    /// (`vd = vs`), the project's default. `alpha2` is not printed in the paper; the
    /// static viscous coefficient `B = 0.166` is used.
    pub fn paper() -> Self {
        LuGre {
            alpha0_v: 0.1236,
            alpha1_v: 0.0861,
            vs_mps: 0.0022,
            stribeck: StribeckForm::Exponential,
            sigma0_v_per_m: 7000.0,
            sigma1_v_s_per_m: 1176.0,
            damping: BristleDamping::VelocityDependent { vd_mps: 0.0022 },
            alpha2_v_s_per_m: 0.166,
        }
    }

    /// Checks every parameter.
    ///
    /// # Errors
    /// When a parameter is not finite, a stiffness or Stribeck velocity is not positive,
    /// or a level or damping is negative. The error names `field.<parameter>`.
    pub fn validate(&self, field: &str) -> Result<()> {
        check_non_negative(&format!("{field}.alpha0_v"), self.alpha0_v)?;
        check_non_negative(&format!("{field}.alpha1_v"), self.alpha1_v)?;
        check_positive(&format!("{field}.alpha0_v + alpha1_v"), self.alpha0_v + self.alpha1_v)?;
        check_positive(&format!("{field}.vs_mps"), self.vs_mps)?;
        check_positive(&format!("{field}.sigma0_v_per_m"), self.sigma0_v_per_m)?;
        check_non_negative(&format!("{field}.sigma1_v_s_per_m"), self.sigma1_v_s_per_m)?;
        check_non_negative(&format!("{field}.alpha2_v_s_per_m"), self.alpha2_v_s_per_m)?;
        if let BristleDamping::VelocityDependent { vd_mps } = self.damping {
            check_positive(&format!("{field}.damping.vd_mps"), vd_mps)?;
        }
        Ok(())
    }

    /// Stribeck curve `g(v)` \[V\].
    #[inline]
    pub fn g(&self, v_mps: f64) -> f64 {
        self.alpha0_v + self.alpha1_v * self.stribeck.decay(v_mps, self.vs_mps)
    }

    /// Bristle damping `sigma1(v)` [V/(m/s)].
    #[inline]
    pub fn sigma1(&self, v_mps: f64) -> f64 {
        match self.damping {
            BristleDamping::Constant => self.sigma1_v_s_per_m,
            BristleDamping::VelocityDependent { vd_mps } => {
                let r = v_mps / vd_mps;
                self.sigma1_v_s_per_m * exp_neg(r * r)
            }
        }
    }

    /// Bristle bound `(alpha0 + alpha1)/sigma0` \[m\] (property P1).
    #[inline]
    pub fn z_bound_m(&self) -> f64 {
        (self.alpha0_v + self.alpha1_v) / self.sigma0_v_per_m
    }

    /// Steady-state deflection `sgn(v) g(v)/sigma0` \[m\].
    #[inline]
    pub fn z_steady_m(&self, v_mps: f64) -> f64 {
        crate::math::sign(v_mps) * self.g(v_mps) / self.sigma0_v_per_m
    }

    /// Bristle rate `z' = v - sigma0 |v| z / g(v)` [m/s].
    #[inline]
    pub fn z_rate(&self, z_m: f64, v_mps: f64) -> f64 {
        v_mps - self.sigma0_v_per_m * v_mps.abs() * z_m / self.g(v_mps)
    }

    /// Exact bristle update over a step `h` \[s\] with `v` held: returns `z(t+h)`.
    #[inline]
    pub fn step_z(&self, z_m: f64, v_mps: f64, h_s: f64) -> f64 {
        if v_mps == 0.0 {
            return z_m;
        }
        let g = self.g(v_mps);
        let a = self.sigma0_v_per_m * v_mps.abs() / g;
        let z_ss = crate::math::sign(v_mps) * g / self.sigma0_v_per_m;
        z_ss + (z_m - z_ss) * exp_neg(a * h_s)
    }

    /// Friction force \[V\] over a step in which the bristle moved from `z0` to `z1` in
    /// `h` seconds at velocity `v`: `sigma0 z1 + sigma1(v) (z1 - z0)/h + alpha2 v`.
    /// Using the mean rate over the step makes the damping impulse exact.
    #[inline]
    pub fn force_over_step(&self, z0_m: f64, z1_m: f64, v_mps: f64, h_s: f64) -> f64 {
        self.sigma0_v_per_m * z1_m + self.sigma1(v_mps) * (z1_m - z0_m) / h_s + self.alpha2_v_s_per_m * v_mps
    }

    /// Reciprocals of the parameters, computed once per run so the sub-step needs a
    /// single division.
    pub fn inverse(&self) -> LuGreInverse {
        LuGreInverse {
            inv_vs: 1.0 / self.vs_mps,
            inv_vd: match self.damping {
                BristleDamping::Constant => 0.0,
                BristleDamping::VelocityDependent { vd_mps } => 1.0 / vd_mps,
            },
            inv_sigma0: 1.0 / self.sigma0_v_per_m,
        }
    }

    /// One plant sub-step: the exact bristle update over `h` with `v` held, and the
    /// friction force over the step (as [`LuGre::step_z`] then
    /// [`LuGre::force_over_step`], with the divisions replaced by reciprocals).
    /// Returns `(z(t+h) [m], f [V])`.
    #[inline]
    pub fn substep(&self, z0_m: f64, v_mps: f64, h_s: f64, inv_h: f64, k: &LuGreInverse) -> (f64, f64) {
        let g = self.alpha0_v + self.alpha1_v * self.stribeck.decay_ratio(v_mps * k.inv_vs);
        let z1 = if v_mps == 0.0 {
            z0_m
        } else {
            let a = self.sigma0_v_per_m * v_mps.abs() / g;
            let z_ss = crate::math::sign(v_mps) * g * k.inv_sigma0;
            z_ss + (z0_m - z_ss) * exp_neg(a * h_s)
        };
        let s1 = match self.damping {
            BristleDamping::Constant => self.sigma1_v_s_per_m,
            BristleDamping::VelocityDependent { .. } => {
                let r = v_mps * k.inv_vd;
                self.sigma1_v_s_per_m * exp_neg(r * r)
            }
        };
        let f = self.sigma0_v_per_m * z1 + s1 * (z1 - z0_m) * inv_h + self.alpha2_v_s_per_m * v_mps;
        (z1, f)
    }

    /// Instantaneous friction force \[V\] `sigma0 z + sigma1(v) z' + alpha2 v`.
    #[inline]
    pub fn force(&self, z_m: f64, v_mps: f64) -> f64 {
        self.sigma0_v_per_m * z_m
            + self.sigma1(v_mps) * self.z_rate(z_m, v_mps)
            + self.alpha2_v_s_per_m * v_mps
    }

    /// Steady sliding friction \[V\]: `g(v) sgn(v) + alpha2 v`.
    #[inline]
    pub fn steady_force(&self, v_mps: f64) -> f64 {
        crate::math::sign(v_mps) * self.g(v_mps) + self.alpha2_v_s_per_m * v_mps
    }
}

impl crate::effects::EffectLaw for LuGre {
    const SPEC: crate::effects::Spec = crate::effects::Spec {
        title: "LuGre dynamic friction",
        physics: "LuGre dynamic friction: the contact behaves like elastic bristles, so before sliding the stage moves a few micrometres like a spring (presliding), and friction lags velocity changes. It holds Coulomb, Stribeck and viscous friction in one model.",
        role: crate::effects::Role::Friction,
        fields: &[
            crate::effects::field("alpha0_v", "α₀", "V", 0.0, 0.5, false, "Coulomb level"),
            crate::effects::field("alpha1_v", "α₁", "V", 0.0, 0.3, false, "stiction excess"),
            crate::effects::field("vs_mps", "vₛ", "m/s", 1e-4, 0.05, true, "Stribeck velocity"),
            crate::effects::field("sigma0_v_per_m", "σ₀", "V/m", 1e3, 5e4, true, "bristle stiffness"),
            crate::effects::field("sigma1_v_s_per_m", "σ₁", "V/(m/s)", 0.0, 3000.0, false, "bristle damping at rest"),
            crate::effects::field("damping.vd_mps", "vd", "m/s", 1e-4, 0.05, true, "velocity scale of σ₁(v)"),
            crate::effects::field("alpha2_v_s_per_m", "α₂", "V/(m/s)", 0.0, 1.0, false, "viscous friction"),
        ],
        // Its parameters enter the bristle dynamics nonlinearly; the identification's
        // form of it is the presliding candidate (linear in Fc and sigma1 along the
        // bristle path), `effects::presliding`.
        candidate: None,
    };

    fn typical() -> Self {
        LuGre::paper()
    }

    fn validate(&self, field: &str) -> Result<()> {
        LuGre::validate(self, field)
    }

    /// None: `f = sigma0 z + sigma1(v) z' + alpha2 v` is linear in `(sigma0, sigma1,
    /// alpha2)` only along a given bristle path `z`, which itself depends on them; the
    /// simulator's step is the exact bristle update ([`LuGre::substep`]).
    fn theta_len(&self) -> usize {
        0
    }

    fn theta(&self, _mass: f64, _theta: &mut [f64]) {}

    fn phi(&self, _s: &crate::effects::Sample, _phi: &mut [f64]) {}

    fn with_theta(&self, _theta: &[f64], _mass: f64) -> Self {
        *self
    }

    fn initial_state(&self, _sample_period_s: f64) -> crate::effects::EffectState {
        crate::effects::EffectState::Bristle { z_m: 0.0, inverse: self.inverse() }
    }

    #[inline]
    fn step(&self, state: &mut crate::effects::EffectState, inp: &crate::effects::ForceInput, _theta: &[f64]) -> f64 {
        let crate::effects::EffectState::Bristle { z_m, inverse } = state else {
            return 0.0;
        };
        let (z1, f) = self.substep(*z_m, inp.v_mps, inp.h_s, inp.inv_h, inverse);
        *z_m = z1;
        f
    }

    fn stiffness(&self, _theta: &[f64]) -> (f64, f64) {
        (self.sigma1_v_s_per_m.abs() + self.alpha2_v_s_per_m.abs(), self.sigma0_v_per_m.abs())
    }
}

impl crate::effects::Identified for LuGre {
    fn columns(&self, _r: &crate::effects::Record<'_>, _cols: &mut Vec<Vec<f64>>) {}

    fn coefficients(&self) -> &'static [crate::effects::Quantity] {
        &[]
    }

    fn searched(&self) -> Vec<(crate::effects::Param, f64)> {
        Vec::new()
    }

    fn with_searched(&self, _values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Lugre(*self)
    }

    fn report(
        &self,
        _theta: &[f64],
        _base: &crate::effects::Base,
        _w: &dyn crate::effects::TimeWindow,
    ) -> (Vec<(crate::effects::Param, f64)>, Vec<crate::effects::Violation>) {
        (Vec::new(), Vec::new())
    }

    fn region(&self, _params: &[(crate::effects::Param, f64)]) -> Option<String> {
        None
    }
}
