//! The words of a diagnosis follow its numbers: each test flips or moves a hidden effect
//! in a simulated rig (the mystery rigs' sweep, -50 to +50 mm) and checks that the
//! sentences saying where the residual sits change with it: friction raised or lowered
//! on a stretch with the sign of the fitted extra level, a spring's rest position
//! printed when it lies on the travel and a slope plus a constant when it lies far
//! outside, a Stribeck band that moves with the Stribeck velocity, and a share of the
//! residual "below 10 mm/s" taken over the fitted samples only.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::effects::{value_of, Quantity};
use arclab::identify::data::measurement::ForceUnit;
use arclab::identify::diagnosis::diagnose::explaining;
use arclab::identify::diagnosis::locate::{span, words, REVERSAL_SPEED_MPS};
use arclab::identify::{
    diagnose, prepare_measurement, Diagnosis, EffectKind, IdentifyConfig, Param, Signals,
};
use arclab::math::SignShape;
use arclab::sim::plant::Effect;
use arclab::teach::mysteries::{experiment, measure};

const SEED: u64 = 31;

fn signals(hidden: &[Effect]) -> Signals {
    let data = measure(experiment(hidden, SEED)).expect("experiment runs");
    prepare_measurement(&data, &IdentifyConfig::default()).expect("prepares")
}

fn diagnosed(hidden: &[Effect]) -> (Signals, Diagnosis) {
    let s = signals(hidden);
    let d = diagnose(&s, &[], IdentifyConfig::default().folds).expect("diagnoses");
    (s, d)
}

/// The words of the diagnosis of the base model, judged on the fitted samples' ranges.
fn words_of(s: &Signals, d: &Diagnosis) -> Vec<String> {
    words(s, &d.fit.residual, &explaining(&d.candidates), ForceUnit::Volt)
}

/// A fitted parameter of the candidate `effect`.
fn fitted(d: &Diagnosis, effect: EffectKind, q: &Quantity) -> f64 {
    let c = d.candidates.iter().find(|c| c.effect == effect).expect("the effect is a candidate");
    let params: Vec<(Param, f64)> = c.params.iter().map(|(p, v)| (*p, *v)).collect();
    value_of(&params, q).expect("the parameter is reported")
}

fn one_with<'a>(words: &'a [String], part: &str) -> Option<&'a String> {
    words.iter().find(|w| w.contains(part))
}

#[test]
fn a_stretch_of_more_friction_is_raised_and_one_of_less_is_lowered() {
    use arclab::effects::position_friction::EXTRA;
    let shape = SignShape::Tanh { eps_mps: 1e-4 };
    for extra in [0.04, -0.04] {
        let hidden = [Effect::PositionFriction(arclab::effects::PositionFriction {
            edge_m: 0.0,
            start_m: 0.005,
            end_m: 0.045,
            extra_v: extra,
            shape,
        })];
        let (s, d) = diagnosed(&hidden);
        assert_eq!(d.verdict, Some(EffectKind::PositionFriction), "extra {extra}");
        let e = fitted(&d, EffectKind::PositionFriction, &EXTRA);
        assert_eq!(e > 0.0, extra > 0.0, "the fit finds the sign: extra {extra}, fitted {e}");
        println!("extra {extra}: fitted {e}: {:?} / diagnosis {:?}", words_of(&s, &d), d.regions);
        let (said, not) = if e > 0.0 { ("raised", "lowered") } else { ("lowered", "raised") };
        // Both the diagnosis' own words and those judged on the fitted ranges.
        for w in [words_of(&s, &d), d.regions.clone()] {
            let stretch = one_with(&w, "friction ").expect("the stretch is named");
            assert!(stretch.starts_with(&format!("friction {said} on x from ")), "fitted {e}: {w:?}");
            assert!(!w.iter().any(|x| x.contains(&format!("friction {not}"))), "fitted {e}: {w:?}");
        }
    }
}

