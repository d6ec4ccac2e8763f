//! `key=value` edits of a configuration, as given by `arclab simulate --set`.
//!
//! Keys are dotted paths into the configuration's JSON form: `controller.k1_per_s`,
//! `controller.gamma.3`, `sensor.resolution_m`, `rig.mass_v_s2_per_m`. Effects of the rig
//! are addressed by name: `rig.lugre.sigma0_v_per_m=8000`; naming an absent effect adds
//! its typical instance first (`rig.cogging.pitch_m=0.03`), and `rig.cogging=off` removes
//! it. A key without a known prefix is taken as a controller gain (`k1_per_s=500`);
//! `controller=pid` swaps in the named controller with its default gains.
//! Values are JSON (`[10,10,1,2000]`, `null`, `"tanh"`) or plain words.

use serde_json::Value;

use crate::error::{echo, Error, Result};
use crate::sim::plant::{Effect, EFFECT_NAMES};
use crate::sim::run::SimConfig;

const TOP_LEVEL: &[&str] =
    &["rig", "sensor", "trajectory", "controller", "substeps", "duration_s", "metrics"];

/// Applies one `key=value` edit to `config`, then re-checks it.
///
/// # Errors
/// An unknown key (the error lists the valid keys at that level), a value of the wrong
/// type or not finite, or a configuration that no longer validates.
pub fn apply_set(config: &mut SimConfig, assignment: &str) -> Result<()> {
    apply_sets(config, &[assignment])
}

/// Applies `key=value` edits in order, then checks the result once, so edits that are
/// only consistent together (bounds moved past the initial estimate, then the estimate)
/// can be given in any order. On error `config` is left unchanged.
///
/// # Errors
/// As [`apply_set`], for the first edit that fails; then the final configuration's
/// first invalid value.
pub fn apply_sets<S: AsRef<str>>(config: &mut SimConfig, assignments: &[S]) -> Result<()> {
    let mut next = config.clone();
    for a in assignments {
        edit(&mut next, a.as_ref())?;
    }
    next.validate()?;
    *config = next;
    Ok(())
}

/// One edit, checked only for keys and types.
fn edit(config: &mut SimConfig, assignment: &str) -> Result<()> {
    let Some((key, raw)) = assignment.split_once('=') else {
        return Err(Error::parse("--set", format!("expected key=value, got \"{}\"", echo(assignment))));
    };
    let key = key.trim();
    let raw = raw.trim();
    if key.is_empty() {
        return Err(Error::parse("--set", "empty key"));
    }
    let mut path: Vec<&str> = key.split('.').collect();
    if path.iter().any(|s| s.trim().is_empty()) {
        return Err(Error::parse(
            format!("--set {}", echo(key)),
            "a key has an empty part (two dots, or a dot at an end); write e.g. controller.k1_per_s",
        ));
    }
    // `controller=NAME`: the named controller with its default gains (then edit them).
    if path == ["controller"] && !raw.starts_with('{') {
        config.controller = crate::sim::control::ControllerConfig::default_named(raw.trim_matches('"'))?;
        return Ok(());
    }
    let mut root = serde_json::to_value(&*config).map_err(|e| Error::parse("--set", e.to_string()))?;
    if !TOP_LEVEL.contains(&path[0]) {
        let is_gain =
            root.get("controller").and_then(Value::as_object).is_some_and(|c| c.contains_key(path[0]));
        if !is_gain {
            return Err(unknown_top_level(&root, path[0], key));
        }
        path.insert(0, "controller");
    }
    // JSON has no NaN or infinity: name them here rather than as a type mismatch.
    if raw.parse::<f64>().is_ok_and(|x| !x.is_finite()) {
        return Err(Error::invalid(path.join("."), format!("must be a finite number, got {}", echo(raw))));
    }
    let value: Value = match serde_json::from_str(raw) {
        Ok(v) => v,
        Err(e) if raw.starts_with('[') || raw.starts_with('{') => {
            let lower = raw.to_ascii_lowercase();
            let reason = if lower.contains("nan") || lower.contains("inf") {
                "NaN and infinity are not numbers here: every entry must be a finite number".to_string()
            } else {
                format!("not valid JSON ({e})")
            };
            return Err(Error::invalid(path.join("."), format!("{reason}, got {}", echo(raw))));
        }
        Err(_) => Value::String(raw.to_string()),
    };
    let given = value.clone();
    if path[0] == "rig" && path.len() >= 2 && EFFECT_NAMES.contains(&path[1]) {
        edit_effect(&mut root, &path[1..], value, key)?;
    } else {
        let slot = walk(&mut root, &path, key, "")?;
        *slot = value;
    }
    let next: SimConfig = serde_json::from_value(root).map_err(|e| {
        Error::parse(
            format!("--set {}", echo(key)),
            format!("value \"{}\" does not fit: {}", echo(raw), echo(&e.to_string())),
        )
    })?;
    // serde ignores fields it does not know inside a JSON value: read the edited place
    // back and name any key of the value that did not arrive.
    let back = serde_json::to_value(&next).map_err(|e| Error::parse("--set", e.to_string()))?;
    if let Some(slot) = lookup(&back, &path) {
        unknown_fields(&given, slot, &path.join("."))?;
    }
    *config = next;
    Ok(())
}

