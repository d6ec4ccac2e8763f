//! A fitted model as a plant: the base (inertia, viscous, Coulomb) and every model
//! effect with its fitted values become effects of a [`Rig`], so the model's motion is
//! simulated by the real plant and its integrator (the model page's motion windows,
//! [`crate::identify::views::analyse::simulate_windows`]). Each effect is its own instance with the fit's
//! coefficients ([`crate::effects::EffectLaw::with_theta`]), and the plant is given
//! those coefficients as they are ([`crate::sim::plant::Plant::with_thetas`]), so it exerts
//! exactly the fitted `phi . theta`.

use crate::effects::coulomb::IDENTIFICATION_SIGN;
use crate::effects::Role;
use crate::effects::{Coulomb, Effect, EffectKind, Viscous};
use crate::error::{Error, Result};
use crate::identify::model::catalogue::{ModelEffect, Params};
use crate::identify::model::design::replaced;
use crate::sim::plant::Rig;

/// A fitted model ready to simulate: the rig, and the coefficients of each of its
/// effects as fitted.
#[derive(Debug, Clone, PartialEq)]
pub struct FittedRig {
    /// The stage as fitted.
    pub rig: Rig,
    /// Each effect's linear coefficients, in the order of `rig.effects`.
    pub thetas: Vec<Vec<f64>>,
    /// The bristle stiffness per metre of a presliding effect, `sigma0 / Fc` [1/m]:
    /// a bristle state `zeta` (normalised, in [-1, 1]) is a deflection `zeta / k`.
    pub bristle_k_per_m: Option<f64>,
}

impl FittedRig {
    /// A rig as it is: each effect's coefficients from its own fields (what
    /// [`Plant::new`](crate::sim::plant::Plant::new) takes), the truth a fitted model is
    /// judged against.
    pub fn exact(rig: Rig) -> FittedRig {
        let thetas = rig.effects.iter().map(|e| e.theta_vec(rig.mass_v_s2_per_m)).collect();
        let bristle_k_per_m = None;
        FittedRig { rig, thetas, bristle_k_per_m }
    }
}

/// Sub-steps per sample period `dt_s` that keep the plant's explicit velocity update
/// stable against the rig's stiffest term (each effect's
/// [`crate::effects::EffectLaw::stiffness`] with the coefficients `thetas` the plant is
/// given: the slope of a smoothed sign, viscous and bristle damping, the stiffness of
/// bristles and of a spring) and the lightest mass an inertia effect leaves.
pub fn stable_substeps(rig: &Rig, thetas: &[Vec<f64>], dt_s: f64) -> usize {
    let m0 = rig.mass_v_s2_per_m;
    let (mut slope, mut stiffness, mut m) = (0.0, 0.0, m0);
    for (e, theta) in rig.effects.iter().zip(thetas) {
        let (s, k) = e.stiffness(theta);
        slope += s;
        stiffness += k;
        if e.kind().role() == Role::Inertia {
            m = m.min(m0 + theta.iter().sum::<f64>());
        }
    }
    let by_damping = dt_s * slope / (0.3 * m);
    let by_spring = dt_s * (stiffness / m).sqrt() / 0.3;
    (by_damping.max(by_spring).ceil() as usize).clamp(1, 256)
}

