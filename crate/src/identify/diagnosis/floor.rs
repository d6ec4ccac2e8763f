//! The noise floor of the force residual, measured from the data itself.
//!
//! The fits regress the input on the acceleration and velocity of the *filtered
//! measured* position. The encoder's quantisation and noise pass through the same
//! zero-phase low-pass and the same central differences, and reach the residual as
//! `m a_n + B v_n`: no model, however right, explains it. The floor is estimated in
//! three steps:
//!
//! 1. the white noise of the position samples is estimated from their fourth
//!    differences, with the part of the known input taken out
//!    ([`crate::identify::data::signals::NoiseSums`]): what the filter removes from the position is
//!    no estimate, since in closed loop the carriage really moves above the cut-off
//!    (the input jumps from sample to sample), and the regression filters that motion
//!    out of both sides alike;
//! 2. white noise of that size is carried through the identification's own filter
//!    and differences, and weighted with the fitted mass and viscous coefficient;
//! 3. the residual is compared with the floor on every held-out block, not only on
//!    the whole record: "explained down to the noise floor" needs most blocks within
//!    [`FLOOR_TOLERANCE`] of it.

use serde::Serialize;

use crate::identify::data::signals::{filtfilt, Signals};
use crate::math::Rng;

/// A held-out residual within this factor of the floor (in RMS) is "at the floor":
/// the floor is itself an estimate (the position noise is measured, the quantisation
/// error is only nearly white), and the held-out residual carries the small cost of
/// fitting on other blocks.
pub const FLOOR_TOLERANCE: f64 = 1.5;

/// The measured noise floor of a record.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NoiseFloor {
    /// The identification filter's cut-off the floor is measured at \[Hz\].
    pub cutoff_hz: f64,
    /// The encoder quantum found in the record \[m\], if it is quantised.
    pub quantum_m: Option<f64>,
    /// Estimated white position noise, quantisation included (RMS) \[m\].
    pub position_noise_m: f64,
    /// The force residual that noise alone leaves (RMS) \[V\].
    pub force_rms_v: f64,
    /// Share of the held-out blocks whose residual is within [`FLOOR_TOLERANCE`] of
    /// the floor.
    pub blocks_at_floor: f64,
    /// Held-out residual RMS over the floor.
    pub ratio: f64,
    /// The held-out residual beyond the noise, `sqrt(residual^2 - floor^2)` (0 when
    /// within it) \[V\]: the size of the force the model misses. The floor itself
    /// grows with the cut-off (the noise's acceleration, about `fc^2.5`) and with a
    /// record's position noise; this does not, so it compares records of one rig and
    /// cut-offs where "x the floor" cannot (`tests/noise_floor.rs` measures both).
    pub beyond_rms_v: f64,
}

impl NoiseFloor {
    /// True when the held-out residual is within the floor: the whole record's RMS
    /// within [`FLOOR_TOLERANCE`] of it and at least 80 % of the blocks too.
    pub fn reached(&self) -> bool {
        self.ratio <= FLOOR_TOLERANCE && self.blocks_at_floor >= 0.8
    }
}

/// Seed of the white noise the floor is estimated with (any value does; fixed so a
/// record always gets the same floor).
const FLOOR_SEED: u64 = 0x5eed_f100;

/// The noise floor of `s` for a model of mass `mass_v_s2_per_m` and viscous
/// coefficient `viscous_v_s_per_m`, compared with its held-out residual
/// (`heldout_rms_v`, and per block `heldout_block_ms`).
pub fn noise_floor(
    s: &Signals,
    mass_v_s2_per_m: f64,
    viscous_v_s_per_m: f64,
    heldout_rms_v: f64,
    heldout_block_ms: &[f64],
) -> NoiseFloor {
    let n = s.len();
    let mut rng = Rng::new(FLOOR_SEED);
    let w: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
    let wf = filtfilt(&w, s.cutoff_hz, s.dt_s);
    // Away from the edges, where the filter is in its steady state.
    let edge = ((3.0 / (s.cutoff_hz * s.dt_s)).ceil() as usize).max(2);
    let (lo, hi) = (edge.min(n / 2), n.saturating_sub(edge).max(n / 2));
    let sigma = s.noise_sums.position_noise_m(mass_v_s2_per_m);
    let inv2 = 0.5 / s.dt_s;
    let mut ss = 0.0;
    let mut m = 0usize;
    for k in (lo + 2)..hi.saturating_sub(2) {
        let v = |j: usize| (wf[j + 1] - wf[j - 1]) * inv2;
        let a = (v(k + 1) - v(k - 1)) * inv2;
        let f = mass_v_s2_per_m * a + viscous_v_s_per_m * v(k);
        ss += f * f;
        m += 1;
    }
    let force_rms_v = sigma * (ss / m.max(1) as f64).sqrt();
    let floor_ms = (FLOOR_TOLERANCE * force_rms_v).powi(2);
    let at = heldout_block_ms.iter().filter(|b| **b <= floor_ms).count();
    NoiseFloor {
        cutoff_hz: s.cutoff_hz,
        quantum_m: s.quantum_m,
        position_noise_m: sigma,
        force_rms_v,
        blocks_at_floor: at as f64 / heldout_block_ms.len().max(1) as f64,
        ratio: if force_rms_v > 0.0 { heldout_rms_v / force_rms_v } else { f64::MAX },
        beyond_rms_v: (heldout_rms_v.powi(2) - force_rms_v.powi(2)).max(0.0).sqrt(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identify::data::signals::prepare;

    /// White position noise of a known size on a slow sine: the floor's position noise
    /// comes back, and its force floor scales with the mass.
    #[test]
    fn white_position_noise_of_known_size_is_measured_back() {
        let dt = 2e-4;
        let n = 50_000;
        let mut rng = Rng::new(9);
        let sigma = 0.3e-6;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let x: Vec<f64> =
            t.iter().map(|t| 0.02 * (std::f64::consts::TAU * 0.5 * t).sin() + sigma * rng.normal()).collect();
        let u = vec![0.0; n];
        let s = prepare(&t, &u, &x, 50.0).expect("prepares");
        let f1 = noise_floor(&s, 0.2, 0.0, 0.0, &[]);
        let f2 = noise_floor(&s, 0.4, 0.0, 0.0, &[]);
        assert!((f1.position_noise_m - sigma).abs() < 0.03 * sigma, "{f1:?}");
        assert!((f2.force_rms_v / f1.force_rms_v - 2.0).abs() < 1e-9);
        assert!(s.quantum_m.is_none());
    }
}
