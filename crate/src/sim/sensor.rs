//! The position sensor and velocity estimate the controller sees.
//!
//! Position is sampled at `sample_rate_hz`, corrupted by additive Gaussian noise and
//! quantised to the sensor resolution (0.5 um linear encoder, 20 nm laser
//! interferometer). Velocity is the backward difference of successive measurements,
//! optionally averaged over the last N differences, `v_k = (x_k - x_{k-N})/(N Ts)`, as
//! on the paper's rig (no other filter).

use serde::{Deserialize, Serialize};

use crate::error::{check_non_negative, check_positive, Error, Result};
use crate::math::Rng;

/// Resolution of the paper's linear encoder \[m\].
pub const ENCODER_RESOLUTION_M: f64 = 0.5e-6;
/// Resolution of the paper's laser interferometer \[m\].
pub const LASER_RESOLUTION_M: f64 = 20e-9;
/// Longest velocity-averaging window accepted \[samples\].
pub const MAX_VELOCITY_AVERAGE: usize = 1000;

/// Sensor settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SensorConfig {
    /// Sampling (and control) rate \[Hz\]; the paper uses 5 kHz.
    pub sample_rate_hz: f64,
    /// Quantisation step \[m\]; 0: no quantisation.
    pub resolution_m: f64,
    /// Standard deviation of additive position noise before quantisation \[m\].
    pub noise_std_m: f64,
    /// Seed of the noise generator.
    pub noise_seed: u64,
    /// Number of backward differences averaged for velocity (1: raw difference).
    pub velocity_average: usize,
    /// How the controllers form the error rate from the velocity estimate.
    #[serde(default)]
    pub error_rate: ErrorRate,
}

impl Default for SensorConfig {
    fn default() -> Self {
        SensorConfig::encoder()
    }
}

impl SensorConfig {
    /// The paper's 0.5 um linear encoder at 5 kHz, raw backward difference.
    pub fn encoder() -> Self {
        SensorConfig {
            sample_rate_hz: 5000.0,
            resolution_m: ENCODER_RESOLUTION_M,
            noise_std_m: 0.0,
            noise_seed: 1,
            velocity_average: 1,
            error_rate: ErrorRate::ErrorDifference,
        }
    }

    /// The paper's 20 nm laser interferometer at 5 kHz, raw backward difference.
    pub fn laser() -> Self {
        SensorConfig { resolution_m: LASER_RESOLUTION_M, ..SensorConfig::encoder() }
    }

    /// Sample period \[s\].
    pub fn sample_period_s(&self) -> f64 {
        1.0 / self.sample_rate_hz
    }

    /// Checks every value.
    ///
    /// # Errors
    /// A non-positive or non-finite sample rate, a negative resolution or noise, or a
    /// velocity average outside `1..=MAX_VELOCITY_AVERAGE`.
    pub fn validate(&self) -> Result<()> {
        check_positive("sensor.sample_rate_hz", self.sample_rate_hz)?;
        check_non_negative("sensor.resolution_m", self.resolution_m)?;
        check_non_negative("sensor.noise_std_m", self.noise_std_m)?;
        if !(1..=MAX_VELOCITY_AVERAGE).contains(&self.velocity_average) {
            return Err(Error::invalid(
                "sensor.velocity_average",
                format!("must be between 1 and {MAX_VELOCITY_AVERAGE}, got {}", self.velocity_average),
            ));
        }
        Ok(())
    }
}

/// What the controller receives at one sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measurement {
    /// Sample time \[s\].
    pub t_s: f64,
    /// Measured position \[m\].
    pub x_m: f64,
    /// Estimated velocity [m/s].
    pub v_mps: f64,
    /// Tracking-error rate `e'` the controller uses [m/s], filled in by the loop from
    /// the reference (see [`ErrorRate`]).
    pub e_rate_mps: f64,
}

/// How the controllers obtain the tracking-error rate `e'` from the sensor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ErrorRate {
    /// `e' = v_meas - (yd(t) - yd(t - N Ts))/(N Ts)`: the backward difference of the
    /// error itself, so the reference goes through the same N-point difference as the
    /// position. The half-window lag of the difference then cancels for the
    /// reference-following part.
    #[default]
    ErrorDifference,
    /// `e' = v_meas - yd'(t)`: the lagged velocity estimate against the exact
    /// reference velocity. During an acceleration `a` the lag of `N Ts/2` holds the
    /// loop at an error of about `a N Ts / (2 k1)` (11 um at 45 m/s^2, 5 kHz,
    /// k1 = 400): a lesson in what half a sample costs.
    VelocityMinusReference,
}

impl ErrorRate {
    /// Velocity of the reference as seen by this error-rate rule [m/s], given the
    /// reference position now and `window` samples ago, and its exact velocity.
    #[inline]
    pub fn reference_rate(self, yd_now_m: f64, yd_then_m: f64, vd_mps: f64, window_s: f64) -> f64 {
        match self {
            ErrorRate::ErrorDifference => (yd_now_m - yd_then_m) / window_s,
            ErrorRate::VelocityMinusReference => vd_mps,
        }
    }
}

/// A sensor in operation: keeps the history needed by the velocity estimate.
#[derive(Debug, Clone)]
pub struct Sensor {
    cfg: SensorConfig,
    rng: Rng,
    history: Vec<f64>,
    head: usize,
}

