//! The flexible terms of eq. 1 (docs/model.md §6) against a direct evaluation of
//! int rho2 r-ddot . dr/dtheta_i over the deflected link, by Simpson's rule.

use crate::common::simpson;
use flexarm::model::beam::{mode_shape, shift_h, shift_h_slope, shift_q, shift_q_slope, Beam};
use flexarm::model::flexible::{flexible_torque, BeamState, DeflectionIntegrals};
use flexarm::model::kinematics::{Frames, JointState};
use flexarm::model::params::{Formulation, Params};
use flexarm::model::rigid::{Payload, RigidArm};
use nalgebra::{DVector, Vector2};
use proptest::prelude::*;

/// w, or w-dot, or w-ddot at x from beam coordinates (v_1..v_n, h, q).
fn field(c: &DVector<f64>, x: f64, p: &Params) -> f64 {
    let n = c.len() - 2;
    (1..=n).map(|k| mode_shape(k, x, p.l2, p.rho2) * c[k - 1]).sum::<f64>()
        + shift_h(x, p.l2) * c[n]
        + shift_q(x, p.l2) * c[n + 1]
}

/// Slope of the field at x.
fn slope(c: &DVector<f64>, x: f64, p: &Params) -> f64 {
    let n = c.len() - 2;
    let amp = (2.0 / (p.rho2 * p.l2)).sqrt();
    (1..=n)
        .map(|k| {
            let beta = k as f64 * std::f64::consts::PI / p.l2;
            amp * beta * (beta * x).cos() * c[k - 1]
        })
        .sum::<f64>()
        + shift_h_slope(x, p.l2) * c[n]
        + shift_q_slope(x, p.l2) * c[n + 1]
}

fn coords(values: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(values)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn flexible_torques_equal_the_virtual_work_of_the_deflected_link(
        th in prop::array::uniform2(-3.0f64..3.0),
        om in prop::array::uniform2(-2.0f64..2.0),
        al in prop::array::uniform2(-5.0f64..5.0),
        c in prop::collection::vec(-0.05f64..0.05, 5),
        cd in prop::collection::vec(-0.5f64..0.5, 5),
        cdd in prop::collection::vec(-5.0f64..5.0, 5),
        force in prop::array::uniform2(-2.0f64..2.0),
    ) {
        let p = Params { modes: 3, ..Params::default() };
        let beam = Beam::new(p.l2, p.rho2, p.ei2, 3);
        let s = JointState { theta: Vector2::from(th), rate: Vector2::from(om), accel: Vector2::from(al) };
        let bs = BeamState { coord: coords(&c), rate: coords(&cd), accel: coords(&cdd) };
        let load = Payload { mass: 0.2, inertia: 0.2 * 0.05 * 0.05 };
        let rigid = RigidArm::new(&p);
        let jt_f = rigid.arm.jacobian(s.theta).transpose() * Vector2::from(force);
        let got = flexible_torque(&rigid, &Frames::new(s.theta), &s, load, jt_f, &DeflectionIntegrals::of(&beam, &bs));

        // Direct: r = l1 e1 + x e2 + w e2_perp.
        let (e1, e1p) = (Vector2::new(th[0].cos(), th[0].sin()), Vector2::new(-th[0].sin(), th[0].cos()));
        let (e2, e2p) = (Vector2::new(th[1].cos(), th[1].sin()), Vector2::new(-th[1].sin(), th[1].cos()));
        let accel_at = |x: f64| {
            let (w, wd, wdd) = (field(&bs.coord, x, &p), field(&bs.rate, x, &p), field(&bs.accel, x, &p));
            p.l1 * (al[0] * e1p - om[0] * om[0] * e1) + x * (al[1] * e2p - om[1] * om[1] * e2) + wdd * e2p
                - 2.0 * wd * om[1] * e2
                - w * (al[1] * e2 + om[1] * om[1] * e2p)
        };
        let q1 = simpson_2000(|x| p.rho2 * accel_at(x).dot(&(p.l1 * e1p)), p.l2);
        let q2 = simpson_2000(|x| p.rho2 * accel_at(x).dot(&(x * e2p - field(&bs.coord, x, &p) * e2)), p.l2);
        // Rigid bodies: link 1 with hub 1; hub 2 turning with theta2 + w'(0); the tip mass
        // at p = l1 e1 + l2 e2 (w(l2) = 0) turning with theta2 + w'(l2).
        let tip_acc = p.l1 * (al[0] * e1p - om[0] * om[0] * e1) + p.l2 * (al[1] * e2p - om[1] * om[1] * e2);
        let hub2 = p.hub2_inertia() * (al[1] + slope(&bs.accel, 0.0, &p));
        let tip_turn = load.inertia * (al[1] + slope(&bs.accel, p.l2, &p));
        let want = Vector2::new(
            q1 + p.i1 * (1.0 + p.hub1_factor) * al[0] + load.mass * tip_acc.dot(&(p.l1 * e1p)),
            q2 + hub2 + tip_turn + load.mass * tip_acc.dot(&(p.l2 * e2p)),
        ) + jt_f;
        let scale = 1.0 + want.norm();
        prop_assert!((got - want).norm() < 1e-9 * scale, "got {got:?}, want {want:?}");
    }
}

