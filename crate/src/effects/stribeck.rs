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
            field("alpha1_v", "α₁", "V", 0.0, 0.3, false, "stiction excess over Coulomb"),
            field("vs_mps", "vₛ", "m/s", 1e-4, 0.05, true, "Stribeck velocity"),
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

    /// The band of speeds where the excess acts, from the fitted Stribeck velocity: it
    /// falls to a tenth by `vs ln 10`. Above or below the Coulomb level from the sign
    /// of the fitted excess (below is the opposite of Stribeck: no band is printed).
    fn region(&self, params: &[(Param, f64)]) -> Option<String> {
        let (excess, vs) = (value_of(params, &EXCESS)?, value_of(params, &VELOCITY)?);
        if excess < 0.0 {
            return Some("friction below the Coulomb level at low speed (the opposite of Stribeck)".into());
        }
        (excess > 0.0 && vs > 0.0).then(|| {
            format!(
                "friction above the Coulomb level at low speed, on both sides of every reversal: the excess falls to a tenth by {:.1} mm/s (Stribeck velocity {:.1} mm/s)",
                1e3 * vs * std::f64::consts::LN_10,
                1e3 * vs
            )
        })
    }

    /// As [`Identified::region`], with the band printed only when it reaches into the
    /// fitted speeds and ends below the fastest of them.
    fn region_on(&self, params: &[(Param, f64)], on: &Span) -> Option<String> {
        let (excess, vs) = (value_of(params, &EXCESS)?, value_of(params, &VELOCITY)?);
        let band = vs * std::f64::consts::LN_10;
        if excess > 0.0 && band < on.speed_min_mps {
            return Some(format!(
                "friction above the Coulomb level at the lowest fitted speeds: its band ends below the slowest fitted sample ({:.1} mm/s)",
                1e3 * on.speed_min_mps
            ));
        }
        if excess > 0.0 && vs > on.speed_max_mps {
            return Some(format!(
                "friction falling with speed over all the fitted speeds (up to {:.1} mm/s): no low-speed band on this data",
                1e3 * on.speed_max_mps
            ));
        }
        self.region(params)
    }
}

#[cfg(test)]
mod words {
    use super::*;

    fn words(excess: f64, vs_mps: f64) -> Option<String> {
        Stribeck::typical().region(&[(Param(&EXCESS), excess), (Param(&VELOCITY), vs_mps)])
    }

    #[test]
    fn the_band_moves_with_the_stribeck_velocity_and_flips_with_the_excess() {
        let slow = words(0.05, 2e-3).expect("words");
        let fast = words(0.05, 8e-3).expect("words");
        assert!(slow.contains("by 4.6 mm/s (Stribeck velocity 2.0 mm/s)"), "{slow}");
        assert!(fast.contains("by 18.4 mm/s (Stribeck velocity 8.0 mm/s)"), "{fast}");
        let below = words(-0.05, 2e-3).expect("words");
        assert!(below.starts_with("friction below") && !below.contains("mm/s"), "{below}");
        assert_eq!(words(0.0, 2e-3), None);
    }

    #[test]
    fn a_band_outside_the_fitted_speeds_is_said_without_its_value() {
        use crate::identify::data::measurement::ForceUnit;
        let on = Span { x_min_m: -0.05, x_max_m: 0.05, speed_min_mps: 0.02, speed_max_mps: 0.9, unit: ForceUnit::Volt };
        let w = |vs: f64| {
            Stribeck::typical().region_on(&[(Param(&EXCESS), 0.05), (Param(&VELOCITY), vs)], &on).expect("words")
        };
        // vs ln 10 = 4.6 mm/s, below the slowest fitted 20 mm/s; 8 mm/s gives 18.4 mm/s, still below.
        for vs in [2e-3, 8e-3] {
            let below = w(vs);
            assert!(below.contains("ends below the slowest fitted sample (20.0 mm/s)"), "{below}");
            assert!(!below.contains("Stribeck velocity"), "{below}");
        }
        let inside = w(0.05);
        assert!(inside.contains("by 115.1 mm/s (Stribeck velocity 50.0 mm/s)"), "{inside}");
        let beyond = w(1.5);
        assert!(beyond.contains("over all the fitted speeds (up to 900.0 mm/s)"), "{beyond}");
        assert!(!beyond.contains("Stribeck velocity"), "{beyond}");
    }
}
