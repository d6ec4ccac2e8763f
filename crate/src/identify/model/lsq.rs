//! Linear least squares for regressors that are columns of samples, with
//! cross-validation on contiguous held-out blocks.
//!
//! The data are cut into [`SEGMENTS`] contiguous segments dealt round-robin to the
//! folds, so every fold holds out pieces of the whole run (a frequency sweep is slow
//! at its start and fast at its end: whole-run blocks would each miss a regime). The
//! normal equations are accumulated per fold, so every fold's training set is a sum of
//! the other folds' matrices; columns are scaled to unit RMS and each small system is
//! solved by a rank-revealing decomposition, which names the columns that are the
//! same force on the data instead of giving them huge opposite coefficients.

use nalgebra::{DMatrix, DVector};

use crate::error::{Error, Result};

/// Normal-equation sums `X^T X`, `X^T y`, `y^T y` of one block of samples.
#[derive(Debug, Clone)]
struct Sums {
    xtx: DMatrix<f64>,
    xty: DVector<f64>,
    yty: f64,
    n: usize,
}

impl Sums {
    fn zeros(p: usize) -> Self {
        Sums { xtx: DMatrix::zeros(p, p), xty: DVector::zeros(p), yty: 0.0, n: 0 }
    }

    fn add(&mut self, o: &Sums) {
        self.xtx += &o.xtx;
        self.xty += &o.xty;
        self.yty += o.yty;
        self.n += o.n;
    }

    fn minus(&self, o: &Sums) -> Sums {
        Sums {
            xtx: &self.xtx - &o.xtx,
            xty: &self.xty - &o.xty,
            yty: self.yty - o.yty,
            n: self.n.saturating_sub(o.n),
        }
    }
}

/// A least-squares fit of `y` on the columns.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearFit {
    /// Coefficients, one per column.
    pub coef: Vec<f64>,
    /// RMS of the in-sample residual.
    pub rms: f64,
    /// RMS of the held-out residual (cross-validated).
    pub heldout_rms: f64,
    /// Held-out mean square per block.
    pub heldout_block_ms: Vec<f64>,
    /// Groups of columns (indices) that are the same force on this data: the fit
    /// cannot tell them apart (see [`RANK_TOLERANCE`]).
    pub collinear: Vec<Vec<usize>>,
    /// Correlation of the coefficients' estimates, one row and column per column:
    /// `C_ij = P_ij / sqrt(P_ii P_jj)` with `P` the (pseudo-)inverse of the normal
    /// matrix (scale-free; 0 for a column the fit left out as collinear). Near +-1 for
    /// two columns the data can only tell apart by their sum or difference.
    pub correlation: DMatrix<f64>,
    /// Standard error of each coefficient (in its column's unit) from a delete-one-segment
    /// jackknife over the [`SEGMENTS`] contiguous segments (see [`Uncertainty`]); empty
    /// unless asked for ([`fit_masked_with_errors`]).
    pub std_err: Vec<f64>,
    /// Non-empty segments the jackknife left out in turn (its degrees of freedom are one
    /// fewer); 0 when not computed.
    pub jackknife_segments: usize,
}

/// How the standard errors are estimated: each contiguous segment (about a fortieth of
/// the fitted samples) is left out in turn and the fit repeated on the rest; the spread
/// of those fits, `(G - 1) / G sum (b_g - mean b)^2`, is the jackknife variance. A
/// segment is far longer than the residual's correlation time (the identification
/// filter's `1 / (2 pi fc)`, 3 ms at 50 Hz), so the estimate holds for a coloured
/// residual, where `sigma^2 (X^T X)^-1` would count every filtered sample as new
/// information and come out several times too small.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Uncertainty {
    /// No standard errors (the candidates' searches and fits: only their scores count).
    None,
    /// Jackknife standard errors over the segments.
    Jackknife,
}

