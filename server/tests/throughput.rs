//! The server's benchmark (ignored; `cargo xtask bench` runs it in release): requests
//! per second for the page's wasm file with 50 parallel keep-alive clients.

mod common;

use std::io::{BufReader, Write};
use std::path::Path;
use std::sync::{Arc, Barrier};
use std::time::{Duration, Instant};

use common::{connect, read_reply, request, Fixture};
use flexarm_server::StaticServer;

const CLIENTS: usize = 50;
const MEASURED: Duration = Duration::from_secs(3);
const WASM: &str = "www/pkg/flexarm_bg.wasm";

#[test]
#[ignore = "a benchmark: cargo xtask bench runs it"]
fn wasm_requests_per_second_with_50_clients() {
    // The built page if there is one (cargo xtask web), else the test fixture.
    let repository = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf();
    let fixture = Fixture::new();
    let root = if repository.join(WASM).exists() { repository } else { fixture.root().to_path_buf() };
    let wasm_bytes = std::fs::metadata(root.join(WASM)).unwrap().len() as usize;
    let server = StaticServer::start(&root, 0).unwrap();
    let port = server.port();
    let start = Arc::new(Barrier::new(CLIENTS + 1));
    let clients: Vec<_> = (0..CLIENTS)
        .map(|_| {
            let start = Arc::clone(&start);
            std::thread::spawn(move || {
                let stream = connect(port);
                let mut writer = stream.try_clone().unwrap();
                let mut reader = BufReader::new(stream);
                let get = request("GET", &format!("/{WASM}"), &[&format!("Host: 127.0.0.1:{port}")]);
                start.wait();
                let until = Instant::now() + MEASURED;
                let mut served = 0usize;
                while Instant::now() < until {
                    writer.write_all(get.as_bytes()).unwrap();
                    let reply = read_reply(&mut reader, false).unwrap();
                    assert_eq!((reply.status, reply.body.len()), (200, wasm_bytes));
                    served += 1;
                }
                served
            })
        })
        .collect();
    start.wait();
    let began = Instant::now();
    let served: usize = clients.into_iter().map(|c| c.join().unwrap()).sum();
    let seconds = began.elapsed().as_secs_f64();
    let per_second = served as f64 / seconds;
    println!(
        "server: {per_second:.0} requests/s for {} ({:.0} KB) with {CLIENTS} parallel clients ({:.0} MB/s, {served} requests in {seconds:.1} s)",
        root.join(WASM).display(),
        wasm_bytes as f64 / 1024.0,
        per_second * wasm_bytes as f64 / 1e6,
    );
    assert!(served > 0);
}
