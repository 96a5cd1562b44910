//! Sweeps (docs/model.md §10.6): each row equals the figures of a single run at its
//! value, computed here from that run's series (the torque peaks without the stop's
//! sample when a hold follows, §6.1); the values are spaced as specified;
//! refused values keep their row; the rows do not depend on the thread count; the
//! command line writes the library's rows.

use crate::common::peak;
use std::process::Command;

use flexarm::model::sweep::{sweep_csv, sweep_values, SweepRow};
use flexarm::{simulate, sweep, Params, SweepRequest};
use proptest::prelude::*;

fn request(key: &str, from: f64, to: f64, n: usize, log: bool) -> SweepRequest {
    SweepRequest { key: key.to_string(), from, to, n, log }
}

/// The row's figures, recomputed from a single run's series: the torque peaks over
/// i = 0..steps-1 when the run holds more than steps + 1 samples (a hold follows),
/// over every sample otherwise; the peak normal force over every sample.
fn check_row(row: &SweepRow, p: &Params) {
    let r = simulate(p).unwrap();
    let d = &r.diagnostics;
    let end = if r.t.len() > p.steps + 1 { p.steps } else { r.t.len() };
    let diff = |a: &[f64], b: &[f64]| a[..end].iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let motion = |v: &[f64]| peak(&v[..end]);
    let max_fn = r.f_normal.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(row.error, None);
    assert_eq!(row.peak_abs_tau1, Some(motion(&r.tau1)));
    assert_eq!(row.peak_abs_tau2, Some(motion(&r.tau2)));
    assert_eq!(row.peak_abs_motor1, Some(motion(&r.motor1)));
    assert_eq!(row.peak_abs_motor2, Some(motion(&r.motor2)));
    assert_eq!(row.peak_fn, Some(max_fn));
    assert_eq!(row.peak_abs_flex_tau1, Some(diff(&r.tau1, &r.tau1_rigid)));
    assert_eq!(row.peak_abs_flex_tau2, Some(diff(&r.tau2, &r.tau2_rigid)));
    assert_eq!(row.max_abs_w_over_l2, Some(d.max_abs_w_over_l2));
    assert_eq!(row.foreshortening, Some(d.foreshortening));
    assert_eq!(row.peak_penetration, Some(d.peak_penetration));
    assert_eq!(row.residual_vibration, d.residual_vibration);
    assert_eq!(row.motor_energy, Some(d.motor_energy));
    assert_eq!(row.mode_change, d.mode_change);
    let mut kinds: Vec<_> = d.warnings.iter().map(|w| w.kind).collect();
    kinds.dedup();
    assert_eq!(row.warning_kinds.as_ref(), Some(&kinds));
}

#[test]
fn each_row_is_a_single_run_at_its_value() {
    let base = Params { steps: 400, dwell: 0.5, ..Params::default() };
    let rows = sweep(&base, &request("ks", 0.0, 60.0, 4, false)).unwrap();
    let values: Vec<f64> = rows.iter().map(|r| r.value).collect();
    assert_eq!(values, [0.0, 20.0, 40.0, 60.0]);
    for row in &rows {
        check_row(row, &Params { ks: row.value, ..base.clone() });
    }
    // Large ks bends the beam beyond 5 %: the kind is listed.
    assert!(rows[3].warning_kinds.as_ref().unwrap().contains(&flexarm::model::WarningKind::LargeDeflection));
    // Without a hold the peaks are over every sample, the last included.
    let still = Params { dwell: 0.0, ..base.clone() };
    for row in sweep(&still, &request("duration", 0.5, 2.0, 2, false)).unwrap() {
        check_row(&row, &Params { duration: row.value, ..still.clone() });
    }
}

