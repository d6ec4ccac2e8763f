//! Reference trajectories: desired position `yd` \[m\], velocity `yd'` [m/s] and
//! acceleration `yd''` [m/s^2] at any time.
//!
//! **Point-to-point, back and forth** ([`TrajectoryConfig::Trapezoid`] and
//! [`TrajectoryConfig::SCurve`]). One cycle moves from `start_m` to
//! `start_m + distance_m`, dwells `dwell_s`, moves back and dwells again, so the
//! duration is `cycles * (2 T_move + 2 dwell_s)`. Each move is rest to rest and
//! symmetric: an acceleration phase of length `Ta`, a cruise at the peak velocity `vp`
//! for `Tv`, and a deceleration phase that mirrors the acceleration phase in time.
//!
//! - *Trapezoid*: constant acceleration `amax` up to `vp`. If `|d| < vmax^2 / amax`
//!   the profile is triangular: `vp = sqrt(|d| amax) < vmax` and there is no cruise.
//! - *S-curve* (7 segments): jerk `+jmax`, constant `ap`, jerk `-jmax`, cruise, and the
//!   mirror. Reaching `vp` takes `Tj = ap / jmax` and `Tc = vp / ap - Tj`, with
//!   `ap = amax` when `vp jmax >= amax^2`, else `ap = sqrt(vp jmax)` and `Tc = 0`. A
//!   short move reduces `vp` (and, if needed, `ap`) so that `vp (2 Tj + Tc) = |d|`. As
//!   `jmax -> inf` the S-curve tends to the trapezoid.
//!
//! Positions are computed relative to the start of the move (acceleration, cruise)
//! or to its target (deceleration), so each move ends exactly at its target and
//! micrometre moves keep full relative precision.
//!
//! **Sine** ([`TrajectoryConfig::Sine`]): `yd = center - A cos(2 pi f t)` for
//! `cycles / f` seconds: it starts and ends at rest at the lower turning point
//! `center - A` (a soft start: velocity is continuous, only the acceleration steps, as
//! in a trapezoid), and swings over `[center - A, center + A]`.
//!
//! After the end, [`Trajectory::sample`] returns the final rest state ([`Phase::Dwell`]).

use serde::{Deserialize, Serialize};

use crate::error::{check_finite, check_non_negative, check_positive, Error, Result};
use crate::math::{cos, sin};

mod ptp;
pub mod recorded;

use ptp::{rest, Ptp};

/// Which part of a motion a sample belongs to (used by metrics).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Phase {
    /// Speeding up in a point-to-point move (`|yd''| > 0`, jerk phases included).
    Accel,
    /// Constant velocity `|yd'| = vmax`.
    Cruise,
    /// Slowing down in a point-to-point move.
    Decel,
    /// At rest between moves or after the end.
    Dwell,
    /// A sine: always moving, no constant-velocity part.
    Moving,
}

impl Phase {
    /// Numeric code for traces: 0 accel, 1 cruise, 2 decel, 3 dwell, 4 moving.
    pub fn code(self) -> f64 {
        f64::from(self as u8)
    }

    /// `true` for every phase but [`Phase::Dwell`].
    pub fn is_motion(self) -> bool {
        self != Phase::Dwell
    }
}

/// One sample of the reference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefSample {
    /// Desired position `yd` \[m\].
    pub yd_m: f64,
    /// Desired velocity `yd'` [m/s].
    pub vd_mps: f64,
    /// Desired acceleration `yd''` [m/s^2].
    pub ad_mps2: f64,
    /// Part of the motion the sample belongs to.
    pub phase: Phase,
}

