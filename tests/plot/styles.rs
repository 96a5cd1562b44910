//! Every chart's series as data (src/plot/chart.rs, src/plot/style.rs): each curve of
//! a chart has a line style (dash pattern and marker) no other curve of it has, so its
//! legend reads in grey-scale print and without colour; each carries its chart's unit,
//! its role and, in a comparison, its variant.

use flexarm::model::{Choice, Contact, Formulation, JointProfile, Params, Planning, Replay, SurfaceProfile};
use flexarm::plot::sweep::{sweep_charts, SweepAxis, SweepPanel};
use flexarm::plot::{self, downsample, ComparePanel, Line, Role, RunPanel, View};
use flexarm::{simulate, Results};

use super::svg::svg_of;

/// Asserts that no two of a chart's lines share a style (so neither a colour and a
/// style) and that each is in the unit of the chart's axis.
fn assert_own_styles(what: &str, lines: &[Line], unit: &str) {
    assert!(!lines.is_empty(), "{what}: no lines");
    for (i, a) in lines.iter().enumerate() {
        assert_eq!(a.unit, unit, "{what}: {} is in {}", a.name, a.unit);
        for b in &lines[..i] {
            assert_ne!(a.style, b.style, "{what}: {} and {} are both drawn {:?}", b.name, a.name, a.style);
        }
    }
}

fn base() -> Params {
    Params { steps: 200, replay: Replay::Flexible, ..Params::default() }
}

#[test]
fn every_curve_of_a_runs_charts_has_its_own_style() {
    let mut lost = Params { contact: Contact::Unilateral, steps: 200, ..Params::default() };
    lost.path.preload_depth = -0.01;
    let stopped = Params { formulation: Formulation::Paper, ..base() };
    for (case, p) in [("defaults", Params::default()), ("hold", Params { dwell: 1.0, ..base() }), ("stopped", stopped)]
        .into_iter()
        .chain([("lost contact", lost)])
    {
        let r = simulate(&p).unwrap();
        for view in [View::default(), View { motor: true, wrist: true, time_index: 100, ..View::default() }] {
            for (panel, name) in RunPanel::ALL {
                let Some(chart) = plot::time_chart(&r, *panel, &view, 300) else { continue };
                let Ok(chart) = chart else { continue }; // the replay's chart of a run without one
                assert_own_styles(&format!("{case} {name} {view:?}"), &chart.lines, chart.y.unit);
            }
            let beam = plot::beam_chart(&r, &view).unwrap();
            assert_eq!(beam.lines.len(), 7);
            assert_own_styles(&format!("{case} beam"), &beam.lines, beam.y.unit);
        }
        // The rigid torques are the lines of role Rigid, drawn from the results' rigid series.
        let torque = plot::torque_chart(&r, &View::default(), 300).unwrap();
        let rigid: Vec<&Line> = torque.lines.iter().filter(|l| l.role == Role::Rigid).collect();
        assert_eq!(rigid.len(), 2, "{case}");
        assert_eq!(rigid[0].points, downsample(&r.t, &r.tau1_rigid, 300), "{case}");
        assert_eq!(rigid[1].points, downsample(&r.t, &r.tau2_rigid, 300), "{case}");
        // A stopped replay's chart has one reference line, at the stop's 100 mm.
        if let Some(Ok(replay)) = plot::time_chart(&r, RunPanel::Replay, &View::default(), 300) {
            let stop: Vec<&Line> = replay.lines.iter().filter(|l| l.role == Role::Reference).collect();
            let stops = r.diagnostics.replay.as_ref().and_then(|d| d.replay_stopped_at).is_some();
            assert_eq!(stop.len(), usize::from(stops), "{case}");
            assert!(stop.iter().all(|l| l.points.iter().all(|p| p.1 == 100.0)), "{case}");
        }
    }
}

/// The runs of every option of one choice, on the defaults with a replay.
fn variants<T: Choice + Copy>(set: impl Fn(&mut Params, T)) -> Vec<(&'static str, Results)> {
    T::ALL
        .iter()
        .filter_map(|(option, name)| {
            let mut p = base();
            set(&mut p, *option);
            simulate(&p).ok().map(|r| (*name, r))
        })
        .collect()
}

