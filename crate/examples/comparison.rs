//! The README's comparison table: DCARC, ARC-LuGre, PID and PID + FF (PID at the stated
//! rule's gains, `PidGains::same_bandwidth`) on every paper run, on the nominal rig and
//! with the payload doubled halfway through; and on the payload run where doubling the
//! mass stays within the amplifier at full speed (1 m/s, 20 m/s^2, 10 cycles).
//!
//! ```text
//! cargo run --release --example comparison
//! ```

use arclab::sim::control::ControllerConfig;
use arclab::sim::feasibility::{check, FeasibilityVerdict};
use arclab::sim::metrics::Metrics;
use arclab::sim::plant::Effect;
use arclab::sim::run::{SimConfig, Simulation};
use arclab::teach::presets::{config_for, payload_run_trajectory, PRESET_NAMES};

const CONTROLLERS: [&str; 4] = ["dcarc", "arc-lugre", "pid", "pid-ff"];

fn um(x: Option<f64>) -> String {
    x.map_or("-".into(), |v| format!("{:.3}", v * 1e6))
}

/// Runs; returns the whole-run figures, the figures after `from_s`, and whether it saturated.
fn run(cfg: SimConfig, from_s: f64) -> Result<(Metrics, Metrics), arclab::Error> {
    let mut sim = Simulation::new(cfg)?;
    sim.run()?;
    let all = sim.metrics();
    let late = Metrics::compute_window(sim.trace(), &sim.config().metrics, from_s, f64::INFINITY);
    Ok((all, late))
}

fn with_payload(mut cfg: SimConfig, at_s: f64) -> SimConfig {
    cfg.rig.effects.push(Effect::Payload(arclab::effects::Payload { time_s: at_s, mass_ratio: 2.0 }));
    cfg
}

fn main() -> Result<(), arclab::Error> {
    println!("Nominal rig: max |e| over the motion / at constant speed / steady state at a stop [µm]\n");
    println!("| run | {} |", CONTROLLERS.join(" | "));
    println!("|---|{}", "---|".repeat(CONTROLLERS.len()));
    for p in PRESET_NAMES.iter().filter(|p| p.starts_with("paper")) {
        let mut row = format!("| {p} |");
        for c in CONTROLLERS {
            let (m, _) = run(config_for(p, c)?, 0.0)?;
            row += &format!(
                " {} / {} / {} |",
                um(m.max_error_m),
                um(m.constant_velocity_error_m),
                um(m.steady_stop_error_m)
            );
        }
        println!("{row}");
    }
    println!("\nPayload doubled halfway through the run: feasibility, then RMS |e| after the change / max |e| after it [µm]\n");
    println!("| run | feasibility | {} |", CONTROLLERS.join(" | "));
    println!("|---|---|{}", "---|".repeat(CONTROLLERS.len()));
    let payload_run = SimConfig { trajectory: payload_run_trajectory(), ..SimConfig::default() };
    let mut runs: Vec<(String, SimConfig)> = PRESET_NAMES
        .iter()
        .filter(|p| p.starts_with("paper"))
        .map(|p| config_for(p, "dcarc").map(|c| (p.to_string(), c)))
        .collect::<Result<_, _>>()?;
    runs.push(("1 m/s, 20 m/s², 10 cycles".into(), payload_run));
    for (name, base) in runs {
        let at = base.duration() / 2.0;
        let feas = check(&with_payload(base.clone(), at))?;
        let verdict = match feas.verdict {
            FeasibilityVerdict::Infeasible => format!("infeasible ({:.1} V)", feas.peak_v),
            _ => format!("{:.1} V of 10", feas.peak_v),
        };
        let mut row = format!("| {name} | {verdict} |");
        for c in CONTROLLERS {
            let cfg = SimConfig { controller: ControllerConfig::default_named(c)?, ..base.clone() };
            let (_, late) = run(with_payload(cfg, at), at)?;
            let sat = if late.saturated_s > 0.0 { " (saturated)" } else { "" };
            row += &format!(" {} / {}{sat} |", um(late.rms_error_m), um(late.max_error_m));
        }
        println!("{row}");
    }
    println!("\nThe 2 m/s run with a model error: max |e| over the motion / at constant speed / RMS [µm]\n");
    println!("| rig | {} |", CONTROLLERS.join(" | "));
    println!("|---|{}", "---|".repeat(CONTROLLERS.len()));
    let cases: [(&str, &[&str]); 2] = [
        (
            "friction 2x (alpha0 0.25 V, alpha2 0.4 V s/m)",
            &["rig.lugre.alpha0_v=0.25", "rig.lugre.alpha2_v_s_per_m=0.4"],
        ),
        ("1 V step disturbance at 0.5 s", &["rig.disturbance.step_v=1.0"]),
    ];
    for (name, sets) in cases {
        let mut row = format!("| {name} |");
        for c in CONTROLLERS {
            let mut cfg = config_for("paper-high-speed", c)?;
            arclab::sim::settings::apply_sets(&mut cfg, sets)?;
            let (m, _) = run(cfg, 0.0)?;
            row += &format!(
                " {} / {} / {} |",
                um(m.max_error_m),
                um(m.constant_velocity_error_m),
                um(m.rms_error_m)
            );
        }
        println!("{row}");
    }
    Ok(())
}
