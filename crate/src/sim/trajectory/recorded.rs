//! A reference read from a record: the logged `yd` on the record's sample grid, with
//! its velocity and acceleration by central differences, so a logged experiment can be
//! run again in closed loop on a model of its stage.

use crate::error::{Error, Result};
use crate::sim::trajectory::{Phase, RefSample};

/// A sampled reference `yd[k]` at a uniform period.
#[derive(Debug, Clone, PartialEq)]
pub struct Recorded {
    yd_m: Vec<f64>,
    dt_s: f64,
}

impl Recorded {
    /// The reference `yd_m` logged every `dt_s` seconds.
    ///
    /// # Errors
    /// Fewer than 3 samples, a period that is not finite and positive, or a `yd` that
    /// is not finite (naming the sample).
    pub fn new(yd_m: Vec<f64>, dt_s: f64) -> Result<Self> {
        if yd_m.len() < 3 {
            return Err(Error::invalid(
                "yd",
                format!("{} samples; a reference needs at least 3", yd_m.len()),
            ));
        }
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(Error::invalid("yd", format!("sample period {dt_s} s must be finite and positive")));
        }
        if let Some(k) = yd_m.iter().position(|y| !y.is_finite()) {
            return Err(Error::invalid("yd", format!("sample {k} is not a finite number")));
        }
        Ok(Recorded { yd_m, dt_s })
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.yd_m.len()
    }

    /// Always false: a reference holds at least 3 samples.
    pub fn is_empty(&self) -> bool {
        self.yd_m.is_empty()
    }

    /// The logged position at sample `k`, clamped to the record (before it: the first
    /// sample; the loop's backward differences look before the start) \[m\].
    #[inline]
    pub fn yd_at(&self, k: isize) -> f64 {
        let last = self.yd_m.len() - 1;
        self.yd_m[(k.max(0) as usize).min(last)]
    }

    /// The reference at sample `k`: `yd[k]`, the central differences
    /// `(yd[k+1] - yd[k-1]) / 2 dt` and `(yd[k+1] - 2 yd[k] + yd[k-1]) / dt^2` (one-sided
    /// at the ends: the record is taken as resting outside itself). A sample where
    /// both are exactly zero is a rest ([`Phase::Dwell`]), any other is
    /// [`Phase::Moving`]. For a smooth reference both are within `dt^2 / 6` of the
    /// third and `dt^2 / 12` of the fourth derivative of the exact ones.
    #[inline]
    pub fn sample(&self, k: usize) -> RefSample {
        let k = k as isize;
        let (a, b, c) = (self.yd_at(k - 1), self.yd_at(k), self.yd_at(k + 1));
        let vd = (c - a) / (2.0 * self.dt_s);
        let ad = (c - 2.0 * b + a) / (self.dt_s * self.dt_s);
        let phase = if vd == 0.0 && ad == 0.0 { Phase::Dwell } else { Phase::Moving };
        RefSample { yd_m: b, vd_mps: vd, ad_mps2: ad, phase }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::trajectory::TrajectoryConfig;

    /// The known property: a sampled sweep read back gives the analytic reference's
    /// velocity and acceleration to the central differences' error.
    #[test]
    fn a_sampled_sweep_gives_back_its_velocity_and_acceleration() {
        let cfg = TrajectoryConfig::Sweep {
            start_m: -0.05,
            amplitude_m: 0.05,
            f_start_hz: 0.15,
            f_end_hz: 3.0,
            sweep_s: 4.0,
            dwell_s: 0.2,
        };
        let tr = cfg.build().expect("builds");
        let dt = 2e-4;
        let n = (tr.duration_s() / dt) as usize;
        let exact: Vec<RefSample> = (0..n).map(|k| tr.sample(k as f64 * dt)).collect();
        let rec = Recorded::new(exact.iter().map(|r| r.yd_m).collect(), dt).expect("valid");
        let (mut dv, mut da) = (0.0_f64, 0.0_f64);
        for k in 2..n - 2 {
            let (r, e) = (rec.sample(k), exact[k]);
            assert_eq!(r.yd_m, e.yd_m);
            // The sweep's acceleration steps at its start and end (17.8 m/s^2 at 3 Hz):
            // a difference across the step is off by about a dt / 4; skip those samples.
            if e.phase == exact[k - 1].phase && e.phase == exact[k + 1].phase {
                dv = dv.max((r.vd_mps - e.vd_mps).abs());
                da = da.max((r.ad_mps2 - e.ad_mps2).abs());
            }
        }
        // 3 Hz over 50 mm: yd''' <= 0.05 (6 pi)^3 = 334 m/s^3, dt^2/6 of it 2.2e-6 m/s.
        assert!(dv < 3e-6, "velocity off by {dv} m/s");
        assert!(da < 0.05, "acceleration off by {da} m/s^2");
        assert_eq!(rec.sample(0).phase, Phase::Dwell, "the sweep starts at rest");
        assert_eq!(rec.sample(n / 2).phase, Phase::Moving);
    }

    #[test]
    fn bad_references_are_refused_with_the_sample() {
        assert!(Recorded::new(vec![0.0, 1.0], 1e-3).is_err());
        assert!(Recorded::new(vec![0.0; 5], 0.0).is_err());
        let e = Recorded::new(vec![0.0, 0.0, f64::NAN, 0.0], 1e-3).expect_err("NaN");
        assert!(e.to_string().contains("sample 2"), "{e}");
    }
}
