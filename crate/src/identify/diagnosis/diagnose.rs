//! Which effect is missing: every catalogue effect the model lacks is fitted on top of
//! it and scored by the residual it leaves on held-out blocks; the regions where the
//! residual concentrates are named in words.

use serde::Serialize;

use crate::effects::Search;
use crate::error::Result;
use crate::identify::data::measurement::ForceUnit;
use crate::identify::data::quality::Quality;
use crate::identify::data::signals::Signals;
use crate::identify::diagnosis::floor::{noise_floor, NoiseFloor};
use crate::identify::diagnosis::locate::{locate, Region};
use crate::identify::diagnosis::ranges::{search_range, SearchRange};
use crate::identify::diagnosis::search::{candidate_given, pitch_range, SHORTEST_PITCH_M};
use crate::identify::model::bounds::Violation;
use crate::identify::model::catalogue::{candidates, EffectKind, Param, Params, Shown, COULOMB};
use crate::identify::model::design::{design, fit, fit_view, Design, FitReport, ModelEffect};

/// Smallest share of the held-out residual power a candidate must remove to be named.
pub const MIN_EXPLAINED: f64 = 0.10;

/// A candidate with more parameters must remove at least this share of the residual
/// power a simpler candidate leaves to be named before it.
pub const OCCAM_MARGIN: f64 = 0.10;

/// One candidate effect, fitted on top of the model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Candidate {
    /// The effect.
    pub effect: EffectKind,
    /// Held-out residual RMS with the effect added \[V\].
    pub residual_rms_after: f64,
    /// Share of the model's held-out residual power the effect removes.
    pub explained_fraction: f64,
    /// Held-out blocks on which it lowers the residual, of all blocks.
    pub blocks_improved: Blocks,
    /// Its own fitted parameters, in the order its file reports them (units in
    /// `param_units`).
    pub params: Shown,
    /// How it shows in the residual, in plain words ([`EffectKind::signature`]).
    pub explanation: &'static str,
    /// False when its unconstrained best fit lies outside the physical range of its
    /// parameters ("not physical here"): such a candidate is never the verdict.
    pub physical: bool,
    /// The parameters outside their range, with what they would mean.
    pub violations: Vec<crate::identify::model::bounds::Violation>,
    /// Its parameters that are the same force as the model's on this data (then held
    /// at zero: the candidate adds nothing the model does not already have).
    pub collinear: Vec<crate::identify::model::design::Collinearity>,
    /// Where its first searched value was looked for on this record (`None`: nothing
    /// is searched).
    pub searched_over: Option<SearchRange>,
}

/// The diagnosis of a model against data.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Diagnosis {
    /// The model as it is.
    pub fit: FitReport,
    /// Candidates sorted by what each explains: lowest held-out residual first.
    pub candidates: Vec<Candidate>,
    /// The effect named (`None` when no physical candidate removes at least
    /// [`MIN_EXPLAINED`] of the residual power on most held-out blocks).
    pub verdict: Option<EffectKind>,
    /// Why the diagnosis stops where it does.
    pub status: Status,
    /// The noise floor of the force residual, measured from the data.
    pub floor: NoiseFloor,
    /// Where the residual stands above the floor (speed, direction, travel, time).
    pub unexplained: Vec<Region>,
    /// Where the residual concentrates, in words.
    pub regions: Vec<String>,
    /// When the two best candidates explain the same residual: which experiment tells
    /// them apart.
    pub ambiguity: Option<String>,
    /// How the rule chose the verdict where the table alone does not show it (see
    /// `rule_notes`): a simpler candidate named before a better one, a candidate
    /// that passes the rule but is not named, the best one left out as not physical.
    pub rule_notes: Vec<String>,
    /// Effects that could not be tested on this data, with the reason.
    pub untested: Vec<String>,
    /// The record's defects, left out of every fit (set by the
    /// [`Session`](crate::identify::session::Session); empty when not inspected).
    pub record: Quality,
    /// The unit forces are in (the data's `u`).
    pub force_unit: ForceUnit,
    /// The unit of every parameter of the fit and the candidates, in that unit.
    pub param_units: std::collections::BTreeMap<Param, String>,
    /// The name in words of every parameter of the fit and the candidates
    /// (`"cogging amplitude"` for `cogging_amplitude`).
    pub param_labels: std::collections::BTreeMap<Param, &'static str>,
}