/// Configuration of a reference trajectory; JSON is tagged, e.g. `{"type":"trapezoid", ...}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
pub enum TrajectoryConfig {
    /// Trapezoidal velocity point-to-point, back and forth.
    Trapezoid {
        /// Start (and return) position \[m\].
        start_m: f64,
        /// Signed length of the first move \[m\], non-zero; negative moves in -x first.
        distance_m: f64,
        /// Velocity limit [m/s], > 0.
        vmax_mps: f64,
        /// Acceleration limit [m/s^2], > 0.
        amax_mps2: f64,
        /// Rest after each move \[s\], >= 0.
        dwell_s: f64,
        /// Number of back-and-forth cycles, >= 1.
        cycles: u32,
    },
    /// Jerk-limited (7-segment) S-curve point-to-point, back and forth.
    SCurve {
        /// Start (and return) position \[m\].
        start_m: f64,
        /// Signed length of the first move \[m\], non-zero; negative moves in -x first.
        distance_m: f64,
        /// Velocity limit [m/s], > 0.
        vmax_mps: f64,
        /// Acceleration limit [m/s^2], > 0.
        amax_mps2: f64,
        /// Jerk limit [m/s^3], > 0.
        jmax_mps3: f64,
        /// Rest after each move \[s\], >= 0.
        dwell_s: f64,
        /// Number of back-and-forth cycles, >= 1.
        cycles: u32,
    },
    /// `yd = center + amplitude * sin(2 pi f t)`, for `cycles` periods.
    Sine {
        /// Centre position \[m\].
        center_m: f64,
        /// Amplitude \[m\], > 0.
        amplitude_m: f64,
        /// Frequency \[Hz\], > 0.
        freq_hz: f64,
        /// Number of periods, >= 1.
        cycles: u32,
    },
    /// Rest at one position for a time: the reference of an open-loop experiment (the
    /// presliding steps), or of a regulation test.
    Hold {
        /// Position \[m\].
        position_m: f64,
        /// How long \[s\], > 0.
        duration_s: f64,
    },
    /// A frequency sweep (linear chirp) that excites every effect for identification:
    /// `yd = start + amplitude (1 - cos phi)`, `phi = 2 pi (f0 t + (f1 - f0) t^2 / (2 T))`,
    /// with a rest of `dwell_s` before and after. Slow cycles spend time near zero
    /// velocity (Stribeck, presliding), fast ones accelerate (inertia, payload). `T` is
    /// rounded to a whole number of cycles so the sweep ends at rest at `start`.
    Sweep {
        /// Start (and end) position \[m\]; the sweep spans `[start, start + 2 amplitude]`.
        start_m: f64,
        /// Amplitude \[m\], > 0.
        amplitude_m: f64,
        /// Frequency at the start \[Hz\], > 0.
        f_start_hz: f64,
        /// Frequency at the end \[Hz\], > 0.
        f_end_hz: f64,
        /// Length of the sweep \[s\], > 0 (rounded to whole cycles).
        sweep_s: f64,
        /// Rest before and after \[s\], >= 0.
        dwell_s: f64,
    },
}

impl Default for TrajectoryConfig {
    /// The paper's fast move: trapezoid from -0.2 m over 0.4 m at 2 m/s, 45 m/s^2,
    /// 0.3 s dwell, 2 cycles.
    fn default() -> Self {
        TrajectoryConfig::Trapezoid {
            start_m: -0.2,
            distance_m: 0.4,
            vmax_mps: 2.0,
            amax_mps2: 45.0,
            dwell_s: 0.3,
            cycles: 2,
        }
    }
}

/// The fields of a config, flattened: point-to-point `(start, distance, vmax, amax,
/// jmax, dwell, cycles)` with `jmax = None` for the trapezoid, or sine `(center,
/// amplitude, freq, cycles)`.
enum Params {
    Ptp(f64, f64, f64, f64, Option<f64>, f64, u32),
    Sine(f64, f64, f64, u32),
    Sweep(f64, f64, f64, f64, f64, f64),
    Hold(f64, f64),
}

fn check_cycles(n: u32) -> Result<()> {
    if n == 0 {
        return Err(Error::invalid("trajectory.cycles", "must be >= 1, got 0"));
    }
    Ok(())
}

