//! The page's WebAssembly: the bindings built for wasm32 with the `web` profile
//! (Cargo.toml), optimised by binaryen's wasm-opt, then given wasm-bindgen's JS glue.
//! Two builds: the page's own, into www/pkg/, held under a size limit and checked to
//! export nothing for testing; and the page tests' (the `testing` feature, whose
//! `panicForTesting` lets a test panic inside the worker), into target/testing-pkg/.

use std::path::{Path, PathBuf};

use super::{cargo, ensure_apt, ensure_wasm_bindgen, ensure_wasm_target, path_str, root, run};

/// The largest wasm file the page may load (it is about 458 KB, 165 KB with brotli:
/// the charts, their words and the figures beside them, which it writes too).
pub const WASM_LIMIT_BYTES: u64 = 470 * 1024;

/// The export that only the page tests' wasm has.
const TESTING_EXPORT: &str = "panicForTesting";

/// Where the page tests' wasm and its glue go (`flexarm.js`, `flexarm_bg.wasm`, as
/// in www/pkg/).
pub fn testing_pkg() -> PathBuf {
    root().join("target/testing-pkg")
}

/// Builds the page's wasm into www/pkg/ (and copies the vendored modules into
/// www/vendor/); fails over [`WASM_LIMIT_BYTES`] or if it exports [`TESTING_EXPORT`].
pub fn build_page() -> Result<(), String> {
    crate::page::vendor()?;
    let pkg = root().join("www/pkg");
    let wasm = build(&[], &pkg)?;
    let size = wasm.len() as u64;
    println!("wasm: {} is {:.1} KB (limit {} KB)", pkg.display(), size as f64 / 1024.0, WASM_LIMIT_BYTES / 1024);
    check_page_wasm(&wasm)
}

/// Builds the edit loop's wasm into www/pkg/: the `wasm-fast` profile (no link-time
/// optimisation, parallel codegen) and no wasm-opt; its size is not checked, its
/// exports are.
pub fn build_fast() -> Result<(), String> {
    crate::page::vendor()?;
    ensure_wasm_target()?;
    ensure_wasm_bindgen()?;
    cargo(&[
        "build",
        "--profile",
        "wasm-fast",
        "--target",
        "wasm32-unknown-unknown",
        "--lib",
        "--no-default-features",
    ])?;
    let built = root().join("target/wasm32-unknown-unknown/wasm-fast/flexarm.wasm");
    let pkg = root().join("www/pkg");
    run("wasm-bindgen", &["--target", "web", "--out-dir", path_str(&pkg)?, path_str(&built)?])?;
    let bg = pkg.join("flexarm_bg.wasm");
    let wasm = std::fs::read(&bg).map_err(|e| format!("{}: {e}", bg.display()))?;
    if exports(&wasm)?.iter().any(|name| name == TESTING_EXPORT) {
        return Err(format!("the page's wasm exports {TESTING_EXPORT}: only the `testing` feature may add it"));
    }
    Ok(())
}

/// Builds the page tests' wasm (the `testing` feature) into [`testing_pkg`]; fails
/// if it lacks [`TESTING_EXPORT`].
pub fn build_testing() -> Result<(), String> {
    let pkg = testing_pkg();
    let wasm = build(&["--features", "testing"], &pkg)?;
    if !exports(&wasm)?.iter().any(|name| name == TESTING_EXPORT) {
        return Err(format!("the testing wasm in {} does not export {TESTING_EXPORT}", pkg.display()));
    }
    println!("wasm for the page tests: {}", pkg.display());
    Ok(())
}

/// The page's wasm is within the size limit and exports nothing for testing.
fn check_page_wasm(wasm: &[u8]) -> Result<(), String> {
    if exports(wasm)?.iter().any(|name| name == TESTING_EXPORT) {
        return Err(format!("the page's wasm exports {TESTING_EXPORT}: only the `testing` feature may add it"));
    }
    let size = wasm.len() as u64;
    if size > WASM_LIMIT_BYTES {
        return Err(format!("the wasm file is {size} bytes, over the {WASM_LIMIT_BYTES}-byte limit"));
    }
    Ok(())
}

/// Builds the bindings with extra cargo arguments, optimises the wasm and writes it
/// with its glue into `pkg`; returns the wasm that `pkg` holds.
fn build(extra: &[&str], pkg: &Path) -> Result<Vec<u8>, String> {
    ensure_wasm_target()?;
    ensure_wasm_bindgen()?;
    ensure_apt(&[("wasm-opt", "binaryen")])?;
    let mut args =
        vec!["build", "--profile", "web", "--target", "wasm32-unknown-unknown", "--lib", "--no-default-features"];
    args.extend(extra);
    cargo(&args)?;
    // wasm-opt runs before wasm-bindgen: binaryen 108 (Debian's) mixes up the two
    // tables of a module that wasm-bindgen has already given an externref table.
    let wasm = root().join("target/wasm32-unknown-unknown/web/flexarm.wasm");
    let optimised_dir = root().join("target/wasm-opt");
    std::fs::create_dir_all(&optimised_dir).map_err(|e| e.to_string())?;
    let optimised = optimised_dir.join("flexarm.wasm");
    // Rust's wasm keeps its data from 1 MiB up and its 1 MiB stack below, growing down:
    // only a stack within 1 KiB of overflowing would touch the low 1 KiB, so binaryen
    // may take it as unused and fold constant addresses into loads' and stores' offsets
    // (4.6 KB smaller).
    run("wasm-opt", &["-O3", "--low-memory-unused", "--all-features", path_str(&wasm)?, "-o", path_str(&optimised)?])?;
    run("wasm-bindgen", &["--target", "web", "--out-dir", path_str(pkg)?, path_str(&optimised)?])?;
    let bg = pkg.join("flexarm_bg.wasm");
    let wasm = without_custom_sections(&std::fs::read(&bg).map_err(|e| format!("{}: {e}", bg.display()))?)?;
    std::fs::write(&bg, &wasm).map_err(|e| format!("{}: {e}", bg.display()))?;
    Ok(wasm)
}

