//! Lessons for a class on ARC against PID: each a full setup of the lab's two slots, what
//! to look at, a question to answer before the run, and a claim that the run checks.
//!
//! A lesson's text never carries a number about its run: the claim and the explanation
//! are rendered from the two runs' figures ([`Lesson::evaluate`]), so if the physics
//! changes, the text follows it, and the claim says `failed` instead of lying
//! (`crate/tests/lessons.rs` runs every lesson and requires each claim to hold).
//!
//! Both slots share the rig, the sensor and the trajectory, as on the page; only the
//! controllers differ ([`Lesson::configs`] checks it).

use serde::Serialize;

use crate::error::{Error, Result};
use crate::sim::metrics::Metrics;
use crate::sim::run::SimConfig;
use crate::sim::settings::apply_sets;
use crate::teach::presets::config_for;

/// A figure of merit a claim is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Figure {
    /// Max |e| over the motion.
    MaxError,
    /// Max |e| at constant speed.
    ConstantSpeedError,
    /// Max |e| over the last part of each stop.
    SteadyStopError,
    /// RMS of e.
    RmsError,
}

impl Figure {
    /// The figure of a run \[m\].
    pub fn of(&self, m: &Metrics) -> Option<f64> {
        match self {
            Figure::MaxError => m.max_error_m,
            Figure::ConstantSpeedError => m.constant_velocity_error_m,
            Figure::SteadyStopError => m.steady_stop_error_m,
            Figure::RmsError => m.rms_error_m,
        }
    }

    /// Its name in a sentence.
    pub fn words(&self) -> &'static str {
        match self {
            Figure::MaxError => "max |e| over the motion",
            Figure::ConstantSpeedError => "max |e| at constant speed",
            Figure::SteadyStopError => "steady |e| at a stop",
            Figure::RmsError => "RMS error",
        }
    }
}

/// What a lesson claims about its two runs (A and B), over its window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Claim {
    /// A's figure is at least `factor` times smaller than B's.
    ASmallerBy {
        /// The figure.
        figure: Figure,
        /// The least ratio B / A.
        factor: f64,
    },
    /// Neither is more than `factor` times the other.
    Comparable {
        /// The figure.
        figure: Figure,
        /// The largest ratio either way.
        factor: f64,
    },
    /// A is not `factor` times smaller than B: B keeps up (or wins).
    NoAdvantage {
        /// The figure.
        figure: Figure,
        /// The ratio B / A that A does not reach.
        factor: f64,
    },
    /// A's figure stays within a bound \[m\].
    AWithin {
        /// The figure.
        figure: Figure,
        /// The bound \[m\].
        bound_m: f64,
    },
}

/// One slot of a lesson.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Slot {
    /// Controller name.
    pub controller: &'static str,
    /// `--set` edits of the controller only (`controller.*`).
    pub sets: &'static [&'static str],
    /// How the lesson names the slot ("DCARC", "PID + FF").
    pub label: &'static str,
}

/// A plot the lesson shows (the page's plot ids, [`PLOT_IDS`]).
pub type PlotId = &'static str;

/// The lab page's plots, by id.
pub const PLOT_IDS: &[PlotId] = &["error", "position", "control", "estimate", "friction"];

/// A lesson.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Lesson {
    /// Id, as in `?lesson=ID` and `arclab lesson ID`.
    pub id: &'static str,
    /// Title.
    pub title: &'static str,
    /// What to look at.
    pub look_at: &'static str,
    /// The question for the class, before Play.
    pub question: &'static str,
    /// The preset the setup starts from.
    pub preset: &'static str,
    /// Edits shared by both slots (rig, sensor, trajectory).
    pub shared: &'static [&'static str],
    /// Slots A and B.
    pub slots: [Slot; 2],
    /// Plots to show, in order.
    pub plots: &'static [PlotId],
    /// The zoom window, where the claim is judged \[s\] (`None`: the whole run).
    pub window_s: Option<[f64; 2]>,
    /// The claim.
    pub claim: Claim,
    /// The physics behind the claim, without numbers (the verdict quotes them).
    pub why: &'static str,
}

/// A lesson's verdict on two runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verdict {
    /// True when the claim held.
    pub held: bool,
    /// The claim with the runs' numbers, and whether it held.
    pub claim: String,
    /// The explanation shown after the run: the figures of both slots, then the physics.
    pub explanation: String,
}

/// A length in µm with sensible digits.
pub(crate) fn um(x: f64) -> String {
    let v = x * 1e6;
    if v >= 100.0 {
        format!("{v:.0} µm")
    } else if v >= 10.0 {
        format!("{v:.1} µm")
    } else {
        format!("{v:.3} µm")
    }
}

