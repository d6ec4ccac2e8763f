//! The summary across every lesson: each lesson's two runs and its counterfactual (the
//! same runs with its mechanism removed), who wins where and by how much, computed from
//! the runs ([`summary`]), as rows, as sentences ([`Summary::lines`]) and as CSV
//! ([`Summary::csv`]; `arclab lesson --summary --csv`, and the page's download).
//!
//! A slot "wins" a lesson when its figure is at least [`EVEN_WITHIN`] times smaller than
//! the other's; closer than that the lesson is even.

use serde::Serialize;

use crate::error::Result;
use crate::sim::metrics::Metrics;
use crate::teach::lesson_list::LESSONS;
use crate::teach::lessons::{run, run_counterfactual, CounterfactualVerdict, Lesson, Verdict};

/// Two figures closer than this ratio (either way) are even: no slot wins.
pub const EVEN_WITHIN: f64 = 1.25;

/// One lesson's line of the summary (lengths in metres).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// The lesson's id.
    pub id: &'static str,
    /// Its title.
    pub title: &'static str,
    /// The figure its claim is about, in words.
    pub figure: &'static str,
    /// Slot A's label.
    pub a: &'static str,
    /// Slot B's label.
    pub b: &'static str,
    /// A's figure \[m\].
    pub a_m: Option<f64>,
    /// B's figure \[m\].
    pub b_m: Option<f64>,
    /// B / A.
    pub ratio: Option<f64>,
    /// The label of the slot with the smaller figure, by at least [`EVEN_WITHIN`]
    /// (`None`: even, or a figure missing).
    pub winner: Option<&'static str>,
    /// How many times smaller the winner's figure is (at least 1).
    pub advantage: Option<f64>,
    /// Whether the lesson's claim held.
    pub held: bool,
    /// The claim.
    pub claim: String,
    /// The prediction choice the runs bear out ([`crate::teach::predict::outcome`]; `None`:
    /// a run lacks the figure).
    pub outcome: Option<&'static str>,
    /// What the counterfactual removes ("without the mass step").
    pub without: &'static str,
    /// The counterfactual's slot labels.
    pub without_labels: [&'static str; 2],
    /// A's figure without the mechanism \[m\].
    pub a_without_m: Option<f64>,
    /// B's figure without the mechanism \[m\].
    pub b_without_m: Option<f64>,
    /// B / A without the mechanism.
    pub ratio_without: Option<f64>,
    /// Whether the gap closed (or opened) as the lesson says.
    pub counterfactual_held: bool,
    /// The counterfactual's sentence.
    pub counterfactual: String,
}

/// Where one slot label wins.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tally {
    /// The slot's label ("DCARC", "PID").
    pub label: &'static str,
    /// The lessons it wins, by id.
    pub lessons: Vec<&'static str>,
    /// Its smallest and largest advantage over those lessons.
    pub advantage_range: [f64; 2],
}

/// The summary of every lesson.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// One row per lesson, in teaching order.
    pub rows: Vec<Row>,
    /// Who wins where, in the order of their first win.
    pub tallies: Vec<Tally>,
    /// The lessons no slot wins (within [`EVEN_WITHIN`]).
    pub even: Vec<&'static str>,
}

/// One lesson's row from its verdicts and figures (with and without its mechanism).
pub fn row(
    l: &Lesson,
    (v, [a, b]): &(Verdict, [Metrics; 2]),
    (cv, [ca, cb]): &(CounterfactualVerdict, [Metrics; 2]),
) -> Row {
    let fig = l.figure();
    let [la, lb] = [l.slots[0].label, l.slots[1].label];
    let (a_m, b_m) = (fig.of(a), fig.of(b));
    let ratio = match (a_m, b_m) {
        (Some(fa), Some(fb)) if fa > 0.0 => Some(fb / fa),
        (Some(_), Some(_)) => Some(f64::INFINITY),
        _ => None,
    };
    let (winner, advantage) = match ratio {
        Some(r) if r >= EVEN_WITHIN => (Some(la), Some(r)),
        Some(r) if r > 0.0 && 1.0 / r >= EVEN_WITHIN => (Some(lb), Some(1.0 / r)),
        Some(r) if r > 0.0 => (None, Some(r.max(1.0 / r))),
        _ => (None, None),
    };
    Row {
        id: l.id,
        title: l.title,
        figure: fig.words(),
        a: la,
        b: lb,
        a_m,
        b_m,
        ratio,
        winner,
        advantage,
        held: v.held,
        claim: v.claim.clone(),
        outcome: crate::teach::predict::outcome(l, a, b),
        without: l.counterfactual.change,
        without_labels: l.counterfactual_labels(),
        a_without_m: fig.of(ca),
        b_without_m: fig.of(cb),
        ratio_without: cv.ratio,
        counterfactual_held: cv.held,
        counterfactual: cv.text.clone(),
    }
}

/// The summary of the given rows: who wins where.
pub fn from_rows(rows: Vec<Row>) -> Summary {
    let mut tallies: Vec<Tally> = Vec::new();
    let mut even = Vec::new();
    for r in &rows {
        match (r.winner, r.advantage) {
            (Some(w), Some(adv)) => match tallies.iter_mut().find(|t| t.label == w) {
                Some(t) => {
                    t.lessons.push(r.id);
                    t.advantage_range = [t.advantage_range[0].min(adv), t.advantage_range[1].max(adv)];
                }
                None => tallies.push(Tally { label: w, lessons: vec![r.id], advantage_range: [adv, adv] }),
            },
            _ => even.push(r.id),
        }
    }
    Summary { rows, tallies, even }
}

