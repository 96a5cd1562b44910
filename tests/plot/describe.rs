//! The charts for readers who cannot see them (src/plot/describe) and the diagram of
//! the model (src/plot/diagram.rs): the words' numbers against the series computed
//! here, the tables against the CSV's text read back, the readout against the series,
//! and the diagram's labels against the points they name.

use crate::common::params_with;
use flexarm::model::{presets::PRESETS, Choice, Contact, Params, Replay, SurfaceProfile, WarningKind};
use flexarm::plot::describe::{self, words::word_count, DataTable, Description};
use flexarm::plot::sweep::{SweepAxis, SweepPanel};
use flexarm::plot::{ComparePanel, RunPanel, View};
use flexarm::{simulate, Results};
use proptest::prelude::*;

/// The numbers in `text` after the first `key`, as a reader would take them.
fn numbers_after(text: &str, key: &str) -> Vec<f64> {
    let at = text.find(key).unwrap_or_else(|| panic!("`{key}` not in: {text}"));
    let tail = &text[at + key.len()..];
    tail.split(|c: char| c.is_whitespace() || "(),;:=°".contains(c))
        .filter_map(|w| w.trim_end_matches('.').parse::<f64>().ok())
        .collect()
}

/// `shown` is `exact` to three significant digits.
fn close(shown: f64, exact: f64) -> bool {
    (shown - exact).abs() <= 5.01e-3 * exact.abs() + 1e-300
}

/// (time, value) of the first smallest and the first largest sample.
fn extremes(t: &[f64], y: &[f64]) -> ((f64, f64), (f64, f64)) {
    let (mut lo, mut hi) = (0, 0);
    for i in 0..y.len() {
        lo = if y[i] < y[lo] { i } else { lo };
        hi = if y[i] > y[hi] { i } else { hi };
    }
    ((t[lo], y[lo]), (t[hi], y[hi]))
}

fn run(p: &Params) -> Results {
    simulate(p).expect("the params are accepted")
}

#[test]
fn the_torque_description_states_the_extremes_and_last_values_of_the_series() {
    let r = run(&Params::default());
    let d = describe::run_description(&r, RunPanel::Torque, &View::default()).unwrap();
    for (name, y) in [("tau1", &r.tau1), ("tau2", &r.tau2)] {
        let said = numbers_after(&d.description, &format!("{name}: lowest"));
        let ((t_lo, lo), (t_hi, hi)) = extremes(&r.t, y);
        let last = *y.last().unwrap();
        let want = [lo, t_lo, hi, t_hi, last];
        assert!(said.iter().zip(want).all(|(s, w)| close(*s, w)), "{name}: {said:?} against {want:?}");
        // The peak |tau| and its time are the extreme of larger magnitude.
        let (peak_t, peak) = if hi.abs() >= lo.abs() { (t_hi, hi) } else { (t_lo, lo) };
        let at = y.iter().position(|v| v.abs() == peak.abs()).unwrap();
        assert_eq!((r.t[at], y[at].abs()), (peak_t, peak.abs()));
    }
    // The sign changes, counted here with the same noise floor (1e-9 of the peak).
    let peak = r.tau1.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let signs: Vec<f64> = r.tau1.iter().filter(|v| v.abs() > 1e-9 * peak).map(|v| v.signum()).collect();
    let changes = signs.windows(2).filter(|w| w[0] != w[1]).count();
    assert!(changes > 0, "tau1 changes sign at the defaults");
    let said = match changes {
        1 => "tau1 once".to_string(),
        2 => "tau1 twice".to_string(),
        n => format!("tau1 {n} times"),
    };
    assert!(d.description.contains(&said), "{said} not in {}", d.description);
    assert!(d.label.starts_with("Joint torques against time"), "{}", d.label);
}

#[test]
fn the_hold_is_described_with_the_period_of_the_first_mode() {
    let r = run(&params_with(|p| p.dwell = 2.0));
    let period = std::f64::consts::TAU / r.omega[0];
    for panel in [RunPanel::Deflection, RunPanel::Modal] {
        let d = describe::run_description(&r, panel, &View::default()).unwrap();
        let said = numbers_after(&d.description, "oscillates with period");
        assert!((said[0] - period).abs() < 0.01 * period, "{panel}: {said:?} against 2 pi / omega1 = {period}");
        assert!(close(said[1], period), "the mode named: {}", d.description);
        assert!(d.description.contains("2π/ω1"), "{}", d.description);
    }
}

