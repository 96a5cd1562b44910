//! The static file server of `cargo xtask serve` and the page tests: hyper on its own
//! tokio runtime, on 127.0.0.1 only. It serves only the page's files (an allow-list)
//! from one folder, refuses any path whose real location leaves it (symbolic links
//! included), answers only to its own host names (DNS rebinding), serves every
//! connection on its own task with idle and header timeouts and a bound on their
//! number, keeps accepting once file descriptors free again, sends the page's
//! Content-Security-Policy and `nosniff` with every response, and the precompressed
//! `FILE.br` or `FILE.gz` the client accepts.

mod accept;
pub mod headers;
mod idle;
pub mod negotiate;
pub mod paths;
mod respond;
mod site;

use std::io;
use std::net::{Ipv4Addr, SocketAddr};
use std::path::PathBuf;
use std::thread::JoinHandle;
use std::time::Duration;

use tokio::sync::oneshot;

pub use headers::{content_type, is_compressible, meta_csp, SECURITY_HEADERS};

/// The files of the page, relative to the served folder: what `dist/` holds (and the
/// repository root holds the same page in `index.html` and `www/`). A `/` ends a folder.
pub const PAGE_FILES: [&str; 7] = [
    "index.html",
    "www/",
    "flexarm-offline.html",
    "docs/model.html",
    "docs/teaching.html",
    "docs/students.html",
    "docs/diagram.svg",
];

/// How a server is set up; `Config::new` gives the defaults.
#[derive(Debug, Clone)]
pub struct Config {
    /// The folder served; it must hold an `index.html` with a CSP meta tag.
    pub root: PathBuf,
    /// The port on 127.0.0.1; 0 picks a free one.
    pub port: u16,
    /// The URL path the folder is served under, "/" or e.g. "/flexarm/".
    pub mount: String,
    /// The files a URL may name, relative to `root`; an entry ending in `/` is a folder.
    pub allow: Vec<String>,
    /// A connection idle this long (no byte either way, no new request, or a request
    /// head not complete) is closed.
    pub idle_timeout: Duration,
    /// Connections served at once; more wait in the listen queue until one ends.
    pub max_connections: usize,
}

impl Config {
    /// Serves `root` at "/" on a free port: the page's files, 10 s idle timeout, 256
    /// connections.
    pub fn new(root: impl Into<PathBuf>) -> Self {
        Config {
            root: root.into(),
            port: 0,
            mount: "/".to_string(),
            allow: PAGE_FILES.iter().map(|f| f.to_string()).collect(),
            idle_timeout: Duration::from_secs(10),
            max_connections: 256,
        }
    }
}

/// Connections waiting to be accepted that the kernel keeps (it caps this at
/// `net.core.somaxconn`): enough that a burst of clients is queued, not dropped.
const LISTEN_BACKLOG: i32 = 1024;

/// A running server; it stops when dropped.
pub struct StaticServer {
    port: u16,
    stop: Option<oneshot::Sender<()>>,
    thread: Option<JoinHandle<()>>,
}

impl StaticServer {
    /// Serves the page's files in `root` on 127.0.0.1:`port` (0 picks a free port).
    pub fn start(root: impl Into<PathBuf>, port: u16) -> io::Result<Self> {
        Self::start_with(Config { port, ..Config::new(root) })
    }

    /// Serves the page's files in `root` under the URL path `prefix` (e.g.
    /// "/flexarm/"), as a static host serving a site from a sub-path does; other
    /// paths are not found.
    pub fn start_under(root: impl Into<PathBuf>, port: u16, prefix: &str) -> io::Result<Self> {
        Self::start_with(Config { port, mount: prefix.to_string(), ..Config::new(root) })
    }

    /// Starts a server as `config` says, in a background thread with its own runtime.
    pub fn start_with(config: Config) -> io::Result<Self> {
        let mount = match config.mount.trim_matches('/') {
            "" => "/".to_string(),
            inner => format!("/{inner}/"),
        };
        let listener = listen(config.port)?;
        let port = listener.local_addr()?.port();
        let allow = paths::AllowList::new(config.allow);
        let site = std::sync::Arc::new(site::Site::new(&config.root, &mount, allow, port)?);
        let limits =
            accept::Limits { max_connections: config.max_connections.max(1), idle_timeout: config.idle_timeout };
        let workers = std::thread::available_parallelism().map_or(2, |n| n.get().min(4));
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(workers)
            .max_blocking_threads(64)
            .thread_name("flexarm-server")
            .enable_all()
            .build()?;
        let listener = {
            let _entered = runtime.enter();
            tokio::net::TcpListener::from_std(listener)
        };
        let listener = match listener {
            Ok(listener) => listener,
            Err(error) => {
                // Dropping a runtime may block, which a caller's async context forbids.
                runtime.shutdown_background();
                return Err(error);
            }
        };
        let (stop, stopped) = oneshot::channel();
        let thread = std::thread::Builder::new().name("flexarm-server".to_string()).spawn(move || {
            runtime.block_on(accept::accept_loop(listener, site, limits, stopped));
            runtime.shutdown_timeout(Duration::from_secs(1));
        })?;
        Ok(StaticServer { port, stop: Some(stop), thread: Some(thread) })
    }

    /// The port it listens on.
    pub fn port(&self) -> u16 {
        self.port
    }

    /// The base URL, e.g. `http://127.0.0.1:8080/`.
    pub fn url(&self) -> String {
        format!("http://127.0.0.1:{}/", self.port)
    }

    /// Blocks for as long as the server runs (for `cargo xtask serve`, until Ctrl-C).
    pub fn wait(mut self) {
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

impl Drop for StaticServer {
    fn drop(&mut self) {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// A listening socket on 127.0.0.1:`port`, non-blocking, with a long listen queue.
fn listen(port: u16) -> io::Result<std::net::TcpListener> {
    use socket2::{Domain, Protocol, Socket, Type};
    let address = SocketAddr::from((Ipv4Addr::LOCALHOST, port));
    let socket = Socket::new(Domain::IPV4, Type::STREAM, Some(Protocol::TCP))?;
    // As std does: a restarted server may bind its port while old connections linger.
    socket.set_reuse_address(true)?;
    socket.bind(&address.into())?;
    socket.listen(LISTEN_BACKLOG)?;
    socket.set_nonblocking(true)?;
    Ok(socket.into())
}
