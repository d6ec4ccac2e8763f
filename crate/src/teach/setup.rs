//! A lesson's setup in words, for a class that reads it on paper (the worksheet) rather
//! than in the page's panels: the reference, the sensor, what the lesson changes on the
//! rig and how each slot is set up ([`setup`]).
//!
//! The words are made from the lesson's own configurations and edits, with the labels,
//! symbols and units the rig panel and the gain sliders use ([`crate::effects::Spec`],
//! [`crate::sim::schema`]), so a changed lesson describes itself; a test requires that no
//! dotted key or field name (`rig.payload.time_s`) is left in the words.

use serde::Serialize;
use serde_json::Value;

use crate::effects::EffectKind;
use crate::error::Result;
use crate::sim::control::ControllerKind;
use crate::sim::schema::{controller_schema, sensor_schema, ParamSpec};
use crate::sim::sensor::SensorConfig;
use crate::sim::trajectory::TrajectoryConfig;
use crate::teach::lessons::{Lesson, Slot};

/// A lesson's setup in words.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Setup {
    /// The reference both slots track ("0.4 m back and forth at 2 m/s, 45 m/s², 2 cycles").
    pub reference: String,
    /// The position sensor ("0.5 µm encoder sampled at 5 kHz").
    pub sensor: String,
    /// What the lesson changes on the paper's rig, one phrase per change.
    pub rig: Vec<String>,
    /// Slot A's and slot B's controller, with the lesson's edits of it.
    pub slots: [String; 2],
    /// The figure the lesson's claim is about, in words ("max |e| over the motion").
    pub figure: &'static str,
}

/// A number with up to 4 significant digits and no exponent (`0.5`, `700000`, `2.75`).
pub(crate) fn plain(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v == 0.0 { "0".into() } else { format!("{v}") };
    }
    let mag = libm::floor(libm::log10(v.abs())) as i32;
    let digits = (3 - mag).max(0) as usize;
    let s = format!("{v:.digits$}");
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    s.replace('-', "−")
}

/// A value with its unit, scaled to a readable prefix (`0.5 ms`, `0.55 mm/s`, `20 nm`).
pub(crate) fn quantity(v: f64, unit: &str) -> String {
    let a = v.abs();
    // The largest prefix that keeps the number at 0.1 or more (0.4 m, 10 mm, 0.5 µm).
    let scaled = |base: &str| -> String {
        if a == 0.0 || a >= 0.1 {
            format!("{} {base}", plain(v))
        } else if a >= 1e-4 {
            format!("{} m{base}", plain(v * 1e3))
        } else if a >= 1e-7 {
            format!("{} µ{base}", plain(v * 1e6))
        } else {
            format!("{} n{base}", plain(v * 1e9))
        }
    };
    match unit {
        "m" => scaled("m"),
        "s" => scaled("s"),
        "m/s" => format!("{}/s", scaled("m")),
        "m/s²" => format!("{}/s²", scaled("m")),
        "-" | "" => plain(v),
        u => format!("{} {u}", plain(v)),
    }
}

/// The unit a field name ends with (`current_lag_s` -> `s`), and its name in words.
fn name_and_unit(key: &str) -> (String, &'static str) {
    for (suffix, unit) in
        [("_mps", "m/s"), ("_hz", "Hz"), ("_m", "m"), ("_s", "s"), ("_v", "V"), ("_v_per_m", "V/m")]
    {
        if let Some(stem) = key.strip_suffix(suffix) {
            return (stem.replace('_', " "), unit);
        }
    }
    (key.replace('_', " "), "-")
}

fn value_words(v: &Value, unit: &str) -> String {
    match v {
        Value::Number(n) => n.as_f64().map_or_else(|| n.to_string(), |x| quantity(x, unit)),
        Value::Bool(b) => if *b { "on" } else { "off" }.into(),
        Value::String(s) => s.replace(['_', '-'], " "),
        Value::Array(xs) => {
            let parts: Vec<String> = xs.iter().map(|x| value_words(x, unit)).collect();
            format!("({})", parts.join(", "))
        }
        Value::Null => "none".into(),
        Value::Object(_) => "set".into(),
    }
}

fn parse_value(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|_| Value::String(text.to_string()))
}

