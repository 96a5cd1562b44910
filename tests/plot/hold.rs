//! The torque charts of a run with a hold (docs/model.md §6.1): their range is the
//! motion's before the stop, computed here from the series; what lies beyond is clipped
//! at the plot's edge in the SVG; the stop's sample is marked as an impulse whose area
//! is computed here by hand; and the words, the table's caption and the sound say so.

use flexarm::model::stop::{Stop, StopStep};
use flexarm::plot::describe::{self, words::word_count};
use flexarm::plot::{self, palette, ComparePanel, RunPanel, View};
use flexarm::{simulate, JointProfile, Params, Results};
use plotters::prelude::*;

/// T = 0.5 s with a 1 s hold, 2000 steps: the stop's tau2 sample is about -403 N m.
fn held(joint_profile: JointProfile) -> Results {
    simulate(&Params { joint_profile, duration: 0.5, dwell: 1.0, ..Params::default() }).unwrap()
}

/// (lowest, highest) of every series over i = 0..N-1.
fn motion_span(series: &[&[f64]], n: usize) -> (f64, f64) {
    series.iter().flat_map(|s| &s[..n]).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(*v), hi.max(*v)))
}

/// dt (x_N - (x_{N-1} + x_{N+1}) / 2): the stop's area of docs/model.md §6.1.
fn area(x: &[f64], n: usize, dt: f64) -> f64 {
    dt * (x[n] - 0.5 * (x[n - 1] + x[n + 1]))
}

/// `shown` is `exact` to three significant digits.
fn close(shown: f64, exact: f64) -> bool {
    (shown - exact).abs() <= 5.01e-3 * exact.abs()
}

/// The number after `key` in `text`.
fn number_after(text: &str, key: &str) -> f64 {
    let at = text.find(key).unwrap_or_else(|| panic!("`{key}` not in: {text}"));
    text[at + key.len()..].split_whitespace().next().unwrap().trim_end_matches([',', ';']).parse().unwrap()
}

#[test]
fn the_torque_charts_span_the_motion_and_mark_the_stops_impulse_with_its_area() {
    let r = held(JointProfile::Sine);
    let (n, dt) = (r.params.steps, 0.5 / 2000.0);
    assert!(r.tau2[n] < -400.0, "the stop's sample is the spike: {}", r.tau2[n]);
    let chart = plot::torque_chart(&r, &View::default(), 600).unwrap();
    let range = chart.range.as_ref().expect("a hold: the motion's range");
    assert_eq!(range.span, motion_span(&[&r.tau1, &r.tau2, &r.tau1_rigid, &r.tau2_rigid], n));
    assert!(range.clipped && range.stop_t == r.t[n]);
    assert_eq!(range.impulses.len(), 1, "tau2's, not tau1's (about 1e-5 of it) nor the rigid ones'");
    let imp = &range.impulses[0];
    assert_eq!((imp.area, imp.below, imp.above), (area(&r.tau2, n, dt), true, false));
    assert_eq!(imp.label, "stop's impulse -0.101 N m s");
    // The motor torques: u2 = tau2 and u1 = tau1 + tau2 both hold it.
    let motor = plot::torque_chart(&r, &View { motor: true, ..View::default() }, 600).unwrap();
    let areas: Vec<f64> = motor.range.unwrap().impulses.iter().map(|i| i.area).collect();
    assert_eq!(areas, [area(&r.motor1, n, dt), area(&r.motor2, n, dt)]);
    // Without a hold the axis spans every point, as before.
    let still = simulate(&Params { duration: 0.5, ..Params::default() }).unwrap();
    assert_eq!(plot::torque_chart(&still, &View::default(), 600).unwrap().range, None);
    assert_eq!(plot::flex_torque_chart(&still, &View::default(), 600).unwrap().range, None);
}

#[test]
fn the_flexible_parts_range_and_magnification_are_the_motions() {
    let r = held(JointProfile::Sine);
    let n = r.params.steps;
    let d1: Vec<f64> = r.tau1.iter().zip(&r.tau1_rigid).map(|(a, b)| a - b).collect();
    let d2: Vec<f64> = r.tau2.iter().zip(&r.tau2_rigid).map(|(a, b)| a - b).collect();
    let peak = |v: &[f64]| v[..n].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let chart = plot::flex_torque_chart(&r, &View::default(), 600).unwrap();
    let factor = chart.lines[0].scale;
    assert!(factor > 1.0 && peak(&d1) * factor <= peak(&d2) && 10.0 * peak(&d1) * factor > peak(&d2));
    let scaled: Vec<f64> = d1.iter().map(|x| x * factor).collect();
    let range = chart.range.unwrap();
    assert_eq!(range.span, motion_span(&[&scaled, &d2], n));
    assert_eq!(range.impulses.iter().map(|i| i.label.as_str()).collect::<Vec<_>>(), ["stop's impulse -0.101 N m s"]);
}

