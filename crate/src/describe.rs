//! The core describes itself: everything the page renders about controllers, presets,
//! the sensor and the effects, in one serde value ([`describe`]), so the page holds no
//! copy of the core's names, words, families, unused gains or rules; and the statuses
//! and verdicts its answers carry ([`Statuses`]), which the page's `web/js/kinds.js`
//! names once and a page test holds to this list.

use serde::Serialize;

use crate::error::Result;
use crate::identify::diagnosis::diagnose::Status as DiagnosisStatus;
use crate::sim::control::{ControllerKind, Family, VelocityGain};
use crate::sim::convergence::EstimateStatus;
use crate::sim::feasibility::FeasibilityVerdict;
use crate::sim::plant::EFFECT_NAMES;
use crate::sim::schema::{controller_schema, effect_schema, sensor_schema, ParamSpec};
use crate::teach::presets::{preset, Reported, PRESET_NAMES};

/// Everything the page shows about the core's choices.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Description {
    /// Every controller, in [`ControllerKind::ALL`]'s order.
    pub controllers: Vec<ControllerDescription>,
    /// Every preset, in [`PRESET_NAMES`]'s order.
    pub presets: Vec<PresetDescription>,
    /// The sensor's editable values.
    pub sensor: Vec<ParamSpec>,
    /// The effects of the simulated rig, in the order of their list ([`EFFECT_NAMES`]).
    pub effects: Vec<EffectDescription>,
    /// Every status and verdict the core's answers carry, by their serde names.
    pub statuses: Statuses,
    /// Saturation shorter than this in a run is not worth a note \[s\]: the page's banner and
    /// the lessons' verdicts say the amplifier clipped only from here
    /// ([`crate::teach::lessons::CLIPPED_MATTERS_S`]).
    pub saturation_matters_s: f64,
}

/// The statuses and verdicts the page tells apart, each list every variant of its enum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Statuses {
    /// What became of an estimate ([`EstimateStatus`], `Lab.convergence`).
    pub convergence: Vec<EstimateStatus>,
    /// Can the amplifier drive a reference ([`FeasibilityVerdict`], `feasibility`).
    pub feasibility: Vec<FeasibilityVerdict>,
    /// How a diagnosis ends ([`DiagnosisStatus`], the model page's analysis).
    pub diagnosis: Vec<DiagnosisStatus>,
}

impl Statuses {
    /// Every variant of each enum. The matches make a new variant a compile error here,
    /// beside the list it must join.
    pub fn all() -> Statuses {
        use DiagnosisStatus as D;
        use EstimateStatus as E;
        use FeasibilityVerdict as F;
        let convergence = [E::Converged, E::Settling, E::NotExcited, E::NotAdapted, E::Frozen];
        let feasibility = [F::Feasible, F::Marginal, F::Infeasible, F::Unlimited];
        let diagnosis = [D::Named, D::AtNoiseFloor, D::Unexplained];
        let _listed = |e: E, f: F, d: D| {
            match e {
                E::Converged | E::Settling | E::NotExcited | E::NotAdapted | E::Frozen => {}
            }
            match f {
                F::Feasible | F::Marginal | F::Infeasible | F::Unlimited => {}
            }
            match d {
                D::Named | D::AtNoiseFloor | D::Unexplained => {}
            }
        };
        Statuses {
            convergence: convergence.to_vec(),
            feasibility: feasibility.to_vec(),
            diagnosis: diagnosis.to_vec(),
        }
    }
}

/// One controller kind, with its gains.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ControllerDescription {
    /// Its name (`"dcarc"`).
    pub kind: ControllerKind,
    /// Short name ([`ControllerKind::short`]).
    pub short: &'static str,
    /// Long name ([`ControllerKind::long`]).
    pub long: &'static str,
    /// What it does ([`ControllerKind::help`]).
    pub help: &'static str,
    /// Its family.
    pub family: Family,
    /// Its editable gains, each marked used or not by its law.
    pub gains: Vec<GainDescription>,
    /// Keys of its configuration its law ignores (gains and switches such as
    /// `projection`), [`ControllerKind::unused_gains`].
    pub unused: &'static [&'static str],
    /// Its gain on the velocity error and the law (`None`: open loop).
    pub velocity_gain: Option<VelocityGain>,
    /// Its stated tuning rule in words, if it has one ([`ControllerKind::tuning_rule`]).
    pub tuning_rule: Option<&'static str>,
}

/// One gain of a controller.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GainDescription {
    /// Label, unit, default, range, heading.
    #[serde(flatten)]
    pub spec: ParamSpec,
    /// Whether the controller's law uses it ([`ControllerKind::uses`]).
    pub used: bool,
}

