//! Point-to-point moves: the trapezoidal velocity profile and its jerk-limited
//! S-curve variant, planned once and sampled in O(1).

use crate::sim::trajectory::{Phase, RefSample};

/// A planned back-and-forth point-to-point profile. Each move is planned over the
/// positive distance `|d|` and mapped to the world by `start`, `end` and `sign`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Ptp {
    /// Start and target \[m\] and the direction of the first move (+-1).
    pub(super) start: f64,
    pub(super) end: f64,
    pub(super) sign: f64,
    /// Dwell after each move and cycle period `2 T + 2 dwell` \[s\].
    pub(super) dwell: f64,
    pub(super) period: f64,
    /// Durations \[s\]: jerk phase `Tj`, constant acceleration `Tc`, acceleration phase
    /// `Ta = 2 Tj + Tc`, cruise `Tv`, move `T = 2 Ta + Tv`.
    pub(super) t_j: f64,
    pub(super) t_c: f64,
    pub(super) t_a: f64,
    pub(super) t_v: f64,
    pub(super) t_move: f64,
    /// Jerk [m/s^3] (0 for the trapezoid), peak acceleration [m/s^2] and velocity [m/s].
    pub(super) jerk: f64,
    pub(super) a_peak: f64,
    pub(super) v_peak: f64,
    /// Distance \[m\] and velocity [m/s] at `Tj` and at `Tj + Tc`; distance at `Ta`.
    pub(super) p1: f64,
    pub(super) v1: f64,
    pub(super) p2: f64,
    pub(super) v2: f64,
    pub(super) p_acc: f64,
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
pub(super) fn rest(yd_m: f64) -> RefSample {
    RefSample { yd_m, vd_mps: 0.0, ad_mps2: 0.0, phase: Phase::Dwell }
}

impl Ptp {
    pub(super) fn new(start: f64, distance: f64, vmax: f64, amax: f64, jmax: Option<f64>, dwell: f64) -> Ptp {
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
    pub(super) fn sample(&self, tau: f64) -> RefSample {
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
