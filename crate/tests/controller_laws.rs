//! Each controller against its defining equations and known properties:
//!
//! - `dcarc` is eq. 14-16 sample by sample (a transcription of PAPER.md in this file,
//!   driven by arbitrary measurements), `drc` never adapts, `ac` has no `us2` and no
//!   projection;
//! - `pid`: P is `-kp e`, the derivative is a first-order low-pass of the error rate,
//!   the integral is `-ki sum(e) Ts`, frozen while the amplifier is saturated in the
//!   direction the error pushes (anti-windup) and clamped to its limit; `pid-ff` adds
//!   `m0 yd'' + B0 yd' + Af0 Sf(yd')`;
//! - `arc-lugre`: at steady sliding the observer settles at the LuGre deflection and the
//!   compensation equals the steady friction `g(v) sgn(v) + alpha2 v`; `z^` and `D0^`
//!   stay within their bounds whatever the input.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::control::{
    ArcGains, ArcLugre, ArcLugreGains, ArcMode, Controller, Dcarc, LoopContext, Pid, PidFfGains, PidGains,
};
use arclab::sim::plant::LuGre;
use arclab::sim::sensor::Measurement;
use arclab::sim::trajectory::{Phase, RefSample};
use proptest::prelude::*;

const TS: f64 = 2e-4;

fn ctx(saturation_v: Option<f64>) -> LoopContext {
    LoopContext { sample_period_s: TS, saturation_v }
}

fn meas(k: usize, x_m: f64, v_mps: f64, e_rate_mps: f64) -> Measurement {
    Measurement { t_s: k as f64 * TS, x_m, v_mps, e_rate_mps }
}

fn reference(yd_m: f64, vd_mps: f64, ad_mps2: f64) -> RefSample {
    RefSample { yd_m, vd_mps, ad_mps2, phase: Phase::Moving }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0)
}

/// One sample of the paper's DCARC, transcribed from PAPER.md: returns
/// `(u, [ua, us1, us2, p])` and advances `theta`, except while `|u|` exceeds the
/// amplifier's `limit_v` (this project's anti-windup: adaptation frozen in saturation).
fn dcarc_reference(
    g: &ArcGains,
    theta: &mut [f64; 4],
    m: &Measurement,
    r: &RefSample,
    limit_v: f64,
) -> (f64, [f64; 4]) {
    let e = m.x_m - r.yd_m;
    let p = m.e_rate_mps + g.k1_per_s * e;
    let sf = g.shape.eval(r.vd_mps);
    let phi_d = [-r.ad_mps2, -r.vd_mps, -sf, 1.0];
    // ua = m^ yd'' + B^ yd' + Af^ Sf(yd') - D0^ = -phi_d^T theta^
    let ua = theta[0] * r.ad_mps2 + theta[1] * r.vd_mps + theta[2] * sf - theta[3];
    let us1 = -g.ks1_v_s_per_m * p;
    let us2 = -g.ks2_v_s_per_m * p;
    let u = ua + us1 + us2;
    if u.abs() > limit_v {
        return (u, [ua, us1, us2, p]);
    }
    for i in 0..4 {
        let rate = g.gamma[i] * phi_d[i] * p;
        let stopped =
            (theta[i] >= g.theta_max[i] && rate > 0.0) || (theta[i] <= g.theta_min[i] && rate < 0.0);
        if !stopped {
            theta[i] = (theta[i] + TS * rate).clamp(g.theta_min[i], g.theta_max[i]);
        }
    }
    (ua + us1 + us2, [ua, us1, us2, p])
}

