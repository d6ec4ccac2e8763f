//! The record's own defects, found before anything is fitted: what a logger, an encoder
//! or an editor did to the record, not what the stage did. A defect is never physics:
//! a position that jumps by millimetres in one sample (an encoder re-zeroed, two logs
//! joined), a single-sample spike, an encoder that froze while the carriage moved on, an
//! input clipped at a level, an input that stopped updating.
//!
//! [`inspect`] reads the raw samples and returns each [`Defect`] with its kind, times
//! and size, and the raw sample ranges it spoils. The signals ([`super::signals`])
//! leave those ranges out of every fit, with the filter's reach around them (a
//! filtered derivative spreads a jump over its start-up), so no fitted value and no
//! verdict is drawn from a marked stretch; what was left out is said
//! ([`Quality::excluded_fraction`]).
//!
//! # How each is told from motion
//!
//! Smooth motion is predicted one sample ahead by its last two samples; the error of
//! that prediction is the second difference of position, `a dt^2` plus the encoder's
//! quantum and noise. A break is an error above [`Thresholds::break_m`]: ten times the
//! record's own 99.9th percentile of that error, at least ten quanta and at least the
//! travel of [`MIN_BREAK_ACCEL_MPS2`] over one sample. The 0.1 % of samples that set
//! the percentile cannot hide a defect of a few samples (each spike or jump spoils two
//! or three second differences: more than one defect in about 3000 samples does hide);
//! a genuine acceleration ten times larger than any other in the record, reached and
//! left within one sample, is not motion a stage makes.
//!
//! - **Spike**: after the break, position returns to the prediction within
//!   [`MAX_SPIKE_SAMPLES`] samples.
//! - **Frozen**: position holds exactly still for at least [`MIN_FROZEN_S`] right after
//!   moving faster than [`FROZEN_SPEED_MPS`], and leaves as fast or by a break: the
//!   encoder stopped while the carriage moved on (a stage that fast slows down over
//!   many samples before it stops), and then caught up.
//! - **Re-zero**: a break that does not return while the motion runs on (the sample
//!   after the break is predicted again by the line through the two before it, shifted
//!   by the jump): the carriage did not jump, its count did (an encoder re-zeroed, or
//!   counts lost). The jump is undone for the fits ([`Quality::repaired_position`]),
//!   so position-dependent forces keep one coordinate.
//! - **Join**: a break that does not return and after which the motion does not run
//!   on either: two logs joined. Each part keeps the coordinate it was logged in.
//! - **Clipped**: the input sits exactly at its largest (or smallest) value in at least
//!   [`MIN_CLIPPED_FRACTION`] of the samples, in several stretches, while the carriage
//!   moves: a limit of the amplifier or of the logger's range. (A staircase at rest
//!   holds its top level too, but does not move.)
//! - **Input held**: in a record whose input changes at almost every sample (closed
//!   loop), the input repeats one value exactly for at least [`MIN_HELD_S`] while the
//!   carriage moves: the logger stopped updating it.

use std::ops::Range;

use serde::Serialize;

use crate::error::num;
use crate::identify::data::signals::REST_SPEED_MPS;

/// Longest spike, in samples: a break that returns to the motion within this many
/// samples is a spike; one that does not is a jump.
pub const MAX_SPIKE_SAMPLES: usize = 3;

/// Shortest stretch of exactly constant position before a break that makes it a frozen
/// encoder \[s\] (and at least 5 samples).
pub const MIN_FROZEN_S: f64 = 2e-3;

/// Least acceleration whose travel over one sample counts as a break [m/s^2].
pub const MIN_BREAK_ACCEL_MPS2: f64 = 50.0;

/// Least fraction of the samples at the input's extreme value that makes it clipped.
pub const MIN_CLIPPED_FRACTION: f64 = 0.005;

/// Shortest stretch of an exactly repeated input that makes it held \[s\] (and at least
/// 20 samples).
pub const MIN_HELD_S: f64 = 4e-3;

/// Most of a record the defects may spoil: beyond it the fit is refused (the rest is
/// what the defects left, not a sample of the motion).
pub const MAX_EXCLUDED_FRACTION: f64 = 0.5;

