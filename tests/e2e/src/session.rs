//! One browser session per engine and test binary, shared by the binary's tests in
//! turns: the WebDriver server (chromedriver, geckodriver, or WebKitWebDriver on an
//! Xvfb display), the browser it starts, and the lock that hands out the turns.
//!
//! fantoccini runs a session's connection as a task on the tokio runtime that opened
//! it, and a `#[tokio::test]` runtime ends with its test: sessions are opened on
//! [`RUNTIME`], which lives as long as the test binary. The libtest harness gives no
//! hook at its end, so each WebDriver server runs under a small shell watchdog in a
//! process group of its own: when the binary exits (however it exits) the watchdog's
//! standard input closes, and it ends the group (driver, browser, Xvfb) and removes
//! the session's scratch folder (the browser profile).

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, LazyLock, Mutex as StdMutex};
use std::time::{Duration, Instant};

use fantoccini::{Client, ClientBuilder};
use hyper_util::client::legacy::connect::HttpConnector;
use serde_json::{json, Map, Value};
use tokio::sync::{Mutex, OwnedMutexGuard};

/// Chromium's flags for a root user on a machine with no network but loopback.
pub const CHROME_FLAGS: [&str; 8] = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
];

/// The Xvfb screen WebKitGTK's windows live on: larger than any window a test asks for.
const XVFB_SCREEN: &str = "-screen 0 2560x2048x24";

/// Ends the WebDriver server's process group when its standard input closes (the test
/// binary has exited), then removes the scratch folder. `"$@"` is the server's command;
/// the trap comes after it starts, so the server itself does not ignore SIGTERM.
const WATCHDOG: &str = r#""$@" &
trap '' TERM
read -r _ || true
kill -TERM 0
wait
sleep 0.5
rm -rf "$FLEXARM_SCRATCH""#;

/// A browser engine the page tests drive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Engine {
    /// Debian's Chromium through chromedriver, headless.
    Chromium,
    /// Firefox ESR through geckodriver, headless, with a fresh profile.
    Firefox,
    /// WebKitGTK's MiniBrowser through WebKitWebDriver, on an Xvfb display.
    WebKit,
}

impl Engine {
    /// The engine's name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Engine::Chromium => "Chromium",
            Engine::Firefox => "Firefox",
            Engine::WebKit => "WebKitGTK",
        }
    }

    /// Its place in [`SLOTS`] and [`HOLDERS`].
    fn index(self) -> usize {
        self as usize
    }

    /// The WebDriver server's command listening on `port`, from the environment
    /// variable that names it (`cargo xtask test` sets them) or its Debian name.
    fn driver(self, port: u16) -> Vec<String> {
        let env = |var: &str, default: &str| std::env::var(var).unwrap_or_else(|_| default.to_string());
        match self {
            Engine::Chromium => vec![env("CHROMEDRIVER", "chromedriver"), format!("--port={port}")],
            Engine::Firefox => vec![env("GECKODRIVER", "geckodriver"), "--port".into(), port.to_string()],
            // Skia's CPU rendering: with its GL rendering (Mesa's llvmpipe, on a machine
            // with no GPU) WebKitGTK 2.50's web process failed a release assertion
            // (SIGILL, "WebProcess CRASHED", in its main thread while the worker drew)
            // in 6 of 46 runs of three cross-engine tests here, and in none of 30 with
            // this setting.
            Engine::WebKit => vec![
                "env".into(),
                "WEBKIT_SKIA_ENABLE_CPU_RENDERING=1".into(),
                "xvfb-run".into(),
                "-a".into(),
                "-s".into(),
                XVFB_SCREEN.into(),
                env("WEBKITWEBDRIVER", "WebKitWebDriver"),
                format!("--port={port}"),
            ],
        }
    }

    /// The capabilities of a new session whose profile lives in `scratch`.
    fn capabilities(self, scratch: &Path) -> Map<String, Value> {
        let mut caps = Map::new();
        match self {
            Engine::Chromium => {
                let mut args: Vec<String> = CHROME_FLAGS.iter().map(|s| s.to_string()).collect();
                args.push(format!("--user-data-dir={}", scratch.join("profile").display()));
                args.push("--window-size=1280,1000".to_string());
                let binary = std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".to_string());
                // Downloads land in the session's folder, without asking, several from one click.
                let prefs = json!({
                    "download.default_directory": downloads_of(scratch).display().to_string(),
                    "download.prompt_for_download": false,
                    "profile.default_content_setting_values.automatic_downloads": 1,
                });
                caps.insert("goog:chromeOptions".into(), json!({ "binary": binary, "args": args, "prefs": prefs }));
            }
            Engine::Firefox => {
                let profile = scratch.join("profile");
                std::fs::create_dir_all(&profile).expect("a fresh Firefox profile folder");
                let binary = std::env::var("FIREFOX").unwrap_or_else(|_| "/usr/bin/firefox-esr".to_string());
                caps.insert("browserName".into(), json!("firefox"));
                caps.insert(
                    "moz:firefoxOptions".into(),
                    json!({ "binary": binary, "args": ["-headless", "-profile", profile.display().to_string()] }),
                );
            }
            Engine::WebKit => {
                let binary = std::env::var("MINIBROWSER").unwrap_or_else(|_| minibrowser());
                caps.insert("webkitgtk:browserOptions".into(), json!({ "binary": binary, "args": ["--automation"] }));
            }
        }
        caps
    }
}

