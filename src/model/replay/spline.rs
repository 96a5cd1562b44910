//! The not-a-knot cubic spline that carries the sampled motor torques between the
//! samples (docs/model.md §11, "Torques between samples").

/// A cubic spline through (t_i, y_i), i = 0..N, with the not-a-knot end conditions:
/// the third derivative is continuous at t_1 and t_{N-1}, so the first two and the
/// last two intervals are each one cubic. It reproduces any cubic exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    t: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives M_i = s''(t_i).
    curvature: Vec<f64>,
}

impl CubicSpline {
    /// The not-a-knot spline through the points, or `None` unless there are at least
    /// four, the t_i strictly increase and every value is finite.
    ///
    /// With h_i = t_{i+1} - t_i and d_i = (y_{i+1} - y_i) / h_i the moments solve
    /// h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),
    /// i = 1..N-1, and not-a-knot eliminates the end moments:
    /// M_0 = ((h_0 + h_1) M_1 - h_0 M_2) / h_1, and its mirror for M_N.
    pub fn not_a_knot(t: &[f64], y: &[f64]) -> Option<Self> {
        let count = t.len();
        if count < 4 || y.len() != count || !t.iter().chain(y).all(|v| v.is_finite()) {
            return None;
        }
        if t.windows(2).any(|w| w[1] - w[0] <= 0.0) {
            return None;
        }
        let n = count - 1; // intervals, >= 3
        let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let d: Vec<f64> = (0..n).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
        // Tridiagonal system in M_1..M_{n-1}: sub[k] M_{k} + diag[k] M_{k+1} + sup[k] M_{k+2}.
        let rows = n - 1;
        let mut sub = vec![0.0; rows];
        let mut diag = vec![0.0; rows];
        let mut sup = vec![0.0; rows];
        let mut rhs = vec![0.0; rows];
        for k in 0..rows {
            let i = k + 1;
            sub[k] = h[i - 1];
            diag[k] = 2.0 * (h[i - 1] + h[i]);
            sup[k] = h[i];
            rhs[k] = 6.0 * (d[i] - d[i - 1]);
        }
        // Not-a-knot at t_1: M_0 = ((h0 + h1) M1 - h0 M2) / h1.
        diag[0] += h[0] * (h[0] + h[1]) / h[1];
        sup[0] -= h[0] * h[0] / h[1];
        // Not-a-knot at t_{n-1}: M_n = ((h_{n-2} + h_{n-1}) M_{n-1} - h_{n-1} M_{n-2}) / h_{n-2}.
        let (a, b) = (h[n - 2], h[n - 1]);
        diag[rows - 1] += b * (a + b) / a;
        sub[rows - 1] -= b * b / a;
        let inner = solve_tridiagonal(&sub, &diag, &sup, &rhs)?;
        let mut curvature = Vec::with_capacity(count);
        curvature.push(((h[0] + h[1]) * inner[0] - h[0] * inner[1]) / h[1]);
        curvature.extend_from_slice(&inner);
        curvature.push(((a + b) * inner[rows - 1] - b * inner[rows - 2]) / a);
        curvature.iter().all(|v| v.is_finite()).then(|| CubicSpline { t: t.to_vec(), y: y.to_vec(), curvature })
    }

    /// The interval i with t_i <= t < t_{i+1} (the first or last one outside the knots).
    pub fn interval(&self, t: f64) -> usize {
        let last = self.t.len() - 2;
        self.t.partition_point(|&ti| ti <= t).saturating_sub(1).min(last)
    }

    /// s(t) on interval i: with A = (t_{i+1} - t) / h, B = 1 - A,
    /// s = A y_i + B y_{i+1} + ((A^3 - A) M_i + (B^3 - B) M_{i+1}) h^2 / 6.
    pub fn value_in(&self, i: usize, t: f64) -> f64 {
        let h = self.t[i + 1] - self.t[i];
        let a = (self.t[i + 1] - t) / h;
        let b = 1.0 - a;
        a * self.y[i]
            + b * self.y[i + 1]
            + ((a * a * a - a) * self.curvature[i] + (b * b * b - b) * self.curvature[i + 1]) * h * h / 6.0
    }

    /// s(t), extended beyond the end knots by the end cubics.
    pub fn value(&self, t: f64) -> f64 {
        self.value_in(self.interval(t), t)
    }
}

/// Thomas' algorithm for sub[k] z_{k-1} + diag[k] z_k + sup[k] z_{k+1} = rhs[k]
/// (sub[0] and sup[last] unused); `None` on a zero pivot.
fn solve_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Option<Vec<f64>> {
    let n = diag.len();
    let mut c = vec![0.0; n];
    let mut z = vec![0.0; n];
    let mut pivot = diag[0];
    if pivot == 0.0 {
        return None;
    }
    c[0] = sup[0] / pivot;
    z[0] = rhs[0] / pivot;
    for k in 1..n {
        pivot = diag[k] - sub[k] * c[k - 1];
        if pivot == 0.0 {
            return None;
        }
        c[k] = sup[k] / pivot;
        z[k] = (rhs[k] - sub[k] * z[k - 1]) / pivot;
    }
    for k in (0..n - 1).rev() {
        z[k] -= c[k] * z[k + 1];
    }
    Some(z)
}

#[cfg(test)]
mod tests {
    use super::CubicSpline;

    #[test]
    fn reproduces_a_cubic_on_an_uneven_grid() {
        let cubic = |t: f64| 0.3 - 1.2 * t + 0.7 * t * t - 0.25 * t * t * t;
        for count in 4..9 {
            let t: Vec<f64> = (0..count).map(|i| i as f64 + 0.3 * libm::sin(i as f64 * 1.7)).collect();
            let y: Vec<f64> = t.iter().map(|&ti| cubic(ti)).collect();
            let s = CubicSpline::not_a_knot(&t, &y).unwrap();
            for k in 0..=100 {
                let at = t[0] - 0.5 + (t[count - 1] - t[0] + 1.0) * k as f64 / 100.0;
                assert!((s.value(at) - cubic(at)).abs() < 1e-11, "{count} points, t = {at}");
            }
        }
    }

    #[test]
    fn refuses_too_few_or_unordered_points() {
        assert!(CubicSpline::not_a_knot(&[0.0, 1.0, 2.0], &[0.0; 3]).is_none());
        assert!(CubicSpline::not_a_knot(&[0.0, 1.0, 1.0, 2.0], &[0.0; 4]).is_none());
        assert!(CubicSpline::not_a_knot(&[0.0, 1.0, 2.0, 3.0], &[0.0, f64::NAN, 0.0, 0.0]).is_none());
    }
}
