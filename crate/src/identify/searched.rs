//! Intervals for the searched parameters (a pitch, a delay, a Stribeck velocity, a
//! stretch's ends, a payload's time), and for the linear ones given that those were
//! searched: a delete-a-group jackknife of the whole fit.
//!
//! The linear parameters' own jackknife ([`crate::identify::model::lsq::Uncertainty`])
//! holds the searched values fixed, so it misses what their uncertainty adds: a
//! Stribeck excess whose velocity came out 5 % high is off by more than its interval.
//! Here the record's moving samples are cut into [`GROUPS`] contiguous groups; each is
//! left out in turn, every searched value searched again on the rest (the others in
//! place) and the model refitted. The jackknife variance of those `GROUPS` fits,
//! `(G - 1) / G sum (p_g - mean p)^2`, with Student's t of `G - 1` degrees of freedom,
//! gives a searched parameter's 95 % interval, and widens a linear one's where it is
//! the larger.

use crate::error::Result;
use crate::identify::data::signals::Signals;
use crate::identify::diagnosis::search;
use crate::identify::model::design::{fit_with, FitReport};
use crate::identify::model::lsq;
use crate::identify::{ModelEffect, Param};

/// Contiguous groups the jackknife leaves out in turn.
pub const GROUPS: usize = 8;

/// Puts into `report` (the fit of `model` on `s`) the jackknife intervals of every
/// searched parameter, and widens each linear parameter's interval to the jackknife's
/// where that is wider; lists both in [`FitReport::refitted_intervals`]. Nothing
/// changes for a model without a searched parameter, or when a group's search or refit
/// finds nothing (the record is then too short to cut).
///
/// # Errors
/// None in practice: a failed group leaves the intervals as they were (the `Result`
/// keeps the callers' `?` for a future search that must report).
pub fn add_searched_intervals(
    s: &Signals,
    model: &[ModelEffect],
    report: &mut FitReport,
    folds: usize,
) -> Result<()> {
    let searched: Vec<Param> = model.iter().flat_map(|e| e.identified().searched()).map(|(p, _)| p).collect();
    if searched.is_empty() {
        return Ok(());
    }
    let edges = lsq::segment_edges(s.len(), Some(&s.moving), GROUPS);
    let mut fits = Vec::with_capacity(GROUPS);
    for g in 0..GROUPS {
        let mut sg = s.clone();
        sg.moving[edges[g]..edges[g + 1]].iter_mut().for_each(|k| *k = false);
        let mut mg = model.to_vec();
        for i in 0..mg.len() {
            if mg[i].identified().searched().is_empty() {
                continue;
            }
            // (A group the search cannot do without leaves the intervals as they are:
            // they are an addition, never a reason for the fit to fail.)
            match search::candidate_again(&sg, &mg, i) {
                Ok(Some(e)) => mg[i] = e,
                _ => return Ok(()),
            }
        }
        match fit_with(&sg, &mg, folds, false) {
            Ok(f) => fits.push(f.params),
            Err(_) => return Ok(()),
        }
    }
    let t95 = lsq::t_quantile_95(GROUPS - 1);
    let linear: Vec<Param> = report.std_errors.keys().copied().collect();
    for p in searched.iter().chain(&linear) {
        let values: Option<Vec<f64>> =
            fits.iter().map(|f| f.get(p).copied().filter(|v| v.is_finite())).collect();
        let Some(values) = values else { continue };
        let g = values.len() as f64;
        let mean = values.iter().sum::<f64>() / g;
        let se = ((g - 1.0) / g * values.iter().map(|v| (v - mean).powi(2)).sum::<f64>()).sqrt();
        let widen = report.interval_95.get(p).map_or(true, |h| t95 * se > *h);
        if se.is_finite() && se > 0.0 && widen {
            report.std_errors.insert(*p, se);
            report.interval_95.insert(*p, t95 * se);
            report.refitted_intervals.push(*p);
        }
    }
    Ok(())
}
