//! The identification's side of the typed catalogue: which [`EffectKind`]s are
//! candidates, the fitted form of each ([`ModelEffect`], with its nonlinear
//! parameters), the parameters a fit reports ([`Param`], with their bounds and units),
//! each candidate's signature in the residual, and the experiments that tell
//! look-alikes apart.
//!
//! Everything here is an exhaustive `match` on [`EffectKind`], [`ModelEffect`] or
//! [`Param`]: a new effect is placed in every one of them or the crate does not
//! compile. Its regressor columns are in [`super::model`], its search in
//! [`super::search`], its plant form in [`super::rig`], its force law for the
//! simulator in [`crate::plant::Effect::force_v`]; `identify::rig`'s tests check that
//! the regressors and the plant's force law are the same force.

use std::collections::BTreeMap;

use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

use crate::error::{Error, Result};
pub use crate::plant::EffectKind;

/// The identification's candidates, in the order they are reported and tie-broken.
pub const CANDIDATES: [EffectKind; 10] = [
    EffectKind::Stribeck,
    EffectKind::Presliding,
    EffectKind::Cogging,
    EffectKind::Ripple,
    EffectKind::Payload,
    EffectKind::Offset,
    EffectKind::Asymmetry,
    EffectKind::Spring,
    EffectKind::PositionFriction,
    EffectKind::Delay,
];

/// A parameter of a fitted model: a linear coefficient, a nonlinear parameter found by
/// search, or one derived from them. Serialised as its [`Param::key`] (units in the
/// name, volts for force as in the paper; [`Param::unit`] gives the unit in the data's
/// own force unit).
#[allow(missing_docs)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Param {
    Mass,
    Viscous,
    Coulomb,
    Sigma1,
    BristleK,
    Sigma0,
    Alpha1,
    StribeckVelocity,
    CoggingSin,
    CoggingCos,
    CoggingPitch,
    CoggingAmplitude,
    RippleSin,
    RippleCos,
    RipplePitch,
    RippleFraction,
    Pitch,
    PayloadMass,
    PayloadTime,
    PayloadEarliest,
    PayloadLatest,
    MassRatio,
    Offset,
    DeltaCoulomb,
    DeltaViscous,
    CoulombPlus,
    CoulombMinus,
    ViscousPlus,
    ViscousMinus,
    Stiffness,
    SpringConstant,
    Rest,
    StretchStart,
    StretchEnd,
    StretchExtra,
    Delay,
}

/// How a parameter scales with the unit of force: `force^power rest`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dimension {
    /// Power of the force unit (0 or 1).
    pub force_power: u8,
    /// The rest of the unit (`" s^2/m"`, `"m"`, `""`).
    pub rest: &'static str,
}

const fn dim(force_power: u8, rest: &'static str) -> Dimension {
    Dimension { force_power, rest }
}

