//! The W3C Nu HTML checker (vnu.jar from the npm package `vnu-jar`, pinned in
//! package-lock.json; it needs Java, Debian's `default-jre-headless`) on `index.html`
//! and every page of `dist/docs/`: no error may remain; its warnings are listed.

use std::path::{Path, PathBuf};
use std::process::Command;

use super::{ensure_apt, path_str};

/// One message of the checker.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    /// The file, relative to the repository root.
    pub file: String,
    /// The line it ends on (0 when vnu gives none).
    pub line: u64,
    /// True for an error, false for a warning or a note.
    pub error: bool,
    /// vnu's message.
    pub message: String,
}

/// The files checked: the repository's `index.html` (which `dist/` copies as it is)
/// and every `.html` page of `dist/docs/`.
pub fn files(root: &Path) -> Result<Vec<PathBuf>, String> {
    let docs = root.join("dist/docs");
    let mut files = vec![root.join("index.html")];
    let entries = std::fs::read_dir(&docs).map_err(|e| format!("{}: {e} (run `cargo xtask dist`)", docs.display()))?;
    let mut pages: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "html"))
        .collect();
    if pages.is_empty() {
        return Err(format!("{} holds no page (run `cargo xtask dist`)", docs.display()));
    }
    pages.sort();
    files.extend(pages);
    Ok(files)
}

/// Runs vnu on [`files`]; prints every finding; fails on any error.
pub fn check(root: &Path) -> Result<(), String> {
    ensure_apt(&[("java", "default-jre-headless")])?;
    crate::page::ensure_npm()?;
    let jar = root.join("node_modules/vnu-jar/build/dist/vnu.jar");
    let files = files(root)?;
    let mut args =
        vec!["-jar".to_string(), path_str(&jar)?.to_string(), "--format".into(), "json".into(), "--stdout".into()];
    for file in &files {
        args.push(path_str(file)?.to_string());
    }
    eprintln!("+ java -jar {} --format json --stdout ({} files)", jar.display(), files.len());
    // vnu exits 1 when it reports an error; its JSON says which.
    let output =
        Command::new("java").args(&args).current_dir(root).output().map_err(|e| format!("cannot run java: {e}"))?;
    let findings = parse(&String::from_utf8_lossy(&output.stdout), root)
        .map_err(|e| format!("{e}; vnu's stderr: {}", String::from_utf8_lossy(&output.stderr)))?;
    for f in &findings {
        println!("vnu: {}:{}: {}: {}", f.file, f.line, if f.error { "error" } else { "warning" }, f.message);
    }
    let errors = findings.iter().filter(|f| f.error).count();
    println!("vnu: {} files, {errors} errors, {} warnings", files.len(), findings.len() - errors);
    if errors > 0 {
        return Err(format!("the Nu HTML checker found {errors} errors (listed above)"));
    }
    Ok(())
}

/// vnu's JSON report as findings, each file relative to `root`.
fn parse(json: &str, root: &Path) -> Result<Vec<Finding>, String> {
    let report: serde_json::Value =
        serde_json::from_str(json).map_err(|e| format!("vnu printed no JSON report ({e}): {json}"))?;
    let messages = report["messages"].as_array().ok_or("vnu's report has no messages list")?;
    let prefix = format!("file:{}/", root.display());
    Ok(messages
        .iter()
        .map(|m| {
            let url = m["url"].as_str().unwrap_or("");
            Finding {
                file: url.strip_prefix(&prefix).unwrap_or(url).to_string(),
                line: m["lastLine"].as_u64().unwrap_or(0),
                // "non-document-error" (an unreadable file, a network error) is an error too.
                error: matches!(m["type"].as_str(), Some("error" | "non-document-error")),
                message: m["message"].as_str().unwrap_or("").to_string(),
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_is_read_with_every_error_and_warning() {
        let root = Path::new("/repo");
        let json = r#"{"messages":[
                {"type":"error","url":"file:/repo/index.html","lastLine":63,"message":"Stray start tag div."},
                {"type":"error","url":"file:/repo/dist/docs/model.html","lastLine":5,"message":"Stray end tag p."},
                {"type":"info","subType":"warning","url":"file:/repo/index.html","lastLine":11,"message":"w"},
                {"type":"non-document-error","url":"file:/repo/dist/docs/gone.html","message":"File not found."}
            ]}"#;
        let findings = parse(json, root).unwrap();
        assert_eq!(findings[0].file, "index.html");
        assert_eq!(findings[0].line, 63);
        let errors: Vec<&str> = findings.iter().filter(|f| f.error).map(|f| f.file.as_str()).collect();
        assert_eq!(errors, ["index.html", "dist/docs/model.html", "dist/docs/gone.html"]);
        assert_eq!(findings.iter().filter(|f| !f.error).count(), 1);
        assert!(parse("not json", root).is_err());
    }
}
