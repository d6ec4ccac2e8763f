//! The fitted model in the measured loop: when a record holds its reference `yd` and
//! the controller that closed the loop is known, the fitted model is run in closed loop
//! with that controller, on the logged reference, through an encoder of the record's
//! quantum, from the record's first position. Its motion is then compared with the
//! measured one over the whole record: no restart, so every force the model lacks
//! shows as position error, in micrometres and in encoder counts, which is what a
//! motion engineer reads.
//!
//! The loop is the lab's ([`crate::sim::run::control_sample`], the real plant and its
//! integrator); only the reference is read from the record
//! ([`crate::sim::trajectory::recorded::Recorded`]). The simulated encoder holds no
//! noise (the record's noise cannot be replayed): a model that is right follows the
//! measured position to within the encoder's quantum and the noise's effect on the
//! loop.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::identify::data::measurement::ForceUnit;
use crate::identify::model::rig::{stable_substeps, FittedRig};
use crate::sim::control::{ControllerConfig, LoopContext};
use crate::sim::plant::Plant;
use crate::sim::run::{control_sample, DEFAULT_SUBSTEPS};
use crate::sim::sensor::{ErrorRate, Sensor, SensorConfig};
use crate::sim::trajectory::recorded::Recorded;

/// The loop a record was measured in, as far as the replay needs it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeasuredLoop {
    /// The controller and its gains, in the record's input unit.
    pub controller: ControllerConfig,
    /// Encoder quantum of the simulated sensor \[m\] (0: none).
    pub quantum_m: f64,
    /// Backward differences the controller's velocity estimate averages.
    pub velocity_average: usize,
    /// How the controller forms the error rate.
    pub error_rate: ErrorRate,
}

impl MeasuredLoop {
    /// The controller `controller` behind the lab's sensor chain (a raw backward
    /// difference and the error-difference rate, as every lab run and mystery record),
    /// reading through an encoder of `quantum_m`.
    pub fn lab(controller: ControllerConfig, quantum_m: f64) -> Self {
        let lab = SensorConfig::encoder();
        MeasuredLoop {
            controller,
            quantum_m,
            velocity_average: lab.velocity_average,
            error_rate: lab.error_rate,
        }
    }
}

/// The fitted model's closed-loop motion against the measured one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClosedLoop {
    /// The controller's name.
    pub controller: &'static str,
    /// Simulated measured position (through the simulated encoder) \[m\], one per
    /// sample run.
    pub x_sim_m: Vec<f64>,
    /// Simulated command \[the record's input unit\], one per sample run.
    pub u_sim: Vec<f64>,
    /// RMS of measured minus simulated position over the samples run \[m\].
    pub position_error_rms_m: f64,
    /// Largest |measured - simulated position| \[m\].
    pub position_error_max_m: f64,
    /// RMS of the measured tracking error `x - yd` over the samples run \[m\].
    pub tracking_rms_measured_m: f64,
    /// RMS of the simulated tracking error \[m\].
    pub tracking_rms_simulated_m: f64,
    /// RMS of measured minus simulated command \[the record's input unit\].
    pub input_error_rms: f64,
    /// The simulated encoder's quantum \[m\] (0: none).
    pub quantum_m: f64,
    /// Plant sub-steps per sample.
    pub substeps: usize,
    /// When the simulation left the finite numbers or the travel: the time \[s\] and
    /// why; the figures then cover the samples before it.
    pub stopped: Option<(f64, String)>,
}

impl ClosedLoop {
    /// The position error's RMS in encoder counts (`None` without a quantum).
    pub fn position_error_counts(&self) -> Option<f64> {
        (self.quantum_m > 0.0).then(|| self.position_error_rms_m / self.quantum_m)
    }
}

fn rms(x: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = x.fold((0.0, 0usize), |(s, n), v| (s + v * v, n + 1));
    if n == 0 {
        0.0
    } else {
        (s / n as f64).sqrt()
    }
}

