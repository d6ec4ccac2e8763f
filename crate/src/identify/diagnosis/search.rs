//! Finding the nonlinear parameters of a candidate effect, as its file declares
//! ([`crate::effects::Search`]): a coarse grid, then golden section on the
//! least-squares residual. Position-periodic candidates start from the peak of the
//! residual's spectrum over position; a stretch of travel from the residual's
//! Coulomb-like profile along it.

use crate::effects::{Record, Search};
use crate::error::Result;
use crate::identify::data::signals::Signals;
use crate::identify::diagnosis::ranges::{moving_travel, record_times};
pub use crate::identify::diagnosis::ranges::{pitch_range, PitchRange, MIN_PERIODS, SHORTEST_PITCH_M};
use crate::identify::model::catalogue::{candidate_at, EffectKind, ModelEffect};
use crate::identify::model::design;
use crate::identify::model::design::{design, record, replaced, Design};
use crate::identify::model::lsq;
use crate::math::{cos, sin};

/// Every how many samples the search objective looks at.
pub const SEARCH_STRIDE: usize = 4;

/// In-sample RMS of the model `base + cand`, every column built anew.
fn objective_full(s: &Signals, base: &[ModelEffect], cand: &ModelEffect) -> f64 {
    let mut effects = base.to_vec();
    effects.push(cand.clone());
    let d = design(s, &effects);
    let refs: Vec<&[f64]> = d.cols.iter().map(Vec::as_slice).collect();
    lsq::rms_only(&refs, &d.y, &s.moving, SEARCH_STRIDE)
}

/// The record at the strided samples only, for candidates whose columns need no filter.
struct Strided {
    t_s: Vec<f64>,
    x_m: Vec<f64>,
    v_mps: Vec<f64>,
    a_mps2: Vec<f64>,
    a_raw_mps2: Vec<f64>,
    u_v: Vec<f64>,
    sign: Vec<f64>,
}

impl Strided {
    /// `approximate`: the filtered acceleration stands for the measured one, so a
    /// column that the filter should take (a payload's step times the acceleration) is
    /// approximated without it.
    fn new(s: &Signals, idx: &[usize], approximate: bool) -> Self {
        let pick = |y: &[f64]| idx.iter().map(|&k| y[k]).collect();
        Strided {
            t_s: pick(&s.t_s),
            x_m: pick(&s.x_m),
            v_mps: pick(&s.v_mps),
            a_mps2: pick(&s.a_mps2),
            a_raw_mps2: pick(if approximate { &s.a_mps2 } else { &s.a_raw_mps2 }),
            u_v: pick(&s.u_raw_v),
            sign: pick(&s.sign),
        }
    }

    fn record(&self) -> Record<'_> {
        Record {
            t_s: &self.t_s,
            x_m: &self.x_m,
            v_mps: &self.v_mps,
            a_mps2: &self.a_mps2,
            a_raw_mps2: &self.a_raw_mps2,
            u_v: &self.u_v,
            sign: &self.sign,
        }
    }
}

/// The search objective for one candidate effect on top of `base`: the base model's
/// columns and their sums are prepared once ([`lsq::FixedGram`]), each trial builds
/// only the candidate's own columns. Gives the same values as building the whole
/// design per trial; falls back to that when the base already holds the effect.
struct Objective<'a> {
    s: &'a Signals,
    base: &'a [ModelEffect],
    kind: EffectKind,
    /// The prepared base (`None`: build everything per trial).
    fast: Option<(lsq::FixedGram, Vec<lsq::Slot>)>,
    /// The strided record, for a candidate whose columns need no filter (or, when
    /// approximate, whose filter is left out).
    strided: Option<Strided>,
    /// The filter of a filtered candidate's columns left out ([`Objective::approximate`]).
    approximate: bool,
}

impl<'a> Objective<'a> {
    /// The objective for `kind` on top of `base`, whose design is `d`.
    fn new(s: &'a Signals, base: &'a [ModelEffect], d: &Design, kind: EffectKind) -> Self {
        Self::with(s, base, d, kind, false)
    }

