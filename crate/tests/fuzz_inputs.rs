#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs
//! Property tests of the three readers of a user's input: the CSV measurement reader,
//! the `--set` editor and the `--model` reader. Arbitrary bytes and structured
//! mutations of a valid input never panic, never hang (each case is timed against a
//! generous bound), and either give finite values or an error that names a place
//! (a line and column, a key, the file).
//!
//! The `--model` reader is tested twice: in process (`arclab::identify::data::model_file`, thousands of
//! cases) and through `arclab diagnose DATA --model FILE --json` (a process per case, so
//! the names are also checked against the catalogue where they are fitted); the other
//! two are library calls.
//!
//! The suite runs 20,300 cases in all (6-20 s in release on 2 shared cores). For a longer
//! fuzz run, set the number of cases per property:
//!
//! ```text
//! PROPTEST_CASES=100000 cargo test --release --test fuzz_inputs -- --nocapture
//! ```
//!
//! Each property prints how many cases it tried, how many ended in a clear error and
//! its slowest case (`--nocapture` shows the lines).

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use arclab::identify::data::measurement::{parse_csv, read_csv, write_csv, Measurement, MIN_SAMPLES};
use arclab::sim::run::SimConfig;
use arclab::sim::settings::apply_sets;
use arclab::teach::presets::config_for;
use arclab::Error;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

/// Longest any in-process case may take: parsing a few KB or editing a configuration
/// takes microseconds, so a case near this is a hang.
const CASE_BOUND: Duration = Duration::from_secs(2);
/// Longest a `--model` case may take: a process start, reading a 2.6 s record and, for a
/// model that reads, fitting and diagnosing it.
const CLI_CASE_BOUND: Duration = Duration::from_secs(10);
/// Longest error message any case may give [bytes]: values are echoed cut short.
const MAX_MESSAGE_BYTES: usize = 2000;

/// Cases per property: `PROPTEST_CASES` when set, else `default`.
fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

fn config(default: u32) -> Config {
    Config { cases: cases(default), failure_persistence: None, ..Config::default() }
}

/// Cases tried and errors met, per property, printed at the end of each test.
struct Tally {
    name: &'static str,
    tried: AtomicUsize,
    errors: AtomicUsize,
    slowest_us: AtomicUsize,
}

impl Tally {
    const fn new(name: &'static str) -> Self {
        Tally {
            name,
            tried: AtomicUsize::new(0),
            errors: AtomicUsize::new(0),
            slowest_us: AtomicUsize::new(0),
        }
    }
    fn count(&self, error: bool, took: Duration) {
        self.tried.fetch_add(1, Ordering::Relaxed);
        if error {
            self.errors.fetch_add(1, Ordering::Relaxed);
        }
        self.slowest_us.fetch_max(took.as_micros() as usize, Ordering::Relaxed);
    }
    fn report(&self) {
        println!(
            "fuzz {}: {} cases, {} clear errors, slowest {:.1} ms, 0 panics, 0 hangs",
            self.name,
            self.tried.load(Ordering::Relaxed),
            self.errors.load(Ordering::Relaxed),
            self.slowest_us.load(Ordering::Relaxed) as f64 / 1e3
        );
    }
}

// ---- The CSV reader ------------------------------------------------------------

/// A valid measurement file: `rows` samples at 5 kHz of a carriage swinging 2 mm.
fn valid_csv(rows: usize) -> String {
    let mut text = String::from("# a valid log\nt,u,x,yd\n");
    for k in 0..rows {
        let t = k as f64 * 2e-4;
        let x = 2e-3 * (std::f64::consts::TAU * 3.0 * t).sin();
        let u = 0.3 * (std::f64::consts::TAU * 3.0 * t).cos() + 0.1;
        text.push_str(&format!("{t:e},{u:e},{x:e},{x:e}\n"));
    }
    text
}

/// Where a CSV error may point: a line (with or without a column), or the whole
/// measurement (too few samples, a column's unit, the sample period).
fn csv_place_named(e: &Error) -> bool {
    match e {
        Error::Parse { location, .. } => {
            location.starts_with("line ")
                || location.starts_with("measurement")
                || location.contains(", line ")
        }
        _ => false,
    }
}

