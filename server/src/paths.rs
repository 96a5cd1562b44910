//! From a request's URL path to a file inside the served folder: percent-decode each
//! segment, refuse what no page needs (dot segments, hidden names, backslashes, NUL,
//! control characters), apply the allow-list, then resolve on disk (symbolic links
//! included) and refuse anything whose real path leaves the folder or the allow-list.

use std::io;
use std::path::{Path, PathBuf};

/// Why a URL path is not served.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Refusal {
    /// The path is malformed or names something no page asks for (400).
    BadRequest(&'static str),
    /// Nothing is served there (404): missing, outside the allow-list, hidden, or a
    /// link that leads out of the folder. One answer for all, so a probe learns nothing.
    NotFound,
    /// The server has no file descriptor left to open the file (503).
    Busy,
}

/// The files a URL may name, relative to the served folder: an entry ending in `/` is
/// a folder and everything under it, any other entry one file.
#[derive(Debug, Clone)]
pub struct AllowList(Vec<String>);

impl AllowList {
    /// An allow-list of the given entries ("index.html", "www/").
    pub fn new<S: Into<String>>(entries: impl IntoIterator<Item = S>) -> Self {
        AllowList(entries.into_iter().map(|e| e.into().trim_start_matches('/').to_string()).collect())
    }

    /// Whether the relative path `rel` (segments joined by `/`) is allowed.
    pub fn allows(&self, rel: &str) -> bool {
        self.0.iter().any(|entry| if entry.ends_with('/') { rel.starts_with(entry.as_str()) } else { rel == entry })
    }

    /// The entries, as given.
    pub fn entries(&self) -> &[String] {
        &self.0
    }
}

/// The relative file path (segments joined by `/`) that the URL path `url_path` names
/// under the mount point `mount` ("/" or "/flexarm/"); a path ending in `/` names its
/// `index.html`. Each segment is percent-decoded first, then checked.
pub fn relative_path(url_path: &str, mount: &str, allow: &AllowList) -> Result<String, Refusal> {
    let rest = url_path.strip_prefix(mount).ok_or(Refusal::NotFound)?;
    let (rest, index) = match rest.strip_suffix('/') {
        Some(folder) => (folder, true),
        None => (rest, rest.is_empty()),
    };
    let mut segments = Vec::new();
    if !rest.is_empty() {
        for raw in rest.split('/') {
            segments.push(checked_segment(raw)?);
        }
    }
    if index {
        segments.push("index.html".to_string());
    }
    let rel = segments.join("/");
    if allow.allows(&rel) {
        Ok(rel)
    } else {
        Err(Refusal::NotFound)
    }
}

/// One decoded path segment, or why it is refused.
fn checked_segment(raw: &str) -> Result<String, Refusal> {
    if raw.is_empty() {
        return Err(Refusal::BadRequest("empty path segment"));
    }
    let bytes = percent_decode(raw).ok_or(Refusal::BadRequest("broken percent escape"))?;
    let text = String::from_utf8(bytes).map_err(|_| Refusal::BadRequest("path is not UTF-8"))?;
    if text.chars().any(|c| c == '/' || c == '\\' || c.is_control()) {
        return Err(Refusal::BadRequest("slash, backslash or control character in a path segment"));
    }
    if text == "." || text == ".." {
        return Err(Refusal::BadRequest("dot segment"));
    }
    if text.starts_with('.') {
        return Err(Refusal::NotFound);
    }
    Ok(text)
}

/// The bytes of a percent-encoded text, or `None` for an escape that is not `%` and two
/// hex digits.
pub fn percent_decode(text: &str) -> Option<Vec<u8>> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3)?;
            let digit = |b: u8| (b as char).to_digit(16);
            out.push((digit(hex[0])? * 16 + digit(hex[1])?) as u8);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(out)
}

/// A file found on disk for a request.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Resolved {
    /// Its real path (no symbolic link left in it).
    pub path: PathBuf,
    /// Its real path relative to the served folder, segments joined by `/`.
    pub rel: String,
}

/// The real file that `rel` names under the canonical folder `root`: every symbolic
/// link is followed, and the result must be a regular file whose real path is still
/// inside `root`, allowed, and with no hidden segment.
pub fn resolve(root: &Path, rel: &str, allow: &AllowList) -> Result<Resolved, Refusal> {
    let path = root.join(rel).canonicalize().map_err(|e| refusal_of(&e))?;
    let inside = path.strip_prefix(root).map_err(|_| Refusal::NotFound)?;
    let mut parts = Vec::new();
    for part in inside.components() {
        let name = part.as_os_str().to_str().ok_or(Refusal::NotFound)?;
        if name.starts_with('.') {
            return Err(Refusal::NotFound);
        }
        parts.push(name);
    }
    let real_rel = parts.join("/");
    if !allow.allows(&real_rel) || !path.is_file() {
        return Err(Refusal::NotFound);
    }
    Ok(Resolved { path, rel: real_rel })
}

