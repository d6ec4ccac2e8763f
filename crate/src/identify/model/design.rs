//! The model being fitted: the base (inertia + viscous + Coulomb) plus effects of the
//! catalogue, each with its nonlinear parameters fixed; everything else enters
//! linearly and is fitted by least squares.

use serde::Serialize;

pub use crate::effects::coulomb::SIGN_EPS_MPS;
pub use crate::effects::presliding::{bristle_path, DAMPING_VD_MPS as PRESLIDING_DAMPING_VD_MPS};
use crate::effects::{Base, Record, TimeWindow, Violation};
use crate::error::Result;
use crate::identify::data::measurement::{sig4, ForceUnit};
use crate::identify::data::signals::Signals;
pub use crate::identify::model::catalogue::{EffectKind, ModelEffect, Param, Params, COULOMB, VISCOUS};
use crate::identify::model::lsq;
use crate::identify::model::lsq::LinearFit;

pub use crate::identify::data::signals::REST_SPEED_MPS;

/// The result of fitting a model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitReport {
    /// Effects of the model, in order.
    pub effects: Vec<EffectKind>,
    /// Every parameter, by name (the units are in `param_units`).
    pub params: Params,
    /// What each effect of the model shows of itself (its own parameters, in order).
    #[serde(skip)]
    pub shown: Vec<Vec<(Param, f64)>>,
    /// Each effect's fitted linear coefficients, in the order of its
    /// [`crate::effects::Identified::coefficients`].
    #[serde(skip)]
    pub thetas: Vec<Vec<f64>>,
    /// RMS of the force residual `u - f_model` \[V\].
    pub residual_rms: f64,
    /// RMS of the residual on held-out blocks \[V\].
    pub heldout_rms: f64,
    /// Held-out mean square per block [V^2].
    #[serde(skip)]
    pub heldout_block_ms: Vec<f64>,
    /// Fit of the force prediction, `100 (1 - |r| / |u - mean u|)` [%].
    pub fit_percent: f64,
    /// The residual, one value per sample \[V\].
    #[serde(skip)]
    pub residual: Vec<f64>,
    /// The output regressed on, one value per sample (the filtered input, delayed by
    /// half a sample and by a `delay` effect) \[V\]: the model's force prediction is
    /// `y - residual`. Kept with the residual (empty when that is).
    #[serde(skip)]
    pub y: Vec<f64>,
    /// The least-squares fit of every column before any is held at its bound or left
    /// out as collinear (the sanity checks read the base model's signs from it). Empty
    /// when the residual is.
    #[serde(skip)]
    pub unconstrained: Unconstrained,
    /// Parameters whose unconstrained best fit lies outside their physical range
    /// ([`crate::identify::model::bounds`]); sign-bounded ones are held at their bound in `params`.
    pub violations: Vec<Violation>,
    /// Parameters that are the same force on this data (their columns linearly
    /// dependent): the one added last is held at zero.
    pub collinear: Vec<Collinearity>,
    /// Pairs of fitted parameters whose estimates correlate above [`REPORTED_CORRELATION`]
    /// in magnitude (both kept: the data separate them, but barely), with the kind of
    /// record that would separate them better.
    pub correlated: Vec<Correlated>,
    /// The unit forces are in (the data's `u`; the keys of `params` keep the volt
    /// spelling of the paper, `param_units` gives each one's unit in this one).
    pub force_unit: ForceUnit,
    /// The unit of every parameter, in the data's force unit (`"N s^2/m"`).
    pub param_units: std::collections::BTreeMap<Param, String>,
    /// Standard error of each linear parameter the fit estimated (held-at-zero and
    /// derived ones have none), from a jackknife over contiguous segments of the record
    /// ([`lsq::Uncertainty`]), in the parameter's unit; empty for a candidate's fit.
    pub std_errors: Params,
    /// The segments the jackknife left out in turn (its degrees of freedom are one
    /// fewer): the 95 % interval is `value +- t_95(segments - 1) * std_error`.
    pub jackknife_segments: usize,
    /// The half-width of each `std_errors` entry's 95 % interval,
    /// `t_95(jackknife_segments - 1) * std_error` (Student's t), in the parameter's unit;
    /// for the parameters of `refitted_intervals`, the whole fit's jackknife instead.
    pub interval_95: Params,
    /// Parameters whose interval comes from the jackknife of the whole fit, searched
    /// values searched again ([`crate::identify::searched`], Student's t of
    /// `GROUPS - 1` degrees of freedom): every searched one, and each linear one whose
    /// interval that widens.
    pub refitted_intervals: Vec<Param>,
}