/// What kind of defect of the record.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DefectKind {
    /// Position jumps and stays while the motion runs on: an encoder re-zeroed (or
    /// counts lost); undone for the fits.
    Rezero,
    /// Position and velocity jump at once: two logs joined.
    Join,
    /// Position leaves the motion for a few samples and comes back.
    Spike,
    /// Position held still while the carriage moved, then caught up.
    Frozen,
    /// The input sits at a limit.
    Clipped,
    /// The input repeats one value while everything else moves.
    InputHeld,
}

impl DefectKind {
    /// The defect's name in words.
    pub fn title(self) -> &'static str {
        match self {
            DefectKind::Rezero => "position re-zero",
            DefectKind::Join => "join of two logs",
            DefectKind::Spike => "position spike",
            DefectKind::Frozen => "frozen encoder",
            DefectKind::Clipped => "clipped input",
            DefectKind::InputHeld => "input not updating",
        }
    }
}

/// One defect of the record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Defect {
    /// What it is.
    pub kind: DefectKind,
    /// Where it starts \[s\] (the record's time).
    pub start_s: f64,
    /// Where it ends \[s\].
    pub end_s: f64,
    /// Its size: the jump or the spike's height, the catch-up of a frozen encoder \[m\];
    /// the clipping level or the held value (the input's unit).
    pub size: f64,
    /// How many samples it spoils.
    pub samples: usize,
    /// In how many separate stretches (a clipped input: each time it reached the limit).
    pub stretches: usize,
    /// The raw samples it spoils, a range per stretch.
    #[serde(skip)]
    pub ranges: Vec<Range<usize>>,
}

impl Defect {
    /// The defect in words, with its times and size (`force` is the input's unit symbol).
    pub fn text(&self, force: &str) -> String {
        let mm = |m: f64| format!("{:.3} mm", m * 1e3);
        let when = if self.end_s - self.start_s > 0.0 {
            format!("from t = {:.4} s to {:.4} s", self.start_s, self.end_s)
        } else {
            format!("at t = {:.4} s", self.start_s)
        };
        match self.kind {
            DefectKind::Rezero => format!(
                "position re-zero {when}: x jumps by {} in one sample while the motion runs on (an encoder \
                 re-zeroed, or counts lost); the jump is undone for the fits",
                mm(self.size)
            ),
            DefectKind::Join => format!(
                "join of two logs {when}: x jumps by {} and the motion with it (two records joined, or samples \
                 the logger dropped while its time base ran on); each part keeps its own coordinate",
                mm(self.size)
            ),
            DefectKind::Spike => format!(
                "position spike {when}: x leaves the motion by {} for {} sample{} and comes back (a read error)",
                mm(self.size),
                self.samples,
                if self.samples == 1 { "" } else { "s" }
            ),
            DefectKind::Frozen => format!(
                "frozen encoder {when} ({:.1} ms): x held still while the carriage moved, then caught up by {}",
                (self.end_s - self.start_s) * 1e3,
                mm(self.size)
            ),
            DefectKind::Clipped => format!(
                "clipped input: u sits at {} {force} in {} samples ({} stretches, from t = {:.4} s to {:.4} s) \
                 while the carriage moves (an amplifier or logger limit)",
                num(self.size),
                self.samples,
                self.stretches,
                self.start_s,
                self.end_s
            ),
            DefectKind::InputHeld => format!(
                "input not updating {when}: u repeats {} {force} for {} samples while the carriage moves",
                num(self.size),
                self.samples
            ),
        }
    }
}

/// The thresholds [`inspect`] used on a record.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Thresholds {
    /// Least one-sample prediction error of position that is a break \[m\].
    pub break_m: f64,
}

/// The defects of a record and what they spoil.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Quality {
    /// Every defect found, in time order within each kind.
    pub defects: Vec<Defect>,
    /// The thresholds used.
    pub thresholds: Thresholds,
    /// Fraction of the fitted samples left out because of the defects (the marked
    /// samples and the filter's reach around them), set by the signals.
    pub excluded_fraction: f64,
    /// Raw samples in the record.
    pub samples: usize,
    /// Each defect, and what was left out, in words ([`Quality::lines`] in the
    /// measurement's unit), for the page.
    pub words: Vec<String>,
}