/// `rig.<effect>.<field>=value` (or `rig.<effect>=on`, `rig.<field>=value`) in words.
fn rig_words(path: &str, value: &Value) -> String {
    let (head, field) = path.split_once('.').map_or((path, None), |(h, f)| (h, Some(f)));
    let Ok(kind) = EffectKind::parse(head) else {
        let (name, unit) = name_and_unit(path);
        return match value {
            Value::Null => format!("no {name}"),
            v => format!("{name} {}", value_words(v, unit)),
        };
    };
    let spec = kind.spec();
    let title = spec.title;
    let Some(field) = field else {
        return match value {
            Value::String(s) if s == "off" => format!("{title} switched off"),
            Value::String(s) if s == "on" => format!("{title} switched on"),
            v => format!("{title}: {}", value_words(v, "-")),
        };
    };
    let one = |key: &str, v: &Value| -> String {
        match spec.fields.iter().find(|f| f.key == key) {
            Some(f) => format!("{}, {} = {}", f.help, f.symbol, value_words(v, f.unit)),
            None => {
                let (name, unit) = name_and_unit(key.rsplit('.').next().unwrap_or(key));
                format!("{name} {}", value_words(v, unit))
            }
        }
    };
    match value {
        Value::Object(map) => {
            let kind_words = map.get("type").map(|t| value_words(t, "-"));
            let rest: Vec<String> = map
                .iter()
                .filter(|(k, _)| *k != "type")
                .map(|(k, v)| one(&format!("{field}.{k}"), v))
                .collect();
            let (name, _) = name_and_unit(field);
            let head = match kind_words {
                Some(k) => format!("{title}: {name} {k}"),
                None => format!("{title}: {name}"),
            };
            if rest.is_empty() {
                head
            } else {
                format!("{head}, {}", rest.join(", "))
            }
        }
        v => format!("{title}: {}", one(field, v)),
    }
}

/// A controller edit (`controller.gamma=[..]`, `controller.projection=false`) in words,
/// with the gain sliders' labels.
fn controller_words(specs: &[ParamSpec], key: &str, value: &Value) -> String {
    if let Value::Array(xs) = value {
        let parts: Vec<String> =
            xs.iter().enumerate().map(|(k, x)| controller_words(specs, &format!("{key}.{k}"), x)).collect();
        return parts.join(", ");
    }
    match specs.iter().find(|s| s.key == key) {
        Some(s) => format!("{} = {}", s.label, value_words(value, &s.unit)),
        None => {
            let (name, unit) = name_and_unit(key);
            format!("{name} {}", value_words(value, unit))
        }
    }
}

fn slot_words(slot: &Slot) -> Result<String> {
    let kind = ControllerKind::parse(slot.controller)?;
    let specs = controller_schema(kind)?;
    let edits: Vec<String> = slot
        .sets
        .iter()
        .filter_map(|s| s.strip_prefix("controller."))
        .filter_map(|s| s.split_once('='))
        .map(|(k, v)| controller_words(&specs, k, &parse_value(v)))
        .collect();
    Ok(if edits.is_empty() {
        format!("{}, with its default gains", slot.label)
    } else {
        format!("{}: {}", slot.label, edits.join("; "))
    })
}

fn cycles(n: u32) -> String {
    if n == 1 {
        "1 cycle".into()
    } else {
        format!("{n} cycles")
    }
}

/// The reference in words.
pub fn reference_words(t: &TrajectoryConfig) -> String {
    match t {
        TrajectoryConfig::Trapezoid { distance_m, vmax_mps, amax_mps2, cycles: n, .. } => format!(
            "{} back and forth at {}, {}, {}",
            quantity(distance_m.abs(), "m"),
            quantity(*vmax_mps, "m/s"),
            quantity(*amax_mps2, "m/s²"),
            cycles(*n)
        ),
        TrajectoryConfig::SCurve { distance_m, vmax_mps, amax_mps2, cycles: n, .. } => format!(
            "an S-curve: {} back and forth at {}, {}, {}",
            quantity(distance_m.abs(), "m"),
            quantity(*vmax_mps, "m/s"),
            quantity(*amax_mps2, "m/s²"),
            cycles(*n)
        ),
        TrajectoryConfig::Sine { amplitude_m, freq_hz, cycles: n, .. } => {
            format!(
                "a sine of {} amplitude at {} Hz, {}",
                quantity(*amplitude_m, "m"),
                plain(*freq_hz),
                cycles(*n)
            )
        }
        other => {
            let v = serde_json::to_value(other).unwrap_or(Value::Null);
            let kind = v.get("type").and_then(Value::as_str).unwrap_or("a recorded reference");
            kind.replace(['_', '-'], " ")
        }
    }
}

