//! `key=value` edits of a configuration, as given by `arclab simulate --set`.
//!
//! Keys are dotted paths into the configuration's JSON form: `controller.k1_per_s`,
//! `controller.gamma.3`, `sensor.resolution_m`, `rig.mass_v_s2_per_m`. Effects of the rig
//! are addressed by name: `rig.lugre.sigma0_v_per_m=8000`; naming an absent effect adds
//! its typical instance first (`rig.cogging.pitch_m=0.03`), and `rig.cogging=off` removes
//! it. A key without a known prefix is taken as a controller gain (`k1_per_s=500`).
//! Values are JSON (`[10,10,1,2000]`, `null`, `"tanh"`) or plain words.

use serde_json::Value;

use crate::error::{Error, Result};
use crate::plant::{Effect, EFFECT_NAMES};
use crate::sim::SimConfig;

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
        return Err(Error::parse("--set", format!("expected key=value, got \"{assignment}\"")));
    };
    let key = key.trim();
    let raw = raw.trim();
    let mut path: Vec<&str> = key.split('.').filter(|s| !s.is_empty()).collect();
    if path.is_empty() {
        return Err(Error::parse("--set", "empty key"));
    }
    if !TOP_LEVEL.contains(&path[0]) {
        path.insert(0, "controller");
    }
    // JSON has no NaN or infinity: name them here rather than as a type mismatch.
    if raw.parse::<f64>().is_ok_and(|x| !x.is_finite()) {
        return Err(Error::invalid(path.join("."), format!("must be a finite number, got {raw}")));
    }
    let value: Value = serde_json::from_str(raw).unwrap_or_else(|_| Value::String(raw.to_string()));
    let mut root = serde_json::to_value(&*config).map_err(|e| Error::parse("--set", e.to_string()))?;
    if path[0] == "rig" && path.len() >= 2 && EFFECT_NAMES.contains(&path[1]) {
        edit_effect(&mut root, &path[1..], value, key)?;
    } else {
        let slot = walk(&mut root, &path, key)?;
        *slot = value;
    }
    *config = serde_json::from_value(root)
        .map_err(|e| Error::parse(format!("--set {key}"), format!("value \"{raw}\" does not fit: {e}")))?;
    Ok(())
}

fn walk<'a>(mut node: &'a mut Value, path: &[&str], key: &str) -> Result<&'a mut Value> {
    for (depth, seg) in path.iter().enumerate() {
        let here = path[..depth].join(".");
        node = match node {
            Value::Object(map) => {
                let valid: Vec<String> = map.keys().filter(|k| k.as_str() != "type").cloned().collect();
                match map.get_mut(*seg) {
                    Some(v) if *seg != "type" || depth == path.len() - 1 => v,
                    _ => {
                        return Err(Error::UnknownName {
                            kind: format!(
                                "key in \"{}\" (from --set {key})",
                                if here.is_empty() { "config" } else { &here }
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
                            format!("--set {key}"),
                            format!("\"{seg}\" is not an index of {here} (0..{len})"),
                        ))
                    }
                }
            }
            _ => {
                return Err(Error::parse(
                    format!("--set {key}"),
                    format!("{here} is a single value and has no field \"{seg}\""),
                ))
            }
        };
    }
    Ok(node)
}

fn edit_effect(root: &mut Value, path: &[&str], value: Value, key: &str) -> Result<()> {
    let name = path[0];
    let effects = walk(root, &["rig", "effects"], key)?;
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
        return Err(Error::parse(format!("--set {key}"), "an effect is switched with =on or =off"));
    }
    let i = match pos {
        Some(i) => i,
        None => {
            list.push(typical(name)?);
            list.len() - 1
        }
    };
    let slot = walk(&mut list[i], &path[1..], key)?;
    *slot = value;
    Ok(())
}

fn typical(name: &str) -> Result<Value> {
    let e = Effect::typical(name)?;
    serde_json::to_value(e).map_err(|e| Error::parse("--set", e.to_string()))
}
