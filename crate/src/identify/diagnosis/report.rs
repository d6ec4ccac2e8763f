//! The diagnosis and the fit in words, as `arclab diagnose` and `arclab fit` print
//! them: every force in the data's own unit ([`ForceUnit`]), every parameter with its
//! unit in it (mass in `N s^2/m`, that is kg, when `u` is in newtons).

use std::fmt::Write as _;

use crate::identify::data::measurement::ForceUnit;
use crate::identify::data::quality::Quality;
use crate::identify::diagnosis::diagnose::Diagnosis;
use crate::identify::model::catalogue::Param;
use crate::identify::model::design::FitReport;

/// A force in `unit`, four significant digits, with a milli prefix below one unit
/// (`"1.790 N"`, `"12.34 mV"`): [`ForceUnit::format`].
pub fn force(v: f64, unit: ForceUnit) -> String {
    unit.format(v)
}

/// A fit's parameters, the base model's first (mass, viscous, Coulomb), then the rest
/// by name.
fn in_order(params: &crate::identify::model::catalogue::Params) -> impl Iterator<Item = (&Param, &f64)> {
    const BASE: [Param; 3] = crate::identify::model::catalogue::BASE_PARAMS;
    let first = BASE.iter().filter_map(|p| params.get_key_value(p));
    first.chain(params.iter().filter(|(p, _)| !BASE.contains(p)))
}

/// One parameter line: key, value, unit in the data's force unit; with the 95 %
/// interval `+- half` when the fit estimated its standard error, the value then given
/// to the digits the interval allows (two significant ones of the half-width).
fn param_line(out: &mut String, p: Param, v: f64, half: Option<f64>, unit: ForceUnit) {
    let u = p.unit(unit.symbol());
    match half.filter(|h| *h > 0.0 && h.is_finite()) {
        Some(h) => {
            let (value, pm) = with_interval(v, h);
            let _ = writeln!(out, "  {:<28} {value:>14} +- {pm} {u}", p.label());
        }
        None => {
            let _ = writeln!(out, "  {:<28} {:>14} {u}", p.label(), significant(v, 4));
        }
    }
}

/// `v` to `digits` significant digits (a value without an interval: a searched or a
/// derived one), in scientific notation beyond 10^6 or below 10^-4; never `-0`.
pub fn significant(v: f64, digits: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{}", if v == 0.0 { 0.0 } else { v });
    }
    let mag = v.abs().log10().floor() as i32;
    if !(-4..6).contains(&mag) {
        return format!("{:.*e}", digits.saturating_sub(1), v);
    }
    let decimals = (digits as i32 - 1 - mag).max(0) as usize;
    let text = format!("{v:.decimals$}");
    // (A negative value that rounds to zero prints as "0.000", not "-0.000".)
    if text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        text.trim_start_matches('-').to_string()
    } else {
        text
    }
}

/// `v` and the half-width `h` of its interval as text, both to the decimal place of
/// `h`'s second significant digit (`0.199998`, `0.000012`), in scientific notation
/// when that place lies beyond 12 decimals or above 10^6.
pub fn with_interval(v: f64, h: f64) -> (String, String) {
    let place = h.abs().log10().floor() as i32 - 1; // the second significant digit
    if !(-12..=6).contains(&place) {
        return (format!("{v:.3e}"), format!("{h:.1e}"));
    }
    let decimals = (-place).max(0) as usize;
    let round = |x: f64| {
        let q = 10f64.powi(place);
        (x / q).round() * q
    };
    (format!("{:.decimals$}", round(v)), format!("{:.decimals$}", round(h)))
}

/// The half-width of the 95 % interval of parameter `p` in fit `r` (`None` without a
/// standard error).
pub fn half_width(r: &FitReport, p: &Param) -> Option<f64> {
    r.interval_95.get(p).copied()
}

/// The fit in words (`arclab fit`).
pub fn fit_text(r: &FitReport) -> String {
    let u = r.force_unit;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "fit {:.2} %, residual RMS {} (held-out {}); forces in {}",
        r.fit_percent,
        force(r.residual_rms, u),
        force(r.heldout_rms, u),
        u.plural()
    );
    for (k, v) in in_order(&r.params) {
        param_line(&mut out, *k, *v, half_width(r, k), u);
    }
    for v in &r.violations {
        let _ = writeln!(out, "not physical here: {v}");
    }
    for k in &r.collinear {
        let _ = writeln!(out, "collinear: {}", k.text(u));
    }
    for c in &r.correlated {
        let _ = writeln!(out, "correlated: {}", c.text());
    }
    out
}

/// The record's defects, a line each under `record:` (nothing for a clean record).
pub fn record_text(q: &Quality, u: ForceUnit) -> String {
    let mut out = String::new();
    let lines = if q.words.is_empty() { q.lines(u.symbol()) } else { q.words.clone() };
    if !lines.is_empty() {
        let _ = writeln!(
            out,
            "record: {} defect{} found before fitting",
            q.defects.len(),
            if q.defects.len() == 1 { "" } else { "s" }
        );
        for l in lines {
            let _ = writeln!(out, "  {l}");
        }
    }
    out
}

