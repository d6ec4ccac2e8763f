//! The presliding experiment read back (the paper's Fig. 2): a carriage at rest under a
//! staircase of constant inputs. Below break-away, LuGre bristles act as a spring: each
//! level settles at a displacement `x = u / sigma0` from where the input was zero. A
//! static friction model has no spring; with a smoothed sign it creeps instead (the
//! velocity where `Af Sf(v) = u`), and ideal stiction would not move at all.
//!
//! The bristles also slip as they load (`dz/dx = 1 - sigma0 z / g`), so the settled
//! displacement grows faster than linearly towards break-away. Loading from rest
//! (`z = 0`) to a rest at `sigma0 z = u` gives the virgin presliding curve
//!
//! ```text
//! x(u) = -(g / sigma0) ln(1 - |u| / g) sgn(u)       (-> u / sigma0 for |u| << g)
//! ```
//!
//! The analysis cuts the record into levels of constant `u`, takes each level's settled
//! position (the mean of its last fifth) against the preceding zero level, tests whether
//! it settled (how far it still moved over its last half), fits `sigma0` (the initial
//! stiffness) and `g` (the friction level the curve bends towards) to the settled
//! levels, and names the break-away level in each direction (the first that did not
//! settle).

use serde::Serialize;

use crate::error::{num, Error, Result};
use crate::identify::data::measurement::Measurement;
use crate::identify::data::sanity;
use crate::identify::data::sanity::LevelReading;

/// Shortest level analysed \[samples\]: 20 ms at 5 kHz.
const MIN_LEVEL_SAMPLES: usize = 100;
/// A level has settled when it moved over its last half less than this fraction of its
/// displacement (plus the noise allowance).
const SETTLE_FRACTION: f64 = 0.1;
/// Settled levels needed for a stiffness fit.
const MIN_SETTLED: usize = 3;

/// One level of constant input.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepLevel {
    /// Start and end time of the level \[s\].
    pub t0_s: f64,
    /// End time \[s\].
    pub t1_s: f64,
    /// Input \[V\].
    pub u_v: f64,
    /// Settled position minus that of the preceding zero-input level \[m\].
    pub displacement_m: f64,
    /// How far the carriage still moved over the level's last half \[m\].
    pub late_motion_m: f64,
    /// Whether it came to rest (late motion within `SETTLE_FRACTION` of the displacement).
    pub settled: bool,
}

/// What the staircase shows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepReport {
    /// Every level of constant input, in time order.
    pub levels: Vec<StepLevel>,
    /// Position noise at rest (standard deviation over the zero levels' last fifths) \[m\].
    pub noise_m: f64,
    /// Bristle stiffness, the initial slope of the presliding curve [V/m].
    pub sigma0_v_per_m: Option<f64>,
    /// Friction level `g` the curve bends towards \[V\] (`None`: no curvature seen, the
    /// levels stayed far below it).
    pub friction_level_v: Option<f64>,
    /// Fraction of the settled displacements' variance (about zero) the curve explains.
    pub linearity_r2: Option<f64>,
    /// First level that did not settle, in +x and in -x \[V\] (`None`: all settled).
    pub breakaway_v: [Option<f64>; 2],
    /// `presliding` (a spring), `creep` (no spring, keeps moving), `stuck` (no motion),
    /// or `drift` (it moves at zero input: a constant force acts).
    pub verdict: String,
    /// The finding in words.
    pub summary: String,
}

fn mean(xs: &[f64]) -> f64 {
    xs.iter().sum::<f64>() / xs.len().max(1) as f64
}

fn std_dev(xs: &[f64]) -> f64 {
    let m = mean(xs);
    (xs.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / xs.len().max(1) as f64).sqrt()
}

/// Levels of constant input `[start, end)` at least `MIN_LEVEL_SAMPLES` long.
fn levels(u: &[f64]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = 0;
    for k in 1..=u.len() {
        if k == u.len() || (u[k] - u[start]).abs() > 1e-9 * (1.0 + u[start].abs()) {
            if k - start >= MIN_LEVEL_SAMPLES {
                out.push((start, k));
            }
            start = k;
        }
    }
    out
}

/// Reads a presliding staircase, u being an amplifier command in volts
/// ([`analyse_steps_with`] for u in other units).
///
/// # Errors
/// As [`analyse_steps_with`].
pub fn analyse_steps(m: &Measurement) -> Result<StepReport> {
    analyse_steps_with(m, true)
}