/// Runs `model` in the closed loop `lp` on the logged reference `yd_m`, sampled every
/// `dt_s` like the measured position `x_m` and input `u` (the record's own samples,
/// from its first), and compares the motions.
///
/// # Errors
/// Series of different lengths or fewer than 3 samples, a controller that cannot be
/// built, or an open-loop controller (nothing to close the loop with).
pub fn closed_loop(
    model: &FittedRig,
    lp: &MeasuredLoop,
    dt_s: f64,
    x_m: &[f64],
    u: &[f64],
    yd_m: &[f64],
) -> Result<ClosedLoop> {
    let n = x_m.len();
    if u.len() != n || yd_m.len() != n {
        return Err(Error::invalid(
            "closed loop",
            format!("x, u and yd must have one value per sample ({n}, {}, {})", u.len(), yd_m.len()),
        ));
    }
    if lp.controller.velocity_gain_v_s_per_m().is_none() {
        return Err(Error::invalid(
            "controller",
            "an open-loop input closes no loop: name the record's controller",
        ));
    }
    let reference = Recorded::new(yd_m.to_vec(), dt_s)?;
    let sensor_cfg = SensorConfig {
        sample_rate_hz: 1.0 / dt_s,
        resolution_m: lp.quantum_m,
        noise_std_m: 0.0,
        noise_seed: 1,
        velocity_average: lp.velocity_average,
        error_rate: lp.error_rate,
    };
    let x0 = x_m[0];
    let mut plant = Plant::with_thetas(model.rig.clone(), model.thetas.clone(), x0, dt_s)?;
    let mut sensor = Sensor::new(sensor_cfg, x0)?;
    let mut controller =
        lp.controller.build(LoopContext { sample_period_s: dt_s, saturation_v: model.rig.saturation_v })?;
    let substeps = stable_substeps(&model.rig, &model.thetas, dt_s).max(DEFAULT_SUBSTEPS);
    let window = lp.velocity_average as isize;
    let (mut x_sim_m, mut u_sim) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let mut stopped = None;
    for k in 0..n {
        let t = k as f64 * dt_s;
        let r = reference.sample(k);
        let yd_then = reference.yd_at(k as isize - window);
        let step = control_sample(&mut sensor, controller.as_mut(), t, plant.state().x_m, &r, yd_then)
            .and_then(|(meas, out)| {
                x_sim_m.push(meas.x_m);
                u_sim.push(out.u_v);
                plant.advance(out.u_v, t, dt_s, substeps)
            });
        if let Err(e) = step {
            stopped = Some((t, e.to_string()));
            break;
        }
    }
    let m = x_sim_m.len();
    let diff = || x_m[..m].iter().zip(&x_sim_m).map(|(a, b)| a - b);
    Ok(ClosedLoop {
        controller: lp.controller.name(),
        position_error_rms_m: rms(diff()),
        position_error_max_m: diff().fold(0.0, |w, d| w.max(d.abs())),
        tracking_rms_measured_m: rms(x_m[..m].iter().zip(yd_m).map(|(x, y)| x - y)),
        tracking_rms_simulated_m: rms(x_sim_m.iter().zip(yd_m).map(|(x, y)| x - y)),
        input_error_rms: rms(u[..m].iter().zip(&u_sim).map(|(a, b)| a - b)),
        x_sim_m,
        u_sim,
        quantum_m: lp.quantum_m,
        substeps,
        stopped,
    })
}

/// [`closed_loop`] over a whole measurement, which must hold its reference `yd`.
///
/// # Errors
/// A record without `yd` (naming the column to add), or as [`closed_loop`].
pub fn closed_loop_of(
    model: &FittedRig,
    lp: &MeasuredLoop,
    m: &crate::identify::data::measurement::Measurement,
) -> Result<ClosedLoop> {
    let Some(yd) = m.yd_m.as_deref() else {
        return Err(Error::invalid(
            "yd",
            "the record holds no reference: a closed-loop check needs a `yd` column (the position the controller was asked to follow)",
        ));
    };
    let n = m.len();
    if n < 3 {
        return Err(Error::invalid("measurement", "fewer than 3 samples"));
    }
    let dt_s = (m.t_s[n - 1] - m.t_s[0]) / (n - 1) as f64;
    closed_loop(model, lp, dt_s, &m.x_m, &m.u_v, yd)
}

