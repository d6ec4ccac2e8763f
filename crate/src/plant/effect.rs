//! Force effects: each physical effect of the stage is one value of [`Effect`].
//!
//! Sign convention: [`Effect::force_v`] returns the force the effect exerts ON the
//! carriage, positive along +x, in volts (force divided by the motor force gain). The
//! plant integrates `m x'' = u + sum of effect forces`; friction effects return `-f`,
//! so that `m x'' = u - f + D` as in the paper.

use serde::{Deserialize, Serialize};

use super::disturbance::Disturbance;
use super::lugre::{LuGre, LuGreInverse, StribeckForm};
use crate::error::{check_finite, check_non_negative, check_positive, Error, Result};
use crate::math::{sin, SignShape};

/// One harmonic of a position-periodic force: `amplitude sin(2 pi k x / pitch + phase)`
/// for the k-th entry (k = 1, 2, ...).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Harmonic {
    /// Amplitude: \[V\] for cogging, a fraction of `u` for ripple.
    pub amplitude: f64,
    /// Phase \[rad\].
    #[serde(default)]
    pub phase_rad: f64,
}

/// A physical effect acting on the carriage.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
pub enum Effect {
    /// Viscous friction `f = B v`.
    Viscous {
        /// Viscous coefficient `B` [V/(m/s)].
        b_v_s_per_m: f64,
    },
    /// Coulomb friction `f = Af Sf(v)` with a smooth sign shape (eq. 5).
    Coulomb {
        /// Coulomb level `Af` \[V\].
        af_v: f64,
        /// Smooth approximation of sign(v).
        shape: SignShape,
    },
    /// Stribeck static map: the stiction excess over Coulomb,
    /// `f = alpha1 exp(-|v/vs|) Sf(v)`. Add it to `coulomb` and `viscous` for the
    /// full static curve `g(v) sgn(v) + B v`.
    Stribeck {
        /// Stiction excess `alpha1` \[V\].
        alpha1_v: f64,
        /// Stribeck velocity `vs` [m/s].
        vs_mps: f64,
        /// Smooth approximation of sign(v).
        shape: SignShape,
    },
    /// LuGre dynamic friction (bristle state `z`); replaces coulomb + stribeck + viscous.
    Lugre(LuGre),
    /// Direction-dependent Coulomb friction: `f = delta |Sf(v)|`, so the friction level
    /// is `Af + delta` moving in +x and `Af - delta` moving in -x.
    Asymmetry {
        /// Half the difference of the two directions' Coulomb levels \[V\].
        delta_v: f64,
        /// Smooth approximation of sign(v).
        shape: SignShape,
    },
    /// Direction-dependent viscous friction: `f = delta_b |v|`, so the viscous slope is
    /// `B + delta_b` moving in +x and `B - delta_b` in -x (a worn ball screw, a seal
    /// that drags one way). With [`Effect::Asymmetry`] it gives the four levels
    /// `Fc+, Fc-, B+, B-`.
    ViscousAsymmetry {
        /// Half the difference of the two directions' viscous slopes [V/(m/s)].
        delta_b_v_s_per_m: f64,
    },
    /// A spring-like pull along the travel: a cable carrier, a flexure, a hanging
    /// cable. `F = -k (x - x_rest)`, smooth in x.
    Spring {
        /// Stiffness `k` [V/m].
        stiffness_v_per_m: f64,
        /// Position where the pull vanishes \[m\] (it may lie outside the travel).
        rest_m: f64,
    },
    /// Friction raised on one stretch of the guide (wear, contamination): an extra
    /// Coulomb level `f = extra Sf(v)` while `start_m <= x <= end_m`.
    PositionFriction {
        /// Start of the stretch \[m\].
        start_m: f64,
        /// End of the stretch \[m\].
        end_m: f64,
        /// Extra Coulomb level on the stretch \[V\].
        extra_v: f64,
        /// Smooth approximation of sign(v).
        shape: SignShape,
    },
    /// Cogging: magnetic attraction of the iron core to the magnets, periodic in position
    /// and independent of the input: `F = sum_k A_k sin(2 pi k x / pitch + phi_k)` \[V\].
    Cogging {
        /// Magnet pitch \[m\].
        pitch_m: f64,
        /// Harmonics, k = 1, 2, ... (amplitudes in V).
        harmonics: Vec<Harmonic>,
    },
    /// Force ripple: the force gain varies with position,
    /// `F = u sum_k r_k sin(2 pi k x / pitch + phi_k)` (amplitudes `r_k` are fractions).
    Ripple {
        /// Magnet pitch \[m\].
        pitch_m: f64,
        /// Harmonics, k = 1, 2, ... (amplitudes as fractions of u).
        harmonics: Vec<Harmonic>,
    },
    /// A constant force along +x: gravity on an inclined axis, a cable carrier \[V\].
    Offset {
        /// The force \[V\].
        offset_v: f64,
    },
    /// An external disturbance force.
    Disturbance(Disturbance),
    /// A payload added at `time_s`: the moving mass becomes `mass_ratio` times the
    /// stage's mass from then on.
    Payload {
        /// When the payload is added \[s\].
        time_s: f64,
        /// New mass over old mass (2 doubles it).
        mass_ratio: f64,
    },
    /// Carriage vibration with the amplifier on: a sinusoidal force from current noise,
    /// `F = amplitude sin(2 pi f t)`. At rest the LuGre bristles carry it as a damped
    /// spring, so the carriage moves by `amplitude / |sigma0 - m w^2 + j sigma1(0) w|`
    /// (`w = 2 pi f`): `amplitude / sigma0` only well below `sigma0 / sigma1(0)`
    /// (0.95 Hz on the paper's rig, whose bristle damping is heavy). The typical 0.15 V
    /// at 20 Hz gives the paper's "about 1 um at zero input" on the paper's rig.
    Vibration {
        /// Force amplitude \[V\].
        amplitude_v: f64,
        /// Frequency \[Hz\].
        freq_hz: f64,
    },
}

