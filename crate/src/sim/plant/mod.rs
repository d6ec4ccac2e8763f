//! The stage: `m x'' = u - f + D`, with `f` friction and `D` the other forces.
//!
//! A [`Rig`] is the stage's description (mass, a list of [`Effect`]s with their true
//! values, input saturation, current-loop lag, travel); a [`Plant`] is a rig in motion.
//! The plant is advanced over one control sample at a time with the input held
//! (zero-order hold), in `substeps` sub-steps: every force law is evaluated at the
//! sub-step's middle (position and velocity predicted from the last acceleration plus
//! the input's step), then the velocity is updated explicitly and the position by the
//! trapezoid (exact for a force held over the sub-step). Evaluating at the start
//! instead (explicit Euler) lags a velocity-dependent force by half a sub-step, which
//! made a viscous `B` look like a mass lighter by `B h / 2` to identification (1e-5 of
//! the mystery rigs' mass). The LuGre bristle uses its exact exponential update inside
//! each sub-step, at the middle's velocity.

pub use crate::effects::{
    BristleDamping, Disturbance, Effect, EffectKind, EffectState, ForceInput, Harmonic, LuGre, LuGreInverse,
    NoiseSource, Role, StribeckForm, EFFECT_NAMES,
};

use serde::{Deserialize, Serialize};

use crate::error::{check_finite, check_positive, num, Error, Result};

/// A linear-motor stage: everything the simulator needs to know about the hardware.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rig {
    /// Moving mass normalised by the force gain, `m = M/kf` [V/(m/s^2)].
    pub mass_v_s2_per_m: f64,
    /// The forces acting on the carriage, each with its true parameters.
    pub effects: Vec<Effect>,
    /// Amplifier limit `|u| <= saturation_v` \[V\]; `None`: no limit.
    pub saturation_v: Option<f64>,
    /// Time constant of the current loop \[s\]; `None`: ideal (the paper's assumption,
    /// bandwidth > 1 kHz).
    pub current_lag_s: Option<f64>,
    /// Travel limits `[min, max]` \[m\]; a run that leaves them stops with an error.
    pub travel_m: [f64; 2],
}

impl Default for Rig {
    fn default() -> Self {
        Rig::paper()
    }
}

impl Rig {
    /// The paper's Anorad HPG-510-510 X axis as identified in sec. 4: m = 0.12, LuGre
    /// friction with velocity-dependent bristle damping, 10 V amplifier, 0.51 m travel
    /// centred on 0. Cogging and ripple were not identified in the paper and are off.
    pub fn paper() -> Self {
        Rig {
            mass_v_s2_per_m: 0.12,
            effects: vec![Effect::Lugre(LuGre::paper())],
            saturation_v: Some(10.0),
            current_lag_s: None,
            travel_m: [-0.255, 0.255],
        }
    }

    /// Checks every value of the rig.
    ///
    /// # Errors
    /// The first invalid value, named by its path (for example
    /// `rig.effects.0.sigma0_v_per_m`).
    pub fn validate(&self) -> Result<()> {
        check_positive("rig.mass_v_s2_per_m", self.mass_v_s2_per_m)?;
        if let Some(s) = self.saturation_v {
            check_positive("rig.saturation_v", s)?;
        }
        if let Some(tau) = self.current_lag_s {
            check_positive("rig.current_lag_s", tau)?;
        }
        check_finite("rig.travel_m.0", self.travel_m[0])?;
        check_finite("rig.travel_m.1", self.travel_m[1])?;
        if self.travel_m[0] >= self.travel_m[1] {
            return Err(Error::invalid(
                "rig.travel_m",
                format!("min {} must be below max {}", self.travel_m[0], self.travel_m[1]),
            ));
        }
        for (i, e) in self.effects.iter().enumerate() {
            e.validate(&format!("rig.effects.{i} ({})", e.name()))?;
        }
        Ok(())
    }

    /// The first LuGre effect of the rig, if any.
    pub fn lugre(&self) -> Option<&LuGre> {
        self.effects.iter().find_map(|e| match e {
            Effect::Lugre(l) => Some(l),
            _ => None,
        })
    }

    /// The rig's equivalent of the static model `[m, B, Af, D0]` that DCARC estimates,
    /// at time `t`: moving mass (with any payload), viscous coefficient (`B` or LuGre
    /// `alpha2`), Coulomb level (`Af` or LuGre `alpha0`), constant force (offsets and
    /// disturbance steps that have happened). The "true values" drawn beside estimates.
    pub fn equivalent_parameters(&self, t_s: f64) -> [f64; 4] {
        let m0 = self.mass_v_s2_per_m;
        let mut p = [m0, 0.0, 0.0, 0.0];
        for e in &self.effects {
            p[0] += e.extra_mass(t_s, m0);
            match e {
                Effect::Viscous(v) => p[1] += v.b_v_s_per_m,
                Effect::Coulomb(c) => p[2] += c.af_v,
                Effect::Lugre(l) => {
                    p[1] += l.alpha2_v_s_per_m;
                    p[2] += l.alpha0_v;
                }
                Effect::Presliding(b) => p[2] += b.coulomb_v,
                Effect::Offset(o) => p[3] += o.offset_v,
                Effect::Disturbance(d) if t_s >= d.step_time_s => p[3] += d.step_v,
                _ => {}
            }
        }
        p
    }