/// Reads a presliding staircase; `force_in_volts`: u is an amplifier command in volts
/// (false when the file declares newtons, which lifts the checks of its range).
///
/// # Errors
/// When the record holds no zero-input level followed by non-zero levels (not a step
/// experiment), naming what is missing; when the levels contradict a presliding
/// reading ([`sanity::check_steps`]: x against u, displacements of millimetres, inputs
/// beyond an amplifier's range); and when displacements show above the noise but too
/// few levels settled to read a stiffness from them (a record cut short).
pub fn analyse_steps_with(m: &Measurement, force_in_volts: bool) -> Result<StepReport> {
    let spans = levels(&m.u_v);
    if !spans.iter().any(|&(a, _)| m.u_v[a] == 0.0) || !spans.iter().any(|&(a, _)| m.u_v[a] != 0.0) {
        return Err(Error::invalid(
            "data.u",
            format!(
                "not a step experiment: needs levels of constant input (>= {MIN_LEVEL_SAMPLES} samples each), \
                 zero ones and non-zero ones; found {} levels",
                spans.len()
            ),
        ));
    }
    let tail = |a: usize, b: usize| &m.x_m[b - (b - a) / 5..b];
    // The noise from sample-to-sample differences (std / sqrt 2): blind to a slow drift.
    let rest_noise: Vec<f64> = spans
        .iter()
        .filter(|&&(a, _)| m.u_v[a] == 0.0)
        .map(|&(a, b)| {
            let d: Vec<f64> = tail(a, b).windows(2).map(|w| w[1] - w[0]).collect();
            std_dev(&d) / std::f64::consts::SQRT_2
        })
        .collect();
    let noise_m = mean(&rest_noise);
    let allowance = 4.0 * noise_m;
    let mut out = Vec::new();
    let mut reference: Option<f64> = None;
    for &(a, b) in &spans {
        let settled_x = mean(tail(a, b));
        let u = m.u_v[a];
        if u == 0.0 {
            reference = Some(settled_x);
        }
        let Some(x0) = reference else { continue };
        let half = a + (b - a) / 2;
        let q = (b - half) / 4;
        let late = mean(&m.x_m[b - q..b]) - mean(&m.x_m[half..half + q]);
        let d = settled_x - x0;
        out.push(StepLevel {
            t0_s: m.t_s[a],
            t1_s: m.t_s[b - 1],
            u_v: u,
            displacement_m: d,
            late_motion_m: late,
            settled: late.abs() <= SETTLE_FRACTION * d.abs() + allowance,
        });
    }
    let moving: Vec<&StepLevel> = out.iter().filter(|l| l.u_v != 0.0).collect();
    let settled: Vec<&&StepLevel> = moving.iter().filter(|l| l.settled).collect();
    // Break-away: the first level that did not settle after smaller ones that did with
    // a visible displacement (a rig that never settles has no break-away to name).
    let breakaway = |sign: f64| {
        let mut dir: Vec<&&StepLevel> = moving.iter().filter(|l| l.u_v * sign > 0.0).collect();
        dir.sort_by(|p, q| p.u_v.abs().total_cmp(&q.u_v.abs()));
        let first = dir.iter().position(|l| !l.settled)?;
        dir[..first].iter().any(|l| l.displacement_m.abs() > allowance).then(|| dir[first].u_v)
    };
    let breakaway_v = [breakaway(1.0), breakaway(-1.0)];
    let visible = settled.iter().filter(|l| l.displacement_m.abs() > allowance).count();
    let (mut sigma0, mut level, mut r2) = (None, None, None);
    if settled.len() >= MIN_SETTLED && visible >= MIN_SETTLED {
        let pairs: Vec<(f64, f64)> = settled.iter().map(|l| (l.u_v, l.displacement_m)).collect();
        if let Some(fit) = fit_presliding_curve(&pairs) {
            sigma0 = Some(fit.0);
            level = fit.1;
            r2 = Some(fit.2);
        }
    }
    let top = moving.iter().map(|l| l.u_v.abs()).fold(0.0, f64::max);
    // Motion at zero input before any step (later zero levels may still be relaxing
    // from the last step): a constant force acts on the carriage.
    let drift_at_rest = out.first().is_some_and(|l| l.u_v == 0.0 && l.late_motion_m.abs() > allowance + 1e-7);
    if !drift_at_rest {
        let readings: Vec<LevelReading> = moving
            .iter()
            .map(|l| LevelReading { u_v: l.u_v, displacement_m: l.displacement_m, settled: l.settled })
            .collect();
        if let Some(f) = sanity::check_steps(&readings, allowance, force_in_volts) {
            return Err(f.to_error());
        }
    }
    let shown: Vec<&StepLevel> =
        moving.iter().copied().filter(|l| l.displacement_m.abs() > allowance).collect();
    let (verdict, summary) = match (sigma0, r2) {
        _ if drift_at_rest => (
            "drift",
            "the carriage moved with zero input: a constant force acts on it (an inclined axis, a cable \
             carrier: an offset) and no level is a rest, so the staircase cannot show presliding; cancel the \
             force first (hold the carriage with a constant input equal to it)"
                .to_string(),
        ),
        (Some(s0), Some(r)) if r > 0.9 => (
            "presliding",
            format!(
                "presliding: each input step moved the carriage to a new rest, a spring of sigma0 = {s0:.0} V/m \
                 ({:.1} um per 10 mV at small inputs{}; the curve explains R^2 = {r:.3}). These are the bristles \
                 of the LuGre model; a static friction model has no such spring.",
                1e-2 / s0 * 1e6,
                level.map_or(String::new(), |g| format!(", softening towards a friction level of {g:.3} V"))
            ),
        ),
        _ if settled.len() < moving.len() / 2 && moving.iter().any(|l| l.late_motion_m.abs() > allowance) => (
            "creep",
            format!(
                "no presliding spring: under constant inputs up to {top:.3} V the carriage kept moving instead of \
                 coming to a new rest (creep), as a static friction law with a smoothed sign does; a rig with \
                 bristles would settle at u/sigma0."
            ),
        ),
        _ if shown.is_empty() => (
            "stuck",
            format!(
                "no measurable presliding: inputs up to {top:.3} V moved the carriage by less than the noise \
                 ({:.0} nm): a contact stiffer than this sensor can see, or stiction above this range.",
                allowance * 1e9
            ),
        ),
        // Displacements above the noise, but no stiffness read from them: say why
        // rather than call it stuck.
        _ => return Err(unreadable(&shown, visible, r2, allowance)),
    };
    Ok(StepReport {
        levels: out,
        noise_m,
        sigma0_v_per_m: sigma0,
        friction_level_v: level,
        linearity_r2: r2,
        breakaway_v,
        verdict: verdict.into(),
        summary,
    })
}

