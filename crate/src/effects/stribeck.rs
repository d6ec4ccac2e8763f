//! The Stribeck effect: friction above the Coulomb level near zero velocity (stiction),
//! falling to it within a few mm/s: `f = alpha1 exp(-|v/vs|) Sf(v)`.

use serde::{Deserialize, Serialize};

use crate::effects::coulomb::{sign_column, sign_slope};
use crate::effects::law::*;
use crate::effects::lugre::StribeckForm;
use crate::effects::EffectKind;
use crate::error::{check_non_negative, check_positive, Result};
use crate::math::SignShape;

/// Stribeck static map: the stiction excess over Coulomb, `f = alpha1 exp(-|v/vs|)
/// Sf(v)`. Add it to `coulomb` and `viscous` for the full static curve
/// `g(v) sgn(v) + B v`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Stribeck {
    /// Stiction excess `alpha1` \[V\].
    pub alpha1_v: f64,
    /// Stribeck velocity `vs` [m/s].
    pub vs_mps: f64,
    /// Smooth approximation of sign(v).
    pub shape: SignShape,
}

/// The stiction excess over Coulomb.
pub const EXCESS: Quantity = bounded(
    "stribeck_excess",
    "Stribeck excess",
    dim(1, ""),
    0.0,
    "friction lower near zero speed than in sliding: the opposite of Stribeck",
);
/// The Stribeck velocity.
pub const VELOCITY: Quantity = quantity("stribeck_velocity", "Stribeck velocity", dim(0, "m/s"));

impl EffectLaw for Stribeck {
    const SPEC: Spec = Spec {
        title: "Stribeck effect",
        physics: "Stribeck effect: friction is higher near zero velocity (stiction) and falls to the Coulomb level within a few mm/s.",
        role: Role::Friction,
        fields: &[
            field("alpha1_v", "α1", "V", 0.0, 0.3, false, "stiction excess over Coulomb"),
            field("vs_mps", "vs", "m/s", 1e-4, 0.05, true, "Stribeck velocity"),
        ],
        candidate: Some(Candidate {
            signature: "Stribeck effect: friction rises above the Coulomb level as the velocity approaches zero (stiction); the residual sits at low speed on both sides of every reversal.",
            search: Search::LogGrid { lo: 2e-4, hi: 5e-2, n: 14 },
            filtered: true,
            replaces: &[],
            parameter_count: 2,
            rank: 0,
            lookalikes: &[(
                EffectKind::Presliding,
                "Run the presliding step test (Fig. 2: small input steps at rest): presliding gives displacements of about u/sigma0 before break-away; then a slow constant-velocity sweep traces the Stribeck curve.",
            )],
        }),
    };

    fn typical() -> Self {
        Stribeck { alpha1_v: 0.0861, vs_mps: 0.0022, shape: SignShape::default() }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_non_negative(&format!("{field}.alpha1_v"), self.alpha1_v)?;
        check_positive(&format!("{field}.vs_mps"), self.vs_mps)?;
        self.shape.validate(&format!("{field}.shape"))
    }

    fn theta_len(&self) -> usize {
        1
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.alpha1_v;
    }

    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        phi[0] = StribeckForm::Exponential.decay(s.v_mps, self.vs_mps) * self.shape.eval(s.v_mps);
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        Stribeck { alpha1_v: theta[0], ..*self }
    }

    fn stiffness(&self, theta: &[f64]) -> (f64, f64) {
        (sign_slope(theta[0], &self.shape), 0.0)
    }
}

impl Identified for Stribeck {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        let sign = sign_column(&self.shape, r);
        let vs = self.vs_mps;
        cols.push(r.v_mps.iter().zip(sign.iter()).map(|(v, g)| StribeckForm::Exponential.decay(*v, vs) * g).collect());
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[EXCESS]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        vec![(Param(&VELOCITY), self.vs_mps)]
    }

    fn with_searched(&self, values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Stribeck(Stribeck { vs_mps: values[0], ..*self })
    }

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        (vec![(Param(&EXCESS), theta[0]), (Param(&VELOCITY), self.vs_mps)], Vec::new())
    }

    fn region(&self, _params: &[(Param, f64)]) -> Option<String> {
        None
    }
}