    /// The effect with the given name, if present.
    pub fn effect(&self, name: &str) -> Option<&Effect> {
        self.effects.iter().find(|e| e.name() == name)
    }
}

/// The state of the carriage.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlantState {
    /// Time \[s\].
    pub t_s: f64,
    /// Position \[m\].
    pub x_m: f64,
    /// Velocity [m/s].
    pub v_mps: f64,
    /// Acceleration over the last sub-step [m/s^2].
    pub a_mps2: f64,
}

/// Forces of the last sub-step, for records and plots.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ForceBreakdown {
    /// Input applied to the motor after saturation and current loop \[V\].
    pub u_applied_v: f64,
    /// Friction `f` (opposing motion, as in `m x'' = u - f + D`) \[V\].
    pub friction_v: f64,
    /// All other forces `D` (cogging, ripple, offset, disturbances) \[V\].
    pub disturbance_v: f64,
}

/// A rig in motion.
#[derive(Debug, Clone)]
pub struct Plant {
    rig: Rig,
    states: Vec<EffectState>,
    /// Each effect's linear coefficients, as its law takes them.
    thetas: Vec<Vec<f64>>,
    state: PlantState,
    u_applied_v: f64,
    forces: ForceBreakdown,
}

impl Plant {
    /// The rig at rest at position `x0_m`, bristles relaxed.
    ///
    /// # Errors
    /// When the rig is invalid or `x0_m` is outside the travel.
    pub fn new(rig: Rig, x0_m: f64, sample_period_s: f64) -> Result<Self> {
        rig.validate()?;
        check_positive("sensor.sample_rate_hz (as period)", sample_period_s)?;
        if !(rig.travel_m[0]..=rig.travel_m[1]).contains(&x0_m) {
            return Err(Error::invalid(
                "trajectory start",
                format!(
                    "start position {x0_m} m is outside the travel [{}, {}] m",
                    rig.travel_m[0], rig.travel_m[1]
                ),
            ));
        }
        let states = rig.effects.iter().map(|e| e.initial_state(sample_period_s)).collect();
        let thetas = rig.effects.iter().map(|e| e.theta_vec(rig.mass_v_s2_per_m)).collect();
        Ok(Plant {
            rig,
            states,
            thetas,
            state: PlantState { x_m: x0_m, ..PlantState::default() },
            u_applied_v: 0.0,
            forces: ForceBreakdown::default(),
        })
    }

    /// As [`Plant::new`], with each effect's linear coefficients given (a fitted model's,
    /// in the order of the rig's effects) instead of taken from its fields.
    ///
    /// # Errors
    /// As [`Plant::new`], and coefficients of the wrong count for an effect.
    pub fn with_thetas(rig: Rig, thetas: Vec<Vec<f64>>, x0_m: f64, sample_period_s: f64) -> Result<Self> {
        let mut plant = Plant::new(rig, x0_m, sample_period_s)?;
        if thetas.len() != plant.thetas.len()
            || thetas
                .iter()
                .zip(&plant.thetas)
                .any(|(a, b)| a.len() != b.len() || a.iter().any(|v| !v.is_finite()))
        {
            return Err(Error::invalid("model", "the fitted coefficients do not match the model's effects"));
        }
        plant.thetas = thetas;
        Ok(plant)
    }

    /// Gives every input effect (a delay) the commands of the samples before this one,
    /// oldest first (only the last ones it keeps are read): to start a simulation
    /// inside a measured record.
    pub fn set_input_history(&mut self, past_v: &[f64]) {
        for (e, st) in self.rig.effects.iter().zip(self.states.iter_mut()) {
            let EffectState::History { inputs, keep, .. } = st else { continue };
            inputs.clear();
            let from = past_v.len().saturating_sub(*keep);
            for u in &past_v[from..] {
                e.begin_sample(st, *u);
            }
        }
    }

    /// The rig being simulated.
    pub fn rig(&self) -> &Rig {
        &self.rig
    }

    /// Current state.
    pub fn state(&self) -> PlantState {
        self.state
    }

    /// Forces of the last sub-step.
    pub fn forces(&self) -> ForceBreakdown {
        self.forces
    }

    /// LuGre bristle deflection `z` \[m\] of the first LuGre effect (0 without one).
    pub fn bristle_m(&self) -> f64 {
        self.states
            .iter()
            .find_map(|s| match s {
                EffectState::Bristle { z_m, .. } => Some(*z_m),
                _ => None,
            })
            .unwrap_or(0.0)
    }

