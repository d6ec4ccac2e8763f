//! The model being fitted: the base (inertia + viscous + Coulomb) plus effects of the
//! catalogue, each with its nonlinear parameters fixed; everything else enters
//! linearly and is fitted by least squares.

use serde::Serialize;

use super::bounds::{self, Violation};
pub use super::catalogue::{EffectKind, ModelEffect, Param, Params, CANDIDATES};
use super::lsq::{self, LinearFit};
use super::signals::{phase_pair, Signals};
use crate::error::Result;
use crate::math::exp_neg;
use crate::measurement::ForceUnit;
use crate::plant::StribeckForm;

/// Smoothing velocity of the sign function used in identification [m/s].
pub const SIGN_EPS_MPS: f64 = 1e-4;

/// Samples slower than this are left out of every fit [m/s]: at rest the friction
/// force is whatever holds the stage (stiction), which no static model predicts, and
/// the encoder's chatter there is pure artefact. Reported residuals still cover them.
pub const REST_SPEED_MPS: f64 = 1e-3;

/// The result of fitting a model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitReport {
    /// Effects of the model, in order.
    pub effects: Vec<EffectKind>,
    /// Every parameter (units in the names).
    pub params: Params,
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
    /// ([`bounds`]); sign-bounded ones are held at their bound in `params`.
    pub violations: Vec<Violation>,
    /// Parameters that are the same force on this data (their columns linearly
    /// dependent): the one added last is held at zero.
    pub collinear: Vec<Collinearity>,
    /// The unit forces are in (the data's `u`; the keys of `params` keep the volt
    /// spelling of the paper, `param_units` gives each one's unit in this one).
    pub force_unit: ForceUnit,
    /// The unit of every parameter, in the data's force unit (`"N s^2/m"`).
    pub param_units: std::collections::BTreeMap<Param, String>,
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
}

impl std::fmt::Display for Collinearity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names: Vec<&str> = self.params.iter().map(|p| p.label()).collect();
        write!(
            f,
            "{} are the same force on this data; {} is held at zero",
            names.join(" and "),
            self.dropped.label()
        )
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

