//! Signals for identification: the measured position and input through the same
//! zero-phase low-pass (forward-backward second-order Butterworth), velocity and
//! acceleration as central differences of the filtered position.
//!
//! Filtering `u` with the same filter as `x` keeps the regression consistent: every
//! linear term of `u = m a + B v + ...` passes through the same filter on both sides.
//! The filter edges are trimmed.

use crate::error::{Error, Result};

/// Samples slower than this are left out of every fit [m/s]: at rest the friction
/// force is whatever holds the stage (stiction), which no static model predicts, and
/// the encoder's chatter there is pure artefact. Reported residuals still cover them.
pub const REST_SPEED_MPS: f64 = 1e-3;

/// Filtered signals on a uniform grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Signals {
    /// Time \[s\].
    pub t_s: Vec<f64>,
    /// Filtered input \[V\].
    pub u_v: Vec<f64>,
    /// Input as measured \[V\] (for regressors that multiply it, filtered afterwards).
    pub u_raw_v: Vec<f64>,
    /// Filtered position \[m\].
    pub x_m: Vec<f64>,
    /// Velocity [m/s].
    pub v_mps: Vec<f64>,
    /// Acceleration [m/s^2].
    pub a_mps2: Vec<f64>,
    /// Acceleration of the position as logged, by the same differences as
    /// [`Signals::a_mps2`] (`(x[k+2] - 2 x[k] + x[k-2]) / 4 dt^2`), unfiltered: its filtered
    /// form is `a_mps2`. For regressors that multiply it, filtered afterwards [m/s^2].
    pub a_raw_mps2: Vec<f64>,

    /// `Sf(v)`, the smooth sign of the velocity.
    pub sign: Vec<f64>,
    /// `Sf(v)` through the identification filter: the base model's Coulomb column.
    pub coulomb: Vec<f64>,
    /// Samples the fits use: moving faster than [`REST_SPEED_MPS`].
    pub moving: Vec<bool>,
    /// Sample period \[s\].
    pub dt_s: f64,
    /// Filter cut-off \[Hz\].
    pub cutoff_hz: f64,
    /// Sums for the position-noise estimate ([`NoiseSums`]).
    pub noise_sums: NoiseSums,
    /// The encoder's quantum \[m\], when every position step is a whole multiple of
    /// the smallest one (a quantised record); `None` for a continuous one.
    pub quantum_m: Option<f64>,
    /// Samples left out of every fit because a defect of the record spoils them (or
    /// lies within the filter's start-up of them): see [`prepare_excluding`]. Empty
    /// for a record without defects.
    pub spoiled: Vec<bool>,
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

    /// Samples a defect of the record spoils ([`Signals::spoiled`]).
    pub fn spoiled_count(&self) -> usize {
        self.spoiled.iter().filter(|k| **k).count()
    }

    /// True at sample `k` unless a defect of the record spoils it.
    pub fn unspoiled(&self, k: usize) -> bool {
        !self.spoiled.get(k).copied().unwrap_or(false)
    }

    /// Travelled range `max x - min x` \[m\].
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

    /// The steady state of the section at a constant input `x0`.
    fn rest_state(&self, x0: f64) -> (f64, f64) {
        (x0 * (1.0 - self.b[0]), x0 * (self.b[2] - self.a[1]))
    }

    /// Samples after which the section has forgotten its state to below 1e-20: its
    /// poles have the radius `sqrt(a2)`.
    fn memory_samples(&self) -> usize {
        let r = self.a[1].max(0.0).sqrt();
        if r <= 0.0 {
            return 1;
        }
        if r >= 1.0 {
            return usize::MAX;
        }
        let m = (-46.0 / r.ln()).ceil();
        if m.is_finite() && m < 1e12 {
            m as usize
        } else {
            usize::MAX
        }
    }

    /// Runs the section forward over `L` runs of samples at once, each from its own
    /// state (the runs may differ in length). Each run sees exactly the arithmetic of
    /// a pass on its own; running several side by side only hides the latency of the
    /// recursion.
    fn run_lanes<const L: usize>(&self, lanes: &mut [&mut [f64]; L], mut state: [(f64, f64); L]) {
        let common = lanes.iter().map(|l| l.len()).min().unwrap_or(0);
        let b = self.b;
        let a = self.a;
        // Sample by sample across the lanes (the lanes are the inner loop on purpose).
        #[allow(clippy::needless_range_loop)]
        {
            // Each lane cut to the common length, so the index stays in bounds.
            let ls: [&mut [f64]; L] = lanes.each_mut().map(|x| &mut x[..common]);
            for k in 0..common {
                for l in 0..L {
                    let (s1, s2) = &mut state[l];
                    let inp = ls[l][k];
                    let out = b[0] * inp + *s1;
                    *s1 = b[1] * inp - a[0] * out + *s2;
                    *s2 = b[2] * inp - a[1] * out;
                    ls[l][k] = out;
                }
            }
        }
        for l in 0..L {
            let (mut s1, mut s2) = state[l];
            for v in lanes[l][common..].iter_mut() {
                let inp = *v;
                let out = b[0] * inp + s1;
                s1 = b[1] * inp - a[0] * out + s2;
                s2 = b[2] * inp - a[1] * out;
                *v = out;
            }
        }
    }

    /// The state after running over `x` from the rest state at its first value,
    /// outputs discarded.
    fn warm_state(&self, x: &[f64]) -> (f64, f64) {
        let Some(&x0) = x.first() else { return (0.0, 0.0) };
        let (mut s1, mut s2) = self.rest_state(x0);
        for &inp in x {
            let out = self.b[0] * inp + s1;
            s1 = self.b[1] * inp - self.a[0] * out + s2;
            s2 = self.b[2] * inp - self.a[1] * out;
        }
        (s1, s2)
    }

    /// One forward pass over each column (at most four, equally long), every column
    /// cut into `parts` consecutive pieces that run side by side. A piece other than
    /// the first starts from the state reached by running over the
    /// [`Biquad::memory_samples`] samples before it: the same as the state of a
    /// single pass to below 1e-20 of the signal, so the outputs agree with one
    /// uninterrupted pass to the last bit or so.
    fn forward_in_parts(&self, cols: &mut [&mut [f64]], parts: usize) {
        let n = cols.first().map_or(0, |c| c.len());
        let warm = self.memory_samples();
        let parts = if n / parts.max(1) > warm.saturating_mul(2) { parts.max(1) } else { 1 };
        let edges: Vec<usize> = (0..=parts).map(|p| p * n / parts).collect();
        let mut states = Vec::with_capacity(cols.len() * parts);
        for c in cols.iter() {
            if c.len() != n || n == 0 {
                return;
            }
            states.push(self.rest_state(c[0]));
            for &e in &edges[1..parts] {
                states.push(self.warm_state(&c[e - warm..e]));
            }
        }
        let mut lanes: Vec<&mut [f64]> = Vec::with_capacity(states.len());
        for c in cols.iter_mut() {
            let mut rest: &mut [f64] = c;
            for p in 0..parts {
                let (head, tail) = rest.split_at_mut(edges[p + 1] - edges[p]);
                lanes.push(head);
                rest = tail;
            }
        }
        macro_rules! run {
            ($l:literal) => {{
                let st: [(f64, f64); $l] = std::array::from_fn(|i| states[i]);
                if let Ok(mut ls) = <[&mut [f64]; $l]>::try_from(lanes) {
                    self.run_lanes(&mut ls, st);
                }
            }};
        }
        match states.len() {
            1 => run!(1),
            2 => run!(2),
            3 => run!(3),
            4 => run!(4),
            _ => {}
        }
    }

    /// Forward, then backward, over at most four equally long columns at once; fewer
    /// columns are cut into pieces to fill four lanes.
    fn filtfilt_lanes(&self, cols: &mut [&mut [f64]]) {
        let parts = 4 / cols.len().clamp(1, 4);
        self.forward_in_parts(cols, parts);
        for c in cols.iter_mut() {
            c.reverse();
        }
        self.forward_in_parts(cols, parts);
        for c in cols.iter_mut() {
            c.reverse();
        }
    }
}

