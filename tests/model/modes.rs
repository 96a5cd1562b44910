//! The assumed-mode basis of link 2 (docs/model.md §6) against closed forms and
//! independent quadrature.

use crate::common::simpson;
use std::f64::consts::PI;

use flexarm::model::beam::{mode_shape, shift_g, shift_h, shift_h_slope, shift_q, shift_q_slope, Beam};

const L: f64 = 0.75;
const RHO: f64 = 0.27;
const EI: f64 = 2.4507;

/// The closed forms printed in docs/model.md §6 (beta = k pi, sgn = (-1)^k).
struct ClosedForm {
    int_sin: f64,
    int_x_sin: f64,
    int_x2_sin: f64,
    int_x3_sin: f64,
}

fn closed_form(k: usize, l: f64) -> ClosedForm {
    let beta = k as f64 * PI;
    let sgn = if k % 2 == 0 { 1.0 } else { -1.0 };
    ClosedForm {
        int_sin: l * (1.0 - sgn) / beta,
        int_x_sin: -sgn * l * l / beta,
        int_x2_sin: -sgn * l.powi(3) / beta + 2.0 * (sgn - 1.0) * l.powi(3) / beta.powi(3),
        int_x3_sin: -sgn * l.powi(4) / beta + 6.0 * sgn * l.powi(4) / beta.powi(3),
    }
}

#[test]
fn modal_integrals_match_the_closed_forms_for_k_1_to_20() {
    let beam = Beam::new(L, RHO, EI, 20);
    let amp = (2.0 / (RHO * L)).sqrt();
    for k in 1..=20 {
        let cf = closed_form(k, L);
        let g = RHO * amp * cf.int_x_sin;
        let h = RHO * amp * (-L / 3.0 * cf.int_x_sin + 0.5 * cf.int_x2_sin - cf.int_x3_sin / (6.0 * L));
        let q = RHO * amp * (-L / 6.0 * cf.int_x_sin + cf.int_x3_sin / (6.0 * L));
        let v = amp * cf.int_sin;
        let mi = &beam.integrals;
        let close = |got: f64, want: f64| (got - want).abs() <= 1e-12 * (1.0 + want.abs());
        assert!(close(mi.g[k - 1], g), "G_{k}: {} vs {}", mi.g[k - 1], g);
        assert!(close(mi.h[k - 1], h), "H_{k}: {} vs {}", mi.h[k - 1], h);
        assert!(close(mi.q[k - 1], q), "Q_{k}: {} vs {}", mi.q[k - 1], q);
        assert!(close(mi.v[k - 1], v), "V_{k}: {} vs {}", mi.v[k - 1], v);
    }
}

#[test]
fn modes_are_mass_orthonormal() {
    for j in 1..=20 {
        for k in 1..=20 {
            let m = simpson(|x| RHO * mode_shape(j, x, L, RHO) * mode_shape(k, x, L, RHO), L, 4000);
            let want = if j == k { 1.0 } else { 0.0 };
            assert!((m - want).abs() < 1e-9, "int rho v_{j} v_{k} = {m}");
        }
    }
    // The code's own Gram matrix agrees.
    let beam = Beam::new(L, RHO, EI, 20);
    for j in 0..20 {
        for k in 0..20 {
            let want = if j == k { 1.0 } else { 0.0 };
            assert!((beam.gram[(j, k)] - want).abs() < 1e-12);
        }
    }
}

#[test]
fn natural_frequencies_equal_the_rayleigh_quotient_of_each_mode() {
    let beam = Beam::new(L, RHO, EI, 10);
    for k in 1..=10 {
        // v'' by a central difference of the mode shape, then EI int v''^2 / int rho v^2.
        let d = 1e-4;
        let curvature = |x: f64| {
            (mode_shape(k, x + d, L, RHO) - 2.0 * mode_shape(k, x, L, RHO) + mode_shape(k, x - d, L, RHO)) / (d * d)
        };
        let stiffness = simpson(|x| EI * curvature(x).powi(2), L, 4000);
        let mass = simpson(|x| RHO * mode_shape(k, x, L, RHO).powi(2), L, 4000);
        let omega = (stiffness / mass).sqrt();
        let rel = (beam.omega[k - 1] - omega).abs() / omega;
        assert!(rel < 1e-5, "omega_{k}: {} vs Rayleigh {omega}", beam.omega[k - 1]);
    }
}

#[test]
fn shifting_functions_satisfy_their_boundary_conditions() {
    let second = |f: &dyn Fn(f64) -> f64, x: f64| {
        let d = 1e-4;
        (f(x + d) - 2.0 * f(x) + f(x - d)) / (d * d)
    };
    let h = |x: f64| shift_h(x, L);
    let q = |x: f64| shift_q(x, L);
    // y(0) = 0 and y(l2) = l2 theta2 are carried by g alone: g(0) = 0, g(l2) = l2.
    assert_eq!(shift_g(0.0), 0.0);
    assert_eq!(shift_g(L), L);
    for (name, f, curv0, curv_l) in [("h", &h as &dyn Fn(f64) -> f64, 1.0, 0.0), ("q", &q, 0.0, 1.0)] {
        assert!(f(0.0).abs() < 1e-15, "{name}(0)");
        assert!(f(L).abs() < 1e-15, "{name}(l2)");
        assert!((second(f, 0.0) - curv0).abs() < 1e-6, "{name}''(0) = {}", second(f, 0.0));
        assert!((second(f, L) - curv_l).abs() < 1e-6, "{name}''(l2) = {}", second(f, L));
    }
    // g'' = 0 everywhere and the modes have zero curvature at both ends.
    assert!(second(&shift_g, 0.3).abs() < 1e-6);
    for k in 1..=10 {
        let v = |x: f64| mode_shape(k, x, L, RHO);
        assert!(v(0.0).abs() < 1e-15 && v(L).abs() < 1e-12);
        assert!(second(&v, 0.0).abs() < 1e-3 && second(&v, L).abs() < 1e-3);
    }
    // The slopes used by the flexible torques: h'(0) = -l2/3, q'(0) = -l2/6,
    // h'(l2) = l2/6, q'(l2) = l2/3 (docs/model.md §6), and they are the derivatives.
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(close(shift_h_slope(0.0, L), -L / 3.0) && close(shift_q_slope(0.0, L), -L / 6.0));
    assert!(close(shift_h_slope(L, L), L / 6.0) && close(shift_q_slope(L, L), L / 3.0));
    for x in [0.1, 0.4, 0.7] {
        let d = 1e-6;
        assert!(((h(x + d) - h(x - d)) / (2.0 * d) - shift_h_slope(x, L)).abs() < 1e-8);
        assert!(((q(x + d) - q(x - d)) / (2.0 * d) - shift_q_slope(x, L)).abs() < 1e-8);
    }
}