/// Normalised bristle deflection `zeta` in [-1, 1] along the path of `x`:
/// `d zeta / dx = k (1 - sgn(dx) zeta)`, exactly per position increment. The LuGre
/// presliding force is `Fc zeta` with `sigma0 = k Fc`.
pub fn bristle_path(x_m: &[f64], k_per_m: f64) -> Vec<f64> {
    let mut z = 0.0;
    let mut out = Vec::with_capacity(x_m.len());
    let mut prev = x_m.first().copied().unwrap_or(0.0);
    for &x in x_m {
        let dx = x - prev;
        prev = x;
        if dx != 0.0 {
            let s = if dx > 0.0 { 1.0 } else { -1.0 };
            // Once the bristles are fully deflected the update gives `s` again
            // exactly: skip the exponential there (most of a run).
            if z != s {
                z = s + (z - s) * exp_neg(k_per_m * dx.abs());
            }
        }
        out.push(z);
    }
    out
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

/// Velocity scale of the presliding candidate's bristle damping, `sigma1(v) = sigma1
/// exp(-(v/vd)^2)` [m/s]: the paper's identified value (the same as its `vs`), as in
/// [`crate::plant::LuGre::paper`]. The excitation does not pin it down on its own (the
/// held-out residual of a mystery rig stays within its noise for vd from 1.5 to
/// 3 mm/s), so it is fixed rather than searched.
pub const PRESLIDING_DAMPING_VD_MPS: f64 = 0.0022;

/// The presliding columns with `k_per_m`, unfiltered: the normalised bristle
/// deflection `zeta` (it replaces the base model's Coulomb column, coefficient `Fc`)
/// and the bristle rate of the LuGre damping term `sigma1(v) dz/dt`, which is
/// `(v - |v| zeta) exp(-(v/vd)^2)` with `vd` = [`PRESLIDING_DAMPING_VD_MPS`]
/// (coefficient `sigma1`). Without the damping the bristles look stiffer than they
/// are: the damping force adds to the spring force while the bristles are still
/// deflecting.
pub fn presliding_columns_raw(s: &Signals, k_per_m: f64) -> [Vec<f64>; 2] {
    let zeta = bristle_path(&s.x_m, k_per_m);
    let inv_vd = 1.0 / PRESLIDING_DAMPING_VD_MPS;
    let rate = s
        .v_mps
        .iter()
        .zip(&zeta)
        .map(|(v, z)| {
            let r = v * inv_vd;
            (v - v.abs() * z) * exp_neg(r * r)
        })
        .collect();
    [zeta, rate]
}

/// [`presliding_columns_raw`] through the identification filter.
pub fn presliding_columns(s: &Signals, k_per_m: f64) -> [Vec<f64>; 2] {
    let [mut zeta, mut rate] = presliding_columns_raw(s, k_per_m);
    s.filter_in_place(&mut [zeta.as_mut_slice(), rate.as_mut_slice()]);
    [zeta, rate]
}

/// Appends the columns (and their parameters) that effect `e` adds to the base
/// model; none for `presliding` (it replaces the Coulomb column, see
/// [`presliding_columns`]) and `delay` (it shifts the output, see [`input_delayed`]).
pub fn effect_columns(s: &Signals, e: &ModelEffect, names: &mut Vec<Param>, cols: &mut Vec<Vec<f64>>) {
    let from = cols.len();
    if effect_columns_raw(s, e, names, cols) {
        let mut refs: Vec<&mut [f64]> = cols[from..].iter_mut().map(Vec::as_mut_slice).collect();
        s.filter_in_place(&mut refs);
    }
}

/// As [`effect_columns`], before the identification filter: returns whether the
/// appended columns still need it ([`Signals::filter_in_place`]). Each column is the
/// derivative of the effect's force (on the input side, `u = m a + f`) with respect to
/// its linear parameter: the plant's force law of [`crate::plant::Effect`] with the
/// sign of friction (see `identify::rig`'s tests, which check the two agree).
pub fn effect_columns_raw(
    s: &Signals,
    e: &ModelEffect,
    names: &mut Vec<Param>,
    cols: &mut Vec<Vec<f64>>,
) -> bool {
    let sf = &s.sign;
    match *e {
        ModelEffect::Presliding { .. } | ModelEffect::Delay { .. } => false,
        ModelEffect::Offset => {
            names.push(Param::Offset);
            cols.push(vec![1.0; s.len()]);
            false
        }
        ModelEffect::Asymmetry => {
            // Coulomb and viscous parts: f = delta |Sf(v)| + delta_b |v|.
            names.push(Param::DeltaCoulomb);
            cols.push(sf.iter().map(|v| v.abs()).collect());
            names.push(Param::DeltaViscous);
            cols.push(s.v_mps.iter().map(|v| v.abs()).collect());
            true
        }
        ModelEffect::Spring => {
            // u = ... + k x + c with c = -k x_rest; linear in the (filtered) position,
            // so its column needs no further filtering.
            names.push(Param::Stiffness);
            cols.push(s.x_m.clone());
            names.push(Param::SpringConstant);
            cols.push(vec![1.0; s.len()]);
            false
        }
        ModelEffect::PositionFriction { start_m: a, end_m: b } => {
            names.push(Param::StretchExtra);
            cols.push(
                s.x_m.iter().zip(sf).map(|(x, g)| if (a..=b).contains(x) { *g } else { 0.0 }).collect(),
            );
            true
        }
        ModelEffect::Stribeck { vs_mps: vs } => {
            names.push(Param::Alpha1);
            cols.push(
                s.v_mps.iter().zip(sf).map(|(v, g)| StribeckForm::Exponential.decay(*v, vs) * g).collect(),
            );
            true
        }
        ModelEffect::Cogging { pitch_m } => {
            let (sn, cs) = phase_pair(&s.x_m, pitch_m);
            names.push(Param::CoggingSin);
            cols.push(sn);
            names.push(Param::CoggingCos);
            cols.push(cs);
            true
        }
        ModelEffect::Ripple { pitch_m } => {
            let (mut sn, mut cs) = phase_pair(&s.x_m, pitch_m);
            for ((u, a), b) in s.u_raw_v.iter().zip(&mut sn).zip(&mut cs) {
                *a *= u;
                *b *= u;
            }
            names.push(Param::RippleSin);
            cols.push(sn);
            names.push(Param::RippleCos);
            cols.push(cs);
            true
        }
        ModelEffect::Payload { time_s: t0 } => {
            names.push(Param::PayloadMass);
            cols.push(s.t_s.iter().zip(&s.a_mps2).map(|(t, a)| if *t >= t0 { *a } else { 0.0 }).collect());
            false
        }
    }
}

/// How many columns a candidate of `kind` adds to the base model ([`effect_columns`]).
pub const fn added_columns(kind: EffectKind) -> usize {
    match kind {
        EffectKind::Cogging | EffectKind::Ripple | EffectKind::Asymmetry | EffectKind::Spring => 2,
        EffectKind::Presliding | EffectKind::Delay => 0,
        EffectKind::Stribeck | EffectKind::Payload | EffectKind::Offset | EffectKind::PositionFriction => 1,
        // Not candidates: no columns of their own.
        EffectKind::Viscous
        | EffectKind::Coulomb
        | EffectKind::Lugre
        | EffectKind::ViscousAsymmetry
        | EffectKind::Disturbance
        | EffectKind::Vibration => 0,
    }
}

/// Regressor columns of a model, their parameter names, and the fitted output.
pub struct Design {
    /// Parameter of each column.
    pub names: Vec<Param>,
    /// Columns.
    pub cols: Vec<Vec<f64>>,
    /// The output regressed on (filtered input, delayed by a `delay` effect).
    pub y: Vec<f64>,
}

/// Builds the regressors of the base plus `effects`.
pub fn design(s: &Signals, effects: &[ModelEffect]) -> Design {
    let mut names = vec![Param::Mass, Param::Viscous];
    let mut cols = vec![s.a_mps2.clone(), s.v_mps.clone()];
    let presliding = effects.iter().find_map(|e| match e {
        ModelEffect::Presliding { k_per_m } => Some(*k_per_m),
        _ => None,
    });
    let mut damping = None;
    match presliding {
        Some(k) => {
            let [bristle, damp] = presliding_columns(s, k);
            cols.push(bristle);
            damping = Some(damp);
        }
        None => cols.push(s.coulomb.clone()),
    }
    names.push(Param::Coulomb);
    // The input is held over each sample (zero-order hold), so on average it acts half
    // a sample late; the base model includes that, a `delay` effect adds to it.
    let mut y = input_delayed(s, 0.0);
    for e in effects {
        match *e {
            ModelEffect::Presliding { .. } => {
                if let Some(col) = damping.take() {
                    names.push(Param::Sigma1);
                    cols.push(col);
                }
            }
            ModelEffect::Delay { delay_s } => y = input_delayed(s, delay_s),
            _ => effect_columns(s, e, &mut names, &mut cols),
        }
    }
    Design { names, cols, y }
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
    let keep = &s.moving;
    // Projection onto the sign bounds (an active set): the most violated bounded
    // coefficient is held at its bound (zero: its column leaves the fit) and the rest
    // refitted, until every coefficient is admissible.
    let mut active: Vec<usize> = (0..d.cols.len()).collect();
    let mut violations = Vec::new();
    let mut collinear = Vec::new();
    // The first fit is of every column: the unconstrained one (kept with the residual).
    let mut first: Option<(Vec<f64>, f64)> = None;
    let (f, refs): (LinearFit, Vec<&[f64]>) = loop {
        let refs: Vec<&[f64]> = active.iter().map(|&i| d.cols[i].as_slice()).collect();
        let f = lsq::fit_masked(&refs, &d.y, Some(keep), folds)?;
        if residual && first.is_none() {
            first = Some((f.coef.clone(), f.rms));
        }
        // Columns that are the same force on this data: the one added last leaves the
        // fit (its effect adds nothing the others do not), and the pair is reported.
        if let Some(group) = f.collinear.first().filter(|_| active.len() > 1) {
            let Some(&last) = group.iter().max() else { break (f, refs) };
            let mut params: Vec<Param> = group.iter().map(|&j| d.names[active[j]]).collect();
            params.sort_by_key(|p| p.key());
            collinear.push(Collinearity { params, dropped: d.names[active[last]] });
            active.remove(last);
            continue;
        }
        let worst = active
            .iter()
            .zip(&f.coef)
            .enumerate()
            .filter_map(|(slot, (&i, &c))| {
                let (lo, meaning) = d.names[i].lower_bound()?;
                (c < lo).then(|| (slot, i, c, meaning, (c - lo) * lsq::column_rms(&d.cols[i], keep)))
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
    let residual = if full { lsq::residual(&refs, &f.coef, &d.y) } else { Vec::new() };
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
    derived_params(s, &mut params, effects);
    violations.extend(bounds::check(&params));
    let param_units = params.keys().map(|p| (*p, p.unit(ForceUnit::Volt.symbol()))).collect();
    Ok(FitReport {
        force_unit: ForceUnit::Volt,
        param_units,
        effects: effects.iter().map(ModelEffect::kind).collect(),
        params,
        residual_rms: f.rms,
        heldout_rms: f.heldout_rms,
        heldout_block_ms: f.heldout_block_ms,
        fit_percent: if spread > 0.0 { 100.0 * (1.0 - f.rms / spread) } else { 0.0 },
        residual,
        y: if full { d.y } else { Vec::new() },
        unconstrained,
        violations,
        collinear,
    })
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

/// Adds the nonlinear values and the physical parameters derived from the linear
/// coefficients (amplitudes of periodic terms, mass ratio, sigma0, the four
/// direction levels, a spring's rest position, a payload's interval of times).
fn derived_params(s: &Signals, p: &mut Params, effects: &[ModelEffect]) {
    let get = |p: &Params, k: Param| p.get(&k).copied().unwrap_or(f64::NAN);
    let m = get(p, Param::Mass);
    let fc = get(p, Param::Coulomb);
    for e in effects {
        for (k, v) in e.nonlinear() {
            p.insert(k, v);
        }
        match *e {
            ModelEffect::Cogging { .. } => {
                let a = get(p, Param::CoggingSin).hypot(get(p, Param::CoggingCos));
                p.insert(Param::CoggingAmplitude, a);
            }
            ModelEffect::Ripple { .. } => {
                let a = get(p, Param::RippleSin).hypot(get(p, Param::RippleCos));
                p.insert(Param::RippleFraction, a);
            }
            ModelEffect::Payload { time_s } => {
                let dm = get(p, Param::PayloadMass);
                p.insert(Param::MassRatio, (m + dm) / m);
                let (lo, hi) = payload_interval(s, time_s);
                p.insert(Param::PayloadEarliest, lo);
                p.insert(Param::PayloadLatest, hi);
            }
            ModelEffect::Presliding { k_per_m } => {
                p.insert(Param::Sigma0, k_per_m * fc);
            }
            ModelEffect::Asymmetry => {
                let b = get(p, Param::Viscous);
                let (d, db) = (get(p, Param::DeltaCoulomb), get(p, Param::DeltaViscous));
                p.insert(Param::CoulombPlus, fc + d);
                p.insert(Param::CoulombMinus, fc - d);
                p.insert(Param::ViscousPlus, b + db);
                p.insert(Param::ViscousMinus, b - db);
            }
            ModelEffect::Spring => {
                let (k, c) = (get(p, Param::Stiffness), get(p, Param::SpringConstant));
                // (Held at zero stiffness the spring has no rest position.)
                if k > 0.0 {
                    p.insert(Param::Rest, -c / k);
                }
            }
            ModelEffect::Stribeck { .. }
            | ModelEffect::Offset
            | ModelEffect::PositionFriction { .. }
            | ModelEffect::Delay { .. } => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::{BristleDamping, LuGre};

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
        let s = crate::identify::signals::prepare(
            &(0..4000).map(|k| k as f64 * 2e-4).collect::<Vec<_>>(),
            &[0.0; 4000],
            &(0..4000).map(|k| 1e-6 * k as f64).collect::<Vec<_>>(),
            50.0,
        )
        .expect("prepares");
        let [zeta, rate] = presliding_columns_raw(&s, 5e4);
        let last = s.len() - 1;
        assert!((zeta[last] - 1.0).abs() < 1e-12 && rate[last].abs() < 1e-12);
        let v = s.v_mps[10];
        let r = v / PRESLIDING_DAMPING_VD_MPS;
        assert!((rate[10] - (v - v.abs() * zeta[10]) * (-r * r).exp()).abs() < 1e-15);
    }
}
