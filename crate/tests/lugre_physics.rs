//! The LuGre model against its known properties: steady sliding friction equals
//! `g(v) sgn(v) + alpha2 v`; a small force at rest deflects the bristles by about
//! `u/sigma0` without sliding; above break-away the stage slides; the exact bristle
//! update never leaves `|z| <= (alpha0+alpha1)/sigma0`, whatever the step.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::plant::{BristleDamping, Effect, LuGre, Plant, Rig, StribeckForm};
use proptest::prelude::*;

fn variants() -> Vec<LuGre> {
    let base = LuGre::paper();
    vec![
        base,
        LuGre { damping: BristleDamping::Constant, ..base },
        LuGre { stribeck: StribeckForm::Gaussian, ..base },
    ]
}

#[test]
fn steady_sliding_force_is_the_stribeck_curve() {
    for l in variants() {
        for v in [-2.0, -0.1, -0.0022, -1e-4, 2e-5, 0.0005, 0.0022, 0.05, 1.0, 3.0] {
            // Slide for 100 time constants g/(sigma0 |v|) of the bristle; the update is
            // exact, so the step only sets the resolution of the transient.
            let tc = l.g(v) / (l.sigma0_v_per_m * f64::abs(v));
            let h = tc / 20.0;
            let mut z = 0.0;
            let mut f = 0.0;
            for _ in 0..2000 {
                let z1 = l.step_z(z, v, h);
                f = l.force_over_step(z, z1, v, h);
                z = z1;
            }
            let expected = v.signum() * (l.alpha0_v + l.alpha1_v * l.stribeck.decay(v, l.vs_mps))
                + l.alpha2_v_s_per_m * v;
            let rel = (f - expected).abs() / expected.abs();
            assert!(rel < 1e-6, "{:?} v = {v}: f = {f}, g sgn + a2 v = {expected}, rel {rel:e}", l.damping);
            assert!((l.steady_force(v) - expected).abs() <= 1e-15 * expected.abs());
        }
    }
}

/// Open-loop plant with only LuGre friction and no amplifier limit.
fn lugre_plant(l: LuGre) -> Plant {
    let rig = Rig {
        mass_v_s2_per_m: 0.12,
        effects: vec![Effect::Lugre(l)],
        saturation_v: None,
        current_lag_s: None,
        travel_m: [-1.0, 1.0],
    };
    Plant::new(rig, 0.0, 2e-4).expect("valid rig")
}

fn hold(plant: &mut Plant, u: f64, seconds: f64) {
    let ts = 2e-4;
    let n = (seconds / ts) as usize;
    for k in 0..n {
        plant.advance(u, k as f64 * ts, ts, 8).expect("stays finite and in travel");
    }
}

#[test]
fn small_input_gives_presliding_displacement_u_over_sigma0() {
    for l in variants() {
        for u in [0.005, 0.01, 0.02, -0.02] {
            let mut p = lugre_plant(l);
            hold(&mut p, u, 2.0);
            let x = p.state().x_m;
            let expected = u / l.sigma0_v_per_m;
            assert!(
                (x - expected).abs() <= 0.1 * expected.abs(),
                "{:?}: u = {u} V gives x = {x:e} m, u/sigma0 = {expected:e} m",
                l.damping
            );
            assert!(p.state().v_mps.abs() < 1e-7, "at rest after settling: v = {}", p.state().v_mps);
        }
    }
}

#[test]
fn no_sliding_below_break_away_and_sliding_above() {
    let l = LuGre::paper();
    let breakaway = l.alpha0_v + l.alpha1_v;
    let mut p = lugre_plant(l);
    hold(&mut p, 0.9 * breakaway, 2.0);
    let x1 = p.state().x_m;
    hold(&mut p, 0.9 * breakaway, 2.0);
    let x2 = p.state().x_m;
    // Presliding at 90 % of break-away: a bristle-scale deflection that stops growing.
    let scale = l.z_bound_m() * 3.0;
    assert!(x2 > 0.0 && x2 < scale, "x = {x2:e} m (bristle scale {scale:e} m)");
    assert!((x2 - x1).abs() < 1e-3 * x2, "still creeping: {x1:e} -> {x2:e}");

    let mut p = lugre_plant(l);
    hold(&mut p, 1.1 * breakaway, 0.5);
    assert!(p.state().x_m > 1e-3, "above break-away it slides: x = {}", p.state().x_m);
}

proptest! {
    #[test]
    fn bristle_update_stays_within_its_bound(
        z_frac in -1.0f64..=1.0,
        v in -5.0f64..5.0,
        log_h in -9.0f64..1.0,
        gaussian in any::<bool>(),
    ) {
        let l = LuGre {
            stribeck: if gaussian { StribeckForm::Gaussian } else { StribeckForm::Exponential },
            ..LuGre::paper()
        };
        let bound = l.z_bound_m();
        let h = 10f64.powf(log_h);
        let mut z = z_frac * bound;
        for _ in 0..50 {
            z = l.step_z(z, v, h);
            prop_assert!(z.abs() <= bound * (1.0 + 1e-12), "z = {z:e}, bound {bound:e}");
        }
    }
}
