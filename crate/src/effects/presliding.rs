//! Presliding: LuGre bristles on a Coulomb level, without Stribeck or viscous part.
//! Before gross sliding the contact is a stiff spring, so after every reversal the
//! friction builds up over micrometres of travel instead of jumping.
//!
//! Along a record the normalised bristle deflection `zeta = sigma0 z / Fc` follows the
//! path of `x` exactly (`d zeta / dx = k (1 - sgn(dx) zeta)`, `k = sigma0 / Fc`), so the
//! force `Fc zeta + sigma1(v) z'` is linear in `Fc` and `sigma1` for a given `k`: the
//! identification searches `k` and fits the two by least squares. The simulator steps
//! the same bristles with LuGre's exact update in time ([`LuGre::substep`]).

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::effects::lugre::{BristleDamping, LuGre, StribeckForm};
use crate::effects::EffectKind;
use crate::error::{check_non_negative, check_positive, Result};
use crate::math::exp_neg;

/// Velocity scale of the bristle damping, `sigma1(v) = sigma1 exp(-(v/vd)^2)` [m/s]:
/// the paper's identified value (the same as its `vs`), as in [`LuGre::paper`]. The
/// excitation does not pin it down on its own (the held-out residual of a mystery rig
/// stays within its noise for vd from 1.5 to 3 mm/s), so it is fixed, not searched.
pub const DAMPING_VD_MPS: f64 = 0.0022;

/// LuGre bristles of stiffness `sigma0` and damping `sigma1` carrying the Coulomb level
/// `coulomb_v` (no Stribeck excess, no viscous part: those are effects of their own).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Presliding {
    /// The Coulomb level the bristles carry `Fc` \[V\].
    pub coulomb_v: f64,
    /// Bristle stiffness `sigma0` [V/m].
    pub sigma0_v_per_m: f64,
    /// Bristle damping at rest `sigma1` [V/(m/s)] (fading as `exp(-(v/vd)^2)`).
    pub sigma1_v_s_per_m: f64,
}

/// The bristle damping.
pub const SIGMA1: Quantity =
    bounded("sigma1", "sigma1 (bristle damping)", dim(1, " s/m"), 0.0, "a bristle damping that feeds energy in");
/// The bristle stiffness over the Coulomb level.
pub const BRISTLE_K: Quantity = quantity("bristle_k", "bristle k", dim(0, "1/m"));
/// The bristle stiffness.
pub const SIGMA0: Quantity = quantity("sigma0", "sigma0 (bristle stiffness)", dim(1, "/m"));

impl Presliding {
    /// The bristle stiffness over the Coulomb level, `k = sigma0 / Fc` [1/m].
    pub fn k_per_m(&self) -> f64 {
        self.sigma0_v_per_m / self.coulomb_v
    }

    /// The same bristles as a LuGre model.
    pub fn lugre(&self) -> LuGre {
        LuGre {
            alpha0_v: self.coulomb_v,
            alpha1_v: 0.0,
            vs_mps: DAMPING_VD_MPS,
            stribeck: StribeckForm::Exponential,
            sigma0_v_per_m: self.sigma0_v_per_m,
            sigma1_v_s_per_m: self.sigma1_v_s_per_m,
            damping: BristleDamping::VelocityDependent { vd_mps: DAMPING_VD_MPS },
            alpha2_v_s_per_m: 0.0,
        }
    }
}

/// Normalised bristle deflection `zeta` in [-1, 1] along the path of `x`:
/// `d zeta / dx = k (1 - sgn(dx) zeta)`, exactly per position increment. The LuGre
/// presliding force is `Fc zeta` with `sigma0 = k Fc`.
pub fn bristle_path(x_m: &[f64], k_per_m: f64) -> Vec<f64> {
    let mut z = 0.0;
    let mut out = Vec::with_capacity(x_m.len());
    let mut prev = x_m.first().copied().unwrap_or(0.0);
    for &x in x_m {
        let dx = x - prev;
        prev = x;
        if dx != 0.0 {
            let s = if dx > 0.0 { 1.0 } else { -1.0 };
            // Once the bristles are fully deflected the update gives `s` again
            // exactly: skip the exponential there (most of a run).
            if z != s {
                z = s + (z - s) * exp_neg(k_per_m * dx.abs());
            }
        }
        out.push(z);
    }
    out
}