/// The sensor in words.
pub fn sensor_words(s: &SensorConfig) -> String {
    let label = |key: &str| -> String {
        sensor_schema()
            .ok()
            .and_then(|v| v.into_iter().find(|p| p.key == key))
            .map_or(key.into(), |p| p.label)
    };
    let mut out = if s.resolution_m > 0.0 {
        format!("position measured in steps of {}", quantity(s.resolution_m, "m"))
    } else {
        "position measured without quantisation".into()
    };
    out.push_str(&format!(", sampled at {} kHz", plain(s.sample_rate_hz / 1000.0)));
    if s.noise_std_m > 0.0 {
        out.push_str(&format!(
            ", position noise {} = {}",
            label("noise_std_m"),
            quantity(s.noise_std_m, "m")
        ));
    }
    if s.velocity_average > 1 {
        out.push_str(&format!(", velocity averaged over {} differences", s.velocity_average));
    }
    out
}

/// The lesson's setup in words.
///
/// # Errors
/// When a lesson's configuration does not build (a bug the tests catch).
pub fn setup(l: &Lesson) -> Result<Setup> {
    let [a, _] = l.configs()?;
    let phrases: Vec<String> = l
        .shared
        .iter()
        .filter_map(|s| s.strip_prefix("rig."))
        .filter_map(|s| s.split_once('='))
        .map(|(k, v)| rig_words(k, &parse_value(v)))
        .collect();
    Ok(Setup {
        reference: reference_words(&a.trajectory),
        sensor: sensor_words(&a.sensor),
        rig: by_effect(phrases),
        slots: [slot_words(&l.slots[0])?, slot_words(&l.slots[1])?],
        figure: l.figure().words(),
    })
}

/// Consecutive phrases about one effect ("Payload change: ..."), said once with its title.
fn by_effect(phrases: Vec<String>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for p in phrases {
        let merged = match (out.last_mut(), p.split_once(": ")) {
            (Some(last), Some((title, rest))) if last.starts_with(&format!("{title}: ")) => {
                last.push_str(" and ");
                last.push_str(rest);
                true
            }
            _ => false,
        };
        if !merged {
            out.push(p);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::teach::lesson_list::LESSONS;

    #[test]
    fn every_lesson_describes_its_setup_without_code_names() {
        for l in LESSONS {
            let s = setup(l).unwrap();
            let all =
                format!("{} | {} | {} | {}", s.reference, s.sensor, s.rig.join(" | "), s.slots.join(" | "));
            for bad in ["rig.", "controller.", "sensor.", "_", "{", "\"", "e-", "e+", "NaN", "inf"] {
                assert!(!all.contains(bad), "{}: {bad:?} in {all}", l.id);
            }
            let shared_rig = l.shared.iter().filter(|e| e.starts_with("rig.")).count();
            assert!(
                s.rig.len() <= shared_rig && (s.rig.is_empty() == (shared_rig == 0)),
                "{}: {:?}",
                l.id,
                s.rig
            );
        }
    }

    #[test]
    fn the_words_follow_the_lessons_values() {
        let l = crate::teach::lesson_list::lesson("payload-adaptation").unwrap();
        let s = setup(l).unwrap();
        assert_eq!(s.reference, "0.3 m back and forth at 1 m/s, 20 m/s², 10 cycles");
        assert_eq!(
            s.rig,
            ["Payload change: when the payload is added, t = 2.75 s and new mass / old mass, m ratio = 2"],
            "one phrase per effect"
        );
        let l = crate::teach::lesson_list::lesson("projection-drift").unwrap();
        let s = setup(l).unwrap();
        assert!(s.rig.contains(&"current lag 0.5 ms".to_string()), "{:?}", s.rig);
        assert!(s.slots[1].contains("Γ m = 100") && s.slots[1].contains("projection off"), "{:?}", s.slots);
        let l = crate::teach::lesson_list::lesson("low-speed-pid").unwrap();
        assert_eq!(setup(l).unwrap().reference, "10 mm back and forth at 2 mm/s, 50 mm/s², 1 cycle");
        let damping =
            rig_words("lugre.damping", &parse_value(r#"{"type":"velocity-dependent","vd_mps":0.00055}"#));
        assert!(damping.contains("vd = 0.55 mm/s") && damping.contains("velocity dependent"), "{damping}");
        assert_eq!(quantity(2e-8, "m"), "20 nm");
        assert_eq!(quantity(5e-7, "m"), "0.5 µm");
        assert_eq!(quantity(0.01, "m"), "10 mm");
        assert_eq!(quantity(0.0005, "s"), "0.5 ms");
        assert_eq!(plain(700000.0), "700000");
        assert_eq!(plain(-0.15), "−0.15");
    }
}
