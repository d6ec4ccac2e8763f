//! Persistent excitation decides which estimates converge: on the paper's 2 m/s
//! trapezoid DCARC learns m and D0 but B and Af are not excited (with Gamma_3 = 1, Af^'s
//! time constant is thousands of seconds); on the `excitation` preset all four converge,
//! to the rig's values; DRC adapts nothing.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::convergence::{assess, EstimateStatus};
use arclab::sim::run::simulate;
use arclab::teach::presets::config_for;

fn statuses(preset: &str, controller: &str) -> Vec<(EstimateStatus, f64)> {
    let cfg = config_for(preset, controller).expect("names");
    let (trace, _) = simulate(cfg.clone()).expect("runs");
    assess(&trace, &cfg)
        .into_iter()
        .map(|e| {
            println!("{preset} {controller}: {}", e.message);
            (e.status, e.final_value)
        })
        .collect()
}

#[test]
fn the_papers_trapezoid_excites_m_and_d0_only() {
    let s: Vec<_> = statuses("paper-high-speed", "dcarc").into_iter().map(|(s, _)| s).collect();
    use EstimateStatus::*;
    assert_eq!(s, vec![Converged, NotExcited, NotExcited, Converged]);
}

#[test]
fn the_excitation_preset_makes_every_estimate_converge_to_the_rig() {
    let s = statuses("excitation", "dcarc");
    assert!(s.iter().all(|(st, _)| *st == EstimateStatus::Converged), "{s:?}");
    // The rig: m = 0.12, B = alpha2 = 0.166, Af = alpha0 = 0.1236 (the Stribeck excess
    // shows at low speed only), no offset.
    let truth = [0.12, 0.166, 0.1236];
    for (i, want) in truth.iter().enumerate() {
        let got = s[i].1;
        assert!((got - want).abs() <= 0.05 * want, "estimate {i}: {got} vs {want}");
    }
    assert!(s[3].1.abs() < 0.01, "D0^ = {}", s[3].1);
}

#[test]
fn drc_adapts_nothing_and_pid_has_no_estimates() {
    assert!(statuses("paper-high-speed", "drc").iter().all(|(s, _)| *s == EstimateStatus::NotAdapted));
    assert!(statuses("paper-high-speed", "pid").is_empty());
}
