//! The identification as one pipeline with one owner: a measurement, its record checks
//! ([`sanity`], [`check_motion`]), the record's defects and the checked signals
//! ([`prepare_inspected`]: [`crate::identify::data::quality`]), the model
//! fitted for a list of effects ([`fit_kinds`]), its diagnosis ([`diagnose_fitted`])
//! and its views ([`analyse`]).
//!
//! Each stage runs once and is kept: the checks and the signals for the session's
//! life, the fitted models, their diagnoses and their views for the [`CACHED`] most
//! recently used lists of effects. The checks read the base model's fit, which is also
//! the fitted model of the empty list; a diagnosis starts from its model's fit (no
//! second fit of the same model), and the views read the prediction from that fit (no
//! second design). `arclab diagnose` and `arclab fit`, the model page's worker
//! (`wasm_model::ModelSession`) and the lab's `diagnoseCsv` all run through it.

use crate::identify::data::sanity;
use crate::identify::data::sanity::BaseFit;
use crate::identify::data::signals::Signals;
use crate::identify::diagnosis::diagnose::{diagnose_fitted, Diagnosis};
use crate::identify::model::design::FitReport;

use crate::error::Result;
use crate::identify::data::measurement::{ForceUnit, Measurement};
use crate::identify::data::quality::{Quality, MAX_EXCLUDED_FRACTION};
use crate::identify::model::rig::to_rig;
use crate::identify::model::saved::{compare, Comparison, SavedModel};
use crate::identify::views::analyse::{analyse, travel_of, Analysis, PageViews};
use crate::identify::views::closed_loop::{
    closed_loop_of, controller_in_comments, LoopFigures, MeasuredLoop, Rung,
};
use crate::identify::{check_motion, fit_kinds, prepare_inspected, EffectKind, IdentifyConfig, ModelEffect};

/// Lists of effects whose fitted model, diagnosis and views a session keeps (the
/// current model and the ones before it, for the page's overlays and ladder).
pub const CACHED: usize = 4;

/// A model fitted to a session's signals.
#[derive(Debug, Clone, PartialEq)]
pub struct Fitted {
    /// The model: the effects in the order asked for, each nonlinear parameter found
    /// by search and refined with the others in place.
    pub model: Vec<ModelEffect>,
    /// Its fit, forces reported in the measurement's unit.
    pub fit: FitReport,
}

/// The stages kept for one list of effects.
struct Entry {
    fitted: Fitted,
    diagnosis: Option<Diagnosis>,
}

/// The most recently used values, at most [`CACHED`], the latest last.
struct Recent<K, V> {
    items: Vec<(K, V)>,
}

impl<K: PartialEq, V> Recent<K, V> {
    fn new() -> Self {
        Recent { items: Vec::new() }
    }

    /// The index of `key`'s value, made the most recent (the last).
    fn find(&mut self, key: &K) -> Option<usize> {
        let i = self.items.iter().position(|(k, _)| k == key)?;
        let hit = self.items.remove(i);
        self.items.push(hit);
        Some(self.items.len() - 1)
    }

    /// Keeps `value` as the most recent, dropping the least recent beyond [`CACHED`].
    fn insert(&mut self, key: K, value: V) -> &mut V {
        self.items.retain(|(k, _)| *k != key);
        if self.items.len() >= CACHED {
            self.items.remove(0);
        }
        self.items.push((key, value));
        let last = self.items.len() - 1;
        &mut self.items[last].1
    }
}

/// What a session is built on: the measurement, the settings and the prepared signals
/// (fixed for the session's life).
struct Data {
    m: Measurement,
    cfg: IdentifyConfig,
    s: Signals,
    /// The record's defects, left out of `s`'s fits.
    q: Quality,
}

impl Data {
    /// The record's own loop ([`Session::own_loop`]).
    fn own_loop(&self) -> Result<Option<MeasuredLoop>> {
        if self.m.yd_m.is_none() {
            return Ok(None);
        }
        let q = self.s.quantum_m.unwrap_or(0.0);
        Ok(controller_in_comments(&self.m.comments)?.map(|c| MeasuredLoop::lab(c, q)))
    }

