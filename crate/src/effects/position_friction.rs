//! Friction raised on one stretch of the guide (wear, contamination, a damaged way): an
//! extra Coulomb level `f = extra w(x) Sf(v)`, where the stretch's profile `w` is 1 on
//! `start <= x <= end` and 0 elsewhere when its edges are sharp, and rises and falls
//! smoothly (a smoothstep, 0 to 1 over `edge` centred on each end) when they are not:
//! worn ways seldom end on a line.

use serde::{Deserialize, Serialize};

use crate::effects::coulomb::{sign_column, sign_slope};
use crate::effects::law::*;
use crate::effects::EffectKind;
use crate::error::{check_finite, Error, Result};
use crate::math::SignShape;

/// Friction raised on one stretch of the guide: an extra Coulomb level while
/// `start_m <= x <= end_m`, with edges `edge_m` wide.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PositionFriction {
    /// Start of the stretch \[m\]: where the extra level reaches half its value.
    pub start_m: f64,
    /// End of the stretch \[m\]: where the extra level falls to half its value.
    pub end_m: f64,
    /// Width of each edge \[m\]: the extra level rises from 0 to full over `edge_m`
    /// centred on `start_m` (and falls so about `end_m`); 0 for sharp edges, the
    /// default, at most `end_m - start_m`.
    #[serde(default)]
    pub edge_m: f64,
    /// Extra Coulomb level on the stretch \[V\].
    pub extra_v: f64,
    /// Smooth approximation of sign(v).
    pub shape: SignShape,
}

