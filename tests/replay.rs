//! The replay of docs/model.md §11, each part checked against an independent
//! computation: the equations of motion against a numerical differentiation of the
//! Lagrangian written here from the geometry, the beam rows against the weak form of
//! section 6's beam equation, the angle rows against section 6's inverse dynamics,
//! energy conservation, the rigid limit, the integrator's own error, the figures of
//! section 11 at the defaults, the hold, unilateral contact, and random parameters.

use std::f64::consts::PI;
use std::num::NonZeroUsize;

use flexarm::model::beam::Beam;
use flexarm::model::flexible::{flexible_torque, BeamState, DeflectionIntegrals};
use flexarm::model::kinematics::{Frames, JointState};
use flexarm::model::params::{Contact, Formulation, Params};
use flexarm::model::replay::forces;
use flexarm::model::replay::lagrangian::Lagrangian;
use flexarm::model::replay::{replay, replay_with, ReplayInput, ReplayOutput, Settings};
use flexarm::model::rigid::{Payload, RigidArm};
use flexarm::{simulate, FlexError, Results};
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
fn kinetic(p: &Params, load: Payload, q: &[f64], qd: &[f64]) -> f64 {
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
fn potential(p: &Params, q: &[f64]) -> f64 {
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

// ---------------------------------------------------------------------------------
// Runs: the inputs of a replay from a simulation.

/// Which torques to replay.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Torques {
    /// u1 = tau1 + tau2, u2 = tau2 of the run's formulation.
    Flexible,
    /// u1 = tau1_rigid + tau2_rigid, u2 = tau2_rigid.
    Rigid,
}

/// A simulation and the owned inputs of its replay.
struct Case {
    p: Params,
    r: Results,
    t: Vec<f64>,
    u1: Vec<f64>,
    u2: Vec<f64>,
    tip: Vec<[f64; 2]>,
    fn_plan: Vec<f64>,
    beam0: [f64; 4],
}

/// f = -tau2_root / EI and p_tip = -(I3 / EI) theta2-ddot at the first samples, with
/// tau2_root = tau2_rigid - Ih2 theta2-ddot ("consistent") or tau2_rigid ("paper"),
/// and their 3-point one-sided differences (docs/model.md §6 to §8).
fn beam_start(p: &Params, r: &Results) -> [f64; 4] {
    let dt = r.t[1] - r.t[0];
    let hub2 = p.hub2_factor * p.rho2 * p.l2.powi(3) / 3.0;
    let f = |i: usize| {
        let root = match p.formulation {
            Formulation::Consistent => r.tau2_rigid[i] - hub2 * r.ddtheta2[i],
            Formulation::Paper => r.tau2_rigid[i],
        };
        -root / p.ei2
    };
    let tip = |i: usize| -(p.tip_inertia(r.t[i] / p.duration) / p.ei2) * r.ddtheta2[i];
    let rate = |g: &dyn Fn(usize) -> f64| (-3.0 * g(0) + 4.0 * g(1) - g(2)) / (2.0 * dt);
    [f(0), tip(0), rate(&f), rate(&tip)]
}

impl Case {
    fn new(p: Params, torques: Torques) -> Case {
        let r = simulate(&p).unwrap();
        Case::of(p, r, torques)
    }

    /// The replay inputs of the simulation `r` of `p`.
    fn of(p: Params, r: Results, torques: Torques) -> Case {
        let (u1, u2) = match torques {
            Torques::Flexible => (r.motor1.clone(), r.motor2.clone()),
            Torques::Rigid => {
                (r.tau1_rigid.iter().zip(&r.tau2_rigid).map(|(a, b)| a + b).collect(), r.tau2_rigid.clone())
            }
        };
        let tip = r.tip_x.iter().zip(&r.tip_y).map(|(x, y)| [*x, *y]).collect();
        let beam0 = beam_start(&p, &r);
        Case { t: r.t.clone(), fn_plan: r.f_normal.clone(), p, r, u1, u2, tip, beam0 }
    }

    /// The motion and a hold of `samples` more samples on the same grid, with the
    /// planned tip and fn held at their last values and the torques at `u`.
    fn with_hold(mut self, samples: usize, u: [f64; 2]) -> Case {
        let dt = self.p.duration / self.p.steps as f64;
        for i in 1..=samples {
            self.t.push((self.p.steps + i) as f64 * dt);
            self.u1.push(u[0]);
            self.u2.push(u[1]);
            self.fn_plan.push(*self.fn_plan.last().unwrap());
            self.tip.push(*self.tip.last().unwrap());
        }
        self
    }

    fn input(&self) -> ReplayInput<'_> {
        let r = &self.r;
        ReplayInput {
            params: &self.p,
            t: &self.t,
            u1: &self.u1,
            u2: &self.u2,
            theta0: [r.theta1[0], r.theta2[0]],
            rate0: [r.dtheta1[0], r.dtheta2[0]],
            plan_tip: &self.tip,
            fn_plan: &self.fn_plan,
            beam0: self.beam0,
        }
    }

    fn replay(&self) -> ReplayOutput {
        replay(&self.input()).unwrap()
    }
}

