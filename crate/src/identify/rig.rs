//! A fitted model as a plant: the base (inertia, viscous, Coulomb) and every
//! [`ModelEffect`] with its fitted values become [`crate::plant::Effect`]s of a
//! [`Rig`], so the model's motion is simulated by the real plant and its integrator
//! (the model page's motion windows, [`super::views::simulate_windows`]).
//!
//! Sign convention: the identification regresses the input on the forces,
//! `u = m a + f_model`, so a force `f_model` on the input side is a force `-f_model` on
//! the carriage. Friction effects of the plant already subtract (`m x'' = u - f`), the
//! other forces (offset, spring, cogging, ripple) change sign here.

use super::catalogue::{ModelEffect, Param, Params};
use super::model::{PRESLIDING_DAMPING_VD_MPS, SIGN_EPS_MPS};
use crate::error::{Error, Result};
use crate::math::SignShape;
use crate::plant::{BristleDamping, Effect, Harmonic, LuGre, Rig, StribeckForm};

/// A fitted model ready to simulate: the rig, and the input delay the drive adds
/// beyond the zero-order hold (not a force: the plant is given the delayed input).
#[derive(Debug, Clone, PartialEq)]
pub struct FittedRig {
    /// The stage as fitted.
    pub rig: Rig,
    /// Input delay \[s\] (0 without a `delay` effect).
    pub input_delay_s: f64,
    /// The bristle stiffness per metre of a presliding effect, `sigma0 / Fc` [1/m]:
    /// a bristle state `zeta` (normalised, in [-1, 1]) is a deflection `zeta / k`.
    pub bristle_k_per_m: Option<f64>,
}

/// The sign shape the identification's columns use.
pub const IDENTIFICATION_SIGN: SignShape = SignShape::Tanh { eps_mps: SIGN_EPS_MPS };

/// A sine/cosine pair `a sin w + b cos w` on the input side as a harmonic of the force
/// on the carriage, `-(a sin w + b cos w) = A sin(w + phi)`.
fn harmonic(a: f64, b: f64) -> Harmonic {
    Harmonic { amplitude: a.hypot(b), phase_rad: (-b).atan2(-a) }
}