#[test]
fn the_svg_spans_the_motion_keeps_every_line_in_the_plot_and_says_what_it_clips() {
    let r = held(JointProfile::Sine);
    let view = View::default();
    let chart = plot::torque_chart(&r, &view, 600).unwrap();
    let mut text = String::new();
    let drawn = {
        let root = SVGBackend::with_string(&mut text, (600, 450)).into_drawing_area();
        let drawn = plot::draw_time_chart(&root, &chart, &view).unwrap();
        root.present().unwrap();
        drawn
    };
    let plot = drawn.plots[0];
    let vermillion =
        format!("#{:02X}{:02X}{:02X}", palette::VERMILLION.0, palette::VERMILLION.1, palette::VERMILLION.2);
    let mut points = 0;
    for line in text.split("<polyline ").skip(1).filter(|p| p.contains(&format!("stroke=\"{vermillion}\""))) {
        let list = line.split("points=\"").nth(1).unwrap().split('"').next().unwrap();
        let ys: Vec<f64> = list.split_whitespace().map(|xy| xy.split_once(',').unwrap().1.parse().unwrap()).collect();
        if ys.iter().all(|y| *y < plot.top as f64) {
            continue; // a legend's sample, above the plot
        }
        for y in ys {
            assert!(y >= plot.top as f64 - 1.0 && y <= plot.bottom as f64 + 1.0, "{y} outside {plot:?}");
            points += 1;
        }
    }
    assert!(points > 100, "tau2 is drawn");
    // The axis is the motion's, about +-14 N m, not the stop's -403 N m: every tick label is small.
    let ticks: Vec<f64> = text
        .split("<text ")
        .skip(1)
        .filter_map(|t| t.split_once('>')?.1.split("</text>").next()?.trim().parse().ok())
        .collect();
    assert!(ticks.len() > 6 && ticks.iter().all(|v: &f64| v.abs() <= 20.0), "{ticks:?}");
    assert!(text.contains("clipped to the motion&apos;s range") || text.contains("clipped to the motion's range"));
    assert!(text.contains("stop&apos;s impulse -0.101 N m s") || text.contains("stop's impulse -0.101 N m s"));
    // The impulse's mark: an upright bar in tau2's colour, 4 px wide, at t = T down to the plot's bottom edge.
    let x_stop = plot.left as f64 + (plot.right - plot.left) as f64 * 0.5 / 1.5;
    let bar = format!("stroke=\"{vermillion}\" stroke-width=\"4\"");
    let marked = text.split("<polyline ").skip(1).filter(|p| p.contains(&bar)).any(|p| {
        let list = p.split("points=\"").nth(1).unwrap().split('"').next().unwrap();
        let points: Vec<(f64, f64)> = list
            .split_whitespace()
            .map(|xy| xy.split_once(',').unwrap())
            .map(|(x, y)| (x.parse().unwrap(), y.parse().unwrap()))
            .collect();
        points.iter().all(|(x, _)| (x - x_stop).abs() <= 2.0)
            && points.iter().any(|(_, y)| (y - plot.bottom as f64).abs() <= 2.0)
    });
    assert!(marked, "no mark at ({x_stop}, {}) in the SVG", plot.bottom);
}

