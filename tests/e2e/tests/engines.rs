//! The page in Firefox ESR and in WebKitGTK (Safari's engine), as people open it: the
//! served site (`dist/` through the project's server, as `cargo xtask serve` serves it)
//! and the offline file (`dist/flexarm-offline.html` from file://). In each engine, for
//! both, the tests check that:
//! - the page reaches "ready" in worker mode, in that engine (its user agent) and the
//!   asked viewport, every chart drawn, no page error;
//! - a keyboard change (Home) and a pointer drag of a slider change its value and
//!   redraw the plots;
//! - a link's hash opens its state (the values, the view, the toggles, the time);
//! - the CSV download equals the native core's for the exported params, bit for bit,
//!   and every chart downloads as a PNG (real clicks; the files read where the page
//!   saves them);
//! - the Experiments menu opens an experiment by pointer and by keyboard, Print
//!   worksheet makes the worksheet, Customise for class opens and writes its link;
//! - each of the four views draws every chart, each unlike the others (by its tab);
//! - the main-thread fallback (`?worker=0`) draws and reacts to a control.
//!
//! Chromium runs these and more in the other files. Each engine has one session for the
//! binary; the Firefox and the WebKitGTK tests take turns within their engine.

use base64::Engine as _;
use flexarm::plot::views::VIEWS;
use flexarm_e2e::{dist_dir, key, offline_url, Engine, Page};
use serde_json::Value;

/// Where the page comes from.
#[derive(Clone, Copy, Debug)]
enum Origin {
    /// `dist/` through the project's server.
    Served,
    /// The offline single file, from disk.
    Offline,
}

const ORIGINS: [Origin; 2] = [Origin::Served, Origin::Offline];

/// A page of `engine` and the base URL of `origin` (no query, no hash).
async fn open(engine: Engine, origin: Origin) -> (Page, String) {
    let page = Page::open_in(engine, &dist_dir(), "/", 1280, 900).await;
    let base = match origin {
        Origin::Served => page.url.clone(),
        Origin::Offline => offline_url(),
    };
    (page, base)
}

/// Loads `url` afresh (a blank page first) and waits until it settles.
async fn load(page: &Page, url: &str) -> String {
    page.client.goto("about:blank").await.unwrap_or_else(|e| panic!("about:blank: {e}"));
    page.client.goto(url).await.unwrap_or_else(|e| panic!("{url}: {e}"));
    page.settle(120).await
}

/// What a failure says: the engine, the origin and the page's errors.
async fn context(page: &Page, origin: Origin) -> String {
    format!("{} {origin:?}, page errors {:?}", page.engine.name(), page.errors().await)
}

/// Whether a user agent string is the engine's (WebKitGTK's names no Chrome, Chromium's does).
fn is_engines(engine: Engine, agent: &str) -> bool {
    match engine {
        Engine::Firefox => agent.contains("Firefox/"),
        Engine::WebKit => agent.contains("AppleWebKit/") && !agent.contains("Chrome/"),
        Engine::Chromium => agent.contains("Chrome/"),
    }
}

async fn ready_in_worker_mode(engine: Engine) {
    for origin in ORIGINS {
        let (page, base) = open(engine, origin).await;
        assert_eq!(load(&page, &base).await, "ready", "{}", context(&page, origin).await);
        let agent = page.js("return navigator.userAgent").await;
        assert!(is_engines(engine, agent.as_str().unwrap_or_default()), "{} runs in {agent}", engine.name());
        assert_eq!(page.js("return [innerWidth, innerHeight]").await, serde_json::json!([1280, 900]), "the viewport");
        assert_eq!(page.js("return window.flexarm.mode").await, "worker", "{}", context(&page, origin).await);
        assert!(page.every_canvas_drawn().await, "{:?}: {}", page.canvas_ink().await, context(&page, origin).await);
        assert!(page.text("#figures").await.contains("Peak normal force"), "{}", context(&page, origin).await);
        assert_eq!(page.errors().await, Vec::<String>::new(), "{} {origin:?}", engine.name());
    }
}

