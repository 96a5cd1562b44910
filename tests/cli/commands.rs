//! The `flexarm` command line: defaults, simulate in JSON and CSV, --set, --params,
//! and the exit code 2 with nothing on stdout for invalid input.

use std::process::Output;

use flexarm::{simulate, Params};
use serde_json::Value;

fn flexarm(args: &[&str], stdin: Option<&str>) -> Output {
    crate::common::flexarm(args, stdin.unwrap_or("").as_bytes())
}

/// The keys of docs/model.md §8, plus `params`.
const KEYS: [&str; 32] = [
    "t",
    "theta1",
    "theta2",
    "dtheta1",
    "dtheta2",
    "ddtheta1",
    "ddtheta2",
    "alpha",
    "tip_x",
    "tip_y",
    "contact_x",
    "contact_y",
    "gap",
    "in_contact",
    "fx",
    "fy",
    "fn",
    "wrist_fx",
    "wrist_fy",
    "tau1",
    "tau2",
    "tau1_rigid",
    "tau2_rigid",
    "motor1",
    "motor2",
    "w_mid",
    "beam_x",
    "w",
    "zeta",
    "omega",
    "diagnostics",
    "params",
];

#[test]
fn defaults_prints_the_default_params() {
    let out = flexarm(&["defaults"], None);
    assert!(out.status.success());
    let printed: Params = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(printed, Params::default());
}

#[test]
fn simulate_json_has_exactly_the_model_keys_and_the_library_numbers() {
    let out = flexarm(&["simulate", "--set", "steps=100", "--set", "surface.profile=gaussian"], None);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let obj = v.as_object().unwrap();
    let mut keys: Vec<&str> = obj.keys().map(String::as_str).collect();
    keys.sort();
    let mut want = KEYS.to_vec();
    want.sort();
    assert_eq!(keys, want);
    let mut diag: Vec<&str> = obj["diagnostics"].as_object().unwrap().keys().map(String::as_str).collect();
    diag.sort();
    assert_eq!(
        diag,
        [
            "contact_lost_intervals",
            "foreshortening",
            "foreshortening_over_l2",
            "max_abs_w",
            "max_abs_w_over_l2",
            "mode_change",
            "motor_energy",
            "motor_energy_rigid",
            "peak_penetration",
            "residual_vibration",
            "residual_vibration_over_l2",
            "warnings"
        ]
    );
    assert_eq!(obj["params"]["surface"]["profile"], "gaussian");
    assert_eq!(obj["t"].as_array().unwrap().len(), 101);
    assert_eq!(obj["w"].as_array().unwrap()[7].as_array().unwrap().len(), 41);
    assert_eq!(obj["zeta"].as_array().unwrap()[7].as_array().unwrap().len(), 3);
    let mut p = Params::default();
    p.steps = 100;
    p.surface.profile = flexarm::model::SurfaceProfile::Gaussian;
    let r = simulate(&p).unwrap();
    let tau2: Vec<f64> = obj["tau2"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert_eq!(tau2, r.tau2);
}

#[test]
fn simulate_csv_has_one_row_per_sample() {
    let out = flexarm(&["simulate", "--format", "csv", "--set", "steps=50"], None);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let r = simulate(&Params { steps: 50, ..Params::default() }).unwrap();
    assert_eq!(text, r.to_csv(), "the command line writes the library's CSV");
    // Comment lines first: the diagnostics, the peak penetration, any warnings.
    assert!(text.starts_with("# max_abs_w = "));
    assert!(text.contains(&format!("# peak_penetration = {} m\n", r.diagnostics.peak_penetration)));
    let lines: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(lines.len(), 52);
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header.len(), 26);
    assert_eq!(&header[..3], &["t", "theta1", "theta2"]);
    assert!(header.contains(&"fn") && header.contains(&"w_mid") && header.contains(&"in_contact"));
    let col = header.iter().position(|h| *h == "tau1").unwrap();
    for (i, line) in lines[1..].iter().enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), 26);
        assert_eq!(cells[col].parse::<f64>().unwrap(), r.tau1[i]);
    }
}

