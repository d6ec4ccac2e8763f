//! Sanity checks on a measurement before anything is fitted to it: does the input
//! move, does the carriage move, do the signs give a positive mass and friction, and
//! do the units look like seconds, metres and volts.
//!
//! A fit always returns numbers. Fed a record whose input is all zero, whose position
//! has the wrong sign or is in millimetres, it returns a NaN mass ratio, a negative mass
//! or a mass 1000 times too small, and a verdict beside them. These checks stop first
//! and say what the data looks like instead, and what to change: each [`Finding`] is one
//! cause, with a message naming the column, the figure that gave it away and the fix.
//!
//! The sign check asks two things of a record read the right way round: the input's
//! net work over it is positive (friction only takes energy out; inertia, springs,
//! cogging and an offset over a return move give back what they take), and the base
//! fit's mass and friction are not negative. Both fail when x is flipped; a negative
//! mass alone is also what a closed loop's bias gives on a run with little
//! acceleration (the paper's slow runs), which is not refused.
//!
//! The unit checks are physical plausibility bounds of linear-motor stages, not exact
//! tests; each names the figure it found so a user can judge it:
//!
//! - speed up to [`MAX_SPEED_MPS`] and acceleration up to [`MAX_ACCEL_MPS2`] (stages
//!   run at a few m/s and 10-50 m/s^2, the fastest at about 10 m/s and 300 m/s^2);
//! - an encoder quantum up to [`MAX_QUANTUM_M`];
//! - with the force in volts (an amplifier command), |u| up to [`MAX_COMMAND_V`];
//! - in a presliding staircase, settled displacements up to
//!   [`MAX_PRESLIDING_M`] (bristles deflect by micrometres) and inputs up to
//!   [`MAX_PRESLIDING_INPUT_V`] (a friction level above an amplifier's range would never
//!   break away).

use crate::error::Result;
use crate::identify::data::measurement::Measurement;

use crate::identify::data::signals::Signals;
use crate::identify::{moving_samples, MIN_MOVING_SAMPLES};

pub use crate::identify::data::finding::*;

/// Range `max - min` of a column (0 when empty).
fn range(xs: &[f64]) -> f64 {
    let (lo, hi) = xs.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(*x), b.max(*x)));
    if hi >= lo {
        hi - lo
    } else {
        0.0
    }
}

/// Checks of the raw record alone: the input and the position move, and the input is
/// within an amplifier's range when `force_in_volts`.
pub fn check_record(m: &Measurement, force_in_volts: bool) -> Option<Finding> {
    let u_range = range(&m.u_v);
    let u0 = m.u_v.first().copied().unwrap_or(0.0);
    if u_range <= 1e-12 * (1.0 + u0.abs()) {
        return Some(Finding::InputStill { value: u0, samples: m.u_v.len() });
    }
    if range(&m.x_m) < STILL_POSITION_M {
        return Some(Finding::PositionStill {
            value_m: m.x_m.first().copied().unwrap_or(0.0),
            input_range: u_range,
        });
    }
    let peak = m.u_v.iter().fold(0.0_f64, |a, u| a.max(u.abs()));
    if force_in_volts && peak > MAX_COMMAND_V {
        return Some(Finding::InputInMillivolts { peak_v: peak });
    }
    if force_in_volts && peak < MIN_COMMAND_PEAK_V {
        return Some(Finding::InputTooSmallForVolts { peak_v: peak });
    }
    None
}