/// ks as the page holds it.
async fn ks(page: &Page) -> f64 {
    page.js("return window.flexarm.state().params.ks").await.as_f64().expect("ks is a number")
}

async fn keyboard_and_pointer_redraw(engine: Engine) {
    for origin in ORIGINS {
        let (page, base) = open(engine, origin).await;
        assert_eq!(load(&page, &base).await, "ready", "{}", context(&page, origin).await);
        let (start, before) = (ks(&page).await, page.canvas_prints().await);
        page.drag("#ctl-ks", 20, 16).await;
        assert_eq!(page.settle(60).await, "ready", "{}", context(&page, origin).await);
        let (dragged, after_drag) = (ks(&page).await, page.canvas_prints().await);
        assert!(dragged > start, "the drag left ks at {dragged} (from {start}): {}", context(&page, origin).await);
        assert_ne!(after_drag, before, "the drag did not redraw: {}", context(&page, origin).await);
        page.keys("#ctl-ks", key::HOME).await;
        assert_eq!(page.settle(60).await, "ready", "{}", context(&page, origin).await);
        let (homed, after_key) = (ks(&page).await, page.canvas_prints().await);
        assert!(homed < start, "Home left ks at {homed}: {}", context(&page, origin).await);
        assert_ne!(after_key, after_drag, "the key did not redraw: {}", context(&page, origin).await);
        assert!(page.href().await.contains(&format!("ks={homed}")), "{}", page.href().await);
        assert_eq!(page.errors().await, Vec::<String>::new(), "{} {origin:?}", engine.name());
    }
}

async fn a_link_opens_its_state(engine: Engine) {
    for origin in ORIGINS {
        let (page, base) = open(engine, origin).await;
        let url = format!("{base}#ks=25&view=flexible&motor=1&t=100");
        assert_eq!(load(&page, &url).await, "ready", "{}", context(&page, origin).await);
        let state = page.js("return window.flexarm.state()").await;
        assert_eq!(state["params"]["ks"], 25.0, "{state}");
        assert_eq!(
            (&state["view"], &state["motor"], &state["t"]),
            (&Value::from("flexible"), &Value::from(true), &Value::from(100))
        );
        assert_eq!(page.js("return document.body.dataset.view").await, "flexible");
        assert_eq!(page.text("#ctl-ks-value").await, "25.0 N/m");
        assert_eq!(page.js("return document.getElementById('view-motor').checked").await, true);
        assert_eq!(page.js("return document.getElementById('notice').hidden").await, true, "a good link has no notice");
        assert!(page.every_canvas_drawn().await, "{}", context(&page, origin).await);
        assert_eq!(page.errors().await, Vec::<String>::new(), "{} {origin:?}", engine.name());
    }
}

/// Watches the page's downloads: each `<a download>` the page clicks is kept with its
/// file's bytes as base64 (read from the blob its URL was made of), in place of the
/// browser's saving, which the engines' drivers do not expose alike.
const DOWNLOAD_SPY: &str = "window.__downloads = [];
    const blobs = new Map();
    const make = URL.createObjectURL;
    URL.createObjectURL = (blob) => { const url = make(blob); blobs.set(url, blob); return url; };
    HTMLAnchorElement.prototype.click = function () {
      const name = this.download;
      blobs.get(this.href).arrayBuffer().then(b => {
        let s = ''; for (const x of new Uint8Array(b)) s += String.fromCharCode(x);
        window.__downloads.push([name, btoa(s)]);
      });
    };
    return 0";

