//! docs/model.md §10 against independent computations: the hold is a free vibration
//! in closed form, the residual vibration is its amplitude, the motor energy is the
//! integral of the power, mode_change is two separate runs, the ambiguous contact
//! point is where the distance has two local minima, and the tie rule's choice.

use crate::common::simpson_samples;
use flexarm::model::params::{JointProfile, SurfaceProfile};
use flexarm::model::{Warning, WarningKind};
use flexarm::{simulate, Params, Results};

fn kinds(r: &Results) -> Vec<WarningKind> {
    r.diagnostics.warnings.iter().map(|w| w.kind).collect()
}

fn warning(r: &Results, kind: WarningKind) -> Option<&Warning> {
    r.diagnostics.warnings.iter().find(|w| w.kind == kind)
}

#[test]
fn in_the_hold_the_arm_is_still_and_every_mode_vibrates_freely() {
    let p = Params { dwell: 2.0, modes: 4, ..Params::default() };
    let r = simulate(&p).unwrap();
    let stop = p.steps;
    let dt = p.duration / p.steps as f64;
    assert_eq!(r.t.len(), stop + 800 + 1);
    for i in stop + 1..r.t.len() {
        assert_eq!([r.dtheta1[i], r.dtheta2[i], r.ddtheta1[i], r.ddtheta2[i]], [0.0; 4], "t = {}", r.t[i]);
        assert_eq!([r.theta1[i], r.theta2[i], r.alpha[i]], [r.theta1[stop], r.theta2[stop], r.alpha[stop]]);
        assert_eq!([r.tip_x[i], r.tip_y[i], r.fx[i], r.fy[i]], [r.tip_x[stop], r.tip_y[stop], r.fx[stop], r.fy[stop]]);
    }
    // From sample stop + 2 every load is zero, so zeta_k = A cos(omega t') + B sin(omega t')
    // exactly: fix A and B from two samples, then every later sample must follow.
    let s = stop + 2;
    for k in 0..p.modes {
        let omega = r.omega[k];
        let (z0, z1) = (r.zeta[s][k], r.zeta[s + 1][k]);
        let (sin, cos) = (omega * dt).sin_cos();
        let b = (z1 - z0 * cos) / sin;
        let amplitude = z0.hypot(b);
        for i in s..r.t.len() {
            let phase = omega * (i - s) as f64 * dt;
            let want = z0 * phase.cos() + b * phase.sin();
            assert!((r.zeta[i][k] - want).abs() <= 1e-9 * amplitude, "mode {k}, t = {}", r.t[i]);
        }
    }
}

#[test]
fn residual_vibration_of_one_mode_is_its_free_amplitude() {
    let p = Params { dwell: 2.0, modes: 1, ..Params::default() };
    let r = simulate(&p).unwrap();
    let (dt, omega, s) = (p.duration / p.steps as f64, r.omega[0], p.steps + 2);
    // The amplitude sqrt(zeta^2 + (zeta-dot/omega)^2) from two samples of the free motion.
    let (z0, z1) = (r.zeta[s][0], r.zeta[s + 1][0]);
    let (sin, cos) = (omega * dt).sin_cos();
    let amplitude = z0.hypot((z1 - z0 * cos) / sin);
    // v_1 is largest at mid-span: sqrt(2 / (rho2 l2)).
    let peak = (2.0 / (p.rho2 * p.l2)).sqrt() * amplitude;
    let got = r.diagnostics.residual_vibration.unwrap();
    // The samples catch the crest within half a step of phase.
    assert!(got <= peak * (1.0 + 1e-12) && got >= peak * (0.5 * omega * dt).cos(), "{got} vs {peak}");
    assert_eq!(r.diagnostics.residual_vibration_over_l2, Some(got / p.l2));
}

#[test]
fn residual_vibration_grows_as_the_sine_motion_gets_faster_and_needs_a_hold_of_4_samples() {
    let residual = |duration: f64| {
        let p = Params { dwell: 2.0, duration, ..Params::default() };
        simulate(&p).unwrap().diagnostics.residual_vibration.unwrap()
    };
    let values: Vec<f64> = [5.0, 3.0, 2.0, 1.0].into_iter().map(residual).collect();
    assert!(values.windows(2).all(|w| w[1] > w[0]), "{values:?}");
    // N_d = round(dwell steps / T): 3 samples are not enough, 4 are.
    let dt = 5.0 / 2000.0;
    let short = simulate(&Params { dwell: 3.0 * dt, ..Params::default() }).unwrap();
    assert_eq!((short.t.len(), short.diagnostics.residual_vibration), (2004, None));
    let enough = simulate(&Params { dwell: 4.0 * dt, ..Params::default() }).unwrap();
    assert!(enough.diagnostics.residual_vibration.is_some());
    assert_eq!(simulate(&Params::default()).unwrap().diagnostics.residual_vibration, None);
}