/// The unconstrained least-squares fit of a model's whole design, as the first step of
/// [`fit`] computes it (before the projection onto the sign bounds).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Unconstrained {
    /// Each column's parameter and coefficient, in the design's order (the base
    /// model's mass, viscous and Coulomb first).
    pub coef: Vec<(Param, f64)>,
    /// Each column's force (its coefficient times its RMS on the fitted samples) as a
    /// signed share of the output's RMS spread there (empty when the output does not
    /// vary).
    pub share: Vec<f64>,
    /// Share of the output's spread explained, `100 (1 - rms / spread)` [%].
    pub fit_percent: f64,
}

/// Parameters the data cannot tell apart.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Collinearity {
    /// The parameters whose columns are linearly dependent on this data.
    pub params: Vec<Param>,
    /// The one left out of the fit (held at zero).
    pub dropped: Param,
    /// The effects of the model the parameters belong to, in the model's order (the
    /// base model's mass, viscous and Coulomb belong to none).
    pub effects: Vec<EffectKind>,
    /// When the columns are not exactly dependent but nearly: what the fit of both
    /// gave, and why the one kept was kept (`None`: exactly the same force).
    pub near: Option<NearEqual>,
}

/// Two forces the data can tell apart only by a cancelling difference: their
/// estimates correlate near +-1 and, fitted together, they are large and opposite while
/// their sum is small. The one whose fit alone leaves the smaller residual is kept
/// (the better-determined one: it explains what the pair explains).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NearEqual {
    /// Correlation of the two estimates in the fit of both.
    pub correlation: f64,
    /// The two coefficients fitted together, in the order of `params` (each in its
    /// parameter's unit).
    pub together: Vec<f64>,
    /// RMS over the fitted samples of the force the two give together \[V\]: small
    /// against each one's own.
    pub sum_rms: f64,
    /// RMS of the larger of the two forces alone, as fitted together \[V\].
    pub each_rms: f64,
    /// In-sample residual RMS with the kept one alone (the other held at zero) \[V\].
    pub kept_alone_rms: f64,
    /// In-sample residual RMS with the dropped one alone \[V\].
    pub dropped_alone_rms: f64,
}

/// Estimates that correlate above this (in magnitude) are reported as nearly the same
/// force on the data ([`Correlated`]).
pub const REPORTED_CORRELATION: f64 = 0.95;

/// Two fitted parameters the record separates only barely.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Correlated {
    /// The two parameters, by key.
    pub params: [Param; 2],
    /// The correlation of their estimates.
    pub correlation: f64,
    /// The kind of record that tells them apart better.
    pub separate_by: &'static str,
}

impl Correlated {
    /// The pair in words.
    pub fn text(&self) -> String {
        format!(
            "{} and {} are nearly the same force on this record (their estimates correlate at {:.3}): each one's interval is wide along the other; {} would separate them",
            self.params[0].label(),
            self.params[1].label(),
            self.correlation,
            self.separate_by
        )
    }
}

/// The record that separates the forces of two parameters: rests for a constant force,
/// larger accelerations for a mass, a wider range of speeds for friction laws, more
/// travel for position-dependent forces.
fn separating_record(a: Param, b: Param) -> &'static str {
    let has = |k: &str| a.key().contains(k) || b.key().contains(k);
    if has("offset") || has("constant") {
        "a record with the carriage at rest under load (a force at rest is no friction)"
    } else if has("mass") {
        "a record with larger accelerations at low speed"
    } else if has("viscous") || has("coulomb") || has("stribeck") {
        "a record over a wider range of speeds, slow ones included"
    } else {
        "a record over more travel, at more speeds"
    }
}

/// Estimates that correlate above this (in magnitude) and cancel are nearly the same
/// force on the data (see [`NearEqual`]).
pub const NEAR_CORRELATION: f64 = 0.99;

/// Two nearly equal forces cancel when the force of their sum is below this share of
/// the larger one's.
pub const CANCELLING_SHARE: f64 = 0.5;

impl Collinearity {
    /// What the fit did, in words, forces in `unit` (the data's).
    pub fn text(&self, unit: ForceUnit) -> String {
        let names: Vec<&str> = self.params.iter().map(|p| p.label()).collect();
        let Some(n) = &self.near else {
            return format!(
                "{} are the same force on this data; {} is held at zero",
                names.join(" and "),
                self.dropped.label()
            );
        };
        let together: Vec<String> = self
            .params
            .iter()
            .zip(&n.together)
            .map(|(p, v)| format!("{} {}", sig4(*v), p.unit(unit.symbol())))
            .collect();
        let kept = self.params.iter().find(|p| **p != self.dropped).map_or("the other", |p| p.label());
        format!(
            "{} are nearly the same force on this data (their estimates correlate at {:.4}; fitted together they are {}, forces of {} RMS that sum to {} RMS); {} is held at zero: {} alone leaves a residual of {} RMS, {} alone {}",
            names.join(" and "),
            n.correlation,
            together.join(" and "),
            unit.format(n.each_rms),
            unit.format(n.sum_rms),
            self.dropped.label(),
            kept,
            unit.format(n.kept_alone_rms),
            self.dropped.label(),
            unit.format(n.dropped_alone_rms),
        )
    }
}

