//! What every effect file provides: the [`EffectLaw`] trait and the types it speaks in.

use serde::Serialize;

use crate::error::Result;

use crate::effects::EffectKind;

/// Most linear coefficients one effect has (a periodic force of 8 harmonics has 16).
pub const MAX_THETA: usize = 16;

/// Which part of the plant equation `m x'' = u - f + D` an effect belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Role {
    /// Part of the friction `f` (recorded as `friction`).
    Friction,
    /// Part of the other forces `D` (recorded as `disturbance`).
    Force,
    /// A change of the moving mass: its law is the coefficient of the acceleration.
    Inertia,
    /// A change of the input path (a delay): no force of its own.
    Input,
}

/// What an effect sees of the stage at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time \[s\].
    pub t_s: f64,
    /// Position \[m\].
    pub x_m: f64,
    /// Velocity [m/s].
    pub v_mps: f64,
    /// Motor input acting on the carriage \[V\].
    pub u_v: f64,
}

/// What an effect sees of the plant during one sub-step (the simulator's view).
#[derive(Debug, Clone, Copy)]
pub struct ForceInput {
    /// Time \[s\].
    pub t_s: f64,
    /// Position \[m\].
    pub x_m: f64,
    /// Velocity [m/s].
    pub v_mps: f64,
    /// Motor input actually applied (after saturation and current loop) \[V\].
    pub u_v: f64,
    /// Sub-step length \[s\].
    pub h_s: f64,
    /// `1/h_s` [1/s].
    pub inv_h: f64,
}

impl ForceInput {
    /// The instant the sub-step starts at.
    #[inline]
    pub fn sample(&self) -> Sample {
        Sample { t_s: self.t_s, x_m: self.x_m, v_mps: self.v_mps, u_v: self.u_v }
    }
}

/// Internal state of an effect during a simulation.
#[derive(Debug, Clone)]
pub enum EffectState {
    /// The effect has no state.
    None,
    /// LuGre bristle deflection `z` \[m\].
    Bristle {
        /// Deflection \[m\].
        z_m: f64,
        /// Reciprocals of the model's parameters.
        inverse: crate::effects::lugre::LuGreInverse,
    },
    /// Band-limited noise, drawn once per control sample and held.
    Noise {
        /// The generator.
        source: crate::effects::disturbance::NoiseSource,
        /// The value held over the current sample \[V\].
        value_v: f64,
    },
    /// The commands of the last samples, newest last (an input delay).
    History {
        /// The commands \[V\].
        inputs: std::collections::VecDeque<f64>,
        /// The control period they were given at \[s\].
        sample_period_s: f64,
        /// How many are kept.
        keep: usize,
    },
}

/// One editable parameter of an effect, as the rig panel and `--set` show it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    /// Dotted path inside the effect's JSON (`pitch_m`, `harmonics.0.amplitude`).
    pub key: &'static str,
    /// Short label with the usual symbol (`α1`).
    pub symbol: &'static str,
    /// Unit, forces in volts (`V/(m/s)`, `-` for a pure number).
    pub unit: &'static str,
    /// Lower end of the slider.
    pub min: f64,
    /// Upper end of the slider.
    pub max: f64,
    /// Whether the slider is logarithmic.
    pub log: bool,
    /// One sentence of explanation.
    pub help: &'static str,
}

/// A row of [`Field`]s, written compactly in the effect files.
pub const fn field(
    key: &'static str,
    symbol: &'static str,
    unit: &'static str,
    min: f64,
    max: f64,
    log: bool,
    help: &'static str,
) -> Field {
    Field { key, symbol, unit, min, max, log, help }
}

/// How a quantity scales with the unit of force: `force^power rest`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dimension {
    /// Power of the force unit (0 or 1).
    pub force_power: u8,
    /// The rest of the unit (`" s^2/m"`, `"m"`, `""`).
    pub rest: &'static str,
}

/// A [`Dimension`], written compactly.
pub const fn dim(force_power: u8, rest: &'static str) -> Dimension {
    Dimension { force_power, rest }
}

