//! Every combination of profiles, planning, elbow, formulation and contact runs, and
//! the geometric invariants of docs/model.md §3 to §4 hold in each.

use flexarm::model::params::{Contact, Elbow, Formulation, JointProfile, Params, Planning, SurfaceProfile};
use flexarm::model::WarningKind;
use flexarm::{simulate, Results};

const JOINT: [JointProfile; 4] =
    [JointProfile::Sine, JointProfile::Polynomial, JointProfile::Gaussian, JointProfile::Septic];
const SURFACE: [SurfaceProfile; 5] = [
    SurfaceProfile::Stationary,
    SurfaceProfile::Sine,
    SurfaceProfile::Polynomial,
    SurfaceProfile::Gaussian,
    SurfaceProfile::Parabolic,
];

fn check_invariants(p: &Params, r: &Results) {
    let label = format!("{:?}", (p.joint_profile, p.surface.profile, p.planning, p.elbow, p.formulation, p.contact));
    for i in 0..r.t.len() {
        let (t1, t2) = (r.theta1[i], r.theta2[i]);
        let tip = (p.l1 * t1.cos() + p.l2 * t2.cos(), p.l1 * t1.sin() + p.l2 * t2.sin());
        assert!((tip.0 - r.tip_x[i]).abs() < 1e-12 && (tip.1 - r.tip_y[i]).abs() < 1e-12, "{label}: tip");
        let up = (t2 - t1).sin() < 0.0;
        assert_eq!(up, p.elbow == Elbow::Up, "{label}: elbow branch at t = {}", r.t[i]);
        assert_eq!(r.in_contact[i], r.gap[i] <= 0.0, "{label}: in_contact");
        // |p - r| is the gap, and the force is the spring along it.
        let sep = (r.tip_x[i] - r.contact_x[i]).hypot(r.tip_y[i] - r.contact_y[i]);
        assert!((sep - r.gap[i].abs()).abs() < 1e-9, "{label}: gap {} vs distance {sep}", r.gap[i]);
        let spring_on = p.contact == Contact::Bilateral || r.gap[i] <= 0.0;
        let want = if spring_on { p.ks * sep } else { 0.0 };
        assert!((r.fx[i].hypot(r.fy[i]) - want).abs() < 1e-9, "{label}: |F|");
        let want_fn = if spring_on { -p.ks * r.gap[i] } else { 0.0 };
        assert!((r.f_normal[i] - want_fn).abs() < 1e-9, "{label}: fn {} vs {want_fn}", r.f_normal[i]);
    }
    let d = p.path.preload_depth;
    match p.planning {
        // The planned tip holds its depth d inside the stationary (task) or moving (track) surface.
        Planning::Task if p.surface.profile == SurfaceProfile::Stationary => {
            assert!(r.gap.iter().all(|g| (g + d).abs() < 1e-9), "{label}: task tip left the offset curve")
        }
        Planning::Track => {
            assert!(r.gap.iter().all(|g| (g + d).abs() < 1e-9), "{label}: track tip left the offset curve")
        }
        _ => assert!((r.gap[0] + d).abs() < 1e-9, "{label}: planned start point"),
    }
    if p.surface.profile == SurfaceProfile::Stationary {
        assert!((r.gap[r.gap.len() - 1] + d).abs() < 1e-9, "{label}: planned end point");
    }
}

#[test]
fn every_combination_runs_and_keeps_the_geometric_invariants() {
    let mut count = 0;
    for joint in JOINT {
        for surface in SURFACE {
            for planning in [Planning::Joint, Planning::Task, Planning::Track] {
                for elbow in [Elbow::Up, Elbow::Down] {
                    for formulation in [Formulation::Consistent, Formulation::Paper] {
                        for contact in [Contact::Bilateral, Contact::Unilateral] {
                            let mut p = Params { steps: 400, ..Params::default() };
                            p.joint_profile = joint;
                            p.surface.profile = surface;
                            p.planning = planning;
                            p.elbow = elbow;
                            p.formulation = formulation;
                            p.contact = contact;
                            let r = simulate(&p).unwrap_or_else(|e| panic!("{p:?}: {e}"));
                            check_invariants(&p, &r);
                            count += 1;
                        }
                    }
                }
            }
        }
    }
    assert_eq!(count, 480);
}

#[test]
fn task_space_rates_are_the_time_derivatives_of_the_angles() {
    for planning in [Planning::Task, Planning::Track] {
        let p = Params { planning, steps: 8000, ..Params::default() };
        let r = simulate(&p).unwrap();
        let dt = p.duration / p.steps as f64;
        for i in (1..p.steps).step_by(173) {
            for (th, rate, acc) in [(&r.theta1, &r.dtheta1, &r.ddtheta1), (&r.theta2, &r.dtheta2, &r.ddtheta2)] {
                let fd_rate = (th[i + 1] - th[i - 1]) / (2.0 * dt);
                let fd_acc = (th[i + 1] - 2.0 * th[i] + th[i - 1]) / (dt * dt);
                assert!((fd_rate - rate[i]).abs() < 1e-6, "{planning:?} rate at {i}: {} vs {fd_rate}", rate[i]);
                assert!((fd_acc - acc[i]).abs() < 1e-4, "{planning:?} accel at {i}: {} vs {fd_acc}", acc[i]);
            }
        }
    }
}

