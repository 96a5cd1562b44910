//! The output of libtest, Rust's test harness: a `cargo test` run with its output
//! passed through, and the counts of its "test result" lines added up.

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};

use crate::root;

/// Runs a `cargo test` command, passing its output through, and adds up its
/// "test result" lines into `totals` (passed, failed).
pub fn cargo_test(args: &[&str], totals: &mut (usize, usize)) -> Result<(), String> {
    eprintln!("+ cargo {}", args.join(" "));
    let mut child = Command::new(env!("CARGO"))
        .args(args)
        .current_dir(root())
        .stdout(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    let stdout = child.stdout.take().expect("piped stdout");
    for line in BufReader::new(stdout).lines() {
        let line = line.map_err(|e| e.to_string())?;
        println!("{line}");
        add_test_results(&line, totals);
    }
    let status = child.wait().map_err(|e| e.to_string())?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`cargo {}` failed ({status})", args.join(" ")))
    }
}

/// Adds the counts of a libtest "test result" line to `totals` (passed, failed).
pub fn add_test_results(line: &str, totals: &mut (usize, usize)) {
    if let Some(rest) = line.strip_prefix("test result: ") {
        let count = |word: &str| {
            rest.split(';')
                .find_map(|part| {
                    part.trim().trim_start_matches("ok. ").trim_start_matches("FAILED. ").strip_suffix(word)
                })
                .and_then(|n| n.trim().parse::<usize>().ok())
                .unwrap_or(0)
        };
        totals.0 += count(" passed");
        totals.1 += count(" failed");
    }
}

#[cfg(test)]
mod tests {
    use super::add_test_results;

    #[test]
    fn test_result_lines_add_their_passed_and_failed_counts() {
        let mut totals = (0, 0);
        add_test_results("test result: ok. 42 passed; 0 failed; 1 ignored; 0 measured; 0 filtered out", &mut totals);
        add_test_results("test result: FAILED. 3 passed; 2 failed; 0 ignored; 0 measured", &mut totals);
        add_test_results("test every_line ... ok", &mut totals);
        assert_eq!(totals, (45, 2));
    }
}