/// A fitted parameter the identification reports: its name, words and unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    /// Its name in JSON, without a unit (`"cogging_amplitude"`); unique over effects.
    pub name: &'static str,
    /// Its name in words (`"cogging amplitude"`).
    pub label: &'static str,
    /// Its unit, as a power of the force unit times the rest.
    pub dim: Dimension,
    /// For a linear coefficient the fit projects onto a lower bound: the bound and what
    /// a value below it would mean.
    pub lower_bound: Option<(f64, &'static str)>,
}

/// A [`Quantity`] without a bound, written compactly.
pub const fn quantity(name: &'static str, label: &'static str, dim: Dimension) -> Quantity {
    Quantity { name, label, dim, lower_bound: None }
}

/// A [`Quantity`] that may not fall below `bound` (`meaning`: what a value below means).
pub const fn bounded(
    name: &'static str,
    label: &'static str,
    dim: Dimension,
    bound: f64,
    meaning: &'static str,
) -> Quantity {
    Quantity { name, label, dim, lower_bound: Some((bound, meaning)) }
}

/// How the identification finds a candidate's nonlinear parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Search {
    /// No nonlinear parameter: the candidate is linear as it stands.
    None,
    /// One parameter on a logarithmic grid from `lo` to `hi` (`n` points), then golden
    /// section between the best point's neighbours.
    LogGrid {
        /// Lowest value.
        lo: f64,
        /// Highest value.
        hi: f64,
        /// Points of the grid.
        n: usize,
    },
    /// One parameter on a linear grid from `lo` to `hi` (`n` points), then golden
    /// section.
    LinearGrid {
        /// Lowest value.
        lo: f64,
        /// Highest value.
        hi: f64,
        /// Points of the grid.
        n: usize,
    },
    /// A time inside the record (its inner `1 - 2 margin`, `n` points), then golden
    /// section.
    RecordTime {
        /// Share of the record left out at each end.
        margin: f64,
        /// Points of the grid.
        n: usize,
    },
    /// A position period: the peak of the residual's spectrum over position (weighted by
    /// the input when `by_input`), then golden section on the wavenumber.
    Pitch {
        /// Whether the force is proportional to the input (ripple).
        by_input: bool,
    },
    /// A stretch of travel `[start, end]` where a Coulomb-like force differs.
    Stretch,
}

/// An effect that the identification searches for in a residual.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// How it shows in the force residual, in plain words.
    pub signature: &'static str,
    /// How its nonlinear parameters are found.
    pub search: Search,
    /// Whether its regressor columns need the identification filter (nonlinear in the
    /// filtered signals) or are already filtered (linear in them).
    pub filtered: bool,
    /// Base effects it replaces in the model (presliding replaces the Coulomb jump).
    pub replaces: &'static [EffectKind],
    /// How many parameters it fits (linear and nonlinear): the measure of its
    /// assumptions when two candidates explain the same residual.
    pub parameter_count: usize,
    /// Its place in the report and in tie-breaks (lower first).
    pub rank: u8,
    /// Look-alikes: the experiment that tells this effect from another when both explain
    /// much the same residual (a pair is written in one of its two files).
    pub lookalikes: &'static [(EffectKind, &'static str)],
}

/// What an effect is, in one place: words, role, parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spec {
    /// Its name on the page (`"Cogging"`).
    pub title: &'static str,
    /// Plain-language physics, for the rig panel and the diagnosis.
    pub physics: &'static str,
    /// Which part of the plant equation it belongs to.
    pub role: Role,
    /// Its editable parameters.
    pub fields: &'static [Field],
    /// Its candidate form, when the identification searches for it.
    pub candidate: Option<Candidate>,
}

/// The force law of one effect, on the input side of the plant equation:
/// `u = m a + sum over effects of phi(state) . theta`, so friction's law is the
/// friction force itself and a force `F` along +x on the carriage has the law `-F`.
///
/// `theta` are the effect's linear coefficients, `phi` its regressors at an instant;
/// the effect's other fields (a pitch, a Stribeck velocity, a stretch, a time) are its
/// nonlinear fields. The simulator evaluates `phi . theta` at every sub-step; the
/// identification takes `phi` over a record as its regressor columns and fits `theta`
/// by least squares. Effects with a state (LuGre bristles, noise, a delay line)
/// override the simulator's step.
pub trait EffectLaw: Sized + Clone + PartialEq + std::fmt::Debug {
    /// What the effect is.
    const SPEC: Spec;