    /// Fits the base plus `effects`, forces reported in the measurement's unit.
    fn fit(&self, effects: &[EffectKind]) -> Result<Fitted> {
        let (model, mut fit) = fit_kinds(&self.s, effects, &self.cfg)?;
        fit.set_force_unit(self.m.force_unit);
        Ok(Fitted { model, fit })
    }
}

/// One measurement under identification: every stage from its checks to its views,
/// each computed once and kept (see the [module](self)).
pub struct Session {
    data: Data,
    /// The record checks' outcome, once run.
    checked: Option<Result<()>>,
    /// Fitted models (and their diagnoses) by list of effects.
    models: Recent<Vec<EffectKind>, Entry>,
    /// Views by list of effects and window length (its bits).
    analyses: Recent<(Vec<EffectKind>, u64), Analysis>,
}

impl Session {
    /// A session on `m`: the settings and the measurement validated, the signals
    /// filtered and differentiated. The record is not checked yet (a record at rest
    /// is accepted: [`check_motion`] on [`Session::signals`] tells, and the fitting
    /// stages refuse it).
    ///
    /// # Errors
    /// Invalid settings or an invalid measurement (as [`prepare_inspected`]).
    pub fn new(m: Measurement, cfg: IdentifyConfig) -> Result<Session> {
        let (s, q) = prepare_inspected(&m, &cfg)?;
        Ok(Session {
            data: Data { m, cfg, s, q },
            checked: None,
            models: Recent::new(),
            analyses: Recent::new(),
        })
    }

    /// The measurement, as loaded.
    pub fn measurement(&self) -> &Measurement {
        &self.data.m
    }

    /// The settings of the identification.
    pub fn config(&self) -> &IdentifyConfig {
        &self.data.cfg
    }

    /// The record's defects, found before anything was fitted and left out of every
    /// fit ([`prepare_inspected`]).
    pub fn quality(&self) -> &Quality {
        &self.data.q
    }

    /// The prepared signals, checked or not (see [`Session::checked`]).
    pub fn signals(&self) -> &Signals {
        &self.data.s
    }

    /// The signals the fits use, once the record passed its checks: the sanity checks
    /// of [`sanity::check_measurement`] (reading the base model's fit, which is kept as
    /// the fitted model of no effects), then [`check_motion`]. Run once; later calls
    /// give the same outcome.
    ///
    /// # Errors
    /// The first finding about the record (a still or flipped signal, units that do not
    /// look like the header's, too little motion), naming the column.
    pub fn checked(&mut self) -> Result<&Signals> {
        let outcome = match self.checked.take() {
            Some(outcome) => outcome,
            None => self.run_checks(),
        };
        self.checked = Some(outcome.clone());
        outcome.map(|()| &self.data.s)
    }

    fn run_checks(&mut self) -> Result<()> {
        let data = &self.data;
        if data.q.excluded_fraction > MAX_EXCLUDED_FRACTION {
            return Err(defects_left_too_little(&data.q, &data.s, data.m.force_unit));
        }
        let volts = data.m.force_unit == ForceUnit::Volt;
        let mut base = None;
        let found = sanity::check_measurement(
            &data.m,
            &data.s,
            volts,
            || {
                let fitted = data.fit(&[]).ok()?;
                let signs = base_signs(&fitted.fit);
                base = Some(fitted);
                signs
            },
            |s| fit_base(s, data.cfg.folds),
        );
        if let Some(fitted) = base {
            self.models.insert(Vec::new(), Entry { fitted, diagnosis: None });
        }
        found?;
        check_motion(&self.data.s).map_err(|e| match self.data.q.is_clean() {
            true => e,
            false => defects_left_too_little(&self.data.q, &self.data.s, self.data.m.force_unit),
        })
    }

    /// The base model plus `effects`, fitted ([`fit_kinds`]: each effect's nonlinear
    /// parameter searched in the order given, refined with the others in place).
    ///
    /// # Errors
    /// A record refused by its checks ([`Session::checked`]), an effect named twice,
    /// or one that cannot be fitted to this data.
    pub fn fitted(&mut self, effects: &[EffectKind]) -> Result<&Fitted> {
        self.checked()?;
        Ok(&entry(&self.data, &mut self.models, effects)?.fitted)
    }

