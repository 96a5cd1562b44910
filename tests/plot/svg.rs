//! The plotting module drawn to plotters' SVG backend: the same code the page draws
//! to its canvas.

use flexarm::model::{Choice, Contact, Params, SurfaceProfile};
use flexarm::plot::{self, downsample, View};
use flexarm::simulate;
use plotters::prelude::*;

pub(crate) fn svg_of(draw: impl FnOnce(&DrawingArea<SVGBackend, plotters::coord::Shift>)) -> String {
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
    // The longest blue line of the torque panel is tau1, drawn solid: its pixels are an affine map of the
    // data plotted (time to x, torque to y), to within the pixel rounding.
    let blue = polylines(&svg, "stroke=\"#0072B2\" stroke-width=\"2\"");
    // In the top-left panel (the torques; the force panel's fx is blue too).
    let in_torque_panel = |l: &&Vec<(f64, f64)>| l.iter().all(|(x, y)| *x < 450.0 && *y < 350.0);
    let line = blue.iter().filter(in_torque_panel).max_by_key(|l| l.len()).unwrap();
    let chart = plot::torque_chart(&r, &view, 450).unwrap();
    let data = &chart.lines[0].points;
    assert_eq!(chart.lines[0].label, "tau1");
    assert!(line.len() > 100 && line.len() <= data.len(), "{} pixels for {} points", line.len(), data.len());
    let (tx, ex) = affine_fit(&data.iter().map(|p| p.0).zip(line.iter().map(|q| q.0)).collect::<Vec<_>>());
    let (ty, ey) = affine_fit(&data.iter().map(|p| p.1).zip(line.iter().map(|q| q.1)).collect::<Vec<_>>());
    assert!(tx > 0.0 && ty < 0.0, "time runs to the right and torque upwards: {tx} {ty} {ex} {ey}");
    assert!(ex < 3.0 && ey < 3.0, "the tau1 line strays {ex} px in x and {ey} px in y from its data");
    std::fs::create_dir_all("target").unwrap();
    std::fs::write("target/dashboard.svg", &svg).unwrap();
}

#[test]
fn motor_and_wrist_options_change_the_charts() {
    let r = simulate(&Params::default()).unwrap();
    let plain = plot::torque_chart(&r, &View::default(), 400).unwrap();
    let motor = plot::torque_chart(&r, &View { motor: true, ..View::default() }, 400).unwrap();
    assert_eq!(plain.lines.len(), 4);
    assert_eq!(motor.lines.len(), 2);
    assert!(motor.title.contains("Motor"));
    let force = plot::force_chart(&r, &View { wrist: true, ..View::default() }, 400).unwrap();
    assert_eq!(force.lines.len(), 4);
}

#[test]
fn lost_contact_is_shaded() {
    let mut p = Params::default();
    p.path.preload_depth = -0.01;
    p.contact = Contact::Unilateral;
    let r = simulate(&p).unwrap();
    let chart = plot::force_chart(&r, &View::default(), 400).unwrap();
    let lost: Vec<[f64; 2]> =
        chart.bands.iter().filter(|b| b.label == "contact lost").map(|b| [b.from, b.to]).collect();
    assert_eq!(lost, r.diagnostics.contact_lost_intervals);
    assert!(!lost.is_empty());
    let svg = svg_of(|root| {
        plot::draw_time_chart(root, &chart, &View::default()).unwrap();
    });
    assert!(svg.contains("#F2D7A6") || svg.to_lowercase().contains("#f2d7a6"), "no shaded interval drawn");
}