/// Zero-phase low-pass: the biquad forward, then backward.
pub fn filtfilt(x: &[f64], fc_hz: f64, dt_s: f64) -> Vec<f64> {
    let mut y = x.to_vec();
    filtfilt_many(&mut [y.as_mut_slice()], fc_hz, dt_s);
    y
}

/// [`filtfilt`] in place on several columns of equal length, four at a time side by
/// side (a single column is cut into four pieces that run side by side).
pub fn filtfilt_many(cols: &mut [&mut [f64]], fc_hz: f64, dt_s: f64) {
    let f = Biquad::butterworth(fc_hz, dt_s);
    for chunk in cols.chunks_mut(4) {
        f.filtfilt_lanes(chunk);
    }
}

/// Filters and differentiates a measurement.
///
/// # Errors
/// When the cut-off is not below the Nyquist frequency or too few samples remain after
/// trimming the filter edges.
pub fn prepare(t_s: &[f64], u_v: &[f64], x_m: &[f64], cutoff_hz: f64) -> Result<Signals> {
    prepare_excluding(t_s, u_v, x_m, cutoff_hz, &[])
}

/// [`prepare`], with the raw sample ranges `bad` (sorted, not overlapping: the defects
/// of [`super::quality::inspect`]) left out of every fit: no sample within the filter's
/// start-up (the edge trim, about three filter time constants) of a bad sample is
/// marked [`Signals::moving`], and the position-noise sums skip them. With no bad
/// range this is [`prepare`], to the bit.
///
/// # Errors
/// As [`prepare`].
pub fn prepare_excluding(
    t_s: &[f64],
    u_v: &[f64],
    x_m: &[f64],
    cutoff_hz: f64,
    bad: &[std::ops::Range<usize>],
) -> Result<Signals> {
    let n = t_s.len().min(u_v.len()).min(x_m.len());
    if n < 3 {
        return Err(Error::invalid("measurement", "fewer than 3 samples"));
    }
    let dt = (t_s[n - 1] - t_s[0]) / (n - 1) as f64;
    if !(cutoff_hz > 0.0 && cutoff_hz < 0.45 / dt) {
        // A cut-off that is fine for a motion record but not for this one: the data's
        // time base is the likelier cause (milliseconds, or a slow logger).
        if cutoff_hz > 0.0
            && cutoff_hz <= crate::identify::IdentifyConfig::default().cutoff_hz
            && 1.0 / dt < 1000.0
        {
            return Err(crate::identify::data::finding::Finding::SampleRateTooLow {
                rate_hz: 1.0 / dt,
                cutoff_hz,
            }
            .to_error());
        }
        return Err(Error::invalid(
            "identify.cutoff_hz (--cutoff-hz)",
            format!(
                "{} Hz must be between 0 and 0.45 of the sample rate ({} Hz here, so below {} Hz)",
                crate::error::num(cutoff_hz),
                crate::error::num(1.0 / dt),
                crate::error::num(0.45 / dt)
            ),
        ));
    }
    let xf = filtfilt(&x_m[..n], cutoff_hz, dt);
    let uf = filtfilt(&u_v[..n], cutoff_hz, dt);
    // Trim the edges where the filter's start-up still shows: about 3 time constants
    // (reckoned in floating point: a tiny cut-off must not overflow the sample count).
    let trim_samples = (3.0 / (cutoff_hz * dt)).ceil().max(2.0);
    if !(trim_samples.is_finite() && 2.0 * trim_samples + 10.0 < n as f64) {
        let duration_s = dt * (n - 1) as f64;
        return Err(Error::invalid(
            "identify.cutoff_hz (--cutoff-hz)",
            format!(
                "a {} Hz filter starts up over 3 / cutoff = {} s at each end, which leaves nothing of this {} s \
                 record ({n} samples): the cut-off must be above {} Hz here (50 Hz is the default)",
                crate::error::num(cutoff_hz),
                crate::error::num(3.0 / cutoff_hz),
                crate::error::num(duration_s),
                crate::error::num(6.0 / (duration_s - 10.0 * dt).max(dt))
            ),
        ));
    }
    let trim = trim_samples as usize;
    let (lo, hi) = (trim, n - trim);
    let mut s = Signals {
        t_s: t_s[lo..hi].to_vec(),
        u_v: uf[lo..hi].to_vec(),
        u_raw_v: u_v[lo..hi].to_vec(),
        x_m: xf[lo..hi].to_vec(),
        v_mps: Vec::with_capacity(hi - lo),
        a_mps2: Vec::with_capacity(hi - lo),
        a_raw_mps2: (lo..hi).map(|k| (x_m[k + 2] - 2.0 * x_m[k] + x_m[k - 2]) / (4.0 * dt * dt)).collect(),
        sign: Vec::new(),
        coulomb: Vec::new(),
        moving: Vec::new(),
        dt_s: dt,
        cutoff_hz,
        noise_sums: NoiseSums::of_good(&x_m[..n], &u_v[..n], dt, bad),
        quantum_m: quantum(&x_m[..n]),
        spoiled: Vec::new(),
    };
    let inv2 = 0.5 / dt;
    let vel: Vec<f64> = (lo - 1..hi + 1).map(|k| (xf[k + 1] - xf[k - 1]) * inv2).collect();
    for k in 1..vel.len() - 1 {
        s.v_mps.push(vel[k]);
        s.a_mps2.push((vel[k + 1] - vel[k - 1]) * inv2);
    }
    s.sign = s.v_mps.iter().map(|v| crate::math::tanh(v / crate::effects::coulomb::SIGN_EPS_MPS)).collect();
    s.coulomb = s.filter(&s.sign);
    let slow: Vec<bool> = s.v_mps.iter().map(|v| v.abs() < REST_SPEED_MPS).collect();
    // The filter spreads what happens at rest (stiction, chatter) over about three of
    // its time constants: keep that far away from rest too.
    let reach = (DILATE_TIME_CONSTANTS / (std::f64::consts::TAU * cutoff_hz * dt)).ceil() as usize;
    s.moving = dilate_false(&slow, reach);
    if !bad.is_empty() {
        // Each raw range widened by the filter's start-up, in the trimmed samples' index.
        let mut spoiled = vec![false; hi - lo];
        for r in bad {
            let a = r.start.saturating_sub(trim).clamp(lo, hi) - lo;
            let b = r.end.saturating_add(trim).clamp(lo, hi) - lo;
            spoiled[a..b.max(a)].iter_mut().for_each(|k| *k = true);
        }
        s.moving.iter_mut().zip(&spoiled).for_each(|(m, sp)| *m &= !sp);
        s.spoiled = spoiled;
    }
    Ok(s)
}

