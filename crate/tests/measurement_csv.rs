//! The measurement reader is the door for real rig data into model identification, so
//! it must read what ARC Lab itself writes (its own measurement format and the
//! simulator's full trace export), and reject every malformed file with a message that
//! names the line and column a user has to fix, never a panic or a silently wrong
//! measurement.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::data::measurement::{
    parse_csv, parse_csv_with, read_csv, write_csv, ForceUnit, InputUnit, Measurement, ParseOptions,
    PositionUnit, MIN_SAMPLES,
};
use arclab::sim::export::write_trace_csv;
use arclab::sim::run::simulate;
use arclab::teach::presets::config_for;
use arclab::Error;

/// Sample period of the synthetic data [s] (1 kHz).
const DT: f64 = 1e-3;

/// One data row `t,u,x,v,yd` of sample `k` of a smooth synthetic move.
fn row(k: usize) -> String {
    let t = k as f64 * DT;
    let x = 0.05 * (1.0 - (t * 3.0).cos());
    format!("{t:e},{:e},{x:e},{:e},{:e}", 0.5 * (t * 7.0).sin(), 0.15 * (t * 3.0).sin(), x + 1e-6)
}

/// A valid file as lines: one comment, the header `t,u,x,v,yd` on line 2, then `n` rows
/// (sample k on line k + 3).
fn lines(n: usize) -> Vec<String> {
    let mut l = vec!["# synthetic move".to_string(), "t,u,x,v,yd".to_string()];
    l.extend((0..n).map(row));
    l
}

/// Line number (1-based) of sample `k` in [`lines`].
fn line_of(k: usize) -> usize {
    k + 3
}

fn text(lines: &[String]) -> String {
    let mut s = lines.join("\n");
    s.push('\n');
    s
}

/// The error message of parsing `lines`, which must fail with an [`Error::Parse`].
fn parse_err(lines: &[String]) -> String {
    match parse_csv(&text(lines)) {
        Ok(m) => panic!("should be rejected, parsed {} samples", m.len()),
        Err(e @ Error::Parse { .. }) => e.to_string(),
        Err(e) => panic!("expected a parse error, got {e:?}"),
    }
}

fn parse_err_text(text: &str) -> String {
    match parse_csv(text) {
        Ok(m) => panic!("should be rejected, parsed {} samples", m.len()),
        Err(e) => e.to_string(),
    }
}

fn assert_has(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message lacks {p:?}: {msg}");
    }
}

#[test]
fn synthetic_file_parses() {
    let m = parse_csv(&text(&lines(300))).unwrap();
    assert_eq!(m.len(), 300);
    assert!(!m.is_empty());
    assert_eq!(m.t_s[10], 10.0 * DT);
    assert!((m.sample_period_s() - DT).abs() < 1e-12);
    assert!(m.v_mps.as_ref().is_some_and(|v| v.len() == 300));
    assert!(m.yd_m.as_ref().is_some_and(|v| v.len() == 300));
    assert_eq!(m.comments, vec!["synthetic move".to_string()]);
    assert_eq!(m.validate(), Ok(()));
}

#[test]
fn round_trip_write_then_parse() {
    let m = parse_csv(&text(&lines(250))).unwrap();
    for (v, yd) in [(true, true), (true, false), (false, true), (false, false)] {
        let mut m = m.clone();
        m.comments = vec!["rig 2, run 7".into(), String::new(), "  indented".into()];
        if !v {
            m.v_mps = None;
        }
        if !yd {
            m.yd_m = None;
        }
        let mut out = Vec::new();
        write_csv(&m, &mut out).unwrap();
        let written = String::from_utf8(out).unwrap();
        let expected_header = ["t,u,x", if v { ",v" } else { "" }, if yd { ",yd" } else { "" }].concat();
        assert_eq!(written.lines().nth(3), Some(expected_header.as_str()), "{written:.200}");
        let back = parse_csv(&written).unwrap();
        assert_eq!(back, m);
    }
}

