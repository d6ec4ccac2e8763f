//! Every lesson's claim holds on its runs, and every lesson isolates its mechanism: its
//! counterfactual (the same runs with the mechanism removed: the mass step undone, the
//! disturbance off, the loop gain equalised, the rig's friction made the model's) closes
//! the gap between the slots, or opens it where the lesson is about the mechanism's
//! absence, and the lesson's "Why" names that mechanism. So the text a lecturer shows
//! cannot drift from the physics: a change to the plant or a controller that breaks a
//! claim or moves a mechanism fails here. Also: both slots of a lesson share rig, sensor
//! and trajectory (as the page requires), a claim that does not hold says so, and the
//! summary across the lessons is computed from the same runs.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::metrics::Metrics;
use arclab::teach::lesson_list::{lesson, LESSONS};
use arclab::teach::lessons::{run, run_counterfactual, Claim, Expect};
use arclab::teach::summary::{summary, CSV_HEADER};

#[test]
fn every_lessons_claim_holds() {
    assert!(LESSONS.len() >= 11, "{} lessons", LESSONS.len());
    for l in LESSONS {
        let (v, [a, b]) = run(l).unwrap_or_else(|e| panic!("lesson {}: {e}", l.id));
        println!("{}: {}\n  {}", l.id, v.claim, v.explanation);
        assert!(v.held, "lesson {}: {}", l.id, v.claim);
        assert!(a.samples > 0 && b.samples > 0, "lesson {}: its window holds samples", l.id);
    }
}

/// The counterfactual of each lesson: its Why names the mechanism, and removing it does
/// what the lesson says (the gap closes to within the stated factor, or opens past it).
#[test]
fn every_lesson_isolates_its_mechanism() {
    for l in LESSONS {
        let cf = &l.counterfactual;
        assert!(
            l.why.contains(cf.mechanism),
            "lesson {}: its Why must name the mechanism “{}”: {}",
            l.id,
            cf.mechanism,
            l.why
        );
        let (with, _) = run(l).unwrap_or_else(|e| panic!("lesson {}: {e}", l.id));
        let (v, [a, b]) = run_counterfactual(l).unwrap_or_else(|e| panic!("lesson {}: {e}", l.id));
        println!("{}: {}", l.id, v.text);
        assert!(v.held, "lesson {}: {}", l.id, v.text);
        assert!(a.samples > 0 && b.samples > 0, "{}", l.id);
        let ratio = v.ratio.expect("the counterfactual has the claim's figure");
        // The gap with the mechanism is not the gap without it: the counterfactual
        // changes the comparison the claim makes.
        match (cf.expect, l.claim) {
            (Expect::Closes { factor }, Claim::ASmallerBy { factor: claimed, .. }) => {
                assert!(factor < claimed, "{}: a closed gap must be below the claim's {claimed}x", l.id);
                assert!(ratio < claimed, "{}: without the mechanism {ratio}", l.id);
            }
            (
                Expect::Opens { factor },
                Claim::Comparable { factor: even, .. } | Claim::NoAdvantage { factor: even, .. },
            ) => {
                assert!(factor > even, "{}: an opened gap must exceed the claim's {even}x", l.id);
            }
            (e, c) => panic!("{}: counterfactual {e:?} does not answer claim {c:?}", l.id),
        }
        assert!(with.held, "{}", l.id);
        let [ca, cb] = l.counterfactual_configs().expect("configs");
        assert_eq!(ca.rig, cb.rig, "{}: the counterfactual's slots share the rig", l.id);
        assert_eq!(ca.sensor, cb.sensor, "{}", l.id);
        assert_eq!(ca.trajectory, cb.trajectory, "{}", l.id);
        let [la, lb] = l.configs().expect("configs");
        assert!(ca != la || cb != lb, "{}: the counterfactual must change the lesson's runs", l.id);
    }
}

