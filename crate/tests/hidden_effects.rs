//! The lab finds a hidden effect by name on data from a rig whose truth holds it:
//! seeded noise, encoder quantisation, closed-loop excitation (a frequency sweep under
//! PID with feed-forward), rig parameters unlike the paper's (m = 0.2, B = 0.25,
//! Af = 0.1). Adding the named effect lowers the held-out residual by at least 40 % or
//! to within 1.2x the noise floor (the base model's residual on the same experiment
//! without the hidden effect), and its fitted parameters match the truth.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::diagnose;
use arclab::identify::{fit_effects, ladder, prepare_measurement, IdentifyConfig, Param, Params, Signals};
use arclab::teach::mysteries::{experiment, measure, mysteries, Mystery};

fn mystery(name: &str) -> Mystery {
    mysteries().into_iter().find(|m| m.name == name).expect("mystery ships")
}

fn signals(m: &Mystery, seed: u64) -> Signals {
    let data = measure(experiment(&m.hidden, seed)).expect("experiment runs");
    prepare_measurement(&data, &IdentifyConfig::default()).expect("prepares")
}

fn noise_floor(seed: u64) -> f64 {
    let cfg = IdentifyConfig::default();
    fit_effects(&signals(&mystery("honest-rig"), seed), &[], &cfg).expect("fits").1.heldout_rms
}

fn within(name: &str, got: f64, truth: f64, rel: f64) {
    assert!(
        (got - truth).abs() <= rel * truth.abs(),
        "{name}: fitted {got}, truth {truth} (tolerance {rel})"
    );
}

/// Diagnoses the named mystery, checks the verdict and the residual drop, returns the
/// fitted parameters of the named effect.
fn solve(name: &str, effect: &str) -> Params {
    let cfg = IdentifyConfig::default();
    let s = signals(&mystery(name), 11);
    let d = diagnose(&s, &[], cfg.folds).expect("diagnoses");
    assert_eq!(d.verdict.map(|v| v.name()), Some(effect), "{name}: candidates {:#?}", d.candidates);
    let (_, after) = fit_effects(&s, &[effect], &cfg).expect("fits");
    let before = d.fit.heldout_rms;
    let floor = noise_floor(11);
    println!("{name}: base {before:e} V -> {:e} V with {effect}; noise floor {floor:e} V", after.heldout_rms);
    assert!(
        after.heldout_rms <= 0.6 * before || after.heldout_rms <= 1.2 * floor,
        "{name}: {before:e} -> {:e} V (floor {floor:e})",
        after.heldout_rms
    );
    let top = d.candidates.iter().find(|c| Some(c.effect) == d.verdict).expect("the verdict is a candidate");
    assert!(top.explained_fraction > 0.4, "{name}: explains {}", top.explained_fraction);
    assert!(!top.explanation.is_empty());
    top.params.iter().map(|(p, v)| (*p, *v)).collect()
}

#[test]
fn cogging_is_found_with_its_pitch_and_amplitude() {
    let p = solve("bumpy-road", "cogging");
    within("pitch_m", p[&Param(&arclab::effects::cogging::PITCH)], 0.02, 0.02);
    within("amplitude_v", p[&Param(&arclab::effects::cogging::AMPLITUDE)], 0.06, 0.10);
}

#[test]
fn ripple_is_found_with_its_pitch_and_fraction() {
    let p = solve("uneven-push", "ripple");
    within("pitch_m", p[&Param(&arclab::effects::ripple::PITCH)], 0.02, 0.02);
    within("fraction", p[&Param(&arclab::effects::ripple::FRACTION)], 0.05, 0.10);
}

#[test]
fn payload_is_found_with_its_time_and_mass_ratio() {
    let p = solve("heavy-lunch", "payload");
    assert!(
        (p[&Param(&arclab::effects::payload::TIME)] - 9.3).abs() <= 0.1,
        "time_s {}",
        p[&Param(&arclab::effects::payload::TIME)]
    );
    // The interval the data allow holds the truth and is short.
    let (lo, hi) =
        (p[&Param(&arclab::effects::payload::EARLIEST)], p[&Param(&arclab::effects::payload::LATEST)]);
    assert!(lo <= 9.3 && 9.3 <= hi && hi - lo < 0.2, "payload between {lo} and {hi} s");
    within("mass_ratio", p[&Param(&arclab::effects::payload::RATIO)], 1.6, 0.10);
}

#[test]
fn offset_is_found_with_its_force() {
    let p = solve("uphill", "offset");
    // The offset pushes along +x, and the fit reports the force on the carriage, as
    // the rig's own offset effect holds it.
    within("offset_v", p[&Param(&arclab::effects::offset::OFFSET)], 0.07, 0.10);
}

