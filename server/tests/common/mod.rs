//! What the server tests share: a site laid out as the repository is (the page plus
//! files that must never be served), and a raw HTTP/1.1 client that reads exactly one
//! response, so each test sees the bytes on the wire.

#![allow(dead_code)] // each test file uses its own part

use std::io::{self, BufRead, BufReader, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// The page's Content-Security-Policy in the fixture's index.html.
pub const PAGE_CSP: &str = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; object-src 'none'";
/// The offline page's own policy.
pub const OFFLINE_CSP: &str = "default-src 'none'; script-src 'sha256-AAAA' 'wasm-unsafe-eval'";
/// The size of the fixture's wasm file: large enough that 100 of them overflow any
/// socket buffer.
pub const WASM_BYTES: usize = 512 * 1024;

/// A temporary folder laid out as the repository (and so as `dist/`): the page's
/// files, and files a server must never send.
pub struct Fixture {
    pub dir: tempfile::TempDir,
}

impl Fixture {
    pub fn new() -> Fixture {
        let dir = tempfile::tempdir().expect("a temporary folder");
        let fixture = Fixture { dir };
        fixture.write(
            "index.html",
            format!(
                "<!doctype html><html><head>\n<meta http-equiv=\"Content-Security-Policy\"\n      content=\"{PAGE_CSP}\">\n<title>t</title></head><body>page</body></html>\n"
            )
            .as_bytes(),
        );
        fixture.write(
            "flexarm-offline.html",
            format!("<!doctype html><meta http-equiv=\"Content-Security-Policy\" content=\"{OFFLINE_CSP}\"><p>offline")
                .as_bytes(),
        );
        fixture.write("www/app.js", b"import init from './pkg/flexarm.js';\n");
        fixture.write("www/style.css", b"body { margin: 0 }\n");
        fixture.write("www/favicon.svg", b"<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n");
        fixture.write("www/pkg/flexarm.js", b"export default async function init() {}\n");
        fixture.write("www/pkg/flexarm_bg.wasm", &wasm_bytes());
        fixture.write("www/data.json", b"{}\n");
        for secret in [
            ".git/config",
            ".git/HEAD",
            ".env",
            "Cargo.lock",
            "Cargo.toml",
            "src/main.rs",
            "target/release/flexarm",
            "server/Cargo.toml",
            "www/.hidden",
            "docs/notes.md",
        ] {
            fixture.write(secret, b"SECRET");
        }
        fixture
    }

    /// The folder.
    pub fn root(&self) -> &Path {
        self.dir.path()
    }

    /// Writes a file (and its folders) under the folder.
    pub fn write(&self, rel: &str, bytes: &[u8]) -> PathBuf {
        let path = self.root().join(rel);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, bytes).unwrap();
        path
    }
}

/// A wasm module header followed by pseudo-random bytes (incompressible, like code).
pub fn wasm_bytes() -> Vec<u8> {
    let mut bytes = b"\0asm\x01\0\0\0".to_vec();
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    while bytes.len() < WASM_BYTES {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        bytes.push((state >> 24) as u8);
    }
    bytes
}

/// One HTTP response as read from the wire.
#[derive(Debug)]
pub struct Reply {
    pub status: u16,
    /// Header names in lower case, in order.
    pub headers: Vec<(String, String)>,
    pub body: Vec<u8>,
}

impl Reply {
    /// The value of a header, if present once.
    pub fn header(&self, name: &str) -> Option<&str> {
        let mut found = self.headers.iter().filter(|(n, _)| n.eq_ignore_ascii_case(name));
        let first = found.next().map(|(_, v)| v.as_str());
        assert!(found.next().is_none(), "{name} appears more than once: {:?}", self.headers);
        first
    }
}

/// A connection to the server with a read timeout (a test fails, never hangs).
pub fn connect(port: u16) -> TcpStream {
    let stream = TcpStream::connect(("127.0.0.1", port)).expect("the server accepts");
    stream.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
    stream
}

/// The raw request `method target` with these extra header lines (each "Name: value").
pub fn request(method: &str, target: &str, headers: &[&str]) -> String {
    let mut text = format!("{method} {target} HTTP/1.1\r\n");
    for line in headers {
        text.push_str(line);
        text.push_str("\r\n");
    }
    text.push_str("\r\n");
    text
}

/// Reads one response; `head` says it answers a HEAD request (no body).
pub fn read_reply(reader: &mut impl BufRead, head: bool) -> io::Result<Reply> {
    let mut line = String::new();
    reader.read_line(&mut line)?;
    if line.is_empty() {
        return Err(io::Error::new(io::ErrorKind::UnexpectedEof, "the server closed the connection"));
    }
    let status = line
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidData, format!("status line {line:?}")))?;
    let mut headers = Vec::new();
    loop {
        line.clear();
        reader.read_line(&mut line)?;
        let trimmed = line.trim_end();
        if trimmed.is_empty() {
            break;
        }
        let (name, value) = trimmed.split_once(':').expect("a header line");
        headers.push((name.trim().to_ascii_lowercase(), value.trim().to_string()));
    }
    let length = headers.iter().find(|(n, _)| n == "content-length").map(|(_, v)| v.parse::<usize>().unwrap());
    let mut body = vec![0; if head { 0 } else { length.unwrap_or(0) }];
    reader.read_exact(&mut body)?;
    Ok(Reply { status, headers, body })
}

/// Sends one request on a new connection and reads its response.
pub fn send(port: u16, method: &str, target: &str, headers: &[&str]) -> Reply {
    let mut stream = connect(port);
    stream.write_all(request(method, target, headers).as_bytes()).unwrap();
    read_reply(&mut BufReader::new(stream), method == "HEAD").expect("a response")
}

/// `GET target` with the server's own Host and any extra header lines.
pub fn get(port: u16, target: &str, headers: &[&str]) -> Reply {
    let host = format!("Host: 127.0.0.1:{port}");
    let mut all = vec![host.as_str()];
    all.extend_from_slice(headers);
    send(port, "GET", target, &all)
}
