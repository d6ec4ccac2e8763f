//! The model file of `arclab diagnose --model FILE`: which effects are already in the
//! model. `{"effects": ["cogging", {"effect": "offset"}]}` or the plain list
//! `["cogging", "offset"]`, a byte-order mark allowed. Fitted values are not read (the
//! model is refitted to the data), so any other key (`params`, a value beside an effect's
//! name) is refused rather than ignored. The names are checked against the catalogue
//! where they are fitted ([`crate::identify::fit_effects`]: unknown or repeated names).

use serde_json::Value;

use crate::error::{echo, Error, Result};

const SHAPE: &str = "expected {\"effects\": [\"cogging\", ...]} or [\"cogging\", ...]";

/// The effect names of a model file's text; `source` names the file in errors.
///
/// # Errors
/// An [`Error::Parse`] naming the file and, for a bad entry, its index
/// (`FILE: effects.2`): text that is not JSON (with its line and column), another shape,
/// an unknown key, an entry that is not a name.
pub fn parse_model_names(text: &str, source: &str) -> Result<Vec<String>> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let v: Value = serde_json::from_str(text).map_err(|e| Error::parse(source.to_string(), e.to_string()))?;
    let list = match &v {
        Value::Array(list) => list,
        Value::Object(map) => {
            if let Some(k) = map.keys().find(|k| k.as_str() != "effects") {
                return Err(Error::parse(
                    source.to_string(),
                    format!(
                        "unknown key \"{}\": a model file holds only \"effects\" (the effects are refitted to the data, so fitted values are not read)",
                        echo(k)
                    ),
                ));
            }
            map.get("effects")
                .and_then(Value::as_array)
                .ok_or_else(|| Error::parse(source.to_string(), SHAPE))?
        }
        _ => return Err(Error::parse(source.to_string(), SHAPE)),
    };
    list.iter()
        .enumerate()
        .map(|(i, e)| {
            let place = || format!("{source}: effects.{i}");
            if let Some(obj) = e.as_object() {
                if let Some(k) = obj.keys().find(|k| k.as_str() != "effect") {
                    return Err(Error::parse(
                        place(),
                        format!(
                            "unknown key \"{}\": an effect is a name or {{\"effect\": name}} (fitted values are not read)",
                            echo(k)
                        ),
                    ));
                }
            }
            e.as_str()
                .or_else(|| e.get("effect").and_then(Value::as_str))
                .map(str::to_string)
                .ok_or_else(|| Error::parse(place(), "each effect is a name or {\"effect\": name}"))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_shapes_and_a_bom_read_alike() {
        let want = vec!["cogging".to_string(), "offset".to_string()];
        for text in [
            r#"["cogging", "offset"]"#,
            r#"{"effects": ["cogging", {"effect": "offset"}]}"#,
            "\u{feff}{\"effects\": [\"cogging\", \"offset\"]}",
        ] {
            assert_eq!(parse_model_names(text, "m.json").ok(), Some(want.clone()), "{text}");
        }
    }

    #[test]
    fn what_is_not_read_is_refused_with_its_place() {
        for (text, part) in [
            (r#"{"effects": [], "params": 1}"#, "\"params\""),
            (r#"{"effects": [{"effect": "cogging", "params": {}}]}"#, "effects.0"),
            (r#"{"effects": ["cogging", 3]}"#, "effects.1"),
            (r#"{"effect": ["cogging"]}"#, "\"effect\""),
            ("7", "expected"),
            ("[\"cogging\",", "line 1"),
        ] {
            let err = parse_model_names(text, "m.json").map(|_| ()).unwrap_err().to_string();
            assert!(err.contains("m.json") && err.contains(part), "{text}: {err}");
        }
    }
}