fn params(change: impl FnOnce(&mut Params)) -> Params {
    let mut p = Params::default();
    change(&mut p);
    p
}

/// max over the common samples of |p_a - p_b|, m.
fn tip_distance(a: &ReplayOutput, b: &ReplayOutput) -> f64 {
    let n = a.t.len().min(b.t.len());
    (0..n).map(|i| (a.tip_x[i] - b.tip_x[i]).hypot(a.tip_y[i] - b.tip_y[i])).fold(0.0, f64::max)
}

/// Check 2: with zero torques and ks = 0 (and a constant payload) nothing works on the
/// arm, so T + U, computed here by quadrature from the replayed state, stays constant.
/// The beam starts bent and moving, the arm turning, so every mode carries energy.
#[test]
fn energy_is_conserved_without_torques_or_contact() {
    let p = params(|p| {
        p.ks = 0.0;
        p.m3_growth = 0.0;
    });
    let case = Case::new(p.clone(), Torques::Flexible);
    let zeros = vec![0.0; case.t.len()];
    let input = ReplayInput { u1: &zeros, u2: &zeros, rate0: [0.3, -0.5], ..case.input() };
    // Nothing holds the arm to the plan: no stop.
    let out = replay_with(&input, &Settings { stop_distance_m: f64::INFINITY, ..Settings::default() }).unwrap();
    assert_eq!(out.stopped_at, None);
    assert_eq!(out.t.len(), case.t.len());
    let load = Payload { mass: p.m3_start, inertia: p.tip_inertia(0.0) };
    let energy = |i: usize| {
        let q: Vec<f64> = [out.theta1[i], out.theta2[i]].into_iter().chain(out.eta[i].iter().copied()).collect();
        let qd: Vec<f64> = [out.rate1[i], out.rate2[i]].into_iter().chain(out.eta_rate[i].iter().copied()).collect();
        kinetic(&p, load, &q, &qd) + potential(&p, &q)
    };
    let e0 = energy(0);
    let drift = (0..out.t.len()).step_by(10).map(|i| (energy(i) - e0).abs() / e0).fold(0.0, f64::max);
    eprintln!("E0 = {e0:.6e} J, max relative drift {drift:.2e}, {:?}", out.stats);
    assert!(drift < 1e-8, "relative energy drift {drift:.2e}");
}

/// Check 6: docs/model.md §11's figure for the consistent torques, "within about
/// 0.01 mm of the plan", bracketed from both sides.
#[test]
fn consistent_torques_keep_the_tip_within_hundredths_of_a_millimetre() {
    let case = Case::new(Params::default(), Torques::Flexible);
    let out = case.replay();
    eprintln!("consistent: tip error {:.4e} m, force error {:?}, {:?}", out.tip_error, out.force_error, out.stats);
    assert_eq!(out.stopped_at, None);
    assert_eq!(out.t, case.t);
    assert!(out.tip_error > 0.003e-3 && out.tip_error < 0.03e-3, "tip error {} m", out.tip_error);
    // The normal force misses by ks times the tip error, against a force of about 1 N.
    let force_error = out.force_error.unwrap();
    assert!(force_error > 1e-6 && force_error < 1e-3, "force error {force_error}");
    assert!(out.tip_deviation[0] < 1e-12, "the replay starts on the plan");
}

/// Check 6: the rigid torques (no beam terms) "miss by about 10 mm".
#[test]
fn rigid_torques_miss_by_about_ten_millimetres() {
    let out = Case::new(Params::default(), Torques::Rigid).replay();
    eprintln!("rigid: tip error {:.4e} m, force error {:?}", out.tip_error, out.force_error);
    assert_eq!(out.stopped_at, None);
    assert!(out.tip_error > 3e-3 && out.tip_error < 30e-3, "tip error {} m", out.tip_error);
}

