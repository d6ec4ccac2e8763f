//! The force effects of the stage, one file each.
//!
//! Each file holds one effect, once: its parameters (a serde struct, units in the field
//! names), its force law as `phi(state) . theta` with its nonlinear fields
//! ([`EffectLaw`]), its words, its editable fields with their units and ranges, and,
//! for the effects the identification searches for, its signature in the residual, how
//! its nonlinear parameters are searched, what it reports and the experiments that tell
//! it from its look-alikes ([`Candidate`], [`Identified`]). The
//! simulator evaluates the law at every sub-step; the identification takes its `phi`
//! over a record as regressor columns. The list below is the only other place an
//! effect is named: the [`Effect`] enum (serde-tagged by the name), [`EffectKind`], the
//! rig schema, the identification's catalogue, the CLI's help and the page's labels are
//! all generated from it.
//!
//! Sign convention: the law is written on the input side of `m x'' = u - f + D`, as
//! `u = m a + sum of phi . theta`: friction's law is the friction force, and a force
//! `F` along +x on the carriage (cogging, an offset) has the law `-F`.
//!
//! # Adding an effect
//!
//! Write `effects/<name>.rs` with a struct implementing [`EffectLaw`] and
//! [`Identified`], then add its line to the list below. A missing piece (a law, its
//! words, its report) does not compile; `effects::tests` then checks the new effect
//! like every other: its typical instance validates and round-trips through serde, its
//! fields have defaults inside their ranges, its simulator step is its `phi . theta`,
//! its regressor columns are its `phi` over a record, and a fit recovers its `theta`.

mod law;
pub mod periodic;