#[test]
fn figures_writes_the_papers_figure_set_as_svg() {
    let dir = std::env::temp_dir().join(format!("flexarm-figures-{}", std::process::id()));
    let out = flexarm(&["figures", "--out", dir.to_str().unwrap()], None);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for (figure, rows, caption) in [
        ("fig4", 1, "Fig. 4 Sinusoidal profile joint motion on stationary surface"),
        ("fig5", 4, "Fig. 5d Parabolic-Sine"),
        ("fig6", 1, "Fig. 6 Polynomial profile joint motion on stationary surface"),
        ("fig7", 4, "Fig. 7a Sine-Polynomial"),
        ("fig8", 1, "Fig. 8 Gaussian profile joint motion on stationary surface"),
        ("fig9", 4, "Fig. 9b Gauss.-Gauss."),
    ] {
        let svg = std::fs::read_to_string(dir.join(format!("{figure}.svg"))).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "{figure}");
        assert!(svg.contains(caption), "{figure} lacks {caption}");
        assert_eq!(svg.matches(": joint torques").count(), rows, "{figure}");
        assert_eq!(svg.matches(": contact force").count(), rows, "{figure}");
        // Each row: four torque lines and three force lines.
        assert!(svg.matches("<polyline").count() >= 7 * rows, "{figure}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn params_from_a_file_or_stdin_then_set_overrides() {
    let dir = std::env::temp_dir().join(format!("flexarm-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("p.json");
    std::fs::write(&file, r#"{"steps": 40, "ks": 20, "surface": {"a": 0.4}}"#).unwrap();
    let out_file = dir.join("out.json");
    let out = flexarm(
        &["simulate", "--params", file.to_str().unwrap(), "--set", "ks=30", "--out", out_file.to_str().unwrap()],
        None,
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.stdout.is_empty());
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&out_file).unwrap()).unwrap();
    assert_eq!(v["params"]["ks"], 30.0);
    assert_eq!(v["params"]["steps"], 40);
    assert_eq!(v["params"]["surface"]["a"], 0.4);
    let out = flexarm(&["simulate", "--params", "-"], Some(r#"{"steps": 10, "planning": "track"}"#));
    assert!(out.status.success());
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["params"]["planning"], "track");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn invalid_input_exits_2_with_a_message_and_nothing_on_stdout() {
    for (args, stdin, needle) in [
        (vec!["simulate", "--set", "ks=-5"], None, "ks = -5 is out of range: allowed 0 to 1000000 N/m"),
        (vec!["simulate", "--set", "surface.tilt=1"], None, "surface.tilt"),
        (vec!["simulate", "--set", "joint_profile=cubic"], None, "joint_profile"),
        (vec!["simulate", "--set", "path.u_end=2"], None, "out of reach"),
        (vec!["simulate", "--set", "steps"], None, "KEY=VALUE"),
        (vec!["simulate", "--params", "/nonexistent/p.json"], None, "cannot read"),
        (vec!["simulate", "--params", "-"], Some("{not json"), "not valid JSON"),
        (vec!["simulate", "--set", "ks.x=1"], None, "ks"),
        (vec!["simulate", "--format", "xml"], None, "xml"),
    ] {
        let out = flexarm(&args, stdin);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// `flexarm sweep --set dwell=1` at T = 0.5 s: the stop's tau2 sample is a spike of
/// hundreds of N m (docs/model.md §6.1), which the CSV of `simulate` keeps; the sweep's
/// torque peaks are the motion's, read here off that CSV without the stop's row.
#[test]
fn a_sweep_with_a_hold_gives_its_torque_peaks_without_the_stops_sample() {
    let set = ["--set", "duration=0.5", "--set", "dwell=1"];
    let mut args = vec!["sweep", "--param", "steps", "--from", "1000", "--to", "2000", "--n", "2", "--format", "json"];
    args.extend(set);
    let out = flexarm(&args, None);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let rows: Value = serde_json::from_slice(&out.stdout).unwrap();
    for row in rows.as_array().unwrap() {
        let steps = row["value"].as_f64().unwrap() as usize;
        let steps_set = format!("steps={steps}");
        let mut args = vec!["simulate", "--format", "csv", "--set", &steps_set];
        args.extend(set);
        let csv = flexarm(&args, None);
        let text = String::from_utf8(csv.stdout).unwrap();
        let mut lines = text.lines().filter(|l| !l.starts_with('#'));
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
        let (tau2, rigid) = (column("tau2"), column("tau2_rigid"));
        let samples: Vec<Vec<f64>> =
            lines.map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap_or(f64::NAN)).collect()).collect();
        assert_eq!(samples.len(), steps + 2 * steps + 1, "T = 0.5 s with a 1 s hold");
        let peak = |rows: &[Vec<f64>], f: &dyn Fn(&[f64]) -> f64| rows.iter().fold(0.0f64, |m, s| m.max(f(s).abs()));
        let motion = &samples[..steps];
        assert_eq!(row["peak_abs_tau2"].as_f64().unwrap(), peak(motion, &|s| s[tau2]), "{steps} steps");
        assert_eq!(row["peak_abs_flex_tau2"].as_f64().unwrap(), peak(motion, &|s| s[tau2] - s[rigid]), "{steps} steps");
        let spike = samples[steps][tau2].abs();
        assert!(
            spike > 150.0 && row["peak_abs_tau2"].as_f64().unwrap() < 5.1,
            "{steps}: the stop's sample {spike} N m"
        );
    }
}
