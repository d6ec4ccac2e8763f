//! The printed 95 % intervals hold the truth: on every mystery rig with its hidden
//! effects fitted, at three seeds, the true value of each parameter whose truth the rig
//! states (the base mass, viscous and Coulomb, the hidden effect's own linear
//! coefficients and its searched values: pitch, Stribeck velocity, payload time) lies inside `value +- interval_95` in at least 90 % of the cases.
//!
//! The seeds (41-43) are not the ones the intervals were studied on (1-3, in
//! `docs/identification.md`). The cases outside are printed, so a drop shows which.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::{fit_effects, prepare_measurement, IdentifyConfig};
use arclab::sim::plant::Effect;
use arclab::teach::mysteries::{experiment, measure, mysteries, MYSTERY_COULOMB_V};

/// The true values the rig states, by parameter key: the base, and each hidden effect's
/// linear coefficients in the fit's parametrisation (a harmonic `A sin(2 pi x / p + phi)`
/// is `A cos(phi)` on the sine column and `A sin(phi)` on the cosine one).
fn truths(hidden: &[Effect]) -> Vec<(&'static str, f64)> {
    let mut t = vec![("mass", 0.2), ("viscous", 0.25)];
    let mut coulomb = MYSTERY_COULOMB_V;
    for e in hidden {
        match e {
            Effect::Offset(o) => t.push(("offset", o.offset_v)),
            Effect::Cogging(c) => {
                let h = &c.harmonics[0];
                t.push(("cogging_sin", h.amplitude * h.phase_rad.cos()));
                t.push(("cogging_cos", h.amplitude * h.phase_rad.sin()));
                t.push(("cogging_pitch", c.pitch_m));
            }
            Effect::Ripple(r) => {
                let h = &r.harmonics[0];
                t.push(("ripple_sin", h.amplitude * h.phase_rad.cos()));
                t.push(("ripple_cos", h.amplitude * h.phase_rad.sin()));
                t.push(("ripple_pitch", r.pitch_m));
            }
            Effect::Asymmetry(a) => {
                t.push(("coulomb_asymmetry", a.delta_v));
                t.push(("viscous_asymmetry", a.delta_b_v_s_per_m));
            }
            Effect::Stribeck(s) => {
                t.push(("stribeck_excess", s.alpha1_v));
                t.push(("stribeck_velocity", s.vs_mps));
            }
            Effect::Payload(p) => t.push(("payload_time", p.time_s)),
            // The presliding rig's Coulomb level is its own (the base's is replaced).
            Effect::Presliding(p) => coulomb = p.coulomb_v,
            _ => {}
        }
    }
    t.push(("coulomb", coulomb));
    t
}

#[test]
fn the_printed_intervals_hold_the_truth_in_at_least_90_percent_of_cases() {
    let cfg = IdentifyConfig::default();
    let (mut inside, mut cases) = (0usize, 0usize);
    let mut outside = Vec::new();
    for m in mysteries() {
        for seed in 41..=43 {
            let data = measure(experiment(&m.hidden, seed)).expect("runs");
            let s = prepare_measurement(&data, &cfg).expect("prepares");
            let (_, fit) = fit_effects(&s, m.answer, &cfg).expect("fits");
            for (key, truth) in truths(&m.hidden) {
                let Some((p, value)) = fit.params.iter().find(|(p, _)| p.key() == key) else { continue };
                let Some(half) = fit.interval_95.get(p) else { continue };
                assert!(half.is_finite() && *half > 0.0, "{} seed {seed}: {key} interval {half}", m.name);
                cases += 1;
                if (value - truth).abs() <= *half {
                    inside += 1;
                } else {
                    outside.push(format!(
                        "{} seed {seed}: {key} {value:.7} +- {half:.2e} (truth {truth}, {:.2} half-widths off)",
                        m.name,
                        (value - truth).abs() / half
                    ));
                }
            }
        }
    }
    let share = inside as f64 / cases as f64;
    println!("{inside} of {cases} inside ({:.1} %); outside:\n{}", 100.0 * share, outside.join("\n"));
    assert!(cases >= 100, "only {cases} cases with a stated truth and an interval");
    assert!(share >= 0.90, "{inside} of {cases} inside ({:.1} %):\n{}", 100.0 * share, outside.join("\n"));
}
