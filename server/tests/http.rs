//! What the server sends, request by request: only the page's files, never a link out
//! of its folder, only to its own host names, with the page's headers, and the
//! precompressed file the client accepts: each request a careless or hostile client
//! might send is a test here.

mod common;

use std::io::Write;
use std::os::unix::fs::symlink;

use common::{get, send, Fixture, OFFLINE_CSP, PAGE_CSP};
use flexarm_server::{Config, StaticServer};

fn serve(fixture: &Fixture) -> StaticServer {
    StaticServer::start(fixture.root(), 0).expect("the server starts")
}

#[test]
fn repository_files_are_refused_whatever_the_host() {
    let fixture = Fixture::new();
    let server = serve(&fixture);
    let port = server.port();
    let hosts = [
        format!("127.0.0.1:{port}"),
        format!("localhost:{port}"),
        format!("[::1]:{port}"),
        "evil.example".to_string(),
        format!("evil.example:{port}"),
        "localhost".to_string(),
    ];
    for target in [
        "/.git/config",
        "/.git/HEAD",
        "/.env",
        "/Cargo.lock",
        "/Cargo.toml",
        "/src/main.rs",
        "/target/release/flexarm",
        "/target/",
        "/server/Cargo.toml",
        "/docs/notes.md",
        "/www/.hidden",
        "/%2egit/config",
        "/%2Egit/HEAD",
    ] {
        for host in &hosts {
            let reply = send(port, "GET", target, &[&format!("Host: {host}")]);
            assert!(matches!(reply.status, 400 | 403 | 404 | 421), "{target} with Host {host}: {reply:?}");
            assert!(!String::from_utf8_lossy(&reply.body).contains("SECRET"), "{target}");
        }
    }
    // The page itself is there.
    assert_eq!(get(port, "/", &[]).status, 200);
    assert_eq!(get(port, "/www/pkg/flexarm_bg.wasm", &[]).body, common::wasm_bytes());
}

#[test]
fn percent_encoded_traversal_is_refused() {
    let fixture = Fixture::new();
    let outside = tempfile::NamedTempFile::new().unwrap();
    std::fs::write(outside.path(), "SECRET").unwrap();
    let server = serve(&fixture);
    let port = server.port();
    let escape = outside.path().display().to_string();
    for target in [
        "/../Cargo.toml".to_string(),
        "/www/../Cargo.toml".to_string(),
        "/www/../../../../../../etc/passwd".to_string(),
        "/%2e%2e/Cargo.toml".to_string(),
        "/www/%2e%2e/Cargo.toml".to_string(),
        "/www/%2E%2e/%2e%2E/etc/passwd".to_string(),
        "/www/.%2e/Cargo.toml".to_string(),
        "/www/..%2fCargo.toml".to_string(),
        "/www%2f..%2fCargo.toml".to_string(),
        "/www/..%5cCargo.toml".to_string(),
        "/www/%5c..%5c..%5cCargo.toml".to_string(),
        "/www/app.js%00".to_string(),
        "/www/app.js%00.html".to_string(),
        "/www/%252e%252e/Cargo.toml".to_string(),
        "/www/%c0%ae%c0%ae/Cargo.toml".to_string(),
        "/www/%".to_string(),
        "/www/%zz".to_string(),
        "//etc/passwd".to_string(),
        format!("/{}", escape.trim_start_matches('/')),
        format!("/www/%2e%2e/%2e%2e{}", escape.replace('/', "%2f")),
        format!("/www/%2e%2e/..{escape}"),
    ] {
        let reply = get(port, &target, &[]);
        assert!(matches!(reply.status, 400 | 403 | 404), "{target}: {reply:?}");
        assert!(!String::from_utf8_lossy(&reply.body).contains("SECRET"), "{target}");
        assert!(!String::from_utf8_lossy(&reply.body).contains("root:"), "{target}");
    }
}

#[test]
fn percent_encoded_names_are_decoded_before_they_are_checked() {
    let fixture = Fixture::new();
    fixture.write("www/a b+c.js", b"spaced");
    fixture.write("www/café.css", b"accented");
    let server = serve(&fixture);
    let port = server.port();
    assert_eq!(get(port, "/www/a%20b+c.js", &[]).body, b"spaced");
    assert_eq!(get(port, "/www/caf%C3%A9.css", &[]).body, b"accented");
    assert_eq!(get(port, "/%77ww/%61pp.js", &[]).body, std::fs::read(fixture.root().join("www/app.js")).unwrap());
    assert_eq!(get(port, "/www/app.js?v=1#x", &[]).status, 200);
}

