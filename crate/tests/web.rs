//! wasm-bindgen tests, run in headless Chromium: the wasm build gives the same record as
//! the native build (through the committed fixture, checked natively by
//! `golden_record.rs`), and the bindings turn bad input into JS errors with messages.
#![cfg(target_arch = "wasm32")]

mod common;

use arclab::presets::config_for;
use arclab::wasm::{default_config_json, presets_json, Lab};
use common::{compare, golden, Golden, GOLDEN_RUNS};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const FIXTURE: &str = include_str!("fixtures/golden.json");

#[wasm_bindgen_test]
fn wasm_record_matches_native_fixture() {
    let fixture: Vec<Golden> = serde_json::from_str(FIXTURE).expect("fixture parses");
    assert_eq!(fixture.len(), GOLDEN_RUNS.len());
    for (f, (p, c)) in fixture.iter().zip(GOLDEN_RUNS) {
        let here = golden(p, c);
        if let Err(msg) = compare(f, &here, 1e-9) {
            panic!("wasm record differs from native: {msg}");
        }
    }
}

#[wasm_bindgen_test]
fn lab_binding_traces_match_the_core() {
    let cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    let json = serde_json::to_string(&cfg).expect("serialise");
    let mut lab = Lab::new(&json).map_err(JsValue::from).expect("valid config");
    let total = lab.total_samples();
    let mut ran = 0;
    while !lab.finished() {
        ran += lab.advance(1000).map_err(JsValue::from).expect("runs");
    }
    assert_eq!(ran, total);
    let e = lab.column("e").map_err(JsValue::from).expect("column e");
    assert_eq!(e.len(), total);
    let fixture: Vec<Golden> = serde_json::from_str(FIXTURE).expect("fixture parses");
    let f = &fixture[0];
    let je = f.columns.iter().position(|c| c == "e").expect("e kept");
    for (k, row) in f.rows.iter().enumerate() {
        let v = e[k * common::GOLDEN_STRIDE];
        assert!((v - row[je]).abs() <= 1e-9 * 20e-6, "sample {k}: {v} vs {}", row[je]);
    }
    let metrics: serde_json::Value =
        serde_json::from_str(&lab.metrics_json().map_err(JsValue::from).expect("metrics")).expect("json");
    assert!(metrics["max_error_m"].as_f64().expect("number") < 20e-6);
}

#[wasm_bindgen_test]
fn bindings_reject_bad_config_with_message() {
    let good = default_config_json("paper-high-speed", "dcarc").map_err(JsValue::from).expect("config");
    let bad = good.replace("\"sample_rate_hz\":5000.0", "\"sample_rate_hz\":0.0");
    assert_ne!(bad, good, "the sample rate was found in the JSON");
    let err = Lab::new(&bad).err().map(JsValue::from).expect("rejected");
    let msg = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert!(msg.contains("sensor.sample_rate_hz"), "{msg}");

    let err = default_config_json("paper-warp-speed", "dcarc").err().map(JsValue::from).expect("rejected");
    let msg = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert!(msg.contains("paper-high-speed"), "lists the valid presets: {msg}");

    let err = Lab::new("{not json").err().map(JsValue::from).expect("rejected");
    let msg = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert!(msg.contains("configuration"), "{msg}");
    assert!(presets_json().is_ok());
}