/// The folder a session's downloads land in (Chromium's; the other engines' tests
/// read no downloads).
pub(crate) fn downloads_of(scratch: &Path) -> std::path::PathBuf {
    scratch.join("downloads")
}

/// WebKitGTK's MiniBrowser, in the multiarch folder Debian installs it to.
fn minibrowser() -> String {
    let found = std::fs::read_dir("/usr/lib").into_iter().flatten().flatten().find_map(|dir| {
        let candidate = dir.path().join("webkit2gtk-4.1/MiniBrowser");
        candidate.exists().then_some(candidate)
    });
    found.map_or_else(|| "MiniBrowser".to_string(), |p| p.display().to_string())
}

/// The runtime every session's connection runs on, alive as long as the test binary.
static RUNTIME: LazyLock<tokio::runtime::Runtime> = LazyLock::new(|| {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .thread_name("flexarm-e2e-webdriver")
        .enable_all()
        .build()
        .expect("the WebDriver runtime starts")
});

/// A WebDriver server under its watchdog; dropping it ends the server and its browser.
struct Driver {
    watchdog: Child,
}

impl Drop for Driver {
    fn drop(&mut self) {
        drop(self.watchdog.stdin.take());
        let _ = self.watchdog.wait();
    }
}

/// An open session: its client and the server behind it.
struct Session {
    client: Client,
    /// The session's scratch folder (its profile, its downloads).
    scratch: std::path::PathBuf,
    _driver: Driver,
}

/// Each engine's session, opened by the first test that asks for it.
static SLOTS: LazyLock<[Arc<Mutex<Option<Session>>>; 3]> = LazyLock::new(Default::default);

/// The test holding each engine's turn, so that a test opening a second page of the
/// same engine fails at once instead of waiting for itself.
static HOLDERS: StdMutex<[Option<String>; 3]> = StdMutex::new([None, None, None]);

fn holders() -> std::sync::MutexGuard<'static, [Option<String>; 3]> {
    HOLDERS.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// One test's turn with an engine's session; the next test's turn starts when it drops.
pub(crate) struct Turn {
    engine: Engine,
    /// The session's scratch folder.
    pub(crate) scratch: std::path::PathBuf,
    _guard: OwnedMutexGuard<Option<Session>>,
}

impl Drop for Turn {
    fn drop(&mut self) {
        holders()[self.engine.index()] = None;
    }
}

/// Waits for `engine`'s turn and returns its client on a fresh blank page whose
/// viewport is `width` x `height` CSS pixels; opens the session (or a new one, if the
/// last test left it unusable) on the way.
pub(crate) async fn take_turn(engine: Engine, width: u32, height: u32) -> (Client, Turn) {
    let test = std::thread::current().name().unwrap_or("a test").to_string();
    if holders()[engine.index()].as_deref() == Some(test.as_str()) {
        panic!("{test} opens a second {} page while its first is open: close the first", engine.name());
    }
    let mut guard = SLOTS[engine.index()].clone().lock_owned().await;
    holders()[engine.index()] = Some(test);
    let mut last_error = String::new();
    for _ in 0..2 {
        if guard.is_none() {
            *guard = Some(open_session(engine).await);
        }
        let client = guard.as_ref().expect("a session").client.clone();
        let scratch = guard.as_ref().expect("a session").scratch.clone();
        match tokio::time::timeout(Duration::from_secs(15), fresh_page(&client, engine, width, height)).await {
            Ok(Ok(())) => return (client, Turn { engine, scratch, _guard: guard }),
            Ok(Err(e)) => last_error = e,
            Err(_) => last_error = "no blank page within 15 s".to_string(),
        }
        // The previous test left the browser unusable: a new session.
        *guard = None;
    }
    panic!("{}: no fresh page: {last_error}", engine.name());
}

/// A blank page of the asked viewport, the other windows closed.
async fn fresh_page(client: &Client, engine: Engine, width: u32, height: u32) -> Result<(), String> {
    let err = |e: fantoccini::error::CmdError| e.to_string();
    let windows = client.windows().await.map_err(err)?;
    if windows.len() > 1 {
        for extra in &windows[1..] {
            client.switch_to_window(extra.clone()).await.map_err(err)?;
            client.close_window().await.map_err(err)?;
        }
        client.switch_to_window(windows[0].clone()).await.map_err(err)?;
    }
    client.goto("about:blank").await.map_err(err)?;
    set_viewport(client, engine, width, height).await
}