#[test]
fn the_compare_view_overlays_all_five_surface_profiles() {
    let runs: Vec<(&str, flexarm::Results)> = SurfaceProfile::ALL
        .iter()
        .map(|(profile, name)| {
            let mut p = Params::default();
            p.surface.profile = *profile;
            (*name, simulate(&p).unwrap())
        })
        .collect();
    let refs: Vec<(&str, &flexarm::Results)> = runs.iter().map(|(n, r)| (*n, r)).collect();
    let torque = plot::compare_torque_chart(&refs, "surface profile", &View::default(), 300).unwrap();
    let force = plot::compare_force_chart(&refs, "surface profile", &View::default(), 300).unwrap();
    assert_eq!(torque.lines.len(), 10);
    assert_eq!(force.lines.len(), 5);
    let svg = svg_of(|root| {
        plot::draw_time_chart(root, &force, &View::default()).unwrap();
    });
    for name in SurfaceProfile::NAMES {
        assert!(svg.contains(&format!(">\n{name}\n</text>")), "{name} missing from the legend");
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
    let mantissa = f / libm::pow(10.0, libm::floor(libm::log10(f)));
    assert!([1.0, 2.0, 5.0].iter().any(|m| (m - mantissa).abs() < 1e-9), "{f}");
    let shown = f * r.diagnostics.max_abs_w / r.params.l2;
    assert!(shown <= 0.1 + 1e-12 && shown > 0.04, "{shown}");
}

#[test]
fn charts_of_empty_results_are_errors_not_panics() {
    let mut r = simulate(&Params::default()).unwrap();
    r.series = Default::default();
    let view = View::default();
    assert!(plot::torque_chart(&r, &view, 300).is_err());
    assert!(plot::force_chart(&r, &view, 300).is_err());
    assert!(plot::flex_torque_chart(&r, &view, 300).is_err());
    assert!(plot::deflection_chart(&r, &view, 300).is_err());
    assert!(plot::modal_chart(&r, &view, 300).is_err());
    let mut svg = String::new();
    let root = SVGBackend::with_string(&mut svg, (400, 300)).into_drawing_area();
    let beam = plot::draw_beam(&root, &r, &view).unwrap_err();
    assert!(beam.to_string().contains("no samples"), "{beam}");
    assert!(plot::draw_scene(&root, &r, &view).is_err());
    assert!(plot::draw_compare_beam(&root, &[("sine", &r)], &view).is_err());
}

#[test]
fn the_smaller_flexible_part_is_magnified_by_the_round_factor_its_label_states() {
    let r = simulate(&Params::default()).unwrap();
    let chart = plot::flex_torque_chart(&r, &View::default(), 2000).unwrap();
    let peak = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let d1: Vec<f64> = r.tau1.iter().zip(&r.tau1_rigid).map(|(a, b)| a - b).collect();
    let d2: Vec<f64> = r.tau2.iter().zip(&r.tau2_rigid).map(|(a, b)| a - b).collect();
    assert!(peak(&d2) > 10.0 * peak(&d1), "at the defaults tau2's part dominates");
    let label = &chart.lines[0].label;
    let factor: f64 = label.rsplit("x ").next().unwrap().parse().unwrap_or_else(|_| panic!("{label}"));
    let digits = factor / 10f64.powf(factor.log10().floor());
    assert!([1.0, 2.0, 5.0].iter().any(|d| (digits - d).abs() < 1e-9), "{factor} is not round");
    let shown = peak(&d1) * factor;
    assert!(shown <= peak(&d2) && shown * 10.0 > peak(&d2), "{shown} against {}", peak(&d2));
    // 2000 px keep every sample: the drawn points are factor x (tau1 - tau1_rigid).
    for ((t, y), (ti, di)) in chart.lines[0].points.iter().zip(r.t.iter().zip(&d1)) {
        assert_eq!((*t, *y), (*ti, di * factor));
    }
    assert_eq!(chart.lines[1].label, "tau2 - tau2 rigid");
}

/// The points of every polyline of an SVG drawn in `stroke` (e.g. `stroke="#CC79A7" stroke-width="2"`).
fn polylines(svg: &str, stroke: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline ")
        .skip(1)
        .filter(|p| p.contains(stroke))
        .map(|p| {
            let points = p.split("points=\"").nth(1).unwrap().split('"').next().unwrap();
            points
                .split_whitespace()
                .map(|xy| xy.split_once(',').unwrap())
                .map(|(x, y)| (x.parse().unwrap(), y.parse().unwrap()))
                .collect()
        })
        .collect()
}

/// The slope of the least-squares line through the pairs and the largest residual from it.
fn affine_fit(pairs: &[(f64, f64)]) -> (f64, f64) {
    let n = pairs.len() as f64;
    let (mx, my) = (pairs.iter().map(|p| p.0).sum::<f64>() / n, pairs.iter().map(|p| p.1).sum::<f64>() / n);
    let sxy: f64 = pairs.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pairs.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let b = sxy / sxx;
    (b, pairs.iter().map(|p| (p.1 - my - b * (p.0 - mx)).abs()).fold(0.0, f64::max))
}

#[test]
fn the_replay_chart_draws_the_distance_of_the_replayed_tip_from_the_planned_one() {
    use flexarm::model::{Formulation, Replay};
    for (replay, formulation) in [
        (Replay::Flexible, Formulation::Consistent),
        (Replay::Rigid, Formulation::Consistent),
        (Replay::Flexible, Formulation::Paper),
    ] {
        let p = Params { replay, formulation, ..Params::default() };
        let r = simulate(&p).unwrap();
        let s = r.replay.as_ref().unwrap();
        // |p_replay - p_plan| in mm, computed here from the two tip paths.
        let error: Vec<f64> = (0..s.t.len())
            .map(|i| 1e3 * ((s.tip_x[i] - r.tip_x[i]).powi(2) + (s.tip_y[i] - r.tip_y[i]).powi(2)).sqrt())
            .collect();
        let case = format!("{} torques, {} formulation", replay.name(), formulation.name());
        let peak = error.iter().copied().fold(0.0, f64::max);
        let d = r.diagnostics.replay.as_ref().unwrap();
        assert!((peak - 1e3 * d.replay_tip_error).abs() <= 1e-9 * peak, "{case}: {peak} mm against {d:?}");
        let view = View { time_index: 600, ..View::default() };
        // Wide enough for every sample: the chart's data is exactly the error, sample by sample.
        let full = plot::replay_chart(&r, &view, 10 * s.t.len()).unwrap();
        let line = &full.lines[0];
        assert_eq!(line.label, format!("{} torques", replay.name()));
        assert_eq!(line.points.len(), error.len(), "{case}");
        for (i, (t, y)) in line.points.iter().enumerate() {
            assert_eq!(*t, s.t[i], "{case}");
            assert!((y - error[i]).abs() <= 1e-12 * peak.max(1e-9), "{case}: sample {i}: {y} mm, want {}", error[i]);
        }
        // Drawn: the purple line's pixels are an affine map of the error against time.
        let chart = plot::replay_chart(&r, &view, 900).unwrap();
        let svg = svg_of(|root| {
            plot::draw_time_chart(root, &chart, &view).unwrap();
        });
        assert!(svg.contains("Replay: tip error |p_replay - p_plan|") && svg.contains("tip error (mm)"), "{case}");
        let drawn = polylines(&svg, "stroke=\"#CC79A7\" stroke-width=\"2\"");
        let pixels = drawn.iter().max_by_key(|l| l.len()).unwrap();
        let data = &chart.lines[0].points;
        assert!(
            pixels.len() > 50 && pixels.len() <= data.len(),
            "{case}: {} pixels, {} points",
            pixels.len(),
            data.len()
        );
        let times: Vec<(f64, f64)> = data.iter().map(|p| p.0).zip(pixels.iter().map(|q| q.0)).collect();
        let values: Vec<(f64, f64)> = data.iter().map(|p| p.1).zip(pixels.iter().map(|q| q.1)).collect();
        let ((tx, ex), (ty, ey)) = (affine_fit(&times), affine_fit(&values));
        assert!(tx > 0.0 && ty < 0.0 && ex < 3.0 && ey < 3.0, "{case}: {tx} {ex} {ty} {ey}");
        for (t, y) in data {
            let i = s.t.iter().position(|x| x == t).unwrap();
            assert!((y - error[i]).abs() <= 1e-12 * peak.max(1e-9), "{case}: at {t} s");
        }
        match d.replay_stopped_at {
            // The paper's torques: the replay ends at the stop, marked and shaded.
            Some(stop) => {
                assert_eq!(formulation, Formulation::Paper, "{case} stopped at {stop} s");
                assert_eq!(s.t.last(), Some(&stop));
                assert!(peak > 100.0, "{case}: {peak} mm at the stop");
                assert!(svg.contains(&format!("stopped at {stop:.2} s")) && svg.contains("stop at 100 mm"), "{case}");
            }
            None => {
                assert_ne!(formulation, Formulation::Paper, "{case} did not stop");
                assert_eq!(s.t.len(), r.t.len());
                assert!(!svg.contains("stopped at"), "{case}");
            }
        }
    }
    let r = simulate(&Params::default()).unwrap();
    assert!(plot::replay_chart(&r, &View::default(), 300).unwrap_err().to_string().contains("no replay"));
}

#[test]
fn the_scene_draws_the_planned_and_replayed_paths_with_the_replay() {
    use flexarm::model::{Formulation, Replay};
    let view = View { time_index: 1500, ..View::default() };
    let scene = |p: &Params| {
        let r = simulate(p).unwrap();
        svg_of(|root| {
            plot::draw_scene(root, &r, &view).unwrap();
        })
    };
    let plain = scene(&Params::default());
    assert!(!plain.contains("planned tip path") && !plain.contains("#CC79A7"), "no replay, no paths");
    let flexible = scene(&Params { replay: Replay::Flexible, ..Params::default() });
    assert!(flexible.contains("planned tip path") && flexible.contains("replay of the flexible torques"));
    // The replayed path (purple) and the replayed arm (dashed purple) over the planned path (orange).
    assert!(!polylines(&flexible, "stroke=\"#CC79A7\" stroke-width=\"2\"").is_empty());
    assert!(!polylines(&flexible, "stroke=\"#E69F00\" stroke-width=\"4\"").is_empty());
    let paper = scene(&Params { replay: Replay::Flexible, formulation: Formulation::Paper, ..Params::default() });
    assert!(paper.contains("replay, stopped at 1.2"), "the stop in the legend");
    // The replayed path stops with the replay; the planned one runs on.
    let longest = |svg: &str, stroke: &str| polylines(svg, stroke).iter().map(Vec::len).max().unwrap_or(0);
    let purple = "stroke=\"#CC79A7\" stroke-width=\"2\"";
    assert!(longest(&paper, purple) < longest(&flexible, purple), "the stopped replay draws a shorter path");
}

#[test]
fn the_sweep_and_compare_views_chart_the_replays_tip_error() {
    use flexarm::model::sweep::{sweep, SweepRequest};
    use flexarm::model::Replay;
    use flexarm::plot::sweep::{sweep_charts, SweepAxis, SweepPanel};
    let base = Params { replay: Replay::Rigid, ..Params::default() };
    let rows = sweep(&base, &SweepRequest { key: "ks".into(), from: 5.0, to: 20.0, n: 4, log: false }).unwrap();
    let axis = SweepAxis { name: "ks", unit: "N/m", log: false, current: Some(10.0), l2: vec![base.l2; rows.len()] };
    let charts = sweep_charts(SweepPanel::Replay, &rows, &axis);
    let points = &charts[0].lines[0].points;
    for (row, (x, y)) in rows.iter().zip(points) {
        let p = Params { ks: row.value, ..base.clone() };
        let single = simulate(&p).unwrap().diagnostics.replay.unwrap().replay_tip_error;
        assert_eq!((*x, *y), (row.value, 1e3 * single));
    }
    let runs: Vec<(&str, flexarm::Results)> = ["consistent", "paper"]
        .iter()
        .map(|f| {
            (
                *f,
                simulate(&Params { formulation: flexarm::model::Formulation::from_name(f).unwrap(), ..base.clone() })
                    .unwrap(),
            )
        })
        .collect();
    let refs: Vec<(&str, &flexarm::Results)> = runs.iter().map(|(n, r)| (*n, r)).collect();
    let chart = plot::compare_replay_chart(&refs, "formulation", &View::default(), 400).unwrap();
    assert_eq!(chart.lines[0].label, "consistent");
    assert!(chart.lines[1].label.starts_with("paper (stopped at "), "{}", chart.lines[1].label);
    assert_eq!(chart.lines[2].label, "stop at 100 mm");
}

/// The second page probe: a sweep from -1e308 to 1e308 hung the worker in plotters'
/// tick search (an infinite span); its log twin spans 600 decades. Both draw, with the
/// one value the core can run (ks = 0 in the middle) on the chart.
#[test]
fn sweeps_over_the_whole_range_of_doubles_draw() {
    use flexarm::model::sweep::{sweep, SweepRequest};
    use flexarm::plot::sweep::{draw_sweep, SweepAxis, SweepPanel};
    use plotters::prelude::*;
    let base = Params { steps: 20, ..Params::default() };
    for (from, to, log) in [(-f64::MAX, f64::MAX, false), (1e308, -1e308, false), (1e-300, 1e300, true)] {
        let rows = sweep(&base, &SweepRequest { key: "ks".into(), from, to, n: 5, log }).unwrap();
        assert!(rows.iter().all(|r| r.value.is_finite()), "{from} {to}");
        let axis = SweepAxis { name: "ks", unit: "N/m", log, current: Some(10.0), l2: vec![base.l2; rows.len()] };
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (600, 450)).into_drawing_area();
            draw_sweep(&area, SweepPanel::Torque, &rows, &axis, &View::default()).unwrap();
        }
        assert!(svg.contains("<polyline") || svg.contains("<circle") || svg.contains("<path"), "{from} {to}");
        assert!(!svg.contains("NaN") && !svg.contains("inf"), "{from} {to}");
    }
}