#[test]
fn motor_energy_is_the_work_where_the_power_keeps_its_sign_and_never_below_the_net_work() {
    // A deep preload on a stationary surface: each motor's power keeps one sign.
    let mut p = Params { ks: 10.0, ..Params::default() };
    p.path.preload_depth = 0.1;
    p.surface.profile = SurfaceProfile::Stationary;
    let r = simulate(&p).unwrap();
    let dt = p.duration / p.steps as f64;
    let n = r.t.len();
    let p1: Vec<f64> = (0..n).map(|i| r.motor1[i] * r.dtheta1[i]).collect();
    let p2: Vec<f64> = (0..n).map(|i| r.motor2[i] * (r.dtheta2[i] - r.dtheta1[i])).collect();
    assert!(p1.iter().all(|v| *v >= 0.0) || p1.iter().all(|v| *v <= 0.0));
    assert!(p2.iter().all(|v| *v >= 0.0) || p2.iter().all(|v| *v <= 0.0));
    // Then the energy is |work of each motor|, and the power is tau . theta-dot.
    let power: Vec<f64> = (0..n).map(|i| r.tau1[i] * r.dtheta1[i] + r.tau2[i] * r.dtheta2[i]).collect();
    let work = (simpson_samples(&p1, dt).abs() + simpson_samples(&p2, dt).abs(), simpson_samples(&power, dt).abs());
    let energy = r.diagnostics.motor_energy;
    assert!((energy - work.0).abs() < 1e-6 * energy, "{energy} vs {}", work.0);
    if p1[n / 2].signum() == p2[n / 2].signum() {
        assert!((energy - work.1).abs() < 1e-6 * energy, "{energy} vs {}", work.1);
    }
    // Never below the net work, whatever the case.
    for case in [Params::default(), Params { joint_profile: JointProfile::Gaussian, ..Params::default() }, p] {
        let r = simulate(&case).unwrap();
        let dt = case.duration / case.steps as f64;
        for (tau1, tau2, energy) in [
            (&r.tau1, &r.tau2, r.diagnostics.motor_energy),
            (&r.tau1_rigid, &r.tau2_rigid, r.diagnostics.motor_energy_rigid),
        ] {
            let power: Vec<f64> = (0..r.t.len()).map(|i| tau1[i] * r.dtheta1[i] + tau2[i] * r.dtheta2[i]).collect();
            let net = simpson_samples(&power, dt).abs();
            assert!(energy >= net * (1.0 - 1e-6), "{energy} < {net}");
        }
    }
}

/// mode_change from two separate runs (docs/model.md §10.4).
fn two_runs_mode_change(p: &Params) -> f64 {
    let full = simulate(p).unwrap();
    let fewer = simulate(&Params { modes: p.modes - 1, ..p.clone() }).unwrap();
    let stop = p.steps;
    let mut change = 0.0f64;
    for (a, b) in [(&full.tau1, &fewer.tau1), (&full.tau2, &fewer.tau2)] {
        let peak = a[..stop].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let diff = (0..stop).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
        if peak > 0.0 {
            change = change.max(diff / peak);
        }
    }
    change
}

#[test]
fn mode_change_is_the_change_between_two_runs_and_warns_for_the_gaussian_start() {
    let sine = Params::default();
    let mut gauss = Params { joint_profile: JointProfile::Gaussian, ..Params::default() };
    gauss.surface.profile = SurfaceProfile::Stationary;
    for (p, warns) in [(sine, false), (gauss, true), (Params { modes: 6, ..Params::default() }, false)] {
        let r = simulate(&p).unwrap();
        let got = r.diagnostics.mode_change.unwrap();
        let want = two_runs_mode_change(&p);
        assert!((got - want).abs() <= 1e-9 * want, "{got} vs {want}");
        assert_eq!(kinds(&r).contains(&WarningKind::ModesNotConverged), warns, "{:?}", r.diagnostics.warnings);
        assert_eq!(warns, got > 0.01);
        // The hold does not change it.
        let held = simulate(&Params { dwell: 1.0, ..p.clone() }).unwrap();
        assert_eq!(held.diagnostics.mode_change, Some(got));
        if warns {
            let w = warning(&r, WarningKind::ModesNotConverged).unwrap();
            assert_eq!((w.from, w.value), (Some(0.0), Some(got)));
        }
    }
    assert_eq!(simulate(&Params { modes: 1, ..Params::default() }).unwrap().diagnostics.mode_change, None);
}

