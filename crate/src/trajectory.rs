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

/// A planned back-and-forth point-to-point profile. Each move is planned over the
/// positive distance `|d|` and mapped to the world by `start`, `end` and `sign`.
#[derive(Debug, Clone, Copy)]
struct Ptp {
    /// Start and target \[m\] and the direction of the first move (+-1).
    start: f64,
    end: f64,
    sign: f64,
    /// Dwell after each move and cycle period `2 T + 2 dwell` \[s\].
    dwell: f64,
    period: f64,
    /// Durations \[s\]: jerk phase `Tj`, constant acceleration `Tc`, acceleration phase
    /// `Ta = 2 Tj + Tc`, cruise `Tv`, move `T = 2 Ta + Tv`.
    t_j: f64,
    t_c: f64,
    t_a: f64,
    t_v: f64,
    t_move: f64,
    /// Jerk [m/s^3] (0 for the trapezoid), peak acceleration [m/s^2] and velocity [m/s].
    jerk: f64,
    a_peak: f64,
    v_peak: f64,
    /// Distance \[m\] and velocity [m/s] at `Tj` and at `Tj + Tc`; distance at `Ta`.
    p1: f64,
    v1: f64,
    p2: f64,
    v2: f64,
    p_acc: f64,
}

/// `(Tj, Tc, ap)` to reach `vp` from rest under limits `a`, `j` (`None`: infinite jerk).
fn accel_times(vp: f64, a: f64, j: Option<f64>) -> (f64, f64, f64) {
    match j {
        None => (0.0, vp / a, a),
        Some(j) if vp * j >= a * a => (a / j, (vp / a - a / j).max(0.0), a),
        Some(j) => {
            let t_j = (vp / j).sqrt();
            (t_j, 0.0, j * t_j)
        }
    }
}

/// The rest state at `yd_m` \[m\].
fn rest(yd_m: f64) -> RefSample {
    RefSample { yd_m, vd_mps: 0.0, ad_mps2: 0.0, phase: Phase::Dwell }
}

impl Ptp {
    fn new(start: f64, distance: f64, vmax: f64, amax: f64, jmax: Option<f64>, dwell: f64) -> Ptp {
        let dist = distance.abs();
        let (t_j, t_c, _) = accel_times(vmax, amax, jmax);
        let cruise = dist >= vmax * (2.0 * t_j + t_c);
        let v_peak = match jmax {
            _ if cruise => vmax,
            None => (dist * amax).sqrt().min(vmax),
            Some(j) => {
                // vp^2 + vp a^2/j - d a = 0 when the peak acceleration is reached
                // (stable root), else d = 2 vp sqrt(vp / j).
                let b = amax * amax / j;
                let va = 2.0 * dist * amax / (b + (b * b + 4.0 * dist * amax).sqrt());
                let vp = if va * j >= amax * amax { va } else { libm::cbrt(dist * dist * j / 4.0) };
                vp.min(vmax)
            }
        };
        let (t_j, t_c, a_peak) = accel_times(v_peak, amax, jmax);
        let jerk = jmax.unwrap_or(0.0);
        let v1 = 0.5 * jerk * t_j * t_j;
        let mut p = Ptp {
            start,
            end: start + distance,
            sign: if distance < 0.0 { -1.0 } else { 1.0 },
            dwell,
            period: 0.0,
            t_j,
            t_c,
            t_a: 2.0 * t_j + t_c,
            t_v: 0.0,
            t_move: 0.0,
            jerk,
            a_peak,
            v_peak,
            p1: v1 * t_j / 3.0,
            v1,
            p2: v1 * t_j / 3.0 + (v1 + 0.5 * a_peak * t_c) * t_c,
            v2: v1 + a_peak * t_c,
            p_acc: 0.0,
        };
        p.p_acc = p.accel(p.t_a).0;
        if cruise {
            p.t_v = ((dist - 2.0 * p.p_acc) / v_peak).max(0.0);
        }
        p.t_move = 2.0 * p.t_a + p.t_v;
        p.period = 2.0 * p.t_move + 2.0 * dwell;
        p
    }

