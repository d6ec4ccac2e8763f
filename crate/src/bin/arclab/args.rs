//! The command line, declared with clap: every subcommand has `--help`, misspelt flags
//! get a suggestion, and usage errors exit with status 2.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

const SET_HELP: &str = "--set edits the configuration, at any depth: controller.k1_per_s=500, \
rig.lugre.sigma0_v_per_m=8000, rig.cogging=on, sensor.resolution_m=2e-8, \
controller.gamma=[10,10,1,2000]. `arclab config` prints every key; a misspelt key gets the \
nearest valid one.

Exit status: 0 done, 2 an error (bad input, a run that diverged, a claim that did not \
hold), 141 the reader closed the pipe.";

/// ARC Lab: a simulated iron-core linear-motor stage (friction, cogging, ripple, a 5 kHz
/// quantised encoder) under PID and Bin Yao's adaptive robust controllers, and the
/// identification of a real rig's log against the same physics.
#[derive(Debug, Parser)]
#[command(name = "arclab", version, after_help = SET_HELP, propagate_version = true)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the paper's runs (trajectory and sensor of each figure).
    Presets,
    /// List the controllers.
    Controllers,
    /// Print the full configuration of a run as JSON (every key --set can edit).
    Config(RunArgs),
    /// Run a simulation and print the paper's figures (over a window of time with
    /// --window), whether the amplifier can drive the reference, and whether each
    /// estimate converged.
    #[command(after_help = SET_HELP)]
    Simulate(SimulateArgs),
    /// Fit the model (inertia + viscous + Coulomb, plus the effects of --model) to a
    /// measurement and rank the effects it lacks.
    Diagnose(DiagnoseArgs),
    /// Fit the base model plus the effects given (--save writes the fitted model).
    Fit(FitArgs),
    /// Judge a saved model (`fit --save`) on another record, nothing refitted: fit,
    /// residual against this record's noise floor, each effect's share, where it fails,
    /// and the same model refitted here for reference.
    Compare(CompareArgs),
    /// Read a presliding step experiment (Fig. 2 of the paper): the settled displacement
    /// of each input level, sigma0, break-away, and whether the rig has bristles.
    Steps(StepsArgs),
    /// List the lessons, or run one: both slots, the question, and whether its claim held.
    Lesson(LessonArgs),
    /// List the mystery rigs, or run one and write its measurement (t, u, x, yd) without
    /// the answer.
    Mystery(MysteryArgs),
}

/// Which run: a preset, a controller, an optional configuration file, and edits.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The paper's run (see `arclab presets`).
    #[arg(long, default_value = "paper-high-speed", value_name = "NAME")]
    pub preset: String,
    /// The controller (see `arclab controllers`).
    #[arg(long, default_value = "dcarc", value_name = "NAME")]
    pub controller: String,
    /// A full configuration as JSON (as `arclab config` prints it); replaces --preset's.
    #[arg(long, value_name = "FILE.json")]
    pub config: Option<PathBuf>,
    /// Edit one key of the configuration (repeatable): key=value.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Your own stage: the rig's mass, friction and effects from a model saved by
    /// `arclab fit DATA.csv --effects ... --save MODEL.json` (the travel, amplifier and
    /// current loop stay the preset's; --set edits come after).
    #[arg(long = "rig-model", value_name = "MODEL.json")]
    pub rig_model: Option<PathBuf>,
    /// With --rig-model: the model's force unit per volt of the lab's command (N/V for
    /// a model fitted in newtons: the motor's force constant times the amplifier's gain).
    #[arg(long = "u-gain", value_name = "UNIT_PER_V", requires = "rig_model")]
    pub u_gain: Option<f64>,
}

/// `arclab simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// The run.
    #[command(flatten)]
    pub run: RunArgs,
    /// Write the record as CSV, streamed while the run goes (t, u, x first: a simulated
    /// run is also a measurement).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// With --out: write every Nth sample only (the figures still use every sample).
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
    pub every: u32,
    /// Print the figures as JSON.
    #[arg(long)]
    pub json: bool,
    /// The figures over this window of time only, in seconds: t0,t1.
    #[arg(long, value_name = "T0,T1", value_parser = parse_window)]
    pub window: Option<Window>,
}

/// A window of time [s].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// Start [s].
    pub t0_s: f64,
    /// End [s].
    pub t1_s: f64,
}

/// Parses `t0,t1` (seconds, t0 < t1, finite).
fn parse_window(text: &str) -> Result<Window, String> {
    let bad = || format!("expected t0,t1 in seconds with t0 < t1, got {:?}", arclab::error::echo(text));
    let (a, b) = text.split_once(',').ok_or_else(bad)?;
    let (Ok(t0_s), Ok(t1_s)) = (a.trim().parse::<f64>(), b.trim().parse::<f64>()) else {
        return Err(bad());
    };
    if !(t0_s.is_finite() && t1_s.is_finite() && t0_s < t1_s) {
        return Err(bad());
    }
    Ok(Window { t0_s, t1_s })
}

