//! Descriptions of every editable value (label, unit, default, slider range), so the
//! page builds its controls from data instead of repeating the physics' defaults.
//!
//! Defaults are read from the default configurations themselves; only the labels,
//! units and ranges live here.

use serde::Serialize;
use serde_json::Value;

use crate::effects::EffectKind;
use crate::error::{Error, Result};
use crate::sim::control::{ControllerConfig, ControllerKind};
use crate::sim::sensor::SensorConfig;

/// One editable value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParamSpec {
    /// Dotted path inside the object the spec belongs to (`k1_per_s`, `gamma.3`).
    pub key: String,
    /// Short label with the paper's symbol (`k1`).
    pub label: String,
    /// Unit (`1/s`, `V/(m/s)`, `-`).
    pub unit: String,
    /// The default value (the paper's where it gives one).
    pub default: f64,
    /// Lower end of the slider.
    pub min: f64,
    /// Upper end of the slider.
    pub max: f64,
    /// Whether the slider is logarithmic.
    pub log: bool,
    /// Whether the value is a whole number (counts, seeds): the default is one in JSON.
    pub integer: bool,
    /// One sentence of explanation.
    pub help: String,
    /// The heading the value is listed under (controller gains: "Feedback",
    /// "Projection bounds", ...; `None` for values shown in one list).
    pub group: Option<String>,
}

/// The headings of a controller's gains, so a long list reads as the paper's structure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GainGroup {
    /// The loop's feedback gains (`k1`, `ks1`, `ks2`, PID's gains).
    Feedback,
    /// Adaptation rates and the friction-state observer.
    Adaptation,
    /// Initial estimates `theta^(0)`.
    InitialEstimates,
    /// The projection's bounds (rarely changed in class: the page folds them).
    Projection,
    /// The plant model the controller assumes.
    AssumedModel,
    /// The smooth sign function `Sf`.
    SignShape,
    /// PID + FF's nominal model.
    FeedForward,
    /// The open-loop steps' staircase.
    InputStaircase,
}

impl GainGroup {
    /// The heading, as the page shows it.
    pub const fn title(self) -> &'static str {
        match self {
            GainGroup::Feedback => "Feedback",
            GainGroup::Adaptation => "Adaptation and observer",
            GainGroup::InitialEstimates => "Initial estimates θ̂(0)",
            GainGroup::Projection => "Projection bounds",
            GainGroup::AssumedModel => "Model the controller assumes",
            GainGroup::SignShape => "Sign shape Sf",
            GainGroup::FeedForward => "Feed-forward",
            GainGroup::InputStaircase => "Input staircase",
        }
    }
}

type Row = (&'static str, &'static str, &'static str, f64, f64, bool, &'static str);

fn lookup<'a>(v: &'a Value, key: &str) -> Option<&'a Value> {
    key.split('.').try_fold(v, |node, seg| match node {
        Value::Array(a) => seg.parse::<usize>().ok().and_then(|i| a.get(i)),
        _ => node.get(seg),
    })
}

fn specs(defaults: &Value, rows: &[Row]) -> Result<Vec<ParamSpec>> {
    rows.iter()
        .map(|&(key, label, unit, min, max, log, help)| {
            let node = lookup(defaults, key);
            let default = node
                .and_then(Value::as_f64)
                .ok_or_else(|| Error::invalid(format!("schema.{key}"), "no numeric default for this key"))?;
            let integer = node.is_some_and(|v| v.is_u64() || v.is_i64());
            Ok(ParamSpec {
                key: key.into(),
                label: label.into(),
                unit: unit.into(),
                default,
                min,
                max,
                log,
                integer,
                help: help.into(),
                group: None,
            })
        })
        .collect()
}

fn to_value<T: Serialize>(v: &T) -> Result<Value> {
    serde_json::to_value(v).map_err(|e| Error::parse("schema", e.to_string()))
}

/// A controller gain's row: its heading, then as [`Row`].
type GainRow = (GainGroup, &'static str, &'static str, &'static str, f64, f64, bool, &'static str);

/// The specs of controller gains, each under its heading.
fn gain_specs(defaults: &Value, rows: &[GainRow]) -> Result<Vec<ParamSpec>> {
    let plain: Vec<Row> =
        rows.iter().map(|&(_, k, l, u, lo, hi, log, h)| (k, l, u, lo, hi, log, h)).collect();
    let mut out = specs(defaults, &plain)?;
    for (spec, row) in out.iter_mut().zip(rows) {
        spec.group = Some(row.0.title().to_string());
    }
    Ok(out)
}

use GainGroup as G;

