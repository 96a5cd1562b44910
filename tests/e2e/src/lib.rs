//! The harness of the page tests: serves a folder on 127.0.0.1 with the project's
//! server and drives the page in a browser through WebDriver (fantoccini), with the
//! few page queries the tests share. `cargo xtask test` builds `www/pkg/` and `dist/`
//! first and installs the browsers and their drivers.
//!
//! Each test binary opens one browser session per engine it uses (see `session.rs`);
//! its tests take turns with it: [`Page::open`] waits for the turn and starts on a
//! blank page with the asked viewport, in a fresh origin (each page has a server of its
//! own, on a new port); dropping the page (or [`Page::close`]) ends the turn. A test
//! holds one page of an engine at a time.

mod chart_texts;
mod driven;
mod extra;
mod session;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use fantoccini::actions::{InputSource, KeyAction, KeyActions, MouseActions, PointerAction, MOUSE_BUTTON_LEFT};
use fantoccini::{Client, Locator};
use flexarm_server::StaticServer;
use serde_json::Value;

pub use chart_texts::{chart_texts, overlap, rect, text_problems};
pub use driven::{driven, DRIVEN_DIR, NAME_OF};
pub use session::{Engine, CHROME_FLAGS};

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().expect("the repository root exists")
}

/// `dist/`, the static site `cargo xtask dist` builds.
pub fn dist_dir() -> PathBuf {
    let dist = repo_root().join("dist");
    assert!(dist.join("index.html").exists(), "dist/ is not built: run `cargo xtask dist` (cargo xtask test does)");
    dist
}

/// The file:// URL of the offline single file, `dist/flexarm-offline.html`.
pub fn offline_url() -> String {
    let file = dist_dir().join("flexarm-offline.html");
    assert!(file.exists(), "run `cargo xtask dist` (cargo xtask test does)");
    format!("file://{}", file.display())
}

/// The ink (pixels neither white nor transparent) above which a chart counts as drawn.
pub const DRAWN_INK: usize = 2000;

/// The states the page settles in: drawn, refused, or a sweep stopped on the way.
const SETTLED: [&str; 3] = ["ready", "error", "stopped"];

/// One test's page: a browser session's turn and the server of the page.
pub struct Page {
    /// The WebDriver client.
    pub client: Client,
    /// The page's URL.
    pub url: String,
    /// The engine the page runs in.
    pub engine: Engine,
    /// Serves the page for as long as the page lives (stops when dropped).
    _server: StaticServer,
    /// The session's turn, handed to the next test when the page drops (after the server).
    _turn: session::Turn,
}