#[test]
fn every_curve_of_each_comparison_has_its_own_style_and_its_variant() {
    let sets = [
        variants::<SurfaceProfile>(|p, o| p.surface.profile = o),
        variants::<JointProfile>(|p, o| p.joint_profile = o),
        variants::<Formulation>(|p, o| p.formulation = o),
        variants::<Contact>(|p, o| p.contact = o),
        variants::<Planning>(|p, o| p.planning = o),
    ];
    assert_eq!(sets[0].len(), 5, "every surface profile runs");
    for runs in &sets {
        let refs: Vec<(&str, &Results)> = runs.iter().map(|(n, r)| (*n, r)).collect();
        let what = refs.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ");
        for view in [View::default(), View { motor: true, ..View::default() }] {
            for (panel, name) in ComparePanel::ALL {
                let Some(chart) = plot::compare_time_chart(&refs, "option", *panel, &view, 300) else { continue };
                let chart = chart.unwrap();
                assert_own_styles(&format!("{what}: {name}"), &chart.lines, chart.y.unit);
                // Each variant's series, tau1 and tau2 of the torques, one of the others.
                let per = if *panel == ComparePanel::Torque { 2 } else { 1 };
                for k in 0..refs.len() {
                    let own = chart.lines.iter().filter(|l| l.variant == Some(k)).count();
                    assert_eq!(own, per, "{what}: {name}: variant {k}");
                }
                assert!(chart.lines.iter().all(|l| l.variant.is_some() || l.role == Role::Reference), "{what}");
            }
            let beam = plot::compare_beam_chart(&refs, &view).unwrap();
            assert_own_styles(&format!("{what}: beam"), &beam.lines, beam.y.unit);
        }
    }
}

#[test]
fn every_curve_of_a_sweeps_charts_has_its_own_style() {
    let request = flexarm::SweepRequest { key: "ks".into(), from: 5.0, to: 20.0, n: 3, log: false };
    let rows = flexarm::sweep(&Params { dwell: 0.5, ..base() }, &request).unwrap();
    let axis = SweepAxis { name: "ks", unit: "N/m", log: false, current: Some(10.0), l2: vec![0.75; rows.len()] };
    for (panel, name) in SweepPanel::ALL {
        for chart in sweep_charts(*panel, &rows, &axis) {
            assert_own_styles(name, &chart.lines, chart.y.unit);
        }
    }
}

/// The dash patterns of the fixed set at a 2 px line, px: on, off, ... repeated (as
/// SVG's stroke-dasharray would say them); none for solid.
const PATTERNS: [(&str, &[f64]); 5] = [
    ("solid", &[]),
    ("long dash", &[12.0, 6.0]),
    ("short dash", &[5.0, 4.0]),
    ("dash-dot", &[10.0, 4.0, 2.0, 4.0]),
    ("dotted", &[2.0, 4.0]),
];

/// A line's style as its drawing shows it: its dashes' pattern and its marks' shape.
type Seen = (&'static str, &'static str);

fn distance(a: (f64, f64), b: (f64, f64)) -> f64 {
    ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
}

/// The pattern (of [`PATTERNS`], at `width` px) that each complete dash of `dashes` and
/// each gap between them fits within 1.5 px, from some point of the pattern on; the
/// last dash may be cut short. Panics unless exactly one fits.
fn pattern_of(dashes: &[Vec<(f64, f64)>], width: f64) -> &'static str {
    let span = |d: &Vec<(f64, f64)>| distance(d[0], d[d.len() - 1]);
    let pairs: Vec<(f64, f64)> =
        dashes.windows(2).map(|w| (span(&w[0]), distance(w[0][w[0].len() - 1], w[1][0]))).collect();
    let fits = |p: &[f64]| {
        let m = p.len() / 2;
        (0..m.max(1)).any(|phase| {
            pairs.iter().enumerate().all(|(i, (on, off))| {
                let k = 2 * ((i + phase) % m.max(1));
                p.len() > k && (on - p[k] * width / 2.0).abs() <= 1.5 && (off - p[k + 1] * width / 2.0).abs() <= 1.5
            })
        })
    };
    let found: Vec<&str> = match dashes.len() {
        1 => vec!["solid"],
        _ => PATTERNS.iter().filter(|(_, p)| !p.is_empty() && fits(p)).map(|(n, _)| *n).collect(),
    };
    assert_eq!(found.len(), 1, "{found:?} fit the dashes and gaps {pairs:?}");
    found[0]
}

