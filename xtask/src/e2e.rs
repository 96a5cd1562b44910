//! The page tests (`tests/e2e/`): the browsers and WebDriver servers they drive, then
//! each test binary as a process of its own, two at a time on the machine's two cores
//! (each binary keeps one browser session per engine and runs its tests one after
//! another), recording every control they drive with real input in `target/e2e/driven/`;
//! then the cross-engine binary, `engines`, on its own (it keeps three browsers, and
//! WebKitGTK ends a page whose process stops answering for seconds, which a shared
//! and busy machine can starve); then the coverage binary, `controls`, which fails
//! naming any control the page shows that none of them drove.

use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use super::libtest::add_test_results;
use super::{cargo, ensure_apt, output_of, root};

/// geckodriver, built from crates.io by `cargo install`, at this version.
const GECKODRIVER_VERSION: &str = "0.37.1";

/// The binary that runs after all the others: it reads what they drove.
const LAST: &str = "controls";

/// The binary that runs alone, after the shared slots and before [`LAST`].
const ALONE: &str = "engines";

/// The binaries that take longest (about 2 and 1 minutes), started first so that
/// the two slots finish close together; the others follow in the order of their names.
const LONGEST_FIRST: [&str; 2] = ["links", "layout"];

/// How many test binaries run at once.
const SLOTS: usize = 2;

/// Debian's Chromium, Firefox ESR, WebKitGTK's WebDriver and Xvfb (with xauth, which
/// xvfb-run needs), chromedriver, and geckodriver of the pinned version; sets the
/// variables the harness reads to find the drivers.
pub fn ensure_engines() -> Result<(), String> {
    ensure_apt(&[
        ("chromium", "chromium"),
        ("chromedriver", "chromium-driver"),
        ("firefox-esr", "firefox-esr"),
        ("WebKitWebDriver", "webkit2gtk-driver"),
        ("xvfb-run", "xvfb"),
        ("xauth", "xauth"),
    ])?;
    let have = output_of("geckodriver", &["--version"]).unwrap_or_default();
    if have.split_whitespace().nth(1) != Some(GECKODRIVER_VERSION) {
        cargo(&["install", "geckodriver", "--version", &format!("={GECKODRIVER_VERSION}"), "--locked"])?;
    }
    std::env::set_var("CHROMEDRIVER", "/usr/bin/chromedriver");
    if let Some(path) = output_of("which", &["geckodriver"]) {
        std::env::set_var("GECKODRIVER", path.trim());
    } else if let Some(home) = std::env::var_os("CARGO_HOME")
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo").into_os_string()))
    {
        std::env::set_var("GECKODRIVER", PathBuf::from(home).join("bin/geckodriver"));
    }
    Ok(())
}

/// A test binary of the page tests: its target's name and its executable.
struct Binary {
    name: String,
    path: PathBuf,
}

/// Builds the page tests and lists their binaries (cargo's JSON messages name them).
fn build() -> Result<Vec<Binary>, String> {
    let args = ["test", "-p", "flexarm-e2e", "--no-run", "--message-format=json-render-diagnostics"];
    eprintln!("+ cargo {}", args.join(" "));
    let out = Command::new(env!("CARGO"))
        .args(args)
        .current_dir(root())
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !out.status.success() {
        return Err("the page tests do not build".to_string());
    }
    let mut binaries = Vec::new();
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let Ok(message) = serde_json::from_str::<serde_json::Value>(line) else { continue };
        if message["reason"] != "compiler-artifact" || message["profile"]["test"] != true {
            continue;
        }
        if let (Some(name), Some(path)) = (message["target"]["name"].as_str(), message["executable"].as_str()) {
            binaries.push(Binary { name: name.to_string(), path: PathBuf::from(path) });
        }
    }
    let rank = |b: &Binary| LONGEST_FIRST.iter().position(|n| *n == b.name).unwrap_or(LONGEST_FIRST.len());
    binaries.sort_by(|a, b| rank(a).cmp(&rank(b)).then_with(|| a.name.cmp(&b.name)));
    Ok(binaries)
}

