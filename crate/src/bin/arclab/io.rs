//! Files and printing shared by the subcommands.

use std::path::Path;

use arclab::Error;

/// Prints `v` as pretty JSON on standard output.
pub fn print_json<T: serde::Serialize>(v: &T) -> Result<(), Error> {
    println!("{}", serde_json::to_string_pretty(v).map_err(|e| Error::Io(e.to_string()))?);
    Ok(())
}

/// Reads a text file, the path named in the error.
pub fn read_text(path: &Path) -> Result<String, Error> {
    std::fs::read_to_string(path).map_err(|e| Error::Io(format!("reading {}: {e}", path.display())))
}

/// Reads a JSON file, a byte-order mark allowed (as CSV files allow it).
pub fn read_json(path: &Path) -> Result<serde_json::Value, Error> {
    let text = read_text(path)?;
    serde_json::from_str(text.strip_prefix('\u{feff}').unwrap_or(&text))
        .map_err(|e| Error::parse(path.display().to_string(), e.to_string()))
}

/// Creates (or truncates) a file for writing, the path named in the error.
pub fn create(path: &Path) -> Result<std::fs::File, Error> {
    std::fs::File::create(path).map_err(|e| Error::Io(format!("creating {}: {e}", path.display())))
}
