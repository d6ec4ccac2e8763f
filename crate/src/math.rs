//! Small numerical helpers shared by the plant, the controllers and identification.
//!
//! Transcendental functions go through [`libm`] on every target, so a run gives the
//! same bits natively and in WebAssembly (the platform `exp` of glibc and of the wasm
//! standard library differ in the last bits).

use serde::{Deserialize, Serialize};

use crate::error::{check_positive, Result};

/// `e^x`, identical on every target.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// `e^(-x)` for `x >= 0`, for the friction laws evaluated in every plant sub-step.
///
/// Beyond `x = 40` it returns exactly 0 (`e^-x < 4.3e-18`, below the rounding of any
/// sum it enters: sliding fast). Below `x = 1/32` it uses the degree-8 Taylor
/// polynomial, whose truncation error `x^9/9! < 1e-19` is below half an ulp (at rest and
/// in presliding, where the stage spends most of a run). In between, `e^-x = 2^-k e^-r`
/// with `k` the nearest integer to `x/ln 2` and `|r| <= ln(2)/2`, `e^-r` by its degree-13
/// Taylor polynomial (truncation below `4e-18`): within a few ulp of the correctly
/// rounded value and, unlike `libm::exp`, free of a division on the sub-step's critical
/// path. Only basic arithmetic, so every target gives the same bits.
#[inline]
pub fn exp_neg(x: f64) -> f64 {
    if x > 40.0 {
        0.0
    } else if x >= 1.0 / 32.0 {
        exp_neg_reduced(x)
    } else if x < 1.0 / 32.0 {
        // Degree-8 Taylor polynomial (short dependency chain: this sits on the critical
        // path of every plant sub-step).
        let y = -x;
        let y2 = y * y;
        let y4 = y2 * y2;
        taylor_exp_7(y, y2, y4) + (y4 * y4) * (1.0 / 40_320.0)
    } else {
        // NaN (and negative input, outside the contract) takes the general path.
        libm::exp(-x)
    }
}

/// `e^-x` for `1/32 <= x <= 40` by range reduction (see [`exp_neg`]).
#[inline]
fn exp_neg_reduced(x: f64) -> f64 {
    // ln 2 split so that `k * LN2_HI` is exact for every k used here (k <= 58).
    const LN2_HI: f64 = 6.931_471_803_691_238e-1;
    const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
    // x >= 0: the truncating cast of x/ln2 + 1/2 is the nearest integer.
    let k = (x * std::f64::consts::LOG2_E + 0.5) as i32;
    let kf = f64::from(k);
    let y = kf * LN2_LO - (x - kf * LN2_HI); // -r, |y| <= 0.347
    let y2 = y * y;
    let y4 = y2 * y2;
    // Degree-13 Taylor polynomial: terms 8 to 13 in Estrin's form on top of the first 8.
    let p89 = 1.0 / 40_320.0 + y * (1.0 / 362_880.0);
    let p1011 = 1.0 / 3_628_800.0 + y * (1.0 / 39_916_800.0);
    let p1213 = 1.0 / 479_001_600.0 + y * (1.0 / 6_227_020_800.0);
    let high = (p89 + y2 * p1011) + y4 * p1213;
    let e_y = taylor_exp_7(y, y2, y4) + (y4 * y4) * high;
    // 2^-k exactly, from the exponent bits (1023 - k >= 965: a normal number).
    let scale = f64::from_bits(((1023 - k) as u64) << 52);
    e_y * scale
}

/// The degree-7 Taylor polynomial of `e^y`, `sum y^n/n!` for n <= 7, in Estrin's form
/// (`y2 = y^2`, `y4 = y^4` given).
#[inline]
fn taylor_exp_7(y: f64, y2: f64, y4: f64) -> f64 {
    let p01 = 1.0 + y;
    let p23 = 0.5 + y * (1.0 / 6.0);
    let p45 = 1.0 / 24.0 + y * (1.0 / 120.0);
    let p67 = 1.0 / 720.0 + y * (1.0 / 5040.0);
    (p01 + y2 * p23) + y4 * (p45 + y2 * p67)
}

/// `tanh(x)`, identical on every target.
#[inline]
pub fn tanh(x: f64) -> f64 {
    libm::tanh(x)
}

/// `atan(x)`, identical on every target.
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

/// `sin(x)`, identical on every target.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// `cos(x)`, identical on every target.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `ln(x)`, identical on every target.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// Pole of a discrete first-order low-pass `y <- a y + (1 - a) x` with cut-off
/// `cutoff_hz` at sample period `ts_s`: `a = exp(-2 pi fc Ts)`; 0 (no filtering) for a
/// cut-off of 0.
#[inline]
pub fn lowpass_pole(cutoff_hz: f64, ts_s: f64) -> f64 {
    if cutoff_hz > 0.0 {
        exp(-std::f64::consts::TAU * cutoff_hz * ts_s)
    } else {
        0.0
    }
}