/// What the reader must do with any text: finite, checked values or a located error.
fn check_csv_result(r: arclab::Result<Measurement>) -> std::result::Result<bool, TestCaseError> {
    match r {
        Ok(m) => {
            prop_assert!(m.len() >= MIN_SAMPLES);
            prop_assert!(m.u_v.len() == m.len() && m.x_m.len() == m.len());
            let all = m.t_s.iter().chain(&m.u_v).chain(&m.x_m);
            let extra = m.v_mps.iter().flatten().chain(m.yd_m.iter().flatten());
            prop_assert!(all.chain(extra).all(|v| v.is_finite()), "a non-finite value was accepted");
            prop_assert!(m.t_s.windows(2).all(|w| w[1] > w[0]));
            // What was read writes back and reads again to the same numbers.
            let mut out = Vec::new();
            write_csv(&m, &mut out).map_err(|e| TestCaseError::fail(e.to_string()))?;
            let back =
                parse_csv(&String::from_utf8_lossy(&out)).map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(&back.t_s, &m.t_s);
            prop_assert_eq!(&back.u_v, &m.u_v);
            prop_assert_eq!(&back.x_m, &m.x_m);
            Ok(false)
        }
        Err(e) => {
            let msg = e.to_string();
            prop_assert!(csv_place_named(&e), "no place named: {}", msg);
            prop_assert!(msg.len() <= MAX_MESSAGE_BYTES, "{} bytes: {}", msg.len(), &msg[..200]);
            Ok(true)
        }
    }
}

/// One edit of a file's bytes.
#[derive(Debug, Clone)]
enum Mutation {
    /// Replace the byte at a position (a fraction of the length) with another.
    Byte(f64, u8),
    /// Replace the first digit at or after a position with another digit (the file
    /// mostly stays valid: the values change).
    Digit(f64, u8),
    /// Insert a snippet from [`SNIPPETS`] at a position.
    Insert(f64, usize),
    /// Delete a run of bytes.
    Delete(f64, usize),
    /// Repeat a line.
    RepeatLine(f64),
    /// Cut the file at a position.
    Truncate(f64),
    /// Swap two lines.
    SwapLines(f64, f64),
}

/// Text that breaks readers: separators, line ends, special numbers, long runs,
/// other digits, a BOM, quotes, NUL, a second header.
const SNIPPETS: &[&str] = &[
    ",",
    ";",
    "\t",
    "\r",
    "\n",
    "\r\n",
    "#",
    " ",
    "\"",
    "'",
    "\u{feff}",
    "\0",
    "-",
    "+",
    "e",
    "E",
    ".",
    "..",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "infinity",
    "1e400",
    "-1e400",
    "1e-400",
    "0x10",
    "1_000",
    "1,5",
    "١٢",
    "１",
    "t,u,x\n",
    "t;u;x\n",
    "t,t,u,x\n",
    "x,u\n",
    "T_S,U_V,X_M\n",
    "\n\n\n",
    "9999999999999999999999",
    "-0",
    "1e308",
    "4.9e-324",
    "é",
    "\u{202e}",
    "\u{fffd}",
    "NULL",
    "true",
];

fn mutation() -> impl Strategy<Value = Mutation> {
    let pos = 0.0..1.0f64;
    prop_oneof![
        (pos.clone(), any::<u8>()).prop_map(|(p, b)| Mutation::Byte(p, b)),
        (pos.clone(), 0..10u8).prop_map(|(p, d)| Mutation::Digit(p, d)),
        (pos.clone(), 0..10u8).prop_map(|(p, d)| Mutation::Digit(p, d)),
        (pos.clone(), 0..SNIPPETS.len()).prop_map(|(p, s)| Mutation::Insert(p, s)),
        (pos.clone(), 1..64usize).prop_map(|(p, n)| Mutation::Delete(p, n)),
        pos.clone().prop_map(Mutation::RepeatLine),
        pos.clone().prop_map(Mutation::Truncate),
        (pos.clone(), pos).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
    ]
}

fn at(p: f64, len: usize) -> usize {
    ((p * len as f64) as usize).min(len)
}