impl Diagnosis {
    /// Reports forces in `unit` (the data's: the numbers are as fitted).
    pub fn set_force_unit(&mut self, unit: ForceUnit) {
        self.force_unit = unit;
        self.fit.set_force_unit(unit);
        let keys = self.fit.params.keys().chain(self.candidates.iter().flat_map(|c| c.params.keys()));
        let keys: Vec<Param> = keys.copied().collect();
        self.param_units = keys.iter().map(|p| (*p, p.unit(unit.symbol()))).collect();
        self.param_labels = keys.iter().map(|p| (*p, p.label())).collect();
    }
}

/// Held-out blocks on which a candidate lowers the residual.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Blocks {
    /// Blocks where the residual is lower with the candidate.
    pub improved: usize,
    /// All held-out blocks.
    pub of: usize,
}

impl Blocks {
    /// True when the candidate is better on at least 4 in 5 of the blocks.
    pub fn most(&self) -> bool {
        self.improved * 5 >= self.of * 4
    }
}

impl std::fmt::Display for Blocks {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(&format!("{}/{}", self.improved, self.of))
    }
}

/// How a diagnosis ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// A catalogue effect is named: add it and diagnose again.
    Named,
    /// No effect is named and the held-out residual is within the measured noise floor.
    AtNoiseFloor,
    /// No effect is named but the residual stands above the floor: something the
    /// catalogue does not hold is left (see [`Diagnosis::unexplained`]).
    Unexplained,
}

impl Status {
    /// The status in words.
    pub fn describe(&self) -> &'static str {
        match self {
            Status::Named => "a catalogue effect explains the residual",
            Status::AtNoiseFloor => "none: explained down to the noise floor",
            Status::Unexplained => {
                "none of the catalogue explains it: something the catalogue does not hold is left"
            }
        }
    }
}

/// The candidates that explain enough of the residual to be described where it fails:
/// at least [`MIN_EXPLAINED`] and within 80 % of the best, with their parameters.
pub fn explaining(cands: &[Candidate]) -> Vec<crate::identify::diagnosis::locate::Explaining> {
    let best = cands.iter().map(|c| c.explained_fraction).fold(0.0, f64::max);
    cands
        .iter()
        .filter(|c| c.explained_fraction >= MIN_EXPLAINED.max(0.8 * best))
        .map(|c| (c.effect, c.params.iter().map(|(p, v)| (*p, *v)).collect()))
        .collect()
}

/// What became of one candidate of the catalogue.
enum Outcome {
    /// Searched and fitted: its report, whether the model's effects of its role were
    /// searched again beside it, and the candidate's own parameters.
    Fitted(Box<FitReport>, bool, Vec<Param>),
    /// Not tested, and why.
    Untested(String),
}

/// `f` over `items`, results in the order of `items`. Natively the items are spread over
/// the available cores (scoped threads taking the next item in turn); in wasm, one
/// after the other.
fn par_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::sync::atomic::{AtomicUsize, Ordering};
        use std::sync::Mutex;
        let workers = std::thread::available_parallelism().map_or(1, |n| n.get()).min(items.len());
        if workers > 1 {
            let next = AtomicUsize::new(0);
            let slots: Vec<Mutex<Option<R>>> = items.iter().map(|_| Mutex::new(None)).collect();
            std::thread::scope(|scope| {
                for _ in 0..workers {
                    scope.spawn(|| loop {
                        let i = next.fetch_add(1, Ordering::Relaxed);
                        let Some(item) = items.get(i) else { break };
                        let r = f(item);
                        if let Ok(mut slot) = slots[i].lock() {
                            *slot = Some(r);
                        }
                    });
                }
            });
            let out: Vec<R> = slots.into_iter().filter_map(|m| m.into_inner().ok().flatten()).collect();
            if out.len() == items.len() {
                return out;
            }
            // A worker panicked (a bug): fall through and redo the work on this thread.
        }
    }
    items.iter().map(f).collect()
}