/// Sums over a record for estimating the white noise of its position samples from
/// fourth differences, `D4 = x[k+2] - 4 x[k+1] + 6 x[k] - 4 x[k-1] + x[k-2]`: for white
/// noise of variance `s^2` their mean square is `70 s^2`, while a motion smooth at the
/// scale of a sample adds almost nothing. Almost: in closed loop the input jumps from
/// sample to sample and so does the acceleration. The input is known, so its part is
/// taken out: over one sample under a zero-order hold the second difference of
/// position is `dt^2 (u[k-1] + u[k]) / (2 m)` (plus smooth friction), and its second
/// difference `G` is subtracted, `D4 - G / m`. Both alignments of the input (`u[k]`
/// acting from sample `k` on, or from `k+1` on) are summed; the estimate takes the
/// smallest mean square of the three (no correction, either alignment).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NoiseSums {
    /// Number of fourth differences summed.
    pub count: usize,
    /// `sum D4^2` \[m^2\].
    pub dd: f64,
    /// `sum D4 G` for the two alignments \[m^2 V s^2/m\].
    pub dg: [f64; 2],
    /// `sum G^2` for the two alignments.
    pub gg: [f64; 2],
}

impl NoiseSums {
    /// The sums of a raw record (`x_m` and `u_v` of equal length, period `dt_s`).
    pub fn of(x_m: &[f64], u_v: &[f64], dt_s: f64) -> Self {
        let n = x_m.len().min(u_v.len());
        let mut out = NoiseSums::default();
        if n < 7 {
            return out;
        }
        let h = 0.5 * dt_s * dt_s;
        // Second differences of x, and of the input's acceleration term per alignment.
        let d2 = |k: usize| x_m[k + 1] - 2.0 * x_m[k] + x_m[k - 1];
        let g = |k: usize, shift: usize| h * (u_v[k - 1 - shift] + u_v[k - shift]);
        for k in 3..n - 3 {
            let d4 = d2(k + 1) - 2.0 * d2(k) + d2(k - 1);
            out.dd += d4 * d4;
            for (a, shift) in [0usize, 1].into_iter().enumerate() {
                let g4 = g(k + 1, shift) - 2.0 * g(k, shift) + g(k - 1, shift);
                out.dg[a] += d4 * g4;
                out.gg[a] += g4 * g4;
            }
            out.count += 1;
        }
        out
    }