proptest! {
    #[test]
    fn dcarc_is_equations_14_to_16(
        samples in prop::collection::vec(
            (-2e-5f64..2e-5, -0.05f64..0.05, -0.2f64..0.2, -2.5f64..2.5, -50.0f64..50.0),
            1..300,
        ),
        gamma_scale in 0.1f64..1000.0,
        limited in any::<bool>(),
    ) {
        // Large adaptation rates drive estimates onto their bounds, so the projection's
        // stops are exercised too.
        let d = ArcGains::default();
        let g = ArcGains { gamma: d.gamma.map(|x| x * gamma_scale), ..d };
        // With and without an amplifier limit: unlimited, every sample adapts.
        let limit = if limited { 10.0 } else { f64::INFINITY };
        let mut c = Dcarc::new(g, ArcMode::Dcarc, ctx(limited.then_some(10.0)));
        let mut theta = g.theta0;
        for (k, (e, e_rate, yd, vd, ad)) in samples.into_iter().enumerate() {
            let m = meas(k, yd + e, vd + e_rate, e_rate);
            let r = reference(yd, vd, ad);
            let out = c.update(&m, &r);
            let (u, terms) = dcarc_reference(&g, &mut theta, &m, &r, limit);
            prop_assert!(close(out.u_v, u), "sample {k}: u = {} vs eq. 14 {u}", out.u_v);
            for (i, (a, b)) in out.terms.iter().zip(terms.iter()).enumerate() {
                prop_assert!(close(*a, *b), "sample {k}: term {i} = {a} vs {b}");
            }
            for (i, (a, b)) in c.estimates().iter().zip(theta.iter()).enumerate() {
                prop_assert!(close(*a, *b), "sample {k}: theta^{i} = {a} vs eq. 16 {b}");
            }
        }
    }

    #[test]
    fn arc_lugre_estimates_stay_in_bounds(
        samples in prop::collection::vec((-1e-3f64..1e-3, -5.0f64..5.0, -3.0f64..3.0, -100.0f64..100.0), 1..300),
        gamma_z in 0.0f64..100.0,
    ) {
        let g = ArcLugreGains { gamma_d: 1e6, gamma_z, velocity_cutoff_hz: 0.0, ..ArcLugreGains::default() };
        let bound = g.lugre.z_bound_m();
        let mut c = ArcLugre::new(g, ctx(Some(10.0)));
        for (k, (e, v, vd, ad)) in samples.into_iter().enumerate() {
            c.update(&meas(k, e, v, v - vd), &reference(0.0, vd, ad));
            let z = c.z_estimate().expect("observes z");
            prop_assert!(z.abs() <= bound, "z^ = {z:e} outside +-{bound:e}");
            let d0 = c.estimates()[0];
            prop_assert!((g.d0_min_v..=g.d0_max_v).contains(&d0), "D0^ = {d0}");
        }
    }
}

/// Drives a controller with a tracking error `e` and rate `e'` on a reference moving
/// at `vd` with acceleration `ad`, for `n` samples; returns the last output.
fn drive(c: &mut dyn Controller, n: usize, e: f64, e_rate: f64, vd: f64, ad: f64) -> [f64; 5] {
    let mut last = [0.0; 5];
    for k in 0..n {
        let out = c.update(&meas(k, e, vd + e_rate, e_rate), &reference(0.0, vd, ad));
        last = [out.u_v, out.terms[0], out.terms[1], out.terms[2], out.terms[3]];
    }
    last
}

#[test]
fn drc_keeps_its_estimates_and_ac_has_no_robust_term() {
    let g = ArcGains::default();
    let mut drc = Dcarc::new(g, ArcMode::Drc, ctx(None));
    let out = drive(&mut drc, 500, 1e-5, 1e-3, 0.5, 10.0);
    assert_eq!(drc.estimates(), &g.theta0, "drc adapts nothing");
    let p = 1e-3 + g.k1_per_s * 1e-5;
    assert!(close(out[3], -g.ks2_v_s_per_m * p), "drc's us2 = -ks2 p: {}", out[3]);

    // AC: no us2, and no projection: a persistent error walks D0^ past its bound.
    let mut ac = Dcarc::new(g, ArcMode::Ac, ctx(None));
    let out = drive(&mut ac, 5000, 1e-5, 0.0, 0.0, 0.0);
    assert_eq!(out[3], 0.0, "ac has no robust term");
    let d0 = ac.estimates()[3];
    let expected = g.gamma[3] * (g.k1_per_s * 1e-5) * TS * 5000.0;
    assert!(close(d0, expected) && d0 > g.theta_max[3], "ac's D0^ = {d0}, gamma p t = {expected}");
    let mut dcarc = Dcarc::new(g, ArcMode::Dcarc, ctx(None));
    drive(&mut dcarc, 5000, 1e-5, 0.0, 0.0, 0.0);
    assert_eq!(dcarc.estimates()[3], g.theta_max[3], "dcarc's projection stops D0^ at its bound");
}