    /// Distance \[m\], velocity and acceleration at `tau` \[s\] into the acceleration phase.
    #[inline]
    fn accel(&self, tau: f64) -> (f64, f64, f64) {
        let tau = tau.max(0.0).min(self.t_a);
        let (j, ap) = (self.jerk, self.a_peak);
        if tau < self.t_j {
            (j * tau * tau * tau / 6.0, 0.5 * j * tau * tau, j * tau)
        } else if tau < self.t_j + self.t_c {
            let u = tau - self.t_j;
            (self.p1 + (self.v1 + 0.5 * ap * u) * u, self.v1 + ap * u, ap)
        } else {
            let u = tau - self.t_j - self.t_c;
            let p = self.p2 + (self.v2 + (0.5 * ap - j * u / 6.0) * u) * u;
            (p, self.v2 + (ap - 0.5 * j * u) * u, ap - j * u)
        }
    }

    /// The outgoing move at `t` in `[0, T]`: `(p, v, a, phase)` in the move's frame,
    /// `p` measured from the start (Accel, Cruise) or back from the target (Decel).
    #[inline]
    fn eval(&self, t: f64) -> (f64, f64, f64, Phase) {
        if t < self.t_a {
            let (p, v, a) = self.accel(t);
            (p, v, a, Phase::Accel)
        } else if t < self.t_a + self.t_v {
            let p = self.p_acc + self.v_peak * (t - self.t_a);
            (p, self.v_peak, 0.0, Phase::Cruise)
        } else {
            let (p, v, a) = self.accel(self.t_move - t);
            (p, v, -a, Phase::Decel)
        }
    }