/// The fitted model (`effects` with the fit's `params`) as a rig with travel
/// `travel_m` (no saturation, an ideal current loop: the fit knows neither).
///
/// # Errors
/// A parameter the fit should have given is missing, or the fitted values cannot be
/// simulated (a mass that is not positive, a friction level below zero).
pub fn to_rig(effects: &[ModelEffect], params: &Params, travel_m: [f64; 2]) -> Result<FittedRig> {
    let get = |p: Param| {
        params
            .get(&p)
            .copied()
            .ok_or_else(|| Error::invalid(format!("model.{}", p.key()), "missing from the fit"))
    };
    let mass = get(Param::Mass)?;
    let fc = get(Param::Coulomb)?;
    let shape = IDENTIFICATION_SIGN;
    let mut out = vec![Effect::Viscous { b_v_s_per_m: get(Param::Viscous)? }];
    let mut input_delay_s = 0.0;
    let mut bristle_k_per_m = None;
    let mut coulomb = Some(Effect::Coulomb { af_v: fc, shape });
    for e in effects {
        match *e {
            ModelEffect::Presliding { k_per_m } => {
                // The bristles carry the Coulomb level: a LuGre model without Stribeck
                // or viscous part (those are effects of their own). Held at zero
                // Coulomb, there are no bristles to simulate.
                coulomb = None;
                bristle_k_per_m = Some(k_per_m);
                if fc > 0.0 {
                    out.push(Effect::Lugre(LuGre {
                        alpha0_v: fc,
                        alpha1_v: 0.0,
                        vs_mps: PRESLIDING_DAMPING_VD_MPS,
                        stribeck: StribeckForm::Exponential,
                        sigma0_v_per_m: k_per_m * fc,
                        sigma1_v_s_per_m: get(Param::Sigma1)?,
                        damping: BristleDamping::VelocityDependent { vd_mps: PRESLIDING_DAMPING_VD_MPS },
                        alpha2_v_s_per_m: 0.0,
                    }));
                }
            }
            ModelEffect::Stribeck { vs_mps } => {
                out.push(Effect::Stribeck { alpha1_v: get(Param::Alpha1)?, vs_mps, shape });
            }
            ModelEffect::Cogging { pitch_m } => out.push(Effect::Cogging {
                pitch_m,
                harmonics: vec![harmonic(get(Param::CoggingSin)?, get(Param::CoggingCos)?)],
            }),
            ModelEffect::Ripple { pitch_m } => out.push(Effect::Ripple {
                pitch_m,
                harmonics: vec![harmonic(get(Param::RippleSin)?, get(Param::RippleCos)?)],
            }),
            ModelEffect::Payload { time_s } => {
                out.push(Effect::Payload { time_s, mass_ratio: get(Param::MassRatio)? });
            }
            ModelEffect::Offset => out.push(Effect::Offset { offset_v: -get(Param::Offset)? }),
            ModelEffect::Asymmetry => {
                out.push(Effect::Asymmetry { delta_v: get(Param::DeltaCoulomb)?, shape });
                out.push(Effect::ViscousAsymmetry { delta_b_v_s_per_m: get(Param::DeltaViscous)? });
            }
            ModelEffect::Spring => {
                // u = ... + k x + c: a pull -k x and a constant -c on the carriage (the
                // same as -k (x - x_rest) with x_rest = -c/k, and defined at k = 0).
                out.push(Effect::Spring { stiffness_v_per_m: get(Param::Stiffness)?, rest_m: 0.0 });
                out.push(Effect::Offset { offset_v: -get(Param::SpringConstant)? });
            }
            ModelEffect::PositionFriction { start_m, end_m } => out.push(Effect::PositionFriction {
                start_m,
                end_m,
                extra_v: get(Param::StretchExtra)?,
                shape,
            }),
            ModelEffect::Delay { delay_s } => input_delay_s = delay_s,
        }
    }
    if let Some(c) = coulomb {
        out.insert(1, c);
    }
    let rig = Rig { mass_v_s2_per_m: mass, effects: out, saturation_v: None, current_lag_s: None, travel_m };
    rig.validate()
        .map_err(|e| Error::invalid("model", format!("the fitted values cannot be simulated: {e}")))?;
    Ok(FittedRig { rig, input_delay_s, bristle_k_per_m })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identify::model::{bristle_path, effect_columns_raw, fit, presliding_columns_raw};
    use crate::identify::signals::{prepare, Signals};
    use crate::plant::{EffectState, ForceInput};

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
        let c = |q: Param| p[&q];
        let mut f: Vec<f64> =
            (0..s.len()).map(|k| c(Param::Mass) * s.a_mps2[k] + c(Param::Viscous) * s.v_mps[k]).collect();
        let bristles = model.iter().find_map(|e| match e {
            ModelEffect::Presliding { k_per_m } => Some(presliding_columns_raw(s, *k_per_m)),
            _ => None,
        });
        match &bristles {
            Some([zeta, rate]) => {
                for k in 0..s.len() {
                    f[k] += c(Param::Coulomb) * zeta[k] + c(Param::Sigma1) * rate[k];
                }
            }
            None => (0..s.len()).for_each(|k| f[k] += c(Param::Coulomb) * s.sign[k]),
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

    /// The plant's force on the input side at each sample's state: the forces of the
    /// rig's effects (their sum on the carriage, with the sign turned) plus inertia.
    fn plant_force(s: &Signals, r: &FittedRig) -> Vec<f64> {
        let zeta = r.bristle_k_per_m.map(|k| (bristle_path(&s.x_m, k), k));
        let h = 1e-9;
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
                let m = r.rig.mass_v_s2_per_m;
                let mut f = m * s.a_mps2[k];
                for e in &r.rig.effects {
                    let mut st = e.initial_state();
                    if let (EffectState::Bristle { z_m, .. }, Some((z, kp))) = (&mut st, &zeta) {
                        *z_m = z[k] / kp;
                    }
                    f -= e.force_v(&mut st, &inp, 0.0);
                    f += e.extra_mass(s.t_s[k], m) * s.a_mps2[k];
                }
                f
            })
            .collect()
    }

    fn check(model: &[ModelEffect]) {
        let s = signals();
        let report = fit(&s, model, 2).expect("fits");
        let r = to_rig(model, &report.params, [-1.0, 1.0]).expect("simulable");
        let want = regressed(&s, model, &report.params);
        let got = plant_force(&s, &r);
        let scale = (want.iter().map(|v| v * v).sum::<f64>() / want.len() as f64).sqrt();
        let worst = want.iter().zip(&got).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(worst <= 1e-6 * scale, "{model:?}: worst {worst:e} of {scale:e}\n{:#?}", report.params);
    }

    /// The known property: the rig a fitted model converts to exerts, at every state of
    /// the data, the force the fit's regressors give; for every candidate's plant form.
    #[test]
    fn the_rig_of_a_fit_exerts_the_fitted_force() {
        check(&[]);
        check(&[
            ModelEffect::Stribeck { vs_mps: 3e-3 },
            ModelEffect::Cogging { pitch_m: 0.011 },
            ModelEffect::Ripple { pitch_m: 0.013 },
            ModelEffect::Offset,
            ModelEffect::Payload { time_s: 1.1 },
        ]);
        check(&[ModelEffect::Asymmetry, ModelEffect::PositionFriction { start_m: -0.01, end_m: 0.005 }]);
        check(&[ModelEffect::Spring]);
        check(&[ModelEffect::Presliding { k_per_m: 3e4 }, ModelEffect::Delay { delay_s: 1e-3 }]);
    }
}