pub use law::{
    bounded, dim, field, law_value, phi_columns, quantity, value_of, Base, Candidate, Dimension, EffectLaw,
    EffectState, Field, ForceInput, Identified, Param, Quantity, Record, Role, Sample, Search, Span, Spec,
    TimeWindow, Violation, MASS, MAX_THETA, NEAR_TRAVEL,
};
pub use periodic::Harmonic;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// Declares the effects: for each, its name (as configs, the CLI and JSON spell it), its
/// variant, and the file and type that implement it. Generates [`Effect`],
/// [`EffectKind`] and the dispatch of every law method.
macro_rules! effects {
    ($( $(#[$doc:meta])* $name:literal => $variant:ident($module:ident :: $ty:ident), )*) => {
        $( pub mod $module; )*

        /// A physical effect acting on the carriage, with its parameters. Serialised as
        /// `{"type": name, ...fields}`.
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        #[serde(tag = "type")]
        pub enum Effect {
            $( $(#[$doc])* #[serde(rename = $name)] $variant($module::$ty), )*
        }

        /// The kind of a force effect: the one closed set the simulator, the rig schema and
        /// the identification share. Serialised as its name.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
        pub enum EffectKind {
            $( $(#[$doc])* #[serde(rename = $name)] $variant, )*
        }

        /// Names of the effects, as used in configs and on the command line, in the
        /// order of the list.
        pub const EFFECT_NAMES: &[&str] = &[$( $name, )*];

        impl EffectKind {
            /// Every kind, in the order of the list (the rig panel's order).
            pub const ALL: &'static [EffectKind] = &[$( EffectKind::$variant, )*];

            /// The kind's name, as configs, the CLI and JSON spell it (`"position-friction"`).
            pub const fn name(self) -> &'static str {
                match self { $( EffectKind::$variant => $name, )* }
            }

            /// What the effect is: words, role, fields, candidate form.
            pub const fn spec(self) -> &'static Spec {
                match self { $( EffectKind::$variant => &<$module::$ty as EffectLaw>::SPEC, )* }
            }

            /// A typical instance, as the page and `--set` insert it.
            pub fn typical(self) -> Effect {
                match self { $( EffectKind::$variant => Effect::$variant(<$module::$ty as EffectLaw>::typical()), )* }
            }
        }

        impl Effect {
            /// The effect's kind.
            pub const fn kind(&self) -> EffectKind {
                match self { $( Effect::$variant(_) => EffectKind::$variant, )* }
            }

            /// Checks every parameter.
            ///
            /// # Errors
            /// When a parameter is not finite or out of its range; the error names
            /// `field.<parameter>`.
            pub fn validate(&self, field: &str) -> Result<()> {
                match self { $( Effect::$variant(e) => e.validate(field), )* }
            }

            /// Number of linear coefficients of the law.
            pub fn theta_len(&self) -> usize {
                match self { $( Effect::$variant(e) => e.theta_len(), )* }
            }

            /// The law's linear coefficients, given the stage's mass [V s^2/m].
            pub fn theta(&self, mass: f64, theta: &mut [f64]) {
                match self { $( Effect::$variant(e) => e.theta(mass, theta), )* }
            }

            /// The law's regressors at one instant.
            pub fn phi(&self, s: &Sample, phi: &mut [f64]) {
                match self { $( Effect::$variant(e) => e.phi(s, phi), )* }
            }

            /// The instance with the linear coefficients `theta` (a fit's).
            pub fn with_theta(&self, theta: &[f64], mass: f64) -> Effect {
                match self { $( Effect::$variant(e) => Effect::$variant(e.with_theta(theta, mass)), )* }
            }

            /// The state a simulation starts with.
            pub fn initial_state(&self, sample_period_s: f64) -> EffectState {
                match self { $( Effect::$variant(e) => e.initial_state(sample_period_s), )* }
            }

            /// Once per control sample, before its sub-steps.
            #[inline]
            pub fn begin_sample(&self, state: &mut EffectState, u_cmd_v: f64) {
                match self { $( Effect::$variant(e) => e.begin_sample(state, u_cmd_v), )* }
            }

            /// The input-side force over one sub-step \[V\] (the extra mass of an inertia
            /// effect), advancing the state.
            #[inline]
            pub fn step(&self, state: &mut EffectState, inp: &ForceInput, theta: &[f64]) -> f64 {
                match self { $( Effect::$variant(e) => e.step(state, inp, theta), )* }
            }

            /// The input this effect puts on the motor in place of the command.
            #[inline]
            pub fn input(&self, state: &EffectState, u_cmd_v: f64) -> Option<f64> {
                match self { $( Effect::$variant(e) => e.input(state, u_cmd_v), )* }
            }

            /// The steepest the force gets with velocity [V s/m] and position [V/m].
            pub fn stiffness(&self, theta: &[f64]) -> (f64, f64) {
                match self { $( Effect::$variant(e) => e.stiffness(theta), )* }
            }

            /// `phi` at every sample of a record, as the law stands ([`phi_columns`]): what
            /// the identification's regressor columns must equal.
            pub fn law_columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
                match self { $( Effect::$variant(e) => phi_columns(e, r, cols), )* }
            }

            /// The identification's side of the effect (see [`Identified`]).
            pub fn identified(&self) -> &dyn Identified {
                match self { $( Effect::$variant(e) => e, )* }
            }
        }
    };
}

effects! {
    /// LuGre dynamic friction (bristle state `z`): Coulomb, Stribeck and viscous friction
    /// with presliding, in one model.
    "lugre" => Lugre(lugre::LuGre),
    /// Stribeck excess over Coulomb, `alpha1 exp(-|v/vs|) Sf(v)`.
    "stribeck" => Stribeck(stribeck::Stribeck),
    /// LuGre bristles on a Coulomb level: presliding without Stribeck or viscous part.
    "presliding" => Presliding(presliding::Presliding),
    /// Coulomb friction `Af Sf(v)`.
    "coulomb" => Coulomb(coulomb::Coulomb),
    /// Viscous friction `B v`.
    "viscous" => Viscous(viscous::Viscous),
    /// Direction-dependent friction: Coulomb and viscous levels differ by direction.
    "asymmetry" => Asymmetry(asymmetry::Asymmetry),
    /// Direction-dependent viscous friction alone.
    "viscous-asymmetry" => ViscousAsymmetry(viscous_asymmetry::ViscousAsymmetry),
    /// A spring-like pull along the travel, `k (x - x_rest)`.
    "spring" => Spring(spring::Spring),
    /// Friction raised on one stretch of the guide.
    "position-friction" => PositionFriction(position_friction::PositionFriction),
    /// Cogging: a force periodic in position, independent of the input.
    "cogging" => Cogging(cogging::Cogging),
    /// Force ripple: the force gain varies periodically with position.
    "ripple" => Ripple(ripple::Ripple),
    /// A constant force along +x.
    "offset" => Offset(offset::Offset),
    /// A payload added at a time: the moving mass changes.
    "payload" => Payload(payload::Payload),
    /// An external disturbance force: step, sine, band-limited noise.
    "disturbance" => Disturbance(disturbance::Disturbance),
    /// Carriage vibration from amplifier current noise.
    "vibration" => Vibration(vibration::Vibration),
    /// An input delay (communication, current loop): the force lags the command.
    "delay" => Delay(delay::Delay),
    /// Force droop: the iron core saturates, the force per volt falls at high input.
    "droop" => Droop(droop::Droop),
}

pub use asymmetry::Asymmetry;
pub use cogging::Cogging;
pub use coulomb::Coulomb;
pub use delay::Delay;
pub use disturbance::{Disturbance, NoiseSource};
pub use lugre::{BristleDamping, LuGre, LuGreInverse, StribeckForm};
pub use offset::Offset;
pub use payload::Payload;
pub use position_friction::PositionFriction;
pub use presliding::Presliding;
pub use ripple::Ripple;
pub use spring::Spring;
pub use stribeck::Stribeck;
pub use vibration::Vibration;
pub use viscous::Viscous;
pub use viscous_asymmetry::ViscousAsymmetry;

impl EffectKind {
    /// The kind of the given name.
    ///
    /// # Errors
    /// An unknown name (the message lists the known ones and the nearest).
    pub fn parse(name: &str) -> Result<EffectKind> {
        EffectKind::ALL
            .iter()
            .copied()
            .find(|k| k.name() == name)
            .ok_or_else(|| Error::unknown("effect", name, EFFECT_NAMES))
    }

    /// Its name on the page (`"Cogging"`).
    pub const fn title(self) -> &'static str {
        self.spec().title
    }

    /// Plain-language description of the physics, for the rig panel and the diagnosis.
    pub const fn physics(self) -> &'static str {
        self.spec().physics
    }

    /// Which part of the plant equation it belongs to.
    pub const fn role(self) -> Role {
        self.spec().role
    }

    /// Its candidate form, when the identification searches for it.
    pub const fn candidate(self) -> Option<&'static Candidate> {
        self.spec().candidate.as_ref()
    }

    /// True for the kinds the identification searches for.
    pub const fn is_candidate(self) -> bool {
        self.spec().candidate.is_some()
    }

    /// How the effect shows in the force residual, in plain words (its physics for an
    /// effect that is not a candidate).
    pub const fn signature(self) -> &'static str {
        match self.candidate() {
            Some(c) => c.signature,
            None => self.physics(),
        }
    }

    /// The experiment that tells this effect from `other` when both explain much the
    /// same residual, from either effect's file; `None` for a pair without one.
    pub fn separating_experiment(self, other: EffectKind) -> Option<&'static str> {
        let find = |a: EffectKind, b: EffectKind| {
            a.candidate().and_then(|c| c.lookalikes.iter().find(|(k, _)| *k == b).map(|(_, t)| *t))
        };
        find(self, other).or_else(|| find(other, self))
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