    /// As [`Objective::new`], a filtered candidate's columns taken without the filter at
    /// the strided samples, the filtered acceleration standing for the measured one:
    /// what the filter changes lies within a few of its time constants of a payload's
    /// step (20 ms at 50 Hz), far inside a grid cell, so a grid over the record finds the
    /// right cell at a sixth of the cost; the filtered objective then refines in it.
    fn approximate(s: &'a Signals, base: &'a [ModelEffect], d: &Design, kind: EffectKind) -> Self {
        Self::with(s, base, d, kind, true)
    }

    fn with(
        s: &'a Signals,
        base: &'a [ModelEffect],
        d: &Design,
        kind: EffectKind,
        approximate: bool,
    ) -> Self {
        let fast = if base.iter().any(|e| e.kind() == kind) { None } else { Self::prepare(s, base, d, kind) };
        let unfiltered = approximate || kind.candidate().is_some_and(|c| !c.filtered);
        let strided = match &fast {
            Some((gram, _)) if unfiltered => Some(Strided::new(s, gram.strided_samples(), approximate)),
            _ => None,
        };
        Objective { s, base, kind, fast, strided, approximate }
    }

    fn prepare(
        s: &Signals,
        base: &[ModelEffect],
        d: &Design,
        kind: EffectKind,
    ) -> Option<(lsq::FixedGram, Vec<lsq::Slot>)> {
        use lsq::Slot::{Fixed, Trial};
        // The base columns the candidate replaces (presliding: the Coulomb jump) leave.
        let replaces = kind.candidate().map_or(&[][..], |c| c.replaces);
        let gone = |i: usize| {
            d.owners[i].is_none()
                && replaces.iter().any(|r| {
                    *r == EffectKind::Coulomb && d.names[i] == crate::identify::model::catalogue::COULOMB
                })
                && !replaced(base, EffectKind::Coulomb)
        };
        let fixed: Vec<&[f64]> =
            (0..d.cols.len()).filter(|&i| !gone(i)).map(|i| d.cols[i].as_slice()).collect();
        let pf = fixed.len();
        let order = (0..pf).map(Fixed).chain((0..design::added_columns(kind)).map(Trial)).collect();
        let delays = kind.typical().identified().input_delay_s().is_some();
        let y = (!delays).then_some(d.y.as_slice());
        let gram = lsq::FixedGram::new(&fixed, y, &s.moving, SEARCH_STRIDE)?;
        Some((gram, order))
    }

    /// In-sample RMS (every [`SEARCH_STRIDE`]-th kept sample) with each of `cands`
    /// added in turn; the candidates' columns go through the filter side by side.
    fn eval_many(&self, cands: &[ModelEffect]) -> Vec<f64> {
        // A few at a time: enough to fill the filter's lanes, little memory.
        cands.chunks(4).flat_map(|c| self.eval_chunk(c)).collect()
    }

    fn eval_chunk(&self, cands: &[ModelEffect]) -> Vec<f64> {
        let Some((gram, order)) = &self.fast else {
            return cands.iter().map(|c| objective_full(self.s, self.base, c)).collect();
        };
        // Each candidate's raw columns, then one filter pass over all that need it.
        let mut cols: Vec<Vec<f64>> = Vec::new();
        let mut filtered: Vec<bool> = Vec::new();
        let trials: Vec<TrialColumns> =
            cands.iter().map(|c| self.trial_columns(gram, c, &mut cols, &mut filtered)).collect();
        let mut refs: Vec<&mut [f64]> =
            cols.iter_mut().zip(&filtered).filter(|(_, f)| **f).map(|(c, _)| c.as_mut_slice()).collect();
        self.s.filter_in_place(&mut refs);
        trials
            .iter()
            .map(|t| {
                let refs: Vec<&[f64]> = cols[t.cols.clone()].iter().map(Vec::as_slice).collect();
                gram.rms_with(order, &refs, t.y.as_deref())
            })
            .collect()
    }