impl Sensor {
    /// A sensor whose history starts at the measurement of `x0_m` (velocity 0).
    ///
    /// # Errors
    /// When the configuration is invalid.
    pub fn new(cfg: SensorConfig, x0_m: f64) -> Result<Self> {
        cfg.validate()?;
        let mut s = Sensor { cfg, rng: Rng::new(cfg.noise_seed), history: Vec::new(), head: 0 };
        let x0 = s.read_position(x0_m);
        s.history = vec![x0; cfg.velocity_average + 1];
        Ok(s)
    }

    /// The configuration.
    pub fn config(&self) -> &SensorConfig {
        &self.cfg
    }

    fn read_position(&mut self, x_true_m: f64) -> f64 {
        let noisy = if self.cfg.noise_std_m > 0.0 {
            x_true_m + self.cfg.noise_std_m * self.rng.normal()
        } else {
            x_true_m
        };
        quantise(noisy, self.cfg.resolution_m)
    }

    /// Samples the true position `x_true_m` at time `t_s`.
    pub fn measure(&mut self, t_s: f64, x_true_m: f64) -> Measurement {
        let x = self.read_position(x_true_m);
        let n = self.history.len();
        self.head = (self.head + 1) % n;
        self.history[self.head] = x;
        // The oldest entry is the one after head: x_{k-N}.
        let oldest = self.history[(self.head + 1) % n];
        let window = (n - 1) as f64;
        let v = (x - oldest) * self.cfg.sample_rate_hz / window;
        Measurement { t_s, x_m: x, v_mps: v, e_rate_mps: 0.0 }
    }
}

/// Rounds `x_m` to the nearest multiple of `resolution_m` (no change for 0).
#[inline]
pub fn quantise(x_m: f64, resolution_m: f64) -> f64 {
    if resolution_m > 0.0 {
        (x_m / resolution_m).round() * resolution_m
    } else {
        x_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantisation_rounds_to_counts() {
        assert_eq!(quantise(1.26e-6, 0.5e-6), 1.5e-6);
        assert_eq!(quantise(-0.74e-6, 0.5e-6), -0.5e-6);
        assert_eq!(quantise(0.123, 0.0), 0.123);
    }

    #[test]
    fn averaged_velocity_of_a_ramp_is_exact() {
        for n in [1, 4] {
            let cfg = SensorConfig { resolution_m: 0.0, velocity_average: n, ..SensorConfig::encoder() };
            let mut s = Sensor::new(cfg, 0.0).expect("valid");
            let ts = cfg.sample_period_s();
            let mut last = Measurement::default();
            for k in 1..20 {
                last = s.measure(k as f64 * ts, 0.01 * k as f64 * ts);
            }
            assert!((last.v_mps - 0.01).abs() < 1e-12, "n = {n}: {}", last.v_mps);
        }
    }

    #[test]
    fn noise_has_its_standard_deviation_and_seed() {
        let cfg = SensorConfig { resolution_m: 0.0, noise_std_m: 2e-7, ..SensorConfig::encoder() };
        let mut s = Sensor::new(cfg, 0.01).expect("valid");
        let xs: Vec<f64> = (0..100_000).map(|k| s.measure(k as f64, 0.01).x_m - 0.01).collect();
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let std = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64).sqrt();
        assert!(mean.abs() < 3e-9 && (std - 2e-7).abs() < 4e-9, "mean {mean:e}, std {std:e}");
        let mut again = Sensor::new(cfg, 0.01).expect("valid");
        assert_eq!(again.measure(0.0, 0.01).x_m - 0.01, xs[0], "the same seed, the same noise");
    }

    #[test]
    fn quantised_velocity_comes_in_steps_of_resolution_over_window() {
        // A ramp at 1.3 mm/s through the 0.5 um encoder at 5 kHz: each estimate is a
        // whole number of velocity quanta q/(N Ts) (2.5 mm/s for N = 1, 0.625 for N = 4),
        // their mean is the true speed, and averaging N differences divides the
        // quantum, hence the error bound, by N.
        let speed = 1.3e-3;
        for n in [1usize, 4] {
            let cfg = SensorConfig { velocity_average: n, ..SensorConfig::encoder() };
            let mut s = Sensor::new(cfg, 0.0).expect("valid");
            let ts = cfg.sample_period_s();
            let quantum = cfg.resolution_m / (n as f64 * ts);
            let vs: Vec<f64> =
                (1..=20_000).map(|k| s.measure(k as f64 * ts, speed * k as f64 * ts).v_mps).collect();
            for v in &vs[n..] {
                let steps = v / quantum;
                assert!((steps - steps.round()).abs() < 1e-6, "N = {n}: {v} is not a multiple of {quantum}");
                assert!(
                    (v - speed).abs() <= quantum + 1e-12,
                    "N = {n}: error {} above one quantum",
                    v - speed
                );
            }
            let mean = vs[n..].iter().sum::<f64>() / (vs.len() - n) as f64;
            assert!((mean - speed).abs() < 1e-3 * speed, "N = {n}: mean {mean}");
        }
    }

    #[test]
    fn bad_sample_rate_is_named() {
        for rate in [0.0, -5.0, f64::NAN] {
            let cfg = SensorConfig { sample_rate_hz: rate, ..SensorConfig::encoder() };
            let err = Sensor::new(cfg, 0.0).expect_err("invalid rate");
            assert!(err.to_string().contains("sensor.sample_rate_hz"), "{err}");
        }
    }
}
