//! The two tiers of `cargo xtask test`. The full suite (the README's test command,
//! what `.ci/run` and CI run) checks everything; `--fast` is the edit loop: formatting,
//! lints, the native tests but the slowest (those in a `slow` module), the page's pure
//! modules under node, and one page smoke test, on a wasm built without link-time
//! optimisation.

use std::process::Command;

use super::libtest::cargo_test;
use super::{cargo, dist, e2e, ensure_browser, ensure_components, lint, page, root, vnu, wasm};

/// Tests whose path holds this are left to the full suite (`--skip`).
const SLOW: &str = "::slow::";

/// The full suite.
pub fn full() -> Result<(), String> {
    checks()?;
    lint::actionlint(&root())?;
    dist()?;
    vnu::check(&root())?;
    // After dist: it installs the wasm32 target the bindings' documentation needs.
    rustdoc()?;
    cargo(&[
        "clippy",
        "--target",
        "wasm32-unknown-unknown",
        "--lib",
        "--test",
        "bindings",
        "--no-default-features",
        "--",
        "-D",
        "warnings",
    ])?;
    // Chromium for the bindings' browser tests, and every engine the page tests drive.
    e2e::ensure_engines()?;
    let mut totals = (0, 0);
    let outcome = cargo_test(&["test", "--workspace", "--exclude", "flexarm-e2e"], &mut totals)
        // The page's pure modules (hash codec, state, protocol) under node's own test runner.
        .and_then(|()| page::node_tests(&mut totals))
        // The bindings in the browser: wasm-bindgen-test-runner drives Chromium.
        .and_then(|()| {
            cargo_test(
                &["test", "--target", "wasm32-unknown-unknown", "--no-default-features", "--test", "bindings"],
                &mut totals,
            )
        })
        // The page, end to end (the panic test serves the testing wasm): a browser session
        // per test binary, two binaries at a time.
        .and_then(|()| wasm::build_testing())
        .and_then(|()| e2e::run(&mut totals));
    println!("\ntests: {} passed, {} failed", totals.0, totals.1);
    outcome
}

/// The edit loop: what a change most often breaks, in a few minutes.
pub fn fast() -> Result<(), String> {
    let start = std::time::Instant::now();
    checks()?;
    wasm::build_fast()?;
    ensure_browser()?;
    std::env::set_var("CHROMEDRIVER", "/usr/bin/chromedriver");
    let mut totals = (0, 0);
    let outcome = cargo_test(&["test", "--workspace", "--exclude", "flexarm-e2e", "--", "--skip", SLOW], &mut totals)
        .and_then(|()| page::node_tests(&mut totals))
        .and_then(|()| cargo_test(&["test", "-p", "flexarm-e2e", "--test", "smoke"], &mut totals));
    println!(
        "\nfast tier: {} passed, {} failed in {:.0} s (`cargo xtask test` runs everything)",
        totals.0,
        totals.1,
        start.elapsed().as_secs_f64()
    );
    outcome
}

/// Formatting and lints, native and of the page's JavaScript.
fn checks() -> Result<(), String> {
    ensure_components()?;
    cargo(&["fmt", "--all", "--check"])?;
    cargo(&["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"])?;
    page::eslint()
}

/// The documentation of every crate, native and the wasm bindings, with warnings as errors.
fn rustdoc() -> Result<(), String> {
    for args in [
        &["doc", "--no-deps", "--workspace"][..],
        &["doc", "--no-deps", "--lib", "--target", "wasm32-unknown-unknown", "--no-default-features"][..],
    ] {
        eprintln!("+ RUSTDOCFLAGS='-D warnings' cargo {}", args.join(" "));
        let status = Command::new(env!("CARGO"))
            .args(args)
            .env("RUSTDOCFLAGS", "-D warnings")
            .current_dir(root())
            .status()
            .map_err(|e| format!("cannot run cargo doc: {e}"))?;
        if !status.success() {
            return Err(format!("`cargo {}` found documentation warnings", args.join(" ")));
        }
    }
    Ok(())
}
