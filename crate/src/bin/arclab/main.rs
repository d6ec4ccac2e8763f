//! `arclab`: the ARC Lab command line. `arclab --help` lists the subcommands and
//! `arclab SUBCOMMAND --help` their options:
//!
//! ```text
//! arclab presets | controllers
//! arclab config   [--preset NAME] [--controller NAME] [--config FILE.json] [--set key=value ...]
//! arclab simulate [same] [--out run.csv [--every N]] [--json] [--window t0,t1]
//! arclab diagnose DATA.csv [--model MODEL.json] [--cutoff-hz HZ] [--json]
//! arclab fit      DATA.csv --effects a,b,c [--cutoff-hz HZ] [--json]
//! arclab steps    DATA.csv [--json]
//! arclab lesson   [ID] [--json] | --summary [--csv | --json]
//! arclab mystery  [NAME|drawn] [--seed N] [--experiment sweep|steps] [--set key=value ...] [--out data.csv]
//! ```

// The CLI is native only; the wasm build of the crate has the page instead.
#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
mod args;
#[cfg(not(target_arch = "wasm32"))]
mod identify;
#[cfg(not(target_arch = "wasm32"))]
mod io;
#[cfg(not(target_arch = "wasm32"))]
mod run;
#[cfg(not(target_arch = "wasm32"))]
mod teach;

#[cfg(not(target_arch = "wasm32"))]
fn dispatch(cli: &args::Cli) -> Result<(), arclab::Error> {
    use args::Command;
    match &cli.command {
        Command::Presets => teach::presets(),
        Command::Controllers => {
            teach::controllers();
            Ok(())
        }
        Command::Config(a) => run::config(a),
        Command::Simulate(a) => run::simulate(a),
        Command::Diagnose(a) => identify::diagnose_cmd(a),
        Command::Fit(a) => identify::fit_cmd(a),
        Command::Compare(a) => identify::compare_cmd(a),
        Command::Steps(a) => identify::steps_cmd(a),
        Command::Lesson(a) => teach::lesson_cmd(a),
        Command::Mystery(a) => teach::mystery_cmd(a),
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use clap::Parser;
    use std::process::ExitCode;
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
    // Usage errors (an unknown flag, with the nearest one suggested; a missing value)
    // are clap's: message on standard error, exit 2; --help and --version exit 0.
    let cli = args::Cli::parse();
    match dispatch(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(arclab::Error::Io(msg)) if msg.contains("Broken pipe") => ExitCode::from(141),
        Err(e) => {
            eprintln!("arclab: error: {e}");
            ExitCode::from(2)
        }
    }
}
