//! The sampled-data loop: sample the sensor, compute the control, hold it over the
//! sample period (zero-order hold) while the plant is integrated in sub-steps.
//!
//! At sample `k` (time `t_k = k Ts`) the record holds the state *before* `u_k` is
//! applied: the reference, the true and measured position, the control and its
//! terms, the estimates after the update, the bristle state and friction force.

use serde::{Deserialize, Serialize};

use crate::error::{check_positive, Error, Result};
use crate::sim::control::{ControlOutput, Controller, ControllerConfig, LoopContext};
use crate::sim::metrics::{Metrics, MetricsConfig};
use crate::sim::plant::{Plant, Rig};
use crate::sim::sensor::{Measurement, Sensor, SensorConfig};
pub use crate::sim::trace::Trace;
use crate::sim::trajectory::{RefSample, Trajectory, TrajectoryConfig};

/// Bytes the record holds per sample: 26 columns of `f64` at most (time, reference,
/// states, measurement, errors, command and applied input, saturation, 4 terms, 4
/// estimates, bristle state and estimate, forces).
pub const RECORD_BYTES_PER_SAMPLE: usize = 26 * 8;

/// Largest record a run may hold \[bytes\]: 1 GB, which a laptop and a browser tab survive.
pub const MAX_RECORD_BYTES: usize = 1_000_000_000;

/// Most plant steps (samples x substeps) a run may take: 2 x 10^8, about 8 s of
/// computing at the plant step's measured 40 ns (`cargo bench --bench control_steps`,
/// docs/benchmarks.md), in a terminal or a browser tab. The default run (2.6 s at 5 kHz,
/// 16 substeps) takes 2 x 10^5; the longest record (960 s at 5 kHz) 8 x 10^7.
pub const MAX_PLANT_STEPS: f64 = 2e8;

/// Plant step cost used to predict a run's computing time \[s\] (measured: 38 ns).
const PLANT_STEP_S: f64 = 40e-9;

/// Longest run accepted \[samples\]: 4.8 million, 960 s at 5 kHz (a 1 GB record).
pub const MAX_SAMPLES: usize = MAX_RECORD_BYTES / RECORD_BYTES_PER_SAMPLE;

/// Largest number of plant sub-steps per sample accepted.
pub const MAX_SUBSTEPS: usize = 1000;

/// Default plant sub-steps per control sample: the paper's metrics move by less than
/// 1 % against 10x more sub-steps (checked by `tests/substep_convergence.rs`).
pub const DEFAULT_SUBSTEPS: usize = 16;

/// Everything that defines a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimConfig {
    /// The stage.
    pub rig: Rig,
    /// Sampling, quantisation and velocity estimation.
    pub sensor: SensorConfig,
    /// The reference.
    pub trajectory: TrajectoryConfig,
    /// The controller and its gains.
    pub controller: ControllerConfig,
    /// Plant sub-steps per control sample.
    pub substeps: usize,
    /// Run length \[s\]; `None`: the trajectory's duration.
    pub duration_s: Option<f64>,
    /// How the paper's figures are computed.
    pub metrics: MetricsConfig,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            rig: Rig::paper(),
            sensor: SensorConfig::encoder(),
            trajectory: TrajectoryConfig::default(),
            controller: ControllerConfig::Dcarc(Default::default()),
            substeps: DEFAULT_SUBSTEPS,
            duration_s: None,
            metrics: MetricsConfig::default(),
        }
    }
}