/// The strokes (their points) and the marks (their shape and centre) of a drawing.
type Drawing = (Vec<Vec<(f64, f64)>>, Vec<(&'static str, (f64, f64))>);

/// Each stroke in `color` and `width` and each mark in `color` of an SVG, above
/// (the legend's sample) and below (the curve) the pixel row `top`.
fn strokes_and_marks(svg: &str, color: &str, width: u32, top: f64) -> [Drawing; 2] {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let num = |n: &roxmltree::Node, k: &str| n.attribute(k).and_then(|v| v.parse::<f64>().ok()).unwrap_or(f64::NAN);
    let points = |n: &roxmltree::Node| -> Vec<(f64, f64)> {
        let text = n.attribute("points").unwrap_or("");
        text.split_whitespace()
            .map(|xy| xy.split_once(',').unwrap())
            .map(|(x, y)| (x.parse().unwrap(), y.parse().unwrap()))
            .collect()
    };
    let mut out: [Drawing; 2] = Default::default();
    for n in doc.descendants().filter(|n| n.is_element()) {
        let part = |y: f64| usize::from(y >= top);
        if n.has_tag_name("polyline")
            && n.attribute("stroke") == Some(color)
            && num(&n, "stroke-width") == f64::from(width)
        {
            let p = points(&n);
            out[part(p[0].1)].0.push(p);
        } else if n.attribute("fill") == Some(color) {
            let (shape, at) = match n.tag_name().name() {
                "circle" => ("circle", (num(&n, "cx"), num(&n, "cy"))),
                "rect" => ("square", (num(&n, "x") + num(&n, "width") / 2.0, num(&n, "y") + num(&n, "height") / 2.0)),
                "polygon" if points(&n).len() == 3 => ("triangle", points(&n)[0]),
                "polygon" => ("diamond", points(&n)[0]),
                _ => continue,
            };
            out[part(at.1)].1.push((shape, at));
        }
    }
    out
}

/// What a line's style declares: its pattern's and its marker's names.
fn declared(line: &plot::Line) -> Seen {
    use flexarm::plot::style::{Dash, Marker};
    let dash = match line.style.dash {
        Dash::Solid => "solid",
        Dash::LongDash => "long dash",
        Dash::ShortDash => "short dash",
        Dash::DashDot => "dash-dot",
        Dash::Dotted => "dotted",
    };
    let marker = match line.style.marker {
        Marker::None => "none",
        Marker::Circle => "circle",
        Marker::Square => "square",
        Marker::Triangle => "triangle",
        Marker::Diamond => "diamond",
    };
    (dash, marker)
}

/// Reads each line's dashes and marks back from its drawing, alone on the chart
/// (`draw` draws the chart with only the given line), and from its legend's sample.
fn seen_styles(what: &str, lines: &[plot::Line], draw: &dyn Fn(plot::Line) -> (String, plot::Drawn)) -> Vec<Seen> {
    let mut seen = Vec::new();
    for line in lines {
        let (svg, drawn) = draw(line.clone());
        let color = format!("#{:02X}{:02X}{:02X}", line.color.0, line.color.1, line.color.2);
        let [legend, curve] = strokes_and_marks(&svg, &color, line.width, f64::from(drawn.plots[0].top));
        let marks = |m: &[(&'static str, (f64, f64))]| m.first().map_or("none", |(shape, _)| *shape);
        let style = (pattern_of(&curve.0, f64::from(line.width)), marks(&curve.1));
        assert_eq!(style, declared(line), "{what}: {} as drawn", line.name);
        // The marks every 48 px of x (at a 2 px line), each of one shape.
        assert!(curve.1.iter().all(|m| m.0 == style.1), "{what}: {}", line.name);
        let gaps: Vec<f64> = curve.1.windows(2).map(|w| w[1].1 .0 - w[0].1 .0).collect();
        assert!(gaps.iter().all(|g| (g - 24.0 * f64::from(line.width)).abs() <= 1.0), "{what}: {gaps:?}");
        if !line.label.is_empty() {
            assert_eq!((pattern_of(&legend.0, f64::from(line.width)), marks(&legend.1)), style, "{what}: legend");
        }
        assert!(!seen.contains(&style), "{what}: {} is drawn as another line is: {style:?}", line.name);
        seen.push(style);
    }
    seen
}

#[test]
fn each_curve_and_its_legend_sample_show_its_own_dashes_and_marks() {
    let r = simulate(&Params::default()).unwrap();
    let view = View { wrist: true, time_index: 1000, ..View::default() };
    let runs: Vec<(&str, flexarm::Results)> = SurfaceProfile::ALL
        .iter()
        .map(|(profile, name)| {
            (
                *name,
                simulate(&Params {
                    surface: flexarm::model::SurfaceParams { profile: *profile, ..Default::default() },
                    ..Params::default()
                })
                .unwrap(),
            )
        })
        .collect();
    let refs: Vec<(&str, &flexarm::Results)> = runs.iter().map(|(n, r)| (*n, r)).collect();
    let timed = |chart: plot::TimeChart| {
        move |line: plot::Line| {
            let alone = plot::TimeChart {
                lines: vec![line],
                cursor: None,
                bands: Vec::new(),
                range: None,
                extra_legend: Vec::new(),
                ..chart.clone()
            };
            let mut drawn = None;
            let svg = svg_of(|root| drawn = Some(plot::draw_time_chart(root, &alone, &view).unwrap()));
            (svg, drawn.unwrap())
        }
    };
    let mut seen = 0;
    for chart in [
        plot::torque_chart(&r, &view, 600).unwrap(),
        plot::force_chart(&r, &view, 600).unwrap(),
        plot::compare_force_chart(&refs, "profile", &view, 600).unwrap(),
    ] {
        seen += seen_styles(&chart.title.clone(), &chart.lines.clone(), &timed(chart)).len();
    }
    for chart in [plot::beam_chart(&r, &view).unwrap(), plot::compare_beam_chart(&refs, &view).unwrap()] {
        let draw = |line: plot::Line| {
            let alone = plot::XyChart { lines: vec![line], ..chart.clone() };
            let mut drawn = None;
            let svg = svg_of(|root| drawn = Some(plot::draw_xy_chart(root, &alone, &view).unwrap()));
            (svg, drawn.unwrap())
        };
        seen += seen_styles(&chart.title, &chart.lines, &draw).len();
    }
    assert_eq!(seen, 4 + 4 + 5 + 7 + 5);
}
