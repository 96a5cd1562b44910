//! The forward model's equations (docs/model.md §11) against the Lagrangian written
//! here from the geometry: M and hv against numerical differentiation of T and U, the
//! beam rows against the weak form of section 6's beam equation, the angle rows
//! against section 6's inverse dynamics. `kinetic` and `potential` also serve the
//! energy check of `runs.rs`.

use std::f64::consts::PI;
use std::num::NonZeroUsize;

use flexarm::model::beam::Beam;
use flexarm::model::flexible::{flexible_torque, BeamState, DeflectionIntegrals};
use flexarm::model::kinematics::{Frames, JointState};
use flexarm::model::params::Params;
use flexarm::model::replay::lagrangian::Lagrangian;
use flexarm::model::rigid::{Payload, RigidArm};
use gauss_quad::legendre::GaussLegendre;
use nalgebra::{DMatrix, DVector, Vector2};
use proptest::prelude::*;

// ---------------------------------------------------------------------------------
// The Lagrangian of docs/model.md §11, written out here from the geometry.

/// Gauss-Legendre nodes and weights on [0, l]; 64 points, not the code's 4 m + 24.
fn rule(l: f64) -> Vec<(f64, f64)> {
    GaussLegendre::new(NonZeroUsize::new(64).unwrap())
        .as_node_weight_pairs()
        .iter()
        .map(|&(x, w)| (0.5 * l * (x + 1.0), 0.5 * l * w))
        .collect()
}

/// The k-th derivative (k = 0..4) of the basis (sin(j pi x / l), j = 1..n; h; q) at x,
/// with h = -l x/3 + x^2/2 - x^3/(6 l) and q = -l x/6 + x^3/(6 l) (docs/model.md §6, eq. 11).
fn phi(n: usize, l: f64, x: f64, k: usize) -> Vec<f64> {
    let mut out: Vec<f64> = (1..=n)
        .map(|j| {
            let b = j as f64 * PI / l;
            let (s, c) = (b * x).sin_cos();
            [s, b * c, -b * b * s, -b * b * b * c, b.powi(4) * s][k]
        })
        .collect();
    let h = [
        -l * x / 3.0 + x * x / 2.0 - x.powi(3) / (6.0 * l),
        -l / 3.0 + x - x * x / (2.0 * l),
        1.0 - x / l,
        -1.0 / l,
        0.0,
    ];
    let q = [-l * x / 6.0 + x.powi(3) / (6.0 * l), -l / 6.0 + x * x / (2.0 * l), x / l, 1.0 / l, 0.0];
    out.push(h[k]);
    out.push(q[k]);
    out
}

/// sum_j c_j phi_j^(k)(x).
fn field(c: &[f64], l: f64, x: f64, k: usize) -> f64 {
    phi(c.len() - 2, l, x, k).iter().zip(c).map(|(p, c)| p * c).sum()
}

/// The velocity of the point l1 e1 + x e2 + w e2perp of link 2:
/// l1 theta1-dot e1perp + (x theta2-dot + w-dot) e2perp - w theta2-dot e2.
fn point_velocity(p: &Params, q: &[f64], qd: &[f64], x: f64) -> [f64; 2] {
    let (e1, e2) = ([q[0].cos(), q[0].sin()], [q[1].cos(), q[1].sin()]);
    let (e1p, e2p) = ([-e1[1], e1[0]], [-e2[1], e2[0]]);
    let w = field(&q[2..], p.l2, x, 0);
    let wd = field(&qd[2..], p.l2, x, 0);
    let along = x * qd[1] + wd;
    [0, 1].map(|i| p.l1 * qd[0] * e1p[i] + along * e2p[i] - w * qd[1] * e2[i])
}

/// T = (I1 + Ih1) theta1-dot^2 / 2 + int rho2 |r-dot|^2 / 2 + m3 |p-dot|^2 / 2
///   + I3 (theta2-dot + w-dot'(l2))^2 / 2 + Ih2 (theta2-dot + w-dot'(0))^2 / 2.
pub(crate) fn kinetic(p: &Params, load: Payload, q: &[f64], qd: &[f64]) -> f64 {
    let speed2 = |x: f64| {
        let v = point_velocity(p, q, qd, x);
        v[0] * v[0] + v[1] * v[1]
    };
    let link2: f64 = rule(p.l2).iter().map(|&(x, w)| w * 0.5 * p.rho2 * speed2(x)).sum();
    let tip_turn = qd[1] + field(&qd[2..], p.l2, p.l2, 1);
    let hub_turn = qd[1] + field(&qd[2..], p.l2, 0.0, 1);
    let hub2 = p.hub2_factor * p.rho2 * p.l2.powi(3) / 3.0;
    0.5 * p.i1 * (1.0 + p.hub1_factor) * qd[0] * qd[0]
        + link2
        + 0.5 * load.mass * speed2(p.l2)
        + 0.5 * load.inertia * tip_turn * tip_turn
        + 0.5 * hub2 * hub_turn * hub_turn
}