impl SimConfig {
    /// Checks the whole configuration.
    ///
    /// # Errors
    /// The first invalid value, named by its path.
    pub fn validate(&self) -> Result<()> {
        self.rig.validate()?;
        self.sensor.validate()?;
        self.trajectory.validate()?;
        self.controller.validate_at(self.sensor.sample_rate_hz)?;
        self.metrics.validate()?;
        if !(1..=MAX_SUBSTEPS).contains(&self.substeps) {
            return Err(Error::invalid(
                "substeps",
                format!("must be between 1 and {MAX_SUBSTEPS}, got {}", self.substeps),
            ));
        }
        if let Some(d) = self.duration_s {
            check_positive("duration_s", d)?;
        }
        let (lo, hi) = self.trajectory.span_m();
        let [tmin, tmax] = self.rig.travel_m;
        if lo < tmin || hi > tmax {
            return Err(Error::invalid(
                "trajectory",
                format!("the reference spans [{lo}, {hi}] m, outside the travel [{tmin}, {tmax}] m"),
            ));
        }
        let n = self.sample_count();
        if n > MAX_SAMPLES {
            let rate = self.sensor.sample_rate_hz;
            let duration = self.duration();
            let field = if rate > 1e5 { "sensor.sample_rate_hz" } else { "duration_s" };
            return Err(Error::invalid(
                field,
                format!(
                    "{} s at {} Hz is {n} samples, a record of {:.1} GB; at most {MAX_SAMPLES} samples (1 GB, {} s at {} Hz) are allowed: shorten the run (duration_s or the trajectory) or lower sensor.sample_rate_hz",
                    crate::error::num(duration),
                    crate::error::num(rate),
                    (n as f64) * RECORD_BYTES_PER_SAMPLE as f64 / 1e9,
                    crate::error::num(MAX_SAMPLES as f64 / rate),
                    crate::error::num(rate)
                ),
            ));
        }
        let steps = n as f64 * self.substeps as f64;
        if steps > MAX_PLANT_STEPS {
            let field = if self.substeps > DEFAULT_SUBSTEPS {
                "substeps"
            } else if self.sensor.sample_rate_hz > 1e5 {
                "sensor.sample_rate_hz"
            } else {
                "duration_s"
            };
            return Err(Error::invalid(
                field,
                format!(
                    "{n} samples x {} substeps is {steps:.2e} plant steps, about {:.0} s of computing at {:.0} ns a \
                     step; at most {MAX_PLANT_STEPS:.0e} (about {:.0} s) are run: lower substeps, \
                     sensor.sample_rate_hz or the run's length",
                    self.substeps,
                    steps * PLANT_STEP_S,
                    PLANT_STEP_S * 1e9,
                    MAX_PLANT_STEPS * PLANT_STEP_S
                ),
            ));
        }
        Ok(())
    }

    /// Run length \[s\].
    pub fn duration(&self) -> f64 {
        match self.duration_s {
            Some(d) => d,
            None => self.trajectory.build().map(|t| t.duration_s()).unwrap_or(0.0),
        }
    }

    /// Number of samples of the run (including the one at `t = 0`).
    pub fn sample_count(&self) -> usize {
        let n = (self.duration() * self.sensor.sample_rate_hz).floor();
        if n.is_finite() && n >= 0.0 {
            (n as usize).saturating_add(1)
        } else {
            0
        }
    }
}

/// A run in progress: advance it sample by sample (the page calls [`Simulation::advance`]
/// once per animation frame), or [`Simulation::run`] it to the end.
pub struct Simulation {
    config: SimConfig,
    plant: Plant,
    sensor: Sensor,
    trajectory: Trajectory,
    controller: Box<dyn Controller>,
    trace: Trace,
    k: usize,
    n: usize,
    ts: f64,
    error: Option<Error>,
}

impl Simulation {
    /// Prepares a run; the carriage starts at rest on the reference.
    ///
    /// # Errors
    /// When the configuration is invalid.
    pub fn new(config: SimConfig) -> Result<Self> {
        config.validate()?;
        let trajectory = config.trajectory.build()?;
        let ts = config.sensor.sample_period_s();
        let x0 = trajectory.sample(0.0).yd_m;
        let plant = Plant::new(config.rig.clone(), x0, ts)?;
        let sensor = Sensor::new(config.sensor, x0)?;
        let ctx = LoopContext { sample_period_s: ts, saturation_v: config.rig.saturation_v };
        let controller = config.controller.build(ctx)?;
        let n = config.sample_count();
        let trace = Trace::with_capacity(n, controller.term_names(), controller.estimate_names());
        Ok(Simulation { config, plant, sensor, trajectory, controller, trace, k: 0, n, ts, error: None })
    }

    /// The configuration of the run.
    pub fn config(&self) -> &SimConfig {
        &self.config
    }

    /// The record so far.
    pub fn trace(&self) -> &Trace {
        &self.trace
    }

    /// Total number of samples of the run.
    pub fn total_samples(&self) -> usize {
        self.n
    }

    /// True when the run reached its end or stopped on an error.
    pub fn is_finished(&self) -> bool {
        self.k >= self.n || self.error.is_some()
    }

    /// The error that stopped the run, if any.
    pub fn error(&self) -> Option<&Error> {
        self.error.as_ref()
    }

    /// Replaces the controller's gains during the run, keeping its state.
    ///
    /// # Errors
    /// When the new configuration is invalid or of another controller kind.
    pub fn retune(&mut self, config: ControllerConfig) -> Result<()> {
        config.validate_at(self.config.sensor.sample_rate_hz)?;
        self.controller.retune(&config)?;
        self.config.controller = config;
        Ok(())
    }