/// The sections of a wasm module (id, whole section with its header), in order.
fn sections(wasm: &[u8]) -> Result<Vec<(u8, &[u8])>, String> {
    if wasm.get(..8) != Some(b"\0asm\x01\0\0\0") {
        return Err("not a wasm module (version 1)".to_string());
    }
    let mut at = 8;
    let mut out = Vec::new();
    while at < wasm.len() {
        let start = at;
        let id = wasm[at];
        at += 1;
        let size = leb128(wasm, &mut at)? as usize;
        let end = at.checked_add(size).filter(|&end| end <= wasm.len()).ok_or("a wasm section overruns the file")?;
        out.push((id, &wasm[start..end]));
        at = end;
    }
    Ok(out)
}

/// The module without its custom sections (id 0): wasm-bindgen leaves the names of its
/// shims, the producers and the target features there, which browsers ignore.
fn without_custom_sections(wasm: &[u8]) -> Result<Vec<u8>, String> {
    let mut out = wasm[..8].to_vec();
    for (id, section) in sections(wasm)? {
        if id != 0 {
            out.extend_from_slice(section);
        }
    }
    Ok(out)
}

/// A LEB128 unsigned number of a wasm module at `*at`, which moves past it.
fn leb128(bytes: &[u8], at: &mut usize) -> Result<u64, String> {
    let mut value = 0u64;
    for shift in (0..64).step_by(7) {
        let byte = *bytes.get(*at).ok_or("the wasm ends inside a number")?;
        *at += 1;
        value |= u64::from(byte & 0x7f) << shift;
        if byte & 0x80 == 0 {
            return Ok(value);
        }
    }
    Err("a number in the wasm is longer than 64 bits".to_string())
}

/// The names a wasm module exports, read from its export section (id 7).
fn exports(wasm: &[u8]) -> Result<Vec<String>, String> {
    let Some(&(_, section)) = sections(wasm)?.iter().find(|(id, _)| *id == 7) else { return Ok(Vec::new()) };
    let mut at = 1;
    leb128(section, &mut at)?;
    let count = leb128(section, &mut at)?;
    let mut names = Vec::new();
    for _ in 0..count {
        let len = leb128(section, &mut at)? as usize;
        let name =
            at.checked_add(len).and_then(|stop| section.get(at..stop)).ok_or("an export name overruns its section")?;
        names.push(String::from_utf8_lossy(name).into_owned());
        // The kind (one byte) and the index of what is exported.
        at += len + 1;
        leb128(section, &mut at)?;
    }
    Ok(names)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A module of one export section with functions of the given names.
    fn module(names: &[&str]) -> Vec<u8> {
        let mut section = vec![names.len() as u8];
        for (i, name) in names.iter().enumerate() {
            section.push(name.len() as u8);
            section.extend(name.as_bytes());
            section.extend([0x00, i as u8]);
        }
        let mut wasm = b"\0asm\x01\0\0\0".to_vec();
        // A custom section first (id 0), skipped by its size.
        wasm.extend([0x00, 0x03, 0x01, b'x', 0xff]);
        wasm.push(7);
        wasm.push(section.len() as u8);
        wasm.extend(section);
        wasm
    }

    #[test]
    fn the_export_section_is_read_past_other_sections() {
        assert_eq!(exports(&module(&["simulate", "panicForTesting"])).unwrap(), ["simulate", "panicForTesting"]);
        assert_eq!(exports(b"\0asm\x01\0\0\0").unwrap(), Vec::<String>::new());
        assert!(exports(b"not wasm").is_err());
        let mut cut = module(&["simulate"]);
        cut.truncate(cut.len() - 2);
        assert!(exports(&cut).is_err());
    }

    #[test]
    fn custom_sections_are_dropped_and_the_others_kept_in_order() {
        let wasm = module(&["simulate"]);
        let stripped = without_custom_sections(&wasm).unwrap();
        assert_eq!(sections(&stripped).unwrap().iter().map(|(id, _)| *id).collect::<Vec<_>>(), [7]);
        assert_eq!(exports(&stripped).unwrap(), ["simulate"]);
        assert_eq!(stripped.len(), wasm.len() - 5);
        assert!(without_custom_sections(b"\0asm\x01\0\0\0\x07\x09").is_err());
    }

    #[test]
    fn the_pages_wasm_may_not_export_the_testing_panic() {
        let refused = check_page_wasm(&module(&["simulate", TESTING_EXPORT])).unwrap_err();
        assert!(refused.contains(TESTING_EXPORT), "{refused}");
        assert!(check_page_wasm(&module(&["simulate", "presets"])).is_ok());
        // A name that merely contains it is another export.
        assert!(check_page_wasm(&module(&["panicForTestingLater"])).is_ok());
    }
}
