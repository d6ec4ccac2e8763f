//! The commands for class: `lesson`, `mystery`, and the lists of presets and controllers.

use arclab::identify::data::measurement::write_csv;
use arclab::sim::control::ControllerKind;
use arclab::sim::settings::apply_sets;
use arclab::teach::lessons::{lesson, run as run_lesson, LESSONS};
use arclab::teach::mysteries::{experiment, hidden_effects, measure, mysteries, step_experiment};
use arclab::teach::presets::{preset, PRESET_NAMES};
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
/// claim; a claim that did not hold is an error (exit 2).
pub fn lesson_cmd(a: &LessonArgs) -> Result<(), Error> {
    let Some(id) = &a.id else {
        for l in LESSONS {
            println!("{:<26} {}", l.id, l.title);
        }
        return Ok(());
    };
    let l = lesson(id)?;
    let (v, [ma, mb]) = run_lesson(l)?;
    if a.json {
        print_json(&json!({ "lesson": l, "verdict": v, "figures": [ma, mb] }))?;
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