/// U = int EI w''^2 / 2.
pub(crate) fn potential(p: &Params, q: &[f64]) -> f64 {
    rule(p.l2).iter().map(|&(x, w)| w * 0.5 * p.ei2 * field(&q[2..], p.l2, x, 2).powi(2)).sum()
}

fn with(v: &[f64], k: usize, by: f64) -> Vec<f64> {
    let mut out = v.to_vec();
    out[k] += by;
    out
}

/// d/ds g(s) at 0 by the fourth-order central difference with step e.
fn derivative(g: impl Fn(f64) -> f64, e: f64) -> f64 {
    (-g(2.0 * e) + 8.0 * g(e) - 8.0 * g(-e) + g(-2.0 * e)) / (12.0 * e)
}

/// M_ij = d2T / dqd_i dqd_j; T is quadratic in qd, so the central difference with a
/// unit step is exact up to rounding.
fn mass_by_differences(p: &Params, load: Payload, q: &[f64], qd: &[f64]) -> DMatrix<f64> {
    let d = q.len();
    let t = |v: &[f64]| kinetic(p, load, q, v);
    DMatrix::from_fn(d, d, |i, j| {
        let pp = with(&with(qd, i, 1.0), j, 1.0);
        let pm = with(&with(qd, i, 1.0), j, -1.0);
        let mp = with(&with(qd, i, -1.0), j, 1.0);
        let mm = with(&with(qd, i, -1.0), j, -1.0);
        (t(&pp) - t(&pm) - t(&mp) + t(&mm)) / 4.0
    })
}

/// The three parts of hv = d/dt(dT/dqd) - dT/dq + dU/dq at qd-dot = 0, each by
/// differences: dT/dqd exactly (unit step), its rate along qd and dT/dq by
/// fourth-order differences, dU/dq exactly (U is quadratic in eta).
fn velocity_terms_by_differences(p: &Params, load: Payload, q: &[f64], qd: &[f64]) -> Vec<[f64; 3]> {
    let d = q.len();
    let momentum =
        |q: &[f64], i: usize| (kinetic(p, load, q, &with(qd, i, 1.0)) - kinetic(p, load, q, &with(qd, i, -1.0))) / 2.0;
    let along = |s: f64| q.iter().zip(qd).map(|(a, b)| a + s * b).collect::<Vec<f64>>();
    (0..d)
        .map(|i| {
            let rate = derivative(|s| momentum(&along(s), i), 1e-3);
            let force = derivative(|s| kinetic(p, load, &with(q, i, s), qd), 1e-3);
            let elastic = (potential(p, &with(q, i, 1.0)) - potential(p, &with(q, i, -1.0))) / 2.0;
            [rate, -force, elastic]
        })
        .collect()
}

/// A random state of the forward model with n sines.
fn state(n: usize, seed: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let d = n + 4;
    let pick = |k: usize| seed[k % seed.len()] * (1.0 + 0.37 * k as f64).sin();
    let mut q = vec![0.0; d];
    let mut qd = vec![0.0; d];
    q[0] = 3.0 * pick(0);
    q[1] = 3.0 * pick(1);
    qd[0] = 2.0 * pick(2);
    qd[1] = 2.0 * pick(3);
    for k in 2..d {
        let size = if k < 2 + n { 0.02 } else { 0.3 };
        q[k] = size * pick(2 * k);
        qd[k] = 10.0 * size * pick(2 * k + 1);
    }
    (q, qd)
}

