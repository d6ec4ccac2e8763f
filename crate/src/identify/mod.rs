//! Model against measurement: fit a model to a measured run, see where it fails, find
//! the missing physical effect, add it and watch the error fall.
//!
//! The base model is inertia + viscous + Coulomb, `u = m a + B v + Af Sf(v)`, fitted by
//! least squares on filtered signals ([`data::signals`]); the catalogue ([`candidates`],
//! the effects of [`crate::effects`] with a candidate form, [`EffectKind`]) adds
//! Stribeck, presliding (LuGre bristles), cogging, ripple, payload, offset, asymmetry
//! and delay, each with its nonlinear parameter found by search ([`diagnosis::search`]) and its
//! linear ones by least squares. [`diagnose()`] ranks the missing effects by the residual
//! they leave on held-out blocks.

pub mod data;
pub mod diagnosis;
pub mod experiments;
pub mod model;
pub mod searched;
pub mod session;
pub mod views;

pub use data::signals::{prepare, Signals};
pub use diagnosis::diagnose::{diagnose, diagnose_fitted, Candidate, Diagnosis};
pub use model::catalogue::{
    candidate_at, candidates, candidates_named, EffectKind, ModelEffect, Param, Params,
};
pub use model::design::{fit, FitReport};
pub use session::{Fitted, Session};

use serde::{Deserialize, Serialize};

use crate::error::{check_positive, Error, Result};
use crate::identify::data::quality::{self, Quality};
use crate::identify::data::{sanity, signals};
use crate::identify::diagnosis::search;

/// Settings of the identification.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IdentifyConfig {
    /// Cut-off of the zero-phase low-pass applied to position and input \[Hz\].
    pub cutoff_hz: f64,
    /// Number of contiguous held-out blocks for cross-validation.
    pub folds: usize,
}

impl Default for IdentifyConfig {
    fn default() -> Self {
        IdentifyConfig { cutoff_hz: 50.0, folds: 5 }
    }
}

impl IdentifyConfig {
    /// Checks the settings.
    ///
    /// # Errors
    /// A non-positive cut-off or fewer than 2 folds.
    pub fn validate(&self) -> Result<()> {
        check_positive("identify.cutoff_hz", self.cutoff_hz)?;
        if !(2..=20).contains(&self.folds) {
            return Err(Error::invalid("identify.folds", format!("must be 2..=20, got {}", self.folds)));
        }
        Ok(())
    }
}

/// Fits the base model plus `effects` (catalogue names, as the CLI and the page give
/// them): [`candidates_named`], then [`fit_kinds`].
///
/// # Errors
/// An unknown effect name, or as [`fit_kinds`].
pub fn fit_effects(
    s: &Signals,
    effects: &[&str],
    cfg: &IdentifyConfig,
) -> Result<(Vec<ModelEffect>, FitReport)> {
    fit_kinds(s, &candidates_named(effects)?, cfg)
}

/// Fits the base model plus `effects`, each effect's nonlinear parameter found by
/// search in the order given. Returns the fitted model and its report.
///
/// # Errors
/// An effect named twice, or data the model cannot be fitted to.
pub fn fit_kinds(
    s: &Signals,
    effects: &[EffectKind],
    cfg: &IdentifyConfig,
) -> Result<(Vec<ModelEffect>, FitReport)> {
    // An effect named twice would split one force between two copies (wrong parameters),
    // and the search grows with the square of the count: refused before any fitting.
    for (i, kind) in effects.iter().enumerate() {
        if effects[..i].contains(kind) {
            return Err(Error::invalid(
                format!("effects.{i}"),
                format!("the effect \"{kind}\" is named twice; name each effect once"),
            ));
        }
    }
    let mut model: Vec<ModelEffect> = Vec::new();
    for &kind in effects {
        let Some(e) = search::candidate(s, &model, kind)? else {
            return Err(Error::invalid(
                format!("effects.{kind}"),
                "cannot be fitted on this data (too few periods in the travelled range, or no room)",
            ));
        };
        model.push(e);
    }
    refine(s, &mut model)?;
    let mut report = fit(s, &model, cfg.folds)?;
    searched::add_searched_intervals(s, &model, &mut report, cfg.folds)?;
    Ok((model, report))
}

/// One rung of the ladder: the model after adding `added`, and its error.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Rung {
    /// Effect added at this rung (`None` for the base model).
    pub added: Option<EffectKind>,
    /// Held-out residual RMS of the model with it \[V\].
    pub heldout_rms: f64,
    /// Fit of the force prediction [%].
    pub fit_percent: f64,
}

/// Adds the diagnosed effect, refits, and diagnoses again, until the verdict is
/// `None` or `max_steps` effects were added: the error against each model version.
///
/// # Errors
/// When a model cannot be fitted.
pub fn ladder(s: &Signals, max_steps: usize, cfg: &IdentifyConfig) -> Result<(Vec<Rung>, Vec<ModelEffect>)> {
    let mut model: Vec<ModelEffect> = Vec::new();
    let mut rungs = Vec::new();
    for step in 0..=max_steps {
        let d = diagnose(s, &model, cfg.folds)?;
        rungs.push(Rung {
            added: model.last().map(ModelEffect::kind),
            heldout_rms: d.fit.heldout_rms,
            fit_percent: d.fit.fit_percent,
        });
        let Some(verdict) = d.verdict.filter(|_| step < max_steps) else { break };
        let Some(e) = search::candidate(s, &model, verdict)? else { break };
        model.push(e);
        refine(s, &mut model)?;
    }
    Ok((rungs, model))
}