#[test]
fn joint_planning_reaches_the_planned_end_points_at_rest() {
    // q(u) = S0(u) - d n_hat0(u) on the stationary surface (docs/model.md §4), written
    // out: S0 = C + u t + a u^2 n, n_hat = (n - 2 a u t) / sqrt(1 + (2 a u)^2).
    let planned = |p: &Params, u: f64| {
        let s = &p.surface;
        let (t, n) = ((s.alpha_start.cos(), s.alpha_start.sin()), (-s.alpha_start.sin(), s.alpha_start.cos()));
        let slope = 2.0 * s.a * u + s.b;
        let h = s.a * u * u + s.b * u + s.c;
        let r = (1.0 + slope * slope).sqrt();
        let d = p.path.preload_depth;
        (
            s.pivot[0] + u * t.0 + h * n.0 - d * (n.0 - slope * t.0) / r,
            s.pivot[1] + u * t.1 + h * n.1 - d * (n.1 - slope * t.1) / r,
        )
    };
    let mut other = Params { dwell: 1.0, ..Params::default() };
    other.surface.a = -0.8;
    other.surface.b = 0.3;
    other.path.u_start = -0.1;
    other.path.u_end = 0.2;
    for p in [Params::default(), other] {
        let r = simulate(&p).unwrap();
        let last = r.t.len() - 1;
        for (i, u) in [(0, p.path.u_start), (p.steps, p.path.u_end), (last, p.path.u_end)] {
            let q = planned(&p, u);
            assert!((r.tip_x[i] - q.0).abs() < 1e-12 && (r.tip_y[i] - q.1).abs() < 1e-12, "sample {i}: {q:?}");
            for v in [&r.dtheta1, &r.dtheta2] {
                assert!(v[i].abs() < 1e-15, "sample {i} is not at rest");
            }
        }
    }
}

#[test]
fn unilateral_contact_reports_the_lost_intervals() {
    // A negative preload starts the tip 1 cm outside the surface; the surface turning
    // towards the arm closes the gap later.
    let mut p = Params::default();
    p.path.preload_depth = -0.01;
    p.contact = Contact::Unilateral;
    let r = simulate(&p).unwrap();
    let lost = &r.diagnostics.contact_lost_intervals;
    assert!(!lost.is_empty());
    assert_eq!(lost[0][0], 0.0);
    for [a, b] in lost {
        for i in 0..r.t.len() {
            if r.t[i] >= *a && r.t[i] <= *b {
                assert!(r.gap[i] > 0.0 && r.fx[i] == 0.0 && r.fy[i] == 0.0);
            }
        }
        let sentence = format!("contact lost from t = {a:.3} s to t = {b:.3} s");
        let warning = r.diagnostics.warnings.iter().find(|w| w.kind == WarningKind::ContactLost && w.from == Some(*a));
        let warning = warning.unwrap_or_else(|| panic!("no warning for {a}: {:?}", r.diagnostics.warnings));
        assert_eq!((warning.text.as_str(), warning.to, warning.value), (sentence.as_str(), Some(*b), None));
    }
    // Every sample with an open gap lies in an interval.
    let covered = |t: f64| lost.iter().any(|[a, b]| t >= *a && t <= *b);
    assert!(r.t.iter().zip(&r.gap).all(|(&t, &g)| (g > 0.0) == covered(t)));
}

#[test]
fn a_large_deflection_is_flagged_as_beyond_small_deflection_theory() {
    let quiet = simulate(&Params::default()).unwrap();
    assert!(quiet.diagnostics.warnings.is_empty(), "{:?}", quiet.diagnostics.warnings);
    let r = simulate(&Params { ks: 60.0, ..Params::default() }).unwrap();
    let ratio = r.diagnostics.max_abs_w_over_l2;
    assert!(ratio > 0.05, "max |w|/l2 = {ratio}");
    assert!((ratio - r.diagnostics.max_abs_w / 0.75).abs() < 1e-15);
    let grid_max = r.w.as_slice().iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(r.diagnostics.max_abs_w >= grid_max && r.diagnostics.max_abs_w < grid_max * 1.01);
    let warning = r.diagnostics.warnings.iter().find(|w| w.kind == WarningKind::LargeDeflection).unwrap();
    assert!(warning.text.contains("beyond small-deflection theory"));
    assert_eq!((warning.from, warning.to, warning.value), (None, None, Some(ratio)));
}
