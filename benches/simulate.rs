//! Speed of the solver (its targets, on a 2-core machine): the default run with
//! its second run for mode_change at most 1.5 ms; `dwell = 5` (4000 samples) at most
//! 3 ms; a 101-point ks sweep at most 100 ms; the whole `flexarm simulate --format csv`
//! process at the defaults (formatting 1 MB of numbers); and the steps x modes
//! scaling. Run with `cargo xtask bench`, which prints the figures.

use std::hint::black_box;
use std::process::Command;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use flexarm::{simulate, sweep, Params, SweepRequest};

fn bench_default(c: &mut Criterion) {
    let p = Params::default();
    c.bench_function("default (2000 steps, 3 modes, with mode_change)", |b| {
        b.iter(|| simulate(black_box(&p)).unwrap())
    });
    let held = Params { dwell: 5.0, ..Params::default() };
    c.bench_function("dwell = 5 (4000 samples)", |b| b.iter(|| simulate(black_box(&held)).unwrap()));
}

fn bench_sweep(c: &mut Criterion) {
    let mut group = c.benchmark_group("sweep");
    group.sample_size(20).measurement_time(Duration::from_secs(6));
    let req = SweepRequest { key: "ks".into(), from: 0.0, to: 100.0, n: 101, log: false };
    let base = Params::default();
    group.bench_function("ks, 101 points, every core", |b| b.iter(|| sweep(black_box(&base), &req).unwrap()));
    group.finish();
}

fn bench_process(c: &mut Criterion) {
    let mut group = c.benchmark_group("whole process");
    group.sample_size(30).measurement_time(Duration::from_secs(6));
    let bin = env!("CARGO_BIN_EXE_flexarm");
    for (name, args) in [
        ("flexarm simulate --format csv", &["simulate", "--format", "csv"][..]),
        ("flexarm simulate (json)", &["simulate"][..]),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                let out = Command::new(bin).args(args).output().unwrap();
                assert!(out.status.success());
                black_box(out.stdout.len())
            })
        });
    }
    group.finish();
}

fn bench_scaling(c: &mut Criterion) {
    let mut group = c.benchmark_group("steps x modes");
    group.sample_size(20).measurement_time(Duration::from_secs(4));
    for (steps, modes) in [(2000, 10), (20_000, 3), (20_000, 10)] {
        let p = Params { steps, modes, ..Params::default() };
        group.bench_with_input(BenchmarkId::from_parameter(format!("{steps}x{modes}")), &p, |b, p| {
            b.iter(|| simulate(black_box(p)).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_default, bench_sweep, bench_process, bench_scaling);
criterion_main!(benches);
