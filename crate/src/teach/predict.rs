//! A lesson's prediction: the question the class answers before the run, as choices
//! made from the lesson's own claim (its figure, its factor or bound, its slots'
//! names), and which choice the two runs bear out ([`outcome`]).
//!
//! The choices of a ratio claim split every possible outcome into four bins, the same
//! for each slot ("A, by 3x or more", "A, by less than 3x", "B, by less than 3x",
//! "B, by 3x or more"), so they do not give away which slot the claim favours; exactly
//! one of them is right for any pair of runs. A bound claim asks within or beyond.

use serde::Serialize;

use crate::sim::metrics::Metrics;
use crate::teach::lessons::{um, Claim, Figure, Lesson};

/// One answer the class can give.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Choice {
    /// Stable id (`a-far`, `a-near`, `b-near`, `b-far`, `within`, `beyond`).
    pub id: &'static str,
    /// What the class reads.
    pub text: String,
}

/// The question before the run and its choices.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Prediction {
    /// The question, naming the figure and the window.
    pub question: String,
    /// The choices, in the order shown.
    pub choices: Vec<Choice>,
}

fn figure_of(claim: &Claim) -> Figure {
    match *claim {
        Claim::ASmallerBy { figure, .. }
        | Claim::Comparable { figure, .. }
        | Claim::NoAdvantage { figure, .. }
        | Claim::AWithin { figure, .. } => figure,
    }
}

fn window_words(l: &Lesson) -> String {
    match l.window_s {
        Some([t0, t1]) => format!(" between t = {t0} s and {t1} s"),
        None => String::new(),
    }
}

/// The lesson's prediction question and choices.
pub fn prediction(l: &Lesson) -> Prediction {
    let [la, lb] = [l.slots[0].label, l.slots[1].label];
    let fig = figure_of(&l.claim).words();
    let window = window_words(l);
    match l.claim {
        Claim::ASmallerBy { factor, .. }
        | Claim::Comparable { factor, .. }
        | Claim::NoAdvantage { factor, .. } => Prediction {
            question: format!("Which slot has the smaller {fig}{window}, and by how much?"),
            choices: vec![
                Choice { id: "a-far", text: format!("A ({la}), by {factor}x or more") },
                Choice { id: "a-near", text: format!("A ({la}), by less than {factor}x") },
                Choice { id: "b-near", text: format!("B ({lb}), by less than {factor}x") },
                Choice { id: "b-far", text: format!("B ({lb}), by {factor}x or more") },
            ],
        },
        Claim::AWithin { bound_m, .. } => Prediction {
            question: format!("Does A ({la}) keep its {fig}{window} within {}?", um(bound_m)),
            choices: vec![
                Choice { id: "within", text: format!("Yes: within {}", um(bound_m)) },
                Choice { id: "beyond", text: format!("No: beyond {}", um(bound_m)) },
            ],
        },
    }
}

/// The choice the runs of A and B bear out (their figures over the lesson's window), or
/// `None` when a run lacks the figure.
pub fn outcome(l: &Lesson, a: &Metrics, b: &Metrics) -> Option<&'static str> {
    let fig = figure_of(&l.claim);
    let (fa, fb) = (fig.of(a)?, fig.of(b)?);
    match l.claim {
        Claim::ASmallerBy { factor, .. }
        | Claim::Comparable { factor, .. }
        | Claim::NoAdvantage { factor, .. } => {
            let ratio = if fa > 0.0 { fb / fa } else { f64::INFINITY };
            Some(if ratio >= factor {
                "a-far"
            } else if ratio >= 1.0 {
                "a-near"
            } else if ratio > 1.0 / factor {
                "b-near"
            } else {
                "b-far"
            })
        }
        Claim::AWithin { bound_m, .. } => {
            Some(if fa <= bound_m * (1.0 + 1e-9) { "within" } else { "beyond" })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::teach::lesson_list::LESSONS;

    fn with_max(e: f64) -> Metrics {
        Metrics {
            max_error_m: Some(e),
            rms_error_m: Some(e),
            steady_stop_error_m: Some(e),
            constant_velocity_error_m: Some(e),
            ..Metrics::default()
        }
    }

    #[test]
    fn every_outcome_is_one_of_the_choices_and_the_bins_split_the_ratios() {
        for l in LESSONS {
            let p = prediction(l);
            assert!(p.question.ends_with('?'), "{}", l.id);
            let ids: Vec<&str> = p.choices.iter().map(|c| c.id).collect();
            for ratio in [0.01, 0.2, 0.5, 0.99, 1.0, 1.2, 2.9, 3.0, 10.0, 1000.0] {
                let got = outcome(l, &with_max(1e-6), &with_max(ratio * 1e-6)).unwrap();
                assert!(ids.contains(&got), "{}: {got} not in {ids:?}", l.id);
            }
            assert_eq!(outcome(l, &Metrics::default(), &with_max(1e-6)), None, "{}", l.id);
        }
        let l = crate::teach::lesson_list::lesson("pid-vs-dcarc").unwrap(); // A at least 3x smaller
        let at = |r: f64| outcome(l, &with_max(1e-6), &with_max(r * 1e-6)).unwrap();
        assert_eq!(
            [at(9.0), at(3.0), at(2.0), at(1.0), at(0.5), at(1.0 / 3.0), at(0.1)],
            ["a-far", "a-far", "a-near", "a-near", "b-near", "b-far", "b-far"]
        );
        let p = prediction(l);
        assert!(p.choices[0].text.contains("DCARC") && p.choices[3].text.contains("PID"), "{p:?}");
        // A bound claim (no lesson makes one today): within or beyond, whatever B does.
        let within = Lesson {
            claim: Claim::AWithin { figure: Figure::MaxError, bound_m: 20e-6 },
            ..*crate::teach::lesson_list::lesson("real-stage").unwrap()
        };
        let p = prediction(&within);
        assert_eq!(p.choices.iter().map(|c| c.id).collect::<Vec<_>>(), ["within", "beyond"]);
        assert_eq!(outcome(&within, &with_max(19e-6), &with_max(1.0)), Some("within"));
        assert_eq!(outcome(&within, &with_max(21e-6), &with_max(1e-9)), Some("beyond"));
    }

    #[test]
    fn a_held_ratio_claim_is_its_own_bin() {
        // A claim that held is borne out by the bin the claim names: the page judges a
        // prediction by the same figures the verdict quotes.
        let l = crate::teach::lesson_list::lesson("pid-vs-dcarc").unwrap();
        let (a, b) = (with_max(2e-6), with_max(18e-6));
        assert!(l.evaluate(&a, &b).held);
        assert_eq!(outcome(l, &a, &b), Some("a-far"));
    }
}
