//! Every effect of the catalogue can be put on the paper's rig and run in closed loop;
//! the current-loop lag and the disturbance noise behave as documented.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::plant::{BristleDamping, Disturbance, Effect, LuGre, NoiseSource, Plant, Rig, EFFECT_NAMES};
use arclab::sim::run::simulate;
use arclab::teach::presets::config_for;

#[test]
fn each_typical_effect_runs_in_closed_loop() {
    for name in EFFECT_NAMES {
        let mut cfg = config_for("paper-high-speed", "dcarc").expect("preset");
        cfg.duration_s = Some(0.6);
        let effect = Effect::typical(name).expect("known effect");
        if *name == "payload" {
            cfg.rig.effects.push(Effect::Payload(arclab::effects::Payload { time_s: 0.3, mass_ratio: 1.5 }));
        } else if !matches!(effect, Effect::Lugre(_)) {
            cfg.rig.effects.push(effect);
        }
        let (trace, m) = simulate(cfg).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(trace.u_v.iter().all(|u| u.is_finite()), "{name}");
        let max = m.max_error_m.expect("moves");
        assert!(max < 100e-6, "{name}: max |e| {max:e} m");
    }
    assert!(Effect::typical("warp-drive").is_err());
}

#[test]
fn current_loop_lag_is_first_order() {
    let tau = 1e-3;
    let rig = Rig {
        effects: vec![],
        current_lag_s: Some(tau),
        saturation_v: None,
        travel_m: [-10.0, 10.0],
        ..Rig::paper()
    };
    let ts = 1e-4;
    let mut plant = Plant::new(rig, 0.0, ts).expect("valid");
    let n = (tau / ts).round() as usize;
    for k in 0..n {
        plant.advance(1.0, k as f64 * ts, ts, 16).expect("runs");
    }
    let u = plant.forces().u_applied_v;
    let expected = 1.0 - (-1.0f64).exp();
    assert!((u - expected).abs() < 1e-9, "after one time constant u = {u}, expected {expected}");
}

#[test]
fn disturbance_noise_has_its_standard_deviation() {
    let d =
        Disturbance { noise_std_v: 0.05, noise_bandwidth_hz: 200.0, step_v: 0.0, ..Disturbance::default() };
    let mut src = NoiseSource::new(&d, 2e-4);
    let n = 200_000;
    let xs: Vec<f64> = (0..n).map(|_| src.sample()).collect();
    let mean = xs.iter().sum::<f64>() / n as f64;
    let std = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    assert!((std - 0.05).abs() < 0.003, "std {std}");
    let mut again = NoiseSource::new(&d, 2e-4);
    assert_eq!(again.sample(), xs[0], "seeded: the same sequence every run");
}

#[test]
fn constant_sigma1_pitfall_at_high_speed_reversals() {
    // PAPER.md: with constant sigma1 = 1176 the bristle damping produces volts of force
    // at every high-speed reversal and a PD + feed-forward loop errs by ~1 mm; with
    // velocity-dependent damping it errs by micrometres.
    let run = |constant: bool| {
        let mut cfg = config_for("paper-high-speed", "pid-ff").expect("preset");
        if constant {
            cfg.rig.effects =
                vec![Effect::Lugre(LuGre { damping: BristleDamping::Constant, ..LuGre::paper() })];
        }
        let (trace, m) = simulate(cfg).expect("runs");
        let peak = trace.friction_v.iter().fold(0.0f64, |a, f| a.max(f.abs()));
        (peak, m.max_error_m.expect("moves"))
    };
    let (peak_const, err_const) = run(true);
    let (peak_vd, err_vd) = run(false);
    println!(
        "constant sigma1: {peak_const} V, {err_const:e} m; velocity-dependent: {peak_vd} V, {err_vd:e} m"
    );
    assert!(peak_const > 5.0, "constant sigma1: peak friction {peak_const} V");
    assert!(peak_const > 3.0 * peak_vd, "velocity-dependent sigma1: peak friction {peak_vd} V");
    assert!(err_const > 100e-6 && err_vd < 20e-6, "{err_const:e} m vs {err_vd:e} m");
}

#[test]
fn applied_input_is_the_command_clipped_by_the_amplifier() {
    // A tight amplifier limit: the paper's fast move needs about 8.5 V and gets 3 V.
    let mut cfg = config_for("paper-high-speed", "pid").expect("preset");
    cfg.duration_s = Some(0.3);
    cfg.rig.saturation_v = Some(3.0);
    let (trace, _) = simulate(cfg).expect("runs");
    let mut clipped = 0;
    // u_applied[k] is what acted over the interval before sample k: the held u[k-1].
    for k in 1..trace.len() {
        let want = trace.u_v[k - 1].clamp(-3.0, 3.0);
        assert!(
            (trace.u_applied_v[k] - want).abs() < 1e-12,
            "sample {k}: {} vs {want}",
            trace.u_applied_v[k]
        );
        if trace.u_v[k - 1].abs() > 3.0 {
            clipped += 1;
        }
    }
    assert!(clipped > 10, "the limit was reached ({clipped} samples)");
    assert_eq!(trace.column("u_applied").expect("a column").len(), trace.len());
}