#[test]
fn write_csv_rejects_ragged_measurement() {
    let mut m = parse_csv(&text(&lines(250))).unwrap();
    m.u_v.pop();
    let err = write_csv(&m, Vec::new()).unwrap_err().to_string();
    assert_has(&err, &["column \"u\"", "249 samples", "t has 250"]);
    let err = m.validate().unwrap_err().to_string();
    assert_has(&err, &["column \"u\"", "249 samples"]);
}

#[test]
fn reads_the_simulator_export() {
    let mut cfg = config_for("paper-high-speed", "pid").unwrap();
    cfg.duration_s = Some(0.2);
    let (trace, _) = simulate(cfg).unwrap();
    let mut out = Vec::new();
    write_trace_csv(&trace, &["paper-high-speed under pid".to_string()], &mut out).unwrap();
    let m = parse_csv(std::str::from_utf8(&out).unwrap()).unwrap();
    assert_eq!(m.len(), trace.len());
    assert_eq!(m.t_s, trace.t_s);
    assert_eq!(m.u_v, trace.u_v);
    assert_eq!(m.x_m, trace.x_meas_m);
    assert_eq!(m.v_mps.as_ref(), Some(&trace.v_meas_mps));
    assert_eq!(m.yd_m.as_ref(), Some(&trace.yd_m));
    assert_eq!(m.comments.first().map(String::as_str), Some("paper-high-speed under pid"));
    assert!(m.comments.get(1).is_some_and(|c| c.starts_with("units:")), "{:?}", m.comments);

    // The same through a file.
    let path = std::env::temp_dir().join(format!("arclab-measurement-{}.csv", std::process::id()));
    std::fs::write(&path, &out).unwrap();
    let from_file = read_csv(&path);
    let _ = std::fs::remove_file(&path);
    assert_eq!(from_file.unwrap(), m);
}

#[test]
fn missing_file_names_the_path() {
    let path = std::path::Path::new("/nonexistent/arclab/run-17.csv");
    match read_csv(path) {
        Err(Error::Io(msg)) => assert!(msg.contains("/nonexistent/arclab/run-17.csv"), "{msg}"),
        other => panic!("expected an I/O error, got {other:?}"),
    }
}

#[test]
fn non_utf8_file_names_path_and_line() {
    let mut bytes = text(&lines(250)).into_bytes();
    let pos = bytes.iter().enumerate().filter(|(_, &b)| b == b'\n').nth(4).unwrap().0 + 1; // start of line 6
    bytes[pos] = 0xff;
    let path = std::env::temp_dir().join(format!("arclab-measurement-latin1-{}.csv", std::process::id()));
    std::fs::write(&path, &bytes).unwrap();
    let err = read_csv(&path).unwrap_err().to_string();
    let _ = std::fs::remove_file(&path);
    assert_has(&err, &["arclab-measurement-latin1", "line 6", "UTF-8"]);
}

#[test]
fn comments_and_blank_lines_anywhere_are_skipped_but_counted() {
    let mut l = lines(300);
    // Before the header, inside the data, indented, and at the end.
    l.insert(0, String::new());
    l.insert(1, "   # indented comment".into());
    l.insert(2, "\t".into());
    // Header now on line 5; samples 0..=9 on lines 6..=15.
    l.insert(15, "# mid-run note".into());
    l.insert(16, "   ".into());
    l.push("# end".into());
    l.push(String::new());
    let m = parse_csv(&text(&l)).unwrap();
    assert_eq!(m.len(), 300);
    assert_eq!(m.comments, ["indented comment", "synthetic move", "mid-run note", "end"]);

    // Line numbers after the skipped lines still match the file: break sample 20, which
    // is on line 5 + 1 + 20 + 2 = 28.
    let k = 20;
    assert!(l[27].starts_with(&format!("{:e},", k as f64 * DT)), "{}", l[27]);
    l[27] = l[27].replacen(",", ",abc", 1);
    let err = parse_err(&l);
    assert_has(&err, &["line 28, column \"u\"", "is not a number"]);

    // And for an error found by validation after parsing (time going back).
    let mut l2 = l.clone();
    l2[27] = row(k);
    l2[30] = row(5); // sample 23, line 31
    let err = parse_err(&l2);
    assert_has(&err, &["line 31, column \"t\"", "time 0.005 s is not after the previous 0.022 s"]);
}