/// Names of the effects the simulator holds, as used in configs and on the command
/// line (the [`EffectKind`]s for which [`EffectKind::simulated`] is true).
pub const EFFECT_NAMES: &[&str] = &[
    "viscous",
    "coulomb",
    "stribeck",
    "lugre",
    "asymmetry",
    "viscous-asymmetry",
    "spring",
    "position-friction",
    "cogging",
    "ripple",
    "offset",
    "disturbance",
    "payload",
    "vibration",
];

/// The kind of a force effect: the one closed set the simulator ([`Effect`]) and the
/// identification (`crate::identify`, whose catalogue is the kinds with a candidate
/// search) share. Serialised in kebab-case, the names configs, the CLI and JSON use.
///
/// Every property of a kind is an exhaustive `match` on it: its name and physics
/// here, its regressors, search, bounds, signature and separating experiments in
/// `crate::identify::catalogue`, its plant form in `crate::identify::rig`. Adding a
/// kind is one edit the compiler then asks for everywhere.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EffectKind {
    /// Viscous friction.
    Viscous,
    /// Coulomb friction.
    Coulomb,
    /// Stribeck excess over Coulomb.
    Stribeck,
    /// LuGre dynamic friction (the simulator's full model).
    Lugre,
    /// LuGre bristles on top of a Coulomb level: the identification's presliding
    /// candidate (simulated as a [`Effect::Lugre`] without Stribeck or viscous part).
    Presliding,
    /// Direction-dependent friction (Coulomb part; with the identification also the
    /// viscous part).
    Asymmetry,
    /// Direction-dependent viscous friction.
    ViscousAsymmetry,
    /// A spring-like pull along the travel.
    Spring,
    /// Friction raised on one stretch of the guide.
    PositionFriction,
    /// Cogging, periodic in position.
    Cogging,
    /// Force ripple, periodic in position and proportional to the input.
    Ripple,
    /// A constant force.
    Offset,
    /// An external disturbance.
    Disturbance,
    /// A payload change.
    Payload,
    /// Carriage vibration from current noise.
    Vibration,
    /// An input delay (the identification's; the simulator's drive has a current lag
    /// instead, and a fitted delay shifts the input the plant is given).
    Delay,
}

impl EffectKind {
    /// Every kind, in declaration order.
    pub const ALL: [EffectKind; 16] = [
        EffectKind::Viscous,
        EffectKind::Coulomb,
        EffectKind::Stribeck,
        EffectKind::Lugre,
        EffectKind::Presliding,
        EffectKind::Asymmetry,
        EffectKind::ViscousAsymmetry,
        EffectKind::Spring,
        EffectKind::PositionFriction,
        EffectKind::Cogging,
        EffectKind::Ripple,
        EffectKind::Offset,
        EffectKind::Disturbance,
        EffectKind::Payload,
        EffectKind::Vibration,
        EffectKind::Delay,
    ];

