//! A fitted model saved with its values, and judged on another record without a refit:
//! `arclab fit A.csv --effects ... --save model.json`, then
//! `arclab compare B.csv --model model.json`.
//!
//! The file holds the model's effects with their nonlinear values (a cogging pitch, a
//! payload time: as the search found them), every linear parameter with its unit and
//! standard error, the force unit, and the record it came from. [`compare`] builds the
//! same columns on the second record and applies the saved coefficients: the residual
//! is then wholly out of sample, as identification practice checks a model.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::error::{echo, Error, Result};
use crate::identify::data::measurement::ForceUnit;
use crate::identify::data::signals::Signals;
use crate::identify::diagnosis::floor::noise_floor;
use crate::identify::diagnosis::locate::{locate, Region};
use crate::identify::model::catalogue::{EffectKind, ModelEffect, Param, Params, VISCOUS};
use crate::identify::model::design::{design, Design, FitReport};
use crate::identify::model::lsq;
use crate::identify::model::rig::{to_rig, FittedRig};
use crate::sim::plant::Rig;

/// The format tag of a saved model file.
pub const FORMAT: &str = "arclab-model/1";

/// Where a saved model was fitted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Source {
    /// The record's file, as given on the command line.
    pub file: String,
    /// Samples fitted (the signals after the filter's edges).
    pub samples: usize,
    /// Fit of the force prediction there [%].
    pub fit_percent: f64,
    /// Held-out residual RMS there, in the force unit.
    pub heldout_rms: f64,
}

/// A fitted model as saved.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SavedModel {
    /// [`FORMAT`].
    pub format: String,
    /// The effects beyond the base, with their nonlinear values.
    pub effects: Vec<ModelEffect>,
    /// Every parameter by its key (`mass`, `viscous`, `cogging_sin`), in its unit.
    pub params: BTreeMap<String, f64>,
    /// The unit of each parameter (`"V s^2/m"`).
    pub units: BTreeMap<String, String>,
    /// Standard errors of the fitted linear parameters, in their units.
    pub std_errors: BTreeMap<String, f64>,
    /// The unit forces are in.
    pub force_unit: ForceUnit,
    /// The record it was fitted to.
    pub source: Source,
}

impl SavedModel {
    /// The model of `fit` on `effects`, fitted to the record `file` of `samples` samples.
    pub fn new(effects: &[ModelEffect], fit: &FitReport, file: &str, samples: usize) -> Self {
        let key = |p: &Param| p.key().to_string();
        SavedModel {
            format: FORMAT.to_string(),
            effects: effects.to_vec(),
            params: fit.params.iter().map(|(p, v)| (key(p), *v)).collect(),
            units: fit.param_units.iter().map(|(p, u)| (key(p), u.clone())).collect(),
            std_errors: fit.std_errors.iter().map(|(p, v)| (key(p), *v)).collect(),
            force_unit: fit.force_unit,
            source: Source {
                file: file.to_string(),
                samples,
                fit_percent: fit.fit_percent,
                heldout_rms: fit.heldout_rms,
            },
        }
    }

    /// Reads a saved model's JSON; `source` names the file in errors.
    ///
    /// # Errors
    /// Text that is not JSON or not a saved model (with the field serde names), another
    /// format tag.
    pub fn parse(text: &str, source: &str) -> Result<Self> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let m: SavedModel = serde_json::from_str(text).map_err(|e| {
            Error::parse(
                source.to_string(),
                format!(
                    "not a saved model ({e}); `arclab fit DATA.csv --effects ... --save FILE` writes one"
                ),
            )
        })?;
        if m.format != FORMAT {
            return Err(Error::parse(
                source.to_string(),
                format!("format \"{}\" is not \"{FORMAT}\"", echo(&m.format)),
            ));
        }
        Ok(m)
    }

    /// The kinds of its effects, in order.
    pub fn kinds(&self) -> Vec<EffectKind> {
        self.effects.iter().map(ModelEffect::kind).collect()
    }

    /// The saved values of the model's columns on `s`, by the names its design gives
    /// them there, with the design.
    ///
    /// # Errors
    /// A parameter the model's columns need that the file lacks.
    fn coefficients(&self, s: &Signals) -> Result<(Design, Vec<f64>)> {
        let d = design(s, &self.effects);
        let coef = d
            .names
            .iter()
            .map(|p| {
                self.params.get(p.key()).copied().ok_or_else(|| {
                    Error::invalid("compare", format!("the model file has no value for \"{}\"", p.key()))
                })
            })
            .collect::<Result<_>>()?;
        Ok((d, coef))
    }

    /// The saved model as a plant over the travel `travel_m` ([`to_rig`]), its forces
    /// divided by `gain` (1: as saved): each effect's coefficients are its saved
    /// parameters by the names of its [`crate::effects::Identified::coefficients`]
    /// (one the fit held at zero or dropped is zero), the base's mass, viscous and
    /// Coulomb by theirs.
    ///
    /// # Errors
    /// A base parameter the file lacks, a gain that is not finite and positive, or
    /// values the plant cannot run.
    pub fn rig(&self, travel_m: [f64; 2], gain: f64) -> Result<FittedRig> {
        if !(gain.is_finite() && gain > 0.0) {
            return Err(Error::invalid("--u-gain", format!("{gain} must be a finite number above 0")));
        }
        let get = |key: &str| self.params.get(key).copied().unwrap_or(0.0) / gain;
        let mut params = Params::new();
        // Coulomb is absent when an effect replaces it (presliding): `to_rig` names what
        // it needs and lacks.
        for p in crate::identify::model::catalogue::BASE_PARAMS {
            if let Some(v) = self.params.get(p.key()) {
                params.insert(p, v / gain);
            }
        }
        let thetas: Vec<Vec<f64>> = self
            .effects
            .iter()
            .map(|e| e.identified().coefficients().iter().map(|q| get(q.name)).collect())
            .collect();
        to_rig(&self.effects, &params, &thetas, travel_m)
    }

    /// The saved model as the lab's stage: the mass, friction and effects of
    /// [`SavedModel::rig`] in the lab's volts, on `lab`'s travel, amplifier and current
    /// loop. `u_gain` is how much of the model's force unit one volt of the lab's command
    /// makes (N per V for a model in newtons); a model in volts needs none (1).
    ///
    /// # Errors
    /// A model in newtons or amperes without a gain (the message says which to give),
    /// or as [`SavedModel::rig`].
    pub fn lab_rig(&self, u_gain: Option<f64>, lab: &Rig) -> Result<Rig> {
        let gain = match (self.force_unit, u_gain) {
            (_, Some(g)) => g,
            (ForceUnit::Volt, None) => 1.0,
            (unit, None) => {
                return Err(Error::invalid(
                    "--u-gain",
                    format!(
                        "the model's forces are in {} and the lab's in volts: give your drive's force per volt of command, --u-gain {}_PER_V (the motor's force constant times the amplifier's gain)",
                        unit.symbol(),
                        unit.symbol()
                    ),
                ))
            }
        };
        let fitted = self.rig(lab.travel_m, gain)?;
        Ok(Rig { saturation_v: lab.saturation_v, current_lag_s: lab.current_lag_s, ..fitted.rig })
    }
}

