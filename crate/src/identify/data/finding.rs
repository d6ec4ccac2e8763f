//! What the checks before fitting can find in a record ([`Finding`]: each one cause,
//! with the figure that gave it away and the fix), and the plausibility bounds they
//! use. The checks themselves are in [`crate::identify::data::sanity`].

use std::fmt;

use crate::error::{num, Error};

/// Fastest carriage speed read as metres per second [m/s]: faster suggests millimetres.
pub const MAX_SPEED_MPS: f64 = 20.0;
/// Largest carriage acceleration read as metres [m/s^2] (about 100 g): larger suggests
/// millimetres.
pub const MAX_ACCEL_MPS2: f64 = 1000.0;
/// Coarsest position quantum read as metres \[m\] (0.1 mm; linear encoders resolve
/// 0.01-5 um): coarser suggests millimetres.
pub const MAX_QUANTUM_M: f64 = 1e-4;
/// Largest command of an amplifier \[V\] when the force is in volts (they take +-10 V,
/// some up to +-50 V): more suggests millivolts.
pub const MAX_COMMAND_V: f64 = 50.0;

/// Smallest peak |u| of a record in volts \[V\]: 10 mV, 0.1 % of an amplifier's
/// +-10 V and about 33 steps of a 16-bit converter over it, near the millivolt of noise
/// an analogue command line picks up: no drive is run that far down its range (the
/// paper's slowest run, 0.2 mm/s, peaks above 0.1 V).
pub const MIN_COMMAND_PEAK_V: f64 = 1e-2;
/// Largest settled presliding displacement \[m\]: bristles deflect by micrometres
/// (the paper's 0.2 V on 7000 V/m is 30 um), so more suggests millimetres.
pub const MAX_PRESLIDING_M: f64 = 5e-4;
/// Largest input of a presliding staircase that still settles, with the force in volts
/// \[V\]: a friction above an amplifier's +-10 V could never be overcome.
pub const MAX_PRESLIDING_INPUT_V: f64 = 10.0;
/// Smallest input step a staircase is taken to apply \[V\] (0.1 mV): a smaller level is
/// read as a position in the u column.
pub(crate) const MIN_STEP_INPUT_V: f64 = 1e-4;
/// The base model must explain at least this share of the input's spread [%]; less
/// means u does not follow the motion as read.
pub const MIN_BASE_FIT_PERCENT: f64 = 10.0;
/// A fitted force counts as evidence of a sign when its RMS is at least this fraction
/// of the input's RMS spread (a mass that a record without acceleration cannot pin down
/// is not read as negative).
pub(crate) const SIGNIFICANT_SHARE: f64 = 0.1;
/// Net negative work of the input, as a share of its gross work, that reads as a
/// flipped sign.
pub(crate) const NEGATIVE_WORK_SHARE: f64 = 0.05;
/// Smallest meaningful position range \[m\]: below, x is taken as constant.
pub(crate) const STILL_POSITION_M: f64 = 1e-9;

/// One reason a measurement cannot be read by the model as it stands.
#[derive(Debug, Clone, PartialEq)]
pub enum Finding {
    /// The input is constant: nothing for the model to explain.
    InputStill {
        /// The constant value (its first sample) \[V\] or \[N\].
        value: f64,
        /// Number of samples.
        samples: usize,
    },
    /// The position is constant.
    PositionStill {
        /// The constant value \[m\].
        value_m: f64,
        /// Range of the input over the record \[V\] or \[N\].
        input_range: f64,
    },
    /// The base model explains next to nothing of the input: u and x unrelated as read.
    InputUnrelated {
        /// Share of the input's spread the base model explains [%].
        fit_percent: f64,
    },
    /// The record reads as the model expects once u and x trade places.
    Swapped {
        /// Share of the input's spread the base model explains with u and x swapped [%].
        fit_percent: f64,
    },
    /// The input did net negative work on the carriage and the base fit gives a
    /// negative mass or friction: x has the wrong sign relative to u.
    AgainstTheModel {
        /// Net work of the input over the record as a share of its gross work,
        /// `sum u v / sum |u v|` (friction only takes energy out: positive for a record
        /// read the right way round).
        work_share: f64,
        /// Unconstrained least-squares mass [V s^2/m].
        mass: f64,
        /// Unconstrained viscous coefficient [V s/m].
        viscous: f64,
        /// Unconstrained Coulomb level \[V\].
        coulomb: f64,
    },
    /// The motion is too fast for metres: x is likely in millimetres.
    PositionInMillimetres {
        /// Travelled range as read \[m\].
        travel_m: f64,
        /// Peak speed as read [m/s].
        peak_speed_mps: f64,
        /// Peak acceleration as read [m/s^2].
        peak_accel_mps2: f64,
        /// Encoder quantum as read \[m\], for a quantised record.
        quantum_m: Option<f64>,
    },
    /// The input is too large for an amplifier command in volts: likely millivolts.
    InputInMillivolts {
        /// Largest |u| as read \[V\].
        peak_v: f64,
    },
    /// A command in volts too small for any drive: a header's unit (`u [mV]`) over
    /// numbers that are volts.
    InputTooSmallForVolts {
        /// Largest |u| as read, the header's unit applied \[V\].
        peak_v: f64,
    },
    /// The sample rate as read is too slow for the identification filter.
    SampleRateTooLow {
        /// Sample rate as read \[Hz\].
        rate_hz: f64,
        /// The filter's cut-off \[Hz\].
        cutoff_hz: f64,
    },
    /// In a step record, the carriage settled against the push at most levels.
    StepsAgainstInput {
        /// Levels with a visible displacement.
        visible: usize,
        /// Of them, those displaced against the sign of their input.
        against: usize,
        /// A displacement against its input \[m\] and the input \[V\].
        example: (f64, f64),
    },
    /// In a step record, a settled displacement too large for presliding.
    StepsTooFar {
        /// Largest settled displacement as read \[m\].
        largest_m: f64,
        /// The input of that level \[V\].
        u_v: f64,
    },
    /// In a step record, levels that settle at inputs no amplifier gives.
    StepsInputTooLarge {
        /// Largest settled input as read \[V\].
        top_v: f64,
    },
}

