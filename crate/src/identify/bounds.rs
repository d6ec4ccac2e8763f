//! Physical bounds of the fitted parameters.
//!
//! A least-squares fit knows no physics: on a residual that is noise, or that belongs
//! to another effect, a Stribeck excess comes out negative (friction *lower* near zero
//! speed, the opposite of Stribeck), a bristle damping negative, a mass ratio negative.
//! Such a value is evidence against the effect, never a verdict. Two kinds of bound:
//!
//! - **Sign bounds on linear coefficients** ([`lower_bound`]): the fit is projected onto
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

use std::collections::BTreeMap;
use std::fmt;

use serde::Serialize;

/// A fitted parameter outside its physical range.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Violation {
    /// The parameter (units in the name).
    pub param: String,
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
        write!(f, "{} = {:.4} is outside {} ({})", self.param, self.value, self.range, self.meaning)?;
        if self.projected {
            write!(f, "; held at the bound")?;
        }
        Ok(())
    }
}

/// The lower bound a linear coefficient is projected onto, with what a value below it
/// would mean; `None` for a coefficient of free sign.
pub fn lower_bound(param: &str) -> Option<(f64, &'static str)> {
    Some(match param {
        "viscous_v_s_per_m" => (0.0, "a viscous friction that pushes the carriage along"),
        "coulomb_v" => (0.0, "a Coulomb friction that pushes the carriage along"),
        "alpha1_v" => (0.0, "friction lower near zero speed than in sliding: the opposite of Stribeck"),
        "sigma1_v_s_per_m" => (0.0, "a bristle damping that feeds energy in"),
        "stiffness_v_per_m" => (0.0, "a spring that pushes the carriage away from its rest position"),
        _ => return None,
    })
}

/// The derived parameters of a fit that lie outside their physical ranges (the sign
/// bounds of [`lower_bound`] are projected by the fit and reported there).
pub fn check(params: &BTreeMap<String, f64>) -> Vec<Violation> {
    let mut out = Vec::new();
    let get = |k: &str| params.get(k).copied();
    let mut bad = |param: &str, value: f64, range: &'static str, meaning: &'static str| {
        out.push(Violation { param: param.to_string(), value, range, meaning, projected: false });
    };
    if let Some(m) = get("mass_v_s2_per_m") {
        if m.is_nan() || m <= 0.0 {
            bad("mass_v_s2_per_m", m, "> 0", "a moving mass that is not positive");
        }
    }
    if let Some(r) = get("mass_ratio") {
        if r.is_nan() || r <= 0.0 {
            bad("mass_ratio", r, "> 0", "the moving mass after the change would not be positive");
        }
    }
    if let Some(fr) = get("fraction") {
        if fr.is_nan() || fr >= 1.0 {
            bad("fraction", fr, "< 1", "a force ripple that reverses the motor's force");
        }
    }
    if let (Some(fc), Some(d)) = (get("coulomb_v"), get("delta_v")) {
        if d.abs() > fc.max(0.0) {
            bad(
                "delta_v",
                d,
                "|delta_v| <= coulomb_v",
                "a Coulomb friction level below zero in one direction",
            );
        }
    }
    if let (Some(b), Some(db)) = (get("viscous_v_s_per_m"), get("delta_b_v_s_per_m")) {
        if db.abs() > b.max(0.0) {
            bad(
                "delta_b_v_s_per_m",
                db,
                "|delta_b| <= viscous",
                "a viscous friction below zero in one direction",
            );
        }
    }
    if let (Some(fc), Some(e)) = (get("coulomb_v"), get("extra_v")) {
        if fc + e < 0.0 {
            bad("extra_v", e, "extra_v >= -coulomb_v", "a Coulomb friction level below zero on the stretch");
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_negative_mass_ratio_and_a_friction_level_below_zero_are_flagged() {
        let mut p = BTreeMap::new();
        p.insert("mass_v_s2_per_m".to_string(), 0.2);
        p.insert("mass_ratio".to_string(), -0.4);
        p.insert("coulomb_v".to_string(), 0.1);
        p.insert("delta_v".to_string(), 0.15);
        let v = check(&p);
        let names: Vec<&str> = v.iter().map(|v| v.param.as_str()).collect();
        assert_eq!(names, ["mass_ratio", "delta_v"]);
        p.insert("mass_ratio".to_string(), 1.6);
        p.insert("delta_v".to_string(), -0.05);
        assert!(check(&p).is_empty());
    }

    #[test]
    fn the_stribeck_excess_and_the_bristle_damping_are_bounded_below_by_zero() {
        assert_eq!(lower_bound("alpha1_v").map(|b| b.0), Some(0.0));
        assert_eq!(lower_bound("sigma1_v_s_per_m").map(|b| b.0), Some(0.0));
        assert!(lower_bound("offset_v").is_none());
    }
}