impl Quality {
    /// The raw sample ranges the defects spoil, sorted and merged.
    pub fn bad_ranges(&self) -> Vec<Range<usize>> {
        let mut r: Vec<Range<usize>> = self.defects.iter().flat_map(|d| d.ranges.iter().cloned()).collect();
        r.sort_by_key(|x| x.start);
        merge(r)
    }

    /// The raw position with every re-zero undone (each later sample moved back by its
    /// jump); `None` when there is none to undo.
    pub fn repaired_position(&self, x_m: &[f64]) -> Option<Vec<f64>> {
        let rezeros: Vec<&Defect> = self.defects.iter().filter(|d| d.kind == DefectKind::Rezero).collect();
        if rezeros.is_empty() {
            return None;
        }
        let mut x = x_m.to_vec();
        for d in rezeros {
            let from = d.ranges.first().map_or(x.len(), |r| r.end - 1);
            x[from.min(x_m.len())..].iter_mut().for_each(|v| *v -= d.size);
        }
        Some(x)
    }

    /// True when no defect was found.
    pub fn is_clean(&self) -> bool {
        self.defects.is_empty()
    }

    /// The defects in words, a line each, with what was left out.
    pub fn lines(&self, force: &str) -> Vec<String> {
        if self.defects.is_empty() {
            return Vec::new();
        }
        let mut out = Vec::new();
        for kind in [
            DefectKind::Rezero,
            DefectKind::Join,
            DefectKind::Spike,
            DefectKind::Frozen,
            DefectKind::Clipped,
            DefectKind::InputHeld,
        ] {
            let of: Vec<&Defect> = self.defects.iter().filter(|d| d.kind == kind).collect();
            if of.len() > 3 {
                // Many of one kind: counted, the largest and the first times.
                let largest = of.iter().map(|d| d.size.abs()).fold(0.0, f64::max);
                let times: Vec<String> = of.iter().take(5).map(|d| format!("{:.4}", d.start_s)).collect();
                // Position defects are sized in millimetres, input ones in the input's unit.
                let size = match kind {
                    DefectKind::Clipped | DefectKind::InputHeld => format!("{} {force}", num(largest)),
                    _ => format!("{:.3} mm", largest * 1e3),
                };
                out.push(format!(
                    "{} {}s, the largest {size}, at t = {}{} s",
                    of.len(),
                    kind.title(),
                    times.join(", "),
                    if of.len() > 5 { ", ..." } else { "" }
                ));
            } else {
                out.extend(of.iter().map(|d| d.text(force)));
            }
        }
        out.push(format!(
            "left out of every fit: {:.1} % of the samples (the defects and the filter's reach around them)",
            100.0 * self.excluded_fraction
        ));
        out
    }
}

/// Overlapping or touching ranges merged.
fn merge(sorted: Vec<Range<usize>>) -> Vec<Range<usize>> {
    let mut out: Vec<Range<usize>> = Vec::with_capacity(sorted.len());
    for r in sorted {
        match out.last_mut() {
            Some(last) if r.start <= last.end => last.end = last.end.max(r.end),
            _ => out.push(r),
        }
    }
    out
}

/// The `p` quantile (0..1) of `v`'s absolute values.
fn abs_quantile(v: &[f64], p: f64) -> f64 {
    let mut a: Vec<f64> = v.iter().map(|x| x.abs()).filter(|x| x.is_finite()).collect();
    if a.is_empty() {
        return 0.0;
    }
    let k = ((a.len() - 1) as f64 * p).round() as usize;
    let (_, q, _) = a.select_nth_unstable_by(k, f64::total_cmp);
    *q
}

/// Maximal runs of `true` in `mask`.
fn runs(mask: &[bool]) -> Vec<Range<usize>> {
    let mut out = Vec::new();
    let mut start = None;
    for (k, &m) in mask.iter().chain(std::iter::once(&false)).enumerate() {
        match (m, start) {
            (true, None) => start = Some(k),
            (false, Some(s)) => {
                out.push(s..k);
                start = None;
            }
            _ => {}
        }
    }
    out
}

