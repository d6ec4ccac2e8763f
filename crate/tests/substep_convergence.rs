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

/// A stage with viscous friction only, pushed from rest by a held input, has the exact
/// motion `v = (u/B)(1 - exp(-t/tau))`, `tau = m/B`. The plant's sub-steps converge on
/// it at second order: the error falls about 4x when the sub-steps double (explicit
/// Euler, which evaluates the force at each sub-step's start, gives 2x and lags the
/// viscous force by half a sub-step, a mass error of `B h / 2`).
#[test]
fn a_viscous_stage_converges_at_second_order_on_its_exact_motion() {
    use arclab::effects::Viscous;
    use arclab::sim::plant::{Effect, Plant, Rig};
    let (m, b, u) = (0.2, 0.25, 0.5);
    let rig = Rig {
        mass_v_s2_per_m: m,
        effects: vec![Effect::Viscous(Viscous { b_v_s_per_m: b })],
        saturation_v: None,
        current_lag_s: None,
        travel_m: [-10.0, 10.0],
    };
    let dt = 2e-4;
    let samples = 2000; // 0.4 s, about half a time constant (0.8 s)
    let error = |substeps: usize| {
        let mut p = Plant::new(rig.clone(), 0.0, dt).expect("rig");
        for k in 0..samples {
            p.advance(u, k as f64 * dt, dt, substeps).expect("step");
        }
        let (t, tau) = (samples as f64 * dt, m / b);
        let v = u / b * (1.0 - (-t / tau).exp());
        let x = u / b * (t - tau * (1.0 - (-t / tau).exp()));
        let s = p.state();
        ((s.v_mps - v) / v).abs().max(((s.x_m - x) / x).abs())
    };
    let (e1, e2, e4) = (error(1), error(2), error(4));
    let (r1, r2) = (e1 / e2, e2 / e4);
    assert!(
        r1 > 3.5 && r2 > 3.5,
        "errors {e1:e}, {e2:e}, {e4:e}: ratios {r1:.2}, {r2:.2} (second order gives 4)"
    );
    assert!(e1 < 1e-7, "one sub-step per 0.2 ms sample is already within {e1:e} relative");
}
