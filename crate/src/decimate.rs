//! Per-pixel min/max decimation, so a plot of a million samples stays sharp: every
//! bucket of the visible time range keeps its smallest and largest value (in time
//! order), so no peak is lost however far the plot is zoomed out.

/// Decimates `y(t)` over `[t0, t1]` into at most `2 * buckets` points `(t, y)`.
///
/// `t` must be non-decreasing. Samples outside the range are skipped, except one on
/// each side so a zoomed line runs to the plot's edges. When the range holds no more
/// than `2 * buckets` samples they are returned as they are.
pub fn min_max(t: &[f64], y: &[f64], t0: f64, t1: f64, buckets: usize) -> (Vec<f64>, Vec<f64>) {
    let n = t.len().min(y.len());
    let lo = t[..n].partition_point(|&x| x < t0).saturating_sub(1);
    let hi = (t[..n].partition_point(|&x| x <= t1) + 1).min(n);
    if hi <= lo {
        return (Vec::new(), Vec::new());
    }
    let buckets = buckets.max(1);
    if hi - lo <= 2 * buckets || t1 <= t0 {
        return (t[lo..hi].to_vec(), y[lo..hi].to_vec());
    }
    let mut xs = Vec::with_capacity(2 * buckets + 2);
    let mut ys = Vec::with_capacity(2 * buckets + 2);
    let width = (t1 - t0) / buckets as f64;
    let mut k = lo;
    while k < hi {
        let b = ((t[k] - t0) / width).floor();
        let end_t = t0 + (b + 1.0) * width;
        let (mut kmin, mut kmax) = (k, k);
        let mut j = k;
        while j < hi && (t[j] < end_t || j == k) {
            if y[j] < y[kmin] {
                kmin = j;
            }
            if y[j] > y[kmax] {
                kmax = j;
            }
            j += 1;
        }
        let (a, c) = if kmin <= kmax { (kmin, kmax) } else { (kmax, kmin) };
        xs.push(t[a]);
        ys.push(y[a]);
        if c != a {
            xs.push(t[c]);
            ys.push(y[c]);
        }
        k = j;
    }
    (xs, ys)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_extremes_and_bounds_the_count() {
        let n = 100_000;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * 1e-4).collect();
        let mut y: Vec<f64> = t.iter().map(|x| (x * 7.0).sin()).collect();
        y[54_321] = 5.0;
        y[12_345] = -4.0;
        let (xs, ys) = min_max(&t, &y, 0.0, t[n - 1], 500);
        assert!(xs.len() <= 1002, "{} points", xs.len());
        assert!(ys.contains(&5.0) && ys.contains(&-4.0), "spikes survive");
        assert!(xs.windows(2).all(|w| w[0] <= w[1]), "time order");
    }

    #[test]
    fn short_ranges_pass_through() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let y = [1.0, 2.0, 3.0, 4.0];
        let (xs, ys) = min_max(&t, &y, 1.0, 2.0, 100);
        assert_eq!(xs, vec![0.0, 1.0, 2.0, 3.0]);
        assert_eq!(ys.len(), 4);
        assert!(min_max(&[], &[], 0.0, 1.0, 10).0.is_empty());
    }
}