/// Check 6: the torques of the equations as printed ("paper") throw the arm off: the
/// tip is more than 0.1 m from the plan within the motion, and the replay stops there.
#[test]
fn paper_torques_throw_the_arm_off_within_the_motion() {
    let p = params(|p| p.formulation = Formulation::Paper);
    let case = Case::new(p.clone(), Torques::Flexible);
    let out = case.replay();
    eprintln!(
        "paper: stopped at {:?} s, tip error {:.4e} m, force error {:?}",
        out.stopped_at, out.tip_error, out.force_error
    );
    let stop = out.stopped_at.expect("the paper's torques leave the plan");
    assert!(stop > 0.0 && stop < p.duration, "stopped at {stop} s");
    assert_eq!(*out.t.last().unwrap(), stop);
    assert!(out.t.len() < case.t.len());
    assert!(*out.tip_deviation.last().unwrap() > 0.1);
    assert!(out.tip_deviation[..out.t.len() - 1].iter().all(|d| *d <= 0.1));
    assert!(out.tip_error > 0.1);
}

/// Check 3: with EI 1e4 times larger the beam is all but rigid, and the rigid torques
/// follow the plan to better than 0.1 % of their miss at the nominal EI.
#[test]
fn in_the_rigid_limit_the_rigid_torques_follow_the_plan() {
    let nominal = Case::new(Params::default(), Torques::Rigid).replay().tip_error;
    let stiff = Case::new(params(|p| p.ei2 *= 1e4), Torques::Rigid).replay().tip_error;
    eprintln!("rigid torques: tip error {nominal:.4e} m at EI, {stiff:.4e} m at 1e4 EI");
    assert!(stiff < 1e-3 * nominal, "{stiff} m against {nominal} m");
}

/// Check 5: the integrator's own error, by halving its tolerance and, separately, its
/// largest step, is below docs/model.md §11's bound: 1 % of the tip error or
/// 1e-7 m, whichever is larger; at the defaults, at 10 modes and at EI x 1e4 (stiff:
/// the highest sine's omega is 4.7e4 rad/s there, omega dt = 120), consistent and rigid.
#[test]
fn integrator_error_is_below_the_bound_of_section_11() {
    let cases = [
        ("defaults", Params::default(), Torques::Flexible),
        ("defaults, rigid torques", Params::default(), Torques::Rigid),
        ("10 modes", params(|p| p.modes = 10), Torques::Flexible),
        ("EI x 1e4", params(|p| p.ei2 *= 1e4), Torques::Flexible),
    ];
    for (name, p, torques) in cases {
        let case = Case::new(p.clone(), torques);
        let input = case.input();
        let base = Settings::default();
        let out = replay_with(&input, &base).unwrap();
        let half_tol = replay_with(&input, &Settings { tolerance_m: base.tolerance_m / 2.0, ..base }).unwrap();
        let dt = p.duration / p.steps as f64;
        let half_step = replay_with(&input, &Settings { max_step_s: Some(dt / 2.0), ..base }).unwrap();
        let bound = (0.01 * out.tip_error).max(1e-7);
        let (by_tol, by_step) = (tip_distance(&out, &half_tol), tip_distance(&out, &half_step));
        eprintln!(
            "{name}: tip error {:.3e} m; halving the tolerance moves the tip by {by_tol:.2e} m, halving the step by {by_step:.2e} m (bound {bound:.1e} m); {:?}",
            out.tip_error, out.stats
        );
        assert!(by_tol < bound && by_step < bound, "{name}");
        assert_eq!(out.t.len(), half_tol.t.len());
    }
}

/// The hold of docs/model.md §10.1: for t > T the surface angle and the payload are their
/// values at T.
#[test]
fn in_a_hold_the_surface_and_the_payload_keep_their_values_at_t() {
    let p = Params::default();
    let t_end = p.duration;
    let alpha_end = flexarm::model::planning::surface_angle(&p, t_end).pos;
    assert_eq!(alpha_end, p.surface.alpha_end);
    for t in [t_end, t_end + 1e-9, t_end + 0.5, t_end + 20.0] {
        assert_eq!(forces::held_surface_angle(&p, t), alpha_end);
        let load = forces::held_payload(&p, t);
        assert_eq!((load.mass, load.inertia), (p.tip_mass(1.0), p.tip_inertia(1.0)));
    }
    let before = t_end * 0.9;
    assert_eq!(forces::held_surface_angle(&p, before), flexarm::model::planning::surface_angle(&p, before).pos);
    assert_eq!(forces::held_payload(&p, before).mass, p.tip_mass(0.9));
}

