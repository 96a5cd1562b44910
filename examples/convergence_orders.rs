//! Measures how the default run converges in time steps and in modes, for the table
//! of docs/model.md §12: `cargo run --release --example convergence_orders`.
//!
//! Steps: the run at N = 1000, 2000, 4000, 8000 (and 16000) intervals, compared at the
//! common samples (every sample of the coarser grid), e_N = max |q_N - q_2N| / max |q_2N|;
//! the observed order is log2(e_N / e_2N). Modes: the run with n = 3..12 modes against
//! n = 12 and against n - 1, d_n = max |q_n - q_m| / max |q_m| over all samples.
//! Any parameter may be changed first with `key=value` arguments (as `--set`).

use flexarm::{simulate, Params, Results};

/// Reads one output series of a run.
type Series = fn(&Results) -> &[f64];

/// The compared outputs: name and how to read them.
const QUANTITIES: [(&str, Series); 5] = [
    ("tau1", |r| &r.tau1),
    ("tau2", |r| &r.tau2),
    ("tau2_rigid", |r| &r.tau2_rigid),
    ("w_mid", |r| &r.w_mid),
    ("fn", |r| &r.f_normal),
];

fn peak(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// max_i |a[i] - b[stride i]| / max |b|: `b` on a grid `stride` times finer.
fn relative_change(a: &[f64], b: &[f64], stride: usize) -> f64 {
    let diff = a.iter().enumerate().map(|(i, x)| (x - b[stride * i]).abs()).fold(0.0, f64::max);
    diff / peak(b).max(1e-300)
}

/// The p of change ~ C n^-p, by least squares of log(change) on log(n), over the
/// changes above rounding (1e-13); `None` with fewer than three such points.
fn algebraic_order(changes: &[(f64, f64)]) -> Option<f64> {
    let points: Vec<(f64, f64)> = changes.iter().filter(|(_, c)| *c > 1e-13).map(|(n, c)| (n.ln(), c.ln())).collect();
    if points.len() < 3 {
        return None;
    }
    let count = points.len() as f64;
    let (mx, my) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x / count, b + y / count));
    let (sxy, sxx) =
        points.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + (x - mx) * (y - my), b + (x - mx) * (x - mx)));
    Some(-sxy / sxx)
}

fn run(base: &Params, steps: usize, modes: usize) -> Results {
    simulate(&Params { steps, modes, ..base.clone() }).expect("the run is refused")
}

fn main() {
    let sets: Vec<String> = std::env::args().skip(1).collect();
    let base = flexarm::input::params_of(None, &sets).unwrap_or_else(|e| panic!("{e}"));
    println!("In time steps (modes = {}): e_N = max |q_N - q_2N| / max |q_2N| at the samples of N", base.modes);
    let grids = [1000, 2000, 4000, 8000, 16000];
    let runs: Vec<Results> = grids.iter().map(|&n| run(&base, n, base.modes)).collect();
    let mut errors: Vec<Vec<f64>> = Vec::new();
    for (name, get) in QUANTITIES {
        let e: Vec<f64> = runs.windows(2).map(|w| relative_change(get(&w[0]), get(&w[1]), 2)).collect();
        let orders: Vec<String> = e.windows(2).map(|w| format!("{:.2}", (w[0] / w[1]).log2())).collect();
        let shown: Vec<String> = e.iter().map(|x| format!("{x:.2e}")).collect();
        println!("  {name:<10} e_N for N = 1000..8000: {}   observed orders: {}", shown.join(", "), orders.join(", "));
        errors.push(e);
    }
    let peaks: Vec<String> = runs.iter().map(|r| format!("{:.6}", peak(&r.tau2))).collect();
    println!("  peak |tau2| for N = 1000..16000: {}", peaks.join(", "));

    println!("\nIn modes (steps = {}): d_n = max |q_n - q_m| / max |q_m| over all samples", base.steps);
    let modes: Vec<usize> = (3..=12).collect();
    let runs: Vec<Results> = modes.iter().map(|&n| run(&base, base.steps, n)).collect();
    let reference = runs.last().expect("modes 3..=12");
    for (name, get) in QUANTITIES {
        let to_last: Vec<String> =
            runs.iter().map(|r| format!("{:.1e}", relative_change(get(r), get(reference), 1))).collect();
        let to_previous: Vec<String> =
            runs.windows(2).map(|w| format!("{:.1e}", relative_change(get(&w[0]), get(&w[1]), 1))).collect();
        println!("  {name:<10} n = 3..12 against n = 12: {}", to_last.join(", "));
        println!("  {:<10} n = 4..12 against n - 1:  {}", "", to_previous.join(", "));
        let changes: Vec<(f64, f64)> = runs
            .windows(2)
            .zip(&modes[1..])
            .map(|(w, &n)| (n as f64, relative_change(get(&w[0]), get(&w[1]), 1)))
            .collect();
        if let Some(order) = algebraic_order(&changes) {
            println!(
                "  {:<10} change with the n-th mode ~ n^-{order:.2} (least squares over the changes above 1e-13)",
                ""
            );
        }
    }
    let w: Vec<String> = runs.iter().map(|r| format!("{:.6e}", r.diagnostics.max_abs_w)).collect();
    println!("  max |w| for n = 3..12: {}", w.join(", "));
}
