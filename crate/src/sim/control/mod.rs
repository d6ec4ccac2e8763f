//! Controllers: PID, PID with feed-forward, Bin Yao's DCARC (and its DRC and AC
//! neighbours), ARC with LuGre compensation and a friction-state observer, and the
//! open-loop input steps of the paper's presliding experiment.
//!
//! All share the [`Controller`] trait, so the simulator, the page and the CLI never
//! match on controller kinds. Each returns a per-term breakdown of its output.
//!
//! Sign conventions: `e = x - yd` (positive when the carriage is ahead),
//! `p = e' + k1 e = x' - x2eq` with `x2eq = yd' - k1 e`.

mod arc_lugre;
mod dcarc;
mod kind;
mod pid;
pub mod projection;
mod steps;

pub use arc_lugre::{ArcLugre, ArcLugreGains};
pub use dcarc::{ArcGains, ArcMode, Dcarc, THETA_NAMES};
pub use kind::{ControllerKind, Family, VelocityGain, CONTROLLER_NAMES};
pub use pid::{Pid, PidFfGains, PidGains, PID_INTEGRAL_CORNER_OF_K1, PID_RULE};
pub use steps::{StepInput, Steps};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::sim::sensor::Measurement;
use crate::sim::trajectory::RefSample;

/// Most terms any controller reports.
pub const MAX_TERMS: usize = 4;

/// A controller's output at one sample: the command and its parts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ControlOutput {
    /// Command to the amplifier \[V\] (before saturation).
    pub u_v: f64,
    /// The parts named by [`Controller::term_names`] (unused entries are 0).
    pub terms: [f64; MAX_TERMS],
}

/// What the simulator needs of a controller.
pub trait Controller {
    /// The controller's name (as on the command line).
    fn name(&self) -> &'static str;
    /// Names of the entries of [`ControlOutput::terms`], with units.
    fn term_names(&self) -> &'static [&'static str];
    /// Names of the parameter estimates, with units (empty when nothing is adapted).
    fn estimate_names(&self) -> &'static [&'static str];
    /// Computes the command for a measurement and the reference at the same sample.
    fn update(&mut self, meas: &Measurement, reference: &RefSample) -> ControlOutput;
    /// Current parameter estimates, in the order of [`Controller::estimate_names`].
    fn estimates(&self) -> &[f64];
    /// The friction-state estimate `z^` \[m\], for controllers that observe it.
    fn z_estimate(&self) -> Option<f64> {
        None
    }
    /// Replaces the gains, keeping the internal state (live tuning).
    ///
    /// # Errors
    /// When `config` is invalid or of another controller kind.
    fn retune(&mut self, config: &ControllerConfig) -> Result<()>;
}

/// What every controller may need to know of the loop it runs in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopContext {
    /// Control period \[s\].
    pub sample_period_s: f64,
    /// Amplifier limit \[V\], for anti-windup (`None`: unlimited).
    pub saturation_v: Option<f64>,
}

impl LoopContext {
    /// True when the amplifier would clip the command `u_v`: adaptive laws freeze
    /// then (their premise, that the commanded input acts, fails) and PID's integral
    /// stops winding up.
    #[inline]
    pub fn saturates(&self, u_v: f64) -> bool {
        self.saturation_v.is_some_and(|s| u_v.abs() > s)
    }
}

/// The sampled error pole `k1 Ts` stays below this ([`ControllerConfig::validate_at`]).
pub const SAMPLED_POLE_LIMIT: f64 = 2.0;

/// A controller and its gains, as serde data: `{"type": "dcarc", "k1_per_s": 400, ...}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
pub enum ControllerConfig {
    /// PID with filtered derivative and anti-windup.
    Pid(PidGains),
    /// PID plus fixed model feed-forward from nominal parameters.
    PidFf(PidFfGains),
    /// Desired-compensation ARC (eq. 14-16).
    Dcarc(ArcGains),
    /// ARC with LuGre compensation and a projection friction-state observer (eq. 21-23).
    ArcLugre(ArcLugreGains),
    /// Deterministic robust control: DCARC's structure with adaptation off.
    Drc(ArcGains),
    /// Adaptive control: adaptation without projection or robust term `us2`.
    Ac(ArcGains),
    /// Open loop: a staircase of input steps (the presliding experiment, Fig. 2).
    Steps(StepInput),
}

