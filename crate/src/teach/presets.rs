//! The paper's experiments (sec. 5) as named presets: trajectory, sensor and the
//! figures the paper reports for them.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::sim::control::ControllerConfig;
use crate::sim::metrics::MetricsConfig;
use crate::sim::run::SimConfig;
use crate::sim::sensor::SensorConfig;
use crate::sim::trajectory::TrajectoryConfig;

/// Names of the presets.
pub const PRESET_NAMES: &[&str] = &[
    "paper-high-speed",
    "paper-low-speed-1",
    "paper-low-speed-2",
    "paper-low-speed-3",
    "paper-low-speed-3-avg4",
    "excitation",
];

/// Adaptation rates of the `excitation` preset, `Gamma = diag(20, 2000, 2000, 2000)`:
/// with the paper's `Gamma_3 = 1`, `Af^` has a time constant of at least
/// `ks / Gamma_3 = 600 s` on any trajectory (its regressor `Sf(yd')` is at most 1), so no
/// run of a lecture's length can show it converge.
pub const EXCITATION_GAMMA: [f64; 4] = [20.0, 2000.0, 2000.0, 2000.0];

/// What the paper reports for a run (upper bounds, as read from its figures).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Reported {
    /// Max |e| over the motion \[m\].
    pub max_error_m: f64,
    /// Max |e| at constant velocity \[m\].
    pub constant_velocity_error_m: f64,
    /// |e| at a stop \[m\].
    pub settled_error_m: f64,
    /// The paper's wording.
    pub note: &'static str,
}

/// A preset: one of the paper's runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Preset {
    /// Name, as on the command line.
    pub name: &'static str,
    /// Its title in the page's menu (`"Paper · high speed (0.4 m at 2 m/s)"`).
    pub label: &'static str,
    /// One line for humans.
    pub description: &'static str,
    /// The reference.
    pub trajectory: TrajectoryConfig,
    /// The sensor used for the run.
    pub sensor: SensorConfig,
    /// Settling time used for the "at stop" figure.
    pub metrics: MetricsConfig,
    /// What the paper reports (`None`: not one of the paper's runs).
    pub reported: Option<Reported>,
    /// Adaptation rates this preset sets for DCARC and AC (`None`: the paper's).
    pub gamma: Option<[f64; 4]>,
}

const HIGH: Reported = Reported {
    max_error_m: 20e-6,
    constant_velocity_error_m: 5e-6,
    settled_error_m: 0.5e-6,
    note: "at a stop ≤ 0.5 µm; at constant 2 m/s ≤ 5 µm; max over the motion mostly ≤ 20 µm",
};

const LOW: Reported = Reported {
    max_error_m: 2e-6,
    constant_velocity_error_m: 0.2e-6,
    settled_error_m: 0.1e-6,
    note: "at a stop mostly ≤ 0.1 µm; at constant speed ≤ 0.2 µm; max ≤ 2 µm",
};

fn low_speed(vmax_mps: f64, amax_mps2: f64, distance_m: f64) -> TrajectoryConfig {
    TrajectoryConfig::Trapezoid {
        start_m: -distance_m / 2.0,
        distance_m,
        vmax_mps,
        amax_mps2,
        dwell_s: 1.0,
        cycles: 1,
    }
}