fn mutate(text: &str, edits: &[Mutation]) -> Vec<u8> {
    let mut b = text.as_bytes().to_vec();
    for m in edits {
        let n = b.len();
        match *m {
            Mutation::Byte(p, v) if n > 0 => {
                let i = at(p, n - 1);
                b[i] = v;
            }
            Mutation::Byte(..) => {}
            Mutation::Digit(p, d) => {
                if let Some(i) = (at(p, n)..n).find(|&i| b[i].is_ascii_digit()) {
                    b[i] = b'0' + d;
                }
            }
            Mutation::Insert(p, s) => {
                let i = at(p, n);
                b.splice(i..i, SNIPPETS[s].bytes());
            }
            Mutation::Delete(p, len) => {
                let i = at(p, n);
                b.drain(i..(i + len).min(n));
            }
            Mutation::Truncate(p) => b.truncate(at(p, n)),
            Mutation::RepeatLine(_) | Mutation::SwapLines(..) => {
                let mut lines: Vec<Vec<u8>> = b.split(|c| *c == b'\n').map(<[u8]>::to_vec).collect();
                let k = lines.len();
                match *m {
                    Mutation::RepeatLine(p) => {
                        let i = at(p, k - 1);
                        let l = lines[i].clone();
                        lines.insert(i, l);
                    }
                    Mutation::SwapLines(p, q) => lines.swap(at(p, k - 1), at(q, k - 1)),
                    _ => {}
                }
                b = lines.join(&b'\n');
            }
        }
    }
    b
}

static CSV_BYTES: Tally = Tally::new("CSV, arbitrary bytes");
static CSV_MUTATED: Tally = Tally::new("CSV, mutations of a valid file");

/// The bytes as a file read by `read_csv` (which also meets non-UTF-8), and as text
/// by `parse_csv`.
fn check_csv_bytes(bytes: &[u8], tally: &Tally) -> std::result::Result<(), TestCaseError> {
    static DIR: OnceLock<std::path::PathBuf> = OnceLock::new();
    let dir = DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("arclab-fuzz-{}", std::process::id()));
        let _ = std::fs::create_dir_all(&d);
        d
    });
    let id = std::thread::current().id();
    let path = dir.join(format!("{id:?}.csv").replace(['(', ')'], ""));
    std::fs::write(&path, bytes).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let start = Instant::now();
    let from_file = read_csv(&path);
    let from_text = parse_csv(&String::from_utf8_lossy(bytes));
    let took = start.elapsed();
    prop_assert!(took < CASE_BOUND, "took {:?}", took);
    let e1 = check_csv_result(from_file)?;
    let e2 = check_csv_result(from_text)?;
    tally.count(e1 || e2, took);
    Ok(())
}

/// Runs `test` on `cases` inputs from `strategy`, then prints the tally.
fn run<S: Strategy>(
    default_cases: u32,
    tally: &Tally,
    strategy: S,
    test: impl Fn(S::Value) -> std::result::Result<(), TestCaseError>,
) {
    let mut runner = TestRunner::new(config(default_cases));
    let started = Instant::now();
    if let Err(e) = runner.run(&strategy, test) {
        panic!("{}: {e}", tally.name);
    }
    tally.report();
    println!("  ({:.1} s in all)", started.elapsed().as_secs_f64());
}

#[test]
fn csv_reader_takes_arbitrary_bytes() {
    run(2500, &CSV_BYTES, prop::collection::vec(any::<u8>(), 0..600), |bytes| {
        check_csv_bytes(&bytes, &CSV_BYTES)
    });
}

#[test]
fn csv_reader_takes_a_valid_file_mutated() {
    let valid = valid_csv(MIN_SAMPLES + 40);
    // The valid file itself reads: the mutations start from something the reader takes.
    assert_eq!(parse_csv(&valid).expect("valid").len(), MIN_SAMPLES + 40);
    run(2500, &CSV_MUTATED, prop::collection::vec(mutation(), 1..6), |edits| {
        check_csv_bytes(&mutate(&valid, &edits), &CSV_MUTATED)
    });
}

// ---- The `--set` editor ---------------------------------------------------------

fn base_config() -> &'static SimConfig {
    static CFG: OnceLock<SimConfig> = OnceLock::new();
    CFG.get_or_init(|| config_for("paper-high-speed", "dcarc").expect("preset"))
}