impl std::fmt::Display for Collinearity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text(ForceUnit::Volt))
    }
}

impl FitReport {
    /// Reports forces in `unit` (the data's: the numbers are as fitted).
    pub fn set_force_unit(&mut self, unit: ForceUnit) {
        self.force_unit = unit;
        self.param_units = self.params.keys().map(|p| (*p, p.unit(unit.symbol()))).collect();
    }

    /// True when every parameter's unconstrained best fit is physical.
    pub fn physical(&self) -> bool {
        self.violations.is_empty()
    }
}

/// Shifts `y` later by `delay_s` (linear interpolation; the start is held).
fn delayed(y: &[f64], delay_s: f64, dt_s: f64) -> Vec<f64> {
    let idx: Vec<usize> = (0..y.len()).collect();
    delayed_at(y, delay_s, dt_s, &idx)
}

/// [`delayed`] at the samples `idx` only.
fn delayed_at(y: &[f64], delay_s: f64, dt_s: f64, idx: &[usize]) -> Vec<f64> {
    let d = delay_s / dt_s;
    let whole = d.floor() as usize;
    let frac = d - whole as f64;
    idx.iter()
        .map(|&k| {
            let i = k.saturating_sub(whole);
            let j = i.saturating_sub(1);
            (1.0 - frac) * y[i] + frac * y[j]
        })
        .collect()
}

/// The output regressed on: the filtered input, delayed by half a sample (the
/// zero-order hold) plus `delay_s`.
pub fn input_delayed(s: &Signals, delay_s: f64) -> Vec<f64> {
    delayed(&s.u_v, 0.5 * s.dt_s + delay_s, s.dt_s)
}

/// [`input_delayed`] at the samples `idx` only (each below [`Signals::len`]).
pub fn input_delayed_at(s: &Signals, delay_s: f64, idx: &[usize]) -> Vec<f64> {
    delayed_at(&s.u_v, 0.5 * s.dt_s + delay_s, s.dt_s, idx)
}

/// The record as an effect's regressors see it.
pub fn record(s: &Signals) -> Record<'_> {
    Record {
        t_s: &s.t_s,
        x_m: &s.x_m,
        v_mps: &s.v_mps,
        a_mps2: &s.a_mps2,
        a_raw_mps2: &s.a_raw_mps2,
        u_v: &s.u_raw_v,
        sign: &s.sign,
    }
}

/// True when an effect of `effects` replaces the base model's `kind` (presliding its
/// Coulomb jump).
pub fn replaced(effects: &[ModelEffect], kind: EffectKind) -> bool {
    effects.iter().any(|e| e.kind().candidate().is_some_and(|c| c.replaces.contains(&kind)))
}

/// Appends the columns (and their parameters) that effect `e` adds to the base model,
/// through the identification filter where its regressors need it (nonlinear in the
/// filtered signals); none for an effect that shifts the input (a delay).
pub fn effect_columns(s: &Signals, e: &ModelEffect, names: &mut Vec<Param>, cols: &mut Vec<Vec<f64>>) {
    let from = cols.len();
    if effect_columns_raw(s, e, names, cols) {
        let mut refs: Vec<&mut [f64]> = cols[from..].iter_mut().map(Vec::as_mut_slice).collect();
        s.filter_in_place(&mut refs);
    }
}

/// As [`effect_columns`], before the identification filter: returns whether the
/// appended columns still need it ([`Signals::filter_in_place`]). Each column is the
/// effect's own `phi` over the record ([`crate::effects::Identified::columns`]).
pub fn effect_columns_raw(
    s: &Signals,
    e: &ModelEffect,
    names: &mut Vec<Param>,
    cols: &mut Vec<Vec<f64>>,
) -> bool {
    let id = e.identified();
    let from = cols.len();
    id.columns(&record(s), cols);
    names.extend(id.coefficients().iter().take(cols.len() - from).map(Param));
    e.kind().candidate().is_some_and(|c| c.filtered)
}

/// How many columns a candidate of `kind` adds to the base model ([`effect_columns`]).
pub fn added_columns(kind: EffectKind) -> usize {
    kind.typical().identified().coefficients().len()
}

/// Regressor columns of a model, their parameter names, and the fitted output.
pub struct Design {
    /// Parameter of each column.
    pub names: Vec<Param>,
    /// Columns.
    pub cols: Vec<Vec<f64>>,
    /// The effect of the model each column belongs to (`None`: the base model's).
    pub owners: Vec<Option<usize>>,
    /// The output regressed on (filtered input, delayed by a `delay` effect).
    pub y: Vec<f64>,
}