/// Unit of the input column `u` when its header names none.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum UUnit {
    /// Volts of motor command (the paper's unit).
    #[value(name = "V")]
    Volt,
    /// Millivolts (read as volts / 1000).
    #[value(name = "mV")]
    Millivolt,
    /// Newtons: every force and the mass (kg) are then reported in N.
    #[value(name = "N")]
    Newton,
    /// Amperes of motor current.
    #[value(name = "A")]
    Ampere,
}

impl From<UUnit> for arclab::identify::data::measurement::InputUnit {
    fn from(u: UUnit) -> Self {
        use arclab::identify::data::measurement::InputUnit;
        match u {
            UUnit::Volt => InputUnit::Volt,
            UUnit::Millivolt => InputUnit::Millivolt,
            UUnit::Newton => InputUnit::Newton,
            UUnit::Ampere => InputUnit::Ampere,
        }
    }
}

/// Unit of the position columns `x` and `yd` when their header names none.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum XUnit {
    /// Metres.
    #[value(name = "m")]
    Metre,
    /// Millimetres.
    #[value(name = "mm")]
    Millimetre,
    /// Micrometres.
    #[value(name = "um")]
    Micrometre,
    /// Nanometres.
    #[value(name = "nm")]
    Nanometre,
    /// Encoder counts (their size from --count-m or a `# count_m = ...` comment).
    #[value(name = "counts")]
    Counts,
}

impl From<XUnit> for arclab::identify::data::measurement::PositionUnit {
    fn from(x: XUnit) -> Self {
        use arclab::identify::data::measurement::PositionUnit;
        match x {
            XUnit::Metre => PositionUnit::Metre,
            XUnit::Millimetre => PositionUnit::Millimetre,
            XUnit::Micrometre => PositionUnit::Micrometre,
            XUnit::Nanometre => PositionUnit::Nanometre,
            XUnit::Counts => PositionUnit::Counts,
        }
    }
}

/// Units of a measurement file whose header names none (a header naming another unit
/// is refused), and the force per volt that reads volts as newtons.
#[derive(Debug, Args)]
pub struct UnitArgs {
    /// Unit of u when the header says none (`u [N]` in the header does the same).
    #[arg(long = "u-unit", value_enum, value_name = "UNIT")]
    pub u_unit: Option<UUnit>,
    /// Unit of x and yd when the header says none (`x [mm]` in the header does the same).
    #[arg(long = "x-unit", value_enum, value_name = "UNIT")]
    pub x_unit: Option<XUnit>,
    /// Size of one encoder count [m], for x in counts.
    #[arg(long = "count-m", value_name = "M")]
    pub count_m: Option<f64>,
    /// The drive's force per volt of command [N/V] (the motor's force constant times the
    /// amplifier's gain): a u in volts is read as newtons, u times it, so masses come out
    /// in kg. (--u-unit N only names the unit of a u already in newtons.)
    #[arg(long = "u-gain", value_name = "N_PER_V", allow_negative_numbers = true)]
    pub u_gain: Option<f64>,
}

impl UnitArgs {
    /// The reader's options.
    pub fn options(&self) -> arclab::identify::data::measurement::ParseOptions {
        arclab::identify::data::measurement::ParseOptions {
            u_unit: self.u_unit.map(Into::into),
            x_unit: self.x_unit.map(Into::into),
            count_m: self.count_m,
            u_gain: self.u_gain,
        }
    }
}

