//! `cargo xtask <task>`: the project's build and check steps, in Rust (matklad's
//! cargo-xtask pattern). Every install step a fresh machine needs lives here.
//!
//!   cargo xtask serve   build the page (installing what it needs) and serve it on
//!                       http://127.0.0.1:8080
//!   cargo xtask web     only build the page's wasm into www/pkg/
//!   cargo xtask web-testing   the page tests' wasm (with panicForTesting) into
//!                       target/testing-pkg/
//!   cargo xtask dist    the page for any static host in dist/, and the single file
//!                       dist/flexarm-offline.html that works from disk
//!   cargo xtask about   render docs/about.md into index.html's About panel
//!   cargo xtask vnu     the W3C Nu HTML checker on index.html and dist/docs/
//!   cargo xtask test    formatting, lints, actionlint on the workflows and every
//!                       test (what .ci/run and .github/workflows/ci.yml run)
//!   cargo xtask test --fast
//!                       the edit loop: formatting, lints, the native and node tests
//!                       but the slowest, and one page smoke test
//!   cargo xtask e2e     only the page tests, in Chromium, Firefox and WebKitGTK
//!                       (after dist and web-testing)
//!   cargo xtask bench   the speed benchmarks, with their figures printed

mod page;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

mod about;
mod bench_memory;
mod docs;
mod e2e;
mod html;
mod libtest;
mod lint;
mod markdown;
mod math;
mod static_site;
mod tiers;
mod vnu;
mod wasm;

