//! WebAssembly bindings: thin wrappers over the core, no physics here.
//!
//! What the page asks during a run crosses as typed objects (serde-wasm-bindgen, no
//! JSON text): a controller into [`Lab::retune`] and [`validate_controller`], and the
//! answers of [`Lab::metrics`], [`Lab::metrics_window`], [`Lab::convergence`],
//! [`Lab::series_names`], [`Lab::config`], [`pid_rule`], [`feasibility`] and
//! [`lesson_verdict`] and [`lesson_summary`] (their TypeScript shapes are the JSDoc types of `web/js/types.js`).
//! A whole configuration goes in as JSON text (once per run: the text the CLI reads and
//! a shared link holds), and so do the core's pure descriptions (`*Json`: read once,
//! memoized by the page, parsed into fresh objects it edits). Bulk numbers never cross
//! as either: traces are read as
//! `Float64Array` copies of Rust-owned columns, or as views through
//! [`Lab::column_ptr`] over wasm memory (rebuilt after each `advance`, since memory
//! growth invalidates views). Every fallible call returns `Result<_, JsError>`, so a
//! Rust error becomes a JS exception carrying its message.

use wasm_bindgen::prelude::*;

use crate::sim::control::{ControllerConfig, ControllerKind, PidGains, CONTROLLER_NAMES, PID_RULE};
use crate::sim::export::write_trace_csv;
use crate::sim::plant::{Effect, EFFECT_NAMES};
use crate::sim::run::{SimConfig, Simulation};
use crate::sim::schema::{controller_schema, effect_schema, sensor_schema};
use crate::teach::presets::{preset, PRESET_NAMES};
use crate::Error;