/// Options shared by the identification commands.
#[derive(Debug, Args)]
pub struct DataArgs {
    /// The measurement: CSV with columns t [s], u [V], x [m]; a header may name other
    /// units (`t [ms]`, `u [N]`, `x [mm]`, ...; see the README).
    #[arg(value_name = "DATA.csv")]
    pub data: PathBuf,
    /// Units for a header without them.
    #[command(flatten)]
    pub units: UnitArgs,
    /// Low-pass cut-off of the filtered derivatives [Hz]; at most 0.45 of the sample
    /// rate (default 50 Hz).
    #[arg(long = "cutoff-hz", value_name = "HZ", allow_negative_numbers = true)]
    pub cutoff_hz: Option<f64>,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `arclab diagnose`.
#[derive(Debug, Args)]
pub struct DiagnoseArgs {
    /// The data and output options.
    #[command(flatten)]
    pub data: DataArgs,
    /// The effects already in the model: {"effects": ["cogging", ...]} or ["cogging", ...].
    #[arg(long, value_name = "MODEL.json")]
    pub model: Option<PathBuf>,
}

/// `arclab fit`.
#[derive(Debug, Args)]
pub struct FitArgs {
    /// The data and output options.
    #[command(flatten)]
    pub data: DataArgs,
    /// Effects to fit beyond the base, comma-separated; repeated flags add up.
    #[arg(long, value_name = "A,B,...", value_delimiter = ',', help = effects_help())]
    pub effects: Vec<String>,
    /// Write the fitted model (effects with their searched values, parameters with their
    /// units and standard errors, the record it came from) as JSON, for `arclab compare`.
    #[arg(long, value_name = "MODEL.json")]
    pub save: Option<PathBuf>,
    /// The loop the record was measured in, for the closed-loop check.
    #[command(flatten)]
    pub closed_loop: LoopArgs,
}

/// The controller that closed the record's loop: with it, each rung of the ladder
/// (the base, then each effect added in turn) is driven in closed loop on the record's
/// `yd` and its motion compared with the measured one.
#[derive(Debug, Args)]
pub struct LoopArgs {
    /// Run the fitted models in closed loop with this controller: a name (`arclab
    /// controllers`), `record` (the one the record's `# controller:` comment names, as
    /// mystery records do), or a JSON file holding a controller as `arclab config`
    /// prints it. Needs a `yd` column.
    #[arg(long = "closed-loop", value_name = "CONTROLLER")]
    pub controller: Option<String>,
    /// Set a gain of that controller (repeatable): key=value, e.g. kp_v_per_m=1800.
    #[arg(long = "gain", value_name = "KEY=VALUE", requires = "controller")]
    pub gains: Vec<String>,
    /// The encoder's count [um] for the simulated sensor, when the record's position
    /// steps do not show it (default: the quantum read from the record, else none).
    #[arg(long = "encoder-um", value_name = "UM", requires = "controller")]
    pub encoder_um: Option<f64>,
}

/// `arclab compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The data and output options.
    #[command(flatten)]
    pub data: DataArgs,
    /// The saved model (`arclab fit A.csv --effects ... --save MODEL.json`).
    #[arg(long, value_name = "MODEL.json")]
    pub model: PathBuf,
    /// The loop this record was measured in: the saved model (and the same effects
    /// refitted here) run in it on the record's `yd`.
    #[command(flatten)]
    pub closed_loop: LoopArgs,
}

/// `arclab steps`.
#[derive(Debug, Args)]
pub struct StepsArgs {
    /// The step experiment: CSV with columns t [s], u [V], x [m].
    #[arg(value_name = "DATA.csv")]
    pub data: PathBuf,
    /// Units for a header without them.
    #[command(flatten)]
    pub units: UnitArgs,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `arclab lesson`.
#[derive(Debug, Args)]
pub struct LessonArgs {
    /// The lesson to run; without it, the list.
    pub id: Option<String>,
    /// Print the lesson, its verdict and the figures as JSON.
    #[arg(long)]
    pub json: bool,
    /// Run every lesson and its counterfactual, and print who wins where and by how much.
    #[arg(long, conflicts_with = "id")]
    pub summary: bool,
    /// With --summary: print it as CSV, one row per lesson.
    #[arg(long, requires = "summary")]
    pub csv: bool,
}

/// The experiment run on a mystery rig.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Experiment {
    /// A sweep of speeds in both directions (for `diagnose`).
    Sweep,
    /// Presliding force steps (for `steps`).
    Steps,
}

/// `arclab mystery`.
#[derive(Debug, Args)]
pub struct MysteryArgs {
    /// The mystery rig; `drawn` picks one from the seed; without it, the list.
    pub name: Option<String>,
    /// Seed of the rig's noise and of `drawn`'s pick.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The experiment.
    #[arg(long, value_enum, default_value_t = Experiment::Sweep)]
    pub experiment: Experiment,
    /// Edit the experiment (repeatable): trajectory=..., sensor..., controller....
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Write the measurement here instead of standard output.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

/// The help of `--effects`: the catalogue's candidates, from the list of effects.
fn effects_help() -> String {
    let names: Vec<&str> = arclab::identify::candidates().iter().map(|k| k.name()).collect();
    format!("Effects to fit beyond the base, comma-separated; repeated flags add up ({})", names.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_declaration_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn windows() {
        assert_eq!(parse_window("0.5, 2").map(|w| (w.t0_s, w.t1_s)), Ok((0.5, 2.0)));
        for bad in ["1", "2,1", "a,b", "1,inf", "1,2,3"] {
            assert!(parse_window(bad).is_err(), "{bad}");
        }
    }
}
