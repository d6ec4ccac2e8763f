//! What the page relies on: the reference is known before the run, gains can be changed
//! during a run (live tuning) and apply at once, estimates have true values to be drawn
//! beside them, and a wrong retune is refused with a message.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::control::{ArcGains, ControllerConfig, PidGains};
use arclab::sim::run::Simulation;
use arclab::teach::presets::config_for;

#[test]
fn reference_is_available_before_the_run() {
    let sim = Simulation::new(config_for("paper-high-speed", "dcarc").expect("preset")).expect("valid");
    let yd = sim.reference_column("yd").expect("yd");
    let t = sim.reference_column("t").expect("t");
    assert_eq!(yd.len(), sim.total_samples());
    assert_eq!(t.len(), yd.len());
    let (lo, hi) = yd.iter().fold((f64::MAX, f64::MIN), |(a, b), y| (a.min(*y), b.max(*y)));
    assert!((lo + 0.2).abs() < 1e-12 && (hi - 0.2).abs() < 1e-12, "spans [-0.2, 0.2]: {lo} {hi}");
    assert!(sim.reference_column("jerk").is_err());
}

#[test]
fn retuning_mid_run_applies_at_once_and_keeps_state() {
    let cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    let mut a = Simulation::new(cfg.clone()).expect("valid");
    let mut b = Simulation::new(cfg).expect("valid");
    a.advance(3000).expect("runs");
    b.advance(3000).expect("runs");
    let theta_before = b.trace().estimates[0][2999];
    b.retune(ControllerConfig::Dcarc(ArcGains { k1_per_s: 100.0, ..ArcGains::default() }))
        .expect("valid retune");
    a.run().expect("runs");
    b.run().expect("runs");
    assert_eq!(a.trace().e_m[..3000], b.trace().e_m[..3000], "identical before the change");
    assert!(a.trace().u_v[3000] != b.trace().u_v[3000], "the new k1 applies at the next sample");
    assert!((b.trace().estimates[0][3000] - theta_before).abs() < 1e-3, "estimates carried over");
    let ma = a.metrics().rms_error_m.expect("rms");
    let mb = b.metrics().rms_error_m.expect("rms");
    assert!(mb > ma, "a lower k1 tracks worse: {mb:e} vs {ma:e}");
}

#[test]
fn retune_refuses_bad_gains_and_other_kinds() {
    let mut sim = Simulation::new(config_for("paper-high-speed", "pid").expect("preset")).expect("valid");
    let err = sim
        .retune(ControllerConfig::Pid(PidGains { kp_v_per_m: -1.0, ..PidGains::default() }))
        .expect_err("negative kp");
    assert!(err.to_string().contains("controller.kp_v_per_m"), "{err}");
    let err = sim.retune(ControllerConfig::Dcarc(ArcGains::default())).expect_err("other kind");
    assert!(err.to_string().contains("cannot retune"), "{err}");
}

#[test]
fn estimates_have_true_values_including_a_payload() {
    let mut cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    cfg.rig
        .effects
        .push(arclab::sim::plant::Effect::Payload(arclab::effects::Payload { time_s: 1.0, mass_ratio: 2.0 }));
    let mut sim = Simulation::new(cfg).expect("valid");
    sim.run().expect("runs");
    let m = sim.estimate_truth(0).expect("mass");
    let t = &sim.trace().t_s;
    let k = t.iter().position(|&x| x >= 1.0).expect("reaches 1 s");
    assert_eq!(m[k - 1], 0.12);
    assert_eq!(m[k], 0.24);
    assert_eq!(sim.estimate_truth(2).expect("Af")[0], 0.1236, "Coulomb level of the LuGre rig");
    assert!(sim.estimate_truth(7).is_err());
}
