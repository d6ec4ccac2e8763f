//! Effects that are the same force on the data are reported as such (rank-revealing
//! solve), not fitted as huge opposite values; the advice names an experiment that
//! really separates an offset from a Coulomb asymmetry (one at rest).
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::diagnose;
use arclab::identify::{fit_effects, prepare_measurement, EffectKind, IdentifyConfig, Param, Signals};
use arclab::sim::plant::Effect;
use arclab::teach::mysteries::{experiment, measure, mysteries};

fn signals(name: &str, seed: u64) -> Signals {
    let hidden: Vec<Effect> = mysteries().into_iter().find(|m| m.name == name).expect("ships").hidden;
    let data = measure(experiment(&hidden, seed)).expect("runs");
    prepare_measurement(&data, &IdentifyConfig::default()).expect("prepares")
}

#[test]
fn offset_with_a_coulomb_asymmetry_is_reported_as_collinear() {
    let cfg = IdentifyConfig::default();
    for seed in [2, 17] {
        let s = signals("one-way-street", seed);
        let (_, f) = fit_effects(&s, &["offset", "asymmetry"], &cfg).expect("fits");
        println!("{:?} {:?}", f.collinear, f.params);
        let k = f.collinear.first().expect("the collinearity is reported");
        assert_eq!(
            k.params,
            [Param(&arclab::effects::asymmetry::DELTA_COULOMB), Param(&arclab::effects::offset::OFFSET)]
        );
        assert_eq!(k.dropped, Param(&arclab::effects::asymmetry::DELTA_COULOMB));
        // The force they share is carried by one of them, at its true size (the rig's
        // delta is 0.03 V: u = ... + delta |sgn v|, the input an offset of -0.03 V on
        // the carriage needs).
        assert_eq!(f.params[&Param(&arclab::effects::asymmetry::DELTA_COULOMB)], 0.0);
        assert!((f.params[&Param(&arclab::effects::offset::OFFSET)] + 0.03).abs() < 0.003, "{:?}", f.params);
    }
}

#[test]
fn a_candidate_that_is_the_same_force_as_the_model_is_flagged_and_explains_nothing() {
    let cfg = IdentifyConfig::default();
    let s = signals("uphill", 4);
    let (model, _) = fit_effects(&s, &["offset"], &cfg).expect("fits");
    let d = diagnose(&s, &model, cfg.folds).expect("diagnoses");
    let a =
        d.candidates.iter().find(|c| c.effect == EffectKind::Asymmetry).expect("asymmetry is a candidate");
    assert!(!a.collinear.is_empty(), "{a:?}");
    assert!(a.explained_fraction.abs() < 0.01, "{a:?}");
    assert_ne!(d.verdict, Some(EffectKind::Asymmetry));
}

#[test]
fn the_advice_for_offset_against_asymmetry_is_an_experiment_at_rest() {
    let cfg = IdentifyConfig::default();
    let d = diagnose(&signals("one-way-street", 3), &[], cfg.folds).expect("diagnoses");
    let amb = d.ambiguity.expect("ambiguity reported");
    assert!(amb.contains("same force") && amb.contains("at rest") && amb.contains("steps"), "{amb}");
}

#[test]
fn a_cogging_rig_with_two_equal_forces_in_the_model_still_gets_cogging_at_its_pitch() {
    // Offset and asymmetry (or spring and asymmetry) are one force on a record that never
    // rests: the fit keeps one of them, and the cogging is still found, at the rig's 20 mm.
    let cfg = IdentifyConfig::default();
    for (seed, model) in
        [(5, ["asymmetry", "offset"]), (6, ["offset", "asymmetry"]), (7, ["spring", "asymmetry"])]
    {
        let s = signals("bumpy-road", seed);
        let (effects, f) = fit_effects(&s, &model, &cfg).expect("fits");
        assert!(!f.collinear.is_empty(), "{model:?}: the pair is reported");
        let largest = f.params.values().fold(0.0f64, |a, v| a.max(v.abs()));
        assert!(largest < 1.0, "{model:?}: no huge opposite values: {:?}", f.params);
        let d = diagnose(&s, &effects, cfg.folds).expect("diagnoses");
        assert_eq!(d.verdict, Some(EffectKind::Cogging), "{model:?}");
        let c =
            d.candidates.iter().find(|c| c.effect == EffectKind::Cogging).expect("cogging is a candidate");
        let pitch = c.params[&Param(&arclab::effects::cogging::PITCH)];
        assert!((pitch - 0.02).abs() < 2e-4, "{model:?}: pitch {pitch}");
        assert!(c.explained_fraction > 0.9, "{model:?}: {}", c.explained_fraction);
    }
}