/// The two-sided 95 % quantile of Student's t with `dof` degrees of freedom (the normal
/// 1.96 as `dof` grows), by the Cornish-Fisher expansion to the fourth order: within
/// 0.1 % of the table from 5 degrees of freedom on.
pub fn t_quantile_95(dof: usize) -> f64 {
    let z: f64 = 1.959_963_984_540_054;
    let nu = dof.max(1) as f64;
    let terms = [
        (z.powi(3) + z) / 4.0,
        (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / 96.0,
        (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / 384.0,
        (79.0 * z.powi(9) + 776.0 * z.powi(7) + 1482.0 * z.powi(5) - 1920.0 * z.powi(3) - 945.0 * z)
            / 92160.0,
    ];
    z + terms.iter().enumerate().map(|(i, c)| c / nu.powi(i as i32 + 1)).sum::<f64>()
}

/// Contiguous segments the data are cut into for cross-validation.
pub const SEGMENTS: usize = 40;

fn block_sums(
    cols: &[&[f64]],
    y: &[f64],
    keep: Option<&[bool]>,
    ranges: &[std::ops::Range<usize>],
    scale: &[f64],
) -> Sums {
    let p = cols.len();
    // The kept samples, every column scaled and gathered once; then each sum runs over
    // them sample by sample in order, four sums side by side.
    let idx: Vec<usize> =
        ranges.iter().flat_map(|r| r.clone()).filter(|k| !keep.is_some_and(|m| !m[*k])).collect();
    let rows: Vec<Vec<f64>> =
        cols.iter().zip(scale).map(|(c, sc)| idx.iter().map(|k| c[*k] * sc).collect()).collect();
    let yk: Vec<f64> = idx.iter().map(|k| y[*k]).collect();
    let mut operands: Vec<(&[f64], &[f64])> = Vec::with_capacity(p * (p + 3) / 2 + 1);
    for i in 0..p {
        for j in i..p {
            operands.push((&rows[i], &rows[j]));
        }
        operands.push((&rows[i], &yk));
    }
    operands.push((&yk, &yk));
    let acc = dot_many(&operands, 0);
    let mut s = Sums::zeros(p);
    let mut it = acc.iter();
    for i in 0..p {
        for j in i..p {
            let v = it.next().copied().unwrap_or(0.0);
            s.xtx[(i, j)] = v;
            s.xtx[(j, i)] = v;
        }
        s.xty[i] = it.next().copied().unwrap_or(0.0);
    }
    s.yty = it.next().copied().unwrap_or(0.0);
    s.n = idx.len();
    s
}

/// `sum_r x[r] z[r]` over `r` from `start` for every pair of equally long slices, each
/// sum accumulated in order of `r`, four side by side.
fn dot_many(operands: &[(&[f64], &[f64])], start: usize) -> Vec<f64> {
    let mut acc = vec![0.0; operands.len()];
    for (chunk, out) in operands.chunks(4).zip(acc.chunks_mut(4)) {
        let m = chunk.iter().map(|(x, z)| x.len().min(z.len())).min().unwrap_or(0);
        let start = start.min(m);
        match chunk {
            [a, b, c, d] => {
                let (a0, a1, b0, b1) = (&a.0[start..m], &a.1[start..m], &b.0[start..m], &b.1[start..m]);
                let (c0, c1, d0, d1) = (&c.0[start..m], &c.1[start..m], &d.0[start..m], &d.1[start..m]);
                let mut s = [0.0; 4];
                for r in 0..m - start {
                    s[0] += a0[r] * a1[r];
                    s[1] += b0[r] * b1[r];
                    s[2] += c0[r] * c1[r];
                    s[3] += d0[r] * d1[r];
                }
                out.copy_from_slice(&s);
            }
            rest => {
                for ((x, z), o) in rest.iter().zip(out.iter_mut()) {
                    *o = x[start..m].iter().zip(&z[start..m]).fold(0.0, |acc, (p, q)| acc + p * q);
                }
            }
        }
    }
    acc
}

/// Eigenvalues of the column-scaled normal matrix below this share of the largest are
/// treated as zero: a combination of columns that reproduces zero to within about
/// `sqrt(RANK_TOLERANCE)` (3e-5) of their RMS is no information in the data.
pub const RANK_TOLERANCE: f64 = 1e-9;

/// The least-squares solution from the sums by a rank-revealing decomposition: the
/// singular value decomposition of the (symmetric, column-scaled) normal matrix, with
/// directions below [`RANK_TOLERANCE`] left out (the minimum-norm solution). A column
/// that is zero on a training set, or two that are the same force, then give finite
/// coefficients instead of huge opposite ones.
fn solve(s: &Sums) -> Option<DVector<f64>> {
    let p = s.xty.len();
    if p == 0 {
        return None;
    }
    // Small systems (a dozen columns at most): the decomposition is cheap.
    let eig = s.xtx.clone().try_symmetric_eigen(f64::EPSILON, 0)?;
    let top = eig.eigenvalues.iter().fold(0.0f64, |a, v| a.max(*v));
    if !(top > 0.0 && top.is_finite()) {
        return None;
    }
    let v = &eig.eigenvectors;
    let proj = v.transpose() * &s.xty;
    let mut beta = DVector::zeros(p);
    for (i, lam) in eig.eigenvalues.iter().enumerate() {
        if *lam > RANK_TOLERANCE * top {
            beta += v.column(i) * (proj[i] / lam);
        }
    }
    Some(beta)
}

/// Groups of columns that are (nearly) linearly dependent on the sums: each null
/// direction of the scaled normal matrix, as the columns that carry at least a tenth
/// of it, largest share first.
fn collinear_groups(s: &Sums) -> Vec<Vec<usize>> {
    let Some(eig) = s.xtx.clone().try_symmetric_eigen(f64::EPSILON, 0) else { return Vec::new() };
    let top = eig.eigenvalues.iter().fold(0.0f64, |a, v| a.max(*v));
    let mut out = Vec::new();
    for (i, lam) in eig.eigenvalues.iter().enumerate() {
        if *lam <= RANK_TOLERANCE * top {
            let col = eig.eigenvectors.column(i);
            let mut members: Vec<(usize, f64)> =
                col.iter().enumerate().filter(|(_, w)| w.abs() >= 0.1).map(|(j, w)| (j, w.abs())).collect();
            members.sort_by(|a, b| b.1.total_cmp(&a.1));
            if members.len() >= 2 {
                out.push(members.into_iter().map(|(j, _)| j).collect());
            }
        }
    }
    out
}

/// The correlation of the estimates from the sums (see [`LinearFit::correlation`]):
/// the pseudo-inverse of the scaled normal matrix over the directions [`solve`] keeps.
fn estimate_correlation(s: &Sums) -> DMatrix<f64> {
    let p = s.xty.len();
    let Some(eig) = s.xtx.clone().try_symmetric_eigen(f64::EPSILON, 0) else { return DMatrix::zeros(p, p) };
    let top = eig.eigenvalues.iter().fold(0.0f64, |a, v| a.max(*v));
    let mut pinv = DMatrix::zeros(p, p);
    for (i, lam) in eig.eigenvalues.iter().enumerate() {
        if *lam > RANK_TOLERANCE * top {
            let v = eig.eigenvectors.column(i);
            pinv += (v * v.transpose()) / *lam;
        }
    }
    DMatrix::from_fn(p, p, |i, j| {
        let d = (pinv[(i, i)] * pinv[(j, j)]).sqrt();
        if d > 0.0 && d.is_finite() {
            pinv[(i, j)] / d
        } else {
            0.0
        }
    })
}

fn sse(s: &Sums, beta: &DVector<f64>) -> f64 {
    // |y - X b|^2 = y'y - 2 b'X'y + b'X'X b
    (s.yty - 2.0 * beta.dot(&s.xty) + (&s.xtx * beta).dot(beta)).max(0.0)
}

/// The edges of `segments` contiguous segments over `n` samples holding equal numbers of
/// kept samples (equal lengths without a mask): a long record that moves only at its start
/// must still give every fold moving samples to hold out.
pub(crate) fn segment_edges(n: usize, keep: Option<&[bool]>, segments: usize) -> Vec<usize> {
    let by_time = || (0..=segments).map(|b| b * n / segments).collect();
    let Some(mask) = keep else {
        return by_time();
    };
    let total = mask.iter().filter(|k| **k).count();
    if total < segments {
        return by_time();
    }
    let mut edges = Vec::with_capacity(segments + 1);
    edges.push(0);
    let (mut count, mut b) = (0usize, 1usize);
    for (i, &k) in mask.iter().enumerate() {
        count += usize::from(k);
        while b < segments && count * segments >= b * total {
            edges.push(i + 1);
            b += 1;
        }
    }
    edges.push(n);
    edges
}

/// Fits `y` on `cols` by least squares, and cross-validates on `folds` folds of
/// contiguous segments (each fold held out in turn, the others used to fit).
///
/// # Errors
/// When there are no columns, lengths differ, or the system is singular.
pub fn fit(cols: &[&[f64]], y: &[f64], folds: usize) -> Result<LinearFit> {
    fit_masked(cols, y, None, folds)
}

/// As [`fit`], using only the samples where `keep` is true.
///
/// # Errors
/// As [`fit`].
pub fn fit_masked(cols: &[&[f64]], y: &[f64], keep: Option<&[bool]>, folds: usize) -> Result<LinearFit> {
    fit_masked_with_errors(cols, y, keep, folds, Uncertainty::None)
}

/// As [`fit_masked`], with the coefficients' standard errors when `errors` asks for them.
///
/// # Errors
/// As [`fit`].
pub fn fit_masked_with_errors(
    cols: &[&[f64]],
    y: &[f64],
    keep: Option<&[bool]>,
    folds: usize,
    errors: Uncertainty,
) -> Result<LinearFit> {
    let p = cols.len();
    let n = y.len();
    if p == 0 || cols.iter().any(|c| c.len() != n) || keep.is_some_and(|m| m.len() != n) || n < 2 * p.max(1) {
        return Err(Error::invalid("identify", "regressor columns and data do not match"));
    }
    let scale: Vec<f64> = cols
        .iter()
        .map(|c| {
            let ms = c.iter().map(|v| v * v).sum::<f64>() / n as f64;
            // (scale from all samples: only conditioning depends on it)
            if ms > 0.0 {
                1.0 / ms.sqrt()
            } else {
                1.0
            }
        })
        .collect();
    let folds = folds.clamp(2, 20);
    let segments = (SEGMENTS / folds).max(1) * folds;
    let edges = segment_edges(n, keep, segments);
    let blocks: Vec<Sums> = (0..folds)
        .map(|f| {
            let ranges: Vec<_> = (f..segments).step_by(folds).map(|b| edges[b]..edges[b + 1]).collect();
            block_sums(cols, y, keep, &ranges, &scale)
        })
        .collect();
    let mut total = Sums::zeros(p);
    for b in &blocks {
        total.add(b);
    }
    let Some(beta) = solve(&total) else {
        return Err(Error::invalid("identify", "the regressors are linearly dependent on this data"));
    };
    let used = total.n.max(1) as f64;
    let rms = (sse(&total, &beta) / used).sqrt();
    let mut held = Vec::with_capacity(folds);
    let mut held_sse = 0.0;
    for (b, blk) in blocks.iter().enumerate() {
        let mut train = Sums::zeros(p);
        for (c, other) in blocks.iter().enumerate() {
            if c != b {
                train.add(other);
            }
        }
        let Some(bb) = solve(&train) else {
            return Err(Error::invalid(
                "identify",
                "the regressors are linearly dependent on a training block",
            ));
        };
        let e = sse(blk, &bb);
        held_sse += e;
        held.push(e / blk.n.max(1) as f64);
    }
    let (std_err, jackknife_segments) = match errors {
        Uncertainty::None => (Vec::new(), 0),
        Uncertainty::Jackknife => {
            // Each segment's own sums, for the jackknife only: the folds' sums above
            // keep their order of summation (the fits are the same to the bit with or
            // without standard errors).
            let segs: Vec<Sums> = (0..segments)
                .map(|b| block_sums(cols, y, keep, std::slice::from_ref(&(edges[b]..edges[b + 1])), &scale))
                .collect();
            jackknife(&total, &segs, &scale)
        }
    };
    Ok(LinearFit {
        coef: beta.iter().zip(&scale).map(|(b, s)| b * s).collect(),
        rms,
        heldout_rms: (held_sse / used).sqrt(),
        heldout_block_ms: held,
        collinear: collinear_groups(&total),
        correlation: estimate_correlation(&total),
        std_err,
        jackknife_segments,
    })
}

/// Delete-one-segment jackknife standard errors (see [`Uncertainty`]) in the columns'
/// units, and the number of segments used (NaN errors when fewer than 3 hold samples).
fn jackknife(total: &Sums, segs: &[Sums], scale: &[f64]) -> (Vec<f64>, usize) {
    let p = scale.len();
    let fits: Vec<DVector<f64>> =
        segs.iter().filter(|g| g.n > 0).filter_map(|g| solve(&total.minus(g))).collect();
    let g = fits.len();
    if g < 3 {
        return (vec![f64::NAN; p], g);
    }
    let mean = fits.iter().fold(DVector::zeros(p), |a, b| a + b) / g as f64;
    let factor = (g - 1) as f64 / g as f64;
    let se = (0..p)
        .map(|i| {
            let var = factor * fits.iter().map(|b| (b[i] - mean[i]).powi(2)).sum::<f64>();
            var.sqrt() * scale[i]
        })
        .collect();
    (se, g)
}

/// In-sample RMS residual of the fit of `y` on `cols`, using every `stride`-th kept
/// sample: the cheap objective of the nonlinear searches (the filtered signals are
/// band-limited far below the sample rate, so a stride of a few loses nothing).
pub fn rms_only(cols: &[&[f64]], y: &[f64], keep: &[bool], stride: usize) -> f64 {
    let p = cols.len();
    let n = y.len();
    if p == 0 || cols.iter().any(|c| c.len() != n) || keep.len() != n {
        return f64::INFINITY;
    }
    let scale: Vec<f64> = cols
        .iter()
        .map(|c| {
            let ms = c.iter().step_by(stride.max(1)).map(|v| v * v).sum::<f64>();
            if ms > 0.0 {
                1.0 / ms.sqrt()
            } else {
                1.0
            }
        })
        .collect();
    let idx: Vec<std::ops::Range<usize>> = (0..n).step_by(stride.max(1)).map(|k| k..k + 1).collect();
    let sums = block_sums(cols, y, Some(keep), &idx, &scale);
    match solve(&sums) {
        Some(b) => (sse(&sums, &b) / sums.n.max(1) as f64).sqrt(),
        None => f64::INFINITY,
    }
}

/// Where a column of the full regressor sits: one of the fixed columns, or one of the
/// trial columns supplied per evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// Index into the fixed columns.
    Fixed(usize),
    /// Index into the trial columns.
    Trial(usize),
}

/// The search objective of [`rms_only`] for a regressor of which most columns stay the
/// same from one trial to the next: their scaled cross sums over the strided kept
/// samples are formed once, and each trial adds only the sums that involve its own
/// columns (a block update of the normal equations). The sums are accumulated in the
/// same order as [`rms_only`] does, so the result is the same to the last bit.
#[derive(Debug, Clone)]
pub struct FixedGram {
    /// Strided sample indices (every `stride`-th sample, kept or not).
    strided: Vec<usize>,
    /// Positions into `strided` of the kept samples.
    kept: Vec<usize>,
    /// The kept strided samples' indices.
    samples: Vec<usize>,
    /// Scaled fixed columns at the kept strided samples.
    fixed: Vec<Vec<f64>>,
    /// Upper triangle of the fixed columns' cross sums, `fixed.len()` squared, row-major.
    ff: Vec<f64>,
    /// The output at the kept strided samples (when fixed).
    y: Option<Vec<f64>>,
    /// Cross sums of the fixed columns with the fixed output.
    fy: Vec<f64>,
    /// Sum of squares of the fixed output.
    yty: f64,
}

fn column_scale(strided_values: impl Iterator<Item = f64>) -> f64 {
    let ms = strided_values.map(|v| v * v).sum::<f64>();
    if ms > 0.0 {
        1.0 / ms.sqrt()
    } else {
        1.0
    }
}

impl FixedGram {
    /// Prepares the sums of `fixed` columns (and of the output `y`, when it does not
    /// change between trials) over every `stride`-th sample where `keep` is true.
    /// Returns `None` when lengths differ.
    pub fn new(fixed: &[&[f64]], y: Option<&[f64]>, keep: &[bool], stride: usize) -> Option<Self> {
        let n = keep.len();
        if fixed.iter().any(|c| c.len() != n) || y.is_some_and(|y| y.len() != n) {
            return None;
        }
        let strided: Vec<usize> = (0..n).step_by(stride.max(1)).collect();
        let kept: Vec<usize> =
            strided.iter().enumerate().filter(|(_, k)| keep[**k]).map(|(i, _)| i).collect();
        let scale: Vec<f64> = fixed.iter().map(|c| column_scale(strided.iter().map(|k| c[*k]))).collect();
        let cols: Vec<Vec<f64>> = fixed
            .iter()
            .zip(&scale)
            .map(|(c, sc)| kept.iter().map(|i| c[strided[*i]] * sc).collect())
            .collect();
        let p = cols.len();
        let mut ff = vec![0.0; p * p];
        let yk: Option<Vec<f64>> = y.map(|y| kept.iter().map(|i| y[strided[*i]]).collect());
        let mut fy = vec![0.0; p];
        let mut yty = 0.0;
        for r in 0..kept.len() {
            for i in 0..p {
                let ri = cols[i][r];
                if let Some(y) = &yk {
                    fy[i] += ri * y[r];
                }
                for j in i..p {
                    ff[i * p + j] += ri * cols[j][r];
                }
            }
            if let Some(y) = &yk {
                yty += y[r] * y[r];
            }
        }
        let samples = kept.iter().map(|i| strided[*i]).collect();
        Some(FixedGram { strided, kept, samples, fixed: cols, ff, y: yk, fy, yty })
    }

    /// The sample indices the sums run over (every `stride`-th kept sample), in order.
    pub fn samples(&self) -> impl Iterator<Item = usize> + '_ {
        self.samples.iter().copied()
    }

    /// Every `stride`-th sample's index, kept or not, in order.
    pub fn strided_samples(&self) -> &[usize] {
        &self.strided
    }

    /// In-sample RMS residual of the fit on the columns in `order` (fixed ones and
    /// `trial` ones, full length or given at [`FixedGram::strided_samples`] only),
    /// of the fixed output or of `trial_y` (given at
    /// [`FixedGram::samples`]) when given: what [`rms_only`] returns for the same
    /// columns in the same order.
    pub fn rms_with(&self, order: &[Slot], trial: &[&[f64]], trial_y: Option<&[f64]>) -> f64 {
        let n = self.strided.last().map_or(0, |k| k + 1);
        let m = self.kept.len();
        let ns = self.strided.len();
        if trial.iter().any(|c| c.len() < n && c.len() != ns) || trial_y.is_some_and(|y| y.len() != m) {
            return f64::INFINITY;
        }
        let t_cols: Vec<Vec<f64>> = trial
            .iter()
            .map(|c| {
                if c.len() == ns {
                    // Given at the strided samples only.
                    let sc = column_scale(c.iter().copied());
                    self.kept.iter().map(|i| c[*i] * sc).collect()
                } else {
                    let sc = column_scale(self.strided.iter().map(|k| c[*k]));
                    self.samples().map(|k| c[k] * sc).collect()
                }
            })
            .collect();
        let Some(y) = trial_y.or(self.y.as_deref()) else { return f64::INFINITY };
        let col = |s: Slot| -> &[f64] {
            match s {
                Slot::Fixed(i) => &self.fixed[i],
                Slot::Trial(j) => &t_cols[j],
            }
        };
        // The sums that involve a trial column (or the output, when it is a trial
        // one), all in one pass over the samples; the rest was prepared. Each sum is
        // accumulated sample by sample in order, as `rms_only` does.
        let y_trial = trial_y.is_some();
        let p = order.len();
        // (row, column) of the normal matrix (column `p` is the output), and operands.
        let mut targets: Vec<(usize, usize)> = Vec::new();
        let mut operands: Vec<(&[f64], &[f64])> = Vec::new();
        for a in 0..p {
            for b in a..p {
                if matches!((order[a], order[b]), (Slot::Fixed(_), Slot::Fixed(_))) {
                    continue;
                }
                targets.push((a, b));
                operands.push((col(order[a]), col(order[b])));
            }
            if y_trial || matches!(order[a], Slot::Trial(_)) {
                targets.push((a, p));
                operands.push((col(order[a]), y));
            }
        }
        if y_trial {
            targets.push((p, p));
            operands.push((y, y));
        }
        // Leading samples where every trial column is exactly zero add exact zeros to
        // every sum that involves one: start after them (a payload column before its
        // time).
        let start = if y_trial {
            0
        } else {
            t_cols.iter().map(|c| c.iter().position(|v| *v != 0.0).unwrap_or(m)).min().unwrap_or(0)
        };
        let acc = dot_many(&operands, start);
        let pf = self.fixed.len();
        let mut sums = Sums::zeros(p);
        for a in 0..p {
            for b in a..p {
                if let (Slot::Fixed(i), Slot::Fixed(j)) = (order[a], order[b]) {
                    let v = self.ff[i.min(j) * pf + i.max(j)];
                    sums.xtx[(a, b)] = v;
                    sums.xtx[(b, a)] = v;
                }
            }
            if let (Slot::Fixed(i), false) = (order[a], y_trial) {
                sums.xty[a] = self.fy[i];
            }
        }
        sums.yty = self.yty;
        for ((a, b), v) in targets.iter().zip(&acc) {
            match (*a == p, *b == p) {
                (true, _) => sums.yty = *v,
                (false, true) => sums.xty[*a] = *v,
                _ => {
                    sums.xtx[(*a, *b)] = *v;
                    sums.xtx[(*b, *a)] = *v;
                }
            }
        }
        sums.n = m;
        match solve(&sums) {
            Some(b) => (sse(&sums, &b) / sums.n.max(1) as f64).sqrt(),
            None => f64::INFINITY,
        }
    }
}