/// The presliding columns with `k_per_m` over a record, unfiltered: the normalised
/// bristle deflection `zeta` (coefficient `Fc`) and the bristle rate of the damping
/// term `sigma1(v) dz/dt`, which is `(v - |v| zeta) exp(-(v/vd)^2)` with `vd` =
/// [`DAMPING_VD_MPS`] (coefficient `sigma1`). Without the damping the bristles look
/// stiffer than they are: the damping force adds to the spring force while the
/// bristles are still deflecting.
pub fn columns_raw(x_m: &[f64], v_mps: &[f64], k_per_m: f64) -> [Vec<f64>; 2] {
    let zeta = bristle_path(x_m, k_per_m);
    let inv_vd = 1.0 / DAMPING_VD_MPS;
    let rate = v_mps
        .iter()
        .zip(&zeta)
        .map(|(v, z)| {
            let r = v * inv_vd;
            (v - v.abs() * z) * exp_neg(r * r)
        })
        .collect();
    [zeta, rate]
}

impl EffectLaw for Presliding {
    const SPEC: Spec = Spec {
        title: "Presliding (bristles)",
        physics: "Presliding (LuGre bristles): before gross sliding the contact behaves like a stiff spring, so after every reversal the friction builds up over micrometres of travel instead of jumping.",
        role: Role::Friction,
        fields: &[
            field("coulomb_v", "Fc", "V", 0.0, 0.5, false, "Coulomb level the bristles carry"),
            field("sigma0_v_per_m", "σ₀", "V/m", 1e3, 5e4, true, "bristle stiffness"),
            field("sigma1_v_s_per_m", "σ₁", "V/(m/s)", 0.0, 3000.0, false, "bristle damping at rest"),
        ],
        candidate: Some(Candidate {
            signature: "Presliding (LuGre bristles): before gross sliding the contact behaves like a stiff spring, so after every reversal the friction builds up over micrometres of travel instead of jumping.",
            search: Search::LogGrid { lo: 1e2, hi: 3e6, n: 16 },
            filtered: true,
            replaces: &[EffectKind::Coulomb],
            parameter_count: 2,
            rank: 1,
            lookalikes: &[],
        }),
    };

    fn typical() -> Self {
        Presliding { coulomb_v: 0.1, sigma0_v_per_m: 7000.0, sigma1_v_s_per_m: 1176.0 }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_non_negative(&format!("{field}.coulomb_v"), self.coulomb_v)?;
        if self.coulomb_v > 0.0 {
            check_positive(&format!("{field}.sigma0_v_per_m"), self.sigma0_v_per_m)?;
        }
        check_non_negative(&format!("{field}.sigma1_v_s_per_m"), self.sigma1_v_s_per_m).map(|_| ())
    }

    /// `Fc` and `sigma1`, along the bristle path of stiffness `k` (the simulator's
    /// step is the bristles' own update, [`EffectLaw::step`]).
    fn theta_len(&self) -> usize {
        2
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.coulomb_v;
        theta[1] = self.sigma1_v_s_per_m;
    }

    /// At one instant, with the bristles fully deflected in the direction of motion
    /// (the steady state; along a record see [`columns_raw`]).
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        phi[0] = crate::math::sign(s.v_mps);
        phi[1] = 0.0;
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        let k = self.k_per_m();
        Presliding { coulomb_v: theta[0], sigma0_v_per_m: k * theta[0], sigma1_v_s_per_m: theta[1] }
    }

    fn initial_state(&self, _sample_period_s: f64) -> EffectState {
        EffectState::Bristle { z_m: 0.0, inverse: self.lugre().inverse() }
    }

    #[inline]
    fn step(&self, state: &mut EffectState, inp: &ForceInput, _theta: &[f64]) -> f64 {
        // Held at zero Coulomb level there are no bristles.
        let EffectState::Bristle { z_m, inverse } = state else { return 0.0 };
        if self.coulomb_v <= 0.0 {
            return 0.0;
        }
        let (z1, f) = self.lugre().substep(*z_m, inp.v_mps, inp.h_s, inp.inv_h, inverse);
        *z_m = z1;
        f
    }

    fn stiffness(&self, _theta: &[f64]) -> (f64, f64) {
        (self.sigma1_v_s_per_m.abs(), self.sigma0_v_per_m.abs())
    }
}

impl Identified for Presliding {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        cols.extend(columns_raw(r.x_m, r.v_mps, self.k_per_m()));
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[crate::effects::coulomb::COULOMB, SIGMA1]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        vec![(Param(&BRISTLE_K), self.k_per_m())]
    }

    fn with_searched(&self, values: &[f64]) -> crate::effects::Effect {
        // A unit level, so the stiffness per metre is the searched value exactly.
        crate::effects::Effect::Presliding(Presliding { coulomb_v: 1.0, sigma0_v_per_m: values[0], ..*self })
    }

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        let k = self.k_per_m();
        let params = vec![
            (Param(&crate::effects::coulomb::COULOMB), theta[0]),
            (Param(&SIGMA0), k * theta[0]),
            (Param(&SIGMA1), theta[1]),
        ];
        (params, Vec::new())
    }

    fn region(&self, _params: &[(Param, f64)]) -> Option<String> {
        None
    }
}