impl TrajectoryConfig {
    fn params(&self) -> Params {
        match *self {
            TrajectoryConfig::Trapezoid {
                start_m: s,
                distance_m: d,
                vmax_mps: v,
                amax_mps2: a,
                dwell_s: w,
                cycles: n,
            } => Params::Ptp(s, d, v, a, None, w, n),
            TrajectoryConfig::SCurve {
                start_m: s,
                distance_m: d,
                vmax_mps: v,
                amax_mps2: a,
                jmax_mps3: j,
                dwell_s: w,
                cycles: n,
            } => Params::Ptp(s, d, v, a, Some(j), w, n),
            TrajectoryConfig::Sine { center_m: c, amplitude_m: a, freq_hz: f, cycles: n } => {
                Params::Sine(c, a, f, n)
            }
            TrajectoryConfig::Sweep { start_m, amplitude_m, f_start_hz, f_end_hz, sweep_s, dwell_s } => {
                Params::Sweep(start_m, amplitude_m, f_start_hz, f_end_hz, sweep_s, dwell_s)
            }
            TrajectoryConfig::Hold { position_m, duration_s } => Params::Hold(position_m, duration_s),
        }
    }

    /// Checks every field; errors name it as `trajectory.<field>`.
    ///
    /// # Errors
    /// When a value is not finite, `distance_m` is 0, a limit, `amplitude_m` or
    /// `freq_hz` is not > 0, `dwell_s` < 0, or `cycles` is 0.
    pub fn validate(&self) -> Result<()> {
        match self.params() {
            Params::Ptp(s, d, v, a, j, w, n) => {
                check_finite("trajectory.start_m", s)?;
                if check_finite("trajectory.distance_m", d)? == 0.0 {
                    return Err(Error::invalid("trajectory.distance_m", "must be non-zero, got 0"));
                }
                check_positive("trajectory.vmax_mps", v)?;
                check_positive("trajectory.amax_mps2", a)?;
                if let Some(j) = j {
                    check_positive("trajectory.jmax_mps3", j)?;
                }
                check_non_negative("trajectory.dwell_s", w)?;
                check_cycles(n)
            }
            Params::Sine(c, a, f, n) => {
                check_finite("trajectory.center_m", c)?;
                check_positive("trajectory.amplitude_m", a)?;
                check_positive("trajectory.freq_hz", f)?;
                check_cycles(n)
            }
            Params::Sweep(st, a, f0, f1, t, w) => {
                check_finite("trajectory.start_m", st)?;
                check_positive("trajectory.amplitude_m", a)?;
                check_positive("trajectory.f_start_hz", f0)?;
                check_positive("trajectory.f_end_hz", f1)?;
                check_positive("trajectory.sweep_s", t)?;
                check_non_negative("trajectory.dwell_s", w).map(|_| ())
            }
            Params::Hold(x, t) => {
                check_finite("trajectory.position_m", x)?;
                check_positive("trajectory.duration_s", t).map(|_| ())
            }
        }
    }

    /// Validates the configuration, then plans the profile.
    ///
    /// # Errors
    /// Those of [`TrajectoryConfig::validate`], and an error naming `trajectory` when
    /// the values are so extreme that the duration is not finite and positive or the
    /// span is not finite.
    pub fn build(&self) -> Result<Trajectory> {
        self.validate()?;
        let (kind, duration_s) = match self.params() {
            Params::Ptp(s, d, v, a, j, w, n) => {
                let plan = Ptp::new(s, d, v, a, j, w);
                (Kind::PointToPoint(plan), f64::from(n) * plan.period)
            }
            Params::Sine(c, a, f, n) => {
                let omega = std::f64::consts::TAU * f;
                (Kind::Sine(c, a, omega), f64::from(n) / f)
            }
            Params::Sweep(st, a, f0, f1, t, w) => {
                let cycles = (0.5 * (f0 + f1) * t).round().max(1.0);
                let t = 2.0 * cycles / (f0 + f1);
                (Kind::Sweep { start: st, amp: a, f0, rate: (f1 - f0) / t, length: t, dwell: w }, t + 2.0 * w)
            }
            Params::Hold(x, t) => (Kind::Hold(x), t),
        };
        let (lo, hi) = self.span_m();
        if !(duration_s.is_finite() && duration_s > 0.0 && lo.is_finite() && hi.is_finite()) {
            return Err(Error::invalid(
                "trajectory",
                format!("values too extreme: duration {duration_s} s, span [{lo}, {hi}] m"),
            ));
        }
        Ok(Trajectory { config: self.clone(), kind, duration_s })
    }

