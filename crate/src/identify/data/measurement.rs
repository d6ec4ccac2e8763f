//! Measured runs in and out as CSV: the input of model identification.
//!
//! # Format
//!
//! Text with one header line naming the columns, then one line per sample:
//!
//! ```text
//! # rig 2, 2 m/s move, encoder 0.5 um
//! t,u,x,v,yd
//! 0e0,1.2e-1,0e0,0e0,0e0
//! 2e-4,1.3e-1,1e-7,5e-4,1e-7
//! ```
//!
//! - Required columns: `t` \[s\], `u` \[V\], `x` \[m\] (measured position). Optional: `v` [m/s]
//!   (velocity) and `yd` \[m\] (reference). Any other column is ignored, so the CSV the
//!   simulator exports ([`crate::sim::export::write_trace_csv`]) reads back as a measurement.
//! - Header names are trimmed and case-insensitive; `t_s`, `u_v`, `x_m`, `v_mps` and
//!   `yd_m` are accepted as aliases. A name may carry its unit in brackets:
//!   `t [s]`/`[ms]`; `u [V]`/`[mV]`/`[N]`/`[A]` (the force unit, kept for labels: a
//!   force in newtons is reported in newtons, mass in kg = N s^2/m); `x [m]`/`[mm]`/
//!   `[um]`/`[nm]`/`[counts]` (and the same for `yd`; counts need their size in a
//!   comment line `count_m = 5e-7`); `v [m/s]`/`[mm/s]`. Times and positions are
//!   converted to seconds and metres, millivolts to volts. Without units a column is
//!   in s, V, m as before (or as [`ParseOptions`] say). Naming one column twice (`t` and `t_s`) is an error;
//!   repeated names among the ignored columns are not.
//! - The separator is `,`, or `;` or a tab when the header uses that instead (chosen from
//!   the header: `,` if it has one, else `;` if it has one, else tab).
//! - Lines whose first non-blank character is `#` are comments, anywhere in the file;
//!   blank lines are skipped. Both still count in line numbers.
//! - Numbers are anything [`f64::from_str`](std::str::FromStr) accepts (`1.5`, `-2e-3`),
//!   surrounded by optional spaces; NaN and infinities are rejected.
//!
//! Every error is an [`Error::Parse`] whose location names the line (1-based, counting
//! comment and blank lines) and, where one applies, the column as the header spells it:
//! `line 12, column "u": "abc" is not a number`.
//!
//! # Checks
//!
//! [`Measurement::validate`] (run by [`parse_csv`], and usable on data built in memory)
//! asks for at least [`MIN_SAMPLES`] finite samples, strictly increasing and uniformly
//! sampled time (each step within 1 % of the median step), and plausible units: a
//! sample period in [1e-6 s, 1 s], |x| and |yd| <= 10 m, |u| <= 1000 V. The unit checks
//! are heuristics that catch millimetres, encoder counts, milliseconds and DAC counts.

use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;
use std::str::FromStr;

use crate::error::{Error, Result};

/// The unit of the input column `u`: the unit every force of the identification is
/// reported in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum ForceUnit {
    /// Volts of motor command (force over the force gain), as in the paper.
    #[default]
    #[serde(rename = "V")]
    Volt,
    /// Newtons.
    #[serde(rename = "N")]
    Newton,
    /// Amperes of motor current.
    #[serde(rename = "A")]
    Ampere,
}

impl ForceUnit {
    /// The unit's symbol (`"N"`).
    pub const fn symbol(self) -> &'static str {
        match self {
            ForceUnit::Volt => "V",
            ForceUnit::Newton => "N",
            ForceUnit::Ampere => "A",
        }
    }
}

impl ForceUnit {
    /// A force in this unit, four significant digits, with a milli prefix below one
    /// unit (`"1.790 N"`, `"12.34 mV"`).
    pub fn format(self, v: f64) -> String {
        let u = self.symbol();
        if v != 0.0 && v.abs() < 1.0 {
            format!("{} m{u}", sig4(v * 1e3))
        } else {
            format!("{} {u}", sig4(v))
        }
    }

    /// The unit's name in the plural (`"newtons"`).
    pub const fn plural(self) -> &'static str {
        match self {
            ForceUnit::Volt => "volts",
            ForceUnit::Newton => "newtons",
            ForceUnit::Ampere => "amperes",
        }
    }
}

impl std::fmt::Display for ForceUnit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.symbol())
    }
}

/// The unit the input column `u` is given in, when the file's header names none.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InputUnit {
    /// Volts of motor command (the paper's unit).
    #[default]
    Volt,
    /// Millivolts (read as volts / 1000).
    Millivolt,
    /// Newtons: every force and the mass (kg) are then reported in N.
    Newton,
    /// Amperes of motor current.
    Ampere,
}

impl InputUnit {
    /// Every input unit.
    pub const ALL: [InputUnit; 4] =
        [InputUnit::Volt, InputUnit::Millivolt, InputUnit::Newton, InputUnit::Ampere];

