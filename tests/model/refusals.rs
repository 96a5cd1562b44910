//! Invalid input: each class gives its typed error naming the parameter, and no
//! parameter set, in range or not, panics or yields a non-finite number.

use flexarm::model::params::{Contact, Elbow, Formulation, JointProfile, Planning, SurfaceProfile};
use flexarm::model::validate::hold_steps;
use flexarm::{simulate, FlexError, Params};
use proptest::prelude::*;

fn error_of(p: &Params) -> FlexError {
    simulate(p).expect_err("the input should be refused")
}

#[test]
fn out_of_range_values_name_the_parameter_and_the_allowed_range() {
    type Change = Box<dyn Fn(&mut Params)>;
    let cases: Vec<(&str, Change)> = vec![
        ("ks", Box::new(|p| p.ks = -1.0)),
        ("l1", Box::new(|p| p.l1 = 0.0)),
        ("l2", Box::new(|p| p.l2 = f64::NAN)),
        ("ei2", Box::new(|p| p.ei2 = f64::INFINITY)),
        ("rho2", Box::new(|p| p.rho2 = -0.27)),
        ("duration", Box::new(|p| p.duration = 0.0)),
        ("m3_start", Box::new(|p| p.m3_start = -0.1)),
        ("m3_growth", Box::new(|p| p.m3_growth = -2.0)),
        ("gaussian_sigma", Box::new(|p| p.gaussian_sigma = 0.0)),
        ("surface.a", Box::new(|p| p.surface.a = 1e9)),
        ("surface.pivot[1]", Box::new(|p| p.surface.pivot[1] = f64::NEG_INFINITY)),
        ("surface.alpha_end", Box::new(|p| p.surface.alpha_end = 100.0)),
        ("path.preload_depth", Box::new(|p| p.path.preload_depth = 5.0)),
        ("steps", Box::new(|p| p.steps = 3)),
        ("steps", Box::new(|p| p.steps = 200_001)),
        ("modes", Box::new(|p| p.modes = 0)),
        ("modes", Box::new(|p| p.modes = 21)),
        ("beam_points", Box::new(|p| p.beam_points = 1)),
    ];
    for (param, change) in cases {
        let mut p = Params::default();
        change(&mut p);
        let e = error_of(&p);
        assert!(matches!(e, FlexError::OutOfRange { .. }), "{param}: {e:?}");
        assert_eq!(e.param(), param);
        let message = e.to_string();
        assert!(message.starts_with(param) && message.contains("allowed"), "{message}");
    }
    let mut p = Params::default();
    p.steps = 3;
    assert_eq!(error_of(&p).to_string(), "steps = 3 is out of range: allowed whole numbers 4 to 200000");
    p = Params::default();
    p.ks = -1.0;
    assert_eq!(error_of(&p).to_string(), "ks = -1 is out of range: allowed 0 to 1000000 N/m");
}

