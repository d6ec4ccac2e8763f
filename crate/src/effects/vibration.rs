//! Carriage vibration with the amplifier on: a sinusoidal force from current noise.
//! At rest the LuGre bristles carry it as a damped spring, so the carriage moves by
//! `amplitude / |sigma0 - m w^2 + j sigma1(0) w|` (`w = 2 pi f`): `amplitude / sigma0`
//! only well below `sigma0 / sigma1(0)` (0.95 Hz on the paper's rig, whose bristle
//! damping is heavy). The typical 0.15 V at 20 Hz gives the paper's "about 1 um at zero
//! input" on the paper's rig.

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::error::{check_finite, check_positive, Result};
use crate::math::sin;

/// Carriage vibration: `F = amplitude sin(2 pi f t)` on the carriage.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Vibration {
    /// Force amplitude \[V\].
    pub amplitude_v: f64,
    /// Frequency \[Hz\].
    pub freq_hz: f64,
}

/// The vibration's force amplitude.
pub const AMPLITUDE: Quantity = quantity("vibration_amplitude", "vibration amplitude", dim(1, ""));

impl EffectLaw for Vibration {
    const SPEC: Spec = Spec {
        title: "Carriage vibration",
        physics: "Carriage vibration: with the amplifier on, current noise shakes the carriage by about a micrometre even at zero input.",
        role: Role::Force,
        fields: &[
            field("amplitude_v", "A", "V", 0.0, 0.5, false, "force amplitude of amplifier noise"),
            field("freq_hz", "f", "Hz", 1.0, 500.0, true, "frequency"),
        ],
        candidate: None,
    };

    fn typical() -> Self {
        Vibration { amplitude_v: 0.15, freq_hz: 20.0 }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_finite(&format!("{field}.amplitude_v"), self.amplitude_v)?;
        check_positive(&format!("{field}.freq_hz"), self.freq_hz).map(|_| ())
    }

    fn theta_len(&self) -> usize {
        1
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.amplitude_v;
    }

    /// A force on the carriage: its law is minus it.
    #[inline]
    fn phi(&self, s: &Sample, phi: &mut [f64]) {
        phi[0] = -sin(std::f64::consts::TAU * self.freq_hz * s.t_s);
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        Vibration { amplitude_v: theta[0], ..*self }
    }
}

impl Identified for Vibration {
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
        phi_columns(self, r, cols);
    }

    fn coefficients(&self) -> &'static [Quantity] {
        &[AMPLITUDE]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        Vec::new()
    }

    fn with_searched(&self, _values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Vibration(*self)
    }

    fn report(&self, theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        (vec![(Param(&AMPLITUDE), theta[0])], Vec::new())
    }

    fn region(&self, _params: &[(Param, f64)]) -> Option<String> {
        None
    }
}