/// Builds the regressors of the base plus `effects`: inertia, viscous and Coulomb
/// friction (unless an effect replaces its jump), then each effect's own columns.
pub fn design(s: &Signals, effects: &[ModelEffect]) -> Design {
    let mut names = vec![Param::MASS, VISCOUS];
    let mut cols = vec![s.a_mps2.clone(), s.v_mps.clone()];
    if !replaced(effects, EffectKind::Coulomb) {
        names.push(COULOMB);
        cols.push(s.coulomb.clone());
    }
    let mut owners = vec![None; cols.len()];
    // The input is held over each sample (zero-order hold), so on average it acts half
    // a sample late; the base model includes that, a `delay` effect adds to it.
    let mut y = input_delayed(s, 0.0);
    for (i, e) in effects.iter().enumerate() {
        match e.identified().input_delay_s() {
            Some(delay_s) => y = input_delayed(s, delay_s),
            None => {
                effect_columns(s, e, &mut names, &mut cols);
                owners.resize(cols.len(), Some(i));
            }
        }
    }
    Design { names, cols, owners, y }
}

/// Fits the model's linear parameters, with cross-validation on `folds` blocks.
///
/// # Errors
/// A system that cannot be solved (too few samples).
pub fn fit(s: &Signals, effects: &[ModelEffect], folds: usize) -> Result<FitReport> {
    fit_with(s, effects, folds, true)
}

/// As [`fit`]; without the per-sample series (the residual and the output, left
/// empty) and the unconstrained fit unless `residual`.
pub(crate) fn fit_with(
    s: &Signals,
    effects: &[ModelEffect],
    folds: usize,
    residual: bool,
) -> Result<FitReport> {
    let d = design(s, effects);
    fit_view(s, &d.view(), effects, folds, residual)
}

/// A design whose columns are borrowed: the base model's from a [`Design`] built once,
/// a candidate's own beside them ([`Design::with_effect`]).
pub(crate) struct DesignView<'a> {
    names: Vec<Param>,
    cols: Vec<&'a [f64]>,
    owners: Vec<Option<usize>>,
    y: &'a [f64],
}

/// A candidate's own columns and output, to be viewed beside a base [`Design`]
/// ([`Design::with_effect`]).
pub(crate) struct Added {
    names: Vec<Param>,
    cols: Vec<Vec<f64>>,
    y: Option<Vec<f64>>,
}

impl Design {
    /// The whole design, borrowed.
    fn view(&self) -> DesignView<'_> {
        DesignView {
            names: self.names.clone(),
            cols: self.cols.iter().map(Vec::as_slice).collect(),
            owners: self.owners.clone(),
            y: &self.y,
        }
    }

    /// The columns and output that `e` adds to this design (of the model `base`):
    /// its own columns, or the delayed input of a delay.
    pub(crate) fn added(s: &Signals, e: &ModelEffect) -> Added {
        let (mut names, mut cols) = (Vec::new(), Vec::new());
        let y = match e.identified().input_delay_s() {
            Some(delay_s) => Some(input_delayed(s, delay_s)),
            None => {
                effect_columns(s, e, &mut names, &mut cols);
                None
            }
        };
        Added { names, cols, y }
    }

    /// This design (of the model `base`) with `e` appended, its columns from `added`:
    /// the same columns, in the same order, and the same output as [`design`] of
    /// `base` and `e` builds anew (the base Coulomb column leaves when `e` replaces it).
    pub(crate) fn with_effect<'a>(
        &'a self,
        base: &[ModelEffect],
        e: &ModelEffect,
        added: &'a Added,
    ) -> DesignView<'a> {
        let mut v = self.view();
        let replaces = e.kind().candidate().is_some_and(|c| c.replaces.contains(&EffectKind::Coulomb));
        if replaces && !replaced(base, EffectKind::Coulomb) {
            if let Some(i) = (0..v.names.len()).find(|&i| v.owners[i].is_none() && v.names[i] == COULOMB) {
                v.names.remove(i);
                v.cols.remove(i);
                v.owners.remove(i);
            }
        }
        v.names.extend(&added.names);
        v.cols.extend(added.cols.iter().map(Vec::as_slice));
        v.owners.resize(v.cols.len(), Some(base.len()));
        if let Some(y) = &added.y {
            v.y = y;
        }
        v
    }
}