    /// The diagnosis of the base model plus `effects` ([`diagnose_fitted`] from its
    /// fit), forces reported in the measurement's unit.
    ///
    /// # Errors
    /// As [`Session::fitted`].
    pub fn diagnosis(&mut self, effects: &[EffectKind]) -> Result<&Diagnosis> {
        self.checked()?;
        Ok(diagnosed(&self.data, &mut self.models, effects)?.1)
    }

    /// The model's fit, diagnosis and prediction with its motion simulated over
    /// windows of `window_s` ([`analyse`]).
    ///
    /// # Errors
    /// As [`Session::fitted`], and a window shorter than one sample.
    pub fn analysis(&mut self, effects: &[EffectKind], window_s: f64) -> Result<&Analysis> {
        self.checked()?;
        analysed(&self.data, &mut self.models, &mut self.analyses, effects, window_s)
    }

    /// Everything the model page draws for the base plus `effects`
    /// ([`page_views`](crate::identify::views::analyse::page_views) of [`Session::analysis`]).
    ///
    /// # Errors
    /// As [`Session::analysis`].
    pub fn page_views(&mut self, effects: &[EffectKind], window_s: f64) -> Result<PageViews> {
        self.checked()?;
        let a = analysed(&self.data, &mut self.models, &mut self.analyses, effects, window_s)?;
        Ok(crate::identify::views::analyse::page_views(&self.data.s, a))
    }
}

/// A saved model judged on a session's record, nothing refitted ([`Session::validate_saved`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Validation {
    /// The saved model's figures on this record.
    pub comparison: Comparison,
    /// The same effects refitted here: their force residual RMS (moving samples), in
    /// the record's unit, for reference.
    pub refit_residual_rms: f64,
    /// In the record's loop, when one is given: the saved model's figures, then the
    /// refitted model's.
    pub closed_loop: Option<[LoopFigures; 2]>,
}

impl Session {
    /// The saved model `saved` judged on this record without a refit
    /// ([`crate::identify::model::saved::compare`]), beside the same effects refitted
    /// here, and both run in the loop `lp` when it is given.
    ///
    /// # Errors
    /// A record refused by its checks, a model in another force unit or lacking a
    /// parameter, a loop the record cannot be replayed in (no `yd`).
    pub fn validate_saved(&mut self, saved: &SavedModel, lp: Option<&MeasuredLoop>) -> Result<Validation> {
        self.checked()?;
        let unit = self.data.m.force_unit;
        let comparison = compare(saved, &self.data.s, unit)?;
        let f = self.fitted(&saved.kinds())?.clone();
        let closed_loop = match lp {
            None => None,
            Some(lp) => {
                let travel = travel_of(&self.data.s);
                let mine = closed_loop_of(&saved.rig(travel, 1.0)?, lp, &self.data.m)?;
                let refit = closed_loop_of(
                    &to_rig(&f.model, &f.fit.params, &f.fit.thetas, travel)?,
                    lp,
                    &self.data.m,
                )?;
                Some([
                    LoopFigures::of(&mine, lp, comparison.residual_rms, comparison.floor_rms, unit),
                    LoopFigures::of(&refit, lp, f.fit.heldout_rms, comparison.floor_rms, unit),
                ])
            }
        };
        Ok(Validation { comparison, refit_residual_rms: f.fit.residual_rms, closed_loop })
    }

    /// The record's own loop, when it names its controller in a comment
    /// ([`crate::identify::views::closed_loop::CONTROLLER_COMMENT`]) and holds `yd`:
    /// that controller behind an encoder of the record's quantum.
    ///
    /// # Errors
    /// A controller comment that is not a controller.
    pub fn own_loop(&self) -> Result<Option<MeasuredLoop>> {
        self.data.own_loop()
    }

