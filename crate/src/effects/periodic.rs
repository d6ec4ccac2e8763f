//! What cogging and ripple share: a force periodic in position as a sum of harmonics of
//! the magnet pitch, and the sine/cosine columns of its law.

use serde::{Deserialize, Serialize};

use crate::error::{check_finite, check_positive, Result};
use crate::math::{cos, sin};

/// One harmonic of a position-periodic force: `amplitude sin(2 pi k x / pitch + phase)`
/// for the k-th entry (k = 1, 2, ...).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Harmonic {
    /// Amplitude: \[V\] for cogging, a fraction of `u` for ripple.
    pub amplitude: f64,
    /// Phase \[rad\].
    #[serde(default)]
    pub phase_rad: f64,
}

/// Checks a pitch and its harmonics.
///
/// # Errors
/// A pitch that is not positive, an amplitude or phase that is not finite.
pub fn validate(field: &str, pitch_m: f64, harmonics: &[Harmonic]) -> Result<()> {
    check_positive(&format!("{field}.pitch_m"), pitch_m)?;
    for (k, h) in harmonics.iter().enumerate() {
        check_finite(&format!("{field}.harmonics.{k}.amplitude"), h.amplitude)?;
        check_finite(&format!("{field}.harmonics.{k}.phase_rad"), h.phase_rad)?;
    }
    Ok(())
}

/// The harmonics' linear coefficients: `A sin(w + phi) = (A cos phi) sin w + (A sin phi)
/// cos w`, two per harmonic.
pub fn theta(harmonics: &[Harmonic], theta: &mut [f64]) {
    for (h, t) in harmonics.iter().zip(theta.chunks_mut(2)) {
        t[0] = h.amplitude * cos(h.phase_rad);
        t[1] = h.amplitude * sin(h.phase_rad);
    }
}

/// The harmonics of the coefficients [`theta`] gives.
pub fn harmonics(theta: &[f64]) -> Vec<Harmonic> {
    theta.chunks(2).map(|t| Harmonic { amplitude: t[0].hypot(t[1]), phase_rad: t[1].atan2(t[0]) }).collect()
}

/// `scale sin(2 pi k x / pitch)` and `scale cos(..)` for k = 1, 2, ..., into `phi`.
#[inline]
pub fn phi(pitch_m: f64, x_m: f64, scale: f64, phi: &mut [f64]) {
    let base = std::f64::consts::TAU * x_m / pitch_m;
    for (k, p) in phi.chunks_mut(2).enumerate() {
        let w = base * (k + 1) as f64;
        p[0] = scale * sin(w);
        p[1] = scale * cos(w);
    }
}

/// Samples between exact evaluations of the rotation in [`phase_pair`].
pub const PHASE_ANCHOR_SAMPLES: usize = 32;

/// Largest phase step [rad] taken by rotation rather than evaluated anew.
const MAX_ROTATION_RAD: f64 = 0.25;

/// `sin(2 pi x / pitch)` and `cos(2 pi x / pitch)` along a record, by rotating the
/// previous sample's pair by the phase step (exact sine and cosine every
/// [`PHASE_ANCHOR_SAMPLES`] samples and after a large step): the same values as
/// evaluating each (to about 1e-15), several times faster.
pub fn phase_pair(x_m: &[f64], pitch_m: f64) -> (Vec<f64>, Vec<f64>) {
    let w = std::f64::consts::TAU / pitch_m;
    let n = x_m.len();
    let (mut sn, mut cs) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let (mut s, mut c) = (0.0, 0.0);
    for (k, &x) in x_m.iter().enumerate() {
        let d = if k == 0 { f64::INFINITY } else { w * (x - x_m[k - 1]) };
        if k % PHASE_ANCHOR_SAMPLES == 0 || d.abs() > MAX_ROTATION_RAD {
            s = sin(w * x);
            c = cos(w * x);
        } else {
            let (sd, cd) = small_sin_cos(d);
            (s, c) = (s * cd + c * sd, c * cd - s * sd);
        }
        sn.push(s);
        cs.push(c);
    }
    (sn, cs)
}

/// `sin d` and `cos d` for `|d| <= 0.25` by their Taylor series (the first omitted
/// terms are below 1e-17).
#[inline]
fn small_sin_cos(d: f64) -> (f64, f64) {
    const S: [f64; 6] =
        [-1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0, 1.0 / 362_880.0, -1.0 / 39_916_800.0, 1.0 / 6_227_020_800.0];
    const C: [f64; 6] =
        [-0.5, 1.0 / 24.0, -1.0 / 720.0, 1.0 / 40_320.0, -1.0 / 3_628_800.0, 1.0 / 479_001_600.0];
    let d2 = d * d;
    let ps = S[0] + d2 * (S[1] + d2 * (S[2] + d2 * (S[3] + d2 * (S[4] + d2 * S[5]))));
    let pc = C[0] + d2 * (C[1] + d2 * (C[2] + d2 * (C[3] + d2 * (C[4] + d2 * C[5]))));
    (d + d * d2 * ps, 1.0 + d2 * pc)
}

/// The columns of `harmonics` harmonics of `pitch_m` along `x_m`, each times `scale`
/// (the input for ripple) and negated (the law of a force on the carriage), appended
/// to `cols`: [`phi`] at every sample, by [`phase_pair`].
pub fn columns(x_m: &[f64], pitch_m: f64, harmonics: usize, scale: Option<&[f64]>, cols: &mut Vec<Vec<f64>>) {
    for k in 1..=harmonics {
        let (mut sn, mut cs) = phase_pair(x_m, pitch_m / k as f64);
        match scale {
            Some(u) => {
                for ((a, b), u) in sn.iter_mut().zip(cs.iter_mut()).zip(u) {
                    *a *= -u;
                    *b *= -u;
                }
            }
            None => {
                sn.iter_mut().for_each(|a| *a = -*a);
                cs.iter_mut().for_each(|b| *b = -*b);
            }
        }
        cols.push(sn);
        cols.push(cs);
    }
}
