//! The paper's claims as docs/model.md §9 states them, on the default parameters.

use crate::common::peak;
use flexarm::model::params::{Formulation, JointProfile, Params, SurfaceProfile};
use flexarm::{simulate, Results};

const ROTATING: [SurfaceProfile; 4] =
    [SurfaceProfile::Sine, SurfaceProfile::Polynomial, SurfaceProfile::Gaussian, SurfaceProfile::Parabolic];

fn run(joint: JointProfile, surface: SurfaceProfile, formulation: Formulation) -> Results {
    let mut p = Params::default();
    p.joint_profile = joint;
    p.surface.profile = surface;
    p.formulation = formulation;
    simulate(&p).unwrap()
}

fn magnitudes(x: &[f64], y: &[f64]) -> Vec<f64> {
    x.iter().zip(y).map(|(a, b)| a.hypot(*b)).collect()
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

/// Claim 1: on a stationary surface the peak joint torques rank Gaussian > sine >
/// polynomial in both formulations; the contact force peak is the same for all three
/// and the wrist force differs from it by 2-3 %.
#[test]
fn stationary_surface_ranks_gaussian_then_sine_then_polynomial() {
    for formulation in [Formulation::Consistent, Formulation::Paper] {
        let [g, s, p] = [JointProfile::Gaussian, JointProfile::Sine, JointProfile::Polynomial]
            .map(|j| run(j, SurfaceProfile::Stationary, formulation));
        for (name, pick) in
            [("tau1", (|r: &Results| peak(&r.tau1)) as fn(&Results) -> f64), ("tau2", |r| peak(&r.tau2))]
        {
            let (pg, ps, pp) = (pick(&g), pick(&s), pick(&p));
            assert!(pg > ps && ps > pp, "{formulation:?} {name}: gaussian {pg}, sine {ps}, polynomial {pp}");
        }
        let force = |r: &Results| peak(&magnitudes(&r.fx, &r.fy));
        let (fg, fs, fp) = (force(&g), force(&s), force(&p));
        assert!((fg - fs).abs() < 1e-6 * fs && (fp - fs).abs() < 1e-6 * fs, "force peaks {fg} {fs} {fp}");
        for r in [&g, &s, &p] {
            let wrist = peak(&magnitudes(&r.wrist_fx, &r.wrist_fy));
            let rel = (force(r) - wrist).abs() / force(r);
            assert!((0.01..=0.035).contains(&rel), "wrist force differs by {:.2} %", 100.0 * rel);
        }
    }
}

/// Claim 2: on a rotating surface the contact force rises during the motion and ends
/// about 7 times above its stationary peak.
#[test]
fn rotating_surface_drives_the_contact_force_up_about_sevenfold() {
    for joint in [JointProfile::Sine, JointProfile::Polynomial, JointProfile::Gaussian] {
        let still = run(joint, SurfaceProfile::Stationary, Formulation::Consistent);
        let still_peak = peak(&magnitudes(&still.fx, &still.fy));
        for surface in ROTATING {
            let r = run(joint, surface, Formulation::Consistent);
            let f = magnitudes(&r.fx, &r.fy);
            let ratio = f[f.len() - 1] / still_peak;
            assert!((6.0..8.0).contains(&ratio), "{joint:?}/{surface:?}: final force {ratio:.2}x the stationary peak");
            assert!(f[f.len() - 1] > 5.0 * f[0], "{surface:?}: the force did not rise");
        }
    }
}

/// Claim 3: the four rotating profiles give joint torques of the same trend (tau1
/// correlates above 0.99) with peaks a few percent apart, and differ in when the
/// force rises.
#[test]
fn rotating_profiles_share_the_torque_trend_but_not_the_force_timing() {
    for joint in [JointProfile::Sine, JointProfile::Polynomial, JointProfile::Gaussian] {
        let runs: Vec<Results> = ROTATING.iter().map(|&s| run(joint, s, Formulation::Consistent)).collect();
        let peaks: Vec<f64> = runs.iter().map(|r| peak(&r.tau1)).collect();
        let (lo, hi) = peaks.iter().fold((f64::MAX, 0.0f64), |(lo, hi), &p| (lo.min(p), hi.max(p)));
        assert!(hi / lo - 1.0 < 0.05, "{joint:?}: tau1 peaks {peaks:?}");
        for a in 0..runs.len() {
            for b in a + 1..runs.len() {
                let c = correlation(&runs[a].tau1, &runs[b].tau1);
                assert!(c > 0.99, "{joint:?}: tau1 of {:?} and {:?} correlate {c}", ROTATING[a], ROTATING[b]);
            }
        }
        // When the force reaches half of its rise: sine (fast start) first, parabolic (slow start) last.
        let half_time = |r: &Results| {
            let f = magnitudes(&r.fx, &r.fy);
            let target = 0.5 * (f[0] + f[f.len() - 1]);
            r.t[f.iter().position(|&v| v >= target).unwrap()]
        };
        let times: Vec<f64> = runs.iter().map(half_time).collect();
        assert!(
            times[0] < times[1] && times[0] < times[3] && times[1] < times[3],
            "{joint:?}: half-rise times {times:?}"
        );
        assert!(times[3] - times[0] > 0.5, "{joint:?}: half-rise times {times:?}");
    }
}
