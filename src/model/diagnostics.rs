//! Whole-run figures and the validity checks (docs/model.md §8 and §10.2 to §10.4):
//! lost contact, large deflection, actuator energy, mode convergence and an
//! ambiguous contact point, each a [`Warning`] with its kind and time span.

use crate::model::params::Params;
use crate::model::results::{Diagnostics, Series, Warning, WarningKind};

/// Above this max|w|/l2 the results leave small-deflection theory (docs/model.md §10.4).
pub const SMALL_DEFLECTION_LIMIT: f64 = 0.05;

/// Above this `mode_change` the modes have not converged (docs/model.md §10.4).
pub const MODE_CHANGE_LIMIT: f64 = 0.01;

/// The shortest hold, in time steps, with a residual vibration (docs/model.md §10.2:
/// the last sample's one-sided stencil must lie in the hold too).
pub const MIN_HOLD_STEPS: usize = 4;

/// What the pass measured, for the diagnostics.
pub(crate) struct Measured<'a> {
    /// The per-sample series.
    pub(crate) series: &'a Series,
    /// Per sample: whether the surface has two locally nearest points to the tip.
    pub(crate) ambiguous: &'a [bool],
    /// Largest |w| over all samples, m.
    pub(crate) max_abs_w: f64,
    /// Largest chord shortening 1/2 int w'^2 over all samples, m (§10.7).
    pub(crate) foreshortening: f64,
    /// Largest |modal part of w| in the hold, m, if the hold is long enough.
    pub(crate) residual_vibration: Option<f64>,
    /// The torques with one mode fewer over the motion before the stop, if n >= 2.
    pub(crate) fewer_modes: Option<[&'a [f64]; 2]>,
    /// The index of the stop, t = T.
    pub(crate) stop: usize,
    /// Time step, s.
    pub(crate) dt: f64,
}

/// [first, last] times of each run of consecutive samples where `flag` holds.
pub fn runs_of(t: &[f64], flag: impl Fn(usize) -> bool) -> Vec<[f64; 2]> {
    let mut runs: Vec<[f64; 2]> = Vec::new();
    let mut open = false;
    for (i, &ti) in t.iter().enumerate() {
        let on = flag(i);
        if on {
            match runs.last_mut() {
                Some(last) if open => last[1] = ti,
                _ => runs.push([ti, ti]),
            }
        }
        open = on;
    }
    runs
}

/// The actuator energy of docs/model.md §10.3: the trapezoid rule over the samples of
/// |u1 theta1-dot| + |u2 (theta2-dot - theta1-dot)|, with u1 = tau1 + tau2, u2 = tau2, J.
pub fn motor_energy(tau1: &[f64], tau2: &[f64], rate1: &[f64], rate2: &[f64], dt: f64) -> f64 {
    let power = tau1.iter().zip(tau2).zip(rate1.iter().zip(rate2)).map(|((t1, t2), (r1, r2))| {
        let (u1, u2) = (t1 + t2, *t2);
        (u1 * r1).abs() + (u2 * (r2 - r1)).abs()
    });
    let mut energy = 0.0;
    let mut last: Option<f64> = None;
    for p in power {
        if let Some(prev) = last {
            energy += 0.5 * (prev + p) * dt;
        }
        last = Some(p);
    }
    energy
}

/// A figure for a sentence, to three significant digits (18.7, 4.66, 0.0123), with
/// an exponent outside 0.001 to 999999.
pub(crate) fn three_digits(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let exponent = libm::floor(libm::log10(x.abs()));
    if !(-3.0..6.0).contains(&exponent) {
        return format!("{x:.2e}");
    }
    let decimals = (2.0 - exponent).max(0.0) as usize;
    format!("{x:.decimals$}")
}

/// mode_change of docs/model.md §10.4: max over the joints of
/// max |tau_j(n) - tau_j(n-1)| / max |tau_j(n)|, both over i = 0..stop-1; a joint
/// whose torque is 0 throughout is left out (0 if both are).
pub fn mode_change(full: [&[f64]; 2], fewer: [&[f64]; 2], stop: usize) -> f64 {
    let mut change = 0.0f64;
    for j in 0..2 {
        let (a, b) = (&full[j][..stop], &fewer[j][..stop]);
        let peak = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if peak > 0.0 {
            let diff = a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            change = change.max(diff / peak);
        }
    }
    change
}

