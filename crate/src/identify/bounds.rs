//! Physical bounds of the fitted parameters.
//!
//! A least-squares fit knows no physics: on a residual that is noise, or that belongs
//! to another effect, a Stribeck excess comes out negative (friction *lower* near zero
//! speed, the opposite of Stribeck), a bristle damping negative, a mass ratio negative.
//! Such a value is evidence against the effect, never a verdict. Two kinds of bound:
//!
//! - **Sign bounds on linear coefficients** ([`Param::lower_bound`]): the fit is projected onto
//!   them (an active set: a coefficient whose unconstrained value is below its bound is
//!   held at the bound and the rest refitted), and the unconstrained value is kept for
//!   the note.
//! - **Bounds on derived parameters** ([`check`]): a mass ratio, the friction level in
//!   each direction, the fraction of a force ripple. These are checked and reported.
//!
//! The nonlinear parameters are searched inside their admissible ranges (see
//! [`super::search`]): Stribeck velocity 0.2 to 50 mm/s, bristle stiffness per metre
//! 1e2 to 3e6, delay 0 to 20 ms, pitch between what the filter passes and a third of
//! the travel, payload time inside the record's inner 90 %.

use std::fmt;

use serde::Serialize;

use super::catalogue::{Param, Params};

/// A fitted parameter outside its physical range.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Violation {
    /// The parameter (units in the name).
    pub param: Param,
    /// Its unconstrained best-fit value.
    pub value: f64,
    /// The admissible range, in words (`>= 0`).
    pub range: &'static str,
    /// What the value would mean physically.
    pub meaning: &'static str,
    /// Whether the fit was projected onto the bound (the parameter then holds the
    /// bound's value in the fit's parameters).
    pub projected: bool,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {:.4} is outside {} ({})", self.param.label(), self.value, self.range, self.meaning)?;
        if self.projected {
            write!(f, "; held at the bound")?;
        }
        Ok(())
    }
}

/// The derived parameters of a fit that lie outside their physical ranges (the sign
/// bounds of [`Param::lower_bound`] are projected by the fit and reported there).
pub fn check(params: &Params) -> Vec<Violation> {
    let mut out = Vec::new();
    let get = |k: Param| params.get(&k).copied();
    let mut bad = |param: Param, value: f64, range: &'static str, meaning: &'static str| {
        out.push(Violation { param, value, range, meaning, projected: false });
    };
    if let Some(m) = get(Param::Mass) {
        if m.is_nan() || m <= 0.0 {
            bad(Param::Mass, m, "> 0", "a moving mass that is not positive");
        }
    }
    if let Some(r) = get(Param::MassRatio) {
        if r.is_nan() || r <= 0.0 {
            bad(Param::MassRatio, r, "> 0", "the moving mass after the change would not be positive");
        }
    }
    if let Some(fr) = get(Param::RippleFraction) {
        if fr.is_nan() || fr >= 1.0 {
            bad(Param::RippleFraction, fr, "< 1", "a force ripple that reverses the motor's force");
        }
    }
    if let (Some(fc), Some(d)) = (get(Param::Coulomb), get(Param::DeltaCoulomb)) {
        if d.abs() > fc.max(0.0) {
            bad(
                Param::DeltaCoulomb,
                d,
                "|delta_v| <= coulomb_v",
                "a Coulomb friction level below zero in one direction",
            );
        }
    }
    if let (Some(b), Some(db)) = (get(Param::Viscous), get(Param::DeltaViscous)) {
        if db.abs() > b.max(0.0) {
            bad(
                Param::DeltaViscous,
                db,
                "|delta_b| <= viscous",
                "a viscous friction below zero in one direction",
            );
        }
    }
    if let (Some(fc), Some(e)) = (get(Param::Coulomb), get(Param::StretchExtra)) {
        if fc + e < 0.0 {
            bad(
                Param::StretchExtra,
                e,
                "extra_v >= -coulomb_v",
                "a Coulomb friction level below zero on the stretch",
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_negative_mass_ratio_and_a_friction_level_below_zero_are_flagged() {
        let mut p = Params::new();
        p.insert(Param::Mass, 0.2);
        p.insert(Param::MassRatio, -0.4);
        p.insert(Param::Coulomb, 0.1);
        p.insert(Param::DeltaCoulomb, 0.15);
        let v = check(&p);
        let names: Vec<Param> = v.iter().map(|v| v.param).collect();
        assert_eq!(names, [Param::MassRatio, Param::DeltaCoulomb]);
        p.insert(Param::MassRatio, 1.6);
        p.insert(Param::DeltaCoulomb, -0.05);
        assert!(check(&p).is_empty());
    }

    #[test]
    fn the_stribeck_excess_and_the_bristle_damping_are_bounded_below_by_zero() {
        assert_eq!(Param::Alpha1.lower_bound().map(|b| b.0), Some(0.0));
        assert_eq!(Param::Sigma1.lower_bound().map(|b| b.0), Some(0.0));
        assert!(Param::Offset.lower_bound().is_none());
    }
}
