//! Signals for identification: the measured position and input through the same
//! zero-phase low-pass (forward-backward second-order Butterworth), velocity and
//! acceleration as central differences of the filtered position.
//!
//! Filtering `u` with the same filter as `x` keeps the regression consistent: every
//! linear term of `u = m a + B v + ...` passes through the same filter on both sides.
//! The filter edges are trimmed.

use crate::error::{Error, Result};
use crate::math::{cos, sin};

/// Filtered signals on a uniform grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Signals {
    /// Time [s].
    pub t_s: Vec<f64>,
    /// Filtered input [V].
    pub u_v: Vec<f64>,
    /// Input as measured [V] (for regressors that multiply it, filtered afterwards).
    pub u_raw_v: Vec<f64>,
    /// Filtered position [m].
    pub x_m: Vec<f64>,
    /// Velocity [m/s].
    pub v_mps: Vec<f64>,
    /// Acceleration [m/s^2].
    pub a_mps2: Vec<f64>,

    /// `Sf(v)`, the smooth sign of the velocity.
    pub sign: Vec<f64>,
    /// `Sf(v)` through the identification filter: the base model's Coulomb column.
    pub coulomb: Vec<f64>,
    /// Samples the fits use: moving faster than [`super::model::REST_SPEED_MPS`].
    pub moving: Vec<bool>,
    /// Sample period [s].
    pub dt_s: f64,
    /// Filter cut-off [Hz].
    pub cutoff_hz: f64,
}

impl Signals {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// A regressor column through the same zero-phase filter as the data, so a
    /// nonlinear term computed from the filtered signals matches the filtered input.
    pub fn filter(&self, col: &[f64]) -> Vec<f64> {
        filtfilt(col, self.cutoff_hz, self.dt_s)
    }

    /// [`Signals::filter`] in place on several columns at once.
    pub fn filter_in_place(&self, cols: &mut [&mut [f64]]) {
        filtfilt_many(cols, self.cutoff_hz, self.dt_s);
    }

    /// Travelled range `max x - min x` [m].
    pub fn range_m(&self) -> f64 {
        let (lo, hi) = self.x_m.iter().fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
        (hi - lo).max(0.0)
    }
}

/// A biquad section (direct form II transposed).
#[derive(Debug, Clone, Copy)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// Second-order Butterworth low-pass at `fc` for sample period `dt` (bilinear).
    fn butterworth(fc_hz: f64, dt_s: f64) -> Self {
        let k = (std::f64::consts::PI * fc_hz * dt_s).tan();
        let q = std::f64::consts::FRAC_1_SQRT_2;
        let norm = 1.0 / (1.0 + k / q + k * k);
        let b0 = k * k * norm;
        Biquad { b: [b0, 2.0 * b0, b0], a: [2.0 * (k * k - 1.0) * norm, (1.0 - k / q + k * k) * norm] }
    }

    /// Runs the section over `L` equally long columns at once, forward or backward in
    /// time. Each column sees exactly the arithmetic of a pass on its own; running
    /// several side by side only hides the latency of the recursion.
    fn run_lanes<const L: usize>(&self, cols: &mut [&mut [f64]; L], backward: bool) {
        let n = cols[0].len();
        if n == 0 || cols.iter().any(|c| c.len() != n) {
            return;
        }
        let first = if backward { n - 1 } else { 0 };
        // Start in steady state at the first value, so the edge does not ring.
        let mut s1 = [0.0; L];
        let mut s2 = [0.0; L];
        for l in 0..L {
            let x0 = cols[l][first];
            s1[l] = x0 * (1.0 - self.b[0]);
            s2[l] = x0 * (self.b[2] - self.a[1]);
        }
        let mut step = |k: usize| {
            for l in 0..L {
                let inp = cols[l][k];
                let out = self.b[0] * inp + s1[l];
                s1[l] = self.b[1] * inp - self.a[0] * out + s2[l];
                s2[l] = self.b[2] * inp - self.a[1] * out;
                cols[l][k] = out;
            }
        };
        if backward {
            (0..n).rev().for_each(&mut step);
        } else {
            (0..n).for_each(&mut step);
        }
    }

    /// Forward, then backward, over `L` columns at once.
    fn filtfilt_lanes<const L: usize>(&self, mut cols: [&mut [f64]; L]) {
        self.run_lanes(&mut cols, false);
        self.run_lanes(&mut cols, true);
    }
}

/// Zero-phase low-pass: the biquad forward, then backward.
pub fn filtfilt(x: &[f64], fc_hz: f64, dt_s: f64) -> Vec<f64> {
    let mut y = x.to_vec();
    filtfilt_many(&mut [y.as_mut_slice()], fc_hz, dt_s);
    y
}

/// [`filtfilt`] in place on several columns of equal length, four at a time (the
/// same values as one by one, faster).
pub fn filtfilt_many(cols: &mut [&mut [f64]], fc_hz: f64, dt_s: f64) {
    let f = Biquad::butterworth(fc_hz, dt_s);
    for chunk in cols.chunks_mut(4) {
        match chunk {
            [a, b, c, d] => f.filtfilt_lanes([&mut **a, &mut **b, &mut **c, &mut **d]),
            [a, b, c] => f.filtfilt_lanes([&mut **a, &mut **b, &mut **c]),
            [a, b] => f.filtfilt_lanes([&mut **a, &mut **b]),
            [a] => f.filtfilt_lanes([&mut **a]),
            _ => {}
        }
    }
}