/// Runs every lesson and its counterfactual and sums them up.
///
/// # Errors
/// When a lesson's configuration is invalid or a run diverges.
pub fn summary() -> Result<Summary> {
    let mut rows = Vec::with_capacity(LESSONS.len());
    for l in LESSONS {
        rows.push(row(l, &run(l)?, &run_counterfactual(l)?));
    }
    Ok(from_rows(rows))
}

fn times(x: f64) -> String {
    if x >= 10.0 {
        format!("{x:.1}x")
    } else {
        format!("{x:.2}x")
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn num(x: Option<f64>, scale: f64) -> String {
    match x {
        Some(v) if v.is_finite() => format!("{:.6}", v * scale),
        Some(_) => "inf".to_string(),
        None => String::new(),
    }
}

/// The CSV header of [`Summary::csv`].
pub const CSV_HEADER: &str = "id,title,figure,a,b,a_um,b_um,ratio_b_over_a,winner,advantage,claim_held,without,a_without_um,b_without_um,ratio_without,counterfactual_held";

impl Summary {
    /// The summary in sentences: who wins which lessons and by how much, which are even,
    /// and whether every claim and counterfactual held.
    pub fn lines(&self) -> Vec<String> {
        let mut out = Vec::new();
        for t in &self.tallies {
            let [lo, hi] = t.advantage_range;
            let by = if (hi - lo).abs() < 1e-9 * hi.max(1.0) {
                format!("by {}", times(lo))
            } else {
                format!("by {} to {}", times(lo), times(hi))
            };
            out.push(format!(
                "{} wins {} of {} lessons, {by}: {}.",
                t.label,
                t.lessons.len(),
                self.rows.len(),
                t.lessons.join(", ")
            ));
        }
        if !self.even.is_empty() {
            out.push(format!("Even (within {EVEN_WITHIN}x): {}.", self.even.join(", ")));
        }
        let held = self.rows.iter().filter(|r| r.held).count();
        let cf = self.rows.iter().filter(|r| r.counterfactual_held).count();
        out.push(format!(
            "{held} of {} claims held; in {cf} of {} the gap closed (or opened) as the lesson says when its mechanism was removed.",
            self.rows.len(),
            self.rows.len()
        ));
        out
    }

    /// The summary as CSV, one row per lesson ([`CSV_HEADER`]; lengths in µm).
    pub fn csv(&self) -> String {
        let mut out = String::from(CSV_HEADER);
        out.push('\n');
        for r in &self.rows {
            let fields = [
                csv_field(r.id),
                csv_field(r.title),
                csv_field(r.figure),
                csv_field(r.a),
                csv_field(r.b),
                num(r.a_m, 1e6),
                num(r.b_m, 1e6),
                num(r.ratio, 1.0),
                csv_field(r.winner.unwrap_or("even")),
                num(r.advantage, 1.0),
                r.held.to_string(),
                csv_field(r.without),
                num(r.a_without_m, 1e6),
                num(r.b_without_m, 1e6),
                num(r.ratio_without, 1.0),
                r.counterfactual_held.to_string(),
            ];
            out.push_str(&fields.join(","));
            out.push('\n');
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fake(id: &'static str, winner: Option<&'static str>, advantage: f64) -> Row {
        Row {
            id,
            title: "t, with a comma",
            figure: "RMS error",
            a: "A",
            b: "B",
            a_m: Some(1e-6),
            b_m: Some(advantage * 1e-6),
            ratio: Some(advantage),
            winner,
            advantage: Some(advantage),
            held: true,
            claim: String::new(),
            outcome: None,
            without: "without \"it\"",
            without_labels: ["A", "B"],
            a_without_m: Some(1e-6),
            b_without_m: Some(1e-6),
            ratio_without: Some(1.0),
            counterfactual_held: true,
            counterfactual: String::new(),
        }
    }

    #[test]
    fn tallies_count_wins_and_ranges_and_the_csv_quotes_its_fields() {
        let s = from_rows(vec![
            fake("x", Some("DCARC"), 9.0),
            fake("y", Some("PID"), 1.5),
            fake("z", Some("DCARC"), 3.0),
            fake("w", None, 1.0),
        ]);
        assert_eq!(s.tallies.len(), 2);
        assert_eq!(s.tallies[0].lessons, ["x", "z"]);
        assert_eq!(s.tallies[0].advantage_range, [3.0, 9.0]);
        assert_eq!(s.even, ["w"]);
        let lines = s.lines();
        assert_eq!(lines[0], "DCARC wins 2 of 4 lessons, by 3.00x to 9.00x: x, z.");
        assert_eq!(lines[1], "PID wins 1 of 4 lessons, by 1.50x: y.");
        assert!(lines[2].starts_with("Even (within 1.25x): w."), "{lines:?}");
        let csv = s.csv();
        let mut it = csv.lines();
        assert_eq!(it.next(), Some(CSV_HEADER));
        let first = it.next().unwrap_or_default();
        assert!(
            first.starts_with("x,\"t, with a comma\",RMS error,A,B,1.000000,9.000000,9.000000,DCARC,"),
            "{first}"
        );
        assert!(first.contains(",\"without \"\"it\"\"\","), "{first}");
        assert_eq!(csv.lines().count(), 5);
    }
}
