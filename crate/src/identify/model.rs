//! The model being fitted: the base (inertia + viscous + Coulomb) plus effects of the
//! catalogue, each with its nonlinear parameters fixed; everything else enters
//! linearly and is fitted by least squares.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::bounds::{self, Violation};
use super::lsq::{self, LinearFit};
use super::signals::{phase_pair, Signals};
use crate::error::{Error, Result};
use crate::math::exp_neg;
use crate::plant::StribeckForm;

/// The effects the identification knows, in the order they are reported.
pub const CATALOGUE: &[&str] = &[
    "stribeck",
    "presliding",
    "cogging",
    "ripple",
    "payload",
    "offset",
    "asymmetry",
    "spring",
    "position-friction",
    "delay",
];

/// Smoothing velocity of the sign function used in identification [m/s].
pub const SIGN_EPS_MPS: f64 = 1e-4;

/// Samples slower than this are left out of every fit [m/s]: at rest the friction
/// force is whatever holds the stage (stiction), which no static model predicts, and
/// the encoder's chatter there is pure artefact. Reported residuals still cover them.
pub const REST_SPEED_MPS: f64 = 1e-3;

/// An effect of the model with its nonlinear parameters (`vs_mps`, `k_per_m`,
/// `pitch_m`, `time_s`, `delay_s`; none for linear effects).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelEffect {
    /// Catalogue name.
    pub effect: String,
    /// Nonlinear parameters by name.
    pub nonlinear: BTreeMap<String, f64>,
}

impl ModelEffect {
    /// An effect with one nonlinear parameter (or none when `name` is empty).
    pub fn new(effect: &str, name: &str, value: f64) -> Self {
        let mut nonlinear = BTreeMap::new();
        if !name.is_empty() {
            nonlinear.insert(name.to_string(), value);
        }
        ModelEffect { effect: effect.to_string(), nonlinear }
    }

    fn get(&self, name: &str) -> Result<f64> {
        self.nonlinear.get(name).copied().ok_or_else(|| {
            Error::invalid(format!("model.{}.{name}", self.effect), "missing nonlinear parameter")
        })
    }
}

/// The result of fitting a model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitReport {
    /// Effects of the model, in order.
    pub effects: Vec<String>,
    /// Every parameter by name (units in the names).
    pub params: BTreeMap<String, f64>,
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
    /// Parameters whose unconstrained best fit lies outside their physical range
    /// ([`bounds`]); sign-bounded ones are held at their bound in `params`.
    pub violations: Vec<Violation>,
    /// Parameters that are the same force on this data (their columns linearly
    /// dependent): the one added last is held at zero.
    pub collinear: Vec<Collinearity>,
}

/// Parameters the data cannot tell apart.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Collinearity {
    /// The parameters whose columns are linearly dependent on this data.
    pub params: Vec<String>,
    /// The one left out of the fit (held at zero).
    pub dropped: String,
}

impl std::fmt::Display for Collinearity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} are the same force on this data; {} is held at zero",
            self.params.join(" and "),
            self.dropped
        )
    }
}