#[test]
fn the_warnings_spans_are_the_diagnostics_spans() {
    let r = run(&params_with(|p| {
        p.contact = Contact::Unilateral;
        p.path.preload_depth = -0.01;
    }));
    let lost: Vec<_> = r.diagnostics.warnings.iter().filter(|w| w.kind == WarningKind::ContactLost).collect();
    assert!(!lost.is_empty());
    let d = describe::run_description(&r, RunPanel::Force, &View::default()).unwrap();
    let said = numbers_after(&d.description, "contact lost");
    let skip = usize::from(lost.len() > 1); // "contact lost 3 times, first from ..."
    let (from, to) = (lost[0].from.unwrap(), lost[0].to.unwrap());
    assert!(close(said[skip], from) && close(said[skip + 1], to), "{said:?} against {from} to {to}");
}

/// The CSV's numbers: the header and one row of texts per sample.
fn csv_of(r: &Results) -> (Vec<String>, Vec<Vec<String>>) {
    let text = r.to_csv();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    (header, lines.map(|l| l.split(',').map(String::from).collect()).collect())
}

/// The value of column `name` at sample `i` of the CSV, read back.
fn cell(csv: &(Vec<String>, Vec<Vec<String>>), name: &str, i: usize) -> f64 {
    let k = csv.0.iter().position(|h| h == name).unwrap_or_else(|| panic!("no CSV column {name}"));
    csv.1[i][k].parse().unwrap()
}

/// The sample index of each row of a time table (its first column is t).
fn sample_indices(table: &DataTable, r: &Results) -> Vec<usize> {
    table.rows.iter().map(|row| r.t.iter().position(|t| Some(*t) == row[0]).expect("a sample time")).collect()
}

#[test]
fn the_tables_hold_the_csvs_numbers_at_evenly_spaced_samples() {
    let r = run(&params_with(|p| {
        p.replay = Replay::Flexible;
        p.dwell = 0.5;
    }));
    let csv = csv_of(&r);
    let n = r.t.len();
    let view = View { wrist: true, ..View::default() };
    for panel in [RunPanel::Torque, RunPanel::Force, RunPanel::FlexTorque, RunPanel::Deflection, RunPanel::Replay] {
        let table = describe::run_table(&r, panel, &view).unwrap();
        let at = sample_indices(&table, &r);
        assert_eq!((table.rows.len(), at[0], at[49]), (50, 0, n - 1), "{panel}");
        let step = (n - 1) as f64 / 49.0;
        assert!(at.windows(2).all(|w| ((w[1] - w[0]) as f64 - step).abs() < 1.0), "{panel}: {at:?}");
        for (row, &i) in table.rows.iter().zip(&at) {
            for (c, value) in table.columns.iter().zip(row) {
                let v = |name: &str| cell(&csv, name, i);
                let want = match c.name.as_str() {
                    "tau1 - tau1_rigid" => v("tau1") - v("tau1_rigid"),
                    "tau2 - tau2_rigid" => v("tau2") - v("tau2_rigid"),
                    "|wrist|" => libm::hypot(v("wrist_fx"), v("wrist_fy")),
                    "tip error |p_replay - p_plan|" => {
                        1e3 * libm::hypot(v("replay_tip_x") - v("tip_x"), v("replay_tip_y") - v("tip_y"))
                    }
                    name => v(name),
                };
                assert_eq!(value.map(f64::to_bits), Some(want.to_bits()), "{panel} {} at {i}", c.name);
            }
        }
    }
    // The modal part, from the mode shapes here: v_k(x) of docs/model.md §6 at x = l2/2.
    let table = describe::run_table(&r, RunPanel::Modal, &view).unwrap();
    let p = &r.params;
    for (row, i) in table.rows.iter().zip(sample_indices(&table, &r)) {
        let want: f64 = (1..=p.modes)
            .map(|k| flexarm::model::beam::mode_shape(k, 0.5 * p.l2, p.l2, p.rho2) * r.zeta[i][k - 1])
            .sum();
        assert!((row[1].unwrap() - want).abs() <= 1e-12 * want.abs().max(1e-9), "modal part at {i}");
    }
    // The beam at the cursor and the scene as one row.
    let view = View { time_index: 700, ..View::default() };
    let beam = describe::run_table(&r, RunPanel::Beam, &view).unwrap();
    assert_eq!(beam.rows.len(), r.beam_x.len().min(50));
    assert!(beam.rows.iter().all(|row| r.beam_x.iter().zip(&r.w[700]).any(|(x, w)| row == &[Some(*x), Some(*w)])));
    let scene = describe::run_table(&r, RunPanel::Scene, &view).unwrap();
    assert_eq!(scene.rows.len(), 1);
    for (c, value) in scene.columns.iter().zip(&scene.rows[0]) {
        assert_eq!(*value, Some(cell(&csv, &c.name, 700)), "{}", c.name);
    }
}

