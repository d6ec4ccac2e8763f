//! The `arclab` command line: presets, simulate --json with the paper's figures beside
//! ours, CSV output, and clear errors for bad names and values.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use std::process::Command;

fn arclab(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_arclab")).args(args).output().expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn presets_lists_the_papers_runs() {
    let (code, out, _) = arclab(&["presets"]);
    assert_eq!(code, 0);
    for p in arclab::teach::presets::PRESET_NAMES {
        assert!(out.contains(p), "{p} missing from:\n{out}");
    }
}

#[test]
fn simulate_json_has_our_figures_and_the_papers() {
    let (code, out, err) =
        arclab(&["simulate", "--preset", "paper-high-speed", "--controller", "dcarc", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    for key in ["max_error_m", "constant_velocity_error_m", "settled_error_m", "rms_error_m"] {
        assert!(v[key].as_f64().is_some_and(|x| x > 0.0 && x < 1e-3), "{key}: {}", v[key]);
        assert!(v["paper"][key].as_f64().is_some() || key == "rms_error_m", "paper {key}");
    }
    assert_eq!(v["paper"]["max_error_m"].as_f64(), Some(20e-6));
}

#[test]
fn simulate_writes_a_csv_measurement() {
    let path = std::env::temp_dir().join(format!("arclab-cli-{}.csv", std::process::id()));
    let p = path.to_string_lossy().to_string();
    let (code, _, err) = arclab(&[
        "simulate",
        "--preset",
        "paper-high-speed",
        "--controller",
        "pid",
        "--set",
        "duration_s=0.1",
        "--out",
        &p,
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&path).expect("written");
    let _ = std::fs::remove_file(&path);
    let header = text.lines().find(|l| !l.starts_with('#')).expect("header");
    assert!(header.starts_with("t,u,x,"), "{header}");
    let rows = text.lines().filter(|l| !l.starts_with('#')).count() - 1;
    assert_eq!(rows, 501);
}

#[test]
fn bad_names_and_values_are_explained() {
    let (code, _, err) = arclab(&["simulate", "--preset", "nope"]);
    assert_eq!(code, 2);
    assert!(err.contains("unknown preset \"nope\"") && err.contains("paper-high-speed"), "{err}");
    let (code, _, err) = arclab(&["simulate", "--controller", "lqr"]);
    assert_eq!(code, 2);
    assert!(err.contains("dcarc") && err.contains("pid-ff"), "{err}");
    let (code, _, err) = arclab(&["simulate", "--set", "sensor.sample_rate_hz=0"]);
    assert_eq!(code, 2);
    assert!(err.contains("sensor.sample_rate_hz"), "{err}");
    let (code, _, err) = arclab(&["simulate", "--set", "controller.k1_per_s=NaN"]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn mystery_then_diagnose_names_the_hidden_effect() {
    let path = std::env::temp_dir().join(format!("arclab-mystery-{}.csv", std::process::id()));
    let p = path.to_string_lossy().to_string();
    let (code, _, err) = arclab(&["mystery", "uneven-push", "--seed", "5", "--out", &p]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&path).expect("written");
    let header = text.lines().find(|l| !l.starts_with('#')).expect("header");
    assert_eq!(header, "t,u,x,yd", "the export reveals nothing but the measurement");
    let (code, out, err) = arclab(&["diagnose", &p, "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["verdict"], "ripple");
    assert!(v["fit"]["residual_rms"].as_f64().is_some() && v["fit"]["fit_percent"].as_f64().is_some());
    let c = &v["candidates"][0];
    for key in ["effect", "residual_rms_after", "explained_fraction", "params"] {
        assert!(!c[key].is_null(), "candidate has {key}");
    }
    assert!(c["params"]["ripple_pitch"].as_f64().is_some_and(|p| (p - 0.02).abs() < 4e-4));
    let (code, out, err) = arclab(&["fit", &p, "--effects", "ripple", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert!(
        v["fit"]["params"]["ripple_fraction"].as_f64().is_some_and(|f| (f - 0.05).abs() < 0.005),
        "{out}"
    );
    let (code, _, err) = arclab(&["fit", &p, "--effects", "gremlins"]);
    assert_eq!(code, 2);
    assert!(err.contains("gremlins") && err.contains("cogging"), "{err}");
    let _ = std::fs::remove_file(&path);
}

#[test]
fn a_drawn_mystery_on_a_chosen_trajectory_is_solved_by_its_answer() {
    use arclab::teach::mysteries::drawn;
    let path = std::env::temp_dir().join(format!("arclab-drawn-{}.csv", std::process::id()));
    let p = path.to_string_lossy().to_string();
    // A closed-loop back-and-forth move instead of the default sweep.
    let traj = r#"trajectory={"type":"trapezoid","start_m":-0.05,"distance_m":0.1,"vmax_mps":0.1,"amax_mps2":2,"dwell_s":0.5,"cycles":4}"#;
    let (code, out, err) = arclab(&["mystery", "drawn", "--seed", "4", "--set", traj, "--out", &p]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("62001 samples"), "4 cycles of (0.5 s dwell + 1.05 s move) x 2 at 5 kHz: {out}");
    let text = std::fs::read_to_string(&path).expect("written");
    let answer = drawn(4);
    assert!(!text.contains(answer.name), "the file does not name its mystery");
    let (code, out, err) = arclab(&["diagnose", &p, "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["verdict"], answer.answer[0], "drawn {}: {out}", answer.name);
    let (code, _, err) = arclab(&["mystery", "drawn", "--set", "trajectory.vmax_mps=-1"]);
    assert_eq!(code, 2, "a bad experiment is refused");
    assert!(err.contains("vmax_mps"), "{err}");
    let _ = std::fs::remove_file(&path);
}

#[test]
fn a_malformed_file_is_explained_with_its_line() {
    let path = std::env::temp_dir().join(format!("arclab-bad-{}.csv", std::process::id()));
    let mut text = String::from("# a log\nt,u,x\n");
    for k in 0..300 {
        let u = if k == 120 { "abc".to_string() } else { "0.1".to_string() };
        text.push_str(&format!("{},{u},{}\n", k as f64 * 2e-4, k as f64 * 1e-6));
    }
    std::fs::write(&path, text).expect("write");
    let (code, _, err) = arclab(&["diagnose", &path.to_string_lossy()]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(code, 2);
    assert!(err.contains("line 123") && err.contains("\"u\""), "{err}");
}

fn temp(name: &str, text: &str) -> String {
    let path = std::env::temp_dir().join(format!("arclab-cli-{}-{name}", std::process::id()));
    std::fs::write(&path, text).expect("writes");
    path.to_string_lossy().into_owned()
}

/// The measurement of mystery `name`, written to a file of its own; returns its path.
fn mystery_data(name: &str, file: &str) -> String {
    let path = temp(file, "");
    let (code, _, err) = arclab(&["mystery", name, "--out", &path]);
    assert_eq!(code, 0, "{err}");
    path
}

#[test]
fn a_model_with_a_repeated_effect_answers_at_once_naming_it() {
    let data = mystery_data("bumpy-road", "m.csv");
    let fifty = format!("{{\"effects\": [{}]}}", vec!["\"cogging\""; 50].join(","));
    let start = std::time::Instant::now();
    let (code, _, err) = arclab(&["diagnose", &data, "--model", &temp("model50.json", &fifty)]);
    assert_ne!(code, 0);
    assert!(err.contains("\"cogging\" is named twice"), "{err}");
    assert!(start.elapsed().as_secs_f64() < 5.0, "took {:?}", start.elapsed());
    let (code, _, err) = arclab(&["fit", &data, "--effects", "cogging", "--effects", "cogging"]);
    assert!(code != 0 && err.contains("named twice"), "repeated --effects add up: {err}");
}

#[test]
fn model_files_take_a_plain_list_a_bom_and_refuse_params() {
    let data = mystery_data("bumpy-road", "m2.csv");
    let (code, _, err) = arclab(&["diagnose", &data, "--model", &temp("list.json", "[\"cogging\"]")]);
    assert_eq!(code, 0, "a plain list, as the README says: {err}");
    let (code, _, err) =
        arclab(&["diagnose", &data, "--model", &temp("bom.json", "\u{feff}{\"effects\": [\"cogging\"]}")]);
    assert_eq!(code, 0, "a byte-order mark: {err}");
    let params = r#"{"effects": [{"effect": "cogging", "params": {"pitch_m": 0.03}}]}"#;
    let (code, _, err) = arclab(&["diagnose", &data, "--model", &temp("params.json", params)]);
    assert!(code != 0 && err.contains("\"params\""), "{err}");
    let (code, _, err) =
        arclab(&["diagnose", &data, "--model", &temp("extra.json", r#"{"effects": [], "params": 1}"#)]);
    assert!(code != 0 && err.contains("\"params\""), "{err}");
    let cfg = temp(
        "cfg.json",
        &format!("\u{feff}{}", {
            let (_, out, _) = arclab(&["config", "--preset", "paper-high-speed", "--controller", "dcarc"]);
            out
        }),
    );
    let (code, _, err) = arclab(&["simulate", "--config", &cfg, "--json"]);
    assert_eq!(code, 0, "a --config file with a BOM: {err}");
}

#[test]
fn every_subcommand_has_help_and_misspelt_flags_get_the_nearest() {
    for cmd in
        ["presets", "controllers", "config", "simulate", "diagnose", "fit", "steps", "lesson", "mystery"]
    {
        let (code, out, err) = arclab(&[cmd, "--help"]);
        assert_eq!(code, 0, "{cmd} --help: {err}");
        assert!(out.contains("Usage: arclab"), "{cmd} --help:\n{out}");
    }
    let (code, out, _) = arclab(&["simulate", "--help"]);
    assert!(code == 0 && out.contains("--window") && out.contains("--every"), "{out}");
    // A misspelt flag or subcommand: exit 2 (usage), the nearest valid name suggested.
    let (code, _, err) = arclab(&["simulate", "--preest", "paper-high-speed"]);
    assert_eq!(code, 2);
    assert!(err.contains("'--preset'"), "{err}");
    let (code, _, err) = arclab(&["simulat"]);
    assert!(code == 2 && err.contains("'simulate'"), "{err}");
    let (code, _, err) = arclab(&["diagnose", "data.csv", "--jsno"]);
    assert!(code == 2 && err.contains("'--json'"), "{err}");
    let (code, _, err) = arclab(&["simulate", "--window", "2,1"]);
    assert!(code == 2 && err.contains("t0 < t1"), "{err}");
    let (code, _, err) = arclab(&["mystery", "drawn", "--experiment", "step"]);
    assert!(code == 2 && err.contains("steps"), "{err}");
    let (code, _, err) = arclab(&["diagnose"]);
    assert!(code == 2 && err.contains("DATA.csv"), "a missing data file is named: {err}");
}

#[test]
fn the_cutoff_can_be_set_and_is_checked_against_the_data() {
    let data = mystery_data("bumpy-road", "m3.csv");
    let (code, out, err) = arclab(&["fit", &data, "--cutoff-hz", "80", "--json"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("fit_percent"), "{out}");
    // The mystery is sampled at 5 kHz: 3 kHz is beyond 0.45 of it.
    let (code, _, err) = arclab(&["fit", &data, "--cutoff-hz", "3000"]);
    assert!(code == 2 && err.contains("3000"), "{err}");
    let (code, _, err) = arclab(&["diagnose", &data, "--cutoff-hz", "-5"]);
    assert!(code == 2 && err.contains("cutoff"), "{err}");
}

/// Data rows (not comments, not the header) of a CSV text.
fn data_rows(text: &str) -> Vec<&str> {
    text.lines().filter(|l| !l.starts_with('#')).skip(1).collect()
}

#[test]
fn the_record_is_streamed_and_can_be_thinned() {
    let full = temp("full.csv", "");
    let thin = temp("thin.csv", "");
    let base = ["simulate", "--controller", "pid", "--set", "duration_s=12", "--json"];
    let (code, out_full, err) = arclab(&[&base[..], &["--out", &full]].concat());
    assert_eq!(code, 0, "{err}");
    let (code, out_thin, err) = arclab(&[&base[..], &["--out", &thin, "--every", "10"]].concat());
    assert_eq!(code, 0, "{err}");
    // The figures use every sample whatever is written.
    assert_eq!(out_full, out_thin);
    let (full_text, thin_text) =
        (std::fs::read_to_string(&full).unwrap(), std::fs::read_to_string(&thin).unwrap());
    let (f, t) = (data_rows(&full_text), data_rows(&thin_text));
    // 12 s at 5 kHz, over several write chunks.
    assert_eq!(f.len(), 60_001);
    assert_eq!(t.len(), 6_001);
    for (k, row) in t.iter().enumerate() {
        assert_eq!(*row, f[10 * k], "row {k} of the thinned file is sample {}", 10 * k);
    }
    let (code, _, err) = arclab(&["simulate", "--out", &thin, "--every", "0"]);
    assert!(code == 2 && err.contains("--every"), "{err}");
}

#[test]
fn a_run_that_stops_keeps_its_rows_up_to_the_stop() {
    // A velocity loop far beyond its sampled limit, without the amplifier's limit,
    // leaves the travel within a few samples.
    let out = temp("diverged.csv", "");
    let (code, _, err) = arclab(&[
        "simulate",
        "--set",
        "controller.ks2_v_s_per_m=20000",
        "--set",
        "rig.saturation_v=null",
        "--out",
        &out,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("left the travel"), "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    let rows = data_rows(&text);
    assert!(!rows.is_empty() && rows.len() < 10_000, "{} rows", rows.len());
}

#[test]
fn a_pitch_too_short_for_the_cut_off_is_said_and_the_cut_off_it_names_finds_it() {
    // The paper's 2 m/s run with a 24 mm cogging: at 50 Hz the pitch search starts above
    // 40 mm (the force of a shorter pitch at that speed is filtered out), and says so;
    // the cut-off it names finds the cogging at 24 mm.
    let path = std::env::temp_dir().join(format!("arclab-cli-pitch-{}.csv", std::process::id()));
    let file = path.to_str().expect("utf-8 path");
    let (code, _, err) =
        arclab(&["simulate", "--controller", "pid-ff", "--set", "rig.cogging=on", "--out", file]);
    assert_eq!(code, 0, "{err}");
    let (_, out, err) = arclab(&["diagnose", file]);
    let note = out
        .lines()
        .find(|l| l.starts_with("not tested: cogging and ripple"))
        .unwrap_or_else(|| panic!("{out}{err}"));
    assert!(!out.contains("verdict: cogging"), "{out}");
    let shortest: f64 = note
        .split("below ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|v| v.parse().ok())
        .expect("a pitch");
    assert!(shortest > 24.0, "{note}");
    let cutoff = note.split("a cut-off of ").nth(1).and_then(|r| r.split(' ').next()).expect("a cut-off");
    let reach: f64 = note
        .split("down to ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|v| v.parse().ok())
        .expect("a reach");
    assert!(reach < 24.0, "{note}");
    let (code, out, err) = arclab(&["diagnose", file, "--cutoff-hz", cutoff]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("verdict: cogging"), "{out}");
    assert!(out.contains("cogging pitch = 0.02400 m"), "{out}");
}

#[test]
fn a_saved_model_holds_on_a_second_record_of_its_rig_and_says_where_it_fails_on_another() {
    let dir = std::env::temp_dir().join(format!("arclab-cli-compare-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = |name: &str| dir.join(name).to_str().expect("utf-8").to_string();
    for (rig, seed, file) in
        [("bumpy-road", "11", "a.csv"), ("bumpy-road", "12", "b.csv"), ("uneven-push", "12", "c.csv")]
    {
        let (code, _, err) = arclab(&["mystery", rig, "--seed", seed, "--out", &path(file)]);
        assert_eq!(code, 0, "{err}");
    }
    let (code, _, err) = arclab(&["fit", &path("a.csv"), "--effects", "cogging", "--save", &path("m.json")]);
    assert_eq!(code, 0, "{err}");
    let judge = |file: &str| -> serde_json::Value {
        let (code, out, err) = arclab(&["compare", &path(file), "--model", &path("m.json"), "--json"]);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str(&out).expect("JSON")
    };
    // The second record of the same rig: the saved model (nothing refitted) within 10 %
    // of refitting that record, at its noise floor.
    let same = judge("b.csv");
    let (saved, refit) = (
        same["comparison"]["residual_rms"].as_f64().expect("rms"),
        same["refit"]["residual_rms"].as_f64().expect("rms"),
    );
    assert!(saved < 1.1 * refit, "saved {saved} against refitted {refit}");
    assert!(same["comparison"]["floor_ratio"].as_f64().is_some_and(|r| r < 1.5), "{}", same["comparison"]);
    // A rig with ripple instead of cogging: the misfit and where it is.
    let other = judge("c.csv");
    let (saved, refit) = (
        other["comparison"]["residual_rms"].as_f64().expect("rms"),
        other["refit"]["residual_rms"].as_f64().expect("rms"),
    );
    assert!(saved > 1.5 * refit, "saved {saved} against refitted {refit}");
    assert!(other["comparison"]["floor_ratio"].as_f64().is_some_and(|r| r > 10.0), "{}", other["comparison"]);
    assert!(
        other["comparison"]["regions"].as_array().is_some_and(|r| !r.is_empty()),
        "{}",
        other["comparison"]
    );
    let (_, text, _) = arclab(&["compare", &path("c.csv"), "--model", &path("m.json")]);
    assert!(text.contains("nothing refitted") && text.contains("where it fails: "), "{text}");
    // A file that is not a saved model says so, with the command that writes one.
    std::fs::write(path("names.json"), "[\"cogging\"]").expect("writes");
    let (code, _, err) = arclab(&["compare", &path("b.csv"), "--model", &path("names.json")]);
    assert_eq!(code, 2);
    assert!(err.contains("not a saved model") && err.contains("--save"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_record_at_one_speed_reports_viscous_and_coulomb_nearly_the_same_force_and_a_sweep_does_not() {
    // The paper's 2 m/s trapezoid spends most of its motion at one speed: a viscous and a
    // Coulomb force are then nearly one force; the mystery sweep covers speeds from
    // rest to 1 m/s and separates them.
    let dir = std::env::temp_dir().join(format!("arclab-cli-corr-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (fast, sweep) = (dir.join("fast.csv"), dir.join("sweep.csv"));
    let (fast, sweep) = (fast.to_str().expect("utf-8"), sweep.to_str().expect("utf-8"));
    assert_eq!(arclab(&["simulate", "--controller", "pid-ff", "--out", fast]).0, 0);
    assert_eq!(arclab(&["mystery", "honest-rig", "--seed", "3", "--out", sweep]).0, 0);
    let correlated = |file: &str| -> Vec<serde_json::Value> {
        let (code, out, err) = arclab(&["fit", file, "--json"]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
        v["fit"]["correlated"].as_array().cloned().unwrap_or_default()
    };
    let c = correlated(fast);
    let pair = c
        .iter()
        .find(|p| p["params"] == serde_json::json!(["viscous", "coulomb"]))
        .unwrap_or_else(|| panic!("{c:?}"));
    assert!(pair["correlation"].as_f64().is_some_and(|r| r.abs() > 0.95), "{pair}");
    assert!(pair["separate_by"].as_str().is_some_and(|s| s.contains("wider range of speeds")), "{pair}");
    assert!(correlated(sweep).is_empty(), "{:?}", correlated(sweep));
    let (_, text, _) = arclab(&["fit", fast]);
    assert!(
        text.contains("correlated: viscous and coulomb are nearly the same force on this record"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