/// Clicks `css` and returns the files it downloads (`count` of them), by name.
async fn downloads(page: &Page, css: &str, count: usize) -> Vec<(String, Vec<u8>)> {
    page.js("window.__downloads.length = 0; return 0").await;
    page.click(css).await;
    let files = page.until(30, &format!("return window.__downloads.length >= {count} && window.__downloads")).await;
    files
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            let bytes = base64::engine::general_purpose::STANDARD.decode(f[1].as_str().unwrap()).unwrap();
            (f[0].as_str().unwrap().to_string(), bytes)
        })
        .collect()
}

async fn csv_and_png_export(engine: Engine) {
    for origin in ORIGINS {
        let (page, base) = open(engine, origin).await;
        assert_eq!(load(&page, &format!("{base}#ks=25&modes=5")).await, "ready", "{}", context(&page, origin).await);
        page.js(DOWNLOAD_SPY).await;
        let (name, json) = downloads(&page, "#export-json", 1).await.remove(0);
        assert_eq!(name, "flexarm.json");
        let exported: Value = serde_json::from_slice(&json).expect("the JSON download");
        let params = flexarm::Params::from_value(exported["params"].clone()).unwrap();
        assert_eq!((params.ks, params.modes), (25.0, 5));
        let native = flexarm::simulate(&params).unwrap();
        let (_, csv) = downloads(&page, "#export-csv", 1).await.remove(0);
        assert!(csv == native.to_csv().into_bytes(), "{}: the CSV is not the core's", context(&page, origin).await);
        let pngs = downloads(&page, "#export-png", VIEWS[0].panels.len()).await;
        for (panel, (name, png)) in VIEWS[0].panels.iter().zip(&pngs) {
            assert_eq!(name, &format!("flexarm-paper-{}.png", panel.id));
            assert_eq!(&png[1..4], b"PNG", "{}", panel.id);
            assert!(png.len() > 5000, "{}: {} bytes, {}", panel.id, png.len(), context(&page, origin).await);
        }
        assert_eq!(page.errors().await, Vec::<String>::new(), "{} {origin:?}", engine.name());
    }
}

/// What a lesson needs of the page: the Experiments menu (by pointer and by keyboard),
/// Print worksheet, Customise for class.
async fn lesson_controls(engine: Engine) {
    use flexarm::lesson::EXPERIMENTS;
    for origin in ORIGINS {
        let (page, base) = open(engine, origin).await;
        assert_eq!(load(&page, &base).await, "ready", "{}", context(&page, origin).await);
        page.until(30, "return document.querySelectorAll('#experiments-list a').length > 2").await;
        for (i, e) in EXPERIMENTS.iter().take(2).enumerate() {
            if i > 0 {
                page.leave_lesson().await;
                page.until(30, "return document.querySelectorAll('#experiments-list a').length > 2").await;
            }
            let link = format!("#experiments-list a[href=\"#{}\"]", e.link());
            if i == 0 {
                page.click("#experiments summary").await;
                page.click(&link).await;
            } else {
                page.keys("#experiments summary", key::ENTER).await;
                page.type_keys(&key::TAB.repeat(i + 1)).await;
                page.record(&link).await;
                page.type_keys(key::ENTER).await;
            }
            page.until(
                60,
                &format!(
                    "return window.flexarm.state().lesson.exp === '{}' && document.body.dataset.state === 'ready'",
                    e.id
                ),
            )
            .await;
            assert_eq!(
                page.js("return document.getElementById('experiment-panel').hidden").await,
                false,
                "{}",
                context(&page, origin).await
            );
            assert!(page.text("#experiment-title").await.contains(e.title), "{}", context(&page, origin).await);
        }
        page.spy_print().await;
        page.click("#print-worksheet").await;
        page.until(30, "return window.__printed === 1 && document.getElementById('worksheet').dataset.ready === 'true' && document.querySelector('#worksheet .ws-qr svg') !== null").await;
        page.leave_lesson().await;
        page.click("#customise-open").await;
        assert_eq!(
            page.js("return document.getElementById('customise').hidden").await,
            false,
            "{}",
            context(&page, origin).await
        );
        page.click("#cust-theme").await;
        page.until(20, "return document.getElementById('cust-link').value.includes('theme=projector')").await;
        assert_eq!(page.errors().await, Vec::<String>::new(), "{} {origin:?}", engine.name());
    }
}

