//! What the command-line tests share: running the `flexarm` binary.

use std::io::Write;
use std::process::{Command, Output, Stdio};

/// Runs `flexarm` with `args`, writing `stdin` to its standard input from a thread of
/// its own (the binary may refuse the input before reading all of it).
pub fn flexarm(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    let bytes = stdin.to_vec();
    let writer = std::thread::spawn(move || {
        let _ = input.write_all(&bytes);
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}
