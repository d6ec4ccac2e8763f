//! The model page's spectra of a residual of 100 000 samples (20 s at 5 kHz): over
//! position (4096 cells, zero-padded 8 times: one transform of 32768 points) and over
//! time (Welch, segments of 8192 samples overlapping by half: 23 transforms).

use arclab::identify::views::analyse::{position_spectrum, time_spectrum, Direction};
use arclab::math::Rng;
use criterion::{criterion_group, criterion_main, Criterion};

fn bench(c: &mut Criterion) {
    let (n, dt) = (100_000, 2e-4);
    let mut rng = Rng::new(5);
    let (mut x, mut v, mut r) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..n {
        let w = std::f64::consts::TAU * 0.5;
        let t = k as f64 * dt;
        let xk = 0.05 * (w * t).sin();
        x.push(xk);
        v.push(0.05 * w * (w * t).cos());
        r.push(0.02 * (std::f64::consts::TAU * xk / 0.007).sin() + 0.002 * rng.normal());
    }
    let mut group = c.benchmark_group("spectrum");
    group.sample_size(30);
    group.bench_function(format!("position, {n} samples"), |b| {
        b.iter(|| position_spectrum(&x, &v, &r, Direction::Both, 2000.0).expect("spectrum").peak_freq)
    });
    group
        .bench_function(format!("time, {n} samples"), |b| b.iter(|| time_spectrum(&r, dt, 2500.0).peak_freq));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