/// T = 0.5 s with a 1 s hold, 3 modes: the stop's sample of tau2 is a spike of about
/// 0.1 N m s / dt (docs/model.md §6.1), 806 N m at 4000 steps, while the motion's own
/// peak |tau2| is 5.04 N m. The sweep's rows leave the spike out.
#[test]
fn a_sweep_with_a_hold_gives_its_torque_peaks_without_the_stops_sample() {
    let base = Params { duration: 0.5, dwell: 1.0, ..Params::default() };
    let rows = sweep(&base, &request("steps", 1000.0, 4000.0, 2, false)).unwrap();
    for row in &rows {
        let p = Params { steps: row.value as usize, ..base.clone() };
        check_row(row, &p);
        let r = simulate(&p).unwrap();
        let spike = r.tau2[p.steps].abs();
        assert!(spike > 150.0, "{}: the stop's sample {spike} N m", row.value);
        let tau2 = row.peak_abs_tau2.unwrap();
        assert!((tau2 - 5.04).abs() < 0.01, "{}: peak |tau2| {tau2} N m, the motion's 5.04", row.value);
        assert!(row.peak_abs_flex_tau2.unwrap() < 10.0 && row.peak_abs_motor2 == row.peak_abs_tau2);
    }
}

#[test]
fn values_are_spaced_linearly_or_logarithmically_and_counts_are_rounded() {
    let (_, v) = sweep_values(&request("ks", 1.0, 1000.0, 4, true)).unwrap();
    for (got, want) in v.iter().zip([1.0, 10.0, 100.0, 1000.0]) {
        assert!((got - want).abs() <= 1e-12 * want, "{v:?}");
    }
    let (_, v) = sweep_values(&request("steps", 100.0, 200.0, 4, false)).unwrap();
    assert_eq!(v, [100.0, 133.0, 167.0, 200.0]);
    let (_, v) = sweep_values(&request("surface.pivot[0]", -1.0, 1.0, 3, false)).unwrap();
    assert_eq!(v, [-1.0, 0.0, 1.0]);
    let rows = sweep(&Params { steps: 50, ..Params::default() }, &request("modes", 1.0, 2.0, 3, false)).unwrap();
    assert_eq!(rows.iter().map(|r| r.value).collect::<Vec<_>>(), [1.0, 2.0, 2.0]);
    assert_eq!((rows[0].mode_change, rows[1].mode_change.is_some()), (None, true));
}

/// Ends whose difference or ratio leaves the finite normal numbers must not give `inf`
/// values (or, from an underflowed ratio, run ks = 0). Each
/// value is checked against the closed form in logarithms (or halves), computed here
/// independently.
#[test]
fn extreme_ends_give_finite_values_where_the_formula_would_overflow_or_underflow() {
    let cases: [(&str, f64, f64, usize, bool); 6] = [
        ("gyration_radius", 1e-320, 1.0, 3, true),
        ("ks", 5e-324, 1.0, 3, true),
        ("ks", 1e-320, 1e-10, 3, true),
        ("ks", 1e-300, 1e300, 4, true),
        ("ks", 1e6, 5e-324, 3, true),
        ("ks", -f64::MAX, f64::MAX, 5, false),
    ];
    for (key, from, to, n, log) in cases {
        let (_, v) = sweep_values(&request(key, from, to, n, log)).unwrap();
        assert_eq!((v[0], v[n - 1]), (from, to), "{key} {from} {to}: {v:?}");
        for (i, &got) in v.iter().enumerate() {
            let s = i as f64 / (n - 1) as f64;
            let want = if log {
                (from.ln() * (1.0 - s) + to.ln() * s).exp()
            } else {
                from / 2.0 * (1.0 - s) * 2.0 + to / 2.0 * s * 2.0
            };
            assert!(got.is_finite() && got != 0.0 || want == 0.0, "{key} {from} {to}: {v:?}");
            assert!(
                (got - want).abs() <= 1e-9 * want.abs().max(f64::MIN_POSITIVE),
                "{key} {from} {to}: {got} against {want}"
            );
        }
    }
    // The middle of 1e6 .. 5e-324 is their geometric mean, about 2.2e-159, not 0.
    let (_, v) = sweep_values(&request("ks", 1e6, 5e-324, 3, true)).unwrap();
    assert!((v[1] / (1e6f64.sqrt() * 5e-324f64.sqrt()) - 1.0).abs() < 1e-9, "{v:?}");
    let csv =
        sweep_csv(&sweep(&Params { steps: 20, ..Params::default() }, &request("ks", 1e-300, 1e300, 4, true)).unwrap());
    assert!(!csv.contains("inf") && !csv.contains("NaN"), "{csv}");
}

