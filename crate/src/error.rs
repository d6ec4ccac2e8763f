//! The crate's error type: every failure names what went wrong and where.

use std::fmt;

/// Every error ARC Lab reports. Messages are written for the user who caused them:
/// they name the offending field, value, line or time, and, where there is a choice,
/// list the valid ones.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A configuration value is out of its valid range or not finite.
    /// `field` is the dotted path of the value (for example `controller.k1`).
    InvalidValue {
        /// Dotted path of the offending field.
        field: String,
        /// What is wrong with it, including the value.
        reason: String,
    },
    /// A name (preset, controller, effect, key) is not one of the valid choices.
    UnknownName {
        /// What kind of name was expected (for example `preset`).
        kind: String,
        /// The name given.
        given: String,
        /// The valid choices.
        valid: Vec<String>,
    },
    /// The simulation stopped: its state became non-finite or left the travel.
    Diverged {
        /// Simulation time at which the run stopped \[s\].
        t_s: f64,
        /// Why it stopped.
        reason: String,
    },
    /// Input data could not be parsed (CSV, JSON, command line).
    Parse {
        /// Where: for example `line 12, column "u"` or `--set`.
        location: String,
        /// What is wrong.
        reason: String,
    },
    /// Reading or writing a file failed.
    Io(String),
}

impl Error {
    /// Shorthand for [`Error::InvalidValue`].
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::InvalidValue { field: field.into(), reason: reason.into() }
    }

    /// Shorthand for [`Error::UnknownName`].
    pub fn unknown(kind: &str, given: &str, valid: &[&str]) -> Self {
        Error::UnknownName {
            kind: kind.to_string(),
            given: given.to_string(),
            valid: valid.iter().map(|s| s.to_string()).collect(),
        }
    }

    /// Shorthand for [`Error::Parse`].
    pub fn parse(location: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::Parse { location: location.into(), reason: reason.into() }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidValue { field, reason } => write!(f, "invalid value for {field}: {reason}"),
            Error::UnknownName { kind, given, valid } => {
                write!(f, "unknown {kind} \"{}\"", echo(given))?;
                if let Some(n) = nearest(given, valid.iter().map(String::as_str)) {
                    write!(f, " (did you mean \"{n}\"?)")?;
                }
                write!(f, "; valid choices: {}", valid.join(", "))
            }
            Error::Diverged { t_s, reason } => {
                write!(f, "simulation stopped at t = {t_s:.6} s: {reason}")
            }
            Error::Parse { location, reason } => write!(f, "{location}: {reason}"),
            Error::Io(msg) => write!(f, "{msg}"),
        }
    }
}

impl std::error::Error for Error {}

/// Longest echo of a user's value in an error message \[characters\].
pub const ECHO_MAX_CHARS: usize = 60;

/// A user's value as an error message echoes it: whole when short, else its start and
/// its length (a 100 000-digit number must not make a 100 KB message).
pub fn echo(value: &str) -> String {
    let n = value.chars().count();
    if n <= ECHO_MAX_CHARS {
        value.to_string()
    } else {
        let head: String = value.chars().take(ECHO_MAX_CHARS).collect();
        format!("{head}... ({n} characters)")
    }
}

/// A number as an error message prints it: fixed-point when moderate, else in
/// scientific notation (a diverged position must not print 300 digits).
pub fn num(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.is_finite() && (1e-3..1e6).contains(&x.abs()) {
        // Six significant digits, trailing zeros trimmed.
        let digits = (5 - x.abs().log10().floor() as i32).max(0) as usize;
        let s = format!("{x:.digits$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        format!("{x:.3e}")
    }
}

/// Edit distance (Levenshtein) between two names, for "did you mean" suggestions.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The valid name nearest to `given`, when it is near enough to be a likely typo (at
/// most a third of its length rounded up, and at least 1, edits away), or the one valid name that
/// is `given` with a unit suffix.
pub fn nearest<'a, I: IntoIterator<Item = &'a str>>(given: &str, valid: I) -> Option<&'a str> {
    let valid: Vec<&'a str> = valid.into_iter().collect();
    // A name given without its unit suffix: `sigma0` for `sigma0_v_per_m`.
    let prefixed: Vec<&'a str> = valid
        .iter()
        .copied()
        .filter(|v| v.strip_prefix(given).is_some_and(|rest| rest.starts_with('_')))
        .collect();
    if let [only] = prefixed.as_slice() {
        return Some(only);
    }
    let limit = given.chars().count().div_ceil(3).max(1);
    valid
        .into_iter()
        .map(|v| (edit_distance(given, v), v))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, v)| v)
}

/// Result type of the crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that `value` is finite, else an [`Error::InvalidValue`] naming `field`.
///
/// # Errors
/// When `value` is NaN or infinite.
pub fn check_finite(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::invalid(field, format!("must be a finite number, got {value}")))
    }
}

/// Checks that `value` is finite and strictly positive.
///
/// # Errors
/// When `value` is not finite or not > 0.
pub fn check_positive(field: &str, value: f64) -> Result<f64> {
    check_finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(Error::invalid(field, format!("must be > 0, got {value}")))
    }
}

/// Checks that `value` is finite and >= 0.
///
/// # Errors
/// When `value` is not finite or negative.
pub fn check_non_negative(field: &str, value: f64) -> Result<f64> {
    check_finite(field, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::invalid(field, format!("must be >= 0, got {value}")))
    }
}