impl Lesson {
    /// The two runs' configurations.
    ///
    /// # Errors
    /// When the preset, a controller or an edit is invalid (a lesson's own bug; the
    /// test suite builds every lesson).
    pub fn configs(&self) -> Result<[SimConfig; 2]> {
        let build = |slot: &Slot| -> Result<SimConfig> {
            if let Some(bad) = slot.sets.iter().find(|s| !s.starts_with("controller.")) {
                return Err(Error::invalid(
                    format!("lesson {}", self.id),
                    format!("a slot may only edit its controller, not {bad}"),
                ));
            }
            let mut cfg = config_for(self.preset, slot.controller)?;
            let sets: Vec<&str> = self.shared.iter().chain(slot.sets.iter()).copied().collect();
            apply_sets(&mut cfg, &sets)?;
            Ok(cfg)
        };
        Ok([build(&self.slots[0])?, build(&self.slots[1])?])
    }

    /// The figures of a run over the lesson's window.
    pub fn figures(&self, trace: &crate::sim::run::Trace, cfg: &SimConfig) -> Metrics {
        match self.window_s {
            Some([t0, t1]) => Metrics::compute_window(trace, &cfg.metrics, t0, t1),
            None => Metrics::compute(trace, &cfg.metrics),
        }
    }

    /// Judges the claim on the figures of A and B (over the lesson's window).
    pub fn evaluate(&self, a: &Metrics, b: &Metrics) -> Verdict {
        let [la, lb] = [self.slots[0].label, self.slots[1].label];
        let fig = match self.claim {
            Claim::ASmallerBy { figure, .. }
            | Claim::Comparable { figure, .. }
            | Claim::NoAdvantage { figure, .. }
            | Claim::AWithin { figure, .. } => figure,
        };
        let window = match self.window_s {
            Some([t0, t1]) => format!(" between t = {t0} s and {t1} s"),
            None => String::new(),
        };
        let (Some(fa), Some(fb)) = (fig.of(a), fig.of(b)) else {
            return Verdict {
                held: false,
                claim: format!("The run has no {}{window}: the claim cannot be judged.", fig.words()),
                explanation: self.why.to_string(),
            };
        };
        let ratio = if fa > 0.0 { fb / fa } else { f64::INFINITY };
        let (held, claim) = match self.claim {
            Claim::ASmallerBy { factor, .. } => (
                ratio >= factor,
                format!("{la}'s {} is at least {factor}x smaller than {lb}'s{window}", fig.words()),
            ),
            Claim::Comparable { factor, .. } => (
                ratio <= factor && ratio >= 1.0 / factor,
                format!("{la} and {lb} are within {factor}x of each other in {}{window}", fig.words()),
            ),
            Claim::NoAdvantage { factor, .. } => (
                ratio < factor,
                format!("{la} is not {factor}x smaller than {lb} in {}{window}", fig.words()),
            ),
            Claim::AWithin { bound_m, .. } => (
                fa <= bound_m * (1.0 + 1e-9),
                format!("{la}'s {} stays within {}{window}", fig.words(), um(bound_m)),
            ),
        };
        let compare = if ratio >= 1.0 {
            format!("{la} is {ratio:.1}x smaller")
        } else {
            format!("{lb} is {:.1}x smaller", 1.0 / ratio)
        };
        Verdict {
            held,
            claim: format!("{claim}: {}.", if held { "held" } else { "failed" }),
            explanation: format!(
                "{} {la}: {}, {lb}: {} ({compare}). {}",
                capitalise(fig.words()),
                um(fa),
                um(fb),
                self.why
            ),
        }
    }
}

