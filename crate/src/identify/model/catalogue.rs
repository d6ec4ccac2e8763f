//! The identification's catalogue: the effects of [`crate::effects`] that have a
//! candidate form, with the words of their parameters. Nothing here names an effect:
//! each candidate's signature, search, regressors, report and look-alikes live in its
//! own file, and the list of effects in `effects/mod.rs`.

use std::collections::BTreeMap;

pub use crate::effects::{Base, EffectKind, Param, Quantity, Violation};
use crate::error::{Error, Result};

/// A candidate effect in a model, with its nonlinear parameters fixed (found by
/// search); its linear ones are fitted by least squares. The same type as a rig's
/// effects: a fitted model is a list of effects with fitted values.
pub type ModelEffect = crate::effects::Effect;

/// Fitted parameters by [`Param`].
pub type Params = BTreeMap<Param, f64>;

/// The parameters of the base model (inertia, viscous, Coulomb).
pub const BASE_PARAMS: [Param; 3] =
    [Param::MASS, Param(&crate::effects::viscous::VISCOUS), Param(&crate::effects::coulomb::COULOMB)];

/// The base model's viscous coefficient.
pub const VISCOUS: Param = BASE_PARAMS[1];
/// The base model's Coulomb level.
pub const COULOMB: Param = BASE_PARAMS[2];

/// The identification's candidates, in the order they are reported and tie-broken.
pub fn candidates() -> Vec<EffectKind> {
    crate::effects::candidates()
}

/// The candidates named by `names` (CLI and page input), each checked against the
/// catalogue.
///
/// # Errors
/// An unknown name, or a kind that is not a candidate of the identification.
pub fn candidates_named(names: &[&str]) -> Result<Vec<EffectKind>> {
    let known: Vec<&str> = candidates().iter().map(|k| k.name()).collect();
    names
        .iter()
        .map(|n| match EffectKind::parse(n) {
            Ok(k) if k.is_candidate() => Ok(k),
            _ => Err(Error::unknown("effect", n, &known)),
        })
        .collect()
}

/// The template a search starts a candidate of `kind` from: its typical instance, with
/// the identification's sign shape where it has one.
pub fn template(kind: EffectKind) -> ModelEffect {
    kind.typical()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_candidates_are_the_kinds_that_say_so_and_rank_apart() {
        let cands = candidates();
        assert_eq!(cands.len(), EffectKind::ALL.iter().filter(|k| k.is_candidate()).count());
        let mut ranks: Vec<u8> = cands.iter().filter_map(|k| k.candidate().map(|c| c.rank)).collect();
        ranks.dedup();
        assert_eq!(ranks.len(), cands.len(), "two candidates share a rank");
        for k in cands {
            let c = k.candidate().expect("a candidate");
            assert!(c.parameter_count >= 1, "{k}");
            assert!(!c.signature.is_empty(), "{k}");
        }
    }

    #[test]
    fn separating_experiments_do_not_depend_on_the_order() {
        for a in candidates() {
            for b in candidates() {
                assert_eq!(a.separating_experiment(b), b.separating_experiment(a), "{a} {b}");
            }
        }
        assert!(EffectKind::Offset.separating_experiment(EffectKind::Asymmetry).is_some());
    }

    #[test]
    fn units_follow_the_force_unit() {
        assert_eq!(Param::MASS.unit("N"), "kg", "N s^2/m is a kilogram");
        assert_eq!(Param::MASS.unit("V"), "V s^2/m");
        assert_eq!(Param(&crate::effects::spring::STIFFNESS).unit("N"), "N/m");
        assert_eq!(Param(&crate::effects::cogging::PITCH).unit("N"), "m");
        assert_eq!(Param(&crate::effects::payload::RATIO).unit("N"), "");
    }
}

/// A candidate of `kind` with its searched values `values` (in the order of its
/// [`crate::effects::Identified::searched`]), as the search would give it.
pub fn candidate_at(kind: EffectKind, values: &[f64]) -> ModelEffect {
    template(kind).identified().with_searched(values)
}

/// A candidate's own parameters, in the order its file reports them (serialised as a
/// map in that order, so the page reads them as the CLI prints them).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Shown(pub Vec<(Param, f64)>);

impl Shown {
    /// The value of `p`, if shown.
    pub fn get(&self, p: &Param) -> Option<&f64> {
        self.0.iter().find(|(q, _)| q == p).map(|(_, v)| v)
    }

    /// The parameters and values, in order.
    pub fn iter(&self) -> impl Iterator<Item = (&Param, &f64)> {
        self.0.iter().map(|(p, v)| (p, v))
    }

    /// The parameters, in order.
    pub fn keys(&self) -> impl Iterator<Item = &Param> {
        self.0.iter().map(|(p, _)| p)
    }

    /// True when nothing is shown.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

impl std::ops::Index<&Param> for Shown {
    type Output = f64;
    fn index(&self, p: &Param) -> &f64 {
        const MISSING: f64 = f64::NAN;
        self.get(p).unwrap_or(&MISSING)
    }
}

impl serde::Serialize for Shown {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}
