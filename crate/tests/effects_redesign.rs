//! The one-file-per-effect redesign changed where each force law is written, not the
//! physics: simulations of a rig with each effect (and with all of them), and the
//! identification of the mystery rigs, agree with the record made by the code before the
//! redesign (`tests/fixtures/effects_redesign.json`, made at commit 8581778). The
//! simulator now evaluates `phi(state) . theta`, so a product or a sum may be taken in
//! another order: the simulations agree to [`SIM_TOLERANCE`] of each column's largest
//! value, the fits to 1e-9.
//! Regenerate only for an intended change of physics, with
//! `ARCLAB_BLESS=1 cargo test --release --test effects_redesign`.
//!
//! The fits' part was re-blessed once since (2026-12-18, the simulations' part kept
//! from 8581778), for two intended changes: the payload candidate's column is the
//! step times the measured acceleration filtered afterwards (it used the filtered
//! acceleration and smeared the change: heavy-lunch + payload left 6.41 mV, now 0.490
//! mV; its time grid runs on the unfiltered approximation, the refinement on the
//! filtered column), and the candidate table is sorted by what each explains (Occam's
//! choice no longer moves a simpler candidate to the top; it is said as a rule note).
//! No other candidate's score moved by more than 1e-5 of the residual power except on
//! heavy-lunch, whose residual the payload fix changed, and the payload candidate on
//! rigs without a payload, whose time is arbitrary there (bumpy-road: -618 % before,
//! -518 % now: a step placed where the held-out blocks cannot see it).
//!
//! Both parts were re-blessed on 2026-12-22 (the fits now in today's parameter names)
//! for one intended change of physics: the plant evaluates every force at the middle of
//! its sub-step instead of the start (explicit Euler lagged a viscous force by half a
//! sub-step, which identification saw as a mass lighter by `B h / 2`, 1e-5 of the
//! mystery rigs' mass; `tests/substep_convergence.rs` checks the new step is second
//! order). Before re-blessing, the first difference was the viscous rig's x at row 1:
//! -0.19964013313927725 m before, -0.1996401403124962 m now (3.6e-8 relative).
//!
//! The fits' part was re-blessed on 2026-12-22 again (simulations unchanged, checked
//! equal) for two intended changes of the identification: a friction stretch may have
//! smooth edges, searched from sharp to the stretch's length (the stretch candidate's
//! score moved, at most 1.5e-4 of the residual power: bumpy-road + cogging 5.4e-5 ->
//! -9.1e-5, which moved it below offset, spring and asymmetry in the order; uphill's
//! model now reports `stretch_edge` = 0), and a candidate in the role of a model effect
//! with searched values is scored with those searched again beside it, as the ladder
//! adds it (sticky-slow + stribeck: presliding 2.20 % -> 1.92 %; springy-start +
//! presliding: stribeck 0 -> -0.26 %; droop and ripple beside ripple and cogging by at
//! most 1.7e-4).
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use serde::{Deserialize, Serialize};

use arclab::identify::diagnose;
use arclab::identify::{fit_effects, prepare_measurement, IdentifyConfig};
use arclab::sim::run::simulate;
use arclab::sim::settings::apply_sets;
use arclab::teach::mysteries::mystery_measurement;
use arclab::teach::presets::config_for;

const FIXTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/effects_redesign.json");

