//! Views of a fitted model against its measurement, for the model page: the force
//! prediction and its residual, the model's motion under the measured input over short
//! re-initialised windows, and where the residual lives (scatter against the state,
//! spectra over position and time, auto- and cross-correlation with 99 % bands).
//!
//! Everything here reads the fitted model ([`FitReport`](crate::identify::FitReport) and its [`ModelEffect`]s);
//! nothing is fitted again: [`analyse`] takes the fit and diagnosis that
//! [`crate::identify::Session`] made once (the same as `arclab diagnose`). The motion is the real plant's: the fitted model is
//! converted to a [`crate::sim::plant::Rig`] ([`crate::identify::model::rig::to_rig`]) and simulated by
//! [`crate::sim::plant::Plant`].

use serde::Serialize;

use crate::error::{Error, Result};
use crate::identify::data::measurement::Measurement;
use crate::identify::data::signals::Signals;
use crate::identify::data::spectrum::{amplitude_spectrum, with_peak};
pub use crate::identify::data::spectrum::{position_spectrum, Direction, Spectrum, POSITION_BINS};
use crate::identify::diagnosis::diagnose::Diagnosis;
use crate::identify::model::catalogue::{EffectKind, ModelEffect, Params};
use crate::identify::model::design::bristle_path;
use crate::identify::model::rig::{stable_substeps, to_rig, FittedRig};
use crate::identify::views::closed_loop::{closed_loop_of, LoopFigures, MeasuredLoop};
use crate::sim::plant::Plant;

/// Two-sided 99 % quantile of the standard normal distribution.
pub const Z_99: f64 = 2.576;

/// Default length of the windows of the motion view \[s\].
pub const DEFAULT_WINDOW_S: f64 = 0.1;

/// Points of a decimated scatter plot, at most.
pub const SCATTER_POINTS: usize = 4000;

/// Half-width of the 99 % band of a sample correlation of `n` white samples:
/// `2.576 / sqrt(n)`.
pub fn band_99(n: usize) -> f64 {
    Z_99 / (n.max(1) as f64).sqrt()
}

/// Fit of a prediction, `100 (1 - |meas - pred| / |meas - mean meas|)` [%]: 100 for a
/// perfect prediction, 0 for one no better than the mean, negative when worse.
pub fn fit_percent(meas: &[f64], pred: &[f64]) -> f64 {
    let n = meas.len().min(pred.len());
    if n == 0 {
        return 0.0;
    }
    let mean = meas[..n].iter().sum::<f64>() / n as f64;
    let about = vec![mean; n];
    fit_percent_about(&meas[..n], &pred[..n], &about)
}

/// Fit of a prediction against a baseline series instead of the mean:
/// `100 (1 - |meas - pred| / |meas - about|)` [%]; 0 when `meas` equals `about`.
pub fn fit_percent_about(meas: &[f64], pred: &[f64], about: &[f64]) -> f64 {
    let (mut err, mut spread) = (0.0, 0.0);
    for ((m, p), a) in meas.iter().zip(pred).zip(about) {
        err += (m - p) * (m - p);
        spread += (m - a) * (m - a);
    }
    if spread > 0.0 {
        100.0 * (1.0 - (err / spread).sqrt())
    } else {
        0.0
    }
}

/// Root mean square of `x` (0 when empty).
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        0.0
    } else {
        (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
    }
}

/// The model's motion under the measured input, re-initialised from the measured
/// (filtered) state at the start of every window so it cannot drift.
#[derive(Debug, Clone, PartialEq)]
pub struct WindowSim {
    /// Simulated position, one value per sample of the signals \[m\].
    pub x_sim_m: Vec<f64>,
    /// Index of the first sample of every window.
    pub starts: Vec<usize>,
    /// Windows where the simulation left the finite numbers (replaced by the
    /// measurement, counted here).
    pub diverged: usize,
}