    /// The kind's name, as configs, the CLI and JSON spell it (`"position-friction"`).
    pub const fn name(self) -> &'static str {
        match self {
            EffectKind::Viscous => "viscous",
            EffectKind::Coulomb => "coulomb",
            EffectKind::Stribeck => "stribeck",
            EffectKind::Lugre => "lugre",
            EffectKind::Presliding => "presliding",
            EffectKind::Asymmetry => "asymmetry",
            EffectKind::ViscousAsymmetry => "viscous-asymmetry",
            EffectKind::Spring => "spring",
            EffectKind::PositionFriction => "position-friction",
            EffectKind::Cogging => "cogging",
            EffectKind::Ripple => "ripple",
            EffectKind::Offset => "offset",
            EffectKind::Disturbance => "disturbance",
            EffectKind::Payload => "payload",
            EffectKind::Vibration => "vibration",
            EffectKind::Delay => "delay",
        }
    }

    /// Position in [`EffectKind::ALL`] (a `match`, so a new kind must be placed).
    pub const fn index(self) -> usize {
        match self {
            EffectKind::Viscous => 0,
            EffectKind::Coulomb => 1,
            EffectKind::Stribeck => 2,
            EffectKind::Lugre => 3,
            EffectKind::Presliding => 4,
            EffectKind::Asymmetry => 5,
            EffectKind::ViscousAsymmetry => 6,
            EffectKind::Spring => 7,
            EffectKind::PositionFriction => 8,
            EffectKind::Cogging => 9,
            EffectKind::Ripple => 10,
            EffectKind::Offset => 11,
            EffectKind::Disturbance => 12,
            EffectKind::Payload => 13,
            EffectKind::Vibration => 14,
            EffectKind::Delay => 15,
        }
    }

    /// True when the simulator holds an [`Effect`] of this kind (its name is in
    /// [`EFFECT_NAMES`]); `presliding` and `delay` are identification forms only.
    pub const fn simulated(self) -> bool {
        !matches!(self, EffectKind::Presliding | EffectKind::Delay)
    }

    /// The kind of the given name.
    ///
    /// # Errors
    /// An unknown name (the message lists the known ones).
    pub fn parse(name: &str) -> Result<EffectKind> {
        EffectKind::ALL
            .iter()
            .copied()
            .find(|k| k.name() == name)
            .ok_or_else(|| Error::unknown("effect", name, &EffectKind::ALL.map(EffectKind::name)))
    }

    /// Plain-language description of the physics, for the rig panel and the diagnosis.
    pub const fn physics(self) -> &'static str {
        match self {
            EffectKind::Viscous => "Viscous friction: a force proportional to velocity (lubricant shear, eddy currents).",
            EffectKind::Coulomb => "Coulomb friction: a constant force opposing the direction of motion.",
            EffectKind::Stribeck => "Stribeck effect: friction is higher near zero velocity (stiction) and falls to the Coulomb level within a few mm/s.",
            EffectKind::Lugre => "LuGre dynamic friction: the contact behaves like elastic bristles, so before sliding the stage moves a few micrometres like a spring (presliding), and friction lags velocity changes. It holds Coulomb, Stribeck and viscous friction in one model.",
            EffectKind::Presliding => "Presliding (LuGre bristles): before gross sliding the contact behaves like a stiff spring, so after every reversal the friction builds up over micrometres of travel instead of jumping.",
            EffectKind::Asymmetry => "Direction-dependent friction: the Coulomb level differs between +x and -x motion (preload, cable carrier, seal orientation).",
            EffectKind::ViscousAsymmetry => "Direction-dependent viscous friction: the viscous slope differs between +x and -x motion (a worn ball screw, a seal that drags one way).",
            EffectKind::Spring => "Spring-like pull: a cable carrier, flexure or hanging cable pulls the carriage towards one position, a force smooth and nearly linear in x.",
            EffectKind::PositionFriction => "Friction raised on one stretch of the guide (wear, contamination): the Coulomb level is higher there than elsewhere.",
            EffectKind::Cogging => "Cogging: the iron core is attracted to the permanent magnets, a force periodic in position with the magnet pitch, present even with zero current.",
            EffectKind::Ripple => "Force ripple: the motor's force per volt varies periodically with position, so the error is proportional to the input and periodic in position.",
            EffectKind::Offset => "Constant offset force: gravity on an inclined axis or the pull of a cable carrier.",
            EffectKind::Disturbance => "External disturbance force: steps, vibration, or noise from the environment.",
            EffectKind::Payload => "Payload change: the moving mass changes at a given time, so the inertial force m a no longer matches the model.",
            EffectKind::Vibration => "Carriage vibration: with the amplifier on, current noise shakes the carriage by about a micrometre even at zero input.",
            EffectKind::Delay => "Input delay: the force lags the command (current-loop or communication delay).",
        }
    }

    /// A typical instance, as the page and `--set` insert it; `None` for the kinds the
    /// simulator does not hold ([`EffectKind::simulated`]).
    pub fn typical(self) -> Option<Effect> {
        let shape = SignShape::default();
        Some(match self {
            EffectKind::Viscous => Effect::Viscous { b_v_s_per_m: 0.166 },
            EffectKind::Coulomb => Effect::Coulomb { af_v: 0.15, shape },
            EffectKind::Stribeck => Effect::Stribeck { alpha1_v: 0.0861, vs_mps: 0.0022, shape },
            EffectKind::Lugre => Effect::Lugre(LuGre::paper()),
            EffectKind::Asymmetry => Effect::Asymmetry { delta_v: 0.02, shape },
            EffectKind::ViscousAsymmetry => Effect::ViscousAsymmetry { delta_b_v_s_per_m: 0.04 },
            EffectKind::Spring => Effect::Spring { stiffness_v_per_m: 1.0, rest_m: -0.2 },
            EffectKind::PositionFriction => {
                Effect::PositionFriction { start_m: 0.0, end_m: 0.04, extra_v: 0.05, shape }
            }
            EffectKind::Cogging => Effect::Cogging {
                pitch_m: 0.024,
                harmonics: vec![Harmonic { amplitude: 0.08, phase_rad: 0.0 }],
            },
            EffectKind::Ripple => Effect::Ripple {
                pitch_m: 0.024,
                harmonics: vec![Harmonic { amplitude: 0.03, phase_rad: 0.0 }],
            },
            EffectKind::Offset => Effect::Offset { offset_v: 0.05 },
            EffectKind::Disturbance => Effect::Disturbance(Disturbance::default()),
            EffectKind::Payload => Effect::Payload { time_s: 1.0, mass_ratio: 1.3 },
            EffectKind::Vibration => Effect::Vibration { amplitude_v: 0.15, freq_hz: 20.0 },
            EffectKind::Presliding | EffectKind::Delay => return None,
        })
    }
}