#[test]
fn stribeck_is_found_with_its_level_and_velocity() {
    let p = solve("sticky-slow", "stribeck");
    within("alpha1_v", p[&Param(&arclab::effects::stribeck::EXCESS)], 0.08, 0.10);
    within("vs_mps", p[&Param(&arclab::effects::stribeck::VELOCITY)], 0.004, 0.10);
}

#[test]
fn presliding_is_found_with_its_stiffness() {
    let p = solve("springy-start", "presliding");
    within("coulomb_v", p[&arclab::identify::model::catalogue::COULOMB], 0.1, 0.10);
    // The candidate carries the LuGre bristle damping sigma1(v) dz/dt (with the
    // paper's vd); without it the damping force, which adds to the spring force while
    // the bristles deflect, made them look about 11 % stiffer. sigma0 comes out
    // about 5120 (+2.5 %). sigma1 itself (truth 50) is only loosely determined.
    within("sigma0_v_per_m", p[&Param(&arclab::effects::presliding::SIGMA0)], 5000.0, 0.10);
    assert!(
        p[&Param(&arclab::effects::presliding::SIGMA1)] > 0.0,
        "sigma1 {}",
        p[&Param(&arclab::effects::presliding::SIGMA1)]
    );
}

#[test]
fn an_honest_rig_gives_none() {
    let cfg = IdentifyConfig::default();
    for seed in [11, 12] {
        let d = diagnose(&signals(&mystery("honest-rig"), seed), &[], cfg.folds).expect("diagnoses");
        assert_eq!(d.verdict, None, "seed {seed}: {:#?}", d.candidates);
    }
}

#[test]
fn two_hidden_effects_take_two_ladder_steps_larger_first() {
    let cfg = IdentifyConfig::default();
    let s = signals(&mystery("bumpy-uphill"), 11);
    let (rungs, model) = ladder(&s, 4, &cfg).expect("climbs");
    let added: Vec<&str> = rungs.iter().map(|r| r.added.map_or("base", |k| k.name())).collect();
    println!("{rungs:#?}");
    assert_eq!(added, ["base", "cogging", "offset"], "{rungs:#?}");
    assert!(rungs.windows(2).all(|w| w[1].heldout_rms < w[0].heldout_rms), "the error falls at every rung");
    assert!(rungs[2].heldout_rms <= 1.2 * noise_floor(11), "two steps reach the noise floor");
    assert_eq!(model.len(), 2);
}

#[test]
fn offset_and_asymmetry_are_flagged_as_the_same_residual() {
    let cfg = IdentifyConfig::default();
    let d = diagnose(&signals(&mystery("one-way-street"), 11), &[], cfg.folds).expect("diagnoses");
    let amb = d.ambiguity.expect("ambiguity reported");
    assert!(amb.contains("asymmetry") && amb.contains("offset") && amb.contains("+x"), "{amb}");
}

/// The grid: every candidate of the catalogue hidden in the mystery base rig (m = 0.2,
/// B = 0.25, Af = 0.1, not the paper's), at two amplitudes and three seeds. Each cell:
/// the first verdict names it, its key parameter is within the stated tolerance, and
/// with it in the model the next verdict is none. All cells run before the assertion,
/// so a failure lists every failing cell with its numbers. (The three effects of real
/// stages, asymmetry, spring and position-friction, have the same grid in
/// `new_rig_effects.rs`.)
mod grid {
    use super::*;
    use arclab::identify::EffectKind;
    use arclab::math::SignShape;
    use arclab::sim::plant::{Effect, Harmonic};
    use arclab::teach::mysteries::presliding;

    const SEEDS: [u64; 3] = [5, 23, 71];

    /// One cell's effect: the rig's hidden effects (or a current lag), the key
    /// parameter, its truth and the tolerance (absolute).
    struct Cell {
        hidden: Vec<Effect>,
        lag_s: Option<f64>,
        key: Param,
        truth: f64,
        tol: f64,
    }

    fn run(kind: EffectKind, cells: &[Cell]) {
        let cfg = IdentifyConfig::default();
        let mut failures = Vec::new();
        for c in cells {
            for seed in SEEDS {
                let mut sim = experiment(&c.hidden, seed);
                sim.rig.current_lag_s = c.lag_s;
                let data = measure(sim).expect("experiment runs");
                let s = prepare_measurement(&data, &cfg).expect("prepares");
                let d = diagnose(&s, &[], cfg.folds).expect("diagnoses");
                let what = format!("{kind} {} = {} seed {seed}", c.key, c.truth);
                if d.verdict != Some(kind) {
                    let top: Vec<_> =
                        d.candidates.iter().take(3).map(|c| (c.effect, c.explained_fraction)).collect();
                    failures.push(format!("{what}: verdict {:?}, top {top:?}", d.verdict));
                    continue;
                }
                let (model, f) = fit_effects(&s, &[kind.name()], &cfg).expect("fits");
                let got = f.params.get(&c.key).copied().unwrap_or(f64::NAN);
                if (got - c.truth).abs() > c.tol || got.is_nan() {
                    failures.push(format!("{what}: fitted {got} (tolerance {})", c.tol));
                }
                let next = diagnose(&s, &model, cfg.folds).expect("diagnoses");
                if next.verdict.is_some() {
                    failures.push(format!("{what}: next verdict {:?}", next.verdict));
                }
                println!(
                    "{what}: fitted {got}, next {:?}, floor ratio {:.2}",
                    next.verdict, next.floor.ratio
                );
            }
        }
        assert!(failures.is_empty(), "{} failing cells:\n{}", failures.len(), failures.join("\n"));
    }

