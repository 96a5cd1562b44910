//! Speed of one simulation (issue 2): the default run (2000 steps, 3 modes,
//! consistent) must take at most 1 ms in a release build; the cost should grow
//! linearly in steps x modes. Run with `cargo xtask bench`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use flexarm::{simulate, Params};

fn bench_default(c: &mut Criterion) {
    let p = Params::default();
    c.bench_function("default (2000 steps, 3 modes)", |b| b.iter(|| simulate(black_box(&p)).unwrap()));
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

criterion_group!(benches, bench_default, bench_scaling);
criterion_main!(benches);
