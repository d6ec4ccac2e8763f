//! `arclab`: the ARC Lab command line.
//!
//! ```text
//! arclab presets
//! arclab controllers
//! arclab config   --preset NAME --controller NAME [--set key=value ...]
//! arclab simulate --preset NAME --controller NAME [--config FILE.json] [--set key=value ...]
//!                 [--out run.csv] [--json]
//! ```

use std::process::ExitCode;

use arclab::control::{ControllerConfig, CONTROLLER_NAMES};
use arclab::data::write_trace_csv;
use arclab::presets::{preset, PRESET_NAMES};
use arclab::settings::apply_set;
use arclab::sim::{SimConfig, Simulation};
use arclab::Error;
use serde_json::json;

const USAGE: &str = "usage:
  arclab presets                      list the paper's runs
  arclab controllers                  list the controllers
  arclab config   --preset NAME --controller NAME [--set key=value ...]
                                      print the full configuration as JSON
  arclab simulate --preset NAME --controller NAME [--config FILE.json]
                  [--set key=value ...] [--out run.csv] [--json]
                                      run, print the paper's figures

--set edits the configuration: controller.k1_per_s=500, rig.lugre.sigma0_v_per_m=8000,
rig.cogging=on, sensor.resolution_m=2e-8, controller.gamma=[10,10,1,2000].
`arclab config` shows every key.";

struct Args {
    preset: String,
    controller: String,
    config_file: Option<String>,
    sets: Vec<String>,
    out: Option<String>,
    json: bool,
}

fn parse_args(rest: &[String]) -> Result<Args, Error> {
    let mut a = Args {
        preset: "paper-high-speed".into(),
        controller: "dcarc".into(),
        config_file: None,
        sets: Vec::new(),
        out: None,
        json: false,
    };
    let mut it = rest.iter();
    while let Some(flag) = it.next() {
        let mut value =
            |name: &str| it.next().cloned().ok_or_else(|| Error::parse(name.to_string(), "missing value"));
        match flag.as_str() {
            "--preset" => a.preset = value("--preset")?,
            "--controller" => a.controller = value("--controller")?,
            "--config" => a.config_file = Some(value("--config")?),
            "--set" => a.sets.push(value("--set")?),
            "--out" => a.out = Some(value("--out")?),
            "--json" => a.json = true,
            other => {
                return Err(Error::unknown(
                    "option",
                    other,
                    &["--preset", "--controller", "--config", "--set", "--out", "--json"],
                ))
            }
        }
    }
    Ok(a)
}

fn build_config(a: &Args) -> Result<SimConfig, Error> {
    let p = preset(&a.preset)?;
    let mut cfg = match &a.config_file {
        Some(path) => {
            let text =
                std::fs::read_to_string(path).map_err(|e| Error::Io(format!("reading {path}: {e}")))?;
            serde_json::from_str(&text).map_err(|e| Error::parse(path.clone(), e.to_string()))?
        }
        None => p.config(ControllerConfig::default_for(&a.controller)?),
    };
    for s in &a.sets {
        apply_set(&mut cfg, s)?;
    }
    cfg.validate()?;
    Ok(cfg)
}

fn um(x: Option<f64>) -> String {
    x.map_or("-".into(), |v| format!("{:.3}", v * 1e6))
}

fn simulate(a: &Args) -> Result<(), Error> {
    let cfg = build_config(a)?;
    let p = preset(&a.preset)?;
    let mut sim = Simulation::new(cfg.clone())?;
    let run = sim.run();
    let m = sim.metrics();
    if let Some(path) = &a.out {
        let file = std::fs::File::create(path).map_err(|e| Error::Io(format!("creating {path}: {e}")))?;
        let comments = vec![
            format!("arclab simulate --preset {} --controller {}", a.preset, cfg.controller.name()),
            format!("config: {}", serde_json::to_string(&cfg).unwrap_or_default()),
        ];
        write_trace_csv(sim.trace(), &comments, std::io::BufWriter::new(file))?;
    }
    run?;
    if a.json {
        let out = json!({
            "preset": a.preset,
            "controller": cfg.controller.name(),
            "samples": m.samples,
            "max_error_m": m.max_error_m,
            "constant_velocity_error_m": m.constant_velocity_error_m,
            "constant_velocity_full_error_m": m.constant_velocity_full_error_m,
            "settled_error_m": m.settled_error_m,
            "rms_error_m": m.rms_error_m,
            "rms_control_v": m.rms_control_v,
            "max_control_v": m.max_control_v,
            "paper": {
                "max_error_m": p.reported.max_error_m,
                "constant_velocity_error_m": p.reported.constant_velocity_error_m,
                "settled_error_m": p.reported.settled_error_m,
                "note": p.reported.note,
            },
        });
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| Error::Io(e.to_string()))?);
    } else {
        println!("{} / {} ({} samples)", a.preset, cfg.controller.name(), m.samples);
        println!("{:<28} {:>12} {:>12}", "figure", "simulated µm", "paper µm");
        let rows = [
            ("max |e| over the motion", m.max_error_m, Some(p.reported.max_error_m)),
            (
                "max |e| at constant speed",
                m.constant_velocity_error_m,
                Some(p.reported.constant_velocity_error_m),
            ),
            ("  incl. its start transient", m.constant_velocity_full_error_m, None),
            ("max |e| settled at stop", m.settled_error_m, Some(p.reported.settled_error_m)),
            ("rms e", m.rms_error_m, None),
        ];
        for (name, sim_v, paper_v) in rows {
            println!("{name:<28} {:>12} {:>12}", um(sim_v), um(paper_v));
        }
        println!(
            "control effort: rms {:.3} V, max {:.3} V",
            m.rms_control_v.unwrap_or(0.0),
            m.max_control_v.unwrap_or(0.0)
        );
    }
    Ok(())
}

fn run(args: &[String]) -> Result<(), Error> {
    let Some(cmd) = args.first() else {
        println!("{USAGE}");
        return Ok(());
    };
    match cmd.as_str() {
        "presets" => {
            for name in PRESET_NAMES {
                let p = preset(name)?;
                println!("{name:<24} {}", p.description);
            }
            Ok(())
        }
        "controllers" => {
            for name in CONTROLLER_NAMES {
                println!("{name}");
            }
            Ok(())
        }
        "config" => {
            let cfg = build_config(&parse_args(&args[1..])?)?;
            println!("{}", serde_json::to_string_pretty(&cfg).map_err(|e| Error::Io(e.to_string()))?);
            Ok(())
        }
        "simulate" => simulate(&parse_args(&args[1..])?),
        "help" | "--help" | "-h" => {
            println!("{USAGE}");
            Ok(())
        }
        other => {
            Err(Error::unknown("command", other, &["presets", "controllers", "config", "simulate", "help"]))
        }
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("arclab: error: {e}");
            ExitCode::from(2)
        }
    }
}