impl std::fmt::Display for EffectKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.name())
    }
}

impl std::str::FromStr for EffectKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        EffectKind::parse(s)
    }
}

/// Internal state of an effect during a simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EffectState {
    /// The effect has no state.
    None,
    /// LuGre bristle deflection `z` \[m\].
    Bristle {
        /// Deflection \[m\].
        z_m: f64,
        /// Reciprocals of the model's parameters.
        inverse: LuGreInverse,
    },
}

/// What an effect sees of the plant during one sub-step.
#[derive(Debug, Clone, Copy)]
pub struct ForceInput {
    /// Time \[s\].
    pub t_s: f64,
    /// Position \[m\].
    pub x_m: f64,
    /// Velocity [m/s].
    pub v_mps: f64,
    /// Motor input actually applied (after saturation and current loop) \[V\].
    pub u_v: f64,
    /// Sub-step length \[s\].
    pub h_s: f64,
    /// `1/h_s` [1/s].
    pub inv_h: f64,
}

fn periodic(harmonics: &[Harmonic], pitch_m: f64, x_m: f64) -> f64 {
    let base = std::f64::consts::TAU * x_m / pitch_m;
    harmonics.iter().enumerate().map(|(k, h)| h.amplitude * sin(base * (k + 1) as f64 + h.phase_rad)).sum()
}

