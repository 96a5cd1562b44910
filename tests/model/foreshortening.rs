//! The foreshortening of docs/model.md §10.7, delta = 1/2 int_0^l2 w'^2 dx at its
//! largest over the run: against a cubic spline through the output grid of w, against
//! the closed forms of the slope integrals and of the static shape w = h f, its
//! scaling with max|w|^2, the figures docs/model.md and README.md quote, and where it
//! is shown (sweep row and CSV, the sweep's deflection chart, the CSV's header, the
//! large-deflection warning).

use std::f64::consts::PI;

use flexarm::model::beam::Beam;
use flexarm::model::params::{Replay, SurfaceProfile};
use flexarm::model::spec::MAX_BEAM_POINTS;
use flexarm::model::sweep::{sweep_csv, SWEEP_COLUMNS, SWEEP_FIGURES};
use flexarm::model::WarningKind;
use flexarm::plot::sweep::{sweep_charts, SweepAxis, SweepPanel};
use flexarm::{simulate, sweep, Params, SweepRequest};

/// The squared slope of the not-a-knot cubic spline through (x_i, y_i) on a uniform
/// grid, integrated over the whole grid. With moments M_i = s''(x_i), the spline's rows
/// are M_{i-1} + 4 M_i + M_{i+1} = 6 (y_{i-1} - 2 y_i + y_{i+1}) / h^2, i = 1..m-2, and
/// not-a-knot (s''' continuous at x_1 and x_{m-2}) is M_0 = 2 M_1 - M_2 on a uniform
/// grid, which turns row 1 into 6 M_1 = rhs_1 (and likewise row m-2); the rows between
/// are solved by the Thomas algorithm. On each interval s' is a quadratic, so the
/// 3-point Gauss-Legendre rule integrates s'^2 exactly.
fn spline_slope_energy(xs: &[f64], ys: &[f64]) -> f64 {
    let m = xs.len();
    assert!(m >= 6);
    let h = xs[1] - xs[0];
    let rhs: Vec<f64> = (0..m)
        .map(|i| if i == 0 || i == m - 1 { 0.0 } else { 6.0 * (ys[i - 1] - 2.0 * ys[i] + ys[i + 1]) / (h * h) })
        .collect();
    let mut moments = vec![0.0; m];
    moments[1] = rhs[1] / 6.0;
    moments[m - 2] = rhs[m - 2] / 6.0;
    // Rows 2..m-3: M_{i-1} + 4 M_i + M_{i+1} = rhs_i with M_1 and M_{m-2} known.
    let (first, last) = (2, m - 3);
    let mut diag = vec![4.0; m];
    let mut b = rhs.clone();
    b[first] -= moments[1];
    b[last] -= moments[m - 2];
    for i in first + 1..=last {
        let factor = 1.0 / diag[i - 1];
        diag[i] -= factor;
        b[i] -= factor * b[i - 1];
    }
    moments[last] = b[last] / diag[last];
    for i in (first..last).rev() {
        moments[i] = (b[i] - moments[i + 1]) / diag[i];
    }
    moments[0] = 2.0 * moments[1] - moments[2];
    moments[m - 1] = 2.0 * moments[m - 2] - moments[m - 3];
    let nodes = [(-(0.6f64.sqrt()), 5.0 / 9.0), (0.0, 8.0 / 9.0), (0.6f64.sqrt(), 5.0 / 9.0)];
    let mut sum = 0.0;
    for i in 0..m - 1 {
        let (a, b) = (moments[i], moments[i + 1]);
        let chord = (ys[i + 1] - ys[i]) / h - (b - a) * h / 6.0;
        for (node, weight) in nodes {
            let x = 0.5 * h * (node + 1.0);
            let slope = -a * (h - x) * (h - x) / (2.0 * h) + b * x * x / (2.0 * h) + chord;
            sum += 0.5 * h * weight * slope * slope;
        }
    }
    sum
}

/// max over the samples of 1/2 int (spline through w(., t_i))'^2.
fn spline_foreshortening(r: &flexarm::Results) -> f64 {
    r.w.rows().map(|row| 0.5 * spline_slope_energy(&r.beam_x, row)).fold(0.0, f64::max)
}