/// As [`fit_with`], on the design `d` of `effects` (built by [`design`] or viewed by
/// [`Design::with_effect`]).
pub(crate) fn fit_view(
    s: &Signals,
    d: &DesignView<'_>,
    effects: &[ModelEffect],
    folds: usize,
    residual: bool,
) -> Result<FitReport> {
    let keep = &s.moving;
    // Projection onto the sign bounds (an active set): the most violated bounded
    // coefficient is held at its bound (zero: its column leaves the fit) and the rest
    // refitted, until every coefficient is admissible.
    let mut active: Vec<usize> = (0..d.cols.len()).collect();
    let mut violations = Vec::new();
    let mut collinear = Vec::new();
    // The first fit is of every column: the unconstrained one (kept with the residual).
    let mut first: Option<(Vec<f64>, f64)> = None;
    // Standard errors for a full fit (the model's own), not for a candidate's scores.
    let errors = if residual { lsq::Uncertainty::Jackknife } else { lsq::Uncertainty::None };
    let (f, refs): (LinearFit, Vec<&[f64]>) = loop {
        let refs: Vec<&[f64]> = active.iter().map(|&i| d.cols[i]).collect();
        let f = lsq::fit_masked_with_errors(&refs, d.y, Some(keep), folds, errors)?;
        if residual && first.is_none() {
            first = Some((f.coef.clone(), f.rms));
        }
        // Columns that are the same force on this data: the one added last leaves the
        // fit (its effect adds nothing the others do not), and the pair is reported.
        if let Some(group) = f.collinear.first().filter(|_| active.len() > 1) {
            let Some(&last) = group.iter().max() else { break (f, refs) };
            let mut params: Vec<Param> = group.iter().map(|&j| d.names[active[j]]).collect();
            params.sort_by_key(|p| p.key());
            let slots: Vec<usize> = group.iter().map(|&j| active[j]).collect();
            let effects = owning_effects(d, &slots, effects);
            collinear.push(Collinearity { params, dropped: d.names[active[last]], effects, near: None });
            active.remove(last);
            continue;
        }
        // Columns that are nearly the same force (cancelling): the one whose fit alone
        // is the worse leaves the fit.
        if let Some((slot, k)) = near_equal(d, &active, &refs, &f, keep, folds, effects) {
            collinear.push(k);
            active.remove(slot);
            continue;
        }
        let worst = active
            .iter()
            .zip(&f.coef)
            .enumerate()
            .filter_map(|(slot, (&i, &c))| {
                let (lo, meaning) = d.names[i].lower_bound()?;
                (c < lo).then(|| (slot, i, c, meaning, (c - lo) * lsq::column_rms(d.cols[i], keep)))
            })
            .min_by(|a, b| a.4.total_cmp(&b.4));
        match worst {
            Some((slot, i, c, meaning, _)) if active.len() > 1 => {
                violations.push(Violation {
                    param: d.names[i],
                    value: c,
                    range: ">= 0",
                    meaning,
                    projected: true,
                });
                active.remove(slot);
            }
            _ => break (f, refs),
        }
    };
    let full = residual;
    let residual = if full { lsq::residual(&refs, &f.coef, d.y) } else { Vec::new() };
    let kept = || d.y.iter().zip(keep).filter(|(_, k)| **k).map(|(u, _)| *u);
    let count = kept().count().max(1) as f64;
    let mean = kept().sum::<f64>() / count;
    let spread = (kept().map(|u| (u - mean).powi(2)).sum::<f64>() / count).sqrt();
    let unconstrained = match first {
        Some((coef, rms)) => Unconstrained {
            share: if spread > 0.0 {
                coef.iter().zip(&d.cols).map(|(c, col)| c * lsq::column_rms(col, keep) / spread).collect()
            } else {
                Vec::new()
            },
            coef: d.names.iter().copied().zip(coef).collect(),
            fit_percent: if spread > 0.0 { 100.0 * (1.0 - rms / spread) } else { 0.0 },
        },
        None => Unconstrained::default(),
    };
    let mut params = Params::new();
    for n in &d.names {
        params.insert(*n, 0.0);
    }
    for (&i, c) in active.iter().zip(&f.coef) {
        params.insert(d.names[i], *c);
    }
    let std_errors: Params = active
        .iter()
        .zip(&f.std_err)
        .filter(|(_, e)| e.is_finite())
        .map(|(&i, e)| (d.names[i], *e))
        .collect();
    let t95 = lsq::t_quantile_95(f.jackknife_segments.saturating_sub(1));
    let interval_95: Params = std_errors.iter().map(|(p, e)| (*p, t95 * e)).collect();
    let mut correlated = Vec::new();
    if full {
        for a in 0..active.len() {
            for b in a + 1..active.len() {
                let rho = f.correlation.get((a, b)).copied().unwrap_or(0.0);
                if rho.abs() > REPORTED_CORRELATION {
                    let (pa, pb) = (d.names[active[a]], d.names[active[b]]);
                    correlated.push(Correlated {
                        params: [pa, pb],
                        correlation: rho,
                        separate_by: separating_record(pa, pb),
                    });
                }
            }
        }
    }
    let (shown, thetas, derived) = derived_params(s, (&d.names, &d.owners), &mut params, effects);
    violations.extend(derived);
    let param_units = params.keys().map(|p| (*p, p.unit(ForceUnit::Volt.symbol()))).collect();
    Ok(FitReport {
        force_unit: ForceUnit::Volt,
        param_units,
        effects: effects.iter().map(ModelEffect::kind).collect(),
        shown,
        thetas,
        params,
        residual_rms: f.rms,
        heldout_rms: f.heldout_rms,
        heldout_block_ms: f.heldout_block_ms,
        fit_percent: if spread > 0.0 { 100.0 * (1.0 - f.rms / spread) } else { 0.0 },
        residual,
        y: if full { d.y.to_vec() } else { Vec::new() },
        unconstrained,
        violations,
        collinear,
        std_errors,
        jackknife_segments: f.jackknife_segments,
        interval_95,
        refitted_intervals: Vec::new(),
        correlated,
    })
}