/// True when `model` holds an effect with searched values in `candidate`'s role
/// (friction beside friction, a position force beside another): the candidate is then
/// scored with them searched again.
fn role_shared(model: &[ModelEffect], candidate: EffectKind) -> bool {
    let role = candidate.role();
    model.iter().any(|e| e.kind().role() == role && !e.identified().searched().is_empty())
}

/// A presliding fit whose bristle travel `Fc / sigma0` is finer than the data's position
/// resolution (the encoder quantum or the noise, whichever is larger): such a travel
/// cannot be seen in the record, so what the candidate explains is something else (the
/// sign's smoothing at reversals, the velocity estimate there), not bristles.
fn unresolved_travel(effect: EffectKind, params: &Params, floor: &NoiseFloor) -> Option<Violation> {
    if effect != EffectKind::Presliding {
        return None;
    }
    let sigma0_q = Param(&crate::effects::presliding::SIGMA0);
    let (fc, sigma0) = (*params.get(&COULOMB)?, *params.get(&sigma0_q)?);
    let resolution_m = floor.quantum_m.unwrap_or(0.0).max(floor.position_noise_m);
    (sigma0 > 0.0 && fc > 0.0 && fc / sigma0 < resolution_m).then_some(Violation {
        param: sigma0_q,
        value: sigma0,
        range: "<= Fc / (position resolution)",
        meaning: "a presliding travel Fc/sigma0 finer than the encoder quantum or the noise: the record cannot show it",
        projected: false,
    })
}

/// Diagnoses `model` against the signals: fits it (with its searched values' intervals,
/// [`crate::identify::searched`], as [`crate::identify::fit_kinds`] gives them), then
/// every catalogue effect it lacks ([`diagnose_fitted`]).
///
/// # Errors
/// When the model itself cannot be fitted.
pub fn diagnose(s: &Signals, model: &[ModelEffect], folds: usize) -> Result<Diagnosis> {
    let mut base = fit(s, model, folds)?;
    crate::identify::searched::add_searched_intervals(s, model, &mut base, folds)?;
    diagnose_fitted(s, model, base, folds)
}

