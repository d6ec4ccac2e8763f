//! WebAssembly bindings of the model page: a measurement held in wasm memory, analysed
//! against any model version (base plus effects), its views as JSON, and the mystery
//! rigs for teacher mode. Thin wrappers over [`crate::identify::views`].

use wasm_bindgen::prelude::*;

use crate::identify::mystery::{
    hidden_effects, measure, mysteries, mystery_measurement, step_experiment, DRAWN,
};
use crate::identify::views::{analyse, envelope, page_views, prediction_series, Analysis};
use crate::identify::{fit_effects, prepare_measurement, IdentifyConfig, Signals};
use crate::measurement::{parse_csv, write_csv, Measurement};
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
        "comments": m.comments,
    })
}

/// A measurement as CSV text (`t,u,x[,v][,yd]`).
pub(crate) fn csv_text(m: &Measurement) -> Result<String, JsError> {
    let mut out = Vec::new();
    write_csv(m, &mut out).map_err(js)?;
    String::from_utf8(out).map_err(|e| JsError::new(&e.to_string()))
}

/// Analyses kept per session (the current model and the one before, for overlays).
const CACHED: usize = 4;

/// A measurement loaded for the model page: parsed, filtered and differentiated once;
/// every model version is analysed against it.
#[wasm_bindgen]
pub struct ModelSession {
    m: Measurement,
    s: Signals,
    cfg: IdentifyConfig,
    cache: Vec<(String, Analysis)>,
}

#[wasm_bindgen]
impl ModelSession {
    /// Parses CSV text (`t,u,x` with optional `v`, `yd`) and prepares it.
    ///
    /// # Errors
    /// A malformed file: the message names the line and the column.
    #[wasm_bindgen(constructor)]
    pub fn new(csv: &str) -> Result<ModelSession, JsError> {
        let m = parse_csv(csv).map_err(js)?;
        let cfg = IdentifyConfig::default();
        let s = prepare_measurement(&m, &cfg).map_err(js)?;
        Ok(ModelSession { m, s, cfg, cache: Vec::new() })
    }

    /// What was loaded, as JSON: samples, duration, sample rate, travelled range, which
    /// optional columns it has, its comments, and the samples the fits use.
    #[wasm_bindgen(js_name = infoJson)]
    pub fn info_json(&self) -> Result<String, JsError> {
        let mut info = measurement_info(&self.m);
        info["fitted_samples"] = self.s.len().into();
        info["moving_samples"] = self.s.moving.iter().filter(|k| **k).count().into();
        info["cutoff_hz"] = self.cfg.cutoff_hz.into();
        to_json(&info)
    }

    fn analysis(&mut self, effects_json: &str, window_s: f64) -> Result<&Analysis, JsError> {
        let names = effect_names(effects_json)?;
        let key = format!("{}@{window_s}", names.join(","));
        if let Some(i) = self.cache.iter().position(|(k, _)| *k == key) {
            let hit = self.cache.remove(i);
            self.cache.push(hit);
        } else {
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            let a = analyse(&self.m, &self.s, &refs, &self.cfg, window_s).map_err(js)?;
            if self.cache.len() >= CACHED {
                self.cache.remove(0);
            }
            self.cache.push((key, a));
        }
        self.cache.last().map(|(_, a)| a).ok_or_else(|| JsError::new("analysis cache is empty"))
    }

    /// Fits and diagnoses the base plus `effects` (a JSON list of names, in the order
    /// added), with the motion simulated over windows of `window_s`: everything the page
    /// draws, as JSON (see [`crate::identify::views::PageViews`]).
    ///
    /// # Errors
    /// Unknown or unfittable effects, a bad window.
    pub fn analyse(&mut self, effects_json: &str, window_s: f64) -> Result<String, JsError> {
        self.analysis(effects_json, window_s)?;
        let a = self.cache.last().map(|(_, a)| a).ok_or_else(|| JsError::new("analysis cache is empty"))?;
        to_json(&page_views(&self.s, a))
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
        let a = self.analysis(effects_json, window_s)?;
        let p = &a.prediction;
        to_json(&envelope(&p.t_s, &prediction_series(p), t0_s, t1_s, buckets))
    }

    /// The figures of a model without its diagnosis (for a ladder rung):
    /// `{effects, residual_rms_v, heldout_rms_v, fit_percent}` as JSON.
    ///
    /// # Errors
    /// Unknown or unfittable effects.
    pub fn rung(&self, effects_json: &str) -> Result<String, JsError> {
        let names = effect_names(effects_json)?;
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let (_, f) = fit_effects(&self.s, &refs, &self.cfg).map_err(js)?;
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

/// Reads a presliding step experiment given as CSV: `{report, trace}` as JSON, with the
/// report of [`crate::identify::steps::analyse_steps`] and the record decimated over
/// time (`trace.t_s`, `trace.series = [u_v, x_m]`), as `arclab steps --json` prints the
/// report.
///
/// # Errors
/// A malformed file (line and column named), or a record that is not a step experiment.
#[wasm_bindgen(js_name = stepsJson)]
pub fn steps_json(csv: &str) -> Result<String, JsError> {
    let m = parse_csv(csv).map_err(js)?;
    m.validate().map_err(js)?;
    let report = crate::identify::steps::analyse_steps(&m).map_err(js)?;
    let t0 = m.t_s.first().copied().unwrap_or(0.0);
    let trace = envelope(&m.t_s, &[&m.u_v, &m.x_m], t0, t0 + m.duration_s(), 1500);
    let mut out = measurement_info(&m);
    out["report"] = serde_json::to_value(&report).map_err(|e| JsError::new(&e.to_string()))?;
    out["trace"] = serde_json::to_value(&trace).map_err(|e| JsError::new(&e.to_string()))?;
    to_json(&out)
}
