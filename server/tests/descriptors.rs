//! Running out of file descriptors never ends the server (a server that exits with
//! status 0 there would stop serving the class silently). The server runs in a child process whose open-file limit is 64; the test
//! opens connections until the server reports that accept fails, frees them, and checks
//! that it answers again and never exited. That it waits rather than spins meanwhile
//! (its CPU time while out of descriptors) is a figure of `cargo xtask bench`, which
//! runs the ignored test below.

#![cfg(target_os = "linux")]

mod common;

use std::io::{BufRead, BufReader, Write};
use std::net::TcpStream;
use std::os::unix::process::CommandExt;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use common::{read_reply, request, Fixture};

/// The child's limit on open files: a few for the runtime, the rest for connections.
const OPEN_FILE_LIMIT: libc::rlim_t = 64;

/// The server process; killed when the test ends, however it ends.
struct ServerProcess(Child);

impl Drop for ServerProcess {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// CPU time the process has used (user and system), from /proc/PID/stat.
fn cpu_time(pid: u32) -> Duration {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).expect("the server process exists");
    let fields: Vec<&str> = stat.rsplit_once(')').expect("a stat line").1.split_whitespace().collect();
    // Fields 14 and 15 of proc(5), utime and stime, counted after the command's ')'.
    let ticks: u64 = fields[11].parse::<u64>().unwrap() + fields[12].parse::<u64>().unwrap();
    // SAFETY: sysconf only reads a constant of the system.
    let per_second = unsafe { libc::sysconf(libc::_SC_CLK_TCK) } as u64;
    Duration::from_secs_f64(ticks as f64 / per_second as f64)
}

/// `GET /` on a new connection: the status, or why there is none.
fn try_get(port: u16) -> Result<u16, String> {
    let mut stream = TcpStream::connect(("127.0.0.1", port)).map_err(|e| e.to_string())?;
    stream.set_read_timeout(Some(Duration::from_secs(10))).map_err(|e| e.to_string())?;
    stream
        .write_all(request("GET", "/", &[&format!("Host: 127.0.0.1:{port}")]).as_bytes())
        .map_err(|e| e.to_string())?;
    read_reply(&mut BufReader::new(stream), false).map(|r| r.status).map_err(|e| e.to_string())
}

/// Waits up to `within` for a line of the server's standard error that contains `text`.
fn wait_for_line(lines: &mpsc::Receiver<String>, text: &str, within: Duration) -> Result<String, String> {
    let deadline = Instant::now() + within;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match lines.recv_timeout(left) {
            Ok(line) if line.contains(text) => return Ok(line),
            Ok(_) => {}
            Err(_) => return Err(format!("no line with {text:?} within {within:?}")),
        }
    }
}

#[test]
fn running_out_of_file_descriptors_is_survived() {
    out_of_descriptors();
}

#[test]
#[ignore = "a benchmark: cargo xtask bench runs it"]
fn out_of_descriptors_the_server_waits_rather_than_spins() {
    let used = out_of_descriptors();
    let holds = if used < Duration::from_millis(500) { "holds" } else { "MISSED" };
    println!(
        "server: CPU while out of descriptors: {:.0} ms in 2 s (target under 500 ms: {holds})",
        used.as_secs_f64() * 1e3
    );
}

/// Runs the server out of descriptors and back; returns its CPU time over 2 s while out.
fn out_of_descriptors() -> Duration {
    let fixture = Fixture::new();
    let mut command = Command::new(env!("CARGO_BIN_EXE_flexarm-server"));
    command.arg(fixture.root()).stdout(Stdio::piped()).stderr(Stdio::piped());
    // SAFETY: the closure runs in the child between fork and exec and calls only
    // setrlimit, which is async-signal-safe.
    unsafe {
        command.pre_exec(|| {
            let limit = libc::rlimit { rlim_cur: OPEN_FILE_LIMIT, rlim_max: OPEN_FILE_LIMIT };
            if libc::setrlimit(libc::RLIMIT_NOFILE, &limit) == 0 {
                Ok(())
            } else {
                Err(std::io::Error::last_os_error())
            }
        });
    }
    let mut server = ServerProcess(command.spawn().expect("the server binary runs"));
    let pid = server.0.id();
    let mut url = String::new();
    BufReader::new(server.0.stdout.take().unwrap()).read_line(&mut url).unwrap();
    let port: u16 = url.trim().trim_end_matches('/').rsplit(':').next().unwrap().parse().expect("it prints its URL");
    let (line_out, lines) = mpsc::channel();
    let stderr = server.0.stderr.take().unwrap();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            let _ = line_out.send(line);
        }
    });
    assert_eq!(try_get(port), Ok(200));

    // Three times its limit in connections: it accepts until it has no descriptor left.
    let held: Vec<TcpStream> = (0..3 * OPEN_FILE_LIMIT)
        .map(|_| TcpStream::connect(("127.0.0.1", port)).expect("the kernel queues it"))
        .collect();
    let refusal = wait_for_line(&lines, "cannot accept", Duration::from_secs(10)).unwrap();
    assert!(refusal.contains("Too many open files"), "{refusal}");

    // Out of descriptors, it waits between attempts instead of spinning on them.
    let before = cpu_time(pid);
    std::thread::sleep(Duration::from_secs(2));
    let used = cpu_time(pid) - before;
    assert!(server.0.try_wait().unwrap().is_none(), "the server exited");

    // Once they are free, it accepts and answers again.
    drop(held);
    let deadline = Instant::now() + Duration::from_secs(10);
    let answer = loop {
        match try_get(port) {
            Ok(status) => break Ok(status),
            Err(_) if Instant::now() < deadline => std::thread::sleep(Duration::from_millis(100)),
            Err(e) => break Err(e),
        }
    };
    assert_eq!(answer, Ok(200), "no answer once descriptors were free");
    wait_for_line(&lines, "accepting connections again", Duration::from_secs(10)).unwrap();
    assert!(server.0.try_wait().unwrap().is_none(), "the server exited");
    used
}