/// Diagnoses `model` from its fit `base` (as [`fit`] gives it, on `folds` blocks, with
/// its residual): fits every catalogue effect it lacks on top of it and ranks them.
/// The model is not fitted again.
///
/// # Errors
/// When a candidate's search cannot fit the model it starts from.
pub fn diagnose_fitted(
    s: &Signals,
    model: &[ModelEffect],
    base: FitReport,
    folds: usize,
) -> Result<Diagnosis> {
    let base_ms = base.heldout_rms * base.heldout_rms;
    let mass = base.params.get(&Param::MASS).copied().unwrap_or(0.0);
    let viscous = base.params.get(&crate::identify::model::catalogue::VISCOUS).copied().unwrap_or(0.0);
    let floor = noise_floor(s, mass, viscous, base.heldout_rms, &base.heldout_block_ms);
    let mut cands = Vec::new();
    let mut untested = Vec::new();
    let missing: Vec<EffectKind> =
        candidates().into_iter().filter(|&k| !model.iter().any(|e| e.kind() == k)).collect();
    // The model's design, built once: every candidate's search and fit add their own
    // columns to it.
    let d: Design = design(s, model);
    // Each candidate is searched and fitted on its own: natively they share the cores
    // (results are gathered in catalogue order, so the diagnosis is the same).
    let outcomes = par_map(&missing, |&effect| -> Result<Outcome> {
        let Some(c) = candidate_given(s, model, &d, effect, Some(&base.residual))? else {
            return Ok(Outcome::Untested(format!(
                "{effect}: fewer than 3 periods fit in the travelled range, or no room in the data"
            )));
        };
        let mut effects = model.to_vec();
        effects.push(c.clone());
        // A model effect's searched values found without a candidate of its role stood
        // in for it (presliding's bristle stiffness found before the Stribeck excess is
        // stiffer than the bristles are): they are searched again beside it, as the
        // ladder does when it adds the candidate ([`crate::identify::refine`], here for
        // the effects of its role alone).
        let joint = role_shared(model, effect);
        if joint {
            // Those of its role only, then the candidate itself, with them in place.
            let role = effect.role();
            crate::identify::refine_where(s, &mut effects, |k| k.role() == role)?;
        }
        let fitted = if joint {
            crate::identify::model::design::fit_with(s, &effects, folds, false)
        } else {
            let added = Design::added(s, &c);
            fit_view(s, &d.with_effect(model, &c, &added), &effects, folds, false)
        };
        let mine = c.identified();
        let own: Vec<Param> = mine
            .coefficients()
            .iter()
            .map(Param)
            .chain(mine.searched().into_iter().map(|(p, _)| p))
            .collect();
        Ok(match fitted {
            Ok(f) => Outcome::Fitted(Box::new(f), joint, own),
            Err(_) => Outcome::Untested(format!(
                "{effect}: its regressor is indistinguishable from the model's on this data"
            )),
        })
    });
    if let Some(note) = short_pitches_untried(s, &missing, &base.residual) {
        untested.push(note);
    }
    for (&effect, outcome) in missing.iter().zip(outcomes) {
        let (f, joint, own_params) = match outcome? {
            Outcome::Fitted(f, joint, own) => (f, joint, own),
            Outcome::Untested(why) => {
                untested.push(why);
                continue;
            }
        };
        let improved = f.heldout_block_ms.iter().zip(&base.heldout_block_ms).filter(|(a, b)| a < b).count();
        let params = Shown(f.shown.last().cloned().unwrap_or_default());
        // Only the candidate's own parameters count against it (a base model already
        // outside its range is reported with the model's fit). Scored jointly, a base
        // friction law's coefficient held at its sign bound is the next model's to
        // report, not the candidate's: its own coefficients still count.
        let mut own: Vec<_> = f
            .violations
            .iter()
            .filter(|v| !base.violations.iter().any(|b| b.param == v.param))
            .filter(|v| !(joint && v.projected && !own_params.contains(&v.param)))
            .cloned()
            .collect();
        own.extend(unresolved_travel(effect, &f.params, &floor));
        let collinear: Vec<_> = f.collinear.iter().filter(|c| !base.collinear.contains(c)).cloned().collect();
        cands.push(Candidate {
            effect,
            residual_rms_after: f.heldout_rms,
            explained_fraction: 1.0 - f.heldout_rms * f.heldout_rms / base_ms.max(1e-300),
            blocks_improved: Blocks { improved, of: base.heldout_block_ms.len() },
            params,
            explanation: effect.signature(),
            physical: own.is_empty(),
            violations: own,
            collinear,
            searched_over: search_range(s, effect),
        });
    }
    cands.sort_by(|a, b| a.residual_rms_after.total_cmp(&b.residual_rms_after));
    let chosen = choose(&cands);
    let named = chosen.map(|i| &cands[i]).filter(|c| passes(c));
    let rule_notes = rule_notes(&cands, chosen);
    let verdict = named.map(|c| c.effect);
    let status = match (&verdict, floor.reached()) {
        (Some(_), _) => Status::Named,
        (None, true) => Status::AtNoiseFloor,
        (None, false) => Status::Unexplained,
    };
    let unexplained =
        if status != Status::Unexplained { Vec::new() } else { locate(s, &base.residual, floor.force_rms_v) };
    let runner_up = named.and_then(|a| cands.iter().find(|c| c.physical && c.effect != a.effect));
    let ambiguity = match (named, runner_up) {
        (Some(a), Some(b)) if b.explained_fraction >= 0.8 * a.explained_fraction => a
            .effect
            .separating_experiment(b.effect)
            .map(|exp| format!("{} and {} explain much the same residual. {exp}", a.effect, b.effect)),
        _ => None,
    };
    // (In volts: a caller that knows the data's force unit says the words in it with
    // locate::words, as the Session does.)
    let regions =
        crate::identify::diagnosis::locate::words(s, &base.residual, &explaining(&cands), ForceUnit::Volt);
    let mut d = Diagnosis {
        fit: base,
        candidates: cands,
        verdict,
        status,
        floor,
        unexplained,
        regions,
        ambiguity,
        rule_notes,
        untested,
        force_unit: ForceUnit::Volt,
        param_units: Default::default(),
        param_labels: Default::default(),
        record: Quality::default(),
    };
    d.set_force_unit(ForceUnit::Volt);
    Ok(d)
}