/// A saved model judged on another record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// Samples judged (moving, unspoiled).
    pub samples: usize,
    /// Fit of the force prediction on the fitted samples, `100 (1 - rms / spread)` [%].
    pub fit_percent: f64,
    /// RMS of the force residual there, in the force unit: out of sample, nothing refitted.
    pub residual_rms: f64,
    /// The noise floor of this record (for the saved mass and viscous), in the force unit.
    pub floor_rms: f64,
    /// `residual_rms / floor_rms`.
    pub floor_ratio: f64,
    /// Each part of the model (`base`, then its effects) and the RMS of the force it
    /// predicts on this record as a share of the input's spread.
    pub shares: Vec<(String, f64)>,
    /// Where the residual is left (as `diagnose` locates it).
    pub regions: Vec<Region>,
}

/// The saved model `m` applied to the signals `s` of another record, nothing refitted.
///
/// # Errors
/// A record in another force unit, a parameter the model's columns need that the file
/// lacks, or a record with no moving sample.
pub fn compare(m: &SavedModel, s: &Signals, force_unit: ForceUnit) -> Result<Comparison> {
    if force_unit != m.force_unit {
        return Err(Error::invalid(
            "compare",
            format!(
                "the model's forces are in {} and this record's in {}: compare records of one unit",
                m.force_unit.symbol(),
                force_unit.symbol()
            ),
        ));
    }
    let (d, coef) = m.coefficients(s)?;
    let cols: Vec<&[f64]> = d.cols.iter().map(Vec::as_slice).collect();
    let residual = lsq::residual(&cols, &coef, &d.y);
    let keep = &s.moving;
    let n = keep.iter().filter(|k| **k).count();
    if n == 0 {
        return Err(Error::invalid("compare", "no sample of this record moves faster than 1 mm/s"));
    }
    let kept = || d.y.iter().zip(keep).filter(|(_, k)| **k).map(|(u, _)| *u);
    let mean = kept().sum::<f64>() / n as f64;
    let spread = (kept().map(|u| (u - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    let rms = lsq::column_rms(&residual, keep);
    let mass = m.params.get(Param::MASS.key()).copied().unwrap_or(0.0);
    let viscous = m.params.get(VISCOUS.key()).copied().unwrap_or(0.0);
    let floor = noise_floor(s, mass, viscous, rms, &[rms * rms]);
    // Each part's force: its columns times their coefficients (the base: mass, viscous
    // and Coulomb).
    let mut shares = Vec::new();
    let part = |owner: Option<usize>| -> f64 {
        let picked: Vec<usize> = (0..d.cols.len()).filter(|&i| d.owners[i] == owner).collect();
        let f: Vec<f64> =
            (0..s.len()).map(|k| picked.iter().map(|&i| coef[i] * d.cols[i][k]).sum()).collect();
        if spread > 0.0 {
            lsq::column_rms(&f, keep) / spread
        } else {
            0.0
        }
    };
    shares.push(("base".to_string(), part(None)));
    for (i, e) in m.effects.iter().enumerate() {
        shares.push((e.kind().to_string(), part(Some(i))));
    }
    Ok(Comparison {
        samples: n,
        fit_percent: if spread > 0.0 { 100.0 * (1.0 - rms / spread) } else { 0.0 },
        residual_rms: rms,
        floor_rms: floor.force_rms_v,
        floor_ratio: if floor.force_rms_v > 0.0 { rms / floor.force_rms_v } else { f64::INFINITY },
        shares,
        regions: locate(s, &residual, floor.force_rms_v),
    })
}
