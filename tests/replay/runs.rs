//! Replays of real runs (docs/model.md §11): energy conservation without torques or
//! contact, the rigid limit, the integrator's own error, the figures of section 11 at
//! the defaults, the hold, unilateral contact, refused inputs and random parameters.

use flexarm::model::params::{Contact, Formulation, Params};
use flexarm::model::replay::forces;
use flexarm::model::replay::{replay, replay_with, ReplayInput, ReplayOutput, Settings};
use flexarm::model::rigid::Payload;
use flexarm::{simulate, FlexError, Results};
use proptest::prelude::*;

use super::lagrangian::{kinetic, potential};
use crate::common::params_with;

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
    let p = params_with(|p| {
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
    let p = params_with(|p| p.formulation = Formulation::Paper);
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
    let stiff = Case::new(params_with(|p| p.ei2 *= 1e4), Torques::Rigid).replay().tip_error;
    eprintln!("rigid torques: tip error {nominal:.4e} m at EI, {stiff:.4e} m at 1e4 EI");
    assert!(stiff < 1e-3 * nominal, "{stiff} m against {nominal} m");
}

/// Replays at tight tolerances and of random parameters: for the full suite only.
mod slow {
    use super::*;

    /// Check 5: the integrator's own error, by halving its tolerance and, separately, its
    /// largest step, is below docs/model.md §11's bound: 1 % of the tip error or
    /// 1e-7 m, whichever is larger; at the defaults, at 10 modes and at EI x 1e4 (stiff:
    /// the highest sine's omega is 4.7e4 rad/s there, omega dt = 120), consistent and rigid.
    #[test]
    fn integrator_error_is_below_the_bound_of_section_11() {
        let cases = [
            ("defaults", Params::default(), Torques::Flexible),
            ("defaults, rigid torques", Params::default(), Torques::Rigid),
            ("10 modes", params_with(|p| p.modes = 10), Torques::Flexible),
            ("EI x 1e4", params_with(|p| p.ei2 *= 1e4), Torques::Flexible),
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
    let p = params_with(|p| p.ei2 *= 1e4);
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
        params_with(|p| {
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
    let out = Case::new(params_with(|p| p.steps = 100), Torques::Flexible).replay();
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
    let case = Case::new(params_with(|p| p.steps = 40), Torques::Flexible);
    let good = case.input();
    let mut bad_u = case.u1.clone();
    bad_u[7] = f64::NAN;
    let reversed: Vec<f64> = case.t.iter().rev().copied().collect();
    let bad_params = params_with(|p| p.modes = 0);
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