    /// Appends `cand`'s raw columns to `cols` (and to `filtered` whether each still
    /// needs the filter): over the strided samples only for a candidate whose columns
    /// need no filter; a delay brings its own output instead.
    fn trial_columns(
        &self,
        gram: &lsq::FixedGram,
        cand: &ModelEffect,
        cols: &mut Vec<Vec<f64>>,
        filtered: &mut Vec<bool>,
    ) -> TrialColumns {
        let s = self.s;
        let from = cols.len();
        let id = cand.identified();
        let y = match id.input_delay_s() {
            Some(delay_s) => {
                let idx: Vec<usize> = gram.samples().collect();
                Some(design::input_delayed_at(s, delay_s, &idx))
            }
            None => {
                let needs_filter = !self.approximate && self.kind.candidate().is_some_and(|c| c.filtered);
                match &self.strided {
                    Some(st) => id.columns(&st.record(), cols),
                    None => id.columns(&record(s), cols),
                }
                filtered.resize(cols.len(), needs_filter);
                None
            }
        };
        TrialColumns { cols: from..cols.len(), y }
    }
}

/// Where one trial's columns sit in a batch, and its output when it has its own.
struct TrialColumns {
    cols: std::ops::Range<usize>,
    y: Option<Vec<f64>>,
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
fn grid_then_golden(grid: &[f64], f: &mut dyn FnMut(&[f64]) -> Vec<f64>) -> Option<(f64, f64)> {
    let vals: Vec<f64> = f(grid);
    let (i, _) = vals.iter().enumerate().filter(|(_, v)| v.is_finite()).min_by(|a, b| a.1.total_cmp(b.1))?;
    let lo = grid[i.saturating_sub(1)];
    let hi = grid[(i + 1).min(grid.len() - 1)];
    let (x, fx) = golden(lo, hi, 18, &mut |g| f(&[g]).first().copied().unwrap_or(f64::INFINITY));
    if fx <= vals[i] {
        Some((x, fx))
    } else {
        Some((grid[i], vals[i]))
    }
}

fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| lo.ln() + (hi.ln() - lo.ln()) * k as f64 / (n - 1) as f64).collect()
}

/// The candidate `make(p)` with its one nonlinear parameter `p` searched over `grid`
/// (of `ln p` when `log`).
fn one(
    s: &Signals,
    (base, d): (&[ModelEffect], &Design),
    kind: EffectKind,
    log: bool,
    grid: &[f64],
) -> Option<ModelEffect> {
    let make = |p: f64| candidate_at(kind, &[p]);
    let obj = Objective::new(s, base, d, kind);
    let param = |g: f64| if log { g.exp() } else { g };
    let mut f = |gs: &[f64]| {
        let cands: Vec<ModelEffect> = gs.iter().map(|g| make(param(*g))).collect();
        obj.eval_many(&cands)
    };
    let (g, _) = grid_then_golden(grid, &mut f)?;
    Some(make(param(g)))
}