fn js(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

fn to_json<T: serde::Serialize>(v: &T) -> Result<String, JsError> {
    serde_json::to_string(v).map_err(|e| JsError::new(&e.to_string()))
}

/// A serde value as a plain JS object (maps as objects, `None` as `null`, as
/// `JSON.parse` of serde_json's text would give, but without the text).
pub(crate) fn to_js<T: serde::Serialize>(v: &T) -> Result<JsValue, JsError> {
    let ser = serde_wasm_bindgen::Serializer::json_compatible();
    v.serialize(&ser).map_err(|e| JsError::new(&e.to_string()))
}

/// A controller configuration given as a JS object; a malformed one is named `controller`.
fn controller_from(value: JsValue) -> Result<ControllerConfig, JsError> {
    serde_wasm_bindgen::from_value(value).map_err(|e| JsError::new(&format!("controller: {e}")))
}

/// Installs the panic hook so a Rust panic shows its message in the console.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// Everything the page renders about the core's choices, as one object
/// ([`crate::describe::Description`]): `{controllers: [{kind, short, long, help, family,
/// gains: [{key, label, unit, default, min, max, log, integer, help, group, used}],
/// unused, velocity_gain: {symbol, keys, text} | null, tuning_rule}], presets: [{name,
/// label, description, reported}], sensor: [spec], effects: [{name, physics, params}]}`.
/// Called once when the page starts.
///
/// # Errors
/// Never in practice (the native tests build the same description).
#[wasm_bindgen(js_name = describe)]
pub fn describe() -> Result<JsValue, JsError> {
    to_js(&crate::describe::describe().map_err(js)?)
}

/// The lessons as JSON: `[{id, title, look_at, question, plots, window_s, view_s,
/// events_s, claim, slots, why, configs: [A, B], prediction: {question, choices: [{id,
/// text}]}, setup: {reference, sensor, rig, slots}}]` (`view_s`: the zoom, the window
/// widened to show the run's events) ([`crate::teach::lesson_list::LESSONS`],
/// [`crate::teach::predict::prediction`], [`crate::teach::setup::setup`]).
///
/// # Errors
/// When a lesson's configuration does not build (a bug the native tests catch).
#[wasm_bindgen(js_name = lessonsJson)]
pub fn lessons_json() -> Result<String, JsError> {
    let mut list = Vec::new();
    for l in crate::teach::lesson_list::LESSONS {
        let mut v = serde_json::to_value(l).map_err(|e| JsError::new(&e.to_string()))?;
        let configs = l.configs().map_err(js)?;
        if let Some(obj) = v.as_object_mut() {
            obj.insert(
                "configs".into(),
                serde_json::to_value(configs).map_err(|e| JsError::new(&e.to_string()))?,
            );
            obj.insert(
                "view_s".into(),
                serde_json::to_value(l.view_s().map_err(js)?).map_err(|e| JsError::new(&e.to_string()))?,
            );
            obj.insert(
                "events_s".into(),
                serde_json::to_value(l.events_s().map_err(js)?).map_err(|e| JsError::new(&e.to_string()))?,
            );
            obj.insert(
                "prediction".into(),
                serde_json::to_value(crate::teach::predict::prediction(l))
                    .map_err(|e| JsError::new(&e.to_string()))?,
            );
            obj.insert(
                "setup".into(),
                serde_json::to_value(crate::teach::setup::setup(l).map_err(js)?)
                    .map_err(|e| JsError::new(&e.to_string()))?,
            );
        }
        list.push(v);
    }
    to_json(&list)
}

/// The verdict of lesson `id` on the runs of slots A and B (their figures over the
/// lesson's window), as an object `{held, claim, explanation}`.
///
/// # Errors
/// An unknown lesson id.
#[wasm_bindgen(js_name = lessonVerdict)]
pub fn lesson_verdict(id: &str, a: &Lab, b: &Lab) -> Result<JsValue, JsError> {
    let l = crate::teach::lesson_list::lesson(id).map_err(js)?;
    let fa = l.figures(a.0.trace(), a.0.config());
    let fb = l.figures(b.0.trace(), b.0.config());
    to_js(&l.evaluate(&fa, &fb))
}

/// Which of lesson `id`'s prediction choices the runs of slots A and B bear out (their
/// figures over the lesson's window): the choice's id, or `undefined` when a run lacks
/// the figure ([`crate::teach::predict::outcome`]).
///
/// # Errors
/// An unknown lesson id.
#[wasm_bindgen(js_name = lessonOutcome)]
pub fn lesson_outcome(id: &str, a: &Lab, b: &Lab) -> Result<Option<String>, JsError> {
    let l = crate::teach::lesson_list::lesson(id).map_err(js)?;
    let fa = l.figures(a.0.trace(), a.0.config());
    let fb = l.figures(b.0.trace(), b.0.config());
    Ok(crate::teach::predict::outcome(l, &fa, &fb).map(str::to_string))
}

/// Lesson `id`'s counterfactual: its own setup rerun with its mechanism removed, as an
/// object `{held, ratio, text}` ([`crate::teach::lessons::run_counterfactual`]; two
/// simulations, run when asked: the page asks when the Why is opened).
///
/// # Errors
/// An unknown lesson id, or a run that fails (a bug the native tests catch).
#[wasm_bindgen(js_name = lessonCounterfactual)]
pub fn lesson_counterfactual(id: &str) -> Result<JsValue, JsError> {
    let l = crate::teach::lesson_list::lesson(id).map_err(js)?;
    let (v, _) = crate::teach::lessons::run_counterfactual(l).map_err(js)?;
    to_js(&v)
}

/// Every lesson and its counterfactual run, summed up (as `arclab lesson --summary`):
/// `{rows, tallies, even, lines, csv, even_within}` ([`crate::teach::summary::Summary`], its
/// [`lines`](crate::teach::summary::Summary::lines) and its
/// [`csv`](crate::teach::summary::Summary::csv)). Runs 4 simulations per lesson: about
/// a second or more.
///
/// # Errors
/// When a lesson's configuration does not build or a run diverges (bugs the native
/// tests catch).
#[wasm_bindgen(js_name = lessonSummary)]
pub fn lesson_summary() -> Result<JsValue, JsError> {
    let s = crate::teach::summary::summary().map_err(js)?;
    #[derive(serde::Serialize)]
    struct Out<'a> {
        #[serde(flatten)]
        summary: &'a crate::teach::summary::Summary,
        lines: Vec<String>,
        csv: String,
        even_within: f64,
    }
    let even_within = crate::teach::summary::EVEN_WITHIN;
    to_js(&Out { summary: &s, lines: s.lines(), csv: s.csv(), even_within })
}

