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
//!
//! Each lesson isolates one mechanism, which its "Why" names ([`Counterfactual::mechanism`]):
//! its counterfactual reruns both slots with that mechanism removed (the mass step
//! undone, the disturbance off, the loop gain made equal) and says whether the gap
//! between the slots closes, or opens where the lesson is about its absence
//! ([`run_counterfactual`]). The lessons themselves are listed in
//! [`crate::teach::lesson_list`].

use serde::Serialize;

use crate::effects::Effect;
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

/// What the counterfactual run must show about the ratio B / A of the claim's figure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Expect {
    /// The gap closes: neither slot is more than `factor` times the other.
    Closes {
        /// The largest ratio either way.
        factor: f64,
    },
    /// A gap opens: A's figure is at least `factor` times smaller than B's (the lesson
    /// is about the mechanism's absence: a right model, a coarse sensor, equal gain).
    Opens {
        /// The least ratio B / A.
        factor: f64,
    },
}

/// The run that removes a lesson's mechanism: the same two slots (or one replaced),
/// with edits to the shared setup.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Counterfactual {
    /// The mechanism the lesson isolates, in the words its "Why" uses (a test requires
    /// the Why to contain them).
    pub mechanism: &'static str,
    /// What the counterfactual changes, as a phrase ("without the mass step").
    pub change: &'static str,
    /// Edits to the shared setup (rig, sensor, trajectory), after the lesson's own.
    pub shared: &'static [&'static str],
    /// Edits of each slot's controller (`controller.*`), after the lesson's own.
    pub sets: [&'static [&'static str]; 2],
    /// A slot replaced by another controller (`None`: the lesson's slot).
    pub replace: [Option<Slot>; 2],
    /// What the ratio must do without the mechanism.
    pub expect: Expect,
}

/// A plot the lesson shows (the page's plot ids, [`PLOT_IDS`]).
pub type PlotId = &'static str;

/// The lab page's plots, by id.
pub const PLOT_IDS: &[PlotId] = &["error", "position", "control", "estimate", "friction"];

/// How much of the run a lesson's zoom shows before and after an event \[s\].
pub const EVENT_MARGIN_S: f64 = 0.15;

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
    /// The physics behind the claim, without numbers about the run (the verdict quotes
    /// them); it names the mechanism the counterfactual removes.
    pub why: &'static str,
    /// The run without the mechanism.
    pub counterfactual: Counterfactual,
}

/// A lesson's verdict on two runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verdict {
    /// True when the claim held.
    pub held: bool,
    /// The claim, as a sentence (the verdict is in `held`; the page and the CLI say
    /// "Claim held" or "Claim failed" before it).
    pub claim: String,
    /// The explanation shown after the run: the figures of both slots, then the physics.
    pub explanation: String,
}