/// Spectrum of `r` (or of the ratio `r / w` when `w` is given, for ripple) over
/// position, the samples a defect of the record spoils left out: the strongest
/// wavenumber [cycles/m] in `[k_lo, k_hi]`.
fn position_peak(s: &Signals, r: &[f64], w: Option<&[f64]>, k_lo: f64, k_hi: f64, range: f64) -> Option<f64> {
    let x = &s.x_m;
    let (lo, hi) = x.iter().fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
    let nb = ((range / 1e-4).ceil() as usize).clamp(256, 8192);
    let width = (hi - lo) / nb as f64;
    if width <= 0.0 {
        return None;
    }
    let (mut num, mut den) = (vec![0.0; nb], vec![0.0; nb]);
    for k in (0..x.len()).filter(|&k| s.unspoiled(k)) {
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

/// The candidate of `kind` with its nonlinear parameters fitted on top of `base`, as
/// its file's [`Search`] says, or `None` when it cannot be tested on this data (a
/// periodic effect with fewer than [`MIN_PERIODS`] periods in the travelled range, a
/// stretch that would cover most of the travel) or `kind` is not a candidate.
///
/// # Errors
/// When the base model cannot be fitted.
pub fn candidate(s: &Signals, base: &[ModelEffect], kind: EffectKind) -> Result<Option<ModelEffect>> {
    match kind.candidate() {
        // (Nothing to search: no design needed.)
        Some(c) if c.search == Search::None => Ok(Some(candidate_at(kind, &[]))),
        Some(_) => candidate_given(s, base, &design(s, base), kind, None),
        None => Ok(None),
    }
}

/// Effect `i` of `model` searched again with the others in place ([`candidate`] of its
/// kind on the rest of the model): how a refinement, and the jackknife of
/// [`crate::identify::searched`], find its searched values anew.
///
/// # Errors
/// As [`candidate`].
pub fn candidate_again(s: &Signals, model: &[ModelEffect], i: usize) -> Result<Option<ModelEffect>> {
    let others: Vec<ModelEffect> =
        model.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, e)| e.clone()).collect();
    candidate(s, &others, model[i].kind())
}

/// As [`candidate`], given the design `d` of `base` ([`design`]; the searches add
/// their trial columns to it) and the base model's residual when it is at hand (the
/// position-periodic and stretch candidates start from it).
///
/// # Errors
/// As [`candidate`].
pub(crate) fn candidate_given(
    s: &Signals,
    base: &[ModelEffect],
    d: &Design,
    kind: EffectKind,
    base_residual: Option<&[f64]>,
) -> Result<Option<ModelEffect>> {
    let Some(c) = kind.candidate() else { return Ok(None) };
    let bd = (base, d);
    Ok(match c.search {
        Search::None => Some(candidate_at(kind, &[])),
        Search::Stretch => {
            let residual = residual_or_fit(s, base, base_residual)?;
            stretch(s, bd, kind, &residual)
        }
        Search::LogGrid { lo, hi, n } => one(s, bd, kind, true, &log_grid(lo, hi, n)),
        Search::LinearGrid { lo, hi, n } => {
            let grid: Vec<f64> = (0..n).map(|k| lo + (hi - lo) * k as f64 / (n - 1).max(1) as f64).collect();
            one(s, bd, kind, false, &grid)
        }
        Search::RecordTime { margin, n } => {
            let (lo, hi) = record_times(s, margin);
            let steps = (n - 1).max(1) as f64;
            let grid: Vec<f64> = (0..n).map(|k| lo + (hi - lo) * k as f64 / steps).collect();
            // The grid on the approximate objective, the refinement on the filtered one.
            let (base, d) = bd;
            let make = |p: f64| candidate_at(kind, &[p]);
            let coarse = Objective::approximate(s, base, d, kind);
            let fine = Objective::new(s, base, d, kind);
            let vals = coarse.eval_many(&grid.iter().map(|g| make(*g)).collect::<Vec<_>>());
            let best =
                vals.iter().enumerate().filter(|(_, v)| v.is_finite()).min_by(|a, b| a.1.total_cmp(b.1));
            best.map(|(i, _)| {
                let (lo, hi) = (grid[i.saturating_sub(1)], grid[(i + 1).min(grid.len() - 1)]);
                let mut f = |g: f64| fine.eval_many(&[make(g)]).first().copied().unwrap_or(f64::INFINITY);
                let (x, fx) = golden(lo, hi, 18, &mut f);
                make(if fx <= f(grid[i]) { x } else { grid[i] })
            })
        }
        Search::Pitch { by_input } => {
            let make = |pitch_m: f64| candidate_at(kind, &[pitch_m]);
            let range = s.range_m();
            let PitchRange { shortest_m: p_min, longest_m: p_max, .. } = pitch_range(s);
            if p_max <= p_min {
                return Ok(None);
            }
            let residual = residual_or_fit(s, base, base_residual)?;
            let w = by_input.then_some(s.u_raw_v.as_slice());
            let Some(k) = position_peak(s, &residual, w, 1.0 / p_max, 1.0 / p_min, range) else {
                return Ok(None);
            };
            let step = 0.2 / range;
            let (lo, hi) = ((k - step).max(1.0 / p_max), (k + step).min(1.0 / p_min));
            let obj = Objective::new(s, base, d, kind);
            let mut f = |kk: f64| obj.eval_many(&[make(1.0 / kk)]).first().copied().unwrap_or(f64::INFINITY);
            let (kb, _) = golden(lo, hi, 20, &mut f);
            Some(make(1.0 / kb))
        }
    })
}