/// The fitted model (`effects` with the fit's `params` and each effect's coefficients
/// `thetas`, as [`crate::identify::FitReport`] holds them), as a rig with travel `travel_m` (no
/// saturation, an ideal current loop: the fit knows neither).
///
/// # Errors
/// A parameter the fit should have given is missing, or the fitted values cannot be
/// simulated (a mass that is not positive, a friction level below zero).
pub fn to_rig(
    effects: &[ModelEffect],
    params: &Params,
    thetas: &[Vec<f64>],
    travel_m: [f64; 2],
) -> Result<FittedRig> {
    let get = |p: crate::identify::model::catalogue::Param| {
        params
            .get(&p)
            .copied()
            .ok_or_else(|| Error::invalid(format!("model.{}", p.key()), "missing from the fit"))
    };
    let mass = get(crate::effects::Param::MASS)?;
    let b = get(crate::identify::model::catalogue::VISCOUS)?;
    let mut out = vec![Effect::Viscous(Viscous { b_v_s_per_m: b })];
    let mut rig_thetas = vec![vec![b]];
    if !replaced(effects, EffectKind::Coulomb) {
        let fc = get(crate::identify::model::catalogue::COULOMB)?;
        out.push(Effect::Coulomb(Coulomb { af_v: fc, shape: IDENTIFICATION_SIGN }));
        rig_thetas.push(vec![fc]);
    }
    if thetas.len() != effects.len() {
        return Err(Error::invalid("model", "the fit holds no coefficients for its effects"));
    }
    let mut bristle_k_per_m = None;
    for (e, theta) in effects.iter().zip(thetas) {
        if let Effect::Presliding(p) = e {
            bristle_k_per_m = Some(p.k_per_m());
        }
        out.push(e.with_theta(theta, mass));
        rig_thetas.push(theta.clone());
    }
    let rig = Rig { mass_v_s2_per_m: mass, effects: out, saturation_v: None, current_lag_s: None, travel_m };
    rig.validate()
        .map_err(|e| Error::invalid("model", format!("the fitted values cannot be simulated: {e}")))?;
    Ok(FittedRig { rig, thetas: rig_thetas, bristle_k_per_m })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::effects::presliding::{bristle_path, columns_raw};
    use crate::effects::{EffectState, ForceInput, Role};
    use crate::identify::data::signals::{prepare, Signals};
    use crate::identify::model::catalogue::candidate_at;
    use crate::identify::model::design::{effect_columns_raw, fit};
    use crate::sim::plant::Plant;

    /// A stage-like record: a sweep with reversals, an input that holds inertia,
    /// friction and position forces.
    fn signals() -> Signals {
        let dt = 2e-4;
        let n = 12_000;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let x: Vec<f64> =
            t.iter().map(|t| 0.03 * (std::f64::consts::TAU * (0.5 + 0.4 * t) * t).sin()).collect();
        let d = |y: &[f64], k: usize| (y[(k + 1).min(n - 1)] - y[k.saturating_sub(1)]) / (2.0 * dt);
        let v: Vec<f64> = (0..n).map(|k| d(&x, k)).collect();
        let a: Vec<f64> = (0..n).map(|k| d(&v, k)).collect();
        let u: Vec<f64> = (0..n)
            .map(|k| {
                0.2 * a[k]
                    + 0.25 * v[k]
                    + 0.1 * (v[k] / 1e-4).tanh()
                    + 0.03 * (300.0 * x[k]).sin()
                    + 0.02 * (t[k] * 7.0).sin()
                    + 0.3 * x[k]
            })
            .collect();
        prepare(&t, &u, &x, 50.0).expect("prepares")
    }

    /// The model's force on the input side, `m a + f`, from the regressors before the
    /// identification filter (coefficients of the fit).
    fn regressed(s: &Signals, model: &[ModelEffect], p: &Params) -> Vec<f64> {
        let c = |q: crate::effects::Param| p[&q];
        let mut f: Vec<f64> = (0..s.len())
            .map(|k| {
                c(crate::effects::Param::MASS) * s.a_mps2[k]
                    + c(crate::identify::model::catalogue::VISCOUS) * s.v_mps[k]
            })
            .collect();
        if !replaced(model, EffectKind::Coulomb) {
            (0..s.len()).for_each(|k| f[k] += c(crate::identify::model::catalogue::COULOMB) * s.sign[k]);
        }
        for e in model {
            let (mut names, mut cols) = (Vec::new(), Vec::new());
            effect_columns_raw(s, e, &mut names, &mut cols);
            for (n, col) in names.iter().zip(&cols) {
                for k in 0..s.len() {
                    f[k] += c(*n) * col[k];
                }
            }
        }
        f
    }

    /// The plant's force on the input side at each sample's state: each effect's step
    /// with the fitted coefficients (friction and the other forces as laws, an inertia
    /// law times the acceleration), plus the stage's inertia.
    fn plant_force(s: &Signals, r: &FittedRig) -> Vec<f64> {
        let zeta = r.bristle_k_per_m.map(|k| (bristle_path(&s.x_m, k), k));
        let h = 1e-9;
        let plant = Plant::with_thetas(r.rig.clone(), r.thetas.clone(), 0.0, 2e-4).expect("a plant");
        (0..s.len())
            .map(|k| {
                let inp = ForceInput {
                    t_s: s.t_s[k],
                    x_m: s.x_m[k],
                    v_mps: s.v_mps[k],
                    u_v: s.u_raw_v[k],
                    h_s: h,
                    inv_h: 1.0 / h,
                };
                let m = plant.rig().mass_v_s2_per_m;
                let mut f = m * s.a_mps2[k];
                for (e, theta) in plant.rig().effects.iter().zip(&r.thetas) {
                    let mut st = e.initial_state(2e-4);
                    if let (EffectState::Bristle { z_m, .. }, Some((z, kp))) = (&mut st, &zeta) {
                        *z_m = z[k] / kp;
                    }
                    let law = e.step(&mut st, &inp, theta);
                    f += match e.kind().role() {
                        // The columns of an inertia effect take the measured position's
                        // acceleration (filtered afterwards, as the input is).
                        Role::Inertia => law * s.a_raw_mps2[k],
                        Role::Input => 0.0,
                        Role::Friction | Role::Force => law,
                    };
                }
                f
            })
            .collect()
    }

    fn check(model: &[ModelEffect]) {
        let s = signals();
        let report = fit(&s, model, 2).expect("fits");
        let r = to_rig(model, &report.params, &report.thetas, [-1.0, 1.0]).expect("simulable");
        let want = regressed(&s, model, &report.params);
        let got = plant_force(&s, &r);
        let scale = (want.iter().map(|v| v * v).sum::<f64>() / want.len() as f64).sqrt();
        let worst = want.iter().zip(&got).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(worst <= 2e-6 * scale, "{model:?}: worst {worst:e} of {scale:e}\n{:#?}", report.params);
        let _ = columns_raw;
    }

    /// The known property: the rig a fitted model converts to exerts, at every state of
    /// the data, the force the fit's regressors give; for every candidate's plant form.
    #[test]
    fn the_rig_of_a_fit_exerts_the_fitted_force() {
        check(&[]);
        check(&[
            candidate_at(EffectKind::Stribeck, &[3e-3]),
            candidate_at(EffectKind::Cogging, &[0.011]),
            candidate_at(EffectKind::Ripple, &[0.013]),
            candidate_at(EffectKind::Offset, &[]),
            candidate_at(EffectKind::Payload, &[1.1]),
        ]);
        check(&[
            candidate_at(EffectKind::Asymmetry, &[]),
            candidate_at(EffectKind::PositionFriction, &[-0.01, 0.005]),
        ]);
        check(&[candidate_at(EffectKind::Spring, &[])]);
        check(&[candidate_at(EffectKind::Presliding, &[3e4]), candidate_at(EffectKind::Delay, &[1e-3])]);
        for k in crate::identify::model::catalogue::candidates() {
            let e = k.typical();
            let values: Vec<f64> = e.identified().searched().iter().map(|(_, v)| *v).collect();
            check(&[candidate_at(k, &values)]);
        }
    }
}