fn capitalise(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

const DCARC: Slot = Slot { controller: "dcarc", sets: &[], label: "DCARC" };
const PID: Slot = Slot { controller: "pid", sets: &[], label: "PID" };
const PID_FF: Slot = Slot { controller: "pid-ff", sets: &[], label: "PID + FF" };

/// The payload run: 0.3 m back and forth at 1 m/s, 20 m/s^2, 10 cycles (11 s), the mass
/// doubled at 2.75 s: within the 10 V amplifier at full acceleration with twice the mass.
const PAYLOAD_RUN: &[&str] = &[
    r#"trajectory={"type":"trapezoid","start_m":-0.15,"distance_m":0.3,"vmax_mps":1.0,"amax_mps2":20.0,"dwell_s":0.2,"cycles":10}"#,
    "rig.payload.time_s=2.75",
    "rig.payload.mass_ratio=2",
];

/// The drift run: a 0.1 m sine at 2 Hz for 8 s with a 0.5 ms current-loop lag that the
/// controllers' model does not hold.
const PROJECTION_RUN: &[&str] = &[
    r#"trajectory={"type":"sine","center_m":0.0,"amplitude_m":0.1,"freq_hz":2.0,"cycles":16}"#,
    "rig.current_lag_s=0.0005",
];

/// Every lesson, in teaching order.
pub const LESSONS: &[Lesson] = &[
    Lesson {
        id: "pid-vs-dcarc",
        title: "PID against DCARC at 2 m/s",
        look_at: "The tracking error during each acceleration, and the control input's parts: DCARC's ua against PID's P, I and D.",
        question: "Both loops have the same feedback bandwidth. Which makes the smaller error while the stage accelerates at 45 m/s², and why?",
        preset: "paper-high-speed",
        shared: &[],
        slots: [DCARC, PID],
        plots: &["error", "control"],
        window_s: None,
        claim: Claim::ASmallerBy { figure: Figure::MaxError, factor: 3.0 },
        why: "DCARC's ua = m^ yd'' + B^ yd' + Af^ Sf(yd') - D0^ supplies the force the trajectory needs before any error appears; PID has the same feedback (kp = ks k1, kd = ks) but must first make an error to push.",
    },
    Lesson {
        id: "feedforward-right-model",
        title: "Feed-forward is enough while the model is right",
        look_at: "The error traces of both slots, and DCARC's estimates against the rig's true values (dashed).",
        question: "PID + FF carries DCARC's initial estimates as a fixed model. On the nominal rig, what does DCARC's adaptation add?",
        preset: "paper-high-speed",
        shared: &[],
        slots: [DCARC, PID_FF],
        plots: &["error", "estimate"],
        window_s: None,
        claim: Claim::Comparable { figure: Figure::MaxError, factor: 1.3 },
        why: "With the model right, the fixed feed-forward and the adaptive one are the same force; adaptation only pays when the model is wrong.",
    },
    Lesson {
        id: "payload-adaptation",
        title: "The model goes wrong: a payload doubles the mass",
        look_at: "The error after t = 2.75 s, and m^ climbing to the new mass (dashed).",
        question: "At t = 2.75 s the moving mass doubles. Which controller's error comes back down, and what does m^ do?",
        preset: "paper-high-speed",
        shared: PAYLOAD_RUN,
        slots: [DCARC, PID_FF],
        plots: &["error", "estimate"],
        window_s: Some([5.5, 11.0]),
        claim: Claim::ASmallerBy { figure: Figure::RmsError, factor: 3.0 },
        why: "DCARC's m^ adapts on every acceleration (its regressor -yd'' excites it) and its feed-forward becomes right again; PID + FF keeps the old mass, so every acceleration leaves half the inertial force to the feedback.",
    },
    Lesson {
        id: "low-speed-friction",
        title: "Friction at low speed: the reversal",
        look_at: "The error around the reversal at t = 6.04 s, the bristle state z and its estimate z^.",
        question: "At 2 mm/s the friction force changes sign at every reversal through presliding. Which model of friction copes?",
        preset: "paper-low-speed-2",
        shared: &[],
        slots: [Slot { controller: "arc-lugre", sets: &[], label: "ARC-LuGre" }, DCARC],
        plots: &["error", "friction", "control"],
        window_s: Some([5.95, 6.45]),
        claim: Claim::ASmallerBy { figure: Figure::MaxError, factor: 3.0 },
        why: "ARC-LuGre carries the LuGre model with an observer of the bristle state z, so it knows the presliding spring and the bristle damping through the reversal; DCARC's Af^ Sf(yd') flips at once while the real friction follows the bristles, and its D0^ integral is slow (ks / Gamma_4 = 0.3 s).",
    },
    Lesson {
        id: "robust-vs-adaptive",
        title: "Adaptive without robust feedback is fragile",
        look_at: "The error under a 5 Hz disturbance of 0.5 V, and AC's estimates wandering.",
        question: "AC adapts like DCARC but has no robust term us2 and no projection. What happens under a disturbance its model does not hold?",
        preset: "paper-high-speed",
        shared: &["rig.disturbance.step_v=0", "rig.disturbance.sine_v=0.5", "rig.disturbance.sine_freq_hz=5"],
        slots: [DCARC, Slot { controller: "ac", sets: &[], label: "AC" }],
        plots: &["error", "estimate", "control"],
        window_s: None,
        claim: Claim::ASmallerBy { figure: Figure::MaxError, factor: 2.0 },
        why: "ARC's robust feedback us2 = -ks2 p attenuates what adaptation cannot learn; AC has only us1 (ks1 = 200 of DCARC's 600), and its unprojected estimates chase the disturbance.",
    },
    Lesson {
        id: "projection-drift",
        title: "The projection keeps the estimates physical",
        look_at: "m^ of both slots against its projection bounds (0.05 to 0.5), and the error, with a 0.5 ms current-loop lag the model does not hold.",
        question: "Both slots run DCARC with Gamma_m raised to 100; B's projection is switched off. The amplifier's current loop lags 0.5 ms, which no term of the model holds. Where does each m^ go, and what does it cost?",
        preset: "paper-high-speed",
        shared: PROJECTION_RUN,
        slots: [
            Slot { controller: "dcarc", sets: &["controller.gamma=[100,10,1,2000]"], label: "DCARC" },
            Slot {
                controller: "dcarc",
                sets: &["controller.gamma=[100,10,1,2000]", "controller.projection=false"],
                label: "DCARC, no projection",
            },
        ],
        plots: &["error", "estimate"],
        window_s: None,
        claim: Claim::ASmallerBy { figure: Figure::RmsError, factor: 1.3 },
        why: "The lag delays the force behind u, which the adaptation reads as a lighter carriage: unprojected, m^ is driven through its lower bound to a negative mass and the model compensation then pushes the wrong way during each acceleration; the projection stops m^ at its bound (eq. 16) and leaves the rest to the robust feedback.",
    },
    Lesson {
        id: "disturbance-rejection",
        title: "A constant disturbance: D0^ against fixed feedback",
        look_at: "The error at the last stop, after a 1 V step at t = 0.5 s, and D0^.",
        question: "DRC has DCARC's feedback but adapts nothing. After a constant push of 1 V, whose error at a stop returns to the encoder's count?",
        preset: "paper-high-speed",
        shared: &["rig.disturbance.step_v=1.0"],
        slots: [DCARC, Slot { controller: "drc", sets: &[], label: "DRC" }],
        plots: &["error", "estimate"],
        window_s: Some([1.5, 2.57]),
        claim: Claim::ASmallerBy { figure: Figure::SteadyStopError, factor: 3.0 },
        why: "D0^ integrates p and takes the constant push over with time constant ks / Gamma_4 = 0.3 s; DRC holds the error d / (ks k1) for as long as the push lasts.",
    },
    Lesson {
        id: "real-stage",
        title: "What the real stage adds: cogging, ripple, vibration, noise",
        look_at: "The error with the paper's named imperfections switched on, against the paper's 20 µm.",
        question: "The ideal simulated rig gives about 2 µm at 2 m/s; the paper's real stage showed up to 20 µm. Which of these effects costs the most?",
        preset: "paper-high-speed",
        shared: &["rig.cogging=on", "rig.ripple=on", "rig.vibration=on", "sensor.noise_std_m=2e-7"],
        slots: [DCARC, PID],
        plots: &["error", "control"],
        window_s: None,
        claim: Claim::AWithin { figure: Figure::MaxError, bound_m: 20e-6 },
        why: "Cogging and ripple are forces periodic in position that no term of DCARC's model holds: the robust feedback and D0^ take them; vibration and noise enter through the measurement. Switch them off one by one in the rig panel to see each one's share.",
    },
    Lesson {
        id: "sensor-noise",
        title: "Why the paper did not run ARC-LuGre: noisy velocity",
        look_at: "The error at 0.2 mm/s with the 0.5 µm encoder instead of the 20 nm laser, and z^.",
        question: "ARC-LuGre's friction model is driven by the measured velocity. At 0.2 mm/s a 0.5 µm encoder gives a velocity quantum of 2.5 mm/s. Does its advantage survive?",
        preset: "paper-low-speed-3",
        shared: &["sensor.resolution_m=5e-7"],
        slots: [Slot { controller: "arc-lugre", sets: &[], label: "ARC-LuGre" }, DCARC],
        plots: &["error", "friction"],
        window_s: None,
        claim: Claim::NoAdvantage { figure: Figure::MaxError, factor: 1.5 },
        why: "The backward difference of a 0.5 µm encoder at 5 kHz moves in steps of q / Ts = 2.5 mm/s, more than ten times the 0.2 mm/s of the run, so the observer's z^ and the model's g(v) see noise; DCARC builds its model from the desired trajectory and does not care. Set the sensor back to the 20 nm laser (sensor.resolution_m) and run both again to compare.",
    },
];

/// The lesson with the given id.
///
/// # Errors
/// An unknown id; the error lists the lessons.
pub fn lesson(id: &str) -> Result<&'static Lesson> {
    LESSONS.iter().find(|l| l.id == id).ok_or_else(|| {
        let ids: Vec<&str> = LESSONS.iter().map(|l| l.id).collect();
        Error::unknown("lesson", id, &ids)
    })
}

/// Runs a lesson's two slots and judges its claim.
///
/// # Errors
/// When a configuration is invalid or a run diverges.
pub fn run(lesson: &Lesson) -> Result<(Verdict, [Metrics; 2])> {
    let [ca, cb] = lesson.configs()?;
    let (ta, _) = crate::sim::run::simulate(ca.clone())?;
    let (tb, _) = crate::sim::run::simulate(cb.clone())?;
    let (ma, mb) = (lesson.figures(&ta, &ca), lesson.figures(&tb, &cb));
    Ok((lesson.evaluate(&ma, &mb), [ma, mb]))
}
