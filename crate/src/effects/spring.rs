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

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        let (k, c) = (theta[0], theta[1]);
        let mut params = vec![(Param(&STIFFNESS), k)];
        // (Held at zero stiffness the spring has no rest position.)
        if k > 0.0 {
            params.push((Param(&REST), -c / k));
        }
        params.push((Param(&CONSTANT), c));
        (params, Vec::new())
    }

    fn region(&self, params: &[(Param, f64)]) -> Option<String> {
        let x0 = value_of(params, &REST)?;
        value_of(params, &STIFFNESS)?;
        Some(format!("grows along the travel: a spring-like pull towards x = {:.1} mm", x0 * 1e3))
    }
}
