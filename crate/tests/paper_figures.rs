//! DCARC with the paper's gains on the paper's rig (velocity-dependent sigma1, 0.5 um
//! encoder, 5 kHz) lands in the ranges the paper reports.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::presets::config_for;
use arclab::sim::simulate;

#[test]
fn dcarc_high_speed_meets_the_papers_figures() {
    let cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    let (_, m) = simulate(cfg).expect("run completes");
    let max = m.max_error_m.expect("motion");
    let cv = m.constant_velocity_error_m.expect("cruise");
    let settled = m.settled_error_m.expect("stops");
    println!("paper-high-speed dcarc: max {max:e} m, cv {cv:e} m, settled {settled:e} m");
    assert!(max <= 20e-6, "max |e| over the motion {max:e} m > 20 um");
    assert!(cv <= 5e-6, "max |e| at 2 m/s {cv:e} m > 5 um");
    assert!(settled <= 1e-6, "settled |e| {settled:e} m > 1 um");
}

#[test]
fn dcarc_low_speed_3_with_laser_meets_the_papers_max() {
    let cfg = config_for("paper-low-speed-3", "dcarc").expect("preset");
    assert_eq!(cfg.sensor.resolution_m, 20e-9);
    let (_, m) = simulate(cfg).expect("run completes");
    let max = m.max_error_m.expect("motion");
    println!("paper-low-speed-3 dcarc: max {max:e} m");
    assert!(max <= 2e-6, "max |e| {max:e} m > 2 um");
}

#[test]
fn every_preset_runs_with_every_controller() {
    for p in arclab::presets::PRESET_NAMES {
        for c in arclab::control::CONTROLLER_NAMES {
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
