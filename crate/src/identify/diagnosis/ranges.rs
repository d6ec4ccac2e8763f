//! The ranges each candidate's nonlinear parameters are searched over on a record, one
//! definition for the search ([`crate::identify::diagnosis::search`]) and for the
//! words that state them: a pitch between what the filter passes at the record's
//! speed and a third of the travel, a payload time inside the record, a stretch inside
//! the travelled range, the catalogue's grid for the rest (Stribeck velocity, bristle
//! stiffness, delay).

use serde::Serialize;

use crate::effects::{Param, Search};
use crate::identify::data::signals::Signals;
use crate::identify::model::catalogue::EffectKind;

/// Fewest periods of a position-periodic effect inside the travelled range.
pub const MIN_PERIODS: f64 = 3.0;

/// No periodic force is searched below this pitch \[m\].
pub const SHORTEST_PITCH_M: f64 = 1e-3;

/// The pitches a periodic force (cogging, ripple) is searched over on a record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PitchRange {
    /// The shortest: `2 v_rms / fc` (a force of this pitch at the record's RMS speed
    /// has a frequency of half the cut-off, and still passes the identification filter),
    /// but not below [`SHORTEST_PITCH_M`] \[m\].
    pub shortest_m: f64,
    /// The longest: the travelled range over [`MIN_PERIODS`] \[m\].
    pub longest_m: f64,
    /// The record's RMS speed \[m/s\].
    pub v_rms_mps: f64,
}

/// The pitch range of [`PitchRange`] on `s`.
pub fn pitch_range(s: &Signals) -> PitchRange {
    let v_rms = (s.v_mps.iter().map(|v| v * v).sum::<f64>() / s.len().max(1) as f64).sqrt();
    PitchRange {
        shortest_m: (2.0 * v_rms / s.cutoff_hz).max(SHORTEST_PITCH_M),
        longest_m: s.range_m() / MIN_PERIODS,
        v_rms_mps: v_rms,
    }
}

/// The inner times of the record a change is searched at: its span without `margin`
/// of it at each end \[s\].
pub fn record_times(s: &Signals, margin: f64) -> (f64, f64) {
    let (t0, t1) = (s.t_s[0], s.t_s[s.len() - 1]);
    let m = margin * (t1 - t0);
    (t0 + m, t1 - m)
}

/// The lowest and highest position of the moving samples \[m\]; `None` when nothing
/// moves.
pub fn moving_travel(s: &Signals) -> Option<(f64, f64)> {
    let (x0, x1) = (0..s.len())
        .filter(|&k| s.moving[k])
        .fold((f64::MAX, f64::MIN), |(a, b), k| (a.min(s.x_m[k]), b.max(s.x_m[k])));
    (x1 > x0 && x0.is_finite() && x1.is_finite()).then_some((x0, x1))
}

/// Where a candidate's first searched value was looked for on a record, and why there.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SearchRange {
    /// The searched value (the pitch, the payload's time, the stretch's ends, ...).
    pub param: Param,
    /// Lowest value tried, in the value's unit (`unit`).
    pub lo: f64,
    /// Highest value tried.
    pub hi: f64,
    /// The value's unit (m, s, m/s, 1/m).
    pub unit: &'static str,
    /// True when the range comes from this record (its speed, travel, span); false
    /// for the catalogue's fixed grid.
    pub from_record: bool,
    /// The range in words, with the reason (`cogging pitch from 15.2 to 33.3 mm (...)`).
    pub text: String,
}

/// The range `kind`'s first searched value is looked for over on `s`; `None` when it
/// has nothing to search.
pub fn search_range(s: &Signals, kind: EffectKind) -> Option<SearchRange> {
    let c = kind.candidate()?;
    let (lo, hi, from_record, why) = match c.search {
        Search::None => return None,
        Search::LogGrid { lo, hi, .. } | Search::LinearGrid { lo, hi, .. } => {
            (lo, hi, false, "the catalogue's grid".to_string())
        }
        Search::RecordTime { margin, .. } => {
            let (a, b) = record_times(s, margin);
            (a, b, true, format!("the record without its first and last {:.0} %", 100.0 * margin))
        }
        Search::Pitch { .. } => {
            let r = pitch_range(s);
            let why = format!(
                "from what the {:.0} Hz filter passes at the record's RMS speed of {:.3} m/s to a third of the travel",
                s.cutoff_hz, r.v_rms_mps
            );
            (r.shortest_m, r.longest_m, true, why)
        }
        Search::Stretch => {
            let (a, b) = moving_travel(s)?;
            (a, b, true, "the travelled range; edges from sharp to the stretch's length".to_string())
        }
    };
    // The searched value's name and unit, as the effect states it.
    let (param, _) = *kind.typical().identified().searched().first()?;
    let unit = param.0.dim.rest;
    let (scale, shown) = display_unit(unit, hi);
    let what =
        if c.search == Search::Stretch { "stretch ends".to_string() } else { param.label().to_string() };
    let text = if lo >= hi {
        format!("no {what} can be tried ({why} is empty)")
    } else {
        format!("{what} from {} to {} {shown} ({why})", digits(lo * scale), digits(hi * scale))
    };
    Some(SearchRange { param, lo, hi, unit, from_record, text })
}

/// The prefix a range is read in: millimetres for lengths and speeds, milliseconds
/// for times under a second.
fn display_unit(unit: &'static str, hi: f64) -> (f64, &'static str) {
    match unit {
        "m" => (1e3, "mm"),
        "m/s" => (1e3, "mm/s"),
        "s" if hi < 1.0 => (1e3, "ms"),
        other => (1.0, other),
    }
}

/// Three significant digits, never in exponent form (a class reads these on the page):
/// 3 000 000 is written 3000000, not 3.00e6.
fn digits(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 1e4 {
        let step = 10f64.powi(v.abs().log10().floor() as i32 - 2);
        format!("{:.0}", (v / step).round() * step)
    } else {
        let d = (2 - v.abs().log10().floor() as i32).clamp(0, 6) as usize;
        format!("{v:.d$}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identify::data::signals::test_sweep as signals;

    #[test]
    fn the_ranges_are_the_searchs_own() {
        let s = signals();
        let r = search_range(&s, EffectKind::Cogging).expect("a pitch is searched");
        let p = pitch_range(&s);
        assert_eq!((r.lo, r.hi), (p.shortest_m, p.longest_m));
        assert!(r.from_record && r.text.starts_with("cogging pitch from "), "{}", r.text);
        assert!(r.text.contains(" mm ("), "{}", r.text);
        let t = search_range(&s, EffectKind::Payload).expect("a time is searched");
        assert_eq!((t.lo, t.hi), record_times(&s, 0.05));
        let v = search_range(&s, EffectKind::Stribeck).expect("a velocity is searched");
        assert!(!v.from_record && v.text.contains("from 0.200 to 50.0 mm/s"), "{}", v.text);
        let st = search_range(&s, EffectKind::PositionFriction).expect("a stretch is searched");
        assert_eq!(Some((st.lo, st.hi)), moving_travel(&s));
        assert!(search_range(&s, EffectKind::Offset).is_none());
    }

    #[test]
    fn digits_are_three_significant() {
        assert_eq!(digits(15.2345), "15.2");
        assert_eq!(digits(0.2), "0.200");
        assert_eq!(digits(50.0), "50.0");
        assert_eq!(digits(3e6), "3000000");
        assert_eq!(digits(12_345.0), "12300");
        assert_eq!(digits(100.0), "100");
    }
}