/// Simulates the fitted rig over windows of `window_s` on the signals' grid with the
/// real plant ([`Plant::advance`], input held over each sample): each window starts
/// at the filtered `x`, `v` (and bristle state along the filtered path), under the
/// input delayed by the model's input delay.
///
/// The input is the filtered one, like the state it starts from: a closed loop's input
/// jitters from sample to sample (the controller answers the encoder's steps), and so
/// does the true velocity, by about `du dt / m`; a filtered start velocity misses that
/// jitter, and under the raw input the window would drift by it. Under the filtered
/// input the model's motion is the filtered motion, which differs from the measured
/// position only by the encoder's noise.
///
/// # Errors
/// A window shorter than one sample.
pub fn simulate_windows(s: &Signals, model: &FittedRig, window_s: f64) -> Result<WindowSim> {
    let n = s.len();
    let dt = s.dt_s;
    if !(window_s.is_finite() && window_s >= dt) {
        return Err(Error::invalid(
            "views.window_s",
            format!("{window_s} s must be at least one sample period ({dt} s)"),
        ));
    }
    let per_window = ((window_s / dt).round() as usize).max(1);
    let zeta_path = model.bristle_k_per_m.map(|k| (bristle_path(&s.x_m, k), k));
    let sub = stable_substeps(&model.rig, &model.thetas, dt);
    // An input delay of the model acts in the plant: each window is given the inputs
    // before it.
    let mut out = WindowSim { x_sim_m: vec![0.0; n], starts: Vec::new(), diverged: 0 };
    let mut k0 = 0;
    while k0 < n {
        let k1 = (k0 + per_window).min(n);
        out.starts.push(k0);
        let z0 = zeta_path.as_ref().map_or(0.0, |(z, k)| z[k0] / k);
        let ok = Plant::with_thetas(model.rig.clone(), model.thetas.clone(), s.x_m[k0], dt).and_then(
            |mut plant| {
                plant.set_state(s.x_m[k0], s.v_mps[k0], z0);
                plant.set_input_history(&s.u_v[..k0]);
                for k in k0..k1 {
                    out.x_sim_m[k] = plant.state().x_m;
                    plant.advance(s.u_v[k], s.t_s[k], dt, sub)?;
                }
                Ok(())
            },
        );
        if ok.is_err() {
            out.diverged += 1;
            out.x_sim_m[k0..k1].copy_from_slice(&s.x_m[k0..k1]);
        }
        k0 = k1;
    }
    Ok(out)
}

/// The travel a fitted rig is given for the motion windows: the data's range with a
/// margin of the range on each side (leaving it counts as a diverged window).
pub fn travel_of(s: &Signals) -> [f64; 2] {
    let (lo, hi) = s.x_m.iter().fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
    let margin = (hi - lo).max(1e-3);
    [lo - margin, hi + margin]
}

/// Spectrum of the residual over time \[Hz\] by Welch's method: Hann-windowed
/// segments of up to 8192 samples overlapping by half, amplitudes averaged in power;
/// frequencies up to `max_hz`.
pub fn time_spectrum(r: &[f64], dt_s: f64, max_hz: f64) -> Spectrum {
    let n = r.len();
    let seg = (n / 4).max(16).next_power_of_two().min(8192).min(n.next_power_of_two() / 2).max(4);
    if n < seg || seg < 4 {
        return with_peak(Vec::new(), Vec::new());
    }
    let mut power: Vec<f64> = Vec::new();
    let mut freq = Vec::new();
    let mut count = 0.0_f64;
    let mut start = 0;
    while start + seg <= n {
        let (f, a) = amplitude_spectrum(&r[start..start + seg], dt_s, 1, max_hz);
        if power.is_empty() {
            power = vec![0.0; a.len()];
            freq = f;
        }
        for (p, v) in power.iter_mut().zip(&a) {
            *p += v * v;
        }
        count += 1.0;
        start += seg / 2;
    }
    let amp = power.iter().map(|p| (p / count.max(1.0)).sqrt()).collect();
    with_peak(freq, amp)
}

/// Normalised autocorrelation of `y` (mean removed) for lags `0..=max_lag`
/// (biased estimate, so lag 0 is 1).
pub fn autocorrelation(y: &[f64], max_lag: usize) -> Vec<f64> {
    cross_correlation_one_sided(y, y, max_lag)
}

fn centred(y: &[f64]) -> Vec<f64> {
    let mean = y.iter().sum::<f64>() / y.len().max(1) as f64;
    y.iter().map(|v| v - mean).collect()
}