/// The identification's candidates, in the order they are reported and tie-broken.
pub fn candidates() -> Vec<EffectKind> {
    let mut c: Vec<EffectKind> = EffectKind::ALL.iter().copied().filter(|k| k.is_candidate()).collect();
    c.sort_by_key(|k| k.candidate().map_or(u8::MAX, |c| c.rank));
    c
}

impl Effect {
    /// The effect's name (the serde tag), for example `"lugre"`.
    pub const fn name(&self) -> &'static str {
        self.kind().name()
    }

    /// A typical instance of the named effect, as the page and `--set` insert it.
    ///
    /// # Errors
    /// When `name` is not an effect's.
    pub fn typical(name: &str) -> Result<Effect> {
        Ok(EffectKind::parse(name)?.typical())
    }

    /// True for friction effects (they make up `f` in `m x'' = u - f + D`).
    pub fn is_friction(&self) -> bool {
        self.kind().role() == Role::Friction
    }

    /// Plain-language description of the physics, for the page and the diagnosis.
    pub const fn explanation(&self) -> &'static str {
        self.kind().physics()
    }

    /// The law's linear coefficients as a vector.
    pub fn theta_vec(&self, mass: f64) -> Vec<f64> {
        let mut t = vec![0.0; self.theta_len()];
        self.theta(mass, &mut t);
        t
    }

    /// Extra moving mass at time `t` [V/(m/s^2)], given the stage's own mass (non-zero for
    /// an inertia effect such as a payload).
    pub fn extra_mass(&self, t_s: f64, base_mass: f64) -> f64 {
        if self.kind().role() != Role::Inertia {
            return 0.0;
        }
        let theta = self.theta_vec(base_mass);
        let mut phi = vec![0.0; theta.len()];
        self.phi(&Sample { t_s, ..Sample::default() }, &mut phi);
        phi.iter().zip(&theta).map(|(p, t)| p * t).sum()
    }

    /// Force on the carriage \[V\] (positive along +x) over one sub-step, advancing the
    /// effect's state: the law's input-side force with its sign turned. Disturbance
    /// noise is the value its state holds (`noise_v` adds to it, for a state made
    /// outside a simulation). An inertia or input effect exerts no force.
    pub fn force_v(&self, state: &mut EffectState, inp: &ForceInput, noise_v: f64) -> f64 {
        match self.kind().role() {
            Role::Inertia | Role::Input => 0.0,
            Role::Friction | Role::Force => {
                let theta = self.theta_vec(0.0);
                -self.step(state, inp, &theta) + noise_v
            }
        }
    }
}

#[cfg(test)]
mod tests;