/// The defects of a raw record (`t_s`, `u_v`, `x_m` of equal length, uniformly
/// sampled): see the [module](self).
pub fn inspect(t_s: &[f64], u_v: &[f64], x_m: &[f64], quantum_m: Option<f64>) -> Quality {
    let n = t_s.len().min(u_v.len()).min(x_m.len());
    let dt = if n > 1 { (t_s[n - 1] - t_s[0]) / (n - 1) as f64 } else { 0.0 };
    let mut defects = Vec::new();
    let break_m = if n >= 8 && dt > 0.0 {
        let d2: Vec<f64> = (1..n - 1).map(|k| x_m[k + 1] - 2.0 * x_m[k] + x_m[k - 1]).collect();
        (10.0 * abs_quantile(&d2, 0.999))
            .max(10.0 * quantum_m.unwrap_or(0.0))
            .max(MIN_BREAK_ACCEL_MPS2 * dt * dt)
    } else {
        f64::INFINITY
    };
    if break_m.is_finite() && break_m > 0.0 {
        position_breaks(t_s, x_m, n, dt, break_m, &mut defects);
        input_defects(t_s, u_v, x_m, n, dt, &mut defects);
    }
    Quality {
        defects,
        thresholds: Thresholds { break_m },
        excluded_fraction: 0.0,
        samples: n,
        words: Vec::new(),
    }
}

/// Frozen stretches, then spikes and jumps of position.
fn position_breaks(t: &[f64], x_m: &[f64], n: usize, dt: f64, break_m: f64, out: &mut Vec<Defect>) {
    let frozen = frozen_stretches(x_m, n, dt, break_m);
    for r in &frozen {
        let (j, e) = (r.start, r.end);
        out.push(Defect {
            kind: DefectKind::Frozen,
            start_s: t[j],
            end_s: t[e.min(n - 1)],
            size: if e < n { x_m[e] - x_m[e - 1] } else { 0.0 },
            samples: e - j,
            stretches: 1,
            ranges: std::iter::once(j.saturating_sub(1)..(e + 1).min(n)).collect(),
        });
    }
    let in_frozen = |k: usize| frozen.iter().any(|r| k + 1 >= r.start && k <= r.end + 1);
    // A copy with each spike replaced by the line it left, so the samples after it are
    // predicted from the motion, not from the spike.
    let mut x = x_m[..n].to_vec();
    let mut k = 2;
    while k < n {
        let slope = x[k - 1] - x[k - 2];
        let err = x[k] - (x[k - 1] + slope);
        if err.abs() <= break_m || in_frozen(k) {
            k += 1;
            continue;
        }
        // A spike: back on the line through the two samples before it within a few samples.
        let back = (1..=MAX_SPIKE_SAMPLES)
            .find(|&l| k + l < n && (x[k + l] - (x[k - 1] + (l + 1) as f64 * slope)).abs() <= break_m);
        if let Some(l) = back {
            let x0 = x[k - 1];
            let line = |j: usize| x0 + (j + 1 - k) as f64 * slope;
            let size =
                (k..k + l).map(|j| x[j] - line(j)).fold(0.0f64, |a, e| if e.abs() > a.abs() { e } else { a });
            for (j, v) in x.iter_mut().enumerate().skip(k).take(l) {
                *v = line(j);
            }
            out.push(Defect {
                kind: DefectKind::Spike,
                start_s: t[k],
                end_s: t[k + l - 1],
                size,
                samples: l,
                stretches: 1,
                ranges: std::iter::once(k..k + l).collect(),
            });
            k += l + 1;
            continue;
        }
        // The motion runs on when the sample after the break is on the line again, shifted.
        let runs_on = k + 1 < n && (x[k + 1] - (x[k - 1] + 2.0 * slope) - err).abs() <= break_m;
        out.push(Defect {
            kind: if runs_on { DefectKind::Rezero } else { DefectKind::Join },
            start_s: t[k - 1],
            end_s: t[k],
            size: err,
            samples: 2,
            stretches: 1,
            ranges: std::iter::once(k - 1..k + 1).collect(),
        });
        k += 2;
    }
}

/// Least speed before a stretch of exactly still position that makes it a frozen
/// encoder [m/s]: a stage moving this fast slows down over many samples before it stops.
pub const FROZEN_SPEED_MPS: f64 = 0.01;