/// A hold past T, on the same grid, with the static torques that hold the arm at the
/// plan's end pose: the plan ends at rest, so they are J^T F, the rigid torques at T.
fn hold_at_the_static_torques(p: &Params, torques: Torques, samples: usize) -> (ReplayOutput, f64, f64) {
    let plain = Case::new(p.clone(), torques);
    let last = p.steps;
    let static_torque = [plain.r.tau1_rigid[last] + plain.r.tau2_rigid[last], plain.r.tau2_rigid[last]];
    let out = plain.with_hold(samples, static_torque).replay();
    assert_eq!(out.stopped_at, None);
    assert_eq!(out.t.len(), p.steps + 1 + samples);
    let in_motion = out.tip_deviation[..=last].iter().fold(0.0f64, |m, v| m.max(*v));
    let in_hold = out.tip_deviation[last..].iter().fold(0.0f64, |m, v| m.max(*v));
    (out, in_motion, in_hold)
}

/// A hold of 2 s at the static torques with a stiff beam (EI x 1e4, rigid torques):
/// the beam hardly rings, so the arm, which arrives on the plan all but at rest, stays
/// within 10 um of it (it slides on by what its small arrival speed carries). Were the
/// surface still turning past T (Q = sin(pi sigma / 2) turns it back by 0.1 rad by
/// sigma = 1.4), its spring would push the tip centimetres away.
#[test]
fn in_a_hold_a_stiff_arm_at_the_static_torques_stays_at_its_end_point() {
    let p = params(|p| p.ei2 *= 1e4);
    let (out, in_motion, in_hold) = hold_at_the_static_torques(&p, Torques::Rigid, 2 * p.steps / 5);
    eprintln!("stiff hold: max tip deviation {in_motion:.3e} m in the motion, {in_hold:.3e} m in the hold");
    assert!(*out.t.last().unwrap() > p.duration + 1.99);
    assert!(in_motion < 1e-5 && in_hold < 1e-5, "{in_hold} m in the hold");
}

/// The flexible arm in a hold: its beam rings on, undamped, and with frozen torques
/// nothing cancels the ringing's reaction on the arm (the inverse dynamics of a hold,
/// docs/model.md §10.1, would), so the tip wanders on the contact spring and slides slowly
/// along the frictionless surface: by a fraction of a millimetre in 2 s at the static
/// torques, by millimetres with the motion's last torques held (which hold the beam's
/// inertial reaction at T as well). Neither leaves the plan by 0.1 m.
#[test]
fn in_a_hold_the_flexible_arm_stays_near_its_end_point() {
    let p = Params::default();
    let hold = 2 * p.steps / 5;
    let (_, _, at_static) = hold_at_the_static_torques(&p, Torques::Flexible, hold);
    let plain = Case::new(p.clone(), Torques::Flexible);
    let last = [*plain.u1.last().unwrap(), *plain.u2.last().unwrap()];
    let out = plain.with_hold(hold, last).replay();
    assert_eq!(out.stopped_at, None);
    let at_last = out.tip_deviation[p.steps..].iter().fold(0.0f64, |m, v| m.max(*v));
    eprintln!(
        "flexible hold: max tip deviation {at_static:.3e} m at the static torques, {at_last:.3e} m at the last ones"
    );
    assert!(at_static < 1e-3, "{at_static} m");
    assert!(at_last < 1e-2, "{at_last} m");
}

/// Unilateral contact: at the defaults the tip stays pressed in, so the replay is the
/// bilateral one; with the paper's torques the arm leaves the surface, and there the
/// replayed normal force is zero, never a pull.
#[test]
fn unilateral_contact_never_pulls() {
    let unilateral = |formulation| {
        params(|p| {
            p.contact = Contact::Unilateral;
            p.formulation = formulation;
        })
    };
    let pressed = Case::new(unilateral(Formulation::Consistent), Torques::Flexible).replay();
    let bilateral = Case::new(Params::default(), Torques::Flexible).replay();
    assert!(pressed.f_normal.iter().all(|f| *f > 0.0));
    assert!(tip_distance(&pressed, &bilateral) < 1e-12);

    let thrown = Case::new(unilateral(Formulation::Paper), Torques::Flexible).replay();
    assert!(thrown.stopped_at.is_some());
    assert!(thrown.f_normal.iter().all(|f| *f >= 0.0), "a unilateral spring pulled");
    let lost = thrown.f_normal.iter().filter(|f| **f == 0.0).count();
    eprintln!(
        "paper, unilateral: stopped at {:?} s, contact lost at {lost} of {} samples",
        thrown.stopped_at,
        thrown.t.len()
    );
    assert!(lost > 0, "the thrown arm never left the surface");
}