fn params_with_modes(n: usize, m3: f64, k: f64) -> Params {
    let mut p = Params::default();
    p.modes = n;
    p.m3_start = m3;
    p.gyration_radius = k;
    p
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Check 1: M = d2T/dqd2 and hv = d/dt(dT/dqd) - dT/dq + dU/dq.
    #[test]
    fn mass_matrix_and_velocity_terms_follow_from_the_lagrangian(
        n in 1usize..6,
        seed in prop::collection::vec(-1.0f64..1.0, 7),
        m3 in 0.0f64..1.0,
        k in 0.0f64..0.1,
    ) {
        let p = params_with_modes(n, m3, k);
        let load = Payload { mass: m3, inertia: m3 * k * k };
        let (q, qd) = state(n, &seed);
        let model = Lagrangian::new(&p);
        let m = model.mass_matrix(&q, load);
        let m_ref = mass_by_differences(&p, load, &q, &qd);
        let peak = m_ref.amax();
        for (a, b) in m.iter().zip(m_ref.iter()) {
            prop_assert!((a - b).abs() <= 1e-11 * peak, "M {a} vs {b}");
        }
        let hv = model.velocity_terms(&q, &qd, load);
        for (i, parts) in velocity_terms_by_differences(&p, load, &q, &qd).iter().enumerate() {
            let expected: f64 = parts.iter().sum();
            let size: f64 = parts.iter().map(|v| v.abs()).sum::<f64>().max(1e-12);
            prop_assert!((hv[i] - expected).abs() <= 1e-8 * size, "hv[{i}] = {} vs {expected} (terms {parts:?})", hv[i]);
        }
    }

    /// Check 4: the eta rows of M x-ddot + hv are the weak form of section 6's beam
    /// equation rho2 (w-ddot + x theta2-ddot + l1 A1 - theta2-dot^2 w) + EI w'''' = 0,
    /// A1 = theta1-ddot c + theta1-dot^2 s, tested with each phi_j and integrated by
    /// parts twice, which leaves the end moments
    /// phi_j'(l2) (EI w''(l2) + I3 (theta2-ddot + w-ddot'(l2)))
    /// + phi_j'(0) (Ih2 (theta2-ddot + w-ddot'(0)) - EI w''(0)).
    #[test]
    fn eta_equations_are_the_weak_form_of_the_beam_equation(
        n in 1usize..6,
        seed in prop::collection::vec(-1.0f64..1.0, 7),
        accel in prop::collection::vec(-5.0f64..5.0, 10),
        m3 in 0.0f64..1.0,
        k in 0.0f64..0.1,
    ) {
        let p = params_with_modes(n, m3, k);
        let load = Payload { mass: m3, inertia: m3 * k * k };
        let (q, qd) = state(n, &seed);
        let d = n + 4;
        let qdd: Vec<f64> = (0..d).map(|i| accel[i % accel.len()] * if i < 2 + n { 1.0 } else { 10.0 }).collect();
        let model = Lagrangian::new(&p);
        let lhs = model.mass_matrix(&q, load) * DVector::from_column_slice(&qdd) + model.velocity_terms(&q, &qd, load);

        let l2 = p.l2;
        let (s, c) = (q[1] - q[0]).sin_cos();
        let a1 = qdd[0] * c + qd[0] * qd[0] * s;
        let (eta, eta_dd) = (&q[2..], &qdd[2..]);
        let hub2 = p.hub2_factor * p.rho2 * l2.powi(3) / 3.0;
        let tip_moment = p.ei2 * field(eta, l2, l2, 2) + load.inertia * (qdd[1] + field(eta_dd, l2, l2, 1));
        let root_moment = hub2 * (qdd[1] + field(eta_dd, l2, 0.0, 1)) - p.ei2 * field(eta, l2, 0.0, 2);
        for j in 0..n + 2 {
            let load_j: f64 = rule(l2).iter().map(|&(x, w)| {
                let beam = p.rho2 * (field(eta_dd, l2, x, 0) + x * qdd[1] + p.l1 * a1 - qd[1] * qd[1] * field(eta, l2, x, 0))
                    + p.ei2 * field(eta, l2, x, 4);
                w * phi(n, l2, x, 0)[j] * beam
            }).sum();
            let expected = load_j + phi(n, l2, l2, 1)[j] * tip_moment + phi(n, l2, 0.0, 1)[j] * root_moment;
            let size = expected.abs() + lhs[2 + j].abs() + 1e-9;
            prop_assert!((lhs[2 + j] - expected).abs() <= 1e-9 * size, "row {j}: {} vs {expected}", lhs[2 + j]);
        }
    }

    /// The theta rows of M x-ddot + hv are section 6's consistent flexible torques
    /// (without contact) for the same w: the forward and the inverse model share eq. 1.
    #[test]
    fn theta_equations_are_the_consistent_inverse_dynamics(
        n in 1usize..6,
        seed in prop::collection::vec(-1.0f64..1.0, 7),
        accel in prop::collection::vec(-5.0f64..5.0, 10),
    ) {
        let p = Params { modes: n, ..Params::default() };
        let load = Payload { mass: p.m3_start, inertia: p.tip_inertia(0.0) };
        let (q, qd) = state(n, &seed);
        let d = n + 4;
        let qdd: Vec<f64> = (0..d).map(|i| accel[i % accel.len()]).collect();
        let model = Lagrangian::new(&p);
        let lhs = model.mass_matrix(&q, load) * DVector::from_column_slice(&qdd) + model.velocity_terms(&q, &qd, load);
        // Section 6's coordinates: v_k = sqrt(2 / (rho2 l2)) sin, so zeta_k = eta_k / sqrt(2 / (rho2 l2)).
        let amp = (2.0 / (p.rho2 * p.l2)).sqrt();
        let coords = |v: &[f64]| DVector::from_iterator(n + 2, (0..n + 2).map(|j| if j < n { v[2 + j] / amp } else { v[2 + j] }));
        let beam = Beam::new(p.l2, p.rho2, p.ei2, n);
        let bs = BeamState { coord: coords(&q), rate: coords(&qd), accel: coords(&qdd) };
        let joints = JointState {
            theta: Vector2::new(q[0], q[1]),
            rate: Vector2::new(qd[0], qd[1]),
            accel: Vector2::new(qdd[0], qdd[1]),
        };
        let tau = flexible_torque(&RigidArm::new(&p), &Frames::new(joints.theta), &joints, load, Vector2::zeros(), &DeflectionIntegrals::of(&beam, &bs));
        for j in 0..2 {
            prop_assert!((lhs[j] - tau[j]).abs() <= 1e-10 * (1.0 + tau[j].abs()), "row {j}: {} vs {}", lhs[j], tau[j]);
        }
    }
}
