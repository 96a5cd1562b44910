//! Second-order finite differences on the uniform time grid (docs/model.md §8),
//! for f-dot, f-ddot, p_tip-dot and p_tip-ddot.

/// First derivative: central (y[i+1] - y[i-1]) / (2 dt) inside; at the ends the
/// 3-point one-sided (-3 y0 + 4 y1 - y2) / (2 dt) and its mirror. Needs >= 3 samples.
pub fn first_derivative(y: &[f64], dt: f64) -> Vec<f64> {
    let n = y.len();
    debug_assert!(n >= 3);
    let mut d = Vec::with_capacity(n);
    d.push((-3.0 * y[0] + 4.0 * y[1] - y[2]) / (2.0 * dt));
    d.extend(y.windows(3).map(|w| (w[2] - w[0]) / (2.0 * dt)));
    d.push((3.0 * y[n - 1] - 4.0 * y[n - 2] + y[n - 3]) / (2.0 * dt));
    d
}

/// Second derivative: central `(y[i+1] - 2 y[i] + y[i-1]) / dt^2` inside; at the ends
/// the 4-point one-sided (2 y0 - 5 y1 + 4 y2 - y3) / dt^2 and its mirror. Needs >= 4 samples.
pub fn second_derivative(y: &[f64], dt: f64) -> Vec<f64> {
    let n = y.len();
    debug_assert!(n >= 4);
    let dt2 = dt * dt;
    let end = |a: f64, b: f64, c: f64, d: f64| (2.0 * a - 5.0 * b + 4.0 * c - d) / dt2;
    let mut d = Vec::with_capacity(n);
    d.push(end(y[0], y[1], y[2], y[3]));
    d.extend(y.windows(3).map(|w| (w[2] - 2.0 * w[1] + w[0]) / dt2));
    d.push(end(y[n - 1], y[n - 2], y[n - 3], y[n - 4]));
    d
}