/// Checks of the filtered signals of a record that moves: plausible speed,
/// acceleration and quantum for metres, and a base fit whose mass and friction are
/// positive (skipped when too few samples move: [`crate::identify::check_motion`] says so).
/// `base` gives the unconstrained base fit of `s` (the identification's own, see
/// [`BaseFit`]); it is asked for only when the checks get that far, and `None`
/// (a base model that cannot be fitted) skips the checks that read it.
pub fn check_signals(s: &Signals, base: impl FnOnce() -> Option<BaseFit>) -> Option<Finding> {
    let moving: Vec<usize> = (0..s.len()).filter(|&k| s.moving[k]).collect();
    let peak = |col: &[f64]| moving.iter().fold(0.0_f64, |a, &k| a.max(col[k].abs()));
    let (v, a) = (peak(&s.v_mps), peak(&s.a_mps2));
    let coarse = s.quantum_m.is_some_and(|q| q > MAX_QUANTUM_M);
    if v > MAX_SPEED_MPS || a > MAX_ACCEL_MPS2 || coarse {
        return Some(Finding::PositionInMillimetres {
            travel_m: s.range_m(),
            peak_speed_mps: v,
            peak_accel_mps2: a,
            quantum_m: s.quantum_m,
        });
    }
    if moving_samples(s) < MIN_MOVING_SAMPLES {
        return None;
    }
    let f = base()?;
    // Net negative work by the input (friction dissipates, inertia and conservative
    // forces give back what they take), and a negative force that carries a real share
    // of the input: the sign is no accident. A negative mass alone can be a closed
    // loop's bias on a run with little acceleration; the work tells the two apart.
    let work: f64 = s.u_v.iter().zip(&s.v_mps).map(|(u, v)| u * v).sum();
    let gross: f64 = s.u_v.iter().zip(&s.v_mps).map(|(u, v)| (u * v).abs()).sum();
    let work_share = if gross > 0.0 { work / gross } else { 0.0 };
    if work_share < -NEGATIVE_WORK_SHARE && f.share.iter().any(|sh| *sh < -SIGNIFICANT_SHARE) {
        return Some(Finding::AgainstTheModel {
            work_share,
            mass: f.coef[0],
            viscous: f.coef[1],
            coulomb: f.coef[2],
        });
    }
    if f.fit_percent < MIN_BASE_FIT_PERCENT {
        return Some(Finding::InputUnrelated { fit_percent: f.fit_percent });
    }
    None
}

/// Every check of a record about to be fitted, `s` being its filtered signals.
/// `force_in_volts`: u is an amplifier command in volts (the default); false when the
/// file declares another unit (newtons), which lifts the amplifier-range check.
/// `base` gives the base fit of `s` as [`check_signals`] asks for it (at most once);
/// `fit_base` fits the base model to other signals (the record with u and x traded,
/// when a finding may have that simpler cause).
///
/// # Errors
/// The first [`Finding`], as an [`crate::Error::InvalidValue`] naming the column.
pub fn check_measurement(
    m: &Measurement,
    s: &Signals,
    force_in_volts: bool,
    base: impl FnOnce() -> Option<BaseFit>,
    fit_base: impl Fn(&Signals) -> Option<BaseFit>,
) -> Result<()> {
    let Some(found) = check_record(m, force_in_volts).or_else(|| check_signals(s, base)) else {
        return Ok(());
    };
    // A finding about how u and x relate may have a simpler cause: the columns swapped.
    let relational = matches!(
        found,
        Finding::PositionInMillimetres { .. }
            | Finding::AgainstTheModel { .. }
            | Finding::InputUnrelated { .. }
            | Finding::InputTooSmallForVolts { .. }
    );
    if relational {
        if let Some(fit_percent) = swapped_fit_percent(m, s.cutoff_hz, fit_base) {
            return Err(Finding::Swapped { fit_percent }.to_error());
        }
    }
    Err(found.to_error())
}

/// The base model's fit [%] with u and x traded, when that record passes every check
/// of [`check_signals`] (`None` otherwise); `fit_base` fits it (once).
fn swapped_fit_percent(
    m: &Measurement,
    cutoff_hz: f64,
    fit_base: impl Fn(&Signals) -> Option<BaseFit>,
) -> Option<f64> {
    let s = crate::identify::data::signals::prepare(&m.t_s, &m.x_m, &m.u_v, cutoff_hz).ok()?;
    let mut fitted = None;
    let finding = check_signals(&s, || {
        fitted = fit_base(&s);
        fitted
    });
    if finding.is_some() || moving_samples(&s) < MIN_MOVING_SAMPLES {
        return None;
    }
    fitted.map(|f| f.fit_percent).filter(|p| *p >= 50.0)
}