#[test]
fn unknown_keys_wrong_types_and_bad_choices_are_parse_errors_naming_the_key() {
    for (json, param) in [
        (r#"{"kss": 1}"#, "kss"),
        (r#"{"surface": {"tilt": 1}}"#, "surface.tilt"),
        (r#"{"path": {"u_end": "far"}}"#, "path.u_end"),
        (r#"{"joint_profile": "cubic"}"#, "joint_profile"),
        (r#"{"surface": {"profile": "wobbly"}}"#, "surface.profile"),
        (r#"{"steps": 2.5}"#, "steps"),
        (r#"{"steps": -4}"#, "steps"),
        (r#"{"surface": {"pivot": [1]}}"#, "surface.pivot"),
    ] {
        let e = Params::from_json(json).expect_err(json);
        assert!(matches!(e, FlexError::Parse { .. }), "{json}: {e:?}");
        assert_eq!(e.param(), param, "{json}: {e}");
        let key = param.rsplit('.').next().unwrap();
        assert!(e.to_string().contains(key), "{json}: {e}");
    }
    assert!(Params::from_json("{} trailing").is_err());
    assert!(Params::from_json("[1, 2]").is_err());
}

#[test]
fn partial_input_takes_the_defaults() {
    let p = Params::from_json(r#"{"ks": 20, "surface": {"profile": "gaussian"}}"#).unwrap();
    let mut want = Params::default();
    want.ks = 20.0;
    want.surface.profile = SurfaceProfile::Gaussian;
    assert_eq!(p, want);
    assert_eq!(Params::from_json("{}").unwrap(), Params::default());
}

#[test]
fn unreachable_end_points_are_refused_with_the_reach_of_the_arm() {
    let mut p = Params::default();
    p.path.u_end = 1.5;
    let e = error_of(&p);
    assert!(matches!(e, FlexError::Unreachable { .. }), "{e:?}");
    assert_eq!(e.param(), "path.u_end");
    assert!(e.to_string().contains("out of reach: the arm reaches 0.250 m to 1.250 m"), "{e}");
    p.path.u_end = 0.3;
    p.surface.pivot = [2.0, 0.0];
    assert_eq!(error_of(&p).param(), "path.u_start");
    // A task-space path that leaves the reach in the middle: the straight line x = 0.1,
    // whose ends are in reach and whose middle is inside the innermost reach of 0.25 m.
    let e = error_of(&vertical_task_path(0.0, 0.1, 0.5));
    assert!(matches!(e, FlexError::Unreachable { .. }), "{e:?}");
    assert_eq!(e.param(), "path.u_end");
    assert!(e.to_string().contains("planned tip point at t = "), "{e}");
}

/// "task" planning along a surface through (x, 0) with a vertical tangent there,
/// curvature coefficient `a`, no preload, from u = -half to u = +half.
fn vertical_task_path(a: f64, x: f64, half: f64) -> Params {
    let mut p = Params::default();
    p.planning = Planning::Task;
    p.surface.a = a;
    p.surface.pivot = [x, 0.0];
    p.surface.alpha_start = std::f64::consts::FRAC_PI_2;
    p.path.preload_depth = 0.0;
    p.path.u_start = -half;
    p.path.u_end = half;
    p
}

#[test]
fn a_task_path_through_a_straight_arm_is_singular() {
    // A parabola inside the reach that touches the outer reach circle at (1.25, 0):
    // at mid-motion the arm is stretched straight.
    let e = error_of(&vertical_task_path(2.0, 1.25, 0.1));
    assert!(matches!(e, FlexError::Singular { .. }), "{e:?}");
    assert!(e.to_string().contains("stretched straight"), "{e}");
}

/// A real value: mostly inside [lo, hi], sometimes outside it or not finite.
fn real(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        40 => lo..=hi,
        1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(lo - 1.0), Just(hi * 3.0 + 1.0)],
    ]
}

fn choice<T: Clone + std::fmt::Debug + 'static>(options: Vec<T>) -> impl Strategy<Value = T> {
    proptest::sample::select(options)
}

prop_compose! {
    fn arm_params()(
        l1 in real(0.05, 2.0), l2 in real(0.05, 2.0), i1 in real(0.0, 1.0), hub1 in real(0.0, 20.0),
        hub2 in real(0.0, 20.0), ei2 in real(0.01, 100.0), rho2 in real(0.01, 5.0), m3 in real(0.0, 2.0),
        growth in real(-1.0, 3.0), k in real(0.0, 0.2), ks in real(0.0, 500.0), duration in real(0.1, 20.0),
    ) -> Params {
        Params {
            l1, l2, i1, hub1_factor: hub1, hub2_factor: hub2, ei2, rho2, m3_start: m3, m3_growth: growth,
            gyration_radius: k, ks, duration, ..Params::default()
        }
    }
}

prop_compose! {
    fn any_params()(
        base in arm_params(),
        keep_arm in any::<bool>(),
        steps in prop_oneof![20 => 4usize..400, 1 => Just(3usize), 1 => Just(0usize)],
        modes in 0usize..23,
        beam_points in prop_oneof![20 => 2usize..60, 1 => Just(0usize), 1 => Just(1usize)],
        gaussian_sigma in real(0.02, 1.0),
        joint in choice(vec![JointProfile::Sine, JointProfile::Polynomial, JointProfile::Gaussian, JointProfile::Septic]),
        surface_profile in choice(vec![SurfaceProfile::Stationary, SurfaceProfile::Sine, SurfaceProfile::Polynomial,
            SurfaceProfile::Gaussian, SurfaceProfile::Parabolic]),
        planning in choice(vec![Planning::Joint, Planning::Task, Planning::Track]),
        elbow in choice(vec![Elbow::Up, Elbow::Down]),
        formulation in choice(vec![Formulation::Consistent, Formulation::Paper]),
        contact in choice(vec![Contact::Bilateral, Contact::Unilateral]),
        a in real(-3.0, 3.0), b in real(-1.0, 1.0), c in real(-0.2, 0.2),
        pivot in prop::array::uniform2(real(-1.5, 1.5)),
        alpha in prop::array::uniform2(real(-6.0, 6.0)),
        u in prop::array::uniform2(real(-0.6, 0.6)),
        depth in real(-0.1, 0.1),
        dwell in prop_oneof![3 => Just(0.0), 3 => 0.0f64..3.0, 1 => real(0.0, 25.0)],
    ) -> Params {
        let mut p = if keep_arm { Params::default() } else { base };
        p.steps = steps;
        p.modes = modes;
        p.beam_points = beam_points;
        p.gaussian_sigma = gaussian_sigma;
        p.joint_profile = joint;
        p.surface.profile = surface_profile;
        p.planning = planning;
        p.elbow = elbow;
        p.formulation = formulation;
        p.contact = contact;
        p.dwell = dwell;
        if !keep_arm {
            p.surface.a = a;
            p.surface.b = b;
            p.surface.c = c;
            p.surface.pivot = pivot;
            p.surface.alpha_start = alpha[0];
            p.surface.alpha_end = alpha[1];
            p.path.u_start = u[0];
            p.path.u_end = u[1];
            p.path.preload_depth = depth;
        }
        p
    }
}

/// How many generated parameter sets gave results (not errors).
static SIMULATED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Checks one parameter set: an error that names its parameter, or finite results.
fn finite_or_refused(p: Params) -> Result<(), TestCaseError> {
    match simulate(&p) {
        Ok(r) => {
            SIMULATED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            for (column, values) in r.columns() {
                prop_assert!(values.iter().all(|v| v.is_finite()), "{} not finite", column.name);
                prop_assert_eq!(values.len(), p.steps + hold_steps(&p) + 1);
            }
            prop_assert!(r.w.as_slice().iter().chain(r.zeta.as_slice()).all(|v| v.is_finite()));
            let d = &r.diagnostics;
            prop_assert!(d.max_abs_w.is_finite() && d.motor_energy.is_finite() && d.motor_energy_rigid.is_finite());
            prop_assert!(
                d.foreshortening.is_finite() && d.foreshortening >= 0.0 && d.foreshortening_over_l2.is_finite()
            );
            prop_assert!([d.residual_vibration, d.mode_change].iter().flatten().all(|v| v.is_finite()));
            let mut json = serde_json::to_value(&r).unwrap();
            json.as_object_mut().unwrap().remove("diagnostics");
            prop_assert!(!json.to_string().contains("null"), "a non-finite number reached the JSON");
        }
        Err(e) => {
            prop_assert!(!e.param().is_empty());
            prop_assert!(!e.to_string().is_empty());
        }
    }
    Ok(())
}

#[test]
fn no_parameter_set_panics_or_yields_a_non_finite_number() {
    // The strategy is deep; debug builds need a larger stack than the test thread's.
    let worker = std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(|| {
            let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig::with_cases(300));
            runner.run(&any_params(), finite_or_refused).map_err(|e| e.to_string())
        })
        .unwrap();
    worker.join().expect("no panic").expect("every case passes");
    let simulated = SIMULATED.load(std::sync::atomic::Ordering::Relaxed);
    eprintln!("{simulated} of 300 random parameter sets simulated, the rest refused");
    assert!(simulated >= 60, "only {simulated} cases reached the solver");
}