/// The presets as JSON: `[{name, description, reported}]`.
#[wasm_bindgen(js_name = presetsJson)]
pub fn presets_json() -> Result<String, JsError> {
    let mut list = Vec::new();
    for name in PRESET_NAMES {
        let p = preset(name).map_err(js)?;
        list.push(serde_json::json!({
            "name": p.name,
            "description": p.description,
            "reported": p.reported,
        }));
    }
    to_json(&list)
}

/// The full configuration of a preset run with a controller at its default gains.
///
/// # Errors
/// An unknown preset or controller name.
#[wasm_bindgen(js_name = defaultConfigJson)]
pub fn default_config_json(preset_name: &str, controller: &str) -> Result<String, JsError> {
    let p = preset(preset_name).map_err(js)?;
    let c = ControllerConfig::default_named(controller).map_err(js)?;
    to_json(&p.config(c))
}

/// The default gains of a controller, as JSON (`{"type": "dcarc", ...}`).
///
/// # Errors
/// An unknown controller name (the message lists the valid ones).
#[wasm_bindgen(js_name = defaultControllerJson)]
pub fn default_controller_json(name: &str) -> Result<String, JsError> {
    to_json(&ControllerConfig::default_named(name).map_err(js)?)
}

/// The typical instance of an effect, as JSON (`{"type": "cogging", ...}`).
///
/// # Errors
/// An unknown effect name.
#[wasm_bindgen(js_name = typicalEffectJson)]
pub fn typical_effect_json(name: &str) -> Result<String, JsError> {
    to_json(&Effect::typical(name).map_err(js)?)
}

/// The plain-language physics of an effect (one or two sentences), as the rig panel
/// shows it.
///
/// # Errors
/// An unknown effect name.
#[wasm_bindgen(js_name = effectExplanation)]
pub fn effect_explanation(name: &str) -> Result<String, JsError> {
    Ok(Effect::typical(name).map_err(js)?.explanation().to_string())
}

/// Names of the controllers, effects and presets, as JSON `{controllers, effects, presets}`.
#[wasm_bindgen(js_name = namesJson)]
pub fn names_json() -> Result<String, JsError> {
    to_json(&serde_json::json!({
        "controllers": CONTROLLER_NAMES,
        "effects": EFFECT_NAMES,
        "presets": PRESET_NAMES,
    }))
}

/// The editable gains of a controller (label, unit, default, range), as JSON.
///
/// # Errors
/// An unknown controller name.
#[wasm_bindgen(js_name = controllerSchemaJson)]
pub fn controller_schema_json(name: &str) -> Result<String, JsError> {
    to_json(&controller_schema(ControllerKind::parse(name).map_err(js)?).map_err(js)?)
}

/// The editable parameters of an effect, as JSON.
///
/// # Errors
/// An unknown effect name.
#[wasm_bindgen(js_name = effectSchemaJson)]
pub fn effect_schema_json(name: &str) -> Result<String, JsError> {
    to_json(&effect_schema(name).map_err(js)?)
}

/// The editable sensor values, as JSON.
///
/// # Errors
/// Never in practice.
#[wasm_bindgen(js_name = sensorSchemaJson)]
pub fn sensor_schema_json() -> Result<String, JsError> {
    to_json(&sensor_schema().map_err(js)?)
}

/// The number of samples a configuration's run records (per slot), after validating it,
/// so the page can refuse a run too long for a browser tab before allocating it.
///
/// # Errors
/// Invalid JSON or an invalid configuration, with the offending field named.
#[wasm_bindgen(js_name = sampleCount)]
pub fn sample_count(config_json: &str) -> Result<usize, JsError> {
    let cfg: SimConfig =
        serde_json::from_str(config_json).map_err(|e| JsError::new(&format!("configuration: {e}")))?;
    cfg.validate().map_err(js)?;
    Ok(cfg.sample_count())
}

/// Checks a controller configuration alone (its gains and bounds, and its error pole
/// against the loop's `sample_rate_hz`), given as a JS object, as [`Lab::retune`] checks
/// it: what a gain edit changes, when no run is in progress to retune. The other parts
/// of a configuration do not depend on the controller.
///
/// # Errors
/// A malformed controller or an invalid value (named `controller.<gain>`).
#[wasm_bindgen(js_name = validateController)]
pub fn validate_controller(controller: JsValue, sample_rate_hz: f64) -> Result<(), JsError> {
    controller_from(controller)?.validate_at(sample_rate_hz).map_err(js)
}