#[test]
fn windows_line_endings_and_bom() {
    let t = format!("\u{feff}{}", lines(250).join("\r\n"));
    let m = parse_csv(&t).unwrap();
    assert_eq!(m.len(), 250);
    assert_eq!(m.comments, ["synthetic move"]);
}

#[test]
fn a_log_beyond_the_memory_limit_is_refused_before_parsing_with_the_figure() {
    let text = format!("t,u,x\n{}", "\n".repeat(arclab::identify::data::measurement::MAX_SAMPLES + 2000));
    let err = parse_err_text(&text);
    assert!(err.contains("at most 4000000 samples") && err.contains("lines"), "{err}");
}

#[test]
fn old_mac_line_endings_count_lines_like_the_others() {
    // CR-only files gave "0 samples"; the line numbers in errors must match a Unix file's.
    let unix = lines(250).join("\n");
    let cr = lines(250).join("\r");
    let mixed = format!("{}\r\n{}", lines(250)[..100].join("\r"), lines(250)[100..].join("\n"));
    for t in [&cr, &mixed] {
        let m = parse_csv(t).unwrap();
        assert_eq!(m.len(), parse_csv(&unix).unwrap().len());
        assert_eq!(m.comments, ["synthetic move"]);
    }
    let mut l = lines(250);
    let mut f: Vec<&str> = l[27].split(',').collect();
    f[1] = "abc";
    l[27] = f.join(",");
    let (e_unix, e_cr) = (parse_err(&l), parse_err_text(&l.join("\r")));
    assert!(e_unix.contains("line 28"), "{e_unix}");
    assert_eq!(e_unix, e_cr);
}

#[test]
fn header_aliases_case_separators_and_ignored_columns() {
    for (header, sep) in [
        (" T_s , U_V , X_m , extra , V_MPS , YD_m ", ","),
        ("t;u;x;extra;v;yd", ";"),
        ("t\tu\tx\textra\tv\tyd", "\t"),
    ] {
        let mut l = vec![header.to_string()];
        for k in 0..250 {
            let t = k as f64 * DT;
            let f = [t, 0.1, 0.01 * t, 99.0, 0.2, 0.3].map(|v| format!("{v:e}"));
            l.push(f.join(sep));
        }
        let m = parse_csv(&text(&l)).unwrap_or_else(|e| panic!("{header:?}: {e}"));
        assert_eq!(m.len(), 250, "{header:?}");
        assert_eq!(m.t_s[1], DT);
        assert_eq!(m.u_v[1], 0.1);
        assert_eq!(m.x_m[1], 0.01 * DT);
        assert_eq!(m.v_mps.as_ref().map(|v| v[1]), Some(0.2));
        assert_eq!(m.yd_m.as_ref().map(|v| v[1]), Some(0.3));
    }

    // Columns in another order, unknown names around them, no optional columns.
    let mut l = vec!["Time,T,position,X,U,junk".to_string()];
    l.extend((0..250).map(|k| format!("99,{:e},7,{:e},0.2,x", k as f64 * DT, 0.5 + k as f64 * 1e-4)));
    let m = parse_csv(&text(&l)).unwrap();
    assert_eq!(m.t_s[1], DT);
    assert_eq!(m.x_m[1], 0.5001);
    assert_eq!(m.u_v[1], 0.2);
    assert_eq!(m.v_mps, None);
    assert_eq!(m.yd_m, None);
}

#[test]
fn spaces_around_numbers_are_accepted() {
    let mut l = lines(250);
    l[5] = l[5].replace(',', " ,  ");
    assert_eq!(parse_csv(&text(&l)).unwrap().len(), 250);
}