/// Each simulated effect's typical instance added by its dotted path (as `--set` does),
/// one rig each, and all of them on one rig.
const RIGS: &[(&str, &[&str])] = &[
    ("viscous", &["rig.viscous.b_v_s_per_m=0.2"]),
    ("coulomb", &["rig.coulomb.af_v=0.1"]),
    ("stribeck", &["rig.stribeck.alpha1_v=0.05"]),
    ("asymmetry", &["rig.asymmetry.delta_v=0.03"]),
    ("viscous-asymmetry", &["rig.viscous-asymmetry.delta_b_v_s_per_m=0.05"]),
    ("spring", &["rig.spring.stiffness_v_per_m=2", "rig.spring.rest_m=-0.1"]),
    ("position-friction", &["rig.position-friction.extra_v=0.06"]),
    ("cogging", &["rig.cogging.pitch_m=0.024", "rig.cogging.harmonics=[{\"amplitude\":0.08,\"phase_rad\":0.3},{\"amplitude\":0.02,\"phase_rad\":-1.0}]"]),
    ("ripple", &["rig.ripple.pitch_m=0.024"]),
    ("offset", &["rig.offset.offset_v=0.05"]),
    ("disturbance", &["rig.disturbance.sine_v=0.1", "rig.disturbance.noise_std_v=0.02"]),
    ("payload", &["rig.payload.time_s=0.2"]),
    ("vibration", &["rig.vibration.amplitude_v=0.1"]),
    (
        "all",
        &[
            "rig.stribeck.alpha1_v=0.05",
            "rig.asymmetry.delta_v=0.03",
            "rig.viscous-asymmetry.delta_b_v_s_per_m=0.05",
            "rig.spring.stiffness_v_per_m=2",
            "rig.position-friction.extra_v=0.06",
            "rig.cogging.pitch_m=0.024",
            "rig.ripple.pitch_m=0.024",
            "rig.offset.offset_v=0.05",
            "rig.disturbance.sine_v=0.1",
            "rig.disturbance.noise_std_v=0.02",
            "rig.payload.time_s=0.2",
            "rig.vibration.amplitude_v=0.1",
        ],
    ),
];

const COLUMNS: &[&str] = &["x", "v", "u", "friction", "disturbance", "e"];

/// How close the simulations stay, relative to each column's largest value: a law now
/// multiplies `phi . theta` where it multiplied its parameters first (the Stribeck
/// excess, `(d sgn) alpha1` for `(alpha1 d) sgn`), a difference of one rounding in the
/// force that the closed loop carries on (measured: 2.3e-12 at most, in the cogging
/// rig's friction; the paper's LuGre rig is bit for bit the same, see golden_record.rs).
const SIM_TOLERANCE: f64 = 1e-10;

/// Every `STRIDE`-th sample is kept.
const STRIDE: usize = 20;

