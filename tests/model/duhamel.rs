//! The step-exact Duhamel recurrence (docs/model.md §6) against closed forms and RK4.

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

/// Second derivative on the time grid as docs/model.md §8 prescribes: central inside,
/// (2 y0 - 5 y1 + 4 y2 - y3) / dt^2 at the ends.
fn second_difference(y: &[f64], dt: f64) -> Vec<f64> {
    let n = y.len();
    (0..n)
        .map(|i| match i {
            0 => (2.0 * y[0] - 5.0 * y[1] + 4.0 * y[2] - y[3]) / (dt * dt),
            _ if i == n - 1 => (2.0 * y[n - 1] - 5.0 * y[n - 2] + 4.0 * y[n - 3] - y[n - 4]) / (dt * dt),
            _ => (y[i + 1] - 2.0 * y[i] + y[i - 1]) / (dt * dt),
        })
        .collect()
}

#[test]
fn a_very_slow_mode_follows_the_double_integral_of_its_load() {
    // A long soft link moved fast: omega_1 dt is about 5e-10, where a step that divides
    // the load by omega^2 and subtracts would lose everything.
    let p = flexarm::Params { l1: 10.0, l2: 10.0, ei2: 0.001, rho2: 1000.0, duration: 0.01, ..Default::default() };
    let r = flexarm::simulate(&p).unwrap();
    let (l, rho, ei) = (p.l2, p.rho2, p.ei2);
    let dt = p.duration / p.steps as f64;
    assert!(r.omega[0] * dt < 1e-9);
    // The modal load N_1 from the outputs and the closed forms of docs/model.md §6.
    let hub2 = p.hub2_factor * rho * l * l * l / 3.0;
    let inertia: Vec<f64> =
        r.t.iter().map(|t| p.m3_start * (1.0 + p.m3_growth * t / p.duration) * p.gyration_radius.powi(2)).collect();
    let f: Vec<f64> = (0..r.t.len()).map(|i| -(r.tau2_rigid[i] - hub2 * r.ddtheta2[i]) / ei).collect();
    let tip: Vec<f64> = (0..r.t.len()).map(|i| -inertia[i] / ei * r.ddtheta2[i]).collect();
    let (f_acc, tip_acc) = (second_difference(&f, dt), second_difference(&tip, dt));
    let (beta, sgn, amp) = (std::f64::consts::PI, -1.0, (2.0 / (rho * l)).sqrt());
    let int_sin = l * (1.0 - sgn) / beta;
    let int_x_sin = -sgn * l * l / beta;
    let int_x2_sin = -sgn * l.powi(3) / beta + 2.0 * (sgn - 1.0) * l.powi(3) / beta.powi(3);
    let int_x3_sin = -sgn * l.powi(4) / beta + 6.0 * sgn * l.powi(4) / beta.powi(3);
    let g1 = rho * amp * int_x_sin;
    let h1 = rho * amp * (-l / 3.0 * int_x_sin + 0.5 * int_x2_sin - int_x3_sin / (6.0 * l));
    let q1 = rho * amp * (-l / 6.0 * int_x_sin + int_x3_sin / (6.0 * l));
    let v1 = amp * int_sin;
    let load: Vec<f64> = (0..r.t.len())
        .map(|i| {
            let rel = r.theta2[i] - r.theta1[i];
            let a1 = r.ddtheta1[i] * rel.cos() + r.dtheta1[i].powi(2) * rel.sin();
            -(g1 * r.ddtheta2[i] + h1 * f_acc[i] + q1 * tip_acc[i]) - rho * p.l1 * a1 * v1
        })
        .collect();
    // With omega t below 1e-6 the oscillator is a free mass to 1e-12: zeta'' = N, whose
    // exact solution for a piecewise-linear N is the trapezoid of the velocity and
    // h^2 (2 N_i + N_i+1) / 6 for the position.
    let (mut z, mut v) = (0.0, 0.0);
    let mut want = vec![0.0];
    for i in 0..load.len() - 1 {
        z += dt * v + dt * dt * (2.0 * load[i] + load[i + 1]) / 6.0;
        v += dt * (load[i] + load[i + 1]) / 2.0;
        want.push(z);
    }
    let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(scale > 0.0);
    for (i, w) in want.iter().enumerate() {
        let got = r.zeta[i][0];
        assert!((got - w).abs() <= 1e-9 * scale, "t = {}: zeta_1 {got} vs {w}", r.t[i]);
    }
}
