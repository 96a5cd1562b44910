//! Connections end: an idle one (no request, or none after the last), one whose client
//! stops reading, one that dribbles its request head; and there are never more than
//! the configured number at once.

mod common;

use std::io::{BufReader, ErrorKind, Read, Write};
use std::time::{Duration, Instant};

use common::{connect, get, read_reply, request, Fixture};
use flexarm_server::{Config, StaticServer};

fn serve(fixture: &Fixture, idle_timeout: Duration, max_connections: usize) -> StaticServer {
    StaticServer::start_with(Config { idle_timeout, max_connections, ..Config::new(fixture.root()) }).unwrap()
}

/// Reads until the server closes the connection; the bytes read. Fails the test if
/// the connection is still open after 10 s.
fn read_until_closed(stream: &mut std::net::TcpStream) -> usize {
    let mut total = 0;
    let mut buf = vec![0u8; 1 << 16];
    loop {
        match stream.read(&mut buf) {
            Ok(0) => return total,
            Ok(n) => total += n,
            Err(e) if e.kind() == ErrorKind::ConnectionReset => return total,
            Err(e) => panic!("the connection is still open after {total} bytes: {e}"),
        }
    }
}

#[test]
fn an_idle_connection_is_closed() {
    let fixture = Fixture::new();
    let server = serve(&fixture, Duration::from_millis(300), 256);
    let port = server.port();
    let mut silent = connect(port);
    assert_eq!(read_until_closed(&mut silent), 0);
    // A keep-alive connection with no second request.
    let mut kept = connect(port);
    kept.write_all(request("GET", "/", &[&format!("Host: 127.0.0.1:{port}")]).as_bytes()).unwrap();
    let mut reader = BufReader::new(kept.try_clone().unwrap());
    assert_eq!(read_reply(&mut reader, false).unwrap().status, 200);
    assert_eq!(read_until_closed(&mut kept), 0);
}

#[test]
fn a_client_that_stops_reading_is_let_go() {
    let fixture = Fixture::new();
    let server = serve(&fixture, Duration::from_millis(300), 256);
    let port = server.port();
    let mut stalled = connect(port);
    let one = request("GET", "/www/pkg/flexarm_bg.wasm", &[&format!("Host: 127.0.0.1:{port}")]);
    stalled.write_all(one.repeat(100).as_bytes()).unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    let received = read_until_closed(&mut stalled);
    assert!(received < 100 * common::WASM_BYTES, "all {received} bytes were sent: the server waited");
    assert_eq!(get(port, "/", &[]).status, 200);
}

#[test]
fn a_request_head_sent_byte_by_byte_is_cut_off() {
    let fixture = Fixture::new();
    let server = serve(&fixture, Duration::from_millis(800), 256);
    let mut dribble = connect(server.port());
    let head =
        request("GET", "/", &[&format!("Host: 127.0.0.1:{}", server.port()), &format!("X-Pad: {}", "a".repeat(400))]);
    let start = Instant::now();
    // A byte every 200 ms is never idle for 800 ms, but the head takes 80 s to complete:
    // the server closes the connection before it does (60 s: a watchdog, not a bound).
    let (mut sent, mut cut) = (0, false);
    for byte in head.as_bytes() {
        if dribble.write_all(&[*byte]).is_err() {
            cut = true;
            break;
        }
        if start.elapsed() > Duration::from_secs(60) {
            break;
        }
        sent += 1;
        std::thread::sleep(Duration::from_millis(200));
    }
    assert!(cut && sent < head.len(), "the server kept reading the head byte by byte: {sent} of {} bytes", head.len());
}

#[test]
fn connections_beyond_the_bound_wait_for_a_free_one() {
    let fixture = Fixture::new();
    let server = serve(&fixture, Duration::from_secs(30), 4);
    let port = server.port();
    let mut held: Vec<_> = (0..4).map(|_| connect(port)).collect();
    let mut fifth = connect(port);
    fifth.write_all(request("GET", "/", &[&format!("Host: 127.0.0.1:{port}")]).as_bytes()).unwrap();
    fifth.set_read_timeout(Some(Duration::from_millis(500))).unwrap();
    let mut byte = [0u8; 1];
    let early = fifth.read(&mut byte);
    assert!(
        matches!(&early, Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut)),
        "a fifth connection was served beside four: {early:?}"
    );
    held.pop();
    fifth.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
    let reply = read_reply(&mut BufReader::new(fifth), false).expect("served once a connection ends");
    assert_eq!(reply.status, 200);
}