/// Start of the stretch.
pub const START: Quantity = quantity("stretch_start", "stretch start", dim(0, "m"));
/// End of the stretch.
pub const END: Quantity = quantity("stretch_end", "stretch end", dim(0, "m"));
/// The width of each edge of the stretch.
pub const EDGE: Quantity = quantity("stretch_edge", "stretch edge width", dim(0, "m"));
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
            field("edge_m", "edge", "m", 0.0, 0.05, false, "width of each edge (0: sharp)"),
            field("extra_v", "ΔFc", "V", -0.1, 0.3, false, "extra Coulomb level on the stretch"),
        ],
        candidate: Some(Candidate {
            signature: "Friction raised on one stretch of the guide (wear, contamination, a damaged way): the Coulomb level is higher there than on the rest of the travel.",
            search: Search::Stretch,
            filtered: true,
            replaces: &[],
            parameter_count: 4,
            rank: 8,
            lookalikes: &[(
                EffectKind::Cogging,
                "Move slowly at constant speed in both directions over the suspected stretch: friction raised there opposes the motion (the force flips sign with direction), a position force (cogging, spring) keeps its sign.",
            )],
        }),
    };

    fn typical() -> Self {
        PositionFriction { start_m: 0.0, end_m: 0.04, edge_m: 0.0, extra_v: 0.05, shape: SignShape::default() }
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
        check_finite(&f("edge_m"), self.edge_m)?;
        if !(0.0..=self.end_m - self.start_m).contains(&self.edge_m) {
            return Err(Error::invalid(
                f("edge_m"),
                format!(
                    "must be between 0 and the stretch's length end_m - start_m ({} m), got {} m",
                    self.end_m - self.start_m,
                    self.edge_m
                ),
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
        phi[0] = self.profile(s.x_m) * self.shape.eval(s.v_mps);
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        PositionFriction { extra_v: theta[0], ..*self }
    }

    fn stiffness(&self, theta: &[f64]) -> (f64, f64) {
        (sign_slope(theta[0], &self.shape), 0.0)
    }
}

impl PositionFriction {
    /// The stretch's profile at `x_m`: the share of the extra level acting there, 1 on
    /// the stretch and 0 off it, with smoothstep edges `edge_m` wide centred on its ends.
    #[inline]
    pub fn profile(&self, x_m: f64) -> f64 {
        if self.edge_m > 0.0 {
            let ramp = |d: f64| {
                let t = (d / self.edge_m + 0.5).clamp(0.0, 1.0);
                t * t * (3.0 - 2.0 * t)
            };
            ramp(x_m - self.start_m) * ramp(self.end_m - x_m)
        } else if (self.start_m..=self.end_m).contains(&x_m) {
            1.0
        } else {
            0.0
        }
    }
}

impl Identified for PositionFriction {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        let sign = sign_column(&self.shape, r);
        cols.push(r.x_m.iter().zip(sign.iter()).map(|(x, g)| self.profile(*x) * g).collect());
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[EXTRA]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        vec![(Param(&START), self.start_m), (Param(&END), self.end_m), (Param(&EDGE), self.edge_m)]
    }

    /// The ends, and the edge width when given (sharp without it); an edge wider than
    /// the stretch is cut to its length.
    fn with_searched(&self, values: &[f64]) -> crate::effects::Effect {
        let (start_m, end_m) = (values[0], values[1]);
        let edge_m = values.get(2).copied().unwrap_or(0.0).clamp(0.0, (end_m - start_m).max(0.0));
        crate::effects::Effect::PositionFriction(PositionFriction { start_m, end_m, edge_m, ..*self })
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
        (
            vec![(Param(&START), self.start_m), (Param(&END), self.end_m), (Param(&EDGE), self.edge_m), (Param(&EXTRA), e)],
            bad,
        )
    }

    /// "raised" or "lowered" from the sign of the fitted extra level (nothing when it
    /// is zero: no stretch differs), with the edges' fitted width when they are not
    /// sharp (wider than 0.05 mm).
    fn region(&self, params: &[(Param, f64)]) -> Option<String> {
        let (a, b, e) = (value_of(params, &START)?, value_of(params, &END)?, value_of(params, &EXTRA)?);
        let edge = value_of(params, &EDGE).filter(|w| *w > 5e-5);
        let how = if e > 0.0 {
            "raised"
        } else if e < 0.0 {
            "lowered"
        } else {
            return None;
        };
        let edges = edge.map_or(String::new(), |w| format!(", its edges {:.1} mm wide", w * 1e3));
        Some(format!("friction {how} on x from {:.1} to {:.1} mm{edges}", a * 1e3, b * 1e3))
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

    #[test]
    fn smooth_edges_are_named_with_their_fitted_width() {
        let p = PositionFriction::typical();
        let at = |edge: f64| {
            p.region(&[(Param(&START), 0.01), (Param(&END), 0.05), (Param(&EDGE), edge), (Param(&EXTRA), 0.05)])
        };
        assert_eq!(at(0.006).as_deref(), Some("friction raised on x from 10.0 to 50.0 mm, its edges 6.0 mm wide"));
        assert_eq!(at(0.0).as_deref(), Some("friction raised on x from 10.0 to 50.0 mm"));
    }
}

#[cfg(test)]
mod profile {
    use super::*;

    fn stretch(edge_m: f64) -> PositionFriction {
        PositionFriction { start_m: 0.01, end_m: 0.05, edge_m, ..PositionFriction::typical() }
    }

    /// The profile's integral over x by the midpoint rule \[m\].
    fn area(p: &PositionFriction) -> f64 {
        let (lo, hi, n) = (-0.05, 0.1, 150_000);
        let h = (hi - lo) / n as f64;
        (0..n).map(|k| p.profile(lo + (k as f64 + 0.5) * h) * h).sum()
    }

    #[test]
    fn a_smooth_edge_is_half_way_at_the_end_and_keeps_the_stretchs_length() {
        for edge in [0.0, 0.002, 0.01, 0.04] {
            let p = stretch(edge);
            // Odd about each end: the area is the length whatever the edges' width.
            assert!((area(&p) - 0.04).abs() < 1e-6, "edge {edge}: area {}", area(&p));
            assert_eq!(p.profile(-0.02), 0.0);
            assert_eq!(p.profile(0.08), 0.0);
            if edge > 0.0 && edge <= 0.02 {
                assert!((p.profile(0.01) - 0.5).abs() < 1e-12 && (p.profile(0.05) - 0.5).abs() < 1e-12);
                assert_eq!(p.profile(0.03), 1.0);
            }
        }
    }

    #[test]
    fn a_smooth_edge_is_continuous_and_tends_to_the_sharp_one() {
        let p = stretch(0.004);
        let h = 1e-7;
        let mut x = -0.01;
        while x < 0.07 {
            assert!((p.profile(x + h) - p.profile(x)).abs() < 1.5 * h / 0.004 + 1e-12, "jump at {x}");
            x += 1e-4;
        }
        let (fine, sharp) = (stretch(1e-6), stretch(0.0));
        for x in [0.0099, 0.0101, 0.03, 0.0499, 0.0501] {
            assert_eq!(fine.profile(x), sharp.profile(x), "x {x}");
        }
    }

    #[test]
    fn an_edge_wider_than_the_stretch_is_refused_by_name() {
        let p = stretch(0.05);
        let err = p.validate("rig.position-friction").expect_err("refused").to_string();
        assert!(err.contains("rig.position-friction.edge_m"), "{err}");
        assert!(stretch(-0.001).validate("f").is_err());
    }
}
