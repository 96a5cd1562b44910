//! Rigid torques (w = 0, docs/model.md §5) against an Euler-Lagrange computation
//! done here by numerically differentiating the kinetic energy of the rigid arm.

use flexarm::model::params::{Formulation, Params};
use flexarm::simulate;

/// Kinetic energy of the rigid system, built from first principles: link 1 with its
/// hub, link 2 as a distributed mass (Simpson over x), hub 2, the tip point mass and
/// its rotary inertia.
fn kinetic(p: &Params, th: [f64; 2], om: [f64; 2], m3: f64, i3: f64) -> f64 {
    let e1p = [-th[0].sin(), th[0].cos()];
    let e2p = [-th[1].sin(), th[1].cos()];
    let vel = |x: f64| {
        let v = [p.l1 * om[0] * e1p[0] + x * om[1] * e2p[0], p.l1 * om[0] * e1p[1] + x * om[1] * e2p[1]];
        v[0] * v[0] + v[1] * v[1]
    };
    let n = 200;
    let h = p.l2 / n as f64;
    let mut link2 = vel(0.0) + vel(p.l2);
    for i in 1..n {
        link2 += vel(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    link2 *= 0.5 * p.rho2 * h / 3.0;
    let i2 = p.rho2 * p.l2.powi(3) / 3.0;
    0.5 * (p.i1 * (1.0 + p.hub1_factor)) * om[0] * om[0]
        + 0.5 * p.hub2_factor * i2 * om[1] * om[1]
        + link2
        + 0.5 * m3 * vel(p.l2)
        + 0.5 * i3 * om[1] * om[1]
}

fn tip(p: &Params, th: [f64; 2]) -> [f64; 2] {
    [p.l1 * th[0].cos() + p.l2 * th[1].cos(), p.l1 * th[0].sin() + p.l2 * th[1].sin()]
}

#[test]
fn rigid_torques_follow_from_the_lagrangian() {
    for (ks, profile) in [(0.0, "sine"), (10.0, "sine"), (25.0, "gaussian")] {
        let mut p: Params = Params::from_json(&format!(r#"{{"joint_profile": "{profile}"}}"#)).unwrap();
        p.ks = ks;
        p.m3_growth = 0.0; // The model has no thrust term for a growing mass.
        p.steps = 20_000;
        p.modes = 1;
        let r = simulate(&p).unwrap();
        let dt = p.duration / p.steps as f64;
        let (m3, i3) = (p.m3_start, p.m3_start * p.gyration_radius.powi(2));
        let state = |i: usize| ([r.theta1[i], r.theta2[i]], [r.dtheta1[i], r.dtheta2[i]]);
        let momentum = |i: usize, j: usize| {
            let (th, mut om) = state(i);
            let d = 1e-3;
            om[j] += d;
            let up = kinetic(&p, th, om, m3, i3);
            om[j] -= 2.0 * d;
            (up - kinetic(&p, th, om, m3, i3)) / (2.0 * d)
        };
        let peak = r.tau1_rigid.iter().chain(&r.tau2_rigid).fold(0.0f64, |m, v| m.max(v.abs()));
        for i in (1..p.steps).step_by(97) {
            let (th, om) = state(i);
            for j in 0..2 {
                let ddt = (momentum(i + 1, j) - momentum(i - 1, j)) / (2.0 * dt);
                let d = 1e-6;
                let mut hi = th;
                hi[j] += d;
                let mut lo = th;
                lo[j] -= d;
                let dtheta = (kinetic(&p, hi, om, m3, i3) - kinetic(&p, lo, om, m3, i3)) / (2.0 * d);
                // Generalized force of the contact: (dp/dtheta_j) . F.
                let (ph, pl) = (tip(&p, hi), tip(&p, lo));
                let contact = ((ph[0] - pl[0]) * r.fx[i] + (ph[1] - pl[1]) * r.fy[i]) / (2.0 * d);
                let want = ddt - dtheta + contact;
                let got = if j == 0 { r.tau1_rigid[i] } else { r.tau2_rigid[i] };
                assert!(
                    (got - want).abs() < 2e-6 * peak,
                    "ks {ks} {profile}, t = {:.4}, tau{}: {got} vs Euler-Lagrange {want}",
                    r.t[i],
                    j + 1
                );
            }
        }
    }
}

#[test]
fn motor_torques_are_tau2_and_tau1_plus_tau2() {
    let r = simulate(&Params::default()).unwrap();
    for i in 0..r.t.len() {
        assert_eq!(r.motor2[i], r.tau2[i]);
        assert!((r.motor1[i] - (r.tau1[i] + r.tau2[i])).abs() < 1e-15);
    }
}

#[test]
fn paper_formulation_uses_the_printed_contact_torque() {
    // With no tip mass and no beam coupling the torque difference between the two
    // formulations is the contact term alone: J^T F versus J_printed^T (-F).
    let mut p = Params::default();
    p.m3_start = 0.0;
    let consistent = simulate(&p).unwrap();
    p.formulation = Formulation::Paper;
    let paper = simulate(&p).unwrap();
    for i in (0..consistent.t.len()).step_by(50) {
        let (t1, t2) = (consistent.theta1[i], consistent.theta2[i]);
        let (fx, fy) = (consistent.fx[i], consistent.fy[i]);
        let (l1, l2) = (p.l1, p.l2);
        let jt_f = [-l1 * t1.sin() * fx + l1 * t1.cos() * fy, -l2 * t2.sin() * fx + l2 * t2.cos() * fy];
        let printed = [
            (-l1 * t1.sin() - l2 * t2.sin()) * -fx + (l1 * t1.cos() + l2 * t2.cos()) * -fy,
            -l2 * t2.sin() * -fx + l2 * t2.cos() * -fy,
        ];
        let d1 = consistent.tau1_rigid[i] - paper.tau1_rigid[i];
        let d2 = consistent.tau2_rigid[i] - paper.tau2_rigid[i];
        assert!((d1 - (jt_f[0] - printed[0])).abs() < 1e-12, "tau1 at {i}");
        assert!((d2 - (jt_f[1] - printed[1])).abs() < 1e-12, "tau2 at {i}");
    }
}
