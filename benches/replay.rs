//! Speed of the replay (docs/model.md §11): at the defaults (2000 steps,
//! 3 modes, consistent torques) it must take at most 10 ms in a release build; also
//! reported: 10 modes x 20000 steps. The inverse dynamics runs once, outside the
//! timing; only the replay is measured.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use flexarm::model::params::Formulation;
use flexarm::model::replay::{replay, ReplayInput};
use flexarm::{simulate, Params, Results};

/// The owned inputs of a replay of the consistent motor torques of `p`.
struct Inputs {
    p: Params,
    r: Results,
    tip: Vec<[f64; 2]>,
    beam0: [f64; 4],
}

impl Inputs {
    fn new(p: Params) -> Self {
        let r = simulate(&p).unwrap();
        let tip = r.tip_x.iter().zip(&r.tip_y).map(|(x, y)| [*x, *y]).collect();
        // f = -tau2_root / EI, p_tip = -(I3 / EI) theta2-ddot and their one-sided
        // differences at t = 0 (docs/model.md §6 to §8), "consistent".
        assert_eq!(p.formulation, Formulation::Consistent);
        let dt = r.t[1] - r.t[0];
        let f = |i: usize| -(r.tau2_rigid[i] - p.hub2_inertia() * r.ddtheta2[i]) / p.ei2;
        let q = |i: usize| -p.tip_inertia(r.t[i] / p.duration) / p.ei2 * r.ddtheta2[i];
        let rate = |g: &dyn Fn(usize) -> f64| (-3.0 * g(0) + 4.0 * g(1) - g(2)) / (2.0 * dt);
        let beam0 = [f(0), q(0), rate(&f), rate(&q)];
        Inputs { p, r, tip, beam0 }
    }

    fn input(&self) -> ReplayInput<'_> {
        let r = &self.r;
        ReplayInput {
            params: &self.p,
            t: &r.t,
            u1: &r.motor1,
            u2: &r.motor2,
            theta0: [r.theta1[0], r.theta2[0]],
            rate0: [r.dtheta1[0], r.dtheta2[0]],
            plan_tip: &self.tip,
            fn_plan: &r.f_normal,
            beam0: self.beam0,
        }
    }
}

fn bench_default(c: &mut Criterion) {
    let inputs = Inputs::new(Params::default());
    let input = inputs.input();
    c.bench_function("replay default (2000 steps, 3 modes)", |b| b.iter(|| replay(black_box(&input)).unwrap()));
}

fn bench_scaling(c: &mut Criterion) {
    let mut group = c.benchmark_group("replay steps x modes");
    group.sample_size(10).measurement_time(Duration::from_secs(8));
    for (steps, modes) in [(2000, 10), (20_000, 3), (20_000, 10)] {
        let inputs = Inputs::new(Params { steps, modes, ..Params::default() });
        let input = inputs.input();
        group.bench_with_input(BenchmarkId::from_parameter(format!("{steps}x{modes}")), &input, |b, input| {
            b.iter(|| replay(black_box(input)).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_default, bench_scaling);
criterion_main!(benches);