impl ControllerConfig {
    /// The controller of `kind` with the paper's gains (or this project's documented
    /// defaults where the paper gives none).
    pub fn default_for(kind: ControllerKind) -> Self {
        match kind {
            ControllerKind::Pid => ControllerConfig::Pid(PidGains::default()),
            ControllerKind::PidFf => ControllerConfig::PidFf(PidFfGains::default()),
            ControllerKind::Dcarc => ControllerConfig::Dcarc(ArcGains::default()),
            ControllerKind::ArcLugre => ControllerConfig::ArcLugre(ArcLugreGains::default()),
            ControllerKind::Drc => ControllerConfig::Drc(ArcGains::default()),
            ControllerKind::Ac => ControllerConfig::Ac(ArcGains::default()),
            ControllerKind::Steps => ControllerConfig::Steps(StepInput::default()),
        }
    }

    /// The named controller with its default gains: [`ControllerConfig::default_for`]
    /// for a name typed on the command line, in a settings file or on the page.
    ///
    /// # Errors
    /// When `name` is not one of [`CONTROLLER_NAMES`] (the message suggests the nearest).
    pub fn default_named(name: &str) -> Result<Self> {
        ControllerKind::parse(name).map(Self::default_for)
    }

    /// The controller's kind.
    pub fn kind(&self) -> ControllerKind {
        match self {
            ControllerConfig::Pid(_) => ControllerKind::Pid,
            ControllerConfig::PidFf(_) => ControllerKind::PidFf,
            ControllerConfig::Dcarc(_) => ControllerKind::Dcarc,
            ControllerConfig::ArcLugre(_) => ControllerKind::ArcLugre,
            ControllerConfig::Drc(_) => ControllerKind::Drc,
            ControllerConfig::Ac(_) => ControllerKind::Ac,
            ControllerConfig::Steps(_) => ControllerKind::Steps,
        }
    }