    /// A typical instance, as the page and `--set` insert it.
    fn typical() -> Self;

    /// Checks every parameter.
    ///
    /// # Errors
    /// When a parameter is not finite or out of its range; the error names
    /// `field.<parameter>`.
    fn validate(&self, field: &str) -> Result<()>;

    /// Number of linear coefficients.
    fn theta_len(&self) -> usize;

    /// The linear coefficients of this instance, given the stage's own mass
    /// [V s^2/m] (for effects that scale with it).
    fn theta(&self, mass: f64, theta: &mut [f64]);

    /// The regressors at one instant (for [`Role::Inertia`] the coefficients of the
    /// acceleration).
    fn phi(&self, s: &Sample, phi: &mut [f64]);

    /// The instance whose linear coefficients are `theta` (a fit's), nonlinear fields
    /// kept; the stage's mass is `mass`.
    fn with_theta(&self, theta: &[f64], mass: f64) -> Self;

    /// The state a simulation starts with.
    fn initial_state(&self, _sample_period_s: f64) -> EffectState {
        EffectState::None
    }

    /// Once per control sample, before its sub-steps (noise is drawn here).
    fn begin_sample(&self, _state: &mut EffectState, _u_cmd_v: f64) {}

    /// The input-side force over one sub-step \[V\], advancing the state; `theta` as
    /// prepared by [`EffectLaw::theta`]. The default evaluates `phi . theta`.
    #[inline]
    fn step(&self, _state: &mut EffectState, inp: &ForceInput, theta: &[f64]) -> f64 {
        law_value(self, &inp.sample(), theta)
    }

    /// The input this effect puts on the motor in place of the command (a delay line);
    /// `None` for an effect that does not act on the input.
    fn input(&self, _state: &EffectState, _u_cmd_v: f64) -> Option<f64> {
        None
    }

    /// The steepest the force gets with velocity [V s/m] and with position [V/m]: what
    /// limits the simulator's explicit sub-step.
    fn stiffness(&self, _theta: &[f64]) -> (f64, f64) {
        (0.0, 0.0)
    }
}

/// `phi(s) . theta` of a law \[V\] (or the extra mass of a [`Role::Inertia`] law).
#[inline]
pub fn law_value<L: EffectLaw>(law: &L, s: &Sample, theta: &[f64]) -> f64 {
    let mut phi = [0.0; MAX_THETA];
    let n = theta.len().min(MAX_THETA);
    law.phi(s, &mut phi[..n]);
    let mut sum = 0.0;
    for (p, t) in phi[..n].iter().zip(theta) {
        sum += p * t;
    }
    sum
}

/// A record as the identification sees it: filtered signals on a uniform grid, for the
/// regressor columns of [`Identified::columns`].
#[derive(Debug, Clone, Copy)]
pub struct Record<'a> {
    /// Time \[s\].
    pub t_s: &'a [f64],
    /// Filtered position \[m\].
    pub x_m: &'a [f64],
    /// Velocity [m/s].
    pub v_mps: &'a [f64],
    /// Acceleration [m/s^2].
    pub a_mps2: &'a [f64],
    /// Acceleration of the position as measured, by the same differences [m/s^2]: what
    /// an inertia effect's coefficient multiplies before the identification filter.
    pub a_raw_mps2: &'a [f64],
    /// The input as measured (a force proportional to it is filtered afterwards) \[V\].
    pub u_v: &'a [f64],
    /// The identification's smooth sign of the velocity, `tanh(v / eps)` with its
    /// [`crate::effects::coulomb::IDENTIFICATION_SIGN`].
    pub sign: &'a [f64],
}

impl Record<'_> {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// The instant of sample `k` (its input as measured).
    #[inline]
    pub fn sample(&self, k: usize) -> Sample {
        Sample { t_s: self.t_s[k], x_m: self.x_m[k], v_mps: self.v_mps[k], u_v: self.u_v[k] }
    }
}

