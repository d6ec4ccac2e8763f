//! `diagnose` on 100 000 samples (20 s at 5 kHz) of a mystery rig with hidden cogging:
//! filtering, the base fit, every candidate's search and the held-out ranking.

use arclab::identify::mystery::{experiment, measure, mysteries};
use arclab::identify::{diagnose, prepare_measurement, IdentifyConfig};
use arclab::trajectory::TrajectoryConfig;
use criterion::{criterion_group, criterion_main, Criterion};

fn bench(c: &mut Criterion) {
    let Some(m) = mysteries().into_iter().find(|m| m.name == "bumpy-road") else { return };
    let mut cfg = experiment(&m.hidden, 1);
    if let TrajectoryConfig::Sweep { sweep_s, .. } = &mut cfg.trajectory {
        *sweep_s = 18.8;
    }
    let data = measure(cfg).expect("experiment runs");
    let id = IdentifyConfig::default();
    let mut group = c.benchmark_group("diagnose");
    group.sample_size(10);
    group.bench_function(format!("{} samples", data.len()), |b| {
        b.iter(|| {
            let s = prepare_measurement(&data, &id).expect("prepares");
            diagnose(&s, &[], id.folds).expect("diagnoses").verdict
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