#[test]
fn a_symbolic_link_to_a_file_outside_is_refused() {
    let fixture = Fixture::new();
    let outside = tempfile::NamedTempFile::new().unwrap();
    std::fs::write(outside.path(), "SECRET outside").unwrap();
    symlink(outside.path(), fixture.root().join("www/leak.js")).unwrap();
    symlink("/etc/passwd", fixture.root().join("www/passwd.js")).unwrap();
    // A link inside the folder to a file outside the allow-list, and one to a hidden file.
    symlink(fixture.root().join("Cargo.toml"), fixture.root().join("www/cargo.js")).unwrap();
    symlink(fixture.root().join(".git/config"), fixture.root().join("www/git.js")).unwrap();
    // Also as the precompressed sibling of an allowed file.
    symlink(outside.path(), fixture.root().join("www/app.js.br")).unwrap();
    let server = serve(&fixture);
    let port = server.port();
    for target in ["/www/leak.js", "/www/passwd.js", "/www/cargo.js", "/www/git.js"] {
        let reply = get(port, target, &["Accept-Encoding: br"]);
        assert_eq!(reply.status, 404, "{target}: {reply:?}");
    }
    let app = get(port, "/www/app.js", &["Accept-Encoding: br"]);
    assert_eq!((app.status, app.header("content-encoding")), (200, None), "{app:?}");
    assert!(!String::from_utf8_lossy(&app.body).contains("SECRET"));
}

#[test]
fn a_symbolic_link_to_a_folder_outside_is_refused() {
    let fixture = Fixture::new();
    let outside = tempfile::tempdir().unwrap();
    std::fs::write(outside.path().join("index.html"), "SECRET").unwrap();
    std::fs::write(outside.path().join("x.js"), "SECRET").unwrap();
    symlink(outside.path(), fixture.root().join("www/linked")).unwrap();
    symlink(fixture.root().join("src"), fixture.root().join("www/src")).unwrap();
    let server = serve(&fixture);
    let port = server.port();
    for target in ["/www/linked/x.js", "/www/linked/", "/www/linked/index.html", "/www/src/main.rs"] {
        let reply = get(port, target, &[]);
        assert_eq!(reply.status, 404, "{target}: {reply:?}");
    }
}

#[test]
fn a_symbolic_link_within_the_page_is_followed() {
    let fixture = Fixture::new();
    symlink(fixture.root().join("www/app.js"), fixture.root().join("www/alias.js")).unwrap();
    let server = serve(&fixture);
    let reply = get(server.port(), "/www/alias.js", &[]);
    assert_eq!(reply.status, 200);
    assert_eq!(reply.body, std::fs::read(fixture.root().join("www/app.js")).unwrap());
}

#[test]
fn a_host_other_than_its_own_is_refused() {
    let fixture = Fixture::new();
    let server = serve(&fixture);
    let port = server.port();
    for host in [
        "evil.example".to_string(),
        format!("evil.example:{port}"),
        format!("127.0.0.1.nip.io:{port}"),
        format!("localhost.:{port}"),
        format!("127.0.0.1:{}", port.wrapping_add(1)),
        format!("127.0.0.2:{port}"),
        "localhost".to_string(),
        "127.0.0.1".to_string(),
        format!("[::ffff:127.0.0.1]:{port}"),
        String::new(),
    ] {
        let reply = send(port, "GET", "/", &[&format!("Host: {host}")]);
        assert_eq!(reply.status, 421, "Host {host:?}: {reply:?}");
        assert!(!String::from_utf8_lossy(&reply.body).contains("page"));
    }
    // No Host at all (HTTP/1.0 allows it), and a request target naming another host.
    let mut stream = common::connect(port);
    stream.write_all(b"GET / HTTP/1.0\r\n\r\n").unwrap();
    let reply = common::read_reply(&mut std::io::BufReader::new(stream), false).unwrap();
    assert_eq!(reply.status, 421, "{reply:?}");
    let absolute = send(port, "GET", "http://evil.example/", &[&format!("Host: 127.0.0.1:{port}")]);
    assert_eq!(absolute.status, 421, "{absolute:?}");
    // Its own names, in any case, are answered.
    for host in
        [format!("127.0.0.1:{port}"), format!("localhost:{port}"), format!("LocalHost:{port}"), format!("[::1]:{port}")]
    {
        let reply = send(port, "GET", "/", &[&format!("Host: {host}")]);
        assert_eq!(reply.status, 200, "Host {host}: {reply:?}");
    }
    let absolute = send(port, "GET", &format!("http://localhost:{port}/"), &[&format!("Host: localhost:{port}")]);
    assert_eq!(absolute.status, 200, "{absolute:?}");
}

