//! Amplitude spectra of uniformly sampled signals, for the diagnosis (a peak outside the
//! searched pitches) and the model page's views
//! ([`views::position_spectrum`](crate::identify::views::analyse::position_spectrum) over position,
//! [`views::time_spectrum`](crate::identify::views::analyse::time_spectrum) over time).
//!
//! The transform is `realfft`'s real-input FFT (on `rustfft`): a real signal of `N`
//! points is transformed as a complex one of `N/2`. Plans are cached per length for
//! the thread, so the Welch segments of a time spectrum share one.

use std::cell::RefCell;

use realfft::RealFftPlanner;
use serde::Serialize;

use crate::error::{Error, Result};
use crate::identify::model::design::REST_SPEED_MPS;
use crate::math::cos;

thread_local! {
    static PLANNER: RefCell<RealFftPlanner<f64>> = RefCell::new(RealFftPlanner::new());
}

/// Amplitude spectrum of `y` sampled every `step` (mean removed, Hann window,
/// zero-padded at least `pad` times to a power of two): the frequencies `k / (size step)`
/// up to `max_freq` and, at each, the amplitude of the sinusoid it holds,
/// `2 |Y_k| / sum(w)` (a sinusoid of amplitude `A` on a bin reads `A`).
///
/// Empty for fewer than 4 samples.
pub fn amplitude_spectrum(y: &[f64], step: f64, pad: usize, max_freq: f64) -> (Vec<f64>, Vec<f64>) {
    let n = y.len();
    if n < 4 {
        return (Vec::new(), Vec::new());
    }
    let mean = y.iter().sum::<f64>() / n as f64;
    let size = (n * pad.max(1)).next_power_of_two();
    let r2c = PLANNER.with(|p| p.borrow_mut().plan_fft_forward(size));
    let mut input = r2c.make_input_vec();
    let mut wsum = 0.0;
    for (k, (v, slot)) in y.iter().zip(input.iter_mut()).enumerate() {
        let w = 0.5 - 0.5 * cos(std::f64::consts::TAU * k as f64 / (n - 1) as f64);
        *slot = (v - mean) * w;
        wsum += w;
    }
    let mut out = r2c.make_output_vec();
    // Cannot fail: both buffers were made by the plan, with the lengths it checks.
    if r2c.process(&mut input, &mut out).is_err() {
        return (Vec::new(), Vec::new());
    }
    let df = 1.0 / (size as f64 * step);
    let top = ((max_freq / df).floor() as usize).min(size / 2);
    let freq = (0..=top).map(|k| k as f64 * df).collect();
    let amp = out[..=top].iter().map(|c| 2.0 * c.re.hypot(c.im) / wsum).collect();
    (freq, amp)
}

/// Direction of motion a position spectrum is taken over.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// Every moving sample.
    Both,
    /// Samples moving towards +x.
    Positive,
    /// Samples moving towards -x.
    Negative,
}

/// An amplitude spectrum: for each frequency the amplitude of the sinusoid it holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spectrum {
    /// Frequencies (cycles per metre or Hz, as the producer says).
    pub freq: Vec<f64>,
    /// Amplitude at each frequency \[V\].
    pub amplitude_v: Vec<f64>,
    /// Frequency of the largest amplitude (0 when empty).
    pub peak_freq: f64,
}

/// The spectrum of `freq` and `amplitude_v`, its peak found (the zero frequency left
/// out).
pub(crate) fn with_peak(freq: Vec<f64>, amplitude_v: Vec<f64>) -> Spectrum {
    let peak_freq = amplitude_v
        .iter()
        .enumerate()
        .skip(1)
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or(0.0, |(k, _)| freq[k]);
    Spectrum { freq, amplitude_v, peak_freq }
}

/// Grid points of the position spectrum's resampling.
pub const POSITION_BINS: usize = 4096;