#[test]
fn the_spline_through_w_gives_the_same_foreshortening() {
    let dense = Params { beam_points: MAX_BEAM_POINTS, ..Params::default() };
    let cases = [
        ("defaults", dense.clone()),
        ("8 modes and a 1 s hold", Params { modes: 8, dwell: 1.0, ..dense.clone() }),
        (
            "soft, gaussian surface",
            Params {
                ei2: 0.6,
                surface: flexarm::model::SurfaceParams { profile: SurfaceProfile::Gaussian, ..dense.surface.clone() },
                ..dense.clone()
            },
        ),
    ];
    for (name, p) in cases {
        let r = simulate(&p).unwrap();
        let (got, want) = (r.diagnostics.foreshortening, spline_foreshortening(&r));
        let error = (got - want).abs() / want;
        eprintln!("{name}: {got} m, spline {want} m, relative {error:.1e}");
        assert!(error < 1e-4, "{name}: {got} against {want}");
        assert_eq!(r.diagnostics.foreshortening_over_l2, got / p.l2);
    }
}

/// v_k = sqrt(2 / (rho l)) sin(beta_k x), beta_k = k pi / l, h' = -l/3 + x - x^2/(2 l),
/// q' = -l/6 + x^2/(2 l), sgn = (-1)^k. By parts (the boundary terms vanish with
/// sin(k pi) = 0) with h'' = 1 - x/l, q'' = x/l and int_0^l sin(beta x) = (1 - sgn)/beta,
/// int_0^l x sin(beta x) = -sgn l/beta (§6's closed forms): int cos(beta x) h' = -1/beta^2,
/// int cos(beta x) q' = sgn/beta^2, so int v_j' v_k' = beta_k^2 / rho delta_jk,
/// int v_k' h' = -sqrt(2/(rho l)) / beta_k, int v_k' q' = sgn sqrt(2/(rho l)) / beta_k;
/// and int h'^2 = int q'^2 = l^3/45, int h' q' = 7 l^3/360.
#[test]
fn the_slope_integrals_match_their_closed_forms() {
    let (l, rho) = (0.75, 0.27);
    let mut worst = 0.0f64;
    for n in [1, 3, 8, 20] {
        let beam = Beam::new(l, rho, 2.4507, n);
        let amp = (2.0 / (rho * l)).sqrt();
        let beta = |k: usize| (k + 1) as f64 * PI / l;
        let sgn = |k: usize| if (k + 1) % 2 == 0 { 1.0 } else { -1.0 };
        let want = |i: usize, j: usize| match (i.min(j), i.max(j)) {
            (a, b) if b < n => {
                if a == b {
                    beta(a) * beta(a) / rho
                } else {
                    0.0
                }
            }
            (a, b) if a < n && b == n => -amp / beta(a),
            (a, _) if a < n => sgn(a) * amp / beta(a),
            (a, b) if a == b => l * l * l / 45.0,
            _ => 7.0 * l * l * l / 360.0,
        };
        // Each entry relative to the Cauchy-Schwarz scale sqrt(S_ii S_jj) of its row and column.
        for i in 0..n + 2 {
            for j in 0..n + 2 {
                let (got, scale) = (beam.slope_gram[(i, j)], (want(i, i) * want(j, j)).sqrt());
                worst = worst.max((got - want(i, j)).abs() / scale);
                assert!((got - want(i, j)).abs() < 1e-12 * scale, "n {n} ({i}, {j}): {got}");
            }
        }
        // One sine mode alone: delta = zeta^2 beta^2 / (2 rho).
        let mut c = vec![0.0; n + 2];
        c[n - 1] = 0.01;
        let single = 0.01f64.powi(2) * beta(n - 1).powi(2) / (2.0 * rho);
        assert!((beam.foreshortening(&c) - single).abs() < 1e-12 * single);
    }
    eprintln!("slope integrals: worst {worst:.1e} of sqrt(S_ii S_jj)");
}

