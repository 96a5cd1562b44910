//! The heavy cases, in headless Chromium, checked by the order of events and never by
//! the clock (their frame lengths are `cargo xtask bench`'s figures):
//! - while a run of 200000 steps and 20 modes computes, a key on a slider shows its
//!   value at once, before any result; the long run is ended and the newest state is
//!   the one shown (its result the first to be shown after the key);
//! - a check box toggled while a heavy run computes is checked at once, and the run's
//!   result, when it comes, is drawn with it;
//! - a 201-point sweep runs to its end; another, cancelled on the way, keeps its
//!   points so far and says where it stopped;
//! - a pointer drag writes no history until its release has rendered its frame.

use flexarm_e2e::{key, Page};

/// The engine's events since `from` (window.flexarm.events), as {type, id, ...}.
async fn events_since(page: &Page, from: u64) -> Vec<serde_json::Value> {
    let v = page.js(&format!("return window.flexarm.events.slice({from})")).await;
    v.as_array().cloned().unwrap_or_default()
}

/// How many engine events the page has seen.
async fn event_count(page: &Page) -> u64 {
    page.js("return window.flexarm.events.length").await.as_u64().unwrap_or(0)
}

#[tokio::test(flavor = "multi_thread")]
async fn a_key_during_a_heavy_run_shows_at_once_and_its_state_wins() {
    let page = Page::open(1280, 720).await;
    // The largest run the table allows with 20 modes, from a link.
    page.client.goto(&format!("{}#steps=200000&modes=20", page.url)).await.unwrap();
    // The engine has started computing it.
    page.until(60, "return window.flexarm.events && window.flexarm.events.some(e => e.type === 'computing')").await;
    let before = event_count(&page).await;
    page.keys("#ctl-ks", key::END).await;
    // The slider's value shows before any result of the engine comes.
    let shown = page.text("#ctl-ks-value").await;
    let results_yet = events_since(&page, before).await.iter().filter(|e| e["type"] == "result").count();
    assert_eq!(shown, "100.0 N/m", "the key's value shows at once");
    assert_eq!(results_yet, 0, "no result came before the value showed");
    assert_eq!(page.settle(300).await, "ready");
    let state = page.js("return window.flexarm.state().params").await;
    assert_eq!((state["steps"].as_u64(), state["ks"].as_f64()), (Some(200000), Some(100.0)));
    // The result shown is the newest state's (the key's), and the figures are its: the
    // link's heavy run, ended or come late, is never shown.
    let shown = page.js("return window.flexarm.result().id").await;
    assert_eq!(shown, page.js("return window.flexarm.lastSent").await, "the newest state's result is shown");
    let results: Vec<serde_json::Value> =
        events_since(&page, before).await.into_iter().filter(|e| e["type"] == "result").collect();
    assert!(results.iter().any(|e| e["id"] == shown), "its result came after the key: {results:?}");
    let force = page.text("#figures").await;
    assert!(!force.contains("1.64 N"), "the figures are the key's state's, not the link's: {force}");
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn a_toggle_during_a_heavy_run_is_checked_at_once_and_drawn_with_its_result() {
    let page = Page::open(1280, 720).await;
    page.client.goto(&format!("{}#steps=200000&modes=20&ks=20", page.url)).await.unwrap();
    page.until(60, "return window.flexarm.events && window.flexarm.events.some(e => e.type === 'computing')").await;
    page.click("#view-wrist").await;
    assert_eq!(page.js("return document.getElementById('view-wrist').checked").await, true, "checked at once");
    assert_eq!(page.state().await, "busy", "while the run computes");
    assert_eq!(page.settle(300).await, "ready");
    assert_eq!(page.js("return window.flexarm.state().wrist").await, true);
    assert!(page.href().await.contains("wrist=1"), "{}", page.href().await);
    let legend = page.js("return window.flexarm.layout().then(l => l[1].texts.map(t => t.text))").await;
    assert!(legend.to_string().contains("wrist"), "the force chart draws the wrist force: {legend}");
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn a_long_sweep_finishes_and_a_cancelled_one_keeps_its_points() {
    let page = Page::open(1280, 720).await;
    assert_eq!(page.open_hash("view=sweep&n=201").await, "ready");
    assert!(page.text("#sweep-status").await.starts_with("201 values"), "{}", page.text("#sweep-status").await);
    // Another, cancelled on the way: its points so far stay, and it says where it stopped.
    page.client.goto("about:blank").await.unwrap();
    page.client.goto(&format!("{}#view=sweep&n=201&sweep=ei2&steps=10000", page.url)).await.unwrap();
    page.until(60, "return !document.getElementById('progress').hidden").await;
    page.click("#cancel").await;
    assert_eq!(page.settle(120).await, "stopped");
    let status = page.text("#sweep-status").await;
    assert!(status.starts_with("stopped after"), "{status}");
    let rows = page.js("return window.flexarm.result().sweep.done").await.as_u64().unwrap();
    assert!((1..201).contains(&rows), "{rows} points kept");
    assert!(status.contains(&format!("{rows} of 201")), "{status}");
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn a_drag_writes_the_url_only_after_its_release_has_its_frame() {
    let page = Page::load(1280, 720).await;
    // Every history write, and the first frame after the last pointerup, in order.
    page.js("window.probe = { log: [] };
         const write = history.replaceState.bind(history);
         history.replaceState = (...a) => { window.probe.log.push('write'); return write(...a); };
         window.addEventListener('pointerup', () => {
           window.probe.log.push('release');
           requestAnimationFrame(() => { window.probe.log.push('frame'); });
         });
         return 0")
        .await;
    page.drag("#ctl-ks", 30, 16).await;
    assert_eq!(page.settle(60).await, "ready");
    let log = page.until(20, "return window.probe.log.includes('write') && window.probe.log").await;
    let log: Vec<&str> = log.as_array().unwrap().iter().map(|e| e.as_str().unwrap()).collect();
    let frame = log.iter().position(|e| *e == "frame").expect("the release had a frame");
    let first_write = log.iter().position(|e| *e == "write").unwrap();
    assert!(log.contains(&"release") && first_write > frame, "history written before the release's frame: {log:?}");
    assert!(page.href().await.contains("ks="), "{}", page.href().await);
    page.close().await;
}