/// Every key path of the configuration's JSON form (array entries by index), and the
/// rig's effects by name with their fields.
fn key_paths() -> &'static [String] {
    static KEYS: OnceLock<Vec<String>> = OnceLock::new();
    KEYS.get_or_init(|| {
        fn walk(v: &serde_json::Value, prefix: &str, out: &mut Vec<String>) {
            match v {
                serde_json::Value::Object(map) => {
                    for (k, x) in map {
                        let p = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                        out.push(p.clone());
                        walk(x, &p, out);
                    }
                }
                serde_json::Value::Array(list) => {
                    for (i, x) in list.iter().enumerate() {
                        let p = format!("{prefix}.{i}");
                        out.push(p.clone());
                        walk(x, &p, out);
                    }
                }
                _ => {}
            }
        }
        let mut out = Vec::new();
        let v = serde_json::to_value(base_config()).expect("serialises");
        walk(&v, "", &mut out);
        for name in arclab::sim::plant::EFFECT_NAMES {
            out.push(format!("rig.{name}"));
            for field in
                ["pitch_m", "amplitude_v", "offset_v", "sigma0_v_per_m", "delta_v", "mass_ratio", "foo"]
            {
                out.push(format!("rig.{name}.{field}"));
            }
        }
        for k in ["k1_per_s", "gamma", "gamma.3", "theta0.9", "kp_v_per_m"] {
            out.push(k.to_string());
        }
        out
    })
}

/// Values that break editors: numbers at the edges, wrong types, JSON of every shape,
/// deep nesting, long runs.
const VALUES: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "0.5",
    "1e308",
    "-1e308",
    "1e-320",
    "1e400",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "null",
    "true",
    "false",
    "off",
    "on",
    "\"tanh\"",
    "tanh",
    "\"\"",
    "[]",
    "[1,2,3,4]",
    "[1,2,3]",
    "[1,\"a\",3,4]",
    "[NaN,1,1,1]",
    "{}",
    "{\"type\":\"pid\"}",
    "{\"type\":\"sweep\",\"start_m\":0}",
    "{\"x\":1}",
    "[[[[[]]]]]",
    "\"\\u0000\"",
    "1 2",
    "=",
    "==",
    "1e",
    "0x10",
    "  7  ",
    "9999999999999999999999999999",
    "-1e-9",
    "2000",
    "5000",
    "1e9",
    "3999",
];

fn set_key() -> impl Strategy<Value = String> {
    prop_oneof![
        // A valid path.
        6 => (0..usize::MAX).prop_map(|i| key_paths()[i % key_paths().len()].clone()),
        // A valid path with one character changed, added or removed.
        2 => (0..usize::MAX, 0..usize::MAX, any::<char>(), 0..3u8).prop_map(|(i, j, c, op)| {
            let mut k: Vec<char> = key_paths()[i % key_paths().len()].chars().collect();
            let p = j % (k.len() + 1);
            match op {
                0 if p < k.len() => k[p] = c,
                1 => k.insert(p, c),
                _ if p < k.len() => {
                    k.remove(p);
                }
                _ => {}
            }
            k.into_iter().collect()
        }),
        // Anything.
        1 => "[a-z_.0-9]{0,30}",
        1 => any::<String>(),
        // Long.
        1 => (1..3000usize).prop_map(|n| "k".repeat(n)),
    ]
}

fn set_value() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => (0.0..1e4f64).prop_map(|x| format!("{x}")),
        3 => (0..VALUES.len()).prop_map(|i| VALUES[i].to_string()),
        1 => any::<f64>().prop_map(|x| format!("{x}")),
        1 => any::<String>(),
        1 => (1..3000usize, prop::sample::select(vec!["[", "{\"a\":", "9"])).prop_map(|(n, s)| s.repeat(n)),
    ]
}

static SET_ARBITRARY: Tally = Tally::new("--set, arbitrary text");
static SET_STRUCTURED: Tally = Tally::new("--set, key paths and values");