/// Filters and differentiates a measurement.
///
/// # Errors
/// When the cut-off is not below the Nyquist frequency or too few samples remain after
/// trimming the filter edges.
pub fn prepare(t_s: &[f64], u_v: &[f64], x_m: &[f64], cutoff_hz: f64) -> Result<Signals> {
    let n = t_s.len().min(u_v.len()).min(x_m.len());
    if n < 3 {
        return Err(Error::invalid("measurement", "fewer than 3 samples"));
    }
    let dt = (t_s[n - 1] - t_s[0]) / (n - 1) as f64;
    if !(cutoff_hz > 0.0 && cutoff_hz < 0.45 / dt) {
        return Err(Error::invalid(
            "identify.cutoff_hz",
            format!("{cutoff_hz} Hz must be between 0 and 0.45 of the sample rate ({:.0} Hz)", 1.0 / dt),
        ));
    }
    let xf = filtfilt(&x_m[..n], cutoff_hz, dt);
    let uf = filtfilt(&u_v[..n], cutoff_hz, dt);
    // Trim the edges where the filter's start-up still shows: about 3 time constants.
    let trim = ((3.0 / (cutoff_hz * dt)).ceil() as usize).max(2);
    if n <= 2 * trim + 10 {
        return Err(Error::invalid(
            "measurement",
            format!("{n} samples are too few for a {cutoff_hz} Hz filter"),
        ));
    }
    let (lo, hi) = (trim, n - trim);
    let mut s = Signals {
        t_s: t_s[lo..hi].to_vec(),
        u_v: uf[lo..hi].to_vec(),
        u_raw_v: u_v[lo..hi].to_vec(),
        x_m: xf[lo..hi].to_vec(),
        v_mps: Vec::with_capacity(hi - lo),
        a_mps2: Vec::with_capacity(hi - lo),
        sign: Vec::new(),
        coulomb: Vec::new(),
        moving: Vec::new(),
        dt_s: dt,
        cutoff_hz,
    };
    let inv2 = 0.5 / dt;
    let vel: Vec<f64> = (lo - 1..hi + 1).map(|k| (xf[k + 1] - xf[k - 1]) * inv2).collect();
    for k in 1..vel.len() - 1 {
        s.v_mps.push(vel[k]);
        s.a_mps2.push((vel[k + 1] - vel[k - 1]) * inv2);
    }
    s.sign = s.v_mps.iter().map(|v| crate::math::tanh(v / super::model::SIGN_EPS_MPS)).collect();
    s.coulomb = s.filter(&s.sign);
    let slow: Vec<bool> = s.v_mps.iter().map(|v| v.abs() < super::model::REST_SPEED_MPS).collect();
    // The filter spreads what happens at rest (stiction, chatter) over about three of
    // its time constants: keep that far away from rest too.
    let reach = (DILATE_TIME_CONSTANTS / (std::f64::consts::TAU * cutoff_hz * dt)).ceil() as usize;
    s.moving = dilate_false(&slow, reach);
    Ok(s)
}

/// How many filter time constants around a slow sample are left out of the fits.
pub const DILATE_TIME_CONSTANTS: f64 = 4.0;

/// `true` where no `slow` sample lies within `reach` samples.
fn dilate_false(slow: &[bool], reach: usize) -> Vec<bool> {
    let n = slow.len();
    let mut last_slow: Option<usize> = None;
    let mut keep = vec![true; n];
    for k in 0..n {
        if slow[k] {
            last_slow = Some(k);
        }
        if last_slow.is_some_and(|j| k - j <= reach) {
            keep[k] = false;
        }
    }
    last_slow = None;
    for k in (0..n).rev() {
        if slow[k] {
            last_slow = Some(k);
        }
        if last_slow.is_some_and(|j| j - k <= reach) {
            keep[k] = false;
        }
    }
    keep
}

/// `sin` and `cos` of `2 pi x / pitch` for every position.
pub fn phase_pair(x_m: &[f64], pitch_m: f64) -> (Vec<f64>, Vec<f64>) {
    let w = std::f64::consts::TAU / pitch_m;
    x_m.iter().map(|x| (sin(w * x), cos(w * x))).unzip()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_of_a_sine_are_right() {
        let dt = 2e-4;
        let n = 20_000;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let w = std::f64::consts::TAU * 2.0;
        let x: Vec<f64> = t.iter().map(|t| 0.05 * (w * t).sin()).collect();
        let u = vec![0.0; n];
        let s = prepare(&t, &u, &x, 100.0).expect("prepares");
        for k in (0..s.len()).step_by(997) {
            let tk = s.t_s[k];
            let v = 0.05 * w * (w * tk).cos();
            let a = -0.05 * w * w * (w * tk).sin();
            assert!((s.v_mps[k] - v).abs() < 1e-3 * 0.05 * w, "v at {tk}: {} vs {v}", s.v_mps[k]);
            assert!((s.a_mps2[k] - a).abs() < 2e-3 * 0.05 * w * w, "a at {tk}: {} vs {a}", s.a_mps2[k]);
        }
    }
}