    /// A column of the reference over the whole run (`t`, `yd`, `vd`, `ad`, `phase`),
    /// available before any sample is run, so the page can draw it first.
    ///
    /// # Errors
    /// An unknown column name.
    pub fn reference_column(&self, name: &str) -> Result<Vec<f64>> {
        let f: fn(&crate::sim::trajectory::RefSample, f64) -> f64 = match name {
            "t" => |_, t| t,
            "yd" => |r, _| r.yd_m,
            "vd" => |r, _| r.vd_mps,
            "ad" => |r, _| r.ad_mps2,
            "phase" => |r, _| r.phase.code(),
            other => {
                return Err(Error::unknown("reference column", other, &["t", "yd", "vd", "ad", "phase"]))
            }
        };
        Ok((0..self.n)
            .map(|k| {
                let t = k as f64 * self.ts;
                f(&self.trajectory.sample(t), t)
            })
            .collect())
    }

    /// The rig's true value of estimate `index` (by its name: `m`, `B`, `Af`, `D0`) at
    /// every recorded sample (see [`crate::sim::plant::Rig::equivalent_parameters`]).
    ///
    /// # Errors
    /// When the controller has no such estimate.
    pub fn estimate_truth(&self, index: usize) -> Result<Vec<f64>> {
        let names = self.controller.estimate_names();
        let Some(name) = names.get(index) else {
            return Err(Error::invalid(
                "estimate",
                format!("{} has {} estimates, not {}", self.controller.name(), names.len(), index + 1),
            ));
        };
        let slot = match name.split_whitespace().next() {
            Some("m") => 0,
            Some("B") => 1,
            Some("Af") => 2,
            _ => 3,
        };
        Ok(self.trace.t_s.iter().map(|&t| self.config.rig.equivalent_parameters(t)[slot]).collect())
    }

    /// Simulation time reached \[s\].
    pub fn time_s(&self) -> f64 {
        self.k as f64 * self.ts
    }

    /// Runs one sample.
    fn step(&mut self) -> Result<()> {
        let t = self.k as f64 * self.ts;
        let r = self.trajectory.sample(t);
        let st = self.plant.state();
        let window = self.config.sensor.velocity_average;
        let yd_then = self.trajectory.sample(t - window as f64 * self.ts).yd_m;
        let (meas, out) = control_sample(&mut self.sensor, self.controller.as_mut(), t, st.x_m, &r, yd_then)?;
        let forces = self.plant.forces();
        let tr = &mut self.trace;
        tr.t_s.push(t);
        tr.yd_m.push(r.yd_m);
        tr.vd_mps.push(r.vd_mps);
        tr.ad_mps2.push(r.ad_mps2);
        tr.phase.push(r.phase.code());
        tr.x_m.push(st.x_m);
        tr.v_mps.push(st.v_mps);
        tr.x_meas_m.push(meas.x_m);
        tr.v_meas_mps.push(meas.v_mps);
        tr.e_m.push(meas.x_m - r.yd_m);
        tr.e_true_m.push(st.x_m - r.yd_m);
        tr.u_v.push(out.u_v);
        tr.u_applied_v.push(forces.u_applied_v);
        let clipped = self.config.rig.saturation_v.is_some_and(|s| out.u_v.abs() > s);
        tr.saturated.push(if clipped { 1.0 } else { 0.0 });
        for (col, v) in tr.terms.iter_mut().zip(out.terms) {
            col.push(v);
        }
        for (col, v) in tr.estimates.iter_mut().zip(self.controller.estimates()) {
            col.push(*v);
        }
        tr.z_m.push(self.plant.bristle_m());
        tr.z_hat_m.push(self.controller.z_estimate().unwrap_or(0.0));
        tr.friction_v.push(forces.friction_v);
        tr.disturbance_v.push(forces.disturbance_v);
        self.plant.advance(out.u_v, t, self.ts, self.config.substeps)?;
        self.k += 1;
        Ok(())
    }

    /// Advances by up to `samples` samples; returns how many were run.
    ///
    /// # Errors
    /// [`Error::Diverged`] when the run stops; the record keeps every sample up to it,
    /// and further calls return the same error.
    pub fn advance(&mut self, samples: usize) -> Result<usize> {
        if let Some(e) = &self.error {
            return Err(e.clone());
        }
        let end = self.k.saturating_add(samples).min(self.n);
        let start = self.k;
        while self.k < end {
            if let Err(e) = self.step() {
                let e = match e {
                    Error::Diverged { t_s, reason } => {
                        Error::Diverged { t_s, reason: format!("{reason}; {}", likely_cause(&self.config)) }
                    }
                    other => other,
                };
                self.error = Some(e.clone());
                return Err(e);
            }
        }
        Ok(self.k - start)
    }

    /// Runs to the end.
    ///
    /// # Errors
    /// [`Error::Diverged`] when the run stops early.
    pub fn run(&mut self) -> Result<()> {
        self.advance(self.n).map(|_| ())
    }

