//! Cogging: the magnetic attraction of the iron core to the magnets, periodic in
//! position and independent of the input, `F = sum_k A_k sin(2 pi k x / pitch + phi_k)`
//! on the carriage.

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::effects::periodic::{self, Harmonic};
use crate::effects::EffectKind;
use crate::error::Result;

/// Cogging: a force periodic in position with the magnet pitch, present even with zero
/// current.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cogging {
    /// Magnet pitch \[m\].
    pub pitch_m: f64,
    /// Harmonics, k = 1, 2, ... (amplitudes in V).
    pub harmonics: Vec<Harmonic>,
}

/// The first harmonic's sine coefficient (`A cos phi`).
pub const SIN: Quantity = quantity("cogging_sin", "cogging sin", dim(1, ""));
/// The first harmonic's cosine coefficient (`A sin phi`).
pub const COS: Quantity = quantity("cogging_cos", "cogging cos", dim(1, ""));
/// The magnet pitch.
pub const PITCH: Quantity = quantity("cogging_pitch", "cogging pitch", dim(0, "m"));
/// The first harmonic's amplitude.
pub const AMPLITUDE: Quantity = quantity("cogging_amplitude", "cogging amplitude", dim(1, ""));

const COEFFICIENTS: [Quantity; 2] = [SIN, COS];

impl EffectLaw for Cogging {
    const SPEC: Spec = Spec {
        title: "Cogging",
        physics: "Cogging: the iron core is attracted to the permanent magnets, a force periodic in position with the magnet pitch, present even with zero current.",
        role: Role::Force,
        fields: &[
            field("pitch_m", "pitch", "m", 0.005, 0.06, false, "magnet pitch"),
            field("harmonics.0.amplitude", "A1", "V", 0.0, 0.3, false, "first-harmonic amplitude"),
        ],
        candidate: Some(Candidate {
            signature: "Cogging: the iron core is attracted to the magnets, a force periodic in position with the magnet pitch that acts even at zero current.",
            search: Search::Pitch { by_input: false },
            filtered: true,
            replaces: &[],
            parameter_count: 3,
            rank: 2,
            lookalikes: &[(
                EffectKind::Ripple,
                "Move slowly at constant velocity with two different loads or accelerations: cogging stays the same (it acts at zero current), ripple scales with the input.",
            )],
        }),
    };

    fn typical() -> Self {
        Cogging { pitch_m: 0.024, harmonics: vec![Harmonic { amplitude: 0.08, phase_rad: 0.0 }] }
    }

    fn validate(&self, field: &str) -> Result<()> {
        periodic::validate(field, self.pitch_m, &self.harmonics)
    }

    /// Two per harmonic, `A cos phi` and `A sin phi`.
    fn theta_len(&self) -> usize {
        (2 * self.harmonics.len()).min(MAX_THETA)
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        periodic::theta(&self.harmonics, theta);
    }

    /// A force on the carriage: its law is minus the sines and cosines.
    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        periodic::phi(self.pitch_m, s.x_m, -1.0, phi);
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        Cogging { pitch_m: self.pitch_m, harmonics: periodic::harmonics(theta) }
    }
}

impl Identified for Cogging {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        periodic::columns(r.x_m, self.pitch_m, self.harmonics.len(), None, cols);
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &COEFFICIENTS[..2 * self.harmonics.len().min(1)]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        vec![(Param(&PITCH), self.pitch_m)]
    }

    fn with_searched(&self, values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Cogging(Cogging { pitch_m: values[0], ..Cogging::typical() })
    }

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        (vec![(Param(&AMPLITUDE), theta[0].hypot(theta[1])), (Param(&PITCH), self.pitch_m)], Vec::new())
    }

    fn region(&self, params: &[(Param, f64)]) -> Option<String> {
        let p = value_of(params, &PITCH)?;
        Some(format!("periodic in position, {:.1} mm (cogging)", p * 1e3))
    }
}
