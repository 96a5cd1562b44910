//! What the test binaries share: running the `flexarm` binary, the defaults with a
//! change, the largest magnitude of a series and Simpson's rule. Each binary uses a
//! part of it.
#![allow(dead_code)]

use std::io::Write;
use std::process::{Child, Command, Output, Stdio};

/// Starts `flexarm` with `args`, its standard input, output and error piped.
pub fn spawn_flexarm(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Runs `flexarm` with `args`, writing `stdin` to its standard input from a thread of
/// its own (the binary may refuse the input before reading all of it).
pub fn flexarm(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = spawn_flexarm(args);
    let mut input = child.stdin.take().unwrap();
    let bytes = stdin.to_vec();
    let writer = std::thread::spawn(move || {
        let _ = input.write_all(&bytes);
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}

/// The defaults with `change` applied.
pub fn params_with(change: impl FnOnce(&mut flexarm::Params)) -> flexarm::Params {
    let mut p = flexarm::Params::default();
    change(&mut p);
    p
}

/// The largest |v|.
pub fn peak(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Composite Simpson's rule for the integral of `f` over [0, l] with `n` (even) intervals.
pub fn simpson(f: impl Fn(f64) -> f64, l: f64, n: usize) -> f64 {
    let h = l / n as f64;
    let y: Vec<f64> = (0..=n).map(|i| f(i as f64 * h)).collect();
    simpson_samples(&y, h)
}

/// Composite Simpson's rule over equally spaced samples `y` (an odd count) `dt` apart.
pub fn simpson_samples(y: &[f64], dt: f64) -> f64 {
    let n = y.len() - 1;
    assert_eq!(n % 2, 0, "Simpson's rule needs an even number of intervals");
    let inner: f64 = (1..n).map(|i| y[i] * if i % 2 == 1 { 4.0 } else { 2.0 }).sum();
    (y[0] + y[n] + inner) * dt / 3.0
}
