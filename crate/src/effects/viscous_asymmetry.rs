//! Direction-dependent viscous friction alone, `f = delta_b |v|`: the viscous slope is
//! `B + delta_b` moving in +x and `B - delta_b` in -x (a worn ball screw, a seal that
//! drags one way). The identification fits it as part of `asymmetry`.

use serde::{Deserialize, Serialize};

use crate::effects::asymmetry::DELTA_VISCOUS;
use crate::effects::law::*;
use crate::error::{check_finite, Result};

/// Direction-dependent viscous friction: `f = delta_b |v|`. With
/// [`crate::effects::asymmetry::Asymmetry`] it gives the four levels `Fc+, Fc-, B+, B-`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ViscousAsymmetry {
    /// Half the difference of the two directions' viscous slopes [V/(m/s)].
    pub delta_b_v_s_per_m: f64,
}

impl EffectLaw for ViscousAsymmetry {
    const SPEC: Spec = Spec {
        title: "Direction asymmetry, viscous",
        physics: "Direction-dependent viscous friction: the viscous slope differs between +x and -x motion (a worn ball screw, a seal that drags one way).",
        role: Role::Friction,
        fields: &[field(
            "delta_b_v_s_per_m",
            "δB",
            "V/(m/s)",
            -0.3,
            0.3,
            false,
            "half the +x/-x viscous difference",
        )],
        candidate: None,
    };

    fn typical() -> Self {
        ViscousAsymmetry { delta_b_v_s_per_m: 0.04 }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_finite(&format!("{field}.delta_b_v_s_per_m"), self.delta_b_v_s_per_m).map(|_| ())
    }

    fn theta_len(&self) -> usize {
        1
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.delta_b_v_s_per_m;
    }

    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        phi[0] = s.v_mps.abs();
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        ViscousAsymmetry { delta_b_v_s_per_m: theta[0] }
    }

    fn stiffness(&self, theta: &[f64]) -> (f64, f64) {
        (theta[0].abs(), 0.0)
    }
}

impl Identified for ViscousAsymmetry {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        phi_columns(self, r, cols);
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[DELTA_VISCOUS]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        Vec::new()
    }

    fn with_searched(&self, _values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::ViscousAsymmetry(*self)
    }

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        (vec![(Param(&DELTA_VISCOUS), theta[0])], Vec::new())
    }

    fn region(&self, _params: &[(Param, f64)]) -> Option<String> {
        None
    }
}