/// `phi` of a law at every sample of a record, appended to `cols` as `theta_len` columns
/// (for an inertia law, times the acceleration): the regressor columns of a law as it
/// stands, which an effect may compute faster but never differently.
pub fn phi_columns<L: EffectLaw>(law: &L, r: &Record<'_>, cols: &mut Vec<Vec<f64>>) {
    let n = law.theta_len();
    let from = cols.len();
    cols.extend((0..n).map(|_| Vec::with_capacity(r.len())));
    let mut phi = [0.0; MAX_THETA];
    let inertia = L::SPEC.role == Role::Inertia;
    for k in 0..r.len() {
        law.phi(&r.sample(k), &mut phi[..n]);
        // An inertia effect's coefficient may change in time (a payload): the column is
        // the coefficient times the measured acceleration, filtered afterwards (its
        // candidate is `filtered`), so it is filtered with the acceleration it multiplies
        // as the input is; times the filtered acceleration it would smear the change.
        let scale = if inertia { r.a_raw_mps2[k] } else { 1.0 };
        for (c, p) in cols[from..].iter_mut().zip(&phi[..n]) {
            c.push(if inertia { p * scale } else { *p });
        }
    }
}

/// A fitted parameter: a quantity of an effect or of the base model. Ordered and
/// compared by its name, serialised as its name (the unit travels beside it).
#[derive(Debug, Clone, Copy)]
pub struct Param(pub &'static Quantity);

impl Param {
    /// The stage's moving mass `m = M / kf`, the base model's inertia.
    pub const MASS: Param = Param(&MASS);

    /// Its name in JSON (`"cogging_amplitude"`).
    pub const fn key(self) -> &'static str {
        self.0.name
    }

    /// Its name in words (`"cogging amplitude"`).
    pub const fn label(self) -> &'static str {
        self.0.label
    }

    /// Its unit, as a power of the force unit times the rest.
    pub const fn dimension(self) -> Dimension {
        self.0.dim
    }

    /// The lower bound a linear coefficient is projected onto, with what a value below
    /// it would mean; `None` for a coefficient of free sign.
    pub const fn lower_bound(self) -> Option<(f64, &'static str)> {
        self.0.lower_bound
    }

    /// Its unit with force in `force_unit` (`"V s^2/m"` for the mass when forces are in
    /// volts, `"kg"` when they are in newtons: N s^2/m is a kilogram); empty for a pure
    /// number.
    pub fn unit(self, force_unit: &str) -> String {
        let d = self.0.dim;
        match (d.force_power, d.rest) {
            (0, rest) => rest.to_string(),
            (1, " s^2/m") if force_unit == "N" => "kg".to_string(),
            (_, rest) => format!("{force_unit}{rest}"),
        }
    }
}

impl PartialEq for Param {
    fn eq(&self, other: &Self) -> bool {
        self.0.name == other.0.name
    }
}
impl Eq for Param {}
impl PartialOrd for Param {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Param {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.name.cmp(other.0.name)
    }
}
impl std::hash::Hash for Param {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.0.name.hash(state);
    }
}
impl std::fmt::Display for Param {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.0.name)
    }
}
impl Serialize for Param {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.0.name)
    }
}

/// The stage's moving mass, the base model's inertia.
pub const MASS: Quantity = quantity("mass", "mass", dim(1, " s^2/m"));

/// The base model's fitted values an effect's report may need (its friction levels by
/// direction, a mass ratio).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Base {
    /// Moving mass [V s^2/m].
    pub mass: f64,
    /// Viscous coefficient [V s/m].
    pub viscous: f64,
    /// Coulomb level \[V\].
    pub coulomb: f64,
}

/// What the record shows of the time of a change (for a payload's interval of times).
pub trait TimeWindow {
    /// The earliest and latest times a change at `t_s` may have happened at, as far as
    /// the record's accelerations show.
    fn interval(&self, t_s: f64) -> (f64, f64);

    /// The lowest and highest position of the fitted samples \[m\]; `None` when the
    /// record does not say (a report then prints no value that needs it, such as a
    /// spring's rest position).
    fn travelled_m(&self) -> Option<(f64, f64)> {
        None
    }
}

/// A fitted parameter outside its physical range.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Violation {
    /// The parameter.
    pub param: Param,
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

