//! Where a residual is left, in the data's own coordinates: a band of speeds, a
//! direction, a stretch of the travel, a window of time.
//!
//! Each axis is cut into bins of the moving samples (the fits use those); the bin whose
//! mean-square residual stands highest is grown over its neighbours that stay above
//! half of it, and reported when it stands above the noise floor and holds more than
//! its share of the residual power.
//!
//! [`words`] says where the residual a model leaves sits, in sentences computed from
//! the same fitted samples ([`Signals::moving`]: samples near rest and those a defect of
//! the record spoils are left out, as the fits leave them out) and from the fitted
//! signs and ranges of the candidates that explain it ([`crate::effects::Identified::region_on`]).

use serde::Serialize;

use crate::effects::{Param, Span};
use crate::identify::data::measurement::ForceUnit;
use crate::identify::data::signals::Signals;
use crate::identify::diagnosis::floor::FLOOR_TOLERANCE;
use crate::identify::model::catalogue::EffectKind;

/// An axis of the data a residual can concentrate on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Axis {
    /// Speed `|v|` [m/s].
    Speed,
    /// Direction of motion: `from`/`to` are -1..0 (-x) or 0..1 (+x).
    Direction,
    /// Position \[m\].
    Position,
    /// Time \[s\].
    Time,
}

/// A stretch of one axis where the residual concentrates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Region {
    /// The axis.
    pub axis: Axis,
    /// Start of the stretch (in the axis' unit).
    pub from: f64,
    /// End of the stretch.
    pub to: f64,
    /// Residual RMS inside \[V\].
    pub rms_v: f64,
    /// Share of the residual power inside.
    pub power_share: f64,
    /// Share of the (moving) samples inside.
    pub sample_share: f64,
}

/// Bins per axis (speed uses its own log bands).
const BINS: usize = 20;

/// Speed bands [m/s]: a factor of about 2 apart from 1 mm/s.
const SPEED_EDGES: [f64; 13] = [1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0];

fn grow(
    axis: Axis,
    edges: &[f64],
    ss: &[f64],
    n: &[usize],
    total: (f64, usize),
    floor_v: f64,
) -> Option<Region> {
    let ms = |i: usize| if n[i] > 0 { ss[i] / n[i] as f64 } else { 0.0 };
    let (best, _) =
        (0..ss.len()).filter(|i| n[*i] > 0).map(|i| (i, ms(i))).max_by(|a, b| a.1.total_cmp(&b.1))?;
    let top = ms(best);
    let (mut a, mut b) = (best, best);
    while a > 0 && n[a - 1] > 0 && ms(a - 1) >= 0.5 * top {
        a -= 1;
    }
    while b + 1 < ss.len() && n[b + 1] > 0 && ms(b + 1) >= 0.5 * top {
        b += 1;
    }
    let (s_in, n_in) = (ss[a..=b].iter().sum::<f64>(), n[a..=b].iter().sum::<usize>());
    let power_share = s_in / total.0.max(1e-300);
    let sample_share = n_in as f64 / total.1.max(1) as f64;
    let rms_v = (s_in / n_in.max(1) as f64).sqrt();
    (rms_v > FLOOR_TOLERANCE * floor_v
        && power_share >= 0.1
        && power_share >= 1.5 * sample_share
        && sample_share < 0.7)
        .then_some(Region { axis, from: edges[a], to: edges[b + 1], rms_v, power_share, sample_share })
}

/// The stretches of speed, direction, position and time where `residual` stands above
/// the floor `floor_v` (RMS) and holds more than its share of the power.
pub fn locate(s: &Signals, residual: &[f64], floor_v: f64) -> Vec<Region> {
    let idx: Vec<usize> = (0..s.len().min(residual.len())).filter(|&k| s.moving[k]).collect();
    if idx.is_empty() {
        return Vec::new();
    }
    let total = (idx.iter().map(|&k| residual[k] * residual[k]).sum::<f64>(), idx.len());
    let mut out = Vec::new();
    let mut binned = |axis: Axis, edges: &[f64], bin: &dyn Fn(usize) -> usize| {
        let nb = edges.len() - 1;
        let (mut ss, mut n) = (vec![0.0; nb], vec![0usize; nb]);
        for &k in &idx {
            let b = bin(k).min(nb - 1);
            ss[b] += residual[k] * residual[k];
            n[b] += 1;
        }
        if let Some(r) = grow(axis, edges, &ss, &n, total, floor_v) {
            out.push(r);
        }
    };
    binned(Axis::Speed, &SPEED_EDGES, &|k| {
        SPEED_EDGES.iter().rposition(|e| s.v_mps[k].abs() >= *e).unwrap_or(0)
    });
    binned(Axis::Direction, &[-1.0, 0.0, 1.0], &|k| usize::from(s.v_mps[k] > 0.0));
    let (x0, x1) = idx.iter().fold((f64::MAX, f64::MIN), |(a, b), &k| (a.min(s.x_m[k]), b.max(s.x_m[k])));
    if x1 > x0 {
        let edges: Vec<f64> = (0..=BINS).map(|i| x0 + (x1 - x0) * i as f64 / BINS as f64).collect();
        binned(Axis::Position, &edges, &|k| ((s.x_m[k] - x0) / (x1 - x0) * BINS as f64) as usize);
    }
    let (t0, t1) = (s.t_s[0], s.t_s[s.len() - 1]);
    if t1 > t0 {
        let edges: Vec<f64> = (0..=BINS).map(|i| t0 + (t1 - t0) * i as f64 / BINS as f64).collect();
        binned(Axis::Time, &edges, &|k| ((s.t_s[k] - t0) / (t1 - t0) * BINS as f64) as usize);
    }
    out
}