#[test]
fn the_readout_reads_the_series_at_the_cursor() {
    let r = run(&Params::default());
    let view = View { time_index: 1234, ..View::default() };
    let all = [RunPanel::Torque, RunPanel::Force, RunPanel::FlexTorque, RunPanel::Deflection, RunPanel::Beam];
    let text = describe::run_readout(&r, &all, &view).unwrap();
    let i = 1234;
    let said = |key: &str| numbers_after(&text, key)[0];
    assert!(close(said("t ="), r.t[i]), "{text}");
    assert!(close(said("tau1"), r.tau1[i]) && close(said("tau2"), r.tau2[i]), "{text}");
    assert!(close(said("fn"), r.f_normal[i]), "{text}");
    assert!(close(said("tau2 - tau2 rigid"), r.tau2[i] - r.tau2_rigid[i]), "{text}");
    assert!(close(said("tau1 - tau1 rigid"), r.tau1[i] - r.tau1_rigid[i]), "unmagnified: {text}");
    assert!(close(said("w(l2/2)"), 1e3 * r.w_mid[i]), "{text}");
    let motor = describe::run_readout(&r, &[RunPanel::Torque], &View { motor: true, ..view }).unwrap();
    assert!(close(numbers_after(&motor, "u1")[0], r.motor1[i]), "{motor}");
}

/// A description fit to read: a one-line label, at most 80 words, every number finite.
fn assert_readable(d: &Description, what: &str) {
    assert!(!d.label.is_empty() && !d.label.contains('\n'), "{what}: label {:?}", d.label);
    let words = word_count(&d.description);
    assert!((8..=80).contains(&words), "{what}: {words} words: {}", d.description);
    for bad in ["NaN", "inf", "undefined"] {
        assert!(!d.description.contains(bad) && !d.label.contains(bad), "{what}: {bad} in {}", d.description);
    }
}

/// Every chart of a run in every view: readable words, tables of at most 50 rows
/// with the first and the last sample, a readout.
fn check_run(r: &Results, what: &str) {
    let n = r.t.len();
    for (motor, wrist) in [(false, false), (true, true)] {
        let view = View { motor, wrist, time_index: n / 3, ..View::default() };
        for (panel, name) in RunPanel::ALL {
            if *panel == RunPanel::Replay && r.replay.is_none() {
                continue;
            }
            assert_readable(&describe::run_description(r, *panel, &view).unwrap(), &format!("{what} {name}"));
            let table = describe::run_table(r, *panel, &view).unwrap();
            assert!(table.rows.len() <= 50 && !table.rows.is_empty(), "{what} {name}");
            if !matches!(panel, RunPanel::Beam | RunPanel::Scene) {
                assert_eq!(table.rows[0][0], Some(r.t[0]));
                assert_eq!(table.rows.last().unwrap()[0], Some(r.t[n - 1]));
            }
        }
        let text = describe::run_readout(r, &[RunPanel::Torque, RunPanel::Force, RunPanel::Modal], &view).unwrap();
        assert!(text.starts_with("t = ") && !text.contains("NaN"), "{what}: {text}");
    }
}

#[test]
fn every_chart_of_every_preset_is_described_within_80_words() {
    for preset in PRESETS {
        let mut p = preset.params();
        p.steps = 500;
        p.dwell = 1.0;
        check_run(&run(&p), &preset.id());
    }
}

/// Every chart of 24 random runs: for the full suite only.
mod slow {
    use super::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]
        /// Random accepted params (the refused ones are skipped): no panic, nothing non-finite.
        #[test]
        fn any_accepted_params_are_described(
            steps in 4usize..300, modes in 1usize..6, dwell in prop_oneof![Just(0.0), 0.0f64..3.0],
            ks in 0.0f64..500.0, depth in -0.05f64..0.05, a in -2.0f64..2.0, duration in 0.05f64..10.0,
            unilateral in any::<bool>(), replay in 0usize..3, profile in 0usize..5, beam_points in 2usize..80,
        ) {
            let p = params_with(|p| {
                (p.steps, p.modes, p.dwell, p.ks, p.path.preload_depth, p.surface.a) = (steps, modes, dwell, ks, depth, a);
                (p.duration, p.beam_points) = (duration, beam_points);
                p.contact = if unilateral { Contact::Unilateral } else { Contact::Bilateral };
                p.replay = Replay::ALL[replay].0;
                p.surface.profile = SurfaceProfile::ALL[profile].0;
            });
            if let Ok(r) = simulate(&p) {
                check_run(&r, "random");
            }
        }
    }
}

