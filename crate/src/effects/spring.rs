//! A spring-like pull along the travel: a cable carrier, a flexure, a hanging cable.
//! `F = -k (x - x_rest)` on the carriage, smooth and linear in x.

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::effects::EffectKind;
use crate::error::{check_finite, Result};

/// A spring-like pull along the travel, `F = -k (x - x_rest)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Spring {
    /// Stiffness `k` [V/m].
    pub stiffness_v_per_m: f64,
    /// Position where the pull vanishes \[m\] (it may lie outside the travel).
    pub rest_m: f64,
}

/// The stiffness of the pull.
pub const STIFFNESS: Quantity = bounded(
    "stiffness",
    "stiffness",
    dim(1, "/m"),
    0.0,
    "a spring that pushes the carriage away from its rest position",
);
/// The pull's input-side force at x = 0, `c = -k x_rest`.
pub const CONSTANT: Quantity = quantity("spring_constant", "spring constant", dim(1, ""));
/// Where the pull vanishes.
pub const REST: Quantity = quantity("spring_rest", "spring rest position", dim(0, "m"));

impl EffectLaw for Spring {
    const SPEC: Spec = Spec {
        title: "Cable carrier spring",
        physics: "Spring-like pull: a cable carrier, flexure or hanging cable pulls the carriage towards one position, a force smooth and nearly linear in x.",
        role: Role::Force,
        fields: &[
            field("stiffness_v_per_m", "k", "V/m", 0.0, 10.0, false, "stiffness of the pull"),
            field("rest_m", "x rest", "m", -1.0, 1.0, false, "where the pull vanishes"),
        ],
        candidate: Some(Candidate {
            signature: "Spring-like pull: a cable carrier, flexure or hanging cable pulls the carriage towards one position, a force smooth and nearly linear in x (stiffness and rest position).",
            search: Search::None,
            filtered: false,
            replaces: &[],
            parameter_count: 2,
            rank: 7,
            lookalikes: &[
                (EffectKind::Cogging, HOLD_AT_POSITIONS),
                (EffectKind::Offset, HOLD_AT_POSITIONS),
                (
                    EffectKind::PositionFriction,
                    "Move slowly at constant speed in both directions over the suspected stretch: friction raised there opposes the motion (the force flips sign with direction), a position force (cogging, spring) keeps its sign.",
                ),
            ],
        }),
    };

    fn typical() -> Self {
        Spring { stiffness_v_per_m: 1.0, rest_m: -0.2 }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_finite(&format!("{field}.stiffness_v_per_m"), self.stiffness_v_per_m)?;
        check_finite(&format!("{field}.rest_m"), self.rest_m).map(|_| ())
    }

    /// `k` and `c = -k x_rest`: the input-side force is `k x + c`, defined also where
    /// a fit holds the stiffness at zero.
    fn theta_len(&self) -> usize {
        2
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.stiffness_v_per_m;
        theta[1] = -self.stiffness_v_per_m * self.rest_m;
    }

    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        phi[0] = s.x_m;
        phi[1] = 1.0;
    }

    /// Held at zero stiffness the spring has no rest position (its constant is then a
    /// force of its own, which only the fitted `theta` keeps).
    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        let (k, c) = (theta[0], theta[1]);
        Spring { stiffness_v_per_m: k, rest_m: if k > 0.0 { -c / k } else { 0.0 } }
    }

    fn stiffness(&self, theta: &[f64]) -> (f64, f64) {
        (0.0, theta[0].abs())
    }
}

const HOLD_AT_POSITIONS: &str = "Hold the carriage at several positions along the travel in closed loop and record the input needed to hold it: a spring's holding force changes linearly with position (its slope is the stiffness), cogging's repeats with the magnet pitch, an offset's is the same everywhere.";