#[test]
fn empty_file_and_missing_header() {
    for t in ["", "\n\n", "# only\n#comments\n\n"] {
        let err = parse_csv(t).unwrap_err().to_string();
        assert!(err.contains("empty file") || err.contains("no header"), "{t:?}: {err}");
    }
    assert_has(&parse_csv("").unwrap_err().to_string(), &["line 1", "empty file"]);
    assert_has(&parse_csv("# a\n# b\n\n").unwrap_err().to_string(), &["line 3", "no header"]);

    // Data without a header: the first data line is taken as the header and explained.
    let mut l = lines(250);
    l.remove(1);
    let err = parse_err(&l);
    assert_has(&err, &["line 2", "missing required columns \"t\", \"u\", \"x\"", "looks like data"]);
}

#[test]
fn missing_required_column_lists_the_columns_found() {
    let mut l = lines(250);
    l[1] = "t,volts,x,v,yd".into();
    let err = parse_err(&l);
    assert_has(&err, &["line 2", "missing required column \"u\"", "\"t\", \"volts\", \"x\", \"v\", \"yd\""]);

    // Space-separated: one column, the separator named.
    let l = vec!["t u x".to_string(), "0 1 2".to_string()];
    let err = parse_err(&l);
    assert_has(&err, &["line 1", "missing required columns \"t\", \"u\", \"x\"", "\"t u x\"", "tab"]);
}

#[test]
fn duplicate_column() {
    let mut l = lines(250);
    l[1] = "t,u,x,X_M,yd".into();
    let err = parse_err(&l);
    assert_has(&err, &["line 2, column \"X_M\"", "duplicate column", "(column 4)", "\"x\" (column 3)"]);

    // Repeated names among ignored columns are fine.
    let mut l = lines(250);
    l[1] = "t,u,x,junk,junk".into();
    assert!(parse_csv(&text(&l)).is_ok());
}

#[test]
fn too_few_or_too_many_fields() {
    let mut l = lines(250);
    l[56] = "1,2,3".into(); // line 57
    assert_has(&parse_err(&l), &["line 57: 3 fields, the header has 5"]);

    let mut l = lines(250);
    l[56] = format!("{},7", row(54));
    assert_has(&parse_err(&l), &["line 57: 6 fields, the header has 5"]);

    let mut l = lines(250);
    l[56] = row(54).replace(',', ";");
    assert_has(&parse_err(&l), &["line 57: 1 field, the header has 5", "seems to use \";\""]);

    // A trailing separator is one field too many.
    let mut l = lines(250);
    l[56] = format!("{},", row(54));
    assert_has(&parse_err(&l), &["line 57: 6 fields, the header has 5"]);
}

#[test]
fn field_that_is_not_a_number() {
    let mut l = lines(250);
    let f: Vec<String> = l[11].split(',').map(String::from).collect();
    l[11] = [f[0].as_str(), "abc", &f[2], &f[3], &f[4]].join(",");
    assert_has(&parse_err(&l), &["line 12, column \"u\": \"abc\" is not a number"]);

    l[11] = [f[0].as_str(), &f[1], &f[2], "", &f[4]].join(",");
    assert_has(&parse_err(&l), &["line 12, column \"v\": empty field"]);

    // The column is named as the header spells it.
    l[1] = "t,u,X_m,v,yd".into();
    l[11] = [f[0].as_str(), &f[1], "0x10", &f[3], &f[4]].join(",");
    assert_has(&parse_err(&l), &["line 12, column \"X_m\": \"0x10\" is not a number"]);

    // Long garbage is shortened.
    l[11] = [f[0].as_str(), &f[1], &"z".repeat(500), &f[3], &f[4]].join(",");
    let err = parse_err(&l);
    assert!(err.len() < 200, "{err}");
}

#[test]
fn decimal_comma_gets_a_hint() {
    let mut l = vec!["t;u;x".to_string()];
    l.extend((0..250).map(|k| format!("{};0,5;0", k as f64 * DT)));
    assert_has(&parse_err(&l), &["line 2, column \"u\": \"0,5\" is not a number", "decimal commas"]);
}

