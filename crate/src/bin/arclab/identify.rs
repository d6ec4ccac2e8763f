//! The identification commands: `diagnose`, `fit` and `steps`.

use std::path::Path;

use arclab::identify::steps::analyse_steps;
use arclab::identify::{diagnose, fit_effects, prepare_measurement, IdentifyConfig, ModelEffect, Signals};
use arclab::measurement::read_csv;
use arclab::model_file::parse_model_names;
use arclab::Error;

use crate::args::{DataArgs, DiagnoseArgs, FitArgs, StepsArgs};
use crate::io::print_json;

/// The measurement read and prepared (filtered derivatives) with the options given.
fn load(a: &DataArgs) -> Result<(IdentifyConfig, Signals), Error> {
    let mut cfg = IdentifyConfig::default();
    if let Some(hz) = a.cutoff_hz {
        cfg.cutoff_hz = hz;
    }
    cfg.validate()?;
    let data = read_csv(&a.data)?;
    let s = prepare_measurement(&data, &cfg)?;
    Ok((cfg, s))
}

/// The effect names of a `--model` file (see [`arclab::model_file`]).
fn model_names(path: &Path) -> Result<Vec<String>, Error> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Error::Io(format!("reading {}: {e}", path.display())))?;
    parse_model_names(&text, &path.display().to_string())
}

/// `arclab diagnose`.
pub fn diagnose_cmd(a: &DiagnoseArgs) -> Result<(), Error> {
    let (cfg, s) = load(&a.data)?;
    let names = match &a.model {
        Some(p) => model_names(p)?,
        None => Vec::new(),
    };
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let (model, _) = fit_effects(&s, &refs, &cfg)?;
    let d = diagnose(&s, &model, cfg.folds)?;
    if a.data.json {
        return print_json(&d);
    }
    let with = if names.is_empty() { String::new() } else { format!(" + {}", names.join(" + ")) };
    println!("model: inertia + viscous + Coulomb{with}");
    println!(
        "fit {:.2} %, residual RMS {:.4} V (held-out {:.4} V), {} samples",
        d.fit.fit_percent,
        d.fit.residual_rms,
        d.fit.heldout_rms,
        s.len()
    );
    for (k, v) in &d.fit.params {
        println!("  {k:<28} {v:>12.6}");
    }
    println!(
        "where it fails: {}",
        if d.regions.is_empty() { "nowhere in particular".into() } else { d.regions.join("; ") }
    );
    println!("\n{:<11} {:>14} {:>10} {:>7}  parameters", "candidate", "residual V", "explains", "blocks");
    for c in &d.candidates {
        let params: Vec<String> = c.params.iter().map(|(k, v)| format!("{k} = {v:.5}")).collect();
        println!(
            "{:<11} {:>14.5} {:>9.1}% {:>7}  {}",
            c.effect,
            c.residual_rms_after,
            100.0 * c.explained_fraction,
            c.blocks_improved,
            params.join(", ")
        );
        for v in &c.violations {
            println!("{:<11} not physical here: {v}", "");
        }
        for k in &c.collinear {
            println!("{:<11} {k}", "");
        }
    }
    for v in &d.fit.violations {
        println!("model: {v}");
    }
    println!(
        "noise floor: {:.4} V (position noise {:.3} um{}); held-out residual {:.2}x the floor",
        d.floor.force_rms_v,
        d.floor.position_noise_m * 1e6,
        d.floor.quantum_m.map_or_else(String::new, |q| format!(", encoder quantum {:.3} um", q * 1e6)),
        d.floor.ratio
    );
    match &d.verdict {
        Some(v) => {
            println!("\nverdict: {v}");
            if let Some(c) = d.candidates.iter().find(|c| &c.effect == v) {
                println!("  {}", c.explanation);
            }
        }
        None => println!("\nverdict: {}", d.status.describe()),
    }
    for r in &d.unexplained {
        println!("  left: {}", r.describe());
    }
    if let Some(amb) = &d.ambiguity {
        println!("note: {amb}");
    }
    for u in &d.untested {
        println!("not tested: {u}");
    }
    Ok(())
}

/// `arclab fit`.
pub fn fit_cmd(a: &FitArgs) -> Result<(), Error> {
    let (cfg, s) = load(&a.data)?;
    let names: Vec<&str> = a.effects.iter().map(|e| e.trim()).filter(|e| !e.is_empty()).collect();
    let refs = names;
    let (model, report): (Vec<ModelEffect>, _) = fit_effects(&s, &refs, &cfg)?;
    if a.data.json {
        return print_json(&serde_json::json!({ "model": model, "fit": report }));
    }
    println!(
        "fit {:.2} %, residual RMS {:.4} V (held-out {:.4} V)",
        report.fit_percent, report.residual_rms, report.heldout_rms
    );
    for (k, v) in &report.params {
        println!("  {k:<28} {v:>12.6}");
    }
    for v in &report.violations {
        println!("not physical here: {v}");
    }
    for k in &report.collinear {
        println!("collinear: {k}");
    }
    Ok(())
}

/// `arclab steps`.
pub fn steps_cmd(a: &StepsArgs) -> Result<(), Error> {
    let json = a.json;
    let data = read_csv(&a.data)?;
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
