//! `diagnose` on 100 000 samples (20 s at 5 kHz) of a mystery rig with hidden cogging,
//! as `arclab diagnose` runs it (an [`arclab::identify::Session`]): filtering, the
//! record checks, the base fit (shared by the checks and the diagnosis), every
//! candidate's search and the held-out ranking.

use arclab::identify::{IdentifyConfig, Session};
use arclab::sim::trajectory::TrajectoryConfig;
use arclab::teach::mysteries::{experiment, measure, mysteries};
use criterion::{criterion_group, criterion_main, BatchSize, Criterion};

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
        // (The copy of the measurement a session owns is made outside the timing.)
        b.iter_batched(
            || data.clone(),
            |data| {
                let mut session = Session::new(data, id).expect("prepares");
                session.diagnosis(&[]).expect("diagnoses").verdict
            },
            BatchSize::LargeInput,
        )
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