/// `sum a[k + lag] b[k] / (N sd_a sd_b)` for lags `0..=max_lag`.
fn cross_correlation_one_sided(a: &[f64], b: &[f64], max_lag: usize) -> Vec<f64> {
    let n = a.len().min(b.len());
    let (a, b) = (centred(&a[..n]), centred(&b[..n]));
    let norm = (a.iter().map(|v| v * v).sum::<f64>() * b.iter().map(|v| v * v).sum::<f64>()).sqrt();
    (0..=max_lag.min(n.saturating_sub(1)))
        .map(|lag| {
            let s: f64 = a[lag..].iter().zip(&b[..n - lag]).map(|(x, y)| x * y).sum();
            if norm > 0.0 {
                s / norm
            } else {
                0.0
            }
        })
        .collect()
}

/// Normalised cross-correlation `rho(lag) = corr(a[k + lag], b[k])` for lags
/// `-max_lag..=max_lag` (index `max_lag` is lag 0). A peak at a positive lag means `a`
/// follows `b`.
pub fn cross_correlation(a: &[f64], b: &[f64], max_lag: usize) -> Vec<f64> {
    let pos = cross_correlation_one_sided(a, b, max_lag);
    let neg = cross_correlation_one_sided(b, a, max_lag);
    neg.iter().skip(1).rev().chain(pos.iter()).copied().collect()
}

/// Indices of at most `points` samples spread evenly over `0..n`.
pub fn stride_indices(n: usize, points: usize) -> Vec<usize> {
    let step = n.div_ceil(points.max(1)).max(1);
    (0..n).step_by(step).collect()
}

/// A min/max envelope of several series on one time axis: per bucket, two points (at
/// the bucket's first and last sample time) carrying each series' extremes in the
/// order they occur, so peaks survive decimation and every series shares `t_s`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Envelope {
    /// Time \[s\].
    pub t_s: Vec<f64>,
    /// The series, decimated.
    pub series: Vec<Vec<f64>>,
}

/// Decimates `series` (all as long as `t_s`) over `[t0_s, t1_s]` into about
/// `2 * buckets` points; a range of no more samples is returned whole.
pub fn envelope(t_s: &[f64], series: &[&[f64]], t0_s: f64, t1_s: f64, buckets: usize) -> Envelope {
    let lo = t_s.partition_point(|&t| t < t0_s);
    let hi = t_s.partition_point(|&t| t <= t1_s).max(lo);
    let n = hi - lo;
    let buckets = buckets.max(1);
    if n <= 2 * buckets {
        return Envelope {
            t_s: t_s[lo..hi].to_vec(),
            series: series.iter().map(|y| y[lo..hi].to_vec()).collect(),
        };
    }
    let mut out = Envelope { t_s: Vec::with_capacity(2 * buckets), series: vec![Vec::new(); series.len()] };
    for b in 0..buckets {
        let a = lo + b * n / buckets;
        let e = (lo + (b + 1) * n / buckets).max(a + 1);
        out.t_s.push(t_s[a]);
        out.t_s.push(t_s[e - 1]);
        for (y, o) in series.iter().zip(out.series.iter_mut()) {
            let seg = &y[a..e];
            // Extremes of the finite values (a sample left out as NaN is a gap; a bucket
            // of gaps only is one).
            let first = seg.iter().position(|v| v.is_finite()).unwrap_or(0);
            let (mut imin, mut imax) = (first, first);
            for (i, v) in seg.iter().enumerate().skip(first) {
                if *v < seg[imin] {
                    imin = i;
                }
                if *v > seg[imax] {
                    imax = i;
                }
            }
            let (first, second) = if imin <= imax { (seg[imin], seg[imax]) } else { (seg[imax], seg[imin]) };
            o.push(first);
            o.push(second);
        }
    }
    out
}

/// Full-resolution prediction of one model, aligned with the signals.
#[derive(Debug, Clone, PartialEq)]
pub struct Prediction {
    /// Time \[s\].
    pub t_s: Vec<f64>,
    /// Measured input as fitted (filtered, delayed by half a sample) \[V\].
    pub u_meas_v: Vec<f64>,
    /// The model's force `f_model(x, v, a)` \[V\].
    pub u_pred_v: Vec<f64>,
    /// Force residual `u - f_model` \[V\].
    pub residual_v: Vec<f64>,
    /// Measured position, as logged \[m\].
    pub x_meas_m: Vec<f64>,
    /// The model's position, simulated over re-initialised windows \[m\].
    pub x_sim_m: Vec<f64>,
    /// Window length of the motion view \[s\].
    pub window_s: f64,
    /// Windows where the simulation diverged.
    pub diverged_windows: usize,
    /// The model's position in the record's own closed loop, when the record names its
    /// controller and holds `yd` ([`crate::identify::views::closed_loop`]) \[m\].
    pub x_loop_m: Option<Vec<f64>>,
}