#[test]
fn nan_and_infinity_are_rejected() {
    for (bad, col, idx) in
        [("nan", "u", 1), ("NaN", "x", 2), ("inf", "t", 0), ("-infinity", "yd", 4), ("1e400", "v", 3)]
    {
        let mut l = lines(250);
        let mut f: Vec<String> = l[11].split(',').map(String::from).collect();
        f[idx] = bad.into();
        l[11] = f.join(",");
        let err = parse_err(&l);
        assert_has(&err, &[&format!("line 12, column \"{col}\": \"{bad}\" is not a finite number")]);
    }
}

#[test]
fn time_not_strictly_increasing() {
    // Going back: sample 37 (line 40) earlier than sample 36.
    let mut l = vec!["t,u,x".to_string()];
    l.extend((0..250).map(|k| format!("{},0.1,0.01", k as f64 * 2e-4)));
    l[38] = "0.0078,0.1,0.01".into(); // line 39 was 0.0074; then line 40 = 0.0074 < 0.0078
    l[39] = "0.0074,0.1,0.01".into();
    assert_has(&parse_err(&l), &["line 40, column \"t\": time 0.0074 s is not after the previous 0.0078 s"]);

    // Repeated time.
    let mut l = lines(250);
    l[40] = row(37);
    assert_has(&parse_err(&l), &["line 41, column \"t\": time 0.037 s is not after the previous 0.037 s"]);
}

#[test]
fn non_uniform_sampling() {
    // One dropped sample: the step at sample 100 (line 103) is twice the median.
    let mut l = lines(300);
    l.remove(line_of(100) - 1);
    let err = parse_err(&l);
    assert_has(&err, &["line 103, column \"t\"", "step 0.002", "median step 0.001 s", "100.0 %", "uniform"]);

    // 2 % jitter on one sample is too much; 0.5 % is within tolerance.
    let mut l = lines(300);
    l[line_of(50) - 1] = row(50).replacen("5e-2", "5.002e-2", 1);
    let err = parse_err(&l);
    assert_has(&err, &["line 53, column \"t\"", "median step 0.001 s", "2.0 %"]);
    let mut l = lines(300);
    l[line_of(50) - 1] = row(50).replacen("5e-2", "5.0005e-2", 1);
    assert_eq!(parse_csv(&text(&l)).map(|m| m.len()), Ok(300));
}

#[test]
fn too_few_samples() {
    let err = parse_err(&lines(MIN_SAMPLES - 1));
    assert_has(&err, &["199 samples", "at least 200"]);
    assert_eq!(parse_csv(&text(&lines(MIN_SAMPLES))).map(|m| m.len()), Ok(MIN_SAMPLES));
}

#[test]
fn implausible_units() {
    // Position in millimetres: sample 121 on line 123 is the first above 10.
    let mut l = vec!["t,u,x".to_string()];
    l.extend((0..250).map(|k| format!("{:e},0.1,{:e}", k as f64 * DT, k as f64 * 0.1 - 2.05)));
    l[250] = format!("{:e},0.1,512.3", 249.0 * DT);
    let err = parse_err(&l);
    assert_has(
        &err,
        &["line 123, column \"x\"", "millimetres or encoder counts", "up to 512.3", "expected metres"],
    );

    // Reference likewise.
    let mut l = lines(250);
    l[1] = "t,u,x,v,yd_m".into();
    let mut f: Vec<String> = l[20].split(',').map(String::from).collect();
    f[4] = "-12".into();
    l[20] = f.join(",");
    assert_has(&parse_err(&l), &["line 21, column \"yd_m\"", "yd looks like millimetres"]);

    // Input in millivolts.
    let mut l = vec!["t,u,x".to_string()];
    l.extend((0..250).map(|k| format!("{:e},{},0", k as f64 * DT, if k == 30 { 1500.0 } else { 150.0 })));
    assert_has(&parse_err(&l), &["line 32, column \"u\"", "millivolts", "1500", "expected volts"]);

    // Time in milliseconds (period 2) and implausibly fast (period 1e-7).
    for (period, what) in [(2.0, "milliseconds"), (1e-7, "shorter than")] {
        let mut l = vec!["t,u,x".to_string()];
        l.extend((0..250).map(|k| format!("{:e},0,0", k as f64 * period)));
        assert_has(&parse_err(&l), &["column \"t\"", "sample period", what]);
    }
}