/// Spectrum of the residual over position [cycles per metre]: the residual of the
/// samples moving in `dir` (faster than [`REST_SPEED_MPS`]) is averaged on a uniform
/// grid of [`POSITION_BINS`] points over the travelled range (empty cells
/// interpolated), then Fourier-transformed, up to `max_per_m`.
///
/// # Errors
/// Fewer than 16 grid cells visited, or no travel.
pub fn position_spectrum(
    x_m: &[f64],
    v_mps: &[f64],
    r: &[f64],
    dir: Direction,
    max_per_m: f64,
) -> Result<Spectrum> {
    let take = |v: f64| match dir {
        Direction::Both => v.abs() > REST_SPEED_MPS,
        Direction::Positive => v > REST_SPEED_MPS,
        Direction::Negative => v < -REST_SPEED_MPS,
    };
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    for (x, v) in x_m.iter().zip(v_mps) {
        if take(*v) {
            lo = lo.min(*x);
            hi = hi.max(*x);
        }
    }
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        return Err(Error::invalid("views.position_spectrum", format!("no travel moving {dir:?}")));
    }
    let bins = POSITION_BINS;
    let dx = (hi - lo) / (bins - 1) as f64;
    let mut sum = vec![0.0; bins];
    let mut count = vec![0usize; bins];
    for ((x, v), e) in x_m.iter().zip(v_mps).zip(r) {
        if take(*v) {
            let b = (((x - lo) / dx).round() as usize).min(bins - 1);
            sum[b] += e;
            count[b] += 1;
        }
    }
    let filled: Vec<usize> = (0..bins).filter(|&b| count[b] > 0).collect();
    if filled.len() < 16 {
        return Err(Error::invalid(
            "views.position_spectrum",
            format!("only {} of {bins} position cells visited moving {dir:?}", filled.len()),
        ));
    }
    let mut grid = vec![0.0; bins];
    for w in filled.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (ya, yb) = (sum[a] / count[a] as f64, sum[b] / count[b] as f64);
        for (j, g) in grid.iter_mut().enumerate().take(b + 1).skip(a) {
            *g = ya + (yb - ya) * (j - a) as f64 / (b - a) as f64;
        }
    }
    let (first, last) = (filled[0], filled[filled.len() - 1]);
    let (y0, y1) = (sum[first] / count[first] as f64, sum[last] / count[last] as f64);
    grid[..first].iter_mut().for_each(|g| *g = y0);
    grid[last..].iter_mut().for_each(|g| *g = y1);
    let (f, a) = amplitude_spectrum(&grid, dx, 8, max_per_m);
    Ok(with_peak(f, a))
}

#[cfg(test)]
mod tests {
    use super::amplitude_spectrum;
    use crate::math::{cos, sin, Rng};
    use std::f64::consts::TAU;

    /// The hand-written radix-2 FFT this module replaced (views.rs until issue 12),
    /// kept as the reference the new spectra must match.
    fn old_fft(re: &mut [f64], im: &mut [f64]) {
        let n = re.len();
        let mut j = 0;
        for i in 1..n {
            let mut bit = n >> 1;
            while j & bit != 0 {
                j ^= bit;
                bit >>= 1;
            }
            j |= bit;
            if i < j {
                re.swap(i, j);
                im.swap(i, j);
            }
        }
        let mut len = 2;
        while len <= n {
            let ang = -TAU / len as f64;
            let (wr, wi) = (cos(ang), sin(ang));
            for start in (0..n).step_by(len) {
                let (mut cr, mut ci) = (1.0, 0.0);
                for k in 0..len / 2 {
                    let (a, b) = (start + k, start + k + len / 2);
                    let tr = re[b] * cr - im[b] * ci;
                    let ti = re[b] * ci + im[b] * cr;
                    re[b] = re[a] - tr;
                    im[b] = im[a] - ti;
                    re[a] += tr;
                    im[a] += ti;
                    let nr = cr * wr - ci * wi;
                    ci = cr * wi + ci * wr;
                    cr = nr;
                }
            }
            len <<= 1;
        }
    }

