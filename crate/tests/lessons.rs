//! Every lesson's claim holds on its runs, so the text a lecturer shows can never drift
//! from the physics: if a change to the plant or a controller breaks a claim, this
//! fails. Also: both slots of a lesson share rig, sensor and trajectory (as the page
//! requires), and a claim that does not hold says "failed".
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::metrics::Metrics;
use arclab::teach::lessons::{lesson, run, Claim, LESSONS};

#[test]
fn every_lessons_claim_holds() {
    for l in LESSONS {
        let (v, [a, b]) = run(l).unwrap_or_else(|e| panic!("lesson {}: {e}", l.id));
        println!("{}: {}\n  {}", l.id, v.claim, v.explanation);
        assert!(v.held, "lesson {}: {}", l.id, v.claim);
        assert!(a.samples > 0 && b.samples > 0, "lesson {}: its window holds samples", l.id);
    }
}

#[test]
fn the_slots_differ_only_in_the_controller() {
    for l in LESSONS {
        let [a, b] = l.configs().unwrap_or_else(|e| panic!("lesson {}: {e}", l.id));
        assert_eq!(a.rig, b.rig, "{}", l.id);
        assert_eq!(a.sensor, b.sensor, "{}", l.id);
        assert_eq!(a.trajectory, b.trajectory, "{}", l.id);
        assert_ne!(a.controller, b.controller, "{}", l.id);
        assert!(
            l.plots.iter().all(|p| arclab::teach::lessons::PLOT_IDS.contains(p)),
            "{}: {:?}",
            l.id,
            l.plots
        );
        let ids = LESSONS.iter().filter(|o| o.id == l.id).count();
        assert_eq!(ids, 1, "lesson ids are unique");
        if let Some([t0, t1]) = l.window_s {
            assert!(
                t0 < t1 && t1 <= a.duration() + 1e-9,
                "{}: window [{t0}, {t1}] within {} s",
                l.id,
                a.duration()
            );
        }
    }
}

#[test]
fn a_claim_that_does_not_hold_says_failed_and_quotes_the_figures() {
    let l = lesson("pid-vs-dcarc").expect("exists");
    let small = Metrics { max_error_m: Some(2e-6), ..Metrics::default() };
    let large = Metrics { max_error_m: Some(18e-6), ..Metrics::default() };
    let v = l.evaluate(&small, &large);
    assert!(v.held && v.claim.ends_with("held."), "{}", v.claim);
    assert!(
        v.explanation.contains("2.000 µm")
            && v.explanation.contains("18.0 µm")
            && v.explanation.contains("9.0x"),
        "{}",
        v.explanation
    );
    let v = l.evaluate(&large, &small);
    assert!(!v.held && v.claim.ends_with("failed."), "{}", v.claim);
    assert!(matches!(l.claim, Claim::ASmallerBy { .. }));
    assert!(lesson("nope").is_err());
}

#[test]
fn the_payload_lesson_runs_the_comparisons_payload_run() {
    // The README's payload comparison (examples/comparison.rs) and tests/payload_change.rs
    // use presets::payload_run_trajectory; the lesson writes it as --set text.
    let [a, _] = lesson("payload-adaptation").and_then(|l| l.configs()).expect("the lesson's configs");
    assert_eq!(a.trajectory, arclab::teach::presets::payload_run_trajectory());
}