#[test]
fn validate_in_memory_names_the_sample() {
    let n = 300;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * DT).collect();
    let good = Measurement {
        t_s: t.clone(),
        u_v: vec![0.1; n],
        x_m: vec![0.0; n],
        v_mps: None,
        yd_m: Some(vec![0.0; n]),
        comments: Vec::new(),
        force_unit: ForceUnit::Volt,
    };
    assert_eq!(good.validate(), Ok(()));

    let mut m = good.clone();
    m.u_v[42] = f64::NAN;
    assert_has(
        &m.validate().unwrap_err().to_string(),
        &["sample index 42, column \"u\"", "not a finite number"],
    );

    let mut m = good.clone();
    m.t_s[77] = m.t_s[76];
    assert_has(&m.validate().unwrap_err().to_string(), &["sample index 77, column \"t\"", "not after"]);

    let mut m = good.clone();
    m.x_m[5] = 11.0;
    assert_has(&m.validate().unwrap_err().to_string(), &["sample index 5, column \"x\"", "expected metres"]);

    let mut m = good.clone();
    m.yd_m = Some(vec![0.0; n - 1]);
    assert_has(&m.validate().unwrap_err().to_string(), &["column \"yd\"", "299 samples"]);

    let empty = Measurement {
        t_s: vec![],
        u_v: vec![],
        x_m: vec![],
        v_mps: None,
        yd_m: None,
        comments: vec![],
        force_unit: ForceUnit::Volt,
    };
    assert!(empty.is_empty());
    assert!(empty.sample_period_s().is_nan());
    assert_has(&empty.validate().unwrap_err().to_string(), &["0 samples", "at least 200"]);
}

#[test]
fn garbage_never_panics() {
    let base = text(&lines(220));
    let bytes = base.as_bytes();
    // Every prefix length class and a few corruptions; errors are fine, panics are not.
    for cut in (0..bytes.len()).step_by(97) {
        if let Ok(s) = std::str::from_utf8(&bytes[..cut]) {
            let _ = parse_csv(s);
        }
    }
    for junk in [",,,,", ";;;", "\t\t", "t,u,x\n,,\n", "t,t,t", "#", "\u{0}", "t,u,x\n1e-3,2,3\n"] {
        let _ = parse_csv(junk);
    }
}

#[test]
fn a_million_rows_parse() {
    let n = 1_000_000;
    let mut s = String::with_capacity(n * 48);
    s.push_str("# a million rows\nt,u,x,v\n");
    for k in 0..n {
        use std::fmt::Write as _;
        let t = k as f64 * 1e-4;
        let _ = writeln!(s, "{t:e},{:e},{:e},{:e}", (k % 17) as f64 * 0.01, t * 1e-2, 1e-2);
    }
    let m = parse_csv(&s).unwrap();
    assert_eq!(m.len(), n);
    assert_eq!(m.v_mps.as_ref().map(Vec::len), Some(n));
}

/// `n` samples of a slow move as CSV lines `t,u,x` in the given scales.
fn scaled_lines(n: usize, t_scale: f64, u_scale: f64, x_scale: f64) -> String {
    (0..n)
        .map(|k| {
            let t = k as f64 * DT;
            format!("{},{},{}\n", t * t_scale, 0.1 * (3.0 * t).sin() * u_scale, 0.01 * t * x_scale)
        })
        .collect()
}