/// The effects of `model` that own the columns `slots` of `d`, in the model's order.
fn owning_effects(d: &DesignView<'_>, slots: &[usize], model: &[ModelEffect]) -> Vec<EffectKind> {
    let mut owners: Vec<usize> = slots.iter().filter_map(|&i| d.owners[i]).collect();
    owners.sort_unstable();
    owners.dedup();
    owners.iter().filter_map(|&o| model.get(o)).map(ModelEffect::kind).collect()
}

/// The most correlated pair of the fit `f` (of the columns `active` of `d`) whose
/// estimates correlate above [`NEAR_CORRELATION`] and cancel (see [`NearEqual`]), owned
/// by two different effects of the catalogue (the base model's mass, viscous and Coulomb
/// are not judged: a payload change searched to the record's start is near the mass,
/// and its search, not this check, places it): the slot (in `active`) of the one to
/// drop and the report.
fn near_equal(
    d: &DesignView<'_>,
    active: &[usize],
    refs: &[&[f64]],
    f: &LinearFit,
    keep: &[bool],
    folds: usize,
    model: &[ModelEffect],
) -> Option<(usize, Collinearity)> {
    let p = active.len();
    let mut best: Option<(usize, usize, f64)> = None;
    for a in 0..p {
        for b in a + 1..p {
            let rho = f.correlation.get((a, b)).copied().unwrap_or(0.0);
            let (oa, ob) = (d.owners[active[a]], d.owners[active[b]]);
            if oa.is_none() || ob.is_none() || oa == ob || rho.abs() <= NEAR_CORRELATION {
                continue;
            }
            if best.map_or(true, |(_, _, r)| rho.abs() > r.abs()) {
                best = Some((a, b, rho));
            }
        }
    }
    let (a, b, rho) = best?;
    let (ca, cb) = (f.coef[a], f.coef[b]);
    let each_rms = (ca.abs() * lsq::column_rms(refs[a], keep)).max(cb.abs() * lsq::column_rms(refs[b], keep));
    let sum: Vec<f64> = refs[a].iter().zip(refs[b]).map(|(x, y)| ca * x + cb * y).collect();
    let sum_rms = lsq::column_rms(&sum, keep);
    // (Also when either is not finite.)
    if sum_rms.is_nan() || each_rms.is_nan() || sum_rms >= CANCELLING_SHARE * each_rms {
        return None;
    }
    let alone = |drop: usize| {
        let cols: Vec<&[f64]> =
            refs.iter().enumerate().filter(|(i, _)| *i != drop).map(|(_, c)| *c).collect();
        lsq::fit_masked(&cols, d.y, Some(keep), folds).map_or(f64::INFINITY, |g| g.rms)
    };
    // `a_alone`: b dropped. Ties keep the one added first (the lower slot).
    let (a_alone, b_alone) = (alone(b), alone(a));
    let (drop, kept_rms, dropped_rms) =
        if b_alone < a_alone { (a, b_alone, a_alone) } else { (b, a_alone, b_alone) };
    let mut pair = [(d.names[active[a]], ca), (d.names[active[b]], cb)];
    pair.sort_by_key(|(p, _)| p.key());
    Some((
        drop,
        Collinearity {
            params: pair.iter().map(|(p, _)| *p).collect(),
            dropped: d.names[active[drop]],
            effects: owning_effects(d, &[active[a], active[b]], model),
            near: Some(NearEqual {
                correlation: rho,
                together: pair.iter().map(|(_, c)| *c).collect(),
                sum_rms,
                each_rms,
                kept_alone_rms: kept_rms,
                dropped_alone_rms: dropped_rms,
            }),
        },
    ))
}

/// The times a payload change at `t0_s` may have happened at, as far as the data show:
/// a mass shows only while the carriage accelerates, so the change lies between the
/// last moving sample before `t0_s` and the first at or after it whose acceleration
/// exceeds a tenth of the record's RMS acceleration, widened by the filter's time
/// constant `1 / (2 pi fc)` (the filtered acceleration cannot place it closer).
pub fn payload_interval(s: &Signals, t0_s: f64) -> (f64, f64) {
    let tau = 1.0 / (std::f64::consts::TAU * s.cutoff_hz);
    let n = s.len().max(1) as f64;
    let a_rms = (s.a_mps2.iter().map(|a| a * a).sum::<f64>() / n).sqrt();
    let strong = |k: &usize| s.moving[*k] && s.a_mps2[*k].abs() > 0.1 * a_rms;
    let split = s.t_s.partition_point(|t| *t < t0_s);
    let lo = (0..split).rev().find(strong).map_or(s.t_s[0], |k| s.t_s[k]);
    let hi = (split..s.len()).find(strong).map_or(s.t_s[s.len() - 1], |k| s.t_s[k]);
    (lo - tau, hi + tau)
}

