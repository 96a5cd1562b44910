//! The peak memory of the largest run the size budget allows: the release
//! command line at steps = 200000, a hold of 10 s over T = 10 s (400001 samples),
//! 20 modes and 78 beam points: 400001 x (78 + 20 + 26) = 49.6 million numbers, just
//! under the 5e7 budget, written as JSON to a file.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// The arguments of the largest run the budget allows.
const LARGEST: [&str; 10] = [
    "--set",
    "steps=200000",
    "--set",
    "duration=10",
    "--set",
    "dwell=10",
    "--set",
    "modes=20",
    "--set",
    "beam_points=78",
];

/// The largest resident set of any child waited for so far, bytes.
fn children_peak_bytes() -> u64 {
    // SAFETY: getrusage only writes the struct it is given.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let ok = unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut usage) } == 0;
    if ok {
        usage.ru_maxrss.max(0) as u64 * 1024
    } else {
        0
    }
}

/// Runs the largest allowed run with the release binary and prints its peak memory,
/// time and output size; fails if it is refused or needs 2 GB or more.
pub fn largest_run(root: &Path) -> Result<(), String> {
    let bin = root.join("target/release/flexarm");
    let out = root.join("target/bench-largest.json");
    let start = Instant::now();
    let status = Command::new(&bin)
        .arg("simulate")
        .args(LARGEST)
        .args(["--out", out.to_str().ok_or("the path is not UTF-8")?])
        .status()
        .map_err(|e| format!("cannot run {}: {e}", bin.display()))?;
    let seconds = start.elapsed().as_secs_f64();
    if !status.success() {
        return Err(format!("the largest allowed run failed ({status})"));
    }
    let size = std::fs::metadata(&out).map(|m| m.len()).unwrap_or(0);
    let _ = std::fs::remove_file(&out);
    let peak = children_peak_bytes();
    println!(
        "largest run the budget allows ({}): peak memory {:.0} MB, {seconds:.1} s, JSON {:.0} MB",
        LARGEST.iter().skip(1).step_by(2).copied().collect::<Vec<_>>().join(" "),
        peak as f64 / 1e6,
        size as f64 / 1e6
    );
    if peak >= 2_000_000_000 {
        return Err(format!("the largest allowed run needs {peak} bytes, over 2 GB"));
    }
    Ok(())
}