/// One preset run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PresetDescription {
    /// Name, as on the command line.
    pub name: &'static str,
    /// Its title in the page's menu.
    pub label: &'static str,
    /// One line for humans.
    pub description: &'static str,
    /// What the paper reports for it (`None`: not one of the paper's runs).
    pub reported: Option<Reported>,
}

/// One effect of the simulated rig, as the core knows it today.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EffectDescription {
    /// Name, as in the rig's JSON `type`.
    pub name: &'static str,
    /// Its name on the page ([`crate::effects::EffectKind::title`]).
    pub title: &'static str,
    /// Which part of the plant equation it belongs to.
    pub role: crate::effects::Role,
    /// Whether the identification searches for it.
    pub candidate: bool,
    /// Its physics in plain words ([`crate::sim::plant::EffectKind::physics`]).
    pub physics: &'static str,
    /// Its editable parameters ([`effect_schema`]).
    pub params: Vec<ParamSpec>,
}

/// The description of one controller kind.
///
/// # Errors
/// Never in practice (a schema row without a default, which the tests catch).
pub fn describe_controller(kind: ControllerKind) -> Result<ControllerDescription> {
    let gains = controller_schema(kind)?
        .into_iter()
        .map(|spec| GainDescription { used: kind.uses(&spec.key), spec })
        .collect();
    Ok(ControllerDescription {
        kind,
        short: kind.short(),
        long: kind.long(),
        help: kind.help(),
        family: kind.family(),
        gains,
        unused: kind.unused_gains(),
        velocity_gain: kind.velocity_gain(),
        tuning_rule: kind.tuning_rule(),
    })
}

/// The whole description.
///
/// # Errors
/// Never in practice (an unknown name in the core's own lists, which the tests catch).
pub fn describe() -> Result<Description> {
    let controllers = ControllerKind::ALL.into_iter().map(describe_controller).collect::<Result<_>>()?;
    let presets = PRESET_NAMES
        .iter()
        .map(|name| {
            let p = preset(name)?;
            Ok(PresetDescription {
                name: p.name,
                label: p.label,
                description: p.description,
                reported: p.reported,
            })
        })
        .collect::<Result<_>>()?;
    let effects = EFFECT_NAMES
        .iter()
        .map(|&name| {
            let kind = crate::sim::plant::EffectKind::parse(name)?;
            Ok(EffectDescription {
                name,
                title: kind.title(),
                role: kind.role(),
                candidate: kind.is_candidate(),
                physics: kind.physics(),
                params: effect_schema(name)?,
            })
        })
        .collect::<Result<_>>()?;
    Ok(Description {
        controllers,
        presets,
        sensor: sensor_schema()?,
        effects,
        statuses: Statuses::all(),
        saturation_matters_s: crate::teach::lessons::CLIPPED_MATTERS_S,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn describes_every_controller_preset_and_effect() {
        let d = describe().expect("describe");
        assert_eq!(d.controllers.len(), ControllerKind::ALL.len());
        assert_eq!(d.presets.len(), PRESET_NAMES.len());
        assert_eq!(d.effects.len(), EFFECT_NAMES.len());
        let v = serde_json::to_value(&d).expect("json");
        let ac = &v["controllers"][5];
        assert_eq!(ac["kind"], "ac");
        assert_eq!(ac["family"], "arc-family");
        assert_eq!(ac["velocity_gain"]["text"], "kₛ = kₛ₁");
        let ks2 = ac["gains"].as_array().and_then(|g| g.iter().find(|s| s["key"] == "ks2_v_s_per_m"));
        assert_eq!(ks2.map(|s| s["used"].clone()), Some(serde_json::json!(false)));
        assert_eq!(ks2.map(|s| s["group"].clone()), Some(serde_json::json!("Feedback")));
        assert_eq!(v["controllers"][0]["tuning_rule"], crate::sim::control::PID_RULE);
        assert_eq!(v["presets"][0]["label"], "Paper · high speed (0.4 m at 2 m/s)");
        assert!(v["effects"][0]["physics"].as_str().is_some_and(|s| s.starts_with("LuGre dynamic friction")));
        assert_eq!(v["effects"][0]["title"], "LuGre dynamic friction");
        assert_eq!(v["statuses"]["diagnosis"][1], "at-noise-floor");
        assert_eq!(v["statuses"]["convergence"][4], "frozen");
        assert_eq!(v["statuses"]["feasibility"].as_array().map(Vec::len), Some(4));
    }
}
