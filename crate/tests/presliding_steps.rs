//! The paper's presliding experiment (Fig. 2), open loop: a staircase of input steps on
//! a carriage at rest. With LuGre bristles each level settles at u/sigma0; without
//! them (static friction, smoothed sign) the carriage creeps. The analysis recovers
//! sigma0 from the record alone.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::experiments::steps::analyse_steps;
use arclab::sim::control::{ControllerConfig, StepInput};
use arclab::sim::run::SimConfig;
use arclab::sim::sensor::SensorConfig;
use arclab::sim::trajectory::TrajectoryConfig;
use arclab::teach::mysteries::{measure, mysteries, step_experiment};

fn hidden(name: &str) -> Vec<arclab::sim::plant::Effect> {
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
    let m = arclab::teach::mysteries::mystery_measurement("honest-rig", 1).expect("runs");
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

/// The springy-start staircase cut to its first `rows` samples.
fn cut(rows: usize) -> arclab::identify::data::measurement::Measurement {
    let m = measure(step_experiment(&hidden("springy-start"), 3)).expect("runs");
    let take = |v: &[f64]| v[..rows].to_vec();
    arclab::identify::data::measurement::Measurement {
        t_s: take(&m.t_s),
        u_v: take(&m.u_v),
        x_m: take(&m.x_m),
        yd_m: m.yd_m.as_deref().map(take),
        ..m
    }
}

#[test]
fn a_record_cut_short_is_not_called_stuck_beside_visible_displacements() {
    // 1600-4500 rows: one or two levels, micrometres above a 20 nm noise floor, too
    // few to fit a stiffness. It used to read "stuck: less than the noise".
    for rows in [1600, 2500, 3500, 4500] {
        let err = analyse_steps(&cut(rows)).expect_err("too short to read").to_string();
        assert!(err.contains("above the noise") && err.contains("too short"), "{rows} rows: {err}");
        assert!(err.contains(" um at 0.01 V"), "lists what it saw: {err}");
        assert!(!err.contains("stuck"), "{err}");
    }
}

#[test]
fn x_with_the_wrong_sign_is_refused_not_called_stuck() {
    let mut m = measure(step_experiment(&hidden("springy-start"), 3)).expect("runs");
    m.x_m.iter_mut().for_each(|x| *x = -*x);
    let err = analyse_steps(&m).expect_err("against the push").to_string();
    assert!(err.contains("against the push") && err.contains("sign of x flipped"), "{err}");
}

#[test]
fn x_in_millimetres_or_u_in_millivolts_is_named_instead_of_a_sigma0_off_by_1000() {
    let m = measure(step_experiment(&hidden("springy-start"), 3)).expect("runs");
    let mut mm = m.clone();
    mm.x_m.iter_mut().for_each(|x| *x *= 1e3);
    let err = analyse_steps(&mm).expect_err("millimetres").to_string();
    assert!(err.contains("data.x") && err.contains("millimetres") && err.contains("`x [mm]`"), "{err}");
    let mut mv = m.clone();
    mv.u_v.iter_mut().for_each(|u| *u *= 1e3);
    let err = analyse_steps(&mv).expect_err("millivolts").to_string();
    assert!(err.contains("data.u") && err.contains("millivolts") && err.contains("`u [mV]`"), "{err}");
    // With the force declared in newtons, 10-70 N is a plausible staircase: read,
    // and its stiffness is the volts' one times 1000.
    let r = arclab::identify::experiments::steps::analyse_steps_with(&mv, false).expect("newtons");
    let s0 = r.sigma0_v_per_m.expect("a stiffness");
    assert!((s0 / 5.0e6 - 1.0).abs() < 0.05, "{s0}");
}
