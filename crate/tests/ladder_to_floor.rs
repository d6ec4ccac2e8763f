//! The ladder ends at the noise floor once the true effects are in (issue 18, item 8),
//! on rigs and seeds the identification was not built on: a friction stretch with
//! smooth edges, a payload change at other times and ratios, and LuGre bristles beside
//! a Stribeck excess. Where the catalogue cannot hold the rig's law (a Stribeck curve
//! carried by the bristles themselves, as the paper's LuGre has it) the test states
//! what the diagnosis says instead: both effects named, the misfit left, not a floor.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::diagnosis::diagnose::Status;
use arclab::identify::diagnosis::search::stretch_effect;
use arclab::identify::{diagnose, ladder, prepare_measurement, EffectKind, IdentifyConfig, Param, Signals};
use arclab::math::SignShape;
use arclab::sim::plant::Effect;
use arclab::teach::mysteries::{experiment, measure, presliding};

/// Seeds no identification rule was tuned on.
const SEEDS: [u64; 3] = [61, 73, 88];

fn signals(hidden: &[Effect], seed: u64) -> Signals {
    let data = measure(experiment(hidden, seed)).expect("experiment runs");
    prepare_measurement(&data, &IdentifyConfig::default()).expect("prepares")
}

/// Climbs the ladder (at most four effects); returns the effects added, in order, the
/// model, and the diagnosis of that model.
fn climb(s: &Signals) -> (Vec<EffectKind>, Vec<arclab::identify::ModelEffect>, arclab::identify::Diagnosis) {
    let cfg = IdentifyConfig::default();
    let (rungs, model) = ladder(s, 4, &cfg).expect("climbs");
    let added = rungs.iter().filter_map(|r| r.added).collect();
    let d = diagnose(s, &model, cfg.folds).expect("diagnoses");
    (added, model, d)
}

fn searched(
    model: &[arclab::identify::ModelEffect],
    kind: EffectKind,
    q: &'static arclab::effects::Quantity,
) -> f64 {
    let e = model.iter().find(|e| e.kind() == kind).expect("in the model");
    e.identified()
        .searched()
        .into_iter()
        .find(|(p, _)| *p == Param(q))
        .map(|(_, v)| v)
        .expect("searched value")
}

#[test]
fn a_stretch_with_smooth_edges_is_located_with_its_edges_and_ends_at_the_floor() {
    use arclab::effects::position_friction::{EDGE, END, START};
    let shape = SignShape::Tanh { eps_mps: 1e-4 };
    // (start, length, edge width, extra level) inside the sweep's -50..+50 mm.
    for (start, len, edge, extra) in [(-0.02, 0.04, 0.01, 0.05), (0.005, 0.03, 0.006, 0.04)] {
        let hidden = [Effect::PositionFriction(arclab::effects::PositionFriction {
            start_m: start,
            end_m: start + len,
            edge_m: edge,
            extra_v: extra,
            shape,
        })];
        for seed in SEEDS {
            let what = format!("stretch {start}+{len} m, edges {edge} m, seed {seed}");
            let s = signals(&hidden, seed);
            let (added, model, d) = climb(&s);
            println!("{what}: {added:?} -> {:.2}x the floor", d.floor.ratio);
            assert_eq!(added, [EffectKind::PositionFriction], "{what}");
            assert_eq!(d.status, Status::AtNoiseFloor, "{what}: {:.2}x", d.floor.ratio);
            let (a, b, w) = (
                searched(&model, EffectKind::PositionFriction, &START),
                searched(&model, EffectKind::PositionFriction, &END),
                searched(&model, EffectKind::PositionFriction, &EDGE),
            );
            assert!((a - start).abs() < 5e-4 && (b - start - len).abs() < 5e-4, "{what}: {a} .. {b}");
            assert!((w - edge).abs() < 0.15 * edge, "{what}: edges {w} m");

            // The counterfactual: the same stretch with sharp edges is left above the
            // floor: the edges are what the last step of the ladder adds.
            let cfg = IdentifyConfig::default();
            let sharp = [stretch_effect(EffectKind::PositionFriction, a, b)];
            let ds = diagnose(&s, &sharp, cfg.folds).expect("diagnoses");
            assert!(ds.floor.ratio > 1.5 * d.floor.ratio, "{what}: sharp {:.2}x", ds.floor.ratio);
        }
    }
}

#[test]
fn a_stretch_with_sharp_edges_is_fitted_sharp() {
    use arclab::effects::position_friction::EDGE;
    let shape = SignShape::Tanh { eps_mps: 1e-4 };
    let hidden = [Effect::PositionFriction(arclab::effects::PositionFriction {
        start_m: -0.01,
        end_m: 0.025,
        edge_m: 0.0,
        extra_v: 0.05,
        shape,
    })];
    for seed in [61, 88] {
        let (added, model, d) = climb(&signals(&hidden, seed));
        assert_eq!(added, [EffectKind::PositionFriction], "seed {seed}");
        assert_eq!(d.status, Status::AtNoiseFloor, "seed {seed}");
        let w = searched(&model, EffectKind::PositionFriction, &EDGE);
        assert!(w < 1e-3, "seed {seed}: edges {w} m on a sharp stretch");
    }
}

