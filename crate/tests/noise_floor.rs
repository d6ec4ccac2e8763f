//! The noise floor is measured from the data, and "explained down to the noise floor"
//! is said only when the held-out residual is within it; a force outside the catalogue
//! is reported as left, not explained. Seeds here were not used to build the estimate.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::diagnose;
use arclab::identify::diagnosis::diagnose::Status;
use arclab::identify::{fit_effects, prepare_measurement, IdentifyConfig, Param, Signals};
use arclab::sim::plant::{Disturbance, Effect};
use arclab::sim::run::SimConfig;
use arclab::teach::mysteries::{experiment, measure, mysteries};

fn signals_of(cfg: SimConfig) -> Signals {
    let data = measure(cfg).expect("experiment runs");
    prepare_measurement(&data, &IdentifyConfig::default()).expect("prepares")
}

fn hidden(name: &str) -> Vec<Effect> {
    mysteries().into_iter().find(|m| m.name == name).expect("mystery ships").hidden
}

#[test]
fn an_honest_rig_is_explained_down_to_its_measured_floor() {
    let cfg = IdentifyConfig::default();
    for seed in [5, 8, 13] {
        let s = signals_of(experiment(&[], seed));
        let d = diagnose(&s, &[], cfg.folds).expect("diagnoses");
        println!("seed {seed}: held-out {:.3e} V, floor {:?}", d.fit.heldout_rms, d.floor);
        assert_eq!(d.verdict, None, "seed {seed}");
        assert_eq!(d.status, Status::AtNoiseFloor, "seed {seed}: {:?}", d.floor);
        // The floor is an estimate of the residual's own size: neither far above it
        // (a floor that excuses anything) nor far below.
        assert!((0.8..1.3).contains(&d.floor.ratio), "seed {seed}: ratio {}", d.floor.ratio);
        // The encoder's quantum is read from the record.
        let q = d.floor.quantum_m.expect("a quantised record");
        assert!((q - 0.5e-6).abs() < 1e-12, "quantum {q}");
    }
}

#[test]
fn the_floor_grows_with_the_position_noise() {
    let cfg = IdentifyConfig::default();
    let floor = |noise_m: f64| {
        let mut c = experiment(&[], 7);
        c.sensor.noise_std_m = noise_m;
        diagnose(&signals_of(c), &[], cfg.folds).expect("diagnoses").floor
    };
    // (Much more noise than this makes the PID loop's input jump by volts from sample
    // to sample and reach the amplifier's limit: a real misfit, not noise.)
    let (a, b) = (floor(0.1e-6), floor(0.3e-6));
    // White noise plus the quantisation error (q^2/12 of a 0.5 um quantum).
    let q2 = 0.5e-6f64.powi(2) / 12.0;
    let (sa, sb) = ((0.1e-6f64.powi(2) + q2).sqrt(), (0.3e-6f64.powi(2) + q2).sqrt());
    assert!((a.position_noise_m / sa - 1.0).abs() < 0.1, "{a:?} vs {sa:e}");
    assert!((b.position_noise_m / sb - 1.0).abs() < 0.1, "{b:?} vs {sb:e}");
    let want = sb / sa;
    assert!((b.force_rms_v / a.force_rms_v / want - 1.0).abs() < 0.1, "{a:?} {b:?}");
}

#[test]
fn once_the_true_effects_are_in_the_model_it_is_at_the_floor() {
    let cfg = IdentifyConfig::default();
    for (name, effects) in
        [("bumpy-road", vec!["cogging"]), ("uphill", vec!["offset"]), ("sticky-slow", vec!["stribeck"])]
    {
        for seed in [4, 9] {
            let s = signals_of(experiment(&hidden(name), seed));
            let (model, _) = fit_effects(&s, &effects, &cfg).expect("fits");
            let d = diagnose(&s, &model, cfg.folds).expect("diagnoses");
            assert_eq!(d.verdict, None, "{name} seed {seed}: {:#?}", d.candidates);
            assert_eq!(d.status, Status::AtNoiseFloor, "{name} seed {seed}: {:?}", d.floor);
        }
    }
}