    /// The symbol, as in a header `u [mV]`.
    pub const fn symbol(self) -> &'static str {
        match self {
            InputUnit::Volt => "V",
            InputUnit::Millivolt => "mV",
            InputUnit::Newton => "N",
            InputUnit::Ampere => "A",
        }
    }

    /// The factor to the force unit, and that unit.
    const fn scale(self) -> (f64, ForceUnit) {
        match self {
            InputUnit::Volt => (1.0, ForceUnit::Volt),
            InputUnit::Millivolt => (1e-3, ForceUnit::Volt),
            InputUnit::Newton => (1.0, ForceUnit::Newton),
            InputUnit::Ampere => (1.0, ForceUnit::Ampere),
        }
    }

    /// The unit of a symbol (`"mV"`).
    ///
    /// # Errors
    /// An unknown symbol: the message names the valid ones.
    pub fn parse(symbol: &str) -> Result<Self> {
        let s = symbol.trim();
        Self::ALL
            .into_iter()
            .find(|u| u.symbol() == s)
            .ok_or_else(|| unknown_unit(s, "u", &Self::ALL.map(Self::symbol)))
    }
}

/// The unit the position columns `x` and `yd` are given in, when the header names none.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PositionUnit {
    /// Metres.
    #[default]
    Metre,
    /// Millimetres.
    Millimetre,
    /// Micrometres (`um` or `µm`).
    Micrometre,
    /// Nanometres.
    Nanometre,
    /// Encoder counts (their size from [`ParseOptions::count_m`] or a `# count_m = ...`
    /// comment).
    Counts,
}

impl PositionUnit {
    /// Every position unit.
    pub const ALL: [PositionUnit; 5] = [
        PositionUnit::Metre,
        PositionUnit::Millimetre,
        PositionUnit::Micrometre,
        PositionUnit::Nanometre,
        PositionUnit::Counts,
    ];

    /// The symbol, as in a header `x [mm]`.
    pub const fn symbol(self) -> &'static str {
        match self {
            PositionUnit::Metre => "m",
            PositionUnit::Millimetre => "mm",
            PositionUnit::Micrometre => "um",
            PositionUnit::Nanometre => "nm",
            PositionUnit::Counts => "counts",
        }
    }

    const fn scale(self) -> Scale {
        match self {
            PositionUnit::Metre => Scale::By(1.0),
            PositionUnit::Millimetre => Scale::By(1e-3),
            PositionUnit::Micrometre => Scale::By(1e-6),
            PositionUnit::Nanometre => Scale::By(1e-9),
            PositionUnit::Counts => Scale::Counts,
        }
    }

    /// The unit of a symbol (`"mm"`; `"µm"` is read as `"um"`).
    ///
    /// # Errors
    /// An unknown symbol: the message names the valid ones.
    pub fn parse(symbol: &str) -> Result<Self> {
        let s = symbol.trim();
        if s == "µm" {
            return Ok(PositionUnit::Micrometre);
        }
        Self::ALL
            .into_iter()
            .find(|u| u.symbol() == s)
            .ok_or_else(|| unknown_unit(s, "x", &["m", "mm", "um", "µm", "nm", "counts"]))
    }
}

impl std::str::FromStr for InputUnit {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Self::parse(s)
    }
}

impl std::str::FromStr for PositionUnit {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Self::parse(s)
    }
}

fn unknown_unit(given: &str, column: &str, known: &[&str]) -> Error {
    Error::invalid(
        format!("{column} unit"),
        format!("unknown unit \"{}\" for {column}; known: {}", crate::error::echo(given), known.join(", ")),
    )
}

/// Units for the columns of a file whose header does not name them (the CLI's and the
/// page's unit selector). A header that names another unit than the option is refused
/// (naming both): neither silently relabels the other.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ParseOptions {
    /// Unit of `u`; `None`: volts.
    pub u_unit: Option<InputUnit>,
    /// Unit of `x` and `yd`; `None`: metres.
    pub x_unit: Option<PositionUnit>,
    /// Size of one encoder count \[m\] for `counts` (else read from a comment line
    /// `count_m = ...`).
    pub count_m: Option<f64>,
    /// The drive's force per volt of `u` \[N/V\]: a `u` in volts (or millivolts) is
    /// multiplied by it and read as newtons (`--u-gain`).
    pub u_gain: Option<f64>,
}

/// Fewest samples a measurement may have: identification needs a few hundred.
pub const MIN_SAMPLES: usize = 200;

/// Most samples a measurement may have: identification holds about 210 bytes per
/// sample (signals, filtered derivatives, regressor columns), so 4 million samples (800 s
/// at 5 kHz) stay within about 0.9 GB, what a laptop and a browser tab survive.
pub const MAX_SAMPLES: usize = 4_000_000;

/// Largest measurement file read \[bytes\]: 4 million rows of five numbers fit well within.
pub const MAX_FILE_BYTES: u64 = 1_000_000_000;