#[test]
fn a_payload_change_at_other_times_and_ratios_ends_at_the_floor() {
    use arclab::effects::payload::TIME;
    for (time_s, ratio) in [(6.2, 1.3), (12.7, 2.0)] {
        let hidden = [Effect::Payload(arclab::effects::Payload { time_s, mass_ratio: ratio })];
        for seed in SEEDS {
            let what = format!("payload at {time_s} s, ratio {ratio}, seed {seed}");
            let (added, model, d) = climb(&signals(&hidden, seed));
            println!("{what}: {added:?} -> {:.2}x the floor", d.floor.ratio);
            assert_eq!(added, [EffectKind::Payload], "{what}");
            assert_eq!(d.status, Status::AtNoiseFloor, "{what}: {:.2}x", d.floor.ratio);
            let t = searched(&model, EffectKind::Payload, &TIME);
            assert!((t - time_s).abs() < 0.05, "{what}: {t} s");
        }
    }
}

#[test]
fn bristles_beside_a_stribeck_excess_end_at_the_floor() {
    // The model's own form: LuGre bristles on the Coulomb level, a static Stribeck
    // excess beside them. The ladder names Stribeck, then presliding.
    let shape = SignShape::Tanh { eps_mps: 1e-4 };
    let stribeck = |alpha1_v, vs_mps| Effect::Stribeck(arclab::effects::Stribeck { alpha1_v, vs_mps, shape });
    for (sigma0, alpha1, vs) in [(5000.0, 0.08, 0.004), (8000.0, 0.04, 0.003), (20000.0, 0.08, 0.004)] {
        let hidden = [presliding(sigma0), stribeck(alpha1, vs)];
        for seed in SEEDS {
            let what = format!("sigma0 {sigma0}, Stribeck {alpha1} V at {vs} m/s, seed {seed}");
            let (added, _, d) = climb(&signals(&hidden, seed));
            println!("{what}: {added:?} -> {:.2}x the floor", d.floor.ratio);
            assert_eq!(added, [EffectKind::Stribeck, EffectKind::Presliding], "{what}");
            assert_eq!(d.status, Status::AtNoiseFloor, "{what}: {:.2}x", d.floor.ratio);
        }
    }
    // Soft bristles (a 33 um travel) under a Stribeck excess: neither effect explains
    // the residual without the other (presliding alone 7 %, Stribeck alone makes the
    // held-out residual worse), and the ladder takes one effect at a time. Nothing is
    // named, and the diagnosis says so rather than claim the floor: the low-speed
    // band is left.
    let s = signals(&[presliding(3000.0), stribeck(0.06, 0.004)], 61);
    let (added, _, d) = climb(&s);
    assert!(added.is_empty(), "{added:?}");
    assert_eq!(d.status, Status::Unexplained, "{:.2}x", d.floor.ratio);
    assert!(
        d.unexplained.iter().any(|r| r
            .describe_in(arclab::identify::data::measurement::ForceUnit::Volt)
            .starts_with("speeds ")),
        "{:?}",
        d.unexplained
    );
}

#[test]
fn a_stribeck_curve_carried_by_the_bristles_is_named_and_its_misfit_left() {
    // The paper's LuGre: the Stribeck curve is in the bristles' own law
    // (dz/dt = v - |v| sigma0 z / g(v)), which the catalogue's bristles (a Coulomb
    // level) beside a static Stribeck cannot hold. Before the friction laws' searched
    // values were searched again beside each friction candidate, the ladder took
    // presliding and stopped at 4.4x the floor with Stribeck "explaining" -32 %.
    let mut lugre = presliding(3000.0);
    if let Effect::Lugre(l) = &mut lugre {
        l.alpha1_v = 0.06;
        l.vs_mps = 0.004;
    }
    for seed in SEEDS {
        let (mut added, _, d) = climb(&signals(std::slice::from_ref(&lugre), seed));
        println!("carried Stribeck, seed {seed}: {added:?} -> {:.2}x the floor", d.floor.ratio);
        added.sort();
        assert_eq!(added, [EffectKind::Stribeck, EffectKind::Presliding], "seed {seed}");
        // Most of the misfit is gone (the base model was 5.5x the floor)...
        assert!(d.floor.ratio < 2.0, "seed {seed}: {:.2}x", d.floor.ratio);
        // ... and the fit says where the catalogue's form strains: the bristle damping
        // wants to be negative and is held at zero.
        assert!(
            d.fit.violations.iter().any(|v| v.param == Param(&arclab::effects::presliding::SIGMA1)),
            "seed {seed}: {:?}",
            d.fit.violations
        );
    }
}