#[test]
fn comparisons_name_the_variants_with_the_largest_and_smallest_peaks() {
    let runs: Vec<(&str, Results)> = SurfaceProfile::ALL
        .iter()
        .map(|(profile, name)| {
            (*name, run(&params_with(|p| (p.surface.profile, p.steps, p.replay) = (*profile, 400, Replay::Rigid))))
        })
        .collect();
    let variants: Vec<(&str, &Results)> = runs.iter().map(|(n, r)| (*n, r)).collect();
    let view = View { time_index: 200, ..View::default() };
    for (panel, name) in ComparePanel::ALL {
        let d = describe::comparison_description(&variants, "surface rotation profile", Some("sine"), *panel, &view)
            .unwrap();
        assert_readable(&d, name);
        let table = describe::comparison_table(&variants, Some("sine"), *panel, &view).unwrap();
        assert!(table.rows.len() <= 50, "{name}");
    }
    // Peak |tau1| of each variant, computed here: the largest and the smallest are named.
    let peak = |r: &Results| r.tau1.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let hi = variants.iter().max_by(|a, b| peak(a.1).total_cmp(&peak(b.1))).unwrap();
    let lo = variants.iter().min_by(|a, b| peak(a.1).total_cmp(&peak(b.1))).unwrap();
    let d = describe::comparison_description(&variants, "profile", None, ComparePanel::Torque, &view).unwrap();
    let said = format!("Peak |tau1|: largest {}, ", hi.0);
    assert!(
        d.description.contains(&said) && d.description.contains(&format!("smallest {}, ", lo.0)),
        "{}",
        d.description
    );
    assert!(close(numbers_after(&d.description, &said)[0], peak(hi.1)), "{}", d.description);
    let text = describe::comparison_readout(&variants, &[ComparePanel::Torque, ComparePanel::Force], &view).unwrap();
    assert!(close(numbers_after(&text, "stationary")[0], runs[0].1.tau1[200]), "{text}");
}

#[test]
fn sweeps_are_described_with_their_trend_and_their_gaps() {
    let base = params_with(|p| p.steps = 200);
    let request = flexarm::SweepRequest { key: "steps".to_string(), from: 2.0, to: 40.0, n: 6, log: false };
    let rows = flexarm::sweep(&base, &request).unwrap();
    assert!(rows[0].error.is_some(), "steps = 2 is refused");
    let axis = SweepAxis { name: "Time steps N", unit: "", log: false, current: Some(200.0), l2: vec![0.75; 6] };
    for (panel, name) in SweepPanel::ALL {
        if *panel == SweepPanel::Replay {
            continue;
        }
        let d = describe::sweep_description(*panel, &rows, &axis);
        assert_readable(&d, name);
        assert!(d.description.contains("Refused, so gaps: 2"), "{}", d.description);
        let table = describe::sweep_table(*panel, &rows, &axis);
        assert_eq!(table.rows.len(), rows.len());
        assert_eq!(table.rows[0][1], None, "a refused value is a gap");
    }
    let ks = flexarm::SweepRequest { key: "ks".to_string(), from: 1.0, to: 100.0, n: 5, log: true };
    let rows = flexarm::sweep(&base, &ks).unwrap();
    let axis = SweepAxis { name: "Contact stiffness ks", unit: "N/m", log: true, current: None, l2: vec![0.75; 5] };
    let d = describe::sweep_description(SweepPanel::Force, &rows, &axis);
    let (first, last) = (rows[0].peak_fn.unwrap(), rows[4].peak_fn.unwrap());
    assert!(last > first && d.description.contains("peak fn rises from"), "{}", d.description);
    assert!(close(numbers_after(&d.description, "rises from")[2], last), "{}", d.description);
    let table = describe::sweep_table(SweepPanel::Force, &rows, &axis);
    assert!(rows.iter().zip(&table.rows).all(|(r, t)| t == &vec![Some(r.value), r.peak_fn]));
}

/// (x, y) of every `<text>` whose content is `label`, and of every circle of radius `radius`.
fn texts(doc: &roxmltree::Document, label: &str) -> Vec<(f64, f64)> {
    let at = |n: &roxmltree::Node, k: &str| n.attribute(k).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN);
    doc.descendants()
        .filter(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some(label))
        .map(|n| (at(&n, "x"), at(&n, "y")))
        .collect()
}