/// The base model's residual: the one the caller already has (same length as the
/// data), else fitted now.
fn residual_or_fit<'a>(
    s: &Signals,
    base: &[ModelEffect],
    given: Option<&'a [f64]>,
) -> Result<std::borrow::Cow<'a, [f64]>> {
    Ok(match given {
        Some(r) if r.len() == s.len() => std::borrow::Cow::Borrowed(r),
        _ => std::borrow::Cow::Owned(crate::identify::model::design::fit(s, base, 2)?.residual),
    })
}

/// A candidate of `kind` on the stretch `[a, b]` with sharp edges (its searched values
/// are the stretch's ends).
pub fn stretch_effect(kind: EffectKind, start_m: f64, end_m: f64) -> ModelEffect {
    candidate_at(kind, &[start_m, end_m])
}

/// A candidate of `kind` on the stretch `[a, b]` with edges `edge_m` wide.
fn smooth_stretch(kind: EffectKind, start_m: f64, end_m: f64, edge_m: f64) -> ModelEffect {
    candidate_at(kind, &[start_m, end_m, edge_m])
}

/// Bins of the friction profile along the travel.
const STRETCH_BINS: usize = 50;

/// The stretch of travel where friction differs: the residual's Coulomb-like part per
/// position bin (`sum r Sf / sum Sf^2`, over the moving samples) about its median,
/// the strongest bin grown over its neighbours of the same sign above half of it;
/// then each end by golden section on the least-squares residual, twice in turn, the
/// edges' width (sharp when nothing is gained) and the ends once more with it.
/// `None` when the stretch would cover most of the travel (that is the Coulomb level
/// itself) or the travel is too short.
fn stretch(
    s: &Signals,
    (base, d): (&[ModelEffect], &Design),
    kind: EffectKind,
    r: &[f64],
) -> Option<ModelEffect> {
    let idx: Vec<usize> = (0..s.len()).filter(|&k| s.moving[k]).collect();
    let (x0, x1) = moving_travel(s)?;
    let w = (x1 - x0) / STRETCH_BINS as f64;
    let (mut num, mut den) = (vec![0.0; STRETCH_BINS], vec![0.0; STRETCH_BINS]);
    for &k in &idx {
        let b = (((s.x_m[k] - x0) / w) as usize).min(STRETCH_BINS - 1);
        num[b] += r[k] * s.sign[k];
        den[b] += s.sign[k] * s.sign[k];
    }
    let prof: Vec<Option<f64>> = num.iter().zip(&den).map(|(n, d)| (*d > 0.0).then(|| n / d)).collect();
    let mut vals: Vec<f64> = prof.iter().flatten().copied().collect();
    if vals.len() < 5 {
        return None;
    }
    vals.sort_by(f64::total_cmp);
    let med = vals[vals.len() / 2];
    let dev = |b: usize| prof[b].map_or(0.0, |p| p - med);
    let peak = (0..STRETCH_BINS).max_by(|a, b| dev(*a).abs().total_cmp(&dev(*b).abs()))?;
    let top = dev(peak);
    let (mut a, mut b) = (peak, peak);
    while a > 0 && dev(a - 1) * top.signum() >= 0.5 * top.abs() {
        a -= 1;
    }
    while b + 1 < STRETCH_BINS && dev(b + 1) * top.signum() >= 0.5 * top.abs() {
        b += 1;
    }
    if (b - a + 1) * 10 > STRETCH_BINS * 7 {
        return None;
    }
    let obj = Objective::new(s, base, d, kind);
    let cost = |c: ModelEffect| obj.eval_many(&[c]).first().copied().unwrap_or(f64::INFINITY);
    let (mut lo, mut hi, mut edge) = (x0 + a as f64 * w, x0 + (b + 1) as f64 * w, 0.0);
    let ends = |lo: &mut f64, hi: &mut f64, edge: f64| {
        let (l, _) = golden(*lo - 1.5 * w, (*lo + 1.5 * w).min(*hi - 0.5 * w), 14, &mut |g| {
            cost(smooth_stretch(kind, g, *hi, edge.min(*hi - g)))
        });
        *lo = l;
        let (h, _) = golden((*hi - 1.5 * w).max(*lo + 0.5 * w), *hi + 1.5 * w, 14, &mut |g| {
            cost(smooth_stretch(kind, *lo, g, edge.min(g - *lo)))
        });
        *hi = h;
    };
    for _ in 0..2 {
        ends(&mut lo, &mut hi, edge);
    }
    // The edges' width, from sharp to the stretch's length, and the ends again with it
    // (a smooth edge seen as sharp puts each end a little inside or outside).
    let (e, fe) = golden(0.0, hi - lo, 16, &mut |g| cost(smooth_stretch(kind, lo, hi, g)));
    if fe < cost(smooth_stretch(kind, lo, hi, 0.0)) {
        edge = e;
        ends(&mut lo, &mut hi, edge);
    }
    Some(smooth_stretch(kind, lo, hi, edge.min(hi - lo)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identify::data::signals::test_sweep as signals;

    fn at(kind: EffectKind, v: &[f64]) -> ModelEffect {
        candidate_at(kind, v)
    }

    #[test]
    fn the_prepared_objective_gives_the_same_bits_as_the_whole_design() {
        let s = signals();
        let bases: Vec<Vec<ModelEffect>> = vec![
            vec![],
            vec![at(EffectKind::Presliding, &[3e4])],
            vec![at(EffectKind::Delay, &[1e-3]), at(EffectKind::Offset, &[])],
            vec![at(EffectKind::Cogging, &[0.01])],
        ];
        let trials = [
            at(EffectKind::Stribeck, &[3e-3]),
            at(EffectKind::Presliding, &[5e4]),
            at(EffectKind::Cogging, &[0.011]),
            at(EffectKind::Ripple, &[0.013]),
            at(EffectKind::Payload, &[1.1]),
            at(EffectKind::Delay, &[2.5e-3]),
        ];
        for base in &bases {
            for cand in &trials {
                let obj = Objective::new(&s, base, &design(&s, base), cand.kind());
                let fast = obj.eval_many(std::slice::from_ref(cand))[0];
                let full = objective_full(&s, base, cand);
                assert!(fast.is_finite(), "{base:?} + {cand:?}");
                assert_eq!(fast.to_bits(), full.to_bits(), "{base:?} + {cand:?}: {fast} vs {full}");
            }
        }
    }

    #[test]
    fn a_batch_of_trials_gives_the_values_one_by_one() {
        let s = signals();
        let cands: Vec<ModelEffect> = [1e-3, 2e-3, 4e-3, 8e-3, 1.6e-2, 3.2e-2]
            .iter()
            .map(|v| at(EffectKind::Stribeck, &[*v]))
            .collect();
        let obj = Objective::new(&s, &[], &design(&s, &[]), EffectKind::Stribeck);
        let batch = obj.eval_many(&cands);
        // One column alone is filtered in pieces, four side by side as a whole: the
        // two agree to within the filter's rounding noise.
        for (c, b) in cands.iter().zip(&batch) {
            let full = objective_full(&s, &[], c);
            assert!((b - full).abs() <= 1e-10 * full, "{c:?}: {b} vs {full}");
        }
    }
}
