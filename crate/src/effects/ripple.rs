//! Force ripple: the motor's force per volt varies periodically with position,
//! `F = u sum_k r_k sin(2 pi k x / pitch + phi_k)` on the carriage (`r_k` fractions).

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::effects::periodic::{self, Harmonic};
use crate::error::Result;

/// Force ripple: the force gain varies with position.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ripple {
    /// Magnet pitch \[m\].
    pub pitch_m: f64,
    /// Harmonics, k = 1, 2, ... (amplitudes as fractions of u).
    pub harmonics: Vec<Harmonic>,
}

/// The first harmonic's sine coefficient.
pub const SIN: Quantity = quantity("ripple_sin", "ripple sin", dim(0, ""));
/// The first harmonic's cosine coefficient.
pub const COS: Quantity = quantity("ripple_cos", "ripple cos", dim(0, ""));
/// The magnet pitch.
pub const PITCH: Quantity = quantity("ripple_pitch", "ripple pitch", dim(0, "m"));
/// The first harmonic's amplitude, as a fraction of the input.
pub const FRACTION: Quantity = quantity("ripple_fraction", "ripple fraction", dim(0, ""));

const COEFFICIENTS: [Quantity; 2] = [SIN, COS];

impl EffectLaw for Ripple {
    const SPEC: Spec = Spec {
        title: "Force ripple",
        physics: "Force ripple: the motor's force per volt varies periodically with position, so the error is proportional to the input and periodic in position.",
        role: Role::Force,
        fields: &[
            field("pitch_m", "pitch", "m", 0.005, 0.06, false, "magnet pitch"),
            field("harmonics.0.amplitude", "r1", "-", 0.0, 0.2, false, "ripple as a fraction of u"),
        ],
        candidate: Some(Candidate {
            signature: "Force ripple: the motor's force per volt varies periodically with position, so the residual is periodic in position and grows with the input.",
            search: Search::Pitch { by_input: true },
            filtered: true,
            replaces: &[],
            parameter_count: 3,
            rank: 3,
            lookalikes: &[],
        }),
    };

    fn typical() -> Self {
        Ripple { pitch_m: 0.024, harmonics: vec![Harmonic { amplitude: 0.03, phase_rad: 0.0 }] }
    }

    fn validate(&self, field: &str) -> Result<()> {
        periodic::validate(field, self.pitch_m, &self.harmonics)
    }

    /// Two per harmonic, `r cos phi` and `r sin phi`.
    fn theta_len(&self) -> usize {
        (2 * self.harmonics.len()).min(MAX_THETA)
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        periodic::theta(&self.harmonics, theta);
    }

    /// A force on the carriage proportional to the input: its law is minus the input
    /// times the sines and cosines.
    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        periodic::phi(self.pitch_m, s.x_m, -s.u_v, phi);
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        Ripple { pitch_m: self.pitch_m, harmonics: periodic::harmonics(theta) }
    }
}

impl Identified for Ripple {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        periodic::columns(r.x_m, self.pitch_m, self.harmonics.len(), Some(r.u_v), cols);
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &COEFFICIENTS[..2 * self.harmonics.len().min(1)]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        vec![(Param(&PITCH), self.pitch_m)]
    }

    fn with_searched(&self, values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Ripple(Ripple { pitch_m: values[0], ..Ripple::typical() })
    }

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        let fraction = theta[0].hypot(theta[1]);
        let mut bad = Vec::new();
        if fraction.is_nan() || fraction >= 1.0 {
            bad.push(Violation::derived(
                Param(&FRACTION),
                fraction,
                "< 1",
                "a force ripple that reverses the motor's force",
            ));
        }
        (vec![(Param(&FRACTION), fraction), (Param(&PITCH), self.pitch_m)], bad)
    }

    fn region(&self, params: &[(Param, f64)]) -> Option<String> {
        let p = value_of(params, &PITCH)?;
        Some(format!("periodic in position, {:.1} mm (ripple)", p * 1e3))
    }
}
