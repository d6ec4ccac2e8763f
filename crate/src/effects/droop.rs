//! Force droop: the iron core saturates magnetically at high current, so the motor's
//! force per volt falls as the input grows. Motor makers give it as a peak force below
//! `kf` times the peak current; the usual law is a cubic loss of force,
//! `F = u (1 - droop (u / u_ref)^2)` on the carriage, with `droop` the fraction of the
//! force lost at the reference input `u_ref`.

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::effects::EffectKind;
use crate::error::{check_finite, check_positive, Result};

/// Force droop of an iron-core motor: the force `u (1 - droop (u/u_ref)^2)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Droop {
    /// Fraction of the force lost at the reference input (0.05: 5 % at `u_ref`).
    pub droop: f64,
    /// The reference input \[V\] (the amplifier's limit, typically).
    pub u_ref_v: f64,
}

/// The fraction of force lost at the reference input.
pub const FRACTION: Quantity = bounded(
    "droop_fraction",
    "force droop at the reference input",
    dim(0, ""),
    0.0,
    "a force per volt that grows with the input: the opposite of saturation",
);
/// The reference input the droop is given at.
pub const REFERENCE: Quantity = quantity("droop_reference", "force droop reference input", dim(1, ""));

impl EffectLaw for Droop {
    const SPEC: Spec = Spec {
        title: "Force droop (saturation)",
        physics: "Force droop: the iron core saturates at high current, so the motor's force per volt falls as the input grows (a cubic loss of force).",
        role: Role::Force,
        fields: &[
            field("droop", "droop", "-", 0.0, 0.3, false, "fraction of the force lost at the reference input"),
            field("u_ref_v", "u ref", "V", 0.1, 50.0, true, "the reference input"),
        ],
        candidate: Some(Candidate {
            signature: "Force droop: the motor's force per volt falls at large inputs (the iron saturates), so the residual grows with the cube of the input and is largest in the hardest accelerations.",
            search: Search::None,
            filtered: true,
            replaces: &[],
            parameter_count: 1,
            rank: 10,
            lookalikes: &[(
                EffectKind::Payload,
                "Repeat one move at two accelerations: a payload adds a force in proportion to the acceleration at every level, a droop only at large inputs (it grows with the cube of the input).",
            )],
        }),
    };

    fn typical() -> Self {
        Droop { droop: 0.05, u_ref_v: 10.0 }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_finite(&format!("{field}.droop"), self.droop)?;
        check_positive(&format!("{field}.u_ref_v"), self.u_ref_v).map(|_| ())
    }

    fn theta_len(&self) -> usize {
        1
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.droop;
    }

    /// The force lost on the carriage is `droop u (u/u_ref)^2`: its law is that loss.
    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        let r = s.u_v / self.u_ref_v;
        phi[0] = s.u_v * r * r;
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        Droop { droop: theta[0], ..*self }
    }
}

impl Identified for Droop {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        phi_columns(self, r, cols);
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[FRACTION]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        Vec::new()
    }

    fn with_searched(&self, _values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Droop(*self)
    }

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        let mut bad = Vec::new();
        if theta[0] >= 1.0 {
            bad.push(Violation::derived(
                Param(&FRACTION),
                theta[0],
                "< 1",
                "a motor whose force reverses at the reference input",
            ));
        }
        (vec![(Param(&FRACTION), theta[0]), (Param(&REFERENCE), self.u_ref_v)], bad)
    }

    fn region(&self, params: &[(Param, f64)]) -> Option<String> {
        let d = value_of(params, &FRACTION)?;
        Some(format!(
            "grows with the cube of the input: the force per volt {} by {:.1} % at {} (force droop)",
            if d >= 0.0 { "falls" } else { "rises" },
            100.0 * d.abs(),
            self.u_ref_v
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The known property: at the reference input the motor gives `1 - droop` of its
    /// force, and the loss is odd in the input (it opposes the push either way).
    #[test]
    fn at_the_reference_input_the_force_falls_by_the_droop() {
        let d = Droop { droop: 0.05, u_ref_v: 10.0 };
        let theta = [d.droop];
        let inp = |u: f64| ForceInput { t_s: 0.0, x_m: 0.0, v_mps: 0.1, u_v: u, h_s: 1e-5, inv_h: 1e5 };
        let mut st = EffectState::None;
        for u in [10.0, -10.0] {
            // The carriage feels u minus the law.
            let motor = u - d.step(&mut st, &inp(u), &theta);
            assert!((motor - 0.95 * u).abs() < 1e-12, "u = {u}: {motor}");
        }
        let small = 1.0 - d.step(&mut st, &inp(1.0), &theta);
        assert!((small - (1.0 - 0.05 * 0.01)).abs() < 1e-12, "1 V keeps 99.95 %: {small}");
    }
}