/// The diagnosis in words (`arclab diagnose`), for a model of the base plus
/// `model_names` fitted on `samples` samples.
pub fn diagnosis_text(d: &Diagnosis, model_names: &[&str], samples: usize) -> String {
    let u = d.force_unit;
    let mut out = String::new();
    let with = if model_names.is_empty() { String::new() } else { format!(" + {}", model_names.join(" + ")) };
    out.push_str(&record_text(&d.record, u));
    let _ = writeln!(out, "model: inertia + viscous + Coulomb{with}");
    let _ = writeln!(
        out,
        "fit {:.2} %, residual RMS {} (held-out {}), {samples} samples; forces in {}",
        d.fit.fit_percent,
        force(d.fit.residual_rms, u),
        force(d.fit.heldout_rms, u),
        u.plural()
    );
    for (k, v) in in_order(&d.fit.params) {
        param_line(&mut out, *k, *v, half_width(&d.fit, k), u);
    }
    let _ = writeln!(
        out,
        "where it fails: {}",
        if d.regions.is_empty() { "nowhere in particular".into() } else { d.regions.join("; ") }
    );
    let _ = writeln!(
        out,
        "\n{:<17} {:>14} {:>10} {:>7}  parameters",
        "candidate",
        format!("residual [{}]", u.symbol()),
        "explains",
        "blocks"
    );
    for c in &d.candidates {
        let params: Vec<String> = c
            .params
            .iter()
            .map(|(k, v)| {
                let unit = k.unit(u.symbol());
                format!("{} = {v:.5}{}{unit}", k.label(), if unit.is_empty() { "" } else { " " })
            })
            .collect();
        let _ = writeln!(
            out,
            "{:<17} {:>14.5} {:>9.1}% {:>7}  {}",
            c.effect,
            c.residual_rms_after,
            100.0 * c.explained_fraction,
            c.blocks_improved,
            params.join(", ")
        );
        if let Some(r) = &c.searched_over {
            let _ = writeln!(out, "{:<17} searched: {}", "", r.text);
        }
        for v in &c.violations {
            let _ = writeln!(out, "{:<17} not physical here: {v}", "");
        }
        for k in &c.collinear {
            let _ = writeln!(out, "{:<17} {}", "", k.text(u));
        }
    }
    for v in &d.fit.violations {
        let _ = writeln!(out, "model: {v}");
    }
    for k in &d.fit.collinear {
        let _ = writeln!(out, "model: {}", k.text(u));
    }
    for c in &d.fit.correlated {
        let _ = writeln!(out, "model: {}", c.text());
    }
    let _ = writeln!(
        out,
        "noise floor: {} at the {} Hz cut-off (position noise {:.3} um{}); held-out residual {:.2}x the floor, {} RMS beyond it",
        force(d.floor.force_rms_v, u),
        d.floor.cutoff_hz,
        d.floor.position_noise_m * 1e6,
        d.floor.quantum_m.map_or_else(String::new, |q| format!(", encoder quantum {:.3} um", q * 1e6)),
        d.floor.ratio,
        force(d.floor.beyond_rms_v, u)
    );
    match d.verdict {
        Some(v) => {
            let _ = writeln!(out, "\nverdict: {v}");
            if let Some(c) = d.candidates.iter().find(|c| c.effect == v) {
                let _ = writeln!(out, "  {}", c.explanation);
            }
        }
        None => {
            let _ = writeln!(out, "\nverdict: {}", d.status.describe());
        }
    }
    for r in &d.unexplained {
        let _ = writeln!(out, "  left: {}", r.describe_in(u));
    }
    for note in &d.rule_notes {
        let _ = writeln!(out, "  rule: {note}");
    }
    if let Some(amb) = &d.ambiguity {
        let _ = writeln!(out, "note: {amb}");
    }
    for t in &d.untested {
        let _ = writeln!(out, "not tested: {t}");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forces_are_written_in_their_unit_with_a_milli_prefix_below_one() {
        assert_eq!(force(1.79, ForceUnit::Newton), "1.790 N");
        assert_eq!(force(0.01234, ForceUnit::Volt), "12.34 mV");
        assert_eq!(force(-0.5, ForceUnit::Ampere), "-500.0 mA");
        assert_eq!(force(0.0, ForceUnit::Newton), "0 N");
    }

    #[test]
    fn values_without_an_interval_keep_four_significant_digits() {
        assert_eq!(significant(94.927245, 4), "94.93");
        assert_eq!(significant(261483.99199, 4), "261484");
        assert_eq!(significant(1.5999923, 4), "1.600");
        assert_eq!(significant(0.0042031, 4), "0.004203");
        assert_eq!(significant(-0.0000001, 4), "-1.000e-7");
        assert_eq!(significant(-0.00001, 2), "-1.0e-5");
        assert_eq!(significant(3.2e7, 3), "3.20e7");
        assert_eq!(significant(0.0, 4), "0");
    }
}