    /// The sums over the stretches of a raw record between the `bad` ranges (sorted, not
    /// overlapping), so a defect of the record does not count as noise. With no bad
    /// range, [`NoiseSums::of`].
    pub fn of_good(x_m: &[f64], u_v: &[f64], dt_s: f64, bad: &[std::ops::Range<usize>]) -> Self {
        if bad.is_empty() {
            return Self::of(x_m, u_v, dt_s);
        }
        let n = x_m.len().min(u_v.len());
        let mut out = NoiseSums::default();
        let mut start = 0;
        for r in bad.iter().chain(std::iter::once(&(n..n))) {
            let end = r.start.clamp(start, n);
            let part = Self::of(&x_m[start..end], &u_v[start..end], dt_s);
            out.count += part.count;
            out.dd += part.dd;
            for a in 0..2 {
                out.dg[a] += part.dg[a];
                out.gg[a] += part.gg[a];
            }
            start = r.end.clamp(start, n);
        }
        out
    }

    /// The white position noise (RMS) \[m\] for a moving mass `mass_v_s2_per_m`.
    pub fn position_noise_m(&self, mass_v_s2_per_m: f64) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        let mut best = self.dd;
        if mass_v_s2_per_m > 0.0 && mass_v_s2_per_m.is_finite() {
            let im = 1.0 / mass_v_s2_per_m;
            for a in 0..2 {
                best = best.min(self.dd - 2.0 * self.dg[a] * im + self.gg[a] * im * im);
            }
        }
        (best.max(0.0) / (70.0 * self.count as f64)).sqrt()
    }
}

