//! Direction-dependent friction: the Coulomb level and the viscous slope differ between
//! +x and -x motion, `f = delta |Sf(v)| + delta_b |v|` on top of Coulomb and viscous
//! friction, giving the four levels `Fc+ = Fc + delta`, `Fc- = Fc - delta`,
//! `B+ = B + delta_b`, `B- = B - delta_b`.

use serde::{Deserialize, Serialize};

use crate::effects::coulomb::{sign_column, sign_slope};
use crate::effects::law::*;
use crate::effects::EffectKind;
use crate::error::{check_finite, Result};
use crate::math::SignShape;

/// Direction-dependent friction: the Coulomb level is `Af + delta` moving in +x and
/// `Af - delta` moving in -x; the viscous slope `B + delta_b` and `B - delta_b`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Asymmetry {
    /// Half the difference of the two directions' Coulomb levels \[V\].
    pub delta_v: f64,
    /// Smooth approximation of sign(v).
    pub shape: SignShape,
    /// Half the difference of the two directions' viscous slopes [V/(m/s)] (0 unless
    /// given; `viscous-asymmetry` is the same term on its own).
    #[serde(default)]
    pub delta_b_v_s_per_m: f64,
}

/// Half the Coulomb difference between directions.
pub const DELTA_COULOMB: Quantity = quantity("coulomb_asymmetry", "Coulomb asymmetry", dim(1, ""));
/// Half the viscous difference between directions.
pub const DELTA_VISCOUS: Quantity = quantity("viscous_asymmetry", "viscous asymmetry", dim(1, " s/m"));
/// The Coulomb level moving in +x.
pub const COULOMB_PLUS: Quantity = quantity("coulomb_plus", "coulomb plus", dim(1, ""));
/// The Coulomb level moving in -x.
pub const COULOMB_MINUS: Quantity = quantity("coulomb_minus", "coulomb minus", dim(1, ""));
/// The viscous slope moving in +x.
pub const VISCOUS_PLUS: Quantity = quantity("viscous_plus", "viscous plus", dim(1, " s/m"));
/// The viscous slope moving in -x.
pub const VISCOUS_MINUS: Quantity = quantity("viscous_minus", "viscous minus", dim(1, " s/m"));

impl EffectLaw for Asymmetry {
    const SPEC: Spec = Spec {
        title: "Direction asymmetry",
        physics: "Direction-dependent friction: the Coulomb level differs between +x and -x motion (preload, cable carrier, seal orientation).",
        role: Role::Friction,
        fields: &[field("delta_v", "δ", "V", -0.1, 0.1, false, "half the +x/-x Coulomb difference")],
        candidate: Some(Candidate {
            signature: "Direction-dependent friction: the Coulomb level and the viscous slope differ between +x and -x motion (Fc+, Fc-, B+, B-; a worn ball screw, a seal that drags one way). Its Coulomb part alone is the same force as an offset in sliding; its viscous part is not.",
            search: Search::None,
            filtered: true,
            replaces: &[],
            parameter_count: 2,
            rank: 6,
            lookalikes: &[(
                EffectKind::Offset,
                "In sliding an offset and a direction-dependent Coulomb level are the same force (each adds one constant to the force in both directions), so no motion record tells them apart, and moves in +x and -x do not either. They differ at rest: an offset acts on a carriage that stands still, friction does not. Run the presliding step test at rest (`--experiment steps`): with an offset the staircase's displacement is centred on u = -offset, and at zero input the carriage drifts when the offset beats stiction; with asymmetric friction it is centred on u = 0. Only a viscous asymmetry (a slope that differs with direction) shows in motion: constant-speed moves at several speeds in each direction tell it from an offset.",
            )],
        }),
    };

    fn typical() -> Self {
        Asymmetry { delta_v: 0.02, shape: SignShape::default(), delta_b_v_s_per_m: 0.0 }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_finite(&format!("{field}.delta_v"), self.delta_v)?;
        check_finite(&format!("{field}.delta_b_v_s_per_m"), self.delta_b_v_s_per_m)?;
        self.shape.validate(&format!("{field}.shape"))
    }

    fn theta_len(&self) -> usize {
        2
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.delta_v;
        theta[1] = self.delta_b_v_s_per_m;
    }

    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        phi[0] = self.shape.eval(s.v_mps).abs();
        phi[1] = s.v_mps.abs();
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        Asymmetry { delta_v: theta[0], delta_b_v_s_per_m: theta[1], ..*self }
    }

    fn stiffness(&self, theta: &[f64]) -> (f64, f64) {
        (sign_slope(theta[0], &self.shape) + theta[1].abs(), 0.0)
    }
}

impl Identified for Asymmetry {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        cols.push(sign_column(&self.shape, r).iter().map(|g| g.abs()).collect());
        cols.push(r.v_mps.iter().map(|v| v.abs()).collect());
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[DELTA_COULOMB, DELTA_VISCOUS]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        Vec::new()
    }

    fn with_searched(&self, _values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Asymmetry(*self)
    }

    fn report(&self, theta: &[f64], base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        let (d, db) = (theta[0], theta[1]);
        let (fc, b) = (base.coulomb, base.viscous);
        let mut bad = Vec::new();
        if d.abs() > fc.max(0.0) {
            bad.push(Violation::derived(
                Param(&DELTA_COULOMB),
                d,
                "|delta_v| <= coulomb_v",
                "a Coulomb friction level below zero in one direction",
            ));
        }
        if db.abs() > b.max(0.0) {
            bad.push(Violation::derived(
                Param(&DELTA_VISCOUS),
                db,
                "|delta_b| <= viscous",
                "a viscous friction below zero in one direction",
            ));
        }
        let params = vec![
            (Param(&DELTA_COULOMB), d),
            (Param(&DELTA_VISCOUS), db),
            (Param(&COULOMB_PLUS), fc + d),
            (Param(&COULOMB_MINUS), fc - d),
            (Param(&VISCOUS_PLUS), b + db),
            (Param(&VISCOUS_MINUS), b - db),
        ];
        (params, bad)
    }

    /// Which direction the friction is higher in, from the sign of the fitted Coulomb
    /// difference (of the viscous one when the Coulomb levels are equal).
    fn region(&self, params: &[(Param, f64)]) -> Option<String> {
        let d = value_of(params, &DELTA_COULOMB).unwrap_or(0.0);
        let d = if d != 0.0 { d } else { value_of(params, &DELTA_VISCOUS).unwrap_or(0.0) };
        Some(match d.partial_cmp(&0.0) {
            Some(std::cmp::Ordering::Greater) => "depends on the direction of motion: friction higher moving in +x".into(),
            Some(std::cmp::Ordering::Less) => "depends on the direction of motion: friction higher moving in -x".into(),
            _ => "depends on the direction of motion".into(),
        })
    }
}

#[cfg(test)]
mod words {
    use super::*;

    #[test]
    fn the_direction_with_more_friction_follows_the_sign_of_the_difference() {
        let w = |d: f64| Asymmetry::typical().region(&[(Param(&DELTA_COULOMB), d), (Param(&DELTA_VISCOUS), 0.0)]);
        assert!(w(0.02).is_some_and(|s| s.ends_with("moving in +x")));
        assert!(w(-0.02).is_some_and(|s| s.ends_with("moving in -x")));
    }
}