#[test]
fn header_units_convert_positions_and_times_and_keep_the_force_unit() {
    let plain = parse_csv(&format!("t,u,x\n{}", scaled_lines(300, 1.0, 1.0, 1.0))).expect("plain");
    assert_eq!(plain.force_unit, ForceUnit::Volt);
    let n = parse_csv(&format!("t [ms],u [N],x [mm]\n{}", scaled_lines(300, 1e3, 1.0, 1e3))).expect("units");
    assert_eq!(n.force_unit, ForceUnit::Newton);
    for k in [0, 150, 299] {
        assert!((n.t_s[k] - plain.t_s[k]).abs() < 1e-12, "t at {k}");
        assert!((n.x_m[k] - plain.x_m[k]).abs() < 1e-12, "x at {k}");
        assert!((n.u_v[k] - plain.u_v[k]).abs() < 1e-12, "u at {k}");
    }
    let mv = parse_csv(&format!("t,u [mV],x [um]\n{}", scaled_lines(300, 1.0, 1e3, 1e6))).expect("mV");
    assert_eq!(mv.force_unit, ForceUnit::Volt);
    assert!((mv.u_v[200] - plain.u_v[200]).abs() < 1e-12 && (mv.x_m[200] - plain.x_m[200]).abs() < 1e-12);
    // Counts with their size in a comment, or given by the options.
    let counts = format!("# count_m = 1e-6\nt,u,x [counts]\n{}", scaled_lines(300, 1.0, 1.0, 1e6));
    let c = parse_csv(&counts).expect("counts");
    assert!((c.x_m[250] - plain.x_m[250]).abs() < 1e-12);
    let bare = format!("t,u,x [counts]\n{}", scaled_lines(300, 1.0, 1.0, 1e6));
    let e = parse_csv(&bare).unwrap_err().to_string();
    assert!(e.contains("line 1") && e.contains("count_m"), "{e}");
    let opts = ParseOptions { count_m: Some(1e-6), ..ParseOptions::default() };
    assert!((parse_csv_with(&bare, &opts).expect("given").x_m[250] - plain.x_m[250]).abs() < 1e-12);
    // Options set the units of a header without them.
    let opts = ParseOptions {
        u_unit: Some(InputUnit::Ampere),
        x_unit: Some(PositionUnit::Millimetre),
        count_m: None,
        u_gain: None,
    };
    let a = parse_csv_with(&format!("t,u,x\n{}", scaled_lines(300, 1.0, 1.0, 1e3)), &opts).expect("A");
    assert_eq!(a.force_unit, ForceUnit::Ampere);
    assert!((a.x_m[100] - plain.x_m[100]).abs() < 1e-12);
    // A header naming another unit than the option is refused, naming both; the same unit is fine.
    let volts = format!("t,u [V],x\n{}", scaled_lines(300, 1.0, 1.0, 1.0));
    let newtons = ParseOptions { u_unit: Some(InputUnit::Newton), ..ParseOptions::default() };
    let e = parse_csv_with(&volts, &newtons).unwrap_err().to_string();
    assert!(
        e.contains("line 1") && e.contains("u [V]") && e.contains("says N") && e.contains("--u-gain"),
        "{e}"
    );
    let same = ParseOptions { u_unit: Some(InputUnit::Volt), ..ParseOptions::default() };
    assert_eq!(parse_csv_with(&volts, &same).expect("agrees").force_unit, ForceUnit::Volt);
    // The force per volt reads volts as newtons: u times it.
    let gain = ParseOptions { u_gain: Some(35.0), ..ParseOptions::default() };
    let g = parse_csv_with(&volts, &gain).expect("volts to newtons");
    assert_eq!(g.force_unit, ForceUnit::Newton);
    assert!((g.u_v[100] - 35.0 * plain.u_v[100]).abs() < 1e-12 * (1.0 + g.u_v[100].abs()));
    let in_n = format!("t,u [N],x\n{}", scaled_lines(300, 1.0, 1.0, 1.0));
    let e = parse_csv_with(&in_n, &gain).unwrap_err().to_string();
    assert!(e.contains("already") && e.contains("u [N]"), "{e}");
    // An unknown unit is named with its column.
    let e = parse_csv(&format!("t,u [lbf],x\n{}", scaled_lines(300, 1.0, 1.0, 1.0))).unwrap_err().to_string();
    assert!(e.contains("column \"u [lbf]\"") && e.contains("unknown unit \"lbf\""), "{e}");
    // The force unit is written back.
    let mut out = Vec::new();
    write_csv(&n, &mut out).expect("writes");
    let back = parse_csv(std::str::from_utf8(&out).expect("utf8")).expect("reads back");
    assert_eq!(back.force_unit, ForceUnit::Newton);
}
