//! Mystery rigs for teaching: a stage whose truth holds effects the model lacks. The
//! teacher picks (or draws) hidden effects, the lab runs an exciting closed-loop
//! experiment on it and exports only what a real rig would give: `t`, `u`, `x`
//! (measured through the encoder) and the reference `yd`.

use crate::error::{Error, Result};
use crate::identify::data::measurement::Measurement;
use crate::math::{Rng, SignShape};
use crate::sim::control::{ControllerConfig, StepInput};
use crate::sim::plant::{BristleDamping, Effect, Harmonic, LuGre, Rig};
use crate::sim::run::{simulate, SimConfig};
use crate::sim::sensor::SensorConfig;
use crate::sim::trajectory::TrajectoryConfig;

/// A named mystery: the effects hidden in its truth.
#[derive(Debug, Clone, PartialEq)]
pub struct Mystery {
    /// Name, as shown to the teacher.
    pub name: &'static str,
    /// The catalogue names of the hidden effects (the answer).
    pub answer: &'static [&'static str],
    /// The hidden effects with their true values.
    pub hidden: Vec<Effect>,
}

/// The mysteries that ship with the lab.
pub fn mysteries() -> Vec<Mystery> {
    let shape = SignShape::Tanh { eps_mps: 1e-4 };
    vec![
        Mystery {
            name: "sticky-slow",
            answer: &["stribeck"],
            hidden: vec![Effect::Stribeck(crate::effects::Stribeck { alpha1_v: 0.08, vs_mps: 0.004, shape })],
        },
        Mystery { name: "springy-start", answer: &["presliding"], hidden: vec![presliding(5000.0)] },
        Mystery {
            name: "bumpy-road",
            answer: &["cogging"],
            hidden: vec![Effect::Cogging(crate::effects::Cogging {
                pitch_m: 0.02,
                harmonics: vec![Harmonic { amplitude: 0.06, phase_rad: 0.4 }],
            })],
        },
        Mystery {
            name: "uneven-push",
            answer: &["ripple"],
            hidden: vec![Effect::Ripple(crate::effects::Ripple {
                pitch_m: 0.02,
                harmonics: vec![Harmonic { amplitude: 0.05, phase_rad: -0.7 }],
            })],
        },
        Mystery {
            name: "heavy-lunch",
            answer: &["payload"],
            hidden: vec![Effect::Payload(crate::effects::Payload { time_s: 9.3, mass_ratio: 1.6 })],
        },
        Mystery {
            name: "uphill",
            answer: &["offset"],
            hidden: vec![Effect::Offset(crate::effects::Offset { offset_v: 0.07 })],
        },
        Mystery {
            name: "one-way-street",
            answer: &["asymmetry"],
            hidden: vec![Effect::Asymmetry(crate::effects::Asymmetry {
                delta_v: 0.03,
                shape,
                delta_b_v_s_per_m: 0.0,
            })],
        },
        Mystery {
            name: "bumpy-uphill",
            answer: &["cogging", "offset"],
            hidden: vec![
                Effect::Cogging(crate::effects::Cogging {
                    pitch_m: 0.02,
                    harmonics: vec![Harmonic { amplitude: 0.08, phase_rad: 0.4 }],
                }),
                Effect::Offset(crate::effects::Offset { offset_v: 0.04 }),
            ],
        },
        Mystery { name: "honest-rig", answer: &[], hidden: vec![] },
    ]
}

/// The LuGre presliding of the mysteries: bristles of stiffness `sigma0` on the
/// Coulomb level of the base rig, no Stribeck excess.
pub fn presliding(sigma0_v_per_m: f64) -> Effect {
    Effect::Lugre(LuGre {
        alpha0_v: MYSTERY_COULOMB_V,
        alpha1_v: 0.0,
        vs_mps: 0.002,
        stribeck: Default::default(),
        sigma0_v_per_m,
        sigma1_v_s_per_m: 50.0,
        damping: BristleDamping::VelocityDependent { vd_mps: 0.002 },
        alpha2_v_s_per_m: 0.0,
    })
}

/// Coulomb level of the mystery rigs' base \[V\].
pub const MYSTERY_COULOMB_V: f64 = 0.1;

/// The visible part of every mystery rig, deliberately unlike the paper's: m = 0.2,
/// B = 0.25, Af = 0.1. A hidden LuGre replaces its Coulomb term.
pub fn base_rig(hidden: &[Effect]) -> Rig {
    let shape = SignShape::Tanh { eps_mps: 1e-4 };
    let mut effects = vec![Effect::Viscous(crate::effects::Viscous { b_v_s_per_m: 0.25 })];
    if !hidden.iter().any(|e| matches!(e, Effect::Lugre(_))) {
        effects.push(Effect::Coulomb(crate::effects::Coulomb { af_v: MYSTERY_COULOMB_V, shape }));
    }
    effects.extend(hidden.iter().cloned());
    Rig { mass_v_s2_per_m: 0.2, effects, ..Rig::paper() }
}