/// Checks a whole configuration without running it; the error names the first bad value.
///
/// # Errors
/// Invalid JSON or an invalid value.
#[wasm_bindgen(js_name = validateConfig)]
pub fn validate_config(config_json: &str) -> Result<(), JsError> {
    let cfg: SimConfig =
        serde_json::from_str(config_json).map_err(|e| JsError::new(&format!("configuration: {e}")))?;
    cfg.validate().map_err(js)
}

/// Can the amplifier drive the reference of a configuration at all? The inverse-dynamics
/// check of [`crate::sim::feasibility::check`] (verdict, peak input and its parts, message),
/// as an object, before anything runs.
///
/// # Errors
/// Invalid JSON or an invalid configuration, with the offending field named.
#[wasm_bindgen(js_name = feasibility)]
pub fn feasibility(config_json: &str) -> Result<JsValue, JsError> {
    let cfg: SimConfig =
        serde_json::from_str(config_json).map_err(|e| JsError::new(&format!("configuration: {e}")))?;
    to_js(&crate::sim::feasibility::check(&cfg).map_err(js)?)
}

/// PID's stated tuning rule for an ARC loop of error bandwidth `k1_per_s` and feedback
/// gain `ks_v_s_per_m` ([`PidGains::same_bandwidth`]), as an object `{gains, rule}`:
/// `gains` in the controller's own keys (`kp_v_per_m`, ...), `rule` the text of
/// [`PID_RULE`].
///
/// # Errors
/// A non-positive or non-finite `k1_per_s` or `ks_v_s_per_m`.
#[wasm_bindgen(js_name = pidRule)]
pub fn pid_rule(k1_per_s: f64, ks_v_s_per_m: f64) -> Result<JsValue, JsError> {
    crate::error::check_positive("controller.k1_per_s", k1_per_s).map_err(js)?;
    crate::error::check_positive("controller.ks_v_s_per_m", ks_v_s_per_m).map_err(js)?;
    let gains = PidGains::same_bandwidth(k1_per_s, ks_v_s_per_m);
    gains.validate("controller.").map_err(js)?;
    to_js(&serde_json::json!({ "gains": gains, "rule": PID_RULE }))
}

/// Diagnoses a measurement given as CSV text against the base model plus `effects`
/// (a JSON list of catalogue names): the same result as `arclab diagnose --json`.
///
/// # Errors
/// A malformed file (the message names the line and column) or unknown effects.
#[wasm_bindgen(js_name = diagnoseCsv)]
pub fn diagnose_csv(csv: &str, effects_json: &str) -> Result<String, JsError> {
    use crate::identify::{candidates_named, IdentifyConfig, Session};
    let names: Vec<String> =
        serde_json::from_str(effects_json).map_err(|e| JsError::new(&format!("effects: {e}")))?;
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let data = crate::identify::data::measurement::parse_csv(csv).map_err(js)?;
    let mut session = Session::new(data, IdentifyConfig::default()).map_err(js)?;
    session.checked().map_err(js)?;
    let effects = candidates_named(&refs).map_err(js)?;
    to_json(session.diagnosis(&effects).map_err(js)?)
}

/// The measurement of a mystery rig as CSV (`t,u,x,yd`), for teacher mode.
///
/// # Errors
/// An unknown mystery (the message lists them).
#[wasm_bindgen(js_name = mysteryCsv)]
pub fn mystery_csv(name: &str, seed: u32) -> Result<String, JsError> {
    crate::bindings::model::csv_text(
        &crate::teach::mysteries::mystery_measurement(name, u64::from(seed)).map_err(js)?,
    )
}

/// A simulation session held in wasm memory; JS keeps only this handle.
#[wasm_bindgen]
pub struct Lab(Simulation);

#[wasm_bindgen]
impl Lab {
    /// A session for a configuration given as JSON.
    ///
    /// # Errors
    /// Invalid JSON or an invalid configuration, with the offending field named.
    #[wasm_bindgen(constructor)]
    pub fn new(config_json: &str) -> Result<Lab, JsError> {
        console_error_panic_hook::set_once();
        let cfg: SimConfig =
            serde_json::from_str(config_json).map_err(|e| JsError::new(&format!("configuration: {e}")))?;
        Simulation::new(cfg).map(Lab).map_err(js)
    }