/// What the pitch search of the periodic candidates among `missing` leaves out on `s`
/// ([`pitch_range`]): the pitches below its shortest, whose force at the record's speed
/// the identification filter removes, with the cut-off that reaches a quarter of it (at
/// most 0.4 of the sample rate).
/// True when a candidate passes the rule: it removes at least [`MIN_EXPLAINED`] of the
/// held-out residual power, on most held-out blocks.
fn passes(c: &Candidate) -> bool {
    c.explained_fraction >= MIN_EXPLAINED && c.blocks_improved.most()
}

/// The candidate the rule looks at (an index into `cands`, sorted by residual): the
/// best physical one, or, by Occam, a physical one with fewer parameters whose residual
/// the best does not lower by [`OCCAM_MARGIN`] of its power (an offset before a spring
/// or an asymmetry, which hold a constant too and so always fit at least as well);
/// among equals, the one the catalogue ranks first. A candidate outside its physical
/// range is evidence against it, never a verdict. The verdict is this one if it
/// [`passes`], else none.
fn choose(cands: &[Candidate]) -> Option<usize> {
    let best = cands.iter().position(|c| c.physical)?;
    let rank = |e: EffectKind| e.candidate().map_or(u8::MAX, |c| c.rank);
    let rb = cands[best].residual_rms_after;
    let simpler = cands
        .iter()
        .enumerate()
        .filter(|(_, c)| c.physical && c.residual_rms_after > 0.0)
        .filter(|(_, c)| 1.0 - (rb / c.residual_rms_after).powi(2) < OCCAM_MARGIN)
        .min_by_key(|(_, c)| {
            (c.effect.candidate().map_or(usize::MAX, |k| k.parameter_count), rank(c.effect))
        });
    Some(simpler.map_or(best, |(i, _)| i))
}

/// A candidate's share and blocks, as the table prints them.
fn share(c: &Candidate) -> String {
    share_to(c, percent_decimals(&[c.explained_fraction]))
}

/// [`share`] with `decimals` digits after the point.
fn share_to(c: &Candidate, decimals: usize) -> String {
    format!("{:.*} % on {} held-out blocks", decimals, 100.0 * c.explained_fraction, c.blocks_improved)
}

/// Decimals that print each of `fractions` as a percentage that differs from 100 %
/// when it does, and the fractions from each other when they differ (one decimal at
/// least, six at most): "99.96 % against 99.9 %", never "100.0 % against 100.0 %".
fn percent_decimals(fractions: &[f64]) -> usize {
    let shown = |f: f64, d: usize| format!("{:.*}", d, 100.0 * f);
    (1..=6)
        .find(|&d| {
            let distinct = fractions
                .iter()
                .enumerate()
                .all(|(i, &a)| fractions[..i].iter().all(|&b| a == b || shown(a, d) != shown(b, d)));
            distinct && fractions.iter().all(|&f| f >= 1.0 || shown(f, d) != shown(1.0, d))
        })
        .unwrap_or(6)
}