/// Local minima of |q - (u, a u^2 + b u + c)|^2 over a dense sampling of u, q in the
/// surface frame.
fn sampled_minima(q: (f64, f64), a: f64, b: f64, c: f64) -> usize {
    let d = |u: f64| (q.0 - u).powi(2) + (q.1 - (a * u * u + b * u + c)).powi(2);
    let us: Vec<f64> = (-40_000..=40_000).map(|i| i as f64 * 1e-4).collect();
    us.windows(3).filter(|w| d(w[1]) < d(w[0]) && d(w[1]) <= d(w[2])).count()
}

#[test]
fn the_ambiguity_test_agrees_with_counting_local_minima() {
    use flexarm::model::params::SurfaceParams;
    use flexarm::model::surface::Surface;
    let mut checked = 0;
    for (i, (a, b, c)) in
        [(-2.0, 0.0, 0.0), (1.5, 0.3, 0.05), (-0.7, -0.4, 0.1), (3.0, 1.0, -0.1)].into_iter().enumerate()
    {
        let sp = SurfaceParams { a, b, c, pivot: [0.0, 0.0], ..SurfaceParams::default() };
        let surface = Surface::new(&sp);
        for j in 0..60 {
            // Tips in the surface frame (alpha = 0), on both sides and near the evolute.
            let q = (((j * 7 + i) % 23) as f64 / 11.0 - 1.0, ((j * 13 + 3 * i) % 29) as f64 / 7.0 - 2.0);
            let minima = sampled_minima(q, a, b, c);
            // Skip tips whose two minima are too shallow to be sampled apart.
            if minima == 1 || minima == 2 {
                let tip = nalgebra::Vector2::new(q.0, q.1);
                assert_eq!(surface.two_local_minima(tip, 0.0), minima == 2, "a {a} b {b} c {c} tip {q:?}");
                checked += 1;
            }
        }
    }
    assert!(checked > 200);
}

#[test]
fn an_ambiguous_contact_point_is_warned_with_its_span_and_the_tie_goes_to_the_side_of_u_end() {
    let case = |a: f64, u_end: f64, depth: f64| {
        let mut p = Params::default();
        p.surface.a = a;
        p.path.u_end = u_end;
        p.path.preload_depth = depth;
        p
    };
    assert!(!kinds(&simulate(&Params::default()).unwrap()).contains(&WarningKind::ContactPointAmbiguous));
    for p in [case(-5.0, 0.1, 0.15), case(-2.0, 0.1, 0.3)] {
        let r = simulate(&p).unwrap();
        let w =
            warning(&r, WarningKind::ContactPointAmbiguous).unwrap_or_else(|| panic!("{:?}", r.diagnostics.warnings));
        let (from, to) = (w.from.unwrap(), w.to.unwrap());
        assert_eq!((from, w.value), (0.0, None));
        assert!(to > 0.0 && to < p.duration, "{to}");
        // At t = 0 the tip lies on the parabola's axis (u = 0 for b = 0) beyond its
        // centre of curvature: the two nearest points are u = +-u0 with
        // u0^2 = A / (2 a^2), A = 2 a P2 - 1. The rule takes +u0 (u_end > u_start).
        let alpha = p.surface.alpha_start;
        let (tx, ty) = (alpha.cos(), alpha.sin());
        let rel = (r.tip_x[0] - p.surface.pivot[0], r.tip_y[0] - p.surface.pivot[1]);
        let (p1, p2) = (rel.0 * tx + rel.1 * ty, -rel.0 * ty + rel.1 * tx);
        assert!(p1.abs() < 1e-12, "the tip is on the axis: P1 = {p1}");
        let a = p.surface.a;
        let u0 = ((2.0 * a * p2 - 1.0) / (2.0 * a * a)).sqrt();
        let at = |u: f64| (p.surface.pivot[0] + u * tx - a * u * u * ty, p.surface.pivot[1] + u * ty + a * u * u * tx);
        let (plus, minus) = (at(u0), at(-u0));
        let dist = |s: (f64, f64)| (r.tip_x[0] - s.0).hypot(r.tip_y[0] - s.1);
        assert!((dist(plus) - dist(minus)).abs() < 1e-12, "a tie");
        assert!((r.contact_x[0] - plus.0).abs() < 1e-9 && (r.contact_y[0] - plus.1).abs() < 1e-9);
        // With the path the other way, the tie goes to the other side.
        let mut back = p.clone();
        back.path.u_start = 0.0;
        back.path.u_end = -0.1;
        let rb = simulate(&back).unwrap();
        assert!((rb.contact_x[0] - minus.0).abs() < 1e-9 && (rb.contact_y[0] - minus.1).abs() < 1e-9);
    }
}
