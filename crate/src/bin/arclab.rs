//! `arclab`: the ARC Lab command line.
//!
//! ```text
//! arclab presets
//! arclab controllers
//! arclab config   --preset NAME --controller NAME [--set key=value ...]
//! arclab simulate --preset NAME --controller NAME [--config FILE.json] [--set key=value ...]
//!                 [--out run.csv] [--json] [--window t0,t1]
//! arclab diagnose DATA.csv [--model MODEL.json] [--json]
//! arclab fit      DATA.csv --effects a,b,c [--json]
//! arclab steps    DATA.csv [--json]
//! arclab mystery  [NAME|drawn] [--seed N] [--experiment sweep|steps] [--set key=value ...] [--out data.csv]
//! ```

use std::process::ExitCode;

use arclab::control::{ControllerConfig, CONTROLLER_NAMES};
use arclab::convergence::assess;
use arclab::data::write_trace_csv;
use arclab::feasibility::check as check_feasibility;
use arclab::identify::mystery::{experiment, hidden_effects, measure, mysteries, step_experiment};
use arclab::identify::steps::analyse_steps;
use arclab::identify::{diagnose, fit_effects, prepare_measurement, IdentifyConfig, ModelEffect};
use arclab::lessons::{lesson, run as run_lesson, LESSONS};
use arclab::measurement::{read_csv, write_csv};
use arclab::metrics::Metrics;
use arclab::presets::{preset, PRESET_NAMES};
use arclab::settings::apply_sets;
use arclab::sim::{SimConfig, Simulation};
use arclab::Error;
use serde_json::json;

const USAGE: &str = "usage:
  arclab presets                      list the paper's runs
  arclab controllers                  list the controllers
  arclab config   --preset NAME --controller NAME [--set key=value ...]
                                      print the full configuration as JSON
  arclab simulate --preset NAME --controller NAME [--config FILE.json]
                  [--set key=value ...] [--out run.csv] [--json] [--window t0,t1]
                                      run, print the paper's figures (over a
                                      window of time with --window), whether
                                      the amplifier can drive the reference,
                                      and whether each estimate converged

  arclab diagnose DATA.csv [--model MODEL.json] [--json]
                                      fit the model (inertia + viscous + Coulomb, plus
                                      the effects listed in MODEL.json) and
                                      rank the effects it lacks
  arclab fit DATA.csv --effects a,b,c [--json]
                                      fit the base model plus these effects
  arclab steps DATA.csv [--json]      read a presliding step experiment (Fig. 2): the
                                      settled displacement of each input level, sigma0,
                                      break-away, and whether the rig has bristles
  arclab lesson [ID] [--json]         list the lessons, or run one: both slots, the
                                      question, and whether its claim held
  arclab mystery [NAME|drawn] [--seed N] [--experiment sweep|steps]
                 [--set key=value ...] [--out data.csv]
                                      list the mystery rigs, or run one and write its
                                      measurement (t, u, x, yd) without the answer;
                                      `drawn` picks one from the seed, --set changes
                                      the experiment (trajectory=..., sensor..., controller...)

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
    window: Option<(f64, f64)>,
}

/// Parses `--window t0,t1` (seconds).
fn parse_window(text: &str) -> Result<(f64, f64), Error> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let bad = || Error::parse("--window", format!("expected t0,t1 in seconds with t0 < t1, got {text:?}"));
    let [a, b] = parts.as_slice() else {
        return Err(bad());
    };
    let (Ok(t0), Ok(t1)) = (a.parse::<f64>(), b.parse::<f64>()) else {
        return Err(bad());
    };
    if !(t0.is_finite() && t1.is_finite() && t0 < t1) {
        return Err(bad());
    }
    Ok((t0, t1))
}

