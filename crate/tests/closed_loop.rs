//! The fitted model run in the record's own closed loop (`arclab fit --closed-loop`):
//! the lab's loop replayed on a logged reference reproduces the record it came from;
//! on mystery rigs measured under a soft PID loop, the base model visibly misses the
//! measured motion and the model with the hidden effect follows it within a couple of
//! encoder counts (seeds and rigs not used to write the module); under the lab's stiff
//! default loop the words say the motion cannot tell the models apart.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::data::measurement::ForceUnit;
use arclab::identify::model::rig::FittedRig;
use arclab::identify::views::closed_loop::{
    closed_loop_of, controller_in_comments, ladder_text, MeasuredLoop, Rung, INDISTINCT_COUNTS,
};
use arclab::identify::{candidates_named, IdentifyConfig, Session};
use arclab::sim::control::{ControllerConfig, PidGains};
use arclab::teach::mysteries::{experiment, hidden_effects, measure};

/// A loop of about 20 Hz on the mystery rigs' 0.2 V s^2/m: kp 1800 V/m, kd 30 V s/m,
/// the integral's zero at 15 1/s, a quarter of kp / kd.
fn soft_pid() -> ControllerConfig {
    ControllerConfig::Pid(PidGains {
        kp_v_per_m: 1800.0,
        ki_v_per_m_s: 27_000.0,
        kd_v_s_per_m: 30.0,
        ..PidGains::default()
    })
}

fn ladder(
    name: &str,
    seed: u64,
    controller: Option<ControllerConfig>,
    effects: &[&str],
) -> (MeasuredLoop, Vec<Rung>) {
    let mut cfg = experiment(&hidden_effects(name, seed).expect("a mystery"), seed);
    if let Some(c) = controller {
        cfg.controller = c;
    }
    let m = measure(cfg).expect("runs");
    let controller = controller_in_comments(&m.comments).expect("parses").expect("the record names its loop");
    let mut s = Session::new(m, IdentifyConfig::default()).expect("a session");
    let lp = MeasuredLoop::lab(controller, s.signals().quantum_m.expect("a quantised record"));
    let kinds = candidates_named(effects).expect("known effects");
    let rungs = s.closed_loop_ladder(&lp, &kinds).expect("runs in the loop");
    (lp, rungs)
}

fn counts(r: &Rung) -> f64 {
    r.closed_loop.position_error_counts().expect("a quantum")
}

/// The known property: the lab's loop replayed on the record's own reference, with the
/// rig's truth for a model and no noise, gives back the record it came from (PID: no
/// feed-forward, so the reference's differences do not enter).
#[test]
fn the_true_rig_in_the_replayed_loop_gives_back_its_record() {
    let hidden = hidden_effects("bumpy-road", 1).expect("a mystery");
    let mut cfg = experiment(&hidden, 1);
    cfg.controller = soft_pid();
    cfg.sensor.noise_std_m = 0.0;
    let rig = cfg.rig.clone();
    let m = measure(cfg).expect("runs");
    let lp = MeasuredLoop::lab(soft_pid(), 0.5e-6);
    let c = closed_loop_of(&FittedRig::exact(rig.clone()), &lp, &m).expect("replays");
    assert!(c.stopped.is_none());
    assert!(c.position_error_max_m < 1e-12, "largest difference {} m", c.position_error_max_m);
    assert!(c.input_error_rms < 1e-9, "{}", c.input_error_rms);
    // Without its cogging the same rig does not give it back.
    let mut flat = rig;
    flat.effects.retain(|e| e.kind().name() != "cogging");
    let c = closed_loop_of(&FittedRig::exact(flat), &lp, &m).expect("replays");
    assert!(c.position_error_rms_m > 10.0 * lp.quantum_m, "{} m", c.position_error_rms_m);
}

/// Must-show: once the hidden effect is added, the fitted model follows the measured
/// position within a few encoder counts RMS in closed loop; before, visibly not.
#[test]
fn the_model_with_the_hidden_effect_follows_the_measured_motion_and_the_base_does_not() {
    let cases = [
        ("bumpy-road", "cogging", 5),
        ("uneven-push", "ripple", 6),
        ("uphill", "offset", 7),
        ("sticky-slow", "stribeck", 8),
        ("one-way-street", "asymmetry", 9),
        ("bumpy-road", "cogging", 10),
        ("heavy-lunch", "payload", 11),
    ];
    for (name, effect, seed) in cases {
        let (lp, rungs) = ladder(name, seed, Some(soft_pid()), &[effect]);
        let (base, with) = (counts(&rungs[0]), counts(&rungs[1]));
        let text = ladder_text(&lp, &rungs, ForceUnit::Volt);
        println!("{name} seed {seed}: base {base:.2} counts, + {effect} {with:.2} counts");
        assert!(with < INDISTINCT_COUNTS, "{name} seed {seed}: {with} counts with {effect}\n{text}");
        assert!(base > 2.5 * with && base > INDISTINCT_COUNTS, "{name} seed {seed}: base {base}\n{text}");
        assert!(text.contains(&format!("with {effect}: within {INDISTINCT_COUNTS} counts")), "{text}");
    }
    // The honest rig: the base already follows, and the words say so.
    let (lp, rungs) = ladder("honest-rig", 5, Some(soft_pid()), &[]);
    assert!(counts(&rungs[0]) < INDISTINCT_COUNTS);
    let text = ladder_text(&lp, &rungs, ForceUnit::Volt);
    assert!(text.contains("the base model already follows"), "{text}");
}

/// Under the lab's default PID + FF (kp = 240000 V/m) a 60 mV cogging moves the
/// position by a quarter of a micrometre: every rung stays within a count or so, and
/// the words say the loop cannot tell them apart, with the stiffness and the force.
#[test]
fn a_stiff_loop_is_said_to_hide_the_missing_force() {
    let (lp, rungs) = ladder("bumpy-road", 5, None, &["cogging"]);
    assert!(rungs.iter().all(|r| counts(r) < INDISTINCT_COUNTS), "{rungs:?}");
    let text = ladder_text(&lp, &rungs, ForceUnit::Volt);
    assert!(text.contains("too stiff to tell them apart") && text.contains("240000 V/m"), "{text}");
    // A soft loop on the same rig is not said to be too stiff.
    let (lp, rungs) = ladder("bumpy-road", 5, Some(soft_pid()), &["cogging"]);
    assert!(!ladder_text(&lp, &rungs, ForceUnit::Volt).contains("too stiff"));
}