/// What the sign checks read of the unconstrained base fit `u = m a + B v + Fc Sf(v)`
/// on the moving samples: the identification's base fit before its projection onto
/// the sign bounds (`identify::model::Unconstrained`), so the record is checked
/// against the very fit the diagnosis starts from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseFit {
    /// Mass [V s^2/m], viscous [V s/m], Coulomb \[V\].
    pub coef: [f64; 3],
    /// Each force's RMS as a signed share of the input's RMS spread.
    pub share: [f64; 3],
    /// Share of the input's spread explained [%].
    pub fit_percent: f64,
}

/// One level of a step record, as [`check_steps`] reads it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelReading {
    /// Input \[V\].
    pub u_v: f64,
    /// Displacement from the preceding zero level \[m\].
    pub displacement_m: f64,
    /// Whether the carriage came to rest at this level.
    pub settled: bool,
}

/// Checks the levels of a presliding staircase, a displacement counting when it is
/// above the noise allowance `visible_m`: they give way along their input (every
/// level), by micrometres, at inputs an amplifier gives when `force_in_volts` (the
/// settled ones; past break-away the carriage may run far at any input).
pub fn check_steps(levels: &[LevelReading], visible_m: f64, force_in_volts: bool) -> Option<Finding> {
    let visible: Vec<&LevelReading> =
        levels.iter().filter(|l| l.u_v != 0.0 && l.displacement_m.abs() > visible_m).collect();
    let against: Vec<&&LevelReading> = visible.iter().filter(|l| l.u_v * l.displacement_m < 0.0).collect();
    if !visible.is_empty() && 2 * against.len() > visible.len() {
        let worst = against.iter().max_by(|p, q| p.displacement_m.abs().total_cmp(&q.displacement_m.abs()));
        return worst.map(|w| Finding::StepsAgainstInput {
            visible: visible.len(),
            against: against.len(),
            example: (w.displacement_m, w.u_v),
        });
    }
    let settled: Vec<&&LevelReading> = visible.iter().filter(|l| l.settled).collect();
    if let Some(far) = settled.iter().max_by(|p, q| p.displacement_m.abs().total_cmp(&q.displacement_m.abs()))
    {
        if far.displacement_m.abs() > MAX_PRESLIDING_M {
            return Some(Finding::StepsTooFar { largest_m: far.displacement_m.abs(), u_v: far.u_v });
        }
    }
    let top = settled.iter().fold(0.0_f64, |a, l| a.max(l.u_v.abs()));
    if force_in_volts && top > MAX_PRESLIDING_INPUT_V {
        return Some(Finding::StepsInputTooLarge { top_v: top });
    }
    let peak = levels.iter().fold(0.0_f64, |a, l| a.max(l.u_v.abs()));
    if force_in_volts && peak > MAX_COMMAND_V {
        return Some(Finding::InputInMillivolts { peak_v: peak });
    }
    if force_in_volts && peak < MIN_COMMAND_PEAK_V {
        return Some(Finding::InputTooSmallForVolts { peak_v: peak });
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn level(u_v: f64, displacement_m: f64) -> LevelReading {
        LevelReading { u_v, displacement_m, settled: true }
    }

    /// A staircase that settles at `u / 5000 V/m` on each side.
    fn springy(scale_x: f64, scale_u: f64) -> Vec<LevelReading> {
        (1..=7)
            .flat_map(|k| [k as f64 * 0.01, -(k as f64) * 0.01])
            .map(|u| level(u * scale_u, u / 5000.0 * scale_x))
            .collect()
    }

    #[test]
    fn a_spring_that_gives_way_along_its_input_passes() {
        assert_eq!(check_steps(&springy(1.0, 1.0), 20e-9, true), None);
    }

    #[test]
    fn each_contradiction_of_a_staircase_is_its_own_finding() {
        let against = check_steps(&springy(-1.0, 1.0), 20e-9, true);
        assert!(
            matches!(against, Some(Finding::StepsAgainstInput { visible: 14, against: 14, .. })),
            "{against:?}"
        );
        let far = check_steps(&springy(1e3, 1.0), 20e-9, true);
        assert!(matches!(far, Some(Finding::StepsTooFar { .. })), "{far:?}");
        let mv = check_steps(&springy(1.0, 1e3), 20e-9, true);
        assert!(matches!(mv, Some(Finding::StepsInputTooLarge { .. })), "{mv:?}");
        assert_eq!(check_steps(&springy(1.0, 1e3), 20e-9, false), None, "70 N is a plausible force");
        // Past break-away a level may run far: only settled levels are held to micrometres.
        let mut runaway = springy(1.0, 1.0);
        runaway.push(LevelReading { u_v: 0.08, displacement_m: 0.01, settled: false });
        assert_eq!(check_steps(&runaway, 20e-9, true), None);
    }

    #[test]
    fn a_staircase_of_positions_in_the_u_column_reads_as_swapped() {
        let swapped: Vec<LevelReading> = (1..=5).map(|k| level(k as f64 * 1e-6, 0.05)).collect();
        let f = check_steps(&swapped, 20e-9, true).expect("a finding");
        assert!(f.message().contains("u and x swapped"), "{f}");
    }

    #[test]
    fn every_finding_names_its_column_and_prints_finite_figures() {
        let all = [
            Finding::InputStill { value: 0.0, samples: 300 },
            Finding::PositionStill { value_m: 0.01, input_range: 2.0 },
            Finding::InputUnrelated { fit_percent: -3.0 },
            Finding::Swapped { fit_percent: 99.0 },
            Finding::AgainstTheModel { work_share: -0.4, mass: -0.2, viscous: 0.1, coulomb: -0.1 },
            Finding::PositionInMillimetres {
                travel_m: 8.0,
                peak_speed_mps: 75.0,
                peak_accel_mps2: 1400.0,
                quantum_m: Some(5e-4),
            },
            Finding::InputInMillivolts { peak_v: 300.0 },
            Finding::InputTooSmallForVolts { peak_v: 1.5e-3 },
            Finding::SampleRateTooLow { rate_hz: 5.0, cutoff_hz: 50.0 },
            Finding::StepsAgainstInput { visible: 4, against: 4, example: (-2e-6, 0.01) },
            Finding::StepsTooFar { largest_m: 0.02, u_v: 0.07 },
            Finding::StepsInputTooLarge { top_v: 70.0 },
        ];
        for f in &all {
            let text = f.to_string();
            assert!(text.starts_with("data"), "{text}");
            assert!(!text.contains("NaN") && !text.contains(" inf"), "{text}");
            assert!(text.len() < 600, "{} characters: {text}", text.len());
        }
    }

    #[test]
    fn the_base_fit_reads_the_signs_of_an_exact_model() {
        // u = m a + B v + Fc Sf(v) on a two-tone motion: positive, and negative with x
        // flipped.
        let dt = 2e-4;
        let t: Vec<f64> = (0..20_000).map(|k| k as f64 * dt).collect();
        let w = std::f64::consts::TAU;
        let x: Vec<f64> = t.iter().map(|t| 0.02 * (w * t).sin() + 0.005 * (3.3 * w * t).sin()).collect();
        let v: Vec<f64> =
            t.iter().map(|t| 0.02 * w * (w * t).cos() + 0.005 * 3.3 * w * (3.3 * w * t).cos()).collect();
        let a: Vec<f64> = t
            .iter()
            .map(|t| -0.02 * w * w * (w * t).sin() - 0.005 * (3.3 * w).powi(2) * (3.3 * w * t).sin())
            .collect();
        let u: Vec<f64> =
            (0..t.len()).map(|k| 0.2 * a[k] + 0.25 * v[k] + 0.1 * (v[k] / 1e-4).tanh()).collect();
        let base = |s: &Signals| crate::identify::session::fit_base(s, 5);
        let s = crate::identify::data::signals::prepare(&t, &u, &x, 50.0).expect("prepares");
        assert_eq!(check_signals(&s, || base(&s)), None);
        let f = base(&s).expect("fits");
        assert!((f.coef[0] / 0.2 - 1.0).abs() < 0.02, "mass {:?}", f.coef);
        let flipped: Vec<f64> = x.iter().map(|x| -x).collect();
        let s = crate::identify::data::signals::prepare(&t, &u, &flipped, 50.0).expect("prepares");
        assert!(
            matches!(check_signals(&s, || base(&s)), Some(Finding::AgainstTheModel { mass, .. }) if mass < 0.0)
        );
    }
}
