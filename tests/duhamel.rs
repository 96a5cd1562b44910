//! The step-exact Duhamel recurrence (MODEL.md section 6) against closed forms and RK4.

use flexarm::model::duhamel::Oscillator;

#[test]
fn constant_load_from_rest_is_exact() {
    // zeta = N0 / w^2 (1 - cos w t).
    let (omega, n0, dt) = (7.3, 2.5, 0.013);
    let load = vec![n0; 2001];
    let (z, zd) = Oscillator::new(omega, dt).response(&load);
    for (i, (zi, zdi)) in z.iter().zip(&zd).enumerate() {
        let t = i as f64 * dt;
        let want = n0 / (omega * omega) * (1.0 - (omega * t).cos());
        let want_rate = n0 / omega * (omega * t).sin();
        assert!((zi - want).abs() < 1e-12, "t = {t}: {zi} vs {want}");
        assert!((zdi - want_rate).abs() < 1e-12, "t = {t}: rate {zdi} vs {want_rate}");
    }
}

#[test]
fn ramp_load_from_rest_is_exact_even_for_large_omega_dt() {
    // N = r t: zeta = r / w^2 (t - sin(w t) / w).
    for (omega, dt) in [(3.1, 0.01), (400.0, 0.05)] {
        let r = 1.7;
        let load: Vec<f64> = (0..1001).map(|i| r * i as f64 * dt).collect();
        let (z, _) = Oscillator::new(omega, dt).response(&load);
        for (i, zi) in z.iter().enumerate() {
            let t = i as f64 * dt;
            let want = r / (omega * omega) * (t - (omega * t).sin() / omega);
            assert!((zi - want).abs() < 1e-12, "omega {omega}, t = {t}: {zi} vs {want}");
        }
    }
}

/// Classical RK4 of zeta'' + w^2 zeta = N(t), an independent integrator.
fn rk4(omega: f64, load: impl Fn(f64) -> f64, t_end: f64, steps: usize) -> (f64, f64) {
    let h = t_end / steps as f64;
    let f = |t: f64, z: f64, v: f64| (v, load(t) - omega * omega * z);
    let (mut z, mut v) = (0.0, 0.0);
    for i in 0..steps {
        let t = i as f64 * h;
        let (k1z, k1v) = f(t, z, v);
        let (k2z, k2v) = f(t + h / 2.0, z + h / 2.0 * k1z, v + h / 2.0 * k1v);
        let (k3z, k3v) = f(t + h / 2.0, z + h / 2.0 * k2z, v + h / 2.0 * k2v);
        let (k4z, k4v) = f(t + h, z + h * k3z, v + h * k3v);
        z += h / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    (z, v)
}

#[test]
fn sinusoidal_load_agrees_with_a_fine_rk4() {
    let (omega, big_w, t_end) = (12.0, 3.0, 5.0);
    let load = |t: f64| 4.0 * (big_w * t).sin();
    let steps = 5000;
    let dt = t_end / steps as f64;
    let samples: Vec<f64> = (0..=steps).map(|i| load(i as f64 * dt)).collect();
    let (z, zd) = Oscillator::new(omega, dt).response(&samples);
    let (z_ref, zd_ref) = rk4(omega, load, t_end, 200_000);
    // Piecewise-linear load: error O(dt^2), here about 1e-7 of the amplitude.
    let scale = 4.0 / (omega * omega - big_w * big_w);
    assert!((z[steps] - z_ref).abs() < 1e-6 * scale, "{} vs {}", z[steps], z_ref);
    assert!((zd[steps] - zd_ref).abs() < 1e-6 * scale * omega, "{} vs {}", zd[steps], zd_ref);
}