/// The rule's choice in words where the table, sorted by what each explains, does not
/// show it: the best candidate left out as not physical; a simpler one looked at before
/// the best when either would be named (with the margin the best missed); the one
/// looked at failing the rule while another passes it (why that one is not named).
/// Nothing when the best candidate is the verdict, or when no candidate passes (the
/// status says so).
fn rule_notes(cands: &[Candidate], chosen: Option<usize>) -> Vec<String> {
    let mut notes = Vec::new();
    if let Some(top) = cands.first().filter(|c| !c.physical && passes(c)) {
        notes.push(format!(
            "{} explains the most ({}) but only with values outside their physical range: never a verdict",
            top.effect,
            share(top)
        ));
    }
    let Some(i) = chosen else { return notes };
    let c = &cands[i];
    let best = cands.iter().position(|c| c.physical);
    // Occam's choice matters only when one of the two would be named.
    if let Some(b) = best.filter(|&b| b != i && (passes(&cands[b]) || passes(c))) {
        let gain = 1.0 - (cands[b].residual_rms_after / c.residual_rms_after).powi(2);
        let pair = percent_decimals(&[cands[b].explained_fraction, c.explained_fraction]);
        let (more, less) = (share_to(&cands[b], pair), share_to(c, pair));
        // Shares that agree to every digit shown are said to be the same.
        let compared = if more == less {
            format!("which explains as much ({} each)", share(c))
        } else {
            format!("which explains more ({more} against {less})")
        };
        notes.push(format!(
            "{} is looked at before {}, {compared}: {} has more parameters and removes only {:.1} % of what {} leaves, under the {:.0} % it must to be preferred",
            c.effect,
            cands[b].effect,
            cands[b].effect,
            100.0 * gain,
            c.effect,
            100.0 * OCCAM_MARGIN
        ));
    }
    if !passes(c) {
        let why = if c.explained_fraction < MIN_EXPLAINED {
            format!("removes under the {:.0} % the rule asks", 100.0 * MIN_EXPLAINED)
        } else {
            format!("improves fewer than 4 in 5 of the held-out blocks ({})", c.blocks_improved)
        };
        // When nothing passes, the status says so; a candidate that passes while the one
        // looked at does not is what the table alone would leave unexplained.
        if let Some(o) = cands.iter().find(|o| o.physical && o.effect != c.effect && passes(o)) {
            notes.push(format!(
                "no verdict: {} explains the most among the physical candidates ({}) but {why}; {} passes the rule ({}) yet explains less, so the two may be one residual the record does not tell apart: add {} and diagnose again to see what is left",
                c.effect,
                share(c),
                o.effect,
                share(o),
                o.effect
            ));
        }
    }
    notes
}

