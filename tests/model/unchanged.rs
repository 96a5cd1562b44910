//! What docs/model.md §10 adds leaves the results of §1 to §9 alone: with dwell = 0
//! every series of the default run and of two paper cases equals, bit for bit, the
//! reference digests (`reference_digests.json`: SHA-256 of each series' IEEE-754 bits,
//! made by `flexarm simulate` before the hold and its checks existed, as its
//! `made_by` says); with dwell = 0 every sweep row equals, bit for bit, the rows
//! `flexarm sweep` wrote before the peak figures left out the stop's sample of a run
//! with a hold (`reference_sweep_rows.json`, docs/model.md §6.1); and with a hold every
//! sample before the stop equals the run without it.

use crate::common::flexarm;
use flexarm::{simulate, Params};
use serde_json::Value;
use sha2::{Digest, Sha256};

/// The series the exact oscillator step (docs/model.md §6, "Duhamel") feeds: its
/// rewrite for accuracy at small omega dt changes their last bits, so these are
/// compared to 1e-12 of their largest magnitude instead of bit for bit.
const FROM_THE_OSCILLATOR: [&str; 7] = ["tau1", "tau2", "motor1", "motor2", "w_mid", "w", "zeta"];

fn reference() -> Value {
    serde_json::from_str(include_str!("reference_digests.json")).unwrap()
}

/// Every series of a result as flat numbers, by name (in_contact as 1 or 0).
fn series(r: &flexarm::Results) -> Vec<(String, Vec<f64>)> {
    let mut out: Vec<(String, Vec<f64>)> =
        r.columns().into_iter().map(|(c, values)| (c.name.to_string(), values.into_owned())).collect();
    out.push(("beam_x".into(), r.beam_x.clone()));
    out.push(("w".into(), r.w.as_slice().to_vec()));
    out.push(("zeta".into(), r.zeta.as_slice().to_vec()));
    out.push(("omega".into(), r.omega.clone()));
    out
}

fn digest(name: &str, values: &[f64]) -> String {
    let mut hash = Sha256::new();
    for v in values {
        if name == "in_contact" {
            hash.update([*v as u8]);
        } else {
            hash.update(v.to_le_bytes());
        }
    }
    hash.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

#[test]
fn with_no_hold_every_series_equals_its_reference_digest() {
    let reference = reference();
    for (case, want) in reference["cases"].as_object().unwrap() {
        let params = Params::from_value(want["params"].clone()).unwrap();
        let r = simulate(&params).unwrap();
        let got = series(&r);
        assert_eq!(got.len(), want["series"].as_object().unwrap().len(), "{case}: the set of series changed");
        for (name, values) in &got {
            let w = &want["series"][name];
            assert_eq!(values.len() as u64, w["len"].as_u64().unwrap(), "{case} {name}");
            if FROM_THE_OSCILLATOR.contains(&name.as_str()) {
                let first = w["first"].as_f64().unwrap();
                let last = w["last"].as_f64().unwrap();
                let scale = values.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
                for (label, got, want) in [("first", values[0], first), ("last", values[values.len() - 1], last)] {
                    assert!((got - want).abs() <= 1e-12 * scale, "{case} {name} {label}: {got} vs {want}");
                }
            } else {
                assert_eq!(digest(name, values), w["sha256"].as_str().unwrap(), "{case}: {name} changed");
            }
        }
        let d = &want["diagnostics"];
        assert_eq!(r.diagnostics.peak_penetration, d["peak_penetration"].as_f64().unwrap(), "{case}");
        let lost: Vec<[f64; 2]> = serde_json::from_value(d["contact_lost_intervals"].clone()).unwrap();
        assert_eq!(r.diagnostics.contact_lost_intervals, lost, "{case}");
        let max_w = d["max_abs_w"].as_f64().unwrap();
        assert!((r.diagnostics.max_abs_w - max_w).abs() <= 1e-12 * max_w, "{case}");
    }
}

#[test]
fn with_no_hold_every_sweep_row_equals_the_rows_written_before_the_stop_was_left_out() {
    let reference: Value = serde_json::from_str(include_str!("reference_sweep_rows.json")).unwrap();
    for case in reference["cases"].as_array().unwrap() {
        let mut args = vec!["sweep".to_string()];
        args.extend(case["args"].as_array().unwrap().iter().map(|a| a.as_str().unwrap().to_string()));
        args.extend(["--format".to_string(), "json".to_string()]);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = flexarm(&args, b"");
        assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
        let rows: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(rows, case["rows"], "{args:?}");
    }
}

#[test]
fn with_a_hold_every_sample_before_the_stop_is_as_without_it() {
    for case in [Params::default(), Params { joint_profile: flexarm::JointProfile::Gaussian, ..Params::default() }] {
        let still = simulate(&case).unwrap();
        let held = simulate(&Params { dwell: 1.5, ..case.clone() }).unwrap();
        let stop = case.steps;
        assert_eq!(held.t.len(), stop + 600 + 1);
        for ((c, a), (_, b)) in still.columns().into_iter().zip(held.columns()) {
            assert_eq!(a[..stop], b[..stop], "{}", c.name);
        }
        for (a, b) in [(&still.w, &held.w), (&still.zeta, &held.zeta)] {
            assert_eq!(a.as_slice()[..stop * a.columns()], b.as_slice()[..stop * b.columns()]);
        }
    }
}