/// Figures of one model against the measurement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Effects of the model on top of the base, in order.
    pub effects: Vec<EffectKind>,
    /// Fit of the force prediction (moving samples) [%].
    pub force_fit_percent: f64,
    /// RMS of the force residual (moving samples) \[V\].
    pub residual_rms_v: f64,
    /// RMS of the residual on held-out blocks \[V\].
    pub heldout_rms_v: f64,
    /// Fit of the simulated displacement within each window [%].
    pub motion_fit_percent: f64,
    /// RMS of measured minus simulated position \[m\].
    pub motion_error_rms_m: f64,
    /// Window length of the motion view \[s\].
    pub window_s: f64,
    /// Windows where the simulation diverged.
    pub diverged_windows: usize,
    /// Fitted parameters (units in the names).
    pub params: Params,
    /// The unit forces are in (the measurement's `u`).
    pub force_unit: crate::identify::data::measurement::ForceUnit,
    /// The model in the record's own closed loop (the controller its comments name, on
    /// its `yd`), over the whole record; `None` when the record names no controller.
    pub closed_loop: Option<LoopFigures>,
}

/// One model fitted and diagnosed, with its prediction.
#[derive(Debug, Clone)]
pub struct Analysis {
    /// The model (base plus these effects, nonlinear parameters found by search).
    pub model: Vec<ModelEffect>,
    /// Its diagnosis, as `arclab diagnose` gives it.
    pub diagnosis: Diagnosis,
    /// Its prediction.
    pub prediction: Prediction,
    /// Its figures.
    pub summary: Summary,
}

/// Index of the measurement sample at the signals' first time.
fn offset_in(m: &Measurement, s: &Signals) -> Result<usize> {
    let (Some(t0), Some(ts0)) = (m.t_s.first(), s.t_s.first()) else {
        return Err(Error::invalid("measurement", "no samples"));
    };
    let lo = ((ts0 - t0) / s.dt_s).round();
    if lo.is_nan() || lo < 0.0 || lo as usize + s.len() > m.len() {
        return Err(Error::invalid("measurement", "does not cover the prepared signals"));
    }
    Ok(lo as usize)
}

/// The views of `model`, fitted to the signals `s` of `m` and diagnosed (`diagnosis`,
/// whose fit holds the output and the residual): the force prediction from that fit,
/// the motion simulated over windows of `window_s`, the model in the record's own loop
/// `own_loop` when it has one ([`crate::identify::Session::own_loop`]), and their
/// figures. Nothing is
/// fitted; [`crate::identify::Session::analysis`] runs the stages before it once.
///
/// # Errors
/// A fit without its per-sample series, a model the plant cannot run, a bad window, or
/// a measurement that does not match the signals.
pub fn analyse(
    m: &Measurement,
    s: &Signals,
    model: &[ModelEffect],
    diagnosis: &Diagnosis,
    window_s: f64,
    own_loop: Option<&MeasuredLoop>,
) -> Result<Analysis> {
    let fit = &diagnosis.fit;
    if fit.y.len() != s.len() || fit.residual.len() != s.len() {
        return Err(Error::invalid("views", "the fit holds no prediction for these signals"));
    }
    let u_pred_v: Vec<f64> = fit.y.iter().zip(&fit.residual).map(|(y, r)| y - r).collect();
    let rig = to_rig(model, &fit.params, &fit.thetas, travel_of(s))?;
    let sim = simulate_windows(s, &rig, window_s)?;
    let lo = offset_in(m, s)?;
    let x_meas_m = m.x_m[lo..lo + s.len()].to_vec();
    let (x_loop_m, loop_figures) = match own_loop {
        Some(lp) => {
            let c = closed_loop_of(&rig, lp, m)?;
            let figures = LoopFigures::of(&c, lp, fit.heldout_rms, diagnosis.floor.force_rms_v, m.force_unit);
            let mut x = c.x_sim_m;
            // A stopped run: the rest is not drawn.
            x.resize(m.len(), f64::NAN);
            (Some(x[lo..lo + s.len()].to_vec()), Some(figures))
        }
        None => (None, None),
    };
    let start_of: Vec<f64> = {
        let mut v = vec![0.0; s.len()];
        let mut starts = sim.starts.iter().peekable();
        let mut current = 0.0;
        for (k, slot) in v.iter_mut().enumerate() {
            if starts.peek().is_some_and(|&&st| st == k) {
                starts.next();
                current = sim.x_sim_m[k];
            }
            *slot = current;
        }
        v
    };
    let summary = Summary {
        effects: model.iter().map(ModelEffect::kind).collect(),
        force_fit_percent: fit.fit_percent,
        residual_rms_v: fit.residual_rms,
        heldout_rms_v: fit.heldout_rms,
        motion_fit_percent: fit_percent_about(&x_meas_m, &sim.x_sim_m, &start_of),
        motion_error_rms_m: rms(&x_meas_m.iter().zip(&sim.x_sim_m).map(|(a, b)| a - b).collect::<Vec<_>>()),
        window_s,
        diverged_windows: sim.diverged,
        params: fit.params.clone(),
        force_unit: m.force_unit,
        closed_loop: loop_figures,
    };
    let prediction = Prediction {
        t_s: s.t_s.clone(),
        u_meas_v: fit.y.clone(),
        u_pred_v,
        residual_v: fit.residual.clone(),
        x_meas_m,
        x_sim_m: sim.x_sim_m,
        window_s,
        diverged_windows: sim.diverged,
        x_loop_m,
    };
    Ok(Analysis { model: model.to_vec(), diagnosis: diagnosis.clone(), prediction, summary })
}

