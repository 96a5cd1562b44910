//! What `cargo xtask dist` adds for static hosts once `dist/` holds the page: a
//! brotli and a gzip sibling of every text file and the wasm (best compression; the
//! flexarm server, and hosts that look for them, send them to clients that accept
//! them), and `dist/_headers` (Netlify and Cloudflare Pages) with the headers the
//! flexarm server sends: each HTML page's own Content-Security-Policy, read from its
//! meta tag, `nosniff` and the referrer policy.

use std::io::Write;
use std::path::{Path, PathBuf};

use flexarm_server::{content_type, is_compressible, meta_csp, SECURITY_HEADERS};

/// Writes the precompressed siblings and `_headers` into `dist`.
pub fn finish(dist: &Path) -> Result<(), String> {
    let mut files = Vec::new();
    collect_files(dist, &mut files)?;
    let (mut plain, mut compressed) = (0usize, 0usize);
    for file in &files {
        let name = file.to_string_lossy();
        if name.ends_with(".br") || name.ends_with(".gz") || !is_compressible(&content_type(file)) {
            continue;
        }
        let bytes = std::fs::read(file).map_err(|e| format!("{}: {e}", file.display()))?;
        let brotli = brotli_best(&bytes)?;
        write(&sibling(file, ".br"), &brotli)?;
        write(&sibling(file, ".gz"), &gzip_best(&bytes)?)?;
        plain += bytes.len();
        compressed += brotli.len();
    }
    let headers = headers_file(dist, &files)?;
    write(&dist.join("_headers"), headers.as_bytes())?;
    println!(
        "dist: precompressed {:.0} KB of text and wasm to {:.0} KB (brotli), and wrote _headers",
        plain as f64 / 1024.0,
        compressed as f64 / 1024.0
    );
    Ok(())
}

/// Brotli at quality 11 with a 16 MB window: the smallest it makes.
fn brotli_best(bytes: &[u8]) -> Result<Vec<u8>, String> {
    let params =
        brotli::enc::BrotliEncoderParams { quality: 11, lgwin: 24, size_hint: bytes.len(), ..Default::default() };
    let mut out = Vec::new();
    brotli::BrotliCompress(&mut &bytes[..], &mut out, &params).map_err(|e| format!("brotli: {e}"))?;
    Ok(out)
}

/// gzip at level 9, with no file name and time in its header (the same bytes every build).
fn gzip_best(bytes: &[u8]) -> Result<Vec<u8>, String> {
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    encoder.write_all(bytes).and_then(|()| encoder.finish()).map_err(|e| format!("gzip: {e}"))
}

/// The text of `_headers`: the security headers for every path, and for each HTML
/// page's paths (and `/www/*`, whose scripts a worker would run) the policy of its
/// meta tag. No path gets two policies: hosts join repeated headers, and a browser
/// enforces every policy it is sent.
fn headers_file(dist: &Path, files: &[PathBuf]) -> Result<String, String> {
    let policy = |rel: &str| -> Result<Option<String>, String> {
        let html = std::fs::read_to_string(dist.join(rel)).map_err(|e| format!("{rel}: {e}"))?;
        Ok(meta_csp(&html))
    };
    let page = policy("index.html")?.ok_or("dist/index.html has no Content-Security-Policy meta tag")?;
    let mut text = String::from(
        "# Headers for Netlify and Cloudflare Pages, written by `cargo xtask dist`: each\n# page's Content-Security-Policy is the one of its meta tag.\n/*\n",
    );
    for (name, value) in SECURITY_HEADERS {
        text.push_str(&format!("  {name}: {value}\n"));
    }
    let mut rules = vec![("/".to_string(), page.clone()), ("/www/*".to_string(), page.clone())];
    let mut pages: Vec<String> = files
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "html"))
        .filter_map(|f| f.strip_prefix(dist).ok())
        .map(|rel| rel.components().map(|c| c.as_os_str().to_string_lossy()).collect::<Vec<_>>().join("/"))
        .filter(|rel| !rel.starts_with("www/"))
        .collect();
    pages.sort();
    for rel in pages {
        let own = policy(&rel)?.unwrap_or_else(|| page.clone());
        rules.push((format!("/{rel}"), own));
    }
    for (path, csp) in rules {
        text.push_str(&format!("{path}\n  Content-Security-Policy: {csp}\n"));
    }
    Ok(text)
}