fn parse_args(rest: &[String]) -> Result<Args, Error> {
    let mut a = Args {
        preset: "paper-high-speed".into(),
        controller: "dcarc".into(),
        config_file: None,
        sets: Vec::new(),
        out: None,
        json: false,
        window: None,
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
            "--window" => a.window = Some(parse_window(&value("--window")?)?),
            other => {
                return Err(Error::unknown(
                    "option",
                    other,
                    &["--preset", "--controller", "--config", "--set", "--out", "--json", "--window"],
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
            serde_json::from_value(read_json(path)?).map_err(|e| Error::parse(path.clone(), e.to_string()))?
        }
        None => p.config(ControllerConfig::default_for(&a.controller)?),
    };
    apply_sets(&mut cfg, &a.sets)?;
    cfg.validate()?;
    Ok(cfg)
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

fn simulate(a: &Args) -> Result<(), Error> {
    let cfg = build_config(a)?;
    let p = preset(&a.preset)?;
    let feasible = check_feasibility(&cfg)?;
    let mut sim = Simulation::new(cfg.clone())?;
    let run = sim.run();
    let m = match a.window {
        Some((t0, t1)) => Metrics::compute_window(sim.trace(), &cfg.metrics, t0, t1),
        None => sim.metrics(),
    };
    let estimates = assess(sim.trace(), &cfg);
    if let Some(path) = &a.out {
        let file = std::fs::File::create(path).map_err(|e| Error::Io(format!("creating {path}: {e}")))?;
        let comments = vec![
            format!("arclab simulate --preset {} --controller {}", a.preset, cfg.controller.name()),
            format!("config: {}", serde_json::to_string(&cfg).unwrap_or_default()),
        ];
        write_trace_csv(sim.trace(), &comments, std::io::BufWriter::new(file))?;
    }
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
            "preset": a.preset,
            "controller": cfg.controller.name(),
            "samples": m.samples,
            "window_s": a.window.map(|(t0, t1)| [t0, t1]),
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
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| Error::Io(e.to_string()))?);
    } else {
        let window = a.window.map_or(String::new(), |(t0, t1)| format!(", window {t0} s to {t1} s"));
        println!("{} / {} ({} samples{window})", a.preset, cfg.controller.name(), m.samples);
        println!("{}", feasible.message);
        println!("{:<30} {:>12} {:>12}", "figure", "simulated µm", "paper µm");
        for (name, _, sim_v, paper_v) in rows {
            println!("{name:<30} {:>12} {:>12}  {}", um(sim_v), um(paper_v), paper_mark(sim_v, paper_v));
        }
        println!(
            "control effort: rms {:.3} V, max {:.3} V commanded, {:.3} V applied",
            m.rms_control_v.unwrap_or(0.0),
            m.max_control_v.unwrap_or(0.0),
            m.max_applied_control_v.unwrap_or(0.0)
        );
        match m.first_saturation_s {
            Some(t) => println!(
                "SATURATED: the command exceeded the amplifier's limit for {:.1} ms, first at t = {t:.4} s (adaptation frozen meanwhile)",
                m.saturated_s * 1e3
            ),
            None => println!("the amplifier never saturated"),
        }
        for e in &estimates {
            println!("estimate {}", e.message);
        }
    }
    Ok(())
}

/// Options of the identification commands.
struct IdArgs {
    data: String,
    model: Option<String>,
    effects: Vec<String>,
    json: bool,
}

fn parse_id_args(rest: &[String], allow: &[&str]) -> Result<IdArgs, Error> {
    let Some(data) = rest.first().filter(|a| !a.starts_with("--")) else {
        return Err(Error::parse("command line", "expected a data file: arclab diagnose DATA.csv"));
    };
    let mut a = IdArgs { data: data.clone(), model: None, effects: Vec::new(), json: false };
    let mut it = rest[1..].iter();
    while let Some(flag) = it.next() {
        let mut value =
            |n: &str| it.next().cloned().ok_or_else(|| Error::parse(n.to_string(), "missing value"));
        match flag.as_str() {
            "--model" if allow.contains(&"--model") => a.model = Some(value("--model")?),
            // Repeated --effects add up (`--effects a --effects b` is a,b).
            "--effects" if allow.contains(&"--effects") => a.effects.extend(
                value("--effects")?.split(',').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()),
            ),
            "--json" => a.json = true,
            other => return Err(Error::unknown("option", other, allow)),
        }
    }
    Ok(a)
}

fn print_json<T: serde::Serialize>(v: &T) -> Result<(), Error> {
    println!("{}", serde_json::to_string_pretty(v).map_err(|e| Error::Io(e.to_string()))?);
    Ok(())
}

/// Reads a JSON file, a byte-order mark allowed (as CSV files allow it).
fn read_json(path: &str) -> Result<serde_json::Value, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::Io(format!("reading {path}: {e}")))?;
    serde_json::from_str(text.strip_prefix('\u{feff}').unwrap_or(&text))
        .map_err(|e| Error::parse(path.to_string(), e.to_string()))
}