    fn shape() -> SignShape {
        SignShape::Tanh { eps_mps: 1e-4 }
    }

    #[test]
    fn stribeck() {
        let cells = [0.05, 0.1].map(|a1| Cell {
            hidden: vec![Effect::Stribeck(arclab::effects::Stribeck {
                alpha1_v: a1,
                vs_mps: 0.004,
                shape: shape(),
            })],
            lag_s: None,
            key: Param(&arclab::effects::stribeck::EXCESS),
            truth: a1,
            tol: 0.15 * a1,
        });
        run(EffectKind::Stribeck, &cells);
    }

    #[test]
    fn presliding_bristles() {
        let cells = [4000.0, 12000.0].map(|s0| Cell {
            hidden: vec![presliding(s0)],
            lag_s: None,
            key: Param(&arclab::effects::presliding::SIGMA0),
            truth: s0,
            tol: 0.25 * s0,
        });
        run(EffectKind::Presliding, &cells);
    }

    #[test]
    fn cogging() {
        let cells = [0.03, 0.08].map(|a| Cell {
            hidden: vec![Effect::Cogging(arclab::effects::Cogging {
                pitch_m: 0.016,
                harmonics: vec![Harmonic { amplitude: a, phase_rad: 0.4 }],
            })],
            lag_s: None,
            key: Param(&arclab::effects::cogging::AMPLITUDE),
            truth: a,
            tol: 0.1 * a,
        });
        run(EffectKind::Cogging, &cells);
    }

    #[test]
    fn ripple() {
        let cells = [0.03, 0.06].map(|r| Cell {
            hidden: vec![Effect::Ripple(arclab::effects::Ripple {
                pitch_m: 0.024,
                harmonics: vec![Harmonic { amplitude: r, phase_rad: 1.0 }],
            })],
            lag_s: None,
            key: Param(&arclab::effects::ripple::FRACTION),
            truth: r,
            tol: 0.15 * r,
        });
        run(EffectKind::Ripple, &cells);
    }

    #[test]
    fn payload() {
        let cells = [1.3, 1.8].map(|r| Cell {
            hidden: vec![Effect::Payload(arclab::effects::Payload { time_s: 7.1, mass_ratio: r })],
            lag_s: None,
            key: Param(&arclab::effects::payload::RATIO),
            truth: r,
            tol: 0.1,
        });
        run(EffectKind::Payload, &cells);
    }

    #[test]
    fn offset() {
        // The fit reports the force on the carriage, as the rig holds it.
        let cells = [0.03, 0.08].map(|o| Cell {
            hidden: vec![Effect::Offset(arclab::effects::Offset { offset_v: o })],
            lag_s: None,
            key: Param(&arclab::effects::offset::OFFSET),
            truth: o,
            tol: 0.1 * o,
        });
        run(EffectKind::Offset, &cells);
    }

    #[test]
    fn delay_of_a_slow_current_loop() {
        // A first-order lag tau acts, at the sweep's frequencies, as a delay of tau
        // (0.2 and 0.5 ms: a lag of 1 ms makes the experiment's PID-FF loop unstable).
        let cells = [2e-4, 5e-4].map(|tau| Cell {
            hidden: vec![],
            lag_s: Some(tau),
            key: Param(&arclab::effects::delay::DELAY),
            truth: tau,
            tol: 0.3 * tau,
        });
        run(EffectKind::Delay, &cells);
    }

    #[test]
    fn nothing_hidden_gives_none_at_every_seed() {
        let cfg = IdentifyConfig::default();
        for seed in SEEDS.into_iter().chain([2, 9, 40]) {
            let data = measure(experiment(&[], seed)).expect("experiment runs");
            let s = prepare_measurement(&data, &cfg).expect("prepares");
            let d = diagnose(&s, &[], cfg.folds).expect("diagnoses");
            assert_eq!(d.verdict, None, "seed {seed}: {:#?}", d.candidates.first());
        }
    }
}