fn main() -> ExitCode {
    let task = std::env::args().nth(1).unwrap_or_default();
    let result = match task.as_str() {
        "serve" => serve(),
        "web" => wasm::build_page(),
        "web-testing" => wasm::build_testing(),
        "dist" => dist(),
        "about" => about(),
        "vnu" => vnu::check(&root()),
        "test" => match std::env::args().nth(2).as_deref() {
            None => tiers::full(),
            Some("--fast") => tiers::fast(),
            Some(other) => Err(format!("unknown option {other}: `cargo xtask test` or `cargo xtask test --fast`")),
        },
        "e2e" => e2e::standalone(),
        "bench" => bench(),
        _ => {
            eprintln!(
                "usage: cargo xtask <task>\n\n  serve   build the page and serve it on http://127.0.0.1:8080\n  web     build the page into www/pkg/\n  web-testing  the page tests' wasm into target/testing-pkg/\n  dist    the static site in dist/ and dist/flexarm-offline.html\n  about   render docs/about.md into index.html's About panel\n  vnu     the Nu HTML checker on index.html and dist/docs/ (after dist)\n  test    formatting, lints and every test (--fast: the edit loop)\n  e2e     the page tests only (after dist and web-testing)\n  bench   the speed benchmarks"
            );
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask {task}: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The repository root (the parent of this crate's folder).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask lives in the repository").to_path_buf()
}

/// Runs `cargo` with the given arguments in the repository root, echoing the command.
fn cargo(args: &[&str]) -> Result<(), String> {
    run(env!("CARGO"), args)
}

/// Debian's Chromium and its WebDriver, for the browser tests.
fn ensure_browser() -> Result<(), String> {
    ensure_apt(&[("chromium", "chromium"), ("chromedriver", "chromium-driver")])
}

/// rustfmt and clippy, when the toolchain lacks them.
fn ensure_components() -> Result<(), String> {
    for (component, probe) in [("rustfmt", ["fmt", "--version"]), ("clippy", ["clippy", "--version"])] {
        let present = Command::new(env!("CARGO")).args(probe).output().is_ok_and(|o| o.status.success());
        if !present {
            run("rustup", &["component", "add", component])?;
        }
    }
    Ok(())
}

fn bench() -> Result<(), String> {
    cargo(&["bench", "--bench", "simulate"])?;
    cargo(&["build", "--release", "--bin", "flexarm"])?;
    bench_memory::largest_run(&root())?;
    dist()?;
    for bench in ["throughput", "load", "descriptors"] {
        cargo(&["test", "-p", "flexarm-server", "--release", "--test", bench, "--", "--ignored", "--nocapture"])?;
    }
    ensure_browser()?;
    std::env::set_var("CHROMEDRIVER", "/usr/bin/chromedriver");
    // The page's figures (tests/e2e/tests/bench.rs): input and frame times, then Lighthouse.
    cargo(&[
        "test",
        "-p",
        "flexarm-e2e",
        "--release",
        "--test",
        "bench",
        "--",
        "--ignored",
        "--nocapture",
        "--test-threads=1",
    ])
}

/// Runs a program in the repository root, echoing the command.
fn run(program: &str, args: &[&str]) -> Result<(), String> {
    eprintln!("+ {program} {}", args.join(" "));
    let status = Command::new(program)
        .args(args)
        .current_dir(root())
        .status()
        .map_err(|e| format!("cannot run {program}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`{program} {}` failed ({status})", args.join(" ")))
    }
}

/// The standard output of a program, if it runs and succeeds.
fn output_of(program: &str, args: &[&str]) -> Option<String> {
    let out = Command::new(program).args(args).output().ok()?;
    out.status.success().then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The version of a package in the locked dependency graph, from `cargo metadata`.
fn locked_version(package: &str) -> Result<String, String> {
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1", "--locked"])
        .current_dir(root())
        .output()
        .map_err(|e| format!("cannot run cargo metadata: {e}"))?;
    if !out.status.success() {
        return Err(format!("cargo metadata failed: {}", String::from_utf8_lossy(&out.stderr)));
    }
    let metadata: serde_json::Value =
        serde_json::from_slice(&out.stdout).map_err(|e| format!("cargo metadata printed no JSON: {e}"))?;
    let packages = metadata["packages"].as_array().ok_or("cargo metadata lists no packages")?;
    packages
        .iter()
        .find(|p| p["name"] == package)
        .and_then(|p| p["version"].as_str())
        .map(str::to_string)
        .ok_or_else(|| format!("{package} is not among the locked dependencies"))
}

/// The wasm32 target of the toolchain.
fn ensure_wasm_target() -> Result<(), String> {
    let installed = output_of("rustup", &["target", "list", "--installed"]).unwrap_or_default();
    if installed.lines().any(|l| l.trim() == "wasm32-unknown-unknown") {
        return Ok(());
    }
    run("rustup", &["target", "add", "wasm32-unknown-unknown"])
}

/// The wasm-bindgen command line of exactly the version in Cargo.lock (it must match
/// the library, or the generated bindings are refused).
fn ensure_wasm_bindgen() -> Result<(), String> {
    let version = locked_version("wasm-bindgen")?;
    let have = output_of("wasm-bindgen", &["--version"]).unwrap_or_default();
    if have.split_whitespace().nth(1) == Some(version.as_str()) {
        return Ok(());
    }
    // Without --locked: the CLI's own lock file wants a release the registry lacks.
    cargo(&["install", "wasm-bindgen-cli", "--version", &format!("={version}")])
}

/// Debian packages, installed with apt-get when their command is missing.
fn ensure_apt(needs: &[(&str, &str)]) -> Result<(), String> {
    let missing: Vec<&str> = needs
        .iter()
        .filter(|(command, _)| output_of("which", &[command]).is_none())
        .map(|(_, package)| *package)
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    // CI has no terminal: no package may stop to ask a question.
    std::env::set_var("DEBIAN_FRONTEND", "noninteractive");
    run("apt-get", &["update", "-q"])?;
    let mut args = vec!["install", "-y", "-q", "--no-install-recommends"];
    args.extend(&missing);
    run("apt-get", &args)
}

/// A path as text, for a command line.
fn path_str(path: &Path) -> Result<&str, String> {
    path.to_str().ok_or_else(|| format!("{} is not valid UTF-8", path.display()))
}

/// Builds `dist/` and serves it on http://127.0.0.1:8080 (FLEXARM_PORT sets the port).
fn serve() -> Result<(), String> {
    dist()?;
    let port = std::env::var("FLEXARM_PORT").ok().and_then(|p| p.parse().ok()).unwrap_or(8080);
    let server =
        flexarm_server::StaticServer::start(root().join("dist"), port).map_err(|e| format!("port {port}: {e}"))?;
    println!("flexarm is served at {} (Ctrl-C stops it)", server.url());
    server.wait();
    Ok(())
}

/// Renders `docs/about.md` into `index.html`'s About panel (between its markers).
fn about() -> Result<(), String> {
    let changed = about::update(&root())?;
    println!("about: index.html {}", if changed { "rewritten from docs/about.md" } else { "already up to date" });
    Ok(())
}

/// The page for a static host: `dist/` with relative paths only (works at a domain's
/// root or under a sub-path), and `dist/flexarm-offline.html`, one self-contained file
/// (wasm embedded as base64, no module imports) that works from file://.
fn dist() -> Result<(), String> {
    // index.html is copied as it is: its About panel must be docs/about.md's rendering.
    about::check_fresh(&root())?;
    wasm::build_page()?;
    let root = root();
    let dist = root.join("dist");
    if dist.exists() {
        std::fs::remove_dir_all(&dist).map_err(|e| format!("{}: {e}", dist.display()))?;
    }
    page::dist_files(&dist)?;
    let offline = offline_page()?;
    let path = dist.join("flexarm-offline.html");
    std::fs::write(&path, &offline).map_err(|e| format!("{}: {e}", path.display()))?;
    docs::write(&root, &dist)?;
    static_site::finish(&dist)?;
    println!(
        "dist: {} (static site), {} ({:.0} KB, opens from disk)",
        dist.display(),
        path.display(),
        offline.len() as f64 / 1024.0
    );
    Ok(())
}

/// sha256 of a text, as a CSP source: 'sha256-...'.
fn csp_hash(text: &str) -> String {
    use base64::Engine;
    use sha2::Digest;
    format!("'sha256-{}'", base64::engine::general_purpose::STANDARD.encode(sha2::Sha256::digest(text.as_bytes())))
}

/// Builds the single-file page: one inline script (the wasm as base64, the worker's
/// bundle as a string started from a blob URL, the page's bundle; esbuild, see
/// page.rs), the CSS inline, and a Content-Security-Policy that allows exactly that
/// script and style (by hash), wasm, and workers from blob URLs.
fn offline_page() -> Result<String, String> {
    let root = root();
    let read = |p: PathBuf| std::fs::read_to_string(&p).map_err(|e| format!("{}: {e}", p.display()));
    let wasm = std::fs::read(root.join("www/pkg/flexarm_bg.wasm")).map_err(|e| e.to_string())?;
    let script = page::offline_script(&wasm)?;
    let css = read(root.join("www/style.css"))?;
    let html = read(root.join("index.html"))?;
    if script.contains("</script") {
        return Err("the inline script would end early".to_string());
    }
    let csp = format!(
        "default-src 'none'; script-src {} 'wasm-unsafe-eval'; worker-src blob:; style-src {}; img-src 'self'; object-src 'none'; base-uri 'none'; form-action 'none'",
        csp_hash(&script),
        csp_hash(&css)
    );
    let start = html.find("<meta http-equiv=\"Content-Security-Policy\"").ok_or("index.html lacks its CSP")?;
    let stop = start + html[start..].find('>').ok_or("unterminated CSP tag")? + 1;
    let page =
        format!("{}<meta http-equiv=\"Content-Security-Policy\" content=\"{csp}\">{}", &html[..start], &html[stop..])
            .replace("<link rel=\"stylesheet\" href=\"www/style.css\">", &format!("<style>{css}</style>"))
            .replace("<link rel=\"icon\" href=\"www/favicon.svg\" type=\"image/svg+xml\">", "")
            // A classic script runs where it stands (a module script is deferred): after the body.
            .replace("<script type=\"module\" src=\"www/app.js\"></script>", "")
            .replace("</body>", &format!("<script>{script}</script>\n</body>"));
    if page.contains("www/app.js") || page.contains("www/style.css") {
        return Err("index.html's script or style tag changed: update offline_page".to_string());
    }
    Ok(page)
}