impl Effect {
    /// The effect's kind.
    pub const fn kind(&self) -> EffectKind {
        match self {
            Effect::Viscous { .. } => EffectKind::Viscous,
            Effect::Coulomb { .. } => EffectKind::Coulomb,
            Effect::Stribeck { .. } => EffectKind::Stribeck,
            Effect::Lugre(_) => EffectKind::Lugre,
            Effect::Asymmetry { .. } => EffectKind::Asymmetry,
            Effect::ViscousAsymmetry { .. } => EffectKind::ViscousAsymmetry,
            Effect::Spring { .. } => EffectKind::Spring,
            Effect::PositionFriction { .. } => EffectKind::PositionFriction,
            Effect::Cogging { .. } => EffectKind::Cogging,
            Effect::Ripple { .. } => EffectKind::Ripple,
            Effect::Offset { .. } => EffectKind::Offset,
            Effect::Disturbance(_) => EffectKind::Disturbance,
            Effect::Payload { .. } => EffectKind::Payload,
            Effect::Vibration { .. } => EffectKind::Vibration,
        }
    }

    /// The effect's name (the serde tag), for example `"lugre"`.
    pub const fn name(&self) -> &'static str {
        self.kind().name()
    }

    /// A typical instance of the named effect, as the page and `--set` insert it.
    ///
    /// # Errors
    /// When `name` is not one of [`EFFECT_NAMES`].
    pub fn typical(name: &str) -> Result<Effect> {
        EffectKind::parse(name)
            .ok()
            .and_then(EffectKind::typical)
            .ok_or_else(|| Error::unknown("effect", name, EFFECT_NAMES))
    }

    /// True for friction effects (they make up `f` in `m x'' = u - f + D`).
    pub fn is_friction(&self) -> bool {
        matches!(
            self,
            Effect::Viscous { .. }
                | Effect::Coulomb { .. }
                | Effect::Stribeck { .. }
                | Effect::Lugre(_)
                | Effect::Asymmetry { .. }
                | Effect::ViscousAsymmetry { .. }
                | Effect::PositionFriction { .. }
        )
    }

    /// Plain-language description of the physics, for the page and the diagnosis.
    pub const fn explanation(&self) -> &'static str {
        self.kind().physics()
    }

    /// Checks every parameter.
    ///
    /// # Errors
    /// When a parameter is not finite or out of its range; the error names
    /// `field.<parameter>`.
    pub fn validate(&self, field: &str) -> Result<()> {
        let f = |p: &str| format!("{field}.{p}");
        match self {
            Effect::Viscous { b_v_s_per_m } => {
                check_non_negative(&f("b_v_s_per_m"), *b_v_s_per_m)?;
            }
            Effect::Coulomb { af_v, shape } => {
                check_non_negative(&f("af_v"), *af_v)?;
                shape.validate(&f("shape"))?;
            }
            Effect::Stribeck { alpha1_v, vs_mps, shape } => {
                check_non_negative(&f("alpha1_v"), *alpha1_v)?;
                check_positive(&f("vs_mps"), *vs_mps)?;
                shape.validate(&f("shape"))?;
            }
            Effect::Lugre(l) => l.validate(field)?,
            Effect::Asymmetry { delta_v, shape } => {
                check_finite(&f("delta_v"), *delta_v)?;
                shape.validate(&f("shape"))?;
            }
            Effect::ViscousAsymmetry { delta_b_v_s_per_m } => {
                check_finite(&f("delta_b_v_s_per_m"), *delta_b_v_s_per_m)?;
            }
            Effect::Spring { stiffness_v_per_m, rest_m } => {
                check_finite(&f("stiffness_v_per_m"), *stiffness_v_per_m)?;
                check_finite(&f("rest_m"), *rest_m)?;
            }
            Effect::PositionFriction { start_m, end_m, extra_v, shape } => {
                check_finite(&f("start_m"), *start_m)?;
                check_finite(&f("end_m"), *end_m)?;
                if end_m <= start_m {
                    return Err(Error::invalid(
                        f("end_m"),
                        format!("must be above start_m ({start_m} m), got {end_m} m"),
                    ));
                }
                check_finite(&f("extra_v"), *extra_v)?;
                shape.validate(&f("shape"))?;
            }
            Effect::Cogging { pitch_m, harmonics } | Effect::Ripple { pitch_m, harmonics } => {
                check_positive(&f("pitch_m"), *pitch_m)?;
                for (k, h) in harmonics.iter().enumerate() {
                    check_finite(&f(&format!("harmonics.{k}.amplitude")), h.amplitude)?;
                    check_finite(&f(&format!("harmonics.{k}.phase_rad")), h.phase_rad)?;
                }
            }
            Effect::Offset { offset_v } => {
                check_finite(&f("offset_v"), *offset_v)?;
            }
            Effect::Disturbance(d) => d.validate(field)?,
            Effect::Payload { time_s, mass_ratio } => {
                check_non_negative(&f("time_s"), *time_s)?;
                check_positive(&f("mass_ratio"), *mass_ratio)?;
            }
            Effect::Vibration { amplitude_v, freq_hz } => {
                check_finite(&f("amplitude_v"), *amplitude_v)?;
                check_positive(&f("freq_hz"), *freq_hz)?;
            }
        }
        Ok(())
    }

    /// The state this effect starts a simulation with.
    pub fn initial_state(&self) -> EffectState {
        match self {
            Effect::Lugre(l) => EffectState::Bristle { z_m: 0.0, inverse: l.inverse() },
            _ => EffectState::None,
        }
    }

    /// Extra moving mass at time `t` [V/(m/s^2)], given the stage's own mass.
    #[inline]
    pub fn extra_mass(&self, t_s: f64, base_mass: f64) -> f64 {
        match *self {
            Effect::Payload { time_s, mass_ratio } if t_s >= time_s => (mass_ratio - 1.0) * base_mass,
            _ => 0.0,
        }
    }

    /// Force on the carriage \[V\] over one sub-step, advancing the effect's state.
    /// Disturbances with their own sample clock use `noise_v`, the value their
    /// generator holds for this control sample.
    #[inline]
    pub fn force_v(&self, state: &mut EffectState, inp: &ForceInput, noise_v: f64) -> f64 {
        let v = inp.v_mps;
        match self {
            Effect::Viscous { b_v_s_per_m } => -b_v_s_per_m * v,
            Effect::Coulomb { af_v, shape } => -af_v * shape.eval(v),
            Effect::Stribeck { alpha1_v, vs_mps, shape } => {
                -alpha1_v * StribeckForm::Exponential.decay(v, *vs_mps) * shape.eval(v)
            }
            Effect::Lugre(l) => {
                let EffectState::Bristle { z_m, inverse } = state else {
                    return 0.0;
                };
                let (z1, f) = l.substep(*z_m, v, inp.h_s, inp.inv_h, inverse);
                *z_m = z1;
                -f
            }
            Effect::Asymmetry { delta_v, shape } => -delta_v * shape.eval(v).abs(),
            Effect::ViscousAsymmetry { delta_b_v_s_per_m } => -delta_b_v_s_per_m * v.abs(),
            Effect::Spring { stiffness_v_per_m, rest_m } => -stiffness_v_per_m * (inp.x_m - rest_m),
            Effect::PositionFriction { start_m, end_m, extra_v, shape } => {
                if (*start_m..=*end_m).contains(&inp.x_m) {
                    -extra_v * shape.eval(v)
                } else {
                    0.0
                }
            }
            Effect::Cogging { pitch_m, harmonics } => periodic(harmonics, *pitch_m, inp.x_m),
            Effect::Ripple { pitch_m, harmonics } => inp.u_v * periodic(harmonics, *pitch_m, inp.x_m),
            Effect::Offset { offset_v } => *offset_v,
            Effect::Disturbance(d) => d.deterministic_v(inp.t_s) + noise_v,
            Effect::Payload { .. } => 0.0,
            Effect::Vibration { amplitude_v, freq_hz } => {
                amplitude_v * sin(std::f64::consts::TAU * freq_hz * inp.t_s)
            }
        }
    }
}

#[cfg(test)]
mod kind_tests {
    use super::*;

    #[test]
    fn every_kind_is_listed_once_in_its_place() {
        for (i, k) in EffectKind::ALL.iter().enumerate() {
            assert_eq!(k.index(), i, "{k}");
            assert_eq!(EffectKind::parse(k.name()).ok(), Some(*k));
            let json = serde_json::to_string(k).expect("serialises");
            assert_eq!(json, format!("\"{}\"", k.name()));
        }
    }

    #[test]
    fn the_simulated_kinds_are_the_effect_names_and_round_trip() {
        let simulated: Vec<&str> =
            EffectKind::ALL.iter().filter(|k| k.simulated()).map(|k| k.name()).collect();
        assert_eq!(simulated, EFFECT_NAMES);
        for k in EffectKind::ALL {
            match k.typical() {
                Some(e) => assert_eq!(e.kind(), k),
                None => assert!(!k.simulated(), "{k}"),
            }
        }
    }
}
