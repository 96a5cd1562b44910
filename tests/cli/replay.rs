//! The replay through the command line (docs/model.md §11): `--set replay=flexible`
//! and `rigid` add the `replay` object and its three figures to JSON and prefixed
//! columns to CSV; sweeps gain `replay_tip_error`; `replay=none` adds nothing.

use serde_json::Value;

fn flexarm(args: &[&str]) -> String {
    let out = crate::common::flexarm(args, b"");
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

fn json(args: &[&str]) -> Value {
    serde_json::from_str(&flexarm(args)).unwrap()
}

#[test]
fn the_defaults_figures_of_section_11_from_the_command_line() {
    let plain = json(&["simulate"]);
    assert!(plain.get("replay").is_none() && plain["diagnostics"].get("replay_tip_error").is_none());
    let flexible = json(&["simulate", "--set", "replay=flexible"]);
    let d = &flexible["diagnostics"];
    let tip = d["replay_tip_error"].as_f64().unwrap();
    assert!(tip > 3e-6 && tip < 3e-5, "consistent torques: {tip} m");
    assert!(d["replay_stopped_at"].is_null() && d["replay_force_error"].as_f64().unwrap() < 1e-3);
    let replay = flexible["replay"].as_object().unwrap();
    let mut keys: Vec<&str> = replay.keys().map(String::as_str).collect();
    keys.sort();
    assert_eq!(keys, ["fn", "t", "theta1", "theta2", "tip_x", "tip_y"]);
    assert_eq!(replay["t"].as_array().unwrap().len(), 2001);
    let rigid = json(&["simulate", "--set", "replay=rigid"]);
    let miss = rigid["diagnostics"]["replay_tip_error"].as_f64().unwrap();
    assert!(miss > 3e-3 && miss < 3e-2, "rigid torques: {miss} m");
    let paper = json(&["simulate", "--set", "replay=flexible", "--set", "formulation=paper"]);
    let stop = paper["diagnostics"]["replay_stopped_at"].as_f64().expect("the paper's torques throw the arm off");
    assert!(stop > 0.0 && stop < 5.0, "{stop}");
    assert!(paper["diagnostics"]["replay_tip_error"].as_f64().unwrap() > 0.1);
    let n = paper["replay"]["t"].as_array().unwrap().len();
    assert!(n < 2001 && paper["replay"]["t"][n - 1].as_f64() == Some(stop));
}

#[test]
fn csv_gains_prefixed_replay_columns_empty_after_the_stop() {
    let text = flexarm(&[
        "simulate",
        "--format",
        "csv",
        "--set",
        "steps=400",
        "--set",
        "replay=flexible",
        "--set",
        "formulation=paper",
    ]);
    assert!(text.contains("# replay_tip_error = "));
    let lines: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(
        &header[header.len() - 5..],
        ["replay_theta1", "replay_theta2", "replay_tip_x", "replay_tip_y", "replay_fn"]
    );
    let first: Vec<&str> = lines[1].split(',').collect();
    let last: Vec<&str> = lines[lines.len() - 1].split(',').collect();
    assert_eq!(first.len(), header.len());
    assert!(first[header.len() - 5..].iter().all(|c| c.parse::<f64>().is_ok()), "{first:?}");
    assert!(last[header.len() - 5..].iter().all(|c| c.is_empty()), "the paper's replay stops before T: {last:?}");
}

#[test]
fn sweep_rows_gain_the_replay_tip_error() {
    let text = flexarm(&[
        "sweep",
        "--param",
        "ks",
        "--from",
        "5",
        "--to",
        "15",
        "--n",
        "2",
        "--set",
        "steps=400",
        "--set",
        "replay=flexible",
    ]);
    let header = text.lines().next().unwrap();
    assert!(header.ends_with(",warning_kinds,replay_tip_error"), "{header}");
    for (line, ks) in text.lines().skip(1).zip(["5", "15"]) {
        let single =
            json(&["simulate", "--set", "steps=400", "--set", "replay=flexible", "--set", &format!("ks={ks}")]);
        let want = single["diagnostics"]["replay_tip_error"].as_f64().unwrap();
        let got: f64 = line.rsplit(',').next().unwrap().parse().unwrap();
        assert_eq!(got, want);
    }
    let plain = flexarm(&["sweep", "--param", "ks", "--from", "5", "--to", "15", "--n", "2", "--set", "steps=100"]);
    assert!(!plain.contains("replay"));
}
