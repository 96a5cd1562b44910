//! Motion profiles (docs/model.md §4): end values, rest-to-rest, the analytic
//! derivatives against finite differences, the closed forms, and the septic profile's
//! zero jerk at both ends against the other three's.

use flexarm::model::params::{JointProfile, SurfaceProfile};
use flexarm::model::profiles::{joint_shape, surface_shape, Shape};

const JOINT: [JointProfile; 4] =
    [JointProfile::Sine, JointProfile::Polynomial, JointProfile::Gaussian, JointProfile::Septic];
const ROTATING: [SurfaceProfile; 4] =
    [SurfaceProfile::Sine, SurfaceProfile::Polynomial, SurfaceProfile::Gaussian, SurfaceProfile::Parabolic];

fn check_derivatives(name: &str, f: impl Fn(f64) -> Shape) {
    let h = 1e-5;
    for i in 1..100 {
        let s = i as f64 / 100.0;
        let rate = (f(s + h).value - f(s - h).value) / (2.0 * h);
        let accel = (f(s + h).rate - f(s - h).rate) / (2.0 * h);
        assert!((rate - f(s).rate).abs() < 1e-6 * (1.0 + rate.abs()), "{name}: P'({s}) {} vs {rate}", f(s).rate);
        assert!((accel - f(s).accel).abs() < 1e-5 * (1.0 + accel.abs()), "{name}: P''({s}) {} vs {accel}", f(s).accel);
    }
}

#[test]
fn joint_profiles_go_from_rest_at_0_to_rest_at_1() {
    for profile in JOINT {
        for width in [0.1, 1.0 / 6.0, 0.3] {
            let p = |s: f64| joint_shape(profile, s, width);
            assert!(p(0.0).value.abs() < 1e-14, "{profile:?} P(0) = {}", p(0.0).value);
            assert!((p(1.0).value - 1.0).abs() < 1e-14, "{profile:?} P(1) = {}", p(1.0).value);
            assert!(p(0.0).rate.abs() < 1e-14 && p(1.0).rate.abs() < 1e-14, "{profile:?} not rest-to-rest");
            // Monotone motion: the velocity never reverses.
            assert!((0..=200).all(|i| p(i as f64 / 200.0).rate >= -1e-14));
        }
    }
}

#[test]
fn surface_profiles_share_start_and_end_values() {
    for profile in ROTATING {
        let q = |s: f64| surface_shape(profile, s, 1.0 / 6.0);
        assert!(q(0.0).value.abs() < 1e-14, "{profile:?} Q(0)");
        assert!((q(1.0).value - 1.0).abs() < 1e-14, "{profile:?} Q(1)");
    }
    for i in 0..=10 {
        let s = surface_shape(SurfaceProfile::Stationary, i as f64 / 10.0, 1.0 / 6.0);
        assert_eq!((s.value, s.rate, s.accel), (0.0, 0.0, 0.0));
    }
}

#[test]
fn analytic_derivatives_match_finite_differences() {
    for profile in JOINT {
        check_derivatives(&format!("{profile:?}"), |s| joint_shape(profile, s, 1.0 / 6.0));
    }
    for profile in ROTATING {
        check_derivatives(&format!("surface {profile:?}"), |s| surface_shape(profile, s, 1.0 / 6.0));
    }
}

#[test]
fn profiles_have_their_closed_forms() {
    use std::f64::consts::PI;
    for i in 0..=20 {
        let s = i as f64 / 20.0;
        let sine = joint_shape(JointProfile::Sine, s, 0.2).value;
        assert!((sine - (s - (2.0 * PI * s).sin() / (2.0 * PI))).abs() < 1e-15);
        let poly = joint_shape(JointProfile::Polynomial, s, 0.2).value;
        assert!((poly - (10.0 * s.powi(3) - 15.0 * s.powi(4) + 6.0 * s.powi(5))).abs() < 1e-14);
        assert!((surface_shape(SurfaceProfile::Sine, s, 0.2).value - (PI * s / 2.0).sin()).abs() < 1e-15);
        assert!((surface_shape(SurfaceProfile::Parabolic, s, 0.2).value - s * s).abs() < 1e-15);
    }
    // The Gaussian velocity is a shifted bell: P' proportional to exp(-(s-1/2)^2/(2 w^2)) - exp(-1/(8 w^2)).
    let w: f64 = 1.0 / 6.0;
    let bell = |s: f64| (-(s - 0.5f64).powi(2) / (2.0 * w * w)).exp() - (-1.0 / (8.0 * w * w)).exp();
    let ratio = joint_shape(JointProfile::Gaussian, 0.3, w).rate / bell(0.3);
    for i in 1..20 {
        let s = i as f64 / 20.0;
        assert!((joint_shape(JointProfile::Gaussian, s, w).rate - ratio * bell(s)).abs() < 1e-12);
    }
}

#[test]
fn the_septic_profile_has_its_closed_forms_and_rests_with_zero_jerk_at_both_ends() {
    let p = |s: f64| joint_shape(JointProfile::Septic, s, 0.2);
    for i in 0..=40 {
        let s = i as f64 / 40.0;
        let value = 35.0 * s.powi(4) - 84.0 * s.powi(5) + 70.0 * s.powi(6) - 20.0 * s.powi(7);
        let rate = 140.0 * s.powi(3) * (1.0 - s).powi(3);
        let accel = 420.0 * s * s * (1.0 - s).powi(2) * (1.0 - 2.0 * s);
        // The expanded sum's terms reach 84 and cancel to 1: rounding of about 209 ulps.
        assert!((p(s).value - value).abs() < 1e-13, "P({s}) = {} against {value}", p(s).value);
        assert!((p(s).rate - rate).abs() < 1e-13, "P'({s}) = {} against {rate}", p(s).rate);
        assert!((p(s).accel - accel).abs() < 1e-12, "P''({s}) = {} against {accel}", p(s).accel);
    }
    assert_eq!((p(0.0).value, p(1.0).value), (0.0, 1.0));
    for end in [0.0, 1.0] {
        assert_eq!((p(end).rate, p(end).accel), (0.0, 0.0), "P', P'' at {end}");
    }
    // The jerk at each end by a one-sided difference of the acceleration: zero for the
    // septic profile (whose acceleration grows as 420 h^2 there), 4 pi^2 for the sine,
    // 60 for the quintic.
    let h = 1e-6;
    let jerk_at_ends = |profile: JointProfile| {
        let a = |s: f64| joint_shape(profile, s, 1.0 / 6.0).accel;
        [(a(h) - a(0.0)) / h, (a(1.0) - a(1.0 - h)) / h]
    };
    for jerk in jerk_at_ends(JointProfile::Septic) {
        assert!(jerk.abs() < 1e-3, "septic jerk {jerk}");
    }
    for (profile, want) in [(JointProfile::Sine, 4.0 * std::f64::consts::PI.powi(2)), (JointProfile::Polynomial, 60.0)]
    {
        for jerk in jerk_at_ends(profile) {
            assert!((jerk - want).abs() < 1e-3 * want, "{profile:?} jerk {jerk} against {want}");
        }
    }
}
