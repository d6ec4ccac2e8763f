//! A payload doubles the moving mass mid-run. DCARC learns the new mass; PID with fixed
//! feed-forward from the nominal model cannot. With the same feedback gains
//! (kp = ks k1, kd = ks, plus integral action), DCARC's RMS error over the last half of
//! a 10-cycle back-and-forth run is at least 2x smaller.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::sim::control::{ArcGains, ControllerConfig, PidFfGains, PidGains};
use arclab::sim::metrics::Metrics;
use arclab::sim::plant::Effect;
use arclab::sim::run::{SimConfig, Simulation};
use arclab::teach::presets::payload_run_trajectory;

fn run(controller: ControllerConfig) -> (f64, f64) {
    let mut cfg = SimConfig { trajectory: payload_run_trajectory(), controller, ..SimConfig::default() };
    let duration = cfg.duration();
    cfg.rig
        .effects
        .push(Effect::Payload(arclab::effects::Payload { time_s: duration / 4.0, mass_ratio: 2.0 }));
    let mut sim = Simulation::new(cfg).expect("valid");
    sim.run().expect("completes");
    let half = sim.trace().len() / 2;
    let late = Metrics::compute_from(sim.trace(), &sim.config().metrics, half);
    let est_m = sim.trace().estimates.first().and_then(|c| c.last().copied()).unwrap_or(f64::NAN);
    (late.rms_error_m.expect("samples"), est_m)
}

#[test]
fn dcarc_beats_pid_ff_after_a_payload_change() {
    let arc = ArcGains::default();
    let ks = arc.ks1_v_s_per_m + arc.ks2_v_s_per_m;
    let pid = PidGains { kp_v_per_m: ks * arc.k1_per_s, kd_v_s_per_m: ks, ..PidGains::default() };
    let (rms_arc, m_hat) = run(ControllerConfig::Dcarc(arc));
    let (rms_pid, _) = run(ControllerConfig::PidFf(PidFfGains { pid, ..PidFfGains::default() }));
    println!("last-half RMS error: dcarc {rms_arc:e} m, pid-ff {rms_pid:e} m; m^ = {m_hat}");
    assert!(rms_arc * 2.0 <= rms_pid, "dcarc {rms_arc:e} m vs pid-ff {rms_pid:e} m");
    assert!((m_hat - 0.24).abs() < 0.05, "DCARC's mass estimate {m_hat} should approach 0.24");
}