/// Stretches where position holds exactly still for at least [`MIN_FROZEN_S`] right
/// after moving faster than [`FROZEN_SPEED_MPS`] (over the ten samples before, each of
/// them a new position), and
/// leaves either as fast or by a break (the encoder catching up).
fn frozen_stretches(x: &[f64], n: usize, dt: f64, break_m: f64) -> Vec<Range<usize>> {
    let min_frozen = ((MIN_FROZEN_S / dt).ceil() as usize).max(5);
    let fast = |a: usize, b: usize| ((x[b] - x[a]) / ((b - a) as f64 * dt)).abs() > FROZEN_SPEED_MPS;
    let mut out = Vec::new();
    let mut j = 11;
    while j < n {
        if x[j] != x[j - 1] {
            j += 1;
            continue;
        }
        // x[j - 1] ..= x[e - 1] all equal.
        let start = j - 1;
        let mut e = j;
        while e < n && x[e] == x[start] {
            e += 1;
        }
        let leaves = e == n || (x[e] - x[e - 1]).abs() > break_m || (e + 10 < n && fast(e - 1, e + 10));
        // Moving before: fast, and changing at every one of the ten samples (a coarse
        // quantum holds still between its steps while moving).
        let moving = start >= 10 && fast(start - 10, start) && (start - 9..=start).all(|i| x[i] != x[i - 1]);
        if e - start >= min_frozen && moving && leaves {
            out.push(start..e);
        }
        j = e + 1;
    }
    out
}