impl TimeWindow for Signals {
    fn interval(&self, t_s: f64) -> (f64, f64) {
        payload_interval(self, t_s)
    }

    fn travelled_m(&self) -> Option<(f64, f64)> {
        let span = crate::identify::diagnosis::locate::span(
            self,
            crate::identify::data::measurement::ForceUnit::Volt,
        )?;
        Some((span.x_min_m, span.x_max_m))
    }
}

/// Each effect's fitted coefficients, in the order of its
/// [`crate::effects::Identified::coefficients`] (a coefficient held at its bound or
/// dropped as collinear is zero).
pub fn effect_thetas(d: &Design, params: &Params, effects: &[ModelEffect]) -> Vec<Vec<f64>> {
    thetas_of((&d.names, &d.owners), params, effects)
}

/// [`effect_thetas`] from a design's parameter names and column owners.
fn thetas_of(d: (&[Param], &[Option<usize>]), params: &Params, effects: &[ModelEffect]) -> Vec<Vec<f64>> {
    let (names, owners) = d;
    effects
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let mut theta = e.theta_vec(1.0);
            let owned = names.iter().zip(owners).filter(|(_, o)| **o == Some(i)).map(|(n, _)| *n);
            for (t, name) in theta.iter_mut().zip(owned) {
                *t = params.get(&name).copied().unwrap_or(0.0);
            }
            theta
        })
        .collect()
}

/// The base model's fitted values.
pub fn base_of(params: &Params) -> Base {
    let get = |k: Param| params.get(&k).copied().unwrap_or(f64::NAN);
    Base { mass: get(Param::MASS), viscous: get(VISCOUS), coulomb: get(COULOMB) }
}

/// What [`derived_params`] gives: what each effect shows, each one's coefficients, and
/// the derived parameters outside their physical range.
type Derived = (Vec<Vec<(Param, f64)>>, Vec<Vec<f64>>, Vec<Violation>);

