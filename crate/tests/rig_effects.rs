//! The rig's other effects against known properties: the static friction laws add up to
//! the Stribeck curve, asymmetry splits the Coulomb level by direction, a payload
//! changes the acceleration a given force produces, a disturbance step and sine act as
//! configured, and carriage vibration at rest moves the stage as the bristles' damped
//! spring predicts (about 1 um for the typical setting, as the paper reports).
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::math::SignShape;
use arclab::sim::plant::{Disturbance, Effect, EffectState, ForceInput, LuGre, Plant, Rig};

/// Force of a stateless effect at velocity `v` [m/s], time `t` [s] (input 0).
fn force_at(e: &Effect, v_mps: f64, t_s: f64) -> f64 {
    let mut st = EffectState::None;
    let inp = ForceInput { t_s, x_m: 0.0, v_mps, u_v: 0.0, h_s: 1e-5, inv_h: 1e5 };
    e.force_v(&mut st, &inp, 0.0)
}

/// A rig with only `effects`, no amplifier limit, a long travel.
fn rig(effects: Vec<Effect>) -> Rig {
    Rig { effects, saturation_v: None, current_lag_s: None, travel_m: [-10.0, 10.0], ..Rig::paper() }
}

#[test]
fn static_laws_add_up_to_the_stribeck_curve() {
    // coulomb + stribeck + viscous with the paper's values, against LuGre's steady
    // sliding force g(v) sgn(v) + alpha2 v; the smooth sign is exact to 1e-12 once
    // |v| > 30 eps.
    let eps = 1e-6;
    let shape = SignShape::Tanh { eps_mps: eps };
    let l = LuGre::paper();
    let laws = [
        Effect::Coulomb(arclab::effects::Coulomb { af_v: l.alpha0_v, shape }),
        Effect::Stribeck(arclab::effects::Stribeck { alpha1_v: l.alpha1_v, vs_mps: l.vs_mps, shape }),
        Effect::Viscous(arclab::effects::Viscous { b_v_s_per_m: l.alpha2_v_s_per_m }),
    ];
    for v in [-1.5, -0.01, -0.0022, -1e-4, 1e-4, 0.0005, 0.0022, 0.05, 2.0] {
        let friction: f64 = laws.iter().map(|e| -force_at(e, v, 0.0)).sum();
        let expected = l.steady_force(v);
        assert!(
            (friction - expected).abs() <= 1e-12 * expected.abs().max(1.0),
            "v = {v}: static laws {friction} V, g(v) sgn(v) + alpha2 v = {expected} V"
        );
    }
    // Stiction: just above zero speed (10 eps, 0.5 % of vs) the curve starts near
    // alpha0 + alpha1 (short of it by alpha1 (1 - e^-0.0045) = 0.4 mV).
    let at_start: f64 = laws.iter().map(|e| -force_at(e, 10.0 * eps, 0.0)).sum();
    assert!((at_start - (l.alpha0_v + l.alpha1_v)).abs() < 5e-4, "break-away level {at_start}");
}

#[test]
fn asymmetry_splits_the_coulomb_level_by_direction() {
    let shape = SignShape::Tanh { eps_mps: 1e-6 };
    let (af, delta) = (0.15, 0.02);
    let laws = [
        Effect::Coulomb(arclab::effects::Coulomb { af_v: af, shape }),
        Effect::Asymmetry(arclab::effects::Asymmetry { delta_v: delta, shape, delta_b_v_s_per_m: 0.0 }),
    ];
    let level = |v: f64| -> f64 { laws.iter().map(|e| -force_at(e, v, 0.0)).sum::<f64>().abs() };
    assert!((level(0.3) - (af + delta)).abs() < 1e-12, "+x: {}", level(0.3));
    assert!((level(-0.3) - (af - delta)).abs() < 1e-12, "-x: {}", level(-0.3));
}