/// Makes the viewport `width` x `height` CSS pixels: the window is resized by the
/// difference between the viewport and the window that the engines' window frames
/// make; where Chromium keeps its window wider (500 px at least), its viewport is
/// emulated at the asked size (`Emulation.setDeviceMetricsOverride`, as DevTools'
/// device mode does).
pub(crate) async fn set_viewport(client: &Client, engine: Engine, width: u32, height: u32) -> Result<(), String> {
    let err = |e: fantoccini::error::CmdError| e.to_string();
    if engine == Engine::Chromium {
        client.issue_cmd(Cdp::new("Emulation.clearDeviceMetricsOverride", json!({}))).await.map_err(err)?;
    }
    let (want_w, want_h) = (i64::from(width), i64::from(height));
    let (mut w, mut h) = (want_w, want_h);
    let viewport = || async {
        let inner = client.execute("return [innerWidth, innerHeight]", vec![]).await.map_err(err)?;
        Ok::<_, String>((inner[0].as_i64().unwrap_or(0), inner[1].as_i64().unwrap_or(0)))
    };
    for _ in 0..6 {
        client.set_window_size(w as u32, h as u32).await.map_err(err)?;
        let (iw, ih) = viewport().await?;
        if (iw, ih) == (want_w, want_h) {
            // WebKitGTK's window manager may apply a size a moment later: the viewport
            // counts once it holds.
            tokio::time::sleep(std::time::Duration::from_millis(300)).await;
            if viewport().await? == (want_w, want_h) {
                return Ok(());
            }
            continue;
        }
        w = (w + want_w - iw).max(100);
        h = (h + want_h - ih).max(100);
    }
    if engine == Engine::Chromium {
        let metrics = json!({ "width": width, "height": height, "deviceScaleFactor": 0, "mobile": false });
        client.issue_cmd(Cdp::new("Emulation.setDeviceMetricsOverride", metrics)).await.map_err(err)?;
        return Ok(());
    }
    Err(format!("{}: no {width} x {height} viewport", engine.name()))
}

/// A Chrome DevTools Protocol command through chromedriver (`goog/cdp/execute`).
#[derive(Debug)]
pub(crate) struct Cdp {
    cmd: &'static str,
    params: Value,
}

impl Cdp {
    /// The command `cmd` with its parameters.
    pub(crate) fn new(cmd: &'static str, params: Value) -> Cdp {
        Cdp { cmd, params }
    }
}

impl fantoccini::wd::WebDriverCompatibleCommand for Cdp {
    fn endpoint(&self, base: &url::Url, session: Option<&str>) -> Result<url::Url, url::ParseError> {
        base.join(&format!("session/{}/goog/cdp/execute", session.unwrap_or_default()))
    }

    fn method_and_body(&self, _: &url::Url) -> (http::Method, Option<String>) {
        (http::Method::POST, Some(json!({ "cmd": self.cmd, "params": self.params }).to_string()))
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0").and_then(|l| l.local_addr()).map(|a| a.port()).expect("a free port")
}

/// Starts `engine`'s WebDriver server under its watchdog and opens a session on it.
async fn open_session(engine: Engine) -> Session {
    let port = free_port();
    let scratch = std::env::temp_dir().join(format!(
        "flexarm-e2e-{}-{}-{port}",
        std::process::id(),
        engine.name().to_lowercase()
    ));
    std::fs::create_dir_all(&scratch).expect("a scratch folder");
    let command = engine.driver(port);
    let driver = spawn_watched(&command, &scratch);
    std::fs::create_dir_all(downloads_of(&scratch)).expect("a downloads folder");
    let caps = engine.capabilities(&scratch);
    let webdriver = format!("http://127.0.0.1:{port}");
    let client = RUNTIME
        .spawn(async move {
            let deadline = Instant::now() + Duration::from_secs(60);
            loop {
                match ClientBuilder::new(HttpConnector::new()).capabilities(caps.clone()).connect(&webdriver).await {
                    Ok(client) => break Ok(client),
                    Err(e) if Instant::now() > deadline => break Err(e.to_string()),
                    Err(_) => tokio::time::sleep(Duration::from_millis(200)).await,
                }
            }
        })
        .await
        .expect("the WebDriver runtime runs")
        .unwrap_or_else(|e| panic!("no {} session through `{}`: {e}", engine.name(), command.join(" ")));
    Session { client, scratch, _driver: driver }
}

/// Runs `command` under the watchdog, in a process group of its own.
fn spawn_watched(command: &[String], scratch: &Path) -> Driver {
    use std::os::unix::process::CommandExt;
    let watchdog = Command::new("sh")
        .arg("-c")
        .arg(WATCHDOG)
        .arg("flexarm-e2e-watchdog")
        .args(command)
        .env("FLEXARM_SCRATCH", scratch)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .process_group(0)
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start `{}`: {e} (cargo xtask test installs it)", command.join(" ")));
    Driver { watchdog }
}
