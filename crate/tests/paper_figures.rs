//! DCARC with the paper's gains on the paper's rig (velocity-dependent sigma1, the run's
//! sensor, 5 kHz) lands within the figures the paper reports, on every paper run, except
//! where this file (and the README) documents why not. Each exception states by how much
//! the figure misses, and the run that removes its physical cause, which must bring the
//! figure within the paper's bound: an exception is a measured cause, not a shrug.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::metrics::Metrics;
use arclab::sim::run::{simulate, SimConfig};
use arclab::sim::settings::apply_sets;
use arclab::teach::presets::{config_for, preset, PRESET_NAMES};

/// Which figure of [`Metrics`].
#[derive(Debug, Clone, Copy, PartialEq)]
enum Figure {
    Max,
    ConstantSpeed,
    SteadyStop,
}

fn figure(m: &Metrics, f: Figure) -> f64 {
    let v = match f {
        Figure::Max => m.max_error_m,
        Figure::ConstantSpeed => m.constant_velocity_error_m,
        Figure::SteadyStop => m.steady_stop_error_m,
    };
    v.unwrap_or_else(|| panic!("the run has no {f:?} figure"))
}

/// A documented miss: the figure stays below `at_most_m`, and the `cause_removed` edits
/// (one physical effect or choice) bring it within the paper's bound.
struct Exception {
    preset: &'static str,
    figure: Figure,
    at_most_m: f64,
    cause: &'static str,
    cause_removed: &'static [&'static str],
}

/// The README's table of exceptions, same numbers.
const EXCEPTIONS: &[Exception] = &[
    Exception {
        preset: "paper-low-speed-1",
        figure: Figure::Max,
        at_most_m: 5.0e-6,
        cause: "bristle damping sigma1 = 1176 V s/m acts in full below vd = 2.2 mm/s at every start and reversal; DCARC's static model does not know it",
        cause_removed: &[r#"rig.lugre.damping={"type":"velocity-dependent","vd_mps":0.00055}"#],
    },
    Exception {
        preset: "paper-low-speed-2",
        figure: Figure::Max,
        at_most_m: 5.0e-6,
        cause: "the same bristle damping",
        cause_removed: &[r#"rig.lugre.damping={"type":"velocity-dependent","vd_mps":0.00055}"#],
    },
    Exception {
        preset: "paper-low-speed-3",
        figure: Figure::ConstantSpeed,
        at_most_m: 0.55e-6,
        cause: "after a stop D0^ must swing by the holding force plus the Stribeck excess (about 0.22 V) with time constant ks/Gamma_4 = 0.3 s; the cruise figure starts 0.2 s in",
        cause_removed: &["controller.gamma=[10,10,1,20000]"],
    },
    Exception {
        preset: "paper-low-speed-3-avg4",
        figure: Figure::ConstantSpeed,
        at_most_m: 0.55e-6,
        cause: "the same D0^ time constant",
        cause_removed: &["controller.gamma=[10,10,1,20000]"],
    },
];

/// Within the bound: one encoder count (0.5 um at a stop) is the paper's bound exactly,
/// so compare with a relative tolerance of 1e-9 for the rounding of `x_meas - yd`.
fn within(got: f64, bound: f64) -> bool {
    got <= bound * (1.0 + 1e-9)
}

fn bound(p: &str, f: Figure) -> f64 {
    let r = preset(p).expect("preset").reported.expect("a paper run");
    match f {
        Figure::Max => r.max_error_m,
        Figure::ConstantSpeed => r.constant_velocity_error_m,
        Figure::SteadyStop => r.settled_error_m,
    }
}

fn run(p: &str, sets: &[&str]) -> Metrics {
    let mut cfg: SimConfig = config_for(p, "dcarc").expect("names");
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    apply_sets(&mut cfg, &sets).expect("valid edits");
    simulate(cfg).expect("run completes").1
}

#[test]
fn every_paper_figure_is_within_the_bound_or_a_documented_exception() {
    for p in PRESET_NAMES.iter().filter(|p| p.starts_with("paper")) {
        let m = run(p, &[]);
        for f in [Figure::Max, Figure::ConstantSpeed, Figure::SteadyStop] {
            let (got, bound) = (figure(&m, f), bound(p, f));
            let exc = EXCEPTIONS.iter().find(|e| e.preset == *p && e.figure == f);
            println!(
                "{p} {f:?}: {:.3} um (paper {:.3} um){}",
                got * 1e6,
                bound * 1e6,
                if exc.is_some() { ", exception" } else { "" }
            );
            match exc {
                None => assert!(within(got, bound), "{p} {f:?}: {got:e} m > the paper's {bound:e} m"),
                Some(e) => {
                    assert!(
                        !within(got, bound),
                        "{p} {f:?} now meets the paper ({got:e} m): drop the exception"
                    );
                    assert!(
                        got <= e.at_most_m,
                        "{p} {f:?}: {got:e} m, the README says at most {:e} m",
                        e.at_most_m
                    );
                }
            }
        }
    }
}

#[test]
fn removing_each_exceptions_cause_brings_the_figure_within_the_paper() {
    for e in EXCEPTIONS {
        let m = run(e.preset, e.cause_removed);
        let (got, bound) = (figure(&m, e.figure), bound(e.preset, e.figure));
        println!("{} {:?} without its cause ({}): {:.3} um", e.preset, e.figure, e.cause, got * 1e6);
        assert!(
            got <= bound,
            "{} {:?}: {got:e} m > {bound:e} m even without {}",
            e.preset,
            e.figure,
            e.cause
        );
    }
}

#[test]
fn the_at_stop_transient_is_the_d0_integral() {
    // 0.2 s after a stop DCARC is still picking up the holding force (settled 0.3-0.4 um);
    // at the end of the 1 s stop it is within the paper's 0.1 um; ten times Gamma_4 settles
    // it within 0.2 s.
    let m = run("paper-low-speed-1", &[]);
    let (settled, steady) = (m.settled_error_m.expect("stops"), m.steady_stop_error_m.expect("stops"));
    assert!(settled > 0.1e-6 && steady <= 0.1e-6, "settled {settled:e} m, steady {steady:e} m");
    let fast = run("paper-low-speed-1", &["controller.gamma=[10,10,1,20000]"]);
    assert!(fast.settled_error_m.expect("stops") <= 0.1e-6, "{:?}", fast.settled_error_m);
}

#[test]
fn every_preset_runs_with_every_controller() {
    for p in PRESET_NAMES {
        for c in arclab::sim::control::CONTROLLER_NAMES {
            let cfg = config_for(p, c).expect("names exist");
            let (trace, m) = simulate(cfg).unwrap_or_else(|e| panic!("{p} / {c}: {e}"));
            assert!(trace.e_m.iter().all(|e| e.is_finite()), "{p} / {c}");
            if *c == "steps" {
                // Open loop: the carriage is not made to follow the reference.
                continue;
            }
            assert!(m.max_error_m.expect("moves") < 1e-3, "{p} / {c}: {:?}", m.max_error_m);
        }
    }
}
