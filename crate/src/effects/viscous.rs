//! Viscous friction `f = B v`: lubricant shear, eddy currents.

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::error::{check_non_negative, Result};

/// Viscous friction `f = B v`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Viscous {
    /// Viscous coefficient `B` [V/(m/s)].
    pub b_v_s_per_m: f64,
}

/// The base model's viscous coefficient.
pub const VISCOUS: Quantity =
    bounded("viscous", "viscous", dim(1, " s/m"), 0.0, "a viscous friction that pushes the carriage along");

impl EffectLaw for Viscous {
    const SPEC: Spec = Spec {
        title: "Viscous friction",
        physics: "Viscous friction: a force proportional to velocity (lubricant shear, eddy currents).",
        role: Role::Friction,
        fields: &[field("b_v_s_per_m", "B", "V/(m/s)", 0.0, 1.0, false, "viscous coefficient")],
        candidate: None,
    };

    fn typical() -> Self {
        Viscous { b_v_s_per_m: 0.166 }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_non_negative(&format!("{field}.b_v_s_per_m"), self.b_v_s_per_m).map(|_| ())
    }

    fn theta_len(&self) -> usize {
        1
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.b_v_s_per_m;
    }

    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        phi[0] = s.v_mps;
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        Viscous { b_v_s_per_m: theta[0] }
    }

    fn stiffness(&self, theta: &[f64]) -> (f64, f64) {
        (theta[0].abs(), 0.0)
    }
}

impl Identified for Viscous {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        cols.push(r.v_mps.to_vec());
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[VISCOUS]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        Vec::new()
    }

    fn with_searched(&self, _values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Viscous(*self)
    }

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        (vec![(Param(&VISCOUS), theta[0])], Vec::new())
    }

    fn region(&self, _params: &[(Param, f64)]) -> Option<String> {
        None
    }
}