/// The effect names of a `--model` file: `{"effects": ["cogging", {"effect": "offset"}]}`
/// or the plain list `["cogging", "offset"]`. Fitted values are not read (the model is
/// refitted to the data), so a `params` key is refused rather than ignored.
fn model_names(path: &str) -> Result<Vec<String>, Error> {
    let v = read_json(path)?;
    let list = match &v {
        serde_json::Value::Array(list) => list,
        serde_json::Value::Object(map) => {
            if let Some(k) = map.keys().find(|k| k.as_str() != "effects") {
                return Err(Error::parse(
                    path.to_string(),
                    format!("unknown key \"{}\": a model file holds only \"effects\" (the effects are refitted to the data, so fitted values are not read)", arclab::error::echo(k)),
                ));
            }
            match map.get("effects").and_then(|e| e.as_array()) {
                Some(list) => list,
                None => {
                    return Err(Error::parse(
                        path.to_string(),
                        "expected {\"effects\": [\"cogging\", ...]} or [\"cogging\", ...]",
                    ))
                }
            }
        }
        _ => {
            return Err(Error::parse(
                path.to_string(),
                "expected {\"effects\": [\"cogging\", ...]} or [\"cogging\", ...]",
            ))
        }
    };
    list.iter()
        .enumerate()
        .map(|(i, e)| {
            if let Some(obj) = e.as_object() {
                if let Some(k) = obj.keys().find(|k| k.as_str() != "effect") {
                    return Err(Error::parse(
                        format!("{path}: effects.{i}"),
                        format!("unknown key \"{}\": an effect is a name or {{\"effect\": name}} (fitted values are not read)", arclab::error::echo(k)),
                    ));
                }
            }
            e.as_str()
                .or_else(|| e.get("effect").and_then(|x| x.as_str()))
                .map(str::to_string)
                .ok_or_else(|| Error::parse(format!("{path}: effects.{i}"), "each effect is a name or {\"effect\": name}"))
        })
        .collect()
}

fn diagnose_cmd(rest: &[String]) -> Result<(), Error> {
    let a = parse_id_args(rest, &["--model", "--json"])?;
    let cfg = IdentifyConfig::default();
    let data = read_csv(std::path::Path::new(&a.data))?;
    let s = prepare_measurement(&data, &cfg)?;
    let names = match &a.model {
        Some(p) => model_names(p)?,
        None => Vec::new(),
    };
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let (model, _) = fit_effects(&s, &refs, &cfg)?;
    let mut d = diagnose(&s, &model, cfg.folds)?;
    d.set_force_unit(data.force_unit);
    if a.json {
        return print_json(&d);
    }
    print!("{}", arclab::identify::report::diagnosis_text(&d, &refs, s.len()));
    Ok(())
}

fn fit_cmd(rest: &[String]) -> Result<(), Error> {
    let a = parse_id_args(rest, &["--effects", "--json"])?;
    let cfg = IdentifyConfig::default();
    let data = read_csv(std::path::Path::new(&a.data))?;
    let s = prepare_measurement(&data, &cfg)?;
    let refs: Vec<&str> = a.effects.iter().map(String::as_str).collect();
    let (model, mut report): (Vec<ModelEffect>, _) = fit_effects(&s, &refs, &cfg)?;
    report.set_force_unit(data.force_unit);
    if a.json {
        return print_json(&serde_json::json!({ "model": model, "fit": report }));
    }
    print!("{}", arclab::identify::report::fit_text(&report));
    Ok(())
}

fn steps_cmd(rest: &[String]) -> Result<(), Error> {
    let Some(path) = rest.first().filter(|a| !a.starts_with("--")) else {
        return Err(Error::parse("steps", "usage: arclab steps DATA.csv [--json]"));
    };
    let json = match rest.get(1).map(String::as_str) {
        None => false,
        Some("--json") => true,
        Some(other) => return Err(Error::unknown("option", other, &["--json"])),
    };
    let data = read_csv(std::path::Path::new(path))?;
    let r = analyse_steps(&data)?;
    if json {
        return print_json(&r);
    }
    println!("{:>9}  {:>9}  {:>14}  {:>14}  settled", "t [s]", "u [V]", "x - x0 [um]", "late [um]");
    for l in &r.levels {
        println!(
            "{:>9.3}  {:>9.4}  {:>14.3}  {:>14.3}  {}",
            l.t0_s,
            l.u_v,
            l.displacement_m * 1e6,
            l.late_motion_m * 1e6,
            if l.settled { "yes" } else { "no" }
        );
    }
    println!("noise at rest {:.1} nm", r.noise_m * 1e9);
    if let Some(s0) = r.sigma0_v_per_m {
        let level = r.friction_level_v.map_or(String::new(), |g| format!(", friction level {g:.4} V"));
        println!("sigma0 {s0:.0} V/m{level}");
    }
    for (dir, b) in ["+x", "-x"].iter().zip(r.breakaway_v) {
        if let Some(u) = b {
            println!("break-away in {dir} at {u:.4} V (the first level that did not settle)");
        }
    }
    println!("verdict: {}\n  {}", r.verdict, r.summary);
    Ok(())
}