/// The named preset.
///
/// # Errors
/// When `name` is not one of [`PRESET_NAMES`]; the error lists them.
pub fn preset(name: &str) -> Result<Preset> {
    let settle = MetricsConfig { settle_time_s: 0.2, cruise_transient_s: 0.2, steady_window_s: 0.2 };
    let p = match name {
        "paper-high-speed" => Preset {
            name: "paper-high-speed",
            label: "Paper · high speed (0.4 m at 2 m/s)",
            description: "0.4 m back and forth at 2 m/s, 45 m/s²; 0.5 µm encoder",
            trajectory: TrajectoryConfig::Trapezoid {
                start_m: -0.2,
                distance_m: 0.4,
                vmax_mps: 2.0,
                amax_mps2: 45.0,
                dwell_s: 0.4,
                cycles: 2,
            },
            sensor: SensorConfig::encoder(),
            metrics: MetricsConfig { settle_time_s: 0.1, cruise_transient_s: 0.02, steady_window_s: 0.2 },
            reported: Some(HIGH),
            gamma: None,
        },
        "paper-low-speed-1" => Preset {
            name: "paper-low-speed-1",
            label: "Paper · low speed 1 (0.1 m at 20 mm/s)",
            description: "0.1 m back and forth at 0.02 m/s, 0.5 m/s²; 20 nm laser",
            trajectory: low_speed(0.02, 0.5, 0.1),
            sensor: SensorConfig::laser(),
            metrics: settle,
            reported: Some(LOW),
            gamma: None,
        },
        "paper-low-speed-2" => Preset {
            name: "paper-low-speed-2",
            label: "Paper · low speed 2 (10 mm at 2 mm/s)",
            description: "10 mm back and forth at 2 mm/s, 50 mm/s²; 20 nm laser",
            trajectory: low_speed(0.002, 0.05, 0.01),
            sensor: SensorConfig::laser(),
            metrics: settle,
            reported: Some(LOW),
            gamma: None,
        },
        "paper-low-speed-3" => Preset {
            name: "paper-low-speed-3",
            label: "Paper · low speed 3 (1 mm at 0.2 mm/s)",
            description: "1 mm back and forth at 0.2 mm/s, 5 mm/s²; 20 nm laser",
            trajectory: low_speed(0.0002, 0.005, 0.001),
            sensor: SensorConfig::laser(),
            metrics: settle,
            reported: Some(LOW),
            gamma: None,
        },
        "paper-low-speed-3-avg4" => Preset {
            name: "paper-low-speed-3-avg4",
            label: "Paper · low speed 3, 4-point velocity",
            description:
                "1 mm back and forth at 0.2 mm/s, 5 mm/s²; 20 nm laser, velocity averaged over 4 differences",
            trajectory: low_speed(0.0002, 0.005, 0.001),
            sensor: SensorConfig { velocity_average: 4, ..SensorConfig::laser() },
            metrics: settle,
            reported: Some(LOW),
            gamma: None,
        },
        "excitation" => Preset {
            name: "excitation",
            label: "Persistent excitation (sine 0.2 m at 1.5 Hz, raised Γ)",
            description: "persistent excitation: sine 0.2 m at 1.5 Hz, 15 cycles, Gamma = diag(20, 2000, 2000, 2000); every DCARC estimate converges to the rig's values",
            trajectory: TrajectoryConfig::Sine { center_m: 0.0, amplitude_m: 0.2, freq_hz: 1.5, cycles: 15 },
            sensor: SensorConfig::encoder(),
            metrics: MetricsConfig::default(),
            reported: None,
            gamma: Some(EXCITATION_GAMMA),
        },
        other => return Err(Error::unknown("preset", other, PRESET_NAMES)),
    };
    Ok(p)
}

impl Preset {
    /// A run of this preset on the paper's rig with the given controller.
    pub fn config(&self, mut controller: ControllerConfig) -> SimConfig {
        if let (Some(gamma), ControllerConfig::Dcarc(g) | ControllerConfig::Ac(g)) =
            (self.gamma, &mut controller)
        {
            g.gamma = gamma;
        }
        SimConfig {
            trajectory: self.trajectory.clone(),
            sensor: self.sensor,
            metrics: self.metrics,
            controller,
            ..SimConfig::default()
        }
    }
}

/// The payload-change run of the comparisons, the tests and the lesson
/// `payload-adaptation`: 0.3 m back and forth at 1 m/s and 20 m/s^2, 0.2 s dwell, 10
/// cycles (11 s), slow enough that the amplifier still drives it with the mass doubled.
pub fn payload_run_trajectory() -> TrajectoryConfig {
    TrajectoryConfig::Trapezoid {
        start_m: -0.15,
        distance_m: 0.3,
        vmax_mps: 1.0,
        amax_mps2: 20.0,
        dwell_s: 0.2,
        cycles: 10,
    }
}

/// The named preset run with the named controller at its default gains.
///
/// # Errors
/// When either name is unknown.
pub fn config_for(preset_name: &str, controller_name: &str) -> Result<SimConfig> {
    let p = preset(preset_name)?;
    Ok(p.config(ControllerConfig::default_named(controller_name)?))
}