impl Finding {
    /// The column (or setting) the finding is about, as errors name places.
    pub fn field(&self) -> &'static str {
        match self {
            Finding::InputStill { .. }
            | Finding::InputInMillivolts { .. }
            | Finding::InputTooSmallForVolts { .. }
            | Finding::StepsInputTooLarge { .. } => "data.u",
            Finding::PositionStill { .. }
            | Finding::PositionInMillimetres { .. }
            | Finding::StepsTooFar { .. }
            | Finding::StepsAgainstInput { .. } => "data.x",
            Finding::InputUnrelated { .. } | Finding::AgainstTheModel { .. } | Finding::Swapped { .. } => {
                "data (u and x)"
            }
            Finding::SampleRateTooLow { .. } => "data.t",
        }
    }

    /// The message: what the data looks like, the figure that shows it, what to do.
    pub fn message(&self) -> String {
        match self {
            Finding::InputStill { value, samples } => format!(
                "u does not move: it is {} over all {samples} samples, so there is no force for the model to \
                 explain (every effect would \"explain\" all of nothing); is u the motor command (the right \
                 column, a channel that was recorded)?",
                num(*value)
            ),
            Finding::PositionStill { value_m, input_range } => format!(
                "x does not move: it is {} m over the whole record while u spans {}; is x the measured \
                 position (the right column, an encoder that was read)?",
                num(*value_m),
                num(*input_range)
            ),
            Finding::InputUnrelated { fit_percent } => format!(
                "the data is not what the model reads: mass, viscous and Coulomb friction explain only {:.1} % \
                 of u (a stage the model fits gives 90 % and more), so u does not follow the motion of x as \
                 read; are u and x swapped, or is one of them another signal?",
                fit_percent.max(0.0)
            ),
            Finding::Swapped { fit_percent } => format!(
                "the data is not what the model reads: u and x look swapped. As given, the motion does not \
                 explain the input; with the two columns traded, mass, viscous and Coulomb friction explain \
                 {:.1} % of it with a positive mass. Swap the u and x columns (or their header names)",
                fit_percent
            ),
            Finding::AgainstTheModel { work_share, mass, viscous, coulomb } => {
                let mut neg = Vec::new();
                if *mass < 0.0 {
                    neg.push(format!("mass {} V s^2/m", num(*mass)));
                }
                if *coulomb < 0.0 {
                    neg.push(format!("Coulomb friction {} V", num(*coulomb)));
                }
                if *viscous < 0.0 {
                    neg.push(format!("viscous friction {} V s/m", num(*viscous)));
                }
                format!(
                    "the data is not what the model reads: as read, the input did net negative work on the \
                     carriage ({:.0} % of its gross work), while friction can only take energy out, and u = m a + \
                     B v + Fc sgn(v) fitted to it gives a negative {}: a force that pushes along the motion instead \
                     of resisting it. Is the sign of x flipped (x counts the other way than u pushes: negate x, or \
                     u), or are u and x swapped?",
                    100.0 * work_share,
                    neg.join(", a negative ")
                )
            }
            Finding::PositionInMillimetres { travel_m, peak_speed_mps, peak_accel_mps2, quantum_m } => {
                let mut seen = vec![format!("travel {} m", num(*travel_m))];
                if *peak_speed_mps > MAX_SPEED_MPS {
                    seen.push(format!("speed up to {} m/s (a linear-motor stage stays below {MAX_SPEED_MPS} m/s)", num(*peak_speed_mps)));
                }
                if *peak_accel_mps2 > MAX_ACCEL_MPS2 {
                    seen.push(format!(
                        "acceleration up to {} m/s^2 (a stage stays below {MAX_ACCEL_MPS2} m/s^2)",
                        num(*peak_accel_mps2)
                    ));
                }
                if let Some(q) = quantum_m.filter(|q| *q > MAX_QUANTUM_M) {
                    seen.push(format!("an encoder quantum of {} m (linear encoders resolve micrometres)", num(q)));
                }
                let motion_fits_metres = *peak_speed_mps <= MAX_SPEED_MPS && *peak_accel_mps2 <= MAX_ACCEL_MPS2;
                if motion_fits_metres {
                    // Only the quantum gives it away: a coarse encoder reads the same.
                    return format!(
                        "x steps too coarsely for this identification: {}. Either x is in millimetres (a travel of \
                         {} mm: name the column `x [mm]`), or the encoder resolves only {} mm, too coarse to \
                         differentiate into a velocity and an acceleration (log a finer encoder, or interpolated \
                         counts)",
                        seen.join(", "),
                        num(*travel_m),
                        num(quantum_m.unwrap_or(0.0) * 1e3)
                    );
                }
                format!(
                    "x looks like millimetres, not metres: {}. In millimetres that is a travel of {} mm at up to {} \
                     m/s. Give x in metres, or name the column `x [mm]`",
                    seen.join(", "),
                    num(*travel_m),
                    num(peak_speed_mps * 1e-3)
                )
            }
            Finding::InputInMillivolts { peak_v } => format!(
                "u looks like millivolts, not volts: |u| reaches {} V, and an amplifier takes +-10 V (at most \
                 +-{MAX_COMMAND_V} V). Give u in volts, or name the column `u [mV]` (or `u [N]` if it is a \
                 force in newtons)",
                num(*peak_v)
            ),
            Finding::InputTooSmallForVolts { peak_v } => format!(
                "u is too small for volts of motor command: |u| peaks at {} mV as read (the header's unit \
                 applied), below {} mV, which is {:.0} steps of a 16-bit converter over +-10 V; no drive is \
                 commanded that finely. If the numbers are volts, name the column `u [V]` (a header `u [mV]` \
                 divides them by 1000); if u is a force, `u [N]`",
                num(*peak_v * 1e3),
                num(MIN_COMMAND_PEAK_V * 1e3),
                MIN_COMMAND_PEAK_V / (20.0 / 65536.0)
            ),
            Finding::SampleRateTooLow { rate_hz, cutoff_hz } => format!(
                "the data is sampled at {} Hz as read (t steps by {} s): too slow for the identification filter's \
                 {} Hz cut-off, which must stay below 0.45 of the sample rate ({} Hz here). If t is in \
                 milliseconds (a {} kHz record), give it in seconds (or name the column `t [ms]`); if the rate \
                 is right, set a lower cut-off with --cutoff-hz (below {} Hz)",
                num(*rate_hz),
                num(1.0 / rate_hz),
                num(*cutoff_hz),
                num(0.45 * rate_hz),
                num(*rate_hz),
                num(0.45 * rate_hz)
            ),
            Finding::StepsAgainstInput { visible, against, example } => format!(
                "the data is not what the model reads: at {against} of {visible} input levels the carriage \
                 settled against the push (x moved {} um under u = {} V); a presliding spring gives way in the \
                 direction of the force. Is the sign of x flipped (negate x, or u), or are u and x swapped?",
                num(example.0 * 1e6),
                num(example.1)
            ),
            Finding::StepsTooFar { largest_m, u_v } if u_v.abs() < MIN_STEP_INPUT_V => format!(
                "the data is not what the model reads: a level of u = {} V, smaller than any amplifier command, \
                 held x {} m away: u holds positions and x the input staircase; are u and x swapped?",
                num(*u_v),
                num(*largest_m)
            ),
            Finding::StepsTooFar { largest_m, u_v } => format!(
                "x looks like millimetres, not metres: a level (u = {} V) settled {} m away, and presliding \
                 displacements are micrometres (at most about {} mm); read in millimetres it is {} um. Give x \
                 in metres, or name the column `x [mm]`; if it really moved that far, the carriage slipped and \
                 the record is not a presliding staircase",
                num(*u_v),
                num(*largest_m),
                num(MAX_PRESLIDING_M * 1e3),
                num(largest_m * 1e3)
            ),
            Finding::StepsInputTooLarge { top_v } => format!(
                "u looks like millivolts, not volts: the carriage still settled at |u| = {} V, a friction above \
                 an amplifier's +-{MAX_PRESLIDING_INPUT_V} V that it could never overcome; read in millivolts it \
                 is {} V. Give u in volts, or name the column `u [mV]` (or `u [N]` if it is a force in newtons)",
                num(*top_v),
                num(top_v * 1e-3)
            ),
        }
    }

    /// The finding as the crate's error.
    pub fn to_error(&self) -> Error {
        Error::invalid(self.field(), self.message())
    }
}

impl fmt::Display for Finding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field(), self.message())
    }
}