#[test]
fn a_force_the_catalogue_does_not_hold_is_reported_as_left() {
    // A 7 Hz disturbance of 25 mV: periodic in time, not in position; no candidate.
    let cfg = IdentifyConfig::default();
    let dist = Disturbance { step_v: 0.0, sine_v: 0.025, sine_freq_hz: 7.0, ..Disturbance::default() };
    let s = signals_of(experiment(&[Effect::Disturbance(dist)], 6));
    let d = diagnose(&s, &[], cfg.folds).expect("diagnoses");
    println!("{:?} {:?} {:#?}", d.floor, d.status, d.unexplained);
    assert_eq!(d.verdict, None, "{:#?}", d.candidates);
    assert_eq!(d.status, Status::Unexplained);
    assert!(d.floor.ratio > 5.0, "{:?}", d.floor);
}

#[test]
fn no_candidate_outside_its_physical_range_is_the_verdict() {
    let cfg = IdentifyConfig::default();
    let mut seen_unphysical = 0;
    for (name, seed) in [("honest-rig", 2), ("uphill", 2), ("bumpy-road", 3), ("heavy-lunch", 10)] {
        let s = signals_of(experiment(&hidden(name), seed));
        let d = diagnose(&s, &[], cfg.folds).expect("diagnoses");
        for c in &d.candidates {
            assert_eq!(c.physical, c.violations.is_empty(), "{name}: {c:?}");
            // A sign-bounded parameter is held at its bound in the fit.
            for key in
                [Param(&arclab::effects::stribeck::EXCESS), Param(&arclab::effects::presliding::SIGMA1)]
            {
                if let Some(v) = c.params.get(&key) {
                    assert!(*v >= 0.0, "{name}: {} {key} = {v}", c.effect);
                }
            }
            seen_unphysical += usize::from(!c.physical);
        }
        if let Some(v) = &d.verdict {
            let c = d.candidates.iter().find(|c| &c.effect == v).expect("the verdict is a candidate");
            assert!(c.physical, "{name}: verdict {v} is not physical: {:?}", c.violations);
        }
    }
    // Not a vacuous check: the unconstrained fits do leave the physical range here.
    assert!(seen_unphysical > 0);
}

#[test]
fn a_forced_stribeck_fit_on_a_rig_without_it_is_held_at_zero_and_flagged() {
    let cfg = IdentifyConfig::default();
    let s = signals_of(experiment(&[], 12));
    let (_, f) = fit_effects(&s, &["stribeck"], &cfg).expect("fits");
    let a1 = f.params[&Param(&arclab::effects::stribeck::EXCESS)];
    assert!(a1 >= 0.0, "alpha1 {a1}");
    if a1 == 0.0 {
        let v = f
            .violations
            .iter()
            .find(|v| v.param == Param(&arclab::effects::stribeck::EXCESS))
            .expect("flagged");
        assert!(v.value < 0.0 && v.projected, "{v:?}");
    } else {
        assert!(f.violations.is_empty());
    }
}