impl Violation {
    /// A derived parameter outside its range (not projected).
    pub fn derived(param: Param, value: f64, range: &'static str, meaning: &'static str) -> Self {
        Violation { param, value, range, meaning, projected: false }
    }
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} = {:.4} is outside {} ({})", self.param.label(), self.value, self.range, self.meaning)?;
        if self.projected {
            write!(f, "; held at the bound")?;
        }
        Ok(())
    }
}

/// The identification's side of an effect: its regressor columns over a record, its
/// searched (nonlinear) values, and what a fit of it reports.
pub trait Identified {
    /// Appends the regressor columns over `r` (before the identification filter), one
    /// per linear coefficient: [`phi_columns`], or a faster evaluation of the same `phi`.
    fn columns(&self, r: &Record<'_>, cols: &mut Vec<Vec<f64>>);

    /// The quantity of each linear coefficient, in the order of `theta`.
    fn coefficients(&self) -> &'static [Quantity];

    /// The values its search sets (its nonlinear fields), with their quantities.
    fn searched(&self) -> Vec<(Param, f64)>;

    /// The same effect with the searched values `values` (in the order of
    /// [`Identified::searched`]).
    fn with_searched(&self, values: &[f64]) -> crate::effects::Effect;

    /// The parameters a candidate of it shows, in order, given its fitted `theta`, the
    /// base model's values and the record's time window (a fit reports these, its
    /// coefficients and its searched values); with every derived parameter outside its
    /// physical range.
    fn report(
        &self,
        theta: &[f64],
        base: &Base,
        window: &dyn TimeWindow,
    ) -> (Vec<(Param, f64)>, Vec<Violation>);

    /// Where a residual this effect explains concentrates, in words, from its reported
    /// parameters alone (`None` when nothing is worth saying). The words follow the
    /// fitted signs; without the data's ranges no value is printed that only the data
    /// can judge (a spring's rest position): see [`Identified::region_on`].
    fn region(&self, params: &[(Param, f64)]) -> Option<String>;

    /// [`Identified::region`] judged on the fitted samples' ranges `on` (travel,
    /// speeds, times): a value outside them, or outside its physical range, is not
    /// printed as a value but said as what it is on this data.
    fn region_on(&self, params: &[(Param, f64)], on: &Span) -> Option<String> {
        let _ = on;
        self.region(params)
    }

    /// An input delay beyond the zero-order hold \[s\], for an effect that shifts the
    /// input instead of adding columns.
    fn input_delay_s(&self) -> Option<f64> {
        None
    }
}

/// The ranges of the fitted (moving) samples of a record, which the words about a
/// fitted effect are judged on ([`Identified::region_on`]), and the unit its forces are
/// printed in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    /// Lowest position of the fitted samples \[m\].
    pub x_min_m: f64,
    /// Highest position of the fitted samples \[m\].
    pub x_max_m: f64,
    /// Lowest speed `|v|` of the fitted samples [m/s].
    pub speed_min_mps: f64,
    /// Highest speed `|v|` of the fitted samples [m/s].
    pub speed_max_mps: f64,
    /// The data's force unit (forces are printed in it).
    pub unit: crate::identify::data::measurement::ForceUnit,
}

/// How far outside the travelled range a position may lie and still be printed as a
/// position on it (a spring's rest): a quarter of the range on either side.
pub const NEAR_TRAVEL: f64 = 0.25;

impl Span {
    /// The travelled range `x_max - x_min` \[m\].
    pub fn travel_m(&self) -> f64 {
        self.x_max_m - self.x_min_m
    }

    /// The centre of the travelled range \[m\].
    pub fn centre_m(&self) -> f64 {
        0.5 * (self.x_min_m + self.x_max_m)
    }

    /// True when `x_m` lies within the travelled range widened by [`NEAR_TRAVEL`] of it
    /// on each side.
    pub fn near_travel(&self, x_m: f64) -> bool {
        let pad = NEAR_TRAVEL * self.travel_m();
        x_m.is_finite() && x_m >= self.x_min_m - pad && x_m <= self.x_max_m + pad
    }
}

/// The value of `p` in a report, if present.
pub fn value_of(params: &[(Param, f64)], p: &Quantity) -> Option<f64> {
    params.iter().find(|(q, _)| q.0.name == p.name).map(|(_, v)| *v)
}