/// The sentences of the Why texts that speak of the runs beyond the claim's figure hold
/// on the runs (each assertion names the sentence it covers).
#[test]
fn the_why_texts_sentences_about_the_runs_hold() {
    use arclab::sim::run::simulate;
    // projection-drift: "the lag makes both loops oscillate into the amplifier, with
    // projection or without (the time clipped is above)"; without the lag, no clipping.
    let l = lesson("projection-drift").expect("lesson");
    let (v, [a, b]) = run(l).expect("runs");
    assert!(a.saturated_s > 0.5 && b.saturated_s > 0.5, "{} {}", a.saturated_s, b.saturated_s);
    assert!(v.explanation.contains("The amplifier clipped the command for"), "{}", v.explanation);
    let (_, [ca, cb]) = run_counterfactual(l).expect("runs");
    assert_eq!((ca.saturated_s, cb.saturated_s), (0.0, 0.0));
    // A run that does not clip for 10 ms says nothing about the amplifier.
    let (v, _) = run(lesson("pid-vs-dcarc").expect("lesson")).expect("runs");
    assert!(!v.explanation.contains("clipped"), "{}", v.explanation);

    // low-speed-pid: "PID's integral ... takes the missing force over far faster than
    // DCARC's D̂0": a faster D̂0 (Γ4 x10) lowers DCARC's peak.
    let l = lesson("low-speed-pid").expect("lesson");
    let [_, dcarc] = l.configs().expect("configs");
    let mut fast = dcarc.clone();
    arclab::sim::settings::apply_sets(&mut fast, &["controller.gamma=[10,10,1,20000]"]).expect("set");
    let peak = |cfg: arclab::sim::run::SimConfig| {
        let (t, _) = simulate(cfg.clone()).expect("runs");
        l.figures(&t, &cfg).max_error_m.expect("max")
    };
    let (slow_m, fast_m) = (peak(dcarc), peak(fast));
    assert!(fast_m < 0.9 * slow_m, "Γ4 x10: {fast_m} against {slow_m}");

    // feedforward-right-model: "start both from half the true mass and DCARC's m̂ learns
    // the mass": in the counterfactual DCARC's m̂ ends nearer the rig's mass than its start.
    let l = lesson("feedforward-right-model").expect("lesson");
    let [a, _] = l.counterfactual_configs().expect("configs");
    let (m_true, m0) = (a.rig.mass_v_s2_per_m, 0.06);
    let (t, _) = simulate(a).expect("runs");
    let m_end = *t.estimates[0].last().expect("m̂");
    assert!((m_end - m_true).abs() < 0.25 * (m0 - m_true).abs(), "m̂ ends at {m_end}, the rig's {m_true}");

    // disturbance-rejection: "DRC holds the error d / (ks k1)": within one encoder count.
    let l = lesson("disturbance-rejection").expect("lesson");
    let [_, drc] = l.configs().expect("configs");
    let (_, [_, b]) = run(l).expect("runs");
    let held = 1.0 / (600.0 * 400.0);
    let steady = b.steady_stop_error_m.expect("steady");
    assert!((steady - held).abs() <= drc.sensor.resolution_m, "DRC {steady} against d / (ks k1) = {held}");

    // low-speed-pid: "Let the damping fade ... and DCARC's peak falls within the paper's
    // 2 µm": DCARC misses the paper's 2 µm with the lesson's rig and meets it without.
    let l = lesson("low-speed-pid").expect("lesson");
    let (_, [_, with]) = run(l).expect("runs");
    let (_, [_, without]) = run_counterfactual(l).expect("runs");
    let (w, wo) = (with.max_error_m.expect("max"), without.max_error_m.expect("max"));
    assert!(w > 2e-6 && wo <= 2e-6, "DCARC's max {w} with the damping, {wo} without");

    // sensor-noise: "moves in steps of q / Ts, more than ten times the speed of the run".
    let l = lesson("sensor-noise").expect("lesson");
    let [a, _] = l.configs().expect("configs");
    let step_mps = a.sensor.resolution_m * a.sensor.sample_rate_hz;
    let vmax_mps = match a.trajectory {
        arclab::sim::trajectory::TrajectoryConfig::Trapezoid { vmax_mps, .. } => vmax_mps,
        ref other => panic!("sensor-noise runs a trapezoid, not {other:?}"),
    };
    assert!(step_mps > 10.0 * vmax_mps, "q / Ts = {step_mps} m/s against {vmax_mps} m/s");

    // robust-vs-adaptive: at equal loop gain the two are the same loop here (us2 linear).
    let (_, [a, b]) = run(lesson("robust-vs-adaptive").expect("lesson")).expect("runs");
    assert_eq!(a.max_error_m, b.max_error_m);
}

