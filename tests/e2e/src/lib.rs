//! The harness of the page tests: serves the repository root on 127.0.0.1, starts
//! Debian's chromedriver and a headless Chromium session through it, and offers the
//! few page queries the tests share. `cargo xtask test` builds `www/pkg/` first.

use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use fantoccini::actions::{InputSource, MouseActions, PointerAction, MOUSE_BUTTON_LEFT};
use fantoccini::{Client, ClientBuilder, Locator};
use flexarm_server::StaticServer;
use hyper_util::client::legacy::connect::HttpConnector;
use serde_json::{json, Value};

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().expect("the repository root exists")
}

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

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0").and_then(|l| l.local_addr()).map(|a| a.port()).expect("a free port")
}

/// One page test's world: the server, chromedriver and a browser session.
pub struct Page {
    /// The WebDriver client.
    pub client: Client,
    /// The page's URL.
    pub url: String,
    /// Serves the page for as long as the page lives (stops when dropped).
    _server: StaticServer,
    driver: Child,
    profile: PathBuf,
}

impl Page {
    /// Serves the repository, starts chromedriver and opens a session with a window of
    /// `width` x `height` CSS pixels.
    pub async fn open(width: u32, height: u32) -> Page {
        let root = repo_root();
        assert!(
            root.join("www/pkg/flexarm_bg.wasm").exists(),
            "www/pkg/ is not built: run `cargo xtask test` (or `cargo xtask web`) first"
        );
        Page::open_serving(&root, "/", width, height).await
    }

    /// As `open`, serving the folder `root` under the URL path `prefix`.
    pub async fn open_serving(root: &Path, prefix: &str, width: u32, height: u32) -> Page {
        let server = StaticServer::start_under(root, 0, prefix).expect("the static server starts");
        let port = free_port();
        let driver_bin = std::env::var("CHROMEDRIVER").unwrap_or_else(|_| "chromedriver".to_string());
        let driver = Command::new(&driver_bin)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {driver_bin}: {e} (cargo xtask test installs it)"));
        let profile = std::env::temp_dir().join(format!("flexarm-chrome-{}-{port}", std::process::id()));
        let mut args: Vec<String> = CHROME_FLAGS.iter().map(|s| s.to_string()).collect();
        args.push(format!("--user-data-dir={}", profile.display()));
        args.push(format!("--window-size={width},{height}"));
        let mut caps = serde_json::Map::new();
        let binary = std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".to_string());
        caps.insert("goog:chromeOptions".to_string(), json!({ "binary": binary, "args": args }));
        let webdriver = format!("http://127.0.0.1:{port}");
        let deadline = Instant::now() + Duration::from_secs(30);
        let client = loop {
            match ClientBuilder::new(HttpConnector::new()).capabilities(caps.clone()).connect(&webdriver).await {
                Ok(client) => break client,
                Err(e) if Instant::now() > deadline => panic!("no WebDriver session: {e}"),
                Err(_) => tokio::time::sleep(Duration::from_millis(200)).await,
            }
        };
        let url = format!("{}{}", server.url(), prefix.trim_start_matches('/'));
        Page { client, url, _server: server, driver, profile }
    }

    /// Opens the page and waits until its first plots are drawn.
    pub async fn load(width: u32, height: u32) -> Page {
        let page = Page::open(width, height).await;
        page.goto(&page.url.clone()).await;
        page
    }

    /// Goes to a URL and waits until its plots are drawn.
    pub async fn goto(&self, url: &str) {
        self.client.goto(url).await.unwrap_or_else(|e| panic!("{url}: {e}"));
        self.wait_state("ready").await;
    }

    /// The page's current URL.
    pub async fn href(&self) -> String {
        self.js("return location.href").await.as_str().unwrap_or_default().to_string()
    }

    /// Sets a select's value and fires its input event (as choosing an option does).
    pub async fn choose(&self, css: &str, value: &str) {
        self.js(&format!(
            "const s = document.querySelector('{css}'); s.value = '{value}'; s.dispatchEvent(new Event('input')); return s.value"
        ))
        .await;
    }

    /// Runs a script and returns its value.
    pub async fn js(&self, script: &str) -> Value {
        self.client.execute(script, vec![]).await.unwrap_or_else(|e| panic!("script failed: {e}\n{script}"))
    }

    /// document.body.dataset.state.
    pub async fn state(&self) -> String {
        self.js("return document.body.dataset.state").await.as_str().unwrap_or_default().to_string()
    }