#[test]
fn deflection_integrals_match_direct_quadrature() {
    let p = Params { modes: 5, ..Params::default() };
    let beam = Beam::new(p.l2, p.rho2, p.ei2, 5);
    let bs = BeamState {
        coord: coords(&[0.01, -0.004, 0.002, 0.001, -0.0005, 0.03, -0.02]),
        rate: coords(&[0.1, 0.05, -0.02, 0.01, 0.003, -0.2, 0.1]),
        accel: coords(&[1.0, -0.5, 0.3, -0.1, 0.05, 2.0, -1.5]),
    };
    let d = DeflectionIntegrals::of(&beam, &bs);
    let w = |x: f64| field(&bs.coord, x, &p);
    let wd = |x: f64| field(&bs.rate, x, &p);
    let wdd = |x: f64| field(&bs.accel, x, &p);
    let r = p.rho2;
    let pairs = [
        (d.w, simpson_2000(|x| r * w(x), p.l2)),
        (d.w_rate, simpson_2000(|x| r * wd(x), p.l2)),
        (d.w_accel, simpson_2000(|x| r * wdd(x), p.l2)),
        (d.x_w_accel, simpson_2000(|x| r * x * wdd(x), p.l2)),
        (d.w_w, simpson_2000(|x| r * w(x) * w(x), p.l2)),
        (d.w_w_rate, simpson_2000(|x| r * w(x) * wd(x), p.l2)),
        (d.root_slope_accel, slope(&bs.accel, 0.0, &p)),
        (d.tip_slope_accel, slope(&bs.accel, p.l2, &p)),
    ];
    for (i, (got, want)) in pairs.iter().enumerate() {
        assert!((got - want).abs() < 1e-10 * (1.0 + want.abs()), "integral {i}: {got} vs {want}");
    }
}

#[test]
fn paper_formulation_keeps_the_printed_coriolis_sign_and_drops_the_slope_inertias() {
    let mut p = Params::default();
    let beam = Beam::new(p.l2, p.rho2, p.ei2, 3);
    let s = JointState { theta: Vector2::new(1.0, -0.3), rate: Vector2::new(0.4, -0.7), accel: Vector2::new(0.9, 1.3) };
    let bs = BeamState {
        coord: coords(&[0.01, -0.002, 0.001, 0.02, -0.01]),
        rate: coords(&[0.1, 0.02, -0.01, 0.2, 0.1]),
        accel: coords(&[1.0, -0.3, 0.2, 1.0, -0.5]),
    };
    let d = DeflectionIntegrals::of(&beam, &bs);
    let load = Payload { mass: 0.2, inertia: 5e-4 };
    let consistent = flexible_torque(&RigidArm::new(&p), &Frames::new(s.theta), &s, load, Vector2::zeros(), &d);
    p.formulation = Formulation::Paper;
    let paper = flexible_torque(&RigidArm::new(&p), &Frames::new(s.theta), &s, load, Vector2::zeros(), &d);
    let want = 4.0 * s.rate[1] * d.w_w_rate
        + load.inertia * (s.accel[1] + d.tip_slope_accel)
        + p.hub2_inertia() * d.root_slope_accel;
    assert!((consistent[0] - paper[0]).abs() < 1e-15);
    assert!(((consistent[1] - paper[1]) - want).abs() < 1e-12);
}

/// Simpson's rule over [0, l] with 2000 intervals.
fn simpson_2000(f: impl Fn(f64) -> f64, l: f64) -> f64 {
    simpson(f, l, 2000)
}