/// What the editor must do with any list of edits: a valid configuration, or an error
/// naming a key and the configuration unchanged.
fn check_sets(sets: &[String], tally: &Tally) -> std::result::Result<(), TestCaseError> {
    let mut cfg = base_config().clone();
    let start = Instant::now();
    let r = apply_sets(&mut cfg, sets);
    let took = start.elapsed();
    prop_assert!(took < CASE_BOUND, "took {:?}", took);
    match r {
        Ok(()) => {
            // Finite and valid: the simulator accepts it.
            prop_assert!(cfg.validate().is_ok(), "{:?}", cfg.validate());
            tally.count(false, took);
        }
        Err(e) => {
            let msg = e.to_string();
            let named = match &e {
                Error::Parse { location, .. } => !location.is_empty(),
                Error::InvalidValue { field, .. } => !field.is_empty(),
                Error::UnknownName { kind, .. } => !kind.is_empty(),
                _ => false,
            };
            prop_assert!(named, "no key named: {}", msg);
            prop_assert!(msg.len() <= MAX_MESSAGE_BYTES, "{} bytes: {}...", msg.len(), &msg[..200]);
            prop_assert!(&cfg == base_config(), "a refused edit changed the configuration");
            tally.count(true, took);
        }
    }
    Ok(())
}

#[test]
fn set_editor_takes_arbitrary_text() {
    run(5000, &SET_ARBITRARY, prop::collection::vec(any::<String>(), 1..4), |sets| {
        check_sets(&sets, &SET_ARBITRARY)
    });
}

#[test]
fn set_editor_takes_key_paths_and_values() {
    let edits = prop::collection::vec((set_key(), set_value(), prop::bool::weighted(0.9)), 1..3);
    run(5000, &SET_STRUCTURED, edits, |edits| {
        // Mostly key=value, sometimes the key alone.
        let sets: Vec<String> = edits
            .into_iter()
            .map(|(k, v, eq)| if eq || k.is_empty() { format!("{k}={v}") } else { k })
            .collect();
        check_sets(&sets, &SET_STRUCTURED)
    });
}

// ---- The `--model` reader ---------------------------------------------------------

/// A short sweep on the honest rig, written once: the data every `--model` case uses.
fn model_data() -> &'static str {
    static PATH: OnceLock<String> = OnceLock::new();
    PATH.get_or_init(|| {
        let mut cfg = arclab::teach::mysteries::experiment(&[], 2);
        cfg.trajectory = arclab::sim::trajectory::TrajectoryConfig::Sweep {
            start_m: -0.05,
            amplitude_m: 0.05,
            f_start_hz: 0.5,
            f_end_hz: 3.0,
            sweep_s: 2.0,
            dwell_s: 0.3,
        };
        let m = arclab::teach::mysteries::measure(cfg).expect("runs");
        let path = std::env::temp_dir().join(format!("arclab-fuzz-model-data-{}.csv", std::process::id()));
        let file = std::fs::File::create(&path).expect("creates");
        write_csv(&m, std::io::BufWriter::new(file)).expect("writes");
        path.to_string_lossy().into_owned()
    })
}

/// Pieces of model files: the grammar's tokens, names (valid, misspelt, repeated),
/// values of other types, a BOM, stray text.
const MODEL_TOKENS: &[&str] = &[
    "{",
    "}",
    "[",
    "]",
    ":",
    ",",
    " ",
    "\n",
    "\"effects\"",
    "\"effect\"",
    "\"params\"",
    "\"cogging\"",
    "\"ripple\"",
    "\"offset\"",
    "\"delay\"",
    "\"payload\"",
    "\"stribeck\"",
    "\"asymmetry\"",
    "\"cogin\"",
    "\"\"",
    "\"base\"",
    "null",
    "true",
    "1",
    "-1e400",
    "NaN",
    "\u{feff}",
    "\"\\u0000\"",
    "{\"effect\": \"cogging\"}",
    "//",
    "'",
    "\"pitch_m\"",
    "0.02",
];

/// Valid model files the mutations start from.
const MODELS: &[&str] = &[
    r#"{"effects": ["cogging"]}"#,
    r#"{"effects": ["offset", "ripple"]}"#,
    r#"["cogging", {"effect": "offset"}]"#,
    r#"{"effects": []}"#,
];

