//! Helpers shared by the native and the wasm test suites.

use arclab::sim::run::simulate;
use arclab::teach::presets::config_for;
use serde::{Deserialize, Serialize};

/// Runs compared between targets: (preset, controller).
pub const GOLDEN_RUNS: &[(&str, &str)] =
    &[("paper-high-speed", "dcarc"), ("paper-high-speed", "pid"), ("paper-high-speed", "arc-lugre")];

/// Every `GOLDEN_STRIDE`-th sample is kept in the fixture.
pub const GOLDEN_STRIDE: usize = 25;

/// A subsampled record of one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Golden {
    pub preset: String,
    pub controller: String,
    pub samples: usize,
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    pub rms_error_m: f64,
}

/// The columns kept.
pub const GOLDEN_COLUMNS: &[&str] = &["t", "x", "v", "x_meas", "e", "u", "term0", "z", "z_hat", "friction"];

/// Runs one golden case on the current target.
pub fn golden(preset: &str, controller: &str) -> Golden {
    let cfg = config_for(preset, controller).expect("preset and controller exist");
    let (trace, metrics) = simulate(cfg).expect("paper run completes");
    let cols: Vec<&[f64]> = GOLDEN_COLUMNS.iter().map(|c| trace.column(c).expect("column exists")).collect();
    let rows = (0..trace.len()).step_by(GOLDEN_STRIDE).map(|k| cols.iter().map(|c| c[k]).collect()).collect();
    Golden {
        preset: preset.into(),
        controller: controller.into(),
        samples: trace.len(),
        columns: GOLDEN_COLUMNS.iter().map(|s| s.to_string()).collect(),
        rows,
        rms_error_m: metrics.rms_error_m.unwrap_or(f64::NAN),
    }
}

/// Compares two records; returns the first mismatch beyond `rel` (relative to the
/// column's largest magnitude, so values near zero are not over-weighted).
pub fn compare(a: &Golden, b: &Golden, rel: f64) -> Result<(), String> {
    if a.samples != b.samples || a.rows.len() != b.rows.len() {
        return Err(format!("{} / {}: {} vs {} samples", a.preset, a.controller, a.samples, b.samples));
    }
    for (j, name) in a.columns.iter().enumerate() {
        let scale = a.rows.iter().map(|r| r[j].abs()).fold(0.0, f64::max).max(1e-300);
        for (k, (ra, rb)) in a.rows.iter().zip(&b.rows).enumerate() {
            let d = (ra[j] - rb[j]).abs() / scale;
            if d.is_nan() || d > rel {
                return Err(format!(
                    "{} / {}: column {name}, row {k} (t = {}): {} vs {} (relative {d:e})",
                    a.preset, a.controller, ra[0], ra[j], rb[j]
                ));
            }
        }
    }
    let d = (a.rms_error_m - b.rms_error_m).abs() / a.rms_error_m.abs().max(1e-300);
    if d.is_nan() || d > rel {
        return Err(format!("rms error {} vs {}", a.rms_error_m, b.rms_error_m));
    }
    Ok(())
}
