//! What one server serves, fixed at start: the canonical folder, the mount point, the
//! allow-list, the host names it answers to, and the Content-Security-Policy of each
//! HTML page (read from the page's own meta tag).

use std::collections::HashMap;
use std::io;
use std::path::{Path, PathBuf};

use http::HeaderValue;

use crate::headers::meta_csp;
use crate::paths::{self, AllowList};

/// The served site.
#[derive(Debug)]
pub struct Site {
    /// The served folder, canonical.
    pub root: PathBuf,
    /// The URL path it is served under: "/" or "/flexarm/".
    pub mount: String,
    /// The files a URL may name.
    pub allow: AllowList,
    /// The policy of `index.html`, sent with every response but other HTML pages'.
    page_csp: HeaderValue,
    /// The policy of each HTML page by its real relative path.
    html_csp: HashMap<String, HeaderValue>,
    /// The `Host` values it answers to, lower case.
    hosts: Vec<String>,
}

impl Site {
    /// Reads the site in `root`: fails if the folder or its `index.html` is missing or
    /// the page has no Content-Security-Policy meta tag.
    pub fn new(root: &Path, mount: &str, allow: AllowList, port: u16) -> io::Result<Site> {
        let root = root.canonicalize().map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", root.display())))?;
        let page_csp = policy_of(&root.join("index.html"))?.ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidData,
                format!("{}: no <meta http-equiv=\"Content-Security-Policy\">", root.join("index.html").display()),
            )
        })?;
        let mut html_csp = HashMap::new();
        for rel in html_files(&root, &allow) {
            if let Ok(found) = paths::resolve(&root, &rel, &allow) {
                if let Some(policy) = policy_of(&found.path)? {
                    html_csp.insert(found.rel, policy);
                }
            }
        }
        let mut hosts = vec![format!("127.0.0.1:{port}"), format!("localhost:{port}"), format!("[::1]:{port}")];
        if port == 80 {
            // A browser leaves out the default port, so on port 80 the bare names are the same origin.
            hosts.extend(["127.0.0.1", "localhost", "[::1]"].map(String::from));
        }
        Ok(Site { root, mount: mount.to_string(), allow, page_csp, html_csp, hosts })
    }

    /// Whether a `Host` value (or a request target's authority) names this server.
    pub fn answers_to(&self, host: &str) -> bool {
        self.hosts.iter().any(|h| h.eq_ignore_ascii_case(host))
    }

    /// The Content-Security-Policy to send with the file of real relative path `rel`:
    /// its own for an HTML page with a meta tag, else the page's.
    pub fn csp_for(&self, rel: &str) -> &HeaderValue {
        self.html_csp.get(rel).unwrap_or(&self.page_csp)
    }

    /// The page's policy (that of `index.html`).
    pub fn page_csp(&self) -> &HeaderValue {
        &self.page_csp
    }
}

/// The policy of an HTML file as a header value; `None` if it has no meta tag.
fn policy_of(path: &Path) -> io::Result<Option<HeaderValue>> {
    let html =
        std::fs::read_to_string(path).map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", path.display())))?;
    meta_csp(&html)
        .map(|policy| {
            HeaderValue::from_str(&policy).map_err(|_| {
                io::Error::new(io::ErrorKind::InvalidData, format!("{}: the CSP is not a valid header", path.display()))
            })
        })
        .transpose()
}

/// The relative paths of the allowed `.html` files (folders walked without following
/// links into other folders, hidden names skipped).
fn html_files(root: &Path, allow: &AllowList) -> Vec<String> {
    let mut found = Vec::new();
    for entry in allow.entries() {
        match entry.strip_suffix('/') {
            Some(folder) => walk(root, folder, &mut found),
            None if entry.ends_with(".html") => found.push(entry.clone()),
            None => {}
        }
    }
    found
}

fn walk(root: &Path, folder: &str, found: &mut Vec<String>) {
    let Ok(entries) = std::fs::read_dir(root.join(folder)) else { return };
    for entry in entries.flatten() {
        let Some(name) = entry.file_name().to_str().map(String::from) else { continue };
        if name.starts_with('.') {
            continue;
        }
        let rel = if folder.is_empty() { name.clone() } else { format!("{folder}/{name}") };
        match entry.file_type() {
            Ok(kind) if kind.is_dir() => walk(root, &rel, found),
            Ok(_) if name.ends_with(".html") => found.push(rel),
            _ => {}
        }
    }
}
