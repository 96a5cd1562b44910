//! A small static file server for the page: serves one folder on 127.0.0.1 only,
//! with the right content types (`application/wasm` for WebAssembly), and refuses any
//! path that would leave the folder.

use std::io;
use std::path::{Component, Path, PathBuf};
use std::sync::Arc;
use std::thread::JoinHandle;

use tiny_http::{Header, Method, Response, Server};

/// A running server; it stops when dropped.
pub struct StaticServer {
    server: Arc<Server>,
    port: u16,
    thread: Option<JoinHandle<()>>,
}

impl StaticServer {
    /// Serves `root` on 127.0.0.1:`port` (0 picks a free port) in a background thread.
    pub fn start(root: impl Into<PathBuf>, port: u16) -> io::Result<Self> {
        Self::start_under(root, port, "/")
    }

    /// Serves `root` under the URL path `prefix` (e.g. "/flexarm/"), as a static host
    /// serving a site from a sub-path does; other paths are not found.
    pub fn start_under(root: impl Into<PathBuf>, port: u16, prefix: &str) -> io::Result<Self> {
        let root = root.into();
        let prefix = format!("/{}", prefix.trim_matches('/'));
        let prefix = if prefix == "/" { prefix } else { format!("{prefix}/") };
        let server = Arc::new(Server::http(("127.0.0.1", port)).map_err(io::Error::other)?);
        let port = server.server_addr().to_ip().map(|a| a.port()).unwrap_or(port);
        let worker = Arc::clone(&server);
        let thread = std::thread::spawn(move || {
            for request in worker.incoming_requests() {
                let response = match request.url().strip_prefix(prefix.as_str()) {
                    Some(rest) => respond(&root, request.method(), &format!("/{rest}")),
                    None => Response::from_string("not found").with_status_code(404),
                };
                // A client that went away is not the server's problem.
                let _ = request.respond(response);
            }
        });
        Ok(StaticServer { server, port, thread: Some(thread) })
    }

    /// The port it listens on.
    pub fn port(&self) -> u16 {
        self.port
    }

    /// The base URL, e.g. `http://127.0.0.1:8080/`.
    pub fn url(&self) -> String {
        format!("http://127.0.0.1:{}/", self.port)
    }

    /// Blocks until the server stops (for `cargo xtask serve`).
    pub fn wait(mut self) {
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

impl Drop for StaticServer {
    fn drop(&mut self) {
        self.server.unblock();
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// The content type of a file, by its extension.
pub fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()).unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "wasm" => "application/wasm",
        "json" => "application/json",
        "svg" => "image/svg+xml",
        "png" => "image/png",
        "ico" => "image/x-icon",
        "txt" | "md" => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// The file under `root` that a URL path names, or `None` if it would leave `root`.
pub fn resolve(root: &Path, url: &str) -> Option<PathBuf> {
    let path = url.split(['?', '#']).next().unwrap_or("");
    let mut out = root.to_path_buf();
    for part in Path::new(path.trim_start_matches('/')).components() {
        match part {
            Component::Normal(name) => out.push(name),
            Component::CurDir => {}
            _ => return None,
        }
    }
    if path.split('/').any(|segment| segment == ".." || segment.contains('\\') || segment.contains('%')) {
        return None;
    }
    if out.is_dir() {
        out.push("index.html");
    }
    Some(out)
}

fn respond(root: &Path, method: &Method, url: &str) -> Response<io::Cursor<Vec<u8>>> {
    let text = |code: u16, body: &str| {
        Response::from_string(body)
            .with_status_code(code)
            .with_header(header("Content-Type", "text/plain; charset=utf-8"))
    };
    if !matches!(method, Method::Get | Method::Head) {
        return text(405, "only GET and HEAD");
    }
    let Some(path) = resolve(root, url) else {
        return text(403, "forbidden path");
    };
    match std::fs::read(&path) {
        Ok(bytes) => Response::from_data(bytes)
            .with_header(header("Content-Type", content_type(&path)))
            .with_header(header("Cache-Control", "no-cache")),
        Err(_) => text(404, "not found"),
    }
}

fn header(name: &str, value: &str) -> Header {
    Header::from_bytes(name.as_bytes(), value.as_bytes()).expect("static header names and values are valid")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_stay_inside_the_root() {
        let root = Path::new("/srv/site");
        assert_eq!(resolve(root, "/www/app.js?v=1"), Some(PathBuf::from("/srv/site/www/app.js")));
        assert_eq!(resolve(root, "/../etc/passwd"), None);
        assert_eq!(resolve(root, "/www/../../x"), None);
        assert_eq!(resolve(root, "/%2e%2e/x"), None);
        assert_eq!(content_type(Path::new("a/flexarm_bg.wasm")), "application/wasm");
    }

    /// A raw HTTP/1.0 GET, the whole response as text.
    fn http_get(port: u16, path: &str) -> String {
        use std::io::{Read, Write};
        let mut s = std::net::TcpStream::connect(("127.0.0.1", port)).unwrap();
        write!(s, "GET {path} HTTP/1.0\r\nHost: x\r\n\r\n").unwrap();
        let mut out = String::new();
        s.read_to_string(&mut out).ok();
        out
    }

    #[test]
    fn serves_files_with_their_types_and_refuses_escapes() {
        let dir = std::env::temp_dir().join(format!("flexarm-server-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("pkg")).unwrap();
        std::fs::write(dir.join("index.html"), "<p>hi</p>").unwrap();
        std::fs::write(dir.join("pkg/a.wasm"), [0u8, 97, 115, 109]).unwrap();
        let server = StaticServer::start(&dir, 0).unwrap();
        let get = |path: &str| http_get(server.port(), path);
        let index = get("/");
        assert!(index.starts_with("HTTP/1.0 200") && index.contains("<p>hi</p>"), "{index}");
        assert!(get("/pkg/a.wasm").contains("Content-Type: application/wasm"));
        assert!(get("/../Cargo.toml").starts_with("HTTP/1.0 403"));
        assert!(get("/missing.js").starts_with("HTTP/1.0 404"));
        drop(server);
        let under = StaticServer::start_under(&dir, 0, "/flexarm/").unwrap();
        let get = |path: &str| http_get(under.port(), path);
        assert!(get("/flexarm/").contains("<p>hi</p>"));
        assert!(get("/flexarm/pkg/a.wasm").contains("application/wasm"));
        assert!(get("/index.html").starts_with("HTTP/1.0 404"));
        drop(under);
        std::fs::remove_dir_all(&dir).ok();
    }
}