/// The exciting experiment: a frequency sweep from 0.15 to 3 Hz over 100 mm (slow
/// cycles for friction near zero velocity, fast ones for inertia), with rests before
/// and after (a force at rest tells an offset from friction), in closed loop (PID with
/// feed-forward), through the 0.5 um encoder with 0.2 um of seeded noise.
pub fn experiment(hidden: &[Effect], seed: u64) -> SimConfig {
    SimConfig {
        rig: base_rig(hidden),
        sensor: SensorConfig { noise_std_m: 0.2e-6, noise_seed: seed, ..SensorConfig::encoder() },
        trajectory: TrajectoryConfig::Sweep {
            start_m: -0.05,
            amplitude_m: 0.05,
            f_start_hz: 0.15,
            f_end_hz: 3.0,
            sweep_s: 14.0,
            dwell_s: 0.6,
        },
        controller: ControllerConfig::default_for(crate::sim::control::ControllerKind::PidFf),
        ..SimConfig::default()
    }
}

/// The paper's presliding experiment (Fig. 2) on a mystery rig: at rest, open loop,
/// input steps of 10 mV up to 70 mV in each direction (below the base rig's 0.1 V
/// Coulomb level), each held 0.3 s, through the 20 nm laser with 5 nm of seeded noise.
/// Read it with [`crate::identify::experiments::steps::analyse_steps`].
pub fn step_experiment(hidden: &[Effect], seed: u64) -> SimConfig {
    let input = StepInput { step_v: 0.01, steps: 7, hold_s: 0.3, delay_s: 0.3 };
    SimConfig {
        rig: base_rig(hidden),
        sensor: SensorConfig { noise_std_m: 5e-9, noise_seed: seed, ..SensorConfig::laser() },
        trajectory: TrajectoryConfig::Hold { position_m: 0.0, duration_s: input.duration_s() },
        controller: ControllerConfig::Steps(input),
        ..SimConfig::default()
    }
}

/// Runs an experiment and keeps what a real rig would log: `t`, `u`, measured `x`, `yd`.
///
/// # Errors
/// When the run fails.
pub fn measure(cfg: SimConfig) -> Result<Measurement> {
    let what = match (&cfg.controller, &cfg.trajectory) {
        (ControllerConfig::Steps(_), _) => "open-loop input-step (presliding) experiment",
        (_, TrajectoryConfig::Sweep { .. }) => "closed-loop frequency-sweep experiment",
        _ => "closed-loop experiment",
    };
    let controller = crate::identify::views::closed_loop::controller_comment(&cfg.controller);
    let (trace, _) = simulate(cfg)?;
    Ok(Measurement {
        t_s: trace.t_s,
        u_v: trace.u_v,
        x_m: trace.x_meas_m,
        v_mps: None,
        yd_m: Some(trace.yd_m),
        comments: vec![format!("arclab mystery rig: {what}"), controller],
        force_unit: crate::identify::data::measurement::ForceUnit::Volt,
    })
}

/// The name that stands for a mystery drawn from the seed ([`drawn`]), name withheld.
pub const DRAWN: &str = "drawn";

/// The hidden effects of the named mystery, or of the one drawn from `seed` when `name`
/// is [`DRAWN`].
///
/// # Errors
/// An unknown name (the message lists the mysteries and `drawn`).
pub fn hidden_effects(name: &str, seed: u64) -> Result<Vec<Effect>> {
    if name == DRAWN {
        return Ok(drawn(seed).hidden);
    }
    let all = mysteries();
    let mut names: Vec<&str> = all.iter().map(|m| m.name).collect();
    if let Some(m) = all.iter().find(|m| m.name == name) {
        return Ok(m.hidden.clone());
    }
    names.push(DRAWN);
    Err(Error::unknown("mystery", name, &names))
}

/// The named (or drawn) mystery's measurement on the default sweep experiment.
///
/// # Errors
/// An unknown name (the message lists the mysteries).
pub fn mystery_measurement(name: &str, seed: u64) -> Result<Measurement> {
    measure(experiment(&hidden_effects(name, seed)?, seed))
}

/// A mystery drawn from a seed: one of the single-effect mysteries.
pub fn drawn(seed: u64) -> Mystery {
    let all = mysteries();
    let singles: Vec<Mystery> = all.into_iter().filter(|m| m.answer.len() == 1).collect();
    let i = (Rng::new(seed).next_u64() % singles.len() as u64) as usize;
    singles[i].clone()
}