/// Largest plausible |x| and |yd| \[m\]; more suggests millimetres or encoder counts.
const MAX_POSITION_M: f64 = 10.0;
/// Largest plausible |u| \[V\]; more suggests millivolts or DAC counts.
const MAX_INPUT_V: f64 = 1000.0;
/// Shortest plausible sample period \[s\].
const MIN_PERIOD_S: f64 = 1e-6;
/// Longest plausible sample period \[s\].
const MAX_PERIOD_S: f64 = 1.0;
/// Largest allowed deviation of one time step from the median step, relative.
const UNIFORM_TOLERANCE: f64 = 0.01;
/// Longest field text quoted in an error message [chars].
const MAX_QUOTED_CHARS: usize = 40;

/// A measured run: uniformly sampled t \[s\], u \[V\], x \[m\], optional v [m/s], yd \[m\].
///
/// All signal vectors have one entry per sample. Build one with [`parse_csv`] or
/// [`read_csv`], or in memory and then check it with [`Measurement::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Measurement {
    /// Sample times \[s\], strictly increasing and uniformly spaced.
    pub t_s: Vec<f64>,
    /// Control input \[V\] (the motor command, force in volts as everywhere in ARC Lab).
    pub u_v: Vec<f64>,
    /// Measured position \[m\].
    pub x_m: Vec<f64>,
    /// Measured or estimated velocity [m/s], when the file has a `v` column.
    pub v_mps: Option<Vec<f64>>,
    /// Reference position \[m\], when the file has a `yd` column.
    pub yd_m: Option<Vec<f64>>,
    /// The `#` comment lines in file order, without the `#` and one following space.
    pub comments: Vec<String>,
    /// The unit `u` (and so every force) is in.
    pub force_unit: ForceUnit,
}

/// The signals of a measurement, in the order they are checked and written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Col {
    T,
    U,
    X,
    V,
    Yd,
}

impl Col {
    const ALL: [Col; 5] = [Col::T, Col::U, Col::X, Col::V, Col::Yd];

    fn index(self) -> usize {
        self as usize
    }

    /// The canonical header name.
    fn name(self) -> &'static str {
        match self {
            Col::T => "t",
            Col::U => "u",
            Col::X => "x",
            Col::V => "v",
            Col::Yd => "yd",
        }
    }

    /// The alias with a unit suffix.
    fn alias(self) -> &'static str {
        match self {
            Col::T => "t_s",
            Col::U => "u_v",
            Col::X => "x_m",
            Col::V => "v_mps",
            Col::Yd => "yd_m",
        }
    }

    fn unit(self) -> &'static str {
        match self {
            Col::T => "s",
            Col::U => "V",
            Col::X | Col::Yd => "m",
            Col::V => "m/s",
        }
    }

    fn required(self) -> bool {
        matches!(self, Col::T | Col::U | Col::X)
    }

    /// The column a header name stands for, and the unit in brackets after it
    /// (`"u [N]"`), if any.
    fn from_header_with_unit(name: &str) -> (Option<Col>, Option<&str>) {
        match name.split_once('[') {
            Some((base, rest)) if rest.trim_end().ends_with(']') => {
                let unit = rest.trim_end().trim_end_matches(']').trim();
                (Col::from_header(base.trim()), Some(unit))
            }
            _ => (Col::from_header(name), None),
        }
    }

    /// The column a trimmed header name stands for, if any.
    fn from_header(name: &str) -> Option<Col> {
        Col::ALL
            .into_iter()
            .find(|c| name.eq_ignore_ascii_case(c.name()) || name.eq_ignore_ascii_case(c.alias()))
    }
}

/// Where the samples of a parsed file came from, for error messages.
struct Origin {
    /// Column names as the header spells them, by [`Col::index`].
    names: [String; 5],
    /// `(sample index, line)` wherever the line of a sample is not the line of the
    /// previous sample plus one (the first sample, and after comments or blank lines).
    breaks: Vec<(usize, usize)>,
}

impl Origin {
    /// The 1-based line of sample `k`.
    fn line_of(&self, k: usize) -> usize {
        let i = self.breaks.partition_point(|&(idx, _)| idx <= k);
        match i.checked_sub(1).and_then(|i| self.breaks.get(i)) {
            Some(&(idx, line)) => line + (k - idx),
            None => k + 1,
        }
    }
}

impl Measurement {
    /// Number of samples (the length of `t_s`).
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// Time from the first sample to the last \[s\] (0 when empty).
    pub fn duration_s(&self) -> f64 {
        match (self.t_s.first(), self.t_s.last()) {
            (Some(first), Some(last)) => last - first,
            _ => 0.0,
        }
    }

    /// Travelled range `max x - min x` \[m\] (0 when empty).
    pub fn range_m(&self) -> f64 {
        let (lo, hi) = self.x_m.iter().fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
        (hi - lo).max(0.0)
    }