const ARC_ROWS: &[GainRow] = &[
    (G::Feedback, "k1_per_s", "k₁", "1/s", 10.0, 4000.0, true, "bandwidth of p = e' + k₁ e"),
    (G::Feedback, "ks1_v_s_per_m", "kₛ₁", "V/(m/s)", 0.0, 3000.0, false, "stabilising feedback uₛ₁ = −kₛ₁ p"),
    (G::Feedback, "ks2_v_s_per_m", "kₛ₂", "V/(m/s)", 0.0, 3000.0, false, "robust feedback uₛ₂ = −kₛ₂ p"),
    (G::Adaptation, "gamma.0", "Γ m", "-", 0.0, 1000.0, false, "adaptation rate of the mass"),
    (G::Adaptation, "gamma.1", "Γ B", "-", 0.0, 1000.0, false, "adaptation rate of viscous friction"),
    (G::Adaptation, "gamma.2", "Γ Af", "-", 0.0, 100.0, false, "adaptation rate of Coulomb friction"),
    (
        G::Adaptation,
        "gamma.3",
        "Γ D₀",
        "-",
        0.0,
        20000.0,
        false,
        "adaptation rate of the constant disturbance",
    ),
    (G::InitialEstimates, "theta0.0", "m̂(0)", "V s²/m", 0.05, 0.5, false, "initial mass estimate"),
    (G::InitialEstimates, "theta0.1", "B̂(0)", "V s/m", 0.0, 0.5, false, "initial viscous estimate"),
    (G::InitialEstimates, "theta0.2", "Âf(0)", "V", 0.0, 0.5, false, "initial Coulomb estimate"),
    (G::InitialEstimates, "theta0.3", "D̂₀(0)", "V", -1.0, 1.0, false, "initial disturbance estimate"),
    (
        G::SignShape,
        "shape.eps_mps",
        "ε Sf",
        "m/s",
        1e-7,
        1e-2,
        true,
        "smoothing of sign(yd') in the regressor",
    ),
    (G::Projection, "theta_min.0", "m min", "V s²/m", 0.0, 0.5, false, "projection: lower bound of m̂"),
    (G::Projection, "theta_max.0", "m max", "V s²/m", 0.05, 2.0, false, "projection: upper bound of m̂"),
    (G::Projection, "theta_min.1", "B min", "V s/m", 0.0, 0.5, false, "projection: lower bound of B̂"),
    (G::Projection, "theta_max.1", "B max", "V s/m", 0.0, 2.0, false, "projection: upper bound of B̂"),
    (G::Projection, "theta_min.2", "Af min", "V", 0.0, 0.5, false, "projection: lower bound of Âf"),
    (G::Projection, "theta_max.2", "Af max", "V", 0.0, 2.0, false, "projection: upper bound of Âf"),
    (G::Projection, "theta_min.3", "D₀ min", "V", -5.0, 0.0, false, "projection: lower bound of D̂₀"),
    (G::Projection, "theta_max.3", "D₀ max", "V", 0.0, 5.0, false, "projection: upper bound of D̂₀"),
];

const PID_ROWS: &[GainRow] = &[
    (G::Feedback, "kp_v_per_m", "kp", "V/m", 0.0, 2e6, false, "proportional gain"),
    (G::Feedback, "ki_v_per_m_s", "ki", "V/(m s)", 0.0, 1e8, false, "integral gain"),
    (G::Feedback, "kd_v_s_per_m", "kd", "V/(m/s)", 0.0, 3000.0, false, "derivative gain"),
    (
        G::Feedback,
        "derivative_cutoff_hz",
        "f_d",
        "Hz",
        0.0,
        2500.0,
        false,
        "derivative low-pass cut-off (0: none)",
    ),
    (
        G::Feedback,
        "integral_limit_v",
        "I max",
        "V",
        0.0,
        10.0,
        false,
        "anti-windup clamp of the integral term",
    ),
];

const PID_FF_ROWS: &[GainRow] = &[
    (
        G::FeedForward,
        "ff_mass_v_s2_per_m",
        "m0",
        "V s²/m",
        0.0,
        0.5,
        false,
        "nominal mass of the feed-forward",
    ),
    (G::FeedForward, "ff_viscous_v_s_per_m", "B0", "V s/m", 0.0, 0.5, false, "nominal viscous friction"),
    (G::FeedForward, "ff_coulomb_v", "Af0", "V", 0.0, 0.5, false, "nominal Coulomb friction"),
];

