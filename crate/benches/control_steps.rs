//! Control steps per second for each controller on `paper-high-speed` at the default
//! sub-steps. Criterion prints the throughput in elements (control steps) per second.

use arclab::sim::control::CONTROLLER_NAMES;
use arclab::sim::run::Simulation;
use arclab::teach::presets::config_for;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

fn control_steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("paper-high-speed");
    group.sample_size(20);
    for name in CONTROLLER_NAMES {
        let Ok(cfg) = config_for("paper-high-speed", name) else {
            continue;
        };
        let steps = cfg.sample_count() as u64;
        group.throughput(Throughput::Elements(steps));
        group.bench_with_input(BenchmarkId::from_parameter(name), &cfg, |b, cfg| {
            b.iter(|| {
                let mut sim = Simulation::new(cfg.clone()).expect("valid preset");
                // A diverging controller still costs its steps; the figure is speed.
                let _ = sim.run();
                sim.trace().len()
            })
        });
    }
    group.finish();
}

criterion_group!(benches, control_steps);
criterion_main!(benches);