#[test]
fn the_projector_theme_draws_every_line_at_least_its_width() {
    let r = simulate(&Params::default()).unwrap();
    let widths = |view: &View| {
        let svg = svg_of(|root| plot::draw_dashboard(root, &r, view).unwrap());
        let mut out: Vec<u32> = svg
            .split("stroke-width=\"")
            .skip(1)
            .filter_map(|rest| rest.split('"').next().and_then(|w| w.parse().ok()))
            .collect();
        out.sort_unstable();
        out
    };
    let projector = flexarm::plot::views::theme("projector").unwrap();
    let plain = widths(&View::default());
    assert!(plain.contains(&2), "the default draws its data lines 2 px wide: {plain:?}");
    let thick = widths(&View { line_px: projector.line_px, ..View::default() });
    // Every stroke but the frames and grid lines plotters draws (width 1, its own).
    let lines: Vec<u32> = thick.iter().copied().filter(|w| *w > 1).collect();
    assert!(!lines.is_empty() && lines.iter().all(|w| *w >= projector.line_px), "{thick:?}");
    // The cursor, 1 px by default, is among the widened lines.
    assert!(thick.iter().filter(|w| **w == 1).count() < plain.iter().filter(|w| **w == 1).count());
    assert!(projector.text_scale >= 1.25);
}