const ARC_LUGRE_ROWS: &[GainRow] = &[
    (G::Feedback, "k1_per_s", "k₁", "1/s", 10.0, 4000.0, true, "bandwidth of p = e' + k₁ e"),
    (G::Feedback, "ks1_v_s_per_m", "kₛ₁", "V/(m/s)", 0.0, 3000.0, false, "stabilising feedback uₛ₁ = −kₛ₁ p"),
    (G::Feedback, "ks2_v_s_per_m", "kₛ₂", "V/(m/s)", 0.0, 3000.0, false, "robust feedback uₛ₂ = −kₛ₂ p"),
    (G::AssumedModel, "mass_v_s2_per_m", "m", "V s²/m", 0.05, 0.5, false, "mass the controller assumes"),
    (G::Adaptation, "gamma_d", "γD", "-", 0.0, 20000.0, false, "adaptation rate of D̂₀"),
    (G::Adaptation, "gamma_z", "γz", "-", 0.0, 1.0, false, "friction-state observer gain"),
    (
        G::Adaptation,
        "velocity_cutoff_hz",
        "f_v",
        "Hz",
        0.0,
        2500.0,
        false,
        "velocity low-pass for the observer (0: raw)",
    ),
    (
        G::AssumedModel,
        "lugre.sigma0_v_per_m",
        "σ₀",
        "V/m",
        1e3,
        5e4,
        true,
        "bristle stiffness the controller assumes",
    ),
    (
        G::AssumedModel,
        "lugre.sigma1_v_s_per_m",
        "σ₁",
        "V/(m/s)",
        0.0,
        3000.0,
        false,
        "bristle damping the controller assumes",
    ),
    (G::AssumedModel, "lugre.alpha0_v", "α₀", "V", 0.0, 0.5, false, "Coulomb level the controller assumes"),
    (G::AssumedModel, "lugre.alpha1_v", "α₁", "V", 0.0, 0.5, false, "stiction excess the controller assumes"),
    (
        G::AssumedModel,
        "lugre.vs_mps",
        "vₛ",
        "m/s",
        1e-4,
        0.05,
        true,
        "Stribeck velocity the controller assumes",
    ),
    (
        G::AssumedModel,
        "lugre.alpha2_v_s_per_m",
        "α₂",
        "V/(m/s)",
        0.0,
        1.0,
        false,
        "viscous friction the controller assumes",
    ),
    (G::InitialEstimates, "d0_initial_v", "D̂₀(0)", "V", -1.0, 1.0, false, "initial disturbance estimate"),
    (G::Projection, "d0_min_v", "D₀ min", "V", -5.0, 0.0, false, "projection: lower bound of D̂₀"),
    (G::Projection, "d0_max_v", "D₀ max", "V", 0.0, 5.0, false, "projection: upper bound of D̂₀"),
];

const STEPS_ROWS: &[GainRow] = &[
    (G::InputStaircase, "step_v", "Δu", "V", 1e-3, 0.1, true, "height of each input step"),
    (G::InputStaircase, "steps", "n", "-", 1.0, 30.0, false, "levels in each direction"),
    (G::InputStaircase, "hold_s", "hold", "s", 0.01, 2.0, true, "how long each level is held"),
    (G::InputStaircase, "delay_s", "rest", "s", 0.0, 2.0, false, "rest at zero input before the first step"),
];

/// The editable gains of a controller, with defaults from
/// [`ControllerConfig::default_for`] and their headings. DRC and AC list DCARC's gains,
/// including those their law does not use ([`ControllerKind::unused_gains`]).
///
/// # Errors
/// Never in practice: a row whose key has no numeric default (a bug the tests catch).
pub fn controller_schema(kind: ControllerKind) -> Result<Vec<ParamSpec>> {
    let v = to_value(&ControllerConfig::default_for(kind))?;
    match kind {
        ControllerKind::Pid => gain_specs(&v, PID_ROWS),
        ControllerKind::PidFf => {
            let mut s = gain_specs(&v, PID_ROWS)?;
            s.extend(gain_specs(&v, PID_FF_ROWS)?);
            Ok(s)
        }
        ControllerKind::Dcarc | ControllerKind::Drc | ControllerKind::Ac => gain_specs(&v, ARC_ROWS),
        ControllerKind::ArcLugre => gain_specs(&v, ARC_LUGRE_ROWS),
        ControllerKind::Steps => gain_specs(&v, STEPS_ROWS),
    }
}

/// The editable parameters of an effect, with defaults from its typical instance: the
/// fields its file declares ([`crate::effects::Spec::fields`]).
///
/// # Errors
/// An unknown effect name.
pub fn effect_schema(name: &str) -> Result<Vec<ParamSpec>> {
    let kind = EffectKind::parse(name)?;
    let v = to_value(&kind.typical())?;
    let rows: Vec<Row> =
        kind.spec().fields.iter().map(|f| (f.key, f.symbol, f.unit, f.min, f.max, f.log, f.help)).collect();
    specs(&v, &rows)
}

