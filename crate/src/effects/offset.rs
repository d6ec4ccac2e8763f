//! A constant force along +x: gravity on an inclined axis, the pull of a cable carrier.

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::error::{check_finite, Result};

/// A constant force along +x on the carriage \[V\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Offset {
    /// The force \[V\].
    pub offset_v: f64,
}

/// The constant force on the carriage, along +x.
pub const OFFSET: Quantity = quantity("offset", "offset", dim(1, ""));

impl EffectLaw for Offset {
    const SPEC: Spec = Spec {
        title: "Constant offset force",
        physics: "Constant offset force: gravity on an inclined axis or the pull of a cable carrier.",
        role: Role::Force,
        fields: &[field("offset_v", "F0", "V", -0.5, 0.5, false, "constant force along +x")],
        candidate: Some(Candidate {
            signature: "Constant offset force: gravity on an inclined axis or the pull of a cable carrier, the same in both directions.",
            search: Search::None,
            filtered: false,
            replaces: &[],
            parameter_count: 1,
            rank: 5,
            lookalikes: &[],
        }),
    };

    fn typical() -> Self {
        Offset { offset_v: 0.05 }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_finite(&format!("{field}.offset_v"), self.offset_v).map(|_| ())
    }

    fn theta_len(&self) -> usize {
        1
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.offset_v;
    }

    /// A force on the carriage: its law is minus it.
    #[inline]
    fn phi(&self, _s: &Sample, phi: &mut [f64]) {
        phi[0] = -1.0;
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        Offset { offset_v: theta[0] }
    }
}

impl Identified for Offset {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        cols.push(vec![-1.0; r.len()]);
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[OFFSET]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        Vec::new()
    }

    fn with_searched(&self, _values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Offset(*self)
    }

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        (vec![(Param(&OFFSET), theta[0])], Vec::new())
    }

    fn region(&self, _params: &[(Param, f64)]) -> Option<String> {
        Some("a constant bias, the same in both directions".into())
    }
}
