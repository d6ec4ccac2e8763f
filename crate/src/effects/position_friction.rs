//! Friction raised on one stretch of the guide (wear, contamination, a damaged way): an
//! extra Coulomb level `f = extra Sf(v)` while `start <= x <= end`.

use serde::{Deserialize, Serialize};

use crate::effects::coulomb::{sign_column, sign_slope};
use crate::effects::law::*;
use crate::effects::EffectKind;
use crate::error::{check_finite, Error, Result};
use crate::math::SignShape;

/// Friction raised on one stretch of the guide: an extra Coulomb level while
/// `start_m <= x <= end_m`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PositionFriction {
    /// Start of the stretch \[m\].
    pub start_m: f64,
    /// End of the stretch \[m\].
    pub end_m: f64,
    /// Extra Coulomb level on the stretch \[V\].
    pub extra_v: f64,
    /// Smooth approximation of sign(v).
    pub shape: SignShape,
}

/// Start of the stretch.
pub const START: Quantity = quantity("stretch_start", "stretch start", dim(0, "m"));
/// End of the stretch.
pub const END: Quantity = quantity("stretch_end", "stretch end", dim(0, "m"));
/// The extra Coulomb level on the stretch.
pub const EXTRA: Quantity = quantity("stretch_extra", "stretch extra friction", dim(1, ""));

impl EffectLaw for PositionFriction {
    const SPEC: Spec = Spec {
        title: "Friction on a stretch",
        physics: "Friction raised on one stretch of the guide (wear, contamination): the Coulomb level is higher there than elsewhere.",
        role: Role::Friction,
        fields: &[
            field("start_m", "x start", "m", -0.5, 0.5, false, "start of the stretch"),
            field("end_m", "x end", "m", -0.5, 0.5, false, "end of the stretch"),
            field("extra_v", "ΔFc", "V", -0.1, 0.3, false, "extra Coulomb level on the stretch"),
        ],
        candidate: Some(Candidate {
            signature: "Friction raised on one stretch of the guide (wear, contamination, a damaged way): the Coulomb level is higher there than on the rest of the travel.",
            search: Search::Stretch,
            filtered: true,
            replaces: &[],
            parameter_count: 3,
            rank: 8,
            lookalikes: &[(
                EffectKind::Cogging,
                "Move slowly at constant speed in both directions over the suspected stretch: friction raised there opposes the motion (the force flips sign with direction), a position force (cogging, spring) keeps its sign.",
            )],
        }),
    };

    fn typical() -> Self {
        PositionFriction { start_m: 0.0, end_m: 0.04, extra_v: 0.05, shape: SignShape::default() }
    }

    fn validate(&self, field: &str) -> Result<()> {
        let f = |p: &str| format!("{field}.{p}");
        check_finite(&f("start_m"), self.start_m)?;
        check_finite(&f("end_m"), self.end_m)?;
        if self.end_m <= self.start_m {
            return Err(Error::invalid(
                f("end_m"),
                format!("must be above start_m ({} m), got {} m", self.start_m, self.end_m),
            ));
        }
        check_finite(&f("extra_v"), self.extra_v)?;
        self.shape.validate(&f("shape"))
    }

    fn theta_len(&self) -> usize {
        1
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.extra_v;
    }

    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        phi[0] = if (self.start_m..=self.end_m).contains(&s.x_m) { self.shape.eval(s.v_mps) } else { 0.0 };
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        PositionFriction { extra_v: theta[0], ..*self }
    }

    fn stiffness(&self, theta: &[f64]) -> (f64, f64) {
        (sign_slope(theta[0], &self.shape), 0.0)
    }
}

impl Identified for PositionFriction {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        let (a, b) = (self.start_m, self.end_m);
        let sign = sign_column(&self.shape, r);
        cols.push(r.x_m.iter().zip(sign.iter()).map(|(x, g)| if (a..=b).contains(x) { *g } else { 0.0 }).collect());
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[EXTRA]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        vec![(Param(&START), self.start_m), (Param(&END), self.end_m)]
    }

    fn with_searched(&self, values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::PositionFriction(PositionFriction { start_m: values[0], end_m: values[1], ..*self })
    }

    fn report(&self, theta: &[f64], base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        let e = theta[0];
        let mut bad = Vec::new();
        if base.coulomb + e < 0.0 {
            bad.push(Violation::derived(
                Param(&EXTRA),
                e,
                "extra_v >= -coulomb_v",
                "a Coulomb friction level below zero on the stretch",
            ));
        }
        (vec![(Param(&START), self.start_m), (Param(&END), self.end_m), (Param(&EXTRA), e)], bad)
    }

    /// "raised" or "lowered" from the sign of the fitted extra level (nothing when it
    /// is zero: no stretch differs).
    fn region(&self, params: &[(Param, f64)]) -> Option<String> {
        let (a, b, e) = (value_of(params, &START)?, value_of(params, &END)?, value_of(params, &EXTRA)?);
        let how = if e > 0.0 {
            "raised"
        } else if e < 0.0 {
            "lowered"
        } else {
            return None;
        };
        Some(format!("friction {how} on x from {:.1} to {:.1} mm", a * 1e3, b * 1e3))
    }
}

#[cfg(test)]
mod words {
    use super::*;

    fn words(extra: f64) -> Option<String> {
        let p = PositionFriction::typical();
        p.region(&[(Param(&START), 0.01), (Param(&END), 0.05), (Param(&EXTRA), extra)])
    }

    #[test]
    fn the_stretch_is_raised_or_lowered_with_the_sign_of_its_extra_friction() {
        assert_eq!(words(0.05).as_deref(), Some("friction raised on x from 10.0 to 50.0 mm"));
        assert_eq!(words(-1.32).as_deref(), Some("friction lowered on x from 10.0 to 50.0 mm"));
        assert_eq!(words(0.0), None);
    }
}