/// The replay's output serialises as docs/model.md §11's `replay` object.
#[test]
fn the_output_serialises_as_the_replay_object() {
    let out = Case::new(params(|p| p.steps = 100), Torques::Flexible).replay();
    let json = serde_json::to_value(&out).unwrap();
    let keys: Vec<&String> = json.as_object().unwrap().keys().collect();
    assert_eq!(keys.len(), 6, "{keys:?}");
    for key in ["t", "theta1", "theta2", "tip_x", "tip_y", "fn"] {
        assert_eq!(json[key].as_array().unwrap().len(), 101, "{key}");
    }
}

/// Inputs that cannot be replayed are refused with a message, never a panic.
#[test]
fn inconsistent_inputs_are_refused() {
    let case = Case::new(params(|p| p.steps = 40), Torques::Flexible);
    let good = case.input();
    let mut bad_u = case.u1.clone();
    bad_u[7] = f64::NAN;
    let reversed: Vec<f64> = case.t.iter().rev().copied().collect();
    let bad_params = params(|p| p.modes = 0);
    let refusals: Vec<(&str, ReplayInput)> = vec![
        (
            "too few samples",
            ReplayInput {
                t: &case.t[..3],
                u1: &case.u1[..3],
                u2: &case.u2[..3],
                plan_tip: &case.tip[..3],
                fn_plan: &case.fn_plan[..3],
                ..good
            },
        ),
        ("short torques", ReplayInput { u1: &case.u1[..10], ..good }),
        ("NaN torque", ReplayInput { u1: &bad_u, ..good }),
        ("times not increasing", ReplayInput { t: &reversed, ..good }),
        ("NaN start", ReplayInput { beam0: [f64::NAN, 0.0, 0.0, 0.0], ..good }),
        ("invalid params", ReplayInput { params: &bad_params, ..good }),
    ];
    for (what, input) in refusals {
        let e: FlexError = replay(&input).unwrap_err();
        assert!(!e.param().is_empty() && !e.to_string().is_empty(), "{what}: {e:?}");
    }
    let e = replay_with(&good, &Settings { tolerance_m: 0.0, ..Settings::default() }).unwrap_err();
    assert_eq!(e.param(), "replay");
}

prop_compose! {
    /// Parameters over the documented ranges' useful part, on short grids.
    fn replay_params()(
        l1 in 0.2f64..1.0, l2 in 0.2f64..1.0, i1 in 0.0f64..0.5, hub1 in 0.0f64..20.0, hub2 in 0.0f64..20.0,
        ei2 in prop_oneof![0.05f64..10.0, 10.0f64..1e5], rho2 in 0.02f64..2.0, m3 in 0.0f64..1.0,
        growth in -0.9f64..3.0, k in 0.0f64..0.1, ks in prop_oneof![0.0f64..50.0, 50.0f64..1e4],
        duration in 0.2f64..10.0, steps in 4usize..120, modes in 1usize..6,
        formulation in prop::sample::select(vec![Formulation::Consistent, Formulation::Paper]),
        contact in prop::sample::select(vec![Contact::Bilateral, Contact::Unilateral]),
        depth in -0.05f64..0.05, u_end in -0.4f64..0.4,
    ) -> Params {
        Params {
            l1, l2, i1, hub1_factor: hub1, hub2_factor: hub2, ei2, rho2, m3_start: m3, m3_growth: growth,
            gyration_radius: k, ks, duration, steps, modes, formulation, contact,
            path: flexarm::model::params::PathParams { u_start: 0.0, u_end, preload_depth: depth },
            ..Params::default()
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// Check 7: random parameters give a replay of finite numbers or a refusal that
    /// names a parameter, never a panic or a NaN.
    #[test]
    fn random_params_replay_or_refuse_never_panic(p in replay_params()) {
        let Ok(r) = simulate(&p) else { return Ok(()) };
        for torques in [Torques::Flexible, Torques::Rigid] {
            let case = Case::of(p.clone(), r.clone(), torques);
            let result = replay(&case.input());
            match result {
                Ok(out) => {
                    let series = [&out.theta1, &out.theta2, &out.tip_x, &out.tip_y, &out.f_normal, &out.rate1, &out.rate2];
                    prop_assert!(series.iter().all(|s| s.len() == out.t.len() && s.iter().all(|v| v.is_finite())));
                    prop_assert!(out.eta.iter().flatten().all(|v| v.is_finite()));
                    prop_assert!(out.tip_error.is_finite() && out.force_error.is_none_or(f64::is_finite));
                    prop_assert!(out.stopped_at.is_some() || out.t.len() == p.steps + 1);
                }
                Err(e) => {
                    eprintln!("refused: {e}");
                    prop_assert!(!e.param().is_empty() && !e.to_string().is_empty());
                }
            }
        }
    }
}