#[test]
fn a_refused_value_keeps_its_row_and_the_sweep_goes_on() {
    let rows = sweep(&Params { steps: 100, ..Params::default() }, &request("path.u_end", 0.3, 1.5, 3, false)).unwrap();
    assert_eq!(rows.len(), 3);
    assert!(rows[0].error.is_none() && rows[1].error.is_none());
    let refused = &rows[2];
    assert!(refused.error.as_deref().unwrap().contains("out of reach"), "{refused:?}");
    assert!(refused.peak_abs_tau1.is_none() && refused.warning_kinds.is_none() && refused.motor_energy.is_none());
    let csv = sweep_csv(&rows);
    let last = csv.lines().last().unwrap();
    assert!(last.starts_with("1.5,\"the planned end point") && last.ends_with(",,,,,,,,,,,,,"), "{last}");
}

#[test]
fn the_rows_do_not_depend_on_the_thread_count() {
    let base = Params { steps: 200, ..Params::default() };
    let req = request("ei2", 0.5, 5.0, 9, true);
    let many = sweep(&base, &req).unwrap();
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap().install(|| sweep(&base, &req).unwrap());
    assert_eq!(many, one);
}

#[test]
fn the_command_line_writes_the_librarys_rows_in_csv_and_json() {
    let run = |format: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_flexarm"))
            .args(["sweep", "--param", "duration", "--from", "2", "--to", "6", "--n", "3", "--set", "steps=300"])
            .args(["--set", "dwell=0.5", "--format", format])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap()
    };
    let base = Params { steps: 300, dwell: 0.5, ..Params::default() };
    let rows = sweep(&base, &request("duration", 2.0, 6.0, 3, false)).unwrap();
    assert_eq!(run("csv"), sweep_csv(&rows));
    let parsed: Vec<SweepRow> = serde_json::from_str(&run("json")).unwrap();
    assert_eq!(parsed, rows);
    let header = run("csv").lines().next().unwrap().to_string();
    assert_eq!(header, "value,error,peak_abs_tau1,peak_abs_tau2,peak_abs_motor1,peak_abs_motor2,peak_fn,peak_abs_flex_tau1,peak_abs_flex_tau2,max_abs_w_over_l2,foreshortening,peak_penetration,residual_vibration,motor_energy,mode_change,warning_kinds");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, failure_persistence: None, ..ProptestConfig::default() })]

    /// Random sweeps over random numeric parameters never panic; every row is either a
    /// refusal with a message or finite figures.
    #[test]
    fn random_sweeps_give_a_row_per_value(
        index in 0usize..28,
        a in -2.0f64..3.0,
        b in -2.0f64..3.0,
        n in 2usize..5,
        log in any::<bool>(),
        dwell in prop_oneof![Just(0.0), 0.0f64..1.0],
    ) {
        let numeric: Vec<_> = flexarm::model::spec::PARAMS.iter().filter(|s| s.is_numeric()).collect();
        let spec = numeric[index % numeric.len()];
        let base = Params { steps: 60, dwell, ..Params::default() };
        let req = request(spec.key, a, b, n, log);
        match sweep(&base, &req) {
            Ok(rows) => {
                prop_assert_eq!(rows.len(), n);
                for row in rows {
                    match &row.error {
                        Some(e) => prop_assert!(!e.is_empty() && row.peak_abs_tau1.is_none()),
                        None => prop_assert!([row.peak_abs_tau1, row.motor_energy, row.max_abs_w_over_l2]
                            .iter().all(|v| v.is_some_and(f64::is_finite))),
                    }
                }
            }
            Err(e) => prop_assert!(e.param() == "to" || e.param() == "log", "{}", e),
        }
    }
}
