//! An input delay beyond the zero-order hold (communication, a slow current loop): the
//! force lags the command by `delay_s`. Not a force: the motor is given the command of
//! `delay_s` earlier, interpolated between samples.

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use crate::effects::law::*;
use crate::error::{check_non_negative, Error, Result};

/// Longest delay the simulator holds \[s\].
pub const MAX_DELAY_S: f64 = 1.0;

/// An input delay.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Delay {
    /// The delay \[s\].
    pub delay_s: f64,
}

/// The delay.
pub const DELAY: Quantity = quantity("delay", "input delay", dim(0, "s"));

impl Delay {
    /// The command `delay_s` before the newest one of `history` (newest last, one per
    /// sample of `sample_period_s`), linearly interpolated; the oldest held before it.
    pub fn delayed(&self, history: &VecDeque<f64>, sample_period_s: f64) -> f64 {
        let Some(&newest) = history.back() else { return 0.0 };
        let back = self.delay_s / sample_period_s;
        let whole = back.floor();
        let frac = back - whole;
        let at = |j: f64| {
            let j = j as usize;
            history.len().checked_sub(1 + j).map_or_else(|| history.front().copied().unwrap_or(newest), |i| history[i])
        };
        let a = at(whole);
        let b = at(whole + 1.0);
        a + frac * (b - a)
    }

    /// Samples of history the delay needs at `sample_period_s`.
    pub fn history_len(&self, sample_period_s: f64) -> usize {
        (self.delay_s / sample_period_s).floor() as usize + 2
    }
}

impl EffectLaw for Delay {
    const SPEC: Spec = Spec {
        title: "Input delay",
        physics: "Input delay: the force lags the command (current-loop or communication delay).",
        role: Role::Input,
        fields: &[field("delay_s", "delay", "s", 0.0, 0.02, false, "how late the motor follows the command")],
        candidate: Some(Candidate {
            signature: "Input delay: the force lags the command (current-loop or communication delay), so the residual correlates with the rate of change of the input.",
            search: Search::LinearGrid { lo: 0.0, hi: 0.02, n: 21 },
            filtered: false,
            replaces: &[],
            parameter_count: 1,
            rank: 9,
            lookalikes: &[],
        }),
    };

    fn typical() -> Self {
        // One control sample at 5 kHz, as a fieldbus or a drive's sample clock adds.
        Delay { delay_s: 2e-4 }
    }

    fn validate(&self, field: &str) -> Result<()> {
        check_non_negative(&format!("{field}.delay_s"), self.delay_s)?;
        if self.delay_s > MAX_DELAY_S {
            return Err(Error::invalid(
                format!("{field}.delay_s"),
                format!("{} s is beyond the {MAX_DELAY_S} s the simulator holds", self.delay_s),
            ));
        }
        Ok(())
    }

    /// None: a delay shifts the input instead of adding a force.
    fn theta_len(&self) -> usize {
        0
    }

    fn theta(&self, _mass: f64, _theta: &mut [f64]) {}

    fn phi(&self, _s: &Sample, _phi: &mut [f64]) {}

    fn with_theta(&self, _theta: &[f64], _mass: f64) -> Self {
        *self
    }

    fn initial_state(&self, sample_period_s: f64) -> EffectState {
        let keep = self.history_len(sample_period_s);
        EffectState::History { inputs: VecDeque::with_capacity(keep + 1), sample_period_s, keep }
    }

    fn begin_sample(&self, state: &mut EffectState, u_cmd_v: f64) {
        if let EffectState::History { inputs, keep, .. } = state {
            inputs.push_back(u_cmd_v);
            while inputs.len() > *keep {
                inputs.pop_front();
            }
        }
    }

    fn input(&self, state: &EffectState, u_cmd_v: f64) -> Option<f64> {
        match state {
            EffectState::History { inputs, sample_period_s, .. } if !inputs.is_empty() => {
                Some(self.delayed(inputs, *sample_period_s))
            }
            _ => Some(u_cmd_v),
        }
    }
}

impl Identified for Delay {
    fn columns(&self, _r: &Record<'_>, _cols: &mut Vec<Vec<f64>>) {}

    fn coefficients(&self) -> &'static [Quantity] {
        &[]
    }

    fn searched(&self) -> Vec<(Param, f64)> {
        vec![(Param(&DELAY), self.delay_s)]
    }

    fn with_searched(&self, values: &[f64]) -> crate::effects::Effect {
        crate::effects::Effect::Delay(Delay { delay_s: values[0] })
    }

    fn report(&self, _theta: &[f64], _base: &Base, _w: &dyn TimeWindow) -> (Vec<(Param, f64)>, Vec<Violation>) {
        (vec![(Param(&DELAY), self.delay_s)], Vec::new())
    }

    fn region(&self, _params: &[(Param, f64)]) -> Option<String> {
        Some("follows changes of the input with a lag".into())
    }

    fn input_delay_s(&self) -> Option<f64> {
        Some(self.delay_s)
    }
}
