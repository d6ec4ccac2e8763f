//! Linear least squares for regressors that are columns of samples, with
//! cross-validation on contiguous held-out blocks.
//!
//! The data are cut into [`SEGMENTS`] contiguous segments dealt round-robin to the
//! folds, so every fold holds out pieces of the whole run (a frequency sweep is slow
//! at its start and fast at its end: whole-run blocks would each miss a regime). The
//! normal equations are accumulated per fold, so every fold's training set is a sum of
//! the other folds' matrices; columns are scaled to unit RMS before solving,
//! which keeps the small systems (a dozen columns) well conditioned.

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
    // Flat upper triangle in the hot loop; copied into the matrix once at the end.
    let mut acc = vec![0.0; p * p];
    let mut xty = vec![0.0; p];
    let mut row = vec![0.0; p];
    let (mut yty, mut n) = (0.0, 0);
    for k in ranges.iter().flat_map(|r| r.clone()) {
        if keep.is_some_and(|m| !m[k]) {
            continue;
        }
        for (r, (c, sc)) in row.iter_mut().zip(cols.iter().zip(scale)) {
            *r = c[k] * sc;
        }
        let yk = y[k];
        for i in 0..p {
            let ri = row[i];
            xty[i] += ri * yk;
            let line = &mut acc[i * p..(i + 1) * p];
            for (a, rj) in line[i..].iter_mut().zip(&row[i..]) {
                *a += ri * rj;
            }
        }
        yty += yk * yk;
        n += 1;
    }
    let mut s = Sums::zeros(p);
    for i in 0..p {
        s.xty[i] = xty[i];
        for j in i..p {
            s.xtx[(i, j)] = acc[i * p + j];
            s.xtx[(j, i)] = acc[i * p + j];
        }
    }
    s.yty = yty;
    s.n = n;
    s
}

fn solve(s: &Sums) -> Option<DVector<f64>> {
    let p = s.xty.len();
    // A whisper of ridge keeps a column that is zero on a training set solvable.
    let trace = (0..p).map(|i| s.xtx[(i, i)]).sum::<f64>().max(1e-300);
    let mut a = s.xtx.clone();
    for i in 0..p {
        a[(i, i)] += 1e-12 * trace / p as f64;
    }
    a.cholesky().map(|c| c.solve(&s.xty))
}

fn sse(s: &Sums, beta: &DVector<f64>) -> f64 {
    // |y - X b|^2 = y'y - 2 b'X'y + b'X'X b
    (s.yty - 2.0 * beta.dot(&s.xty) + (&s.xtx * beta).dot(beta)).max(0.0)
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
    let edges: Vec<usize> = (0..=segments).map(|b| b * n / segments).collect();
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
    Ok(LinearFit {
        coef: beta.iter().zip(&scale).map(|(b, s)| b * s).collect(),
        rms,
        heldout_rms: (held_sse / used).sqrt(),
        heldout_block_ms: held,
    })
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

/// `y - sum coef_j col_j`.
pub fn residual(cols: &[&[f64]], coef: &[f64], y: &[f64]) -> Vec<f64> {
    (0..y.len()).map(|k| y[k] - cols.iter().zip(coef).map(|(c, b)| c[k] * b).sum::<f64>()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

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
