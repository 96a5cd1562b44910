//! Gauss-Legendre nodes and weights by Newton's method on the Legendre recurrence
//! (docs/model.md §6's integrals use them through `quadrature.rs`). build.rs runs
//! this same file, so the corrections it stores against gauss-quad's rules are the
//! differences from exactly these bits, on the native build and on wasm32 alike
//! (plain arithmetic and libm only).

/// P_n(x) and P_{n-1}(x) by the three-term recurrence
/// k P_k = (2k - 1) x P_{k-1} - (k - 1) P_{k-2}, P_0 = 1, P_1 = x.
fn legendre_pair(n: usize, x: f64) -> (f64, f64) {
    let (mut previous, mut p) = (1.0, x);
    for k in 2..=n {
        let k = k as f64;
        let next = ((2.0 * k - 1.0) * x * p - (k - 1.0) * previous) / k;
        previous = p;
        p = next;
    }
    (p, previous)
}

/// P_n'(x) = n (x P_n - P_{n-1}) / (x^2 - 1), from P_n and P_{n-1} at x.
fn derivative(n: usize, x: f64, p: f64, previous: f64) -> f64 {
    n as f64 * (x * p - previous) / ((x - 1.0) * (x + 1.0))
}

/// The `k`-th positive root of P_n (k = 0 is the largest, n even, k < n / 2) and its
/// weight 2 / ((1 - x^2) P_n'(x)^2): Newton's method from Tricomi's estimate
/// cos(pi (4k + 3) / (4n + 2)) (1 - (n - 1) / (8 n^3)), stopped when a step moves x by
/// under 1e-15 (a few ulps near |x| = 1, more for the small roots: build.rs's corrections
/// take up what is left) and then stepped once more. The weight is taken at the
/// root, not at its nearest f64 x: the last Newton step s = P_n / P_n' at x gives
/// 1 - (x - s)^2 and P_n'(x - s) = P_n' - s P_n'' with P_n'' = 2 x P_n' / (1 - x^2)
/// (Legendre's equation where P_n = 0), as 1 - x^2 near x = 1 would carry x's
/// rounding a thousandfold.
pub fn positive_root(n: usize, k: usize) -> (f64, f64) {
    let nf = n as f64;
    let theta = core::f64::consts::PI * (4.0 * k as f64 + 3.0) / (4.0 * nf + 2.0);
    let mut x = libm::cos(theta) * (1.0 - (nf - 1.0) / (8.0 * nf * nf * nf));
    let mut settled = false;
    for _ in 0..32 {
        let (p, previous) = legendre_pair(n, x);
        let step = p / derivative(n, x, p, previous);
        x -= step;
        if settled {
            break;
        }
        settled = step.abs() < 1e-15;
    }
    let (p, previous) = legendre_pair(n, x);
    let slope = derivative(n, x, p, previous);
    let step = p / slope;
    let one_minus_x2 = (1.0 - x) * (1.0 + x);
    let at_root = slope - step * 2.0 * x * slope / one_minus_x2;
    let one_minus_root2 = one_minus_x2 + step * (2.0 * x - step);
    (x, 2.0 / (one_minus_root2 * at_root * at_root))
}