/// Residual against the state, decimated for scatter plots.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scatter {
    /// Time \[s\].
    pub t_s: Vec<f64>,
    /// Position \[m\].
    pub x_m: Vec<f64>,
    /// Velocity [m/s].
    pub v_mps: Vec<f64>,
    /// Acceleration [m/s^2].
    pub a_mps2: Vec<f64>,
    /// Residual \[V\].
    pub residual_v: Vec<f64>,
    /// Whether each sample is one the fits use (moving, away from rest).
    pub moving: Vec<bool>,
}

/// Auto- and cross-correlations of the residual with their 99 % band.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Correlations {
    /// Lags of the autocorrelation \[s\], from 0.
    pub acf_lag_s: Vec<f64>,
    /// Autocorrelation of the residual.
    pub acf: Vec<f64>,
    /// Lags of the cross-correlation \[s\], negative to positive.
    pub xcf_lag_s: Vec<f64>,
    /// Correlation of the residual at `t + lag` with the input at `t`.
    pub xcf: Vec<f64>,
    /// Half-width of the 99 % band, `2.576 / sqrt(N)`.
    pub band: f64,
    /// Samples used (the residual sampled at twice the filter cut-off).
    pub samples: usize,
    /// Their spacing \[s\].
    pub step_s: f64,
    /// Share of autocorrelation lags (from the first) outside the band.
    pub acf_outside_fraction: f64,
    /// Share of cross-correlation lags outside the band.
    pub xcf_outside_fraction: f64,
}

/// Spectra of the residual.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spectra {
    /// Over position, every moving sample [cycles per metre].
    pub position_both: Option<Spectrum>,
    /// Over position, moving towards +x.
    pub position_positive: Option<Spectrum>,
    /// Over position, moving towards -x.
    pub position_negative: Option<Spectrum>,
    /// Over time \[Hz\].
    pub time: Spectrum,
}

/// Largest spatial frequency shown [cycles per metre] (a pitch of 0.5 mm).
pub const MAX_PER_M: f64 = 2000.0;

