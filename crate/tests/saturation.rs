//! Saturation is told, never hidden: the feasibility check is the plant's inverse
//! dynamics along the reference (checked against the closed form on a rig of mass and
//! viscous friction), it flags the infeasible payload on the paper's 2 m/s run, the
//! record marks the saturated samples, and adaptation does not wind up meanwhile.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::feasibility::{check, FeasibilityVerdict};
use arclab::sim::plant::{Effect, Rig};
use arclab::sim::run::{simulate, SimConfig};
use arclab::sim::trajectory::TrajectoryConfig;
use arclab::teach::presets::config_for;

#[test]
fn the_peak_is_inertia_plus_viscous_friction_at_the_end_of_the_acceleration() {
    let (m, b, a, v) = (0.2, 0.5, 10.0, 1.0);
    let cfg = SimConfig {
        rig: Rig {
            mass_v_s2_per_m: m,
            effects: vec![Effect::Viscous(arclab::effects::Viscous { b_v_s_per_m: b })],
            ..Rig::paper()
        },
        trajectory: TrajectoryConfig::Trapezoid {
            start_m: -0.1,
            distance_m: 0.2,
            vmax_mps: v,
            amax_mps2: a,
            dwell_s: 0.1,
            cycles: 1,
        },
        ..SimConfig::default()
    };
    let f = check(&cfg).expect("valid");
    let want = m * a + b * v;
    assert!((f.peak_v - want).abs() < 0.01 * want, "peak {} V, closed form {want} V", f.peak_v);
    assert_eq!(f.verdict, FeasibilityVerdict::Feasible);
}

#[test]
fn a_doubled_payload_on_the_papers_fast_run_is_infeasible_and_the_default_one_is_not() {
    let mut cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    assert_eq!(check(&cfg).expect("valid").verdict, FeasibilityVerdict::Feasible);
    let typical = Effect::typical("payload").expect("known");
    cfg.rig.effects.push(typical);
    let f = check(&cfg).expect("valid");
    assert_eq!(f.verdict, FeasibilityVerdict::Feasible, "the rig panel's payload: {}", f.message);
    let Some(Effect::Payload(arclab::effects::Payload { mass_ratio, .. })) = cfg.rig.effects.last_mut()
    else {
        panic!("payload")
    };
    *mass_ratio = 2.0;
    let f = check(&cfg).expect("valid");
    assert_eq!(f.verdict, FeasibilityVerdict::Infeasible, "{}", f.message);
    // 0.24 V s^2/m at 45 m/s^2 is 10.8 V before friction.
    assert!(f.peak_v > 10.8 && (f.inertia_v.abs() - 10.8).abs() < 0.01, "{f:?}");
    assert!(f.message.contains("Infeasible") && f.message.contains("10 V"), "{}", f.message);
    let a_fit = f.amax_fitting_mps2.expect("friction leaves room");
    assert!(a_fit < 45.0 && a_fit > 20.0, "{a_fit}");
}

#[test]
fn the_record_marks_saturation_and_adaptation_does_not_wind_up() {
    let mut cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    cfg.rig.effects.push(Effect::Payload(arclab::effects::Payload { time_s: 1.0, mass_ratio: 2.0 }));
    let (trace, m) = simulate(cfg.clone()).expect("runs to the end");
    let limit = cfg.rig.saturation_v.expect("10 V");
    for (u, s) in trace.u_v.iter().zip(&trace.saturated) {
        assert_eq!(*s > 0.5, u.abs() > limit, "u = {u} V");
    }
    assert!(m.saturated_s > 0.01, "{}", m.saturated_s);
    assert!(m.first_saturation_s.expect("saturates") >= 1.0);
    assert!(m.max_applied_control_v.expect("samples") <= limit + 1e-9);
    assert!(m.max_control_v.expect("samples") > limit);
    // Without the freeze m^ wound up to its projection bound 0.5 (true 0.24).
    let m_hat = trace.estimates[0].iter().copied().fold(0.0, f64::max);
    assert!(m_hat < 0.3, "m^ reached {m_hat}");
    // The estimate stopped because it was frozen, and says so rather than "converged".
    let st = arclab::sim::convergence::assess(&trace, &cfg);
    assert_eq!(st[0].status, arclab::sim::convergence::EstimateStatus::Frozen, "{}", st[0].message);
}

#[test]
fn a_feasible_run_never_saturates() {
    let cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    let (trace, m) = simulate(cfg).expect("runs");
    assert!(trace.saturated.iter().all(|s| *s == 0.0));
    assert_eq!((m.saturated_s, m.first_saturation_s), (0.0, None));
}