fn model_text() -> impl Strategy<Value = Vec<u8>> {
    let names: Vec<&str> = arclab::identify::candidates().iter().map(|k| k.name()).collect();
    prop_oneof![
        // Distinct catalogue names, plain or as {"effect": name}, in either form of file.
        (prop::sample::subsequence(names.to_vec(), 0..3), any::<bool>(), any::<bool>()).prop_map(
            |(picked, object, wrapped)| {
                let items: Vec<String> = picked
                    .iter()
                    .map(|n| if object { format!("{{\"effect\": \"{n}\"}}") } else { format!("\"{n}\"") })
                    .collect();
                let list = format!("[{}]", items.join(", "));
                if wrapped { format!("{{\"effects\": {list}}}") } else { list }.into_bytes()
            }
        ),
        // Token soup.
        prop::collection::vec(0..MODEL_TOKENS.len(), 0..24).prop_map(|ix| ix
            .into_iter()
            .map(|i| MODEL_TOKENS[i])
            .collect::<String>()
            .into_bytes()),
        // A valid model mutated.
        (0..MODELS.len(), prop::collection::vec(mutation(), 1..4)).prop_map(|(i, e)| mutate(MODELS[i], &e)),
        // The same effect named over and over (the case that used to hang).
        (2..80usize, 0..3usize).prop_map(|(n, i)| {
            let name = ["\"cogging\"", "\"offset\"", "{\"effect\": \"ripple\"}"][i];
            format!("{{\"effects\": [{}]}}", vec![name; n].join(",")).into_bytes()
        }),
        // Arbitrary bytes.
        prop::collection::vec(any::<u8>(), 0..200),
    ]
}

static MODEL_CLI: Tally = Tally::new("--model, through `arclab diagnose`");

/// One `--model` file through `arclab diagnose DATA --model FILE --json`.
fn check_model(text: &[u8]) -> std::result::Result<(), TestCaseError> {
    let data = model_data();
    let id = format!("{:?}", std::thread::current().id()).replace(['(', ')'], "");
    let path = std::env::temp_dir().join(format!("arclab-fuzz-model-{}-{id}.json", std::process::id()));
    std::fs::write(&path, text).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let p = path.to_string_lossy().into_owned();
    let start = Instant::now();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_arclab"))
        .args(["diagnose", data, "--model", &p, "--json"])
        .output()
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    let took = start.elapsed();
    prop_assert!(took < CLI_CASE_BOUND, "took {:?}", took);
    let err = String::from_utf8_lossy(&out.stderr);
    match out.status.code() {
        Some(0) => {
            // A model that reads gives a diagnosis with finite numbers.
            let v: serde_json::Value = serde_json::from_slice(&out.stdout)
                .map_err(|e| TestCaseError::fail(format!("not JSON: {e}")))?;
            prop_assert!(v["fit"]["residual_rms"].as_f64().is_some_and(f64::is_finite), "{}", v);
            MODEL_CLI.count(false, took);
        }
        Some(2) => {
            // The file's path, an effect's place in the list, or the unknown name.
            let named = err.contains(&p) || err.contains("effects.") || err.contains("unknown effect");
            prop_assert!(named, "no place named: {}", err);
            prop_assert!(err.len() <= MAX_MESSAGE_BYTES, "{} bytes", err.len());
            MODEL_CLI.count(true, took);
        }
        other => prop_assert!(false, "exit {:?} (a panic is 101): {}", other, err),
    }
    Ok(())
}

static MODEL_FILE: Tally = Tally::new("--model, in process (model_file)");

#[test]
fn model_file_reader_names_the_file_and_the_entry() {
    run(5000, &MODEL_FILE, model_text(), |bytes| {
        let text = String::from_utf8_lossy(&bytes);
        let start = Instant::now();
        let got = arclab::identify::data::model_file::parse_model_names(&text, "model.json");
        let took = start.elapsed();
        prop_assert!(took < CASE_BOUND, "took {:?}", took);
        match got {
            Ok(names) => {
                prop_assert!(names.len() <= bytes.len(), "{} names from {} bytes", names.len(), bytes.len());
                MODEL_FILE.count(false, took);
            }
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(msg.contains("model.json"), "no place named: {}", msg);
                prop_assert!(msg.len() <= MAX_MESSAGE_BYTES, "{} bytes", msg.len());
                MODEL_FILE.count(true, took);
            }
        }
        Ok(())
    });
}

#[test]
fn model_reader_takes_json_ish_text() {
    run(300, &MODEL_CLI, model_text(), |text| check_model(&text));
}