impl Param {
    /// The key in JSON and text, units in the name (`"mass_v_s2_per_m"`).
    pub const fn key(self) -> &'static str {
        match self {
            Param::Mass => "mass_v_s2_per_m",
            Param::Viscous => "viscous_v_s_per_m",
            Param::Coulomb => "coulomb_v",
            Param::Sigma1 => "sigma1_v_s_per_m",
            Param::BristleK => "k_per_m",
            Param::Sigma0 => "sigma0_v_per_m",
            Param::Alpha1 => "alpha1_v",
            Param::StribeckVelocity => "vs_mps",
            Param::CoggingSin => "cogging_sin_v",
            Param::CoggingCos => "cogging_cos_v",
            Param::CoggingPitch => "cogging_pitch_m",
            Param::CoggingAmplitude => "amplitude_v",
            Param::RippleSin => "ripple_sin",
            Param::RippleCos => "ripple_cos",
            Param::RipplePitch => "ripple_pitch_m",
            Param::RippleFraction => "fraction",
            Param::Pitch => "pitch_m",
            Param::PayloadMass => "payload_mass_v_s2_per_m",
            Param::PayloadTime => "time_s",
            Param::PayloadEarliest => "time_earliest_s",
            Param::PayloadLatest => "time_latest_s",
            Param::MassRatio => "mass_ratio",
            Param::Offset => "offset_v",
            Param::DeltaCoulomb => "delta_v",
            Param::DeltaViscous => "delta_b_v_s_per_m",
            Param::CoulombPlus => "coulomb_plus_v",
            Param::CoulombMinus => "coulomb_minus_v",
            Param::ViscousPlus => "viscous_plus_v_s_per_m",
            Param::ViscousMinus => "viscous_minus_v_s_per_m",
            Param::Stiffness => "stiffness_v_per_m",
            Param::SpringConstant => "spring_constant_v",
            Param::Rest => "rest_m",
            Param::StretchStart => "start_m",
            Param::StretchEnd => "end_m",
            Param::StretchExtra => "extra_v",
            Param::Delay => "delay_s",
        }
    }

    /// Its name without a unit (`"mass"`), for text that prints the unit beside the
    /// value: the data's unit, which the key's volt spelling may not be.
    pub const fn label(self) -> &'static str {
        match self {
            Param::Mass => "mass",
            Param::Viscous => "viscous",
            Param::Coulomb => "coulomb",
            Param::Sigma1 => "sigma1 (bristle damping)",
            Param::BristleK => "bristle k",
            Param::Sigma0 => "sigma0 (bristle stiffness)",
            Param::Alpha1 => "Stribeck excess",
            Param::StribeckVelocity => "Stribeck velocity",
            Param::CoggingSin => "cogging sin",
            Param::CoggingCos => "cogging cos",
            Param::CoggingPitch => "cogging pitch",
            Param::CoggingAmplitude => "cogging amplitude",
            Param::RippleSin => "ripple sin",
            Param::RippleCos => "ripple cos",
            Param::RipplePitch => "ripple pitch",
            Param::RippleFraction => "ripple fraction",
            Param::Pitch => "pitch",
            Param::PayloadMass => "payload mass",
            Param::PayloadTime => "payload time",
            Param::PayloadEarliest => "payload time, earliest",
            Param::PayloadLatest => "payload time, latest",
            Param::MassRatio => "mass ratio",
            Param::Offset => "offset",
            Param::DeltaCoulomb => "Coulomb asymmetry",
            Param::DeltaViscous => "viscous asymmetry",
            Param::CoulombPlus => "coulomb plus",
            Param::CoulombMinus => "coulomb minus",
            Param::ViscousPlus => "viscous plus",
            Param::ViscousMinus => "viscous minus",
            Param::Stiffness => "stiffness",
            Param::SpringConstant => "spring constant",
            Param::Rest => "spring rest position",
            Param::StretchStart => "stretch start",
            Param::StretchEnd => "stretch end",
            Param::StretchExtra => "stretch extra friction",
            Param::Delay => "input delay",
        }
    }

    /// Its unit, as a power of the force unit times the rest.
    pub const fn dimension(self) -> Dimension {
        match self {
            Param::Mass | Param::PayloadMass => dim(1, " s^2/m"),
            Param::Viscous
            | Param::Sigma1
            | Param::DeltaViscous
            | Param::ViscousPlus
            | Param::ViscousMinus => dim(1, " s/m"),
            Param::Coulomb
            | Param::Alpha1
            | Param::CoggingSin
            | Param::CoggingCos
            | Param::CoggingAmplitude
            | Param::Offset
            | Param::DeltaCoulomb
            | Param::CoulombPlus
            | Param::CoulombMinus
            | Param::SpringConstant
            | Param::StretchExtra => dim(1, ""),
            Param::Sigma0 | Param::Stiffness => dim(1, "/m"),
            Param::BristleK => dim(0, "1/m"),
            Param::StribeckVelocity => dim(0, "m/s"),
            Param::CoggingPitch
            | Param::RipplePitch
            | Param::Pitch
            | Param::Rest
            | Param::StretchStart
            | Param::StretchEnd => dim(0, "m"),
            Param::PayloadTime | Param::PayloadEarliest | Param::PayloadLatest | Param::Delay => dim(0, "s"),
            Param::RippleSin | Param::RippleCos | Param::RippleFraction | Param::MassRatio => dim(0, ""),
        }
    }

    /// Its unit with force in `force_unit` (`"N s^2/m"` for the mass when forces are in
    /// newtons); empty for a pure number.
    pub fn unit(self, force_unit: &str) -> String {
        let d = self.dimension();
        match (d.force_power, d.rest) {
            (0, rest) => rest.to_string(),
            (_, rest) => format!("{force_unit}{rest}"),
        }
    }

    /// The lower bound a linear coefficient is projected onto, with what a value below
    /// it would mean; `None` for a coefficient of free sign.
    pub const fn lower_bound(self) -> Option<(f64, &'static str)> {
        Some(match self {
            Param::Viscous => (0.0, "a viscous friction that pushes the carriage along"),
            Param::Coulomb => (0.0, "a Coulomb friction that pushes the carriage along"),
            Param::Alpha1 => {
                (0.0, "friction lower near zero speed than in sliding: the opposite of Stribeck")
            }
            Param::Sigma1 => (0.0, "a bristle damping that feeds energy in"),
            Param::Stiffness => (0.0, "a spring that pushes the carriage away from its rest position"),
            _ => return None,
        })
    }
}

