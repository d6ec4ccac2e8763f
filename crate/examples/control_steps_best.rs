//! Best-of-N time of the paper-high-speed run of every controller, natively: the same
//! figure `scripts/bench-wasm.mjs` prints for WebAssembly, so the two targets compare
//! like for like. (`cargo bench --bench control_steps` gives criterion's means and
//! intervals; on a noisy machine the best of many runs is the steadier figure.)
//!
//! Usage: `cargo run --release --example control_steps_best [REPEATS]` (default 30).

use std::time::Instant;

use arclab::sim::control::CONTROLLER_NAMES;
use arclab::sim::run::Simulation;
use arclab::teach::presets::config_for;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let repeats: usize = match std::env::args().nth(1) {
        Some(n) => n.parse()?,
        None => 30,
    };
    println!("paper-high-speed, native (best of {repeats})");
    for name in CONTROLLER_NAMES.iter().filter(|n| **n != "steps") {
        let cfg = config_for("paper-high-speed", name)?;
        let mut best = f64::INFINITY;
        let mut steps = 0;
        for _ in 0..repeats {
            let t0 = Instant::now();
            let mut sim = Simulation::new(cfg.clone())?;
            sim.run()?;
            steps = sim.trace().len();
            best = best.min(t0.elapsed().as_secs_f64());
        }
        println!(
            "{name:<10} {steps} steps in {:.2} ms: {:.0} ns a step, {:.2} M control steps/s",
            best * 1e3,
            best / steps as f64 * 1e9,
            steps as f64 / best / 1e6
        );
    }
    Ok(())
}
