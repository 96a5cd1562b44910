//! One stalled client (100 pipelined wasm requests on a connection that reads nothing)
//! never holds up another: the others are each answered while it stays stalled, and so
//! are 200 parallel clients beside it (a bounded load test). How long the answers take
//! (the target: each within a second) is a figure of `cargo xtask bench`, which runs the
//! ignored test below. The tests take turns (a lock), so one's clients do not slow
//! the other's.

mod common;

use std::io::{BufReader, Write};
use std::net::TcpStream;
use std::sync::{Arc, Barrier, Mutex};
use std::time::{Duration, Instant};

use common::{connect, read_reply, request, Fixture};
use flexarm_server::StaticServer;

/// The benchmark's target for every answer while a client is stalled.
const ANSWER_WITHIN: Duration = Duration::from_secs(1);

/// A benchmark's verdict: whether the worst answer keeps to the target.
fn verdict(worst: Duration) -> &'static str {
    if worst < ANSWER_WITHIN {
        "holds"
    } else {
        "MISSED"
    }
}

static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

/// A connection that sends `count` pipelined requests for the wasm file and never
/// reads: the server's writes to it fill the socket buffers and stay pending.
fn stalled_client(port: u16, count: usize) -> TcpStream {
    let mut stream = connect(port);
    let one = request("GET", "/www/pkg/flexarm_bg.wasm", &[&format!("Host: 127.0.0.1:{port}")]);
    stream.write_all(one.repeat(count).as_bytes()).unwrap();
    stream
}

/// Sends each target in turn on one keep-alive connection; the time of each answer,
/// from sending the request (and connecting, for the first) to its last byte.
fn timed_requests(port: u16, targets: &[&str]) -> Vec<Duration> {
    let start = Instant::now();
    let stream = connect(port);
    let mut writer = stream.try_clone().unwrap();
    let mut reader = BufReader::new(stream);
    let host = format!("Host: 127.0.0.1:{port}");
    let mut times = Vec::new();
    let mut sent = start;
    for target in targets {
        writer.write_all(request("GET", target, &[&host]).as_bytes()).unwrap();
        let reply = read_reply(&mut reader, false).unwrap_or_else(|e| panic!("{target}: {e}"));
        assert_eq!(reply.status, 200, "{target}");
        times.push(sent.elapsed());
        sent = Instant::now();
    }
    times
}

/// Requests of the page's files beside a stalled client: the worst answer.
fn beside_a_stalled_client() -> Duration {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let fixture = Fixture::new();
    let server = StaticServer::start(fixture.root(), 0).unwrap();
    let port = server.port();
    let _stalled = stalled_client(port, 100);
    // Let the server fill the stalled connection's buffers before the others come.
    std::thread::sleep(Duration::from_millis(300));
    let mut worst = Duration::ZERO;
    for _ in 0..10 {
        let times = timed_requests(port, &["/", "/www/app.js", "/www/pkg/flexarm_bg.wasm"]);
        worst = worst.max(times.into_iter().max().unwrap());
    }
    let one_connection = timed_requests(port, &["/www/pkg/flexarm_bg.wasm"; 20]);
    assert_eq!(one_connection.len(), 20, "every request answered");
    worst.max(one_connection.into_iter().max().unwrap())
}

/// 200 parallel clients beside a stalled one, each asking for the page's files: the
/// median and the worst answer.
fn two_hundred_clients() -> (Duration, Duration) {
    const CLIENTS: usize = 200;
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let fixture = Fixture::new();
    let server = StaticServer::start(fixture.root(), 0).unwrap();
    let port = server.port();
    let _stalled = stalled_client(port, 100);
    std::thread::sleep(Duration::from_millis(300));
    let start = Arc::new(Barrier::new(CLIENTS));
    let clients: Vec<_> = (0..CLIENTS)
        .map(|i| {
            let start = Arc::clone(&start);
            std::thread::spawn(move || {
                start.wait();
                // Every client asks for the page's files; one in ten for the wasm too.
                let mut targets = vec!["/", "/www/app.js", "/www/style.css", "/www/pkg/flexarm.js"];
                if i % 10 == 0 {
                    targets.push("/www/pkg/flexarm_bg.wasm");
                }
                timed_requests(port, &targets)
            })
        })
        .collect();
    let mut times: Vec<Duration> = clients.into_iter().flat_map(|c| c.join().expect("a client failed")).collect();
    assert_eq!(times.len(), CLIENTS * 4 + CLIENTS / 10, "every request answered");
    times.sort();
    (times[times.len() / 2], *times.last().unwrap())
}

#[test]
fn a_client_that_reads_nothing_does_not_hold_up_the_others() {
    // Every answer came (each within its connection's 10 s read watchdog) while the
    // stalled client still had its requests unread.
    beside_a_stalled_client();
}

#[test]
fn two_hundred_parallel_clients_and_a_stalled_one_are_each_answered() {
    two_hundred_clients();
}

#[test]
#[ignore = "a benchmark: cargo xtask bench runs it"]
fn answers_beside_a_stalled_client_and_200_parallel_ones() {
    let worst = beside_a_stalled_client();
    println!(
        "server: worst answer beside a stalled client {:.1} ms (target under 1 s: {})",
        worst.as_secs_f64() * 1e3,
        verdict(worst)
    );
    let (median, worst) = two_hundred_clients();
    println!(
        "server: 200 parallel clients beside a stalled one: median {:.1} ms, worst {:.1} ms (target under 1 s: {})",
        median.as_secs_f64() * 1e3,
        worst.as_secs_f64() * 1e3,
        verdict(worst)
    );
}