impl std::fmt::Display for Param {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.key())
    }
}

impl Serialize for Param {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.key())
    }
}

/// Fitted parameters by [`Param`].
pub type Params = BTreeMap<Param, f64>;

/// The parameters of the base model (inertia, viscous, Coulomb).
pub const BASE_PARAMS: [Param; 3] = [Param::Mass, Param::Viscous, Param::Coulomb];

/// A candidate effect in the model, with its nonlinear parameters fixed (found by
/// search); its linear ones are fitted by least squares. Serialised as
/// `{"effect": name, "nonlinear": {param: value}}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModelEffect {
    /// Stribeck excess with its velocity.
    Stribeck {
        /// Stribeck velocity [m/s].
        vs_mps: f64,
    },
    /// LuGre bristles replacing the Coulomb jump.
    Presliding {
        /// Bristle stiffness over the Coulomb level, `sigma0 / Fc` [1/m].
        k_per_m: f64,
    },
    /// Cogging of the given pitch.
    Cogging {
        /// Magnet pitch \[m\].
        pitch_m: f64,
    },
    /// Force ripple of the given pitch.
    Ripple {
        /// Magnet pitch \[m\].
        pitch_m: f64,
    },
    /// A payload change at a time.
    Payload {
        /// Time of the change \[s\].
        time_s: f64,
    },
    /// A constant force.
    Offset,
    /// Direction-dependent Coulomb and viscous friction.
    Asymmetry,
    /// A spring-like pull, linear in position.
    Spring,
    /// Friction raised on a stretch.
    PositionFriction {
        /// Start of the stretch \[m\].
        start_m: f64,
        /// End of the stretch \[m\].
        end_m: f64,
    },
    /// An input delay beyond the zero-order hold.
    Delay {
        /// Delay \[s\].
        delay_s: f64,
    },
}

impl ModelEffect {
    /// Its kind.
    pub const fn kind(&self) -> EffectKind {
        match self {
            ModelEffect::Stribeck { .. } => EffectKind::Stribeck,
            ModelEffect::Presliding { .. } => EffectKind::Presliding,
            ModelEffect::Cogging { .. } => EffectKind::Cogging,
            ModelEffect::Ripple { .. } => EffectKind::Ripple,
            ModelEffect::Payload { .. } => EffectKind::Payload,
            ModelEffect::Offset => EffectKind::Offset,
            ModelEffect::Asymmetry => EffectKind::Asymmetry,
            ModelEffect::Spring => EffectKind::Spring,
            ModelEffect::PositionFriction { .. } => EffectKind::PositionFriction,
            ModelEffect::Delay { .. } => EffectKind::Delay,
        }
    }