#[test]
fn the_summary_is_computed_from_the_lessons_runs() {
    let s = summary().expect("every lesson runs");
    assert_eq!(s.rows.len(), LESSONS.len());
    for (r, l) in s.rows.iter().zip(LESSONS) {
        let (v, [a, b]) = run(l).expect("runs");
        assert_eq!(r.id, l.id);
        assert_eq!(r.held, v.held);
        assert_eq!(r.a_m, l.figure().of(&a), "{}", l.id);
        assert_eq!(r.b_m, l.figure().of(&b), "{}", l.id);
        assert!(r.counterfactual_held, "{}: {}", l.id, r.counterfactual);
    }
    let pid = s.tallies.iter().find(|t| t.label == "PID").expect("PID wins a lesson");
    assert!(pid.lessons.contains(&"low-speed-pid"), "{:?}", pid.lessons);
    let dcarc = s.tallies.iter().find(|t| t.label == "DCARC").expect("DCARC wins lessons");
    assert!(dcarc.lessons.contains(&"pid-vs-dcarc"), "{:?}", dcarc.lessons);
    assert!(s.even.contains(&"robust-vs-adaptive"), "{:?}", s.even);
    let lines = s.lines();
    for l in &lines {
        println!("{l}");
    }
    assert!(lines.iter().any(|l| l.starts_with("PID wins 1 of")), "{lines:?}");
    let all = LESSONS.len();
    assert_eq!(lines.last().map(String::as_str), Some(format!("{all} of {all} claims held; in {all} of {all} the gap closed (or opened) as the lesson says when its mechanism was removed.").as_str()));
    let csv = s.csv();
    print!("{csv}");
    assert!(csv.starts_with(CSV_HEADER));
    assert_eq!(csv.lines().count(), all + 1);
    assert!(csv.lines().skip(1).all(|l| l.matches(',').count() >= 15), "{csv}");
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
        for text in [l.title, l.look_at, l.question, l.why] {
            for code in ["m^", "z^", "D0^", "Af^", "Gamma_", "yd'"] {
                assert!(!text.contains(code), "{}: code name {code} in “{text}”", l.id);
            }
        }
    }
}

#[test]
fn a_claim_that_does_not_hold_says_failed_and_quotes_the_figures() {
    let l = lesson("pid-vs-dcarc").expect("exists");
    let small = Metrics { max_error_m: Some(2e-6), ..Metrics::default() };
    let large = Metrics { max_error_m: Some(18e-6), ..Metrics::default() };
    let v = l.evaluate(&small, &large);
    assert!(v.held, "{}", v.claim);
    assert!(!v.claim.contains("held") && !v.claim.contains("failed"), "the verdict is `held`: {}", v.claim);
    assert!(
        v.explanation.contains("2.000 µm")
            && v.explanation.contains("18.0 µm")
            && v.explanation.contains("9.00x"),
        "{}",
        v.explanation
    );
    let v = l.evaluate(&large, &small);
    assert!(!v.held, "{}", v.claim);
    assert!(matches!(l.claim, Claim::ASmallerBy { .. }));
    // The counterfactual says when the gap did not close.
    let cv = l.judge_counterfactual(&small, &large);
    assert!(!cv.held && cv.text.contains("(it did not)"), "{}", cv.text);
    let cv = l.judge_counterfactual(&small, &small);
    assert!(cv.held && cv.text.contains("equal"), "{}", cv.text);
    assert!(lesson("nope").is_err());
}

#[test]
fn the_payload_lesson_runs_the_comparisons_payload_run() {
    // The README's payload comparison (examples/comparison.rs) and tests/payload_change.rs
    // use presets::payload_run_trajectory; the lesson writes it as --set text.
    let [a, _] = lesson("payload-adaptation").and_then(|l| l.configs()).expect("the lesson's configs");
    assert_eq!(a.trajectory, arclab::teach::presets::payload_run_trajectory());
}

#[test]
fn the_cli_prints_the_summary_as_csv() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_arclab"))
        .args(["lesson", "--summary", "--csv"])
        .output()
        .expect("the CLI runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let csv = String::from_utf8(out.stdout).expect("utf-8");
    assert_eq!(csv, summary().expect("summary").csv());
}
