//! A payload added during the run: from `time_s` on the moving mass is `mass_ratio`
//! times the stage's own, so the inertial force `m a` no longer matches the model.

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::effects::EffectKind;
use crate::error::{check_non_negative, check_positive, Result};

/// A payload added at `time_s`: the moving mass becomes `mass_ratio` times the stage's
/// mass from then on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Payload {
    /// When the payload is added \[s\].
    pub time_s: f64,
    /// New mass over old mass (2 doubles it).
    pub mass_ratio: f64,
}

/// The mass added.
pub const MASS: Quantity = quantity("payload_mass", "payload mass", dim(1, " s^2/m"));
/// The time of the change.
pub const TIME: Quantity = quantity("payload_time", "payload time", dim(0, "s"));
/// The earliest time the record allows for the change.
pub const EARLIEST: Quantity = quantity("payload_time_earliest", "payload time, earliest", dim(0, "s"));
/// The latest time the record allows for the change.
pub const LATEST: Quantity = quantity("payload_time_latest", "payload time, latest", dim(0, "s"));
/// The moving mass after the change over the mass before.
pub const RATIO: Quantity = quantity("mass_ratio", "mass ratio", dim(0, ""));

impl EffectLaw for Payload {
    const SPEC: Spec = Spec {
        title: "Payload change",
        physics: "Payload change: the moving mass changes at a given time, so the inertial force m a no longer matches the model.",
        role: Role::Inertia,
        fields: &[
            field("time_s", "t", "s", 0.0, 10.0, false, "when the payload is added"),
            field("mass_ratio", "m ratio", "-", 0.2, 5.0, false, "new mass / old mass"),
        ],
        candidate: Some(Candidate {
            signature: "Payload change: the moving mass changed during the run, so after that time the inertial force no longer matches the model.",
            search: Search::RecordTime { margin: 0.05, n: 101 },
            filtered: true,
            replaces: &[],
            parameter_count: 2,
            rank: 4,
            lookalikes: &[(
                EffectKind::Delay,
                "Repeat the same move before and after the suspected time: a payload changes the force from then on, a delay acts the same throughout.",
            )],
        }),
    };

    fn typical() -> Self {
        Payload { time_s: 1.0, mass_ratio: 1.3 }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_non_negative(&format!("{field}.time_s"), self.time_s)?;
        check_positive(&format!("{field}.mass_ratio"), self.mass_ratio).map(|_| ())
    }

    fn theta_len(&self) -> usize {
        1
    }

    /// The mass added, `(ratio - 1) m`.
    fn theta(&self, mass: f64, theta: &mut [f64]) {
        theta[0] = (self.mass_ratio - 1.0) * mass;
    }

    /// The coefficient of the acceleration: one from the time of the change on.
    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        phi[0] = if s.t_s >= self.time_s { 1.0 } else { 0.0 };
    }

    fn with_theta(&self, theta: &[f64], mass: f64) -> Self {
        Payload { mass_ratio: (mass + theta[0]) / mass, ..*self }
    }
}

impl Identified for Payload {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        phi_columns(self, r, cols);
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[MASS]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        vec![(Param(&TIME), self.time_s)]
    }

    fn with_searched(&self, values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Payload(Payload { time_s: values[0], ..*self })
    }

    fn report(&self, theta: &[f64], base: &Base, window: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        let m = base.mass;
        let ratio = (m + theta[0]) / m;
        let (lo, hi) = window.interval(self.time_s);
        let mut bad = Vec::new();
        if ratio.is_nan() || ratio <= 0.0 {
            bad.push(Violation::derived(
                Param(&RATIO),
                ratio,
                "> 0",
                "the moving mass after the change would not be positive",
            ));
        }
        let params = vec![
            (Param(&RATIO), ratio),
            (Param(&TIME), self.time_s),
            (Param(&EARLIEST), lo),
            (Param(&LATEST), hi),
        ];
        (params, bad)
    }

    fn region(&self, params: &[(Param, f64)]) -> Option<String> {
        let (a, b, r) = (value_of(params, &EARLIEST)?, value_of(params, &LATEST)?, value_of(params, &RATIO)?);
        Some(format!("proportional to acceleration from a time between {a:.3} and {b:.3} s on (mass x {r:.2})"))
    }
}