    /// Mean sample period \[s\]: `(t_last - t_first) / (len - 1)`; NaN with fewer than two
    /// samples.
    pub fn sample_period_s(&self) -> f64 {
        match (self.t_s.first(), self.t_s.last()) {
            (Some(first), Some(last)) if self.t_s.len() >= 2 => (last - first) / (self.t_s.len() - 1) as f64,
            _ => f64::NAN,
        }
    }

    /// Checks the measurement, also for data built in memory: all vectors as long as
    /// `t_s`, at least [`MIN_SAMPLES`] samples, all values finite, `t_s` strictly
    /// increasing and near-uniform (every step within 1 % of the median step), and
    /// plausible units (sample period in [1e-6 s, 1 s], |x| and |yd| <= 10 m,
    /// |u| <= 1000 V).
    ///
    /// # Errors
    /// An [`Error::Parse`] at the first problem, located at the offending sample
    /// (`sample index 37, column "t"`, 0-based); [`parse_csv`] reports the file line
    /// instead (`line 40, column "t"`).
    pub fn validate(&self) -> Result<()> {
        self.validate_with(None)
    }

    /// The signal of one column, if present.
    fn column(&self, c: Col) -> Option<&[f64]> {
        match c {
            Col::T => Some(&self.t_s),
            Col::U => Some(&self.u_v),
            Col::X => Some(&self.x_m),
            Col::V => self.v_mps.as_deref(),
            Col::Yd => self.yd_m.as_deref(),
        }
    }

