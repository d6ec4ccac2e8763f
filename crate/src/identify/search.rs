//! Finding the nonlinear parameter of a candidate effect: a coarse grid, then golden
//! section on the least-squares residual. Position-periodic candidates start from the
//! peak of the residual's spectrum over position.

use super::lsq;
use super::model::{design, ModelEffect};
use super::signals::Signals;
use crate::error::Result;
use crate::math::{cos, sin};

/// Fewest periods of a position-periodic effect inside the travelled range.
pub const MIN_PERIODS: f64 = 3.0;

/// Every how many samples the search objective looks at.
pub const SEARCH_STRIDE: usize = 4;

/// In-sample RMS of the model `base + cand`.
fn objective(s: &Signals, base: &[ModelEffect], cand: &ModelEffect) -> f64 {
    let mut effects = base.to_vec();
    effects.push(cand.clone());
    let Ok(d) = design(s, &effects) else { return f64::INFINITY };
    let refs: Vec<&[f64]> = d.cols.iter().map(Vec::as_slice).collect();
    lsq::rms_only(&refs, &d.y, &s.moving, SEARCH_STRIDE)
}

/// Minimises `f` on `[a, b]` by golden section.
fn golden(mut a: f64, mut b: f64, iters: usize, f: &mut dyn FnMut(f64) -> f64) -> (f64, f64) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..iters {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = f(d);
        }
    }
    if fc < fd {
        (c, fc)
    } else {
        (d, fd)
    }
}

/// Grid search over `grid` (in the search variable), then golden section between the
/// best point's neighbours. `to_param` maps the search variable to the parameter.
fn grid_then_golden(grid: &[f64], f: &mut dyn FnMut(f64) -> f64) -> Option<(f64, f64)> {
    let vals: Vec<f64> = grid.iter().map(|g| f(*g)).collect();
    let (i, _) = vals.iter().enumerate().filter(|(_, v)| v.is_finite()).min_by(|a, b| a.1.total_cmp(b.1))?;
    let lo = grid[i.saturating_sub(1)];
    let hi = grid[(i + 1).min(grid.len() - 1)];
    let (x, fx) = golden(lo, hi, 18, f);
    if fx <= vals[i] {
        Some((x, fx))
    } else {
        Some((grid[i], vals[i]))
    }
}

fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| lo.ln() + (hi.ln() - lo.ln()) * k as f64 / (n - 1) as f64).collect()
}

fn one(
    s: &Signals,
    base: &[ModelEffect],
    effect: &str,
    name: &str,
    log: bool,
    grid: &[f64],
) -> Option<ModelEffect> {
    let mut f = |g: f64| {
        let v = if log { g.exp() } else { g };
        objective(s, base, &ModelEffect::new(effect, name, v))
    };
    let (g, _) = grid_then_golden(grid, &mut f)?;
    Some(ModelEffect::new(effect, name, if log { g.exp() } else { g }))
}

/// Spectrum of `r` (or of the ratio `r / w` when `w` is given, for ripple) over
/// position: the strongest wavenumber [cycles/m] in `[k_lo, k_hi]`.
fn position_peak(x: &[f64], r: &[f64], w: Option<&[f64]>, k_lo: f64, k_hi: f64, range: f64) -> Option<f64> {
    let (lo, hi) = x.iter().fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
    let nb = ((range / 1e-4).ceil() as usize).clamp(256, 8192);
    let width = (hi - lo) / nb as f64;
    if width <= 0.0 {
        return None;
    }
    let (mut num, mut den) = (vec![0.0; nb], vec![0.0; nb]);
    for k in 0..x.len() {
        let b = (((x[k] - lo) / width) as usize).min(nb - 1);
        match w {
            Some(w) => {
                num[b] += r[k] * w[k];
                den[b] += w[k] * w[k];
            }
            None => {
                num[b] += r[k];
                den[b] += 1.0;
            }
        }
    }
    let pts: Vec<(f64, f64, f64)> = (0..nb)
        .filter(|&b| den[b] > 0.0)
        .map(|b| (lo + (b as f64 + 0.5) * width, num[b] / den[b], den[b]))
        .collect();
    let step = 0.2 / range;
    let mut best = (0.0, k_lo);
    let mut k = k_lo;
    while k <= k_hi {
        let w = std::f64::consts::TAU * k;
        let (mut c, mut sn, mut wt) = (0.0, 0.0, 0.0);
        for &(xb, yb, db) in &pts {
            let ww = db.sqrt();
            c += ww * yb * cos(w * xb);
            sn += ww * yb * sin(w * xb);
            wt += ww;
        }
        let p = (c * c + sn * sn) / wt.max(1e-300);
        if p > best.0 {
            best = (p, k);
        }
        k += step;
    }
    Some(best.1)
}

/// The candidate `effect` with its nonlinear parameter fitted on top of `base`, or
/// `None` when it cannot be tested on this data (a periodic effect with fewer than
/// [`MIN_PERIODS`] periods in the travelled range, a payload without room around it).
///
/// # Errors
/// When the base model cannot be fitted.
pub fn candidate(s: &Signals, base: &[ModelEffect], effect: &str) -> Result<Option<ModelEffect>> {
    Ok(match effect {
        "offset" | "asymmetry" => Some(ModelEffect::new(effect, "", 0.0)),
        "stribeck" => one(s, base, effect, "vs_mps", true, &log_grid(2e-4, 5e-2, 14)),
        "presliding" => one(s, base, effect, "k_per_m", true, &log_grid(1e2, 3e6, 16)),
        "delay" => {
            let grid: Vec<f64> = (0..=20).map(|k| k as f64 * 1e-3).collect();
            one(s, base, effect, "delay_s", false, &grid)
        }
        "payload" => {
            let (t0, t1) = (s.t_s[0], s.t_s[s.len() - 1]);
            let margin = 0.05 * (t1 - t0);
            let grid: Vec<f64> =
                (0..=100).map(|k| t0 + margin + (t1 - t0 - 2.0 * margin) * k as f64 / 100.0).collect();
            one(s, base, effect, "time_s", false, &grid)
        }
        "cogging" | "ripple" => {
            let range = s.range_m();
            let v_rms = (s.v_mps.iter().map(|v| v * v).sum::<f64>() / s.len() as f64).sqrt();
            let p_min = (2.0 * v_rms / s.cutoff_hz).max(1e-3);
            let p_max = range / MIN_PERIODS;
            if p_max <= p_min {
                return Ok(None);
            }
            let fit = super::model::fit(s, base, 2)?;
            let w = (effect == "ripple").then_some(s.u_raw_v.as_slice());
            let Some(k) = position_peak(&s.x_m, &fit.residual, w, 1.0 / p_max, 1.0 / p_min, range) else {
                return Ok(None);
            };
            let step = 0.2 / range;
            let (lo, hi) = ((k - step).max(1.0 / p_max), (k + step).min(1.0 / p_min));
            let mut f = |kk: f64| objective(s, base, &ModelEffect::new(effect, "pitch_m", 1.0 / kk));
            let (kb, _) = golden(lo, hi, 20, &mut f);
            Some(ModelEffect::new(effect, "pitch_m", 1.0 / kb))
        }
        _ => None,
    })
}
