//! Your stage in the lab (issue 18 item 4): a model fitted to a record in newtons
//! (`--u-gain` reads volts as newtons) comes back into the lab's volts by the same force
//! per volt, as the same rig the volts record fits; the lab's plant built from it
//! exerts the fitted coefficients; and DCARC and PID run on it.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::data::measurement::ForceUnit;
use arclab::identify::model::saved::SavedModel;
use arclab::identify::{candidates_named, IdentifyConfig, Session};
use arclab::sim::control::{ControllerConfig, ControllerKind};
use arclab::sim::plant::Rig;
use arclab::sim::run::{simulate, SimConfig};
use arclab::teach::mysteries::mystery_measurement;

/// The drive of the test: 35 N per volt of command.
const N_PER_V: f64 = 35.0;

fn saved(in_newtons: bool) -> SavedModel {
    let mut m = mystery_measurement("bumpy-road", 41).expect("a record");
    if in_newtons {
        m.u_v.iter_mut().for_each(|u| *u *= N_PER_V);
        m.force_unit = ForceUnit::Newton;
    }
    let mut s = Session::new(m, IdentifyConfig::default()).expect("a session");
    let n = s.signals().len();
    let f = s.fitted(&candidates_named(&["cogging"]).expect("known")).expect("fits");
    SavedModel::new(&f.model, &f.fit, "test", n)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-12)
}

#[test]
fn a_model_in_newtons_comes_back_in_volts_by_the_force_per_volt() {
    let (volts, newtons) = (saved(false), saved(true));
    assert_eq!(newtons.force_unit, ForceUnit::Newton);
    assert!(
        close(newtons.params["mass"], N_PER_V * volts.params["mass"], 1e-9),
        "the mass scales: {} kg",
        newtons.params["mass"]
    );
    let lab = Rig::paper();
    let from_v = volts.lab_rig(None, &lab).expect("volts need no gain");
    let from_n = newtons.lab_rig(Some(N_PER_V), &lab).expect("with the drive's gain");
    assert!(close(from_v.mass_v_s2_per_m, from_n.mass_v_s2_per_m, 1e-9));
    assert!(
        (from_v.mass_v_s2_per_m - 0.2).abs() < 1e-3,
        "the mystery's 0.2 V s^2/m: {}",
        from_v.mass_v_s2_per_m
    );
    assert_eq!(from_v.effects.len(), from_n.effects.len());
    for (a, b) in from_v.effects.iter().zip(&from_n.effects) {
        let (ta, tb) = (a.theta_vec(from_v.mass_v_s2_per_m), b.theta_vec(from_n.mass_v_s2_per_m));
        assert!(ta.iter().zip(&tb).all(|(x, y)| close(*x, *y, 1e-6)), "{a:?} against {b:?}");
    }
    assert_eq!(
        (from_n.saturation_v, from_n.travel_m),
        (lab.saturation_v, lab.travel_m),
        "the lab's amplifier and travel"
    );
    // Without the gain a model in newtons is refused, naming the flag.
    let e = newtons.lab_rig(None, &lab).expect_err("needs the gain").to_string();
    assert!(e.contains("--u-gain") && e.contains("in N"), "{e}");
    for bad in [0.0, -3.0, f64::NAN] {
        assert!(newtons.lab_rig(Some(bad), &lab).is_err(), "{bad}");
    }
}

/// The lab's plant takes each effect's coefficients from its fields; the stage built
/// from the model must hold the fitted ones (known property: the round trip of
/// `with_theta` and `theta_vec`).
#[test]
fn the_lab_rig_holds_the_fitted_coefficients() {
    let m = saved(false);
    let rig = m.lab_rig(None, &Rig::paper()).expect("a rig");
    let fitted = m.rig(Rig::paper().travel_m, 1.0).expect("the fitted rig");
    for ((e, theta), f) in rig.effects.iter().zip(&fitted.thetas).zip(&fitted.rig.effects) {
        let back = e.theta_vec(rig.mass_v_s2_per_m);
        assert!(
            back.iter().zip(theta).all(|(a, b)| close(*a, *b, 1e-12)),
            "{f:?}: {back:?} against {theta:?}"
        );
    }
    let cogging = rig.effects.iter().find(|e| e.kind().name() == "cogging").expect("cogging kept");
    let amp = cogging.theta_vec(rig.mass_v_s2_per_m).iter().map(|c| c * c).sum::<f64>().sqrt();
    assert!((amp - 0.06).abs() < 1e-3, "the hidden 60 mV: {amp}");
}

#[test]
fn dcarc_and_pid_run_on_your_stage() {
    let rig = saved(true).lab_rig(Some(N_PER_V), &Rig::paper()).expect("a rig");
    let mut out = Vec::new();
    for kind in [ControllerKind::Dcarc, ControllerKind::Pid] {
        let cfg = SimConfig {
            rig: rig.clone(),
            controller: ControllerConfig::default_for(kind),
            ..SimConfig::default()
        };
        let (_, metrics) = simulate(cfg).expect("runs");
        let e = metrics.max_error_m.expect("the run moves");
        assert!(e.is_finite() && e > 0.0, "{kind:?}: {e}");
        out.push(e);
    }
    println!(
        "on the stage fitted from bumpy-road seed 41: DCARC {:.3} um, PID {:.3} um",
        out[0] * 1e6,
        out[1] * 1e6
    );
}