#[test]
fn a_bristle_travel_finer_than_the_encoder_is_not_a_verdict() {
    // Found by a held-out ladder (not a rig the identification was built on): Stribeck
    // hidden and added, the next diagnosis named presliding with sigma0 = 3e5 V/m, a
    // travel Fc/sigma0 = 0.33 um under the 0.5 um encoder quantum, for 36 % of a residual
    // already within 1.8x the floor. Such a travel cannot show in the record.
    let mut cfg = experiment(&[], 12);
    arclab::sim::settings::apply_sets(
        &mut cfg,
        &[
            "rig.mass_v_s2_per_m=0.16",
            "rig.viscous.b_v_s_per_m=0.35",
            "trajectory.amplitude_m=0.07",
            "trajectory.f_end_hz=2.6",
            "rig.stribeck.alpha1_v=0.05",
            "rig.stribeck.vs_mps=0.004",
        ],
    )
    .expect("valid edits");
    let s = signals_of(cfg);
    let id = IdentifyConfig::default();
    let (model, _) = fit_effects(&s, &["stribeck"], &id).expect("fits");
    let d = diagnose(&s, &model, id.folds).expect("diagnoses");
    assert_eq!(d.verdict, None, "{:?}", d.candidates.first());
    let p = d
        .candidates
        .iter()
        .find(|c| c.effect == arclab::sim::plant::EffectKind::Presliding)
        .expect("presliding tried");
    let travel = p.params[&arclab::identify::model::catalogue::COULOMB]
        / p.params[&Param(&arclab::effects::presliding::SIGMA0)];
    if travel < 0.5e-6 {
        assert!(!p.physical, "a travel of {travel:e} m is reported as not physical here");
        assert!(p.violations.iter().any(|v| v.to_string().contains("encoder quantum")), "{:?}", p.violations);
    }
    // The springy rig's bristles (travel about 14 um) are still seen.
    let s = signals_of(experiment(&hidden("springy-start"), 12));
    let d = diagnose(&s, &[], id.folds).expect("diagnoses");
    assert_eq!(d.verdict, Some(arclab::sim::plant::EffectKind::Presliding));
}

/// "x the floor" cannot compare records or cut-offs: the floor is the noise's filtered
/// acceleration, which grows with the cut-off and with a record's position noise. The
/// residual beyond the floor (`sqrt(r^2 - floor^2)`) is the force the model misses,
/// which does not: on one rig it stays put across cut-offs and records while the floor
/// moves severalfold.
#[test]
fn the_force_beyond_the_floor_compares_cutoffs_and_records_where_the_ratio_cannot() {
    let hidden_stribeck = hidden("sticky-slow");
    let measure_at = |seed: u64, noise_m: f64, cutoff_hz: f64| {
        let mut c = experiment(&hidden_stribeck, seed);
        c.sensor.noise_std_m = noise_m;
        let data = measure(c).expect("experiment runs");
        let s = prepare_measurement(&data, &IdentifyConfig { cutoff_hz, ..IdentifyConfig::default() })
            .expect("prepares");
        diagnose(&s, &[], 5).expect("diagnoses").floor
    };
    let runs: Vec<(String, arclab::identify::diagnosis::floor::NoiseFloor)> = [
        (44, 0.2e-6, 30.0),
        (44, 0.2e-6, 50.0),
        (44, 0.2e-6, 100.0),
        (45, 0.2e-6, 50.0),
        (46, 0.05e-6, 50.0),
        (47, 0.4e-6, 50.0),
    ]
    .iter()
    .map(|&(seed, noise, fc)| {
        (format!("seed {seed}, noise {noise:e} m, {fc} Hz"), measure_at(seed, noise, fc))
    })
    .collect();
    for (what, f) in &runs {
        println!(
            "{what}: floor {:.3e} V, ratio {:.2}, beyond {:.3e} V",
            f.force_rms_v, f.ratio, f.beyond_rms_v
        );
    }
    let spread = |g: &dyn Fn(&arclab::identify::diagnosis::floor::NoiseFloor) -> f64| {
        let v: Vec<f64> = runs.iter().map(|(_, f)| g(f)).collect();
        v.iter().copied().fold(f64::MIN, f64::max) / v.iter().copied().fold(f64::MAX, f64::min)
    };
    let (floor, ratio, beyond) =
        (spread(&|f| f.force_rms_v), spread(&|f| f.ratio), spread(&|f| f.beyond_rms_v));
    println!("spread: floor {floor:.2}x, ratio {ratio:.2}x, beyond {beyond:.2}x");
    assert!(floor > 3.0 && ratio > 3.0, "the floor and the ratio move: {floor:.2}x, {ratio:.2}x");
    // (Not exactly: the misfit at the reversals has content above a low cut-off, which
    // the filter takes too: 2.63 mV at 30 Hz against 3.13 mV at 100 Hz on seed 44.)
    assert!(beyond < 1.3, "the force beyond the floor stays put: {beyond:.2}x");
}
