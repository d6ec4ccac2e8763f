//! Bad input gives an error that names the problem, never a panic.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::control::{ArcGains, ArcLugreGains, ControllerConfig, PidGains};
use arclab::sim::run::{SimConfig, Simulation};
use arclab::sim::settings::{apply_set, apply_sets};
use arclab::teach::presets::{config_for, preset};
use arclab::Error;

fn err_of(cfg: SimConfig) -> String {
    match Simulation::new(cfg) {
        Ok(_) => panic!("configuration should be rejected"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn zero_or_negative_sample_rate() {
    for rate in [0.0, -5000.0, f64::NAN, f64::INFINITY] {
        let mut cfg = SimConfig::default();
        cfg.sensor.sample_rate_hz = rate;
        let msg = err_of(cfg);
        assert!(msg.contains("sensor.sample_rate_hz"), "{msg}");
    }
}

#[test]
fn a_run_too_costly_to_compute_is_refused_before_it_starts_with_its_cost() {
    // Was: `simulate --set sensor.sample_rate_hz=1000000 --set substeps=1000` ran 98.7 s
    // with no word. The cost (samples x substeps) is predicted and refused above the budget.
    let mut cfg = SimConfig::default();
    let msg = apply_sets(&mut cfg, &["sensor.sample_rate_hz=1000000", "substeps=1000"])
        .expect_err("costly")
        .to_string();
    assert!(
        msg.contains("substeps") && msg.contains("2.18e9 plant steps") && msg.contains("at most 2e8"),
        "{msg}"
    );
    let mut cfg = SimConfig { substeps: 1000, ..SimConfig::default() };
    cfg.sensor.sample_rate_hz = 1e6;
    assert!(err_of(cfg).contains("plant steps"), "Simulation::new refuses it too");
    // A long run with many substeps; the longest record at the default rate and
    // substeps still runs.
    let mut cfg = SimConfig::default();
    let msg = apply_sets(&mut cfg, &["duration_s=300", "substeps=200"]).expect_err("costly").to_string();
    assert!(msg.contains("1500001 samples x 200 substeps") && msg.contains("about 12 s"), "{msg}");
    let mut cfg = SimConfig::default();
    cfg.duration_s = Some(arclab::sim::run::MAX_SAMPLES as f64 / cfg.sensor.sample_rate_hz - 1.0);
    assert!(cfg.validate().is_ok(), "{:?}", cfg.validate());
}

#[test]
fn a_misspelt_effect_under_rig_gets_the_nearest_effect_and_a_count_size_is_bounded() {
    // Was: `rig.cogin` listed the rig's own keys only, without the effects it can name.
    let mut cfg = SimConfig::default();
    let msg = apply_set(&mut cfg, "rig.cogin.pitch_m=0.02").expect_err("unknown").to_string();
    assert!(msg.contains("did you mean \"cogging\"?"), "{msg}");
    // Was: --count-m=-1 ignored, --count-m=1e300 printed with 300 digits.
    use arclab::identify::data::measurement::{parse_csv_with, ParseOptions};
    let csv = "t,u,x\n0,0,0\n0.001,0,0\n";
    for c in [-1.0, 0.0, 1e300, f64::NAN] {
        let opts = ParseOptions { count_m: Some(c), ..ParseOptions::default() };
        let msg = parse_csv_with(csv, &opts).expect_err("refused").to_string();
        assert!(msg.contains("--count-m") && msg.contains("between") && msg.len() < 200, "{msg}");
    }
}

#[test]
fn nan_gain_is_named() {
    let cfg = SimConfig {
        controller: ControllerConfig::Dcarc(ArcGains { k1_per_s: f64::NAN, ..ArcGains::default() }),
        ..SimConfig::default()
    };
    assert!(err_of(cfg).contains("controller.k1_per_s"));
    let cfg = SimConfig {
        controller: ControllerConfig::Pid(PidGains { kd_v_s_per_m: f64::NAN, ..PidGains::default() }),
        ..SimConfig::default()
    };
    assert!(err_of(cfg).contains("controller.kd_v_s_per_m"));
    let mut g = ArcGains::default();
    g.gamma[3] = f64::NAN;
    let msg = err_of(SimConfig { controller: ControllerConfig::Dcarc(g), ..SimConfig::default() });
    assert!(msg.contains("controller.gamma.3"), "{msg}");
}

#[test]
fn min_above_max_bounds() {
    let mut g = ArcGains::default();
    g.theta_min[2] = 0.4;
    g.theta_max[2] = 0.1;
    let msg = err_of(SimConfig { controller: ControllerConfig::Dcarc(g), ..SimConfig::default() });
    assert!(msg.contains("theta_min.2") && msg.contains("above"), "{msg}");
    let mut g = ArcGains::default();
    g.theta0[0] = 5.0;
    let msg = err_of(SimConfig { controller: ControllerConfig::Dcarc(g), ..SimConfig::default() });
    assert!(msg.contains("theta0.0") && msg.contains("outside"), "{msg}");
    // ARC-LuGre's D0 bounds are named by their own keys.
    let g = ArcLugreGains { d0_min_v: 0.5, d0_max_v: -0.5, ..ArcLugreGains::default() };
    let msg = err_of(SimConfig { controller: ControllerConfig::ArcLugre(g), ..SimConfig::default() });
    assert!(msg.contains("controller.d0_min_v") && msg.contains("above"), "{msg}");
    let g = ArcLugreGains { d0_initial_v: 2.0, ..ArcLugreGains::default() };
    let msg = err_of(SimConfig { controller: ControllerConfig::ArcLugre(g), ..SimConfig::default() });
    assert!(msg.contains("controller.d0_initial_v") && msg.contains("outside"), "{msg}");
}

#[test]
fn unknown_names_list_the_choices() {
    let Err(Error::UnknownName { valid, .. }) = preset("paper-warp-speed") else {
        panic!("unknown preset must be rejected");
    };
    assert!(valid.iter().any(|v| v == "paper-low-speed-3-avg4"));
    let msg = config_for("paper-high-speed", "fuzzy").expect_err("unknown controller").to_string();
    assert!(msg.contains("fuzzy") && msg.contains("arc-lugre"), "{msg}");
}

#[test]
fn set_rejects_unknown_keys_and_bad_values() {
    let mut cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    let msg = apply_set(&mut cfg, "controller.k2_per_s=3").expect_err("unknown key").to_string();
    assert!(msg.contains("k2_per_s") && msg.contains("k1_per_s"), "lists valid keys: {msg}");
    let msg = apply_set(&mut cfg, "k1_per_s=fast").expect_err("not a number").to_string();
    assert!(msg.contains("k1_per_s"), "{msg}");
    let msg = apply_set(&mut cfg, "sensor.sample_rate_hz=-1").expect_err("negative rate").to_string();
    assert!(msg.contains("sensor.sample_rate_hz"), "{msg}");
    apply_set(&mut cfg, "k1_per_s=500").expect("valid edit");
    let ControllerConfig::Dcarc(g) = &cfg.controller else { panic!("still dcarc") };
    assert_eq!(g.k1_per_s, 500.0);
    apply_set(&mut cfg, "rig.cogging.pitch_m=0.03").expect("adds cogging");
    assert!(cfg.rig.effect("cogging").is_some());
    apply_set(&mut cfg, "rig.cogging=off").expect("removes cogging");
    assert!(cfg.rig.effect("cogging").is_none());
    apply_set(&mut cfg, "controller.gamma=[1,2,3,4]").expect("array edit");
    let mut pid = cfg.clone();
    apply_sets(&mut pid, &["controller=pid", "controller.kp_v_per_m=1800"]).expect("swaps the controller");
    let ControllerConfig::Pid(g) = &pid.controller else { panic!("now pid") };
    assert_eq!((g.kp_v_per_m, g.kd_v_s_per_m), (1800.0, PidGains::default().kd_v_s_per_m));
    let msg = apply_set(&mut pid, "controller=pdi").expect_err("unknown controller").to_string();
    assert!(msg.contains("pdi") && msg.contains("pid"), "names the nearest: {msg}");
    for raw in ["NaN", "inf", "-inf"] {
        let msg = apply_set(&mut cfg, &format!("k1_per_s={raw}")).expect_err("not finite").to_string();
        assert!(msg.contains("controller.k1_per_s") && msg.contains("finite"), "{msg}");
    }
}

#[test]
fn sets_are_checked_together_and_leave_the_config_alone_on_error() {
    // Moving Af^'s bounds above its initial estimate is only consistent once the
    // estimate moves too: given together, in either order, the edits are accepted.
    let base = config_for("paper-high-speed", "dcarc").expect("preset");
    let edits = ["controller.theta_min.2=0.4", "controller.theta_max.2=0.6", "controller.theta0.2=0.5"];
    for order in [[0, 1, 2], [2, 1, 0]] {
        let mut cfg = base.clone();
        let list: Vec<&str> = order.iter().map(|&i| edits[i]).collect();
        apply_sets(&mut cfg, &list).expect("consistent together");
        let ControllerConfig::Dcarc(g) = &cfg.controller else { panic!("still dcarc") };
        assert_eq!((g.theta_min[2], g.theta_max[2], g.theta0[2]), (0.4, 0.6, 0.5));
    }
    let mut cfg = base.clone();
    let msg =
        apply_sets(&mut cfg, &["k1_per_s=500", "controller.theta_min.2=0.4"]).expect_err("theta0 outside");
    assert!(msg.to_string().contains("controller.theta0.2"), "{msg}");
    assert_eq!(cfg, base, "a failed set of edits changes nothing");
}

#[test]
fn a_diverging_run_stops_with_a_message() {
    // Positive feedback: the carriage runs away and the run stops at the travel limit.
    let mut cfg = config_for("paper-high-speed", "pid").expect("preset");
    cfg.controller = ControllerConfig::Pid(PidGains {
        kp_v_per_m: 0.0,
        kd_v_s_per_m: 0.0,
        ki_v_per_m_s: 0.0,
        ..PidGains::default()
    });
    cfg.rig.effects.push(arclab::sim::plant::Effect::Offset(arclab::effects::Offset { offset_v: 2.0 }));
    let mut sim = Simulation::new(cfg).expect("valid");
    let err = sim.run().expect_err("runs away");
    let Error::Diverged { t_s, reason } = &err else { panic!("{err}") };
    assert!(*t_s > 0.0 && reason.contains("travel"), "{err}");
    assert!(!sim.trace().is_empty(), "samples up to the stop are kept");
    assert!(sim.advance(10).is_err(), "a stopped run stays stopped");
}

fn set_err(sets: &[&str]) -> String {
    let mut cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    let before = cfg.clone();
    let msg = match apply_sets(&mut cfg, sets) {
        Ok(()) => panic!("{sets:?} should be refused"),
        Err(e) => e.to_string(),
    };
    assert_eq!(cfg, before, "a refused edit leaves the configuration unchanged");
    msg
}

#[test]
fn a_misspelt_key_suggests_the_nearest_valid_one_at_its_level() {
    let msg = set_err(&["substep=16"]);
    assert!(msg.contains("top level") && msg.contains("did you mean \"substeps\""), "{msg}");
    let msg = set_err(&["k1_per_sx=3"]);
    assert!(msg.contains("did you mean \"k1_per_s\""), "{msg}");
    let msg = set_err(&["rig.lugre.sigma0=8000"]);
    assert!(msg.contains("\"rig.lugre\"") && msg.contains("did you mean \"sigma0_v_per_m\""), "{msg}");
    let msg = set_err(&["rig.lugre.foo=1"]);
    assert!(msg.contains("\"rig.lugre\"") && !msg.contains("\"config\""), "{msg}");
}

#[test]
fn empty_key_parts_unknown_json_fields_and_nan_in_lists_are_refused() {
    let msg = set_err(&["controller..k1_per_s=1"]);
    assert!(msg.contains("empty part"), "{msg}");
    let msg = set_err(&["controller.k1_per_s.=1"]);
    assert!(msg.contains("empty part"), "{msg}");
    let traj = r#"trajectory={"type":"trapezoid","start_m":-0.2,"distance_m":0.4,"vmax_mps":2,"amax_mps2":45,"dwell_s":0.4,"cycles":2,"x":1}"#;
    let msg = set_err(&[traj]);
    assert!(msg.contains("\"x\"") && msg.contains("trajectory"), "{msg}");
    let msg = set_err(&[r#"rig.lugre.damping={"type":"velocity-dependent","vd_mps":0.002,"vdd":1}"#]);
    assert!(msg.contains("\"vdd\""), "{msg}");
    for bad in ["controller.gamma=[10,NaN,1,2000]", "controller.gamma=[10,inf,1,2000]"] {
        let msg = set_err(&[bad]);
        assert!(msg.contains("controller.gamma") && msg.contains("finite number"), "{msg}");
    }
}

#[test]
fn echoed_values_are_cut_to_a_readable_length() {
    let huge = format!("controller.shape={}", "9".repeat(100_000));
    let msg = set_err(&[&huge]);
    assert!(msg.len() < 2000, "{} characters", msg.len());
    assert!(msg.contains("100000 characters"), "{}", &msg[..msg.len().min(300)]);
    let deep = format!("controller.gamma={}{}", "[".repeat(5000), "]".repeat(5000));
    let msg = set_err(&[&deep]);
    assert!(msg.len() < 2000, "{} characters", msg.len());
}

fn diverged(sets: &[&str]) -> String {
    let mut cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    apply_sets(&mut cfg, sets).expect("valid edits");
    let mut sim = Simulation::new(cfg).expect("valid");
    match sim.run() {
        Ok(()) => panic!("{sets:?} should diverge"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn divergence_names_its_likely_cause() {
    let msg = diverged(&["rig.mass_v_s2_per_m=1e-12"]);
    assert!(msg.contains("likely cause: rig.mass_v_s2_per_m"), "{msg}");
    assert!(msg.len() < 600, "a diverged position prints in scientific notation: {msg}");
    let msg = diverged(&["sensor.sample_rate_hz=1"]);
    assert!(msg.contains("likely cause: sensor.sample_rate_hz") && msg.contains("2500 Hz"), "{msg}");
    let msg = diverged(&["controller.ks2_v_s_per_m=20000", "rig.saturation_v=null"]);
    assert!(msg.contains("likely cause") && msg.contains("ks"), "{msg}");
    // Was: both "the gains are too high or a sign is wrong".
    let msg = diverged(&["sensor.resolution_m=1"]);
    assert!(msg.contains("likely cause: sensor.resolution_m = 1 m is coarser"), "{msg}");
    let msg = diverged(&["rig.current_lag_s=1"]);
    assert!(msg.contains("likely cause: rig.current_lag_s = 1 s is slower than the velocity loop"), "{msg}");
}

#[test]
fn the_run_length_cap_names_what_made_the_run_long_and_the_memory() {
    let msg = set_err(&["sensor.sample_rate_hz=1e9"]);
    assert!(msg.contains("sensor.sample_rate_hz") && msg.contains("GB"), "{msg}");
    let msg = set_err(&["duration_s=3999"]);
    assert!(msg.contains("duration_s") && msg.contains("1 GB"), "{msg}");
    const { assert!(arclab::sim::run::MAX_SAMPLES * arclab::sim::run::RECORD_BYTES_PER_SAMPLE <= 1_000_000_000) };
}

// ---- Sanity checks on a measurement before fitting: each case used to give numbers
// (and a verdict) with exit 0; now it stops and names the cause and the fix.

use arclab::identify::data::measurement::Measurement;
use arclab::identify::{prepare_measurement, IdentifyConfig};
use arclab::sim::trajectory::TrajectoryConfig;
use arclab::teach::mysteries::{experiment, measure, mystery_measurement};

/// The mystery sweep on the honest rig, over 8 mm of travel instead of 100 mm.
fn short_sweep() -> Measurement {
    let mut cfg = experiment(&[], 1);
    cfg.trajectory = TrajectoryConfig::Sweep {
        start_m: -0.004,
        amplitude_m: 0.004,
        f_start_hz: 0.15,
        f_end_hz: 3.0,
        sweep_s: 14.0,
        dwell_s: 0.6,
    };
    measure(cfg).expect("runs")
}

fn refused(m: &Measurement) -> String {
    match prepare_measurement(m, &IdentifyConfig::default()) {
        Ok(_) => panic!("the measurement should be refused"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_record_the_model_can_read_passes_the_checks() {
    // No false alarm on the sweeps the lab itself records: every mystery, two seeds,
    // and the short sweep in metres.
    for m in arclab::teach::mysteries::mysteries() {
        for seed in [1, 2] {
            let data = mystery_measurement(m.name, seed).expect("runs");
            if let Err(e) = prepare_measurement(&data, &IdentifyConfig::default()) {
                panic!("{} seed {seed}: {e}", m.name);
            }
        }
    }
    prepare_measurement(&short_sweep(), &IdentifyConfig::default()).expect("8 mm in metres is fine");
    // The paper's slow runs in closed loop: so little acceleration that the loop's bias
    // gives the base fit a negative mass, but the input's work is positive, as friction
    // wants: not a flipped sign.
    for controller in ["dcarc", "pid", "arc-lugre"] {
        let data = measure(config_for("paper-low-speed-2", controller).expect("preset")).expect("runs");
        if let Err(e) = prepare_measurement(&data, &IdentifyConfig::default()) {
            panic!("paper-low-speed-2 / {controller}: {e}");
        }
    }
}

#[test]
fn an_input_that_does_not_move_is_refused() {
    let mut m = short_sweep();
    m.u_v.iter_mut().for_each(|u| *u = 0.0);
    let msg = refused(&m);
    assert!(msg.contains("data.u") && msg.contains("u does not move"), "{msg}");
    m.u_v.iter_mut().for_each(|u| *u = 0.3);
    assert!(refused(&m).contains("u does not move"));
}

#[test]
fn a_position_that_does_not_move_is_refused() {
    let mut m = short_sweep();
    m.x_m.iter_mut().for_each(|x| *x = 0.0123);
    let msg = refused(&m);
    assert!(msg.contains("data.x") && msg.contains("x does not move"), "{msg}");
}

#[test]
fn x_with_the_wrong_sign_is_not_what_the_model_reads() {
    for mut m in [short_sweep(), mystery_measurement("bumpy-road", 1).expect("runs")] {
        m.x_m.iter_mut().for_each(|x| *x = -*x);
        let msg = refused(&m);
        assert!(msg.contains("not what the model reads") && msg.contains("negative mass"), "{msg}");
        assert!(msg.contains("sign of x flipped"), "names the likely cause: {msg}");
    }
}

#[test]
fn u_and_x_swapped_are_named() {
    for m in [short_sweep(), mystery_measurement("honest-rig", 1).expect("runs")] {
        let swapped = Measurement { u_v: m.x_m.clone(), x_m: m.u_v.clone(), ..m };
        let msg = refused(&swapped);
        assert!(msg.contains("u and x look swapped"), "{msg}");
    }
}

#[test]
fn x_in_millimetres_on_a_short_sweep_is_named() {
    // 8 mm of travel read as 8 m: under the 10 m bound, but 75 "m/s" and a 0.5 "mm"
    // encoder quantum are no linear-motor stage.
    let mut m = short_sweep();
    m.x_m.iter_mut().for_each(|x| *x *= 1e3);
    let msg = refused(&m);
    assert!(msg.contains("data.x") && msg.contains("x looks like millimetres"), "{msg}");
    assert!(msg.contains("m/s") && msg.contains("`x [mm]`"), "names the figure and the fix: {msg}");
}

#[test]
fn u_in_millivolts_is_named_unless_the_force_is_not_in_volts() {
    use arclab::identify::data::sanity::{check_record, Finding};
    // A gentle sweep logged in mV: |u| of a few hundred "V" is under the 1000 V bound
    // of the CSV reader, far above any amplifier's command.
    let mut m = short_sweep();
    let peak = m.u_v.iter().fold(0.0_f64, |a, u| a.max(u.abs()));
    m.u_v.iter_mut().for_each(|u| *u *= 200.0 / peak);
    let msg = refused(&m);
    assert!(msg.contains("data.u") && msg.contains("millivolts") && msg.contains("`u [mV]`"), "{msg}");
    assert!(matches!(check_record(&m, true), Some(Finding::InputInMillivolts { .. })));
    assert_eq!(check_record(&m, false), None, "200 N is a plausible force");
}

#[test]
fn time_in_milliseconds_or_slow_data_names_the_time_base_and_the_cutoff_flag() {
    let mut m = short_sweep();
    m.t_s.iter_mut().for_each(|t| *t *= 1e3);
    let msg = refused(&m);
    assert!(msg.contains("data.t") && msg.contains("5 Hz") && msg.contains("milliseconds"), "{msg}");
    assert!(msg.contains("--cutoff-hz") && !msg.contains("identify.cutoff_hz"), "{msg}");
    // A 100 Hz logger: every 50th sample.
    let m = short_sweep();
    let keep = |v: &[f64]| v.iter().step_by(50).copied().collect::<Vec<f64>>();
    let slow = Measurement { t_s: keep(&m.t_s), u_v: keep(&m.u_v), x_m: keep(&m.x_m), yd_m: None, ..m };
    let msg = refused(&slow);
    assert!(msg.contains("100 Hz") && msg.contains("below 45 Hz") && msg.contains("--cutoff-hz"), "{msg}");
    // A cut-off of the user's own, too high for a fast record, is named as the setting.
    let m = short_sweep();
    let cfg = IdentifyConfig { cutoff_hz: 4000.0, ..IdentifyConfig::default() };
    let msg = prepare_measurement(&m, &cfg).expect_err("above Nyquist").to_string();
    assert!(msg.contains("--cutoff-hz") && msg.contains("below 2250 Hz"), "{msg}");
}

#[test]
fn a_cutoff_too_low_for_the_record_is_an_error_with_the_lowest_that_works_not_a_panic() {
    // Was: `arclab diagnose --cutoff-hz=1e-16 FILE` exited 101 ("range start index
    // 18446744073709551615 out of range"), the filter's start-up overflowing the count.
    let m = short_sweep();
    for hz in [1e-16, 1e-3, 0.05] {
        let cfg = IdentifyConfig { cutoff_hz: hz, ..IdentifyConfig::default() };
        let msg = prepare_measurement(&m, &cfg).expect_err("too low").to_string();
        assert!(
            msg.contains("--cutoff-hz") && msg.contains("starts up over") && msg.contains("must be above"),
            "{msg}"
        );
    }
    let path = written("cutoff", &m);
    for cmd in ["diagnose", "fit"] {
        let (code, err) = arclab_cli(&[cmd, &path, "--cutoff-hz=1e-16"]);
        assert_eq!(code, 2, "{cmd}: {err}");
        assert!(err.contains("must be above") && !err.contains("panicked"), "{cmd}: {err}");
    }
}

fn arclab_cli(args: &[&str]) -> (i32, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_arclab")).args(args).output().expect("runs");
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn written(name: &str, m: &Measurement) -> String {
    let path = std::env::temp_dir().join(format!("arclab-sanity-{}-{name}.csv", std::process::id()));
    let file = std::fs::File::create(&path).expect("creates");
    arclab::identify::data::measurement::write_csv(m, std::io::BufWriter::new(file)).expect("writes");
    path.to_string_lossy().into_owned()
}

#[test]
fn the_cli_stops_on_data_the_model_cannot_read_and_says_why() {
    let base = short_sweep();
    let mut zero_u = base.clone();
    zero_u.u_v.iter_mut().for_each(|u| *u = 0.0);
    let mut flipped = base.clone();
    flipped.x_m.iter_mut().for_each(|x| *x = -*x);
    let mut mm = base.clone();
    mm.x_m.iter_mut().for_each(|x| *x *= 1e3);
    if let Some(yd) = mm.yd_m.as_mut() {
        yd.iter_mut().for_each(|x| *x *= 1e3);
    }
    let mut ms = base.clone();
    ms.t_s.iter_mut().for_each(|t| *t *= 1e3);
    let cases = [
        ("u0", zero_u, "u does not move"),
        ("flip", flipped, "sign of x flipped"),
        ("mm", mm, "x looks like millimetres"),
        ("ms", ms, "milliseconds"),
    ];
    for (name, m, cause) in cases {
        let path = written(name, &m);
        for cmd in ["diagnose", "fit"] {
            let (code, err) = arclab_cli(&[cmd, &path]);
            assert_eq!(code, 2, "{cmd} {name}: {err}");
            assert!(err.contains(cause), "{cmd} {name}: {err}");
        }
        let _ = std::fs::remove_file(&path);
    }
}

#[test]
fn the_cli_steps_reading_stops_on_a_record_it_cannot_read() {
    use arclab::teach::mysteries::{mysteries, step_experiment};
    let hidden = mysteries().into_iter().find(|m| m.name == "springy-start").expect("a mystery").hidden;
    let m = measure(step_experiment(&hidden, 3)).expect("runs");
    let take = |v: &[f64]| v[..3500].to_vec();
    let short =
        Measurement { t_s: take(&m.t_s), u_v: take(&m.u_v), x_m: take(&m.x_m), yd_m: None, ..m.clone() };
    let mut flipped = m.clone();
    flipped.x_m.iter_mut().for_each(|x| *x = -*x);
    let mut mv = m;
    mv.u_v.iter_mut().for_each(|u| *u *= 1e3);
    for (name, data, cause) in
        [("short", short, "too short"), ("flipped", flipped, "against the push"), ("mv", mv, "millivolts")]
    {
        let path = written(&format!("steps-{name}"), &data);
        let (code, err) = arclab_cli(&["steps", &path]);
        let _ = std::fs::remove_file(&path);
        assert_eq!(code, 2, "{name}: {err}");
        assert!(err.contains(cause), "{name}: {err}");
    }
}

#[test]
fn a_header_in_millivolts_over_numbers_in_volts_is_named_and_the_slowest_real_commands_pass() {
    use arclab::identify::data::measurement::parse_csv;
    // The honest rig's sweep, written with a header that says mV over its volts.
    let m = mystery_measurement("honest-rig", 4).expect("runs");
    let rows: String =
        (0..m.t_s.len()).map(|k| format!("{},{},{}\n", m.t_s[k], m.u_v[k], m.x_m[k])).collect();
    let wrong = parse_csv(&format!("t,u [mV],x\n{rows}")).expect("reads");
    let msg = refused(&wrong);
    assert!(
        msg.contains("data.u") && msg.contains("too small for volts") && msg.contains("`u [V]`"),
        "{msg}"
    );
    let right = parse_csv(&format!("t,u [V],x\n{rows}")).expect("reads");
    prepare_measurement(&right, &IdentifyConfig::default()).expect("the same numbers in volts pass");
    // The paper's slowest run (0.2 mm/s, a command of about 0.1 V) is well above the bound.
    let mut cfg = arclab::teach::presets::config_for("paper-low-speed-3", "dcarc").expect("ships");
    cfg.duration_s = Some(2.0);
    let (run, _) = arclab::sim::run::simulate(cfg).expect("runs");
    let peak = run.u_applied_v.iter().fold(0.0_f64, |a, u| a.max(u.abs()));
    assert!(peak > 10.0 * arclab::identify::data::sanity::MIN_COMMAND_PEAK_V, "peak {peak} V");
}

#[test]
fn a_position_quantised_to_a_millimetre_names_a_coarse_encoder_beside_millimetres() {
    // Metres, but quantised to 1 mm: the speed and acceleration are a stage's, only the
    // step of x is not; either cause is named, with its fix.
    let mut m = mystery_measurement("honest-rig", 2).expect("runs");
    m.x_m.iter_mut().for_each(|x| *x = (*x / 1e-3).round() * 1e-3);
    let msg = refused(&m);
    assert!(msg.contains("data.x") && msg.contains("too coarsely"), "{msg}");
    assert!(msg.contains("`x [mm]`") && msg.contains("the encoder resolves only 1 mm"), "{msg}");
    assert!(!msg.contains("looks like millimetres"), "{msg}");
}

#[test]
fn an_error_pole_faster_than_the_sampled_loop_is_refused_naming_the_limit() {
    // k1 Ts < 2 at 5 kHz: 9000 1/s is a (fast) loop, 10 000 and 1e300 are not.
    for (k1, refused) in [(9000.0, false), (10_000.0, true), (1e300, true)] {
        let mut cfg = config_for("paper-high-speed", "dcarc").expect("names");
        match apply_set(&mut cfg, &format!("controller.k1_per_s={k1}")) {
            Ok(()) => assert!(!refused, "k1 {k1} taken"),
            Err(e) => {
                assert!(refused, "k1 {k1} refused: {e}");
                let text = e.to_string();
                assert!(text.contains("controller.k1_per_s") && text.contains("k1 < 10000 1/s"), "{text}");
            }
        }
    }
}
