//! The commands for class: `lesson`, `mystery`, and the lists of presets and controllers.

use arclab::identify::data::measurement::write_csv;
use arclab::sim::control::ControllerKind;
use arclab::sim::settings::apply_sets;
use arclab::teach::lesson_list::{lesson, LESSONS};
use arclab::teach::lessons::{run as run_lesson, run_counterfactual};
use arclab::teach::mysteries::{experiment, hidden_effects, measure, mysteries, step_experiment};
use arclab::teach::presets::{preset, PRESET_NAMES};
use arclab::teach::summary::summary;
use arclab::Error;
use serde_json::json;

use crate::args::{Experiment, LessonArgs, MysteryArgs};
use crate::io::{create, print_json};

/// `arclab presets`.
pub fn presets() -> Result<(), Error> {
    for name in PRESET_NAMES {
        let p = preset(name)?;
        println!("{name:<24} {}", p.description);
    }
    Ok(())
}

/// `arclab controllers`.
pub fn controllers() {
    for kind in ControllerKind::ALL {
        println!("{kind}");
    }
}

/// `arclab lesson [ID] [--json]`: list the lessons, or run one's two slots and judge its
/// claim, then its counterfactual (the mechanism removed); a claim or a counterfactual
/// that did not hold is an error (exit 2). `arclab lesson --summary [--csv] [--json]`:
/// every lesson, who wins where and by how much.
pub fn lesson_cmd(a: &LessonArgs) -> Result<(), Error> {
    if a.summary {
        let s = summary()?;
        if a.csv {
            print!("{}", s.csv());
        } else if a.json {
            print_json(&json!({ "summary": s, "lines": s.lines() }))?;
        } else {
            for r in &s.rows {
                let fig = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{:.3}", v * 1e6));
                println!(
                    "{:<24} {:<22} {:>9} {:<22} {:>9} µm  {}",
                    r.id,
                    r.a,
                    fig(r.a_m),
                    r.b,
                    fig(r.b_m),
                    if r.held { "held" } else { "FAILED" }
                );
            }
            println!();
            for l in s.lines() {
                println!("{l}");
            }
        }
        let bad: Vec<&str> =
            s.rows.iter().filter(|r| !r.held || !r.counterfactual_held).map(|r| r.id).collect();
        if !bad.is_empty() {
            return Err(Error::invalid("lesson --summary", format!("did not hold: {}", bad.join(", "))));
        }
        return Ok(());
    }
    let Some(id) = &a.id else {
        for l in LESSONS {
            println!("{:<26} {}", l.id, l.title);
        }
        return Ok(());
    };
    let l = lesson(id)?;
    let (v, [ma, mb]) = run_lesson(l)?;
    let (cv, [ca, cb]) = run_counterfactual(l)?;
    if a.json {
        print_json(&json!({
            "lesson": l,
            "verdict": v,
            "figures": [ma, mb],
            "counterfactual": { "verdict": cv, "figures": [ca, cb] },
        }))?;
    } else {
        println!("{}\n", l.title);
        println!("Look at: {}", l.look_at);
        println!("Question: {}\n", l.question);
        println!("A: {}, B: {}", l.slots[0].label, l.slots[1].label);
        println!("Claim {}: {}", if v.held { "held" } else { "failed" }, v.claim);
        println!("{}", v.explanation);
        println!("\nWithout the mechanism ({}): {}", l.counterfactual.mechanism, cv.text);
    }
    if !v.held {
        Err(Error::invalid(format!("lesson {}", l.id), "its claim did not hold on this run"))
    } else if !cv.held {
        Err(Error::invalid(format!("lesson {}", l.id), "its counterfactual did not close the gap"))
    } else {
        Ok(())
    }
}

/// `arclab mystery [NAME|drawn]`: the list, or one rig's measurement without the answer.
pub fn mystery_cmd(a: &MysteryArgs) -> Result<(), Error> {
    let Some(name) = &a.name else {
        for m in mysteries() {
            println!("{}", m.name);
        }
        return Ok(());
    };
    // `drawn`: one of the single-effect mysteries, chosen by the seed, name withheld.
    let hidden = hidden_effects(name, a.seed)?;
    // The experiment (trajectory, sensor, controller) can be changed with --set.
    let mut cfg = match a.experiment {
        Experiment::Sweep => experiment(&hidden, a.seed),
        Experiment::Steps => step_experiment(&hidden, a.seed),
    };
    apply_sets(&mut cfg, &a.sets)?;
    let m = measure(cfg)?;
    match &a.out {
        Some(path) => {
            write_csv(&m, std::io::BufWriter::new(create(path)?))?;
            println!("wrote {} samples to {}", m.len(), path.display());
        }
        None => write_csv(&m, std::io::stdout().lock())?,
    }
    Ok(())
}