/// A clipped input and an input that stopped updating.
fn input_defects(t: &[f64], u: &[f64], x: &[f64], n: usize, dt: f64, out: &mut Vec<Defect>) {
    let speed = |r: &Range<usize>| {
        let (a, b) = (r.start.saturating_sub(1), (r.end).min(n - 1));
        if b > a {
            (x[b] - x[a]).abs() / ((b - a) as f64 * dt)
        } else {
            0.0
        }
    };
    let (lo, hi) = u[..n].iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        return;
    }
    let mut clipped = vec![false; n];
    for level in [hi, lo] {
        let at: Vec<bool> = u[..n].iter().map(|&v| v == level).collect();
        let stretches: Vec<Range<usize>> = runs(&at).into_iter().filter(|r| r.len() >= 2).collect();
        let samples: usize = stretches.iter().map(|r| r.len()).sum();
        let moving: usize = stretches.iter().filter(|r| speed(r) > REST_SPEED_MPS).map(|r| r.len()).sum();
        if stretches.len() >= 2
            && samples as f64 >= MIN_CLIPPED_FRACTION * n as f64
            && samples >= 20
            && 2 * moving >= samples
        {
            for r in &stretches {
                clipped[r.clone()].iter_mut().for_each(|c| *c = true);
            }
            let (first, last) = (stretches[0].start, stretches[stretches.len() - 1].end - 1);
            out.push(Defect {
                kind: DefectKind::Clipped,
                start_s: t[first],
                end_s: t[last],
                size: level,
                samples,
                stretches: stretches.len(),
                ranges: stretches,
            });
        }
    }
    // Held input: only in a record whose input changes at almost every sample.
    let repeats = (1..n).filter(|&k| u[k] == u[k - 1]).count();
    if repeats as f64 > 0.05 * n as f64 {
        return;
    }
    let min_held = ((MIN_HELD_S / dt).ceil() as usize).max(20);
    let same: Vec<bool> = (0..n).map(|k| k > 0 && u[k] == u[k - 1] && !clipped[k]).collect();
    for r in runs(&same) {
        let r = r.start - 1..r.end;
        if r.len() >= min_held && speed(&r) > REST_SPEED_MPS {
            out.push(Defect {
                kind: DefectKind::InputHeld,
                start_s: t[r.start],
                end_s: t[r.end - 1],
                size: u[r.start],
                samples: r.len(),
                stretches: 1,
                ranges: vec![r],
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A smooth sine record at 5 kHz: `n` samples, 40 mm amplitude at 1 Hz, a 0.1 um quantum.
    fn record_of(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let dt = 2e-4;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let x = t.iter().map(|t| (0.04 * (std::f64::consts::TAU * t).sin() / 1e-7).round() * 1e-7).collect();
        let u =
            t.iter().map(|t| 0.3 * (std::f64::consts::TAU * t).cos() + 0.01 * (977.0 * t).sin()).collect();
        (t, u, x)
    }

    /// [`record_of`] 10 000 samples (2 s).
    fn record() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        record_of(10_000)
    }

    #[test]
    fn a_clean_record_has_no_defect() {
        let (t, u, x) = record();
        assert!(inspect(&t, &u, &x, Some(1e-7)).is_clean());
    }

    #[test]
    fn a_jump_a_spike_and_a_freeze_are_told_apart_with_their_times_and_sizes() {
        let (t, u, mut x) = record();
        x[3000..].iter_mut().for_each(|v| *v += 2e-3); // re-zero at 0.6 s
        x[5000] -= 1e-3; // spike at 1.0 s
        let x0 = x[7300]; // frozen 40 ms from 1.46 s (moving at about 0.25 m/s)
        x[7300..7500].iter_mut().for_each(|v| *v = x0);
        let q = inspect(&t, &u, &x, Some(1e-7));
        let kinds: Vec<DefectKind> = q.defects.iter().map(|d| d.kind).collect();
        assert_eq!(kinds, [DefectKind::Frozen, DefectKind::Rezero, DefectKind::Spike], "{:?}", q.defects);
        let (frozen, jump, spike) = (&q.defects[0], &q.defects[1], &q.defects[2]);
        assert!((jump.end_s - 0.6).abs() < 1e-9 && (jump.size - 2e-3).abs() < 1e-5, "{jump:?}");
        assert!((spike.start_s - 1.0).abs() < 1e-9 && (spike.size + 1e-3).abs() < 1e-5, "{spike:?}");
        assert!((frozen.start_s - 1.46).abs() < 1e-9 && (frozen.end_s - 1.5).abs() < 1e-9, "{frozen:?}");
        assert_eq!(q.bad_ranges().len(), 3);
        // The re-zero undone: the repaired record is the original to rounding, but at
        // the spike and the freeze.
        let fixed = q.repaired_position(&x).expect("a re-zero to undo");
        let (_, _, x_orig) = record();
        assert!((0..10_000)
            .filter(|k| *k != 5000 && !(7300..7500).contains(k))
            .all(|k| (fixed[k] - x_orig[k]).abs() < 1e-9));
    }

    #[test]
    fn many_defects_of_one_kind_are_counted_in_one_line() {
        // 50 000 samples (10 s), so five spikes stay within the 0.1 % that set the threshold.
        let (t, u, mut x) = record_of(50_000);
        for k in [1000, 2000, 3000, 4000, 6000] {
            x[k] += 1e-3;
        }
        let q = inspect(&t, &u, &x, Some(1e-7));
        assert_eq!(q.defects.len(), 5, "{:?}", q.defects);
        let lines = q.lines("V");
        assert_eq!(
            lines[0],
            "5 position spikes, the largest 1.000 mm, at t = 0.2000, 0.4000, 0.6000, 0.8000, 1.2000 s"
        );
        assert!(lines[1].starts_with("left out of every fit:"), "{lines:?}");
    }

    #[test]
    fn a_staircase_at_rest_is_not_a_clipped_input() {
        // Input levels held exactly, twice at the top, with the carriage at rest.
        let dt = 2e-4;
        let t: Vec<f64> = (0..10_000).map(|k| k as f64 * dt).collect();
        let u: Vec<f64> = (0..10_000).map(|k| [0.0, 0.1, 0.2, 0.1, 0.2][k / 2000]).collect();
        let x: Vec<f64> = u.iter().map(|u| u * 1e-5).collect();
        assert!(inspect(&t, &u, &x, None).is_clean());
    }

    #[test]
    fn a_coarse_quantum_holding_between_steps_is_not_a_frozen_encoder() {
        let (t, u, x) = record();
        let coarse: Vec<f64> = x.iter().map(|v| (v / 1e-3).round() * 1e-3).collect();
        let q = inspect(&t, &u, &coarse, Some(1e-3));
        assert!(!q.defects.iter().any(|d| d.kind == DefectKind::Frozen), "{:?}", q.defects);
    }
}