/// How a record names the controller that closed its loop: a comment line
/// `# controller: {JSON}` (the controller as `arclab config` prints it), which mystery
/// records carry.
pub const CONTROLLER_COMMENT: &str = "controller: ";

/// The comment naming `controller` ([`CONTROLLER_COMMENT`]).
pub fn controller_comment(controller: &ControllerConfig) -> String {
    let json = serde_json::to_string(controller).unwrap_or_default();
    format!("{CONTROLLER_COMMENT}{json}")
}

/// The controller a record's comments name ([`CONTROLLER_COMMENT`]), if any.
///
/// # Errors
/// A controller comment whose JSON is not a controller (naming the problem).
pub fn controller_in_comments(comments: &[String]) -> Result<Option<ControllerConfig>> {
    let Some(json) = comments.iter().find_map(|c| c.trim().strip_prefix(CONTROLLER_COMMENT)) else {
        return Ok(None);
    };
    let c: ControllerConfig = serde_json::from_str(json).map_err(|e| {
        Error::parse("# controller:", format!("the record's controller comment is not a controller: {e}"))
    })?;
    c.validate()?;
    Ok(Some(c))
}

/// One rung of a ladder run in the loop: the effects beyond the base and the loop's
/// figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Rung {
    /// The effects beyond the base, by name.
    pub effects: Vec<String>,
    /// The fitted model's held-out force residual RMS \[the record's input unit\].
    pub heldout_rms: f64,
    /// The loop's figures.
    pub closed_loop: ClosedLoop,
}

/// Micrometres with the digits a figure of this size needs.
fn um(x_m: f64) -> String {
    let u = x_m * 1e6;
    if u.abs() >= 100.0 {
        format!("{u:.1} um")
    } else if u.abs() >= 1.0 {
        format!("{u:.2} um")
    } else {
        format!("{u:.3} um")
    }
}

/// A position error in micrometres and encoder counts.
fn um_counts(c: &ClosedLoop, x_m: f64) -> String {
    match (c.quantum_m > 0.0).then(|| x_m / c.quantum_m) {
        Some(n) => format!("{} ({n:.1} counts)", um(x_m)),
        None => um(x_m),
    }
}

/// Counts below which two rungs are not told apart by the position: two encoder
/// counts RMS (a model that is right leaves under one: the quantum's and the noise's
/// share).
pub const INDISTINCT_COUNTS: f64 = 2.0;

/// The ladder's closed-loop figures as text: a header naming the loop, one line per
/// rung (position error RMS and largest, simulated against measured tracking error),
/// and what the numbers say: which rung first follows the measured motion to within
/// [`INDISTINCT_COUNTS`], or that none does, or that this loop is too stiff to tell the
/// rungs apart (a force error the size of the first rung's residual moves it by less
/// than a count). Forces in the record's `unit`.
pub fn ladder_text(lp: &MeasuredLoop, rungs: &[Rung], unit: ForceUnit) -> String {
    use std::fmt::Write as _;
    let mut out = String::new();
    let Some(first) = rungs.first() else { return out };
    let enc = if lp.quantum_m > 0.0 {
        format!("an encoder of {}", um(lp.quantum_m))
    } else {
        "no encoder quantum".into()
    };
    let _ = writeln!(
        out,
        "closed loop: the fitted model driven by {} on the record's yd ({enc}, no noise), against the measured position:",
        controller_words(&lp.controller)
    );
    let _ = writeln!(
        out,
        "  {:<28} {:>26} {:>12}   tracking error RMS simulated (measured {})",
        "model",
        "position error RMS",
        "largest",
        um(first.closed_loop.tracking_rms_measured_m)
    );
    for r in rungs {
        let c = &r.closed_loop;
        let name = if r.effects.is_empty() {
            "base".to_string()
        } else {
            format!("base + {}", r.effects.join(" + "))
        };
        let stop =
            c.stopped.as_ref().map_or(String::new(), |(t, why)| format!("   stopped at {t:.3} s: {why}"));
        let _ = writeln!(
            out,
            "  {name:<28} {:>26} {:>12}   {}{stop}",
            um_counts(c, c.position_error_rms_m),
            um(c.position_error_max_m),
            um(c.tracking_rms_simulated_m)
        );
    }
    let counts = |c: &ClosedLoop| c.position_error_counts().unwrap_or(c.position_error_rms_m / 1e-6);
    let per = if lp.quantum_m > 0.0 { "counts" } else { "um" };
    let follows = rungs
        .iter()
        .position(|r| r.closed_loop.stopped.is_none() && counts(&r.closed_loop) < INDISTINCT_COUNTS);
    let stiffness = lp.controller.position_stiffness_v_per_m();
    let moved = stiffness.map(|k| first.heldout_rms / k);
    let line = match follows {
        Some(0) if rungs.len() > 1 && rungs.iter().all(|r| counts(&r.closed_loop) < INDISTINCT_COUNTS) => {
            let why = match (stiffness, moved) {
                (Some(k), Some(dx)) => format!(
                    ": its stiffness {} {}/m moves the position by only about {} under a force error of the base's residual ({})",
                    crate::error::num(k),
                    unit.symbol(),
                    um(dx),
                    unit.format(first.heldout_rms)
                ),
                _ => String::new(),
            };
            format!("every model follows the measured position within {INDISTINCT_COUNTS} {per} RMS: this loop is too stiff to tell them apart by their motion{why}; the force residual does")
        }
        Some(0) => format!("the base model already follows the measured position within {INDISTINCT_COUNTS} {per} RMS"),
        Some(i) => format!(
            "the motion falls from {} with the base to {} with {}: within {INDISTINCT_COUNTS} {per} RMS from that rung on",
            um_counts(&first.closed_loop, first.closed_loop.position_error_rms_m),
            um_counts(&rungs[i].closed_loop, rungs[i].closed_loop.position_error_rms_m),
            rungs[i].effects.join(" + ")
        ),
        None => format!("no model follows the measured position within {INDISTINCT_COUNTS} {per} RMS: a force is still missing, or the loop is not the record's"),
    };
    let _ = writeln!(out, "  {line}");
    out
}