    /// The span of positions the reference visits: `(min_m, max_m)` \[m\].
    pub fn span_m(&self) -> (f64, f64) {
        let (a, b) = match self.params() {
            Params::Ptp(s, d, ..) => (s, s + d),
            Params::Sine(c, a, ..) => (c - a, c + a),
            Params::Sweep(st, a, ..) => (st, st + 2.0 * a),
            Params::Hold(x, _) => (x, x),
        };
        (a.min(b), a.max(b))
    }
}

#[derive(Debug, Clone)]
enum Kind {
    /// Back-and-forth point-to-point moves.
    PointToPoint(Ptp),
    /// Sine: centre \[m\], amplitude \[m\], angular frequency [rad/s].
    Sine(f64, f64, f64),
    /// Sweep: start \[m\], amplitude \[m\], start frequency \[Hz\], frequency rate [Hz/s],
    /// sweep length and rest \[s\].
    Sweep { start: f64, amp: f64, f0: f64, rate: f64, length: f64, dwell: f64 },
    /// Rest at a position \[m\].
    Hold(f64),
}

/// A built trajectory with O(1), allocation-free [`Trajectory::sample`].
#[derive(Debug, Clone)]
pub struct Trajectory {
    config: TrajectoryConfig,
    kind: Kind,
    duration_s: f64,
}

impl Trajectory {
    /// The reference at time `t_s` \[s\]. `t_s < 0` (or NaN) is taken as 0; from
    /// `t_s >= duration` on, the final rest state ([`Phase::Dwell`], at the start
    /// position for back-and-forth moves, at `center - A` for a sine).
    #[inline]
    pub fn sample(&self, t_s: f64) -> RefSample {
        let t = if t_s > 0.0 { t_s } else { 0.0 };
        let done = t >= self.duration_s;
        match self.kind {
            Kind::PointToPoint(ref p) if done => rest(p.start),
            Kind::PointToPoint(ref p) => p.sample(t % p.period),
            Kind::Sine(center, amp, _) if done => rest(center - amp),
            Kind::Hold(x) => rest(x),
            Kind::Sweep { start, amp, f0, rate, length, dwell } => {
                let ts = t - dwell;
                if done || ts <= 0.0 || ts >= length {
                    return rest(start);
                }
                let tau = std::f64::consts::TAU;
                let phi = tau * (f0 * ts + 0.5 * rate * ts * ts);
                let dphi = tau * (f0 + rate * ts);
                let ddphi = tau * rate;
                let (s, c) = (sin(phi), cos(phi));
                RefSample {
                    yd_m: start + amp * (1.0 - c),
                    vd_mps: amp * s * dphi,
                    ad_mps2: amp * (c * dphi * dphi + s * ddphi),
                    phase: Phase::Moving,
                }
            }
            Kind::Sine(center, amp, omega) => {
                let (s, c) = (sin(omega * t), cos(omega * t));
                RefSample {
                    yd_m: center - amp * c,
                    vd_mps: amp * omega * s,
                    ad_mps2: amp * omega * omega * c,
                    phase: Phase::Moving,
                }
            }
        }
    }

    /// Total duration \[s\]: `cycles * (2 T_move + 2 dwell_s)`, or `cycles / freq_hz`.
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// The configuration the trajectory was built from.
    pub fn config(&self) -> &TrajectoryConfig {
        &self.config
    }
}

// proptest is a native-only dev-dependency.
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests;