#[test]
fn payload_changes_the_acceleration_of_a_force_at_its_time() {
    let m = 0.12;
    let rig = Rig {
        mass_v_s2_per_m: m,
        ..rig(vec![Effect::Payload(arclab::effects::Payload { time_s: 0.05, mass_ratio: 2.0 })])
    };
    let ts = 2e-4;
    let mut plant = Plant::new(rig, 0.0, ts).expect("valid rig");
    let u = 0.6;
    for k in 0..500 {
        let t = k as f64 * ts;
        plant.advance(u, t, ts, 16).expect("runs");
        let a = plant.state().a_mps2;
        let expected = if t + ts <= 0.05 {
            u / m
        } else if t >= 0.05 {
            u / (2.0 * m)
        } else {
            continue;
        };
        assert!((a - expected).abs() < 1e-9 * expected, "t = {t}: a = {a}, u/m = {expected}");
    }
}

#[test]
fn disturbance_step_and_sine_act_as_configured() {
    let d = Disturbance {
        step_time_s: 0.5,
        step_v: 0.2,
        sine_v: 0.05,
        sine_freq_hz: 10.0,
        ..Disturbance::default()
    };
    let e = Effect::Disturbance(d);
    assert_eq!(force_at(&e, 0.0, 0.0), 0.0);
    assert!((force_at(&e, 0.0, 0.025) - 0.05).abs() < 1e-12, "sine peak a quarter period in");
    assert!((force_at(&e, 0.0, 0.5) - 0.2).abs() < 1e-12, "step at its time");
    assert!((force_at(&e, 0.0, 0.575) - 0.15).abs() < 1e-12, "step plus sine trough");
    assert!(!e.is_friction(), "a disturbance is part of D, not of f");
}

/// Half the peak-to-peak displacement [m] of the carriage at zero input over the last
/// half of 8 s, with vibration `amplitude_v` at `freq_hz` on the paper's LuGre rig.
fn vibration_at_rest(amplitude_v: f64, freq_hz: f64) -> f64 {
    let mut r = Rig::paper();
    r.effects.push(Effect::Vibration(arclab::effects::Vibration { amplitude_v, freq_hz }));
    let ts = 2e-4;
    let mut plant = Plant::new(r, 0.0, ts).expect("valid rig");
    let n = (8.0 / ts) as usize;
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    for k in 0..n {
        plant.advance(0.0, k as f64 * ts, ts, 16).expect("stays at rest");
        if k > n / 2 {
            let x = plant.state().x_m;
            lo = lo.min(x);
            hi = hi.max(x);
        }
    }
    0.5 * (hi - lo)
}

#[test]
fn vibration_at_rest_is_the_bristles_damped_spring() {
    // Presliding is linear for small deflections: X/F = 1/(sigma0 - m w^2 + j sigma1(0) w).
    let l = LuGre::paper();
    let m = Rig::paper().mass_v_s2_per_m;
    for (amp, f) in [(0.007, 0.2), (0.007, 1.0), (0.05, 5.0), (0.15, 20.0)] {
        let w = std::f64::consts::TAU * f;
        let (re, im) = (l.sigma0_v_per_m - m * w * w, l.sigma1(0.0) * w);
        let expected = amp / (re * re + im * im).sqrt();
        let got = vibration_at_rest(amp, f);
        assert!(
            (got - expected).abs() <= 0.05 * expected,
            "{amp} V at {f} Hz: {got:e} m, damped spring {expected:e} m"
        );
    }
    // The typical setting reproduces the paper's "about 1 um at zero input".
    let Effect::Vibration(arclab::effects::Vibration { amplitude_v, freq_hz }) =
        Effect::typical("vibration").expect("known")
    else {
        panic!("typical vibration is a vibration");
    };
    let x = vibration_at_rest(amplitude_v, freq_hz);
    assert!((0.8e-6..=1.2e-6).contains(&x), "typical vibration moves the carriage {x:e} m");
}