    /// Its nonlinear parameters, as reported.
    pub fn nonlinear(&self) -> Vec<(Param, f64)> {
        match *self {
            ModelEffect::Stribeck { vs_mps } => vec![(Param::StribeckVelocity, vs_mps)],
            ModelEffect::Presliding { k_per_m } => vec![(Param::BristleK, k_per_m)],
            ModelEffect::Cogging { pitch_m } => vec![(Param::CoggingPitch, pitch_m), (Param::Pitch, pitch_m)],
            ModelEffect::Ripple { pitch_m } => vec![(Param::RipplePitch, pitch_m), (Param::Pitch, pitch_m)],
            ModelEffect::Payload { time_s } => vec![(Param::PayloadTime, time_s)],
            ModelEffect::Offset | ModelEffect::Asymmetry | ModelEffect::Spring => Vec::new(),
            ModelEffect::PositionFriction { start_m, end_m } => {
                vec![(Param::StretchStart, start_m), (Param::StretchEnd, end_m)]
            }
            ModelEffect::Delay { delay_s } => vec![(Param::Delay, delay_s)],
        }
    }

    /// Its nonlinear parameters under their search names (`pitch_m`, not
    /// `cogging_pitch_m`), for JSON.
    fn search_params(&self) -> Vec<(Param, f64)> {
        match *self {
            ModelEffect::Cogging { pitch_m } | ModelEffect::Ripple { pitch_m } => {
                vec![(Param::Pitch, pitch_m)]
            }
            _ => self.nonlinear(),
        }
    }
}

impl Serialize for ModelEffect {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        struct Nonlinear(Vec<(Param, f64)>);
        impl Serialize for Nonlinear {
            fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
                let mut m = s.serialize_map(Some(self.0.len()))?;
                for (k, v) in &self.0 {
                    m.serialize_entry(k, v)?;
                }
                m.end()
            }
        }
        let mut m = s.serialize_map(Some(2))?;
        m.serialize_entry("effect", &self.kind())?;
        m.serialize_entry("nonlinear", &Nonlinear(self.search_params()))?;
        m.end()
    }
}

/// The candidates named by `names` (CLI and page input), each checked against the
/// catalogue.
///
/// # Errors
/// An unknown name, or a kind that is not a candidate of the identification.
pub fn candidates_named(names: &[&str]) -> Result<Vec<EffectKind>> {
    let known = CANDIDATES.map(EffectKind::name);
    names
        .iter()
        .map(|n| match EffectKind::parse(n) {
            Ok(k) if k.is_candidate() => Ok(k),
            _ => Err(Error::unknown("effect", n, &known)),
        })
        .collect()
}

impl EffectKind {
    /// True for the kinds the identification searches for ([`CANDIDATES`]); the others
    /// are the base model's (viscous, Coulomb) or the simulator's only.
    pub const fn is_candidate(self) -> bool {
        match self {
            EffectKind::Stribeck
            | EffectKind::Presliding
            | EffectKind::Cogging
            | EffectKind::Ripple
            | EffectKind::Payload
            | EffectKind::Offset
            | EffectKind::Asymmetry
            | EffectKind::Spring
            | EffectKind::PositionFriction
            | EffectKind::Delay => true,
            // The base model's, the asymmetry candidate's viscous part, the full LuGre
            // model (its bristles are the presliding candidate), and forces that are not
            // a property of the stage.
            EffectKind::Viscous
            | EffectKind::Coulomb
            | EffectKind::Lugre
            | EffectKind::ViscousAsymmetry
            | EffectKind::Disturbance
            | EffectKind::Vibration => false,
        }
    }