/// The mystery rigs identified, and the effects fitted to each.
const IDENTIFIED: &[(&str, &[&str])] = &[
    ("bumpy-road", &["cogging"]),
    ("uneven-push", &["ripple"]),
    ("heavy-lunch", &["payload"]),
    ("one-way-street", &["asymmetry"]),
    ("sticky-slow", &["stribeck"]),
    ("springy-start", &["presliding"]),
    ("bumpy-uphill", &["cogging", "offset"]),
    ("uphill", &["spring", "position-friction", "delay"]),
];

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct SimRecord {
    rig: String,
    rows: Vec<Vec<f64>>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct FitRecord {
    mystery: String,
    effects: Vec<String>,
    /// The fitted model's held-out residual, in-sample residual, fit percentage.
    figures: Vec<f64>,
    /// Every parameter of the fit, sorted by its name (the record's: as named before the
    /// redesign).
    params: Vec<(String, f64)>,
    verdict: Option<String>,
    /// The diagnosis' candidates: name and explained fraction.
    candidates: Vec<(String, f64)>,
    /// True when `params` are in today's names and signs (blessed since 2026-12-22);
    /// false for 8581778's names, read through [`renamed`].
    #[serde(default)]
    todays_names: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Record {
    sims: Vec<SimRecord>,
    fits: Vec<FitRecord>,
}

fn sim_record(name: &str, sets: &[&str]) -> SimRecord {
    let mut cfg = config_for("paper-high-speed", "pid-ff").expect("preset");
    cfg.duration_s = Some(0.6);
    apply_sets(&mut cfg, sets).expect("edits");
    let (trace, _) = simulate(cfg).expect("runs");
    let cols: Vec<&[f64]> = COLUMNS.iter().map(|c| trace.column(c).expect("column")).collect();
    let rows = (0..trace.len()).step_by(STRIDE).map(|k| cols.iter().map(|c| c[k]).collect()).collect();
    SimRecord { rig: name.into(), rows }
}

/// A parameter of the record made before the redesign as the fit names it now, and the
/// sign it now has: the force laws of cogging, ripple and an offset are written for the
/// force on the carriage, so their coefficients are the rig's own (the record held the
/// input-side ones); `None` for a name the redesign dropped (`pitch_m` repeated the
/// periodic effect's own pitch).
fn renamed(old: &str) -> Option<(&'static str, f64)> {
    Some(match old {
        "mass_v_s2_per_m" => ("mass", 1.0),
        "viscous_v_s_per_m" => ("viscous", 1.0),
        "coulomb_v" => ("coulomb", 1.0),
        "amplitude_v" => ("cogging_amplitude", 1.0),
        "cogging_sin_v" => ("cogging_sin", -1.0),
        "cogging_cos_v" => ("cogging_cos", -1.0),
        "cogging_pitch_m" => ("cogging_pitch", 1.0),
        "fraction" => ("ripple_fraction", 1.0),
        "ripple_sin" => ("ripple_sin", -1.0),
        "ripple_cos" => ("ripple_cos", -1.0),
        "ripple_pitch_m" => ("ripple_pitch", 1.0),
        "mass_ratio" => ("mass_ratio", 1.0),
        "payload_mass_v_s2_per_m" => ("payload_mass", 1.0),
        "time_s" => ("payload_time", 1.0),
        "time_earliest_s" => ("payload_time_earliest", 1.0),
        "time_latest_s" => ("payload_time_latest", 1.0),
        "delta_v" => ("coulomb_asymmetry", 1.0),
        "delta_b_v_s_per_m" => ("viscous_asymmetry", 1.0),
        "coulomb_plus_v" => ("coulomb_plus", 1.0),
        "coulomb_minus_v" => ("coulomb_minus", 1.0),
        "viscous_plus_v_s_per_m" => ("viscous_plus", 1.0),
        "viscous_minus_v_s_per_m" => ("viscous_minus", 1.0),
        "alpha1_v" => ("stribeck_excess", 1.0),
        "vs_mps" => ("stribeck_velocity", 1.0),
        "k_per_m" => ("bristle_k", 1.0),
        "sigma0_v_per_m" => ("sigma0", 1.0),
        "sigma1_v_s_per_m" => ("sigma1", 1.0),
        "offset_v" => ("offset", -1.0),
        "delay_s" => ("delay", 1.0),
        "start_m" => ("stretch_start", 1.0),
        "end_m" => ("stretch_end", 1.0),
        "extra_v" => ("stretch_extra", 1.0),
        "stiffness_v_per_m" => ("stiffness", 1.0),
        "rest_m" => ("spring_rest", 1.0),
        "spring_constant_v" => ("spring_constant", 1.0),
        _ => return None,
    })
}

fn fit_record(mystery: &str, effects: &[&str]) -> FitRecord {
    let m = mystery_measurement(mystery, 1).expect("mystery");
    let id = IdentifyConfig::default();
    let s = prepare_measurement(&m, &id).expect("prepares");
    let (model, fit) = fit_effects(&s, effects, &id).expect("fits");
    let d = diagnose(&s, &model, id.folds).expect("diagnoses");
    let json = serde_json::to_value(&fit.params).expect("params");
    let mut params: Vec<(String, f64)> = json
        .as_object()
        .expect("a map")
        .iter()
        .map(|(k, v)| (k.clone(), v.as_f64().unwrap_or(f64::NAN)))
        .collect();
    params.sort_by(|a, b| a.0.cmp(&b.0));
    FitRecord {
        mystery: mystery.into(),
        effects: effects.iter().map(|e| e.to_string()).collect(),
        figures: vec![fit.heldout_rms, fit.residual_rms, fit.fit_percent],
        params,
        verdict: d.verdict.map(|k| k.to_string()),
        candidates: d.candidates.iter().map(|c| (c.effect.to_string(), c.explained_fraction)).collect(),
        todays_names: true,
    }
}

fn close(a: f64, b: f64, scale: f64, rel: f64) -> bool {
    (a.is_nan() && b.is_nan()) || (a - b).abs() <= rel * scale.max(1e-300)
}

#[test]
fn the_redesign_keeps_every_force_and_every_fit() {
    let record = Record {
        sims: RIGS.iter().map(|(n, s)| sim_record(n, s)).collect(),
        fits: IDENTIFIED.iter().map(|(m, e)| fit_record(m, e)).collect(),
    };
    if std::env::var_os("ARCLAB_BLESS").is_some() {
        std::fs::write(FIXTURE, serde_json::to_string(&record).expect("serialise")).expect("write");
        return;
    }
    let text = std::fs::read_to_string(FIXTURE).expect("fixture exists");
    let old: Record = serde_json::from_str(&text).expect("fixture parses");
    assert_eq!(old.sims.len(), record.sims.len());
    let mut worst = (0.0_f64, String::new());
    for (o, n) in old.sims.iter().zip(&record.sims) {
        assert_eq!(o.rig, n.rig);
        assert_eq!(o.rows.len(), n.rows.len(), "{}", o.rig);
        for (j, col) in COLUMNS.iter().enumerate() {
            let scale = o.rows.iter().map(|r| r[j].abs()).fold(0.0, f64::max).max(1e-300);
            for (k, (ro, rn)) in o.rows.iter().zip(&n.rows).enumerate() {
                let d = (ro[j] - rn[j]).abs() / scale;
                if d > worst.0 {
                    worst = (d, format!("rig {}, column {col}, row {k}", o.rig));
                }
                assert!(
                    close(ro[j], rn[j], scale, SIM_TOLERANCE),
                    "rig {}: column {col} at row {k}: before {} now {}",
                    o.rig,
                    ro[j],
                    rn[j]
                );
            }
        }
    }
    println!("simulations: worst relative difference {:e} ({})", worst.0, worst.1);
    assert_eq!(old.fits.len(), record.fits.len());
    for (o, n) in old.fits.iter().zip(&record.fits) {
        let what = format!("{} + {:?}", o.mystery, o.effects);
        assert_eq!(o.verdict, n.verdict, "{what}");
        for (a, b) in o.figures.iter().zip(&n.figures) {
            assert!(close(*a, *b, a.abs(), 1e-9), "{what}: figures {:?} now {:?}", o.figures, n.figures);
        }
        let mut before: Vec<(String, f64)> = o
            .params
            .iter()
            .filter_map(|(k, v)| match o.todays_names {
                true => Some((k.clone(), *v)),
                false => renamed(k).map(|(name, sign)| (name.to_string(), sign * v)),
            })
            .collect();
        before.sort_by(|a, b| a.0.cmp(&b.0));
        assert_eq!(before.len(), n.params.len(), "{what}: {before:?} now {:?}", n.params);
        for ((ka, a), (kb, b)) in before.iter().zip(&n.params) {
            assert_eq!(ka, kb, "{what}");
            assert!(close(*a, *b, a.abs().max(1e-6), 1e-9), "{what}: {ka} before {a} now {b}");
        }
        // An effect added to the list since the record is a new candidate: the others
        // keep their scores and their order.
        let known: Vec<&(String, f64)> =
            n.candidates.iter().filter(|(e, _)| o.candidates.iter().any(|(k, _)| k == e)).collect();
        assert_eq!(o.candidates.len(), known.len(), "{what}");
        for ((ea, fa), (eb, fb)) in o.candidates.iter().zip(known) {
            assert_eq!(ea, eb, "{what}: candidate order");
            // A share of the residual: the searches of the candidates that explain
            // nothing land a hair apart (the columns now stand in another order).
            assert!(close(*fa, *fb, 1.0, 1e-5), "{what}: {ea} explained {fa} now {fb}");
        }
    }
}
