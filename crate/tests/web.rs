//! wasm-bindgen tests, run in headless Chromium: the wasm build gives the same record as
//! the native build (through the committed fixture, checked natively by
//! `golden_record.rs`), and the bindings turn bad input into JS errors with messages.
#![cfg(target_arch = "wasm32")]

mod common;

use arclab::bindings::lab::{default_config_json, presets_json, Lab};
use arclab::teach::presets::config_for;
use common::{compare, golden, Golden, GOLDEN_RUNS};
use wasm_bindgen::{JsError, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// A typed answer of the bindings read back into a Rust type (`serde_json::Value` to look
/// into it): the object the page receives, with no JSON text in between.
fn typed<T: serde::de::DeserializeOwned>(answer: Result<JsValue, JsError>) -> T {
    let v = answer.map_err(JsValue::from).expect("an answer");
    serde_wasm_bindgen::from_value(v).expect("a serde value")
}

/// JSON text as the plain JS object the page passes.
fn object(json: &str) -> JsValue {
    js_sys::JSON::parse(json).expect("JSON")
}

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
    let metrics: serde_json::Value = typed(lab.metrics());
    assert!(metrics["max_error_m"].as_f64().expect("number") < 20e-6);
    let names: serde_json::Value = typed(lab.series_names());
    assert_eq!(names["estimates"].as_array().map(Vec::len), Some(4), "DCARC's four estimates: {names}");
    assert!(names["terms"].as_array().is_some_and(|t| !t.is_empty()), "{names}");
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

#[wasm_bindgen_test]
fn live_tuning_and_page_helpers_work_in_wasm() {
    use arclab::bindings::lab::{
        controller_schema_json, default_controller_json, validate_config, validate_controller,
    };
    let cfg = default_config_json("paper-high-speed", "pid").map_err(JsValue::from).expect("config");
    let mut lab = Lab::new(&cfg).map_err(JsValue::from).expect("valid");
    let total = lab.total_samples();
    assert_eq!(lab.reference_column("yd").map_err(JsValue::from).expect("yd").len(), total);
    lab.advance(2000).map_err(JsValue::from).expect("runs");

    let bad = default_controller_json("pid")
        .map_err(JsValue::from)
        .expect("pid")
        .replace("\"kd_v_s_per_m\":600.0", "\"kd_v_s_per_m\":-3.0");
    // The page's gain edit: one call checks the controller (a typed object) and retunes.
    let err = lab.retune(object(&bad)).err().map(JsValue::from).expect("rejected");
    let msg = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert!(msg.contains("controller.kd_v_s_per_m"), "{msg}");
    let config: serde_json::Value = typed(lab.config());
    assert_eq!(config["controller"]["kd_v_s_per_m"], 600.0, "a refused retune changes nothing");
    // With no run to retune, the controller alone is validated, with the same message.
    let err = validate_controller(object(&bad), 5000.0).err().map(JsValue::from).expect("rejected");
    let again = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert_eq!(again, msg, "validateController says what retune says");
    let err =
        validate_controller(JsValue::from_str("pid"), 5000.0).err().map(JsValue::from).expect("rejected");
    let msg = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert!(msg.starts_with("controller: "), "{msg}");

    let good = default_controller_json("pid").map_err(JsValue::from).expect("pid");
    assert!(validate_controller(object(&good), 5000.0).is_ok());
    // An error pole no sampled loop follows is refused, with the limit at the loop's rate.
    let mut fast: serde_json::Value =
        serde_json::from_str(&default_controller_json("dcarc").map_err(JsValue::from).expect("dcarc"))
            .expect("JSON");
    fast["k1_per_s"] = serde_json::json!(1e300);
    let err =
        validate_controller(object(&fast.to_string()), 5000.0).err().map(JsValue::from).expect("rejected");
    let msg = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert!(msg.contains("controller.k1_per_s") && msg.contains("k1 < 10000 1/s"), "{msg}");
    let faster = good.replace("\"kd_v_s_per_m\":600.0", "\"kd_v_s_per_m\":700.0");
    lab.retune(object(&faster)).map_err(JsValue::from).expect("valid retune");
    let config: serde_json::Value = typed(lab.config());
    assert_eq!(config["controller"]["kd_v_s_per_m"], 700.0, "the session runs the new gain");
    lab.advance(total).map_err(JsValue::from).expect("runs");
    assert!(lab.finished());

    let dec = lab.decimated("e", 0.0, 2.6, 300).map_err(JsValue::from).expect("decimated");
    assert!(dec.len() <= 2 * 600 + 4 && dec.len() % 2 == 0 && !dec.is_empty());
    let csv = lab.csv().map_err(JsValue::from).expect("csv");
    assert_eq!(csv.lines().filter(|l| !l.starts_with('#')).count(), total + 1);

    let schema: serde_json::Value =
        serde_json::from_str(&controller_schema_json("dcarc").map_err(JsValue::from).expect("schema"))
            .expect("json");
    assert_eq!(schema[0]["key"], "k1_per_s");
    assert_eq!(schema[0]["default"], 400.0);
    let bad_cfg = cfg.replace("\"kp_v_per_m\":240000.0", "\"kp_v_per_m\":\"fast\"");
    assert!(validate_config(&bad_cfg).is_err());
}

#[wasm_bindgen_test]
fn diagnosis_in_wasm_names_the_hidden_effect_like_native() {
    use arclab::bindings::lab::{diagnose_csv, mystery_csv};
    let csv = mystery_csv("bumpy-road", 3).map_err(JsValue::from).expect("mystery");
    let d: serde_json::Value =
        serde_json::from_str(&diagnose_csv(&csv, "[]").map_err(JsValue::from).expect("diagnoses"))
            .expect("json");
    assert_eq!(d["verdict"], "cogging");
    let pitch = d["candidates"][0]["params"]["cogging_pitch"].as_f64().expect("pitch");
    assert!((pitch - 0.02).abs() < 4e-4, "pitch {pitch}");
    let bad = csv.replacen("\n0", "\nzero", 1);
    let err = diagnose_csv(&bad, "[]").err().map(JsValue::from).expect("rejected");
    let msg = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert!(msg.contains("line") && msg.contains("\"t\""), "{msg}");
}

#[wasm_bindgen_test]
fn model_session_diagnoses_adds_the_effect_and_rejects_bad_files() {
    use arclab::bindings::lab::{diagnose_csv, mystery_csv};
    use arclab::bindings::model::ModelSession;
    let csv = mystery_csv("bumpy-road", 3).map_err(JsValue::from).expect("mystery");
    let mut session = ModelSession::new(&csv).map_err(JsValue::from).expect("parses");
    let views: serde_json::Value =
        serde_json::from_str(&session.analyse("[]", 0.1).map_err(JsValue::from).expect("analyses"))
            .expect("json");
    let direct: serde_json::Value =
        serde_json::from_str(&diagnose_csv(&csv, "[]").map_err(JsValue::from).expect("diagnoses"))
            .expect("json");
    assert_eq!(views["diagnosis"]["verdict"], direct["verdict"], "the page's session and diagnoseCsv agree");
    assert_eq!(views["diagnosis"]["verdict"], "cogging");
    let mut rung = |effects: &str| -> f64 {
        let r: serde_json::Value =
            serde_json::from_str(&session.rung(effects).map_err(JsValue::from).expect("fits")).expect("json");
        r["heldout_rms_v"].as_f64().expect("rms")
    };
    let (before, after) = (rung("[]"), rung("[\"cogging\"]"));
    assert!(after < 0.6 * before, "adding cogging lowers the held-out residual: {before} -> {after} V");
    let bad = csv.replacen("\n0", "\nzero", 1);
    let err = ModelSession::new(&bad).err().map(JsValue::from).expect("rejected");
    let msg = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert!(msg.contains("line") && msg.contains("\"t\""), "{msg}");
    assert!(!session.is_steps(), "a sweep is a motion record");
}

#[wasm_bindgen_test]
fn model_session_reads_a_record_at_rest_as_the_presliding_experiment() {
    use arclab::bindings::model::{mystery_steps_csv, ModelSession};
    let csv = mystery_steps_csv("springy-start", 3).map_err(JsValue::from).expect("mystery");
    let mut session = ModelSession::new(&csv).map_err(JsValue::from).expect("parses");
    assert!(session.is_steps(), "at rest under input steps");
    let steps: serde_json::Value =
        serde_json::from_str(&session.steps_json().map_err(JsValue::from).expect("reads the steps"))
            .expect("json");
    let sigma0 = steps["report"]["sigma0_v_per_m"].as_f64().expect("sigma0");
    assert!((sigma0 - 5000.0).abs() < 500.0, "springy-start's bristles: sigma0 = {sigma0}");
    let err = session.rung("[]").err().map(JsValue::from).expect("no motion to fit");
    let msg = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert!(msg.contains("arclab steps"), "{msg}");
}

/// The paper's high-speed run with the rig panel's payload effect at `mass_ratio`.
fn payload_config(mass_ratio: f64) -> arclab::sim::run::SimConfig {
    let mut cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    cfg.rig
        .effects
        .push(arclab::sim::plant::Effect::Payload(arclab::effects::Payload { time_s: 1.0, mass_ratio }));
    cfg
}

#[wasm_bindgen_test]
fn feasibility_binding_matches_the_core_and_tells_the_infeasible_payload() {
    use arclab::bindings::lab::feasibility;
    use arclab::sim::feasibility::check;
    for (ratio, verdict) in [(1.3, "feasible"), (2.0, "infeasible")] {
        let cfg = payload_config(ratio);
        let json = serde_json::to_string(&cfg).expect("serialise");
        let page: serde_json::Value = typed(feasibility(&json));
        let core = check(&cfg).expect("core check");
        assert_eq!(page["verdict"], verdict, "payload x{ratio}: {}", page["message"]);
        let peak = page["peak_v"].as_f64().expect("peak");
        assert!(
            (peak - core.peak_v).abs() <= 1e-12 * core.peak_v.abs().max(1.0),
            "{peak} vs {}",
            core.peak_v
        );
        assert_eq!(page["message"].as_str(), Some(core.message.as_str()));
        assert_eq!(page["limit_v"].as_f64(), core.limit_v);
    }
    // x2 at 1 s on the 2 m/s run needs about 11.7 V of the 10 V amplifier (native figure).
    let x2 = check(&payload_config(2.0)).expect("core check");
    assert!((x2.peak_v - 11.7).abs() < 0.1, "peak {}", x2.peak_v);
    assert!(x2.message.contains("Infeasible") && x2.message.contains(" V"), "{}", x2.message);

    let err = feasibility("{not json").err().map(JsValue::from).expect("rejected");
    let msg = js_sys::Error::from(err).message().as_string().unwrap_or_default();
    assert!(msg.contains("configuration"), "{msg}");
}

#[wasm_bindgen_test]
fn pid_rule_binding_gives_the_rule_and_its_words() {
    use arclab::bindings::lab::{default_controller_json, pid_rule};
    use arclab::sim::control::{PidGains, PID_RULE};
    let rule: serde_json::Value = typed(pid_rule(400.0, 600.0));
    assert_eq!(rule["rule"].as_str(), Some(PID_RULE));
    let defaults: serde_json::Value =
        serde_json::from_str(&default_controller_json("pid").map_err(JsValue::from).expect("pid"))
            .expect("json");
    for key in ["kp_v_per_m", "ki_v_per_m_s", "kd_v_s_per_m", "derivative_cutoff_hz", "integral_limit_v"] {
        assert_eq!(
            rule["gains"][key].as_f64(),
            defaults[key].as_f64(),
            "PID's default {key} is the rule at k1 = 400, ks = 600"
        );
    }
    let other: serde_json::Value = typed(pid_rule(500.0, 300.0));
    let core = PidGains::same_bandwidth(500.0, 300.0);
    assert_eq!(other["gains"]["kp_v_per_m"].as_f64(), Some(core.kp_v_per_m));
    assert_eq!(other["gains"]["ki_v_per_m_s"].as_f64(), Some(core.ki_v_per_m_s));
    assert_eq!(other["gains"]["kd_v_s_per_m"].as_f64(), Some(core.kd_v_s_per_m));
    for (k1, ks) in [(0.0, 600.0), (400.0, f64::NAN)] {
        assert!(pid_rule(k1, ks).is_err(), "k1 = {k1}, ks = {ks} refused");
    }
}

#[wasm_bindgen_test]
fn convergence_binding_matches_the_core_and_the_excitation_run_converges() {
    use arclab::sim::convergence::assess;
    use arclab::sim::run::Simulation;
    let cfg = config_for("excitation", "dcarc").expect("preset");
    let json = serde_json::to_string(&cfg).expect("serialise");
    let mut lab = Lab::new(&json).map_err(JsValue::from).expect("valid config");
    let early: Vec<serde_json::Value> = typed(lab.convergence());
    assert!(early.is_empty(), "nothing recorded, nothing assessed");
    while !lab.finished() {
        lab.advance(5000).map_err(JsValue::from).expect("runs");
    }
    let page: Vec<serde_json::Value> = typed(lab.convergence());
    let mut sim = Simulation::new(cfg.clone()).expect("valid");
    sim.advance(usize::MAX).expect("runs");
    let core = assess(sim.trace(), &cfg);
    assert_eq!(page.len(), 4, "four DCARC estimates");
    assert_eq!(page.len(), core.len());
    for (p, c) in page.iter().zip(&core) {
        assert_eq!(p["name"].as_str(), Some(c.name.as_str()));
        assert_eq!(p["status"], "converged", "{}: {}", c.name, c.message);
        let (tp, tc) = (p["time_constant_s"].as_f64().expect("tau"), c.time_constant_s.expect("tau"));
        assert!((tp - tc).abs() <= 1e-9 * tc, "{}: {tp} vs {tc}", c.name);
        assert!(
            (p["final_value"].as_f64().expect("final") - c.final_value).abs()
                <= 1e-12 * c.final_value.abs().max(1.0)
        );
    }

    // PID estimates nothing: an empty list, not an error.
    let pid =
        serde_json::to_string(&config_for("paper-high-speed", "pid").expect("preset")).expect("serialise");
    let mut lab = Lab::new(&pid).map_err(JsValue::from).expect("valid config");
    lab.advance(1000).map_err(JsValue::from).expect("runs");
    let none: Vec<serde_json::Value> = typed(lab.convergence());
    assert!(none.is_empty());
}

#[wasm_bindgen_test]
fn saturated_column_marks_the_infeasible_payload_run() {
    let cfg = payload_config(2.0);
    let mut lab =
        Lab::new(&serde_json::to_string(&cfg).expect("serialise")).map_err(JsValue::from).expect("valid");
    while !lab.finished() {
        lab.advance(5000).map_err(JsValue::from).expect("runs");
    }
    let sat = lab.column("saturated").map_err(JsValue::from).expect("column");
    let marked = sat.iter().filter(|&&s| s > 0.5).count();
    assert!(marked > 0, "the amplifier limits somewhere");
    let metrics: serde_json::Value = typed(lab.metrics());
    let ts = lab.sample_period_s();
    let saturated_s = metrics["saturated_s"].as_f64().expect("saturated_s");
    assert!((saturated_s - marked as f64 * ts).abs() <= 2.0 * ts, "{saturated_s} s vs {marked} samples");
    assert!(metrics["max_applied_control_v"].as_f64().expect("applied") <= 10.0 + 1e-9);
    let dec = lab.decimated("saturated", 0.0, 2.6, 200).map_err(JsValue::from).expect("decimated");
    assert!(dec[dec.len() / 2..].iter().any(|&v| v > 0.5), "the decimation keeps the marks");
}

#[wasm_bindgen_test]
fn windowed_figures_binding_matches_the_core_window_and_refuses_a_bad_window() {
    use arclab::sim::metrics::Metrics;
    use arclab::sim::run::Simulation;
    let cfg = config_for("paper-high-speed", "pid").expect("preset");
    let json = serde_json::to_string(&cfg).expect("serialise");
    let mut lab = Lab::new(&json).map_err(JsValue::from).expect("valid config");
    while !lab.finished() {
        lab.advance(5000).map_err(JsValue::from).expect("runs");
    }
    let mut sim = Simulation::new(cfg.clone()).expect("valid");
    sim.advance(usize::MAX).expect("runs");
    let core = Metrics::compute_window(sim.trace(), &cfg.metrics, 1.0, 1.6);
    let page: Metrics = typed(lab.metrics_window(1.0, 1.6));
    // A typed object carries the core's f64 as is; the tolerance is kept from the JSON days.
    let same = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(x), Some(y)) => (x - y).abs() <= 1e-14 * y.abs().max(1e-300),
        (x, y) => x == y,
    };
    let pairs = [
        (page.max_error_m, core.max_error_m),
        (page.constant_velocity_error_m, core.constant_velocity_error_m),
        (page.steady_stop_error_m, core.steady_stop_error_m),
        (page.settled_error_m, core.settled_error_m),
        (page.rms_error_m, core.rms_error_m),
        (page.rms_control_v, core.rms_control_v),
        (page.max_control_v, core.max_control_v),
        (page.max_applied_control_v, core.max_applied_control_v),
        (Some(page.saturated_s), Some(core.saturated_s)),
        (page.first_saturation_s, core.first_saturation_s),
    ];
    for (k, (a, b)) in pairs.iter().enumerate() {
        assert!(same(*a, *b), "figure {k}: binding {a:?}, core {b:?}");
    }
    assert_eq!(page.samples, core.samples, "the binding's window is the core's");
    let whole: Metrics = typed(lab.metrics());
    assert!(page.samples < whole.samples / 4, "{} of {} samples", page.samples, whole.samples);
    assert!(page.rms_error_m.expect("rms") != whole.rms_error_m.expect("rms"));
    let all: Metrics = typed(lab.metrics_window(-1.0, 1e9));
    assert_eq!(all.samples, whole.samples, "a window over the whole run gives the whole run's figures");
    assert_eq!(all.max_error_m, whole.max_error_m);
    assert_eq!(all.rms_error_m, whole.rms_error_m);
    for (t0, t1) in [(2.0, 1.0), (f64::NAN, 1.0), (0.0, f64::INFINITY), (1.0, 1.0)] {
        let err = lab.metrics_window(t0, t1).map(|_| ()).map_err(JsValue::from).expect_err("refused");
        let text = format!("{err:?}");
        assert!(text.contains("figures window"), "{text}");
    }
}