    /// The paper's figures for the record so far.
    pub fn metrics(&self) -> Metrics {
        Metrics::compute(&self.trace, &self.config.metrics)
    }
}

/// The controller's side of one sample of the sampled-data loop: the sensor reads the
/// true position `x_true_m` at `t_s`, the error rate is formed from the reference `r`
/// and the reference `velocity_average` samples before (`yd_then_m`, by the sensor's
/// [`crate::sim::sensor::ErrorRate`]), and the controller answers. The plant is then
/// advanced under the output's `u_v` by the caller.
///
/// # Errors
/// [`Error::Diverged`] when the controller's output is not finite.
pub fn control_sample(
    sensor: &mut Sensor,
    controller: &mut dyn Controller,
    t_s: f64,
    x_true_m: f64,
    r: &RefSample,
    yd_then_m: f64,
) -> Result<(Measurement, ControlOutput)> {
    let cfg = *sensor.config();
    let mut meas = sensor.measure(t_s, x_true_m);
    let window_s = cfg.velocity_average as f64 * cfg.sample_period_s();
    let vd_seen = cfg.error_rate.reference_rate(r.yd_m, yd_then_m, r.vd_mps, window_s);
    meas.e_rate_mps = meas.v_mps - vd_seen;
    let out = controller.update(&meas, r);
    if !out.u_v.is_finite() {
        return Err(Error::Diverged {
            t_s,
            reason: format!("the controller's output is not finite ({})", out.u_v),
        });
    }
    Ok((meas, out))
}

/// The sampled velocity loop is stable while `kv Ts / m` stays below about 2 (`kv`: the
/// controller's velocity gain, `ks` of ARC or `kd` of PID): beyond it each sample's
/// correction overshoots.
pub const VELOCITY_LOOP_LIMIT: f64 = 2.0;

/// The likely cause of a diverged run, in words naming the value to change.
pub fn likely_cause(config: &SimConfig) -> String {
    let m = config.rig.mass_v_s2_per_m;
    let rate = config.sensor.sample_rate_hz;
    let ts = 1.0 / rate;
    let Some(kv) = config.controller.velocity_gain_v_s_per_m() else {
        return "the open-loop input drove the carriage off the travel: lower controller.step_v or controller.steps".into();
    };
    let ratio = kv * ts / m;
    if ratio > VELOCITY_LOOP_LIMIT {
        let num = crate::error::num;
        let what = format!(
            "the velocity gain {} V/(m/s) is too strong for the mass and the sample rate: kv Ts / m = {} > {VELOCITY_LOOP_LIMIT}",
            num(kv),
            num(ratio)
        );
        return if m < 1e-3 {
            format!("likely cause: rig.mass_v_s2_per_m = {} V s^2/m is unphysically small ({what}); the paper's stage has 0.12", num(m))
        } else if rate < 1000.0 {
            format!(
                "likely cause: sensor.sample_rate_hz = {} Hz is too slow ({what}); raise it to at least {} Hz or lower the gains",
                num(rate),
                num(kv / (VELOCITY_LOOP_LIMIT * m))
            )
        } else {
            format!("likely cause: {what}; lower the controller's ks (or kd)")
        };
    }
    let num = crate::error::num;
    let q = config.sensor.resolution_m;
    if q > COARSE_ENCODER_M {
        return format!(
            "likely cause: sensor.resolution_m = {} m is coarser than the motion a controller can close a loop \
             on (above {} m: the measured position jumps by whole counts of that size); use an encoder count of \
             micrometres or finer (the paper's: 0.5 um)",
            num(q),
            num(COARSE_ENCODER_M)
        );
    }
    if let Some(lag) = config.rig.current_lag_s.filter(|&lag| lag * kv / m > 1.0) {
        return format!(
            "likely cause: rig.current_lag_s = {} s is slower than the velocity loop it sits in (m / kv = {} s): \
             the force arrives after the loop has already corrected; lower the lag below {} s or the velocity gain",
            num(lag),
            num(m / kv),
            num(m / kv)
        );
    }
    "likely cause: the gains are too high or a sign is wrong; lower the gains or check the controller's signs"
        .into()
}

/// An encoder count coarser than this \[m\] is named as the likely cause of a diverged
/// run: a millimetre, thousands of times the paper's 0.5 um.
pub const COARSE_ENCODER_M: f64 = 1e-3;

/// Runs a configuration to the end and returns its record and figures.
///
/// # Errors
/// When the configuration is invalid or the run diverges.
pub fn simulate(config: SimConfig) -> Result<(Trace, Metrics)> {
    let mut sim = Simulation::new(config)?;
    sim.run()?;
    let m = sim.metrics();
    Ok((sim.trace, m))
}