/// The counterfactual's verdict: the ratio without the mechanism and whether it did
/// what the lesson says.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CounterfactualVerdict {
    /// True when the gap closed (or opened) as [`Counterfactual::expect`] says.
    pub held: bool,
    /// B / A of the claim's figure without the mechanism (`None`: a run lacks it).
    pub ratio: Option<f64>,
    /// The sentence, with both runs' figures.
    pub text: String,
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
        Ok([self.build(&self.slots[0], &[], &[])?, self.build(&self.slots[1], &[], &[])?])
    }

    /// The times of the events in the lesson's run \[s\], from its rig: a payload added
    /// (a mass ratio other than 1), a disturbance step switched on (a step other than 0 V).
    ///
    /// # Errors
    /// As [`Lesson::configs`].
    pub fn events_s(&self) -> Result<Vec<f64>> {
        let [a, _] = self.configs()?;
        let mut out = Vec::new();
        for e in &a.rig.effects {
            match e {
                Effect::Payload(p) if p.mass_ratio != 1.0 => out.push(p.time_s),
                Effect::Disturbance(d) if d.step_v != 0.0 => out.push(d.step_time_s),
                _ => {}
            }
        }
        Ok(out)
    }

    /// What the page's plots zoom on \[s\]: the lesson's window widened to show every
    /// event of its run ([`Lesson::events_s`]) with [`EVENT_MARGIN_S`] on each side, so
    /// that the zoom does not cut out the step the lesson is about. The claim is still
    /// judged over [`Lesson::window_s`], and the page's figures say so while the zoom is
    /// the lesson's (`None`: the whole run).
    ///
    /// # Errors
    /// As [`Lesson::configs`].
    pub fn view_s(&self) -> Result<Option<[f64; 2]>> {
        let Some([mut t0, mut t1]) = self.window_s else {
            return Ok(None);
        };
        for t in self.events_s()? {
            t0 = t0.min((t - EVENT_MARGIN_S).max(0.0));
            t1 = t1.max(t + EVENT_MARGIN_S);
        }
        Ok(Some([t0, t1]))
    }

    /// The counterfactual runs' configurations: the lesson's, with its mechanism removed
    /// ([`Counterfactual`]).
    ///
    /// # Errors
    /// As [`Lesson::configs`].
    pub fn counterfactual_configs(&self) -> Result<[SimConfig; 2]> {
        let cf = &self.counterfactual;
        let build = |k: usize| -> Result<SimConfig> {
            match cf.replace[k] {
                Some(slot) => self.build(&slot, cf.shared, cf.sets[k]),
                None => self.build(&self.slots[k], cf.shared, cf.sets[k]),
            }
        };
        Ok([build(0)?, build(1)?])
    }

    /// The two slots' labels in the counterfactual.
    pub fn counterfactual_labels(&self) -> [&'static str; 2] {
        let r = &self.counterfactual.replace;
        [0, 1].map(|k| r[k].map_or(self.slots[k].label, |s| s.label))
    }

    fn build(&self, slot: &Slot, shared: &[&str], sets: &[&str]) -> Result<SimConfig> {
        if let Some(bad) = slot.sets.iter().chain(sets).find(|s| !s.starts_with("controller.")) {
            return Err(Error::invalid(
                format!("lesson {}", self.id),
                format!("a slot may only edit its controller, not {bad}"),
            ));
        }
        let mut cfg = config_for(self.preset, slot.controller)?;
        let all: Vec<&str> = self.shared.iter().chain(slot.sets).chain(shared).chain(sets).copied().collect();
        apply_sets(&mut cfg, &all)?;
        Ok(cfg)
    }

    /// The figure the claim is about.
    pub fn figure(&self) -> Figure {
        match self.claim {
            Claim::ASmallerBy { figure, .. }
            | Claim::Comparable { figure, .. }
            | Claim::NoAdvantage { figure, .. }
            | Claim::AWithin { figure, .. } => figure,
        }
    }

    /// Judges the counterfactual on its two runs' figures (over the lesson's window).
    pub fn judge_counterfactual(&self, a: &Metrics, b: &Metrics) -> CounterfactualVerdict {
        let cf = &self.counterfactual;
        let [la, lb] = self.counterfactual_labels();
        let fig = self.figure();
        let (Some(fa), Some(fb)) = (fig.of(a), fig.of(b)) else {
            return CounterfactualVerdict {
                held: false,
                ratio: None,
                text: format!("{}, the runs have no {}.", capitalise(cf.change), fig.words()),
            };
        };
        let ratio = if fa > 0.0 { fb / fa } else { f64::INFINITY };
        let (held, does) = match cf.expect {
            Expect::Closes { factor } => {
                (ratio <= factor && ratio >= 1.0 / factor, format!("the gap closes to within {factor}x"))
            }
            Expect::Opens { factor } => {
                (ratio >= factor, format!("a gap of {factor}x or more opens for {la}"))
            }
        };
        CounterfactualVerdict {
            held,
            ratio: Some(ratio),
            text: format!(
                "{}, {} {la}: {}, {lb}: {} ({}): {does}{}.",
                capitalise(cf.change),
                fig.words(),
                um(fa),
                um(fb),
                compare(la, lb, ratio),
                if held { "" } else { " (it did not)" },
            ),
        }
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
        let fig = self.figure();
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
        Verdict {
            held,
            claim: format!("{claim}."),
            explanation: format!(
                "{} {la}: {}, {lb}: {} ({}).{} {}",
                capitalise(fig.words()),
                um(fa),
                um(fb),
                compare(la, lb, ratio),
                clipped(la, a, lb, b),
                self.why
            ),
        }
    }
}

/// Saturation that matters: at least this long in a run's window \[s\].
pub const CLIPPED_MATTERS_S: f64 = 0.01;

/// The sentence on the amplifier's clipping, when a run clipped for at least
/// [`CLIPPED_MATTERS_S`] (empty otherwise).
fn clipped(la: &str, a: &Metrics, lb: &str, b: &Metrics) -> String {
    if a.saturated_s.max(b.saturated_s) < CLIPPED_MATTERS_S {
        return String::new();
    }
    format!(
        " The amplifier clipped the command for {:.2} s of {la}'s run and {:.2} s of {lb}'s.",
        a.saturated_s, b.saturated_s
    )
}

/// "A is 2.5x smaller", or "B is ...", or "equal" for a ratio within 0.5 % of 1.
pub(crate) fn compare(la: &str, lb: &str, ratio: f64) -> String {
    if (ratio - 1.0).abs() < 0.005 {
        "equal".to_string()
    } else if ratio >= 1.0 {
        format!("{la} is {ratio:.2}x smaller")
    } else {
        format!("{lb} is {:.2}x smaller", 1.0 / ratio)
    }
}

pub(crate) fn capitalise(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// Runs a lesson's two slots and judges its claim.
///
/// # Errors
/// When a configuration is invalid or a run diverges.
pub fn run(lesson: &Lesson) -> Result<(Verdict, [Metrics; 2])> {
    let [ma, mb] = figures_of(lesson, lesson.configs()?)?;
    Ok((lesson.evaluate(&ma, &mb), [ma, mb]))
}

/// Runs a lesson's counterfactual (its mechanism removed) and judges it.
///
/// # Errors
/// When a configuration is invalid or a run diverges.
pub fn run_counterfactual(lesson: &Lesson) -> Result<(CounterfactualVerdict, [Metrics; 2])> {
    let [ma, mb] = figures_of(lesson, lesson.counterfactual_configs()?)?;
    Ok((lesson.judge_counterfactual(&ma, &mb), [ma, mb]))
}

fn figures_of(lesson: &Lesson, [ca, cb]: [SimConfig; 2]) -> Result<[Metrics; 2]> {
    let (ta, _) = crate::sim::run::simulate(ca.clone())?;
    let (tb, _) = crate::sim::run::simulate(cb.clone())?;
    Ok([lesson.figures(&ta, &ca), lesson.figures(&tb, &cb)])
}