/// Adds each effect's searched values and the parameters its report derives from the
/// linear coefficients (amplitudes of periodic terms, mass ratio, sigma0, the four
/// direction levels, a spring's rest position, a payload's interval of times); returns
/// what each shows, each one's coefficients and the derived parameters outside their
/// physical range.
fn derived_params(
    s: &Signals,
    d: (&[Param], &[Option<usize>]),
    p: &mut Params,
    effects: &[ModelEffect],
) -> Derived {
    let base = base_of(p);
    let mut bad = Vec::new();
    if base.mass.is_nan() || base.mass <= 0.0 {
        bad.push(Violation::derived(Param::MASS, base.mass, "> 0", "a moving mass that is not positive"));
    }
    let thetas = thetas_of(d, p, effects);
    let mut shown = Vec::with_capacity(effects.len());
    for (e, theta) in effects.iter().zip(&thetas) {
        let id = e.identified();
        for (k, v) in id.searched() {
            p.insert(k, v);
        }
        let (params, violations) = id.report(theta, &base, s);
        for (k, v) in &params {
            p.insert(*k, *v);
        }
        bad.extend(violations);
        shown.push(params);
    }
    (shown, thetas, bad)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::effects::presliding::columns_raw;
    use crate::sim::plant::{BristleDamping, LuGre};

    #[test]
    fn a_design_viewed_with_an_effect_is_the_design_built_anew() {
        let s = crate::identify::data::signals::test_sweep();
        let at = crate::identify::model::catalogue::candidate_at;
        let bases: Vec<Vec<ModelEffect>> = vec![
            vec![],
            vec![at(EffectKind::Presliding, &[3e4])],
            vec![at(EffectKind::Delay, &[1e-3]), at(EffectKind::Offset, &[])],
            vec![at(EffectKind::Cogging, &[0.01])],
        ];
        let cands = [
            at(EffectKind::Stribeck, &[3e-3]),
            at(EffectKind::Presliding, &[5e4]),
            at(EffectKind::Ripple, &[0.013]),
            at(EffectKind::Payload, &[1.1]),
            at(EffectKind::Delay, &[2.5e-3]),
            at(EffectKind::Offset, &[]),
        ];
        for base in &bases {
            let d = design(&s, base);
            for cand in &cands {
                let added = Design::added(&s, cand);
                let view = d.with_effect(base, cand, &added);
                let mut effects = base.clone();
                effects.push(cand.clone());
                let whole = design(&s, &effects);
                let cols: Vec<&[f64]> = whole.cols.iter().map(Vec::as_slice).collect();
                assert_eq!((&view.names, &view.owners), (&whole.names, &whole.owners), "{effects:?}");
                assert!(view.cols == cols && view.y == whole.y.as_slice(), "{effects:?}");
                // (Debug text: equal NaNs compare equal.)
                let viewed = format!("{:?}", fit_view(&s, &view, &effects, 5, false));
                assert_eq!(viewed, format!("{:?}", fit_with(&s, &effects, 5, false)), "{effects:?}");
            }
        }
    }

    #[test]
    fn two_nearly_equal_forces_keep_the_one_that_fits_alone() {
        // Effect 0's column is 1; effect 1's is 1 + 0.02 sin(2 pi x / 13 mm): nearly the
        // same force. The output holds 0.1 of effect 1's plus a small force of the shape
        // of their difference that neither holds alone, which a fit of both reads as
        // large opposite values (0.3 and -0.2).
        let s = crate::identify::data::signals::test_sweep();
        let base = design(&s, &[]);
        let wave: Vec<f64> = s.x_m.iter().map(|x| (std::f64::consts::TAU * x / 0.013).sin()).collect();
        let a = vec![1.0; s.len()];
        let b: Vec<f64> = wave.iter().map(|w| 1.0 + 0.02 * w).collect();
        // The base model's force: mass 0.2, viscous 0.3, Coulomb 0.1 (in its units).
        let f0: Vec<f64> = (0..s.len())
            .map(|k| 0.2 * base.cols[0][k] + 0.3 * base.cols[1][k] + 0.1 * base.cols[2][k])
            .collect();
        let y: Vec<f64> = f0.iter().zip(&b).zip(&wave).map(|((y, b), w)| y + 0.1 * b + 0.004 * w).collect();
        let (pa, pb) =
            (Param(&crate::effects::offset::OFFSET), Param(&crate::effects::asymmetry::DELTA_COULOMB));
        let mut view = DesignView {
            names: base.names.clone(),
            cols: base.cols.iter().map(Vec::as_slice).collect(),
            owners: base.owners.clone(),
            y: &y,
        };
        view.names.extend([pa, pb]);
        view.cols.extend([a.as_slice(), b.as_slice()]);
        view.owners.extend([Some(0), Some(1)]);
        let f = fit_view(&s, &view, &[], 5, false).expect("fits");
        let k = f.collinear.first().expect("the pair is reported");
        let near = k.near.as_ref().expect("as nearly, not exactly, the same force");
        // Effect 1 explains the pair's force alone, effect 0 does not: effect 0 goes,
        // though it came first.
        assert_eq!(k.dropped, pa, "{k:?}");
        assert!(near.correlation.abs() > NEAR_CORRELATION, "{near:?}");
        assert!(near.sum_rms < CANCELLING_SHARE * near.each_rms, "{near:?}");
        assert!(near.kept_alone_rms < near.dropped_alone_rms, "{near:?}");
        assert_eq!(f.params[&pa], 0.0);
        assert!((f.params[&pb] - 0.1).abs() < 0.01, "{:?}", f.params);
        assert!(k.text(ForceUnit::Volt).contains("nearly the same force"), "{}", k.text(ForceUnit::Volt));

        // Without the small force the data tell them apart: nothing is dropped.
        let y: Vec<f64> = f0.iter().zip(&b).map(|(y, b)| y + 0.1 * b).collect();
        view.y = &y;
        let f = fit_view(&s, &view, &[], 5, false).expect("fits");
        assert!(f.collinear.is_empty(), "{:?}", f.collinear);
        assert!((f.params[&pb] - 0.1).abs() < 1e-6 && f.params[&pa].abs() < 1e-6, "{:?}", f.params);
    }

    #[test]
    fn the_presliding_damping_velocity_is_the_papers() {
        let BristleDamping::VelocityDependent { vd_mps } = LuGre::paper().damping else {
            panic!("the paper's damping depends on velocity")
        };
        assert_eq!(vd_mps, PRESLIDING_DAMPING_VD_MPS);
    }

    #[test]
    fn the_bristle_rate_is_the_lugre_deflection_rate() {
        // dz/dt = v - sigma0 |v| z / g = v - |v| zeta; zero once fully deflected.
        let s = crate::identify::data::signals::prepare(
            &(0..4000).map(|k| k as f64 * 2e-4).collect::<Vec<_>>(),
            &[0.0; 4000],
            &(0..4000).map(|k| 1e-6 * k as f64).collect::<Vec<_>>(),
            50.0,
        )
        .expect("prepares");
        let [zeta, rate] = columns_raw(&s.x_m, &s.v_mps, 5e4);
        let last = s.len() - 1;
        assert!((zeta[last] - 1.0).abs() < 1e-12 && rate[last].abs() < 1e-12);
        let v = s.v_mps[10];
        let r = v / PRESLIDING_DAMPING_VD_MPS;
        assert!((rate[10] - (v - v.abs() * zeta[10]) * (-r * r).exp()).abs() < 1e-15);
    }
}
