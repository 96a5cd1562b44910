//! The plotting module drawn to plotters' SVG backend: the same code the page draws
//! to its canvas.

use flexarm::model::{Contact, Params, SurfaceProfile};
use flexarm::plot::{self, downsample, View};
use flexarm::simulate;
use plotters::prelude::*;

fn svg_of(draw: impl FnOnce(&DrawingArea<SVGBackend, plotters::coord::Shift>)) -> String {
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (900, 700)).into_drawing_area();
        draw(&root);
        root.present().unwrap();
    }
    text
}

#[test]
fn the_dashboard_draws_every_panel_with_its_titles() {
    let r = simulate(&Params::default()).unwrap();
    let view = View { time_index: 1000, ..View::default() };
    let svg = svg_of(|root| plot::draw_dashboard(root, &r, &view).unwrap());
    for title in
        ["Joint torques", "Contact force", "Beam shape w(x)", "Arm at t = 2.50 s", "tau1 rigid", "fn", "now 2.50 s"]
    {
        assert!(svg.contains(title), "missing {title}");
    }
    // Lines: 4 torque series, 3 force series, 7 beam shapes, and the scene's curves.
    assert!(svg.matches("<polyline").count() >= 14, "{} polylines", svg.matches("<polyline").count());
    std::fs::create_dir_all("target").unwrap();
    std::fs::write("target/dashboard.svg", &svg).unwrap();
}

#[test]
fn motor_and_wrist_options_change_the_charts() {
    let r = simulate(&Params::default()).unwrap();
    let plain = plot::torque_chart(&r, &View::default(), 400);
    let motor = plot::torque_chart(&r, &View { motor: true, ..View::default() }, 400);
    assert_eq!(plain.lines.len(), 4);
    assert_eq!(motor.lines.len(), 2);
    assert!(motor.title.contains("Motor"));
    let force = plot::force_chart(&r, &View { wrist: true, ..View::default() }, 400);
    assert_eq!(force.lines.len(), 4);
}

#[test]
fn lost_contact_is_shaded() {
    let mut p = Params::default();
    p.path.preload_depth = -0.01;
    p.contact = Contact::Unilateral;
    let r = simulate(&p).unwrap();
    let chart = plot::force_chart(&r, &View::default(), 400);
    assert_eq!(chart.shaded, r.diagnostics.contact_lost_intervals);
    assert!(!chart.shaded.is_empty());
    let svg = svg_of(|root| plot::draw_time_chart(root, &chart, &View::default()).unwrap());
    assert!(svg.contains("#F2D7A6") || svg.to_lowercase().contains("#f2d7a6"), "no shaded interval drawn");
}

#[test]
fn the_compare_view_overlays_all_five_surface_profiles() {
    let runs: Vec<(&str, flexarm::Results)> = plot::SURFACE_PROFILES
        .iter()
        .map(|(profile, name)| {
            let mut p = Params::default();
            p.surface.profile = *profile;
            (*name, simulate(&p).unwrap())
        })
        .collect();
    let refs: Vec<(&str, &flexarm::Results)> = runs.iter().map(|(n, r)| (*n, r)).collect();
    let torque = plot::compare_torque_chart(&refs, &View::default(), 300);
    let force = plot::compare_force_chart(&refs, &View::default(), 300);
    assert_eq!(torque.lines.len(), 10);
    assert_eq!(force.lines.len(), 5);
    let svg = svg_of(|root| plot::draw_time_chart(root, &force, &View::default()).unwrap());
    for (_, name) in plot::SURFACE_PROFILES {
        assert!(svg.contains(&format!("fn {name}")), "{name} missing from the legend");
    }
    assert_eq!(runs[0].1.params.surface.profile, SurfaceProfile::Stationary);
}

#[test]
fn downsampling_keeps_every_bucket_extreme_and_the_ends() {
    let t: Vec<f64> = (0..10_001).map(|i| i as f64 * 1e-3).collect();
    let y: Vec<f64> = t.iter().map(|x| (37.0 * x).sin() + if (x - 6.2345).abs() < 1e-9 { 5.0 } else { 0.0 }).collect();
    let d = downsample(&t, &y, 300);
    assert!(d.len() <= 2 * 300 + 2);
    assert_eq!(d[0], (t[0], y[0]));
    assert_eq!(*d.last().unwrap(), (t[10_000], y[10_000]));
    let max = d.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    let min = d.iter().map(|p| p.1).fold(f64::MAX, f64::min);
    assert_eq!(max, y.iter().copied().fold(f64::MIN, f64::max));
    assert_eq!(min, y.iter().copied().fold(f64::MAX, f64::min));
    assert!(d.windows(2).all(|w| w[0].0 < w[1].0), "time order");
    // Short series pass through unchanged.
    assert_eq!(downsample(&t[..10], &y[..10], 300).len(), 10);
}

#[test]
fn exaggeration_is_round_and_brings_the_deflection_to_a_tenth_of_the_link() {
    let r = simulate(&Params::default()).unwrap();
    let f = plot::auto_exaggeration(&r);
    let mantissa = f / 10f64.powf(f.log10().floor());
    assert!([1.0, 2.0, 5.0].iter().any(|m| (m - mantissa).abs() < 1e-9), "{f}");
    let shown = f * r.diagnostics.max_abs_w / r.params.l2;
    assert!(shown <= 0.1 + 1e-12 && shown > 0.04, "{shown}");
}