impl Identified for Spring {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        // Linear in the (filtered) position: no further filtering.
        cols.push(r.x_m.to_vec());
        cols.push(vec![1.0; r.len()]);
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[STIFFNESS, CONSTANT]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        Vec::new()
    }

    fn with_searched(&self, _values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Spring(*self)
    }

    /// The rest position `-c / k` is a value only where the data put it: on (or within
    /// [`NEAR_TRAVEL`] of) the travelled range. Further out the fit is a constant plus a
    /// slope on this data ([`Identified::region_on`] says so), and held at zero
    /// stiffness the spring has no rest position at all.
    fn report(&self, theta: &[f64], _base: &Base, w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        let (k, c) = (theta[0], theta[1]);
        let mut params = vec![(Param(&STIFFNESS), k)];
        let rest = -c / k;
        let on_data = w.travelled_m().is_some_and(|(lo, hi)| {
            let pad = NEAR_TRAVEL * (hi - lo);
            rest >= lo - pad && rest <= hi + pad
        });
        if k > 0.0 && on_data {
            params.push((Param(&REST), rest));
        }
        params.push((Param(&CONSTANT), c));
        (params, Vec::new())
    }

    /// Without the travelled range the rest position cannot be judged: only the shape.
    fn region(&self, params: &[(Param, f64)]) -> Option<String> {
        (value_of(params, &STIFFNESS)? > 0.0).then(|| "grows along the travel: a force linear in position, k x + c".into())
    }

    /// The rest position `-c / k` is printed only when it lies on (or within
    /// [`NEAR_TRAVEL`] of) the travelled range; further out the fit is a constant plus
    /// a slope on this data, and is said so: the slope and the force at the travel's
    /// centre.
    fn region_on(&self, params: &[(Param, f64)], on: &Span) -> Option<String> {
        let (k, c) = (value_of(params, &STIFFNESS)?, value_of(params, &CONSTANT)?);
        if k.is_nan() || k <= 0.0 {
            return None;
        }
        let rest = -c / k;
        let travel = format!("{:.1} to {:.1} mm", on.x_min_m * 1e3, on.x_max_m * 1e3);
        if on.near_travel(rest) {
            let place = if (on.x_min_m..=on.x_max_m).contains(&rest) { "inside" } else { "near" };
            return Some(format!(
                "grows along the travel: a spring-like pull towards x = {:.1} mm, {place} the travelled x from {travel}",
                rest * 1e3
            ));
        }
        let xc = on.centre_m();
        Some(format!(
            "a force linear in position on this data: slope k {}/m and a constant {} at the travel's centre x = {:.1} mm \
             (it would vanish far outside the travelled x from {travel}: no rest position on this data)",
            on.unit.format(k),
            on.unit.format(k * xc + c),
            // (+ 0.0: a centre that rounds to zero is "0.0", never "-0.0".)
            (xc * 1e3 * 10.0).round() / 10.0 + 0.0
        ))
    }
}

#[cfg(test)]
mod words {
    use super::*;
    use crate::identify::data::measurement::ForceUnit;

    const ON: Span =
        Span { x_min_m: 0.0, x_max_m: 0.246, speed_min_mps: 1e-3, speed_max_mps: 0.2, unit: ForceUnit::Newton };

    fn words(k: f64, rest_m: f64) -> Option<String> {
        Spring::typical().region_on(&[(Param(&STIFFNESS), k), (Param(&REST), rest_m), (Param(&CONSTANT), -k * rest_m)], &ON)
    }

    #[test]
    fn a_rest_on_the_travel_is_a_pull_towards_it_and_one_far_outside_is_a_slope_and_a_constant() {
        let inside = words(2.0, 0.1).expect("words");
        assert!(inside.contains("towards x = 100.0 mm, inside the travelled x from 0.0 to 246.0 mm"), "{inside}");
        let near = words(2.0, 0.29).expect("words");
        assert!(near.contains("towards x = 290.0 mm, near"), "{near}");
        // 1012 mm, four times the 246 mm travel: k (x - 1.012) is 2 N/m and -2 (1.012 - 0.123) N at the centre.
        let far = words(2.0, 1.012).expect("words");
        let (slope, mid) = (ForceUnit::Newton.format(2.0), ForceUnit::Newton.format(-2.0 * (1.012 - 0.123)));
        assert!(far.starts_with(&format!("a force linear in position on this data: slope k {slope}/m")), "{far}");
        assert!(far.contains(&format!("a constant {mid} at the travel's centre x = 123.0 mm")), "{far}");
        assert!(!far.contains("1012"), "the rest position is not printed: {far}");
        assert!(words(0.0, 0.1).is_none());
    }
}