#[test]
fn pid_terms_are_proportional_filtered_derivative_and_integral() {
    let g = PidGains { integral_limit_v: 1e9, ..PidGains::default() };
    let alpha = (-std::f64::consts::TAU * g.derivative_cutoff_hz * TS).exp();
    let mut c = Pid::new(g, None, ctx(None));
    let (e, e_rate) = (2e-6, 1e-3);
    for n in 1..=40 {
        let out = drive(&mut c, 1, e, e_rate, 0.0, 0.0);
        assert!(close(out[1], -g.kp_v_per_m * e), "P = -kp e");
        let integral = -g.ki_v_per_m_s * e * TS * n as f64;
        assert!(
            (out[2] - integral).abs() <= 1e-9 * integral.abs(),
            "sample {n}: I = {} vs {integral}",
            out[2]
        );
        let d = -g.kd_v_s_per_m * e_rate * (1.0 - alpha.powi(n));
        assert!((out[3] - d).abs() <= 1e-9 * d.abs(), "sample {n}: D = {} vs low-passed {d}", out[3]);
        assert!(close(out[0], out[1] + out[2] + out[3]), "u is the sum of its terms");
    }
}

#[test]
fn pid_integral_is_clamped_and_does_not_wind_up_in_saturation() {
    // A large error saturates the 10 V amplifier at once; the integral must not grow
    // while the command is saturated in the direction the error pushes.
    let g = PidGains { integral_limit_v: 5.0, ..PidGains::default() };
    let mut c = Pid::new(g, None, ctx(Some(10.0)));
    let e = -1e-3; // behind: P = +240 V, far beyond 10 V
    let first = drive(&mut c, 1, e, 0.0, 0.0, 0.0);
    let later = drive(&mut c, 2000, e, 0.0, 0.0, 0.0);
    assert!(first[0] > 10.0, "saturating command {}", first[0]);
    assert_eq!(later[2], first[2], "integral frozen in saturation: {} -> {}", first[2], later[2]);
    // Unsaturated, the integral grows but stops at its limit.
    let mut free = Pid::new(g, None, ctx(None));
    let out = drive(&mut free, 20_000, -1e-5, 0.0, 0.0, 0.0);
    assert!(close(out[2], g.integral_limit_v), "integral term clamped at {}: {}", g.integral_limit_v, out[2]);
    // An error of the other sign unwinds it at once (no stored excess).
    let back = drive(&mut free, 1, 1e-5, 0.0, 0.0, 0.0);
    assert!(back[2] < g.integral_limit_v, "unwinds immediately: {}", back[2]);
}

#[test]
fn pid_ff_adds_the_nominal_model_of_the_reference() {
    let g = PidFfGains::default();
    let mut c = Pid::new(g.pid, Some(g), ctx(None));
    let (vd, ad) = (0.8, -12.0);
    let out = drive(&mut c, 1, 0.0, 0.0, vd, ad);
    let ff = g.ff_mass_v_s2_per_m * ad + g.ff_viscous_v_s_per_m * vd + g.ff_coulomb_v * g.shape.eval(vd);
    assert!(close(out[4], ff), "FF = {} vs m0 yd'' + B0 yd' + Af0 Sf(yd') = {ff}", out[4]);
    assert!(close(out[0], ff), "with zero error u is the feed-forward: {}", out[0]);
}

#[test]
fn arc_lugre_compensates_steady_friction_at_steady_sliding() {
    // On the reference (e = e' = 0, so p = 0: no feedback, no adaptation) at constant
    // velocity, the observer settles at z_ss = sgn(v) g(v)/sigma0 and
    // [1 - sigma1|v|/g] sigma0 z_ss + (sigma1 + alpha2) v = g(v) sgn(v) + alpha2 v.
    for lugre in
        [LuGre::paper(), LuGre { damping: arclab::sim::plant::BristleDamping::Constant, ..LuGre::paper() }]
    {
        let g = ArcLugreGains { lugre, ..ArcLugreGains::default() };
        for v in [-0.5, -0.003, 0.0005, 0.002, 0.02, 2.0] {
            let mut c = ArcLugre::new(g, ctx(Some(10.0)));
            let out = drive(&mut c, 20_000, 0.0, 0.0, v, 0.0);
            let z = c.z_estimate().expect("observes z");
            let z_ss = lugre.z_steady_m(v);
            assert!((z - z_ss).abs() <= 1e-9 * z_ss.abs(), "v = {v}: z^ = {z:e}, z_ss = {z_ss:e}");
            let ua = out[1];
            let friction = lugre.steady_force(v);
            assert!(
                (ua - friction).abs() <= 1e-9 * friction.abs(),
                "v = {v}: ua = {ua} V, g(v) sgn(v) + alpha2 v = {friction} V"
            );
            assert_eq!(c.estimates()[0], g.d0_initial_v, "p = 0: D0^ does not move");
        }
    }
}