/// A precompressed sibling of the real file `path` (`FILE.br`, `FILE.gz`): it must be
/// a regular file right beside it, itself no symbolic link.
pub fn sibling(path: &Path, suffix: &str) -> Option<PathBuf> {
    let mut name = path.as_os_str().to_owned();
    name.push(suffix);
    let candidate = PathBuf::from(name);
    let real = candidate.canonicalize().ok()?;
    (real == candidate && real.is_file()).then_some(real)
}

/// The refusal for an error of the file system.
pub fn refusal_of(error: &io::Error) -> Refusal {
    // Out of file descriptors (for the process or the system): a passing state.
    if matches!(error.raw_os_error(), Some(libc::EMFILE | libc::ENFILE)) {
        Refusal::Busy
    } else {
        Refusal::NotFound
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn page() -> AllowList {
        AllowList::new(["index.html", "www/", "flexarm-offline.html"])
    }

    #[test]
    fn decodes_then_checks_each_segment() {
        let rel = |p: &str| relative_path(p, "/", &page());
        assert_eq!(rel("/"), Ok("index.html".to_string()));
        assert_eq!(rel("/www/app.js"), Ok("www/app.js".to_string()));
        assert_eq!(rel("/www/a%20b.js"), Ok("www/a b.js".to_string()));
        assert_eq!(rel("/%77ww/%41pp.js"), Ok("www/App.js".to_string()));
        assert_eq!(rel("/www/caf%C3%A9.css"), Ok("www/café.css".to_string()));
        assert_eq!(rel("/www/pkg/"), Ok("www/pkg/index.html".to_string()));
        assert_eq!(rel("/flexarm-offline.html"), Ok("flexarm-offline.html".to_string()));
    }

    #[test]
    fn refuses_traversal_however_it_is_spelt() {
        let rel = |p: &str| relative_path(p, "/", &page());
        for path in [
            "/..",
            "/../Cargo.toml",
            "/www/../Cargo.toml",
            "/www/%2e%2e/Cargo.toml",
            "/www/%2E%2E/Cargo.toml",
            "/www/.%2e/Cargo.toml",
            "/www/..%2fCargo.toml",
            "/www%2f..%2fCargo.toml",
            "/www/..%5cCargo.toml",
            "/www\\..\\Cargo.toml",
            "/www/app.js%00.html",
            "/www/%0a",
            "/www/./app.js",
            "/www//app.js",
            "/www/%zz",
            "/www/%4",
            "/www/%",
            "/www/%ff",
        ] {
            assert!(matches!(rel(path), Err(Refusal::BadRequest(_))), "{path}: {:?}", rel(path));
        }
    }

    #[test]
    fn serves_only_the_allow_list() {
        let rel = |p: &str| relative_path(p, "/", &page());
        for path in [
            "/.git/config",
            "/%2egit/config",
            "/www/.hidden",
            "/Cargo.lock",
            "/Cargo.toml",
            "/src/lib.rs",
            "/target/release/flexarm",
            "/index.html.bak",
            "/wwwx/app.js",
            "/www",
            "/dist/",
        ] {
            assert_eq!(rel(path), Err(Refusal::NotFound), "{path}");
        }
    }

    #[test]
    fn a_mount_point_hides_everything_else() {
        let rel = |p: &str| relative_path(p, "/flexarm/", &page());
        assert_eq!(rel("/flexarm/"), Ok("index.html".to_string()));
        assert_eq!(rel("/flexarm/www/app.js"), Ok("www/app.js".to_string()));
        assert_eq!(rel("/index.html"), Err(Refusal::NotFound));
        assert_eq!(rel("/flexarm"), Err(Refusal::NotFound));
    }

    #[test]
    fn percent_decoding_is_exact() {
        assert_eq!(percent_decode("a%2Fb%2fc"), Some(b"a/b/c".to_vec()));
        assert_eq!(percent_decode("%00"), Some(vec![0]));
        assert_eq!(percent_decode("100%"), None);
        assert_eq!(percent_decode("%g0"), None);
        assert_eq!(percent_decode("+"), Some(b"+".to_vec()));
    }
}
