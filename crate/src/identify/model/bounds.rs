//! Physical bounds of the fitted parameters.
//!
//! A least-squares fit knows no physics: on a residual that is noise, or that belongs
//! to another effect, a Stribeck excess comes out negative (friction *lower* near zero
//! speed, the opposite of Stribeck), a bristle damping negative, a mass ratio negative.
//! Such a value is evidence against the effect, never a verdict. Two kinds of bound,
//! both declared in the effect's own file:
//!
//! - **Sign bounds on linear coefficients** ([`crate::effects::Quantity::lower_bound`]):
//!   the fit is projected onto them (an active set: a coefficient whose unconstrained
//!   value is below its bound is held at the bound and the rest refitted), and the
//!   unconstrained value is kept for the note.
//! - **Bounds on derived parameters** (each effect's
//!   [`crate::effects::Identified::report`]): a mass ratio, the friction level in each
//!   direction, the fraction of a force ripple. These are checked and reported.
//!
//! The nonlinear parameters are searched inside their admissible ranges (each effect's
//! [`crate::effects::Search`]): Stribeck velocity 0.2 to 50 mm/s, bristle stiffness per
//! metre 1e2 to 3e6, delay 0 to 20 ms, pitch between what the filter passes and a third
//! of the travel, payload time inside the record's inner 90 %.

pub use crate::effects::Violation;

#[cfg(test)]
mod tests {
    use crate::effects::{presliding, stribeck, Base, Effect, Identified, Param, TimeWindow};
    use crate::identify::model::catalogue::COULOMB;

    struct NoWindow;
    impl TimeWindow for NoWindow {
        fn interval(&self, t_s: f64) -> (f64, f64) {
            (t_s, t_s)
        }
    }

    #[test]
    fn a_negative_mass_ratio_and_a_friction_level_below_zero_are_flagged() {
        let base = Base { mass: 0.2, viscous: 0.1, coulomb: 0.1 };
        let payload = Effect::typical("payload").expect("known");
        let (_, bad) = payload.identified().report(&[-0.28], &base, &NoWindow);
        assert_eq!(bad.iter().map(|v| v.param.key()).collect::<Vec<_>>(), ["mass_ratio"]);
        let asym = Effect::typical("asymmetry").expect("known");
        let (_, bad) = asym.identified().report(&[0.15, 0.0], &base, &NoWindow);
        assert_eq!(bad.iter().map(|v| v.param.key()).collect::<Vec<_>>(), ["coulomb_asymmetry"]);
        let (_, bad) = payload.identified().report(&[0.12], &base, &NoWindow);
        assert!(bad.is_empty());
        let (_, bad) = asym.identified().report(&[-0.05, 0.0], &base, &NoWindow);
        assert!(bad.is_empty());
    }

    #[test]
    fn the_stribeck_excess_and_the_bristle_damping_are_bounded_below_by_zero() {
        assert_eq!(Param(&stribeck::EXCESS).lower_bound().map(|b| b.0), Some(0.0));
        assert_eq!(Param(&presliding::SIGMA1).lower_bound().map(|b| b.0), Some(0.0));
        assert!(Param(&crate::effects::offset::OFFSET).lower_bound().is_none());
        assert_eq!(COULOMB.lower_bound().map(|b| b.0), Some(0.0));
        let _ = Identified::coefficients(&crate::effects::Offset { offset_v: 0.0 });
    }
}