/// The error for a first key that is neither a section nor a controller gain.
fn unknown_top_level(root: &Value, given: &str, key: &str) -> Error {
    let mut valid: Vec<String> = TOP_LEVEL.iter().map(|s| s.to_string()).collect();
    if let Some(c) = root.get("controller").and_then(Value::as_object) {
        valid.extend(c.keys().filter(|k| k.as_str() != "type").cloned());
    }
    Error::UnknownName {
        kind: format!(
            "key at the top level (a section, or a gain of the controller) in --set {}:",
            echo(key)
        ),
        given: given.to_string(),
        valid,
    }
}

/// The value at `path` in `root`, following effect names under `rig` as `edit` does.
fn lookup<'a>(root: &'a Value, path: &[&str]) -> Option<&'a Value> {
    let mut node = root;
    let mut i = 0;
    while i < path.len() {
        let seg = path[i];
        if i == 1 && path[0] == "rig" && EFFECT_NAMES.contains(&seg) {
            let list = node.get("effects")?.as_array()?;
            node = list.iter().find(|e| e.get("type").and_then(Value::as_str) == Some(seg))?;
        } else {
            node = match node {
                Value::Object(m) => m.get(seg)?,
                Value::Array(a) => a.get(seg.parse::<usize>().ok()?)?,
                _ => return None,
            };
        }
        i += 1;
    }
    Some(node)
}

/// Every key of the user's JSON `given` must be in what the configuration read (`got`).
fn unknown_fields(given: &Value, got: &Value, at: &str) -> Result<()> {
    match (given, got) {
        (Value::Object(g), Value::Object(t)) => {
            for (k, v) in g {
                match t.get(k) {
                    Some(tv) => unknown_fields(v, tv, &format!("{at}.{k}"))?,
                    None => {
                        return Err(Error::UnknownName {
                            kind: format!("field in the value of {at}"),
                            given: k.clone(),
                            valid: t.keys().cloned().collect(),
                        })
                    }
                }
            }
            Ok(())
        }
        (Value::Array(g), Value::Array(t)) => {
            for (i, (gv, tv)) in g.iter().zip(t).enumerate() {
                unknown_fields(gv, tv, &format!("{at}.{i}"))?;
            }
            Ok(())
        }
        _ => Ok(()),
    }
}

/// Follows `path` into `node`; `prefix` names where `node` sits in the configuration
/// (for errors: `rig.lugre`), empty at the root.
fn walk<'a>(mut node: &'a mut Value, path: &[&str], key: &str, prefix: &str) -> Result<&'a mut Value> {
    for (depth, seg) in path.iter().enumerate() {
        let inner = path[..depth].join(".");
        let here = match (prefix.is_empty(), inner.is_empty()) {
            (true, _) => inner,
            (false, true) => prefix.to_string(),
            (false, false) => format!("{prefix}.{inner}"),
        };
        node = match node {
            Value::Object(map) => {
                let mut valid: Vec<String> = map.keys().filter(|k| k.as_str() != "type").cloned().collect();
                if here == "rig" {
                    // `rig.<effect>` names an effect (adding it when absent).
                    valid.extend(EFFECT_NAMES.iter().map(|e| e.to_string()));
                }
                match map.get_mut(*seg) {
                    Some(v) if *seg != "type" || depth == path.len() - 1 => v,
                    _ => {
                        return Err(Error::UnknownName {
                            kind: format!(
                                "key in \"{}\" (from --set {})",
                                if here.is_empty() { "the configuration's top level" } else { &here },
                                echo(key)
                            ),
                            given: seg.to_string(),
                            valid,
                        })
                    }
                }
            }
            Value::Array(items) => {
                let len = items.len();
                match seg.parse::<usize>().ok().and_then(|i| items.get_mut(i)) {
                    Some(v) => v,
                    None => {
                        return Err(Error::parse(
                            format!("--set {}", echo(key)),
                            format!("\"{}\" is not an index of {here} (0..{len})", echo(seg)),
                        ))
                    }
                }
            }
            _ => {
                return Err(Error::parse(
                    format!("--set {}", echo(key)),
                    format!("{here} is a single value and has no field \"{}\"", echo(seg)),
                ))
            }
        };
    }
    Ok(node)
}

fn edit_effect(root: &mut Value, path: &[&str], value: Value, key: &str) -> Result<()> {
    let name = path[0];
    let effects = walk(root, &["rig", "effects"], key, "")?;
    let Value::Array(list) = effects else {
        return Err(Error::parse("--set", "rig.effects is not a list"));
    };
    let pos = list.iter().position(|e| e.get("type").and_then(Value::as_str) == Some(name));
    if path.len() == 1 {
        let off = matches!(&value, Value::String(s) if s == "off") || value == Value::Bool(false);
        let on = matches!(&value, Value::String(s) if s == "on") || value == Value::Bool(true);
        if off {
            if let Some(i) = pos {
                list.remove(i);
            }
            return Ok(());
        }
        if on {
            if pos.is_none() {
                list.push(typical(name)?);
            }
            return Ok(());
        }
        return Err(Error::parse(format!("--set {}", echo(key)), "an effect is switched with =on or =off"));
    }
    let i = match pos {
        Some(i) => i,
        None => {
            list.push(typical(name)?);
            list.len() - 1
        }
    };
    let slot = walk(&mut list[i], &path[1..], key, &format!("rig.{name}"))?;
    *slot = value;
    Ok(())
}

fn typical(name: &str) -> Result<Value> {
    let e = Effect::typical(name)?;
    serde_json::to_value(e).map_err(|e| Error::parse("--set", e.to_string()))
}
