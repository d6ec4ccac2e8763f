//! Projection keeps every estimate in [min, max] for arbitrary updates, both for the
//! bare operator and for DCARC driven by arbitrary measurements and references.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::control::projection::{proj_rate, project_step};
use arclab::control::{ArcGains, ArcMode, Controller, Dcarc, LoopContext};
use arclab::sensor::Measurement;
use arclab::trajectory::{Phase, RefSample};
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