/// The editable sensor values, with the encoder's defaults.
///
/// # Errors
/// Never in practice (kept fallible like the others).
pub fn sensor_schema() -> Result<Vec<ParamSpec>> {
    let v = to_value(&SensorConfig::encoder())?;
    specs(
        &v,
        &[
            ("sample_rate_hz", "fs", "Hz", 500.0, 20000.0, true, "sampling and control rate"),
            ("resolution_m", "res", "m", 0.0, 5e-6, false, "quantisation step (0: none)"),
            ("noise_std_m", "σx", "m", 0.0, 1e-6, false, "position noise before quantisation"),
            ("velocity_average", "N", "-", 1.0, 16.0, false, "backward differences averaged"),
            (
                "noise_seed",
                "seed",
                "-",
                0.0,
                1000.0,
                false,
                "seed of the position noise (same seed, same run)",
            ),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::effects::EFFECT_NAMES;

    #[test]
    fn every_controller_and_effect_has_a_schema_with_defaults_in_range() {
        let mut all = Vec::new();
        for c in ControllerKind::ALL {
            all.extend(controller_schema(c).expect("controller schema"));
        }
        for e in EFFECT_NAMES {
            all.extend(effect_schema(e).expect("effect schema"));
        }
        all.extend(sensor_schema().expect("sensor schema"));
        for s in &all {
            assert!(
                s.min <= s.default && s.default <= s.max,
                "{} default {} outside [{}, {}]",
                s.key,
                s.default,
                s.min,
                s.max
            );
            assert!(!s.log || s.min > 0.0, "{}: a log slider needs min > 0", s.key);
        }
        let k1 = controller_schema(ControllerKind::Dcarc)
            .expect("dcarc")
            .into_iter()
            .find(|s| s.key == "k1_per_s");
        assert_eq!(k1.as_ref().map(|s| s.default), Some(400.0), "the paper's k1");
        assert_eq!(k1.map(|s| s.integer), Some(false), "a gain is a real number");
        let sensor = sensor_schema().expect("sensor schema");
        for key in ["velocity_average", "noise_seed"] {
            assert!(sensor.iter().any(|s| s.key == key && s.integer), "{key} is a whole number");
        }
    }

    #[test]
    fn projection_bounds_and_observer_model_are_editable() {
        let dcarc = controller_schema(ControllerKind::Dcarc).expect("dcarc");
        for i in 0..4 {
            for side in ["theta_min", "theta_max"] {
                let key = format!("{side}.{i}");
                assert!(dcarc.iter().any(|s| s.key == key), "{key} in the dcarc schema");
            }
        }
        let lugre = controller_schema(ControllerKind::ArcLugre).expect("arc-lugre");
        for key in ["d0_min_v", "d0_max_v", "d0_initial_v", "lugre.vs_mps", "lugre.alpha2_v_s_per_m"] {
            assert!(lugre.iter().any(|s| s.key == key), "{key} in the arc-lugre schema");
        }
    }

    #[test]
    fn every_gain_has_a_heading_and_every_unused_gain_is_a_gain() {
        for kind in ControllerKind::ALL {
            let specs = controller_schema(kind).expect("schema");
            assert!(specs.iter().all(|s| s.group.is_some()), "{kind}: a gain without a heading");
            for key in kind.unused_gains() {
                assert!(
                    *key == "projection" || specs.iter().any(|s| s.key == *key),
                    "{kind}: unused {key} is not one of its gains"
                );
            }
        }
        let dcarc = controller_schema(ControllerKind::Dcarc).expect("dcarc");
        let group = |key: &str| dcarc.iter().find(|s| s.key == key).and_then(|s| s.group.clone());
        assert_eq!(group("theta_max.2").as_deref(), Some("Projection bounds"));
        assert_eq!(group("k1_per_s").as_deref(), Some("Feedback"));
    }

    #[test]
    fn the_velocity_gain_rule_is_the_law() {
        for kind in ControllerKind::ALL {
            let cfg = ControllerConfig::default_for(kind);
            let v = to_value(&cfg).expect("json");
            let from_keys = kind
                .velocity_gain()
                .map(|g| g.keys.iter().filter_map(|k| lookup(&v, k).and_then(Value::as_f64)).sum::<f64>());
            assert_eq!(from_keys, cfg.velocity_gain_v_s_per_m(), "{kind}");
        }
    }
}