#[test]
fn a_spring_resting_on_the_travel_pulls_towards_it_and_one_resting_far_outside_is_a_slope_and_a_constant() {
    use arclab::effects::spring::{CONSTANT, STIFFNESS};
    for rest in [0.01, 0.6] {
        let hidden = [Effect::Spring(arclab::effects::Spring { stiffness_v_per_m: 0.4, rest_m: rest })];
        let (s, d) = diagnosed(&hidden);
        let (k, c) = (fitted(&d, EffectKind::Spring, &STIFFNESS), fitted(&d, EffectKind::Spring, &CONSTANT));
        let on = span(&s, ForceUnit::Volt).expect("fitted samples");
        let fitted_rest = -c / k;
        let w = words_of(&s, &d);
        println!("rest {rest}: k {k} c {c}: {w:?} / diagnosis {:?}", d.regions);
        let rest_words = format!("towards x = {:.1} mm", fitted_rest * 1e3);
        if on.near_travel(fitted_rest) {
            assert!(rest < on.x_max_m, "rest {rest} m fitted at {fitted_rest} m on the travel");
            assert!(one_with(&w, &rest_words).is_some_and(|x| x.contains("inside the travelled")), "{w:?}");
            assert!(one_with(&w, "a force linear in position on this data").is_none(), "{w:?}");
            let spring = d.candidates.iter().find(|c| c.effect == EffectKind::Spring).expect("a candidate");
            assert!(spring.params.iter().any(|(p, _)| p.key() == "spring_rest"), "{:?}", spring.params);
        } else {
            assert!(rest > on.x_max_m + on.travel_m(), "rest {rest} m fitted at {fitted_rest} m");
            let line = one_with(&w, "a force linear in position on this data").expect("the slope is said");
            let (slope, mid) = (ForceUnit::Volt.format(k), ForceUnit::Volt.format(k * on.centre_m() + c));
            assert!(line.contains(&format!("slope k {slope}/m")), "{line}");
            assert!(line.contains(&format!("a constant {mid} at the travel's centre")), "{line}");
            assert!(one_with(&w, "towards x =").is_none(), "no rest position is printed: {w:?}");
            assert!(!line.contains(&format!("{:.1}", fitted_rest * 1e3)), "{line}");
            // Nor is it among the fitted parameters (the table and `fit` print those).
            let spring = d.candidates.iter().find(|c| c.effect == EffectKind::Spring).expect("a candidate");
            assert!(!spring.params.iter().any(|(p, _)| p.key() == "spring_rest"), "{:?}", spring.params);
            // Nor do the diagnosis' own words.
            assert!(one_with(&d.regions, "towards x =").is_none(), "{:?}", d.regions);
        }
    }
}

#[test]
fn the_stribeck_band_moves_with_the_stribeck_velocity() {
    use arclab::effects::stribeck::VELOCITY;
    let shape = SignShape::Tanh { eps_mps: 1e-4 };
    let band = |vs: f64| {
        let hidden = [Effect::Stribeck(arclab::effects::Stribeck { alpha1_v: 0.08, vs_mps: vs, shape })];
        let (s, d) = diagnosed(&hidden);
        let fitted_vs = fitted(&d, EffectKind::Stribeck, &VELOCITY);
        let w = words_of(&s, &d);
        let line =
            one_with(&w, "friction above the Coulomb level at low speed").expect("the band is said").clone();
        let said = format!("falls to a tenth by {:.1} mm/s", 1e3 * fitted_vs * std::f64::consts::LN_10);
        assert!(line.contains(&said), "vs {vs}: fitted {fitted_vs}: {line}");
        println!("vs {vs}: fitted {fitted_vs}: {line}");
        fitted_vs
    };
    let (slow, fast) = (band(0.002), band(0.012));
    assert!(fast > 2.0 * slow, "the band moves with the effect: {slow} -> {fast} m/s");
}

#[test]
fn the_share_below_10_mm_per_s_is_of_the_fitted_samples_only() {
    let shape = SignShape::Tanh { eps_mps: 1e-4 };
    let hidden = [Effect::Stribeck(arclab::effects::Stribeck { alpha1_v: 0.08, vs_mps: 0.002, shape })];
    let (s, d) = diagnosed(&hidden);
    let fitted_idx: Vec<usize> = (0..s.len()).filter(|&k| s.moving[k]).collect();
    assert!(fitted_idx.len() < s.len(), "the record rests: some samples are not fitted");
    let w = words_of(&s, &d);
    println!("{w:?} / diagnosis {:?}", d.regions);
    let line = one_with(&w, "at velocity reversals").expect("the residual sits at reversals").clone();
    let slow = fitted_idx.iter().filter(|&&k| s.v_mps[k].abs() < REVERSAL_SPEED_MPS).count();
    let share =
        format!("in the {:.0} % of them below 10 mm/s", 100.0 * slow as f64 / fitted_idx.len() as f64);
    assert!(line.contains(&share) && line.contains("on the fitted samples"), "{line}");
    // Whatever the residual does at rest (never fitted), the words stay the same.
    let mut r = d.fit.residual.clone();
    let big = 100.0 * r.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    (0..s.len()).filter(|&k| !s.moving[k]).for_each(|k| r[k] = big);
    assert_eq!(words(&s, &r, &explaining(&d.candidates), ForceUnit::Volt), w);
}