    /// The ladder of `effects` run in the record's loop `lp`: the base, then each
    /// effect added in the order given, each rung fitted here ([`Session::fitted`]) and
    /// driven in closed loop on the record's reference
    /// ([`crate::identify::views::closed_loop::closed_loop_of`]), over the travel
    /// the motion views give it.
    ///
    /// # Errors
    /// As [`Session::fitted`]; a record without `yd`; a fitted model the plant cannot run.
    pub fn closed_loop_ladder(&mut self, lp: &MeasuredLoop, effects: &[EffectKind]) -> Result<Vec<Rung>> {
        let travel = travel_of(self.signals());
        let mut rungs = Vec::with_capacity(effects.len() + 1);
        for i in 0..=effects.len() {
            let f = self.fitted(&effects[..i])?.clone();
            let rig = to_rig(&f.model, &f.fit.params, &f.fit.thetas, travel)?;
            rungs.push(Rung {
                effects: effects[..i].iter().map(ToString::to_string).collect(),
                heldout_rms: f.fit.heldout_rms,
                closed_loop: closed_loop_of(&rig, lp, &self.data.m)?,
            });
        }
        Ok(rungs)
    }
}

/// The kept stages of `effects`, the model fitted first if it is not kept.
fn entry<'a>(
    data: &Data,
    models: &'a mut Recent<Vec<EffectKind>, Entry>,
    effects: &[EffectKind],
) -> Result<&'a mut Entry> {
    let key = effects.to_vec();
    if let Some(i) = models.find(&key) {
        return Ok(&mut models.items[i].1);
    }
    let fitted = data.fit(effects)?;
    Ok(models.insert(key, Entry { fitted, diagnosis: None }))
}

/// The fitted model of `effects` and its diagnosis, each computed if it is not kept.
fn diagnosed<'a>(
    data: &Data,
    models: &'a mut Recent<Vec<EffectKind>, Entry>,
    effects: &[EffectKind],
) -> Result<(&'a Fitted, &'a Diagnosis)> {
    let e = entry(data, models, effects)?;
    let d = match e.diagnosis.take() {
        Some(d) => d,
        None => {
            let mut d = diagnose_fitted(&data.s, &e.fitted.model, e.fitted.fit.clone(), data.cfg.folds)?;
            d.set_force_unit(data.m.force_unit);
            // The words in the data's force unit (diagnose_fitted says them in volts).
            d.regions = crate::identify::diagnosis::locate::words(
                &data.s,
                &d.fit.residual,
                &crate::identify::diagnosis::diagnose::explaining(&d.candidates),
                data.m.force_unit,
            );
            d.record = data.q.clone();
            d
        }
    };
    let d = e.diagnosis.insert(d);
    Ok((&e.fitted, d))
}

/// The refusal of a record whose defects leave too little motion to fit: the cause
/// (each defect) and the fix.
fn defects_left_too_little(q: &Quality, s: &Signals, unit: ForceUnit) -> crate::error::Error {
    let moving = crate::identify::moving_samples(s);
    crate::error::Error::invalid(
        "data",
        format!(
            "the record's defects spoil {:.1} % of it ({}); {moving} samples are left that move faster than \
             1 mm/s, and no fit is drawn from what the defects left (at most {:.0} % may be spoiled, and at least \
             {} moving samples are needed). Fix the record: log the input before its limit, re-read a frozen or \
             glitching encoder, fit joined logs one by one",
            100.0 * q.excluded_fraction,
            q.defects.iter().map(|d| d.text(unit.symbol())).collect::<Vec<_>>().join("; "),
            100.0 * MAX_EXCLUDED_FRACTION,
            crate::identify::MIN_MOVING_SAMPLES
        ),
    )
}

/// The views of `effects` over windows of `window_s`, computed if they are not kept.
fn analysed<'a>(
    data: &Data,
    models: &mut Recent<Vec<EffectKind>, Entry>,
    analyses: &'a mut Recent<(Vec<EffectKind>, u64), Analysis>,
    effects: &[EffectKind],
    window_s: f64,
) -> Result<&'a Analysis> {
    let key = (effects.to_vec(), window_s.to_bits());
    if let Some(i) = analyses.find(&key) {
        return Ok(&analyses.items[i].1);
    }
    let (fitted, d) = diagnosed(data, models, effects)?;
    // A controller comment that does not read as one only means no loop view here (the
    // record's checks say what is wrong with the record).
    let own = data.own_loop().ok().flatten();
    let a = analyse(&data.m, &data.s, &fitted.model, d, window_s, own.as_ref())?;
    Ok(analyses.insert(key, a))
}