async fn each_view_draws(engine: Engine) {
    for origin in ORIGINS {
        let (page, base) = open(engine, origin).await;
        assert_eq!(load(&page, &format!("{base}#n=5")).await, "ready", "{}", context(&page, origin).await);
        let mut seen: Vec<Vec<String>> = Vec::new();
        for view in VIEWS.iter().rev() {
            page.click(&format!("#tab-{}", view.id)).await;
            assert_eq!(page.settle(120).await, "ready", "{}: {}", view.id, context(&page, origin).await);
            assert_eq!(page.js("return document.body.dataset.view").await, view.id);
            let ink = page.canvas_ink().await;
            assert_eq!(ink.len(), view.panels.len(), "{}: {}", view.id, context(&page, origin).await);
            assert!(page.every_canvas_drawn().await, "{}: {ink:?}, {}", view.id, context(&page, origin).await);
            let prints = page.canvas_prints().await;
            assert!(!seen.contains(&prints), "{} drew what another view drew", view.id);
            seen.push(prints);
        }
        assert_eq!(page.errors().await, Vec::<String>::new(), "{} {origin:?}", engine.name());
    }
}

async fn main_thread_fallback(engine: Engine) {
    for origin in ORIGINS {
        let (page, base) = open(engine, origin).await;
        assert_eq!(load(&page, &format!("{base}?worker=0#ks=25")).await, "ready", "{}", context(&page, origin).await);
        assert_eq!(page.js("return window.flexarm.mode").await, "main", "{}", context(&page, origin).await);
        assert!(page.every_canvas_drawn().await, "{:?}: {}", page.canvas_ink().await, context(&page, origin).await);
        let before = page.canvas_prints().await;
        page.keys("#ctl-ks", key::END).await;
        assert_eq!(page.settle(60).await, "ready", "{}", context(&page, origin).await);
        assert!(ks(&page).await > 25.0, "{}", context(&page, origin).await);
        assert_ne!(page.canvas_prints().await, before, "the fallback did not redraw: {}", context(&page, origin).await);
        assert_eq!(page.errors().await, Vec::<String>::new(), "{} {origin:?}", engine.name());
    }
}

/// The checks above as one test each, for one engine.
macro_rules! in_engine {
    ($module:ident, $engine:expr) => {
        mod $module {
            use super::*;

            #[tokio::test(flavor = "multi_thread")]
            async fn the_page_is_ready_in_worker_mode() {
                ready_in_worker_mode($engine).await;
            }

            #[tokio::test(flavor = "multi_thread")]
            async fn a_keyboard_and_a_pointer_change_of_a_slider_redraw_the_plots() {
                keyboard_and_pointer_redraw($engine).await;
            }

            #[tokio::test(flavor = "multi_thread")]
            async fn a_link_opens_its_state() {
                super::a_link_opens_its_state($engine).await;
            }

            #[tokio::test(flavor = "multi_thread")]
            async fn the_csv_is_the_cores_and_every_chart_exports_as_png() {
                csv_and_png_export($engine).await;
            }

            #[tokio::test(flavor = "multi_thread")]
            async fn the_experiments_menu_print_worksheet_and_customise_work() {
                lesson_controls($engine).await;
            }

            #[tokio::test(flavor = "multi_thread")]
            async fn each_of_the_four_views_draws() {
                each_view_draws($engine).await;
            }

            #[tokio::test(flavor = "multi_thread")]
            async fn the_main_thread_fallback_draws_and_reacts() {
                main_thread_fallback($engine).await;
            }
        }
    };
}

in_engine!(firefox, Engine::Firefox);
in_engine!(webkit, Engine::WebKit);