/// A binary running, its output going to a log file.
struct Running {
    name: String,
    log: PathBuf,
    child: std::process::Child,
    started: Instant,
}

/// Starts a binary with its tests one at a time, its output in target/e2e/NAME.log.
fn start(binary: &Binary) -> Result<Running, String> {
    let dir = root().join("target/e2e");
    let driven = dir.join("driven");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let log = dir.join(format!("{}.log", binary.name));
    let file = std::fs::File::create(&log).map_err(|e| format!("{}: {e}", log.display()))?;
    let err = file.try_clone().map_err(|e| e.to_string())?;
    eprintln!("+ {} --test-threads=1", binary.path.display());
    let child = Command::new(&binary.path)
        .arg("--test-threads=1")
        .env("CARGO", env!("CARGO"))
        .env("FLEXARM_E2E_DRIVEN", &driven)
        .current_dir(root().join("tests/e2e"))
        .stdout(file)
        .stderr(err)
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", binary.path.display()))?;
    Ok(Running { name: binary.name.clone(), log, child, started: Instant::now() })
}

/// Prints a finished binary's output and time, adds its counts, and says whether it passed.
fn finish(run: &Running, status: std::process::ExitStatus, totals: &mut (usize, usize)) -> bool {
    let text = std::fs::read_to_string(&run.log).unwrap_or_default();
    print!("{text}");
    for line in text.lines() {
        add_test_results(line, totals);
    }
    let verdict = if status.success() { "passed" } else { "FAILED" };
    println!("e2e: {} {verdict} in {:.1} s", run.name, run.started.elapsed().as_secs_f64());
    status.success()
}

/// Builds and runs every page test binary, [`SLOTS`] at a time, then [`ALONE`], then
/// [`LAST`]; adds their counts to `totals` (passed, failed).
pub fn run(totals: &mut (usize, usize)) -> Result<(), String> {
    let binaries = build()?;
    let started = Instant::now();
    let driven = root().join("target/e2e/driven");
    // Only this run's records count.
    let _ = std::fs::remove_dir_all(&driven);
    std::fs::create_dir_all(&driven).map_err(|e| format!("{}: {e}", driven.display()))?;
    let mut failed = Vec::new();
    let (after, shared): (Vec<&Binary>, Vec<&Binary>) =
        binaries.iter().partition(|b| b.name == LAST || b.name == ALONE);
    let (mut last, alone): (Vec<&Binary>, Vec<&Binary>) = after.into_iter().partition(|b| b.name == LAST);
    last.splice(0..0, alone);
    let mut queue = shared.into_iter();
    let mut running: Vec<Running> = Vec::new();
    loop {
        while running.len() < SLOTS {
            match queue.next() {
                Some(binary) => running.push(start(binary)?),
                None => break,
            }
        }
        if running.is_empty() {
            break;
        }
        let mut k = 0;
        while k < running.len() {
            match running[k].child.try_wait().map_err(|e| e.to_string())? {
                Some(status) => {
                    let done = running.remove(k);
                    if !finish(&done, status, totals) {
                        failed.push(done.name.clone());
                    }
                }
                None => k += 1,
            }
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    for binary in last {
        let mut running = start(binary)?;
        let status = running.child.wait().map_err(|e| e.to_string())?;
        if !finish(&running, status, totals) {
            failed.push(running.name.clone());
        }
    }
    println!("e2e: every page test binary ran in {:.1} s", started.elapsed().as_secs_f64());
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!("page tests failed in {} (logs in target/e2e/)", failed.join(", ")))
    }
}

/// `cargo xtask e2e`: the browsers, then the page tests alone, on the `www/pkg/` and
/// `dist/` built before (`cargo xtask dist`).
pub fn standalone() -> Result<(), String> {
    ensure_engines()?;
    let mut totals = (0, 0);
    let outcome = run(&mut totals);
    println!("\ntests: {} passed, {} failed", totals.0, totals.1);
    outcome
}