fn short_pitches_untried(s: &Signals, missing: &[EffectKind], residual: &[f64]) -> Option<String> {
    let periodic: Vec<String> = missing
        .iter()
        .filter(|k| k.candidate().is_some_and(|c| matches!(c.search, Search::Pitch { .. })))
        .map(ToString::to_string)
        .collect();
    let r = pitch_range(s);
    if periodic.is_empty() || r.shortest_m <= SHORTEST_PITCH_M || r.longest_m <= r.shortest_m {
        return None;
    }
    let cutoff_max = 0.4 / s.dt_s;
    let wanted = (r.shortest_m / 4.0).max(SHORTEST_PITCH_M);
    let cutoff = (2.0 * r.v_rms_mps / wanted).min(cutoff_max);
    let reach = (2.0 * r.v_rms_mps / cutoff).max(SHORTEST_PITCH_M);
    let advice = if reach < r.shortest_m {
        format!(
            "a cut-off of {cutoff:.0} Hz tries pitches down to {:.1} mm, at a higher noise floor",
            reach * 1e3
        )
    } else {
        "a slower record would show them".to_string()
    };
    let peak = peak_below(s, residual, r.shortest_m, r.longest_m).map_or(String::new(), |(pitch_m, amp_v)| {
        let moving: Vec<f64> = (0..s.len()).filter(|&k| s.moving[k]).map(|k| residual[k]).collect();
        let rms = (moving.iter().map(|r| r * r).sum::<f64>() / moving.len().max(1) as f64).sqrt();
        format!(
            "; the residual's largest peak over position is at a pitch of {:.2} mm (an amplitude {:.0} % of the residual's RMS), outside the searched pitches",
            pitch_m * 1e3,
            100.0 * amp_v / rms.max(1e-300)
        )
    });
    Some(format!(
        "{} with a pitch below {:.1} mm: at this record's RMS speed of {:.3} m/s the force of a shorter pitch lies above half the {} Hz cut-off, which the identification filter removes{peak}; {advice}",
        periodic.join(" and "),
        r.shortest_m * 1e3,
        r.v_rms_mps,
        s.cutoff_hz
    ))
}

/// How many times the median amplitude of the residual's position spectrum a peak
/// stands to be named a line.
const PEAK_OVER_MEDIAN: f64 = 8.0;

/// The pitch \[m\] and amplitude \[V\] of the residual's largest peak over position
/// when it lies below the searched pitches (`shortest_m` to `longest_m`; pitches
/// longer than `longest_m` are not periodic forces on this travel): a periodic force
/// the search cannot reach.
fn peak_below(s: &Signals, residual: &[f64], shortest_m: f64, longest_m: f64) -> Option<(f64, f64)> {
    use crate::identify::data::spectrum::{position_spectrum, Direction};
    if residual.len() != s.len() {
        return None;
    }
    let sp = position_spectrum(&s.x_m, &s.v_mps, residual, Direction::Both, 1.0 / SHORTEST_PITCH_M).ok()?;
    let band: Vec<(f64, f64)> = sp
        .freq
        .iter()
        .zip(&sp.amplitude_v)
        .filter(|(k, _)| **k >= 1.0 / longest_m)
        .map(|(k, a)| (*k, *a))
        .collect();
    let (k, amp) = *band.iter().max_by(|a, b| a.1.total_cmp(&b.1))?;
    // A line, not the noise's own largest bin: [`PEAK_OVER_MEDIAN`] times the band's median.
    let mut amps: Vec<f64> = band.iter().map(|b| b.1).collect();
    amps.sort_by(f64::total_cmp);
    let median = amps[amps.len() / 2];
    (k > 1.0 / shortest_m && amp > PEAK_OVER_MEDIAN * median).then_some((1.0 / k, amp))
}

#[cfg(test)]
mod par_tests {
    use super::par_map;

    #[test]
    fn par_map_keeps_the_order_of_its_items() {
        let items: Vec<u64> = (0..37).collect();
        // Uneven work, so workers finish out of order.
        let out = par_map(&items, |&i| (0..(i % 5) * 20_000).fold(i, |a, k| a.wrapping_add(k % 3)) - i);
        let want: Vec<u64> = items.iter().map(|&i| (0..(i % 5) * 20_000).fold(0, |a, k| a + k % 3)).collect();
        assert_eq!(out, want);
        assert!(par_map(&[] as &[u64], |&i| i).is_empty());
    }
}

#[cfg(test)]
mod rule_tests {
    use super::*;

