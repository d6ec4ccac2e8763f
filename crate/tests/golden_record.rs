//! The native record of the golden runs matches the committed fixture, which the wasm
//! suite (`tests/web.rs`) checks too: together they show native and wasm give the same
//! record. Regenerate after an intended physics change with
//! `ARCLAB_BLESS=1 cargo test --release --test golden_record`.
//!
//! Re-blessed on 2026-12-22 for the plant's sub-step evaluated at its middle (an intended
//! change of physics, see `tests/substep_convergence.rs`): before it, paper-high-speed /
//! dcarc's x at t = 0.005 s was -0.19943711327461805 m, now -0.19943713587432782 m
//! (1.1e-7 relative).
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

mod common;

use common::{compare, golden, Golden, GOLDEN_RUNS};

const FIXTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/golden.json");

#[test]
fn native_record_matches_fixture() {
    let runs: Vec<Golden> = GOLDEN_RUNS.iter().map(|(p, c)| golden(p, c)).collect();
    if std::env::var_os("ARCLAB_BLESS").is_some() {
        let text = serde_json::to_string(&runs).expect("serialise");
        std::fs::write(FIXTURE, text).expect("write fixture");
        return;
    }
    let text = std::fs::read_to_string(FIXTURE).expect("fixture exists (bless with ARCLAB_BLESS=1)");
    let fixture: Vec<Golden> = serde_json::from_str(&text).expect("fixture parses");
    assert_eq!(fixture.len(), runs.len());
    for (f, r) in fixture.iter().zip(&runs) {
        if let Err(msg) = compare(f, r, 1e-9) {
            panic!(
                "native record differs from the fixture: {msg}\n(after an intended change: ARCLAB_BLESS=1)"
            );
        }
    }
}