/// Every file under `folder`, recursively.
fn collect_files(folder: &Path, files: &mut Vec<PathBuf>) -> Result<(), String> {
    let entries = std::fs::read_dir(folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    for entry in entries {
        let entry = entry.map_err(|e| e.to_string())?;
        let path = entry.path();
        if entry.file_type().map_err(|e| e.to_string())?.is_dir() {
            collect_files(&path, files)?;
        } else {
            files.push(path);
        }
    }
    files.sort();
    Ok(())
}

fn sibling(file: &Path, suffix: &str) -> PathBuf {
    let mut name = file.as_os_str().to_owned();
    name.push(suffix);
    PathBuf::from(name)
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    fn site() -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        let put = |rel: &str, text: &str| {
            let path = dir.path().join(rel);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, text).unwrap();
        };
        put("index.html", "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'self'\">page page page");
        put("flexarm-offline.html", "<meta http-equiv=\"Content-Security-Policy\" content=\"script-src 'sha256-x'\">");
        put("docs/model.html", "<title>no policy of its own</title>");
        put("www/app.js", &"const a = 1;\n".repeat(200));
        put("www/pkg/flexarm_bg.wasm", "\0asm\u{1}\0\0\0");
        put("www/shot.png", "not text");
        dir
    }

    #[test]
    fn every_text_file_and_the_wasm_get_both_siblings_that_decompress_to_it() {
        let dir = site();
        finish(dir.path()).unwrap();
        for rel in ["index.html", "flexarm-offline.html", "docs/model.html", "www/app.js", "www/pkg/flexarm_bg.wasm"] {
            let original = std::fs::read(dir.path().join(rel)).unwrap();
            let mut from_brotli = Vec::new();
            let br = std::fs::read(dir.path().join(format!("{rel}.br"))).unwrap();
            brotli::Decompressor::new(&br[..], 4096).read_to_end(&mut from_brotli).unwrap();
            assert_eq!(from_brotli, original, "{rel}.br");
            let mut from_gzip = Vec::new();
            let gz = std::fs::read(dir.path().join(format!("{rel}.gz"))).unwrap();
            flate2::read::GzDecoder::new(&gz[..]).read_to_end(&mut from_gzip).unwrap();
            assert_eq!(from_gzip, original, "{rel}.gz");
        }
        assert!(std::fs::metadata(dir.path().join("www/app.js.br")).unwrap().len() < 200);
        assert!(!dir.path().join("www/shot.png.br").exists() && !dir.path().join("_headers.br").exists());
    }

    #[test]
    fn headers_give_each_page_its_own_policy_once() {
        let dir = site();
        finish(dir.path()).unwrap();
        let text = std::fs::read_to_string(dir.path().join("_headers")).unwrap();
        let rules: Vec<(&str, Vec<&str>)> =
            text.split('\n').filter(|l| !l.starts_with('#') && !l.is_empty()).fold(Vec::new(), |mut rules, line| {
                match line.strip_prefix("  ") {
                    Some(header) => rules.last_mut().unwrap().1.push(header),
                    None => rules.push((line, Vec::new())),
                }
                rules
            });
        let headers_of = |path: &str| rules.iter().find(|(p, _)| *p == path).map(|(_, h)| h.clone()).unwrap();
        assert_eq!(headers_of("/*"), ["X-Content-Type-Options: nosniff", "Referrer-Policy: no-referrer"]);
        let page = "Content-Security-Policy: default-src 'self'";
        assert_eq!(headers_of("/"), [page]);
        assert_eq!(headers_of("/index.html"), [page]);
        assert_eq!(headers_of("/www/*"), [page]);
        assert_eq!(headers_of("/docs/model.html"), [page]);
        assert_eq!(headers_of("/flexarm-offline.html"), ["Content-Security-Policy: script-src 'sha256-x'"]);
        // Only "/*" is a wildcard that could overlap another rule, and it sets no policy.
        assert_eq!(rules.iter().filter(|(_, h)| h.iter().any(|h| h.starts_with("Content-Security-Policy"))).count(), 5);
    }
}