    /// Checks that every signal has one entry per sample.
    fn check_lengths(&self) -> Result<()> {
        let n = self.t_s.len();
        for c in Col::ALL {
            if let Some(col) = self.column(c) {
                if col.len() != n {
                    return Err(Error::parse(
                        format!("measurement, column \"{}\"", c.name()),
                        format!(
                            "{} samples, but t has {n}; every signal needs one value per sample",
                            col.len()
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    fn validate_with(&self, origin: Option<&Origin>) -> Result<()> {
        let at = |k: usize, c: Col| match origin {
            Some(o) => format!("line {}, column \"{}\"", o.line_of(k), o.names[c.index()]),
            None => format!("sample index {k}, column \"{}\"", c.name()),
        };
        self.check_lengths()?;
        let n = self.len();
        if n < MIN_SAMPLES {
            return Err(Error::parse(
                "measurement",
                format!("{n} samples; at least {MIN_SAMPLES} are needed to identify a model"),
            ));
        }
        for c in Col::ALL {
            if let Some(col) = self.column(c) {
                if let Some(k) = col.iter().position(|v| !v.is_finite()) {
                    return Err(Error::parse(at(k, c), format!("{} is not a finite number", col[k])));
                }
            }
        }
        let t = &self.t_s;
        if let Some(k) = t.windows(2).position(|w| w[1] <= w[0]) {
            return Err(Error::parse(
                at(k + 1, Col::T),
                format!(
                    "time {} s is not after the previous {} s; time must increase strictly",
                    t[k + 1],
                    t[k]
                ),
            ));
        }
        let period = self.sample_period_s();
        if period > MAX_PERIOD_S {
            return Err(Error::parse(
                "measurement, column \"t\"",
                format!(
                    "mean sample period {} s is longer than {MAX_PERIOD_S} s: \
                     t looks like milliseconds or sample numbers; expected seconds",
                    short(period)
                ),
            ));
        }
        if period < MIN_PERIOD_S {
            return Err(Error::parse(
                "measurement, column \"t\"",
                format!(
                    "mean sample period {} s is shorter than {MIN_PERIOD_S} s \
                     (over {} MHz): expected t in seconds",
                    short(period),
                    short(1e-6 / period)
                ),
            ));
        }
        let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let mid = steps.len() / 2;
        let median = *steps.select_nth_unstable_by(mid, f64::total_cmp).1;
        let tolerance = UNIFORM_TOLERANCE * median;
        if let Some(k) = t.windows(2).position(|w| ((w[1] - w[0]) - median).abs() > tolerance) {
            let step = t[k + 1] - t[k];
            return Err(Error::parse(
                at(k + 1, Col::T),
                format!(
                    "step {} s from the previous sample differs from the median step {} s \
                     by {:.1} %, more than {} %: sampling must be uniform (missing, repeated or \
                     jittered samples?)",
                    short(step),
                    short(median),
                    100.0 * (step - median).abs() / median,
                    100.0 * UNIFORM_TOLERANCE
                ),
            ));
        }
        for (c, limit, what) in [
            (Col::X, MAX_POSITION_M, "millimetres or encoder counts"),
            (Col::Yd, MAX_POSITION_M, "millimetres or encoder counts"),
            (Col::U, MAX_INPUT_V, "millivolts or DAC counts"),
        ] {
            let Some(col) = self.column(c) else { continue };
            if let Some(k) = col.iter().position(|v| v.abs() > limit) {
                let max = col.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
                return Err(Error::parse(
                    at(k, c),
                    format!(
                        "{} looks like {what}: |{}| is {} here and values go up to {}; expected {} \
                         (|{}| <= {limit} {})",
                        c.name(),
                        c.name(),
                        short(col[k].abs()),
                        short(max),
                        if c == Col::U { self.force_unit.plural() } else { "metres" },
                        c.name(),
                        if c == Col::U { self.force_unit.symbol() } else { c.unit() }
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// `v` rounded to 6 significant digits, for computed values in messages (a median step
/// of `0.0010000000000000009` reads as `0.001`).
fn short(v: f64) -> String {
    let rounded = format!("{v:.5e}").parse::<f64>().unwrap_or(v);
    format!("{rounded}")
}

/// `text` quoted for an error message, shortened if long.
fn quoted(text: &str) -> String {
    if text.chars().count() <= MAX_QUOTED_CHARS {
        format!("\"{text}\"")
    } else {
        let head: String = text.chars().take(MAX_QUOTED_CHARS).collect();
        format!("\"{head}...\"")
    }
}

fn separator_name(sep: char) -> &'static str {
    match sep {
        ',' => "\",\"",
        ';' => "\";\"",
        _ => "tab",
    }
}

/// Refuses, before parsing, a text of more than [`MAX_SAMPLES`] lines plus a thousand (for
/// comments and the header), with the figure.
fn check_size(text: &str) -> Result<()> {
    let lines =
        text.bytes().filter(|&b| b == b'\n').count().max(text.bytes().filter(|&b| b == b'\r').count());
    if lines > MAX_SAMPLES + 1000 {
        return Err(Error::parse(
            "measurement",
            format!(
                "{lines} lines ({:.0} MB): at most {MAX_SAMPLES} samples are read (about 0.9 GB of memory \
                 to identify them); cut the log to the moves of interest or decimate it",
                text.len() as f64 / 1e6
            ),
        ));
    }
    Ok(())
}

/// The lines of a text file ended by `\n`, `\r\n` or a lone `\r` (old Mac files, some
/// logger exports); the terminators are not part of the lines.
fn file_lines(text: &str) -> impl Iterator<Item = &str> {
    let mut rest = Some(text);
    std::iter::from_fn(move || {
        let t = rest?;
        match t.find(['\n', '\r']) {
            Some(i) => {
                let skip = if t[i..].starts_with("\r\n") { 2 } else { 1 };
                rest = Some(&t[i + skip..]).filter(|r| !r.is_empty());
                Some(&t[..i])
            }
            None => {
                rest = None;
                Some(t).filter(|l| !l.is_empty())
            }
        }
    })
}

/// Parses CSV text. Every error names the line (1-based, counting comment lines) and
/// the column by name, e.g. `line 12, column "u"`: `"abc" is not a number`.
///
/// See the [module documentation](self) for the format. The result has passed
/// [`Measurement::validate`].
///
/// # Errors
/// An [`Error::Parse`] for: no header; a missing required or a duplicate column; a line
/// with another number of fields than the header; a field that is not a finite number;
/// and every failed check of [`Measurement::validate`], located at the file line.
pub fn parse_csv(text: &str) -> Result<Measurement> {
    parse_csv_with(text, &ParseOptions::default())
}

/// How a column's numbers are converted, from the unit the file gives.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Scale {
    /// Multiply by this.
    By(f64),
    /// Encoder counts, of a size still to be found.
    Counts,
}

/// The scale to SI (volts for `u`) and the force unit of `unit` in column `c`.
fn unit_scale(c: Col, unit: &str, at: &str) -> Result<(Scale, Option<ForceUnit>)> {
    let u = unit.trim();
    let bad = |known: &[&str]| {
        Error::parse(
            at,
            format!(
                "unknown unit \"{}\" for {}; known: {}",
                crate::error::echo(u),
                c.name(),
                known.join(", ")
            ),
        )
    };
    Ok(match c {
        Col::U => given_scale(Given::Input(
            InputUnit::parse(u).map_err(|_| bad(&InputUnit::ALL.map(InputUnit::symbol)))?,
        )),
        Col::X | Col::Yd => given_scale(Given::Position(
            PositionUnit::parse(u).map_err(|_| bad(&["m", "mm", "um", "µm", "nm", "counts"]))?,
        )),
        Col::T => match u {
            "s" => (Scale::By(1.0), None),
            "ms" => (Scale::By(1e-3), None),
            _ => return Err(bad(&["s", "ms"])),
        },
        Col::V => match u {
            "m/s" => (Scale::By(1.0), None),
            "mm/s" => (Scale::By(1e-3), None),
            _ => return Err(bad(&["m/s", "mm/s"])),
        },
    })
}

/// A unit given for a column, by the header or by the options.
#[derive(Debug, Clone, Copy)]
enum Given {
    Input(InputUnit),
    Position(PositionUnit),
}

impl Given {
    fn symbol(self) -> &'static str {
        match self {
            Given::Input(u) => u.symbol(),
            Given::Position(p) => p.symbol(),
        }
    }
}

/// The scale (and the force unit, for `u`) of a given unit.
fn given_scale(given: Given) -> (Scale, Option<ForceUnit>) {
    match given {
        Given::Input(u) => {
            let (k, f) = u.scale();
            (Scale::By(k), Some(f))
        }
        Given::Position(p) => (p.scale(), None),
    }
}

/// Smallest encoder count accepted \[m\]: a picometre (interferometers resolve about 1e-11 m).
pub const MIN_COUNT_M: f64 = 1e-12;

/// Largest encoder count accepted \[m\]: 10 mm.
pub const MAX_COUNT_M: f64 = 1e-2;

/// The count size of a comment line `count_m = 5e-7` (or `count_m: 5e-7`).
fn count_from_comments(comments: &[String]) -> Option<f64> {
    comments.iter().find_map(|c| {
        let rest = c.trim().strip_prefix("count_m")?.trim_start();
        let rest = rest.strip_prefix('=').or_else(|| rest.strip_prefix(':'))?;
        f64::from_str(rest.trim()).ok().filter(|v| v.is_finite() && *v > 0.0)
    })
}

/// As [`parse_csv`], with units for the columns whose header names none.
///
/// # Errors
/// As [`parse_csv`]; an unknown unit, or counts without a count size.
pub fn parse_csv_with(text: &str, opts: &ParseOptions) -> Result<Measurement> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    check_size(text)?;
    if let Some(c) = opts.count_m {
        if !(MIN_COUNT_M..=MAX_COUNT_M).contains(&c) {
            return Err(Error::invalid(
                "--count-m",
                format!(
                    "{} m is not the size of one encoder count: it must be between {} and {} m (0.5 um is {})",
                    crate::error::num(c),
                    crate::error::num(MIN_COUNT_M),
                    crate::error::num(MAX_COUNT_M),
                    crate::error::num(5e-7)
                ),
            ));
        }
    }
    let mut comments = Vec::new();
    let mut lines = file_lines(text).enumerate().map(|(i, l)| (i + 1, l));

    // The header: the first line that is neither blank nor a comment.
    let mut header = None;
    let mut last_line = 0;
    for (no, line) in lines.by_ref() {
        last_line = no;
        if let Some(c) = comment(line) {
            comments.push(c.to_string());
        } else if !line.trim().is_empty() {
            header = Some((no, line));
            break;
        }
    }
    let Some((header_no, header)) = header else {
        let reason = if last_line == 0 {
            "empty file: expected a header line such as `t,u,x`, then one line per sample".to_string()
        } else {
            format!(
                "no header: the {last_line} lines are all comments or blank; expected a header \
                 line such as `t,u,x`, then one line per sample"
            )
        };
        return Err(Error::parse(format!("line {}", last_line.max(1)), reason));
    };

    let sep = if header.contains(',') {
        ','
    } else if header.contains(';') {
        ';'
    } else {
        '\t'
    };
    let mut names: [String; 5] = Default::default();
    let mut position: [Option<usize>; 5] = [None; 5];
    let mut col_of: Vec<Option<Col>> = Vec::new();
    let mut found: Vec<&str> = Vec::new();
    let mut scales = [Scale::By(1.0); 5];
    let mut force_unit = ForceUnit::Volt;
    for (i, raw) in header.split(sep).enumerate() {
        let name = raw.trim();
        let name = name.strip_prefix('"').and_then(|n| n.strip_suffix('"')).unwrap_or(name).trim();
        found.push(name);
        let (col, unit) = Col::from_header_with_unit(name);
        if let Some(c) = col {
            let given = match c {
                Col::U => opts.u_unit.map(Given::Input),
                Col::X | Col::Yd => opts.x_unit.map(Given::Position),
                Col::T | Col::V => None,
            };
            let at = || format!("line {header_no}, column \"{name}\"");
            let scaled = match (unit, given) {
                (Some(unit), Some(g)) => {
                    let from_header = unit_scale(c, unit, &at())?;
                    if from_header != given_scale(g) {
                        return Err(Error::parse(
                            at(),
                            format!(
                                "the header says {} [{}] and the unit option says {}: one of them is wrong (the header's unit is read when no option is given){}",
                                c.name(),
                                unit.trim(),
                                g.symbol(),
                                if c == Col::U { "; to turn a command in volts into newtons, give the drive's force per volt instead (--u-gain N_PER_V)" } else { "" }
                            ),
                        ));
                    }
                    Some(from_header)
                }
                (Some(unit), None) => Some(unit_scale(c, unit, &at())?),
                (None, Some(g)) => Some(given_scale(g)),
                (None, None) => None,
            };
            if let Some((scale, force)) = scaled {
                scales[c.index()] = scale;
                if let Some(f) = force {
                    force_unit = f;
                }
            }
            if let Some(j) = position[c.index()] {
                return Err(Error::parse(
                    format!("line {header_no}, column \"{name}\""),
                    format!(
                        "duplicate column: \"{name}\" (column {}) and \"{}\" (column {}) both give {} [{}]",
                        i + 1,
                        names[c.index()],
                        j + 1,
                        c.name(),
                        c.unit()
                    ),
                ));
            }
            position[c.index()] = Some(i);
            names[c.index()] = name.to_string();
        }
        col_of.push(col);
    }
    if let Some(g) = opts.u_gain {
        let at = format!("line {header_no}, column \"{}\"", names[Col::U.index()]);
        if !(g.is_finite() && g > 0.0) {
            return Err(Error::invalid("--u-gain", format!("{g} N/V must be a finite number above 0")));
        }
        if force_unit != ForceUnit::Volt {
            return Err(Error::parse(
                at,
                format!(
                    "u is in {} already; the force per volt (--u-gain) converts a command in volts",
                    force_unit.symbol()
                ),
            ));
        }
        if let Scale::By(k) = scales[Col::U.index()] {
            scales[Col::U.index()] = Scale::By(k * g);
        }
        force_unit = ForceUnit::Newton;
    }
    let missing: Vec<Col> =
        Col::ALL.into_iter().filter(|c| c.required() && position[c.index()].is_none()).collect();
    if !missing.is_empty() {
        let list =
            |cols: &[Col]| cols.iter().map(|c| format!("\"{}\"", c.name())).collect::<Vec<_>>().join(", ");
        let found_list = found.iter().map(|n| quoted(n)).collect::<Vec<_>>().join(", ");
        let looks_like_data = found.iter().all(|f| f64::from_str(f).is_ok());
        let hint = if looks_like_data {
            " This line looks like data: the first line that is not a comment must be the header, \
             such as `t,u,x`."
                .to_string()
        } else {
            format!(
                " Accepted names (case-insensitive): t or t_s [s], u or u_v [V], x or x_m [m], \
                 optional v or v_mps [m/s], yd or yd_m [m]; the header was split at {}.",
                separator_name(sep)
            )
        };
        return Err(Error::parse(
            format!("line {header_no}"),
            format!(
                "missing required column{} {}; the header has {} column{}: {found_list}.{hint}",
                if missing.len() == 1 { "" } else { "s" },
                list(&missing),
                found.len(),
                if found.len() == 1 { "" } else { "s" },
            ),
        ));
    }
    let n_fields = col_of.len();

    // Data: one pass, no allocation per line beyond the column vectors.
    // At most one sample per remaining line break (plus an unterminated last line).
    let capacity = text.bytes().filter(|&b| b == b'\n').count() + 1;
    let mut cols: [Vec<f64>; 5] = Default::default();
    for c in Col::ALL {
        if position[c.index()].is_some() {
            cols[c.index()] = Vec::with_capacity(capacity);
        }
    }
    let present: Vec<Col> = Col::ALL.into_iter().filter(|c| position[c.index()].is_some()).collect();
    let mut breaks = Vec::new();
    let mut next_line = 0;
    let mut n = 0usize;
    for (no, line) in lines {
        if let Some(c) = comment(line) {
            comments.push(c.to_string());
            continue;
        }
        if line.trim().is_empty() {
            continue;
        }
        let mut fields = [""; 5];
        let mut count = 0;
        for (i, field) in line.split(sep).enumerate() {
            if let Some(Some(c)) = col_of.get(i) {
                fields[c.index()] = field;
            }
            count += 1;
        }
        if count != n_fields {
            let other = [',', ';', '\t'].into_iter().find(|&s| s != sep && line.contains(s));
            let hint = match other {
                Some(s) if count < n_fields => format!(
                    " (the header is separated by {}, this line seems to use {})",
                    separator_name(sep),
                    separator_name(s)
                ),
                _ => String::new(),
            };
            return Err(Error::parse(
                format!("line {no}"),
                format!(
                    "{count} field{}, the header has {n_fields}{hint}",
                    if count == 1 { "" } else { "s" }
                ),
            ));
        }
        for &c in &present {
            let field = fields[c.index()].trim();
            let value = match f64::from_str(field) {
                Ok(v) if v.is_finite() => v,
                Ok(_) => {
                    return Err(Error::parse(
                        format!("line {no}, column \"{}\"", names[c.index()]),
                        format!("{} is not a finite number", quoted(field)),
                    ))
                }
                Err(_) => {
                    let reason = if field.is_empty() {
                        "empty field; expected a number".to_string()
                    } else if sep != ',' && f64::from_str(&field.replace(',', ".")).is_ok() {
                        format!(
                            "{} is not a number (decimal commas are not supported; use \".\")",
                            quoted(field)
                        )
                    } else {
                        format!("{} is not a number", quoted(field))
                    };
                    return Err(Error::parse(format!("line {no}, column \"{}\"", names[c.index()]), reason));
                }
            };
            cols[c.index()].push(value);
        }
        if no != next_line {
            breaks.push((n, no));
        }
        next_line = no + 1;
        n += 1;
    }

    for c in Col::ALL {
        let factor = match scales[c.index()] {
            Scale::By(f) => f,
            Scale::Counts => opts.count_m.or_else(|| count_from_comments(&comments)).ok_or_else(|| {
                Error::parse(
                    format!("line {header_no}, column \"{}\"", names[c.index()]),
                    "positions in counts need the size of one count: a comment line `count_m = 5e-7` \
                     (metres per count) or the unit option",
                )
            })?,
        };
        if factor != 1.0 {
            cols[c.index()].iter_mut().for_each(|v| *v *= factor);
        }
    }
    let [t_s, u_v, x_m, v_mps, yd_m] = cols;
    let m = Measurement {
        t_s,
        u_v,
        x_m,
        v_mps: position[Col::V.index()].map(|_| v_mps),
        yd_m: position[Col::Yd.index()].map(|_| yd_m),
        comments,
        force_unit,
    };
    for c in Col::ALL {
        if names[c.index()].is_empty() {
            names[c.index()] = c.name().to_string();
        }
    }
    m.validate_with(Some(&Origin { names, breaks }))?;
    Ok(m)
}

/// The text of a comment line after `#` and one optional space, or `None` if `line` is
/// not a comment.
fn comment(line: &str) -> Option<&str> {
    let rest = line.trim_start().strip_prefix('#')?;
    Some(rest.strip_prefix(' ').unwrap_or(rest).trim_end())
}

/// Reads and parses a file; I/O errors name the path.
///
/// # Errors
/// An [`Error::Io`] naming `path` when it cannot be read; an [`Error::Parse`] when it is
/// not UTF-8 text (naming the path and the line) or from [`parse_csv`] (naming the line
/// and column, not the path).
pub fn read_csv(path: &Path) -> Result<Measurement> {
    read_csv_with(path, &ParseOptions::default())
}

/// Reads a CSV file as [`read_csv`], with units for columns whose header names none.
///
/// # Errors
/// As [`read_csv`].
pub fn read_csv_with(path: &Path, opts: &ParseOptions) -> Result<Measurement> {
    if let Ok(meta) = std::fs::metadata(path) {
        if meta.len() > MAX_FILE_BYTES {
            return Err(Error::parse(
                path.display().to_string(),
                format!(
                    "{:.1} GB: files above {:.0} GB are not read ({MAX_SAMPLES} samples at most); \
                     cut the log to the moves of interest or decimate it",
                    meta.len() as f64 / 1e9,
                    MAX_FILE_BYTES as f64 / 1e9
                ),
            ));
        }
    }
    let bytes = std::fs::read(path).map_err(|e| Error::Io(format!("reading {}: {e}", path.display())))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let good = e.utf8_error().valid_up_to();
        let line = e.as_bytes().iter().take(good).filter(|&&b| b == b'\n').count() + 1;
        Error::parse(
            format!("{}, line {line}", path.display()),
            "not UTF-8 text; expected a CSV text file".to_string(),
        )
    })?;
    parse_csv_with(&text, opts)
}

/// Writes the measurement format (header `t,u,x[,v][,yd]`, `#` comments first) so a
/// Measurement round-trips.
///
/// Values are written in shortest round-trip `{:e}` form, so [`parse_csv`] gives the
/// same numbers back. Each comment becomes `# ` plus the comment, one line per line of a
/// multi-line comment; comments round-trip exactly unless they have trailing whitespace
/// or line breaks. The measurement is not validated: non-finite values are written as
/// they are (and then do not read back).
///
/// # Errors
/// An [`Error::Parse`] when a signal is not as long as `t_s`; an [`Error::Io`] when
/// writing fails.
pub fn write_csv<W: Write>(m: &Measurement, mut out: W) -> Result<()> {
    m.check_lengths()?;
    let io = |e: std::io::Error| Error::Io(format!("writing measurement CSV: {e}"));
    let mut buf = String::with_capacity(1 << 16);
    for c in &m.comments {
        if c.is_empty() {
            buf.push_str("#\n");
        }
        for line in c.lines() {
            let _ = writeln!(buf, "# {line}");
        }
    }
    let present: Vec<(Col, &[f64])> =
        Col::ALL.into_iter().filter_map(|c| m.column(c).map(|v| (c, v))).collect();
    // The force unit travels with the file (`u [N]`); volts stay a plain `u`.
    let header: Vec<String> = present
        .iter()
        .map(|(c, _)| match (c, m.force_unit) {
            (Col::U, ForceUnit::Newton | ForceUnit::Ampere) => format!("u [{}]", m.force_unit),
            _ => c.name().to_string(),
        })
        .collect();
    let _ = writeln!(buf, "{}", header.join(","));
    for k in 0..m.len() {
        for (i, (_, col)) in present.iter().enumerate() {
            if i > 0 {
                buf.push(',');
            }
            let _ = write!(buf, "{:e}", col[k]);
        }
        buf.push('\n');
        if buf.len() >= 1 << 16 {
            out.write_all(buf.as_bytes()).map_err(io)?;
            buf.clear();
        }
    }
    out.write_all(buf.as_bytes()).map_err(io)?;
    out.flush().map_err(io)
}

/// `v` with four significant digits (at most twelve decimals).
pub fn sig4(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
    format!("{v:.digits$}")
}
