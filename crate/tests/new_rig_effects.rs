//! The effects real stages have, each hidden in a rig whose visible part is not the
//! paper's (m = 0.2, B = 0.25, Af = 0.1), at three seeds and two amplitudes: the
//! diagnosis names it, fits its parameters within the stated tolerance, and once it is
//! in the model the next verdict is none. A viscous asymmetry is named asymmetry, not
//! offset; a cable spring is named spring, not cogging; raised friction on a 40 mm
//! stretch is located to within 5 mm.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::diagnose;
use arclab::identify::{
    fit_effects, prepare_measurement, EffectKind, IdentifyConfig, Param, Params, Signals,
};
use arclab::math::SignShape;
use arclab::sim::plant::Effect;
use arclab::teach::mysteries::{experiment, measure};

const SEEDS: [u64; 3] = [31, 47, 58];

fn signals(hidden: &[Effect], viscous: Option<f64>, seed: u64) -> Signals {
    let mut cfg = experiment(hidden, seed);
    if let Some(b) = viscous {
        for e in &mut cfg.rig.effects {
            if let Effect::Viscous(arclab::effects::Viscous { b_v_s_per_m }) = e {
                *b_v_s_per_m = b;
            }
        }
    }
    let data = measure(cfg).expect("experiment runs");
    prepare_measurement(&data, &IdentifyConfig::default()).expect("prepares")
}

/// Diagnoses, checks the first verdict is `effect`, adds it, checks the next verdict is
/// none; returns the fitted parameters of the model with it.
fn named_then_none(s: &Signals, effect: &str, what: &str) -> Params {
    let cfg = IdentifyConfig::default();
    let d = diagnose(s, &[], cfg.folds).expect("diagnoses");
    let top: Vec<(EffectKind, f64)> = d.candidates.iter().map(|c| (c.effect, c.explained_fraction)).collect();
    assert_eq!(d.verdict.map(|v| v.name()), Some(effect), "{what}: {top:?}");
    let (model, f) = fit_effects(s, &[effect], &cfg).expect("fits");
    let next = diagnose(s, &model, cfg.folds).expect("diagnoses");
    let top: Vec<(EffectKind, f64)> =
        next.candidates.iter().map(|c| (c.effect, c.explained_fraction)).collect();
    println!("{what}: {:?} -> floor ratio {:.2}", f.params, next.floor.ratio);
    assert_eq!(next.verdict, None, "{what}, with {effect}: {top:?}");
    f.params
}

fn within(what: &str, got: f64, truth: f64, tol: f64) {
    assert!((got - truth).abs() <= tol, "{what}: fitted {got}, truth {truth} (tolerance {tol})");
}

#[test]
fn a_viscous_asymmetry_is_named_asymmetry_with_its_four_levels() {
    let shape = SignShape::Tanh { eps_mps: 1e-4 };
    // B+ = r_plus B, B- = r_minus B with B = 0.25; a small Coulomb asymmetry besides.
    for (r_plus, r_minus, delta_v) in [(1.25, 0.8, 0.0), (1.15, 0.9, 0.01)] {
        let b = 0.25;
        let (bp, bm) = (r_plus * b, r_minus * b);
        let hidden = [
            Effect::ViscousAsymmetry(arclab::effects::ViscousAsymmetry {
                delta_b_v_s_per_m: 0.5 * (bp - bm),
            }),
            Effect::Asymmetry(arclab::effects::Asymmetry { delta_v, shape, delta_b_v_s_per_m: 0.0 }),
        ];
        for seed in SEEDS {
            let what = format!("B+ {bp} B- {bm} delta {delta_v} seed {seed}");
            let s = signals(&hidden, Some(0.5 * (bp + bm)), seed);
            let p = named_then_none(&s, "asymmetry", &what);
            within(
                &format!("{what} B+"),
                p[&Param(&arclab::effects::asymmetry::VISCOUS_PLUS)],
                bp,
                0.03 * bp,
            );
            within(
                &format!("{what} B-"),
                p[&Param(&arclab::effects::asymmetry::VISCOUS_MINUS)],
                bm,
                0.03 * bm,
            );
            // In sliding the Coulomb part and an offset are one force: their sum is
            // what the data fix.
            within(
                &format!("{what} Fc+"),
                p[&Param(&arclab::effects::asymmetry::COULOMB_PLUS)],
                0.1 + delta_v,
                0.005,
            );
            within(
                &format!("{what} Fc-"),
                p[&Param(&arclab::effects::asymmetry::COULOMB_MINUS)],
                0.1 - delta_v,
                0.005,
            );
        }
    }
}

#[test]
fn a_cable_spring_is_named_spring_with_its_stiffness_and_rest_position() {
    for (k, rest) in [(0.4, 0.1), (1.2, -0.25)] {
        let hidden = [Effect::Spring(arclab::effects::Spring { stiffness_v_per_m: k, rest_m: rest })];
        for seed in SEEDS {
            let what = format!("k {k} rest {rest} seed {seed}");
            let s = signals(&hidden, None, seed);
            let p = named_then_none(&s, "spring", &what);
            within(&format!("{what} k"), p[&Param(&arclab::effects::spring::STIFFNESS)], k, 0.05 * k);
            // The rest position is a value only on (or near) the travelled x; further
            // out the data show a slope and a constant (issue 18: a rest outside the
            // travel is not printed as a value), whose force at the travel's centre is
            // the spring's there.
            let on = arclab::identify::diagnosis::locate::span(
                &s,
                arclab::identify::data::measurement::ForceUnit::Volt,
            )
            .expect("fitted samples");
            let fitted_rest = p.get(&Param(&arclab::effects::spring::REST));
            if on.near_travel(rest) {
                within(
                    &format!("{what} rest"),
                    *fitted_rest.expect("a rest on the travel is printed"),
                    rest,
                    0.01,
                );
            } else {
                assert!(
                    fitted_rest.is_none(),
                    "{what}: a rest {rest} m off the travel is not a value: {fitted_rest:?}"
                );
                let (fk, fc) = (
                    p[&Param(&arclab::effects::spring::STIFFNESS)],
                    p[&Param(&arclab::effects::spring::CONSTANT)],
                );
                let xc = on.centre_m();
                within(&format!("{what} force at the centre"), fk * xc + fc, k * (xc - rest), 0.002);
            }
        }
    }
}

#[test]
fn friction_raised_on_a_40_mm_stretch_is_located_to_5_mm() {
    let shape = SignShape::Tanh { eps_mps: 1e-4 };
    // The sweep travels from -50 to +50 mm; both stretches lie inside it.
    for (start, extra) in [(-0.03, 0.03), (0.005, 0.06)] {
        let end = start + 0.04;
        let hidden = [Effect::PositionFriction(arclab::effects::PositionFriction {
            edge_m: 0.0,
            start_m: start,
            end_m: end,
            extra_v: extra,
            shape,
        })];
        for seed in SEEDS {
            let what = format!("stretch {start}..{end} extra {extra} seed {seed}");
            let s = signals(&hidden, None, seed);
            let p = named_then_none(&s, "position-friction", &what);
            within(
                &format!("{what} start"),
                p[&Param(&arclab::effects::position_friction::START)],
                start,
                0.005,
            );
            within(&format!("{what} end"), p[&Param(&arclab::effects::position_friction::END)], end, 0.005);
            within(
                &format!("{what} extra"),
                p[&Param(&arclab::effects::position_friction::EXTRA)],
                extra,
                0.15 * extra,
            );
        }
    }
}