    /// Puts the carriage at `x_m` moving at `v_mps`, with every LuGre bristle
    /// deflected by `bristle_m` (time, acceleration and the other effects' states
    /// kept): to start a simulation from a measured state.
    pub fn set_state(&mut self, x_m: f64, v_mps: f64, bristle_m: f64) {
        self.state.x_m = x_m;
        self.state.v_mps = v_mps;
        for s in &mut self.states {
            if let EffectState::Bristle { z_m, .. } = s {
                *z_m = bristle_m;
            }
        }
    }

    /// Saturates a command to the amplifier's limit.
    #[inline]
    pub fn saturate(&self, u_v: f64) -> f64 {
        match self.rig.saturation_v {
            Some(s) => u_v.clamp(-s, s),
            None => u_v,
        }
    }

    /// Advances from time `t0_s` by `dt_s` with the command `u_cmd_v` held, in
    /// `substeps` sub-steps. Passing the sample's time (rather than accumulating it)
    /// keeps long runs free of clock drift.
    ///
    /// # Errors
    /// [`Error::Diverged`] when the state becomes non-finite or leaves the travel.
    pub fn advance(&mut self, u_cmd_v: f64, t0_s: f64, dt_s: f64, substeps: usize) -> Result<()> {
        let n = substeps.max(1);
        let h = dt_s / n as f64;
        let mut u_in = u_cmd_v;
        for (e, st) in self.rig.effects.iter().zip(self.states.iter_mut()) {
            e.begin_sample(st, u_cmd_v);
            if let Some(u) = e.input(st, u_in) {
                u_in = u;
            }
        }
        let u_cmd = self.saturate(u_in);
        let lag = self.rig.current_lag_s.map(|tau| 1.0 - crate::math::exp(-h / tau));
        let m0 = self.rig.mass_v_s2_per_m;
        let inv_h = 1.0 / h;
        let (mut mass_now, mut inv_mass) = (m0, 1.0 / m0);
        // Locals in the hot loop; written back once per sample.
        let (mut x, mut v, mut a) = (self.state.x_m, self.state.v_mps, self.state.a_mps2);
        let mut u_app = self.u_applied_v;
        let mut u_prev = u_app;
        let (mut friction, mut dist) = (0.0, 0.0);
        let states = &mut self.states;
        let effects = &self.rig.effects;
        let thetas = &self.thetas;
        for i in 0..n {
            let t_s = t0_s + i as f64 * h;
            u_app = match lag {
                Some(k) => u_app + k * (u_cmd - u_app),
                None => u_cmd,
            };
            // The forces act over the whole sub-step: each law sees the state at its
            // middle, predicted from the last acceleration plus the input's change (the
            // hold's step), so a velocity-dependent force does not lag half a sub-step
            // (explicit Euler's lag made a viscous B act like a mass B h / 2 lighter).
            let a_guess = a + (u_app - u_prev) * inv_mass;
            u_prev = u_app;
            let v_mid = v + 0.5 * h * a_guess;
            let x_mid = x + 0.5 * h * v + 0.125 * h * h * a_guess;
            let inp = ForceInput { t_s, x_m: x_mid, v_mps: v_mid, u_v: u_app, h_s: h, inv_h };
            let mut mass = m0;
            friction = 0.0;
            dist = 0.0;
            // Each effect's law on the input side: friction adds to f, a force on the
            // carriage is minus its law, an inertia law is the mass it adds.
            for ((e, st), theta) in effects.iter().zip(states.iter_mut()).zip(thetas) {
                match e.kind().role() {
                    Role::Friction => friction += e.step(st, &inp, theta),
                    Role::Force => dist -= e.step(st, &inp, theta),
                    Role::Inertia => mass += e.step(st, &inp, theta),
                    Role::Input => {}
                }
            }
            if mass != mass_now {
                mass_now = mass;
                inv_mass = 1.0 / mass;
            }
            a = (u_app - friction + dist) * inv_mass;
            let v_next = v + h * a;
            // Trapezoidal position update: exact for the acceleration held over the
            // sub-step, so the position has no O(h) lead during long accelerations.
            x += 0.5 * h * (v + v_next);
            v = v_next;
        }
        self.u_applied_v = u_app;
        self.state = PlantState { t_s: t0_s + dt_s, x_m: x, v_mps: v, a_mps2: a };
        self.forces = ForceBreakdown { u_applied_v: u_app, friction_v: friction, disturbance_v: dist };
        let st = self.state;
        if !(st.x_m.is_finite() && st.v_mps.is_finite()) {
            return Err(Error::Diverged {
                t_s: st.t_s,
                reason: format!(
                    "the state became non-finite (x = {} m, v = {} m/s)",
                    num(st.x_m),
                    num(st.v_mps)
                ),
            });
        }
        let [lo, hi] = self.rig.travel_m;
        if st.x_m < lo || st.x_m > hi {
            return Err(Error::Diverged {
                t_s: st.t_s,
                reason: format!(
                    "the carriage left the travel [{lo}, {hi}] m at x = {} m, v = {} m/s",
                    num(st.x_m),
                    num(st.v_mps)
                ),
            });
        }
        Ok(())
    }
}
