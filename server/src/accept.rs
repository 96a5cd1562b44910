//! The accept loop and one task per connection: a bounded number of connections, each
//! with its own idle and header timeouts, and an accept loop that outlives running out
//! of file descriptors (it waits and tries again, never exits, never spins).

use std::convert::Infallible;
use std::io;
use std::sync::Arc;
use std::time::Duration;

use hyper::server::conn::http1;
use hyper::service::service_fn;
use hyper_util::rt::{TokioIo, TokioTimer};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::{oneshot, OwnedSemaphorePermit, Semaphore};

use crate::idle::IdleLimit;
use crate::respond::respond;
use crate::site::Site;

/// How long the accept loop waits after an error that is not one connection's own
/// (out of file descriptors or memory) before it tries again.
const ACCEPT_RETRY: Duration = Duration::from_millis(100);

/// The largest request head, or pipelined requests, one connection may buffer.
const MAX_REQUEST_BUFFER_BYTES: usize = 64 * 1024;

/// Bounds on the connections.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    /// Connections served at once; more wait in the listen queue.
    pub max_connections: usize,
    /// A connection with no byte moving either way for this long is closed; so is a
    /// keep-alive connection with no new request, or a request head not complete.
    pub idle_timeout: Duration,
}

/// Accepts connections until `stop` fires (or its sender is dropped).
pub async fn accept_loop(listener: TcpListener, site: Arc<Site>, limits: Limits, mut stop: oneshot::Receiver<()>) {
    let slots = Arc::new(Semaphore::new(limits.max_connections));
    let mut failing = false;
    loop {
        let slot = tokio::select! {
            biased;
            _ = &mut stop => return,
            slot = Arc::clone(&slots).acquire_owned() => slot.expect("the semaphore is never closed"),
        };
        let accepted = tokio::select! {
            biased;
            _ = &mut stop => return,
            accepted = listener.accept() => accepted,
        };
        match accepted {
            Ok((stream, _)) => {
                if failing {
                    eprintln!("flexarm-server: accepting connections again");
                    failing = false;
                }
                tokio::spawn(serve_connection(stream, Arc::clone(&site), limits.idle_timeout, slot));
            }
            Err(error) if is_one_connections_error(&error) => {}
            Err(error) => {
                if !failing {
                    eprintln!("flexarm-server: cannot accept a connection ({error}); retrying every 100 ms");
                    failing = true;
                }
                drop(slot);
                tokio::select! {
                    biased;
                    _ = &mut stop => return,
                    () = tokio::time::sleep(ACCEPT_RETRY) => {}
                }
            }
        }
    }
}

/// Whether an accept error concerns only the connection being accepted (the next one
/// may be fine at once), rather than the process (file descriptors, memory).
fn is_one_connections_error(error: &io::Error) -> bool {
    matches!(
        error.kind(),
        io::ErrorKind::ConnectionAborted | io::ErrorKind::ConnectionReset | io::ErrorKind::PermissionDenied
    ) || matches!(
        // The network errors accept(2) says to treat as "try again".
        error.raw_os_error(),
        Some(
            libc::ENETDOWN
                | libc::EPROTO
                | libc::ENOPROTOOPT
                | libc::EHOSTDOWN
                | libc::EHOSTUNREACH
                | libc::EOPNOTSUPP
                | libc::ENETUNREACH
        )
    )
}

/// Serves one connection's requests (HTTP/1.1 keep-alive and pipelining) until the
/// client closes it or it times out; its slot is given back when it ends.
async fn serve_connection(stream: TcpStream, site: Arc<Site>, idle_timeout: Duration, _slot: OwnedSemaphorePermit) {
    // Small responses (errors, HEAD) go out at once instead of waiting for an ACK.
    let _ = stream.set_nodelay(true);
    let io = TokioIo::new(IdleLimit::new(stream, idle_timeout));
    let service = service_fn(move |request| {
        let site = Arc::clone(&site);
        async move { Ok::<_, Infallible>(respond(site, request).await) }
    });
    let connection = http1::Builder::new()
        .timer(TokioTimer::new())
        .header_read_timeout(idle_timeout)
        .max_buf_size(MAX_REQUEST_BUFFER_BYTES)
        .serve_connection(io, service);
    // An error here is the client's (gone, too slow, malformed): the connection closes.
    let _ = connection.await;
}