/// The diagnostics and warnings of one run.
pub(crate) fn diagnose(p: &Params, m: &Measured) -> Diagnostics {
    let s = m.series;
    let lost = runs_of(&s.t, |i| s.gap[i] > 0.0);
    let ratio = m.max_abs_w / p.l2;
    let mode_change = m.fewer_modes.map(|fewer| mode_change([&s.tau1, &s.tau2], fewer, m.stop));
    let mut warnings = Vec::new();
    if ratio > SMALL_DEFLECTION_LIMIT {
        warnings.push(Warning {
            kind: WarningKind::LargeDeflection,
            text: format!(
                "max |w|/l2 = {:.1} % exceeds 5 %: the beam bends beyond small-deflection theory, so the results are only qualitative; an inextensible beam's chord would shorten by {} mm, which the model leaves out",
                100.0 * ratio,
                three_digits(1e3 * m.foreshortening)
            ),
            from: None,
            to: None,
            value: Some(ratio),
        });
    }
    for [a, b] in &lost {
        warnings.push(Warning {
            kind: WarningKind::ContactLost,
            text: format!("contact lost from t = {a:.3} s to t = {b:.3} s"),
            from: Some(*a),
            to: Some(*b),
            value: None,
        });
    }
    if let Some(change) = mode_change.filter(|c| *c > MODE_CHANGE_LIMIT) {
        warnings.push(Warning {
            kind: WarningKind::ModesNotConverged,
            text: format!(
                "the joint torques change by {:.1} % of their peak when the highest of the {} modes is dropped: the modes have not converged (a step in the acceleration excites every mode), so the torques' fine detail is not reliable",
                100.0 * change,
                p.modes
            ),
            from: Some(0.0),
            to: Some(s.t[m.stop.saturating_sub(1)]),
            value: Some(change),
        });
    }
    for [a, b] in runs_of(&s.t, |i| m.ambiguous[i]) {
        warnings.push(Warning {
            kind: WarningKind::ContactPointAmbiguous,
            text: format!(
                "from t = {a:.3} s to t = {b:.3} s the tip is beyond the surface's evolute, where two surface points are locally nearest: the contact point can jump there, and the spring contact stops describing a wall"
            ),
            from: Some(a),
            to: Some(b),
            value: None,
        });
    }
    let dt = m.dt;
    Diagnostics {
        max_abs_w: m.max_abs_w,
        max_abs_w_over_l2: ratio,
        foreshortening: m.foreshortening,
        foreshortening_over_l2: m.foreshortening / p.l2,
        contact_lost_intervals: lost,
        peak_penetration: s.gap.iter().fold(0.0f64, |d, g| d.max(-g)),
        residual_vibration: m.residual_vibration,
        residual_vibration_over_l2: m.residual_vibration.map(|r| r / p.l2),
        motor_energy: motor_energy(&s.tau1, &s.tau2, &s.dtheta1, &s.dtheta2, dt),
        motor_energy_rigid: motor_energy(&s.tau1_rigid, &s.tau2_rigid, &s.dtheta1, &s.dtheta2, dt),
        mode_change,
        replay: None,
        warnings,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_span_consecutive_flagged_samples() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        let flags = [false, true, true, false, true, false];
        assert_eq!(runs_of(&t, |i| flags[i]), vec![[1.0, 2.0], [4.0, 4.0]]);
        assert!(runs_of(&t, |_| false).is_empty());
    }

    #[test]
    fn three_digits_keeps_three_significant_digits() {
        let cases = [(18.71, "18.7"), (4.6649, "4.66"), (1.118, "1.12"), (0.012345, "0.0123"), (123.4, "123")];
        for (x, want) in cases {
            assert_eq!(three_digits(x), want);
        }
        assert_eq!(three_digits(1.5e-5), "1.50e-5");
        assert_eq!(three_digits(0.0), "0");
    }

    #[test]
    fn energy_of_a_constant_power_is_power_times_time() {
        // u1 = 3, u2 = 1; theta1-dot = 2, theta2-dot = 5: |3 * 2| + |1 * 3| = 9 W over 4 s.
        let n = 5;
        let e = motor_energy(&vec![2.0; n], &vec![1.0; n], &vec![2.0; n], &vec![5.0; n], 1.0);
        assert_eq!(e, 36.0);
    }

    #[test]
    fn mode_change_leaves_out_a_joint_without_torque() {
        let zero = [0.0; 4];
        assert_eq!(mode_change([&zero, &zero], [&[1.0; 4], &zero], 4), 0.0);
        let a = [1.0, -2.0, 0.5, 9.0];
        let b = [1.0, -1.9, 0.5, 0.0];
        // The last sample is the stop and is not counted.
        assert!((mode_change([&a, &zero], [&b, &zero], 3) - 0.05).abs() < 1e-15);
    }
}
