//! The page's JavaScript steps: the npm tools pinned in package-lock.json (installed
//! with `npm ci`, like every other tool xtask installs), esbuild's bundles for
//! `dist/` and the offline single file, and node's test runner for the pure modules.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use super::{ensure_apt, path_str, root, run};

/// Installs the npm packages of package-lock.json (`npm ci`) unless node_modules
/// already holds exactly them: a stamp there keeps the lock file's sha256.
pub fn ensure_npm() -> Result<(), String> {
    use sha2::Digest;
    ensure_apt(&[("node", "nodejs"), ("npm", "npm")])?;
    let root = root();
    let lock = std::fs::read(root.join("package-lock.json")).map_err(|e| format!("package-lock.json: {e}"))?;
    let want = format!("{:x}", sha2::Sha256::digest(&lock));
    let stamp = root.join("node_modules/.flexarm-lock-sha256");
    if std::fs::read_to_string(&stamp).is_ok_and(|have| have == want) {
        return Ok(());
    }
    run("npm", &["ci", "--no-audit", "--no-fund"])?;
    std::fs::write(&stamp, want).map_err(|e| format!("{}: {e}", stamp.display()))
}

/// The npm packages' modules the page imports, copied from node_modules into the
/// page's folder (git-ignored) so that the page served as it is, esbuild's bundles
/// and node's tests resolve them alike: (from, to), relative to the repository root.
const VENDORED: [(&str, &str); 1] = [("node_modules/@paulmillr/qr/esm/index.js", "www/vendor/qr.js")];

/// Copies [`VENDORED`] into www/vendor/ (after `npm ci`, if node_modules lacks them).
pub fn vendor() -> Result<(), String> {
    ensure_npm()?;
    let root = root();
    for (from, to) in VENDORED {
        let (from, to) = (root.join(from), root.join(to));
        std::fs::create_dir_all(to.parent().expect("a file has a folder")).map_err(|e| e.to_string())?;
        std::fs::copy(&from, &to).map_err(|e| format!("{}: {e}", from.display()))?;
    }
    Ok(())
}

/// esbuild from node_modules.
fn esbuild(args: &[&str]) -> Result<(), String> {
    ensure_npm()?;
    let bin = root().join("node_modules/.bin/esbuild");
    run(path_str(&bin)?, args)
}

/// Bundles `entry` (under www/) with everything it imports into `out`, as an ES
/// module (`esm`) or a classic script (`iife`), minified.
pub fn bundle(entry: &str, out: &Path, format: &str) -> Result<(), String> {
    let entry = root().join("www").join(entry);
    esbuild(&[
        path_str(&entry)?,
        "--bundle",
        "--minify",
        "--target=es2022",
        &format!("--format={format}"),
        // Offline, import.meta is empty: the code reads it only where it is served.
        "--log-override:empty-import-meta=silent",
        &format!("--outfile={}", path_str(out)?),
    ])
}

/// The files `dist/` holds, relative to it, with where each comes from: the page,
/// its style, icon, wasm and the About panel's diagram as they are, and the two
/// bundles (page and worker).
pub fn dist_files(dist: &Path) -> Result<Vec<PathBuf>, String> {
    let root = root();
    let mut written = Vec::new();
    for file in ["index.html", "www/style.css", "www/favicon.svg", "www/pkg/flexarm_bg.wasm", "docs/diagram.svg"] {
        let to = dist.join(file);
        std::fs::create_dir_all(to.parent().expect("a file has a folder")).map_err(|e| e.to_string())?;
        std::fs::copy(root.join(file), &to).map_err(|e| format!("{file}: {e}"))?;
        written.push(to);
    }
    for (entry, out) in [("app.js", "www/app.js"), ("engine/worker.js", "www/engine/worker.js")] {
        let to = dist.join(out);
        bundle(entry, &to, "esm")?;
        written.push(to);
    }
    Ok(written)
}

/// The offline file's one script: the wasm as base64, the worker's bundle as a string
/// (started from a blob URL) and the model's diagram (docs/diagram.svg, which the
/// About panel shows), then the page's bundle.
pub fn offline_script(wasm: &[u8]) -> Result<String, String> {
    use base64::Engine;
    let out = root().join("target/offline");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    bundle("app.js", &out.join("app.js"), "iife")?;
    bundle("engine/worker.js", &out.join("worker.js"), "iife")?;
    let read = |p: PathBuf| std::fs::read_to_string(&p).map_err(|e| format!("{}: {e}", p.display()));
    let app = read(out.join("app.js"))?;
    let worker = read(out.join("worker.js"))?;
    // As a JS string literal; "</" never appears raw, so the inline script cannot end early.
    let worker = js_string(&worker);
    let diagram = js_string(&read(root().join("docs/diagram.svg"))?);
    let encoded = base64::engine::general_purpose::STANDARD.encode(wasm);
    Ok(format!("globalThis.FLEXARM_OFFLINE={{wasm:\"{encoded}\",worker:{worker},diagram:{diagram}}};\n{app}"))
}

/// A JavaScript string literal of `text`, with `<` escaped.
fn js_string(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 16);
    out.push('"');
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '<' => out.push_str("\\x3c"),
            '\u{2028}' => out.push_str("\\u2028"),
            '\u{2029}' => out.push_str("\\u2029"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// eslint over the page's modules (eslint.config.js), with no warning allowed.
pub fn eslint() -> Result<(), String> {
    ensure_npm()?;
    let bin = root().join("node_modules/.bin/eslint");
    run(path_str(&bin)?, &["--max-warnings", "0", "."])
}

/// Runs node's test runner on the page's pure modules (www/tests/); adds its counts
/// to `totals` (passed, failed).
pub fn node_tests(totals: &mut (usize, usize)) -> Result<(), String> {
    ensure_apt(&[("node", "nodejs")])?;
    let dir = root().join("www/tests");
    eprintln!("+ node --test www/tests/");
    let output = Command::new("node")
        .args(["--test", "--test-reporter=tap", path_str(&dir)?])
        .current_dir(root())
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run node: {e}"))?;
    let text = String::from_utf8_lossy(&output.stdout);
    print!("{text}");
    let count = |word: &str| {
        text.lines().find_map(|l| l.strip_prefix(word)).and_then(|n| n.trim().parse::<usize>().ok()).unwrap_or(0)
    };
    let (pass, fail) = (count("# pass "), count("# fail "));
    println!("node: {pass} passed, {fail} failed");
    totals.0 += pass;
    totals.1 += fail;
    if output.status.success() {
        Ok(())
    } else {
        Err("node --test failed".to_string())
    }
}
