//! Open-loop input steps: the paper's presliding experiment (Fig. 2). The carriage is
//! at rest and the input is raised in small equal steps, each held; below break-away
//! every step gives a quick displacement that settles at about `u / sigma0` (the
//! bristles' spring), where a purely static friction model would give none (or creep).
//!
//! ```text
//! u(t) = 0                         for t < delay
//!        +k step, k = 1..n         then n levels up, each held `hold`
//!        0                         one hold back at zero
//!        -k step, k = 1..n         n levels down
//!        0                         until the end
//! ```
//!
//! The feedback is off: the measured position only goes to the record.

use serde::{Deserialize, Serialize};

use crate::error::{check_non_negative, check_positive, Error, Result};
use crate::sim::control::{wrong_kind, ControlOutput, Controller, ControllerConfig};
use crate::sim::sensor::Measurement;
use crate::sim::trajectory::RefSample;

/// The staircase of input levels.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepInput {
    /// Height of each step \[V\] (> 0).
    pub step_v: f64,
    /// Number of levels in each direction (1..=100).
    pub steps: u32,
    /// How long each level is held \[s\] (> 0).
    pub hold_s: f64,
    /// Rest at zero input before the first step \[s\] (>= 0).
    pub delay_s: f64,
}

impl Default for StepInput {
    /// Eight steps of 20 mV in each direction, up to 0.16 V (below the paper's measured
    /// break-away of 0.189 V), each held 0.8 s after a 0.2 s rest: 14.6 s in all. The
    /// paper's bristle damping makes each step settle with `sigma1 / sigma0 = 0.17 s`.
    fn default() -> Self {
        StepInput { step_v: 0.02, steps: 8, hold_s: 0.8, delay_s: 0.2 }
    }
}

impl StepInput {
    /// Checks the staircase.
    ///
    /// # Errors
    /// A non-positive step or hold, a negative delay, or 0 or more than 100 steps; the
    /// error names `<prefix><field>`.
    pub fn validate(&self, prefix: &str) -> Result<()> {
        check_positive(&format!("{prefix}step_v"), self.step_v)?;
        check_positive(&format!("{prefix}hold_s"), self.hold_s)?;
        check_non_negative(&format!("{prefix}delay_s"), self.delay_s)?;
        if !(1..=100).contains(&self.steps) {
            return Err(Error::invalid(
                format!("{prefix}steps"),
                format!("must be 1..=100, got {}", self.steps),
            ));
        }
        Ok(())
    }

    /// The input level at time `t_s` \[V\].
    pub fn level_v(&self, t_s: f64) -> f64 {
        let k = ((t_s - self.delay_s) / self.hold_s).floor();
        if k.is_nan() || k < 0.0 {
            return 0.0; // before the first step (or NaN time)
        }
        let (k, n) = (k as u64, u64::from(self.steps));
        let level = match k {
            k if k < n => (k + 1) as f64,
            k if k == n => 0.0,
            k if k <= 2 * n => -((k - n) as f64),
            _ => 0.0,
        };
        level * self.step_v
    }

    /// Time from the start to the end of the last level back at zero \[s\].
    pub fn duration_s(&self) -> f64 {
        self.delay_s + (2 * u64::from(self.steps) + 2) as f64 * self.hold_s
    }
}

const TERMS: &[&str] = &["u step [V]"];

/// The open-loop step controller.
#[derive(Debug, Clone)]
pub struct Steps {
    input: StepInput,
}

impl Steps {
    /// A controller playing `input`.
    pub fn new(input: StepInput) -> Self {
        Steps { input }
    }
}

impl Controller for Steps {
    fn name(&self) -> &'static str {
        "steps"
    }

    fn term_names(&self) -> &'static [&'static str] {
        TERMS
    }

    fn estimate_names(&self) -> &'static [&'static str] {
        &[]
    }

    fn update(&mut self, meas: &Measurement, _reference: &RefSample) -> ControlOutput {
        let u = self.input.level_v(meas.t_s);
        ControlOutput { u_v: u, terms: [u, 0.0, 0.0, 0.0] }
    }

    fn estimates(&self) -> &[f64] {
        &[]
    }

    fn retune(&mut self, config: &ControllerConfig) -> Result<()> {
        config.validate()?;
        match config {
            ControllerConfig::Steps(s) => {
                self.input = *s;
                Ok(())
            }
            other => Err(wrong_kind("steps", other)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn staircase_goes_up_back_to_zero_down_and_rests() {
        let s = StepInput { step_v: 0.01, steps: 3, hold_s: 1.0, delay_s: 0.5 };
        let at = |t: f64| s.level_v(t);
        let levels: Vec<f64> = (0..10).map(|i| (at(i as f64 + 0.25) * 100.0).round()).collect();
        assert_eq!(levels, [0.0, 1.0, 2.0, 3.0, 0.0, -1.0, -2.0, -3.0, 0.0, 0.0]);
        assert_eq!(at(-1.0), 0.0);
        assert_eq!(at(f64::NAN), 0.0);
        assert_eq!(s.duration_s(), 8.5);
        assert!(s.validate("c.").is_ok());
        let bad = StepInput { steps: 0, ..s };
        assert!(bad.validate("c.").is_err_and(|e| e.to_string().contains("c.steps")));
    }
}