fn mystery_cmd(rest: &[String]) -> Result<(), Error> {
    let Some(name) = rest.first().filter(|a| !a.starts_with("--")) else {
        for m in mysteries() {
            println!("{}", m.name);
        }
        return Ok(());
    };
    let (mut seed, mut out, mut sets, mut steps) = (1u64, None::<String>, Vec::new(), false);
    let mut it = rest[1..].iter();
    while let Some(flag) = it.next() {
        match flag.as_str() {
            "--seed" => {
                let v = it.next().ok_or_else(|| Error::parse("--seed", "missing value"))?;
                seed = v
                    .parse()
                    .map_err(|_| Error::parse("--seed", format!("\"{v}\" is not a whole number")))?;
            }
            "--out" => out = it.next().cloned(),
            "--set" => {
                sets.push(it.next().ok_or_else(|| Error::parse("--set", "missing key=value"))?.clone())
            }
            "--experiment" => match it.next().map(String::as_str) {
                Some("sweep") => steps = false,
                Some("steps") => steps = true,
                Some(other) => return Err(Error::unknown("experiment", other, &["sweep", "steps"])),
                None => return Err(Error::parse("--experiment", "missing value (sweep or steps)")),
            },
            other => {
                return Err(Error::unknown("option", other, &["--seed", "--out", "--set", "--experiment"]))
            }
        }
    }
    // `drawn`: one of the single-effect mysteries, chosen by the seed, name withheld.
    let hidden = hidden_effects(name, seed)?;
    // The experiment (trajectory, sensor, controller) can be changed with --set.
    let mut cfg = if steps { step_experiment(&hidden, seed) } else { experiment(&hidden, seed) };
    apply_sets(&mut cfg, &sets)?;
    let m = measure(cfg)?;
    match out {
        Some(path) => {
            let f = std::fs::File::create(&path).map_err(|e| Error::Io(format!("creating {path}: {e}")))?;
            write_csv(&m, std::io::BufWriter::new(f))?;
            println!("wrote {} samples to {path}", m.len());
        }
        None => write_csv(&m, std::io::stdout().lock())?,
    }
    Ok(())
}

/// `arclab lesson [ID] [--json]`: list the lessons, or run one's two slots and judge its
/// claim.
fn lesson_cmd(rest: &[String]) -> Result<(), Error> {
    let json = rest.iter().any(|a| a == "--json");
    let ids: Vec<&String> = rest.iter().filter(|a| !a.starts_with("--")).collect();
    if let Some(flag) = rest.iter().find(|a| a.starts_with("--") && *a != "--json") {
        return Err(Error::unknown("option", flag, &["--json"]));
    }
    let Some(id) = ids.first() else {
        for l in LESSONS {
            println!("{:<26} {}", l.id, l.title);
        }
        return Ok(());
    };
    let l = lesson(id)?;
    let (v, [ma, mb]) = run_lesson(l)?;
    if json {
        let out = json!({ "lesson": l, "verdict": v, "figures": [ma, mb] });
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| Error::Io(e.to_string()))?);
    } else {
        println!("{}\n", l.title);
        println!("Look at: {}", l.look_at);
        println!("Question: {}\n", l.question);
        println!("A: {}, B: {}", l.slots[0].label, l.slots[1].label);
        println!("Claim: {}", v.claim);
        println!("{}", v.explanation);
    }
    if v.held {
        Ok(())
    } else {
        Err(Error::invalid(format!("lesson {}", l.id), "its claim did not hold on this run"))
    }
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
        "diagnose" => diagnose_cmd(&args[1..]),
        "fit" => fit_cmd(&args[1..]),
        "steps" => steps_cmd(&args[1..]),
        "mystery" => mystery_cmd(&args[1..]),
        "lesson" => lesson_cmd(&args[1..]),
        "help" | "--help" | "-h" => {
            println!("{USAGE}");
            Ok(())
        }
        other => Err(Error::unknown(
            "command",
            other,
            &[
                "presets",
                "controllers",
                "config",
                "simulate",
                "diagnose",
                "fit",
                "steps",
                "mystery",
                "lesson",
                "help",
            ],
        )),
    }
}

fn main() -> ExitCode {
    // `arclab diagnose m.csv | head`: a reader that stops early closes the pipe, and
    // `println!` panics on the failed write. That is the reader's choice, not an error:
    // leave quietly, as Unix tools do (exit status 141 = 128 + SIGPIPE).
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let text = info
            .payload()
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| info.payload().downcast_ref::<&str>().copied())
            .unwrap_or("");
        if text.contains("Broken pipe") {
            std::process::exit(141);
        }
        default_hook(info);
    }));
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Error::Io(msg)) if msg.contains("Broken pipe") => ExitCode::from(141),
        Err(e) => {
            eprintln!("arclab: error: {e}");
            ExitCode::from(2)
        }
    }
}
