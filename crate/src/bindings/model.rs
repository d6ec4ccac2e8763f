//! WebAssembly bindings of the model page: a measurement held in wasm memory, analysed
//! against any model version (base plus effects), its views as JSON, and the mystery
//! rigs for teacher mode. Thin wrappers over [`crate::identify::Session`] (which runs
//! every stage once and keeps it) and [`crate::identify::views::analyse`].

use wasm_bindgen::prelude::*;

use crate::identify::data::measurement::{parse_csv, write_csv, Measurement};
use crate::identify::model::saved::SavedModel;
use crate::identify::views::analyse::{envelope, prediction_series};
use crate::identify::{candidates_named, check_motion, moving_samples, EffectKind, IdentifyConfig, Session};
use crate::teach::mysteries::{
    hidden_effects, measure, mysteries, mystery_measurement, step_experiment, DRAWN,
};
use crate::Error;

fn js(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

fn to_json<T: serde::Serialize>(v: &T) -> Result<String, JsError> {
    serde_json::to_string(v).map_err(|e| JsError::new(&e.to_string()))
}

fn effect_names(effects_json: &str) -> Result<Vec<String>, JsError> {
    serde_json::from_str(effects_json)
        .map_err(|e| JsError::new(&format!("effects: {e} (expected a JSON list of names)")))
}

/// What a loaded file holds, as the page's info line shows it: samples, duration,
/// sample rate, travelled range, which optional columns it has, its comments.
fn measurement_info(m: &Measurement) -> serde_json::Value {
    serde_json::json!({
        "samples": m.len(),
        "duration_s": m.duration_s(),
        "sample_rate_hz": 1.0 / m.sample_period_s(),
        "range_m": m.range_m(),
        "has_v": m.v_mps.is_some(),
        "has_yd": m.yd_m.is_some(),
        "comments": m.comments.iter().map(|c| crate::identify::views::closed_loop::comment_words(c)).collect::<Vec<_>>(),
        "force_unit": m.force_unit,
    })
}

/// A measurement as CSV text (`t,u,x[,v][,yd]`).
pub(crate) fn csv_text(m: &Measurement) -> Result<String, JsError> {
    let mut out = Vec::new();
    write_csv(m, &mut out).map_err(js)?;
    String::from_utf8(out).map_err(|e| JsError::new(&e.to_string()))
}

/// A measurement loaded for the model page: parsed, filtered and differentiated once;
/// every model version is analysed against it, each stage once
/// ([`crate::identify::Session`], which keeps the most recent ones).
#[wasm_bindgen]
pub struct ModelSession(Session);

#[wasm_bindgen]
impl ModelSession {
    /// Parses CSV text (`t,u,x` with optional `v`, `yd`) and prepares it. A record at
    /// rest is accepted too: [`ModelSession::is_steps`] tells, and only
    /// [`ModelSession::steps_json`] reads it.
    ///
    /// # Errors
    /// A malformed file: the message names the line and the column.
    #[wasm_bindgen(constructor)]
    pub fn new(csv: &str) -> Result<ModelSession, JsError> {
        Self::from_measurement(parse_csv(csv).map_err(js)?)
    }

    /// As [`ModelSession::new`], with units for columns whose header names none (the
    /// page's unit selectors): `u_unit` one of `V`, `mV`, `N`, `A`; `x_unit` one of `m`,
    /// `mm`, `um`, `nm`, `counts` (the count size from `count_m` or a `# count_m = ...`
    /// comment). Empty or absent means the default (V, m); a header that names another
    /// unit is refused. `u_gain` (N/V, the page's "force per volt") reads a `u` in volts
    /// as newtons: u times it. `cutoff_hz` is the identification filter's cut-off (the
    /// page's field; absent: 50 Hz), which sets the shortest pitch the search tries.
    ///
    /// # Errors
    /// As [`ModelSession::new`], and an unknown unit.
    #[wasm_bindgen(js_name = withUnits)]
    pub fn with_units(
        csv: &str,
        u_unit: Option<String>,
        x_unit: Option<String>,
        count_m: Option<f64>,
        u_gain: Option<f64>,
        cutoff_hz: Option<f64>,
    ) -> Result<ModelSession, JsError> {
        use crate::identify::data::measurement::{InputUnit, PositionUnit};
        // The page's strings become the core's units at once; a bad one names the valid.
        fn given(s: &Option<String>) -> Option<&str> {
            s.as_deref().map(str::trim).filter(|s| !s.is_empty())
        }
        let opts = crate::identify::data::measurement::ParseOptions {
            u_unit: given(&u_unit).map(InputUnit::parse).transpose().map_err(js)?,
            x_unit: given(&x_unit).map(PositionUnit::parse).transpose().map_err(js)?,
            count_m,
            u_gain,
        };
        let mut cfg = IdentifyConfig::default();
        if let Some(hz) = cutoff_hz {
            cfg.cutoff_hz = hz;
        }
        cfg.validate().map_err(js)?;
        let m = crate::identify::data::measurement::parse_csv_with(csv, &opts).map_err(js)?;
        Session::new(m, cfg).map(ModelSession).map_err(js)
    }

    fn from_measurement(m: Measurement) -> Result<ModelSession, JsError> {
        Session::new(m, IdentifyConfig::default()).map(ModelSession).map_err(js)
    }

    /// True for a record at rest under input steps (too little motion for the motion
    /// fits): read it with [`ModelSession::steps_json`].
    #[wasm_bindgen(js_name = isSteps)]
    pub fn is_steps(&self) -> bool {
        check_motion(self.0.signals()).is_err()
    }

    /// The record read as a presliding step experiment: the file info with `report`
    /// ([`crate::identify::experiments::steps::analyse_steps`], as `arclab steps --json` prints it) and
    /// `trace`, the record decimated over time (`trace.t_s`, `trace.series = [u_v, x_m]`),
    /// as JSON.
    ///
    /// # Errors
    /// When the record is not a staircase of input steps at rest.
    #[wasm_bindgen(js_name = stepsJson)]
    pub fn steps_json(&self) -> Result<String, JsError> {
        let m = self.0.measurement();
        let report = crate::identify::experiments::steps::analyse_steps_with(m, self.volts()).map_err(js)?;
        let t0 = m.t_s.first().copied().unwrap_or(0.0);
        let trace = envelope(&m.t_s, &[&m.u_v, &m.x_m], t0, t0 + m.duration_s(), 1500);
        let mut out = measurement_info(m);
        out["report"] = serde_json::to_value(&report).map_err(|e| JsError::new(&e.to_string()))?;
        out["trace"] = serde_json::to_value(&trace).map_err(|e| JsError::new(&e.to_string()))?;
        to_json(&out)
    }

    /// The effects of a list of names, once the record passed the checks
    /// `arclab diagnose` makes before fitting (a still or flipped signal, units that do
    /// not look like the header's, too little motion): those are reported first.
    fn effects(&mut self, names: &[String]) -> Result<Vec<EffectKind>, JsError> {
        self.0.checked().map_err(js)?;
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        candidates_named(&refs).map_err(js)
    }

    /// True when the record's force column is in volts (the unit checks depend on it).
    fn volts(&self) -> bool {
        self.0.measurement().force_unit == crate::identify::data::measurement::ForceUnit::Volt
    }

    /// What was loaded, as JSON: samples, duration, sample rate, travelled range, which
    /// optional columns it has, its comments, and the samples the fits use.
    #[wasm_bindgen(js_name = infoJson)]
    pub fn info_json(&self) -> Result<String, JsError> {
        let mut info = measurement_info(self.0.measurement());
        info["fitted_samples"] = self.0.signals().len().into();
        info["moving_samples"] = moving_samples(self.0.signals()).into();
        info["cutoff_hz"] = self.0.config().cutoff_hz.into();
        to_json(&info)
    }

    /// Fits and diagnoses the base plus `effects` (a JSON list of names, in the order
    /// added), with the motion simulated over windows of `window_s`: everything the page
    /// draws, as JSON (see [`crate::identify::views::analyse::PageViews`]).
    ///
    /// # Errors
    /// Unknown or unfittable effects, a bad window.
    pub fn analyse(&mut self, effects_json: &str, window_s: f64) -> Result<String, JsError> {
        let effects = self.effects(&effect_names(effects_json)?)?;
        to_json(&self.0.page_views(&effects, window_s).map_err(js)?)
    }

    /// The prediction of a model over `[t0_s, t1_s]`, decimated to about `2 buckets`
    /// points: `{t_s, series: [u_meas, u_pred, residual, x_meas, x_sim]}` as JSON.
    ///
    /// # Errors
    /// As [`ModelSession::analyse`].
    pub fn detail(
        &mut self,
        effects_json: &str,
        window_s: f64,
        t0_s: f64,
        t1_s: f64,
        buckets: usize,
    ) -> Result<String, JsError> {
        let effects = self.effects(&effect_names(effects_json)?)?;
        let p = &self.0.analysis(&effects, window_s).map_err(js)?.prediction;
        to_json(&envelope(&p.t_s, &prediction_series(p), t0_s, t1_s, buckets))
    }

    /// The base plus `effects` (a JSON list of names) fitted here and saved as
    /// `arclab fit --save` writes it (format `arclab-model/1`), `file` naming the record.
    ///
    /// # Errors
    /// Unknown or unfittable effects.
    #[wasm_bindgen(js_name = savedModelJson)]
    pub fn saved_model_json(&mut self, effects_json: &str, file: &str) -> Result<String, JsError> {
        to_json(&self.saved(effects_json, file)?)
    }

    /// The base plus `effects` fitted here, as a saved model of the record `file`.
    fn saved(&mut self, effects_json: &str, file: &str) -> Result<SavedModel, JsError> {
        let effects = self.effects(&effect_names(effects_json)?)?;
        let samples = self.0.signals().len();
        let f = self.0.fitted(&effects).map_err(js)?;
        Ok(SavedModel::new(&f.model, &f.fit, file, samples))
    }

    /// The base plus `effects` fitted here as the lab's stage (a rig as JSON, as the lab's
    /// link takes it): [`SavedModel::lab_rig`] on the paper's travel and amplifier, the
    /// forces divided by `u_gain` (the record's force unit per volt of the lab's
    /// command; needed when the record is in newtons).
    ///
    /// # Errors
    /// Unknown or unfittable effects, a record in N or A without `u_gain`.
    #[wasm_bindgen(js_name = labRigJson)]
    pub fn lab_rig_json(&mut self, effects_json: &str, u_gain: Option<f64>) -> Result<String, JsError> {
        let saved = self.saved(effects_json, "")?;
        to_json(&saved.lab_rig(u_gain, &crate::sim::plant::Rig::paper()).map_err(js)?)
    }

    /// A saved model (`arclab fit --save`'s JSON, `source` naming its file) judged on
    /// this record, nothing refitted, beside the same effects refitted here, and in the
    /// record's own loop when it names its controller
    /// ([`crate::identify::session::Validation`], as `arclab compare` prints it).
    ///
    /// # Errors
    /// Text that is not a saved model, a model in another force unit.
    #[wasm_bindgen(js_name = compareJson)]
    pub fn compare_json(&mut self, saved_json: &str, source: &str) -> Result<String, JsError> {
        let saved = SavedModel::parse(saved_json, source).map_err(js)?;
        let lp = self.0.own_loop().map_err(js)?;
        let v = self.0.validate_saved(&saved, lp.as_ref()).map_err(js)?;
        let mut out = serde_json::to_value(&v).map_err(|e| JsError::new(&e.to_string()))?;
        out["source"] = serde_json::to_value(&saved.source).map_err(|e| JsError::new(&e.to_string()))?;
        out["effects"] = serde_json::to_value(saved.kinds()).map_err(|e| JsError::new(&e.to_string()))?;
        to_json(&out)
    }

    /// The figures of a model without its diagnosis (for a ladder rung):
    /// `{effects, residual_rms_v, heldout_rms_v, fit_percent}` as JSON.
    ///
    /// # Errors
    /// Unknown or unfittable effects.
    pub fn rung(&mut self, effects_json: &str) -> Result<String, JsError> {
        let names = effect_names(effects_json)?;
        let effects = self.effects(&names)?;
        let f = &self.0.fitted(&effects).map_err(js)?.fit;
        to_json(&serde_json::json!({
            "effects": names,
            "residual_rms_v": f.residual_rms,
            "heldout_rms_v": f.heldout_rms,
            "fit_percent": f.fit_percent,
        }))
    }
}

/// Names of the shipped mysteries, as a JSON list (the answers are not included).
#[wasm_bindgen(js_name = mysteryNamesJson)]
pub fn mystery_names_json() -> Result<String, JsError> {
    to_json(&mysteries().iter().map(|m| m.name).collect::<Vec<_>>())
}

/// The measurement of a mystery drawn from `seed` (one of the single-effect rigs), as
/// CSV, without its name: for teacher mode.
///
/// # Errors
/// When the experiment fails.
#[wasm_bindgen(js_name = drawnMysteryCsv)]
pub fn drawn_mystery_csv(seed: u32) -> Result<String, JsError> {
    csv_text(&mystery_measurement(DRAWN, u64::from(seed)).map_err(js)?)
}

/// The presliding step experiment (the paper's Fig. 2, open loop, 20 nm laser) on a
/// mystery rig, as CSV without its name; `name` = `drawn` picks one from `seed`.
///
/// # Errors
/// An unknown mystery (the message lists them), or a failed run.
#[wasm_bindgen(js_name = mysteryStepsCsv)]
pub fn mystery_steps_csv(name: &str, seed: u32) -> Result<String, JsError> {
    let hidden = hidden_effects(name, u64::from(seed)).map_err(js)?;
    csv_text(&measure(step_experiment(&hidden, u64::from(seed))).map_err(js)?)
}
