//! The stop of a motion followed by a hold (docs/model.md §6.1): the torque sample at
//! the stop is an impulse whose height grows as 1/dt while its area converges; the
//! peaks of the motion without it converge in steps; the septic profile needs none.
//! The figures are the reference implementation's (docs/model.md §4, §6.1), quoted to three
//! or four significant digits, so each bound is half a unit of the last digit quoted.

use flexarm::model::stop::{Stop, StopStep};
use flexarm::{simulate, JointProfile, Params, Results};

/// A run at T = `duration` s with a 1 s hold, `steps` steps, 3 modes.
fn held(joint_profile: JointProfile, duration: f64, steps: usize) -> Results {
    simulate(&Params { joint_profile, duration, steps, dwell: 1.0, ..Params::default() }).unwrap()
}

/// max |a_i - b_i| over i = 0..end-1.
fn peak_diff(a: &[f64], b: &[f64], end: usize) -> f64 {
    a[..end].iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// max |a_i| over i = 0..end-1.
fn peak(a: &[f64], end: usize) -> f64 {
    a[..end].iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Asserts that `got` rounds to `quoted`, whose last digit is `unit`.
fn close(what: &str, got: f64, quoted: f64, unit: f64) {
    assert!((got - quoted).abs() <= 0.5 * unit, "{what}: {got} against the reference's {quoted}");
}

#[test]
fn the_peak_flexible_torque_without_the_stops_sample_converges_in_steps() {
    // T = 0.5 s, hold 1 s, 3 modes: the reference's peak |tau2 - tau2_rigid| at 1000 and 4000 steps.
    let cases = [
        (JointProfile::Sine, 8.736, 8.737),
        (JointProfile::Polynomial, 13.895, 13.898),
        (JointProfile::Gaussian, 27.707, 27.708),
    ];
    for (profile, at_1000, at_4000) in cases {
        let [coarse, fine] = [1000, 4000].map(|steps| {
            let r = held(profile, 0.5, steps);
            let motion = peak_diff(&r.tau2, &r.tau2_rigid, steps);
            let every = peak_diff(&r.tau2, &r.tau2_rigid, r.t.len());
            // With the stop's sample the peak is the spike, tens of times larger.
            assert!(every > 7.0 * motion, "{profile:?} {steps}: {every} with the stop, {motion} without");
            motion
        });
        let change = (fine - coarse).abs() / fine;
        assert!(change < 2e-3, "{profile:?}: {coarse} at 1000 steps, {fine} at 4000: change {change}");
        close(&format!("{profile:?} at 1000 steps"), coarse, at_1000, 1e-3);
        close(&format!("{profile:?} at 4000 steps"), fine, at_4000, 1e-3);
    }
}

#[test]
fn the_stops_area_converges_while_its_height_grows_as_one_over_dt() {
    // Sine, T = 0.5 s, hold 1 s: dt (tau2(T) - (tau2(T - dt) + tau2(T + dt)) / 2), N m s, and the height.
    let reference = [(1000, -0.0996, 202.0), (2000, -0.1005, 403.0), (4000, -0.1007, 806.0)];
    for (steps, area, height) in reference {
        let r = held(JointProfile::Sine, 0.5, steps);
        let n = steps;
        let dt = 0.5 / steps as f64;
        let by_hand = dt * (r.tau2[n] - 0.5 * (r.tau2[n - 1] + r.tau2[n + 1]));
        let stop = Stop::of(&r).unwrap();
        assert_eq!((stop.index, stop.step), (n, Some(StopStep::Jerk)));
        assert_eq!(stop.impulse(&r.tau2), Some(by_hand));
        close(&format!("area at {steps} steps"), by_hand, area, 1e-4);
        close(&format!("height at {steps} steps"), r.tau2[n].abs(), height, 1.0);
    }
}

#[test]
fn the_septic_profile_stops_without_an_impulse() {
    // Hold 1 s: the stop's tau2 sample at T = 1 s with 2000 and 4000 steps.
    for (steps, septic, sine) in [(2000, 0.49, 24.2), (4000, 0.49, 49.4)] {
        let r = held(JointProfile::Septic, 1.0, steps);
        close(&format!("septic stop's sample at {steps} steps"), r.tau2[steps].abs(), septic, 0.01);
        let s = held(JointProfile::Sine, 1.0, steps);
        close(&format!("sine stop's sample at {steps} steps"), s.tau2[steps].abs(), sine, 0.1);
        assert_eq!(StopStep::of(&r.params), None);
        assert_eq!(Stop::of(&r).unwrap().impulse(&r.tau2), None);
    }
    // Residual vibration, mm, at T = 1 s and 5 s, and the peak |tau2| before the stop at T = 1 s.
    for (profile, at_1, at_5, tau2) in
        [(JointProfile::Septic, 0.0697, 0.00105, 1.76), (JointProfile::Sine, 0.470, 0.00438, 1.11)]
    {
        let one = held(profile, 1.0, 2000);
        let five = held(profile, 5.0, 2000);
        let mm = |r: &Results| 1e3 * r.diagnostics.residual_vibration.unwrap();
        close(
            &format!("{profile:?} residual vibration at T = 1 s"),
            mm(&one),
            at_1,
            if at_1 < 0.1 { 1e-4 } else { 1e-3 },
        );
        close(&format!("{profile:?} residual vibration at T = 5 s"), mm(&five), at_5, 1e-5);
        close(&format!("{profile:?} peak |tau2| at T = 1 s"), peak(&one.tau2, 2000), tau2, 0.01);
    }
}