impl FitReport {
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

/// Appends the columns (and their parameter names) that effect `e` adds to the base
/// model; none for `presliding` (it replaces the Coulomb column, see
/// [`presliding_columns`]) and `delay` (it shifts the output, see [`input_delayed`]).
///
/// # Errors
/// An unknown effect or a missing nonlinear parameter.
pub fn effect_columns(
    s: &Signals,
    e: &ModelEffect,
    names: &mut Vec<String>,
    cols: &mut Vec<Vec<f64>>,
) -> Result<()> {
    let from = cols.len();
    if effect_columns_raw(s, e, names, cols)? {
        let mut refs: Vec<&mut [f64]> = cols[from..].iter_mut().map(Vec::as_mut_slice).collect();
        s.filter_in_place(&mut refs);
    }
    Ok(())
}

/// As [`effect_columns`], before the identification filter: returns whether the
/// appended columns still need it ([`Signals::filter_in_place`]).
///
/// # Errors
/// As [`effect_columns`].
pub fn effect_columns_raw(
    s: &Signals,
    e: &ModelEffect,
    names: &mut Vec<String>,
    cols: &mut Vec<Vec<f64>>,
) -> Result<bool> {
    let sf = &s.sign;
    Ok(match e.effect.as_str() {
        "presliding" | "delay" => false,
        "offset" => {
            names.push("offset_v".into());
            cols.push(vec![1.0; s.len()]);
            false
        }
        "asymmetry" => {
            // Coulomb and viscous parts: f = delta |Sf(v)| + delta_b |v|.
            names.push("delta_v".into());
            cols.push(sf.iter().map(|v| v.abs()).collect());
            names.push("delta_b_v_s_per_m".into());
            cols.push(s.v_mps.iter().map(|v| v.abs()).collect());
            true
        }
        "spring" => {
            // u = ... + k x + c with c = -k x_rest; linear in the (filtered) position,
            // so its column needs no further filtering.
            names.push("stiffness_v_per_m".into());
            cols.push(s.x_m.clone());
            names.push("spring_constant_v".into());
            cols.push(vec![1.0; s.len()]);
            false
        }
        "position-friction" => {
            let (a, b) = (e.get("start_m")?, e.get("end_m")?);
            names.push("extra_v".into());
            cols.push(
                s.x_m.iter().zip(sf).map(|(x, g)| if (a..=b).contains(x) { *g } else { 0.0 }).collect(),
            );
            true
        }
        "stribeck" => {
            let vs = e.get("vs_mps")?;
            names.push("alpha1_v".into());
            cols.push(
                s.v_mps.iter().zip(sf).map(|(v, g)| StribeckForm::Exponential.decay(*v, vs) * g).collect(),
            );
            true
        }
        "cogging" => {
            let (sn, cs) = phase_pair(&s.x_m, e.get("pitch_m")?);
            names.push("cogging_sin_v".into());
            cols.push(sn);
            names.push("cogging_cos_v".into());
            cols.push(cs);
            true
        }
        "ripple" => {
            let (mut sn, mut cs) = phase_pair(&s.x_m, e.get("pitch_m")?);
            for ((u, a), b) in s.u_raw_v.iter().zip(&mut sn).zip(&mut cs) {
                *a *= u;
                *b *= u;
            }
            names.push("ripple_sin".into());
            cols.push(sn);
            names.push("ripple_cos".into());
            cols.push(cs);
            true
        }
        "payload" => {
            let t0 = e.get("time_s")?;
            names.push("payload_mass_v_s2_per_m".into());
            cols.push(s.t_s.iter().zip(&s.a_mps2).map(|(t, a)| if *t >= t0 { *a } else { 0.0 }).collect());
            false
        }
        other => return Err(Error::unknown("effect", other, CATALOGUE)),
    })
}

/// How many columns `effect` adds to the base model ([`effect_columns`]).
pub fn added_columns(effect: &str) -> usize {
    match effect {
        "cogging" | "ripple" | "asymmetry" | "spring" => 2,
        "presliding" | "delay" => 0,
        _ => 1,
    }
}

/// How many parameters `effect` fits (linear and nonlinear): the measure of its
/// assumptions when two candidates explain the same residual.
pub fn parameter_count(effect: &str) -> usize {
    match effect {
        "offset" | "delay" => 1,
        "cogging" | "ripple" | "position-friction" => 3,
        _ => 2,
    }
}

/// Regressor columns of a model, their parameter names, and the fitted output.
pub struct Design {
    /// Parameter name of each column.
    pub names: Vec<String>,
    /// Columns.
    pub cols: Vec<Vec<f64>>,
    /// The output regressed on (filtered input, delayed by a `delay` effect).
    pub y: Vec<f64>,
}

/// Builds the regressors of the base plus `effects`.
///
/// # Errors
/// An unknown effect or a missing nonlinear parameter.
pub fn design(s: &Signals, effects: &[ModelEffect]) -> Result<Design> {
    let mut names = vec!["mass_v_s2_per_m".to_string(), "viscous_v_s_per_m".to_string()];
    let mut cols = vec![s.a_mps2.clone(), s.v_mps.clone()];
    let presliding = effects.iter().position(|e| e.effect == "presliding");
    let mut damping = None;
    match presliding {
        Some(i) => {
            let [bristle, damp] = presliding_columns(s, effects[i].get("k_per_m")?);
            cols.push(bristle);
            damping = Some(damp);
        }
        None => cols.push(s.coulomb.clone()),
    }
    names.push("coulomb_v".into());
    // The input is held over each sample (zero-order hold), so on average it acts half
    // a sample late; the base model includes that, a `delay` effect adds to it.
    let mut y = input_delayed(s, 0.0);
    for (i, e) in effects.iter().enumerate() {
        match e.effect.as_str() {
            "presliding" => {
                if let (Some(col), true) = (damping.take(), presliding == Some(i)) {
                    names.push("sigma1_v_s_per_m".into());
                    cols.push(col);
                }
            }
            "delay" => y = input_delayed(s, e.get("delay_s")?),
            _ => effect_columns(s, e, &mut names, &mut cols)?,
        }
    }
    Ok(Design { names, cols, y })
}

/// Fits the model's linear parameters, with cross-validation on `folds` blocks.
///
/// # Errors
/// As [`design`], or a singular system.
pub fn fit(s: &Signals, effects: &[ModelEffect], folds: usize) -> Result<FitReport> {
    fit_with(s, effects, folds, true)
}

/// As [`fit`]; without the per-sample residual (left empty) unless `residual`.
pub(crate) fn fit_with(
    s: &Signals,
    effects: &[ModelEffect],
    folds: usize,
    residual: bool,
) -> Result<FitReport> {
    let d = design(s, effects)?;
    let keep = &s.moving;
    // Projection onto the sign bounds (an active set): the most violated bounded
    // coefficient is held at its bound (zero: its column leaves the fit) and the rest
    // refitted, until every coefficient is admissible.
    let mut active: Vec<usize> = (0..d.cols.len()).collect();
    let mut violations = Vec::new();
    let mut collinear = Vec::new();
    let (f, refs): (LinearFit, Vec<&[f64]>) = loop {
        let refs: Vec<&[f64]> = active.iter().map(|&i| d.cols[i].as_slice()).collect();
        let f = lsq::fit_masked(&refs, &d.y, Some(keep), folds)?;
        // Columns that are the same force on this data: the one added last leaves the
        // fit (its effect adds nothing the others do not), and the pair is reported.
        if let Some(group) = f.collinear.first().filter(|_| active.len() > 1) {
            let Some(&last) = group.iter().max() else { break (f, refs) };
            let mut params: Vec<String> = group.iter().map(|&j| d.names[active[j]].clone()).collect();
            params.sort();
            collinear.push(Collinearity { params, dropped: d.names[active[last]].clone() });
            active.remove(last);
            continue;
        }
        let worst = active
            .iter()
            .zip(&f.coef)
            .enumerate()
            .filter_map(|(slot, (&i, &c))| {
                let (lo, meaning) = bounds::lower_bound(&d.names[i])?;
                (c < lo).then(|| (slot, i, c, meaning, (c - lo) * lsq::column_rms(&d.cols[i], keep)))
            })
            .min_by(|a, b| a.4.total_cmp(&b.4));
        match worst {
            Some((slot, i, c, meaning, _)) if active.len() > 1 => {
                violations.push(Violation {
                    param: d.names[i].clone(),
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
    let residual = if residual { lsq::residual(&refs, &f.coef, &d.y) } else { Vec::new() };
    let kept = || d.y.iter().zip(keep).filter(|(_, k)| **k).map(|(u, _)| *u);
    let count = kept().count().max(1) as f64;
    let mean = kept().sum::<f64>() / count;
    let spread = (kept().map(|u| (u - mean).powi(2)).sum::<f64>() / count).sqrt();
    let mut params = BTreeMap::new();
    for n in &d.names {
        params.insert(n.clone(), 0.0);
    }
    for (&i, c) in active.iter().zip(&f.coef) {
        params.insert(d.names[i].clone(), *c);
    }
    derived_params(&mut params, effects);
    if let Some(t0) = effects.iter().find(|e| e.effect == "payload").and_then(|e| e.nonlinear.get("time_s")) {
        let (lo, hi) = payload_interval(s, *t0);
        params.insert("time_earliest_s".into(), lo);
        params.insert("time_latest_s".into(), hi);
    }
    violations.extend(bounds::check(&params));
    Ok(FitReport {
        effects: effects.iter().map(|e| e.effect.clone()).collect(),
        params,
        residual_rms: f.rms,
        heldout_rms: f.heldout_rms,
        heldout_block_ms: f.heldout_block_ms,
        fit_percent: if spread > 0.0 { 100.0 * (1.0 - f.rms / spread) } else { 0.0 },
        residual,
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

/// Adds the physical parameters derived from the linear coefficients and nonlinear
/// values (amplitudes and phases of periodic terms, mass ratio, sigma0).
fn derived_params(p: &mut BTreeMap<String, f64>, effects: &[ModelEffect]) {
    let m = p.get("mass_v_s2_per_m").copied().unwrap_or(f64::NAN);
    let fc = p.get("coulomb_v").copied().unwrap_or(f64::NAN);
    for e in effects {
        for (k, v) in &e.nonlinear {
            let key = match (e.effect.as_str(), k.as_str()) {
                ("cogging", "pitch_m") => "cogging_pitch_m".to_string(),
                ("ripple", "pitch_m") => "ripple_pitch_m".to_string(),
                _ => k.clone(),
            };
            p.insert(key, *v);
        }
        match e.effect.as_str() {
            "cogging" => {
                let (a, b) = (p["cogging_sin_v"], p["cogging_cos_v"]);
                p.insert("amplitude_v".into(), a.hypot(b));
                p.insert("pitch_m".into(), e.nonlinear.get("pitch_m").copied().unwrap_or(f64::NAN));
            }
            "ripple" => {
                let (a, b) = (p["ripple_sin"], p["ripple_cos"]);
                p.insert("fraction".into(), a.hypot(b));
                p.insert("pitch_m".into(), e.nonlinear.get("pitch_m").copied().unwrap_or(f64::NAN));
            }
            "payload" => {
                let dm = p["payload_mass_v_s2_per_m"];
                p.insert("mass_ratio".into(), (m + dm) / m);
            }
            "presliding" => {
                let k = e.nonlinear.get("k_per_m").copied().unwrap_or(f64::NAN);
                p.insert("sigma0_v_per_m".into(), k * fc);
            }
            "asymmetry" => {
                let b = p.get("viscous_v_s_per_m").copied().unwrap_or(f64::NAN);
                let d = p.get("delta_v").copied().unwrap_or(f64::NAN);
                let db = p.get("delta_b_v_s_per_m").copied().unwrap_or(f64::NAN);
                p.insert("coulomb_plus_v".into(), fc + d);
                p.insert("coulomb_minus_v".into(), fc - d);
                p.insert("viscous_plus_v_s_per_m".into(), b + db);
                p.insert("viscous_minus_v_s_per_m".into(), b - db);
            }
            "spring" => {
                let k = p.get("stiffness_v_per_m").copied().unwrap_or(f64::NAN);
                let c = p.get("spring_constant_v").copied().unwrap_or(f64::NAN);
                // (Held at zero stiffness the spring has no rest position.)
                if k > 0.0 {
                    p.insert("rest_m".into(), -c / k);
                }
            }
            _ => {}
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
