//! WebAssembly bindings: thin wrappers over the core, no physics here.
//!
//! Configurations and figures cross the boundary as JSON text (serde on the Rust
//! side, `JSON.parse` on the JS side); bulk numbers never do: traces are read as
//! `Float64Array` copies of Rust-owned columns, or as views through
//! [`Lab::column_ptr`] over wasm memory (rebuilt after each `advance`, since memory
//! growth invalidates views). Every fallible call returns `Result<_, JsError>`, so a
//! Rust error becomes a JS exception carrying its message.

use wasm_bindgen::prelude::*;

use crate::control::ControllerConfig;
use crate::presets::{preset, PRESET_NAMES};
use crate::sim::{SimConfig, Simulation};
use crate::Error;

fn js(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

fn to_json<T: serde::Serialize>(v: &T) -> Result<String, JsError> {
    serde_json::to_string(v).map_err(|e| JsError::new(&e.to_string()))
}

/// Installs the panic hook so a Rust panic shows its message in the console.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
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
    let c = ControllerConfig::default_for(controller).map_err(js)?;
    to_json(&p.config(c))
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

    /// The figures so far, as JSON.
    #[wasm_bindgen(js_name = metricsJson)]
    pub fn metrics_json(&self) -> Result<String, JsError> {
        to_json(&self.0.metrics())
    }

    /// Names of the control terms and estimates, as JSON `{terms, estimates}`.
    #[wasm_bindgen(js_name = namesJson)]
    pub fn names_json(&self) -> Result<String, JsError> {
        let t = self.0.trace();
        to_json(&serde_json::json!({"terms": t.term_names, "estimates": t.estimate_names}))
    }

    /// A copy of a column (see [`crate::sim::Trace::column`] for the names).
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