#[test]
fn the_words_the_caption_and_the_sound_give_the_motion_and_the_impulse() {
    let r = held(JointProfile::Sine);
    let (n, dt) = (r.params.steps, 0.5 / 2000.0);
    let view = View::default();
    let d = describe::run_description(&r, RunPanel::Torque, &view).unwrap();
    let said = &d.description;
    assert!(word_count(said) <= 80, "{said}");
    for (name, y) in [("tau1", &r.tau1), ("tau2", &r.tau2)] {
        let (lo, hi) = motion_span(&[y], n);
        let from = number_after(said, &format!("{name} from"));
        let to = number_after(said, &format!("{name} from {from} to"));
        assert!(close(from, lo) && close(to, hi), "{name}: {from} to {to} against {lo} to {hi}: {said}");
    }
    let sentence = "At the stop the profile's jerk steps: the model needs an impulsive torque there, about";
    assert!(said.contains(sentence), "{said}");
    assert!(close(number_after(said, sentence), area(&r.tau2, n, dt)), "{said}");
    assert!(said.contains("its height grows as the time step shrinks and is no peak of the motion."));
    let caption = describe::run_table(&r, RunPanel::Torque, &view).unwrap().caption;
    assert!(caption.contains(sentence) && caption.contains("-0.101 N m s in tau2"), "{caption}");
    let sound = describe::run_sound(&r, RunPanel::Torque, &view).unwrap().unwrap();
    let span = motion_span(&[&r.tau1, &r.tau2, &r.tau1_rigid, &r.tau2_rigid], n);
    assert_eq!(sound.range, span);
    assert!(sound.series.iter().flat_map(|s| &s.y).all(|y| (span.0..=span.1).contains(y)));
    // The force chart's figures stay over every sample.
    let force = describe::run_description(&r, RunPanel::Force, &view).unwrap();
    assert!(!force.description.contains("At the stop"), "{}", force.description);
}

#[test]
fn a_step_in_acceleration_is_a_doublet_and_the_septic_profile_needs_no_impulse() {
    let g = held(JointProfile::Gaussian);
    let (n, dt) = (g.params.steps, 0.5 / 2000.0);
    assert!(g.tau2[n] > 1e4 && g.tau2[n + 1] < -1e4, "the doublet: {} then {}", g.tau2[n], g.tau2[n + 1]);
    let net = dt * (g.tau2[n] + g.tau2[n + 1] - g.tau2[n - 1] - g.tau2[n + 2]);
    assert_eq!(Stop::of(&g).unwrap().step, Some(StopStep::Acceleration));
    let said = describe::run_description(&g, RunPanel::Torque, &View::default()).unwrap().description;
    let key = "the model needs a pair of opposite impulsive torques there, together about";
    assert!(close(number_after(&said, key), net), "{net}: {said}");
    let marks = plot::torque_chart(&g, &View::default(), 600).unwrap().range.unwrap().impulses;
    assert!(marks.iter().any(|m| m.above && m.below), "both halves of the doublet are marked");
    let septic = held(JointProfile::Septic);
    let chart = plot::torque_chart(&septic, &View::default(), 600).unwrap();
    assert!(chart.range.unwrap().impulses.is_empty());
    let said = describe::run_description(&septic, RunPanel::Torque, &View::default()).unwrap().description;
    assert!(said.contains("At the stop neither the profile's acceleration nor its jerk steps"), "{said}");
}

#[test]
fn a_comparison_of_the_joint_profiles_spans_the_motion_and_names_each_impulse() {
    let runs: Vec<(&str, Results)> = [
        ("sine", JointProfile::Sine),
        ("polynomial", JointProfile::Polynomial),
        ("gaussian", JointProfile::Gaussian),
        ("septic", JointProfile::Septic),
    ]
    .map(|(name, j)| (name, held(j)))
    .into_iter()
    .collect();
    let variants: Vec<plot::Variant> = runs.iter().map(|(n, r)| (*n, r)).collect();
    let view = View::default();
    let chart = plot::compare_torque_chart(&variants, "joint motion profile", &view, 600).unwrap();
    let n = runs[0].1.params.steps;
    let series: Vec<&[f64]> = runs.iter().flat_map(|(_, r)| [r.tau1.as_slice(), r.tau2.as_slice()]).collect();
    let range = chart.range.unwrap();
    assert_eq!(range.span, motion_span(&series, n));
    assert!(range.span.1 < 30.0 && range.span.0 > -30.0, "{:?}", range.span);
    let colours: Vec<RGBColor> = range.impulses.iter().map(|i| i.color).collect();
    assert!(colours.contains(&palette::VARIANTS[0]) && !colours.contains(&palette::VARIANTS[3]), "septic unmarked");
    let said = describe::comparison_description(&variants, "joint motion profile", None, ComparePanel::Torque, &view)
        .unwrap()
        .description;
    assert!(said.contains("none for septic") && said.contains("(sine)") && said.contains("(gaussian)"), "{said}");
    let dt = 0.5 / 2000.0;
    let sine = area(&runs[0].1.tau2, n, dt);
    assert!(close(number_after(&said, "needs an impulsive torque there, about"), sine), "{sine}: {said}");
}
