//! The kinds of controller, as one closed list: their names, the words the page and the
//! CLI show for them, their family, and which gains of their configuration their law
//! uses. Everything that names a controller reads it from here.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// A kind of controller, named as on the command line (`pid`, `pid-ff`, `dcarc`,
/// `arc-lugre`, `drc`, `ac`, `steps`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    /// PID with filtered derivative and anti-windup.
    Pid,
    /// PID plus fixed model feed-forward from nominal parameters.
    PidFf,
    /// Desired-compensation ARC (eq. 14-16).
    Dcarc,
    /// ARC with LuGre compensation and a projection friction-state observer (eq. 21-23).
    ArcLugre,
    /// Deterministic robust control: DCARC's structure with adaptation off.
    Drc,
    /// Adaptive control: adaptation without projection or robust term `us2`.
    Ac,
    /// Open loop: a staircase of input steps (the presliding experiment, Fig. 2).
    Steps,
}

/// What a controller is built from: the PID family (feedback on `e` with gains
/// `kp, ki, kd`), the ARC family (the loop `p = e' + k1 e`, `us = -ks p`), or no feedback.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Family {
    /// PID and PID + FF.
    #[serde(rename = "pid-family")]
    Pid,
    /// DCARC, ARC-LuGre, DRC and AC: `p = e' + k1 e` with `us = -ks p`.
    #[serde(rename = "arc-family")]
    Arc,
    /// The open-loop input steps.
    #[serde(rename = "open-loop")]
    OpenLoop,
}

/// The gain on the velocity error of a controller: which gains of its configuration add
/// up to it, and the law in words. [`crate::sim::control::ControllerConfig::velocity_gain_v_s_per_m`]
/// computes it; a test checks that the two agree.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VelocityGain {
    /// Its symbol (`ks`, `kd`).
    pub symbol: &'static str,
    /// The keys of the gains that add up to it.
    pub keys: &'static [&'static str],
    /// The law in words (`ks = ks1 + ks2`).
    pub text: &'static str,
}

const KS_ARC: VelocityGain =
    VelocityGain {
        symbol: "kₛ", keys: &["ks1_v_s_per_m", "ks2_v_s_per_m"], text: "kₛ = kₛ₁ + kₛ₂"
    };
const KS_AC: VelocityGain = VelocityGain { symbol: "kₛ", keys: &["ks1_v_s_per_m"], text: "kₛ = kₛ₁" };
const KD: VelocityGain = VelocityGain { symbol: "kd", keys: &["kd_v_s_per_m"], text: "kd" };

/// The projection's bounds of DCARC's configuration, by key.
const BOUNDS: [&str; 8] = [
    "theta_min.0",
    "theta_min.1",
    "theta_min.2",
    "theta_min.3",
    "theta_max.0",
    "theta_max.1",
    "theta_max.2",
    "theta_max.3",
];

/// AC has no robust term `us2` and never projects.
const AC_UNUSED: [&str; 10] = [
    "ks2_v_s_per_m",
    BOUNDS[0],
    BOUNDS[1],
    BOUNDS[2],
    BOUNDS[3],
    BOUNDS[4],
    BOUNDS[5],
    BOUNDS[6],
    BOUNDS[7],
    "projection",
];

/// DRC does not adapt: no rates, no bounds, no projection (`theta^(0)` is its model).
const DRC_UNUSED: [&str; 13] = [
    "gamma.0",
    "gamma.1",
    "gamma.2",
    "gamma.3",
    BOUNDS[0],
    BOUNDS[1],
    BOUNDS[2],
    BOUNDS[3],
    BOUNDS[4],
    BOUNDS[5],
    BOUNDS[6],
    BOUNDS[7],
    "projection",
];

const fn names_of<const N: usize>(kinds: [ControllerKind; N]) -> [&'static str; N] {
    let mut out = [""; N];
    let mut i = 0;
    while i < N {
        out[i] = kinds[i].name();
        i += 1;
    }
    out
}

/// Names of all controllers, as used on the command line, in [`ControllerKind::ALL`]'s order.
pub const CONTROLLER_NAMES: &[&str] = &names_of(ControllerKind::ALL);

impl ControllerKind {
    /// Every kind, in the order the page and the CLI list them.
    pub const ALL: [ControllerKind; 7] = [
        ControllerKind::Pid,
        ControllerKind::PidFf,
        ControllerKind::Dcarc,
        ControllerKind::ArcLugre,
        ControllerKind::Drc,
        ControllerKind::Ac,
        ControllerKind::Steps,
    ];

