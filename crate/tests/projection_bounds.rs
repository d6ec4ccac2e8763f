//! Projection keeps every estimate in [min, max] for arbitrary updates, both for the
//! bare operator and for DCARC driven by arbitrary measurements and references.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::control::projection::{proj_rate, project_step};
use arclab::sim::control::{ArcGains, ArcMode, Controller, Dcarc, LoopContext};
use arclab::sim::sensor::Measurement;
use arclab::sim::trajectory::{Phase, RefSample};
use nalgebra::Vector4;
use proptest::prelude::*;

fn finite_or_wild() -> impl Strategy<Value = f64> {
    prop_oneof![-1e3f64..1e3, -1e12f64..1e12, Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY),]
}

proptest! {
    #[test]
    fn project_step_stays_in_bounds(
        lo in prop::array::uniform4(-10.0f64..0.0),
        width in prop::array::uniform4(0.0f64..10.0),
        frac in prop::array::uniform4(0.0f64..=1.0),
        taus in prop::collection::vec(prop::array::uniform4(finite_or_wild()), 1..40),
        dt in 1e-6f64..1.0,
    ) {
        let min = Vector4::from(lo);
        let max = Vector4::from([lo[0] + width[0], lo[1] + width[1], lo[2] + width[2], lo[3] + width[3]]);
        let mut theta = Vector4::from([
            lo[0] + frac[0] * width[0], lo[1] + frac[1] * width[1],
            lo[2] + frac[2] * width[2], lo[3] + frac[3] * width[3],
        ]);
        for tau in taus {
            project_step(&mut theta, &Vector4::from(tau), dt, &min, &max);
            for i in 0..4 {
                prop_assert!(theta[i] >= min[i] && theta[i] <= max[i], "theta[{i}] = {} outside [{}, {}]", theta[i], min[i], max[i]);
            }
        }
    }

    #[test]
    fn projection_stops_only_outward_updates(theta in -1.0f64..1.0, tau in -5.0f64..5.0) {
        let r = proj_rate(theta, tau, -1.0, 1.0);
        prop_assert_eq!(r, tau);
        prop_assert_eq!(proj_rate(1.0, tau.abs(), -1.0, 1.0), 0.0);
        prop_assert_eq!(proj_rate(-1.0, -tau.abs(), -1.0, 1.0), 0.0);
        prop_assert_eq!(proj_rate(1.0, -tau.abs(), -1.0, 1.0), -tau.abs());
    }

    #[test]
    fn dcarc_estimates_stay_in_bounds(
        samples in prop::collection::vec((finite_or_wild(), finite_or_wild(), -3.0f64..3.0, -100.0f64..100.0), 1..200),
    ) {
        let g = ArcGains { gamma: [1e4, 1e4, 1e4, 1e6], ..ArcGains::default() };
        let mut c = Dcarc::new(g, ArcMode::Dcarc, LoopContext { sample_period_s: 2e-4, saturation_v: Some(10.0) });
        for (k, (x, v, vd, ad)) in samples.into_iter().enumerate() {
            let meas = Measurement { t_s: k as f64 * 2e-4, x_m: x, v_mps: v, e_rate_mps: v - vd };
            let r = RefSample { yd_m: 0.0, vd_mps: vd, ad_mps2: ad, phase: Phase::Moving };
            c.update(&meas, &r);
            for (i, th) in c.estimates().iter().enumerate() {
                prop_assert!(*th >= g.theta_min[i] && *th <= g.theta_max[i], "estimate {i} = {th}");
            }
        }
    }
}

/// The projection switch (`projection: false`) on the drift case of the lesson
/// `projection-drift`: a 0.5 ms current-loop lag the model does not hold, on a 2 Hz sine
/// with Gamma_m = 100. Without projection m^ is driven through its lower bound to a
/// negative mass; with it every estimate stays in its bounds at every sample, and the
/// error is smaller. The default (`projection` absent from the JSON) is `true`.
#[test]
fn without_projection_the_drift_case_leaves_the_bounds_and_with_it_stays_bounded() {
    use arclab::sim::control::ControllerConfig;
    use arclab::teach::lesson_list::lesson;
    let l = lesson("projection-drift").expect("lesson");
    let [with, without] = l.configs().expect("configs");
    let (ControllerConfig::Dcarc(gw), ControllerConfig::Dcarc(go)) =
        (with.controller.clone(), without.controller.clone())
    else {
        panic!("both slots run DCARC");
    };
    assert!(gw.projection && !go.projection, "A projects, B does not");
    assert_eq!(ArcGains { projection: true, ..go }, gw, "the slots differ by the switch only");
    let run = |cfg: arclab::sim::run::SimConfig| arclab::sim::run::simulate(cfg).expect("runs");
    let (tw, mw) = run(with);
    let (to, mo) = run(without);
    for (k, col) in tw.estimates.iter().enumerate() {
        let (lo, hi) = (gw.theta_min[k], gw.theta_max[k]);
        assert!(col.iter().all(|v| (lo..=hi).contains(v)), "projected estimate {k} left [{lo}, {hi}]");
    }
    let m_free = to.estimates[0].iter().copied().fold(f64::INFINITY, f64::min);
    assert!(
        m_free < 0.0,
        "without projection m^ reaches {m_free}: it should be driven below 0 (a negative mass)"
    );
    let below = to.estimates[0].iter().filter(|v| **v < go.theta_min[0]).count();
    assert!(below > to.len() / 2, "m^ is below its bound for most of the run ({below} of {})", to.len());
    let (rw, ro) = (mw.rms_error_m.expect("rms"), mo.rms_error_m.expect("rms"));
    assert!(rw * 1.3 < ro, "RMS error with projection {rw}, without {ro}");

    // The default is on: a config without the key projects.
    let json = r#"{"type":"dcarc","k1_per_s":400.0,"ks1_v_s_per_m":200.0,"ks2_v_s_per_m":400.0,"gamma":[10.0,10.0,1.0,2000.0],"theta0":[0.12,0.16,0.15,0.0],"theta_min":[0.05,0.0,0.0,-1.0],"theta_max":[0.5,0.5,0.5,1.0],"shape":{"type":"tanh","eps_mps":0.00001}}"#;
    let c: ControllerConfig = serde_json::from_str(json).expect("parses");
    assert_eq!(c, ControllerConfig::Dcarc(ArcGains::default()), "no key: projection on");
}
