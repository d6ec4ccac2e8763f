//! Cogging and ripple are periodic in position with their pitch; ripple scales with the
//! input; the offset is constant.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::plant::{Effect, EffectState, ForceInput, Harmonic};
use proptest::prelude::*;

fn force(e: &Effect, x_m: f64, u_v: f64) -> f64 {
    let mut st = e.initial_state(2e-4);
    let inp = ForceInput { t_s: 0.0, x_m, v_mps: 0.3, u_v, h_s: 1e-5, inv_h: 1e5 };
    e.force_v(&mut st, &inp, 0.0)
}

fn cogging(pitch_m: f64) -> Effect {
    Effect::Cogging(arclab::effects::Cogging {
        pitch_m,
        harmonics: vec![
            Harmonic { amplitude: 0.08, phase_rad: 0.3 },
            Harmonic { amplitude: 0.02, phase_rad: -1.0 },
        ],
    })
}

proptest! {
    #[test]
    fn cogging_is_periodic_in_its_pitch(x in -0.25f64..0.25, pitch in 0.005f64..0.05, k in 1i32..5) {
        let e = cogging(pitch);
        let a = force(&e, x, 0.0);
        let b = force(&e, x + k as f64 * pitch, 0.0);
        prop_assert!((a - b).abs() < 1e-9, "F({x}) = {a}, F(x + {k} pitch) = {b}");
    }

    #[test]
    fn ripple_is_periodic_and_proportional_to_input(x in -0.25f64..0.25, u in -10.0f64..10.0) {
        let e = Effect::Ripple(arclab::effects::Ripple { pitch_m: 0.024, harmonics: vec![Harmonic { amplitude: 0.03, phase_rad: 0.0 }] });
        let a = force(&e, x, u);
        prop_assert!((a - force(&e, x + 0.024, u)).abs() < 1e-9);
        prop_assert!((force(&e, x, 2.0 * u) - 2.0 * a).abs() < 1e-12);
    }
}

#[test]
fn cogging_has_the_amplitude_of_its_harmonic_and_no_mean() {
    let e = Effect::Cogging(arclab::effects::Cogging {
        pitch_m: 0.024,
        harmonics: vec![Harmonic { amplitude: 0.08, phase_rad: 0.0 }],
    });
    let n = 2400;
    let xs: Vec<f64> = (0..n).map(|i| i as f64 * 0.024 / n as f64).collect();
    let f: Vec<f64> = xs.iter().map(|x| force(&e, *x, 0.0)).collect();
    let max = f.iter().cloned().fold(f64::MIN, f64::max);
    let mean = f.iter().sum::<f64>() / n as f64;
    assert!((max - 0.08).abs() < 1e-6, "peak {max}");
    assert!(mean.abs() < 1e-12, "mean {mean}");
}

#[test]
fn offset_is_constant_and_friction_opposes_motion() {
    let off = Effect::Offset(arclab::effects::Offset { offset_v: 0.05 });
    assert_eq!(force(&off, 0.1, 3.0), 0.05);
    assert_eq!(force(&off, -0.2, -3.0), 0.05);
    let mut st = EffectState::None;
    for e in [Effect::typical("viscous"), Effect::typical("coulomb"), Effect::typical("stribeck")] {
        let e = e.expect("known effect");
        for v in [-1.0, -1e-3, 1e-3, 1.0] {
            let inp = ForceInput { t_s: 0.0, x_m: 0.0, v_mps: v, u_v: 0.0, h_s: 1e-5, inv_h: 1e5 };
            let f = e.force_v(&mut st, &inp, 0.0);
            // The Stribeck excess has decayed to nothing at 1 m/s (vs = 2.2 mm/s).
            let vanished = e.name() == "stribeck" && v.abs() > 0.1;
            assert!(
                f * v < 0.0 || (vanished && f == 0.0),
                "{} at v = {v}: force {f} must oppose motion",
                e.name()
            );
        }
    }
}
