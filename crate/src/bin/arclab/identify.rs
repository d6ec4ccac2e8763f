//! The identification commands: `diagnose`, `fit` and `steps`.

use std::path::Path;

use arclab::identify::data::measurement::{read_csv_with, ForceUnit};
use arclab::identify::data::model_file::parse_model_names;
use arclab::identify::diagnosis::report::{diagnosis_text, fit_text, record_text};
use arclab::identify::experiments::steps::analyse_steps_with;
use arclab::identify::{candidates_named, IdentifyConfig, Session};
use arclab::Error;

use arclab::identify::diagnosis::report::force;
use arclab::identify::model::saved::{compare, SavedModel};

use crate::args::{CompareArgs, DataArgs, DiagnoseArgs, FitArgs, StepsArgs};
use crate::io::{print_json, read_text};

/// The measurement read with the options given, prepared (filtered derivatives) and
/// checked: the identification's session on it.
fn load(a: &DataArgs) -> Result<Session, Error> {
    let mut cfg = IdentifyConfig::default();
    if let Some(hz) = a.cutoff_hz {
        cfg.cutoff_hz = hz;
    }
    cfg.validate()?;
    let data = read_csv_with(&a.data, &a.units.options())?;
    let mut session = Session::new(data, cfg)?;
    session.checked()?;
    Ok(session)
}

/// The effect names of a `--model` file (see [`arclab::identify::data::model_file`]).
fn model_names(path: &Path) -> Result<Vec<String>, Error> {
    parse_model_names(&read_text(path)?, &path.display().to_string())
}

/// `arclab diagnose`.
pub fn diagnose_cmd(a: &DiagnoseArgs) -> Result<(), Error> {
    let mut session = load(&a.data)?;
    let names = match &a.model {
        Some(p) => model_names(p)?,
        None => Vec::new(),
    };
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let samples = session.signals().len();
    let d = session.diagnosis(&candidates_named(&refs)?)?;
    if a.data.json {
        return print_json(d);
    }
    print!("{}", diagnosis_text(d, &refs, samples));
    Ok(())
}

/// `arclab fit`.
pub fn fit_cmd(a: &FitArgs) -> Result<(), Error> {
    let mut session = load(&a.data)?;
    let refs: Vec<&str> = a.effects.iter().map(|e| e.trim()).filter(|e| !e.is_empty()).collect();
    let record = record_text(session.quality(), session.measurement().force_unit);
    let quality = session.quality().clone();
    if let Some(path) = &a.save {
        let samples = session.signals().len();
        let f = session.fitted(&candidates_named(&refs)?)?;
        let saved = SavedModel::new(&f.model, &f.fit, &a.data.data.display().to_string(), samples);
        let text = serde_json::to_string_pretty(&saved).map_err(|e| Error::Io(e.to_string()))?;
        std::fs::write(path, text + "\n")
            .map_err(|e| Error::Io(format!("writing {}: {e}", path.display())))?;
    }
    let f = session.fitted(&candidates_named(&refs)?)?;
    if a.data.json {
        return print_json(&serde_json::json!({ "model": f.model, "fit": f.fit, "record": quality }));
    }
    print!("{record}{}", fit_text(&f.fit));
    Ok(())
}

/// `arclab compare`.
pub fn compare_cmd(a: &CompareArgs) -> Result<(), Error> {
    let saved = SavedModel::parse(&read_text(&a.model)?, &a.model.display().to_string())?;
    let mut session = load(&a.data)?;
    let unit = session.measurement().force_unit;
    let c = compare(&saved, session.signals(), unit)?;
    let refit = session.fitted(&saved.kinds())?.fit.clone();
    if a.data.json {
        return print_json(&serde_json::json!({ "comparison": c, "refit": refit, "model": saved }));
    }
    print!("{}", record_text(session.quality(), unit));
    let names: Vec<String> = saved.kinds().iter().map(ToString::to_string).collect();
    println!(
        "model: inertia + viscous + Coulomb{} from {} ({} samples, held-out residual {} there)",
        names.iter().map(|n| format!(" + {n}")).collect::<String>(),
        saved.source.file,
        saved.source.samples,
        force(saved.source.heldout_rms, unit)
    );
    println!(
        "on this record, nothing refitted: fit {:.2} %, residual RMS {} on {} samples; noise floor {}: {:.2}x the floor",
        c.fit_percent,
        force(c.residual_rms, unit),
        c.samples,
        force(c.floor_rms, unit),
        c.floor_ratio
    );
    let above = 100.0 * (c.residual_rms / refit.residual_rms - 1.0);
    println!(
        "the same effects refitted here: residual RMS {} (the saved model's is {:.1} % {})",
        force(refit.residual_rms, unit),
        above.abs(),
        if above >= 0.0 { "above it" } else { "below it" }
    );
    for (part, share) in &c.shares {
        println!("  {part:<18} force {:.1} % of the input's spread", 100.0 * share);
    }
    if c.regions.is_empty() {
        println!("where it fails: nowhere in particular");
    }
    for r in &c.regions {
        println!("where it fails: {}", r.describe_in(unit));
    }
    Ok(())
}

/// `arclab steps`.
pub fn steps_cmd(a: &StepsArgs) -> Result<(), Error> {
    let json = a.json;
    let data = read_csv_with(&a.data, &a.units.options())?;
    let r = analyse_steps_with(&data, data.force_unit == ForceUnit::Volt)?;
    if json {
        return print_json(&r);
    }
    let f = data.force_unit.symbol();
    println!(
        "{:>9}  {:>9}  {:>14}  {:>14}  settled",
        "t [s]",
        format!("u [{f}]"),
        "x - x0 [um]",
        "late [um]"
    );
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
        let level = r.friction_level_v.map_or(String::new(), |g| format!(", friction level {g:.4} {f}"));
        println!("sigma0 {s0:.0} {f}/m{level}");
    }
    for (dir, b) in ["+x", "-x"].iter().zip(r.breakaway_v) {
        if let Some(u) = b {
            println!("break-away in {dir} at {u:.4} {f} (the first level that did not settle)");
        }
    }
    println!("verdict: {}\n  {}", r.verdict, r.summary);
    Ok(())
}