    /// Runs up to `samples` more samples; returns how many ran.
    ///
    /// # Errors
    /// When the run diverges (the message says when and why).
    pub fn advance(&mut self, samples: usize) -> Result<usize, JsError> {
        self.0.advance(samples).map_err(js)
    }

    /// Replaces the controller's gains during the run (live tuning), keeping its state:
    /// the controller, given as a JS object, is checked and applied in one call, and a
    /// refused one changes nothing (the page's gain edit is this one call).
    ///
    /// # Errors
    /// A malformed controller, an invalid gain (named `controller.<gain>`), or another
    /// controller kind.
    pub fn retune(&mut self, controller: JsValue) -> Result<(), JsError> {
        self.0.retune(controller_from(controller)?).map_err(js)
    }

    /// The configuration being run (with the current gains), as an object.
    ///
    /// # Errors
    /// Never in practice (a configuration always serializes).
    pub fn config(&self) -> Result<JsValue, JsError> {
        to_js(self.0.config())
    }

    /// Simulation time reached \[s\].
    #[wasm_bindgen(js_name = timeS)]
    pub fn time_s(&self) -> f64 {
        self.0.time_s()
    }

    /// Sample period \[s\].
    #[wasm_bindgen(js_name = samplePeriodS)]
    pub fn sample_period_s(&self) -> f64 {
        self.0.config().sensor.sample_period_s()
    }

    /// A reference column over the whole run (`t`, `yd`, `vd`, `ad`, `phase`), before
    /// anything has run.
    ///
    /// # Errors
    /// An unknown column name.
    #[wasm_bindgen(js_name = referenceColumn)]
    pub fn reference_column(&self, name: &str) -> Result<Vec<f64>, JsError> {
        self.0.reference_column(name).map_err(js)
    }

    /// The rig's true value of estimate `index` at every recorded sample.
    ///
    /// # Errors
    /// When there is no such estimate.
    #[wasm_bindgen(js_name = truthColumn)]
    pub fn truth_column(&self, index: usize) -> Result<Vec<f64>, JsError> {
        self.0.estimate_truth(index).map_err(js)
    }

    /// Per-pixel min/max decimation of a column against time over `[t0, t1]`:
    /// returns `[x0..xn, y0..yn]` concatenated (`2n` values).
    ///
    /// # Errors
    /// An unknown column name.
    pub fn decimated(&self, name: &str, t0: f64, t1: f64, buckets: usize) -> Result<Vec<f64>, JsError> {
        let t = self.0.trace();
        let y = t.column(name).map_err(js)?;
        let (mut xs, ys) = crate::decimate::min_max(&t.t_s, y, t0, t1, buckets);
        xs.extend(ys);
        Ok(xs)
    }

    /// Per-pixel min/max decimation, laid out as [`Lab::decimated`] returns a column, of
    /// a series the record does not hold as a column: `truth<k>`, the rig's true value of
    /// estimate `k` at every recorded sample, or a reference column (`yd`, `vd`, `ad`,
    /// `phase`) over the whole run, drawn before the run reaches it.
    ///
    /// # Errors
    /// No such estimate, or an unknown reference column.
    #[wasm_bindgen(js_name = decimatedSeries)]
    pub fn decimated_series(
        &self,
        name: &str,
        t0: f64,
        t1: f64,
        buckets: usize,
    ) -> Result<Vec<f64>, JsError> {
        let (mut xs, ys) = match name.strip_prefix("truth") {
            Some(k) => {
                let index = k.parse().map_err(|_| {
                    JsError::new(&format!("series {name}: expected truth<k>, k an estimate's index"))
                })?;
                let y = self.0.estimate_truth(index).map_err(js)?;
                crate::decimate::min_max(&self.0.trace().t_s, &y, t0, t1, buckets)
            }
            None => {
                let t = self.0.reference_column("t").map_err(js)?;
                let y = self.0.reference_column(name).map_err(js)?;
                crate::decimate::min_max(&t, &y, t0, t1, buckets)
            }
        };
        xs.extend(ys);
        Ok(xs)
    }