/// What the sanity checks read of a base model's fit: its unconstrained mass, viscous
/// and Coulomb coefficients, their shares of the input, and how much of it they
/// explain (`None` for another model, or an input that does not vary).
pub fn base_signs(fit: &FitReport) -> Option<BaseFit> {
    let u = &fit.unconstrained;
    let (&[(_, mass), (_, viscous), (_, coulomb)], &[a, b, c]) = (u.coef.as_slice(), u.share.as_slice())
    else {
        return None;
    };
    fit.effects.is_empty().then_some(BaseFit {
        coef: [mass, viscous, coulomb],
        share: [a, b, c],
        fit_percent: u.fit_percent,
    })
}

/// Fits the base model to `s` (cross-validated on `folds` blocks) for the sanity
/// checks: [`base_signs`] of it, `None` when it cannot be fitted.
pub fn fit_base(s: &Signals, folds: usize) -> Option<BaseFit> {
    base_signs(&crate::identify::model::design::fit(s, &[], folds).ok()?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identify::diagnosis::diagnose::diagnose;
    use crate::identify::model::design::design;
    use crate::identify::{fit_effects, prepare_measurement};
    use crate::teach::mysteries::mystery_measurement;

    #[test]
    fn each_stage_is_what_the_hand_composed_pipeline_gave() {
        let m = mystery_measurement("bumpy-road", 1).expect("mystery");
        let cfg = IdentifyConfig::default();
        let s = prepare_measurement(&m, &cfg).expect("prepares");
        let mut session = Session::new(m, cfg).expect("prepares");
        assert_eq!(session.checked().expect("passes its checks"), &s);
        for effects in [&[][..], &[EffectKind::Cogging]] {
            let names: Vec<&str> = effects.iter().map(|k| k.name()).collect();
            let (model, fit) = fit_effects(&s, &names, &cfg).expect("fits");
            let mut d = diagnose(&s, &model, cfg.folds).expect("diagnoses");
            d.set_force_unit(ForceUnit::Volt);
            // (The session adds the record's defects, found before the signals.)
            d.record = session.quality().clone();
            let f = session.fitted(effects).expect("fits");
            assert_eq!((&f.model, &f.fit), (&model, &fit));
            assert_eq!(session.diagnosis(effects).expect("diagnoses"), &d);
            // The prediction comes from the fit: the output regressed on is the design's.
            let a = session.analysis(effects, 0.1).expect("analyses");
            assert_eq!(a.prediction.u_meas_v, design(&s, &model).y);
            assert_eq!(a.diagnosis, d);
        }
    }

    #[test]
    fn a_refused_record_is_refused_the_same_way_every_time() {
        let mut m = mystery_measurement("uphill", 1).expect("mystery");
        m.x_m.iter_mut().for_each(|x| *x = -*x);
        let cfg = IdentifyConfig::default();
        let direct = prepare_measurement(&m, &cfg).expect_err("x flipped").to_string();
        let mut session = Session::new(m, cfg).expect("prepares");
        let first = session.checked().expect_err("x flipped").to_string();
        assert!(first.contains("negative mass"), "{first}");
        assert_eq!(first, direct);
        assert_eq!(session.diagnosis(&[]).expect_err("refused").to_string(), first);
        assert_eq!(session.fitted(&[EffectKind::Offset]).expect_err("refused").to_string(), first);
    }

    #[test]
    fn the_least_recently_used_stage_is_dropped_first() {
        let mut r: Recent<u32, u32> = Recent::new();
        for k in 0..CACHED as u32 {
            r.insert(k, 10 * k);
        }
        assert_eq!(r.find(&0), Some(CACHED - 1), "a hit becomes the most recent");
        r.insert(99, 990);
        assert_eq!(r.items.len(), CACHED);
        assert_eq!(r.find(&1), None, "the least recent went");
        assert!(r.find(&0).is_some() && r.find(&99).is_some());
    }
}