impl Page {
    /// Serves the repository in Chromium, on a blank page of `width` x `height` CSS pixels.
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
        Page::open_in(Engine::Chromium, root, prefix, width, height).await
    }

    /// As `open_serving`, in the browser `engine`.
    pub async fn open_in(engine: Engine, root: &Path, prefix: &str, width: u32, height: u32) -> Page {
        let server = StaticServer::start_under(root, 0, prefix).expect("the static server starts");
        let (client, turn) = session::take_turn(engine, width, height).await;
        let url = format!("{}{}", server.url(), prefix.trim_start_matches('/'));
        Page { client, url, engine, _server: server, _turn: turn }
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

    /// Opens the page's URL with `hash` as a fresh load (a blank page first: a change
    /// of the hash alone is not a load) and returns the state it settles in.
    pub async fn open_hash(&self, hash: &str) -> String {
        self.client.goto("about:blank").await.unwrap_or_else(|e| panic!("about:blank: {e}"));
        let url = format!("{}#{hash}", self.url);
        self.client.goto(&url).await.unwrap_or_else(|e| panic!("#{hash}: {e}"));
        self.settle(120).await
    }

    /// Waits up to `secs` until the page is drawn, refused or stopped, and returns which.
    pub async fn settle(&self, secs: u64) -> String {
        let settled = serde_json::to_string(&SETTLED).expect("a list of states");
        let state = self
            .until(secs, &format!("const s = document.body.dataset.state; return {settled}.includes(s) && s"))
            .await;
        state.as_str().unwrap_or_default().to_string()
    }

    /// The one way the page tests wait: runs the function body `script` every 50 ms
    /// until it returns (or resolves to) a value that is truthy in JavaScript, and
    /// returns that value; fails after `secs` seconds, naming the script and the
    /// page's errors. A watchdog against a hang, never a measure of speed: give it
    /// 10 s at least, and ten times what the wait takes on an idle machine.
    ///
    /// A script that ran while its document unloaded (a click that follows a link, then a
    /// poll) has no answer, not a wrong one: the next poll runs in the new document.
    pub async fn until(&self, secs: u64, script: &str) -> Value {
        let probe = format!("return Promise.resolve((() => {{ {script} }})()).then(v => v || null)");
        let value = poll(secs, || async {
            match self.client.execute(&probe, vec![]).await {
                Ok(v) => Some(v).filter(|v| !v.is_null()),
                Err(e) if unloaded(&e.to_string()) => None,
                Err(e) => panic!("script failed: {e}\n{probe}"),
            }
        })
        .await;
        match value {
            Some(value) => value,
            None => panic!(
                "still not true after {secs} s: {script}; page state {:?}, errors {:?}",
                self.state().await,
                self.errors().await
            ),
        }
    }

    /// Waits (up to 20 s) for a window other than `before` (a link opened in a new tab)
    /// and returns it.
    pub async fn new_window(&self, before: &[fantoccini::wd::WindowHandle]) -> fantoccini::wd::WindowHandle {
        let found = poll(20, || async {
            let now = self.client.windows().await.ok()?;
            now.into_iter().find(|w| !before.contains(w))
        })
        .await;
        found.unwrap_or_else(|| panic!("no new window after {before:?}"))
    }

    /// Edits the page's address to `hash` as a person at the address bar does (a
    /// WebDriver navigation to the same page with another fragment: a `hashchange`,
    /// no reload) and returns the state the page settles in once it has read it (the
    /// state is marked "editing" first, so the old "ready" does not count).
    pub async fn edit_hash(&self, hash: &str) -> String {
        self.js("document.body.dataset.state = 'editing'; return 0").await;
        let base = self.href().await.split('#').next().unwrap_or_default().to_string();
        let url = format!("{base}#{hash}");
        self.client.goto(&url).await.unwrap_or_else(|e| panic!("{url}: {e}"));
        self.settle(60).await
    }

    /// Clicks at (`x`, `y`) CSS pixels from the top left corner of element `css` with a
    /// real pointer (WebDriver actions: a move there, a press and a release).
    pub async fn click_at(&self, css: &str, x: f64, y: f64) {
        self.record(css).await;
        let el = self.client.find(Locator::Css(css)).await.unwrap_or_else(|e| panic!("{css}: {e}"));
        let quoted = serde_json::json!(css);
        let size = self
            .js(&format!("const e = document.querySelector({quoted}); e.scrollIntoView({{block: 'nearest'}}); const r = e.getBoundingClientRect(); return [r.width, r.height]"))
            .await;
        let (w, h) = (size[0].as_f64().unwrap_or(0.0), size[1].as_f64().unwrap_or(0.0));
        let mouse = MouseActions::new("mouse".to_string())
            .then(PointerAction::MoveToElement {
                element: el,
                duration: None,
                x: (x - w / 2.0).round(),
                y: (y - h / 2.0).round(),
            })
            .then(PointerAction::Down { button: MOUSE_BUTTON_LEFT })
            .then(PointerAction::Up { button: MOUSE_BUTTON_LEFT });
        self.client.perform_actions(mouse).await.unwrap_or_else(|e| panic!("click in {css}: {e}"));
    }

    /// Follows "Open the page without the lesson" (a real click) and waits until the
    /// page without it is drawn.
    pub async fn leave_lesson(&self) {
        self.click("#leave-lesson").await;
        self.until(60, "return !location.hash && document.body.dataset.state === 'ready' && document.getElementById('leave-lesson').hidden").await;
    }

    /// Replaces the page's `window.print` with a count of its calls
    /// (`window.__printed`): the browser's print dialog is outside the page, and a
    /// headless browser's print would hold the next WebDriver print command up.
    pub async fn spy_print(&self) {
        self.js("window.__printed = 0; window.print = () => { window.__printed += 1; }; return 0").await;
    }

    /// The page's current URL.
    pub async fn href(&self) -> String {
        self.js("return location.href").await.as_str().unwrap_or_default().to_string()
    }

    /// Chooses the option `value` of a select as a person does: a click on the menu,
    /// then on its option (WebDriver's element click on an `<option>`, which the
    /// engines turn into the choice and its `input` and `change` events).
    pub async fn choose(&self, css: &str, value: &str) {
        self.record(css).await;
        let option = format!("{css} option[value={}]", serde_json::json!(value));
        let el = self.client.find(Locator::Css(&option)).await.unwrap_or_else(|e| panic!("{option}: {e}"));
        el.click().await.unwrap_or_else(|e| panic!("choose {option}: {e}"));
    }

    /// Runs a script and returns its value (a promise's, once it settles).
    pub async fn js(&self, script: &str) -> Value {
        self.client.execute(script, vec![]).await.unwrap_or_else(|e| panic!("script failed: {e}\n{script}"))
    }

    /// document.body.dataset.state.
    pub async fn state(&self) -> String {
        self.js("return document.body.dataset.state").await.as_str().unwrap_or_default().to_string()
    }

    /// Waits (up to 20 s) until the page state is `want`.
    pub async fn wait_state(&self, want: &str) {
        self.wait_state_for(want, 20).await;
    }

    /// Waits (up to `secs`) until the page state is `want`.
    pub async fn wait_state_for(&self, want: &str, secs: u64) {
        self.until(secs, &format!("return document.body.dataset.state === {}", serde_json::json!(want))).await;
    }

    /// The errors the page collected (console.error, uncaught errors, CSP violations).
    pub async fn errors(&self) -> Vec<String> {
        let v = self.js("return (window.flexarm && window.flexarm.errors) || ['the page script never ran']").await;
        v.as_array().map(|a| a.iter().map(|e| e.as_str().unwrap_or_default().to_string()).collect()).unwrap_or_default()
    }

    /// A fingerprint of each canvas's pixels ("hash:ink"), read where the canvases are
    /// drawn (the worker, or the page in the fallback).
    pub async fn canvas_prints(&self) -> Vec<String> {
        let v = self.js("return window.flexarm.prints()").await;
        v.as_array().expect("a print per canvas").iter().map(|s| s.as_str().unwrap_or_default().to_string()).collect()
    }

    /// The ink (pixels neither white nor transparent) of each canvas.
    pub async fn canvas_ink(&self) -> Vec<usize> {
        self.canvas_prints().await.iter().map(|p| p.split(':').nth(1).unwrap().parse().unwrap()).collect()
    }

    /// Whether every canvas holds a drawn chart (more than [`DRAWN_INK`] pixels of ink).
    pub async fn every_canvas_drawn(&self) -> bool {
        self.canvas_ink().await.iter().all(|ink| *ink > DRAWN_INK)
    }

    /// The text of an element.
    pub async fn text(&self, css: &str) -> String {
        self.client.find(Locator::Css(css)).await.unwrap_or_else(|e| panic!("{css}: {e}")).text().await.unwrap()
    }

    /// Focuses an element and types keys into it: real keyboard events (WebDriver key
    /// actions), which every engine sends to a slider or a select as a person's keys.
    /// (The focus is the preparation: a person would Tab there or click.)
    pub async fn keys(&self, css: &str, keys: &str) {
        self.focus(css).await;
        self.record(css).await;
        self.type_keys(keys).await;
    }

    /// Types keys into whatever has the focus (real keyboard events).
    pub async fn type_keys(&self, keys: &str) {
        let mut typing = KeyActions::new("keyboard".to_string());
        for key in keys.chars() {
            typing = typing.then(KeyAction::Down { value: key }).then(KeyAction::Up { value: key });
        }
        self.client.perform_actions(typing).await.unwrap_or_else(|e| panic!("keys {keys:?}: {e}"));
    }

    /// Gives an element the keyboard focus (the preparation of the keys that follow).
    pub async fn focus(&self, css: &str) {
        let quoted = serde_json::json!(css);
        let found = self.js(&format!("const e = document.querySelector({quoted}); if (e) e.focus(); return !!e")).await;
        assert_eq!(found, true, "no element {css}");
    }

    /// Replaces the text of a field as a person does: the focus in it, Ctrl+A, then the
    /// new text typed key by key (each key an `input` event); no Enter.
    pub async fn fill(&self, css: &str, text: &str) {
        self.focus(css).await;
        self.record(css).await;
        let all = KeyActions::new("keyboard".to_string())
            .then(KeyAction::Down { value: key::CONTROL })
            .then(KeyAction::Down { value: 'a' })
            .then(KeyAction::Up { value: 'a' })
            .then(KeyAction::Up { value: key::CONTROL })
            .then(KeyAction::Down { value: key::BACKSPACE })
            .then(KeyAction::Up { value: key::BACKSPACE });
        self.client.perform_actions(all).await.unwrap_or_else(|e| panic!("clear {css}: {e}"));
        self.type_keys(text).await;
    }

    /// Clicks an element (WebDriver's element click: scrolled into view, a real pointer
    /// press and release at its centre).
    pub async fn click(&self, css: &str) {
        self.record(css).await;
        let el = self.client.find(Locator::Css(css)).await.unwrap_or_else(|e| panic!("{css}: {e}"));
        el.click().await.unwrap_or_else(|e| panic!("{css}: {e}"));
    }

    /// Drags a slider with real mouse input (WebDriver actions, which the browser
    /// turns into trusted events): presses at its left end and moves right in `steps`
    /// moves of `step_ms` each.
    pub async fn drag(&self, css: &str, steps: usize, step_ms: u64) {
        self.record(css).await;
        let el = self.client.find(Locator::Css(css)).await.unwrap_or_else(|e| panic!("{css}: {e}"));
        let width = self
            .js(&format!(
                "const e = document.querySelector('{css}'); e.scrollIntoView({{block: 'nearest'}}); return e.getBoundingClientRect().width"
            ))
            .await
            .as_f64()
            .unwrap_or(200.0);
        let start = (-width / 2.0 + 4.0).round();
        let dx = ((width - 8.0) / steps as f64).floor().max(1.0);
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
        self.numbers("return window.flexarm.inputTimes").await
    }

    /// The durations of the long animation frames seen so far, ms.
    pub async fn long_frames(&self) -> Vec<f64> {
        self.numbers("return window.flexarm.longFrames.map(f => f.duration)").await
    }

    /// The numbers of the list `script` returns (none if it returns no list).
    pub async fn numbers(&self, script: &str) -> Vec<f64> {
        let v = self.js(script).await;
        v.as_array().map(|a| a.iter().filter_map(Value::as_f64).collect()).unwrap_or_default()
    }

    /// The long animation frames seen so far with their scripts, for messages.
    pub async fn long_frame_details(&self) -> Value {
        self.js("return window.flexarm.longFrames").await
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

    /// Clicks `css` and returns the files it downloads, by name (Chromium: they land in
    /// the session's folder), once every one of `names` is there and complete.
    pub async fn download(&self, css: &str, names: &[&str]) -> Vec<Vec<u8>> {
        let dir = session::downloads_of(&self._turn.scratch);
        for name in names {
            let _ = std::fs::remove_file(dir.join(name));
        }
        self.click(css).await;
        let complete = || async {
            let partial = std::fs::read_dir(&dir)
                .map(|d| d.flatten().any(|e| e.file_name().to_string_lossy().ends_with(".crdownload")))
                .unwrap_or(false);
            (!partial && names.iter().all(|n| dir.join(n).exists())).then_some(())
        };
        if poll(30, complete).await.is_none() {
            panic!("{css} did not download {names:?} into {}", dir.display());
        }
        names.iter().map(|n| std::fs::read(dir.join(n)).unwrap_or_else(|e| panic!("{n}: {e}"))).collect()
    }

    /// As [`Page::download`], one text file.
    pub async fn download_text(&self, css: &str, name: &str) -> String {
        let bytes = self.download(css, &[name]).await.remove(0);
        String::from_utf8(bytes).unwrap_or_else(|e| panic!("{name} is not UTF-8: {e}"))
    }

    /// Ends the test's turn with the browser (as dropping the page does).
    pub async fn close(self) {}
}

/// Whether a WebDriver error says that the script's document unloaded while it ran
/// (WebKitGTK: "Callback was not called before the unload event"; Firefox: "Document was
/// unloaded").
fn unloaded(error: &str) -> bool {
    error.contains("before the unload event") || error.contains("Document was unloaded")
}

#[test]
fn only_an_unloaded_document_counts_as_no_answer() {
    assert!(unloaded("script failed: webdriver returned error: Callback was not called before the unload event."));
    assert!(unloaded("javascript error: Document was unloaded"));
    assert!(!unloaded("javascript error: x is not defined"));
    assert!(!unloaded("invalid session id: session deleted because of page crash or hang."));
}

/// The one wait of the page tests: runs `check` every 50 ms until it gives a value, for
/// `secs` seconds at least 10 (a watchdog against a hang, never a measure of speed);
/// None if it never did.
pub async fn poll<T, F, Fut>(secs: u64, mut check: F) -> Option<T>
where
    F: FnMut() -> Fut,
    Fut: std::future::Future<Output = Option<T>>,
{
    let deadline = Instant::now() + Duration::from_secs(secs.max(10));
    loop {
        if let Some(value) = check().await {
            return Some(value);
        }
        if Instant::now() >= deadline {
            return None;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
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
    /// Arrow right: a slider's next step.
    pub const RIGHT: &str = "\u{e014}";
    /// Arrow left: a slider's step back, the previous tab.
    pub const LEFT: &str = "\u{e012}";
    /// Escape: closes a dialog, stops what plays.
    pub const ESCAPE: &str = "\u{e00c}";
    /// Arrow down: the next option of a select.
    pub const DOWN: &str = "\u{e015}";
    /// Page Up: a slider's larger step (a tenth of its range).
    pub const PAGE_UP: &str = "\u{e00e}";
    /// Arrow up: the previous option of a select.
    pub const UP: &str = "\u{e013}";
    /// Enter: presses a button, sets a field.
    pub const ENTER: &str = "\u{e007}";
    /// Tab: the next control.
    pub const TAB: &str = "\u{e004}";
    /// Control, held for a shortcut.
    pub const CONTROL: char = '\u{e009}';
    /// Backspace: deletes the selected text.
    pub const BACKSPACE: char = '\u{e003}';
}