/// A model's closed-loop figures with what they say, for the model page (one model at a
/// time, beside the one before).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoopFigures {
    /// The controller's name.
    pub controller: &'static str,
    /// RMS of measured minus simulated position \[m\].
    pub position_error_rms_m: f64,
    /// The same in encoder counts (`None` without a quantum).
    pub position_error_counts: Option<f64>,
    /// Largest |measured - simulated position| \[m\].
    pub position_error_max_m: f64,
    /// RMS of the measured tracking error \[m\].
    pub tracking_rms_measured_m: f64,
    /// RMS of the simulated tracking error \[m\].
    pub tracking_rms_simulated_m: f64,
    /// The simulated encoder's quantum \[m\] (0: none).
    pub quantum_m: f64,
    /// Where the simulation stopped, and why.
    pub stopped: Option<(f64, String)>,
    /// What the figures say ([`LoopFigures::of`]).
    pub words: String,
}

impl LoopFigures {
    /// The figures of `c`, a model whose held-out force residual is `heldout_rms` against
    /// the record's noise floor `floor_rms` (forces in `unit`), run in the loop `lp`.
    /// The words: where the run stopped; or that the model follows the measured motion
    /// within [`INDISTINCT_COUNTS`] though its force residual is over 3x the floor (the
    /// loop's stiffness holds that force error to a fraction of a count, so the motion
    /// cannot judge it); or that it follows it; or that it misses it by so many counts.
    pub fn of(c: &ClosedLoop, lp: &MeasuredLoop, heldout_rms: f64, floor_rms: f64, unit: ForceUnit) -> Self {
        let n = c.position_error_counts().unwrap_or(c.position_error_rms_m / 1e-6);
        let per = if c.quantum_m > 0.0 { "counts" } else { "um" };
        let words = if let Some((t, why)) = &c.stopped {
            format!("The model's loop stopped at {t:.3} s ({why}): the figures cover the run before it.")
        } else if n < INDISTINCT_COUNTS {
            match lp.controller.position_stiffness_v_per_m().filter(|_| heldout_rms > 3.0 * floor_rms) {
                Some(k) => format!(
                    "It follows the measured position within {INDISTINCT_COUNTS} {per} RMS although its force residual ({}) is {:.1}x the floor: this loop's stiffness of {} {}/m moves the position by only about {} under that force, so the motion cannot judge this model; the force residual does.",
                    unit.format(heldout_rms),
                    heldout_rms / floor_rms,
                    crate::error::num(k),
                    unit.symbol(),
                    um(heldout_rms / k)
                ),
                None => format!("It follows the measured position within {INDISTINCT_COUNTS} {per} RMS."),
            }
        } else {
            format!(
                "It misses the measured position by {n:.1} {per} RMS (at most {}): a force is still missing from the model, or the loop is not the record's.",
                um(c.position_error_max_m)
            )
        };
        LoopFigures {
            controller: c.controller,
            position_error_rms_m: c.position_error_rms_m,
            position_error_counts: c.position_error_counts(),
            position_error_max_m: c.position_error_max_m,
            tracking_rms_measured_m: c.tracking_rms_measured_m,
            tracking_rms_simulated_m: c.tracking_rms_simulated_m,
            quantum_m: c.quantum_m,
            stopped: c.stopped.clone(),
            words,
        }
    }
}