impl Region {
    /// The region in words, forces in volts.
    pub fn describe(&self) -> String {
        self.describe_in(ForceUnit::Volt)
    }

    /// The region in words, SI units and forces in `unit`.
    pub fn describe_in(&self, unit: ForceUnit) -> String {
        let share = format!(
            "{:.0} % of the residual power in {:.0} % of the fitted (moving) samples, RMS {}",
            100.0 * self.power_share,
            100.0 * self.sample_share,
            unit.format(self.rms_v)
        );
        match self.axis {
            Axis::Speed => {
                format!("speeds {:.1} to {:.1} mm/s: {share}", 1e3 * self.from, 1e3 * self.to.min(1e3))
            }
            Axis::Direction => {
                format!("moving in {}: {share}", if self.from < 0.0 && self.to <= 0.0 { "-x" } else { "+x" })
            }
            Axis::Position => format!("x from {:.1} to {:.1} mm: {share}", 1e3 * self.from, 1e3 * self.to),
            Axis::Time => format!("t from {:.2} to {:.2} s: {share}", self.from, self.to),
        }
    }
}

/// The ranges of the fitted samples of `s` (position, speed), forces in `unit`; `None`
/// when no sample is fitted.
pub fn span(s: &Signals, unit: ForceUnit) -> Option<Span> {
    let idx = (0..s.len()).filter(|&k| s.moving[k]);
    let (x0, x1, v0, v1) = idx.fold((f64::MAX, f64::MIN, f64::MAX, 0.0_f64), |(a, b, c, d), k| {
        let v = s.v_mps[k].abs();
        (a.min(s.x_m[k]), b.max(s.x_m[k]), c.min(v), d.max(v))
    });
    (x1 >= x0).then_some(Span { x_min_m: x0, x_max_m: x1, speed_min_mps: v0, speed_max_mps: v1, unit })
}

/// Speed under which the residual is said to sit "at velocity reversals" [m/s].
pub const REVERSAL_SPEED_MPS: f64 = 0.01;

/// A candidate whose fit explains enough of the residual to be described, with its
/// fitted parameters (chosen by the diagnosis: [`crate::identify::diagnosis::diagnose::explaining`]).
pub type Explaining = (EffectKind, Vec<(Param, f64)>);

/// Where the residual `residual` of a model sits, in words, forces in `unit`: the
/// share at velocity reversals (below [`REVERSAL_SPEED_MPS`]), what each candidate that
/// explains most of it says of it ([`crate::effects::Identified::region_on`] on the fitted ranges),
/// and a correlation with the acceleration. Every share and correlation is taken over
/// the fitted samples ([`Signals::moving`]) only.
pub fn words(s: &Signals, residual: &[f64], explaining: &[Explaining], unit: ForceUnit) -> Vec<String> {
    let idx: Vec<usize> = (0..s.len().min(residual.len())).filter(|&k| s.moving[k]).collect();
    let mut words = Vec::new();
    let Some(on) = span(s, unit) else { return words };
    if let Some(w) = reversal_share(s, residual, &idx) {
        words.push(w);
    }
    for (effect, params) in explaining {
        words.extend(effect.typical().identified().region_on(params, &on));
    }
    let (sa, sr, sar) = idx
        .iter()
        .map(|&k| (s.a_mps2[k], residual[k]))
        .fold((0.0, 0.0, 0.0), |(p, q, w), (a, r)| (p + a * a, q + r * r, w + a * r));
    let ca = sar / (sa * sr).sqrt().max(1e-300);
    if ca.abs() > 0.3 {
        words.push(format!("proportional to acceleration on the fitted samples (correlation {ca:.2})"));
    }
    words.dedup();
    words
}

/// "At velocity reversals" when the fitted samples below [`REVERSAL_SPEED_MPS`] hold at
/// least 30 % of the residual power and twice their share of the samples.
fn reversal_share(s: &Signals, residual: &[f64], idx: &[usize]) -> Option<String> {
    let total = idx.iter().map(|&k| residual[k] * residual[k]).sum::<f64>().max(1e-300);
    let slow: Vec<usize> = idx.iter().copied().filter(|&k| s.v_mps[k].abs() < REVERSAL_SPEED_MPS).collect();
    let power = slow.iter().map(|&k| residual[k] * residual[k]).sum::<f64>() / total;
    let share = slow.len() as f64 / idx.len().max(1) as f64;
    (!slow.is_empty() && power > 2.0 * share && power > 0.3).then(|| {
        format!(
            "at velocity reversals: {:.0} % of the residual power on the fitted samples in the {:.0} % of them below {:.0} mm/s",
            100.0 * power,
            100.0 * share,
            1e3 * REVERSAL_SPEED_MPS
        )
    })
}