/// RMS of `col` over the samples where `keep` is true (zero when none are).
pub fn column_rms(col: &[f64], keep: &[bool]) -> f64 {
    let (ss, n) =
        col.iter().zip(keep).filter(|(_, k)| **k).fold((0.0, 0usize), |(s, n), (c, _)| (s + c * c, n + 1));
    if n == 0 {
        0.0
    } else {
        (ss / n as f64).sqrt()
    }
}

/// `y - sum coef_j col_j`.
pub fn residual(cols: &[&[f64]], coef: &[f64], y: &[f64]) -> Vec<f64> {
    (0..y.len()).map(|k| y[k] - cols.iter().zip(coef).map(|(c, b)| c[k] * b).sum::<f64>()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `y = 2 x + 0.5 + e` over `n` samples of a slow chirp, `e` white (`rho = 0`) or
    /// AR(1) with coefficient `rho` (correlation time `1 / (1 - rho)` samples), RMS 0.1.
    fn line(n: usize, rho: f64, seed: u64) -> (Vec<f64>, Vec<f64>) {
        let mut rng = crate::math::Rng::new(seed);
        let x: Vec<f64> = (0..n).map(|k| (k as f64 * 1e-3 * (1.0 + k as f64 * 2e-5)).sin()).collect();
        let mut e = 0.0;
        let gain = (1.0 - rho * rho).sqrt();
        let y = x
            .iter()
            .map(|x| {
                e = rho * e + gain * 0.1 * rng.normal();
                2.0 * x + 0.5 + e
            })
            .collect();
        (x, y)
    }

    #[test]
    fn the_jackknife_error_is_the_textbook_one_for_white_noise_and_honest_for_coloured() {
        let n = 40_000;
        let ones = vec![1.0; n];
        let fit_at = |rho: f64, seed: u64| {
            let (x, y) = line(n, rho, seed);
            fit_masked_with_errors(&[&x, &ones], &y, None, 5, Uncertainty::Jackknife).expect("fits")
        };
        // White noise: sigma / sqrt(sum (x - mean x)^2), the least-squares textbook value.
        let f = fit_at(0.0, 3);
        let (x3, y3) = line(n, 0.0, 3);
        let plain = fit_masked(&[&x3, &ones], &y3, None, 5).expect("fits");
        assert_eq!(
            (&plain.coef, plain.rms, plain.heldout_rms),
            (&f.coef, f.rms, f.heldout_rms),
            "the same fit to the bit"
        );
        let (x, _) = line(n, 0.0, 3);
        let mean = x.iter().sum::<f64>() / n as f64;
        let textbook = 0.1 / x.iter().map(|v| (v - mean).powi(2)).sum::<f64>().sqrt();
        assert_eq!(f.jackknife_segments, SEGMENTS);
        let ratio = f.std_err[0] / textbook;
        assert!((0.75..1.3).contains(&ratio), "jackknife {} against textbook {textbook}", f.std_err[0]);
        // Coloured noise (correlation time 200 samples): the spread of the slope over
        // 40 records against the mean jackknife error, and against the white-noise
        // formula, which counts every sample as new information.
        let rho = 1.0 - 1.0 / 200.0;
        let fits: Vec<LinearFit> = (0..40).map(|seed| fit_at(rho, 100 + seed)).collect();
        let slopes: Vec<f64> = fits.iter().map(|f| f.coef[0]).collect();
        let m = slopes.iter().sum::<f64>() / slopes.len() as f64;
        let spread = (slopes.iter().map(|b| (b - m).powi(2)).sum::<f64>() / (slopes.len() - 1) as f64).sqrt();
        let jack = fits.iter().map(|f| f.std_err[0]).sum::<f64>() / fits.len() as f64;
        assert!((0.6..1.6).contains(&(jack / spread)), "jackknife {jack} against the true spread {spread}");
        assert!(
            spread > 5.0 * textbook,
            "the white-noise formula would be {:.1}x too small",
            spread / textbook
        );
        let covered = fits
            .iter()
            .filter(|f| (f.coef[0] - 2.0).abs() <= t_quantile_95(SEGMENTS - 1) * f.std_err[0])
            .count();
        assert!(covered >= 34, "95 % intervals cover the true slope in {covered} of 40 records");
    }

    #[test]
    fn the_t_quantile_is_the_tables() {
        for (dof, table) in [(5, 2.5706), (10, 2.2281), (39, 2.0227), (120, 1.9799)] {
            assert!((t_quantile_95(dof) / table - 1.0).abs() < 1e-3, "{dof}: {}", t_quantile_95(dof));
        }
    }

    #[test]
    fn every_fold_holds_out_kept_samples_when_only_the_start_moves() {
        // A 400 s log that moves for its first 15 s: time-cut folds gave the moving
        // samples to one or two folds, and the others held out nothing.
        let n = 40_000;
        let keep: Vec<bool> = (0..n).map(|k| k < 1_500).collect();
        let x: Vec<f64> = (0..n).map(|k| (k as f64 * 0.05).sin()).collect();
        let mut rng = crate::math::Rng::new(5);
        let y: Vec<f64> = x.iter().map(|v| 0.5 * v + 0.01 * rng.normal()).collect();
        let f = fit_masked(&[&x], &y, Some(&keep), 5).expect("fits");
        assert_eq!(f.heldout_block_ms.len(), 5);
        for (b, ms) in f.heldout_block_ms.iter().enumerate() {
            assert!(*ms > 0.5e-4 && *ms < 2e-4, "fold {b} held out {ms} (noise 1e-4)");
        }
        let edges = segment_edges(n, Some(&keep), 40);
        assert_eq!((edges.len(), edges[0], edges[40]), (41, 0, n));
        assert!(edges.windows(2).all(|w| w[0] <= w[1]));
        assert!(edges[39] <= 1_500, "the kept samples are spread over all segments: {edges:?}");
    }

    #[test]
    fn recovers_coefficients_and_cross_validates() {
        let n = 5000;
        let x1: Vec<f64> = (0..n).map(|k| (k as f64 * 0.01).sin()).collect();
        let x2: Vec<f64> = (0..n).map(|k| 1e-3 * (k as f64 * 0.037).cos()).collect();
        let mut rng = crate::math::Rng::new(3);
        let y: Vec<f64> = (0..n).map(|k| 2.0 * x1[k] - 300.0 * x2[k] + 0.01 * rng.normal()).collect();
        let f = fit(&[&x1, &x2], &y, 5).expect("fits");
        assert!((f.coef[0] - 2.0).abs() < 1e-3 && (f.coef[1] + 300.0).abs() < 1.0, "{:?}", f.coef);
        assert!((f.rms - 0.01).abs() < 1e-3 && f.heldout_rms >= f.rms && f.heldout_rms < 0.0105);
        assert_eq!(f.heldout_block_ms.len(), 5);
    }
}