fn circles(doc: &roxmltree::Document, radius: &str, fill: &str) -> Vec<(f64, f64)> {
    let at = |n: &roxmltree::Node, k: &str| n.attribute(k).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN);
    doc.descendants()
        .filter(|n| n.has_tag_name("circle") && n.attribute("r") == Some(radius) && n.attribute("fill") == Some(fill))
        .map(|n| (at(&n, "cx"), at(&n, "cy")))
        .collect()
}

const DIAGRAM: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/diagram.svg");

#[test]
fn the_diagram_is_valid_svg_with_each_label_at_what_it_names() {
    let r = run(&Params::default());
    let svg = flexarm::plot::diagram::diagram_svg(&r).unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("well-formed XML");
    assert!(doc.root_element().has_tag_name("svg"));
    for label in ["θ1", "θ2", "C", "α", "u", "n̂", "p", "r", "g", "l1", "l2", "X", "Y"] {
        assert_eq!(texts(&doc, label).len(), 1, "the label {label}");
    }
    assert!(svg.contains("w(x) ×"), "the deflection's label");
    // The pixel map from two points drawn as dots: the base (0, 0) and the tip p.
    let i = flexarm::plot::diagram::diagram_sample(&r);
    let base = circles(&doc, "9", "#222222")[0];
    let tip_px = circles(&doc, "7", "#D55E00")[0];
    let tip = (r.tip_x[i], r.tip_y[i]);
    let scale = (tip_px.0 - base.0) / tip.0;
    assert!((base.1 - tip_px.1 - scale * tip.1).abs() < 1.5, "equal axes, y up");
    let px = |(x, y): (f64, f64)| (base.0 + scale * x, base.1 - scale * y);
    let near = |a: (f64, f64), b: (f64, f64), d: f64| libm::hypot(a.0 - b.0, a.1 - b.1) <= d;
    let closest = px((r.contact_x[i], r.contact_y[i]));
    assert!(circles(&doc, "5", "#009E73").iter().any(|c| near(*c, closest, 1.5)), "r is drawn at the closest point");
    let pivot = px((r.params.surface.pivot[0], r.params.surface.pivot[1]));
    let joint = px((r.params.l1 * libm::cos(r.theta1[i]), r.params.l1 * libm::sin(r.theta1[i])));
    for (label, point, within) in [
        ("r", closest, 40.0),
        ("p", px(tip), 40.0),
        ("C", pivot, 50.0),
        ("θ1", base, 0.25 * scale),
        ("θ2", joint, 0.35 * scale),
    ] {
        let at = texts(&doc, label)[0];
        assert!(near(at, point, within), "{label} at {at:?}, its point at {point:?}");
    }
    // The gap's label lies between p and r.
    let g = texts(&doc, "g")[0];
    let mid = ((closest.0 + px(tip).0) / 2.0, (closest.1 + px(tip).1) / 2.0);
    assert!(near(g, mid, 40.0), "g at {g:?}, the gap's middle at {mid:?}");
}

#[test]
fn the_checked_in_diagram_is_a_fresh_rendering() {
    let fresh = flexarm::plot::diagram::diagram_svg(&run(&Params::default())).unwrap();
    let checked_in = std::fs::read_to_string(DIAGRAM).expect("docs/diagram.svg exists");
    assert!(
        checked_in == fresh,
        "docs/diagram.svg differs from a fresh rendering: regenerate it with \
         `cargo test --test plot -- --ignored write_the_diagram`"
    );
}

#[test]
fn the_checked_in_diagram_needs_nothing_the_pages_policy_refuses() {
    // The page inserts docs/diagram.svg as SVG elements under its CSP (style-src 'self',
    // no inline script): presentation attributes only, nothing to run or fetch.
    let text = std::fs::read_to_string(DIAGRAM).expect("docs/diagram.svg exists");
    let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
    for node in doc.descendants().filter(|n| n.is_element()) {
        let tag = node.tag_name().name();
        assert!(!["style", "script", "foreignObject", "image", "use", "a"].contains(&tag), "a <{tag}> element");
        for a in node.attributes() {
            let name = a.name();
            assert!(name != "style" && !name.starts_with("on") && name != "href", "<{tag} {name}=...>");
        }
    }
    assert!(doc.descendants().filter(|n| n.has_tag_name("text")).count() >= 13, "the labels are there");
}

#[test]
#[ignore = "writes docs/diagram.svg"]
fn write_the_diagram() {
    let fresh = flexarm::plot::diagram::diagram_svg(&run(&Params::default())).unwrap();
    std::fs::write(DIAGRAM, fresh).unwrap();
}