/// Sign of `x` with `sign(0) = 0` (unlike `f64::signum`, which gives `1` for `+0`).
#[inline]
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// A continuous approximation `Sf(v)` of `sign(v)` used by Coulomb friction (eq. 5)
/// and by the controllers' friction compensation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
pub enum SignShape {
    /// `tanh(v / eps)`: reaches 76 % of its final value at `v = eps`.
    Tanh {
        /// Smoothing velocity [m/s].
        eps_mps: f64,
    },
    /// `(2/pi) atan(v / eps)`: a slower approach to +-1 than `tanh`.
    Atan {
        /// Smoothing velocity [m/s].
        eps_mps: f64,
    },
}

impl Default for SignShape {
    fn default() -> Self {
        SignShape::Tanh { eps_mps: 1e-4 }
    }
}

impl SignShape {
    /// Evaluates `Sf(v)` for a velocity `v` [m/s]; the result lies in (-1, 1).
    #[inline]
    pub fn eval(&self, v_mps: f64) -> f64 {
        match *self {
            SignShape::Tanh { eps_mps } => tanh(v_mps / eps_mps),
            SignShape::Atan { eps_mps } => std::f64::consts::FRAC_2_PI * atan(v_mps / eps_mps),
        }
    }

    /// Checks the smoothing velocity.
    ///
    /// # Errors
    /// When `eps_mps` is not a positive finite number.
    pub fn validate(&self, field: &str) -> Result<()> {
        let eps = match *self {
            SignShape::Tanh { eps_mps } | SignShape::Atan { eps_mps } => eps_mps,
        };
        check_positive(&format!("{field}.eps_mps"), eps).map(|_| ())
    }
}

/// A small seeded pseudo-random generator (SplitMix64) with Gaussian samples, so noise
/// is reproducible across runs and targets without a dependency.
#[derive(Debug, Clone)]
pub struct Rng {
    state: u64,
    spare: Option<f64>,
}

impl Rng {
    /// A generator started from `seed`.
    pub fn new(seed: u64) -> Self {
        Rng { state: seed ^ 0x9E37_79B9_7F4A_7C15, spare: None }
    }

    /// Next raw 64-bit value.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform sample in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Standard normal sample (Box-Muller, polar-free form).
    pub fn normal(&mut self) -> f64 {
        if let Some(s) = self.spare.take() {
            return s;
        }
        // 1 - uniform lies in (0, 1], so the logarithm is finite.
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        let r = (-2.0 * ln(u1)).sqrt();
        let a = std::f64::consts::TAU * u2;
        self.spare = Some(r * sin(a));
        r * cos(a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_shapes_are_odd_and_bounded() {
        for shape in [SignShape::Tanh { eps_mps: 1e-3 }, SignShape::Atan { eps_mps: 1e-3 }] {
            for v in [-1.0, -1e-3, 0.0, 2e-4, 5.0] {
                let s = shape.eval(v);
                assert!(s.abs() < 1.0 + 1e-15);
                assert!((shape.eval(-v) + s).abs() < 1e-15);
            }
            assert!(shape.eval(1.0) > 0.99);
        }
    }

    #[test]
    fn exp_neg_matches_exp_to_rounding() {
        let mut x = 1e-12;
        while x < 60.0 {
            let want = libm::exp(-x);
            let got = exp_neg(x);
            assert!((got - want).abs() <= 4.0 * f64::EPSILON * want + 5e-18, "x = {x}: {got} vs {want}");
            x *= 1.07;
        }
        assert_eq!(exp_neg(0.0), 1.0);
    }

    #[test]
    fn reduced_exp_neg_is_within_two_ulp_everywhere() {
        // Dense over the range-reduced interval, including both sides of every
        // reduction boundary x = (k + 1/2) ln 2.
        let ulp = |v: f64| f64::from_bits(v.to_bits() + 1) - v;
        let mut worst: f64 = 0.0;
        let n = 400_000;
        let mut points: Vec<f64> =
            (0..=n).map(|i| 1.0 / 32.0 + (40.0 - 1.0 / 32.0) * i as f64 / n as f64).collect();
        for k in 0..58 {
            let b = (k as f64 + 0.5) * std::f64::consts::LN_2;
            points.extend([b, f64::from_bits(b.to_bits() - 1), f64::from_bits(b.to_bits() + 1)]);
        }
        for x in points.into_iter().filter(|x| (1.0 / 32.0..=40.0).contains(x)) {
            let want = libm::exp(-x);
            let err = (exp_neg(x) - want).abs() / ulp(want);
            worst = worst.max(err);
        }
        assert!(worst <= 2.0, "worst error {worst} ulp");
    }

    #[test]
    fn normal_samples_have_unit_variance() {
        let mut rng = Rng::new(7);
        let n = 200_000;
        let (mut s, mut s2) = (0.0, 0.0);
        for _ in 0..n {
            let x = rng.normal();
            s += x;
            s2 += x * x;
        }
        let mean = s / n as f64;
        let var = s2 / n as f64 - mean * mean;
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((var - 1.0).abs() < 0.02, "var {var}");
    }
}