/// Re-fits every effect's nonlinear parameter with the others in place: an effect
/// found while another was still missing (a pitch searched against a residual that
/// also held an offset) is then corrected.
///
/// # Errors
/// When a model cannot be fitted.
pub fn refine(s: &Signals, model: &mut [ModelEffect]) -> Result<()> {
    refine_where(s, model, |_| true)
}

/// As [`refine`], for the effects whose kind `take` accepts (the diagnosis scores a
/// candidate with those of its role searched again beside it).
///
/// # Errors
/// When a model cannot be fitted.
pub(crate) fn refine_where(
    s: &Signals,
    model: &mut [ModelEffect],
    take: impl Fn(EffectKind) -> bool,
) -> Result<()> {
    if model.len() < 2 {
        return Ok(());
    }
    for i in 0..model.len() {
        if !take(model[i].kind()) || model[i].identified().searched().is_empty() {
            continue;
        }
        if let Some(e) = search::candidate_again(s, model, i)? {
            model[i] = e;
        }
    }
    Ok(())
}

/// Fewest moving samples (faster than the mask's 1 mm/s) the fits accept.
pub const MIN_MOVING_SAMPLES: usize = 500;

/// Prepares a measurement for identification with `cfg`'s filter, and checks it as a
/// [`Session`] does (which also keeps the base fit the checks make, and every stage
/// after it: the way to fit and diagnose a record).
///
/// # Errors
/// An invalid measurement or settings, a record the sanity checks refuse
/// ([`sanity::check_measurement`]), or one with too little motion to fit the base
/// model (fewer than [`MIN_MOVING_SAMPLES`] moving samples; a presliding step
/// experiment is read by [`experiments::steps::analyse_steps`] instead).
pub fn prepare_measurement(
    m: &crate::identify::data::measurement::Measurement,
    cfg: &IdentifyConfig,
) -> Result<Signals> {
    let s = prepare_signals(m, cfg)?;
    let base = |s: &Signals| session::fit_base(s, cfg.folds);
    sanity::check_measurement(
        m,
        &s,
        m.force_unit == crate::identify::data::measurement::ForceUnit::Volt,
        || base(&s),
        base,
    )?;
    check_motion(&s)?;
    Ok(s)
}

/// Checks that a record moves enough for the motion fits.
///
/// # Errors
/// Fewer than [`MIN_MOVING_SAMPLES`] moving samples; the message points a record at
/// rest under input steps to `arclab steps`.
pub fn check_motion(s: &Signals) -> Result<()> {
    let moving = moving_samples(s);
    if moving < MIN_MOVING_SAMPLES {
        let peak_v = s.v_mps.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        let travel = s.range_m();
        // A record too slow to fit that travels less than a millimetre in all: a unit
        // that shrank it (a header `x [mm]` over metres) is the likelier cause.
        let tiny = travel < 1e-3 && peak_v > 0.0;
        let unit = if tiny {
            format!(
                " x travels {} mm in all at up to {} mm/s as read (the header's unit applied): if the numbers \
                 are metres under a header `x [mm]`, name the column `x [m]`;",
                crate::identify::data::measurement::sig4(travel * 1e3),
                crate::identify::data::measurement::sig4(peak_v * 1e3)
            )
        } else {
            String::new()
        };
        return Err(Error::invalid(
            "data.x",
            format!(
                "only {moving} samples move faster than 1 mm/s (at least {MIN_MOVING_SAMPLES} are needed to fit \
                 mass, viscous and Coulomb friction);{unit} a record at rest under input steps is a presliding \
                 experiment: read it with `arclab steps`"
            ),
        ));
    }
    Ok(())
}

/// The filtered signals of a measurement, without the check that it moves enough to
/// fit (for callers that read a record at rest another way, as the model page does);
/// the record's defects are left out ([`prepare_inspected`]).
///
/// # Errors
/// An invalid measurement or settings.
pub fn prepare_signals(
    m: &crate::identify::data::measurement::Measurement,
    cfg: &IdentifyConfig,
) -> Result<Signals> {
    Ok(prepare_inspected(m, cfg)?.0)
}

/// The record's defects ([`quality::inspect`]) and the filtered signals with the
/// samples they spoil left out of every fit ([`signals::prepare_excluding`]); the
/// quality says how much was left out.
///
/// # Errors
/// An invalid measurement or settings.
pub fn prepare_inspected(
    m: &crate::identify::data::measurement::Measurement,
    cfg: &IdentifyConfig,
) -> Result<(Signals, Quality)> {
    cfg.validate()?;
    m.validate()?;
    let mut q = quality::inspect(&m.t_s, &m.u_v, &m.x_m, signals::quantum(&m.x_m));
    let repaired = q.repaired_position(&m.x_m);
    let x = repaired.as_deref().unwrap_or(&m.x_m);
    let s = signals::prepare_excluding(&m.t_s, &m.u_v, x, cfg.cutoff_hz, &q.bad_ranges())?;
    q.excluded_fraction = s.spoiled_count() as f64 / s.len().max(1) as f64;
    q.words = q.lines(m.force_unit.symbol());
    Ok((s, q))
}

/// Samples faster than the motion mask's 1 mm/s: the motion fits need at least
/// [`MIN_MOVING_SAMPLES`].
pub fn moving_samples(s: &Signals) -> usize {
    s.moving.iter().filter(|k| **k).count()
}
