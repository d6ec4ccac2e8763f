//! Every effect of the list against the properties its law must have: so a new effect,
//! added by its file and its line, is checked like the others without a test of its own.

use super::*;
use crate::identify::data::signals::{prepare, Signals};
use crate::identify::model::catalogue::candidate_at;
use crate::identify::model::design::{design, record};
use crate::math::Rng;

/// Instants spread over a stage's range: both directions, near rest and fast.
fn samples() -> Vec<Sample> {
    let mut rng = Rng::new(11);
    (0..200)
        .map(|k| Sample {
            t_s: 0.013 * k as f64,
            x_m: 0.2 * (rng.uniform() - 0.5),
            v_mps: match k % 4 {
                0 => 1e-4 * (rng.uniform() - 0.5),
                1 => 0.01 * (rng.uniform() - 0.5),
                _ => 2.0 * (rng.uniform() - 0.5),
            },
            u_v: 4.0 * (rng.uniform() - 0.5),
        })
        .collect()
}

fn stateless(e: &Effect) -> bool {
    matches!(e.initial_state(2e-4), EffectState::None)
}

#[test]
fn every_effect_is_named_once_and_its_typical_instance_round_trips() {
    let mut names: Vec<&str> = EFFECT_NAMES.to_vec();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), EffectKind::ALL.len(), "a name is listed twice");
    for &k in EffectKind::ALL {
        assert_eq!(EffectKind::parse(k.name()).ok(), Some(k));
        let e = k.typical();
        assert_eq!(e.kind(), k);
        e.validate(&format!("rig.{k}")).unwrap_or_else(|err| panic!("{k}: typical instance invalid: {err}"));
        let json = serde_json::to_value(&e).expect("serialises");
        assert_eq!(json["type"], k.name(), "{k}: the serde tag is the name");
        let back: Effect = serde_json::from_value(json).expect("parses back");
        assert_eq!(back, e, "{k}");
        assert_eq!(serde_json::to_string(&k).expect("kind"), format!("\"{}\"", k.name()));
        assert!(!k.title().is_empty() && !k.physics().is_empty(), "{k}: words");
        assert!(!k.spec().fields.is_empty(), "{k}: nothing to edit");
    }
}

#[test]
fn the_simulator_step_of_a_stateless_effect_is_its_phi_dot_theta() {
    let mass = 0.12;
    for &k in EffectKind::ALL {
        let e = k.typical();
        if !stateless(&e) {
            continue;
        }
        let theta = e.theta_vec(mass);
        assert_eq!(theta.len(), e.theta_len(), "{k}");
        for s in samples() {
            let inp =
                ForceInput { t_s: s.t_s, x_m: s.x_m, v_mps: s.v_mps, u_v: s.u_v, h_s: 1e-5, inv_h: 1e5 };
            let mut st = e.initial_state(2e-4);
            let step = e.step(&mut st, &inp, &theta);
            let mut phi = vec![0.0; theta.len()];
            e.phi(&s, &mut phi);
            let dot: f64 = phi.iter().zip(&theta).map(|(p, t)| p * t).sum();
            assert!(
                (step - dot).abs() <= 1e-12 * dot.abs().max(1.0),
                "{k} at {s:?}: step {step}, phi.theta {dot}"
            );
        }
        // The instance with its own coefficients is itself.
        let again = e.with_theta(&theta, mass);
        let theta2 = again.theta_vec(mass);
        for (a, b) in theta.iter().zip(&theta2) {
            assert!((a - b).abs() <= 1e-12 * a.abs().max(1e-12), "{k}: with_theta does not round-trip");
        }
    }
}

/// A record with reversals, slow and fast stretches and a varying input.
fn signals() -> Signals {
    let dt = 2e-4;
    let n = 15_000;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let x: Vec<f64> = t.iter().map(|t| 0.05 * (std::f64::consts::TAU * (0.4 + 0.3 * t) * t).sin()).collect();
    let u: Vec<f64> = t.iter().map(|t| (3.0 * t).sin() + 0.3 * (41.0 * t).cos()).collect();
    prepare(&t, &u, &x, 50.0).expect("prepares")
}

#[test]
fn the_regressor_columns_are_phi_over_the_record() {
    let s = signals();
    let r = record(&s);
    for &k in EffectKind::ALL {
        let e = k.typical();
        if !stateless(&e) {
            continue;
        }
        let mut cols = Vec::new();
        e.identified().columns(&r, &mut cols);
        let mut slow = Vec::new();
        // The law as it stands, sample by sample.
        e.law_columns(&r, &mut slow);
        assert_eq!(cols.len(), slow.len(), "{k}: column count");
        for (j, (a, b)) in cols.iter().zip(&slow).enumerate() {
            let worst = a.iter().zip(b).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
            assert!(worst < 1e-12, "{k}: column {j} differs from phi by {worst:e}");
        }
    }
}

#[test]
fn every_candidate_is_complete_and_a_fit_recovers_its_coefficients() {
    let s = signals();
    for k in candidates() {
        let c = k.candidate().expect("a candidate");
        for (other, text) in c.lookalikes {
            assert!(other.is_candidate() && !text.is_empty(), "{k}: look-alike {other}");
        }
        let typical = k.typical();
        let values: Vec<f64> = typical.identified().searched().iter().map(|(_, v)| *v).collect();
        let e = candidate_at(k, &values);
        let again: Vec<f64> = e.identified().searched().iter().map(|(_, v)| *v).collect();
        for (a, b) in values.iter().zip(&again) {
            assert!((a - b).abs() <= 1e-12 * a.abs().max(1e-12), "{k}: searched values do not round-trip");
        }
        let n_theta = e.identified().coefficients().len();
        if n_theta == 0 {
            continue;
        }
        // The output is the model's own columns (base and the effect's, filtered where
        // its law needs it) times known coefficients: the fit must give each back under
        // the effect's quantity names.
        let d = design(&s, std::slice::from_ref(&e));
        let base = [0.2, 0.25, 0.1];
        let mut want = std::collections::BTreeMap::new();
        let mut y = vec![0.0; s.len()];
        let mut j = 0;
        for (name, (col, owner)) in d.names.iter().zip(d.cols.iter().zip(&d.owners)) {
            let t = match owner {
                None => base[want.len().min(2)],
                Some(_) => {
                    j += 1;
                    0.05 * j as f64
                }
            };
            want.insert(*name, t);
            y.iter_mut().zip(col).for_each(|(y, c)| *y += t * c);
        }
        let refs: Vec<&[f64]> = d.cols.iter().map(Vec::as_slice).collect();
        let lin = crate::identify::model::lsq::fit_masked(&refs, &y, Some(&s.moving), 2).expect("fits");
        let f: std::collections::BTreeMap<Param, f64> = d.names.iter().copied().zip(lin.coef).collect();
        let truth: Vec<f64> = e.identified().coefficients().iter().map(|q| want[&Param(q)]).collect();
        let owned: Vec<f64> = e.identified().coefficients().iter().map(|q| f[&Param(q)]).collect();
        for (j, (got, want)) in owned.iter().zip(&truth).enumerate() {
            assert!((got - want).abs() < 1e-6 * want, "{k}: coefficient {j} fitted {got}, true {want}");
        }
    }
}