#[test]
fn every_file_has_its_type_and_the_page_headers() {
    let fixture = Fixture::new();
    let server = serve(&fixture);
    let port = server.port();
    for (target, content_type, csp) in [
        ("/", "text/html; charset=utf-8", PAGE_CSP),
        ("/index.html", "text/html; charset=utf-8", PAGE_CSP),
        ("/flexarm-offline.html", "text/html; charset=utf-8", OFFLINE_CSP),
        ("/www/app.js", "text/javascript; charset=utf-8", PAGE_CSP),
        ("/www/pkg/flexarm.js", "text/javascript; charset=utf-8", PAGE_CSP),
        ("/www/pkg/flexarm_bg.wasm", "application/wasm", PAGE_CSP),
        ("/www/style.css", "text/css; charset=utf-8", PAGE_CSP),
        ("/www/favicon.svg", "image/svg+xml", PAGE_CSP),
        ("/www/data.json", "application/json", PAGE_CSP),
        ("/www/missing.js", "text/plain; charset=utf-8", PAGE_CSP),
        ("/www/%zz", "text/plain; charset=utf-8", PAGE_CSP),
    ] {
        let reply = get(port, target, &[]);
        assert_eq!(reply.header("content-type"), Some(content_type), "{target}");
        assert_eq!(reply.header("content-security-policy"), Some(csp), "{target}");
        assert_eq!(reply.header("x-content-type-options"), Some("nosniff"), "{target}");
        assert_eq!(reply.header("referrer-policy"), Some("no-referrer"), "{target}");
        assert_eq!(reply.header("cache-control"), Some("no-cache"), "{target}");
        if reply.status == 200 {
            let file = if target == "/" { "index.html" } else { target.trim_start_matches('/') };
            assert_eq!(reply.body, std::fs::read(fixture.root().join(file)).unwrap(), "{target}");
            assert_eq!(reply.header("content-length"), Some(reply.body.len().to_string().as_str()));
        }
    }
}

#[test]
fn only_get_and_head_are_answered() {
    let fixture = Fixture::new();
    let server = serve(&fixture);
    let port = server.port();
    let host = format!("Host: 127.0.0.1:{port}");
    for method in ["POST", "PUT", "DELETE", "PATCH", "OPTIONS", "TRACE", "PROPFIND"] {
        let reply = send(port, method, "/index.html", &[&host, "Content-Length: 0"]);
        assert_eq!(reply.status, 405, "{method}");
        assert_eq!(reply.header("allow"), Some("GET, HEAD"), "{method}");
        assert_eq!(reply.header("x-content-type-options"), Some("nosniff"));
    }
    let head = send(port, "HEAD", "/www/pkg/flexarm_bg.wasm", &[&host]);
    assert_eq!(head.status, 200);
    assert_eq!(head.header("content-length"), Some(common::WASM_BYTES.to_string().as_str()));
    assert_eq!(head.header("content-type"), Some("application/wasm"));
}