    /// The name, as on the command line and in the JSON `type` (`"arc-lugre"`).
    pub const fn name(self) -> &'static str {
        match self {
            ControllerKind::Pid => "pid",
            ControllerKind::PidFf => "pid-ff",
            ControllerKind::Dcarc => "dcarc",
            ControllerKind::ArcLugre => "arc-lugre",
            ControllerKind::Drc => "drc",
            ControllerKind::Ac => "ac",
            ControllerKind::Steps => "steps",
        }
    }

    /// The kind of a name.
    ///
    /// # Errors
    /// An unknown name: the message suggests the nearest one and lists them all.
    pub fn parse(name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .ok_or_else(|| Error::unknown("controller", name, CONTROLLER_NAMES))
    }

    /// The short name of legends and tables (`"ARC-LuGre"`).
    pub const fn short(self) -> &'static str {
        match self {
            ControllerKind::Pid => "PID",
            ControllerKind::PidFf => "PID+FF",
            ControllerKind::Dcarc => "DCARC",
            ControllerKind::ArcLugre => "ARC-LuGre",
            ControllerKind::Drc => "DRC",
            ControllerKind::Ac => "AC",
            ControllerKind::Steps => "Steps",
        }
    }

    /// The long name of menus and messages (`"ARC + LuGre observer"`).
    pub const fn long(self) -> &'static str {
        match self {
            ControllerKind::Pid => "PID",
            ControllerKind::PidFf => "PID + feed-forward",
            ControllerKind::Dcarc => "DCARC (adaptive robust)",
            ControllerKind::ArcLugre => "ARC + LuGre observer",
            ControllerKind::Drc => "DRC (robust only)",
            ControllerKind::Ac => "AC (adaptive only)",
            ControllerKind::Steps => "Open-loop input steps (Fig. 2)",
        }
    }

    /// One or two sentences on what the controller does.
    pub const fn help(self) -> &'static str {
        match self {
            ControllerKind::Pid => "Classical PID on the tracking error, as industry uses.",
            ControllerKind::PidFf => {
                "PID plus a fixed feed-forward from the nominal model: m0, B0, Af0 are DCARC's initial \
                 estimates θ̂(0), not the rig's true values (Feed-forward gains below)."
            }
            ControllerKind::Dcarc => {
                "Desired-compensation ARC (eq. 14-16): model compensation from the desired trajectory, \
                 adapted by projection, plus robust feedback on p = e' + k1 e."
            }
            ControllerKind::ArcLugre => {
                "ARC with LuGre friction compensation and a projection-type friction-state observer ẑ \
                 (eq. 20-24)."
            }
            ControllerKind::Drc => "The robust feedback of DCARC with adaptation off.",
            ControllerKind::Ac => "Adaptation without the robust term: fragile to disturbances.",
            ControllerKind::Steps => {
                "No feedback: the input rises in small held steps, then falls (the paper's Fig. 2). \
                 Below break-away each step settles at about u/σ₀ (presliding). Pick the trajectory \
                 “Hold at rest” and the 20 nm laser to watch it."
            }
        }
    }

    /// The family the controller belongs to.
    pub const fn family(self) -> Family {
        match self {
            ControllerKind::Pid | ControllerKind::PidFf => Family::Pid,
            ControllerKind::Dcarc | ControllerKind::ArcLugre | ControllerKind::Drc | ControllerKind::Ac => {
                Family::Arc
            }
            ControllerKind::Steps => Family::OpenLoop,
        }
    }

    /// The keys of the configuration (as in its JSON, `gamma.3`, `projection`) that this
    /// kind's law does not use: changing them changes nothing (`tests/controller_laws.rs`
    /// checks it). DRC and AC share DCARC's configuration but use part of it.
    pub const fn unused_gains(self) -> &'static [&'static str] {
        match self {
            ControllerKind::Ac => &AC_UNUSED,
            ControllerKind::Drc => &DRC_UNUSED,
            _ => &[],
        }
    }

    /// Whether this kind's law uses the value at `key` of its configuration.
    pub fn uses(self, key: &str) -> bool {
        !self.unused_gains().contains(&key)
    }

    /// The gain on the velocity error and its law (`None` for the open-loop steps).
    pub const fn velocity_gain(self) -> Option<VelocityGain> {
        match self {
            ControllerKind::Pid | ControllerKind::PidFf => Some(KD),
            ControllerKind::Dcarc | ControllerKind::ArcLugre | ControllerKind::Drc => Some(KS_ARC),
            ControllerKind::Ac => Some(KS_AC),
            ControllerKind::Steps => None,
        }
    }

    /// The stated tuning rule of its gains, in words ([`crate::sim::control::PID_RULE`] for
    /// the PID family; `None` for the others).
    pub const fn tuning_rule(self) -> Option<&'static str> {
        match self.family() {
            Family::Pid => Some(crate::sim::control::PID_RULE),
            Family::Arc | Family::OpenLoop => None,
        }
    }
}

impl FromStr for ControllerKind {
    type Err = Error;

    fn from_str(s: &str) -> Result<Self> {
        Self::parse(s)
    }
}

impl fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_match_serde() {
        assert_eq!(CONTROLLER_NAMES, &["pid", "pid-ff", "dcarc", "arc-lugre", "drc", "ac", "steps"]);
        for k in ControllerKind::ALL {
            assert_eq!(ControllerKind::parse(k.name()).ok(), Some(k));
            assert_eq!(k.to_string().parse::<ControllerKind>().ok(), Some(k));
            let json = serde_json::to_string(&k).unwrap_or_default();
            assert_eq!(json, format!("\"{}\"", k.name()));
        }
        let msg = ControllerKind::parse("dcar").err().map(|e| e.to_string()).unwrap_or_default();
        assert!(msg.contains("did you mean \"dcarc\"") && msg.contains("valid choices"), "{msg}");
    }
}
