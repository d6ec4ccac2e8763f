//! The paper's presliding experiment (Fig. 2), open loop: a staircase of input steps on
//! a carriage at rest. With LuGre bristles each level settles at u/sigma0; without
//! them (static friction, smoothed sign) the carriage creeps. The analysis recovers
//! sigma0 from the record alone.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::control::{ControllerConfig, StepInput};
use arclab::identify::mystery::{measure, mysteries, step_experiment};
use arclab::identify::steps::analyse_steps;
use arclab::sensor::SensorConfig;
use arclab::sim::SimConfig;
use arclab::trajectory::TrajectoryConfig;

fn hidden(name: &str) -> Vec<arclab::plant::Effect> {
    mysteries().into_iter().find(|m| m.name == name).expect("a mystery").hidden
}

#[test]
fn springy_start_settles_at_u_over_sigma0() {
    let m = measure(step_experiment(&hidden("springy-start"), 3)).expect("runs");
    let r = analyse_steps(&m).expect("a step experiment");
    assert_eq!(r.verdict, "presliding", "{}", r.summary);
    let s0 = r.sigma0_v_per_m.expect("a stiffness");
    assert!((s0 / 5000.0 - 1.0).abs() < 0.05, "sigma0 {s0} V/m against 5000");
    // The curve bends towards the Coulomb level (0.1 V) the bristles slip at.
    let g = r.friction_level_v.expect("curvature seen");
    assert!((g / 0.1 - 1.0).abs() < 0.15, "friction level {g} V against 0.1");
    assert_eq!(r.levels.iter().filter(|l| l.u_v != 0.0).count(), 14, "7 levels each way");
    // 10 mV on 5000 V/m is 2 um: far above the 20 nm laser.
    let first = r.levels.iter().find(|l| l.u_v > 0.0).expect("a first step");
    assert!((first.displacement_m - 2e-6).abs() < 0.3e-6, "{first:?}");
}

#[test]
fn the_papers_rig_gives_its_sigma0() {
    // The paper's LuGre (sigma0 = 7000 V/m, break-away 0.21 V in the model), steps of
    // 20 mV up to 0.16 V.
    let input = StepInput::default();
    let cfg = SimConfig {
        sensor: SensorConfig::laser(),
        trajectory: TrajectoryConfig::Hold { position_m: 0.0, duration_s: input.duration_s() },
        controller: ControllerConfig::Steps(input),
        ..SimConfig::default()
    };
    let m = measure(cfg).expect("runs");
    let r = analyse_steps(&m).expect("a step experiment");
    assert_eq!(r.verdict, "presliding", "{}", r.summary);
    let s0 = r.sigma0_v_per_m.expect("a stiffness");
    assert!((s0 / 7000.0 - 1.0).abs() < 0.05, "sigma0 {s0} V/m against 7000");
    // Near break-away the bristles slip (dz/dx = 1 - sigma0 z/g): the curve bends
    // towards g(0) = alpha0 + alpha1 = 0.2097 V.
    let g = r.friction_level_v.expect("curvature seen");
    assert!((g / 0.2097 - 1.0).abs() < 0.05, "friction level {g} V against 0.2097");
    assert_eq!(r.breakaway_v, [None, None], "0.16 V stays below break-away: {:?}", r.levels);
}

#[test]
fn a_rig_without_bristles_creeps_instead() {
    let m = measure(step_experiment(&hidden("honest-rig"), 3)).expect("runs");
    let r = analyse_steps(&m).expect("a step experiment");
    assert_eq!(r.verdict, "creep", "{}", r.summary);
    assert!(r.sigma0_v_per_m.is_none() || r.linearity_r2.is_some_and(|x| x < 0.9));
}

#[test]
fn a_sweep_is_not_a_step_experiment() {
    let m = arclab::identify::mystery::mystery_measurement("honest-rig", 1).expect("runs");
    let err = analyse_steps(&m).expect_err("not steps");
    assert!(err.to_string().contains("not a step experiment"), "{err}");
}

#[test]
fn a_constant_force_shows_as_motion_at_zero_input() {
    let m = measure(step_experiment(&hidden("uphill"), 3)).expect("runs");
    let r = analyse_steps(&m).expect("a step experiment");
    assert_eq!(r.verdict, "drift", "{}", r.summary);
    assert!(r.summary.contains("zero input"), "{}", r.summary);
}

#[test]
fn the_motion_fits_refuse_a_record_at_rest_and_point_to_the_step_reading() {
    use arclab::identify::{prepare_measurement, IdentifyConfig};
    let m = measure(step_experiment(&hidden("springy-start"), 3)).expect("runs");
    let Err(err) = prepare_measurement(&m, &IdentifyConfig::default()) else {
        panic!("a record at rest is refused")
    };
    let msg = err.to_string();
    assert!(msg.contains("data.x") && msg.contains("arclab steps"), "{msg}");
}