/// A controller in words, with its feedback gains (for the page's info line and the
/// CLI's header): "pid-ff: kp 240000 V/m, ki 24000000 V/(m s), kd 600 V s/m, with
/// feed-forward", "dcarc: k1 400 1/s, ks 600 V s/m".
pub fn controller_words(c: &ControllerConfig) -> String {
    // Gains as plain numbers (the page shows these words): 24000000, not 2.400e7.
    let num = |x: f64| if x.abs() >= 1e6 { format!("{x:.0}") } else { crate::error::num(x) };
    let pid = |g: &crate::sim::control::PidGains| {
        format!(
            "kp {} V/m, ki {} V/(m s), kd {} V s/m",
            num(g.kp_v_per_m),
            num(g.ki_v_per_m_s),
            num(g.kd_v_s_per_m)
        )
    };
    let gains = match c {
        ControllerConfig::Pid(g) => pid(g),
        ControllerConfig::PidFf(g) => format!("{}, with feed-forward", pid(&g.pid)),
        _ => match (c.position_stiffness_v_per_m(), c.velocity_gain_v_s_per_m()) {
            (Some(k), Some(ks)) => format!("k1 {} 1/s, ks {} V s/m", num(k / ks), num(ks)),
            _ => "open loop".to_string(),
        },
    };
    format!("{}: {gains}", c.name())
}

/// A record's comment as the page shows it: a controller comment
/// ([`CONTROLLER_COMMENT`]) in words ([`controller_words`]), any other as it is.
pub fn comment_words(comment: &str) -> String {
    match controller_in_comments(&[comment.to_string()]) {
        Ok(Some(c)) => format!("the loop's controller, {}", controller_words(&c)),
        _ => comment.to_string(),
    }
}

#[cfg(test)]
mod words_tests {
    use super::*;
    use crate::sim::control::{ControllerKind, PidGains};

    #[test]
    fn a_controller_comment_reads_in_words_and_round_trips() {
        let c = ControllerConfig::Pid(PidGains {
            kp_v_per_m: 1800.0,
            ki_v_per_m_s: 27000.0,
            kd_v_s_per_m: 30.0,
            ..PidGains::default()
        });
        let comment = controller_comment(&c);
        assert_eq!(controller_in_comments(std::slice::from_ref(&comment)).expect("parses"), Some(c));
        assert_eq!(
            comment_words(&comment),
            "the loop's controller, pid: kp 1800 V/m, ki 27000 V/(m s), kd 30 V s/m"
        );
        let d = ControllerConfig::default_for(ControllerKind::Dcarc);
        assert_eq!(controller_words(&d), "dcarc: k1 400 1/s, ks 600 V s/m");
        // Large gains in plain digits, as the doc says: the page shows these words.
        assert_eq!(
            controller_words(&ControllerConfig::default_for(ControllerKind::PidFf)),
            "pid-ff: kp 240000 V/m, ki 24000000 V/(m s), kd 600 V s/m, with feed-forward"
        );
        assert_eq!(comment_words("arclab mystery rig"), "arclab mystery rig");
        assert!(controller_in_comments(&["controller: {\"type\":\"pidd\"}".into()]).is_err());
    }
}
