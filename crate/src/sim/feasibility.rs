//! Can the amplifier drive the reference at all? The input a perfect controller would
//! need, computed before the run by inverse dynamics along the reference.
//!
//! With the carriage exactly on the reference (`x = yd`, `x' = yd'`, `x'' = yd''`), the
//! plant `m(t) x'' = u - f + D` needs `u = m(t) yd'' + f(yd, yd') - D(t, yd)`. Each force
//! comes from the rig's own effects (each one's law, [`crate::effects::Effect::step`], the same the
//! simulator integrates; the LuGre bristle is carried along the reference), so a payload,
//! an offset or a cogging force counts exactly as it will act. Random disturbances count
//! at zero. Where the largest `|u|` exceeds the amplifier's limit, no controller can
//! follow the reference: the run will saturate and its error figures say nothing about
//! the controller.

use serde::Serialize;

use crate::effects::{ForceInput, Role};
use crate::error::Result;
use crate::sim::run::SimConfig;

/// Below this fraction of the limit a run is feasible with room for feedback.
pub const HEADROOM_FRACTION: f64 = 0.9;

/// What the check concludes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FeasibilityVerdict {
    /// The reference needs less than 90 % of the limit.
    Feasible,
    /// It needs between 90 % and 100 %: little is left for feedback.
    Marginal,
    /// It needs more than the amplifier gives: the run will saturate.
    Infeasible,
    /// The rig has no amplifier limit.
    Unlimited,
}

/// The input the reference needs, at its largest.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Feasibility {
    /// The verdict.
    pub verdict: FeasibilityVerdict,
    /// Amplifier limit \[V\] (`None`: unlimited).
    pub limit_v: Option<f64>,
    /// Largest |u| the reference needs \[V\].
    pub peak_v: f64,
    /// When it is needed \[s\].
    pub at_t_s: f64,
    /// Its inertial part `m(t) yd''` \[V\].
    pub inertia_v: f64,
    /// Its friction part `f` \[V\].
    pub friction_v: f64,
    /// Its other forces, `-D` \[V\] (offset, cogging, disturbance, ...).
    pub other_v: f64,
    /// Reference acceleration there [m/s^2].
    pub accel_mps2: f64,
    /// Reference velocity there [m/s].
    pub speed_mps: f64,
    /// The moving mass there [V/(m/s^2)].
    pub mass_v_s2_per_m: f64,
    /// The largest |yd''| that would fit in 90 % of the limit with the same friction and
    /// other forces [m/s^2] (`None` without a limit or when friction alone exceeds it).
    pub amax_fitting_mps2: Option<f64>,
    /// One sentence for the user.
    pub message: String,
}

/// Runs the check on a configuration.
///
/// # Errors
/// When the configuration is invalid.
pub fn check(config: &SimConfig) -> Result<Feasibility> {
    config.validate()?;
    let traj = config.trajectory.build()?;
    let ts = config.sensor.sample_period_s();
    let n = config.sample_count();
    let rig = &config.rig;
    let m0 = rig.mass_v_s2_per_m;
    let mut states: Vec<_> = rig.effects.iter().map(|e| e.initial_state(ts)).collect();
    let thetas: Vec<Vec<f64>> = rig.effects.iter().map(|e| e.theta_vec(m0)).collect();
    let mut u_prev = 0.0;
    let mut best: Option<(f64, usize, [f64; 6])> = None;
    for k in 0..n {
        let t = k as f64 * ts;
        let r = traj.sample(t);
        let inp = ForceInput { t_s: t, x_m: r.yd_m, v_mps: r.vd_mps, u_v: u_prev, h_s: ts, inv_h: 1.0 / ts };
        let (mut friction, mut dist, mut mass) = (0.0, 0.0, m0);
        // Each effect's law, as the plant takes it (noise and delays left out).
        for ((e, st), theta) in rig.effects.iter().zip(states.iter_mut()).zip(&thetas) {
            match e.kind().role() {
                Role::Friction => friction += e.step(st, &inp, theta),
                Role::Force => dist -= e.step(st, &inp, theta),
                Role::Inertia => mass += e.step(st, &inp, theta),
                Role::Input => {}
            }
        }
        let inertia = mass * r.ad_mps2;
        let u = inertia + friction - dist;
        if !u.is_finite() {
            continue;
        }
        u_prev = u;
        if best.map_or(true, |(p, _, _)| u.abs() > p) {
            best = Some((u.abs(), k, [inertia, friction, -dist, r.ad_mps2, r.vd_mps, mass]));
        }
    }
    let (peak, k, [inertia, friction, other, accel, speed, mass]) =
        best.unwrap_or((0.0, 0, [0.0, 0.0, 0.0, 0.0, 0.0, m0]));
    let at = k as f64 * ts;
    let limit = rig.saturation_v;
    let verdict = match limit {
        None => FeasibilityVerdict::Unlimited,
        Some(l) if peak > l => FeasibilityVerdict::Infeasible,
        Some(l) if peak > HEADROOM_FRACTION * l => FeasibilityVerdict::Marginal,
        Some(_) => FeasibilityVerdict::Feasible,
    };
    let amax_fitting = limit.and_then(|l| {
        let rest = HEADROOM_FRACTION * l - (friction + other).abs();
        (rest > 0.0 && mass > 0.0).then_some(rest / mass)
    });
    // Magnitudes: the signs only say the direction of the move.
    let mut parts = format!(
        "inertia {:.2} V at {:.3} m/s², friction {:.2} V at {:.3} m/s",
        inertia.abs(),
        accel.abs(),
        friction.abs(),
        speed.abs()
    );
    if other.abs() >= 0.005 {
        parts += &format!(", other forces {:.2} V", other.abs());
    }
    let message = match (verdict, limit) {
        (FeasibilityVerdict::Infeasible, Some(l)) => format!(
            "Infeasible: the reference needs {peak:.2} V at t = {at:.3} s ({parts}), {:.0} % beyond the {l} V amplifier. No controller can follow it; the run will saturate.{}",
            (peak / l - 1.0) * 100.0,
            fitting_advice(amax_fitting)
        ),
        (FeasibilityVerdict::Marginal, Some(l)) => format!(
            "Marginal: the reference needs {peak:.2} V at t = {at:.3} s ({parts}), {:.0} % of the {l} V amplifier; little is left for feedback.{}",
            peak / l * 100.0,
            fitting_advice(amax_fitting)
        ),
        (FeasibilityVerdict::Feasible, Some(l)) => format!(
            "Feasible: the reference needs at most {peak:.2} V (t = {at:.3} s), {:.0} % of the {l} V amplifier.",
            peak / l * 100.0
        ),
        _ => format!("No amplifier limit: the reference needs at most {peak:.2} V (t = {at:.3} s)."),
    };
    Ok(Feasibility {
        verdict,
        limit_v: limit,
        peak_v: peak,
        at_t_s: at,
        inertia_v: inertia,
        friction_v: friction,
        other_v: other,
        accel_mps2: accel,
        speed_mps: speed,
        mass_v_s2_per_m: mass,
        amax_fitting_mps2: amax_fitting,
        message,
    })
}

fn fitting_advice(amax: Option<f64>) -> String {
    match amax {
        Some(a) => format!(" An acceleration up to {a:.1} m/s² fits in 90 % of the limit."),
        None => " Friction and the other forces alone take 90 % of the limit.".to_string(),
    }
}
