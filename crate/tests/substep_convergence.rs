//! The default number of plant sub-steps is accurate: the figures move by less than
//! 1 % against 10x more sub-steps.
//!
//! Integration accuracy is measured with an ideal sensor (no quantisation, no noise):
//! with the encoder the loop chatters between counts, and which count a sample falls on
//! is chaotic (any change, even of rounding, moves sub-count figures by up to a count,
//! whatever the step). With the encoder the measured figures are checked to agree
//! within one count.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::run::{simulate, DEFAULT_SUBSTEPS};
use arclab::teach::presets::config_for;

fn figures(preset: &str, controller: &str, substeps: usize, ideal_sensor: bool) -> [f64; 4] {
    let mut cfg = config_for(preset, controller).expect("names");
    cfg.substeps = substeps;
    if ideal_sensor {
        cfg.sensor.resolution_m = 0.0;
        cfg.sensor.noise_std_m = 0.0;
    }
    let (_, m) = simulate(cfg).expect("runs");
    [
        m.max_error_m.expect("motion"),
        m.settled_error_m.expect("stops"),
        m.rms_error_m.expect("rms"),
        m.rms_control_v.expect("effort"),
    ]
}

const NAMES: [&str; 4] = ["max |e|", "settled |e|", "rms e", "rms u"];

#[test]
fn default_substeps_are_converged_with_an_ideal_sensor() {
    for preset in ["paper-high-speed", "paper-low-speed-1", "paper-low-speed-3"] {
        for controller in ["dcarc", "pid", "arc-lugre"] {
            let a = figures(preset, controller, DEFAULT_SUBSTEPS, true);
            let b = figures(preset, controller, 10 * DEFAULT_SUBSTEPS, true);
            for (name, (x, y)) in NAMES.iter().zip(a.iter().zip(b.iter())) {
                // Settled errors below 1 nm are at rounding level: compare absolutely there.
                let rel = (x - y).abs() / y.abs().max(1e-9);
                assert!(
                    rel < 0.01,
                    "{preset} / {controller}: {name} {x:e} vs {y:e} with 10x sub-steps ({rel:.4})"
                );
            }
        }
    }
}

#[test]
fn encoder_figures_agree_within_one_count() {
    let count = 0.5e-6;
    for controller in ["dcarc", "pid"] {
        let a = figures("paper-high-speed", controller, DEFAULT_SUBSTEPS, false);
        let b = figures("paper-high-speed", controller, 10 * DEFAULT_SUBSTEPS, false);
        for (name, (x, y)) in NAMES.iter().zip(a.iter().zip(b.iter())).take(3) {
            assert!((x - y).abs() <= count + 0.01 * y.abs(), "{controller}: {name} {x:e} vs {y:e}");
        }
    }
}