    fn cand(effect: EffectKind, explained: f64, improved: usize, physical: bool) -> Candidate {
        Candidate {
            effect,
            residual_rms_after: (1.0 - explained).sqrt(),
            explained_fraction: explained,
            blocks_improved: Blocks { improved, of: 5 },
            params: Shown(Vec::new()),
            explanation: effect.signature(),
            physical,
            violations: Vec::new(),
            collinear: Vec::new(),
            searched_over: None,
        }
    }

    /// The case: the best candidate explains 20 % on 2 of 5 blocks, another
    /// passes the rule (17.7 % on 4/5): no verdict, and the note says why, with both.
    #[test]
    fn a_candidate_that_passes_but_is_not_named_is_given_its_reason() {
        let cands = vec![
            cand(EffectKind::Delay, 0.20, 2, true),
            cand(EffectKind::Stribeck, 0.177, 4, true),
            cand(EffectKind::Offset, 0.01, 3, true),
        ];
        let chosen = choose(&cands);
        assert_eq!(chosen, Some(0));
        assert!(!passes(&cands[0]) && passes(&cands[1]));
        let notes = rule_notes(&cands, chosen);
        assert_eq!(notes.len(), 1, "{notes:?}");
        assert!(
            notes[0].contains("no verdict: delay explains the most")
                && notes[0].contains("2/5")
                && notes[0].contains("stribeck passes the rule (17.7 % on 4/5"),
            "{}",
            notes[0]
        );
        // When the best passes, nothing needs saying.
        let good = vec![cand(EffectKind::Cogging, 0.9, 5, true), cand(EffectKind::Ripple, 0.3, 5, true)];
        assert!(rule_notes(&good, choose(&good)).is_empty());
    }

    #[test]
    fn shares_near_all_are_printed_with_the_digits_that_tell_them_apart() {
        assert_eq!(percent_decimals(&[0.177]), 1);
        assert_eq!(percent_decimals(&[0.9996]), 2, "99.96 %, not 100.0 %");
        assert_eq!(percent_decimals(&[0.99996, 0.9993]), 3);
        assert_eq!(percent_decimals(&[1.0]), 1, "a whole explanation is 100.0 %");
        // Occam's note on two candidates that both explain nearly everything.
        let cands =
            vec![cand(EffectKind::Spring, 0.99964, 5, true), cand(EffectKind::Offset, 0.99962, 5, true)];
        let notes = rule_notes(&cands, choose(&cands));
        assert!(
            notes.iter().any(|n| n.contains("(99.964 % on 5/5 held-out blocks against 99.962 % on 5/5")),
            "{notes:?}"
        );
        assert!(notes.iter().all(|n| !n.contains("100.0 %")), "{notes:?}");
        // Equal to every digit: the same share, said once.
        let same = vec![
            cand(EffectKind::Asymmetry, 0.99997346, 5, true),
            cand(EffectKind::Offset, 0.99997346, 5, true),
        ];
        let notes = rule_notes(&same, choose(&same));
        assert!(
            notes.iter().any(|n| n.contains("which explains as much (99.997 % on 5/5 held-out blocks each)")),
            "{notes:?}"
        );
    }

    #[test]
    fn occam_and_not_physical_are_said() {
        // A spring (more parameters) removes 5 % of what an offset leaves: the offset is
        // looked at first, and said so.
        let cands = vec![
            cand(EffectKind::Asymmetry, 0.99, 5, false),
            cand(EffectKind::Spring, 0.905, 5, true),
            cand(EffectKind::Offset, 0.90, 5, true),
        ];
        let chosen = choose(&cands);
        assert_eq!(chosen.map(|i| cands[i].effect), Some(EffectKind::Offset));
        let notes = rule_notes(&cands, chosen);
        assert!(
            notes
                .iter()
                .any(|n| n.contains("asymmetry explains the most")
                    && n.contains("outside their physical range")),
            "{notes:?}"
        );
        assert!(
            notes
                .iter()
                .any(|n| n.contains("offset is looked at before spring") && n.contains("removes only 5.0 %")),
            "{notes:?}"
        );
    }
}