    /// Waits (up to 20 s) until the page state is `want`.
    pub async fn wait_state(&self, want: &str) {
        let deadline = Instant::now() + Duration::from_secs(20);
        loop {
            let state = self.state().await;
            if state == want {
                return;
            }
            assert!(
                Instant::now() < deadline,
                "page state stayed {state:?}, wanted {want:?}; errors: {:?}",
                self.errors().await
            );
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    }

    /// The errors the page collected (console.error, uncaught errors, CSP violations).
    pub async fn errors(&self) -> Vec<String> {
        let v = self.js("return (window.flexarm && window.flexarm.errors) || ['the page script never ran']").await;
        v.as_array().map(|a| a.iter().map(|e| e.as_str().unwrap_or_default().to_string()).collect()).unwrap_or_default()
    }

    /// A fingerprint of each of the four canvases' pixels ("hash:ink"), read where
    /// the canvases are drawn (the worker, or the page in the fallback).
    pub async fn canvas_prints(&self) -> Vec<String> {
        let v = self.js("return window.flexarm.prints()").await;
        v.as_array().expect("four prints").iter().map(|s| s.as_str().unwrap_or_default().to_string()).collect()
    }

    /// The ink (pixels neither white nor transparent) of each canvas.
    pub async fn canvas_ink(&self) -> Vec<usize> {
        self.canvas_prints().await.iter().map(|p| p.split(':').nth(1).unwrap().parse().unwrap()).collect()
    }

    /// The text of an element.
    pub async fn text(&self, css: &str) -> String {
        self.client.find(Locator::Css(css)).await.unwrap_or_else(|e| panic!("{css}: {e}")).text().await.unwrap()
    }

    /// Focuses an element and types keys into it (real keyboard events).
    pub async fn keys(&self, css: &str, keys: &str) {
        let el = self.client.find(Locator::Css(css)).await.unwrap_or_else(|e| panic!("{css}: {e}"));
        el.send_keys(keys).await.unwrap_or_else(|e| panic!("{css}: {e}"));
    }

    /// Clicks an element.
    pub async fn click(&self, css: &str) {
        let el = self.client.find(Locator::Css(css)).await.unwrap_or_else(|e| panic!("{css}: {e}"));
        el.click().await.unwrap_or_else(|e| panic!("{css}: {e}"));
    }

    /// Drags a slider with real mouse input (WebDriver actions, which the browser
    /// turns into trusted events): presses at its left end and moves right in `steps`
    /// moves of `step_ms` each.
    pub async fn drag(&self, css: &str, steps: usize, step_ms: u64) {
        let el = self.client.find(Locator::Css(css)).await.unwrap_or_else(|e| panic!("{css}: {e}"));
        let width = self
            .js(&format!("return document.querySelector('{css}').getBoundingClientRect().width"))
            .await
            .as_f64()
            .unwrap_or(200.0);
        let start = -width / 2.0 + 4.0;
        let dx = (width - 8.0) / steps as f64;
        let mut mouse = MouseActions::new("mouse".to_string())
            .then(PointerAction::MoveToElement { element: el, duration: None, x: start, y: 0.0 })
            .then(PointerAction::Down { button: MOUSE_BUTTON_LEFT });
        for _ in 0..steps {
            mouse = mouse.then(PointerAction::MoveBy { duration: Some(Duration::from_millis(step_ms)), x: dx, y: 0.0 });
        }
        mouse = mouse.then(PointerAction::Up { button: MOUSE_BUTTON_LEFT });
        self.client.perform_actions(mouse).await.unwrap_or_else(|e| panic!("drag {css}: {e}"));
    }

    /// The main-thread time of each input event so far (from the page's capturing
    /// `input` listener on document to its bubbling one), ms.
    pub async fn input_times(&self) -> Vec<f64> {
        let v = self.js("return window.flexarm.inputTimes").await;
        v.as_array().map(|a| a.iter().filter_map(Value::as_f64).collect()).unwrap_or_default()
    }

    /// The durations of the long animation frames seen so far, ms.
    pub async fn long_frames(&self) -> Vec<f64> {
        let v = self.js("return window.flexarm.longFrames.map(f => f.duration)").await;
        v.as_array().map(|a| a.iter().filter_map(Value::as_f64).collect()).unwrap_or_default()
    }

    /// The long animation frames seen so far with their scripts, for messages.
    pub async fn long_frame_details(&self) -> Value {
        self.js("return window.flexarm.longFrames").await
    }

    /// Waits (up to `secs`) until the page state is `want`.
    pub async fn wait_state_for(&self, want: &str, secs: u64) {
        let deadline = Instant::now() + Duration::from_secs(secs);
        while self.state().await != want {
            assert!(Instant::now() < deadline, "page state stayed {:?}, wanted {want:?}", self.state().await);
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
    }

    /// Saves a PNG screenshot of the window under the workspace's `target/`.
    pub async fn screenshot(&self, name: &str) -> PathBuf {
        let png = self.client.screenshot().await.expect("a screenshot");
        let dir = repo_root().join("target/screenshots");
        std::fs::create_dir_all(&dir).expect("target/screenshots");
        let path = dir.join(name);
        std::fs::write(&path, png).expect("the screenshot is written");
        path
    }

    /// Ends the session; dropping the page then stops chromedriver and the server.
    pub async fn close(self) {
        let _ = self.client.clone().close().await;
    }
}

impl Drop for Page {
    /// Stops chromedriver, also when a test fails before `close`: on SIGTERM it ends
    /// the browsers it started.
    fn drop(&mut self) {
        let _ = Command::new("kill").args(["-TERM", &self.driver.id().to_string()]).status();
        let _ = self.driver.wait();
        let _ = std::fs::remove_dir_all(&self.profile);
    }
}

/// The value at quantile `q` (0 to 1) of a list.
pub fn quantile(values: &[f64], q: f64) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(|a, b| a.total_cmp(b));
    if sorted.is_empty() {
        return f64::NAN;
    }
    sorted[((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1]
}

/// Keys as WebDriver spells them.
pub mod key {
    /// End: a slider's maximum, the last option.
    pub const END: &str = "\u{e010}";
    /// Home: a slider's minimum, the first option.
    pub const HOME: &str = "\u{e011}";
    /// Arrow down: the next option of a select.
    pub const DOWN: &str = "\u{e015}";
}
