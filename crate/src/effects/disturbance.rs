//! External disturbance forces: steps, sines and band-limited noise.

use serde::{Deserialize, Serialize};

use crate::error::{check_finite, check_non_negative, check_positive, Result};
use crate::math::{exp, sin, Rng};

/// An external disturbance force on the carriage, positive along +x \[V\].
/// The parts add up; set an amplitude to zero to leave a part out.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Disturbance {
    /// Time of the step \[s\].
    pub step_time_s: f64,
    /// Step height \[V\] (0: no step).
    pub step_v: f64,
    /// Sine amplitude \[V\] (0: no sine).
    pub sine_v: f64,
    /// Sine frequency \[Hz\].
    pub sine_freq_hz: f64,
    /// Standard deviation of the band-limited noise \[V\] (0: no noise).
    pub noise_std_v: f64,
    /// Bandwidth of the noise (first-order low-pass of white noise) \[Hz\].
    pub noise_bandwidth_hz: f64,
    /// Seed of the noise generator.
    pub noise_seed: u64,
}

impl Default for Disturbance {
    fn default() -> Self {
        Disturbance {
            step_time_s: 0.5,
            step_v: 0.2,
            sine_v: 0.0,
            sine_freq_hz: 10.0,
            noise_std_v: 0.0,
            noise_bandwidth_hz: 100.0,
            noise_seed: 1,
        }
    }
}

impl Disturbance {
    /// Checks every parameter.
    ///
    /// # Errors
    /// When a value is not finite or a frequency is not positive; names `field.<name>`.
    pub fn validate(&self, field: &str) -> Result<()> {
        let f = |p: &str| format!("{field}.{p}");
        check_non_negative(&f("step_time_s"), self.step_time_s)?;
        check_finite(&f("step_v"), self.step_v)?;
        check_finite(&f("sine_v"), self.sine_v)?;
        check_positive(&f("sine_freq_hz"), self.sine_freq_hz)?;
        check_non_negative(&f("noise_std_v"), self.noise_std_v)?;
        check_positive(&f("noise_bandwidth_hz"), self.noise_bandwidth_hz)?;
        Ok(())
    }

    /// The step and sine parts at time `t` \[V\].
    #[inline]
    pub fn deterministic_v(&self, t_s: f64) -> f64 {
        let step = if t_s >= self.step_time_s { self.step_v } else { 0.0 };
        let sine = if self.sine_v != 0.0 {
            self.sine_v * sin(std::f64::consts::TAU * self.sine_freq_hz * t_s)
        } else {
            0.0
        };
        step + sine
    }
}

/// Band-limited noise generator: white Gaussian noise through a first-order low-pass,
/// updated once per control sample and held in between. Its output has standard
/// deviation `noise_std_v` in steady state.
#[derive(Debug, Clone)]
pub struct NoiseSource {
    rng: Rng,
    alpha: f64,
    gain: f64,
    value: f64,
}

impl NoiseSource {
    /// A generator for `d` at sample period `ts_s`.
    pub fn new(d: &Disturbance, ts_s: f64) -> Self {
        let alpha = exp(-std::f64::consts::TAU * d.noise_bandwidth_hz * ts_s);
        // Var of y = a y + g w is g^2/(1-a^2): scale so it equals std^2.
        let gain = d.noise_std_v * (1.0 - alpha * alpha).sqrt();
        let mut rng = Rng::new(d.noise_seed);
        let value = d.noise_std_v * rng.normal();
        NoiseSource { rng, alpha, gain, value }
    }

    /// Advances by one sample and returns the new value \[V\].
    pub fn sample(&mut self) -> f64 {
        if self.gain == 0.0 {
            self.value = 0.0;
            return 0.0;
        }
        self.value = self.alpha * self.value + self.gain * self.rng.normal();
        self.value
    }
}

/// The disturbance's step height.
pub const STEP: crate::effects::Quantity = crate::effects::quantity("disturbance_step", "disturbance step", crate::effects::dim(1, ""));
/// The disturbance's sine amplitude.
pub const SINE: crate::effects::Quantity = crate::effects::quantity("disturbance_sine", "disturbance sine", crate::effects::dim(1, ""));