    /// The record so far as CSV (the measurement format `t,u,x` first).
    ///
    /// # Errors
    /// When formatting fails.
    pub fn csv(&self) -> Result<String, JsError> {
        let mut out = Vec::new();
        let comments = vec![format!("arclab page export, controller {}", self.0.config().controller.name())];
        write_trace_csv(self.0.trace(), &comments, &mut out).map_err(js)?;
        String::from_utf8(out).map_err(|e| JsError::new(&e.to_string()))
    }

    /// The error that stopped the run, if any.
    #[wasm_bindgen(js_name = errorMessage)]
    pub fn error_message(&self) -> Option<String> {
        self.0.error().map(|e| e.to_string())
    }

    /// True at the end of the run or after an error.
    pub fn finished(&self) -> bool {
        self.0.is_finished()
    }

    /// Samples recorded so far.
    pub fn len(&self) -> usize {
        self.0.trace().len()
    }

    /// True when nothing has been recorded yet.
    #[wasm_bindgen(js_name = isEmpty)]
    pub fn is_empty(&self) -> bool {
        self.0.trace().is_empty()
    }

    /// Total samples of the run.
    #[wasm_bindgen(js_name = totalSamples)]
    pub fn total_samples(&self) -> usize {
        self.0.total_samples()
    }

    /// The figures so far ([`crate::sim::metrics::Metrics`]), as an object.
    ///
    /// # Errors
    /// Never in practice (the figures always serialize).
    pub fn metrics(&self) -> Result<JsValue, JsError> {
        to_js(&self.0.metrics())
    }

    /// The figures over the samples with `t0_s <= t <= t1_s` (the plots' zoomed window,
    /// or a lesson's), as an object: [`crate::sim::metrics::Metrics::compute_window`], the
    /// same computation as `arclab simulate --window t0,t1`.
    ///
    /// # Errors
    /// A window that is not two finite times with `t0_s < t1_s`.
    #[wasm_bindgen(js_name = metricsWindow)]
    pub fn metrics_window(&self, t0_s: f64, t1_s: f64) -> Result<JsValue, JsError> {
        if !(t0_s.is_finite() && t1_s.is_finite() && t0_s < t1_s) {
            return Err(JsError::new(&format!(
                "figures window: expected two finite times t0 < t1 in seconds, got {t0_s} and {t1_s}"
            )));
        }
        to_js(&crate::sim::metrics::Metrics::compute_window(
            self.0.trace(),
            &self.0.config().metrics,
            t0_s,
            t1_s,
        ))
    }

    /// Whether each parameter estimate converged on the record so far
    /// ([`crate::sim::convergence::assess`]: status, time constant, final value, drift,
    /// message), as an array of objects; empty for a controller that estimates nothing.
    ///
    /// # Errors
    /// Never in practice (the assessment always serializes).
    pub fn convergence(&self) -> Result<JsValue, JsError> {
        to_js(&crate::sim::convergence::assess(self.0.trace(), self.0.config()))
    }

    /// Names of the control terms and estimates, as an object `{terms, estimates}`.
    ///
    /// # Errors
    /// Never in practice (two lists of names always serialize).
    #[wasm_bindgen(js_name = seriesNames)]
    pub fn series_names(&self) -> Result<JsValue, JsError> {
        let t = self.0.trace();
        to_js(&serde_json::json!({"terms": t.term_names, "estimates": t.estimate_names}))
    }

    /// A copy of a column (see [`crate::sim::run::Trace::column`] for the names).
    ///
    /// # Errors
    /// An unknown column name.
    pub fn column(&self, name: &str) -> Result<Vec<f64>, JsError> {
        self.0.trace().column(name).map(<[f64]>::to_vec).map_err(js)
    }

    /// Address of a column in wasm memory, for a zero-copy `Float64Array` view of
    /// `len()` values. Valid until the next call that runs samples.
    ///
    /// # Errors
    /// An unknown column name.
    #[wasm_bindgen(js_name = columnPtr)]
    pub fn column_ptr(&self, name: &str) -> Result<*const f64, JsError> {
        self.0.trace().column(name).map(<[f64]>::as_ptr).map_err(js)
    }
}