/// The quantum of a quantised position record: the smallest position step, when
/// 99 % of the steps are whole multiples of it (to 1 % of it); `None` otherwise.
pub fn quantum(x_m: &[f64]) -> Option<f64> {
    let q = x_m.windows(2).map(|w| (w[1] - w[0]).abs()).filter(|d| *d > 0.0).fold(f64::INFINITY, f64::min);
    if !q.is_finite() {
        return None;
    }
    let (mut steps, mut whole) = (0usize, 0usize);
    for w in x_m.windows(2) {
        let d = (w[1] - w[0]).abs();
        if d > 0.0 {
            steps += 1;
            let r = d / q;
            if (r - r.round()).abs() < 0.01 {
                whole += 1;
            }
        }
    }
    (steps >= 10 && whole * 100 >= steps * 99).then_some(q)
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

/// `sin` and `cos` of the phase along a record, as the periodic effects' columns take
/// them (one definition, in [`crate::effects::periodic`]).
pub use crate::effects::periodic::{phase_pair, PHASE_ANCHOR_SAMPLES};

/// A stage-like record for the identification's unit tests: a 2.4 s sweep with
/// reversals at 5 kHz and an input that depends on it, through the 50 Hz filter.
#[cfg(test)]
pub(crate) fn test_sweep() -> Signals {
    let dt = 2e-4;
    let t: Vec<f64> = (0..12_000).map(|k| k as f64 * dt).collect();
    let x: Vec<f64> = t.iter().map(|t| 0.03 * (std::f64::consts::TAU * (0.5 + 0.4 * t) * t).sin()).collect();
    let u: Vec<f64> = t
        .iter()
        .zip(&x)
        .map(|(t, x)| 0.1 * (3.0 * t).cos() + 0.05 * (300.0 * x).sin() + 0.02 * (t * 7.0).sin())
        .collect();
    prepare(&t, &u, &x, 50.0).expect("prepares")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One uninterrupted pass forward, then one backward.
    fn filtfilt_reference(x: &[f64], fc_hz: f64, dt_s: f64) -> Vec<f64> {
        let f = Biquad::butterworth(fc_hz, dt_s);
        let mut y = x.to_vec();
        for _ in 0..2 {
            let (mut s1, mut s2) = f.rest_state(y[0]);
            for v in y.iter_mut() {
                let inp = *v;
                let out = f.b[0] * inp + s1;
                s1 = f.b[1] * inp - f.a[0] * out + s2;
                s2 = f.b[2] * inp - f.a[1] * out;
                *v = out;
            }
            y.reverse();
        }
        y
    }

    #[test]
    fn filtering_in_pieces_side_by_side_matches_one_pass() {
        let mut rng = crate::math::Rng::new(5);
        let n = 40_001;
        let cols: Vec<Vec<f64>> = (0..6)
            .map(|c| (0..n).map(|k| (k as f64 * 1e-3 * (c + 1) as f64).sin() + 0.3 * rng.normal()).collect())
            .collect();
        for take in 1..=6 {
            let mut out: Vec<Vec<f64>> = cols[..take].to_vec();
            let mut refs: Vec<&mut [f64]> = out.iter_mut().map(Vec::as_mut_slice).collect();
            filtfilt_many(&mut refs, 50.0, 2e-4);
            for (o, c) in out.iter().zip(&cols) {
                let r = filtfilt_reference(c, 50.0, 2e-4);
                let worst = o.iter().zip(&r).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
                // The direct form's own rounding noise at this cut-off is about 2e-14
                // (one pass with `s1` summed in another order differs by that much):
                // the pieces agree with one pass to within that noise.
                assert!(worst < 1e-13, "{take} columns: off by {worst:e}");
            }
        }
    }

    #[test]
    fn the_phase_pair_follows_sin_and_cos() {
        // Slow and fast motion, a reversal, a jump larger than the rotation limit.
        let mut x: Vec<f64> = (0..5000).map(|k| 0.04 * (k as f64 * 1e-3).sin()).collect();
        x[2500] += 1e-3;
        for pitch in [1e-3, 0.012, 0.02, 0.05] {
            let (sn, cs) = phase_pair(&x, pitch);
            let w = std::f64::consts::TAU / pitch;
            for (k, xk) in x.iter().enumerate() {
                // The phase `w x` itself carries a rounding error of its size times
                // the machine epsilon.
                let tol = 1e-14 + 4.0 * f64::EPSILON * (w * xk).abs();
                assert!((sn[k] - (w * xk).sin()).abs() < tol, "sin at {k}, pitch {pitch}");
                assert!((cs[k] - (w * xk).cos()).abs() < tol, "cos at {k}, pitch {pitch}");
            }
        }
    }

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