impl crate::effects::EffectLaw for Disturbance {
    const SPEC: crate::effects::Spec = crate::effects::Spec {
        title: "External disturbance",
        physics: "External disturbance force: steps, vibration, or noise from the environment.",
        role: crate::effects::Role::Force,
        fields: &[
            crate::effects::field("step_time_s", "t step", "s", 0.0, 10.0, false, "time of the step"),
            crate::effects::field("step_v", "step", "V", -1.0, 1.0, false, "step height"),
            crate::effects::field("sine_v", "sine", "V", 0.0, 1.0, false, "sine amplitude"),
            crate::effects::field("sine_freq_hz", "f sine", "Hz", 0.1, 500.0, true, "sine frequency"),
            crate::effects::field("noise_std_v", "σ noise", "V", 0.0, 0.5, false, "band-limited noise"),
            crate::effects::field("noise_bandwidth_hz", "f noise", "Hz", 1.0, 2500.0, true, "noise bandwidth"),
        ],
        candidate: None,
    };

    fn typical() -> Self {
        Disturbance::default()
    }

    fn validate(&self, field: &str) -> Result<()> {
        Disturbance::validate(self, field)
    }

    fn theta_len(&self) -> usize {
        2
    }

    fn theta(&self, _mass: f64, theta: &mut [f64]) {
        theta[0] = self.step_v;
        theta[1] = self.sine_v;
    }

    /// A force along +x on the carriage: its law is minus the step and the sine.
    #[inline]
    fn phi(&self, s: &crate::effects::Sample, phi: &mut [f64]) {
        phi[0] = if s.t_s >= self.step_time_s { -1.0 } else { 0.0 };
        phi[1] = -sin(std::f64::consts::TAU * self.sine_freq_hz * s.t_s);
    }

    fn with_theta(&self, theta: &[f64], _mass: f64) -> Self {
        Disturbance { step_v: theta[0], sine_v: theta[1], ..*self }
    }

    fn initial_state(&self, sample_period_s: f64) -> crate::effects::EffectState {
        if self.noise_std_v > 0.0 {
            crate::effects::EffectState::Noise { source: NoiseSource::new(self, sample_period_s), value_v: 0.0 }
        } else {
            crate::effects::EffectState::None
        }
    }

    fn begin_sample(&self, state: &mut crate::effects::EffectState, _u_cmd_v: f64) {
        if let crate::effects::EffectState::Noise { source, value_v } = state {
            *value_v = source.sample();
        }
    }

    /// The step and the sine, and the noise value held over this control sample.
    #[inline]
    fn step(&self, state: &mut crate::effects::EffectState, inp: &crate::effects::ForceInput, theta: &[f64]) -> f64 {
        let noise = match state {
            crate::effects::EffectState::Noise { value_v, .. } => *value_v,
            _ => 0.0,
        };
        crate::effects::law_value(self, &inp.sample(), theta) - noise
    }
}

impl crate::effects::Identified for Disturbance {
    fn columns(&self, r: &crate::effects::Record<'_>, cols: &mut Vec<Vec<f64>>) {
        crate::effects::phi_columns(self, r, cols);
    }

    fn coefficients(&self) -> &'static [crate::effects::Quantity] {
        &[STEP, SINE]
    }

    fn searched(&self) -> Vec<(crate::effects::Param, f64)> {
        Vec::new()
    }

    fn with_searched(&self, _values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Disturbance(*self)
    }

    fn report(
        &self,
        theta: &[f64],
        _base: &crate::effects::Base,
        _w: &dyn crate::effects::TimeWindow,
    ) -> (Vec<(crate::effects::Param, f64)>, Vec<crate::effects::Violation>) {
        (vec![(crate::effects::Param(&STEP), theta[0]), (crate::effects::Param(&SINE), theta[1])], Vec::new())
    }

    fn region(&self, _params: &[(crate::effects::Param, f64)]) -> Option<String> {
        None
    }
}
