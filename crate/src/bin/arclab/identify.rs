//! The identification commands: `diagnose`, `fit` and `steps`.

use std::path::Path;

use arclab::identify::data::measurement::{read_csv_with, ForceUnit};
use arclab::identify::data::model_file::parse_model_names;
use arclab::identify::diagnosis::report::{diagnosis_text, fit_text, record_text};
use arclab::identify::experiments::steps::analyse_steps_with;
use arclab::identify::{candidates_named, IdentifyConfig, Session};
use arclab::Error;

use arclab::identify::diagnosis::report::force;
use arclab::identify::model::saved::SavedModel;

use arclab::identify::views::closed_loop::{
    controller_in_comments, controller_words, ladder_text, LoopFigures, MeasuredLoop,
};
use arclab::sim::control::ControllerConfig;
use arclab::sim::run::SimConfig;
use arclab::sim::settings::apply_sets;

use crate::args::{CompareArgs, DataArgs, DiagnoseArgs, FitArgs, LoopArgs, StepsArgs};
use crate::io::{print_json, read_json, read_text};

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
    let kinds = candidates_named(&refs)?;
    let lp = measured_loop(&a.closed_loop, &session)?;
    let rungs = match &lp {
        Some(lp) => session.closed_loop_ladder(lp, &kinds)?,
        None => Vec::new(),
    };
    let f = session.fitted(&kinds)?;
    if a.data.json {
        let mut out = serde_json::json!({ "model": f.model, "fit": f.fit, "record": quality });
        if let Some(lp) = &lp {
            let light: Vec<_> = rungs
                .iter()
                .map(|r| {
                    let c = &r.closed_loop;
                    serde_json::json!({
                        "effects": r.effects,
                        "heldout_rms": r.heldout_rms,
                        "position_error_rms_m": c.position_error_rms_m,
                        "position_error_counts": c.position_error_counts(),
                        "position_error_max_m": c.position_error_max_m,
                        "tracking_rms_measured_m": c.tracking_rms_measured_m,
                        "tracking_rms_simulated_m": c.tracking_rms_simulated_m,
                        "input_error_rms": c.input_error_rms,
                        "stopped": c.stopped,
                    })
                })
                .collect();
            out["closed_loop"] = serde_json::json!({ "loop": lp, "rungs": light });
        }
        return print_json(&out);
    }
    print!("{record}{}", fit_text(&f.fit));
    if let Some(lp) = &lp {
        print!("{}", ladder_text(lp, &rungs, session.measurement().force_unit));
    }
    Ok(())
}

/// The loop of `--closed-loop`: the controller named, read from the record's comment
/// or from a file, its gains edited by `--gain`, the encoder from `--encoder-um` or
/// the record's own quantum.
fn measured_loop(a: &LoopArgs, session: &Session) -> Result<Option<MeasuredLoop>, Error> {
    let Some(spec) = a.controller.as_deref().map(str::trim) else { return Ok(None) };
    let m = session.measurement();
    let controller = if spec == "record" {
        controller_in_comments(&m.comments)?.ok_or_else(|| {
            Error::invalid(
                "--closed-loop record",
                "the record names no controller (no `# controller: {...}` comment line): name it and its gains, e.g. --closed-loop pid --gain kp_v_per_m=1800",
            )
        })?
    } else if spec.ends_with(".json") {
        let path = std::path::Path::new(spec);
        serde_json::from_value(read_json(path)?)
            .map_err(|e| Error::parse(path.display().to_string(), format!("not a controller: {e}")))?
    } else {
        ControllerConfig::default_named(spec)?
    };
    let mut cfg = SimConfig { controller, ..SimConfig::default() };
    let sets: Vec<String> = a.gains.iter().map(|g| format!("controller.{}", g.trim())).collect();
    apply_sets(&mut cfg, &sets)?;
    let quantum_m = match a.encoder_um {
        Some(q) if q.is_finite() && q >= 0.0 => q * 1e-6,
        Some(q) => {
            return Err(Error::invalid(
                "--encoder-um",
                format!("{q} must be a finite count of at least 0 um"),
            ))
        }
        None => session.signals().quantum_m.unwrap_or(0.0),
    };
    Ok(Some(MeasuredLoop::lab(cfg.controller, quantum_m)))
}

/// `arclab compare`.
pub fn compare_cmd(a: &CompareArgs) -> Result<(), Error> {
    let saved = SavedModel::parse(&read_text(&a.model)?, &a.model.display().to_string())?;
    let mut session = load(&a.data)?;
    let unit = session.measurement().force_unit;
    // One judgement of the saved model (and of its loop, when asked for); the refit it
    // holds for reference is the session's, fitted once.
    let lp = measured_loop(&a.closed_loop, &session)?;
    let v = session.validate_saved(&saved, lp.as_ref())?;
    let c = &v.comparison;
    if a.data.json {
        let refit = &session.fitted(&saved.kinds())?.fit;
        let mut out = serde_json::json!({ "comparison": c, "refit": refit, "model": saved });
        if let Some(cl) = &v.closed_loop {
            out["closed_loop"] = serde_json::to_value(cl).map_err(|e| Error::Io(e.to_string()))?;
        }
        return print_json(&out);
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
    let above = 100.0 * (c.residual_rms / v.refit_residual_rms - 1.0);
    println!(
        "the same effects refitted here: residual RMS {} (the saved model's is {:.1} % {})",
        force(v.refit_residual_rms, unit),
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
    if let (Some(lp), Some([mine, refit])) = (&lp, &v.closed_loop) {
        let counts =
            |f: &LoopFigures| f.position_error_counts.map_or(String::new(), |n| format!(" ({n:.1} counts)"));
        println!(
            "closed loop ({} on this record's yd, encoder {:.3} um, no noise): the saved model against the measured position {:.3} um RMS{}, at most {:.3} um; the same effects refitted here {:.3} um RMS{}",
            controller_words(&lp.controller),
            lp.quantum_m * 1e6,
            mine.position_error_rms_m * 1e6,
            counts(mine),
            mine.position_error_max_m * 1e6,
            refit.position_error_rms_m * 1e6,
            counts(refit)
        );
        println!("  {}", mine.words);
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