#[wasm_bindgen_test]
fn sample_count_binding_counts_the_run_and_names_a_bad_value() {
    use arclab::bindings::lab::sample_count;
    let cfg = config_for("paper-high-speed", "dcarc").expect("preset");
    let json = serde_json::to_string(&cfg).expect("serialise");
    assert_eq!(sample_count(&json).map_err(JsValue::from).expect("valid"), cfg.sample_count());
    let lab = Lab::new(&json).map_err(JsValue::from).expect("valid config");
    assert_eq!(sample_count(&json).map_err(JsValue::from).expect("valid"), lab.total_samples());
    let mut bad = cfg.clone();
    bad.sensor.sample_rate_hz = 1e9;
    let err =
        sample_count(&serde_json::to_string(&bad).expect("serialise")).map(|_| ()).map_err(JsValue::from);
    let text = format!("{:?}", err.expect_err("refused"));
    assert!(text.contains("sensor.sample_rate_hz"), "{text}");
}

/// The describe call hands the page a plain object (not a Map) with the core's own
/// names, words and unused gains, equal to the native description.
#[wasm_bindgen_test]
fn describe_returns_the_core_description_as_an_object() {
    let v = arclab::bindings::lab::describe().map_err(JsValue::from).expect("describe");
    let text: String = js_sys::JSON::stringify(&v).expect("plain JSON object").into();
    let native = serde_json::to_string(&arclab::describe::describe().expect("describe")).expect("json");
    // Both through the browser's JSON, so numbers print alike (1 and 1.0).
    let native: String =
        js_sys::JSON::stringify(&js_sys::JSON::parse(&native).expect("parses")).expect("prints").into();
    assert_eq!(text, native, "the wasm object is the native description");
    let from_js: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    assert_eq!(from_js["controllers"][4]["kind"], "drc");
    assert_eq!(from_js["statuses"]["diagnosis"][1], "at-noise-floor", "the statuses kinds.js names");
    assert!(from_js["controllers"][4]["unused"].as_array().is_some_and(|u| u.iter().any(|k| k == "gamma.0")));
}
