//! `arclab config` and `arclab simulate`.

use std::io::Write;
use std::path::Path;

use arclab::identify::model::saved::SavedModel;
use arclab::sim::control::ControllerConfig;
use arclab::sim::convergence::assess;
use arclab::sim::export::{csv_row_bytes, TraceCsvWriter};
use arclab::sim::feasibility::check as check_feasibility;
use arclab::sim::metrics::Metrics;
use arclab::sim::run::{SimConfig, Simulation};
use arclab::sim::settings::apply_sets;
use arclab::teach::presets::preset;
use arclab::Error;
use serde_json::json;

use crate::args::{RunArgs, SimulateArgs};
use crate::io::{create, print_json, read_json, read_text};

/// A CSV record above this size is written only after a note on standard error [bytes].
const LARGE_FILE_BYTES: f64 = 100e6;

/// Samples simulated between two writes of the streamed record.
const CHUNK_SAMPLES: usize = 25_000;

/// The configuration of a run: the preset's (or the file's), then the edits.
pub fn build_config(a: &RunArgs) -> Result<SimConfig, Error> {
    let p = preset(&a.preset)?;
    let mut cfg = match &a.config {
        Some(path) => serde_json::from_value(read_json(path)?)
            .map_err(|e| Error::parse(path.display().to_string(), e.to_string()))?,
        None => p.config(ControllerConfig::default_named(&a.controller)?),
    };
    if let Some(path) = &a.rig_model {
        let saved = SavedModel::parse(&read_text(path)?, &path.display().to_string())?;
        cfg.rig = saved.lab_rig(a.u_gain, &cfg.rig)?;
    }
    apply_sets(&mut cfg, &a.sets)?;
    cfg.validate()?;
    Ok(cfg)
}

/// `arclab config`: the full configuration as JSON.
pub fn config(a: &RunArgs) -> Result<(), Error> {
    print_json(&build_config(a)?)
}

fn um(x: Option<f64>) -> String {
    x.map_or("-".into(), |v| format!("{:.3}", v * 1e6))
}

/// One figure against the paper's bound: the mark printed beside it.
fn paper_mark(sim_v: Option<f64>, paper_v: Option<f64>) -> &'static str {
    match (sim_v, paper_v) {
        (Some(s), Some(p)) if s <= p * (1.0 + 1e-9) => "within",
        (Some(_), Some(_)) => "MISSED",
        _ => "",
    }
}

/// Runs `sim` to its end, streaming the record to `path` (one row in `every`) while it
/// goes. The file keeps the rows up to a stop.
fn run_streamed(sim: &mut Simulation, a: &SimulateArgs, path: &Path) -> Result<Result<(), Error>, Error> {
    let every = a.every as usize;
    let bytes = (sim.total_samples() / every) as f64 * csv_row_bytes(sim.trace()) as f64;
    if bytes > LARGE_FILE_BYTES {
        eprintln!(
            "arclab: writing about {:.0} MB to {} ({} rows); --every N writes one sample in N",
            bytes / 1e6,
            path.display(),
            sim.total_samples() / every
        );
    }
    let comments = vec![
        format!("arclab simulate --preset {} --controller {}", a.run.preset, sim.config().controller.name()),
        format!("config: {}", serde_json::to_string(sim.config()).unwrap_or_default()),
    ];
    let file = std::io::BufWriter::new(create(path)?);
    let mut w = TraceCsvWriter::new(file, &comments, sim.trace(), every)?;
    let outcome = loop {
        match sim.advance(CHUNK_SAMPLES) {
            Ok(0) => break Ok(()),
            Ok(_) => w.write_rows(sim.trace(), sim.trace().len())?,
            Err(e) => break Err(e),
        }
    };
    w.write_rows(sim.trace(), sim.trace().len())?;
    w.finish()?;
    Ok(outcome)
}