#[test]
fn pid_defaults_follow_the_stated_rule() {
    use arclab::sim::control::{PidGains, PID_INTEGRAL_CORNER_OF_K1, PID_RULE};
    let arc = arclab::sim::control::ArcGains::default();
    let ks = arc.ks1_v_s_per_m + arc.ks2_v_s_per_m;
    let rule = PidGains::same_bandwidth(arc.k1_per_s, ks);
    assert_eq!(PidGains::default(), rule, "PID's defaults are the rule at DCARC's k1 and ks");
    assert_eq!(rule.kp_v_per_m, 240_000.0);
    assert_eq!(rule.kd_v_s_per_m, 600.0);
    // The integral zero ki/kp sits at k1/4 = 100 rad/s.
    assert!((rule.ki_v_per_m_s / rule.kp_v_per_m - PID_INTEGRAL_CORNER_OF_K1 * arc.k1_per_s).abs() < 1e-9);
    let faster = PidGains::same_bandwidth(800.0, 600.0);
    assert_eq!(faster.kp_v_per_m, 2.0 * rule.kp_v_per_m);
    assert_eq!(faster.ki_v_per_m_s, 4.0 * rule.ki_v_per_m_s);
    assert!(PID_RULE.contains("kp = kₛ k₁") && PID_RULE.contains("k₁/4"));
}

/// The run of `controller` on the paper's 2 m/s stage: (e, u) at every sample.
fn run_record(controller: arclab::sim::control::ControllerConfig) -> (Vec<f64>, Vec<f64>) {
    let mut cfg = arclab::teach::presets::config_for("paper-high-speed", "dcarc").expect("preset");
    cfg.controller = controller;
    let mut sim = arclab::sim::run::Simulation::new(cfg).expect("valid");
    sim.run().expect("runs");
    (sim.trace().e_m.clone(), sim.trace().u_v.clone())
}

/// The value at dotted `key` of a JSON object (`gamma.3`), for editing.
fn at<'a>(v: &'a mut serde_json::Value, key: &str) -> &'a mut serde_json::Value {
    key.split('.').fold(v, |node, seg| match seg.parse::<usize>() {
        Ok(i) => &mut node[i],
        Err(_) => &mut node[seg],
    })
}

/// Every gain a controller's law does not use, by the core's own list
/// ([`ControllerKind::unused_gains`], the gains the lab page hides): changed all at once
/// (rates and gains tripled, bounds widened, projection switched), they change nothing,
/// and each gain the law uses (its velocity gain) changes something.
#[test]
fn the_gains_the_page_hides_change_nothing() {
    use arclab::sim::control::{ControllerConfig, ControllerKind};
    let mut checked = 0;
    for kind in ControllerKind::ALL {
        let unused = kind.unused_gains();
        if unused.is_empty() {
            continue;
        }
        let base = ControllerConfig::default_for(kind);
        let mut v = serde_json::to_value(&base).expect("json");
        for key in unused {
            let x = at(&mut v, key);
            *x = match (key.split('.').next(), x.clone()) {
                (_, serde_json::Value::Bool(b)) => serde_json::Value::Bool(!b),
                (Some("theta_min"), serde_json::Value::Number(n)) => {
                    let lo = n.as_f64().expect("number");
                    serde_json::json!(if lo > 0.0 { lo / 10.0 } else { lo - 1.0 })
                }
                (Some("theta_max"), serde_json::Value::Number(n)) => {
                    serde_json::json!(n.as_f64().expect("number") * 3.0 + 1.0)
                }
                (_, serde_json::Value::Number(n)) => serde_json::json!(n.as_f64().expect("number") * 3.0),
                (_, other) => panic!("{kind}: unused {key} is {other}, not a number or a switch"),
            };
        }
        let hidden: ControllerConfig = serde_json::from_value(v).expect("a valid configuration");
        assert_ne!(hidden, base, "{kind}: the unused gains were changed");
        assert_eq!(run_record(base.clone()), run_record(hidden), "{kind}: {unused:?} change nothing");

        let gain = kind.velocity_gain().expect("a feedback controller");
        let mut v = serde_json::to_value(&base).expect("json");
        let x = at(&mut v, gain.keys[0]);
        *x = serde_json::json!(x.as_f64().expect("number") * 3.0);
        let shown: ControllerConfig = serde_json::from_value(v).expect("valid");
        assert_ne!(run_record(base.clone()), run_record(shown), "{kind}: {} acts", gain.keys[0]);
        checked += 1;
    }
    assert_eq!(checked, 2, "AC and DRC each leave part of DCARC's gains unused");
}
