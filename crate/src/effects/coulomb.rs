//! Coulomb friction `f = Af Sf(v)`: a constant force opposing the motion (eq. 5).

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::error::{check_non_negative, Result};
use crate::math::SignShape;

/// Smoothing velocity of the sign function used in identification [m/s].
pub const SIGN_EPS_MPS: f64 = 1e-4;

/// The sign shape the identification's columns use, `tanh(v / 0.1 mm/s)`.
pub const IDENTIFICATION_SIGN: SignShape = SignShape::Tanh { eps_mps: SIGN_EPS_MPS };

/// Coulomb friction `f = Af Sf(v)` with a smooth sign shape.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Coulomb {
    /// Coulomb level `Af` \[V\].
    pub af_v: f64,
    /// Smooth approximation of sign(v).
    pub shape: SignShape,
}

/// The base model's Coulomb level.
pub const COULOMB: Quantity =
    bounded("coulomb", "coulomb", dim(1, ""), 0.0, "a Coulomb friction that pushes the carriage along");

/// The slope of a smooth sign's level `level` at zero velocity [V s/m].
pub fn sign_slope(level: f64, shape: &SignShape) -> f64 {
    let eps = match *shape {
        SignShape::Tanh { eps_mps } | SignShape::Atan { eps_mps } => eps_mps,
    };
    level.abs() / eps
}

/// `shape(v)` at every sample: the record's own sign when the shape is the
/// identification's (the same function, computed once: borrowed, not copied), else
/// evaluated.
pub fn sign_column<'a>(shape: &SignShape, r: &Record<'a>) -> std::borrow::Cow<'a, [f64]> {
    if *shape == IDENTIFICATION_SIGN && r.sign.len() == r.len() {
        std::borrow::Cow::Borrowed(r.sign)
    } else {
        r.v_mps.iter().map(|v| shape.eval(*v)).collect()
    }
}

impl EffectLaw for Coulomb {
    const SPEC: Spec = Spec {
        title: "Coulomb friction",
        physics: "Coulomb friction: a constant force opposing the direction of motion.",
        role: Role::Friction,
        fields: &[field("af_v", "Af", "V", 0.0, 0.5, false, "Coulomb level")],
        candidate: None,
    };

    fn typical() -> Self {
        Coulomb { af_v: 0.15, shape: SignShape::default() }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_non_negative(&format!("{field}.af_v"), self.af_v)?;
        self.shape.validate(&format!("{field}.shape"))
    }

    fn theta_len(&self) -> usize {
        1
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.af_v;
    }

    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        phi[0] = self.shape.eval(s.v_mps);
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        Coulomb { af_v: theta[0], ..*self }
    }

    fn stiffness(&self, theta: &[f64]) -> (f64, f64) {
        (sign_slope(theta[0], &self.shape), 0.0)
    }
}

impl Identified for Coulomb {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        cols.push(sign_column(&self.shape, r).into_owned());
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[COULOMB]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        Vec::new()
    }

    fn with_searched(&self, _values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Coulomb(*self)
    }

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        (vec![(Param(&COULOMB), theta[0])], Vec::new())
    }

    fn region(&self, _params: &[(Param, f64)]) -> Option<String> {
        None
    }
}
