//! The command line under careless and hostile input (each case a test): every failure is a short message and exit code 2 (input) or 1 (output),
//! never a panic, an abort, unbounded memory or an echo of the whole input.

use std::io::Read;
use std::process::{Command, Output, Stdio};

use crate::common::{flexarm, spawn_flexarm};

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// `flexarm args` with no input, killed if it has not ended after `secs` seconds (a
/// watchdog against a run that should never have started: a refusal takes
/// milliseconds, the run refused takes minutes), which fails the test.
fn flexarm_or_kill(args: &[&str], secs: u64) -> Output {
    let mut child = spawn_flexarm(args);
    drop(child.stdin.take()); // no input: its end at once
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(secs);
    while child.try_wait().unwrap().is_none() {
        if std::time::Instant::now() > deadline {
            child.kill().unwrap();
            panic!("{args:?} was still running after {secs} s: it ran before refusing");
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    child.wait_with_output().unwrap()
}

/// Exit code 2, nothing on stdout, a message holding `needle` and no longer than `max` bytes.
fn refused(out: &Output, needle: &str, max: usize) {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(out.stdout.is_empty());
    assert!(err.contains(needle), "{needle:?} not in {err}");
    assert!(err.len() <= max, "a {}-byte message", err.len());
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn a_60000_part_key_is_refused_instead_of_overflowing_the_stack() {
    let key = vec!["a"; 60_000].join(".");
    let out = flexarm(&["simulate", "--set", &format!("{key}=1")], b"");
    refused(&out, "more than 32 dotted parts", 400);
}

#[test]
fn figures_to_a_full_disk_is_a_message_and_exit_1() {
    let dir = std::env::temp_dir().join(format!("flexarm-full-{}", std::process::id()));
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .args(["figures", "--out", dir.to_str().unwrap()])
        .stdout(full)
        .output()
        .unwrap();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("cannot write the output") && !err.contains("panicked"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_flexarm")).arg("defaults").stdout(full).output().unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
}

#[test]
fn a_reader_that_stops_after_one_byte_gives_a_message_not_a_panic() {
    let dir = std::env::temp_dir().join(format!("flexarm-head-{}", std::process::id()));
    for args in [
        vec!["simulate", "--format", "csv"],
        vec!["simulate"],
        vec!["figures", "--out", dir.to_str().unwrap()],
        vec!["sweep", "--param", "ks", "--from", "1", "--to", "2", "--n", "2", "--set", "steps=10"],
    ] {
        // `| head -c1`: read one byte, then close the pipe.
        let mut child = Command::new(env!("CARGO_BIN_EXE_flexarm"))
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut stdout = child.stdout.take().unwrap();
        let mut one = [0u8; 1];
        stdout.read_exact(&mut one).unwrap();
        drop(stdout);
        let out = child.wait_with_output().unwrap();
        let err = stderr(&out);
        assert!(matches!(out.status.code(), Some(0 | 1)), "{args:?}: {:?} {err}", out.status);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        if out.status.code() == Some(1) {
            assert!(err.contains("Broken pipe"), "{args:?}: {err}");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn params_input_is_at_most_1_mb_and_long_values_are_cut_in_messages() {
    // /dev/zero never ends: the read stops after 1 MB.
    refused(&flexarm(&["simulate", "--params", "/dev/zero"], b""), "more than 1048576 bytes", 300);
    let big = vec![b' '; 3 << 20];
    refused(&flexarm(&["simulate", "--params", "-"], &big), "more than 1048576 bytes", 300);
    // A value just under the limit is not echoed whole.
    let long = format!("{{\"joint_profile\": \"{}\"}}", "x".repeat(900_000));
    refused(&flexarm(&["simulate", "--params", "-"], long.as_bytes()), "joint_profile: unknown variant", 500);
    let long_key = format!("{{\"{}\": 1}}", "k".repeat(900_000));
    refused(&flexarm(&["simulate", "--params", "-"], long_key.as_bytes()), "unknown field", 700);
    let arg = format!("surface.profile={}", "y".repeat(100_000));
    refused(&flexarm(&["simulate", "--set", &arg], b""), "surface.profile", 500);
}

#[test]
fn numbers_beyond_f64_duplicates_and_map_options_name_their_key() {
    for (json, needle) in [
        (r#"{"surface":{"a":1e309}}"#, "surface.a: number out of range"),
        (r#"{"ks":1,"ks":2}"#, "ks: duplicate field `ks`"),
        (r#"{"ks":"bad","ks":1}"#, "ks: invalid type: string \"bad\""),
        (r#"{"surface":{"profile":"sine","profile":"sine"}}"#, "surface.profile: duplicate field"),
        (r#"{"joint_profile":{"sine":null}}"#, "joint_profile: invalid type: map, expected one of `sine`"),
        (r#"{"path":{"u_end":-1e400}}"#, "path.u_end: number out of range"),
    ] {
        refused(&flexarm(&["simulate", "--params", "-"], json.as_bytes()), needle, 400);
    }
    refused(&flexarm(&["simulate", "--set", "surface.a=1e309"], b""), "surface.a=1e309", 300);
    refused(&flexarm(&["simulate", "--set", "joint_profile={\"sine\":null}"], b""), "joint_profile", 300);
}

#[test]
fn the_documented_maximum_is_refused_by_the_budget_with_what_to_lower() {
    let out = flexarm(&["simulate", "--set", "steps=200000", "--set", "modes=20", "--set", "beam_points=1001"], b"");
    refused(&out, "more than the limit of 50000000: lower steps, dwell, beam_points or modes", 400);
    // The hold's samples count too: 200001 x 147 numbers fit, 400001 x 147 do not.
    let big = ["--set", "steps=200000", "--set", "modes=20", "--set", "beam_points=101", "--set", "duration=10"];
    let held: Vec<&str> = ["simulate", "--set", "dwell=10"].iter().chain(&big).copied().collect();
    refused(&flexarm(&held, b""), "this run would produce 58800147 output numbers", 400);
    let p = flexarm::input::params_of(None, &big.iter().skip(1).step_by(2).map(|s| s.to_string()).collect::<Vec<_>>())
        .unwrap();
    assert_eq!(flexarm::model::validate::output_numbers(&p), 200_001 * 147);
    assert!(flexarm::model::validate::validate(&p).is_ok());
}

#[test]
fn a_bad_sweep_request_is_refused_before_anything_runs() {
    for (args, needle) in [
        (vec!["--param", "kss", "--from", "1", "--to", "2", "--n", "3"], "`kss` is not a parameter"),
        (vec!["--param", "planning", "--from", "1", "--to", "2", "--n", "3"], "is a choice, not a number"),
        (vec!["--param", "ks", "--from", "1", "--to", "2", "--n", "1"], "allowed whole numbers 2 to 1001"),
        (vec!["--param", "ks", "--from", "1", "--to", "2", "--n", "1002"], "allowed whole numbers 2 to 1001"),
        (
            vec!["--param", "ks", "--from", "0", "--to", "2", "--n", "3", "--log"],
            "logarithmic spacing needs both ends above 0",
        ),
        (vec!["--param", "ks", "--from", "-1", "--to", "2", "--n", "3", "--log"], "logarithmic"),
        (vec!["--param", "ks", "--from", "2", "--to", "2", "--n", "3"], "must span a range"),
        (vec!["--param", "ks", "--from", "nan", "--to", "2", "--n", "3"], "not a finite number"),
    ] {
        let mut all = vec!["sweep"];
        all.extend(args);
        // A steps value so large that running anything would take minutes: the
        // refusal must come first.
        all.extend(["--set", "steps=200000", "--set", "modes=20"]);
        refused(&flexarm_or_kill(&all, 60), needle, 1200);
    }
}

// Sweep ends, output targets, help and version, and the text of messages.

#[test]
fn out_to_a_device_or_a_dash_writes_there_and_succeeds() {
    // /dev/null cannot be synced (EINVAL); it is not a failure to store a file.
    let out = flexarm(&["simulate", "--set", "steps=20", "--out", "/dev/null"], b"");
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    // `--out -` is standard output, as `--params -` is standard input.
    let dash = flexarm(&["simulate", "--set", "steps=20", "--format", "csv", "--out", "-"], b"");
    let plain = flexarm(&["simulate", "--set", "steps=20", "--format", "csv"], b"");
    assert_eq!(dash.status.code(), Some(0), "{}", stderr(&dash));
    assert_eq!(dash.stdout, plain.stdout);
    assert!(!std::path::Path::new("-").exists());
}

#[test]
fn help_and_version_to_a_full_disk_are_a_message_and_exit_1() {
    for arg in ["--help", "--version"] {
        let full = std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_flexarm")).arg(arg).stdout(full).output().unwrap();
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(1), "{arg}: {err}");
        assert!(err.contains("cannot write the output"), "{arg}: {err}");
    }
    let out = flexarm(&["--version"], b"");
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("flexarm "));
}

#[test]
fn negative_sweep_ends_with_exponents_are_numbers() {
    for from in ["-1.5e-3", "-1e+3", "-.5"] {
        let out = flexarm(
            &["sweep", "--param", "surface.b", "--from", from, "--to", "1", "--n", "2", "--set", "steps=20"],
            b"",
        );
        assert_eq!(out.status.code(), Some(0), "{from}: {}", stderr(&out));
    }
    refused(
        &flexarm(&["sweep", "--param", "ks", "--from", "-inf", "--to", "1", "--n", "2"], b""),
        "--from: -inf is not a finite number",
        200,
    );
}

#[test]
fn control_characters_and_extreme_numbers_are_shown_safely_in_messages() {
    let out = flexarm(&["simulate", "--set", "joint_profile=\u{1b}[2J"], b"");
    refused(&out, "\\u{1b}", 400);
    assert!(!stderr(&out).contains('\u{1b}'));
    refused(&flexarm(&["simulate", "--set", "l2=5e-324"], b""), "l2 = 5e-324 is out of range", 120);
    refused(&flexarm(&["simulate", "--set", "ks=1e308"], b""), "ks = 1e308 is out of range", 120);
    refused(&flexarm(&["simulate", "--set", "ks=-2"], b""), "ks = -2 is out of range", 120);
}

/// The largest run the budget allows, run to its end: for the full suite only.
mod slow {
    use super::*;

    #[test]
    fn the_budget_message_counts_the_replays_series() {
        let args =
            ["simulate", "--set", "steps=200000", "--set", "dwell=5", "--set", "modes=20", "--set", "beam_points=73"];
        refused(&flexarm(&[&args[..], &["--set", "replay=flexible"]].concat(), b""), "+ 32 series", 400);
        let fits = flexarm(&[&args[..], &["--out", "/dev/null"]].concat(), b"");
        assert_eq!(fits.status.code(), Some(0), "{}", stderr(&fits));
    }
}