/// Held still against the surface the beam takes its static shape w = h f (zeta = 0,
/// tests/model/statics.rs), so delta = f^2/2 int h'^2 = f^2 l2^3 / 90, with f = -tau2 / EI and
/// tau2 the torque of the contact force at the tip.
#[test]
fn the_static_shape_shortens_the_chord_by_f_squared_l2_cubed_over_90() {
    let mut p = Params::default();
    p.surface.profile = SurfaceProfile::Stationary;
    (p.path.u_start, p.path.u_end, p.ks) = (0.1, 0.1, 40.0);
    let r = simulate(&p).unwrap();
    let t2 = r.theta2[0];
    let f = -p.l2 * (-t2.sin() * r.fx[0] + t2.cos() * r.fy[0]) / p.ei2;
    let want = f * f * p.l2.powi(3) / 90.0;
    let got = r.diagnostics.foreshortening;
    eprintln!("static shape: {got} m against {want} m, relative {:.1e}", (got - want).abs() / want);
    assert!((got - want).abs() < 1e-12 * want, "{got} against {want}");
}

/// For w = A h the ratio delta / max|w|^2 is (l2^3/90) / (l2^2/(9 sqrt 3))^2 = 2.7 / l2
/// (max|h| = l2^2/(9 sqrt 3), at x = (1 - 1/sqrt 3) l2); q, h mirrored, gives the same.
/// A run's w is h f plus q p_tip plus the modal part, so the ratio departs from
/// 2.7 / l2 only as far as their mixture changes the shape: measured 3.8e-6 at the
/// defaults to 2.0e-5 at ei2 = 0.3 (the motion is less quasi-static beside a lower
/// omega_1). The bound 1e-4 is five times the largest; another shape moves the ratio
/// by far more (a half sine alone gives pi^2 / (4 l2), 9 % below).
#[test]
fn the_foreshortening_grows_as_max_w_squared() {
    let l2 = Params::default().l2;
    for ei2 in [2.4507, 1.2, 0.6, 0.3] {
        let d = simulate(&Params { ei2, ..Params::default() }).unwrap().diagnostics;
        let ratio = d.foreshortening / (d.max_abs_w * d.max_abs_w);
        let departure = (ratio * l2 / 2.7 - 1.0).abs();
        eprintln!("ei2 = {ei2}: delta / max|w|^2 = {ratio} 1/m, {departure:.1e} from 2.7 / l2");
        assert!(departure < 1e-4, "ei2 = {ei2}: {ratio}");
    }
}

/// The figures of docs/model.md §10.7 and README.md, to the digits they are quoted with.
#[test]
fn the_quoted_figures_are_the_solvers() {
    let run = |ei2: f64| simulate(&Params { ei2, ..Params::default() }).unwrap().diagnostics;
    let quoted = [(2.4507, "1.118", "2.35"), (1.2, "4.66", "4.80"), (0.6, "18.7", "9.60"), (0.3, "74.6", "19.2")];
    for (ei2, mm, percent) in quoted {
        let d = run(ei2);
        let digits = |s: &str| s.split('.').nth(1).map_or(0, str::len);
        assert_eq!(format!("{:.*}", digits(mm), 1e3 * d.foreshortening), mm, "ei2 = {ei2}");
        assert_eq!(format!("{:.*}", digits(percent), 100.0 * d.max_abs_w_over_l2), percent, "ei2 = {ei2}");
    }
    // README: "up to 1.12 mm" at the defaults; §10.7: 0.15 % of l2, 1.1 mm, more than a
    // hundred times the replay's tip error.
    let defaults = run(2.4507);
    assert_eq!(format!("{:.2}", 1e3 * defaults.foreshortening), "1.12");
    assert_eq!(format!("{:.1}", 1e3 * defaults.foreshortening), "1.1");
    assert_eq!(format!("{:.2}", 100.0 * defaults.foreshortening_over_l2), "0.15");
    let replayed = simulate(&Params { replay: Replay::Flexible, ..Params::default() }).unwrap().diagnostics;
    let tip_error = replayed.replay.unwrap().replay_tip_error;
    eprintln!("foreshortening / replay tip error = {}", defaults.foreshortening / tip_error);
    assert!(defaults.foreshortening > 100.0 * tip_error);
    // The threshold of the large-deflection warning, max|w|/l2 = 5 %: w goes nearly
    // as 1/EI, so the secant on ln EI against ln max|w|/l2 finds its EI in a few runs.
    let (mut a, mut b) = (2.4507f64, 1.2f64);
    let (mut ra, mut rb) = (run(a).max_abs_w_over_l2, run(b).max_abs_w_over_l2);
    for _ in 0..8 {
        let next = (a.ln() + (0.05f64.ln() - ra.ln()) * (b.ln() - a.ln()) / (rb.ln() - ra.ln())).exp();
        (a, ra) = (b, rb);
        (b, rb) = (next, run(next).max_abs_w_over_l2);
        if (rb - 0.05).abs() < 1e-12 {
            break;
        }
    }
    assert!((rb - 0.05).abs() < 1e-9, "{rb}");
    let at_threshold = run(b);
    eprintln!("max|w|/l2 = 5 % at ei2 = {b}: {} mm", 1e3 * at_threshold.foreshortening);
    assert_eq!(format!("{b:.3}"), "1.152");
    assert_eq!(format!("{:.2}", 1e3 * at_threshold.foreshortening), "5.06");
}