/// The error for a staircase whose displacements show above the noise but give no
/// stiffness: too few settled levels (a record cut short), or settled levels off any
/// presliding curve.
fn unreadable(shown: &[&StepLevel], visible_settled: usize, r2: Option<f64>, allowance_m: f64) -> Error {
    let list: Vec<String> = shown
        .iter()
        .take(6)
        .map(|l| {
            format!(
                "{} um at {} V{}",
                num(l.displacement_m * 1e6),
                num(l.u_v),
                if l.settled { "" } else { " (not settled)" }
            )
        })
        .collect();
    let more = if shown.len() > 6 { format!(" and {} more", shown.len() - 6) } else { String::new() };
    let why = if visible_settled < MIN_SETTLED {
        format!(
            "a stiffness needs at least {MIN_SETTLED} levels that settle with a displacement above the noise and \
             this record has {visible_settled}: it is too short to read (each level needs time to settle); \
             record more levels, each held longer"
        )
    } else {
        format!(
            "the settled displacements do not follow one presliding curve (R^2 = {}), so no stiffness is read \
             from them",
            r2.map_or_else(|| "none".to_string(), |r| format!("{r:.2}"))
        )
    };
    Error::invalid(
        "data.x",
        format!(
            "the carriage moved by {}{more}, above the noise ({} nm), but {why}",
            list.join(", "),
            num(allowance_m * 1e9)
        ),
    )
}

/// Fits the virgin presliding curve `x = -(g/sigma0) ln(1 - |u|/g) sgn(u)` to settled
/// `(u [V], x [m])` pairs: for each `g` on a log grid above the largest `|u|`, `1/sigma0`
/// is linear (least squares through the origin); the best `g` wins. Returns
/// `(sigma0 [V/m], g [V] or None when the grid's top (no curvature) wins, R^2)`.
pub fn fit_presliding_curve(pairs: &[(f64, f64)]) -> Option<(f64, Option<f64>, f64)> {
    const GRID: usize = 400;
    const TOP: f64 = 100.0; // g up to 100 x the largest input: a straight line
    let umax = pairs.iter().map(|p| p.0.abs()).fold(0.0, f64::max);
    let total: f64 = pairs.iter().map(|p| p.1 * p.1).sum();
    if umax <= 0.0 || total <= 0.0 {
        return None;
    }
    let basis = |u: f64, g: f64| -g * (-(u.abs() / g)).ln_1p() * u.signum();
    let mut best: Option<(f64, f64, f64)> = None; // (residual, compliance, g)
    for i in 0..GRID {
        let g = umax * 1.005 * (TOP / 1.005_f64).powf(i as f64 / (GRID - 1) as f64);
        let sbb: f64 = pairs.iter().map(|&(u, _)| basis(u, g).powi(2)).sum();
        let sbd: f64 = pairs.iter().map(|&(u, d)| basis(u, g) * d).sum();
        let c = sbd / sbb;
        let res: f64 = pairs.iter().map(|&(u, d)| (d - c * basis(u, g)).powi(2)).sum();
        if c > 0.0 && best.map_or(true, |b| res < b.0) {
            best = Some((res, c, g));
        }
    }
    let (res, c, g) = best?;
    let curved = g < 0.5 * TOP * umax;
    Some((1.0 / c, curved.then_some(g), 1.0 - res / total))
}