    /// The reference at `tau` \[s\] into a cycle.
    #[inline]
    fn sample(&self, tau: f64) -> RefSample {
        let t_move = self.t_move;
        let (back, u) = if tau < t_move {
            (false, tau)
        } else if tau < t_move + self.dwell {
            return rest(self.end);
        } else if tau < 2.0 * t_move + self.dwell {
            // The way back is the way out reversed in time.
            (true, t_move - (tau - t_move - self.dwell))
        } else {
            return rest(self.start);
        };
        let (p, v, a, phase) = self.eval(u);
        let yd_m = match phase {
            Phase::Decel => self.end - self.sign * p,
            _ => self.start + self.sign * p,
        };
        let (vd_mps, phase) = match (back, phase) {
            (false, ph) => (self.sign * v, ph),
            (true, Phase::Accel) => (-self.sign * v, Phase::Decel),
            (true, Phase::Decel) => (-self.sign * v, Phase::Accel),
            (true, ph) => (-self.sign * v, ph),
        };
        RefSample { yd_m, vd_mps, ad_mps2: self.sign * a, phase }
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

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A point-to-point config from -0.2 m: a trapezoid when `j` is `None`, else an S-curve.
    fn ptp(d: f64, v: f64, a: f64, j: Option<f64>, w: f64, n: u32) -> TrajectoryConfig {
        let (start_m, distance_m, vmax_mps, amax_mps2, dwell_s, cycles) = (-0.2, d, v, a, w, n);
        match j {
            None => TrajectoryConfig::Trapezoid { start_m, distance_m, vmax_mps, amax_mps2, dwell_s, cycles },
            Some(jmax_mps3) => TrajectoryConfig::SCurve {
                start_m,
                distance_m,
                vmax_mps,
                amax_mps2,
                jmax_mps3,
                dwell_s,
                cycles,
            },
        }
    }

    #[test]
    fn sweep_starts_and_ends_at_rest_with_consistent_derivatives() {
        let c = TrajectoryConfig::Sweep {
            start_m: -0.04,
            amplitude_m: 0.04,
            f_start_hz: 0.2,
            f_end_hz: 3.0,
            sweep_s: 10.0,
            dwell_s: 0.5,
        };
        let tr = c.build().unwrap();
        let end = tr.duration_s() - 0.5;
        for t in [0.0, 0.3, end + 1e-9, tr.duration_s()] {
            let s = tr.sample(t);
            assert!(s.yd_m == -0.04 && s.vd_mps == 0.0, "rest at {t}: {s:?}");
        }
        let just_before = tr.sample(end - 1e-7);
        assert!(just_before.vd_mps.abs() < 1e-4 && (just_before.yd_m + 0.04).abs() < 1e-9, "{just_before:?}");
        let h = 1e-6;
        for k in 1..200 {
            let t = 0.5 + k as f64 * 0.05;
            let (a, b) = (tr.sample(t - h), tr.sample(t + h));
            let s = tr.sample(t);
            assert!(close((b.yd_m - a.yd_m) / (2.0 * h), s.vd_mps, 1e-6), "v at {t}");
            assert!(close((b.vd_mps - a.vd_mps) / (2.0 * h), s.ad_mps2, 1e-4), "a at {t}");
            assert!(s.yd_m >= -0.04 - 1e-12 && s.yd_m <= 0.04 + 1e-12);
        }
        assert_eq!(c.span_m(), (-0.04, 0.04));
    }

    fn sine(center_m: f64, amplitude_m: f64, freq_hz: f64, cycles: u32) -> TrajectoryConfig {
        TrajectoryConfig::Sine { center_m, amplitude_m, freq_hz, cycles }
    }

    fn close(x: f64, y: f64, tol: f64) -> bool {
        (x - y).abs() <= tol
    }

    /// Checks limits, continuity, phase labels, targets and derivatives.
    fn check(c: &TrajectoryConfig) -> (Trajectory, Ptp) {
        let tr = c.build().unwrap();
        let Params::Ptp(start, _, vmax, amax, jmax, dwell, cycles) = c.params() else {
            panic!("not point-to-point")
        };
        let Kind::PointToPoint(p) = tr.kind else { panic!("not point-to-point") };
        let (n, scale, jmax) = (20_000, start.abs().max(p.end.abs()), jmax.unwrap_or(f64::INFINITY));
        let dt = tr.duration_s() * 1.02 / n as f64;
        let lip = |rate: f64, floor: f64| rate * dt * (1.0 + 1e-9) + floor;
        let mut prev = tr.sample(0.0);
        for i in 1..=n {
            let s = tr.sample(i as f64 * dt);
            assert!(s.vd_mps.abs() <= vmax * (1.0 + 1e-12), "{s:?}");
            assert!(s.ad_mps2.abs() <= amax * (1.0 + 1e-12), "{s:?}");
            assert!(close(s.yd_m, prev.yd_m, lip(vmax, 1e-15 * scale)));
            assert!(close(s.vd_mps, prev.vd_mps, lip(amax, 1e-12 * vmax)));
            assert!(close(s.ad_mps2, prev.ad_mps2, lip(jmax, 1e-12 * amax)));
            match s.phase {
                Phase::Cruise => assert_eq!(s.vd_mps.abs(), vmax),
                Phase::Dwell => assert!(s.vd_mps == 0.0 && s.ad_mps2 == 0.0),
                Phase::Accel => assert!(s.vd_mps * s.ad_mps2 >= 0.0, "{s:?}"),
                Phase::Decel => assert!(s.vd_mps * s.ad_mps2 <= 0.0, "{s:?}"),
                Phase::Moving => panic!("moving in a point-to-point profile"),
            }
            prev = s;
        }
        // Each move lands at its target (approached from inside the move).
        let (tol, eps) = (1e-12 * scale.max((p.end - start).abs()), p.t_move * 1e-13);
        for t0 in (0..cycles).map(|k| f64::from(k) * p.period) {
            let (out, back) = (t0 + p.t_move - eps, t0 + 2.0 * p.t_move + dwell - eps);
            assert!(close(tr.sample(out).yd_m, p.end, tol));
            assert!(close(tr.sample(back).yd_m, start, tol));
            assert_eq!(tr.sample(t0 + p.t_move).yd_m, p.end);
        }
        assert_eq!(tr.sample(tr.duration_s()), rest(start));
        assert_eq!(tr.sample(-1.0), tr.sample(0.0));
        // Central differences, skipping phase changes (where yd'' may jump).
        let (h, e) = (p.t_move * 1e-6, 4.0 * f64::EPSILON);
        let v_tol = 1e-6 * vmax + p.jerk * h * h + e * scale / h;
        let a_tol = 1e-6 * amax + p.jerk * h + e * vmax / h;
        for i in 0..3000 {
            let t = tr.duration_s() * (i as f64 + 0.37) / 3000.0;
            let (m, s0, s1) = (tr.sample(t), tr.sample(t - h), tr.sample(t + h));
            let v_num = (s1.yd_m - s0.yd_m) / (2.0 * h);
            let a_num = (s1.vd_mps - s0.vd_mps) / (2.0 * h);
            let same = s0.phase == s1.phase;
            assert!(!same || close(v_num, m.vd_mps, v_tol), "t {t}: {v_num} vs {m:?}");
            assert!(!same || close(a_num, m.ad_mps2, a_tol), "t {t}: {a_num} vs {m:?}");
        }
        (tr, p)
    }

    fn has_cruise(tr: &Trajectory) -> bool {
        (0..10_000).any(|i| tr.sample(tr.duration_s() * i as f64 / 1e4).phase == Phase::Cruise)
    }

    #[test]
    fn paper_trapezoid_duration_and_phases() {
        let (tr, _) = check(&TrajectoryConfig::default());
        let t_move = 0.4 / 2.0 + 2.0 / 45.0; // d / v + v / a
        assert!(close(tr.duration_s(), 2.0 * (2.0 * t_move + 0.6), 1e-12));
        let s = tr.sample(0.05);
        assert!(close(s.yd_m, -0.1 - 2.0 / 45.0, 1e-15));
        assert!(s.vd_mps == 2.0 && s.phase == Phase::Cruise);
        let back = tr.sample(t_move + 0.3 + 0.01);
        assert!(back.vd_mps < 0.0 && back.ad_mps2 < 0.0 && back.phase == Phase::Accel);
        assert_eq!(tr.sample(t_move + 0.1).phase, Phase::Dwell);
        assert_eq!(tr.sample(f64::NAN), tr.sample(0.0));
        assert_eq!(tr.config(), &TrajectoryConfig::default());
    }

    #[test]
    fn low_speed_moves_are_accurate() {
        let (tr, _) = check(&ptp(0.001, 0.0002, 0.005, None, 0.5, 2));
        assert!(has_cruise(&tr));
        assert!(close(tr.duration_s(), 2.0 * (2.0 * (5.0 + 0.04) + 1.0), 1e-12));
        check(&ptp(-0.001, 0.0002, 0.005, Some(0.1), 0.5, 1));
    }

    #[test]
    fn triangular_when_distance_short() {
        let (tr, p) = check(&ptp(0.05, 2.0, 45.0, None, 0.0, 1)); // 0.05 < v^2 / a
        assert!(!has_cruise(&tr) && p.t_v == 0.0);
        assert!(close(p.v_peak, (0.05f64 * 45.0).sqrt(), 1e-15));
        assert!(close(tr.duration_s(), 4.0 * p.v_peak / 45.0, 1e-12));
    }

    #[test]
    fn negative_distance_mirrors() {
        let pos = check(&ptp(0.3, 1.0, 20.0, Some(900.0), 0.2, 2)).0;
        let neg = check(&ptp(-0.3, 1.0, 20.0, Some(900.0), 0.2, 2)).0;
        assert_eq!(pos.duration_s(), neg.duration_s());
        for t in (0..1000).map(|i| i as f64 * 2e-3) {
            let (p, n) = (pos.sample(t), neg.sample(t));
            assert!(close(p.yd_m + 0.2, -(n.yd_m + 0.2), 1e-15) && p.phase == n.phase);
            assert!(p.vd_mps == -n.vd_mps && p.ad_mps2 == -n.ad_mps2);
        }
    }

    #[test]
    fn scurve_plans() {
        let (tr, p) = check(&ptp(0.4, 2.0, 45.0, Some(2000.0), 0.1, 2));
        let t_move = 0.2 + 2.0 / 45.0 + 45.0 / 2000.0; // d / v + v / a + a / j
        assert!(close(tr.duration_s(), 2.0 * (2.0 * t_move + 0.2), 1e-12));
        assert!(has_cruise(&tr) && p.t_j > 0.0 && p.t_c > 0.0);
        // Short: vmax not reached, amax still reached.
        let (tr, p) = check(&ptp(0.05, 2.0, 45.0, Some(2000.0), 0.1, 2));
        assert!(!has_cruise(&tr) && p.v_peak < 2.0 && p.a_peak == 45.0 && p.t_c > 0.0);
        let d = p.v_peak * (p.v_peak / 45.0 + 45.0 / 2000.0);
        assert!(close(d, 0.05, 1e-15));
        // Very short: neither reached.
        let (_, p) = check(&ptp(1e-4, 2.0, 45.0, Some(2000.0), 0.1, 2));
        assert!(p.a_peak < 45.0 && p.t_c == 0.0 && p.t_v == 0.0);
        let d = 2.0 * p.v_peak * (p.v_peak / 2000.0).sqrt();
        assert!(close(d, 1e-4, 1e-15));
        // vmax reached before amax: cruise with a reduced peak acceleration.
        let (_, p) = check(&ptp(0.4, 0.5, 45.0, Some(2000.0), 0.1, 2));
        assert!(p.v_peak == 0.5 && p.a_peak < 45.0 && p.t_v > 0.0);
    }

    #[test]
    fn scurve_with_huge_jerk_is_the_trapezoid() {
        for d in [0.4, 0.05] {
            let t = ptp(d, 2.0, 45.0, None, 0.1, 2).build().unwrap();
            let s = ptp(d, 2.0, 45.0, Some(1e12), 0.1, 2).build().unwrap();
            assert!(close(t.duration_s(), s.duration_s(), 1e-9));
            for (a, b) in (0..1000).map(|i| (t.sample(i as f64 * 1e-3), s.sample(i as f64 * 1e-3))) {
                assert!(close(a.yd_m, b.yd_m, 1e-9) && close(a.vd_mps, b.vd_mps, 1e-6));
            }
        }
    }

    #[test]
    fn sine_derivatives_and_duration() {
        let c = sine(0.1, 0.05, 2.0, 3);
        let tr = c.build().unwrap();
        assert_eq!((tr.duration_s(), c.span_m()), (1.5, (0.1 - 0.05, 0.1 + 0.05)));
        let h = 1e-6;
        for t in (1..300).map(|i| 1.5 * i as f64 / 300.0 - 2e-3) {
            let (m, s0, s1) = (tr.sample(t), tr.sample(t - h), tr.sample(t + h));
            assert_eq!(m.phase, Phase::Moving);
            assert!(close((s1.yd_m - s0.yd_m) / (2.0 * h), m.vd_mps, 1e-6));
            assert!(close((s1.vd_mps - s0.vd_mps) / (2.0 * h), m.ad_mps2, 1e-5));
        }
        // A soft start: at rest at the lower turning point, the velocity continuous.
        let start = tr.sample(0.0);
        assert!(close(start.yd_m, 0.05, 1e-15) && start.vd_mps == 0.0, "{start:?}");
        let omega = 2.0 * std::f64::consts::TAU;
        assert!(tr.sample(1e-4).vd_mps.abs() <= 0.05 * omega * omega * 1e-4, "v grows as A w^2 t");
        let peak = tr.sample(0.25);
        assert!(close(peak.yd_m, 0.15, 1e-15) && close(peak.vd_mps, 0.0, 1e-12));
        // It ends at rest where it started: no velocity step at the end either.
        assert!(tr.sample(1.5 - 1e-9).vd_mps.abs() < 1e-6);
        assert_eq!(tr.sample(1.5), rest(0.05));
    }

    #[test]
    fn validation_names_the_field() {
        let mut bad_start = TrajectoryConfig::default();
        if let TrajectoryConfig::Trapezoid { start_m, .. } = &mut bad_start {
            *start_m = f64::NAN;
        }
        let (nan, inf) = (f64::NAN, f64::INFINITY);
        for (c, want) in [
            (ptp(0.4, 0.0, 45.0, None, 0.3, 2), "vmax_mps"),
            (ptp(0.4, 2.0, nan, None, 0.3, 2), "amax_mps2"),
            (ptp(0.4, 2.0, 45.0, None, 0.3, 0), "cycles"),
            (ptp(0.0, 2.0, 45.0, None, 0.3, 2), "distance_m"),
            (ptp(inf, 2.0, 45.0, None, 0.3, 2), "distance_m"),
            (ptp(0.4, 2.0, 45.0, None, -0.1, 2), "dwell_s"),
            (ptp(0.4, 2.0, 45.0, Some(-1.0), 0.3, 2), "jmax_mps3"),
            (ptp(0.4, 2.0, 45.0, Some(1.0), nan, 2), "dwell_s"),
            (ptp(1e10, 1e-300, 45.0, None, 0.3, 2), ""), // duration overflows
            (ptp(5e-324, 2.0, 1e-300, None, 0.0, 1), ""), // duration underflows
            (bad_start, "start_m"),
            (sine(nan, 0.1, 1.0, 1), "center_m"),
            (sine(0.0, 0.0, 1.0, 1), "amplitude_m"),
            (sine(0.0, 0.1, 0.0, 1), "freq_hz"),
            (sine(0.0, 0.1, 1.0, 0), "cycles"),
        ] {
            let Err(Error::InvalidValue { field, .. }) = c.build() else { panic!("{c:?}") };
            let want = if want.is_empty() { "trajectory".into() } else { format!("trajectory.{want}") };
            assert_eq!(field, want);
        }
    }

    #[test]
    fn serde_round_trip_with_type_tag() {
        let s_curve = ptp(-0.1, 1.0, 10.0, Some(500.0), 0.0, 1);
        let all = [TrajectoryConfig::default(), s_curve.clone()];
        for c in all.into_iter().chain([sine(0.0, 0.1, 1.0, 2)]) {
            let json = serde_json::to_string(&c).unwrap();
            assert_eq!(serde_json::from_str::<TrajectoryConfig>(&json).unwrap(), c);
        }
        let s = serde_json::to_string(&s_curve).unwrap();
        assert!(s.starts_with(r#"{"type":"s-curve","start_m":-0.2,"#), "{s}");
        let json = r#"{"type":"trapezoid","start_m":-0.2,"distance_m":0.4,"vmax_mps":2,
            "amax_mps2":45,"dwell_s":0.3,"cycles":2}"#;
        let parsed: TrajectoryConfig = serde_json::from_str(json).unwrap();
        assert_eq!(parsed, TrajectoryConfig::default());
        let cruise = serde_json::to_string(&Phase::Cruise).unwrap();
        assert_eq!(cruise, r#""cruise""#);
        use Phase::*;
        assert_eq!([Accel, Cruise, Decel, Dwell, Moving].map(Phase::code), [0.0, 1.0, 2.0, 3.0, 4.0]);
        assert!(Phase::Moving.is_motion() && !Phase::Dwell.is_motion());
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        #[test]
        fn moves_land_and_respect_limits(
            ld in -4.0f64..0.0, neg in any::<bool>(), lv in -4.0f64..0.5,
            la in -3.0f64..2.0, lj in -1.0f64..6.0, s_curve in any::<bool>(),
        ) {
            let d = if neg { -(10f64.powf(ld)) } else { 10f64.powf(ld) };
            let j = if s_curve { Some(10f64.powf(lj)) } else { None };
            check(&ptp(d, 10f64.powf(lv), 10f64.powf(la), j, 0.05, 2));
        }
    }
}