/// `arclab simulate`.
pub fn simulate(a: &SimulateArgs) -> Result<(), Error> {
    let cfg = build_config(&a.run)?;
    let p = preset(&a.run.preset)?;
    let feasible = check_feasibility(&cfg)?;
    let mut sim = Simulation::new(cfg.clone())?;
    let run = match &a.out {
        Some(path) => run_streamed(&mut sim, a, path)?,
        None => sim.run(),
    };
    let m = match a.window {
        Some(w) => Metrics::compute_window(sim.trace(), &cfg.metrics, w.t0_s, w.t1_s),
        None => sim.metrics(),
    };
    let estimates = assess(sim.trace(), &cfg);
    // A run lost because the amplifier cannot drive the reference (a heavy stage on a
    // fast move) says so before any guess about gains.
    let run = run.map_err(|e| match e {
        Error::Diverged { t_s, reason }
            if feasible.verdict == arclab::sim::feasibility::FeasibilityVerdict::Infeasible =>
        {
            Error::Diverged { t_s, reason: format!("{reason}; but first: {}", feasible.message) }
        }
        other => other,
    });
    run?;
    let r = p.reported.as_ref();
    let rows = [
        ("max |e| over the motion", "max_error_m", m.max_error_m, r.map(|r| r.max_error_m)),
        (
            "max |e| at constant speed",
            "constant_velocity_error_m",
            m.constant_velocity_error_m,
            r.map(|r| r.constant_velocity_error_m),
        ),
        (
            "  incl. its start transient",
            "constant_velocity_full_error_m",
            m.constant_velocity_full_error_m,
            None,
        ),
        ("max |e| settled at stop", "settled_error_m", m.settled_error_m, None),
        (
            "  steady state at stop",
            "steady_stop_error_m",
            m.steady_stop_error_m,
            r.map(|r| r.settled_error_m),
        ),
        ("rms e", "rms_error_m", m.rms_error_m, None),
    ];
    if a.json {
        let mut figures = serde_json::Map::new();
        let mut check = serde_json::Map::new();
        for (_, key, sim_v, paper_v) in rows {
            figures.insert(key.into(), json!(sim_v));
            if paper_v.is_some() {
                check.insert(key.into(), json!(paper_mark(sim_v, paper_v)));
            }
        }
        let mut out = json!({
            "preset": a.run.preset,
            "controller": cfg.controller.name(),
            "samples": m.samples,
            "window_s": a.window.map(|w| [w.t0_s, w.t1_s]),
            "rms_control_v": m.rms_control_v,
            "max_control_v": m.max_control_v,
            "max_applied_control_v": m.max_applied_control_v,
            "saturated_s": m.saturated_s,
            "first_saturation_s": m.first_saturation_s,
            "feasibility": feasible,
            "estimates": estimates,
            "paper": r.map(|r| json!({
                "max_error_m": r.max_error_m,
                "constant_velocity_error_m": r.constant_velocity_error_m,
                "settled_error_m": r.settled_error_m,
                "steady_stop_error_m": r.settled_error_m,
                "note": r.note,
                "check": check,
            })),
        });
        if let Some(obj) = out.as_object_mut() {
            obj.extend(figures);
        }
        return print_json(&out);
    }
    let mut o = std::io::stdout().lock();
    let io = |e: std::io::Error| Error::Io(e.to_string());
    let window = a.window.map_or(String::new(), |w| format!(", window {} s to {} s", w.t0_s, w.t1_s));
    writeln!(o, "{} / {} ({} samples{window})", a.run.preset, cfg.controller.name(), m.samples)
        .map_err(io)?;
    writeln!(o, "{}", feasible.message).map_err(io)?;
    writeln!(o, "{:<30} {:>12} {:>12}", "figure", "simulated µm", "paper µm").map_err(io)?;
    for (name, _, sim_v, paper_v) in rows {
        writeln!(o, "{name:<30} {:>12} {:>12}  {}", um(sim_v), um(paper_v), paper_mark(sim_v, paper_v))
            .map_err(io)?;
    }
    writeln!(
        o,
        "control effort: rms {:.3} V, max {:.3} V commanded, {:.3} V applied",
        m.rms_control_v.unwrap_or(0.0),
        m.max_control_v.unwrap_or(0.0),
        m.max_applied_control_v.unwrap_or(0.0)
    )
    .map_err(io)?;
    match m.first_saturation_s {
        Some(t) => writeln!(
            o,
            "SATURATED: the command exceeded the amplifier's limit for {:.1} ms, first at t = {t:.4} s (adaptation frozen meanwhile)",
            m.saturated_s * 1e3
        ),
        None => writeln!(o, "the amplifier never saturated"),
    }
    .map_err(io)?;
    for e in &estimates {
        writeln!(o, "estimate {}", e.message).map_err(io)?;
    }
    Ok(())
}