    /// The controller's name ([`ControllerKind::name`]).
    pub fn name(&self) -> &'static str {
        self.kind().name()
    }

    /// The gain on the velocity error \[V/(m/s)\]: `ks = ks1 + ks2` of the ARC family
    /// (`ks1` alone for AC), `kd` of PID; `None` for the open-loop steps.
    pub fn velocity_gain_v_s_per_m(&self) -> Option<f64> {
        match self {
            ControllerConfig::Pid(g) => Some(g.kd_v_s_per_m),
            ControllerConfig::PidFf(g) => Some(g.pid.kd_v_s_per_m),
            ControllerConfig::Dcarc(g) | ControllerConfig::Drc(g) => Some(g.ks1_v_s_per_m + g.ks2_v_s_per_m),
            ControllerConfig::Ac(g) => Some(g.ks1_v_s_per_m),
            ControllerConfig::ArcLugre(g) => Some(g.ks1_v_s_per_m + g.ks2_v_s_per_m),
            ControllerConfig::Steps(_) => None,
        }
    }

    /// The loop's static stiffness against a constant force \[V/m\]: the position gain
    /// `kp` of PID, `ks k1` of the ARC family (`ks1 k1` for AC); `None` for the open-loop
    /// steps. A force error `F` moves the position by about `F / k` at low frequency
    /// (PID's integral removes it in the end).
    pub fn position_stiffness_v_per_m(&self) -> Option<f64> {
        match self {
            ControllerConfig::Pid(g) => Some(g.kp_v_per_m),
            ControllerConfig::PidFf(g) => Some(g.pid.kp_v_per_m),
            _ => Some(self.velocity_gain_v_s_per_m()? * self.k1_per_s()?),
        }
    }

    /// The ARC family's error pole `k1` [1/s]; `None` for PID and the open-loop steps.
    pub fn k1_per_s(&self) -> Option<f64> {
        match self {
            ControllerConfig::Dcarc(g) | ControllerConfig::Drc(g) | ControllerConfig::Ac(g) => {
                Some(g.k1_per_s)
            }
            ControllerConfig::ArcLugre(g) => Some(g.k1_per_s),
            _ => None,
        }
    }

    /// Checks every gain and bound.
    ///
    /// # Errors
    /// The first invalid value, named `controller.<gain>`.
    pub fn validate(&self) -> Result<()> {
        match self {
            ControllerConfig::Pid(g) => g.validate("controller."),
            ControllerConfig::PidFf(g) => g.validate("controller."),
            ControllerConfig::Dcarc(g) | ControllerConfig::Drc(g) | ControllerConfig::Ac(g) => {
                g.validate("controller.")
            }
            ControllerConfig::ArcLugre(g) => g.validate("controller."),
            ControllerConfig::Steps(s) => s.validate("controller."),
        }
    }

    /// [`ControllerConfig::validate`], and the ARC family's error pole `k1` one a loop
    /// sampled at `sample_rate_hz` can realise: the error dynamics `s = -k1` taken one
    /// sample at a time are stable only while `k1 Ts <` [`SAMPLED_POLE_LIMIT`]; beyond
    /// it every correction overshoots, and a gain such as 1e300 commands 1e300 V. A
    /// paper-like `k1` on a slow sample rate is the rate's fault, not the gain's: the run
    /// then diverges and [`crate::sim::run::likely_cause`] names the rate, so only a `k1`
    /// beyond the limit at the lab's 5 kHz as well is refused here.
    ///
    /// # Errors
    /// As [`ControllerConfig::validate`], and such a `k1` (named, with the limit).
    pub fn validate_at(&self, sample_rate_hz: f64) -> Result<()> {
        self.validate()?;
        let Some(k1) = self.k1_per_s() else { return Ok(()) };
        let lab_rate = crate::sim::sensor::SensorConfig::encoder().sample_rate_hz;
        // (A rate not given, or not a rate, is the lab's: the sensor's own check names it.)
        let rate = if sample_rate_hz.is_finite() && sample_rate_hz > 0.0 { sample_rate_hz } else { lab_rate };
        let limit = SAMPLED_POLE_LIMIT * rate.max(lab_rate);
        if k1 >= limit {
            let num = crate::error::num;
            return Err(crate::error::Error::invalid(
                "controller.k1_per_s",
                format!(
                    "{} 1/s is faster than a {} Hz loop can follow: k1 Ts must stay below {SAMPLED_POLE_LIMIT} (k1 < {} 1/s here; the paper's is 400)",
                    num(k1),
                    num(rate),
                    num(limit)
                ),
            ));
        }
        Ok(())
    }

    /// Builds the controller.
    ///
    /// # Errors
    /// When a gain or bound is invalid.
    pub fn build(&self, ctx: LoopContext) -> Result<Box<dyn Controller>> {
        self.validate()?;
        Ok(match self {
            ControllerConfig::Pid(g) => Box::new(Pid::new(*g, None, ctx)),
            ControllerConfig::PidFf(g) => Box::new(Pid::new(g.pid, Some(*g), ctx)),
            ControllerConfig::Dcarc(g) => Box::new(Dcarc::new(*g, ArcMode::Dcarc, ctx)),
            ControllerConfig::Drc(g) => Box::new(Dcarc::new(*g, ArcMode::Drc, ctx)),
            ControllerConfig::Ac(g) => Box::new(Dcarc::new(*g, ArcMode::Ac, ctx)),
            ControllerConfig::ArcLugre(g) => Box::new(ArcLugre::new(*g, ctx)),
            ControllerConfig::Steps(s) => Box::new(Steps::new(*s)),
        })
    }
}

/// The error `e = x - yd`, its rate `e'` (as the loop formed it, see
/// [`crate::sim::sensor::ErrorRate`]) and the sliding-like variable `p = e' + k1 e`.
#[inline]
pub fn error_and_p(meas: &Measurement, r: &RefSample, k1_per_s: f64) -> (f64, f64, f64) {
    let e = meas.x_m - r.yd_m;
    let de = meas.e_rate_mps;
    (e, de, de + k1_per_s * e)
}

fn wrong_kind(expected: &str, got: &ControllerConfig) -> Error {
    Error::invalid(
        "controller.type",
        format!("cannot retune a {expected} controller with a {} configuration", got.name()),
    )
}