/// Where the residual lives: scatter, spectra and correlations.
pub fn failure_views(s: &Signals, p: &Prediction) -> (Scatter, Spectra, Correlations) {
    let idx = stride_indices(s.len(), SCATTER_POINTS);
    let pick = |y: &[f64]| idx.iter().map(|&k| y[k]).collect::<Vec<f64>>();
    let scatter = Scatter {
        t_s: pick(&s.t_s),
        x_m: pick(&s.x_m),
        v_mps: pick(&s.v_mps),
        a_mps2: pick(&s.a_mps2),
        residual_v: pick(&p.residual_v),
        moving: idx.iter().map(|&k| s.moving[k]).collect(),
    };
    let r = &p.residual_v;
    let pos = |d| position_spectrum(&s.x_m, &s.v_mps, r, d, MAX_PER_M).ok();
    let spectra = Spectra {
        position_both: pos(Direction::Both),
        position_positive: pos(Direction::Positive),
        position_negative: pos(Direction::Negative),
        time: time_spectrum(r, s.dt_s, (4.0 * s.cutoff_hz).min(0.5 / s.dt_s)),
    };
    let stride = ((0.5 / (s.cutoff_hz * s.dt_s)).round() as usize).max(1);
    let rd: Vec<f64> = r.iter().step_by(stride).copied().collect();
    let ud: Vec<f64> = s.u_v.iter().step_by(stride).copied().collect();
    let step_s = stride as f64 * s.dt_s;
    let max_lag = ((2.0 / step_s).round() as usize).min(rd.len() / 4).max(1);
    let acf = autocorrelation(&rd, max_lag);
    let xcf = cross_correlation(&rd, &ud, max_lag);
    let band = band_99(rd.len());
    let outside = |c: &[f64]| c.iter().filter(|v| v.abs() > band).count() as f64 / c.len().max(1) as f64;
    let correlations = Correlations {
        acf_lag_s: (0..acf.len()).map(|k| k as f64 * step_s).collect(),
        acf_outside_fraction: outside(acf.get(1..).unwrap_or(&[])),
        acf,
        xcf_lag_s: (0..xcf.len()).map(|k| (k as f64 - max_lag as f64) * step_s).collect(),
        xcf_outside_fraction: outside(&xcf),
        xcf,
        band,
        samples: rd.len(),
        step_s,
    };
    (scatter, spectra, correlations)
}

/// Everything the page draws for one model, decimated: JSON-ready.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PageViews {
    /// Figures of the model.
    pub summary: Summary,
    /// Its diagnosis.
    pub diagnosis: Diagnosis,
    /// Measured u, predicted u, residual, measured x, simulated x over the whole run.
    pub overview: Envelope,
    /// Residual against the state.
    pub scatter: Scatter,
    /// Residual spectra.
    pub spectra: Spectra,
    /// Residual correlations.
    pub correlations: Correlations,
    /// Measured minus the model's position in the record's own closed loop over the
    /// whole run \[m\], when the record names its controller.
    pub loop_overview: Option<Envelope>,
}

/// Buckets of the whole-run overview.
pub const OVERVIEW_BUCKETS: usize = 1500;

/// The series of a prediction in the order of [`PageViews::overview`].
pub fn prediction_series(p: &Prediction) -> [&[f64]; 5] {
    [&p.u_meas_v, &p.u_pred_v, &p.residual_v, &p.x_meas_m, &p.x_sim_m]
}

/// Builds the page's views of an analysis.
pub fn page_views(s: &Signals, a: &Analysis) -> PageViews {
    let p = &a.prediction;
    let (t0, t1) = (p.t_s.first().copied().unwrap_or(0.0), p.t_s.last().copied().unwrap_or(0.0));
    // The prediction and its residual are not drawn where a defect of the record spoils
    // the samples (a spike's residual is the spike, not the model's miss).
    let gap = |y: &[f64]| -> Vec<f64> {
        y.iter()
            .enumerate()
            .map(|(k, v)| if s.spoiled.get(k).copied().unwrap_or(false) { f64::NAN } else { *v })
            .collect()
    };
    let (pred, resid) = (gap(&p.u_pred_v), gap(&p.residual_v));
    let series: [&[f64]; 5] = [&p.u_meas_v, &pred, &resid, &p.x_meas_m, &p.x_sim_m];
    let overview = envelope(&p.t_s, &series, t0, t1, OVERVIEW_BUCKETS);
    let (scatter, spectra, correlations) = failure_views(s, p);
    let loop_overview = p.x_loop_m.as_ref().map(|xl| {
        let err: Vec<f64> = p.x_meas_m.iter().zip(xl).map(|(a, b)| a - b).collect();
        envelope(&p.t_s, &[&err], t0, t1, OVERVIEW_BUCKETS)
    });
    PageViews {
        loop_overview,
        summary: a.summary.clone(),
        diagnosis: a.diagnosis.clone(),
        overview,
        scatter,
        spectra,
        correlations,
    }
}