#[test]
fn precompressed_siblings_follow_accept_encoding() {
    let fixture = Fixture::new();
    fixture.write("www/app.js.br", b"BROTLI");
    fixture.write("www/app.js.gz", b"GZIP");
    fixture.write("www/style.css.gz", b"GZIP CSS");
    fixture.write("index.html.br", b"BROTLI PAGE");
    let plain_js = std::fs::read(fixture.root().join("www/app.js")).unwrap();
    let server = serve(&fixture);
    let port = server.port();
    // The path, the Accept-Encoding sent, the Content-Encoding expected, the body.
    type Case<'a> = (&'a str, Option<&'a str>, Option<&'a str>, &'a [u8]);
    let cases: [Case; 12] = [
        ("/www/app.js", Some("gzip, deflate, br, zstd"), Some("br"), b"BROTLI"),
        ("/www/app.js", Some("gzip"), Some("gzip"), b"GZIP"),
        ("/www/app.js", Some("br;q=0, gzip"), Some("gzip"), b"GZIP"),
        ("/www/app.js", Some("br;q=0.5, gzip;q=0.8"), Some("gzip"), b"GZIP"),
        ("/www/app.js", Some("*"), Some("br"), b"BROTLI"),
        ("/www/app.js", Some("*;q=0"), None, &plain_js),
        ("/www/app.js", Some("identity"), None, &plain_js),
        ("/www/app.js", Some("br;q=nope"), None, &plain_js),
        ("/www/app.js", None, None, &plain_js),
        ("/www/style.css", Some("br, gzip"), Some("gzip"), b"GZIP CSS"),
        ("/www/style.css", Some("br"), None, b"body { margin: 0 }\n"),
        ("/", Some("br"), Some("br"), b"BROTLI PAGE"),
    ];
    for (target, accept, encoding, body) in cases {
        let accept_line = accept.map(|a| format!("Accept-Encoding: {a}"));
        let extra: Vec<&str> = accept_line.iter().map(String::as_str).collect();
        let reply = get(port, target, &extra);
        let what = format!("{target} with {accept:?}");
        assert_eq!(reply.status, 200, "{what}");
        assert_eq!(reply.header("content-encoding"), encoding, "{what}");
        assert_eq!(reply.body, body, "{what}");
        assert_eq!(reply.header("vary"), Some("Accept-Encoding"), "{what}");
    }
    let page = get(port, "/", &["Accept-Encoding: br"]);
    assert_eq!(page.header("content-type"), Some("text/html; charset=utf-8"));
    assert_eq!(page.header("content-security-policy"), Some(PAGE_CSP));
    assert_eq!(
        get(port, "/www/app.js", &["Accept-Encoding: br"]).header("content-type"),
        Some("text/javascript; charset=utf-8")
    );
    assert_eq!(
        get(port, "/www/style.css", &["Accept-Encoding: gzip"]).header("content-type"),
        Some("text/css; charset=utf-8")
    );
    // A file without siblings: as it is, and no Vary.
    let wasm = get(port, "/www/pkg/flexarm_bg.wasm", &["Accept-Encoding: br, gzip"]);
    assert_eq!((wasm.header("content-encoding"), wasm.header("vary")), (None, None));
}

#[test]
fn a_sub_path_serves_the_page_and_nothing_beside_it() {
    let fixture = Fixture::new();
    let server = StaticServer::start_under(fixture.root(), 0, "/flexarm/").unwrap();
    let port = server.port();
    assert_eq!(get(port, "/flexarm/", &[]).status, 200);
    assert_eq!(get(port, "/flexarm/www/pkg/flexarm_bg.wasm", &[]).header("content-type"), Some("application/wasm"));
    for target in ["/", "/index.html", "/flexarm", "/flexarm/Cargo.toml", "/flexarm/.git/config"] {
        assert_eq!(get(port, target, &[]).status, 404, "{target}");
    }
}

#[test]
fn the_allow_list_is_the_callers() {
    let fixture = Fixture::new();
    let config = Config { allow: vec!["index.html".to_string()], ..Config::new(fixture.root()) };
    let server = StaticServer::start_with(config).unwrap();
    assert_eq!(get(server.port(), "/", &[]).status, 200);
    assert_eq!(get(server.port(), "/www/app.js", &[]).status, 404);
}

#[test]
fn a_folder_without_a_page_policy_is_not_served() {
    let fixture = Fixture::new();
    fixture.write("index.html", b"<!doctype html><title>no policy</title>");
    let error = StaticServer::start(fixture.root(), 0).err().expect("no CSP, no server");
    assert!(error.to_string().contains("Content-Security-Policy"), "{error}");
    let empty = tempfile::tempdir().unwrap();
    assert!(StaticServer::start(empty.path(), 0).is_err());
}