    /// The spectrum as views.rs computed it before, on the old FFT (or, with
    /// `direct`, on a direct DFT of the same windowed, padded signal).
    fn reference(y: &[f64], step: f64, pad: usize, max_freq: f64, direct: bool) -> (Vec<f64>, Vec<f64>) {
        let n = y.len();
        let mean = y.iter().sum::<f64>() / n as f64;
        let size = (n * pad.max(1)).next_power_of_two();
        let mut re = vec![0.0; size];
        let mut im = vec![0.0; size];
        let mut wsum = 0.0;
        for (k, v) in y.iter().enumerate() {
            let w = 0.5 - 0.5 * cos(TAU * k as f64 / (n - 1) as f64);
            re[k] = (v - mean) * w;
            wsum += w;
        }
        let df = 1.0 / (size as f64 * step);
        let top = ((max_freq / df).floor() as usize).min(size / 2);
        if direct {
            let x = re.clone();
            for k in 0..=top {
                let (mut sr, mut si) = (0.0, 0.0);
                for (j, xj) in x.iter().enumerate().take(n) {
                    // Reduce j k mod size first: the phase stays exact in f64.
                    let ang = -TAU * ((j * k) % size) as f64 / size as f64;
                    sr += xj * cos(ang);
                    si += xj * sin(ang);
                }
                re[k] = sr;
                im[k] = si;
            }
        } else {
            old_fft(&mut re, &mut im);
        }
        let freq = (0..=top).map(|k| k as f64 * df).collect();
        let amp = (0..=top).map(|k| 2.0 * re[k].hypot(im[k]) / wsum).collect();
        (freq, amp)
    }

    fn noisy(n: usize, seed: u64) -> Vec<f64> {
        let mut rng = Rng::new(seed);
        (0..n).map(|k| 0.3 + 0.05 * sin(0.037 * k as f64) + 0.01 * rng.normal()).collect()
    }

    /// Largest difference relative to the largest amplitude.
    fn worst(a: &[f64], b: &[f64]) -> f64 {
        let scale = a.iter().copied().fold(0.0, f64::max);
        a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
    }

    #[test]
    fn matches_the_old_hand_written_fft() {
        // The sizes the page uses (4096 cells padded 8 times; Welch segments up to
        // 8192) and odd lengths that get padded.
        for (n, pad, seed) in [(4096, 8, 1), (8192, 1, 2), (1000, 1, 3), (777, 3, 4), (16, 1, 5), (5, 1, 6)] {
            let y = noisy(n, seed);
            let (f_new, a_new) = amplitude_spectrum(&y, 2e-4, pad, f64::INFINITY);
            let (f_old, a_old) = reference(&y, 2e-4, pad, f64::INFINITY, false);
            assert_eq!(f_new, f_old, "n = {n}: the same frequencies");
            assert_eq!(a_new.len(), (n * pad).next_power_of_two() / 2 + 1);
            let w = worst(&a_old, &a_new);
            assert!(w < 1e-12, "n = {n}, pad = {pad}: differs from the old FFT by {w:e} of the peak");
        }
    }

    #[test]
    fn matches_a_direct_dft() {
        for (n, pad, seed) in [(300, 2, 7), (64, 1, 8), (129, 4, 9)] {
            let y = noisy(n, seed);
            let (_, a_new) = amplitude_spectrum(&y, 1e-3, pad, f64::INFINITY);
            let (_, a_dft) = reference(&y, 1e-3, pad, f64::INFINITY, true);
            let w = worst(&a_dft, &a_new);
            assert!(w < 1e-12, "n = {n}: differs from the direct DFT by {w:e} of the peak");
        }
    }

    #[test]
    fn a_sinusoid_reads_its_amplitude_at_its_frequency() {
        // 2048 samples at 5 kHz; 37 Hz is not on a bin (df = 2.44 Hz), the zero-padding
        // (8x) puts one within 0.31 Hz; the Hann window's scalloping then costs < 0.2 %.
        let (n, dt, a0, f0) = (2048, 2e-4, 0.02, 37.0);
        let y: Vec<f64> = (0..n).map(|k| 1.5 + a0 * sin(TAU * f0 * k as f64 * dt + 0.4)).collect();
        let (f, a) = amplitude_spectrum(&y, dt, 8, 200.0);
        assert!(*f.last().expect("bins") <= 200.0);
        let (k, peak) = a.iter().enumerate().fold((0, 0.0), |b, (k, &v)| if v > b.1 { (k, v) } else { b });
        let df = f[1];
        assert!((f[k] - f0).abs() <= df / 2.0, "peak at {} Hz, expected {f0}", f[k]);
        assert!((peak - a0).abs() < 0.002 * a0, "amplitude {peak}, expected {a0}");
        // The mean is removed: nothing at 0 Hz beyond the window's leakage.
        assert!(a[0] < 0.05 * a0, "DC {}", a[0]);
    }

    #[test]
    fn too_short_is_empty() {
        assert_eq!(amplitude_spectrum(&[1.0, 2.0, 3.0], 1.0, 1, 10.0), (Vec::new(), Vec::new()));
    }
}