    /// How many parameters the candidate fits (linear and nonlinear): the measure of
    /// its assumptions when two candidates explain the same residual.
    pub const fn parameter_count(self) -> usize {
        match self {
            EffectKind::Offset | EffectKind::Delay => 1,
            EffectKind::Cogging | EffectKind::Ripple | EffectKind::PositionFriction => 3,
            EffectKind::Stribeck
            | EffectKind::Presliding
            | EffectKind::Payload
            | EffectKind::Asymmetry
            | EffectKind::Spring => 2,
            EffectKind::Viscous | EffectKind::Coulomb | EffectKind::ViscousAsymmetry => 1,
            EffectKind::Lugre => 7,
            EffectKind::Disturbance | EffectKind::Vibration => 2,
        }
    }

    /// The parameters a candidate of this kind reports (its own, not the model's).
    pub const fn shown_params(self) -> &'static [Param] {
        match self {
            EffectKind::Stribeck => &[Param::Alpha1, Param::StribeckVelocity],
            EffectKind::Presliding => &[Param::Coulomb, Param::Sigma0, Param::Sigma1],
            EffectKind::Cogging => &[Param::CoggingAmplitude, Param::Pitch],
            EffectKind::Ripple => &[Param::RippleFraction, Param::Pitch],
            EffectKind::Payload => {
                &[Param::MassRatio, Param::PayloadTime, Param::PayloadEarliest, Param::PayloadLatest]
            }
            EffectKind::Offset => &[Param::Offset],
            EffectKind::Asymmetry => &[
                Param::DeltaCoulomb,
                Param::DeltaViscous,
                Param::CoulombPlus,
                Param::CoulombMinus,
                Param::ViscousPlus,
                Param::ViscousMinus,
            ],
            EffectKind::Spring => &[Param::Stiffness, Param::Rest, Param::SpringConstant],
            EffectKind::PositionFriction => &[Param::StretchStart, Param::StretchEnd, Param::StretchExtra],
            EffectKind::Delay => &[Param::Delay],
            EffectKind::Viscous => &[Param::Viscous],
            EffectKind::Coulomb => &[Param::Coulomb],
            EffectKind::Lugre
            | EffectKind::ViscousAsymmetry
            | EffectKind::Disturbance
            | EffectKind::Vibration => &[],
        }
    }

    /// How the effect shows in the force residual, in plain words (the diagnosis'
    /// explanation of a candidate).
    pub const fn signature(self) -> &'static str {
        match self {
            EffectKind::Stribeck => "Stribeck effect: friction rises above the Coulomb level as the velocity approaches zero (stiction); the residual sits at low speed on both sides of every reversal.",
            EffectKind::Presliding => "Presliding (LuGre bristles): before gross sliding the contact behaves like a stiff spring, so after every reversal the friction builds up over micrometres of travel instead of jumping.",
            EffectKind::Cogging => "Cogging: the iron core is attracted to the magnets, a force periodic in position with the magnet pitch that acts even at zero current.",
            EffectKind::Ripple => "Force ripple: the motor's force per volt varies periodically with position, so the residual is periodic in position and grows with the input.",
            EffectKind::Payload => "Payload change: the moving mass changed during the run, so after that time the inertial force no longer matches the model.",
            EffectKind::Offset => "Constant offset force: gravity on an inclined axis or the pull of a cable carrier, the same in both directions.",
            EffectKind::Asymmetry => "Direction-dependent friction: the Coulomb level and the viscous slope differ between +x and -x motion (Fc+, Fc-, B+, B-; a worn ball screw, a seal that drags one way). Its Coulomb part alone is the same force as an offset in sliding; its viscous part is not.",
            EffectKind::Spring => "Spring-like pull: a cable carrier, flexure or hanging cable pulls the carriage towards one position, a force smooth and nearly linear in x (stiffness and rest position).",
            EffectKind::PositionFriction => "Friction raised on one stretch of the guide (wear, contamination, a damaged way): the Coulomb level is higher there than on the rest of the travel.",
            EffectKind::Delay => "Input delay: the force lags the command (current-loop or communication delay), so the residual correlates with the rate of change of the input.",
            EffectKind::Viscous
            | EffectKind::Coulomb
            | EffectKind::Lugre
            | EffectKind::ViscousAsymmetry
            | EffectKind::Disturbance
            | EffectKind::Vibration => self.physics(),
        }
    }

    /// The experiment that tells this effect from `other` when both explain much the
    /// same residual; `None` for a pair without one.
    pub fn separating_experiment(self, other: EffectKind) -> Option<&'static str> {
        use EffectKind as K;
        let (a, b) = if self <= other { (self, other) } else { (other, self) };
        Some(match (a, b) {
            (K::Stribeck, K::Presliding) => "Run the presliding step test (Fig. 2: small input steps at rest): presliding gives displacements of about u/sigma0 before break-away; then a slow constant-velocity sweep traces the Stribeck curve.",
            (K::Cogging, K::Ripple) => "Move slowly at constant velocity with two different loads or accelerations: cogging stays the same (it acts at zero current), ripple scales with the input.",
            (K::Asymmetry, K::Offset) => "In sliding an offset and a direction-dependent Coulomb level are the same force (each adds one constant to the force in both directions), so no motion record tells them apart, and moves in +x and -x do not either. They differ at rest: an offset acts on a carriage that stands still, friction does not. Run the presliding step test at rest (`--experiment steps`): with an offset the staircase's displacement is centred on u = -offset, and at zero input the carriage drifts when the offset beats stiction; with asymmetric friction it is centred on u = 0. Only a viscous asymmetry (a slope that differs with direction) shows in motion: constant-speed moves at several speeds in each direction tell it from an offset.",
            (K::Spring, K::Cogging) | (K::Spring, K::Offset) => "Hold the carriage at several positions along the travel in closed loop and record the input needed to hold it: a spring's holding force changes linearly with position (its slope is the stiffness), cogging's repeats with the magnet pitch, an offset's is the same everywhere.",
            (K::Spring, K::PositionFriction) | (K::PositionFriction, K::Cogging) => "Move slowly at constant speed in both directions over the suspected stretch: friction raised there opposes the motion (the force flips sign with direction), a position force (cogging, spring) keeps its sign.",
            (K::Payload, K::Delay) => "Repeat the same move before and after the suspected time: a payload changes the force from then on, a delay acts the same throughout.",
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_candidates_are_the_kinds_that_say_so() {
        let listed: Vec<EffectKind> = EffectKind::ALL.iter().copied().filter(|k| k.is_candidate()).collect();
        let mut cands = CANDIDATES.to_vec();
        cands.sort();
        assert_eq!(listed, cands);
        for k in CANDIDATES {
            assert!(!k.shown_params().is_empty(), "{k}");
            assert!(k.parameter_count() >= 1, "{k}");
        }
    }

    #[test]
    fn separating_experiments_do_not_depend_on_the_order() {
        for a in CANDIDATES {
            for b in CANDIDATES {
                assert_eq!(a.separating_experiment(b), b.separating_experiment(a), "{a} {b}");
            }
        }
        assert!(EffectKind::Offset.separating_experiment(EffectKind::Asymmetry).is_some());
    }

    #[test]
    fn units_follow_the_force_unit() {
        assert_eq!(Param::Mass.unit("N"), "N s^2/m");
        assert_eq!(Param::Mass.unit("V"), "V s^2/m");
        assert_eq!(Param::Stiffness.unit("N"), "N/m");
        assert_eq!(Param::Pitch.unit("N"), "m");
        assert_eq!(Param::MassRatio.unit("N"), "");
        let e = ModelEffect::Cogging { pitch_m: 0.02 };
        let json = serde_json::to_string(&e).expect("serialises");
        assert_eq!(json, r#"{"effect":"cogging","nonlinear":{"pitch_m":0.02}}"#);
    }
}