#[test]
fn the_sweep_row_its_csv_and_the_deflection_chart_carry_it() {
    let base = Params { steps: 400, ..Params::default() };
    let req = SweepRequest { key: "ei2".into(), from: 0.6, to: 2.4, n: 3, log: false };
    let rows = sweep(&base, &req).unwrap();
    let csv = sweep_csv(&rows);
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(header, &SWEEP_COLUMNS[..SWEEP_COLUMNS.len() - 1]);
    let column = header.iter().position(|c| *c == "foreshortening").unwrap();
    assert_eq!(header[column - 1], "max_abs_w_over_l2");
    let axis = SweepAxis { name: "EI", unit: "N m^2", log: false, current: None, l2: vec![base.l2; rows.len()] };
    let chart = &sweep_charts(SweepPanel::Deflection, &rows, &axis)[0];
    assert_eq!(chart.y.label(), "% of l2");
    // Named as the CSV's figure is (its label in SWEEP_FIGURES), per l2 as drawn.
    let label = SWEEP_FIGURES.iter().find(|f| f.key == "foreshortening").unwrap().label;
    let line = chart.lines.iter().find(|l| l.name == format!("{label} / l2")).unwrap();
    assert_eq!((line.unit, line.label.as_str()), ("% of l2", line.name.as_str()));
    for ((row, line_csv), (x, y)) in rows.iter().zip(csv.lines().skip(1)).zip(&line.points) {
        let d = simulate(&Params { ei2: row.value, ..base.clone() }).unwrap().diagnostics;
        assert_eq!(row.foreshortening, Some(d.foreshortening));
        assert_eq!(line_csv.split(',').nth(column).unwrap().parse::<f64>().unwrap(), d.foreshortening);
        assert_eq!((*x, *y), (row.value, 100.0 * d.foreshortening / base.l2));
    }
    let json = serde_json::to_value(&rows[0]).unwrap();
    assert_eq!(json["foreshortening"].as_f64(), rows[0].foreshortening);
}

#[test]
fn the_csv_header_and_the_large_deflection_warning_name_it() {
    let r = simulate(&Params { ei2: 0.6, ..Params::default() }).unwrap();
    let d = &r.diagnostics;
    let line =
        format!("# foreshortening = {} m; foreshortening_over_l2 = {}\n", d.foreshortening, d.foreshortening_over_l2);
    assert!(r.to_csv().contains(&line));
    let warning = d.warnings.iter().find(|w| w.kind == WarningKind::LargeDeflection).unwrap();
    assert!(warning.text.starts_with("max |w|/l2 = 9.6 % exceeds 5 %"), "{}", warning.text);
    let shortening = format!("an inextensible beam's chord would shorten by {:.1} mm", 1e3 * d.foreshortening);
    assert!(warning.text.contains(&shortening), "{}", warning.text);
    assert!(warning.text.contains("18.7 mm"));
}
